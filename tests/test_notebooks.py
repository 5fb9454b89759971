"""The notebooks run from top to bottom (CI executes them): the tutorial and its sequel."""

from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
NOTEBOOK = EXAMPLES / "tutorial.ipynb"
SEQUEL = EXAMPLES / "beyond_the_paper.ipynb"


def _executed(path):
    """The notebook at ``path`` executed: ``(cells, images, html pages, streams)``."""
    nb = nbformat.read(path, as_version=4)
    # committed without outputs: the docs build and this test execute it
    assert not any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    pages = [o["data"]["text/html"] for o in outputs if "text/html" in o.get("data", {})]
    streams = "".join(o.get("text", "") for o in outputs if o.get("output_type") == "stream")
    return nb, images, pages, streams


def test_tutorial_notebook_executes():
    nb, images, pages, streams = _executed(NOTEBOOK)
    assert len(images) >= 8          # every plot rendered inline
    # a result's table (SimulationResult._repr_html_), in field units for the rig's run
    assert sum("drillsim-result" in page for page in pages) >= 2
    assert any("in field units" in page for page in pages)
    # issue 23: the sweep and the limit cycle show their tables too, the sweep ran with its
    # progress bar and without a TqdmWarning
    assert any("<b>SweepResult</b>" in page for page in pages)
    assert any("<b>TorsionalStability</b>" in page for page in pages)
    assert "TqdmWarning" not in streams


def test_the_sequel_executes_and_shows_what_its_text_says():
    nb, images, pages, streams = _executed(SEQUEL)
    assert len(images) >= 5          # one figure per section
    # 1. the soft-torque drive ends Figure 11's stick-slip, the stiff one does not
    assert "soft torque  stick fraction 0.000" in streams
    assert "stiff drive  stick fraction 0.0" in streams
    # 2. Well B: the lumped period, the continuum's first mode, the two cycles (docs/string.md)
    assert "lumped 2 pi sqrt(I/C): 4.2069 s" in streams and "[5.1925 1.4603 0.7963]" in streams
    assert "lumped    stick-slip cycle 4.21 s" in streams
    assert "resolved  stick-slip cycle 5.19 s" in streams
    # ... and the rig's drive and its soft-torque tuning on the resolved string: the tuning
    # cures the stick-slip there too (docs/string.md, "A top drive on the string")
    sticking = [float(streams.split(f"{name} stick fraction ")[1].split(",")[0])
                for name in ("stiff drive       ", "the rig's PI      ", "soft-torque tuning")]
    assert sticking[0] > sticking[1] > 0 and sticking[2] == 0
    # 3. the period-1 orbit of docs/orbits.md, and the coexistence at omega0 = 1
    assert "period 6.3583527253, largest multipliers [0.48541 0.13411]" in streams
    assert "oscillation  reached from paper" in streams
    assert "period-2     reached from stopped" in streams
    # 4. the boundary's brackets within the 1e-4 its text states
    widths = float(streams.split("bracket widths:")[1].split()[0])
    assert 0 < widths <= 1e-4
    # every markdown link of the sequel is to a docs page that exists
    docs = EXAMPLES.parent / "docs"
    import re
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for target in re.findall(r"\]\(([\w.-]+\.(?:md|ipynb))\)", cell.source):
                assert (docs / target).exists(), target
