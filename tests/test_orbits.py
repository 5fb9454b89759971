"""Periodic stick-slip orbits of the full and the reduced model (drillsim.orbits).

What is checked against what:

* Newton's residual on the section is below 1e-9, and the orbit's period and largest
  ``Theta'`` equal those a long simulation settles on (same ``dt``, default start) to
  1e-6 -- at Figure 11's case here, at ten points of its branch under ``--runslow``;
* the leading Floquet multipliers against the decay of a perturbation measured in a
  long simulation (a two-term Prony fit of the differences of successive periods);
* the reduced model's orbit against its own long simulation, and against the full
  model's orbit (the agreement measured, docs/orbits.md);
* the section's building blocks: the history read back from a run is the run's own
  past, the profile read on its own anchors is exact, the carried state is physical.

Every run is at the fixed step ``default_dt`` (``simulate_fixed``), the section map's.
Numbers in the comments are what drillsim measured (docs/orbits.md).
"""

import dataclasses
import math

import numpy as np
import pytest

from drillsim import Params, default_dt
from drillsim.model import simulate_fixed
from drillsim.orbits import (NoReturn, cycle_statistics, periodic_orbit, speed_extrema)
from drillsim.orbits.profile import Profile
from drillsim.orbits.section import FullSection
from drillsim.torsional import simulate as simulate_reduced

FIG11 = Params.preset("fig11")


@pytest.fixture(scope="module")
def orbit4():
    """The stick-slip orbit of Figure 11's case (omega0 = 4), from the default guess."""
    return periodic_orbit(FIG11)


def long_run_cycles(params, t_settle=1500.0, t_measure=100.0):
    run = simulate_fixed(params, t_end=t_settle, record_every=0)
    return cycle_statistics(run.continue_to(t_end=t_settle + t_measure, record_every=1))


# -- the adapter and the profile -------------------------------------------------------

def test_history_anchors_are_the_runs_past():
    # The rows (tau, u, du, phi, dphi, kink) end at tau = 0 with the final state and reach
    # back one blade spacing; a fresh run from them continues the run: the kink column
    # tells it where the past's switches are, so it cuts its steps where the delay brings
    # them back (measured 6e-10 after 2 time units here, up to 2.5e-9 elsewhere, against
    # continue_to; 4e-8 to 1.1e-7 without the column).
    run = simulate_fixed(FIG11, t_end=50.3, record_every=0)
    rows = run.history_anchors()
    assert rows[-1, 0] == 0.0
    np.testing.assert_array_equal(rows[-1, 1:5], run.final_state)
    theta = FIG11.omega0 * rows[:, 0] + rows[:, 3]
    assert theta[0] <= theta[-1] - 2 * math.pi / FIG11.n
    fresh = simulate_fixed(FIG11, t_end=2.0, state0=run.final_state, history=rows,
                           record_every=0)
    same = run.continue_to(t_end=run.t_final + 2.0, record_every=0)
    assert np.max(np.abs(np.subtract(fresh.final_state, same.final_state))) < 1e-8


def test_profile_read_on_its_own_anchors_is_the_trace(orbit4):
    # The history given to the integrator from the profile equals the trace's own past
    # (the trace starts one anchor before -2 pi / n; the profile a hair before that).
    trace = orbit4.trace
    profile = Profile.read(trace)
    _, mine = profile.history(FIG11)
    _, theirs = trace.history(FIG11)
    np.testing.assert_allclose(mine[1:], theirs[-(mine.shape[0] - 1):], rtol=0, atol=1e-12)


def test_profile_unknowns_round_trip(orbit4):
    profile = orbit4.profile
    z = profile.unknowns()
    assert z.size == profile.kink_count + 2 * profile.size - 1
    np.testing.assert_array_equal(profile.with_unknowns(z).unknowns(), z)


# -- the full model's orbit --------------------------------------------------------------

