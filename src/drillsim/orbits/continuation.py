"""Following a stick-slip orbit in a parameter: pseudo-arclength continuation on the section.

The branch is the curve of solutions ``y = (z, p)`` of ``P(z; p) = z``, with ``z`` the
section state (:mod:`drillsim.orbits.shooting`) and ``p`` one field of
:class:`~drillsim.Params`.  Each step predicts along the secant of the last two points and
corrects with Newton's method on ``P(z; p) - z = 0`` together with the pseudo-arclength
condition ``<t, y - y_pred> = 0`` (so the branch can turn at a fold).  The inner product
is ``mean(dz^2) + dp^2``; the secant is formed on the current nodes, both previous
profiles read on them.  As in :func:`~drillsim.orbits.periodic_orbit`, the nodes are
renewed from the orbit's own return until the two agree.

Step control: the step grows by 1.5 after an easy correction (at most three Newton steps)
and halves after a failure, down to ``min_step``.

What is reported (:class:`SpecialPoint`), each located by bisection on the arclength:

* ``"fold"`` -- a real multiplier crosses +1 and the parameter turns back;
* ``"branch_point"`` -- a real multiplier crosses +1 and the parameter does not turn;
* ``"period_doubling"`` -- a real multiplier crosses -1;
* ``"torus"`` -- a complex pair crosses the unit circle;
* ``"grazing"`` -- the stick vanishes (the orbit stops reaching ``Theta' = 0``): the end
  of the stick-slip branch;
* ``"bouncing"`` -- the depth of cut reaches zero on the orbit (2.19): the end too;
* ``"switching"`` -- the orbit's sequence of mode switches changes there (an axial
  event appears or vanishes: a border collision of the piecewise-smooth section map,
  which Newton's method does not cross); the branch is not followed further;
* ``"no_return"``, ``"no_convergence"`` -- the branch could not be continued for another
  reason (the run from the section no longer sticks although the stick was not small;
  Newton failed); the point is the last one computed;
* ``"bound"`` -- the parameter reached the requested bound, or left the range where the
  model is defined (``W0 <= lam``: not drilling; a negative group).

The reduced model (5.7) has a single stick-slip orbit wherever it has one (its section
map is constant), so its branch has no folds and no multipliers; only its ends are found.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from .section import NoReturn
from .shooting import (PeriodicOrbit, ShootingError, correct, finish, make_section,
                       multipliers_value, switching_pattern)

if TYPE_CHECKING:
    from collections.abc import Callable

    from matplotlib.figure import Figure

__all__ = ["PARAMETERS", "TOP_DRIVE_PARAMETERS", "SPECIAL_KINDS", "SpecialPoint", "Branch",
           "continue_orbit", "section_along"]

#: The ``Params`` fields an orbit can be followed in.
PARAMETERS = ("omega0", "W0", "lam", "beta", "psi")
#: The fields of an orbit's :class:`~drillsim.TopDrive` it can be followed in (an orbit
#: under a controlled top drive, ``docs/control.md``).
TOP_DRIVE_PARAMETERS = ("kp", "ki", "kt", "inertia")

#: The kinds of :class:`SpecialPoint`.
SPECIAL_KINDS = ("fold", "branch_point", "period_doubling", "torus", "grazing", "bouncing",
                 "switching", "no_return", "no_convergence", "bound")

#: The kinds of special point that end a branch.
ENDS = ("grazing", "bouncing", "switching", "no_return", "no_convergence", "bound")

#: A correction in at most this many Newton steps lets the step grow by 1.5; more than
#: twice as many shrink it by 0.7.
EASY_STEPS = 3

#: A stick shorter than this share of the period, at the last point before the run from
#: the section stops sticking, marks the end as grazing.
GRAZING_SHARE = 0.02


@dataclasses.dataclass(repr=False)
class SpecialPoint(Display):
    """A bifurcation or an end of a branch.

    Attributes
    ----------
    kind : str
        One of :data:`SPECIAL_KINDS`.
    value : float
        The parameter value where it was located.
    index : int
        It lies between ``branch.orbits[index]`` and ``branch.orbits[index + 1]`` (for an
        end: ``index`` is the last orbit).
    orbit : PeriodicOrbit or None
        The orbit at the located point (the last one on the branch side for an end).
    resolution : float
        Width of the interval that bisection left (in the parameter for a bifurcation;
        for an end, the smallest step tried, ``min_step``).
    detail : str
        One line: what crossed, or why the branch ends.
    """

    kind: str
    value: float
    index: int
    orbit: PeriodicOrbit | None
    resolution: float
    detail: str

    QUANTITIES = {
        "kind": Quantity("", "kind of special point"),
        "value": Quantity("1", "parameter value where it was located"),
        "index": Quantity("", "index of the orbit before it on the branch"),
        "resolution": Quantity("1", "width of the interval left by bisection"),
        "detail": Quantity("", "what crossed, or why the branch ends"),
    }


@dataclasses.dataclass(repr=False)
class Branch(Display):
    """A branch of stick-slip orbits.

    Attributes
    ----------
    parameter : str
        The ``Params`` field, or the top drive's, that varies.
    orbits : list of PeriodicOrbit
        The points, in the order computed.
    special : list of SpecialPoint
        Bifurcations and ends found, in the order met.
    runs : int
        Runs of the section map used.
    """

    parameter: str
    orbits: list
    special: list
    runs: int = 0

    def _column(self, get):
        return np.array([get(o) for o in self.orbits])

    @property
    def values(self) -> np.ndarray:
        """Parameter values of the points."""
        return self._column(lambda o: o.parameter(self.parameter))

    @property
    def period(self) -> np.ndarray:
        return self._column(lambda o: o.period)

    @property
    def dtheta_max(self) -> np.ndarray:
        return self._column(lambda o: o.dtheta_max)

    @property
    def dtheta_min(self) -> np.ndarray:
        return self._column(lambda o: o.dtheta_min)

    @property
    def stick(self) -> np.ndarray:
        return self._column(lambda o: o.stick)

    @property
    def stable(self) -> np.ndarray:
        return self._column(lambda o: o.stable)

    @property
    def leading_multiplier(self) -> np.ndarray:
        """Modulus of the leading multiplier of each point."""
        return self._column(lambda o: abs(o.leading_multiplier))

    def ends(self) -> list[SpecialPoint]:
        """The special points that end the branch."""
        return [s for s in self.special if s.kind in ENDS]

    @classmethod
    def joined(cls, backward: Branch, forward: Branch) -> Branch:
        """One branch from two followed the two ways from the same first orbit.

        ``backward`` is reversed and put before ``forward``; the special points' indices
        follow.
        """
        k = len(backward.orbits) - 1
        special = []
        for point in reversed(backward.special):
            end = point.kind in ENDS
            index = k - point.index if end else k - point.index - 1
            special.append(dataclasses.replace(point, index=index))
        for point in forward.special:
            special.append(dataclasses.replace(point, index=point.index + k))
        return cls(parameter=forward.parameter,
                   orbits=backward.orbits[:0:-1] + forward.orbits, special=special,
                   runs=backward.runs + forward.runs)

    QUANTITIES = {
        "parameter": Quantity("", "the parameter that varies"),
        "runs": Quantity("", "runs of the section map"),
        "special_points": Quantity("", "bifurcations and ends, kind@value"),
        "values": Quantity("1", "value of the varied parameter", ("point",)),
        "period": Quantity("1", "period of the orbit", ("point",)),
        "dtheta_max": Quantity("1", "largest bit speed Theta' over the period", ("point",)),
        "dtheta_min": Quantity("1", "smallest bit speed Theta' over the period", ("point",)),
        "stick": Quantity("1", "duration of the torsional stick", ("point",)),
        "stable": Quantity("", "orbit stable", ("point",)),
        "leading_multiplier": Quantity("1", "modulus of the leading Floquet multiplier",
                                       ("point",)),
    }

    @property
    def special_points(self) -> tuple:
        """The special points as ``kind@value`` strings, in the order met."""
        return tuple(f"{s.kind}@{s.value:.6g}" for s in self.special)

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The speed extremes and the period against the parameter, stable solid and
        unstable dashed (:func:`drillsim.figures.results.plot_branch`); returns the
        Figure."""
        from ..drawing.results import plot_branch

        return plot_branch(self, fig)


