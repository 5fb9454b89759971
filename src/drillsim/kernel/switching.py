"""The Filippov switching rules (``docs/model.md``, section 2.2 of the paper).

:func:`switch_rule` is the switch table: for the slot whose event function crossed,
the new mode, the event kind, the run status, and whether the axial velocity is
projected onto the sliding surface ``X' = 0``.  The loop applies it
(:mod:`drillsim.kernel.loop`).
"""

import numpy as np

from .._jit import njit, njit_inline
from .contact import axial_mode_at_rest
from .layout import (AXIAL_STICK, BOUNCED, EV_ANGLE_STOP, EV_AXIAL_STICK, EV_BOUNCE, EV_BREAKPOINT,
                     EV_CUTOFF, EV_SLIP_DOWN, EV_SLIP_UP, EV_THRESHOLD, EV_TORSIONAL_SLIP,
                     EV_TORSIONAL_STICK,
                     FINISHED, P_LAM, P_OMEGA0, RUNNING, SLIP_DOWN, SLIP_UP, SLOT_AXIAL,
                     SLOT_BOUNCE, SLOT_BREAKPOINT, SLOT_CUTOFF, SLOT_REVOLUTIONS, SLOT_ROTATION,
                     SLOT_THRESHOLD, TORSIONAL_STICK)
from .systems import (axial_start_mode, held_excess, rhs, stick_entry, stick_exit_mode,
                      stick_exit_time, turns)

__all__ = ["switch_rule", "initial_mode"]


@njit_inline
def switch_rule(slot, mode, p, held):
    """The switch table: what crossing ``slot`` in ``mode`` does.

    ``held`` is the depth of cut's excess an axially held bit's contact balances
    (:func:`~drillsim.kernel.systems.held_excess`: ``n Delta`` under the paper's constant
    hook load), the one thing of the state the rules read.

    Returns
    -------
    new_mode : int
        The mode after the switch.
    code : int
        The event code (``EV_*``).
    status : int
        The run status, ``RUNNING`` unless the run ends here.
    project : bool
        Whether the axial velocity is set to ``X' = 0`` (the bit sticks axially, or
        reaches ``X' = 0`` and stays on the same side).

    Notes
    -----
    Reaching ``X' = 0`` from either side enters axial stick if ``0 <= W0 - delta <= lam``
    (2.15), otherwise the bit crosses; axial stick ends downward below the lower bound
    and upward above the upper one; ``Theta' = 0`` stops the bit (2.17)-(2.18) (and in a
    stick that is integrated, its slot is the bit turning again); a zero
    depth of cut is bit bouncing (2.19); a user's threshold changes no mode
    (:mod:`~drillsim.kernel.thresholds`).
    """
    if slot == SLOT_BREAKPOINT:
        return mode, EV_BREAKPOINT, RUNNING, False
    if slot == SLOT_REVOLUTIONS:
        return mode, EV_ANGLE_STOP, FINISHED, False
    if slot == SLOT_BOUNCE:
        return mode, EV_BOUNCE, BOUNCED, False
    if slot == SLOT_ROTATION:
        if mode == TORSIONAL_STICK:
            return stick_exit_mode(p, held), EV_TORSIONAL_SLIP, RUNNING, False
        return TORSIONAL_STICK, EV_TORSIONAL_STICK, RUNNING, False
    if slot == SLOT_CUTOFF:
        return mode, EV_CUTOFF, RUNNING, False
    if slot == SLOT_THRESHOLD:
        return mode, EV_THRESHOLD, RUNNING, False
    # the axial slots
    project = False
    if mode == AXIAL_STICK:
        new = SLIP_DOWN if slot == SLOT_AXIAL else SLIP_UP
    else:
        new = axial_mode_at_rest(held, p[P_LAM])
        project = new == mode or new == AXIAL_STICK
    if new == AXIAL_STICK:
        return new, EV_AXIAL_STICK, RUNNING, project
    if new == SLIP_DOWN:
        return new, EV_SLIP_DOWN, RUNNING, project
    return new, EV_SLIP_UP, RUNNING, project


@njit
def initial_mode(p, tab, t, y, nD):
    """The Filippov mode of an initial state ``y`` with ``n Delta = nD``, and a stick's end.

    The axial mode follows the sign of ``X' = v0 + u'`` (at ``X' = 0``, (2.15)); a bit
    at rest (``Theta' = 0``) whose torque does not overcome the reaction starts in
    torsional stick, with ``X' = 0`` imposed (2.18).  Returns ``(mode, y, t_exit)``.
    """
    mode = axial_start_mode(p, y[1], held_excess(p, y, nD))
    t_exit = np.inf
    if p[P_OMEGA0] + y[3] == 0.0 and turns(p):
        acceleration = rhs(mode, p, tab, t, y, nD)[3]
        if acceleration <= 0.0:
            mode = TORSIONAL_STICK
            t_exit = stick_exit_time(p, tab, t, y, nD)
            y = stick_entry(p, y)
    return mode, y, t_exit
