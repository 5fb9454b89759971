"""Figures 16-20 of the paper: antiresonance and the experiments with an imposed rotation
or delay (section 6.1).

Each figure is a pair ``figN_data(quick=False) -> dict`` (numbers only, flat: arrays and
plain numbers or strings, so that :func:`drillsim.gallery.save_data` stores it) and
``figN(data=None, quick=False) -> Figure``; a verdict function measures the data against
the paper's description.  The experiments are :mod:`drillsim.antiresonance`.

Parameters (the captions give n = 6, psi = 63.1, beta = 0.276, omega0 = 1, W0 - lam = 3.44
for Figure 16 and nothing else for Figures 17-20; drillsim chooses the rest):

* ``lam = 4`` (so ``W0 = 7.44``, ``W0/lam = 1.86 < 2``: no bouncing (4.20)) for every
  figure.  While the bit never lifts off, the stick friction ``lam g = n Delta`` does not
  involve ``lam``: any ``lam`` with ``W0/lam < 2`` gives the same trajectories.
* Figure 17: the imposed bit speed ``omega0 + (omega0/2) sin(tau)`` (amplitude ``omega0/2``
  about the bias ``omega0``, MODEL.md's reading of the caption's "bias of omega0/2"), at
  the torsional natural frequency 1, from the nominal state, at omega0 = 1 and 3.
* Figure 18: shooting at the frozen delays of ``phi'`` in ``[-omega0/2, omega0/2]`` (the
  speeds Figure 17 sweeps), omega0 = 1 and 3.
* Figures 19-20: omega0 = 1; the delay is ``tau_n0`` for 16 axial cycles (the
  constant-delay cycle settles), then a ramp; Figure 19's slope is 0.2, Figure 20's
  slopes run from -0.3 to 0.5 (decreasing ramps start from ``2.4 tau_n0``).
"""

from __future__ import annotations

import math

import numpy as np

from .. import antiresonance as A
from .. import torsional
from . import GalleryEntry

__all__ = ["fig16_data", "fig16", "fig17_data", "fig17", "fig18_data", "fig18",
           "fig19_data", "fig19", "fig20_data", "fig20", "GALLERY", "SETTLED"]

PI = math.pi
P16 = A.FIG16
K16 = P16.n * (1.0 - P16.beta)          # n (1 - beta): lam_n g -> its torque share
OMEGAS = (1.0, 3.0)
RAMP_SLOPE = 0.2

#: A ramp's plateaus count as settled when the last two differ by less than this
#: (in ``lam_n g``; the plateaus are about 0.5).
SETTLED = 1e-4


def _new_figure(figsize):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def _tag(omega0):
    return f"o{omega0:g}"


def _decimate(x, every):
    return np.ascontiguousarray(np.asarray(x)[::every])


# ----------------------------------------------------------------------------- Figure 16

def fig16_data(quick=False):
    """The full model at omega0 = 1 from the default state, against the reduced model (5.7);
    and where antiresonance occurs against omega0."""
    t_end = 200.0 if quick else 400.0
    p = P16
    free = A.free_run_regime(p, t_end, last=0.25)
    r = free["run"]
    slow = A.slow_part(r.t, r.dphi, free["axial_period"], r.dt)
    # envelope of the slow part in windows of 4 torsional periods
    ref = np.nanmean(slow[r.t >= 0.75 * t_end])
    edges = np.arange(0.0, t_end + 1e-9, 8 * PI)
    env_t, env = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (r.t >= a) & (r.t < b) & np.isfinite(slow)
        if m.any():
            env_t.append(0.5 * (a + b))
            env.append(float(np.max(np.abs(slow[m] - ref))))
    env_t, env = np.array(env_t), np.array(env)
    decaying = (env < 0.1) & (env > 1e-3)
    rate = float(np.polyfit(env_t[decaying], np.log(env[decaying]), 1)[0]) \
        if decaying.sum() >= 2 else math.nan
    red = torsional.simulate(p, t_end)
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