def section_along(orbit: PeriodicOrbit, parameter: str, **options) -> Callable[[float], object]:
    """``value -> section map`` of ``orbit``'s model at ``parameter = value``.

    ``parameter`` is one of the paper's groups (:data:`PARAMETERS`) or of the orbit's top
    drive (:data:`TOP_DRIVE_PARAMETERS`); ``options`` replace the orbit's own section
    options (e.g. ``cycles``).
    """
    base, model = orbit.params, orbit.model
    options = {**orbit.options, **options}
    if parameter in TOP_DRIVE_PARAMETERS:
        drive = options["top_drive"]
        return lambda value: make_section(
            base, model, **{**options, "top_drive": drive.replace(**{parameter: float(value)})})
    return lambda value: make_section(base.replace(**{parameter: float(value)}), model,
                                      **options)


class _Problem:
    """The section maps of one model along one parameter, and the branch coordinates.

    The pseudo-arclength condition lives in the space of a few numbers every orbit has,
    whatever its nodes: the period, the stick time and the parameter, each scaled by its
    value at the first orbit (``Q``).  So the secant and the predicted point need no
    common representation of two profiles, and the condition holds through a fold in the
    parameter (where the period and the stick still change).  For a period-``k`` orbit
    (``k > 1``) the period is replaced by its ``k`` exit spacings (each scaled by the
    period): near a period doubling they tell the doubled orbit from the orbit it was
    born from, where the period and the stick barely differ.
    """

    def __init__(self, orbit, parameter, errors=True):
        self.parameter = parameter
        self.errors = errors            # estimate the multipliers' uncertainty at each point
        self.section = section_along(orbit, parameter)
        start = self.value(orbit)
        self.scale = np.array([orbit.period] * (orbit.cycles + 1) + [abs(start) if start else 1.0])

    def value(self, orbit):
        return orbit.parameter(self.parameter)

    def coordinates(self, spacings, stick, value):
        return np.array([*spacings, stick, value]) / self.scale

    def crossing_q(self, crossing, value):
        """``Q`` of a return of the section map (its laps' spacings for ``k > 1``)."""
        spacings = [lap.period for lap in crossing.laps] if crossing.laps else [crossing.period]
        return self.coordinates(spacings, crossing.stick_time, value)

    def q(self, orbit):
        return self.coordinates(orbit.spacings, orbit.stick, self.value(orbit))


