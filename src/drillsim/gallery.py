r"""``drillsim figures``: regenerate the gallery of figures as a page to navigate.

Each entry of :func:`drillsim.figures.gallery` is computed, drawn to ``DIR/<key>.png``
and described in ``DIR/index.html``: a summary table at the top (figure, what it shows,
verdict, run time, each row a link to its figure), a contents sidebar, then one card
per figure with the paper's caption, drillsim's parameters, the claims of its verdict
as a table (:class:`drillsim.claims.Verdict`), the figure (a click opens it full size)
and a link to the docs page of its section.  Entries that are not figures of the paper
have their own part of the summary table.  The data of every figure is kept in
``DIR/data/<key>.npz`` so a picture can be redrawn without recomputing
(``redraw=True``, ``drillsim figures --redraw``); the pictures are PNG, or SVG or PDF
(:data:`FORMATS`; a PDF comes with a PNG for the page).

The page is self-contained and reads offline: its mathematics (captions, claims) is
plain HTML made by :func:`drillsim.figures.notation.tex_to_html` (Unicode letters and
accents, ``<sub>``/``<sup>``), not MathJax or KaTeX, which would have to be fetched
from a content delivery network or shipped with drillsim (megabytes of scripts and
fonts for a few symbols per caption).

Examples
--------
>>> import tempfile
>>> from drillsim.gallery import build_gallery
>>> out = tempfile.mkdtemp()
>>> build_gallery(out, quick=True, only=[3], log=None)
0
>>> from pathlib import Path
>>> sorted(p.name for p in Path(out).iterdir())
['data', 'fig03.png', 'index.html']
"""

from __future__ import annotations

import html
import importlib.util
import json
import os
import sys
import time
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ._version import __version__

if TYPE_CHECKING:
    from collections.abc import Sequence
    from typing import TextIO
    from .claims import Verdict
    from .figures import GalleryEntry

__all__ = ["build_gallery", "save_data", "load_data", "docs_url", "docs_address", "page",
           "GalleryRow", "FORMATS"]

#: The picture formats of :func:`build_gallery`.
FORMATS = ("png", "svg", "pdf")


def save_data(path: str | os.PathLike, data: dict) -> None:
    """Save a figure's data dict (arrays, numbers, strings, nested lists) to ``path`` (.npz)."""
    arrays, scalars = {}, {}
    for key, value in data.items():
        if isinstance(value, np.ndarray):
            arrays[key] = value
        else:
            scalars[key] = value
    np.savez_compressed(path, __scalars__=np.array(json.dumps(scalars, default=_jsonable)),
                        **arrays)


def load_data(path: str | os.PathLike) -> dict:
    """Inverse of :func:`save_data`."""
    with np.load(path, allow_pickle=False) as f:
        data = {k: f[k] for k in f.files if k != "__scalars__"}
        data.update(json.loads(str(f["__scalars__"])))
    return data


