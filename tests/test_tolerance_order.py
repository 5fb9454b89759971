"""No silent miss of the tolerance (issue 21, item 4): square-root points of the delayed
term (the kernel grades its steps towards them), runs that do not yet see the same
sticks, and every run within tol or warned."""

import math
import os
import sys
import warnings

import pytest

import drillsim
from drillsim import accuracy, torsional
from drillsim.accuracy import ToleranceWarning

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "benchmarks"))

FIG11 = drillsim.Params.preset("fig11")
#: issue 21's case: 8 torsional sticks in 108.5 time units, 4 of them entered in axial slip
ORDER_DROP = drillsim.Params(n=1, psi=10.521723602312015, beta=0.1352188860111444,
                             lam=4.365168610853944, W0=6.849813124330418,
                             omega0=4.815316034559478)
T_END = 108.538
#: the issue's 13-stick case, whose runs at dt and 2 dt see 13 and 14 sticks at tol = 1e-4
STICKS = drillsim.Params(n=4, psi=35.03054937387209, beta=0.20259606043523293,
                         lam=4.589140124717538, W0=8.60525258178438, omega0=0.9704653908826038)
STICKS_T_END = 118.286
#: draw 284 of benchmarks/tolerance_check.py --seed 4242: two sticks entered in axial slip;
#: at tol = 1e-6 its runs all show orders 4.4-4.5 while the square-root error dominates
HIDDEN_ROOTS = drillsim.Params(n=1, psi=11.620974609342156, beta=0.09769021213530614,
                               lam=3.4125857998996416, W0=7.8017076814900745,
                               omega0=0.956812063881974)


def _values(result):
    s = result.summary()
    return {k: s.get(k) for k in accuracy.QUANTITIES}


def _true_error(params, t_end, result, ref):
    """The largest relative error of ``result``'s summary values against ``ref``."""
    scale = accuracy.scales(params, t_end)
    values = _values(result)
    return max(abs(values[k] - ref[k]) / max(abs(ref[k]), accuracy.SCALE_FLOOR * scale[k])
               for k in accuracy.QUANTITIES if ref[k] is not None)


@pytest.fixture(scope="module")
def order_drop_reference():
    """A run at default_dt / 256: within 5e-8 of the one at default_dt / 512."""
    dt = drillsim.default_dt(ORDER_DROP) / 256
    return _values(drillsim.simulate(ORDER_DROP, T_END, dt=dt, record_every=0))


def test_square_root_points_are_the_sticks_entered_in_axial_slip():
    run = drillsim.simulate(ORDER_DROP, T_END, dt=drillsim.default_dt(ORDER_DROP))
    assert run.stats.counts["torsional_stick"] == 8
    assert accuracy.square_root_points(run) == 4
    # Figure 11's sticks all begin in axial stick: no square-root point
    fig11 = drillsim.simulate(FIG11, 100.0, dt=drillsim.default_dt(FIG11))
    assert fig11.stats.counts["torsional_stick"] >= 4
    assert accuracy.square_root_points(fig11) == 0
    # the reduced model has no delay
    assert accuracy.square_root_points(torsional.simulate(FIG11, 100.0, dt=0.005)) == 0
    # unrecorded, the mode before a stick that follows a torsional slip is unknown: counted
    sparse = drillsim.simulate(ORDER_DROP, T_END, dt=drillsim.default_dt(ORDER_DROP),
                               record_every=0)
    assert 4 <= accuracy.square_root_points(sparse) <= 8


def test_graded_steps_keep_the_order_4_through_square_root_points(order_drop_reference):
    # without the grading the errors were 3.3e-4, 1.0e-4, 3.5e-5 (order about 1.5,
    # erratic); graded, they fall by 16 per halving
    dt = drillsim.default_dt(ORDER_DROP)
    errors = [_true_error(ORDER_DROP, T_END, drillsim.simulate(
        ORDER_DROP, T_END, dt=dt / 2 ** k, record_every=0), order_drop_reference)
        for k in range(3)]
    orders = [math.log2(errors[k] / errors[k + 1]) for k in range(2)]
    assert errors[0] < 1e-5 and all(order > 3.5 for order in orders), (errors, orders)


