"""Does the lumped model's top-drive tuning still cure stick-slip on Well B's resolved string?

drillsim tunes the top drive on the paper's lumped string (``docs/control.md``: the
soft-torque tuning of the drive's inertia, ``rig.top_drive.tuned(rig)``).  On Well B
(the bundled rig ``well-b-pdc-8.5in``) the resolved string's first torsional period is
23 % longer than the lumped string's (``docs/string.md``).  This script takes the rig's
drive and its tuning as the lumped model gives them and runs them, unchanged, at the top
of the resolved string (``STRING``, the worked case's: 16 lumped elements, the steel's
damping at a ratio of 0.005 on the first mode, no mud damping), against the same drives
on the lumped string, and the same PI tuned on the resolved string's own first mode
(``rig.top_drive.tuned(rig, string=system)``, :func:`~drillsim.string.tuning.first_mode_tuning`;
its rule, :func:`~drillsim.string.tuning.modal_rule`, is printed beside it).  It prints
(Markdown):

- the linear string with each drive (the bit-rock contact left out): the damping ratio
  and the period of its first mode (the oscillating root of the longest period), of the
  less damped of the first mode and the top drive's own pair (the first-mode tuning's
  objective) and, on the resolved string, of its least damped root;
- at the stick-slip point (60 RPM, 50 kN) and at the map's fast corner (240 RPM, 120 kN),
  from the operating map's two starts (``near_equilibrium``: the bit turning at the set
  speed, ``nearly_stopped``: at 5 % of it), ``TAU`` of the paper's time (about 10 min of
  drilling): the torsional stick fraction and the bit-speed swing
  ``(max - min) / (2 mean)`` (the map's severity) over the run's last third, and the
  period of the bit speed's oscillation there (the spacing of its upward crossings of
  its mean), lumped against resolved;
- the operating maps (``--resolution`` points over the rig's ``[operating]`` ranges, from
  the two starts, on ``--workers`` processes) with the stiff drive and with the tuning,
  lumped and resolved, and with the first-mode tuning on the resolved string: the share
  safe from every start and from each alone (severity at most 0.5), the share where the
  bit bounces from a start, the worse start's severity over the safe points (its mean
  and largest) and the recommendation (:func:`drillsim.advise.recommend`).

Run::

    python examples/string_top_drive_worked_case.py      # 2 to 4 minutes on 2 cores
"""

import argparse
import math
import time

import numpy as np

import drillsim
from drillsim import advise, field, string
from drillsim.advise.operating_map import DEFAULT_STARTS
from drillsim.sweeps import map_dt

#: The resolved string of the worked case (examples/string_worked_case.py's).
STRING = string.StringModel(elements=16, internal_damping=0.005, mud_damping=0.0)
#: The stick-slip point of docs/drillers.md and the map's fast corner (RPM, kN).
POINTS = ((60.0, 50.0), (240.0, 120.0))
#: Run length in the paper's time (sqrt(I/C) = 0.67 s here: about 10 min of drilling).
TAU = 900.0
#: Every this many steps a sample is kept.
RECORD_EVERY = 4


#: The drive tuned on the resolved string's first mode, as the tables name it.
RETUNED = "first-mode tuning (resolved)"


def drives(rig, system):
    """The drives compared: the paper's stiff one, the rig's own PI, its soft-torque
    tuning on the lumped model and the PI tuned on ``system``'s first mode, in the
    model's groups."""
    return {"stiff (the paper's)": None,
            "the rig's PI": rig.top_drive.model(rig),
            "soft-torque tuning": rig.top_drive.tuned(rig).model(rig),
            RETUNED: rig.top_drive.tuned(rig, string=system).model(rig)}


def linear_rows(rig, system):
    """The linear string under each drive: the damping ratio and the period of its first
    mode, of the least damped of the first mode and the top's own pair (the first-mode
    tuning's objective, :func:`drillsim.string.first_mode_damping`) and, resolved, of its
    least damped root."""
    seconds = rig.params(rpm=POINTS[0][0], wob_kn=POINTS[0][1]).scales.seconds(1.0)
    rows = ["| drive | lumped: first mode | lumped: first mode and the top's pair, least "
            "damped | resolved: first mode | resolved: first mode and the top's pair, least "
            "damped | resolved: least damped |", "| --- | --- | --- | --- | --- | --- |"]
    paper = string.StringSystem.of(string.craig_bampton(string.chain(string.Line(
        "torsional", (string.Piece(1.0, 1.0, 0.0),), 1.0), 1), 0))
    for name, drive in drives(rig, system).items():
        cells = []
        for base in (paper, system):
            driven = None if drive is None else string.DrivenString.of(base, drive)
            roots = base.eigenvalues() if driven is None else driven.eigenvalues()
            roots = roots[roots.imag > 1e-9]
            ratios = -roots.real / np.abs(roots)
            first = roots[np.argmin(roots.imag)]          # the longest period
            # the stiff top has no pair of its own: its first mode alone
            pair = (first if driven is None else
                    roots[np.argmin(np.abs(ratios - string.first_mode_damping(driven)))])
            least = roots[np.argmin(ratios)]
            for root in ((first, pair) if base is paper else (first, pair, least)):
                cells.append(f"{round(-root.real / abs(root), 4) + 0.0:.4f}, "
                             f"{2 * math.pi / root.imag * seconds:.3f} s")
        rows.append(f"| {name} | " + " | ".join(cells) + " |")
    return rows


