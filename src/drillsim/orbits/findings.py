"""The statements of ``docs/orbits.md`` beyond period one, each a named claim measured afresh.

Each function of :data:`FINDINGS` computes one :class:`~drillsim.claims.Claim`: what the
page states (its ``paper`` field quotes the page, these are findings beyond the paper),
what drillsim measures now, and whether they agree.  The tests assert them
(``tests/test_orbits_findings.py``), so the page cannot drift from the code.  The long
runs are at the fixed step :func:`drillsim.default_dt`, from the paper's start
(``phi'(0) = 1e-3 omega0``) unless stated, settled ``SETTLE`` time units and measured
over ``MEASURE``.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from ..claims import Claim, Verdict
from ..model import simulate_fixed
from ..params import Params
from .attractors import STOPPED, attractors
from .continuation import continue_orbit
from .measure import attractor
from .shooting import periodic_orbit
from .switching import doubled_branch

if TYPE_CHECKING:
    from collections.abc import Sequence
    from ..result import SimulationResult
    from .shooting import PeriodicOrbit

__all__ = ["FINDINGS", "SLOW", "finding", "verdict", "FIG11", "FIG13", "SETTLE", "MEASURE",
           "long_run", "exit_spacings", "aligned_gap", "measured_decay"]

#: Figure 11's case and Figures 12-13's (as in :mod:`drillsim.figures.orbits`).
FIG11 = Params.preset("fig11")
FIG13 = Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0)
#: Settling and measuring time of the long runs.
SETTLE, MEASURE = 1500.0, 200.0


def long_run(params: Params, kick: float = 1e-3, settle: float = SETTLE,
             measure: float = MEASURE) -> tuple:
    """``(settled run, measured run)``: ``settle`` time units from ``phi'(0) = kick omega0``, then ``measure`` recorded."""
    run = simulate_fixed(params, t_end=settle, dphi0=kick * params.omega0, record_every=0)
    return run, run.continue_to(t_end=settle + measure, record_every=1)


def exit_spacings(result: SimulationResult, kind: str = "torsional_slip") -> np.ndarray:
    """Spacing of the successive events ``kind`` of ``result`` (stick exits by default)."""
    return np.diff([t for t, k in result.events if k == kind])


