"""The quick gallery (README's first command) in one process and in parallel; writes its
section of docs/performance.md.

Run from the repository root with the project's Python:

    python benchmarks/bench_gallery.py

In ONE run, ``python -m drillsim figures --quick`` (every entry, ``--docs ""``) in a fresh
process, with ``--workers 1`` (every entry in that process, one after the other) and with
the default (one process per usable core: the kernel classes compiled at the same time,
the longest entries first), each from an empty numba cache (what a fresh install pays)
and again with that cache warm.  It reports the wall time of each, the two slowest
entries' own times (the bifurcation diagrams), and checks that the two builds wrote the
same data for every entry.

Options: ``--quick`` (printed only), ``--no-write``.  About six minutes on a 2-core
machine.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import _report as R  # noqa: E402

SECTION = "gallery"
COMMAND = "python benchmarks/bench_gallery.py"
ENTRY_LINE = re.compile(r"^\s*(\S.*?): (\S+)\s+([0-9.]+) s$")


def build(out, cache, workers):
    """``(wall seconds, {entry: seconds})`` of one gallery build in a fresh process."""
    command = [sys.executable, "-m", "drillsim", "figures", "--quick", "--out", out,
               "--docs", ""] + ([] if workers is None else ["--workers", str(workers)])
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    start = time.perf_counter()
    proc = subprocess.run(command, capture_output=True, text=True, env=env, cwd=R.REPO,
                          timeout=3600)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"the build failed ({proc.returncode}):\n{proc.stderr}")
    entries = {m.group(1): float(m.group(3)) for line in proc.stdout.splitlines()
               if (m := ENTRY_LINE.match(line))}
    return wall, entries


def same_data(a, b):
    """The entries whose saved data differ between the builds in ``a`` and ``b``."""
    sys.path.insert(0, os.path.join(R.REPO, "src"))
    import numpy as np
    from drillsim.gallery import load_data

    differ = []
    for name in sorted(os.listdir(os.path.join(a, "data"))):
        x, y = (load_data(os.path.join(d, "data", name)) for d in (a, b))
        equal = x.keys() == y.keys() and all(
            np.array_equal(x[k], y[k], equal_nan=x[k].dtype.kind in "fc")
            if isinstance(x[k], np.ndarray) else x[k] == y[k] for k in x)
        if not equal:
            differ.append(name[:-4])
    return differ


def body(info, args):
    rows, outs = [], {}
    with tempfile.TemporaryDirectory(prefix="drillsim-gallery-") as work:
        for label, workers in (("one process (`--workers 1`)", 1),
                               ("one process per core (the default)", None)):
            cache = tempfile.mkdtemp(dir=work)
            for state in ("empty", "warm"):
                out = os.path.join(work, f"{workers}-{state}")
                wall, entries = build(out, cache, workers)
                slow = sorted(entries.items(), key=lambda kv: -kv[1])[:2]
                rows.append(f"| {label} | {state} | **{R.fmt_time(wall)}** | "
                            + ", ".join(f"{k} {v:.1f} s" for k, v in slow) + " |")
                outs[(workers, state)] = out
        differ = same_data(outs[(1, "warm")], outs[(None, "warm")])
    lines = ["## The quick gallery, in one process and in parallel", "",
             R.stamp(info, COMMAND), "",
             "`python -m drillsim figures --quick` (every entry) in a fresh process, from an "
             "empty numba cache (a fresh install's first run, the installation itself not "
             "counted) and again with it warm:", "",
             "| processes | numba cache | wall time | the two slowest entries' own times |",
             "| --- | --- | --- | --- |", *rows, "",
             "The data of every entry are the same from both builds: "
             + ("yes." if not differ else f"**no**, they differ for {', '.join(differ)}.")]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(R.section_main(__doc__, SECTION, body))
