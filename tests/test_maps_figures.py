"""Figure 22 and the maps' gallery entries."""

import numpy as np
import pytest

from drillsim import Params, sweep
from drillsim.figures import maps as M
from drillsim.gallery import load_data, save_data


@pytest.fixture(scope="module")
def fig22():
    return M.fig22_data(quick=True)


def test_fig22_mean_friction_vanishes_above_omega_s_and_weakens_with_speed(fig22):
    w, full, fast = fig22["omega0"], fig22["full"], fig22["fast"]
    above = w > fig22["omega_s"]
    assert np.all(fast[above] == 0.0) and np.all(np.abs(full[above]) < 1e-12)
    below = ~above
    assert np.all(np.diff(fast[below]) < 0)        # the velocity weakening of the cycle
    assert np.all(np.isfinite(full)) and np.all(full[below] > 0)


def test_fig22_verdict_states_the_measured_dip(fig22):
    status, text = M._verdict22(fig22)
    assert status in ("reproduced", "differs") and "ratio" in text


def test_a_sweep_round_trips_through_the_gallery_data(tmp_path):
    r = sweep(Params.preset("fig11"), W0=[1.0, 3.44], lam=[2.3, 3.0], revolutions=5,
              progress=False, executor=None)
    save_data(tmp_path / "m.npz", M._pack(r))
    back = M._unpack(load_data(tmp_path / "m.npz"))
    assert back.equals(r)


def test_map_example_redraws_a_saved_result(tmp_path, capsys):
    from drillsim import maps

    small = sweep(maps.FIG21_BASE, omega0=[2.0, 8.0], W0=[3.0, 6.0], revolutions=5,
                  progress=False)
    saved = small.save(tmp_path / "small.npz")
    assert M.run_map_example(21, "fig21_map", "Figure 21.",
                             ["--load", saved, "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "Figure 21:" in out and (tmp_path / "fig21_map.png").stat().st_size > 5_000
