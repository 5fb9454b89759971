"""The whole advice for a rig, and its one-page report (Markdown with the map's picture).

:func:`advise` computes the operating map of a rig over its ``[operating]`` ranges,
the recommendation at a severity limit and the design-sensitivity table;
:func:`write_report` writes ``report.md``, the map's picture ``operating-map.png``
and the map itself ``operating-map.nc`` into a directory.  ``drillsim advise rig.toml``
is these two calls.  This module draws (through :mod:`drillsim.figures.operating_map`),
so it sits above the figures; the rest of :mod:`drillsim.advise` does not draw.
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from ..field.boundaries import boundaries
from ..field.rig import Rig
from ..field.sensitivity import DEFAULT_CHANGES
from .operating_map import DEFAULT_RESOLUTION, DEFAULT_STARTS, MAP_REVOLUTIONS, operating_map
from .recommend import DEFAULT_SEVERITY_LIMIT, recommend
from .regimes import FIELD_REGIMES, STEADY_SEVERITY
from .sensitivity import design_sensitivity, design_table

if TYPE_CHECKING:
    import concurrent.futures as cf
    from collections.abc import Callable, Sequence
    import xarray
    from matplotlib.figure import Figure
    from ..field.sensitivity import DesignChange
    from .recommend import OperatingPoint
    from ..sweeps.engine import SweepProgress

__all__ = ["Advice", "advise", "report_markdown", "write_report", "QUICK", "FULL",
           "REPORT_NAME", "IMAGE_NAME", "MAP_NAME"]

#: The file names written by :func:`write_report`.
REPORT_NAME, IMAGE_NAME, MAP_NAME = "report.md", "operating-map.png", "operating-map.nc"

#: Resolutions and revolutions (the map, the maps of the design changes, revolutions).
FULL = {"resolution": (DEFAULT_RESOLUTION, DEFAULT_RESOLUTION), "design_resolution": (20, 20),
        "revolutions": MAP_REVOLUTIONS}
#: ``--quick``: a coarse look, not the final numbers.
QUICK = {"resolution": (16, 12), "design_resolution": (8, 6), "revolutions": 100}


@dataclasses.dataclass(frozen=True, repr=False)
class Advice(Display):
    """Everything :func:`advise` computed: the rig, the maps, the recommendation, the designs."""

    rig: Rig
    map: object
    recommendation: object
    designs: list
    settings: dict

    QUANTITIES = {
        "rig_name": Quantity("", "the rig"),
        "best": Quantity("", "the safe point of the highest rate of penetration"),
        "safe_share": Quantity("1", "share of the map's points that are safe"),
        "designs": Quantity("", "rows of the design sensitivity table"),
    }

    @property
    def rig_name(self) -> str:
        return self.rig.name

    @property
    def best(self) -> OperatingPoint | None:
        return self.recommendation.best

    @property
    def safe_share(self) -> float:
        return self.recommendation.safe_share

    def to_xarray(self) -> xarray.Dataset:
        """The operating map (:func:`~drillsim.advise.operating_map`), with CF ``units`` and
        ``long_name`` on its variables and coordinates."""
        return self.map

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The operating map with the safe window
        (:func:`drillsim.figures.operating_map.plot_operating_map`); returns the Figure."""
        from ..figures.operating_map import plot_operating_map

        return plot_operating_map(self.map, self.settings["severity_limit"], fig=fig)


def _axes(rig, shape):
    if rig.operating is None:
        raise ValueError(f"the rig {rig.name!r} has no [operating] table: give the ranges of "
                         "RPM and WOB to explore, e.g. rpm = [\"40 rpm\", \"200 rpm\"] and "
                         "wob = [\"10 kN\", \"60 kN\"]")
    return (np.linspace(*rig.operating.rpm, shape[0]), np.linspace(*rig.operating.wob_kn, shape[1]))


