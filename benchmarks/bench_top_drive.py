"""Benchmark of the top drive (docs/control.md); writes its section of performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_top_drive.py [--grid 50] [--workers 2]

In ONE run it measures

1. the cost of a controlled run against the paper's (stiff) run of the same case, the
   Figure 11 case to ``t_end = 100``: at the fixed step ``default_dt`` (record_every=0
   and 1) and at the default tolerance, best of several repeats, interleaved;
2. a ``(kp, ki)`` map at the Figure 11 case's point (``j = 5``, ``kp`` and ``ki`` on
   logarithmic axes around the soft-torque tuning) by :func:`drillsim.sweep`, each cell
   from the paper's start and from the nearly stopped bit (``phi'(0) = -0.9 omega0``),
   100 bit revolutions at the map step, on ``--workers`` processes: the wall time, and
   the share of cells free of torsional stick over the window from both starts.

Options: ``--quick`` (a 6 x 6 map, one repeat), ``--no-write`` (print only).
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import drillsim  # noqa: E402
from drillsim import TopDrive  # noqa: E402

SECTION = "top_drive"
COMMAND = "python benchmarks/bench_top_drive.py"
FIG11 = drillsim.Params.preset("fig11")
INERTIA = 5.0
#: the map's cells: bit revolutions (the sweep's transient is a sixth of them) and starts
REVOLUTIONS = 100
STARTS = {"near_equilibrium": 1e-3, "nearly_stopped": -0.9}


def _timed(fn, repeats):
    return R.best_of(fn, repeats)[0]


def cost(repeats):
    """Times of the stiff and the soft-torque runs (interleaved), at a fixed step and a tol."""
    dt = drillsim.default_dt(FIG11)
    top = TopDrive.soft_torque(INERTIA)
    rows = []
    for label, kwargs in (("fixed step, record_every=0", dict(dt=dt, record_every=0)),
                          ("fixed step, record_every=1", dict(dt=dt)),
                          ("default tol = 1e-4", dict())):
        stiff = lambda: drillsim.simulate(FIG11, 100.0, **kwargs)           # noqa: E731
        controlled = lambda: drillsim.simulate(FIG11, 100.0, top_drive=top, **kwargs)  # noqa
        stiff(), controlled()          # compiled, warm
        t_s, t_c = [], []
        for _ in range(repeats):
            t_s.append(_timed(stiff, 1))
            t_c.append(_timed(controlled, 1))
        rows.append((label, min(t_s), min(t_c)))
    return rows


def gain_map(n, workers):
    """The map through :func:`drillsim.sweep` (the map step, ``REVOLUTIONS`` bit
    revolutions of which the first sixth is the transient), from both starts."""
    kps = 2.0 * np.sqrt(INERTIA) * np.logspace(-1.0, 1.0, n)
    kis = INERTIA * np.logspace(-1.5, 1.0, n)
    start = time.perf_counter()
    result = drillsim.sweep(FIG11, top_drive=TopDrive.pi(INERTIA, 1.0, 1.0), kp=kps, ki=kis,
                            starts=STARTS, revolutions=REVOLUTIONS, workers=workers,
                            progress=False)
    seconds = time.perf_counter() - start
    free = result.torsional_stick_fraction == 0.0
    return seconds, free, kps, kis


def body(info, quick, n, workers):
    repeats = 1 if quick else 5
    rows = cost(repeats)
    seconds, free, kps, kis = gain_map(n, workers)
    both = free.all(axis=2)
    lines = [
        "## The top drive (docs/control.md)",
        "",
        R.stamp(info, COMMAND),
        "",
        f"The Figure 11 case to t_end = 100, the paper's stiff drive against "
        f"`TopDrive.soft_torque({INERTIA:g})` (best of {repeats}, interleaved):",
        "",
        "| run | stiff | controlled | ratio |",
        "| --- | --- | --- | --- |",
    ]
    for label, t_s, t_c in rows:
        lines.append(f"| {label} | {1e3 * t_s:.1f} ms | {1e3 * t_c:.1f} ms | {t_c / t_s:.2f} |")
    lines += [
        "",
        f"A {n} x {n} `(kp, ki)` map at j = {INERTIA:g} (kp from {kps[0]:.3g} to {kps[-1]:.3g}, "
        f"ki from {kis[0]:.3g} to {kis[-1]:.3g}, logarithmic) by `drillsim.sweep` with the "
        f"top drive, each cell from the paper's start and from the nearly stopped bit, "
        f"{REVOLUTIONS} bit revolutions at the map step, on {workers} processes: "
        f"**{seconds:.1f} s** ({2 * n * n} runs, the pool's start included). Free of "
        f"torsional stick over the window: {free[..., 0].mean():.0%} of the cells from the "
        f"paper's start, {free[..., 1].mean():.0%} from the nearly stopped bit, "
        f"{both.mean():.0%} from both.",
    ]
    return "\n".join(lines)


def main(argv=None):
    return R.section_main(
        __doc__, SECTION,
        lambda info, a: body(info, a.quick, 6 if a.quick else a.grid, a.workers), argv,
        options=(("--grid", dict(type=int, default=50)), ("--workers", dict(type=int, default=2))))


if __name__ == "__main__":
    sys.exit(main())
