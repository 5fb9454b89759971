"""Periodic stick-slip orbits by shooting on the torsional stick exit, and their multipliers.

A stick-slip orbit of the full model is a fixed point of the return map ``P`` on the
stick exit (:mod:`drillsim.orbits.section`), whose state is the bottom-hole profile over
one blade spacing.  Newton's method varies the profile as a
:class:`~drillsim.orbits.profile.Profile`: its kinks' angles, and ``X`` and ``X'`` at
nodes that sit at the kinks and at fixed fractions between them.  The return is written
by the integrator as a :class:`~drillsim.orbits.profile.Trace` and read back on the same
pieces and fractions, so ``z -> P(z)`` is a map of the unknowns to themselves, smooth
while the number of kinks in the window stays the same.  The nodes are first those of
the start (a simulation's trace, or the continuation's predictor); once Newton has
converged they are replaced by the anchors of the orbit's own return and Newton runs
again, until the two agree: then the history given to the integrator is exactly the past
it writes.

Newton's steps are solved by GMRES with products by finite differences of ``P`` (one run
each, :mod:`drillsim.orbits.krylov`) rather than by variational equations with saltation
at the switches: the products go through the same discrete map whose fixed point is
sought, so Newton's residual and its Jacobian are consistent, and no second integrator
of the linearised delay equation across every kind of switch is needed.  The map has only a few non-negligible
eigenvalues -- the torsional stick zeroes both rates every cycle and the axial sticks
most of the profile's variations -- so a step costs a handful of runs, where a dense
Jacobian would cost one per unknown (several hundred).  The Floquet multipliers are the
eigenvalues of the same Jacobian, its leading ones by Arnoldi's method.  Below a
relative difference step of about ``1e-8`` the products see the integrator's own
non-smoothness (an event moving across a grid point); the step used is ``1e-6``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from ..control.top_drive import TopDrive
from ..events import Model, Status
from ..model import simulate
from ..params import Params
from ..torsional.law import CUTOFFS
from ..torsional.reduced import LAWS
from ..result import SimulationResult
from ..string.reduction import Reduction
from ..string.system import StringSystem
from .krylov import difference_quotient, leading_eigenvalues, newton_krylov
from .measure import speed_extrema
from .profile import Profile, StructureChange, Trace
from .section import MAX_CYCLES, MODELS, FullSection, IteratedSection, NoReturn, ReducedSection

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from matplotlib.figure import Figure
    from ..events import Event

__all__ = ["PeriodicOrbit", "periodic_orbit", "ShootingError", "make_section", "correct",
           "finish", "floquet_multipliers", "settle", "switching_pattern", "FD_SCALE"]

#: Difference step of the Jacobian products, relative to the scale of the unknowns.
FD_SCALE = 1e-6
#: Rounds of Newton's method on a renewed structure before giving up.
MAX_ROUNDS = 8
#: A period-k orbit's record runs this share of a period past its last exit.
PAST_THE_EXIT = 1e-6
#: Plain iterations of the map before Newton, from a simulation's guess: until successive
#: profiles differ by less than this ...
SETTLE_TOL = 1e-5
#: ... or this many have been run.
SETTLE_STEPS = 40

class ShootingError(RuntimeError):
    """Newton's method did not converge to a periodic orbit on the section."""


