"""The whole advice for a rig, and its one-page report (Markdown and HTML, with the map's picture).

:func:`advise` computes the operating map of a rig over its ``[operating]`` ranges,
the recommendation at a severity limit and the design-sensitivity table, and for a rig
with a ``[top_drive]`` the same map and recommendation with the soft-torque tuning of
that drive (``docs/control.md``), set against the paper's stiff drive;
:func:`write_report` writes ``report.md``, the map's picture ``operating-map.png``
and the map itself ``operating-map.nc`` into a directory.  ``drillsim advise rig.toml``
is these two calls.  This module draws (through :mod:`drillsim.figures.operating_map`),
so it sits above the figures; the rest of :mod:`drillsim.advise` does not draw.
"""

from __future__ import annotations

import dataclasses
import io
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
from ..units import check_system, to_display
from ..sweeps import START_DIM
from .html import markdown_to_html
from .operating_map import DEFAULT_RESOLUTION, DEFAULT_STARTS, MAP_REVOLUTIONS, operating_map
from .plot import plot_operating_map
from .recommend import default_severity, recommend
from .regimes import FIELD_REGIMES, STEADY_SEVERITY
from .sensitivity import COLUMN_NOTES, design_notes, design_sensitivity, design_table
from .startup import RAMP, WAY_TEXT, split_points, startup_runs, startup_safe

if TYPE_CHECKING:
    import concurrent.futures as cf
    from collections.abc import Callable, Sequence
    import xarray
    from matplotlib.figure import Figure
    from ..field.sensitivity import DesignChange
    from .recommend import OperatingPoint
    from ..sweeps.engine import SweepProgress

__all__ = ["Advice", "advise", "report_markdown", "write_report", "QUICK", "FULL",
           "REPORT_NAME", "IMAGE_NAME", "MAP_NAME", "HTML_NAME", "TUNED_IMAGE_NAME",
           "TUNED_MAP_NAME", "STARTUP_NAME", "design_map_name"]

#: The file names written by :func:`write_report`.
REPORT_NAME, IMAGE_NAME, MAP_NAME = "report.md", "operating-map.png", "operating-map.nc"
#: The picture and the map with the soft-torque tuning of the rig's top drive.
TUNED_IMAGE_NAME, TUNED_MAP_NAME = "operating-map-soft-torque.png", "operating-map-soft-torque.nc"
#: The self-contained HTML page of the report (its picture embedded).
HTML_NAME = "report.html"
#: The start-up runs (:func:`drillsim.advise.startup.startup_runs`).
STARTUP_NAME = "start-up.nc"

#: The grid (points along RPM and WOB) of every map of the report -- the main map, the
#: top drive's tuning, each design change -- and the revolutions of each point.
FULL = {"resolution": (DEFAULT_RESOLUTION, DEFAULT_RESOLUTION), "revolutions": MAP_REVOLUTIONS}
#: ``--quick``: a coarse look, not the final numbers (every map on 10 x 8 points: about the
#: cost of the former 16 x 12 main and tuned maps with 8 x 6 design maps).
QUICK = {"resolution": (10, 8), "revolutions": 100}


