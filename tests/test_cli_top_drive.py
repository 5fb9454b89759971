"""``drillsim sweep`` with a top drive: --top-drive and its groups as values or axes, from
the command line and from a TOML file, against the library's sweep."""

import json

import numpy as np
import pytest

import drillsim
from drillsim import TopDrive
from drillsim.cli import main
from drillsim.sweeps import SerialExecutor

FIG11 = drillsim.Params.preset("fig11")


def _sweep(capsys, *args):
    try:
        code = main(["sweep", "--revolutions", "8", "--workers", "1", "--quiet", *args])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _library(top_drive, **axes):
    return drillsim.sweep(FIG11, top_drive=top_drive, revolutions=8, progress=False,
                          executor=SerialExecutor(), **axes)


def test_a_pi_gain_map_on_the_command_line_matches_the_library(tmp_path, capsys):
    out_file = tmp_path / "gains.npz"
    code, out, err = _sweep(capsys, "--omega0", "4", "--top-drive", "pi", "--inertia", "5",
                            "--kp", "1:20:3", "--ki", "2,8", "--out", str(out_file), "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["dims"] == ["kp", "ki"] and data["shape"] == [3, 2]
    assert data["top_drive"]["controller"] == "pi" and data["top_drive"]["inertia"] == 5.0
    saved = drillsim.SweepResult.load(out_file)
    lib = _library(TopDrive.pi(5.0, 1.0, 2.0), omega0=[4.0], kp=[1.0, 10.5, 20.0],
                   ki=[2.0, 8.0])
    assert np.array_equal(saved.torsional, lib.torsional[0])
    assert np.allclose(saved.max_surface_torque, lib.max_surface_torque[0], rtol=0, atol=0)
    assert saved.top_drive_at((2, 1)) == TopDrive.pi(5.0, 20.0, 8.0)


def test_the_torque_feedback_tuning_is_tuned_again_in_each_cell(capsys):
    code, out, err = _sweep(capsys, "--omega0", "4", "--top-drive", "torque_feedback",
                            "--inertia", "50", "--kp", "300,1000")
    assert code == 0, err
    assert "torque_feedback: inertia 50, ki 0, kt tuned in each cell" in out
    code, out, _ = _sweep(capsys, "--omega0", "4,5", "--top-drive", "soft_torque",
                          "--inertia", "5")
    assert code == 0 and "soft_torque: inertia 5, kp 4.47214, ki 5, kt 0" in out


def test_a_toml_file_gives_the_drive_and_the_command_line_wins(tmp_path, capsys):
    config = tmp_path / "drive.toml"
    config.write_text('[params]\nomega0 = 4.0\n[top_drive]\ncontroller = "pi"\n'
                      'inertia = 5.0\nki = 5.0\n[axes]\nkp = [2.0, 20.0]\n')
    code, out, err = _sweep(capsys, "--config", str(config), "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["dims"] == ["kp"] and data["top_drive"]["ki"] == 5.0
    code, out, err = _sweep(capsys, "--config", str(config), "--ki", "1", "--json")
    assert code == 0, err
    assert json.loads(out)["top_drive"]["ki"] == 1.0


@pytest.mark.parametrize("args, fragment", [
    (("--omega0", "2,4", "--kp", "1,2"), "--kp: the top drive's groups need --top-drive"),
    (("--omega0", "2,4", "--top-drive", "pi", "--kp", "3"), "missing --inertia"),
    (("--omega0", "2,4", "--top-drive", "soft_torque", "--inertia", "5", "--kp", "3"),
     "--kp: --top-drive soft_torque sets it by its tuning"),
    (("--omega0", "2,4", "--top-drive", "torque_feedback", "--inertia", "5", "--kp", "30",
      "--kt", "1"), "--kt: --top-drive torque_feedback sets it by its tuning"),
    (("--omega0", "4", "--top-drive", "torque_feedback", "--inertia", "50", "--kp", "1000,250"),
     "needs a speed loop with kp > sqrt(27) j = 259.808"),
    (("--omega0", "4", "--top-drive", "pi", "--inertia", "5", "--ki", "1", "--kp", "0,1"),
     "kp"),
    (("--omega0", "4", "--top-drive", "stiff", "--kp", "1,2"), "invalid choice: 'stiff'"),
    (("--omega0", "4", "--top-drive", "pi", "--inertia", "5", "--ki", "1", "--kp", "x"),
     "--kp: expected a number"),
])
def test_a_bad_drive_is_one_line_exit_2_before_any_cell(args, fragment, capsys):
    code, out, err = _sweep(capsys, *args)
    assert code == 2 and out == ""
    assert fragment in err and err.count("\n") == 1 and "Traceback" not in err


def test_an_unknown_key_in_the_files_drive_table_is_refused(tmp_path, capsys):
    config = tmp_path / "drive.toml"
    config.write_text('[top_drive]\ncontroller = "pi"\ninerta = 5.0\n[axes]\nomega0 = [2.0, 4.0]\n')
    code, _, err = _sweep(capsys, "--config", str(config))
    assert code == 2 and "unknown key(s) in [top_drive]: inerta" in err


# -- drillsim simulate --rig ... --rig-top-drive -----------------------------------------

def _simulate(capsys, *args):
    try:
        code = main(["simulate", *args])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_simulate_turns_the_string_by_the_rig_s_top_drive(capsys):
    from drillsim import field

    point = ("--rig", "well-b-pdc-8.5in", "--rpm", "60", "--wob", "50", "--dt", "0.005",
             "--duration", "20s", "--json")
    code, out, err = _simulate(capsys, *point, "--rig-top-drive")
    assert code == 0, err
    driven = json.loads(out)
    rig = field.load_rig("well-b-pdc-8.5in")
    assert driven["top_drive"] == rig.top_drive.text()
    library = field.simulate(rig, "20 s", rpm=60, wob=50, dt=0.005, top_drive=rig.top_drive)
    assert library.model == drillsim.Model.TOP_DRIVE
    assert driven["summary"]["std_dphi"] == library.summary()["std_dphi"]
    # the lumped top drive's run has its summary in field units too
    assert driven["field"]["rop_m_per_h"] == pytest.approx(
        library.to_physical().summary.rop_m_per_h, rel=1e-12)
    code, out, err = _simulate(capsys, *point)
    assert code == 0 and "top_drive" not in json.loads(out)
    assert json.loads(out)["summary"]["std_dphi"] != driven["summary"]["std_dphi"]


@pytest.mark.parametrize("args, fragment", [
    (("--rig-top-drive",), "give --rig FILE.toml with one"),
    (("--rig", "pdc-8.5in-5in-dp", "--rpm", "60", "--wob", "25", "--rig-top-drive"),
     "has no [top_drive] table"),
])
def test_simulate_refuses_a_rig_top_drive_it_does_not_have(args, fragment, capsys):
    code, out, err = _simulate(capsys, *args)
    assert code == 2 and fragment in err and err.count("\n") == 1
