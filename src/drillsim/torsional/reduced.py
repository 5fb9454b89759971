r"""The reduced torsional model (5.3)/(5.7) on the integrator core.

.. math::

    \ddot\varphi + \varphi = -(1 - \beta)\lambda \langle g\rangle(\omega_o + \dot\varphi)

with the torsional stick of (2.17)-(2.18): when :math:`\dot\Theta = \omega_o + \dot\varphi`
reaches 0 with :math:`\ddot\varphi < 0` the bit stops, :math:`\varphi` falls at the rate
:math:`\omega_o`, and it turns again when
:math:`-\varphi - (1 - \beta)\lambda\langle g\rangle(0) > 0`.  :math:`\langle g\rangle` is
the averaged wearflat friction of the fast axial dynamics: the analytical law :math:`G_a`
(5.6), or the numerical one, the mean friction of the fast subsystem's limit cycle
(:func:`numerical_law`).  Both are zero from a cutoff speed on; crossing it is
located as an event, so the jump of the law there does not cost accuracy.
"""

from __future__ import annotations

import functools
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from ..driver import RunArguments, initial_state, not_drilling, with_tolerance
from ..events import Model
from ..accuracy import DEFAULT_TOL, initial_step
from ..model import attach_partial_result, default_dt
from ..params import Params
from ..integrator import DEFAULT_MAX_EVENTS, DEFAULT_TIME_LIMIT
from ..tables import HermiteTable, slopes_from_samples
from .law import G_a, cutoff_speed, dG_a

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..integrator import Progress
    from ..result import SimulationResult

__all__ = ["simulate", "NumericalLaw", "numerical_law", "analytical_law_table"]

LAWS = ("analytical", "numerical")


def analytical_law_table(params: Params, cutoff: str = "omega_s", points: int = 2049) -> tuple:
    """``G_a`` (5.6) and its derivative tabulated on ``[0, cutoff speed]``.

    The slopes are those of (5.6) itself, also at the last node: the left derivative
    at the cutoff, where :func:`dG_a` (zero at and above the cutoff) does not apply.
    The law is zero from the cutoff on; the kernel locates that crossing as an event.
    """
    speed = cutoff_speed(params, cutoff)
    omega = np.linspace(0.0, speed, points)
    values = G_a(omega, params, cutoff="formula")
    slopes = dG_a(omega, params, cutoff="formula")
    # (5.6)'s derivative is proportional to 1 / (2 sqrt(n psi) + n omega)^2: its value at
    # the cutoff follows exactly from the one at the previous node
    S2 = 2.0 * params.sqrt_npsi
    slopes[-1] = slopes[-2] * ((S2 + params.n * omega[-2]) / (S2 + params.n * omega[-1])) ** 2
    return HermiteTable(0.0, omega[1] - omega[0], values, slopes), speed


