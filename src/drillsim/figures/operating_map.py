r"""The operating map of a rig in field units: regimes per start, the paper's lines, the window.

:func:`plot_operating_map` draws an operating map (:func:`drillsim.advise.operating_map`):
one panel of regimes per start, with the analytical lines of
:func:`drillsim.field.boundaries` drawn over them (the axial-stability speed
$\omega_o^s$ as an RPM, the wearflat weight $\mathcal{W}_o = \lambda$ and the bouncing
weight $\mathcal{W}_o = 2\lambda$ as a WOB, and whether $\beta > 1$) and the points where
the starts disagree marked; then the rate of penetration with the safe window of each
start and its fastest point.  The gallery entry ``operating-map`` is the worked field
case of ``docs/drillers.md`` (beyond the paper), with the paper's lines measured against
the simulated regimes as Figures 6 and 7 do.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..advise import DEFAULT_STARTS, FIELD_REGIMES, map_dataset, operating_sweep
from ..advise.agreement import boundary_agreement
from ..advise.recommend import DEFAULT_SEVERITY_LIMIT, fastest, safe_points
from ..claims import Claim, Verdict
from ..units import to_display
from . import GalleryEntry
from .style import LEGEND_SIZE, TITLE_SIZE, cell_edges, new_figure

if TYPE_CHECKING:
    import xarray
    from matplotlib.figure import Figure

__all__ = ["REGIME_COLORS", "REGIME_TEXT", "plot_operating_map", "operating_map_data",
           "operating_map_figure", "operating_map_verdict", "pack_map", "unpack_map",
           "WORKED_RIG", "GALLERY"]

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

#: The bundled rig (:func:`drillsim.field.bundled_rigs`) of the worked field case of
#: docs/drillers.md, from published values.
WORKED_RIG = "well-b-pdc-8.5in"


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


def plot_operating_map(ds: xarray.Dataset, severity_limit: float | None = None,
                       fig: Figure | None = None, units: str = "si") -> Figure:
    """Draw an operating map (module docstring); returns the :class:`~matplotlib.figure.Figure`.

    The safe windows are within the rig's limits too (the map's ``limit_exceeded``).

    Parameters
    ----------
    ds : xarray.Dataset
        An operating map (:func:`drillsim.advise.operating_map`).
    severity_limit : float, optional
        The limit of the safe windows drawn in the last panel
        (:func:`drillsim.advise.recommend`); default the rig's ``[limits]`` severity
        (the map's attribute ``limit_severity``), else 0.5.
    fig : matplotlib.figure.Figure, optional
        Where to draw (default a new one).
    units : str
        ``"si"`` (kN, m/h) or ``"imperial"`` (klbf, ft/h) on the axes and the colour bar.
    """
    from matplotlib.patches import Patch

    if severity_limit is None:
        severity_limit = float(ds.attrs.get("limit_severity", DEFAULT_SEVERITY_LIMIT))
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
    safe = safe_points(ds, severity_limit)
    if "limit_exceeded" in ds:
        safe &= ds["limit_exceeded"].values == ""
    handles = []
    for k, start in enumerate(starts):
        style = _START_STYLES[k % len(_START_STYLES)]
        if safe[..., k].any():
            outline = ax.contour(*_padded(rpm, wob, safe[..., k]), levels=[0.5],
                                 colors="white", linestyles=style, linewidths=1.6)
            outline.set(path_effects=_outline())
            best = fastest(ds, safe[..., k], (start,))[0]
            ax.plot(best.rpm, to_display("force", best.wob_kn, units, "kN")[0], marker="*",
                    ms=13, mec="k", mfc="white", ls="none", clip_on=False, zorder=5)
        handles.append(_line_handle(style, f"safe, started {_START_WORDS.get(start, start)} "
                                           f"(severity <= {severity_limit:g})"
                                    + ("" if safe[..., k].any() else ": nowhere")))
    everywhere = safe.all(axis=-1)
    if everywhere.any():
        best = fastest(ds, everywhere, tuple(starts))[0]
        ax.plot(best.rpm, to_display("force", best.wob_kn, units, "kN")[0], marker="*", ms=16,
                mec="k", mfc="gold", ls="none", clip_on=False, zorder=6)
    handles.append(_star_handle("white", "fastest point of each safe window"))
    handles.append(_star_handle("gold", "fastest point safe from both starts"
                              + ("" if everywhere.any() else ": none")))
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


# -- the gallery entry: the worked field case --------------------------------------

def pack_map(ds: xarray.Dataset) -> dict:
    """An operating map as a flat dict of arrays and numbers (a gallery's data file)."""
    data = {"dims": [list(ds[v].dims) for v in ds.data_vars],
            "names": list(ds.data_vars), "coords": list(ds.coords),
            "coord_dims": [list(ds[c].dims) for c in ds.coords], "attrs": dict(ds.attrs)}
    data.update({f"var_{k}": np.asarray(ds[k].values) for k in ds.data_vars})
    data.update({f"coord_{k}": np.asarray(ds[k].values) for k in ds.coords})
    return data


def unpack_map(data: dict) -> xarray.Dataset:
    """Inverse of :func:`pack_map`."""
    import xarray as xr

    variables = {k: (tuple(d), np.asarray(data[f"var_{k}"]))
                 for k, d in zip(data["names"], data["dims"])}
    coords = {k: (tuple(d), np.asarray(data[f"coord_{k}"]))
              for k, d in zip(data["coords"], data["coord_dims"])}
    return xr.Dataset(variables, coords=coords, attrs=dict(data["attrs"]))


def _worked_rig():
    from ..field import load_rig

    return load_rig(WORKED_RIG)


def operating_map_data(quick: bool = False) -> dict:
    """The worked case's map: 50 x 50 points (``quick``: 12 x 10, 100 revolutions), two starts."""
    rig = _worked_rig()
    lo, hi = rig.operating.rpm
    wlo, whi = rig.operating.wob_kn
    shape, kw = ((12, 10), {"revolutions": 100}) if quick else ((50, 50), {})
    rpm, wob = np.linspace(lo, hi, shape[0]), np.linspace(wlo, whi, shape[1])
    result = operating_sweep(rig, rpm, wob, starts=DEFAULT_STARTS, progress=False, **kw)
    return pack_map(map_dataset(rig, result, rpm=rpm, wob=wob))


def operating_map_figure(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw the worked case's operating map."""
    return plot_operating_map(unpack_map(operating_map_data(quick) if data is None else data))


def operating_map_verdict(data: dict) -> Verdict:
    """The paper's lines against the simulated regimes, from the start near the equilibrium."""
    ds = unpack_map(data)
    agreement = boundary_agreement(ds)
    first, second = (str(s) for s in ds["start"].values[:2])
    a, b = agreement[first], agreement[second]
    claims = [
        Claim("not-drilling", r"points that do not drill, against $\mathcal{W}_o \leq \lambda$",
              r"no drilling while the weight on bit does not exceed the wearflat weight "
              r"($\mathcal{W}_o \leq \lambda$, section 4.3)",
              f"{a['not_drilling']['mismatch']} of {ds['regime'][..., 0].size} differ",
              "none differ", a["not_drilling"]["mismatch"] == 0,
              a["not_drilling"]["mismatch"]),
        Claim.bound("bouncing", r"drilling points below $\omega_o^s$ where 'bounced' agrees with "
                    r"$\mathcal{W}_o \geq 2\lambda$", paper=r"no bouncing while "
                    r"$\mathcal{W}_o/\lambda < 2$ (4.20), as in Figure 6",
                    value=a["bouncing"]["agree"], lower=0.9, percent=True,
                    measured=f"{100 * a['bouncing']['agree']:.1f} % of "
                             f"{a['bouncing']['cells']}"),
        Claim.bound("equilibrium", r"drilling points above $\omega_o^s$ in the stable axial "
                    "equilibrium", paper=r"a stable axial equilibrium for "
                    r"$\omega_o > \omega_o^s$ (section 4.3), as in Figure 7",
                    value=a["equilibrium"]["share"], lower=0.95, percent=True,
                    measured=f"{100 * a['equilibrium']['share']:.1f} % of "
                             f"{a['equilibrium']['cells']}"),
    ]
    notes = (f"From the start '{first}' (the paper's). From '{second}' the bouncing line "
             f"agrees on {100 * b['bouncing']['agree']:.1f} % of {b['bouncing']['cells']} "
             f"points and {100 * b['equilibrium']['share']:.1f} % of the "
             f"{b['equilibrium']['cells']} drilling points above $\\omega_o^s$ are in the "
             "axial equilibrium: the predictions assume nominal rotation, and a bit started "
             "nearly stopped falls into stick-slip, whose slow phases bring back the axial "
             "limit cycle (docs/drillers.md).")
    return Verdict(claims, notes)


GALLERY = [
    GalleryEntry.beyond(
        "operating-map", "Operating map of a rig",
        shows="which RPM and weight on bit drill without stick-slip or bouncing, in field "
              "units",
        caption=r"The operating map of the worked field case of the docs page 'For drillers', "
                "from published values: an 8 1/2 in five-blade PDC bit in the Detournay "
                "bit-rock model of NORCE's Simulator4nDOF on the drill string of Well B of "
                "Aarsnes & Shor (2018), 2270 m of drill pipe and 230 m of BHA. Each point is the "
                r"full model (2.10)-(2.12) run from two starts; the lines are the paper's "
                r"$\omega_o^s$ (section 4.3), $\mathcal{W}_o = \lambda$ and "
                r"$\mathcal{W}_o = 2\lambda$ (4.20) in RPM and kN.",
        data=operating_map_data, draw=operating_map_figure, verdict=operating_map_verdict,
        parameters=r"rig well-b-pdc-8.5in: $n$ = 5, $\psi$ = 93.8, $\beta$ = "
                   r"0.720, $\lambda$ = 3.62; 40 to 240 RPM and 20 to 120 kN, 50 x 50 points; "
                   r"starts $\dot\varphi(0)/\omega_o$ = 0.001 and -0.95; map step "
                   r"$0.15/\sqrt{n\psi}$.",
        docs="drillers", needs=("xarray",)),
]
