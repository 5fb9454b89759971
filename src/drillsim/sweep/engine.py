"""The sweep driver: validation, chunks on an executor, the store and progress.

:func:`sweep` validates every argument and builds every cell before any work;
it then submits the chunks that are not already in the store to a
:class:`concurrent.futures.Executor` (costliest first), and as each chunk
completes writes it to the store, reports progress and fills the result.  The
executor does all the scheduling: a local process pool by default, any other
``Executor`` (a Dask cluster through ``distributed.Client(...).get_executor()``,
:class:`SerialExecutor` for in-process runs) when given.
"""

from __future__ import annotations

import concurrent.futures as cf
import math
import numbers
import os
import sys
import time
import typing

import numpy as np

from ..model import simulate
from ..params import Params
from .cell import FIELDS, empty_columns, map_dt, run_cell, MAP_STRETCHED_STEP
from .classify import RMS_TOLERANCE
from .grid import default_chunk_size, estimated_cost, make_chunks, make_grid
from .result import SweepResult
from .store import Store, arguments_key

__all__ = ["sweep", "SerialExecutor", "SweepProgress", "default_workers"]

#: Bumped whenever a classification rule changes (part of a store's key).
RULES_VERSION = 1


class SweepProgress(typing.NamedTuple):
    """What a progress callable receives after every finished chunk."""

    done: int          #: cells done (including those loaded from the store)
    total: int         #: cells of the grid
    computed: int      #: cells computed by this call
    elapsed: float     #: seconds since the work started
    rate: float        #: cells computed per second
    eta: float         #: estimated seconds left (nan before the first chunk)


class SerialExecutor(cf.Executor):
    """An :class:`~concurrent.futures.Executor` that runs each call at once, in this process.

    Handy for debugging and for small sweeps; the results are identical to
    those of any other executor.
    """

    def __init__(self):
        self._shutdown = False

    def submit(self, fn, /, *args, **kwargs):
        """Run ``fn(*args, **kwargs)`` now; returns a finished future."""
        if self._shutdown:
            raise RuntimeError("cannot submit to a SerialExecutor after shutdown")
        future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 - delivered through the future
            future.set_exception(exc)
        return future

    def shutdown(self, wait=True, *, cancel_futures=False):
        self._shutdown = True


def default_workers() -> int:
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def _exit_with_parent(parent_pid):
    """Pool initializer: end this worker when the sweep's process has gone (e.g. kill -9).

    Without it, the idle workers of a killed sweep would wait forever on their queue.
    """
    import threading

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="drillsim-sweep-parent-watch", daemon=True).start()


def _run_chunk(cells, revolutions, transient):
    """Worker entry point: simulate the cells ``[(params dict, dt), ...]`` of one chunk."""
    columns = empty_columns(len(cells))
    for i, (values, dt) in enumerate(cells):
        rec = run_cell(Params(**values), dt, revolutions, transient)
        for name, value in rec.items():
            columns[name][i] = value
    return columns


def _real(name, value, ok, valid):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) \
            or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    if not ok(float(value)):
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")
    return float(value)


def _cell_dts(grid, params, dt):
    """The step of every cell, validated (``0 < dt < tau_n0 / 4``) before any work."""
    out = np.empty(grid.size)
    for flat, p in enumerate(params):
        if dt is None:
            value = map_dt(p)
        elif callable(dt):
            value = dt(p)
        else:
            value = dt
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) \
                or not (0.0 < float(value) < p.tau_n0 / 4.0):
            raise ValueError(f"dt = {value!r} is out of range for the cell {grid.cell_values(flat)}; "
                             f"valid range: 0 < dt < tau_n0/4 = {p.tau_n0 / 4:.6g}")
        out[flat] = float(value)
    return out


def _dt_description(dt, dts):
    import hashlib

    digest = hashlib.sha256(np.ascontiguousarray(dts).tobytes()).hexdigest()
    if dt is None:
        rule = f"map default: min({MAP_STRETCHED_STEP} / sqrt(n psi), tau_n0 / 20)"
    elif callable(dt):
        rule = f"callable {getattr(dt, '__qualname__', repr(dt))}"
    else:
        rule = float(dt)
    return {"rule": rule, "sha256": digest}


