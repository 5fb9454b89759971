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
import multiprocessing
import os
import sys
import time
import typing
import warnings
from collections.abc import Callable

import numpy as np

from .. import _validation as V
from .._cores import usable_cores
from .._version import __version__
from ..accuracy import initial_step
from ..control.top_drive import TopDrive
from ..driver import check_first_attempt, step_value, tolerance_steps
from ..integrator import DEFAULT_TIME_LIMIT, check_duration, run_span
from ..params import Params
from ..string.driven import DrivenString
from ..string.maps import describe_string, sweep_string
from ..string.reduction import Reduction
from ..string.system import StringSystem
from .cell import (FIELDS, MAP_STRETCHED_STEP, empty_columns, failed_record, finish_columns,
                   map_dt, run_cell)
from ..classify import RMS_TOLERANCE
from .grid import (START_DIM, default_chunk_size, describe_top_drive, estimated_cost,
                   make_chunks, make_grid, top_drive_from)
from .result import SweepResult
from .store import Store, arguments_key

__all__ = ["sweep", "SerialExecutor", "SweepProgress", "NoCellResult", "default_workers",
           "pool_context", "stability_limit"]

class NoCellResult(RuntimeError):
    """Every cell of a map failed: there is nothing to read (:func:`sweep`'s "Raises")."""


#: Bumped whenever a classification rule changes (part of a store's key).
RULES_VERSION = 1
#: The largest grid :func:`sweep` accepts unless ``max_cells`` is raised.
DEFAULT_MAX_CELLS = 10 ** 6
#: With a controlled top drive, the map's default step is at most this share of the drive's
#: RK4 stability limit (:meth:`drillsim.TopDrive.stability_limit`): at half of it the
#: scheme still damps the top's fastest motion (its factor per step 0.28 against the exact
#: 0.25 for a real eigenvalue), where at the limit itself it would barely damp it.
MAP_TOP_DRIVE_SHARE = 0.5
#: Rough memory of one cell during a sweep's set-up and in its result (its parameters,
#: its step, its records), for the message of a grid refused by ``max_cells``.
SETUP_BYTES_PER_CELL = 1000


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

    def __init__(self) -> None:
        self._shutdown = False

    def submit(self, fn: Callable, /, *args, **kwargs) -> cf.Future:
        """Run ``fn(*args, **kwargs)`` now; returns a finished future."""
        if self._shutdown:
            raise RuntimeError("cannot submit to a SerialExecutor after shutdown")
        future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 - delivered through the future
            future.set_exception(exc)
        return future

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._shutdown = True


def default_workers() -> int:
    """The number of cores this process may use: its CPU affinity, at most the environment
    variable ``DRILLSIM_WORKERS`` (a positive integer) where it is set."""
    return usable_cores()


def pool_context() -> multiprocessing.context.BaseContext:
    """The start method of the default pool: ``forkserver`` where there is one, else ``spawn``.

    Never ``fork``: a forked worker would inherit the parent's threads' locks (the
    tolerance's companion thread, a user's) and the open files, among them the lock of
    a store, which it would then hold after a ``kill -9`` of the sweep; and the same
    method on every Python from 3.10 (3.14 no longer forks by default).  The fork
    server imports drillsim and loads the compiled kernels once
    (``drillsim.sweeps._warm``), so that every worker it forks starts warm.
    """
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["drillsim.sweeps._warm"])
    return ctx


def _start_pool_server() -> None:
    """Start the fork server now (it imports drillsim while the sweep sets its cells up)."""
    if pool_context().get_start_method() == "forkserver":
        from multiprocessing import forkserver

        forkserver.ensure_running()


def _check_not_bootstrapping() -> None:
    """Refuse a sweep started by a worker of another sweep as it imports the main script."""
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        raise RuntimeError(
            "drillsim.sweep was called while a worker of a sweep was starting: the script "
            "calls it when it is imported; put the call under `if __name__ == \"__main__\":` "
            "(the sweep's workers are started by a fork server, which imports the main "
            "script; docs/maps.md)")


