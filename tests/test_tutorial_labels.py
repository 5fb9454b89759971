"""The tutorial's figures speak the paper's notation (issue 23, item 5): mathtext labels,
not ASCII names; the map cell draws the W0 / lam = 2 line its text promises, and the
sweep shows its progress."""

import json
import re
from pathlib import Path

NOTEBOOK = Path(__file__).resolve().parents[1] / "examples" / "tutorial.ipynb"
CODE = ["".join(c["source"]) for c in json.loads(NOTEBOOK.read_text())["cells"]
        if c["cell_type"] == "code"]


def _labels(code):
    """Every label string given to matplotlib in ``code``."""
    return re.findall(r"""(?:label|set_[xy]label|[xy]label)\(?=?\s*r?["']([^"']*)["']""", code)


def test_plot_labels_are_mathtext():
    labels = [text for code in CODE for text in _labels(code)]
    assert labels
    ascii_names = {"w1", "w2", "lam_n gb", "<g>", "omega0 + phi'", "omega_s", "G_a (5.6)"}
    assert not ascii_names & set(labels), labels
    for text in labels:
        if re.search(r"omega|lam|phi|psi|<g>", text):
            assert "$" in text, text


def test_the_map_cell_draws_the_bouncing_line_and_the_sweep_shows_progress():
    sweep = next(c for c in CODE if "drillsim.sweep(" in c)
    assert "progress=True" in sweep and "print(m.axial_regime)" not in sweep
    drawing = next(c for c in CODE if "m.plot()" in c)
    assert "2 * lam, lam" in drawing and r"\mathcal{W}_o / \lambda = 2" in drawing
