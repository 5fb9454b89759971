"""The full coupled axial-torsional model (2.10)-(2.12): :func:`simulate`.

Validates every argument before any work is done, builds the initial history, and
runs the integrator core through the shared driver (:mod:`drillsim.driver`); the
result is a :class:`~drillsim.result.SimulationResult`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V
from . import accuracy, dense
from .arguments import StepLimit
from .driver import RunArguments, initial_state, not_drilling, with_tolerance
from .events import Model, Threshold
from .integrator import DEFAULT_MAX_EVENTS, DEFAULT_TIME_LIMIT
from .control.top_drive import TopDrive
from .params import Params
from .result import SimulationResult, attach_partial_result
from .string.driven import DrivenString
from .string.reduction import Reduction
from .string.system import StringSystem
from .tables import hermite_table

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence
    from numpy.typing import ArrayLike
    from .integrator import Progress

__all__ = ["simulate", "simulate_fixed", "default_dt", "STRETCHED_STEP"]

#: Default step in the stretched time of the axial dynamics, ``dt sqrt(n psi)``.
#: Chosen by the convergence study of ``docs/numerics.md``.
STRETCHED_STEP = 0.05


def default_dt(params: Params) -> float:
    """The default step: ``STRETCHED_STEP / sqrt(n psi)``, at most ``tau_n0 / 20``.

    The axial dynamics is the fastest part of the model and evolves on the
    stretched time ``tau sqrt(n psi)`` (section 4), so the step is fixed there;
    the cap keeps at least 20 steps per nominal delay.
    """
    V.instance("params", params, Params, "a drillsim.Params")
    return min(STRETCHED_STEP / params.sqrt_npsi, params.tau_n0 / 20.0)


def _call_history(history, taus, what):
    """``history`` at the array ``taus``, as a float array of rows ``what`` (one per quantity).

    A history that only takes a scalar is called point by point.  An exception of the
    user's callable propagates unchanged (the first one raised, when both ways fail).
    """
    try:
        raw = history(taus)
    except Exception as first:
        try:
            raw = np.array([np.asarray(history(tau)) for tau in taus]).T
        except Exception:
            raise first from None
    values, _ = V.real_array(f"history(tau) (rows {what})", raw)
    return values


def _sampled_history(history, params, state, dt):
    """Anchors of a callable history ``history(tau) -> (u, du, phi, dphi)`` on tau <= 0."""
    u0, du0, phi0, dphi0 = state
    omega0 = params.omega0
    theta_needed = phi0 - 2.0 * math.pi / params.n   # Theta(0) - 2 pi / n
    span = 2.0 * params.tau_n0
    max_span = 1e4 * params.tau_n0
    while True:
        m = int(math.ceil(span / dt)) + 1
        taus = np.linspace(-span, 0.0, m)
        vals = _call_history(history, taus, "u, du, phi, dphi")
        if vals.shape != (4, m):
            raise ValueError("history(tau) must return (u, du, phi, dphi) for an array of tau "
                             f"(shape (4, m)); got shape {vals.shape}")
        theta = omega0 * taus + vals[2]
        if theta[0] <= theta_needed:
            break
        if span >= max_span:
            raise ValueError("history: the angle Theta = omega0 tau + phi does not go back by one "
                             "blade spacing 2 pi / n within 1e4 nominal delays")
        span *= 2.0
    if np.any(omega0 + vals[3] < 0.0):
        raise ValueError("history: omega0 + dphi must be >= 0 (the bit never turns backwards)")
    if _turns_backwards(theta):
        raise ValueError("history: Theta = omega0 tau + phi must be non-decreasing")
    if (abs(vals[0, -1] - u0) > 1e-12 * (1 + abs(u0))
            or abs(vals[2, -1] - phi0) > 1e-12 * (1 + abs(phi0))):
        raise ValueError("history(0) must match state0 in position: u and phi are continuous "
                         f"(history(0) gives u={vals[0, -1]!r}, phi={vals[2, -1]!r}; "
                         f"state0 has u={u0!r}, phi={phi0!r})")
    return np.column_stack([taus, theta, vals[0], vals[1], vals[2], vals[3]])


def _angle_history(params, state, history, dt, speed0):
    """Anchors of the past for the angle-keyed models (FULL, ROTATION)."""
    u0, du0, phi0, dphi0 = state
    if history is None:
        # nominal motion through the initial position, turning at speed0
        span = 2.0 * math.pi / (params.n * speed0) * 2.0
        w = speed0 - params.omega0
        anchors = [[-span, phi0 - speed0 * span, u0, 0.0, phi0 - w * span, w],
                   [0.0, phi0, u0, 0.0, phi0, w]]
    elif callable(history):
        anchors = list(_sampled_history(history, params, state, dt))
    else:
        anchors, kinks = _anchor_array(history, params, state)
        if anchors[0][1] > anchors[-1][1] - 2.0 * math.pi / params.n:
            raise ValueError("history: the anchors must go back by one blade spacing in angle "
                             "(Theta(0) - 2 pi / n)")
        return _ends_at(anchors, state), kinks[:, 1]                   # keyed by angle
    return _ends_at(anchors, state), []


def _ends_at(anchors, state):
    """The anchors, with one more at tau = 0 when the state's rates differ from the last."""
    u0, du0, phi0, dphi0 = state
    last = anchors[-1]
    if last[3] != du0 or last[5] != dphi0:
        return np.vstack([anchors, [[0.0, phi0, u0, du0, phi0, dphi0]]])
    return anchors


