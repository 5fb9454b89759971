"""Benchmark of the sweep engine on the Figure 6 map; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_sweep.py

In one run it measures

1. the Figure 6 map (``drillsim.maps.fig06_data``: W0 and lam from 0.1 to 10,
   100 x 100 cells, 300 bit revolutions each, n = 6, beta = 0.276, omega0 = 4,
   psi = 63.1, the map step ``map_dt``) on a process pool of all usable cores:
   wall time, cells per second, integrator steps per second (the kernels' own step
   counts summed over the cells), regime counts;
2. the scaling from 1 to 2 workers on a sub-map (every 5th lam: 100 x 20 cells),
   timed with 1 and with 2 worker processes;
3. where the time goes: a sample of cells of each axial regime timed one by one in
   this process, scaled by the regime counts, and the work counters of one drilling
   cell (steps, right-hand sides, event-location sub-steps, events, breakpoints);
4. the check of the map step: a sample of cells run again at drillsim's default
   step (``default_dt``, stretched step 0.05 against the map's 0.15), comparing the
   regimes and the figures, and the time saved.

Options: ``--resolution N`` (cells per axis, default 100), ``--quick`` (a 30 x 30
smoke run with small samples; implies ``--no-write``), ``--no-write`` (print the
section instead of writing it), ``--save PATH`` (keep the map as a ``.npz``).
About 8 minutes on a 2-core machine; run it on a quiet machine (the section
records the load average at the start and at the end).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import resource
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import drillsim  # noqa: E402
from drillsim import kernel as K, maps  # noqa: E402
from drillsim.model import default_dt  # noqa: E402
from drillsim.sweep import (AXIAL_REGIMES, MAP_STRETCHED_STEP, TORSIONAL_REGIMES,  # noqa: E402
                            default_workers, map_dt, run_cell)

COMMAND = "python benchmarks/bench_sweep.py"
SECTION = "sweep"
REVOLUTIONS = 300
TRANSIENT = REVOLUTIONS / 6


def _children_cpu():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed_map(resolution, workers, lam_every=1):
    """The map on a pool of ``workers``: (result, wall time, CPU time of the workers)."""
    W0 = np.round(np.linspace(0.1, 10.0, resolution), 10)
    lam = W0[::lam_every]
    cpu0 = _children_cpu()
    with cf.ProcessPoolExecutor(workers) as ex:
        ex.submit(int).result()           # start the pool outside the timing
        t0 = time.perf_counter()
        res = drillsim.sweep(maps.FIG06_BASE, W0=W0, lam=lam, revolutions=REVOLUTIONS,
                             executor=ex, progress=True)
        wall = time.perf_counter() - t0
    return res, wall, _children_cpu() - cpu0     # workers are reaped at shutdown


def sample_indices(mask, k):
    idx = np.flatnonzero(mask.ravel())
    if idx.size <= k:
        return idx
    return idx[np.linspace(0, idx.size - 1, k).round().astype(int)]


def cost_breakdown(res, per_regime):
    rows = []
    for regime in AXIAL_REGIMES:
        mask = res.axial_regime == regime
        count = int(mask.sum())
        if count == 0:
            continue
        times = []
        for flat in sample_indices(mask, per_regime):
            p = res.params_at(np.unravel_index(flat, res.shape))
            t0 = time.process_time()
            run_cell(p, map_dt(p), REVOLUTIONS, TRANSIENT)
            times.append(time.process_time() - t0)
        rows.append((regime, count, len(times), float(np.mean(times))))
    total = sum(c * t for _, c, _, t in rows)
    return rows, total


def counters(p, dt):
    t0 = time.process_time()
    r = drillsim.simulate(p, dt=dt, revolutions=REVOLUTIONS, record_every=0)
    wall = time.process_time() - t0
    iss = r._kernel_state["iss"]
    return dict(wall=wall, steps=int(iss[K.I_STEPS]), rhs=int(iss[K.I_RHS]),
                locate=int(iss[K.I_LOCATE_ITERS]), switches=int(iss[K.I_SWITCHES]),
                breakpoints=int(iss[K.I_BREAKPOINTS]), events=len(r.events))


def dt_check(res, k):
    drilling = np.isin(res.axial_regime, ["limit_cycle", "equilibrium", "bouncing"])
    changed, rel_g, rel_std, t_map, t_def, n = [], [], [], 0.0, 0.0, 0
    for flat in sample_indices(drilling, k):
        index = np.unravel_index(flat, res.shape)
        p = res.params_at(index)
        t0 = time.process_time()
        a = run_cell(p, map_dt(p), REVOLUTIONS, TRANSIENT)
        t1 = time.process_time()
        b = run_cell(p, default_dt(p), REVOLUTIONS, TRANSIENT)
        t2 = time.process_time()
        t_map += t1 - t0
        t_def += t2 - t1
        n += 1
        la = (AXIAL_REGIMES[a["axial"]], TORSIONAL_REGIMES[a["torsional"]])
        lb = (AXIAL_REGIMES[b["axial"]], TORSIONAL_REGIMES[b["torsional"]])
        if la != lb:
            changed.append((p.W0, p.lam, la, lb))
        if la == lb and la[0] in ("limit_cycle", "equilibrium"):
            if b["mean_lambda_n_g"] > 0:
                rel_g.append(abs(a["mean_lambda_n_g"] / b["mean_lambda_n_g"] - 1))
            if b["std_dphi"] > 0:
                rel_std.append(abs(a["std_dphi"] / b["std_dphi"] - 1))
    return dict(n=n, changed=changed, rel_g=rel_g, rel_std=rel_std, t_map=t_map, t_def=t_def)


def fmt(x, unit=""):
    if x >= 1e6:
        return f"{x / 1e6:.2f} M{unit}"
    if x >= 1e3:
        return f"{x / 1e3:.1f} k{unit}"
    return f"{x:.3g}{' ' + unit if unit else ''}"


def main(argv=None):
    parser = argparse.ArgumentParser(description="Benchmark of the sweep engine (Figure 6 map).")
    parser.add_argument("--resolution", type=int, default=100)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--no-write", action="store_true")
    parser.add_argument("--save", default=None)
    args = parser.parse_args(argv)
    resolution = 30 if args.quick else args.resolution
    per_regime = 3 if args.quick else 12
    n_check = 10 if args.quick else 60
    write = not (args.no_write or args.quick)

    info = R.machine_info()
    load0 = os.getloadavg()[0]
    workers = default_workers()
    drillsim.simulate(drillsim.Params.preset("fig11"), revolutions=0.01, record_every=0)  # JIT

    print(f"[1/4] the {resolution} x {resolution} map on {workers} workers", file=sys.stderr)
    res, wall, cpu = timed_map(resolution, workers)
    if args.save:
        res.save(args.save)
    steps = int(res.steps[res.steps > 0].sum())
    counts = res.counts()
    print(f"      {wall:.1f} s", file=sys.stderr)

    print("[2/4] scaling on the sub-map (every 5th lam), 1 and 2 workers", file=sys.stderr)
    scaling = []
    for w in sorted({1, min(2, workers)} | ({workers} if workers > 2 else set())):
        sub, t, c = timed_map(resolution, w, lam_every=5)
        scaling.append((w, sub.size, t, int(sub.steps[sub.steps > 0].sum()), c))
        print(f"      {w} worker(s): {t:.1f} s", file=sys.stderr)

    print("[3/4] cost per regime (serial sample)", file=sys.stderr)
    rows, serial_total = cost_breakdown(res, per_regime)
    typical = counters(maps.FIG06_BASE.replace(W0=5.0, lam=3.0), map_dt(maps.FIG06_BASE))
    typical_default = counters(maps.FIG06_BASE.replace(W0=5.0, lam=3.0),
                               default_dt(maps.FIG06_BASE))

    print("[4/4] the map step against drillsim's default step", file=sys.stderr)
    check = dt_check(res, n_check)
    load1 = os.getloadavg()[0]

    p0 = maps.FIG06_BASE
    lines = [
        "## Sweeps: the Figure 6 map",
        "",
        R.stamp(info, COMMAND) + f" Load average {load0:.2f} at the start, {load1:.2f} at the "
        "end (the machine may be shared: compare the scaling rows with that in mind).",
        "",
        f"The map of `drillsim.maps.fig06_data`: W0 and lam from 0.1 to 10, "
        f"{resolution} x {resolution} = {res.size} cells, {REVOLUTIONS} bit revolutions each "
        f"({TRANSIENT:g} of transient), n = {p0.n}, beta = {p0.beta:g}, omega0 = {p0.omega0:g}, "
        f"psi = {p0.psi:g}; step `map_dt` = {MAP_STRETCHED_STEP} / sqrt(n psi) = "
        f"{map_dt(p0):.5f} (drillsim's default: 0.05 / sqrt(n psi) = {default_dt(p0):.5f}); "
        f"`ProcessPoolExecutor` with {workers} workers, chunks of "
        f"{res.attrs['chunk_size']} cells, costliest first.",
        "",
        "| | |",
        "| --- | --- |",
        f"| wall time of the map | **{wall:.1f} s** ({wall / 60:.2f} min) |",
        f"| cells per second | {res.size / wall:.1f} |",
        f"| integrator steps per second (kernel step counts summed over the cells) | "
        f"{fmt(steps / wall)} |",
        f"| integrator steps of the whole map | {fmt(steps)} |",
        f"| CPU time of the workers | {cpu:.0f} s ({cpu / workers:.0f} s per worker) |",
        f"| the map on {workers} otherwise idle cores (CPU time / workers) | "
        f"{cpu / workers:.0f} s ({cpu / workers / 60:.2f} min) |",
        f"| target: the map in under 2 minutes | **{'met' if wall < 120 else 'not met'}** as "
        f"measured ({wall:.0f} s); {'met' if cpu / workers < 120 else 'not met'} by the estimate "
        f"for idle cores ({cpu / workers:.0f} s, not a measurement) |",
        "",
        "Regimes: " + ", ".join(f"{k} {v}" for k, v in counts["axial"].items() if v) +
        " (axial); " + ", ".join(f"{k} {v}" for k, v in counts["torsional"].items() if v) +
        " (torsional).",
        "",
        "### Scaling (sub-map: every 5th lam)",
        "",
        "| workers | cells | wall time | cells/s | steps/s | speed-up | efficiency "
        "| CPU time of the workers |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    t1 = scaling[0][2]
    for w, cells, t, st, c in scaling:
        lines.append(f"| {w} | {cells} | {t:.1f} s | {cells / t:.1f} | {fmt(st / t)} | "
                     f"{t1 / t:.2f} | {100 * t1 / t / w:.0f} % | {c:.1f} s |")
    lines += [
        "",
        f"Extrapolated to the whole map on one worker: {wall * scaling[0][2] / scaling[-1][2]:.0f} s.",
        "",
        "### Where the time goes",
        "",
        f"Each regime's cells timed one by one in this process (CPU time, a sample of up to "
        f"{per_regime}), times the number of such cells:",
        "",
        "| axial regime | cells in the map | sampled | mean time per cell | share of the CPU time |",
        "| --- | --- | --- | --- | --- |",
    ]
    for regime, count, k, t in rows:
        lines.append(f"| {regime} | {count} | {k} | {1e3 * t:.1f} ms | "
                     f"{100 * count * t / serial_total:.1f} % |")
    lines += [
        "",
        f"Sum: {serial_total:.0f} s of CPU time for the map, against {cpu:.0f} s of CPU time "
        f"of the parallel run's workers ({workers} x {wall:.1f} s = {wall * workers:.0f} "
        f"core-seconds of wall time).",
        "",
        "Work counters of one drilling cell (W0 = 5, lam = 3, 300 revolutions):",
        "",
        "| step | CPU time | steps | right-hand sides | per step | event-location sub-steps "
        "| events | breakpoints |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for label, c in (("map (h_s = 0.15)", typical), ("default (h_s = 0.05)", typical_default)):
        lines.append(f"| {label} | {1e3 * c['wall']:.0f} ms | {c['steps']} | {c['rhs']} | "
                     f"{c['rhs'] / c['steps']:.2f} | {c['locate']} | {c['events']} | "
                     f"{c['breakpoints']} |")
    share = 4 * typical["locate"] / typical["rhs"]
    lines += [
        "",
        f"At the map step the event location (Illinois iterations to dt**5, each a full RK4 "
        f"sub-step) takes {100 * share:.0f} % of the right-hand-side evaluations, and every "
        f"evaluation carries a delayed lookup (a Newton inverse of Theta on the history); "
        f"the events and breakpoints do not get fewer with a larger step, which is why the "
        f"time per cell falls less than the step count.",
        "",
        "### The map step",
        "",
        f"{check['n']} drilling cells of the map (evenly spread, bouncing included) run again at "
        f"drillsim's default step: **{len(check['changed'])} changed regime**"
        + (": " + "; ".join(f"W0 = {w:g}, lam = {l:g}: {a} -> {b}"
                            for w, l, a, b in check["changed"]) if check["changed"] else "")
        + ". Largest relative difference of mean friction "
        f"{max(check['rel_g'], default=0):.1e}, of std_dphi {max(check['rel_std'], default=0):.1e} "
        f"(cells that finished with the same regime); CPU time {check['t_map']:.1f} s at the map step "
        f"against {check['t_def']:.1f} s at the default ({check['t_def'] / check['t_map']:.2f}x).",
    ]
    body = "\n".join(lines)
    if write:
        path = R.replace_section(SECTION, body, info)
        print(f"wrote section {SECTION!r} of {path}")
    else:
        print(body)


if __name__ == "__main__":
    main()
