"""Benchmark of the integrator core on the Figure 11 case; writes its section of performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_integrator.py

In ONE run (so that the ratios compare like with like) it measures

1. drillsim with numba at the Figure 11 case (``Params.preset("fig11")``,
   ``t_end = 100``, the fixed step ``default_dt`` and the default kick): wall time of
   ``simulate`` (best of several repeats) with ``record_every=0`` and ``=1``, grid
   steps per second and the kernel's work counters (``result.stats``);
2. pure Python (a subprocess with ``NUMBA_DISABLE_JIT=1``, and one with
   ``DRILLSIM_DISABLE_NUMBA=1``) on a shorter run, ``t_end = 5``, against numba;
3. ``benchmarks/c/fig11.c``, a hand-written C port of the same scheme, compiled now
   (``cc -O2``; also ``-O3 -march=native``), checked against drillsim: at ``-O2``
   std_dphi, the final state and every work counter must agree, at ``default_dt`` and
   at every ``dt`` of the step-size study; numba and C interleaved;
4. the kernel before and after its renovation (issue 11): the source of commit
   :data:`BEFORE` (``git archive``) and the current source, each in a subprocess with
   ``PYTHONPATH`` on it (the old one with its own empty numba cache, so its cold
   compile is measured too), at ``default_dt``, ``record_every=0`` and ``=1``,
   interleaved;
5. numba's first-call compile time in a fresh process with an empty cache, the cached
   start-up, and the plain ``import drillsim`` time;
6. the step-size study: std_dphi's relative error against ``default_dt / 40`` for
   ``dt`` from 16x to 1/4x the default, with the numba and C times;
7. the default settings against the C port at equal accuracy: ``simulate(fig11, 100)``
   (the step chosen for ``tol = 1e-4``, two companion runs on a second thread), its
   true error, the largest step of a fine ladder (``2^(k/8)`` times the chosen step) at
   which the C port (the same scheme, so the error is drillsim's at that step) still
   reaches that error, and the time ratio; the same for ``tol = 1e-6`` and ``1e-3``.

Options: ``--quick`` (fewer repeats, a smoke test), ``--no-write`` (print only).
A few minutes on a 2-core machine, most of it the two cold compiles.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _cport as C  # noqa: E402
import _report as R  # noqa: E402
import _workers as W  # noqa: E402

COMMAND = "python benchmarks/bench_integrator.py"
SECTION = "integrator"
T_END = 100.0
T_END_PY = 5.0
REF_DIVISOR = 40
DT_FACTORS = (16, 12, 8, 6, 4, 3, 2, 1.5, 1, 0.5, 0.25)
NO_JIT_ENV = {"NUMBA_DISABLE_JIT": None, "DRILLSIM_DISABLE_NUMBA": None}
#: The last commit before the kernel's renovation (issue 11).
RENOVATION = "43e7cd7"
#: the commit whose kernel is timed against the current one (``--before``)
BEFORE = RENOVATION
#: The tolerances of the equal-accuracy comparison (None: the default, no ``tol=``).
TOLERANCES = (None, 1e-6, 1e-3)
#: The ladder of steps searched for the C port: ``2^(k / LADDER_DIVISIONS)`` apart.
LADDER_DIVISIONS = 8
#: Targets the issue sets.
TARGET_DEFAULT_OVER_C = 1.5
TARGET_COLD_COMPILE = 10.0


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# --------------------------------------------------------------------------- subprocess code

STARTUP_CODE = r"""
import json, time
t0 = time.perf_counter()
import drillsim
t1 = time.perf_counter()
p = drillsim.Params.preset("fig11")
r = drillsim.simulate(p, t_end=0.01, dt=drillsim.default_dt(p), record_every=0)
t2 = time.perf_counter()
cache_dir = None
if drillsim.NUMBA_ENABLED:
    import numba
    cache_dir = numba.config.CACHE_DIR
print(json.dumps({"import": t1 - t0, "first_simulate": t2 - t1,
                  "numba": drillsim.NUMBA_ENABLED, "status": r.status, "cache_dir": cache_dir}))
"""

PURE_CODE = r"""
import json, time
t0 = time.perf_counter()
import drillsim
t_import = time.perf_counter() - t0
p = drillsim.Params.preset("fig11")
best = float("inf")
for _ in range({repeats}):
    t0 = time.perf_counter()
    r = drillsim.simulate(p, t_end={t_end!r}, dt=drillsim.default_dt(p), record_every=0)
    best = min(best, time.perf_counter() - t0)
s = r.summary()
print(json.dumps({{"numba": drillsim.NUMBA_ENABLED, "seconds": best, "import": t_import,
                  "steps": s["steps"], "events": s["events"], "std_dphi": s["std_dphi"]}}))
