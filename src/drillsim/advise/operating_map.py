"""The operating map of a rig: a sweep over surface RPM and weight on bit, in field units.

For a given rig (string, bit, rock) the groups ``n``, ``psi``, ``beta`` and ``lam`` are
fixed, the weight-on-bit group ``W0 = a W_o / (2 zeta C)`` is proportional to the weight
on bit and the speed group ``omega0 = Omega_o sqrt(I / C)`` to the rotary speed, with
factors that depend on neither (section 2, below (2.13); :mod:`drillsim.field.groups`).
An (RPM, WOB) grid is therefore exactly an ``(omega0, W0)`` grid of
:func:`drillsim.sweep`: :func:`operating_map` converts the axes, runs the sweep (any
executor, a resumable store, progress), and converts every cell back with
:mod:`drillsim.field_results`.  Every point is run from several starts (by default
near the nominal equilibrium and with the bit nearly stopped: drillers meet a point
both ways), and the map marks where their outcomes differ.  With ``top_drive=`` every
point runs with that drive (``docs/control.md``: the rig's own, its soft-torque tuning, a
user's gains), and the map gains the surface-torque swing a driller reads on the rig
floor.  A rig with a ``[string]`` table is mapped on its resolved string
(:func:`drillsim.string.maps.map_string`, ``docs/string.md``), whose top's torque swing is
then the map's surface-torque swing; without the table, on the paper's lumped string.

The map's step is the sweep's (:func:`drillsim.sweeps.map_dt`) and its length
:data:`MAP_REVOLUTIONS` bit revolutions; ``docs/drillers.md`` shows on a sample that
the regimes do not change against the paper's 300.
"""

from __future__ import annotations

import json
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from ..field.boundaries import boundaries
from ..field.limits import Limits
from ..field_results import field_results, not_drilling_results
from ..control.top_drive import TopDrive
from ..field.rig import Rig
from ..field.top_drive import RigTopDrive
from ..sweeps import START_DIM, SweepResult, sweep
from ..sweeps.cell import STATUSES
from ..string.maps import LUMPED, map_string
from .regimes import (DRILLING_REGIMES, FIELD_REGIMES, STEADY_SEVERITY, field_regime,
                      projected_severity)

if TYPE_CHECKING:
    import concurrent.futures as cf
    import os
    from collections.abc import Callable
    import xarray
    from numpy.typing import ArrayLike
    from ..string.system import StringSystem
    from ..sweeps.engine import SweepProgress

__all__ = ["DEFAULT_STARTS", "MAP_REVOLUTIONS", "DEFAULT_RESOLUTION", "MAP_VARIABLES",
           "map_axes", "map_top_drive", "operating_sweep", "operating_map", "map_dataset",
           "severity", "check_map_of", "limits_exceeded"]

#: The starts of every point, the kick ``dphi0 / omega0`` near the nominal equilibrium
#: (drillsim's default start), and the bit turning at 5 % of its nominal speed.
DEFAULT_STARTS = {"near_equilibrium": 1e-3, "nearly_stopped": -0.95}
#: Bit revolutions per point (300 on the paper's maps; half of them changes the regime of about
#: 1 % of the points and no recommendation: the check is in docs/drillers.md).
MAP_REVOLUTIONS = 150
#: Points along each axis of the rig's operating ranges when no axis is given.
DEFAULT_RESOLUTION = 50

