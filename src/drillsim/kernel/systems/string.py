"""The full model's bit at the bottom of a string resolved along its length.

The torsional string is a Craig-Bampton reduction of its chain of elements
(:func:`drillsim.string.reduction.craig_bampton`, ``docs/string.md``): the bit's angle and the
first ``m <= STRING_MODES`` fixed-interface modes of the pipe (the bit held), the
static shapes kept whole, the top stiff (turning at ``omega0``).  In the paper's units
(inertias over ``I``, stiffnesses over ``C``, time ``tau``) and with each mode scaled to
a unit modal inertia, the reduced string is ``M q'' + D q' + K q = e_bit F`` with
``q = (phi, eta_1, ..., eta_m)`` about nominal drilling and

    M = [[a, c^T], [c, 1]],   K = diag(k_b, w_1^2, ..., w_m^2),   D = k M + t_v K

(``K`` diagonal: the static shapes and the fixed-interface modes are orthogonal in
stiffness; ``D`` the string's Rayleigh damping, ``k`` the mud's decay rate and ``t_v``
the steel's retardation time in the paper's time).  ``F = -n Delta + beta lam g`` is
the contact's torque about its nominal value (:mod:`.drilling`), acting on the bit's
coordinate only.  With the forces ``r = e_bit F - K (q + t_v q') - k M q'`` the
accelerations follow from ``M`` in closed form (its Schur complement ``a - c.c``):

    phi''   = (r_0 - c . r_e) / (a - c.c)
    eta_j'' = r_j - c_j phi''

With no mode kept and no pipe inertia, ``a = k_b = 1`` and the bit's equation is the
paper's (2.11), evaluated in the same order (:mod:`.full`).  A torsional stick is
integrated (the string keeps moving while the bit is held, as for the top drive): the
bit's row becomes the constraint ``phi'' = 0``, the modes move with ``eta_j'' = r_j``,
and the torque that holds the bit, ``lambda = c.r_e - r_0`` with the contact frozen
at its reaction (2.17)-(2.18), is the stick's event value: the stick ends when it
reaches 0 (the string's torque on the held bit overcomes the frozen reaction).  For
the paper's string ``lambda = phi - r`` (:func:`drillsim.kernel.contact.stick_reaction`).

The state (:data:`~drillsim.kernel.layout.NSTATE_STRING`) is the bit's and the
integrals, then from ``y[8]`` on the modes' coordinates and rates (``STRING_MODES``
each, the unused ones zero) and two integrals: the contact's work on the string
``W = int phi' F_total`` (``F_total`` the whole contact torque, the holding one in a
stick) and the dissipation ``int q'^T D q'``, so that the string's energy
``E = q'^T M q' / 2 + q^T K q / 2`` about nominal drilling obeys
``E(t) - E(0) = W - dissipation``.  The surface torque is
``T0 - s.(q + t_v q')``, ``s`` the top element's stiffness on ``q``.
"""

import numpy as np

from ..._jit import njit, njit_inline
from ..contact import friction_g
from ..layout import (AXIAL_STICK, AXIAL_STRING, P_BETA, P_LAM, P_OMEGA0, P_S_COUPLING,
                      P_S_INTERNAL, P_S_MASS, P_S_MUD, P_S_SCHUR, P_S_STIFFNESS, P_S_TOP,
                      P_S_W2, P_T0, P_V0, STRING_MODES, TORSIONAL_STICK)
from ..state import tail
from . import axial_line
from .modal import coupled, less

__all__ = ["ETA", "RATE", "WORK", "AXIAL", "modal_force", "modal_forces", "bit_row",
           "bit_force", "twisted_dissipation", "dissipation", "rhs", "top_twist",
           "surface_torque", "record", "sample", "events", "line_forces", "stop", "stick_margin",
           "modes_finite", "finite"]

#: Where the modes' coordinates, their rates and the two integrals start in the state
ETA = 8
RATE = ETA + STRING_MODES
WORK = RATE + STRING_MODES
#: Where the axial block starts (:mod:`.axial_line`: the state's rest), and the block
AXIAL = AXIAL_STRING
line_of = tail(AXIAL)
# the modal forces below are written out for six modes, and the slices of the state
# (here and in the stage of ``drillsim.kernel.systems.stage``) by their literal bounds
assert STRING_MODES == 6 and RATE == 14 and WORK == 20 and AXIAL == 22


