"""The sweeps and the family of starts on the resolved string (docs/orbits.md, "Sweeps and
starts on the resolved string").

The sweeps carry the string's modes from one value to the next (the result's
``final_string_state`` passed back as ``string_state0``, as it is) and a controlled top
drive's state; the fixed starts kick the bit with the modes at rest.
"""

import numpy as np
import pytest

import drillsim
from drillsim import string as S
from drillsim.model import simulate_fixed
from drillsim.orbits import attractors, follow_attractor, hysteresis, periodic_orbit, restart

FIG11 = drillsim.Params.preset("fig11")
#: the paper's string: one massless element and no mode (tests/test_orbits_string.py)
PAPER = S.craig_bampton(S.chain(S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0), 1), 0)
SLOW_PI = drillsim.TopDrive.pi(100.0, 1.0, 0.01)
SHORT = dict(settle=60.0, measure=30.0)


def _damped_system(elements=16, modes=4, ratio=1.5, internal=0.01):
    """The damped pipe of inertia 1.5 of tests/test_orbits_string.py."""
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    line = S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal))
    return S.StringSystem.of(S.craig_bampton(S.chain(line, elements), modes))


def _numbers(points):
    return np.array([[p.attractor.dtheta_max, p.attractor.dtheta_min, p.attractor.period,
                      p.attractor.stick_fraction] for p in points])


def _same_sweeps(a, b, tol):
    """The same regimes and cycles, the numbers within ``tol`` (an irregular attractor's
    extremes only: the period and the stick fraction of its window move with the start)."""
    for name in ("up", "down"):
        for column in ("regime", "cycles"):
            assert list(a.column(name, column)) == list(b.column(name, column)), (name, column)
        x, y = _numbers(getattr(a, name)), _numbers(getattr(b, name))
        x[a.column(name, "cycles") == 0, 2:] = y[a.column(name, "cycles") == 0, 2:] = 0.0
        assert np.array_equal(np.isnan(x), np.isnan(y))
        assert np.nanmax(np.abs(x - y)) < tol, (name, np.nanmax(np.abs(x - y)))


# -- the paper's string: the lumped model's sweeps and starts ---------------------------------
def test_the_paper_strings_sweeps_are_the_lumped_sweeps():
    # Measured: the same regimes and cycles, the numbers within 3.9e-13 (the string
    # integrates the stick that the lumped model solves in closed form)
    values = [3.9, 4.0, 4.1]
    lumped = hysteresis(FIG11, "omega0", values, **SHORT)
    string = hysteresis(FIG11, "omega0", values, string=PAPER, **SHORT)
    assert set(lumped.column("up", "regime")) == {"stick_slip"}
    assert string.up[1].settled.model == drillsim.Model.STRING
    _same_sweeps(lumped, string, 1e-9)


def test_the_paper_strings_starts_are_the_lumped_starts():
    # Measured: the same attractors from the same starts, the numbers within 2.8e-13
    lumped = attractors(FIG11, "omega0", [3.9, 4.0], seeds=1, **SHORT)
    string = attractors(FIG11, "omega0", [3.9, 4.0], seeds=1, string=PAPER, **SHORT)
    assert string.names == lumped.names == ["up", "down", "paper", "stopped", "seed1"]
    for here, there in zip(lumped.found, string.found):
        assert [(f.kind, f.starts) for f in here] == [(f.kind, f.starts) for f in there]
        for f, g in zip(here, there):
            for name in ("dtheta_max", "dtheta_min", "period", "stick_fraction"):
                x, y = getattr(f.attractor, name), getattr(g.attractor, name)
                assert (np.isnan(x) and np.isnan(y)) or abs(x - y) < 1e-9, name


def test_the_paper_string_under_a_top_drive_sweeps_as_the_lumped_drive():
    # the drive's state carried on the lumped drive and on the string it turns (their
    # kernels agree to round-off grown over a run, docs/string.md "The lumped limit";
    # measured: within 2.8e-13)
    values = [3.9, 4.0]
    lumped = hysteresis(FIG11, "omega0", values, top_drive=SLOW_PI, **SHORT)
    string = hysteresis(FIG11, "omega0", values, string=PAPER, top_drive=SLOW_PI, **SHORT)
    assert lumped.up[1].settled.model == drillsim.Model.TOP_DRIVE
    assert string.up[1].settled.model == drillsim.Model.DRIVEN_STRING
    _same_sweeps(lumped, string, 1e-9)