@dataclasses.dataclass(frozen=True, repr=False)
class Advice(Display):
    """Everything :func:`advise` computed: the rig, the maps, the recommendation, the designs.

    ``tuning``, for a rig with a ``[top_drive]`` (and ``tuning=True``): ``{"top_drive":``
    the proposed soft-torque tuning (a :class:`~drillsim.field.RigTopDrive`), ``"map":``
    the operating map with it, ``"recommendation":`` its recommendation``}``; None
    otherwise.  ``map`` and ``recommendation`` are the paper's stiff drive's.
    ``startup``: the start-up runs at the points where one start is safe and another is
    not (:func:`drillsim.advise.startup.startup_runs`), None where there are none.
    """

    rig: Rig
    map: object
    recommendation: object
    designs: list
    settings: dict
    tuning: dict | None = None
    startup: object = None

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
        (:func:`drillsim.advise.plot.plot_operating_map`); returns the Figure."""
        return plot_operating_map(self.map, self.settings["severity_limit"], fig=fig)


def _axes(rig, shape):
    if rig.operating is None:
        raise ValueError(f"the rig {rig.name!r} has no [operating] table: give the ranges of "
                         "RPM and WOB to explore, e.g. rpm = [\"40 rpm\", \"200 rpm\"] and "
                         "wob = [\"10 kN\", \"60 kN\"]")
    return (np.linspace(*rig.operating.rpm, shape[0]), np.linspace(*rig.operating.wob_kn, shape[1]))


def advise(rig: Rig, *, severity_limit: float | None = None, quick: bool = False,
           starts: dict | None = DEFAULT_STARTS,
           changes: Sequence[DesignChange | str] = DEFAULT_CHANGES, designs: bool = True,
           executor: cf.Executor | None = None, workers: int | None = None,
           progress: bool | Callable[[SweepProgress], object] = True,
           store: str | os.PathLike | None = None, tuning: bool = True,
           startup: bool = True) -> Advice:
    """The operating map, the recommendation and the design sensitivity of a rig.

    Parameters
    ----------
    rig : drillsim.field.Rig
        With an ``[operating]`` table (the ranges of RPM and WOB explored).
    severity_limit : float, optional
        As in :func:`~drillsim.advise.recommend` (default the rig's ``[limits]``
        severity, else 0.5).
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
    tuning : bool
        For a rig whose ``[top_drive]`` has an inertia: map it again with the soft-torque
        tuning of that drive (:meth:`~drillsim.field.RigTopDrive.tuned`) and recommend on
        that map too (about the cost of the main map again); False skips it.
    startup : bool
        Where one start is safe and another is not: start the bit the ways a driller
        does at up to three such points (:mod:`drillsim.advise.startup`), with the
        paper's stiff drive, the rig's ``[top_drive]`` and its tuning (a few seconds);
        False skips it.

    Returns
    -------
    Advice

    Notes
    -----
    A rig with a ``[string]`` table is mapped on its resolved string (the main map, the
    design maps and the tuning map, :func:`~drillsim.advise.operating_map`, the controlled
    drives at its top, ``docs/string.md``), and its start-up runs are on it too;
    ``settings["string"]`` says so.
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    severity_limit = V.real("severity_limit", default_severity(rig, severity_limit), gt=0)
    settings = dict(QUICK if quick else FULL, severity_limit=severity_limit, quick=bool(quick),
                    starts=dict(starts))
    rpm, wob = _axes(rig, settings["resolution"])
    if rig.string_model is not None:
        settings["string"] = ("resolved ([string]): every map and start-up run, the top drives "
                              "at its top")
    run = dict(starts=starts, revolutions=settings["revolutions"], executor=executor,
               workers=workers, progress=progress)
    ds = operating_map(rig, rpm=rpm, wob=wob, store=store, **run)
    rec = recommend(rig, ds, severity_limit=severity_limit)
    tuned = None
    if tuning and rig.top_drive is not None and rig.top_drive.controller != "stiff":
        proposed = rig.top_drive.tuned(rig)
        tuned_ds = operating_map(rig, rpm=rpm, wob=wob, top_drive=proposed, **run)
        tuned = {"top_drive": proposed, "map": tuned_ds,
                 "recommendation": recommend(rig, tuned_ds, severity_limit=severity_limit)}
    rows = []
    if designs:
        rows = design_sensitivity(rig, rpm=rpm, wob=wob, changes=changes,
                                  severity_limit=severity_limit, base_map=ds, **run)
    runs = None
    points = split_points(rec, ds) if startup else []
    if points:
        drives = {"stiff": None}
        if rig.top_drive is not None and rig.top_drive.controller != "stiff":
            drives["the rig's top drive"] = rig.top_drive
        if tuned is not None:
            drives["soft-torque tuning"] = tuned["top_drive"]
        runs = startup_runs(rig, points, drives=drives, revolutions=settings["revolutions"])
    return Advice(rig, ds, rec, rows, settings, tuned, runs)


