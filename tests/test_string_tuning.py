"""The top drive tuned on the resolved string's own first mode (docs/string.md, "A tuning
for the string's first mode"): on the paper's lumped string it is the soft-torque tuning;
on Well B's resolved string it damps the first mode more than the lumped tuning, at a
maximum of its objective."""

import functools
import math

import numpy as np
import pytest

from drillsim import TopDrive, field, string
from drillsim.control import linear_string_damping, soft_torque_damping
from drillsim.string.tuning import GAIN_SPAN

WELL_B = field.load_rig("well-b-pdc-8.5in")
#: The worked case's resolved string (examples/string_top_drive_worked_case.py).
RESOLVED = WELL_B.replace(string_model=string.StringModel(elements=16, internal_damping=0.005,
                                                          mud_damping=0.0))
#: Well B's top drive over its BHA, j = J / I.
J_WELL_B = WELL_B.top_drive.inertia / WELL_B.inertia


def paper_string():
    """The paper's lumped string: one massless element on the bit, no mode."""
    line = string.Line("torsional", (string.Piece(1.0, 1.0, 0.0),), 1.0)
    return string.StringSystem.of(string.craig_bampton(string.chain(line, 1), 0))


def well_b_string():
    return string.StringSystem.of_rig(RESOLVED)


@functools.lru_cache(maxsize=1)
def well_b_tuned():
    """The drive tuned on Well B's resolved string (computed once for the tests)."""
    return string.first_mode_tuning(well_b_string(), J_WELL_B)


def damping(system, drive):
    return string.first_mode_damping(string.DrivenString.of(system, drive))


@pytest.mark.parametrize("j", [0.5, 1.0, 5.0, J_WELL_B, 50.0])
def test_the_objective_on_the_lumped_string_is_the_lumped_strings_damping(j):
    # the same linear string by the control package's polynomial: an independent path
    system = paper_string()
    for drive in (TopDrive.soft_torque(j), TopDrive.pi(j, 0.7 * math.sqrt(j), 1.3 * j),
                  TopDrive.pi(j, 3.0 * math.sqrt(j), 0.5 * j)):
        assert damping(system, drive) == pytest.approx(linear_string_damping(drive)[0],
                                                       abs=1e-7)


@pytest.mark.parametrize("j", [0.5, 1.0, 5.0, J_WELL_B, 50.0])
def test_on_the_lumped_string_the_rule_is_the_soft_torque_tuning(j):
    rule = string.modal_rule(paper_string(), j)
    soft = TopDrive.soft_torque(j)
    assert (rule.frequency, rule.modal_inertia, rule.top_inertia) == pytest.approx((1, 1, j),
                                                                                  rel=1e-12)
    assert (rule.kp, rule.ki) == pytest.approx((soft.kp, soft.ki), rel=1e-12)
    assert rule.damping == pytest.approx(soft_torque_damping(j), rel=1e-12)


@pytest.mark.parametrize("j, start", [(0.5, (1.0, 1.0)), (5.0, (1.4, 1 / 1.4)),
                                      (J_WELL_B, (0.7, 1.3)), (J_WELL_B, (1.0, 1.0)),
                                      (50.0, (2.0, 0.6))])
def test_on_the_lumped_string_the_search_finds_the_soft_torque_tuning(j, start):
    # from the rule and from starts away from it: the search lands on kp = 2 sqrt(j), ki = j
    soft = TopDrive.soft_torque(j)
    tuned = string.first_mode_tuning(paper_string(), j,
                                     start=(start[0] * soft.kp, start[1] * soft.ki))
    assert tuned.controller == "pi" and tuned.kt == 0.0 and tuned.inertia == j
    assert tuned.kp == pytest.approx(soft.kp, rel=1e-7)
    assert tuned.ki == pytest.approx(soft.ki, rel=1e-7)
    assert damping(paper_string(), tuned) == pytest.approx(soft_torque_damping(j), abs=1e-7)


def test_on_well_b_the_retuned_drive_damps_the_first_mode_more_than_the_lumped_tuning():
    system = well_b_string()
    lumped = TopDrive.soft_torque(J_WELL_B)
    tuned = well_b_tuned()
    assert damping(system, tuned) > damping(system, lumped)
    # the first mode (the longest period) itself is damped more, too
    def first(drive):
        roots = string.DrivenString.of(system, drive).eigenvalues()
        roots = roots[roots.imag > 1e-9]
        root = roots[np.argmin(roots.imag)]
        return -root.real / abs(root)
    assert first(tuned) > first(lumped)