class NumericalLaw(Display):
    """The numerical velocity-weakening law ``<g>(omega)`` of one parameter set.

    Attributes
    ----------
    omega : ndarray
        Speeds at which the fast subsystem's limit cycle was computed.
    gbar : ndarray
        Its mean of ``gb`` over one period (``mean_friction / lam_n``).
    cutoff : float
        Speed from which no axial limit cycle exists (the equilibrium is stable):
        ``<g> = 0`` at and above it.
    table : HermiteTable
        The table the core interpolates.
    """

    QUANTITIES = {
        "cutoff": Quantity("1", "speed from which no axial limit cycle exists"),
        "omega": Quantity("1", "speed at which the limit cycle was computed", ("omega",)),
        "gbar": Quantity("1", "mean of gb over one period of the cycle", ("omega",)),
    }

    def __init__(self, omega: np.ndarray, gbar: np.ndarray, cutoff: float) -> None:
        self.omega = omega
        self.gbar = gbar
        self.cutoff = cutoff
        self.table = HermiteTable(omega[0], omega[1] - omega[0], gbar,
                                  slopes_from_samples(gbar, omega[1] - omega[0]))

    def __call__(self, omega: ArrayLike) -> float | np.ndarray:
        """``<g>`` at ``omega`` (cubic Hermite between the computed speeds, 0 from the cutoff)."""
        omega = np.asarray(omega, dtype=float)
        out = np.where(omega >= self.cutoff, 0.0, self.table(omega))
        return out if out.ndim else float(out)

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The law between and at its computed speeds, the cutoff marked
        (:func:`drillsim.figures.results.plot_law`); returns the Figure."""
        from ..drawing.results import plot_law

        return plot_law(self, fig)


@functools.lru_cache(maxsize=32)
def _numerical_law(key, points, nodes):
    from ..axial import NoLimitCycle, limit_cycle

    params = Params(**dict(key))
    vb0, tb_n0, lam_n = params.vb0, params.tb_n0, params.lam_n
    stretch = params.sqrt_npsi

    def cycle_mean(omega):
        tb_n = 2.0 * math.pi * stretch / (params.n * omega)
        try:
            return limit_cycle(tb_n, vb0, tb_n0, lam_n, nodes=nodes).mean_friction / lam_n
        except NoLimitCycle as exc:
            if exc.regime == "bouncing":
                raise ValueError(
                    f"no numerical law: the fast subsystem bounces at omega = {omega:g} "
                    f"(W0/lam = {params.W0 / params.lam:.3g}; the reduced model needs an axial "
                    "limit cycle, (4.20))") from None
            return None

    # the cutoff: the largest speed with a limit cycle, by bisection from omega_s
    hi = 1.2 * params.omega_s
    lo = 0.5 * params.omega_s
    if cycle_mean(hi) is not None:
        raise ValueError(f"the axial limit cycle persists above {hi:g}; no cutoff found")
    while cycle_mean(lo) is None:
        lo *= 0.5
    for _ in range(20):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if cycle_mean(mid) is not None else (lo, mid)
    cutoff = lo
    omega = np.linspace(0.0, cutoff, points)
    gbar = np.empty(points)
    for i, w in enumerate(omega[1:], start=1):
        gbar[i] = cycle_mean(w)
    # omega -> 0: the delay grows without bound, the cycle is all plateau: linear extrapolation
    gbar[0] = 2.0 * gbar[1] - gbar[2]
    return NumericalLaw(omega, gbar, cutoff)


def numerical_law(params: Params, points: int = 41, nodes: int = 32) -> NumericalLaw:
    """The numerical law ``<g>(omega)``: the mean friction of the fast limit cycle.

    For each speed ``omega`` of a uniform grid on ``[0, cutoff]`` the fast subsystem
    (4.3)-(4.5) with the frozen delay ``tb_n = 2 pi sqrt(n psi) / (n omega)`` (5.5)
    and the nominal ``vb0``, ``tb_n0`` of ``params`` is solved for its limit cycle by
    shooting (:func:`drillsim.axial.limit_cycle`); ``<g>`` is its mean friction
    divided by ``lam_n``.  The cutoff is the largest speed with a cycle, found by
    bisection.  At ``omega = 0`` (infinite delay) the value is extrapolated
    linearly from the two slowest speeds.  Cached per parameter set.
    """
    V.instance("params", params, Params, "a drillsim.Params")
    points = V.integer("points", points, ge=3)
    nodes = V.integer("nodes", nodes, ge=4, le=4096)
    if not params.drilling:
        raise ValueError("no numerical law: the bit does not drill (W0 <= lam)")
    return _numerical_law(tuple(sorted(params.as_dict(scales=False).items())), points, nodes)


def simulate(params: Params, t_end: float | None = None, dt: float | None = None,
             law: str = "analytical", dphi0: float | None = None,
             state0: Sequence[float] | None = None, record_every: int = 1,
             revolutions: float | None = None, stop_on: str | Iterable[str] = (),
             cutoff: str = "omega_s", *, tol: float | None = None,
             progress: bool | Callable[[Progress], object] | None = None,
             time_limit: float = DEFAULT_TIME_LIMIT,
             max_events: int = DEFAULT_MAX_EVENTS) -> SimulationResult:
    """Simulate the reduced torsional model (5.3)/(5.7) with its torsional stick.

    Parameters
    ----------
    params : Params
    t_end, dt, tol, dphi0, record_every, revolutions, stop_on, progress, time_limit, max_events
        As in :func:`drillsim.simulate` (same defaults: without ``dt`` the step is chosen
        for ``tol``, 1e-4 by default).  ``state0`` may be a pair
        ``(phi, phi')`` or the full model's 4-tuple (its ``u, u'`` are ignored).
    law : {"analytical", "numerical"}
        ``G_a`` (5.6), or the numerical law of :func:`numerical_law`.
    cutoff : {"omega_s", "formula"}
        Cutoff of the analytical law (see :func:`drillsim.torsional.G_a`).

    Returns
    -------
    SimulationResult
        With ``model == "reduced"``.  ``u`` and ``du`` are not modelled (NaN in the
        record);
        ``g`` is ``<g>``, ``delta``, ``wob`` and ``torque`` are the averaged depth of
        cut ``W0 - lam (1 - <g>)``, weight and torque on bit, and ``tau_n`` is the
        approximation (5.5) ``2 pi / (n (omega0 + phi'))`` (infinite in stick).
    """
    args = RunArguments.validate(params, t_end, dt, record_every, revolutions, stop_on,
                                 progress=progress, time_limit=time_limit,
                                 max_events=max_events, default_dt=None)
    V.choice("law", law, LAWS)
    if state0 is not None:
        state0 = _phase_state(state0)
    state = initial_state(params, dphi0, state0)
    state[0] = state[1] = 0.0
    if not params.drilling:
        return not_drilling(params, args.dt if args.dt is not None else default_dt(params),
                            state, Model.REDUCED)
    if law == "analytical":
        table, speed = analytical_law_table(params, cutoff)
    else:
        numerical = numerical_law(params)
        table, speed = numerical.table, numerical.cutoff

    def build(dt):
        return Model.REDUCED, state, None, (), table, {"cutoff": speed}

    try:
        return with_tolerance(params, args, tol, build, default_tol=DEFAULT_TOL,
                              first_step=initial_step)
    except KeyboardInterrupt as exc:
        attach_partial_result(exc, params, Model.REDUCED)
        raise


def _phase_state(state0):
    """``(phi, phi')`` or the full model's ``(u, u', phi, phi')`` as the latter (u ignored)."""
    size = len(state0) if hasattr(state0, "__len__") and not isinstance(state0, str) else 2
    if size == 4:
        return V.real_vector("state0", state0, 4, labels=("u", "du", "phi", "dphi"))
    return (0.0, 0.0) + V.real_vector("state0", state0, 2, labels=("phi", "dphi"))