class _Units:
    """The report's numbers in a unit system: ``u('force', 50.0)`` -> ``"11.2 klbf"``."""

    #: The unit each figure is kept in, and the digits shown per unit.
    _STORED = {"force": "kN", "torque": "kN m", "axial_speed": "m/h", "stress": "MPa"}
    _DIGITS = {"kN": 1, "klbf": 1, "kN m": 2, "ft lbf": 0, "m/h": 1, "ft/h": 0, "MPa": 0,
               "psi": 0}

    def __init__(self, units):
        self.system = check_system(units)

    def __call__(self, kind, value):
        v, unit = to_display(kind, value, self.system, self._STORED[kind])
        return f"{v:.{self._DIGITS[unit]}f} {unit}"

    def scale(self, kind):
        """``(units of the system per stored unit, the unit)``."""
        return to_display(kind, 1.0, self.system, self._STORED[kind])


def _point_text(p, u):
    return (f"**{p.rpm:.0f} RPM and {u('force', p.wob_kn)}**: {u('axial_speed', p.rop_m_per_h)}, "
            f"severity {p.severity:.2f}, torque {u('torque', p.mean_torque_kn_m)}, MSE "
            f"{u('stress', p.mse_mpa)}")


def _margin_text(margins, u):
    names = {("rpm", "down"): "RPM down", ("rpm", "up"): "RPM up",
             ("wob_kn", "down"): "WOB down", ("wob_kn", "up"): "WOB up"}
    scale, unit = u.scale("force")
    return "; ".join(f"{names[m.axis, m.direction]} "
                     + (m.text("RPM") if m.axis == "rpm" else m.text(unit, scale))
                     for m in margins)


def _edge_text(margins):
    """Where a best point's window reaches the map's edge with no limit there, the suggestion
    to widen the range ("" if it does not)."""
    edge = [m for m in margins if m.open]
    if not edge:
        return ""
    sides = {("rpm", "down"): "lowest RPM", ("rpm", "up"): "highest RPM",
             ("wob_kn", "down"): "lowest WOB", ("wob_kn", "up"): "highest WOB"}
    where = " and ".join(sides[m.axis, m.direction] for m in edge)
    keys = " and ".join(sorted({"rpm" if m.axis == "rpm" else "wob" for m in edge}))
    return (f"**on the edge of the map** ({where}), with no limit of the rig there: the window, "
            f"and perhaps a faster point, go on beyond the range explored; widen the rig's "
            f"[operating] {keys} (or give its [limits]) and map again")


def _startup_text(advice, u):
    """How to start: at the points where one start is safe and another is not, which one,
    and how the ways a driller starts the bit land there (:mod:`drillsim.advise.startup`).

    The map's starts are the bit's speed when the run begins with the weight on and the
    string wound to the drilling torque; the start-up runs start from the string at rest.
    """
    rec, kicks = advice.recommendation, advice.settings["starts"]
    starts = rec.starts
    if len(starts) < 2:
        return []
    safe = np.stack([rec.safe_by_start[s] for s in starts], axis=-1)
    split = safe.any(axis=-1) & ~safe.all(axis=-1)
    if not split.any():
        return []
    counts = {s: int(np.sum(split & safe[..., k])) for k, s in enumerate(starts)}
    parts = ", ".join(f"from '{s}' at {n}" for s, n in counts.items())
    first = max(counts, key=counts.get)
    speeds = ", ".join(f"'{s}' at {1 + kicks[s]:g} x the set speed" for s in starts)
    lines = ["## Starting up", "",
             f"At {int(split.sum())} points one start is safe and another is not: the point "
             f"is safe {parts}. Two states coexist there, and how the bit is started decides "
             f"which it lands on; of the map's starts, '{first}' is safe most often. Each "
             f"start of the map is a run that begins with the weight on, the string wound to "
             f"the drilling torque and the bit turning at a speed ({speeds}).", ""]
    return lines + _startup_runs_text(advice, u)


