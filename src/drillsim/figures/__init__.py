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

__all__ = ["GalleryEntry", "gallery"]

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
