"""The string resolved along its length, turned at its top by a controlled top drive.

The string of :mod:`~drillsim.kernel.systems.string` (its bit's angle and fixed-interface modes) with its top no
longer stiff: the top's angle is a second boundary coordinate of the Craig-Bampton
reduction (``docs/string.md``, "A top drive on the string"), the top an inertia ``J``
(``j = J / I``) turned by the motor of the top drive's controller
(:func:`.top_drive.command`: the gains, the torque limit and its anti-windup, the
schedule, exactly as :mod:`~drillsim.kernel.systems.top_drive` has them).  On ``(chi, phi, eta)``, deviations
from nominal drilling in the paper's units, the reduced string with the top is

    [[j + m, d_0, d^T], [d_0, a, c^T], [d, c, 1]] (chi, phi, eta)''  =  (r_t, r_0, r_e)

with the string's twist ``w = (phi - chi, eta)`` (the string's stiffness and its
steel's damping act on the twist, the mud's damping on the absolute rates)::

    r_t = (T_m - T0) + k_b (w_0 + t_v w_0') - k (m chi' + d_0 phi' + d . eta')
    r_0 = -k_b (w_0 + t_v w_0') + F - k (d_0 chi' + a phi' + c . eta')
    r_j = -w_j^2 (eta_j + t_v eta_j') - k (d_j chi' + c_j phi' + eta_j')

(``m``, ``d_0``, ``d``: the string's inertia carried by the top's static shape and its
couplings to the bit and the modes; ``F`` the contact's torque about its nominal value).
Eliminating the modes (their block is the identity) leaves a 2 x 2 system on the
boundary ``(chi, phi)`` whose inverse is precomputed:

    (chi'', phi'') = S^-1 (r_t - d . r_e, r_0 - c . r_e),   eta'' = r_e - d chi'' - c phi''.

The controller reads the surface torque ``T_s = T0 - s.(w + t_v w')``, the top
element's torque (what a sensor at the top of the string measures).  With no pipe
inertia and no mode, ``m = d_0 = 0``, ``a = k_b = s = 1``: the lumped top drive of
:mod:`~drillsim.kernel.systems.top_drive`, its arithmetic arranged differently (``docs/string.md`` states by how
much the runs differ).

A torsional stick is integrated, the bit's row the constraint ``phi'' = 0``: the top and
the modes move with ``chi'' = (r_t - d . r_e) / (j + m - d.d)`` and
``eta'' = r_e - d chi''``, and the torque holding the bit is
``lambda = (d_0 - c.d) chi'' + c . r_e - r_0`` with the contact frozen at its reaction
(2.17)-(2.18): the stick ends when it reaches 0 (:func:`stick_margin`).

The state (:data:`~drillsim.kernel.layout.NSTATE_DRIVEN_STRING`) is the string's
(:mod:`~drillsim.kernel.systems.string`: its dissipation now with the top's rate) and, from ``y[TOP]`` on, the
top drive's four of :mod:`~drillsim.kernel.systems.top_drive`: ``chi``, ``chi'``, the controller's integral and
the motor's work ``int T_m (omega0 + chi')``, then the motor's work on the string about
nominal drilling ``W_m = int (T_m - T0) chi'``.  The energy
``E = v^T (M + j e_t e_t^T) v / 2 + w^T K w / 2`` (``v = (chi', phi', eta')``) obeys
``E(t) - E(0) = W + W_m - dissipation``.
"""


from ..._jit import njit, njit_inline
from ..contact import friction_g
from ..layout import (AXIAL_STICK, P_BETA, P_D_BIT, P_D_COUPLING, P_D_HELD_CROSS, P_D_HELD_INV,
                      P_D_INV_BIT, P_D_INV_CROSS, P_D_INV_TOP, P_D_MASS, P_LAM, P_OMEGA0,
                      P_S_COUPLING, P_S_INTERNAL, P_S_MUD, P_S_STIFFNESS, P_T0, P_V0,
                      AXIAL_DRIVEN_STRING, NSTATE_TORSIONAL, TORSIONAL_STICK)
from ..state import tail
from . import axial_line, string, top_drive
from .modal import coupled, less

__all__ = ["TOP", "AXIAL", "rhs", "sample", "events", "line_forces", "stop", "stick_margin",
           "surface_torque", "motor", "finite"]