#: The variables of an operating map, name -> (unit, description).
MAP_VARIABLES = {
    "regime": ("", "regime of drillsim.advise.regimes: " + ", ".join(FIELD_REGIMES)),
    "severity": ("1", "stick-slip severity (max - min) / (2 mean) of the bit speed over the "
                     "measured window"),
    "severity_projected": ("1", "the severity counted: the severity, or for a growing "
                               "oscillation what it grows to (inf: on until it sticks; "
                               "drillsim.growth.projected_severity)"),
    "rms_ratio": ("1", "rms of phi' over the window's second half / over its first (the "
                      "sweep's growth test)"),
    "torsional_stick_fraction": ("1", "share of the measured window with the bit stopped"),
    "rop_m_per_h": ("m/h", "rate of penetration, the bit's mean axial speed"),
    "mean_torque_kn_m": ("kN m", "mean torque on bit"),
    "mean_wob_kn": ("kN", "mean weight on bit (the rock's reaction)"),
    "mse_mpa": ("MPa", "mechanical specific energy W/A + <T Omega>/(A v) (Teale 1965)"),
    "bit_speed_rpm": ("rpm", "the bit's mean rotary speed over the window"),
    "max_bit_speed_rpm": ("rpm", "the bit's peak rotary speed over the window"),
    "surface_torque_swing_kn_m": ("kN m", "with a controlled top drive or on a resolved "
                                          "string: the swing max - min of the surface torque "
                                          "over the window, what the rig floor reads (NaN on "
                                          "the paper's lumped string under its stiff drive, "
                                          "whose top is not modelled)"),
    "limit_exceeded": ("", "the first of the rig's [limits] the point exceeds (a field of "
                           "drillsim.field.Limits; empty: within every limit, or none given)"),
    "depth_of_cut_mm": ("mm", "depth drilled per bit revolution"),
    "time_simulated_s": ("s", "time simulated, transient included (up to the bounce for a "
                              "bouncing point)"),
    "axial_regime": ("", "the sweep's axial regime (drillsim.classify)"),
    "torsional_regime": ("", "the sweep's torsional regime (drillsim.classify)"),
    "status": ("", "status of the point's run: " + ", ".join(STATUSES)),
    "error": ("", "why the point failed; empty otherwise"),
}
#: Variables a map may lack (one written before they existed) and still be read.
_OPTIONAL_VARIABLES = ("surface_torque_swing_kn_m",)
_FIGURES = ("severity", "torsional_stick_fraction", "rop_m_per_h", "mean_torque_kn_m",
            "mean_wob_kn", "mse_mpa", "bit_speed_rpm", "depth_of_cut_mm")


def _cf(units, text):
    """CF attributes: ``long_name`` (and ``description``, its older name here), ``units``
    unless there is none (a label)."""
    out = {"long_name": text, "description": text}
    if units:
        out["units"] = units
    return out


def _axis(name, values, unit):
    if isinstance(values, (str, bytes)) or not np.iterable(values):
        raise ValueError(f"{name} must be a sequence of values in {unit}, got {values!r}")
    out = np.array([V.real(f"{name}: each value", v, gt=0) for v in values], dtype=float)
    if out.size == 0:
        raise ValueError(f"{name}: the list of values is empty")
    if out.size > 1 and not np.all(np.diff(out) > 0):
        raise ValueError(f"{name} must be strictly increasing, got {out.tolist()}")
    return out


def _default_axes(rig, rpm, wob, resolution):
    if rpm is not None and wob is not None:
        return rpm, wob
    if rig.operating is None:
        raise ValueError("give rpm= and wob=, or an [operating] table in the rig (the ranges of "
                         "RPM and WOB to explore)")
    if isinstance(resolution, (tuple, list)):
        n_rpm, n_wob = (V.integer("resolution", r, ge=2) for r in resolution)
    else:
        n_rpm = n_wob = V.integer("resolution", resolution, ge=2)
    if rpm is None:
        rpm = np.linspace(*rig.operating.rpm, n_rpm)
    if wob is None:
        wob = np.linspace(*rig.operating.wob_kn, n_wob)
    return rpm, wob


def map_axes(rig: Rig, rpm: ArrayLike, wob: ArrayLike) -> tuple:
    """The sweep axes of an (RPM, WOB) grid: ``(base, omega0, W0)``.

    Parameters
    ----------
    rig : drillsim.field.Rig
    rpm, wob : sequence of float
        Surface rotary speeds [rev/min] and weights on bit [kN], strictly increasing.

    Returns
    -------
    base : Params
        The groups at ``(rpm[0], wob[0])``, with the rig's physical scales.
    omega0, W0 : ndarray
        ``omega0`` of each RPM and ``W0`` of each WOB, each computed by
        :meth:`Rig.params <drillsim.field.Rig.params>` (exactly the groups of that
        operating point: the other group does not depend on it).
    """
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    rpm = _axis("rpm", rpm, "rev/min")
    wob = _axis("wob", wob, "kN")
    base = rig.params(rpm=float(rpm[0]), wob_kn=float(wob[0]))
    omega0 = np.array([rig.params(rpm=float(r), wob_kn=float(wob[0])).omega0 for r in rpm])
    W0 = np.array([rig.params(rpm=float(rpm[0]), wob_kn=float(w)).W0 for w in wob])
    return base, omega0, W0


