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
from .scaled import MAX_AXIAL_MODES, RK4_RADIUS, scaled

__all__ = ["AxialString"]

@dataclasses.dataclass(frozen=True, eq=False)
class AxialString:
    """A reduced axial line in the paper's units (module docstring).

    Build it with :meth:`of`.

    Attributes
    ----------
    reduction : Reduction
    mass : float
        ``a``: the bit's reduced mass over ``M`` (with the top free, the whole line's).
    stiffness : float
        ``k_b``: the bit's reduced stiffness over ``M / time^2`` (0 with the top free).
    coupling : numpy.ndarray
        ``c``: each kept mode's inertial coupling to the bit.
    squared_frequencies : numpy.ndarray
        ``w_j^2``: the kept fixed-interface modes' squared frequencies in the paper's time.
    mud, internal : float
        The mud's decay rate and the steel's retardation time in the paper's time.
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
    scale: np.ndarray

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

    def eigenvalues(self) -> np.ndarray:
        """The roots ``s`` of the damped reduced line (the contact left out; with the top
        free one root is 0, the rigid line)."""
        M, K, D = self.matrices()
        n = len(M)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -np.linalg.solve(M, K)
        A[n:, n:] = -np.linalg.solve(M, D)
        return np.linalg.eigvals(A)

    def step_limit(self) -> float:
        """The largest RK4 step the line alone is stable at (:data:`RK4_RADIUS` over the
        largest root's modulus; ``inf`` for a rigid line without damping)."""
        fastest = float(np.abs(self.eigenvalues()).max())
        return RK4_RADIUS / fastest if fastest > 0.0 else np.inf

    def kernel_values(self) -> tuple:
        """The values of the kernel's axial slots (``drillsim.kernel.layout.AXIAL_SLOTS``):
        ``a``, ``k_b``, ``1 / (a - c.c)``, ``k``,
        ``t_v``, the couplings and the squared frequencies padded with zeros to
        :data:`~drillsim.string.scaled.MAX_AXIAL_MODES` modes."""
        pad = np.zeros(MAX_AXIAL_MODES - self.modes)
        schur = 1.0 / (self.mass - float(self.coupling @ self.coupling))
        values = ([self.mass, self.stiffness, schur, self.mud, self.internal]
                  + list(np.concatenate([self.coupling, pad]))
                  + list(np.concatenate([self.squared_frequencies, pad])))
        return tuple(float(v) for v in values)

    def energy(self, q: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """``q'^T M q' / 2 + q^T K q / 2``: the line's energy about nominal drilling, for
        coordinates and rates of shape ``(modes + 1,)`` or ``(modes + 1, samples)``."""
        M, K, _ = self.matrices()
        q, rates = np.asarray(q, float), np.asarray(rates, float)
        return 0.5 * (np.einsum("i...,ij,j...->...", rates, M, rates)
                      + np.einsum("i...,ij,j...->...", q, K, q))

    def along(self, q: np.ndarray) -> np.ndarray:
        """The chain's nodes' deviations (position or speed, top to bottom) from ``q``
        (or ``q'``), shape ``(modes + 1,)`` or ``(modes + 1, samples)``."""
        return self.reduction.transform @ (self.scale.reshape(-1, *[1] * (np.ndim(q) - 1))
                                           * np.asarray(q, float))
