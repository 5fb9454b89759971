"""The bifurcation diagram of the stick-slip cycle against omega0, drawn from its numbers.

The numbers are :func:`drillsim.orbits.bifurcation_diagram`'s
(:meth:`~drillsim.orbits.Diagram.as_dict`); the gallery's entries and their
computation are :mod:`drillsim.figures.orbits`.  Every attractor reached from a family of
starts (points, by kind), the branches of stick-slip periodic orbits of every period
found (max and min of ``Theta'``; solid where stable, dashed where not), the equilibrium
``Theta' = omega0`` with the real parts of its axial and torsional roots, and the
reduced model's (5.7) stick-slip orbit.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .notation import label
from .style import legend_in_empty_space

if TYPE_CHECKING:
    from collections.abc import Iterator
    from matplotlib.figure import Figure

__all__ = ["draw_diagram", "branches", "LINTHRESH"]

#: Smallest real part drawn apart from 0 on the roots' axis, a symmetric log scale whose
#: labelled decades run from ``LINTHRESH`` to 1 (and their negatives), two apart.
LINTHRESH = 1e-4


#: Marker, colour and legend of each kind of attractor.
_ATTRACTOR_STYLE = {
    "equilibrium": ("s", "0.3", "attractor: equilibrium"),
    "oscillation": ("o", "tab:cyan", "attractor: oscillation without stick"),
    "period-1": ("^", "tab:blue", "attractor: period-1 stick-slip"),
    "period-2": ("v", "tab:orange", "attractor: period-2 stick-slip"),
    "period-k": ("D", "tab:green", "attractor: period-k stick-slip, k > 2"),
    "irregular": ("x", "tab:red", "attractor: irregular stick-slip"),
    "stick_slip": ("+", "tab:pink", "attractor: stick-slip, too few sticks to classify"),
}

#: Colour of the branches of period-k orbits.
_BRANCH_COLORS = {1: "k", 2: "tab:orange", 3: "tab:brown", 4: "tab:green", 5: "tab:pink",
                  6: "tab:cyan", 7: "tab:olive", 8: "tab:purple"}


def _attractor_groups(kinds):
    groups = [g for g in _ATTRACTOR_STYLE if g != "period-k" and np.any(kinds == g)]
    if any(k.startswith("period-") and k not in _ATTRACTOR_STYLE for k in kinds):
        groups.append("period-k")
    return groups


def branches(data: dict) -> Iterator[tuple]:
    """The branches of a diagram's numbers: ``(values, max, min, stable, special)`` each."""
    for i in range(int(data["branches"])):
        yield (np.asarray(data[f"branch{i}_values"]), np.asarray(data[f"branch{i}_max"]),
               np.asarray(data[f"branch{i}_min"]), np.asarray(data[f"branch{i}_stable"]) > 0,
               list(data[f"branch{i}_special"]))


def _segments(x, stable):
    """Runs of equal stability, each with one point of overlap so the line is unbroken."""
    start = 0
    for i in range(1, x.size + 1):
        if i == x.size or stable[i] != stable[start]:
            yield slice(start, min(i + 1, x.size)), bool(stable[start])
            start = i


