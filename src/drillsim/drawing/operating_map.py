r"""The operating map of a rig in field units: regimes per start, the paper's lines, the window.

:func:`draw_operating_map` draws an operating map (:func:`drillsim.advise.operating_map`)
and the safe windows found in it (:func:`drillsim.advise.plot.plot_operating_map` finds them
and calls it):
one panel of regimes per start, with the analytical lines of
:func:`drillsim.field.boundaries` drawn over them (the axial-stability speed
$\omega_o^s$ as an RPM, the wearflat weight $\mathcal{W}_o = \lambda$ and the bouncing
weight $\mathcal{W}_o = 2\lambda$ as a WOB, and whether $\beta > 1$) and the points where
the starts disagree marked; then the rate of penetration with the safe window of each
start and its fastest point.  It reads the map alone: the report
(:mod:`drillsim.advise.report`) and the gallery (:mod:`drillsim.figures.operating_map`)
both draw through it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..regimes import FIELD_REGIMES
from ..units import to_display
from .style import LEGEND_SIZE, TITLE_SIZE, cell_edges, new_figure

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray
    from matplotlib.figure import Figure

__all__ = ["REGIME_COLORS", "REGIME_TEXT", "draw_operating_map"]

#: The colours of the map's regimes.
REGIME_COLORS = {"not_drilling": "black", "bouncing": "dimgray", "stick_slip": "#d95f02",
                 "torsional_vibration": "#e6ab02", "axial_vibration_only": "#9ecae1",
                 "smooth": "#1b9e77", "failed": "red"}
#: The regimes in words, for the legend.
REGIME_TEXT = {"not_drilling": "not drilling (the wearflats carry the weight)",
               "bouncing": "bit bouncing", "stick_slip": "stick-slip (the bit stops)",
               "torsional_vibration": "torsional vibration (the speed swings)",
               "axial_vibration_only": "axial vibration only", "smooth": "smooth",
               "failed": "not computed (integrator failure)"}
_START_STYLES = ("-", "--", ":", "-.")
#: The starts of :data:`drillsim.advise.DEFAULT_STARTS` in words, for the titles.
_START_WORDS = {"near_equilibrium": "at speed", "nearly_stopped": "nearly stopped"}


def _padded(rpm, wob, mask):
    """``mask`` with a border of False one cell beyond the map, for a closed contour at
    0.5: the line then runs along the map's edge where the window reaches it."""
    def pad(c):
        step = (c[1] - c[0], c[-1] - c[-2]) if c.size > 1 else (1.0, 1.0)
        return np.concatenate([[c[0] - step[0]], c, [c[-1] + step[1]]])

    return pad(rpm), pad(wob), np.pad(mask.astype(float), 1).T


def _lines(ax, attrs, rpm, units):
    omega_s = attrs["boundary_axial_stability_rpm"]
    (w_f, w_b), unit = to_display("force", np.array([attrs["boundary_not_drilling_wob_kn"],
                                                     attrs["boundary_bouncing_wob_kn"]]),
                                  units, "kN")
    lo, hi = cell_edges(rpm)[[0, -1]]
    ax.axhline(w_f, color="white", ls=":", lw=1.3,
               label=f"the bit drills above {w_f:.1f} {unit} (the wearflat weight)")
    if omega_s > lo:
        ax.plot([lo, min(omega_s, hi)], [w_b, w_b], color="red", ls=":", lw=1.5,
                label=f"below {omega_s:.0f} RPM it bounces above {w_b:.1f} {unit} "
                      "(the paper's (4.20))")
    if lo < omega_s < hi:
        ax.axvline(omega_s, color="red", ls="--", lw=1.5,
                   label=f"above {omega_s:.0f} RPM the axial vibration dies out")


def _regime_panel(ax, ds, k, units):
    from matplotlib.colors import BoundaryNorm, ListedColormap

    codes = np.vectorize(FIELD_REGIMES.index)(ds["regime"].values[..., k]).astype(float)
    cmap = ListedColormap([REGIME_COLORS[r] for r in FIELD_REGIMES])
    norm = BoundaryNorm(np.arange(len(FIELD_REGIMES) + 1) - 0.5, len(FIELD_REGIMES))
    rpm = ds["rpm"].values
    wob, unit = to_display("force", ds["wob_kn"].values, units, "kN")
    ax.pcolormesh(cell_edges(rpm), cell_edges(wob), codes.T, cmap=cmap, norm=norm,
                  shading="flat")
    _lines(ax, ds.attrs, rpm, units)
    differ = ds["starts_differ"].values
    if differ.any() and k == 0:
        i, j = np.nonzero(differ)
        ax.plot(rpm[i], wob[j], ".", color="0.1", ms=1.0, alpha=0.6,
                label="the two starts end in different regimes")
    start = str(ds["start"].values[k])
    kick = 1.0 + float(ds["start_kick"].values[k])
    ax.set_title(f"what the bit does, started {_START_WORDS.get(start, repr(start))}\n"
                 f"(bit speed {kick:g} x the set speed at the start)", fontsize=TITLE_SIZE)
    ax.set_xlabel("surface rotary speed (RPM)")
    ax.set_ylabel(f"weight on bit ({unit})")
    ax.set_xlim(*cell_edges(rpm)[[0, -1]])
    ax.set_ylim(*cell_edges(wob)[[0, -1]])


