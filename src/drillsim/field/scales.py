"""The physical scales of the model: :mod:`drillsim.scales`, under its earlier name.

:class:`~drillsim.scales.PhysicalScales` moved down beside :mod:`drillsim.params`
(``Params.scales`` is one); ``drillsim.field.scales`` keeps every name it had.
"""

from ..scales import *  # noqa: F401,F403  (the names of drillsim.scales.__all__)
from ..scales import __all__  # noqa: F401
