"""Benchmark of the bit on the reduced string (docs/string.md); writes its block there.

Run from the repository root with the project's Python::

    python benchmarks/bench_string.py              # about two minutes
    python benchmarks/bench_string.py --no-write   # print the block, write nothing

It measures the cost of a run of the string system against the paper's lumped run of the
same case: the Figure 11 base to ``t_end = 600`` (about 90 stick-slip cycles of the
lumped model) with a uniform pipe of inertia 1.5 ``I`` and the steel's damping (a ratio
of 0.01 on the first mode), at the fixed step ``default_dt`` with ``record_every=0`` and
at the default tolerance, best of three, interleaved, the kernels compiled beforehand.
The reduction's size is set by the modes kept, not by the chain's ``N``; ``"auto"`` is
the smallest ``N`` whose first ``StringModel.modes`` frequencies (three) are within 1 % of
the continuum's (:func:`drillsim.string.auto_elements`), with as many modes as its
interior has (at most six), as :meth:`~drillsim.string.StringSystem.of_rig` resolves it.
The last case resolves the axial line too (``AXIAL``), whose kernel's cold compile is
measured first, in a fresh interpreter with an empty numba cache.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402

import drillsim  # noqa: E402
from drillsim import string as S  # noqa: E402

DOC = os.path.join(R.REPO, "docs", "string.md")
SECTION = "string-speed"
COMMAND = "python benchmarks/bench_string.py"
FIG11 = drillsim.Params.preset("fig11")
T_END = 600.0
REPEATS = 3
CASES = (("lumped (the paper's full model)", None, None),
         ("the paper's string (N = 1, m = 0)", 1, 0), ("N = 16, m = 1", 16, 1),
         ("N = 16, m = 6", 16, 6), ("N = 50, m = 1", 50, 1), ("N = 50, m = 6", 50, 6),
         ("\"auto\" for 1 % (N, m below)", "auto", None),
         ("N = 50, m = 6, and the axial line (N = 50, m = 12)", 50, 6))
#: The axial line of the last case: a free top, a pipe of 2.15 times the BHA's mass and
#: stiffness 3.8 in the paper's units (Well B's mass ratio and wave travel time), the same
#: damping, on 50 elements with its twelve modes (docs/string.md, "The axial string")
AXIAL = (2.15, 3.8, 50, 12)


#: A fresh interpreter's first run on the string with its axial line: its kernel's cold
#: compile (an empty numba cache) or its cached start
SETUP = """
import json, time
t0 = time.perf_counter()
import drillsim
from drillsim import field, string
rig = field.load_rig("well-b-pdc-8.5in")
model = string.StringModel(elements=16, internal_damping=0.005, axial=True)
system = string.StringSystem.of_rig(rig.replace(string_model=model))
t1 = time.perf_counter()
drillsim.simulate(rig.params(rpm=60, wob_kn=50), 1.0, dt=0.005, string=system)
print(json.dumps({"import": t1 - t0, "first_run": time.perf_counter() - t1}))
"""


def _systems():
    first = S.continuum_modes(S.uniform_line(1.5), 1).rad_per_s[0]
    line = S.uniform_line(1.5, damping=S.StringDamping.from_ratios(first, internal=0.01))
    paper = S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0)
    out = []
    for label, n, m in CASES:
        if n == "auto":                         # the N of 1 % on "auto"'s modes, as of_rig
            n = S.auto_elements(line, 0.01, S.StringModel().modes)
            m = min(S.MAX_MODES, n - 1)
            label = label.replace("N, m below", f"N = {n}, m = {m}")
        if n is None:
            out.append((label, None))
            continue
        axial = None
        if "axial" in label:
            mass, stiffness, elements, modes = AXIAL
            axial_line = S.Line("axial", (S.Piece(1.0, stiffness, mass),), 1.0, S.Top.free(),
                                line.damping, 1.0)
            axial = S.craig_bampton(S.chain(axial_line, elements), modes)
        chain = S.chain(paper if n == 1 else line, n)
        out.append((label, S.StringSystem.of(S.craig_bampton(chain, m), axial=axial)))
    return out


def _timed(system, **options):
    clock = time.perf_counter()
    result = drillsim.simulate(FIG11, T_END, string=system, record_every=0, **options)
    return time.perf_counter() - clock, result


def body() -> str:
    with tempfile.TemporaryDirectory() as cache:
        cold, _ = R.run_python(SETUP, env={"NUMBA_CACHE_DIR": cache})
        warm, _ = R.run_python(SETUP, env={"NUMBA_CACHE_DIR": cache})
    systems = _systems()
    dt = drillsim.default_dt(FIG11)
    for _, system in systems:                   # compile (or load) both kernels first
        drillsim.simulate(FIG11, 1.0, dt=dt, string=system)
    fixed = {label: [] for label, _ in systems}
    tolerance = {label: [] for label, _ in systems}
    steps, estimates = {}, {}
    for _ in range(REPEATS):
        for label, system in systems:
            seconds, result = _timed(system, dt=dt)
            fixed[label].append(seconds)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", drillsim.accuracy.ToleranceWarning)
                seconds, result = _timed(system)
            tolerance[label].append(seconds)
            steps[label], estimates[label] = result.dt, result.error_estimate.value
    info = R.machine_info()
    base = min(fixed[systems[0][0]]), min(tolerance[systems[0][0]])
    rows = ["| run | fixed `dt` (s) | / lumped | default tolerance (s) | / lumped | its `dt` | "
            "its error estimate |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    for label, _ in systems:
        a, b = min(fixed[label]), min(tolerance[label])
        rows.append(f"| {label} | {a:.3f} | {a / base[0]:.2f} | {b:.3f} | {b / base[1]:.2f} | "
                    f"{steps[label]:.4f} | {estimates[label]:.1e} |")
    return "\n".join([
        f"_Written by `{COMMAND}`; do not edit by hand._", "",
        f"The Figure 11 base to tau = {T_END:g}, `record_every=0`, best of {REPEATS}, on "
        f"{info.get('cpu', 'this machine')} ({info.get('python', '')}, load average "
        f"{info.get('load') or 0.0:.1f} on {info.get('usable_cores')} cores, shared); the pipe of "
        "inertia 1.5 with the steel's damping (0.01 on the first mode).  The tolerance "
        "runs include their two companion runs (at 2 dt and 4 dt); an estimate above the "
        f"tolerance ({drillsim.accuracy.DEFAULT_TOL:g}) is a run that ended with a "
        "ToleranceWarning:", "",
        "\n".join(rows), "",
        f"The string with its axial line is a kernel of its own (Well B's, 16 torsional and "
        f"50 axial elements): cold compile **{cold['first_run']:.1f} s** (a fresh "
        f"interpreter, an empty numba cache, import {cold['import']:.1f} s apart), cached "
        f"start {warm['first_run']:.2f} s."])


if __name__ == "__main__":
    sys.exit(R.page_section_main(__doc__, SECTION, body, DOC))
