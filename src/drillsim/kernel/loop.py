"""The integration loop: grid steps, stick phases, event cuts, switches, recording.

:func:`run` advances a trajectory on the fixed grid ``t_k = t_grid0 + k dt`` until the
end, a stop, a failure, or the step budget of this call (so that a long run returns
to Python regularly: progress, Ctrl-C).  One grid step (``advance_to_grid``) is

1. through a torsional stick, solved exactly (``advance_stick``) where the system has
   it in closed form (otherwise the stick is a mode integrated like the others), or
2. a trial RK4 step to the grid point; if an event function crossed inside it
   (:func:`~drillsim.kernel.crossing.first_crossing`), the step is cut at the
   earliest crossing, the state there is committed (``commit``, shared by plain
   and cut steps), the switch table is applied (``apply_switch``) and the rest of
   the grid step is integrated in the new mode.

Every state lives in the arrays passed in (layout in :mod:`~drillsim.kernel.layout`),
so a run continues exactly where the previous call stopped.
"""

import numpy as np

from .. import history as hb
from .._jit import njit, njit_inline
from .buffers import add_event, bp_next, bp_pop_passed, bp_push, record, short_of_room
from .crossing import any_crossed, event_values, first_crossing, observe_thresholds
from .layout import (AXIAL_STICK, EV_ANGLE_STOP, EV_BOUNCE, EV_BREAKPOINT, EV_CUTOFF,
                     EV_THRESHOLD, EV_TORSIONAL_SLIP, EV_TORSIONAL_STICK, FAIL_HISTORY,
                     FAIL_NONFINITE, FAIL_ZENO, FINISHED, F_DPHI_MAX, F_DPHI_MIN, F_DT, F_GRID0,
                     F_ND, F_ROOT0, F_ROOT1, F_ROOT2, F_ROOT3, F_ROOT_NEXT, F_SIDE, F_T,
                     F_TBOUNCE, F_TEND, F_TEXIT, F_THETA_STOP, F_T_AXIAL_STICK,
                     F_T_TORSIONAL_STICK, F_U, F_W_MAX, F_W_MIN, I_BREAKPOINTS, I_BUDGET,
                     I_COUNT0, I_GROW, I_K, I_LOCATE_ITERS, I_MODE, I_NREC, I_RECORD_EVERY, I_RHS,
                     I_STATUS, I_STEPS, I_STOP_MASK, I_SWITCHES, MAX_GRADED_PER_STEP,
                     MAX_SWITCHES_PER_STEP, MODE_UNSET, N_ROOTS, P_OMEGA0, RUNNING, R_T,
                     SLOT_THRESHOLD, STOPPED, TORSIONAL_STICK, event_tol)
from .state import read_state, write_state
from .stepper import rk4
from .switching import initial_mode, switch_rule
from .thresholds import arm, cross, jumps, nearest, stick_crossing
from .systems import (axial_stop, delay_key, delayed_lookup, exact_stick, held_excess,
                      history_key, initial_side, keeps_history, state_finite, stick_entry,
                      stick_exit_mode, stick_exit_time, stick_motion, switch_key, theta_of,
                      watched)

__all__ = ["run", "graded_step", "GRADE_ZONE", "GRADE_POWER", "GRADE_FLOOR"]

#: The graded steps towards a square-root point (:func:`graded_step`): within
#: ``GRADE_ZONE`` time units of it a step is at most ``dt (distance / GRADE_ZONE) **
#: GRADE_POWER``, and never shorter than ``GRADE_FLOOR dt``
GRADE_ZONE = 1.0
GRADE_POWER = 0.7
GRADE_FLOOR = 1.0 / 1024.0


@njit_inline
def grid_target(grid0, k, dt, t_end):
    """The end of grid step ``k`` (or ``t_end`` if sooner), and whether it is on the grid."""
    t_target = grid0 + (k + 1) * dt
    on_grid = True
    if t_target > t_end - 1e-9 * dt:
        on_grid = t_target <= t_end
        t_target = t_end
    return t_target, on_grid


