r"""The maps' boundaries as curves: a transition between two labels followed in two parameters.

A brute-force map (:func:`drillsim.sweep`, :mod:`drillsim.maps`) labels each cell by
one run from the paper's start (:func:`drillsim.sweeps.cell.run_cell`: ``revolutions``
bit revolutions, the first ``transient`` discarded, then
:mod:`drillsim.classify`).  Where a label changes along one parameter ``y`` (say
``W0``) at a value ``y*`` that moves with another parameter ``x`` (say ``omega0``), the
map sees the curve ``y*(x)`` only to within a cell.  This module finds ``y*(x)`` to a
tolerance, with the *same* run and the *same* rules as the map's cells, so that the
curve and the map can be compared cell by cell.

The boundaries (:data:`BOUNDARIES`), each a yes/no *side* of one cell's labels:

``"bouncing"``
    the run bounced (axial regime ``bouncing``): the least ``W0`` at which it does is
    the bouncing onset, predicted at ``W0 = 2 lam`` below ``omega_s`` (4.20).
``"stick_slip"``
    the run had torsional stick (torsional regime ``stick_slip``) *or* bounced.  The
    least such ``W0`` is the upper edge of the band of drilling without stick above
    ``W0 = lam``: where a stick-slip band lies below the bouncing onset it is the onset
    of torsional stick-slip, where none does it is the bouncing onset, and each point
    says which (:attr:`BoundaryCurve.above`).  From the paper's start the torsional
    oscillation grows from a kick of ``1e-3 omega0``; "no stick" near the onset means
    "not within the map's revolutions" (the regime ``growing``), so this boundary depends
    on ``revolutions`` and on the start, which are the map's.

Where the "yes" side lies *below* the boundary, as for the end of stick-slip in
``omega0`` at fixed ``W0`` (stick below, none above), ``yes_above=False`` follows the
least ``y`` on the "no" side instead.

Method
------
The side of a cell is a label of one run, a step function of ``y``: there is no
continuous indicator to solve for (a surrogate such as the least depth of cut is not
what the map computes, and jumps where the run stops on a bounce).  So the corrector is
bisection on the side, which halves a bracket ``lower < y* <= upper`` per run and ends
when it is narrower than ``tol``; the predictor makes the first bracket narrow.  Along
the values of ``x`` in their order:

1. *predict* ``y*`` by the secant through the last two points found (the last point if
   one; if none, a run at the top of ``y_range`` first, which ends the point as ``none``
   on the "no" side, then ``guess``, or a scan of ``y_range`` at ``scan_step`` from
   below);
2. *bracket*: the sides at ``prediction -/+ h`` must differ; where they do not, the
   bracket moves down or up by a doubling width until they do, or until it meets the
   end of ``y_range`` (then no boundary is in range at this ``x``, status ``none`` or
   ``below``, and the next point starts afresh);
3. *correct* by bisection to a bracket narrower than ``tol``;
4. *adapt* the half-width: ``h`` for the next point is twice the miss of this point's
   prediction, at least ``2 tol`` (a secant that predicts well costs two runs for the
   bracket and ``log2(2 h / tol)`` for the bisection).

The bisection finds *a* change of side inside the first bracket, not necessarily the
least ``y`` at which the side is "yes" if the side changes more than once along ``y``;
:func:`locate` (a scan from the bottom of ``y_range`` at the map's cell width, then the
same bisection) is the independent check at fixed ``x``, and
:meth:`BoundaryCurve.agreement` counts the map cells the curve labels as the map does.
Numbers: ``docs/maps.md``, "The boundaries as curves".
"""

from __future__ import annotations

import dataclasses
import math
import time
import typing

import numpy as np

from . import _validation as V
from .maps import FIG06_BASE
from .params import Params
from .sweeps.cell import map_dt, run_cell
from .classify import AXIAL_REGIMES, TORSIONAL_REGIMES

if typing.TYPE_CHECKING:
    from collections.abc import Callable, Sequence

    from .sweeps import SweepResult

