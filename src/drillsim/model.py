"""The full coupled axial-torsional model (2.10)-(2.12): :func:`simulate`.

Builds the initial history, validates every argument before any work is done,
runs the integrator core (:mod:`drillsim.kernel`) and wraps what it returns in a
:class:`~drillsim.result.SimulationResult`.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from . import history as hb
from . import kernel as K
from .params import Params
from .result import SimulationResult
from .tables import hermite_table

__all__ = ["simulate", "default_dt", "STRETCHED_STEP"]

#: Default step in the stretched time of the axial dynamics, ``dt sqrt(n psi)``.
#: Chosen by the convergence study of ``docs/numerics.md``.
STRETCHED_STEP = 0.05

#: The table argument of the kernel when a model needs none.
NO_TABLE = np.zeros((2, 2))

_STATUS = {
    K.FINISHED: "finished",
    K.BOUNCED: "bounced",
    K.STOPPED: "stopped",
    K.FAIL_HISTORY: "failed",
    K.FAIL_ZENO: "failed",
    K.FAIL_NONFINITE: "failed",
}


def default_dt(params: Params) -> float:
    """The default step: ``STRETCHED_STEP / sqrt(n psi)``, at most ``tau_n0 / 20``.

    The axial dynamics is the fastest part of the model and evolves on the
    stretched time ``tau sqrt(n psi)`` (section 4), so the step is fixed there;
    the cap keeps at least 20 steps per nominal delay.
    """
    return min(STRETCHED_STEP / params.sqrt_npsi, params.tau_n0 / 20.0)


def _real(name, value, ok, valid):
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    if not ok(float(value)):
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")
    return float(value)


def _state_tuple(state0):
    try:
        values = [float(v) for v in state0]
    except (TypeError, ValueError):
        raise ValueError("state0 must be a sequence (u, du, phi, dphi) of 4 finite numbers")
    if len(values) != 4 or not all(math.isfinite(v) for v in values):
        raise ValueError(
            f"state0 must be a sequence (u, du, phi, dphi) of 4 finite numbers, got {state0!r}")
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
        try:
            vals = np.asarray(history(taus), dtype=float)
        except Exception:
            vals = np.array([np.asarray(history(tau), dtype=float) for tau in taus]).T
        if vals.shape != (4, m):
            raise ValueError("history(tau) must return (u, du, phi, dphi) for an array of tau "
                             f"(shape (4, m)); got shape {vals.shape}")
        if not np.all(np.isfinite(vals)):
            raise ValueError("history(tau) returned non-finite values on tau <= 0")
        theta = omega0 * taus + vals[2]
        if theta[0] <= theta_needed:
            break
        if span >= max_span:
            raise ValueError("history: the angle Theta = omega0 tau + phi does not go back by one "
                             "blade spacing 2 pi / n within 1e4 nominal delays")
        span *= 2.0
    if np.any(omega0 + vals[3] < 0.0):
        raise ValueError("history: omega0 + dphi must be >= 0 (the bit never turns backwards)")
    if np.any(np.diff(theta) < 0.0):
        raise ValueError("history: Theta = omega0 tau + phi must be non-decreasing")
    if abs(vals[0, -1] - u0) > 1e-12 * (1 + abs(u0)) or abs(vals[2, -1] - phi0) > 1e-12 * (1 + abs(phi0)):
        raise ValueError("history(0) must match state0 in position: u and phi are continuous "
                         f"(history(0) gives u={vals[0, -1]!r}, phi={vals[2, -1]!r}; "
                         f"state0 has u={u0!r}, phi={phi0!r})")
    return np.column_stack([taus, theta, vals[0], vals[1], vals[2], vals[3]])


def _initial_mode(params, p, tab, state, H, hidx):
    """The Filippov mode of the initial state (MODEL.md), ``n Delta`` and a stick's end."""
    u0, du0, phi0, dphi0 = state
    nD, s = K.delayed(H, hidx, p, tab, 0.0, np.array(state + [0.0, 0.0]))
    if s != s:
        raise RuntimeError("internal error: the initial history does not cover one delay")
    v0, omega0, lam = params.v0, params.omega0, params.lam
    if p[K.P_MODEL] == K.REDUCED:
        mode = K.SLIP_DOWN
    elif du0 > -v0:
        mode = K.SLIP_DOWN
    elif du0 < -v0:
        mode = K.SLIP_UP
    else:
        mode = K.axial_mode_at_rest(nD, lam)
    texit = math.inf
    if omega0 + dphi0 == 0.0 and p[K.P_MODEL] in (K.FULL, K.REDUCED):
        dy = K.rhs(mode, p, tab, 0.0, u0, du0, phi0, dphi0, nD)
        if dy[3] <= 0.0:           # at rest and the torque does not overcome the reaction
            mode = K.TORSIONAL_STICK
            texit = K.torsional_stick_exit(p, tab, 0.0, np.array(state + [0.0, 0.0]), nD)
    return mode, nD, texit


