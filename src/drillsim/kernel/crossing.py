"""Event functions of each mode and the location of their crossings inside a step.

Each event slot (``SLOT_*`` of :mod:`~drillsim.kernel.layout`) has one event function,
positive while the current mode holds and ``+inf`` where the slot is inactive.  After
a trial step, a slot whose function went from positive to ``<= 0`` has crossed; the
crossing is located by an Illinois (modified regula falsi) iteration on the event
function of the *actual* RK4 sub-step from the step start, until the bracket is
shorter than ``dt**5`` in time (floored at 4e-16 of the step): below the local error
of a step, so event location never caps the order.  The earliest crossing of all
slots is the one the step is cut at.

Two tuples carry the context of the event functions:

``start = (t, y, nD, s)``
    the start of the step: time, state tuple, ``n Delta`` and the delayed time;
``targets = (bp_key, theta_stop, side, th)``
    the key of the next past switch to be seen through the delay (NaN: none), the
    angle at which to stop (``inf``: none), the side of the system's kink (for the
    reduced model +1 (-1) when the speed started the step below (above) the law's
    cutoff; for the top drive +1 (-1) inside (beyond) the torque limit), and the table of the user's
    thresholds (:mod:`~drillsim.kernel.thresholds`).
"""

import numpy as np

from .._jit import njit, njit_inline
from .layout import NSLOT, TH_TERMINAL
from .stepper import rk4
from .systems import delay_key, physical_events, theta_of
from .thresholds import cross, distance, nearest

__all__ = ["event_values", "event_value", "locate_event", "crossed", "any_crossed",
           "first_crossing", "observe_thresholds"]

#: fractions 1/2, 1/4, ... tried to find a point inside the mode after a switch
MAX_HALVINGS = 40
#: Illinois iterations before the location gives up (never reached in practice)
MAX_LOCATE_ITERATIONS = 100


@njit
def event_values(mode, p, tab, t, y, nD, targets):
    """The event function of every slot in ``mode`` at ``(t, y)``, as a tuple.

    Slots: axial surface (``X' = v0 + u'`` in slip; ``n Delta`` in axial stick), the
    upper bound ``lam - n Delta`` of axial stick, ``Theta' = omega0 + phi'``, the depth
    of cut ``delta = W0 - lam + n Delta``, the delayed key against the next past
    switch, the angle against the stop, the system's kink (the reduced model's cutoff,
    the top drive's torque limit), and the nearest of the user's thresholds.  In a
    torsional stick that is integrated (the top drive), the rotation slot is the bit
    turning again.
    """
    bp_key, theta_stop, side, th = targets
    inf = np.inf
    e_axial, e_upper, e_rotation, e_bounce, e_cutoff = physical_events(mode, p, tab, t, y, nD, side)
    e_breakpoint = e_stop = inf
    if bp_key == bp_key:      # NaN: no past switch pending (none without a history)
        e_breakpoint = bp_key - delay_key(p, tab, t, y[2])
    if theta_stop < inf:
        e_stop = theta_stop - theta_of(p, t, y[2])
    e_threshold = nearest(th, p, tab, t, y, mode, nD)[0] if th.shape[0] > 0 else inf
    return (e_axial, e_upper, e_rotation, e_bounce, e_breakpoint, e_stop, e_cutoff, e_threshold)


@njit_inline
def event_value(slot, mode, p, tab, t, y, nD, targets):
    """The event function of ``slot``; ``NSLOT + i`` is the user's threshold ``i``."""
    if slot < NSLOT:
        return event_values(mode, p, tab, t, y, nD, targets)[slot]
    return distance(targets[3], slot - NSLOT, p, tab, t, y, mode, nD)


@njit
def locate_event(H, hidx, p, tab, mode, start, h, slot, bracket, targets):
    """Illinois iteration for the crossing of event ``slot`` in ``[lo, 1]`` of a step.

    Parameters
    ----------
    start : tuple
        ``(t, y, nD, s)`` at the step start (``s`` the delayed time); the step has
        length ``h``.
    slot : int
        The event slot (``NSLOT + i``: the user's threshold ``i``, :func:`event_value`).
    bracket : tuple
        ``(lo, e_lo, e_hi, theta_tol)``: the event function is ``e_lo > 0`` at the
        fraction ``lo`` of the step and ``e_hi <= 0`` at 1; iterate until the bracket
        is shorter than ``theta_tol`` (a fraction of the step).

    Returns
    -------
    ok : bool
        False when a delayed point left the history.
    theta_hi : float
        The fraction of the step just past the crossing (``e <= 0``).
    nD_hi, s_hi : float
        ``n Delta`` and the delayed time there.
    y_hi : tuple of float
        The state there.
    iterations : int
        Trial sub-steps taken.
    """
    t, y, nD0, s0 = start
    lo, elo, ehi, theta_tol = bracket
    hi = 1.0
    sgn = 0
    nD_hi = s_hi = 0.0
    y_hi = y
    have_hi = False
    iterations = 0
    for _ in range(MAX_LOCATE_ITERATIONS):
        if hi - lo <= theta_tol and have_hi:
            break
        if elo - ehi > 0.0:
            th = lo + (hi - lo) * elo / (elo - ehi)
        else:
            th = 0.5 * (lo + hi)
        if not (lo < th < hi):
            th = 0.5 * (lo + hi)
        if hi - lo <= theta_tol:
            th = hi   # bracket is tight: evaluate the far end itself
        ok, nDt, st, ytry = rk4(H, hidx, p, tab, mode, t, y, nD0, th * h)
        if not ok:
            return False, 0.0, 0.0, 0.0, y, iterations
        iterations += 1
        et = event_value(slot, mode, p, tab, t + th * h, ytry, nDt, targets)
        if et > 0.0:
            lo = th
            elo = et
            if sgn == -1:
                ehi *= 0.5
            sgn = -1
        else:
            hi = th
            ehi = et
            nD_hi = nDt
            s_hi = st
            y_hi = ytry
            have_hi = True
            if et == 0.0:
                break      # exactly on the surface
            if sgn == 1:
                elo *= 0.5
            sgn = 1
    return True, hi, nD_hi, s_hi, y_hi, iterations


