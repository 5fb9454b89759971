"""The duration guard covers the whole tolerance search, which gives up early when
refining cannot pay (issue 24, item 3)."""

import math
import warnings

import pytest

import drillsim
from drillsim import accuracy
from drillsim.accuracy import ErrorEstimate, QuantityEstimate, ToleranceWarning
from drillsim.integrator import estimated_seconds

FIG11 = drillsim.Params.preset("fig11")
REFINED = FIG11.replace(lam=1.9, omega0=1.5)    # its first step misses tol = 1e-5


def test_the_first_attempt_is_guarded_with_its_companions():
    dt0 = accuracy.initial_step(REFINED, 1e-5)
    one_run = estimated_seconds(60.0, dt0)
    # one run fits, the run and its two companions do not
    with pytest.raises(ValueError, match="companion runs at 2 dt and 4 dt"):
        drillsim.simulate(REFINED, 60.0, tol=1e-5, record_every=0, time_limit=1.2 * one_run)


def test_a_refinement_beyond_time_limit_is_not_made():
    dt0 = accuracy.initial_step(REFINED, 1e-5)
    first = accuracy.ATTEMPT_WORK * estimated_seconds(60.0, dt0)
    free = drillsim.simulate(REFINED, 60.0, tol=1e-5, record_every=0)
    assert free.error_estimate.attempts > 1          # without the limit it refines
    with pytest.warns(ToleranceWarning, match="refinement stopped by time_limit"):
        run = drillsim.simulate(REFINED, 60.0, tol=1e-5, record_every=0,
                                time_limit=1.01 * first)
    assert run.error_estimate.attempts == 1 and run.dt > free.dt


class _Run:
    """A stand-in run: solve only passes it to estimate (patched) and reads its status."""

    status = "finished"

    def __init__(self, dt):
        self.dt = dt


def _chaotic(values):
    """An estimate() returning ``values`` in turn, with no observed order (no convergence)."""
    it = iter(values)

    def estimate(fine, middle, coarse, params, tol, attempts=1):
        value = next(it)
        return ErrorEstimate(tol, fine.dt, value, "std_dphi",
                             {"std_dphi": QuantityEstimate(1.0, value, value, math.nan)},
                             attempts, "no convergence")
    return estimate


def test_refinement_that_cannot_pay_stops_early(monkeypatch):
    # the estimate falls by a factor 2.4 for two halvings (order 0.62): tol = 1e-4 from
    # 0.35 needs some 19 more halvings, more than the two refinements left can make
    monkeypatch.setattr(accuracy, "estimate", _chaotic([0.83, 0.35, 0.03, 0.08]))
    runs = []

    def run(dt, record, should_stop):
        runs.append(dt)
        return _Run(dt)

    with pytest.warns(ToleranceWarning, match="refinement cannot pay: at the order shown by "
                                              "the estimate's fall, 0.62"):
        fine, _, _, est = accuracy.solve(run, FIG11, 1e-4, 1e-3, 1.0)
    assert est.attempts == 2 and fine.dt == 1e-3 / 4
    assert min(runs) == 1e-3 / 4          # no run at the steps of attempts 3 and 4


def test_a_converging_estimate_keeps_refining(monkeypatch):
    monkeypatch.setattr(accuracy, "estimate", _chaotic([1e-3, 4e-6]))
    with warnings.catch_warnings():
        warnings.simplefilter("error", ToleranceWarning)
        _, _, _, est = accuracy.solve(lambda dt, r, s: _Run(dt), FIG11, 1e-5, 1e-3, 1.0)
    assert est.met and est.attempts == 2
