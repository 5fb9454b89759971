"""Benchmark of the sweep engine on the Figure 6 map; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_sweep.py

In one run it measures

1. the Figure 6 map (``drillsim.maps.fig06_data``: W0 and lam from 0.1 to 10,
   100 x 100 cells, 300 bit revolutions each, n = 6, beta = 0.276, omega0 = 4,
   psi = 63.1, Figure 6's step ``maps.FIG06_STRETCHED_STEP`` = 0.25) on a process pool
   of all usable cores: wall time, cells per second, integrator steps per second (the
   kernels' own step counts summed over the cells), regime counts; and the same map at
   the other maps' step ``MAP_STRETCHED_STEP`` = 0.15, compared cell by cell (the check
   behind Figure 6's larger step);
2. the scaling from 1 to 2 workers on a sub-map (every 5th lam: 100 x 20 cells),
   timed with 1 and with 2 worker processes;
3. where the time goes: a sample of cells of each axial regime timed one by one in
   this process, scaled by the regime counts, and the work counters of one drilling
   cell (steps, right-hand sides, event-location sub-steps, events, breakpoints);
4. the check of the map step: a sample of cells run again at drillsim's default
   step (``default_dt``, stretched step 0.05 against the map's 0.15), comparing the
   regimes and the figures, and the time saved.

Options: ``--resolution N`` (cells per axis, default 100), ``--map-step H`` (the
map's stretched step ``dt sqrt(n psi)``, default ``FIG06_STRETCHED_STEP`` = 0.25),
``--reference-step H`` (the step of the map it is compared with, default
``MAP_STRETCHED_STEP`` = 0.15; equal to ``--map-step``: no comparison),
``--save PATH`` (keep the map as a ``.npz``),
``--compare PATH`` (compare the regimes cell by cell with a map saved by ``--save``,
on the same grid, e.g. at another map step), ``--quick`` (a 30 x 30 smoke run with
small samples; implies ``--no-write``), ``--no-write`` (print the section instead of
writing it).  About 2 minutes on a 2-core machine; run it on a quiet machine (the
section records the load average at the start and at the end).  To compare two other
steps through files::

    python benchmarks/bench_sweep.py --no-write --map-step 0.15 --save /tmp/fig06-0.15.npz
    python benchmarks/bench_sweep.py --map-step 0.3 --compare /tmp/fig06-0.15.npz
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
from drillsim import maps  # noqa: E402
from drillsim.model import default_dt  # noqa: E402
from drillsim.sweeps import (AXIAL_REGIMES, MAP_STRETCHED_STEP, TORSIONAL_REGIMES,  # noqa: E402
                             SweepResult, default_workers, run_cell)

COMMAND = "python benchmarks/bench_sweep.py"
SECTION = "sweep"
REVOLUTIONS = 300
TRANSIENT = REVOLUTIONS / 6


#: The target of issue 11: the 100 x 100 map in under 30 s on 2 cores.
TARGET_SECONDS = 30.0


class MapStep:
    """The maps' step rule at the stretched step ``h``: ``h / sqrt(n psi)``, at most
    ``tau_n0 / 20`` (``drillsim.sweeps.map_dt`` at ``h = MAP_STRETCHED_STEP``,
    ``drillsim.maps.fig06_dt`` at ``h = FIG06_STRETCHED_STEP``)."""

    def __init__(self, h):
        self.h = float(h)

    def __call__(self, p):
        return min(self.h / p.sqrt_npsi, p.tau_n0 / 20.0)

    def __repr__(self):
        return f"MapStep({self.h!r})"


def _children_cpu():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed_map(resolution, workers, step, lam_every=1):
    """The map on a pool of ``workers``: (result, wall time, CPU time of the workers)."""
    W0 = np.round(np.linspace(0.1, 10.0, resolution), 10)
    lam = W0[::lam_every]
    cpu0 = _children_cpu()
    with cf.ProcessPoolExecutor(workers) as ex:
        ex.submit(int).result()           # start the pool outside the timing
        t0 = time.perf_counter()
        res = drillsim.sweep(maps.FIG06_BASE, W0=W0, lam=lam, revolutions=REVOLUTIONS,
                             dt=step, executor=ex, progress=True)
        wall = time.perf_counter() - t0
    return res, wall, _children_cpu() - cpu0     # workers are reaped at shutdown


def sample_indices(mask, k):
    idx = np.flatnonzero(mask.ravel())
    if idx.size <= k:
        return idx
    return idx[np.linspace(0, idx.size - 1, k).round().astype(int)]


def cost_breakdown(res, per_regime, step):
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
            run_cell(p, step(p), REVOLUTIONS, TRANSIENT)
            times.append(time.process_time() - t0)
        rows.append((regime, count, len(times), float(np.mean(times))))
    total = sum(c * t for _, c, _, t in rows)
    return rows, total


def counters(p, dt):
    t0 = time.process_time()
    r = drillsim.simulate(p, dt=dt, revolutions=REVOLUTIONS, record_every=0)
    wall = time.process_time() - t0
    st = r.stats
    return dict(wall=wall, steps=st.steps, rhs=st.rhs_evaluations,
                locate=st.location_iterations, switches=st.switches,
                breakpoints=st.breakpoints, events=st.events)


def compare_maps(res, stored, label):
    """The regimes of ``res`` against the map ``stored``, cell by cell.

    ``stored`` is a :class:`SweepResult` or the path of one saved by ``--save``;
    ``label`` names it in the text.  Returns ``{"path", "cells", "axial", "torsional",
    "differ", "stored_dt"}`` (``differ``: the cells whose axial or torsional regime
    changed, with both), or raises ``SystemExit`` when the grids differ.
    """
    if not isinstance(stored, SweepResult):
        stored = SweepResult.load(stored)
    if stored.dims != res.dims or any(not np.array_equal(stored.coords[d], res.coords[d])
                                      for d in res.dims):
        raise SystemExit(f"{label}: its grid {stored.shape} over {stored.dims} is not "
                         f"this map's {res.shape} over {res.dims}")
    a_new, a_old = res.axial_regime, stored.axial_regime
    t_new, t_old = res.torsional_regime, stored.torsional_regime
    differ = []
    for index in zip(*np.nonzero((a_new != a_old) | (t_new != t_old))):
        p = res.params_at(index)
        differ.append((p.W0, p.lam, (a_old[index], t_old[index]), (a_new[index], t_new[index])))
    return {"path": label, "cells": res.size, "axial": int(np.sum(a_new != a_old)),
            "torsional": int(np.sum(t_new != t_old)), "differ": differ,
            "stored_dt": stored.attrs.get("dt")}


def compare_text(c, step, shown=20):
    """The paragraph of the cell-by-cell comparison with a stored map."""
    differ = c["differ"]
    text = (f"Compared with {c['path']} (step rule "
            f"{c['stored_dt']}; this map: h_s = {step.h:g}), cell by cell over the "
            f"{c['cells']} cells: **{len(differ)} cells differ** ({c['axial']} in the axial "
            f"regime, {c['torsional']} in the torsional regime)")
    if not differ:
        return text + ": the same regimes on every cell."
    cells = "; ".join(f"W0 = {w:g}, lam = {l:g}: {a[0]}/{a[1]} -> {b[0]}/{b[1]}"
                      for w, l, a, b in differ[:shown])
    more = f" (and {len(differ) - shown} more)" if len(differ) > shown else ""
    return text + f" (stored -> this map, axial/torsional): {cells}{more}."


def dt_check(res, k, step):
    drilling = np.isin(res.axial_regime, ["limit_cycle", "equilibrium", "bouncing"])
    changed, rel_g, rel_std, t_map, t_def, n = [], [], [], 0.0, 0.0, 0
    for flat in sample_indices(drilling, k):
        index = np.unravel_index(flat, res.shape)
        p = res.params_at(index)
        t0 = time.process_time()
        a = run_cell(p, step(p), REVOLUTIONS, TRANSIENT)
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
    parser.add_argument("--map-step", type=float, default=maps.FIG06_STRETCHED_STEP,
                        help="the map's stretched step dt sqrt(n psi) (default %(default)s)")
    parser.add_argument("--reference-step", type=float, default=MAP_STRETCHED_STEP,
                        help="the stretched step of the map compared with, cell by cell "
                             "(default %(default)s; equal to --map-step: none)")
    parser.add_argument("--save", default=None, help="keep the map as a .npz")
    parser.add_argument("--compare", default=None,
                        help="compare the regimes cell by cell with a map saved by --save")
    args = parser.parse_args(argv)
    for name in ("map_step", "reference_step"):
        if not getattr(args, name) > 0:
            parser.error(f"--{name.replace('_', '-')} must be > 0, got {getattr(args, name)}")
    step = MapStep(args.map_step)
    resolution = 30 if args.quick else args.resolution
    per_regime = 3 if args.quick else 12
    n_check = 10 if args.quick else 60
    write = not (args.no_write or args.quick)

    info = R.machine_info()
    load0 = os.getloadavg()[0]
    workers = default_workers()
    fig11 = drillsim.Params.preset("fig11")
    drillsim.simulate(fig11, revolutions=0.01, dt=default_dt(fig11), record_every=0)  # JIT

    print(f"[1/4] the {resolution} x {resolution} map on {workers} workers, h_s = {step.h:g}",
          file=sys.stderr)
    res, wall, cpu = timed_map(resolution, workers, step)
    if args.save:
        res.save(args.save)
    comparison = (compare_maps(res, args.compare, f"`{os.path.basename(args.compare)}`")
                  if args.compare else None)
    reference = None
    if args.reference_step != step.h:
        print(f"      {wall:.1f} s; the same map at the reference step h_s = "
              f"{args.reference_step:g}", file=sys.stderr)
        ref_step = MapStep(args.reference_step)
        ref_res, ref_wall, _ = timed_map(resolution, workers, ref_step)
        reference = (ref_step, ref_wall, compare_maps(
            res, ref_res, f"the same map at h_s = {ref_step.h:g}"))
    steps = int(res.steps[res.steps > 0].sum())
    counts = res.counts()
    print(f"      {wall:.1f} s", file=sys.stderr)

    print("[2/4] scaling on the sub-map (every 5th lam), 1 and 2 workers", file=sys.stderr)
    scaling = []
    for w in sorted({1, min(2, workers)} | ({workers} if workers > 2 else set())):
        sub, t, c = timed_map(resolution, w, step, lam_every=5)
        scaling.append((w, sub.size, t, int(sub.steps[sub.steps > 0].sum()), c))
        print(f"      {w} worker(s): {t:.1f} s", file=sys.stderr)

    print("[3/4] cost per regime (serial sample)", file=sys.stderr)
    rows, serial_total = cost_breakdown(res, per_regime, step)
    typical = counters(maps.FIG06_BASE.replace(W0=5.0, lam=3.0), step(maps.FIG06_BASE))
    typical_default = counters(maps.FIG06_BASE.replace(W0=5.0, lam=3.0),
                               default_dt(maps.FIG06_BASE))

    print("[4/4] the map step against drillsim's default step", file=sys.stderr)
    check = dt_check(res, n_check, step)
    load1 = os.getloadavg()[0]

    p0 = maps.FIG06_BASE
    command = COMMAND + ("" if step.h == maps.FIG06_STRETCHED_STEP
                         else f" --map-step {step.h:g}")
    if args.reference_step != MAP_STRETCHED_STEP:
        command += f" --reference-step {args.reference_step:g}"
    full_map = resolution == 100
    verdict = (f"**{'met' if wall < TARGET_SECONDS else 'not met'}** as measured ({wall:.1f} s); "
               f"{'met' if cpu / workers < TARGET_SECONDS else 'not met'} by the estimate for "
               f"idle cores ({cpu / workers:.1f} s, not a measurement)" if full_map else
               f"not judged: this map has {res.size} cells")
    lines = [
        "## Sweeps: the Figure 6 map",
        "",
        R.stamp(info, command) + f" Load average {load0:.2f} at the start, {load1:.2f} at the "
        "end (the machine may be shared: compare the scaling rows with that in mind).",
        "",
        f"The map of `drillsim.maps.fig06_data`: W0 and lam from 0.1 to 10, "
        f"{resolution} x {resolution} = {res.size} cells, {REVOLUTIONS} bit revolutions each "
        f"({TRANSIENT:g} of transient), n = {p0.n}, beta = {p0.beta:g}, omega0 = {p0.omega0:g}, "
        f"psi = {p0.psi:g}; the map step h_s / sqrt(n psi) = {step.h:g} / sqrt(n psi) = "
        f"{step(p0):.5f} (`drillsim.maps.fig06_data` has h_s = {maps.FIG06_STRETCHED_STEP}, "
        f"the other maps' `drillsim.sweeps.map_dt` h_s = {MAP_STRETCHED_STEP}; "
        f"`default_dt`: 0.05 / sqrt(n psi) = {default_dt(p0):.5f}); "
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
        f"| target of issue 11: the 100 x 100 map in under {TARGET_SECONDS:g} s on 2 cores | "
        f"{verdict} |",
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
        "Extrapolated to the whole map on one worker: "
        f"{wall * scaling[0][2] / scaling[-1][2]:.0f} s.",
        "",
        "### Where the time goes",
        "",
        f"Each regime's cells timed one by one in this process (CPU time, a sample of up to "
        f"{per_regime}), times the number of such cells:",
        "",
        "| axial regime | cells in the map | sampled | mean time per cell "
        "| share of the CPU time |",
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
    for label, c in ((f"map (h_s = {step.h:g})", typical),
                     ("default_dt (h_s = 0.05)", typical_default)):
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
        "(cells that finished with the same regime); CPU time "
        f"{check['t_map']:.1f} s at the map step "
        f"against {check['t_def']:.1f} s at the default ({check['t_def'] / check['t_map']:.2f}x).",
    ]
    if reference is not None:
        ref_step, ref_wall, c = reference
        lines += ["", f"### Against the map at h_s = {ref_step.h:g}", "",
                  f"The same map at h_s = {ref_step.h:g} took {ref_wall:.1f} s. "
                  + compare_text(c, step)]
    if comparison is not None:
        lines += ["", "### Against a stored map", "", compare_text(comparison, step)]
    body = "\n".join(lines)
    if write:
        path = R.replace_section(SECTION, body, info)
        print(f"wrote section {SECTION!r} of {path}")
    else:
        print(body)


if __name__ == "__main__":
    main()
