"""Design sensitivity of the recommendation: how the safe window and the best rate move.

:mod:`drillsim.field.sensitivity` changes one design quantity of a rig by a stated step
(a blade more, 10 % more wearflat, friction, pipe length or size, collar length hence
BHA mass) and recomputes the groups and the analytical lines.  Here each changed rig
gets its own operating map over the same RPM and WOB axes and its own
:func:`~drillsim.advise.recommend`, so the table says how the *simulated* safe window
and the best rate of penetration move, next to the lines.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from ..field.boundaries import FieldBoundaries, boundaries
from ..field.rig import Rig
from ..field.sensitivity import DEFAULT_CHANGES, DesignChange, designs
from ..units import check_system, display_unit, to_display
from .operating_map import operating_map
from .recommend import default_severity, recommend

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray
    from numpy.typing import ArrayLike

__all__ = ["DesignRow", "design_sensitivity", "design_table", "design_notes", "COLUMN_NOTES"]

#: What each column of :func:`design_table` says, in a driller's words.
COLUMN_NOTES = (
    ("drills above", "the wearflat weight: below it the bit only rubs the rock"),
    ("bounces above", "twice the wearflat weight: above it, below the next column's speed, "
                      "the bit's axial vibration grows until it leaves the rock (4.20)"),
    ("smooth above", "the axial-stability speed: above it the axial vibration dies out"),
    ("safe, every start", "the share of the map's points safe whichever way the bit was "
                          "started, and within the rig's limits"),
    ("fastest, every start", "the highest rate of penetration among them, and where"),
    ("safe from / fastest from", "the same for the one start named"),
    ("its window's edges", "the lowest RPM of that start's safe window at its fastest point's "
                           "WOB, and the lowest WOB at its RPM (midway between the last unsafe "
                           "and the first safe point; 'map edge' where the window reaches it)"),
)


@dataclasses.dataclass(frozen=True)
class DesignRow:
    """One design (the rig as it is, or one change), its recommendation and the operating
    map it was made from (``map``: an ``xarray.Dataset``, None for a row built without)."""

    label: str
    boundaries: FieldBoundaries
    recommendation: object
    map: object = None


def design_sensitivity(rig: Rig, *, rpm: ArrayLike, wob: ArrayLike,
                       changes: Sequence[DesignChange] = DEFAULT_CHANGES,
                       severity_limit: float | None = None,
                       base_map: xarray.Dataset | None = None, **map_kwargs) -> list:
    """The recommendation of ``rig`` and of each changed design, on one grid.

    Parameters
    ----------
    rig : drillsim.field.Rig
    rpm, wob : sequence of float
        The axes of every map [rev/min], [kN].
    changes : sequence of drillsim.field.DesignChange
        Default :data:`drillsim.field.sensitivity.DEFAULT_CHANGES` (one blade more, 10 % more of
        the wearflat length, its friction, the pipe length, the pipe diameters and the
        collar length).
    severity_limit : float, optional
        As in :func:`~drillsim.advise.recommend` (default the rig's ``[limits]`` severity,
        else 0.5).
    base_map : xarray.Dataset, optional
        The map of ``rig`` itself on these axes, if already computed: the first row is
        then made from it (``drillsim advise`` passes its main map, so that the table's
        first row and the report's recommendation are one map's).
    **map_kwargs
        Passed to :func:`~drillsim.advise.operating_map` (starts, revolutions,
        executor, workers, progress, ...).

    Returns
    -------
    list of DesignRow
        First the design as it is (label ``"as designed"``), then one per change.
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    severity_limit = V.real("severity_limit", default_severity(rig, severity_limit), gt=0)
    if base_map is not None:
        _check_axes(base_map, rpm, wob)
    rows = []
    for k, (label, design) in enumerate(designs(rig, changes)):
        ds = base_map if (k == 0 and base_map is not None) else operating_map(
            design, rpm=rpm, wob=wob, **map_kwargs)
        rows.append(DesignRow(label, boundaries(design),
                              recommend(design, ds, severity_limit=severity_limit), ds))
    return rows


def _check_axes(ds, rpm, wob):
    """Refuse a base map whose axes are not ``rpm`` and ``wob`` (every row on one grid)."""
    for name, coord, values in (("rpm", "rpm", rpm), ("wob", "wob_kn", wob)):
        have, want = np.asarray(ds[coord].values, dtype=float), np.asarray(values, dtype=float)
        if have.shape != want.shape or not np.allclose(have, want, rtol=1e-12, atol=0.0):
            raise ValueError(f"base_map: its {coord} axis ({have.size} values from "
                             f"{have[0]:g} to {have[-1]:g}) is not {name} ({want.size} values"
                             f"{f' from {want[0]:g} to {want[-1]:g}' if want.size else ''}): "
                             "the base map must be on the design maps' grid")


def _best(point, units):
    if point is None:
        return "none"
    rop, _ = to_display("axial_speed", point.rop_m_per_h, units, "m/h")
    wob, unit = to_display("force", point.wob_kn, units, "kN")
    return f"{rop:.1f} at {point.rpm:.0f} RPM, {wob:.1f} {unit}"


