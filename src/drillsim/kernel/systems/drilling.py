"""What the three drilling systems share: the bit's axial dynamics (2.10) on the rock.

The full model and its two imposed variants (:mod:`.full`, :mod:`.rotation`,
:mod:`.delay`) move the bit axially under the contact law (:mod:`drillsim.kernel.contact`), with the
depth of cut from the delayed state; they differ in how the bit turns and in how the
delay is found.  Here: the axial equation in each mode, the delayed term and the
history's keys by angle (2.12) (the full model and the imposed rotation), the record,
the events of the axial slots and of bouncing, and a torsional stick with X and Theta
frozen (2.17)-(2.18).
"""

import numpy as np

from ... import history as hb
from ..._jit import njit_inline
from ..contact import axial_mode_at_rest, bit_forces, friction_g, stick_margins, stick_reaction
from ..layout import (AXIAL_STICK, P_D0, P_DTHETA, P_KAPPA, P_LAM, P_N, P_OMEGA0, P_PSI, P_V0,
                      SLIP_DOWN, SLIP_UP, TORSIONAL_STICK)

__all__ = ["theta_of", "axial", "delayed_term_by_angle", "angle_key", "switch_angle", "sample",
           "axial_events", "stick_motion", "stick_exit_mode", "torsional_reaction",
           "axial_start_mode"]


@njit_inline
def theta_of(p, t, phi):
    """The bit angle ``Theta = omega0 tau + phi``."""
    return p[P_OMEGA0] * t + phi


@njit_inline
def axial(mode, p, du, nD, held):
    """``(u', u'', g, torque)``: the axial equation (2.10) in ``mode`` and the contact's
    friction and torque on bit; in axial stick ``X' = 0`` is held (``u' = -v0``), its
    friction that of the held bit's ``held`` (:func:`~drillsim.kernel.systems.held_excess`).
    ``u''`` is the contact's force on the bit's mass, which a string's axial line shares
    with its own (:mod:`.axial_line`)."""
    g, _, _, torque = bit_forces(mode, p, nD, held)
    if mode == AXIAL_STICK:
        d0 = -p[P_V0]
        d1 = 0.0
    else:
        d0 = du
        d1 = p[P_PSI] * (p[P_LAM] * g - nD)
    return d0, d1, g, torque


@njit_inline
def delayed_term_by_angle(H, hidx, p, t, u, phi):
    """``(n Delta, s)`` from the state one blade spacing back in angle (2.12).

    ``n Delta = n [(u - u_d) - (v0/omega0)(phi - phi_d)]`` with ``u_d, phi_d`` where the
    angle was ``Theta - 2 pi / n``, and ``s`` the delayed time (NaN when outside the
    stored history).
    """
    cap = H.shape[0]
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


@njit_inline
def angle_key(p, t, phi):
    """The history key of the delayed point: the angle one blade spacing back."""
    return p[P_OMEGA0] * t + phi - p[P_DTHETA]


@njit_inline
def switch_angle(p, t, phi):
    """The key under which a switch at ``(t, phi)`` is remembered: its angle."""
    return theta_of(p, t, phi)


@njit_inline
def sample(p, t, y, mode, nD, s, held):
    """The recorded quantities (rows ``R_*``): the state, the delay ``t - s``, and the
    contact's friction, depth of cut, weight and torque on bit (no top drive: its four
    rows NaN)."""
    g, delta, wob, torque = bit_forces(mode, p, nD, held)
    nan = np.nan
    return (t, y[0], y[1], y[2], y[3], t - s, g, delta, wob, torque, float(mode), nan, nan,
            nan, nan)


@njit_inline
def axial_events(mode, p, du, nD, held):
    """``(axial, upper, bounce)`` event values, positive inside ``mode`` (``inf``: inactive).

    Slip: ``X' = v0 + u'`` reaching 0; axial stick: its two bounds (2.15) on the held bit's
    ``held``; bouncing: the depth of cut ``delta = W0 - lam + n Delta`` reaching 0 (2.19),
    out of axial stick.
    """
    inf = np.inf
    e_axial = e_upper = e_bounce = inf
    if mode == SLIP_DOWN:
        e_axial = du + p[P_V0]
    elif mode == SLIP_UP:
        e_axial = -(du + p[P_V0])
    elif mode == AXIAL_STICK:
        e_axial, e_upper = stick_margins(held, p[P_LAM])
    if mode != TORSIONAL_STICK and mode != AXIAL_STICK:
        e_bounce = p[P_D0] + nD
    return e_axial, e_upper, e_bounce


@njit_inline
def stick_motion(p, y, nD, dts):
    """The state ``dts`` into a torsional stick (2.17)-(2.18) that was at ``y``.

    X and Theta are frozen, so ``u`` and ``phi`` fall at the rates ``v0`` and ``omega0``
    and the integrals grow at constant rates (no rotary work).
    """
    omega0 = p[P_OMEGA0]
    return (y[0] - p[P_V0] * dts, y[1], y[2] - omega0 * dts, y[3],
            y[4] + omega0 * omega0 * dts, y[5] + friction_g(AXIAL_STICK, nD, p[P_LAM]) * dts,
            y[6] + nD * dts) + y[7:]


@njit_inline
def stick_exit_mode(p, held):
    """The mode in which the bit turns again: axial stick or slip by (2.15) on the held
    bit's ``held``."""
    return axial_mode_at_rest(held, p[P_LAM])


@njit_inline
def torsional_reaction(p, nD):
    """The reaction frozen through a torsional stick (:func:`drillsim.kernel.contact.stick_reaction`)."""
    return stick_reaction(p, nD)


@njit_inline
def axial_start_mode(p, du, held):
    """The axial mode of an initial state: the sign of ``X' = v0 + u'``, (2.15) at 0 on the
    held bit's ``held``."""
    v0 = p[P_V0]
    if du > -v0:
        return SLIP_DOWN
    if du < -v0:
        return SLIP_UP
    return axial_mode_at_rest(held, p[P_LAM])