def _exit_with_driver(alive):
    """Pool initializer: end this worker as soon as the sweep's process has gone.

    ``alive`` is the reading end of a pipe whose only writer is the sweep's process: it
    reads end-of-file when that process ends, even by ``kill -9``, and the worker then
    ends at once, busy or idle (the compiled kernels release the GIL), instead of
    computing a chunk nobody will read, or waiting forever on its queue.  (The workers'
    parent is the fork server, which lives as long as they do: watching it would not do.)
    """
    import threading

    def watch():
        try:
            alive.recv_bytes()
        except (EOFError, OSError):
            pass
        os._exit(1)

    threading.Thread(target=watch, name="drillsim-sweep-driver-watch", daemon=True).start()


def _run_chunk(cells, revolutions, transient, tol=None, string=None):
    """Worker entry point: simulate the cells ``[(params dict, dt, dphi0, top drive), ...]``
    of one chunk.

    With ``tol`` the cells' ``dt`` are None and each cell chooses its step.  A cell's top
    drive is the dict of :func:`~drillsim.sweeps.grid.describe_top_drive`, or None;
    ``string`` the :class:`~drillsim.string.system.StringSystem` of every cell, or None.

    A cell that raises is recorded as ``failed`` with the exception's text, and the
    chunk goes on with the next cell (on every executor: this runs in the worker).
    """
    columns = empty_columns(len(cells))
    accuracy = {} if tol is None else {"tol": tol}
    if string is not None:
        accuracy["string"] = string
    for i, (values, dt, dphi0, drive) in enumerate(cells):
        try:
            drive = {} if drive is None else {"top_drive": top_drive_from(drive)}
            rec = run_cell(Params(**values), dt, revolutions, transient, dphi0=dphi0,
                           **accuracy, **drive)
        except Exception as exc:  # noqa: BLE001 - recorded in the cell, the sweep goes on
            rec = failed_record(math.nan if dt is None else dt, f"{type(exc).__name__}: {exc}")
        for name, value in rec.items():
            columns[name][i] = value
    return finish_columns(columns)


def _failed_chunk(cells, exc):
    """The records of a chunk whose work itself failed (a worker lost, an executor error)."""
    columns = empty_columns(len(cells))
    for i, (_, dt, _, _) in enumerate(cells):
        rec = failed_record(math.nan if dt is None else dt,
                            f"the chunk's work failed: {type(exc).__name__}: {exc}")
        for name, value in rec.items():
            columns[name][i] = value
    return finish_columns(columns)


def _cell_dts(grid, params, drives, dt, tol, revolutions, transient, string=None):
    """The step of every parameter cell, validated as :func:`~drillsim.simulate` validates
    it, before any work.

    Each step passes :func:`~drillsim.arguments.step_value` (``0 < dt < tau_n0 / 4`` and
    within the stability limit) and, with a controlled top drive, is within the drive's
    stability limit (the map default: ``MAP_TOP_DRIVE_SHARE`` of it at most), and the
    longest run of a drilling cell (its transient or half its window,
    :func:`~drillsim.sweeps.cell.run_cell`) passes simulate's duration guard at its
    default ``time_limit``.  With ``tol``, the step is the first one the
    tolerance search would try.  On a ``string`` its RK4 stability limit
    (:meth:`~drillsim.string.system.StringSystem.step_limit`) stands for the drive's.
    A callable ``dt`` is called once per cell; what it raises propagates unchanged.
    """
    longest = max(transient, 0.5 * (revolutions - transient))
    out = np.empty(len(params))
    for flat, (p, drive) in enumerate(zip(params, drives)):
        limit = stability_limit(drive, string)
        if tol is not None:
            value = tolerance_steps(p, tol, initial_step, limit)[0]
        elif dt is None:
            value = min(map_dt(p), MAP_TOP_DRIVE_SHARE * limit)
        elif callable(dt):
            value = dt(p)
        else:
            value = dt
        cell = f"the cell {grid.cell_values(flat * max(1, len(grid.starts)))}"
        try:
            value = step_value(p, value)
            if value > limit:
                what = ("the top drive's controller (docs/control.md)" if string is None
                        else "the string (its highest kept mode or its top drive's "
                        "controller; docs/string.md)")
                raise ValueError(f"dt = {value!r} is beyond the stability limit of {what}: "
                                 f"RK4 needs dt <= {limit:.6g} here")
        except ValueError as exc:
            raise ValueError(f"{exc} ({cell})") from None
        try:
            if p.drilling:
                (check_duration if tol is None else check_first_attempt)(
                    run_span(p, math.inf, longest), value, DEFAULT_TIME_LIMIT)
        except ValueError as exc:
            raise ValueError(f"{exc} ({cell}; a sweep's cells run with simulate's "
                             f"time_limit = {DEFAULT_TIME_LIMIT:g} s: fewer revolutions, or "
                             "a larger dt)") from None
        out[flat] = value
    return out