class _Reporter:
    """Progress to stderr (or to a callable): cells done / total, cells per second, time left."""

    def __init__(self, progress, total, done, total_cost, done_cost):
        self.sink = progress
        self.total, self.done, self.computed = total, done, 0
        self.cost_left, self.cost_done = total_cost - done_cost, 0.0
        self.t0 = time.perf_counter()
        self.last_print = -math.inf
        self.tty = hasattr(sys.stderr, "isatty") and sys.stderr.isatty()

    def update(self, cells, cost):
        self.done += cells
        self.computed += cells
        self.cost_done += cost
        self.cost_left -= cost
        elapsed = time.perf_counter() - self.t0
        rate = self.computed / elapsed if elapsed > 0 else math.inf
        if self.done >= self.total:
            eta = 0.0
        elif self.cost_done > 0:
            eta = elapsed * max(self.cost_left, 0.0) / self.cost_done
        else:
            eta = (self.total - self.done) / rate if rate > 0 else math.nan
        info = SweepProgress(self.done, self.total, self.computed, elapsed, rate, eta)
        if callable(self.sink):
            self.sink(info)
        elif self.sink:
            self._print(info)
        return info

    def _print(self, info, final=False):
        now = info.elapsed
        if not final and info.done < info.total and now - self.last_print < (0.25 if self.tty else 5.0):
            return
        self.last_print = now
        line = (f"sweep: {info.done}/{info.total} cells ({100.0 * info.done / info.total:.1f}%), "
                f"{info.rate:.1f} cells/s, {'done in ' if info.done >= info.total else 'ETA '}"
                f"{_duration(info.elapsed if info.done >= info.total else info.eta)}")
        if self.tty:
            sys.stderr.write("\r" + line + ("\n" if info.done >= info.total else ""))
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


def _duration(seconds):
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    if seconds < 60:
        return f"{seconds}s"
    m, s = divmod(seconds, 60)
    if m < 60:
        return f"{m}m{s:02d}s"
    h, m = divmod(m, 60)
    return f"{h}h{m:02d}m"


