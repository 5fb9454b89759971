"""Sweeps with a top drive: every cell with the drive, its groups as axes, the surface
torque's extremes in the records, the drive in the store, the result and xarray
(drillsim.sweep(top_drive=), docs/control.md "For drillers")."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import Params, TopDrive
from drillsim.sweeps import SerialExecutor, SweepResult, map_dt, run_cell
from drillsim.sweeps.engine import MAP_TOP_DRIVE_SHARE
from drillsim.sweeps.store import StoreMismatchError

FIG11 = Params.preset("fig11")
QUIET = dict(progress=False, executor=SerialExecutor())
STARTS = {"near": 1e-3, "stopped": -0.9}
PI = TopDrive.pi(5.0, 20.0, 5.0)


def _dt(params, drive):
    return min(map_dt(params), MAP_TOP_DRIVE_SHARE * drive.stability_limit())


def test_the_surface_torque_extremes_are_those_of_the_recorded_window():
    dt = _dt(FIG11, PI)
    rec = run_cell(FIG11, dt, 30, 10, dphi0=-0.9 * FIG11.omega0, top_drive=PI)
    run = drillsim.simulate(FIG11, dt=dt, revolutions=10, dphi0=-0.9 * FIG11.omega0,
                            top_drive=PI)
    window = run.continue_to(revolutions=20)
    assert rec["min_surface_torque"] == window.surface_torque.min()
    assert rec["max_surface_torque"] == window.surface_torque.max()
    # without a top drive the fields are NaN
    plain = run_cell(FIG11, map_dt(FIG11), 30, 10)
    assert math.isnan(plain["min_surface_torque"]) and math.isnan(plain["max_surface_torque"])


def test_a_gain_map_runs_each_cell_with_its_gains_from_both_starts():
    kp, ki = [2.0, 20.0], [1.0, 5.0]
    res = drillsim.sweep(FIG11, top_drive=PI, kp=kp, ki=ki, starts=STARTS, revolutions=12,
                         **QUIET)
    assert res.dims == ("kp", "ki", "start") and res.shape == (2, 2, 2)
    for i, a in enumerate(kp):
        for j, b in enumerate(ki):
            drive = TopDrive.pi(5.0, a, b)
            assert res.top_drive_at((i, j)) == drive
            assert res.params_at((i, j)) == FIG11
            for k, kick in enumerate(STARTS.values()):
                rec = run_cell(FIG11, _dt(FIG11, drive), 12, 2.0, dphi0=kick * FIG11.omega0,
                               top_drive=drive)
                assert res.max_surface_torque[i, j, k] == rec["max_surface_torque"]
                assert res.std_dphi[i, j, k] == rec["std_dphi"]
                assert res.dt[i, j, k] == _dt(FIG11, drive)
    assert res.top_drive == PI
    assert res.attrs["top_drive"] == {"controller": "pi", "inertia": 5.0, "kp": 20.0,
                                      "ki": 5.0, "kt": 0.0, "torque_limit": None}
    assert np.all(np.isfinite(res.max_surface_torque))
    sub = res.select(kp=2.0)
    assert sub.top_drive_at((1,)) == TopDrive.pi(5.0, 2.0, 5.0)
    assert sub.failures() == [] and res.failures() == []


def test_the_soft_torque_tuning_swept_over_its_inertia_is_tuned_again():
    res = drillsim.sweep(FIG11, top_drive=TopDrive.soft_torque(5.0), inertia=[1.0, 20.0],
                         revolutions=6, **QUIET)
    assert res.top_drive_at((1,)) == TopDrive.soft_torque(20.0)
    # its gains swept: a PI with those gains
    gains = drillsim.sweep(FIG11, top_drive=TopDrive.soft_torque(5.0), kp=[3.0],
                           revolutions=6, **QUIET)
    assert gains.top_drive_at((0,)) == TopDrive.pi(5.0, 3.0, 5.0)


def test_the_soft_torque_tuning_removes_the_stick_slip_of_fig11_from_both_starts():
    """docs/control.md's remedy, now on a map: stick-slip with the paper's drive, none with
    the tuning, at omega0 = 4 (below omega_s) from the paper's start and the stopped bit."""
    kw = dict(omega0=[4.0], starts=STARTS, revolutions=300, **QUIET)
    stiff = drillsim.sweep(FIG11, **kw)
    soft = drillsim.sweep(FIG11, top_drive=TopDrive.soft_torque(5.0), **kw)
    assert np.all(stiff.torsional_regime == "stick_slip")
    assert np.all(stiff.torsional_stick_fraction > 0.05)
    assert np.all(np.isnan(stiff.max_surface_torque))
    assert np.all(soft.torsional_stick_fraction == 0.0)
    swing = soft.max_surface_torque - soft.min_surface_torque
    assert np.all(swing < 0.02)           # docs/control.md: 0.005 from either start


