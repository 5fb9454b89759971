"""The systems the kernel integrates, and the one place where it chooses between them.

Each system is a small module that declares its physics: the vector field, the delayed
term and how the history is keyed, what is recorded, its event functions and what a
torsional stick does to it.  The integration loop, the stepper, the event location and
the buffers know none of it: they ask the functions below, which choose on the system's
code ``MODEL`` (:class:`~drillsim.events.Model`).  Each function is
``drillsim._jit.per_system``: compiled once per kernel, the class of the parameter
tuple ``p`` (:data:`~drillsim.kernel.layout.PARAMETER_CLASSES`: one kernel for the paper's
four systems, one for the top drive, one for the string, one for the driven string), with
its comparisons of ``MODEL`` settled where they can be, so that a kernel holds its own
systems' branches only, and its state has its own length (``NSTATE`` of its class).  The
systems:

:mod:`.full`
    the full model (2.10)-(2.12);
:mod:`.rotation`
    its axial dynamics under an imposed bit speed (section 6.1);
:mod:`.delay`
    its axial dynamics under an imposed delay (section 6.1; the fast subsystem);
:mod:`.reduced`
    the reduced torsional model (5.7);
:mod:`.top_drive`
    the full model turned by a top drive under a speed controller (``docs/control.md``);
:mod:`.string`
    the full model's bit at the bottom of a reduced string, the top stiff
    (``docs/string.md``);
:mod:`.driven_string`
    the bit at the bottom of the string turned by the top drive of :mod:`.top_drive`
    (``docs/string.md``, "A top drive on the string");
:mod:`.axial_line`
    the axial line above the bit of both strings (``docs/string.md``, "The axial string");

with what the three drilling systems share in :mod:`.drilling` and the contact law in
:mod:`drillsim.kernel.contact`.  A new system is a module here, its code and parameter
class (with its state's length) in :mod:`~drillsim.kernel.layout` and a branch in each
function below (``docs/architecture.md``).
"""

import numpy as np

from ... import history as hb
from ..._jit import njit, per_system
from ..layout import (AXIAL_STICK, DELAY, DRIVEN_STRING, FULL, P_OMEGA0, P_T0, P_TLIM, P_V0, P_WC,
                      REDUCED, ROTATION, SLIP_DOWN, STRING, TOP_DRIVE, TORSIONAL_STICK)
from ..state import moved
from . import axial_line, delay, drilling, driven_string, full, reduced, rotation, string, top_drive

__all__ = ["stage", "state_finite", "delayed_term", "delayed_lookup", "delay_key", "switch_key",
           "history_key",
           "keeps_history", "turns", "exact_stick", "rhs", "sample", "physical_events", "stick_entry",
           "stick_motion", "initial_side", "watched", "torsional_reaction", "stick_exit_time",
           "stick_exit_mode", "axial_start_mode", "held_excess", "line_forces", "stuck_excess",
           "axial_stop", "axial_motion", "theta_of"]

theta_of = drilling.theta_of

#: The system's code in a ``drillsim._jit.per_system`` function, settled in each kernel's
#: copy of it (here it is no system's); and whether the kernel has a string's axial line
MODEL = None
AXIAL_LINE = False


@per_system
def keeps_history(p):
    """Whether the system has a delayed term (and so a history and past switches)."""
    return MODEL != REDUCED


@per_system
def turns(p):
    """Whether the bit's speed is a state (so that the bit can stop: ``Theta' = 0``)."""
    return (MODEL == FULL or MODEL == REDUCED or MODEL == TOP_DRIVE or MODEL == STRING
            or MODEL == DRIVEN_STRING)


@per_system
def exact_stick(p):
    """Whether a torsional stick is solved in closed form (:func:`stick_motion`, with its
    end known at its entry), or integrated with its end located as an event (the top
    drive and the strings, which keep moving while the bit is stuck)."""
    return MODEL != TOP_DRIVE and MODEL != STRING and MODEL != DRIVEN_STRING


@per_system
def history_key(p):
    """The column of the history its lookups are keyed by: the time or the angle."""
    return hb.T if MODEL == DELAY else hb.THETA


@per_system
def delayed_term(H, hidx, p, tab, t, u, phi):
    """``(n Delta, s)``: the depth-of-cut excess and the delayed time.

    ``s`` is NaN when the delayed point is outside the stored history.  The reduced
    model has no delayed term (``(0, t)``; the history is not read).
    """
    if MODEL == REDUCED:
        return 0.0, t
    if MODEL == DELAY:
        return delay.delayed_term(H, hidx, p, tab, t, u)
    return drilling.delayed_term_by_angle(H, hidx, p, t, u, phi)


