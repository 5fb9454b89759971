"""The tolerance's promise, checked: every run to a tolerance is within it, or warns.

Run from the repository root with the project's Python::

    python benchmarks/tolerance_check.py               # the panel and 40 fresh draws, ~2 min
    python benchmarks/tolerance_check.py --quick       # issue 21's case and 3 draws
    python benchmarks/tolerance_check.py --write       # also rewrite docs/numerics.md's block
    python benchmarks/tolerance_check.py --square-root-only --draws 300 --write
                                                       # the draws with square-root points

For the accuracy panel's cases (``accuracy_panel.panel_cases``: Figure 11, issue 21's
order-drop case ``Params(n=1, psi=10.52, ...)`` and 13-stick case, ..., at ``tol = 1e-4``
and ``1e-6``) and seeded random draws (``accuracy_panel.random_params``, at ``1e-4``;
with ``--square-root-only`` only the draws whose run at ``default_dt`` has square-root
points, ``drillsim.accuracy.square_root_points``, at both tolerances) it runs
``simulate(..., tol=tol)`` and measures

* the step chosen, the attempts, the estimate (the largest relative one), the
  observed orders of the summary values, whether a ``ToleranceWarning`` was given,
  the work of the search (the integration steps of all its runs, companions included:
  free of the machine's load) and its wall time (best of ``TIMING_REPEATS``);
* the TRUE error: the largest relative error of the summary values
  (``drillsim.accuracy.QUANTITIES``, relative as the estimate's) against a reference
  at a 16th of the chosen step, checked against the run at a 32nd (the reference is
  taken as converged when the two differ by at most ``tol / 20``; where they do not,
  the 32nd is the reference and the row is flagged);
* the verdict: **ok** when the true error is within ``tol`` or the run warned, a
  **silent miss** otherwise; and how far the estimate is above the true error.

The random draws use ``DRAW_SEED``, which was not looked at while the estimator's rules
for square-root points and unresolved sticks were written and its safety factor chosen
(the panel's seed 11 and the seeds 2112 and 777 were: 777 was the first fresh check,
and its draws with square-root points then joined the measurement of
``drillsim.accuracy.SQUARE_ROOT_SAFETY``).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402
import accuracy_panel as AP  # noqa: E402

import drillsim  # noqa: E402
from drillsim import Params, accuracy, driver  # noqa: E402

DOC = os.path.join(R.REPO, "docs", "numerics.md")
SECTION = "tolerance-check"
COMMAND = "python benchmarks/tolerance_check.py --write"
#: The draws: their number and seed (the accuracy panel's seed is 11; this one is fresh).
DRAWS = 40
DRAW_SEED = 4242
TOLERANCES = (accuracy.DEFAULT_TOL, 1e-6)
#: The reference's step (a fraction of the chosen one), and the check run's.
REF_DIVISOR, CHECK_DIVISOR = 16, 32
#: The tolerances at which issue 21's case is scanned, and its reference's step
#: (``default_dt`` divided by this).
SCAN_TOLERANCES = (3e-4, 2e-4, 1.5e-4, 1e-4, 7e-5, 5e-5, 3e-5, 2e-5, 1e-5, 5e-6, 2e-6, 1e-6)
SCAN_REF_DIVISOR = 512
#: The wall time of a search is the best of this many.
TIMING_REPEATS = 3


def true_error(case, run, tol):
    """``(error, of, converged)``: the true largest relative error of ``run``'s summary
    values against a run at ``dt / REF_DIVISOR``, and whether that reference agrees
    with the one at ``dt / CHECK_DIVISOR`` to ``tol / 20``."""
    fine = AP.values(case.run(dt=run.dt / REF_DIVISOR, record_every=0, time_limit=math.inf))
    finer = AP.values(case.run(dt=run.dt / CHECK_DIVISOR, record_every=0, time_limit=math.inf))
    self_error, _ = AP.largest(AP.relative_errors(fine, finer, case.params))
    converged = self_error <= tol / 20.0
    ref = fine if converged else finer
    err, of = AP.largest(AP.relative_errors(AP.values(run), ref, case.params))
    return err, of, converged


def counting_steps(fn):
    """``(fn(), steps)``: the accepted integration steps of every run ``fn`` made (the
    search's runs and companions: the work of a search, free of the machine's load)."""
    steps = []
    original = driver.simulate_with

    def counted(*args, **kwargs):
        result = original(*args, **kwargs)
        steps.append(result.stats.steps)
        return result
    driver.simulate_with = counted
    try:
        return fn(), sum(steps)
    finally:
        driver.simulate_with = original


def check(case, tol):
    """One row: the run to ``tol``, its estimate, its true error, the verdict."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run, steps = counting_steps(lambda: case.run(tol=tol))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", accuracy.ToleranceWarning)
        wall = AP.timed(lambda: case.run(tol=tol), TIMING_REPEATS)[0]
    warned = any(issubclass(w.category, accuracy.ToleranceWarning) for w in caught)
    est = run.error_estimate
    orders = [q.observed_order for q in est.quantities.values()]
    err, of, converged = true_error(case, run, tol)
    return {"case": case, "tol": tol, "dt": run.dt, "attempts": est.attempts,
            "estimate": est.value, "worst": est.worst, "orders": orders, "warned": warned,
            "true": err, "true_of": of, "converged": converged, "wall": wall, "steps": steps,
            "ok": err <= tol or warned, "note": est.note}


