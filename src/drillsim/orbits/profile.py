"""The bottom-hole profile over one blade spacing: the full model's state on the section.

The full model (2.10)-(2.12) remembers its past only through the profile the previous
blade left, ``X`` against ``Theta`` over the last blade spacing ``2 pi / n`` (the delayed
point of (2.12) is where the angle was ``Theta - 2 pi / n``; ``docs/model.md``).  At the
exit of a torsional stick (2.17)-(2.18) the bit is at rest, ``X' = Theta' = 0``, and the
twist is the reaction of the frozen depth of cut, so the profile *is* the state there.
Positions are relative to the bit: ``theta = Theta - Theta(exit) <= 0`` and
``x = X - X(exit)``; they repeat from cycle to cycle while ``u`` drifts (the mean rate of
penetration is not ``v0``).  They are physical quantities, independent of ``omega0`` and
``v0``, so a profile can be carried from one parameter value to another.

Two forms:

* a :class:`Trace` is the profile as a run wrote it: the integrator's own Hermite anchors
  ``(tau, theta, x, x', theta')`` (both ``x`` and ``theta`` cubic Hermite in time, as
  :mod:`drillsim.history` interpolates), with the anchors written off the time grid --
  the mode switches and the switches seen through the delay, where derivatives of the
  profile jump -- marked as *kinks*;
* a :class:`Profile` is the profile as Newton's method varies it: the kinks' angles,
  and ``x`` and the axial speed ``X'`` at nodes -- the kinks, and between two kinks nodes
  at fixed fractions of the interval, so that when a kink moves the nodes beside it
  move with it and the profile stays a smooth function of the unknowns (its Jacobian
  exists and the Floquet multipliers are its eigenvalues).  Each node keeps the time
  and the angular speed of the trace it was read from, so a profile is a curve of the
  integrator's own kind, and read on a trace's own anchors it is that trace exactly.

Only the curve matters to the dynamics (the delayed point is found by angle); the
times of the past are kept so that the history given to the integrator is a faithful
past.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import contact
from .. import history as hb
from .._jit import njit
from ..params import Params

if TYPE_CHECKING:
    from collections.abc import Callable
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["Trace", "Profile", "StructureChange", "trace_from_run", "section_history",
           "WINDOW_MARGIN"]

_INVERT_STEPS = 60

#: The profile starts this share of a blade spacing before ``-2 pi / n``: the first
#: lookup asks for ``-2 pi / n`` exactly, and rounding must not put it outside.
WINDOW_MARGIN = 1e-3

#: Two kinks closer than this share of the median anchor spacing are one kink.
KINK_MERGE = 1e-3


class StructureChange(ValueError):
    """A trace has a different number of kinks from the profile it is read onto."""


def _read_curve(tau, theta, x, dx, dtheta, angles):
    """Time, ``x``, ``X'`` and ``Theta'`` where the angle equals each of ``angles``.

    The curve is given by Hermite anchors in time (``x`` with rates ``dx``, ``theta``
    with rates ``dtheta``), as :mod:`drillsim.history` interpolates.  The anchor interval
    holding each angle is inverted for its time (safeguarded Newton on the Hermite cubic
    of ``theta``, compiled: the orbit tools read profiles thousands of times) and the
    other values are the Hermite values there.  An angle before the first anchor is read
    on the first interval's cubic continued (the profile starts a little before the
    oldest point the integrator asks for).
    """
    arrays = [np.ascontiguousarray(a, dtype=float) for a in (tau, theta, x, dx, dtheta)]
    angles = np.atleast_1d(np.asarray(angles, dtype=float))
    out = np.empty((4, angles.size))
    _read_curve_at(*arrays, angles, out)
    return out[0], out[1], out[2], out[3]


@njit
def _read_curve_at(tau, theta, x, dx, dtheta, angles, out):
    """:func:`_read_curve` into the rows of ``out``: time, ``x``, ``X'``, ``Theta'``."""
    n = angles.size
    last = theta.size - 2
    for k in range(n):
        a = angles[k]
        i = min(max(np.searchsorted(theta, a, side="right") - 1, 0), last)
        h = tau[i + 1] - tau[i]
        hr = h if h > 0.0 else 1.0      # the rates of a zero-length interval: per unit
        th0, th1, m0, m1 = theta[i], theta[i + 1], dtheta[i], dtheta[i + 1]
        target = a - th0
        span = th1 - th0
        lo = -1.0 if a < theta[0] else 0.0
        hi = 1.0
        s = target / span if span > 0.0 else 1.0
        s = min(max(s, lo), hi)
        for _ in range(_INVERT_STEPS):
            f = hb.hermite(0.0, span, m0, m1, h, s) - target
            if f < 0.0:
                lo = s
            else:
                hi = s
            df = h * hb.hermite_slope(0.0, span, m0, m1, hr, s)
            new = s - f / df if df > 0.0 else 0.5 * (lo + hi)
            if new < lo or new > hi:
                new = 0.5 * (lo + hi)
            moved = abs(new - s)
            s = new
            if moved <= 1e-15:
                break
        if not span > 0.0:
            s = 1.0
        out[0, k] = tau[i] + s * h
        out[1, k] = hb.hermite(x[i], x[i + 1], dx[i], dx[i + 1], h, s)
        out[2, k] = hb.hermite_slope(x[i], x[i + 1], dx[i], dx[i + 1], hr, s)
        out[3, k] = max(hb.hermite_slope(th0, th1, m0, m1, hr, s), 0.0)


def _node_angles(bounds, fractions):
    """The nodes' angles (:meth:`Profile.angles`) from the pieces' ends and fractions."""
    parts = []
    for i, f in enumerate(fractions):
        a, b = bounds[i], bounds[i + 1]
        parts += [[a], a + f * (b - a)]
    parts.append([bounds[-1]])
    return np.concatenate(parts)


@dataclasses.dataclass(frozen=True)
class Trace:
    """The profile behind the bit as a run wrote it, at a torsional stick exit.

    Attributes
    ----------
    tau, theta, x, dx, dtheta : ndarray, shape (m,)
        The integrator's Hermite anchors of the slip before the stick: time relative to
        the exit, angle ``Theta - Theta(exit)``, axial position ``X - X(exit)``, axial
        speed ``X'``, angular speed ``Theta'``.  ``theta`` increases to 0, the stick
        entry (there ``x = 0``, ``dtheta = 0`` and ``dx`` is the axial speed just before
        (2.18) set it to 0).
    kinks : ndarray of bool, shape (m,)
        Anchors written off the integrator's time grid (mode switches, and switches
        seen through the delay), the stick entry excepted.
    stick_time : float
        Duration of the stick that ends at the exit.
    n : int
        Number of blades.
    dt : float
        The integrator's step.
    top : ndarray
        Under a top drive (``docs/control.md``), its speed deviation ``chi'`` and the
        controller's integral ``z`` at the exit, two numbers (its angle is fixed there:
        the string's torque just overcomes the reaction); empty for the paper's stiff
        drive.
    string : ndarray
        On a resolved string (``docs/string.md``), its kept modes' coordinates then their
        rates at the exit (``2 m`` numbers, the run's
        :attr:`~drillsim.result.SimulationResult.final_string_state`); empty for the
        paper's lumped string.
    """

    tau: np.ndarray
    theta: np.ndarray
    x: np.ndarray
    dx: np.ndarray
    dtheta: np.ndarray
    kinks: np.ndarray
    stick_time: float
    n: int
    dt: float
    top: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))
    string: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))

    def valid(self) -> bool:
        """A trace is always a valid state (its anchors are the integrator's)."""
        return True

    def evaluate(self, angles: ArrayLike) -> tuple:
        """``(tau, x, X', Theta')`` where the angle equals each of ``angles``.

        The anchor interval holding each angle is inverted for its time (safeguarded
        Newton on the Hermite cubic of ``theta``); an angle before the first anchor is read
        on the first interval's cubic continued.
        """
        return _read_curve(self.tau, self.theta, self.x, self.dx, self.dtheta, angles)

    def depth_of_cut(self) -> float:
        """The bit's depth of cut at the exit (2.19): ``delta = n (X - X(Theta - 2 pi / n))``."""
        return -self.n * float(self.evaluate([-2.0 * math.pi / self.n])[1][0])

    def history(self, params: Params, exit_angle: Callable[[float], float] | None = None
                ) -> tuple:
        """``state0`` and ``history`` that start :func:`drillsim.simulate` at the exit with this
        past (``exit_angle``: as in :func:`section_history`)."""
        return section_history(params, self.depth_of_cut(), self.tau, self.theta, self.x,
                               self.dx, self.dtheta, self.kinks, exit_angle)


def trace_from_run(result: SimulationResult, stick_entry: float) -> Trace:
    """The :class:`Trace` at the end of ``result``, a run stopped at a torsional stick exit.

    Parameters
    ----------
    result : SimulationResult
        A run whose last event is ``torsional_slip`` (the bit has just started again),
        on a clock whose time grid is ``k dt`` (a run from ``tau = 0`` and its
        continuations).
    stick_entry : float
        Time (same clock) at which the bit stuck before that exit.

    Raises
    ------
    ValueError
        When the slip before the stick turned the bit by less than one blade spacing (the
        profile would hold an earlier stick).
    """
    rows = result.history_anchors()
    params = result.params
    t_final = result.t_final
    t_entry = stick_entry - t_final
    slip = rows[:, 0] < t_entry
    # the stick entry is the first anchor at its time: the speed before (2.18) set it to 0
    entry = int(np.argmax(rows[:, 0] >= t_entry))
    rows = np.vstack([rows[slip], rows[entry]])
    omega0, v0 = params.omega0, params.v0
    theta = omega0 * rows[:, 0] + rows[:, 3] - result.final_state[2]
    x = v0 * rows[:, 0] + rows[:, 1] - result.final_state[0]
    theta[-1] = 0.0
    x[-1] = 0.0
    if np.any(np.diff(theta) <= 0.0):
        raise ValueError("the slip before this stick turned the bit by less than one blade "
                         "spacing 2 pi / n: the profile behind the bit holds an earlier stick, "
                         "which this section does not describe")
    dx = v0 + rows[:, 2]
    dtheta = np.maximum(omega0 + rows[:, 4], 0.0)
    dtheta[-1] = 0.0
    clock = rows[:, 0] + t_final
    kinks = clock != np.round(clock / result.dt) * result.dt
    kinks[-1] = False
    top = result.final_top_state
    modes = result.final_string_state
    return Trace(tau=rows[:, 0], theta=np.minimum(theta, 0.0), x=x, dx=dx, dtheta=dtheta,
                 kinks=kinks, stick_time=-t_entry, n=params.n, dt=result.dt,
                 top=np.zeros(0) if top is None else np.array(top[1:]),
                 string=np.zeros(0) if modes is None else np.array(modes))


@dataclasses.dataclass(frozen=True)
class Profile:
    """The profile as Newton's method varies it: values and rates at nodes.

    The nodes are the kinks, whose angles are unknowns, and between two kinks nodes at
    fixed fractions of the interval.  Each node also carries a fixed time and angular
    speed (those of the trace it was read from), so that the profile is a curve of the
    same kind as the integrator's past -- ``x`` and ``theta`` cubic Hermite in time --
    and the profile read from a trace on the trace's own anchors *is* that trace.  The
    axial speed ``X'`` at a node is an unknown; near the stick entry it need not vanish
    (the profile ``X(Theta)`` then ends with a vertical tangent, which this form holds).

    Attributes
    ----------
    bounds : ndarray, shape (k + 2,)
        Ends of the pieces in angle: the start of the window ``-(1 + WINDOW_MARGIN) 2 pi
        / n``, the ``k`` kinks, and 0 (the stick entry).
    fractions : tuple of ndarray
        For each piece, the fractions in (0, 1) of its length where it has interior
        nodes.
    x, rate : ndarray, shape (nodes,)
        ``X - X(exit)`` and the axial speed ``X'`` at the nodes (:meth:`angles`), in order
        (``x`` is 0 at the last node, the stick entry).
    times, speeds : ndarray, shape (nodes,)
        The nodes' fixed times (relative to the exit) and angular speeds ``Theta'``.
    stick_time : float
        Duration of the stick that ends at the exit (it does not change what follows;
        kept so that the history is a faithful past).
    n : int
        Number of blades.
    top : ndarray
        Under a top drive, its ``(chi', z)`` at the exit (:attr:`Trace.top`; empty for the
        stiff drive): unknowns too.
    string : ndarray
        On a resolved string, its kept modes' coordinates and rates at the exit
        (:attr:`Trace.string`; empty for the lumped string): unknowns too.
    """

    bounds: np.ndarray
    fractions: tuple
    x: np.ndarray
    rate: np.ndarray
    times: np.ndarray
    speeds: np.ndarray
    stick_time: float
    n: int
    top: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))
    string: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))

    @property
    def size(self) -> int:
        """Number of nodes."""
        return self.x.size

    @property
    def kink_count(self) -> int:
        return self.bounds.size - 2

    def angles(self) -> np.ndarray:
        """The nodes' angles: each piece's start, its interior nodes, and finally 0."""
        return _node_angles(self.bounds, self.fractions)

    def depth_of_cut(self, angles: np.ndarray | None = None) -> float:
        """The bit's depth of cut at the exit (2.19): ``delta = n (X - X(Theta - 2 pi / n))``
        (``angles``: the nodes' :meth:`angles`, when known)."""
        at = _read_curve(self.times, self.angles() if angles is None else angles, self.x,
                         self.rate, self.speeds, [-2.0 * math.pi / self.n])
        return -self.n * float(at[1][0])

    # -- the unknowns of Newton's method ------------------------------------------
    def unknowns(self) -> np.ndarray:
        """The kinks' angles, ``x`` at every node but the last (the bit), every ``X'``, a
        top drive's ``(chi', z)`` and a resolved string's modes and their rates."""
        return np.concatenate([self.bounds[1:-1], self.x[:-1], self.rate, self.top,
                               self.string])

    def with_unknowns(self, z: np.ndarray) -> Profile:
        """The profile with the pieces, fractions, times and speeds of this one and the values ``z``."""
        k, m = self.kink_count, self.size
        bounds = self.bounds.copy()
        bounds[1:-1] = z[:k]
        end = k + 2 * m - 1
        top = end + self.top.size
        return dataclasses.replace(self, bounds=bounds, x=np.append(z[k:k + m - 1], 0.0),
                                   rate=np.asarray(z[k + m - 1:end]),
                                   top=np.asarray(z[end:top]),
                                   string=np.asarray(z[top:top + self.string.size]))

    def valid(self) -> bool:
        """Whether the pieces are in order (a long Newton step can swap a kink past another)."""
        return bool(np.all(np.diff(self.bounds) > 0.0))

    def kink_nodes(self) -> np.ndarray:
        """Which nodes are kinks (the starts of every piece but the first)."""
        marks = np.zeros(self.size, bool)
        starts = np.cumsum([0] + [1 + f.size for f in self.fractions[:-1]])
        marks[starts[1:]] = True
        return marks

    # -- to and from the integrator ---------------------------------------------
    @classmethod
    def read(cls, trace: Trace, like: Profile | None = None) -> Profile:
        """The profile of ``trace``, on the structure of ``like`` or on the trace's own.

        With ``like``, the pieces are bounded by the trace's kinks (as many as ``like``
        has, else :class:`StructureChange`) and hold nodes at ``like``'s fractions, with
        ``like``'s times and speeds; the axial speed is the trace's slope ``dX/dTheta``
        times the node's angular speed (at the stick entry, the trace's axial speed).
        Without, the trace's kinks bound the pieces (two closer than ``KINK_MERGE`` of
        the median anchor spacing count as one) and its other anchors are the interior
        nodes, with their own times and speeds.
        """
        start = -(1.0 + WINDOW_MARGIN) * 2.0 * math.pi / trace.n
        kinks = trace.theta[trace.kinks]
        kinks = kinks[kinks > start]
        if kinks.size:
            spacing = np.median(np.diff(trace.theta))
            kinks = kinks[np.concatenate([[True], np.diff(kinks) > KINK_MERGE * spacing])]
        bounds = np.concatenate([[start], kinks, [0.0]])
        if like is None:
            inner = trace.theta[(trace.theta > start) & (trace.theta < 0.0) & ~trace.kinks]
            fractions = []
            for a, b in zip(bounds[:-1], bounds[1:]):
                f = (inner[(inner > a) & (inner < b)] - a) / (b - a)
                fractions.append(f[(f > 1e-12) & (f < 1.0 - 1e-12)])
            fractions = tuple(fractions)
        else:
            if kinks.size != like.kink_count:
                raise StructureChange(f"the profile has {kinks.size} kinks where "
                                      f"{like.kink_count} were expected")
            fractions = like.fractions
        times, x, dx, dtheta = trace.evaluate(_node_angles(bounds, fractions))
        times[-1], x[-1], dtheta[-1] = trace.tau[-1], 0.0, 0.0
        dx[-1] = trace.dx[-1]
        if like is None:
            speeds, rate = dtheta, dx
        else:
            times, speeds = like.times, like.speeds
            ratio = np.where(dtheta > 0.0, speeds / np.where(dtheta > 0.0, dtheta, 1.0), 1.0)
            rate = dx * ratio
        return cls(bounds=bounds, fractions=fractions, x=x, rate=rate, times=times,
                   speeds=speeds, stick_time=trace.stick_time, n=trace.n, top=np.array(trace.top),
                   string=np.array(trace.string))

    def history(self, params: Params, exit_angle: Callable[[float], float] | None = None
                ) -> tuple:
        """``state0`` and ``history`` that start :func:`drillsim.simulate` at the stick exit.

        The past is the curve through the nodes with their times and speeds, then the
        stick (see :func:`section_history`, also for ``exit_angle``).
        """
        angles = self.angles()
        return section_history(params, self.depth_of_cut(angles), self.times, angles,
                               self.x, self.rate, self.speeds, self.kink_nodes(), exit_angle)


