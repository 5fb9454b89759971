"""The ``plot()`` of the result types: :mod:`drillsim.drawing.results`, under its earlier name."""

from ..drawing.results import *  # noqa: F401,F403  (the names of its __all__)
from ..drawing.results import __all__  # noqa: F401
