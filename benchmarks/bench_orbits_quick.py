"""The quick gallery's two orbit entries, before and after a change; writes its section of
docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_orbits_quick.py [--before d06690b] [--rounds 2]

In ONE run, for the source of commit ``--before`` (``git archive``) and the current
source, each with its own numba cache (compiled first by an untimed warm-up process):
``drillsim.figures.orbits.diagram_data(name, quick=True)`` -- the data of the quick
gallery's entries ``orbits-fig11`` and ``orbits-fig13`` -- and its figure (drawn and
saved as the gallery does), each in a fresh process after a short warm-up run there (the
cache warm, as a gallery worker computes an entry), the two sources in turn for
``--rounds`` rounds so that a burst of load on the shared machine hits both alike.  It
reports the best wall time of each (and that process's CPU time), the figure's, the
ratio after / before of the whole entry, the runs of the section map
(``FullSection.cross`` counted in the process), the load average around the runs, and
whether the two sources' data and pictures are the same (every array and number equal,
the PNG files byte for byte).

Options: ``--before`` (default ``d06690b``, the last commit before issue 21's speed
work), ``--rounds`` (default 2), ``--quick`` (one round, printed only), ``--no-write``.
About five minutes on a 2-core machine, half of it the two cold compiles.
"""

from __future__ import annotations

import os
import pickle
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _report as R  # noqa: E402
import _workers as W  # noqa: E402

COMMAND = "python benchmarks/bench_orbits_quick.py"
SECTION = "orbits-quick"
ENTRIES = ("fig11", "fig13")

WARM_CODE = r"""
import json
import drillsim
from drillsim.orbits import periodic_orbit
periodic_orbit(drillsim.Params.preset("fig11"), multipliers=2)
print(json.dumps({"file": drillsim.__file__}))
"""

ENTRY_CODE = r"""
import io, json, os, pickle, time
import matplotlib
matplotlib.use("Agg")
import drillsim
from drillsim.orbits import periodic_orbit
from drillsim.orbits import section as S
from drillsim.figures.orbits import diagram_data, diagram_figure
periodic_orbit(drillsim.Params.preset("fig11"), multipliers=2)   # the compiled code loaded
from matplotlib.figure import Figure
warm = Figure(layout="constrained")
warm.add_subplot().plot([0, 1], label=r"$\dot\Theta$")
warm.axes[0].legend()
warm.savefig(io.BytesIO(), dpi=120)                                 # matplotlib loaded
runs = [0]
cross = S.FullSection.cross
def counted(self, *args, **kwargs):
    runs[0] += 1
    return cross(self, *args, **kwargs)
S.FullSection.cross = counted
load = os.getloadavg()[0]
cpu, wall = time.process_time(), time.perf_counter()
data = diagram_data(os.environ["BENCH_ENTRY"], quick=True)
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
draw = time.perf_counter()
picture = io.BytesIO()
diagram_figure(data).savefig(picture, dpi=120)      # as the gallery draws the entry
draw = time.perf_counter() - draw
with open(os.environ["BENCH_OUT"], "wb") as f:
    pickle.dump(data, f)
with open(os.environ["BENCH_OUT"] + ".png", "wb") as f:
    f.write(picture.getvalue())
print(json.dumps({"wall": wall, "cpu": cpu, "draw": draw, "runs": runs[0],
                  "file": drillsim.__file__, "load": 0.5 * (load + os.getloadavg()[0])}))
"""


def _env(source, cache, **extra):
    return {"PYTHONPATH": source, "NUMBA_CACHE_DIR": cache, "NUMBA_DISABLE_JIT": None,
            "DRILLSIM_DISABLE_NUMBA": None, **extra}


def same_data(a, b):
    """The keys whose values differ between the data dicts ``a`` and ``b`` (bit for bit)."""
    import numpy as np

    differ = sorted(set(a) ^ set(b))
    for key in sorted(set(a) & set(b)):
        x, y = a[key], b[key]
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            x, y = np.asarray(x), np.asarray(y)
            equal = x.shape == y.shape and np.array_equal(x, y, equal_nan=x.dtype.kind in "fc")
        else:
            equal = x == y
        if not equal:
            differ.append(key)
    return differ