#: Where the top drive's states start in the state
TOP = NSTATE_TORSIONAL
#: Where the axial block starts (:mod:`.axial_line`: the state's rest), and the block
AXIAL = AXIAL_DRIVEN_STRING
line_of = tail(AXIAL)
assert TOP == 22 and AXIAL == 27     # the literal slices below


@njit_inline
def top_coupled(p, values):
    """``d.values``: the top's couplings to the modes times ``values``."""
    return coupled(p, values, P_D_COUPLING)


@njit_inline
def twist(y):
    """``(w_0, w_0')``: the bit's twist from the top and its rate."""
    return y[2] - y[TOP], y[3] - y[TOP + 1]


@njit_inline
def surface_torque(p, y):
    """``T_s = T0 - s.(w + t_v w')``: the top element's torque on the string."""
    w, dw = twist(y)
    return p[P_T0] - string.top_twist(p, y, w, dw)


@njit_inline
def motor(p, tab, t, y):
    """``(T_m, T_unsat, e, T_s)`` of the top drive's controller (:func:`.top_drive.command`)
    on the string's surface torque, at ``(t, y)``."""
    w, dw = twist(y)
    deviation = -string.top_twist(p, y, w, dw)
    torque, unsat, error = top_drive.command(p, tab, t, deviation, y[TOP + 1], y[TOP + 2])
    return torque, unsat, error, p[P_T0] + deviation


@njit_inline
def forces(p, y, torque_m, nD, g):
    """``(r_t, r_0, r_e)``: the rows of the forces (module docstring) for the motor torque
    ``torque_m`` and the contact's ``g``."""
    w, dw = twist(y)
    dchi = y[TOP + 1]
    mud = p[P_S_MUD]
    rates = y[14:20]     # y[RATE:WORK], by literals (.string)
    modal = string.modal_forces(p, y)
    r_e = (modal[0] - mud * p[P_D_COUPLING] * dchi, modal[1] - mud * p[P_D_COUPLING + 1] * dchi,
           modal[2] - mud * p[P_D_COUPLING + 2] * dchi,
           modal[3] - mud * p[P_D_COUPLING + 3] * dchi,
           modal[4] - mud * p[P_D_COUPLING + 4] * dchi,
           modal[5] - mud * p[P_D_COUPLING + 5] * dchi)
    r_0 = string.bit_row(p, y, w, dw, nD, g) - mud * p[P_D_BIT] * dchi
    r_t = ((torque_m - p[P_T0]) + p[P_S_STIFFNESS] * (w + p[P_S_INTERNAL] * dw)
           - mud * (p[P_D_MASS] * dchi + p[P_D_BIT] * y[3] + top_coupled(p, rates)))
    return r_t, r_0, r_e


@njit_inline
def held_torque(p, r_t, r_0, r_e):
    """``(chi'', eta'', lambda)`` with the bit held (``phi'' = 0``): the top's and the modes'
    accelerations and the torque that holds the bit."""
    ddchi = (r_t - top_coupled(p, r_e)) * p[P_D_HELD_INV]
    dd = less(p, r_e, P_D_COUPLING, ddchi)
    holding = p[P_D_HELD_CROSS] * ddchi + coupled(p, r_e) - r_0
    return ddchi, dd, holding


@njit_inline
def dissipation(p, y):
    """``v^T D v``: the string's damping's power (:func:`.string.twisted_dissipation` and
    the mud's terms of the top's rate)."""
    dchi = y[TOP + 1]
    rates = y[14:20]     # y[RATE:WORK], by literals (.string)
    top = dchi * (p[P_D_MASS] * dchi + 2.0 * (p[P_D_BIT] * y[3] + top_coupled(p, rates)))
    return string.twisted_dissipation(p, y, y[3] - dchi) + p[P_S_MUD] * top


@njit_inline
def modal_accelerations(p, r_e, ddchi, ddphi):
    """``eta'' = r_e - d chi'' - c phi''``."""
    return less(p, less(p, r_e, P_D_COUPLING, ddchi), P_S_COUPLING, ddphi)


