"""Shared helpers of the benchmark scripts: machine information and docs/performance.md.

Every benchmark script owns one section of ``docs/performance.md``, delimited by

    <!-- BEGIN name -->
    ...
    <!-- END name -->

and rewrites only that block (:func:`replace_section`), so the scripts can run
in any order, on their own, without clobbering each other.  The file's header
(the machine block, itself a section named ``machine``) is refreshed by every
script; each section also carries its own one-line stamp (:func:`stamp`) so it
still says where and when it was measured after another script refreshed the
header on another machine.

Only the standard library is used, so a script can import this before it
decides how to import drillsim (e.g. in a subprocess with the JIT disabled).
"""

from __future__ import annotations

import datetime
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time

__all__ = ["REPO", "DOC", "machine_info", "machine_markdown", "stamp", "replace_section",
           "best_of", "run_python", "c_compiler", "section_main", "page_section_main"]

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(REPO, "docs", "performance.md")

_HEADER = """# Performance

Measured numbers, written by the scripts in `benchmarks/` (how to run them:
`benchmarks/README.md`).  Each section below belongs to one script, which rewrites it
whole on every run: do not edit between a section's `BEGIN`/`END` markers by hand.
Timings are wall-clock, best of several repeats, on the machine described here.
"""


def _cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def _os_name():
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return platform.system()


def c_compiler():
    """``(path, version line)`` of the system C compiler (``$CC`` or ``cc``), or ``None``."""
    cc = os.environ.get("CC") or "cc"
    path = shutil.which(cc)
    if path is None:
        return None
    try:
        out = subprocess.run([path, "--version"], capture_output=True, text=True,
                             timeout=30).stdout
        version = out.splitlines()[0].strip() if out else "unknown version"
    except (OSError, subprocess.SubprocessError):
        version = "unknown version"
    return path, version


def _module_version(name):
    try:
        mod = __import__(name)
    except Exception:  # noqa: BLE001 - any import failure means "not available"
        return None
    return getattr(mod, "__version__", "unknown")


def machine_info() -> dict:
    """CPU model and cores, OS, Python, numpy, numba (+ its LLVM), C compiler, date."""
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    info = {
        "cpu": _cpu_model(),
        "cores": os.cpu_count(),
        "usable_cores": usable,
        "os": f"{_os_name()} ({platform.system()} {platform.release()}, {platform.machine()})",
        "python": f"{platform.python_implementation()} {platform.python_version()}",
        "numpy": _module_version("numpy"),
        "numba": _module_version("numba"),
        "llvm": None,
        "cc": None,
        "date": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        "load": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
    }
    if info["numba"] is not None:
        try:
            import llvmlite
            import llvmlite.binding as llvm
            v = ".".join(str(x) for x in llvm.llvm_version_info)
            info["llvm"] = f"llvmlite {llvmlite.__version__}, LLVM {v}"
        except Exception:  # noqa: BLE001
            pass
    cc = c_compiler()
    if cc is not None:
        info["cc"] = cc[1]
    return info


def machine_markdown(info: dict) -> str:
    """The machine block as a small markdown table."""
    rows = [
        ("CPU", f"{info['cpu']}, {info['cores']} logical cores "
                f"({info['usable_cores']} usable)"),
        ("OS", info["os"]),
        ("Python", info["python"]),
        ("numpy", info["numpy"] or "not installed"),
        ("numba", (info["numba"] + (f" ({info['llvm']})" if info["llvm"] else ""))
         if info["numba"] else "not installed"),
        ("C compiler", info["cc"] or "none found"),
        ("date", info["date"]),
    ]
    lines = ["| machine | |", "| --- | --- |"]
    lines += [f"| {k} | {v} |" for k, v in rows]
    return "\n".join(lines)


def stamp(info: dict, command: str) -> str:
    """One line saying how, where and when a section was produced."""
    load = "" if info.get("load") is None else f", load average {info['load']:.2f} at the start"
    return (f"_Written by `{command}` on {info['date']} ({info['cpu']}, "
            f"{info['usable_cores']} cores{load}; {info['python']}, numba {info['numba']})._")


def _block(name, body):
    return f"<!-- BEGIN {name} -->\n{body.strip()}\n<!-- END {name} -->"


def _replace_or_append(text, name, body):
    block = _block(name, body)
    pattern = re.compile(r"<!-- BEGIN %s -->.*?<!-- END %s -->" % (re.escape(name), re.escape(name)),
                         re.S)
    if pattern.search(text):
        return pattern.sub(lambda m: block, text, count=1)
    return text.rstrip("\n") + "\n\n" + block + "\n"


def replace_section(name: str, body: str, info: dict | None = None, path: str = DOC) -> str:
    """Write ``body`` as the section ``name`` of ``path``, leaving other sections alone.

    Creates the file (with its header) when missing; refreshes the machine block
    when ``info`` is given.  Returns the path written.
    """
    if os.path.exists(path):
        with open(path) as f:
            text = f.read()
    else:
        text = _HEADER
    if info is not None:
        text = _replace_or_append(text, "machine", machine_markdown(info))
    text = _replace_or_append(text, name, body)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
    return path


def section_main(doc: str, name: str, body, argv=None, options=()) -> int:
    """The command line of a script that writes the one section ``name``.

    ``--quick`` (a smoke test, printed only) and ``--no-write`` (print only), and the
    script's own ``options`` (pairs ``(flag, add_argument keywords)``); ``body(info,
    args)`` makes the section's text.  Returns the exit status.
    """
    import argparse

    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--no-write", action="store_true")
    for flag, keywords in options:
        parser.add_argument(flag, **keywords)
    args = parser.parse_args(argv)
    info = machine_info()
    text = body(info, args)
    if args.quick or args.no_write:
        print(text)
    else:
        print(f"wrote {replace_section(name, text, info)}")
    return 0


def page_section_main(doc: str, name: str, body, path: str, argv=None) -> int:
    """The command line of a script that writes the section ``name`` of the docs page
    ``path`` (not performance.md: no machine block): ``body()`` makes its text;
    ``--no-write`` prints it only.  Returns the exit status."""
    import argparse

    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--no-write", action="store_true")
    args = parser.parse_args(argv)
    text = body()
    if args.no_write:
        print(text)
    else:
        print(f"wrote {replace_section(name, text, path=path)}")
    return 0


def fmt_time(sec) -> str:
    """A duration for a table: ``2.31 s``, ``12.9 ms``, ``588 µs``; ``-`` for none."""
    if sec is None or not math.isfinite(sec):
        return "-"
    if sec >= 1.0:
        return f"{sec:.2f} s"
    if sec >= 1e-3:
        return f"{sec * 1e3:.3g} ms"
    return f"{sec * 1e6:.3g} µs"


def best_of(fn, repeats: int):
    """``(best wall time, last return value)`` of ``repeats`` calls of ``fn()``."""
    best = float("inf")
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run_python(code: str, env: dict | None = None, timeout: float = 600.0):
    """Run ``code`` in a fresh interpreter (this one's executable); parse the JSON it prints last.

    Returns ``(parsed JSON, wall time of the whole process)``.  ``env`` entries are
    added to (``None`` values removed from) a copy of this process's environment.
    """
    full = dict(os.environ)
    for key, value in (env or {}).items():
        if value is None:
            full.pop(key, None)
        else:
            full[key] = value
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=full, cwd=REPO, timeout=timeout)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"subprocess failed ({proc.returncode}):\n{proc.stderr}")
    last = [line for line in proc.stdout.splitlines() if line.strip()][-1]
    return json.loads(last), wall
