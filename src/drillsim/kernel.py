"""The integrator core: fixed-step RK4 with Filippov mode switching and event location.

Everything here is scalar Python over numpy arrays so that numba can compile it
(see :mod:`drillsim._jit`); the same source runs unchanged as pure Python.

State and modes
---------------
The state is ``y = (u, u', phi, phi', Q2, Qg)`` in the paper's deviation
variables, plus two running integrals ``Q2 = int phi'^2`` and
``Qg = int g`` that the integrator carries so that the summary does not depend
on how often the output is sampled.  The axial speed is ``X' = v0 + u'`` and the
angular speed ``Theta' = omega0 + phi'``.  The mode is one of

* ``SLIP_DOWN``   ``X' > 0``, wearflat in contact: ``g = 0``;
* ``SLIP_UP``     ``X' < 0``, contact lost: ``g = 1``;
* ``AXIAL_STICK`` ``X' = 0`` held, ``g = n Delta / lam`` in [0, 1] (2.14)-(2.16);
* ``TORSIONAL_STICK`` ``Theta' = X' = 0`` held (2.17)-(2.18), solved exactly;

with ``n Delta = delta - (W0 - lam)`` the excess of the bit's depth of cut
(2.19) over its nominal value.  In these variables (2.10)-(2.11) read

    u''   = psi (lam g - n Delta)
    phi'' = -phi - n Delta + beta lam g,
    n Delta = n [(u - u_d) - (v0/omega0)(phi - phi_d)],

where ``u_d, phi_d`` are ``u, phi`` where the angle was ``Theta - 2 pi / n``
(using (2.12), ``v0 (tau_n - tau_n0) = -(v0/omega0)(phi - phi_d)``).  Written
this way the nominal equilibrium ``u = u' = phi = phi' = 0`` gives exactly zero
right-hand sides, so a run from it stays put without relying on round-off.

Models
------
The same core integrates four vector fields (``p[P_MODEL]``):

* ``FULL``      the full model (2.10)-(2.12);
* ``ROTATION``  the axial dynamics of the full model under an imposed bit speed
  ``Theta' = f(tau)`` (section 6.1): ``phi' = f - omega0`` is integrated, the
  torsional equation is not; the delay is still found from the angle;
* ``DELAY``     the axial dynamics under an imposed delay ``tau_n = h(tau)``
  (section 6.1): the delayed point is looked up by time, ``s = tau - h(tau)``,
  and ``n Delta = n [v0 (h - tau_n0) + u - u(s)]``;
* ``REDUCED``   the reduced torsional model (5.3)/(5.7),
  ``phi'' + phi = -(1 - beta) lam <g>(omega0 + phi')``, with the torsional stick;
  ``u`` is not integrated.

``f``, ``h`` and the law ``<g>(omega)`` come as a uniform cubic-Hermite table
``tab`` (values and slopes; :mod:`drillsim.tables`).  For ``REDUCED`` the law is
zero at and above the cutoff speed ``p[P_WC]``; crossing it is an event.

Steps and events
----------------
Steps are taken on the fixed grid ``t_k = t_grid0 + k dt``.  After each step the
event functions of the current mode are evaluated; where one changed sign the
crossing is located by an Illinois (modified regula falsi) iteration on the
event function of the *actual* RK4 sub-step from the step start, until the
bracket is shorter than ``event_tol(dt) = dt**5`` in time (floored at a few
ulps of the step).  The step is cut there, the state is taken on the far side
of the surface, the mode is switched by the Filippov rules of MODEL.md
(projecting the velocity onto the sliding surface when the bit sticks), and
the rest of the step to the grid point is integrated in the new mode.  The
angle of every switch is remembered: when the delayed angle later passes it
(the switch seen through the delay), the step is cut there too, so that no
step straddles a kink of the delayed term and the scheme keeps its order.
"""

import math

import numpy as np

from ._jit import njit, njit_inline
from . import history as hb

# -- models -----------------------------------------------------------------
FULL, ROTATION, DELAY, REDUCED = 0, 1, 2, 3

# -- modes ------------------------------------------------------------------
SLIP_DOWN, SLIP_UP, AXIAL_STICK, TORSIONAL_STICK = 0, 1, 2, 3
MODE_NAMES = ("slip_down", "slip_up", "axial_stick", "torsional_stick")

