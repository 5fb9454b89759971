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
#: The numbers of elements of the convergence study (the last is the reference).
ELEMENTS = (2, 3, 4, 6, 8, 12, 16, 24, 32, 48)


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


def stick_slip(params, system, tau=TAU):
    """``(sticks, first stick in s, mean period in s, its spread in s, speed swing, torsional
    stick fraction)`` of one run from the default start, the period over the run's second
    half."""
    run = drillsim.simulate(params, tau, dt=map_dt(params), record_every=0, string=system)
    s = params.scales.seconds(1.0)
    sticks = np.array([t for t, kind in run.events if kind == "torsional_stick"])
    late = sticks[sticks > tau / 2]
    spacing = np.diff(late)
    summary = run.summary()
    swing = (summary["max_dphi"] - summary["min_dphi"]) / (2.0 * params.omega0)
    return (len(sticks), sticks[0] * s if len(sticks) else float("nan"),
            spacing.mean() * s if len(spacing) > 1 else float("nan"),
            spacing.std() * s if len(spacing) > 1 else float("nan"), swing,
            summary["torsional_stick_fraction"])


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
        count, first, period, spread, swing, _ = stick_slip(params, system)
        rows.append(f"| {name} | {internal} | {mud} | {count} | {first:.1f} | {period:.4f} | "
                    f"{spread:.4f} | {swing:.2f} |")
    return rows


def convergence_table(rig, model) -> list:
    """The stick-slip's summary values at ``POINT`` against ``N`` (Markdown rows), each
    relative to the finest string's, and the least ``N`` within 1 % on all three."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])
    rows = []
    for n in ELEMENTS:
        m = string.StringModel(elements=n, mass=model.mass,
                               internal_damping=model.internal_damping,
                               mud_damping=model.mud_damping)
        system = string.StringSystem.of_rig(rig.replace(string_model=m))
        _, _, period, _, swing, fraction = stick_slip(params, system)
        rows.append((n, system.modes, period, swing, fraction))
    ref = np.array(rows[-1][2:])
    out = [f"Convergence in N at {POINT[0]:g} RPM and {POINT[1]:g} kN (steel's ratio "
           f"{model.internal_damping:g}, mud's {model.mud_damping:g}), each value against "
           f"N = {ELEMENTS[-1]}'s:", "",
           "| N | modes | period (s) | speed swing | torsional stick fraction | largest "
           "difference |", "| --- | --- | --- | --- | --- | --- |"]
    for n, modes, *values in rows:
        worst = float(np.max(np.abs(np.array(values) / ref - 1.0)))
        out.append(f"| {n} | {modes} | {values[0]:.4f} | {values[1]:.4f} | {values[2]:.4f} | "
                   f"{100 * worst:.2f} % |")
    out.append("")
    for k, name in enumerate(("period", "speed swing", "torsional stick fraction")):
        off = [abs(row[2 + k] / ref[k] - 1.0) > 0.01 for row in rows]
        least = next((n for i, (n, *_) in enumerate(rows) if not any(off[i:])), None)
        out.append(f"- {name}: within 1 % from N = {least} on")
    other = stick_slip(params, string.StringSystem.of_rig(rig.replace(
        string_model=string.StringModel(elements=ELEMENTS[-1], mass=model.mass,
                                        internal_damping=model.internal_damping,
                                        mud_damping=model.mud_damping))), tau=1.5 * TAU)
    out.append(f"- the reference run 1.5 times as long: period {other[2]:.4f} s, swing "
               f"{other[4]:.4f}, stick fraction {other[5]:.4f} ("
               + ", ".join(f"{100 * (a / b - 1):+.2f} %" for a, b in
                           zip((other[2], other[4], other[5]), ref)) + "): how far the "
               "window's own statistics move")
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


def maps(rig, model, resolution, workers) -> list:
    """The lumped and the resolved operating maps side by side (Markdown)."""
    resolved = rig.replace(string_model=model)
    out = []
    kwargs = dict(resolution=resolution, workers=workers, progress=False)
    both = {}
    for name, r in (("lumped", rig), ("resolved", resolved)):
        t0 = time.perf_counter()
        ds = advise.operating_map(r, **kwargs)
        both[name] = ds
        out += map_lines(name, r, ds, time.perf_counter() - t0) + [""]
    lumped, res = (both[k]["regime"].values for k in ("lumped", "resolved"))
    out.append(f"The two maps' regimes differ at {int((lumped != res).sum())} of {lumped.size} "
               "(point, start) cells.")
    return out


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
