"""Well B with its axial line resolved too (docs/string.md, "The axial string").

The worked case of ``string_worked_case.py`` (the bundled rig ``well-b-pdc-8.5in`` with the
``[string]`` table ``STRING``: 16 lumped elements, the steel's damping at a ratio of 0.005
on the first torsional mode) resolves the torsional string and keeps the paper's axial
bit under a constant hook load.  Here its axial line is resolved as well (``axial =
true``: the top free under the hook load, the pipe's mass 2.15 times the BHA's), and
printed side by side with the paper's lumped string and the torsional string alone:

- the axial line's modes: the continuum's (free top), the chain's, its reduction's, against
  the bit's own axial frequency ``sqrt(n psi)`` (the modes that matter reach past it);
- the stick-slip at ``POINT`` (60 RPM, 50 kN): stick entries, their mean spacing and its
  spread, the bit speed's swing, the torsional and the axial stick fractions, over
  ``WINDOWS`` windows after a transient, for the three strings;
- nominal drilling's linearised torsional root at ``POINT`` for the three;
- the convergence of those values in the axial line's ``N`` (the torsional string's kept at
  16 elements) and in the axial modes kept, with the ``N`` within 1 % of the finest
  (``--no-convergence`` skips it);
- the operating maps with and without the axial line (``--resolution`` points a side, two
  starts, ``--workers`` processes): regimes, safe share, recommendation, wall time
  (``--no-maps`` skips them).

Run::

    python examples/string_axial_worked_case.py                   # about 4 minutes
    python examples/string_axial_worked_case.py --no-maps         # about a minute
"""

import argparse
import time

import numpy as np

import drillsim
from drillsim import field, string
from drillsim.string.linear import torsional_root
from drillsim.sweeps import map_dt
from string_worked_case import POINT, STRING, compare_maps

#: The windows of ``HALF`` each over which a run is measured, after a transient of ``HALF``
WINDOWS, HALF = 4, 1500.0
#: The axial line's numbers of elements of the convergence study (the last the reference)
AXIAL_ELEMENTS = (6, 12, 16, 24, 32, 48, 64, 96)
#: The axial modes kept at the reference ``N`` in the study of the modes
AXIAL_MODES_KEPT = (2, 4, 6, 8, 10, 12)


def strings(rig):
    """The three strings of the comparison: lumped (None), torsional only, and with the
    axial line (``STRING`` on ``rig``)."""
    resolved = rig.replace(string_model=STRING)
    return (("lumped (the paper's)", None),
            ("torsional resolved", string.StringSystem.of_rig(resolved, axial=False)),
            ("torsional and axial resolved", string.StringSystem.of_rig(resolved, axial=True)))