def test_orbit_of_figure_11(orbit4):
    # Measured: residual ~1e-11, period 6.3583527253 (the 6.35835272), stick 0.5995,
    # leading multiplier 0.48546 (stable), Theta' from 0 to 8.3608548.
    assert orbit4.residual < 1e-9
    assert orbit4.period == pytest.approx(6.35835272, abs=1e-8)
    assert orbit4.dtheta_min == 0.0 and orbit4.stick > 0.0
    assert orbit4.stick + orbit4.slip == pytest.approx(orbit4.period, rel=1e-14)
    assert orbit4.stable and abs(orbit4.leading_multiplier) == pytest.approx(0.4855, abs=2e-3)
    assert np.all(orbit4.multiplier_errors[:2] < 1e-4)
    # the orbit run is the next period: from one stick exit to the next, as long
    assert orbit4.orbit.t[-1] - orbit4.orbit.t[0] == pytest.approx(orbit4.period, abs=1e-9)
    assert orbit4.orbit.events[-1][1] == "torsional_slip"


def test_orbit_matches_a_long_simulation(orbit4):
    # Same dt, from the default start: the long run settles on the same cycle.  Measured:
    # period 5e-10 apart, largest Theta' 1.5e-9, stick 2e-9.
    cycles = long_run_cycles(FIG11)
    assert np.ptp(cycles.periods) < 1e-8
    assert abs(cycles.periods.mean() - orbit4.period) < 1e-6
    assert abs(cycles.dtheta_max.mean() - orbit4.dtheta_max) < 1e-6
    assert abs(cycles.stick.mean() - orbit4.stick) < 1e-6


def prony_multipliers(orbit, eps=1e-4, cycles=11):
    """Two leading multipliers from a simulation started off the orbit.

    The profile is scaled by 1 + eps; the differences of successive periods then decay
    like the multipliers' powers, and a two-term linear recurrence fitted to them gives
    their roots (a complex pair or two real values).
    """
    trace = dataclasses.replace(orbit.trace, x=orbit.trace.x * (1.0 + eps))
    state0, history = trace.history(orbit.params)
    run = simulate_fixed(orbit.params, t_end=cycles * orbit.period * 1.2, state0=state0,
                   history=history, dt=orbit.dt, record_every=0)
    exits = np.array([t for t, kind in run.events
                      if kind == "torsional_slip" and t > 0.5 * orbit.period])
    e = np.diff(np.diff(np.concatenate([[0.0], exits])))[1:]
    (a1, a2), *_ = np.linalg.lstsq(np.column_stack([e[1:-1], e[:-2]]), e[2:], rcond=None)
    return np.roots([1.0, -a1, -a2])


def test_leading_multiplier_against_measured_decay(orbit4):
    # Measured: 0.4860 from the decay against 0.48546 from the Jacobian.
    measured = prony_multipliers(orbit4)
    mu = orbit4.leading_multiplier
    assert abs(measured[np.argmax(np.abs(measured))] - mu) < 3e-3


@pytest.mark.slow
@pytest.mark.parametrize("omega0", [3.98, 4.03, 4.046])
def test_leading_multiplier_against_measured_decay_along_the_branch(omega0):
    # Measured: 3.98: 0.2335 +/- 0.2766i against 0.2339 +/- 0.2767i (a complex pair);
    # 4.03: 0.7629 against 0.7637; 4.046: 0.9203 against 0.9201.
    orbit = periodic_orbit(FIG11.replace(omega0=omega0))
    measured = prony_multipliers(orbit)
    lead = measured[np.argmax(np.abs(measured))]
    assert abs(abs(lead) - abs(orbit.leading_multiplier)) < 3e-3
    assert abs(lead - orbit.leading_multiplier) < 3e-3 or \
        abs(lead - np.conj(orbit.leading_multiplier)) < 3e-3


def test_no_orbit_where_the_bit_does_not_stick():
    # omega0 = 8: the attractor is a large torsional oscillation without stick (the
    # sweeps of docs/orbits.md); the run from the section never sticks again.
    with pytest.raises(NoReturn) as info:
        periodic_orbit(FIG11.replace(omega0=8.0))
    assert info.value.reason == "no_stick"