def fig16(data=None, quick=False):
    """Figure 16: ``phi'`` of the full model (antiresonance) and of the reduced model."""
    data = fig16_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = _new_figure((12, 7.8))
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
    ax.set_title(f"n = 6, psi = 63.1, beta = 0.276, omega0 = {data['omega0']:g}, "
                 f"W0 = {data['W0']:g}, lam = {data['lam']:g} (W0 - lam = 3.44); default start "
                 r"$\dot\varphi(0) = 10^{-3}\omega_0$", fontsize=9)
    axes = bottom.subplots(1, 4)
    ax = axes[0]
    ax.semilogy(d["env_t"], d["env"], "o-", ms=3, color="tab:blue")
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
    twin.set_ylabel(r"$n(1-\beta)\lambda_n g$", color="tab:red")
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
    ax.set_xlabel(r"$\omega_0$")
    ax.set_ylabel(r"torsional-frequency amplitude / $\omega_0$")
    ax.set_title("where: squares = torsional stick", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    fig.suptitle("Figure 16: antiresonance -- the torsional vibrations die out while the "
                 "axial stick-slip goes on", fontsize=10)
    return fig


def _scan_text(data):
    om = np.asarray(data["scan_omega0"])
    parts = []
    for start in ("default", "equilibrium"):
        reg = list(data[f"scan_{start}_regime"])
        anti = [f"{o:g}" for o, r in zip(om, reg) if r == "antiresonance"]
        stick = [f"{o:g}" for o, r in zip(om, reg) if r == "torsional stick-slip"]
        osc = [f"{o:g}" for o, r in zip(om, reg) if r == "torsional oscillation"]
        parts.append(f"from the {start} start, antiresonance at omega0 = "
                     f"{', '.join(anti) or 'none'}; torsional stick-slip at "
                     f"{', '.join(stick) or 'none'}; a torsional oscillation without stick at "
                     f"{', '.join(osc) or 'none'}")
    return "; ".join(parts)


def _scan_conclusion(data):
    om = np.asarray(data["scan_omega0"])
    default = np.asarray(data["scan_default_regime"])
    other = np.asarray(data["scan_equilibrium_regime"])
    anti = om[(default == "antiresonance") | (other == "antiresonance")]
    if not anti.size:
        return " No antiresonance in the scan."
    text = (f" Antiresonance is found between omega0 = {anti.min():g} and {anti.max():g}")
    slower = om[(om < anti.min()) & (default == "torsional stick-slip")
                & (other == "torsional stick-slip")]
    if slower.size:
        text += (f"; below it (omega0 <= {slower.max():g}) the full model is back in torsional "
                 "stick-slip, so antiresonance is a window of low speeds, not every low speed")
    both = om[(default != other) & ((default == "antiresonance") | (other == "antiresonance"))]
    if both.size:
        text += ("; it coexists with torsional stick-slip (depending on the start) at omega0 = "
                 + ", ".join(f"{o:g}" for o in both))
    return text + "."


def _verdict16(data):
    ok = (data["status"] == "finished" and data["slip_up"] == 0
          and data["regime"] == "antiresonance"
          and data["late_max_abs_dphi"] < 0.5 * data["omega0"]
          and data["late_axial_stick"] > 0.3 and data["decay_rate"] < 0
          and data["red_growth_rate"] > 0 and data["red_late_torsional_stick"] > 0)
    text = (
        f"Full model at omega0 = {data['omega0']:g} from the default start: torsional stick-slip "
        f"first (torsional sticks from tau = {data['first_torsional_stick']:.1f} to "
        f"{data['last_torsional_stick']:.1f}), then the torsional-frequency part of phi' "
        f"decays like exp({data['decay_rate']:.3f} tau) to {data['late_slow_amplitude']:.1e}; "
        f"over the last quarter of the run (tau up to {data['t_end']:g}) there is no torsional "
        f"stick, max |phi'| = {data['late_max_abs_dphi']:.3f} "
        f"({100 * data['late_max_abs_dphi'] / data['omega0']:.0f}% of omega0), and this ripple "
        f"has the period {data['dominant_period']:.4f} of the axial stick-slip cycle "
        f"({data['axial_period']:.5f}), not the torsional 2 pi: the bit's speed is phase-locked "
        f"to the axial cycle, which keeps its stick phases "
        f"({100 * data['late_axial_stick']:.0f}% of the time, mean lam_n g = "
        f"{data['late_mean_friction']:.4f}); no lift-off, no bouncing. The reduced model (5.7) "
        f"at the same parameters is unstable (damping {data['red_damping']:.4f}, growth rate "
        f"{data['red_growth_rate']:.4f}) and ends in stick-slip (max |phi'| "
        f"{data['red_late_max_abs_dphi']:.2f}, torsional stick "
        f"{100 * data['red_late_torsional_stick']:.0f}% of the time): the antiresonance is not "
        f"predicted by the two-time-scales approach, as the paper says. The torsional "
        f"equilibrium reached is phi = {data['late_mean_phi']:.3f}, not (5.10)'s "
        f"{data['red_equilibrium_phi']:.3f}: the mean friction {data['late_mean_friction']:.4f} "
        f"is below both the law's lam_n G_a(omega0) = {data['law_friction']:.4f} and the "
        f"frozen-delay cycle's {data['frozen_friction']:.4f}. Against omega0 (same parameters otherwise): "
        + _scan_text(data) + "." + _scan_conclusion(data))
    return ("reproduced" if ok else "differs"), text


# ----------------------------------------------------------------------------- Figure 17

def _harmonic(omega0, periods):
    return A.harmonic_run(A.fig16_params(omega0), periods=periods, transient=2)


def fig17_data(quick=False):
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


def fig17(data=None, quick=False):
    """Figure 17: ``v0 (tau_n - tau_n0)`` and ``n (1 - beta) lam_n g`` under a harmonic speed."""
    data = fig17_data(quick) if data is None else data
    fig = _new_figure((12, 7.5))
    axes = fig.subplots(3, 2, sharex="col")
    for col, omega0 in enumerate(OMEGAS):
        tag = _tag(omega0)
        t = np.asarray(data[f"{tag}_t"])
        ax = axes[0, col]
        ax.plot(t, data[f"{tag}_speed"], color="tab:green")
        ax.set_ylabel(r"imposed $\omega_0+\dot\varphi$")
        regime = "antiresonance" if data[f"{tag}_damping_friction"] > 0 else "stick-slip"
        ax.set_title(f"omega0 = {omega0:g} ({regime} in the full model); equivalent damping "
                     f"c = {data[f'{tag}_damping_friction']:+.3f}", fontsize=9)
        ax = axes[1, col]
        ax.plot(t, data[f"{tag}_delay_term"], color="tab:blue")
        ax.set_ylabel(r"$v_0(\tau_n-\tau_{n0})$")
        ax = axes[2, col]
        ax.plot(t, data[f"{tag}_friction"], color="k", lw=0.8)
        st = np.asarray(data[f"{tag}_stick_t"])
        sel = (st >= t[0]) & (st <= t[-1])
        ax.plot(st[sel], np.asarray(data[f"{tag}_height"])[sel], "o", color="tab:red", ms=4,
                mfc="none", label="plateaus (value at each axial stick)")
        ax.set_ylabel(r"$n(1-\beta)\lambda_n g$")
        ax.set_xlabel(r"$\tau$")
        ax.legend(fontsize=7, loc="lower left", framealpha=0.9)
        for a in axes[:, col]:
            a.grid(alpha=0.3)
    fig.suptitle(r"Figure 17: imposed bit speed $\omega_0 + (\omega_0/2)\sin\tau$; "
                 "n = 6, psi = 63.1, beta = 0.276, W0 - lam = 3.44, lam = 4", fontsize=10)
    return fig


def _verdict17(data):
    c1, c3 = data["o1_damping_friction"], data["o3_damping_friction"]
    ok = (c1 > 0 > c3 and data["o1_corr_speed"] > data["o3_corr_speed"]
          and data["o1_free_torsional_stick"] == 0 and data["o3_free_torsional_stick"] > 0)
    parts = []
    for omega0 in OMEGAS:
        tag = _tag(omega0)
        h = np.asarray(data[f"{tag}_height"])
        parts.append(
            f"omega0 = {omega0:g}: plateaus of n(1-beta) lam_n g from {h.min():.3f} to "
            f"{h.max():.3f}; correlation with the speed at the stick "
            f"{data[f'{tag}_corr_speed']:+.2f}, with its rate of change "
            f"{data[f'{tag}_corr_accel']:+.2f}, with the delay's slope over the preceding slip "
            f"{data[f'{tag}_corr_slope']:+.2f}, with the delay itself "
            f"{data[f'{tag}_corr_delay']:+.2f}; equivalent damping of the friction torque "
            f"over {data['periods']} periods c = {data[f'{tag}_damping_friction']:+.4f} "
            f"(whole torque {data[f'{tag}_damping_torque']:+.4f}; reduced model's "
            f"(1-beta) lam G_a' = {data[f'{tag}_red_damping']:+.4f}); the free full model: "
            f"torsional stick {100 * data[f'{tag}_free_torsional_stick']:.0f}% of its last "
            f"third, max |phi'| {data[f'{tag}_free_max_abs_dphi']:.2f}.")
    lag = data["o3_corr_accel"] > data["o3_corr_speed"]
    text = (" ".join(parts) + " As the paper describes: at omega0 = 1 the plateau heights "
            "are synchronised with the angular velocity (high when the bit turns fast), so the "
            "friction torque dissipates torsional energy (c > 0) -- antiresonance; at "
            "omega0 = 3 they are less so"
            + (" (they follow the acceleration more than the speed)" if lag else "")
            + " and c < 0: velocity weakening, stick-slip. The plateaus track the delay's slope "
            "during the slip phase far better than the delay's value.")
    return ("reproduced" if ok else "differs"), text


# ----------------------------------------------------------------------------- Figure 18

def fig18_data(quick=False):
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


def fig18(data=None, quick=False):
    """Figure 18: the shooting maximum against ``phi'``, with Figure 17's plateaus."""
    data = fig18_data(quick) if data is None else data
    fig = _new_figure((11, 4.6))
    axes = fig.subplots(1, 2)
    for ax, omega0 in zip(axes, OMEGAS):
        tag = _tag(omega0)
        ax.plot(data[f"{tag}_harmonic_dphi"], data[f"{tag}_harmonic_height"], ".",
                color="0.6", ms=4, label="plateaus under the harmonic speed (Figure 17)")
        ax.plot(data[f"{tag}_dphi"], data[f"{tag}_max_torque"], "o-", color="tab:blue",
                label="max over the delay-frozen limit cycle (shooting)")
        ax.axhline(data[f"{tag}_approx_torque"], color="tab:orange", ls="--",
                   label=r"approximation: $n(1-\beta)\bar v_0\bar\tau_{n0}$ (4.16)")
        ax.set_xlabel(r"$\dot\varphi$  ($\bar\tau_n = 2\pi\sqrt{n\psi}/(n(\omega_0+\dot\varphi))$)")
        ax.set_ylabel(r"max $n(1-\beta)\lambda_n g$")
        ax.set_title(f"omega0 = {omega0:g}", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower left")
    fig.suptitle("Figure 18: the maximum friction of the axial limit cycle does not depend on "
                 "the (frozen) delay", fontsize=10)
    return fig


def _verdict18(data):
    parts, ok = [], True
    for omega0 in OMEGAS:
        tag = _tag(omega0)
        mx = np.asarray(data[f"{tag}_max_torque"], dtype=float)
        good = np.isfinite(mx)
        spread = float((mx[good].max() - mx[good].min()) / mx[good].mean())
        h = np.asarray(data[f"{tag}_harmonic_height"])
        mean = np.asarray(data[f"{tag}_mean_friction"], dtype=float)
        tb = np.asarray(data[f"{tag}_tb_n"])
        ok &= bool(good.all() and spread < 1e-6)
        parts.append(
            f"omega0 = {omega0:g}: over phi' in [{-omega0 / 2:g}, {omega0 / 2:g}] (tb_n from "
            f"{tb.min():.2f} to {tb.max():.2f}) the maximum is {mx[good].mean():.6f} "
            f"(relative spread {spread:.1e}), while the mean friction lam_n <g> falls from "
            f"{mean[0]:.4f} to {mean[-1]:.4f} (velocity weakening); the approximation's "
            f"n(1-beta) vb0 tb_n0 = {data[f'{tag}_approx_torque']:.4f} is "
            f"{100 * (data[f'{tag}_approx_torque'] / mx[good].mean() - 1):+.1f}% off. Under the "
            f"harmonic speed the plateaus range over [{h.min():.3f}, {h.max():.3f}].")
    text = (" ".join(parts) + " As the paper says, the delay-frozen cycle's maximum does not "
            "depend on tau_n (it is set by vb0 tb_n0), so the variation of the plateaus in "
            "Figure 17 is not a quasi-static effect of the delay. For a constant speed "
            "phi' = 2 pi/(n tau_n) - omega0 is exact. The independence needs a delay longer "
            "than the slip phase: at tb_n = "
            + ", ".join(f"{tb:g}" for tb in data["short_tb_n"]) + " the maximum is "
            + ", ".join(f"{v:.4f}" for v in data["short_max_torque"]) + ".")
    return ("reproduced" if ok else "differs"), text


# ----------------------------------------------------------------------------- Figure 19

def fig19_data(quick=False):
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


def fig19(data=None, quick=False):
    """Figure 19: ``tau_n`` and ``n (1 - beta) lam_n g`` under an increasing delay ramp."""
    data = fig19_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = _new_figure((11, 7.5))
    axes = fig.subplots(3, 1)
    axes[0].plot(d["t"], d["tau_n"], color="tab:blue")
    axes[0].axvline(data["start"], color="0.5", ls=":", lw=0.8)
    axes[0].set_ylabel(r"$\tau_n$")
    axes[0].set_title(f"delay tau_n0 = {data['h0']:.4f} until tau = {data['start']:.2f}, then "
                      f"slope {data['slope']:g} (up to {data['tau_n_end']:.2f})", fontsize=9)
    axes[1].plot(d["t"], d["friction"], color="k", lw=0.6)
    axes[1].plot(d["stick_t"], d["height"], "o", color="tab:red", ms=3, mfc="none",
                 label="plateaus")
    axes[1].axvline(data["start"], color="0.5", ls=":", lw=0.8)
    axes[1].set_ylabel(r"$n(1-\beta)\lambda_n g$")
    axes[1].set_xlabel(r"$\tau$")
    axes[1].legend(fontsize=8, loc="lower left")
    ax = axes[2]
    k = np.arange(1, d["after"].size + 1)
    ax.plot(k, d["after"], "o-", color="tab:red", label=f"ramp from tau_n0 = {data['h0']:.3f}")
    ax.plot(np.arange(1, d["shifted_after"].size + 1), d["shifted_after"], "x--",
            color="tab:purple", label=f"same slope from {data['shifted_h0']:.3f}")
    ax.axhline(data["before"], color="k", ls=":", lw=0.8,
               label=f"constant delay: {data['before']:.4f}")
    ax.set_xlabel("plateau number after the ramp starts")
    ax.set_ylabel(r"plateau of $n(1-\beta)\lambda_n g$")
    ax.set_title(f"plateaus settle at {data['settled']:.4f} while the delay keeps growing",
                 fontsize=9)
    ax.legend(fontsize=8)
    for a in axes:
        a.grid(alpha=0.3)
    fig.suptitle("Figure 19: the delay as an increasing ramp (omega0 = 1, n = 6, psi = 63.1, "
                 "beta = 0.276, W0 - lam = 3.44, lam = 4)", fontsize=10)
    return fig


def _verdict19(data):
    drop = data["settled"] / data["before"] - 1
    ok = (data["settled"] < data["before"] and data["change"] < K16 * SETTLED
          and data["shift_difference"] < 1e-6)
    text = (f"With the delay constant at tau_n0 the plateaus of n(1-beta) lam_n g are "
            f"{data['before']:.6f} (the shooting value of Figure 18). On the ramp of slope "
            f"{data['slope']:g} they fall within a few cycles to {data['settled']:.6f} "
            f"({100 * drop:+.2f}%; the last two differ by {data['change']:.1e}) and stay there "
            f"while the delay grows from {data['h0']:.3f} to {data['tau_n_end']:.2f}; the same "
            f"ramp started from the delay {data['shifted_h0']:.3f} gives the same plateaus "
            f"(largest difference {data['shift_difference']:.1e}). The plateau depends on the "
            f"slope of tau_n during the slip phase, not on its value, as the paper says; an "
            f"increasing delay (a slowing bit) lowers the plateaus.")
    return ("reproduced" if ok else "differs"), text


# ----------------------------------------------------------------------------- Figure 20

def fig20_data(quick=False):
    """The plateau a delay ramp settles to against its slope, with Figure 17's samples."""
    if quick:
        slopes = np.array([-0.2, 0.0, 0.1, 0.2, 0.3])
    else:
        slopes = np.round(np.concatenate([np.arange(-0.3, 0.401, 0.05), [0.45, 0.5]]), 2)
    res = A.plateau_vs_slope(P16, slopes)
    out = {"slope": res["slope"], "settled": res["settled_torque"],
           "change": K16 * res["change"], "first": K16 * res["first"],
           "before": float(res["before_torque"][0]), "count": res["count"]}
    small = (np.abs(slopes) <= 0.1 + 1e-12) & (K16 * res["change"] < K16 * SETTLED)
    out["small_slope_coefficient"] = float(np.polyfit(slopes[small], out["settled"][small],
                                                      1)[0])
    for omega0 in OMEGAS:
        h = _harmonic(omega0, 4 if quick else 8)
        tag = _tag(omega0)
        m = (h.sticks.stick_t >= h.window[0]) & np.isfinite(h.sticks.slip_slope)
        out.update({f"{tag}_slip_slope": h.sticks.slip_slope[m],
                    f"{tag}_height": K16 * h.sticks.height[m],
                    f"{tag}_fit_a": h.fit_slope[0], f"{tag}_corr_slope": h.corr_slope})
    return out


def fig20(data=None, quick=False):
    """Figure 20: the settled plateau of ``n (1 - beta) lam_n g`` against the ramp's slope."""
    data = fig20_data(quick) if data is None else data
    d = {k: np.asarray(v) for k, v in data.items()}
    fig = _new_figure((11, 4.8))
    left, right = fig.subplots(1, 2)
    settled = d["change"] < K16 * SETTLED
    for ax in (left, right):
        for omega0, colour in zip(OMEGAS, ("tab:green", "tab:purple")):
            tag = _tag(omega0)
            ax.plot(d[f"{tag}_slip_slope"], d[f"{tag}_height"], ".", ms=3, color=colour,
                    alpha=0.6, label=f"harmonic speed, omega0 = {omega0:g} (Figure 17)")
        ax.plot(d["slope"][settled], d["settled"][settled], "o-", color="tab:red",
                label="delay ramp: settled plateau")
        if (~settled).any():
            ax.plot(d["slope"][~settled], d["settled"][~settled], "o", color="tab:red",
                    mfc="none", label="delay ramp: not settled (last plateau)")
        ax.axhline(data["before"], color="k", ls=":", lw=0.8, label="constant delay")
        ax.set_xlabel(r"slope of $\tau_n$ (harmonic: mean over the slip before the plateau)")
        ax.set_ylabel(r"max $n(1-\beta)\lambda_n g$ (plateau)")
        ax.grid(alpha=0.3)
    left.legend(fontsize=7, loc="lower left")
    xs, ys = d["slope"][settled], d["settled"][settled]
    right.set_xlim(xs.min() - 0.03, xs.max() + 0.03)
    right.set_ylim(min(ys.min(), data["before"]) - 0.03, max(ys.max(), data["before"]) + 0.03)
    right.set_title(f"settled range; slope at 0: {data['small_slope_coefficient']:.3f} (ramps), "
                    f"{data['o1_fit_a']:.3f} / {data['o3_fit_a']:.3f} (harmonic fits)",
                    fontsize=9)
    fig.suptitle("Figure 20: the plateau height against the slope of the delay ramp "
                 "(omega0 = 1; decreasing ramps start from 2.4 tau_n0)", fontsize=10)
    return fig


def _verdict20(data):
    slope = np.asarray(data["slope"])
    settled = np.asarray(data["settled"])
    ok_set = np.asarray(data["change"]) < K16 * SETTLED
    mono = bool(np.all(np.diff(settled[ok_set]) < 0))
    at = lambda a: float(settled[np.argmin(np.abs(slope - a))])
    ok = (mono and abs(at(0.0) - data["before"]) < 1e-6
          and settled[ok_set][0] > data["before"] > settled[ok_set][-1])
    unsettled = slope[~ok_set]
    text = (f"The settled plateau of n(1-beta) lam_n g falls monotonically with the slope of "
            f"the ramp over [{slope[ok_set].min():g}, {slope[ok_set].max():g}]: "
            + ", ".join(f"{a + 0.0:+.2f} -> {s:.4f}"
                        for a, s in zip(slope[ok_set], settled[ok_set]))
            + f" (constant delay {data['before']:.4f}). Near zero slope it changes by "
            f"{data['small_slope_coefficient']:.3f} per unit slope; regressing Figure 17's "
            f"plateaus on the delay's slope over the preceding slip gives {data['o1_fit_a']:.3f} "
            f"(omega0 = 1, correlation {data['o1_corr_slope']:+.2f}) and {data['o3_fit_a']:.3f} "
            f"(omega0 = 3, {data['o3_corr_slope']:+.2f}): the axial dynamics do act as a "
            f"sampler of the derivative of the delay. A decreasing delay (an accelerating bit) "
            f"raises the plateaus, an increasing one lowers them: friction that grows with the "
            f"speed, the direction that damps torsion.")
    if unsettled.size:
        text += (" For slopes " + ", ".join(f"{a:g}" for a in unsettled)
                 + " the plateaus do not settle: they keep falling (last value "
                 + ", ".join(f"{s:.3f}" for s in settled[~ok_set]) + ").")
    return ("reproduced" if ok else "differs"), text


# ----------------------------------------------------------------------------- gallery

_COMMON = ("n = 6, psi = 63.1, beta = 0.276 (Figure 16's caption, also used for Figures "
           "17-20, whose captions give no values); W0 - lam = 3.44 (caption); lam = 4, "
           "W0 = 7.44 chosen (W0/lam = 1.86 < 2, no bouncing; the trajectories do not depend "
           "on lam as long as the bit never lifts off).")

GALLERY = [
    GalleryEntry(
        number=16,
        caption="Antiresonance regime: Torsional vibrations are stabilized by the axial "
                "vibrations (n = 6, psi = 63.1, beta = 0.276, omega0 = 1, W0 - lam = 3.44).",
        data=fig16_data, draw=fig16, verdict=_verdict16,
        parameters=_COMMON + " omega0 = 1 (caption). Chosen: the default start (nominal "
        "state, phi'(0) = 1e-3 omega0), 400 time units (quick: 200); the reduced model (5.7) "
        "with the analytical law from the same start; a scan of omega0 from 0.5 to 1.5 "
        "(quick: 0.6, 0.9, 1, 1.3) from that start and from (5.10), 400 time units each "
        "(quick: 300), classified over the last quarter."),
    GalleryEntry(
        number=17,
        caption="Evolution of v0(tau_n - tau_n0) and n(1 - beta) lambda_n g(u') when the "
                "angular bit velocity phi' + omega0 is imposed to be harmonic and with a bias "
                "of omega0/2. On the left, the rotational speed omega0 is such that we observe "
                "numerically the antiresonance mode, while on the right, the steady state "
                "corresponding motion is stick-slip vibrations in torsion.",
        data=fig17_data, draw=fig17, verdict=_verdict17,
        parameters=_COMMON + " omega0 = 1 and 3 (text). Chosen: speed omega0 + (omega0/2) "
        "sin(tau) -- amplitude omega0/2 about the bias omega0 (the text's 'amplitude'; the "
        "caption's 'bias of omega0/2' read as in MODEL.md), frequency 1 (the torsional "
        "natural frequency), from the nominal state; measures over 12 periods (quick: 4) "
        "after 2."),
    GalleryEntry(
        number=18,
        caption="Evolution of the maximum value of n(1 - beta) lambda_n g(u') over one axial "
                "limit cycle for different values of phi' obtained with the shooting method "
                "(we use the approximation phi' ~ 2 pi/(n tau_n) - omega0).",
        data=fig18_data, draw=fig18, verdict=_verdict18,
        parameters=_COMMON + " Chosen: omega0 = 1 and 3, phi' in [-omega0/2, omega0/2] "
        "(11 points; quick: 5), frozen delay tb_n = 2 pi sqrt(n psi)/(n (omega0 + phi')), "
        "nominal vb0 and tb_n0; shooting with drillsim.axial.limit_cycle's defaults; also at the "
        "short delays tb_n = 2.5, 3, 3.5, 3.75, 4 (quick: 3, 4), where the independence "
        "ends; the plateaus of Figure 17's runs (8 periods, quick: 4) for comparison."),
    GalleryEntry(
        number=19,
        caption="Evolution of tau_n and n(1 - beta) lambda_n g(u') when the delay changes as "
                "an increasing ramp.",
        data=fig19_data, draw=fig19, verdict=_verdict19,
        parameters=_COMMON + f" Chosen: omega0 = 1; the delay is tau_n0 = {P16.tau_n0:.4f} "
        f"for 16 axial cycles (until tau = {A._cycle_time(P16, P16.tau_n0) * 16:.2f}), then "
        f"rises with slope {RAMP_SLOPE:g} for about 8 cycles; initial kick u'(0) = v0 (the "
        "nominal state is an exact equilibrium at a constant tau_n0); the same ramp from "
        "2.4 tau_n0 for comparison."),
    GalleryEntry(
        number=20,
        caption="Discrepancy of max(n(1 - beta) lambda_n g(u')) for different slopes of ramp "
                "of tau_n.",
        data=fig20_data, draw=fig20, verdict=_verdict20,
        parameters=_COMMON + " Chosen: omega0 = 1; slopes -0.3 to 0.4 by 0.05 and 0.45, 0.5 "
        "(quick: -0.2, 0, 0.1, 0.2, 0.3); ramps as in Figure 19 (decreasing ones from "
        "2.4 tau_n0, stopped before the delay falls below tau_n0/4); the plotted value is the "
        "last plateau of about 8 cycles on the ramp (settled when the last two differ by "
        "< 1e-4 in lam_n g)."),
]
