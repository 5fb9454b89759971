"""Hysteresis by simulation: a parameter swept up and down, each point starting where the last ended.

The brute-force maps (:func:`drillsim.sweep`) start every parameter point from the same
initial state, so where two attractors coexist they see one of them only.  Here the
final state of each point is carried to the next, as a driller raising and then lowering
the rotary speed would, so the upward and the downward sweeps follow an attractor as
long as it exists and the regions where they differ are the coexistence (hysteresis).

*Carrying a state across a parameter change* (:func:`carry`).  The deviation variables
``u, phi`` measure the motion from the nominal one, which moves with the parameters; the
physical state does not jump: the bottom-hole profile ``X(Theta)``, the speeds ``X'``
and ``Theta'``, and the twist of the string.  The twist's torque is ``T0 - phi``
((2.11), ``docs/model.md``), so ``phi`` changes by the change of ``T0 = W0 - lam +
beta lam``; ``u' = X' - v0`` and ``phi' = Theta' - omega0`` change with ``v0`` and
``omega0``, and the history is rewritten through ``X = v0 tau + u`` and
``Theta = omega0 tau + phi``.

*On the resolved string* (``string=``, ``docs/string.md``; ``docs/orbits.md``, "Sweeps
and starts on the resolved string") the string's modes are carried as they are, an
opaque vector (:attr:`~drillsim.result.SimulationResult.final_string_state` passed back
as ``string_state0``): they measure the string's motion about the static shape that
carries its twist between the top and the bit, and that shape moves with ``phi`` and
``T0`` as the bit's twist does.  A controlled top drive's ``(chi, chi', z)``
(``docs/control.md``) keeps the top's speed ``omega0 + chi'`` and the controller's
integral torque ``T0 + ki z``; the twist at the top is kept with ``chi`` itself.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from ..arguments import step_value
from ..control.top_drive import TopDrive
from ..events import Model, Status
from .._display import Display, Quantity
from ..model import default_dt, own_limit, simulate_fixed, string_system
from .. import _validation as V
from ..params import Params
from ..string.reduction import Reduction
from ..string.system import StringSystem
from .continuation import PARAMETERS
from .measure import Attractor, attractor
from .profile import monotone_angle

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["carry", "restart", "CARRIED", "SweepPoint", "Hysteresis", "follow_attractor",
           "hysteresis"]


#: The models whose runs :func:`carry` continues: the paper's bit, with a controlled top
#: drive, on the resolved string, and on the string under a controlled top drive.
CARRIED = (Model.FULL, Model.TOP_DRIVE, Model.STRING, Model.DRIVEN_STRING)


def carry(result: SimulationResult, params: Params) -> tuple:
    """``state0`` and ``history`` that continue ``result``'s physical state under ``params``.

    Parameters
    ----------
    result : SimulationResult
        A run (finished or stopped) of one of the :data:`CARRIED` models.
    params : Params
        The new parameters.

    Returns
    -------
    state0 : tuple
    history : ndarray
        For ``simulate(params, state0=state0, history=history)``: the same profile, speeds
        and twist, in the deviation variables of ``params``.  :func:`restart` adds the
        top drive's state and the string's modes.
    """
    if result.model not in CARRIED:
        raise ValueError(f"carry needs a run of the full model, on a top drive or on a "
                         f"string (model one of {', '.join(map(str, CARRIED))}), got "
                         f"model = {result.model!r}")
    old = result.params
    rows = result.history_anchors().copy()
    tau = rows[:, 0]
    dv, dw = old.v0 - params.v0, old.omega0 - params.omega0
    rows[:, 1] += dv * tau
    rows[:, 2] += dv
    rows[:, 3] += dw * tau + (params.T0 - old.T0)
    rows[:, 4] = np.maximum(rows[:, 4] + dw, -params.omega0)
    rows[:, 3] = monotone_angle(tau, rows[:, 3], params.omega0)
    return tuple(float(v) for v in rows[-1, 1:5]), rows


def restart(result: SimulationResult, params: Params, top_drive: TopDrive | None = None,
            modes: bool = True) -> dict:
    """The keyword arguments of :func:`drillsim.simulate` that continue ``result`` under
    ``params``: :func:`carry`'s ``state0`` and ``history``, and what the run has besides.

    Parameters
    ----------
    result : SimulationResult
        A run of one of the :data:`CARRIED` models.
    params : Params
        The new parameters.
    top_drive : TopDrive, optional
        The controlled drive ``result`` ran with (its ``ki`` carries the integral).
    modes : bool
        On a string, carry its modes (``string_state0``, the result's
        ``final_string_state`` as it is); ``False`` leaves them at rest.

    Returns
    -------
    dict
        ``state0``, ``history``; ``top_state0`` under a controlled drive: ``chi`` as it
        is (the twist at the top), ``chi'`` shifted by the change of ``omega0`` (the top's
        speed kept), ``z`` by ``-(change of T0) / ki`` (the integral's torque
        ``T0 + ki z`` kept; as it is for ``ki = 0``); ``string_state0`` on a string.
    """
    V.instance("modes", modes, bool, "True or False")
    state0, history = carry(result, params)
    out = {"state0": state0, "history": history}
    top = result.final_top_state
    if top is not None:
        chi, dchi, z = top
        if top_drive is not None and top_drive.ki != 0.0:
            z -= (params.T0 - result.params.T0) / top_drive.ki
        out["top_state0"] = (chi, dchi + result.params.omega0 - params.omega0, z)
    if modes and result.final_string_state is not None:
        out["string_state0"] = result.final_string_state
    return out


def run_system(params: Params, values: np.ndarray, parameter: str, dt: float | None,
               string: StringSystem | Reduction | None, top_drive: TopDrive | None) -> dict:
    """The system of the sweeps' runs, checked before any work: ``{"string": ...,
    "top_drive": ...}`` as :func:`drillsim.simulate` takes them (the entries that are not
    None; a reduction made a :class:`~drillsim.string.system.StringSystem` once), each
    value's step within the system's own stability limit."""
    if string is not None:
        V.instance("string", string, (StringSystem, Reduction),
                   "a drillsim.string.StringSystem, a Reduction or None (a top drive at its "
                   "top as top_drive=)")
        string = string if isinstance(string, StringSystem) else StringSystem.of(string)
    if top_drive is not None:
        V.instance("top_drive", top_drive, TopDrive, "a drillsim.TopDrive or None")
        if top_drive.omega_ref is not None:
            raise ValueError("top_drive: the sweeps need a drive without a speed schedule "
                             "(omega_ref): each value's run would restart the schedule, and "
                             "its set-point would not be the swept omega0")
    out = {name: value for name, value in (("string", string), ("top_drive", top_drive))
           if value is not None}
    own = own_limit(None if string is None else string_system(string, top_drive), top_drive)
    for value in values:
        here = params.replace(**{parameter: float(value)})
        if here.drilling:
            step_value(here, default_dt(here) if dt is None else dt, own_limit=own)
    return out


def _model(system: dict) -> Model:
    """The model the runs of ``system`` (:func:`run_system`) integrate."""
    drive = system.get("top_drive")
    controlled = drive is not None and not drive.is_stiff
    if "string" in system:
        return Model.DRIVEN_STRING if controlled else Model.STRING
    return Model.TOP_DRIVE if controlled else Model.FULL


@dataclasses.dataclass
class SweepPoint:
    """One parameter value of a sweep.

    Attributes
    ----------
    value : float
        The parameter value.
    attractor : Attractor
        What the run settled on, measured over the ``measure`` time units after ``settle``.
    settled : SimulationResult
        The run up to the end of ``settle`` (recorded sparsely): a start for
        :func:`~drillsim.orbits.periodic_orbit` or a continuation.
    """

    value: float
    attractor: Attractor
    settled: object


@dataclasses.dataclass(repr=False)
class Hysteresis(Display):
    """An upward and a downward sweep of one parameter.

    Attributes
    ----------
    parameter : str
    values : ndarray
        The parameter values, increasing.
    up, down : list of SweepPoint
        The two sweeps, each in increasing parameter order (``down`` was run from the
        top, starting where ``up`` ended).
    """

    parameter: str
    values: np.ndarray
    up: list
    down: list

    QUANTITIES = {
        "parameter": Quantity("", "the parameter swept"),
        "values": Quantity("1", "parameter values, increasing", ("value",)),
        "up_dtheta_max": Quantity("1", "largest bit speed, upward sweep", ("value",)),
        "down_dtheta_max": Quantity("1", "largest bit speed, downward sweep", ("value",)),
        "up_dtheta_min": Quantity("1", "smallest bit speed, upward sweep", ("value",)),
        "down_dtheta_min": Quantity("1", "smallest bit speed, downward sweep", ("value",)),
    }

    def __getattr__(self, name):
        sweep, _, field = name.partition("_")
        if sweep in ("up", "down") and field in ("dtheta_max", "dtheta_min"):
            return self.column(sweep, field).astype(float)
        raise AttributeError(f"Hysteresis has no attribute {name!r}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.QUANTITIES))

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The extremes of the bit speed each sweep settled on against the parameter
        (:func:`drillsim.figures.results.plot_hysteresis`); returns the Figure."""
        from ..drawing.results import plot_hysteresis

        return plot_hysteresis(self, fig)

    def column(self, sweep: str, name: str) -> np.ndarray:
        """``name`` (an :class:`Attractor` field) along ``"up"`` or ``"down"``."""
        points = self.up if sweep == "up" else self.down
        return np.array([getattr(p.attractor, name) for p in points])

    def differs(self, name: str = "regime") -> np.ndarray:
        """Values where the two sweeps' attractors differ in ``name`` (e.g. ``"cycles"``)."""
        a, b = self.column("up", name), self.column("down", name)
        return self.values[np.array([x != y for x, y in zip(a, b)])]


