"""The approximate axial limit cycle (4.10)-(4.18) and the regime prediction (4.19)-(4.20)."""

import math

import numpy as np
import pytest
import scipy.integrate

from drillsim import PRESETS, Params
from drillsim.axial import (ApproxLimitCycle, approx_limit_cycle, approx_mean_friction,
                            predict_axial_regime, predict_regime)

PI = math.pi
# Figure 5's first sweep: vb0 = 0.063, tb_n0 = 6.8; a delay tb_n = 6.8; lam_n large enough.
TB_N, VB0, TB_N0, LAM_N = 6.8, 0.063, 6.8, 1.0


@pytest.fixture
def cycle():
    return approx_limit_cycle(TB_N, VB0, TB_N0, LAM_N)


def test_hand_computed_numbers(cycle):
    # C1 = 0.063 * 6.8; period = pi + 6.8; mean = C1 (6.8 - pi + 1) / (6.8 + pi),
    # evaluated with 30 decimal digits
    assert cycle.amplitude == pytest.approx(0.4284, rel=1e-15)
    assert cycle.max_friction == pytest.approx(0.4284, rel=1e-15)
    assert cycle.period == pytest.approx(9.94159265358979323846, rel=1e-15)
    assert cycle.mean_friction == pytest.approx(0.200738631800763069236, rel=1e-14)
    assert cycle.slip == pytest.approx(3.14159265358979323846, rel=1e-15)
    assert cycle.stick == pytest.approx(3.65840734641020676154, rel=1e-14)
    assert cycle.sliding == pytest.approx(3.14159265358979323846, rel=1e-15)


def test_durations_add_up_to_the_period(cycle):
    assert cycle.slip + cycle.stick + cycle.sliding == pytest.approx(cycle.period, rel=1e-15)


def test_is_a_frozen_dataclass_with_the_shared_field_names(cycle):
    names = {f.name for f in ApproxLimitCycle.__dataclass_fields__.values()}
    assert {"period", "max_friction", "mean_friction", "slip", "stick", "sliding"} <= names
    with pytest.raises(AttributeError):
        cycle.period = 1.0


def test_orbit_at_phase_boundaries(cycle):
    c1 = cycle.amplitude
    s = np.array([0.0, PI / 2, PI, 5.0, TB_N, TB_N + PI / 2, cycle.period])
    w1, w2, friction = cycle.orbit(s)
    np.testing.assert_allclose(w1, [c1, 0, -c1, -c1, -c1, 0, c1], atol=1e-15)
    np.testing.assert_allclose(w2, [-VB0, c1 - VB0, -VB0, -VB0, -VB0, -VB0, -VB0], atol=1e-15)
    np.testing.assert_allclose(friction, [0, 0, c1, c1, c1, 0, 0], atol=1e-15)


def test_orbit_is_continuous_and_periodic(cycle):
    h = 1e-9
    for edge in (PI, TB_N, cycle.period):
        before = np.array(cycle.orbit(edge - h)[:2])
        after = np.array(cycle.orbit(edge + h)[:2])
        assert np.max(np.abs(after - before)) <= 2 * cycle.amplitude * h + 1e-15
    s = np.linspace(0.0, cycle.period, 50)
    np.testing.assert_allclose(cycle.orbit(s + 3 * cycle.period), cycle.orbit(s), atol=1e-13)


def derivative(f, s, h=1e-5):
    return (f(s + h) - f(s - h)) / (2 * h)


def test_orbit_solves_the_delay_equation_4_3(cycle):
    # w1'(s) = w2(s - tb_n) - w2(s) in every phase (central differences: error <= C1 h^2)
    s = np.concatenate([np.linspace(0.1, PI - 0.1, 20), np.linspace(PI + 0.1, TB_N - 0.1, 20),
                        np.linspace(TB_N + 0.1, cycle.period - 0.1, 20)])
    dw1 = derivative(lambda t: cycle.orbit(t).w1, s)
    rhs = cycle.orbit(s - TB_N).w2 - cycle.orbit(s).w2
    np.testing.assert_allclose(dw1, rhs, atol=1e-9)


def test_orbit_solves_4_4_except_where_the_friction_is_clipped(cycle):
    # w2' = w1 + lam_n gb holds in slip, stick and the first half of sliding ...
    s = np.linspace(0.1, TB_N + PI / 2 - 0.1, 80)
    orbit = cycle.orbit(s)
    dw2 = derivative(lambda t: cycle.orbit(t).w2, s)
    np.testing.assert_allclose(dw2, orbit.w1 + orbit.friction, atol=1e-9)
    # ... but not in the last quarter, where -w1 < 0 is clipped to 0 (4.17)-(4.18)
    late = np.linspace(TB_N + PI / 2 + 0.1, cycle.period - 0.1, 10)
    orbit = cycle.orbit(late)
    assert np.all(orbit.w1 + orbit.friction > 0.0)
    assert np.all(derivative(lambda t: cycle.orbit(t).w2, late) == 0.0)


def test_mean_and_max_of_the_orbit_friction(cycle):
    integral, _ = scipy.integrate.quad(lambda t: float(cycle.orbit(t).friction), 0.0,
                                       cycle.period, points=[PI, TB_N, TB_N + PI / 2],
                                       epsabs=1e-13, epsrel=1e-13)
    assert integral / cycle.period == pytest.approx(cycle.mean_friction, rel=1e-12)
    friction = cycle.orbit(np.linspace(0.0, cycle.period, 10001)).friction
    assert friction.max() == cycle.max_friction


def test_mean_friction_zero_at_pi_minus_one():
    assert approx_mean_friction(PI - 1.0, VB0, TB_N0) == pytest.approx(0.0, abs=1e-16)
    assert approx_mean_friction(PI - 1.1, VB0, TB_N0) < 0.0
    assert approx_mean_friction(PI - 0.9, VB0, TB_N0) > 0.0


