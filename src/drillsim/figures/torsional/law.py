r"""Figures 9 and 10: the velocity-weakening law $G_a$ (5.6) and the mean torque on bit."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ...claims import Claim, Verdict
from ...torsional import G_a, cutoff_speed, dG_a, numerical_law
from ...torsional import diagnostics as D
from ...torsional.comparison import FIG9, FIG10, full_model_law
from .. import GalleryEntry
from ...drawing.notation import label
from ...drawing.style import LEGEND_SIZE, TITLE_SIZE, finish_axes, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["fig9_data", "fig9", "fig9_verdict", "fig10_data", "fig10", "fig10_verdict",
           "GALLERY"]


def _pct(x):
    return f"{100.0 * x:+.1f} %"


def _yes(flag):
    return "yes" if flag else "no"


# ============================================================================ Figure 9

def fig9_data(quick: bool = False) -> dict:
    """G_a against psi and against omega, with the full model's own law."""
    p = FIG9
    psi = np.logspace(np.log10(8.0), 3.0, 300)
    g_psi = np.array([G_a(4.0, p.replace(psi=float(s))) for s in psi])
    psi_pts = np.array([20.0, 63.1, 500.0] if quick else [15.0, 20.0, 30.0, 63.1, 100.0,
                                                         200.0, 500.0, 1000.0])
    g_psi_full = np.array([full_model_law(p.replace(psi=float(s)), 4.0) for s in psi_pts])
    omega = np.linspace(0.0, 11.0, 1101)
    om_pts = np.array([0.5, 2.0, 4.0, 6.0, 8.0, 9.0, 9.5] if quick else
                      [0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.1, 9.3,
                       9.5, 10.0])
    marks = np.array([1.0, 3.0, 6.0])
    out = {
        "psi": psi, "G_psi": g_psi, "psi_points": psi_pts, "G_psi_full": g_psi_full,
        "G_psi_points": np.array([G_a(4.0, p.replace(psi=float(s))) for s in psi_pts]),
        "omega_s_psi_points": np.array([p.replace(psi=float(s)).omega_s for s in psi_pts]),
        "omega": omega, "G_omega": G_a(omega, p), "G_formula": G_a(omega, p, cutoff="formula"),
        "omega_points": om_pts, "G_omega_full": np.array([full_model_law(p, w) for w in om_pts]),
        "G_omega_points": G_a(om_pts, p),
        "omega0_marks": marks, "G_marks": G_a(marks, p), "dG_marks": dG_a(marks, p),
        "omega_s": p.omega_s, "formula_zero": cutoff_speed(p, "formula"),
        "jump": float(G_a(p.omega_s * (1 - 1e-12), p)), "G0": float(G_a(0.0, p)),
        "quick": bool(quick),
    }
    if not quick:
        law = numerical_law(p)
        out["omega_numerical"] = law.omega
        out["G_numerical"] = law.gbar
        out["numerical_cutoff"] = law.cutoff
    return out


