"""The reduced string as the kernel integrates it, in the paper's units.

A :class:`StringSystem` is a Craig-Bampton :class:`~drillsim.string.reduction.Reduction`
of the torsional line (top clamped: the paper's stiff drive) made dimensionless by the
paper's ``I`` (the body), ``C`` (the line's series stiffness) and time ``sqrt(I/C)``, its
modes scaled to a unit modal inertia, so that the bit's coordinate is the paper's
``phi`` and the kernel's system (:mod:`drillsim.kernel.systems.string`) reads

    M = [[a, c^T], [c, 1]],   K = diag(k_b, w_1^2, ..., w_m^2),   D = k M + t_v K

on ``q = (phi, eta_1, ..., eta_m)`` (``docs/string.md``, "The bit on the string").  The
reduced stiffness is diagonal because the static shapes and the fixed-interface modes are
orthogonal in stiffness; its coupling terms, zero but for round-off, are checked and
dropped.  This module gives the kernel its values (:meth:`StringSystem.kernel_values`),
the step the scheme is stable at (:meth:`StringSystem.step_limit`), and the string's
energy and motion along its length from a result.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .axial import AxialString
from .build import axial_line, torsional_line
from .chain import chain
from .reduction import Reduction, craig_bampton
from .scaled import MAX_AXIAL_MODES, MAX_MODES, RK4_RADIUS, ReducedLine, scaled

if TYPE_CHECKING:
    from ..field.rig import Rig

__all__ = ["StringSystem", "MAX_MODES", "RK4_RADIUS"]


@dataclasses.dataclass(frozen=True, eq=False)
class StringSystem(ReducedLine):
    """A reduced torsional string in the paper's units (module docstring).

    Build it with :meth:`of`.  Its attributes are a
    :class:`~drillsim.string.scaled.ReducedLine`'s (``mass`` the bit's reduced inertia
    over ``I``, 1 without pipe inertia; ``stiffness`` over ``C``, 1: the static shape
    carries the whole series compliance; ``mud`` and ``internal`` the mud's decay rate
    ``k sqrt(I/C)`` and the steel's retardation time ``t_v / sqrt(I/C)``), and:

    Attributes
    ----------
    top : numpy.ndarray
        ``s``: the top element's torque on ``q`` over ``C`` (the surface torque is
        ``T0 - s.(q + t_v q')``).
    axial : AxialString or None
        The axial line above the bit (``docs/string.md``, "The axial string"); None: the
        paper's constant hook load on the bit's own mass, (2.10).
    """

    top: np.ndarray
    axial: AxialString | None = None

    @classmethod
    def of(cls, reduction: Reduction, axial: Reduction | AxialString | None = None
           ) -> "StringSystem":
        """The system of a Craig-Bampton reduction of a torsional line with its top clamped
        and at most :data:`MAX_MODES` modes kept, and optionally of the axial line's
        (:class:`~drillsim.string.axial.AxialString`, or the reduction it is made of)."""
        V.instance("string", reduction, Reduction,
                   "a drillsim.string.Reduction (string.craig_bampton) or StringSystem")
        if axial is not None and not isinstance(axial, AxialString):
            axial = AxialString.of(axial)
        line = reduction.chain.line
        if line.motion != "torsional":
            raise ValueError(f"string: the reduction is of the {line.motion} line; the kernel's "
                             "string is the torsional one (the axial motion is the paper's "
                             "lumped equation)")
        if not line.top.is_clamped:
            raise ValueError("string: its top must be clamped (Top.clamped(): the reduction's "
                             "modes are the string's with its top held); a controlled top drive "
                             "goes on it as simulate(..., string=, top_drive=) (DrivenString)")
        inertia, stiffness = line.body, 1.0 / line.flexibility
        time = math.sqrt(inertia / stiffness)
        mass, rigidity, scale = scaled(reduction, "string", inertia, stiffness)
        K = reduction.chain.stiffness
        first = K[0, 0] + (K[0, 1] if len(K) > 1 else 0.0)     # the top element's stiffness
        top = first * reduction.transform[0] * scale / stiffness
        damping = line.damping
        return cls(reduction, float(mass[0, 0]), float(rigidity[0, 0]), mass[0, 1:].copy(),
                   np.diag(rigidity)[1:].copy(), damping.mud * time, damping.internal / time,
                   scale, top=top, axial=axial)

    @classmethod
    def of_rig(cls, rig: Rig, modes: int | None = None, axial: bool | None = None
               ) -> "StringSystem":
        """The system of ``rig``'s torsional string as its ``[string]`` table resolves it
        (:class:`~drillsim.string.settings.StringModel`: the chain's ``N``, its mass and
        damping), the top clamped, reduced to ``modes`` fixed-interface modes (default: as
        many as the chain's interior has, at most :data:`MAX_MODES`); with ``axial`` (default:
        the table's ``axial``) its axial line too, the top free under the hook load, on its
        own ``N`` (:meth:`~drillsim.string.settings.StringModel.axial_element_count`) reduced to as
        many modes as its interior has, at most
        :data:`~drillsim.string.scaled.MAX_AXIAL_MODES`."""
        model = getattr(rig, "string_model", None)
        if model is None:
            raise ValueError("rig: it has no [string] table (the paper's lumped string); add "
                             "one to resolve the string (docs/string.md)")
        axial = model.axial if axial is None else V.choice("axial", axial, (True, False))
        damping = model.damping(rig)
        full = chain(torsional_line(rig, damping=damping), model.element_count(rig), model.mass)
        interior = len(full.mass) - 1
        if modes is None:
            modes = min(MAX_MODES, interior)
        modes = V.integer("modes", modes, ge=0, le=min(MAX_MODES, interior),
                          valid=f"integer 0 <= modes <= {min(MAX_MODES, interior)}")
        if not axial:
            return cls.of(craig_bampton(full, modes))
        line = chain(axial_line(rig, damping=damping), model.axial_element_count(rig),
                     model.mass)
        return cls.of(craig_bampton(full, modes),
                      axial=craig_bampton(line, min(MAX_AXIAL_MODES, len(line.mass) - 1)))

    def step_limit(self) -> float:
        """The largest RK4 step the string alone is stable at
        (:meth:`~drillsim.string.scaled.ReducedLine.step_limit`: the kept modes' highest
        frequency bounds it), the axial line's too."""
        limit = super().step_limit()
        return limit if self.axial is None else min(limit, self.axial.step_limit())

    def kernel_values(self) -> tuple:
        """The values of the kernel's string slots, in the order of
        ``drillsim.kernel.layout.STRING_SLOTS``: the line's
        (:meth:`~drillsim.string.scaled.ReducedLine.line_values`, padded to
        :data:`MAX_MODES` modes) and the surface torque's coefficients, padded likewise
        (the axial line's are its own,
        :meth:`~drillsim.string.axial.AxialString.kernel_values`)."""
        pad = np.zeros(MAX_MODES - self.modes)
        values = self.line_values(MAX_MODES) + list(np.concatenate([self.top, pad]))
        return tuple(float(v) for v in values)

    def exit_angle(self, reaction: float, omega0: float, state: np.ndarray) -> float:
        """The bit's ``phi`` at a torsional stick exit: where the torque holding the bit vanishes.

        In a stick the torque that holds the bit is ``lambda = c.r_e - r_0`` with the
        contact frozen at its reaction (``docs/string.md``, "The bit on the string"); it
        ends the stick when it reaches 0.  With the bit at rest (``phi' = -omega0``) it is
        linear in ``phi``, and zero at

            k_b phi = reaction - k_b t_v phi' - c.r_e - k (a phi' + c.eta'),
            r_j = -w_j^2 (eta_j + t_v eta_j') - k (c_j phi' + eta_j'),

        which for the paper's string (``k_b = a = 1``, no mode, no damping) is
        ``phi = reaction``, the paper's (2.17)-(2.18).

        Parameters
        ----------
        reaction : float
            The contact's frozen term ``-n Delta + beta lam g`` (the axial stick's ``g``).
        omega0 : float
            The nominal speed (the bit at rest: ``phi' = -omega0``).
        state : array_like, shape (2 m,)
            The kept modes' coordinates then their rates (``simulate``'s
            ``string_state0``).
        """
        m = self.modes
        state = np.asarray(state, dtype=float)
        eta, rates = state[:m], state[m:2 * m]
        dphi = -omega0
        forces = (-self.squared_frequencies * (eta + self.internal * rates)
                  - self.mud * (self.coupling * dphi + rates))
        held = (reaction - self.stiffness * self.internal * dphi - float(self.coupling @ forces)
                - self.mud * (self.mass * dphi + float(self.coupling @ rates)))
        return held / self.stiffness
