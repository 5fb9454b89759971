"""The hysteresis sweeps and the family of starts on the resolved string.

``drillsim.orbits.hysteresis`` and ``drillsim.orbits.attractors`` take ``string=`` (and
``top_drive=``) as ``drillsim.simulate`` does; the sweeps carry the string's modes from
one value to the next (docs/orbits.md, "Sweeps and starts on the resolved string").
This script prints every number of that section:

1. the paper's string (one massless element, no mode) against the lumped model: the
   sweeps and the starts, their largest differences;
2. on the damped pipe of inertia 1.5 (16 elements, four modes, the steel's ratio 0.01 on
   the first mode; Figure 11's base), the upward sweep in ``omega0`` carrying the modes
   against the same sweep restarting them at rest at every value: the jump of the
   surface torque the restart makes, how long the two runs take to agree, and the
   attractors they measure;
3. the attractors from seven starts on that string over ``omega0`` 0.5 to 6, and every
   value where two were found checked by runs ten times as long, with Newton's method
   on the stick-slip cycles;
4. the sweeps on that string under a slow PI top drive;
5. the refined extremes of the bit's speed on that string at two steps.

Run::

    python examples/orbits_string_sweeps.py        # about three minutes
"""

import time

import numpy as np

import drillsim
from drillsim import string as S
from drillsim.model import simulate_fixed
from drillsim.orbits import (attractor, attractors, hysteresis, periodic_orbit, restart,
                             speed_extrema)
from drillsim.orbits.attractors import kind

FIG11 = drillsim.Params.preset("fig11")
PAPER = S.craig_bampton(S.chain(S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0), 1), 0)
SETTLE, MEASURE = 300.0, 150.0


def damped_string(elements=16, modes=4, ratio=1.5, internal=0.01):
    """The damped pipe of docs/orbits.md, "On the resolved string"."""
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    line = S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal))
    return S.StringSystem.of(S.craig_bampton(S.chain(line, elements), modes))


def numbers(found):
    a = found.attractor
    return np.array([a.dtheta_max, a.dtheta_min, a.period, a.stick_fraction])


def largest_difference(pairs):
    """The largest difference of the numbers of paired attractors (NaN pairs skipped)."""
    out = 0.0
    for a, b in pairs:
        d = np.abs(a - b)
        out = max(out, float(np.nanmax(d)) if np.any(np.isfinite(d)) else 0.0)
    return out


def paper_string():
    print("1. The paper's string against the lumped model")
    values = np.arange(3.5, 4.51, 0.25)
    lumped = hysteresis(FIG11, "omega0", values)
    string = hysteresis(FIG11, "omega0", values, string=PAPER)
    same = all(list(lumped.column(n, c)) == list(string.column(n, c))
               for n in ("up", "down") for c in ("regime", "cycles"))
    pairs = [(numbers(p), numbers(q)) for n in ("up", "down")
             for p, q in zip(getattr(lumped, n), getattr(string, n))]
    print(f"  sweeps over omega0 = {values[0]:g} .. {values[-1]:g} (step 0.25): the same "
          f"regimes and cycles: {same}; largest difference {largest_difference(pairs):.1e}")
    print(f"  cycles up: {[int(c) for c in string.column('up', 'cycles')]}, "
          f"down: {[int(c) for c in string.column('down', 'cycles')]}")
    lumped = attractors(FIG11, "omega0", [1.0, 1.1], seeds=3)
    string = attractors(FIG11, "omega0", [1.0, 1.1], seeds=3, string=PAPER)
    same = all([(f.kind, f.starts) for f in a] == [(f.kind, f.starts) for f in b]
               for a, b in zip(lumped.found, string.found))
    pairs = [(numbers(f), numbers(g)) for a, b in zip(lumped.found, string.found)
             for f, g in zip(a, b)]
    print(f"  attractors at omega0 = 1, 1.1 from seven starts: the same kinds from the same "
          f"starts: {same}; largest difference {largest_difference(pairs):.1e}")
    for f in string.at(1.0):
        print(f"    omega0 = 1: {f.kind:12s} from {', '.join(f.starts)}")


def carried_against_at_rest(system, values):
    print("\n2. The upward sweep on the damped string, the modes carried or restarted at rest")
    print("  omega0  surface torque jump  |dTheta'| over [0, 50]  over [250, 300]   carried: "
          "kind, max, min, period      at rest: kind, largest difference")
    previous = None
    for value in values:
        here = FIG11.replace(omega0=float(value))
        if previous is None:
            previous = simulate_fixed(here, SETTLE + MEASURE, string=system, record_every=0)
            continue
        settled = [simulate_fixed(here, SETTLE, string=system,
                                  **restart(previous, here, modes=modes))
                   for modes in (True, False)]
        a, b = settled
        gap = np.abs(a.dphi - b.dphi)
        measured = [r.continue_to(SETTLE + MEASURE, record_every=1) for r in settled]
        found = [attractor(r) for r in measured]
        kinds = [kind(f) for f in found]
        d = [found[0].dtheta_max - found[1].dtheta_max, found[0].dtheta_min - found[1].dtheta_min]
        if kinds[0] != "irregular":
            d.append(found[0].period - found[1].period)
        f = found[0]
        jump = abs(a.surface_torque[0] - b.surface_torque[0])
        print(f"  {value:5.2f}   {jump:8.4f}            {gap[a.t <= 50.0].max():8.4f}"
              f"          {gap[a.t >= SETTLE - 50.0].max():8.1e}        {kinds[0]:11s} "
              f"{f.dtheta_max:8.5f} {f.dtheta_min:8.5f} {f.period:9.5f}   "
              f"{'same' if kinds[0] == kinds[1] else kinds[1]}, {np.nanmax(np.abs(d)):.1e}")
        previous = measured[0]