def _way_text(way, ramp_s):
    return WAY_TEXT[way].format(ramp=ramp_s)


def _run_cell(runs, safe, i, k, u):
    """One start-up run in words: safe or not, its regime and severity."""
    regime = str(runs["regime"].values[i, k]).replace("_", " ")
    sev = float(runs["severity_projected"].values[i, k])
    exceeded = str(runs["limit_exceeded"].values[i, k])
    text = regime + (f", {sev:.2f}" if math.isfinite(sev) else
                     ", growing on" if sev == math.inf else
                     f" {float(runs['time_simulated_s'].values[i, k]):.1f} s after the start"
                     if regime == "bouncing" else "")
    if exceeded:
        text += f", beyond the {exceeded.replace('_', ' ')} limit"
    return f"**safe** ({text})" if safe[i, k] else f"unsafe ({text})"


def _startup_runs_text(advice, u):
    """The table of the start-up runs and what it says (Markdown lines)."""
    runs = advice.startup
    if runs is None:
        return []
    limit = advice.recommendation.severity_limit
    safe = startup_safe(runs, limit)
    points = [f"{r:.0f} RPM, {u('force', w)}" for r, w in zip(runs["rpm"].values,
                                                               runs["wob_kn"].values)]
    names = [f"{_way_text(w, r)} ({d})" for w, d, r in zip(
        runs["way"].values, runs["drive"].values, runs["ramp_s"].values)]
    lines = [f"At {len(points)} of these points (the fastest, the middle and the slowest of "
             "them by rate of penetration) the bit was started the ways a driller does, each "
             "run from the string at rest (no torque in it) and the bit at rest on the "
             "bottom, then measured as a point of the map is (the map's "
             f"{runs.attrs['startup_revolutions']:g} revolutions after the start, the "
             f"first {runs.attrs['startup_transient']:.3g} discarded) and counted safe by the "
             f"same rule (severity at most {limit:g}, within the limits); the runs are in "
             f"{STARTUP_NAME}:", "",
             "| way of starting (drive) | " + " | ".join(points) + " |",
             "| --- |" + " --- |" * len(points)]
    lines += [f"| {name} | " + " | ".join(_run_cell(runs, safe, i, k, u)
                                           for i in range(len(points))) + " |"
              for k, name in enumerate(names)]
    every = [names[k] for k in range(len(names)) if safe[:, k].all()]
    never = [names[k] for k in range(len(names)) if not safe[:, k].any()]
    lines += [""]
    if every:
        lines.append(f"**Start so**: {'; or '.join(every)}: safe at every point tried.")
    else:
        lines.append("**No way of starting tried is safe at every point tried**: the table "
                     "says which is, point by point.")
    if never:
        lines.append("")
        lines.append(f"**Not so**: {'; '.join(never)}: unsafe at every point tried.")
    ramps = sorted({float(r) for r, w in zip(runs["ramp_s"].values, runs["way"].values)
                    if w == RAMP})
    lines += ["", "The model's weight on bit is constant: the weight comes on at once (onto a "
              "bit already turning at the set speed, or before it turns), so a gradual "
              "application of the weight was not simulated; the map's start near the "
              "equilibrium is its end, the weight on and the string wound to the drilling "
              "torque."
              + (f" The ramps of the set-point tried: {', '.join(f'{r:g} s' for r in ramps)}"
                 " from rest to the set speed, the weight on." if ramps else ""), ""]
    return lines


def _share(safe):
    return f"{100 * float(np.mean(safe)):.0f} %"


def _swing_text(p, u):
    """A point's surface-torque swing, or "-" where the top is not modelled (stiff)."""
    return "-" if not math.isfinite(p.surface_torque_swing_kn_m) else \
        u("torque", p.surface_torque_swing_kn_m)