def operating_sweep(rig: Rig, rpm: ArrayLike | None = None, wob: ArrayLike | None = None, *,
                    resolution: int = DEFAULT_RESOLUTION, starts: dict | None = DEFAULT_STARTS,
                    revolutions: float = MAP_REVOLUTIONS, transient: float | None = None,
                    dt: float | None = None, executor: cf.Executor | None = None,
                    store: str | os.PathLike | None = None,
                    progress: bool | Callable[[SweepProgress], object] = True,
                    workers: int | None = None,
                    top_drive: TopDrive | RigTopDrive | None = None,
                    string: StringSystem | bool | None = None) -> SweepResult:
    """The dimensionless sweep behind :func:`operating_map` (same arguments).

    Returns
    -------
    SweepResult
        Dimensions ``(omega0, W0, start)``, with the rig's physical scales.
    """
    rpm, wob = _default_axes(rig, rpm, wob, resolution)
    base, omega0, W0 = map_axes(rig, rpm, wob)
    if starts is None or not hasattr(starts, "items"):
        raise ValueError("starts must be a mapping of names to initial kicks dphi0/omega0, e.g. "
                         f"{DEFAULT_STARTS}; got {starts!r}")
    drive = map_top_drive(rig, top_drive)
    system = map_string(rig, string)
    return sweep(base, omega0=omega0, W0=W0, starts=starts, revolutions=revolutions,
                 transient=transient, dt=dt, executor=executor, store=store, progress=progress,
                 workers=workers, top_drive=drive, string=system)


def map_top_drive(rig: Rig, top_drive: TopDrive | RigTopDrive | None) -> TopDrive | None:
    """The drive of a map's points: a :class:`drillsim.TopDrive` as it is, a
    :class:`~drillsim.field.RigTopDrive` through the rig's scales
    (:meth:`~drillsim.field.RigTopDrive.model`), or None (the paper's drive)."""
    if isinstance(top_drive, RigTopDrive):
        return top_drive.model(rig)
    if top_drive is not None and not isinstance(top_drive, TopDrive):
        raise ValueError(f"top_drive must be a drillsim.TopDrive, a drillsim.field.RigTopDrive "
                         f"or None, got {type(top_drive).__name__}")
    return top_drive


def operating_map(rig: Rig, rpm: ArrayLike | None = None, wob: ArrayLike | None = None, *,
                  resolution: int = DEFAULT_RESOLUTION, starts: dict | None = DEFAULT_STARTS,
                  revolutions: float = MAP_REVOLUTIONS, transient: float | None = None,
                  dt: float | None = None, executor: cf.Executor | None = None,
                  store: str | os.PathLike | None = None,
                  progress: bool | Callable[[SweepProgress], object] = True,
                  workers: int | None = None,
                  top_drive: TopDrive | RigTopDrive | None = None,
                  string: StringSystem | bool | None = None) -> xarray.Dataset:
    """The operating map of a rig over surface RPM and weight on bit (needs xarray).

    Parameters
    ----------
    rig : drillsim.field.Rig
        The string, the bit and the rock (:func:`drillsim.field.load_rig`).
    rpm : sequence of float, optional
        Surface rotary speeds [rev/min], strictly increasing; default ``resolution``
        values over the rig's ``[operating]`` range.
    wob : sequence of float, optional
        Weights on bit [kN], strictly increasing; default as ``rpm``.
    resolution : int or (int, int)
        Points along each axis when it is taken from the rig's range (default 50).
    starts : dict of str -> float
        Named initial kicks ``dphi0 / omega0`` (:func:`drillsim.sweep`); default
        :data:`DEFAULT_STARTS`.
    revolutions, transient, dt
        As in :func:`drillsim.sweep` (default :data:`MAP_REVOLUTIONS`, a sixth of them,
        :func:`~drillsim.sweeps.map_dt`).
    executor, store, progress, workers
        As in :func:`drillsim.sweep`: where the points run, the directory that makes the
        map resumable, progress, processes.
    top_drive : drillsim.TopDrive or drillsim.field.RigTopDrive, optional
        The drive of every point: in groups, or in field units (``rig.top_drive``, its
        :meth:`~drillsim.field.RigTopDrive.tuned` soft-torque tuning); default the
        paper's stiff drive (the rig's ``[top_drive]`` is used only when given here).
    string : drillsim.string.StringSystem, bool or None
        The string above the bit (:func:`drillsim.string.maps.map_string`): default the
        rig's ``[string]`` table resolved (with a controlled ``top_drive`` at its top,
        :class:`~drillsim.string.DrivenString`), or the paper's lumped string without
        one; ``False``: the lumped string; ``True``: the rig's table, required.

    Returns
    -------
    xarray.Dataset
        Dimensions ``rpm``, ``wob_kn`` and ``start`` (:func:`map_dataset`).

    Raises
    ------
    ValueError
        For an invalid argument (named), before any work is done.
    """
    _require_xarray()
    rpm, wob = _default_axes(rig, rpm, wob, resolution)
    result = operating_sweep(rig, rpm, wob, starts=starts, revolutions=revolutions,
                             transient=transient, dt=dt, executor=executor, store=store,
                             progress=progress, workers=workers, top_drive=top_drive,
                             string=string)
    return map_dataset(rig, result, rpm=rpm, wob=wob)


