"""The gallery's verdicts that fit the entry, its picture formats and its redraw from the
saved data (issue 23, item 4)."""

import numpy as np
import pytest

from drillsim import gallery as G
from drillsim.claims import Claim, Verdict
from drillsim.figures import GalleryEntry

KW = dict(shows="s", caption="c", parameters="p", docs="maps")
HOLDS = Verdict([Claim("a", "x", "1", "1", "0", True)])
FAILS = Verdict([Claim("a", "x", "1", "2", "0", False)])


def _beyond(verdict):
    return G.GalleryRow(GalleryEntry.beyond("extra", "Extra", data=None, draw=None, **KW),
                        verdict, None, 1.0)


def test_an_entry_beyond_the_paper_never_differs():
    assert _beyond(None).status == "shown"
    assert _beyond(HOLDS).status == "checked"
    assert _beyond(FAILS).status == "unconfirmed"
    paper = GalleryEntry.paper(6, data=None, draw=None, verdict=None, **KW)
    assert G.GalleryRow(paper, FAILS, None, 1.0).status == "differs"
    text = G.page([_beyond(FAILS)], quick=True, seconds=1.0)
    assert "unconfirmed" in text and "differs</span>" not in text.split("id='beyond'")[1]


@pytest.fixture
def one_entry(monkeypatch):
    """A gallery of one cheap entry, counting how often its data is computed."""
    calls = []

    def data(quick=False):
        calls.append(quick)
        return {"x": np.linspace(0.0, 1.0, 5), "label": "ok"}

    def draw(d):
        from matplotlib.figure import Figure

        fig = Figure(figsize=(2, 2))
        fig.subplots().plot(d["x"], d["x"] ** 2, label=d["label"])
        return fig

    entry = GalleryEntry.beyond("cheap", "Cheap", data=data, draw=draw, **KW)
    monkeypatch.setattr("drillsim.figures.gallery", lambda: [entry])
    return calls


@pytest.mark.parametrize("fmt, files", [("png", {"cheap.png"}), ("svg", {"cheap.svg"}),
                                        ("pdf", {"cheap.png", "cheap.pdf"})])
def test_formats(one_entry, tmp_path, fmt, files):
    assert G.build_gallery(tmp_path, log=None, fmt=fmt, docs="") == 0
    pictures = {p.name for p in tmp_path.iterdir() if p.suffix in (".png", ".svg", ".pdf")}
    assert pictures == files
    text = (tmp_path / "index.html").read_text()
    assert f"<img src='cheap.{'svg' if fmt == 'svg' else 'png'}'" in text
    assert ("cheap.pdf" in text) == (fmt == "pdf")


def test_bad_format_is_refused(one_entry, tmp_path):
    with pytest.raises(ValueError, match="fmt"):
        G.build_gallery(tmp_path, log=None, fmt="jpeg")


def test_redraw_uses_the_saved_data(one_entry, tmp_path):
    assert G.build_gallery(tmp_path, log=None, docs="") == 0
    assert one_entry == [False]
    (tmp_path / "cheap.png").unlink()
    assert G.build_gallery(tmp_path, log=None, docs="", redraw=True, fmt="svg") == 0
    assert one_entry == [False]                          # not computed again
    assert (tmp_path / "cheap.svg").exists()


def test_redraw_without_saved_data_fails_saying_so(one_entry, tmp_path):
    assert G.build_gallery(tmp_path, log=None, docs="", redraw=True) == 1
    assert "build the gallery once without --redraw" in (tmp_path / "index.html").read_text()


def test_the_command_line_options(one_entry, tmp_path, capsys):
    from drillsim.cli import main

    assert main(["figures", "--out", str(tmp_path), "--format", "svg"]) == 0
    assert main(["figures", "--out", str(tmp_path), "--redraw", "--format", "pdf"]) == 0
    assert {"cheap.svg", "cheap.pdf", "cheap.png"} <= {p.name for p in tmp_path.iterdir()}
    assert one_entry == [False]
    capsys.readouterr()


def test_docs_beside_the_gallery_are_linked_relatively(one_entry, tmp_path, capsys):
    site = tmp_path / "site"
    site.mkdir()
    (site / "index.html").write_text("<html></html>")
    out = tmp_path / "gallery"
    assert G.docs_address(site, out) == "../site"
    from drillsim.cli import main

    assert main(["figures", "--out", str(out), "--docs", str(site)]) == 0
    text = (out / "index.html").read_text()
    assert "href='../site/maps.html#cheap'" in text and "href='../site/index.html'" in text


def test_docs_address():
    assert G.docs_address("https://example.org/docs/", "out") == "https://example.org/docs"
    assert G.docs_address("", "out") == ""
    with pytest.raises(ValueError, match="no index.html"):
        G.docs_address("/nonexistent/site", "out")


def test_the_command_line_refuses_a_docs_directory_without_a_site(one_entry, tmp_path, capsys):
    from drillsim.cli import main

    assert main(["figures", "--out", str(tmp_path / "g"), "--docs", str(tmp_path)]) == 2
    assert "no index.html" in capsys.readouterr().err
    assert one_entry == []                                # refused before computing
