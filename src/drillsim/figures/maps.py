r"""Figures 6, 7, 21 and 22: stability maps (section 4.3) and delayed bifurcations (6.2).

Figures 6, 7 and 21 are the sweeps of :mod:`drillsim.maps` (their grids, the numbers
derived from them); Figure 22 is the mean friction over a torsional limit cycle against
the rotary speed, full model against the fast subsystem
(:func:`drillsim.torsional.diagnostics.mean_friction_over_cycles`).  This module draws
them and measures them against the paper's claims.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .. import maps
from ..claims import Claim, Verdict
from ..params import Params
from ..sweeps import SweepResult
from ..sweeps.result import AXIAL_COLORS
from ..torsional.diagnostics import fast_subsystem_friction, mean_friction_over_cycles
from . import GalleryEntry
from ..drawing.notation import label
from ..drawing.style import LEGEND_SIZE, TITLE_SIZE, finish_axes, new_figure

if TYPE_CHECKING:
    from collections.abc import Sequence
    from matplotlib.figure import Figure

__all__ = ["FIG22_BASE", "REGIME_LEGEND", "run_map_example", "plot_fig06", "plot_fig07",
           "plot_fig21", "fig6_data", "fig6", "fig6_verdict", "fig7_data", "fig7",
           "fig7_verdict", "fig21_data", "fig21", "fig21_verdict", "fig22_data", "fig22",
           "fig22_verdict", "GALLERY"]

#: Figure 22's parameters (the caption gives none), Figure 11's preset
#: (n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44), whose omega_s is 9.17.
FIG22_BASE = Params.preset("fig11")

#: The axial regimes as the maps draw them, with the meaning of Figure 6's grey levels
#: (section 4.3: black, not drilling; dark grey, the depth of cut became negative;
#: light grey, drilling) and the stable equilibrium of Figure 7.
REGIME_LEGEND = {
    "not_drilling": r"not drilling: $\mathcal{W}_o \leq \lambda$ (black)",
    "bouncing": "bit bouncing: the depth of cut became negative (dark grey)",
    "limit_cycle": "drilling, axial limit cycle (light grey)",
    "equilibrium": "drilling, stable axial equilibrium",
    "failed": "not computed (integrator failure)",
}


# -- a sweep result in a figure's data dict ---------------------------------------

def _pack(result: SweepResult) -> dict:
    data = {"dims": list(result.dims), "base": result.base.as_dict(), "attrs": result.attrs}
    data.update({f"coord_{d}": result.coords[d] for d in result.dims})
    data.update({f"data_{k}": v for k, v in result.data.items()})
    return data


def _unpack(data) -> SweepResult:
    dims = list(data["dims"])
    fields = {k[5:]: np.asarray(v) for k, v in data.items() if k.startswith("data_")}
    return SweepResult(Params(**data["base"]), dims, [data[f"coord_{d}"] for d in dims], fields,
                       attrs=data.get("attrs"))


# -- drawing a map -------------------------------------------------------------------

def _limits(c):
    c = np.asarray(c, dtype=float)
    if c.size == 1:
        return c[0] - 0.5, c[0] + 0.5
    return c[0] - 0.5 * (c[1] - c[0]), c[-1] + 0.5 * (c[-1] - c[-2])


def _regime_handles(result):
    """Legend patches of the axial regimes present in ``result`` (Figure 6's grey levels)."""
    from matplotlib.patches import Patch

    present = set(np.unique(result.axial_regime))
    return [Patch(facecolor=AXIAL_COLORS[name], edgecolor="0.3", label=text)
            for name, text in REGIME_LEGEND.items() if name in present]


def _legend(ax, extra_handles=(), loc="upper left"):
    lines, _ = ax.get_legend_handles_labels()
    ax.legend(handles=list(extra_handles) + lines, loc=loc, fontsize=LEGEND_SIZE,
              framealpha=0.9)


def plot_fig06(result: SweepResult, fig: Figure | None = None) -> Figure:
    """Figure 6: the (W0, lam) map with the prediction W0 / lam = 2 (4.20) drawn over it."""
    b = result.base
    fig = fig or new_figure((7.4, 6.0), rf"Figure 6: $n$ = {b.n}, $\beta$ = {b.beta:g}, "
                                        rf"$\omega_o$ = {b.omega0:g}, $\psi$ = {b.psi:g}; "
                                        f"{result.attrs.get('revolutions', 0):g} bit "
                                        "revolutions per cell")
    ax = fig.subplots()
    result.plot("axial_regime", x="W0", y="lam", ax=ax, colorbar=False)
    W0 = result.coords["W0"]
    w = np.linspace(W0.min(), W0.max(), 200)
    ax.plot(w, w / 2.0, "r--", lw=1.5, label=r"$\mathcal{W}_o/\lambda = 2$ (4.20)")
    ax.plot(w, w, "w:", lw=1.0, label=r"$\mathcal{W}_o = \lambda$")
    tr = maps.bouncing_transition(result, "lam")
    ok = np.isfinite(tr.estimate)
    ax.plot(tr.estimate[ok] * tr.values[ok], tr.values[ok], "y-", lw=1.2,
            label="bouncing transition (map)")
    ax.set_xlim(*_limits(W0))
    ax.set_ylim(*_limits(result.coords["lam"]))
    ax.set_xlabel(label("W0"))
    ax.set_ylabel(label("lam"))
    _legend(ax, _regime_handles(result))
    return fig


def plot_fig07(result: SweepResult, fig: Figure | None = None) -> Figure:
    """Figure 7: one (omega0, W0) panel per psi with omega_s and W0 = 2 lam drawn over it."""
    psis = result.coords["psi"]
    b = result.base
    fig = fig or new_figure((4.6 * len(psis), 4.9), rf"Figure 7: $n$ = {b.n}, $\beta$ = "
                                                    rf"{b.beta:g}, $\lambda$ = {b.lam:g}; "
                                                    f"{result.attrs.get('revolutions', 0):g} "
                                                    "bit revolutions per cell")
    axes = fig.subplots(1, len(psis), squeeze=False, sharey=True)[0]
    lam = b.lam
    for ax, psi in zip(axes, psis):
        sub = result.select(psi=psi)
        sub.plot("axial_regime", x="omega0", y="W0", ax=ax, colorbar=False)
        omega_s = sub.base.omega_s
        ax.axvline(omega_s, color="r", ls="--", lw=1.4, label=rf"$\omega_o^s$ = {omega_s:.2f}")
        ax.axhline(2 * lam, color="r", ls=":", lw=1.4, label=r"$\mathcal{W}_o = 2\lambda$")
        ax.axhline(lam, color="w", ls=":", lw=1.0)
        ax.set_xlabel(label("omega0"))
        ax.set_title(rf"$\psi$ = {psi:g}", fontsize=TITLE_SIZE)
        if ax is axes[0]:
            ax.set_ylabel(label("W0"))
            _legend(ax, loc="lower right")
    fig.legend(handles=_regime_handles(result), loc="outside lower center", ncols=3,
               fontsize=LEGEND_SIZE)
    return fig


def plot_fig21(result: SweepResult, fig: Figure | None = None) -> Figure:
    """Figure 21: the (omega0, W0/lam) map and the bouncing transition against omega0."""
    b = result.base
    fig = fig or new_figure((11, 4.8), rf"Figure 21: $n$ = {b.n}, $\beta$ = {b.beta:g}, "
                                       rf"$\psi$ = {b.psi:g}, $\lambda$ = {b.lam:g}; "
                                       f"{result.attrs.get('revolutions', 0):g} bit "
                                       "revolutions per cell")
    ax1, ax2 = fig.subplots(1, 2)
    lam = b.lam
    scaled = SweepResult(b, ("omega0", "W0/lam"),
                         [result.coords["omega0"], result.coords["W0"] / lam],
                         result.data, attrs=result.attrs)
    scaled.plot("axial_regime", x="omega0", y="W0/lam", ax=ax1, colorbar=False)
    ax1.set_xlabel(label("omega0"))
    ax1.set_ylabel(label("W0/lam"))
    omega_s = b.omega_s
    tr = maps.bouncing_transition(result, "omega0")
    for ax in (ax1, ax2):
        ax.axvline(omega_s, color="r", ls="--", lw=1.4, label=rf"$\omega_o^s$ = {omega_s:.2f}")
        ax.axhline(2.0, color="r", ls=":", lw=1.4, label=r"$\mathcal{W}_o/\lambda = 2$ (4.20)")
    ax1.plot(tr.values, tr.estimate, "y-", lw=1.2, label="transition (map)")
    _legend(ax1, _regime_handles(result))
    ok = np.isfinite(tr.first_bouncing)
    ax2.fill_between(tr.values, tr.last_drilling, tr.first_bouncing, color="0.8",
                     label="between the last drilling and the first bouncing cell")
    ax2.plot(tr.values[ok], tr.first_bouncing[ok], "k.-",
             label=r"first bouncing $\mathcal{W}_o/\lambda$")
    ax2.set_xlabel(label("omega0"))
    ax2.set_ylabel(r"bouncing transition $\mathcal{W}_o/\lambda$")
    ax2.set_xlim(*_limits(result.coords["omega0"]))
    ax2.set_ylim(1.0, float(np.nanmax(result.coords["W0"] / lam)) + 0.1)
    _legend(ax2)
    finish_axes(ax2)
    return fig


#: Per map: the sweep, its quick and full resolutions, the drawing of a SweepResult.
_MAPS = {
    6: (maps.fig06_data, maps.QUICK["fig06"], 100, plot_fig06),
    7: (maps.fig07_data, maps.QUICK["fig07"], (40, 40), plot_fig07),
    21: (maps.fig21_data, maps.QUICK["fig21"], (45, 40), plot_fig21),
}


def _map_data(number, quick, **sweep_kwargs):
    compute, coarse, full, _ = _MAPS[number]
    return compute(coarse if quick else full, **sweep_kwargs)


# -- Figure 6 ---------------------------------------------------------------------

def fig6_data(quick: bool = False) -> dict:
    """Figure 6's map: 100 x 100 cells (``quick``: 20 x 20), 300 revolutions each."""
    return _pack(_map_data(6, quick, progress=False))


def fig6(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 6."""
    return plot_fig06(_unpack(fig6_data(quick) if data is None else data))


def fig6_verdict(data: dict) -> Verdict:
    """Figure 6's claims: the bouncing region is W0 / lam >= 2 (4.20)."""
    result = _unpack(data)
    a = maps.prediction_agreement(result)
    tr = maps.bouncing_transition(result, "lam")
    ok = np.isfinite(tr.estimate)
    claims = [
        Claim.bound("prediction", r"drilling cells where 'bounced' agrees with "
                    r"$\mathcal{W}_o/\lambda \geq 2$", paper="no bouncing while "
                    r"$\mathcal{W}_o/\lambda < 2$ (4.20): 'in good agreement with the stability "
                    "map in Figure 6'", value=a["agree"], lower=0.9, percent=True,
                    measured=f"{100 * a['agree']:.1f} % of {a['cells']}"),
        Claim("none-below", r"cells that bounced below $\mathcal{W}_o/\lambda = 2$",
              "none (4.20)", str(a["bounced_not_predicted"]), "none",
              a["bounced_not_predicted"] == 0, a["bounced_not_predicted"]),
    ]
    notes = (f"{a['predicted_not_bounced']} cells did not bounce above the prediction (the "
             "boundary lies slightly above 2)"
             + (rf"; the first bouncing $\mathcal{{W}}_o/\lambda$ is "
                f"{np.nanmin(tr.first_bouncing):.3f} to {np.nanmax(tr.first_bouncing):.3f} over "
                rf"{int(ok.sum())} values of $\lambda$" if ok.any() else "")
             + r". Not drilling exactly where $\mathcal{W}_o \leq \lambda$.")
    return Verdict(claims, notes)


# -- Figure 7 ---------------------------------------------------------------------

def fig7_data(quick: bool = False) -> dict:
    """Figure 7's maps for psi = 30, 63.1, 120: 40 x 40 cells each (``quick``: 10 x 8)."""
    return _pack(_map_data(7, quick, progress=False))


def fig7(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 7."""
    return plot_fig07(_unpack(fig7_data(quick) if data is None else data))


def fig7_verdict(data: dict) -> Verdict:
    """Figure 7's claim: above omega_s the axial equilibrium is stable."""
    result = _unpack(data)
    e = maps.equilibrium_share(result)
    a = maps.prediction_agreement(result)
    claims = [Claim.bound(
        "equilibrium-above", r"drilling cells above $\omega_o^s$ in the stable axial equilibrium",
        paper=r"a stable axial equilibrium for $\omega_o > \omega_o^s = 2\sqrt{2\psi/n}$ "
              "(section 4.3)", value=e["share"], lower=0.95, percent=True,
        measured=f"{e['equilibrium']} of {e['cells']} ({100 * e['share']:.1f} %)")]
    notes = (r"Below $\omega_o^s$ the bouncing region agrees with $\mathcal{W}_o \geq 2\lambda$ "
             f"on {100 * a['agree']:.1f} % of {a['cells']} cells, the boundary moving up as "
             r"$\omega_o$ approaches $\omega_o^s$ (Figure 21).")
    return Verdict(claims, notes)


# -- Figure 21 --------------------------------------------------------------------

def fig21_data(quick: bool = False) -> dict:
    """Figure 21's map: 45 omega0 x 40 W0/lam cells (``quick``: 12 x 10)."""
    return _pack(_map_data(21, quick, progress=False))


def fig21(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 21."""
    return plot_fig21(_unpack(fig21_data(quick) if data is None else data))


def fig21_verdict(data: dict) -> Verdict:
    """Figure 21's claim: the bouncing transition moves away from W0 = 2 lam near omega_s."""
    s = maps.transition_shift(_unpack(data))
    low = f"{s['low_median']:.2f}" if np.isfinite(s["low_median"]) else "none"
    near = (f"{s['near_min']:.2f}" if np.isfinite(s["near_min"])
            else "none up to the largest ratio of the map")
    claims = [Claim(
        "transition-moves", r"first bouncing $\mathcal{W}_o/\lambda$: median below "
        r"0.6 $\omega_o^s$; smallest between 0.75 $\omega_o^s$ and $\omega_o^s$",
        r"the transition 'moves away from the theoretical prediction $\mathcal{W}_o = 2\lambda$ "
        r"as $\omega_o$ approaches' $\omega_o^s$ (section 6.2.1)", f"{low}; {near}",
        "higher by more than 0.1 near $\\omega_o^s$ (or no bouncing)", s["moved"],
        s["near_min"])]
    notes = (rf"$\omega_o^s$ = {s['omega_s']:.2f}; the prediction at low speed is 2; this grid's "
             rf"$\mathcal{{W}}_o/\lambda$ step is {s['ratio_step']:.2f}. The measure is the "
             r"lowest first-bouncing ratio between 0.75 $\omega_o^s$ and $\omega_o^s$, so a step "
             "of the transition that stays within 0.1 of the low-speed value over part of that "
             "range (the full map's, docs/maps.md) makes the claim fail although the transition "
             "rises further on.")
    return Verdict(claims, notes)


# -- Figure 22 --------------------------------------------------------------------

def fig22_data(quick: bool = False) -> dict:
    """Mean friction over a torsional limit cycle against omega0 (Figure 22).

    The full model is run 100 revolutions, then averaged over the whole torsional
    periods of the next 12 x 2 pi time units
    (:func:`~drillsim.torsional.diagnostics.mean_friction_over_cycles`); the fast
    subsystem's value is the mean friction of its limit cycle at the nominal delay
    (:func:`~drillsim.torsional.diagnostics.fast_subsystem_friction`).  Figure 11's
    parameters (:data:`FIG22_BASE`, the caption gives none), omega0 from 0.5 to 11.5.
    """
    omegas = np.linspace(0.5, 11.5, 12 if quick else 34)
    runs = [mean_friction_over_cycles(FIG22_BASE.replace(omega0=float(w))) for w in omegas]
    fast = [fast_subsystem_friction(FIG22_BASE.replace(omega0=float(w))) for w in omegas]
    return {"omega0": omegas, "full": np.array([r.mean_friction for r in runs]),
            "fast": np.array(fast), "peak_speed": np.array([r.peak_speed for r in runs]),
            "averaged_over": [r.averaged_over for r in runs],
            "omega_s": FIG22_BASE.omega_s, "lam_n": FIG22_BASE.lam_n}


def fig22(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 22: black dots the full model, white dots the fast subsystem."""
    data = fig22_data(quick) if data is None else data
    fig = new_figure((7, 4.2), "Figure 22: the mean friction over a torsional limit cycle")
    ax = fig.subplots()
    ax.plot(data["omega0"], data["full"], "ko", label="full model (2.10)-(2.12)")
    ax.plot(data["omega0"], data["fast"], "o", mfc="white", mec="k",
            label="fast subsystem at the nominal delay")
    ax.axvline(data["omega_s"], color="0.5", ls=":", label=label("omega_s"))
    ax.set_xlabel(label("omega0"))
    ax.set_ylabel(label("mean_friction"))
    ax.legend(fontsize=LEGEND_SIZE + 0.5)
    finish_axes(ax)
    return fig


def fig22_verdict(data: dict) -> Verdict:
    """Figure 22's claim: near omega_s the full model's mean friction falls below the fast one."""
    w, full, fast, ws = (np.asarray(data[k], dtype=float) for k in ("omega0", "full", "fast",
                                                                     "omega_s"))
    ok = np.isfinite(full) & (fast > 0)
    far = ok & (w < 0.5 * ws)
    near = ok & (w >= 0.5 * ws) & (w < ws)
    ratio_far = float(np.median(full[far] / fast[far])) if far.any() else math.nan
    if near.any():
        ratios = full[near] / fast[near]
        k = int(np.argmin(ratios))
        low, at, peak = float(ratios[k]), float(w[near][k]), float(data["peak_speed"][near][k])
    else:
        low = at = peak = math.nan
    above = (w > ws) & np.isfinite(full)
    claims = [Claim.bound(
        "dip", r"smallest full / fast ratio of the mean friction for "
        r"$\omega_o^s/2 \leq \omega_o < \omega_o^s$",
        paper="near the bifurcation the transient 'reduces the averaged frictional term' "
              "(section 6.2.2)", value=low, upper=0.7,
        measured=rf"{low:.2f} at $\omega_o$ = {at:.2f}")]
    notes = (rf"The ratio is {ratio_far:.2f} (median) for $\omega_o < \omega_o^s/2$ (torsional "
             r"stick-slip, where the delay swings far from $\tau_{no}$). At the dip the "
             f"torsional oscillation carries the bit up to {peak:.2f}"
             + (r" > $\omega_o^s$, into the speeds at which the axial equilibrium is stable, so "
                "the axial motion does not keep its limit cycle and the mean friction drops (the "
                "mechanism of section 6.2.2)" if peak > ws else r" (below $\omega_o^s$)")
             + r"; drillsim finds this dip at mid speeds rather than right below $\omega_o^s$, "
               rf"where the two agree. Above $\omega_o^s$ = {ws:.2f} both vanish (the full "
               f"model at most {np.nanmax(full[above]) if above.any() else math.nan:.2g}).")
    return Verdict(claims, notes)


GALLERY = [
    GalleryEntry.paper(
        6, shows=r"the axial regimes in the $(\mathcal{W}_o, \lambda)$ plane",
        caption=r"Map of stability for values of $(\mathcal{W}_o, \lambda)$ ($n$ = 6, $\beta$ = "
                r"0.276, $\omega_o$ = 4, $\psi$ = 63.1); after [9].",
        data=fig6_data, draw=fig6, verdict=fig6_verdict,
        parameters=r"$n$ = 6, $\beta$ = 0.276, $\omega_o$ = 4, $\psi$ = 63.1 (caption); "
                   r"$\mathcal{W}_o$ and $\lambda$ from 0.1 to 10; 300 bit revolutions per cell "
                   r"(section 4.3); step $0.25/\sqrt{n\psi}$ (the other maps: "
                   r"$0.15/\sqrt{n\psi}$; the same regime on every cell, docs/maps.md).",
        docs="maps"),
    GalleryEntry.paper(
        7, shows=r"the axial regimes in the $(\omega_o, \mathcal{W}_o)$ plane for three $\psi$",
        caption=r"Numerical map of stability for different rotational speeds $\omega_o$ and "
                r"$\psi$ when $n$ = 6, $\beta$ = 0.43, and $\lambda$ = 4.2; after [18].",
        data=fig7_data, draw=fig7, verdict=fig7_verdict,
        parameters=r"$n$ = 6, $\beta$ = 0.43, $\lambda$ = 4.2 (caption); $\psi$ = 30, 63.1, 120 "
                   r"(chosen); $\omega_o$ from 1 to 16, $\mathcal{W}_o$ from 2.1 to 14.7; 300 "
                   "revolutions per cell.",
        docs="maps"),
    GalleryEntry.paper(
        21, shows=r"the bouncing transition against $\omega_o$, near $\omega_o^s$",
        caption=r"Map of stability for different rotational speeds $\omega_o$ ($n$ = 6, $\beta$ "
                r"= 0.276, $\psi$ = 63.1); after [9].",
        data=fig21_data, draw=fig21, verdict=fig21_verdict,
        parameters=r"$n$ = 6, $\beta$ = 0.276, $\psi$ = 63.1 (caption); $\lambda$ = 2.3 (chosen, "
                   r"the caption gives none); $\omega_o$ from 1 to 12, $\mathcal{W}_o/\lambda$ "
                   "from 1.05 to 4; 300 revolutions per cell.",
        docs="maps"),
    GalleryEntry.paper(
        22, shows="the mean friction over a torsional cycle: full model against fast subsystem",
        caption=r"Mean value of the friction term over one limit cycle in torsion "
                r"($\lambda_n\langle g\rangle_t = \frac{\lambda_n}{T}\int_0^T g\,d\tau$) in terms "
                r"of $\omega_o$. The black dots are the solutions of the full model, while the "
                "white dots are the solutions of the fast subsystem.",
        data=fig22_data, draw=fig22, verdict=fig22_verdict,
        parameters=r"Figure 11's preset ($n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\lambda$ = "
                   r"2.3, $\mathcal{W}_o$ = 3.44; the caption gives none); $\omega_o$ from 0.5 to "
                   "11.5; full model: 100 revolutions of transient, then whole torsional "
                   "periods.",
        docs="maps"),
]


# -- the command line of the map examples ------------------------------------------

def run_map_example(number: int, name: str, doc: str, argv: Sequence[str] | None = None) -> int:
    """Command line of the map examples: compute (or reload) a map, print its verdict, save it.

    Besides ``--out`` and ``--quick`` it takes ``--workers`` (processes),
    ``--store`` (a directory that makes the sweep resumable) and ``--load`` (draw a
    result saved before).  Writes ``NAME.npz`` (a :class:`~drillsim.SweepResult`)
    and ``NAME.png`` into ``--out``.
    """
    import argparse
    from pathlib import Path

    from . import verdict_text

    _, quick, full, draw = _MAPS[number]
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help=f"resolution {quick} instead of {full}")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--store", default=None, help="directory to keep finished chunks in")
    parser.add_argument("--load", default=None, metavar="NPZ",
                        help=f"draw a result saved before (a {name}.npz) instead of computing")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.load:
        result = SweepResult.load(args.load)
    else:
        result = _map_data(number, args.quick, workers=args.workers, store=args.store)
        print(f"wrote {Path(result.save(out / f'{name}.npz')).resolve()}")
    entry = next(e for e in GALLERY if e.number == number)
    print(verdict_text(entry, entry.verdict(_pack(result))))
    png = out / f"{name}.png"
    draw(result).savefig(png, dpi=150)
    print(f"wrote {png.resolve()}")
    return 0
