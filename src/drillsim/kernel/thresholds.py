"""User events as data: thresholds on recorded quantities, located like the built-in events.

A threshold is a row of the table ``th`` (columns ``TH_*`` of
:mod:`~drillsim.kernel.layout`): the recorded quantity (a row ``R_*`` of
:func:`~drillsim.kernel.systems.sample`), a level, the direction that counts, whether the
run stops there, the side the quantity is on, the crossings counted and a band.  Its
distance ``side (level - q) + band`` is positive while the quantity has not passed the
level; the band (64 units of round-off of the level) keeps a quantity that the model
holds on the level (the weight on bit through an axial stick is ``W0`` to round-off)
from crossing it at every step, and makes a quantity that starts on its level count as
above it.  At a crossing the quantity changes side, and the event is stored when its
direction is the one asked for.

Two kinds of rows, one location:

- a **terminal** threshold ends the run, so it cuts the step like a switch: all
  terminal rows share the event slot ``SLOT_THRESHOLD`` (:func:`nearest`), located with
  the other slots;
- the others only **observe**: they change nothing of the trajectory (not a single
  bit: the steps are not cut), and their crossings are located after each accepted
  piece of a step on the same RK4 sub-step
  (:func:`~drillsim.kernel.crossing.observe_thresholds`), to the same ``dt**5``.

A quantity may also jump across its level at a switch (the friction, and with it the
weight and torque on bit, jumps where the mode changes): :func:`jumps` records that
crossing at the switch.  Inside a torsional stick the state moves linearly and the
forces are frozen, so a crossing there is solved exactly (:func:`stick_crossing`).
"""

import math

from .._jit import njit, njit_inline
from .buffers import store_event
from .systems import sample
from .layout import (EV_USER0, STOPPED, TH_BAND, TH_COUNT, TH_DIRECTION, TH_LEVEL, TH_ROW, TH_SIDE,
                     TH_TERMINAL)

__all__ = ["quantities", "arm", "distance", "nearest", "cross", "jumps", "stick_crossing"]


@njit
def quantities(p, tab, t, y, mode, nD):
    """The recorded quantities at ``(t, y)`` (:func:`~drillsim.kernel.systems.sample`; no
    delay), compiled once for every threshold function: none of them is in the hot loop
    (each is called only when the run has thresholds), so none is inlined."""
    return sample(p, tab, t, y, mode, nD, math.nan)


@njit
def arm(th, p, tab, t, y, mode, nD):
    """Decide the side of every threshold not yet armed (``TH_SIDE == 0``) at ``(t, y)``."""
    if th.shape[0] == 0:
        return
    values = quantities(p, tab, t, y, mode, nD)
    for i in range(th.shape[0]):
        if th[i, TH_SIDE] == 0.0:
            th[i, TH_SIDE] = 1.0 if values[int(th[i, TH_ROW])] < th[i, TH_LEVEL] else -1.0


@njit_inline
def _distance(th, i, values):
    return th[i, TH_SIDE] * (th[i, TH_LEVEL] - values[int(th[i, TH_ROW])]) + th[i, TH_BAND]


@njit
def distance(th, i, p, tab, t, y, mode, nD):
    """The signed distance of threshold ``i`` at ``(t, y)``: positive before its level."""
    return _distance(th, i, quantities(p, tab, t, y, mode, nD))


@njit
def nearest(th, p, tab, t, y, mode, nD):
    """The event function of the threshold slot: the least distance of the terminal rows
    (``inf`` without any), and the row that attains it."""
    best = math.inf
    row = -1
    if th.shape[0] == 0:
        return best, row
    values = quantities(p, tab, t, y, mode, nD)
    for i in range(th.shape[0]):
        if th[i, TH_TERMINAL] != 0.0:
            e = _distance(th, i, values)
            if e < best:
                best = e
                row = i
    return best, row


@njit
def cross(th, i, ev_t, ev_k, iss, t):
    """Threshold ``i`` crossed at ``t``: it changes side, and its event is stored when its
    direction is the one asked for (+1 rising, -1 falling, 0 either).  Returns ``STOPPED``
    for a terminal threshold whose event counts, else 0."""
    old_side = th[i, TH_SIDE]
    th[i, TH_SIDE] = -old_side
    direction = th[i, TH_DIRECTION]
    if direction == 0.0 or direction == old_side:
        th[i, TH_COUNT] += 1.0
        store_event(ev_t, ev_k, iss, t, EV_USER0 + i)
        if th[i, TH_TERMINAL] != 0.0:
            return STOPPED
    return 0


@njit
def jumps(th, ev_t, ev_k, iss, p, tab, t, y, mode, nD):
    """The crossings of quantities that jumped across their level at a switch at ``t``
    (called with the new mode).  Returns ``STOPPED`` when a terminal one counts, else 0."""
    status = 0
    if th.shape[0] == 0:
        return status
    values = quantities(p, tab, t, y, mode, nD)
    for i in range(th.shape[0]):
        if _distance(th, i, values) <= 0.0:
            if cross(th, i, ev_t, ev_k, iss, t) == STOPPED:
                status = STOPPED
    return status


@njit
def stick_crossing(th, p, tab, t, y0, y1, mode, nD, t1, ev_t, ev_k, iss):
    """The crossings on ``[t, t1]`` inside a torsional stick, solved exactly.

    The state moves linearly from ``y0`` to ``y1`` there (``u`` and ``phi`` fall at ``v0``
    and ``omega0``, the forces are frozen), so each distance is linear and its zero exact.
    The observing thresholds are crossed (stored) at once; returns the time of the first
    terminal crossing, ``t1`` when there is none.
    """
    if th.shape[0] == 0:
        return t1
    start = quantities(p, tab, t, y0, mode, nD)
    end = quantities(p, tab, t1, y1, mode, nD)
    t_stop = t1
    for terminal in (True, False):
        for i in range(th.shape[0]):
            if (th[i, TH_TERMINAL] != 0.0) != terminal:
                continue
            e0 = _distance(th, i, start)
            e1 = _distance(th, i, end)
            if e0 > 0.0 and e1 <= 0.0:
                tc = t + (t1 - t) * e0 / (e0 - e1)
                if terminal:
                    if tc < t_stop:
                        t_stop = tc
                elif tc <= t_stop:
                    cross(th, i, ev_t, ev_k, iss, tc)
    return t_stop