def stability_limit(drive: TopDrive | None, string: StringSystem | None) -> float:
    """The RK4 stability limit of a run with ``drive`` at the top of ``string`` (either may
    be None): the controlled top drive's, the string's, or both together's
    (:meth:`~drillsim.string.DrivenString.step_limit`); ``inf`` for the paper's model."""
    controlled = drive is not None and not drive.is_stiff
    if string is None:
        return drive.stability_limit() if controlled else math.inf
    return DrivenString.of(string, drive).step_limit() if controlled else string.step_limit()


def _dt_description(dt, dts, top_drive=None, string=None):
    import hashlib

    digest = hashlib.sha256(np.ascontiguousarray(dts).tobytes()).hexdigest()
    if dt is None:
        rule = f"map default: min({MAP_STRETCHED_STEP} / sqrt(n psi), tau_n0 / 20"
        controlled = top_drive is not None and not top_drive.is_stiff
        if controlled and string is None:
            rule += f", {MAP_TOP_DRIVE_SHARE:g} x the top drive's stability limit"
        if string is not None:
            rule += (f", {MAP_TOP_DRIVE_SHARE:g} x the "
                     f"{'driven ' if controlled else ''}string's stability limit")
        rule += ")"
    elif callable(dt):
        rule = f"callable {getattr(dt, '__qualname__', repr(dt))}"
    else:
        rule = float(dt)
    return {"rule": rule, "sha256": digest}


class _Reporter:
    """Progress: a tqdm bar (a widget in Jupyter) or a plain line on stderr, or a callable.

    ``progress=True`` uses a tqdm bar when tqdm is installed (a widget in Jupyter with
    ipywidgets, ``drillsim._progress``), and otherwise
    writes a line to stderr every 5 s (an updating line on a terminal).
    """

    def __init__(self, progress, total, done, total_cost, done_cost):
        self.sink = progress
        self.total, self.done, self.computed = total, done, 0
        self.cost_left, self.cost_done = total_cost - done_cost, 0.0
        self.t0 = time.perf_counter()
        self.last_print = -math.inf
        self.tty = hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
        self.bar = _tqdm_bar(total, done) if progress is True else None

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
        elif self.bar is not None:
            self.bar.update(cells)
        elif self.sink:
            self._print(info)
        return info

    def close(self):
        if self.bar is not None:
            self.bar.close()
            self.bar = None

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


def _tqdm_bar(total, done):
    """A tqdm bar over the cells (``drillsim._progress.progress_bar``), or None when
    tqdm is not installed."""
    from .._progress import progress_bar

    return progress_bar(total, initial=done, unit="cells", desc="sweep", smoothing=0.1,
                        file=sys.stderr)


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