def section_history(params: Params, depth_of_cut: float, tau: np.ndarray, theta: np.ndarray,
                    x: np.ndarray, dx: np.ndarray, dtheta: np.ndarray, kinks: np.ndarray,
                    exit_angle: Callable[[float], float] | None = None) -> tuple:
    """``state0`` and ``history`` of :func:`drillsim.simulate` at a torsional stick exit.

    The bit is at rest (``u' = -v0``, ``phi' = -omega0``), ``u = 0`` (the axial drift is
    a translation the model does not see), and ``phi`` is the reaction of the frozen
    depth of cut, ``phi = -n Delta + beta lam c`` with ``n Delta = delta - (W0 - lam)`` and
    ``c = clip(n Delta / lam, 0, 1)``: the twist at which the torque just overcomes it
    (2.17)-(2.18).  On a resolved string the twist at which the held bit's torque
    vanishes also reads the string's modes: ``exit_angle(n Delta)`` is then the bit's
    ``phi`` at the exit (:func:`drillsim.orbits.exit.exit_angle`).  The past is the slip given by the rows ``(tau, theta, x, X',
    Theta')`` (the last one the stick entry), then the stick until ``tau = 0``: history
    rows ``(tau, u, du, phi, dphi, kink)`` with ``u = x - v0 tau``,
    ``phi = phi(0) + theta - omega0 tau``, and ``kink`` 1 at the rows ``kinks`` marks, so
    that the integrator cuts its steps where the delay brings those switches back (as
    it does for the switches it has seen itself).
    """
    v0, omega0, lam = params.v0, params.omega0, params.lam
    excess = depth_of_cut - (params.W0 - lam)
    phi0 = float(contact.stick_reaction(excess, params) if exit_angle is None
                 else exit_angle(excess))
    m = tau.size
    entry = tau[-1]
    # the slip (rows :m), the stick entry again with the rates the stick sets, and the exit
    history = np.empty((m + 2, 6))
    times = history[:, 0]
    times[:m], times[m], times[m + 1] = tau, entry, 0.0
    history[:m, 1] = x - v0 * tau
    history[m, 1] = 0.0 - v0 * entry
    history[m + 1, 1] = 0.0
    history[:m, 2] = dx - v0
    history[m:, 2] = -v0
    phi = np.empty(m + 2)
    phi[:m] = phi0 + theta - omega0 * tau
    phi[m], phi[m + 1] = phi0 - omega0 * entry, phi0
    history[:, 3] = monotone_angle(times, phi, omega0)
    history[:m, 4] = np.maximum(dtheta - omega0, -omega0)
    history[m:, 4] = -omega0
    history[:m, 5] = kinks
    history[m:, 5] = 0.0
    # the exit row is the state itself (its angle may have moved by an ulp, see below)
    return (0.0, -v0, float(history[-1, 3]), -omega0), history


def monotone_angle(tau, phi, omega0):
    """``phi`` nudged by ulps so that ``omega0 tau + phi`` never decreases.

    Workaround: :func:`drillsim.simulate` checks that the angle of the history anchors
    is non-decreasing by recomputing ``omega0 tau + phi``; along a stick, where the
    angle is constant, that recomputation can drop by an ulp and the check rejects a
    valid history.
    """
    phi = phi.copy()
    for _ in range(64):
        theta = omega0 * tau + phi
        bad = np.flatnonzero(np.diff(theta) < 0.0) + 1
        if bad.size == 0:
            break
        phi[bad] = np.nextafter(phi[bad] + (theta[bad - 1] - theta[bad]), np.inf)
    return phi
