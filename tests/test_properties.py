"""Property-based: random valid parameters and states never crash, give NaN or break invariants."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings, strategies as st

from drillsim import Mode, Params, simulate


@st.composite
def cases(draw):
    n = draw(st.integers(1, 8))
    psi = draw(st.floats(10.0, 1000.0))
    beta = draw(st.floats(0.0, 1.5))
    lam = draw(st.floats(0.2, 6.0))
    W0 = lam * draw(st.floats(1.01, 3.0))
    omega0 = draw(st.floats(0.5, 15.0))
    p = Params(n=n, psi=psi, beta=beta, lam=lam, W0=W0, omega0=omega0)
    u = draw(st.floats(-0.05, 0.05))
    du = draw(st.floats(-2.0 * p.v0, 2.0 * p.v0))
    phi = draw(st.floats(-2.0, 2.0))
    dphi = draw(st.floats(-omega0, omega0))
    t_end = draw(st.floats(0.5, 4.0))
    return p, (u, du, phi, dphi), t_end


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cases())
def test_short_runs_finish_or_bounce_and_keep_the_invariants(case):
    p, state0, t_end = case
    r = simulate(p, t_end, state0=state0)
    assert r.status in ("finished", "bounced"), r.message
    arrays = [r.t, r.u, r.du, r.phi, r.dphi, r.tau_n, r.g, r.delta, r.wob, r.torque]
    assert all(np.all(np.isfinite(a)) for a in arrays)
    assert np.all(p.omega0 + r.dphi >= 0.0)                       # no backward rotation
    stick = (r.mode == Mode.AXIAL_STICK) | (r.mode == Mode.TORSIONAL_STICK)
    assert np.all(r.du[stick] == -p.v0)                            # X' = 0 in every stick
    assert np.all((r.g >= 0.0) & (r.g <= 1.0))
    assert np.all(r.tau_n > 0.0)
    drilling = r.t < (r.t_bounce if r.bounced else math.inf)
    assert np.all(r.delta[drilling][1:] > -1e-12)                  # bouncing ends the run
    s = r.summary()
    assert all(math.isfinite(s[k]) for k in ("std_dphi", "rms_dphi", "mean_lambda_n_g"))
    assert 0.0 <= s["axial_stick_fraction"] <= 1.0
    assert 0.0 <= s["torsional_stick_fraction"] <= 1.0
