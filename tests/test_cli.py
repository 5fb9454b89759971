import json
import subprocess
import sys

import pytest


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "drillsim", *args], capture_output=True,
                          text=True)


def test_simulate_json_prints_summary_with_parameters():
    out = _cli("simulate", "--n", "6", "--psi", "63.1", "--beta", "0.276", "--lam", "2.3",
               "--W0", "3.44", "--omega0", "4", "--t-end", "10", "--dt", "1e-3",
               "--dphi0", "0.004", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["params"] == {"n": 6, "psi": 63.1, "beta": 0.276, "lam": 2.3, "W0": 3.44,
                              "omega0": 4.0}
    assert data["dt"] == 1e-3
    for key in ("bounced", "t_bounce", "std_dphi", "rms_dphi", "mean_lambda_n_g",
                "axial_stick_fraction", "torsional_stick_fraction", "steps", "events"):
        assert key in data["summary"]


def test_cli_matches_the_library():
    from drillsim import Params, simulate

    out = _cli("simulate", "--preset", "fig11_bouncing", "--t-end", "20", "--json")
    data = json.loads(out.stdout)
    r = simulate(Params.preset("fig11_bouncing"), 20.0)
    assert data["summary"]["t_bounce"] == pytest.approx(r.t_bounce, rel=1e-14)


def test_plot_is_written_and_its_path_printed(tmp_path):
    target = tmp_path / "sub" / "fig11.png"
    out = _cli("simulate", "--t-end", "5", "--plot", str(target))
    assert out.returncode == 0, out.stderr
    assert target.exists() and target.stat().st_size > 10_000
    assert str(target) in out.stdout


@pytest.mark.parametrize("args, fragment", [
    (("--psi", "-1"), "psi"),
    (("--n", "0"), "n = 0"),
    (("--dt", "1.0"), "dt"),
    (("--t-end", "-3"), "t_end"),
])
def test_errors_go_to_stderr_with_nonzero_exit(args, fragment):
    out = _cli("simulate", *args)
    assert out.returncode != 0
    assert fragment in out.stderr and out.stdout == ""
