"""Results in field units, the analytical boundaries and design sensitivity (drillsim.field)."""

import math
import pathlib

import pytest

import drillsim
from drillsim.field import (DEFAULT_CHANGES, DesignChange, boundaries, field_results, load_rig,
                            sensitivity_table, mechanical_specific_energy, result_in_field_units,
                            run_means, sensitivity)
from drillsim.field import bundled_rig_path

ROOT = pathlib.Path(__file__).resolve().parents[1]
RIG = load_rig(bundled_rig_path("pdc-8.5in-5in-dp"))
INCH, FOOT, LBF = 0.0254, 0.3048, 0.45359237 * 9.80665


def test_teale_mse_agrees_with_its_oilfield_unit_form():
    """MSE [psi] = WOB/A + 120 pi N T / (A ROP), WOB lbf, A in^2, N rpm, T ft lbf, ROP ft/h."""
    wob, torque, rpm, rop, radius = 100e3, 5e3, 120.0, 20.0 / 3600, 8.5 * INCH / 2
    area_in2 = math.pi * (8.5 / 2) ** 2
    psi = (wob / LBF / area_in2
           + 120 * math.pi * rpm * (torque / (FOOT * LBF)) / (area_in2 * rop * 3600 / FOOT))
    mse = mechanical_specific_energy(wob=wob, torque=torque, bit_speed=rpm * 2 * math.pi / 60,
                                     rop=rop, radius=radius)
    assert mse == pytest.approx(psi * LBF / INCH ** 2, rel=1e-12)
    assert mechanical_specific_energy(wob=wob, torque=torque, bit_speed=1.0, rop=0.0,
                                      radius=radius) == math.inf
    with pytest.raises(ValueError, match="rop = -1"):
        mechanical_specific_energy(wob=wob, torque=torque, bit_speed=1.0, rop=-1.0, radius=0.1)
    with pytest.raises(ValueError, match="wob = nan"):
        mechanical_specific_energy(wob=math.nan, torque=torque, bit_speed=1.0, rop=1.0, radius=0.1)


def test_nominal_drilling_in_field_units_matches_the_cutting_laws():
    """At the exact equilibrium the results are (2.9): ROP, depth of cut, torque, MSE."""
    rpm, wob = 90.0, 25.0
    p = RIG.params(rpm=rpm, wob_kn=wob)
    r = drillsim.simulate(p, 20.0, state0=(0.0, 0.0, 0.0, 0.0))
    f = result_in_field_units(r)
    a, eps, zeta = RIG.bit.radius, RIG.rock.specific_energy, RIG.rock.zeta
    w_f = RIG.bit.wearflat_force
    depth = (wob * 1e3 - w_f) / (a * zeta * eps)             # per revolution, (2.9)
    assert f.depth_of_cut_mm == pytest.approx(depth * 1e3, rel=1e-12)
    assert f.rop_m_per_h == pytest.approx(depth * rpm * 60, rel=1e-12)
    torque = a * (wob * 1e3 - w_f) / (2 * zeta) + RIG.bit.gamma * RIG.bit.friction_coefficient \
        * a * w_f / 2                                         # T_c + T_f, (2.5), (2.8)
    assert f.mean_torque_kn_m == pytest.approx(torque / 1e3, rel=1e-12)
    assert f.mean_wob_kn == pytest.approx(wob, rel=1e-12)
    assert f.bit_speed_rpm == pytest.approx(rpm, rel=1e-12) and f.rpm == pytest.approx(rpm)
    beta_lam = p.beta * p.lam
    mse = eps * (1 + beta_lam / (p.W0 - p.lam)) + wob * 1e3 / (math.pi * a * a)
    assert f.mse_mpa == pytest.approx(mse / 1e6, rel=1e-12)
    assert f.severity == 0.0 and f.torsional_stick_fraction == 0.0
    assert f.duration_s == pytest.approx(p.scales.seconds(20.0), rel=1e-12)
    # a map point without its mean bit speed: the long-run mean, the imposed speed
    means = {k: v for k, v in run_means(r).items() if k != "mean_bit_speed"}
    assert field_results(p, **means) == f


