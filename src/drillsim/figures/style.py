"""The figures' style: :mod:`drillsim.drawing.style`, under its earlier name."""

from ..drawing.style import *  # noqa: F401,F403  (the names of its __all__)
from ..drawing.style import __all__  # noqa: F401