def test_mean_friction_is_linear_monotone_and_saturates():
    delays = np.linspace(PI, 100.0, 200)
    means = np.array([approx_mean_friction(d, VB0, TB_N0) for d in delays])
    assert np.all(np.diff(means) > 0.0)
    assert approx_mean_friction(1e9, VB0, TB_N0) == pytest.approx(VB0 * TB_N0, rel=1e-8)
    assert approx_mean_friction(8.0, 2 * VB0, 3 * TB_N0) == pytest.approx(
        6 * approx_mean_friction(8.0, VB0, TB_N0), rel=1e-14)


def test_mean_friction_gives_the_law_5_6():
    p = Params(n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44, omega0=4.0)
    g_a = (p.W0 - p.lam) / p.lam * (
        (2 * PI * math.sqrt(p.psi) - (PI - 1) * math.sqrt(p.n) * p.omega0)
        / (2 * PI * math.sqrt(p.psi) + PI * math.sqrt(p.n) * p.omega0))
    assert approx_mean_friction(p.tb_n0, p.vb0, p.tb_n0) / p.lam_n == pytest.approx(g_a, rel=1e-13)


def test_zero_length_stick_is_allowed():
    assert approx_limit_cycle(PI, VB0, TB_N0, LAM_N).stick == 0.0


def test_no_stick_phase_below_pi():
    with pytest.raises(ValueError, match="tb_n"):
        approx_limit_cycle(PI - 1e-9, VB0, TB_N0, LAM_N)


def test_amplitude_must_stay_below_bluntness():
    with pytest.raises(ValueError, match="lam_n"):
        approx_limit_cycle(TB_N, VB0, TB_N0, VB0 * TB_N0)


@pytest.mark.parametrize("name", ["tb_n", "vb0", "tb_n0", "lam_n"])
@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), "1", None])
def test_invalid_cycle_inputs(name, bad):
    values = dict(tb_n=TB_N, vb0=VB0, tb_n0=TB_N0, lam_n=LAM_N)
    values[name] = bad
    with pytest.raises(ValueError, match=name):
        approx_limit_cycle(**values)


@pytest.mark.parametrize("name", ["tb_n", "vb0", "tb_n0"])
@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_invalid_regime_inputs(name, bad):
    values = dict(tb_n=TB_N, vb0=VB0, tb_n0=TB_N0, lam_n=LAM_N)
    values[name] = bad
    with pytest.raises(ValueError, match=name):
        predict_regime(**values)
    if name != "tb_n":
        with pytest.raises(ValueError, match=name):
            approx_mean_friction(**{k: v for k, v in values.items() if k != "lam_n"})


def test_invalid_regime_bluntness():
    with pytest.raises(ValueError, match="lam_n"):
        predict_regime(TB_N, VB0, TB_N0, -0.1)
    assert predict_regime(TB_N, VB0, TB_N0, 0.0) == "bouncing"


def test_predict_regime_cases():
    critical = PI / math.sqrt(2.0)
    assert predict_regime(2.0, VB0, TB_N0, 0.1) == "equilibrium"
    assert predict_regime(critical * (1 - 1e-12), VB0, TB_N0, 0.1) == "equilibrium"
    assert predict_regime(critical, VB0, TB_N0, LAM_N) == "limit_cycle"
    assert predict_regime(TB_N, VB0, TB_N0, LAM_N) == "limit_cycle"
    assert predict_regime(TB_N, VB0, TB_N0, 0.4) == "bouncing"
    assert predict_regime(TB_N, 0.05, 8.0, 0.4) == "bouncing"       # C1 = lam_n exactly


def test_invalid_params():
    with pytest.raises(ValueError, match="params"):
        predict_axial_regime({"n": 6})


def random_params(rng, count):
    for _ in range(count):
        lam = rng.uniform(0.1, 10.0)
        yield Params(n=int(rng.integers(1, 9)), psi=10 ** rng.uniform(1, 3),
                     beta=rng.uniform(0, 1.5), lam=lam, W0=lam * rng.uniform(0.2, 4.0),
                     omega0=10 ** rng.uniform(-0.5, 1.5))


def test_equivalence_4_20_on_random_params():
    rng = np.random.default_rng(20090420)
    for p in random_params(rng, 500):
        assert p.vb0 * p.tb_n0 == pytest.approx((p.W0 - p.lam) / p.n, rel=1e-12, abs=1e-14)
        assert (p.vb0 * p.tb_n0 < p.lam_n) == (p.W0 / p.lam < 2.0)


def test_axial_regime_on_random_params():
    rng = np.random.default_rng(4)
    seen = set()
    for p in random_params(rng, 500):
        regime = predict_axial_regime(p)
        seen.add(regime)
        if p.W0 <= p.lam:
            expected = "not_drilling"
        elif p.omega0 > p.omega_s:                  # tb_n0 < pi / sqrt(2)
            expected = "equilibrium"
        elif p.W0 / p.lam >= 2.0:
            expected = "bouncing"
        else:
            expected = "limit_cycle"
        assert regime == expected
    assert seen == {"not_drilling", "equilibrium", "bouncing", "limit_cycle"}


def test_presets():
    assert predict_axial_regime(Params(**PRESETS["fig11"]["params"])) == "limit_cycle"
    assert predict_axial_regime(Params(**PRESETS["fig11_bouncing"]["params"])) == "bouncing"
    fast = Params(**PRESETS["fig11"]["params"]).replace(omega0=10.0)   # omega_s = 9.17
    assert predict_axial_regime(fast) == "equilibrium"
    assert predict_axial_regime(fast.replace(W0=2.3)) == "not_drilling"
