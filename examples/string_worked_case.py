"""The worked case revisited (docs/string.md): Well B on its resolved string and lumped.

Reads the bundled rig ``well-b-pdc-8.5in`` and gives it a ``[string]`` table
(``STRING``: 16 lumped elements, the steel's damping at a ratio of 0.005 on the first
torsional mode, no mud damping; ``--internal`` and ``--mud`` change the ratios), then
prints, side by side with the paper's lumped string:

- the torsional periods: the lumped ``2 pi sqrt(I/C)``, the continuum's first mode, the
  chain's and its reduction's (the one the runs integrate), and ``"auto"``'s ``N``;
- the stick-slip at ``POINT`` (60 RPM, 50 kN): the mean spacing of the bit's stick
  entries over the run's second half, in seconds, for the lumped string and for the
  resolved one at a few damping ratios (the damping decides whether it sticks at all);
- the convergence in ``N`` of that stick-slip's summary values (period, speed swing,
  torsional stick fraction) with ``STRING``'s damping, and the least ``N`` within 1 % of
  the finest string's on all three (``--no-convergence`` skips it);
- the operating maps (``--resolution`` points a side over the rig's ``[operating]``
  ranges, from the two default starts, on ``--workers`` processes): the regimes per start,
  the safe share and the recommendation (:func:`drillsim.advise.recommend`, what
  ``advise`` recommends), with the wall time of each map.

Run::

    python examples/string_worked_case.py                   # 30 x 30 maps, about a minute
    python examples/string_worked_case.py --resolution 12   # a coarse look
"""

import argparse
import time

import numpy as np

import drillsim
from drillsim import advise, field, string
from drillsim.sweeps import map_dt

#: The resolved string of the worked case (a rig file's ``[string]`` table).
STRING = string.StringModel(elements=16, internal_damping=0.005, mud_damping=0.0)
#: The stick-slip point of docs/drillers.md: 60 RPM, 50 kN.
POINT = (60.0, 50.0)
#: The damping ratios (steel, mud) of the stick-slip comparison, beside ``STRING``'s.
DAMPINGS = ((0.0, 0.0), (0.002, 0.0), (0.005, 0.0), (0.01, 0.0), (0.0, 0.034))
#: Run length of the stick-slip comparison (dimensionless time, about 2000 s here).
TAU = 3000.0
#: The windows of ``TAU / 2`` each over which the convergence study measures (a window's
#: stick fraction scatters by about 0.5 % from one window to the next).
WINDOWS = 4
#: The numbers of elements of the convergence study (the last is the reference).
ELEMENTS = (2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128)


def periods(rig, model) -> list:
    """The torsional periods of the lumped and the resolved string, in seconds (Markdown)."""
    resolved = rig.replace(string_model=model)
    seconds = rig.params(rpm=POINT[0], wob_kn=POINT[1]).scales.seconds(1.0)
    line = string.torsional_line(rig)
    continuum = string.continuum_modes(line, 3).periods
    n = model.element_count(resolved)
    chain = string.chain_modes(string.chain(line, n, model.mass)).periods[:3]
    system = string.StringSystem.of_rig(resolved)
    reduced = 2 * np.pi / system.frequencies()[:3] * seconds
    auto = string.StringModel(elements="auto", accuracy=0.01)
    n_auto = auto.element_count(rig)
    auto_system = string.StringSystem.of_rig(rig.replace(string_model=auto))
    auto_period = 2 * np.pi / auto_system.frequencies()[0] * seconds
    return [
        f"- lumped (the paper's): 2 pi sqrt(I/C) = "
        f"{field.boundaries(rig).torsional_period_s:.4f} s",
        f"- the continuum (pipe and the collars' twist on the BHA, top clamped): "
        + ", ".join(f"{p:.4f}" for p in continuum) + " s",
        f"- the chain of {n} {model.mass} elements: " + ", ".join(f"{p:.4f}" for p in chain)
        + f" s (first {100 * (chain[0] / continuum[0] - 1):+.3f} %)",
        f"- its reduction ({system.modes} fixed-interface modes, as the runs integrate it): "
        + ", ".join(f"{p:.4f}" for p in reduced)
        + f" s (first {100 * (reduced[0] / continuum[0] - 1):+.3f} %)",
        f"- \"auto\" for 1 % on the first {auto.modes} modes: N = {n_auto}, "
        f"{auto_system.modes} modes kept, first "
        f"period {auto_period:.4f} s ({100 * (auto_period / continuum[0] - 1):+.3f} %)",
    ]


