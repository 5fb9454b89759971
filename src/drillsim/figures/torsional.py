"""Figures 8-15 of the paper: the reduced torsional model of section 5 against the full model.

Each figure is a pair ``figN_data(quick=False) -> dict`` (numbers only) and
``figN(data=None, quick=False) -> Figure`` (the drawing), with a verdict
``figN_verdict(data) -> (status, text)`` that states what was measured against the
paper's claims.  The data dicts are flat (arrays, plain numbers, strings), so that
:func:`drillsim.gallery.save_data` stores them and the drawings and verdicts work on
reloaded data.  The computations are in :mod:`drillsim.torsional.diagnostics`.

Parameters the captions leave open
----------------------------------
No caption of Figures 12-15 gives ``lam``.  As long as the bit does not lift off
(no upward slip, so that the wearflat force ``lam c`` is ``lam`` in slip and
``W0 - delta`` in axial stick), both models depend on ``W0`` and ``lam`` only
through ``W0 - lam`` (checked in ``tests/test_torsional_model.py``).  drillsim
takes ``W0 / lam = 1.5`` (as in its ``fig11`` preset, well inside the no-bouncing
condition (4.20) ``W0 / lam < 2``), i.e. ``lam = 2 (W0 - lam)``:

* Figure 8, 11: ``Params.preset("fig11")`` (``lam = 2.3``, chosen by the preset).
* Figure 9: the caption's ``n = 6``, ``omega = 4``, ``W0 = 8``, ``lam = 5.4``;
  ``psi = 63.1`` for the right panel (the value for which ``omega_s = 9.17``, as the
  caption says).
* Figure 10: no parameters in the caption: the ``fig11`` preset, ``omega0`` swept.
* Figures 12, 13: the captions' ``n = 6``, ``beta = 0.3``, ``psi = 63.1``,
  ``W0 - lam = 2.6``, ``omega0 = 3``; ``lam = 5.2``, ``W0 = 7.8`` (chosen).
* Figure 14: ``n = 6``, ``psi = 50``, ``W0 - lam = 2``, ``omega0 = 5``, ``beta = 0.3``
  and ``1.3``; ``lam = 4``, ``W0 = 6`` (chosen).
* Figure 15: ``n = 6``, ``psi = 63.1``, ``beta = 0.276``, ``omega0 = 10``,
  ``W0 - lam = 3.44``; ``lam = 6.88``, ``W0 = 10.32`` (chosen).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ..model import simulate
from ..params import Params
from ..torsional import (G_a, cutoff_speed, dG_a, equilibrium, growth_rate, linear_damping,
                         numerical_law)
from ..torsional import diagnostics as D
from ..torsional import simulate as simulate_reduced
from . import GalleryEntry

__all__ = ["FIG8", "FIG9", "FIG10", "FIG12", "FIG14", "FIG15", "PANELS", "ANTIRESONANCE",
           "fig8_data", "fig8", "fig8_verdict", "fig9_data", "fig9", "fig9_verdict",
           "fig10_data", "fig10", "fig10_verdict", "fig11_data", "fig11", "fig11_verdict",
           "fig12_data", "fig12", "fig12_verdict", "fig13_data", "fig13", "fig13_verdict",
           "fig14_data", "fig14", "fig14_verdict", "fig15_data", "fig15", "fig15_verdict",
           "GALLERY"]

TWO_PI = 2.0 * math.pi

#: Figures 8 and 11: drillsim's ``fig11`` preset (the caption of Figure 11, lam = 2.3 chosen).
FIG8 = Params.preset("fig11")
#: Figure 9: n = 6, W0 = 8, lam = 5.4 (caption); psi = 63.1 (omega_s = 9.17, caption).
FIG9 = Params(n=6, psi=63.1, beta=0.3, lam=5.4, W0=8.0, omega0=4.0)
#: Figure 10: no caption values; the ``fig11`` preset with omega0 swept.
FIG10 = Params.preset("fig11")
#: Figures 12 and 13: the captions' values, lam = 5.2 chosen (W0 / lam = 1.5).
FIG12 = Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0)
#: Figure 14: the caption's values with beta = 0.3 (a); lam = 4 chosen.
FIG14 = Params(n=6, psi=50.0, beta=0.3, lam=4.0, W0=6.0, omega0=5.0)
#: Figure 15: the caption's values, lam = 6.88 chosen (W0 / lam = 1.5).
FIG15 = Params(n=6, psi=63.1, beta=0.276, lam=6.88, W0=10.32, omega0=10.0)

#: The antiresonance zone of Figures 12-13 (section 6.1, "very low omega0"; Figure 16
#: is at omega0 = 1): drillsim takes omega0 <= 2, where the full model's torsional
#: oscillation does not grow at the rate of the reduced model (measured: it decays
#: at omega0 = 1).
ANTIRESONANCE = 2.0

#: The sweeps of Figures 12 and 13 around :data:`FIG12`.  The captions fix the base
#: case only; the text ties panels (b) and (c) to Figure 9 (psi and omega), and (5.6)
#: has a third dependence, on W0/lam - 1 (section 5.1): panel (a) sweeps W0 - lam
#: (lam = 5.2 fixed), (b) psi, (c) omega0; drillsim adds (d), beta (section 5.3's
#: design rule beta > 1).
PANELS = {
    "a": {"name": "W0 - lam", "label": r"$\mathcal{W}_o - \lambda$", "base": 2.6,
          "full": [0.5, 1.0, 1.5, 2.0, 2.6, 3.0, 3.5, 4.0, 4.5],
          "quick": [1.0, 2.6, 4.0]},
    "b": {"name": "psi", "label": r"$\psi$", "base": 63.1,
          "full": [10.0, 20.0, 30.0, 63.1, 100.0, 200.0, 500.0, 1000.0],
          "quick": [20.0, 63.1, 500.0]},
    "c": {"name": "omega0", "label": r"$\omega_o$", "base": 3.0,
          "full": [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.5, 10.0],
          "quick": [1.0, 3.0, 6.0, 9.5]},
    "d": {"name": "beta", "label": r"$\beta$", "base": 0.3,
          "full": [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.1, 1.3],
          "quick": [0.0, 0.3, 1.3]},
}

#: "Good agreement" / "coherent" as drillsim measures them (fixed before measuring):
#: std(phi') within 30 % (15 % in root mean square) for Figure 12; the same regime
#: (torsional stick-slip by T or not) and std within a factor 2 for Figure 13.
AGREE_T5 = 0.30
COHERENT_FACTOR = 2.0


def _pct(x):
    return f"{100.0 * x:+.1f} %"


# ============================================================================ Figure 8

_CAPTION8 = ("Comparison between the real delay tau_n and the approximation "
             "2 pi / (n (omega_o + phi')) during three stick-slip cycles.")
_PARAMETERS8 = ("drillsim's fig11 preset: n = 6, psi = 63.1, beta = 0.276, W0 = 3.44, "
                "omega0 = 4 (Figure 11's caption), lam = 2.3 (chosen by the preset; the "
                "caption of Figure 8 gives no parameters). Default start (nominal state, "
                "phi'(0) = 1e-3 omega0), T = 150, the last three complete stick-slip cycles.")


def fig8_data(quick=False):
    """The true delay (2.12) and (5.5) over three stick-slip cycles of the fig11 case."""
    res = simulate(FIG8, 150.0)
    dc = D.delay_comparison(res, cycles=3)
    return {
        "t": dc.t, "tau_n": dc.tau_n, "approx": dc.approx, "speed": dc.speed,
        "sticking": dc.sticking.astype(np.int8), "boundaries": dc.boundaries,
        "tau_n0": dc.tau_n0, "omega0": FIG8.omega0,
        "median_error": dc.median_error, "p90_error": dc.p90_error,
        "fraction_within_5pc": dc.fraction_within_5pc, "fast_error": dc.fast_error,
        "max_stick_delay": dc.max_stick_delay, "stick_fraction": dc.stick_fraction,
    }


def fig8(data=None, quick=False):
    """Draw Figure 8."""
    import matplotlib.pyplot as plt

    d = fig8_data(quick) if data is None else data
    t, tau, approx = (np.asarray(d[k]) for k in ("t", "tau_n", "approx"))
    stick = np.asarray(d["sticking"]).astype(bool)
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 5.6), sharex=True, layout="constrained",
                                  gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(t, tau / d["tau_n0"], color="k", lw=1.0, label=r"true delay $\tau_n$ (2.12)")
    ax.plot(t, approx / d["tau_n0"], color="tab:red", lw=0.9, ls="--",
            label=r"$2\pi / (n(\omega_o + \dot\varphi))$ (5.5)")
    ax.set_ylim(0, max(4.0, 1.1 * float(np.nanmax(tau / d["tau_n0"]))))
    ax.set_ylabel(r"delay / $\tau_{n0}$")
    _shade(ax, t, stick)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Figure 8: true delay against (5.5), three torsional stick-slip cycles "
                 "(grey: torsional stick)", fontsize=9)
    ax2.plot(t, np.asarray(d["speed"]) / d["omega0"], color="tab:blue", lw=0.8)
    _shade(ax2, t, stick)
    ax2.set_ylabel(r"$(\omega_o + \dot\varphi) / \omega_o$")
    ax2.set_xlabel(r"$\tau$")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
    return fig


def _shade(ax, t, mask):
    """Grey bands where ``mask`` holds."""
    if not np.any(mask):
        return
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    for a, b in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[a], t[min(b, t.size - 1)], color="0.85", lw=0)


def fig8_verdict(data):
    d = data
    ok = d["fraction_within_5pc"] > 0.25 and d["max_stick_delay"] > 2.0
    text = (f"Over three stick-slip cycles of the fig11 case (torsional stick "
            f"{100 * d['stick_fraction']:.1f} % of the time, where (5.5) is infinite), the "
            f"approximation is within 5 % of the true delay during "
            f"{100 * d['fraction_within_5pc']:.0f} % of the slip time; relative error median "
            f"{100 * d['median_error']:.1f} %, 90th percentile {100 * d['p90_error']:.0f} % "
            f"(reached as the bit slows into and accelerates out of stick), largest "
            f"{100 * d['fast_error']:.1f} % while the bit turns at least at omega0. In stick "
            f"the true delay grows linearly (no angle passes) up to "
            f"{d['max_stick_delay']:.2f} tau_n0. As the paper says, (5.5) fails in and near "
            f"the torsional stick; it is also visibly lagged in the fast slip phase, where "
            f"the speed changes by a good part of itself within one delay.")
    return ("reproduced" if ok else "differs"), text


# ============================================================================ Figure 9

_CAPTION9 = ("Left: G_a with respect to psi when n = 6, omega_o + phi' = 4, W_o = 8, and "
             "lambda = 5.4. Right: G_a(omega_o + phi') with respect to omega_o + phi' for "
             "three different values of omega_o (1, 3, 6). The bifurcation between the "
             "stable axial limit cycle and the stable axial equilibrium occurs at "
             "2 sqrt(2 psi / n) = 9.17 in this example.")
_PARAMETERS9 = ("n = 6, W0 = 8, lam = 5.4, omega = 4 (left; caption); psi = 63.1 (right; "
                "chosen: the caption's omega_s = 9.17 = 2 sqrt(2 psi / 6) gives psi = 63.1). "
                "G_a (5.6) with drillsim's default cutoff at omega_s; its continuation to the "
                "zero of (5.6) dashed. Points: the full model's own mean lost contact <g> "
                "with the rotation held constant (after a settling run of max(60, 40 "
                "tau_n0), averaged over its last quarter); line: the numerical law "
                "(shooting, full mode only). "
                "The three omega0 of the caption are marked with the tangent of G_a there "
                "(its slope is the damping of (5.8)); G_a depends on omega0 + phi' only.")


def _full_law(params, omega):
    """The full model's mean lost contact with the rotation held at ``omega``."""
    return D.settled_start(params.replace(omega0=float(omega))).mean_g