def test_run_means_of_a_stick_slip_run():
    p = RIG.params(rpm=60.0, wob_kn=25.0)
    r = drillsim.simulate(p, 300.0)
    m = run_means(r)
    s = r.summary()
    assert s["torsional_stick_fraction"] > 0.05
    assert m["torsional_stick_fraction"] == s["torsional_stick_fraction"]
    # the exact mean speeds agree with the trapezoid of the sampled speeds (to O(dt^2))
    T = r.t[-1] - r.t[0]
    trap = lambda y: float(((y[1:] + y[:-1]) / 2 * (r.t[1:] - r.t[:-1])).sum() / T)  # noqa: E731
    assert m["mean_axial_speed"] == pytest.approx(p.v0 + trap(r.du), rel=1e-6)
    assert m["mean_bit_speed"] == pytest.approx(p.omega0 + trap(r.dphi), rel=1e-6)
    assert m["severity"] > 0.9          # the bit stops (min 0) and spins up to ~2 omega0
    f = field_results(p, **m)           # depth per revolution: distance drilled / turns made
    turns = (p.omega0 * T + r.phi[-1] - r.phi[0]) / (2 * math.pi)
    drilled = p.scales.metres(p.v0 * T + r.u[-1] - r.u[0])
    assert f.depth_of_cut_mm == pytest.approx(drilled / turns * 1e3, rel=1e-12)
    # a window: the sampled stick fraction of the second half is close to the integrator's
    half = r.t[-1] / 2
    second = run_means(r, start=half)
    assert second["duration"] == pytest.approx(T - half, abs=2 * r.dt)
    assert 0.0 < second["torsional_stick_fraction"] < 0.5
    f = field_results(p, **second)
    assert f.rop_m_per_h > 0 and f.mse_mpa > RIG.rock.specific_energy / 1e6


def test_mean_weight_on_bit_is_the_applied_one_without_torsional_stick():
    """Axial momentum: <W> = W0 - (u'(T) - u'(0)) / (psi T) when the bit never stops turning."""
    p = RIG.params(rpm=160.0, wob_kn=25.0)
    r = drillsim.simulate(p, 300.0)
    assert r.summary()["torsional_stick_fraction"] == 0.0
    m = run_means(r)
    T = r.t[-1] - r.t[0]
    assert m["mean_wob"] == pytest.approx(p.W0 - (r.du[-1] - r.du[0]) / (p.psi * T), rel=1e-5)


def test_not_drilling_and_bouncing_runs():
    b = boundaries(RIG)
    below = drillsim.simulate(RIG.params(rpm=100.0, wob_kn=0.8 * b.not_drilling_wob_kn), 10.0)
    f = result_in_field_units(below)
    assert not f.drilling and f.rop_m_per_h == 0.0 and f.mse_mpa == math.inf
    assert f.mean_wob_kn == pytest.approx(0.8 * b.not_drilling_wob_kn, rel=1e-12)
    # the wearflats' friction torque mu gamma a W_o / 2
    assert f.mean_torque_kn_m == pytest.approx(
        RIG.bit.friction_coefficient * RIG.bit.gamma * RIG.bit.radius
        * 0.8 * b.not_drilling_wob_kn / 2, rel=1e-12)
    bounce = drillsim.simulate(RIG.params(rpm=80.0, wob_kn=40.0), 100.0)
    assert bounce.bounced
    f = result_in_field_units(bounce)
    assert f.bounced and f.duration_s == pytest.approx(
        bounce.params.scales.seconds(bounce.t_bounce), rel=1e-9)