@njit
def rhs(mode, axial, p, tab, t, y, nD, motion):
    """The derivatives of the state (:data:`~drillsim.kernel.layout.NSTATE_DRIVEN_STRING`,
    with the axial line's block after it) given the axial part ``axial = (u', u'', g,
    torque)`` (:func:`.drilling.axial`) and the bit's axial motion ``(u'', block')``
    (:func:`drillsim.kernel.systems.axial_motion`)."""
    torque_m, unsat, error, _ = motor(p, tab, t, y)
    omega0 = p[P_OMEGA0]
    dchi = y[TOP + 1]
    rates = y[14:20]     # y[RATE:WORK], by literals (.string)
    power = dissipation(p, y)
    dz = top_drive.integral_rate(p, torque_m, unsat, error)
    work_m = (torque_m * (omega0 + dchi), (torque_m - p[P_T0]) * dchi)
    d0, _, g, torque_b = axial
    ddu, line = motion
    r_t, r_0, r_e = forces(p, y, torque_m, nD, g)
    if mode == TORSIONAL_STICK:
        # (2.17)-(2.18): X and Theta frozen; the bit's row is the constraint phi'' = 0,
        # the contact's friction the held bit's (``g`` of systems.held_excess)
        ddchi, dd, holding = held_torque(p, r_t, r_0, r_e)
        total = -nD + p[P_BETA] * p[P_LAM] * g + holding
        return ((-p[P_V0], 0.0, -omega0, 0.0, omega0 * omega0, g, nD, 0.0) + rates + dd
                + (y[3] * total, power, dchi, ddchi, dz) + work_m + line)
    dphi = y[3]
    b_t = r_t - top_coupled(p, r_e)
    b_0 = r_0 - coupled(p, r_e)
    ddchi = p[P_D_INV_TOP] * b_t + p[P_D_INV_CROSS] * b_0
    ddphi = p[P_D_INV_CROSS] * b_t + p[P_D_INV_BIT] * b_0
    dd = modal_accelerations(p, r_e, ddchi, ddphi)
    return ((d0, ddu, dphi, ddphi, dphi * dphi, g, nD, torque_b * (omega0 + dphi)) + rates + dd
            + (dphi * (-nD + p[P_BETA] * p[P_LAM] * g), power, dchi, ddchi, dz) + work_m + line)


@njit
def sample(p, tab, t, y, bit_rows):
    """The recorded quantities (:func:`.string.record`): the bit's, the top drive's (its
    speed, the motor torque, the surface torque and the controller's integral, as
    :func:`.top_drive.sample` has them), the modes' and the string's integrals, and the
    motor's work on the string about nominal drilling."""
    torque_m, _, _, surface = motor(p, tab, t, y)
    return string.record(y, bit_rows, (p[P_OMEGA0] + y[TOP + 1], torque_m, surface, y[TOP + 2]),
                         y[TOP + 4], line_of(y))


@njit_inline
def line_forces(p, y):
    """The axial line's forces (:func:`.axial_line.forces`) at the state ``y``."""
    return axial_line.forces(p, line_of(y), y[0], y[1])


@njit_inline
def stop(p, y):
    """The state with the bit stopped axially, ``X' = 0`` (:func:`.axial_line.stop`)."""
    return (y[0], -p[P_V0]) + y[2:27] + axial_line.stop(p, line_of(y), y[1])


@njit_inline
def stick_margin(p, tab, t, y, nD, held):
    """Positive while the bit stays stuck: the torque ``lambda`` that holds it with the
    contact frozen at its reaction (module docstring; ``held`` as in
    :func:`.string.stick_margin`)."""
    g = friction_g(AXIAL_STICK, held, p[P_LAM])
    torque_m = motor(p, tab, t, y)[0]
    r_t, r_0, r_e = forces(p, y, torque_m, nD, g)
    return held_torque(p, r_t, r_0, r_e)[2]


@njit
def events(mode, p, tab, t, y, nD, side, held):
    """``(rotation, limit)`` event values: the bit speed reaching 0 (in a stick: the bit
    turning again, :func:`stick_margin`), and the controller's output reaching the torque
    limit (:func:`.top_drive.limit_event`)."""
    if mode == TORSIONAL_STICK:
        e_rotation = stick_margin(p, tab, t, y, nD, held)
    else:
        e_rotation = y[3] + p[P_OMEGA0]
    return e_rotation, top_drive.limit_event(p, motor(p, tab, t, y)[1], side)


@njit_inline
def finite(y):
    """Whether the string's, the axial line's and the top's states are finite (below
    ``1e300``)."""
    return (string.modes_finite(y) and axial_line.finite(line_of(y)) and abs(y[TOP]) < 1e300
            and y[TOP + 1] == y[TOP + 1])