def scan_rows(case, tolerances):
    """Issue 21's case at each of ``tolerances``, against one reference: the run at
    ``default_dt / SCAN_REF_DIVISOR``, checked against the one at twice its step."""
    d0 = drillsim.default_dt(case.params)
    ref = AP.values(case.run(dt=d0 / SCAN_REF_DIVISOR, record_every=0, time_limit=math.inf))
    check_run = AP.values(case.run(dt=2 * d0 / SCAN_REF_DIVISOR, record_every=0))
    self_error, _ = AP.largest(AP.relative_errors(check_run, ref, case.params))
    rows = []
    for tol in tolerances:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            run, steps = counting_steps(lambda tol=tol: case.run(tol=tol, record_every=0))
        est = run.error_estimate
        err, of = AP.largest(AP.relative_errors(AP.values(run), ref, case.params))
        warned = any(issubclass(w.category, accuracy.ToleranceWarning) for w in caught)
        rows.append({"case": case, "tol": tol, "dt": run.dt, "attempts": est.attempts,
                     "estimate": est.value, "worst": est.worst, "warned": warned,
                     "orders": [q.observed_order for q in est.quantities.values()],
                     "true": err, "true_of": of, "converged": self_error <= min(tolerances) / 20,
                     "wall": math.nan, "steps": steps, "ok": err <= tol or warned})
    return rows, self_error


def fmt_orders(orders):
    finite = [o for o in orders if o == o]
    if not finite:
        return "none seen"
    lo, hi = min(finite), max(finite)
    return f"{lo:.2f}" if hi - lo < 0.005 else f"{lo:.2f}-{hi:.2f}"


