"""Diagnostics of section 5 measured on simulations: delays, torques, growth, std(phi').

Functions that run the full model (:func:`drillsim.simulate`) and the reduced
model (:func:`drillsim.torsional.simulate`) and return numbers and arrays (no
plotting), for Figures 8 and 10-15 and for the tests and docs that check them.

- :func:`delay_comparison` -- the true delay ``tau_n`` (2.12) of a full-model run
  against the approximation (5.5) ``2 pi / (n (omega0 + phi'))``, over whole
  torsional stick-slip cycles (Figure 8);
- :func:`mean_torque`, :func:`predicted_mean_torque` -- the torque on bit averaged
  over whole bit revolutions after a transient, against the rotary speed, from the
  complete model or with the rotation held constant (the apparent velocity
  weakening, Figure 10), and what the averaged laws predict;
- :func:`settled_start` -- an initial state and history for the full model with the
  axial motion already on its limit cycle (the reduced model's hypothesis (5.2));
- :func:`torsional_amplitude`, :func:`fit_growth` -- the amplitude of the torsional
  oscillation per period and its exponential growth rate (section 5.2);
- :func:`compare_std` -- ``std(phi')`` of the full and the reduced model from the
  same torsional initial condition (Figures 12 and 13);
- :func:`mean_friction_over_cycles`, :func:`fast_subsystem_friction` -- the mean friction
  over whole torsional periods of the full model against the fast subsystem's at the
  nominal delay (section 6.2.2, Figure 22).

The cycles of a run (its stick onsets, their spacing) are measured by
:mod:`drillsim.cycles`.  Conventions are those of ``docs/model.md``.  ``std(phi')`` is the paper's mean square
``(1/T) int_0^T phi'^2``, taken from ``SimulationResult.summary()``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import contact
from .._display import Display, Quantity
from ..axial import NoLimitCycle, limit_cycle
from ..cycles import event_times
from ..events import Model, Status
from ..model import simulate_fixed as simulate_full
from ..params import Params
from .law import G_a
from .reduced import numerical_law, simulate as _simulate_reduced

if TYPE_CHECKING:
    from collections.abc import Sequence
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["FullModelStart", "settled_start", "nominal_start",
           "delay_comparison", "DelayComparison", "mean_torque", "MeanTorque",
           "predicted_mean_torque", "torsional_amplitude", "fit_growth", "GrowthFit",
           "compare_std", "START_KINDS", "CycleMeanFriction", "mean_friction_over_cycles",
           "fast_subsystem_friction"]

TWO_PI = 2.0 * math.pi

#: The trapezoidal rule (``numpy.trapezoid``; ``numpy.trapz`` before numpy 2.0).
trapezoid = getattr(np, "trapezoid", None) or np.trapz

#: How :func:`compare_std` starts the full model (see :func:`settled_start`,
#: :func:`nominal_start`).
START_KINDS = ("settled", "nominal")


def _check_params(params):
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")


def _positive(name, value):
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} = {value!r} is out of range; valid range: {name} > 0")
    return value


# -- initial data for the full model ---------------------------------------------

@dataclasses.dataclass(frozen=True, repr=False)
class FullModelStart(Display):
    """Initial data for :func:`drillsim.simulate`: ``simulate(p, T, **start.kwargs())``.

    Attributes
    ----------
    state0 : tuple of 4 floats
        ``(u, u', phi, phi')`` at ``tau = 0``.
    history : ndarray of shape (m, 5) or None
        Hermite anchors ``(tau, u, du, phi, dphi)`` on ``tau <= 0`` (``None``: the
        default nominal history).
    mean_g : float
        Mean lost share of wearflat contact ``<g>`` of the axial motion the run
        starts on (over the last part of the settling run; 0 for a nominal start).
    t_settle : float
        Length of the settling run (0 for a nominal start).
    description : str
        One line saying how the start was made.
    """

    state0: tuple
    history: np.ndarray | None
    mean_g: float
    t_settle: float
    description: str

    QUANTITIES = {
        "description": Quantity("", "how the start was made"),
        "state0": Quantity("1", "(u, u', phi, phi') at tau = 0", ("state",)),
        "mean_g": Quantity("1", "mean lost share of wearflat contact <g> of the start"),
        "t_settle": Quantity("1", "length of the settling run"),
    }

    def kwargs(self) -> dict:
        """``dict(state0=..., history=...)`` for :func:`drillsim.simulate`."""
        return {"state0": self.state0, "history": self.history}


def nominal_start(params: Params, phi0: float = 0.0, dphi0: float | None = None) -> FullModelStart:
    """The nominal axial state with a torsional initial condition (``docs/model.md``'s default).

    ``u = u' = 0`` and the nominal history; ``phi(0) = phi0``,
    ``phi'(0) = dphi0`` (default ``1e-3 omega0``, the rotary kick).  With
    ``phi0 = dphi0 = 0`` this is the exact, unstable equilibrium of the full model,
    which a run never leaves.
    """
    _check_params(params)
    if dphi0 is None:
        dphi0 = 1e-3 * params.omega0
    return FullModelStart((0.0, 0.0, float(phi0), float(dphi0)), None, 0.0, 0.0,
                          f"nominal axial state, phi(0) = {phi0:.4g}, phi'(0) = {dphi0:.4g}")


def settled_start(params: Params, phi0: float = 0.0, dphi0: float = 0.0,
                  t_settle: float | None = None, axial_kick: float = 1e-3) -> FullModelStart:
    """Initial data with the axial motion on its limit cycle at the nominal rotation.

    The reduced model assumes the fast axial motion on its limit cycle (5.2).  The
    full model's nominal state ``u = u' = 0`` is not on it: from there the axial
    oscillation first has to grow, during which the wearflat contact is full and
    the torsional equilibrium is ``phi = 0`` instead of (5.10).  This start removes
    that transient: the full model is run with the rotation held at ``omega0``
    (``simulate(..., rotation=...)``, the axial dynamics (2.10) with the delay of
    the imposed angle) for ``t_settle`` from ``u'(0) = axial_kick * v0``; its last
    three nominal delays become the history, with ``phi = phi0`` and ``phi' = 0``,
    and the initial state is its final ``(u, u')`` with ``(phi0, dphi0)``.

    Parameters
    ----------
    params : Params
    phi0, dphi0 : float
        The torsional initial condition.
    t_settle : float, optional
        Length of the settling run; default ``max(60, 40 tau_n0)``.  The axial
        oscillation grows at the rate of the rightmost root of (4.7) (about 2.7 per
        unit time at ``omega0 = 3``), slowly close to ``omega_s``, and its period
        grows like the delay: 60 is enough from ``omega0 = 0.5`` to 8.5 at the
        paper's ``psi = 63.1``; at ``omega0 = 0.25`` (``tau_n0 = 4.2``) it takes
        about 150.
    axial_kick : float
        Initial ``u'`` of the settling run, in units of ``v0``.

    Returns
    -------
    FullModelStart
        ``mean_g`` is the mean ``g`` over the last quarter of the settling run: the
        full model's own velocity-weakening law at ``omega0`` (compare with
        :func:`~drillsim.torsional.G_a` and :func:`~drillsim.torsional.numerical_law`).
        If the settling run bounced, ``ValueError``.
    """
    _check_params(params)
    if t_settle is None:
        t_settle = max(60.0, 40.0 * params.tau_n0)
    t_settle = _positive("t_settle", t_settle)
    if not params.drilling:
        return nominal_start(params, phi0, dphi0)
    omega0 = params.omega0

    def constant(tau):
        return np.full_like(np.asarray(tau, dtype=float), omega0)

    constant.derivative = lambda tau: np.zeros_like(np.asarray(tau, dtype=float))
    pre = simulate_full(params, t_settle, rotation=constant,
                        state0=(0.0, axial_kick * params.v0, 0.0, 0.0), record_every=1)
    if pre.status != Status.FINISHED:
        raise ValueError(f"settling run at constant rotation did not finish: {pre.message}")
    t = pre.t - pre.t_final
    last = t >= -0.25 * t_settle
    mean_g = float(trapezoid(pre.g[last], t[last]) / (t[last][-1] - t[last][0]))
    keep = t >= -3.0 * params.tau_n0
    tk, uk, duk = t[keep], pre.u[keep], pre.du[keep]
    _, first = np.unique(tk, return_index=True)
    first = np.sort(first)
    tk, uk, duk = tk[first], uk[first], duk[first]
    tk[-1] = 0.0
    anchors = np.column_stack([tk, uk, duk, np.full(tk.size, float(phi0)), np.zeros(tk.size)])
    u_end, du_end = pre.final_state[:2]
    anchors[-1, 1], anchors[-1, 2] = u_end, du_end
    return FullModelStart((u_end, du_end, float(phi0), float(dphi0)), anchors, mean_g, t_settle,
                          f"axial limit cycle settled for {t_settle:g} at constant rotation "
                          f"omega0 (<g> = {mean_g:.4f}); phi(0) = {phi0:.4g}, "
                          f"phi'(0) = {dphi0:.4g}")


# -- the delay over torsional stick-slip cycles (Figure 8) ------------------------

@dataclasses.dataclass(frozen=True, repr=False)
class DelayComparison(Display):
    """The true delay of a full-model run against the approximation (5.5).

    Attributes
    ----------
    t, tau_n, approx, speed : ndarray
        Samples over the chosen cycles: time, the true delay (2.12), the
        approximation ``2 pi / (n (omega0 + phi'))`` (NaN where the bit is stopped)
        and the bit speed ``omega0 + phi'``.
    sticking : ndarray of bool
        Samples in torsional stick.
    boundaries : ndarray
        Start times of the stick phases bounding the cycles (``cycles + 1`` values).
    tau_n0 : float
        The nominal delay ``2 pi / (n omega0)``.
    median_error, p90_error : float
        Median and 90th percentile of ``|approx - tau_n| / tau_n`` over the slip samples.
    fraction_within_5pc : float
        Share of the slip time where the approximation is within 5 %.
    fast_error : float
        Largest relative error where the bit turns at least at ``omega0``.
    max_stick_delay : float
        Largest true delay reached (at the end of a stick phase), in units of ``tau_n0``.
    stick_fraction : float
        Share of the cycles' time spent in torsional stick (where (5.5) is infinite).
    """

    t: np.ndarray
    tau_n: np.ndarray
    approx: np.ndarray
    speed: np.ndarray
    sticking: np.ndarray
    boundaries: np.ndarray
    tau_n0: float
    median_error: float
    p90_error: float
    fraction_within_5pc: float
    fast_error: float
    max_stick_delay: float
    stick_fraction: float

    QUANTITIES = {
        "tau_n0": Quantity("1", "nominal delay 2 pi / (n omega0)"),
        "median_error": Quantity("1", "median relative error of (5.5) in slip"),
        "p90_error": Quantity("1", "90th percentile of the relative error of (5.5) in slip"),
        "fraction_within_5pc": Quantity("1", "share of the slip time within 5 %"),
        "fast_error": Quantity("1", "largest relative error at speeds >= omega0"),
        "max_stick_delay": Quantity("1", "largest true delay, in units of tau_n0"),
        "stick_fraction": Quantity("1", "share of the cycles' time in torsional stick"),
        "t": Quantity("1", "time tau", ("t",)),
        "tau_n": Quantity("1", "true delay tau_n (2.12)", ("t",)),
        "approx": Quantity("1", "approximate delay 2 pi / (n (omega0 + phi')) (5.5)", ("t",)),
        "speed": Quantity("1", "bit speed omega0 + phi'", ("t",)),
        "sticking": Quantity("", "in torsional stick", ("t",)),
        "boundaries": Quantity("1", "start times of the stick phases bounding the cycles",
                               ("boundary",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The true delay and the approximation (5.5) over the cycles
        (:func:`drillsim.figures.results.plot_delay_comparison`); returns the Figure."""
        from ..drawing.results import plot_delay_comparison

        return plot_delay_comparison(self, fig)


def delay_comparison(result: SimulationResult, cycles: int = 3,
                     t_from: float | None = None) -> DelayComparison:
    """Compare the true delay with (5.5) over ``cycles`` torsional stick-slip cycles.

    Parameters
    ----------
    result : SimulationResult
        A full-model run recorded at every step (``record_every=1``) that shows
        torsional stick-slip.
    cycles : int
        Number of whole cycles (stick onset to stick onset) to keep: the last
        ``cycles`` complete ones after ``t_from``.
    t_from : float, optional
        Ignore the cycles before this time (default: the middle of the run, to skip
        the growth of the oscillation).

    Returns
    -------
    DelayComparison

    Raises
    ------
    ValueError
        If the run is not the full model or has fewer than ``cycles`` complete
        stick-slip cycles after ``t_from``.
    """
    if result.model != Model.FULL:
        raise ValueError(f"delay_comparison needs a full-model run, got model={result.model!r}")
    cycles = int(cycles)
    if cycles < 1:
        raise ValueError(f"cycles = {cycles} is out of range; valid range: cycles >= 1")
    if t_from is None:
        t_from = 0.5 * (result.t_start + result.t_final)
    starts = event_times(result, "torsional_stick", t_from)
    if starts.size < cycles + 1:
        raise ValueError(f"the run has {max(starts.size - 1, 0)} complete torsional stick-slip "
                         f"cycles after tau = {t_from:g}; {cycles} needed")
    bounds = starts[-(cycles + 1):]
    p = result.params
    m = (result.t >= bounds[0]) & (result.t <= bounds[-1])
    t, tau_n = result.t[m], result.tau_n[m]
    speed = p.omega0 + result.dphi[m]
    sticking = result.mode[m] == result.MODE_NAMES.index("torsional_stick")
    with np.errstate(divide="ignore"):
        approx = np.where(speed > 0.0, TWO_PI / (p.n * np.where(speed > 0, speed, 1.0)), np.nan)
    slip = ~sticking & (speed > 0.0)
    err = np.abs(approx - tau_n) / tau_n
    dt = np.gradient(t)
    e_slip, w_slip = err[slip], dt[slip]
    order = np.argsort(e_slip)
    cum = np.cumsum(w_slip[order]) / w_slip.sum()
    median = float(e_slip[order][np.searchsorted(cum, 0.5)])
    p90 = float(e_slip[order][min(np.searchsorted(cum, 0.9), e_slip.size - 1)])
    within = float(w_slip[e_slip <= 0.05].sum() / w_slip.sum())
    fast = speed >= p.omega0
    fast_error = float(err[fast & slip].max()) if np.any(fast & slip) else float("nan")
    return DelayComparison(
        t=t, tau_n=tau_n, approx=approx, speed=speed, sticking=sticking, boundaries=bounds,
        tau_n0=p.tau_n0, median_error=median, p90_error=p90, fraction_within_5pc=within,
        fast_error=fast_error, max_stick_delay=float(tau_n.max() / p.tau_n0),
        stick_fraction=float(dt[sticking].sum() / dt.sum()))


# -- mean torque against the rotary speed (Figure 10) ----------------------------

@dataclasses.dataclass(frozen=True, repr=False)
class MeanTorque(Display):
    """Torque on bit averaged over whole bit revolutions, one value per rotary speed.

    Attributes
    ----------
    omega0 : ndarray
        The rotary speeds.
    torque : ndarray
        Time average of the torque on bit over the averaging window.  In torsional
        stick the torque is the reaction that holds the bit, ``T0 - phi``; in slip it
        is ``delta + beta lam c``.  Computed exactly from (2.11):
        ``T0 - <phi> - (phi'(t1) - phi'(t0)) / (t1 - t0)``.
    torque_per_angle : ndarray
        ``int torque dTheta / int dTheta``: the work done on the rock per radian
        turned (stick phases carry no weight).
    mean_g : ndarray
        Time average of the lost share of contact ``<g>`` over the window.
    std_dphi : ndarray
        ``(1/T) int phi'^2`` over the window (0 with a constant rotation).
    torsional_stick_fraction : ndarray
        Share of the window with the bit stopped.
    window : ndarray
        Length in time of the window (``revolutions`` whole bit revolutions).
    status : list of str
        The run's status (``finished``; ``bounced`` runs are NaN).
    constant_rotation : bool
        True when the rotation was held at ``omega0`` (no torsional dynamics).
    """

    omega0: np.ndarray
    torque: np.ndarray
    torque_per_angle: np.ndarray
    mean_g: np.ndarray
    std_dphi: np.ndarray
    torsional_stick_fraction: np.ndarray
    window: np.ndarray
    status: list
    constant_rotation: bool

    QUANTITIES = {
        "constant_rotation": Quantity("", "rotation held at omega0"),
        "status": Quantity("", "status of each run"),
        "omega0": Quantity("1", "rotary speed omega0", ("omega0",)),
        "torque": Quantity("1", "time mean of the torque on bit", ("omega0",)),
        "torque_per_angle": Quantity("1", "work on the rock per radian turned", ("omega0",)),
        "mean_g": Quantity("1", "time mean of the lost share of contact <g>", ("omega0",)),
        "std_dphi": Quantity("1", "(1/T) int phi'^2 over the window", ("omega0",)),
        "torsional_stick_fraction": Quantity("1", "share of the window with the bit stopped",
                                             ("omega0",)),
        "window": Quantity("1", "length of the averaging window", ("omega0",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The mean torque against the rotary speed
        (:func:`drillsim.figures.results.plot_mean_torque`); returns the Figure."""
        from ..drawing.results import plot_mean_torque

        return plot_mean_torque(self, fig)


def mean_torque(params: Params, omegas: ArrayLike, t_transient: float = 60.0,
                revolutions: float = 20, constant_rotation: bool = False,
                dphi0: float | None = None, axial_kick: float = 1e-3) -> MeanTorque:
    """The torque on bit averaged over whole bit revolutions, against ``omega0``.

    For each ``omega0`` in ``omegas`` the full model runs for ``t_transient`` (from
    the default start, or with ``constant_rotation`` from ``u'(0) = axial_kick v0``
    with the rotation held at ``omega0``), then for exactly ``revolutions`` more bit
    revolutions (:meth:`~drillsim.SimulationResult.continue_to`); the averages are
    taken over that last window.

    Parameters
    ----------
    params : Params
        Everything but ``omega0``.
    omegas : array_like
        Rotary speeds (> 0).
    t_transient : float
        Transient discarded before the averaging window.
    revolutions : float
        Length of the window in bit revolutions.
    constant_rotation : bool
        Hold the bit speed at ``omega0`` (the axial dynamics alone; the averaged
        torque is then ``T0 + (1 - beta) lam <g>`` up to ``<X''>/psi``, the law the
        reduced model uses) instead of simulating the complete model.
    dphi0 : float, optional
        Rotary kick of the complete model (default ``1e-3 omega0``).
    axial_kick : float
        ``u'(0) / v0`` of the constant-rotation runs (their nominal state is an
        exact equilibrium).

    Returns
    -------
    MeanTorque
    """
    _check_params(params)
    omegas = np.atleast_1d(np.asarray(omegas, dtype=float))
    t_transient = _positive("t_transient", t_transient)
    revolutions = _positive("revolutions", revolutions)
    n = omegas.size
    out = {k: np.full(n, np.nan) for k in ("torque", "per_angle", "g", "std", "stick", "window")}
    status = []
    for i, w in enumerate(omegas):
        p = params.replace(omega0=float(w))
        if constant_rotation:
            def constant(tau, w=float(w)):
                return np.full_like(np.asarray(tau, dtype=float), w)
            constant.derivative = lambda tau: np.zeros_like(np.asarray(tau, dtype=float))
            # an imposed rotation is tabulated over [0, t_end]: one run, cut at t_transient
            t_end = t_transient + revolutions * TWO_PI / w
            res = simulate_full(p, t_end, rotation=constant, record_every=1,
                                state0=(0.0, axial_kick * p.v0, 0.0, 0.0))
            m = res.t >= t_transient
            t, phi, dphi, torque, g = res.t[m], res.phi[m], res.dphi[m], res.torque[m], res.g[m]
            summary = None
        else:
            first = simulate_full(p, t_transient, dphi0=dphi0, record_every=0)
            if first.status != Status.FINISHED:
                status.append(first.status)
                continue
            res = first.continue_to(revolutions=revolutions, record_every=1)
            t, phi, dphi, torque, g = res.t, res.phi, res.dphi, res.torque, res.g
            summary = res.summary()
        status.append(res.status)
        if res.status != Status.FINISHED and res.status != Status.STOPPED:
            continue
        T = t[-1] - t[0]
        speed = p.omega0 + dphi
        out["per_angle"][i] = trapezoid(torque * speed, t) / trapezoid(speed, t)
        if constant_rotation:
            # no torsional equation: the recorded torque itself (no stick phases)
            out["torque"][i] = trapezoid(torque, t) / T
        else:
            # exact: (2.11) is phi'' + phi = T0 - torque, in stick as in slip
            out["torque"][i] = p.T0 - trapezoid(phi, t) / T - (dphi[-1] - dphi[0]) / T
        if summary is not None:
            out["g"][i] = summary["mean_lambda_n_g"] / p.lam_n
            out["std"][i] = summary["std_dphi"]
            out["stick"][i] = summary["torsional_stick_fraction"]
        else:
            out["g"][i] = trapezoid(g, t) / T
            out["std"][i] = 0.0
            out["stick"][i] = 0.0
        out["window"][i] = T
    return MeanTorque(omegas, out["torque"], out["per_angle"], out["g"], out["std"],
                      out["stick"], out["window"], status, bool(constant_rotation))


def predicted_mean_torque(params: Params, omegas: ArrayLike,
                          law: str = "analytical") -> float | np.ndarray:
    """``T0 + (1 - beta) lam <g>(omega)``: the mean torque of the averaged models.

    Averaging the torque on bit ``delta + beta lam c`` over an axial limit cycle with
    ``<delta + lam c> = W0`` (zero mean axial acceleration, (5.2)) gives
    ``W0 - (1 - beta) lam (1 - <g>) = T0 + (1 - beta) lam <g>``.  ``law`` is
    ``"analytical"`` (``G_a``, (5.6)) or ``"numerical"``
    (:func:`~drillsim.torsional.numerical_law`, about 10 s per parameter set).
    """
    _check_params(params)
    omegas = np.asarray(omegas, dtype=float)
    if law == "analytical":
        g = G_a(omegas, params)
    elif law == "numerical":
        g = numerical_law(params)(omegas)
    else:
        raise ValueError(f"law = {law!r} is not valid; valid values: analytical, numerical")
    return contact.averaged_forces(g, params).torque


# -- growth of the torsional oscillation (section 5.2, Figures 13 and 14) --------

def torsional_amplitude(result: SimulationResult,
                        period: float = TWO_PI) -> tuple[np.ndarray, np.ndarray]:
    """Half the peak-to-peak excursion of ``phi`` in consecutive windows of ``period``.

    The torsional oscillation has period about ``2 pi`` (the linearisation has
    ``|c| << 2``); ``phi`` is used rather than ``phi'`` because in the full model
    ``phi'`` carries the axial ripple (about ``0.1`` at the paper's values) and
    ``phi`` only a tenth of it.

    Returns
    -------
    t_mid, amplitude : ndarray
        Window centres and ``(max phi - min phi) / 2`` per window (whole windows only).
    """
    t, phi = result.t, result.phi
    if t.size < 2:
        raise ValueError("the run has fewer than two samples (record with record_every >= 1)")
    edges = np.arange(t[0], t[-1] - period + 1e-12, period)
    mids, amps = [], []
    for a in edges:
        m = (t >= a) & (t < a + period)
        if m.sum() < 4:
            continue
        mids.append(a + 0.5 * period)
        amps.append(0.5 * (phi[m].max() - phi[m].min()))
    return np.array(mids), np.array(amps)


@dataclasses.dataclass(frozen=True, repr=False)
class GrowthFit(Display):
    """An exponential fit ``amplitude ~ A exp(rate t)``.

    Attributes
    ----------
    rate : float
        The fitted growth rate (per unit dimensionless time).
    t0, t1 : float
        The fitted time range.
    points : int
        Number of amplitudes fitted.
    residual : float
        Largest deviation of ``log(amplitude)`` from the fitted line.
    """

    rate: float
    t0: float
    t1: float
    points: int
    residual: float

    QUANTITIES = {
        "rate": Quantity("1", "fitted growth rate"),
        "t0": Quantity("1", "start of the fitted time range"),
        "t1": Quantity("1", "end of the fitted time range"),
        "points": Quantity("", "amplitudes fitted"),
        "residual": Quantity("1", "largest deviation of log(amplitude) from the line"),
    }


def fit_growth(t: np.ndarray, amplitude: np.ndarray, lo: float, hi: float) -> GrowthFit:
    """Least-squares fit of ``log(amplitude)`` against ``t`` while ``lo <= amplitude <= hi``.

    Only the first contiguous stretch of amplitudes inside ``[lo, hi]`` is used (the
    linear regime: above the noise floor, below the nonlinear saturation).

    Raises
    ------
    ValueError
        If fewer than 3 amplitudes are inside the band.

    Examples
    --------
    >>> import numpy as np
    >>> from drillsim.torsional.diagnostics import fit_growth
    >>> t = np.arange(10.0)
    >>> fit = fit_growth(t, 1e-3 * np.exp(0.05 * t), 1e-3, 1.2e-3)
    >>> round(fit.rate, 12), fit.points
    (0.05, 4)
    """
    t = np.asarray(t, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    inside = (a >= lo) & (a <= hi)
    idx = np.flatnonzero(inside)
    if idx.size == 0:
        raise ValueError(f"no amplitude inside [{lo:g}, {hi:g}]")
    start = idx[0]
    stop = start
    while stop + 1 < a.size and inside[stop + 1]:
        stop += 1
    sel = slice(start, stop + 1)
    if stop - start + 1 < 3:
        raise ValueError(f"only {stop - start + 1} amplitudes inside [{lo:g}, {hi:g}]; 3 needed")
    coef = np.polyfit(t[sel], np.log(a[sel]), 1)
    resid = np.log(a[sel]) - np.polyval(coef, t[sel])
    return GrowthFit(float(coef[0]), float(t[sel][0]), float(t[sel][-1]), int(stop - start + 1),
                     float(np.abs(resid).max()))


# -- std(phi') of the full and the reduced model (Figures 12 and 13) -------------

def compare_std(params: Params, t_end: float, phi0: float = 0.0, dphi0: float = 0.0,
                starts: Sequence[str] = START_KINDS,
                laws: Sequence[str] = ("analytical", "numerical"),
                t_settle: float | None = None) -> dict:
    """``std(phi')`` over ``[0, t_end]`` of the full and the reduced model.

    Both models start from ``phi(0) = phi0``, ``phi'(0) = dphi0``; the full model's
    axial state is ``"settled"`` (on its limit cycle, :func:`settled_start`) and/or
    ``"nominal"`` (``u = u' = 0``, :func:`nominal_start`; from
    ``phi0 = dphi0 = 0`` the rotary kick ``1e-3 omega0`` is added, since that state
    is the full model's exact equilibrium).  ``t_settle``: see :func:`settled_start`.

    Returns
    -------
    dict
        ``full_settled``, ``full_nominal``, ``reduced_analytical``,
        ``reduced_numerical`` (those asked for): ``std(phi')``; with
        ``stick_*`` the number of torsional stick phases of each run and
        ``settled_g`` the full model's ``<g>`` at ``omega0``.  A bounced or not
        drilling run gives NaN.
    """
    _check_params(params)
    out = {}
    for kind in starts:
        if kind not in START_KINDS:
            raise ValueError(f"start {kind!r} is not valid; valid values: "
                             + ", ".join(START_KINDS))
        if kind == "settled":
            start = settled_start(params, phi0, dphi0, t_settle=t_settle)
            out["settled_g"] = start.mean_g
        else:
            kick = dphi0 if (phi0 != 0.0 or dphi0 != 0.0) else 1e-3 * params.omega0
            start = nominal_start(params, phi0, kick)
        res = simulate_full(params, t_end, record_every=0, **start.kwargs())
        s = res.summary()
        ok = res.status == Status.FINISHED
        out[f"full_{kind}"] = s["std_dphi"] if ok else float("nan")
        out[f"stick_full_{kind}"] = sum(1 for _, k in res.events if k == "torsional_stick")
    for law in laws:
        res = _simulate_reduced(params, t_end, law=law, state0=(phi0, dphi0), record_every=0)
        ok = res.status == Status.FINISHED
        out[f"reduced_{law}"] = res.summary()["std_dphi"] if ok else float("nan")
        out[f"stick_reduced_{law}"] = sum(1 for _, k in res.events if k == "torsional_stick")
    return out


# -- mean friction over a torsional limit cycle (section 6.2.2, Figure 22) -----------

@dataclasses.dataclass(frozen=True, repr=False)
class CycleMeanFriction(Display):
    """The full model's mean friction over whole torsional periods, after a transient.

    Attributes
    ----------
    mean_friction : float
        ``lam_n <g>`` over the averaging window (NaN if the run did not finish).
    peak_speed : float
        The largest bit speed ``omega0 + phi'`` seen in the window.
    averaged_over : str
        ``"periods"`` (whole torsional periods, between upward zero crossings of ``phi'``),
        ``"window"`` (``phi'`` does not oscillate: the whole window) or the status of a run
        that did not finish (``"bounced"``, ...).
    """

    mean_friction: float
    peak_speed: float
    averaged_over: str

    QUANTITIES = {
        "mean_friction": Quantity("1", "lam_n <g> over the averaging window"),
        "peak_speed": Quantity("1", "largest bit speed omega0 + phi' in the window"),
        "averaged_over": Quantity("", "whole periods, the whole window, or the run's status"),
    }


def mean_friction_over_cycles(params: Params, transient_revolutions: int = 100,
                              window: int = 12) -> CycleMeanFriction:
    """``lam_n <g>`` of the full model over whole torsional periods (Figure 22's black dots).

    The model runs ``transient_revolutions`` bit revolutions from its default start, then
    ``window`` times ``2 pi`` more; the mean is taken between the first and the last upward
    zero crossing of ``phi'`` in that window, with
    :meth:`~drillsim.SimulationResult.continue_to` (the same trajectory), or over the whole
    window when ``phi'`` does not oscillate (``ptp < 1e-3 omega0``, fewer than 3 crossings).

    Returns
    -------
    CycleMeanFriction
    """
    _check_params(params)
    run = simulate_full(params, revolutions=transient_revolutions, record_every=0)
    if run.status != Status.FINISHED:
        return CycleMeanFriction(math.nan, math.nan, run.status)
    look = run.continue_to(run.t_final + window * TWO_PI, record_every=5)
    if look.status != Status.FINISHED:
        return CycleMeanFriction(math.nan, math.nan, look.status)
    peak = params.omega0 + float(np.max(look.dphi))
    d, t = look.dphi, look.t
    ups = t[1:][(d[:-1] < 0) & (d[1:] >= 0)]
    if ups.size >= 3 and np.ptp(d) > 1e-3 * params.omega0:
        start = run.continue_to(ups[0], record_every=0)      # to the first whole period
        whole = start.continue_to(ups[-1], record_every=0)   # whole torsional periods
        return CycleMeanFriction(whole.summary()["mean_lambda_n_g"], peak, "periods")
    return CycleMeanFriction(look.summary()["mean_lambda_n_g"], peak, "window")


def fast_subsystem_friction(params: Params) -> float:
    """``lam_n <g>`` of the fast subsystem's limit cycle at the nominal delay (white dots).

    Zero where the axial equilibrium is stable (no cycle), NaN where the bit bounces.
    """
    _check_params(params)
    try:
        return limit_cycle(params.tb_n0, params.vb0, params.tb_n0, params.lam_n).mean_friction
    except NoLimitCycle as exc:
        return 0.0 if exc.regime == "equilibrium" else math.nan