@njit_inline
def graded_step(p, tab, fs, t, y, bp_key, h, room):
    """``(h, graded)``: the step towards the next past switch, shortened near a square root.

    A torsional stick entered while the bit moved axially sets ``X' = 0`` at an instant
    where ``Theta' = 0`` too, so one blade spacing later the delayed time, as a function
    of the bit's angle, has a square-root point there, and ``u(tau - tau_n)`` with it.
    Cutting the step at it (the breakpoint slot) is not enough: the steps before it see
    the singular derivative and the scheme drops to order about 2.  When the next past
    switch is such a point (its key in the ring ``F_ROOT*``), and it is less than
    ``GRADE_ZONE`` away in time (its angle distance over the bit speed), the step is at
    most ``dt (d / GRADE_ZONE) ** GRADE_POWER`` (at least ``GRADE_FLOOR dt``): graded
    steps that restore order 4 (``docs/numerics.md``).  Not once the grid step has taken
    ``MAX_GRADED_PER_STEP`` of them (``room`` False: the buffers hold no more).
    """
    if bp_key != bp_key:
        return h, False
    if not (bp_key == fs[F_ROOT0] or bp_key == fs[F_ROOT1] or bp_key == fs[F_ROOT2]
            or bp_key == fs[F_ROOT3]):
        return h, False
    rate = p[P_OMEGA0] + y[3]
    if not rate > 0.0 or not room:
        return h, False
    distance = (bp_key - delay_key(p, tab, t, y[2])) / rate
    if not 0.0 < distance < GRADE_ZONE:
        return h, False
    dt = fs[F_DT]
    hg = dt * (distance / GRADE_ZONE) ** GRADE_POWER
    if hg < GRADE_FLOOR * dt:
        hg = GRADE_FLOOR * dt
    if hg < h:
        return hg, True
    return h, False


@njit_inline
def push_anchor(p, H, hidx, t, y):
    """Append the history anchor of ``(t, y)``, for a system with a delayed term."""
    if keeps_history(p):
        hb.push(H, hidx, t, theta_of(p, t, y[2]), y[0], y[1], y[2], y[3])


@njit
def stick_end(p, tab, y, nD, dts):
    """:func:`~drillsim.kernel.systems.stick_motion` as a compiled call (for the thresholds)."""
    return stick_motion(p, tab, y, nD, dts)


@njit_inline
def advance_stick(p, tab, fs, t, y, nD, t_target):
    """Advance through a torsional stick (:func:`~drillsim.kernel.systems.stick_motion`) to its
    exit or to ``t_target``.

    Returns ``(t, y, exited)``.
    """
    t_exit = fs[F_TEXIT]
    t_to = t_exit if t_exit < t_target else t_target
    dts = t_to - t
    fs[F_T_TORSIONAL_STICK] += dts
    return t_to, stick_motion(p, tab, y, nD, dts), not (t_exit > t_target)


@njit_inline
def keep_watched(p, fs, y):
    """Widen the segment's range of the system's watched quantity to its value at ``y``
    (:func:`~drillsim.kernel.systems.watched`)."""
    w = watched(p, y)
    if w > fs[F_W_MAX]:
        fs[F_W_MAX] = w
    if w < fs[F_W_MIN]:
        fs[F_W_MIN] = w


@njit_inline
def commit(p, tab, fs, iss, H, hidx, mode, t_old, t_new, y):
    """Accept the step ``t_old -> t_new`` that ends in state ``y`` (plain or cut by an event).

    Accounts the time in axial (or integrated torsional) stick, keeps the extremes of
    ``phi'``, counts the step, appends the history anchor and drops the anchors no later
    lookup can reach (not in a torsional stick: the bit's angle, the history's key, is
    frozen, and the stick's two ends are anchored at its switches).  Returns
    ``finite``.
    """
    if mode == AXIAL_STICK:
        fs[F_T_AXIAL_STICK] += t_new - t_old
    elif mode == TORSIONAL_STICK:
        fs[F_T_TORSIONAL_STICK] += t_new - t_old
    if y[3] > fs[F_DPHI_MAX]:
        fs[F_DPHI_MAX] = y[3]
    if y[3] < fs[F_DPHI_MIN]:
        fs[F_DPHI_MIN] = y[3]
    keep_watched(p, fs, y)
    iss[I_STEPS] += 1
    if keeps_history(p) and mode != TORSIONAL_STICK:
        hb.push(H, hidx, t_new, theta_of(p, t_new, y[2]), y[0], y[1], y[2], y[3])
        hb.trim(H, hidx, history_key(p), delay_key(p, tab, t_new, y[2]))
    return state_finite(p, y)


