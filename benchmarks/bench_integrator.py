"""Benchmark of the integrator core at the Figure 11 case; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_integrator.py

In ONE run (so that the ratios compare like with like) it measures

1. drillsim with numba at the Figure 11 case (``Params.preset("fig11")``,
   ``t_end = 100``, the default ``dt`` and kick): wall time of ``simulate`` (best of
   several repeats) with ``record_every=0`` and ``record_every=1``, grid steps per
   second (``t_end / dt``) and the kernel's own step counter;
2. pure Python (a subprocess with ``NUMBA_DISABLE_JIT=1``, and one with
   ``DRILLSIM_DISABLE_NUMBA=1``) on a shorter run, ``t_end = 5``, against numba on
   the same run;
3. ``benchmarks/c/fig11.c``, a hand-written C port of the same scheme, compiled now
   with the system compiler (``cc -O2``; also ``-O3 -march=native``), checked against
   drillsim: at ``-O2`` std_dphi, the final state and every work counter must agree,
   at the default ``dt`` and at every ``dt`` of the step-size study;
4. the ratios numba / C and pure Python / numba;
5. numba's first-call compile time in a fresh process with an empty cache
   (``NUMBA_CACHE_DIR`` set to a temporary directory), the cached start-up in a second
   fresh process on that cache, and the plain ``import drillsim`` time;
6. the step-size study: std_dphi's relative error against a run at ``default_dt / 40``
   for a range of ``dt``, with the wall time of numba (and of the C port) at each ``dt``.

Options: ``--quick`` (fewer repeats, a smoke test), ``--no-write`` (print only).
The whole run takes well under a minute on a 2-core machine, most of it numba's
cold compile.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

COMMAND = "python benchmarks/bench_integrator.py"
SECTION = "integrator"
C_SOURCE = os.path.join(R.REPO, "benchmarks", "c", "fig11.c")
T_END = 100.0
T_END_PY = 5.0
REF_DIVISOR = 40
DT_FACTORS = (16, 12, 8, 6, 4, 3, 2, 1.5, 1, 0.5, 0.25)
NO_JIT_ENV = {"NUMBA_DISABLE_JIT": None, "DRILLSIM_DISABLE_NUMBA": None}

C_BUILDS = (
    # (label, flags, faithful to drillsim's scheme)
    ("C `-O2`", ["-O2"], True),
    ("C `-O3 -march=native`", ["-O3", "-march=native"], True),
)

#: The kernel's work counters that the C port must reproduce exactly.
COUNTERS = ("steps", "events", "rhs", "locate_iters", "breakpoints")


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# --------------------------------------------------------------------------- subprocess code

STARTUP_CODE = r"""
import json, time
t0 = time.perf_counter()
import drillsim
t1 = time.perf_counter()
p = drillsim.Params.preset("fig11")
r = drillsim.simulate(p, t_end=0.01, record_every=0)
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
    r = drillsim.simulate(p, t_end={t_end!r}, record_every=0)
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

    ``drillsim._jit`` leaves numba's cache directory alone when ``NUMBA_CACHE_DIR`` is
    set (otherwise it uses ``~/.cache/drillsim/numba-<hash of the kernel sources>``);
    the cold process must report the temporary directory as its cache and fill it,
    or the "cold" number would be a cached load.
    """
    out = {}
    with tempfile.TemporaryDirectory(prefix="drillsim-numba-cache-") as cache:
        env = dict(NO_JIT_ENV, NUMBA_CACHE_DIR=cache)
        log("  cold start (empty numba cache; compiles the kernels) ...")
        cold, cold_wall = R.run_python(STARTUP_CODE, env)
        written = _count_files(cache)
        if os.path.realpath(cold["cache_dir"] or "") != os.path.realpath(cache) or written == 0:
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
    import drillsim
    from drillsim import kernel as K

    if not drillsim.NUMBA_ENABLED:
        raise SystemExit("numba is not active in this process (is NUMBA_DISABLE_JIT or "
                         "DRILLSIM_DISABLE_NUMBA set?); the benchmark needs it")
    p = drillsim.Params.preset("fig11")
    dt = drillsim.default_dt(p)
    drillsim.simulate(p, t_end=0.01, record_every=0)   # load (or compile) the kernels
    res = {"dt": dt, "params": p}
    for key, t_end, rec in (("rec0", T_END, 0), ("rec1", T_END, 1), ("short", T_END_PY, 0),
                            ("tiny", 0.01, 0)):
        sec, r = R.best_of(lambda: drillsim.simulate(p, t_end=t_end, record_every=rec),
                           repeats if key != "tiny" else 50)
        s = r.summary()
        iss = r._kernel_state["iss"]   # the kernel's work counters
        res[key] = {"seconds": sec, "t_end": t_end, "steps": s["steps"], "events": s["events"],
                    "std_dphi": s["std_dphi"], "status": s["status"], "samples": int(r.t.size),
                    "rhs": int(iss[K.I_RHS]), "breakpoints": int(iss[K.I_BREAKPOINTS]),
                    "locate_iters": int(iss[K.I_LOCATE_ITERS]), "final": r.final_state}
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


def compile_c(workdir):
    """Build the C variants; returns ``(builds, message)``; builds is [] when skipped."""
    cc = R.c_compiler()
    if cc is None:
        return [], "no C compiler found (`cc` or `$CC`)"
    path, version = cc
    builds = []
    for label, flags, faithful in C_BUILDS:
        exe = os.path.join(workdir, "fig11_" + "_".join(f.strip("-=").replace("=", "")
                                                       for f in flags))
        cmd = [path, *flags, "-o", exe, C_SOURCE, "-lm"]
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        took = time.perf_counter() - t0
        if proc.returncode != 0:
            log(f"  C build {' '.join(flags)} failed, skipped:\n{proc.stderr}")
            continue
        builds.append({"label": label, "flags": " ".join(flags), "exe": exe,
                       "faithful": faithful, "compile_seconds": took})
    msg = f"{version}" if builds else f"the C builds with {version} failed"
    return builds, msg


def run_c(exe, p, dt, t_end, repeats):
    args = [exe, str(p.n), repr(p.psi), repr(p.beta), repr(p.lam), repr(p.W0), repr(p.omega0),
            repr(dt), repr(t_end), repr(1e-3 * p.omega0), str(repeats)]
    proc = subprocess.run(args, capture_output=True, text=True)
    if proc.returncode not in (0,):
        raise RuntimeError(f"{' '.join(args)} failed ({proc.returncode}): {proc.stderr}")
    return json.loads(proc.stdout)


def interleave(nb, cres, p, dt, rounds):
    """Best times of the headline runs, measured round-robin so that a burst of load on
    the machine hits every implementation alike (keeps the ratios honest)."""
    import drillsim

    for _ in range(rounds):
        for key, rec in (("rec0", 0), ("rec1", 1)):
            t0 = time.perf_counter()
            drillsim.simulate(p, t_end=T_END, record_every=rec)
            nb[key]["seconds"] = min(nb[key]["seconds"], time.perf_counter() - t0)
        for b in cres:
            got = run_c(b["exe"], p, dt, T_END, 1)
            b["full"]["seconds"] = min(b["full"]["seconds"], got["seconds"])


def kernel_counters(r):
    """The kernel's work counters of a result, under the C port's names."""
    from drillsim import kernel as K

    iss = r._kernel_state["iss"]
    return {"steps": int(iss[K.I_STEPS]), "events": int(iss[K.I_NEV]),
            "rhs": int(iss[K.I_RHS]), "locate_iters": int(iss[K.I_LOCATE_ITERS]),
            "breakpoints": int(iss[K.I_BREAKPOINTS])}


def step_size_study(p, dt0, exe, repeats):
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
        counts = kernel_counters(r)
        row = {"factor": f, "dt": dt, "std_dphi": s["std_dphi"], "events": s["events"],
               "steps": s["steps"], "status": s["status"], "seconds": sec,
               "rel_err": abs(s["std_dphi"] / ref["std_dphi"] - 1.0)}
        if exe is not None:
            c = run_c(exe, p, dt, T_END, repeats)
            row["c_seconds"] = c["seconds"]
            row["c_rel_diff"] = abs(c["std_dphi"] / s["std_dphi"] - 1.0)
            row["c_bit_identical"] = (c["std_dphi"] == s["std_dphi"]
                                      and tuple(c["y"]) == tuple(r.final_state))
            row["c_counts_match"] = all(c[key] == counts[key] for key in COUNTERS)
        rows.append(row)
    return ref, ref_time, rows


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

def fmt_t(sec):
    if sec >= 1.0:
        return f"{sec:.2f} s"
    if sec >= 1e-3:
        return f"{sec * 1e3:.3g} ms"
    return f"{sec * 1e6:.3g} µs"


def fmt_rate(x):
    if x >= 1e6:
        return f"{x / 1e6:.2f} M"
    if x >= 1e3:
        return f"{x / 1e3:.3g} k"
    return f"{x:.3g}"


def moved(r):
    return "unchanged, bit for bit" if r == 0.0 else f"moved by {r:.0e} (relative)"


def rel(a, b):
    return abs(a / b - 1.0) if b != 0 else abs(a - b)


def build_section(info, nb, pure, cres, c_msg, startup, study, repeats, loads=(None, None)):
    p, dt = nb["params"], nb["dt"]
    grid = T_END / dt
    grid_py = T_END_PY / dt
    L = []
    L.append("## Integrator (Figure 11 case)")
    L.append("")
    L.append(R.stamp(info, COMMAND))
    L.append("")
    L.append(f"Case: `Params.preset(\"fig11\")` (n = {p.n}, psi = {p.psi:g}, beta = {p.beta:g}, "
             f"omega0 = {p.omega0:g}, W0 = {p.W0:g}, lam = {p.lam:g}), kick "
             f"dphi0 = 1e-3 omega0, `default_dt` = 0.05/sqrt(n psi) = {dt:.6g}, "
             f"t_end = {T_END:g}: {grid:.0f} grid steps (t_end/dt); the kernel counts "
             f"{nb['rec0']['steps']} steps (steps through a torsional stick are solved exactly "
             f"and not counted) and {nb['rec0']['events']} events; the numba kernels also take "
             f"{nb['rec0']['locate_iters']} extra RK4 sub-steps to locate the events "
             f"and cut {nb['rec0']['breakpoints']} steps at delayed breakpoints. "
             f"Times are best of at least {repeats}, the t_end = {T_END:g} runs of numba and C "
             "interleaved round-robin; one run of this script measures everything, so the "
             "ratios compare like with like.")
    if loads[0] is not None and loads[1] is not None:
        L.append("")
        L.append(f"Load: the machine ({info['usable_cores']} cores) was shared with other busy "
                 f"processes; the 1-minute load average was {loads[0]:.2f} at the start of the "
                 f"run and {loads[1]:.2f} at its end. Absolute times are therefore pessimistic "
                 "and vary by tens of percent between runs; the ratios of interleaved "
                 "measurements are the numbers to read.")
    L.append("")
    L.append("### Speed")
    L.append("")
    L.append("| implementation | run | wall time | grid steps/s | ns per grid step | time / C `-O2` |")
    L.append("| --- | --- | --- | --- | --- | --- |")
    c0 = cres[0] if cres else None

    def row(name, run, sec, steps):
        ratio = f"{sec / c0['full']['seconds']:.2f}" if c0 and run.startswith(f"t_end={T_END:g}") \
            else ""
        L.append(f"| {name} | {run} | {fmt_t(sec)} | {fmt_rate(steps / sec)} | "
                 f"{sec / steps * 1e9:.0f} | {ratio} |")

    row("drillsim, numba", f"t_end={T_END:g}, record_every=0", nb["rec0"]["seconds"], grid)
    row("drillsim, numba", f"t_end={T_END:g}, record_every=1", nb["rec1"]["seconds"], grid)
    for b in cres:
        note = "" if b["faithful"] else " (not drillsim's scheme)"
        row(b["label"] + note, f"t_end={T_END:g}", b["full"]["seconds"], grid)
    row("drillsim, numba", f"t_end={T_END_PY:g}, record_every=0", nb["short"]["seconds"],
        grid_py)
    for key, got in pure.items():
        row(f"drillsim, pure Python (`{key}`)", f"t_end={T_END_PY:g}, record_every=0",
            got["seconds"], grid_py)
    L.append("")
    per_nb = nb["rec0"]["seconds"] / grid
    pj = pure["NUMBA_DISABLE_JIT=1"]
    pure_ratio = pj["seconds"] / nb["short"]["seconds"]
    L.append(f"- Ratio pure Python / numba (same run, t_end = {T_END_PY:g}): "
             f"**{pure_ratio:.0f}x** with `NUMBA_DISABLE_JIT=1`, "
             f"{pure['DRILLSIM_DISABLE_NUMBA=1']['seconds'] / nb['short']['seconds']:.0f}x with "
             f"`DRILLSIM_DISABLE_NUMBA=1`; per grid step against the full numba run: "
             f"{pj['seconds'] / grid_py / per_nb:.0f}x.")
    L.append(f"- Recording every step (`record_every=1`, {nb['rec1']['samples']} samples) costs "
             f"{(nb['rec1']['seconds'] / nb['rec0']['seconds'] - 1) * 100:.0f} % over "
             f"`record_every=0`; the Python side of `simulate()` (validation, set-up, result) "
             f"costs {fmt_t(nb['tiny']['seconds'])} per call (a 4-step run), "
             f"{nb['tiny']['seconds'] / nb['rec0']['seconds'] * 100:.2g} % of the full run.")
    if c0:
        ratio = nb["rec0"]["seconds"] / c0["full"]["seconds"]
        verdict = "met" if ratio <= 2.0 else "not met"
        L.append(f"- Ratio numba / C `-O2` (the same scheme, same run): **{ratio:.2f}** "
                 f"(target: within 2x, {verdict}).")
    else:
        L.append(f"- C comparison skipped: {c_msg}.")
    L.append("")

    if c0:
        L.append("### Is the C loop the same scheme?")
        L.append("")
        L.append(f"`benchmarks/c/fig11.c` is a line-by-line port of `kernel.run` (compiler: "
                 f"{c_msg}; built at benchmark time, "
                 f"{', '.join(fmt_t(b['compile_seconds']) for b in cres)} per build). "
                 "Compared at the same dt with drillsim/numba:")
        L.append("")
        L.append("| build | std_dphi | rel. diff. to drillsim | kernel steps | events | "
                 "RK4 evaluations | event-location sub-steps | Newton iterations / inverse |")
        L.append("| --- | --- | --- | --- | --- | --- | --- | --- |")
        n0 = nb["rec0"]
        L.append(f"| drillsim, numba | {n0['std_dphi']:.15g} | | {n0['steps']} | "
                 f"{n0['events']} | {n0['rhs']} | {n0['locate_iters']} | |")
        for b in cres:
            f = b["full"]
            L.append(f"| {b['label']} | {f['std_dphi']:.15g} | "
                     f"{rel(f['std_dphi'], nb['rec0']['std_dphi']):.1e} | {f['steps']} | "
                     f"{f['events']} | {f['rhs']} | {f['locate_iters']} | "
                     f"{f['newton_iters'] / f['newton_calls']:.2f} |")
        L.append("")
        f0 = c0["full"]
        exact = (f0["std_dphi"] == n0["std_dphi"]
                 and tuple(f0["y"]) == tuple(n0["final"]))
        same_counts = all(f0[key] == n0[key] for key in COUNTERS)
        rows_c = [r for r in study[2] if "c_rel_diff" in r]
        diffs = [r["c_rel_diff"] for r in rows_c]
        all_bits = all(r["c_bit_identical"] for r in rows_c)
        all_counts = all(r["c_counts_match"] for r in rows_c)
        L.append(f"At `-O2` the port reproduces drillsim "
                 f"{'bit for bit' if exact else 'to %.1e relative' % rel(f0['std_dphi'], n0['std_dphi'])}"
                 f" (std_dphi and the final state), and every work counter (steps, events, "
                 f"RK4 evaluations, event-location sub-steps, breakpoints) is "
                 f"{'identical' if same_counts else 'NOT identical'}. Over the "
                 f"{len(rows_c)} step sizes of the study below, std_dphi and the final state are "
                 f"{'bit-identical at every dt' if all_bits else 'NOT bit-identical at every dt (largest relative difference of std_dphi %.1e)' % max(diffs)}"
                 f" and the five counters "
                 f"{'match at every dt' if all_counts else 'do NOT match at every dt'}. "
                 "`-march=native` lets the compiler fuse multiply-adds, which moves the result "
                 "by round-off only; an event function that is exactly 0.0 in one build and "
                 "not in the other can then move the work counters a little.")
        L.append("")

    L.append("### Compile and start-up")
    L.append("")
    cold, warm, plain = startup["cold"], startup["cached"], startup["no_numba"]
    L.append("Each in a fresh interpreter; \"first simulate\" is a 4-step `simulate` of the "
             "Figure 11 case, \"process\" is the whole `python -c` from the outside "
             "(interpreter start-up included).")
    L.append("")
    L.append("| process | `import drillsim` | first simulate | process |")
    L.append("| --- | --- | --- | --- |")
    L.append(f"| numba, empty cache (`NUMBA_CACHE_DIR` = new temp dir): compiles | "
             f"{fmt_t(cold['import'])} | **{fmt_t(cold['first_simulate'])}** | "
             f"{fmt_t(cold['process'])} |")
    L.append(f"| numba, same cache again: loads the cached kernels | {fmt_t(warm['import'])} | "
             f"**{fmt_t(warm['first_simulate'])}** | {fmt_t(warm['process'])} |")
    L.append(f"| `DRILLSIM_DISABLE_NUMBA=1` (numba not imported) | {fmt_t(plain['import'])} | "
             f"{fmt_t(plain['first_simulate'])} | {fmt_t(plain['process'])} |")
    L.append("")

    ref, ref_time, rows = study
    L.append("### Step size: accuracy and work")
    L.append("")
    L.append(f"Relative error of std_dphi (t_end = {T_END:g}) against a reference run at "
             f"dt = default_dt / {REF_DIVISOR} (std_dphi = {ref['std_dphi']:.15g}, "
             f"{fmt_t(ref_time)}); wall times best of {repeats}.")
    L.append("")
    L.append("| dt | dt / default | dt sqrt(n psi) | std_dphi | rel. error | events | "
             "numba time | C `-O2` time |")
    L.append("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        ct = fmt_t(r["c_seconds"]) if "c_seconds" in r else "-"
        mark = " (default)" if r["factor"] == 1 else ""
        L.append(f"| {r['dt']:.4g} | {r['factor']:g}{mark} | {r['dt'] * p.sqrt_npsi:.3g} | "
                 f"{r['std_dphi']:.10g} | {r['rel_err']:.1e} | {r['events']} | "
                 f"{fmt_t(r['seconds'])} | {ct} |")
    L.append("")
    d4 = dt_for(rows, 1e-4)
    order = observed_order(rows)
    default_err = next(r["rel_err"] for r in rows if r["factor"] == 1)
    msg = (f"Relative accuracy 1e-4 needs dt <= {d4:.3g} ({d4 / dt:.1f} x the default, "
           f"dt sqrt(n psi) = {d4 * p.sqrt_npsi:.2f}; log-log interpolation)"
           if d4 else "The 1e-4 crossing is outside the dt range studied")
    L.append(f"{msg}; the default dt gives {default_err:.1e}. The observed order at the "
             f"finest steps is {order:.2f} (RK4: 4), events included.")
    L.append("")

    L.append("### Reading")
    L.append("")
    if c0:
        f0 = c0["full"]
        ratio = nb["rec0"]["seconds"] / f0["seconds"]
        extra_ns = (nb["rec0"]["seconds"] - f0["seconds"]) / grid * 1e9
        L.append(f"numba runs the Figure 11 case at {fmt_rate(grid / nb['rec0']['seconds'])} "
                 f"grid steps/s, {ratio:.2f} x the time of a C loop of the same scheme "
                 f"({extra_ns:.0f} ns more per grid step), and {pure_ratio:.0f} x faster than "
                 f"the same source as pure Python; a compile costs "
                 f"{fmt_t(cold['first_simulate'])} once per change of the kernels, a cached "
                 f"start {fmt_t(warm['first_simulate'])}.")
        nit = f0["newton_iters"] / f0["newton_calls"]
        located = f0["events"] + f0["breakpoints"]
        L.append("")
        L.append(f"- **Since the kernel-speed commit** the scheme has the two changes that the "
                 f"previous version of this section proposed, and the C port carries them too "
                 f"(it is bit-identical, above): the Newton inverse of Theta "
                 f"(`history.invert_theta`) keeps an update that lands on a bracket end "
                 f"(strict test `snew < lo or snew > hi`), {nit:.2f} iterations per lookup "
                 f"where it took 6.85; the Illinois iteration (`kernel.locate_event`) stops on "
                 f"an event function that is exactly 0.0, "
                 f"{f0['locate_iters'] / located:.1f} RK4 sub-steps per located crossing "
                 f"where it took 8.4. Before that commit this script measured numba 65.3 ms, "
                 f"C `-O2` 25.2 ms, ratio 2.59 (2026-12-13 13:02, load 3.8); now "
                 f"{fmt_t(nb['rec0']['seconds'])} and {fmt_t(f0['seconds'])}, ratio "
                 f"{ratio:.2f}: the C loop gained more from doing less arithmetic than numba "
                 f"did, because numba's time is mostly not arithmetic (next point).")
        if ratio > 2.0:
            L.append("")
            L.append("- **Where numba's extra time goes** (profiled 2026-12-13 after the "
                     "kernel-speed commit, not re-measured by this script: `perf record` on a "
                     "process running this case 30 times, the addresses of numba's "
                     "`NRT_incref`/`NRT_decref` taken from its runtime library in the same "
                     "process): 82 % of the samples in JIT-compiled code fall in those two "
                     "functions (atomic reference-count updates). Every njit function that is "
                     "not inlined increfs each array argument on entry and decrefs it on exit; "
                     "per grid step the loop still calls `rk4` (12 arrays), `event_values` "
                     "twice (4, and through it `delay_key`, 3), `history.push`, `history.trim` "
                     "and `bp_next`, and `locate_event` calls `rk4` and `event_values` again "
                     "for every sub-step. Marking `rk4` (and `event_values`) inline does not "
                     "cure it (tried once on a scratch copy of the kernel, the same std_dphi "
                     "to the last bit, best of 15 interleaved: 46.5 ms with `rk4` inlined and 40.8 ms "
                     "with both inlined and the stages unrolled, against 44.0 ms, at 6 to 9 x "
                     "the compile time); presumably numba still increfs an array each time it "
                     "is bound to a new name inside the inlined loops and branches, where its "
                     "reference-count pruning does not reach. The gap to C is the reference "
                     "counting, not the arithmetic.")
    return "\n".join(L)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats (smoke test)")
    ap.add_argument("--no-write", action="store_true", help="do not write docs/performance.md")
    args = ap.parse_args(argv)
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

    log("numba, in this process ...")
    nb = measure_numba(repeats)
    p, dt = nb["params"], nb["dt"]

    pure = measure_pure(1 if args.quick else 3)

    cres = []
    with tempfile.TemporaryDirectory(prefix="drillsim-c-") as work:
        log("C port: compile ...")
        builds, c_msg = compile_c(work)
        log(f"  {c_msg}" + ("" if builds else ": the C comparison is skipped"))
        for b in builds:
            b["full"] = run_c(b["exe"], p, dt, T_END, 1)
            cres.append(b)
        log(f"numba and C interleaved, {repeats} rounds ...")
        interleave(nb, cres, p, dt, repeats)
        primary = cres[0]["exe"] if cres and cres[0]["faithful"] else None
        log("step-size study ...")
        study = step_size_study(p, dt, primary, 2 if args.quick else 3)

    loads = (info["load"], os.getloadavg()[0] if hasattr(os, "getloadavg") else None)
    body = build_section(info, nb, pure, cres, c_msg, startup, study, repeats, loads)
    if args.no_write:
        print(body)
    else:
        path = R.replace_section(SECTION, body, info)
        log(f"wrote the '{SECTION}' section of {os.path.relpath(path, R.REPO)}")
    summary = {
        "numba_steps_per_s": T_END / dt / nb["rec0"]["seconds"],
        "numba_rec1_steps_per_s": T_END / dt / nb["rec1"]["seconds"],
        "pure_python_steps_per_s": T_END_PY / dt / pure["NUMBA_DISABLE_JIT=1"]["seconds"],
        "c_steps_per_s": {b["label"]: T_END / dt / b["full"]["seconds"] for b in cres},
        "numba_over_c": (nb["rec0"]["seconds"] / cres[0]["full"]["seconds"]) if cres else None,
        "pure_over_numba": pure["NUMBA_DISABLE_JIT=1"]["seconds"] / nb["short"]["seconds"],
        "compile_s": startup["cold"]["first_simulate"],
        "cached_first_simulate_s": startup["cached"]["first_simulate"],
        "import_s": startup["cached"]["import"],
        "dt_for_1e-4": dt_for(study[2], 1e-4),
        "default_dt_rel_err": next(r["rel_err"] for r in study[2] if r["factor"] == 1),
        "c_std_dphi_rel_diff": (rel(cres[0]["full"]["std_dphi"], nb["rec0"]["std_dphi"])
                                if cres else None),
        "benchmark_wall_s": time.perf_counter() - t_start,
    }
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
