"""Benchmark of drillsim.orbits; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_orbits.py

In one run it measures

1. one orbit: Figure 11's stick-slip cycle (``Params.preset("fig11")``) by Newton's
   method from a simulation's guess (a run of 100 time units from the default start,
   made beforehand and not timed), with its six leading multipliers: wall time (best of
   3), Newton steps, runs of the section map, residual, time per run;
2. one period-2 orbit: Figure 11's case at omega0 = 3.8, where the stick-exit spacing
   alternates, by Newton's method on the section map iterated twice from a simulation's
   guess (a run of 1500 time units, not timed), with six multipliers: wall time (best
   of 3), runs, residual;
3. a 100-point continuation of the first orbit in omega0 (first step 0.01, bounds 3.5
   and 4.5): wall time, points, runs, the special points found;
4. random parameter draws (psi log-uniform in [30, 300], beta in [0.1, 0.8], lam in
   [1, 5], W0 / lam in [1.2, 1.9], omega0 in [2, 6]): from a run of 1500 time units,
   is there a stick-slip orbit (and if not, why), and if so its residual, and its exit
   spacings (at the best cyclic shift) and largest ``Theta'`` against the long run's.  The orbit is sought with
   as many stick exits per period as the long run repeats after (period-k,
   :attr:`~drillsim.orbits.Attractor.cycles`; 1 when it does not repeat).

Options: ``--quick`` (one repeat, a 20-point continuation, 3 draws; implies
``--no-write``), ``--no-write`` (print the section instead of writing it), ``--draws N``,
``--seed S``.  About two minutes on a 2-core machine; run it on a quiet machine.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

from drillsim import Params  # noqa: E402
from drillsim.model import simulate_fixed  # noqa: E402
from drillsim.orbits import (NoReturn, ShootingError, attractor, continue_orbit,  # noqa: E402
                             cycle_statistics, periodic_orbit)
from drillsim.orbits.findings import aligned_gap  # noqa: E402
from drillsim.orbits.section import FullSection  # noqa: E402

COMMAND = "python benchmarks/bench_orbits.py"
SECTION = "orbits"


def one_orbit(repeats):
    params = Params.preset("fig11")
    guess = simulate_fixed(params, t_end=100.0, record_every=0)
    best, orbit = R.best_of(lambda: periodic_orbit(params, guess=guess), repeats)
    start = time.perf_counter()
    runs = 20
    for _ in range(runs):
        FullSection(params).cross(orbit.profile)
    per_run = (time.perf_counter() - start) / runs
    return best, orbit, per_run


def period_two(repeats):
    params = Params.preset("fig11").replace(omega0=3.8)
    guess = simulate_fixed(params, t_end=1500.0, record_every=0)
    return R.best_of(lambda: periodic_orbit(params, guess=guess, cycles=2), repeats)


def continuation(orbit, points):
    start = time.perf_counter()
    branch = continue_orbit(orbit, "omega0", step=0.01, max_points=points, bounds=(3.5, 4.5))
    return time.perf_counter() - start, branch


def draw(rng):
    lam = rng.uniform(1.0, 5.0)
    return Params(n=6, psi=float(np.exp(rng.uniform(np.log(30.0), np.log(300.0)))),
                  beta=rng.uniform(0.1, 0.8), lam=lam, W0=lam * rng.uniform(1.2, 1.9),
                  omega0=rng.uniform(2.0, 6.0))


def random_draws(count, seed):
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(count):
        params = draw(rng)
        run = simulate_fixed(params, t_end=1500.0, record_every=0)
        row = {"params": params, "status": run.status}
        if run.status != "finished":
            row["outcome"] = f"the long run {run.status}"
            rows.append(row)
            continue
        measured = run.continue_to(t_end=1600.0, record_every=1)
        cycles = cycle_statistics(measured)
        row["long_spread"] = float(np.ptp(cycles.periods)) if cycles.periods.size else np.nan
        k = attractor(measured).cycles or 1
        row["k"] = k
        start = time.perf_counter()
        try:
            orbit = periodic_orbit(params, guess=run, cycles=k)
        except (NoReturn, ShootingError) as exc:
            row["outcome"] = f"{type(exc).__name__}: {str(exc).split(':')[0]}"
            row["seconds"] = time.perf_counter() - start
            rows.append(row)
            continue
        row["seconds"] = time.perf_counter() - start
        row["outcome"] = f"period-{k} orbit"
        row["residual"] = orbit.residual
        row["mu"] = abs(orbit.leading_multiplier)
        if cycles.periods.size:
            row["dT"] = aligned_gap(orbit.spacings, cycles.periods)
            row["dmax"] = abs(cycles.dtheta_max.max() - orbit.dtheta_max)
        rows.append(row)
    return rows


def body(info, quick, draws, seed):
    repeats = 1 if quick else 3
    t_orbit, orbit, per_run = one_orbit(repeats)
    t_two, two = period_two(repeats)
    t_cont, branch = continuation(orbit, 20 if quick else 100)
    rows = random_draws(draws, seed)
    lines = [
        "## Periodic orbits and continuation (drillsim.orbits)",
        "",
        R.stamp(info, COMMAND),
        "",
        "| measurement | value |",
        "| --- | --- |",
        f"| one orbit, Figure 11's case, Newton from a simulation's guess (best of {repeats}) "
        f"| {t_orbit:.3f} s ({orbit.iterations} Newton steps, {orbit.evaluations} runs of "
        f"the section map, residual {orbit.residual:.1e}) |",
        f"| one run of the section map (exit to exit, {orbit.period:.2f} time units) "
        f"| {1e3 * per_run:.2f} ms |",
        f"| one period-2 orbit, Figure 11's case at omega0 = 3.8, Newton on the map iterated "
        f"twice from a simulation's guess (best of {repeats}) | {t_two:.3f} s "
        f"({two.evaluations} runs of the iterated map, residual {two.residual:.1e}, "
        f"spacings {two.spacings[0]:.7f} and {two.spacings[1]:.7f}) |",
        f"| continuation in omega0, {len(branch.orbits)} points | {t_cont:.1f} s "
        f"({branch.runs} runs; {', '.join(f'{s.kind} at {s.value:.6g}' for s in branch.special)}) |",
        "",
        f"Random draws ({len(rows)}, seed {seed}; n = 6): from a run of 1500 time units,",
        "",
        "| psi | beta | lam | W0 | omega0 | long run: spread of the periods | outcome | "
        "residual | abs(mu_1) | exit spacings vs long run | max Theta' vs long run | time |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        p = row["params"]
        fmt = lambda key, spec: format(row[key], spec) if key in row else ""
        lines.append(f"| {p.psi:.1f} | {p.beta:.3f} | {p.lam:.3f} | {p.W0:.3f} | {p.omega0:.3f} "
                     f"| {fmt('long_spread', '.1e')} | {row['outcome']} | {fmt('residual', '.1e')} "
                     f"| {fmt('mu', '.4f')} | {fmt('dT', '.1e')} | {fmt('dmax', '.1e')} "
                     f"| {fmt('seconds', '.2f')} |")
    found = sum(r["outcome"].endswith("orbit") for r in rows)
    lines += ["", f"{found} of {len(rows)} draws have a stick-slip orbit (of the period the "
              "long run repeats after) that Newton's method finds from the run's state."]
    return "\n".join(lines)


def main(argv=None):
    return R.section_main(
        __doc__, SECTION, lambda info, a: body(info, a.quick, 3 if a.quick else a.draws, a.seed),
        argv, options=(("--draws", dict(type=int, default=12)),
                       ("--seed", dict(type=int, default=2009))))


if __name__ == "__main__":
    raise SystemExit(main())
