r"""Figures 3, 4 and 5 of the paper: the limit cycle of the fast axial subsystem (section 4).

The numbers come from :mod:`drillsim.axial.agreement` (shooting against the
approximation along Figure 5's sweeps, with the parameters the paper leaves open);
this module packs them into flat dicts (``figN_data``), draws them (``figN``) and
measures them against the paper's claims (``figN_verdict``).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..axial import CRITICAL_DELAY, approx_limit_cycle, equilibrium_speed
from ..axial.agreement import (CASE, LAM_N, QUANTITIES, SWEEPS, agreement, approx_curve,
                               cycle_arrays, period_offset, shoot, sweep_cycles)
from ..claims import Claim, Verdict
from . import GalleryEntry
from ..drawing.notation import label
from ..drawing.style import LEGEND_SIZE, TITLE_SIZE, finish_axes, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["LAM_N", "CASE", "SWEEPS", "EXCELLENT", "agreement", "period_offset",
           "fig3_data", "fig3", "fig3_verdict", "fig4_data", "fig4", "fig4_verdict",
           "fig5_data", "fig5", "fig5_verdict", "GALLERY"]

PI = math.pi

#: What "excellent" is taken to mean in the verdict of Figure 5, every relative
#: difference between the approximation and shooting within 5 %.
EXCELLENT = 0.05

_SWEEP_LABELS = {"tb_n": label("tb_n"), "vb0": label("vb0"), "tb_n0": label("tb_n0")}


# ----------------------------------------------------------------------------- data

def _case():
    cycle, status = shoot(**CASE)
    if cycle is None:
        raise RuntimeError(f"no limit cycle at the representative case {CASE}: {status}")
    return cycle


def fig3_data(quick: bool = False) -> dict:
    """The limit cycle of the representative case, by shooting (Figure 3).

    The case is :data:`~drillsim.axial.agreement.CASE`.

    ``quick`` changes nothing (one cycle takes about half a second).

    Returns
    -------
    dict
        The case's parameters; one period from the start of the slip phase
        (:func:`~drillsim.axial.agreement.cycle_arrays`); ``w2_equilibrium`` and
        ``C1 = vb0 tb_n0``.
    """
    data = dict(CASE)
    data.update(cycle_arrays(_case()))
    data["w2_equilibrium"] = float(equilibrium_speed(CASE["tb_n"], CASE["vb0"], CASE["tb_n0"]))
    data["C1"] = CASE["vb0"] * CASE["tb_n0"]
    return data


def fig4_data(quick: bool = False) -> dict:
    """The exact cycle of the representative case and the approximate one of section 4.2.

    Figure 4, at :data:`~drillsim.axial.agreement.CASE`.

    Returns
    -------
    dict
        The exact cycle as in :func:`fig3_data`; the approximate one sampled over
        one of its periods (``approx_s``, ``approx_w1``, ``approx_w2``,
        ``approx_friction``) with ``approx_period``, ``approx_max_friction``,
        ``approx_mean_friction``, ``approx_slip``, ``approx_stick``,
        ``approx_sliding``.  Both start at the beginning of their slip phase.
    """
    data = fig3_data(quick)
    a = approx_limit_cycle(**CASE)
    s = np.linspace(0.0, a.period, 1201)
    orbit = a.orbit(s[:-1])
    data.update({
        "approx_s": s[:-1], "approx_w1": orbit.w1, "approx_w2": orbit.w2,
        "approx_friction": orbit.friction, "approx_period": a.period,
        "approx_max_friction": a.max_friction, "approx_mean_friction": a.mean_friction,
        "approx_slip": a.slip, "approx_stick": a.stick, "approx_sliding": a.sliding,
    })
    return data


def fig5_data(quick: bool = False) -> dict:
    """Period, max and mean friction of the cycle along Figure 5's three sweeps.

    Parameters
    ----------
    quick : bool
        The coarse grids of :data:`~drillsim.axial.agreement.SWEEPS` (14 cycles instead of 66).

    Returns
    -------
    dict
        ``lam_n``, ``quick`` and, for each sweep ``k`` in ``("tb_n", "vb0", "tb_n0")``:
        ``k_fixed`` (the other two parameters), ``k_values`` (the grid), the results
        of :func:`~drillsim.axial.agreement.sweep_cycles` as ``k_<name>``, and the
        approximation on a fine grid, ``k_line``, ``k_line_period``, ``k_line_max``,
        ``k_line_mean``.
    """
    data = {"lam_n": LAM_N, "quick": bool(quick)}
    for key, sweep in SWEEPS.items():
        values = np.asarray(sweep["quick" if quick else "full"], dtype=float)
        data[f"{key}_fixed"] = dict(sweep["fixed"])
        data[f"{key}_values"] = values
        for name, array in sweep_cycles(key, values, LAM_N).items():
            data[f"{key}_{name}"] = array
        line, curves = approx_curve(key, values.min(), values.max(), lam_n=LAM_N)
        data[f"{key}_line"] = line
        for j, (quantity, _) in enumerate(QUANTITIES):
            data[f"{key}_line_{quantity}"] = curves[:, j]
    return data


# ----------------------------------------------------------------------------- drawing

_PHASE_COLOURS = ("tab:blue", "tab:red", "tab:green")
_PHASE_NAMES = ("slip", "stick", "sliding")


def _tile(s, y, period, copies):
    """A periodic signal over ``copies`` periods (the last sample closes the orbit)."""
    s = np.asarray(s, dtype=float)
    y = np.asarray(y, dtype=float)
    return (np.concatenate([s + k * period for k in range(copies)]),
            np.concatenate([y] * copies))


def _shade_phases(ax, bounds, period, copies):
    for k in range(copies):
        start = k * period
        for j, (a, b) in enumerate(bounds):
            if b > a:
                ax.axvspan(start + a, start + b, color=_PHASE_COLOURS[j], alpha=0.08, lw=0)


def _case_title(data):
    return (rf"{label('tb_n')} = {data['tb_n']:g}, {label('vb0')} = {data['vb0']:g}, "
            rf"{label('tb_n0')} = {data['tb_n0']:g}, {label('lam_n')} = {data['lam_n']:g}")


def fig3(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 3: the limit cycle in the plane ``(w1, w2)`` and in time, with ``lam_n gb``."""
    data = fig3_data(quick) if data is None else data
    s, w1, w2 = (np.asarray(data[k], dtype=float) for k in ("s", "w1", "w2"))
    friction = np.asarray(data["friction"], dtype=float)
    phase = np.asarray(data["phase"])
    T, vb0 = float(data["period"]), float(data["vb0"])
    fig = new_figure((11, 5.2), f"Figure 3: the axial limit cycle by shooting, "
                                f"{_case_title(data)}; period {T:.4f}")
    left, right = fig.subfigures(1, 2, width_ratios=[1, 1.25])
    ax = left.subplots()
    ax.axhline(-vb0, color="0.3", ls="--", lw=0.7, label=r"$w_2 = -\bar v_o$")
    for j in (0, 2):
        idx = np.flatnonzero(phase == j)
        # each phase is one contiguous arc of the period; join it to the next sample
        if idx.size:
            idx = np.append(idx, min(idx[-1] + 1, s.size - 1))
            ax.plot(w1[idx], w2[idx], "-", lw=2.2 if j == 2 else 1.6,
                    color=_PHASE_COLOURS[j], label=_PHASE_NAMES[j])
    stuck = phase == 1
    if stuck.any():
        ax.plot(w1[stuck][:1], w2[stuck][:1], "o", color=_PHASE_COLOURS[1], ms=7,
                label="stick (a point)")
    ax.plot([0.0], [float(data["w2_equilibrium"])], "kx", ms=7, label="equilibrium (unstable)")
    i = int(np.argmax(w2))
    ax.annotate("", xy=(w1[i + 5], w2[i + 5]), xytext=(w1[i], w2[i]),
                arrowprops=dict(arrowstyle="->", color="0.2"))
    ax.set_xlabel(label("w1"))
    ax.set_ylabel(label("w2"))
    ax.set_title(r"limit cycle in the plane $(w_1, w_2)$", fontsize=TITLE_SIZE)
    ax.legend(fontsize=LEGEND_SIZE, loc="center")
    finish_axes(ax)
    axes = right.subplots(3, 1, sharex=True)
    copies = 2
    bounds = [(0.0, data["slip"]), (data["slip"], data["slip"] + data["stick"]),
              (data["slip"] + data["stick"], T)]
    for a, y, name in zip(axes, (w1, w2, friction), ("w1", "w2", "friction_fast")):
        st, yt = _tile(s, y, T, copies)
        a.plot(st, yt, lw=1.0, color="k")
        _shade_phases(a, bounds, T, copies)
        a.set_ylabel(label(name))
        finish_axes(a)
    axes[1].axhline(-vb0, color="k", ls="--", lw=0.6)
    axes[2].axhline(float(data["lam_n"]), color="0.5", ls=":", lw=0.8)
    axes[2].text(0.01, 0.93, rf"{label('lam_n')} = {data['lam_n']:g} (dotted)",
                 transform=axes[2].transAxes, fontsize=8, va="top")
    axes[-1].set_xlabel(label("tau_bar") + " (origin: start of a slip phase)")
    axes[0].set_title("shaded: slip (blue), stick (red), sliding (green)", fontsize=TITLE_SIZE)
    return fig


