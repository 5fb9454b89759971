r"""Figures 12 and 13: $\mathrm{std}(\dot\varphi)$ of the full and the reduced model.

Both figures come from one computation, :func:`drillsim.torsional.comparison.std_sweeps`
over the panels of :data:`~drillsim.torsional.comparison.PANELS` (they share its
settling runs and numerical laws), cached here per resolution.
"""

from __future__ import annotations

import functools
import math
from typing import TYPE_CHECKING

import numpy as np

from ...claims import Claim, Verdict
from ...torsional.comparison import (ANTIRESONANCE, PANELS, regime_agreement, std_agreement,
                                     std_sweeps)
from .. import GalleryEntry
from ...drawing.notation import label
from ...drawing.style import LEGEND_SIZE, TITLE_SIZE, finish_axes, log_ticks, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["AGREE_T5", "COHERENT_FACTOR", "STD_FLOOR", "fig12_data", "fig12", "fig12_verdict",
           "fig13_data", "fig13", "fig13_verdict", "GALLERY"]

#: "Good agreement" / "coherent" as drillsim measures them (fixed before measuring):
#: std(phi') within 30 % (15 % in root mean square) for Figure 12; the same regime
#: (torsional stick-slip by T or not) and std within a factor 2 for Figure 13.
AGREE_T5 = 0.30
COHERENT_FACTOR = 2.0

#: Values of std(phi') below this are drawn at it (log axes).
STD_FLOOR = 1e-4


def _pct(x):
    return f"{100.0 * x:+.1f} %"


@functools.lru_cache(maxsize=2)
def _sweeps(quick):
    grids = {key: panel["quick" if quick else "full"] for key, panel in PANELS.items()}
    out = std_sweeps(grids, numerical=not quick)
    out["quick"] = bool(quick)
    return out


def _std_data(quick, tag):
    s = _sweeps(bool(quick))
    other = "T130" if tag == "T5" else "T5"
    keep = {k: v for k, v in s.items() if f"_{other}_" not in k}
    keep["T"] = 5.0 if tag == "T5" else 130.0
    keep["tag"] = tag
    return keep


def fig12_data(quick: bool = False) -> dict:
    """std(phi') of the full and the reduced model over T = 5 from rest (phi = phi' = 0)."""
    return _std_data(quick, "T5")


def fig13_data(quick: bool = False) -> dict:
    """std(phi') over T = 130 from the equilibrium (5.10) with phi'(0) = 1e-3 omega0."""
    return _std_data(quick, "T130")


def _draw_std(d, title):
    tag = d["tag"]

    def floor(values):
        return np.maximum(np.asarray(values, dtype=float), STD_FLOOR)

    fig = new_figure((10, 7.4), title + f"\n{_BASE}; values below {STD_FLOOR:g} drawn at "
                                        f"{STD_FLOOR:g}")
    axes = fig.subplots(2, 2)
    for ax, (key, panel) in zip(axes.flat, PANELS.items()):
        x = np.asarray(d[f"{key}_x"])
        ax.plot(x, floor(d[f"{key}_{tag}_reduced_analytical"]), "-x", color="tab:red", ms=5,
                lw=1.0, label=r"reduced, $G_a$ (5.7)")
        num = np.asarray(d[f"{key}_{tag}_reduced_numerical"], dtype=float)
        if np.any(np.isfinite(num)):
            ax.plot(x, floor(num), "^", color="tab:green", ms=5, mfc="none",
                    label="reduced, numerical law")
        ax.plot(x, floor(d[f"{key}_{tag}_full_settled"]), "o", color="k", ms=5,
                label="full, axial cycle settled")
        ax.plot(x, floor(d[f"{key}_{tag}_full_nominal"]), "s", color="0.55", ms=4, mfc="none",
                label="full, nominal axial state + kick")
        if key == "c":
            ax.axvspan(0.0, ANTIRESONANCE, color="0.9", lw=0)
            ax.text(0.15, 0.97, "antiresonance\nzone", transform=ax.get_xaxis_transform(),
                    va="top", fontsize=7)
            ax.axvline(d["omega_s"], color="0.5", lw=0.6, ls=":")
        if key == "b":
            ax.set_xscale("log")
            log_ticks(ax, "x", subs=(1.0, 2.0, 5.0), plain=True)
        ax.axvline(panel["base"], color="tab:orange", lw=0.6, ls="--")
        ax.set_yscale("log")
        ax.set_ylim(0.5 * STD_FLOOR, 50.0)
        log_ticks(ax, "y")
        ax.set_xlabel(label(panel["symbol"]))
        ax.set_ylabel(label("std_dphi"))
        ax.set_title(f"({key}) {label(panel['symbol'])} swept", fontsize=TITLE_SIZE)
        finish_axes(ax)
    axes[0, 0].legend(fontsize=LEGEND_SIZE, loc="lower right")
    return fig


