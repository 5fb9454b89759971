"""A run's results in field units: :mod:`drillsim.field_results`, under its earlier name."""

from ..field_results import *  # noqa: F401,F403  (the names of its __all__)
from ..field_results import __all__  # noqa: F401
