"""The paper's figures, one small unit each: computation separated from drawing.

Every figure module (``axial``, ``torsional``, ``maps``, ``antiresonance``)
exposes, per figure N of the paper,

* ``figN_data(quick=False) -> dict``: the computation (numbers only, testable);
* ``figN(data=None, quick=False) -> matplotlib.figure.Figure``: the drawing
  (computes the data when not given);

and a module-level list ``GALLERY`` of :class:`GalleryEntry`, which the
``drillsim figures`` command collects.  matplotlib is imported only inside the
drawing functions.
"""

from __future__ import annotations

import dataclasses
import importlib
from typing import Callable

__all__ = ["GalleryEntry", "gallery", "entry", "run_example"]

MODULES = ("axial", "torsional", "maps", "antiresonance")


@dataclasses.dataclass(frozen=True)
class GalleryEntry:
    """One figure of the paper as drillsim regenerates it.

    Attributes
    ----------
    number : int
        The paper's figure number.
    caption : str
        The paper's caption (abridged where long).
    data : callable
        ``data(quick=False) -> dict``.
    draw : callable
        ``draw(data) -> Figure``.
    verdict : callable
        ``verdict(data) -> (status, text)``, status ``"reproduced"`` or ``"differs"``,
        text saying how (numbers measured against the paper's claims).
    parameters : str
        The parameter values used, with where they come from.
    """

    number: int
    caption: str
    data: Callable
    draw: Callable
    verdict: Callable
    parameters: str


def gallery():
    """All registered figures, sorted by number (modules not yet written are skipped)."""
    entries = []
    for name in MODULES:
        try:
            module = importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
            continue
        entries.extend(getattr(module, "GALLERY", []))
    return sorted(entries, key=lambda e: e.number)


def entry(number):
    """The :class:`GalleryEntry` of the paper's figure ``number``."""
    found = {e.number: e for e in gallery()}
    if number not in found:
        raise ValueError(f"no figure {number} in the gallery; available: "
                         f"{', '.join(str(n) for n in sorted(found))}")
    return found[number]


def run_example(number, filename, doc, argv=None):
    """Command line of an example script: compute, print the verdict, save ``filename``.

    Parameters
    ----------
    number : int
        The paper's figure number.
    filename : str
        Name of the PNG written into ``--out`` (default ``figures/``).
    doc : str
        The script's docstring (its first line is the command's description).
    argv : list of str, optional
        Arguments (default: the command line).
    """
    import argparse
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--quick", action="store_true", help="coarse resolution, well under a minute")
    args = parser.parse_args(argv)
    figure = entry(number)
    data = figure.data(quick=args.quick)
    status, text = figure.verdict(data)
    print(f"Figure {number}: {status}. {text}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / filename
    figure.draw(data).savefig(path, dpi=120)
    print(f"wrote {path.resolve()}")
    return 0