@pytest.mark.slow
def test_the_paper_string_has_the_coexistence_at_one():
    # docs/orbits.md "The coexistence at omega0 = 1": the same two attractors from the same
    # starts (measured: their numbers within 2e-13)
    lumped = attractors(FIG11, "omega0", [1.0, 1.1], seeds=0)
    string = attractors(FIG11, "omega0", [1.0, 1.1], seeds=0, string=PAPER)
    assert sorted(string.kinds(1.0)) == ["oscillation", "period-2"]
    for here, there in zip(lumped.found, string.found):
        assert [(f.kind, f.starts) for f in here] == [(f.kind, f.starts) for f in there]
        for f, g in zip(here, there):
            assert abs(f.attractor.dtheta_max - g.attractor.dtheta_max) < 1e-9


# -- the modes carried ---------------------------------------------------------------------
def test_a_sweep_that_stays_at_one_value_is_one_run():
    # Two visits of omega0 = 5: the second continues the first as a run in one go would,
    # to the level of a restart from the anchors (tests/test_orbits_string.py; measured
    # 2.9e-9 in the bit's state, 1.3e-10 in the modes'); with the modes restarted at rest
    # it is another trajectory (1.29 away)
    system = _damped_system()
    p = FIG11.replace(omega0=5.0)
    settle, measure = 200.0, 50.0
    points, _ = follow_attractor(FIG11, "omega0", [5.0, 5.0], settle=settle,
                                 measure=measure, string=system)
    whole = simulate_fixed(p, 2 * settle + measure, string=system, record_every=0)
    first = points[0].settled.continue_to(settle + measure)
    second = points[1].settled
    assert np.array_equal(second.modal[:, 0], first.modal[:, -1])
    assert max(map(abs, first.final_string_state)) > 0.01
    assert np.abs(np.subtract(second.final_state, whole.final_state)).max() < 1e-7
    assert np.abs(np.subtract(second.final_string_state, whole.final_string_state)).max() < 1e-7
    at_rest, _ = follow_attractor(FIG11, "omega0", [5.0, 5.0], settle=settle,
                                  measure=measure, string=system, modes=False)
    assert not np.any(at_rest[1].settled.modal[:, 0])
    assert np.abs(np.subtract(at_rest[1].settled.final_state, whole.final_state)).max() > 0.1


def test_the_carry_keeps_the_strings_torque_and_the_bits_speed():
    # W0 moves T0: the bit's angle moves with it and the modes are carried as they are, so
    # the torque at the top (T0 - s.(q + t_v q')) and every speed stay where they were
    system = _damped_system(8, 2)
    run = simulate_fixed(FIG11, 150.0, string=system, record_every=0)
    other = FIG11.replace(W0=FIG11.W0 + 0.3)
    fresh = simulate_fixed(other, 1.0, string=system, **restart(run, other))
    assert abs(fresh.surface_torque[0] - run.surface_torque[-1]) < 1e-12
    assert abs(fresh.dphi[0] - run.dphi[-1]) < 1e-15
    assert np.array_equal(fresh.modal_rates[:, 0], run.modal_rates[:, -1])
    assert abs(other.T0 - FIG11.T0) > 0.1


def test_a_sweep_carries_a_run_that_ends_in_a_stick():
    # the string's stick is integrated, so its anchors are many and their recomputed
    # angle can drop by an ulp (docs/orbits.md, "What the kernel could add"): carry nudges
    # it, and a sweep's value may end anywhere
    system = _damped_system(8, 2)
    run = simulate_fixed(FIG11, 300.0, string=system, record_every=0)
    entry = run.events_of("torsional_stick")[-2]
    exits = run.events_of("torsional_slip")
    end = 0.5 * (entry + exits[exits > entry][0])
    held = simulate_fixed(FIG11, end, string=system, record_every=0)
    assert held.mode[-1] == drillsim.Mode.TORSIONAL_STICK
    for other in (FIG11, FIG11.replace(omega0=4.5), FIG11.replace(W0=3.6)):
        assert simulate_fixed(other, 5.0, string=system, **restart(held, other)).success


def test_the_carry_keeps_the_top_drives_speed_and_integral_torque():
    # Under a controlled drive: omega0 moves, the top's and the bit's speeds and the
    # string's torque stay, and the motor's torque T0 + kp e + ki z moves by the set-point's
    # step kp (omega0' - omega0) alone; W0 moves T0, z takes it up (T0 + ki z kept)
    system = _damped_system(8, 2)
    run = simulate_fixed(FIG11, 150.0, string=system, top_drive=SLOW_PI, record_every=0)
    faster = FIG11.replace(omega0=FIG11.omega0 + 0.5)
    fresh = simulate_fixed(faster, 1.0, string=system, top_drive=SLOW_PI,
                           **restart(run, faster, SLOW_PI))
    assert abs(fresh.top_speed[0] - run.top_speed[-1]) < 1e-14
    assert abs(fresh.dphi[0] + faster.omega0 - run.dphi[-1] - FIG11.omega0) < 1e-14
    assert abs(fresh.surface_torque[0] - run.surface_torque[-1]) < 1e-12
    assert abs(fresh.motor_torque[0] - run.motor_torque[-1] - SLOW_PI.kp * 0.5) < 1e-12
    heavier = FIG11.replace(W0=FIG11.W0 + 0.3)
    fresh = simulate_fixed(heavier, 1.0, string=system, top_drive=SLOW_PI,
                           **restart(run, heavier, SLOW_PI))
    assert abs(fresh.motor_torque[0] - run.motor_torque[-1]) < 1e-12
    assert abs(fresh.surface_torque[0] - run.surface_torque[-1]) < 1e-12