def test_conversions_refuse_bad_input():
    p = drillsim.Params.preset("fig11")            # no scales
    with pytest.raises(ValueError, match="no physical scales"):
        field_results(p, mean_axial_speed=1.0, mean_bit_speed=4.0, mean_wob=3.0, mean_torque=2.0,
                      duration=10.0)
    q = RIG.params(rpm=90.0, wob_kn=25.0)
    with pytest.raises(ValueError, match="mean_wob must be a finite number"):
        field_results(q, mean_axial_speed=1.0, mean_bit_speed=4.0, mean_wob=math.nan,
                      mean_torque=2.0, duration=10.0)
    with pytest.raises(ValueError, match="mean_bit_speed = 0"):
        field_results(q, mean_axial_speed=1.0, mean_bit_speed=0.0, mean_wob=3.0,
                      mean_torque=2.0, duration=10.0)
    r = drillsim.simulate(q, 5.0)
    with pytest.raises(ValueError, match="fewer than two samples"):
        run_means(r, start=10.0)
    with pytest.raises(ValueError, match="start = -1"):
        run_means(r, start=-1.0)


def test_boundaries_are_the_papers_lines_in_field_units():
    b = boundaries(RIG)
    w_f = RIG.bit.wearflat_force
    assert b.not_drilling_wob_kn == pytest.approx(w_f / 1e3, rel=1e-12)
    assert b.bouncing_wob_kn == pytest.approx(2 * w_f / 1e3, rel=1e-12)
    # Omega_s = 2 sqrt(2 zeta eps a / (n M)): independent of C and I
    omega_s = 2 * math.sqrt(2 * RIG.rock.zeta * RIG.rock.specific_energy * RIG.bit.radius
                            / (RIG.bit.blades * RIG.mass))
    assert b.axial_stability_rpm == pytest.approx(omega_s * 60 / (2 * math.pi), rel=1e-12)
    p = RIG.params(rpm=b.axial_stability_rpm, wob_kn=25.0)
    assert p.omega0 == pytest.approx(p.omega_s, rel=1e-12)
    assert not b.beta_above_one and b.beta == pytest.approx(0.6 * 0.77 * 0.6, rel=1e-12)
    assert b.friction_for_beta_one == pytest.approx(1 / (0.77 * 0.6), rel=1e-12)
    assert b.torsional_period_s == pytest.approx(2 * math.pi * math.sqrt(RIG.inertia
                                                                         / RIG.stiffness))


def test_the_field_boundaries_separate_the_simulated_regimes():
    """End to end: at half of Omega_s the bit drills below 2 W_f and bounces above it
    (4.20); above Omega_s the axial motion settles (no axial stick in the last half)."""
    b = boundaries(RIG)
    slow = 0.5 * b.axial_stability_rpm
    ok = drillsim.simulate(RIG.params(rpm=slow, wob_kn=1.6 * b.not_drilling_wob_kn), 200.0)
    assert ok.status == "finished"
    assert drillsim.simulate(RIG.params(rpm=slow, wob_kn=2.4 * b.not_drilling_wob_kn),
                             200.0).bounced
    fast = RIG.params(rpm=1.3 * b.axial_stability_rpm, wob_kn=1.6 * b.not_drilling_wob_kn)
    run = drillsim.simulate(fast, 200.0)
    late = [k for t, k in run.events if t > 100.0 and k == "axial_stick"]
    assert run.status == "finished" and not late
    below = RIG.params(rpm=0.7 * b.axial_stability_rpm, wob_kn=1.6 * b.not_drilling_wob_kn)
    assert any(k == "axial_stick" and t > 100.0 for t, k in drillsim.simulate(below, 200.0).events)


