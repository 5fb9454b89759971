"""Figures 16-20 of the paper: antiresonance and the experiments with an imposed rotation
or delay (section 6.1).

Each figure is ``figN_data(quick=False) -> dict`` (numbers only, from the experiments and
measures of :mod:`drillsim.antiresonance`), ``figN(data=None, quick=False) -> Figure`` and
``figN_verdict(data) -> Verdict``, the paper's claims measured on the data.

Parameters (the captions give n = 6, psi = 63.1, beta = 0.276, omega0 = 1, W0 - lam = 3.44
for Figure 16 and nothing else for Figures 17-20; drillsim chooses the rest):

* ``lam = 4`` (so ``W0 = 7.44``, ``W0/lam = 1.86 < 2``: no bouncing (4.20)) for every
  figure.  While the bit never lifts off, the stick friction ``lam g = n Delta`` does not
  involve ``lam``: any ``lam`` with ``W0/lam < 2`` gives the same trajectories.
* Figure 17: the imposed bit speed ``omega0 + (omega0/2) sin(tau)`` (amplitude ``omega0/2``
  about the bias ``omega0``, docs/errata.md's reading of the caption's "bias of omega0/2"),
  at the torsional natural frequency 1, from the nominal state, at omega0 = 1 and 3.
* Figure 18: shooting at the frozen delays of ``phi'`` in ``[-omega0/2, omega0/2]`` (the
  speeds Figure 17 sweeps), omega0 = 1 and 3.
* Figures 19-20: omega0 = 1; the delay is ``tau_n0`` for 16 axial cycles (the
  constant-delay cycle settles), then a ramp; Figure 19's slope is 0.2, Figure 20's
  slopes run from -0.3 to 0.5 (decreasing ramps start from ``2.4 tau_n0``).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .. import antiresonance as A
from .. import torsional
from ..claims import Claim, Verdict
from ..model import default_dt
from . import GalleryEntry
from ..drawing.notation import label
from ..drawing.style import LEGEND_SIZE, TITLE_SIZE, finish_axes, log_ticks, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["fig16_data", "fig16", "fig16_verdict", "fig17_data", "fig17", "fig17_verdict",
           "fig18_data", "fig18", "fig18_verdict", "fig19_data", "fig19", "fig19_verdict",
           "fig20_data", "fig20", "fig20_verdict", "GALLERY", "SETTLED"]

PI = math.pi
P16 = A.FIG16
K16 = P16.n * (1.0 - P16.beta)          # n (1 - beta): lam_n g -> its torque share
OMEGAS = (1.0, 3.0)
RAMP_SLOPE = 0.2

#: A ramp's plateaus count as settled when the last two differ by less than this
#: (in ``lam_n g``; the plateaus are about 0.5).
SETTLED = 1e-4


def _tag(omega0):
    return f"o{omega0:g}"


def _decimate(x, every):
    return np.ascontiguousarray(np.asarray(x)[::every])


# ----------------------------------------------------------------------------- Figure 16

def fig16_data(quick: bool = False) -> dict:
    """The full model at omega0 = 1 from the default state, against the reduced model (5.7);
    and where antiresonance occurs against omega0."""
    t_end = 200.0 if quick else 400.0
    p = P16
    free = A.free_run_regime(p, t_end, last=0.25)
    r = free["run"]
    slow = A.slow_part(r.t, r.dphi, free["axial_period"], r.dt)
    # the amplitude of the slow part in windows of 4 torsional periods, and its decay
    env_t, env = A.slow_envelope(r.t, slow, 8 * PI, 0.75 * t_end)
    rate = A.decay_rate(env_t, env)
    red = torsional.simulate(p, t_end, dt=default_dt(p))
    mr = red.t >= 0.75 * t_end
    stab = torsional.stability(p)
    scan_omegas = (np.array([0.6, 0.9, 1.0, 1.3]) if quick
                   else np.round(np.arange(0.5, 1.51, 0.1), 2))
    scan = A.speed_scan(scan_omegas, t_end=300.0 if quick else 400.0)
    every = 8
    zoom = r.t >= t_end - 8.0
    torsional_sticks = [t for t, k in r.events if k == "torsional_stick"]
    out = {
        "t": _decimate(r.t, every), "dphi": _decimate(r.dphi, every),
        "phi": _decimate(r.phi, every), "slow": _decimate(slow, every),
        "zoom_t": r.t[zoom], "zoom_dphi": r.dphi[zoom],
        "zoom_friction": K16 * p.lam_n * r.g[zoom],
        "red_t": _decimate(red.t, every), "red_dphi": _decimate(red.dphi, every),
        "env_t": env_t, "env": env, "decay_rate": rate,
        "t_end": t_end, "status": free["status"], "slip_up": free["slip_up"],
        "regime": free["regime"],
        "late_max_abs_dphi": free["max_abs_dphi"], "late_rms_dphi": free["rms_dphi"],
        "late_torsional_stick": free["torsional_stick_fraction"],
        "late_axial_stick": free["axial_stick_fraction"],
        "late_mean_phi": free["mean_phi"], "late_mean_friction": free["mean_friction"],
        "late_slow_amplitude": free["slow_amplitude"],
        "axial_period": free["axial_period"], "dominant_period": free["dominant_period"],
        "first_torsional_stick": torsional_sticks[0] if torsional_sticks else math.nan,
        "last_torsional_stick": torsional_sticks[-1] if torsional_sticks else math.nan,
        "red_growth_rate": stab.growth_rate, "red_damping": stab.damping,
        "red_equilibrium_phi": torsional.equilibrium(p)[0],
        "red_late_max_abs_dphi": float(np.max(np.abs(red.dphi[mr]))),
        "red_late_torsional_stick": float(np.mean(red.mode[mr] == 3)),
        "law_friction": float(p.lam_n * torsional.G_a(p.omega0, p)),
        "frozen_friction": float(A.max_friction_vs_speed(p, [0.0])["mean_friction"][0]),
        "omega0": p.omega0, "lam": p.lam, "W0": p.W0,
    }
    out.update({f"scan_{k}": (v if k == "omega0" or not k.endswith("regime")
                              else [str(x) for x in v]) for k, v in scan.items()})
    return out


def fig16(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 16: ``phi'`` of the full model (antiresonance) and of the reduced model."""
    data = fig16_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = new_figure((12, 7.8), "Figure 16: antiresonance -- the torsional vibrations die out "
                                "while the axial stick-slip goes on")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.1, 1])
    ax = top.subplots()
    ax.plot(d["red_t"], d["red_dphi"], color="tab:orange", lw=0.6, alpha=0.5,
            label="reduced model (5.7), analytical law $G_a$")
    ax.plot(d["t"], d["dphi"], color="k", lw=0.5, label="full model (2.10)-(2.12)")
    ax.plot(d["t"], d["slow"], color="tab:blue", lw=1.2,
            label=r"full model, $\dot\varphi$ averaged over one axial period")
    ax.axhline(-data["omega0"], color="0.5", ls=":", lw=0.8)
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$\dot\varphi$")
    ax.set_xlim(0, data["t_end"])
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    ax.set_title(rf"$n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\omega_o$ = {data['omega0']:g}, "
                 rf"$\mathcal{{W}}_o$ = {data['W0']:g}, $\lambda$ = {data['lam']:g} "
                 r"($\mathcal{W}_o - \lambda$ = 3.44); default start "
                 r"$\dot\varphi(0) = 10^{-3}\omega_o$", fontsize=TITLE_SIZE)
    axes = bottom.subplots(1, 4)
    ax = axes[0]
    ax.semilogy(d["env_t"], d["env"], "o-", ms=3, color="tab:blue")
    log_ticks(ax)
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel("torsional-frequency amplitude")
    ax.set_title(f"decay rate {data['decay_rate']:.3f}\n(reduced model: growth "
                 f"{data['red_growth_rate']:+.3f})", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax = axes[1]
    ax.plot(d["zoom_t"], d["zoom_dphi"], color="k", lw=1.0)
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$\dot\varphi$")
    twin = ax.twinx()
    twin.plot(d["zoom_t"], d["zoom_friction"], color="tab:red", lw=0.8)
    twin.set_ylabel(label("friction_torque"), color="tab:red")
    ax.set_title(f"late: axial stick-slip (period\n{data['axial_period']:.4f}) drives "
                 r"$\dot\varphi$", fontsize=9)
    ax.grid(alpha=0.3)
    ax = axes[2]
    late = d["t"] >= 0.75 * data["t_end"]
    ax.plot(d["phi"][~late], d["dphi"][~late], color="0.7", lw=0.3, label="transient")
    ax.plot(d["phi"][late], d["dphi"][late], color="k", lw=0.6, label="last quarter")
    ax.plot([data["red_equilibrium_phi"]], [0.0], "x", color="tab:orange", ms=8,
            label="(5.10)")
    ax.set_xlabel(r"$\varphi$")
    ax.set_ylabel(r"$\dot\varphi$")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = axes[3]
    om = d["scan_omega0"]
    for start, marker, colour in (("default", "o", "k"), ("equilibrium", "x", "tab:orange")):
        amp = d[f"scan_{start}_slow_amplitude"] / om
        ax.semilogy(om, amp, marker + "-", color=colour, ms=5, lw=0.8,
                    label=f"{start} start" + (" (5.10)" if start == "equilibrium" else ""))
        stick = d[f"scan_{start}_torsional_stick"] > 0
        ax.semilogy(om[stick], amp[stick], "s", color=colour, ms=8, mfc="none")
    ax.axhline(0.01, color="0.5", ls=":", lw=0.8)
    log_ticks(ax)
    ax.set_xlabel(label("omega0"))
    ax.set_ylabel(r"torsional-frequency amplitude / $\omega_o$")
    ax.set_title("where: squares = torsional stick", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    return fig


def _speeds(values):
    return ", ".join(f"{o:g}" for o in values) or "none"


def fig16_verdict(data: dict) -> Verdict:
    """Figure 16's claims: the torsional vibrations die out, the reduced model says they grow."""
    d = data
    scan = A.scan_summary({k[5:]: np.asarray(v) for k, v in d.items() if k.startswith("scan_")})
    claims = [
        Claim("regime", r"the full model's regime over the last quarter of the run",
              "'torsional vibrations are stabilized by the axial vibrations' (caption)",
              str(d["regime"]), "antiresonance",
              d["regime"] == "antiresonance"),
        Claim.bound("small-torsion", r"max $|\dot\varphi|$ over the last quarter, relative to "
                    r"$\omega_o$", paper="'small vibrations of the bit angular velocity around "
                    "its nominal value' (section 7)", value=d["late_max_abs_dphi"] / d["omega0"],
                    upper=0.5, percent=True,
                    measured=f"{100 * d['late_max_abs_dphi'] / d['omega0']:.0f} % "
                             rf"($|\dot\varphi|$ = {d['late_max_abs_dphi']:.3f})"),
        Claim.bound("decays", "decay rate of the torsional-frequency part of $\\dot\\varphi$",
                    paper="the axial stick-slip 'eventually damp[s] the torsional vibrations' "
                          "(section 6.1)", value=d["decay_rate"], upper=0.0, digits=2),
        Claim.bound("axial-stick-slip", "axial stick over the last quarter (share of the time)",
                    paper="'the axial dynamics exhibit stick-slip oscillations' (section 6.1)",
                    value=d["late_axial_stick"], lower=0.3, percent=True,
                    measured=f"{100 * d['late_axial_stick']:.0f} %"),
        Claim("no-bouncing", "lift-offs in the run, and its status",
              "drilling goes on (no bit bouncing)", f"{d['slip_up']}, {d['status']}",
              "none, finished", d["slip_up"] == 0 and d["status"] == "finished"),
        Claim("reduced-misses-it", "the reduced model (5.7): growth rate (5.8), and torsional "
              "stick over its last quarter",
              "'not predicted by the two-time-scales approach' (section 6.1)",
              f"{d['red_growth_rate']:+.4f}, {100 * d['red_late_torsional_stick']:.0f} %",
              "growth above 0 and stick-slip",
              d["red_growth_rate"] > 0 and d["red_late_torsional_stick"] > 0),
    ]
    parts = []
    for start in ("default", "equilibrium"):
        found = scan[start]
        parts.append(f"from the {start} start, antiresonance at $\\omega_o$ = "
                     f"{_speeds(found['antiresonance'])}; torsional stick-slip at "
                     f"{_speeds(found['stick_slip'])}; a torsional oscillation "
                     f"without stick at {_speeds(found['oscillation'])}")
    if np.isfinite(scan["window"][0]):
        conclusion = (f" Antiresonance is found between $\\omega_o$ = {scan['window'][0]:g} and "
                      f"{scan['window'][1]:g}")
        if scan["below"].size:
            conclusion += (f"; below it ($\\omega_o \\leq$ {scan['below'].max():g}) the full "
                           "model is back in torsional stick-slip, so antiresonance is a window "
                           "of low speeds, not every low speed")
        if scan["coexisting"].size:
            conclusion += ("; it coexists with torsional stick-slip (depending on the start) "
                           f"at $\\omega_o$ = {_speeds(scan['coexisting'])}")
        conclusion += "."
    else:
        conclusion = " No antiresonance in the scan."
    notes = (f"From the default start the full model is first in torsional stick-slip (sticks "
             f"from $\\tau$ = {d['first_torsional_stick']:.1f} to "
             f"{d['last_torsional_stick']:.1f}), "
             f"then the torsional-frequency part of $\\dot\\varphi$ decays like "
             f"$\\exp({d['decay_rate']:.3f}\\tau)$ to "
             f"{d['late_slow_amplitude']:.1e}; over the last quarter of the run ($\\tau$ up to "
             f"{d['t_end']:g}) the remaining ripple has the period "
             f"{d['dominant_period']:.4f} of the axial stick-slip cycle ({d['axial_period']:.5f}), "
             "not the torsional $2\\pi$: the bit's speed is phase-locked to the axial cycle "
             f"(mean $\\lambda_n g$ = {d['late_mean_friction']:.4f}). The reduced model has "
             "damping "
             f"{d['red_damping']:.4f} and ends with max $|\\dot\\varphi|$ "
             f"{d['red_late_max_abs_dphi']:.2f}. The torsional equilibrium reached is $\\varphi$ = "
             f"{d['late_mean_phi']:.3f}, not (5.10)'s {d['red_equilibrium_phi']:.3f}: the mean "
             f"friction {d['late_mean_friction']:.4f} is below both the law's "
             f"$\\lambda_n G_a(\\omega_o)$ = {d['law_friction']:.4f} and the frozen-delay cycle's "
             f"{d['frozen_friction']:.4f}. Against $\\omega_o$ (the same parameters otherwise): "
             + "; ".join(parts) + "." + conclusion)
    return Verdict(claims, notes)


# ----------------------------------------------------------------------------- Figure 17

def _harmonic(omega0, periods):
    return A.harmonic_run(A.fig16_params(omega0), periods=periods, transient=2)


def fig17_data(quick: bool = False) -> dict:
    """Harmonic imposed speed at omega0 = 1 and 3: delay, friction and its plateaus."""
    periods = 4 if quick else 12
    out = {"periods": periods, "transient": 2, "amplitude_ratio": 0.5}
    for omega0 in OMEGAS:
        p = A.fig16_params(omega0)
        h = _harmonic(omega0, periods)
        s = h.sticks
        tag = _tag(omega0)
        a, b = 4 * PI, 8 * PI                      # the drawn window: 2 periods
        m = (s.t >= a) & (s.t <= b)
        inwin = (s.stick_t >= h.window[0]) & np.isfinite(s.slip_slope)
        free = A.free_run_regime(p, 200.0 if quick else 300.0)
        out.update({
            f"{tag}_t": s.t[m], f"{tag}_speed": omega0 + s.dphi[m],
            f"{tag}_delay_term": p.v0 * (s.tau_n[m] - p.tau_n0),
            f"{tag}_friction": K16 * s.lam_n * s.g[m],
            f"{tag}_stick_t": s.stick_t[inwin], f"{tag}_height": K16 * s.height[inwin],
            f"{tag}_stick_speed": omega0 + s.dphi_at[inwin],
            f"{tag}_slip_slope": s.slip_slope[inwin], f"{tag}_stick_delay": s.tau_n_at[inwin],
            f"{tag}_damping_friction": h.damping_friction,
            f"{tag}_damping_torque": h.damping_torque,
            f"{tag}_corr_speed": h.corr_speed, f"{tag}_corr_accel": h.corr_accel,
            f"{tag}_corr_slope": h.corr_slope,
            f"{tag}_corr_delay": h.corr_delay, f"{tag}_fit_a": h.fit_slope[0],
            f"{tag}_fit_b": h.fit_slope[1],
            f"{tag}_v0": p.v0, f"{tag}_tau_n0": p.tau_n0, f"{tag}_status": s.status,
            f"{tag}_red_damping": torsional.linear_damping(p),
            f"{tag}_free_torsional_stick": free["torsional_stick_fraction"],
            f"{tag}_free_max_abs_dphi": free["max_abs_dphi"],
        })
    return out


def fig17(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 17: ``v0 (tau_n - tau_n0)`` and ``n (1 - beta) lam_n g`` under a harmonic speed."""
    data = fig17_data(quick) if data is None else data
    fig = new_figure((12, 7.5), r"Figure 17: imposed bit speed $\omega_o + (\omega_o/2)\sin\tau$; "
                                r"$n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, "
                                r"$\mathcal{W}_o - \lambda$ = 3.44, $\lambda$ = 4")
    axes = fig.subplots(3, 2, sharex="col")
    for col, omega0 in enumerate(OMEGAS):
        tag = _tag(omega0)
        t = np.asarray(data[f"{tag}_t"])
        ax = axes[0, col]
        ax.plot(t, data[f"{tag}_speed"], color="tab:green")
        ax.set_ylabel(label("speed", "imposed"))
        regime = "antiresonance" if data[f"{tag}_damping_friction"] > 0 else "stick-slip"
        ax.set_title(rf"$\omega_o$ = {omega0:g} ({regime} in the full model); equivalent "
                     f"damping c = {data[f'{tag}_damping_friction']:+.3f}", fontsize=TITLE_SIZE)
        ax = axes[1, col]
        ax.plot(t, data[f"{tag}_delay_term"], color="tab:blue")
        ax.set_ylabel(r"$v_o(\tau_n - \tau_{no})$")
        ax = axes[2, col]
        ax.plot(t, data[f"{tag}_friction"], color="k", lw=0.8)
        st = np.asarray(data[f"{tag}_stick_t"])
        sel = (st >= t[0]) & (st <= t[-1])
        ax.plot(st[sel], np.asarray(data[f"{tag}_height"])[sel], "o", color="tab:red", ms=4,
                mfc="none", label="plateaus (value at each axial stick)")
        ax.set_ylabel(label("friction_torque"))
        ax.set_xlabel(label("tau"))
        ax.legend(fontsize=LEGEND_SIZE, loc="lower left", framealpha=0.9)
        finish_axes(*axes[:, col])
    return fig


def fig17_verdict(data: dict) -> Verdict:
    """Figure 17's claims: the plateaus damp torsion at omega0 = 1 and feed it at omega0 = 3."""
    d = data
    c1, c3 = d["o1_damping_friction"], d["o3_damping_friction"]
    claims = [
        Claim.bound("damps-at-1", r"$\omega_o$ = 1: equivalent damping $c$ of the friction "
                    "torque", paper="antiresonance: the plateaus of $g$ synchronised with the "
                    "angular velocity stabilise the torsional equilibrium (section 6.1)",
                    value=c1, lower=0.0),
        Claim.bound("feeds-at-3", r"$\omega_o$ = 3: equivalent damping $c$ of the friction "
                    "torque", paper="stick-slip vibrations in torsion (caption, right)",
                    value=c3, upper=0.0),
        Claim("synchronised", "correlation of the plateaus with the speed at the stick, "
              r"$\omega_o$ = 1 against 3", "synchronised at the low speed (section 6.1)",
              f"{d['o1_corr_speed']:+.2f} against {d['o3_corr_speed']:+.2f}", "higher at 1",
              d["o1_corr_speed"] > d["o3_corr_speed"], d["o1_corr_speed"]),
        Claim("free-model", r"the free full model: torsional stick over its last third, "
              r"$\omega_o$ = 1 and 3", "antiresonance at 1, stick-slip at 3 (caption)",
              f"{100 * d['o1_free_torsional_stick']:.0f} %, "
              f"{100 * d['o3_free_torsional_stick']:.0f} %", "none at 1, some at 3",
              d["o1_free_torsional_stick"] == 0 and d["o3_free_torsional_stick"] > 0),
    ]
    parts = []
    for omega0 in OMEGAS:
        tag = _tag(omega0)
        h = np.asarray(d[f"{tag}_height"])
        parts.append(
            rf"$\omega_o$ = {omega0:g}: plateaus of $n(1-\beta)\lambda_n g$ from {h.min():.3f} "
            f"to {h.max():.3f}; correlation with the rate of change of the speed "
            f"{d[f'{tag}_corr_accel']:+.2f}, with the delay's slope over the preceding slip "
            f"{d[f'{tag}_corr_slope']:+.2f}, with the delay itself {d[f'{tag}_corr_delay']:+.2f}; "
            f"c over {d['periods']} periods {d[f'{tag}_damping_friction']:+.4f} (whole torque "
            rf"{d[f'{tag}_damping_torque']:+.4f}; the reduced model's $(1-\beta)\lambda G_a'$ = "
            rf"{d[f'{tag}_red_damping']:+.4f}); the free full model's max $|\dot\varphi|$ "
            f"{d[f'{tag}_free_max_abs_dphi']:.2f}.")
    lag = d["o3_corr_accel"] > d["o3_corr_speed"]
    notes = (" ".join(parts) + r" At $\omega_o$ = 1 the plateaus are high when the bit turns "
             "fast, so the friction torque dissipates torsional energy ($c > 0$); at "
             r"$\omega_o$ = 3 they are less so"
             + (" (they follow the acceleration more than the speed)" if lag else "")
             + " and $c < 0$: velocity weakening, stick-slip. The plateaus track the delay's "
             "slope during the slip phase far better than the delay's value.")
    return Verdict(claims, notes)


# ----------------------------------------------------------------------------- Figure 18

def fig18_data(quick: bool = False) -> dict:
    """Max of ``n (1 - beta) lam_n g`` over the delay-frozen axial cycle against ``phi'``."""
    points = 5 if quick else 11
    out = {"points": points}
    for omega0 in OMEGAS:
        p = A.fig16_params(omega0)
        tag = _tag(omega0)
        dphi = np.linspace(-0.5 * omega0, 0.5 * omega0, points)
        res = A.max_friction_vs_speed(p, dphi)
        h = _harmonic(omega0, 4 if quick else 8)
        m = (h.sticks.stick_t >= h.window[0])
        out.update({
            f"{tag}_dphi": res["dphi"], f"{tag}_tb_n": res["tb_n"],
            f"{tag}_max_torque": res["max_torque"],
            f"{tag}_mean_friction": res["mean_friction"], f"{tag}_period": res["period"],
            f"{tag}_regime": [str(x) for x in res["regime"]],
            f"{tag}_approx_torque": float(K16 * p.vb0 * p.tb_n0),
            f"{tag}_harmonic_dphi": h.sticks.dphi_at[m],
            f"{tag}_harmonic_height": K16 * h.sticks.height[m],
        })
    # where the independence ends: short delays (high constant speeds)
    short = np.array([3.0, 4.0]) if quick else np.array([2.5, 3.0, 3.5, 3.75, 4.0])
    speeds = 2.0 * PI * P16.sqrt_npsi / (P16.n * short)
    res = A.max_friction_vs_speed(P16, speeds - P16.omega0)
    out.update(short_tb_n=short, short_max_torque=res["max_torque"])
    return out


def fig18(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 18: the shooting maximum against ``phi'``, with Figure 17's plateaus."""
    data = fig18_data(quick) if data is None else data
    fig = new_figure((11, 4.6), "Figure 18: the maximum friction of the axial limit cycle does "
                                "not depend on the (frozen) delay")
    axes = fig.subplots(1, 2)
    for ax, omega0 in zip(axes, OMEGAS):
        tag = _tag(omega0)
        ax.plot(data[f"{tag}_harmonic_dphi"], data[f"{tag}_harmonic_height"], ".",
                color="0.6", ms=4, label="plateaus under the harmonic speed (Figure 17)")
        ax.plot(data[f"{tag}_dphi"], data[f"{tag}_max_torque"], "o-", color="tab:blue",
                label="max over the delay-frozen limit cycle (shooting)")
        ax.axhline(data[f"{tag}_approx_torque"], color="tab:orange", ls="--",
                   label=r"approximation: $n(1-\beta)\bar v_o\bar\tau_{no}$ (4.16)")
        ax.set_xlabel(label("dphi") + r"  ($\bar\tau_n = 2\pi\sqrt{n\psi}/(n(\omega_o + "
                                      r"\dot\varphi))$)")
        ax.set_ylabel("max " + label("friction_torque"))
        ax.set_title(rf"$\omega_o$ = {omega0:g}", fontsize=TITLE_SIZE)
        finish_axes(ax)
        ax.legend(fontsize=LEGEND_SIZE, loc="lower left")
    return fig


def fig18_verdict(data: dict) -> Verdict:
    """Figure 18's claim: the delay-frozen cycle's maximum does not depend on the delay."""
    d = data
    claims, parts = [], []
    for omega0 in OMEGAS:
        tag = _tag(omega0)
        mx = np.asarray(d[f"{tag}_max_torque"], dtype=float)
        good = np.isfinite(mx)
        spread = float((mx[good].max() - mx[good].min()) / mx[good].mean()) if good.any() \
            else np.nan
        tb = np.asarray(d[f"{tag}_tb_n"])
        claims.append(Claim(
            f"independent-at-{omega0:g}", rf"$\omega_o$ = {omega0:g}: relative spread of the "
            rf"maximum over $\dot\varphi$ in [{-omega0 / 2:g}, {omega0 / 2:g}] "
            rf"($\bar\tau_n$ from {tb.min():.2f} to {tb.max():.2f})",
            r"'the amplitude of the axial limit cycle is influenced only by $v_o\tau_{no}$ and "
            r"not by $\tau_n$' (section 6.1)", f"{spread:.1e} (maximum {mx[good].mean():.6f})",
            "below 1e-6; a cycle at every point", bool(good.all()) and spread < 1e-6, spread))
        mean = np.asarray(d[f"{tag}_mean_friction"], dtype=float)
        h = np.asarray(d[f"{tag}_harmonic_height"])
        parts.append(
            rf"$\omega_o$ = {omega0:g}: the mean friction $\lambda_n\langle g\rangle$ falls from "
            f"{mean[0]:.4f} to {mean[-1]:.4f} (velocity weakening); the approximation's "
            rf"$n(1-\beta)\bar v_o\bar\tau_{{no}}$ = {d[f'{tag}_approx_torque']:.4f} is "
            f"{100 * (d[f'{tag}_approx_torque'] / mx[good].mean() - 1):+.1f} % off; under the "
            f"harmonic speed the plateaus range over [{h.min():.3f}, {h.max():.3f}].")
    notes = (" ".join(parts) + r" The maximum is set by $\bar v_o \bar\tau_{no}$, so the "
             "variation of the plateaus in Figure 17 is not a quasi-static effect of the delay. "
             r"For a constant speed $\dot\varphi = 2\pi/(n\tau_n) - \omega_o$ is exact. The "
             r"independence needs a delay longer than the slip phase: at $\bar\tau_n$ = "
             + ", ".join(f"{tb:g}" for tb in d["short_tb_n"]) + " the maximum is "
             + ", ".join(f"{v:.4f}" for v in d["short_max_torque"]) + ".")
    return Verdict(claims, notes)


# ----------------------------------------------------------------------------- Figure 19

def fig19_data(quick: bool = False) -> dict:
    """The delay ramp of slope 0.2 at omega0 = 1: the delay and the plateaus of ``g``."""
    p = P16
    r = A.ramp_run(p, RAMP_SLOPE)
    shifted = A.ramp_run(p, RAMP_SLOPE, h0=2.4 * p.tau_n0)
    s = r.sticks
    every = 2
    n = min(r.after.size, shifted.after.size)
    return {
        "t": _decimate(s.t, every), "tau_n": _decimate(s.tau_n, every),
        "friction": _decimate(K16 * s.lam_n * s.g, every),
        "stick_t": s.stick_t, "height": K16 * s.height,
        "after": K16 * r.after, "shifted_after": K16 * shifted.after,
        "shifted_h0": shifted.h0, "shift_difference": float(np.max(np.abs(
            r.after[:n] - shifted.after[:n]))) * K16,
        "before": K16 * r.before, "settled": K16 * r.settled, "change": K16 * r.change,
        "h0": r.h0, "slope": r.slope, "start": r.start, "t_end": r.t_end,
        "tau_n_end": float(r.delay(r.t_end)), "status": s.status,
        "slip_slope_after": s.slip_slope[s.stick_t >= r.start],
    }


def fig19(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 19: ``tau_n`` and ``n (1 - beta) lam_n g`` under an increasing delay ramp."""
    data = fig19_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = new_figure((11, 7.5), r"Figure 19: the delay as an increasing ramp ($\omega_o$ = 1, "
                                r"$n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, "
                                r"$\mathcal{W}_o - \lambda$ = 3.44, $\lambda$ = 4)")
    axes = fig.subplots(3, 1)
    axes[0].plot(d["t"], d["tau_n"], color="tab:blue")
    axes[0].axvline(data["start"], color="0.5", ls=":", lw=0.8)
    axes[0].set_ylabel(label("tau_n"))
    axes[0].set_title(rf"delay $\tau_{{no}}$ = {data['h0']:.4f} until $\tau$ = "
                      f"{data['start']:.2f}, then slope {data['slope']:g} (up to "
                      f"{data['tau_n_end']:.2f})", fontsize=TITLE_SIZE)
    axes[1].plot(d["t"], d["friction"], color="k", lw=0.6)
    axes[1].plot(d["stick_t"], d["height"], "o", color="tab:red", ms=3, mfc="none",
                 label="plateaus")
    axes[1].axvline(data["start"], color="0.5", ls=":", lw=0.8)
    axes[1].set_ylabel(label("friction_torque"))
    axes[1].set_xlabel(label("tau"))
    axes[1].legend(fontsize=LEGEND_SIZE + 0.5, loc="lower left")
    ax = axes[2]
    k = np.arange(1, d["after"].size + 1)
    ax.plot(k, d["after"], "o-", color="tab:red",
            label=rf"ramp from $\tau_{{no}}$ = {data['h0']:.3f}")
    ax.plot(np.arange(1, d["shifted_after"].size + 1), d["shifted_after"], "x--",
            color="tab:purple", label=f"same slope from {data['shifted_h0']:.3f}")
    ax.axhline(data["before"], color="k", ls=":", lw=0.8,
               label=f"constant delay: {data['before']:.4f}")
    ax.set_xlabel("plateau number after the ramp starts")
    ax.set_ylabel("plateau of " + label("friction_torque"))
    ax.set_title(f"plateaus settle at {data['settled']:.4f} while the delay keeps growing",
                 fontsize=TITLE_SIZE)
    ax.legend(fontsize=LEGEND_SIZE + 0.5)
    finish_axes(*axes)
    return fig


def fig19_verdict(data: dict) -> Verdict:
    """Figure 19's claims: on a ramp the plateaus settle to a value set by the slope."""
    d = data
    drop = d["settled"] / d["before"] - 1
    claims = [
        Claim.bound("lower-on-ramp", "settled plateau on the increasing ramp, relative to the "
                    "constant delay's", paper="the variation of the delay during the slip "
                    "phase changes the plateaus (section 6.1)", value=drop, upper=0.0,
                    measured=f"{d['settled']:.6f} vs {d['before']:.6f} ({100 * drop:+.2f} %)"),
        Claim.bound("settles", "change between the last two plateaus on the ramp",
                    paper="a plateau set by the slope while the delay keeps growing",
                    value=d["change"], upper=K16 * SETTLED, digits=2),
        Claim.bound("slope-not-value", "largest difference from the same ramp started at "
                    f"{d['shifted_h0']:.3f}", paper="the slope of the delay, not its value, "
                    "sets the plateau (section 6.1)", value=d["shift_difference"], upper=1e-6,
                    digits=2),
    ]
    notes = (rf"With the delay constant at $\tau_{{no}}$ the plateaus of "
             rf"$n(1-\beta)\lambda_n g$ are {d['before']:.6f} (the shooting value of Figure 18). "
             f"On the ramp of slope {d['slope']:g} they fall within a few cycles and stay while "
             f"the delay grows from {d['h0']:.3f} to {d['tau_n_end']:.2f}: an increasing delay "
             "(a slowing bit) lowers the plateaus.")
    return Verdict(claims, notes)


# ----------------------------------------------------------------------------- Figure 20

def fig20_data(quick: bool = False) -> dict:
    """The plateau a delay ramp settles to against its slope, with Figure 17's samples."""
    if quick:
        slopes = np.array([-0.2, 0.0, 0.1, 0.2, 0.3])
    else:
        slopes = np.round(np.concatenate([np.arange(-0.3, 0.401, 0.05), [0.45, 0.5]]), 2)
    res = A.plateau_vs_slope(P16, slopes)
    out = {"slope": res["slope"], "settled": res["settled_torque"],
           "change": K16 * res["change"], "first": K16 * res["first"],
           "before": float(res["before_torque"][0]), "count": res["count"]}
    out["small_slope_coefficient"] = A.slope_coefficient(slopes, out["settled"], res["change"],
                                                         settled=SETTLED)
    for omega0 in OMEGAS:
        h = _harmonic(omega0, 4 if quick else 8)
        tag = _tag(omega0)
        m = (h.sticks.stick_t >= h.window[0]) & np.isfinite(h.sticks.slip_slope)
        out.update({f"{tag}_slip_slope": h.sticks.slip_slope[m],
                    f"{tag}_height": K16 * h.sticks.height[m],
                    f"{tag}_fit_a": h.fit_slope[0], f"{tag}_corr_slope": h.corr_slope})
    return out


def fig20(data: dict | None = None, quick: bool = False) -> Figure:
    """Figure 20: the settled plateau of ``n (1 - beta) lam_n g`` against the ramp's slope."""
    data = fig20_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = new_figure((11, 4.8), r"Figure 20: the plateau height against the slope of the delay "
                                r"ramp ($\omega_o$ = 1; decreasing ramps start from "
                                r"2.4 $\tau_{no}$)")
    left, right = fig.subplots(1, 2)
    settled = d["change"] < K16 * SETTLED
    for ax in (left, right):
        for omega0, colour in zip(OMEGAS, ("tab:green", "tab:purple")):
            tag = _tag(omega0)
            ax.plot(d[f"{tag}_slip_slope"], d[f"{tag}_height"], ".", ms=3, color=colour,
                    alpha=0.6, label=rf"harmonic speed, $\omega_o$ = {omega0:g} (Figure 17)")
        ax.plot(d["slope"][settled], d["settled"][settled], "o-", color="tab:red",
                label="delay ramp: settled plateau")
        if (~settled).any():
            ax.plot(d["slope"][~settled], d["settled"][~settled], "o", color="tab:red",
                    mfc="none", label="delay ramp: not settled (last plateau)")
        ax.axhline(data["before"], color="k", ls=":", lw=0.8, label="constant delay")
        ax.set_xlabel(r"slope of $\tau_n$ (harmonic: mean over the slip before the plateau)")
        ax.set_ylabel("max " + label("friction_torque") + " (plateau)")
        finish_axes(ax)
    left.legend(fontsize=LEGEND_SIZE, loc="lower left")
    xs, ys = d["slope"][settled], d["settled"][settled]
    right.set_xlim(xs.min() - 0.03, xs.max() + 0.03)
    right.set_ylim(min(ys.min(), data["before"]) - 0.03, max(ys.max(), data["before"]) + 0.03)
    right.set_title(f"settled range; slope at 0: {data['small_slope_coefficient']:.3f} (ramps), "
                    f"{data['o1_fit_a']:.3f} / {data['o3_fit_a']:.3f} (harmonic fits)",
                    fontsize=TITLE_SIZE)
    return fig


def fig20_verdict(data: dict) -> Verdict:
    """Figure 20's claims: the settled plateau falls monotonically with the ramp's slope."""
    d = data
    slope = np.asarray(d["slope"])
    settled = np.asarray(d["settled"])
    ok_set = np.asarray(d["change"]) < K16 * SETTLED
    mono = bool(np.all(np.diff(settled[ok_set]) < 0))
    at_zero = float(settled[np.argmin(np.abs(slope))])
    claims = [
        Claim("monotonic", "settled plateau against the slope of the ramp, over "
              f"[{slope[ok_set].min():g}, {slope[ok_set].max():g}]",
              "a 'discrepancy' that varies with the slope (Figure 20): 'the axial dynamics act "
              "as a sampler of the derivative of the delay'",
              ", ".join(f"{a + 0.0:+.2f}: {v:.4f}" for a, v in zip(slope[ok_set], settled[ok_set])),
              "strictly decreasing", mono),
        Claim.compare("zero-slope", "settled plateau at slope 0",
                      paper="the constant-delay plateau", value=at_zero, target=d["before"],
                      abs=1e-6, digits=6),
        Claim("both-sides", "first and last settled plateau against the constant delay's",
              "a decreasing delay raises the plateaus, an increasing one lowers them",
              f"{settled[ok_set][0]:.4f} > {d['before']:.4f} > {settled[ok_set][-1]:.4f}",
              "on either side", settled[ok_set][0] > d["before"] > settled[ok_set][-1]),
    ]
    unsettled = slope[~ok_set]
    notes = (f"Near zero slope the plateau changes by {d['small_slope_coefficient']:.3f} per unit "
             "slope; regressing Figure 17's plateaus on the delay's slope over the preceding slip "
             rf"gives {d['o1_fit_a']:.3f} ($\omega_o$ = 1, correlation "
             rf"{d['o1_corr_slope']:+.2f}) and {d['o3_fit_a']:.3f} ($\omega_o$ = 3, "
             f"{d['o3_corr_slope']:+.2f}). Friction that grows with the speed is the direction "
             "that damps torsion.")
    if unsettled.size:
        notes += (" For slopes " + ", ".join(f"{a:g}" for a in unsettled)
                  + " the plateaus do not settle: they keep falling (last value "
                  + ", ".join(f"{v:.3f}" for v in settled[~ok_set]) + ").")
    return Verdict(claims, notes)


# ----------------------------------------------------------------------------- gallery

_COMMON = (r"$n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276 (Figure 16's caption, also used for Figures "
           r"17-20, whose captions give no values); $\mathcal{W}_o - \lambda$ = 3.44 (caption); "
           r"$\lambda$ = 4, $\mathcal{W}_o$ = 7.44 chosen ($\mathcal{W}_o/\lambda$ = 1.86 < 2, no "
           r"bouncing; the trajectories do not depend on $\lambda$ as long as the bit never "
           "lifts off).")

GALLERY = [
    GalleryEntry.paper(
        16, shows="antiresonance: the axial stick-slip damps the torsional vibrations",
        caption=r"Antiresonance regime: Torsional vibrations are stabilized by the axial "
                r"vibrations ($n$ = 6, $\psi$ = 63.1, $\beta$ = 0.276, $\omega_o$ = 1, "
                r"$\mathcal{W}_o - \lambda$ = 3.44).",
        data=fig16_data, draw=fig16, verdict=fig16_verdict,
        parameters=_COMMON + r" $\omega_o$ = 1 (caption). Chosen: the default start (nominal "
        r"state, $\dot\varphi(0) = 10^{-3}\omega_o$), 400 time units (quick: 200); the reduced "
        r"model (5.7) with the analytical law from the same start; a scan of $\omega_o$ from 0.5 "
        "to 1.5 (quick: 0.6, 0.9, 1, 1.3) from that start and from (5.10), 400 time units each "
        "(quick: 300), classified over the last quarter.",
        docs="antiresonance"),
    GalleryEntry.paper(
        17, shows="the friction plateaus under a harmonic imposed speed",
        caption=r"Evolution of $v_o(\tau_n - \tau_{no})$ and $n(1 - \beta)\lambda_n g(\dot u)$ "
                r"when the angular bit velocity $\dot\varphi + \omega_o$ is imposed to be "
                r"harmonic and with a bias of $\omega_o/2$. On the left, the rotational speed "
                r"$\omega_o$ is such that we observe numerically the antiresonance mode, while on "
                "the right, the steady state corresponding motion is stick-slip vibrations in "
                "torsion.",
        data=fig17_data, draw=fig17, verdict=fig17_verdict,
        parameters=_COMMON + r" $\omega_o$ = 1 and 3 (text). Chosen: speed $\omega_o + "
        r"(\omega_o/2)\sin\tau$ -- amplitude $\omega_o/2$ about the bias $\omega_o$ (the text's "
        r"'amplitude'; the caption's 'bias of $\omega_o/2$' read as in the errata), frequency 1 "
        "(the torsional natural frequency), from the nominal state; measures over 12 periods "
        "(quick: 4) after 2.",
        docs="antiresonance"),
    GalleryEntry.paper(
        18, shows="the delay-frozen axial cycle's maximum friction against the speed",
        caption=r"Evolution of the maximum value of $n(1 - \beta)\lambda_n g(\dot u)$ over one "
                r"axial limit cycle for different values of $\dot\varphi$ obtained with the "
                r"shooting method (we use the approximation $\dot\varphi \approx 2\pi/(n\tau_n) "
                r"- \omega_o$).",
        data=fig18_data, draw=fig18, verdict=fig18_verdict,
        parameters=_COMMON + r" Chosen: $\omega_o$ = 1 and 3, $\dot\varphi$ in "
        r"$[-\omega_o/2, \omega_o/2]$ (11 points; quick: 5), frozen delay $\bar\tau_n = "
        r"2\pi\sqrt{n\psi}/(n(\omega_o + \dot\varphi))$, nominal $\bar v_o$ and $\bar\tau_{no}$; "
        "shooting with drillsim.axial.limit_cycle's defaults; also at the short delays "
        r"$\bar\tau_n$ = 2.5, 3, 3.5, 3.75, 4 (quick: 3, 4), where the independence ends; the "
        "plateaus of Figure 17's runs (8 periods, quick: 4) for comparison.",
        docs="antiresonance"),
    GalleryEntry.paper(
        19, shows="the friction plateaus under an increasing delay ramp",
        caption=r"Evolution of $\tau_n$ and $n(1 - \beta)\lambda_n g(\dot u)$ when the delay "
                "changes as an increasing ramp.",
        data=fig19_data, draw=fig19, verdict=fig19_verdict,
        parameters=_COMMON + rf" Chosen: $\omega_o$ = 1; the delay is $\tau_{{no}}$ = "
        f"{P16.tau_n0:.4f} for 16 axial cycles (until $\\tau$ = "
        f"{A.cycle_time(P16, P16.tau_n0) * 16:.2f}), then rises with slope {RAMP_SLOPE:g} for "
        r"about 8 cycles; initial kick $\dot u(0) = v_o$ (the nominal state is an exact "
        r"equilibrium at a constant $\tau_{no}$); the same ramp from 2.4 $\tau_{no}$ for "
        "comparison.",
        docs="antiresonance"),
    GalleryEntry.paper(
        20, shows="the settled plateau against the slope of the delay ramp",
        caption=r"Discrepancy of $\max(n(1 - \beta)\lambda_n g(\dot u))$ for different slopes of "
                r"ramp of $\tau_n$.",
        data=fig20_data, draw=fig20, verdict=fig20_verdict,
        parameters=_COMMON + r" Chosen: $\omega_o$ = 1; slopes -0.3 to 0.4 by 0.05 and 0.45, "
        "0.5 (quick: -0.2, 0, 0.1, 0.2, 0.3); ramps as in Figure 19 (decreasing ones from "
        r"2.4 $\tau_{no}$, stopped before the delay falls below $\tau_{no}/4$); the plotted value "
        "is the last plateau of about 8 cycles on the ramp (settled when the last two differ by "
        r"< 1e-4 in $\lambda_n g$).",
        docs="antiresonance"),
]
