r"""Figures 8, 11, 14 and 15: time series and phase planes of the full and reduced models.

The parameter sets and the comparisons are :mod:`drillsim.torsional.comparison`;
the measures of a run :mod:`drillsim.torsional.diagnostics`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ...claims import Claim, Verdict
from ...cycles import event_times, loop_period, stick_slip_periods
from ...model import default_dt, simulate_fixed as simulate
from ...torsional import linear_damping
from ...torsional import diagnostics as D
from ...torsional import simulate as simulate_reduced
from ...torsional.comparison import FIG8, FIG14, FIG15, growth_comparison
from .. import GalleryEntry
from ...drawing.notation import label
from ...drawing.style import (LEGEND_SIZE, TITLE_SIZE, finish_axes, legend_in_empty_space,
                              log_ticks, new_figure, shade)

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["fig8_data", "fig8", "fig8_verdict", "fig11_data", "fig11", "fig11_verdict",
           "fig14_data", "fig14", "fig14_verdict", "fig15_data", "fig15", "fig15_verdict",
           "GALLERY"]

TWO_PI = 2.0 * math.pi


def _pct(x):
    return f"{100.0 * x:+.1f} %"


# ============================================================================ Figure 8

def fig8_data(quick: bool = False) -> dict:
    """The true delay (2.12) and (5.5) over three stick-slip cycles of the fig11 case."""
    dc = D.delay_comparison(simulate(FIG8, 150.0), cycles=3)
    return {
        "t": dc.t, "tau_n": dc.tau_n, "approx": dc.approx, "speed": dc.speed,
        "sticking": dc.sticking.astype(np.int8), "boundaries": dc.boundaries,
        "tau_n0": dc.tau_n0, "omega0": FIG8.omega0,
        "median_error": dc.median_error, "p90_error": dc.p90_error,
        "fraction_within_5pc": dc.fraction_within_5pc, "fast_error": dc.fast_error,
        "max_stick_delay": dc.max_stick_delay, "stick_fraction": dc.stick_fraction,
    }


def fig8(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 8."""
    d = fig8_data(quick) if data is None else data
    t, tau, approx = (np.asarray(d[k]) for k in ("t", "tau_n", "approx"))
    stick = np.asarray(d["sticking"]).astype(bool)
    fig = new_figure((8, 5.6), "Figure 8: the true delay against (5.5) over three torsional "
                               "stick-slip cycles (grey: torsional stick)")
    ax, ax2 = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(t, tau / d["tau_n0"], color="k", lw=1.0, label=r"true delay $\tau_n$ (2.12)")
    ax.plot(t, approx / d["tau_n0"], color="tab:red", lw=0.9, ls="--",
            label=r"$2\pi / (n(\omega_o + \dot\varphi))$ (5.5)")
    ax.set_ylim(0, max(4.0, 1.1 * float(np.nanmax(tau / d["tau_n0"]))))
    ax.set_ylabel(r"delay / $\tau_{no}$")
    shade(ax, t, stick)
    ax.legend(loc="upper left", fontsize=LEGEND_SIZE + 0.5)
    ax2.plot(t, np.asarray(d["speed"]) / d["omega0"], color="tab:blue", lw=0.8)
    shade(ax2, t, stick)
    ax2.set_ylabel(r"$(\omega_o + \dot\varphi) / \omega_o$")
    ax2.set_xlabel(label("tau"))
    finish_axes(ax, ax2)
    return fig


