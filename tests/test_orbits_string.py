"""The orbit tools on the resolved string (docs/orbits.md, "On the resolved string").

A run on a string starts from any string state (``simulate(..., string_state0=)``, the
result's ``final_string_state``), and the section map on the torsional stick exit holds the
kept modes' coordinates and rates as unknowns beside the bottom-hole profile.
"""

import dataclasses

import numpy as np
import pytest

import drillsim
from drillsim import string as S
from drillsim.kernel import layout as L
from drillsim.kernel.systems import driven_string
from drillsim.kernel.systems import string as string_system
from drillsim.orbits import continue_orbit, periodic_orbit
from drillsim.orbits.section import FullSection

FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)
#: Figure 11's base at omega0 = 5: on the damped string below, its stick-slip repeats every
#: cycle (at Figure 11's omega0 = 4 it does not: the exit spacing wanders by 0.05)
STRING_CASE = FIG11.replace(omega0=5.0)
#: the paper's lumped string as a line: one massless spring C = 1 on the body I = 1
PAPER_LINE = S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0)


def _damped_system(elements=16, modes=4, ratio=1.5, internal=0.01):
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    line = S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal))
    return S.StringSystem.of(S.craig_bampton(S.chain(line, elements), modes))


# -- a run from any string state -------------------------------------------------------------
def test_a_run_split_in_two_is_the_run_in_one_go():
    system = _damped_system()
    split = round(205.0 / DT) * DT      # on the grid, the bit turning (in stick-slip since 184)
    whole = drillsim.simulate(FIG11, 400.0, dt=DT, string=system)
    first = drillsim.simulate(FIG11, split, dt=DT, string=system)
    state = first.final_string_state
    m = system.modes
    assert len(state) == 2 * m
    assert np.array_equal(state, np.concatenate([first.modal[:m, -1], first.modal_rates[:m, -1]]))
    assert max(map(abs, state)) > 0.01                    # the modes are not at rest there
    restart = dict(dt=DT, string=system, state0=first.final_state,
                   history=first.history_anchors())
    rest = drillsim.simulate(FIG11, 400.0 - split, string_state0=state, **restart)
    at = np.searchsorted(whole.t, split - 0.5 * DT)
    assert whole.t.size - at == rest.t.size
    assert np.array_equal(rest.modal[:, 0], whole.modal[:, at])
    # the first steps agree to round-off; then to the level of the full model's own restart
    # from its anchors (6e-10 to 2.5e-9, docs/orbits.md "What a fresh run must be told"):
    # the fresh grid t = split + k dt rounds otherwise than the run's k dt, and the located
    # events (28 torsional sticks here) carry that difference on
    for name in ("u", "phi", "dphi"):
        difference = np.abs(getattr(rest, name) - getattr(whole, name)[at:])
        assert difference[:10].max() < 1e-12, name
        assert difference.max() < 1e-8, name
    assert np.abs(rest.modal - whole.modal[:, at:]).max() < 1e-8
    assert rest.events_of("torsional_stick").size + first.events_of("torsional_stick").size \
        == whole.events_of("torsional_stick").size
    # the same restart with the modes at rest is another trajectory
    at_rest = drillsim.simulate(FIG11, 400.0 - split, **restart)
    assert np.abs(at_rest.dphi - whole.dphi[at:]).max() > 0.1


def test_the_string_state_is_validated():
    system = _damped_system(8, 2)
    with pytest.raises(ValueError, match=r"string_state0 must be a sequence \(eta1, eta2, "
                                         r"deta1, deta2\) of 4 finite"):
        drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="string_state0 must be"):
        drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0.0, 0.0, np.nan, 0))
    with pytest.raises(ValueError, match="string_state0 needs string="):
        drillsim.simulate(FIG11, 1.0, dt=DT, string_state0=(0.0, 0.0))
    assert drillsim.simulate(FIG11, 1.0, dt=DT).final_string_state is None


def test_a_string_state_moves_the_modes_from_the_start():
    system = _damped_system(8, 2)
    kicked = drillsim.simulate(FIG11, 1.0, dt=DT, string=system,
                               string_state0=(0.1, 0.0, 0.0, -0.2))
    assert kicked.modal[:2, 0].tolist() == [0.1, 0.0]
    assert kicked.modal_rates[:2, 0].tolist() == [0.0, -0.2]
    rest = drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0, 0, 0, 0))
    assert np.array_equal(rest.dphi, drillsim.simulate(FIG11, 1.0, dt=DT, string=system).dphi)


