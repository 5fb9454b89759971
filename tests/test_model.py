"""The full model: invariants of the trajectory, the delay, bouncing, recording, continuation."""

import math

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from drillsim import Mode, Params, default_dt, simulate

FIG11 = Params.preset("fig11")


@pytest.fixture(scope="module")
def fig11():
    return simulate(FIG11, 100.0, dt=default_dt(FIG11))   # the invariants at a fixed step


def test_fig11_has_every_kind_of_phase(fig11):
    kinds = {k for _, k in fig11.events}
    assert {"axial_stick", "slip_down", "torsional_stick", "torsional_slip"} <= kinds
    assert fig11.status == "finished" and not fig11.bounced
    s = fig11.summary()
    assert 0 < s["axial_stick_fraction"] < 1 and 0 < s["torsional_stick_fraction"] < 1


def test_nominal_equilibrium_stays_exactly_put():
    r = simulate(FIG11, 20.0, state0=(0.0, 0.0, 0.0, 0.0))
    for name in ("u", "du", "phi", "dphi"):
        assert np.all(getattr(r, name) == 0.0), name
    assert np.all(r.tau_n == pytest.approx(FIG11.tau_n0, rel=1e-12))
    assert r.events == [] and r.summary()["std_dphi"] == 0.0


def test_the_bit_never_turns_backwards(fig11):
    assert np.all(FIG11.omega0 + fig11.dphi >= 0.0)
    stuck = fig11.mode == Mode.TORSIONAL_STICK
    assert stuck.any() and np.all(fig11.dphi[stuck] == -FIG11.omega0)


def test_axial_speed_is_exactly_zero_throughout_every_stick(fig11):
    stick = (fig11.mode == Mode.AXIAL_STICK) | (fig11.mode == Mode.TORSIONAL_STICK)
    assert stick.sum() > 1000
    assert np.all(fig11.du[stick] == -FIG11.v0)       # X' = v0 + u' = 0
    slip = fig11.mode == Mode.SLIP_DOWN
    assert np.all(fig11.du[slip] > -FIG11.v0)


def test_friction_follows_the_modes(fig11):
    assert np.all(fig11.g[fig11.mode == Mode.SLIP_DOWN] == 0.0)
    g_stick = fig11.g[fig11.mode == Mode.AXIAL_STICK]
    assert np.all((0.0 <= g_stick) & (g_stick <= 1.0))
    # in axial stick g = (W0 - delta)/lam complements the wearflat force (2.16)
    c = 1.0 - g_stick
    assert np.allclose(c, (FIG11.W0 - fig11.delta[fig11.mode == Mode.AXIAL_STICK]) / FIG11.lam, atol=1e-12)


def _splines(r):
    p = r.params
    X = p.v0 * r.t + r.u
    theta = p.omega0 * r.t + r.phi
    Xs = CubicHermiteSpline(r.t, X, p.v0 + r.du)
    Ths = CubicHermiteSpline(r.t, theta, p.omega0 + r.dphi)
    return X, theta, Xs, Ths


def test_delay_satisfies_its_definition(fig11):
    """(2.12): the angle turned over [tau - tau_n, tau] is one blade spacing."""
    _, theta, _, Ths = _splines(fig11)
    back = fig11.t - fig11.tau_n
    ok = back > fig11.t[0] + 0.01
    turned = theta[ok] - Ths(back[ok])
    assert np.max(np.abs(turned - 2 * math.pi / FIG11.n)) < 1e-7


def test_depth_of_cut_matches_the_recorded_history(fig11):
    """delta = n (X(tau) - X(tau - tau_n)) (2.19), recomputed from the samples alone."""
    p = FIG11
    X, theta, Xs, Ths = _splines(fig11)
    ts = fig11.t
    # find the delayed time from the recorded angle only (no use of tau_n)
    idx = np.searchsorted(theta, theta - 2 * math.pi / p.n, side="right") - 1
    ok = (idx > 0) & (ts > 1.0)
    # skip delayed points inside a torsional stick (the angle is not invertible there)
    # and in sample intervals holding a mode switch, where a spline through the samples
    # cannot follow the kink (the integrator's own history has an anchor there)
    ok &= fig11.mode[idx] != 3
    t_events = np.array([t for t, _ in fig11.events])
    has_event = np.zeros(ts.size, bool)
    has_event[np.searchsorted(ts, t_events) - 1] = True
    ok &= ~has_event[np.clip(idx, 0, ts.size - 1)]
    sel = np.flatnonzero(ok)[::7]
    errors = []
    for i in sel:
        j = idx[i]
        target = theta[i] - 2 * math.pi / p.n
        lo, hi = ts[j], ts[j + 1]
        for _ in range(60):                      # bisection on the spline of Theta
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if Ths(mid) < target else (lo, mid)
        delta = p.n * (X[i] - Xs(0.5 * (lo + hi)))
        errors.append(abs(delta - fig11.delta[i]))
    assert len(errors) > 1000
    # the spline through the samples is only O(dt^3) across the kinks the delay propagates
    # (X''' jumps there): ~1e-8; a wrong delay or profile would be off by >= 1e-3
    assert max(errors) < 1e-7
    assert np.median(errors) < 1e-13