def _turns_backwards(theta):
    """Whether the angles decrease by more than round-off (a few ulps of their size).

    ``Theta = omega0 tau + phi`` recomputed from rows of a stick, where it stands still,
    can step back by an ulp; that is no backward rotation.
    """
    return bool(np.any(np.diff(theta) < -4.0 * np.spacing(np.abs(theta[1:]) + 1.0)))


def _anchor_array(history, params, state):
    """Anchors given as rows ``(tau, u, du, phi, dphi[, kink])``, used as they are.

    Returns the kernel's anchors ``(t, Theta, u, du, phi, dphi)`` and the anchors flagged
    as kinks (switches whose trace through the delay is still to come), as arrays (rows).
    """
    try:
        a = np.array(history, dtype=float)
    except (TypeError, ValueError):
        a = None
    if a is None or a.ndim != 2 or a.shape[1] not in (5, 6) or a.shape[0] < 2:
        raise ValueError("history must be None, a callable history(tau) -> (u, du, phi, dphi), "
                         "or an array of anchors with rows (tau, u, du, phi, dphi) and an "
                         "optional sixth column flagging kinks, as result.history_anchors() "
                         "gives")
    if not np.all(np.isfinite(a)):
        raise ValueError("history: the anchors must be finite")
    if np.any(np.diff(a[:, 0]) < 0.0) or a[-1, 0] != 0.0:
        raise ValueError("history: anchor times must be non-decreasing and end at tau = 0")
    theta = params.omega0 * a[:, 0] + a[:, 3]
    if np.any(params.omega0 + a[:, 4] < 0.0) or _turns_backwards(theta):
        raise ValueError("history: the bit never turns backwards (omega0 + dphi >= 0)")
    u0, phi0 = state[0], state[2]
    if abs(a[-1, 1] - u0) > 1e-12 * (1 + abs(u0)) or abs(a[-1, 3] - phi0) > 1e-12 * (1 + abs(phi0)):
        raise ValueError("the last anchor (tau = 0) must match state0 in position (u, phi)")
    table = np.column_stack([a[:, 0], params.omega0 * a[:, 0] + a[:, 3], a[:, 1], a[:, 2],
                             a[:, 3], a[:, 4]])
    kinks = table[:0] if a.shape[1] == 5 else table[a[:, 5] != 0.0]
    return table, kinks


