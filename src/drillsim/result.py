"""The result of a simulation: sampled arrays, events, status, work counters and summary."""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V
from . import contact
from .accuracy import continue_estimated
from .arguments import record_every_value, stop_mask, thresholds_of
from .dense import DenseOutput
from .events import EventKind, Model, Status, Threshold
from .integrator import Integrator, Segment
from .kernel import layout as L
from .params import Params

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable
    import pandas
    import xarray
    from matplotlib.figure import Figure
    from .accuracy import ErrorEstimate
    from .export import PhysicalRun
    from .integrator import Progress
    from .string.driven import DrivenString
    from .string.system import StringSystem

__all__ = ["SimulationResult"]

#: The recorded columns, in the order of :mod:`drillsim.kernel.layout`'s ``R_*``.
COLUMNS = ("t", "u", "du", "phi", "dphi", "tau_n", "g", "delta", "wob", "torque")
#: The top drive's recorded columns (rows ``R_TOP_SPEED`` on), after ``mode``.
TOP_DRIVE_COLUMNS = ("top_speed", "motor_torque", "surface_torque", "controller_integral")


class SimulationResult:
    """One trajectory of the drill-bit model (or of a stretch of it).

    Attributes
    ----------
    params : Params
        The parameters simulated.
    dt : float
        Step of the fixed grid.
    model : Model
        The system integrated (:class:`~drillsim.events.Model`, equal to its string):
        ``FULL``, ``ROTATION`` (imposed bit speed), ``DELAY`` (imposed delay) or
        ``REDUCED`` (the reduced torsional model (5.7)).
    t : ndarray, shape (m,)
        Sample times ``tau``: every ``record_every`` grid steps, and the first and the
        last state of the run.
    u : ndarray, shape (m,)
        Axial deviation from nominal drilling (2.10) (NaN for the reduced model).
    du : ndarray, shape (m,)
        Its rate ``u'`` (NaN for the reduced model).
    phi : ndarray, shape (m,)
        Angular deviation from nominal drilling (2.11).
    dphi : ndarray, shape (m,)
        Its rate ``phi'``; the bit speed is ``omega0 + phi'``.
    tau_n : ndarray, shape (m,)
        The state-dependent delay (2.12) (the approximation (5.5) for the reduced model).
    g : ndarray, shape (m,)
        Lost share of the wearflat contact, ``g = 1 - c`` in [0, 1] (2.13), (2.16).
    delta : ndarray, shape (m,)
        Depth of cut of the bit (2.19).
    wob : ndarray, shape (m,)
        Dimensionless weight on bit ``delta + lam c``.
    torque : ndarray, shape (m,)
        Dimensionless torque on bit ``delta + beta lam c``.
    mode : ndarray, shape (m,)
        The :class:`~drillsim.events.Mode` at each sample.
    top_speed, motor_torque, surface_torque, controller_integral : ndarray or None
        With a controlled top drive (``model == "top_drive"``, ``docs/control.md``): the
        top's speed ``omega0 + chi'``, the motor torque ``T_m``, the surface torque
        ``T_s = T0 + chi - phi`` (what the rig floor reads) and the controller's
        integral ``z``; ``None`` for the other models.  With a string
        (``model == "string"``, ``docs/string.md``) ``surface_torque`` is the stiff top's
        torque on the string, and ``modal``, ``modal_rates`` (shape ``(6, m)``, the unused
        modes zero), ``string_work`` and ``string_dissipation`` its modes and energy
        terms, ``string`` its :class:`~drillsim.string.system.StringSystem`; with the
        string's axial line too (``docs/string.md``, "The axial string") ``axial_modal``,
        ``axial_modal_rates`` (shape ``(12, m)``), ``axial_work``, ``axial_dissipation``
        and ``axial_impulses`` (the work of the impulses that stop the bit), each None
        without it.  With a string and a controlled top drive (``model == "driven_string"``) it has both: the
        top drive's rows and the string's, ``surface_torque`` the top element's torque,
        ``top_work`` the motor's work on the string about nominal drilling
        (``int (T_m - T0) chi'``, a term of its energy balance) and ``string`` the
        :class:`~drillsim.string.driven.DrivenString`.
    events : list of drillsim.events.Event
        Mode switches and bouncing, ``(t, kind)`` with ``kind`` an
        :class:`~drillsim.events.EventKind` (equal to its string, e.g. ``"axial_stick"``).
        At most ``max_events`` are kept; ``stats`` counts them all.
    status : str
        ``finished``, ``bounced``, ``stopped``, ``not_drilling``, ``interrupted`` or
        ``failed``.
    message : str
        Human-readable explanation of the status.
    stats : drillsim.events.RunStats
        The integrator's work counters over this run.
    t_start : float
        Where this run (or continuation) began.
    error_estimate : drillsim.accuracy.ErrorEstimate or None
        The estimated error of the summary values when the step was chosen for a
        tolerance (``None`` for a run at a fixed ``dt``).
    """

    error_estimate = None
    _companions = None

    MODE_NAMES = L.MODE_NAMES

    def __init__(self, params: Params, segment: Segment, integrator: Integrator | None,
                 model: Model = Model.FULL, *, dt: float | None = None,
                 state0: Sequence[float] | None = None) -> None:
        self.params = params
        self.dt = integrator.dt if integrator is not None else dt
        self.model = Model(model)
        self._state0 = None if state0 is None else tuple(float(v) for v in state0)
        self.status = segment.status
        self.message = segment.message
        self.events = segment.events
        self.stats = segment.stats
        self.t_start = segment.t_start
        self._integrals0 = segment.start_integrals
        for row, name in enumerate(COLUMNS):
            setattr(self, name, segment.samples[row])     # contiguous: no copy
        self.mode = segment.samples[L.R_MODE].astype(np.int8)
        top = segment.samples.shape[0] == L.NR_TOP_DRIVE
        for row, name in enumerate(TOP_DRIVE_COLUMNS, start=L.R_TOP_SPEED):
            setattr(self, name, segment.samples[row] if top else None)
        if self.model in (Model.STRING, Model.DRIVEN_STRING) and segment.samples.shape[0] in (
                L.record_rows(self.model), L.record_rows(self.model, axial=True)):
            self._string_rows(segment.samples)
        self._integrator = integrator
        self._dphi_range = None if integrator is None else integrator.dphi_range
        self._watched_range = None if integrator is None else integrator.watched_range

    @property
    def string(self) -> StringSystem | DrivenString | None:
        """The reduced string of a run on one (``model == "string"``; with a controlled top
        drive, ``"driven_string"``, its :class:`~drillsim.string.driven.DrivenString`), else
        None: its integrator's, carried by every continuation."""
        return None if self._integrator is None else self._integrator.string

    def _string_rows(self, samples):
        """The string's recorded rows (``docs/string.md``): the surface torque, the modes'
        coordinates and rates (``modal``, ``modal_rates``, one row per mode, the unused
        ones zero), the contact's work on the string and its dissipation; the axial line's
        likewise (``axial_work``, ``axial_dissipation``, ``axial_modal`` and
        ``axial_modal_rates``, ``AXIAL_MODES`` rows each) and the work of the impulses that
        stop the bit (``axial_impulses``), all None without an axial line."""
        modes = L.STRING_MODES
        if self.model == Model.DRIVEN_STRING:     # its top drive's rows, as the lumped one's
            for row, name in enumerate(TOP_DRIVE_COLUMNS, start=L.R_TOP_SPEED):
                setattr(self, name, samples[row])
            self.top_work = samples[L.R_TOP_WORK]
        self.surface_torque = samples[L.R_SURFACE_TORQUE]
        self.modal = samples[L.R_MODAL:L.R_MODAL + modes]
        self.modal_rates = samples[L.R_MODAL + modes:L.R_MODAL + 2 * modes]
        self.string_work = samples[L.R_STRING_WORK]
        self.string_dissipation = samples[L.R_STRING_DISSIPATION]
        # the axial line's block (None without one)
        axial = samples.shape[0] > L.NR_STRING
        m = L.AXIAL_MODES
        self.axial_modal = samples[L.R_AXIAL_MODAL:L.R_AXIAL_MODAL + m] if axial else None
        self.axial_modal_rates = (samples[L.R_AXIAL_MODAL + m:L.R_AXIAL_MODAL + 2 * m]
                                  if axial else None)
        for row, name in ((L.R_AXIAL_WORK, "axial_work"),
                          (L.R_AXIAL_DISSIPATION, "axial_dissipation"),
                          (L.R_AXIAL_IMPULSES, "axial_impulses")):
            setattr(self, name, samples[row] if axial else None)

    # -- what it is (drillsim.protocol.Run, read by export and plotting) -----------------
    @property
    def kind(self) -> Model:
        """What this result is, its system ``model`` (:class:`drillsim.protocol.Run`)."""
        return self.model

    @property
    def run(self) -> SimulationResult:
        """The integrator's run this result is, itself (:class:`drillsim.protocol.Run`)."""
        return self

    def time_series(self) -> tuple:
        """Its columns: :func:`drillsim.export.time_series` (:class:`drillsim.protocol.Run`)."""
        from .export import run_series

        return run_series(self)

    # -- status ---------------------------------------------------------------------------
    @property
    def success(self) -> bool:
        """True unless the integration failed (bouncing is a result, not a failure)."""
        return self.status != Status.FAILED

    @property
    def bounced(self) -> bool:
        """True when the run stopped on bit bouncing (the depth of cut reached 0, (2.19))."""
        return self.status == Status.BOUNCED

    @property
    def t_bounce(self) -> float | None:
        """The located bouncing time (``None`` unless the run bounced)."""
        return self._integrator.t_bounce if self.bounced else None

    @property
    def t_final(self) -> float:
        """Time at which the run ended."""
        return self._integrator.t if self._integrator is not None else self.t_start

    @property
    def final_state(self) -> tuple:
        """``(u, du, phi, dphi)`` at :attr:`t_final`."""
        return self._integrator.state if self._integrator is not None else self._state0

    @property
    def final_top_state(self) -> tuple | None:
        """With a top drive, its ``(chi, chi', z)`` at :attr:`t_final` (``top_state0`` of a
        run that continues this one); ``None`` for the other models."""
        if self.model not in (Model.TOP_DRIVE, Model.DRIVEN_STRING) or self._integrator is None:
            return None
        return self._integrator.top_state

    @property
    def final_string_state(self) -> tuple | None:
        """On a string, its kept modes' coordinates then their rates at :attr:`t_final`
        (``2 m`` numbers, then its axial line's ``2 m_a``: the ``string_state0`` of a run
        that continues this one);
        ``None`` for the other models."""
        if self.model not in (Model.STRING, Model.DRIVEN_STRING) or self._integrator is None:
            return None
        return self._integrator.string_state

    def mode_names(self) -> list:
        """The recorded modes as strings (the reduced model: "turning" or "torsional_stick")."""
        names = L.MODE_NAMES
        if self.model == Model.REDUCED:
            names = ("turning",) + names[1:]
        return [names[m] for m in self.mode]

    def events_of(self, kind: str | EventKind | Threshold) -> np.ndarray:
        """Times of the stored events of ``kind`` (an :class:`~drillsim.events.EventKind`
        or its string, or one of the run's :class:`~drillsim.events.Threshold` or its name),
        in order."""
        thresholds = self._integrator.thresholds if self._integrator is not None else ()
        names = [t.name for t in thresholds]
        if isinstance(kind, Threshold):
            kind = kind.name
        if kind not in names:
            try:
                kind = EventKind(kind)
            except ValueError:
                valid = [k.value for k in EventKind] + names
                raise ValueError(f"events_of: kind = {kind!r} is not an event kind; valid kinds: "
                                 f"{', '.join(valid)}") from None
        return self.events.times_of(kind)

    def history_anchors(self) -> np.ndarray:
        """The past at :attr:`t_final` as anchor rows ``(tau, u, du, phi, dphi, kink)``.

        ``tau`` is relative to :attr:`t_final` (the last row is ``tau = 0`` and equals
        :attr:`final_state`); the rows reach back at least one blade spacing in angle.
        ``kink`` flags (1) the switches whose trace through the delay is still to come.
        ``simulate(params, state0=r.final_state, history=r.history_anchors())``
        continues this trajectory on a grid that starts at its end (to round-off, the
        same trajectory as :meth:`continue_to` when :attr:`t_final` is on the grid).
        """
        return self._integrator.history_anchors()

    # -- dense output (drillsim.dense) -----------------------------------------------------
    #: The times given as ``simulate(..., t_eval=...)``, or None.
    t_eval = None

    @functools.cached_property
    def sol(self) -> DenseOutput:
        """The dense output, ``result.sol(t)`` is ``(u, u', phi, phi')`` at any time ``t``.

        The cubic Hermite of the samples, as the history interpolates (:mod:`drillsim.dense`:
        exact at the samples, ``O(dt^4)`` for ``u``, ``phi`` and ``O(dt^3)`` for their rates
        between them, first order on the step that holds a switch).  Needs a run recorded
        at every step (``record_every=1``).
        """
        return DenseOutput.from_result(self)

    @property
    def y_eval(self) -> np.ndarray | None:
        """``(u, u', phi, phi')`` at :attr:`t_eval`, shape ``(4, len(t_eval))``, or None.

        NaN at the times after the end of a run that stopped early (bounced, stopped).
        """
        if self.t_eval is None:
            return None
        out = np.full((4, self.t_eval.size), np.nan)
        inside = self.t_eval <= self.t[-1]
        out[:, inside] = self.sol(self.t_eval[inside])
        return out

    # -- figures ----------------------------------------------------------------------------
    def summary(self) -> dict:
        """Time averages over the run, computed by the integrator itself.

        The integrals are carried by the integrator through every step and every event,
        so they do not depend on ``record_every``.  A run that bounced averages over
        ``[t_start, t_bounce]`` (``averaged_until`` says so).

        Returns
        -------
        dict
            ``status``, ``message``, ``bounced``, ``t_bounce``, ``t_start``,
            ``averaged_until``, ``steps`` and ``events`` (counts), ``dt``,
            ``error_estimate`` (the largest relative error estimate of the values below
            when the step was chosen for a tolerance, else None; None too where the
            estimate is undefined, so that the summary is strict JSON),
            ``error_estimate_note`` (why the estimate may be unreliable or is undefined;
            ``""`` when it is reliable, None without an estimate), and the time averages:

            - ``std_dphi``: the paper's ``(1/T) int phi'^2`` (a mean square, section 5.3);
            - ``rms_dphi``: its root;
            - ``mean_lambda_n_g``: ``lambda_n <g>``, the mean wearflat friction of (2.10);
            - ``axial_stick_fraction``: share of time with ``X' = 0`` while turning;
            - ``torsional_stick_fraction``: share of time with the bit stopped;
            - ``mean_depth_of_cut``: ``<delta>`` (2.19);
            - ``mean_weight_on_bit``, ``mean_torque_on_bit``: ``<delta + lam c>`` and
              ``<delta + beta lam c>``;
            - ``mean_axial_speed``: ``<X'>``, the dimensionless rate of penetration
              (``v0 + (u(T) - u(0)) / T``);
            - ``mean_rotary_power``: ``<(delta + beta lam c) Theta'>``, the rate of work of
              the torque on bit (mechanical specific energy: ``drillsim.field``);
            - ``min_dphi``, ``max_dphi``: the extremes of ``phi'`` (bit speed
              ``omega0 + phi'``), taken at the end of every step and at every event, so
              to ``O(dt^2)`` at a smooth extremum and exactly at a torsional stick;
            - with a top drive, ``mean_motor_power``: ``<T_m Omega_top>``, the rate of the
              motor's work (``docs/control.md``'s energy balance), and
              ``min_surface_torque``, ``max_surface_torque``: the extremes of the surface
              torque (what the rig floor reads), taken as those of ``phi'``.
        """
        integ = self._integrator
        T = self.t_final - self.t_start
        stats = self.stats
        out = {
            "status": self.status,
            "message": self.message,
            "bounced": self.bounced,
            "t_bounce": self.t_bounce,
            "t_start": float(self.t_start),
            "averaged_until": float(self.t_final),
            "steps": stats.steps,
            "events": stats.events,
            "dt": self.dt,
            **_estimate_entries(self.error_estimate),
        }
        keys = ("std_dphi", "rms_dphi", "mean_lambda_n_g", "axial_stick_fraction",
                "torsional_stick_fraction", "mean_depth_of_cut", "mean_weight_on_bit",
                "mean_torque_on_bit", "mean_axial_speed", "mean_rotary_power", "min_dphi",
                "max_dphi")
        if T <= 0 or integ is None:
            out.update(dict.fromkeys(keys))
            return out
        p = self.params
        d = integ.integrals.minus(self._integrals0)
        q2 = d.q2
        mean = contact.forces(d.qg / T, d.qd / T, p)     # linear: the means' forces
        out.update(
            std_dphi=float(q2 / T),
            rms_dphi=float(math.sqrt(max(q2, 0.0) / T)),
            mean_lambda_n_g=float(p.lam_n * d.qg / T),
            axial_stick_fraction=(None if self.model == Model.REDUCED else
                                  float(d.axial_stick / T)),
            torsional_stick_fraction=float(d.torsional_stick / T),
            mean_depth_of_cut=float(mean.delta),
            mean_weight_on_bit=float(mean.wob),
            mean_torque_on_bit=float(mean.torque),
            mean_axial_speed=(None if self.model == Model.REDUCED else float(p.v0 + d.u / T)),
            mean_rotary_power=float(d.qp / T),
        )
        if self._dphi_range is not None:
            out["min_dphi"], out["max_dphi"] = self._dphi_range
        if self.model in (Model.TOP_DRIVE, Model.DRIVEN_STRING):
            out["mean_motor_power"] = float(d.motor_work / T)
        if self.model in (Model.TOP_DRIVE, Model.STRING, Model.DRIVEN_STRING):
            out["min_surface_torque"], out["max_surface_torque"] = self._watched_range
        return out

    def continue_to(self, t_end: float | None = None, record_every: int | None = None,
                    revolutions: float | None = None,
                    stop_on: str | Threshold | Iterable[str | Threshold] | None = None,
                    progress: bool | Callable[[Progress], object] | None = None,
                    record_events: Threshold | Iterable[Threshold] | None = None
                    ) -> SimulationResult:
        """Continue this run on the same grid; returns a new result.

        The new result covers ``[t_final, end]``: its arrays start at this run's last
        state and its summary averages over that interval only.  This result is not
        changed (its integrator is copied).

        Parameters
        ----------
        t_end : float, optional
            New end time (> :attr:`t_final`).
        record_every : int, optional
            Sampling of the continuation (default: as this run).
        revolutions : float, optional
            Stop when the bit has turned by ``2 pi revolutions`` more (the end time is
            then ``t_end`` or unbounded).
        stop_on : iterable of str or Threshold, optional
            Event kinds and thresholds that end the continuation (default: as this run).
        progress : bool or callable, optional
            As in :func:`drillsim.simulate`.
        record_events : iterable of Threshold, optional
            The thresholds recorded without stopping (default: as this run).
        """
        return _continued(self, t_end, record_every=record_every, revolutions=revolutions,
                          stop_on=stop_on, progress=progress, record_events=record_events)

    def with_estimate(self, estimate: ErrorEstimate,
                      companions: tuple[SimulationResult, SimulationResult]) -> SimulationResult:
        """This run with the error estimate of its step: a new result, this one unchanged.

        ``companions`` are the runs at ``2 dt`` and ``4 dt`` the estimate compared this
        one with (:func:`drillsim.accuracy.estimate`); :meth:`continue_to` continues
        them too, and the continuation carries the estimate of its own stretch.
        """
        out = copy.copy(self)
        out.error_estimate = estimate
        out._companions = tuple(companions)
        return out

    # -- results as data (drillsim.export) ------------------------------------------------
    def to_xarray(self) -> xarray.Dataset:
        """The run as an :class:`xarray.Dataset` (needs ``pip install 'drillsim[xarray]'``).

        The coordinate ``t``; the variables ``u, du, phi, dphi, tau_n, g, delta, wob,
        torque`` (``u, du`` left out for the reduced model) and ``mode`` (coded, with
        CF ``flag_values`` and ``flag_meanings``); with physical scales the coordinate
        ``time`` [s] and ``bit_speed`` [rpm], ``rate_of_penetration`` [m h-1],
        ``weight_on_bit`` [kN], ``torque_on_bit`` [kN m], ``depth_of_cut`` [mm]; the
        events along the dimension ``event``; the parameters, scales, summary and
        provenance as attributes.  It is written to netCDF by ``to_netcdf`` and read
        back by ``xarray.open_dataset`` (and :func:`drillsim.export.params_from_dataset`,
        :func:`drillsim.export.events_from_dataset`).  See :mod:`drillsim.export`.

        Returns
        -------
        xarray.Dataset
        """
        from .export import to_xarray

        return to_xarray(self)

    def to_dataframe(self) -> pandas.DataFrame:
        """The samples as a ``pandas.DataFrame`` indexed by ``t`` (pandas needed).

        The columns of :meth:`to_xarray`'s variables (and ``time`` in seconds with
        scales); ``mode`` is a ``pandas.Categorical`` of the mode names;
        ``df.attrs`` holds the dataset's attributes and ``df.attrs["units"]`` the units.
        """
        from .export import to_dataframe

        return to_dataframe(self)

    def to_physical(self, start: float | None = None) -> PhysicalRun:
        """The summary and the arrays in field units (the parameters need ``scales``).

        Parameters
        ----------
        start : float, optional
            Average the summary over ``[start, end]`` only, from the samples; by
            default the integrator's exact averages over the whole run.

        Returns
        -------
        drillsim.export.PhysicalRun
            ``summary`` (a :class:`drillsim.field.FieldResults`: rate of penetration,
            bit speed, weight and torque on bit, depth of cut per revolution, MSE, ...;
            None for a model without the bit's law: the reduced model, an imposed rotation or delay) and the arrays ``time_s``,
            ``bit_speed_rpm``, ``rop_m_per_h``, ``wob_kn``, ``torque_kn_m``,
            ``depth_of_cut_mm``.

        Raises
        ------
        ValueError
            When the parameters have no physical scales; the message says how to get
            them (a rig file, :func:`drillsim.field.load_rig`, or
            :func:`drillsim.field.from_physical`).
        """
        from .export import to_physical

        return to_physical(self, start)

    def plot(self, quantities: Sequence[str] | None = None, *, field: bool = False,
             fig: Figure | None = None) -> Figure:
        """The standard panel: the time series one above the other (Figure 11's style).

        Parameters
        ----------
        quantities : sequence of str, optional
            What to draw, top to bottom (default ``u', phi', tau_n``; for the reduced
            model ``phi', <g>``, the torque); see
            :func:`drillsim.plotting.plot_time_series`.
        field : bool
            Draw in field units against time in seconds (the parameters need scales).
        fig : matplotlib.figure.Figure, optional
            Figure to draw in.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from .plotting import plot_time_series

        return plot_time_series(self, fig=fig, quantities=quantities, field=field)

    def _repr_html_(self):
        from .export import to_html

        return to_html(self)

    def __repr__(self):
        return (f"SimulationResult(model={self.model!r}, status={self.status!r}, "
                f"t=[{self.t_start:g}, {self.t_final:g}], dt={self.dt:.4g}, "
                f"samples={self.t.size}, events={self.stats.events})")



def attach_partial_result(exc, params, model):
    """Give a ``KeyboardInterrupt`` from a driver the run so far, as ``exc.result``."""
    segment = getattr(exc, "segment", None)
    integrator = getattr(exc, "integrator", None)
    exc.result = (SimulationResult(params, segment, integrator, integrator.model)
                  if segment is not None and integrator is not None else None)


def _continued(result, t_end=None, record_every=None, revolutions=None, stop_on=None,
               progress=None, record_events=None):
    """Continue ``result`` (see :meth:`SimulationResult.continue_to`).

    A result with an error estimate continues its companion runs too, and the
    continuation gets the estimate of its own stretch (its step cannot change).
    """
    if result.status not in (Status.FINISHED, Status.STOPPED, Status.INTERRUPTED):
        raise ValueError(f"cannot continue a run whose status is {result.status!r}")
    if t_end is None and revolutions is None:
        raise ValueError("give t_end or revolutions to continue a run")
    old = result._integrator
    if result.model in (Model.ROTATION, Model.DELAY):
        # the imposed function was tabulated over the first run's [0, t_end + dt]
        table_end = old.p[L.P_TX0] + old.p[L.P_TDX] * (old.tab.shape[0] - 1)
        if t_end is None or t_end > table_end:
            raise ValueError(f"t_end must be given and <= {table_end:g} to continue a run with "
                             "an imposed rotation or delay (its table ends there)")
    t_end = math.inf if t_end is None else V.real(
        "t_end", t_end, gt=result.t_final, valid=f"t_end > t_final = {result.t_final:g}")
    if revolutions is not None:
        revolutions = V.real("revolutions", revolutions, gt=0)
    record_every = (int(old.iss[L.I_RECORD_EVERY]) if record_every is None
                    else record_every_value(record_every))
    mask = int(old.iss[L.I_STOP_MASK]) if stop_on is None else stop_mask(stop_on)
    stopping = tuple(t for t in old.thresholds if t.terminal) if stop_on is None else stop_on
    recording = (tuple(t for t in old.thresholds if not t.terminal) if record_events is None
                 else record_events)
    thresholds = (thresholds_of(stopping, recording) if stop_on is not None
                  or record_events is not None else old.thresholds)
    model = result.model

    def advance(source, record, should_stop):
        integrator = source._integrator.copy()
        segment = integrator.advance(t_end, revolutions, record_every=record_every if record
                                     else 0, stop_mask=mask, thresholds=thresholds,
                                     progress=progress if record
                                     else None, should_stop=should_stop)
        return SimulationResult(source.params, segment, integrator, model)

    try:
        if result._companions is None:
            return advance(result, True, None)
        return continue_estimated(advance, result, result._companions)
    except KeyboardInterrupt as exc:
        attach_partial_result(exc, result.params, model)
        raise


def _estimate_entries(estimate) -> dict:
    """``error_estimate`` and ``error_estimate_note`` of a summary: finite numbers or None.

    An infinite estimate (the runs at ``dt`` and ``2 dt`` end differently, or a value
    exists in one of them only, :func:`drillsim.accuracy.estimate`) is undefined: None,
    with the reason in the note.
    """
    if estimate is None:
        return {"error_estimate": None, "error_estimate_note": None}
    if math.isfinite(estimate.value):
        return {"error_estimate": estimate.value, "error_estimate_note": estimate.note}
    return {"error_estimate": None,
            "error_estimate_note": "undefined: " + (estimate.note or
                                                    f"{estimate.worst} exists in one run only")}
