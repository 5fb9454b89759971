"""Progress in physical units and in Jupyter (issue 23, item 2): a run's bar counts tau
(or revolutions), a sweep's counts cells, a notebook without ipywidgets gets tqdm's text
bar without a TqdmWarning, and the extras that install the bar are the ones named."""

import re
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import drillsim
from drillsim import _progress

try:
    import tomllib
except ImportError:      # Python 3.10
    import tomli as tomllib

P = drillsim.Params.preset("fig11")
EXTRAS = tomllib.loads((Path(__file__).resolve().parents[1] / "pyproject.toml")
                       .read_text())["project"]["optional-dependencies"]

pytest.importorskip("tqdm")


def test_a_run_counts_tau(capsys):
    drillsim.simulate(P, 20.0, progress=True)
    err = capsys.readouterr().err
    assert re.search(r"\d+\.\d/20\.0 tau", err), err
    assert "‰" not in err and "tau/s" in err


def test_a_run_to_a_number_of_revolutions_counts_revolutions(capsys):
    drillsim.simulate(P, revolutions=3, progress=True)
    err = capsys.readouterr().err
    assert re.search(r"\d+\.\d/3\.0 rev", err), err


def test_a_sweep_counts_cells(capsys):
    drillsim.sweep(P, W0=[3.0, 4.0], lam=[2.3], revolutions=3, progress=True,
                   executor=drillsim.sweeps.SerialExecutor())
    err = capsys.readouterr().err
    assert re.search(r"2/2 cells", err), err


def test_outside_jupyter_the_text_bar():
    from tqdm.std import tqdm

    assert not _progress.in_notebook()
    bar = _progress.progress_bar(5, unit="cells", desc="t", file=sys.stderr)
    assert type(bar) is tqdm
    bar.close()


def test_jupyter_without_ipywidgets_gets_the_text_bar_without_a_warning(monkeypatch):
    from tqdm import TqdmWarning
    from tqdm.std import tqdm

    monkeypatch.setattr(_progress, "in_notebook", lambda: True)
    monkeypatch.setitem(sys.modules, "ipywidgets", None)      # as if not installed
    with warnings.catch_warnings():
        warnings.simplefilter("error", TqdmWarning)
        bar = _progress.progress_bar(5, unit="tau", desc="t", file=sys.stderr)
    assert type(bar) is tqdm
    bar.close()


def test_jupyter_with_ipywidgets_gets_the_widget(monkeypatch):
    pytest.importorskip("ipywidgets")
    from tqdm import TqdmWarning
    from tqdm.notebook import tqdm

    monkeypatch.setattr(_progress, "in_notebook", lambda: True)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TqdmWarning)
        bar = _progress.progress_bar(5, unit="cells", desc="t")
    assert isinstance(bar, tqdm)
    bar.close()


#: The distribution that provides each import name of gallery.EXTRAS.
DISTRIBUTION = {"xarray": "xarray", "dask": "distributed", "numba": "numba", "tqdm": "tqdm",
                "ipywidgets": "ipywidgets"}


def test_gallery_names_the_extras_that_install_each_package():
    from drillsim.gallery import EXTRAS as named

    assert named["tqdm"] == "progress" and named["ipywidgets"] == "notebook"
    for module, extra in named.items():
        packages = [re.split(r"[<>=; \[]", r, maxsplit=1)[0] for r in EXTRAS[extra]]
        assert DISTRIBUTION[module] in packages, (module, extra)


def test_the_notebook_extra_and_floors_for_every_extra():
    assert {"tqdm", "ipywidgets"} <= {re.split(r"[<>=]", r)[0] for r in EXTRAS["notebook"]}
    for extra in ("fast", "progress", "notebook", "dask", "xarray"):
        for requirement in EXTRAS[extra]:
            assert ">=" in requirement, f"{extra}: {requirement} has no floor"


def test_the_extras_table_of_the_docs_matches_pyproject():
    """docs/getting-started.md lists each runtime extra with the floors pyproject declares."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "getting-started.md").read_text()
    for extra in ("fast", "progress", "notebook", "xarray", "dask"):
        row = next(line for line in text.splitlines() if line.startswith(f"| `{extra}` |"))
        for requirement in EXTRAS[extra]:
            name, floor = re.split(r"\s*>=\s*", requirement)
            assert f"{name} >= {floor}" in row, (extra, requirement, row)