# -- the reduced model ---------------------------------------------------------------

def test_reduced_orbit_matches_its_own_simulation():
    # The section state of (5.7) is a fixed point, so the orbit is one run from it; a long
    # simulation from the paper's start settles on the same cycle to round-off.
    orbit = periodic_orbit(FIG11, model="reduced")
    assert orbit.residual == 0.0 and orbit.multipliers.size == 0 and orbit.stable
    run = simulate_reduced(FIG11, t_end=400.0, dt=default_dt(FIG11), record_every=1)
    cycles = cycle_statistics(run, t_from=200.0)
    assert np.ptp(cycles.periods) < 1e-9
    assert abs(cycles.periods.mean() - orbit.period) < 1e-9
    assert abs(cycles.dtheta_max.mean() - orbit.dtheta_max) < 1e-8


def test_reduced_against_full_orbit(orbit4):
    # The finding at omega0 = 4 (docs/orbits.md): the reduced model's stick-slip cycle is
    # 0.78 % longer, its largest Theta' 2.9 % higher, and its stick 44 % longer.
    reduced = periodic_orbit(FIG11, model="reduced")
    assert reduced.period / orbit4.period - 1 == pytest.approx(0.0078, abs=5e-4)
    assert reduced.dtheta_max / orbit4.dtheta_max - 1 == pytest.approx(0.029, abs=2e-3)
    assert reduced.stick / orbit4.stick - 1 == pytest.approx(0.435, abs=1e-2)


# -- input checking ---------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, match", [
    (dict(model="fast"), "model"),
    (dict(tol=0.0), "tol"),
    (dict(dt=1.0), "dt"),
    (dict(guess="x"), "guess"),
])
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        periodic_orbit(FIG11, **kwargs)


def test_not_drilling_is_an_error_before_work():
    with pytest.raises(ValueError, match="does not drill"):
        periodic_orbit(FIG11.replace(W0=2.0))


def test_speed_extrema_are_refined_between_samples(orbit4):
    # The plain sample maximum depends on where the grid falls by O(dt^2) (2e-5 here);
    # the refined one does not (cycle to cycle of a long run: 2e-9).
    high, low = speed_extrema(orbit4.orbit)
    plain = np.max(FIG11.omega0 + orbit4.orbit.dphi)
    assert high >= plain and high - plain < 1e-4 and low == 0.0


def test_section_map_is_smooth_in_the_unknowns(orbit4):
    # Along a random direction, the return read on fixed nodes is a smooth function of the
    # unknowns to round-off (measured: within 3e-13 of a quadratic fit): the kinks are
    # followed, so the Jacobian -- and the multipliers -- exist.
    from drillsim.orbits.shooting import FixedNodes

    mapping = FixedNodes(FullSection(FIG11), orbit4.profile)
    z = orbit4.profile.unknowns()
    v = np.random.default_rng(3).standard_normal(z.size)
    v /= np.linalg.norm(v)
    steps = np.linspace(-1e-6, 1e-6, 9)
    out = np.array([mapping(z + h * v) for h in steps])
    fit = np.polynomial.polynomial.polyfit(steps, out, 2)
    smooth = np.polynomial.polynomial.polyval(steps, fit).T
    assert np.max(np.abs(out - smooth)) < 1e-11


@pytest.mark.slow
def test_leading_multiplier_against_measured_growth_past_the_fold():
    # Past the fold at 4.04738 the branch comes back unstable; a perturbation of 1e-6
    # grows at the leading multiplier (measured: 1.10474 against 1.10479 at 4.04667).
    from drillsim.orbits import continue_orbit

    branch = continue_orbit(periodic_orbit(FIG11.replace(omega0=4.04)), "omega0", step=0.002,
                            max_points=40)
    orbit = next(o for o in branch.orbits if abs(o.leading_multiplier) > 1.1)
    measured = prony_multipliers(orbit, eps=1e-6)
    lead = measured[np.argmax(np.abs(measured))]
    assert lead == pytest.approx(orbit.leading_multiplier.real, abs=3e-3)
