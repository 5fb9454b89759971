"""A bifurcation diagram over one parameter: orbits, the equilibrium and the sweeps together.

:func:`bifurcation_diagram` puts on one range of a parameter (the rotary speed by
default):

1. the attractors reached from a family of starts (:func:`~drillsim.orbits.attractors`):
   an upward and a downward sweep carrying the state (:func:`~drillsim.orbits.hysteresis`),
   the paper's start, the nearly stopped bit and seeded perturbations; each classified
   (equilibrium, oscillation, period-``k`` stick-slip, irregular) with the starts that
   reach it;
2. the branches of stick-slip periodic orbits (:func:`~drillsim.orbits.continue_orbit`),
   each started from an attractor that is period-``k`` stick-slip (a stable orbit of the
   section map iterated ``k`` times, found by :func:`~drillsim.orbits.periodic_orbit` from
   that run) and followed both ways until it ends (fold, switching, grazing, bound); at
   each period doubling met, the doubled branch (:func:`~drillsim.orbits.doubled_branch`),
   and so on down the cascade up to :data:`MAX_DIAGRAM_CYCLES` exits per period;
3. the stability of nominal drilling (:mod:`~drillsim.orbits.equilibrium`): the real parts
   of the rightmost axial and torsional roots, and the speed where the axial pair
   crosses, against ``omega_s``;
4. the reduced model's (5.7) stick-slip orbit at every value.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from ..events import Model
from .._display import Display, Quantity
from ..params import Params
from ..string.reduction import Reduction
from ..string.system import StringSystem
from .attractors import attractors
from .continuation import PARAMETERS, Branch, continue_orbit
from .equilibrium import axial_threshold, stability
from .section import NoReturn
from .shooting import ShootingError, periodic_orbit
from .switching import doubled_branch

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

__all__ = ["Diagram", "bifurcation_diagram", "MAX_DIAGRAM_CYCLES"]

#: The longest period (stick exits per period) whose orbits the diagram follows.
MAX_DIAGRAM_CYCLES = 8


@dataclasses.dataclass(repr=False)
class Diagram(Display):
    """Everything :func:`bifurcation_diagram` computed.

    Attributes
    ----------
    params : Params
        The base case (its ``parameter`` field is varied).
    parameter : str
    values : ndarray
        The sweep's values.
    sweeps : drillsim.orbits.hysteresis.Hysteresis
        The upward and downward sweeps.
    atlas : drillsim.orbits.attractors.Atlas
        Every attractor found at each value, with the starts that reach it (the sweeps
        among them).
    branches : list of Branch
        The orbit branches (period-``k`` for every ``k`` met: ``branch.orbits[0].cycles``).
    axial_real, torsional_real : ndarray
        Real parts of the rightmost axial root and of the torsional root of the
        linearisation at each value.
    threshold : float
        Where the axial pair crosses (NaN when not in the range or not ``omega0``).
    reduced_max, reduced_min, reduced_period : ndarray
        The reduced model's stick-slip orbit at each value (NaN where it has none).
    """

    params: Params
    parameter: str
    values: np.ndarray
    sweeps: object
    atlas: object
    branches: list
    axial_real: np.ndarray
    torsional_real: np.ndarray
    threshold: float
    reduced_max: np.ndarray
    reduced_min: np.ndarray
    reduced_period: np.ndarray

    QUANTITIES = {
        "parameter": Quantity("", "the parameter varied"),
        "threshold": Quantity("1", "where the axial pair of roots crosses"),
        "branches": Quantity("", "orbit branches"),
        "values": Quantity("1", "values of the varied parameter", ("value",)),
        "axial_real": Quantity("1", "real part of the rightmost axial root", ("value",)),
        "torsional_real": Quantity("1", "real part of the torsional root", ("value",)),
        "reduced_max": Quantity("1", "largest bit speed of the reduced model's orbit",
                                ("value",)),
        "reduced_min": Quantity("1", "smallest bit speed of the reduced model's orbit",
                                ("value",)),
        "reduced_period": Quantity("1", "period of the reduced model's orbit", ("value",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The diagram (:func:`drillsim.drawing.diagram.draw_diagram`); returns the
        Figure."""
        from ..drawing.diagram import draw_diagram

        return draw_diagram(self.as_dict(), fig=fig)

    def as_dict(self) -> dict:
        """The numbers as a flat dict of arrays, numbers and strings (for storing)."""
        out = {"parameter": self.parameter, "values": self.values,
               "threshold": self.threshold, "omega_s": self.params.omega_s,
               "axial_real": self.axial_real, "torsional_real": self.torsional_real,
               "reduced_max": self.reduced_max, "reduced_min": self.reduced_min,
               "reduced_period": self.reduced_period, "params": self.params.as_dict()}
        for sweep in ("up", "down"):
            for name in ("dtheta_max", "dtheta_min", "stick_fraction", "period"):
                out[f"{sweep}_{name}"] = self.sweeps.column(sweep, name).astype(float)
            cycles = self.sweeps.column(sweep, "cycles")
            out[f"{sweep}_cycles"] = np.array([-1 if c is None else c for c in cycles])
            out[f"{sweep}_regime"] = [str(r) for r in self.sweeps.column(sweep, "regime")]
        rows = [(v, f) for v, here in zip(self.atlas.values, self.atlas.found) for f in here]
        out["attractor_value"] = np.array([v for v, _ in rows])
        out["attractor_kind"] = [f.kind for _, f in rows]
        out["attractor_max"] = np.array([f.attractor.dtheta_max for _, f in rows])
        out["attractor_min"] = np.array([f.attractor.dtheta_min for _, f in rows])
        out["attractor_starts"] = ["+".join(f.starts) for _, f in rows]
        out["starts"] = list(self.atlas.names)
        out["branches"] = len(self.branches)
        for i, branch in enumerate(self.branches):
            out[f"branch{i}_cycles"] = int(branch.orbits[0].cycles)
            out[f"branch{i}_values"] = branch.values
            out[f"branch{i}_max"] = branch.dtheta_max
            out[f"branch{i}_min"] = branch.dtheta_min
            out[f"branch{i}_period"] = branch.period
            out[f"branch{i}_stick"] = branch.stick
            out[f"branch{i}_stable"] = branch.stable.astype(int)
            out[f"branch{i}_multiplier"] = branch.leading_multiplier
            out[f"branch{i}_special"] = [f"{s.kind}@{s.value:.8g}" for s in branch.special]
        return out


