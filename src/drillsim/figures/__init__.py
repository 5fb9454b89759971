"""The figures of drillsim's gallery: each one data from the analyses plus a drawing.

Every figure module of this package exposes a list ``GALLERY`` of
:class:`GalleryEntry`; :func:`gallery` collects them from every module of the
package that has one, so a new module with a ``GALLERY`` is picked up without
being listed anywhere.  An entry is

* ``data(quick=False) -> dict``: numbers only, from the public functions of the
  analysis modules (:mod:`drillsim.axial`, :mod:`drillsim.torsional.diagnostics`,
  :mod:`drillsim.torsional.comparison`, :mod:`drillsim.maps`,
  :mod:`drillsim.antiresonance`), flat so that :func:`drillsim.gallery.save_data`
  stores it;
* ``draw(data) -> matplotlib.figure.Figure``: the drawing (:mod:`.style`,
  :mod:`.notation`), never the global ``pyplot`` state;
* ``verdict(data) -> drillsim.claims.Verdict``: the paper's claims measured on the
  data (``None`` for an entry that is not a figure of the paper).

Figures of the paper are registered with :meth:`GalleryEntry.paper`; figures that go
beyond the paper (a bifurcation diagram, an operating map) with
:meth:`GalleryEntry.beyond`, under a string key and a title instead of a figure number.

Examples
--------
>>> from drillsim.figures import entry
>>> fig11 = entry(11)
>>> fig11.key, fig11.docs
('fig11', 'torsional')
>>> verdict = fig11.verdict(fig11.data(quick=True))
>>> verdict.status, [c.name for c in verdict.claims]
('reproduced', ['torsional-stick-slip', 'axial-stick-slip', 'frequencies'])
>>> fig = fig11.draw(fig11.data(quick=True))          # a matplotlib.figure.Figure
>>> fig.savefig("fig11.png")                           # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
import re
from typing import Callable, Optional, TYPE_CHECKING

if TYPE_CHECKING:
    from collections.abc import Sequence
    from matplotlib.figure import Figure
    from ..claims import Verdict

__all__ = ["GalleryEntry", "gallery", "entry", "run_example", "verdict_text", "DOCS_PAGES"]

#: The docs page of each section of the paper (``docs/<page>.md``).
DOCS_PAGES = {"axial": "axial", "torsional": "torsional", "maps": "maps",
              "antiresonance": "antiresonance"}

_KEY = re.compile(r"^[a-z0-9][a-z0-9-]*$")


@dataclasses.dataclass(frozen=True)
class GalleryEntry:
    """One figure of the gallery.

    Attributes
    ----------
    key : str
        File name stem and HTML anchor: ``"fig08"`` for the paper's Figure 8, a
        lower-case slug such as ``"orbit-bifurcation"`` for an entry beyond the paper.
    title : str
        ``"Figure 8"``, or the title of an entry beyond the paper.
    shows : str
        What the figure shows, in one line (the gallery's summary table).
    caption : str
        The paper's caption (abridged where long), or the entry's own.
    data : callable
        ``data(quick=False) -> dict``.
    draw : callable
        ``draw(data) -> matplotlib.figure.Figure``.
    verdict : callable or None
        ``verdict(data) -> Verdict``; ``None`` when there is nothing of the paper to check.
    parameters : str
        The parameter values used, with where they come from.
    docs : str
        The docs page that discusses the figure, with its anchor
        (``"torsional#figure-8-the-delay-against-5-5"``).
    number : int or None
        The paper's figure number; ``None`` for an entry beyond the paper.
    needs : tuple of str
        Optional packages (import names) the entry cannot do without; the gallery skips
        it, saying which extra to install, where one is missing.
    seconds : float
        About how long its quick data takes on one core (warm); a parallel build starts
        the longest first (:func:`drillsim.gallery.build_gallery`), so that no long entry
        is left alone at the end.
    """

    key: str
    title: str
    shows: str
    caption: str
    data: Callable
    draw: Callable
    verdict: Optional[Callable]
    parameters: str
    docs: str
    number: Optional[int] = None
    needs: tuple = ()
    seconds: float = 1.0

    def __post_init__(self):
        if not _KEY.match(self.key):
            raise ValueError(f"GalleryEntry key {self.key!r} is not valid: lower-case letters, "
                             "digits and '-' only")
        if self.number is not None and self.key != f"fig{self.number:02d}":
            raise ValueError(f"GalleryEntry of Figure {self.number} must have the key "
                             f"'fig{self.number:02d}', got {self.key!r}")

    @classmethod
    def paper(cls, number: int, *, shows: str, caption: str, data: Callable[[bool], dict],
              draw: Callable[..., Figure], verdict: Callable[[dict], Verdict] | None,
              parameters: str, docs: str) -> GalleryEntry:
        """The entry of the paper's Figure ``number``."""
        return cls(f"fig{int(number):02d}", f"Figure {int(number)}", shows, caption, data,
                   draw, verdict, parameters, docs, int(number))

    @classmethod
    def beyond(cls, key: str, title: str, *, shows: str, caption: str,
               data: Callable[[bool], dict], draw: Callable[..., Figure], parameters: str,
               docs: str, verdict: Callable[[dict], Verdict] | None = None,
               needs: Sequence[str] = (), seconds: float = 1.0) -> GalleryEntry:
        """An entry that is not a figure of the paper, under the string ``key``."""
        if re.match(r"^fig\d+$", key):
            raise ValueError(f"GalleryEntry.beyond: the key {key!r} is reserved for the paper's "
                             "figures")
        return cls(key, title, shows, caption, data, draw, verdict, parameters, docs, None,
                   tuple(needs), float(seconds))

    @property
    def of_the_paper(self) -> bool:
        """True for a figure of the paper."""
        return self.number is not None


def _figure_modules():
    for info in pkgutil.iter_modules(__path__):
        if not info.name.startswith("_"):
            yield importlib.import_module(f"{__name__}.{info.name}")


def gallery() -> list[GalleryEntry]:
    """All registered entries: the paper's figures by number, then the others by key."""
    entries = [e for module in _figure_modules() for e in getattr(module, "GALLERY", [])]
    keys = [e.key for e in entries]
    repeated = sorted({k for k in keys if keys.count(k) > 1})
    if repeated:
        raise ValueError(f"gallery entries registered twice: {repeated}")
    return sorted(entries, key=lambda e: (e.number is None, e.number or 0, e.key))


def entry(which: int | str) -> GalleryEntry:
    """The :class:`GalleryEntry` of the paper's figure number ``which``, or of the key ``which``."""
    found = {e.key: e for e in gallery()}
    key = f"fig{which:02d}" if isinstance(which, int) else str(which)
    if key not in found:
        raise ValueError(f"no figure {which!r} in the gallery; available: "
                         + ", ".join(str(e.number) if e.number else e.key for e in found.values()))
    return found[key]


def run_example(which: int | str, filename: str, doc: str,
                argv: Sequence[str] | None = None) -> int:
    """Command line of an example script: compute, print the verdict, save ``filename``.

    Parameters
    ----------
    which : int or str
        The paper's figure number, or the key of an entry beyond the paper.
    filename : str
        Name of the PNG written into ``--out`` (default ``figures/``).
    doc : str
        The script's docstring (its first line is the command's description).
    argv : list of str, optional
        Arguments (default: the command line).
    """
    import argparse
    from pathlib import Path

    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--quick", action="store_true",
                        help="coarse resolution, well under a minute")
    args = parser.parse_args(argv)
    figure = entry(which)
    data = figure.data(quick=args.quick)
    if figure.verdict is not None:
        print(verdict_text(figure, figure.verdict(data)))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / filename
    figure.draw(data).savefig(path, dpi=120)
    print(f"wrote {path.resolve()}")
    return 0


def verdict_text(figure: GalleryEntry, verdict: Verdict) -> str:
    """The verdict as plain text lines: the status, then one line per claim."""
    from ..drawing.notation import strip_math

    lines = [f"{figure.title}: {verdict.status}."]
    for c in verdict.claims:
        lines.append(f"  [{c.status}] {strip_math(c.quantity)}: drillsim {strip_math(c.measured)}"
                     f"; the paper {strip_math(c.paper)} ({strip_math(c.tolerance)})")
    return "\n".join(lines)