"""


# --------------------------------------------------------------------------- measurements

def _count_files(root):
    return sum(len(files) for _, _, files in os.walk(root))


def measure_startup(repeats_cached):
    """Cold compile in a fresh cache, then cached start-up on it, then import without numba.

    ``drillsim._jit`` keeps its cache (a directory keyed by the kernel sources) under
    ``NUMBA_CACHE_DIR`` when that is set; the cold process must report a cache inside
    the temporary directory and fill it, or the "cold" number would be a cached load.
    """
    out = {}
    with tempfile.TemporaryDirectory(prefix="drillsim-numba-cache-") as cache:
        env = dict(NO_JIT_ENV, NUMBA_CACHE_DIR=cache)
        log("  cold start (empty numba cache; compiles the kernels) ...")
        cold, cold_wall = R.run_python(STARTUP_CODE, env)
        written = _count_files(cache)
        inside = os.path.realpath(cold["cache_dir"] or "").startswith(
            os.path.realpath(cache) + os.sep)
        if not inside or written == 0:
            raise RuntimeError(f"the cold start did not compile into the fresh cache {cache} "
                               f"(numba's cache dir: {cold['cache_dir']!r}, {written} files "
                               "written): is NUMBA_CACHE_DIR still honoured by drillsim._jit?")
        out["cold"] = dict(cold, process=cold_wall, cache_files=written)
        best = None
        for _ in range(repeats_cached):
            warm, warm_wall = R.run_python(STARTUP_CODE, env)
            warm["process"] = warm_wall
            if best is None or warm["process"] < best["process"]:
                best = warm
        out["cached"] = best
    plain, plain_wall = R.run_python(STARTUP_CODE, {"DRILLSIM_DISABLE_NUMBA": "1",
                                                    "NUMBA_DISABLE_JIT": None})
    out["no_numba"] = dict(plain, process=plain_wall)
    return out


def measure_numba(repeats):
    """The headline runs at ``default_dt`` in this process: times, results, counters."""
    import drillsim

    if not drillsim.NUMBA_ENABLED:
        raise SystemExit("numba is not active in this process (is NUMBA_DISABLE_JIT or "
                         "DRILLSIM_DISABLE_NUMBA set?); the benchmark needs it")
    p = drillsim.Params.preset("fig11")
    dt = drillsim.default_dt(p)
    drillsim.simulate(p, t_end=0.01, dt=dt, record_every=0)   # load (or compile) the kernels
    res = {"dt": dt, "params": p}
    for key, t_end, rec in (("rec0", T_END, 0), ("rec1", T_END, 1), ("short", T_END_PY, 0),
                            ("tiny", 0.01, 0)):
        sec, r = R.best_of(lambda: drillsim.simulate(p, t_end=t_end, dt=dt, record_every=rec),
                           repeats if key != "tiny" else 50)
        s = r.summary()
        res[key] = {"seconds": sec, "t_end": t_end, "std_dphi": s["std_dphi"],
                    "status": s["status"], "samples": int(r.t.size), "final": r.final_state,
                    "counters": C.drillsim_counters(r)}
    return res


def measure_pure(repeats):
    out = {}
    for key, env in (("NUMBA_DISABLE_JIT=1", {"NUMBA_DISABLE_JIT": "1",
                                              "DRILLSIM_DISABLE_NUMBA": None}),
                     ("DRILLSIM_DISABLE_NUMBA=1", {"DRILLSIM_DISABLE_NUMBA": "1",
                                                   "NUMBA_DISABLE_JIT": None})):
        log(f"  pure Python ({key}), t_end = {T_END_PY:g} ...")
        got, _ = R.run_python(PURE_CODE.format(repeats=repeats, t_end=T_END_PY), env)
        if got["numba"]:
            raise RuntimeError(f"{key} did not disable numba")
        out[key] = got
    return out


def interleave(nb, cres, p, dt, rounds):
    """Best times of the headline runs, measured round-robin so that a burst of load on
    the machine hits every implementation alike (keeps the ratios honest)."""
    import drillsim

    for _ in range(rounds):
        for key, rec in (("rec0", 0), ("rec1", 1)):
            t0 = time.perf_counter()
            drillsim.simulate(p, t_end=T_END, dt=dt, record_every=rec)
            nb[key]["seconds"] = min(nb[key]["seconds"], time.perf_counter() - t0)
        for b in cres:
            got = C.run(b["exe"], p, dt, T_END)
            b["full"]["seconds"] = min(b["full"]["seconds"], got["seconds"])


def measure_renovation(rounds, inner):
    """The kernel of :data:`BEFORE` against the current one, interleaved, in subprocesses.

    Returns a dict with the two workers' start-up reports (``before``, ``after``) and,
    per ``record_every`` (0, 1), the best time and the result of each; or ``{"skipped":
    reason}`` when the old source cannot be extracted or run.
    """
    with tempfile.TemporaryDirectory(prefix="drillsim-before-") as work:
        try:
            old_src = W.checkout(BEFORE, work)
        except RuntimeError as exc:
            return {"skipped": str(exc)}
        caches = [os.path.join(work, f"numba-cache-{name}") for name in ("before", "after")]
        for cache in caches:
            os.makedirs(cache)
        log(f"  commit {BEFORE}: compiling its kernel in a fresh numba cache ...")
        try:
            old = W.Worker(old_src, caches[0])
        except RuntimeError as exc:
            return {"skipped": f"the source of {BEFORE} did not run: {exc}"}
        try:
            log("  this source: compiling its kernel in a fresh numba cache ...")
            with W.Worker(os.path.join(R.REPO, "src"), caches[1]) as new:
                out = {"before": old.hello, "after": new.hello, "runs": {}}
                workers = (("before", old), ("after", new))
                for i in range(rounds):
                    order = workers if i % 2 == 0 else workers[::-1]
                    for rec in (0, 1):
                        for name, worker in order:
                            got = worker.time(T_END, rec, inner)
                            best = out["runs"].get((name, rec))
                            if best is None or got["seconds"] < best["seconds"]:
                                out["runs"][(name, rec)] = got
        finally:
            old.close()
    return out


def step_size_study(p, dt0, exe, repeats):
    """std_dphi's error against ``dt0 / REF_DIVISOR`` over :data:`DT_FACTORS`, numba and C."""
    import drillsim

    log(f"  reference run at dt = default_dt / {REF_DIVISOR} ...")
    t0 = time.perf_counter()
    ref = drillsim.simulate(p, t_end=T_END, dt=dt0 / REF_DIVISOR, record_every=0).summary()
    ref_time = time.perf_counter() - t0
    rows = []
    for f in DT_FACTORS:
        dt = dt0 * f
        if dt >= p.tau_n0 / 4:
            continue
        sec, r = R.best_of(lambda: drillsim.simulate(p, t_end=T_END, dt=dt, record_every=0),
                           repeats)
        s = r.summary()
        row = {"factor": f, "dt": dt, "std_dphi": s["std_dphi"], "events": s["events"],
               "status": s["status"], "seconds": sec,
               "rel_err": abs(s["std_dphi"] / ref["std_dphi"] - 1.0)}
        if exe is not None:
            c = C.run(exe, p, dt, T_END, repeats)
            row["c_seconds"] = c["seconds"]
            row["c_rel_diff"] = rel(c["std_dphi"], s["std_dphi"])
            row["c_bit_identical"] = (c["std_dphi"] == s["std_dphi"]
                                      and tuple(c["y"]) == tuple(r.final_state))
            row["c_counts_match"] = C.same_counters(c, C.drillsim_counters(r))
        rows.append(row)
    return ref, ref_time, rows