def fig9_data(quick=False):
    """G_a against psi and against omega, with the full model's own law."""
    p = FIG9
    psi = np.logspace(np.log10(8.0), 3.0, 300)
    g_psi = np.array([G_a(4.0, p.replace(psi=float(s))) for s in psi])
    psi_pts = np.array([20.0, 63.1, 500.0] if quick else [15.0, 20.0, 30.0, 63.1, 100.0,
                                                         200.0, 500.0, 1000.0])
    g_psi_full = np.array([_full_law(p.replace(psi=float(s)), 4.0) for s in psi_pts])
    omega = np.linspace(0.0, 11.0, 1101)
    g_omega = G_a(omega, p)
    g_formula = G_a(omega, p, cutoff="formula")
    om_pts = np.array([0.5, 2.0, 4.0, 6.0, 8.0, 9.0, 9.5] if quick else
                      [0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.1, 9.3,
                       9.5, 10.0])
    g_om_full = np.array([_full_law(p, w) for w in om_pts])
    out = {
        "psi": psi, "G_psi": g_psi, "psi_points": psi_pts, "G_psi_full": g_psi_full,
        "omega": omega, "G_omega": g_omega, "G_formula": g_formula,
        "omega_points": om_pts, "G_omega_full": g_om_full,
        "omega0_marks": np.array([1.0, 3.0, 6.0]),
        "G_marks": G_a(np.array([1.0, 3.0, 6.0]), p),
        "dG_marks": dG_a(np.array([1.0, 3.0, 6.0]), p),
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


def fig9(data=None, quick=False):
    """Draw Figure 9."""
    import matplotlib.pyplot as plt

    d = fig9_data(quick) if data is None else data
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    a.plot(d["psi"], d["G_psi"], color="k", label=r"$G_a$ (5.6)")
    a.plot(d["psi_points"], d["G_psi_full"], "o", color="tab:blue", ms=5, mfc="none",
           label=r"full model, rotation held: $\langle g\rangle$")
    a.set_xscale("log")
    a.set_xlabel(r"$\psi$")
    a.set_ylabel(r"$G_a$")
    a.set_title(r"$n=6$, $\omega_o+\dot\varphi=4$, $\mathcal{W}_o=8$, $\lambda=5.4$", fontsize=9)
    a.legend(fontsize=8)
    om = np.asarray(d["omega"])
    b.plot(om, d["G_formula"], color="0.6", ls="--", lw=0.9,
           label="(5.6) continued to its zero")
    b.plot(om, d["G_omega"], color="k", label=r"$G_a$, zero above $\omega_s$")
    if "G_numerical" in d:
        b.plot(d["omega_numerical"], d["G_numerical"], color="tab:green", lw=1.0,
               label="numerical law (shooting)")
    b.plot(d["omega_points"], d["G_omega_full"], "o", color="tab:blue", ms=5, mfc="none",
           label=r"full model, rotation held")
    for w, g, s in zip(d["omega0_marks"], d["G_marks"], d["dG_marks"]):
        x = np.linspace(w - 1.2, w + 1.2, 2)
        b.plot(x, g + s * (x - w), color="tab:red", lw=0.8)
        b.plot([w], [g], "s", color="tab:red", ms=4)
        b.annotate(rf"$\omega_o={w:g}$", (w, g), textcoords="offset points", xytext=(4, 6),
                   fontsize=7, color="tab:red")
    b.axvline(d["omega_s"], color="0.5", lw=0.6, ls=":")
    b.text(d["omega_s"], 0.02, r" $\omega_s$=%.2f" % d["omega_s"], fontsize=7)
    b.set_xlabel(r"$\omega_o + \dot\varphi$")
    b.set_ylabel(r"$G_a$")
    b.set_ylim(bottom=-0.01)
    b.set_title(r"$\psi = 63.1$ (tangents at $\omega_o$ = 1, 3, 6: slope $G_a'$)", fontsize=9)
    b.legend(fontsize=7)
    for ax in (a, b):
        ax.grid(alpha=0.3)
    return fig


def fig9_verdict(data):
    d = data
    g_psi = np.asarray(d["G_psi"])
    pos = g_psi > 0
    inc_psi = bool(np.all(np.diff(g_psi[pos]) > 0))
    om, g = np.asarray(d["omega"]), np.asarray(d["G_omega"])
    below = om < d["omega_s"]
    dec_om = bool(np.all(np.diff(g[below]) < 0))
    zero_above = bool(np.all(g[~below] == 0))
    pts = np.asarray(d["omega_points"])
    full = np.asarray(d["G_omega_full"])
    ga = G_a(pts, FIG9)
    mid = (pts >= 1.0) & (pts <= 7.0)
    rel_mid = np.abs(full[mid] / ga[mid] - 1)
    near = (pts > 7.0) & (pts < d["omega_s"])
    psi_full = np.asarray(d["G_psi_full"])
    psi_pts = np.asarray(d["psi_points"])
    ga_psi = np.array([G_a(4.0, FIG9.replace(psi=float(s))) for s in psi_pts])
    okp = ga_psi > 0
    rel_psi = np.abs(psi_full[okp] / ga_psi[okp] - 1)
    ok = inc_psi and dec_om and zero_above
    text = (f"G_a is increasing in psi ({'yes' if inc_psi else 'NO'}) and decreasing in "
            f"omega below omega_s = {d['omega_s']:.3f} ({'yes' if dec_om else 'NO'}), zero "
            f"above it ({'yes' if zero_above else 'NO'}; the caption's 9.17). (5.6) itself "
            f"reaches zero only at {d['formula_zero']:.3f}, so the law jumps at omega_s by "
            f"{d['jump']:.5f} = {100 * d['jump'] / d['G0']:.2f} % of G_a(0). Against the "
            f"full model's own mean lost contact with the rotation held: within "
            f"{100 * rel_mid.max():.1f} % for omega in [1, 7] (largest at omega = "
            f"{pts[mid][np.argmax(rel_mid)]:g})")
    if np.any(near):
        below = ", ".join(f"{_pct(x)} at {w:g}"
                          for w, x in zip(pts[near], full[near] / ga[near] - 1))
        text += (f", but {below} between 7 and omega_s, where the true law falls to zero "
                 f"before omega_s")
    omega_s_psi = np.array([FIG9.replace(psi=float(s)).omega_s for s in psi_pts[okp]])
    far = omega_s_psi > 6.0
    text += (f"; against psi (omega = 4) within {100 * rel_psi[far].max():.1f} % for psi in "
             f"[{psi_pts[okp][far].min():g}, {psi_pts[okp][far].max():g}]")
    if np.any(~far):
        text += (", and " + ", ".join(
            f"{_pct(x)} at psi = {s:g} (omega_s = {w:.2f})" for s, x, w in
            zip(psi_pts[okp][~far], (psi_full[okp] / ga_psi[okp] - 1)[~far],
                omega_s_psi[~far])) + " where omega = 4 is close to omega_s(psi)")
    text += "."
    if "G_numerical" in d:
        num = np.interp(pts, np.asarray(d["omega_numerical"]), np.asarray(d["G_numerical"]))
        both = (pts < d["numerical_cutoff"]) & (full > 0.01)
        agree = np.abs(num[both] / full[both] - 1)
        text += (f" The numerical law (shooting the fast subsystem, an independent "
                 f"computation of the same average) agrees with the full model's held-"
                 f"rotation points within {100 * agree.max():.1f} % (where both exceed "
                 f"0.01) and ends at {d['numerical_cutoff']:.3f}, "
                 f"{d['omega_s'] - d['numerical_cutoff']:.3f} below omega_s.")
    return ("reproduced" if ok else "differs"), text


# =========================================================================== Figure 10

_CAPTION10 = ("Torque averaged over several bit revolutions for different values of the "
              "rotational speed obtained from numerical simulations of the complete system.")
_PARAMETERS10 = ("The caption gives no parameters: drillsim's fig11 preset (n = 6, psi = 63.1, "
                 "beta = 0.276, lam = 2.3, W0 = 3.44), omega0 swept (chosen). Complete model "
                 "from the default start, 150 time units of transient, then the time average "
                 "of the torque on bit over exactly 30 bit revolutions (in torsional stick the "
                 "reaction T0 - phi). Also: the rotation held at omega0 (axial dynamics "
                 "alone, 60 units of transient, 20 revolutions) and the averaged models' "
                 "T0 + (1 - beta) lam <g>(omega0).")


def fig10_data(quick=False):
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
        "omega_curve": curve, "torque_analytical": D.predicted_mean_torque(p, curve),
        "T0": p.T0, "omega_s": p.omega_s, "quick": bool(quick),
    }
    if not quick:
        law = numerical_law(p)
        w = np.linspace(0.0, 12.5, 501)
        out["torque_numerical"] = p.T0 + (1 - p.beta) * p.lam * np.asarray(law(w))
    return out