def _covered(branches, value, period, cycles):
    """Whether a branch of ``cycles`` exits per period already holds a stable orbit at ``value`` with this period."""
    for branch in branches:
        if branch.orbits[0].cycles != cycles:
            continue
        v, stable = branch.values, branch.stable
        if not np.any(stable):
            continue
        if v[stable].min() <= value <= v[stable].max():
            near = np.argmin(np.abs(v - value) + 1e3 * ~stable)
            if abs(branch.period[near] - period) < 1e-3 * period:
                return True
    return False


def bifurcation_diagram(params: Params, values: ArrayLike, *, parameter: str = "omega0",
                        settle: float = 300.0, measure: float = 150.0, step: float | None = None,
                        max_points: int = 60, multipliers: int = 4,
                        reduced: bool = True, seeds: int = 3,
                        max_cycles: int = MAX_DIAGRAM_CYCLES,
                        string: StringSystem | Reduction | None = None) -> Diagram:
    """The bifurcation diagram of the stick-slip cycle over ``values`` of ``parameter``.

    Parameters
    ----------
    params : Params
        The base case.
    values : sequence of float
        The sweep's parameter values (also the range the branches are followed in).
    parameter : str
        One of :data:`~drillsim.orbits.continuation.PARAMETERS`.
    settle, measure : float
        The sweep's time per value (see :func:`~drillsim.orbits.follow_attractor`).
    step : float, optional
        First continuation step (default a fifth of the sweep's spacing).
    max_points : int
        Points per direction of each branch.
    multipliers : int
        Multipliers per orbit (stability along the branches; the branches' orbits carry
        no estimate of their uncertainty, ``continue_orbit(..., multiplier_errors=False)``,
        which the diagram does not use).
    reduced : bool
        Compute the reduced model's orbits too.
    seeds : int
        Seeded starts of the family (:func:`~drillsim.orbits.attractors`), besides the
        sweeps, the paper's start and the nearly stopped bit.
    max_cycles : int
        Follow the branches of orbits with at most this many stick exits per period
        (at most :data:`MAX_DIAGRAM_CYCLES`; the attractors are all kept).
    string : drillsim.string.StringSystem or Reduction, optional
        The bit on this string resolved along its length, the top stiff
        (``docs/orbits.md``, "On the resolved string"): the attractors carry its modes,
        the orbits and branches are the string's, and the equilibrium's roots those of
        the bit on the reduced string (:func:`~drillsim.orbits.equilibrium.stability`).
        The reduced model (5.7) lumps the string, so ``reduced`` must then be False.  A
        string that resolves its axial line has no section map, and is refused.

    Returns
    -------
    Diagram
    """
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter = {parameter!r} is not valid; valid values: "
                         f"{', '.join(PARAMETERS)}")
    if isinstance(max_cycles, bool) or not isinstance(max_cycles, int) or \
            not 1 <= max_cycles <= MAX_DIAGRAM_CYCLES:
        raise ValueError(f"max_cycles must be an integer in [1, {MAX_DIAGRAM_CYCLES}], got "
                         f"{max_cycles!r}")
    if string is not None:
        if isinstance(string, Reduction):
            string = StringSystem.of(string)
        V.instance("string", string, StringSystem,
                   "a drillsim.string.StringSystem, a drillsim.string.Reduction or None")
        if string.axial is not None:
            raise ValueError("string: it resolves its axial line, whose modes the section "
                             "map does not carry (docs/string.md, \"The axial string\")")
        if reduced:
            raise ValueError("reduced: the reduced model (5.7) lumps the string; give "
                             "reduced=False with string=")
    values = np.sort(np.asarray(values, dtype=float))
    atlas = attractors(params, parameter, values, seeds=seeds, settle=settle, measure=measure,
                       string=string)
    sweeps = atlas.sweeps
    step = (values[1] - values[0]) / 5.0 if step is None else float(step)
    bounds = (values[0], values[-1])
    branches = []
    for value, here_found in zip(values, atlas.found):
        for found in here_found:
            cycles = found.attractor.cycles
            if not found.kind.startswith("period-") or cycles > max_cycles:
                continue
            if _covered(branches, value, cycles * found.attractor.period, cycles):
                continue
            here = params.replace(**{parameter: float(value)})
            try:
                seed = periodic_orbit(here, guess=found.settled, multipliers=multipliers,
                                      cycles=cycles, string=string)
            except (NoReturn, ShootingError):
                continue
            backward, forward = (continue_orbit(seed, parameter, step=sign * step,
                                                bounds=bounds, max_points=max_points,
                                                multipliers=multipliers,
                                                multiplier_errors=False)
                                 for sign in (-1.0, 1.0))
            branches.append(Branch.joined(backward, forward))
    _cascades(branches, step, bounds, max_points, multipliers, max_cycles)

    axial_real = np.empty(values.size)
    torsional_real = np.empty(values.size)
    for i, value in enumerate(values):
        verdict = stability(params.replace(**{parameter: float(value)}), count=4,
                            string=string)
        axial_real[i], torsional_real[i] = verdict.axial.real, verdict.torsional.real
    threshold = math.nan
    crossing = np.flatnonzero(np.diff(np.sign(axial_real)) != 0)
    if parameter == "omega0" and crossing.size:
        i = crossing[0]
        threshold = axial_threshold(params, bracket=(values[i], values[i + 1]),
                                    string=string)

    reduced_max = np.full(values.size, np.nan)
    reduced_min = np.full(values.size, np.nan)
    reduced_period = np.full(values.size, np.nan)
    if reduced:
        for i, value in enumerate(values):
            try:
                orbit = periodic_orbit(params.replace(**{parameter: float(value)}),
                                       model=Model.REDUCED)
            except NoReturn:
                continue
            reduced_max[i], reduced_min[i] = orbit.dtheta_max, orbit.dtheta_min
            reduced_period[i] = orbit.period
    return Diagram(params=params, parameter=parameter, values=values, sweeps=sweeps,
                   atlas=atlas, branches=branches, axial_real=axial_real, torsional_real=torsional_real,
                   threshold=threshold, reduced_max=reduced_max, reduced_min=reduced_min,
                   reduced_period=reduced_period)


def _cascades(branches, step, bounds, max_points, multipliers, max_cycles):
    """Append the doubled branch of every period doubling met, and theirs in turn."""
    queue = list(branches)
    while queue:
        branch = queue.pop(0)
        if 2 * branch.orbits[0].cycles > max_cycles:
            continue
        for point in branch.special:
            if point.kind != "period_doubling" or point.orbit is None:
                continue
            try:
                doubled = doubled_branch(branch, point, step=step, bounds=bounds,
                                         max_points=max_points, multipliers=multipliers,
                                         multiplier_errors=False)
            except (NoReturn, ShootingError):
                continue
            branches.append(doubled)
            queue.append(doubled)
