"""The worked case's operating map under four top drives (``docs/control.md``, beyond the paper).

The gallery entry ``top-drive-worked-case``: the operating map of the bundled rig
``well-b-pdc-8.5in`` (:func:`drillsim.advise.operating_map`, from both starts) with the
paper's stiff drive, the rig's own PI (its ``[top_drive]``), the soft-torque tuning of its
inertia and its own speed loop with the torque-feedback tuning added
(:meth:`drillsim.field.RigTopDrive.tuned`).  Each panel shows the regime from the nearly
stopped bit and the window safe from every start (:func:`drillsim.advise.recommend`),
with its fastest point.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..advise import DEFAULT_STARTS, FIELD_REGIMES, operating_map, recommend
from ..claims import Claim, Verdict
from ..field import load_rig
from . import GalleryEntry
from .operating_map import REGIME_COLORS, REGIME_TEXT, WORKED_RIG
from ..drawing.style import LEGEND_SIZE, TITLE_SIZE, cell_edges, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["DRIVES", "drive_maps_data", "drive_maps_figure", "drive_maps_verdict", "GALLERY"]

#: The drives compared (in the order of the panels), each a name and how it comes from
#: the rig
DRIVES = {
    "the paper's stiff drive": lambda rig: None,
    "the rig's own PI": lambda rig: rig.top_drive,
    "soft-torque tuning": lambda rig: rig.top_drive.tuned(rig),
    "torque-feedback tuning": lambda rig: rig.top_drive.tuned(rig, "torque_feedback"),
}
#: The start whose regime each panel colours (the harder of the two).
SHOWN_START = "nearly_stopped"


def drive_maps_data(quick: bool = False) -> dict:
    """The four maps: 50 x 50 points, the map's revolutions (``quick``: 10 x 8, 100)."""
    rig = load_rig(WORKED_RIG)
    (lo, hi), (wlo, whi) = rig.operating.rpm, rig.operating.wob_kn
    shape, kw = ((10, 8), {"revolutions": 100}) if quick else ((50, 50), {})
    rpm, wob = np.linspace(lo, hi, shape[0]), np.linspace(wlo, whi, shape[1])
    data = {"rpm": rpm, "wob_kn": wob, "names": np.array(list(DRIVES))}
    regimes, safe, shares, best, texts = [], [], [], [], []
    for make in DRIVES.values():
        drive = make(rig)
        ds = operating_map(rig, rpm, wob, starts=DEFAULT_STARTS, progress=False,
                           top_drive=drive, **kw)
        rec = recommend(rig, ds)
        k = [str(s) for s in ds["start"].values].index(SHOWN_START)
        regimes.append(np.vectorize(FIELD_REGIMES.index)(ds["regime"].values[..., k]))
        safe.append(rec.safe)
        shares.append(rec.safe_share)
        best.append([np.nan] * 3 if rec.best is None else
                    [rec.best.rpm, rec.best.wob_kn, rec.best.rop_m_per_h])
        texts.append("stiff" if drive is None else drive.text())
    data.update(regime=np.array(regimes), safe=np.array(safe), safe_share=np.array(shares),
                best=np.array(best, dtype=float), drive_text=np.array(texts))
    return data


