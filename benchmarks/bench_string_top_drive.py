"""Benchmark of the driven string (a controlled top drive on the resolved string); writes its
section of docs/performance.md.

Run from the repository root with the project's Python::

    python benchmarks/bench_string_top_drive.py              # about a minute
    python benchmarks/bench_string_top_drive.py --no-write   # print the section only

It measures the cold compile of the driven string's kernel (a fresh interpreter with an
empty numba cache, a short run on it: the compile of that one class of systems), its
cached start (the same again, the cache filled), and the cost of a run on Well B's
resolved string (16 lumped elements, six modes, the steel's damping at 0.005) at 60 RPM
and 50 kN, 900 time units (about ten minutes of drilling) at the map's step with
``record_every=0``, best of three, interleaved: the stiff top, the rig's PI and its
soft-torque tuning at the top, beside the lumped string with and without the tuning.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import drillsim  # noqa: E402
from drillsim import field, string  # noqa: E402
from drillsim.sweeps import map_dt  # noqa: E402

SECTION = "string-top-drive"
COMMAND = "python benchmarks/bench_string_top_drive.py"
TAU = 900.0
REPEATS = 3
SETUP = """
import json, time
t0 = time.perf_counter()
import drillsim
from drillsim import field, string
rig = field.load_rig("well-b-pdc-8.5in")
resolved = rig.replace(string_model=string.StringModel(elements=16, internal_damping=0.005))
system = string.StringSystem.of_rig(resolved)
p = rig.params(rpm=60, wob_kn=50)
drive = rig.top_drive.tuned(rig).model(rig)
t1 = time.perf_counter()
drillsim.simulate(p, 1.0, dt=0.005, string=system, top_drive=drive)
print(json.dumps({"import": t1 - t0, "first_run": time.perf_counter() - t1}))
"""


def _cases():
    rig = field.load_rig("well-b-pdc-8.5in")
    resolved = rig.replace(string_model=string.StringModel(elements=16, internal_damping=0.005))
    system = string.StringSystem.of_rig(resolved)
    tuned, own = rig.top_drive.tuned(rig).model(rig), rig.top_drive.model(rig)
    return rig.params(rpm=60, wob_kn=50), {
        "lumped, stiff top": {},
        "lumped, soft-torque tuning": dict(top_drive=tuned),
        "string, stiff top": dict(string=system),
        "string, the rig's PI": dict(string=system, top_drive=own),
        "string, soft-torque tuning": dict(string=system, top_drive=tuned)}


def body(info, args) -> str:
    with tempfile.TemporaryDirectory() as cache:
        cold, _ = R.run_python(SETUP, env={"NUMBA_CACHE_DIR": cache})
        warm, _ = R.run_python(SETUP, env={"NUMBA_CACHE_DIR": cache})
    params, cases = _cases()
    dt = map_dt(params)
    for options in cases.values():                 # every kernel compiled (or loaded) first
        drillsim.simulate(params, 1.0, dt=dt, **options)
    times = {name: [] for name in cases}
    steps = {}
    for _ in range(REPEATS):
        for name, options in cases.items():
            clock = time.perf_counter()
            run = drillsim.simulate(params, TAU, dt=dt, record_every=0, **options)
            times[name].append(time.perf_counter() - clock)
            steps[name] = run.stats.steps
    base = min(times["string, stiff top"])
    rows = ["| run | wall time (s) | / string, stiff top | steps | µs per step |",
            "| --- | --- | --- | --- | --- |"]
    for name in cases:
        best = min(times[name])
        rows.append(f"| {name} | {best:.3f} | {best / base:.2f} | {steps[name]} | "
                    f"{1e6 * best / steps[name]:.2f} |")
    return "\n".join([
        "## A top drive on the resolved string (issue 20)", "",
        R.stamp(info, COMMAND), "",
        f"The driven string's kernel (its own class of systems, 27 states): cold compile "
        f"**{cold['first_run']:.1f} s** (a fresh interpreter, an empty numba cache, import "
        f"{cold['import']:.1f} s apart), cached start {warm['first_run']:.2f} s.", "",
        f"Well B at 60 RPM and 50 kN, {TAU:g} time units ({params.scales.seconds(TAU):.0f} s "
        f"of drilling) at the map's step `dt = {dt:.4g}`, `record_every=0`, best of "
        f"{REPEATS}, interleaved; the resolved string of 16 elements with six modes:", "",
        "\n".join(rows)])


if __name__ == "__main__":
    sys.exit(R.section_main(__doc__, SECTION, body))