def _timed(fn):
    """``(wall, CPU time of the whole process -- every thread --, fn())``."""
    c0, t0 = time.process_time(), time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, time.process_time() - c0, out


def _tolerance_call(p, tol, record_every):
    import drillsim

    kwargs = {} if tol is None else {"tol": tol}
    if record_every != 1:
        kwargs["record_every"] = record_every
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = drillsim.simulate(p, T_END, **kwargs)
    return r, [str(w.message) for w in caught]


def equal_accuracy(p, ref_std, exe, rounds):
    """The step chosen for each of :data:`TOLERANCES`, and the C port at equal accuracy.

    For each tolerance: the run drillsim makes (its step, attempts, estimate, warnings
    and the true relative error of std_dphi against ``ref_std``); then, walking up the
    ladder ``dt 2^(k/8)``, k = 1, 2, ... from the chosen step, the largest step before
    the first one whose error exceeds the default's (the error measured with drillsim
    at a fixed step, which the C port reproduces bit for bit: checked at that step);
    then the tolerance call (``record_every=1``, the default, and ``=0``), its three runs
    one after the other in this thread (``sequential``: what the call would cost
    without the second thread) and the C port at that step, timed round-robin, best of
    ``rounds``.
    """
    import drillsim
    from drillsim.driver import step_value

    cases = []
    for tol in TOLERANCES:
        r, caught = _tolerance_call(p, tol, 1)
        est = r.error_estimate
        target = rel(r.summary()["std_dphi"], ref_std)
        ladder = [(r.dt, target)]
        k = 0
        while True:
            k += 1
            dt = r.dt * 2.0 ** (k / LADDER_DIVISIONS)
            try:
                step_value(p, dt)
            except ValueError:
                break
            err = rel(drillsim.simulate(p, T_END, dt=dt, record_every=0).summary()["std_dphi"],
                      ref_std)
            ladder.append((dt, err))
            if err > target:
                break
        passing = [pt for pt in ladder if pt[1] <= target]
        c_dt, c_err = max(passing)
        fixed = drillsim.simulate(p, T_END, dt=c_dt, record_every=0)
        check = C.run(exe, p, c_dt, T_END) if exe else None
        cases.append({
            "tol": est.tol, "asked": tol, "dt": r.dt, "attempts": est.attempts,
            "estimate": est.value, "worst": est.worst,
            "estimate_std": est.quantities["std_dphi"].relative, "note": est.note,
            "warnings": caught, "true_error": target, "ladder": ladder, "c_dt": c_dt,
            "c_error": c_err,
            "c_bit_identical": (check is not None
                                and check["std_dphi"] == fixed.summary()["std_dphi"]
                                and C.same_counters(check, C.drillsim_counters(fixed))),
            "wall": math.inf, "cpu": math.inf, "wall0": math.inf, "cpu0": math.inf,
            "c_seconds": math.inf, "sequential": math.inf,
        })

    def sequential(dt):
        drillsim.simulate(p, T_END, dt=dt)
        drillsim.simulate(p, T_END, dt=2 * dt, record_every=0)
        drillsim.simulate(p, T_END, dt=4 * dt, record_every=0)

    for _ in range(rounds):
        for case in cases:
            wall, cpu, _ = _timed(lambda: _tolerance_call(p, case["asked"], 1))
            case["wall"], case["cpu"] = min(case["wall"], wall), min(case["cpu"], cpu)
            wall, cpu, _ = _timed(lambda: _tolerance_call(p, case["asked"], 0))
            case["wall0"], case["cpu0"] = min(case["wall0"], wall), min(case["cpu0"], cpu)
            wall, _, _ = _timed(lambda: sequential(case["dt"]))
            case["sequential"] = min(case["sequential"], wall)
            if exe:
                got = C.run(exe, p, case["c_dt"], T_END)
                case["c_seconds"] = min(case["c_seconds"], got["seconds"])
    return cases


