"""The unit table of the field layer: :mod:`drillsim.units`, under its earlier name.

The table moved down beside :mod:`drillsim.params` (which converts with it through
:class:`~drillsim.scales.PhysicalScales`); ``drillsim.field.units`` keeps every name
it had.
"""

from ..units import *  # noqa: F401,F403  (the names of drillsim.units.__all__)
from ..units import __all__  # noqa: F401