def the_attractors(system, values):
    print("\n3. The attractors on the damped string from seven starts")
    start = time.perf_counter()
    atlas = attractors(FIG11, "omega0", values, seeds=3, string=system)
    print(f"  ({time.perf_counter() - start:.0f} s)")
    for value, here in zip(atlas.values, atlas.found):
        text = "; ".join(f"{f.kind} ({f.attractor.dtheta_max:.5f}, {f.attractor.dtheta_min:.5f})"
                         f" from {'+'.join(f.starts)}" for f in here)
        print(f"  {value:4.1f}: {text}")
    lumped = attractors(FIG11, "omega0", values, seeds=3)
    print("  the lumped model's kinds at the same values:")
    for value, here in zip(lumped.values, lumped.found):
        text = ", ".join(f"{f.kind} from {'+'.join(f.starts)}" for f in here)
        print(f"  {value:4.1f}: {text}")
    return atlas


def coexistence(system, value):
    print(f"\n  omega0 = {value:g}: the five fixed starts settled 3000 time units, "
          "measured over 300")
    here = FIG11.replace(omega0=value)
    atlas = attractors(FIG11, "omega0", [value], seeds=3, sweeps=False, settle=3000.0,
                       measure=300.0, string=system)
    for f in atlas.at(value):
        a = f.attractor
        print(f"    {f.kind:12s} max {a.dtheta_max:.6f} min {a.dtheta_min:.6f} period "
              f"{a.period:.6f} stick fraction {a.stick_fraction:.5f} from {', '.join(f.starts)}")
        if f.kind.startswith("period-"):
            orbit = periodic_orbit(here, guess=f.settled, string=system,
                                   cycles=a.cycles)
            print(f"      Newton: period {orbit.period:.8f}, residual {orbit.residual:.1e}, "
                  f"leading multipliers {np.round(orbit.multipliers[:3], 5)}")
        if f.kind == "oscillation":
            longer = f.settled.continue_to(6000.0, record_every=0).continue_to(
                6300.0, record_every=1)
            b = attractor(longer)
            print(f"      over [6000, 6300]: {kind(b)} max "
                  f"{b.dtheta_max:.6f} min {b.dtheta_min:.6f}")


def under_a_top_drive(system, values):
    print("\n4. The sweeps on the damped string under TopDrive.pi(100, 1, 0.01)")
    drive = drillsim.TopDrive.pi(100.0, 1.0, 0.01)
    sweeps = hysteresis(FIG11, "omega0", values, string=system, top_drive=drive)
    for name in ("up", "down"):
        kinds = [kind(p.attractor) for p in getattr(sweeps, name)]
        print(f"  {name:4s}: " + ", ".join(f"{v:g} {k}" for v, k in zip(values, kinds)))
    print(f"  where the sweeps differ in kind: {sweeps.differs('cycles')}")
    for value in sweeps.differs("cycles"):
        i = int(np.argmin(np.abs(values - value)))
        for name in ("up", "down"):
            run = getattr(sweeps, name)[i].settled.continue_to(3000.0, record_every=0)
            longer = attractor(run.continue_to(3300.0, record_every=1))
            print(f"  {value:g}, the {name} sweep's run continued to 3000, measured over 300: "
                  f"{kind(longer)} max {longer.dtheta_max:.6f} min {longer.dtheta_min:.6f}")


def refined_extremes(system):
    print("\n5. The largest bit speed over [40, 60] on the damped string at omega0 = 5, "
          "refined between samples")
    here = FIG11.replace(omega0=5.0)
    for share in (1, 8):
        dt = drillsim.default_dt(here) / share
        run = drillsim.simulate(here, 60.0, dt=dt, string=system)
        print(f"  dt = default_dt / {share}: {speed_extrema(run, 40.0)[0]:.7f}")


def main():
    system = damped_string()
    start = time.perf_counter()
    paper_string()
    carried_against_at_rest(system, np.arange(0.5, 6.01, 0.5))
    atlas = the_attractors(system, np.arange(0.5, 6.01, 0.5))
    first = S.continuum_modes(S.uniform_line(1.5), 1).rad_per_s[0]
    print(f"\n  the string's first mode decays over 1 / (zeta omega_1) = {1 / (0.01 * first):.1f}")
    for value, here in zip(atlas.values, atlas.found):
        if len(here) > 1:
            coexistence(system, float(value))
    under_a_top_drive(system, np.arange(4.0, 6.01, 0.5))
    refined_extremes(system)
    print(f"\n({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
