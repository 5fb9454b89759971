"""The axial stick-slip limit cycle of the fast subsystem by shooting (section 4.1).

The fast subsystem (4.3)-(4.5) is a delay equation: its state is the function
``w2`` over the last ``tb_n``.  The return map is taken on the section "the bit
has just stuck" (``w2`` reaches ``-vb0`` from above).  On a stick-slip cycle the
last ``tb_n`` before that instant is the slip phase that just ended, preceded by
the previous phase at rest (``w2 = -vb0``), provided the period is at least the
delay -- which drillsim checks at the solution.  So the section state is the
slip phase itself: its duration ``S`` and the values of ``u`` and ``w2`` at
``nodes + 1`` equally spaced instants of it (``u`` relative to the slip's
start).  Between them the past is the cubic Hermite interpolant of ``u`` with
slopes ``w2``, the representation the integrator uses for its own history.

One evaluation of the return map runs the core (:func:`drillsim.simulate` with
the frozen delay) from the section through the rest phase to the next slip,
and through the slip to the next stick, and samples the new slip phase.  The
fixed point is found by Newton's method with a finite-difference Jacobian,
until the max-norm of the residual is below ``tol``; the Floquet multipliers
of the cycle are the eigenvalues of that Jacobian.
"""

from __future__ import annotations

import dataclasses
import math

from typing import TYPE_CHECKING

import numpy as np
from scipy.interpolate import CubicHermiteSpline

from ..events import Status
from ..model import simulate
from .. import _validation as V
from .._display import Display, Quantity
from .fast import constant_delay, equilibrium_speed, fast_params, simulate_fast
from .stability import CRITICAL_DELAY, TB_N_MAX, spectral_abscissa

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["LimitCycle", "NoLimitCycle", "limit_cycle"]


class NoLimitCycle(RuntimeError):
    """No stable stick-slip limit cycle of the fast subsystem was found for these values.

    Attributes
    ----------
    regime : str
        ``"bouncing"`` (the oscillation grows until the depth of cut vanishes),
        ``"equilibrium"`` (the oscillation dies out: the equilibrium is stable), or
        ``"not_reached"`` (the equilibrium is unstable, but the oscillation had not
        grown into stick-slip by the end of the transient: a transient too short, or,
        with the default one, a delay within about 0.1 % of the critical delay, where
        the growth rate is below 1e-4).
    """

    def __init__(self, regime: str, message: str) -> None:
        super().__init__(message)
        self.regime = regime