def test_the_estimate_bounds_the_error_where_it_used_to_be_erratic(order_drop_reference):
    # three runs at dt, 2 dt and 4 dt of the issue's case at default_dt, where, ungraded,
    # the error was 3.3e-4 and erratic (the reference is good to 5e-8: an error far
    # above that)
    dt = drillsim.default_dt(ORDER_DROP)
    fine, middle, coarse = (drillsim.simulate(ORDER_DROP, T_END, dt=f * dt)
                            for f in (1.0, 2.0, 4.0))
    est = accuracy.estimate(fine, middle, coarse, ORDER_DROP, 1e-4)
    true = _true_error(ORDER_DROP, T_END, fine, order_drop_reference)
    assert est.square_root_points == 4
    assert true <= est.value <= 10 * true
    orders = [q.observed_order for q in est.quantities.values()
              if q.observed_order == q.observed_order]
    assert orders and min(orders) > 3.5


@pytest.mark.parametrize("tol", [1.5e-4, 1e-4, 3e-5, 1e-6])
def test_the_issue_case_is_within_tol_or_warned(tol, order_drop_reference):
    # at 1.5e-4 the estimate used to be 8.3e-5 for a true error of 3.9e-4, without a warning
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run = drillsim.simulate(ORDER_DROP, T_END, tol=tol, record_every=0)
    warned = any(issubclass(w.category, ToleranceWarning) for w in caught)
    true = _true_error(ORDER_DROP, T_END, run, order_drop_reference)
    assert true <= tol or warned, (true, run.error_estimate)
    if not warned:
        assert run.error_estimate.value >= true
    # with the graded kernel the search needs no more than two attempts (it took four
    # and 304350 steps at 1e-4 with an estimate at the order 1.5)
    assert run.error_estimate.attempts <= 2


def test_runs_that_see_different_sticks_are_refined_not_given_up():
    # the runs at dt and 2 dt of the second attempt see 13 and 14 sticks: the search used
    # to stop there with an estimate 267 times the true error
    with warnings.catch_warnings():
        warnings.simplefilter("error", ToleranceWarning)
        run = drillsim.simulate(STICKS, STICKS_T_END, tol=1e-4, record_every=0)
    ref = _values(drillsim.simulate(STICKS, STICKS_T_END, dt=run.dt / 16, record_every=0))
    true = _true_error(STICKS, STICKS_T_END, run, ref)
    est = run.error_estimate
    assert est.met and true <= est.value < 20 * true


def test_orders_that_look_like_4_do_not_hide_square_root_points():
    # Richardson's estimate at the observed orders 4.4-4.5 was 2.3e-9 for a true error of
    # 3.5e-8 (mean_lambda_n_g)
    run = drillsim.simulate(HIDDEN_ROOTS, 100.0, tol=1e-6)
    est = run.error_estimate
    assert est.square_root_points == 2
    ref = _values(drillsim.simulate(HIDDEN_ROOTS, 100.0, dt=run.dt / 16, record_every=0))
    true = _true_error(HIDDEN_ROOTS, 100.0, run, ref)
    assert true > 1e-8 and true <= est.value <= est.tol


def test_without_square_root_points_the_estimate_is_unchanged():
    est = drillsim.simulate(FIG11, 100.0).error_estimate
    assert est.square_root_points == 0 and "square-root" not in est.note


@pytest.mark.slow
def test_fresh_draws_are_within_tol_or_warned():
    """benchmarks/tolerance_check.py's random draws (its seed, which the estimator's rules
    were not written on) and the accuracy panel: no silent miss."""
    import accuracy_panel as AP
    import tolerance_check as TC

    rows = [TC.check(case, tol) for case in AP.panel_cases() for tol in TC.TOLERANCES]
    rows += [TC.check(case, accuracy.DEFAULT_TOL)
             for case in AP.draw_cases(TC.DRAWS, TC.DRAW_SEED)]
    misses = [(r["case"].name, r["tol"], r["true"], r["estimate"]) for r in rows if not r["ok"]]
    assert not misses
    assert all(math.isfinite(r["true"]) for r in rows)
