"""Measurements on a run: the bit's speed extremes, the stick-slip cycles, the attractor.

The extremes of ``Theta' = omega0 + phi'`` are refined between samples: on the grid
interval around a sampled extreme ``Theta'`` is interpolated by the cubic Hermite of its
values and its rates ``Theta'' = phi''``, read from the recorded columns through (2.11),
``phi'' = T0 - torque - phi`` (``docs/model.md``), so that the extreme does not depend on
where the grid happens to fall (a plain sample maximum is off by ``O(dt^2)``).  Needs a
run recorded at every step (``record_every=1``).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from ..cycles import event_times, spacing
from ..dense import hermite
from ..events import Mode
from ..regimes import Regime

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from ..result import SimulationResult

__all__ = ["speed_extrema", "CycleStatistics", "cycle_statistics", "Attractor", "attractor",
           "REGIMES"]


def _refined(t, w, a, i, sign):
    """Extreme of the Hermite cubic of ``w`` (rates ``a``) on the intervals beside sample ``i``."""
    best = w[i]
    for j in (i - 1, i):
        if j < 0 or j + 1 >= t.size or t[j + 1] <= t[j]:
            continue
        h = t[j + 1] - t[j]
        # derivative of the cubic is quadratic in s: c2 s^2 + c1 s + c0
        y0, y1, m0, m1 = w[j], w[j + 1], a[j] * h, a[j + 1] * h
        c2 = 6.0 * (y0 - y1) + 3.0 * (m0 + m1)
        c1 = -6.0 * (y0 - y1) - 4.0 * m0 - 2.0 * m1
        c0 = m0
        roots = np.roots([c2, c1, c0]) if c2 != 0.0 else (np.array([-c0 / c1]) if c1 != 0.0
                                                            else np.array([]))
        for s in np.real(roots[np.isreal(roots)]):
            if 0.0 < s < 1.0:
                value = hermite(y0, y1, a[j], a[j + 1], h, s)
                best = max(best, value) if sign > 0 else min(best, value)
    return best


def speed_extrema(result: SimulationResult, t_from: float | None = None) -> tuple:
    """Largest and smallest angular speed ``Theta'`` of ``result`` on ``[t_from, end]``.

    Parameters
    ----------
    result : SimulationResult
        A run recorded at every step (full or reduced model).
    t_from : float, optional
        Start of the window (default: the whole run).

    Returns
    -------
    (float, float)
        ``max Theta'`` and ``min Theta'``, each refined between samples (see the module
        docstring); 0 exactly while the bit sticks.
    """
    _check_run(result)
    if t_from is None:
        inside = np.ones(result.t.size, bool)
    else:
        t_from = V.real("t_from", t_from, lt=float(result.t[-1]),
                        valid=f"t_from < the run's end {float(result.t[-1]):g}")
        inside = result.t >= t_from
    return _window_extreme(result, inside, +1), _window_extreme(result, inside, -1)


#: The fewest samples a run needs to be measured (its extremes refined between samples).
MIN_SAMPLES = 3


def _check_run(result):
    """A :class:`~drillsim.result.SimulationResult` with at least :data:`MIN_SAMPLES` samples."""
    from ..result import SimulationResult

    V.instance("result", result, SimulationResult, "a drillsim SimulationResult")
    if result.t.size < MIN_SAMPLES:
        raise ValueError(f"result: the run has {result.t.size} sample(s), too few to measure "
                         f"(at least {MIN_SAMPLES}); run it longer, recorded at every step "
                         "(record_every=1)")


@dataclasses.dataclass(frozen=True, repr=False)
class CycleStatistics(Display):
    """The stick-slip cycles of a run, one entry per cycle (stick exit to stick exit).

    Attributes
    ----------
    exits : ndarray
        Times of the torsional stick exits that bound the cycles.
    periods : ndarray
        Their spacing.
    dtheta_max, dtheta_min : ndarray
        Refined extremes of ``Theta'`` in each cycle.
    stick : ndarray
        Duration of the torsional stick that ends each cycle.
    """

    exits: np.ndarray
    periods: np.ndarray
    dtheta_max: np.ndarray
    dtheta_min: np.ndarray
    stick: np.ndarray

    QUANTITIES = {
        "exits": Quantity("1", "times of the torsional stick exits", ("exit",)),
        "periods": Quantity("1", "duration of the cycle", ("cycle",)),
        "dtheta_max": Quantity("1", "largest bit speed Theta' in the cycle", ("cycle",)),
        "dtheta_min": Quantity("1", "smallest bit speed Theta' in the cycle", ("cycle",)),
        "stick": Quantity("1", "duration of the stick that ends the cycle", ("cycle",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The period and the speed extremes of each cycle, against the cycle's start
        (:func:`drillsim.figures.results.plot_cycles`); returns the
        :class:`matplotlib.figure.Figure`."""
        from ..drawing.results import plot_cycles

        return plot_cycles(self, fig)