# -- event kinds ------------------------------------------------------------
EV_AXIAL_STICK = 1       # X' reached 0 and the bit sticks axially
EV_SLIP_DOWN = 2         # into downward slip (from stick, or crossing X' = 0)
EV_SLIP_UP = 3           # into upward slip: wearflat contact lost
EV_TORSIONAL_STICK = 4   # Theta' reached 0: the bit stops
EV_TORSIONAL_SLIP = 5    # torque overcomes the reaction: the bit turns again
EV_BOUNCE = 6            # depth of cut reached 0: bit bouncing, run stops
EV_BREAKPOINT = 7        # a past switch seen through the delay (internal)
EV_ANGLE_STOP = 8        # the requested number of revolutions is reached
EV_CUTOFF = 9            # reduced model: the speed crossed the law's cutoff
EVENT_NAMES = {
    EV_AXIAL_STICK: "axial_stick",
    EV_SLIP_DOWN: "slip_down",
    EV_SLIP_UP: "slip_up",
    EV_TORSIONAL_STICK: "torsional_stick",
    EV_TORSIONAL_SLIP: "torsional_slip",
    EV_BOUNCE: "bounce",
    EV_BREAKPOINT: "breakpoint",
    EV_ANGLE_STOP: "revolutions",
    EV_CUTOFF: "cutoff",
}

# -- run status -------------------------------------------------------------
RUNNING, FINISHED, BOUNCED, STOPPED, FAIL_HISTORY, FAIL_ZENO, FAIL_NONFINITE = range(7)
STATUS_MESSAGES = (
    "running",
    "finished: reached the requested end",
    "bit bouncing: the depth of cut reached zero (2.19); the model stops being valid",
    "stopped on a requested event",
    "failed: the delayed point left the stored history (the step is longer than the delay?)",
    "failed: more than 64 mode switches within one step (chattering)",
    "failed: the state became non-finite",
)

# -- parameter vector p -----------------------------------------------------
P_N, P_PSI, P_BETA, P_LAM, P_W0, P_OMEGA0, P_V0, P_KAPPA, P_DTHETA, P_D0, P_TAU_N0, \
    P_MODEL, P_TX0, P_TDX, P_WC = range(15)
NP = 15

# -- float scalars fs / int scalars iss (in/out of run) --------------------
F_T, F_GRID0, F_DT, F_TEND, F_THETA_STOP, F_TEXIT, F_ND_FROZEN, F_TBOUNCE, \
    F_T_AXIAL_STICK, F_T_TORSIONAL_STICK = range(10)
NF = 10
I_MODE, I_STATUS, I_K, I_RECORD_EVERY, I_STOP_MASK, I_NREC, I_NEV, I_STEPS, \
    I_RHS, I_SWITCHES, I_BREAKPOINTS, I_LOCATE_ITERS = range(12)
NI = 12

# -- recorded columns -------------------------------------------------------
R_T, R_U, R_DU, R_PHI, R_DPHI, R_TAUN, R_G, R_DELTA, R_WOB, R_TORQUE, R_MODE = range(11)
NR = 11

NSTATE = 6
MAX_SWITCHES_PER_STEP = 64


def parameter_vector(params, model=FULL, table_x0=0.0, table_dx=1.0, cutoff=np.inf):
    """The kernel's parameters for a :class:`~drillsim.params.Params`, as a tuple.

    A tuple of floats is passed to compiled functions by value; an array would
    cost a reference-count update at every call of the hot loop.
    """
    p = np.zeros(NP)
    p[P_N] = params.n
    p[P_PSI] = params.psi
    p[P_BETA] = params.beta
    p[P_LAM] = params.lam
    p[P_W0] = params.W0
    p[P_OMEGA0] = params.omega0
    p[P_V0] = params.v0
    p[P_KAPPA] = params.v0 / params.omega0
    p[P_DTHETA] = 2.0 * math.pi / params.n
    p[P_D0] = params.W0 - params.lam
    p[P_TAU_N0] = params.tau_n0
    p[P_MODEL] = model
    p[P_TX0] = table_x0
    p[P_TDX] = table_dx
    p[P_WC] = cutoff
    return tuple(float(v) for v in p)


def event_tol(dt):
    """Time tolerance to which events are located: ``dt**5``.

    Below the local error ``O(dt^5)`` of an RK4 step, so event location never
    limits the global order 4.  The bracket is floored at 4e-16 of the step.
    """
    return dt ** 5