__all__ = ["BOUNDARIES", "PARAMETERS", "POINT_STATUSES", "FIG06_W0_RANGE", "FIG06_LAM_RANGE",
           "FIG06_OMEGA0_RANGE", "BoundaryCurve",
           "side", "locate", "track_boundary", "fig06_boundary"]

#: The boundaries that can be followed, and what the "yes" side of a cell is.
BOUNDARIES = {
    "bouncing": "the run bounced (axial regime 'bouncing')",
    "stick_slip": "the run had torsional stick (torsional regime 'stick_slip') or bounced",
}
#: The parameters a boundary can be followed in (``x``) and located along (``y``).
PARAMETERS = ("omega0", "W0", "lam", "beta", "psi")
#: Each point's status, one of ``found`` (a change of side within ``tol``), ``none``
#: (no "yes" side up to the top of ``y_range``) and ``below`` (the "yes" side already
#: at the bottom of ``y_range``), read the other way round if not ``yes_above``.
POINT_STATUSES = ("found", "none", "below")
#: Where :func:`fig06_boundary` looks: ``W0`` from ``lam`` to ``4 lam`` on Figure 6's base
#: (``lam = 2``), the range of ``W0 / lam`` of Figure 21's map.
FIG06_W0_RANGE = (2.0, 8.0)
#: Where :func:`fig06_boundary` looks for ``lam`` in ``(omega0, lam)``, at the base's
#: ``W0 = 3`` (the bit drills while ``lam < W0``).
FIG06_LAM_RANGE = (0.2, 2.9)
#: Where :func:`fig06_boundary` looks along ``W0``: ``omega0`` from 3 (inside the
#: stick-slip band, which starts near omega0 = 2.2 from the paper's start) to 12.
FIG06_OMEGA0_RANGE = (3.0, 12.0)


def side(boundary: str, axial: str, torsional: str) -> bool:
    """Whether a cell with these labels is on the "yes" side of ``boundary``.

    Parameters
    ----------
    boundary : str
        One of :data:`BOUNDARIES`.
    axial, torsional : str
        The cell's regimes (:data:`~drillsim.classify.AXIAL_REGIMES`,
        :data:`~drillsim.classify.TORSIONAL_REGIMES`).

    Examples
    --------
    >>> side("bouncing", "bouncing", "none"), side("stick_slip", "limit_cycle", "growing")
    (True, False)
    """
    if axial == "failed":
        raise ValueError("a failed cell is on neither side of a boundary")
    if boundary == "bouncing":
        return axial == "bouncing"
    return axial == "bouncing" or torsional == "stick_slip"