def _dying_text(ds, best):
    """Where the tuned map's fastest point still swings (beyond the steady severity) from a
    start but its swing is dying out (rms ratio of the window's halves below 1): say so."""
    if best is None:
        return []
    i = int(np.flatnonzero(ds["rpm"].values == best.rpm)[0])
    j = int(np.flatnonzero(ds["wob_kn"].values == best.wob_kn)[0])
    dying = [(str(s), float(r)) for s, sev, r in zip(ds[START_DIM].values,
                                                     ds["severity"].values[i, j],
                                                     ds["rms_ratio"].values[i, j])
             if sev > STEADY_SEVERITY and r < 1.0]
    if not dying:
        return []
    parts = ", ".join(f"from '{s}' the rms of the window's second half is {r:.2g} of the first's"
                      for s, r in dying)
    return ["", f"At the fastest point the swing is dying out ({parts}): its severity and its "
                "surface-torque swing are those of the window, and a longer run settles "
                "lower."]


def _tuning_text(advice, u, image):
    """The section on the top drive: the proposed soft-torque tuning against the stiff drive."""
    t = advice.tuning
    if t is None:
        return []
    rig, stiff, tuned = advice.rig, advice.recommendation, t["recommendation"]
    j = rig.top_drive.inertia / rig.inertia
    starts = stiff.starts
    lines = ["## The top drive's tuning", "",
             f"The rig's top drive: {rig.top_drive.text()}. Proposed: **{t['top_drive'].text()}**"
             f" (K_p = 2 sqrt(C J), K_i = J C / I with the string's C and the BHA's I: "
             f"j = J/I = {j:.3g}, the most damping a PI gives the string's torsional mode, "
             f"ratio 1/(2 sqrt(j)) = {0.5 / math.sqrt(j):.3f}; drillsim's docs, 'The top "
             "drive and its controller'). The map was run again with it, every point from "
             f"the same starts ({TUNED_MAP_NAME}, on the grid above; the numbers of this "
             "section are read from it):", "",
             f"![operating map with the soft-torque tuning]({image})", "",
             "| top drive | safe from every start | "
             + " | ".join(f"from '{s}' alone" for s in starts)
             + " | fastest safe point | severity | surface-torque swing |",
             "| --- | --- | " + " | ".join("---" for _ in starts) + " | --- | --- | --- |"]
    for name, rec in (("stiff (the paper's)", stiff), ("soft-torque tuning", tuned)):
        best = rec.best
        point = ("none | - | -" if best is None else
                 f"{best.rpm:.0f} RPM, {u('force', best.wob_kn)}, "
                 f"{u('axial_speed', best.rop_m_per_h)} | {best.severity:.2f} | "
                 f"{_swing_text(best, u)}")
        lines.append(f"| {name} | {_share(rec.safe)} | "
                     + " | ".join(_share(rec.safe_by_start[s]) for s in starts)
                     + f" | {point} |")
    lines += ["", "The surface-torque swing is max - min of the torque at the top of the "
              "string over the measured window, what the rig floor reads; the stiff drive's "
              "top is not modelled (-). The severity is the bit speed's, as above."]
    lines += _dying_text(t["map"], tuned.best)
    if tuned.points:
        cells = [(u("force", p.wob_kn), u("axial_speed", p.rop_m_per_h), _swing_text(p, u))
                 for p in tuned.points]
        lines += ["", "The fastest safe points with the tuning:", "",
                  f"| RPM | WOB ({cells[0][0].split(' ', 1)[1]}) | ROP "
                  f"({cells[0][1].split(' ', 1)[1]}) | severity | surface-torque swing |",
                  "| --- | --- | --- | --- | --- |"]
        lines += [f"| {p.rpm:.0f} | {c[0].split(' ', 1)[0]} | {c[1].split(' ', 1)[0]} | "
                  f"{p.severity:.2f} | {c[2]} |" for p, c in zip(tuned.points, cells)]
    lines += ["", "The tuning is the model's: the lumped string (one rigid BHA on a "
              "torsional spring) under a PI on the top's speed, with no torque limit unless "
              "[top_drive] gives one; the rig's own controller (its [top_drive] gains) is "
              "not mapped here (drillsim.advise.operating_map(rig, top_drive=rig.top_drive) "
              "maps it).", ""]
    return lines