def test_delay_approximation_holds_away_from_stick(fig11):
    """(5.5): tau_n ~ 2 pi / (n (omega0 + phi')) when phi' varies slowly (early, small phi')."""
    early = (fig11.t > 5) & (fig11.t < 20)
    approx = 2 * math.pi / (FIG11.n * (FIG11.omega0 + fig11.dphi[early]))
    assert np.max(np.abs(fig11.tau_n[early] / approx - 1)) < 0.05


def test_bouncing_is_detected_with_a_converging_time():
    p = Params.preset("fig11_bouncing")
    times = []
    for dt in (4e-3, 2e-3, 1e-3, 5e-4):
        r = simulate(p, 20.0, dt=dt, record_every=0)
        assert r.bounced and r.status == "bounced"
        assert r.delta[-1] <= 0.0 and abs(r.delta[-1]) < 1e-9
        times.append(r.t_bounce)
    assert times[-1] == pytest.approx(3.9, abs=0.05)    # "bounces near tau = 3.9"
    d = np.abs(np.diff(times))
    order = np.log2(d[:-1] / d[1:])
    assert np.all(order > 3.0), order
    s = r.summary()
    assert s["averaged_until"] == r.t_bounce and s["bounced"]


def test_events_are_located_inside_steps_not_on_the_grid(fig11):
    dt = fig11.dt
    frac = np.array([t / dt - round(t / dt) for t, _ in fig11.events])
    assert np.mean(np.abs(frac) > 1e-6) > 0.9


def test_summary_does_not_depend_on_record_every():
    ref = simulate(FIG11, 40.0, record_every=1)
    s_ref = ref.summary()
    for every in (0, 3, 50):
        r = simulate(FIG11, 40.0, record_every=every)
        assert r.summary() == s_ref
        if every:
            common = np.isin(ref.t, r.t)
            assert np.array_equal(ref.dphi[common], r.dphi)


def test_a_run_can_be_continued_where_it_ended():
    dt = 45.0 / 17500          # the split falls on the grid: the steps are the same
    whole = simulate(FIG11, 90.0, dt=dt)
    first = simulate(FIG11, 45.0, dt=dt)
    second = first.continue_to(90.0)
    assert second.t[0] == first.t[-1]
    assert np.allclose(second.final_state, whole.final_state, rtol=0, atol=1e-11)
    assert [k for _, k in first.events + second.events] == [k for _, k in whole.events]
    s1, s2, sw = first.summary(), second.summary(), whole.summary()
    combined = (s1["std_dphi"] * 45.0 + s2["std_dphi"] * 45.0) / 90.0
    assert combined == pytest.approx(sw["std_dphi"], rel=1e-12)
    # one long call against many short ones
    pieces = simulate(FIG11, 9.0, dt=dt)
    for t_end in (18.0, 27.0, 36.0, 45.0):
        pieces = pieces.continue_to(t_end)
    assert np.allclose(pieces.final_state, first.final_state, rtol=0, atol=1e-11)


def test_continuing_off_the_grid_only_adds_a_local_error():
    dt = default_dt(FIG11)
    whole = simulate(FIG11, 60.0, dt=dt)
    split = simulate(FIG11, 30.0 + 0.3 * dt, dt=dt).continue_to(60.0)
    assert np.allclose(split.final_state, whole.final_state, rtol=0, atol=1e-7)


def test_revolutions_stop_at_the_exact_angle():
    r = simulate(FIG11, revolutions=10, record_every=0)
    theta = FIG11.omega0 * r.t[-1] + r.phi[-1]
    assert theta == pytest.approx(20 * math.pi, abs=1e-9)
    assert r.status == "finished"


def test_continuation_by_revolutions():
    first = simulate(FIG11, revolutions=5, record_every=0)
    more = first.continue_to(revolutions=7)
    theta = FIG11.omega0 * more.t[-1] + more.phi[-1]
    assert theta == pytest.approx(24 * math.pi, abs=1e-9)
    whole = simulate(FIG11, revolutions=12, record_every=0)
    assert np.allclose(more.final_state, whole.final_state, atol=1e-7)


