"""The command line in field units and with time-series export: ``simulate --rig --rpm
--wob``, ``--out run.nc | run.csv``; and ``figures --only`` with the keys of entries beyond
the paper."""

import csv
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import drillsim
from drillsim import export, field
from drillsim.cli import main
from drillsim.field import bundled_rig_path

ROOT = Path(__file__).resolve().parents[1]
RIG_FILE = bundled_rig_path("pdc-8.5in-5in-dp")
RIG = field.load_rig(RIG_FILE)


def _run(capsys, *args):
    try:
        code = main([str(a) for a in args])
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _listing(path):
    return sorted(str(p.relative_to(path)) for p in Path(path).rglob("*"))


def test_a_rig_and_an_operating_point_in_field_units(capsys):
    code, out, err = _run(capsys, "simulate", "--rig", RIG_FILE, "--rpm", "60", "--wob", "25",
                          "--t-end", "20", "--json")
    assert code == 0, err
    data = json.loads(out)
    p = RIG.params(rpm=60, wob_kn=25)
    assert drillsim.Params.from_dict(data["params"]) == p
    assert data["params"]["scales"] == {k: getattr(p.scales, k) for k in data["params"]["scales"]}
    assert data["rig"]["name"] == RIG.name and data["rig"]["rpm"] == 60
    expected = drillsim.simulate(p, 20.0).to_physical().summary.as_dict()
    projected = data["field"].pop("severity_projected")       # JSON has no inf: null
    counted = expected.pop("severity_projected")
    assert projected == (None if math.isinf(counted) else pytest.approx(counted, rel=1e-14))
    assert data["field"] == pytest.approx(expected, rel=1e-14)
    assert data["field"]["rpm"] == pytest.approx(60.0, rel=1e-12)
    assert data["field"]["wob_kn"] == pytest.approx(25.0, rel=1e-12)


def test_the_text_summary_is_in_field_units_too(capsys):
    code, out, _ = _run(capsys, "simulate", "--rig", RIG_FILE, "--rpm", "90", "--wob", "30",
                        "--t-end", "10")
    assert code == 0
    f = drillsim.simulate(RIG.params(rpm=90, wob_kn=30), 10.0).to_physical().summary
    assert f"rate of penetration       {f.rop_m_per_h:.4g} m/h" in out
    assert f"torque on bit (mean)      {f.mean_torque_kn_m:.4g} kN m" in out
    assert "at 90 rpm and 30 kN" in out


