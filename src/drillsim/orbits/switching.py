"""Branch switching at a period doubling: from a period-``k`` branch onto the period-``2k`` one.

At a period doubling of a period-``k`` stick-slip orbit (``k`` stick exits per period) a
real multiplier of the iterated section map ``P^k`` crosses -1, with the eigenvector
``v``.  The doubled orbits born there are fixed points of ``P^{2k}`` of the form
``z = z* + a v + O(a^2)``, at parameters ``p - p* = O(a^2)``: for ``P^{2k}`` the point is a
pitchfork, since the period-``k`` orbit is a fixed point of ``P^{2k}`` too.  So Newton's
method at a fixed parameter from ``z* + a v`` may fall back onto the period-``k`` orbit.
Instead the parameter is left free and the amplitude is fixed by a number every doubled
orbit has and the period-``k`` orbit has not: the difference of the spacings of the
exits ``1`` and ``k + 1`` of the period, ``D = T_1 - T_{k+1}`` (0 on the period-``k``
orbit, proportional to ``a`` on the doubled one -- the alternation of the stick-exit
spacing that long runs show).  Newton solves ``P^{2k}(z; p) = z``, ``D = D_0`` from
``(z* + a v, p*)``, ``D_0`` the value at the start (:func:`double_period`).  The
doubled branch is followed away from the point by :func:`~drillsim.orbits.continue_orbit`
from two such orbits, at ``a`` and ``2 a`` (:func:`doubled_branch`): near the point the
branch is ``p - p* = c D^2``, not a graph over ``p`` and, with ``c`` small, nearly
vertical, so the continuation starts along their secant (in coordinates that hold the
exit spacings, hence ``D``).  Its own period doublings lead on down a cascade.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validation as V
from .continuation import Branch, SpecialPoint, continue_orbit, section_along
from .krylov import difference_quotient, eigenvector_near
from .section import MAX_CYCLES
from .shooting import (FD_SCALE, FixedNodes, PeriodicOrbit, ShootingError, correct, finish,
                       make_section)

__all__ = ["double_period", "doubled_branch", "CRITICAL_SLACK"]

#: The critical multiplier found at the point must be within this of -1.
CRITICAL_SLACK = 0.1


def _doubling(branch, point):
    if not isinstance(branch, Branch):
        raise ValueError(f"branch must be a Branch, got {type(branch).__name__}")
    if point is None:
        doublings = [s for s in branch.special if s.kind == "period_doubling"]
        if not doublings:
            raise ValueError("the branch has no period doubling to switch at")
        point = doublings[0]
    if not isinstance(point, SpecialPoint) or point.kind != "period_doubling":
        raise ValueError("point must be a SpecialPoint of kind 'period_doubling'")
    if point.orbit is None or point.orbit.profile is None:
        raise ValueError("the period doubling has no located orbit to switch from (continue "
                         "with locate=True, full model)")
    return point


def double_period(branch: Branch, point: SpecialPoint | None = None, *,
                  amplitude: float = 0.02, tol: float = 1e-10,
                  multipliers: int = 6) -> PeriodicOrbit:
    """The orbit of twice the period near a period doubling of ``branch``.

    Parameters
    ----------
    branch : Branch
        A branch of period-``k`` orbits (:func:`~drillsim.orbits.continue_orbit`).
    point : SpecialPoint, optional
        One of its ``"period_doubling"`` points (default: the first).
    amplitude : float
        Size of the start's step along the critical eigenvector, relative to the rms
        of the section state's unknowns.
    tol : float
        Newton's tolerance.
    multipliers : int
        Floquet multipliers of the doubled orbit (those of ``P^{2k}``).

    Returns
    -------
    PeriodicOrbit
        With ``cycles = 2k``, at a parameter within ``O(amplitude^2)`` of the point.

    Raises
    ------
    ShootingError
        The critical multiplier is not near -1, or Newton's method did not converge.
    """
    point = _doubling(branch, point)
    amplitude = V.checked("amplitude", amplitude, lambda v: 0 < v < 0.1, "0 < amplitude < 0.1")
    orbit = point.orbit
    k = orbit.cycles
    if 2 * k > MAX_CYCLES:
        raise ValueError(f"the doubled orbit would have {2 * k} stick exits per period, more "
                         f"than MAX_CYCLES = {MAX_CYCLES}")
    parameter = branch.parameter
    section = make_section(orbit.params, orbit.model, **orbit.options)
    section_at = section_along(orbit, parameter, cycles=2 * k)

    # the critical eigenvector of the period-k map at the located point
    mapping = FixedNodes(section, orbit.profile)
    z = orbit.profile.unknowns()
    image = mapping(z)
    mu, vector = eigenvector_near(
        lambda v: difference_quotient(mapping, z, image, v, FD_SCALE), z.size, -1.0)
    if abs(mu + 1.0) > CRITICAL_SLACK:
        raise ShootingError(f"no multiplier near -1 at the period doubling (nearest {mu:.4g})")
    scale = amplitude * math.sqrt(np.mean(z * z))
    start = section.cross(orbit.profile.with_unknowns(z + scale * vector)).trace
    value = orbit.parameter(parameter)
    first = section_at(value).cross(start)
    target = first.laps[0].period - first.laps[k].period

    def constraint(crossing, _value):
        return crossing.laps[0].period - crossing.laps[k].period - target

    # Newton's unknown is the parameter over its value here, of the order of the section's
    # unknowns whatever the parameter's size (a gain kp of 1000 as an omega0 of 2)
    scale = abs(value) or 1.0
    found = correct(lambda u: section_at(u * scale), start, value / scale, constraint, tol=tol)
    found["value"] *= scale
    doubled = finish(found, multipliers)
    doubled.evaluations += mapping.runs + 2
    return doubled


def doubled_branch(branch: Branch, point: SpecialPoint | None = None, *, step: float,
                   bounds: tuple[float, float] | None = None, max_points: int = 100,
                   amplitude: float = 0.02, tol: float = 1e-10, multipliers: int = 6,
                   **options) -> Branch:
    """The branch of period-``2k`` orbits born at a period doubling of ``branch``.

    Its first two orbits are :func:`double_period`'s at ``amplitude`` and twice that;
    the branch is followed along their secant, away from the point (to whichever side
    of it the branch lies: beyond it for a supercritical doubling, before it for a
    subcritical one).  ``|step|`` is the first arclength step (in the parameter's
    units; limits ``|step| / 64`` to ``8 |step|`` by default); ``bounds``, ``max_points``, ``tol``, ``multipliers`` and
    ``options`` (``min_step``, ``max_step``, ``locate``, ``multiplier_errors``) are those
    of :func:`~drillsim.orbits.continue_orbit`.
    """
    point = _doubling(branch, point)
    step = V.checked("step", step, lambda v: v != 0.0, "step != 0")
    first, second = (double_period(branch, point, amplitude=a, tol=tol,
                                   multipliers=multipliers) for a in (amplitude, 2 * amplitude))
    if bounds is not None:
        values = [o.parameter(branch.parameter) for o in (first, second)]
        bounds = (min(bounds[0], *values), max(bounds[1], *values))
    return continue_orbit(first, branch.parameter, step=step, bounds=bounds,
                          max_points=max_points, tol=tol, multipliers=multipliers,
                          second=second, **options)