def _time_history(params, state, history, dt, span):
    """Anchors of the past for the time-keyed model (DELAY): ``u`` only, on ``[-span, 0]``."""
    u0, du0 = state[0], state[1]
    if history is None:
        anchors = [[-span, -params.omega0 * span, u0, 0.0, 0.0, 0.0],
                   [0.0, 0.0, u0, 0.0, 0.0, 0.0]]
    elif callable(history):
        m = int(math.ceil(span / dt)) + 1
        taus = np.linspace(-span, 0.0, m)
        vals = _call_history(history, taus, "u, du, ...")
        if vals.ndim != 2 or vals.shape[1] != m or vals.shape[0] < 2:
            raise ValueError("history(tau) must return (u, du, ...) for an array of tau "
                             f"(shape (>=2, m)); got shape {vals.shape}")
        if abs(vals[0, -1] - u0) > 1e-12 * (1 + abs(u0)):
            raise ValueError("history(0) must match state0 in position: u is continuous "
                             f"(history(0) gives u={vals[0, -1]!r}, state0 has u={u0!r})")
        zeros = np.zeros(m)
        anchors = list(np.column_stack([taus, params.omega0 * taus, vals[0], vals[1], zeros,
                                        zeros]))
    else:
        anchors, kinks = _anchor_array(history, params, state)
        if anchors[0][0] > -span:
            raise ValueError(f"history: the anchors must reach back to tau = {-span:g} "
                             "(1.5 times the initial delay)")
        if anchors[-1][3] != du0:
            anchors = np.vstack([anchors, [[0.0, 0.0, u0, du0, 0.0, 0.0]]])
        return anchors, kinks[:, 0]                                    # keyed by time
    if anchors[-1][3] != du0:
        anchors.append([0.0, 0.0, u0, du0, 0.0, 0.0])
    return anchors, []