# -- the section map on the string ------------------------------------------------------------
def test_the_paper_string_has_the_papers_orbit():
    # one massless element and no mode: the paper's string, its stick integrated (its end
    # an event located to dt**5) where the full model solves it in closed form
    lumped = periodic_orbit(FIG11)
    orbit = periodic_orbit(FIG11, string=S.craig_bampton(S.chain(PAPER_LINE, 1), 0))
    assert orbit.profile.string.size == 0 and orbit.residual < 1e-10
    assert orbit.period == pytest.approx(6.3583527253, abs=1e-10)
    assert abs(orbit.period - lumped.period) < 1e-12
    assert abs(orbit.stick - lumped.stick) < 1e-10
    assert np.allclose(orbit.multipliers[:2].real, [0.48541, 0.13411], atol=1e-5)
    assert np.abs(orbit.multipliers[:2] - lumped.multipliers[:2]).max() < 1e-5


@pytest.fixture(scope="module")
def damped():
    """The damped string (pipe inertia 1.5, the steel's ratio 0.01, 16 elements, 4 modes) at
    ``STRING_CASE``: a long run, its section map, and the orbit by Newton from the run."""
    system = _damped_system()
    run = drillsim.simulate(STRING_CASE, 3000.0, dt=drillsim.default_dt(STRING_CASE),
                            string=system, record_every=0)
    orbit = periodic_orbit(STRING_CASE, guess=run, string=system)
    return system, run, FullSection(STRING_CASE, string=system), orbit


def test_the_string_orbit_is_the_long_runs_cycle(damped):
    system, run, section, orbit = damped
    # Measured: period 7.8364748345, the run's spacing over its last 1000 time units the
    # same to 2e-11 (spread 4e-11); the modes' state at the exit to 1e-9
    assert orbit.residual < 1e-9 and orbit.profile.string.size == 2 * system.modes
    exits = run.events_of("torsional_slip")
    spacing = np.diff(exits[exits > 2000.0])
    assert spacing.size > 100 and np.ptp(spacing) < 1e-9
    assert abs(orbit.period - spacing.mean()) < 1e-8
    assert orbit.period / periodic_orbit(STRING_CASE).period > 1.2     # the pipe's inertia
    at_exit = section.first_crossing(run).trace.string
    assert np.abs(at_exit).max() > 0.01
    assert np.abs(orbit.trace.string - at_exit).max() < 1e-7


def test_the_exit_angle_zeroes_the_kernels_holding_torque(damped):
    system, _, section, orbit = damped
    trace = orbit.trace
    excess = trace.depth_of_cut() - (STRING_CASE.W0 - STRING_CASE.lam)
    p = L.parameter_vector(STRING_CASE, drillsim.Model.STRING, string=system.kernel_values())
    pad = np.zeros(L.STRING_MODES - system.modes)
    m = system.modes

    def margin(phi):
        y = np.concatenate([[0.0, -STRING_CASE.v0, phi, -STRING_CASE.omega0], np.zeros(4),
                            trace.string[:m], pad, trace.string[m:], pad, np.zeros(2)])
        return string_system.stick_margin(p, tuple(y), excess, excess)

    state0, _ = trace.history(STRING_CASE, section.exit_angle(trace))
    reaction, _ = trace.history(STRING_CASE)            # the lumped string's exit angle
    assert abs(margin(state0[2])) < 1e-12
    assert abs(margin(reaction[2])) > 1e-3


def _measured_decay(orbit, section, eps=1e-3, periods=30, settled=1e-3):
    """The leading multiplier measured in a run started off the orbit: the profile and the
    modes scaled by ``1 + eps``, the ratio of successive periods' deviations from the
    orbit's once it settles (as ``drillsim.orbits.findings.measured_decay``)."""
    trace = dataclasses.replace(orbit.trace, x=orbit.trace.x * (1.0 + eps),
                                string=orbit.trace.string * (1.0 + eps))
    state0, history = trace.history(orbit.params, section.exit_angle(trace))
    run = drillsim.simulate(orbit.params, periods * orbit.period, dt=orbit.dt, state0=state0,
                            history=history, record_every=0, **section.start(trace))
    exits = run.events_of("torsional_slip")
    d = np.diff(np.concatenate([[0.0], exits[exits > 0.5 * orbit.period]])) - orbit.period
    ratios = [d[i + 1] / d[i] for i in range(d.size - 1) if abs(d[i + 1]) > 1e-7]
    for before, ratio in zip(ratios, ratios[1:]):
        if abs(ratio - before) < settled:
            return ratio
    return np.nan


def test_the_leading_multiplier_against_the_measured_decay(damped):
    _, _, section, orbit = damped
    # Measured: 0.86999 from the Jacobian (then -0.5138, a pair of modulus 0.196)
    lead = orbit.leading_multiplier
    assert abs(lead.imag) == 0.0 and 0.5 < lead.real < 1.0 and orbit.stable
    assert abs(_measured_decay(orbit, section) - lead.real) < 3e-3