def fig4(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 4: ``w1`` and ``w2`` of the exact cycle (top) above the approximate one (bottom)."""
    data = fig4_data(quick) if data is None else data
    fig = new_figure((9, 6.2), f"Figure 4: exact and approximate limit cycles, "
                               f"{_case_title(data)}")
    axes = fig.subplots(2, 1, sharex=True, sharey=True)
    copies = 2
    for ax, prefix, T, bounds, title in (
        (axes[0], "", float(data["period"]),
         [(0.0, data["slip"]), (data["slip"], data["slip"] + data["stick"]),
          (data["slip"] + data["stick"], data["period"])],
         f"exact (shooting): period {data['period']:.4f}, max friction "
         f"{data['max_friction']:.4f}, mean {data['mean_friction']:.4f}"),
        (axes[1], "approx_", float(data["approx_period"]),
         [(0.0, data["approx_slip"]), (data["approx_slip"], data["tb_n"]),
          (data["tb_n"], data["approx_period"])],
         rf"approximation (4.12)-(4.16): period $\pi + \bar\tau_n$ = "
         rf"{data['approx_period']:.4f}, $C_1$ = {data['approx_max_friction']:.4f}, "
         rf"mean (4.18) {data['approx_mean_friction']:.4f}"),
    ):
        s = np.asarray(data[prefix + "s"], dtype=float)
        for name, style in (("w1", "-"), ("w2", "-"), ("friction_fast", ":")):
            key = "friction" if name == "friction_fast" else name
            st, yt = _tile(s, data[prefix + key], T, copies)
            ax.plot(st, yt, style, lw=1.2 if style == "-" else 1.0, label=label(name))
        _shade_phases(ax, bounds, T, copies)
        ax.set_title(title, fontsize=TITLE_SIZE)
        finish_axes(ax)
        ax.legend(fontsize=LEGEND_SIZE + 0.5, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[1].set_xlabel(label("tau_bar") + " (origin: start of a slip phase)")
    return fig


def fig5(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 5: period, max and mean friction against ``tb_n``, ``vb0`` and ``tb_n0``.

    Dots: shooting; lines: the approximation.  A fourth row shows the relative
    differences ``approx / shooting - 1`` in percent.
    """
    data = fig5_data(quick) if data is None else data
    fig = new_figure((12, 11), "Figure 5: the axial limit cycle against the delay, the nominal "
                               "speed and the nominal delay (dots: shooting; lines: the "
                               "approximation of section 4.2)")
    axes = fig.subplots(4, 3, sharex="col")
    rows = (("period", r"period $\bar\tau_a$"), ("max", r"max " + label("friction_fast")),
            ("mean", r"mean $\lambda_n\langle\bar g\rangle_a$"))
    offset = period_offset(data)
    for col, key in enumerate(SWEEPS):
        x = np.asarray(data[f"{key}_values"], dtype=float)
        line = np.asarray(data[f"{key}_line"], dtype=float)
        fixed = data[f"{key}_fixed"]
        for row, (quantity, name) in enumerate(rows):
            ax = axes[row, col]
            approx = np.asarray(data[f"{key}_line_{quantity}"], dtype=float)
            exact = np.asarray(data[f"{key}_{quantity}"], dtype=float)
            ax.plot(line, approx, "-", color="tab:orange", lw=1.5, label="approximation")
            ax.plot(x, exact, "o", color="tab:blue", ms=4, label="shooting")
            # room above the highest curve: a constant approximation must not sit on the frame
            top = np.nanmax(np.concatenate([approx, exact]))
            ax.set_ylim(0.0, 1.12 * top)
            finish_axes(ax)
            if col == 0:
                ax.set_ylabel(name)
        if key == "tb_n":
            for ax in axes[:, 0]:
                ax.axvline(CRITICAL_DELAY, color="0.5", ls=":", lw=0.8)
                ax.axvline(PI, color="0.7", ls="--", lw=0.8)
            if np.isfinite(offset["median"]):
                xs = np.array([offset["slip"], x.max()])     # where there is a stick phase
                axes[0, 0].plot(xs, xs + offset["median"], ":", color="tab:blue", lw=1,
                                label=rf"$\bar\tau_n$ + {offset['median']:.4f}")
            axes[0, 0].text(CRITICAL_DELAY, 0.97, r" $\pi/\sqrt{2}$", fontsize=7, va="top",
                            transform=axes[0, 0].get_xaxis_transform())
        axes[0, col].set_title(", ".join(f"{_SWEEP_LABELS[k]} = {v:g}" for k, v in fixed.items())
                               + f", {label('lam_n')} = {data['lam_n']:g}", fontsize=TITLE_SIZE)
        ax = axes[3, col]
        for quantity, name in QUANTITIES:
            exact = np.asarray(data[f"{key}_{quantity}"], dtype=float)
            approx = np.asarray(data[f"{key}_approx_{quantity}"], dtype=float)
            ax.plot(x, 100 * (approx / exact - 1), "o-", ms=3, lw=0.8, label=name)
        ax.axhline(0.0, color="k", lw=0.6)
        finish_axes(ax)
        ax.set_xlabel(_SWEEP_LABELS[key])
        if col == 0:
            ax.set_ylabel("approximation / shooting - 1 (%)")
    axes[0, 0].legend(fontsize=LEGEND_SIZE, loc="upper left")
    axes[3, 0].legend(fontsize=LEGEND_SIZE)
    return fig


# ----------------------------------------------------------------------------- verdicts

def _pct(x):
    return f"{100 * x:+.2f} %"


def _phases_claim(name, quantity, paper, slip, stick, sliding):
    return Claim(name, quantity, paper,
                 f"slip {slip:.4f}, stick {stick:.4f}, sliding {sliding:.4f}",
                 "each phase lasts longer than 0", slip > 0 and stick > 0 and sliding > 0)


def fig3_verdict(data: dict) -> Verdict:
    """Figure 3's claims: the three phases, the origin, the friction's range, stability."""
    lo, hi = float(np.min(data["friction"])), float(np.max(data["friction"]))
    w1_0, w2_0 = float(data["w1"][0]), float(data["w2"][0]) + float(data["vb0"])
    claims = [
        _phases_claim("phases", "phases of the cycle, in order",
                      "slip, stick, sliding (section 4.1)", data["slip"], data["stick"],
                      data["sliding"]),
        Claim("origin", r"start of the slip phase $(w_1, w_2 + \bar v_o)$",
              r"$(0, 0)$: Figure 3's origin $w_1 = 0$, $w_2 = -\bar v_o$",
              f"({w1_0:.1e}, {w2_0:.1e})", "1e-8 and 1e-12",
              abs(w1_0) < 1e-8 and abs(w2_0) < 1e-12),
        Claim("friction-range", r"friction $\lambda_n \bar g$ over the cycle",
              r"in $[0, \lambda_n]$ (4.5)", f"[{lo:.5f}, {hi:.5f}]",
              rf"inside [0, {data['lam_n']:g}]", lo >= 0 and hi <= data["lam_n"], hi),
        Claim.bound("stable", "largest Floquet multiplier (modulus)",
                    paper="a stable limit cycle (section 4.1)", value=data["multiplier"],
                    upper=1.0),
        Claim.bound("periodic", "shooting residual", paper="a periodic orbit",
                    value=data["residual"], upper=1e-9, digits=2),
    ]
    notes = (f"Period {data['period']:.6f}. The largest friction, {data['max_friction']:.5f}, "
             r"is the stick value $-w_1(\bar\tau_k)$.")
    return Verdict(claims, notes)


def fig4_verdict(data: dict) -> Verdict:
    """Figure 4's claims: both cycles have a slip, a stick and a sliding phase."""
    rel = {k: data[f"approx_{k}"] / data[k] - 1 for k in ("period", "max_friction",
                                                          "mean_friction")}
    claims = [
        _phases_claim("exact-phases", "phases of the exact cycle (shooting)",
                      "slip, stick, sliding (Figure 4, top)", data["slip"], data["stick"],
                      data["sliding"]),
        _phases_claim("approx-phases", "phases of the approximate cycle (4.12)-(4.16)",
                      "slip, stick, sliding (Figure 4, bottom)", data["approx_slip"],
                      data["tb_n"] - data["approx_slip"], data["approx_sliding"]),
    ]
    notes = (f"Approximation against shooting at this case: period "
             f"{data['approx_period']:.4f} vs {data['period']:.4f} ({_pct(rel['period'])}), "
             f"max friction (the amplitude $C_1$) {data['approx_max_friction']:.4f} vs "
             f"{data['max_friction']:.4f} ({_pct(rel['max_friction'])}), mean friction "
             f"{data['approx_mean_friction']:.5f} vs {data['mean_friction']:.5f} "
             f"({_pct(rel['mean_friction'])}); slip {data['approx_slip']:.4f} vs "
             f"{data['slip']:.4f}, sliding {data['approx_sliding']:.4f} vs "
             f"{data['sliding']:.4f}. The approximate slip starts at $w_1 = C_1$ = "
             f"{data['C1']:.4f}, the exact one at $w_1$ = {data['w1'][0]:.1e}: the "
             r"approximation's last quarter ($w_1$ from 0 to $C_1$ at rest with zero "
             "friction) is not a solution of (4.4).")
    return Verdict(claims, notes)


def fig5_verdict(data: dict) -> Verdict:
    """Figure 5's claims: the 'excellent match' of the period, max and mean friction."""
    table = agreement(data)
    off = period_offset(data)
    claims = []
    for quantity, name in QUANTITIES:
        rows = [table[key, quantity] for key in SWEEPS]
        worst = max(max(abs(r["min"]), abs(r["max"])) for r in rows)
        lo, hi = min(r["min"] for r in rows), max(r["max"] for r in rows)
        claims.append(Claim(
            f"{quantity}-match", f"{name}: approximation / shooting - 1, every sweep",
            "'excellent match' (Figure 5, section 4.2)",
            f"{_pct(lo)} to {_pct(hi)}", f"within {100 * EXCELLENT:.0f} %",
            worst <= EXCELLENT, worst))
    per_sweep = []
    for quantity, name in QUANTITIES:
        parts = [f"{label(key)} in [{table[key, quantity]['range'][0]:.4g}, "
                 f"{table[key, quantity]['range'][1]:.4g}]: {_pct(table[key, quantity]['min'])}"
                 f" to {_pct(table[key, quantity]['max'])} (median "
                 f"{_pct(table[key, quantity]['median'])})" for key in SWEEPS]
        per_sweep.append(f"{name}: " + "; ".join(parts) + ".")
    failed = {key: int(np.sum(np.asarray(data[f"{key}_status"]) != "cycle")) for key in SWEEPS}
    notes = (" ".join(per_sweep)
             + rf" The shooting period is $\bar\tau_n$ + {off['median']:.6f} (spread "
             f"{off['spread']:.1e}) at the {off['n']} delays with a stick phase (those above "
             f"the slip duration {off['slip']:.4f}); the approximation says "
             rf"$\bar\tau_n + \pi$ = $\bar\tau_n$ + {PI:.6f}. Points without a shooting "
             "cycle: " + ", ".join(f"{label(k)}: {v}" for k, v in failed.items()) + ".")
    return Verdict(claims, notes)


_PARAMETERS_34 = (rf"$\bar\tau_n = \bar\tau_{{no}}$ = {CASE['tb_n']}, $\bar v_o$ = {CASE['vb0']} "
                  f"(Figure 5's first sweep at the nominal delay), $\\lambda_n$ = {LAM_N} (not "
                  r"given in the paper; chosen above the amplitude $\bar v_o \bar\tau_{no}$ = "
                  "0.4284); shooting with 48 nodes, tol 1e-10, ds = 0.02.")

GALLERY = [
    GalleryEntry.paper(
        3, shows="the axial limit cycle: its phase plane and time series",
        caption=r"Axial limit cycle in the space $(w_1, w_2)$ and the corresponding evolution "
                r"of $w_1$, $w_2$, and $\lambda_n \bar g(w_2)$ in time.",
        data=fig3_data, draw=fig3, verdict=fig3_verdict, parameters=_PARAMETERS_34,
        docs="axial"),
    GalleryEntry.paper(
        4, shows="the exact axial cycle above the approximate one",
        caption=r"Top: Limit cycle of $w_1$ and $w_2$ with $\bar\tau$. Bottom: Approximated "
                r"limit cycle of $w_1$ and $w_2$ in terms of $\bar\tau$.",
        data=fig4_data, draw=fig4, verdict=fig4_verdict, parameters=_PARAMETERS_34,
        docs="axial"),
    GalleryEntry.paper(
        5, shows="period and friction of the axial cycle: shooting against the approximation",
        caption=r"Top: Period of the axial limit cycle for different values of $\bar\tau_n$, "
                r"$\bar v_o$ and $\bar\tau_{no}$. Middle: Maximum values of $\bar g(w_2)$ with "
                r"respect to $\bar\tau_n$ ($\bar v_o = 0.063$, $\bar\tau_{no} = 6.8$), "
                r"$\bar v_o$ ($\bar\tau_n = 6.8$, $\bar\tau_{no} = 5.8$), and $\bar\tau_{no}$ "
                r"($\bar v_o = 0.043$, $\bar\tau_{no} = 10.18$) (shooting method). Bottom: "
                "Comparison between the results obtained with the approximative and the fast "
                "systems.",
        data=fig5_data, draw=fig5, verdict=fig5_verdict,
        parameters=r"$\bar\tau_n$ in [2.23, 16] with $\bar v_o$ = 0.063, $\bar\tau_{no}$ = "
                   r"6.8; $\bar v_o$ in [0.005, 0.08] with $\bar\tau_n$ = 6.8, $\bar\tau_{no}$ "
                   r"= 5.8; $\bar\tau_{no}$ in [0.5, 11] with $\bar v_o$ = 0.043, $\bar\tau_n$ "
                   r"= 10.18 (the caption's second $\bar\tau_{no}$ = 10.18 read as "
                   rf"$\bar\tau_n$, see the errata); $\lambda_n$ = {LAM_N} throughout (not "
                   r"given in the paper; above $\bar v_o \bar\tau_{no}$ on every sweep, max "
                   "0.473). Quick mode: 14 points. Dots: shooting (48 nodes, tol 1e-10); "
                   r"lines: (4.16)-(4.18), $\bar\tau_n \geq \pi$.",
        docs="axial"),
]
