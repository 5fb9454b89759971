"""What every simulation driver shares: its common arguments and how it runs a segment.

The drivers (:func:`drillsim.simulate` for the full model and its imposed-rotation
and imposed-delay variants, :func:`drillsim.torsional.simulate` for the reduced model,
:func:`drillsim.axial.simulate_fast` for the fast subsystem) validate their own
arguments, build the past, and then all do the same: validate the shared arguments
(:class:`~drillsim.arguments.RunArguments`, in :mod:`drillsim.arguments` below the
results, and importable from here), set up an :class:`~drillsim.integrator.Integrator` and run it
(:func:`simulate_with`, :func:`with_tolerance`), or return the not-drilling result.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V
from .arguments import (RK4_IMAGINARY_LIMIT, STOPPABLE, RunArguments, initial_state,  # noqa: F401
                        record_every_value, stability_limit, step_value, stop_mask, thresholds_of)
from .events import EventList, Model, RunStats, Status
from .integrator import Integrals, Integrator, Segment, check_duration, estimated_seconds, run_span
from .kernel import layout as L
from .params import Params
from .result import SimulationResult

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from numpy.typing import ArrayLike
    from .tables import HermiteTable

__all__ = ["RunArguments", "simulate_with", "with_tolerance", "stability_limit", "step_value",
           "not_drilling", "stop_mask", "thresholds_of", "record_every_value", "initial_state",
           "STOPPABLE", "tolerance_steps", "check_first_attempt"]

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
    drive's, a string's), below the model's: the tolerance's steps stay below it (a fixed
    ``args.dt`` beyond it was refused by :meth:`RunArguments.validate`).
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
        return run(args.dt, True, None)
    tol = default_tol if tol is None else V.real("tol", tol, gt=0, lt=1,
                                                 valid="0 < tol < 1 (a relative error)")
    dt0, limit = tolerance_steps(params, tol, first_step, step_limit)
    check_first_attempt(span, dt0, args.time_limit)
    build(dt0)      # a bad imposed function or history is refused before any run starts
    fine, middle, coarse, est = accuracy.solve(
        run, params, tol, dt0, limit, seconds=lambda dt: estimated_seconds(span, dt),
        time_limit=args.time_limit)
    return fine.with_estimate(est, (middle, coarse))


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