def stick_slip(params, system, windows=1):
    """``(sticks, first stick in s, mean period in s, its spread in s, speed swing, torsional
    stick fraction, its standard error)`` of one run from the default start: a transient of
    ``TAU / 2`` (the string's first mode decays over about 250 time units, 165 s, at the
    steel's ratio 0.005), then ``windows`` windows of ``TAU / 2`` each, over which the period, the
    swing and the stick fraction are measured (the fraction's standard error from the
    windows' spread, NaN for one window)."""
    half = TAU / 2
    run = drillsim.simulate(params, half, dt=map_dt(params), record_every=0, string=system)
    events, fractions, low, high = list(run.events), [], np.inf, -np.inf
    for _ in range(windows):
        run = run.continue_to(run.t_final + half)
        summary = run.summary()
        events += run.events
        fractions.append(summary["torsional_stick_fraction"])
        low, high = min(low, summary["min_dphi"]), max(high, summary["max_dphi"])
    s = params.scales.seconds(1.0)
    sticks = np.array([t for t, kind in events if kind == "torsional_stick"])
    spacing = np.diff(sticks[sticks > half])
    error = np.std(fractions, ddof=1) / np.sqrt(windows) if windows > 1 else float("nan")
    return (len(sticks), sticks[0] * s if len(sticks) else float("nan"),
            spacing.mean() * s if len(spacing) > 1 else float("nan"),
            spacing.std() * s if len(spacing) > 1 else float("nan"),
            (high - low) / (2.0 * params.omega0), float(np.mean(fractions)), error)


def stick_slip_table(rig, model) -> list:
    """The stick-slip at ``POINT``, lumped and on the resolved string (Markdown rows)."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])
    rows = [f"At {POINT[0]:g} RPM and {POINT[1]:g} kN, {params.scales.seconds(TAU):.0f} s "
            "from the default start, the period over the second half:", "",
            "| string | steel's ratio | mud's ratio | sticks | first stick (s) | period (s) | "
            "spread (s) | speed swing (max - min) / (2 omega0) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    cases = [("lumped", None, "-", "-")]
    for internal, mud in DAMPINGS:
        m = string.StringModel(elements=model.elements, mass=model.mass,
                               internal_damping=internal, mud_damping=mud)
        cases.append((f"N = {model.element_count(rig)}", string.StringSystem.of_rig(
            rig.replace(string_model=m)), f"{internal:g}", f"{mud:g}"))
    for name, system, internal, mud in cases:
        count, first, period, spread, swing, *_ = stick_slip(params, system)
        rows.append(f"| {name} | {internal} | {mud} | {count} | {first:.1f} | {period:.4f} | "
                    f"{spread:.4f} | {swing:.2f} |")
    return rows


def convergence_table(rig, model) -> list:
    """The stick-slip's summary values at ``POINT`` against ``N`` (Markdown rows), each
    relative to the finest string's and measured over ``WINDOWS`` windows, and the least
    ``N`` within 1 % on all three."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])

    def measured(n, modes=None):
        m = string.StringModel(elements=n, mass=model.mass,
                               internal_damping=model.internal_damping,
                               mud_damping=model.mud_damping)
        system = string.StringSystem.of_rig(rig.replace(string_model=m), modes=modes)
        _, _, period, _, swing, fraction, error = stick_slip(params, system, WINDOWS)
        return system.modes, period, swing, fraction, error

    rows = [(n, *measured(n)) for n in ELEMENTS]
    ref = np.array(rows[-1][2:5])
    seconds = params.scales.seconds(WINDOWS * TAU / 2)
    out = [f"Convergence in N at {POINT[0]:g} RPM and {POINT[1]:g} kN (steel's ratio "
           f"{model.internal_damping:g}, mud's {model.mud_damping:g}), measured over "
           f"{WINDOWS} windows ({seconds:.0f} s) after the transient, each value against "
           f"N = {ELEMENTS[-1]}'s:", "",
           "| N | modes | period (s) | speed swing | torsional stick fraction "
           "(standard error) | largest difference |", "| --- | --- | --- | --- | --- | --- |"]
    for n, modes, *values, error in rows:
        worst = float(np.max(np.abs(np.array(values) / ref - 1.0)))
        out.append(f"| {n} | {modes} | {values[0]:.4f} | {values[1]:.4f} | {values[2]:.5f} "
                   f"({100 * error / values[2]:.2f} %) | {100 * worst:.2f} % |")
    out.append("")
    for k, name in enumerate(("period", "speed swing", "torsional stick fraction")):
        off = [abs(row[2 + k] / ref[k] - 1.0) > 0.01 for row in rows]
        least = next((n for i, (n, *_) in enumerate(rows) if not any(off[i:])), None)
        out.append(f"- {name}: within 1 % from N = {least} on")
    fewer = [(m, measured(ELEMENTS[-1], m)[3]) for m in range(2, string.MAX_MODES)]
    out.append(f"- N = {ELEMENTS[-1]} with fewer fixed-interface modes, stick fraction: "
               + ", ".join(f"{m} modes {f:.5f} ({100 * (f / ref[2] - 1):+.2f} %)"
                           for m, f in fewer) + ": what the modes beyond those kept move")
    return out