def draw_operating_map(ds: xarray.Dataset, safe: np.ndarray, fastest: Sequence,
                       fastest_everywhere: tuple | None, severity_limit: float,
                       fig: Figure | None = None, units: str = "si") -> Figure:
    """Draw an operating map and its safe windows; returns the :class:`~matplotlib.figure.Figure`.

    Parameters
    ----------
    ds : xarray.Dataset
        An operating map (:func:`drillsim.advise.operating_map`).
    safe : ndarray of bool
        Where each start is safe (and within the rig's limits), over
        ``(rpm, wob_kn, start)``.
    fastest : sequence of (float, float) or None
        The fastest ``(rpm, wob_kn)`` of each start's safe window (None where it is empty).
    fastest_everywhere : (float, float) or None
        The fastest point safe from every start.
    severity_limit : float
        The windows' severity limit, for the legend.
    fig : matplotlib.figure.Figure, optional
        Where to draw (default a new one).
    units : str
        ``"si"`` (kN, m/h) or ``"imperial"`` (klbf, ft/h) on the axes and the colour bar.
    """
    from matplotlib.patches import Patch

    starts = [str(s) for s in ds["start"].values]
    a = ds.attrs
    beta = a["group_beta"]
    title = (f"{a.get('rig_name') or 'operating map'}\n"
             + ("the bit's wearflat friction damps the torsional swings at every speed"
                if beta > 1 else "nothing in the bit damps the torsional swings")
             + f" (beta = {beta:.3g}); each point run {a.get('sweep_revolutions', 0):g} bit "
               "revolutions")
    fig = fig or new_figure((5.0 * (len(starts) + 1), 6.2), title)
    axes = fig.subplots(1, len(starts) + 1, sharey=True)
    for k, ax in enumerate(axes[:-1]):
        _regime_panel(ax, ds, k, units)
    ax = axes[-1]
    rpm = ds["rpm"].values
    wob, _ = to_display("force", ds["wob_kn"].values, units, "kN")
    rop, rop_unit = to_display("axial_speed", ds["rop_m_per_h"].values[..., 0], units, "m/h")
    ax.set_facecolor("0.8")          # no rate where the bit bounced
    mesh = ax.pcolormesh(cell_edges(rpm), cell_edges(wob), np.ma.masked_invalid(rop).T,
                         cmap="viridis",
                         shading="flat")
    fig.colorbar(mesh, ax=ax, label=f"rate of penetration, started at speed ({rop_unit})")
    handles = []
    for k, start in enumerate(starts):
        style = _START_STYLES[k % len(_START_STYLES)]
        if safe[..., k].any():
            outline = ax.contour(*_padded(rpm, wob, safe[..., k]), levels=[0.5],
                                 colors="white", linestyles=style, linewidths=1.6)
            outline.set(path_effects=_outline())
            best_rpm, best_wob = fastest[k]
            ax.plot(best_rpm, to_display("force", best_wob, units, "kN")[0], marker="*",
                    ms=13, mec="k", mfc="white", ls="none", clip_on=False, zorder=5)
        handles.append(_line_handle(style, f"safe, started {_START_WORDS.get(start, start)} "
                                           f"(severity <= {severity_limit:g})"
                                    + ("" if safe[..., k].any() else ": nowhere")))
    if fastest_everywhere is not None:
        best_rpm, best_wob = fastest_everywhere
        ax.plot(best_rpm, to_display("force", best_wob, units, "kN")[0], marker="*", ms=16,
                mec="k", mfc="gold", ls="none", clip_on=False, zorder=6)
    handles.append(_star_handle("white", "fastest point of each safe window"))
    handles.append(_star_handle("gold", "fastest point safe from both starts"
                              + ("" if fastest_everywhere is not None else ": none")))
    handles.append(Patch(facecolor="0.8", edgecolor="0.3",
                         label="no rate of penetration: the bit bounced"))
    _lines(ax, a, rpm, units)
    ax.set_title("rate of penetration and the safe windows", fontsize=TITLE_SIZE)
    ax.set_xlabel("surface rotary speed (RPM)")
    ax.set_xlim(*cell_edges(rpm)[[0, -1]])
    ax.set_ylim(*cell_edges(wob)[[0, -1]])
    present = [r for r in FIELD_REGIMES if np.any(ds["regime"].values == r)]
    lines, _ = axes[0].get_legend_handles_labels()
    fig.legend(handles=[Patch(facecolor=REGIME_COLORS[r], edgecolor="0.3", label=REGIME_TEXT[r])
                        for r in present] + lines + handles,
               loc="outside lower center", ncols=3, fontsize=LEGEND_SIZE)
    for ax in axes:
        ax.grid(False)
    return fig


def _line_handle(style, text):
    """A legend handle: a white line of ``style``."""
    from matplotlib.lines import Line2D

    return Line2D([], [], color="white", ls=style, lw=1.6, label=text,
                  path_effects=_outline())


def _star_handle(face, text):
    """A legend handle: a star of colour ``face``."""
    from matplotlib.lines import Line2D

    return Line2D([], [], marker="*", ms=11, mec="k", mfc=face, ls="none", label=text)


def _outline():
    from matplotlib import patheffects

    return [patheffects.withStroke(linewidth=3, foreground="0.3")]
