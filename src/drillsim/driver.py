"""What every simulation driver shares: its common arguments and how it runs a segment.

The drivers (:func:`drillsim.simulate` for the full model and its imposed-rotation
and imposed-delay variants, :func:`drillsim.torsional.simulate` for the reduced model,
:func:`drillsim.axial.simulate_fast` for the fast subsystem) validate their own
arguments, build the past, and then all do the same: validate the shared arguments
(:class:`RunArguments`), set up an :class:`~drillsim.integrator.Integrator` and run it
(:func:`simulate_with`, :func:`with_tolerance`), or return the not-drilling result.
"""

from __future__ import annotations

import collections.abc
import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V
from .events import EventKind, EventList, Model, RunStats, Status, Threshold
from .integrator import (DEFAULT_MAX_EVENTS, DEFAULT_TIME_LIMIT, Integrals, Integrator, Segment,
                         check_duration, estimated_seconds, run_span)
from .kernel import layout as L
from .params import Params
from .result import SimulationResult

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence
    from numpy.typing import ArrayLike
    from .integrator import Progress
    from .tables import HermiteTable

__all__ = ["RunArguments", "simulate_with", "with_tolerance", "stability_limit", "step_value",
           "not_drilling", "stop_mask", "thresholds_of", "record_every_value", "initial_state",
           "STOPPABLE", "tolerance_steps", "check_first_attempt"]

#: The event kinds a run can be stopped on (``stop_on=``).
STOPPABLE = tuple(k.value for k in EventKind)


def record_every_value(value: int, name: str = "record_every") -> int:
    """A sampling interval: an integer ``>= 0`` that fits the kernel's counters."""
    return V.integer(name, value, ge=0, le=2 ** 62, valid=f"{name} >= 0, below 2**62")


def stop_mask(stop_on: str | Threshold | Iterable[str | Threshold]) -> int:
    """The kernel's bit mask of the event kinds in ``stop_on`` (a kind or an iterable; its
    thresholds are :func:`thresholds_of`'s)."""
    kinds = V.names("stop_on", [k for k in _items(stop_on) if not isinstance(k, Threshold)],
                    STOPPABLE)   # an EventKind is its string
    mask = 0
    for kind in kinds:
        mask |= 1 << L.EVENT_CODES[EventKind(kind)]
    return mask


def _items(value, name="stop_on"):
    """The items of ``stop_on`` or ``record_events``: one kind or threshold, or a sequence."""
    if isinstance(value, (str, Threshold)):
        return [value]
    if isinstance(value, (bytes, dict)) or not isinstance(value, collections.abc.Iterable):
        raise ValueError(f"{name} must be a name, a drillsim.Threshold or a sequence of them "
                         f"(names among {', '.join(STOPPABLE)}); got {value!r}")
    return list(value)


def thresholds_of(stop_on: str | Threshold | Iterable[str | Threshold],
                  record_events: Threshold | Iterable[Threshold] = ()) -> tuple:
    """The user's events of a run: the thresholds of ``stop_on`` (made terminal) and those
    of ``record_events`` (as given), each a :class:`~drillsim.events.Threshold`."""
    recorded = _items(record_events, "record_events")
    for item in recorded:
        if not isinstance(item, Threshold):
            raise ValueError(f"record_events: {item!r} is not a drillsim.Threshold (the "
                             "built-in events are always recorded)")
    out = tuple(k.stopping() for k in _items(stop_on) if isinstance(k, Threshold))
    out += tuple(recorded)
    names = [t.name for t in out]
    duplicated = sorted({n for n in names if names.count(n) > 1})
    if duplicated:
        raise ValueError(f"stop_on/record_events: two thresholds named {duplicated[0]!r}; give "
                         "each its own name=")
    clash = sorted(set(names) & set(STOPPABLE))
    if clash:
        raise ValueError(f"stop_on/record_events: a threshold may not be named like the event "
                         f"kind {clash[0]!r}")
    return out


