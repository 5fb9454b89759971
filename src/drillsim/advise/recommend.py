"""Recommendations from an operating map: the safe window, the best point, its margins.

A point of an operating map (:func:`~drillsim.advise.operating_map`) is **safe from a
start** when, run from that start, the bit drilled through the whole run (regime
``stick_slip``, ``torsional_vibration``, ``axial_vibration_only`` or ``smooth``: no
bouncing, no failure, weight above the wearflat weight) and its stick-slip severity is
at most the limit the user sets -- for an oscillation still growing at the end of the
run, the severity it is growing to (:func:`~drillsim.growth.projected_severity`:
unbounded below ``omega_s``, where the paper predicts an unstable torsional equilibrium;
above it, what it would reach at its measured rate for as long again as the window).
It is **safe** when it is safe from every start.  With a rig's ``[limits]``
(:mod:`drillsim.field.limits`) a point is recommended only within every limit too, from
every start (the torque, the bit's peak speed and the rate of penetration differ between
starts): ``safe`` below means safe and within the limits.  :func:`recommend` returns the
points that maximise the rate of penetration among the safe ones (the rate a point can be
counted on for is its least over the starts), the margins from the best one to the edges
of the safe window -- the nearest regime edge or limit, and what lies beyond -- and to the
paper's analytical lines, and the same from each start alone.  A margin that reaches the
edge of the map with no limit there is open: the best point may lie beyond the range
explored, and the report suggests widening it.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from ..field.rig import Rig
from ..sweeps import START_DIM
from .operating_map import check_map_of, limits_exceeded, operating_map
from .regimes import DRILLING_REGIMES

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray

__all__ = ["OperatingPoint", "Margin", "Recommendation", "recommend", "safe_points", "fastest",
           "DEFAULT_SEVERITY_LIMIT", "default_severity"]

#: The default severity limit (the bit speed swings by at most +-50 % of its mean).
DEFAULT_SEVERITY_LIMIT = 0.5


@dataclasses.dataclass(frozen=True, repr=False)
class OperatingPoint(Display):
    """One point of the map and what it gives (the worst over the starts considered)."""

    rpm: float
    wob_kn: float
    rop_m_per_h: float
    severity: float
    mse_mpa: float
    mean_torque_kn_m: float
    regimes: dict
    surface_torque_swing_kn_m: float = math.nan

    QUANTITIES = {
        "rpm": Quantity("rpm", "surface rotary speed"),
        "wob_kn": Quantity("kN", "weight on bit"),
        "rop_m_per_h": Quantity("m/h", "rate of penetration"),
        "severity": Quantity("1", "stick-slip severity"),
        "mse_mpa": Quantity("MPa", "mechanical specific energy"),
        "mean_torque_kn_m": Quantity("kN m", "mean torque on bit"),
        "surface_torque_swing_kn_m": Quantity("kN m", "swing of the surface torque with a "
                                                      "controlled top drive or on a resolved "
                                                      "string (NaN: the paper's lumped, stiff)"),
    }

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class Margin:
    """How far a point may move along one axis and stay in the safe window.

    ``value`` is the distance (RPM or kN) to the edge: the midpoint between the last
    safe point and the first one beyond it, or a limit of the rig's speed or weight range
    itself.  ``beyond`` says what lies there: the regime of that first point where it is
    not safe, and the limit it exceeds where it exceeds one (both if both); "the edge of
    the map" if the window reaches it (``value`` is then a lower bound: ``open`` is True).
    """

    axis: str
    direction: str
    value: float
    beyond: str
    open: bool

    def text(self, unit: str, scale: float = 1.0) -> str:
        """The margin in words, in ``unit`` (``scale`` of them to one RPM or kN)."""
        bound = "at least " if self.open else ""
        return f"{bound}{self.value * scale:.3g} {unit} ({self.beyond})"


@dataclasses.dataclass(frozen=True, repr=False)
class Recommendation(Display):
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
    limits : drillsim.field.Limits or None
        The rig's limits the recommendation respects.
    exceeded : ndarray of str, shape (rpm, wob_kn, start)
        The first limit each point exceeds (``""``: none;
        :func:`~drillsim.advise.operating_map.limits_exceeded`).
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
    limits: object = None
    exceeded: np.ndarray | None = None

    QUANTITIES = {
        "best": Quantity("", "the safe point of the highest rate of penetration"),
        "safe_share": Quantity("1", "share of the map's points that are safe"),
        "severity_limit": Quantity("1", "largest stick-slip severity counted safe"),
        "starts": Quantity("", "the starts considered"),
        "rpm": Quantity("rpm", "surface rotary speed", ("rpm",)),
        "wob_kn": Quantity("kN", "weight on bit", ("wob_kn",)),
        "safe": Quantity("", "safe from every start", ("rpm", "wob_kn")),
    }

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
    names = ("rop_m_per_h", "severity", "mse_mpa", "mean_torque_kn_m", "regime",
             "surface_torque_swing_kn_m")
    pick = {name: ds[name].values[i, j, k] for name in names if name in ds}
    swing = pick.get("surface_torque_swing_kn_m", np.array([math.nan]))
    return OperatingPoint(rpm=float(ds["rpm"].values[i]), wob_kn=float(ds["wob_kn"].values[j]),
                          rop_m_per_h=float(pick["rop_m_per_h"].min()),
                          severity=float(pick["severity"].max()),
                          mse_mpa=float(pick["mse_mpa"].max()),
                          mean_torque_kn_m=float(pick["mean_torque_kn_m"].max()),
                          regimes={s: str(r) for s, r in zip(starts, pick["regime"])},
                          surface_torque_swing_kn_m=float(np.max(swing)))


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


def _beyond(ds, cell, ks, safe_regime, exceeded, limits):
    """What lies at ``cell`` for the starts ``ks``: its regime where it is not safe, and
    the limit it exceeds."""
    parts = []
    if not all(safe_regime[cell + (kk,)] for kk in ks):
        regimes = sorted({str(ds["regime"].values[cell + (kk,)]) for kk in ks})
        parts.append(", ".join(regimes))
    names = [str(exceeded[cell + (kk,)]) for kk in ks if exceeded[cell + (kk,)]]
    if names:
        parts.append(limits.describe(names[0]))
    return "; ".join(parts)


def _range_bound(limits, axis, direction):
    """The bound of the rig's speed or weight range that ``direction`` goes towards, or None."""
    pair = None if limits is None else getattr(limits, axis)
    return None if pair is None else pair[0 if direction == "down" else 1]