@njit
def delayed_lookup(H, hidx, p, tab, t, u, phi):
    """:func:`delayed_term` as a compiled call (for the rare lookups outside a step)."""
    return delayed_term(H, hidx, p, tab, t, u, phi)


@per_system
def delay_key(p, tab, t, phi):
    """Key of the delayed point in the history: an angle, or a time for ``DELAY``."""
    if MODEL == DELAY:
        return delay.delay_key(p, tab, t)
    return drilling.angle_key(p, t, phi)


@per_system
def switch_key(p, t, phi):
    """Key under which a switch at ``(t, phi)`` is remembered (see :func:`delay_key`)."""
    if MODEL == DELAY:
        return delay.switch_key(t)
    return drilling.switch_angle(p, t, phi)


@per_system
def stage(p, y, c, k):
    """The state of an inner RK4 stage, ``y + c k`` where a vector field may read it: the
    outputs no vector field reads (the integrals ``Q*``, the top drive's motor work) keep
    their value at the step start."""
    kept = moved(y[:4], c, k[:4]) + y[4:8]
    if MODEL == TOP_DRIVE:
        return kept + moved(y[8:11], c, k[8:11]) + y[11:]
    if MODEL == STRING:
        # the modes' coordinates and rates (string.ETA to string.WORK), then its integrals,
        # then the axial line's block (string.AXIAL on, if it has one)
        return (kept + moved(y[8:20], c, k[8:20]) + y[20:22]
                + axial_line.staged(string.line_of(y), c, string.line_of(k)))
    if MODEL == DRIVEN_STRING:
        # the string's, then the top's angle, speed and integral, then the motor's works,
        # then the axial line's block (driven_string.AXIAL on, if it has one)
        return (kept + moved(y[8:20], c, k[8:20]) + y[20:22] + moved(y[22:25], c, k[22:25])
                + y[25:27] + axial_line.staged(driven_string.line_of(y), c,
                                               driven_string.line_of(k)))
    return kept


@per_system
def state_finite(p, y):
    """Whether the state is finite (its speeds not NaN, its angles and displacements below
    ``1e300``): a run whose state is not has failed."""
    bit = y[1] == y[1] and y[3] == y[3] and abs(y[0]) < 1e300 and abs(y[2]) < 1e300
    if MODEL == TOP_DRIVE:
        return bit and y[9] == y[9] and abs(y[8]) < 1e300
    if MODEL == STRING:
        return bit and string.finite(y)
    if MODEL == DRIVEN_STRING:
        return bit and driven_string.finite(y)
    return bit


@per_system
def held_excess(p, y, nD):
    """The depth of cut's excess an axially held bit's contact balances, what the axial
    stick's friction and bounds (2.15) read (:mod:`drillsim.kernel.contact`): ``n Delta``
    under the paper's constant hook load, shifted by the string's axial load on the bit
    where an axial line is resolved (:func:`.axial_line.held`)."""
    if AXIAL_LINE:
        return axial_line.held(p, line_forces(p, y), nD)
    return nD


@per_system
def line_forces(p, y):
    """The axial line's forces on its modes and on the bit (:func:`.axial_line.forces`),
    computed once per vector field; none without a line."""
    if AXIAL_LINE:
        if MODEL == STRING:
            return string.line_forces(p, y)
        if MODEL == DRIVEN_STRING:
            return driven_string.line_forces(p, y)
    return (), 0.0, 0.0


@per_system
def stuck_excess(mode, p, y, nD):
    """:func:`held_excess` in the stick modes, where the contact balances a held bit;
    ``n Delta`` in slip, where no contact law reads it (so that a slipping bit's vector
    field, events and record do not compute the string's load)."""
    if mode == AXIAL_STICK or mode == TORSIONAL_STICK:
        return held_excess(p, y, nD)
    return nD


@per_system
def axial_stop(p, y):
    """The state with the bit stopped axially, ``X' = 0``: ``u' = -v0``, and on a string
    the impulse's share in its axial line (:func:`.axial_line.stop`)."""
    if AXIAL_LINE:
        if MODEL == STRING:
            return string.stop(p, y)
        if MODEL == DRIVEN_STRING:
            return driven_string.stop(p, y)
    return (y[0], -p[P_V0]) + y[2:]


