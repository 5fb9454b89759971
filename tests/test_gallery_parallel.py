"""A gallery built by several processes (drillsim.gallery.build_gallery(workers=N)) and the
cap on the cores drillsim uses (DRILLSIM_WORKERS, drillsim._cores)."""

import re

import numpy as np
import pytest

from drillsim._cores import ENVIRONMENT_VARIABLE, usable_cores
from drillsim.gallery import build_gallery, load_data
from drillsim.sweeps import default_workers

ENTRIES = [3, 8, 11, "top-drive-fig11"]


def _cards(index):
    """The page's summary rows: (key, status), in the page's order."""
    text = index.read_text(encoding="utf-8")
    return re.findall(r"<tr><td><a href='#([a-z0-9-]+)'>.*?</td><td>.*?</td><td><span "
                      r"class='badge ([a-z]+)'>", text)


def test_two_workers_build_the_same_gallery_as_one(tmp_path):
    """The data of every entry, the pictures and the page's rows do not depend on the
    number of processes; entries come back in completion order but the page keeps the
    gallery's."""
    one, two = tmp_path / "one", tmp_path / "two"
    assert build_gallery(one, quick=True, only=ENTRIES, log=None, docs="", workers=1) == 0
    lines = []

    class Log:
        def write(self, text):
            lines.append(text)

        def flush(self):
            pass

    assert build_gallery(two, quick=True, only=ENTRIES, log=Log(), docs="", workers=2) == 0
    keys = ["fig03", "fig08", "fig11", "top-drive-fig11"]
    for key in keys:
        a, b = load_data(one / "data" / f"{key}.npz"), load_data(two / "data" / f"{key}.npz")
        assert a.keys() == b.keys()
        for name in a:
            if isinstance(a[name], np.ndarray):
                np.testing.assert_array_equal(a[name], b[name], err_msg=f"{key}: {name}")
            else:
                assert a[name] == b[name], f"{key}: {name}"
        assert (two / f"{key}.png").stat().st_size > 5_000
    rows_one, rows_two = _cards(one / "index.html"), _cards(two / "index.html")
    assert [k for k, _ in rows_one] == keys and rows_two == rows_one
    assert sum("top-drive-fig11" in line for line in lines) == 1


def test_workers_is_checked_before_any_work(tmp_path):
    with pytest.raises(ValueError, match="workers"):
        build_gallery(tmp_path / "g", quick=True, only=[3], log=None, workers=0)
    assert not (tmp_path / "g").exists()


def test_drillsim_workers_caps_the_cores(monkeypatch):
    monkeypatch.delenv(ENVIRONMENT_VARIABLE, raising=False)
    cores = usable_cores()
    monkeypatch.setenv(ENVIRONMENT_VARIABLE, "1")
    assert usable_cores() == default_workers() == 1
    monkeypatch.setenv(ENVIRONMENT_VARIABLE, str(cores + 5))
    assert usable_cores() == cores
    for bad in ("0", "two", "-1", "1.5"):
        monkeypatch.setenv(ENVIRONMENT_VARIABLE, bad)
        with pytest.raises(ValueError, match=f"{ENVIRONMENT_VARIABLE} = '{re.escape(bad)}'"):
            usable_cores()


def test_an_entry_added_at_run_time_fails_clearly_in_a_worker(tmp_path, monkeypatch):
    """A worker process has the gallery's own entries; one added by the caller is reported
    failed with why (workers=1 computes it), not lost or hung."""
    from matplotlib.figure import Figure

    from drillsim import figures

    def entry(key):
        return figures.GalleryEntry.beyond(
            key, key, shows="a test entry", caption="none",
            data=lambda quick=False: {"x": np.arange(3.0)},
            draw=lambda data: Figure(figsize=(1, 1)), parameters="none", docs="maps")

    added = [entry("test-one"), entry("test-two")]
    monkeypatch.setattr(figures, "gallery", lambda: added)
    assert build_gallery(tmp_path / "two", only=["test-one", "test-two"], log=None, docs="",
                         workers=2) == 2
    assert "computed with workers=1 only" in (tmp_path / "two" / "index.html").read_text()
    assert build_gallery(tmp_path / "one", only=["test-one", "test-two"], log=None, docs="",
                         workers=1) == 0


def test_a_bad_drillsim_workers_stops_a_sweep_before_its_store(tmp_path, monkeypatch):
    import drillsim

    monkeypatch.setenv(ENVIRONMENT_VARIABLE, "0")
    with pytest.raises(ValueError, match=ENVIRONMENT_VARIABLE):
        drillsim.sweep(drillsim.Params.preset("fig11"), omega0=[3.0, 4.0], revolutions=5,
                       progress=False, store=tmp_path / "store")
    assert not (tmp_path / "store").exists()
