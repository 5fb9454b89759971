"""drillsim.torsional.diagnostics: the measurements behind Figures 8 and 10-15."""

import math

import numpy as np
import pytest

from drillsim import Params, simulate
from drillsim.torsional import G_a, cutoff_speed, equilibrium
from drillsim.torsional import simulate as simulate_reduced
from drillsim.torsional import diagnostics as D

FIG11 = Params.preset("fig11")
BASE = Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0)


@pytest.fixture(scope="module")
def stick_slip_run():
    return simulate(FIG11, 150.0)


# -- delay (Figure 8) ------------------------------------------------------------------

def test_delay_comparison_over_three_cycles(stick_slip_run):
    dc = D.delay_comparison(stick_slip_run, cycles=3)
    assert dc.boundaries.size == 4
    assert dc.t[0] == pytest.approx(dc.boundaries[0], abs=stick_slip_run.dt)
    # (5.5) is undefined with the bit stopped ...
    assert np.all(np.isnan(dc.approx[dc.sticking]))
    assert np.all(np.isfinite(dc.approx[~dc.sticking & (dc.speed > 0)]))
    # ... where the true delay grows at rate 1: no angle passes, tau_n = t - s(t), s frozen
    i = np.flatnonzero(dc.sticking)
    run = i[: np.argmax(np.diff(i) > 1)] if np.any(np.diff(i) > 1) else i
    slope = np.polyfit(dc.t[run], dc.tau_n[run], 1)[0]
    assert slope == pytest.approx(1.0, rel=1e-9)
    # where the speed hardly changes over a delay (the top of the slip phase) the two agree
    top = np.argmax(dc.speed)
    assert dc.approx[top] == pytest.approx(dc.tau_n[top], rel=0.01)
    assert 0 < dc.median_error < dc.p90_error
    assert 0 < dc.fraction_within_5pc < 1 and 0 < dc.stick_fraction < 0.5


def test_delay_comparison_needs_cycles():
    calm = simulate(FIG11.replace(beta=1.3), 30.0)
    with pytest.raises(ValueError, match="stick-slip"):
        D.delay_comparison(calm)
    with pytest.raises(ValueError, match="cycles"):
        D.delay_comparison(calm, cycles=0)


def test_delay_comparison_rejects_reduced_runs():
    with pytest.raises(ValueError, match="full-model"):
        D.delay_comparison(simulate_reduced(FIG11, 10.0))


# -- mean torque (Figure 10) -----------------------------------------------------------

def test_mean_torque_identity_against_direct_average():
    # mean_torque uses (2.11) integrated: <torque> = T0 - <phi> - (phi'(t1) - phi'(t0))/T.
    # Check it against the trapezoidal average of the torque itself, taking in stick the
    # reaction T0 - phi that holds the bit (the recorded torque there is the law's value).
    p = FIG11
    mt = D.mean_torque(p, [4.0], t_transient=100.0, revolutions=10)
    first = simulate(p, 100.0, record_every=0)
    res = first.continue_to(revolutions=10, record_every=1)
    stick = res.mode == res.MODE_NAMES.index("torsional_stick")
    torque = np.where(stick, p.T0 - res.phi, res.torque)
    direct = D.trapezoid(torque, res.t) / (res.t[-1] - res.t[0])
    assert mt.torsional_stick_fraction[0] > 0          # the case has stick phases
    assert mt.torque[0] == pytest.approx(direct, abs=2e-3)
    # exactly 10 revolutions
    turned = p.omega0 * (res.t[-1] - res.t[0]) + res.phi[-1] - res.phi[0]
    assert turned == pytest.approx(20 * math.pi, rel=1e-9)


def test_mean_torque_constant_rotation_is_the_averaged_law():
    # With the rotation held, <torque> = T0 + (1 - beta) lam <g> - <u''>/psi, and
    # |<u''>| / psi = |u'(t1) - u'(t0)| / (psi T) is at most 3 / (63.1 * 21) = 2.3e-3 here
    # (u' reaches 3 in the axial slip spikes; measured differences 1.2e-3 and 2.6e-3).
    # And <g> is close to G_a (5.6): measured 0.2333 vs 0.2356 at omega0 = 3.
    p = FIG11
    mt = D.mean_torque(p, [3.0, 6.0], t_transient=40.0, revolutions=20,
                       constant_rotation=True)
    assert np.all(mt.std_dphi == 0) and np.all(mt.torsional_stick_fraction == 0)
    expected = p.T0 + (1 - p.beta) * p.lam * mt.mean_g
    assert np.allclose(mt.torque, expected, atol=3e-3)
    assert np.allclose(mt.mean_g, G_a(mt.omega0, p), rtol=0.03)
    assert np.allclose(mt.torque_per_angle, mt.torque, atol=1e-9)