@njit
def apply_switch(p, tab, fs, iss, H, hidx, BP, bidx, ev_t, ev_k, th, slot, mode, t, y, nD,
                 side):
    """Apply the switch table (:func:`~drillsim.kernel.switching.switch_rule`) at ``(t, y)``.

    Returns ``(mode, status, y, side)``.  The internal events (a delayed breakpoint, the
    reduced model's cutoff) change no mode and are not stored; a user's threshold changes
    no mode either, and is stored (and stops the run if terminal) when its direction is
    the one asked for.
    """
    new_mode, code, status, project = switch_rule(slot, mode, p, held_excess(p, y, nD))
    if code == EV_BREAKPOINT:
        iss[I_BREAKPOINTS] += 1
        bp_pop_passed(BP, bidx, delay_key(p, tab, t, y[2]))
    elif code == EV_BOUNCE:
        fs[F_TBOUNCE] = t
    elif code == EV_TORSIONAL_STICK:
        # (2.17)-(2.18): the bit stops turning and, where it moves axially, axially
        if mode != AXIAL_STICK and keeps_history(p):
            # X' set to 0 at Theta' = 0: a square-root point of the delayed state later
            ring = int(fs[F_ROOT_NEXT])
            fs[F_ROOT0 + ring] = switch_key(p, t, y[2])
            fs[F_ROOT_NEXT] = float((ring + 1) % N_ROOTS)
        y = stick_entry(p, y)
        push_anchor(p, H, hidx, t, y)
        fs[F_TEXIT] = stick_exit_time(p, tab, t, y, nD)
        fs[F_ND] = nD
        fs[F_DPHI_MIN] = -p[P_OMEGA0]     # Theta' = 0, the least the bit speed can be
    elif code == EV_TORSIONAL_SLIP:
        # an integrated stick ends (the bit turns again from rest): anchor its end
        push_anchor(p, H, hidx, t, y)
        fs[F_TEXIT] = np.inf
    elif code == EV_CUTOFF:
        side = -side
    elif code == EV_THRESHOLD:
        # a terminal threshold (the observing ones never cut a step)
        iss[I_COUNT0 + EV_THRESHOLD] += 1
        if cross(th, nearest(th, p, tab, t, y, mode, nD)[1], ev_t, ev_k, iss, t) == STOPPED:
            status = STOPPED
    elif project:
        y = axial_stop(p, y)   # onto X' = 0
    switched = code != EV_BREAKPOINT and code != EV_CUTOFF and code != EV_THRESHOLD
    if switched:
        iss[I_SWITCHES] += 1
        if keeps_history(p):
            bp_push(BP, bidx, switch_key(p, t, y[2]))
        if code != EV_ANGLE_STOP:
            add_event(ev_t, ev_k, iss, t, code)
        if (iss[I_STOP_MASK] >> code) & 1 and status == RUNNING:
            status = STOPPED
        if th.shape[0] > 0 and jumps(th, ev_t, ev_k, iss, p, tab, t, y, new_mode,
                                     nD) == STOPPED and status == RUNNING:
            status = STOPPED
    return new_mode, status, y, side