def fig10(data=None, quick=False):
    """Draw Figure 10."""
    import matplotlib.pyplot as plt

    d = fig10_data(quick) if data is None else data
    fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
    ax.plot(d["omega_curve"], d["torque_analytical"], color="k", lw=1.0,
            label=r"$T_0 + (1-\beta)\lambda G_a(\omega_o)$")
    if "torque_numerical" in d:
        ax.plot(d["omega_curve"], d["torque_numerical"], color="tab:green", lw=0.9,
                label="same with the numerical law")
    ax.plot(d["omega0"], d["torque_const"], "s", color="tab:blue", mfc="none", ms=5,
            label="full model, rotation held at $\\omega_o$")
    ss = np.asarray(d["stick_fraction"]) > 0
    om, tq = np.asarray(d["omega0"]), np.asarray(d["torque"])
    ax.plot(om, tq, "o-", color="tab:red", ms=5, lw=0.8,
            label="complete model (filled: with torsional stick-slip)")
    ax.plot(om[ss], tq[ss], "o", color="tab:red", ms=5)
    ax.plot(om[~ss], tq[~ss], "o", color="white", mec="tab:red", ms=5)
    ax.axhline(d["T0"], color="0.5", lw=0.6, ls=":")
    ax.text(0.2, d["T0"], r"$T_0$", va="bottom", fontsize=8)
    ax.axvline(d["omega_s"], color="0.5", lw=0.6, ls=":")
    ax.set_xlabel(r"rotary speed $\omega_o$")
    ax.set_ylabel("mean torque on bit")
    ax.set_title("Figure 10: torque averaged over whole bit revolutions (fig11 preset)",
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def fig10_verdict(data):
    d = data
    om, tq = np.asarray(d["omega0"]), np.asarray(d["torque"])
    const = np.asarray(d["torque_const"])
    p = FIG10
    pred = D.predicted_mean_torque(p, om)
    below = om < d["omega_s"]
    drop_full = tq[0] - tq[~below].mean() if np.any(~below) else np.nan
    slope_full = np.polyfit(om[below], tq[below], 1)[0]
    dev_const = np.abs(const - pred)
    fric = (1 - p.beta) * p.lam * G_a(om, p)
    ss = np.asarray(d["stick_fraction"]) > 0
    diff_ss = (tq - const)[ss]
    g_full = np.asarray(d["mean_g"])
    above_ok = bool(np.all(g_full[~below] == 0) and np.all(np.abs(tq[~below] - d["T0"]) < 0.01))
    ok = slope_full < 0 and drop_full > 0 and above_ok
    text = (f"Velocity weakening: the complete model's mean torque falls from {tq[0]:.3f} at "
            f"omega0 = {om[0]:g} to T0 = {d['T0']:.4f} above omega_s = {d['omega_s']:.2f} "
            f"(least-squares slope {slope_full:.4f} per unit speed below omega_s); above "
            f"omega_s the contact is full (<g> = 0) and the torque T0 within 0.01 "
            f"({'yes' if above_ok else 'NO'}). With the rotation held at omega0, the mean "
            f"torque is T0 + (1 - beta) lam <g> and matches the analytical law within "
            f"{dev_const.max():.4f} ({100 * np.max(dev_const[fric > 0.05] / fric[fric > 0.05]):.1f}"
            f" % of the friction term where it exceeds 0.05). ")
    if np.any(ss):
        g_c = np.asarray(d["mean_g_const"])
        text += (f"Where the complete model is in torsional stick-slip "
                 f"(omega0 = {', '.join(f'{w:g}' for w in om[ss])}), its mean torque is "
                 f"{-diff_ss.max():.3f} to {-diff_ss.min():.3f} below the constant-rotation "
                 f"value (mean lost contact <g> "
                 + ", ".join(f"{a:.3f} vs {b:.3f}" for a, b in zip(g_full[ss], g_c[ss]))
                 + "): over a stick-slip cycle the mean torque is not the law at the mean "
                 "speed (in stick the reaction T0 - phi is below the law's value), so the "
                 "complete model's curve shows the velocity weakening but is not the "
                 "law itself.")
    return ("reproduced" if ok else "differs"), text


# =========================================================================== Figure 11

_CAPTION11 = ("Stick-slip torsional and axial vibrations. The frequency of the torsional "
              "dynamics phi' differs strongly from the axial dynamics u' (n = 6, psi = 63.1, "
              "beta = 0.276, omega_o = 4, W_o = 3.44).")
_PARAMETERS11 = ("drillsim's fig11 preset: the caption's n = 6, psi = 63.1, beta = 0.276, "
                 "omega0 = 4, W0 = 3.44, and lam = 2.3 (chosen; W0/lam = 1.50 < 2, MODEL.md "
                 "errata: the caption may mean W0 - lam = 3.44). Default start, T = 150.")


def fig11_data(quick=False):
    """The stick-slip time series of the fig11 preset."""
    p = FIG8
    res = simulate(p, 150.0)
    t = res.t
    late = t >= 75.0
    ax_st = np.array([tt for tt, k in res.events if k == "axial_stick" and tt >= 75.0])
    tor_st = D.stick_slip_cycles(res, 75.0)
    m = (t >= 120.0) & (t <= 135.0)
    return {
        "t": t[::8], "dphi": res.dphi[::8],
        "t_zoom": t[m], "du_zoom": res.du[m], "dphi_zoom": res.dphi[m],
        "v0": p.v0, "omega0": p.omega0,
        "torsional_period": float(np.median(np.diff(tor_st))) if tor_st.size > 1 else np.nan,
        "axial_period": float(np.median(np.diff(ax_st))) if ax_st.size > 1 else np.nan,
        "torsional_sticks": int(tor_st.size), "axial_sticks": int(ax_st.size),
        "max_speed_ratio": float((p.omega0 + res.dphi[late]).max() / p.omega0),
        "stick_fraction": float(np.mean(res.mode[late] == 3)),
        "first_stick": float(D.stick_slip_cycles(res)[0]) if D.stick_slip_cycles(res).size
        else np.nan,
        "std_dphi": res.summary()["std_dphi"], "status": res.status,
    }


def fig11(data=None, quick=False):
    """Draw Figure 11."""
    import matplotlib.pyplot as plt

    d = fig11_data(quick) if data is None else data
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), layout="constrained")
    axes[0].plot(d["t"], d["dphi"], color="tab:red", lw=0.6)
    axes[0].axhline(-d["omega0"], color="0.5", lw=0.6, ls=":")
    axes[0].set_ylabel(r"$\dot\varphi$")
    axes[0].set_xlabel(r"$\tau$")
    axes[0].set_title(r"Figure 11 (fig11 preset): growth to torsional stick-slip "
                      r"($\dot\varphi = -\omega_o$ dotted), and a zoom", fontsize=9)
    axes[1].plot(d["t_zoom"], d["dphi_zoom"], color="tab:red", lw=0.8)
    axes[1].set_ylabel(r"$\dot\varphi$")
    axes[2].plot(d["t_zoom"], d["du_zoom"], color="tab:blue", lw=0.4)
    axes[2].axhline(-d["v0"], color="0.5", lw=0.6, ls=":")
    axes[2].set_ylabel(r"$\dot u$")
    axes[2].set_xlabel(r"$\tau$")
    for a in axes:
        a.grid(alpha=0.3)
    return fig


