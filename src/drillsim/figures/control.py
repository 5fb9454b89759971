"""Figures beyond the paper: the top drive and its controller (``docs/control.md``).

Two entries of the gallery:

``top-drive-fig11``
    Figure 11's case from the nearly stopped bit, with the paper's stiff drive and with
    the soft-torque tuning (:meth:`drillsim.TopDrive.soft_torque`): the bit speed, the
    surface torque and the motor torque, the top's speed;
``top-drive-gains``
    a ``(kp, ki)`` map at the same point: the share of time the bit is stopped, from the
    paper's start and from the nearly stopped bit, over the damping ratio of the linear
    string with a free bit (:func:`drillsim.control.linear_string_damping`), whose
    maximum is the soft-torque tuning.

The data are runs of :func:`drillsim.simulate` with ``top_drive=``; this module only
draws them and checks its claims.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..claims import Claim, Verdict
from ..events import Mode
from ..control import TopDrive, linear_string_damping, soft_torque_damping
from ..model import default_dt, simulate
from ..params import Params
from . import GalleryEntry
from ..drawing.style import finish_axes, new_figure, shade

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["time_series_data", "time_series_figure", "time_series_verdict", "gain_map_data",
           "gain_map_figure", "gain_map_verdict", "GALLERY"]

#: The case: Figure 11's base (``docs/torsional.md``) and a top drive of five times the
#: bit's inertia.
CASE = Params.preset("fig11")
INERTIA = 5.0
#: The two starts: the paper's kick and the nearly stopped bit (as ``drillsim advise``).
STARTS = {"paper": ("the paper's start", 1e-3), "nearly": ("the nearly stopped bit", -0.9)}


def _run(top, dphi0_factor, t_end, record_every=1):
    return simulate(CASE, t_end, dt=default_dt(CASE), dphi0=dphi0_factor * CASE.omega0,
                    top_drive=top, record_every=record_every)


def time_series_data(quick: bool = False) -> dict:
    """Runs from the nearly stopped bit with the stiff drive and the soft-torque tuning,
    and the stick fractions of both starts over the second half."""
    t_end = 120.0 if quick else 300.0
    top = TopDrive.soft_torque(INERTIA)
    every = 4
    stiff = _run(None, STARTS["nearly"][1], t_end, every)
    soft = _run(top, STARTS["nearly"][1], t_end, every)
    data = {"t_end": t_end, "t": stiff.t, "stiff_speed": CASE.omega0 + stiff.dphi,
            "stiff_stuck": stiff.mode == int(Mode.TORSIONAL_STICK), "t_soft": soft.t,
            "soft_speed": CASE.omega0 + soft.dphi, "surface_torque": soft.surface_torque,
            "motor_torque": soft.motor_torque, "top_speed": soft.top_speed, "T0": CASE.T0,
            "omega0": CASE.omega0}
    for key, (_, factor) in STARTS.items():
        for label, drive in (("stiff", None), ("soft", top)):
            first = _run(drive, factor, t_end / 2, 0)
            rest = first.continue_to(t_end, record_every=0)
            data[f"stick_{label}_{key}"] = rest.summary()["torsional_stick_fraction"]
    return data


def time_series_figure(data: dict) -> Figure:
    """Three panels: the bit speed (stiff and soft-torque), the torques, the top's speed."""
    fig = new_figure((7.0, 6.2), "The top drive's remedy on Figure 11's case "
                     f"(soft-torque tuning, $J/I = {INERTIA:g}$), from the nearly stopped bit")
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    shade(ax1, data["t"], data["stiff_stuck"])
    ax1.plot(data["t"], data["stiff_speed"], color="0.45", lw=0.7,
             label="stiff drive (the paper)")
    ax1.plot(data["t_soft"], data["soft_speed"], color="C0", lw=0.9, label="soft-torque")
    ax1.set_ylabel(r"bit speed $\omega_o + \dot\varphi$")
    ax1.legend(loc="upper right", fontsize=7.5)
    ax2.plot(data["t_soft"], data["surface_torque"], color="C1", lw=0.9,
             label="surface torque $T_s$")
    ax2.plot(data["t_soft"], data["motor_torque"], color="C2", lw=0.8, ls="--",
             label="motor torque $T_m$")
    ax2.axhline(data["T0"], color="0.6", lw=0.6, ls=":")
    ax2.set_ylabel("torque")
    ax2.legend(loc="upper right", fontsize=7.5)
    ax3.plot(data["t_soft"], data["top_speed"], color="C3", lw=0.9)
    ax3.axhline(data["omega0"], color="0.6", lw=0.6, ls=":")
    ax3.set_ylabel(r"top speed $\Omega_{top}$")
    ax3.set_xlabel(r"time $\tau$")
    finish_axes(ax1, ax2, ax3)
    return fig


def time_series_verdict(data: dict) -> Verdict:
    """The stick-slip of the stiff drive, and none with the tuning, from both starts."""
    claims = []
    for key, (name, _) in STARTS.items():
        claims.append(Claim.bound(f"stiff-sticks-{key}", f"share of time stopped, stiff drive, "
                                  f"from {name}", paper="torsional stick-slip on Figure 11's "
                                  "case (section 5)", value=data[f"stick_stiff_{key}"],
                                  lower=0.0, percent=True))
        claims.append(Claim.bound(f"soft-torque-smooth-{key}", f"share of time stopped, "
                                  f"soft-torque tuning, from {name}",
                                  paper="docs/control.md: the tuning ends the stick-slip",
                                  value=data[f"stick_soft_{key}"], upper=1e-12, percent=True))
    return Verdict(tuple(claims), "Stick fractions over the second half of each run.")


