"""How to start the bit: runs that start it the ways a driller does, where two states coexist.

The operating map runs every point from starts that differ by the bit's speed alone
(:data:`~drillsim.advise.operating_map.DEFAULT_STARTS`), each with the string wound to
the drilling torque.  Where one start is safe and another is not, two states (the smooth
one and a swing or a stick-slip) coexist at that point, and how the bit gets there
decides which it lands on.  :func:`startup_runs` starts the bit at such points the ways
a driller does, each from the string at rest (untwisted: no torque in it, ``phi = T0``,
the model's torsional equation (2.11) with the torque ``T0 - phi`` of the string on the
bit) and the bit at rest axially (``u' = -v0``) on the bottom the drilling left (the
default history, ``docs/model.md``):

- :data:`SPIN_THEN_LOAD`, *spun up off bottom, then weight applied*: the bit turns at
  the set speed (``phi' = 0``) when the weight comes on; with a controlled top drive the
  top turns at the set speed too, its motor giving no torque (off bottom none is needed);
- :data:`LOAD_THEN_SPIN`, *weight first*: the bit at rest under the weight
  (``phi' = -omega0``), then turned; with the paper's stiff drive the top turns at the
  set speed at once, with a controlled one its set-point steps from rest to the set
  speed (the top at rest too);
- :data:`RAMP`, *weight first, then a ramp of the set-point* (a controlled top drive):
  the string at rest (:func:`drillsim.control.at_rest`) and the speed set-point rising
  from 0 to the set speed over a duration in seconds (:func:`drillsim.control.ramp`).

The model's weight on bit is constant (``W0``): the weight comes on at once, the first
two ways being its two orders with the rotation, and a ramp of the *weight* is not
simulated.  Each run is then measured as a map's point is (the map's revolutions after
the ramp, a sixth of them discarded; :func:`~drillsim.sweeps.run_cell`) and classified
by the map's rules (:func:`~drillsim.advise.operating_map.map_dataset`), so that "lands
safe" means what "safe from a start" means on the map
(:func:`~drillsim.advise.recommend.safe_points` and the rig's ``[limits]``).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from ..control.top_drive import TopDrive, at_rest, ramp
from ..events import Status
from ..field.rig import Rig
from ..model import simulate
from ..sweeps import START_DIM, SweepResult, map_dt, run_cell
from ..sweeps.cell import (AXIAL_REGIMES, STATUSES, TORSIONAL_REGIMES, empty_columns,
                           failed_record, finish_columns)
from ..sweeps.engine import MAP_TOP_DRIVE_SHARE, stability_limit
from ..sweeps.grid import describe_top_drive
from ..string.maps import map_string
from .operating_map import map_dataset, map_top_drive
from .recommend import safe_points

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray
    from ..params import Params
    from ..string.system import StringSystem
    from .recommend import Recommendation

__all__ = ["SPIN_THEN_LOAD", "LOAD_THEN_SPIN", "RAMP", "DEFAULT_RAMPS_S", "WAY_TEXT",
           "start_state", "startup_runs", "split_points", "startup_safe"]

#: The ways of starting (module docstring).
SPIN_THEN_LOAD, LOAD_THEN_SPIN, RAMP = "spin_up_then_load", "load_then_spin_up", "ramp"
#: The ramps of the set-point tried [s].
DEFAULT_RAMPS_S = (5.0, 20.0, 60.0)
#: Each way in a driller's words.
WAY_TEXT = {SPIN_THEN_LOAD: "spun up off bottom, then the weight applied",
            LOAD_THEN_SPIN: "the weight first, then the rotation at the set speed",
            RAMP: "the weight first, then the set-point ramped from rest over {ramp:g} s"}


def start_state(params: Params, way: str, top_drive: TopDrive | None = None) -> dict:
    """``simulate``'s ``state0`` (and ``top_state0``) of a way of starting (module docstring).

    Parameters
    ----------
    params : Params
        The operating point's groups.
    way : str
        :data:`SPIN_THEN_LOAD` or :data:`LOAD_THEN_SPIN` (with the stiff drive or a
        controlled one), or :data:`RAMP` (a controlled drive: :func:`drillsim.control.at_rest`).
    top_drive : drillsim.TopDrive, optional
        None or stiff: the paper's drive.

    Returns
    -------
    dict
        ``{"state0": ...}``, with ``"top_state0"`` for a controlled drive.
    """
    V.choice("way", way, (SPIN_THEN_LOAD, LOAD_THEN_SPIN, RAMP))
    stiff = top_drive is None or top_drive.is_stiff
    if way == RAMP:
        if stiff:
            raise ValueError("way = 'ramp' needs a controlled top drive (the stiff drive turns "
                             "at the set speed from the start)")
        state0, top_state0 = at_rest(params, top_drive)
        return {"state0": state0, "top_state0": top_state0}
    speed = 0.0 if way == SPIN_THEN_LOAD else -params.omega0
    if stiff:       # the string untwisted: its torque on the bit T0 - phi is 0
        return {"state0": (0.0, -params.v0, params.T0, speed)}
    # untwisted, T_s = T0 + chi - phi = 0 with phi = 0; the motor's torque 0 (at_rest's z)
    _, (chi, _, z) = at_rest(params, top_drive)
    return {"state0": (0.0, -params.v0, 0.0, speed),
            "top_state0": (chi, speed if way == LOAD_THEN_SPIN else 0.0, z)}


def _step(params, drive, string=None):
    """The map's step (:func:`drillsim.sweep`'s rule with a top drive and a string)."""
    return min(map_dt(params), MAP_TOP_DRIVE_SHARE * stability_limit(drive, string))


def _bounced_record(run):
    """The record of a ramp that ended before the set speed was reached."""
    if run.status == Status.BOUNCED:
        rec = failed_record(run.dt, "")
        rec.update(status=STATUSES.index("bounced"), axial=AXIAL_REGIMES.index("bouncing"),
                   torsional=TORSIONAL_REGIMES.index("none"), t_bounce=float(run.t_bounce))
    else:
        rec = failed_record(run.dt, f"the ramp's run ended {run.status}: {run.message}")
    rec["t_final"] = float(run.t_final)
    return rec


def _record(params, way, drive, ramp_tau, revolutions, transient, string):
    """One way's run measured as a map's point: the record of :func:`run_cell`."""
    dt = _step(params, drive, string)
    if way != RAMP:
        return run_cell(params, dt, revolutions, transient,
                        **({} if drive is None else {"top_drive": drive}),
                        start=start_state(params, way, drive), string=string)
    start = start_state(params, RAMP, drive)
    run = simulate(params, ramp_tau, dt=dt, record_every=0, top_drive=drive.replace(
        omega_ref=ramp(params.omega0, ramp_tau)), string=string, **start)
    if run.status != Status.FINISHED:
        return _bounced_record(run)
    if string is not None:
        # the ramp's run continued (its set-point, clamped at the end of its table, is the
        # set speed from there on): a start state cannot carry the string's modes
        return run_cell(params, dt, revolutions, transient, top_drive=drive, start=run,
                        string=string)
    rec = run_cell(params, dt, revolutions, transient, top_drive=drive,
                   start={"state0": run.final_state, "history": run.history_anchors(),
                          "top_state0": run.final_top_state})
    rec["t_final"] = rec["t_final"] + ramp_tau      # the ramp's time counted in
    return rec


def _point_map(rig, rpm, wob, drive, ways, revolutions, transient, string):
    """The runs of ``ways`` at one point with one drive, as a 1 x 1 operating map."""
    p = rig.params(rpm=rpm, wob_kn=wob)
    columns = empty_columns(len(ways))
    for k, (way, ramp_s) in enumerate(ways):
        tau = math.nan if way != RAMP else float(p.scales.from_field("time", ramp_s, "s"))
        try:
            rec = _record(p, way, drive, tau, revolutions, transient, string)
        except Exception as exc:  # noqa: BLE001 - a failed run, recorded as a map's cell is
            rec = failed_record(_step(p, drive, string), f"{type(exc).__name__}: {exc}")
        for name, value in rec.items():
            columns[name][k] = value
    columns = {n: c.reshape(1, 1, -1) for n, c in finish_columns(columns).items()}
    names = [_start_name(way, ramp_s) for way, ramp_s in ways]
    attrs = {"revolutions": revolutions, "transient": transient}
    if drive is not None:
        attrs["top_drive"] = describe_top_drive(drive)
    result = SweepResult(p, ("omega0", "W0", START_DIM), [[p.omega0], [p.W0], names], columns,
                         attrs=attrs, starts={n: (0.0 if way == SPIN_THEN_LOAD else -1.0)
                                              for n, (way, _) in zip(names, ways)})
    ds = map_dataset(rig, result, rpm=[rpm], wob=[wob]).isel(rpm=0, wob_kn=0)
    return ds.drop_vars(["starts_differ", "omega0", "W0"])


def _start_name(way, ramp_s):
    return way if way != RAMP else f"ramp_{ramp_s:g}s"


def startup_runs(rig: Rig, points: Sequence[tuple], *,
                 drives: dict | None = None, ramps_s: Sequence[float] = DEFAULT_RAMPS_S,
                 revolutions: float = 150.0, transient: float | None = None,
                 string: StringSystem | bool | None = None) -> xarray.Dataset:
    """Start the bit each way at each point, with each drive (module docstring).

    Parameters
    ----------
    rig : drillsim.field.Rig
    points : sequence of (float, float)
        ``(RPM, WOB in kN)`` operating points.
    drives : dict of str -> drillsim.field.RigTopDrive or drillsim.TopDrive or None
        The drives, by the name the report gives them; None is the paper's stiff drive.
        Each gets :data:`SPIN_THEN_LOAD` and :data:`LOAD_THEN_SPIN` (with a controlled
        drive: its set-point stepped from rest to the set speed), a controlled drive a
        :data:`RAMP` per duration too.  Default: the stiff drive alone.
    ramps_s : sequence of float
        Durations of the set-point's ramp [s], each > 0.
    revolutions, transient
        Bit revolutions measured after the ramp, as a map's point (default transient: a
        sixth of them).
    string : drillsim.string.StringSystem, bool or None
        The string above the bit, as an operating map's
        (:func:`~drillsim.string.maps.map_string`: default the rig's ``[string]`` table
        resolved, each controlled drive at its top; the string starts at rest, its modes
        still).

    Returns
    -------
    xarray.Dataset
        Dimensions ``point`` (coordinates ``rpm``, ``wob_kn``) and ``start`` (the ways:
        coordinates ``way``, ``drive`` its name, ``ramp_s`` the ramp's duration or NaN);
        the variables of an operating map (:data:`~drillsim.advise.MAP_VARIABLES`).
    """
    import xarray as xr

    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    drives = {"stiff": None} if drives is None else dict(drives)
    ramps = [V.real("ramps_s: each duration", r, gt=0) for r in ramps_s]
    revolutions = V.real("revolutions", revolutions, gt=0)
    transient = revolutions / 6.0 if transient is None else V.real(
        "transient", transient, ge=0, lt=revolutions)
    points = [(V.real("points: rpm", r, gt=0), V.real("points: wob", w, gt=0))
              for r, w in points]
    if not points:
        raise ValueError("points: give at least one (RPM, WOB) point")
    system = map_string(rig, string)
    per_point = []
    for rpm, wob in points:
        parts = []
        for name, drive in drives.items():
            model = map_top_drive(rig, drive)
            model = None if model is None or model.is_stiff else model
            ways = [(SPIN_THEN_LOAD, math.nan), (LOAD_THEN_SPIN, math.nan)] + (
                [] if model is None else [(RAMP, r) for r in ramps])
            ds = _point_map(rig, rpm, wob, model, ways, revolutions, transient, system)
            labels = [f"{name}: {s}" for s in ds[START_DIM].values]
            parts.append(ds.assign_coords({
                START_DIM: labels, "way": (START_DIM, [w for w, _ in ways]),
                "drive": (START_DIM, [name] * len(ways)),
                "ramp_s": (START_DIM, [r for _, r in ways])}))
        point = xr.concat(parts, dim=START_DIM, combine_attrs="drop_conflicts")
        per_point.append(point.drop_vars(["rpm", "wob_kn"]).expand_dims("point"))
    out = xr.concat(per_point, dim="point", combine_attrs="drop_conflicts")
    rpm, wob = zip(*points)
    return out.assign_coords(rpm=("point", list(rpm), {"units": "rpm", "long_name":
                                                       "surface rotary speed"}),
                             wob_kn=("point", list(wob), {"units": "kN",
                                                          "long_name": "weight on bit"})
                             ).assign_attrs(startup_revolutions=revolutions,
                                            startup_transient=transient)


def startup_safe(runs: xarray.Dataset, severity_limit: float) -> np.ndarray:
    """Where each way lands safe: a bool array over ``(point, start)`` (the map's rule:
    drilling, the severity counted at most ``severity_limit``, within the rig's limits)."""
    return safe_points(runs, severity_limit) & (runs["limit_exceeded"].values == "")


def split_points(rec: Recommendation, ds: xarray.Dataset, count: int = 3) -> list:
    """Up to ``count`` points of a map where one start is safe and another is not.

    The fastest of them (the highest rate of penetration of a start safe there), the
    slowest and the one in the middle of that order, as ``(RPM, WOB in kN)``; [] where
    the starts agree everywhere.
    """
    starts = rec.starts
    safe = np.stack([rec.safe_by_start[s] for s in starts], axis=-1)
    split = safe.any(axis=-1) & ~safe.all(axis=-1)
    if not split.any():
        return []
    rop = np.where(safe, ds["rop_m_per_h"].values, -np.inf).max(axis=-1)
    cells = np.argwhere(split)
    order = cells[np.argsort(-rop[split], kind="stable")]
    picks = sorted({0, (len(order) - 1) // 2, len(order) - 1})[:count]
    return [(float(ds["rpm"].values[i]), float(ds["wob_kn"].values[j]))
            for i, j in (order[k] for k in picks)]