def fig11_verdict(data):
    d = data
    ratio = d["torsional_period"] / d["axial_period"]
    ok = d["torsional_sticks"] >= 3 and d["axial_sticks"] > 10 and ratio > 5
    text = (f"Torsional stick-slip from tau = {d['first_stick']:.1f} on ({d['torsional_sticks']} "
            f"stick phases after tau = 75, {100 * d['stick_fraction']:.1f} % of that time "
            f"stopped), with axial stick-slip throughout ({d['axial_sticks']} axial sticks). "
            f"Torsional period {d['torsional_period']:.3f} (about 2 pi), axial period "
            f"{d['axial_period']:.4f} (median interval between axial sticks): ratio "
            f"{ratio:.1f}, the 'strongly different frequencies' of the caption. The bit "
            f"reaches {d['max_speed_ratio']:.2f} omega0 in slip (introduction: 'up to two "
            f"times the nominal angular velocity').")
    return ("reproduced" if ok else "differs"), text


# ====================================================================== Figures 12, 13

def _panel_params(panel, x):
    if panel == "a":
        return FIG12.replace(W0=round(FIG12.lam + float(x), 12))
    if panel == "b":
        return FIG12.replace(psi=float(x))
    if panel == "c":
        return FIG12.replace(omega0=float(x))
    return FIG12.replace(beta=float(x))