def dt_for(rows, target):
    """dt where the relative error crosses ``target``, by log-log interpolation."""
    pts = sorted((r["dt"], r["rel_err"]) for r in rows)
    prev = None
    for dt, err in pts:
        if err > target:
            if prev is None or prev[1] <= 0.0:
                return None
            (d0, e0), (d1, e1) = prev, (dt, err)
            slope = math.log(e1 / e0) / math.log(d1 / d0)
            return d0 * (target / e0) ** (1.0 / slope)
        prev = (dt, err)
    return None


def observed_order(rows):
    fine = sorted((r["dt"], r["rel_err"]) for r in rows if r["rel_err"] > 0)[:3]
    if len(fine) < 2:
        return None
    (d0, e0), (d1, e1) = fine[0], fine[-1]
    return math.log(e1 / e0) / math.log(d1 / d0)


# --------------------------------------------------------------------------- report

def fmt_rate(x):
    if x >= 1e6:
        return f"{x / 1e6:.2f} M"
    if x >= 1e3:
        return f"{x / 1e3:.3g} k"
    return f"{x:.3g}"


def rel(a, b):
    return abs(a / b - 1.0) if b != 0 else abs(a - b)


def met(ok):
    return "met" if ok else "not met"


def section_case(info, nb, repeats, loads):
    p, dt = nb["params"], nb["dt"]
    grid = T_END / dt
    n0 = nb["rec0"]["counters"]
    L = ["## Integrator (Figure 11 case)", "", R.stamp(info, COMMAND), ""]
    L.append(f"Case: `Params.preset(\"fig11\")` (n = {p.n}, psi = {p.psi:g}, beta = {p.beta:g}, "
             f"omega0 = {p.omega0:g}, W0 = {p.W0:g}, lam = {p.lam:g}), kick "
             f"dphi0 = 1e-3 omega0, t_end = {T_END:g}. The fixed step is `default_dt(p)` = "
             f"0.05/sqrt(n psi) = {dt:.6g} (passed as `dt=`: since issue 11 a call without "
             f"`dt` chooses its step for a tolerance, last subsection): {grid:.0f} grid "
             f"steps; `result.stats` counts {n0['steps']} steps (steps through a torsional "
             f"stick are solved exactly and not counted), {n0['events']} events, "
             f"{n0['locate_iters']} extra RK4 sub-steps to locate them and "
             f"{n0['breakpoints']} steps cut at delayed breakpoints. Times are best of at "
             f"least {repeats}; what is compared is measured interleaved (round-robin); one "
             "run of this script measures everything, so the ratios compare like with like.")
    if loads[0] is not None and loads[1] is not None:
        L += ["", f"Load: the machine ({info['usable_cores']} cores) may have been shared; the "
                  f"1-minute load average was {loads[0]:.2f} at the start of the run and "
                  f"{loads[1]:.2f} at its end. Absolute times grow with the load; the ratios "
                  "of interleaved measurements are the numbers to read."]
    return L + [""]


