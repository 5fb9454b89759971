"""A rig file's ``[string]`` table: the number of elements and the string's damping.

::

    [string]                                    # optional
    elements = 16                               # or "auto" (the smallest N for `accuracy`)
    accuracy = 0.01                             # "auto" only: the relative error of
    modes = 3                                   # the first `modes` frequencies
    internal_damping = 0.005                    # damping ratio of the first torsional mode
    mud_damping = 0.03                          # from the steel, and from the mud
    mass = "lumped"                             # or "consistent"
    axial = false                               # true: the axial line resolved too
    axial_elements = "auto"                     # its N, or "auto" (see below)

The damping ratios are those each mechanism gives the first torsional mode of the
continuum with the top clamped (:mod:`drillsim.string.damping`: a Kelvin-Voigt
retardation time ``t_v = 2 zeta_i / omega_1`` and a mud decay rate
``k = 2 zeta_m omega_1``, the same for the axial motion).  With ``axial = true`` the
axial line is resolved too (its top free under the hook load: ``docs/string.md``, "The
axial string"); by default the bit keeps the paper's constant hook load on its own mass.
The axial line's ``N`` is ``axial_elements``, or for ``"auto"`` the smallest ``N`` whose
axial modes below ``AXIAL_REACH sqrt(n psi)`` (the bit's own axial frequency, a rig's
constant) are all within ``accuracy`` of the continuum's: on Well B the first 8,
``N = 50`` (``examples/string_axial_worked_case.py``: the runs' stick fraction keeps
changing up to about ``N = 48``); ``elements`` sets the torsional string's ``N`` only.
Without the table the rig is the paper's lumped string (one element, no pipe inertia, no
damping of its own).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .build import axial_line, torsional_line
from .chain import MASSES, MAX_ELEMENTS
from .continuum import continuum_modes
from .convergence import auto_elements
from .damping import RATIO_RANGE, StringDamping
from .line import MOTIONS

if TYPE_CHECKING:
    from ..field.rig import Rig

__all__ = ["StringModel", "ACCURACY_RANGE", "AXIAL_REACH"]

#: The accuracies ``"auto"`` accepts (relative error of the first mode's frequency).
ACCURACY_RANGE = (1e-4, 0.1)
#: How far the axial modes that matter to the runs reach, in times the bit's own axial
#: frequency ``sqrt(n psi)`` (on Well B the runs' values move by under 2 % from the
#: 8th fixed-interface mode on, at 1.38 times it; ``docs/string.md``, "The axial string")
AXIAL_REACH = 1.5


@dataclasses.dataclass(frozen=True)
class StringModel:
    """How a rig's string is resolved (module docstring).

    Parameters
    ----------
    elements : int or "auto"
        ``1 <= N <= 2000``, or ``"auto"``.
    accuracy : float
        For ``"auto"``: the relative error of the first ``modes`` frequencies of the
        continuum, ``1e-4`` to ``0.1``.
    modes : int
        For ``"auto"``: how many modes must meet ``accuracy``, 1 to 10 (default 3: a
        string whose first mode alone is right can stick in the wrong cycles; on Well B
        the ``N = 3`` of the first mode at 1 % sticks in three cycles of five only,
        docs/string.md, "The ``N`` for 1 % on the rig").
    internal_damping, mud_damping : float
        Damping ratios of the first torsional mode, ``0`` to ``0.5``.
    mass : str
        ``"lumped"`` or ``"consistent"`` (:mod:`drillsim.string.chain`).
    axial : bool
        Whether the axial line is resolved too (default False: the paper's hook load).
    axial_elements : int or "auto"
        The axial line's ``N``, ``1 <= N <= 2000``, or ``"auto"`` (module docstring).
    """

    elements: int | str = "auto"
    accuracy: float = 0.01
    modes: int = 3
    internal_damping: float = 0.0
    mud_damping: float = 0.0
    mass: str = "lumped"
    axial: bool = False
    axial_elements: int | str = "auto"

    def __post_init__(self):
        set_ = object.__setattr__
        if self.elements != "auto":
            set_(self, "elements", V.integer(
                "elements", self.elements, ge=1, le=MAX_ELEMENTS,
                valid=f"an integer 1 <= elements <= {MAX_ELEMENTS}, or \"auto\""))
        low, high = ACCURACY_RANGE
        set_(self, "accuracy", V.real("accuracy", self.accuracy, ge=low, le=high))
        set_(self, "modes", V.integer("modes", self.modes, ge=1, le=10,
                                      valid="integer 1 <= modes <= 10"))
        for name in ("internal_damping", "mud_damping"):
            set_(self, name, V.real(name, getattr(self, name), ge=RATIO_RANGE[0],
                                    le=RATIO_RANGE[1],
                                    valid=f"{RATIO_RANGE[0]:g} <= {name} <= "
                                          f"{RATIO_RANGE[1]:g} (a damping ratio)"))
        V.choice("mass", self.mass, MASSES)
        V.choice("axial", self.axial, (True, False))
        if self.axial_elements != "auto":
            set_(self, "axial_elements", V.integer(
                "axial_elements", self.axial_elements, ge=1, le=MAX_ELEMENTS,
                valid=f"an integer 1 <= axial_elements <= {MAX_ELEMENTS}, or \"auto\""))

    def damping(self, rig: Rig) -> StringDamping:
        """The :class:`StringDamping` of these ratios on ``rig``'s first torsional mode."""
        first = continuum_modes(torsional_line(rig), 1).rad_per_s[0]
        return StringDamping.from_ratios(first, internal=self.internal_damping,
                                         mud=self.mud_damping)

    def element_count(self, rig: Rig, motion: str = "torsional") -> int:
        """``N`` on ``rig``: ``elements``, or for ``"auto"`` the smallest ``N`` whose first
        ``modes`` frequencies of ``motion`` (``"torsional"`` or ``"axial"``) are within
        ``accuracy`` of the continuum's (:func:`~drillsim.string.convergence.auto_elements`;
        the axial motion needs more elements than the torsional one, ``docs/string.md``)."""
        V.choice("motion", motion, MOTIONS)
        if self.elements != "auto":
            return self.elements
        line = torsional_line(rig) if motion == "torsional" else axial_line(rig)
        return auto_elements(line, self.accuracy, self.modes, self.mass)

    def axial_element_count(self, rig: Rig) -> int:
        """The ``N`` of ``rig``'s axial line when it is resolved in the runs:
        ``axial_elements``, or for ``"auto"`` the smallest ``N`` whose axial modes below
        :data:`AXIAL_REACH` ``sqrt(n psi)`` (at least one, at most ten) are all within
        ``accuracy`` of the continuum's (module docstring)."""
        if self.axial_elements != "auto":
            return self.axial_elements
        groups = rig.params(rpm=1.0, wob_kn=0.0)        # n and psi: the rig's, no point's
        line = axial_line(rig)
        reach = AXIAL_REACH * math.sqrt(groups.n * groups.psi)
        modes = int(np.sum(continuum_modes(line, 10).omega < reach))
        return auto_elements(line, self.accuracy, min(10, max(1, modes)), self.mass)