def map_lines(name, rig, ds, seconds) -> list:
    """One map's regimes per start, its safe share and recommendation (Markdown)."""
    rec = advise.recommend(rig, ds)
    out = [f"**{name}** ({ds.attrs['drill_string']}; {ds.sizes['rpm']} x {ds.sizes['wob_kn']} "
           f"points from {ds.sizes['start']} starts in {seconds:.1f} s):", ""]
    for k, start in enumerate(ds["start"].values):
        regime = ds["regime"].values[..., k]
        counts = ", ".join(f"{r.replace('_', ' ')} {int((regime == r).sum())}"
                           for r in advise.FIELD_REGIMES if np.any(regime == r))
        out.append(f"- from '{start}': {counts}")
    out.append(f"- the starts disagree at {int(ds['starts_differ'].values.sum())} points")
    safe = 100.0 * rec.safe.mean()
    if rec.best is None:
        out.append(f"- safe from every start (severity <= {rec.severity_limit:g}): {safe:.1f} %; "
                   "no recommendation")
    else:
        b = rec.best
        out.append(f"- safe from every start (severity <= {rec.severity_limit:g}): {safe:.1f} % "
                   f"of the map; recommended: {b.rpm:.1f} RPM, {b.wob_kn:.1f} kN, "
                   f"{b.rop_m_per_h:.1f} m/h, severity {b.severity:.3f}, MSE {b.mse_mpa:.0f} MPa")
    for start, best in rec.best_by_start.items():
        if best is not None:
            out.append(f"- from '{start}' alone: {best.rpm:.1f} RPM, {best.wob_kn:.1f} kN, "
                       f"{best.rop_m_per_h:.1f} m/h")
    return out


def compare_maps(named, resolution, workers) -> list:
    """The operating maps of each ``(name, rig)`` of ``named`` side by side (Markdown), and
    how many (point, start) cells the first two disagree at."""
    out, regimes = [], []
    for name, r in named:
        t0 = time.perf_counter()
        ds = advise.operating_map(r, resolution=resolution, workers=workers, progress=False)
        regimes.append(ds["regime"].values)
        out += map_lines(name, r, ds, time.perf_counter() - t0) + [""]
    first, second = regimes[:2]
    out.append(f"The two maps' regimes differ at {int((first != second).sum())} of "
               f"{first.size} (point, start) cells.")
    return out


def maps(rig, model, resolution, workers) -> list:
    """The lumped and the resolved operating maps side by side (Markdown)."""
    return compare_maps((("lumped", rig), ("resolved", rig.replace(string_model=model))),
                        resolution, workers)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=30, help="map points a side")
    parser.add_argument("--workers", type=int, default=None, help="processes of the maps")
    parser.add_argument("--internal", type=float, default=STRING.internal_damping,
                        help="the steel's damping ratio on the first mode")
    parser.add_argument("--mud", type=float, default=STRING.mud_damping,
                        help="the mud's damping ratio on the first mode")
    parser.add_argument("--no-maps", action="store_true", help="skip the operating maps")
    parser.add_argument("--no-convergence", action="store_true",
                        help="skip the convergence in N")
    args = parser.parse_args(argv)
    rig = field.load_rig("well-b-pdc-8.5in")
    model = string.StringModel(elements=STRING.elements, mass=STRING.mass,
                               internal_damping=args.internal, mud_damping=args.mud)
    print("\n".join(periods(rig, model)), end="\n\n")
    print("\n".join(stick_slip_table(rig, model)), end="\n\n")
    if not args.no_convergence:
        print("\n".join(convergence_table(rig, model)), end="\n\n")
    if not args.no_maps:
        print("\n".join(maps(rig, model, args.resolution, args.workers)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