@functools.lru_cache(maxsize=2)
def _std_sweeps(quick):
    """Figures 12 and 13 are computed together (they share the numerical laws)."""
    out = {}
    cache = {}
    for key, panel in PANELS.items():
        xs = np.array(panel["quick" if quick else "full"], dtype=float)
        rows = []
        for x in xs:
            p = _panel_params(key, x)
            numerical = (not quick) and key == "c" and p.omega0 < p.omega_s
            laws = ("analytical", "numerical") if numerical else ("analytical",)
            k = (tuple(sorted(p.as_dict().items())), laws)
            if k not in cache:
                eq = equilibrium(p)[0]
                a = D.compare_std(p, 5.0, 0.0, 0.0, laws=laws)
                b = D.compare_std(p, 130.0, eq, 1e-3 * p.omega0, laws=laws)
                cache[k] = (a, b, eq, growth_rate(p))
            rows.append(cache[k])
        out[f"{key}_x"] = xs
        for tag, idx in (("T5", 0), ("T130", 1)):
            for name in ("full_settled", "full_nominal", "reduced_analytical",
                         "reduced_numerical", "stick_full_settled", "stick_full_nominal",
                         "stick_reduced_analytical"):
                out[f"{key}_{tag}_{name}"] = np.array([r[idx].get(name, np.nan)
                                                       for r in rows], dtype=float)
        out[f"{key}_settled_g"] = np.array([r[0]["settled_g"] for r in rows])
        out[f"{key}_G_a"] = np.array([G_a(_panel_params(key, x).omega0, _panel_params(key, x))
                                      for x in xs])
        out[f"{key}_equilibrium"] = np.array([r[2] for r in rows])
        out[f"{key}_growth_rate"] = np.array([r[3] for r in rows])
    out["quick"] = bool(quick)
    out["omega_s"] = FIG12.omega_s
    return out


def _std_data(quick, tag):
    s = _std_sweeps(bool(quick))
    keep = {k: v for k, v in s.items() if f"_{'T130' if tag == 'T5' else 'T5'}_" not in k}
    keep["T"] = 5.0 if tag == "T5" else 130.0
    keep["tag"] = tag
    return keep


def fig12_data(quick=False):
    """std(phi') of the full and the reduced model over T = 5 from rest (phi = phi' = 0)."""
    return _std_data(quick, "T5")


def fig13_data(quick=False):
    """std(phi') over T = 130 from the equilibrium (5.10) with phi'(0) = 1e-3 omega0."""
    return _std_data(quick, "T130")


#: Values of std(phi') below this are drawn at it (log axes).
STD_FLOOR = 1e-4


def _draw_std(d, title):
    import matplotlib.pyplot as plt

    tag = d["tag"]

    def floor(values):
        return np.maximum(np.asarray(values, dtype=float), STD_FLOOR)

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.2), layout="constrained")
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
        ax.axvline(panel["base"], color="tab:orange", lw=0.6, ls="--")
        ax.set_yscale("log")
        ax.set_ylim(0.5 * STD_FLOOR, 50.0)
        ax.set_xlabel(panel["label"])
        ax.set_ylabel(r"std$(\dot\varphi)$ = $\frac{1}{T}\int_0^T\dot\varphi^2$")
        ax.set_title(f"({key}) {panel['name']} swept", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="lower right")
    fig.suptitle(title + f"\n(values below {STD_FLOOR:g} drawn at {STD_FLOOR:g})", fontsize=9)
    return fig


def fig12(data=None, quick=False):
    """Draw Figure 12."""
    d = fig12_data(quick) if data is None else data
    return _draw_std(d, "Figure 12: T = 5 from rest (phi = phi' = 0); base case n = 6, "
                        "beta = 0.3, psi = 63.1, W0 - lam = 2.6, omega0 = 3 (dashed)")


def fig13(data=None, quick=False):
    """Draw Figure 13."""
    d = fig13_data(quick) if data is None else data
    return _draw_std(d, "Figure 13: T = 130 from the equilibrium (5.10), phi'(0) = 1e-3 "
                        "omega0; base case n = 6, beta = 0.3, psi = 63.1, W0 - lam = 2.6, "
                        "omega0 = 3 (dashed)")


def _points(d, tag):
    """The distinct sweep points (the base case appears in every panel) as dicts."""
    rows, seen = [], set()
    for key in PANELS:
        for i, x in enumerate(np.asarray(d[f"{key}_x"])):
            p = _panel_params(key, x)
            ident = tuple(sorted(p.as_dict().items()))
            if ident in seen:
                continue
            seen.add(ident)
            rows.append({
                "panel": key, "x": float(x), "omega0": p.omega0,
                "full": float(d[f"{key}_{tag}_full_settled"][i]),
                "nominal": float(d[f"{key}_{tag}_full_nominal"][i]),
                "reduced": float(d[f"{key}_{tag}_reduced_analytical"][i]),
                "numerical": float(d[f"{key}_{tag}_reduced_numerical"][i]),
                "stick_full": float(d[f"{key}_{tag}_stick_full_settled"][i]),
                "stick_reduced": float(d[f"{key}_{tag}_stick_reduced_analytical"][i]),
                "base": bool(abs(float(x) - PANELS[key]["base"]) < 1e-12),
            })
    return rows