def severity(max_dphi: ArrayLike, min_dphi: ArrayLike, mean_dphi: ArrayLike,
             omega0: ArrayLike) -> float | np.ndarray:
    """Stick-slip severity ``(max - min) / (2 mean)`` of the bit speed ``omega0 + phi'``."""
    return (np.asarray(max_dphi) - np.asarray(min_dphi)) / (2.0 * (omega0 + np.asarray(mean_dphi)))


def _require_xarray():
    try:
        import xarray  # noqa: F401
    except ImportError:
        raise ImportError("the operating map is an xarray.Dataset: pip install "
                          "'drillsim[xarray]'") from None


def _cell_figures(params, rec, regime):
    """The field figures of one point, or NaN where there are none (module docstring)."""
    nan = dict.fromkeys(_FIGURES, math.nan)
    if regime == "not_drilling":
        f = not_drilling_results(params)
    elif regime in ("bouncing", "failed"):
        return nan
    else:
        sev = float(severity(rec["max_dphi"], rec["min_dphi"], rec["mean_dphi"], params.omega0))
        f = field_results(params, mean_axial_speed=float(rec["mean_axial_speed"]),
                          mean_wob=float(rec["mean_weight_on_bit"]),
                          mean_torque=float(rec["mean_torque_on_bit"]),
                          mean_rotary_power=float(rec["mean_rotary_power"]),
                          mean_bit_speed=params.omega0 + float(rec["mean_dphi"]),
                          duration=float(rec["t_final"]),
                          torsional_stick_fraction=float(rec["torsional_stick_fraction"]),
                          severity=sev)
    return {name: getattr(f, name) for name in _FIGURES}


