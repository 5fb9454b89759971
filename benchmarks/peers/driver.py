"""The peer benchmark: plan, interleaved measurement, errors, ratios, figures, section.

Used by ``benchmarks/bench_peers.py`` (the one documented command); see that script for
what is measured.  The plan is a list of :class:`Job` (one method at one setting on one
case); :func:`measure` runs the jobs round-robin across methods, repeats the cheap ones
and keeps the best wall time, so that load from other processes hits every method alike.
matplotlib is imported only by the two figure functions.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
import shutil
import sys
import time

import numpy as np

import drillsim

from . import common
from .common import PeerRun

#: Error levels at which the speed-ups are read off the work-precision curves.
LEVELS = (1e-3, 1e-5)

#: Window of the Figure 11 run shown in the artifact figure (a torsional stick at
#: 98.3 - 99.0 and axial stick-slip; inside the last 8 time units, so JiTCDDE's kept past
#: covers it).
WINDOW_STICK = (97.6, 99.6)
WINDOW_AXIAL = (95.0, 96.2)
#: The settings whose trajectories the artifact figure shows.
TRACE_NUMPY_FACTOR = 1.0
TRACE_SCIPY_RTOL = 1e-8
TRACE_JITCDDE = ((100.0, 1e-8), (1e4, 1e-6))

STYLE = {
    "drillsim": dict(color="k", marker="o", lw=2.0),
    "numpy": dict(color="tab:orange", marker="s"),
    "scipy": dict(color="tab:blue", marker="^"),
    "jitcdde": dict(color="tab:green", marker="D"),
    "ddeint": dict(color="tab:red", marker="v"),
}


@dataclasses.dataclass
class Job:
    case: str
    family: str          # drillsim, numpy, scipy, jitcdde, ddeint
    curve: str           # label of the work-precision curve
    knob: float
    run: object          # callable -> PeerRun
    result: PeerRun | None = None
    best: float = math.inf
    repeats: int = 0


# ------------------------------------------------------------------ availability

def availability() -> dict:
    """``{family: None or the reason it is skipped}`` for the optional peers."""
    out = {"drillsim": None, "numpy": None, "scipy": None}
    for family, module in (("jitcdde", "jitcdde"), ("ddeint", "ddeint")):
        try:
            importlib.import_module(module)
            out[family] = None
        except Exception as exc:  # noqa: BLE001 - any import failure: skip with the reason
            out[family] = f"`import {module}` failed ({type(exc).__name__}: {exc}); " \
                          "install the `bench` extra: `pip install -e .[bench]`"
    if out["jitcdde"] is None and not (shutil.which("cc") or shutil.which("gcc")):
        out["jitcdde"] = "no C compiler on PATH (JiTCDDE compiles its right-hand side)"
    return out


def versions() -> dict:
    out = {"python": sys.version.split()[0]}
    for mod in ("numpy", "scipy", "numba", "jitcdde", "symengine", "chspy", "ddeint",
                "matplotlib"):
        try:
            m = importlib.import_module(mod)
            out[mod] = getattr(m, "__version__", None)
            if out[mod] is None:
                from importlib.metadata import version
                out[mod] = version(mod)
        except Exception:  # noqa: BLE001
            out[mod] = None
    out["drillsim"] = drillsim.__version__ if hasattr(drillsim, "__version__") else None
    return out


# ------------------------------------------------------------------ drillsim as a "peer"

def drillsim_run(c: common.Case, dt: float, trace=False) -> PeerRun:
    p = c.params
    t0 = time.perf_counter()
    r = drillsim.simulate(p, t_end=c.t_end, dt=dt, dphi0=c.dphi0,
                          record_every=1 if trace else 0)
    seconds = time.perf_counter() - t0
    s = r.summary()
    tr = None
    if trace:
        tr = {"t": r.t, "du": r.du, "dphi": r.dphi, "g": r.g, "delta": r.delta}
    return PeerRun("drillsim", f"dt = {dt:.3g}", dt, s["std_dphi"], s["t_bounce"], seconds,
                   status=s["status"], work={"steps": s["steps"], "events": s["events"]},
                   trace=tr)


# ------------------------------------------------------------------ the plan

def plan(quick=False, skip=()) -> list[Job]:
    """The jobs of the benchmark (``quick``: a few per method, for a smoke run)."""
    from . import numpy_rk4, scipy_events

    jobs = []
    avail = availability()
    for cname in ("fig11", "bouncing"):
        c = common.case(cname)
        p = c.params
        dt0 = drillsim.default_dt(p)
        bounce = c.metric == "t_bounce"
        if cname == "fig11":
            ds_f = (16, 12, 8, 6, 4, 3, 2, 1.5, 1, 0.5)
            np_f = (8, 4, 2, 1, 0.5, 0.25)
            sc_tol = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10)
            jit = {100.0: (1e-3, 1e-4, 1e-5, 1e-6, 1e-8), 1e3: (1e-4, 1e-6, 1e-8),
                   1e4: (1e-4, 1e-6)}
            dde_steps = (8e-3,)     # 48 s already: the history costs O(N^2)
        else:
            ds_f = (24, 16, 12, 8, 6, 4, 3, 2, 1.5, 1, 0.5)
            np_f = (8, 4, 2, 1, 0.5, 0.25, 0.125, 0.0625)
            sc_tol = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11)
            jit = {100.0: (1e-3, 1e-5, 1e-7, 1e-9), 1e3: (1e-5, 1e-7, 1e-9),
                   1e4: (1e-5, 1e-7, 1e-9), 1e5: (1e-7, 1e-9)}
            dde_steps = (4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4)
        if quick:
            ds_f, np_f, sc_tol = ds_f[2::4], np_f[:2], sc_tol[:2]
            jit = {100.0: (1e-4,)}
            dde_steps = dde_steps[:1] if cname == "bouncing" else ()
        for f in ds_f:
            dt = f * dt0
            if dt < p.tau_n0 / 4:
                jobs.append(Job(cname, "drillsim", "drillsim", dt,
                                lambda c=c, dt=dt: drillsim_run(c, dt)))
        if "numpy" not in skip:
            for f in np_f:
                jobs.append(Job(cname, "numpy", "numpy fixed-step RK4", f * dt0,
                                lambda c=c, dt=f * dt0: numpy_rk4.simulate(c.params, c.t_end,
                                                                           dt, c.dphi0)))
        if "scipy" not in skip:
            for tol in sc_tol:
                jobs.append(Job(cname, "scipy", "solve_ivp (RK45) + events", tol,
                                lambda c=c, tol=tol: scipy_events.simulate(c.params, c.t_end,
                                                                           tol, c.dphi0)))
        if avail["jitcdde"] is None and "jitcdde" not in skip:
            from . import jitcdde_smooth
            for k, tols in jit.items():
                for tol in tols:
                    trace = None
                    if cname == "fig11" and (k, tol) in TRACE_JITCDDE:
                        trace = np.linspace(WINDOW_AXIAL[0], WINDOW_STICK[1], 3001)
                    jobs.append(Job(cname, "jitcdde", f"JiTCDDE, k = {k:g}", tol,
                                    lambda c=c, k=k, tol=tol, trace=trace, b=bounce:
                                    jitcdde_smooth.simulate(c.params, c.t_end, tol, c.dphi0,
                                                            k_a=k, k_r=k, bounce=b,
                                                            trace_times=trace)))
        if avail["ddeint"] is None and "ddeint" not in skip:
            from . import ddeint_smooth
            for step in dde_steps:
                jobs.append(Job(cname, "ddeint", "ddeint, k = 100", step,
                                lambda c=c, step=step, b=bounce:
                                ddeint_smooth.simulate(c.params, c.t_end, step, c.dphi0,
                                                       bounce=b, trace=c.name == "fig11")))
    return jobs


# ------------------------------------------------------------------ measurement

def measure(jobs, rounds=3, cheap=1.0, log=print):
    """Run the jobs round-robin across methods; repeat those faster than ``cheap`` s.

    Round 1 runs every job once; rounds 2.. repeat only the cheap ones (those under
    20 ms five times per round).  Within a round the jobs are ordered so that
    consecutive jobs belong to different methods.
    """
    order = _interleaved(jobs)
    for rnd in range(rounds):
        for j in order:
            if rnd > 0 and not (j.best < cheap and j.result is not None
                                and j.result.status != "failed"):
                continue
            inner = 5 if j.best < 0.02 else 1   # sub-20-ms runs: best of 5 per round
            res = None
            for _ in range(inner):
                try:
                    got = j.run()
                except Exception as exc:  # noqa: BLE001 - a peer failing is a result
                    got = PeerRun(j.curve, "", j.knob, None, None, math.inf, status="failed",
                                  message=f"{type(exc).__name__}: {exc}")
                j.repeats += 1
                if res is None or got.seconds < res.seconds:
                    res = got
            if j.result is None:
                j.result = res
                if rnd == 0:
                    log(f"  {j.case:8s} {j.curve:28s} {j.knob:9.3g}  {res.seconds:8.3f} s  "
                        f"{res.status}")
            if res.seconds < j.best:
                j.best = res.seconds
            j.result.seconds = j.best
    return jobs


def _interleaved(jobs):
    by_family = {}
    for j in jobs:
        by_family.setdefault((j.case, j.family), []).append(j)
    lists = list(by_family.values())
    out = []
    i = 0
    while any(i < len(lst) for lst in lists):
        for lst in lists:
            if i < len(lst):
                out.append(lst[i])
        i += 1
    return out


# ------------------------------------------------------------------ analysis

def curves(jobs, refs):
    """``{case: {curve: [(seconds, error, job), ...]}}`` sorted by the knob."""
    out = {}
    for j in jobs:
        c = common.case(j.case)
        err = math.inf
        if j.result is not None and j.result.status != "failed":
            err = common.relative_error(j.result.value(c.metric), refs[j.case]["value"])
        out.setdefault(j.case, {}).setdefault(j.curve, []).append((j.result.seconds, err, j))
    return out


def ratios(cv):
    """Wall time at each error level for every curve, and the speed-up of drillsim."""
    table = {}
    for cname, per in cv.items():
        base = {}
        for E in LEVELS:
            base[E] = common.log_interp_time([(s, e) for s, e, _ in per["drillsim"]], E)
        rows = {}
        for curve, pts in per.items():
            row = {}
            for E in LEVELS:
                sec, how = common.log_interp_time([(s, e) for s, e, _ in pts], E)
                b, bhow = base[E]
                row[E] = {"seconds": sec, "how": how,
                          "ratio": (sec / b) if (sec is not None and b) else None,
                          "ratio_is_bound": how == "below range" or bhow == "below range"}
            rows[curve] = row
        table[cname] = rows
    return table


FAMILY_ORDER = ("drillsim", "numpy", "scipy", "jitcdde", "ddeint")


def curve_order(cv):
    """Curves in a fixed order: drillsim, the numpy loop, solve_ivp, JiTCDDE by k, ddeint."""
    seen = {}
    for per in cv.values():
        for curve, pts in per.items():
            fam = pts[0][2].family
            k = float(curve.split("=")[1]) if fam == "jitcdde" else 0.0
            seen[curve] = (FAMILY_ORDER.index(fam), k)
    return sorted(seen, key=lambda c: seen[c])


def to_records(jobs):
    """The jobs without their callables (picklable), for ``--replot``."""
    return [Job(j.case, j.family, j.curve, j.knob, None, j.result, j.best, j.repeats)
            for j in jobs]


def best_errors(cv):
    """Smallest error each curve reaches (its saturation level for the smooth peers)."""
    return {cname: {curve: min(e for _, e, _ in pts) for curve, pts in per.items()}
            for cname, per in cv.items()}


# ------------------------------------------------------------------ figures

def figure_work_precision(cv, refs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12.5, 5.8))
    for ax, cname in zip(axes, ("fig11", "bouncing")):
        c = common.case(cname)
        per = cv.get(cname, {})
        for curve, pts in per.items():
            ok = [(j.knob, s, e) for s, e, j in pts if math.isfinite(e) and e > 0 and
                  math.isfinite(s)]
            if not ok:
                continue
            family = pts[0][2].family
            st = dict(STYLE[family])
            if family == "jitcdde":
                k = float(curve.split("=")[1])
                st["alpha"] = 0.45 + 0.55 * min(1.0, math.log10(k) / 5.0)
                st["marker"] = {100.0: "D", 1e3: "d", 1e4: "P", 1e5: "X"}.get(k, "D")
            _, s, e = zip(*sorted(ok))
            ax.loglog(s, e, label=curve, ms=5, **st)
        for E in LEVELS:
            ax.axhline(E, color="0.6", lw=0.8, ls=":")
        ax.set_xlabel("wall time per run [s]")
        ax.set_ylabel("relative error of " + ("std_dphi" if c.metric == "std_dphi"
                                              else "the bouncing time"))
        ax.set_title(c.title, fontsize=10)
        ax.grid(True, which="major", alpha=0.3)
    handles, labels = {}, []
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in handles:
                handles[lab] = h
                labels.append(lab)
    fig.legend([handles[lab] for lab in labels], labels, loc="lower center", ncol=5,
               fontsize=8.5, frameon=False)
    fig.suptitle("Work-precision: drillsim against the DDE tools a user would pick "
                 "(reference: drillsim at default_dt/40; dotted: 1e-3 and 1e-5)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0.09, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure_artifacts(traces, floor, path):
    """What the peers get wrong: stick phases and the set-valued friction; the floor."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12.5, 8.4))
    (a, b), (cc, d) = axes
    order = [k for k in traces]

    def sel(tr, lo, hi):
        t = np.asarray(tr["t"])
        m = (t >= lo) & (t <= hi)
        return {k: np.asarray(v)[m] for k, v in tr.items()
                if np.ndim(v) and len(v) == len(t)}

    p = common.case("fig11").params
    for label in order:
        fam, tr = traces[label]
        st = dict(STYLE[fam])
        st.pop("marker")
        st["lw"] = 1.6 if fam == "drillsim" else 1.1
        w = sel(tr, *WINDOW_STICK)
        ls = "-" if "1e+04" not in label and "10000" not in label else "--"
        a.plot(w["t"], p.omega0 + w["dphi"], label=label, ls=ls, **st)
        cc.plot(w["t"], p.v0 + w["du"], label=label, ls=ls, **st)
        w2 = sel(tr, *WINDOW_AXIAL)
        if fam == "numpy" and "t_stage" in tr:
            ts, gs = np.asarray(tr["t_stage"]), np.asarray(tr["g_stage"])
            m = (ts >= WINDOW_AXIAL[0]) & (ts <= WINDOW_AXIAL[1])
            b.plot(ts[m], gs[m], ".", ms=2.5, color=st["color"], zorder=5,
                   label=label + " (every RK4 stage)")
        else:
            b.plot(w2["t"], w2["g"], label=label, ls=ls, **st)
    for ax in (a, cc):   # symlog: the creep of the smooth law shows, drillsim's 0 stays 0
        ax.set_yscale("symlog", linthresh=1e-6)
        ax.grid(True, alpha=0.3)
    a.axhline(0.0, color="0.5", lw=0.6)
    a.set_title("torsional stick (Figure 11, t = 98.3 - 99.0 in drillsim): bit speed "
                "Theta' (symlog)", fontsize=9.5)
    a.set_xlabel("tau")
    a.set_ylabel("Theta' = omega0 + phi'")
    cc.axhline(0.0, color="0.5", lw=0.6)
    cc.set_title("same window: axial speed X' (symlog; exactly 0 in every stick of the "
                 "set-valued model)", fontsize=9.5)
    cc.set_xlabel("tau")
    cc.set_ylabel("X' = v0 + u'")
    b.set_title("axial stick-slip: lost contact share g = 1 - c (set-valued in [0, 1] "
                "while X' = 0)", fontsize=9.5)
    b.set_xlabel("tau")
    b.set_ylabel("g")
    b.set_ylim(-0.05, 1.6)
    a.legend(fontsize=7.5, loc="upper right")
    b.legend(fontsize=7.5, loc="upper center", ncol=2)
    # the saturation of the regularised peers against the steepness k
    for cname, mk in (("fig11", "D"), ("bouncing", "o")):
        ks = sorted(k for k in floor.get(cname, {}))
        if not ks:
            continue
        d.loglog(ks, [floor[cname][k] for k in ks], marker=mk, color="tab:green",
                 label=f"JiTCDDE, {common.case(cname).title.split(':')[0]}: "
                       "smallest error over its tolerances")
        k0 = ks[0]
        d.loglog(ks, [floor[cname][k0] * k0 / k for k in ks], color="0.6", ls=":", lw=1)
    d.set_xlabel("steepness k of the smooth law (width v0/k in X', omega0/k in Theta')")
    d.set_ylabel("relative error against drillsim's reference")
    d.set_title("regularisation floor: the smooth peers converge to another model "
                "(dotted: slope -1)", fontsize=9.5)
    d.legend(fontsize=7.5, loc="lower left")
    d.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