@njit_inline
def advance_to_grid(p, tab, fs, iss, H, hidx, BP, bidx, ev_t, ev_k, th, t, y, mode, nD, s, side,
                    t_target, tol_t):
    """Integrate from ``(t, y)`` to ``t_target`` through any number of switches.

    ``nD`` and ``s`` are ``n Delta`` and the delayed time at ``(t, y)`` (``s`` does not
    move through a torsional stick: the angle is frozen).  Returns ``(status, t, y, mode,
    nD, s, side)``; ``t < t_target`` only when the run ended inside the step.
    """
    theta_stop = fs[F_THETA_STOP]
    status = RUNNING
    switches = 0
    substeps = 0
    while True:
        if mode == TORSIONAL_STICK and (exact_stick(p) or fs[F_TEXIT] <= t):
            if th.shape[0] > 0:
                t_to = fs[F_TEXIT] if fs[F_TEXIT] < t_target else t_target
                t_stop = stick_crossing(th, p, tab, t, y, stick_end(p, tab, y, nD, t_to - t),
                                        mode, nD, t_to, ev_t, ev_k, iss)
                if t_stop < t_to:
                    # a terminal threshold inside the stick: the run ends there
                    t, y, _ = advance_stick(p, tab, fs, t, y, nD, t_stop)
                    mode, status, y, side = apply_switch(
                        p, tab, fs, iss, H, hidx, BP, bidx, ev_t, ev_k, th, SLOT_THRESHOLD,
                        mode, t, y, nD, side)
                    break
            t, y, exited = advance_stick(p, tab, fs, t, y, nD, t_target)
            if not exited:
                break
            # the torque overcomes the reaction: turn again from rest
            mode = stick_exit_mode(p, held_excess(p, y, nD))
            push_anchor(p, H, hidx, t, y)
            fs[F_TEXIT] = np.inf
            add_event(ev_t, ev_k, iss, t, EV_TORSIONAL_SLIP)
            iss[I_SWITCHES] += 1
            if (iss[I_STOP_MASK] >> EV_TORSIONAL_SLIP) & 1:
                status = STOPPED
            if th.shape[0] > 0 and jumps(th, ev_t, ev_k, iss, p, tab, t, y, mode,
                                         nD) == STOPPED:
                status = STOPPED
            if status == STOPPED:
                break
            if t < t_target:
                continue
            break

        bp_key = bp_next(BP, bidx)
        h, graded = graded_step(p, tab, fs, t, y, bp_key, t_target - t,
                                substeps < MAX_GRADED_PER_STEP)
        t_step = t + h if graded else t_target
        targets = (bp_key, theta_stop, side, th)
        ev0 = event_values(mode, p, tab, t, y, nD, targets)
        ok, nD1, s1, y1 = rk4(H, hidx, p, tab, mode, t, y, nD, h)
        iss[I_RHS] += 4
        if not ok:
            status = FAIL_HISTORY
            break
        ev1 = event_values(mode, p, tab, t + h, y1, nD1, targets)
        slot = -1
        if any_crossed(ev0, ev1):
            ok, slot, theta, nD_cut, s_cut, y_cut, n_rhs, n_iter = first_crossing(
                H, hidx, p, tab, mode, (t, y, nD, s), h, ev0, ev1, targets, tol_t)
            iss[I_RHS] += n_rhs
            iss[I_LOCATE_ITERS] += n_iter
            if not ok:
                status = FAIL_HISTORY
                break
        if slot < 0:
            t_new, y_new, nD_new, s_new = t_step, y1, nD1, s1   # a plain step (to the grid)
        else:
            # a switch inside the step: advance to it, switch, go on in the new mode
            t_new = t_step if theta >= 1.0 else t + theta * h
            y_new, nD_new, s_new = y_cut, nD_cut, s_cut
        if th.shape[0] > 0:
            # before the commit trims the history the piece's sub-steps read
            ok, n_rhs, n_iter = observe_thresholds(H, hidx, p, tab, mode, (t, y, nD, s),
                                                   t_new - t, y_new, nD_new, targets, tol_t,
                                                   ev_t, ev_k, iss)
            iss[I_RHS] += n_rhs
            iss[I_LOCATE_ITERS] += n_iter
            if not ok:
                status = FAIL_HISTORY
                break
        finite = commit(p, tab, fs, iss, H, hidx, mode, t, t_new, y_new)
        t, y, nD, s = t_new, y_new, nD_new, s_new
        if not finite:
            status = FAIL_NONFINITE
            break
        if slot < 0:
            if graded:
                substeps += 1
                continue      # a graded sub-step: the grid point is still ahead
            break
        switches += 1
        mode, status, y, side = apply_switch(
            p, tab, fs, iss, H, hidx, BP, bidx, ev_t, ev_k, th, slot, mode, t, y, nD, side)
        if status != RUNNING:
            break
        if switches > MAX_SWITCHES_PER_STEP:
            status = FAIL_ZENO
            break
        if t >= t_target:
            break
    return status, t, y, mode, nD, s, side


