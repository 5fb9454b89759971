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
import scipy.linalg

from .. import _validation as V
from .build import torsional_line
from .chain import chain
from .reduction import Reduction, craig_bampton

if TYPE_CHECKING:
    from ..field.rig import Rig

__all__ = ["StringSystem", "MAX_MODES", "RK4_RADIUS"]

#: The most fixed-interface modes the kernel's string keeps (the kernel's
#: ``STRING_MODES``; ``tests/test_string_kernel.py`` checks they agree).
MAX_MODES = 6
#: The radius of the largest half-disc in the left half-plane inside RK4's stability
#: region (2.6156, computed along every ray; on the imaginary axis it is ``2 sqrt 2``,
#: on the real axis 2.785).
RK4_RADIUS = 2.6155
#: The relative size of the reduced stiffness's coupling terms (and of the modal
#: inertias' departure from 1) accepted as round-off.
ROUNDOFF = 1e-9


@dataclasses.dataclass(frozen=True, eq=False)
class StringSystem:
    """A reduced torsional string in the paper's units (module docstring).

    Build it with :meth:`of`.

    Attributes
    ----------
    reduction : Reduction
    mass : float
        ``a``: the bit's reduced inertia over ``I`` (1 without pipe inertia; with it, the
        body and the pipe's inertia carried by the static shape).
    stiffness : float
        ``k_b``: the bit's reduced stiffness over ``C`` (1: the static shape carries the
        whole series compliance).
    coupling : numpy.ndarray
        ``c``: each kept mode's inertial coupling to the bit.
    squared_frequencies : numpy.ndarray
        ``w_j^2``: the kept fixed-interface modes' squared frequencies in the paper's time.
    mud, internal : float
        The mud's decay rate ``k sqrt(I/C)`` and the steel's retardation time
        ``t_v / sqrt(I/C)`` in the paper's time.
    top : numpy.ndarray
        ``s``: the top element's torque on ``q`` over ``C`` (the surface torque is
        ``T0 - s.(q + t_v q')``).
    scale : numpy.ndarray
        The reduction's coordinates from ``q``: ``(u_b, eta) = scale * q``.
    """

    reduction: Reduction
    mass: float
    stiffness: float
    coupling: np.ndarray
    squared_frequencies: np.ndarray
    mud: float
    internal: float
    top: np.ndarray
    scale: np.ndarray

    @classmethod
    def of(cls, reduction: Reduction) -> "StringSystem":
        """The system of a Craig-Bampton reduction of a torsional line with its top clamped
        and at most :data:`MAX_MODES` modes kept."""
        V.instance("string", reduction, Reduction,
                   "a drillsim.string.Reduction (string.craig_bampton) or StringSystem")
        line = reduction.chain.line
        if line.motion != "torsional":
            raise ValueError(f"string: the reduction is of the {line.motion} line; the kernel's "
                             "string is the torsional one (the axial motion is the paper's "
                             "lumped equation)")
        if not line.top.is_clamped:
            raise ValueError("string: its top must be clamped (Top.clamped(): the reduction's "
                             "modes are the string's with its top held); a controlled top drive "
                             "goes on it as simulate(..., string=, top_drive=) (DrivenString)")
        if reduction.modes > MAX_MODES:
            raise ValueError(f"string: {reduction.modes} modes kept; valid range: 0 <= modes <= "
                             f"{MAX_MODES} (the kernel's string state)")
        inertia, stiffness = line.body, 1.0 / line.flexibility
        time = math.sqrt(inertia / stiffness)
        m = reduction.modes
        mass = reduction.mass / inertia
        rigidity = reduction.stiffness / stiffness
        scale = np.concatenate([[1.0], 1.0 / np.sqrt(np.diag(mass)[1:])])
        mass = scale[:, None] * mass * scale[None, :]
        rigidity = scale[:, None] * rigidity * scale[None, :]
        off = rigidity - np.diag(np.diag(rigidity))
        if np.abs(off).max(initial=0.0) > ROUNDOFF * np.abs(np.diag(rigidity)).max():
            raise ValueError("string: the reduced stiffness is not diagonal (not a Craig-Bampton "
                             "reduction of string.craig_bampton)")
        if np.abs(mass[1:, 1:] - np.eye(m)).max(initial=0.0) > ROUNDOFF:
            raise ValueError("string: the kept modes are not orthogonal in inertia (not a "
                             "Craig-Bampton reduction of string.craig_bampton)")
        K = reduction.chain.stiffness
        first = K[0, 0] + (K[0, 1] if len(K) > 1 else 0.0)     # the top element's stiffness
        top = first * reduction.transform[0] * scale / stiffness
        damping = line.damping
        return cls(reduction, float(mass[0, 0]), float(rigidity[0, 0]), mass[0, 1:].copy(),
                   np.diag(rigidity)[1:].copy(), damping.mud * time, damping.internal / time,
                   top, scale)

    @classmethod
    def of_rig(cls, rig: Rig, modes: int | None = None) -> "StringSystem":
        """The system of ``rig``'s torsional string as its ``[string]`` table resolves it
        (:class:`~drillsim.string.settings.StringModel`: the chain's ``N``, its mass and
        damping), the top clamped, reduced to ``modes`` fixed-interface modes (default: as
        many as the chain's interior has, at most :data:`MAX_MODES`)."""
        model = getattr(rig, "string_model", None)
        if model is None:
            raise ValueError("rig: it has no [string] table (the paper's lumped string); add "
                             "one to resolve the string (docs/string.md)")
        line = torsional_line(rig, damping=model.damping(rig))
        full = chain(line, model.element_count(rig), model.mass)
        interior = len(full.mass) - 1
        if modes is None:
            modes = min(MAX_MODES, interior)
        modes = V.integer("modes", modes, ge=0, le=min(MAX_MODES, interior),
                          valid=f"integer 0 <= modes <= {min(MAX_MODES, interior)}")
        return cls.of(craig_bampton(full, modes))

    @property
    def modes(self) -> int:
        """How many fixed-interface modes are kept."""
        return len(self.coupling)

    def matrices(self) -> tuple:
        """``(M, K, D)`` on ``q`` in the paper's units, as the kernel integrates them."""
        m = self.modes
        M = np.eye(m + 1)
        M[0, 0] = self.mass
        M[0, 1:] = M[1:, 0] = self.coupling
        K = np.diag(np.concatenate([[self.stiffness], self.squared_frequencies]))
        return M, K, self.mud * M + self.internal * K

    def frequencies(self) -> np.ndarray:
        """The undamped natural frequencies of the reduced string in the paper's time,
        ascending (the bit's contact left out)."""
        M, K, _ = self.matrices()
        return np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))

    def eigenvalues(self) -> np.ndarray:
        """The roots ``s`` of the damped reduced string (the contact left out)."""
        M, K, D = self.matrices()
        n = len(M)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -np.linalg.solve(M, K)
        A[n:, n:] = -np.linalg.solve(M, D)
        return np.linalg.eigvals(A)

    def step_limit(self) -> float:
        """The largest RK4 step the string alone is stable at: :data:`RK4_RADIUS` over the
        largest root's modulus (the kept modes' highest frequency bounds the step)."""
        return RK4_RADIUS / float(np.abs(self.eigenvalues()).max())

    def kernel_values(self) -> tuple:
        """The values of the kernel's string slots, in the order of
        ``drillsim.kernel.layout.STRING_SLOTS``: ``a``, ``k_b``, ``1 / (a - c.c)``, ``k``,
        ``t_v``, the couplings, the squared frequencies and the surface torque's
        coefficients, each padded with zeros to :data:`MAX_MODES` modes."""
        pad = np.zeros(MAX_MODES - self.modes)
        schur = 1.0 / (self.mass - float(self.coupling @ self.coupling))
        values = ([self.mass, self.stiffness, schur, self.mud, self.internal]
                  + list(np.concatenate([self.coupling, pad]))
                  + list(np.concatenate([self.squared_frequencies, pad]))
                  + list(np.concatenate([self.top, pad])))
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

    def energy(self, q: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """``q'^T M q' / 2 + q^T K q / 2``: the string's energy about nominal drilling, for
        coordinates and rates of shape ``(modes + 1,)`` or ``(modes + 1, samples)``."""
        M, K, _ = self.matrices()
        q, rates = np.asarray(q, float), np.asarray(rates, float)
        return 0.5 * (np.einsum("i...,ij,j...->...", rates, M, rates)
                      + np.einsum("i...,ij,j...->...", q, K, q))

    def along(self, q: np.ndarray) -> np.ndarray:
        """The chain's nodes' deviations (angle or speed, top to bottom, the top's left out)
        from ``q`` (or ``q'``), shape ``(modes + 1,)`` or ``(modes + 1, samples)``."""
        return self.reduction.transform @ (self.scale.reshape(-1, *[1] * (np.ndim(q) - 1))
                                           * np.asarray(q, float))