def test_predicted_mean_torque():
    p = FIG11
    assert D.predicted_mean_torque(p, 0.0) == pytest.approx(p.T0 + (1 - p.beta) * (p.W0 - p.lam))
    assert D.predicted_mean_torque(p, 10.0) == pytest.approx(p.T0)
    with pytest.raises(ValueError, match="law"):
        D.predicted_mean_torque(p, 1.0, law="empirical")


# -- starts ----------------------------------------------------------------------------

def test_settled_start_is_on_the_axial_cycle():
    # The settled start's <g> is the full model's own law at omega0; continuing the
    # held rotation from it keeps that mean (no new transient).  Measured at the base
    # case: <g> = 0.2366 against G_a = 0.2341.
    start = D.settled_start(BASE)
    assert start.mean_g == pytest.approx(G_a(3.0, BASE), rel=0.03)
    hist = start.history
    assert hist[-1, 0] == 0.0 and np.all(np.diff(hist[:, 0]) > 0)
    assert hist[0, 0] <= -2 * BASE.tau_n0
    const = lambda t: np.full_like(np.asarray(t, dtype=float), BASE.omega0)  # noqa: E731
    more = simulate(BASE, 15.0, rotation=const, **start.kwargs())
    g = D.trapezoid(more.g, more.t) / 15.0
    assert g == pytest.approx(start.mean_g, rel=0.05)
    assert start.state0[2:] == (0.0, 0.0)


def test_nominal_start_and_the_exact_equilibrium():
    # phi = phi' = 0 with u = u' = 0 is the full model's exact equilibrium: nothing moves.
    res = simulate(BASE, 20.0, **D.nominal_start(BASE, 0.0, 0.0).kwargs())
    assert res.summary()["std_dphi"] == 0.0
    assert D.nominal_start(BASE).state0 == (0.0, 0.0, 0.0, 3e-3)


def test_compare_std_keys_and_the_nominal_trigger():
    out = D.compare_std(BASE, 5.0, laws=("analytical",))
    assert set(out) >= {"full_settled", "full_nominal", "reduced_analytical", "settled_g"}
    assert out["full_nominal"] > 0          # the kick is added: the run leaves the equilibrium
    with pytest.raises(ValueError, match="start"):
        D.compare_std(BASE, 5.0, starts=("flat",))


# -- growth ----------------------------------------------------------------------------

def test_fit_growth_recovers_an_exponential():
    t = np.linspace(0, 100, 101)
    a = 1e-3 * np.exp(0.07 * t)
    fit = D.fit_growth(t, a, 1e-2, 0.5)
    assert fit.rate == pytest.approx(0.07, rel=1e-12)
    assert fit.t0 >= np.log(10) / 0.07 - 1 and fit.residual < 1e-12
    with pytest.raises(ValueError):
        D.fit_growth(t, a, 10.0, 20.0)


def test_torsional_amplitude_of_a_harmonic_oscillation():
    # The reduced model above omega_s is phi'' + phi = 0 exactly: a circle.
    p = BASE.replace(omega0=10.0)
    res = simulate_reduced(p, 60.0, state0=(0.0, 0.3))
    tm, am = D.torsional_amplitude(res)
    assert np.allclose(am, 0.3, rtol=1e-4)
    assert np.allclose(np.diff(tm), 2 * math.pi)


# -- the reduced model through its cutoff ----------------------------------------------

def test_reduced_model_crosses_the_cutoff_both_ways():
    """A downward crossing lands on the cutoff speed itself; the core keeps the side."""
    p = BASE.replace(omega0=4.0)
    res = simulate_reduced(p, 130.0, state0=(equilibrium(p)[0], 4e-3))
    assert res.status == "finished", res.message
    speed = p.omega0 + res.dphi
    assert speed.max() > cutoff_speed(p)                      # it went above ...
    late = res.t > res.t[np.argmax(speed)]
    assert speed[late].min() < cutoff_speed(p)                # ... and came back
    direct = D.trapezoid(res.dphi ** 2, res.t) / 130.0
    assert res.summary()["std_dphi"] == pytest.approx(direct, rel=1e-4)
