"""The tutorial notebook runs from top to bottom (CI executes it)."""

from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOK = Path(__file__).resolve().parents[1] / "examples" / "tutorial.ipynb"


def test_tutorial_notebook_executes():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # committed without outputs: the docs build and this test execute it
    assert not any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    client.execute()
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if "image/png" in o.get("data", {})]
    assert len(images) >= 8          # every plot rendered inline
    pages = [o["data"]["text/html"] for c in nb.cells if c.cell_type == "code"
             for o in c.get("outputs", []) if "text/html" in o.get("data", {})]
    # a result's table (SimulationResult._repr_html_), in field units for the rig's run
    assert sum("drillsim-result" in page for page in pages) >= 2
    assert any("in field units" in page for page in pages)
    # issue 23: the sweep and the limit cycle show their tables too, the sweep ran with its
    # progress bar and without a TqdmWarning
    assert any("<b>SweepResult</b>" in page for page in pages)
    assert any("<b>TorsionalStability</b>" in page for page in pages)
    streams = "".join(o.get("text", "") for c in nb.cells for o in c.get("outputs", [])
                      if o.get("output_type") == "stream")
    assert "TqdmWarning" not in streams
    errors = [o for c in nb.cells for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors
