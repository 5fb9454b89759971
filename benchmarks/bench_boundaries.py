"""Benchmark of drillsim.boundaries; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_boundaries.py

In one run (serial, one process) it measures, on Figure 6's base in (omega0, W0)
(:func:`drillsim.boundaries.fig06_boundary`: the maps' runs, 300 revolutions each):

1. the bouncing onset at the 45 values of omega0 of Figure 21's grid, 1 to 12, to
   ``tol = 1e-4`` in W0: wall time, runs of the model, points found, and at omega0 =
   2, 4, 6, 8 the independent check (:func:`drillsim.boundaries.locate`: a scan of W0 from
   2 at 0.05, then bisection to 1e-4) with the difference of the two boundaries;
2. the same for the stick-slip boundary (stick or bounce) at the 11 values of omega0 of
   that grid from 3 to 5.5, checked at 3, 4 and 5.

Options: ``--quick`` (tol = 1e-3, the checks at 2 and 6 and at 4 only; implies
``--no-write``), ``--no-write`` (print the section instead of writing it).  About a
minute and a half on a 2-core machine.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

from drillsim import maps  # noqa: E402
from drillsim.boundaries import FIG06_W0_RANGE, fig06_boundary, locate  # noqa: E402

COMMAND = "python benchmarks/bench_boundaries.py"
SECTION = "boundaries"
#: Figure 21's columns of omega0 (45 values from 1 to 12), the map the curves are drawn over.
OMEGA0 = np.round(np.linspace(1.0, 12.0, 45), 10)


def measure(boundary, omega0, checks, tol):
    """The curve, its cost, and the independent check at each of ``checks``."""
    curve = fig06_boundary(boundary, omega0, tol=tol)
    rows = []
    for w in checks:
        start = time.perf_counter()
        _, lower, upper, above, runs = locate(
            maps.FIG06_BASE.replace(omega0=float(w)), boundary, y_range=FIG06_W0_RANGE,
            scan_step=0.05, tol=tol)
        i = int(np.flatnonzero(np.isclose(curve.x, w))[0])
        rows.append({"omega0": w, "tracked": (curve.lower[i], curve.upper[i]),
                     "check": (lower, upper), "above": str(above), "runs": runs,
                     "diff": 0.5 * (lower + upper) - curve.y[i],
                     "seconds": time.perf_counter() - start})
    return curve, rows


def curve_text(title, curve, rows):
    found = curve.status == "found"
    lines = [f"**{title}** ({curve.x.size} values of omega0 from {curve.x.min():g} to "
             f"{curve.x.max():g}, tol = {curve.tol:g}): **{curve.seconds:.1f} s**, "
             f"{int(curve.runs.sum())} runs ({curve.runs.sum() / curve.x.size:.1f} per point, "
             f"{curve.seconds / curve.runs.sum() * 1e3:.0f} ms per run); {int(found.sum())} "
             "points found"
             + (f", up to omega0 = {curve.x[found].max():g} (W0 = {curve.y[found][-1]:.4f})"
                if found.any() else "")
             + (f"; no boundary up to W0 = {FIG06_W0_RANGE[1]:g} at {int((~found).sum())} "
                "points" if (~found).any() else "") + ".",
             "",
             "| omega0 | tracked (lower, upper] | check (lower, upper] | above | difference | "
             "check runs | check time (s) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {r['omega0']:g} | ({r['tracked'][0]:.5f}, {r['tracked'][1]:.5f}] | "
                     f"({r['check'][0]:.5f}, {r['check'][1]:.5f}] | {r['above']} | "
                     f"{r['diff']:+.1e} | {r['runs']} | {r['seconds']:.1f} |")
    return "\n".join(lines)


def body(info, quick):
    tol = 1e-3 if quick else 1e-4
    bouncing = measure("bouncing", OMEGA0, (2.0, 6.0) if quick else (2.0, 4.0, 6.0, 8.0), tol)
    stick = measure("stick_slip", OMEGA0[(OMEGA0 >= 3.0) & (OMEGA0 <= 5.5)],
                    (4.0,) if quick else (3.0, 4.0, 5.0), tol)
    return "\n".join([
        "## Boundaries as curves: Figure 6's base in (omega0, W0)", "",
        R.stamp(info, COMMAND), "",
        "`drillsim.boundaries.fig06_boundary`, serial: secant prediction along omega0, "
        "bisection in W0 on the map's own cell run (300 revolutions, the map step). The "
        "check at fixed omega0 is `drillsim.boundaries.locate`: a scan of W0 up from 2 at "
        "0.05, then bisection to the same tol; the difference is check minus tracked "
        "(midpoints). docs/maps.md, \"The boundaries as curves\", says what the "
        "differences mean.", "",
        curve_text("Bouncing onset", *bouncing), "",
        curve_text("Stick-slip boundary (stick or bounce)", *stick)])


def main(argv=None):
    return R.section_main(__doc__, SECTION, lambda info, a: body(info, a.quick), argv)


if __name__ == "__main__":
    raise SystemExit(main())