@dataclasses.dataclass(frozen=True)
class BoundaryCurve:
    """A boundary ``y*(x)`` found at given values of ``x`` (:func:`track_boundary`).

    At ``x[i]`` the cell's run is on the "no" side at ``lower[i]`` and on the "yes" side at
    ``upper[i]`` (the other way round if not :attr:`yes_above`), with ``upper[i] -
    lower[i] <= tol`` where ``status[i] == "found"`` (NaN otherwise).
    """

    boundary: str          #: one of :data:`BOUNDARIES`
    x_name: str            #: the parameter along the curve
    y_name: str            #: the parameter located
    base: Params           #: the other parameters
    x: np.ndarray          #: values of ``x``
    lower: np.ndarray      #: largest ``y`` run on the "no" side (NaN unless found)
    upper: np.ndarray      #: least ``y`` run on the "yes" side (NaN unless found)
    above: np.ndarray      #: the regime found at ``upper`` ('bouncing', a torsional one; '' if none)
    status: np.ndarray     #: one of :data:`POINT_STATUSES` per point
    runs: np.ndarray       #: runs of the model per point
    tol: float             #: the width asked of a bracket
    revolutions: float     #: bit revolutions of each run (the map's)
    transient: float       #: revolutions discarded (the map's)
    seconds: float         #: wall time of the whole curve
    y_range: tuple = (0.0, math.inf)  #: where ``y*`` was sought
    yes_above: bool = True  #: the "yes" side lies at ``y >= y*`` (else at ``y < y*``)

    @property
    def y(self) -> np.ndarray:
        """Midpoints of the brackets, the boundary ``y*`` (NaN unless found)."""
        return 0.5 * (self.lower + self.upper)

    def labels_at(self, x: float, ys: Sequence[float]) -> np.ndarray:
        """The side the curve gives cells at ``x`` (one of :attr:`x`) and each of ``ys``.

        A cell is on the "yes" side where ``y >= y*`` at a point found, everywhere
        where the point's status is ``below``, nowhere where it is ``none``, the other way
        round if not :attr:`yes_above`; a cell inside a bracket (within ``tol`` of the
        boundary) takes the midpoint's side.
        """
        i = self._index(x)
        ys = np.asarray(ys, dtype=float)
        if self.status[i] == "found":
            above = ys >= self.y[i]
        else:
            above = np.full(ys.shape, self.status[i] == "below")
        return above if self.yes_above else ~above

    def agreement(self, result: SweepResult) -> dict:
        """The share of a map's cells the curve puts on the same side as the map.

        Parameters
        ----------
        result : SweepResult
            A map over ``(x_name, y_name)`` (in either order) whose every value of
            ``x_name`` is one of this curve's :attr:`x`, with this curve's other
            parameters, revolutions and transient.

        Returns
        -------
        dict
            ``cells`` (cells compared: not failed, ``y`` within :attr:`y_range`),
            ``agree`` (their share on the same side), ``disagree`` (a list of ``(x, y, map
            side)`` of the others), ``failed`` and ``outside`` (cells left out).
        """
        if set(result.dims) != {self.x_name, self.y_name}:
            raise ValueError(f"result: a map over ({self.x_name}, {self.y_name}) is needed, "
                             f"got one over {tuple(result.dims)}")
        fixed = [k for k in PARAMETERS + ("n",) if k not in (self.x_name, self.y_name)]
        if any(getattr(result.base, k) != getattr(self.base, k) for k in fixed):
            raise ValueError(f"result: its fixed parameters {result.base!r} are not the "
                             f"curve's {self.base!r}")
        for key, mine in (("revolutions", self.revolutions), ("transient", self.transient)):
            theirs = result.attrs.get(key)
            if theirs is not None and not math.isclose(float(theirs), mine):
                raise ValueError(f"result: its runs have {key} = {theirs!r}, the curve's "
                                 f"{mine!r}; compare like with like")
        axial, torsional = result.axial_regime, result.torsional_regime
        if result.dims[0] != self.x_name:
            axial, torsional = axial.T, torsional.T
        ys = result.coords[self.y_name]
        cells = failed = outside = 0
        disagree = []
        for i, xv in enumerate(result.coords[self.x_name]):
            curve = self.labels_at(float(xv), ys)
            for j, yv in enumerate(ys):
                if not self.y_range[0] <= yv <= self.y_range[1]:
                    outside += 1
                    continue
                if axial[i, j] == "failed":
                    failed += 1
                    continue
                on_map = side(self.boundary, axial[i, j], torsional[i, j])
                cells += 1
                if on_map != curve[j]:
                    disagree.append((float(xv), float(yv), on_map))
        share = (cells - len(disagree)) / cells if cells else float("nan")
        return {"cells": cells, "agree": share, "disagree": disagree, "failed": failed,
                "outside": outside}

    def agreement_text(self, result: SweepResult) -> str:
        """One line: the curve's runs and wall time, and its :meth:`agreement` with
        ``result`` (the share of cells on the map's side, and the cells that are not)."""
        a = self.agreement(result)
        return (f"{int(self.runs.sum())} runs in {self.seconds:.1f} s; {100 * a['agree']:.1f} % "
                f"of {a['cells']} cells on the map's side ({len(a['disagree'])} not: "
                f"{a['disagree']})")

    def _index(self, x):
        hits = np.flatnonzero(np.isclose(self.x, x, rtol=0.0, atol=1e-9 * max(1.0, abs(x))))
        if hits.size == 0:
            raise ValueError(f"x = {x!r} is not a point of the curve; its points: "
                             f"{self.x.min():g} to {self.x.max():g} ({self.x.size} values)")
        return int(hits[0])