def fig8_verdict(data: dict) -> Verdict:
    """Figure 8's claims: (5.5) holds in slip and fails in torsional stick."""
    d = data
    claims = [
        Claim.bound("valid-in-slip", "share of the slip time with (5.5) within 5 % of the "
                    r"true delay $\tau_n$", paper=r"$\tau_n \approx 2\pi/(n(\omega_o + "
                    r"\dot\varphi))$ (5.5) while the bit slips", value=d["fraction_within_5pc"],
                    lower=0.25, percent=True, measured=f"{100 * d['fraction_within_5pc']:.0f} %"),
        Claim.bound("fails-in-stick", r"largest true delay in stick, in units of $\tau_{no}$",
                    paper="(5.5) 'is no longer valid when the bit is in the torsional stick "
                          "phase'", value=d["max_stick_delay"], lower=2.0, digits=3),
    ]
    notes = (f"Torsional stick takes {100 * d['stick_fraction']:.1f} % of the three cycles; "
             "(5.5) is infinite there, while the true delay grows linearly (no angle passes). "
             f"Relative error of (5.5) over the slip: median {100 * d['median_error']:.1f} %, "
             f"90th percentile {100 * d['p90_error']:.0f} % (as the bit slows into and "
             f"accelerates out of stick), largest {100 * d['fast_error']:.1f} % while the bit "
             r"turns at least at $\omega_o$: (5.5) is also visibly lagged in the fast slip "
             "phase, where the speed changes by a good part of itself within one delay.")
    return Verdict(claims, notes)


# =========================================================================== Figure 11

def fig11_data(quick: bool = False) -> dict:
    """The stick-slip time series of the fig11 preset."""
    p = FIG8
    res = simulate(p, 150.0)
    t = res.t
    late = t >= 75.0
    m = (t >= 120.0) & (t <= 135.0)
    first = event_times(res, "torsional_stick")
    out = {
        "t": t[::8], "dphi": res.dphi[::8],
        "t_zoom": t[m], "du_zoom": res.du[m], "dphi_zoom": res.dphi[m],
        "v0": p.v0, "omega0": p.omega0,
        "max_speed_ratio": float((p.omega0 + res.dphi[late]).max() / p.omega0),
        "stick_fraction": float(np.mean(res.mode[late] == 3)),
        "first_stick": float(first[0]) if first.size else np.nan,
        "std_dphi": res.summary()["std_dphi"], "status": res.status,
    }
    out.update(stick_slip_periods(res, 75.0))
    return out


