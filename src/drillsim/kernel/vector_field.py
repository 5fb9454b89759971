"""The vector fields of the kernel: the delayed term, the friction, the right-hand side.

In the deviation variables of (2.10)-(2.11), with ``n Delta = delta - (W0 - lam)`` the
excess of the bit's depth of cut (2.19) over its nominal value,

    u''   = psi (lam g - n Delta)
    phi'' = -phi - n Delta + beta lam g
    n Delta = n [(u - u_d) - (v0/omega0)(phi - phi_d)]

where ``u_d, phi_d`` are ``u, phi`` where the angle was ``Theta - 2 pi / n`` (using
(2.12), ``v0 (tau_n - tau_n0) = -(v0/omega0)(phi - phi_d)``).  Written this way the
nominal equilibrium ``u = u' = phi = phi' = 0`` gives exactly zero right-hand sides.

Each concern dispatches on the model (:class:`~drillsim.kernel.layout.Model`) in one
place: :func:`delayed_term` (the delayed point: by angle, by time for ``DELAY``, none
for ``REDUCED``), :func:`rhs` (the four vector fields), :func:`delay_key` and
:func:`switch_key` (how the history is keyed).
"""

import numpy as np

from .. import history as hb
from .._jit import njit, njit_inline
from .contact import averaged_forces, averaged_reaction, bit_forces
from .layout import (AXIAL_STICK, DELAY, FULL, P_BETA, P_DTHETA, P_KAPPA, P_LAM, P_MODEL, P_N,
                     P_OMEGA0, P_PSI, P_TAU_N0, P_TDX, P_TX0, P_V0, P_WC, REDUCED, ROTATION)

__all__ = ["table", "law", "theta_of", "delay_key", "switch_key", "delayed_term",
           "delayed_lookup", "rhs"]


@njit_inline
def table(tab, p, x):
    """Value and slope at ``x`` of the uniform cubic-Hermite table ``tab`` (clamped)."""
    m = tab.shape[0]
    dx = p[P_TDX]
    r = (x - p[P_TX0]) / dx
    if r <= 0.0:
        return tab[0, 0], tab[0, 1]
    if r >= m - 1:
        return tab[m - 1, 0], tab[m - 1, 1]
    j = int(r)
    s = r - j
    return (hb.hermite(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s),
            hb.hermite_slope(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s))


@njit_inline
def law(tab, p, omega):
    """Reduced model: the averaged friction ``<g>(omega)``, zero at and above the cutoff."""
    if omega >= p[P_WC]:
        return 0.0
    return table(tab, p, omega)[0]


@njit_inline
def theta_of(p, t, phi):
    """The bit angle ``Theta = omega0 tau + phi``."""
    return p[P_OMEGA0] * t + phi


@njit_inline
def delay_key(p, tab, t, phi):
    """Key of the delayed point in the history: an angle, or a time for ``DELAY``."""
    if p[P_MODEL] == DELAY:
        return t - table(tab, p, t)[0]
    return p[P_OMEGA0] * t + phi - p[P_DTHETA]


@njit_inline
def switch_key(p, t, phi):
    """Key under which a switch at ``(t, phi)`` is remembered (see :func:`delay_key`)."""
    if p[P_MODEL] == DELAY:
        return t
    return theta_of(p, t, phi)


@njit_inline
def delayed_term(H, hidx, p, tab, t, u, phi):
    """``(n Delta, s)``: the depth-of-cut excess and the delayed time.

    ``s`` is NaN when the delayed point is outside the stored history.  The reduced
    model has no delayed term (``(0, t)``; the history is not read).
    """
    model = p[P_MODEL]
    if model == REDUCED:
        return 0.0, t
    cap = H.shape[0]
    if model == DELAY:
        h = table(tab, p, t)[0]
        a = t - h
        r0 = hb.locate(H, hidx, hb.T, a)
        if r0 < 0:
            return 0.0, np.nan
        r1 = hb.wrap(r0 + 1, cap)
        dtk = H[r1, hb.T] - H[r0, hb.T]
        s = (a - H[r0, hb.T]) / dtk if dtk > 0.0 else 1.0
        u_d = hb.hermite(H[r0, hb.U], H[r1, hb.U], H[r0, hb.DU], H[r1, hb.DU], dtk, s)
        return p[P_N] * (p[P_V0] * (h - p[P_TAU_N0]) + u - u_d), a
    a = p[P_OMEGA0] * t + phi - p[P_DTHETA]
    r0 = hb.locate(H, hidx, hb.THETA, a)
    if r0 < 0:
        return 0.0, np.nan
    r1 = hb.wrap(r0 + 1, cap)
    s = hb.invert_theta(H, r0, p[P_OMEGA0], a)
    dtk = H[r1, hb.T] - H[r0, hb.T]
    u_d = hb.hermite(H[r0, hb.U], H[r1, hb.U], H[r0, hb.DU], H[r1, hb.DU], dtk, s)
    phi_d = hb.hermite(H[r0, hb.PHI], H[r1, hb.PHI], H[r0, hb.DPHI], H[r1, hb.DPHI], dtk, s)
    nD = p[P_N] * ((u - u_d) - p[P_KAPPA] * (phi - phi_d))
    return nD, H[r0, hb.T] + s * dtk


@njit
def delayed_lookup(H, hidx, p, tab, t, u, phi):
    """:func:`delayed_term` as a compiled call (for the rare lookups outside a step)."""
    return delayed_term(H, hidx, p, tab, t, u, phi)


@njit_inline
def rhs(mode, p, tab, t, u, du, phi, dphi, nD):
    """Right-hand side in mode ``mode`` at ``(t; u, u', phi, phi')`` given ``n Delta``.

    Returns the derivatives of ``(u, u', phi, phi', Q2, Qg, Qd, Qp)`` as a tuple: the
    state, and the running integrals ``Q2 = int phi'^2``, ``Qg = int g``,
    ``Qd = int n Delta`` and ``Qp = int (torque on bit) Theta'``.
    """
    model = p[P_MODEL]
    lam = p[P_LAM]
    beta = p[P_BETA]
    if model == REDUCED:
        # (5.3)/(5.7): phi'' + phi = -(1 - beta) lam <g>(omega0 + phi'); the averaged depth
        # of cut is W0 - lam (1 - <g>) (5.2), its excess lam <g>
        gbar = law(tab, p, p[P_OMEGA0] + dphi)
        torque = averaged_forces(p, gbar)[2]
        return (0.0, 0.0, dphi, -phi + averaged_reaction(p, gbar), dphi * dphi, gbar,
                lam * gbar, torque * (p[P_OMEGA0] + dphi))
    g, _, _, torque = bit_forces(mode, p, nD)
    if mode == AXIAL_STICK:
        d0 = -p[P_V0]
        d1 = 0.0
    else:
        d0 = du
        d1 = p[P_PSI] * (lam * g - nD)
    if model == FULL:
        return (d0, d1, dphi, -phi - nD + beta * lam * g, dphi * dphi, g, nD,
                torque * (p[P_OMEGA0] + dphi))
    if model == ROTATION:
        speed, accel = table(tab, p, t)
        w = speed - p[P_OMEGA0]
        return (d0, d1, w, accel, w * w, g, nD, torque * speed)
    return (d0, d1, 0.0, 0.0, 0.0, g, nD, torque * p[P_OMEGA0])