def simulate(params: Params, t_end: float | None = None, dt: float | None = None,
             dphi0: float | None = None, state0: Sequence[float] | None = None,
             history: Callable[[np.ndarray], ArrayLike] | ArrayLike | None = None,
             record_every: int = 1, revolutions: float | None = None,
             stop_on: str | Threshold | Iterable[str | Threshold] = (),
             rotation: Callable[[ArrayLike], ArrayLike] | None = None,
             delay: Callable[[ArrayLike], ArrayLike] | None = None, *, tol: float | None = None,
             progress: bool | Callable[[Progress], object] | None = None,
             time_limit: float = DEFAULT_TIME_LIMIT,
             max_events: int = DEFAULT_MAX_EVENTS,
             record_events: Threshold | Iterable[Threshold] = (),
             t_eval: ArrayLike | None = None, top_drive: TopDrive | None = None,
             top_state0: Sequence[float] | None = None,
             string: StringSystem | Reduction | None = None,
             string_state0: Sequence[float] | None = None) -> SimulationResult:
    """Simulate the full model (2.10)-(2.12) with its stick phases and bit bouncing.

    Parameters
    ----------
    params : Params
        The dimensionless groups.
    t_end : float, optional
        End time (dimensionless ``tau``).  Required unless ``revolutions`` is given.
    dt : float, optional
        A fixed step of the grid, below ``tau_n0 / 4`` and within the scheme's stability
        limit ``2 sqrt(2) / sqrt(n psi)``; the run then has no error estimate.  Without
        ``dt`` the step is chosen for ``tol``.  :func:`default_dt` is the fixed step of
        earlier versions.
    dphi0 : float, optional
        Initial rotary kick ``phi'(0)``; default ``1e-3 omega0`` (``docs/model.md``).
        Ignored when ``state0`` is given.
    state0 : sequence of 4 floats, optional
        Initial ``(u, u', phi, phi')``.  ``(0, 0, 0, 0)`` is the exact, unstable
        nominal equilibrium, and a run from it stays there.
    history : callable, array or None
        ``history(tau) -> (u, du, phi, dphi)`` for an array ``tau <= 0`` (sampled at
        spacing ``dt``), or an array of Hermite anchors with rows
        ``(tau, u, du, phi, dphi)`` ending at ``tau = 0``, used as they are.  Default:
        nominal motion through the initial position, ``u = u(0)``, ``u' = 0`` and
        the bit turning at ``omega0`` (at ``rotation(0)`` with ``rotation=``) for all
        ``tau < 0`` (for the default state this is ``u = phi = 0``, ``docs/model.md``).
    record_every : int
        Keep one sample every this many grid steps (0: only the first and the last).
    revolutions : float, optional
        Stop when the bit has turned by ``2 pi revolutions`` (``docs/model.md``'s "N bit
        revolutions"), located as an event.
    stop_on : iterable of str or Threshold
        Event kinds that end the run (``status == "stopped"``), e.g. ``("axial_stick",)``
        (see :class:`~drillsim.events.EventKind`), and the user's thresholds on recorded
        quantities, e.g. ``Threshold("wob", 4.0, "rising")``
        (:class:`~drillsim.events.Threshold`), each located like a switch.
    rotation : callable, optional
        Prescribed rotation (section 6.1): ``rotation(tau)`` is the bit's angular speed
        ``omega0 + phi'(tau) >= 0``.  The torsional equation (2.11) is then not
        integrated; the axial dynamics, the delay (2.12) from the imposed angle, the
        friction and the torque on bit are.  A callable ``rotation.derivative`` is
        used for the slopes of its table if present.  Needs a finite ``t_end``;
        ``state0``'s ``phi'`` is replaced by ``rotation(0) - omega0``.
    delay : callable, optional
        Prescribed delay (section 6.1): ``delay(tau)`` is ``tau_n(tau) > 0``, with
        ``delay' < 1``.  The axial dynamics runs with the depth of cut
        ``n [v0 tau_n + u(tau) - u(tau - tau_n)]`` (2.19); ``phi`` is held at 0.
        The default history is ``u = u(0)`` for ``tau < 0``; a ``history`` callable
        needs to give ``(u, du)`` (further rows are ignored).  Needs a finite ``t_end``.

    tol : float, optional
        The relative accuracy asked of the summary values (``std_dphi``, ``rms_dphi``,
        ``mean_lambda_n_g``, the stick fractions, ``t_bounce``); default
        :data:`drillsim.accuracy.DEFAULT_TOL` (1e-4) when ``dt`` is not given.  The step
        is chosen by :mod:`drillsim.accuracy` (two companion runs at ``2 dt`` and
        ``4 dt``, on a second core when there is one); the result's
        ``error_estimate`` gives the estimate, and a
        :class:`~drillsim.accuracy.ToleranceWarning` says when it exceeds ``tol``.
    progress : bool or callable, optional
        ``True``: a progress bar counting the time ``tau`` (the revolutions for a run
        that ends on them) with tqdm when installed (a widget in Jupyter with the
        ``notebook`` extra), else a line on stderr; a callable receives a
        :class:`~drillsim.integrator.Progress` about every 0.02 s.
    time_limit : float
        A run whose estimated duration exceeds this many seconds (default one hour) is
        refused before it starts, with the estimate; raise it for a longer run.
    max_events : int
        Events stored at most in the result's ``events`` (all are counted in its
        ``stats``).
    record_events : Threshold or iterable of Threshold
        The user's events to locate and store in ``events`` without stopping (unless
        ``terminal``): the times the weight on bit, the torque, the bit speed, the depth
        of cut, ... cross a level (:class:`~drillsim.events.Threshold`).
    t_eval : array_like, optional
        Sorted times in ``[0, t_end]`` where the state is wanted: the result's
        ``t_eval`` and ``y_eval`` (``(u, u', phi, phi')``, shape ``(4, len(t_eval))``)
        from its dense output :attr:`~drillsim.result.SimulationResult.sol`.  Needs
        ``record_every=1``.
    top_drive : drillsim.TopDrive, optional
        The drive at the top of the string (``docs/control.md``): ``None`` or
        ``TopDrive.stiff()`` is the paper's model (the top turns at ``omega0``); a
        controlled drive adds its inertia and controller, and the result records the
        top's speed, the motor and surface torques and the controller's integral.
    top_state0 : sequence of 3 floats, optional
        With a controlled ``top_drive``: the top's angle and speed less
        ``(omega0 tau, omega0)`` and the controller's integral at ``tau = 0``; default
        ``(0, 0, 0)``, the top turning at ``omega0`` with the nominal twist.
    string : drillsim.string.Reduction or drillsim.string.StringSystem, optional
        The string above the bit resolved along its length (``docs/string.md``): a
        Craig-Bampton reduction of its torsional line (top clamped, at most six modes
        kept; ``params`` the paper's groups of the same ``I`` and ``C``).  The bit keeps
        the paper's law and axial equation; the result records the surface torque, the
        modes' coordinates and rates (``modal``, ``modal_rates``) and the string's energy
        terms.  With a controlled ``top_drive`` the top of the string is that drive
        (:class:`~drillsim.string.DrivenString`, ``model == "driven_string"``), and the
        result records its speed, motor torque and controller's integral too.  Not with
        ``rotation`` or ``delay``.
    string_state0 : sequence of float, optional
        With ``string`` (``m`` kept modes), ``2 m`` numbers: the modes' coordinates
        ``eta_1 .. eta_m``, then their rates ``eta_1' .. eta_m'``, at ``tau = 0`` (in the
        paper's units, each mode scaled to a unit modal inertia, as ``modal`` and
        ``modal_rates`` record them);
        with an axial line (``m_a`` modes, :class:`~drillsim.string.axial.AxialString`),
        ``2 m_a`` more: its modes' coordinates then their rates; default all zero, the modes
        at rest.  With the result's
        :attr:`~drillsim.result.SimulationResult.final_string_state`, ``final_state`` and
        ``history_anchors()`` a run continues another from any string state.

    Returns
    -------
    SimulationResult

    Raises
    ------
    ValueError
        For an invalid argument, named with its valid range, before any work is done.
    KeyboardInterrupt
        On Ctrl-C, within a fraction of a second; its ``result`` attribute holds the
        run so far (status ``"interrupted"``), which
        :meth:`~drillsim.result.SimulationResult.continue_to` can continue.

    Notes
    -----
    Imposed functions are sampled on a grid of spacing ``dt/2`` and interpolated by
    cubic Hermite (:mod:`drillsim.tables`), accurate to ``O(dt^4)`` like the
    integrator.
    """
    system = None if string is None else string_system(string, top_drive)
    limit = own_limit(system, top_drive)
    args = RunArguments.validate(params, t_end, dt, record_every, revolutions, stop_on,
                                 record_events=record_events, progress=progress,
                                 time_limit=time_limit, max_events=max_events, default_dt=None,
                                 own_limit=limit)
    if rotation is not None and delay is not None:
        raise ValueError("give at most one of rotation= and delay=")
    if string is not None and (rotation is not None or delay is not None):
        raise ValueError("string= cannot be combined with rotation= or delay= (the string "
                         "turns the bit: its speed is not imposed)")
    if string_state0 is not None and string is None:
        raise ValueError("string_state0 needs string= (the paper's lumped string has no modes)")
    state = initial_state(params, dphi0, state0)
    if t_eval is not None:
        t_eval = dense.t_eval_values(t_eval, args.t_end, args.record_every)
    if (rotation is not None or delay is not None) and not math.isfinite(args.t_end):
        raise ValueError("t_end must be finite with rotation= or delay= (the imposed function "
                         "is tabulated over [0, t_end])")
    if rotation is not None:
        V.callable_("rotation", rotation, "a callable rotation(tau)")
        build = _rotation_setup(params, state, history, rotation, args.t_end)
    elif delay is not None:
        V.callable_("delay", delay, "a callable delay(tau)")
        if args.revolutions is not None:
            raise ValueError("revolutions= cannot be used with delay= (the angle is not "
                             "modelled)")
        build = _delay_setup(params, state, history, delay, args.t_end)
    elif string is not None:
        build = _string_setup(params, state, history, system, args.t_end, top_drive,
                              top_state0, _string_state(system, string_state0))
    else:
        build = _angle_setup(params, state, history, args.t_end, top_drive, top_state0)
    if not params.drilling:
        return not_drilling(params, args.dt if args.dt is not None else default_dt(params),
                            state)
    try:
        result = with_tolerance(params, args, tol, build, default_tol=accuracy.DEFAULT_TOL,
                                first_step=accuracy.initial_step,
                                step_limit=math.inf if limit is None else limit.value)
    except KeyboardInterrupt as exc:
        attach_partial_result(exc, params, Model.FULL)
        raise
    result.t_eval = t_eval
    return result