def sweep(base_params: Params, *, revolutions: float = 300, transient: float | None = None,
          dt: float | Callable[[Params], float] | None = None, chunk_size: int | None = None,
          executor: cf.Executor | None = None, workers: int | None = None,
          progress: bool | Callable[[SweepProgress], object] = True,
          store: str | os.PathLike | None = None, starts: dict | None = None,
          tol: float | None = None, max_cells: int = DEFAULT_MAX_CELLS,
          top_drive: TopDrive | None = None,
          string: StringSystem | Reduction | None = None, **axes) -> SweepResult:
    """Run the full model on every cell of a parameter grid and classify each cell.

    Parameters
    ----------
    base_params : Params
        Values of the parameters that are not swept (its :attr:`~Params.scales`
        are carried to the result).
    **axes : sequence of float
        One or more of ``n, psi, beta, lam, W0, omega0`` with the values to sweep, and
        with a controlled ``top_drive`` its groups ``inertia, kp, ki, kt, torque_limit``
        (a ``(kp, ki)`` map at one operating point); the grid is their Cartesian product,
        in the order given.
    revolutions : float
        Bit revolutions simulated per cell (the paper's maps: 300).
    transient : float, optional
        Revolutions discarded before the measured window; default
        ``revolutions / 6`` (50 of 300).  ``0 <= transient < revolutions``.
    dt : float, callable or None
        The integrator step: ``None`` for :func:`~drillsim.sweeps.cell.map_dt` (the
        map default, chosen in ``docs/maps.md``); a float for every cell; or a
        callable ``dt(params) -> float`` (e.g. :func:`drillsim.default_dt`).
    tol : float, optional
        Instead of ``dt``: every cell chooses its step for this relative accuracy of its
        window's values, with two companion runs (:mod:`drillsim.accuracy`), about 1.75
        times the work of one run; the field ``error_estimate`` holds each cell's
        estimate.  A map needs regimes more than digits: the default map step is cheaper.
    chunk_size : int, optional
        Cells per chunk (the unit of work and of the store); default from the
        number of cells only (:func:`~drillsim.sweeps.grid.default_chunk_size`).
    executor : concurrent.futures.Executor, optional
        Where chunks run.  Default: a process pool on all usable cores, created and
        shut down by this call, its workers started by a fork server (spawned where
        there is none; never forked, :func:`pool_context`): a script that sweeps needs
        the ``if __name__ == "__main__":`` guard.  A Dask cluster:
        ``distributed.Client(...).get_executor()``.
        :class:`SerialExecutor` runs in this process.
    workers : int, optional
        Processes of the default pool (default: every usable core,
        :func:`default_workers`); ``1`` runs in this process (:class:`SerialExecutor`).
        Not with ``executor``.
    progress : bool or callable
        ``True``: a tqdm bar counting cells where tqdm is installed (a widget in
        Jupyter with the ``notebook`` extra, the text bar without ipywidgets),
        otherwise a line on stderr with the cells done, the rate and the time left;
        ``False``: silent; a callable receives a :class:`SweepProgress` after every
        chunk.
    store : str or os.PathLike, optional
        Directory where finished chunks are written as they complete; a sweep
        started again with the same arguments resumes from it.  A store made
        with other arguments is refused (:class:`~drillsim.sweeps.store.StoreMismatchError`),
        and so is a store that another sweep has open
        (:class:`~drillsim.sweeps.store.StoreBusyError`).
    starts : dict of str -> float, optional
        Named initial conditions: every point of the grid is run once from each,
        and the result gets a last dimension ``"start"`` with these names as
        coordinates.  Each value is the initial kick ``dphi0 / omega0`` of
        :func:`drillsim.simulate` (``1e-3``: drillsim's default start near the
        nominal equilibrium; ``-0.95``: the bit turning at 5 % of ``omega0``; ``-1``:
        the bit at rest), a finite number ``>= -1``.  Without ``starts`` every cell
        runs from the default start and the result has no start dimension.

    top_drive : drillsim.TopDrive, optional
        The drive of every cell (``docs/control.md``; default the paper's stiff drive).
        The groups on the axes replace its own
        (:func:`~drillsim.sweeps.grid.drive_with`: a soft-torque tuning swept over
        ``inertia`` is tuned again for each).  The records then hold the surface torque's
        extremes ``min_surface_torque`` and ``max_surface_torque`` (NaN without a
        controlled drive), the result's ``top_drive`` and ``attrs["top_drive"]`` the
        drive (:func:`~drillsim.sweeps.grid.describe_top_drive`).  The map's default step
        is at most ``MAP_TOP_DRIVE_SHARE`` (0.5) of the drive's stability limit; a given
        ``dt`` beyond the limit is refused.  A set-point schedule ``omega_ref`` is refused
        (the cells run on revolutions).
    string : drillsim.string.StringSystem or drillsim.string.Reduction, optional
        The string above the bit of every cell (:func:`drillsim.simulate`'s ``string=``,
        ``docs/string.md``; dimensionless, so the swept groups leave it unchanged); with a
        controlled ``top_drive``, that drive at its top
        (:class:`~drillsim.string.DrivenString`).  The records then hold its surface torque's
        extremes, the result's ``attrs["string_system"]`` the string
        (:func:`~drillsim.string.maps.describe_string`); the map's default step is at
        most ``MAP_TOP_DRIVE_SHARE`` of the string's RK4 limit, a given ``dt`` beyond the
        limit is refused.
    max_cells : int
        The largest grid accepted (default one million cells, a 1000 x 1000 map); a
        larger one is refused before its set-up (which alone needs about 1 kB of
        memory per cell), with its size: raise it to run one.

    Returns
    -------
    SweepResult
        Regimes and figures as arrays shaped like the grid (and the starts).
        A cell that raised, whose integrator failed or whose measured window was
        empty is ``failed``, with the reason in ``result.error``
        (:meth:`SweepResult.failures` lists them); the other cells are unaffected.

    Raises
    ------
    ValueError
        For an invalid argument (named), before any work is done: what
        :func:`drillsim.simulate` refuses for a cell (a step beyond the stability
        limit, a run longer than its duration guard allows) is refused for the sweep.
    NoCellResult
        A ``RuntimeError``: every cell failed (the map would hold nothing), with the
        first failed cell's parameters and error; a store keeps the records.

    Notes
    -----
    Exceptions of a user's callable (``dt``, ``progress``) propagate unchanged.
    """
    _check_not_bootstrapping()
    max_cells = V.integer("max_cells", max_cells, ge=1)
    grid = make_grid(base_params, axes, starts, top_drive)
    string = sweep_string(string)
    if grid.size > max_cells:
        raise ValueError(f"the grid has {grid.size:.4g} cells ({' x '.join(map(str, grid.shape))})"
                         f", more than max_cells = {max_cells:g}; its set-up alone would need "
                         f"about {grid.size * SETUP_BYTES_PER_CELL / 2 ** 30:.3g} GiB of memory: "
                         "use coarser axes, or raise max_cells")
    run = _RunSettings.validate(grid, revolutions, transient, dt, tol, chunk_size)
    executor = _checked_executor(executor, workers)
    if not (isinstance(progress, bool) or callable(progress)):
        raise ValueError(f"progress must be True, False or a callable, got {progress!r}")
    if store is not None and (isinstance(store, bytes)
                              or not isinstance(store, (str, os.PathLike))):
        raise ValueError(f"store must be a directory path, got {store!r}")

    cells, costs, param_dts = _cells(grid, run, dt, string)      # every cell's step validated
    if executor is None:
        _start_pool_server()
    chunks = make_chunks(grid.size, run.chunk_size)
    arguments = _store_arguments(grid, run, dt, param_dts, string)

    columns = empty_columns(grid.size)
    info = {"scales": base_params.as_dict().get("scales")}
    st = Store.open(store, arguments, len(chunks), info=info) if store is not None else None
    try:
        loaded = _load(st, chunks, columns)
        todo, chunk_cost = _ordered_work(chunks, loaded, costs)
        reporter = _Reporter(progress, grid.size, grid.size - sum(len(c) for c in todo),
                             float(costs.sum()), sum(chunk_cost[i] for i in loaded))
        t0 = time.perf_counter()
        try:
            lost = _compute(todo, cells, run.revolutions, run.transient, run.tol, executor,
                            workers, st, columns, reporter, chunk_cost, string)
        finally:
            reporter.close()
    finally:
        if st is not None:
            st.close()
    stats = {"wall_time": time.perf_counter() - t0, "cells_computed": sum(len(c) for c in todo),
             "cells_loaded": sum(len(c) for c in chunks if c.index in loaded),
             "chunks": len(chunks), "chunks_lost": lost}
    result = _assemble(grid, run, columns, arguments, stats)
    failed = int(np.count_nonzero(result.data["error"] != ""))
    if failed == grid.size:
        raise NoCellResult(f"sweep: no cell gave a result ({failed} of {grid.size} failed), e.g. "
                           f"{_first_failure(result)}"
                           + ("; the store keeps their records" if store is not None else ""))
    if failed and progress is not False:
        warnings.warn(f"sweep: {failed} of {grid.size} cells failed; result.failures() lists "
                      "them with their parameters and errors", RuntimeWarning, stacklevel=2)
    return result