def test_a_stiff_pi_gets_a_map_step_within_its_stability_limit():
    stiff_pi = TopDrive.pi(1.0, 400.0, 0.0)
    limit = stiff_pi.stability_limit()
    assert limit < map_dt(FIG11)           # else the cap would not be tested
    res = drillsim.sweep(FIG11, top_drive=stiff_pi, W0=[3.44], revolutions=2, **QUIET)
    assert res.dt[0] == pytest.approx(MAP_TOP_DRIVE_SHARE * limit, rel=1e-15)
    with pytest.raises(ValueError, match="stability limit of the top drive"):
        drillsim.sweep(FIG11, top_drive=stiff_pi, W0=[3.44], dt=1.5 * limit, revolutions=2,
                       **QUIET)


@pytest.mark.parametrize("kwargs, message", [
    (dict(kp=[1.0, 2.0]), "kp: the top drive's groups are swept with a controlled top_drive"),
    (dict(top_drive=TopDrive.stiff(), ki=[1.0]), "ki: the stiff top drive has no gains"),
    (dict(top_drive=TopDrive.pi(5.0, 20.0, 5.0, omega_ref=lambda t: 4.0 + 0 * t),
          W0=[3.0]), "omega_ref"),
    (dict(top_drive="soft", W0=[3.0]), "top_drive must be a drillsim.TopDrive"),
    (dict(top_drive=PI, kp=[-1.0]), "kp: the axis value -1.0 is invalid"),
    (dict(top_drive=PI, gain=[1.0]), "inertia, kp, ki, kt, torque_limit"),
])
def test_bad_top_drive_arguments_are_refused_before_any_work(kwargs, message):
    class NoWork(SerialExecutor):
        def submit(self, fn, *a, **k):
            raise AssertionError("no work before the arguments are checked")

    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        drillsim.sweep(FIG11, revolutions=4, progress=False, executor=NoWork(), **kwargs)


def test_the_drive_is_in_the_stores_key_the_saved_result_and_xarray(tmp_path):
    store = tmp_path / "s"
    first = drillsim.sweep(FIG11, top_drive=PI, kp=[5.0, 20.0], revolutions=6, store=store,
                           **QUIET)
    again = drillsim.sweep(FIG11, top_drive=PI, kp=[5.0, 20.0], revolutions=6, store=store,
                           **QUIET)
    assert again.stats["cells_loaded"] == 2 and again.equals(first)
    with pytest.raises(StoreMismatchError):
        drillsim.sweep(FIG11, top_drive=TopDrive.pi(5.0, 20.0, 1.0), kp=[5.0, 20.0],
                       revolutions=6, store=store, **QUIET)
    back = SweepResult.load(first.save(tmp_path / "r.npz"))
    assert back.equals(first) and back.top_drive == PI
    assert back.top_drive_at((0,)) == TopDrive.pi(5.0, 5.0, 5.0)
    ds = first.to_xarray()
    assert '"controller": "pi"' in ds.attrs["top_drive"]
    assert ds["kp"].attrs["long_name"].startswith("proportional gain")
    assert ds["max_surface_torque"].attrs["units"] == "1"