@njit_inline
def table(tab, p, x):
    """Value and slope at ``x`` of the uniform cubic-Hermite table ``tab`` (clamped)."""
    m = tab.shape[0]
    dx = p[P_TDX]
    r = (x - p[P_TX0]) / dx
    if r <= 0.0:
        return tab[0, 0], tab[0, 1]
    if r >= m - 1:
        return tab[m - 1, 0], tab[m - 1, 1]
    j = int(r)
    s = r - j
    return (hb.hermite(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s),
            hb.hermite_slope(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s))


@njit_inline
def law(tab, p, omega):
    """Reduced model: the averaged friction ``<g>(omega)``, zero at and above the cutoff."""
    if omega >= p[P_WC]:
        return 0.0
    return table(tab, p, omega)[0]


@njit_inline
def theta_of(p, t, y):
    return p[P_OMEGA0] * t + y[2]


@njit_inline
def delay_key(p, tab, t, phi):
    """Key of the delayed point in the history: an angle, or a time for ``DELAY``."""
    if p[P_MODEL] == DELAY:
        return t - table(tab, p, t)[0]
    return p[P_OMEGA0] * t + phi - p[P_DTHETA]


@njit
def switch_key(p, t, y):
    """Key under which a switch at ``(t, y)`` is remembered (see :func:`delay_key`)."""
    if p[P_MODEL] == DELAY:
        return t
    return theta_of(p, t, y)


@njit
def delayed(H, hidx, p, tab, t, y):
    """``(n Delta, s)``: depth-of-cut excess and the delayed time; ``s = nan`` if out of history."""
    return _delayed(H, hidx, p, tab, t, y[0], y[2])


@njit_inline
def _delayed(H, hidx, p, tab, t, u, phi):
    """:func:`delayed` on the scalars ``u, phi``, inlined into the Runge-Kutta stages."""
    model = p[P_MODEL]
    if model == REDUCED:
        return 0.0, t
    cap = H.shape[0]
    if model == DELAY:
        h = table(tab, p, t)[0]
        a = t - h
        r0 = hb.locate(H, hidx, hb.T, a)
        if r0 < 0:
            return 0.0, np.nan
        r1 = (r0 + 1) % cap
        dtk = H[r1, hb.T] - H[r0, hb.T]
        s = (a - H[r0, hb.T]) / dtk if dtk > 0.0 else 1.0
        u_d = hb.hermite(H[r0, hb.U], H[r1, hb.U], H[r0, hb.DU], H[r1, hb.DU], dtk, s)
        return p[P_N] * (p[P_V0] * (h - p[P_TAU_N0]) + u - u_d), a
    a = p[P_OMEGA0] * t + phi - p[P_DTHETA]
    r0 = hb.locate(H, hidx, hb.THETA, a)
    if r0 < 0:
        return 0.0, np.nan
    r1 = (r0 + 1) % cap
    s = hb.invert_theta(H, r0, p[P_OMEGA0], a)
    dtk = H[r1, hb.T] - H[r0, hb.T]
    u_d = hb.hermite(H[r0, hb.U], H[r1, hb.U], H[r0, hb.DU], H[r1, hb.DU], dtk, s)
    phi_d = hb.hermite(H[r0, hb.PHI], H[r1, hb.PHI], H[r0, hb.DPHI], H[r1, hb.DPHI], dtk, s)
    nD = p[P_N] * ((u - u_d) - p[P_KAPPA] * (phi - phi_d))
    return nD, H[r0, hb.T] + s * dtk


@njit_inline
def friction_g(mode, nD, lam):
    """``g = 1 - c``: the lost share of the wearflat contact force (2.13), (2.16)."""
    if mode == SLIP_DOWN:
        return 0.0
    if mode == SLIP_UP:
        return 1.0
    if lam > 0.0:
        g = nD / lam
        if g < 0.0:
            return 0.0
        if g > 1.0:
            return 1.0
        return g
    return 0.0