def test_not_drilling_is_an_answer_not_an_error():
    r = simulate(FIG11.replace(W0=2.0), 10.0)
    assert r.status == "not_drilling" and "not drilling" in r.message
    assert r.summary()["std_dphi"] is None and r.t.size == 0


def test_stop_on_event():
    r = simulate(FIG11, 50.0, stop_on="axial_stick")
    assert r.status == "stopped" and r.events[-1][1] == "axial_stick"
    assert r.du[-1] == -FIG11.v0


def test_callable_history_constant_equals_default():
    a = simulate(FIG11, 10.0)
    b = simulate(FIG11, 10.0, history=lambda tau: (0 * tau, 0 * tau, 0 * tau, 0 * tau))
    assert np.allclose(a.final_state, b.final_state, atol=1e-12)


@pytest.mark.parametrize("kwargs, fragment", [
    (dict(t_end=-1.0), "t_end"),
    (dict(t_end=math.nan), "t_end"),
    (dict(t_end=10.0, dt=0.1), "dt"),
    (dict(t_end=10.0, dt=0.0), "dt"),
    (dict(t_end=10.0, record_every=-1), "record_every"),
    (dict(t_end=10.0, state0=(0, 0, 0)), "state0"),
    (dict(t_end=10.0, state0=(0, 0, 0, -5.0)), "backwards"),
    (dict(t_end=10.0, dphi0=math.inf), "dphi0"),
    (dict(t_end=10.0, stop_on=("nonsense",)), "stop_on"),
    (dict(), "t_end"),
    (dict(t_end=10.0, history=lambda tau: (tau * 0, tau * 0, tau * 0 + 1.0, tau * 0)), "history"),
    # issue 12's list: each was a TypeError, an OverflowError or silently accepted
    pytest.param(dict(t_end=10.0, stop_on=None), "stop_on must be a name", id="stop_on=None"),
    pytest.param(dict(t_end=10.0, stop_on=5), "stop_on must be a name", id="stop_on=5"),
    pytest.param(dict(t_end=10.0, record_every=2**64), "record_every = 18446744073709551616",
                 id="record_every=2**64"),
    pytest.param(dict(t_end=10.0, state0="1234"), "state0 must be a sequence",
                 id="state0=str"),
    pytest.param(dict(t_end=10.0, state0=(True, False, False, False)),
                 "state0 must be a sequence", id="state0=bools"),
    pytest.param(dict(t_end=10.0, state0=("0", "0", "0", "0")), "state0 must be a sequence",
                 id="state0=strings"),
    pytest.param(dict(t_end=10.0, history=lambda tau: "abc"),
                 r"history\(tau\).* must be a real number", id="history=abc"),
])
def test_bad_arguments_raise_before_any_work(kwargs, fragment):
    with pytest.raises(ValueError, match=fragment):
        simulate(FIG11, **kwargs)


@pytest.mark.parametrize("record_every", [-1, 1.5, True, "x"])
def test_continue_to_validates_record_every(record_every):
    # issue 12: -1, 1.5 and True were accepted, "x" was int()'s own error
    first = simulate(FIG11, 2.0)
    with pytest.raises(ValueError, match="record_every"):
        first.continue_to(4.0, record_every=record_every)


def test_params_must_be_params():
    with pytest.raises(ValueError, match="Params"):
        simulate({"n": 6}, 1.0)


def test_default_dt_needs_params():
    # issue 12: default_dt(None) was an AttributeError
    with pytest.raises(ValueError, match="params must be a drillsim.Params, got NoneType"):
        default_dt(None)


def test_history_buffer_stays_bounded_over_a_million_steps():
    r = simulate(FIG11, 1000.0, dt=1e-3, record_every=0)
    assert r.stats.grid_steps == 1_000_000
    # one blade spacing at the slowest rotation needs at most a few thousand anchors
    assert r.history_anchors().shape[0] <= 8192


def test_a_switch_that_leaves_the_surface_later_in_the_step_is_located():
    """A crossing into upward slip with n Delta just above lam, which then falls below it
    within the next step, used to re-trigger at the step start (chattering failure)."""
    p = Params(n=6, psi=63.1, beta=0.43, lam=4.2, W0=10.474785681062885,
               omega0=8.105661589014831)
    r = simulate(p, 40.0, record_every=0)
    assert r.status == "bounced", r.message        # W0/lam = 2.49: it bounces, no failure
    times = [t for t, _ in r.events]
    assert len(times) == len(set(times))            # no repeated switch at one instant
