"""A run's time series: :mod:`drillsim.drawing.time_series`, under its earlier name."""

from .drawing.time_series import *  # noqa: F401,F403  (the names of its __all__)
from .drawing.time_series import __all__  # noqa: F401