def _edges(point, margins, units):
    """The safe window's edges below ``point``, along RPM and along WOB, as text."""
    if point is None:
        return "none"
    m = {(x.axis, x.direction): x for x in margins}
    rpm, wob = m["rpm", "down"], m["wob_kn", "down"]
    low, unit = to_display("force", point.wob_kn - wob.value, units, "kN")
    return (f"{point.rpm - rpm.value:.0f} RPM{'' if not rpm.open else ' (map edge)'}, "
            f"{low:.1f} {unit}{'' if not wob.open else ' (map edge)'}")


def _same_outcome(a, b):
    """The two recommendations have the same safe points and the same fastest points."""
    ra, rb = a.recommendation, b.recommendation
    return (np.array_equal(ra.safe, rb.safe)
            and all(np.array_equal(ra.safe_by_start[s], rb.safe_by_start[s]) for s in ra.starts)
            and [(p.rpm, p.wob_kn) for p in ra.points] == [(p.rpm, p.wob_kn) for p in rb.points]
            and all((ra.best_by_start[s] is None) == (rb.best_by_start[s] is None)
                    and (ra.best_by_start[s] is None or (ra.best_by_start[s].rpm,
                                                         ra.best_by_start[s].wob_kn)
                         == (rb.best_by_start[s].rpm, rb.best_by_start[s].wob_kn))
                    for s in ra.starts))


def design_notes(rows: list) -> list:
    """Why a design change moves nothing, for each row whose outcome is the design's own.

    A change whose analytical lines are those of the design as it is (they depend on the
    bit, the rock and the BHA only: the wearflat weight, the bouncing weight and the
    axial-stability speed contain neither the string's stiffness ``C`` nor the inertia
    ``I``, nor, on a resolved string, the pipe's inertia) and whose map has the same safe points and fastest points is explained so; a
    change that moves the lines but not the outcome on the grid is said to, with the grid.

    Returns
    -------
    list of str
        One sentence per such row (Markdown).
    """
    rows = list(rows)
    base, notes = rows[0], []
    for r in rows[1:]:
        if not _same_outcome(base, r):
            continue
        same_lines = all(math.isclose(getattr(r.boundaries, k), getattr(base.boundaries, k),
                                      rel_tol=1e-9)
                         for k in ("not_drilling_wob_kn", "bouncing_wob_kn",
                                   "axial_stability_rpm"))
        grid = f"{base.recommendation.rpm.size} x {base.recommendation.wob_kn.size}"
        if same_lines:
            notes.append(f"**{r.label}** moves nothing: it leaves the lines where they are (they "
                         "depend on the bit, the rock and the BHA only, not on the string "
                         "above them: its stiffness, the time scale it sets and, on a "
                         "resolved string, the pipe's inertia), and on this "
                         f"{grid} grid its safe points and fastest points are the design's own.")
        else:
            notes.append(f"**{r.label}** moves the lines, but by less than a step of this "
                         f"{grid} grid: its safe points and fastest points are the design's own.")
    return notes


def design_table(rows: list, start: str | None = None, units: str = "si") -> str:
    """The rows of :func:`design_sensitivity` as a Markdown table.

    Columns: the design; its analytical lines (the weights above which it drills and
    bounces, the speed above which the axial vibration dies out); the share of the map
    safe from every start and the fastest point there; the same from ``start`` alone
    (default: the first start of the maps), with the edges of that start's safe window
    below its fastest point (the lowest RPM at its WOB, the lowest WOB at its RPM).
    ``units``: ``"si"`` (kN, m/h) or ``"imperial"`` (klbf, ft/h).
    """
    rows = list(rows)
    if not rows or not all(isinstance(r, DesignRow) for r in rows):
        raise ValueError("rows must be a non-empty sequence of DesignRow")
    start = start or rows[0].recommendation.starts[0]
    V.choice("start", start, rows[0].recommendation.starts)
    units = check_system(units)
    force, speed = display_unit("force", units), display_unit("axial_speed", units)
    head = (f"| design | drills above ({force}) | bounces above ({force}) | smooth above (RPM) | "
            f"safe, every start | fastest, every start ({speed}) | "
            f"safe from {start} | fastest from {start} ({speed}) | its window's edges |")
    rule = "|" + " --- |" * 9
    body = []
    for r in rows:
        rec, b = r.recommendation, r.boundaries
        own = rec.best_by_start[start]
        drills, bounces = (to_display("force", w, units, "kN")[0]
                           for w in (b.not_drilling_wob_kn, b.bouncing_wob_kn))
        body.append(f"| {r.label} | {drills:.1f} | {bounces:.1f} | "
                    f"{b.axial_stability_rpm:.0f} | {100 * rec.safe_share:.0f} % | "
                    f"{_best(rec.best, units)} | {100 * rec.safe_by_start[start].mean():.0f} % | "
                    f"{_best(own, units)} | {_edges(own, rec.margins_by_start[start], units)} |")
    return "\n".join([head, rule] + body)
