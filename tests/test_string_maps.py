"""Sweeps and operating maps on the string above the bit (issue 20, item 4).

A map of a few cells on a string has, cell by cell, the regime and the window's figures
of a direct ``simulate(string=)`` run; a rig's ``[string]`` table decides the string of
its operating map, and without it the map is the lumped one as before.
"""

import math

import numpy as np
import pytest

import drillsim
from drillsim import field, string
from drillsim.advise import operating_map
from drillsim.advise.operating_map import operating_sweep
from drillsim.string.maps import LUMPED, describe_string, map_string
from drillsim.sweeps import TORSIONAL_REGIMES, map_dt

BASE = drillsim.Params.preset("fig11")
REVOLUTIONS, TRANSIENT = 90.0, 30.0


def damped_string(elements=8, modes=2):
    first = string.continuum_modes(string.uniform_line(1.5), 1).rad_per_s[0]
    line = string.uniform_line(1.5, damping=string.StringDamping.from_ratios(first,
                                                                             internal=0.01))
    return string.StringSystem.of(string.craig_bampton(string.chain(line, elements), modes))


@pytest.fixture(scope="module")
def system():
    return damped_string()


@pytest.fixture(scope="module")
def string_map(system):
    return drillsim.sweep(BASE, omega0=[2.0, 3.0, 6.0], revolutions=REVOLUTIONS,
                          transient=TRANSIENT, workers=1, progress=False, string=system)


def direct_window(params, system):
    """The measured window of one direct run, in one piece (no halves: the cell's second
    half restarts the step grid at the first's end, which moves its figures by the
    scheme's error, about 1e-8 here)."""
    dt = map_dt(params)
    first = drillsim.simulate(params, dt=dt, revolutions=TRANSIENT, record_every=0,
                              string=system)
    return first.continue_to(revolutions=REVOLUTIONS - TRANSIENT, record_every=0)


def test_a_map_on_a_string_has_the_regimes_of_direct_runs(string_map, system):
    regimes = set()
    for i, omega0 in enumerate(string_map.coords["omega0"]):
        params = BASE.replace(omega0=float(omega0))
        window = direct_window(params, system)
        s = window.summary()
        rec = {k: v[i] for k, v in string_map.data.items()}
        assert rec["torsional_stick_fraction"] == pytest.approx(s["torsional_stick_fraction"],
                                                                rel=1e-6, abs=1e-12)
        assert rec["std_dphi"] == pytest.approx(s["std_dphi"], rel=1e-6)
        assert rec["min_surface_torque"] == pytest.approx(s["min_surface_torque"], rel=1e-6)
        assert rec["max_surface_torque"] == pytest.approx(s["max_surface_torque"], rel=1e-6)
        sticks = sum(1 for _, kind in window.events if kind == "torsional_stick")
        assert rec["torsional_sticks"] == sticks
        regime = TORSIONAL_REGIMES[rec["torsional"]]
        assert (regime == "stick_slip") == (sticks > 0)
        regimes.add(str(regime))
    assert regimes == {"stable", "stick_slip", "growing"}      # the cells differ


def test_the_string_changes_the_map_and_is_in_its_attributes(string_map, system):
    lumped = drillsim.sweep(BASE, omega0=[2.0, 3.0, 6.0], revolutions=REVOLUTIONS,
                            transient=TRANSIENT, workers=1, progress=False)
    assert np.all(np.isnan(lumped.data["min_surface_torque"]))
    assert np.all(np.isfinite(string_map.data["min_surface_torque"]))
    assert not np.allclose(lumped.data["std_dphi"], string_map.data["std_dphi"])
    assert string_map.attrs["string_system"] == describe_string(system)
    assert "string_system" not in lumped.attrs
    assert string_map.attrs["key"] != lumped.attrs["key"]