def _limits_text(rig, u):
    """The rig's limits, as the report states them."""
    if rig.limits is None or not rig.limits.given():
        return ["- The rig file gives no [limits] (top-drive torque and power, RPM and WOB "
                "ranges, the bit's speed rating, an ROP cap): nothing but the model bounds "
                "the window."]
    return ["- Respected, from every start: " + "; ".join(
        rig.limits.describe(name, u.system) for name in rig.limits.given() if name != "severity")
        + " (the torque is the mean torque on bit, the bit's speed its peak, the ROP its "
          "mean; drillsim.field.limits)."]


def _counts(ds, k):
    regime = ds["regime"].values[..., k]
    return ", ".join(f"{r.replace('_', ' ')} {int(np.sum(regime == r))}" for r in FIELD_REGIMES
                     if np.any(regime == r))


def report_markdown(advice: Advice, image: str | None = IMAGE_NAME, units: str = "si",
                    tuned_image: str | None = TUNED_IMAGE_NAME) -> str:
    """The one-page report of an :class:`Advice` as Markdown (``image``: the map's picture,
    ``tuned_image`` the map's with the top drive's tuning; ``units``: ``"si"`` or
    ``"imperial"``, the units of its weights, torques, rates and MSE)."""
    rig, ds, rec = advice.rig, advice.map, advice.recommendation
    u = _Units(units)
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
        f"- The bit drills above **{u('force', b.not_drilling_wob_kn)}** (the wearflat weight); "
        f"below **{b.axial_stability_rpm:.0f} RPM** it vibrates axially and bounces above "
        f"**{u('force', b.bouncing_wob_kn)}**; above that speed the axial vibration dies out "
        "(the paper's lines, section 4.3 and (4.20)).",
        f"- beta = {b.beta:.3g}: " + ("above 1, the torsional motion is damped at every speed "
                                      "(section 5.3)." if b.beta_above_one else
                                      "below 1, no torsional damping is guaranteed (section 5.3"
                                      f"; beta > 1 would need a wearflat friction coefficient "
                                      f"above {b.friction_for_beta_one:.2f})."),
        f"- Torsional period 2 pi sqrt(I/C) = {b.torsional_period_s:.2f} s"
        + (f"; the maps run the string {ds.attrs.get('drill_string')}, {s['string']}."
           if "string" in s else "."), "",
        "## The operating map", "",
        f"![operating map]({image})", "",
        f"{ds.sizes['rpm']} x {ds.sizes['wob_kn']} points, {ds['rpm'].values[0]:.0f} to "
        f"{ds['rpm'].values[-1]:.0f} RPM and {u('force', ds['wob_kn'].values[0])} to "
        f"{u('force', ds['wob_kn'].values[-1])}, each the full model run {s['revolutions']:g} bit "
        f"revolutions from each start: {kicks}. The map is {MAP_NAME}, beside this report: "
        "the counts below, the points of the start-up section and the recommendation are "
        "read from it.", ""]
    for k, start in enumerate(starts):
        lines.append(f"- From '{start}': {_counts(ds, k)}.")
    lines += [f"- The starts' regimes differ at {int(ds['starts_differ'].sum())} of "
              f"{ds['starts_differ'].size} points (dots on the map).", ""]
    lines += _startup_text(advice, u)
    lines += [f"## Recommendation (severity at most {rec.severity_limit:g})", ""]
    lines += _limits_text(rig, u) + [""]
    if rec.best is None:
        lines += ["**No point of the map is safe from every start**: each point either bounces, "
                  "does not drill, or from some start swings the bit speed beyond the limit "
                  "(now, or soon at the rate its oscillation grows).", ""]
    else:
        lines += [f"Safe from every start: {100 * rec.safe_share:.0f} % of the map. Fastest: "
                  + _point_text(rec.best, u) + ".", "",
                  f"- Margins to the edge of the safe window (the nearest regime edge or "
                  f"limit, and what lies beyond): {_margin_text(rec.margins, u)}.",
                  "- To the paper's lines: " + _line_text(rec.line_margins, u) + ".",
                  *([f"- The fastest point is {_edge_text(rec.margins)}."]
                    if _edge_text(rec.margins) else []), ""]
        if len(rec.points) > 1:
            cells = [(u('force', p.wob_kn), u('axial_speed', p.rop_m_per_h),
                      u('torque', p.mean_torque_kn_m), u('stress', p.mse_mpa)) for p in rec.points]
            heads = [c.split(" ", 1)[1] for c in cells[0]]
            lines += [f"| RPM | WOB ({heads[0]}) | ROP ({heads[1]}) | severity | torque "
                      f"({heads[2]}) | MSE ({heads[3]}) |",
                      "| --- | --- | --- | --- | --- | --- |"]
            lines += [f"| {p.rpm:.0f} | {' | '.join(c.split(' ', 1)[0] for c in cell[:2])} | "
                      f"{p.severity:.2f} | "
                      f"{' | '.join(c.split(' ', 1)[0] for c in cell[2:])} |"
                      for p, cell in zip(rec.points, cells)]
            lines.append("")
    for start in starts:
        p = rec.best_by_start[start]
        share = 100 * rec.safe_by_start[start].mean()
        if p is None:
            lines.append(f"- From '{start}' alone: no safe point.")
        else:
            lines.append(f"- From '{start}' alone: {share:.0f} % of the map is safe; fastest "
                         + _point_text(p, u)
                         + f"; margins {_margin_text(rec.margins_by_start[start], u)}"
                         + (f"; {_edge_text(rec.margins_by_start[start])}"
                            if _edge_text(rec.margins_by_start[start]) else "") + ".")
    lines += ["", "A point is safe from a start when, run from it, the bit drilled through the "
              f"run and its stick-slip severity (max - min)/(2 mean) of the bit speed was at most "
              f"{rec.severity_limit:g} (for an oscillation still growing, the severity it "
              "grows to: unbounded below the axial-stability speed, where the paper predicts "
              "an unstable torsional equilibrium; above it, what it would reach growing as "
              "long again at its measured rate), and it is within the rig's [limits]. "
              "The model itself knows no torque, power or bit-wear limit: a window that "
              "reaches the edge of the map where no limit is given is bounded by the range "
              "explored, not by the model.", ""]
    lines += _tuning_text(advice, u, tuned_image)
    if advice.designs:
        lines += ["## What would change it", "",
                  _design_source(advice.designs, rec), "",
                  design_table(advice.designs, units=units), "",
                  "The columns: " + "; ".join(f"*{name}*: {text}"
                                               for name, text in COLUMN_NOTES) + ".", ""]
        lines += [f"- {note}" for note in design_notes(advice.designs)]
        lines += [""] if design_notes(advice.designs) else []
    lines += ["## Read with care", "",
              "- The numbers are the model's: one rigid BHA on a torsional spring, a vertical "
              "hole, no damping but the bit's, the drag-bit laws of Detournay & Defourny "
              "(1992). Values of the rig file that are assumptions stay assumptions here.",
              f"- Regimes: {', '.join(FIELD_REGIMES)}; a speed swing above "
              f"{STEADY_SEVERITY:g} (severity) counts as torsional vibration. The rules and "
              "every output are explained in drillsim's docs, 'For drillers'.", ""]
    return "\n".join(lines)