def _corrected(problem, before, last, ds, tol, multipliers):
    """The point at arclength ``ds`` (in ``Q``) from ``last`` along the secant from ``before``.

    The corrector starts from one return of ``last``'s profile at the predicted parameter
    (which puts the profile's kinks where they fall there).  Returns ``(orbit, Newton
    steps)``; raises ``NoReturn`` or ``ShootingError``.
    """
    q_a, q_b = problem.q(before), problem.q(last)
    tangent = (q_b - q_a) / np.linalg.norm(q_b - q_a)
    q_pred = q_b + ds * tangent
    p_pred = q_pred[-1] * problem.scale[-1]
    trace = None if last.profile is None else problem.section(p_pred).cross(last.profile).trace

    def constraint(crossing, value):
        return tangent @ (problem.crossing_q(crossing, value) - q_pred)

    found = correct(problem.section, trace, p_pred, constraint, tol=tol, max_iter=8)
    return finish(found, multipliers, problem.errors), found["iterations"]


def _natural(problem, guess, value, tol, multipliers):
    """The orbit at the parameter ``value`` from the orbit ``guess`` (fixed parameter)."""
    section = problem.section(value)
    trace = None if guess.profile is None else section.cross(guess.profile).trace
    found = correct(lambda v: section, trace, value, tol=tol)
    return finish(found, multipliers, problem.errors)


def _unstable_count(orbit):
    return int(np.sum(np.abs(orbit.multipliers) > 1.0))


def _crossing(a, b):
    """What crossed the unit circle between orbits ``a`` and ``b``, or None."""
    if _unstable_count(a) == _unstable_count(b):
        return None
    # the multiplier nearest the circle on the side that gained or lost one
    candidates = [mu for mu in (a.multipliers if _unstable_count(a) > _unstable_count(b)
                                else b.multipliers) if abs(mu) > 1.0]
    mu = min(candidates, key=lambda m: abs(m)) if candidates else 1.0
    if abs(np.imag(mu)) > 1e-6 * abs(mu):
        return "torus"
    return "period_doubling" if np.real(mu) < 0.0 else "fold"