def test_a_sweep_on_a_string_takes_a_reduction_and_keeps_its_store_apart(tmp_path):
    reduction = string.craig_bampton(string.chain(string.uniform_line(1.5), 4), 1)
    kwargs = dict(omega0=[5.0], revolutions=12, transient=4, workers=1, progress=False)
    a = drillsim.sweep(BASE, store=tmp_path / "s", string=reduction, **kwargs)
    b = drillsim.sweep(BASE, store=tmp_path / "s", string=reduction, **kwargs)   # resumed
    assert b.stats["cells_loaded"] == 1 and a.equals(b)
    with pytest.raises(ValueError, match="arguments"):
        drillsim.sweep(BASE, store=tmp_path / "s", **kwargs)      # the lumped sweep: refused


def test_a_sweep_on_a_string_refuses_bad_input_before_any_work(system):
    with pytest.raises(ValueError, match="string must be"):
        drillsim.sweep(BASE, omega0=[5.0], string="16", progress=False)
    # a stiff controller at the string's top: its step is the driven string's, below the
    # string's own
    drive = drillsim.TopDrive.pi(inertia=0.5, kp=400.0, ki=50.0)
    limit = string.DrivenString.of(system, drive).step_limit()
    assert 1.2 * limit < system.step_limit()
    with pytest.raises(ValueError, match="stability limit of the string"):
        drillsim.sweep(BASE, omega0=[5.0], string=system, top_drive=drive, dt=1.2 * limit,
                       progress=False)
    light = string.StringSystem.of(string.craig_bampton(string.chain(string.uniform_line(0.01),
                                                                     16), 6))
    assert light.step_limit() < 0.04 < BASE.replace(omega0=5.0).tau_n0 / 4   # the bit allows it
    with pytest.raises(ValueError, match="stability limit of the string"):
        drillsim.sweep(BASE, omega0=[5.0], dt=0.04, string=light, progress=False)


@pytest.fixture(scope="module")
def well_b():
    return field.load_rig("well-b-pdc-8.5in")


def test_a_rig_map_reads_its_string_table(well_b):
    resolved = well_b.replace(string_model=string.StringModel(elements=6,
                                                              internal_damping=0.01))
    assert map_string(well_b) is None and map_string(resolved, False) is None
    system = map_string(resolved)
    assert system.reduction.chain.elements == 6 and system.modes == 5
    with pytest.raises(ValueError, match=r"\[string\]"):
        map_string(well_b, True)
    run = dict(rpm=[60.0, 120.0], wob=[60.0], starts={"near": 1e-3}, revolutions=8,
               transient=2, workers=1, progress=False)
    on_string = operating_sweep(resolved, **run)
    as_before = operating_sweep(well_b, **run)
    forced = operating_sweep(resolved, string=False, **run)
    assert on_string.attrs["string_system"] == describe_string(system)
    assert "string_system" not in as_before.attrs and as_before.equals(forced)
    assert not np.allclose(on_string.data["std_dphi"], as_before.data["std_dphi"])
    # a controlled drive goes on the string (its top, docs/string.md), as the lumped one's
    with_drive = operating_sweep(resolved, top_drive=well_b.top_drive, **run)
    lumped_drive = operating_sweep(resolved, top_drive=well_b.top_drive, string=False, **run)
    assert with_drive.attrs["string_system"] == describe_string(system)
    assert "string_system" not in lumped_drive.attrs
    for other in (on_string, lumped_drive):
        assert not np.allclose(with_drive.data["std_dphi"], other.data["std_dphi"])
    assert np.all(np.isfinite(with_drive.data["max_surface_torque"]))