class _Cell:
    """The map's run at one ``(x, y)`` (``x_name`` None: at ``y`` alone): side and runs made."""

    def __init__(self, boundary, base, x_name, y_name, dt, revolutions, transient,
                 yes_above=True):
        self.boundary, self.base, self.yes_above = boundary, base, yes_above
        self.x_name, self.y_name = x_name, y_name
        self.dt, self.revolutions, self.transient = dt, revolutions, transient
        self.runs = 0

    def __call__(self, x, y):
        """``(side, regime)`` of the map's cell at ``(x, y)``: ``bouncing`` or the torsional one.

        The side is whether the cell lies above the boundary: the "yes" side if
        ``yes_above``, the "no" side otherwise.
        """
        changes = {self.y_name: y} if self.x_name is None else {self.x_name: x, self.y_name: y}
        p = self.base.replace(**changes)
        dt = map_dt(p) if self.dt is None else self.dt(p) if callable(self.dt) else self.dt
        rec = run_cell(p, dt, self.revolutions, self.transient)
        self.runs += 1
        axial, torsional = AXIAL_REGIMES[rec["axial"]], TORSIONAL_REGIMES[rec["torsional"]]
        if axial == "failed":
            raise RuntimeError(f"the run at {p!r} failed ({rec['error']}); a boundary through "
                               "a failed cell is not defined")
        return (side(self.boundary, axial, torsional) == self.yes_above,
                axial if axial == "bouncing" else torsional)


def _bisect(cell, x, lower, upper, label, tol):
    """Halve ``(lower, upper]`` (no at lower, yes at upper) until narrower than ``tol``."""
    while upper - lower > tol:
        mid = 0.5 * (lower + upper)
        yes, what = cell(x, mid)
        if yes:
            upper, label = mid, what
        else:
            lower = mid
    return lower, upper, label


def _scan(cell, x, y_range, step, tol):
    """The first change of side from the bottom of ``y_range`` up, at ``step``, bisected."""
    lo, hi = y_range
    yes, what = cell(x, lo)
    if yes:
        return "below", math.nan, math.nan, ""
    prev = lo
    n = max(1, math.ceil((hi - lo) / step - 1e-9))
    for k in range(1, n + 1):
        y = min(hi, lo + k * step)
        yes, what = cell(x, y)
        if yes:
            return ("found",) + _bisect(cell, x, prev, y, what, tol)
        prev = y
    return "none", math.nan, math.nan, ""


def _bracketed(cell, x, centre, h, y_range, tol):
    """A change of side near ``centre``: a bracket of half-width ``h`` moved until it holds."""
    y_min, y_max = y_range
    lo, hi = max(y_min, centre - h), min(y_max, centre + h)
    lo_yes, lo_what = cell(x, lo)
    width = 2.0 * h
    if lo_yes:                       # the boundary is below: move down
        hi, hi_what = lo, lo_what
        while lo_yes:
            if hi <= y_min:
                return "below", math.nan, math.nan, ""
            lo = max(y_min, hi - width)
            width *= 2.0
            lo_yes, what = cell(x, lo)
            if lo_yes:
                hi, hi_what = lo, what
        return ("found",) + _bisect(cell, x, lo, hi, hi_what, tol)
    hi_yes, hi_what = cell(x, hi)
    while not hi_yes:                # the boundary is above: move up
        if hi >= y_max:
            return "none", math.nan, math.nan, ""
        lo, hi = hi, min(y_max, hi + width)
        width *= 2.0
        hi_yes, hi_what = cell(x, hi)
    return ("found",) + _bisect(cell, x, lo, hi, hi_what, tol)


