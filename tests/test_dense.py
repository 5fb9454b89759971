"""Dense output (drillsim.dense): result.sol(t) and simulate(..., t_eval=...)."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import history
from drillsim.dense import DenseOutput, hermite, hermite_slope

FIG11 = drillsim.Params.preset("fig11")


def test_the_numpy_hermite_is_the_history_hermite():
    # the same function as the compiled kernel's, evaluated on arrays
    y0, y1, m0, m1, h = 0.3, -1.2, 2.0, 0.5, 0.1
    s = np.linspace(0.0, 1.0, 7)
    for k, si in enumerate(s):
        assert hermite(y0, y1, m0, m1, h, s)[k] == history.hermite(y0, y1, m0, m1, h, si)
        assert hermite_slope(y0, y1, m0, m1, h, s)[k] == history.hermite_slope(y0, y1, m0, m1,
                                                                               h, si)


def _interpolation_error(h, frac):
    t = np.arange(0.0, 2.0 + h / 2, h)
    sol = DenseOutput(t, np.sin(t), np.cos(t), np.exp(-t), -np.exp(-t))
    tq = t[:-1] + frac * h
    y = sol(tq)
    return (np.max(np.abs(y[0] - np.sin(tq))), np.max(np.abs(y[1] - np.cos(tq))),
            np.max(np.abs(y[2] - np.exp(-tq))))


def test_the_interpolant_has_order_4_in_values_and_3_in_rates():
    coarse, fine = _interpolation_error(0.1, 0.25), _interpolation_error(0.05, 0.25)
    orders = np.log2(np.array(coarse) / np.array(fine))
    assert orders[0] == pytest.approx(4.0, abs=0.15)      # u
    assert orders[2] == pytest.approx(4.0, abs=0.15)      # phi
    assert orders[1] == pytest.approx(3.0, abs=0.15)      # u', the cubic's rate
    # at the midpoint of a step the rate's leading error term vanishes: order 4 there
    mid = np.log2(_interpolation_error(0.1, 0.5)[1] / _interpolation_error(0.05, 0.5)[1])
    assert mid == pytest.approx(4.0, abs=0.15)


@pytest.fixture(scope="module")
def run():
    return drillsim.simulate(FIG11, 8.0, dt=0.01)


def test_sol_at_the_recorded_times_is_the_record_to_the_bit(run):
    y = run.sol(run.t)
    assert y.shape == (4, run.t.size)
    for row, name in enumerate(("u", "du", "phi", "dphi")):
        assert np.array_equal(y[row], getattr(run, name)), name
    one = run.sol(run.t[17])
    assert one.shape == (4,) and one[3] == run.dphi[17]


def test_sol_between_steps_converges_at_the_order_of_the_integrator():
    # against a run 64 times finer, at a quarter of each step of the coarsest run, on the
    # steps that hold no switch in any of the runs
    ref = drillsim.simulate(FIG11, 8.0, dt=0.04 / 64)
    runs = [drillsim.simulate(FIG11, 8.0, dt=dt) for dt in (0.04, 0.02, 0.01)]
    tq = runs[0].t[:-1] + 0.25 * np.diff(runs[0].t)
    smooth = np.logical_and.reduce([r.sol.smooth(tq) for r in runs + [ref]])
    assert smooth.mean() > 0.7          # the stick-slip has switches, most steps none
    tq = tq[smooth]
    errors = np.array([np.max(np.abs(r.sol(tq) - ref.sol(tq)), axis=1) for r in runs])
    orders = np.log2(errors[:-1] / errors[1:])
    # measured: u 3.95, 3.85; phi 4.16, 4.15; u' 4.7, 2.8; phi' 4.1, 3.8
    assert np.all((orders[:, [0, 2]] > 3.6) & (orders[:, [0, 2]] < 4.5)), orders
    assert np.all(orders[:, [1, 3]] > 2.5), orders
    # between the samples as accurate as at them: the interpolation costs no accuracy
    nodes = np.array([np.max(np.abs(r.sol(r.t) - ref.sol(r.t)), axis=1) for r in runs])
    assert np.all(errors[:, [0, 2]] <= 1.5 * nodes[:, [0, 2]])


def test_smooth_flags_the_steps_that_hold_a_switch(run):
    t_switch = run.events[0][0]
    i = np.searchsorted(run.t, t_switch) - 1
    assert not run.sol.smooth(run.t[i] + 0.5 * run.dt)
    assert run.sol.smooth(run.t[i - 1] + 0.5 * run.dt)
    assert bool(run.sol.smooth(0.005))       # before the first switch


def test_sol_refuses_times_outside_the_run_and_sparse_records(run):
    with pytest.raises(ValueError, match="t = 8.5 is out of range; valid range: 0.0 <= t <= 8.0"):
        run.sol([1.0, 8.5])
    with pytest.raises(ValueError, match="out of range"):
        run.sol(math.nan)
    sparse = drillsim.simulate(FIG11, 2.0, dt=0.01, record_every=2)
    with pytest.raises(ValueError, match="record_every=1.*2 steps apart"):
        sparse.sol(1.0)
    with pytest.raises(ValueError, match="record_every=1.*200 steps apart"):
        drillsim.simulate(FIG11, 2.0, dt=0.01, record_every=0).sol(1.0)
    with pytest.raises(ValueError, match="fewer than two samples"):
        drillsim.simulate(FIG11.replace(W0=2.0), 2.0, dt=0.01).sol(1.0)   # not drilling


def test_t_eval_gives_the_dense_output_at_those_times():
    t_eval = np.array([0.0, 0.123, 2.5, 7.999, 8.0])
    r = drillsim.simulate(FIG11, 8.0, dt=0.01, t_eval=t_eval)
    assert np.array_equal(r.t_eval, t_eval)
    assert np.array_equal(r.y_eval, r.sol(t_eval))
    assert drillsim.simulate(FIG11, 1.0, dt=0.01).y_eval is None


def test_t_eval_after_an_early_end_is_nan():
    p = drillsim.Params(n=6, psi=63.1, beta=0.3, lam=2.0, W0=6.0, omega0=2.0)   # bounces
    r = drillsim.simulate(p, 100.0, dt=0.01, t_eval=[0.5, 99.0])
    assert r.bounced
    assert np.all(np.isfinite(r.y_eval[:, 0])) and np.all(np.isnan(r.y_eval[:, 1]))


@pytest.mark.parametrize("t_eval, match", [
    ([1.0, 11.0], r"t_eval: the time 11.0 is out of range; valid range: 0 <= t <= t_end = 10"),
    ([-1.0], "out of range"),
    ([2.0, 1.0], "sorted"),
    ([], "non-empty"),
    ([[1.0]], "1-d"),
    ("abc", "sequence of times"),
])
def test_t_eval_is_checked_before_any_work(t_eval, match):
    with pytest.raises(ValueError, match=match):
        drillsim.simulate(FIG11, 10.0, dt=0.01, t_eval=t_eval)


def test_t_eval_needs_every_step_recorded():
    with pytest.raises(ValueError, match="t_eval needs record_every=1"):
        drillsim.simulate(FIG11, 10.0, dt=0.01, record_every=5, t_eval=[1.0])