def _first_failure(result):
    """The first failed cell of ``result``: its parameters and its error, in one line."""
    first = result.failures()[0]
    where = ", ".join(f"{k} = {v:.6g}" for k, v in first["params"].items())
    return f"at {where}: {first['error']}" if where else first["error"]


class _RunSettings(typing.NamedTuple):
    """The validated settings of every cell's run and of the chunks."""

    revolutions: float
    transient: float
    tol: float | None
    chunk_size: int

    @classmethod
    def validate(cls, grid, revolutions, transient, dt, tol, chunk_size):
        """Check ``revolutions``, ``transient``, ``dt`` (a number), ``tol``, ``chunk_size``."""
        revolutions = V.real("revolutions", revolutions, gt=0)
        if transient is None:
            transient = revolutions / 6.0
        transient = V.real("transient", transient, ge=0, lt=revolutions,
                           valid=f"0 <= transient < revolutions = {revolutions:g}")
        if dt is not None and not callable(dt):
            V.real("dt", dt, gt=0)
        if tol is not None:
            if dt is not None:
                raise ValueError("give dt (a fixed step) or tol (an accuracy), not both")
            tol = V.real("tol", tol, gt=0, lt=1, valid="0 < tol < 1 (a relative error)")
        if chunk_size is None:
            chunk_size = default_chunk_size(grid.size)
        return cls(revolutions, transient, tol, V.integer("chunk_size", chunk_size, ge=1))