def sweep(base_params, *, revolutions=300, transient=None, dt=None, chunk_size=None,
          executor=None, progress=True, store=None, **axes) -> SweepResult:
    """Run the full model on every cell of a parameter grid and classify each cell.

    Parameters
    ----------
    base_params : Params
        Values of the parameters that are not swept.
    **axes : sequence of float
        One or more of ``n, psi, beta, lam, W0, omega0`` with the values to sweep;
        the grid is their Cartesian product, in the order given.
    revolutions : float
        Bit revolutions simulated per cell (the paper's maps: 300).
    transient : float, optional
        Revolutions discarded before the measured window; default
        ``revolutions / 6`` (50 of 300).  ``0 <= transient < revolutions``.
    dt : float, callable or None
        The integrator step: ``None`` for :func:`~drillsim.sweep.cell.map_dt` (the
        map default, chosen in ``docs/maps.md``); a float for every cell; or a
        callable ``dt(params) -> float`` (e.g. :func:`drillsim.default_dt`).
    chunk_size : int, optional
        Cells per chunk (the unit of work and of the store); default from the
        number of cells only (:func:`~drillsim.sweep.grid.default_chunk_size`).
    executor : concurrent.futures.Executor, optional
        Where chunks run.  Default: a process pool on all usable cores, created and
        shut down by this call.  A Dask cluster: ``distributed.Client(...).get_executor()``.
        :class:`SerialExecutor` runs in this process.
    progress : bool or callable
        ``True``: cells done, rate and time left on stderr; ``False``: silent; a
        callable receives a :class:`SweepProgress` after every chunk.
    store : str or os.PathLike, optional
        Directory where finished chunks are written as they complete; a sweep
        started again with the same arguments resumes from it.  A store made
        with other arguments is refused (:class:`~drillsim.sweep.store.StoreMismatchError`).

    Returns
    -------
    SweepResult
        Regimes and figures as arrays shaped like the grid.

    Raises
    ------
    ValueError
        For an invalid argument (named), before any work is done.
    """
    from .. import __version__

    grid = make_grid(base_params, axes)
    revolutions = _real("revolutions", revolutions, lambda v: v > 0, "revolutions > 0")
    if transient is None:
        transient = revolutions / 6.0
    transient = _real("transient", transient, lambda v: 0 <= v < revolutions,
                      f"0 <= transient < revolutions = {revolutions:g}")
    if dt is not None and not callable(dt):
        _real("dt", dt, lambda v: v > 0, "dt > 0")
    if chunk_size is None:
        chunk_size = default_chunk_size(grid.size)
    elif isinstance(chunk_size, bool) or not isinstance(chunk_size, numbers.Integral) \
            or chunk_size < 1:
        raise ValueError(f"chunk_size must be an integer >= 1, got {chunk_size!r}")
    chunk_size = int(chunk_size)
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise ValueError(f"executor must be a concurrent.futures.Executor, got {executor!r}")
    if not (isinstance(progress, bool) or callable(progress)):
        raise ValueError(f"progress must be True, False or a callable, got {progress!r}")
    if store is not None and not isinstance(store, (str, os.PathLike)):
        raise ValueError(f"store must be a directory path, got {store!r}")

    params = [grid.cell_params(flat) for flat in range(grid.size)]
    dts = _cell_dts(grid, params, dt)
    cells = [(p.as_dict(), float(d)) for p, d in zip(params, dts)]
    costs = np.array([estimated_cost(p, d, revolutions) for p, d in zip(params, dts)])
    chunks = make_chunks(grid.size, chunk_size)
    arguments = {
        "drillsim_version": __version__,
        "base": base_params.as_dict(),
        "grid": [[name, axis.tolist()] for name, axis in zip(grid.dims, grid.coords)],
        "revolutions": revolutions,
        "transient": transient,
        "dt": _dt_description(dt, dts),
        "chunk_size": chunk_size,
        "classification": {"rules_version": RULES_VERSION, "rms_tolerance": RMS_TOLERANCE},
        "fields": list(FIELDS),
    }

    columns = empty_columns(grid.size)
    st = Store.open(store, arguments, len(chunks)) if store is not None else None
    loaded = st.load(chunks, FIELDS) if st is not None else {}
    for chunk in chunks:
        if chunk.index in loaded:
            for name, values in loaded[chunk.index].items():
                columns[name][chunk.start:chunk.stop] = values
    todo = [c for c in chunks if c.index not in loaded]
    chunk_cost = {c.index: float(costs[c.start:c.stop].sum()) for c in chunks}
    todo.sort(key=lambda c: (-chunk_cost[c.index], c.index))   # costliest first
    reporter = _Reporter(progress, grid.size, grid.size - sum(len(c) for c in todo),
                         float(costs.sum()), sum(chunk_cost[i] for i in loaded))

    t0 = time.perf_counter()
    own = executor is None and len(todo) > 0
    if own:
        simulate(Params.preset("fig11"), revolutions=0.01, record_every=0)   # load the JIT
        executor = cf.ProcessPoolExecutor(max_workers=max(1, min(default_workers(), len(todo))),
                                          initializer=_exit_with_parent,
                                          initargs=(os.getpid(),))
    futures = {}
    try:
        for c in todo:
            futures[executor.submit(_run_chunk, cells[c.start:c.stop], revolutions,
                                    transient)] = c
        for future in cf.as_completed(futures):
            c = futures.pop(future)
            result = future.result()
            if st is not None:
                st.write(c, result)
            for name, values in result.items():
                columns[name][c.start:c.stop] = values
            reporter.update(len(c), chunk_cost[c.index])
    except BaseException:
        for future in futures:
            future.cancel()
        raise
    finally:
        if own:
            executor.shutdown(wait=True, cancel_futures=True)
    stats = {"wall_time": time.perf_counter() - t0, "cells_computed": sum(len(c) for c in todo),
             "cells_loaded": sum(len(c) for c in chunks if c.index in loaded),
             "chunks": len(chunks)}
    return SweepResult(grid.base, grid.dims, grid.coords,
                       {name: values.reshape(grid.shape) for name, values in columns.items()},
                       attrs={"revolutions": revolutions, "transient": transient,
                              "chunk_size": chunk_size, "key": arguments_key(arguments),
                              "drillsim_version": __version__, "dt": arguments["dt"]["rule"]},
                       stats=stats)
