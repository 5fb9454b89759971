"""Benchmark of Well B's operating map on its resolved string (docs/string.md, issue 20).

Run from the repository root with the project's Python::

    python benchmarks/bench_string_map.py              # about a minute on two cores
    python benchmarks/bench_string_map.py --no-write   # print the block, write nothing

It times :func:`drillsim.advise.operating_map` of the bundled rig ``well-b-pdc-8.5in``
over its ``[operating]`` ranges, 30 x 30 points from the two default starts (1800 runs of
150 bit revolutions, the map step), on every usable core, for the paper's lumped string
and for the string of ``examples/string_worked_case.py`` (16 lumped elements, six
fixed-interface modes, the steel's damping 0.005 on the first mode) and of ``"auto"`` for
1 % (its ``N`` and modes), and for the 16-element string with its axial line resolved
too (``axial = true``: its own ``N``, 12 modes), each map once after a small warm-up map
(the pool and the kernels started), and writes the section ``string-map`` of
``docs/performance.md``.
The issue's aim: the resolved map under 2 minutes on 2 cores.
"""

from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import numpy as np  # noqa: E402

from drillsim import advise, field, string  # noqa: E402
from drillsim._cores import usable_cores  # noqa: E402

COMMAND = "python benchmarks/bench_string_map.py"
RESOLUTION = 30
AIM_S = 120.0
STRINGS = (("lumped (the paper's)", None),
           ("N = 16, 6 modes, steel 0.005",
            string.StringModel(elements=16, internal_damping=0.005)),
           ("\"auto\" for 1 %, steel 0.005",
            string.StringModel(elements="auto", accuracy=0.01, internal_damping=0.005)),
           ("N = 16, 6 modes, steel 0.005, and the axial line",
            string.StringModel(elements=16, internal_damping=0.005, axial=True)))


def body(info, args) -> str:
    rig = field.load_rig("well-b-pdc-8.5in")
    resolution = 6 if args.quick else RESOLUTION
    rows = ["| string | N, modes | wall time (s) | runs per second | aim (2 min) | "
            "stick-slip points (near, nearly stopped) | safe share | recommended |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    regimes = {}
    for label, model in STRINGS:
        r = rig.replace(string_model=model)
        advise.operating_map(r, resolution=3, progress=False)           # warm-up
        t0 = time.perf_counter()
        ds = advise.operating_map(r, resolution=resolution, progress=False)
        seconds = time.perf_counter() - t0
        regimes[label] = ds["regime"].values
        rec = advise.recommend(r, ds)
        system = None if model is None else string.StringSystem.of_rig(r)
        size = "1, -" if system is None else \
            f"{system.reduction.chain.elements}, {system.modes}"
        if system is not None and system.axial is not None:
            size += (f"; axially {system.axial.reduction.chain.elements}, "
                     f"{system.axial.modes}")
        stick = [int((ds["regime"].values[..., k] == "stick_slip").sum())
                 for k in range(ds.sizes["start"])]
        best = "none" if rec.best is None else \
            f"{rec.best.rpm:.0f} RPM, {rec.best.wob_kn:.0f} kN, {rec.best.rop_m_per_h:.1f} m/h"
        rows.append(f"| {label} | {size} | {seconds:.1f} | {ds['regime'].size / seconds:.0f} | "
                    f"{'met' if seconds < AIM_S else 'not met'} | {stick[0]}, {stick[1]} | "
                    f"{100 * rec.safe.mean():.1f} % | {best} |")
    lumped = regimes[STRINGS[0][0]]
    differ = ", ".join(f"{label}: {int((regimes[label] != lumped).sum())}"
                       for label, _ in STRINGS[1:])
    return "\n".join([
        "## The operating map on the resolved string (issue 20)", "",
        R.stamp(info, COMMAND), "",
        f"Well B (`well-b-pdc-8.5in`), {resolution} x {resolution} points over its "
        f"`[operating]` ranges from the 2 default starts ({2 * resolution ** 2} runs of "
        f"150 bit revolutions, the map step), {usable_cores()} workers; each map once, after "
        "a 3 x 3 warm-up map:", "",
        "\n".join(rows), "",
        f"(point, start) cells whose regime differs from the lumped map's: {differ} "
        f"of {lumped.size}."])


if __name__ == "__main__":
    sys.exit(R.section_main(__doc__, "string-map", body))