@njit_inline
def modal_force(p, y, j):
    """``r_j = -w_j^2 (eta_j + t_v eta_j') - k (c_j phi' + eta_j')``: mode ``j``'s row of
    the string's elastic and damping forces."""
    rate = y[RATE + j]
    return (-p[P_S_W2 + j] * (y[ETA + j] + p[P_S_INTERNAL] * rate)
            - p[P_S_MUD] * (p[P_S_COUPLING + j] * y[3] + rate))


@njit_inline
def modal_forces(p, y):
    """The rows ``r_e`` of every mode (:func:`modal_force`)."""
    return (modal_force(p, y, 0), modal_force(p, y, 1), modal_force(p, y, 2),
            modal_force(p, y, 3), modal_force(p, y, 4), modal_force(p, y, 5))


@njit_inline
def bit_row(p, y, twist, twist_rate, nD, g):
    """``r_0 = -k_b (w + t_v w') - n Delta + beta lam g - k (a phi' + c.eta')``: the bit's
    row of the forces with the contact's ``F``, in the order of (2.11), for the bit's
    twist ``w`` from the top (``phi`` under the stiff top) and its rate; the mud's term
    on the string's absolute speeds."""
    rates = y[14:20]     # y[RATE:WORK] (numba slices a tuple by literals only)
    dphi = y[3]
    return (-(p[P_S_STIFFNESS] * (twist + p[P_S_INTERNAL] * twist_rate)) - nD
            + p[P_BETA] * p[P_LAM] * g - p[P_S_MUD] * (p[P_S_MASS] * dphi + coupled(p, rates)))


@njit_inline
def bit_force(p, y, nD, g):
    """The bit's row of the forces under the stiff top (:func:`bit_row`, the twist
    ``phi``)."""
    return bit_row(p, y, y[2], y[3], nD, g)


@njit_inline
def twisted_dissipation(p, y, twist_rate):
    """``k v^T M v + t_v w'^T K w'``: the string's damping's power, the mud's on the
    absolute rates ``v = (phi', eta')``, the steel's on the rates ``w'`` of the twist
    (``phi'`` less the top's speed, and ``eta'``)."""
    dphi = y[3]
    inertial = p[P_S_MASS] * dphi * dphi
    elastic = p[P_S_STIFFNESS] * twist_rate * twist_rate
    for j in range(STRING_MODES):
        rate = y[RATE + j]
        inertial += 2.0 * p[P_S_COUPLING + j] * dphi * rate + rate * rate
        elastic += p[P_S_W2 + j] * rate * rate
    return p[P_S_MUD] * inertial + p[P_S_INTERNAL] * elastic


@njit_inline
def dissipation(p, y):
    """``q'^T D q' = k q'^T M q' + t_v q'^T K q'``: the string's damping's power under the
    stiff top (:func:`twisted_dissipation`)."""
    return twisted_dissipation(p, y, y[3])


@njit
def rhs(mode, axial, p, y, nD, motion):
    """The derivatives of the state (:data:`~drillsim.kernel.layout.NSTATE_STRING`, with the
    axial line's block after it) given the axial part ``axial = (u', u'', g, torque)``
    (:func:`.drilling.axial`) and the bit's axial motion ``(u'', block')``
    (:func:`drillsim.kernel.systems.axial_motion`: the paper's ``u''`` and no block, or the
    axial line's :func:`.axial_line.rates`)."""
    forces = modal_forces(p, y)
    on_modes = coupled(p, forces)
    omega0 = p[P_OMEGA0]
    rates = y[14:20]     # y[RATE:WORK] (numba slices a tuple by literals only)
    power = dissipation(p, y)
    d0, _, g, torque_b = axial
    ddu, line = motion
    if mode == TORSIONAL_STICK:
        # (2.17)-(2.18): X and Theta frozen; the bit's row is the constraint phi'' = 0,
        # the contact's friction the held bit's (``g`` of systems.held_excess)
        holding = on_modes - bit_force(p, y, nD, g)
        total = -nD + p[P_BETA] * p[P_LAM] * g + holding
        return ((-p[P_V0], 0.0, -omega0, 0.0, omega0 * omega0, g, nD, 0.0) + rates + forces
                + (y[3] * total, power) + line)
    dphi = y[3]
    ddphi = (bit_force(p, y, nD, g) - on_modes) * p[P_S_SCHUR]
    return ((d0, ddu, dphi, ddphi, dphi * dphi, g, nD, torque_b * (omega0 + dphi)) + rates
            + less(p, forces, P_S_COUPLING, ddphi)
            + (dphi * (-nD + p[P_BETA] * p[P_LAM] * g), power) + line)