def check_sweep(params, parameter, values, settle, measure, least=2):
    """The arguments shared by the sweeps of :func:`hysteresis` and
    :func:`~drillsim.orbits.attractors.attractors`, checked: ``(values, settle, measure)``,
    at least ``least`` values (a sweep carries its state over two or more)."""
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter = {parameter!r} is not valid; valid values: "
                         f"{', '.join(PARAMETERS)}")
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or values.size < least or not np.all(np.isfinite(values)):
        raise ValueError(f"values must be a 1-d sequence of at least {least} finite "
                         f"number{'s' if least > 1 else ''}"
                         + (" (the sweeps carry the state from one value to the next)"
                            if least > 1 else ""))
    settle = V.checked("settle", settle, lambda v: v > 0, "settle > 0")
    measure = V.checked("measure", measure, lambda v: v > 0, "measure > 0")
    return values, settle, measure


def follow_attractor(params: Params, parameter: str, values: ArrayLike, *, settle: float = 300.0,
                     measure: float = 150.0, start: SimulationResult | None = None,
                     dt: float | None = None, string: StringSystem | Reduction | None = None,
                     top_drive: TopDrive | None = None, modes: bool = True) -> tuple:
    """Sweep ``parameter`` through ``values`` in their order, carrying the state.

    Parameters
    ----------
    params : Params
        The other groups.
    parameter : str
        One of :data:`~drillsim.orbits.continuation.PARAMETERS`.
    values : sequence of float
        In the order to visit them.
    settle, measure : float
        At each value, run ``settle`` time units, then ``measure`` more, recorded at every
        step, on which the attractor is measured.
    start : SimulationResult, optional
        Where the first value starts (carried); default the default start of
        :func:`drillsim.simulate` at the first value.  A run of the same system
        (``string``, ``top_drive``).
    dt : float, optional
        Fixed step of the integrator (default: :func:`drillsim.default_dt` at each value).
    string, top_drive : optional
        The string resolved along its length and the drive at its top (or at the top of
        the paper's lumped string), as :func:`drillsim.simulate` takes them; a drive
        with a speed schedule (``omega_ref``) is refused.
    modes : bool
        On a string, carry its modes from value to value (:func:`restart`); ``False``
        starts them at rest at every value (the bit's state and the drive's carried
        alone), to measure what carrying them changes.

    Returns
    -------
    points : list of SweepPoint
        In the order visited.  A run that bounces or fails ends the sweep's carrying:
        the next value starts again from the default start.
    last : SimulationResult or None
        The last measured run (None if it bounced or failed), to carry on from.
    """
    values, settle, measure = check_sweep(params, parameter, values, settle, measure)
    system = run_system(params, values, parameter, dt, string, top_drive)
    V.instance("modes", modes, bool, "True or False")
    if start is not None and start.model != _model(system):
        raise ValueError(f"start: a run of model = {start.model!r}, but the sweep runs "
                         f"model = {_model(system)!r} (give the string= and top_drive= it "
                         "ran with)")
    for value in values:
        if not params.replace(**{parameter: float(value)}).drilling:
            raise ValueError(f"{parameter} = {value:g} gives W0 <= lam: the bit does not drill")
    points = []
    previous = start
    for value in values:
        here = params.replace(**{parameter: float(value)})
        carried = {} if previous is None else restart(previous, here, top_drive, modes)
        run = simulate_fixed(here, t_end=settle, dt=dt, record_every=0, **system, **carried)
        measured = run.continue_to(t_end=settle + measure, record_every=1) \
            if run.status == Status.FINISHED else run
        points.append(SweepPoint(float(value), attractor(measured), run))
        previous = measured if measured.status == Status.FINISHED else None
    return points, previous


def hysteresis(params: Params, parameter: str, values: ArrayLike, *, settle: float = 300.0,
               measure: float = 150.0, dt: float | None = None,
               string: StringSystem | Reduction | None = None,
               top_drive: TopDrive | None = None, modes: bool = True) -> Hysteresis:
    """Sweep ``parameter`` up through ``values`` and back down, carrying the state throughout.

    The upward sweep starts from the default start at the smallest value; the downward
    one starts where the upward one ended.  ``string``, ``top_drive`` and ``modes`` as
    for :func:`follow_attractor`.  Returns a :class:`Hysteresis`.
    """
    values, settle, measure = check_sweep(params, parameter, values, settle, measure)
    values = np.sort(values)
    system = dict(dt=dt, string=string, top_drive=top_drive, modes=modes)
    up, last = follow_attractor(params, parameter, values, settle=settle, measure=measure,
                                **system)
    down, _ = follow_attractor(params, parameter, values[::-1], settle=settle, measure=measure,
                               start=last, **system)
    down = down[::-1]
    return Hysteresis(parameter=parameter, values=values, up=up, down=down)