def agreement_summary(d, tag, floor=0.02):
    """Ratios full (axial cycle settled) / reduced (G_a) - 1 over the distinct points.

    Points where both models stay below ``floor`` are counted apart (a relative
    difference of two tiny numbers says nothing); the antiresonance zone
    (``omega0 <= ANTIRESONANCE``) is reported apart.
    """
    rel, rel_nom, anti, small = [], [], [], 0
    for r in _points(d, tag):
        if max(r["full"], r["reduced"]) < floor:
            small += 1
            continue
        if r["omega0"] <= ANTIRESONANCE:
            anti.append(r)
        else:
            rel.append(r["full"] / r["reduced"] - 1)
            rel_nom.append(r["nominal"] / r["reduced"] - 1)
    return {"rel": np.array(rel), "rel_nominal": np.array(rel_nom), "anti": anti,
            "both_small": small}


def fig12_verdict(data):
    d = data
    s = agreement_summary(d, "T5")
    rel = s["rel"]
    within = float(np.mean(np.abs(rel) <= AGREE_T5))
    ok = within >= 0.75
    text = (f"Outside the antiresonance zone (omega0 > {ANTIRESONANCE:g}), over the "
            f"{rel.size} distinct sweep points where either model exceeds 0.02 "
            f"({s['both_small']} more where both are below), the full model with its axial "
            f"cycle settled against the reduced model (5.7): std(phi') ratio - 1 median "
            f"{_pct(np.median(rel))}, range {_pct(rel.min())} to {_pct(rel.max())}; "
            f"{100 * within:.0f} % of the points within {100 * AGREE_T5:.0f} % "
            f"(= {100 * (math.sqrt(1 + AGREE_T5) - 1):.0f} % in root mean square). The full "
            f"model is mostly below: the averaged friction of (5.7) follows the speed at "
            f"once, the axial cycle of the full model takes a few of its periods. Started "
            f"instead from its nominal axial state with the rotary kick, the full model "
            f"gives median {_pct(np.median(s['rel_nominal']))}: its axial oscillation "
            f"first has to grow, for most of T = 5. In the antiresonance zone "
            f"(omega0 <= {ANTIRESONANCE:g}, full vs reduced): "
            + "; ".join(f"omega0 = {r['omega0']:g}: {r['full']:.3f} vs {r['reduced']:.3f} "
                        f"({_pct(r['full'] / r['reduced'] - 1)})" for r in s["anti"])
            + ". Over T = 5 the initial deviation from (5.10) dominates both runs, so the "
            "zone shows only at its edge; it shows fully over T = 130 (Figure 13). "
            "Panels (b) and (c) follow "
            "Figure 9: std grows with psi and falls with omega0 (above 1.5; below, the "
            "torsional stick bounds phi' by -omega0).")
    return ("reproduced" if ok else "differs"), text


def fig13_verdict(data):
    d = data
    rows = _points(d, "T130")
    outside = [r for r in rows if r["omega0"] > ANTIRESONANCE]
    anti = [r for r in rows if r["omega0"] <= ANTIRESONANCE]
    same = sum(int((r["stick_full"] > 0) == (r["stick_reduced"] > 0)) for r in outside)
    ratios = np.array([r["full"] / r["reduced"] if r["reduced"] > 0 else np.inf
                       for r in outside if max(r["full"], r["reduced"]) >= 0.1])
    f2 = float(np.mean((ratios <= COHERENT_FACTOR) & (ratios >= 1 / COHERENT_FACTOR)))
    n = len(outside)
    ok = same / n >= 0.8 and f2 >= 0.75
    base = [r for r in rows if r["base"]][0]
    text = (f"Outside the antiresonance zone (omega0 > {ANTIRESONANCE:g}), {n} distinct "
            f"points: the same regime (torsional stick-slip within T = 130, or not) at "
            f"{same}/{n}; where either exceeds 0.1, the full (axial cycle settled) / reduced "
            f"std(phi') ratio has median {np.median(ratios):.2f}, range {ratios.min():.2f} "
            f"to {ratios.max():.2f}, and is within a factor {COHERENT_FACTOR:g} at "
            f"{100 * f2:.0f} % of them. Base case: {base['full']:.3f} (full, settled), "
            f"{base['nominal']:.3f} (full, nominal start), {base['reduced']:.3f} (reduced). "
            f"The full model usually runs ahead: even from (5.10) its torsional oscillation "
            f"starts near 0.1 (the slow modulation of its axial friction, not the 1e-3 "
            f"omega0 kick), so it reaches stick-slip earlier; its limit cycle is smaller "
            f"(docs/torsional.md). In the antiresonance zone (full vs reduced): "
            + "; ".join(f"omega0 = {r['omega0']:g}: {r['full']:.3f} vs {r['reduced']:.3f} "
                        f"(ratio {r['full'] / r['reduced']:.2f})" for r in anti)
            + ": the full model's oscillation does not grow where (5.8) predicts the fastest "
            "growth (at omega0 = 0.5 both are bounded by the torsional stick, phi' >= -0.5).")
    return ("reproduced" if ok else "differs"), text


# =========================================================================== Figure 14

_CAPTION14 = ("Different types of evolution of the torsional vibrations when n = 6, psi = 50, "
              "W_o - lambda = 2, omega_o = 5; (a) beta = 0.3, (b) beta = 1.3; after [18].")
_PARAMETERS14 = ("The caption's n = 6, psi = 50, W0 - lam = 2, omega0 = 5, beta = 0.3 and "
                 "1.3; lam = 4, W0 = 6 (chosen). Full model from its default start "
                 "(nominal state, phi'(0) = 1e-3 omega0, as in [18]) and from the equilibrium "
                 "(5.10) with its axial cycle settled; reduced model (5.7) from (5.10) with "
                 "phi'(0) = 1e-3 omega0; T = 200.")


def _peak_rate(t, x, limit):
    """Growth rate from the maxima of ``x`` while they stay below ``limit``."""
    t, x = np.asarray(t), np.asarray(x)
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    i = i[x[i] > 0]
    keep = x[i] < limit
    if not np.all(keep):
        i = i[:np.argmin(keep)]
    if i.size < 3:
        return np.nan
    return float(np.polyfit(t[i], np.log(x[i]), 1)[0])


