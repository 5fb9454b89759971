"""Shooting against the approximation of section 4.2, over Figure 5's ranges.

Run from the repository root::

    python benchmarks/axial_agreement.py            # about two minutes
    python benchmarks/axial_agreement.py --quick    # coarse grids, a smoke test
    python benchmarks/axial_agreement.py --no-write # print instead of writing

It computes Figure 5's data (:func:`drillsim.figures.axial.fig5_data`, the same
data the figure draws) and, with it, rewrites these blocks of ``docs/axial.md``
(each between its ``<!-- BEGIN name -->`` / ``<!-- END name -->`` markers):

* ``axial-agreement``: the relative difference approx / shooting - 1 of the
  period, the max friction and the mean friction, min / median / max per sweep;
* ``axial-law``: the constants of the exact cycle once it has a stick phase
  (slip and sliding durations, stick friction and friction area per unit
  amplitude), the closed-form law they give and its check on the sweep;
* ``axial-convergence``: the shooting's error against ``nodes`` and ``ds``;
* ``axial-long-runs``: shooting against long simulations of the same parameters;
* ``axial-bouncing``: where cycles stop existing, against the paper's bound
  ``vb0 tb_n0 = lam_n`` (4.19).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

from drillsim.axial import (NoLimitCycle, approx_limit_cycle, equilibrium_speed,  # noqa: E402
                            limit_cycle, simulate_fast)
from drillsim.figures import axial as F  # noqa: E402

DOC = os.path.join(R.REPO, "docs", "axial.md")
COMMAND = "python benchmarks/axial_agreement.py"
PI = math.pi


def pct(x):
    return f"{100 * x:+.2f}%"


# ----------------------------------------------------------------------------- agreement

def agreement_block(data):
    table = F.agreement(data)
    off = F.period_offset(data)
    names = {"tb_n": "tb_n", "vb0": "vb0", "tb_n0": "tb_n0"}
    lines = [
        "Relative difference `approx / shooting - 1`, over the points of Figure 5 where both "
        "exist (the approximation needs `tb_n >= pi`). Fixed values: "
        + "; ".join(f"`{names[k]}` sweep: " + ", ".join(f"{a} = {b:g}" for a, b in
                                                     data[f"{k}_fixed"].items())
                    for k in F.SWEEPS)
        + f"; `lam_n = {data['lam_n']:g}` throughout.",
        "",
        "| sweep | range (points) | period: min / median / max | max friction: min / median / max "
        "| mean friction: min / median / max |",
        "| --- | --- | --- | --- | --- |",
    ]
    for key in F.SWEEPS:
        rows = [table[key, q] for q in ("period", "max", "mean")]
        lo, hi = rows[0]["range"]
        cells = [" / ".join(pct(r[s]) for s in ("min", "median", "max")) for r in rows]
        lines.append(f"| `{key}` | [{lo:.4g}, {hi:.4g}] ({rows[0]['n']}) | " + " | ".join(cells)
                     + " |")
    worst = {q: max(max(abs(table[k, q]["min"]), abs(table[k, q]["max"])) for k in F.SWEEPS)
             for q in ("period", "max", "mean")}
    status = {k: np.asarray(data[f"{k}_status"]) for k in F.SWEEPS}
    residual = max(float(np.nanmax(data[f"{k}_residual"])) for k in F.SWEEPS)
    multiplier = max(float(np.nanmax(data[f"{k}_multiplier"])) for k in F.SWEEPS)
    lines += [
        "",
        f"Worst case over the three sweeps: period {100 * worst['period']:.1f}%, max friction "
        f"{100 * worst['max']:.1f}%, mean friction {100 * worst['mean']:.1f}%. "
        f"Shooting found a cycle at {sum(int(np.sum(s == 'cycle')) for s in status.values())} of "
        f"{sum(s.size for s in status.values())} points (residual <= {residual:.1e}, largest "
        f"Floquet multiplier modulus {multiplier:.3f}).",
        "",
        f"Period: the shooting period is `tb_n + {off['median']:.10f}` at every delay of the "
        f"sweep that has a stick phase ({off['n']} points, `tb_n` from {off['from_tb_n']:.4g}; "
        f"spread {off['spread']:.1e}); the approximation's is `tb_n + pi = tb_n + "
        f"{PI:.10f}`, so its relative error is `{PI - off['median']:.4f} / (tb_n + "
        f"{off['median']:.4f})`, which falls below 5% only for `tb_n > "
        f"{(PI - off['median']) / 0.05 - off['median']:.1f}`.",
    ]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- the exact law

def law_block(data):
    c = limit_cycle(**F.CASE)
    C1 = F.CASE["vb0"] * F.CASE["tb_n0"]
    S, offset, m = c.slip, c.period - c.tb_n, c.max_friction / C1
    a0 = (c.mean_friction * c.period - c.max_friction * (c.tb_n - S)) / C1
    tb = np.asarray(data["tb_n_values"], dtype=float)
    stick = np.asarray(data["tb_n_stick"], dtype=float) > 1e-9
    C1s = F.SWEEPS["tb_n"]["fixed"]["vb0"] * F.SWEEPS["tb_n"]["fixed"]["tb_n0"]
    law = C1s * (a0 + m * (tb - S)) / (tb + offset)
    dev_mean = float(np.max(np.abs(law[stick] - np.asarray(data["tb_n_mean"])[stick])))
    dev_max = float(np.max(np.abs(np.asarray(data["tb_n_max"])[stick] - m * C1s)))
    # scaling: on the vb0 and tb_n0 sweeps everything is proportional to C1 = vb0 tb_n0
    ratios = []
    for key in ("vb0", "tb_n0"):
        v = np.asarray(data[f"{key}_values"], dtype=float)
        fixed = data[f"{key}_fixed"]
        amp = v * (fixed["tb_n0"] if key == "vb0" else fixed["vb0"])
        ratios.append(np.asarray(data[f"{key}_max"]) / amp)
    ratios = np.concatenate(ratios)
    far = []
    for t in (20.0, 30.0, 40.0):
        cf = limit_cycle(t, F.CASE["vb0"], F.CASE["tb_n0"], F.CASE["lam_n"])
        a = approx_limit_cycle(t, F.CASE["vb0"], F.CASE["tb_n0"], F.CASE["lam_n"])
        far.append((t, cf.mean_friction, C1 * (a0 + m * (t - S)) / (t + offset),
                    a.mean_friction / cf.mean_friction - 1))
    # where the mean's relative difference reaches 5 % (the closed forms, tb_n >= S)
    grid = np.linspace(S, 200.0, 200001)
    rel = ((grid - PI + 1) / (grid + PI)) / ((a0 + m * (grid - S)) / (grid + offset)) - 1
    beyond = grid[np.abs(rel) > 0.05]
    lines = [
        "Once the delay exceeds the slip duration, the delayed velocity during a slip phase is "
        "the tail of the previous slip phase, whatever `tb_n`: the cycle is the same curve, with a "
        "stick phase `tb_n - S` long inserted. By the scaling of (4.3)-(4.5) (`w1`, `w2 + vb0` "
        "and the friction are proportional to `C1 = vb0 tb_n0` while the stick friction stays "
        "below `lam_n`) it does not depend on `vb0`, `tb_n0` or `lam_n` otherwise. Measured at "
        f"the representative case (`tb_n = {c.tb_n:g}`, `C1 = {C1:.4f}`):",
        "",
        "| constant | shooting | approximation |",
        "| --- | --- | --- |",
        f"| slip duration `S` | {S:.10f} | `pi` = {PI:.10f} |",
        f"| sliding duration, `period - tb_n` | {offset:.10f} | `pi` = {PI:.10f} |",
        f"| stick friction / `C1`, `m` | {m:.10f} | 1 |",
        f"| friction area outside the stick / `C1`, `a` | {a0:.10f} | 1 |",
        "",
        "so that, for `tb_n >= S` and `m C1 <= lam_n`,",
        "",
        f"    period = tb_n + {offset:.6f},   max lam_n gb = {m:.6f} vb0 tb_n0,",
        f"    mean lam_n gb = vb0 tb_n0 ({a0:.6f} + {m:.6f} (tb_n - {S:.6f})) / (tb_n + "
        f"{offset:.6f}),",
        "",
        "against the approximation's `tb_n + pi`, `vb0 tb_n0` and "
        "`vb0 tb_n0 (1 + (tb_n - pi)) / (tb_n + pi)` (4.18): the same form, other constants. "
        f"Checked on the `tb_n` sweep ({int(stick.sum())} points with a stick phase): mean "
        f"within {dev_mean:.1e} of the law, max within {dev_max:.1e} of `m C1`; on the `vb0` and "
        f"`tb_n0` sweeps max / C1 = {ratios.min():.10f} .. {ratios.max():.10f}. Beyond "
        "Figure 5's range the mean's agreement degrades towards `1/m - 1 = "
        f"{pct(1 / m - 1)}`:",
        "",
        "| `tb_n` | shooting mean | law | approx / shooting - 1 |",
        "| --- | --- | --- | --- |",
    ]
    lines += [f"| {t:g} | {ms:.8f} | {lw:.8f} | {pct(r)} |" for t, ms, lw, r in far]
    inside = grid <= beyond.min()
    k = int(np.argmin(rel[inside]))
    lines += ["", f"By the two closed forms the mean's difference exceeds 5% for `tb_n > "
                  f"{beyond.min():.2f}`; from `S` to there it goes from {pct(rel[0])} through its "
                  f"minimum {pct(rel[inside][k])} (at `tb_n = {grid[inside][k]:.2f}`) and zero "
                  f"(at `tb_n = {grid[inside][k:][np.argmin(np.abs(rel[inside][k:]))]:.2f}`) "
                  "up to +5%."]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- convergence

def slope(x, err):
    """Least-squares slope of log(err) against log(x)."""
    return float(np.polyfit(np.log(x), np.log(err), 1)[0])


def convergence_block(quick):
    case = F.CASE
    ref = limit_cycle(**case, nodes=128)
    nodes = (6, 12, 24, 48) if quick else (6, 8, 12, 16, 24, 32, 48, 64)
    rows = []
    for m in nodes:
        t0 = time.perf_counter()
        c = limit_cycle(**case, nodes=m)
        rows.append((m, abs(c.period - ref.period), abs(c.max_friction - ref.max_friction),
                     abs(c.mean_friction - ref.mean_friction), c.iterations, c.residual,
                     time.perf_counter() - t0))
    rows = np.array(rows)
    steps = (0.08, 0.04, 0.02, 0.01)
    ds_ref = limit_cycle(**case, ds=0.005)
    ds_rows = []
    for ds in steps:
        c = limit_cycle(**case, ds=ds)
        ds_rows.append((ds, abs(c.period - ds_ref.period), abs(c.mean_friction - ds_ref.mean_friction)))
    ds_rows = np.array(ds_rows)
    lines = [
        f"At the representative case; reference `nodes = 128` (period {ref.period:.12f}), "
        "`ds = 0.02`:",
        "",
        "| nodes | period error | max friction error | mean friction error | Newton iterations "
        "| residual | time (s) |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    lines += [f"| {int(m)} | {ep:.2e} | {ex:.2e} | {em:.2e} | {int(it)} | {r:.1e} | {s:.2f} |"
              for m, ep, ex, em, it, r, s in rows]
    lines += [
        "",
        f"Observed order in `nodes` (minus the least-squares slope of log error against "
        f"log nodes): period {-slope(rows[:, 0], rows[:, 1]):.2f}, "
        f"max friction {-slope(rows[:, 0], rows[:, 2]):.2f}, mean friction "
        f"{-slope(rows[:, 0], rows[:, 3]):.2f}. The default `nodes = 48` is within "
        f"{rows[rows[:, 0] == 48, 1][0]:.1e} of the reference in the period.",
        "",
        f"Step of the core, at `nodes = 48`; reference `ds = 0.005` (period "
        f"{ds_ref.period:.12f}):",
        "",
        "| ds | period error | mean friction error |",
        "| --- | --- | --- |",
    ]
    lines += [f"| {ds:g} | {ep:.2e} | {em:.2e} |" for ds, ep, em in ds_rows]
    # a cycle that leaves the rock inside its slip phase: w2' jumps there (a kink in w2)
    r = 1.4
    kink = dict(tb_n=3.0, vb0=r * F.LAM_N / 6.8, tb_n0=6.8, lam_n=F.LAM_N)
    kink_ref = limit_cycle(**kink, nodes=192)
    kink_rows = [(m, abs(limit_cycle(**kink, nodes=m).period - kink_ref.period))
                 for m in (24, 48, 96)]
    lines += ["", f"Observed order in `ds`: period {slope(ds_rows[:, 0], ds_rows[:, 1]):.2f}, "
                  f"mean friction {slope(ds_rows[:, 0], ds_rows[:, 2]):.2f} "
                  "(the RK4 core's order); the default `ds = 0.02` contributes "
                  f"{ds_rows[ds_rows[:, 0] == 0.02, 1][0]:.1e}, below the `nodes` error.",
              "",
              f"A cycle that loses contact inside its slip phase (`tb_n = 3`, `r = vb0 tb_n0 / "
              f"lam_n = {r}`, see the bouncing section: `w2` dips below `-vb0`, so `w2'` jumps "
              "by `lam_n` twice inside the slip) is not smooth between the nodes: period error "
              "against `nodes = 192` "
              + ", ".join(f"{e:.1e} (`nodes = {m}`)" for m, e in kink_rows)
              + ", about 100 times the smooth case's, with irregular ratios ("
              + ", ".join(f"{a / b:.1f}" for (_, a), (_, b) in zip(kink_rows, kink_rows[1:]))
              + f") around a least-squares order of "
              f"{-slope([m for m, _ in kink_rows], [e for _, e in kink_rows]):.1f}."]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- long runs

LONG_CASES = (
    ("representative (Figs. 3, 4)", 6.8, 0.063, 6.8),
    ("no stick phase", 3.0, 0.063, 6.8),
    ("tb_n0 sweep's tb_n", 10.18, 0.043, 5.8),
    ("end of the tb_n sweep", 16.0, 0.063, 6.8),
)


def long_run(tb_n, vb0, tb_n0, periods=60, tail=5):
    """Period and mean friction of a long simulation from a start unrelated to the shooting."""
    kw = dict(ds=0.02, w2_0=equilibrium_speed(tb_n, vb0, tb_n0) + 0.5 * vb0, record_every=0)
    s_end = periods * (tb_n + 2.1)
    run = simulate_fast(tb_n, vb0, tb_n0, F.LAM_N, s_end, **kw)
    slips = np.array([t for t, k in run.events if k == "slip_down"])
    a = simulate_fast(tb_n, vb0, tb_n0, F.LAM_N, slips[-1], **kw)
    b = simulate_fast(tb_n, vb0, tb_n0, F.LAM_N, slips[-1 - tail], **kw)
    mean = (a.mean_friction() * slips[-1] - b.mean_friction() * slips[-1 - tail]) / (
        slips[-1] - slips[-1 - tail])
    return float(np.diff(slips)[-1]), float(mean), s_end


def long_runs_block():
    lines = [
        "Each case simulated by `simulate_fast` (`ds = 0.02`) for about 60 periods from "
        "`w2(0) = w2_eq + vb0/2` (not the shooting's start); period = the last interval between "
        "slip starts, mean = the core's integral of `lam_n gb` over the last 5 periods:",
        "",
        "| case | `tb_n, vb0, tb_n0` | shooting period | long run - shooting | same, "
        "`nodes = 128` | shooting mean | long run - shooting | same, `nodes = 128` |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, tb_n, vb0, tb_n0 in LONG_CASES:
        c = limit_cycle(tb_n, vb0, tb_n0, F.LAM_N)
        fine = limit_cycle(tb_n, vb0, tb_n0, F.LAM_N, nodes=128)
        period, mean, _ = long_run(tb_n, vb0, tb_n0)
        lines.append(f"| {name} | {tb_n:g}, {vb0:g}, {tb_n0:g} | {c.period:.10f} | "
                     f"{period - c.period:+.1e} | {period - fine.period:+.1e} | "
                     f"{c.mean_friction:.10f} | {mean - c.mean_friction:+.1e} | "
                     f"{mean - fine.mean_friction:+.1e} |")
    lines += ["", "With the default `nodes = 48` the differences are the section's own "
                  "discretisation error (the convergence table above); with `nodes = 128` they "
                  "fall to the level of the event location and of the core's step."]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- bouncing

def exists(tb_n, ratio, tb_n0=6.8, lam_n=F.LAM_N):
    """Whether the fast system has a stick-slip cycle at ``vb0 tb_n0 = ratio lam_n``.

    Returns ``(answer, cycle)``: the cycle when shooting found one; when Newton failed,
    a long simulation decides (no bouncing in 1500 time units) and ``cycle`` is None.
    """
    vb0 = ratio * lam_n / tb_n0
    try:
        return True, limit_cycle(tb_n, vb0, tb_n0, lam_n)
    except NoLimitCycle:
        return False, None
    except RuntimeError:
        run = simulate_fast(tb_n, vb0, tb_n0, lam_n, 1500.0, ds=0.02, record_every=0)
        return not run.bounced, None


def bouncing_block(quick):
    delays = (3.0, 3.5, 6.8) if quick else (3.0, 3.25, 3.5, 4.0, 4.5, 5.0, 6.8, 10.18)
    steps = 8 if quick else 13
    lines = [
        f"`lam_n = {F.LAM_N}`, `tb_n0 = 6.8`, `vb0` varied; `r = vb0 tb_n0 / lam_n` (the paper "
        "predicts cycles for `r < 1`, (4.19)-(4.20)). `r_touch = lam_n / max friction` is where "
        "the stick friction of the cycle would reach `lam_n` (from a cycle at `r = 0.5`); "
        f"`r_exist` is the largest `r` with a cycle, bisected on [1, 2] in {steps} steps (a "
        "cycle exists: `limit_cycle` returns one; where Newton fails, a simulation of 1500 time "
        "units that does not bounce), checked by simulations of 1500 time units from the "
        "default start at both ends of the bracket:",
        "",
        "| `tb_n` | stick phase at `r = 0.5` | `r_touch` | `r_exist` | long runs at the two ends "
        "| largest `r` with a shooting cycle: min `w2 + vb0` |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    notes, sharp, loose = [], [], []
    for tb_n in delays:
        small = limit_cycle(tb_n, 0.5 * F.LAM_N / 6.8, 6.8, F.LAM_N)
        touch = 0.5 * F.LAM_N / small.max_friction
        lo, hi, last, failed = 1.0, 2.0, (None, None), 0
        for _ in range(steps):
            mid = 0.5 * (lo + hi)
            ok, cycle = exists(tb_n, mid)
            if ok:
                lo = mid
                if cycle is not None:
                    last = (mid, cycle)
                else:
                    failed += 1
            else:
                hi = mid
        ends = []
        for r in (lo, hi):
            run = simulate_fast(tb_n, r * F.LAM_N / 6.8, 6.8, F.LAM_N, 1500.0, ds=0.02,
                                record_every=0)
            ends.append(f"bounced at {run.run.t_bounce:.0f}" if run.bounced else "no bouncing")
        r_last, cycle = last
        below = "-" if cycle is None else (
            f"{np.min(cycle.w2 + cycle.vb0):.1e} at `r = {r_last:.5f}`")
        if failed:
            notes.append(f"at `tb_n = {tb_n:g}` Newton failed at {failed} bisection point(s) "
                         "near the edge, decided by the long simulation")
        lines.append(f"| {tb_n:g} | {small.stick:.4f} | {touch:.5f} | {lo:.5f} .. {hi:.5f} | "
                     f"{' / '.join(ends)} | {below} |")
        (sharp if lo <= touch <= hi else loose).append((tb_n, lo))
    if notes:
        lines += ["", "(" + "; ".join(notes) + ".)"]
    m_inv = F.CASE["vb0"] * F.CASE["tb_n0"] / limit_cycle(**F.CASE).max_friction
    if sharp:
        lines += ["", "At `tb_n` = " + ", ".join(f"{d:g}" for d, _ in sharp) + " the bracket "
                  "contains `r_touch`: the cycle exists exactly while its stick friction "
                  f"`m C1` stays below `lam_n`, up to `r = 1/m = {m_inv:.5f}`, "
                  f"{100 * (m_inv - 1):.1f}% above the paper's bound (in the original "
                  f"parameters `W0/lam < {1 + m_inv:.4f}` instead of (4.20)'s 2), and no "
                  "cycle leaves the rock."]
    if loose:
        lines += ["", "At `tb_n` = " + ", ".join(f"{d:g}" for d, _ in loose) + " cycles whose "
                  "friction saturates at `lam_n` and that leave the rock briefly (`w2 < -vb0`, "
                  "the paper's \"slightly greater than lam_n\" case) exist above `r_touch`, up "
                  "to `r` = " + ", ".join(f"{r:.4f}" for _, r in loose) + " respectively."]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="coarse grids (a smoke test)")
    parser.add_argument("--no-write", action="store_true", help="print the blocks only")
    args = parser.parse_args(argv)

    t0 = time.perf_counter()
    limit_cycle(**F.CASE)                       # compile outside the timings
    data = F.fig5_data(quick=args.quick)
    blocks = {
        "axial-agreement": agreement_block(data),
        "axial-law": law_block(data),
        "axial-convergence": convergence_block(args.quick),
        "axial-long-runs": long_runs_block(),
        "axial-bouncing": bouncing_block(args.quick),
    }
    info = R.machine_info()
    command = COMMAND + (" --quick" if args.quick else "")
    stamp = (f"_Written by `{command}` on {info['date']} in {time.perf_counter() - t0:.0f} s"
             + (" (quick grids: not the published table)" if args.quick else "") + "._")
    for name, body in blocks.items():
        body = body + "\n\n" + stamp
        if args.no_write:
            print(f"<!-- {name} -->\n{body}\n")
        else:
            R.replace_section(name, body, None, path=DOC)
    if not args.no_write:
        print(f"wrote {len(blocks)} blocks into {DOC}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
