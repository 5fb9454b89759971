"""The linear string: Well B's modes, the chain's convergence to the continuum, the N to use.

Run from the repository root::

    python benchmarks/string_convergence.py              # a few seconds
    python benchmarks/string_convergence.py --no-write   # print the block, write nothing

It rewrites the block between the ``string-convergence`` markers of ``docs/string.md``:
the torsional and axial modes of Well B (the rig ``well-b-pdc-8.5in``) against the lumped
model's period; the errors of the chain's first three frequencies and mode shapes against
the continuum for N = 4 to 256, with the observed orders, for both mass matrices; the N
that ``"auto"`` chooses; and the size of the Craig-Bampton reduction for a stated
accuracy.  Accuracy only, no timing: the numbers do not depend on the machine.
"""

from __future__ import annotations

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

from drillsim import field  # noqa: E402
from drillsim import string as S  # noqa: E402

DOC = os.path.join(R.REPO, "docs", "string.md")
SECTION = "string-convergence"
RIG = "well-b-pdc-8.5in"


def _modes_table(torsional, axial, lumped):
    rows = ["| mode | torsional: period (s) | frequency (Hz) | paper's time omega | "
            "axial: period (s) | frequency (Hz) | paper's time omega |",
            "| --- | --- | --- | --- | --- | --- | --- |",
            f"| lumped (the paper) | {lumped.periods[0]:.4f} | {lumped.hertz[0]:.4f} | "
            f"{lumped.omega[0]:.4f} | - (no axial spring) | - | - |"]
    for k in range(len(torsional.omega)):
        rows.append(f"| {k + 1} | {torsional.periods[k]:.4f} | {torsional.hertz[k]:.4f} | "
                    f"{torsional.omega[k]:.4f} | {axial.periods[k]:.4f} | "
                    f"{axial.hertz[k]:.4f} | {axial.omega[k]:.4f} |")
    return "\n".join(rows) + "\n"


def body() -> str:
    rig = field.load_rig(RIG)
    tors, ax = S.torsional_line(rig), S.axial_line(rig)
    lumped = S.chain_modes(S.chain(S.torsional_line(rig, pipe_inertia=False), 1))
    ct, ca = S.continuum_modes(tors, 5), S.continuum_modes(ax, 5)
    rigid = S.continuum_modes(tors.replace(pieces=tors.pieces[:-1]), 1)
    out = ["_Written by `python benchmarks/string_convergence.py`; do not edit by hand._", "",
           f"**Well B** (`{RIG}`): pipe inertia / BHA inertia = {tors.inertia_ratio:.5f} "
           f"(torsional), pipe mass / BHA mass = {ax.inertia_ratio:.5f} (axial); time scale "
           f"sqrt(I/C) = {tors.time_scale:.5f} s; wave travel time of the pipe "
           f"{tors.travel_time:.4f} s (torsional), {ax.travel_time:.4f} s (axial).  The "
           f"continuum, top clamped (torsional) and free (axial, a rigid mode not listed):", "",
           _modes_table(ct, ca, lumped),
           f"The first torsional period is {ct.periods[0] / lumped.periods[0] - 1:.1%} longer "
           f"than the lumped model's; with the collars rigid (their twist left out, as "
           f"`beta tan beta = {tors.inertia_ratio:.4f}` on the pipe alone) it is "
           f"{rigid.periods[0]:.4f} s.", ""]
    for line, mass in ((tors, "lumped"), (tors, "consistent"), (ax, "lumped"),
                       (ax, "consistent")):
        study = S.convergence(line, modes=3, mass=mass)
        out += [f"**{line.motion.capitalize()}, {mass} mass**: relative error of each "
                "frequency and the shape error (the largest nodal difference, shapes scaled "
                "to 1), against the continuum; the order is the least-squares slope over the "
                "last three N.", "", study.table()]
    out += ["**The N of `\"auto\"`** (the smallest N whose first modes are all within the "
            "accuracy of the continuum's):", "",
            "| motion | mass | 1 %, mode 1 | 0.1 %, mode 1 | 1 %, modes 1-3 | 0.1 %, modes 1-3 |",
            "| --- | --- | --- | --- | --- | --- |"]
    for line in (tors, ax):
        for mass in S.MASSES:
            ns = [S.auto_elements(line, a, k, mass) for k in (1, 3) for a in (0.01, 0.001)]
            out.append(f"| {line.motion} | {mass} | " + " | ".join(map(str, ns)) + " |")
    out += ["", "**The Craig-Bampton reduction** (`smallest_reduction`: the bit's coordinate, "
            "the static shapes and the fewest fixed-interface modes for the accuracy, on the "
            "chain of \"auto\" at a tenth of it; lumped mass):", "",
            "| motion | accuracy | modes that must meet it | chain N | modes kept | "
            "first-order states | cutoff (Hz) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for line in (tors, ax):
        for accuracy in (0.01, 0.001):
            for modes in (1, 3):
                r = S.smallest_reduction(line, accuracy, modes)
                out.append(f"| {line.motion} | {accuracy:g} | {modes} | {r.chain.elements} | "
                           f"{r.modes} | {r.states} | {r.cutoff / (2 * math.pi):.3f} |")
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(R.page_section_main(__doc__, SECTION, body, DOC))
