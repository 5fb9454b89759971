"""Section 6.1 (Figures 16-20): the axial dynamics under an imposed rotation or delay.

The fast subsystem (4.3)-(4.5) is the full model's axial equation (2.10) with the delay
frozen, written in the stretched time ``s = tau k``, ``k = sqrt(n psi)``:

    w2 = du/ds = u' / k,
    w1 = u(s - tb_n) - u(s) - vb0 (tb_n - tb_n0) = vb0 tb_n0 - delta / n,

with ``tb_n = tau_n k``, ``vb0 = v0 / k``, ``tb_n0 = tau_n0 k`` and the depth of cut
``delta = n [v0 tau_n + u - u(tau - tau_n)]`` (2.19) (because ``v0 tau_n = vb0 tb_n``);
``u`` itself is not rescaled and the friction ``lam_n g`` is the same function of time.
So a run of the full model with a constant imposed speed ``w`` (delay
``tau_n = 2 pi / (n w)``) or a constant imposed delay must be the fast subsystem's run
with ``tb_n = tau_n k``, sample for sample, when both start from the same past
(``u = 0``, ``u' = 0`` before 0) with ``w2(0) = u'(0) / k`` and use the same grid
(``ds = dt k``).  The tolerances below are round-off, except the event times, which the
fast subsystem's core locates to ``ds**5 = 3e-7`` in ``s``.
"""

import math

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from drillsim import default_dt, simulate, torsional
from drillsim import antiresonance as A
from drillsim.axial import limit_cycle, simulate_fast

P = A.FIG16
K = P.sqrt_npsi
DT = 0.05 / K                        # the default step; the fast subsystem's ds = 0.05
EVENT_TOL = 1e-6                     # in s: the fast core's event tolerance ds**5, with margin


def constant(value):
    f = lambda tau: np.full(np.shape(tau), float(value))
    f.derivative = lambda tau: np.zeros(np.shape(tau))
    return f


def fast_twin(tb_n, du0, t_end):
    """The fast subsystem with the full model's initial data, followed stick to stick."""
    first = simulate_fast(tb_n, P.vb0, P.tb_n0, P.lam_n, t_end * K,
                          w2_history=lambda s: 0.0 * s, w2_0=du0 / K, ds=DT * K,
                          stop_on="axial_stick")
    return A.follow_sticks(first.run, t_end * K)


def assert_same_trajectory(full, fast):
    assert full.status == fast.status == "finished"
    assert full.t.size == fast.t.size
    # the samples are the grid points and the stick instants (located events)
    grid = np.abs(full.t / DT - np.round(full.t / DT)) < 1e-6
    assert grid.sum() > 0.99 * grid.size
    assert np.allclose(fast.t[grid], full.t[grid] * K, rtol=1e-13, atol=1e-11)
    assert np.allclose(fast.t[~grid], full.t[~grid] * K, rtol=0, atol=EVENT_TOL)
    scale = P.v0 * P.tau_n0
    for mask, tol in ((grid, 1e-9), (~grid, 1e-6)):   # event instants: |u'| EVENT_TOL / K
        assert np.allclose(fast.u[mask], full.u[mask], rtol=0, atol=tol * scale)
        assert np.allclose(fast.du[mask], full.du[mask] / K, rtol=0, atol=tol * P.vb0)
        w1_full = P.vb0 * P.tb_n0 - full.delta[mask] / P.n
        w1_fast = P.vb0 * P.tb_n0 - fast.delta[mask]     # n = 1 in fast_params
        assert np.allclose(w1_fast, w1_full, rtol=0, atol=tol * scale)
        assert np.allclose(fast.lam_n * fast.g[mask], full.lam_n * full.g[mask], rtol=0,
                           atol=tol)
    assert [k for _, k in fast.events] == [k for _, k in full.events]
    assert np.allclose([t for t, _ in fast.events], [t * K for t, _ in full.events],
                       rtol=0, atol=EVENT_TOL)
    # the axial cycle: plateaus, periods and the mean friction of every cycle
    assert full.stick_t.size > 15 and fast.stick_t.size == full.stick_t.size
    assert np.allclose(fast.height, full.height, rtol=0, atol=1e-9)
    assert np.allclose(fast.period, full.period * K, rtol=0, atol=2 * EVENT_TOL)
    assert np.allclose(fast.cycle_mean, full.cycle_mean, rtol=0, atol=1e-8)