@njit_inline
def rhs(mode, p, tab, t, u, du, phi, dphi, nD):
    """Right-hand side in mode ``mode`` at ``(t; u, u', phi, phi')`` given ``n Delta``.

    Returns the derivatives of ``(u, u', phi, phi', Q2, Qg)`` as a tuple (scalars
    only: nothing to reference-count in the hot loop).
    """
    model = p[P_MODEL]
    lam = p[P_LAM]
    if model == REDUCED:
        # (5.3)/(5.7): phi'' + phi = -(1 - beta) lam <g>(omega0 + phi')
        gbar = law(tab, p, p[P_OMEGA0] + dphi)
        return (0.0, 0.0, dphi, -phi - (1.0 - p[P_BETA]) * lam * gbar, dphi * dphi, gbar)
    g = friction_g(mode, nD, lam)
    if mode == AXIAL_STICK:
        d0 = -p[P_V0]
        d1 = 0.0
    else:
        d0 = du
        d1 = p[P_PSI] * (lam * g - nD)
    if model == FULL:
        return (d0, d1, dphi, -phi - nD + p[P_BETA] * lam * g, dphi * dphi, g)
    if model == ROTATION:
        speed, accel = table(tab, p, t)
        w = speed - p[P_OMEGA0]
        return (d0, d1, w, accel, w * w, g)
    return (d0, d1, 0.0, 0.0, 0.0, g)


@njit
def rk4(H, hidx, p, tab, mode, t, y, nD0, h, yout):
    """One classical RK4 step of length ``h`` from ``(t, y)`` into ``yout``.

    ``nD0`` is ``n Delta`` at ``(t, y)`` (kept from the previous step).  Every
    later stage, and the end of the step, looks the delayed state up in the
    history.  Returns ``(ok, n Delta at the end)``; ``ok`` is False when a
    delayed point left the history.
    """
    half = 0.5 * h
    u, du, phi, dphi = y[0], y[1], y[2], y[3]
    a0, a1, a2, a3, a4, a5 = rhs(mode, p, tab, t, u, du, phi, dphi, nD0)
    su, sdu, sphi, sdphi = u + half * a0, du + half * a1, phi + half * a2, dphi + half * a3
    nD, s = _delayed(H, hidx, p, tab, t + half, su, sphi)
    if s != s:
        return False, 0.0
    b0, b1, b2, b3, b4, b5 = rhs(mode, p, tab, t + half, su, sdu, sphi, sdphi, nD)
    su, sdu, sphi, sdphi = u + half * b0, du + half * b1, phi + half * b2, dphi + half * b3
    nD, s = _delayed(H, hidx, p, tab, t + half, su, sphi)
    if s != s:
        return False, 0.0
    c0, c1, c2, c3, c4, c5 = rhs(mode, p, tab, t + half, su, sdu, sphi, sdphi, nD)
    su, sdu, sphi, sdphi = u + h * c0, du + h * c1, phi + h * c2, dphi + h * c3
    nD, s = _delayed(H, hidx, p, tab, t + h, su, sphi)
    if s != s:
        return False, 0.0
    d0, d1, d2, d3, d4, d5 = rhs(mode, p, tab, t + h, su, sdu, sphi, sdphi, nD)
    yout[0] = u + h * (a0 + 2.0 * b0 + 2.0 * c0 + d0) / 6.0
    yout[1] = du + h * (a1 + 2.0 * b1 + 2.0 * c1 + d1) / 6.0
    yout[2] = phi + h * (a2 + 2.0 * b2 + 2.0 * c2 + d2) / 6.0
    yout[3] = dphi + h * (a3 + 2.0 * b3 + 2.0 * c3 + d3) / 6.0
    yout[4] = y[4] + h * (a4 + 2.0 * b4 + 2.0 * c4 + d4) / 6.0
    yout[5] = y[5] + h * (a5 + 2.0 * b5 + 2.0 * c5 + d5) / 6.0
    nD, s = _delayed(H, hidx, p, tab, t + h, yout[0], yout[2])
    if s != s:
        return False, 0.0
    return True, nD


# Event slots: 0 axial surface (reduced model: the law's cutoff), 1 axial-stick upper
# bound, 2 Theta' = 0, 3 bounce, 4 delayed breakpoint, 5 angle stop.  Each function is
# positive inside the mode.
NSLOT = 6


@njit
def event_values(mode, p, tab, t, du, phi, dphi, nD, bp_key, theta_stop, side):
    """Event functions of ``mode`` at ``(t; u', phi, phi')``, one per slot (``+inf``: inactive).

    ``side`` is +1 (-1) when the reduced model's speed started the step below
    (above) the law's cutoff.
    """
    inf = np.inf
    e0 = e1 = e2 = e3 = e4 = e5 = inf
    model = p[P_MODEL]
    if model == REDUCED:
        if mode != TORSIONAL_STICK:
            e0 = side * (p[P_WC] - (p[P_OMEGA0] + dphi))
            e2 = dphi + p[P_OMEGA0]
    else:
        if mode == SLIP_DOWN:
            e0 = du + p[P_V0]
        elif mode == SLIP_UP:
            e0 = -(du + p[P_V0])
        elif mode == AXIAL_STICK:
            e0 = nD
            e1 = p[P_LAM] - nD
        if mode != TORSIONAL_STICK:
            if model == FULL:
                e2 = dphi + p[P_OMEGA0]
            if mode != AXIAL_STICK:
                e3 = p[P_D0] + nD
        if bp_key == bp_key:
            e4 = bp_key - delay_key(p, tab, t, phi)
    if theta_stop < inf:
        e5 = theta_stop - (p[P_OMEGA0] * t + phi)
    return (e0, e1, e2, e3, e4, e5)