def _checked_executor(executor, workers):
    """``executor`` checked against ``workers``: a :class:`SerialExecutor` for ``workers=1``."""
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise ValueError(f"executor must be a concurrent.futures.Executor, got {executor!r}")
    if workers is not None:
        workers = V.integer("workers", workers, ge=1)
        if executor is not None:
            raise ValueError("give at most one of executor= and workers=")
        if workers == 1:
            executor = SerialExecutor()
    elif executor is None:
        usable_cores()          # a bad DRILLSIM_WORKERS is said before any work
    return executor


def _cells(grid, run, dt, string=None):
    """Every cell's work ``(params dict, dt, dphi0, top drive)``, its estimated cost, and
    the steps.

    The steps are validated for every parameter point (:func:`_cell_dts`) before any work.
    """
    n_params = int(np.prod(grid.param_shape, dtype=np.int64))
    per_point = max(1, len(grid.starts))
    params = [grid.cell_params(flat * per_point) for flat in range(n_params)]
    drives = [grid.cell_top_drive(flat * per_point) for flat in range(n_params)]
    param_dts = _cell_dts(grid, params, drives, dt, run.tol, run.revolutions, run.transient,
                          string)
    cells, costs = [], np.empty(grid.size)
    for flat in range(grid.size):
        p, d = params[flat // per_point], float(param_dts[flat // per_point])
        kick = grid.cell_kick(flat)
        cells.append((p.as_dict(scales=False), None if run.tol is not None else d,
                      None if kick is None else kick * p.omega0,
                      describe_top_drive(drives[flat // per_point])))
        # with a tolerance: the first step it would try, and three runs (dt, 2 dt, 4 dt)
        costs[flat] = (estimated_cost(p, d, run.revolutions) if run.tol is None else
                       1.75 * estimated_cost(p, initial_step(p, run.tol), run.revolutions))
    return cells, costs, param_dts


def _store_arguments(grid, run, dt, param_dts, string=None):
    """What a store is keyed by: everything that decides the cells' records."""
    arguments = {
        "drillsim_version": __version__,
        "base": grid.base.as_dict(scales=False),
        "grid": [[name, axis.tolist()] for name, axis in zip(grid.dims, grid.coords)],
        "revolutions": run.revolutions,
        "transient": run.transient,
        "dt": ({"rule": f"tol = {run.tol!r}"} if run.tol is not None
               else _dt_description(dt, param_dts, grid.top_drive, string)),
        "chunk_size": run.chunk_size,
        "classification": {"rules_version": RULES_VERSION, "rms_tolerance": RMS_TOLERANCE},
        "fields": list(FIELDS),
    }
    if grid.starts:
        arguments["starts"] = [[name, kick] for name, kick in grid.starts]
    if grid.top_drive is not None:
        arguments["top_drive"] = describe_top_drive(grid.top_drive)
    if string is not None:
        arguments["string"] = describe_string(string)
    return arguments


def _load(st, chunks, columns):
    """Fill ``columns`` with the chunks already in the store; returns them by chunk index."""
    loaded = st.load(chunks, FIELDS) if st is not None else {}
    for chunk in chunks:
        if chunk.index in loaded:
            for name, values in loaded[chunk.index].items():
                columns[name][chunk.start:chunk.stop] = values
    return loaded


def _ordered_work(chunks, loaded, costs):
    """The chunks still to compute, costliest first, and the estimated cost of every chunk."""
    todo = [c for c in chunks if c.index not in loaded]
    chunk_cost = {c.index: float(costs[c.start:c.stop].sum()) for c in chunks}
    todo.sort(key=lambda c: (-chunk_cost[c.index], c.index))
    return todo, chunk_cost


def _assemble(grid, run, columns, arguments, stats):
    """The :class:`SweepResult` of the filled ``columns``, shaped like the grid."""
    columns = finish_columns(columns)
    dims = grid.dims + ((START_DIM,) if grid.starts else ())
    coords = list(grid.coords) + ([[name for name, _ in grid.starts]] if grid.starts else [])
    attrs = {"revolutions": run.revolutions, "transient": run.transient,
             "chunk_size": run.chunk_size, "key": arguments_key(arguments),
             "drillsim_version": __version__, "dt": arguments["dt"]["rule"]}
    if grid.top_drive is not None:
        attrs["top_drive"] = arguments["top_drive"]
    if "string" in arguments:
        attrs["string_system"] = arguments["string"]
    return SweepResult(grid.base, dims, coords,
                       {name: values.reshape(grid.shape) for name, values in columns.items()},
                       attrs=attrs, stats=stats, starts=dict(grid.starts) if grid.starts else None)


def _compute(todo, cells, revolutions, transient, tol, executor, workers, st, columns,
             reporter, chunk_cost, string=None):
    """Run the chunks ``todo`` on the executor, filling ``columns`` and the store.

    Returns the number of chunks whose work failed as a whole (a lost worker, an
    executor error): their cells are recorded as ``failed`` in the result but not
    written to the store, so that the next run computes them again.
    """
    own = executor is None and len(todo) > 0
    if own:
        context = pool_context()
        alive, alive_writer = context.Pipe(duplex=False)
        executor = cf.ProcessPoolExecutor(max_workers=max(1, min(workers or default_workers(),
                                                                 len(todo))),
                                          mp_context=context, initializer=_exit_with_driver,
                                          initargs=(alive,))
    futures, lost = {}, 0
    try:
        for c in todo:
            futures[executor.submit(_run_chunk, cells[c.start:c.stop], revolutions,
                                    transient, tol, string)] = c
        for future in cf.as_completed(futures):
            c = futures.pop(future)
            try:
                result = future.result()
            except Exception as exc:  # noqa: BLE001 - the chunk is recorded as failed
                result = _failed_chunk(cells[c.start:c.stop], exc)
                lost += 1
            else:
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
            alive_writer.close()
            alive.close()
    return lost