def test_carrying_the_modes_against_restarting_them_at_rest():
    # Measured (omega0 = 4, 4.5, 5, 5.5, 6; docs/orbits.md): the same regimes and cycles;
    # the extremes differ by at most 1.5e-4 (at 5.5 downward, an oscillation not yet
    # settled; 1.0e-4 at 4, irregular), the periodic points' period by 3.5e-5 and their
    # stick fraction by 7.5e-4 (a window of 150 is no whole number of periods, and the
    # restart moves the phase): what is left after 300 time units of the kick that
    # restarting the modes at rest gives the string
    system = _damped_system()
    values = np.arange(4.0, 6.01, 0.5)
    carried = hysteresis(FIG11, "omega0", values, string=system)
    at_rest = hysteresis(FIG11, "omega0", values, string=system, modes=False)
    assert list(carried.column("up", "regime")) == ["stick_slip"] * 3 + ["oscillation"] * 2
    assert list(carried.column("up", "cycles")) == [0, 1, 1, None, None]
    _same_sweeps(carried, at_rest, 1e-3)
    differences = [np.nanmax(np.abs(_numbers(getattr(carried, n)) - _numbers(getattr(at_rest, n))))
                   for n in ("up", "down")]
    assert max(differences) > 1e-6


def test_a_coexistence_on_the_damped_string():
    # omega0 = 1.5 on the damped pipe: from the paper's start an oscillation without stick,
    # from the nearly stopped bit period-1 stick-slip, each settled 3000 time units; the
    # stick-slip is a stable periodic orbit of the string (Newton from the run)
    system = _damped_system()
    atlas = attractors(FIG11, "omega0", [1.5], seeds=0, sweeps=False, settle=3000.0,
                       measure=300.0, string=system)
    found = {f.kind: f for f in atlas.at(1.5)}
    assert sorted(found) == ["oscillation", "period-1"]
    assert found["oscillation"].starts == ["paper"] and found["period-1"].starts == ["stopped"]
    assert found["oscillation"].attractor.dtheta_min > 0.4
    cycle = found["period-1"]
    orbit = periodic_orbit(FIG11.replace(omega0=1.5), guess=cycle.settled, string=system)
    assert orbit.residual < 1e-9 and orbit.stable
    assert abs(orbit.period - cycle.attractor.period) < 1e-6
    assert abs(orbit.dtheta_max - cycle.attractor.dtheta_max) < 1e-4


# -- the arguments -------------------------------------------------------------------------
def test_the_sweeps_arguments_on_a_string():
    system = _damped_system(8, 2)
    with pytest.raises(ValueError, match="string must be a drillsim.string.StringSystem"):
        hysteresis(FIG11, "omega0", [4.0, 4.5], string="16 elements")
    with pytest.raises(ValueError, match="string must be"):
        attractors(FIG11, "omega0", [4.0, 4.5], string=S.DrivenString.of(system, SLOW_PI))
    with pytest.raises(ValueError, match="top_drive must be a drillsim.TopDrive"):
        hysteresis(FIG11, "omega0", [4.0, 4.5], string=system, top_drive="pi")
    scheduled = drillsim.TopDrive.pi(100.0, 1.0, 0.01, omega_ref=lambda t: 0 * t + 5.0)
    with pytest.raises(ValueError, match="without a speed schedule"):
        attractors(FIG11, "omega0", [4.0, 4.5], string=system, top_drive=scheduled)
    stiff_loop = drillsim.TopDrive.pi(1.0, 1000.0, 1.0)     # a root near -kp / (j + m)
    with pytest.raises(ValueError, match="dt = 0.01 is beyond the stability limit of the "
                                         "string"):
        hysteresis(FIG11, "omega0", [4.0, 4.5], string=system, top_drive=stiff_loop, dt=0.01)
    with pytest.raises(ValueError, match="modes must be True or False"):
        hysteresis(FIG11, "omega0", [4.0, 4.5], string=system, modes=1)
    lumped = simulate_fixed(FIG11, 5.0, record_every=0)
    with pytest.raises(ValueError, match="start: a run of model = 'full'.*model = 'string'"):
        follow_attractor(FIG11, "omega0", [4.0, 4.5], string=system, start=lumped)