def test_the_operating_map_names_its_string(well_b, tmp_path):
    pytest.importorskip("xarray")
    resolved = well_b.replace(string_model=string.StringModel(elements=6))
    run = dict(rpm=[80.0], wob=[60.0], starts={"near": 1e-3}, revolutions=6, transient=2,
               workers=1, progress=False)
    ds = operating_map(resolved, **run)
    assert ds.attrs["drill_string"].startswith("resolved: 6 lumped elements, 5 modes kept")
    assert math.isfinite(float(ds["surface_torque_swing_kn_m"].values.ravel()[0]))
    import xarray as xr

    ds.to_netcdf(tmp_path / "map.nc")                   # the attributes netCDF can store
    with xr.open_dataset(tmp_path / "map.nc") as back:
        assert back.attrs["drill_string"] == ds.attrs["drill_string"]
    assert operating_map(well_b, **run).attrs["drill_string"] == LUMPED


def test_the_profile_along_the_string_ends_on_the_run_s_columns(system):
    from drillsim.string.plot import plot_string
    from drillsim.string.profile import element_stiffnesses, string_profile

    run = drillsim.simulate(BASE.replace(omega0=3.0), 300.0, dt=map_dt(BASE), string=system,
                            record_every=10)
    times = [100.0, 250.0, 299.0]
    p = string_profile(run, times)
    index = [int(np.abs(run.t - tau).argmin()) for tau in times]
    assert p.speed.shape == (3, 9) and p.torque.shape == (3, 8)
    np.testing.assert_allclose(p.torque[:, 0], run.surface_torque[index], rtol=1e-12)
    np.testing.assert_allclose(p.speed[:, -1], BASE.replace(omega0=3.0).omega0
                               + run.dphi[index], rtol=1e-12)
    assert np.all(p.speed[:, 0] == 3.0) and p.depth[0] == 0.0
    assert np.ptp(p.torque[-1]) > 0.01          # the string is not uniformly wound
    np.testing.assert_allclose(element_stiffnesses(system.reduction.chain.stiffness),
                               8.0, rtol=1e-12)   # 8 equal elements of a unit line
    fig = plot_string(run)
    assert len(fig.axes) == 3
    with pytest.raises(ValueError, match="times"):
        string_profile(run, [400.0])
    with pytest.raises(ValueError, match="on a string"):
        string_profile(drillsim.simulate(BASE, 1.0, dt=map_dt(BASE)), [0.5])


def test_drillsim_simulate_runs_a_rig_on_its_string_table(tmp_path, capsys):
    import json

    from drillsim.cli import main

    text = field.bundled_rig_path("well-b-pdc-8.5in").read_text()
    rig_file = tmp_path / "well-b-string.toml"
    rig_file.write_text(text + "\n[string]\nelements = 6\ninternal_damping = 0.005\n")
    args = ["simulate", "--rig", str(rig_file), "--rpm", "60", "--wob", "50", "--t-end", "5",
            "--dt", "0.005", "--json"]
    assert main(args) == 0
    on_string = json.loads(capsys.readouterr().out)
    assert on_string["string"]["elements"] == 6 and on_string["string"]["modes"] == 5
    assert main(args[:2] + [str(field.bundled_rig_path("well-b-pdc-8.5in"))] + args[3:]) == 0
    lumped = json.loads(capsys.readouterr().out)
    assert "string" not in lumped
    assert on_string["summary"]["min_surface_torque"] is not None
    assert on_string["summary"]["std_dphi"] != lumped["summary"]["std_dphi"]


def test_advise_maps_a_rig_on_its_string_with_its_tuning_and_start_ups(well_b):
    pytest.importorskip("xarray")
    from drillsim.advise import advise, report_markdown

    resolved = well_b.replace(string_model=string.StringModel(elements=6,
                                                              internal_damping=0.005))
    advice = advise(resolved, quick=True, designs=False, workers=1, progress=False)
    assert advice.map.attrs["drill_string"].startswith("resolved: 6 lumped elements")
    assert "every map and start-up run" in advice.settings["string"]
    # the tuning map: the soft-torque tuning at the top of the same resolved string
    assert advice.tuning is not None
    assert advice.tuning["map"].attrs["drill_string"] == advice.map.attrs["drill_string"]
    assert "top_drive" in advice.tuning["map"].attrs
    assert "the maps run the string resolved: 6 lumped" in report_markdown(advice, image=None)