@njit
def run(p, tab, fs, iss, H, hidx, BP, bidx, rec, ev_t, ev_k, th):
    """Integrate from the state in ``fs, iss`` until the end, a stop, or the step budget.

    ``iss[I_BUDGET] > 0`` limits the grid steps of this call, and a buffer without room
    for one more grid step pauses it with ``iss[I_GROW]`` naming the buffers to grow; the
    status is then still ``RUNNING`` and a further call continues.  A fresh trajectory
    has ``iss[I_MODE] == MODE_UNSET``: its mode is decided here (``initial_mode``), and
    the junction of history and solution at the start is remembered as a possible kink.
    """
    t = fs[F_T]
    dt = fs[F_DT]
    grid0 = fs[F_GRID0]
    t_end = fs[F_TEND]
    y = read_state(fs, F_U, p)
    side = fs[F_SIDE]
    mode = iss[I_MODE]
    k = iss[I_K]
    record_every = iss[I_RECORD_EVERY]
    budget = iss[I_BUDGET]
    k_pause = k + budget if budget > 0 else -1
    tol_t = event_tol(dt)

    nD, s = delayed_lookup(H, hidx, p, tab, t, y[0], y[2])
    if s != s:
        iss[I_STATUS] = FAIL_HISTORY
        return
    if mode == MODE_UNSET:
        fs[F_ROOT0] = fs[F_ROOT1] = fs[F_ROOT2] = fs[F_ROOT3] = np.nan
        mode, y, t_exit = initial_mode(p, tab, t, y, nD)
        fs[F_TEXIT] = t_exit
        fs[F_ND] = nD
        side = initial_side(p, tab, t, y)
        if keeps_history(p):
            # the junction history -> solution at the start may be a kink
            bp_push(BP, bidx, switch_key(p, t, y[2]))
    elif mode == TORSIONAL_STICK:
        nD = fs[F_ND]
    if th.shape[0] > 0:
        arm(th, p, tab, t, y, mode, nD)
    keep_watched(p, fs, y)     # the segment's first state (the range starts empty)
    if iss[I_NREC] == 0:
        # the first sample of a segment (a later chunk of the segment has it already)
        record(rec, iss, p, tab, t, y, mode, nD, s)
    status = RUNNING

    iss[I_GROW] = 0
    while status == RUNNING:
        if k == k_pause:
            break
        grow = short_of_room(H, hidx, BP, bidx, rec, ev_t, iss, th.shape[0])
        if grow:
            iss[I_GROW] = grow
            break
        t_target, on_grid = grid_target(grid0, k, dt, t_end)
        status, t, y, mode, nD, s, side = advance_to_grid(
            p, tab, fs, iss, H, hidx, BP, bidx, ev_t, ev_k, th, t, y, mode, nD, s, side,
            t_target, tol_t)
        if status != RUNNING:
            if t != rec[R_T, iss[I_NREC] - 1]:
                record(rec, iss, p, tab, t, y, mode, nD, s)
            break
        if on_grid:
            k += 1   # a grid step done (a last partial step to t_end is not one)
        if t >= t_end:
            status = FINISHED
        if status != RUNNING or (record_every > 0 and k % record_every == 0):
            # the step's own delayed term: no second lookup
            record(rec, iss, p, tab, t, y, mode, nD, s)

    fs[F_T] = t
    write_state(fs, F_U, y)
    fs[F_SIDE] = side
    iss[I_K] = k
    iss[I_MODE] = mode
    iss[I_STATUS] = status

