r"""Section 6.1: antiresonance, and the axial dynamics under an imposed rotation or delay.

At low rotary speed the full model (2.10)-(2.12) can settle with small torsional
vibrations although the axial dynamics keeps its stick-slip cycle (Figure 16): the
reduced model of section 5 predicts the opposite (velocity weakening, an unstable
torsional equilibrium).  The paper explains it with experiments in which the bit's
rotation, or the delay, is imposed and only the axial dynamics is integrated
(:func:`drillsim.simulate` with ``rotation=`` or ``delay=``):

* a harmonic imposed speed :math:`\omega_o + A\sin\tau` (Figure 17): the heights of the
  friction plateaus (:math:`\lambda_n g` while the bit is axially stuck) follow the speed;
* the delay-frozen limit cycle by shooting (Figure 18): its maximum friction does
  not depend on the delay, so the variation seen in Figure 17 is not quasi-static;
* a delay ramp (Figures 19-20): the plateau heights depend on the *slope* of the
  delay during the preceding slip phase ("the axial dynamics act as a sampler of
  the derivative of the delay").

This module holds those experiments as functions returning arrays, and the
measures the figures' verdicts use (:func:`slow_envelope`, :func:`decay_rate`,
:func:`scan_summary`, :func:`slope_coefficient`); the figures are in
:mod:`drillsim.figures.antiresonance`, the discussion in ``docs/antiresonance.md``.

Conventions.  A *plateau* is the value of :math:`\lambda_n g` at the instant the bit
sticks axially (:math:`\dot X` reaches 0), located as an event by the integrator.  While
the bit turns forward and never lifts off, :math:`X` is non-decreasing, so during a
stick the depth of cut :math:`n\,(X(\tau) - X(\tau - \tau_n))` can only fall and the
plateau is the maximum of :math:`\lambda_n g` over that stick.  The figures plot the torque
share :math:`n(1 - \beta)\lambda_n g = (1 - \beta)\lambda g`, the friction part of the
torsional equation (3.2).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from ._display import Display, Quantity
from .axial import NoLimitCycle, limit_cycle
from .cycles import event_times, spacing
from .events import Status
from .model import simulate_fixed as simulate
from . import _validation as V
from .params import Params
from .regimes import Regime
from .result import SimulationResult

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

__all__ = ["FIG16", "fig16_params", "harmonic_rotation", "delay_ramp", "StickRun",
           "follow_sticks", "run_sticks", "equivalent_damping", "HarmonicRun",
           "harmonic_run", "max_friction_vs_speed", "RampRun", "ramp_run",
           "plateau_vs_slope", "cycle_time", "slow_part", "slow_envelope", "decay_rate",
           "late_torsion", "REGIMES", "free_run_regime", "speed_scan", "scan_summary", "slope_coefficient"]

#: ``W0 - lam`` of Figures 15 and 16 (their captions).
DEPTH = 3.44

#: The bluntness drillsim uses for Figures 16-20; the paper does not give it.  Any
#: ``lam`` with ``W0 / lam < 2`` gives the same trajectories as long as the bit never
#: lifts off (in stick ``lam g = n Delta`` does not involve ``lam``).
LAM = 4.0

#: Figure 16's parameter set (its caption gives n = 6, psi = 63.1, beta = 0.276, omega0 = 1,
#: W0 - lam = 3.44), with ``lam = 4`` chosen, so ``W0 = 7.44`` and ``W0/lam = 1.86``.
FIG16 = Params(n=6, psi=63.1, beta=0.276, lam=LAM, W0=LAM + DEPTH, omega0=1.0)


def fig16_params(omega0: float = 1.0, lam: float = LAM) -> Params:
    """Figure 16's parameters at another rotary speed or bluntness (``W0 = lam + 3.44``)."""
    return FIG16.replace(omega0=omega0, lam=lam, W0=lam + DEPTH)


# ----------------------------------------------------------------------------- imposed inputs