@dataclasses.dataclass(frozen=True)
class RunArguments:
    """The validated arguments every driver shares.

    Built by :meth:`validate`, which raises a ``ValueError`` naming the argument.
    """

    t_end: float
    dt: float | None
    record_every: int
    revolutions: float | None
    stop_mask: int
    progress: object
    time_limit: float
    max_events: int
    thresholds: tuple = ()

    @classmethod
    def validate(cls, params: Params, t_end: float | None, dt: float | None, record_every: int,
                 revolutions: float | None, stop_on: str | Iterable[str], *,
                 record_events: Threshold | Iterable[Threshold] = (),
                 progress: bool | Callable[[Progress], object] | None = None,
                 time_limit: float = DEFAULT_TIME_LIMIT, max_events: int = DEFAULT_MAX_EVENTS,
                 default_dt: Callable[[Params], float] | None) -> RunArguments:
        """Check the shared arguments.

        ``default_dt(params)`` is the step when ``dt`` is None; a ``default_dt`` of None
        leaves ``dt`` None (the step is then chosen for a tolerance).
        """
        V.instance("params", params, Params, "a drillsim.Params")
        if t_end is None and revolutions is None:
            raise ValueError("give t_end (dimensionless end time) or revolutions")
        t_end = math.inf if t_end is None else V.real("t_end", t_end, gt=0)
        if revolutions is not None:
            revolutions = V.real("revolutions", revolutions, gt=0)
        if dt is None and default_dt is not None:
            dt = default_dt(params)
        if dt is not None:
            dt = step_value(params, dt)
        if not (progress is None or isinstance(progress, bool) or callable(progress)):
            raise ValueError(f"progress must be True, False or a callable, got {progress!r}")
        time_limit = V.real("time_limit", time_limit, gt=0, allow_inf=True,
                            valid="time_limit > 0 seconds (inf: no limit)")
        max_events = V.integer("max_events", max_events, ge=0, le=2 ** 62)
        return cls(t_end, dt, record_every_value(record_every), revolutions,
                   stop_mask(stop_on), progress, time_limit, max_events,
                   thresholds_of(stop_on, record_events))


#: RK4 is stable for ``y' = i w y`` while ``|w dt| <= 2 sqrt(2)``.
RK4_IMAGINARY_LIMIT = 2.0 * math.sqrt(2.0)


def stability_limit(params: Params) -> float:
    """The largest step the scheme can take: ``2 sqrt(2) / sqrt(n psi)``.

    RK4's stability region reaches ``2 sqrt(2)`` along the imaginary axis.  The fastest
    oscillation of the model is the axial one, at the frequency ``sqrt(n psi)`` of
    (2.10) (1 in the stretched time of section 4); the torsional one has frequency 1
    (2.11); so ``dt sqrt(n psi) <= 2 sqrt(2)`` (and ``dt <= 2 sqrt(2)``).  Beyond it a
    run grows without bound or turns the bit backwards while looking like a result.
    """
    return RK4_IMAGINARY_LIMIT / max(params.sqrt_npsi, 1.0)


def step_value(params: Params, dt: float, name: str = "dt") -> float:
    """A step: ``0 < dt < tau_n0 / 4`` (the delay resolved) and within :func:`stability_limit`."""
    limit = stability_limit(params)
    resolution = params.tau_n0 / 4
    dt = V.real(name, dt, gt=0)
    if dt > limit:
        raise ValueError(f"{name} = {dt!r} is beyond the stability limit of the scheme: RK4 needs "
                         f"{name} sqrt(n psi) <= 2 sqrt(2), i.e. {name} <= {limit:.6g} here (the "
                         "axial oscillation, frequency sqrt(n psi), is the fastest of the "
                         "model); docs/numerics.md")
    if not dt < resolution:
        raise ValueError(f"{name} = {dt!r} is out of range; valid range: 0 < {name} < tau_n0/4 = "
                         f"{resolution:.6g} (the delay must span several steps)")
    return dt


def initial_state(params: Params, dphi0: float | None,
                  state0: Sequence[float] | None) -> list[float]:
    """The initial ``[u, u', phi, phi']``: ``state0``, or the nominal state kicked by ``dphi0``.

    The default kick is ``phi'(0) = 1e-3 omega0`` (``docs/model.md``).
    """
    if state0 is None:
        if dphi0 is None:
            dphi0 = 1e-3 * params.omega0
        dphi0 = V.real("dphi0", dphi0, ge=-params.omega0,
                       valid=f"dphi0 >= -omega0 = {-params.omega0:g}")
        state = [0.0, 0.0, 0.0, dphi0]
    else:
        state = list(V.real_vector("state0", state0, 4, labels=("u", "du", "phi", "dphi")))
    if params.omega0 + state[3] < 0.0:
        raise ValueError(f"state0: dphi = {state[3]!r} < -omega0 would turn the bit backwards; "
                         f"valid range: dphi >= {-params.omega0:g}")
    return state


def simulate_with(params: Params, model: Model, state: Sequence[float], anchors: ArrayLike | None,
                  args: RunArguments, *, kinks: Sequence[float] = (),
                  table: HermiteTable | None = None, system: dict | None = None,
                  should_stop: Callable[..., bool] | None = None) -> SimulationResult:
    """Set an :class:`Integrator` up and run it once: the common end of every driver.

    ``system`` holds the keyword arguments of the system's own (the reduced model's
    ``cutoff``, the top drive's ``top_drive`` and ``top_state``).
    """
    integrator = Integrator(params, model, state, anchors, args.dt, kinks=kinks, table=table,
                            max_events=args.max_events, **(system or {}))
    segment = integrator.advance(args.t_end, args.revolutions, record_every=args.record_every,
                                 stop_mask=args.stop_mask, thresholds=args.thresholds,
                                 progress=args.progress,
                                 time_limit=args.time_limit, should_stop=should_stop)
    return SimulationResult(params, segment, integrator, model)