def simulate_fixed(params: Params, *args, **kwargs) -> SimulationResult:
    """:func:`simulate` at the fixed step :func:`default_dt` unless ``dt`` or ``tol`` is given.

    The paper's figures and the analyses behind them run at this step, validated by the
    convergence study of ``docs/numerics.md``: their numbers do not depend on a
    tolerance's choice of step, and they need no companion runs.
    """
    if kwargs.get("dt") is None and kwargs.get("tol") is None:
        kwargs["dt"] = default_dt(params)
    return simulate(params, *args, **kwargs)


def _angle_setup(params, state, history, t_end, top_drive, top_state0):
    """``build(dt)`` for the full model, with the stiff drive or a controlled top drive."""
    if top_drive is not None:
        V.instance("top_drive", top_drive, TopDrive, "a drillsim.TopDrive or None")
    if top_drive is None or top_drive.is_stiff:
        _no_top_state(top_state0)

        def build(dt):
            anchors, kinks = _angle_history(params, state, history, dt, params.omega0)
            return Model.FULL, state, anchors, kinks, None, {}
        return build
    system = _top_drive_system(params, t_end, top_drive, top_state0)

    def build(dt):
        anchors, kinks = _angle_history(params, state, history, dt, params.omega0)
        return (Model.TOP_DRIVE, state, anchors, kinks, _schedule(top_drive, t_end, dt),
                system)
    return build


