"""The rules the benchmark scripts decide by (``benchmarks/``), on small inputs.

The scripts' numbers go into the docs; what a number means rests on a few small
rules: the best fixed step of equal accuracy, the true error of a summary, the map
step of ``bench_sweep.py --map-step`` and its cell-by-cell comparison.  These tests
pin those rules down; the measurements themselves are not tested (they are
benchmarks, run by the lead on a quiet machine).
"""

import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "benchmarks"))

import drillsim  # noqa: E402
import accuracy_panel as AP  # noqa: E402
import bench_sweep as BS  # noqa: E402
from drillsim import maps  # noqa: E402
from drillsim.sweeps import MAP_STRETCHED_STEP, map_dt  # noqa: E402


def _points(errors):
    return [{"k": k, "dt": 2.0 ** (k / 8), "error": e, "of": "std_dphi"}
            for k, e in zip(range(-2, len(errors) - 2), errors)]


def test_best_fixed_walks_up_from_the_chosen_step_and_stops_at_the_first_miss():
    # k = -2 .. 5; a lucky small error at k = 4 beyond the first miss (k = 3) is not taken
    points = _points([1e-7, 2e-7, 1e-6, 2e-6, 3e-6, 9e-6, 1e-8, 5e-5])
    best = AP.best_fixed(points, 3e-6)
    assert best["k"] == 2
    # the chosen step itself always qualifies when the target is its own error
    assert AP.best_fixed(points, 1e-6)["k"] == 0


def test_relative_errors_are_relative_to_the_value_or_its_scale_floor():
    p = drillsim.Params.preset("fig11")
    ref = {"status": "finished", "duration": 100.0, "std_dphi": 4.0, "rms_dphi": 2.0,
           "mean_lambda_n_g": 0.1, "axial_stick_fraction": 0.0,
           "torsional_stick_fraction": 0.5, "t_bounce": None}
    run = dict(ref, std_dphi=4.004, axial_stick_fraction=5e-7)
    errors = AP.relative_errors(run, ref, p)
    assert errors["std_dphi"] == pytest.approx(1e-3)
    # a value of 0 is compared on 1e-3 of its scale (1 for a fraction)
    assert errors["axial_stick_fraction"] == pytest.approx(5e-4)
    assert "t_bounce" not in errors
    assert AP.largest(errors) == (pytest.approx(1e-3), "std_dphi")


def test_a_run_that_ends_differently_has_an_infinite_true_error():
    p = drillsim.Params.preset("fig11")
    ref = {"status": "finished", "duration": 100.0, "t_bounce": None,
           **dict.fromkeys(("std_dphi", "rms_dphi", "mean_lambda_n_g", "axial_stick_fraction",
                            "torsional_stick_fraction"), 1.0)}
    bounced = dict(ref, status="bounced", t_bounce=50.0)
    errors = AP.relative_errors(bounced, ref, p)
    assert math.isinf(errors["t_bounce"]) and math.isinf(errors["std_dphi"])


def test_the_map_step_rule_is_map_dt_and_fig06_dt_at_their_steps():
    step = BS.MapStep(MAP_STRETCHED_STEP)
    for p in (maps.FIG06_BASE, maps.FIG06_BASE.replace(omega0=0.3)):
        assert step(p) == map_dt(p)
    coarse = BS.MapStep(maps.FIG06_STRETCHED_STEP)
    assert coarse(maps.FIG06_BASE) == maps.fig06_dt()
    assert coarse(maps.FIG06_BASE) == pytest.approx(0.25 / maps.FIG06_BASE.sqrt_npsi)


def test_compare_maps_finds_a_changed_cell(tmp_path):
    res = drillsim.sweep(maps.FIG06_BASE, W0=[3.0, 5.0], lam=[2.0, 3.0], revolutions=30,
                         progress=False)
    path = tmp_path / "map.npz"
    res.save(path)
    same = BS.compare_maps(res, str(path), "map.npz")
    assert same["differ"] == [] and same["cells"] == 4
    changed = drillsim.sweeps.SweepResult.load(path)
    flipped = changed.data["torsional"].copy()
    flipped[0, 0] = 1 - flipped[0, 0] if flipped[0, 0] in (0, 1) else 0
    changed.data["torsional"] = flipped
    got = BS.compare_maps(changed, res, "the same map")
    assert got["torsional"] == 1 and got["axial"] == 0
    (W0, lam, old, new), = got["differ"]
    assert (W0, lam) == (3.0, 2.0) and old[1] != new[1]
    other = drillsim.sweep(maps.FIG06_BASE, W0=[3.0], lam=[2.0], revolutions=30,
                           progress=False)
    with pytest.raises(SystemExit, match="grid"):
        BS.compare_maps(other, str(path), "map.npz")


def test_the_random_draws_are_seeded_and_in_range():
    a, b = AP.draw_cases(6, 3), AP.draw_cases(6, 3)
    assert [c.params for c in a] == [c.params for c in b]
    for c in a:
        p = c.params
        assert 1 <= p.n <= 8 and 10 <= p.psi <= 300 and 0 <= p.beta <= 1.3
        assert 0.5 <= p.lam <= 5 and 1.05 <= p.W0 / p.lam <= 2.5 and 0.5 <= p.omega0 <= 12
    assert np.unique([c.params.n for c in AP.draw_cases(40, 1)]).size > 4