def measure(params, system, drive, kick):
    """``(stick fraction, speed swing, period in s)`` over the run's last third."""
    run = drillsim.simulate(params, TAU, dt=map_dt(params), record_every=RECORD_EVERY,
                            dphi0=kick * params.omega0, string=system, top_drive=drive)
    if run.status != "finished":
        return run.status, math.nan, math.nan
    late = run.t >= 2.0 * TAU / 3.0
    t, speed = run.t[late], params.omega0 + run.dphi[late]
    stuck = run.mode[late] == int(drillsim.Mode.TORSIONAL_STICK)
    mean = speed.mean()
    swing = (speed.max() - speed.min()) / (2.0 * mean)
    up = np.flatnonzero((speed[:-1] < mean) & (speed[1:] >= mean))
    period = (np.diff(t[up]).mean() * params.scales.seconds(1.0)
              if len(up) > 2 and swing > 1e-3 else math.nan)
    return f"{stuck.mean():.3f}", swing, period


def run_rows(rig, system):
    """Each drive at each point from each start, lumped against resolved (Markdown)."""
    rows = ["| point | start | drive | lumped: stick fraction, swing, period (s) | resolved: "
            "stick fraction, swing, period (s) |", "| --- | --- | --- | --- | --- |"]
    for rpm, wob in POINTS:
        params = rig.params(rpm=rpm, wob_kn=wob)
        for start, kick in DEFAULT_STARTS.items():
            for name, drive in drives(rig, system).items():
                cells = []
                for base in (None, system):
                    fraction, swing, period = measure(params, base, drive, kick)
                    cells.append(f"{fraction}, {swing:.3f}, {period:.2f}")
                rows.append(f"| {rpm:g} RPM, {wob:g} kN | {start} | {name} | "
                            + " | ".join(cells) + " |")
    return rows


def map_rows(rig, resolved, system, resolution, workers):
    """The operating maps with the stiff drive and the tuning, lumped and resolved, and
    with the first-mode tuning on the resolved string."""
    rows = ["| string | drive | safe from every start | " + " | ".join(
        f"from '{s}' alone" for s in DEFAULT_STARTS) + " | bouncing from a start | worst "
        "start's severity where safe: mean, max | recommended | map time (s) |",
        "| --- | --- | --- | " + "--- | " * len(DEFAULT_STARTS) + "--- | --- | --- | --- |"]
    lumped_tuning = rig.top_drive.tuned(rig)
    cases = [("lumped", rig, "stiff (the paper's)", None),
             ("lumped", rig, "soft-torque tuning", lumped_tuning),
             ("resolved", resolved, "stiff (the paper's)", None),
             ("resolved", resolved, "soft-torque tuning", lumped_tuning),
             ("resolved", resolved, RETUNED, rig.top_drive.tuned(rig, string=system))]
    for name, r, label, drive in cases:
        t0 = time.perf_counter()
        ds = advise.operating_map(r, top_drive=drive, resolution=resolution,
                                  workers=workers, progress=False)
        seconds = time.perf_counter() - t0
        rec = advise.recommend(r, ds)
        alone = [rec.safe_by_start[s].mean() for s in DEFAULT_STARTS]
        best = ("none" if rec.best is None else
                f"{rec.best.rpm:.0f} RPM, {rec.best.wob_kn:.0f} kN, "
                f"{rec.best.rop_m_per_h:.1f} m/h")
        bouncing = (ds["regime"] == "bouncing").any("start").values.mean()
        worst = ds["severity"].max("start").values[np.asarray(rec.safe)]
        severity = f"{worst.mean():.3f}, {worst.max():.3f}" if worst.size else "no safe point"
        rows.append(f"| {name} | {label} | {100 * rec.safe.mean():.1f} % | "
                    + " | ".join(f"{100 * a:.1f} %" for a in alone)
                    + f" | {100 * bouncing:.1f} % | {severity} | {best} | {seconds:.1f} |")
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, nargs=2, default=(20, 16),
                        metavar=("RPM", "WOB"), help="map points per axis (default 20 16)")
    parser.add_argument("--workers", type=int, default=2, help="map processes (default 2)")
    args = parser.parse_args(argv)
    rig = field.load_rig("well-b-pdc-8.5in")
    resolved = rig.replace(string_model=STRING)
    system = string.StringSystem.of_rig(resolved)
    seconds = rig.params(rpm=POINTS[0][0], wob_kn=POINTS[0][1]).scales.seconds(1.0)
    period = 2 * math.pi / system.frequencies()[0] * seconds
    print(f"Well B: lumped torsional period {2 * math.pi * seconds:.3f} s, the resolved "
          f"string's first ({STRING.element_count(resolved)} elements, {system.modes} modes, "
          f"top held) {period:.3f} s ({100 * (period / (2 * math.pi * seconds) - 1):+.1f} %)")
    for name, drive in drives(rig, system).items():
        if drive is not None:
            print(f"- {name}: j = {drive.inertia:.4g}, kp = {drive.kp:.4g}, ki = {drive.ki:.4g}")
    rule = string.modal_rule(system, rig.top_drive.inertia / rig.inertia)
    print(f"- its rule (the soft-torque rule on the first mode): w_1 = {rule.frequency:.4g}, "
          f"m_1 = {rule.modal_inertia:.4g}, j_e = {rule.top_inertia:.4g}, kp = {rule.kp:.4g}, "
          f"ki = {rule.ki:.4g}, predicted damping ratio {rule.damping:.4f}")
    print(f"- {RETUNED} in field units: {rig.top_drive.tuned(rig, string=system).text()}")
    print(f"- soft-torque tuning in field units: {rig.top_drive.tuned(rig).text()}")
    print()
    print("\n".join(linear_rows(rig, system)))
    print()
    print("\n".join(run_rows(rig, system)))
    print()
    print(f"Operating maps, {args.resolution[0]} x {args.resolution[1]} points, severity at "
          "most 0.5:")
    print()
    print("\n".join(map_rows(rig, resolved, system, tuple(args.resolution), args.workers)))


if __name__ == "__main__":
    main()
