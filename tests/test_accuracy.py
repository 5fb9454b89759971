"""Accuracy on request: the step chosen for a tolerance, the error estimate, the guards."""

import math
import warnings

import numpy as np
import pytest

import drillsim
from drillsim import accuracy, axial, torsional
from drillsim.accuracy import ToleranceWarning

FIG11 = drillsim.Params.preset("fig11")
#: the issue's order-drop case: a torsional stick entered while the bit slips axially
N1 = drillsim.Params(n=1, psi=10.521723602312015, beta=0.1352188860111444,
                     lam=4.365168610853944, W0=6.849813124330418, omega0=4.815316034559478)


def _reference(params, t_end, **kw):
    """A converged run: the default fixed step divided by 8."""
    return drillsim.simulate(params, t_end, dt=drillsim.default_dt(params) / 8,
                             record_every=0, **kw).summary()


def test_the_default_is_a_tolerance_with_an_estimate():
    r = drillsim.simulate(FIG11, 100.0)
    est = r.error_estimate
    assert est is not None and est.tol == accuracy.DEFAULT_TOL and est.met
    assert r.summary()["error_estimate"] == est.value
    assert r.summary()["dt"] == r.dt == est.dt
    ref = _reference(FIG11, 100.0)
    for name, q in est.quantities.items():
        true = abs(q.value - ref[name]) / max(abs(ref[name]), 1e-3 * accuracy.scales(
            FIG11, 100.0)[name])
        assert true <= est.tol, (name, true)
        # the estimate is of the right size: neither far below nor far above the error
        if true > 1e-8:
            assert true / 4 < q.relative < 20 * true, (name, true, q.relative)


def test_a_fixed_step_has_no_estimate():
    r = drillsim.simulate(FIG11, 10.0, dt=0.004)
    assert r.error_estimate is None and r.summary()["error_estimate"] is None
    with pytest.raises(ValueError, match="not both"):
        drillsim.simulate(FIG11, 10.0, dt=0.004, tol=1e-4)
    for bad in (0.0, 1.0, -1e-3, float("nan"), "1e-4", True):
        with pytest.raises(ValueError, match="tol"):
            drillsim.simulate(FIG11, 10.0, tol=bad)


def test_a_tighter_tolerance_gives_a_smaller_step_and_a_smaller_error():
    ref = _reference(FIG11, 60.0)["std_dphi"]
    loose = drillsim.simulate(FIG11, 60.0, tol=1e-3)
    tight = drillsim.simulate(FIG11, 60.0, tol=1e-6)
    assert tight.dt < loose.dt
    for r in (loose, tight):
        assert abs(r.summary()["std_dphi"] / ref - 1) <= r.error_estimate.tol


def test_the_step_is_refined_when_the_first_one_misses():
    # a low-speed bouncing case: the first step (for the median error constant) is too coarse
    p = FIG11.replace(lam=1.9, omega0=1.5)
    r = drillsim.simulate(p, 60.0, tol=1e-5)
    assert r.error_estimate.attempts > 1 and r.error_estimate.met
    assert r.dt < accuracy.initial_step(p, 1e-5)