def _no_top_state(top_state0):
    """Refuse a ``top_state0`` without a controlled top drive."""
    if top_state0 is not None:
        raise ValueError("top_state0 needs a controlled top_drive (the stiff drive has no "
                         "state of its own)")


def _top_drive_system(params, t_end, top_drive, top_state0):
    """The integrator's keyword arguments of a controlled ``top_drive`` (its values and
    its state at ``tau = 0``), checked."""
    top_state = ((0.0, 0.0, 0.0) if top_state0 is None
                 else V.real_vector("top_state0", top_state0, 3, labels=("chi", "dchi", "z")))
    if params.omega0 + top_state[1] < 0.0:
        raise ValueError(f"top_state0: dchi = {top_state[1]!r} < -omega0 turns the top drive "
                         f"backwards; valid range: dchi >= {-params.omega0:g}")
    if top_drive.omega_ref is not None and not math.isfinite(t_end):
        raise ValueError("t_end must be finite with a top drive's omega_ref (the set-point is "
                         "tabulated over [0, t_end])")
    return {"top_drive": top_drive.kernel_values(), "top_state": top_state}


def _schedule(top_drive, t_end, dt):
    """The table of a top drive's speed set-point at spacing ``dt / 2``, or None."""
    if top_drive.omega_ref is None:
        return None
    return hermite_table(top_drive.omega_ref, 0.0, t_end + dt, 0.5 * dt,
                         derivative=getattr(top_drive.omega_ref, "derivative", None),
                         name="omega_ref")


def own_limit(system, top_drive):
    """The :class:`~drillsim.arguments.StepLimit` of a string ``system`` or a controlled
    lumped ``top_drive`` on a fixed step (None for the paper's systems)."""
    if system is not None:
        return StepLimit(system.step_limit(), "the string",
                         "its highest kept mode, or its top drive's controller, is the "
                         "fastest of the model", "docs/string.md")
    if top_drive is not None and isinstance(top_drive, TopDrive) and not top_drive.is_stiff:
        return StepLimit(top_drive.stability_limit(), "the top drive's controller",
                         "the top's motion under its gains, about 2.78 j / kp, is the "
                         "fastest of the model", "docs/control.md")
    return None