def section_speed(nb, pure, cres, c_msg):
    dt = nb["dt"]
    grid, grid_py = T_END / dt, T_END_PY / dt
    c0 = cres[0] if cres else None
    L = ["### Speed at a fixed step", "",
         "| implementation | run | wall time | grid steps/s | ns per grid step | time / C `-O2` |",
         "| --- | --- | --- | --- | --- | --- |"]

    def row(name, run, sec, steps):
        ratio = f"{sec / c0['full']['seconds']:.2f}" if c0 and run.startswith(f"t_end={T_END:g}") \
            else ""
        L.append(f"| {name} | {run} | {R.fmt_time(sec)} | {fmt_rate(steps / sec)} | "
                 f"{sec / steps * 1e9:.0f} | {ratio} |")

    row("drillsim, numba", f"t_end={T_END:g}, record_every=0", nb["rec0"]["seconds"], grid)
    row("drillsim, numba", f"t_end={T_END:g}, record_every=1", nb["rec1"]["seconds"], grid)
    for b in cres:
        row(b["label"], f"t_end={T_END:g}", b["full"]["seconds"], grid)
    row("drillsim, numba", f"t_end={T_END_PY:g}, record_every=0", nb["short"]["seconds"],
        grid_py)
    for key, got in pure.items():
        row(f"drillsim, pure Python (`{key}`)", f"t_end={T_END_PY:g}, record_every=0",
            got["seconds"], grid_py)
    pj = pure["NUMBA_DISABLE_JIT=1"]
    pure_ratio = pj["seconds"] / nb["short"]["seconds"]
    L += ["", f"- Ratio pure Python / numba (same run, t_end = {T_END_PY:g}): "
              f"**{pure_ratio:.0f}x** with `NUMBA_DISABLE_JIT=1`, "
              f"{pure['DRILLSIM_DISABLE_NUMBA=1']['seconds'] / nb['short']['seconds']:.0f}x "
              "with `DRILLSIM_DISABLE_NUMBA=1`.",
          f"- Recording every step (`record_every=1`, {nb['rec1']['samples']} samples) costs "
          f"{(nb['rec1']['seconds'] / nb['rec0']['seconds'] - 1) * 100:.0f} % over "
          f"`record_every=0`; the Python side of `simulate()` (validation, set-up, result) "
          f"costs {R.fmt_time(nb['tiny']['seconds'])} per call (a 4-step run), "
          f"{nb['tiny']['seconds'] / nb['rec0']['seconds'] * 100:.2g} % of the full run."]
    if c0:
        ratio = nb["rec0"]["seconds"] / c0["full"]["seconds"]
        L.append(f"- Ratio numba / C `-O2` (the same scheme, the same run): **{ratio:.2f}**.")
    else:
        L.append(f"- C comparison skipped: {c_msg}.")
    return L + [""]


def section_same_scheme(nb, cres, c_msg, study_rows):
    if not cres:
        return []
    n0 = nb["rec0"]
    nc = n0["counters"]
    L = ["### Is the C loop the same scheme?", "",
         f"`benchmarks/c/fig11.c` is a line-by-line port of the kernel's full model (compiler: "
         f"{c_msg}; built at benchmark time, "
         f"{', '.join(R.fmt_time(b['compile_seconds']) for b in cres)} per build). Compared at "
         "`default_dt` with drillsim/numba (`result.stats`):", "",
         "| build | std_dphi | rel. diff. to drillsim | grid steps | steps | events | switches "
         "| RK4 evaluations | event-location sub-steps | breakpoints | Newton iterations / "
         "inverse |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
         f"| drillsim, numba | {n0['std_dphi']:.15g} | | {nc['grid_steps']} | {nc['steps']} | "
         f"{nc['events']} | {nc['switches']} | {nc['rhs']} | {nc['locate_iters']} | "
         f"{nc['breakpoints']} | |"]
    for b in cres:
        f = b["full"]
        L.append(f"| {b['label']} | {f['std_dphi']:.15g} | {rel(f['std_dphi'], n0['std_dphi']):.1e}"
                 f" | {f['grid_steps']} | {f['steps']} | {f['events']} | {f['switches']} | "
                 f"{f['rhs']} | {f['locate_iters']} | {f['breakpoints']} | "
                 f"{f['newton_iters'] / f['newton_calls']:.2f} |")
    f0 = cres[0]["full"]
    exact = f0["std_dphi"] == n0["std_dphi"] and tuple(f0["y"]) == tuple(n0["final"])
    counts = C.same_counters(f0, nc)
    rows_c = [r for r in study_rows if "c_rel_diff" in r]
    all_bits = all(r["c_bit_identical"] for r in rows_c)
    all_counts = all(r["c_counts_match"] for r in rows_c)
    worst = max((r["c_rel_diff"] for r in rows_c), default=0.0)
    agree = "bit for bit" if exact else f"to {rel(f0['std_dphi'], n0['std_dphi']):.1e} relative"
    bits = ("bit-identical at every dt" if all_bits else "NOT bit-identical at every dt "
            f"(largest relative difference of std_dphi {worst:.1e})")
    L += ["", f"At `-O2` the port reproduces drillsim {agree}"
              f" (std_dphi and the final state), and the work counters (the columns above and "
              f"the events per kind) are {'identical' if counts else 'NOT identical'}. Over the "
              f"{len(rows_c)} steps of the step-size study below, std_dphi and the final state "
              f"are {bits} and the counters "
              f"{'match at every dt' if all_counts else 'do NOT match at every dt'}. "
              "`-march=native` lets the compiler fuse multiply-adds, which moves the result by "
              "round-off only; an event function that is exactly 0.0 in one build and not in "
              "the other can then move the work counters a little.", ""]
    return L


