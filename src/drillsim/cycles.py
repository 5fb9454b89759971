"""Cycle measures of a run: the events that bound its cycles, their spacing, the loop period.

The one home of the questions "when did each stick-slip cycle start" and "how long is
a cycle", asked by the torsional diagnostics (Figures 8, 11 and 15), the orbits
(:func:`drillsim.orbits.cycle_statistics`, :func:`drillsim.orbits.attractor`) and the
antiresonance study.  A torsional stick-slip cycle is bounded by two torsional stick
onsets (event ``torsional_stick``) or, equivalently, by two stick exits (event
``torsional_slip``); an axial cycle by two axial stick onsets (``axial_stick``).  The
functions read ``result.events`` and ``result.t``/``result.dphi`` only, so they work on
any run (full or reduced model), recorded at any ``record_every`` for the event-based
measures.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Iterable
    from .result import SimulationResult

__all__ = ["event_times", "spacing", "stick_slip_periods", "loop_period"]


def event_times(result: SimulationResult, kind: str, t_from: float = 0.0) -> np.ndarray:
    """Times of the events of ``kind`` (e.g. ``"torsional_stick"``) at or after ``t_from``.

    Consecutive ``torsional_stick`` times bound one torsional stick-slip cycle (stick,
    then slip until the next stick), consecutive ``torsional_slip`` times one cycle from
    stick exit to stick exit.  Returns a float array, possibly empty.
    """
    return np.array([t for t, k in result.events if k == kind and t >= t_from], dtype=float)


def spacing(times: Iterable[float], statistic: str = "median", least: int = 2) -> float:
    """The ``"median"`` or ``"mean"`` interval between consecutive ``times``.

    NaN with fewer than ``least`` times (at least 2: one interval).
    """
    if statistic not in ("median", "mean"):
        raise ValueError(f"statistic = {statistic!r} is not valid; valid values: median, mean")
    times = np.asarray(times, dtype=float)
    if times.size < max(int(least), 2):
        return float("nan")
    return float(getattr(np, statistic)(np.diff(times)))


def stick_slip_periods(result: SimulationResult, t_from: float) -> dict:
    """Median torsional and axial stick-slip periods of a run after ``t_from`` (Figure 11).

    Returns
    -------
    dict
        ``torsional_period`` and ``axial_period`` (median intervals between torsional,
        axial stick onsets; NaN with fewer than two), ``torsional_sticks``, ``axial_sticks``.
    """
    axial = event_times(result, "axial_stick", t_from)
    torsional = event_times(result, "torsional_stick", t_from)
    return {"torsional_period": spacing(torsional), "axial_period": spacing(axial),
            "torsional_sticks": int(torsional.size), "axial_sticks": int(axial.size)}


def loop_period(result: SimulationResult) -> float:
    """Mean time between upward zero crossings of ``phi'`` (one torsional loop; Figure 15).

    For an oscillation without stick, where no event bounds the cycles.  NaN with fewer
    than three crossings.
    """
    d = result.dphi
    up = np.flatnonzero((d[:-1] < 0) & (d[1:] >= 0))
    return spacing(result.t[up], "mean", least=3)
