"""The command line: simulate, sweep, figures, --version; user errors as one line, exit 2,
nothing written; ``python -m drillsim`` and the ``drillsim`` script identical."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import drillsim
from drillsim.cli import main

SCRIPT = shutil.which("drillsim", path=os.path.dirname(sys.executable)) or shutil.which("drillsim")


def _cli(*args, cwd=None, script=False):
    command = [SCRIPT] if script else [sys.executable, "-m", "drillsim"]
    return subprocess.run([*command, *args], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def _run(capsys, *args):
    """``main`` in this process: (exit status, stdout, stderr)."""
    try:
        code = main(list(args))
    except SystemExit as exc:        # argparse: --help, --version, its own errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _listing(path):
    return sorted(str(p.relative_to(path)) for p in Path(path).rglob("*"))


# -- the two entry points ------------------------------------------------------------------

@pytest.mark.skipif(SCRIPT is None, reason="the drillsim script is not installed")
@pytest.mark.parametrize("args", [
    ("--version",),
    ("simulate", "--preset", "fig11_bouncing", "--t-end", "20", "--json"),
    ("simulate", "--psi", "-1"),
    ("sweep", "--W0", "1.5,3", "--revolutions", "5", "--workers", "1", "--quiet", "--json"),
    ("figures", "--only", "99"),
])
def test_python_m_and_the_script_are_identical(args, tmp_path):
    module = _cli(*args, cwd=tmp_path)
    script = _cli(*args, cwd=tmp_path, script=True)
    clean = lambda text: "\n".join(line for line in text.splitlines()  # noqa: E731
                                   if "wall_time" not in line)
    assert (module.returncode, clean(module.stdout), module.stderr) == \
        (script.returncode, clean(script.stdout), script.stderr)


def test_version(capsys):
    code, out, _ = _run(capsys, "--version")
    assert code == 0 and out.strip() == f"drillsim {drillsim.__version__}"


# -- simulate ---------------------------------------------------------------------------------

def test_simulate_json_prints_summary_with_parameters(capsys):
    code, out, err = _run(capsys, "simulate", "--n", "6", "--psi", "63.1", "--beta", "0.276",
                          "--lam", "2.3", "--W0", "3.44", "--omega0", "4", "--t-end", "10",
                          "--dt", "1e-3", "--dphi0", "0.004", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["params"] == {"n": 6, "psi": 63.1, "beta": 0.276, "lam": 2.3, "W0": 3.44,
                              "omega0": 4.0}
    assert data["dt"] == 1e-3 and data["status"] == "finished"
    for key in ("bounced", "t_bounce", "std_dphi", "rms_dphi", "mean_lambda_n_g",
                "axial_stick_fraction", "torsional_stick_fraction", "steps", "events"):
        assert key in data["summary"]


def test_cli_matches_the_library(capsys):
    from drillsim import Params, simulate

    _, out, _ = _run(capsys, "simulate", "--preset", "fig11_bouncing", "--t-end", "20", "--json")
    r = simulate(Params.preset("fig11_bouncing"), 20.0)
    assert json.loads(out)["summary"]["t_bounce"] == pytest.approx(r.t_bounce, rel=1e-14)


def test_revolutions_run_to_the_revolutions(capsys):
    # 300 revolutions at omega0 = 4 take tau = 471 at least, beyond the old
    # default --t-end 100 (at which it stopped and reported success)
    code, out, err = _run(capsys, "simulate", "--revolutions", "300", "--record-every", "0",
                          "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["revolutions"] == pytest.approx(300.0, rel=1e-12)
    assert data["t_final"] > 400


def test_revolutions_with_a_t_end_say_where_they_stopped(capsys):
    code, out, _ = _run(capsys, "simulate", "--revolutions", "300", "--t-end", "10",
                        "--record-every", "0")
    assert code == 0
    assert "of 300 asked (stopped at --t-end 10)" in out


def test_plot_is_written_and_its_path_printed(tmp_path, capsys):
    target = tmp_path / "fig11.png"
    code, out, err = _run(capsys, "simulate", "--t-end", "5", "--plot", str(target))
    assert code == 0, err
    assert target.exists() and target.stat().st_size > 10_000
    assert str(target) in out


@pytest.mark.parametrize("args, fragment", [
    (("--psi", "-1"), "psi"),
    (("--psi", "x"), "--psi"),
    (("--n", "0"), "n = 0"),
    (("--n", "2.5"), "--n"),
    (("--dt", "1.0"), "dt"),
    (("--t-end", "-3"), "t_end"),
    (("--revolutions", "0"), "revolutions"),
    (("--preset", "fig99"), "--preset"),
    (("--record-every", "-1"), "record_every"),
    (("--plot", "."), "is a directory"),
    (("--plot", "missing/run.png"), "does not exist"),
    (("--plot", "run.xyz"), "must be a file name ending in"),
    (("--plot", "sub/"), "is a directory"),
    (("--plot", "run.png", "--W0", "1"), "nothing to plot"),
])
def test_simulate_errors_are_one_line_exit_2_nothing_written(args, fragment, tmp_path,
                                                            monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    before = _listing(tmp_path)
    code, out, err = _run(capsys, "simulate", "--t-end", "2", *args)
    assert code == 2 and out == ""
    assert fragment in err and err.count("\n") == 1 and "Traceback" not in err
    assert _listing(tmp_path) == before


def test_a_plot_onto_a_file_in_place_of_a_folder(tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    code, _, err = _run(capsys, "simulate", "--t-end", "2", "--plot",
                        str(tmp_path / "file" / "run.png"))
    assert code == 2 and "is not a directory" in err


# -- figures ----------------------------------------------------------------------------------

@pytest.mark.parametrize("args, fragment", [
    (("--only", ""), "expected figure numbers"),
    (("--only", ","), "expected figure numbers"),
    (("--only", "a"), "no figure a in the gallery"),
    (("--only", "a b"), "expected figure numbers"),
    (("--only", "99"), "no figure 99"),
    (("--only", "6,99"), "no figure 99"),
    (("--out", "afile"), "exists and is not a directory"),
    (("--out", "afile/gallery"), "is not a directory"),
])
def test_figures_errors_write_nothing(args, fragment, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    before = _listing(tmp_path)
    code, out, err = _run(capsys, "figures", "--quick", *args)
    assert code == 2 and fragment in err and err.count("\n") == 1
    assert _listing(tmp_path) == before            # no OUT/ and no OUT/data/


def test_figures_one_figure(tmp_path, capsys):
    code, out, err = _run(capsys, "figures", "--quick", "--only", "9", "--out",
                          str(tmp_path / "g"))
    assert code == 0, err
    assert (tmp_path / "g" / "fig09.png").exists() and (tmp_path / "g" / "index.html").exists()


# -- sweep ------------------------------------------------------------------------------------

def _sweep(capsys, *args):
    return _run(capsys, "sweep", "--revolutions", "8", "--workers", "1", "--quiet", *args)


def test_sweep_grid_on_the_command_line_matches_the_library(tmp_path, capsys):
    out_file = tmp_path / "map.npz"
    code, out, err = _sweep(capsys, "--preset", "fig06", "--W0", "1:4:4", "--lam", "1.5,2.5",
                            "--out", str(out_file), "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["dims"] == ["W0", "lam"] and data["shape"] == [4, 2]
    assert data["files"] == [str(out_file.resolve())]
    res = drillsim.SweepResult.load(out_file)
    lib = drillsim.sweep(drillsim.Params.preset("fig06"), W0=[1.0, 2.0, 3.0, 4.0],
                         lam=[1.5, 2.5], revolutions=8, progress=False,
                         executor=drillsim.sweeps.SerialExecutor())
    assert np.array_equal(res.axial, lib.axial) and np.array_equal(res.torsional, lib.torsional)
    assert data["counts"] == lib.counts()


def test_sweep_dimensions_follow_the_command_line_order(capsys):
    _, out, _ = _sweep(capsys, "--lam", "1.5,2.5", "--W0", "1,3", "--json")
    assert json.loads(out)["dims"] == ["lam", "W0"]


def test_sweep_from_a_toml_file_with_starts_store_netcdf_and_png(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    config = tmp_path / "grid.toml"
    config.write_text(
        'preset = "fig06"\nrevolutions = 8\nstore = "grid.store"\nout = "grid.nc"\n'
        'plot = "grid.png"\n[params]\npsi = 63.1\n[axes]\n'
        'W0 = {start = 1.5, stop = 3.5, num = 3}\nlam = "1.5:2.5:2"\n'
        '[starts]\nnear_equilibrium = 1e-3\nnearly_stopped = -0.95\n')
    code, out, err = _run(capsys, "sweep", "--config", str(config), "--workers", "1", "--quiet")
    assert code == 0, err
    assert (tmp_path / "grid.png").stat().st_size > 10_000
    assert (tmp_path / "grid.store" / "manifest.json").exists()
    nc, npz = tmp_path / "grid.nc", tmp_path / "grid.npz"
    try:
        import xarray as xr
    except ImportError:
        assert npz.exists() and "xarray is not installed" in err
    else:
        if nc.exists():
            with xr.open_dataset(nc) as ds:
                assert list(ds["start"].values) == ["near_equilibrium", "nearly_stopped"]
                assert ds["axial_regime"].shape == (3, 2, 2)
        else:
            assert npz.exists() and "cannot write netCDF" in err
    # resumed from the store: nothing computed; an option overrides the file
    code, out, err = _run(capsys, "sweep", "--config", str(config), "--workers", "1", "--quiet",
                          "--json")
    assert json.loads(out)["stats"]["cells_computed"] == 0
    code, out, err = _run(capsys, "sweep", "--config", str(config), "--quiet", "--revolutions",
                          "9")
    assert code == 2 and "other arguments" in err and "revolutions" in err


def test_sweep_without_xarray_writes_npz_and_says_so(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "xarray", None)
    code, out, err = _sweep(capsys, "--W0", "1.5,3", "--out", str(tmp_path / "m.nc"))
    assert code == 0
    assert "xarray is not installed" in err and "m.npz" in err
    assert (tmp_path / "m.npz").exists() and not (tmp_path / "m.nc").exists()


@pytest.mark.parametrize("args, fragment", [
    ((), "at least one parameter to sweep"),
    (("--W0", "3"), "at least one parameter to sweep"),
    (("--W0", "1:2"), "START:STOP:NUM"),
    (("--W0", "1:2:0"), "NUM"),
    (("--W0", "1,x"), "--W0"),
    (("--W0", "1,1"), "duplicates"),
    (("--W0", "1,nan"), "finite"),
    (("--n", "2.5,3"), "--n"),
    (("--n", "1.5:3:2"), "the number of blades is an integer"),     # was run as n = 1, 3
    (("--n", "1:4:3"), "'1:4:3' gives 1, 2.5, 4"),
    (("--W0", "1:10:2.5"), "NUM of START:STOP:NUM must be an integer >= 1"),
    (("--W0", "1,,2"), "an empty value in the list"),                 # was run as 1, 2
    (("--W0=-1:1:3", "--lam", "2"), "the axis value -1.0 is invalid"),
    (("--lam", "-1,1", "--W0", "3"), "lam"),
    (("--W0", "1,2", "--revolutions", "-1"), "revolutions"),
    (("--W0", "1,2", "--transient", "100"), "transient"),
    (("--W0", "1,2", "--workers", "0"), "workers"),
    (("--W0", "1,2", "--chunk-size", "0"), "chunk_size"),
    (("--W0", "1,2", "--start", "x"), "NAME=KICK"),
    (("--W0", "1,2", "--start", "x=-2"), "kick"),
    (("--W0", "1,2", "--start", "x=a"), "real number"),
    (("--W0", "1,2", "--out", "m.txt"), "ending in .nc, .npz"),
    (("--W0", "1,2", "--out", "missing/m.nc"), "does not exist"),
    (("--W0", "1,2", "--out", "."), "is a directory"),
    (("--W0", "1,2", "--plot", "m.png", "--quantity", "error"), "--quantity"),
    (("--W0", "1,2", "--lam", "1,2", "--psi", "50,60", "--plot", "m.png"), "one or two"),
    (("--W0", "1,2", "--store", "afile"), "not a directory"),
    (("--W0", "1,2", "--config", "missing.toml"), "does not exist"),
    (("--W0", "1,2", "--config", "bad.toml"), "not valid TOML"),
    (("--W0", "1,2", "--config", "unknown.toml"), "unknown key"),
    (("--config", "fixed_axis.toml"), "one value, not an axis"),
])
def test_sweep_errors_are_one_line_exit_2_nothing_written(args, fragment, tmp_path,
                                                         monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    (tmp_path / "bad.toml").write_text("revolutions = = 3")
    (tmp_path / "unknown.toml").write_text("revolution = 3")
    (tmp_path / "fixed_axis.toml").write_text("[axes]\nW0 = '3'")
    before = _listing(tmp_path)
    code, out, err = _sweep(capsys, *args)
    assert code == 2 and out == ""
    assert fragment in err and err.count("\n") == 1 and "Traceback" not in err
    assert _listing(tmp_path) == before


def test_a_busy_store_is_refused_in_one_line(tmp_path, capsys):
    from drillsim.sweeps.store import Store

    busy = Store.open(tmp_path / "s", {"held": "by this test"}, 1)
    try:
        code, _, err = _sweep(capsys, "--W0", "1.5,3", "--store", str(tmp_path / "s"))
    finally:
        busy.close()
    # the manifest of the other sweep is checked first: a different sweep is refused as such
    assert code == 2 and "other arguments" in err and err.count("\n") == 1


def test_the_shipped_sweep_file_is_the_figure_6_map():
    # README and docs/maps.md run `drillsim sweep --config examples/fig06.toml`
    from drillsim.cli import _read_config

    import pathlib

    config = _read_config(pathlib.Path(__file__).resolve().parents[1] / "examples" / "fig06.toml")
    assert config["preset"] == "fig06" and config["revolutions"] == 300
    assert set(config["axes"]) == {"W0", "lam"}


def test_simulate_takes_the_time_limit_of_its_duration_guard(capsys):
    from drillsim.cli import main

    assert main(["simulate", "--t-end", "5", "--time-limit", "1e-6"]) == 2
    err = capsys.readouterr().err
    assert "exceeds time_limit = 1e-06 s" in err and "about 0 s" not in err
    assert main(["simulate", "--t-end", "5", "--time-limit", "0"]) == 2
    assert "time_limit" in capsys.readouterr().err
    assert main(["simulate", "--t-end", "5", "--time-limit", "inf"]) == 0


@pytest.mark.parametrize("args, owner", [
    (("figures", "--quick", "--bogus"), "drillsim figures"),
    (("simulate", "--preset", "fig11", "--bogus", "3"), "drillsim simulate"),
    (("advise", "rig.toml", "--bogus"), "drillsim advise"),
    (("--bogus", "figures"), "drillsim"),
])
def test_an_unknown_option_is_named_against_its_own_command(args, owner, capsys):
    code, out, err = _run(capsys, *args)
    assert code == 2 and err.count("\n") == 1
    assert err.startswith(f"{owner}: error: unrecognized arguments: --bogus")
    assert f"(see {owner} --help)" in err


def test_a_sweep_whose_every_cell_fails_is_one_line_exit_1(capsys):
    # an absurd weight on bit: every cell's integrator fails, the map holds nothing
    code, out, err = _run(capsys, "sweep", "--preset", "fig11", "--omega0", "3,4", "--W0", "1e6",
                          "--revolutions", "20", "--workers", "1", "--quiet")
    assert code == 1 and err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("drillsim: error: sweep: no cell gave a result (2 of 2 failed), e.g. "
                          "at omega0 = 3: ")