def test_design_changes_move_the_groups_as_the_definitions_say():
    rows = {r.label: r for r in sensitivity(RIG, rpm=100.0, wob_kn=25.0)}
    base = rows["as designed"]
    g = base.groups
    blades = rows["bit blades +1"].groups
    assert blades["n"] == 7 and blades["lam"] == pytest.approx(g["lam"] * 7 / 6, rel=1e-12)
    assert blades["psi"] == pytest.approx(g["psi"], rel=1e-12)
    assert rows["bit blades +1"].boundaries.not_drilling_wob_kn == pytest.approx(
        base.boundaries.not_drilling_wob_kn * 7 / 6, rel=1e-12)
    assert rows["bit wearflat length +10 %"].groups["lam"] == pytest.approx(g["lam"] * 1.1)
    fric = rows["wearflat friction coefficient +10 %"].groups
    assert fric["beta"] == pytest.approx(g["beta"] * 1.1, rel=1e-12)
    assert {k: fric[k] for k in ("psi", "lam", "W0", "omega0")} == \
        {k: g[k] for k in ("psi", "lam", "W0", "omega0")}
    # longer pipe: C falls, psi, lam and W0 rise as 1/C; the field boundaries stay
    longer = rows["drill pipe length +10 %"]
    pipe = [s for s in RIG.string.segments if s.kind == "drill_pipe"]
    compliance = 1 / RIG.stiffness + 0.1 * sum(1 / s.torsional_stiffness for s in pipe)
    assert longer.groups["psi"] == pytest.approx(g["psi"] * RIG.stiffness * compliance, rel=1e-12)
    assert longer.groups["W0"] == pytest.approx(g["W0"] * RIG.stiffness * compliance, rel=1e-12)
    assert longer.boundaries.not_drilling_wob_kn == pytest.approx(
        base.boundaries.not_drilling_wob_kn, rel=1e-12)
    assert longer.boundaries.axial_stability_rpm == pytest.approx(
        base.boundaries.axial_stability_rpm, rel=1e-12)
    assert longer.boundaries.torsional_period_s > base.boundaries.torsional_period_s
    # bigger pipe: stiffer string, smaller groups
    assert rows["drill pipe diameters +10 %"].groups["psi"] < g["psi"]
    # longer collars: I and M x 1.1, Omega_s / sqrt(1.1)
    collars = rows["drill collar length +10 %"]
    assert collars.boundaries.axial_stability_rpm == pytest.approx(
        base.boundaries.axial_stability_rpm / math.sqrt(1.1), rel=1e-12)
    assert collars.groups["psi"] == pytest.approx(g["psi"], rel=0.02)
    table = sensitivity_table(list(rows.values()))
    assert table.count("\n") == len(DEFAULT_CHANGES) + 2
    assert "| drill pipe length +10 % |" in table


@pytest.mark.parametrize("target, step, fragment", [
    ("colour", 0.1, "not a design quantity"), ("blades", 0.5, "nonzero integer"),
    ("blades", 0, "nonzero integer"), ("pipe_length", -1.0, "-1 < step"),
    ("pipe_length", 0.0, "step != 0"), ("pipe_length", math.nan, "finite"),
])
def test_bad_design_changes_are_refused(target, step, fragment):
    with pytest.raises(ValueError, match=fragment):
        DesignChange(target, step)


def test_a_change_that_makes_an_impossible_rig_is_named():
    with pytest.raises(ValueError, match="blades = 0"):
        DesignChange("blades", -6).apply(RIG)
    with pytest.raises(ValueError, match="changes must be"):
        sensitivity(RIG, rpm=100.0, wob_kn=25.0, changes=["blades"])


def test_a_failed_run_says_so_in_its_field_summary():
    from drillsim import field

    rig = field.load_rig("well-b-pdc-8.5in")
    # an absurd weight: the bit races, its delay falls below the step and the run fails
    failed = field.simulate(rig, "10 s", rpm=60, wob=1e4, dt=0.005)
    assert failed.status == "failed"
    summary = failed.to_physical().summary
    assert summary.failed and summary.notes().startswith("failed")
    assert "| failed: the figures are up to the failure |" in field.results_table([summary])
    fine = field.simulate(rig, "10 s", rpm=60, wob=50, dt=0.005).to_physical().summary
    assert not fine.failed and not fine.notes().startswith("failed")
