"""The growth of a run's oscillation: :mod:`drillsim.growth`, under its earlier name."""

from ..growth import *  # noqa: F401,F403  (the names of its __all__)
from ..growth import __all__  # noqa: F401