def axial_modes(rig, system) -> list:
    """The axial line's periods: continuum, chain, reduction (Markdown lines)."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])
    seconds = params.scales.seconds(1.0)
    line = string.axial_line(rig)
    axial = system.axial
    continuum = string.continuum_modes(line, 4).periods
    reduced = 2 * np.pi / np.sqrt(axial.squared_frequencies) * seconds
    chain = axial.reduction.chain
    bit = np.sqrt(params.n * params.psi)
    return [
        f"- pipe mass / BHA mass {line.inertia_ratio:.5f}: the rigid line (the top free) "
        f"moves {axial.mass:.5f} times the BHA's mass",
        "- the continuum's first elastic periods: " + ", ".join(f"{p:.4f}" for p in continuum)
        + " s",
        f"- the chain of {chain.elements} elements reduced to {axial.modes} fixed-interface "
        "modes (the bit held): periods " + ", ".join(f"{p:.4f}" for p in reduced[:4])
        + f", ... {reduced[-1]:.4f} s; the highest kept frequency "
        f"{np.sqrt(axial.squared_frequencies[-1]):.2f} against the bit's own axial "
        f"frequency sqrt(n psi) = {bit:.2f} (the paper's time)",
    ]


def measure(params, system):
    """``(sticks, spacing in s, spread in s, speed swing, torsional stick fraction, its
    standard error, axial stick fraction, wall time)`` of one run from the default start,
    measured over ``WINDOWS`` windows after a transient of ``HALF``."""
    t0 = time.perf_counter()
    run = drillsim.simulate(params, HALF, dt=map_dt(params), record_every=0, string=system)
    events, fractions, axial, low, high = list(run.events), [], [], np.inf, -np.inf
    for _ in range(WINDOWS):
        run = run.continue_to(run.t_final + HALF)
        summary = run.summary()
        events += run.events
        fractions.append(summary["torsional_stick_fraction"])
        axial.append(summary["axial_stick_fraction"])
        low, high = min(low, summary["min_dphi"]), max(high, summary["max_dphi"])
    s = params.scales.seconds(1.0)
    sticks = np.array([t for t, kind in events if kind == "torsional_stick"])
    spacing = np.diff(sticks[sticks > HALF]) * s
    return (int((sticks > HALF).sum()), spacing.mean() if len(spacing) else float("nan"),
            spacing.std() if len(spacing) else float("nan"),
            (high - low) / (2.0 * params.omega0), float(np.mean(fractions)),
            float(np.std(fractions, ddof=1) / np.sqrt(WINDOWS)), float(np.mean(axial)),
            time.perf_counter() - t0)


def comparison(rig) -> list:
    """The stick-slip and the linear root at ``POINT`` for the three strings (Markdown)."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])
    s = params.scales.seconds(1.0)
    out = [f"At {POINT[0]:g} RPM and {POINT[1]:g} kN, measured over {WINDOWS} windows "
           f"({params.scales.seconds(WINDOWS * HALF):.0f} s) after a transient of "
           f"{params.scales.seconds(HALF):.0f} s:", "",
           "| string | stick entries | their spacing (s) | spread (s) | speed swing | "
           "torsional stick fraction | axial stick fraction | nominal drilling's torsional "
           "root (1/s) | run (s) |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for name, system in strings(rig):
        sticks, spacing, spread, swing, fraction, error, axial, wall = measure(params, system)
        lumped = string.StringSystem.of(string.craig_bampton(string.chain(
            string.Line("torsional", (string.Piece(1.0, 1.0, 0.0),), 1.0), 1), 0))
        root = torsional_root(params, lumped if system is None else system) / s
        out.append(f"| {name} | {sticks} | {spacing:.3f} | {spread:.3f} | {swing:.4f} | "
                   f"{fraction:.5f} ({100 * error / fraction:.1f} %) | {axial:.4f} | "
                   f"{root.real:+.5f} {root.imag:+.4f}i | {wall:.1f} |")
    return out


def convergence(rig) -> list:
    """The values at ``POINT`` against the axial line's ``N`` and modes (Markdown)."""
    params = rig.params(rpm=POINT[0], wob_kn=POINT[1])
    resolved = rig.replace(string_model=STRING)
    torsional = string.StringSystem.of_rig(resolved, axial=False).reduction
    line = string.axial_line(rig, damping=STRING.damping(rig))

    def on(n, modes):
        axial = string.craig_bampton(string.chain(line, n, STRING.mass), modes)
        return measure(params, string.StringSystem.of(torsional, axial=axial))

    rows = [(n, min(string.MAX_AXIAL_MODES, n - 1)) for n in AXIAL_ELEMENTS]
    rows += [(AXIAL_ELEMENTS[-1], m) for m in AXIAL_MODES_KEPT[:-1]]
    results = {row: on(*row) for row in rows}
    ref = np.array(results[rows[len(AXIAL_ELEMENTS) - 1]])
    names = ("speed swing", "torsional stick fraction", "axial stick fraction")
    columns = (3, 4, 6)
    out = [f"The axial line's N and modes (the torsional string's 16 elements kept), each "
           f"value against N = {AXIAL_ELEMENTS[-1]} with "
           f"{string.MAX_AXIAL_MODES} modes:", "",
           "| axial N | modes | stick entries | their spacing (s) | speed swing | torsional "
           "stick fraction (standard error) | axial stick fraction | largest difference |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for (n, m), r in results.items():
        worst = max(abs(r[c] / ref[c] - 1.0) for c in columns)
        out.append(f"| {n} | {m} | {r[0]} | {r[1]:.3f} | {r[3]:.4f} | {r[4]:.5f} "
                   f"({100 * r[5] / r[4]:.1f} %) | {r[6]:.4f} | {100 * worst:.2f} % |")
    out.append("")
    in_n = [(n, results[(n, m)]) for n, m in rows[:len(AXIAL_ELEMENTS)]]
    for name, c in zip(names, columns):
        off = [abs(r[c] / ref[c] - 1.0) > 0.01 for _, r in in_n]
        least = next((n for i, (n, _) in enumerate(in_n) if not any(off[i:])), None)
        out.append(f"- {name}: within 1 % from axial N = {least} on")
    return out


def maps(rig, resolution, workers) -> list:
    """The operating maps with the torsional string alone and with the axial line."""
    named = [(name, rig.replace(string_model=string.StringModel(
        elements=STRING.elements, mass=STRING.mass, internal_damping=STRING.internal_damping,
        mud_damping=STRING.mud_damping, axial=axial)))
        for name, axial in (("torsional resolved", False), ("torsional and axial resolved", True))]
    return compare_maps(named, resolution, workers)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=30, help="map points a side")
    parser.add_argument("--workers", type=int, default=None, help="processes of the maps")
    parser.add_argument("--no-maps", action="store_true", help="skip the operating maps")
    parser.add_argument("--no-convergence", action="store_true",
                        help="skip the convergence in the axial line's N")
    args = parser.parse_args(argv)
    rig = field.load_rig("well-b-pdc-8.5in")
    print("\n".join(axial_modes(rig, strings(rig)[2][1])), end="\n\n")
    print("\n".join(comparison(rig)), end="\n\n")
    if not args.no_convergence:
        print("\n".join(convergence(rig)), end="\n\n")
    if not args.no_maps:
        print("\n".join(maps(rig, args.resolution, args.workers)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