_BASE = (r"base case $n$ = 6, $\beta$ = 0.3, $\psi$ = 63.1, $\mathcal{W}_o - \lambda$ = 2.6, "
         r"$\omega_o$ = 3 (dashed); $\mathrm{std}(\dot\varphi) = \frac{1}{T}\int_0^T "
         r"\dot\varphi^2 d\tau$")


def fig12(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 12."""
    d = fig12_data(quick) if data is None else data
    return _draw_std(d, r"Figure 12: T = 5 from rest ($\varphi = \dot\varphi = 0$)")


def fig13(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 13."""
    d = fig13_data(quick) if data is None else data
    return _draw_std(d, r"Figure 13: T = 130 from the equilibrium (5.10), $\dot\varphi(0) = "
                        r"10^{-3}\omega_o$")


def _anti_text(points, ratio):
    if ratio:
        return "; ".join(rf"$\omega_o$ = {r['omega0']:g}: {r['full']:.3f} vs {r['reduced']:.3f} "
                         f"(ratio {r['full'] / r['reduced']:.2f})" for r in points)
    return "; ".join(rf"$\omega_o$ = {r['omega0']:g}: {r['full']:.3f} vs {r['reduced']:.3f} "
                     f"({_pct(r['full'] / r['reduced'] - 1)})" for r in points)


def fig12_verdict(data: dict) -> Verdict:
    """Figure 12's claim: 'good agreement' over T = 5 outside the antiresonance zone."""
    s = std_agreement(data, "T5", within=AGREE_T5)
    rel = s["rel"]
    claims = [Claim.bound(
        "good-agreement", r"points outside the antiresonance zone with "
        r"$|\mathrm{std}_{full}/\mathrm{std}_{reduced} - 1| \leq$ 30 %",
        paper="'The full model and the reduced model are in good agreement except for the "
              "so-called antiresonance zone' (section 5.4)",
        value=s["within"], lower=0.75 - 1e-12, percent=True,
        measured=f"{100 * s['within']:.0f} % of {rel.size}")]
    notes = (rf"Outside the antiresonance zone ($\omega_o$ > {ANTIRESONANCE:g}), over the "
             f"{rel.size} distinct sweep points where either model exceeds 0.02 "
             f"({s['both_small']} more where both are below), full model (axial cycle settled) "
             f"/ reduced model (5.7) - 1: median {_pct(np.median(rel))}, range "
             f"{_pct(rel.min())} to {_pct(rel.max())}; 30 % is "
             f"{100 * (math.sqrt(1 + AGREE_T5) - 1):.0f} % in root mean square. The full model "
             "is mostly below: the averaged friction of (5.7) follows the speed at once, the "
             "axial cycle of the full model takes a few of its periods. Started instead from its "
             "nominal axial state with the rotary kick, the full model gives median "
             f"{_pct(np.median(s['rel_nominal']))}: its axial oscillation first has to grow, for "
             rf"most of T = 5. In the antiresonance zone ($\omega_o \leq$ {ANTIRESONANCE:g}, full "
             f"vs reduced): {_anti_text(s['anti'], ratio=False)}. Over T = 5 the initial "
             "deviation from (5.10) dominates both runs, so the zone shows only at its edge; it "
             "shows fully over T = 130 (Figure 13). Panels (b) and (c) follow Figure 9: the "
             r"std grows with $\psi$ and falls with $\omega_o$ (above 1.5; below, the torsional "
             r"stick bounds $\dot\varphi$ by $-\omega_o$).")
    return Verdict(claims, notes)


def fig13_verdict(data: dict) -> Verdict:
    """Figure 13's claims: 'coherent' results over T = 130: same regime, std within 2x."""
    s = regime_agreement(data, "T130", factor=COHERENT_FACTOR)
    n, ratios, base = s["points"], s["ratios"], s["base"]
    claims = [
        Claim.bound("same-regime", r"points outside the antiresonance zone in the same regime "
                    "(torsional stick-slip within T, or not)",
                    paper="'coherent numerical results between the two models' (section 5.4)",
                    value=s["same_regime"] / n, lower=0.8 - 1e-12, percent=True,
                    measured=f"{s['same_regime']} of {n} ({100 * s['same_regime'] / n:.0f} %)"),
        Claim.bound("std-within-2", r"points (either std above 0.1) with the full / reduced "
                    "std ratio within a factor 2",
                    paper="'coherent numerical results' (section 5.4)",
                    value=s["within_factor"], lower=0.75 - 1e-12, percent=True,
                    measured=f"{100 * s['within_factor']:.0f} % of {ratios.size}"),
    ]
    notes = (f"The full (axial cycle settled) / reduced std ratio has median "
             f"{np.median(ratios):.2f}, range {ratios.min():.2f} to {ratios.max():.2f}. Base "
             f"case: {base['full']:.3f} (full, settled), {base['nominal']:.3f} (full, nominal "
             f"start), {base['reduced']:.3f} (reduced). The full model usually runs ahead: even "
             "from (5.10) its torsional oscillation starts near 0.1 (the slow modulation of its "
             r"axial friction, not the $10^{-3}\omega_o$ kick), so it reaches stick-slip "
             "earlier; its limit cycle is smaller. In the antiresonance zone (full vs reduced): "
             + _anti_text(s["anti"], ratio=True) + ": the full model's oscillation does not grow "
             "where (5.8) predicts the fastest growth (at $\\omega_o$ = 0.5 both are bounded by "
             r"the torsional stick, $\dot\varphi \geq -0.5$).")
    return Verdict(claims, notes)


_PARAMETERS = (r"Base case from the caption: $n$ = 6, $\beta$ = 0.3, $\psi$ = 63.1, "
               r"$\mathcal{W}_o - \lambda$ = 2.6, $\omega_o$ = 3; $\lambda$ = 5.2 (chosen). "
               r"Panels (chosen; the text ties (b), (c) to Figure 9): (a) "
               r"$\mathcal{W}_o - \lambda$ from 0.5 to 4.5 ($\lambda$ = 5.2 fixed), (b) $\psi$ "
               r"from 10 to 1000, (c) $\omega_o$ from 0.5 to 10, (d) $\beta$ from 0 to 1.3 "
               r"(drillsim's addition). Reduced model (5.7) with $G_a$; with the numerical law "
               r"in panel (c) below $\omega_o^s$ (full mode). Full model: axial limit cycle "
               r"settled at constant rotation for max(60, 40 $\tau_{no}$) first (drillsim's "
               "choice: the reduced model assumes it), and from the nominal axial state with "
               r"the kick $\dot\varphi(0) = 10^{-3}\omega_o$ (needed: $\varphi = \dot\varphi = "
               "0$ is its exact equilibrium).")

GALLERY = [
    GalleryEntry.paper(
        12, shows=r"$\mathrm{std}(\dot\varphi)$ of the full and reduced models over T = 5",
        caption=r"Comparison between the standard deviation of the solution $\dot\varphi$ of "
                r"the full model and the approximated reduced model with $n$ = 6, $\beta$ = 0.3, "
                r"$\psi$ = 63.1, $\mathcal{W}_o - \lambda$ = 2.6, $\omega_o$ = 3 obtained "
                "through numerical simulation with a simulation time T = 5.",
        data=fig12_data, draw=fig12, verdict=fig12_verdict,
        parameters=_PARAMETERS + r" T = 5 from $\varphi = \dot\varphi = 0$.", docs="torsional"),
    GalleryEntry.paper(
        13, shows=r"$\mathrm{std}(\dot\varphi)$ of the full and reduced models over T = 130",
        caption=r"Comparison between the standard deviation of the solution $\dot\varphi$ of "
                r"the original and slow systems with $n$ = 6, $\beta$ = 0.3, $\psi$ = 63.1, "
                r"$\mathcal{W}_o - \lambda$ = 2.6, $\omega_o$ = 3 obtained through numerical "
                "simulation with a simulation time T = 130.",
        data=fig13_data, draw=fig13, verdict=fig13_verdict,
        parameters=_PARAMETERS + r" T = 130 from $\varphi(0) = -(1 - \beta)\lambda "
                   r"G_a(\omega_o)$ (5.10), $\dot\varphi(0) = 10^{-3}\omega_o$, for both models.",
        docs="torsional"),
]