def _settings(boundary, x_name, y_name, base, y_range, tol, revolutions, transient, dt):
    V.choice("boundary", boundary, tuple(BOUNDARIES))
    V.choice("y", y_name, PARAMETERS)
    V.instance("base", base, Params, "a drillsim.Params")
    if x_name is not None:
        V.choice("x", x_name, PARAMETERS)
        if x_name == y_name:
            raise ValueError(f"x and y must be different parameters, both are {x_name!r}")
    lo, hi = V.real_vector("y_range", y_range, 2, labels=("low", "high"))
    V.real("y_range[0]", lo, ge=0)
    if not hi > lo:
        raise ValueError(f"y_range = {tuple(y_range)!r} is out of range; valid range: "
                         "0 <= low < high")
    tol = V.real("tol", tol, gt=0, lt=hi - lo, valid=f"0 < tol < y_range width = {hi - lo:g}")
    revolutions = V.real("revolutions", revolutions, gt=0)
    transient = revolutions / 6.0 if transient is None else V.real(
        "transient", transient, ge=0, lt=revolutions,
        valid=f"0 <= transient < revolutions = {revolutions:g}")
    if dt is not None and not callable(dt):
        dt = V.real("dt", dt, gt=0)
    return (lo, hi), tol, revolutions, transient, dt


def locate(base: Params, boundary: str, *, y: str = "W0", y_range: tuple[float, float],
           scan_step: float, tol: float = 1e-4, yes_above: bool = True,
           revolutions: float = 300, transient: float | None = None,
           dt: float | Callable[[Params], float] | None = None) -> tuple:
    """The least ``y`` above ``boundary`` at ``base`` (on its "yes" side if ``yes_above``,
    on its "no" side otherwise), by scan and bisection.

    The independent check of :func:`track_boundary` at one value of the other
    parameter: no prediction, a scan up from ``y_range[0]`` at ``scan_step`` (at a map's
    cell width, the first value of that grid on the "yes" side), then bisection of
    that step to ``tol``.

    Parameters
    ----------
    base : Params
        The cell's parameters (its ``y`` is ignored).
    boundary : str
        One of :data:`BOUNDARIES`.
    y : str
        The parameter located, one of :data:`PARAMETERS`.
    y_range : (float, float)
        Where to look, ``0 <= low < high``.
    scan_step : float
        Step of the scan, ``> 0``.
    tol : float
        Width of the final bracket, ``0 < tol < high - low``.
    yes_above : bool
        Whether the "yes" side (stick or bounce) lies above the boundary in ``y`` (as
        in :func:`track_boundary`).
    revolutions, transient, dt
        The map's run (:func:`drillsim.sweep`'s arguments of the same names; ``dt=None``
        is the maps' step :func:`~drillsim.sweeps.cell.map_dt`).

    Returns
    -------
    tuple
        ``(status, lower, upper, above, runs)``: ``status`` one of :data:`POINT_STATUSES`; ``lower``, ``upper`` the bracket (NaN
        unless found); ``above`` the regime at ``upper``; ``runs`` the runs made.
    """
    y_range, tol, revolutions, transient, dt = _settings(
        boundary, None, y, base, y_range, tol, revolutions, transient, dt)
    scan_step = V.real("scan_step", scan_step, gt=0)
    yes_above = V.choice("yes_above", yes_above, (True, False))
    for yv in y_range:
        base.replace(**{y: yv})
    cell = _Cell(boundary, base, None, y, dt, revolutions, transient, yes_above)
    found = _scan(cell, None, y_range, scan_step, tol)
    return found + (cell.runs,)