def _jsonable(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot store {type(value).__name__} in a figure's data")


def docs_url() -> str | None:
    """Where the gallery's links to the docs point, or ``None`` (no links).

    The environment variable ``DRILLSIM_DOCS_URL`` (a site's address) if set; otherwise
    the docs built in the source checkout drillsim runs from
    (``docs/_build/html``, as ``python -m sphinx -b html docs docs/_build/html`` writes
    them), as a ``file:`` address, if they exist.
    """
    url = os.environ.get("DRILLSIM_DOCS_URL")
    if url:
        return url.rstrip("/")
    built = Path(__file__).resolve().parents[2] / "docs" / "_build" / "html"
    return built.as_uri() if (built / "index.html").exists() else None


def docs_address(docs: str | os.PathLike | None, out: str | os.PathLike) -> str | None:
    """The address of the docs for a gallery written into ``out``.

    ``None``: :func:`docs_url`; a URL (``https://...``, ``file:...``) as it is; ``""``: no
    links; otherwise the directory of a built site (with its ``index.html``), linked by
    a path relative to ``out``, so that the gallery and the site beside it can be moved
    or served together (a pip install has no site of its own: build it, or point to one).

    Raises
    ------
    ValueError
        If the directory holds no ``index.html``.
    """
    if docs is None:
        return docs_url()
    text = os.fspath(docs)
    if text == "" or "://" in text or text.startswith("file:"):
        return text.rstrip("/")
    site = Path(text)
    if not (site / "index.html").is_file():
        raise ValueError(f"docs = {text!r}: no index.html there; give the address of the "
                         "docs (https://...) or the directory of a built site")
    return Path(os.path.relpath(site.resolve(), Path(out).resolve())).as_posix()


#: The extra of ``pyproject.toml`` that installs an optional package (by import name).
EXTRAS = {"xarray": "xarray", "dask": "dask", "numba": "fast", "tqdm": "progress",
          "ipywidgets": "notebook"}


class GalleryRow:
    """One computed entry: the entry, its verdict (or the traceback) and its run time.

    ``skipped`` says why an entry was not made (an optional package missing), or is
    ``None``.
    """

    def __init__(self, entry: GalleryEntry, verdict: Verdict | None, error: str | None,
                 seconds: float, skipped: str | None = None) -> None:
        self.entry, self.verdict, self.error, self.seconds = entry, verdict, error, seconds
        self.skipped = skipped

    @property
    def status(self) -> str:
        """``"failed"``, ``"skipped"``, or how the entry stands: a figure of the paper
        ``"reproduced"`` or ``"differs"`` (its verdict); an entry beyond the paper, which
        has no paper to differ from, ``"checked"`` when the claims drillsim checks on it
        hold, ``"unconfirmed"`` when one does not, ``"shown"`` without claims."""
        if self.error is not None:
            return "failed"
        if self.skipped is not None:
            return "skipped"
        if self.verdict is None:
            return "shown"
        if self.entry.of_the_paper:
            return self.verdict.status
        return "checked" if all(c.holds for c in self.verdict.claims) else "unconfirmed"


def missing_packages(entry: GalleryEntry) -> str | None:
    """Why ``entry`` cannot be made here (its :attr:`~drillsim.figures.GalleryEntry.needs`
    not installed, with the extra to install), or ``None``."""
    missing = [name for name in entry.needs if importlib.util.find_spec(name) is None]
    if not missing:
        return None
    extras = ",".join(sorted({EXTRAS.get(name, name) for name in missing}))
    return (f"needs {', '.join(missing)}, an optional dependency: "
            f'pip install "drillsim[{extras}]" (or ".[{extras}]" in a source checkout)')


def build_gallery(out: str | os.PathLike, quick: bool = False,
                  only: Sequence[int | str] | None = None, log: TextIO | None = sys.stdout,
                  docs: str | None = None, fmt: str = "png", redraw: bool = False,
                  workers: int | None = None) -> int:
    """Compute, draw and describe the figures; returns the number that failed.

    Parameters
    ----------
    out : str or os.PathLike
        Directory to write into (created).
    quick : bool
        Coarse resolutions (each figure in well under a minute).
    only : iterable of int or str, optional
        Figure numbers of the paper, or keys of other entries, to make; all by default.
    log : io.TextIOBase or None
        Where progress lines go (``None``: nowhere), one per entry as it is done.
    docs : str, optional
        Address of the docs site for the links, as the links write it (a URL, or a
        path relative to ``out``: :func:`docs_address` makes one from a directory);
        ``""`` for none; default :func:`docs_url`.
    fmt : {"png", "svg", "pdf"}
        Format of the pictures (:data:`FORMATS`); a PDF is written beside a PNG, which
        the page shows.
    redraw : bool
        Draw from the data a previous build saved in ``out/data`` instead of computing
        it (the verdicts too are taken from that data); an entry without saved data
        fails, saying so.
    workers : int, optional
        Processes that compute the entries' data (default: every usable core,
        :func:`drillsim.sweeps.default_workers`; 1 computes in this process).  With more
        than one, the kernels are compiled (or loaded) first, one class of systems per
        process (a tiny run each), then each entry is computed in a worker whose own
        sweeps run in that process (``DRILLSIM_WORKERS=1``), and drawn here as it comes
        back.  The data, the pictures and the page are the same for every ``workers``;
        each entry's data is saved as soon as it is drawn, so an interrupted build
        keeps what it finished.

    Returns
    -------
    int
        The number of entries whose computation or drawing raised an exception (their
        cards show the traceback).
    """
    from . import _validation as V
    from .figures import gallery
    from .sweeps import default_workers

    fmt = V.choice("fmt", fmt, FORMATS)
    workers = default_workers() if workers is None else V.integer("workers", workers, ge=1)
    out = Path(out)
    (out / "data").mkdir(parents=True, exist_ok=True)
    entries = gallery()
    if only is not None:
        known = {e.key: e for e in entries}
        wanted = [f"fig{w:02d}" if isinstance(w, int) else str(w) for w in only]
        unknown = [w for w in wanted if w not in known]
        if unknown:
            raise ValueError(f"no figure {unknown} in the gallery; available: "
                             + ", ".join(str(e.number) if e.number else e.key for e in entries))
        entries = [e for e in entries if e.key in set(wanted)]
    rows, failed = {}, 0
    total = time.perf_counter()
    for entry in entries:
        skipped = missing_packages(entry)
        if skipped is not None:
            rows[entry.key] = GalleryRow(entry, None, None, 0.0, skipped)
            if log is not None:
                print(f"{_label(entry):>10s}: skipped ({skipped})", file=log, flush=True)
    todo = [e for e in entries if e.key not in rows]
    if redraw:
        computed = ((e, *_saved_data(out, e)) for e in todo)
    elif workers == 1 or len(todo) < 2:
        computed = ((e, *_entry_data(e, quick)) for e in todo)
    else:
        computed = _computed_in_workers(todo, quick, min(workers, len(todo)))
    for entry, data, error, seconds in computed:
        start = time.perf_counter()
        verdict = None
        if error is None:
            try:
                if not redraw:
                    save_data(out / "data" / f"{entry.key}.npz", data)
                fig = entry.draw(data)
                if fmt != "svg":            # the page shows a PNG beside a PDF
                    fig.savefig(out / f"{entry.key}.png", dpi=120)
                if fmt != "png":
                    fig.savefig(out / f"{entry.key}.{fmt}")
                if entry.verdict is not None:
                    verdict = entry.verdict(data)
            except Exception:
                error = traceback.format_exc()
        failed += error is not None
        row = GalleryRow(entry, verdict, error, seconds + time.perf_counter() - start)
        if log is not None:
            print(f"{_label(entry):>10s}: {row.status:10s} {row.seconds:6.1f} s", file=log,
                  flush=True)
        rows[entry.key] = row
    index = out / "index.html"
    index.write_text(page([rows[e.key] for e in entries], quick, time.perf_counter() - total,
                          docs if docs is not None else docs_url(), fmt=fmt),
                     encoding="utf-8")
    if log is not None:
        print(f"wrote {index.resolve()}", file=log)
    return failed


def _entry_data(entry: GalleryEntry, quick: bool) -> tuple:
    """``(data, traceback or None, seconds)`` of ``entry``."""
    start = time.perf_counter()
    try:
        return entry.data(quick=quick), None, time.perf_counter() - start
    except Exception:
        return None, traceback.format_exc(), time.perf_counter() - start


def _entry_data_in_worker(key: str, quick: bool) -> tuple:
    """:func:`_entry_data` of the entry ``key`` of :func:`drillsim.figures.gallery`, in a
    worker process (which has the gallery's entries, not those added at run time)."""
    from .figures import gallery

    entries = [e for e in gallery() if e.key == key]
    if not entries:
        return (None, f"LookupError: no entry {key!r} in a worker's drillsim.figures.gallery(): "
                "an entry added at run time is computed with workers=1 only", 0.0)
    return _entry_data(entries[0], quick)


def _saved_data(out: Path, entry: GalleryEntry) -> tuple:
    """``(data, traceback or None, seconds)`` read from a previous build (``redraw``)."""
    saved = out / "data" / f"{entry.key}.npz"
    start = time.perf_counter()
    try:
        if not saved.exists():
            raise FileNotFoundError(f"--redraw: no saved data {saved}; build the gallery "
                                    "once without --redraw")
        return load_data(saved), None, time.perf_counter() - start
    except Exception:
        return None, traceback.format_exc(), time.perf_counter() - start


def _warm_up(kernel: str) -> float:
    """Compile (or load from numba's cache) one class of kernels by a tiny run; seconds taken.

    ``kernel`` is ``"paper"`` (the paper's four systems) or ``"top_drive"``
    (:data:`drillsim.kernel.layout.PARAMETER_CLASSES`).
    """
    from .control import TopDrive
    from .model import simulate
    from .params import Params

    start = time.perf_counter()
    drive = TopDrive.pi(1.0, 10.0, 10.0) if kernel == "top_drive" else None
    simulate(Params.preset("fig11"), revolutions=0.01, dt=1e-3, record_every=0,
             top_drive=drive)
    return time.perf_counter() - start


#: The classes of kernels ``_warm_up`` compiles before a parallel build, one per worker.
WARM_UPS = ("paper", "top_drive")


def _one_core_each() -> None:
    """A gallery worker's set-up: its entries' sweeps and tolerance companions run in the
    worker itself (``DRILLSIM_WORKERS=1``, :mod:`drillsim._cores`), its BLAS on one thread."""
    from ._blas import one_thread_from_now
    from ._cores import ENVIRONMENT_VARIABLE

    os.environ[ENVIRONMENT_VARIABLE] = "1"
    one_thread_from_now()


def _computed_in_workers(entries, quick, workers):
    """Yield ``(entry, data, traceback or None, seconds)`` as ``workers`` processes finish.

    The kernels are warmed first, each class in its own process at the same time (two
    processes compiling one kernel would both compile it), then every entry is submitted,
    the longest first (the orbit diagrams), so the last to finish is a short one.
    """
    import concurrent.futures as cf
    import multiprocessing

    by_cost = sorted(entries, key=lambda e: -e.seconds)
    pool = cf.ProcessPoolExecutor(max_workers=workers, initializer=_one_core_each,
                                  mp_context=multiprocessing.get_context("spawn"))
    try:
        cf.wait([pool.submit(_warm_up, kernel) for kernel in WARM_UPS[:workers]])
        futures = {pool.submit(_entry_data_in_worker, e.key, quick): e for e in by_cost}
        for future in cf.as_completed(futures):
            try:
                result = future.result()
            except Exception:       # the worker itself died (a BrokenProcessPool)
                result = (None, traceback.format_exc(), 0.0)
            yield (futures[future], *result)
    finally:
        pool.shutdown(wait=False, cancel_futures=True)


def _label(entry: GalleryEntry) -> str:
    """The entry in a progress line: ``Figure 8``, or the key of an entry beyond the paper."""
    return entry.title if entry.of_the_paper else entry.key


# ----------------------------------------------------------------------------- the page

_CSS = """
:root{--side:15rem;--ok:#1a7f37;--no:#b35900;--bad:#c00;--line:#d0d7de}
*{box-sizing:border-box}
body{margin:0;font:15px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#1f2328}
nav{position:fixed;top:0;left:0;bottom:0;width:var(--side);overflow-y:auto;
  padding:1rem .8rem;background:#f6f8fa;border-right:1px solid var(--line);font-size:13px}
nav h2{font-size:13px;margin:1rem 0 .3rem;text-transform:uppercase;color:#57606a}
nav a{display:block;padding:.1rem .3rem;color:#0969da;text-decoration:none;border-radius:4px}
nav a:hover{background:#eaeef2}
main{margin-left:var(--side);padding:1rem 2rem 4rem;max-width:78rem}
h1{font-size:1.6rem;margin:.5rem 0}
table{border-collapse:collapse;margin:.5rem 0 1rem}
th,td{border:1px solid var(--line);padding:.25rem .5rem;text-align:left;vertical-align:top}
th{background:#f6f8fa}
table.summary td:nth-child(4){text-align:right;white-space:nowrap}
table.claims{font-size:13.5px;width:100%}
.reproduced,.pass,.checked{color:var(--ok);font-weight:600}
.differs,.differ,.unconfirmed{color:var(--no);font-weight:600}
.shown{color:#0969da;font-weight:600}
.failed{color:var(--bad);font-weight:600}
.skipped{color:#666;font-weight:600}
.card{border-top:2px solid #444;padding:1rem 0 .5rem;scroll-margin-top:.5rem}
.card h2{margin:.2rem 0 .5rem;font-size:1.3rem}
.card h2 .badge{font-size:.9rem;margin-left:.6rem}
figure{margin:.5rem 0}
figure img{max-width:100%;height:auto;border:1px solid var(--line);cursor:zoom-in}
figcaption{font-size:12px;color:#57606a}
.math{font-family:"STIX Two Math","Cambria Math","Latin Modern Math","DejaVu Serif",serif;
  white-space:nowrap}
sub,sup{font-size:75%;line-height:0}
pre{white-space:pre-wrap;font-size:12px;background:#fff5f5;padding:.5rem}
.meta{color:#57606a;font-size:13px}
"""


def _math(text):
    from .drawing.notation import tex_to_html

    return tex_to_html(text)


def _docs_link(entry, docs, text=None):
    if docs is None or not entry.docs:
        return ""
    href = html.escape(f"{docs}/{entry.docs}.html#{entry.key}")
    return f"<a href='{href}'>{html.escape(text or 'docs: ' + entry.docs)}</a>"


def _badge(status):
    return f"<span class='badge {status}'>{status}</span>"


def _summary_table(rows, docs):
    out = ["<table class='summary'><tr><th>figure</th><th>what it shows</th><th>verdict</th>"
           "<th>time</th></tr>"]
    for r in rows:
        claims = ""
        if r.verdict is not None:
            held = sum(c.holds for c in r.verdict.claims)
            claims = f" <span class='meta'>({held}/{len(r.verdict.claims)} claims)</span>"
        out.append(f"<tr><td><a href='#{r.entry.key}'>{html.escape(r.entry.title)}</a></td>"
                   f"<td>{_math(r.entry.shows)}</td><td>{_badge(r.status)}{claims}</td>"
                   f"<td>{r.seconds:.1f} s</td></tr>")
    out.append("</table>")
    return "\n".join(out)


def _claims_table(verdict):
    out = ["<table class='claims'><tr><th>claim</th><th>the paper</th><th>drillsim</th>"
           "<th>tolerance</th><th></th></tr>"]
    for c in verdict.claims:
        out.append(f"<tr id='{html.escape(c.name)}'><td>{_math(c.quantity)}</td>"
                   f"<td>{_math(c.paper)}</td><td>{_math(c.measured)}</td>"
                   f"<td>{_math(c.tolerance)}</td><td class='{c.status}'>{c.status}</td></tr>")
    out.append("</table>")
    return "\n".join(out)


def _card(r, docs, fmt="png"):
    e = r.entry
    from .drawing.notation import strip_math

    parts = [f"<section class='card' id='{e.key}'>",
             f"<h2>{html.escape(e.title)}{_badge(r.status)}</h2>",
             f"<p><b>{'The paper' if e.of_the_paper else 'What it is'}.</b> "
             f"{_math(e.caption)}</p>",
             f"<p><b>Parameters.</b> {_math(e.parameters)}</p>"]
    if r.verdict is not None:
        parts += [_claims_table(r.verdict)]
        if r.verdict.notes:
            parts.append(f"<p>{_math(r.verdict.notes)}</p>")
    if r.error is not None:
        parts.append(f"<pre>{html.escape(r.error)}</pre>")
    elif r.skipped is not None:
        parts.append(f"<p class='skipped'><b>Not made here.</b> {html.escape(r.skipped)}</p>")
    else:
        alt = html.escape(f"{e.title}: {strip_math(e.shows)}")
        picture = f"{e.key}.{'svg' if fmt == 'svg' else 'png'}"
        vector = (f" <a href='{e.key}.pdf'>{e.key}.pdf</a> (vector)." if fmt == "pdf" else "")
        parts.append(f"<figure><a href='{picture}' title='open full size'>"
                     f"<img src='{picture}' alt='{alt}' loading='lazy'></a>"
                     f"<figcaption>Click to open full size.{vector}</figcaption></figure>")
    link = _docs_link(e, docs, "the docs page of this section")
    parts.append(f"<p class='meta'>{r.seconds:.1f} s; data: <a href='data/{e.key}.npz'>"
                 f"data/{e.key}.npz</a>" + (f"; {link}" if link else "") + "</p></section>")
    return "\n".join(parts)


def page(rows: Sequence[GalleryRow], quick: bool, seconds: float, docs: str | None = None,
         fmt: str = "png") -> str:
    """The gallery's HTML for the computed ``rows`` (:class:`GalleryRow`), their pictures
    in the format ``fmt`` (:data:`FORMATS`)."""
    paper = [r for r in rows if r.entry.of_the_paper]
    beyond = [r for r in rows if not r.entry.of_the_paper]
    counts = {s: sum(r.status == s for r in paper) for s in ("reproduced", "differs", "failed")}
    sections = {}
    for r in paper:
        sections.setdefault(r.entry.docs, []).append(r)
    nav = ["<nav><b>drillsim gallery</b>", "<a href='#summary'>Summary</a>"]
    for name, group in sections.items():
        nav.append(f"<h2>{html.escape(name)}</h2>")
        nav += [f"<a href='#{r.entry.key}'>{html.escape(r.entry.title)} "
                f"<span class='{r.status}'>{'✓' if r.status == 'reproduced' else '≠'}</span></a>"
                for r in group]
    if beyond:
        nav.append("<h2>beyond the paper</h2>")
        nav += [f"<a href='#{r.entry.key}'>{html.escape(r.entry.title)}</a>" for r in beyond]
    nav.append("</nav>")
    docs_note = (f"<a href='{html.escape(docs)}/index.html'>the documentation</a>" if docs
                 else "the documentation (build it with <code>python -m sphinx -b html docs "
                      "docs/_build/html</code> to link it from here)")
    body = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'>",
        "<meta name='viewport' content='width=device-width, initial-scale=1'>",
        "<title>drillsim: the figures of Germay et al. (2009)</title>",
        f"<style>{_CSS}</style></head><body>", "\n".join(nav), "<main>",
        "<h1>drillsim reproduces <i>Nonlinear Drillstring Dynamics Analysis</i></h1>",
        f"<p class='meta'>Germay, van de Wouw, Nijmeijer, Sepulchre, SIAM J. Appl. Dyn. Syst. "
        f"8(2), 2009. drillsim {html.escape(__version__)}; {'quick' if quick else 'full'} "
        f"resolution; {len(rows)} figures in {seconds:.0f} s. See also {docs_note}.</p>",
        f"<h2 id='summary'>Summary: {counts['reproduced']} reproduced, {counts['differs']} "
        f"differ" + (f", {counts['failed']} failed" if counts["failed"] else "") + "</h2>",
        "<p class='meta'>A figure is <span class='reproduced'>reproduced</span> when every claim "
        "of its verdict holds within its tolerance, and <span class='differs'>differs</span> "
        "when one does not; each card lists the claims.</p>",
        _summary_table(paper, docs),
    ]
    if beyond:
        body += ["<h2 id='beyond'>Beyond the paper</h2>",
                 "<p class='meta'>An entry beyond the paper has no paper to differ from: it is "
                 "<span class='checked'>checked</span> when the claims drillsim checks on it "
                 "(against the paper's analytical lines or another model) hold, "
                 "<span class='unconfirmed'>unconfirmed</span> when one does not, and "
                 "<span class='shown'>shown</span> when it has none.</p>",
                 _summary_table(beyond, docs)]
    body += [_card(r, docs, fmt) for r in rows]
    body.append("</main></body></html>")
    return "\n".join(body)
