"""The linear string above the bit: several elements, and the wave equation they converge to.

``docs/string.md`` gives the model, the damping, the continuum and the convergence.

- :mod:`~drillsim.string.damping`: :class:`StringDamping`, internal (Kelvin-Voigt) and
  mud (viscous) damping;
- :mod:`~drillsim.string.line`: :class:`Line`, one motion (torsional or axial) as uniform
  :class:`Piece` s on the bottom body, with its :class:`Top`;
- :mod:`~drillsim.string.build`: the lines of a rig's drill string
  (:func:`torsional_line`, :func:`axial_line`), its top drive (:func:`rig_top`) and
  :func:`uniform_line`;
- :mod:`~drillsim.string.chain`: :func:`chain`, the ``N``-element matrices;
- :mod:`~drillsim.string.modes`: :class:`Modes` and :func:`chain_modes`;
- :mod:`~drillsim.string.continuum`: :func:`continuum_modes`, the wave equation's modes;
- :mod:`~drillsim.string.damped`: the damped continuum's complex roots;
- :mod:`~drillsim.string.convergence`: :func:`convergence` (chain to continuum, the
  observed order) and :func:`auto_elements` (the ``N`` for a stated accuracy);
- :mod:`~drillsim.string.reduction`: :func:`craig_bampton`, the chain reduced to the
  bit's coordinate and the string's first fixed-interface modes;
- :mod:`~drillsim.string.settings`: :class:`StringModel`, a rig file's ``[string]`` table;
- :mod:`~drillsim.string.system`: :class:`StringSystem`, a reduction in the paper's units
  as the kernel's string system integrates it (``drillsim.simulate(..., string=)``);
- :mod:`~drillsim.string.axial`: :class:`AxialString`, the axial line's reduction in the
  paper's units, a :class:`StringSystem`'s ``axial`` (``docs/string.md``, "The axial
  string");
- :mod:`~drillsim.string.driven`: :class:`DrivenString`, that string with a controlled
  top drive at its top (``drillsim.simulate(..., string=, top_drive=)``);
- :mod:`~drillsim.string.tuning`: :func:`first_mode_tuning`, the PI of the top drive
  that damps the resolved string's own first mode most (:func:`modal_rule`, the
  soft-torque rule on that mode; :func:`first_mode_damping`, the objective);
- :mod:`~drillsim.string.maps`: the string of a sweep or an operating map
  (``drillsim.sweep(..., string=)``, a rig's ``[string]`` table);
- :mod:`~drillsim.string.profile` and :mod:`~drillsim.string.plot`: the speed and the
  torque along the string of a run, and their drawing with the surface torque;
- :mod:`~drillsim.string.linear`: the bit on the string linearised about nominal
  drilling with its delay, the characteristic roots;
- :mod:`~drillsim.string.distributed`: the same on the distributed string (the wave
  equation's dynamic stiffness at the bit), its roots and a Nyquist count of the unstable
  ones.

The package does not import the kernel: it is the linear part, and gives the kernel's
string its values as plain numbers.
"""

from .build import POISSON_RATIO, axial_line, rig_top, torsional_line, uniform_line
from .chain import MASSES, Chain, chain
from .continuum import continuum_modes, continuum_shape, frequency_function
from .damping import StringDamping
from .line import MOTIONS, Line, Piece, Top
from .modes import Modes, chain_modes
from .convergence import Convergence, auto_elements, convergence
from .reduction import Reduction, craig_bampton, smallest_reduction
from .settings import StringModel
from .scaled import MAX_AXIAL_MODES
from .system import MAX_MODES, StringSystem
from .axial import AxialString
from .driven import DrivenString
from .tuning import ModalRule, first_mode_damping, first_mode_tuning, modal_rule

__all__ = ["StringDamping", "Line", "Piece", "Top", "MOTIONS", "torsional_line", "axial_line",
           "uniform_line", "rig_top", "POISSON_RATIO", "Chain", "chain", "MASSES", "Modes",
           "chain_modes",
           "continuum_modes", "continuum_shape", "frequency_function", "Convergence",
           "convergence", "auto_elements", "Reduction", "craig_bampton", "smallest_reduction",
           "StringModel", "StringSystem", "MAX_MODES", "MAX_AXIAL_MODES", "AxialString",
           "DrivenString", "ModalRule", "first_mode_damping", "first_mode_tuning",
           "modal_rule"]