def test_constant_imposed_speed_is_the_fast_subsystem():
    w, du0, t_end = 1.3, 0.5 * P.v0, 30.0
    tau_n = 2 * math.pi / (P.n * w)
    full = A.run_sticks(P, t_end, rotation=constant(w), state0=(0, du0, 0, 0), dt=DT)
    assert np.allclose(full.tau_n, tau_n, rtol=1e-12)
    assert_same_trajectory(full, fast_twin(tau_n * K, du0, t_end))
    # the whole run's mean friction, integrated by each core
    a = simulate(P, t_end, rotation=constant(w), state0=(0, du0, 0, 0), dt=DT)
    b = simulate_fast(tau_n * K, P.vb0, P.tb_n0, P.lam_n, t_end * K,
                      w2_history=lambda s: 0.0 * s, w2_0=du0 / K, ds=DT * K)
    assert b.mean_friction() == pytest.approx(a.summary()["mean_lambda_n_g"], rel=1e-9)
    # w1 from its definition, with u(tau - tau_n) interpolated in the full run's samples:
    # round-off except where the interpolated step holds a mode switch (u'' jumps there)
    t, keep = np.unique(a.t, return_index=True)
    u = CubicHermiteSpline(t, a.u[keep], a.du[keep])
    late = t > 2 * tau_n
    w1 = u(t[late] - tau_n) - u(t[late]) - P.vb0 * (tau_n * K - P.tb_n0)
    err = np.abs(w1 - (P.vb0 * P.tb_n0 - a.delta[keep][late] / P.n))
    assert np.quantile(err, 0.99) < 1e-11 and err.max() < 1e-4


def test_constant_imposed_delay_is_the_fast_subsystem():
    h, du0, t_end = 1.6 * P.tau_n0, -0.3 * P.v0, 40.0
    full = A.run_sticks(P, t_end, delay=constant(h), state0=(0, du0, 0, 0), dt=DT)
    assert np.allclose(full.tau_n, h, rtol=1e-14, atol=0)
    assert_same_trajectory(full, fast_twin(h * K, du0, t_end))


def test_constant_speed_settles_on_the_shooting_limit_cycle():
    """The full model's settled axial cycle at a constant speed is Figure 18's cycle."""
    w = 3.0
    tb_n = 2 * math.pi * K / (P.n * w)
    lc = limit_cycle(tb_n, P.vb0, P.tb_n0, P.lam_n)
    run = A.run_sticks(P, 30.0, rotation=constant(w), state0=(0, P.v0, 0, 0))
    assert run.period[-1] * K == pytest.approx(lc.period, rel=1e-6)
    assert run.height[-1] == pytest.approx(lc.max_friction, rel=1e-6)
    assert run.cycle_mean[-1] == pytest.approx(lc.mean_friction, rel=1e-6)
    res = A.max_friction_vs_speed(P, [w - P.omega0])
    assert res["max_friction"][0] == pytest.approx(lc.max_friction, rel=1e-12)
    assert res["max_torque"][0] == pytest.approx(P.n * (1 - P.beta) * lc.max_friction)


def test_frozen_delay_maximum_does_not_depend_on_the_delay():
    """Figure 18: the maximum friction is the same at every frozen delay of phi' in +-omega0/2."""
    res = A.max_friction_vs_speed(P, [-0.5, 0.0, 0.5])
    assert list(res["regime"]) == ["cycle"] * 3
    assert np.ptp(res["max_friction"]) < 1e-8
    assert np.all(np.diff(res["mean_friction"]) < 0)          # but the mean weakens


def test_plateau_responds_to_the_ramp_slope_in_the_papers_direction():
    """Figures 19-20.  The paper: "the variation of the delay during the axial slip phase
    is a passive source of the stability mechanism", the plateau height depending on the
    slope of tau_n during the slip.  Stabilising the torsion needs a friction torque that
    grows with the bit speed; the speed rises when the delay falls (tau_n ~ 2 pi / (n
    omega)).  So a falling delay (negative slope) must raise the plateaus and a rising one
    lower them, the more so the steeper the ramp: the plateau decreases with the slope."""
    slopes = [-0.1, 0.0, 0.1, 0.2]
    res = A.plateau_vs_slope(P, slopes)
    assert np.all(res["change"] < 1e-5)                       # settled on every ramp
    assert np.all(np.diff(res["settled"]) < -1e-3)             # strictly decreasing
    assert res["settled"][0] > res["before"][0] > res["settled"][2]
    constant_cycle = A.max_friction_vs_speed(P, [0.0])["max_friction"][0]
    assert res["settled"][1] == pytest.approx(constant_cycle, rel=1e-6)
    assert res["before"] == pytest.approx(constant_cycle, rel=1e-6)