def test_a_rig_that_does_not_drill_gets_the_static_answer(capsys):
    code, out, err = _run(capsys, "simulate", "--rig", RIG_FILE, "--rpm", "60", "--wob", "5",
                          "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["status"] == "not_drilling" and data["field"]["drilling"] is False
    assert data["field"]["mse_mpa"] is None            # infinite: JSON has no inf
    assert "Infinity" not in out


def test_out_netcdf_is_the_runs_dataset(tmp_path, capsys):
    xr = pytest.importorskip("xarray")
    target = tmp_path / "run.nc"
    code, out, err = _run(capsys, "simulate", "--rig", RIG_FILE, "--rpm", "60", "--wob", "25",
                          "--t-end", "15", "--record-every", "4", "--out", target)
    assert code == 0, err
    assert f"wrote {target.resolve()}" in out
    assert _listing(tmp_path) == ["run.nc"]
    r = drillsim.simulate(RIG.params(rpm=60, wob_kn=25), 15.0, record_every=4)
    with xr.open_dataset(target) as back:
        assert back.identical(r.to_xarray())
        assert export.params_from_dataset(back).scales == r.params.scales
        assert back["bit_speed"].attrs["units"] == "rpm"


def test_out_csv_without_pandas(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    monkeypatch.setitem(sys.modules, "xarray", None)
    target = tmp_path / "run.csv"
    code, out, err = _run(capsys, "simulate", "--preset", "fig11", "--t-end", "5",
                          "--record-every", "10", "--out", target, "--json")
    assert code == 0, err
    assert f"wrote {target.resolve()}" in err and json.loads(out)["status"] == "finished"
    with open(target, newline="") as fh:
        rows = list(csv.reader(fh))
    r = drillsim.simulate(drillsim.Params.preset("fig11"), 5.0, record_every=10)
    assert rows[0] == ["t", "u", "du", "phi", "dphi", "tau_n", "g", "delta", "wob", "torque",
                       "mode"]
    assert len(rows) == r.t.size + 1
    assert np.array_equal(np.array([row[4] for row in rows[1:]], dtype=float), r.dphi)


def test_out_netcdf_without_xarray_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "xarray", None)
    monkeypatch.chdir(tmp_path)
    code, out, err = _run(capsys, "simulate", "--t-end", "2", "--out", "run.nc", "--plot",
                          "run.png")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "needs xarray" in err and "drillsim[xarray]" in err and ".csv" in err
    assert _listing(tmp_path) == []


@pytest.mark.parametrize("args, fragment", [
    (("--rpm", "60"), "need the physical scales of a rig: give --rig"),
    (("--wob", "25"), "need the physical scales of a rig: give --rig"),
    (("--rig", "missing.toml", "--rpm", "60", "--wob", "25"), "does not exist"),
    (("--rig", "bad.toml", "--rpm", "60", "--wob", "25"), "not valid TOML"),
    (("--rig", "incomplete.toml", "--rpm", "60", "--wob", "25"), "missing table [steel]"),
    (("--rig", RIG_FILE, "--rpm", "60"), "give --wob"),
    (("--rig", RIG_FILE), "give --rpm and --wob"),
    (("--rig", RIG_FILE, "--rpm", "60", "--wob", "25", "--psi", "50"), "--psi cannot be given"),
    (("--rig", RIG_FILE, "--rpm", "60", "--wob", "25", "--preset", "fig11"), "--preset"),
    (("--rig", RIG_FILE, "--rpm", "-1", "--wob", "25"), "--rpm = -1.0 is out of range"),
    (("--rig", RIG_FILE, "--rpm", "nan", "--wob", "25"), "--rpm must be finite"),
    (("--rig", RIG_FILE, "--rpm", "60", "--wob", "-2"), "--wob = -2.0 is out of range"),
    (("--rig", RIG_FILE, "--rpm", "60", "--wob", "1e9"), "--wob 1e+09"),
    (("--rpm", "x"), "--rpm"),
    (("--out", "run.txt"), "ending in .nc, .csv"),
    (("--out", "."), "is a directory"),
    (("--out", "sub/"), "is a directory"),
    (("--out", "missing/run.csv"), "does not exist"),
    (("--out", "afile/run.csv"), "is not a directory"),
    (("--out", "run.csv", "--W0", "1"), "nothing to write"),
    (("--out", "run.csv", "--plot", "run.xyz"), "--plot"),
])
def test_errors_are_one_line_exit_2_nothing_written(args, fragment, tmp_path, monkeypatch,
                                                   capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    (tmp_path / "afile").write_text("x")
    (tmp_path / "bad.toml").write_text("[rig\n")
    (tmp_path / "incomplete.toml").write_text("[rig]\nname = 'x'\n")
    before = _listing(tmp_path)
    code, out, err = _run(capsys, "simulate", "--t-end", "2", *args)
    assert code == 2 and out == ""
    assert fragment in err and err.count("\n") == 1 and "Traceback" not in err
    assert _listing(tmp_path) == before


# -- figures --only with keys ------------------------------------------------------------------

@pytest.fixture
def extra_entry(monkeypatch):
    """One more gallery entry beyond the paper, cheap to build."""
    import drillsim.figures as figures
    from matplotlib.figure import Figure

    def draw(data):
        fig = Figure(figsize=(2, 2))
        fig.subplots().plot(data["x"], data["x"] ** 2)
        return fig

    entry = figures.GalleryEntry.beyond(
        "test-parabola", "A parabola", shows="a test entry", caption="y = x^2",
        data=lambda quick=False: {"x": np.linspace(0.0, 1.0, 5)}, draw=draw,
        parameters="none", docs="maps")
    real = figures.gallery
    monkeypatch.setattr(figures, "gallery", lambda: real() + [entry])
    return entry


def test_figures_only_takes_a_key(extra_entry, tmp_path, capsys):
    code, out, err = _run(capsys, "figures", "--quick", "--only", "test-parabola", "--out",
                          tmp_path / "g")
    assert code == 0, err
    assert (tmp_path / "g" / "test-parabola.png").exists()
    assert "A parabola" in (tmp_path / "g" / "index.html").read_text()
    assert not (tmp_path / "g" / "fig03.png").exists()


@pytest.mark.parametrize("only, fragment", [
    ("no-such-entry", "no figure no-such-entry in the gallery; available: 3, 4,"),
    ("6,no-such-entry", "no figure no-such-entry"),
    ("a b", "expected figure numbers or keys"),
    ("Fig6", "expected figure numbers or keys"),
    ("6;7", "expected figure numbers or keys"),
])
def test_figures_only_refuses_unknown_keys(only, fragment, extra_entry, tmp_path, monkeypatch,
                                           capsys):
    monkeypatch.chdir(tmp_path)
    code, _, err = _run(capsys, "figures", "--quick", "--only", only)
    assert code == 2 and fragment in err and err.count("\n") == 1
    assert "test-parabola" in err or "expected" in err       # the keys are listed
    assert _listing(tmp_path) == []


def test_the_examples_of_figures_only_are_real_entries(capsys, monkeypatch):
    # the help and the error once gave orbit-bifurcation, a key no gallery entry has
    import re

    from drillsim.figures import gallery

    monkeypatch.setenv("COLUMNS", "1000")          # argparse wraps the help at hyphens
    known = {str(e.number) for e in gallery() if e.number is not None} | {
        e.key for e in gallery()}
    _, help_text, _ = _run(capsys, "figures", "--help")
    code, _, err = _run(capsys, "figures", "--only", "")
    assert code == 2
    examples = re.findall(r"\(e\.g\. ([\w,-]+)\)", help_text)
    examples += re.findall(r"keys like ([\w,-]+);", err)
    assert len(examples) == 3
    for example in examples:
        assert set(example.split(",")) <= known, example


def test_the_json_names_the_file_a_bundled_rig_was_read_from(capsys, tmp_path, monkeypatch):
    from pathlib import Path

    from drillsim import field

    monkeypatch.chdir(tmp_path)          # no file of that name here: the bundled one is read
    code, out, err = _run(capsys, "simulate", "--rig", "well-b-pdc-8.5in", "--rpm", "60",
                          "--wob", "50", "--t-end", "5", "--json")
    assert code == 0, err
    named = Path(json.loads(out)["rig"]["file"])
    assert named.exists() and named == field.bundled_rig_path("well-b-pdc-8.5in")