def _root_ticks(ax, real_parts):
    """Labelled ticks at 0 and at every second decade from :data:`LINTHRESH` up to the
    largest ``|Re|`` drawn, written as powers of ten (mathtext)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

    top = np.nanmax(np.abs(real_parts)) if np.any(np.isfinite(real_parts)) else 1.0
    decades = np.arange(np.log10(LINTHRESH), max(np.ceil(np.log10(max(top, LINTHRESH))), -3) + 1,
                        2)
    ticks = [-(10.0 ** d) for d in decades[::-1]] + [0.0] + [10.0 ** d for d in decades]

    def text(v, _):
        if v == 0:
            return "$0$"
        return f"${'-' if v < 0 else ''}10^{{{int(round(np.log10(abs(v))))}}}$"

    ax.yaxis.set_major_locator(FixedLocator(ticks))
    ax.yaxis.set_major_formatter(FuncFormatter(text))
    ax.yaxis.set_minor_locator(NullLocator())


def draw_diagram(data: dict, fig: Figure | None = None) -> Figure:
    """Draw a diagram's numbers (:meth:`drillsim.orbits.Diagram.as_dict`);
    returns the ``Figure``."""
    from matplotlib.figure import Figure

    values = np.asarray(data["values"])
    fig = Figure(figsize=(9.0, 7.5), layout="constrained") if fig is None else fig
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[2.4, 1.3])
    top.plot(values, values, color="0.35", ls="--", lw=1.0,
             label="equilibrium $\\Theta' = \\omega_o$ (unstable)")
    top.plot(values, data["reduced_max"], color="tab:green", lw=1.0, alpha=0.8,
             label="reduced model (5.7): stick-slip orbit, max")
    kinds = np.asarray(data["attractor_kind"])
    at = np.asarray(data["attractor_value"])
    for group in _attractor_groups(kinds):
        marker, color, text = _ATTRACTOR_STYLE.get(group, _ATTRACTOR_STYLE["period-k"])
        chosen = kinds == group if group != "period-k" else np.array(
            [k.startswith("period-") and k not in _ATTRACTOR_STYLE for k in kinds])
        for name in ("attractor_max", "attractor_min"):
            top.plot(at[chosen], np.asarray(data[name])[chosen], marker, ms=3.5, color=color,
                     alpha=0.7, ls="none", label=text if name == "attractor_max" else None)
    labelled = set()
    for i, (x, high, low, stable, special) in enumerate(branches(data)):
        cycles = int(data.get(f"branch{i}_cycles", 1))
        color = _BRANCH_COLORS.get(cycles, "tab:olive")
        for part, steady in _segments(x, stable):
            style = dict(color=color, lw=1.6 if steady else 1.0, ls="-" if steady else "--")
            top.plot(x[part], high[part], **style,
                     label=(f"period-{cycles} orbits (solid: stable, dashed: unstable)"
                            if cycles not in labelled else None))
            top.plot(x[part], low[part], **style)
            labelled.add(cycles)
        for entry in special:
            kind, at = entry.split("@")
            if kind in ("fold", "period_doubling", "torus", "branch_point"):
                top.axvline(float(at), color="tab:purple", lw=0.5, alpha=0.5)
    top.set_ylabel("$\\Theta'$: max and min over the attractor / orbit")
    p = data["params"]
    case = ", ".join(f"{label(k)} = {p[k]:g}" for k in ("n", "psi", "beta", "lam", "W0"))
    starts = f"; points: the attractors from {len(data['starts'])} starts"
    top.set_title((f"{data['base']}: {case}" if data.get("base") else case) + starts,
                  fontsize=9)
    top.legend(fontsize=7, loc="upper left")
    top.grid(alpha=0.3)
    bottom.plot(values, data["axial_real"], color="tab:orange", label="axial pair")
    bottom.plot(values, data["torsional_real"], color="tab:brown", label="torsional pair")
    bottom.axhline(0.0, color="k", lw=0.6)
    bottom.axvline(data["omega_s"], color="0.5", ls=":",
                   label=f"{label('omega_s')} $= 2\\sqrt{{2\\psi/n}}$")
    if np.isfinite(data["threshold"]):
        bottom.axvline(data["threshold"], color="tab:orange", ls="--", lw=0.8,
                       label=f"axial crossing {data['threshold']:.4f}")
    bottom.set_yscale("symlog", linthresh=LINTHRESH, linscale=1.0)
    _root_ticks(bottom, np.concatenate([np.asarray(data["axial_real"], dtype=float),
                                        np.asarray(data["torsional_real"], dtype=float)]))
    bottom.set_ylabel(r"$\mathrm{Re}\, s$ of the roots")
    bottom.set_xlabel(label("omega0"))
    bottom.grid(alpha=0.3)
    legend_in_empty_space(bottom, fontsize=7, ncol=2)
    return fig