@dataclasses.dataclass(repr=False)
class PeriodicOrbit(Display):
    """A stick-slip periodic orbit and its stability.

    Attributes
    ----------
    params : Params
    model : str
        ``"full"`` or ``"reduced"``.
    dt : float
        Step of the integrator.
    period : float
        Time from a torsional stick exit to the same exit one period later (``cycles``
        exits on).
    stick, slip : float
        Durations of the torsional sticks and of the slips in one period (summed over
        its ``cycles`` sticks).
    dtheta_max, dtheta_min : float
        Extremes of ``Theta'`` over the period (refined between samples,
        :func:`~drillsim.orbits.measure.speed_extrema`); ``dtheta_min = 0`` (the stick).
    amplitude : float
        ``(dtheta_max - dtheta_min) / 2``.
    residual : float
        Max-norm of ``P(z) - z`` on the section at the returned orbit (0 for the
        reduced model, whose section state is fixed).
    multipliers : ndarray of complex
        The leading Floquet multipliers (eigenvalues of the section map's Jacobian), by
        decreasing modulus; empty for the reduced model (its section map is constant,
        so all its multipliers are 0).
    multiplier_errors : ndarray
        Their uncertainty: the distance to the nearest value of a second Arnoldi run from
        another starting vector (:func:`floquet_multipliers`); NaN where it was not
        estimated (the points of a branch followed with ``multiplier_errors=False``).
    stable : bool
        All multipliers inside the unit circle.
    iterations, evaluations : int
        Newton steps and runs of the section map used.
    mean_rate_of_penetration : float
        ``<X'>`` over the period, ``(X(T) - X(0)) / T`` (full model; NaN for the reduced).
    profile : Profile or None
        The state on the section, as Newton solved for it (full model).
    trace : Trace or None
        The same state as the integrator writes it at the end of the period (full model).
    orbit : SimulationResult
        One period from the stick exit to the next, recorded at every step: the second
        period of a run from the section state, so that the integrator knows all of the
        orbit's past (its clock runs from ``period`` to ``2 period``).  For ``cycles > 1``
        it holds the period's ``cycles`` exits and ends ``PAST_THE_EXIT`` of a period
        after the last.
    switches : tuple of str
        The axial mode switches of one period, in order (``axial_stick``, ``slip_down``,
        ``slip_up``): the orbit's switching pattern.
    options : dict
        The section's options (``dt`` as given, or None for the default; the reduced
        model's ``law`` and ``cutoff``; ``cycles``), so that the orbit can be followed.
    cycles : int
        Torsional stick exits per period: the orbit is a fixed point of the section map
        iterated ``cycles`` times (period-``cycles`` stick-slip).
    spacings, sticks : ndarray, shape (cycles,)
        The time from each stick exit of the period to the next, and the stick that ends
        each of these laps, in order (``spacings`` sums to ``period``).
    """

    params: Params
    model: str
    dt: float
    period: float
    stick: float
    slip: float
    dtheta_max: float
    dtheta_min: float
    amplitude: float
    residual: float
    multipliers: np.ndarray
    multiplier_errors: np.ndarray
    stable: bool
    iterations: int
    evaluations: int
    mean_rate_of_penetration: float
    profile: Profile | None
    trace: Trace | None
    orbit: SimulationResult
    switches: tuple = ()
    options: dict = dataclasses.field(default_factory=dict)
    cycles: int = 1
    spacings: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))
    sticks: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))

    @property
    def leading_multiplier(self) -> complex:
        """The multiplier of largest modulus (0 when there is none)."""
        return self.multipliers[0] if self.multipliers.size else 0.0

    @property
    def top_drive(self) -> TopDrive | None:
        """The controlled top drive the orbit is under (``None``: the paper's stiff drive)."""
        return self.options.get("top_drive")

    def parameter(self, name: str) -> float:
        """The value of ``name`` on this orbit: a field of its ``params``, or of its
        :attr:`top_drive` (``"kp"``, ``"ki"``, ``"kt"``, ``"inertia"``)."""
        if name in ("kp", "ki", "kt", "inertia") and self.top_drive is not None:
            return float(getattr(self.top_drive, name))
        return float(getattr(self.params, name))

    QUANTITIES = {
        "model": Quantity("", "model of the orbit"),
        "period": Quantity("1", "period, stick exit to stick exit"),
        "stick": Quantity("1", "duration of the torsional stick"),
        "slip": Quantity("1", "duration of the slip"),
        "dtheta_max": Quantity("1", "largest bit speed Theta' over the period"),
        "dtheta_min": Quantity("1", "smallest bit speed Theta' over the period"),
        "amplitude": Quantity("1", "half the range of the bit speed"),
        "leading_multiplier": Quantity("1", "Floquet multiplier of largest modulus"),
        "stable": Quantity("", "all multipliers inside the unit circle"),
        "residual": Quantity("1", "max-norm of P(z) - z on the section"),
        "mean_rate_of_penetration": Quantity("1", "mean axial speed <X'> over the period"),
        "dt": Quantity("1", "step of the integrator"),
        "iterations": Quantity("", "Newton steps"),
        "evaluations": Quantity("", "runs of the section map"),
        "switches": Quantity("", "axial mode switches of one period, in order"),
        "multipliers": Quantity("1", "leading Floquet multipliers", ("multiplier",)),
        "multiplier_errors": Quantity("1", "uncertainty of the multipliers", ("multiplier",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The bit speed over one period and the orbit in the plane ``(phi, Theta')``
        (:func:`drillsim.figures.results.plot_periodic_orbit`); returns the Figure."""
        from ..drawing.results import plot_periodic_orbit

        return plot_periodic_orbit(self, fig)


def make_section(params: Params, model: str = "full", dt: float | None = None,
                 law: str = "analytical", cutoff: str = "omega_s",
                 cycles: int = 1, top_drive: TopDrive | None = None,
                 string: StringSystem | Reduction | None = None
                 ) -> FullSection | ReducedSection | IteratedSection:
    """The section map of ``model`` for ``params``, iterated ``cycles`` times.

    ``law``, ``cutoff``: reduced model only; ``cycles > 1``, ``top_drive``, ``string``:
    full model only (the reduced model's map is constant, so its only orbit crosses the section once
    per period).
    """
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    model = V.member("model", model, MODELS)
    V.choice("law", law, LAWS)
    V.choice("cutoff", cutoff, CUTOFFS)
    if model == Model.FULL and (law, cutoff) != ("analytical", "omega_s"):
        raise ValueError(f"law = {law!r} and cutoff = {cutoff!r} are options of the reduced "
                         "model; the full model has no law to choose (give model='reduced', "
                         "or leave them out)")
    if not params.drilling:
        raise ValueError(f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill, "
                         "there is no stick-slip orbit")
    if isinstance(cycles, bool) or not isinstance(cycles, (int, np.integer)) or \
            not 1 <= cycles <= MAX_CYCLES:
        raise ValueError(f"cycles must be an integer in [1, {MAX_CYCLES}], got {cycles!r}")
    cycles = int(cycles)
    if cycles > 1 and model != Model.FULL:
        raise ValueError(f"cycles = {cycles} needs model = 'full': the reduced model's section "
                         "map is constant, its only orbit has one stick per period")
    if top_drive is not None:
        V.instance("top_drive", top_drive, TopDrive, "a drillsim.TopDrive or None")
        if model != Model.FULL:
            raise ValueError("top_drive needs model = 'full' (the reduced model (5.7) has no "
                             "string to drive)")
    if string is not None:
        V.instance("string", string, (StringSystem, Reduction),
                   "a drillsim.string.StringSystem, a Reduction or None")
        if model != Model.FULL:
            raise ValueError("string needs model = 'full' (the reduced model (5.7) has the "
                             "paper's lumped string)")
        if not isinstance(string, StringSystem):
            string = StringSystem.of(string)
    if dt is not None:
        dt = V.checked("dt", dt, lambda v: 0 < v < params.tau_n0 / 4,
                       f"0 < dt < tau_n0/4 = {params.tau_n0 / 4:.6g}")
    if model == Model.FULL:
        section = FullSection(params, dt, top_drive, string)
        if cycles > 1:
            section = IteratedSection(section, cycles)
    else:
        section = ReducedSection(params, dt, law=law, cutoff=cutoff)
    section.options = {"dt": dt, "law": law, "cutoff": cutoff, "cycles": cycles,
                       "top_drive": top_drive, "string": string}
    return section


class FixedNodes:
    """``z -> P(z)`` on the structure of ``nodes`` (its pieces' count and fractions)."""

    def __init__(self, section, nodes):
        self.section = section
        self.nodes = nodes
        self.runs = 0

    def __call__(self, z):
        self.runs += 1
        crossing = self.section.cross(self.nodes.with_unknowns(z))
        return Profile.read(crossing.trace, like=self.nodes).unknowns()


def settle(section: FullSection, trace: Trace, tol: float = SETTLE_TOL,
           max_steps: int = SETTLE_STEPS) -> tuple:
    """Iterate the section map from ``trace`` (the attractor's own pull) until it settles.

    Successive returns are compared on the same structure; stops when they differ by
    less than ``tol`` (max-norm), or after ``max_steps`` runs.  Returns the last trace
    and the number of runs.  Used before Newton's method from a simulation's guess,
    where the axial pattern carved in the profile may still be drifting.
    """
    for step in range(1, max_steps + 1):
        profile = Profile.read(trace)
        trace = section.cross(profile).trace
        try:
            change = np.max(np.abs(Profile.read(trace, like=profile).unknowns()
                                   - profile.unknowns()))
        except StructureChange:
            change = math.inf
        if change < tol:
            return trace, step
    return trace, max_steps


def correct(section_at: Callable, trace: Trace | None, value: float,
            constraint: Callable | None = None, tol: float = 1e-10, max_iter: int = 10) -> dict:
    """Newton's method on the section from the state ``trace``.

    Parameters
    ----------
    section_at : callable
        ``value -> section map`` (:class:`~drillsim.orbits.section.FullSection` or
        :class:`~drillsim.orbits.section.ReducedSection`).
    trace : Trace or None
        The start (None: the reduced model, whose section state is fixed).  Its own
        kinks and anchors give the structure of the unknowns.
    value : float
        The parameter value (fixed without a ``constraint``, the start with one).
    constraint : callable, optional
        ``(crossing, value) -> float``: with it the parameter is an unknown too and this
        scalar equation is added (the continuation's pseudo-arclength condition).
    tol, max_iter
        Newton's tolerance on the max-norm of the residual, and steps per round.

    Returns
    -------
    dict
        ``profile`` (the section state), ``value``, ``crossing`` (its return),
        ``section``, ``residual``, ``iterations``, ``runs``.

    Raises
    ------
    ShootingError
        When Newton does not converge, or the number of kinks does not settle.
    NoReturn
        When the run from the start does not come back to the section.
    """
    free = constraint is not None
    iterations = runs = 0
    for _ in range(MAX_ROUNDS):
        nodes = None if trace is None else Profile.read(trace)
        counter = [0]
        last = {}

        def residual(y, nodes=nodes):
            z, v = (y[:-1], y[-1]) if free else (y, value)
            counter[0] += 1
            crossing = section_at(v).cross(None if nodes is None else nodes.with_unknowns(z))
            last.update(y=np.array(y), value=v, crossing=crossing)
            r = np.zeros(0) if nodes is None else \
                Profile.read(crossing.trace, like=nodes).unknowns() - z
            return np.append(r, constraint(crossing, v)) if free else r

        z0 = np.zeros(0) if nodes is None else nodes.unknowns()
        try:
            found = newton_krylov(residual, np.append(z0, value) if free else z0, tol=tol,
                                  max_iter=max_iter, fd_scale=FD_SCALE,
                                  step_errors=(NoReturn,))
        except (StructureChange, NoReturn) as exc:
            # a return (or a difference product) changed the number of kinks in the window,
            # or moved one past the window's start: go on from the last return, on its own
            # structure
            runs += counter[0]
            if not last or isinstance(exc, NoReturn) and exc.reason != "invalid":
                raise
            trace, value = last["crossing"].trace, last["value"]
            continue
        iterations += found.iterations
        runs += counter[0]
        if not found.converged:
            raise ShootingError(f"Newton's method on the stick exit section did not converge: "
                                f"residual {found.norm:.3e} after {found.iterations} steps "
                                f"(history {', '.join(f'{h:.1e}' for h in found.history)})")
        z, v = (found.x[:-1], found.x[-1]) if free else (found.x, value)
        section = section_at(v)
        solution = None if nodes is None else nodes.with_unknowns(z)
        if np.array_equal(last["y"], found.x):
            crossing = last["crossing"]     # Newton's last evaluation was at its solution
        else:
            crossing = section.cross(solution)
            runs += 1
        if nodes is None or _consistent(solution, crossing.trace):
            return dict(profile=solution, value=v, crossing=crossing, section=section,
                        residual=found.norm, iterations=iterations, runs=runs)
        trace, value = crossing.trace, v
    raise ShootingError(f"the nodes did not settle on the orbit's own anchors in {MAX_ROUNDS} "
                        "rounds of Newton's method")


#: Nodes are the orbit's own anchors when their times agree to this (relative to dt).
CONSISTENT = 1e-6


def _consistent(solution, returned):
    """Whether the nodes ``solution`` sits on are the anchors of its own return ``returned``.

    Then the history given to the integrator is the past it writes, exactly; otherwise
    the nodes are those of another trace (the guess, or the continuation's predictor) and
    the representation is only accurate to the order of the integrator's history.
    """
    own = Profile.read(returned)
    return (own.size == solution.size and own.kink_count == solution.kink_count
            and bool(np.max(np.abs(own.times - solution.times)) < CONSISTENT * returned.dt))


def floquet_multipliers(mapping: Callable[[np.ndarray], np.ndarray], z: np.ndarray,
                        count: int = 6, value: np.ndarray | None = None,
                        errors: bool = True) -> tuple:
    """Leading eigenvalues of the Jacobian of ``mapping`` (``z -> P(z)``) at its fixed point ``z``.

    Arnoldi's method is run twice, from two random vectors; the values of the first run
    are returned with, as their error, the distance to the nearest value of the second
    (the finite differences make the products inexact, so the two Krylov spaces give
    slightly different Ritz values, and their spread measures it).  ``value`` is
    ``mapping(z)`` when it is known already (one run fewer).  With ``errors=False`` the
    second run is not made (about half the runs) and the errors are NaN.
    """
    value = mapping(z) if value is None else value

    def product(v):
        return difference_quotient(mapping, z, value, v, FD_SCALE)

    steps = min(z.size, count + 6)
    first, _ = leading_eigenvalues(product, z.size, count=count, steps=steps, seed=1)
    if not errors:
        return first, np.full(first.size, np.nan)
    second, _ = leading_eigenvalues(product, z.size, count=count + 2, steps=steps, seed=2)
    spread = np.array([np.min(np.abs(second - mu)) for mu in first]) if second.size else \
        np.full(first.size, np.inf)
    return first, spread


def _guess_trace(section, guess, transient):
    """A trace on the section from a guess of any accepted kind, and whether to settle it."""
    if isinstance(guess, PeriodicOrbit):
        if guess.profile is None:
            raise ValueError("guess: a reduced-model orbit has no profile to start the full "
                             "model from")
        # one return at these parameters puts the kinks where they now fall
        return section.cross(guess.profile).trace, False
    if isinstance(guess, Trace):
        return guess, False
    if isinstance(guess, SimulationResult):
        run = guess
    elif guess is None:
        base = section.section if isinstance(section, IteratedSection) else section
        run = simulate(section.params, t_end=transient, dt=section.dt, record_every=0,
                       top_drive=base.top_drive, string=base.string)
        if run.status != Status.FINISHED:
            raise NoReturn("bounced" if run.bounced else "failed",
                           f"the transient run from the default start ended early: "
                           f"{run.message}", run.t_final)
    else:
        raise ValueError("guess must be None, a SimulationResult, a Trace or a PeriodicOrbit, "
                         f"got {type(guess).__name__}")
    return section.first_crossing(run).trace, True


def periodic_orbit(params: Params, guess: SimulationResult | Trace | PeriodicOrbit | None = None, *,
                   model: str = "full", dt: float | None = None, tol: float = 1e-10,
                   transient: float = 100.0, max_iter: int = 10, multipliers: int = 6,
                   law: str = "analytical", cutoff: str = "omega_s",
                   cycles: int = 1, top_drive: TopDrive | None = None,
                   string: StringSystem | Reduction | None = None) -> PeriodicOrbit:
    """The stick-slip periodic orbit of the full or the reduced model, with its stability.

    Parameters
    ----------
    params : Params
    guess : None, SimulationResult, Trace or PeriodicOrbit
        Where Newton starts (full model): ``None`` runs ``transient`` time units from the
        default start and takes the next stick exit; a result is continued to its next
        stick exit; in both cases the map is first iterated until the profile settles
        (:func:`settle`).  An orbit (e.g. at a nearby parameter value) or a trace is
        used as it is.  Ignored for the reduced model.
    model : {"full", "reduced"}
        The full model (2.10)-(2.12) or the reduced model (5.7).
    dt : float, optional
        Step of the integrator (default :func:`drillsim.default_dt`).
    tol : float
        Newton stops when ``max |P(z) - z| < tol``.
    transient : float
        Length of the run that makes the default guess.
    max_iter : int
        Newton steps per round.
    multipliers : int
        How many Floquet multipliers to compute (0: none, and ``stable`` is then True).
    law, cutoff : str
        The reduced model's law and cutoff (:func:`drillsim.torsional.simulate`).
    cycles : int
        Torsional stick exits per period (full model): the orbit is sought as a fixed
        point of the section map iterated ``cycles`` times (period-``cycles``
        stick-slip, e.g. 2 where a long run's stick-exit spacing alternates between two
        values; :attr:`~drillsim.orbits.Attractor.cycles` measures it), and its
        multipliers are those of the iterated map.
    top_drive : TopDrive, optional
        The full model under a controlled top drive (``docs/control.md``); its speed
        and the controller's integral at the exit join the section state.  A
        simulation given as ``guess`` must have been run with the same drive.
    string : drillsim.string.StringSystem or Reduction, optional
        The full model's bit on the string resolved along its length (``docs/string.md``,
        the stiff top; ``docs/orbits.md``, "On the resolved string"): its kept modes'
        coordinates and rates at the exit join the section state.  A simulation given as
        ``guess`` must have been run on the same string.

    Returns
    -------
    PeriodicOrbit

    Raises
    ------
    NoReturn
        The run from the section did not stick again (no stick-slip orbit here, or the
        guess is not near one) or bounced.
    ShootingError
        Newton's method did not converge.
    ValueError
        For invalid arguments.
    """
    section = make_section(params, model, dt, law, cutoff, cycles, top_drive, string)
    tol = V.checked("tol", tol, lambda v: v > 0, "tol > 0")
    transient = V.checked("transient", transient, lambda v: v > 0, "transient > 0")
    max_iter = V.integer("max_iter", max_iter, ge=1)
    multipliers = multipliers_value(multipliers)
    if model == Model.REDUCED:
        return finish(correct(lambda v: section, None, 0.0), 0)
    trace, from_simulation = _guess_trace(section, guess, transient)
    settled = 0
    if from_simulation:
        trace, settled = settle(section, trace)
    found = correct(lambda v: section, trace, 0.0, tol=tol, max_iter=max_iter)
    found["runs"] += settled
    return finish(found, multipliers)


#: The most Floquet multipliers computed (each costs about one run of the section map).
MAX_MULTIPLIERS = 64


def multipliers_value(value: int) -> int:
    """The number of Floquet multipliers asked for: an integer ``0 <= m <= 64``."""
    return V.integer("multipliers", value, ge=0, le=MAX_MULTIPLIERS)


def finish(found: dict, multipliers: int, errors: bool = True) -> PeriodicOrbit:
    """The :class:`PeriodicOrbit` of what :func:`correct` found (multipliers at fixed
    parameters; their uncertainty unless ``errors`` is False, :func:`floquet_multipliers`)."""
    section, profile, crossing = found["section"], found["profile"], found["crossing"]
    runs = found["runs"]
    if multipliers and profile is not None:
        mapping = FixedNodes(section, profile)
        # the return at the solution is the mapping's value there
        values, spread = floquet_multipliers(
            mapping, profile.unknowns(), multipliers,
            Profile.read(crossing.trace, like=profile).unknowns(), errors)
        runs += mapping.runs
    else:
        values, spread = np.zeros(0, dtype=complex), np.zeros(0)
    period = crossing.period
    end = crossing.stick
    laps = crossing.laps or (crossing,)
    if len(laps) == 1:
        orbit = end.continue_to(t_end=end.t_final + 2.0 * period, stop_on=("torsional_slip",),
                                record_every=1)
    else:
        # through all the period's exits, a hair past the last (which the orbit's residual
        # places to ~1e-9), so that the record holds it
        orbit = end.continue_to(t_end=end.t_final + (1.0 + PAST_THE_EXIT) * period,
                                stop_on=(), record_every=1)
    high, low = speed_extrema(orbit)
    params = section.params
    if section.model == Model.FULL:
        rop = params.v0 + (orbit.u[-1] - orbit.u[0]) / (orbit.t_final - orbit.t_start)
    else:
        rop = math.nan
    return PeriodicOrbit(
        params=params, model=section.model, dt=section.dt, period=period,
        stick=crossing.stick_time, slip=period - crossing.stick_time, dtheta_max=high,
        dtheta_min=low, amplitude=0.5 * (high - low), residual=float(found["residual"]),
        multipliers=values, multiplier_errors=spread,
        stable=bool(np.all(np.abs(values) < 1.0)), iterations=found["iterations"],
        evaluations=runs, mean_rate_of_penetration=float(rop), profile=profile,
        trace=crossing.trace, orbit=orbit, switches=switching_pattern(crossing.events),
        options=dict(section.options), cycles=len(laps),
        spacings=np.array([lap.period for lap in laps]),
        sticks=np.array([lap.stick_time for lap in laps]))


#: The axial mode switches of :func:`switching_pattern`.
AXIAL_SWITCHES = ("axial_stick", "slip_down", "slip_up")


def switching_pattern(events: Sequence[Event]) -> tuple:
    """The axial mode switches of a list of events, in order."""
    return tuple(kind for _, kind in events if kind in AXIAL_SWITCHES)