@per_system
def axial_motion(mode, axial, p, y, line):
    """``(u'', b')``: the bit's axial acceleration and its axial line's block's derivatives,
    given the axial part ``axial`` (:func:`.drilling.axial`, whose ``u''`` is the contact's
    force on the bit's mass) and the line's forces ``line`` (:func:`line_forces`): that
    ``u''`` and no block for the paper's bit, the line's :func:`.axial_line.rates` on a
    string with one (``AXIAL_LINE``)."""
    if AXIAL_LINE:
        stuck = mode == AXIAL_STICK or mode == TORSIONAL_STICK
        if MODEL == STRING:
            return axial_line.rates(p, string.line_of(y), y[1], line, axial[1], stuck)
        if MODEL == DRIVEN_STRING:
            return axial_line.rates(p, driven_string.line_of(y), y[1], line, axial[1], stuck)
    return axial[1], ()


@per_system
def rhs(mode, p, tab, t, y, nD):
    """Right-hand side in mode ``mode`` at ``(t, y)`` given ``n Delta``.

    Returns the derivatives of the state ``y`` as a tuple of its length: the bit's
    ``(u, u', phi, phi')``, the running integrals ``Q2 = int phi'^2``, ``Qg = int g``,
    ``Qd = int n Delta`` and ``Qp = int (torque on bit) Theta'``, and the system's own
    states.
    """
    if MODEL == REDUCED:
        return reduced.rhs(mode, p, tab, t, y[2], y[3])
    # the drilling systems share the axial equation and the contact: computed once, the
    # axial line's forces too (the held bit's contact and the line's motion read them)
    line = line_forces(p, y)
    held = nD
    if AXIAL_LINE and (mode == AXIAL_STICK or mode == TORSIONAL_STICK):
        held = axial_line.held(p, line, nD)
    axial = drilling.axial(mode, p, y[1], nD, held)
    if MODEL == FULL:
        return full.rhs(axial, p, y[2], y[3], nD)
    if MODEL == TOP_DRIVE:
        return top_drive.rhs(mode, axial, p, tab, t, y, nD)
    if MODEL == STRING:
        return string.rhs(mode, axial, p, y, nD, axial_motion(mode, axial, p, y, line))
    if MODEL == DRIVEN_STRING:
        return driven_string.rhs(mode, axial, p, tab, t, y, nD,
                                 axial_motion(mode, axial, p, y, line))
    if MODEL == ROTATION:
        return rotation.rhs(axial, p, tab, t, nD)
    return delay.rhs(axial, p, nD)


@per_system
def sample(p, tab, t, y, mode, nD, s):
    """The recorded quantities at ``(t, y)`` in ``mode``, as a tuple indexed by ``R_*``."""
    if MODEL == REDUCED:
        return reduced.sample(p, tab, t, y, mode)
    bit = drilling.sample(p, t, y, mode, nD, s, stuck_excess(mode, p, y, nD))
    if MODEL == TOP_DRIVE:
        return top_drive.sample(p, tab, t, y, bit)
    if MODEL == STRING:
        return string.sample(p, t, y, bit)
    if MODEL == DRIVEN_STRING:
        return driven_string.sample(p, tab, t, y, bit)
    return bit


@per_system
def physical_events(mode, p, tab, t, y, nD, side):
    """The system's event values ``(axial, upper, rotation, bounce, cutoff)``, positive
    inside ``mode`` and ``inf`` where inactive (see :mod:`~drillsim.kernel.crossing`)."""
    inf = np.inf
    if MODEL == REDUCED:
        e_rotation, e_cutoff = reduced.events(mode, p, y[3], side)
        return inf, inf, e_rotation, inf, e_cutoff
    e_axial, e_upper, e_bounce = drilling.axial_events(mode, p, y[1], nD,
                                                       stuck_excess(mode, p, y, nD))
    if MODEL == TOP_DRIVE:
        e_rotation, e_limit = top_drive.events(mode, p, tab, t, y, nD, side)
        return e_axial, e_upper, e_rotation, e_bounce, e_limit
    if MODEL == STRING:
        return (e_axial, e_upper, string.events(mode, p, y, nD, stuck_excess(mode, p, y, nD)),
                e_bounce, inf)
    if MODEL == DRIVEN_STRING:
        e_rotation, e_limit = driven_string.events(mode, p, tab, t, y, nD, side,
                                                   stuck_excess(mode, p, y, nD))
        return e_axial, e_upper, e_rotation, e_bounce, e_limit
    e_rotation = full.rotation_event(mode, p, y[3]) if MODEL == FULL else inf
    return e_axial, e_upper, e_rotation, e_bounce, inf


