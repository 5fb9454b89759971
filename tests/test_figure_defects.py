"""The figure defects of issue 23 (item 5), each checked on the drawn figure: the roots'
axis of the bifurcation diagram (tick labels apart, mathtext), its legend naming the open
markers, Figure 14 (b)'s legend over empty space, and r.plot()'s u' panel as an envelope."""

import numpy as np
import pytest

import drillsim
from drillsim.figures.style import points_under

pytest.importorskip("matplotlib")


def _overlaps(boxes):
    return [(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:] if a.overlaps(b)]


@pytest.fixture(scope="module")
def diagram():
    """The diagram drawn from numbers of its shape (a real one takes minutes): axial real
    parts from -1 to 1, a torsional pair near 1e-5, one branch."""
    from drillsim.figures.orbits import diagram_figure

    values = np.linspace(0.5, 12.0, 24)
    p = drillsim.Params.preset("fig11")
    data = {"values": values, "threshold": 4.1, "omega_s": p.omega_s,
            "axial_real": np.linspace(1.0, -1.0, 24), "torsional_real": 1e-5 * np.cos(values),
            "reduced_max": values * 1.5, "reduced_min": 0 * values, "params": p.as_dict(),
            "branches": 1, "branch0_values": values[:10], "branch0_max": 2 * values[:10],
            "branch0_min": 0 * values[:10], "branch0_stable": np.ones(10, int),
            "branch0_special": ["fold@5.2"], "branch0_cycles": 1, "base": "fig11",
            "starts": ["sweep up", "sweep down", "paper", "nearly stopped"],
            "attractor_value": np.concatenate([values, values[:6]]),
            "attractor_kind": np.array(["period-1"] * 12 + ["equilibrium"] * 12
                                       + ["period-2"] * 6),
            "attractor_max": np.concatenate([2 * values, 1.2 * values[:6]]),
            "attractor_min": np.concatenate([0 * values, 0.4 * values[:6]])}
    for sweep in ("up", "down"):
        data[f"{sweep}_dtheta_max"] = 2 * values
        data[f"{sweep}_dtheta_min"] = 0 * values
        data[f"{sweep}_cycles"] = np.where(values < 6, 1, 0)
    fig = diagram_figure(data)
    fig.draw_without_rendering()
    return fig


def test_diagram_root_axis_tick_labels_do_not_overlap(diagram):
    bottom = diagram.axes[1]
    labels = [t for t in bottom.get_yticklabels() if t.get_text() and t.get_visible()]
    assert len(labels) >= 5
    assert _overlaps([t.get_window_extent() for t in labels]) == []
    assert all(t.get_text().startswith("$") for t in labels)        # 10^k in mathtext


def test_diagram_labels_are_mathtext_and_the_legend_names_every_marker(diagram):
    top, bottom = diagram.axes
    title = top.get_title()
    assert "$\\psi$" in title and "psi=" not in title and "omega0=" not in title
    assert "circles" not in title
    assert bottom.get_xlabel() == "$\\omega_o$" and "$" in bottom.get_ylabel()
    texts = [t.get_text() for t in top.get_legend().get_texts()]
    for kind in ("period-1", "period-2", "equilibrium"):
        assert any(kind in t for t in texts), (kind, texts)


def test_diagram_roots_legend_covers_no_data(diagram):
    bottom = diagram.axes[1]
    assert points_under(bottom, bottom.get_legend().get_window_extent()) == 0


def test_figure14b_legend_covers_no_data():
    from drillsim.figures.torsional import runs

    fig = runs.fig14(runs.fig14_data(quick=True))
    fig.draw_without_rendering()
    ax = fig.axes[2]                                # (b), the time series
    assert ax.get_title().startswith("(b)")
    assert points_under(ax, ax.get_legend().get_window_extent()) == 0


def test_run_plot_draws_fast_oscillations_as_an_envelope():
    from matplotlib.collections import PolyCollection
    from drillsim.plotting import ENVELOPE_BINS

    r = drillsim.simulate(drillsim.Params.preset("fig11"), 100.0)
    du, dphi, tau_n = r.plot().axes
    assert any(isinstance(c, PolyCollection) for c in du.collections)   # the range
    assert du.get_lines()[0].get_xydata().shape[0] == ENVELOPE_BINS      # the mean
    assert du.get_ylabel() == "$\\dot u$\n(range, mean)"
    # the slower series stay lines through every sample
    assert dphi.get_lines()[0].get_xydata().shape[0] == r.t.size
    assert not any(isinstance(c, PolyCollection) for c in dphi.collections)
