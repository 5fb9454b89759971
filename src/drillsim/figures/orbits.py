"""A figure beyond the paper: the bifurcation diagram of the stick-slip cycle against omega0.

For a base case, over ``omega0`` from 0.5 to 12: every attractor reached from a family of
starts (the sweeps carrying the state up and down, the paper's start, the nearly stopped
bit, seeded perturbations; points, by kind), the branches of stick-slip periodic orbits
of every period found (max and min of ``Theta'``; solid where stable, dashed where not),
the equilibrium
``Theta' = omega0`` with the stability of its axial and torsional roots, and the reduced
model's (5.7) stick-slip orbit.  The numbers come from
:func:`drillsim.orbits.bifurcation_diagram`, drawn by :mod:`drillsim.drawing.diagram`
(``matplotlib.figure.Figure``, no global pyplot state).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..orbits import bifurcation_diagram
from ..params import Params
from . import GalleryEntry
# LINTHRESH: importable from its earlier home too
from ..drawing.diagram import LINTHRESH, branches, draw_diagram  # noqa: F401

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["BASES", "OMEGA_RANGE", "RESOLUTION", "diagram_data", "diagram_figure",
           "diagram_summary", "GALLERY"]

#: The base cases, Figure 11's preset and Figures 12-13's case (with lam = 5.2 chosen, as
#: in :mod:`drillsim.figures.torsional`).
BASES = {
    "fig11": Params.preset("fig11"),
    "fig13": Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0),
}

#: The range of omega0.
OMEGA_RANGE = (0.5, 12.0)

#: Sweep spacing, settle and measure times, points per branch direction, seeded starts
#: besides the sweeps, the paper's start and the nearly stopped bit, and the longest
#: period (stick exits) whose branches are followed; full and quick.
RESOLUTION = {
    False: dict(spacing=0.1, settle=300.0, measure=150.0, max_points=80, seeds=3,
                max_cycles=8),
    True: dict(spacing=0.5, settle=150.0, measure=80.0, max_points=12, seeds=0,
               max_cycles=1),
}


def diagram_data(base: str = "fig11", quick: bool = False) -> dict:
    """The diagram's numbers for the base case ``base`` (a key of :data:`BASES`)."""
    if base not in BASES:
        raise ValueError(f"base = {base!r} is not valid; valid values: {', '.join(BASES)}")
    res = RESOLUTION[bool(quick)]
    lo, hi = OMEGA_RANGE
    values = np.round(np.arange(lo, hi + 1e-9, res["spacing"]), 10)
    diagram = bifurcation_diagram(BASES[base], values, settle=res["settle"],
                                  measure=res["measure"], max_points=res["max_points"],
                                  seeds=res["seeds"], max_cycles=res["max_cycles"])
    data = diagram.as_dict()
    data["base"] = base
    data["quick"] = bool(quick)
    return data


def diagram_figure(data: dict | None = None, base: str = "fig11", quick: bool = False,
                   fig: Figure | None = None) -> Figure:
    """Draw the diagram (computing it when ``data`` is not given,
    :func:`drillsim.drawing.diagram.draw_diagram`); returns a ``Figure``."""
    return draw_diagram(diagram_data(base, quick) if data is None else data, fig)


def _coexisting(values, several, kinds, at, starts):
    """``"a to b: kind from starts, ..."`` for runs of neighbouring values alike."""
    described = [(v, ", ".join(f"{kinds[i]} from {starts[i]}" for i in np.flatnonzero(at == v)))
                 for v in several]
    index = {v: i for i, v in enumerate(values)}
    parts, first = [], 0
    for j in range(1, len(described) + 1):
        if j == len(described) or described[j][1] != described[first][1] or \
                index[described[j][0]] != index[described[j - 1][0]] + 1:
            a, b = described[first][0], described[j - 1][0]
            span = f"{a:g}" if a == b else f"{a:g} to {b:g}"
            parts.append(f"{span}: {described[first][1]}")
            first = j
    return parts