def aligned_gap(orbit_spacings: np.ndarray, measured: np.ndarray) -> float:
    """Largest difference between a period's spacings and a run's, at the best cyclic shift."""
    k = orbit_spacings.size
    rows = measured[: k * (measured.size // k)].reshape(-1, k)
    return float(min(np.max(np.abs(rows - np.roll(orbit_spacings, -s)))
                     for s in range(k)))


def measured_decay(orbit: PeriodicOrbit, eps: float = 1e-3, periods: int = 16, settled: float = 1e-3,
                   floor: float = 1e-7) -> float:
    """The leading multiplier of ``orbit`` (real) measured in a run started off it.

    The profile is scaled by ``1 + eps``; the deviations ``d_i`` of the successive
    periods (every ``orbit.cycles`` stick exits) from the orbit's then decay like the
    powers of the multipliers.  Once the small ones have died out the ratio
    ``d_{i+1} / d_i`` is the leading one: the first ratio within ``settled`` of the one
    before is returned, using only deviations above ``floor`` (100 times the cycle-to-
    cycle noise of a settled run's period).  NaN when none settles.
    """
    trace = dataclasses.replace(orbit.trace, x=orbit.trace.x * (1.0 + eps))
    state0, history = trace.history(orbit.params)
    run = simulate_fixed(orbit.params, t_end=periods * orbit.period, state0=state0,
                         history=history, dt=orbit.dt, record_every=0)
    exits = np.array([t for t, k in run.events if k == "torsional_slip"])
    ends = np.concatenate([[0.0], exits[orbit.cycles - 1::orbit.cycles]])
    d = np.diff(ends) - orbit.period
    ratios = [d[i + 1] / d[i] for i in range(d.size - 1) if abs(d[i + 1]) > floor]
    for before, ratio in zip(ratios, ratios[1:]):
        if abs(ratio - before) < settled:
            return float(ratio)
    return float("nan")


def _period_k(omega0, k):
    params = FIG11.replace(omega0=omega0)
    settled, measured = long_run(params)
    cycles = attractor(measured).cycles
    orbit = periodic_orbit(params, guess=settled, cycles=k)
    spacings = exit_spacings(measured)
    gap = aligned_gap(orbit.spacings, spacings)
    period_gap = abs(orbit.period - np.sum(spacings[:k]))
    shown = ", ".join(f"{s:.7f}" for s in orbit.spacings)
    return Claim(
        f"period-{k}-at-{omega0:g}", f"omega0 = {omega0:g}: the long run's stick-exit "
        f"spacing, and the period-{k} orbit by Newton from it",
        paper=f"docs/orbits.md: period-{k} stick-slip (the spacing repeats every {k} exits)",
        measured=(f"run repeats every {cycles} exits; orbit spacings {shown}, "
                  f"{gap:.1e} from the run's; period {orbit.period:.8f} "
                  f"({period_gap:.1e} from {k} spacings); |mu_1| = "
                  f"{abs(orbit.leading_multiplier):.4f}"),
        tolerance="the run repeats every k exits, and spacings within 1e-6",
        holds=bool(cycles == k and gap < 1e-6 and orbit.stable), value=gap)


def _multiplier_period_k(omega0, k):
    params = FIG11.replace(omega0=omega0)
    settled, _ = long_run(params)
    orbit = periodic_orbit(params, guess=settled, cycles=k)
    mu = orbit.leading_multiplier
    return Claim.compare(
        f"multiplier-period-{k}-at-{omega0:g}", f"omega0 = {omega0:g}: leading multiplier of "
        f"the period-{k} orbit (Jacobian of P^{k}) against the decay measured in a run",
        paper=f"docs/orbits.md: {mu.real:.4f} from the Jacobian",
        value=measured_decay(orbit), target=float(np.real(mu)), abs=3e-3)


def _irregular_at_4_3():
    _, measured = long_run(FIG11.replace(omega0=4.3))
    spacings = exit_spacings(measured)
    spread = float(np.ptp(spacings) / np.mean(spacings))
    cycles = attractor(measured).cycles
    return Claim("irregular-at-4.3", "omega0 = 4.3: the long run's stick-exit spacing",
                 paper="docs/orbits.md: irregular, repeating for no k <= 8",
                 measured=f"repeats every {cycles} exits (0: none); spread "
                          f"{100 * spread:.2f} % of the mean",
                 tolerance="no k <= 8, spread above 0.1 %",
                 holds=bool(cycles == 0 and spread > 1e-3), value=spread)


def _coexistence_at_1():
    atlas = attractors(FIG11, "omega0", [1.0, 1.1], seeds=0)
    here = atlas.at(1.0)
    reached = {f.kind: f.starts for f in here}
    holds = (set(reached) == {"period-2", "oscillation"} and "stopped" in reached["period-2"]
             and {"up", "down", "paper"} <= set(reached["oscillation"]))
    return Claim("coexistence-at-1", "omega0 = 1: the attractors reached from the sweeps, the "
                 "paper's start and the nearly stopped bit",
                 paper="docs/orbits.md: a period-2 stick-slip from the nearly stopped bit, "
                       "an oscillation without stick from the sweeps and the paper's start",
                 measured="; ".join(f"{k} from {', '.join(s)}" for k, s in reached.items()),
                 tolerance="exactly these two, from these starts", holds=bool(holds),
                 value=float(len(here)))


def _period_2_at_1():
    params = FIG11.replace(omega0=1.0)
    settled, measured = long_run(params, kick=STOPPED, settle=300.0, measure=150.0)
    orbit = periodic_orbit(params, guess=settled, cycles=2)
    entries = [t for t, k in orbit.orbit.events if k == "torsional_stick"]
    first = entries[1] - entries[0]
    spacings = np.sort([first, orbit.period - first])
    target = np.array([6.0062944, 6.1570537])
    gap = float(np.max(np.abs(spacings - target)))
    return Claim.bound(
        "period-2-at-1", "omega0 = 1, from the nearly stopped bit: the stick-entry spacings "
        "of the period-2 orbit (Newton, cycles=2)",
        paper="docs/orbits.md: 6.1570537 and 6.0062944 (long run)", value=gap, upper=1e-6,
        measured=f"{spacings[1]:.7f} and {spacings[0]:.7f} ({gap:.1e} off)")


def _doubling_fig13():
    params = FIG13.replace(omega0=1.945)
    orbit = periodic_orbit(params)
    branch = continue_orbit(orbit, "omega0", step=0.002, bounds=(1.94, 1.96), max_points=20)
    point = next(s for s in branch.special if s.kind == "period_doubling")
    last = doubled_branch(branch, point, step=0.002, max_points=12).orbits[-1]
    settled, measured = long_run(last.params, settle=3000.0)
    simulated = periodic_orbit(last.params, guess=settled, cycles=2)
    gap = aligned_gap(last.spacings, simulated.spacings)
    run_gap = aligned_gap(last.spacings, exit_spacings(measured))
    return Claim.bound(
        "doubling-fig13", "Figures 12-13's case: the period doubling that ends the window "
        "below 1.953, and the doubled branch's orbit against Newton from a long run",
        paper="docs/orbits.md: a period doubling at 1.9527, the period-2 branch beyond it",
        value=gap, upper=1e-7,
        measured=(f"doubling at {point.value:.5f}; the branch's period-2 orbit at omega0 = "
                  f"{last.params.omega0:.6f} (spacings "
                  f"{', '.join(f'{s:.6f}' for s in last.spacings)}, |mu_1| = "
                  f"{abs(last.leading_multiplier):.3f}) is {gap:.1e} from the orbit Newton "
                  f"finds from the run; the run itself, still converging at that multiplier, "
                  f"{run_gap:.1e} after 3000 time units"))


#: Each finding's name, and the function that measures its :class:`~drillsim.claims.Claim`.
FINDINGS = {
    "period-2-at-3.4": lambda: _period_k(3.4, 2),
    "period-2-at-3.8": lambda: _period_k(3.8, 2),
    "period-2-at-4.75": lambda: _period_k(4.75, 2),
    "period-4-at-5.5": lambda: _period_k(5.5, 4),
    "multiplier-period-2-at-3.8": lambda: _multiplier_period_k(3.8, 2),
    "multiplier-period-2-at-3.4": lambda: _multiplier_period_k(3.4, 2),
    "multiplier-period-2-at-4.75": lambda: _multiplier_period_k(4.75, 2),
    "multiplier-period-4-at-5.5": lambda: _multiplier_period_k(5.5, 4),
    "irregular-at-4.3": _irregular_at_4_3,
    "coexistence-at-1": _coexistence_at_1,
    "period-2-at-1": _period_2_at_1,
    "doubling-fig13": _doubling_fig13,
}

#: The findings that take more than a few seconds.
SLOW = ("doubling-fig13", "multiplier-period-4-at-5.5")


def finding(name: str) -> Claim:
    """The claim ``name`` (a key of :data:`FINDINGS`), measured now."""
    if name not in FINDINGS:
        raise ValueError(f"name = {name!r} is not valid; valid values: {', '.join(FINDINGS)}")
    return FINDINGS[name]()


def verdict(names: Sequence[str] | None = None) -> Verdict:
    """The :class:`~drillsim.claims.Verdict` of the findings ``names`` (default all)."""
    return Verdict(tuple(finding(n) for n in (FINDINGS if names is None else names)),
                   "Findings of docs/orbits.md beyond period one (drillsim.orbits.findings).")