def _test(kind, orbit):
    """A test function of ``kind`` at ``orbit``: its sign changes at the bifurcation."""
    mus = orbit.multipliers
    if kind == "torus":
        pair = [m for m in mus if abs(np.imag(m)) > 1e-6 * abs(m)]
        return (max(abs(m) for m in pair) if pair else 0.0) - 1.0
    if kind == "period_doubling":
        real = [np.real(m) for m in mus if abs(np.imag(m)) <= 1e-6 * abs(m)]
        return -min(real, default=0.0) - 1.0
    real = [np.real(m) for m in mus if abs(np.imag(m)) <= 1e-6 * abs(m)]
    return max(real, default=0.0) - 1.0


def continue_orbit(orbit: PeriodicOrbit, parameter: str, *, step: float = 0.05,
                   bounds: tuple[float, float] | None = None, max_points: int = 100,
                   min_step: float | None = None, max_step: float | None = None, tol: float = 1e-10,
                   multipliers: int = 6, locate: bool = True,
                   second: PeriodicOrbit | None = None,
                   multiplier_errors: bool = True) -> Branch:
    """Follow a stick-slip orbit as one parameter changes.

    Parameters
    ----------
    orbit : PeriodicOrbit
        The first point (from :func:`~drillsim.orbits.periodic_orbit`).
    parameter : str
        One of :data:`PARAMETERS`, or for an orbit under a controlled top drive one of
        :data:`TOP_DRIVE_PARAMETERS` (``continue_orbit(orbit, "kp")``: where stick-slip
        ends as the gain grows).
    step : float
        First step, in the parameter; its sign sets the direction.
    bounds : (float, float), optional
        Stop at these parameter values (the last point is computed at the bound).
    max_points : int
        Stop after this many points (the first included).
    min_step, max_step : float, optional
        Limits of the arclength step (default ``|step| / 64`` and ``8 |step|``); a branch
        end is located to ``min_step``.
    tol : float
        Newton tolerance (residual and consistency).
    multipliers : int
        Floquet multipliers computed at each point (they decide stability and the
        bifurcations; 0 disables both).
    locate : bool
        Locate folds and stability changes by bisection (else report them between the
        two points that bracket them).
    second : PeriodicOrbit, optional
        The branch's second point (the same model and ``cycles``): the branch goes on
        along the secant from ``orbit`` through it, instead of starting with a natural
        step of ``step``; ``|step|`` is then the first arclength step (in the scaled
        coordinates, as ``min_step`` and ``max_step`` are).  For a branch that is not a graph
        over the parameter where it starts, as the doubled branch at a period doubling
        (:func:`~drillsim.orbits.doubled_branch`).
    multiplier_errors : bool
        Estimate the multipliers' uncertainty at each point
        (``PeriodicOrbit.multiplier_errors``: a second Arnoldi run,
        about as many runs of the section map as the multipliers themselves); False
        leaves it NaN (the stability and the bifurcations use the multipliers only).

    Returns
    -------
    Branch
    """
    if not isinstance(orbit, PeriodicOrbit):
        raise ValueError(f"orbit must be a PeriodicOrbit, got {type(orbit).__name__}")
    if parameter in TOP_DRIVE_PARAMETERS:
        if orbit.top_drive is None:
            raise ValueError(f"parameter = {parameter!r}: a field of the top drive needs an "
                             "orbit under a controlled top drive (periodic_orbit(..., "
                             "top_drive=...)); valid values here: " + ", ".join(PARAMETERS))
    elif parameter not in PARAMETERS:
        raise ValueError(f"parameter = {parameter!r} is not valid; valid values: "
                         f"{', '.join(PARAMETERS + TOP_DRIVE_PARAMETERS)} (the last "
                         f"{len(TOP_DRIVE_PARAMETERS)} for an orbit under a top drive)")
    step = V.checked("step", step, lambda v: v != 0.0, "step != 0")
    max_points = V.integer("max_points", max_points, ge=2)
    tol = V.checked("tol", tol, lambda v: v > 0, "tol > 0")
    multipliers = multipliers_value(multipliers)
    locate = V.instance("locate", locate, bool, "True or False")
    multiplier_errors = V.instance("multiplier_errors", multiplier_errors, bool, "True or False")
    if bounds is not None:
        lo, hi = V.real_vector("bounds", bounds, 2, labels=("lo", "hi"))
    min_step = abs(step) / 64.0 if min_step is None else V.checked(
        "min_step", min_step, lambda v: 0 < v <= abs(step), f"0 < min_step <= |step| = {abs(step):g}")
    max_step = 8.0 * abs(step) if max_step is None else V.checked(
        "max_step", max_step, lambda v: v >= abs(step), f"max_step >= |step| = {abs(step):g}")
    problem = _Problem(orbit, parameter, multiplier_errors)
    start = problem.value(orbit)
    if bounds is not None:
        if not lo < hi or not lo <= start <= hi:
            raise ValueError(f"bounds = {bounds!r} must be (lo, hi) with lo < hi around the "
                             f"orbit's {parameter} = {start:g}")
    else:
        lo, hi = -math.inf, math.inf
    branch = Branch(parameter=parameter, orbits=[orbit], special=[])
    if second is not None and (not isinstance(second, PeriodicOrbit)
                               or second.cycles != orbit.cycles or second.model != orbit.model):
        raise ValueError("second must be a PeriodicOrbit of the same model and cycles as orbit")

    given = second is not None
    # the second point by a natural step, halved until it converges
    first = step
    while second is None:
        value = min(max(start + first, lo), hi)
        try:
            second = _natural(problem, orbit, value, tol, multipliers)
            break
        except (NoReturn, ShootingError, ValueError) as exc:
            first *= 0.5
            if abs(first) < min_step:
                _end(branch, problem, exc, orbit, 0, min_step, math.copysign(1.0, step))
                return branch
    branch.orbits.append(second)
    branch.runs += orbit.evaluations + second.evaluations
    # arclength steps in the scaled branch coordinates Q
    min_ds, max_ds = min_step / problem.scale[-1], max_step / problem.scale[-1]
    ds = float(np.linalg.norm(problem.q(second) - problem.q(orbit))) if not given else \
        abs(step) / problem.scale[-1]
    while len(branch.orbits) < max_points:
        before, last = branch.orbits[-2], branch.orbits[-1]
        if not lo < problem.value(last) < hi:
            branch.special.append(SpecialPoint("bound", problem.value(last),
                                               len(branch.orbits) - 1, last, 0.0,
                                               f"{parameter} reached the bound"))
            _classify(branch)
            return branch
        try:
            new, iterations = _corrected(problem, before, last, ds, tol, multipliers)
        except (NoReturn, ShootingError, ValueError) as exc:
            ds *= 0.5
            if ds < min_ds:
                direction = math.copysign(1.0, problem.value(last) - problem.value(before))
                _end(branch, problem, exc, last, len(branch.orbits) - 1, min_step, direction)
                _classify(branch)
                return branch
            continue
        branch.runs += new.evaluations
        value = problem.value(new)
        if not lo <= value <= hi:
            bound = hi if value > hi else lo
            try:
                new = _natural(problem, last, bound, tol, multipliers)
            except (NoReturn, ShootingError, ValueError):
                ds *= 0.5
                continue
        _detect(branch, problem, before, last, new, ds, tol, multipliers, locate, min_ds)
        branch.orbits.append(new)
        if iterations <= EASY_STEPS:
            ds = min(1.5 * ds, max_ds)
        elif iterations > 2 * EASY_STEPS:
            ds = max(0.7 * ds, min_ds)
    _classify(branch)
    return branch