def design_map_name(k: int) -> str:
    """The file of the ``k``-th design change's map (``k`` from 1; row 0 is the main map)."""
    return f"design-{k}.nc"


def _design_source(rows, rec):
    """Where the design table's numbers come from: which map each row was made of."""
    d = rows[0].recommendation
    grid = np.array_equal(d.rpm, rec.rpm) and np.array_equal(d.wob_kn, rec.wob_kn)
    same = grid and rows[0].map is not None and np.array_equal(d.safe, rec.safe)
    where = ("on the grid above (" if grid else "on a grid of its own (") + \
        f"{d.rpm.size} x {d.wob_kn.size} points"
    first = (f"the first row is the map above ({MAP_NAME})" if same else
             "the first row is the design as it is on that grid, not the map above, so its "
             "shares and edges may differ from those above")
    names = ", ".join(f"'{r.label}' {design_map_name(k)}" for k, r in enumerate(rows[1:], 1)
                      if r.map is not None)
    return (f"Each design change gets its own operating map {where}, the same starts and "
            f"revolutions) and its own recommendation at the same severity limit; {first}"
            + (f"; each other row's map is written beside this report ({names})" if names
               else "") + ".")


def _line_text(m, u):
    parts = [f"{u('force', m['not_drilling_kn'])} above the wearflat weight"]
    if math.isfinite(m.get("bouncing_kn", math.nan)):
        parts.append(f"{u('force', m['bouncing_kn'])} below the bouncing weight")
    side = "above" if m["axial_stability_rpm"] >= 0 else "below"
    parts.append(f"{abs(m['axial_stability_rpm']):.0f} RPM {side} the axial-stability speed")
    return ", ".join(parts)