def _common_args(params, t_end, dt, record_every, revolutions, stop_on):
    """Validate the arguments every driver shares; returns them normalised."""
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if t_end is None and revolutions is None:
        raise ValueError("give t_end (dimensionless end time) or revolutions")
    t_end = math.inf if t_end is None else _real("t_end", t_end, lambda v: v > 0, "t_end > 0")
    if revolutions is not None:
        revolutions = _real("revolutions", revolutions, lambda v: v > 0, "revolutions > 0")
    if dt is None:
        dt = default_dt(params)
    dt = _real("dt", dt, lambda v: 0 < v < params.tau_n0 / 4,
               f"0 < dt < tau_n0/4 = {params.tau_n0 / 4:.6g}")
    if isinstance(record_every, bool) or not isinstance(record_every, numbers.Integral) \
            or record_every < 0:
        raise ValueError(f"record_every must be an integer >= 0, got {record_every!r}")
    return t_end, dt, int(record_every), revolutions, _stop_mask(stop_on)


def _initial_state(params, dphi0, state0):
    if state0 is None:
        if dphi0 is None:
            dphi0 = 1e-3 * params.omega0
        dphi0 = _real("dphi0", dphi0, lambda v: v >= -params.omega0,
                      f"dphi0 >= -omega0 = {-params.omega0:g}")
        state = [0.0, 0.0, 0.0, dphi0]
    else:
        state = _state_tuple(state0)
    if params.omega0 + state[3] < 0.0:
        raise ValueError(f"state0: dphi = {state[3]!r} < -omega0 would turn the bit backwards; "
                         f"valid range: dphi >= {-params.omega0:g}")
    return state


def _start(params, model, p, tab, state, anchors, dt, t_end, revolutions, record_every,
           stop_mask):
    """Assemble the kernel state for a fresh run and run it."""
    H, hidx = hb.new_buffer(np.array(anchors))
    hidx[hb.CURSOR] = hidx[hb.COUNT] - 2
    mode, nD, texit = _initial_mode(params, p, tab, state, H, hidx)
    if mode == K.TORSIONAL_STICK and p[K.P_MODEL] == K.FULL:
        state[1] = -params.v0
    y = np.array(state + [0.0, 0.0])
    fs = np.zeros(K.NF)
    fs[K.F_DT] = dt
    fs[K.F_TEND] = t_end
    fs[K.F_THETA_STOP] = np.inf if revolutions is None else state[2] + 2.0 * math.pi * revolutions
    fs[K.F_TEXIT] = texit
    fs[K.F_ND_FROZEN] = nD
    fs[K.F_TBOUNCE] = np.nan
    iss = np.zeros(K.NI, dtype=np.int64)
    iss[K.I_MODE] = mode
    iss[K.I_RECORD_EVERY] = record_every
    iss[K.I_STOP_MASK] = stop_mask
    BP = np.zeros(16)
    bidx = np.zeros(2, dtype=np.int64)
    if p[K.P_MODEL] != K.REDUCED:
        # the junction history -> solution at tau = 0 may be a kink
        BP = K.bp_push(BP, bidx, K.switch_key(p, 0.0, y))
    st = dict(p=p, tab=tab, y=y, fs=fs, iss=iss, H=H, hidx=hidx, BP=BP, bidx=bidx)
    return _run(params, dt, st, record_every, model=model)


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
        anchors = _anchor_array(history, params, state)
        if anchors[0][1] > anchors[-1][1] - 2.0 * math.pi / params.n:
            raise ValueError("history: the anchors must go back by one blade spacing in angle "
                             "(Theta(0) - 2 pi / n)")
    last = anchors[-1]
    if last[3] != du0 or last[5] != dphi0:
        anchors.append([0.0, phi0, u0, du0, phi0, dphi0])
    return anchors


