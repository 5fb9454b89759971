"""A reduced line made dimensionless for the kernel: its units, its modes at unit inertia.

The torsional string (:class:`~drillsim.string.system.StringSystem`) and the axial line
(:class:`~drillsim.string.axial.AxialString`) both hand the kernel a Craig-Bampton
reduction in the paper's units, each kept mode scaled to a unit modal inertia, the
reduced stiffness diagonal (the static shapes and the fixed-interface modes are
orthogonal in stiffness; its coupling terms, zero but for round-off, are checked and
dropped): a :class:`ReducedLine`, on ``q = (u_b, eta_1, ..., eta_m)``,

    M = [[a, c^T], [c, 1]],   K = diag(k_b, w_1^2, ..., w_m^2),   D = k M + t_v K.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.linalg

from .reduction import Reduction

__all__ = ["MAX_MODES", "MAX_AXIAL_MODES", "RK4_RADIUS", "ROUNDOFF", "scaled", "ReducedLine"]

#: The most fixed-interface modes the kernel's torsional string keeps (the kernel's
#: ``STRING_MODES``; ``tests/test_string_kernel.py`` checks they agree).
MAX_MODES = 6
#: The most its axial line keeps (the kernel's ``AXIAL_MODES``): the axial modes that
#: matter reach past the bit's own axial frequency ``sqrt(n psi)`` (``docs/string.md``).
MAX_AXIAL_MODES = 12
#: The radius of the largest half-disc in the left half-plane inside RK4's stability
#: region (2.6156, computed along every ray; on the imaginary axis it is ``2 sqrt 2``,
#: on the real axis 2.785).
RK4_RADIUS = 2.6155
#: The relative size of the reduced stiffness's coupling terms (and of the modal
#: inertias' departure from 1) accepted as round-off.
ROUNDOFF = 1e-9


def scaled(reduction: Reduction, name: str, inertia: float, stiffness: float,
           most: int = MAX_MODES) -> tuple:
    """``(M, K, scale)``: the reduced inertia and stiffness over ``inertia`` and
    ``stiffness``, each mode scaled to a unit modal inertia (``(u_b, eta) = scale * q``).

    Refuses, naming ``name``, more than ``most`` modes, or a reduction whose
    stiffness is not diagonal or whose modes are not orthogonal in inertia (not one of
    :func:`~drillsim.string.reduction.craig_bampton`).
    """
    if reduction.modes > most:
        raise ValueError(f"{name}: {reduction.modes} modes kept; valid range: 0 <= modes <= "
                         f"{most} (the kernel's string state)")
    m = reduction.modes
    mass = reduction.mass / inertia
    rigidity = reduction.stiffness / stiffness
    scale = np.concatenate([[1.0], 1.0 / np.sqrt(np.diag(mass)[1:])])
    mass = scale[:, None] * mass * scale[None, :]
    rigidity = scale[:, None] * rigidity * scale[None, :]
    off = rigidity - np.diag(np.diag(rigidity))
    if np.abs(off).max(initial=0.0) > ROUNDOFF * np.abs(np.diag(rigidity)).max():
        raise ValueError(f"{name}: the reduced stiffness is not diagonal (not a Craig-Bampton "
                         "reduction of string.craig_bampton)")
    if np.abs(mass[1:, 1:] - np.eye(m)).max(initial=0.0) > ROUNDOFF:
        raise ValueError(f"{name}: the kept modes are not orthogonal in inertia (not a "
                         "Craig-Bampton reduction of string.craig_bampton)")
    return mass, rigidity, scale


@dataclasses.dataclass(frozen=True, eq=False)
class ReducedLine:
    """A reduced line in the paper's units (module docstring): what the torsional string
    and the axial line share.

    Attributes
    ----------
    reduction : Reduction
    mass : float
        ``a``: the bit's reduced inertia (or mass) over the body's.
    stiffness : float
        ``k_b``: the bit's reduced stiffness in the paper's units.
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
        """The undamped natural frequencies of the reduced line in the paper's time,
        ascending (the bit's contact left out; 0 for a rigid line's motion)."""
        M, K, _ = self.matrices()
        return np.sqrt(np.clip(scipy.linalg.eigh(K, M, eigvals_only=True), 0.0, None))

    def eigenvalues(self) -> np.ndarray:
        """The roots ``s`` of the damped reduced line (the contact left out)."""
        M, K, D = self.matrices()
        n = len(M)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -np.linalg.solve(M, K)
        A[n:, n:] = -np.linalg.solve(M, D)
        return np.linalg.eigvals(A)

    def step_limit(self) -> float:
        """The largest RK4 step the line alone is stable at: :data:`RK4_RADIUS` over the
        largest root's modulus (the kept modes' highest frequency bounds the step; ``inf``
        for a rigid line without damping)."""
        fastest = float(np.abs(self.eigenvalues()).max())
        return RK4_RADIUS / fastest if fastest > 0.0 else np.inf

    def line_values(self, most: int) -> list:
        """``a``, ``k_b``, ``1 / (a - c.c)``, ``k``, ``t_v``, the couplings and the squared
        frequencies, each padded with zeros to ``most`` modes: the kernel's slots of the
        line (its system's ``kernel_values``)."""
        pad = np.zeros(most - self.modes)
        schur = 1.0 / (self.mass - float(self.coupling @ self.coupling))
        return ([self.mass, self.stiffness, schur, self.mud, self.internal]
                + list(np.concatenate([self.coupling, pad]))
                + list(np.concatenate([self.squared_frequencies, pad])))

    def energy(self, q: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """``q'^T M q' / 2 + q^T K q / 2``: the line's energy about nominal drilling, for
        coordinates and rates of shape ``(modes + 1,)`` or ``(modes + 1, samples)``."""
        M, K, _ = self.matrices()
        q, rates = np.asarray(q, float), np.asarray(rates, float)
        return 0.5 * (np.einsum("i...,ij,j...->...", rates, M, rates)
                      + np.einsum("i...,ij,j...->...", q, K, q))

    def along(self, q: np.ndarray) -> np.ndarray:
        """The chain's nodes' deviations (angle or position, or their rates, top to bottom,
        a held top's left out) from ``q`` (or ``q'``), shape ``(modes + 1,)`` or
        ``(modes + 1, samples)``."""
        return self.reduction.transform @ (self.scale.reshape(-1, *[1] * (np.ndim(q) - 1))
                                           * np.asarray(q, float))
