"""Accuracy on request: the fixed step chosen for a tolerance, and an error estimate.

``simulate(params, t_end, tol=1e-4)`` asks for a relative accuracy of the run's
summary values.  drillsim keeps its fixed-step scheme (RK4 on a grid, events located
inside the steps, order 4) and chooses the step:

1. **A first step from the tolerance.**  The error of the summary values behaves as
   ``K h_s^4`` in the stretched step ``h_s = dt sqrt(n psi)`` of the axial dynamics
   (section 4, ``docs/numerics.md``); ``h_s = (tol / K)^(1/4)`` with the constant
   :data:`ERROR_CONSTANT`, measured on random parameter draws.
2. **Two companion runs** at ``2 dt`` and ``4 dt`` (on a second core when there is
   one: numba's kernels release the GIL) give the differences
   ``d1 = S(dt) - S(2 dt)`` and ``d2 = S(2 dt) - S(4 dt)`` of every summary value
   ``S``.  In the asymptotic regime ``d2 / d1 = 2^p`` with the scheme's order
   ``p = 4``; the ratio is also the *observed* order, which catches chaos
   (differences of no pattern; an order drop is told by the run's events, below).
   The estimate of ``S(dt)``'s error is twice Richardson's
   ``|d1| / (2^p - 1)`` (Richardson's is about unbiased; doubled, it bounds the
   error), with ``p = log2(d2 / d1)`` clamped to ``[1, 4]``, or ``p = 3`` when the
   observed order is above 6 (the runs are not yet asymptotic); ``p = 4`` when the run
   at ``4 dt`` is far off on the other side (``d2 / d1 < -16``: too coarse to show
   the order); and ``|d1|`` itself when the ratio shows no convergence.
   **Square-root points.**  A run whose torsional sticks began while the bit slipped
   axially (:func:`square_root_points`) has, one blade spacing after each, a
   square-root point of the delayed term; the kernel grades its steps towards each
   (``graded_step`` of :mod:`drillsim.kernel.loop`), which keeps the order 4 there, so the
   estimate treats such a run as any other (``docs/numerics.md``, "Where the order
   drops"); the count is kept in the estimate.
3. **Refinement.**  If the largest relative estimate exceeds ``tol``, the step is
   halved once or twice (as the estimate and its order ask), so that the runs already
   made are the new companions, at most :data:`MAX_REFINEMENTS` times, and not again
   when a smaller step did not reduce the estimate (chaos; except once, with two
   halvings, when the runs at ``dt`` and ``2 dt`` do not yet see the same number of
   torsional sticks), when meeting ``tol`` would need more halvings than the
   refinements left can make (at the observed order, or, where the runs show no
   convergence, at the order shown by the estimate's fall since the last attempt), or
   when the next refinement's runs would end past ``time_limit``
   (the duration guard covers the whole search: the first attempt with its companions
   before any run, each refinement before it starts); if the estimate still exceeds
   ``tol`` a :class:`ToleranceWarning` says which value and why.

The values reported are those of the run at ``dt`` (not extrapolated), with their
estimates in :attr:`~drillsim.result.SimulationResult.error_estimate`.  A relative
error is taken against the value itself or, when the value is near zero, against
1e-3 of its natural scale (``scales``), whichever is larger.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import math
import os
import threading
import time
import warnings
from typing import TYPE_CHECKING

import numpy as np

from ._cores import usable_cores
from ._jit import NUMBA_ENABLED
from .events import EventKind, Mode, Model, Status

if TYPE_CHECKING:
    from collections.abc import Callable
    from .params import Params
    from .result import SimulationResult

__all__ = ["DEFAULT_TOL", "ERROR_CONSTANT", "MAX_REFINEMENTS", "QUANTITIES", "ErrorEstimate",
           "QuantityEstimate", "ToleranceWarning", "initial_step", "square_root_points", "estimate", "solve", "continue_estimated"]

#: The tolerance used when neither ``dt`` nor ``tol`` is given.
DEFAULT_TOL = 1e-4
#: ``K`` of the error model ``K h_s^4`` that gives the first step: the median over random
#: parameter draws (``benchmarks/accuracy_panel.py``, ``docs/numerics.md``).
ERROR_CONSTANT = 0.25
#: The largest stretched step ``dt sqrt(n psi)`` tried first: the companion at ``4 dt``
#: then stays below ``h_s = 0.8``, where the error still behaves like ``h^4`` for most
#: parameters (beyond it the estimate loses its footing and costs refinements).
MAX_FIRST_STRETCHED_STEP = 0.2
#: Refinements of the step after the first attempt, at most (each halves it once or twice,
#: so a hopeless tolerance costs at most 64 times the first run; the duration guard still
#: applies).
MAX_REFINEMENTS = 3
#: The summary values whose accuracy a tolerance asks for.
QUANTITIES = ("std_dphi", "rms_dphi", "mean_lambda_n_g", "axial_stick_fraction",
              "torsional_stick_fraction", "t_bounce")
#: An observed order above this says the runs are not yet in the asymptotic regime.
PREASYMPTOTIC_ORDER = 6.0
#: Richardson's estimate is about unbiased: half the time a little below the error.  It is
#: doubled, so that it bounds the error (the panel of docs/numerics.md shows how often).
SAFETY = 2.0
#: Fraction of a value's natural scale below which a value counts as zero.
SCALE_FLOOR = 1e-3


class ToleranceWarning(UserWarning):
    """The error estimate of a run exceeds the tolerance asked for."""


def scales(params, duration) -> dict:
    """The natural scale of each summary value: ``omega0^2`` for ``std_dphi``, ``omega0``
    for ``rms_dphi``, ``lam_n`` for the friction, 1 for the fractions, the run's
    ``duration`` for the bouncing time."""
    return {"std_dphi": params.omega0 ** 2, "rms_dphi": params.omega0,
            "mean_lambda_n_g": max(params.lam_n, 1e-300), "axial_stick_fraction": 1.0,
            "torsional_stick_fraction": 1.0, "t_bounce": duration}


@dataclasses.dataclass(frozen=True)
class QuantityEstimate:
    """The error estimate of one summary value.

    Attributes
    ----------
    value : float
        The value at ``dt``.
    error : float
        The estimated absolute error of ``value``.
    relative : float
        ``error`` relative to ``max(|value|, 1e-3 scale)``.
    observed_order : float
        ``log2(d2 / d1)``, NaN when the differences show no convergence.
    """

    value: float
    error: float
    relative: float
    observed_order: float


@dataclasses.dataclass(frozen=True)
class ErrorEstimate:
    """The error estimate of a run's summary values.

    Attributes
    ----------
    tol : float
        The tolerance asked for.
    dt : float
        The step of the run.
    value : float
        The largest relative estimate (``inf`` when the three runs disagree on
        bouncing, or a value exists in one only).
    worst : str or None
        The summary value with that estimate.
    quantities : dict
        ``name -> QuantityEstimate`` for every value the run has.
    attempts : int
        Steps tried (1 when the first step met the tolerance).
    note : str
        Why the estimate may not be reliable (empty when it is).
    square_root_points : int
        The run's torsional sticks that began while the bit slipped axially
        (:func:`square_root_points`), whose delayed images the kernel approached with
        graded steps.
    """

    tol: float
    dt: float
    value: float
    worst: str | None
    quantities: dict
    attempts: int
    note: str
    square_root_points: int = 0

    @property
    def met(self) -> bool:
        """True when the estimate is within the tolerance."""
        return self.value <= self.tol


def initial_step(params: Params, tol: float) -> float:
    """The first step tried for ``tol``: ``(tol / ERROR_CONSTANT)^(1/4) / sqrt(n psi)``.

    At most ``MAX_FIRST_STRETCHED_STEP / sqrt(n psi)`` and ``tau_n0 / 20``, like
    :func:`drillsim.default_dt` (20 steps per delay).
    """
    h_s = min((tol / ERROR_CONSTANT) ** 0.25, MAX_FIRST_STRETCHED_STEP)
    return min(h_s / params.sqrt_npsi, params.tau_n0 / 20.0)


#: The events that decide the axial mode at a torsional stick: the axial ones (their mode
#: after), and the torsional ones (after which the mode is the recorded one).
_MODE_EVENTS = ((EventKind.AXIAL_STICK, Mode.AXIAL_STICK), (EventKind.SLIP_DOWN, Mode.SLIP_DOWN),
                (EventKind.SLIP_UP, Mode.SLIP_UP), (EventKind.TORSIONAL_SLIP, -1),
                (EventKind.TORSIONAL_STICK, -1))


def square_root_points(result: SimulationResult) -> int:
    """The torsional sticks of ``result`` that began while the bit slipped axially.

    Such a stick stops the bit turning (``Theta' -> 0`` linearly) while ``X`` still moves,
    so the bottom-hole profile has ``X_s - X ~ sqrt(Theta_s - Theta)`` at the stick's
    angle, and one blade spacing later the delayed term of (2.10)-(2.12) has a
    square-root point in time (``docs/numerics.md``, "Where the order drops").  A stick
    entered from axial stick (``X`` already still) leaves none.

    The axial mode at a stick is the one of the axial event just before it or, when a
    torsional slip lies between (the bit restarted from rest in a mode no event names),
    of the last recorded sample between that slip and the stick; a stick whose mode
    neither tells (a run recorded sparsely, events not stored past ``max_events``)
    counts as one, so that the count errs on the side of caution.  Only the full model
    has these points (the reduced model has no delay, the other systems do not stop
    the bit).
    """
    if result.model != Model.FULL:
        return 0
    times = [result.events.times_of(kind) for kind, _ in _MODE_EVENTS]
    t = np.concatenate(times)
    after = np.concatenate([np.full(len(x), mode) for x, (_, mode) in zip(times, _MODE_EVENTS)])
    order = np.argsort(t, kind="stable")
    t, after = t[order], after[order]
    sticks = np.flatnonzero(np.concatenate([np.zeros(len(x), bool) for x in times[:-1]]
                                           + [np.ones(len(times[-1]), bool)])[order])
    previous = sticks - 1
    has_previous = previous >= 0
    mode = np.where(has_previous, after[np.maximum(previous, 0)], -1)
    # after a torsional event, or at the start: the last sample between it and the stick
    t_previous = np.where(has_previous, t[np.maximum(previous, 0)], -np.inf)
    j = np.searchsorted(result.t, t[sticks]) - 1
    sampled = (j >= 0) & (result.t[np.maximum(j, 0)] > t_previous)
    recorded = np.where(sampled, np.asarray(result.mode)[np.maximum(j, 0)], -1)
    mode = np.where(mode >= 0, mode, recorded)
    slipping = int(np.count_nonzero(mode != Mode.AXIAL_STICK))
    return slipping + max(_torsional_sticks(result) - len(sticks), 0)


def _torsional_sticks(result: SimulationResult) -> int:
    """The number of torsional sticks of ``result`` (counted, stored or not)."""
    return result.stats.counts.get(EventKind.TORSIONAL_STICK, 0)


def _summary_values(result) -> dict:
    s = result.summary()
    return {k: s.get(k) for k in QUANTITIES}


def estimate(fine: SimulationResult, middle: SimulationResult, coarse: SimulationResult,
             params: Params, tol: float, attempts: int = 1) -> ErrorEstimate:
    """The error estimate of ``fine``'s summary from runs at ``dt``, ``2 dt`` and ``4 dt``.

    The run at ``4 dt`` only serves to observe the order: where it failed, bounced
    unlike the others or lacks a value, the estimate assumes the scheme's order 4
    from the runs at ``dt`` and ``2 dt`` and says so in its ``note``; where it has
    another number of torsional sticks than the run at ``dt``, the order 3 (it is not
    yet asymptotic).  Where the runs at ``dt`` and ``2 dt`` have different numbers of
    torsional sticks, their difference is the estimate (no order can be seen).
    """
    s1, s2, s4 = (_summary_values(r) for r in (fine, middle, coarse))
    sticks = [_torsional_sticks(r) for r in (fine, middle, coarse)]
    resolved = sticks[0] == sticks[1]
    coarse_usable = (coarse.status == fine.status and coarse.bounced == fine.bounced
                     and sticks[2] == sticks[0])
    duration = max(fine.t_final - fine.t_start, 1e-300)
    scale = scales(params, duration)
    out, notes = {}, []
    roots = square_root_points(fine)
    worst, largest = None, 0.0
    assumed = 4.0       # the order assumed where the run at 4 dt cannot show one
    if fine.bounced != middle.bounced or fine.status != middle.status:
        notes.append(f"the runs at dt and 2 dt end differently ({fine.status}, "
                     f"{middle.status})")
        worst, largest = "t_bounce" if fine.bounced or middle.bounced else None, math.inf
    elif not resolved:
        notes.append(f"the runs at dt and 2 dt have {sticks[0]} and {sticks[1]} torsional "
                     "sticks: their differences are of the events, not of an error that "
                     "converges")
    elif not coarse_usable:
        if coarse.status != fine.status or coarse.bounced != fine.bounced:
            notes.append(f"the run at 4 dt ended differently ({coarse.status}): order 4 assumed")
        else:
            # a coarse run that misses or adds a stick is not yet asymptotic, and the run at
            # 2 dt may not be either (as for an observed order above 6): order 3 assumed
            assumed = 3.0
            notes.append(f"the run at 4 dt has {sticks[2]} torsional sticks, not {sticks[0]}: "
                         "order 3 assumed")
    for name in QUANTITIES:
        a, b, c = s1[name], s2[name], s4[name] if coarse_usable else None
        if a is None:
            continue
        if b is None:
            out[name] = QuantityEstimate(a, math.inf, math.inf, math.nan)
            worst, largest = name, math.inf
            continue
        d1 = a - b
        floor = SCALE_FLOOR * scale[name]
        tiny = 1e-13 * max(abs(a), floor)
        if abs(d1) <= tiny or not resolved:
            order, error = math.nan, abs(d1)
        elif c is None:
            order, error = math.nan, SAFETY * abs(d1) / (2.0 ** assumed - 1.0)
        elif (c - b) / (b - a) > 2.0:
            order = math.log2((c - b) / (b - a))
            # far above 4 the coarse runs are not yet asymptotic, and d1 may not be either:
            # then no more than order 3 is assumed
            effective = min(order, 4.0) if order <= PREASYMPTOTIC_ORDER else 3.0
            error = SAFETY * abs(d1) / (2.0 ** effective - 1.0)
            if order > PREASYMPTOTIC_ORDER:
                notes.append(f"{name}: observed order {order:.2f}, far above the scheme's 4: "
                             "the steps are not yet asymptotic, order 3 assumed")
            if order < 3.5:
                notes.append(f"{name}: observed order {order:.2f}, below the scheme's 4 (a "
                             "singularity in the delayed term? docs/numerics.md)")
        elif (c - b) / (b - a) < -16.0:
            # the run at 4 dt is far off, on the other side: too coarse to show the order;
            # the runs at dt and 2 dt are taken as asymptotic (order 4)
            order, error = math.nan, SAFETY * abs(d1) / 15.0
        else:
            # no convergence seen between 4 dt, 2 dt and dt: |d1| is all one can say
            order, error = math.nan, abs(d1)
            if abs(d1) / max(abs(a), floor) > tol:
                notes.append(f"{name}: the runs at dt, 2 dt and 4 dt show no convergence "
                             "(chaos, or steps too coarse)")
        relative = error / max(abs(a), floor)
        out[name] = QuantityEstimate(a, error, relative, order)
        if relative > largest:
            worst, largest = name, relative
    return ErrorEstimate(tol, fine.dt, largest, worst, out, attempts, "; ".join(notes), roots)


# -- the companions: on a second thread when it helps ----------------------------------
_pool = None
_pool_pid = None
_pool_lock = threading.Lock()


def _companion_pool():
    """A one-thread pool for the companion runs (re-created after a fork)."""
    global _pool, _pool_pid
    with _pool_lock:
        if _pool is None or _pool_pid != os.getpid():
            _pool = cf.ThreadPoolExecutor(1, thread_name_prefix="drillsim-companions")
            _pool_pid = os.getpid()
        return _pool


def _parallel() -> bool:
    return NUMBA_ENABLED and usable_cores() > 1


def _in_parallel(main, companions):
    """``main()`` here and ``companions(should_stop)`` on the companion thread when it helps."""
    stop = threading.Event()
    if not _parallel():
        return main(), companions(None)
    future = _companion_pool().submit(companions, stop.is_set)
    try:
        first = main()
    except BaseException:
        stop.set()
        raise
    return first, future.result()


#: The work of one attempt in runs at its step: the run at ``dt`` and its companions at
#: ``2 dt`` and ``4 dt``.
ATTEMPT_WORK = 1.0 + 0.5 + 0.25


def solve(run: Callable[..., SimulationResult], params: Params, tol: float, dt0: float,
          dt_max: float, *, seconds: Callable[[float], float] | None = None,
          time_limit: float = math.inf) -> tuple:
    """Run at the step that meets ``tol``; returns ``(fine, middle, coarse, estimate)``.

    Parameters
    ----------
    run : callable
        ``run(dt, record, should_stop) -> SimulationResult``: one run at step ``dt``
        (``record`` False: nothing but the summary is needed; ``should_stop`` a
        callable polled between chunks, or None).
    params : Params
    tol : float
    dt0 : float
        The first step to try.
    dt_max : float
        The largest step allowed (the companions run at up to ``4 dt``, so ``dt`` is at
        most ``dt_max / 4``).
    seconds : callable, optional
        ``seconds(dt)``: the estimated duration of one run at ``dt``
        (:func:`drillsim.integrator.estimated_seconds`).
    time_limit : float
        The duration guard of the whole search: a refinement whose new runs would end
        after ``time_limit`` seconds from the start of the search is not made (with
        ``seconds``).

    Notes
    -----
    A refinement halves the step once or twice (as many times as the estimate and its
    observed order say are needed), so that the runs already made serve as the new
    companions: after the first attempt, most refinements cost one new run.

    The search gives up early, with a :class:`ToleranceWarning` saying why, when
    refining cannot pay: when meeting ``tol`` at the observed order needs more
    halvings than the refinements left can make (each makes at most two), or when the
    next refinement's runs would exceed ``time_limit``.
    """
    dt = min(dt0, dt_max / 4.0)
    made = {}                          # halvings of dt -> result (dt * 2**-k)

    def runs_at(k):
        """The runs at dt 2^-k (recorded), 2^(1-k) and 2^(2-k), made where missing."""
        fine_k, middle_k, coarse_k = k, k - 1, k - 2
        missing = [j for j in (middle_k, coarse_k) if j not in made]
        step = dt * 2.0 ** -k

        def main():
            return run(step, True, None)

        def companions(should_stop):
            return {j: run(dt * 2.0 ** -j, False, should_stop) for j in missing}

        made[fine_k], extra = _in_parallel(main, companions)
        made.update(extra)
        return made[fine_k], made[middle_k], made[coarse_k]

    def stopped(est, why):
        return dataclasses.replace(est, note="; ".join(filter(None, [est.note, why])))

    def time_left(step):
        """Whether the runs of a refinement by ``step`` halvings end within ``time_limit``
        (the estimate is marked stopped when not)."""
        nonlocal est
        if seconds is None:
            return True
        new = [j for j in (k + step, k + step - 1, k + step - 2) if j not in made]
        needed = sum(seconds(dt * 2.0 ** -j) for j in new)
        elapsed = time.perf_counter() - start
        if elapsed + needed > time_limit:
            est = stopped(est, f"refinement stopped by time_limit = {time_limit:g} s: the "
                               f"next step's runs would take about {needed:.3g} s more "
                               f"after {elapsed:.3g} s")
            return False
        return True

    start = time.perf_counter()
    k, previous, previous_k, attempt = 0, math.inf, 0, 0
    unresolved_left = True
    while True:
        attempt += 1
        fine, middle, coarse = runs_at(k)
        est = estimate(fine, middle, coarse, params, tol, attempt)
        if est.met or attempt == MAX_REFINEMENTS + 1 or fine.status == Status.FAILED:
            break
        if attempt > 1 and est.value >= previous:
            if unresolved_left and _torsional_sticks(fine) != _torsional_sticks(middle):
                # the runs at dt and 2 dt do not yet see the same sticks: their difference is
                # of the events, not of an error; two halvings, once, before judging
                unresolved_left = False
                previous, previous_k = est.value, k
                if not time_left(2):
                    break
                k += 2
                continue
            # a smaller step did not help: chaos, or an error that does not converge
            est = stopped(est, "a smaller step did not reduce the estimate: refinement stopped")
            break
        q = est.quantities.get(est.worst)
        observed = q is not None and q.observed_order == q.observed_order
        order = min(max(q.observed_order if observed else 4.0, 1.0), 4.0)
        basis = "the observed order" if observed else "the assumed order"
        if not observed and k > 0 and previous < math.inf:
            # no order seen (the runs show no convergence): the estimate's fall per halving
            # since the last attempt is all the evidence of what refining buys
            fall = math.log2(previous / est.value) / (k - previous_k)
            if fall < order:
                order, basis = fall, "the order shown by the estimate's fall,"
        previous, previous_k = est.value, k
        halvings = math.log2(est.value / tol) / order if est.value < math.inf else 2.0
        left = MAX_REFINEMENTS + 1 - attempt
        if halvings > 2 * left + 0.5:
            est = stopped(est, f"refinement cannot pay: at {basis} {order:.2g}, meeting tol "
                               f"needs a step about {2.0 ** halvings:.3g} times smaller, more "
                               f"than the {left} refinement(s) left can make: refinement "
                               "stopped (give a larger tol, or a fixed dt)")
            break
        step = 1 if halvings <= 1.0 else 2
        if not time_left(step):
            break
        k += step
    if not est.met:
        _warn(est)
    return fine, middle, coarse, est


def _warn(est):
    warnings.warn(
        f"the error estimate {est.value:.3g} of {est.worst} exceeds tol = {est.tol:g} at "
        f"dt = {est.dt:.3g} after {est.attempts} attempt(s)"
        + (f" ({est.note})" if est.note else ""), ToleranceWarning, stacklevel=4)


def continue_estimated(advance: Callable[..., SimulationResult], result: SimulationResult,
                       companions: tuple[SimulationResult, ...]) -> SimulationResult:
    """Continue ``result`` and its companion runs; the continuation's own estimate.

    ``advance(source, record, should_stop)`` continues one run.  The step is the one
    chosen for the first stretch, so the estimate can only be reported (and warned
    about), not met by refining.
    """
    middle, coarse = companions
    fine, (middle, coarse) = _in_parallel(
        lambda: advance(result, True, None),
        lambda should_stop: (advance(middle, False, should_stop),
                             advance(coarse, False, should_stop)))
    est = estimate(fine, middle, coarse, fine.params, result.error_estimate.tol)
    if not est.met:
        _warn(est)
    return fine.with_estimate(est, (middle, coarse))