def harmonic_rotation(omega0: float, amplitude: float | None = None, frequency: float = 1.0,
                      phase: float = 0.0) -> Callable[[ArrayLike], np.ndarray]:
    """An imposed bit speed ``f(tau) = omega0 + amplitude sin(frequency tau + phase)``.

    Parameters
    ----------
    omega0 : float
        Mean speed (the bias), > 0.
    amplitude : float, optional
        Default ``omega0 / 2`` (Figure 17, read with the erratum of ``docs/errata.md``: amplitude
        ``omega0/2`` about the bias ``omega0``).  Must be ``<= omega0`` so that the
        bit never turns backwards.
    frequency : float
        Angular frequency; default 1, the natural frequency of the torsional mode
        (``phi'' + phi``) in the paper's time unit.
    phase : float
        Phase at ``tau = 0``; the default 0 starts at the mean speed.

    Returns
    -------
    callable
        ``f(tau)``, vectorised, with ``f.derivative`` for the tables of the core.

    Examples
    --------
    >>> import math
    >>> from drillsim.antiresonance import harmonic_rotation
    >>> f = harmonic_rotation(1.0)                 # Figure 17's speed at omega0 = 1
    >>> float(f(0.0)), float(f(math.pi / 2)), float(f.derivative(0.0))
    (1.0, 1.5, 0.5)
    """
    omega0 = V.checked("omega0", omega0, lambda v: v > 0, "omega0 > 0")
    amplitude = 0.5 * omega0 if amplitude is None else amplitude
    amplitude = V.checked("amplitude", amplitude, lambda v: 0 <= v <= omega0,
                          f"0 <= amplitude <= omega0 = {omega0:g} (the bit speed stays >= 0)")
    frequency = V.checked("frequency", frequency, lambda v: v > 0, "frequency > 0")
    phase = V.checked("phase", phase, lambda v: True, "finite")

    def rotation(tau):
        return omega0 + amplitude * np.sin(frequency * np.asarray(tau, dtype=float) + phase)

    def derivative(tau):
        return amplitude * frequency * np.cos(frequency * np.asarray(tau, dtype=float) + phase)

    rotation.derivative = derivative
    rotation.omega0, rotation.amplitude, rotation.frequency = omega0, amplitude, frequency
    return rotation


def delay_ramp(h0: float, slope: float, start: float) -> Callable[[ArrayLike], np.ndarray]:
    """An imposed delay, constant ``h0`` until ``start`` and then a straight ramp.

    ``h(tau) = h0 + slope * max(tau - start, 0)`` (Figure 19: "the delay is first
    constant and then increases linearly").  ``slope < 1`` keeps the delayed instant
    ``tau - h`` moving forward; a negative slope is allowed (the caller keeps ``h > 0``
    over the run; :func:`drillsim.simulate` checks it).

    Returns
    -------
    callable
        ``h(tau)``, vectorised, with ``h.derivative``.
    """
    h0 = V.checked("h0", h0, lambda v: v > 0, "h0 > 0")
    slope = V.checked("slope", slope, lambda v: v < 1, "slope < 1 (tau - h(tau) must increase)")
    start = V.checked("start", start, lambda v: v >= 0, "start >= 0")

    def delay(tau):
        return h0 + slope * np.maximum(np.asarray(tau, dtype=float) - start, 0.0)

    def derivative(tau):
        return np.where(np.asarray(tau, dtype=float) >= start, slope, 0.0)

    delay.derivative = derivative
    delay.h0, delay.slope, delay.start = h0, slope, start
    return delay


# ----------------------------------------------------------------------------- plateaus