@njit
def axial_mode_at_rest(nD, lam):
    """Mode of a bit with ``X' = 0``: stick if ``0 <= W0 - delta <= lam`` (2.15), else slip."""
    if nD < 0.0:
        return SLIP_DOWN       # W0 - delta > lam: the bit moves down, contact kept
    if nD > lam:
        return SLIP_UP         # W0 - delta < 0: the bit lifts, contact lost
    return AXIAL_STICK


@njit
def locate_event(H, hidx, p, tab, mode, t, y, nD0, h, slot, lo, e0, e1, theta_tol, bp_key,
                 theta_stop, side, ytry, yhi, iss):
    """Illinois iteration for the crossing of event ``slot`` in ``[lo, 1]`` of a step.

    ``e0 > 0`` is the event function at the fraction ``lo``, ``e1 <= 0`` at 1.
    Returns ``(ok, theta_hi, nD_hi)`` where ``theta_hi`` is the fraction of the
    step just past the crossing (``e <= 0``); ``yhi`` receives the state there.
    """
    hi = 1.0
    elo = e0
    ehi = e1
    sgn = 0
    nD_hi = 0.0
    have_hi = False
    for _ in range(100):
        if hi - lo <= theta_tol and have_hi:
            break
        if elo - ehi > 0.0:
            th = lo + (hi - lo) * elo / (elo - ehi)
        else:
            th = 0.5 * (lo + hi)
        if not (lo < th < hi):
            th = 0.5 * (lo + hi)
        if hi - lo <= theta_tol:
            th = hi   # bracket is tight: evaluate the far end itself
        ok, nDt = rk4(H, hidx, p, tab, mode, t, y, nD0, th * h, ytry)
        iss[I_RHS] += 4
        if not ok:
            return False, 0.0, 0.0
        iss[I_LOCATE_ITERS] += 1
        et = event_values(mode, p, tab, t + th * h, ytry[1], ytry[2], ytry[3], nDt, bp_key,
                          theta_stop, side)[slot]
        if et > 0.0:
            lo = th
            elo = et
            if sgn == -1:
                ehi *= 0.5
            sgn = -1
        else:
            hi = th
            ehi = et
            nD_hi = nDt
            for i in range(NSTATE):
                yhi[i] = ytry[i]
            have_hi = True
            if et == 0.0:
                break      # exactly on the surface
            if sgn == 1:
                elo *= 0.5
            sgn = 1
    return True, hi, nD_hi


@njit
def record(rec, iss, p, tab, t, y, mode, nD, s):
    """Append one output row (grown by doubling when full); returns the array."""
    n = iss[I_NREC]
    if n == rec.shape[0]:
        bigger = np.empty((2 * rec.shape[0] + 16, NR))
        bigger[:n] = rec[:n]
        rec = bigger
    lam = p[P_LAM]
    rec[n, R_T] = t
    rec[n, R_U] = y[0]
    rec[n, R_DU] = y[1]
    rec[n, R_PHI] = y[2]
    rec[n, R_DPHI] = y[3]
    rec[n, R_MODE] = mode
    model = p[P_MODEL]
    if model == REDUCED:
        # averaged quantities: <delta> = W0 - lam (1 - <g>) from <u''> = 0 (5.2)
        omega = p[P_OMEGA0] + y[3]
        gbar = law(tab, p, omega if mode != TORSIONAL_STICK else 0.0)
        rec[n, R_TAUN] = p[P_DTHETA] / omega if omega > 0.0 else np.inf
        rec[n, R_G] = gbar
        rec[n, R_DELTA] = p[P_W0] - lam * (1.0 - gbar)
        rec[n, R_WOB] = p[P_W0]
        rec[n, R_TORQUE] = p[P_W0] - (1.0 - p[P_BETA]) * lam * (1.0 - gbar)
    else:
        g = friction_g(mode, nD, lam)
        delta = p[P_D0] + nD
        rec[n, R_TAUN] = t - s
        rec[n, R_G] = g
        rec[n, R_DELTA] = delta
        rec[n, R_WOB] = delta + lam * (1.0 - g)
        rec[n, R_TORQUE] = delta + p[P_BETA] * lam * (1.0 - g)
    iss[I_NREC] = n + 1
    return rec