def section_renovation(ren):
    L = ["### The kernel before and after its renovation", ""]
    if "skipped" in ren:
        return L + [f"Not measured: {ren['skipped']}.", ""]
    runs = ren["runs"]
    before, after = ren["before"], ren["after"]
    what = (" (the last before the kernel was split into `drillsim.kernel`'s pieces and "
            "compiled without reference counting)" if BEFORE == RENOVATION else "")
    L += [f"The source of commit `{BEFORE}`{what} and the current "
          "source, each imported by its own long-lived subprocess (`PYTHONPATH` on the "
          "source tree, its own empty numba cache; `benchmarks/_workers.py`), which compiles "
          "(one after the other) and then answers timing requests. Figure 11 case at "
          "`default_dt`, t_end = 100; each request is the best of a few runs, the requests "
          "alternate between the two processes, best of all rounds.",
          "", "| run | before (`" + BEFORE + "`) | after (this commit) | before / after | "
          "std_dphi, final state and counters |", "| --- | --- | --- | --- | --- |"]
    ratios = {}
    for rec in (0, 1):
        b, a = runs[("before", rec)], runs[("after", rec)]
        ratios[rec] = b["seconds"] / a["seconds"]
        same = (b["std_dphi"] == a["std_dphi"] and b["final"] == a["final"]
                and b["counters"] == a["counters"] and b["samples"] == a["samples"])
        L.append(f"| `record_every={rec}` | {R.fmt_time(b['seconds'])} | {R.fmt_time(a['seconds'])} | "
                 f"**{ratios[rec]:.2f}** | {'identical' if same else 'DIFFERENT'} |")
    L += ["", f"- After the renovation the kernel at a fixed step takes "
              f"{1 / ratios[0]:.2f} x the time it took before (`record_every=0`; "
              f"{1 / ratios[1]:.2f} x with `record_every=1`): the target \"no slower than "
              f"before\" is **{met(ratios[0] >= 1.0 and ratios[1] >= 1.0)}**.",
          f"- Cold compile (the first `simulate` in an empty cache): "
          f"{R.fmt_time(before['first_simulate'])} before, {R.fmt_time(after['first_simulate'])} after "
          f"({after['first_simulate'] / before['first_simulate']:.2f} x the time before)."]
    return L + [""]


def section_startup(startup):
    cold, warm, plain = startup["cold"], startup["cached"], startup["no_numba"]
    L = ["### Compile and start-up", "",
         "Each in a fresh interpreter; \"first simulate\" is a 4-step `simulate` of the "
         "Figure 11 case at `default_dt`, \"process\" is the whole `python -c` from the "
         "outside (interpreter start-up included).", "",
         "| process | `import drillsim` | first simulate | process |",
         "| --- | --- | --- | --- |",
         f"| numba, empty cache (`NUMBA_CACHE_DIR` = new temp dir): compiles | "
         f"{R.fmt_time(cold['import'])} | **{R.fmt_time(cold['first_simulate'])}** | "
         f"{R.fmt_time(cold['process'])} |",
         f"| numba, same cache again: loads the cached kernels | {R.fmt_time(warm['import'])} | "
         f"**{R.fmt_time(warm['first_simulate'])}** | {R.fmt_time(warm['process'])} |",
         f"| `DRILLSIM_DISABLE_NUMBA=1` (numba not imported) | {R.fmt_time(plain['import'])} | "
         f"{R.fmt_time(plain['first_simulate'])} | {R.fmt_time(plain['process'])} |", "",
         f"The cold compile takes {R.fmt_time(cold['first_simulate'])} with numba "
         f"{startup.get('numba_version', '?')}: the aim of issue 11, under "
         f"{TARGET_COLD_COMPILE:g} s, is **{met(cold['first_simulate'] < TARGET_COLD_COMPILE)}**"
         " on this machine."]
    return L + [""]