def fig14_data(quick=False):
    """phi'(t) for beta = 0.3 and 1.3, full and reduced, and their growth rates."""
    T = 200.0
    out = {"T": T}
    for tag, beta in (("a", 0.3), ("b", 1.3)):
        p = FIG14.replace(beta=beta)
        eq = equilibrium(p)[0]
        kick = 1e-3 * p.omega0
        nominal = simulate(p, T)
        settled = simulate(p, T, **D.settled_start(p, eq, kick).kwargs())
        red = simulate_reduced(p, T, state0=(eq, kick))
        for name, res in (("nominal", nominal), ("settled", settled), ("reduced", red)):
            every = 8 if name != "reduced" else 4
            out[f"{tag}_{name}_t"] = np.asarray(res.t)[::every]
            out[f"{tag}_{name}_dphi"] = np.asarray(res.dphi)[::every]
            out[f"{tag}_{name}_sticks"] = int(D.stick_slip_cycles(res).size)
            tm, am = D.torsional_amplitude(res)
            out[f"{tag}_{name}_amp_t"], out[f"{tag}_{name}_amp"] = tm, am
        out[f"{tag}_linear_rate"] = growth_rate(p)
        out[f"{tag}_reduced_rate"] = _peak_rate(red.t, red.phi - eq, 0.02 * p.omega0)
        tm, am = out[f"{tag}_settled_amp_t"], out[f"{tag}_settled_amp"]
        band = (1.3 * am[0], 0.25 * p.omega0) if beta < 1 else (0.01, 0.8 * am[0])
        try:
            out[f"{tag}_full_rate"] = D.fit_growth(tm, am, *band).rate
        except ValueError:
            out[f"{tag}_full_rate"] = np.nan
        out[f"{tag}_beta"] = beta
        out[f"{tag}_omega0"] = p.omega0
    return out


def fig14(data=None, quick=False):
    """Draw Figure 14."""
    import matplotlib.pyplot as plt

    d = fig14_data(quick) if data is None else data
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), layout="constrained",
                             gridspec_kw={"width_ratios": [2, 1]})
    for row, tag in enumerate(("a", "b")):
        ax, ax2 = axes[row]
        ax.plot(d[f"{tag}_nominal_t"], d[f"{tag}_nominal_dphi"], color="k", lw=0.5,
                label="full, default start")
        ax.plot(d[f"{tag}_reduced_t"], d[f"{tag}_reduced_dphi"], color="tab:red", lw=0.8,
                label="reduced (5.7) from (5.10)")
        ax.set_ylabel(r"$\dot\varphi$")
        ax.set_title(f"({tag}) beta = {d[f'{tag}_beta']:g}", fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
        for name, style in (("nominal", "k-"), ("settled", "b-"), ("reduced", "r-")):
            ax2.semilogy(d[f"{tag}_{name}_amp_t"], d[f"{tag}_{name}_amp"], style, lw=0.9,
                         label={"nominal": "full, default", "settled": "full, settled",
                                "reduced": "reduced"}[name])
        t = np.asarray(d[f"{tag}_reduced_amp_t"])
        a0 = float(np.asarray(d[f"{tag}_reduced_amp"])[0])
        ax2.semilogy(t, a0 * np.exp(d[f"{tag}_linear_rate"] * (t - t[0])), "r:", lw=0.8,
                     label="linear (5.8)")
        ax2.set_ylim(1e-4, 20)
        ax2.set_ylabel(r"amplitude of $\varphi$ per $2\pi$")
        ax2.legend(fontsize=6)
        for a in (ax, ax2):
            a.grid(alpha=0.3)
            a.set_xlabel(r"$\tau$")
    fig.suptitle("Figure 14: n = 6, psi = 50, W0 - lam = 2, omega0 = 5", fontsize=9)
    return fig


def fig14_verdict(data):
    d = data
    a_ss = d["a_nominal_sticks"] > 0 and d["a_reduced_sticks"] > 0 and d["a_settled_sticks"] > 0
    b_none = d["b_nominal_sticks"] == 0 and d["b_reduced_sticks"] == 0 \
        and d["b_settled_sticks"] == 0
    a_end = np.asarray(d["b_nominal_amp"])
    decays = a_end[-1] < 0.1 * a_end[0]
    ok = a_ss and b_none and decays
    text = (f"(a) beta = 0.3: torsional stick-slip in both models ({d['a_nominal_sticks']} "
            f"stick phases in the full model from its default start, {d['a_reduced_sticks']} "
            f"in the reduced one); growth rate: linearisation (5.8) "
            f"{d['a_linear_rate']:.4f}, reduced model {d['a_reduced_rate']:.4f}, full model "
            f"{d['a_full_rate']:.4f} ({_pct(d['a_full_rate'] / d['a_linear_rate'] - 1)}). "
            f"(b) beta = 1.3: no torsional stick in either model; the oscillation decays: "
            f"linearisation {d['b_linear_rate']:.4f}, reduced {d['b_reduced_rate']:.4f}, full "
            f"{d['b_full_rate']:.4f} ({_pct(d['b_full_rate'] / d['b_linear_rate'] - 1)}); the "
            f"full model's amplitude falls from {a_end[0]:.3f} to {a_end[-1]:.4f} over "
            f"T = {d['T']:g}. beta > 1 gives positive damping, as the paper says.")
    return ("reproduced" if ok else "differs"), text


# =========================================================================== Figure 15

_CAPTION15 = ("Quasi-limit cycle in the phase plane (phi, phi'). The parameters are n = 6, "
              "psi = 63.1, beta = 0.276, omega_o = 10, W_o - lambda = 3.44.")
_PARAMETERS15 = ("The caption's n = 6, psi = 63.1, beta = 0.276, omega0 = 10, W0 - lam = 3.44; "
                 "lam = 6.88, W0 = 10.32 (chosen). The paper gives no initial condition: "
                 "drillsim starts the full model from the nominal state with phi'(0) = 0.5, "
                 "1 and 2 (chosen; from the default kick 1e-3 omega0 it stays a circle of "
                 "radius 0.01) and the reduced model from phi'(0) = 0.5 and 1; T = 300 "
                 "(100 in quick mode).")


def fig15_data(quick=False):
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
        up = np.flatnonzero((res.dphi[:-1] < 0) & (res.dphi[1:] >= 0))
        out[f"full{i}_loop"] = float(np.mean(np.diff(res.t[up]))) if up.size > 2 else np.nan
        out[f"full{i}_sticks"] = int(D.stick_slip_cycles(res).size)
        out[f"full{i}_min_speed"] = float(p.omega0 + res.dphi.min())
    for i, a in enumerate((0.5, 1.0)):
        red = simulate_reduced(p, T, state0=(0.0, a))
        out[f"reduced{i}_phi"] = red.phi[::4]
        out[f"reduced{i}_dphi"] = red.dphi[::4]
        tm, am = D.torsional_amplitude(red)
        out[f"reduced{i}_amp_first"], out[f"reduced{i}_amp_last"] = float(am[0]), float(am[-1])
        out[f"reduced{i}_sticks"] = int(D.stick_slip_cycles(red).size)
    out["linear_damping"] = linear_damping(p)
    return out


def fig15(data=None, quick=False):
    """Draw Figure 15."""
    import matplotlib.pyplot as plt

    d = fig15_data(quick) if data is None else data
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.8), layout="constrained")
    colors = ("tab:blue", "tab:purple", "k")
    for i, a in enumerate(d["amplitudes"]):
        ax.plot(d[f"full{i}_phi"], d[f"full{i}_dphi"], color=colors[i], lw=0.3,
                label=f"full, phi'(0) = {a:g}")
    ax.plot(d["reduced0_phi"], d["reduced0_dphi"], color="tab:red", lw=1.0, ls="--",
            label="reduced, phi'(0) = 0.5")
    ax.axhline(d["omega_s"] - d["omega0"], color="0.5", lw=0.6, ls=":")
    ax.text(-2.3, d["omega_s"] - d["omega0"], r"$\omega_o+\dot\varphi=\omega_s$", fontsize=7,
            va="bottom")
    ax.set_xlabel(r"$\varphi$")
    ax.set_ylabel(r"$\dot\varphi$")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"Figure 15: omega0 = {d['omega0']:g} > omega_s = {d['omega_s']:.2f}, "
                 f"T = {d['T']:g}", fontsize=9)
    ax2.plot(d["reduced1_phi"], d["reduced1_dphi"], color="tab:red", lw=0.5)
    ax2.set_xlabel(r"$\varphi$")
    ax2.set_ylabel(r"$\dot\varphi$")
    ax2.set_title("reduced model from phi'(0) = 1: the speed dips below omega_s,\n"
                  "G_a > 0 there, and the orbit grows into stick-slip", fontsize=9)
    for a in (ax, ax2):
        a.grid(alpha=0.3)
    return fig