def _anchor_array(history, params, state):
    """Anchors given as an array of rows ``(tau, u, du, phi, dphi)``, used as they are."""
    try:
        a = np.array(history, dtype=float)
    except (TypeError, ValueError):
        a = None
    if a is None or a.ndim != 2 or a.shape[1] != 5 or a.shape[0] < 2:
        raise ValueError("history must be None, a callable history(tau) -> (u, du, phi, dphi), "
                         "or an array of anchors with rows (tau, u, du, phi, dphi) "
                         "(to continue a result use result.continue_to)")
    if not np.all(np.isfinite(a)):
        raise ValueError("history: the anchors must be finite")
    if np.any(np.diff(a[:, 0]) < 0.0) or a[-1, 0] != 0.0:
        raise ValueError("history: anchor times must be non-decreasing and end at tau = 0")
    theta = params.omega0 * a[:, 0] + a[:, 3]
    if np.any(params.omega0 + a[:, 4] < 0.0) or np.any(np.diff(theta) < 0.0):
        raise ValueError("history: the bit never turns backwards (omega0 + dphi >= 0)")
    u0, phi0 = state[0], state[2]
    if abs(a[-1, 1] - u0) > 1e-12 * (1 + abs(u0)) or abs(a[-1, 3] - phi0) > 1e-12 * (1 + abs(phi0)):
        raise ValueError("the last anchor (tau = 0) must match state0 in position (u, phi)")
    return [[r[0], params.omega0 * r[0] + r[3], r[1], r[2], r[3], r[4]] for r in a]


def _time_history(params, state, history, dt, span):
    """Anchors of the past for the time-keyed model (DELAY): ``u`` only, on ``[-span, 0]``."""
    u0, du0 = state[0], state[1]
    if history is None:
        anchors = [[-span, -params.omega0 * span, u0, 0.0, 0.0, 0.0],
                   [0.0, 0.0, u0, 0.0, 0.0, 0.0]]
    elif callable(history):
        m = int(math.ceil(span / dt)) + 1
        taus = np.linspace(-span, 0.0, m)
        vals = np.asarray(history(taus), dtype=float)
        if vals.ndim != 2 or vals.shape[1] != m or vals.shape[0] < 2:
            raise ValueError("history(tau) must return (u, du, ...) for an array of tau "
                             f"(shape (>=2, m)); got shape {vals.shape}")
        if not np.all(np.isfinite(vals[:2])):
            raise ValueError("history(tau) returned non-finite values on tau <= 0")
        if abs(vals[0, -1] - u0) > 1e-12 * (1 + abs(u0)):
            raise ValueError("history(0) must match state0 in position: u is continuous "
                             f"(history(0) gives u={vals[0, -1]!r}, state0 has u={u0!r})")
        zeros = np.zeros(m)
        anchors = list(np.column_stack([taus, params.omega0 * taus, vals[0], vals[1], zeros,
                                        zeros]))
    else:
        anchors = _anchor_array(history, params, state)
        if anchors[0][0] > -span:
            raise ValueError(f"history: the anchors must reach back to tau = {-span:g} "
                             "(1.5 times the initial delay)")
    if anchors[-1][3] != du0:
        anchors.append([0.0, 0.0, u0, du0, 0.0, 0.0])
    return anchors