@njit_inline
def top_twist(p, y, twist, twist_rate):
    """``s.(w + t_v w')``: the top element's twist torque on ``w = (twist, eta)``, the bit's
    twist from the top and the modes (``T_s - T0 = -top_twist``)."""
    t_v = p[P_S_INTERNAL]
    total = p[P_S_TOP] * (twist + t_v * twist_rate)
    for j in range(STRING_MODES):
        total += p[P_S_TOP + 1 + j] * (y[ETA + j] + t_v * y[RATE + j])
    return total


@njit_inline
def surface_torque(p, y):
    """``T0 - s.(q + t_v q')``: the torque the stiff top applies to the string."""
    return p[P_T0] - top_twist(p, y, y[2], y[3])


@njit_inline
def record(y, bit_rows, top_rows, top_work, line):
    """The recorded quantities of a string: the bit's (``bit_rows``,
    :func:`.drilling.sample`), the top drive's four (``top_rows``: its speed, the motor
    torque, the surface torque, the controller's integral), the modes' coordinates and
    rates, the contact's work on the string and its dissipation, the motor's work on the
    string ``top_work``, and the axial block ``line``."""
    return bit_rows[:11] + top_rows + y[8:22] + (top_work,) + line     # y[ETA:WORK + 2]


@njit
def sample(p, t, y, bit_rows):
    """The recorded quantities (:func:`record`), the stiff top's rows the surface torque
    and NaN."""
    nan = np.nan
    return record(y, bit_rows, (nan, nan, surface_torque(p, y), nan), nan, line_of(y))


@njit_inline
def line_forces(p, y):
    """The axial line's forces (:func:`.axial_line.forces`) at the state ``y``."""
    return axial_line.forces(p, line_of(y), y[0], y[1])


@njit_inline
def stop(p, y):
    """The state with the bit stopped axially, ``X' = 0`` (:func:`.axial_line.stop`)."""
    return (y[0], -p[P_V0]) + y[2:22] + axial_line.stop(p, line_of(y), y[1])


@njit_inline
def stick_margin(p, y, nD, held):
    """Positive while the bit stays stuck: the torque ``lambda = c.r_e - r_0`` that holds
    it, with the contact frozen at its reaction (module docstring; ``held``: the held bit's
    depth of cut's excess, :func:`drillsim.kernel.systems.held_excess`)."""
    g = friction_g(AXIAL_STICK, held, p[P_LAM])
    return coupled(p, modal_forces(p, y)) - bit_force(p, y, nD, g)


@njit
def events(mode, p, y, nD, held):
    """The rotation slot's event value: the bit speed reaching 0 (in a stick: the bit
    turning again, :func:`stick_margin`)."""
    if mode == TORSIONAL_STICK:
        return stick_margin(p, y, nD, held)
    return y[3] + p[P_OMEGA0]


@njit_inline
def modes_finite(y):
    """Whether the torsional modes' coordinates and rates are finite (below ``1e300``)."""
    for i in range(ETA, WORK):
        if not abs(y[i]) < 1e300:
            return False
    return True


@njit_inline
def finite(y):
    """Whether the modes' coordinates and rates, the torsional string's and the axial
    line's, are finite."""
    return modes_finite(y) and axial_line.finite(line_of(y))