def fig15_verdict(data):
    d = data
    loops = [d[f"full{i}_loop"] for i in range(3)]
    rates = [d[f"full{i}_rate"] for i in range(3)]
    grow = all(r > 0 for r in rates) and all(d[f"full{i}_sticks"] == 0 for i in range(3))
    red_flat = abs(d["reduced0_amp_last"] / d["reduced0_amp_first"] - 1) < 1e-3
    red_grows = d["reduced1_amp_last"] > 2 * d["reduced1_amp_first"]
    ok = grow and red_flat and red_grows and all(abs(lp / TWO_PI - 1) < 0.02 for lp in loops)
    spread = (max(rates) - min(rates)) / max(rates)
    text = (f"Each loop takes {', '.join(f'{lp:.4f}' for lp in loops)} time units for "
            f"phi'(0) = 0.5, 1, 2 (2 pi = {TWO_PI:.4f}). The full model amplifies slowly, "
            f"without torsional stick: amplitude growth rates "
            f"{', '.join(f'{r:.3e}' for r in rates)} per unit time "
            f"({100 * (math.exp(rates[0] * TWO_PI) - 1):.3f} % per loop), the same for the "
            f"three amplitudes within {100 * spread:.2g} % (a linear effect, not the "
            f"switching of G_a), so the loop keeps whatever amplitude it starts with: 'the "
            f"amplitude strongly depends on the initial conditions'. The reduced model is "
            f"the harmonic oscillator while the speed stays above omega_s (phi'(0) = 0.5: "
            f"amplitude {d['reduced0_amp_first']:.4f} -> {d['reduced0_amp_last']:.4f}; "
            f"damping (5.8) {d['linear_damping']:g}); from phi'(0) = 1 its speed dips below "
            f"omega_s, G_a turns on and its amplitude grows from "
            f"{d['reduced1_amp_first']:.3f} to {d['reduced1_amp_last']:.3f} over T = "
            f"{d['T']:g} ({d['reduced1_sticks']} torsional stick phases), whereas the full "
            f"model from 1 and 2 (min speed {d['full1_min_speed']:.2f}, "
            f"{d['full2_min_speed']:.2f} < omega_s = {d['omega_s']:.2f}) keeps its slow "
            f"growth: the quasi-limit-cycle region of the full model is larger than the "
            f"reduced model's (section 6.2.2).")
    return ("reproduced" if ok else "differs"), text


# ============================================================================= gallery

_PARAMETERS12 = ("Base case from the caption: n = 6, beta = 0.3, psi = 63.1, W0 - lam = 2.6, "
                 "omega0 = 3; lam = 5.2 (chosen). Panels (chosen; the text ties (b), (c) to "
                 "Figure 9): (a) W0 - lam from 0.5 to 4.5 (lam = 5.2 fixed), (b) psi from 10 "
                 "to 1000, (c) omega0 from 0.5 to 10, (d) beta from 0 to 1.3 (drillsim's "
                 "addition). Reduced model (5.7) with G_a; with the numerical law in panel "
                 "(c) below omega_s (full mode). Full model: axial limit cycle settled at "
                 "constant rotation for max(60, 40 tau_n0) first (drillsim's choice: the "
                 "reduced model "
                 "assumes it), and from the nominal axial state with the kick phi'(0) = 1e-3 "
                 "omega0 (needed: phi = phi' = 0 is its exact equilibrium).")


GALLERY = [
    GalleryEntry(8, _CAPTION8, fig8_data, fig8, fig8_verdict, _PARAMETERS8),
    GalleryEntry(9, _CAPTION9, fig9_data, fig9, fig9_verdict, _PARAMETERS9),
    GalleryEntry(10, _CAPTION10, fig10_data, fig10, fig10_verdict, _PARAMETERS10),
    GalleryEntry(11, _CAPTION11, fig11_data, fig11, fig11_verdict, _PARAMETERS11),
    GalleryEntry(
        12,
        "Comparison between the standard deviation of the solution phi' of the full model "
        "and the approximated reduced model with n = 6, beta = 0.3, psi = 63.1, "
        "W_o - lambda = 2.6, omega_o = 3 obtained through numerical simulation with a "
        "simulation time T = 5.",
        fig12_data, fig12, fig12_verdict, _PARAMETERS12 + " T = 5 from phi = phi' = 0."),
    GalleryEntry(
        13,
        "Comparison between the standard deviation of the solution phi' of the original and "
        "slow systems with n = 6, beta = 0.3, psi = 63.1, W_o - lambda = 2.6, omega_o = 3 "
        "obtained through numerical simulation with a simulation time T = 130.",
        fig13_data, fig13, fig13_verdict,
        _PARAMETERS12 + " T = 130 from phi(0) = -(1 - beta) lam G_a(omega0) (5.10), "
        "phi'(0) = 1e-3 omega0, for both models."),
    GalleryEntry(14, _CAPTION14, fig14_data, fig14, fig14_verdict, _PARAMETERS14),
    GalleryEntry(15, _CAPTION15, fig15_data, fig15, fig15_verdict, _PARAMETERS15),
]