def test_the_section_on_a_string_is_validated():
    system = _damped_system(8, 2)
    with pytest.raises(ValueError, match="string needs model = 'full'"):
        periodic_orbit(FIG11, model="reduced", string=system)
    with pytest.raises(ValueError, match="string must be a drillsim.string.StringSystem"):
        periodic_orbit(FIG11, string="16 elements")
    scheduled = drillsim.TopDrive.pi(100.0, 1.0, 0.01, omega_ref=lambda t: 0 * t + 5.0)
    with pytest.raises(ValueError, match="without a speed schedule"):
        FullSection(FIG11, string=system, top_drive=scheduled)


def test_the_orbit_of_a_string_turned_by_a_top_drive():
    # A slow PI at the top of the damped string (j = 100, kp = 1, ki = 0.01): the section
    # state holds the drive's (chi', z) and the modes'.  Measured: period 7.7214767781,
    # leading pair 0.96384 +/- 0.06311i (modulus 0.96590); the long run still converges at
    # that rate: its spacings' largest deviation from the orbit's period is 1.09e-3 over
    # [1000, 2000] and 2.45e-5 over [2000, 3000], a ratio 0.022 where the multiplier's
    # modulus to the power of the 129.5 periods between says 0.011
    system = _damped_system()
    drive = drillsim.TopDrive.pi(100.0, 1.0, 0.01)
    run = drillsim.simulate(STRING_CASE, 3000.0, dt=drillsim.default_dt(STRING_CASE),
                            string=system, top_drive=drive, record_every=0)
    orbit = periodic_orbit(STRING_CASE, guess=run, string=system, top_drive=drive)
    assert orbit.residual < 1e-9 and orbit.stable
    assert orbit.profile.top.size == 2 and orbit.profile.string.size == 2 * system.modes
    exits = run.events_of("torsional_slip")
    deviation = np.abs(np.diff(exits) - orbit.period)
    early = deviation[(exits[1:] > 1000.0) & (exits[1:] <= 2000.0)].max()
    late = deviation[exits[1:] > 2000.0].max()
    assert late < 1e-4
    predicted = abs(orbit.leading_multiplier) ** (1000.0 / orbit.period)
    assert predicted / 3.0 < late / early < 3.0 * predicted
    # the drive's state at the exit: the run's next exit is the orbit's to its convergence
    section = FullSection(STRING_CASE, string=system, top_drive=drive)
    at_exit = section.first_crossing(run).trace
    assert np.abs(at_exit.string - orbit.trace.string).max() < 1e-5
    assert np.abs(at_exit.top - orbit.trace.top).max() < 1e-3
    # the exit angle zeroes the kernel's held torque of the driven string
    p = L.parameter_vector(STRING_CASE, drillsim.Model.DRIVEN_STRING,
                           top_drive=drive.kernel_values(),
                           string=S.DrivenString.of(system, drive).kernel_values())
    trace = orbit.trace
    state0, _ = trace.history(STRING_CASE, section.exit_angle(trace))
    m = system.modes
    y = np.zeros(L.NSTATE_DRIVEN_STRING)
    y[:4] = state0
    y[8:8 + m], y[14:14 + m] = trace.string[:m], trace.string[m:]
    y[driven_string.TOP + 1:driven_string.TOP + 3] = trace.top
    excess = trace.depth_of_cut() - (STRING_CASE.W0 - STRING_CASE.lam)
    assert abs(driven_string.stick_margin(p, np.zeros((2, 2)), 0.0, tuple(y), excess,
                                          excess)) < 1e-12


def test_the_string_branch_has_a_fold_that_bounds_the_attractor(damped):
    # Measured: upward from omega0 = 5 the leading multiplier reaches 1 at a fold at
    # 5.0032917; long runs repeat every exit at 5.0025 (spread 3.8e-10 over the last 1000
    # time units, the branch's period there to 1e-9) and not at 5.0040 (spread 0.21)
    system, _, _, orbit = damped
    branch = continue_orbit(orbit, "omega0", step=0.02, max_points=5)
    folds = [s for s in branch.special if s.kind == "fold"]
    assert len(folds) == 1 and 5.0025 < folds[0].value < 5.0040
    spreads = {}
    for omega0 in (5.0025, 5.0040):
        params = STRING_CASE.replace(omega0=omega0)
        run = drillsim.simulate(params, 4000.0, dt=drillsim.default_dt(params), string=system,
                                record_every=0)
        exits = run.events_of("torsional_slip")
        spreads[omega0] = np.ptp(np.diff(exits[exits > 3000.0]))
    assert spreads[5.0025] < 1e-8 and spreads[5.0040] > 1e-2