def simulate(params: Params, t_end=None, dt=None, dphi0=None, state0=None, history=None,
             record_every=1, revolutions=None, stop_on=(), rotation=None, delay=None):
    """Simulate the full model (2.10)-(2.12) with its stick phases and bit bouncing.

    Parameters
    ----------
    params : Params
        The dimensionless groups.
    t_end : float, optional
        End time (dimensionless ``tau``).  Required unless ``revolutions`` is given.
    dt : float, optional
        Nominal step of the fixed grid; :func:`default_dt` when omitted.  Must be
        below ``tau_n0 / 4``.
    dphi0 : float, optional
        Initial rotary kick ``phi'(0)``; default ``1e-3 omega0`` (MODEL.md).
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
        ``tau < 0`` (for the default state this is MODEL.md's ``u = phi = 0``).
    record_every : int
        Keep one sample every this many grid steps (0: only the first and the last).
    revolutions : float, optional
        Stop when the bit has turned by ``2 pi revolutions`` (MODEL.md's "N bit
        revolutions"), located as an event.
    stop_on : iterable of str
        Event kinds that end the run (``status == "stopped"``), e.g. ``("axial_stick",)``.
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

    Returns
    -------
    SimulationResult

    Notes
    -----
    Imposed functions are sampled on a grid of spacing ``dt/2`` and interpolated by
    cubic Hermite (:mod:`drillsim.tables`), accurate to ``O(dt^4)`` like the
    integrator.
    """
    t_end, dt, record_every, revolutions, stop_mask = _common_args(
        params, t_end, dt, record_every, revolutions, stop_on)
    if rotation is not None and delay is not None:
        raise ValueError("give at most one of rotation= and delay=")
    state = _initial_state(params, dphi0, state0)
    if not params.drilling:
        return _not_drilling(params, dt, state)

    if rotation is None and delay is None:
        p = K.parameter_vector(params)
        anchors = _angle_history(params, state, history, dt, params.omega0)
        return _start(params, "full", p, NO_TABLE, state, anchors, dt, t_end, revolutions,
                      record_every, stop_mask)

    if not math.isfinite(t_end):
        raise ValueError("t_end must be finite with rotation= or delay= (the imposed function "
                         "is tabulated over [0, t_end])")
    if not callable(rotation if rotation is not None else delay):
        raise ValueError("rotation= and delay= take a callable of tau")
    if rotation is not None:
        tab = hermite_table(rotation, 0.0, t_end + dt, 0.5 * dt,
                            derivative=getattr(rotation, "derivative", None), name="rotation")
        speeds = tab.data[:, 0]
        if np.any(speeds < 0.0):
            raise ValueError("rotation(tau) is the bit's angular speed and must be >= 0 "
                             f"(found {speeds.min():g})")
        if speeds[0] <= 0.0:
            raise ValueError("rotation(0) must be > 0 (the delay needs a turning bit at tau=0)")
        state[3] = speeds[0] - params.omega0
        p = K.parameter_vector(params, K.ROTATION, tab.x0, tab.dx)
        anchors = _angle_history(params, state, history, dt, speeds[0])
        return _start(params, "rotation", p, tab.data, state, anchors, dt, t_end, revolutions,
                      record_every, stop_mask)

    if revolutions is not None:
        raise ValueError("revolutions= cannot be used with delay= (the angle is not modelled)")
    tab = hermite_table(delay, 0.0, t_end + dt, 0.5 * dt,
                        derivative=getattr(delay, "derivative", None), name="delay")
    h, dh = tab.data[:, 0], tab.data[:, 1]
    if np.any(h <= 0.0):
        raise ValueError(f"delay(tau) must be > 0 (found {h.min():g})")
    if np.any(dh >= 1.0):
        raise ValueError("delay'(tau) must be < 1: the delayed instant tau - tau_n must move "
                         f"forward (found a slope {dh.max():g})")
    if dt >= h.min() / 4:
        raise ValueError(f"dt = {dt:g} must be below min(delay)/4 = {h.min() / 4:g}")
    state[2] = state[3] = 0.0
    anchors = _time_history(params, state, history, dt, 1.5 * h[0])
    p = K.parameter_vector(params, K.DELAY, tab.x0, tab.dx)
    return _start(params, "delay", p, tab.data, state, anchors, dt, t_end, None, record_every,
                  stop_mask)


def _stop_mask(stop_on):
    if isinstance(stop_on, str):
        stop_on = (stop_on,)
    names = {v: k for k, v in K.EVENT_NAMES.items() if k not in (K.EV_BREAKPOINT, K.EV_ANGLE_STOP)}
    mask = 0
    for name in stop_on:
        if name not in names:
            raise ValueError(f"stop_on: unknown event kind {name!r}; valid kinds: "
                             f"{', '.join(sorted(names))}")
        mask |= 1 << names[name]
    return mask


