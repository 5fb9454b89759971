"""The string's axial line as the kernel integrates it above the bit, in the paper's units.

An :class:`AxialString` is a Craig-Bampton :class:`~drillsim.string.reduction.Reduction`
of the axial line (:func:`~drillsim.string.build.axial_line`), its top free under the
hook load (the paper's, the default) or clamped (fed at ``v0``), made dimensionless by
the paper's ``M`` (the body's mass) and time ``sqrt(I/C)`` (the line's ``time_scale``),
its modes scaled to a unit modal mass, so that the bit's coordinate is the paper's ``u``
and the kernel's axial line (:mod:`drillsim.kernel.systems.axial_line`) reads

    M = [[a, c^T], [c, 1]],   K = diag(k_b, w_1^2, ..., w_m^2),   D = k M + t_v K

on ``q = (u, eta_1, ..., eta_m)``, the contact's force ``psi (lam g - n Delta)`` on the
bit's row (``docs/string.md``, "The axial string").  With the top free the bit's static
shape is the rigid line: ``k_b = 0`` (set exactly; the reduction has it to round-off) and
``a`` is the body's mass with the pipe's.  A :class:`~drillsim.string.StringSystem` carries
one as its ``axial`` (None: the paper's constant hook load on the bit's own mass).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .. import _validation as V
from .reduction import Reduction
from .scaled import MAX_AXIAL_MODES, ReducedLine, scaled

__all__ = ["AxialString"]

@dataclasses.dataclass(frozen=True, eq=False)
class AxialString(ReducedLine):
    """A reduced axial line in the paper's units (module docstring; its attributes are a
    :class:`~drillsim.string.scaled.ReducedLine`'s: ``mass`` the bit's reduced mass over
    ``M``, with the top free the whole line's; ``stiffness`` over ``M / time^2``, 0 with
    the top free).

    Build it with :meth:`of`.
    """

    @classmethod
    def of(cls, reduction: Reduction) -> "AxialString":
        """The axial line of a Craig-Bampton reduction of an axial line with its top free or
        clamped and at most :data:`~drillsim.string.scaled.MAX_AXIAL_MODES` modes kept."""
        V.instance("axial", reduction, Reduction,
                   "a drillsim.string.Reduction of the axial line (string.craig_bampton)")
        line = reduction.chain.line
        if line.motion != "axial":
            raise ValueError(f"axial: the reduction is of the {line.motion} line; give the "
                             "axial line's (string.axial_line)")
        if not (line.top.is_free or line.top.is_clamped):
            raise ValueError("axial: its top must be free (the hook load, Top.free()) or "
                             "clamped (Top.clamped())")
        time = line.time_scale
        mass, rigidity, scale = scaled(reduction, "axial", line.body, line.body / time ** 2,
                                       MAX_AXIAL_MODES)
        stiffness = 0.0 if line.top.is_free else float(rigidity[0, 0])
        damping = line.damping
        return cls(reduction, float(mass[0, 0]), stiffness, mass[0, 1:].copy(),
                   np.diag(rigidity)[1:].copy(), damping.mud * time, damping.internal / time,
                   scale)

    def kernel_values(self) -> tuple:
        """The values of the kernel's axial slots (``drillsim.kernel.layout.AXIAL_SLOTS``):
        :meth:`~drillsim.string.scaled.ReducedLine.line_values` padded to
        :data:`~drillsim.string.scaled.MAX_AXIAL_MODES` modes."""
        return tuple(float(v) for v in self.line_values(MAX_AXIAL_MODES))