def drive_maps_figure(data: dict) -> Figure:
    """Four panels: the regime from the nearly stopped bit, the points safe from every
    start marked, the fastest of them starred."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig = new_figure((9.6, 7.4), "The worked case's operating map under four top drives")
    axes = fig.subplots(2, 2, sharex=True, sharey=True).ravel()
    rpm, wob = data["rpm"], data["wob_kn"]
    cmap = ListedColormap([REGIME_COLORS[r] for r in FIELD_REGIMES])
    norm = BoundaryNorm(np.arange(len(FIELD_REGIMES) + 1) - 0.5, len(FIELD_REGIMES))
    edges = (cell_edges(rpm), cell_edges(wob))
    for ax, name, regime, safe, share, best in zip(axes, data["names"], data["regime"],
                                                    data["safe"], data["safe_share"],
                                                    data["best"]):
        ax.pcolormesh(*edges, regime.T, cmap=cmap, norm=norm, shading="flat")
        i, j = np.nonzero(safe)
        ax.plot(rpm[i], wob[j], "o", ms=2.5 if rpm.size > 20 else 4.5, mfc="white",
                mec="black", mew=0.4, ls="none")
        if np.isfinite(best[0]):
            ax.plot([best[0]], [best[1]], marker="*", ms=13, color="gold", mec="black",
                    ls="none", clip_on=False, zorder=5)
        ax.set_title(f"{name}: {100 * share:.0f} % safe from both starts", fontsize=TITLE_SIZE)
    for ax in axes[2:]:
        ax.set_xlabel("surface rotary speed (RPM)")
    for ax in axes[::2]:
        ax.set_ylabel("weight on bit (kN)")
    present = sorted(set(np.unique(data["regime"]).tolist()))
    handles = [Patch(color=REGIME_COLORS[FIELD_REGIMES[c]], label=REGIME_TEXT[FIELD_REGIMES[c]])
               for c in present]
    handles.append(Line2D([], [], marker="o", ms=4.5, mfc="white", mec="black", mew=0.4,
                          ls="none", label="safe from both starts"))
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=LEGEND_SIZE,
               facecolor="0.85")
    return fig


def drive_maps_verdict(data: dict) -> Verdict:
    """The shares docs/control.md states (50 x 50): 0 % stiff and under the rig's own PI,
    55 % under the soft-torque tuning."""
    names = list(data["names"])
    share = dict(zip(names, data["safe_share"]))
    stiff, own = share["the paper's stiff drive"], share["the rig's own PI"]
    soft, feedback = share["soft-torque tuning"], share["torque-feedback tuning"]
    claims = [
        Claim.bound("stiff-nowhere-safe", "share of the map safe from both starts, stiff drive",
                    paper="docs/control.md: 0 % (the nearly stopped bit swings everywhere)",
                    value=stiff, upper=0.05, percent=True),
        Claim.bound("own-pi-nowhere-safe", "share safe from both starts, the rig's own PI",
                    paper="docs/control.md: 0 % (linear damping 0.0014)", value=own,
                    upper=0.05, percent=True),
        Claim.bound("tuning-opens-a-window", "share safe from both starts, soft-torque tuning",
                    paper="docs/control.md: 55 % at 50 x 50", value=soft, lower=0.25,
                    percent=True),
        Claim.bound("feedback-opens-a-window", "share safe from both starts, torque-feedback "
                    "tuning of the rig's own loop", paper="docs/control.md: a window opens",
                    value=feedback, lower=0.1, percent=True),
    ]
    return Verdict(tuple(claims), "A point is safe when it drills without bouncing from both "
                   "starts, with a projected stick-slip severity of at most 0.5 (drillsim "
                   "advise's rule). Under the torque feedback the nearly stopped bit spins up "
                   "slowly (the stuck bit's torque lowers the set-point), lingers below the "
                   "axial-stability speed and bounces wherever the weight exceeds twice the "
                   "wearflat weight (the paper's (4.20)); docs/control.md.")


GALLERY = [
    GalleryEntry.beyond(
        "top-drive-worked-case", "The worked case's map under four top drives",
        shows="Where the worked case drills safely from both starts with the paper's drive, "
              "the rig's own PI, the soft-torque tuning and the torque-feedback tuning.",
        caption="The operating map of the bundled rig well-b-pdc-8.5in (docs page 'For "
                "drillers'), from the nearly stopped bit (colour) and the points safe from "
                "both starts (white dots, the fastest starred), under four drives: "
                "the paper's stiff one, the PI of the source's model (J = 2900 kg m^2, "
                "K_p = 38 kN m s/rad, K_i = 100 kN m/rad), its soft-torque tuning and its own "
                "speed loop with the torque-feedback tuning (docs/control.md).",
        data=drive_maps_data, draw=drive_maps_figure, verdict=drive_maps_verdict,
        parameters="rig well-b-pdc-8.5in; 40 to 240 RPM and 20 to 120 kN, 50 x 50 points "
                   "(quick 10 x 8, 100 revolutions); starts dphi0/omega0 = 0.001 and -0.95.",
        docs="control", needs=("xarray",)),
]
