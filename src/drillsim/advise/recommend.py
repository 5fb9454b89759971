"""Recommendations from an operating map: the safe window, the best point, its margins.

A point of an operating map (:func:`~drillsim.advise.operating_map`) is **safe from a
start** when, run from that start, the bit drilled through the whole run (regime
``stick_slip``, ``torsional_vibration``, ``axial_vibration_only`` or ``smooth``: no
bouncing, no failure, weight above the wearflat weight) and its stick-slip severity is
at most the limit the user sets -- for an oscillation still growing at the end of the
run, the severity it is growing to (:func:`~drillsim.field.growth.projected_severity`:
unbounded below ``omega_s``, where the paper predicts an unstable torsional equilibrium;
above it, what it would reach at its measured rate for as long again as the window).
It is **safe** when it is safe from every start.  :func:`recommend` returns the points
that maximise the rate of penetration among the safe ones (the rate a point can be
counted on for is its least over the starts), the margins from the best one to the
edges of the safe window and to the paper's analytical lines, and the same from each
start alone.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from ..field.rig import Rig
from ..sweep import START_DIM
from .operating_map import check_map_of, operating_map
from .regimes import DRILLING_REGIMES

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray

__all__ = ["OperatingPoint", "Margin", "Recommendation", "recommend", "safe_points", "fastest",
           "DEFAULT_SEVERITY_LIMIT"]

#: The default severity limit (the bit speed swings by at most +-50 % of its mean).
DEFAULT_SEVERITY_LIMIT = 0.5


@dataclasses.dataclass(frozen=True)
class OperatingPoint:
    """One point of the map and what it gives (the worst over the starts considered)."""

    rpm: float
    wob_kn: float
    rop_m_per_h: float
    severity: float
    mse_mpa: float
    mean_torque_kn_m: float
    regimes: dict

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Margin:
    """How far a point may move along one axis and stay in the safe window.

    ``value`` is the distance (RPM or kN) to the edge, the midpoint between the last
    safe point and the first one beyond it; ``beyond`` names the regime of that first
    point ("the edge of the map" if the window reaches it, and ``value`` is then a
    lower bound: ``open`` is True).
    """

    axis: str
    direction: str
    value: float
    beyond: str
    open: bool

    def text(self, unit: str) -> str:
        bound = "at least " if self.open else ""
        return f"{bound}{self.value:.3g} {unit} ({self.beyond})"


@dataclasses.dataclass(frozen=True)
class Recommendation:
    """The outcome of :func:`recommend` (module docstring).

    Attributes
    ----------
    severity_limit : float
    starts : tuple of str
    rpm, wob_kn : ndarray
        The map's axes.
    safe : ndarray of bool, shape (rpm, wob_kn)
        Safe from every start.
    safe_by_start : dict of str -> ndarray of bool
    best : OperatingPoint or None
        The safe point of the highest rate of penetration (None if no point is safe).
    points : list of OperatingPoint
        The ``top`` safe points, fastest first.
    best_by_start : dict of str -> OperatingPoint or None
        The same from each start alone.
    margins : list of Margin
        From ``best`` to the edges of the safe window, along RPM and WOB, both ways.
    margins_by_start : dict of str -> list of Margin
        From each start's best point to the edges of that start's safe window.
    line_margins : dict
        From ``best`` to the analytical lines of :func:`drillsim.field.boundaries`:
        ``not_drilling_kn`` (above the wearflat weight), ``bouncing_kn`` (below
        ``2 W_f``; only below ``omega_s``) and ``axial_stability_rpm`` (signed: positive
        above ``omega_s``).
    """

    severity_limit: float
    starts: tuple
    rpm: np.ndarray
    wob_kn: np.ndarray
    safe: np.ndarray
    safe_by_start: dict
    best: OperatingPoint | None
    points: list
    best_by_start: dict
    margins: list
    margins_by_start: dict
    line_margins: dict

    @property
    def safe_share(self) -> float:
        """Share of the map's points that are safe."""
        return float(self.safe.mean())

    def window(self, safe: np.ndarray | None = None) -> list:
        """The safe window as ``(rpm, lowest WOB, highest WOB)`` per RPM with a safe point.

        Where the safe points of one RPM are not one interval, the lowest and highest
        are given (the map's picture shows the holes).
        """
        safe = self.safe if safe is None else safe
        out = []
        for i, r in enumerate(self.rpm):
            column = np.flatnonzero(safe[i])
            if column.size:
                out.append((float(r), float(self.wob_kn[column[0]]),
                            float(self.wob_kn[column[-1]])))
        return out


def safe_points(ds: xarray.Dataset, severity_limit: float = DEFAULT_SEVERITY_LIMIT) -> np.ndarray:
    """Where each start is safe: a bool array over ``(rpm, wob_kn, start)`` (module docstring)."""
    limit = V.real("severity_limit", severity_limit, gt=0)
    regime = ds["regime"].values
    with np.errstate(invalid="ignore"):
        ok = ds["severity_projected"].values <= limit
    return np.isin(regime, DRILLING_REGIMES) & ok


