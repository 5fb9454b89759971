"""The regime of a sweep's cell: :mod:`drillsim.classify`, under its earlier name."""

from ..classify import *  # noqa: F401,F403  (the names of its __all__)
from ..classify import __all__  # noqa: F401