def _margins(ds, allowed, point, starts, safe_regime, exceeded, limits):
    """From ``point`` to the window's edges along RPM and WOB (:class:`Margin`)."""
    rpm, wob = ds["rpm"].values, ds["wob_kn"].values
    i = int(np.flatnonzero(rpm == point.rpm)[0])
    j = int(np.flatnonzero(wob == point.wob_kn)[0])
    ks = [list(ds[START_DIM].values).index(s) for s in starts]
    out = []
    for axis, line, pos, coord in (("rpm", allowed[:, j], i, rpm),
                                   ("wob_kn", allowed[i, :], j, wob)):
        for direction, step in (("down", -1), ("up", 1)):
            k = pos
            while 0 <= k + step < line.size and line[k + step]:
                k += step
            bound = _range_bound(limits, axis, direction)
            if not 0 <= k + step < line.size:       # the window reaches the map's edge
                grid_step = abs(coord[1] - coord[0]) if coord.size > 1 else 0.0
                if bound is not None and abs(bound - coord[k]) <= grid_step:
                    out.append(Margin(axis, direction, float(abs(bound - coord[pos])),
                                      limits.describe(axis), False))
                else:
                    out.append(Margin(axis, direction, float(abs(coord[k] - coord[pos])),
                                      "the edge of the map", True))
                continue
            cell = (k + step, j) if axis == "rpm" else (i, k + step)
            beyond = _beyond(ds, cell, ks, safe_regime, exceeded, limits)
            ranged = (bound is not None and all(safe_regime[cell + (kk,)] for kk in ks)
                      and min(coord[k], coord[k + step]) <= bound <= max(coord[k], coord[k + step]))
            edge = bound if ranged else 0.5 * (coord[k] + coord[k + step])
            out.append(Margin(axis, direction, float(abs(edge - coord[pos])), beyond, False))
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
              severity_limit: float | None = None, top: int = 5,
              **map_kwargs) -> Recommendation:
    """The operating points that drill fastest without bouncing and within a severity limit.

    Parameters
    ----------
    rig : drillsim.field.Rig
    ds : xarray.Dataset, optional
        An operating map of ``rig`` (:func:`~drillsim.advise.operating_map`); computed
        with ``map_kwargs`` when omitted.
    severity_limit : float, optional
        Largest stick-slip severity ``(max - min) / (2 mean)`` of the bit speed allowed,
        from every start; default the ``severity`` of the rig's ``[limits]``, else
        :data:`DEFAULT_SEVERITY_LIMIT` (0.5: the speed swings by at most +-50 %).
    top : int
        How many of the fastest safe points to list.
    **map_kwargs
        Passed to :func:`~drillsim.advise.operating_map` when ``ds`` is omitted.

    Returns
    -------
    Recommendation
        Its ``best`` is None when no point of the map is safe from every start; its
        ``best_by_start`` then says what each start alone allows.  Every point it lists
        is within the rig's ``[limits]``.
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    limit = V.real("severity_limit", default_severity(rig, severity_limit), gt=0)
    top = V.integer("top", top, ge=1)
    if ds is None:
        ds = operating_map(rig, **map_kwargs)
    elif map_kwargs:
        raise ValueError(f"give either a map or the arguments to compute one, not both "
                         f"({', '.join(map_kwargs)})")
    check_map_of(rig, ds)
    regime_safe = safe_points(ds, limit)
    exceeded = limits_exceeded(rig.limits, ds["rpm"].values, ds["wob_kn"].values,
                               {k: ds[k].values for k in ("mean_torque_kn_m",
                                                          "max_bit_speed_rpm", "rop_m_per_h")})
    each = regime_safe & (exceeded == "")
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
        margins=_margins(ds, safe, best, starts, regime_safe, exceeded, rig.limits)
        if best else [],
        margins_by_start={s: _margins(ds, each[..., k], by_start[s], (s,), regime_safe, exceeded,
                                      rig.limits)
                          if by_start[s] else [] for k, s in enumerate(starts)},
        line_margins=_line_margins(ds, best) if best else {}, limits=rig.limits,
        exceeded=exceeded)


def default_severity(rig: Rig, severity_limit: float | None = None) -> float:
    """``severity_limit``, or the rig's ``[limits]`` severity, or :data:`DEFAULT_SEVERITY_LIMIT`."""
    if severity_limit is not None:
        return severity_limit
    given = None if rig.limits is None else rig.limits.severity
    return DEFAULT_SEVERITY_LIMIT if given is None else given