def fig11(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 11."""
    d = fig11_data(quick) if data is None else data
    fig = new_figure((8, 7), r"Figure 11 (fig11 preset): growth to torsional stick-slip "
                             r"($\dot\varphi = -\omega_o$ dotted), and a zoom")
    axes = fig.subplots(3, 1)
    axes[0].plot(d["t"], d["dphi"], color="tab:red", lw=0.6)
    axes[0].axhline(-d["omega0"], color="0.5", lw=0.6, ls=":")
    axes[0].set_ylabel(label("dphi"))
    axes[0].set_xlabel(label("tau"))
    axes[1].plot(d["t_zoom"], d["dphi_zoom"], color="tab:red", lw=0.8)
    axes[1].set_ylabel(label("dphi"))
    axes[2].plot(d["t_zoom"], d["du_zoom"], color="tab:blue", lw=0.4)
    axes[2].axhline(-d["v0"], color="0.5", lw=0.6, ls=":")
    axes[2].set_ylabel(label("du"))
    axes[2].set_xlabel(label("tau"))
    finish_axes(*axes)
    return fig


def fig11_verdict(data: dict) -> Verdict:
    """Figure 11's claims: stick-slip in both directions at strongly different frequencies."""
    d = data
    ratio = d["torsional_period"] / d["axial_period"]
    claims = [
        Claim("torsional-stick-slip", r"torsional stick phases after $\tau$ = 75",
              "stick-slip torsional vibrations (caption)", str(d["torsional_sticks"]),
              "at least 3", d["torsional_sticks"] >= 3, d["torsional_sticks"]),
        Claim("axial-stick-slip", r"axial stick phases after $\tau$ = 75",
              "stick-slip axial vibrations (caption)", str(d["axial_sticks"]),
              "more than 10", d["axial_sticks"] > 10, d["axial_sticks"]),
        Claim.bound("frequencies", "torsional period / axial period",
                    paper=r"the frequency of $\dot\varphi$ 'differs strongly' from that of "
                          r"$\dot u$ (caption)", value=ratio, lower=5.0, digits=3),
    ]
    notes = (rf"Torsional stick-slip from $\tau$ = {d['first_stick']:.1f} on "
             f"({100 * d['stick_fraction']:.1f} % of the time after 75 stopped). Torsional "
             rf"period {d['torsional_period']:.3f} (about $2\pi$), axial period "
             f"{d['axial_period']:.4f} (median interval between axial sticks). The bit reaches "
             rf"{d['max_speed_ratio']:.2f} $\omega_o$ in slip (the introduction: 'up to two "
             "times the nominal angular velocity').")
    return Verdict(claims, notes)


# =========================================================================== Figure 14

_CASES14 = (("a", 0.3), ("b", 1.3))


def fig14_data(quick: bool = False) -> dict:
    """phi'(t) for beta = 0.3 and 1.3, full and reduced, and their growth rates."""
    T = 200.0
    out = {"T": T}
    for tag, beta in _CASES14:
        p = FIG14.replace(beta=beta)
        out.update({f"{tag}_{k}": v for k, v in growth_comparison(p, T).items()})
        out[f"{tag}_beta"] = beta
        out[f"{tag}_omega0"] = p.omega0
    return out


_RUN_NAMES = {"nominal": "full, default start", "settled": "full, axial cycle settled",
              "reduced": "reduced (5.7) from (5.10)"}


def fig14(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 14."""
    d = fig14_data(quick) if data is None else data
    fig = new_figure((10, 6), r"Figure 14: $n$ = 6, $\psi$ = 50, $\mathcal{W}_o - \lambda$ = 2, "
                              r"$\omega_o$ = 5")
    axes = fig.subplots(2, 2, gridspec_kw={"width_ratios": [2, 1]})
    for row, (tag, _) in enumerate(_CASES14):
        ax, ax2 = axes[row]
        ax.plot(d[f"{tag}_nominal_t"], d[f"{tag}_nominal_dphi"], color="k", lw=0.5,
                label=_RUN_NAMES["nominal"])
        ax.plot(d[f"{tag}_reduced_t"], d[f"{tag}_reduced_dphi"], color="tab:red", lw=0.8,
                label=_RUN_NAMES["reduced"])
        ax.set_ylabel(label("dphi"))
        ax.set_title(rf"({tag}) $\beta$ = {d[f'{tag}_beta']:g}", fontsize=TITLE_SIZE)
        legend_in_empty_space(ax, fontsize=LEGEND_SIZE)
        for name, style in (("nominal", "k-"), ("settled", "b-"), ("reduced", "r-")):
            ax2.semilogy(d[f"{tag}_{name}_amp_t"], d[f"{tag}_{name}_amp"], style, lw=0.9,
                         label=_RUN_NAMES[name])
        t = np.asarray(d[f"{tag}_reduced_amp_t"])
        a0 = float(np.asarray(d[f"{tag}_reduced_amp"])[0])
        ax2.semilogy(t, a0 * np.exp(d[f"{tag}_linear_rate"] * (t - t[0])), "r:", lw=0.8,
                     label="linear (5.8)")
        ax2.set_ylim(1e-4, 20)
        log_ticks(ax2)
        ax2.set_ylabel(r"amplitude of $\varphi$ per $2\pi$")
        ax2.legend(fontsize=LEGEND_SIZE - 1)
        for a in (ax, ax2):
            finish_axes(a)
            a.set_xlabel(label("tau"))
    return fig


def fig14_verdict(data: dict) -> Verdict:
    """Figure 14's claims: beta = 0.3 grows into stick-slip, beta = 1.3 decays."""
    d = data
    runs = ("nominal", "reduced", "settled")
    sticks = lambda tag: ", ".join(f"{d[f'{tag}_{r}_sticks']}" for r in runs)
    amp = np.asarray(d["b_nominal_amp"])
    claims = [
        Claim("a-stick-slip", r"$\beta$ = 0.3: torsional stick phases (full from its default "
              "start, reduced, full settled)", "stick-slip (Figure 14(a))", sticks("a"),
              "at least one in each run", all(d[f"a_{r}_sticks"] > 0 for r in runs)),
        Claim("b-no-stick", r"$\beta$ = 1.3: torsional stick phases (same three runs)",
              "none (Figure 14(b))", sticks("b"), "none in any run",
              all(d[f"b_{r}_sticks"] == 0 for r in runs)),
        Claim.bound("b-decays", r"$\beta$ = 1.3: the full model's amplitude, last / first",
                    paper=r"'$\beta > 1$ guarantees positive damping' (section 5.3)",
                    value=amp[-1] / amp[0], upper=0.1,
                    measured=f"{amp[0]:.3f} to {amp[-1]:.4f} over T = {d['T']:g}"),
    ]
    notes = (r"Growth rates, linearisation (5.8) / reduced model / full model: (a) "
             f"{d['a_linear_rate']:.4f} / {d['a_reduced_rate']:.4f} / {d['a_full_rate']:.4f} "
             f"(full: {_pct(d['a_full_rate'] / d['a_linear_rate'] - 1)}); (b) "
             f"{d['b_linear_rate']:.4f} / {d['b_reduced_rate']:.4f} / {d['b_full_rate']:.4f} "
             f"(full: {_pct(d['b_full_rate'] / d['b_linear_rate'] - 1)}).")
    return Verdict(claims, notes)


# =========================================================================== Figure 15

def fig15_data(quick: bool = False) -> dict:
    """Trajectories in the (phi, phi') plane above omega_s, full and reduced."""
    p = FIG15
    T = 100.0 if quick else 300.0
    out = {"T": T, "omega0": p.omega0, "omega_s": p.omega_s,
           "amplitudes": np.array([0.5, 1.0, 2.0])}
    for i, a in enumerate(out["amplitudes"]):
        res = simulate(p, T, state0=(0.0, 0.0, 0.0, float(a)))
        out[f"full{i}_phi"] = res.phi[::4]
        out[f"full{i}_dphi"] = res.dphi[::4]
        tm, am = D.torsional_amplitude(res)
        out[f"full{i}_rate"] = D.fit_growth(tm, am, 0.0, np.inf).rate
        out[f"full{i}_amp_first"], out[f"full{i}_amp_last"] = float(am[0]), float(am[-1])
        out[f"full{i}_loop"] = loop_period(res)
        out[f"full{i}_sticks"] = int(event_times(res, "torsional_stick").size)
        out[f"full{i}_min_speed"] = float(p.omega0 + res.dphi.min())
    for i, a in enumerate((0.5, 1.0)):
        red = simulate_reduced(p, T, state0=(0.0, a), dt=default_dt(p))
        out[f"reduced{i}_phi"] = red.phi[::4]
        out[f"reduced{i}_dphi"] = red.dphi[::4]
        tm, am = D.torsional_amplitude(red)
        out[f"reduced{i}_amp_first"], out[f"reduced{i}_amp_last"] = float(am[0]), float(am[-1])
        out[f"reduced{i}_sticks"] = int(event_times(red, "torsional_stick").size)
    out["linear_damping"] = linear_damping(p)
    return out


def fig15(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 15."""
    d = fig15_data(quick) if data is None else data
    fig = new_figure((11, 4.8))
    ax, ax2 = fig.subplots(1, 2)
    colors = ("tab:blue", "tab:purple", "k")
    for i, a in enumerate(d["amplitudes"]):
        ax.plot(d[f"full{i}_phi"], d[f"full{i}_dphi"], color=colors[i], lw=0.3,
                label=rf"full, $\dot\varphi(0)$ = {a:g}")
    ax.plot(d["reduced0_phi"], d["reduced0_dphi"], color="tab:red", lw=1.0, ls="--",
            label=r"reduced, $\dot\varphi(0)$ = 0.5")
    ax.axhline(d["omega_s"] - d["omega0"], color="0.5", lw=0.6, ls=":")
    ax.text(-2.3, d["omega_s"] - d["omega0"], r"$\omega_o + \dot\varphi = \omega_o^s$",
            fontsize=7, va="bottom")
    ax.set_xlabel(label("phi"))
    ax.set_ylabel(label("dphi"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=LEGEND_SIZE, loc="upper right")
    ax.set_title(rf"Figure 15: $\omega_o$ = {d['omega0']:g} > $\omega_o^s$ = {d['omega_s']:.2f}, "
                 f"T = {d['T']:g}", fontsize=TITLE_SIZE)
    ax2.plot(d["reduced1_phi"], d["reduced1_dphi"], color="tab:red", lw=0.5)
    ax2.set_xlabel(label("phi"))
    ax2.set_ylabel(label("dphi"))
    ax2.set_title(r"reduced model from $\dot\varphi(0)$ = 1: the speed dips below $\omega_o^s$,"
                  "\n" r"$G_a > 0$ there, and the orbit grows into stick-slip",
                  fontsize=TITLE_SIZE)
    finish_axes(ax, ax2)
    return fig


def fig15_verdict(data: dict) -> Verdict:
    """Figure 15's claims: loops of 2 pi, slow amplification, a marginal reduced model."""
    d = data
    loops = [d[f"full{i}_loop"] for i in range(3)]
    rates = [d[f"full{i}_rate"] for i in range(3)]
    worst = max(abs(lp / TWO_PI - 1) for lp in loops)
    reduced_change = d["reduced0_amp_last"] / d["reduced0_amp_first"] - 1
    claims = [
        Claim.bound("loop-period", r"each loop of the full model, relative to $2\pi$ (largest "
                    "deviation)", paper=r"'each loop takes about $2\pi$' (section 5.4)",
                    value=worst, upper=0.02,
                    measured=", ".join(f"{lp:.4f}" for lp in loops)),
        Claim("slow-amplification", r"full model: amplitude growth rates for $\dot\varphi(0)$ = "
              "0.5, 1, 2, and torsional stick phases",
              "'a slow amplification of the torsional vibrations in the full model'",
              ", ".join(f"{r:.3e}" for r in rates) + "; stick phases: "
              + ", ".join(str(d[f"full{i}_sticks"]) for i in range(3)),
              "every rate above 0, no stick",
              all(r > 0 for r in rates) and all(d[f"full{i}_sticks"] == 0 for i in range(3))),
        Claim.bound("reduced-marginal", r"reduced model from $\dot\varphi(0)$ = 0.5: change of "
                    "amplitude", paper=r"marginally stable: $G_a = 0$ above $\omega_o^s$, "
                    r"$\ddot\varphi + \varphi = 0$ (sections 5.2, 5.4)",
                    value=abs(reduced_change), upper=1e-3,
                    measured=f"{d['reduced0_amp_first']:.4f} to {d['reduced0_amp_last']:.4f}"),
        Claim.bound("reduced-leaves", r"reduced model from $\dot\varphi(0)$ = 1: amplitude, "
                    "last / first", paper=r"$G_a > 0$ once the speed dips below $\omega_o^s$",
                    value=d["reduced1_amp_last"] / d["reduced1_amp_first"], lower=2.0,
                    measured=f"{d['reduced1_amp_first']:.3f} to {d['reduced1_amp_last']:.3f}"),
    ]
    spread = (max(rates) - min(rates)) / max(rates)
    notes = (f"The full model grows by {100 * (math.exp(rates[0] * TWO_PI) - 1):.3f} % per loop, "
             f"the same for the three amplitudes within {100 * spread:.2g} % (a linear effect, "
             r"not the switching of $G_a$), so the loop keeps whatever amplitude it starts "
             "with: 'the amplitude strongly depends on the initial conditions'. The reduced "
             r"model is the harmonic oscillator while the speed stays above $\omega_o^s$ "
             f"(damping (5.8) {d['linear_damping']:g}); from $\\dot\\varphi(0)$ = 1 it has "
             f"{d['reduced1_sticks']} torsional stick phases over T = {d['T']:g}, whereas the "
             f"full model from 1 and 2 (minimum speed {d['full1_min_speed']:.2f}, "
             rf"{d['full2_min_speed']:.2f} < $\omega_o^s$ = {d['omega_s']:.2f}) keeps its slow "
             "growth: the quasi-limit-cycle region of the full model is larger than the "
             "reduced model's (section 6.2.2).")
    return Verdict(claims, notes)


# ============================================================================= gallery

GALLERY = [
    GalleryEntry.paper(
        8, shows=r"the true delay $\tau_n$ against its approximation (5.5)",
        caption=r"Comparison between the real delay $\tau_n$ and the approximation "
                r"$2\pi / (n(\omega_o + \dot\varphi))$ during three stick-slip cycles.",
        data=fig8_data, draw=fig8, verdict=fig8_verdict,
        parameters=r"drillsim's fig11 preset: $n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, "
                   r"$\mathcal{W}_o$ = 3.44, $\omega_o$ = 4 (Figure 11's caption), $\lambda$ = "
                   "2.3 (chosen by the preset; the caption of Figure 8 gives no parameters). "
                   r"Default start (nominal state, $\dot\varphi(0) = 10^{-3}\omega_o$), T = 150, "
                   "the last three complete stick-slip cycles.",
        docs="torsional"),
    GalleryEntry.paper(
        11, shows="axial and torsional stick-slip at strongly different frequencies",
        caption=r"Stick-slip torsional and axial vibrations. The frequency of the torsional "
                r"dynamics $\dot\varphi$ differs strongly from the axial dynamics $\dot u$ "
                r"($n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\omega_o$ = 4, $\mathcal{W}_o$ = "
                "3.44).",
        data=fig11_data, draw=fig11, verdict=fig11_verdict,
        parameters=r"drillsim's fig11 preset: the caption's $n$ = 6, $\psi$ = 63.1, $\beta$ = "
                   r"0.276, $\omega_o$ = 4, $\mathcal{W}_o$ = 3.44, and $\lambda$ = 2.3 (chosen; "
                   r"$\mathcal{W}_o/\lambda$ = 1.50 < 2; the caption may mean "
                   r"$\mathcal{W}_o - \lambda$ = 3.44, see the errata). Default start, T = 150.",
        docs="torsional"),
    GalleryEntry.paper(
        14, shows=r"torsional growth for $\beta$ = 0.3 and decay for $\beta$ = 1.3",
        caption=r"Different types of evolution of the torsional vibrations when $n$ = 6, "
                r"$\psi$ = 50, $\mathcal{W}_o - \lambda$ = 2, $\omega_o$ = 5; (a) $\beta$ = 0.3, "
                r"(b) $\beta$ = 1.3; after [18].",
        data=fig14_data, draw=fig14, verdict=fig14_verdict,
        parameters=r"The caption's $n$ = 6, $\psi$ = 50, $\mathcal{W}_o - \lambda$ = 2, "
                   r"$\omega_o$ = 5, $\beta$ = 0.3 and 1.3; $\lambda$ = 4, $\mathcal{W}_o$ = 6 "
                   "(chosen). Full model from its default start (nominal state, "
                   r"$\dot\varphi(0) = 10^{-3}\omega_o$, as in [18]) and from the equilibrium "
                   "(5.10) with its axial cycle settled; reduced model (5.7) from (5.10) with "
                   r"$\dot\varphi(0) = 10^{-3}\omega_o$; T = 200.",
        docs="torsional"),
    GalleryEntry.paper(
        15, shows=r"the quasi-limit cycle above $\omega_o^s$, full and reduced",
        caption=r"Quasi-limit cycle in the phase plane $(\varphi, \dot\varphi)$. The parameters "
                r"are $n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\omega_o$ = 10, "
                r"$\mathcal{W}_o - \lambda$ = 3.44.",
        data=fig15_data, draw=fig15, verdict=fig15_verdict,
        parameters=r"The caption's $n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\omega_o$ = 10, "
                   r"$\mathcal{W}_o - \lambda$ = 3.44; $\lambda$ = 6.88, $\mathcal{W}_o$ = "
                   "10.32 (chosen). The paper gives no initial condition: drillsim starts the "
                   r"full model from the nominal state with $\dot\varphi(0)$ = 0.5, 1 and 2 "
                   r"(chosen; from the default kick $10^{-3}\omega_o$ it stays a circle of "
                   r"radius 0.01) and the reduced model from $\dot\varphi(0)$ = 0.5 and 1; "
                   "T = 300 (100 in quick mode).",
        docs="torsional"),
]