def fig9(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 9."""
    d = fig9_data(quick) if data is None else data
    fig = new_figure((10, 4))
    a, b = fig.subplots(1, 2)
    a.plot(d["psi"], d["G_psi"], color="k", label=r"$G_a$ (5.6)")
    a.plot(d["psi_points"], d["G_psi_full"], "o", color="tab:blue", ms=5, mfc="none",
           label=r"full model, rotation held: $\langle g\rangle$")
    a.set_xscale("log")
    a.set_xlabel(label("psi"))
    a.set_ylabel(label("G_a"))
    a.set_title(r"$n = 6$, $\omega_o+\dot\varphi = 4$, $\mathcal{W}_o = 8$, $\lambda = 5.4$",
                fontsize=TITLE_SIZE)
    a.legend(fontsize=LEGEND_SIZE + 0.5)
    om = np.asarray(d["omega"])
    b.plot(om, d["G_formula"], color="0.6", ls="--", lw=0.9,
           label="(5.6) continued to its zero")
    b.plot(om, d["G_omega"], color="k", label=r"$G_a$, zero above $\omega_o^s$")
    if "G_numerical" in d:
        b.plot(d["omega_numerical"], d["G_numerical"], color="tab:green", lw=1.0,
               label="numerical law (shooting)")
    b.plot(d["omega_points"], d["G_omega_full"], "o", color="tab:blue", ms=5, mfc="none",
           label="full model, rotation held")
    for w, g, s in zip(d["omega0_marks"], d["G_marks"], d["dG_marks"]):
        x = np.linspace(w - 1.2, w + 1.2, 2)
        b.plot(x, g + s * (x - w), color="tab:red", lw=0.8)
        b.plot([w], [g], "s", color="tab:red", ms=4)
        b.annotate(rf"$\omega_o={w:g}$", (w, g), textcoords="offset points", xytext=(4, 6),
                   fontsize=7, color="tab:red")
    b.axvline(d["omega_s"], color="0.5", lw=0.6, ls=":")
    b.text(d["omega_s"], 0.02, r" $\omega_o^s$ = %.2f" % d["omega_s"], fontsize=7)
    b.set_xlabel(label("speed"))
    b.set_ylabel(label("G_a"))
    b.set_ylim(bottom=-0.01)
    b.set_title(r"$\psi = 63.1$ (tangents at $\omega_o$ = 1, 3, 6: slope $G_a'$)",
                fontsize=TITLE_SIZE)
    b.legend(fontsize=LEGEND_SIZE)
    finish_axes(a, b)
    return fig


def fig9_verdict(data: dict) -> Verdict:
    """Figure 9's claims: G_a grows with psi, falls with the speed, vanishes above omega_s."""
    d = data
    g_psi = np.asarray(d["G_psi"])
    inc_psi = bool(np.all(np.diff(g_psi[g_psi > 0]) > 0))
    om, g = np.asarray(d["omega"]), np.asarray(d["G_omega"])
    below = om < d["omega_s"]
    dec_om = bool(np.all(np.diff(g[below]) < 0))
    zero_above = bool(np.all(g[~below] == 0))
    claims = [
        Claim("increasing-in-psi", r"$G_a$ against $\psi$ (where positive)",
              "increasing (Figure 9, left)", _yes(inc_psi), "strictly increasing", inc_psi),
        Claim("velocity-weakening", r"$G_a$ against $\omega_o + \dot\varphi$ below $\omega_o^s$",
              "monotonic decrease: 'the so-called velocity weakening law' (section 5.1)",
              _yes(dec_om), "strictly decreasing", dec_om),
        Claim("zero-above", r"$G_a$ above $\omega_o^s$",
              r"$G_a = 0$: the axial equilibrium is stable (section 5.1)", _yes(zero_above),
              "exactly 0", zero_above),
        Claim.compare("omega-s", r"$\omega_o^s = 2\sqrt{2\psi/n}$", paper="9.17 (caption)",
                      value=d["omega_s"], target=9.17, abs=0.005),
    ]
    notes = _fig9_notes(d)
    return Verdict(claims, notes)


def _fig9_notes(d):
    pts, full, ga = (np.asarray(d[k]) for k in ("omega_points", "G_omega_full",
                                                "G_omega_points"))
    mid = (pts >= 1.0) & (pts <= 7.0)
    rel_mid = np.abs(full[mid] / ga[mid] - 1)
    near = (pts > 7.0) & (pts < d["omega_s"])
    text = (f"(5.6) itself reaches zero only at {d['formula_zero']:.3f}, so the law jumps at "
            rf"$\omega_o^s$ by {d['jump']:.5f} = {100 * d['jump'] / d['G0']:.2f} % of $G_a(0)$. "
            "Against the full model's own mean lost contact with the rotation held: within "
            rf"{100 * rel_mid.max():.1f} % for $\omega$ in [1, 7] (largest at $\omega$ = "
            f"{pts[mid][np.argmax(rel_mid)]:g})")
    if np.any(near):
        text += (", but " + ", ".join(f"{_pct(x)} at {w:g}" for w, x in
                                      zip(pts[near], full[near] / ga[near] - 1))
                 + r" between 7 and $\omega_o^s$, where the true law falls to zero before "
                   r"$\omega_o^s$")
    psi_pts, psi_full, ga_psi, ws = (np.asarray(d[k]) for k in (
        "psi_points", "G_psi_full", "G_psi_points", "omega_s_psi_points"))
    okp = ga_psi > 0
    rel_psi = np.abs(psi_full[okp] / ga_psi[okp] - 1)
    far = ws[okp] > 6.0
    text += (rf"; against $\psi$ ($\omega$ = 4) within {100 * rel_psi[far].max():.1f} % for "
             rf"$\psi$ in [{psi_pts[okp][far].min():g}, {psi_pts[okp][far].max():g}]")
    if np.any(~far):
        text += (", and " + ", ".join(
            rf"{_pct(x)} at $\psi$ = {s:g} ($\omega_o^s$ = {w:.2f})" for s, x, w in
            zip(psi_pts[okp][~far], (psi_full[okp] / ga_psi[okp] - 1)[~far], ws[okp][~far]))
            + r" where $\omega$ = 4 is close to $\omega_o^s(\psi)$")
    text += "."
    if "G_numerical" in d:
        num = np.interp(pts, np.asarray(d["omega_numerical"]), np.asarray(d["G_numerical"]))
        both = (pts < d["numerical_cutoff"]) & (full > 0.01)
        agree = np.abs(num[both] / full[both] - 1)
        text += (" The numerical law (shooting the fast subsystem, an independent computation "
                 "of the same average) agrees with the full model's held-rotation points within "
                 f"{100 * agree.max():.1f} % (where both exceed 0.01) and ends at "
                 f"{d['numerical_cutoff']:.3f}, {d['omega_s'] - d['numerical_cutoff']:.3f} "
                 r"below $\omega_o^s$.")
    return text


# =========================================================================== Figure 10

def fig10_data(quick: bool = False) -> dict:
    """Mean torque on bit over whole revolutions against omega0 (complete model)."""
    p = FIG10
    if quick:
        om = np.array([0.5, 1.0, 3.0, 5.0, 7.0, 9.0, 11.0])
        full = D.mean_torque(p, om, t_transient=100.0, revolutions=10)
        const = D.mean_torque(p, om, t_transient=40.0, revolutions=10, constant_rotation=True)
    else:
        om = np.array([0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.5,
                       10.0, 11.0, 12.0])
        full = D.mean_torque(p, om, t_transient=150.0, revolutions=30)
        const = D.mean_torque(p, om, t_transient=60.0, revolutions=20, constant_rotation=True)
    curve = np.linspace(0.0, 12.5, 501)
    out = {
        "omega0": om, "torque": full.torque, "torque_per_angle": full.torque_per_angle,
        "mean_g": full.mean_g, "std_dphi": full.std_dphi,
        "stick_fraction": full.torsional_stick_fraction,
        "torque_const": const.torque, "mean_g_const": const.mean_g,
        "torque_predicted": D.predicted_mean_torque(p, om),
        "friction_term": (1 - p.beta) * p.lam * G_a(om, p),
        "omega_curve": curve, "torque_analytical": D.predicted_mean_torque(p, curve),
        "T0": p.T0, "omega_s": p.omega_s, "quick": bool(quick),
    }
    if not quick:
        law = numerical_law(p)
        out["torque_numerical"] = p.T0 + (1 - p.beta) * p.lam * np.asarray(law(curve))
    return out


def fig10(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw Figure 10."""
    d = fig10_data(quick) if data is None else data
    fig = new_figure((7, 4.2), "Figure 10: the torque averaged over whole bit revolutions "
                               "(fig11 preset)")
    ax = fig.subplots()
    ax.plot(d["omega_curve"], d["torque_analytical"], color="k", lw=1.0,
            label=r"$T_o + (1-\beta)\lambda G_a(\omega_o)$")
    if "torque_numerical" in d:
        ax.plot(d["omega_curve"], d["torque_numerical"], color="tab:green", lw=0.9,
                label="same with the numerical law")
    ax.plot(d["omega0"], d["torque_const"], "s", color="tab:blue", mfc="none", ms=5,
            label=r"full model, rotation held at $\omega_o$")
    ss = np.asarray(d["stick_fraction"]) > 0
    om, tq = np.asarray(d["omega0"]), np.asarray(d["torque"])
    ax.plot(om, tq, "o-", color="tab:red", ms=5, lw=0.8,
            label="complete model (filled: with torsional stick-slip)")
    ax.plot(om[ss], tq[ss], "o", color="tab:red", ms=5)
    ax.plot(om[~ss], tq[~ss], "o", color="white", mec="tab:red", ms=5)
    ax.axhline(d["T0"], color="0.5", lw=0.6, ls=":")
    ax.text(0.2, d["T0"], label("T0"), va="bottom", fontsize=8)
    ax.axvline(d["omega_s"], color="0.5", lw=0.6, ls=":")
    ax.set_xlabel(label("omega0", "rotary speed"))
    ax.set_ylabel("mean torque on bit")
    ax.legend(fontsize=LEGEND_SIZE + 0.5)
    finish_axes(ax)
    return fig


def fig10_verdict(data: dict) -> Verdict:
    """Figure 10's claims: the mean torque falls with the speed, to T0 above omega_s."""
    d = data
    om, tq = np.asarray(d["omega0"]), np.asarray(d["torque"])
    below = om < d["omega_s"]
    drop = tq[0] - tq[~below].mean() if np.any(~below) else np.nan
    slope = np.polyfit(om[below], tq[below], 1)[0]
    g_full = np.asarray(d["mean_g"])
    above_ok = bool(np.all(g_full[~below] == 0) and np.all(np.abs(tq[~below] - d["T0"]) < 0.01))
    claims = [
        Claim.bound("decreasing", r"least-squares slope of the mean torque below $\omega_o^s$",
                    paper="decreasing with the rotary speed (Figure 10; the apparent velocity "
                          "weakening, section 7)", value=slope, upper=0.0),
        Claim.bound("drop", r"mean torque at the lowest $\omega_o$ minus its mean above "
                    r"$\omega_o^s$", paper="a lower torque at high speed", value=drop,
                    lower=0.0, measured=f"{tq[0]:.3f} - {tq[0] - drop:.4f} = {drop:.3f}"),
        Claim("full-contact-above", r"above $\omega_o^s$: $\langle g\rangle$, and the torque "
              r"minus $T_o$", r"full contact, torque $T_o$ (the axial equilibrium is stable, "
              "section 4.3)", f"{np.max(g_full[~below]) if np.any(~below) else np.nan:g}, "
              f"{np.max(np.abs(tq[~below] - d['T0'])) if np.any(~below) else np.nan:.1e}",
              "exactly 0, and within 0.01", above_ok),
    ]
    return Verdict(claims, _fig10_notes(d, om, tq, g_full))


def _fig10_notes(d, om, tq, g_full):
    const, pred, fric = (np.asarray(d[k]) for k in ("torque_const", "torque_predicted",
                                                    "friction_term"))
    dev = np.abs(const - pred)
    ss = np.asarray(d["stick_fraction"]) > 0
    diff_ss = (tq - const)[ss]
    text = (rf"$T_o$ = {d['T0']:.4f}, $\omega_o^s$ = {d['omega_s']:.2f}. With the rotation held "
            r"at $\omega_o$ the mean torque is $T_o + (1 - \beta)\lambda\langle g\rangle$ and "
            f"matches the analytical law within {dev.max():.4f} "
            f"({100 * np.max(dev[fric > 0.05] / fric[fric > 0.05]):.1f} % of the friction term "
            "where it exceeds 0.05).")
    if np.any(ss):
        g_c = np.asarray(d["mean_g_const"])
        text += (r" Where the complete model is in torsional stick-slip ($\omega_o$ = "
                 + ", ".join(f"{w:g}" for w in om[ss]) + f"), its mean torque is "
                 f"{-diff_ss.max():.3f} to {-diff_ss.min():.3f} below the constant-rotation "
                 r"value (mean lost contact $\langle g\rangle$ "
                 + ", ".join(f"{a:.3f} vs {b:.3f}" for a, b in zip(g_full[ss], g_c[ss]))
                 + r"): over a stick-slip cycle the mean torque is not the law at the mean "
                   r"speed (in stick the reaction $T_o - \varphi$ is below the law's value), so "
                   "the complete model's curve shows the velocity weakening but is not the "
                   "law itself.")
    return text


# ============================================================================= gallery

GALLERY = [
    GalleryEntry.paper(
        9, shows=r"the velocity-weakening law $G_a$ (5.6) against $\psi$ and the speed",
        caption=r"Left: $G_a$ with respect to $\psi$ when $n$ = 6, $\omega_o + \dot\varphi$ = "
                r"4, $\mathcal{W}_o$ = 8, and $\lambda$ = 5.4. Right: $G_a(\omega_o + "
                r"\dot\varphi)$ with respect to $\omega_o + \dot\varphi$ for three different "
                r"values of $\omega_o$ (1, 3, 6). The bifurcation between the stable axial limit "
                r"cycle and the stable axial equilibrium occurs at $2\sqrt{2\psi/n}$ = 9.17 in "
                "this example.",
        data=fig9_data, draw=fig9, verdict=fig9_verdict,
        parameters=r"$n$ = 6, $\mathcal{W}_o$ = 8, $\lambda$ = 5.4, $\omega$ = 4 (left; "
                   r"caption); $\psi$ = 63.1 (right; chosen: the caption's $\omega_o^s$ = 9.17 "
                   r"$= 2\sqrt{2\psi/6}$ gives $\psi$ = 63.1). $G_a$ (5.6) with drillsim's "
                   r"default cutoff at $\omega_o^s$; its continuation to the zero of (5.6) "
                   r"dashed. Points: the full model's own mean lost contact $\langle g\rangle$ "
                   r"with the rotation held constant (after a settling run of max(60, 40 "
                   r"$\tau_{no}$), averaged over its last quarter); line: the numerical law "
                   r"(shooting, full mode only). The three $\omega_o$ of the caption are marked "
                   r"with the tangent of $G_a$ there (its slope is the damping of (5.8)); $G_a$ "
                   r"depends on $\omega_o + \dot\varphi$ only.",
        docs="torsional"),
    GalleryEntry.paper(
        10, shows="the mean torque on bit against the rotary speed",
        caption="Torque averaged over several bit revolutions for different values of the "
                "rotational speed obtained from numerical simulations of the complete system.",
        data=fig10_data, draw=fig10, verdict=fig10_verdict,
        parameters=r"The caption gives no parameters: drillsim's fig11 preset ($n$ = 6, $\psi$ = "
                   r"63.1, $\beta$ = 0.276, $\lambda$ = 2.3, $\mathcal{W}_o$ = 3.44), $\omega_o$ "
                   "swept (chosen). Complete model from the default start, 150 time units of "
                   "transient, then the time average of the torque on bit over exactly 30 bit "
                   r"revolutions (in torsional stick the reaction $T_o - \varphi$). Also: the "
                   r"rotation held at $\omega_o$ (axial dynamics alone, 60 units of transient, "
                   "20 revolutions) and the averaged models' "
                   r"$T_o + (1 - \beta)\lambda\langle g\rangle(\omega_o)$.",
        docs="torsional"),
]
