"""The paper's notation in figures: :mod:`drillsim.drawing.notation`, under its earlier name."""

from ..drawing.notation import *  # noqa: F401,F403  (the names of its __all__)
from ..drawing.notation import __all__  # noqa: F401
