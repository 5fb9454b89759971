"""The kernel's buffers: recorded samples, events, and the queue of past switches.

The compiled code never reallocates an array (a reassigned array costs reference-count
updates at every step).  Before each grid step the loop checks that every buffer has
room for what one grid step can add (:func:`short_of_room`); if one has not, it pauses
with ``iss[I_GROW]`` naming the buffers, and the driver grows them by doubling and
calls again.  Events are counted per kind always and stored while there is room up to
the capacity the driver allows (``max_events``).
"""

import numpy as np

from .._jit import njit, njit_inline
from .layout import (I_COUNT0, I_EV_MAX, I_EVENTS, I_NEV, I_NREC, MAX_GRADED_PER_STEP,
                     MAX_SWITCHES_PER_STEP)
from .systems import sample

__all__ = ["short_of_room", "record", "add_event", "store_event", "bp_push",
           "bp_next", "bp_pop_passed",
           "bp_grown", "RESERVE_ANCHORS", "RESERVE_BREAKPOINTS", "RESERVE_EVENTS",
           "RESERVE_SAMPLES", "GROW_HISTORY", "GROW_BREAKPOINTS", "GROW_EVENTS", "GROW_SAMPLES"]


#: Rows of each buffer one grid step can fill at most (every switch of a step, up to
#: MAX_SWITCHES_PER_STEP, adds an anchor, a breakpoint and an event; a torsional stick and
#: its end add one more anchor each; each graded sub-step, up to MAX_GRADED_PER_STEP, one
#: anchor).
RESERVE_ANCHORS = 4 * MAX_SWITCHES_PER_STEP + 8 + MAX_GRADED_PER_STEP
RESERVE_BREAKPOINTS = 2 * MAX_SWITCHES_PER_STEP + 4
RESERVE_EVENTS = 2 * MAX_SWITCHES_PER_STEP + 4
RESERVE_SAMPLES = 2
#: bits of iss[I_GROW]
GROW_HISTORY, GROW_BREAKPOINTS, GROW_EVENTS, GROW_SAMPLES = 1, 2, 4, 8


@njit_inline
def short_of_room(H, hidx, BP, bidx, rec, ev_t, iss, n_thresholds):
    """The buffers (bits ``GROW_*``) that might not hold what the next grid step adds.

    The event buffer counts only while it may still grow (``iss[I_EV_MAX]``): once at
    its cap, further events are counted but not stored.  Each of the user's
    ``n_thresholds`` may cross once on every piece of a step and once at every switch.
    """
    need = 0
    reserve_events = RESERVE_EVENTS + RESERVE_EVENTS * n_thresholds
    if H.shape[0] - hidx[1] < RESERVE_ANCHORS:
        need |= GROW_HISTORY
    if BP.shape[0] - bidx[1] < RESERVE_BREAKPOINTS:
        need |= GROW_BREAKPOINTS
    if ev_t.shape[0] < iss[I_EV_MAX] and ev_t.shape[0] - iss[I_NEV] < reserve_events:
        need |= GROW_EVENTS
    if rec.shape[1] - iss[I_NREC] < RESERVE_SAMPLES:
        need |= GROW_SAMPLES
    return need


@njit
def record(rec, iss, p, tab, t, y, mode, nD, s):
    """Append one output sample (a column, :func:`~drillsim.kernel.systems.sample`) at
    ``(t, y)`` (there is room: :func:`short_of_room`): the record's rows, ``NR`` or, for the
    top drive, ``NR_TOP_DRIVE`` (:func:`~drillsim.kernel.layout.record_rows`)."""
    n = iss[I_NREC]
    values = sample(p, tab, t, y, mode, nD, s)
    for row in range(rec.shape[0]):
        rec[row, n] = values[row]
    iss[I_NREC] = n + 1


@njit
def add_event(ev_t, ev_k, iss, t, code):
    """Count one event of ``code``, and store it while the event buffer has room."""
    iss[I_COUNT0 + code] += 1
    store_event(ev_t, ev_k, iss, t, code)


@njit_inline
def store_event(ev_t, ev_k, iss, t, code):
    """Count one event, and store it as ``code`` while the event buffer has room."""
    iss[I_EVENTS] += 1
    n = iss[I_NEV]
    if n < ev_t.shape[0]:
        ev_t[n] = t
        ev_k[n] = code
        iss[I_NEV] = n + 1


@njit_inline
def bp_push(BP, bidx, key):
    """Remember the delay key of a switch (ring buffer ``BP``, ``bidx = [head, count]``).

    A key equal to the newest one is not repeated; there is room (:func:`short_of_room`).
    """
    cap = BP.shape[0]
    head = bidx[0]
    count = bidx[1]
    if count > 0 and BP[(head + count - 1) % cap] == key:
        return
    BP[(head + count) % cap] = key
    bidx[1] = count + 1


def bp_grown(BP, bidx):
    """The breakpoint queue in a buffer twice as long (oldest first); ``bidx`` updated."""
    cap = BP.shape[0]
    G = np.zeros(2 * cap)
    G[:bidx[1]] = BP[(bidx[0] + np.arange(bidx[1])) % cap]
    bidx[0] = 0
    return G


@njit_inline
def bp_next(BP, bidx):
    """The key of the oldest switch not yet passed by the delayed point (NaN: none)."""
    if bidx[1] == 0:
        return np.nan
    return BP[bidx[0]]


@njit_inline
def bp_pop_passed(BP, bidx, delayed_key):
    """Forget the switches whose key the delayed point has passed."""
    cap = BP.shape[0]
    while bidx[1] > 0 and BP[bidx[0]] <= delayed_key:
        bidx[0] = (bidx[0] + 1) % cap
        bidx[1] -= 1