def track_boundary(base: Params, boundary: str, *, x: str = "omega0",
                   x_values: Sequence[float], y: str = "W0", y_range: tuple[float, float],
                   tol: float = 1e-4, guess: float | Callable[[float], float] | None = None,
                   scan_step: float | None = None, width: float = 0.05,
                   yes_above: bool = True, revolutions: float = 300, transient: float | None = None,
                   dt: float | Callable[[Params], float] | None = None) -> BoundaryCurve:
    """Follow ``boundary`` as a curve ``y*(x)`` by secant prediction and bisection.

    Parameters
    ----------
    base : Params
        The other parameters (its ``x`` and ``y`` are ignored).
    boundary : str
        One of :data:`BOUNDARIES`.
    x, y : str
        The parameter along the curve and the parameter located, two of
        :data:`PARAMETERS`.
    x_values : sequence of float
        The values of ``x``, in the order followed (e.g. a map's columns); at least one.
    y_range : (float, float)
        Where ``y*`` is looked for, ``0 <= low < high``; the "yes" side must not hold at
        the bottom (e.g. ``y = W0`` from ``lam``, where the bit does not drill).
    tol : float
        Width of each point's bracket (default 1e-4), ``0 < tol < high - low``.
    guess : float or callable, optional
        Where to look first (and after a point without boundary), e.g. the paper's
        ``W0 = 2 lam`` for the bouncing onset, or a function of ``x`` (``lambda lam: 2 *
        lam`` along ``x = "lam"``); without it, a scan of ``y_range`` at ``scan_step``.
    scan_step : float, optional
        Step of the scan where there is nothing to predict from (default: a twentieth
        of ``y_range``).
    width : float
        Half-width of the first bracket around ``guess`` (default 0.05); later
        half-widths adapt to the predictor's miss (module docstring).
    yes_above : bool
        The "yes" side lies above the boundary (default), as the bouncing onset in
        ``W0``; ``False`` for a boundary the "yes" side lies below, as the end of
        stick-slip in ``omega0`` at fixed ``W0``.  The tracker then follows the least
        ``y`` on the "no" side, and ``status`` ``none`` / ``below`` say the "no" side is
        nowhere / everywhere in range.
    revolutions, transient, dt
        The map's run (:func:`drillsim.sweep`'s arguments of the same names).

    Returns
    -------
    BoundaryCurve

    Examples
    --------
    >>> from drillsim import maps
    >>> curve = track_boundary(maps.FIG06_BASE, "bouncing", x_values=[3.0, 3.5],
    ...                        y_range=(2.0, 8.0), guess=4.0, tol=0.01, revolutions=60)
    >>> curve.status.tolist(), bool(curve.y[0] > 4.0)
    (['found', 'found'], True)
    """
    y_range, tol, revolutions, transient, dt = _settings(
        boundary, x, y, base, y_range, tol, revolutions, transient, dt)
    xs, _ = V.real_array("x_values", x_values)
    if xs.ndim != 1 or xs.size == 0:
        raise ValueError(f"x_values must be a non-empty sequence of numbers, got {x_values!r}")
    for xv in (xs.min(), xs.max()):      # Params names a parameter out of its range
        for yv in y_range:
            base.replace(**{x: float(xv), y: yv})
    if guess is not None and not callable(guess):
        guess = V.real("guess", guess, ge=y_range[0], le=y_range[1],
                       valid=f"{y_range[0]:g} <= guess <= {y_range[1]:g} (y_range)")
    scan_step = (y_range[1] - y_range[0]) / 20.0 if scan_step is None else \
        V.real("scan_step", scan_step, gt=0)
    width = V.real("width", width, gt=0)
    yes_above = V.choice("yes_above", yes_above, (True, False))
    cell = _Cell(boundary, base, x, y, dt, revolutions, transient, yes_above)
    n = xs.size
    lower, upper = np.full(n, np.nan), np.full(n, np.nan)
    above, status = np.full(n, "", dtype=object), np.full(n, "", dtype=object)
    runs = np.zeros(n, dtype=int)
    history = []                      # (x, y*) of the points found since the last loss
    h = width
    start = time.perf_counter()
    for i, xv in enumerate(map(float, xs)):
        before = cell.runs
        if len(history) >= 2:
            (x1, y1), (x2, y2) = history[-2:]
            predicted = y2 + (y2 - y1) * (xv - x2) / (x2 - x1) if x2 != x1 else y2
        elif history:
            predicted = history[-1][1]
        else:
            predicted = V.real("guess(x)", guess(xv)) if callable(guess) else guess
        predicted = None if predicted is None else min(max(predicted, y_range[0]), y_range[1])
        if not history and not cell(xv, y_range[1])[0]:
            found = ("none", math.nan, math.nan, "")
        elif predicted is None:
            found = _scan(cell, xv, y_range, scan_step, tol)
        else:
            found = _bracketed(cell, xv, predicted, h, y_range, tol)
        status[i], lower[i], upper[i], above[i] = found
        runs[i] = cell.runs - before
        if status[i] == "found":
            y_star = 0.5 * (lower[i] + upper[i])
            if history:
                h = min(max(2.0 * abs(y_star - predicted), 2.0 * tol), width)
            history.append((xv, y_star))
        else:
            history, h = [], width
    return BoundaryCurve(boundary, x, y, base, xs, lower, upper, above.astype(str),
                         status.astype(str), runs, tol, revolutions, transient,
                         time.perf_counter() - start, y_range, yes_above)


