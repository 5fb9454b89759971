"""The reduced string with a controlled top drive at its top, in the paper's units.

A :class:`DrivenString` is a :class:`~drillsim.string.system.StringSystem` (the string's
Craig-Bampton reduction with its top held) whose top is set free and given back as a
second boundary coordinate ``chi``: the top drive's angle, an inertia ``j = J / I``
turned by the motor of its speed controller (``docs/string.md``, "A top drive on the
string").  The fixed-interface modes are the same (they hold the bit and the top); the
top's static shape is ``1 - psi`` (``psi`` the bit's: a rigid turn of the whole string
twists nothing), so that the reduced matrices on ``(chi, phi, eta)`` are the string's
with one row and column more:

    M = [[m, d_0, d^T], [d_0, a, c^T], [d, c, 1]],   K = k_b [[1, -1], [-1, 1]] + diag(w^2),

``m`` the string's inertia carried by the top's static shape (the pipe's share at the top
node among it), ``d_0``, ``d`` its couplings.  This module gives the kernel its values
(:meth:`DrivenString.kernel_values`), the linear system with the controller
(:meth:`DrivenString.state_matrix`), the stable step (:meth:`DrivenString.step_limit`)
and the energy of a run.

It takes the top drive's values as numbers (its ``inertia``, ``kp``, ``ki``, ``kt``, read
from a :class:`drillsim.TopDrive`): the string's package stands beside the controller's,
not on it.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .chain import chain
from .line import Top
from .scaled import MAX_MODES, RK4_RADIUS, ROUNDOFF
from .system import StringSystem

if TYPE_CHECKING:
    from ..control.top_drive import TopDrive
    from ..result import SimulationResult

__all__ = ["DrivenString"]


@dataclasses.dataclass(frozen=True, eq=False)
class DrivenString:
    """A reduced string turned by a controlled top drive (module docstring).

    Build it with :meth:`of`.

    Attributes
    ----------
    string : StringSystem
        The string with its top held (its modes, couplings and surface torque).
    inertia, kp, ki, kt : float
        The top drive's ``j = J / I`` and the controller's gains (``docs/control.md``).
    top_mass : float
        ``m``: the string's inertia carried by the top's static shape, over ``I``.
    top_bit : float
        ``d_0``: its inertial coupling to the bit's coordinate.
    top_coupling : numpy.ndarray
        ``d``: its inertial coupling to each kept mode.
    """

    string: StringSystem
    inertia: float
    kp: float
    ki: float
    kt: float
    top_mass: float
    top_bit: float
    top_coupling: np.ndarray

    @classmethod
    def of(cls, string: StringSystem, top_drive: TopDrive) -> "DrivenString":
        """The string ``string`` with the controlled ``top_drive`` at its top.

        The string's chain is built again with its top free (its top node and that node's
        share of the pipe's inertia and of the mud's damping back), and the string's
        reduction extended by the top's static shape.
        """
        if top_drive.is_stiff:
            raise ValueError("top_drive: a stiff drive is the string's own clamped top "
                             "(StringSystem); a DrivenString needs a controlled top drive")
        held = string.reduction.chain
        line = held.line
        free = chain(line.replace(top=Top.free()), held.elements, held.mass_kind)
        inertia, stiffness = line.body, 1.0 / line.flexibility
        transform = string.reduction.transform * string.scale[None, :]
        full = np.zeros((len(free.mass), transform.shape[1] + 1))
        full[0, 0] = 1.0
        full[1:, 0] = 1.0 - transform[:, 0]
        full[1:, 1:] = transform
        mass = full.T @ free.mass @ full / inertia
        rigidity = full.T @ free.stiffness @ full / stiffness
        M, K, _ = string.matrices()
        expected = np.pad(K, ((1, 0), (1, 0)))
        expected[0, 0], expected[0, 1], expected[1, 0] = K[0, 0], -K[0, 0], -K[0, 0]
        scale = max(1.0, np.abs(K).max())
        if (np.abs(rigidity - expected).max() > ROUNDOFF * scale
                or np.abs(mass[1:, 1:] - M).max() > ROUNDOFF * max(1.0, np.abs(M).max())):
            raise ValueError("string: its reduction is not the Craig-Bampton reduction of its "
                             "chain with the top held (string.craig_bampton)")  # pragma: no cover
        return cls(string, float(top_drive.inertia), float(top_drive.kp), float(top_drive.ki),
                   float(top_drive.kt), float(mass[0, 0]), float(mass[0, 1]),
                   mass[0, 2:].copy())

    @property
    def modes(self) -> int:
        """How many fixed-interface modes are kept."""
        return self.string.modes

    def frequencies(self) -> np.ndarray:
        """The string's undamped natural frequencies with its top held, in the paper's time
        (:meth:`StringSystem.frequencies`): the modes the reduction keeps."""
        return self.string.frequencies()

    def matrices(self) -> tuple:
        """``(M, K, D)`` on ``(chi, phi, eta)`` in the paper's units, the top drive's inertia
        ``j`` in ``M`` (``D = k (M - j e_t e_t^T) + t_v K``: the mud does not reach the
        top drive)."""
        s = self.string
        m = s.modes
        M0, K0, _ = s.matrices()
        M = np.zeros((m + 2, m + 2))
        M[1:, 1:] = M0
        M[0, 0] = self.top_mass
        M[0, 1] = M[1, 0] = self.top_bit
        M[0, 2:] = M[2:, 0] = self.top_coupling
        K = np.zeros((m + 2, m + 2))
        K[1:, 1:] = K0
        K[0, 0], K[0, 1], K[1, 0] = K0[0, 0], -K0[0, 0], -K0[0, 0]
        D = s.mud * M + s.internal * K
        M[0, 0] += self.inertia
        return M, K, D

    def surface_row(self) -> np.ndarray:
        """``sigma``: the surface torque's deviation is ``T_s - T0 = -sigma.(x + t_v x')`` on
        ``x = (chi, phi, eta)`` (the top element's torque)."""
        top = self.string.top
        return np.concatenate([[-top[0]], top])

    def state_matrix(self, held: bool = False) -> np.ndarray:
        """The linear string with its top drive on ``(x, x', z)``, ``x = (chi, phi, eta)``:
        the contact left out, the controller inside its torque limit and without schedule.

        ``held``: the bit held (``phi = phi' = 0``, its row and column dropped), as in a
        torsional stick.
        """
        M, K, D = self.matrices()
        n = len(M)
        sigma = self.surface_row()
        t_v = self.string.internal
        # the error e = -chi' + kt sigma.(x + t_v x') and the motor's kp e + ki z on chi
        error_x, error_v = self.kt * sigma, self.kt * t_v * sigma
        error_v = error_v.copy()
        error_v[0] -= 1.0
        force_x, force_v = -K.copy(), -D.copy()
        force_x[0] += self.kp * error_x
        force_v[0] += self.kp * error_v
        keep = np.array([i for i in range(n) if not (held and i == 1)])
        k = len(keep)
        Mi = np.linalg.inv(M[np.ix_(keep, keep)])
        A = np.zeros((2 * k + 1, 2 * k + 1))
        A[:k, k:2 * k] = np.eye(k)
        A[k:2 * k, :k] = Mi @ force_x[np.ix_(keep, keep)]
        A[k:2 * k, k:2 * k] = Mi @ force_v[np.ix_(keep, keep)]
        A[k:2 * k, 2 * k] = Mi[:, 0] * self.ki
        A[2 * k, :k] = error_x[keep]
        A[2 * k, k:2 * k] = error_v[keep]
        return A

    def eigenvalues(self, held: bool = False) -> np.ndarray:
        """The roots ``s`` of :meth:`state_matrix` (the bit free, or held)."""
        return np.linalg.eigvals(self.state_matrix(held))

    def step_limit(self) -> float:
        """The largest RK4 step the string and its top drive are stable at: :data:`RK4_RADIUS`
        over the largest root's modulus, the bit free or held (a stiff controller's root
        ``-kp / j`` may be the fastest, or the string's highest kept mode), and the
        string's axial line's (:meth:`~drillsim.string.axial.AxialString.step_limit`)."""
        fastest = max(float(np.abs(self.eigenvalues(False)).max()),
                      float(np.abs(self.eigenvalues(True)).max()))
        limit = RK4_RADIUS / fastest if fastest > 0.0 else math.inf
        axial = self.string.axial
        return limit if axial is None else min(limit, axial.step_limit())

    def kernel_values(self) -> tuple:
        """The values of the kernel's string slots and then its driven string's
        (``drillsim.kernel.layout.STRING_SLOTS``, ``DRIVEN_STRING_SLOTS``): the string's
        (:meth:`StringSystem.kernel_values`), ``m``, ``d_0``, ``d`` (padded to six modes),
        the inverse of the boundary's Schur complement ``S`` (its top-top, top-bit and
        bit-bit entries), and for a held bit ``S``'s top-bit entry and the inverse of its
        top-top entry."""
        s = self.string
        c, d = s.coupling, self.top_coupling
        top = self.inertia + self.top_mass - float(d @ d)
        cross = self.top_bit - float(d @ c)
        bit = s.mass - float(c @ c)
        inverse = np.linalg.inv(np.array([[top, cross], [cross, bit]]))
        pad = np.zeros(MAX_MODES - s.modes)
        values = (list(s.kernel_values()) + [self.top_mass, self.top_bit]
                  + list(np.concatenate([d, pad]))
                  + [inverse[0, 0], inverse[0, 1], inverse[1, 1], cross, 1.0 / top])
        return tuple(float(v) for v in values)

    def top_angle(self, result: SimulationResult) -> np.ndarray:
        """``chi``, the top's angle less ``omega0 tau``, of a run on this string, from its
        recorded surface torque (the top element's, :meth:`surface_row`)."""
        s = self.string
        t_v = s.internal
        dchi = result.top_speed - result.params.omega0
        modal = s.top[1:] @ (result.modal[:s.modes] + t_v * result.modal_rates[:s.modes])
        deviation = result.surface_torque - result.params.T0
        # -(s_0 (phi - chi + t_v (phi' - chi')) + s_e.(eta + t_v eta')) = T_s - T0
        return result.phi + t_v * (result.dphi - dchi) + (modal + deviation) / s.top[0]

    def energy(self, result: SimulationResult) -> np.ndarray:
        """``v^T M v / 2 + w^T K w / 2`` along a run on this string: its energy about
        nominal drilling, the top drive's motion in it (:meth:`matrices`)."""
        m = self.modes
        chi = self.top_angle(result)
        x = np.vstack([chi, result.phi, result.modal[:m]])
        v = np.vstack([result.top_speed - result.params.omega0, result.dphi,
                       result.modal_rates[:m]])
        M, K, _ = self.matrices()
        return 0.5 * (np.einsum("i...,ij,j...->...", v, M, v)
                      + np.einsum("i...,ij,j...->...", x, K, x))
