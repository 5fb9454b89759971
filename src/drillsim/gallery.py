"""``drillsim figures``: regenerate the paper's figures and an HTML gallery.

Each figure of :func:`drillsim.figures.gallery` is computed, drawn to
``DIR/figNN.png`` and described in ``DIR/index.html`` beside the paper's
caption, with drillsim's verdict (reproduced / differs, and how), the
parameters and the run time.  The data of every figure is kept in
``DIR/data/figNN.npz`` so a picture can be redrawn without recomputing.
"""

from __future__ import annotations

import html
import json
import sys
import time
import traceback
from pathlib import Path

import numpy as np

__all__ = ["build_gallery", "save_data", "load_data"]


def save_data(path, data):
    """Save a figure's data dict (arrays, numbers, strings, nested lists) to ``path`` (.npz)."""
    arrays, scalars = {}, {}
    for key, value in data.items():
        if isinstance(value, np.ndarray):
            arrays[key] = value
        else:
            scalars[key] = value
    np.savez_compressed(path, __scalars__=np.array(json.dumps(scalars, default=_jsonable)),
                        **arrays)


def load_data(path):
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


def build_gallery(out, quick=False, only=None, log=sys.stdout):
    """Compute, draw and describe the figures; returns the number that failed.

    Parameters
    ----------
    out : path
        Directory to write into (created).
    quick : bool
        Coarse resolutions (each figure in well under a minute).
    only : iterable of int, optional
        Figure numbers to make; all registered figures by default.
    log : file
        Where progress lines go.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figures import gallery

    out = Path(out)
    (out / "data").mkdir(parents=True, exist_ok=True)
    entries = gallery()
    if only is not None:
        wanted = set(only)
        known = {e.number for e in entries}
        unknown = sorted(wanted - known)
        if unknown:
            raise ValueError(f"no figure {unknown} in the gallery; available: "
                             f"{', '.join(str(n) for n in sorted(known))}")
        entries = [e for e in entries if e.number in wanted]
    rows, failed = [], 0
    total = time.perf_counter()
    for entry in entries:
        name = f"fig{entry.number:02d}"
        start = time.perf_counter()
        try:
            data = entry.data(quick=quick)
            save_data(out / "data" / f"{name}.npz", data)
            fig = entry.draw(data)
            fig.savefig(out / f"{name}.png", dpi=110)
            plt.close(fig)
            status, text = entry.verdict(data)
        except Exception:
            failed += 1
            status, text = "failed", traceback.format_exc()
        seconds = time.perf_counter() - start
        print(f"figure {entry.number:2d}: {status:10s} {seconds:6.1f} s", file=log, flush=True)
        rows.append((entry, name, status, text, seconds))
    index = out / "index.html"
    index.write_text(_html(rows, quick, time.perf_counter() - total))
    print(f"wrote {index.resolve()}", file=log)
    return failed


def _html(rows, quick, seconds):
    from . import __version__

    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        "<title>drillsim: the figures of Germay et al. (2009)</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
        "figure{margin:0}img{max-width:100%;border:1px solid #ccc}"
        ".card{border-top:2px solid #444;padding:1em 0}.reproduced{color:#060}"
        ".differs{color:#a50}.failed{color:#b00}pre{white-space:pre-wrap;font-size:90%}"
        "</style></head><body>",
        "<h1>drillsim reproduces <i>Nonlinear Drillstring Dynamics Analysis</i></h1>",
        f"<p>Germay, van de Wouw, Nijmeijer, Sepulchre, SIAM J. Appl. Dyn. Syst. 8(2), 2009. "
        f"drillsim {html.escape(__version__)}; {'quick' if quick else 'full'} resolution; "
        f"{len(rows)} figures in {seconds:.0f} s.</p>",
    ]
    for entry, name, status, text, secs in rows:
        parts += [
            f"<div class='card' id='{name}'><h2>Figure {entry.number}</h2>",
            f"<p><b>Paper's caption.</b> {html.escape(entry.caption)}</p>",
            f"<p><b>Parameters.</b> {html.escape(entry.parameters)}</p>",
            f"<p class='{status}'><b>Verdict: {status}.</b></p><pre>{html.escape(text)}</pre>",
            f"<figure><img src='{name}.png' alt='Figure {entry.number}'></figure>"
            if status != "failed" else "",
            f"<p><small>{secs:.1f} s; data: data/{name}.npz</small></p></div>",
        ]
    parts.append("</body></html>")
    return "\n".join(parts)
