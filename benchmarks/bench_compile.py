"""Where the kernel's cold compile goes; writes its section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_compile.py

In ONE run, each in a fresh process with an empty numba cache, the first run of the
Figure 11 case (a 4-step ``simulate`` at ``default_dt``: the paper's kernel compiled):

1. the time numba spends on each compiled function, from numba's own compile events
   (``numba.core.event``, ``numba:compile``), exclusive of the functions it compiles
   from inside it, the ten largest;
2. the whole compile at LLVM's optimisation levels 3 (numba's default), 1 and 0
   (``NUMBA_OPT``), and the fixed-step run of the case to ``t_end = 100`` that each
   level compiles (best of 5), so that what the optimiser costs and gives is seen.

Options: ``--quick`` (printed only), ``--no-write``.  About three minutes on a 2-core
machine.
"""

from __future__ import annotations

import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import _report as R  # noqa: E402

SECTION = "compile"
COMMAND = "python benchmarks/bench_compile.py"

EVENTS_CODE = r"""
import collections, json, time
from numba.core import event
stack, exclusive, calls = [], collections.defaultdict(float), collections.Counter()
class Listener(event.Listener):
    def on_start(self, e):
        stack.append([time.perf_counter(), 0.0])
    def on_end(self, e):
        start, inner = stack.pop()
        spent = time.perf_counter() - start
        name = getattr(getattr(e.data.get("dispatcher"), "py_func", None), "__qualname__", "?")
        exclusive[name] += spent - inner
        calls[name] += 1
        if stack:
            stack[-1][1] += spent
event.register("numba:compile", Listener())
import drillsim
p = drillsim.Params.preset("fig11")
t0 = time.perf_counter()
drillsim.simulate(p, 4 * drillsim.default_dt(p), dt=drillsim.default_dt(p))
total = time.perf_counter() - t0
print(json.dumps({"total": total, "functions": len(exclusive),
                  "exclusive": sorted(exclusive.items(), key=lambda kv: -kv[1]),
                  "calls": dict(calls)}))
"""

LEVEL_CODE = r"""
import json, time
import drillsim
p = drillsim.Params.preset("fig11")
dt = drillsim.default_dt(p)
t0 = time.perf_counter()
drillsim.simulate(p, 4 * dt, dt=dt)
compile_time = time.perf_counter() - t0
best = float("inf")
for _ in range(5):
    t0 = time.perf_counter()
    drillsim.simulate(p, 100.0, dt=dt, record_every=0)
    best = min(best, time.perf_counter() - t0)
print(json.dumps({"compile": compile_time, "run": best}))
"""


def _cold(code, **env):
    with tempfile.TemporaryDirectory(prefix="drillsim-compile-") as cache:
        return R.run_python(code, {"NUMBA_CACHE_DIR": cache, **env}, timeout=1800)[0]


def body(info, args):
    events = _cold(EVENTS_CODE)
    levels = {level: _cold(LEVEL_CODE, NUMBA_OPT=str(level)) for level in (3, 1, 0)}
    top = events["exclusive"][:10]
    lines = ["## Where the cold compile goes", "", R.stamp(info, COMMAND), "",
             f"The paper's kernel from an empty cache: **{R.fmt_time(events['total'])}** for "
             f"{events['functions']} compiled functions. numba's compile events, each "
             "function's own time (without the functions compiled from inside it), the ten "
             "largest:", "", "| function | its own compile time | share |", "| --- | --- | --- |"]
    for name, spent in top:
        lines.append(f"| `{name}` | {R.fmt_time(spent)} | {100 * spent / events['total']:.0f} % |")
    rest = events["total"] - sum(spent for _, spent in top)
    lines += [f"| the other {events['functions'] - len(top)} | {R.fmt_time(rest)} | "
              f"{100 * rest / events['total']:.0f} % |", "",
              "LLVM's optimisation level (`NUMBA_OPT`), each from an empty cache: the compile "
              "and the fixed-step Figure 11 run to t_end = 100 it gives (best of 5):", "",
              "| `NUMBA_OPT` | cold compile | run | run / level 3 |", "| --- | --- | --- | --- |"]
    for level, got in levels.items():
        lines.append(f"| {level} | {R.fmt_time(got['compile'])} | {R.fmt_time(got['run'])} | "
                     f"{got['run'] / levels[3]['run']:.2f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(R.section_main(__doc__, SECTION, body))