def measure(trees, rounds, work, log=print):
    """``{source: {entry: best run's report}}`` and ``{entry: differing keys}``."""
    caches = {name: os.path.join(work, f"numba-{i}") for i, name in enumerate(trees)}
    for name, source in trees.items():
        log(f"  compiling {name} ...")
        got = R.run_python(WARM_CODE, _env(source, caches[name]), timeout=1800)[0]
        if not os.path.realpath(got["file"]).startswith(os.path.realpath(source)):
            raise RuntimeError(f"{name}: drillsim imported from {got['file']}")
    best = {name: {} for name in trees}
    names = list(trees)
    for i in range(rounds):
        for entry in ENTRIES:
            for name in names[i % 2:] + names[:i % 2]:
                log(f"  round {i + 1}: {entry}, {name} ...")
                out = os.path.join(work, f"{entry}-{names.index(name)}.pkl")
                got = R.run_python(ENTRY_CODE, _env(trees[name], caches[name], BENCH_ENTRY=entry,
                                                     BENCH_OUT=out), timeout=1800)[0]
                if entry not in best[name] or got["wall"] < best[name][entry]["wall"]:
                    best[name][entry] = dict(got, draw=min(got["draw"], best[name].get(
                        entry, got)["draw"]))
                else:
                    best[name][entry]["draw"] = min(best[name][entry]["draw"], got["draw"])
    differ = {}
    for entry in ENTRIES:
        data, pictures = [], []
        for i in range(len(names)):
            with open(os.path.join(work, f"{entry}-{i}.pkl"), "rb") as f:
                data.append(pickle.load(f))
            with open(os.path.join(work, f"{entry}-{i}.pkl.png"), "rb") as f:
                pictures.append(f.read())
        differ[entry] = same_data(*data) + ([] if pictures[0] == pictures[1] else ["picture"])
    return best, differ


def body(info, args):
    rounds = 1 if args.quick else args.rounds
    with tempfile.TemporaryDirectory(prefix="drillsim-orbits-quick-") as work:
        trees = {args.before: W.checkout(args.before, os.path.join(work, "before")),
                 "this source": os.path.join(R.REPO, "src")}
        best, differ = measure(trees, rounds, work)
    before, after = best[args.before], best["this source"]
    lines = ["## The quick gallery's orbit entries", "", R.stamp(info, COMMAND), "",
             f"`diagram_data(name, quick=True)` of `drillsim.figures.orbits` (the data of the "
             f"gallery entries `orbits-fig11` and `orbits-fig13`) and its figure "
             f"(`diagram_figure`, saved as the gallery saves it, PNG at 120 dpi), each in a "
             f"fresh process with its numba cache warm and matplotlib loaded, the source of "
             f"`{args.before}` and this source in turn, best of {rounds} round(s): the data's "
             "wall time (that process's CPU time) and the figure's, runs of the section map, "
             "the load average around each best run, and whether the two sources' data and "
             "pictures are the same:", "",
             f"| entry | before (`{args.before}`): data, figure | after (this source): data, "
             "figure | entry after / before | runs of the section map | load | data, picture |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for entry in ENTRIES:
        b, a = before[entry], after[entry]
        same = "the same, bit for bit" if not differ[entry] else \
            "differ: " + ", ".join(differ[entry][:6])
        ratio = (a["wall"] + a["draw"]) / (b["wall"] + b["draw"])
        lines.append(f"| `orbits-{entry}` | {R.fmt_time(b['wall'])} ({R.fmt_time(b['cpu'])}), "
                     f"{R.fmt_time(b['draw'])} | {R.fmt_time(a['wall'])} "
                     f"({R.fmt_time(a['cpu'])}), {R.fmt_time(a['draw'])} | {ratio:.2f} | "
                     f"{b['runs']} -> {a['runs']} | {b['load']:.2f}, {a['load']:.2f} | "
                     f"{same} |")
    met = all(after[e]["wall"] + after[e]["draw"] < 10.0 for e in ENTRIES)
    lines += ["", "Issue 21's aim, each quick orbit entry (its data and its figure) under 10 s "
              f"on this machine, is **{'met' if met else 'not met'}**."]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(R.section_main(__doc__, SECTION, body, options=(
        ("--before", dict(default="d06690b", help="the source timed against this one")),
        ("--rounds", dict(type=int, default=2, help="rounds of the two sources")))))