@njit
def add_event(ev_t, ev_k, iss, t, kind):
    """Append one event; returns the (possibly grown) arrays."""
    n = iss[I_NEV]
    if n == ev_t.shape[0]:
        bt = np.empty(2 * n + 16)
        bk = np.empty(2 * n + 16, dtype=np.int64)
        bt[:n] = ev_t[:n]
        bk[:n] = ev_k[:n]
        ev_t = bt
        ev_k = bk
    ev_t[n] = t
    ev_k[n] = kind
    iss[I_NEV] = n + 1
    return ev_t, ev_k


@njit
def bp_push(BP, bidx, key):
    """Remember the delay key of a switch (ring buffer, grown when full)."""
    cap = BP.shape[0]
    head = bidx[0]
    count = bidx[1]
    if count > 0 and BP[(head + count - 1) % cap] == key:
        return BP
    if count == cap:
        G = np.empty(2 * cap)
        for i in range(count):
            G[i] = BP[(head + i) % cap]
        BP = G
        cap = 2 * cap
        head = 0
        bidx[0] = 0
    BP[(head + count) % cap] = key
    bidx[1] = count + 1
    return BP


@njit
def bp_next(BP, bidx):
    if bidx[1] == 0:
        return np.nan
    return BP[bidx[0]]


@njit
def bp_pop_passed(BP, bidx, delayed_key):
    cap = BP.shape[0]
    while bidx[1] > 0 and BP[bidx[0]] <= delayed_key:
        bidx[0] = (bidx[0] + 1) % cap
        bidx[1] -= 1


@njit
def torsional_stick_exit(p, tab, t, y, nD):
    """Time at which a torsional stick entered at ``(t, y)`` ends (2.17)-(2.18).

    Theta and X are frozen, so the reaction is frozen too and phi falls at the
    rate omega0: the stick ends when ``phi`` drops below the frozen reaction
    term, at ``t + (phi - reaction)/omega0`` (never before ``t``).
    """
    lam = p[P_LAM]
    if p[P_MODEL] == REDUCED:
        reaction = -(1.0 - p[P_BETA]) * lam * law(tab, p, 0.0)
    else:
        reaction = -nD + p[P_BETA] * lam * friction_g(AXIAL_STICK, nD, lam)
    wait = (y[2] - reaction) / p[P_OMEGA0]
    return t + (wait if wait > 0.0 else 0.0)