def cycle_statistics(result: SimulationResult, t_from: float = 0.0) -> CycleStatistics:
    """Period, speed extremes and stick time of every whole stick-slip cycle after ``t_from``.

    A cycle runs from one torsional stick exit (event ``torsional_slip``) to the next.
    ``result`` must be recorded at every step.
    """
    _check_run(result)
    t_from = V.real("t_from", t_from)
    exits = event_times(result, "torsional_slip", t_from)
    entries = event_times(result, "torsional_stick", -np.inf)
    highs, lows, sticks = [], [], []
    for a, b in zip(exits[:-1], exits[1:]):
        inside = (result.t >= a) & (result.t <= b)
        highs.append(_window_extreme(result, inside, +1))
        lows.append(_window_extreme(result, inside, -1))
        before = entries[(entries > a) & (entries < b)]
        sticks.append(b - before[-1] if before.size else 0.0)
    return CycleStatistics(exits=exits, periods=np.diff(exits), dtheta_max=np.array(highs),
                           dtheta_min=np.array(lows), stick=np.array(sticks))


def _window_extreme(result, inside, sign):
    params = result.params
    w = np.where(result.mode == Mode.TORSIONAL_STICK, 0.0, params.omega0 + result.dphi)
    a = np.where(result.mode == Mode.TORSIONAL_STICK, 0.0, params.T0 - result.torque - result.phi)
    idx = np.flatnonzero(inside)
    i = idx[np.argmax(sign * w[idx])]
    value = _refined(result.t, w, a, i, sign)
    return max(value, 0.0)


#: The regimes :func:`attractor` tells apart.
REGIMES = (Regime.STICK_SLIP, Regime.OSCILLATION, Regime.EQUILIBRIUM, Regime.BOUNCING,
           Regime.FAILED)

#: Longest period, in stick-slip cycles, that :func:`attractor` looks for.
MAX_CYCLES = 8


@dataclasses.dataclass(frozen=True, repr=False)
class Attractor(Display):
    """What a run settled on, measured over the whole run.

    Attributes
    ----------
    regime : Regime
        One of :data:`REGIMES`: ``"stick_slip"`` (the bit stopped), ``"oscillation"`` (it
        did not, but ``Theta'`` varied by more than the tolerance), ``"equilibrium"`` (it
        varied by less), ``"bouncing"`` (the run bounced), ``"failed"``.
    dtheta_max, dtheta_min : float
        Extremes of ``Theta'`` (NaN when bouncing or failed).
    stick_fraction : float
        Share of the time the bit spent in torsional stick.
    cycles : int or None
        For stick-slip: the smallest ``k <= MAX_CYCLES`` such that the spacing of the
        stick exits repeats every ``k`` exits to the relative tolerance (1: a periodic
        orbit crossing the stick exit once), 0 if none does (the spacing keeps changing:
        irregular, or periodic with more cycles than the window shows twice), None for
        the other regimes or fewer than four exits.
    period : float
        Mean spacing of the stick exits (NaN without).
    """

    regime: Regime
    dtheta_max: float
    dtheta_min: float
    stick_fraction: float
    cycles: int | None = None
    period: float = float("nan")

    QUANTITIES = {
        "regime": Quantity("", "what the run settled on"),
        "dtheta_max": Quantity("1", "largest bit speed Theta'"),
        "dtheta_min": Quantity("1", "smallest bit speed Theta'"),
        "stick_fraction": Quantity("1", "share of the time in torsional stick"),
        "cycles": Quantity("", "stick-slip cycles per repetition (0: none found)"),
        "period": Quantity("1", "mean spacing of the stick exits"),
    }


def _cycles(exits, tolerance):
    spacing = np.diff(exits)
    if spacing.size < 3:
        return None
    scale = tolerance * np.mean(spacing)
    for k in range(1, min(MAX_CYCLES, (spacing.size - 1) // 2) + 1):
        if np.max(np.abs(spacing[k:] - spacing[:-k])) <= scale:
            return k
    return 0


def attractor(result: SimulationResult, tolerance: float = 1e-3,
              cycle_tolerance: float = 1e-6) -> Attractor:
    """Classify the whole of ``result`` (a run recorded at every step) as an :class:`Attractor`.

    ``tolerance`` is relative to ``omega0``: a peak-to-peak variation of ``Theta'`` below
    ``tolerance * omega0`` counts as the equilibrium.  ``cycle_tolerance`` is relative to
    the mean spacing of the stick exits, for :attr:`Attractor.cycles`.
    """
    from ..result import SimulationResult

    V.instance("result", result, SimulationResult, "a drillsim SimulationResult")
    tolerance = V.real("tolerance", tolerance, gt=0)
    cycle_tolerance = V.real("cycle_tolerance", cycle_tolerance, gt=0)
    nan = float("nan")
    if result.bounced:
        return Attractor(Regime.BOUNCING, nan, nan, nan)
    if not result.success:
        return Attractor(Regime.FAILED, nan, nan, nan)
    _check_run(result)
    high, low = speed_extrema(result)
    fraction = result.summary()["torsional_stick_fraction"]
    if fraction > 0.0 or low == 0.0:
        exits = event_times(result, "torsional_slip", -np.inf)
        period = spacing(exits, "mean")
        return Attractor(Regime.STICK_SLIP, float(high), float(low), float(fraction),
                         _cycles(exits, cycle_tolerance), period)
    regime = (Regime.OSCILLATION if high - low > tolerance * result.params.omega0
              else Regime.EQUILIBRIUM)
    return Attractor(regime, float(high), float(low), float(fraction))