def write_report(advice: Advice, out: str | os.PathLike, units: str = "si") -> Path:
    """Write ``report.md``, ``report.html``, ``operating-map.png`` and ``operating-map.nc``
    (and, with a tuning of the top drive, ``operating-map-soft-torque.png`` and ``.nc``;
    with design changes, the map of each, ``design-1.nc``, ``design-2.nc``, ... in the
    table's order, its label in the attribute ``design_label``).

    ``report.html`` is the same report as one self-contained page, the picture embedded
    (:mod:`drillsim.advise.html`).

    Parameters
    ----------
    advice : Advice
    out : str or os.PathLike
        A directory (created if needed; it may exist, but not as a file).
    units : str
        ``"si"`` or ``"imperial"``: the units of the report and of the picture's axes
        (the map's ``.nc`` stays in the units its variables name; its attribute
        ``report_units`` says which the report used).

    Returns
    -------
    pathlib.Path
        The report's path.
    """
    V.instance("advice", advice, Advice, "a drillsim.advise.Advice")
    units = check_system(units)
    out = V.output_directory("out", out)
    out.mkdir(parents=True, exist_ok=True)
    maps = [(advice.map, IMAGE_NAME, MAP_NAME, {})]
    if advice.tuning is not None:
        maps.append((advice.tuning["map"], TUNED_IMAGE_NAME, TUNED_MAP_NAME, {}))
    maps += [(row.map, None, design_map_name(k), {"design_label": row.label})
             for k, row in enumerate(advice.designs[1:], 1) if row.map is not None]
    if advice.startup is not None:
        maps.append((advice.startup, None, STARTUP_NAME, {}))
    pictures = {}
    for ds, image, name, attrs in maps:
        if image is not None:
            fig = plot_operating_map(ds, severity_limit=advice.recommendation.severity_limit,
                                     units=units)
            picture = io.BytesIO()
            fig.savefig(picture, format="png", dpi=110)
            pictures[image] = picture.getvalue()
            (out / image).write_bytes(pictures[image])
        tmp = out / f".tmp-{os.getpid()}-{name}"
        ds.assign_attrs(report_units=units, **attrs).to_netcdf(tmp)
        os.replace(tmp, out / name)
    path = out / REPORT_NAME
    text = report_markdown(advice, IMAGE_NAME, units)
    path.write_text(text, encoding="utf-8")
    page = markdown_to_html(text, f"drillsim advise: {advice.rig.name or 'a rig'}", pictures)
    (out / HTML_NAME).write_text(page, encoding="utf-8")
    return path.resolve()
