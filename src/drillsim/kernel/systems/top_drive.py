"""The full model driven by a top drive: a second inertia above the string, under a controller.

The paper's string is turned at its top at exactly ``omega0``.  Here the top is an
inertia ``J`` (``j = J / I``) turned by a motor whose torque a speed controller sets
(``docs/control.md``).  The system's own states are

``x0``
    the top's angle less ``omega0 tau``, offset as ``phi`` is, so that the string's
    (surface) torque is ``T_s = T0 + x0 - phi``;
``x1``
    the top's speed less ``omega0``;
``x2``
    the integral ``z`` of the controller's error (0 at nominal drilling);
``x3``
    the motor's work ``int T_m (omega0 + x1)``.

With the bit's contact from :mod:`.drilling` (``n Delta`` by angle, (2.12)):

    phi''  = x0 - phi - n Delta + beta lam g             (2.11) with the top moving
    j x1'  = T_m - T_s                                    the top drive
    e      = (omega_ref - omega0) - x1 - kt (T_s - T0)    the error, speed and torque
    T_m    = clip(T0 + kp e + ki z, -T_lim, T_lim)        the motor torque
    z'     = e + (T_m - T0 - kp e - ki z) / kp            back-calculation anti-windup

so that ``x0 = x1 = x2 = 0`` is the nominal equilibrium and ``j -> 0``,
``kp -> inf`` the paper's model (:mod:`.full`).  A torsional stick of the bit is not
solved in closed form here (the top keeps moving): it is integrated, with the bit's
``X`` and ``Theta`` frozen (2.17)-(2.18), and ends at the event "the net torque
``T_s - T0 + r`` on the bit becomes positive" (``r`` the frozen reaction).  Where the
motor reaches its torque limit the vector field has a kink: the slot of the kinks
(``SLOT_CUTOFF``) cuts the step there.

The vector field, the record and the event values are compiled calls.  None of this
module's code is in the kernel of the paper's systems: the kernel is compiled once per
kernel (``drillsim._jit.per_system``), the top drive's with its state of 12
(:data:`~drillsim.kernel.layout.NSTATE_TOP_DRIVE`).
"""

import math

import numpy as np

from ..._jit import njit, njit_inline
from ..contact import friction_g, stick_reaction
from ..layout import (AXIAL_STICK, P_BETA, P_J, P_KI, P_KP, P_KT, P_LAM, P_OMEGA0, P_SCHEDULE,
                      P_T0, P_TLIM, P_V0, TORSIONAL_STICK)
from ..table import table

__all__ = ["command", "integral_rate", "limit_event", "motor", "rhs", "sample", "events",
           "stick_margin"]


@njit_inline
def command(p, tab, t, twist, speed, integral):
    """``(T_m, T_unsat, e)``: the controller's motor torque (limited), its output before
    the limit and its error, given the surface torque's deviation ``twist = T_s - T0``,
    the top's speed less ``omega0`` and the controller's integral ``z`` (module
    docstring).  The controller of every system with a top drive (the lumped one here,
    the driven string's of :mod:`.driven_string`)."""
    error = -speed - p[P_KT] * twist
    if p[P_SCHEDULE] != 0.0:
        error += table(tab, p, t)[0] - p[P_OMEGA0]
    unsat = p[P_T0] + p[P_KP] * error + p[P_KI] * integral
    limit = p[P_TLIM]
    torque = unsat
    if torque > limit:
        torque = limit
    elif torque < -limit:
        torque = -limit
    return torque, unsat, error


@njit_inline
def integral_rate(p, torque, unsat, error):
    """``z' = e + (T_m - T_unsat) / kp``: the integral with back-calculation anti-windup."""
    dz = error
    if torque != unsat:
        dz += (torque - unsat) / p[P_KP]
    return dz


@njit_inline
def limit_event(p, unsat, side):
    """The kink slot's value: the controller's output reaching the torque limit (``side``
    +1 from inside the limit, -1 from beyond it; ``inf`` without one)."""
    limit = p[P_TLIM]
    if limit < math.inf:
        return side * (limit - abs(unsat))
    return np.inf


@njit_inline
def motor(p, tab, t, y):
    """``(T_m, T_unsat, e, T_s)``: the motor torque (limited), the controller's output before
    the limit, the error and the surface torque, at ``(t, y)``."""
    twist = y[8] - y[2]
    surface = p[P_T0] + y[8] - y[2]
    torque, unsat, error = command(p, tab, t, twist, y[9], y[10])
    return torque, unsat, error, surface


@njit
def rhs(mode, axial, p, tab, t, y, nD):
    """The derivatives of the state (:data:`~drillsim.kernel.layout.NSTATE_TOP_DRIVE`) given the
    axial part ``axial = (u', u'', g, torque)`` (:func:`.drilling.axial`)."""
    torque_m, unsat, error, surface = motor(p, tab, t, y)
    dz = integral_rate(p, torque_m, unsat, error)
    omega0 = p[P_OMEGA0]
    top = ((torque_m - surface) / p[P_J], dz, torque_m * (omega0 + y[9]))
    if mode == TORSIONAL_STICK:
        # (2.17)-(2.18): X and Theta frozen; the deviations fall at v0 and omega0
        return (-p[P_V0], 0.0, -omega0, 0.0, omega0 * omega0,
                friction_g(AXIAL_STICK, nD, p[P_LAM]), nD, 0.0, y[9], top[0], top[1], top[2])
    d0, d1, g, torque_b = axial
    dphi = y[3]
    return (d0, d1, dphi, y[8] - y[2] - nD + p[P_BETA] * p[P_LAM] * g, dphi * dphi, g, nD,
            torque_b * (omega0 + dphi), y[9], top[0], top[1], top[2])


@njit
def sample(p, tab, t, y, bit_rows):
    """The recorded quantities: the bit's (``bit_rows``, :func:`.drilling.sample`) and the
    top's speed, the motor torque, the surface torque and the controller's integral."""
    torque_m, _, _, surface = motor(p, tab, t, y)
    return (bit_rows[0], bit_rows[1], bit_rows[2], bit_rows[3], bit_rows[4], bit_rows[5],
            bit_rows[6], bit_rows[7], bit_rows[8], bit_rows[9], bit_rows[10],
            p[P_OMEGA0] + y[9], torque_m, surface, y[10])


@njit_inline
def stick_margin(p, y, nD):
    """Positive while the bit stays stuck: ``phi - x0 - r``, the string's torque short of
    the frozen reaction ``r`` (:func:`drillsim.kernel.contact.stick_reaction`)."""
    return y[2] - y[8] - stick_reaction(p, nD)


@njit
def events(mode, p, tab, t, y, nD, side):
    """``(rotation, limit)`` event values: the bit speed reaching 0 (in a stick: the bit
    turning again, :func:`stick_margin`), and the controller's output reaching the torque
    limit (``side`` +1 from inside the limit, -1 from beyond it; ``inf`` without one)."""
    if mode == TORSIONAL_STICK:
        e_rotation = stick_margin(p, y, nD)
    else:
        e_rotation = y[3] + p[P_OMEGA0]
    return e_rotation, limit_event(p, motor(p, tab, t, y)[1], side)