def test_plateau_depends_on_the_slope_not_on_the_delay():
    """'The axial dynamics act as a sampler of the derivative of the delay'."""
    a = A.ramp_run(P, 0.1)
    b = A.ramp_run(P, 0.1, h0=2.4 * P.tau_n0)
    n = min(a.after.size, b.after.size)
    assert n >= 6
    assert np.allclose(a.after[:n], b.after[:n], rtol=0, atol=1e-7)
    assert a.sticks.tau_n_at[-1] < b.sticks.tau_n_at[-1] - 1.0   # at very different delays


def test_harmonic_rotation_damps_torsion_at_low_speed_only():
    """Figure 17: the friction torque dissipates torsional energy at omega0 = 1, not at 3."""
    low = A.harmonic_run(A.fig16_params(1.0), periods=4)
    high = A.harmonic_run(A.fig16_params(3.0), periods=4)
    assert low.damping_friction > 0.05 and high.damping_friction < -0.15
    assert low.damping_torque > 0.05 and high.damping_torque < -0.15
    assert low.corr_speed > 0.7 and low.corr_speed > high.corr_speed
    assert low.corr_slope < -0.7 and high.corr_slope < -0.9
    # the imposed speed is followed and stays positive; plateau = max over its stick
    s = low.sticks
    assert np.allclose(1.0 + s.dphi, low.rotation(s.t), atol=1e-9)
    for t0, t1, height in zip(s.stick_t[:-1], s.stick_end[:-1], s.height[:-1]):
        inside = (s.t >= t0) & (s.t <= t1)
        assert height == pytest.approx(np.max(s.lam_n * s.g[inside]), abs=1e-12)


def test_full_model_antiresonance_at_omega0_1():
    """Figure 16: the full model ends with no torsional mode although the reduced model
    (5.7) is unstable and ends in stick-slip."""
    late = A.free_run_regime(P, 200.0, last=0.25)
    assert late["regime"] == "antiresonance" and late["slip_up"] == 0
    assert late["max_abs_dphi"] < 0.3 and late["axial_stick_fraction"] > 0.5
    assert late["dominant_period"] == pytest.approx(late["axial_period"], rel=0.01)
    assert torsional.stability(P).growth_rate > 0.2
    red = torsional.simulate(P, 200.0)
    assert np.mean(red.mode[red.t > 150] == 3) > 0.2
    assert A.free_run_regime(A.fig16_params(3.0), 150.0)["regime"] == "stick_slip"


def test_lam_is_immaterial_without_lift_off():
    """lam (not given by the caption) does not change the run while the bit never lifts off."""
    a = simulate(A.fig16_params(1.0, lam=4.0), 60.0, dt=0.002)
    b = simulate(A.fig16_params(1.0, lam=5.5), 60.0, dt=0.002)
    assert not any(k == "slip_up" for _, k in a.events + b.events)
    assert [k for _, k in a.events] == [k for _, k in b.events]
    assert np.allclose(a.dphi, b.dphi, rtol=0, atol=1e-8)
    assert np.allclose(a.params.lam * a.g, b.params.lam * b.g, rtol=0, atol=1e-8)


def test_following_sticks_is_one_run():
    f = A.harmonic_rotation(1.0)
    whole = simulate(P, 20.0, rotation=f, state0=(0, 0, 0, 0), dt=default_dt(P))
    split = A.run_sticks(P, 20.0, rotation=f, state0=(0, 0, 0, 0))
    common = np.isin(split.t, whole.t)
    assert common.sum() == whole.t.size
    assert np.allclose(split.u[common], whole.u, rtol=0, atol=1e-12)
    assert np.allclose(split.g[common], whole.g, rtol=0, atol=1e-10)
    assert [k for _, k in split.events] == [k for _, k in whole.events]
    assert np.allclose([t for t, _ in split.events], [t for t, _ in whole.events],
                       rtol=0, atol=1e-12)


