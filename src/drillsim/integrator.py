"""The public set-up of the integrator core, used by every driver.

An :class:`Integrator` holds the kernel data of one trajectory (the state, the
history, the queue of past switches, the counters; layout in
:mod:`drillsim.kernel.layout`).  A driver (:func:`drillsim.simulate`,
:func:`drillsim.torsional.simulate`, :func:`drillsim.axial.simulate_fast`) builds one
from a :class:`~drillsim.params.Params`, a :class:`~drillsim.kernel.Model`, an
initial state and the anchors of the past, and calls :meth:`Integrator.advance`,
which runs the compiled loop (:func:`drillsim.kernel.run`) in chunks of bounded
duration, so that a long run shows progress and stops at Ctrl-C within a fraction of
a second, and returns a :class:`Segment` of what was computed.  Continuing a run is
copying its integrator and advancing the copy.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import signal
import sys
import threading
import time
import typing

import numpy as np

from . import history as hb
from ._jit import NUMBA_ENABLED
from .events import EventList, Model, RunStats, Status, Threshold
from .kernel import buffers as B
from .kernel import layout as L
from .kernel import run as kernel_run
from .kernel.systems.string import ETA

if typing.TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from numpy.typing import ArrayLike
    from .params import Params
    from .string.driven import DrivenString
    from .string.system import StringSystem
    from .tables import HermiteTable

__all__ = ["Integrator", "Segment", "Integrals", "Progress", "threshold_table",
           "DEFAULT_MAX_EVENTS",
           "DEFAULT_TIME_LIMIT", "SECONDS_PER_STEP", "run_span", "estimated_seconds",
           "check_duration"]

#: At most this many events are stored in a result (all are counted).
DEFAULT_MAX_EVENTS = 1_000_000
#: A run whose estimated duration exceeds this many seconds is refused before it starts.
DEFAULT_TIME_LIMIT = 3600.0
#: Rough cost of one grid step (compiled, interpreted), for the estimate of a run's duration.
SECONDS_PER_STEP = (1.5e-6, 1.5e-4)
#: Wall time aimed at for one call of the compiled loop (Ctrl-C and progress act between calls).
CHUNK_SECONDS = 0.02
#: Seconds between two lines of the plain progress report (without tqdm).
PRINT_SECONDS = 1.0
#: Capacity of a record buffer at the start when the run's length is not known (a stop
#: on revolutions); it grows by doubling.
INITIAL_RECORD_ROWS = 4096
#: A run of known length gets its whole record at the start, up to this many rows
#: (5.8 MB); a longer one starts there and grows by doubling.
MAX_PRESIZED_ROWS = 1 << 16


class Progress(dict):
    """Progress of a running simulation, passed to a ``progress`` callable.

    Keys: ``t`` (time reached), ``t_end`` (``inf`` for a run to a number of
    revolutions), ``revolutions`` (bit revolutions done in this segment),
    ``fraction`` (done, 0..1, NaN when unknown), ``elapsed`` and ``eta`` (seconds).
    """

    __getattr__ = dict.__getitem__


@dataclasses.dataclass
class Segment:
    """What one :meth:`Integrator.advance` computed.

    Attributes
    ----------
    samples : ndarray, shape (NR, m)
        Recorded samples, one row per quantity (rows ``R_*`` of
        :mod:`drillsim.kernel.layout`), so that each quantity is contiguous.
    events : EventList
        The stored events of the segment (:class:`~drillsim.events.EventList`: turned into
        :class:`~drillsim.events.Event` tuples when first read).
    status : str
        ``finished``, ``bounced``, ``stopped`` or ``failed``.
    message : str
        The explanation of the status.
    stats : RunStats
        The integrator's work over the segment.
    t_start : float
        Where the segment began.
    start_integrals : Integrals
        The running integrals at ``t_start``.
    """

    samples: np.ndarray
    events: EventList
    status: str
    message: str
    stats: RunStats
    t_start: float
    start_integrals: tuple


class Integrals(typing.NamedTuple):
    """The running integrals the kernel carries, and ``u``, at one instant.

    ``q2 = int phi'^2``, ``qg = int g``, ``qd = int n Delta``, ``qp = int (torque on bit)
    Theta'``, the time spent in axial and in torsional stick, and the axial deviation
    ``u`` (whose change gives the mean axial speed), and the top drive's motor work
    ``int T_m Omega_top`` (0 without a top drive).
    """

    q2: float
    qg: float
    qd: float
    qp: float
    axial_stick: float
    torsional_stick: float
    u: float
    motor_work: float = 0.0

    def minus(self, other: "Integrals") -> "Integrals":
        """The increments from ``other`` to this instant."""
        return Integrals(*(a - b for a, b in zip(self, other)))


def _axial_of(string):
    """The axial line of a string (a :class:`StringSystem` or a :class:`DrivenString`'s), or
    None."""
    return getattr(string, "axial", None) or getattr(getattr(string, "string", None), "axial",
                                                       None)


def _string_blocks(string, model):
    """``(start, most, coordinates)`` of each of the string's lines in the state and in a
    ``string_state``: where its block starts in the state (its modes' coordinates, then
    ``most`` on their rates), and the indices of its coordinates in the ``string_state``
    (its rates follow them): the torsional string's, then the axial line's if it has one."""
    blocks = [(ETA, L.STRING_MODES, np.arange(string.modes))]
    axial = _axial_of(string)
    if axial is not None:
        start = L.AXIAL_DRIVEN_STRING if model == Model.DRIVEN_STRING else L.AXIAL_STRING
        blocks.append((start + L.AXIAL_INTEGRALS, L.AXIAL_MODES,
                       2 * string.modes + np.arange(axial.modes)))
    return blocks


def _string_state_length(string):
    """How many numbers a ``string_state`` of ``string`` has: its kept modes' coordinates
    and rates, the torsional string's and the axial line's."""
    axial = _axial_of(string)
    return 2 * (string.modes + (0 if axial is None else axial.modes))


def _empty_history():
    """A history the reduced model never reads (it has no delayed term)."""
    return np.zeros((8, hb.NCOL)), np.zeros(3, dtype=np.int64)


class Integrator:
    """The kernel data of one trajectory, set up from a state and the past.

    Parameters
    ----------
    params : Params
        The dimensionless groups.
    model : Model
        The vector field (:class:`drillsim.kernel.Model`).
    state : sequence of float
        ``(u, u', phi, phi')`` at ``t0``.
    anchors : array_like, shape (m, 6), optional
        The past as history anchors ``(t, Theta, u, u', phi, phi')``, oldest first,
        reaching back one blade spacing (in time for ``Model.DELAY``), the last at
        ``t0``; ``None`` for the reduced model, which has no delayed term.
    dt : float
        Step of the fixed grid, which starts at ``t0``.
    kinks : sequence of float
        Keys (angles; times for ``Model.DELAY``) of switches in the past whose trace
        through the delay is still to come: the kernel cuts its steps there (the
        ``kink`` column of :meth:`history_anchors`).
    table : drillsim.tables.HermiteTable, optional
        The imposed function or friction law of the model.
    cutoff : float
        Reduced model: the speed from which the law is zero.
    top_drive : sequence of float, optional
        ``Model.TOP_DRIVE`` and ``Model.DRIVEN_STRING``: the controller's kernel values
        ``(J / I, kp, ki, kt, torque limit, schedule)``
        (:data:`drillsim.kernel.layout.TOP_DRIVE_SLOTS`; ``table`` is then the speed
        set-point's schedule when ``schedule`` is 1.0).
    top_state : sequence of float
        ``Model.TOP_DRIVE`` and ``Model.DRIVEN_STRING``: the top's angle and speed less
        ``(omega0 t, omega0)`` and the controller's integral at ``t0`` (``docs/control.md``).
    string : drillsim.string.StringSystem or drillsim.string.DrivenString, optional
        ``Model.STRING`` (``Model.DRIVEN_STRING``: with its top drive): the reduced string
        (its kernel values, :meth:`~drillsim.string.StringSystem.kernel_values`, go to the
        kernel; it is kept as its ``string``).
    string_state : sequence of float
        With ``string``: the kept modes' coordinates ``eta_1 .. eta_m`` then their rates at
        ``t0`` (``2 m`` numbers), then its axial line's likewise if it has one; empty, the
        modes start at rest.
    t0 : float
        Initial time.
    max_events : int
        Events stored at most (all are counted).

    Notes
    -----
    The initial Filippov mode is decided by the kernel from the state (``docs/model.md``):
    the sign of ``X'``, the stick condition (2.15) at ``X' = 0``, and a torsional stick
    when the bit is at rest and the torque does not overcome the reaction.
    """

    def __init__(self, params: Params, model: Model, state: Sequence[float],
                 anchors: ArrayLike | None, dt: float, *, kinks: Sequence[float] = (),
                 table: HermiteTable | None = None, cutoff: float = math.inf,
                 top_drive: Sequence[float] | None = None,
                 top_state: Sequence[float] = (0.0, 0.0, 0.0), t0: float = 0.0,
                 max_events: int = DEFAULT_MAX_EVENTS,
                 string: StringSystem | DrivenString | None = None,
                 string_state: Sequence[float] = ()) -> None:
        model = Model(model)
        self.params = params
        self.model = model
        self.dt = float(dt)
        x0, dx, self.tab = ((table.x0, table.dx, table.data) if table is not None
                            else (0.0, 1.0, np.zeros((2, 2))))
        if (top_drive is not None) != (model in (Model.TOP_DRIVE, Model.DRIVEN_STRING)):
            raise ValueError("top_drive: the controller's values are given for, and only for, "
                             "Model.TOP_DRIVE and Model.DRIVEN_STRING")
        if (string is not None) != (model in (Model.STRING, Model.DRIVEN_STRING)):
            raise ValueError("string: the reduced string's values are given for, and only for, "
                             "Model.STRING and Model.DRIVEN_STRING")
        self.string = string
        line = _axial_of(string)
        axial = line is not None
        self.p = L.parameter_vector(params, model, x0, dx, cutoff, top_drive,
                                    None if string is None else string.kernel_values(),
                                    None if line is None else line.kernel_values())
        if model == Model.REDUCED:
            self.H, self.hidx = _empty_history()
        else:
            anchors = np.asarray(anchors, dtype=float)
            self.H, self.hidx = hb.new_buffer(anchors,
                                              capacity=anchors.shape[0] + 2 * B.RESERVE_ANCHORS)
            self.hidx[hb.CURSOR] = self.hidx[hb.COUNT] - 2
        fs = np.zeros(L.F_U + L.state_length(model, axial))  # the state last, its own length
        fs[L.F_U:L.F_U + 4] = state
        top = L.top_states(model)
        if top is not None:
            fs[top:top + 3] = top_state
        if len(string_state):
            if string is None or len(string_state) != _string_state_length(string):
                raise ValueError("string_state: the kept modes' coordinates and rates are given "
                                 "for, and only for, a string")
            string_state = np.asarray(string_state, dtype=float)
            for start, most, coordinates in _string_blocks(string, model):
                m = len(coordinates)
                fs[L.F_U + start:L.F_U + start + m] = string_state[coordinates]
                fs[L.F_U + start + most:L.F_U + start + most + m] = string_state[coordinates + m]
        fs[L.F_T] = fs[L.F_GRID0] = t0
        fs[L.F_DT] = self.dt
        fs[L.F_TEND] = t0
        fs[L.F_THETA_STOP] = math.inf
        fs[L.F_TEXIT] = math.inf
        fs[L.F_TBOUNCE] = math.nan
        iss = np.zeros(L.NI, dtype=np.int64)
        iss[L.I_MODE] = L.MODE_UNSET
        iss[L.I_STATUS] = L.FINISHED
        iss[L.I_EV_MAX] = max(int(max_events), 0)
        self.fs, self.iss = fs, iss
        kinks = np.unique(np.asarray(kinks, dtype=float))       # sorted: the queue's order
        self.BP = np.zeros(2 * B.RESERVE_BREAKPOINTS + kinks.size)
        self.BP[:kinks.size] = kinks
        self.bidx = np.array([0, kinks.size], dtype=np.int64)

    # -- state ---------------------------------------------------------------------------
    @property
    def t(self) -> float:
        """Time reached."""
        return float(self.fs[L.F_T])

    @property
    def state(self) -> tuple:
        """``(u, u', phi, phi')`` at :attr:`t`."""
        return tuple(float(v) for v in self.fs[L.F_U:L.F_U + 4])

    @property
    def theta(self) -> float:
        """The bit angle ``Theta = omega0 t + phi`` at :attr:`t`."""
        return self.params.omega0 * self.t + float(self.fs[L.F_PHI])

    @property
    def dphi_range(self) -> tuple:
        """``(min, max)`` of ``phi'`` over the last segment, at the ends of every step."""
        return float(self.fs[L.F_DPHI_MIN]), float(self.fs[L.F_DPHI_MAX])

    @property
    def watched_range(self) -> tuple:
        """``(min, max)`` over the last segment of the system's watched quantity (the top
        drive's surface torque), at the ends of every step and at every event."""
        return float(self.fs[L.F_W_MIN]), float(self.fs[L.F_W_MAX])

    @property
    def t_bounce(self) -> float | None:
        """The located bouncing time, or None."""
        value = float(self.fs[L.F_TBOUNCE])
        return None if math.isnan(value) else value

    @property
    def integrals(self) -> Integrals:
        """The running integrals carried by the kernel, at :attr:`t`."""
        fs = self.fs
        return Integrals(*(float(fs[i]) for i in (L.F_Q2, L.F_QG, L.F_QD, L.F_QP,
                                                  L.F_T_AXIAL_STICK, L.F_T_TORSIONAL_STICK,
                                                  L.F_U)), self._own_states()[3])

    @property
    def top_state(self) -> tuple:
        """The top drive's ``(chi, chi', z)`` at :attr:`t` (zeros without a top drive):
        its angle and speed less ``(omega0 t, omega0)`` and the controller's integral."""
        return self._own_states()[:3]

    @property
    def string_state(self) -> tuple:
        """With a string, its kept modes' coordinates then their rates at :attr:`t`
        (``2 m`` numbers, the ``string_state`` of a run that continues this one); empty
        without one."""
        if self.string is None:
            return ()
        y = self.fs[L.F_U:]
        parts = []
        for start, most, coordinates in _string_blocks(self.string, self.model):
            m = len(coordinates)
            parts += [y[start:start + m], y[start + most:start + most + m]]
        return tuple(float(v) for v in np.concatenate(parts))

    def _own_states(self) -> tuple:
        """The top drive's four states ``(chi, chi', z, motor work)`` (zeros without one)."""
        top = L.top_states(self.model)
        if top is None:
            return (0.0,) * 4
        return tuple(float(v) for v in self.fs[top:top + 4])

    thresholds: tuple = ()

    def copy(self) -> "Integrator":
        """An independent copy (to continue a run without changing the original)."""
        other = copy.copy(self)
        for name in ("fs", "iss", "H", "hidx", "BP", "bidx"):
            setattr(other, name, getattr(self, name).copy())
        return other

    def history_anchors(self) -> np.ndarray:
        """The stored past as rows ``(tau, u, u', phi, phi', kink)``, ``tau`` relative to :attr:`t`.

        Oldest first; the last row is at ``tau = 0`` and the rows reach back at least one
        blade spacing in angle (in time for ``Model.DELAY``).  ``kink`` is 1 at the
        switches whose trace through the delay is still to come, 0 elsewhere.
        ``simulate(params, state0=state, history=rows)`` continues this trajectory on a
        grid starting here.
        """
        if self.model == Model.REDUCED:
            raise ValueError("the reduced model (5.7) has no delayed term and keeps no history")
        a = hb.anchors(self.H, self.hidx)
        key = a[:, hb.T] if self.model == Model.DELAY else a[:, hb.THETA]
        pending = self.BP[(self.bidx[0] + np.arange(self.bidx[1])) % self.BP.shape[0]]
        kink = np.isin(key, pending).astype(float)
        rows = np.column_stack([a[:, [hb.T, hb.U, hb.DU, hb.PHI, hb.DPHI]], kink])
        rows[:, 0] -= self.t
        if rows[-1, 0] != 0.0 or np.any(rows[-1, 1:5] != self.fs[L.F_U:L.F_U + 4]):
            rows = np.vstack([rows, [0.0, *self.state, 0.0]])
        return rows

    # -- running -------------------------------------------------------------------------
    def estimated_seconds(self, t_end: float = math.inf, revolutions: float | None = None) -> float:
        """A rough duration of advancing to ``t_end`` or by ``revolutions``, in seconds."""
        return estimated_seconds(run_span(self.params, t_end - self.t, revolutions), self.dt)

    def advance(self, t_end: float = math.inf, revolutions: float | None = None, *,
                record_every: int = 1, stop_mask: int = 0,
                thresholds: Sequence[Threshold] = (),
                progress: Callable[[Progress], object] | None = None,
                time_limit: float = DEFAULT_TIME_LIMIT,
                should_stop: Callable[..., bool] | None = None) -> Segment:
        """Integrate to ``t_end`` (or until the bit has turned by ``revolutions`` more).

        Parameters
        ----------
        t_end : float
            End time (``inf``: run until ``revolutions`` or an event stops it).
        revolutions : float, optional
            Stop when the bit angle has advanced by ``2 pi revolutions`` (located).
        record_every : int
            Keep one sample every this many grid steps (0: the first and the last).
        stop_mask : int
            Bit mask of event codes that stop the run.
        thresholds : sequence of Threshold
            The user's events (:class:`~drillsim.events.Threshold`), located and stored
            like the built-in ones; a terminal one stops the run.
        progress : callable or bool, optional
            ``True`` for a progress bar (``tqdm`` when installed, else a line on
            stderr); a callable receives a :class:`Progress` after each chunk.
        time_limit : float
            Refuse (``ValueError``) a run whose estimated duration exceeds this.
        should_stop : callable, optional
            Polled between chunks; when it returns True the run is abandoned with
            ``KeyboardInterrupt`` (how the companion runs of a tolerance stop with the
            main run).

        Returns
        -------
        Segment

        Raises
        ------
        KeyboardInterrupt
            On Ctrl-C, at the end of the current chunk (a fraction of a second); the
            integrator stays consistent (it can be advanced further) and the
            exception's ``segment`` attribute holds what was computed.
        """
        check_duration(run_span(self.params, t_end - self.t, revolutions), self.dt, time_limit)
        fs, iss = self.fs, self.iss
        fs[L.F_TEND] = t_end
        theta0 = self.theta
        fs[L.F_THETA_STOP] = (math.inf if revolutions is None
                              else theta0 + 2.0 * math.pi * revolutions)
        iss[L.I_RECORD_EVERY] = record_every
        iss[L.I_STOP_MASK] = stop_mask
        iss[L.I_STATUS] = L.RUNNING
        t_start = self.t
        start_integrals = self.integrals
        fs[L.F_DPHI_MIN] = fs[L.F_DPHI_MAX] = fs[L.F_DPHI]   # extremes over this segment
        fs[L.F_W_MIN], fs[L.F_W_MAX] = math.inf, -math.inf   # the kernel widens it from empty
        counters0 = iss.copy()
        k0 = int(iss[L.I_K])
        for i in (L.I_NREC, L.I_NEV):
            iss[i] = 0
        rows = INITIAL_RECORD_ROWS if record_every > 0 else 0
        if math.isfinite(t_end) and record_every > 0:
            rows = min(int((t_end - t_start) / (self.dt * record_every)) + 1, MAX_PRESIZED_ROWS)
        rec = np.empty((L.record_rows(self.model, _axial_of(self.string) is not None),
                        rows + 4 * B.RESERVE_SAMPLES))
        events = min(4 * B.RESERVE_EVENTS, int(iss[L.I_EV_MAX]))
        ev_t = np.empty(events)
        ev_k = np.empty(events, dtype=np.int64)
        self.thresholds = tuple(thresholds)
        if self.model == Model.REDUCED and any(t.quantity in ("u", "du") for t in thresholds):
            raise ValueError("stop_on/record_events: the reduced model (5.7) has no u, u' to "
                             "watch; valid quantities: t, phi, dphi, bit_speed, g, delta, wob, "
                             "torque")
        th = threshold_table(self.thresholds, self.params)
        bar = _ProgressReporter(progress, t_start, t_end, theta0, revolutions)
        _announce_compilation()
        budget = 2048
        with _DeferredInterrupt() as interrupt:
            try:
                while True:
                    iss[L.I_BUDGET] = budget
                    clock = time.perf_counter()
                    kernel_run(self.p, self.tab, fs, iss, self.H, self.hidx, self.BP, self.bidx,
                               rec, ev_t, ev_k, th)
                    if iss[L.I_STATUS] != L.RUNNING:
                        break
                    if iss[L.I_GROW]:
                        rec, ev_t, ev_k = self._grow(int(iss[L.I_GROW]), rec, ev_t, ev_k)
                        continue
                    if interrupt.requested or (should_stop is not None and should_stop()):
                        iss[L.I_STATUS] = L.STOPPED
                        exc = KeyboardInterrupt()
                        exc.segment = self._segment(rec, ev_t, ev_k, th, counters0, k0, t_start,
                                                    start_integrals, interrupted=True)
                        exc.integrator = self
                        raise exc
                    spent = time.perf_counter() - clock
                    budget = int(min(max(budget * CHUNK_SECONDS / max(spent, 1e-6), 256),
                                     1 << 24))
                    bar.update(self.t, self.theta)
                bar.update(self.t, self.theta, final=True)
            finally:
                bar.close()
        return self._segment(rec, ev_t, ev_k, th, counters0, k0, t_start, start_integrals)

    def _grow(self, which, rec, ev_t, ev_k):
        """Double the buffers the kernel said it needs (it never reallocates itself)."""
        if which & B.GROW_HISTORY:
            self.H = hb.grown(self.H, self.hidx)
        if which & B.GROW_BREAKPOINTS:
            self.BP = B.bp_grown(self.BP, self.bidx)
        if which & B.GROW_SAMPLES:
            rec = np.concatenate([rec, np.empty_like(rec)], axis=1)
        if which & B.GROW_EVENTS:
            m = min(2 * ev_t.shape[0] + B.RESERVE_EVENTS, int(self.iss[L.I_EV_MAX]))
            ev_t = np.concatenate([ev_t, np.empty(m - ev_t.shape[0])])
            ev_k = np.concatenate([ev_k, np.empty(m - ev_k.shape[0], dtype=np.int64)])
        self.iss[L.I_GROW] = 0
        return rec, ev_t, ev_k

    def _segment(self, rec, ev_t, ev_k, th, counters0, k0, t_start, start_integrals,
                 interrupted=False):
        iss = self.iss
        code = int(iss[L.I_STATUS])
        kinds = {**L.EVENT_KINDS,
                 **{L.EV_USER0 + i: t for i, t in enumerate(self.thresholds)}}
        n_events = int(iss[L.I_NEV])
        events = EventList(ev_t[:n_events].copy(), ev_k[:n_events].copy(), kinds)
        if interrupted:
            status = Status.INTERRUPTED
            message = "interrupted (KeyboardInterrupt): the run can be continued"
        else:
            status, message = L.STATUS_NAMES[code], L.STATUS_MESSAGES[code]
        n = int(iss[L.I_NREC])
        # a view when the buffer is nearly full; a copy frees a mostly unused one
        samples = rec[:, :n] if 4 * n >= 3 * rec.shape[1] else rec[:, :n].copy()
        stats = self._stats(counters0, k0)
        stats.counts.update({t.name: int(th[i, L.TH_COUNT]) for i, t in enumerate(self.thresholds)
                             if th[i, L.TH_COUNT]})
        return Segment(samples, events, status, message, stats, t_start, start_integrals)

    def _stats(self, counters0, k0) -> RunStats:
        d = self.iss - counters0
        counts = {kind.value: int(d[L.I_COUNT0 + code]) for code, kind in L.EVENT_KINDS.items()
                  if d[L.I_COUNT0 + code]}
        return RunStats(
            grid_steps=int(self.iss[L.I_K]) - k0,
            steps=int(d[L.I_STEPS]),
            rhs_evaluations=int(d[L.I_RHS]),
            switches=int(d[L.I_SWITCHES]),
            events=int(d[L.I_EVENTS]),
            events_stored=int(self.iss[L.I_NEV]),
            breakpoints=int(d[L.I_BREAKPOINTS]),
            location_iterations=int(d[L.I_LOCATE_ITERS]),
            counts=counts,
        )


# -- Ctrl-C, compile notice, progress --------------------------------------------------
class _DeferredInterrupt:
    """Within the block, SIGINT sets ``requested`` instead of raising at a random point.

    The loop checks the flag between calls of the compiled kernel, where the
    trajectory's data is consistent, and raises ``KeyboardInterrupt`` there.  Only in
    the main thread, and only where Python's default handler is installed.
    """

    def __init__(self):
        self.requested = False
        self.previous = None

    def _handler(self, signum, frame):
        self.requested = True

    def __enter__(self):
        if (threading.current_thread() is threading.main_thread()
                and signal.getsignal(signal.SIGINT) is signal.default_int_handler):
            self.previous = signal.signal(signal.SIGINT, self._handler)
        return self

    def __exit__(self, *exc):
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)
        return False


_announced = False


def _announce_compilation():
    """Print one line before the first compile of the kernel in this process (none if cached)."""
    global _announced
    if _announced or not NUMBA_ENABLED:
        return
    _announced = True
    if kernel_run.signatures:
        return
    try:
        cache = kernel_run._cache._cache_file
        if os.path.exists(cache._index_path):
            return
    except AttributeError:   # numba's internals moved: say nothing rather than guess
        return
    print("drillsim: compiling the integrator for its first use (about a minute; cached for later "
          "runs) ...", file=sys.stderr, flush=True)


#: How far past its level, in units of the level (at least 1), a quantity must go to
#: change side (:mod:`drillsim.kernel.thresholds`): 64 units of round-off.
THRESHOLD_BAND = 64 * np.finfo(float).eps


def threshold_table(thresholds: Sequence[Threshold], params: Params) -> np.ndarray:
    """The kernel's table of the user's thresholds (columns ``TH_*`` of
    :mod:`drillsim.kernel.layout`), every side still to be decided at the start."""
    th = np.zeros((len(thresholds), L.NTH))
    for i, threshold in enumerate(thresholds):
        row, level = threshold.kernel_row(params)
        th[i, L.TH_ROW] = row
        th[i, L.TH_LEVEL] = level
        th[i, L.TH_DIRECTION] = threshold.sign
        th[i, L.TH_TERMINAL] = float(threshold.terminal)
        th[i, L.TH_BAND] = THRESHOLD_BAND * max(abs(level), 1.0)
    return th


def run_span(params: Params, span: float, revolutions: float | None) -> float:
    """The time a run covers: ``span``, or less when ``revolutions`` at the nominal speed
    ``omega0`` come first (a rough measure, for :func:`check_duration`)."""
    if revolutions is not None:
        span = min(span, 2.0 * math.pi * revolutions / params.omega0)
    return span


def estimated_seconds(span: float, dt: float) -> float:
    """A rough duration, in seconds, of integrating over ``span`` time units at step ``dt``."""
    return span / dt * SECONDS_PER_STEP[0 if NUMBA_ENABLED else 1]


def check_duration(span: float, dt: float, time_limit: float, step_name: str = "dt") -> None:
    """Refuse a run over ``span`` at ``dt`` whose :func:`estimated_seconds` exceed ``time_limit``.

    ``step_name`` is the step's name in the caller's terms (``ds`` for the fast subsystem).

    Every driver calls it before it builds anything of the size of the run (the record,
    the table of an imposed function, an initial function sampled at the step).

    Raises
    ------
    ValueError
        Naming the estimate, the number of steps and ``time_limit``.
    """
    estimate = estimated_seconds(span, dt)
    if estimate > time_limit:
        raise ValueError(
            f"this run would take about {_duration(estimate)} ({min(span, 1e300) / dt:.3g} "
            f"steps of {step_name} = {dt:.3g}) and exceeds time_limit = {time_limit:g} s; raise "
            f"time_limit, or use a larger {step_name} (or tol)")


def _duration(seconds):
    if seconds < 10:
        return f"{seconds:.2g} s"
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    if seconds < 172800:
        return f"{seconds / 3600:.1f} h"
    return f"{seconds / 86400:.3g} days"


class _ProgressReporter:
    """Progress of one :meth:`Integrator.advance`: a callable, a tqdm bar or a stderr line."""

    def __init__(self, progress, t_start, t_end, theta0, revolutions):
        self.callback = progress if callable(progress) else None
        self.enabled = bool(progress)
        self.t_start, self.t_end, self.theta0 = t_start, t_end, theta0
        self.revolutions = revolutions
        self.clock = time.perf_counter()
        self.last_print = self.clock
        self.bar = None
        # the bar counts revolutions for a run that ends on them, else the time tau
        self.in_revolutions = revolutions is not None and not math.isfinite(t_end)
        if self.enabled and self.callback is None:
            from ._progress import progress_bar

            total = revolutions if self.in_revolutions else t_end - t_start
            self.bar = progress_bar(total, unit="rev" if self.in_revolutions else "tau",
                                    desc="drillsim", decimals=1, leave=False)

    def fraction(self, t, theta):
        done = []
        if math.isfinite(self.t_end):
            done.append((t - self.t_start) / (self.t_end - self.t_start))
        if self.revolutions is not None:
            done.append((theta - self.theta0) / (2.0 * math.pi * self.revolutions))
        return min(max(done), 1.0) if done else math.nan

    def update(self, t, theta, final=False):
        if not self.enabled or (final and self.callback is None):
            return
        now = time.perf_counter()
        fraction = self.fraction(t, theta)
        elapsed = now - self.clock
        eta = elapsed * (1.0 - fraction) / fraction if fraction > 0 else math.nan
        if self.callback is not None:
            self.callback(Progress(t=t, t_end=self.t_end,
                                   revolutions=(theta - self.theta0) / (2.0 * math.pi),
                                   fraction=fraction, elapsed=elapsed, eta=eta))
        elif self.bar is not None:
            done = ((theta - self.theta0) / (2.0 * math.pi) if self.in_revolutions
                    else t - self.t_start)
            self.bar.n = min(done, self.bar.total)
            self.bar.refresh()
        elif now - self.last_print > PRINT_SECONDS:
            self.last_print = now
            print(f"\rdrillsim: tau = {t:.6g}, {100 * fraction:.1f} %, about {_duration(eta)} "
                  "left   ", end="", file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and self.callback is None and self.last_print > self.clock:
            print(file=sys.stderr)