def _run(params, dt, st, record_every, model="full"):
    """Run the kernel on the kernel state ``st`` (modified in place) and wrap the result."""
    fs, iss, y = st["fs"], st["iss"], st["y"]
    t_start = float(fs[K.F_T])
    st["q0"] = (float(y[4]), float(y[5]))
    st["stick0"] = (float(fs[K.F_T_AXIAL_STICK]), float(fs[K.F_T_TORSIONAL_STICK]))
    iss[K.I_NREC] = 0
    iss[K.I_NEV] = 0
    iss[K.I_STEPS] = 0
    iss[K.I_STATUS] = K.RUNNING
    if math.isfinite(fs[K.F_TEND]) and record_every > 0:
        cap = int((fs[K.F_TEND] - t_start) / (dt * record_every)) + 4
    else:
        cap = 1024
    rec = np.empty((cap, K.NR))
    ev_t = np.empty(64)
    ev_k = np.empty(64, dtype=np.int64)
    H, BP, rec, ev_t, ev_k = K.run(st["p"], st["tab"], y, fs, iss, st["H"], st["hidx"],
                                   st["BP"], st["bidx"], rec, ev_t, ev_k)
    st["H"], st["BP"] = H, BP
    code = int(iss[K.I_STATUS])
    status = _STATUS[code]
    events = [(float(ev_t[i]), K.EVENT_NAMES[int(ev_k[i])]) for i in range(iss[K.I_NEV])]
    return SimulationResult(params, dt, t_start, status, K.STATUS_MESSAGES[code],
                            rec[:iss[K.I_NREC]].copy(), events, st, model=model)


def continue_run(result, t_end=None, record_every=None, revolutions=None, stop_on=None):
    """Continue ``result`` (see :meth:`SimulationResult.continue_to`)."""
    if result.status not in ("finished", "stopped"):
        raise ValueError(f"cannot continue a run whose status is {result.status!r}")
    if t_end is None and revolutions is None:
        raise ValueError("give t_end or revolutions to continue a run")
    old = result._kernel_state
    if result.model in ("rotation", "delay"):
        # the imposed function was tabulated over the first run's [0, t_end + dt]
        table_end = old["p"][K.P_TX0] + old["p"][K.P_TDX] * (old["tab"].shape[0] - 1)
        if t_end is None or t_end > table_end:
            raise ValueError(f"t_end must be given and <= {table_end:g} to continue a run with "
                             "an imposed rotation or delay (its table ends there)")
    t_end = math.inf if t_end is None else _real(
        "t_end", t_end, lambda v: v > result.t_final, f"t_end > t_final = {result.t_final:g}")
    if revolutions is not None:
        revolutions = _real("revolutions", revolutions, lambda v: v > 0, "revolutions > 0")
    st = {key: (value.copy() if isinstance(value, np.ndarray) else value)
          for key, value in old.items()}
    fs = st["fs"]
    fs[K.F_TEND] = t_end
    theta_now = result.params.omega0 * fs[K.F_T] + st["y"][2]
    fs[K.F_THETA_STOP] = np.inf if revolutions is None else theta_now + 2.0 * math.pi * revolutions
    if record_every is None:
        record_every = int(st["iss"][K.I_RECORD_EVERY])
    st["iss"][K.I_RECORD_EVERY] = record_every
    if stop_on is not None:
        st["iss"][K.I_STOP_MASK] = _stop_mask(stop_on)
    return _run(result.params, result.dt, st, record_every, model=result.model)


def _not_drilling(params, dt, state):
    fs = np.zeros(K.NF)
    fs[K.F_TBOUNCE] = np.nan
    iss = np.zeros(K.NI, dtype=np.int64)
    st = dict(y=np.array(state + [0.0, 0.0]), fs=fs, iss=iss, q0=(0.0, 0.0), stick0=(0.0, 0.0))
    message = (f"not drilling: W0 = {params.W0:g} <= lam = {params.lam:g}, the weight on bit does "
               "not overcome the wearflat contact force (only frictional contact); nothing to "
               "integrate")
    return SimulationResult(params, dt, 0.0, "not_drilling", message, np.empty((0, K.NR)), [], st)