def table(rows):
    out = ["| case | tol | dt | attempts | estimate | true error | estimate / true | "
           "observed orders | warned | verdict | steps | wall |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        ratio = r["estimate"] / r["true"] if r["true"] > 0 else math.inf
        verdict = "ok" if r["ok"] else "**silent miss**"
        flag = "" if r["converged"] else " (ref. not converged)"
        out.append(f"| {r['case'].name} | {r['tol']:g} | {r['dt']:.4g} | {r['attempts']} | "
                   f"{r['estimate']:.2g} | {r['true']:.2g}{flag} | {ratio:.3g} | "
                   f"{fmt_orders(r['orders'])} | {'yes' if r['warned'] else 'no'} | "
                   f"{verdict} | {r['steps']} | {1e3 * r['wall']:.0f} ms |".replace(
                       "| nan ms |", "| |"))
    return out


def summary(label, rows):
    misses = [r for r in rows if not r["ok"]]
    ratios = [r["estimate"] / r["true"] for r in rows
              if r["true"] > 0 and math.isfinite(r["estimate"])]
    within = sum(r["true"] <= r["tol"] for r in rows)
    line = (f"- **{label}**: {len(rows)} runs, {within} within tol, "
            f"{sum(r['warned'] for r in rows)} warned, **{len(misses)} silent misses**")
    if ratios:
        line += (f"; estimate / true error: median {statistics.median(ratios):.3g}, "
                 f"smallest {min(ratios):.3g}, largest {max(ratios):.3g}, "
                 f"{sum(x >= 10 for x in ratios)} at 10 or more")
    wall = sum(r["wall"] for r in rows)
    line += (f"; the searches made {sum(r['steps'] for r in rows)} steps in all"
             + (f" ({1e3 * wall:.0f} ms)" if wall == wall else ""))
    lines = [line + "."]
    for r in misses:
        lines.append(f"  - silent miss: {r['case'].name} at tol = {r['tol']:g}: true error "
                     f"{r['true']:.3g} ({r['true_of']}), estimate {r['estimate']:.3g} "
                     f"({r['worst']}), observed orders {fmt_orders(r['orders'])}")
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="issue 21's case and 3 draws")
    ap.add_argument("--write", action="store_true", help="rewrite docs/numerics.md's block")
    ap.add_argument("--draws", type=int, default=None, help=f"random draws (default {DRAWS})")
    ap.add_argument("--seed", type=int, default=DRAW_SEED, help=f"their seed ({DRAW_SEED})")
    ap.add_argument("--square-root-only", action="store_true",
                    help="only the draws with square-root points (at default_dt), at both "
                         "tolerances; no panel")
    args = ap.parse_args(argv)
    t_start = time.perf_counter()
    drillsim.simulate(Params.preset("fig11"), 0.01)          # compile or load the kernels
    panel = AP.panel_cases()
    if args.quick:
        panel = [c for c in panel if c.name.startswith("issue 11: order")]
    count = args.draws if args.draws is not None else (3 if args.quick else DRAWS)
    draws = AP.draw_cases(count, args.seed)
    draw_tolerances = TOLERANCES[:1]
    if args.square_root_only:
        panel, draw_tolerances = [], TOLERANCES
        draws = [c for c in draws if accuracy.square_root_points(
            c.run(dt=drillsim.default_dt(c.params))) > 0]
    panel_rows, draw_rows = [], []
    for case in panel:
        for tol in TOLERANCES:
            AP.log(f"{case.name}, tol = {tol:g} ...")
            panel_rows.append(check(case, tol))
    for case in draws:
        for tol in draw_tolerances:
            AP.log(f"{case.name}, tol = {tol:g} ...")
            draw_rows.append(check(case, tol))
    info = R.machine_info()
    command = COMMAND if not args.square_root_only else (
        f"python benchmarks/tolerance_check.py --square-root-only --draws {count} "
        f"--seed {args.seed} --write")
    body = [R.stamp(info, command), "", f"True errors against a run at a {REF_DIVISOR}th of "
            f"the chosen step, checked against a {CHECK_DIVISOR}nd.", ""]
    if panel_rows:
        body += table(panel_rows) + [""]
    which = (f"the {len(draws)} of {count} random draws with square-root points (at "
             "`default_dt`)" if args.square_root_only else f"{count} random draws")
    body += [f"{which[0].upper()}{which[1:]} (seed {args.seed}, `accuracy_panel.random_params`, t_end = "
             f"{AP.DRAW_T_END:g}) at tol = {', '.join(f'{t:g}' for t in draw_tolerances)}:", ""]
    body += table(draw_rows) + [""]
    if not args.square_root_only:
        AP.log("issue 21's case at tolerances from 3e-4 to 1e-6 ...")
        drop = next(c for c in AP.panel_cases() if c.name.startswith("issue 11: order"))
        scanned, self_error = scan_rows(drop, SCAN_TOLERANCES)
        body += [f"Issue 21's case at {len(scanned)} tolerances (reference: `default_dt / "
                 f"{SCAN_REF_DIVISOR}`, {self_error:.1e} from the run at twice its step):", ""]
        body += table(scanned) + [""]
        body += summary("issue 21's case, tolerances 3e-4 to 1e-6", scanned)
    body += (summary("panel", panel_rows) if panel_rows else []) + summary("random draws",
                                                                            draw_rows)
    body += ["", f"_The whole run took {time.perf_counter() - t_start:.0f} s._"]
    text = "\n".join(body) + "\n"
    print(text)
    if args.write and not args.quick:
        section = SECTION + ("-square-root" if args.square_root_only else "")
        R.replace_section(section, text, None, path=DOC)
        AP.log(f"wrote the '{section}' block of {os.path.relpath(DOC, R.REPO)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