@dataclasses.dataclass(frozen=True, repr=False)
class LimitCycle(Display):
    """A stick-slip limit cycle of the fast subsystem (Figure 3).

    Time starts at the beginning of the slip phase (``w1 = 0``, ``w2 = -vb0``,
    ``w1' > 0``), as in the paper's description of Figure 3.

    Attributes
    ----------
    period : float
        In stretched time.
    s, w1, w2, friction : ndarray
        The orbit over one period; ``friction = lam_n gb(w2)``.
    max_friction, mean_friction : float
        Max and time mean of ``lam_n gb`` over the period (the mean is integrated by
        the core, not from the samples).
    slip, stick, sliding : float
        Durations of the phases: ``w2 > -vb0``; ``w2 = -vb0`` with ``w1`` constant;
        ``w2 = -vb0`` with ``w1`` rising (the delayed slip).
    multipliers : ndarray
        The Floquet multipliers of largest modulus (eigenvalues of the return map's
        Jacobian), sorted by decreasing modulus.
    stable : bool
        All multipliers inside the unit circle.
    residual : float
        Max-norm of ``P(x) - x`` at the returned orbit.
    iterations : int
        Newton iterations used.
    tb_n, vb0, tb_n0, lam_n : float
        The parameters.
    """

    period: float
    s: np.ndarray
    w1: np.ndarray
    w2: np.ndarray
    friction: np.ndarray
    max_friction: float
    mean_friction: float
    slip: float
    stick: float
    sliding: float
    multipliers: np.ndarray
    stable: bool
    residual: float
    iterations: int
    tb_n: float
    vb0: float
    tb_n0: float
    lam_n: float

    QUANTITIES = {
        "period": Quantity("1", "period in stretched time"),
        "max_friction": Quantity("1", "largest wearflat friction lam_n gb over the period"),
        "mean_friction": Quantity("1", "time mean of the wearflat friction lam_n gb"),
        "slip": Quantity("1", "duration of the slip phase"),
        "stick": Quantity("1", "duration of the stick phase"),
        "sliding": Quantity("1", "duration of the sliding phase (the delayed slip)"),
        "stable": Quantity("", "all Floquet multipliers inside the unit circle"),
        "residual": Quantity("1", "max-norm of P(x) - x at the orbit"),
        "iterations": Quantity("", "Newton iterations"),
        "tb_n": Quantity("1", "stretched delay"),
        "vb0": Quantity("1", "stretched nominal axial speed"),
        "tb_n0": Quantity("1", "stretched nominal delay"),
        "lam_n": Quantity("1", "per-blade bluntness"),
        "s": Quantity("1", "stretched time from the start of the slip phase", ("s",)),
        "w1": Quantity("1", "fast axial state w1 (4.3)", ("s",)),
        "w2": Quantity("1", "fast axial rate w2 (4.4)", ("s",)),
        "friction": Quantity("1", "wearflat friction lam_n gb (4.5)", ("s",)),
        "multipliers": Quantity("1", "leading Floquet multipliers", ("multiplier",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The phase portrait ``(w1, w2)`` and ``w1``, ``w2``, the friction over one period
        (:func:`drillsim.figures.results.plot_limit_cycle`); returns the Figure."""
        from ..drawing.results import plot_limit_cycle

        return plot_limit_cycle(self, fig=fig)


class _ReturnMap:
    """The return map on the section "the bit has just stuck"."""

    def __init__(self, tb_n, vb0, tb_n0, lam_n, nodes, ds):
        self.tb_n, self.vb0, self.nodes, self.ds = tb_n, vb0, nodes, ds
        self.params = fast_params(vb0, tb_n0, lam_n)
        self.t_end = 4.0 * (tb_n + math.pi + 10.0)
        self.delay = constant_delay(tb_n)
        self.fraction = np.linspace(0.0, 1.0, nodes + 1)

    # x = (S, w2_1 .. w2_{M-1}, u_1 .. u_M);  w2_0 = w2_M = -vb0, u_0 = 0
    def pack(self, S, u, w2):
        return np.concatenate([[S], w2[1:-1], u[1:]])

    def unpack(self, x):
        M = self.nodes
        w2 = np.concatenate([[-self.vb0], x[1:M], [-self.vb0]])
        u = np.concatenate([[0.0], x[M:]])
        return x[0], u, w2

    def anchors(self, x):
        """The past before the section: rest, then the slip phase described by ``x``."""
        S, u, w2 = self.unpack(x)
        tau = -S + S * self.fraction
        start = -max(1.5 * self.tb_n, S) - self.ds
        rest = [start, -self.vb0 * (start + S), -self.vb0, 0.0, 0.0]
        slip = np.column_stack([tau, u, w2, np.zeros_like(u), np.zeros_like(u)])
        return np.vstack([rest, slip])

    def run(self, x, record_every=0):
        """From the section to the next slip (rest phase) and through it to the next stick."""
        S, u, w2 = self.unpack(x)
        rest = simulate(self.params, self.t_end, dt=self.ds, state0=(u[-1], -self.vb0, 0, 0),
                        history=self.anchors(x), delay=self.delay, stop_on="slip_down",
                        record_every=record_every)
        if rest.status != Status.STOPPED:
            raise NoLimitCycle("equilibrium" if rest.status == Status.FINISHED else rest.status,
                               f"the bit did not slip again after sticking ({rest.message})")
        slip = rest.continue_to(self.t_end, stop_on="axial_stick", record_every=1)
        if slip.status != Status.STOPPED:
            raise NoLimitCycle("bouncing" if slip.bounced else "equilibrium",
                               f"the slip phase did not end in a stick ({slip.message})")
        return rest, slip

    def sample(self, slip):
        """The section state of a recorded slip phase."""
        t, keep = np.unique(slip.t, return_index=True)
        spline = CubicHermiteSpline(t, slip.u[keep], slip.du[keep])
        S = t[-1] - t[0]
        at = t[0] + S * self.fraction
        at[-1] = t[-1]
        u = spline(at) - slip.u[0]
        w2 = spline(at, 1)
        return self.pack(S, u, w2)

    def __call__(self, x):
        return self.sample(self.run(x)[1])


def _jacobian(F, x, Fx):
    J = np.empty((x.size, x.size))
    for j in range(x.size):
        h = 1e-7 * (1.0 + abs(x[j]))
        xj = x.copy()
        xj[j] += h
        J[:, j] = (F(xj) - Fx) / h
    return J


def limit_cycle(tb_n: float, vb0: float, tb_n0: float, lam_n: float, *, nodes: int = 48,
                tol: float = 1e-10, ds: float = 0.02, max_iter: int = 12,
                transient: int | None = None) -> LimitCycle:
    """The stable stick-slip limit cycle of the fast subsystem, by shooting.

    Parameters
    ----------
    tb_n, vb0, tb_n0, lam_n : float
        Frozen delay, nominal speed and nominal delay (all stretched, section 4)
        and per-blade bluntness.
    nodes : int
        Intervals describing the slip phase in the section state (the history
        between them is cubic Hermite, error ``O((S/nodes)^4)``), ``4 <= nodes <= 4096``.
    tol : float
        Newton stops when ``max |P(x) - x| < tol``.
    ds : float
        Step of the core in stretched time, ``0 < ds < min(tb_n, tb_n0) / 4``.
    max_iter : int
        Newton iterations allowed, ``>= 1``.
    transient : int, optional
        Periods (``tb_n + pi``) simulated from the kicked equilibrium to reach the
        cycle and the initial guess.  Default: 40, plus two decades of growth at the
        equilibrium's rate ``sigma`` (:func:`~drillsim.axial.spectral_abscissa`),
        ``2 ln(10) / (sigma (tb_n + pi))``, when the equilibrium is unstable -- just
        above the critical delay ``sigma`` is tiny -- at most 2000.  An integer ``>= 1``.

    Returns
    -------
    LimitCycle

    Raises
    ------
    NoLimitCycle
        With ``regime == "bouncing"`` when the oscillation grows until the depth of
        cut vanishes (the paper's bound (4.19)-(4.20): ``vb0 tb_n0 > lam_n``),
        ``"equilibrium"`` when it dies out (the equilibrium is stable,
        ``tb_n < pi / sqrt(2)``, (4.7)), or ``"not_reached"`` when the equilibrium is
        unstable but no stick-slip was reached within ``transient`` periods.
    ValueError
        For invalid arguments.
    RuntimeError
        When Newton does not converge, or the cycle found has a period shorter than
        the delay (not representable on this section).
    """
    tb_n = V.real("tb_n", tb_n, gt=0, le=TB_N_MAX)
    vb0 = V.real("vb0", vb0, gt=0)
    tb_n0 = V.real("tb_n0", tb_n0, gt=0)
    lam_n = V.real("lam_n", lam_n, gt=0)
    nodes = V.integer("nodes", nodes, ge=4, le=4096)
    tol = V.real("tol", tol, gt=0)
    shortest = min(tb_n, tb_n0)
    ds = V.real("ds", ds, gt=0, lt=shortest / 4,
                valid=f"0 < ds < min(tb_n, tb_n0)/4 = {shortest / 4:.6g}")
    max_iter = V.integer("max_iter", max_iter, ge=1)
    sigma = spectral_abscissa(tb_n)
    if transient is None:
        transient = 40
        if sigma > 0:
            transient = int(min(2000, 40 + math.ceil(2 * math.log(10)
                                                     / (sigma * (tb_n + math.pi)))))
    transient = V.integer("transient", transient, ge=1)
    P = _ReturnMap(tb_n, vb0, tb_n0, lam_n, nodes, ds)
    x = _initial_guess(P, tb_n, vb0, tb_n0, lam_n, ds, transient, sigma)
    F = lambda z: P(z) - z
    Fx = F(x)
    J = None
    for iteration in range(1, max_iter + 1):
        J = _jacobian(F, x, Fx)
        x = x - np.linalg.solve(J, Fx)
        Fx = F(x)
        residual = float(np.max(np.abs(Fx)))
        if residual < tol:
            break
    else:
        raise RuntimeError(f"shooting did not converge in {max_iter} Newton iterations "
                           f"(residual {residual:.2e} > tol {tol:.1e})")
    multipliers = np.linalg.eigvals(J + np.eye(x.size))
    multipliers = multipliers[np.argsort(-np.abs(multipliers))]
    return _assemble(P, x, multipliers[:8], residual, iteration)


def _initial_guess(P, tb_n, vb0, tb_n0, lam_n, ds, transient, sigma):
    """Run from the equilibrium kicked by ``vb0`` and sample its last slip phase.

    ``sigma`` is the equilibrium's growth rate: without a late stick, a stable
    equilibrium (``sigma < 0``) means the oscillation died out; an unstable one
    means the transient was too short for it to grow into stick-slip.
    """
    period_guess = tb_n + math.pi
    run = simulate_fast(tb_n, vb0, tb_n0, lam_n, transient * period_guess, ds=ds,
                        w2_0=equilibrium_speed(tb_n, vb0, tb_n0) + vb0, record_every=1)
    if run.bounced:
        raise NoLimitCycle("bouncing", "the axial oscillation grows until the bit bounces "
                           f"(the paper's bound: vb0 tb_n0 = {vb0 * tb_n0:.4g} vs "
                           f"lam_n = {lam_n:.4g}, (4.19)-(4.20))")
    sticks = [t for t, k in run.events if k == "axial_stick"]
    slips = [t for t, k in run.events if k == "slip_down"]
    late = run.s[-1] - 0.25 * run.s[-1]
    if len(sticks) < 2 or sticks[-1] < late:
        if sigma < 0:
            raise NoLimitCycle("equilibrium", "the axial oscillation dies out: the equilibrium "
                               f"is stable (tb_n = {tb_n:.4g}, critical delay pi/sqrt(2) = "
                               f"{CRITICAL_DELAY:.4g}, (4.7))")
        raise NoLimitCycle("not_reached",
                           f"no stick-slip reached within transient = {transient} periods, "
                           f"although the equilibrium is unstable (growth rate {sigma:.3g} > 0, "
                           f"tb_n = {tb_n:.4g} > pi/sqrt(2)): give a larger transient")
    start = max(t for t in slips if t < sticks[-1])
    inside = (run.s >= start) & (run.s <= sticks[-1])
    t = np.concatenate([[start], run.s[inside], [sticks[-1]]])
    spline = CubicHermiteSpline(run.s, run.run.u, run.w2)
    u, w2 = spline(t), spline(t, 1)
    w2[0] = w2[-1] = -vb0
    t, keep = np.unique(t, return_index=True)
    coarse = CubicHermiteSpline(t, u[keep], w2[keep])
    S = t[-1] - t[0]
    at = t[0] + S * P.fraction
    return P.pack(S, coarse(at) - coarse(t[0]), coarse(at, 1))


def _assemble(P, x, multipliers, residual, iterations):
    rest, slip = P.run(x, record_every=1)
    S = slip.t[-1] - slip.t[0]
    L = rest.t[-1] - rest.t[0]
    T = S + L
    if T < P.tb_n:
        raise RuntimeError(f"the cycle found has a period {T:.4g} shorter than the delay "
                           f"{P.tb_n:.4g}; the shooting section does not describe it")
    vb0, tb_n0 = P.vb0, P.params.tau_n0
    s = np.concatenate([slip.t - slip.t[0], rest.t[1:] - rest.t[0] + S])
    w2 = np.concatenate([slip.du, rest.du[1:]])
    delta = np.concatenate([slip.delta, rest.delta[1:]])
    g = np.concatenate([slip.g, rest.g[1:]])
    lam_n = P.params.lam
    mean = (slip.summary()["mean_lambda_n_g"] * S + rest.summary()["mean_lambda_n_g"] * L) / T
    # in the rest phase the delayed point is in the previous slip while tau - tb_n in [-S, 0]
    sliding = max(0.0, min(0.0, L - P.tb_n) - max(-S, -P.tb_n))
    return LimitCycle(
        period=T, s=s, w1=vb0 * tb_n0 - delta, w2=w2, friction=lam_n * g,
        max_friction=float(np.max(lam_n * g)), mean_friction=float(mean), slip=S,
        stick=L - sliding, sliding=sliding, multipliers=multipliers,
        stable=bool(np.all(np.abs(multipliers) < 1.0)), residual=residual,
        iterations=iterations, tb_n=P.tb_n, vb0=vb0, tb_n0=tb_n0, lam_n=lam_n)