def string_system(string, top_drive):
    """The kernel's string of ``string=``: its :class:`StringSystem`, with a controlled
    ``top_drive`` the :class:`DrivenString` of both."""
    if isinstance(string, DrivenString):
        raise ValueError("string: give the StringSystem (or its Reduction) and the top drive "
                         "as top_drive=, not a DrivenString")
    system = string if isinstance(string, StringSystem) else StringSystem.of(string)
    if top_drive is not None:
        V.instance("top_drive", top_drive, TopDrive, "a drillsim.TopDrive or None")
    if top_drive is None or top_drive.is_stiff:
        return system
    return DrivenString.of(system, top_drive)


def _string_state(system, string_state0):
    """``string_state0`` checked against the kept modes of ``system``: ``2 m`` floats (an
    empty tuple for the modes at rest), then ``2 m_a`` for its axial line's ``m_a``."""
    if string_state0 is None:
        return ()
    m = system.modes
    axial = system.string.axial if isinstance(system, DrivenString) else system.axial
    m_a = 0 if axial is None else axial.modes
    labels = ([f"eta{j}" for j in range(1, m + 1)] + [f"deta{j}" for j in range(1, m + 1)]
              + [f"axial_eta{j}" for j in range(1, m_a + 1)]
              + [f"axial_deta{j}" for j in range(1, m_a + 1)])
    return V.real_vector("string_state0", string_state0, 2 * (m + m_a), labels=labels or None)


def _string_setup(params, state, history, system, t_end, top_drive, top_state0, string_state):
    """``build(dt)`` for the bit at the bottom of the reduced string ``system`` (a
    :class:`DrivenString`: turned by its controlled top drive), its modes starting at
    ``string_state``."""
    if not isinstance(system, DrivenString):
        _no_top_state(top_state0)

        def build(dt):
            anchors, kinks = _angle_history(params, state, history, dt, params.omega0)
            return (Model.STRING, state, anchors, kinks, None,
                    {"string": system, "string_state": string_state})
        return build
    own = _top_drive_system(params, t_end, top_drive, top_state0)

    def build(dt):
        anchors, kinks = _angle_history(params, state, history, dt, params.omega0)
        return (Model.DRIVEN_STRING, state, anchors, kinks, _schedule(top_drive, t_end, dt),
                dict(own, string=system, string_state=string_state))
    return build


def _rotation_setup(params, state, history, rotation, t_end):
    """``build(dt)`` for an imposed bit speed: its table at spacing ``dt / 2`` and the past."""
    def build(dt):
        tab = hermite_table(rotation, 0.0, t_end + dt, 0.5 * dt,
                            derivative=getattr(rotation, "derivative", None), name="rotation")
        speeds = tab.data[:, 0]
        if np.any(speeds < 0.0):
            raise ValueError("rotation(tau) is the bit's angular speed and must be >= 0 "
                             f"(found {speeds.min():g})")
        if speeds[0] <= 0.0:
            raise ValueError("rotation(0) must be > 0 (the delay needs a turning bit at tau=0)")
        start = state[:3] + [speeds[0] - params.omega0]
        anchors, kinks = _angle_history(params, start, history, dt, speeds[0])
        return Model.ROTATION, start, anchors, kinks, tab, {}
    return build


def _delay_setup(params, state, history, delay, t_end):
    """``build(dt)`` for an imposed delay: its table at spacing ``dt / 2`` and the past."""
    def build(dt):
        tab = hermite_table(delay, 0.0, t_end + dt, 0.5 * dt,
                            derivative=getattr(delay, "derivative", None), name="delay")
        h, dh = tab.data[:, 0], tab.data[:, 1]
        if np.any(h <= 0.0):
            raise ValueError(f"delay(tau) must be > 0 (found {h.min():g})")
        if np.any(dh >= 1.0):
            raise ValueError("delay'(tau) must be < 1: the delayed instant tau - tau_n must "
                             f"move forward (found a slope {dh.max():g})")
        if dt >= h.min() / 4:
            raise ValueError(f"dt = {dt:g} must be below min(delay)/4 = {h.min() / 4:g}")
        start = state[:2] + [0.0, 0.0]
        anchors, kinks = _time_history(params, start, history, dt, 1.5 * h[0])
        return Model.DELAY, start, anchors, kinks, tab, {}
    return build