def gain_map_data(quick: bool = False) -> dict:
    """The stick fraction over a ``(kp, ki)`` grid from both starts, and the linear damping."""
    n = 8 if quick else 20
    t_end = 160.0 if quick else 240.0
    kps = 2.0 * np.sqrt(INERTIA) * np.logspace(-1.0, 1.0, n)
    kis = INERTIA * np.logspace(-1.5, 1.0, n)
    stick = np.full((2, n, n), np.nan)
    damping = np.full((n, n), np.nan)
    for i, kp in enumerate(kps):
        for j, ki in enumerate(kis):
            top = TopDrive.pi(INERTIA, kp, ki)
            damping[i, j] = linear_string_damping(top)[0]
            for s, (_, factor) in enumerate(STARTS.values()):
                first = _run(top, factor, t_end / 2, 0)
                stick[s, i, j] = first.continue_to(t_end, record_every=0).summary()[
                    "torsional_stick_fraction"]
    soft = TopDrive.soft_torque(INERTIA)
    return {"kp": kps, "ki": kis, "stick": stick, "damping": damping, "t_end": t_end,
            "soft_kp": soft.kp, "soft_ki": soft.ki, "soft_damping": soft_torque_damping(INERTIA),
            "soft_stick": np.array([_run(soft, f, t_end, 0).summary()[
                "torsional_stick_fraction"] for _, f in STARTS.values()])}


def gain_map_figure(data: dict) -> Figure:
    """Two panels (the starts): stick fraction in colour, linear damping in contours."""
    fig = new_figure((8.2, 3.8), f"Stick-slip against the PI gains, Figure 11's case, "
                     f"$J/I = {INERTIA:g}$ (second half of {data['t_end']:g} time units)")
    axes = fig.subplots(1, 2, sharey=True)
    for ax, ((name, _), stick) in zip(axes, zip(STARTS.values(), data["stick"])):
        mesh = ax.pcolormesh(data["ki"], data["kp"], stick, shading="nearest", cmap="Reds",
                             vmin=0.0, vmax=max(0.05, float(np.nanmax(data["stick"]))))
        levels = [0.05, 0.1, 0.15, 0.2]
        cs = ax.contour(data["ki"], data["kp"], data["damping"], levels=levels, colors="0.3",
                        linewidths=0.6)
        ax.clabel(cs, fontsize=6.5, fmt="%.2f")
        ax.plot([data["soft_ki"]], [data["soft_kp"]], marker="*", color="C0", ms=11,
                ls="none", label="soft-torque tuning")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$k_i = K_i / C$")
        ax.set_title(f"from {name}", fontsize=9)
    axes[0].set_ylabel(r"$k_p = K_p / \sqrt{C I}$")
    axes[0].legend(loc="lower left", fontsize=7.5)
    fig.colorbar(mesh, ax=axes, label="share of time the bit is stopped", shrink=0.9)
    return fig


def gain_map_verdict(data: dict) -> Verdict:
    """The tuning at the maximum of the linear damping, and free of stick from both starts."""
    best = float(np.nanmax(data["damping"]))
    claims = [
        Claim.bound("tuning-is-the-maximum", "largest linear damping on the grid, against the "
                    "soft-torque tuning's", paper="docs/control.md: 1 / (2 sqrt(j)) is the "
                    "most a PI gives", value=best / data["soft_damping"], upper=1.0 + 1e-9),
        Claim.bound("tuning-smooth", "share of time stopped with the tuning (the worse start)",
                    paper="docs/control.md: the tuning ends the stick-slip",
                    value=float(np.max(data["soft_stick"])), upper=1e-12, percent=True),
        Claim.bound("stick-somewhere", "share of the grid with stick-slip from the nearly "
                    "stopped bit", paper="weak gains leave the paper's stick-slip",
                    value=float(np.mean(data["stick"][1] > 0.0)), lower=0.0, percent=True),
    ]
    return Verdict(tuple(claims), "Colour: the simulated stick fraction; contours: the damping "
                   "ratio of the linear string with a free bit under the same gains.")


GALLERY = [
    GalleryEntry.beyond(
        "top-drive-fig11", "A top drive with the soft-torque tuning, Figure 11's case",
        shows="The paper's stick-slip with a stiff drive, and the same string under a PI "
              "top drive tuned by docs/control.md's rule: the bit speed, the torques, the "
              "top's speed.",
        caption="Top: the bit speed with the paper's stiff drive (grey, stick phases shaded) "
                "and with the soft-torque tuning (blue), from the nearly stopped bit. Middle: "
                "the surface torque (what the rig floor reads) and the motor torque, the "
                "nominal torque dotted. Bottom: the top drive's speed.",
        data=time_series_data, draw=time_series_figure, verdict=time_series_verdict,
        parameters=f"Figure 11's base ({CASE}); J/I = {INERTIA:g}, kp = 2 sqrt(J/I), "
                   "ki = J/I; 300 time units (quick: 120).",
        docs="control"),
    GalleryEntry.beyond(
        "top-drive-gains", "Stick-slip against the PI gains, Figure 11's case",
        shows="Where in the (kp, ki) plane the stick-slip ends, from both starts, with the "
              "linear string's damping and the soft-torque tuning at its maximum.",
        caption="Colour: the share of time the bit is stopped over the second half of each "
                "run; contours: the damping ratio of the linear string with a free bit under "
                "the same gains; star: the soft-torque tuning. Left: from the paper's start; "
                "right: from the nearly stopped bit.",
        data=gain_map_data, draw=gain_map_figure, verdict=gain_map_verdict,
        parameters=f"Figure 11's base ({CASE}); J/I = {INERTIA:g}; kp from 0.1 to 10 times "
                   "2 sqrt(J/I), ki from 0.03 to 10 times J/I, 20 x 20 (quick 8 x 8).",
        docs="control"),
]