def test_a_sweep_on_a_string_is_the_same_on_a_process_pool(system):
    kwargs = dict(omega0=[3.0, 6.0], revolutions=20, transient=5, progress=False,
                  string=system)
    serial = drillsim.sweep(BASE, workers=1, **kwargs)
    pooled = drillsim.sweep(BASE, workers=2, chunk_size=1, **kwargs)
    assert pooled.equals(serial)
    assert "string's stability limit" in serial.attrs["dt"]


def test_the_paper_s_maps_pass_a_string_through(system):
    from drillsim import maps

    res = maps.fig06_data(2, revolutions=10, W0_range=(3.0, 5.0), lam_range=(2.0, 3.0),
                          workers=1, progress=False, string=system)
    assert res.attrs["string_system"] == describe_string(system) and res.shape == (2, 2)
    assert np.isfinite(res.data["min_surface_torque"]).any()


def test_the_worked_case_reproduces_the_first_mode_s_period(well_b):
    from _examples import load_example

    case = load_example("string_worked_case")
    lines = case.periods(well_b, case.STRING)
    assert "= 4.2069 s" in lines[0]
    assert lines[1].endswith("5.1925, 1.4603, 0.7963 s")
    assert "5.1938" in lines[3] and "(first +0.025 %)" in lines[3]
    assert "N = 15, 6 modes kept" in lines[4]


def test_a_rig_s_run_in_python_is_on_its_string_and_in_field_units(well_b):
    """field.simulate of a rig with [string] runs on the string, as the command line does,
    and its summary is in field units (ROP, severity) like the lumped run's."""
    resolved = well_b.replace(string_model=string.StringModel(6, internal_damping=0.005))
    run = field.simulate(resolved, "30 s", rpm=60, wob=50, dt=0.005)
    lumped = field.simulate(resolved, "30 s", rpm=60, wob=50, dt=0.005, string=None)
    assert run.model == drillsim.Model.STRING and lumped.model == drillsim.Model.FULL
    on_string, on_lumped = run.to_physical().summary, lumped.to_physical().summary
    assert on_string is not None and on_lumped is not None
    assert on_string.rop_m_per_h > 0 and on_string.duration_s == pytest.approx(30.0)
    assert on_string.severity != on_lumped.severity
    from drillsim.field.plot import plot_field_run

    titles = [[ax.get_title() for ax in plot_field_run(r).axes] for r in (run, lumped)]
    # the zoom spans three of each string's own periods: 5.19 s resolved, 4.21 s lumped
    assert "the last 3 torsional periods (16 s)" in titles[0]
    assert "the last 3 torsional periods (13 s)" in titles[1]
    assert run.summary()["std_dphi"] == pytest.approx(
        drillsim.simulate(run.params, run.t_final, dt=0.005,
                          string=string.StringSystem.of_rig(resolved)).summary()["std_dphi"],
        rel=1e-12)


def test_a_string_takes_the_paper_s_stiff_drive(system):
    stiff = drillsim.simulate(BASE, 20.0, dt=0.002, string=system,
                              top_drive=drillsim.TopDrive.stiff())
    plain = drillsim.simulate(BASE, 20.0, dt=0.002, string=system)
    assert stiff.summary()["std_dphi"] == plain.summary()["std_dphi"]
    result = drillsim.sweep(BASE, omega0=[3.0], revolutions=20, transient=5, workers=1,
                            progress=False, string=system, top_drive=drillsim.TopDrive.stiff())
    assert result.failures() == []
    # a controlled one is the string's top instead (docs/string.md)
    driven = drillsim.sweep(BASE, omega0=[3.0], revolutions=20, transient=5, workers=1,
                            progress=False, string=system,
                            top_drive=drillsim.TopDrive.pi(1, 10, 10))
    assert driven.failures() == []
    assert driven.data["std_dphi"].ravel()[0] != result.data["std_dphi"].ravel()[0]