@per_system
def watched(p, y):
    """The quantity of the system's own whose extremes a run keeps (at the end of every
    step and at every event): the top drive's surface torque ``T0 + x0 - phi``, the
    string's (:func:`.string.surface_torque`, :func:`.driven_string.surface_torque`); 0 for
    the systems without one."""
    if MODEL == TOP_DRIVE:
        return p[P_T0] + y[8] - y[2]
    if MODEL == STRING:
        return string.surface_torque(p, y)
    if MODEL == DRIVEN_STRING:
        return driven_string.surface_torque(p, y)
    return 0.0


@per_system
def initial_side(p, tab, t, y):
    """The side of the system's kink (``SLOT_CUTOFF``) a fresh run starts on: +1 below the
    reduced law's cutoff or inside the top drive's torque limit, -1 beyond (1.0 for the
    systems without a kink)."""
    if MODEL == REDUCED:
        return 1.0 if p[P_OMEGA0] + y[3] < p[P_WC] else -1.0
    if MODEL == TOP_DRIVE:
        return 1.0 if abs(top_drive.motor(p, tab, t, y)[1]) <= p[P_TLIM] else -1.0
    if MODEL == DRIVEN_STRING:
        return 1.0 if abs(driven_string.motor(p, tab, t, y)[1]) <= p[P_TLIM] else -1.0
    return 1.0


@per_system
def stick_entry(p, y):
    """The state at the entry of a torsional stick: ``Theta' = 0`` and, where the bit moves
    axially, ``X' = 0`` (2.17)-(2.18), :func:`axial_stop`."""
    stopped = (y[0], y[1], y[2], -p[P_OMEGA0]) + y[4:]
    if MODEL == REDUCED:
        return stopped
    return axial_stop(p, stopped)


@per_system
def stick_motion(p, tab, y, nD, dts):
    """The state ``dts`` into a torsional stick that was at ``y`` (exact: it is linear), for
    a system whose stick is solved in closed form (:func:`exact_stick`); for the others
    only ``dts = 0``, a stick left at its entry, and the state is ``y``."""
    if MODEL == REDUCED:
        return reduced.stick_motion(p, tab, y, dts)
    if MODEL == TOP_DRIVE or MODEL == STRING or MODEL == DRIVEN_STRING:
        return y
    return drilling.stick_motion(p, y, nD, dts)


@per_system
def torsional_reaction(p, tab, nD):
    """The reaction frozen through a torsional stick entered with ``n Delta = nD``."""
    if MODEL == REDUCED:
        return reduced.torsional_reaction(p, tab)
    return drilling.torsional_reaction(p, nD)


@per_system
def stick_exit_time(p, tab, t, y, nD):
    """When a torsional stick entered at ``(t, y)`` ends (2.17)-(2.18): in closed form where
    it is (:func:`exact_stick`: the frozen reaction, ``phi`` falling at ``omega0``, so at
    ``t + (phi - reaction) / omega0``, never before ``t``); for an integrated stick ``t`` if
    the net torque already turns the bit, else ``inf`` (its end is an event)."""
    if MODEL == TOP_DRIVE:
        return t if top_drive.stick_margin(p, y, nD) <= 0.0 else np.inf
    if MODEL == STRING:
        return t if string.stick_margin(p, y, nD, held_excess(p, y, nD)) <= 0.0 else np.inf
    if MODEL == DRIVEN_STRING:
        margin = driven_string.stick_margin(p, tab, t, y, nD, held_excess(p, y, nD))
        return t if margin <= 0.0 else np.inf
    wait = (y[2] - torsional_reaction(p, tab, nD)) / p[P_OMEGA0]
    return t + (wait if wait > 0.0 else 0.0)


@per_system
def stick_exit_mode(p, held):
    """The mode in which the bit turns again after a torsional stick (``held``: the held
    bit's depth of cut's excess, :func:`held_excess`)."""
    if MODEL == REDUCED:
        return reduced.TURNING
    return drilling.stick_exit_mode(p, held)


@per_system
def axial_start_mode(p, du, held):
    """The mode of an initial state before the torsional stick test (``held`` as in
    :func:`stick_exit_mode`)."""
    if MODEL == REDUCED:
        return SLIP_DOWN
    return drilling.axial_start_mode(p, du, held)