@pytest.mark.parametrize("factors", [(1.01, 1.0), (0.99, 1.0), (1.0, 1.01), (1.0, 0.99),
                                     (1.05, 1.05), (0.95, 0.95), (1.05, 0.95), (0.95, 1.05),
                                     (1.001, 1.0), (1.0, 0.999)])
def test_on_well_b_moving_the_tuned_gains_lowers_the_objective(factors):
    system = well_b_string()
    tuned = well_b_tuned()
    moved = TopDrive.pi(J_WELL_B, tuned.kp * factors[0], tuned.ki * factors[1])
    assert damping(system, moved) < damping(system, tuned)


def test_on_well_b_the_modal_rule_is_near_the_search():
    system = well_b_string()
    rule = string.modal_rule(system, J_WELL_B)
    tuned = well_b_tuned()
    # the rule's frequency is the held string's first, its modal inertia between the BHA's
    # and the whole string's
    assert rule.frequency == pytest.approx(np.min(system.frequencies()), rel=1e-9)
    assert 1.0 < rule.modal_inertia < rule.top_inertia - J_WELL_B + rule.modal_inertia
    assert tuned.kp == pytest.approx(rule.kp, rel=0.02)
    assert tuned.ki == pytest.approx(rule.ki, rel=0.02)
    rule_drive = TopDrive.pi(J_WELL_B, rule.kp, rule.ki)
    assert damping(system, rule_drive) < damping(system, tuned)
    assert damping(system, rule_drive) == pytest.approx(rule.damping, rel=0.05)


def test_the_rig_s_drive_tuned_on_its_resolved_string():
    system = well_b_string()
    drive = RESOLVED.top_drive.tuned(RESOLVED, string=system)
    assert drive.controller == "pi" and drive.kt == 0.0
    assert drive.torque_limit_kn_m == RESOLVED.top_drive.tuned(RESOLVED).torque_limit_kn_m
    model = drive.model(RESOLVED)
    tuned = well_b_tuned()
    assert (model.inertia, model.kp, model.ki) == pytest.approx(
        (tuned.inertia, tuned.kp, tuned.ki), rel=1e-12)


def test_bad_input_is_refused():
    system = paper_string()
    with pytest.raises(ValueError, match="system must be a drillsim.string.StringSystem"):
        string.first_mode_tuning("string", 1.0)
    with pytest.raises(ValueError, match="system must be a drillsim.string.StringSystem"):
        string.modal_rule(None, 1.0)
    for bad in (0.0, -1.0, math.inf, math.nan, "1", True):
        with pytest.raises(ValueError, match="inertia"):
            string.first_mode_tuning(system, bad)
    with pytest.raises(ValueError, match="driven must be a drillsim.string.DrivenString"):
        string.first_mode_damping(system)
    with pytest.raises(ValueError, match=r"start must be a sequence \(kp, ki\)"):
        string.first_mode_tuning(system, 1.0, start=(1.0,))
    for far in ((2.0 * GAIN_SPAN * 2.0, 1.0), (2.0, 0.0), (-2.0, 1.0)):
        with pytest.raises(ValueError, match=f"within a factor {GAIN_SPAN:g}"):
            string.first_mode_tuning(system, 1.0, start=far)
    with pytest.raises(ValueError, match="torque_limit"):
        string.first_mode_tuning(system, 1.0, torque_limit=-1.0)
    rig = RESOLVED
    with pytest.raises(ValueError, match="string must be a drillsim.string.StringSystem"):
        rig.top_drive.tuned(rig, string=rig)
    with pytest.raises(ValueError, match="only 'soft_torque'"):
        rig.top_drive.tuned(rig, "torque_feedback", string=well_b_string())
    with pytest.raises(ValueError, match="stiff drive has no inertia"):
        field.RigTopDrive("stiff").tuned(rig, string=well_b_string())


@pytest.mark.slow
def test_on_well_b_the_retuned_drive_cures_the_stick_slip_at_60_rpm_50_kn():
    # the worked case's stick-slip point from the nearly stopped bit: the stiff drive sticks,
    # the retuned drive does not over the run's last third (docs/string.md's second table)
    import drillsim
    from drillsim.sweeps import map_dt
    system = well_b_string()
    params = WELL_B.params(rpm=60.0, wob_kn=50.0)
    tau = 600.0

    def late_sticks(drive):
        run = drillsim.simulate(params, tau, dt=map_dt(params), record_every=4,
                                dphi0=-0.95 * params.omega0, string=system, top_drive=drive)
        assert run.status == "finished"
        late = run.t >= 2.0 * tau / 3.0
        return np.mean(run.mode[late] == int(drillsim.Mode.TORSIONAL_STICK))

    assert late_sticks(None) > 0.01
    assert late_sticks(well_b_tuned()) == 0.0