def test_imposed_inputs():
    f = A.harmonic_rotation(2.0)
    assert f(0.0) == 2.0 and f(math.pi / 2) == pytest.approx(3.0)
    assert f.derivative(0.0) == pytest.approx(1.0)
    h = A.delay_ramp(1.0, 0.25, 5.0)
    assert h(4.0) == 1.0 and h(9.0) == pytest.approx(2.0)
    assert h.derivative(4.0) == 0.0 and h.derivative(6.0) == 0.25


@pytest.mark.parametrize("call, fragment", [
    (lambda: A.harmonic_rotation(1.0, 1.5), "amplitude"),
    (lambda: A.harmonic_rotation(-1.0), "omega0"),
    (lambda: A.delay_ramp(1.0, 1.0, 0.0), "slope"),
    (lambda: A.delay_ramp(0.0, 0.1, 0.0), "h0"),
    (lambda: A.run_sticks(P, 5.0, stop_on="slip_up"), "stop_on"),
    (lambda: A.max_friction_vs_speed(P, [-1.5]), "omega0 \\+ dphi"),
    (lambda: A.follow_sticks("run", 5.0), "SimulationResult"),
    (lambda: A.harmonic_run("params"), "Params"),
])
def test_bad_arguments_are_refused(call, fragment):
    with pytest.raises(ValueError, match=fragment):
        call()


def test_gallery_entries_draw_their_quick_data():
    from _figures import quick_data

    from drillsim.figures import antiresonance as F

    assert [e.number for e in F.GALLERY] == [16, 17, 18, 19, 20]
    for entry in F.GALLERY:
        assert r"$\lambda$ = 4" in entry.parameters and "Chosen" in entry.parameters
        assert entry.docs == "antiresonance"
        assert len(entry.draw(quick_data(entry.number)).axes) >= 2
    # the claims themselves are tests of tests/test_published_values.py


def test_slow_envelope_and_decay_rate_of_a_known_signal():
    t = np.linspace(0.0, 200.0, 20001)
    slow = 0.5 + 0.05 * np.exp(-0.03 * t) * np.cos(t)
    mids, amp = A.slow_envelope(t, slow, 8 * math.pi, 150.0)
    assert mids[0] == pytest.approx(4 * math.pi) and np.all(np.diff(mids) > 0)
    # the windows' maxima of a decaying cosine decay at its rate (to the window's sampling)
    assert A.decay_rate(mids, amp, lo=1e-4, hi=0.1) == pytest.approx(-0.03, rel=0.02)
    assert math.isnan(A.decay_rate(mids, amp, lo=0.2, hi=0.3))      # nothing in the band


def test_scan_summary_finds_the_window():
    scan = {"omega0": np.array([0.6, 0.9, 1.0, 1.3]),
            "default_regime": np.array(["torsional stick-slip", "torsional stick-slip",
                                        "antiresonance", "torsional oscillation"]),
            "equilibrium_regime": np.array(["torsional stick-slip", "antiresonance",
                                            "antiresonance", "torsional oscillation"])}
    s = A.scan_summary(scan)
    assert s["window"] == (0.9, 1.0)
    assert list(s["below"]) == [0.6] and list(s["coexisting"]) == [0.9]
    assert list(s["default"]["antiresonance"]) == [1.0]


def test_slope_coefficient_fits_settled_small_slopes_only():
    slopes = np.array([-0.2, -0.1, 0.0, 0.1, 0.3])
    plateaus = 2.0 - 0.5 * slopes
    plateaus[-1] = 9.0                                   # beyond max_slope: ignored
    change = np.array([0.0, 0.0, 0.0, 0.0, 1.0])
    assert A.slope_coefficient(slopes, plateaus, change, settled=1e-4) == pytest.approx(-0.5)
    with pytest.raises(ValueError, match="2 needed"):
        A.slope_coefficient(slopes, plateaus, change, max_slope=0.01)


def test_a_figure_draws_from_reloaded_data(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from drillsim.figures import antiresonance as F
    from drillsim.gallery import load_data, save_data

    save_data(tmp_path / "fig19.npz", F.fig19_data(quick=True))
    data = load_data(tmp_path / "fig19.npz")
    reloaded, fresh = F.fig19_verdict(data), F.fig19_verdict(F.fig19_data(quick=True))
    assert reloaded.status == "reproduced"
    assert [c.measured for c in reloaded.claims] == [c.measured for c in fresh.claims]
    F.fig19(data).savefig(tmp_path / "fig19.png")
    assert (tmp_path / "fig19.png").stat().st_size > 10000