def section_study(p, dt, study, repeats):
    ref, ref_time, rows = study
    L = ["### Step size: accuracy and work at a fixed step", "",
         f"Relative error of std_dphi (t_end = {T_END:g}) against a reference run at "
         f"dt = default_dt / {REF_DIVISOR} (std_dphi = {ref['std_dphi']:.15g}, "
         f"{R.fmt_time(ref_time)}); wall times best of {repeats}.", "",
         "| dt | dt / default | dt sqrt(n psi) | std_dphi | rel. error | events | "
         "numba time | C `-O2` time |",
         "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        ct = R.fmt_time(r["c_seconds"]) if "c_seconds" in r else "-"
        mark = " (default_dt)" if r["factor"] == 1 else ""
        L.append(f"| {r['dt']:.4g} | {r['factor']:g}{mark} | {r['dt'] * p.sqrt_npsi:.3g} | "
                 f"{r['std_dphi']:.10g} | {r['rel_err']:.1e} | {r['events']} | "
                 f"{R.fmt_time(r['seconds'])} | {ct} |")
    d4 = dt_for(rows, 1e-4)
    order = observed_order(rows)
    default_err = next(r["rel_err"] for r in rows if r["factor"] == 1)
    msg = (f"Relative accuracy 1e-4 needs dt <= {d4:.3g} ({d4 / dt:.1f} x default_dt, "
           f"dt sqrt(n psi) = {d4 * p.sqrt_npsi:.2f}; log-log interpolation)"
           if d4 else "The 1e-4 crossing is outside the dt range studied")
    order_msg = f"{order:.2f}" if order is not None else "not measurable"
    L += ["", f"{msg}; default_dt gives {default_err:.1e}. The observed order at the finest "
              f"steps is {order_msg} (RK4: 4), events included."]
    return L + [""]


def section_equal_accuracy(p, cases, ref_std, rounds, have_c):
    L = ["### Default settings against the C port at equal accuracy", ""]
    if not have_c:
        return L + ["Not measured: no C build.", ""]
    L += [f"`simulate(fig11, {T_END:g})` without `dt` chooses its step for the default "
          "tolerance (`drillsim.accuracy`: a first step from the error model, two companion "
          "runs at 2 dt and 4 dt on a second thread, Richardson with the observed order). "
          "Its true error is the relative error of std_dphi against the reference of the "
          f"study above ({ref_std:.15g}). The C port is run at the largest step of the ladder "
          f"dt_k = dt 2^(k/{LADDER_DIVISIONS}) (dt the chosen step, k = 0, 1, ...) before "
          "the first step whose error exceeds drillsim's: the C port's error at a step is "
          "drillsim's at that fixed step (the same scheme, bit for bit; checked again at the "
          "step used). The same for a user who asks `tol=1e-6` or `tol=1e-3`. Wall and CPU "
          "times (CPU: of the whole process, every thread) best of "
          f"{rounds}, the tolerance calls and the C runs interleaved; the C time is its "
          "integration loop (one thread, so CPU = wall).", "",
          "| call | chosen dt (h_s) | attempts | estimate (largest, of) | estimate of std_dphi "
          "| true error of std_dphi | C step (h_s), its error | wall | CPU | C | **wall / C** "
          "| CPU / C | `record_every=0`: wall / C, CPU / C |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    notes = []
    for case in cases:
        call = "`simulate(p, 100)`" if case["asked"] is None else \
            f"`simulate(p, 100, tol={case['asked']:g})`"
        hs, chs = case["dt"] * p.sqrt_npsi, case["c_dt"] * p.sqrt_npsi
        cs = case["c_seconds"]
        L.append(f"| {call} | {case['dt']:.4g} ({hs:.3f}) | {case['attempts']} | "
                 f"{case['estimate']:.1e} ({case['worst']}) | {case['estimate_std']:.1e} | "
                 f"{case['true_error']:.1e} | {case['c_dt']:.4g} ({chs:.3f}), "
                 f"{case['c_error']:.1e} | {R.fmt_time(case['wall'])} | {R.fmt_time(case['cpu'])} | "
                 f"{R.fmt_time(cs)} | **{case['wall'] / cs:.2f}** | {case['cpu'] / cs:.2f} | "
                 f"{case['wall0'] / cs:.2f}, {case['cpu0'] / cs:.2f} |")
        if not case["c_bit_identical"]:
            notes.append(f"at dt = {case['c_dt']:.6g} the C port did NOT reproduce drillsim "
                         "bit for bit (the C times are then not of the same scheme)")
        if case["warnings"]:
            notes.append(f"{call} warned: " + "; ".join(case["warnings"]))
        above = [pt for pt in case["ladder"] if pt[1] > case["true_error"]]
        if above:
            notes.append(f"{call}: the next ladder step, dt = {above[0][0]:.4g}, has the error "
                         f"{above[0][1]:.1e}")
    d = cases[0]
    L += ["", f"- Default settings against the C port at the same accuracy (the error "
              f"{d['true_error']:.1e} of std_dphi): **{d['wall'] / d['c_seconds']:.2f} x** its "
              f"time in wall time (target of issue 11: within {TARGET_DEFAULT_OVER_C:g} x, "
              f"**{met(d['wall'] / d['c_seconds'] <= TARGET_DEFAULT_OVER_C)}**), "
              f"{d['cpu'] / d['c_seconds']:.2f} x in CPU time. The wall time counts on the "
              "second core: the companion runs at 2 dt and 4 dt (about 3/4 of the fine run's "
              "steps together) run on a second thread while the fine run records. The same "
              f"three runs one after the other in one thread took {R.fmt_time(d['sequential'])}, "
              f"{d['sequential'] / d['c_seconds']:.2f} x the C time: " + (
                  f"the second thread saved {100 * (1 - d['wall'] / d['sequential']):.0f} % "
                  "of that here" if d["wall"] < d["sequential"] else
                  "the second thread saved nothing here (was the other core busy?)")
              + " (on one core, or with the other core busy, the call costs about the "
              "sequential time)."]
    L += [f"- {n}." for n in notes]
    return L + [""]


def section_reading(nb, cres, startup, ren, cases):
    L = ["### Reading", ""]
    parts = []
    if cres:
        ratio = nb["rec0"]["seconds"] / cres[0]["full"]["seconds"]
        parts.append(f"at a fixed step numba takes {ratio:.2f} x the time of a C loop of the "
                     "same scheme (the kernel is compiled without numba's reference counting, "
                     "`_nrt=False` in `drillsim._jit.KERNEL_OPTIONS`, which took 60 % of its "
                     "time before)")
    if "skipped" not in ren:
        r0 = ren["runs"][("before", 0)]["seconds"] / ren["runs"][("after", 0)]["seconds"]
        parts.append(f"the renovated kernel is {r0:.2f} x as fast as the one before it")
    if cases and cres:
        d = cases[0]
        parts.append("the default call, with its error estimate, takes "
                     f"{d['wall'] / d['c_seconds']:.2f} x the wall time of the C port at the "
                     f"step that reaches the same accuracy ({d['cpu'] / d['c_seconds']:.2f} x "
                     "its CPU time)")
    parts.append(f"a cold compile costs {R.fmt_time(startup['cold']['first_simulate'])} once per "
                 "change of the kernels, a cached start "
                 f"{R.fmt_time(startup['cached']['first_simulate'])}")
    return L + ["On this case " + "; ".join(parts) + ".", ""]


def build_section(info, nb, pure, cres, c_msg, startup, study, ren, cases, repeats, loads):
    p, dt = nb["params"], nb["dt"]
    L = section_case(info, nb, repeats, loads)
    L += section_speed(nb, pure, cres, c_msg)
    L += section_same_scheme(nb, cres, c_msg, study[2])
    L += section_renovation(ren)
    L += section_startup(startup)
    L += section_study(p, dt, study, repeats)
    L += section_equal_accuracy(p, cases, study[0]["std_dphi"], repeats, bool(cres))
    L += section_reading(nb, cres, startup, ren, cases)
    return "\n".join(L).rstrip() + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats (smoke test)")
    ap.add_argument("--no-write", action="store_true", help="do not write docs/performance.md")
    ap.add_argument("--before", default=RENOVATION,
                    help=f"the commit whose kernel is compared with this one (default "
                         f"{RENOVATION}, the last before the kernel's renovation)")
    args = ap.parse_args(argv)
    global BEFORE
    BEFORE = args.before
    repeats = 2 if args.quick else 7
    t_start = time.perf_counter()
    if os.environ.get("NUMBA_DISABLE_JIT", "") not in ("", "0") or \
            os.environ.get("DRILLSIM_DISABLE_NUMBA", "") not in ("", "0"):
        raise SystemExit("unset NUMBA_DISABLE_JIT / DRILLSIM_DISABLE_NUMBA: this script "
                         "measures numba and starts its own pure-Python subprocesses")
    info = R.machine_info()
    log(f"machine: {info['cpu']}, {info['usable_cores']} cores; {info['python']}, "
        f"numba {info['numba']}")

    log("compile and start-up (fresh processes) ...")
    startup = measure_startup(1 if args.quick else 3)
    startup["numba_version"] = info["numba"]

    log("numba, in this process ...")
    nb = measure_numba(repeats)
    p, dt = nb["params"], nb["dt"]

    pure = measure_pure(1 if args.quick else 3)

    log(f"the kernel before ({BEFORE}) and after its renovation, interleaved ...")
    ren = measure_renovation(repeats, 3)

    cres = []
    with tempfile.TemporaryDirectory(prefix="drillsim-c-") as work:
        log("C port: compile ...")
        builds, c_msg = C.compile_all(work)
        log(f"  {c_msg}" + ("" if builds else ": the C comparison is skipped"))
        for b in builds:
            b["full"] = C.run(b["exe"], p, dt, T_END)
            cres.append(b)
        log(f"numba and C interleaved, {repeats} rounds ...")
        interleave(nb, cres, p, dt, repeats)
        primary = cres[0]["exe"] if cres else None
        log("step-size study ...")
        study = step_size_study(p, dt, primary, 2 if args.quick else 3)
        log("default settings against C at equal accuracy ...")
        cases = equal_accuracy(p, study[0]["std_dphi"], primary, repeats)

    loads = (info["load"], os.getloadavg()[0] if hasattr(os, "getloadavg") else None)
    body = build_section(info, nb, pure, cres, c_msg, startup, study, ren, cases, repeats, loads)
    if args.no_write:
        print(body)
    else:
        path = R.replace_section(SECTION, body, info)
        log(f"wrote the '{SECTION}' section of {os.path.relpath(path, R.REPO)}")
    d = cases[0]
    summary = {
        "numba_over_c": (nb["rec0"]["seconds"] / cres[0]["full"]["seconds"]) if cres else None,
        "pure_over_numba": pure["NUMBA_DISABLE_JIT=1"]["seconds"] / nb["short"]["seconds"],
        "before_over_after": (None if "skipped" in ren else
                              ren["runs"][("before", 0)]["seconds"]
                              / ren["runs"][("after", 0)]["seconds"]),
        "default_over_c_wall": d["wall"] / d["c_seconds"] if cres else None,
        "default_over_c_cpu": d["cpu"] / d["c_seconds"] if cres else None,
        "compile_s": startup["cold"]["first_simulate"],
        "cached_first_simulate_s": startup["cached"]["first_simulate"],
        "benchmark_wall_s": time.perf_counter() - t_start,
    }
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