def advise(rig: Rig, *, severity_limit: float = DEFAULT_SEVERITY_LIMIT, quick: bool = False,
           starts: dict | None = DEFAULT_STARTS,
           changes: Sequence[DesignChange | str] = DEFAULT_CHANGES, designs: bool = True,
           executor: cf.Executor | None = None, workers: int | None = None,
           progress: bool | Callable[[SweepProgress], object] = True,
           store: str | os.PathLike | None = None) -> Advice:
    """The operating map, the recommendation and the design sensitivity of a rig.

    Parameters
    ----------
    rig : drillsim.field.Rig
        With an ``[operating]`` table (the ranges of RPM and WOB explored).
    severity_limit : float
        As in :func:`~drillsim.advise.recommend` (default 0.5).
    quick : bool
        The coarse resolutions of :data:`QUICK` instead of :data:`FULL`.
    starts : dict of str -> float
        The starts of every point (default :data:`drillsim.advise.operating_map.DEFAULT_STARTS`).
    changes : sequence of drillsim.field.DesignChange
        The design steps of the sensitivity table; ``designs=False`` skips the table.
    executor, workers, progress
        As in :func:`drillsim.sweep`.
    store : str or os.PathLike, optional
        A directory that makes the main map resumable.

    Returns
    -------
    Advice
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    V.real("severity_limit", severity_limit, gt=0)
    settings = dict(QUICK if quick else FULL, severity_limit=severity_limit, quick=bool(quick),
                    starts=dict(starts))
    rpm, wob = _axes(rig, settings["resolution"])
    run = dict(starts=starts, revolutions=settings["revolutions"], executor=executor,
               workers=workers, progress=progress)
    ds = operating_map(rig, rpm=rpm, wob=wob, store=store, **run)
    rec = recommend(rig, ds, severity_limit=severity_limit)
    rows = []
    if designs:
        d_rpm, d_wob = _axes(rig, settings["design_resolution"])
        rows = design_sensitivity(rig, rpm=d_rpm, wob=d_wob, changes=changes,
                                  severity_limit=severity_limit, **run)
    return Advice(rig, ds, rec, rows, settings)


def _point_text(p):
    return (f"**{p.rpm:.0f} RPM and {p.wob_kn:.1f} kN**: {p.rop_m_per_h:.1f} m/h, severity "
            f"{p.severity:.2f}, torque {p.mean_torque_kn_m:.2f} kN m, MSE {p.mse_mpa:.0f} MPa")


def _margin_text(margins):
    names = {("rpm", "down"): "RPM down", ("rpm", "up"): "RPM up",
             ("wob_kn", "down"): "WOB down", ("wob_kn", "up"): "WOB up"}
    return "; ".join(f"{names[m.axis, m.direction]} {m.text('RPM' if m.axis == 'rpm' else 'kN')}"
                     for m in margins)


def _counts(ds, k):
    regime = ds["regime"].values[..., k]
    return ", ".join(f"{r.replace('_', ' ')} {int(np.sum(regime == r))}" for r in FIELD_REGIMES
                     if np.any(regime == r))


def report_markdown(advice: Advice, image: str | None = IMAGE_NAME) -> str:
    """The one-page report of an :class:`Advice` as Markdown (``image``: the map's picture)."""
    rig, ds, rec = advice.rig, advice.map, advice.recommendation
    b = boundaries(rig)
    g = rig.params(rpm=1.0, wob_kn=0.0)
    s = advice.settings
    starts = rec.starts
    kicks = ", ".join(f"'{k}' (bit speed {1 + v:g} x nominal)" for k, v in s["starts"].items())
    lines = [f"# drillsim advise: {rig.name or 'a rig'}", ""]
    if rig.source:
        lines += [f"Where the numbers come from: {' '.join(rig.source.split())}", ""]
    lines += [
        "## The rig as the model sees it", "",
        f"- String stiffness C = {rig.stiffness:.1f} N m/rad, BHA inertia I = {rig.inertia:.1f} "
        f"kg m^2 and mass M = {rig.mass:.0f} kg; the groups n = {g.n}, psi = {g.psi:.3g}, "
        f"beta = {g.beta:.3g}, lam = {g.lam:.4g}.",
        f"- The bit drills above **{b.not_drilling_wob_kn:.1f} kN** (the wearflat weight); below "
        f"**{b.axial_stability_rpm:.0f} RPM** it vibrates axially and bounces above "
        f"**{b.bouncing_wob_kn:.1f} kN**; above that speed the axial vibration dies out "
        "(the paper's lines, section 4.3 and (4.20)).",
        f"- beta = {b.beta:.3g}: " + ("above 1, the torsional motion is damped at every speed "
                                      "(section 5.3)." if b.beta_above_one else
                                      "below 1, no torsional damping is guaranteed (section 5.3"
                                      f"; beta > 1 would need a wearflat friction coefficient "
                                      f"above {b.friction_for_beta_one:.2f})."),
        f"- Torsional period 2 pi sqrt(I/C) = {b.torsional_period_s:.2f} s.", "",
        "## The operating map", "",
        f"![operating map]({image})", "",
        f"{ds.sizes['rpm']} x {ds.sizes['wob_kn']} points, {ds['rpm'].values[0]:.0f} to "
        f"{ds['rpm'].values[-1]:.0f} RPM and {ds['wob_kn'].values[0]:.1f} to "
        f"{ds['wob_kn'].values[-1]:.1f} kN, each the full model run {s['revolutions']:g} bit "
        f"revolutions from each start: {kicks}.", ""]
    for k, start in enumerate(starts):
        lines.append(f"- From '{start}': {_counts(ds, k)}.")
    lines += [f"- The starts' regimes differ at {int(ds['starts_differ'].sum())} of "
              f"{ds['starts_differ'].size} points (dots on the map).", "",
              f"## Recommendation (severity at most {rec.severity_limit:g})", ""]
    if rec.best is None:
        lines += ["**No point of the map is safe from every start**: each point either bounces, "
                  "does not drill, or from some start swings the bit speed beyond the limit "
                  "(now, or soon at the rate its oscillation grows).", ""]
    else:
        lines += [f"Safe from every start: {100 * rec.safe_share:.0f} % of the map. Fastest: "
                  + _point_text(rec.best) + ".", "",
                  f"- Margins to the edge of the safe window: {_margin_text(rec.margins)}.",
                  "- To the paper's lines: " + _line_text(rec.line_margins) + ".", ""]
        if len(rec.points) > 1:
            lines += ["| RPM | WOB (kN) | ROP (m/h) | severity | torque (kN m) | MSE (MPa) |",
                      "| --- | --- | --- | --- | --- | --- |"]
            lines += [f"| {p.rpm:.0f} | {p.wob_kn:.1f} | {p.rop_m_per_h:.1f} | {p.severity:.2f} | "
                      f"{p.mean_torque_kn_m:.2f} | {p.mse_mpa:.0f} |" for p in rec.points]
            lines.append("")
    for start in starts:
        p = rec.best_by_start[start]
        share = 100 * rec.safe_by_start[start].mean()
        if p is None:
            lines.append(f"- From '{start}' alone: no safe point.")
        else:
            lines.append(f"- From '{start}' alone: {share:.0f} % of the map is safe; fastest "
                         + _point_text(p)
                         + f"; margins {_margin_text(rec.margins_by_start[start])}.")
    lines += ["", "A point is safe from a start when, run from it, the bit drilled through the "
              f"run and its stick-slip severity (max - min)/(2 mean) of the bit speed was at most "
              f"{rec.severity_limit:g} (for an oscillation still growing, the severity it "
              "grows to: unbounded below the axial-stability speed, where the paper predicts "
              "an unstable torsional equilibrium; above it, what it would reach growing as "
              "long again at its measured rate). "
              "The model knows no torque, power or bit-wear limit: a window that reaches the "
              "edge of the map is bounded by the range explored, not by the model.", ""]
    if advice.designs:
        d = advice.designs[0].recommendation
        lines += ["## What would change it", "",
                  f"Each design change gets its own map ({d.rpm.size} x {d.wob_kn.size} points "
                  "over the same ranges) and its own recommendation:", "",
                  design_table(advice.designs), ""]
    lines += ["## Read with care", "",
              "- The numbers are the model's: one rigid BHA on a torsional spring, a vertical "
              "hole, no damping but the bit's, the drag-bit laws of Detournay & Defourny "
              "(1992). Values of the rig file that are assumptions stay assumptions here.",
              f"- Regimes: {', '.join(FIELD_REGIMES)}; a speed swing above "
              f"{STEADY_SEVERITY:g} (severity) counts as torsional vibration. The rules and "
              "every output are explained in drillsim's docs, 'For drillers'.", ""]
    return "\n".join(lines)


def _line_text(m):
    parts = [f"{m['not_drilling_kn']:.1f} kN above the wearflat weight"]
    if math.isfinite(m.get("bouncing_kn", math.nan)):
        parts.append(f"{m['bouncing_kn']:.1f} kN below the bouncing weight")
    side = "above" if m["axial_stability_rpm"] >= 0 else "below"
    parts.append(f"{abs(m['axial_stability_rpm']):.0f} RPM {side} the axial-stability speed")
    return ", ".join(parts)


def write_report(advice: Advice, out: str | os.PathLike) -> Path:
    """Write ``report.md``, ``operating-map.png`` and ``operating-map.nc`` into ``out``.

    Parameters
    ----------
    advice : Advice
    out : str or os.PathLike
        A directory (created if needed; it may exist, but not as a file).

    Returns
    -------
    pathlib.Path
        The report's path.
    """
    from ..figures.operating_map import plot_operating_map

    V.instance("advice", advice, Advice, "a drillsim.advise.Advice")
    out = V.output_directory("out", out)
    out.mkdir(parents=True, exist_ok=True)
    fig = plot_operating_map(advice.map, severity_limit=advice.recommendation.severity_limit)
    fig.savefig(out / IMAGE_NAME, dpi=110)
    tmp = out / f".tmp-{os.getpid()}-{MAP_NAME}"
    advice.map.to_netcdf(tmp)
    os.replace(tmp, out / MAP_NAME)
    path = out / REPORT_NAME
    path.write_text(report_markdown(advice, IMAGE_NAME), encoding="utf-8")
    return path.resolve()