def test_the_order_drop_is_seen_and_the_estimate_stays_honest():
    """The issue's n = 1 case: the estimate sees an observed order below 4 (or refines
    until it meets the tolerance), and its value is not below the true error."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        r = drillsim.simulate(N1, 108.538, tol=1e-4)
    ref = _reference(N1, 108.538)
    est = r.error_estimate
    worst_true = max(abs(q.value - ref[k]) / max(abs(ref[k]), 1e-3 * accuracy.scales(
        N1, 108.538)[k]) for k, q in est.quantities.items())
    assert worst_true <= max(est.value, est.tol)


def test_a_hopeless_request_warns_and_stops_refining():
    with pytest.warns(ToleranceWarning, match="exceeds tol"):
        r = drillsim.simulate(N1, 40.0, tol=1e-15, record_every=0)   # below round-off
    est = r.error_estimate
    assert not est.met and est.attempts <= accuracy.MAX_REFINEMENTS + 1


def test_the_estimate_follows_a_continuation():
    r = drillsim.simulate(FIG11, 30.0)
    more = r.continue_to(60.0)
    assert more.dt == r.dt and more.error_estimate is not None
    assert more.error_estimate.dt == r.dt and more.t_start == r.t_final
    # the first stretch ended off the grid (30 / dt is no integer): its last partial step
    # is the only difference from one run to 60, a local error
    whole = drillsim.simulate(FIG11, 60.0, dt=r.dt)
    np.testing.assert_allclose(more.final_state, whole.final_state, rtol=0, atol=1e-5)


def test_the_other_drivers_take_a_tolerance():
    red = torsional.simulate(FIG11, 60.0, tol=1e-6)
    assert red.error_estimate.met and red.error_estimate.tol == 1e-6
    fast = axial.simulate_fast(6.8, 0.063, 6.8, 0.5, 200.0)
    assert fast.run.error_estimate is not None and fast.run.error_estimate.met
    fixed = axial.simulate_fast(6.8, 0.063, 6.8, 0.5, 200.0, ds=0.02)
    assert fixed.mean_friction() == pytest.approx(fast.mean_friction(), rel=1e-4)


def test_a_step_beyond_the_stability_limit_is_refused_by_the_smallest_limit():
    limit = 2 * math.sqrt(2) / FIG11.sqrt_npsi
    # slow rotation, a long delay: the stability limit is the smaller one, and is named
    for p, dt in ((FIG11.replace(omega0=0.001), 100.0), (FIG11.replace(omega0=0.5), 0.5)):
        with pytest.raises(ValueError, match=r"stability limit of the scheme: dt <= "
                                             rf"{limit:.6g} here .*resolution allows"):
            drillsim.simulate(p, 5.0, dt=dt)
    drillsim.simulate(FIG11.replace(omega0=0.5), 2.0, dt=0.99 * limit)   # below: accepted
    # at omega0 = 4 the delay's resolution is the smaller: the range it names is the run's
    assert FIG11.tau_n0 / 4 < limit
    with pytest.raises(ValueError, match=r"valid range: 0 < dt < tau_n0/4 = 0\.0654498 .*"
                                         rf"the scheme allows dt <= {limit:.6g}"):
        drillsim.simulate(FIG11, 5.0, dt=1.01 * limit)


def test_the_estimate_of_the_issue_panel_case_is_within_its_tolerance():
    """The issue's long-stick case (n = 4): 13 torsional sticks in 118 time units."""
    p = drillsim.Params(n=4, psi=35.03054937387209, beta=0.20259606043523293,
                        lam=4.589140124717538, W0=8.60525258178438, omega0=0.9704653908826038)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        r = drillsim.simulate(p, 118.286, tol=1e-4)
    ref = _reference(p, 118.286)
    est = r.error_estimate
    for k, q in est.quantities.items():
        true = abs(q.value - ref[k]) / max(abs(ref[k]), 1e-3 * accuracy.scales(p, 118.286)[k])
        assert true <= max(est.value, est.tol), (k, true, est.value)


def test_a_sweep_takes_a_tolerance_and_records_each_cells_estimate():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ToleranceWarning)
        r = drillsim.sweep(FIG11, W0=[3.44, 1.0], revolutions=20, tol=1e-3, progress=False,
                           workers=1)
    drilling, idle = r.error_estimate
    assert np.isfinite(drilling) and math.isnan(idle)          # W0 = 1 < lam: not drilling
    cell = drillsim.simulate(FIG11, revolutions=20 / 6, tol=1e-3, record_every=0)
    assert r.dt[0] == cell.dt                                  # the step of the first segment
    fixed = drillsim.sweep(FIG11, W0=[3.44], revolutions=20, progress=False, workers=1)
    assert np.all(np.isnan(fixed.error_estimate))
    with pytest.raises(ValueError, match="not both"):
        drillsim.sweep(FIG11, W0=[3.44], revolutions=20, tol=1e-3, dt=0.004, progress=False)