def diagram_summary(data: dict) -> str:
    """What the diagram shows that a brute-force map does not, in a few sentences."""
    values = np.asarray(data["values"])
    windows = []
    for i, (x, high, low, stable, special) in enumerate(branches(data)):
        if np.any(stable):
            windows.append((x[stable].min(), x[stable].max(),
                            [f"period-{int(data.get(f'branch{i}_cycles', 1))}"] + special))
    up, down = np.asarray(data["up_cycles"]), np.asarray(data["down_cycles"])
    differs = [v for v, a, b, ra, rb in zip(values, up, down, data["up_regime"],
                                             data["down_regime"]) if a != b or ra != rb]
    text = [f"{len(windows)} stable stick-slip orbit window(s) found by continuation: "
            + "; ".join(f"[{a:.4f}, {b:.4f}] ({', '.join(s) or 'no special point'})"
                        for a, b, s in windows) + "."]
    kinds = list(data["attractor_kind"])
    at = np.asarray(data["attractor_value"])
    counts = {k: kinds.count(k) for k in sorted(set(kinds))}
    several = [v for v in values if np.sum(at == v) > 1]
    text.append(f"From {len(data['starts'])} starts: " + ", ".join(
        f"{n} {k}" for k, n in counts.items()) + f" attractor(s) over {values.size} values; "
        f"more than one at {len(several)} value(s)" + (": " + "; ".join(
            _coexisting(values, several, kinds, at, data["attractor_starts"])) if several
            else "") + ".")
    text.append(f"The sweeps repeat every cycle at {int(np.sum(up == 1))} (up) and "
                f"{int(np.sum(down == 1))} (down) of {values.size} values; they differ at "
                f"{len(differs)} value(s){': ' + ', '.join(f'{v:g}' for v in differs) if differs else ''}.")
    if np.isfinite(data["threshold"]):
        text.append(f"The equilibrium's axial pair crosses at omega0 = {data['threshold']:.4f} "
                    f"(omega_s = {data['omega_s']:.4f}); its torsional pair grows for every "
                    f"omega0 (Re from {np.min(data['torsional_real']):.2e} to "
                    f"{np.max(data['torsional_real']):.2e}), so the equilibrium is never stable.")
    return " ".join(text)


def _entry(base, title):
    return GalleryEntry.beyond(
        f"orbits-{base}", title,
        shows="Stick-slip orbits of every period found (stable and unstable), the equilibrium "
              "and the attractors from many starts against omega0: windows, period "
              "doublings, folds and coexistence.",
        caption=f"{title}  Points: every attractor reached from a family of starts (the "
                "sweeps carrying the state up and down, the paper's start, the nearly stopped "
                "bit, seeded perturbations), by kind; lines: the branches of stick-slip "
                "periodic orbits of each period found (solid stable, dashed unstable); dashed "
                "grey: the equilibrium; green: the reduced model's orbit; below: the real "
                "parts of the equilibrium's roots.",
        data=lambda quick=False, base=base: diagram_data(base, quick),
        draw=lambda data: diagram_figure(data),
        parameters=f"drillsim's base case {base!r} ({BASES[base]}); omega0 from "
                   f"{OMEGA_RANGE[0]} to {OMEGA_RANGE[1]} in steps of "
                   f"{RESOLUTION[False]['spacing']} (quick: {RESOLUTION[True]['spacing']}).",
        docs="orbits#the-bifurcation-diagram-a-figure-beyond-the-paper", seconds=20.0)


#: The gallery entries of the diagram (collected by :func:`drillsim.figures.gallery`).
GALLERY = [
    _entry("fig11", "Bifurcation diagram of the stick-slip cycle, Figure 11's case."),
    _entry("fig13", "Bifurcation diagram of the stick-slip cycle, Figures 12-13's case."),
]