def _detect(branch, problem, before, last, new, ds, tol, multipliers, locate, min_ds):
    """Record a multiplier crossing between ``last`` and ``new``, or a turn at ``last``.

    A real multiplier crossing +1 is recorded as a ``"fold"`` here and told apart from a
    branch point by :func:`_classify` once the branch is known (the parameter turns
    within a step of the crossing, or not).
    """
    kind = _crossing(last, new) if multipliers else None
    index = len(branch.orbits) - 1
    if kind is None:
        turned = (problem.value(last) - problem.value(before)) * \
            (problem.value(new) - problem.value(last)) < 0.0
        if turned:
            branch.special.append(SpecialPoint(
                "fold", problem.value(last), index, last,
                abs(problem.value(new) - problem.value(before)),
                "the parameter turns at this point of the branch (no multiplier crossing "
                "seen)"))
        return
    if not locate:
        value = 0.5 * (problem.value(last) + problem.value(new))
        branch.special.append(SpecialPoint(kind, value, index, None,
                                           abs(problem.value(new) - problem.value(last)),
                                           "between two points of the branch"))
        return
    # bisection on the arclength from `last` towards `new`, on the test function
    f_lo = _test(kind, last)
    lo, hi = 0.0, ds
    lo_orbit, hi_orbit = last, new
    while hi - lo > min_ds:
        mid = 0.5 * (lo + hi)
        try:
            orbit, _ = _corrected(problem, before, last, mid, tol, multipliers)
        except (NoReturn, ShootingError, ValueError):
            break
        branch.runs += orbit.evaluations
        if np.sign(_test(kind, orbit)) == np.sign(f_lo):
            lo, lo_orbit = mid, orbit
        else:
            hi, hi_orbit = mid, orbit
    a, b = problem.value(lo_orbit), problem.value(hi_orbit)
    crossing = [m for m in hi_orbit.multipliers if abs(m) > 1.0] or list(hi_orbit.multipliers[:1])
    detail = "multiplier " + ", ".join(f"{complex(m):.6g}" for m in crossing[:2])
    branch.special.append(SpecialPoint(kind, 0.5 * (a + b), index, hi_orbit, abs(b - a), detail))