def _point(ds, i, j, starts):
    k = [list(ds[START_DIM].values).index(s) for s in starts]
    pick = {name: ds[name].values[i, j, k] for name in ("rop_m_per_h", "severity", "mse_mpa",
                                                         "mean_torque_kn_m", "regime")}
    return OperatingPoint(rpm=float(ds["rpm"].values[i]), wob_kn=float(ds["wob_kn"].values[j]),
                          rop_m_per_h=float(pick["rop_m_per_h"].min()),
                          severity=float(pick["severity"].max()),
                          mse_mpa=float(pick["mse_mpa"].max()),
                          mean_torque_kn_m=float(pick["mean_torque_kn_m"].max()),
                          regimes={s: str(r) for s, r in zip(starts, pick["regime"])})


def fastest(ds: xarray.Dataset, safe: np.ndarray, starts: Sequence[str], top: int = 1) -> list:
    """The ``top`` points where ``safe`` holds, fastest first (their least ROP over ``starts``)."""
    k = [list(ds[START_DIM].values).index(s) for s in starts]
    rop = np.where(safe, ds["rop_m_per_h"].values[..., k].min(axis=-1), -np.inf)
    order = np.argsort(-rop, axis=None, kind="stable")
    points = []
    for flat in order[:top]:
        i, j = np.unravel_index(flat, rop.shape)
        if not safe[i, j]:
            break
        points.append(_point(ds, i, j, starts))
    return points


def _beyond(ds, i, j, starts):
    regimes = {str(ds["regime"].values[i, j, list(ds[START_DIM].values).index(s)])
               for s in starts}
    return ", ".join(sorted(regimes)) if len(regimes) > 1 else regimes.pop()


def _margins(ds, safe, point, starts):
    rpm, wob = ds["rpm"].values, ds["wob_kn"].values
    i = int(np.flatnonzero(rpm == point.rpm)[0])
    j = int(np.flatnonzero(wob == point.wob_kn)[0])
    out = []
    for axis, line, pos, coord in (("rpm", safe[:, j], i, rpm), ("wob_kn", safe[i, :], j, wob)):
        for direction, step in (("down", -1), ("up", 1)):
            k = pos
            while 0 <= k + step < line.size and line[k + step]:
                k += step
            if not 0 <= k + step < line.size:       # the window reaches the map's edge
                out.append(Margin(axis, direction, float(abs(coord[k] - coord[pos])),
                                  "the edge of the map", True))
                continue
            edge = 0.5 * (coord[k] + coord[k + step])
            cell = (k + step, j) if axis == "rpm" else (i, k + step)
            out.append(Margin(axis, direction, float(abs(edge - coord[pos])),
                              _beyond(ds, *cell, starts), False))
    return out


def _line_margins(ds, best):
    a = ds.attrs
    omega_s = a["boundary_axial_stability_rpm"]
    out = {"not_drilling_kn": best.wob_kn - a["boundary_not_drilling_wob_kn"],
           "axial_stability_rpm": best.rpm - omega_s}
    out["bouncing_kn"] = (a["boundary_bouncing_wob_kn"] - best.wob_kn if best.rpm < omega_s
                          else math.nan)
    return out


def recommend(rig: Rig, ds: xarray.Dataset | None = None, *,
              severity_limit: float = DEFAULT_SEVERITY_LIMIT, top: int = 5,
              **map_kwargs) -> Recommendation:
    """The operating points that drill fastest without bouncing and within a severity limit.

    Parameters
    ----------
    rig : drillsim.field.Rig
    ds : xarray.Dataset, optional
        An operating map of ``rig`` (:func:`~drillsim.advise.operating_map`); computed
        with ``map_kwargs`` when omitted.
    severity_limit : float
        Largest stick-slip severity ``(max - min) / (2 mean)`` of the bit speed allowed,
        from every start (default 0.5: the speed swings by at most +-50 %).
    top : int
        How many of the fastest safe points to list.
    **map_kwargs
        Passed to :func:`~drillsim.advise.operating_map` when ``ds`` is omitted.

    Returns
    -------
    Recommendation
        Its ``best`` is None when no point of the map is safe from every start; its
        ``best_by_start`` then says what each start alone allows.
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    limit = V.real("severity_limit", severity_limit, gt=0)
    top = V.integer("top", top, ge=1)
    if ds is None:
        ds = operating_map(rig, **map_kwargs)
    elif map_kwargs:
        raise ValueError(f"give either a map or the arguments to compute one, not both "
                         f"({', '.join(map_kwargs)})")
    check_map_of(rig, ds)
    each = safe_points(ds, limit)
    starts = tuple(str(s) for s in ds[START_DIM].values)
    safe = each.all(axis=-1)
    points = fastest(ds, safe, starts, top)
    best = points[0] if points else None
    by_start = {}
    for k, s in enumerate(starts):
        ranked = fastest(ds, each[..., k], (s,), 1)
        by_start[s] = ranked[0] if ranked else None
    return Recommendation(
        severity_limit=limit, starts=starts, rpm=ds["rpm"].values, wob_kn=ds["wob_kn"].values,
        safe=safe, safe_by_start={s: each[..., k] for k, s in enumerate(starts)}, best=best,
        points=points, best_by_start=by_start,
        margins=_margins(ds, safe, best, starts) if best else [],
        margins_by_start={s: _margins(ds, each[..., k], by_start[s], (s,)) if by_start[s] else []
                          for k, s in enumerate(starts)},
        line_margins=_line_margins(ds, best) if best else {})