@njit_inline
def crossed(ev0, ev1, i):
    """Whether slot ``i`` crossed in a trial step: it ends ``<= 0`` and started inside
    (``> 0``) or moved further out (it started on its surface, just after a switch)."""
    return ev1[i] <= 0.0 and (ev0[i] > 0.0 or ev1[i] < ev0[i])


@njit_inline
def any_crossed(ev0, ev1):
    """Whether any slot crossed (the cheap test done after every trial step)."""
    for i in range(NSLOT):
        if crossed(ev0, ev1, i):
            return True
    return False


@njit
def first_crossing(H, hidx, p, tab, mode, start, h, ev0, ev1, targets, tol_t):
    """The earliest crossing of any slot within a trial step of length ``h``.

    ``ev0`` and ``ev1`` are the event functions at the start and at the end of the
    trial step.  A slot counts as crossed when it ends ``<= 0`` and either started
    inside (``> 0``) or moved further out (a switch that started on its surface,
    just after a switch: then the function may first move inside and cross later in
    the step, so fractions 1/2, 1/4, ... of the step are tried for an inside point).

    Returns
    -------
    ok : bool
        False when a delayed point left the history.
    slot : int
        The slot that crossed first, -1 when none did.
    theta : float
        The fraction of the step at the crossing (just past it).
    nD, s : float
        ``n Delta`` and the delayed time there.
    y : tuple of float
        The state there.
    rhs_evaluations, iterations : int
        The work done.
    """
    t, y, nD, s = start
    slot = -1
    th_best = 2.0
    nD_best = s_best = 0.0
    y_best = y
    rhs_evaluations = 0
    iterations = 0
    for i in range(NSLOT):
        if not crossed(ev0, ev1, i):
            continue
        lo = 0.0
        elo = ev0[i]
        if elo <= 0.0:
            trial = 0.5
            for _ in range(MAX_HALVINGS):
                ok, nDt, st, ytry = rk4(H, hidx, p, tab, mode, t, y, nD, trial * h)
                rhs_evaluations += 4
                if not ok:
                    return (False, slot, th_best, nD_best, s_best, y_best, rhs_evaluations,
                            iterations)
                et = event_values(mode, p, tab, t + trial * h, ytry, nDt, targets)[i]
                if et > 0.0:
                    lo = trial
                    elo = et
                    break
                trial *= 0.5
        if elo <= 0.0:
            # it leaves at once: the switch is at the step start
            th = 0.0
            nDi, si = nD, s
            yi = y
        else:
            theta_tol = tol_t / h
            if theta_tol < 4e-16:
                theta_tol = 4e-16
            ok, th, nDi, si, yi, its = locate_event(H, hidx, p, tab, mode, start, h, i,
                                                    (lo, elo, ev1[i], theta_tol), targets)
            rhs_evaluations += 4 * its
            iterations += its
            if not ok:
                return (False, slot, th_best, nD_best, s_best, y_best, rhs_evaluations,
                        iterations)
        if th < th_best:
            th_best = th
            slot = i
            nD_best, s_best = nDi, si
            y_best = yi
    return True, slot, th_best, nD_best, s_best, y_best, rhs_evaluations, iterations


@njit
def observe_thresholds(H, hidx, p, tab, mode, start, h, y1, nD1, targets, tol_t, ev_t, ev_k,
                       iss):
    """Locate the crossings of the observing (non-terminal) thresholds on an accepted piece.

    ``start = (t, y, nD, s)`` and ``(y1, nD1)`` are the ends of the piece of length ``h``;
    each crossing is located by :func:`locate_event` on the piece's own RK4 sub-step, to
    the tolerance of the switches, and stored (:func:`~drillsim.kernel.thresholds.cross`).
    The piece itself is not changed.  Returns ``(ok, rhs_evaluations, iterations)``;
    ``ok`` is False when a delayed point left the history.
    """
    th = targets[3]
    t, y, nD, s = start
    n_rhs = 0
    n_iter = 0
    for i in range(th.shape[0]):
        if th[i, TH_TERMINAL] != 0.0:
            continue
        e0 = distance(th, i, p, tab, t, y, mode, nD)
        e1 = distance(th, i, p, tab, t + h, y1, mode, nD1)
        if e0 > 0.0 and e1 <= 0.0:
            theta_tol = tol_t / h if h > 0.0 else 1.0
            if theta_tol < 4e-16:
                theta_tol = 4e-16
            ok, frac, _, _, _, its = locate_event(H, hidx, p, tab, mode, start, h, NSLOT + i,
                                                  (0.0, e0, e1, theta_tol), targets)
            n_rhs += 4 * its
            n_iter += its
            if not ok:
                return False, n_rhs, n_iter
            cross(th, i, ev_t, ev_k, iss, t + frac * h)
    return True, n_rhs, n_iter