@njit
def run(p, tab, y, fs, iss, H, hidx, BP, bidx, rec, ev_t, ev_k):
    """Integrate from ``(fs[F_T], y)`` in mode ``iss[I_MODE]`` until the end or a stop.

    All state lives in the arrays passed in (``y``, ``fs``, ``iss``, the history
    ``H, hidx``, the breakpoint buffer ``BP, bidx``) so a run can be continued by
    calling again.  Returns the arrays that may have been reallocated:
    ``(H, BP, rec, ev_t, ev_k)``.
    """
    y1 = np.empty(NSTATE)
    ytry = np.empty(NSTATE)
    yhi = np.empty(NSTATE)

    model = p[P_MODEL]
    reduced = model == REDUCED
    trim_col = hb.T if model == DELAY else hb.THETA
    t = fs[F_T]
    dt = fs[F_DT]
    grid0 = fs[F_GRID0]
    t_end = fs[F_TEND]
    theta_stop = fs[F_THETA_STOP]
    mode = iss[I_MODE]
    k = iss[I_K]
    record_every = iss[I_RECORD_EVERY]
    stop_mask = iss[I_STOP_MASK]
    omega0 = p[P_OMEGA0]
    v0 = p[P_V0]
    lam = p[P_LAM]
    tol_t = dt ** 5

    nD, s = delayed(H, hidx, p, tab, t, y)
    if s != s:
        iss[I_STATUS] = FAIL_HISTORY
        return H, BP, rec, ev_t, ev_k
    if mode == TORSIONAL_STICK:
        nD = fs[F_ND_FROZEN]
    if iss[I_NREC] == 0 or rec[iss[I_NREC] - 1, R_T] != t:
        rec = record(rec, iss, p, tab, t, y, mode, nD, s)
    status = RUNNING
    # reduced model: +1 below the law's cutoff, -1 above; flipped by each crossing (a
    # crossing lands on the cutoff itself, where the speed alone cannot tell the side)
    side = 1.0 if omega0 + y[3] < p[P_WC] else -1.0

    while status == RUNNING:
        t_target = grid0 + (k + 1) * dt
        on_grid = True
        if t_target > t_end - 1e-9 * dt:
            on_grid = t_target <= t_end
            t_target = t_end
        switches = 0
        while True:
            h = t_target - t
            if mode == TORSIONAL_STICK:
                # (2.17)-(2.18) solved exactly: X and Theta frozen, phi falls at omega0
                t_exit = fs[F_TEXIT]
                t_to = t_exit if t_exit < t_target else t_target
                dts = t_to - t
                if not reduced:
                    y[0] -= v0 * dts
                    y[5] += friction_g(AXIAL_STICK, nD, lam) * dts
                else:
                    y[5] += law(tab, p, 0.0) * dts
                y[2] -= omega0 * dts
                y[4] += omega0 * omega0 * dts
                fs[F_T_TORSIONAL_STICK] += dts
                t = t_to
                if t_exit > t_target:
                    break
                # the torque overcomes the reaction: turn again from rest
                mode = SLIP_DOWN if reduced else axial_mode_at_rest(nD, lam)
                fs[F_TEXIT] = np.inf
                if not reduced:
                    H = hb.push(H, hidx, t, theta_of(p, t, y), y[0], y[1], y[2], y[3])
                ev_t, ev_k = add_event(ev_t, ev_k, iss, t, EV_TORSIONAL_SLIP)
                iss[I_SWITCHES] += 1
                if (stop_mask >> EV_TORSIONAL_SLIP) & 1:
                    status = STOPPED
                    break
                if t < t_target:
                    continue
                break

            bp_key = bp_next(BP, bidx)
            ev0 = event_values(mode, p, tab, t, y[1], y[2], y[3], nD, bp_key, theta_stop,
                               side)
            ok, nD1 = rk4(H, hidx, p, tab, mode, t, y, nD, h, y1)
            iss[I_RHS] += 4
            if not ok:
                status = FAIL_HISTORY
                break
            ev1 = event_values(mode, p, tab, t + h, y1[1], y1[2], y1[3], nD1, bp_key,
                               theta_stop, side)
            # which slots changed sign (from inside, e > 0, to e <= 0)?
            slot = -1
            th_best = 2.0
            nD_best = 0.0
            for i in range(NSLOT):
                if ev1[i] <= 0.0 and (ev0[i] > 0.0 or ev1[i] < ev0[i]):
                    lo = 0.0
                    elo = ev0[i]
                    if elo <= 0.0:
                        # on the surface at the step start (just after a switch): the
                        # function may first move inside and cross later in the step;
                        # look for an inside point at fractions 1/2, 1/4, ...
                        trial = 0.5
                        for _ in range(40):
                            ok, nDt = rk4(H, hidx, p, tab, mode, t, y, nD, trial * h, ytry)
                            iss[I_RHS] += 4
                            if not ok:
                                break
                            et = event_values(mode, p, tab, t + trial * h, ytry[1], ytry[2],
                                              ytry[3], nDt, bp_key, theta_stop, side)[i]
                            if et > 0.0:
                                lo = trial
                                elo = et
                                break
                            trial *= 0.5
                        if not ok:
                            status = FAIL_HISTORY
                            break
                    if elo <= 0.0:
                        # it leaves at once: the switch is at the step start
                        th = 0.0
                        nDi = nD
                        for j in range(NSTATE):
                            yhi[j] = y[j]
                    else:
                        theta_tol = tol_t / h
                        if theta_tol < 4e-16:
                            theta_tol = 4e-16
                        ok, th, nDi = locate_event(H, hidx, p, tab, mode, t, y, nD, h, i, lo,
                                                   elo, ev1[i], theta_tol, bp_key,
                                                   theta_stop, side, ytry, yhi, iss)
                        if not ok:
                            status = FAIL_HISTORY
                            break
                    if th < th_best:
                        th_best = th
                        slot = i
                        nD_best = nDi
                        for j in range(NSTATE):
                            y1[j] = yhi[j]
            if status != RUNNING:
                break
            if slot < 0:
                # plain step to the grid point
                if mode == AXIAL_STICK:
                    fs[F_T_AXIAL_STICK] += h
                for j in range(NSTATE):
                    y[j] = y1[j]
                t = t_target
                nD = nD1
                iss[I_STEPS] += 1
                if not reduced:
                    H = hb.push(H, hidx, t, theta_of(p, t, y), y[0], y[1], y[2], y[3])
                    hb.trim(H, hidx, trim_col, delay_key(p, tab, t, y[2]))
                if not (y[1] == y[1] and y[3] == y[3] and abs(y[0]) < 1e300
                        and abs(y[2]) < 1e300):
                    status = FAIL_NONFINITE
                break

            # -- a switch inside the step: advance to it --------------------
            iss[I_STEPS] += 1
            switches += 1
            if th_best >= 1.0:
                t_ev = t_target
            else:
                t_ev = t + th_best * h
            if mode == AXIAL_STICK:
                fs[F_T_AXIAL_STICK] += t_ev - t
            for j in range(NSTATE):
                y[j] = y1[j]
            nD = nD_best
            t = t_ev
            theta = theta_of(p, t, y)
            if not reduced:
                H = hb.push(H, hidx, t, theta, y[0], y[1], y[2], y[3])
            kind = 0
            if slot == 4:
                iss[I_BREAKPOINTS] += 1
                bp_pop_passed(BP, bidx, delay_key(p, tab, t, y[2]))
                kind = EV_BREAKPOINT
            elif slot == 5:
                kind = EV_ANGLE_STOP
                status = FINISHED
            elif slot == 3:
                kind = EV_BOUNCE
                fs[F_TBOUNCE] = t
                status = BOUNCED
            elif slot == 2:
                kind = EV_TORSIONAL_STICK
                mode = TORSIONAL_STICK
                y[3] = -omega0
                if not reduced:
                    y[1] = -v0
                    H = hb.push(H, hidx, t, theta, y[0], y[1], y[2], y[3])
                fs[F_TEXIT] = torsional_stick_exit(p, tab, t, y, nD)
                fs[F_ND_FROZEN] = nD
            elif reduced:
                kind = EV_CUTOFF     # slot 0 of the reduced model: no mode change
                side = -side
            else:
                if mode == AXIAL_STICK:
                    # (2.15) violated: below the lower bound the bit moves down, above
                    # the upper one it lifts off
                    new = SLIP_DOWN if slot == 0 else SLIP_UP
                else:
                    # X' reached 0 from either side: stick, or cross (Filippov)
                    new = axial_mode_at_rest(nD, lam)
                    if new == mode or new == AXIAL_STICK:
                        y[1] = -v0   # project onto the surface X' = 0
                if new == AXIAL_STICK:
                    kind = EV_AXIAL_STICK
                elif new == SLIP_DOWN:
                    kind = EV_SLIP_DOWN
                else:
                    kind = EV_SLIP_UP
                mode = new
            if kind != EV_BREAKPOINT and kind != EV_CUTOFF:
                iss[I_SWITCHES] += 1
                if not reduced:
                    BP = bp_push(BP, bidx, switch_key(p, t, y))
                if kind != EV_ANGLE_STOP:
                    ev_t, ev_k = add_event(ev_t, ev_k, iss, t, kind)
                if (stop_mask >> kind) & 1 and status == RUNNING:
                    status = STOPPED
            if status != RUNNING:
                break
            if switches > MAX_SWITCHES_PER_STEP:
                status = FAIL_ZENO
                break
            if t >= t_target:
                break

        if status != RUNNING:
            iss[I_MODE] = mode
            if t != rec[iss[I_NREC] - 1, R_T]:
                nDr, sr = delayed(H, hidx, p, tab, t, y)
                rec = record(rec, iss, p, tab, t, y, mode, nDr, sr)
            break
        if on_grid:
            k += 1   # a grid step done (a last partial step to t_end is not one)
            iss[I_K] = k
        if t >= t_end:
            status = FINISHED
        if status != RUNNING or (record_every > 0 and k % record_every == 0):
            nDr, sr = delayed(H, hidx, p, tab, t, y)
            if mode == TORSIONAL_STICK:
                nDr = nD
            rec = record(rec, iss, p, tab, t, y, mode, nDr, sr)

    fs[F_T] = t
    iss[I_MODE] = mode
    iss[I_STATUS] = status
    return H, BP, rec, ev_t, ev_k