def fig06_boundary(boundary: str, values: Sequence[float], *, along: str = "omega0",
                   plane: str = "W0", tol: float = 1e-4, **kwargs) -> BoundaryCurve:
    """A boundary in ``(omega0, W0)`` or ``(omega0, lam)`` on Figure 6's base
    (:data:`drillsim.maps.FIG06_BASE`).

    ``along="omega0"``: ``W0*(omega0)`` at the given values of omega0, ``W0`` sought in
    :data:`FIG06_W0_RANGE`; the bouncing onset starts from the paper's prediction ``W0 =
    2 lam`` (4.20), the stick-slip boundary from a scan of ``W0`` at 0.05 (half the width
    of the Figure 6 map's cells, 0.1).  With ``plane="lam"``: ``lam*(omega0)`` at the
    base's ``W0 = 3``, sought in :data:`FIG06_LAM_RANGE`, where the "yes" side (stick or
    bounce) lies below (``yes_above=False``), from ``lam = W0 / 2`` for the bouncing onset.
    ``along="W0"``: ``omega0*(W0)`` at the given values of W0, where the "yes" side ends
    as omega0 grows (``yes_above=False``), sought for omega0 in
    :data:`FIG06_OMEGA0_RANGE` from a scan at 0.25 (the omega0 step of Figure 21's grid).
    The runs are the maps' (300 revolutions, 50 of transient, the step
    :func:`~drillsim.sweeps.cell.map_dt`) unless ``kwargs`` (passed to
    :func:`track_boundary`) say otherwise.
    """
    V.choice("along", along, ("omega0", "W0"))
    V.choice("plane", plane, ("W0", "lam"))
    if along == "W0":
        if plane != "W0":
            raise ValueError("plane = 'lam' goes with along = 'omega0' (lam*(omega0))")
        return track_boundary(FIG06_BASE, boundary, x="W0", x_values=values, y="omega0",
                              y_range=FIG06_OMEGA0_RANGE, tol=tol,
                              **({"scan_step": 0.25, "yes_above": False} | kwargs))
    if plane == "lam":
        start = ({"guess": 0.5 * FIG06_BASE.W0} if boundary == "bouncing"
                 else {"scan_step": 0.05})
        return track_boundary(FIG06_BASE, boundary, x="omega0", x_values=values, y="lam",
                              y_range=FIG06_LAM_RANGE, tol=tol,
                              **(start | {"yes_above": False} | kwargs))
    start = {"guess": 2.0 * FIG06_BASE.lam} if boundary == "bouncing" else {"scan_step": 0.05}
    return track_boundary(FIG06_BASE, boundary, x="omega0", x_values=values, y="W0",
                          y_range=FIG06_W0_RANGE, tol=tol, **(start | kwargs))