@dataclasses.dataclass(frozen=True, repr=False)
class StickRun(Display):
    """A run followed from one axial stick to the next, with its friction plateaus.

    Attributes
    ----------
    t, u, du, phi, dphi, tau_n, g, delta, torque, mode : ndarray, shape (m,)
        The samples of the whole run (as :class:`~drillsim.SimulationResult`), the
        stick instants included.
    events : list of (float, str)
        All mode switches.
    status, message : str
        Of the last piece (``finished``, ``bounced``, ...).
    lam_n : float
        Per-blade bluntness of the run's parameters.
    stick_t : ndarray, shape (k,)
        The instants the bit stuck axially (``axial_stick`` events).
    height : ndarray, shape (k,)
        ``lam_n g`` at those instants: the plateaus (the maximum over each stick).
    stick_end : ndarray, shape (k,)
        End of each stick (the next slip), ``nan`` if the run ended first.
    tau_n_at, dphi_at : ndarray, shape (k,)
        Delay and ``phi'`` at the stick instants.
    slip_start : ndarray, shape (k,)
        Start of the downward slip that ended in the stick (``nan`` if none in the run).
    slip_slope : ndarray, shape (k,)
        Mean slope of ``tau_n`` over that slip phase.
    period : ndarray, shape (k - 1,)
        ``stick_t[i + 1] - stick_t[i]``.
    cycle_mean : ndarray, shape (k - 1,)
        ``lam_n <g>`` over ``[stick_t[i], stick_t[i + 1]]``, integrated by the core.
    """

    t: np.ndarray
    u: np.ndarray
    du: np.ndarray
    phi: np.ndarray
    dphi: np.ndarray
    tau_n: np.ndarray
    g: np.ndarray
    delta: np.ndarray
    torque: np.ndarray
    mode: np.ndarray
    events: list
    status: str
    message: str
    lam_n: float
    stick_t: np.ndarray
    height: np.ndarray
    stick_end: np.ndarray
    tau_n_at: np.ndarray
    dphi_at: np.ndarray
    slip_start: np.ndarray
    slip_slope: np.ndarray
    period: np.ndarray
    cycle_mean: np.ndarray

    QUANTITIES = {
        "status": Quantity("", "status of the last piece"),
        "lam_n": Quantity("1", "per-blade bluntness"),
        "t": Quantity("1", "time tau", ("t",)),
        "u": Quantity("1", "axial deviation u (2.10)", ("t",)),
        "du": Quantity("1", "axial rate u'", ("t",)),
        "phi": Quantity("1", "angular deviation phi (2.11)", ("t",)),
        "dphi": Quantity("1", "angular rate phi'", ("t",)),
        "tau_n": Quantity("1", "delay tau_n (2.12)", ("t",)),
        "g": Quantity("1", "lost share g of the wearflat contact (2.13)", ("t",)),
        "delta": Quantity("1", "depth of cut (2.19)", ("t",)),
        "torque": Quantity("1", "torque on bit", ("t",)),
        "stick_t": Quantity("1", "instants of the axial sticks", ("stick",)),
        "height": Quantity("1", "friction plateau lam_n g at the stick", ("stick",)),
        "stick_end": Quantity("1", "end of the stick", ("stick",)),
        "tau_n_at": Quantity("1", "delay at the stick", ("stick",)),
        "dphi_at": Quantity("1", "phi' at the stick", ("stick",)),
        "slip_start": Quantity("1", "start of the slip that ended in the stick", ("stick",)),
        "slip_slope": Quantity("1", "mean slope of tau_n over that slip", ("stick",)),
        "period": Quantity("1", "time between two sticks", ("cycle",)),
        "cycle_mean": Quantity("1", "lam_n <g> over the cycle", ("cycle",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The friction with its plateaus, and the delay
        (:func:`drillsim.figures.results.plot_sticks`); returns the Figure."""
        from .drawing.results import plot_sticks

        return plot_sticks(self, fig)


_FIELDS = ("t", "u", "du", "phi", "dphi", "tau_n", "g", "delta", "torque", "mode")


def follow_sticks(first: SimulationResult, t_end: float) -> StickRun:
    """Continue a run from stick to stick until ``t_end`` and collect its plateaus.

    Parameters
    ----------
    first : SimulationResult
        A run started with ``stop_on="axial_stick"`` (by :func:`drillsim.simulate`,
        or ``simulate_fast(...).run``).  It is continued with
        :meth:`~drillsim.SimulationResult.continue_to` one axial cycle at a time,
        which is the same trajectory as one uninterrupted run; each piece's
        ``summary()`` then integrates exactly one cycle.
    t_end : float
        End of the run (for imposed functions: at most the end of their table).

    Returns
    -------
    StickRun
    """
    if not isinstance(first, SimulationResult):
        raise ValueError(f"first must be a SimulationResult, got {type(first).__name__}")
    lam_n = first.params.lam_n
    pieces = [first]
    run = first
    while run.status == Status.STOPPED and run.t_final < t_end:
        run = run.continue_to(t_end, stop_on="axial_stick")
        pieces.append(run)
    arrays = {name: [getattr(pieces[0], name)] for name in _FIELDS}
    for piece in pieces[1:]:
        for name in _FIELDS:
            arrays[name].append(getattr(piece, name)[1:])   # its first sample ends the last piece
    arrays = {name: np.concatenate(v) for name, v in arrays.items()}
    events = [e for piece in pieces for e in piece.events]

    stuck = [p for p in pieces if p.status == Status.STOPPED]
    stick_t = np.array([p.t_final for p in stuck])
    height = np.array([lam_n * p.g[-1] for p in stuck])
    tau_n_at = np.array([p.tau_n[-1] for p in stuck])
    dphi_at = np.array([p.dphi[-1] for p in stuck])
    # each piece after the first is one cycle: from a stick to the next (or to the end)
    cycles = [p for p in pieces[1:] if p.status == Status.STOPPED]
    period = np.array([p.t_final - p.t_start for p in cycles])
    cycle_mean = np.array([p.summary()["mean_lambda_n_g"] for p in cycles])

    # events are in time order: the slip after each stick, and the downward slip before it
    ends = np.array([t for t, k in events if k in ("slip_down", "slip_up")])
    downs = np.array([t for t, k in events if k == "slip_down"])
    i = np.searchsorted(ends, stick_t, side="right")
    stick_end = np.where(i < ends.size, ends[np.minimum(i, ends.size - 1)], np.nan) \
        if ends.size else np.full(stick_t.size, np.nan)
    j = np.searchsorted(downs, stick_t, side="left") - 1
    previous = np.concatenate([[-np.inf], stick_t[:-1]])
    ok = (j >= 0) & (downs[np.maximum(j, 0)] >= previous) if downs.size else \
        np.zeros(stick_t.size, dtype=bool)
    slip_start = np.where(ok, downs[np.maximum(j, 0)], np.nan) if downs.size else \
        np.full(stick_t.size, np.nan)
    t, keep = np.unique(arrays["t"], return_index=True)
    tau_at_slip = np.interp(slip_start, t, arrays["tau_n"][keep])
    with np.errstate(invalid="ignore", divide="ignore"):
        slip_slope = (tau_n_at - tau_at_slip) / (stick_t - slip_start)
    return StickRun(**arrays, events=events, status=run.status, message=run.message,
                    lam_n=lam_n, stick_t=stick_t, height=height, stick_end=stick_end,
                    tau_n_at=tau_n_at, dphi_at=dphi_at, slip_start=slip_start,
                    slip_slope=slip_slope, period=period, cycle_mean=cycle_mean)


def run_sticks(params: Params, t_end: float, **simulate_kwargs) -> StickRun:
    """:func:`drillsim.simulate` followed from stick to stick (see :func:`follow_sticks`).

    ``simulate_kwargs`` are passed to :func:`drillsim.simulate` (``rotation=``,
    ``delay=``, ``state0=``, ``dt=``, ...), except ``stop_on`` and ``revolutions``,
    which this function uses or cannot honour.
    """
    for name in ("stop_on", "revolutions"):
        if name in simulate_kwargs:
            raise ValueError(f"run_sticks: {name}= cannot be given (the run stops at every "
                             "axial stick and continues to t_end)")
    first = simulate(params, t_end, stop_on="axial_stick", **simulate_kwargs)
    return follow_sticks(first, t_end)


def equivalent_damping(t: np.ndarray, dphi: np.ndarray, torque: np.ndarray, t0: float,
                       t1: float) -> float:
    """The damping the torsional mode sees: ``c = int T phi' / int phi'^2`` over ``[t0, t1]``.

    With ``phi'' + phi = -T`` the energy ``(phi'^2 + phi^2) / 2`` changes at the rate
    ``-T phi'``, so over whole periods of a harmonic ``phi'`` the torque ``T`` removes
    energy like a viscous damper ``c phi'`` with this ``c``: ``c > 0`` stabilises the
    torsional equilibrium, ``c < 0`` (velocity weakening) destabilises it.  Trapezoid
    rule on the samples.
    """
    t = np.asarray(t, dtype=float)
    m = (t >= t0) & (t <= t1)
    if m.sum() < 3:
        raise ValueError("equivalent_damping: fewer than 3 samples in [t0, t1]")
    w = np.asarray(dphi, dtype=float)[m]
    return float(np.trapezoid(np.asarray(torque, dtype=float)[m] * w, t[m])
                 / np.trapezoid(w * w, t[m]))


# ----------------------------------------------------------------------------- Figure 17

@dataclasses.dataclass(frozen=True, repr=False)
class HarmonicRun(Display):
    """The axial dynamics under a harmonic imposed speed (Figure 17).

    Attributes
    ----------
    params : Params
    rotation : callable
        The imposed speed (:func:`harmonic_rotation`).
    sticks : StickRun
        The run and its plateaus.
    window : (float, float)
        Whole periods of the imposed oscillation after the transient, over which the
        measures below are taken.
    damping_friction, damping_torque : float
        :func:`equivalent_damping` of the friction torque ``(1 - beta) lam g`` and of
        the whole torque deviation ``torque - T0`` (which adds ``-u''/psi``).
    corr_speed, corr_accel, corr_slope, corr_delay : float
        Correlation of the plateau heights (sticks in the window) with the bit speed at
        the stick, with its rate of change there, with the delay's mean slope over the
        preceding slip, and with the delay at the stick.
    fit_slope : (float, float)
        Least-squares line ``height_torque = a * slip_slope + b`` (torque units,
        ``n (1 - beta) lam_n g``).
    """

    params: Params
    rotation: object
    sticks: StickRun
    window: tuple
    damping_friction: float
    damping_torque: float
    corr_speed: float
    corr_accel: float
    corr_slope: float
    corr_delay: float
    fit_slope: tuple

    QUANTITIES = {
        "window": Quantity("1", "start and end of the measured periods", ("bound",)),
        "damping_friction": Quantity("1", "equivalent damping of the friction torque"),
        "damping_torque": Quantity("1", "equivalent damping of the torque deviation"),
        "corr_speed": Quantity("1", "correlation of the plateaus with the bit speed"),
        "corr_accel": Quantity("1", "correlation of the plateaus with its rate of change"),
        "corr_slope": Quantity("1", "correlation of the plateaus with the delay's slope"),
        "corr_delay": Quantity("1", "correlation of the plateaus with the delay"),
        "fit_slope": Quantity("1", "line height_torque = a slip_slope + b: (a, b)",
                              ("coefficient",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The run's friction plateaus and delay (:meth:`StickRun.plot`); returns the
        Figure."""
        from .drawing.results import plot_sticks

        return plot_sticks(self.sticks, fig, title=f"harmonic rotation, damping of the "
                           f"friction torque {self.damping_friction:.3g}")


def harmonic_run(params: Params, amplitude: float | None = None, frequency: float = 1.0,
                 periods: int = 12, transient: int = 2, dt: float | None = None) -> HarmonicRun:
    """The full model's axial dynamics under ``omega0 + amplitude sin(frequency tau)``.

    Starts from the nominal state ``u = u' = phi = 0`` with the nominal past (the bit
    turning at ``omega0``): the varying delay itself sets the axial dynamics off.
    Measures are taken over ``periods`` whole periods after ``transient`` periods.

    Returns
    -------
    HarmonicRun
    """
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    f = harmonic_rotation(params.omega0, amplitude, frequency)
    T = 2.0 * math.pi / frequency
    t0, t1 = transient * T, (transient + periods) * T
    run = run_sticks(params, t1, rotation=f, state0=(0.0, 0.0, 0.0, 0.0), dt=dt)
    k = params.n * (1.0 - params.beta)
    friction = k * run.lam_n * run.g
    c_f = equivalent_damping(run.t, run.dphi, friction, t0, t1)
    c_t = equivalent_damping(run.t, run.dphi, run.torque - params.T0, t0, t1)
    m = (run.stick_t >= t0) & np.isfinite(run.slip_slope)
    h = k * run.height[m]
    speed = params.omega0 + run.dphi_at[m]
    corr = lambda x: float(np.corrcoef(h, x)[0, 1])
    a, b = np.polyfit(run.slip_slope[m], h, 1)
    return HarmonicRun(params=params, rotation=f, sticks=run, window=(t0, t1),
                       damping_friction=c_f, damping_torque=c_t, corr_speed=corr(speed),
                       corr_accel=corr(f.derivative(run.stick_t[m])),
                       corr_slope=corr(run.slip_slope[m]), corr_delay=corr(run.tau_n_at[m]),
                       fit_slope=(float(a), float(b)))


def slow_part(t: np.ndarray, dphi: np.ndarray, period: float, dt: float) -> np.ndarray:
    """``phi'`` averaged over one axial ``period``: the part of the motion at the torsional
    frequency, without the ripple the axial stick-slip drives.  ``nan`` within one period
    of either end."""
    t = np.asarray(t, dtype=float)
    n = max(int(round(period / dt)), 1)
    slow = np.convolve(np.asarray(dphi, dtype=float), np.ones(n) / n, mode="same")
    slow[(t < t[0] + period) | (t > t[-1] - period)] = np.nan
    return slow


def slow_envelope(t: ArrayLike, slow: ArrayLike, window: float,
                  reference_from: float) -> tuple[np.ndarray, np.ndarray]:
    """The amplitude of :func:`slow_part` in consecutive windows (Figure 16's decay).

    Parameters
    ----------
    t, slow : array_like
        Times and the slow part of ``phi'`` (``nan`` where undefined).
    window : float
        Width of the windows, from ``t = 0``; Figure 16 takes four torsional periods
        ``8 pi``.
    reference_from : float
        The deviation is taken from the mean of ``slow`` over ``t >= reference_from``
        (the level the run settles to).

    Returns
    -------
    t_mid, amplitude : ndarray
        Window centres and ``max |slow - reference|`` in each window that holds a defined
        sample.
    """
    t = np.asarray(t, dtype=float)
    slow = np.asarray(slow, dtype=float)
    ref = np.nanmean(slow[t >= reference_from])
    edges = np.arange(0.0, t[-1] + 1e-9, float(window))
    mids, amps = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (t >= a) & (t < b) & np.isfinite(slow)
        if m.any():
            mids.append(0.5 * (a + b))
            amps.append(float(np.max(np.abs(slow[m] - ref))))
    return np.array(mids), np.array(amps)


def decay_rate(t: np.ndarray, amplitude: np.ndarray, lo: float = 1e-3, hi: float = 0.1) -> float:
    """Exponential rate of the amplitudes inside ``(lo, hi)``: slope of ``log(amplitude)``.

    The band leaves out the saturated start (stick-slip) and the floor the ripple of the
    axial cycle sets; ``nan`` with fewer than two amplitudes inside.
    """
    t = np.asarray(t, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    inside = (a < hi) & (a > lo)
    if inside.sum() < 2:
        return math.nan
    return float(np.polyfit(t[inside], np.log(a[inside]), 1)[0])


#: Regimes :func:`late_torsion` tells apart.
REGIMES = (Regime.ANTIRESONANCE, Regime.STICK_SLIP, Regime.OSCILLATION,
           Regime.NO_AXIAL_STICK_SLIP, Regime.BOUNCING)


def late_torsion(result: SimulationResult, last: float = 0.25, extinct: float = 0.01) -> dict:
    """What the torsional motion of a full-model run looks like over its last part.

    Parameters
    ----------
    result : SimulationResult
        A run of the full model (recorded at every step or so).
    last : float
        Fraction of the run to look at (its end).
    extinct : float
        The torsional mode counts as extinct when the amplitude of :func:`slow_part`
        over the window is below ``extinct * omega0``.

    Returns
    -------
    dict
        ``regime`` (one of :data:`REGIMES`, a :class:`~drillsim.regimes.Regime`:
        ``"antiresonance"`` -- axial stick-slip goes on, no torsional stick, torsional mode
        extinct; ``"stick_slip"`` -- torsional stick; ``"oscillation"`` -- no stick but a
        live torsional mode; ``"no_axial_stick_slip"`` -- fewer than three axial sticks in
        the window; ``"bouncing"``), ``axial_period``
        (mean time between axial sticks), ``slow_amplitude``, ``max_abs_dphi``,
        ``rms_dphi``, ``torsional_stick_fraction``, ``axial_stick_fraction``, ``mean_phi``,
        ``mean_friction`` (``lam_n <g>``), ``dominant_period`` (of ``phi'``), ``slip_up``
        (lift-offs in the whole run), ``status``.
    """
    r = result
    p = r.params
    t0 = r.t[-1] - last * (r.t[-1] - r.t[0])
    m = r.t >= t0
    period = spacing(event_times(r, "axial_stick", t0), "mean", least=3)
    out = {"status": r.status, "slip_up": sum(k == "slip_up" for _, k in r.events),
           "axial_period": period,
           "max_abs_dphi": float(np.max(np.abs(r.dphi[m]))),
           "rms_dphi": float(np.sqrt(np.mean(r.dphi[m] ** 2))),
           "torsional_stick_fraction": float(np.mean(r.mode[m] == 3)),
           "axial_stick_fraction": float(np.mean(r.mode[m] == 2)),
           "mean_phi": float(np.mean(r.phi[m])),
           "mean_friction": float(p.lam_n * np.mean(r.g[m]))}
    x = r.dphi[m] - np.mean(r.dphi[m])
    freq = np.fft.rfftfreq(x.size, r.dt)
    out["dominant_period"] = float(1.0 / freq[1 + np.argmax(np.abs(np.fft.rfft(x))[1:])])
    if math.isfinite(period):
        slow = slow_part(r.t, r.dphi, period, r.dt)[m]
        slow = slow[np.isfinite(slow)]
        out["slow_amplitude"] = float(np.max(np.abs(slow - np.mean(slow))))
    else:
        out["slow_amplitude"] = out["max_abs_dphi"]
    if r.bounced:
        regime = Regime.BOUNCING
    elif out["torsional_stick_fraction"] > 0:
        regime = Regime.STICK_SLIP
    elif not math.isfinite(period):
        regime = Regime.NO_AXIAL_STICK_SLIP
    elif out["slow_amplitude"] < extinct * p.omega0:
        regime = Regime.ANTIRESONANCE
    else:
        regime = Regime.OSCILLATION
    out["regime"] = regime
    return out


def free_run_regime(params: Params, t_end: float, last: float | None = None,
                    state0: Sequence[float] | None = None) -> dict:
    """The full model from the default state (or ``state0``), classified by :func:`late_torsion`.

    ``last`` is the fraction of the run looked at (default 1/3); the run itself is
    returned under ``"run"``.
    """
    r = simulate(params, t_end, state0=state0)
    out = late_torsion(r, last=1.0 / 3.0 if last is None else last)
    out["run"] = r
    return out


def speed_scan(omegas: np.ndarray, t_end: float = 400.0, lam: float = LAM) -> dict:
    """Where antiresonance occurs: the full model at Figure 16's parameters against ``omega0``.

    Each speed is run from two starts: the default (nominal state, ``phi'(0) = 1e-3
    omega0``) and the equilibrium (5.10) of the reduced model with the same kick (as in
    the paper's Figure 13).  Returns a dict of arrays: ``omega0``, and for each start
    ``s`` in ``("default", "equilibrium")``: ``{s}_regime``, ``{s}_slow_amplitude``,
    ``{s}_max_abs_dphi``, ``{s}_torsional_stick``.
    """
    from .torsional import equilibrium

    omegas = np.atleast_1d(np.asarray(omegas, dtype=float))
    out = {"omega0": omegas}
    for start in ("default", "equilibrium"):
        cols = {k: [] for k in ("regime", "slow_amplitude", "max_abs_dphi", "torsional_stick")}
        for om in omegas:
            p = fig16_params(float(om), lam)
            state0 = None if start == "default" else (0.0, 0.0, equilibrium(p)[0], 1e-3 * om)
            res = free_run_regime(p, t_end, last=0.25, state0=state0)
            cols["regime"].append(res["regime"])
            cols["slow_amplitude"].append(res["slow_amplitude"])
            cols["max_abs_dphi"].append(res["max_abs_dphi"])
            cols["torsional_stick"].append(res["torsional_stick_fraction"])
        for k, v in cols.items():
            out[f"{start}_{k}"] = np.array(v)
    return out


def scan_summary(scan: dict) -> dict:
    """Where :func:`speed_scan` finds antiresonance, and what surrounds it.

    Returns
    -------
    dict
        For each start ``s`` (``"default"``, ``"equilibrium"``): ``{s}`` mapping each regime
        of :data:`REGIMES` to the speeds where it was found; ``window`` (lowest and highest
        speed with antiresonance from either start, ``nan`` if none); ``below`` (speeds
        under the window in torsional stick-slip from both starts); ``coexisting`` (speeds
        where antiresonance is found from one start only).  The labels of ``scan`` may be
        those of earlier versions (``"torsional stick-slip"``, saved gallery data): they are
        read through :meth:`Regime.parse <drillsim.regimes.Regime.parse>`.
    """
    om = np.asarray(scan["omega0"], dtype=float)
    labels = {start: np.array([Regime.parse(x).value for x in scan[f"{start}_regime"]], dtype=str)
              for start in ("default", "equilibrium")}
    default, other = labels["default"], labels["equilibrium"]
    out = {start: {regime: om[labels[start] == regime] for regime in REGIMES}
           for start in ("default", "equilibrium")}
    anti = om[(default == Regime.ANTIRESONANCE) | (other == Regime.ANTIRESONANCE)]
    out["window"] = (float(anti.min()), float(anti.max())) if anti.size else (math.nan, math.nan)
    out["below"] = om[(om < anti.min()) & (default == Regime.STICK_SLIP)
                      & (other == Regime.STICK_SLIP)] if anti.size else om[:0]
    out["coexisting"] = om[(default != other) & ((default == Regime.ANTIRESONANCE)
                                                 | (other == Regime.ANTIRESONANCE))]
    return out


def slope_coefficient(slopes: np.ndarray, plateaus: np.ndarray, change: np.ndarray,
                      max_slope: float = 0.1, settled: float | None = None) -> float | None:
    """Least-squares slope of the settled plateau against the ramp's slope near zero (Figure 20).

    Fitted over the ramps with ``|slope| <= max_slope`` whose plateaus settled
    (``change < settled``; default: all).
    """
    slopes = np.asarray(slopes, dtype=float)
    keep = np.abs(slopes) <= max_slope + 1e-12
    if settled is not None:
        keep &= np.asarray(change, dtype=float) < settled
    if keep.sum() < 2:
        raise ValueError(f"slope_coefficient: {int(keep.sum())} settled ramps with |slope| <= "
                         f"{max_slope:g}; 2 needed")
    return float(np.polyfit(slopes[keep], np.asarray(plateaus, dtype=float)[keep], 1)[0])


# ----------------------------------------------------------------------------- Figure 18

def max_friction_vs_speed(params: Params, dphi: ArrayLike, **limit_cycle_kwargs) -> dict:
    """The delay-frozen axial limit cycle against the speed deviation ``phi'`` (Figure 18).

    For each ``phi'`` the fast subsystem (4.3)-(4.5) is solved by shooting
    (:func:`drillsim.axial.limit_cycle`) with the frozen delay
    ``tb_n = 2 pi sqrt(n psi) / (n (omega0 + phi'))`` -- exact for a constant speed,
    the paper's approximation ``phi' ~ 2 pi / (n tau_n) - omega0`` otherwise -- and the
    nominal ``vb0``, ``tb_n0`` and ``lam_n`` of ``params``.

    Returns
    -------
    dict of ndarray
        ``dphi``, ``tb_n``, ``max_torque`` (``n (1 - beta)`` times the cycle's maximum of
        ``lam_n gb``), ``max_friction``, ``mean_friction``, ``period`` (stretched),
        ``regime`` (``"cycle"``, ``"bouncing"`` or ``"equilibrium"``; ``nan`` values
        where there is no cycle).
    """
    dphi = np.atleast_1d(np.asarray(dphi, dtype=float))
    speed = params.omega0 + dphi
    if np.any(speed <= 0) or not np.all(np.isfinite(speed)):
        raise ValueError("dphi: omega0 + dphi must be finite and > 0 (a frozen delay needs a "
                         "turning bit)")
    tb_n = 2.0 * math.pi * params.sqrt_npsi / (params.n * speed)
    out = {k: np.full(dphi.size, np.nan) for k in ("max_friction", "mean_friction", "period")}
    regime = []
    for i, tb in enumerate(tb_n):
        try:
            lc = limit_cycle(float(tb), params.vb0, params.tb_n0, params.lam_n,
                             **limit_cycle_kwargs)
        except NoLimitCycle as exc:
            regime.append(exc.regime)
            continue
        regime.append("cycle")
        out["max_friction"][i] = lc.max_friction
        out["mean_friction"][i] = lc.mean_friction
        out["period"][i] = lc.period
    out.update(dphi=dphi, tb_n=tb_n, regime=np.array(regime),
               max_torque=params.n * (1.0 - params.beta) * out["max_friction"])
    return out


# ----------------------------------------------------------------------------- Figures 19-20

@dataclasses.dataclass(frozen=True, repr=False)
class RampRun(Display):
    """The axial dynamics under a delay ramp (Figure 19).

    Attributes
    ----------
    params : Params
    delay : callable
        The imposed delay (:func:`delay_ramp`).
    sticks : StickRun
    h0, slope, start, t_end : float
    before : float
        The last plateau before the ramp starts (``lam_n g``), the constant-delay cycle's.
    after : ndarray
        The plateaus of the sticks after the start, in order.
    settled : float
        The last of them: the plateau the ramp settles to (if it settles).
    change : float
        ``|after[-1] - after[-2]|``: how far from settled.
    """

    params: Params
    delay: object
    sticks: StickRun
    h0: float
    slope: float
    start: float
    t_end: float
    before: float
    after: np.ndarray
    settled: float
    change: float

    QUANTITIES = {
        "h0": Quantity("1", "delay before the ramp"),
        "slope": Quantity("1", "slope of the delay ramp"),
        "start": Quantity("1", "start of the ramp"),
        "t_end": Quantity("1", "end of the run"),
        "before": Quantity("1", "last plateau lam_n g before the ramp"),
        "settled": Quantity("1", "last plateau after the start"),
        "change": Quantity("1", "difference of the last two plateaus"),
        "after": Quantity("1", "plateaus lam_n g after the start", ("stick",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The run's friction plateaus and delay (:meth:`StickRun.plot`); returns the
        Figure."""
        from .drawing.results import plot_sticks

        return plot_sticks(self.sticks, fig, title=f"delay ramp of slope {self.slope:g}")


def cycle_time(params: Params, h: float) -> float:
    """About one axial cycle at the delay ``h``: ``h`` plus slip and sliding (stretched ~2.1)."""
    return h + 2.5 / params.sqrt_npsi


def ramp_run(params: Params, slope: float, *, h0: float | None = None, start: float | None = None,
             sticks: int = 8, h_min: float | None = None, du0: float | None = None,
             dt: float | None = None, max_cycles: float = 300) -> RampRun:
    """The axial dynamics under the delay ramp :func:`delay_ramp` (Figures 19-20).

    Parameters
    ----------
    params : Params
    slope : float
        Slope of the ramp, ``< 1``.
    h0 : float, optional
        Delay before the ramp; default ``tau_n0`` for ``slope >= 0`` and
        ``2.4 tau_n0`` for a decreasing ramp (room to decrease; the plateau of a
        constant delay does not depend on its value, Figure 18).
    start : float, optional
        Start of the ramp; default 16 axial cycles at ``h0``, so that the
        constant-delay limit cycle has settled (to about 1e-7).
    sticks : int
        Axial cycles to follow on the ramp (the run ends after about this many, or
        before the delay falls below ``h_min``).
    max_cycles : float
        Cap on the length of the ramp, in cycles at ``h0``: for slopes above about
        0.45 the plateaus do not settle and the stick-slip cycle fades, so the cycles
        stop lengthening as the estimate of the run's length assumes.
    h_min : float, optional
        Smallest delay a decreasing ramp reaches; default ``0.25 tau_n0``.
    du0 : float, optional
        Initial kick ``u'(0)``; default ``v0`` (the nominal state is an exact
        equilibrium for the constant delay ``tau_n0``).

    Returns
    -------
    RampRun
    """
    slope = V.checked("slope", slope, lambda v: v < 1, "slope < 1")
    if h0 is None:
        h0 = params.tau_n0 * (1.0 if slope >= 0 else 2.4)
    h_min = 0.25 * params.tau_n0 if h_min is None else h_min
    if start is None:
        start = 16.0 * cycle_time(params, h0)
    du0 = params.v0 if du0 is None else du0
    # on a ramp each cycle lasts about 1/(1 - slope) times the previous one: the stick
    # ends when the delayed instant, moving at the rate 1 - slope, has crossed a cycle
    t_end, step = start, cycle_time(params, h0)
    for _ in range(int(sticks) + 1):
        if h0 + slope * (t_end + step - start) < h_min:
            break
        t_end += step
        step /= 1.0 - slope
    t_end = min(t_end, start + max_cycles * cycle_time(params, h0))
    delay = delay_ramp(h0, slope, start)
    run = run_sticks(params, t_end, delay=delay, state0=(0.0, du0, 0.0, 0.0), dt=dt)
    before = run.height[run.stick_t < start]
    after = run.height[run.stick_t >= start]
    return RampRun(params=params, delay=delay, sticks=run, h0=float(h0), slope=float(slope),
                   start=float(start), t_end=float(t_end),
                   before=float(before[-1]) if before.size else math.nan, after=after,
                   settled=float(after[-1]) if after.size else math.nan,
                   change=float(abs(after[-1] - after[-2])) if after.size > 1 else math.nan)


def plateau_vs_slope(params: Params, slopes: ArrayLike, **ramp_kwargs) -> dict:
    """The plateau a delay ramp settles to, against its slope (Figure 20).

    Returns
    -------
    dict of ndarray
        ``slope``; ``settled`` (last plateau on the ramp, ``lam_n g``), ``change``
        (between the last two), ``first`` (first plateau on the ramp), ``before`` (the
        constant-delay plateau), ``count`` (plateaus on the ramp), and ``settled_torque``,
        ``before_torque`` in torque units ``n (1 - beta) lam_n g``.
    """
    slopes = np.atleast_1d(np.asarray(slopes, dtype=float))
    keys = ("settled", "change", "first", "before", "count")
    out = {k: np.full(slopes.size, np.nan) for k in keys}
    for i, a in enumerate(slopes):
        r = ramp_run(params, float(a), **ramp_kwargs)
        out["settled"][i], out["change"][i], out["before"][i] = r.settled, r.change, r.before
        out["first"][i] = r.after[0] if r.after.size else np.nan
        out["count"][i] = r.after.size
    k = params.n * (1.0 - params.beta)
    out.update(slope=slopes, settled_torque=k * out["settled"], before_torque=k * out["before"])
    return out