def with_tolerance(params: Params, args: RunArguments, tol: float | None,
                   build: Callable[[float], tuple], *, default_tol: float,
                   first_step: Callable[[Params, float], float],
                   step_limit: float = math.inf) -> SimulationResult:
    """Run ``build`` at the step that meets ``tol`` (or at ``args.dt``); the drivers' end.

    ``build(dt) -> (model, state, anchors, kinks, table, system)`` sets a run up for a step
    (see :class:`~drillsim.integrator.Integrator`; ``system`` the keyword arguments of the
    system's own, a dict).  ``step_limit`` is a stability limit of the system's own (a top
    drive's), below the model's: a fixed ``args.dt`` beyond it is refused, and the
    tolerance's steps stay below it.
    With a fixed ``args.dt`` it runs once; otherwise :func:`drillsim.accuracy.solve`
    chooses the step and the result carries its ``error_estimate``.
    """
    from . import accuracy

    span = run_span(params, args.t_end, args.revolutions)

    def run(dt, record, should_stop):
        check_duration(span, dt, args.time_limit)    # before the tables of the run's size
        model, state, anchors, kinks, table, system = build(dt)
        a = dataclasses.replace(args, dt=dt, record_every=args.record_every if record else 0,
                                progress=args.progress if record else None)
        return simulate_with(params, model, list(state), anchors, a, kinks=kinks, table=table,
                             system=system, should_stop=should_stop)

    if args.dt is not None:
        if tol is not None:
            raise ValueError("give dt (a fixed step) or tol (an accuracy), not both")
        if args.dt > step_limit:
            raise ValueError(f"dt = {args.dt!r} is beyond the stability limit of the top drive's "
                             f"controller: RK4 needs dt <= {step_limit:.6g} here (the top's "
                             "motion under its gains, about 2.78 j / kp, is the fastest of the "
                             "model); docs/control.md")
        return run(args.dt, True, None)
    tol = default_tol if tol is None else V.real("tol", tol, gt=0, lt=1,
                                                 valid="0 < tol < 1 (a relative error)")
    dt0, limit = tolerance_steps(params, tol, first_step, step_limit)
    check_first_attempt(span, dt0, args.time_limit)
    build(dt0)      # a bad imposed function or history is refused before any run starts
    fine, middle, coarse, est = accuracy.solve(
        run, params, tol, dt0, limit, seconds=lambda dt: estimated_seconds(span, dt),
        time_limit=args.time_limit)
    fine.error_estimate = est
    fine._companions = (middle, coarse)
    return fine


def tolerance_steps(params: Params, tol: float, first_step: Callable[[Params, float], float],
                    step_limit: float = math.inf) -> tuple[float, float]:
    """``(dt0, limit)``: the first step a tolerance search tries, and the largest step any
    of its runs may take (the coarsest companion runs at ``4 dt``, kept inside the valid
    steps of :func:`step_value`)."""
    limit = 0.999 * min(stability_limit(params), params.tau_n0 / 4, step_limit)
    return min(first_step(params, tol), limit / 4.0), limit


def check_first_attempt(span: float, dt0: float, time_limit: float) -> None:
    """The duration guard of a tolerance search's first attempt: its run at ``dt0`` and
    the companions at ``2 dt0`` and ``4 dt0`` together (:func:`~drillsim.integrator.check_duration`); the
    refinements are guarded by :func:`drillsim.accuracy.solve` itself."""
    from .accuracy import ATTEMPT_WORK

    try:
        check_duration(span * ATTEMPT_WORK, dt0, time_limit)
    except ValueError as exc:
        raise ValueError(f"{exc} (a tolerance's first attempt: the run at dt and its two "
                         f"companion runs at 2 dt and 4 dt, {ATTEMPT_WORK:g} times the work "
                         "of one run)") from None


def not_drilling(params: Params, dt: float, state: Sequence[float],
                 model: Model = Model.FULL) -> SimulationResult:
    """The result for ``W0 <= lam``: the bit does not cut, there is nothing to integrate."""
    message = (f"not drilling: W0 = {params.W0:g} <= lam = {params.lam:g}, the weight on bit "
               "does not overcome the wearflat contact force (only frictional contact); nothing "
               "to integrate")
    stats = RunStats(0, 0, 0, 0, 0, 0, 0, 0, {})
    segment = Segment(np.empty((L.NR, 0)), EventList(np.empty(0), np.empty(0, int), {}),
                      Status.NOT_DRILLING, message, stats, 0.0,
                      Integrals(*([0.0] * 7)))
    return SimulationResult(params, segment, None, model, dt=dt, state0=state)