def map_dataset(rig: Rig, result: SweepResult, *, rpm: ArrayLike | None = None,
                wob: ArrayLike | None = None) -> xarray.Dataset:
    """An operating map from a sweep of the rig over ``(omega0, W0, start)`` (needs xarray).

    Parameters
    ----------
    rig : drillsim.field.Rig
    result : SweepResult
        Swept over ``omega0`` and ``W0`` (in this order) with starts, its other groups
        those of ``rig`` (:func:`operating_sweep`).
    rpm, wob : sequence of float, optional
        The exact coordinates the axes were converted from; checked against the
        conversion back (to 1e-9) and used as they are.  Default: converted back.

    Returns
    -------
    xarray.Dataset
        Dimensions ``rpm`` (surface rotary speed), ``wob_kn`` (weight on bit) and
        ``start``; the variables of :data:`MAP_VARIABLES` with their units, and
        ``starts_differ`` (``rpm``, ``wob_kn``): True where the starts' regimes differ.
        Coordinates also hold ``omega0`` and ``W0`` and each start's kick
        ``start_kick``.  Attributes: the rig, its groups and analytical boundaries
        (:func:`drillsim.field.boundaries`), the sweep's settings (``sweep_top_drive``:
        the drive in groups, for a map with one) and ``top_drive``: the drive in words
        and field units (:meth:`~drillsim.field.RigTopDrive.text`; "stiff" for the
        paper's); ``drill_string``: the string in words (``sweep_string_system`` in numbers).

    Notes
    -----
    A point that does not drill gets the model's static answer (no penetration, the
    wearflats' friction torque, infinite MSE; :func:`drillsim.field.not_drilling_results`).
    A point that bounced or failed has no drilling figures (NaN): the model is not valid
    once the bit leaves the rock (2.19), and averages up to a bounce a few revolutions
    from the start describe the start, not the operating point.
    """
    import xarray as xr

    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    V.instance("result", result, SweepResult, "a drillsim.SweepResult")
    if result.dims != ("omega0", "W0", START_DIM):
        raise ValueError(f"result must be swept over (omega0, W0) with starts, got dims "
                         f"{result.dims}")
    groups = rig.params(rpm=1.0, wob_kn=0.0)
    for name in ("n", "psi", "beta", "lam"):
        if getattr(result.base, name) != getattr(groups, name):
            raise ValueError(f"result is not a sweep of this rig: {name} = "
                             f"{getattr(result.base, name)!r}, the rig's is "
                             f"{getattr(groups, name)!r}")
    scales = groups.scales
    coords = {}
    for key, dim, kind, unit, given in (("rpm", "omega0", "rotary_speed", "rpm", rpm),
                                        ("wob_kn", "W0", "force", "kN", wob)):
        converted = scales.to_field(kind, result.coords[dim], unit)
        if given is not None:
            given = np.asarray(given, dtype=float)
            if given.shape != converted.shape or not np.allclose(given, converted, rtol=1e-9,
                                                                 atol=0.0):
                raise ValueError(f"{key}: the coordinates given do not convert to the sweep's "
                                 f"{dim} axis")
            converted = given
        coords[key] = converted
    shape = result.shape
    raw = {name: result.data[name] for name in ("max_dphi", "min_dphi", "mean_dphi")}
    omega0 = result.coords["omega0"][:, None, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        sev = severity(raw["max_dphi"], raw["min_dphi"], raw["mean_dphi"], omega0)
    ratio = result.data["rms_ratio"]
    unstable = (omega0 < result.base.omega_s) & (result.base.beta < 1.0)   # section 5.2
    projected = projected_severity(sev, result.torsional_regime, ratio, unstable)
    regime = field_regime(result.axial_regime, result.torsional_regime, projected)
    drilled = np.isin(regime, DRILLING_REGIMES)
    figures = {name: np.full(shape, np.nan) for name in _FIGURES}
    for index in np.ndindex(*shape):
        rec = {name: values[index] for name, values in result.data.items()}
        cell = _cell_figures(result.params_at(index), rec, regime[index])
        for name, value in cell.items():
            figures[name][index] = value
    none = np.full(shape, np.nan)           # a sweep saved before the surface torque was kept
    swing = np.asarray(result.data.get("max_surface_torque", none), dtype=float) \
        - np.asarray(result.data.get("min_surface_torque", none), dtype=float)
    figures["surface_torque_swing_kn_m"] = np.where(
        drilled, scales.to_field("torque", swing, "kN m"), np.nan)
    figures["max_bit_speed_rpm"] = np.where(        # a bit that does not drill turns steadily
        drilled, scales.rpm(omega0 + np.asarray(raw["max_dphi"], dtype=float)),
        np.where(regime == "not_drilling", figures["bit_speed_rpm"], np.nan))
    limits = rig.limits
    exceeded = limits_exceeded(limits, coords["rpm"], coords["wob_kn"], figures)
    dims = ("rpm", "wob_kn", START_DIM)
    time_s = scales.seconds(np.where(np.isfinite(result.data["t_final"]), result.data["t_final"],
                                     np.nan))
    values = {"regime": regime, **figures, "time_simulated_s": time_s,
              "severity_projected": np.where(drilled, projected, np.nan),
              "rms_ratio": np.where(drilled, ratio, np.nan), "limit_exceeded": exceeded,
              "axial_regime": result.axial_regime, "torsional_regime": result.torsional_regime,
              "status": result.status, "error": result.data["error"]}
    variables = {name: (dims, values[name], _cf(*MAP_VARIABLES[name]))
                 for name in MAP_VARIABLES}
    differ = ~np.all(regime == regime[..., :1], axis=-1)
    variables["starts_differ"] = (dims[:2], differ.astype(bool),
                                  _cf("", "the starts' regimes differ at this point"))
    b = boundaries(rig)
    drive = result.top_drive
    attrs = {"rig_name": rig.name, "rig_source": rig.source,
             "top_drive": _drive_text(rig, drive),
             "drill_string": _string_text(result.attrs.get("string_system")),
             **{f"group_{k}": getattr(groups, k) for k in ("n", "psi", "beta", "lam")},
             **{f"scales_{k}": v for k, v in groups.as_dict()["scales"].items()},
             **{f"boundary_{k}": (int(v) if isinstance(v, bool) else float(v))
                for k, v in b.as_dict().items()},
             "steady_severity": STEADY_SEVERITY,
             **{f"limit_{k}": (list(v) if isinstance(v, tuple) else v)
                for k, v in ({} if limits is None else limits.given()).items()},
             **{f"sweep_{k}": (v if isinstance(v, (int, float, str))
                               else json.dumps(v) if isinstance(v, dict) else str(v))
                for k, v in result.attrs.items()}}
    xcoords = {"rpm": ("rpm", coords["rpm"], _cf("rpm", "surface rotary speed")),
               "wob_kn": ("wob_kn", coords["wob_kn"], _cf("kN", "weight on bit")),
               START_DIM: (START_DIM, result.coords[START_DIM], _cf("", "name of the start")),
               "start_kick": (START_DIM, np.array(list(result.starts.values())),
                              _cf("1", "initial kick dphi0 / omega0")),
               "omega0": ("rpm", result.coords["omega0"], _cf("1", "the group omega0")),
               "W0": ("wob_kn", result.coords["W0"], _cf("1", "the group W0"))}
    return xr.Dataset(variables, coords=xcoords, attrs=attrs)


def _string_text(described):
    """A map's string in words, from the sweep's description of it."""
    if described is None:
        return LUMPED
    axial = described.get("axial")
    axially = ("; axially the paper's hook load on the bit" if axial is None else
               f"; axially {axial['elements']} elements, {axial['modes']} modes kept, pipe "
               f"mass {axial['mass_ratio']:.4g} x the BHA's, top {axial['top']}")
    return (f"resolved: {described['elements']} {described['mass']} elements, "
            f"{described['modes']} modes kept, pipe inertia {described['inertia_ratio']:.4g} "
            f"x the BHA's{axially} (docs/string.md)")


def _drive_text(rig, drive):
    """A map's drive in words: field units, or groups for a torque-feedback drive (which
    a rig file cannot hold)."""
    if drive is None or drive.is_stiff:
        return "stiff"
    if drive.kt != 0.0:
        return (f"{drive.controller} in groups: j = {drive.inertia:.4g}, kp = {drive.kp:.4g}, "
                f"ki = {drive.ki:.4g}, kt = {drive.kt:.4g}, torque limit {drive.torque_limit:.4g}")
    return RigTopDrive.of(drive, rig).text()


def limits_exceeded(limits: Limits | None, rpm: ArrayLike, wob: ArrayLike,
                    figures: dict) -> np.ndarray:
    """The first of ``limits`` each point of a map exceeds (:meth:`drillsim.field.Limits.exceeded`).

    Parameters
    ----------
    limits : drillsim.field.Limits or None
        None: nothing is exceeded.
    rpm, wob : sequence of float
        The map's axes [rev/min], [kN].
    figures : dict
        ``mean_torque_kn_m``, ``max_bit_speed_rpm`` and ``rop_m_per_h``, each over the
        map's three dimensions (a map's variables, or the arrays they are made of).

    Returns
    -------
    ndarray of str
        Over the map's dimensions ``rpm``, ``wob_kn`` and ``start``.
    """
    shape = np.shape(figures["rop_m_per_h"])
    if limits is None:
        return np.full(shape, "", dtype="<U32")
    return limits.exceeded(rpm=np.asarray(rpm, dtype=float)[:, None, None],
                           wob_kn=np.asarray(wob, dtype=float)[None, :, None],
                           torque_kn_m=np.asarray(figures["mean_torque_kn_m"]),
                           bit_rpm_peak=np.asarray(figures["max_bit_speed_rpm"]),
                           rop_m_per_h=np.asarray(figures["rop_m_per_h"]))


def check_map_of(rig: Rig, ds: xarray.Dataset) -> None:
    """Raise a ValueError unless ``ds`` is an operating map of ``rig`` (its groups and scales)."""
    V.instance("rig", rig, Rig, "a drillsim.field.Rig")
    try:
        attrs = ds.attrs
        names = set(ds.variables)
    except AttributeError:
        raise ValueError(f"ds must be an operating map (an xarray.Dataset of "
                         f"drillsim.advise.operating_map), got {type(ds).__name__}") from None
    missing = sorted(set(MAP_VARIABLES) - names - set(_OPTIONAL_VARIABLES))
    if missing or START_DIM not in ds.dims:
        raise ValueError("ds is not an operating map: it lacks "
                         f"{', '.join(missing or [START_DIM])}")
    groups = rig.params(rpm=1.0, wob_kn=0.0)
    expected = {**{f"group_{k}": getattr(groups, k) for k in ("n", "psi", "beta", "lam")},
                **{f"scales_{k}": v for k, v in groups.as_dict()["scales"].items()}}
    for name, value in expected.items():
        if attrs.get(name) != value:
            raise ValueError(f"ds is not an operating map of this rig: {name} = "
                             f"{attrs.get(name)!r}, the rig's is {value!r}")
