"""The bit on the reduced string: the stick-slip cycle against the lumped model's, in N and m.

Run from the repository root::

    python benchmarks/string_stick_slip.py              # about a minute
    python benchmarks/string_stick_slip.py --no-write   # print the block, write nothing

It rewrites the block between the ``string-stick-slip`` markers of ``docs/string.md``: on
the Figure 11 base (``Params.preset("fig11")``, the default fixed step) with a uniform
pipe of inertia 1.5 times the bit's (Well B's ratio) clamped at the top, the stick-slip
cycle's period (the mean spacing of the torsional sticks after a transient), its
spread, the torsional stick fraction and the largest bit speed, for chains of N elements
reduced to m fixed-interface modes, with the steel's damping (a ratio of 0.01 on the
first mode) and without.  Accuracy only, no timing: the numbers do not depend on the
machine.
"""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import drillsim  # noqa: E402
from drillsim import string as S  # noqa: E402

DOC = os.path.join(R.REPO, "docs", "string.md")
SECTION = "string-stick-slip"
RATIO = 1.5
INTERNAL = 0.01
T_END, AFTER = 2000.0, 200.0
ELEMENTS = (4, 8, 16, 32, 64)
MODES = (0, 1, 2, 4, 6)


def _statistics(result):
    t = result.events.times_of("torsional_stick")
    spacing = np.diff(t[t > AFTER])
    s = result.summary()
    return (float(spacing.mean()), float(spacing.std()), s["torsional_stick_fraction"],
            result.params.omega0 + s["max_dphi"])


def _run(params, system=None):
    return _statistics(drillsim.simulate(params, T_END, dt=drillsim.default_dt(params),
                                         string=system, record_every=0))


def _table(params, line, lumped, elements, modes):
    rows = ["| N | m | first mode (paper's time) | period | / lumped | spread | "
            "stick fraction | largest bit speed |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for n in elements:
        chain = S.chain(line, n)
        for m in modes:
            if m > n - 1:
                continue
            system = S.StringSystem.of(S.craig_bampton(chain, m))
            period, spread, stick, speed = _run(params, system)
            rows.append(f"| {n} | {m} | {system.frequencies()[0]:.5f} | {period:.4f} | "
                        f"{period / lumped[0]:.4f} | {spread:.4f} | {stick:.4f} | {speed:.3f} |")
    return "\n".join(rows) + "\n"


def body() -> str:
    params = drillsim.Params.preset("fig11")
    lumped = _run(params)
    undamped = S.uniform_line(RATIO)
    first = S.continuum_modes(undamped, 1)
    damped = S.uniform_line(RATIO, damping=S.StringDamping.from_ratios(first.rad_per_s[0],
                                                                       internal=INTERNAL))
    out = ["_Written by `python benchmarks/string_stick_slip.py`; do not edit by hand._", "",
           f"The Figure 11 base, `dt = default_dt`, runs to tau = {T_END:g}, statistics after "
           f"tau = {AFTER:g}.  **Lumped** (the paper's model): period {lumped[0]:.4f} "
           f"(spread {lumped[1]:.4f}), stick fraction {lumped[2]:.4f}, largest bit speed "
           f"{lumped[3]:.3f}; its linear period is 2 pi = 6.2832.  **A uniform pipe of "
           f"inertia {RATIO:g} I**, clamped at the top: the continuum's first mode "
           f"{first.omega[0]:.5f}, a linear period {2 * np.pi / first.omega[0]:.4f}, "
           f"{1 / first.omega[0]:.4f} times the lumped one.", "",
           f"**With the steel's damping** (ratio {INTERNAL:g} on the first mode, "
           "`StringDamping.from_ratios(omega_1, internal=0.01)`; the k-th mode's ratio grows "
           "with its frequency):", "",
           _table(params, damped, lumped, ELEMENTS, MODES),
           "**Undamped string** (the same pipe, no damping of its own):", "",
           _table(params, undamped, lumped, ELEMENTS[1:], (1, 6))]
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(R.page_section_main(__doc__, SECTION, body, DOC))
