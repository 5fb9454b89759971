"""Convergence study of the integrator: observed order and the choice of the default dt.

Run from the repository root::

    python benchmarks/convergence.py

It rewrites the block between the ``convergence`` markers of ``docs/numerics.md``
and the figure ``docs/img/convergence.png``.  About a minute with numba.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np

import drillsim
from drillsim import Params, simulate

ROOT = Path(__file__).resolve().parents[1]
STICKY = (0.0, 0.0, 0.5, -3.8)

#: Cases of the panel used to choose the default step (stretched-time step h_s).
PANEL = {
    "Figure 11": Params.preset("fig11"),
    "psi = 300": Params(n=6, psi=300, beta=0.276, lam=2.3, W0=3.44, omega0=4),
    "omega0 = 8": Params(n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44, omega0=8),
    "bouncing, omega0 = 1.5": Params(n=6, psi=63.1, beta=0.3, lam=2.0, W0=4.6, omega0=1.5),
    "n = 3": Params(n=3, psi=100, beta=0.5, lam=3, W0=5, omega0=3),
}


def order(dts, errors):
    return float(np.polyfit(np.log(dts), np.log(errors), 1)[0])


def all_events_study():
    p = Params.preset("fig11")
    dts = np.array([8e-3, 4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4])
    ref = simulate(p, 10.0, dt=1e-5, state0=STICKY, record_every=0)
    t_ref = np.array([t for t, _ in ref.events])
    rows = []
    for dt in dts:
        r = simulate(p, 10.0, dt=dt, state0=STICKY, record_every=0)
        e_state = np.max(np.abs(np.subtract(r.final_state, ref.final_state)))
        e_events = np.max(np.abs(np.array([t for t, _ in r.events]) - t_ref))
        e_std = abs(r.summary()["std_dphi"] - ref.summary()["std_dphi"])
        rows.append((dt, e_state, e_events, e_std))
    kinds = sorted({k for _, k in ref.events})
    return dts, np.array(rows), kinds


def fig11_study():
    p = Params.preset("fig11")
    dts = np.array([1.6e-2, 8e-3, 4e-3, 2e-3, 1e-3, 5e-4])
    ref = simulate(p, 100.0, dt=1e-5 * 4, record_every=0).summary()["std_dphi"]
    errs = [abs(simulate(p, 100.0, dt=dt, record_every=0).summary()["std_dphi"] - ref) / ref
            for dt in dts]
    default = abs(simulate(p, 100.0, record_every=0).summary()["std_dphi"] - ref) / ref
    return dts, np.array(errs), ref, default


def bounce_study():
    p = Params.preset("fig11_bouncing")
    dts = np.array([8e-3, 4e-3, 2e-3, 1e-3, 5e-4])
    ref = simulate(p, 20.0, dt=1e-5, record_every=0).t_bounce
    errs = [abs(simulate(p, 20.0, dt=dt, record_every=0).t_bounce - ref) for dt in dts]
    return dts, np.array(errs), ref


def panel_study():
    steps = [0.02, 0.04, 0.05, 0.08, 0.16]
    table = {}
    for name, p in PANEL.items():
        ref = simulate(p, 100.0, dt=4e-4 / p.sqrt_npsi, record_every=0).summary()["std_dphi"]
        table[name] = [abs(simulate(p, 100.0, dt=h / p.sqrt_npsi, record_every=0)
                           .summary()["std_dphi"] - ref) / ref for h in steps]
    return steps, table


def main():
    dts, rows, kinds = all_events_study()
    f_dts, f_errs, f_ref, f_default = fig11_study()
    b_dts, b_errs, b_ref = bounce_study()
    steps, panel = panel_study()
    p = Params.preset("fig11")

    lines = [
        "<!-- BEGIN convergence (written by benchmarks/convergence.py) -->",
        f"Measured with drillsim {drillsim.__version__}, numba "
        f"{'on' if drillsim.NUMBA_ENABLED else 'off'}.",
        "",
        "**Every kind of event.** Figure 11's parameters from the state "
        f"(u, u', phi, phi') = {STICKY}, 10 time units; events: {', '.join(kinds)}. "
        "Reference: dt = 1e-5.",
        "",
        "| dt | final state error | event time error | std_dphi error |",
        "| --- | --- | --- | --- |",
    ]
    lines += [f"| {dt:.2e} | {a:.2e} | {b:.2e} | {c:.2e} |" for dt, a, b, c in rows]
    ok = slice(1, None)
    lines += [
        "",
        f"Observed order (least-squares slope, dt <= 4e-3): final state "
        f"{order(dts[ok], rows[ok, 1]):.2f}, event times {order(dts[ok], rows[ok, 2]):.2f}.",
        "",
        f"**std_dphi on Figure 11** (100 time units, reference {f_ref:.12f} at dt = 4e-5):",
        "",
        "| dt | dt sqrt(n psi) | relative error |",
        "| --- | --- | --- |",
    ]
    lines += [f"| {dt:.2e} | {dt * p.sqrt_npsi:.3f} | {e:.2e} |" for dt, e in zip(f_dts, f_errs)]
    lines += [
        "",
        f"Observed order {order(f_dts, f_errs):.2f}. The default dt = "
        f"{drillsim.default_dt(p):.4g} (h_s = {drillsim.model.STRETCHED_STEP}) gives a relative "
        f"error of {f_default:.1e}.",
        "",
        f"**Bouncing time** (lam = 1.5; reference t_bounce = {b_ref:.12f}):",
        "",
        "| dt | error in t_bounce |",
        "| --- | --- |",
    ]
    lines += [f"| {dt:.2e} | {e:.2e} |" for dt, e in zip(b_dts, b_errs)]
    lines += [
        "",
        f"Observed order {order(b_dts, b_errs):.2f}.",
        "",
        "**Choice of the default step.** Relative error of std_dphi over 100 time units "
        "against the stretched step h_s = dt sqrt(n psi):",
        "",
        "| case | " + " | ".join(f"h_s = {h}" for h in steps) + " |",
        "| --- |" + " --- |" * len(steps),
    ]
    lines += [f"| {name} | " + " | ".join(f"{e:.1e}" for e in errs) + " |"
              for name, errs in panel.items()]
    worst = [max(panel[name][i] for name in panel) for i in range(len(steps))]
    lines += [
        "| worst | " + " | ".join(f"{e:.1e}" for e in worst) + " |",
        "",
        "<!-- END convergence -->",
    ]
    block = "\n".join(lines)
    doc = ROOT / "docs" / "numerics.md"
    text = doc.read_text()
    text = re.sub(r"<!-- BEGIN convergence.*?<!-- END convergence -->", lambda m: block, text,
                  flags=re.S)
    doc.write_text(text)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.2), layout="constrained")
    ax.loglog(dts, rows[:, 1], "o-", label="final state (all events)")
    ax.loglog(dts, rows[:, 2], "s-", label="event times (all events)")
    ax.loglog(f_dts, f_errs, "^-", label="std_dphi, Figure 11 (relative)")
    ax.loglog(b_dts, b_errs, "v-", label="bouncing time")
    ref_line = rows[2, 1] * (dts / dts[2]) ** 4
    ax.loglog(dts, ref_line, "k:", lw=1, label="slope 4")
    ax.axvline(drillsim.default_dt(p), color="0.5", lw=0.8, ls="--", label="default dt (Fig. 11)")
    ax.set_xlabel("dt")
    ax.set_ylabel("error")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.savefig(ROOT / "docs" / "img" / "convergence.png", dpi=120)
    print(block)
    return 0


if __name__ == "__main__":
    sys.exit(main())