def _classify(branch):
    """Folds against branch points, once the whole branch is known.

    A multiplier crossing +1 is a fold when the parameter there is an extremum: the
    points on either side of it both lie on the same side of its value, to the
    bisection's resolution (a branch point has them on both sides).  A turn of the parameter with no crossing within two points
    stays a fold (found without the multipliers); one next to a crossing is that fold.
    """
    values = branch.values
    crossings = [s for s in branch.special if s.kind == "fold" and s.detail.startswith("multiplier")]
    kept = []
    for point in branch.special:
        if point.kind == "fold" and point.detail.startswith("multiplier"):
            i = point.index
            pair = values[[i, min(i + 1, values.size - 1)]]
            slack = max(point.resolution, 1e-12 * abs(point.value))
            turning = pair.max() <= point.value + slack or pair.min() >= point.value - slack
            kept.append(point if turning else dataclasses.replace(point, kind="branch_point"))
        elif point.kind == "fold":
            if not any(abs(c.index - point.index) <= 2 for c in crossings):
                kept.append(point)
        else:
            kept.append(point)
    branch.special[:] = kept


def _end(branch, problem, exc, last, index, min_step, direction):
    """Record why the branch ends after ``last``."""
    if isinstance(exc, ValueError):
        kind = "bound"      # the parameter left the range where the model is defined
    elif isinstance(exc, NoReturn) and exc.reason == "bounced":
        kind = "bouncing"
    elif isinstance(exc, NoReturn) and exc.reason == "no_stick" and \
            last.stick < GRAZING_SHARE * last.period:
        kind = "grazing"
    else:
        kind = "no_return" if isinstance(exc, NoReturn) else "no_convergence"
        # does the orbit switch modes differently just beyond?
        mine = last.switches
        try:
            beyond = problem.section(problem.value(last) + direction * min_step).cross(
                last.profile)
            theirs = switching_pattern(beyond.events)
        except (NoReturn, ShootingError, ValueError):
            theirs = mine
        if theirs != mine:
            kind = "switching"
            exc = (f"the orbit's axial switches change (from {len(mine)} to {len(theirs)} per "
                   f"cycle{'' if len(mine) != len(theirs) else ', in another order'})")
    detail = f"{exc} (last stick {last.stick:.3g} of period {last.period:.4g})"
    branch.special.append(SpecialPoint(kind, problem.value(last), index, last, min_step, detail))
