"""A run's dimensionless results in field units: speeds, forces, depth of cut, MSE.

:func:`field_results` converts the time averages of one run (or of one point of
a map) with the scales of its parameters; :func:`run_means` takes those
averages from a :class:`~drillsim.SimulationResult`.  What each output means:

- ``rpm``: the imposed rotary speed at the surface, ``Omega_o`` (the bit turns
  at this speed on average: the string cannot wind up without bound);
- ``bit_speed_rpm``: the bit's mean speed over the window, ``omega0 + <phi'>``;
- ``rop_m_per_h``: rate of penetration, the mean axial speed of the bit
  ``v0 + <u'>`` in m/h (the depth drilled over the window divided by its duration);
- ``depth_of_cut_mm``: the depth drilled per bit revolution,
  ``2 pi <X'> / <Theta'>`` (the field definition, ROP over bit speed; for nominal
  drilling it is the depth of cut ``delta = W0 - lam`` of (2.19));
- ``wob_kn`` (applied) and ``mean_wob_kn`` (reacting on the bit, ``<delta + lam c>``);
- ``mean_torque_kn_m``: mean torque on bit ``<delta + beta lam c>``;
- ``mse_mpa``: mechanical specific energy (Teale 1965, *Int. J. Rock Mech. Min.
  Sci.* 2, 57-73) in its standard form from the means,
  ``MSE = W / A + T Omega / (A v)``, with ``W`` and ``T`` the mean weight and
  torque on bit, ``Omega`` the mean bit speed [rad/s], ``v`` the rate of
  penetration [m/s] and ``A = pi a^2`` the bit area: the work done on the rock
  per unit volume drilled.  For the nominal motion it is
  ``eps (1 + beta lam / (W0 - lam)) + W/A``: the intrinsic specific energy plus
  what the wearflats waste in friction (the thrust term ``W/A`` is small).  Given
  the mean rate of work of the torque on bit ``<T Omega>`` (the summary's
  ``mean_rotary_power``), the rotary term is ``<T Omega> / (A v)``, the work the
  torque really did; it equals ``T Omega / (A v)`` for steady rotation and exceeds
  it when the torque and the speed swing together (stick-slip);
- ``torsional_stick_fraction``: the share of the time the bit was stopped;
- ``severity``: stick-slip severity ``(max - min) / (2 mean)`` of the bit speed
  (0 for smooth rotation, 1 or more when the bit stops and spins back up to
  twice its mean speed or beyond);
- ``growing`` and ``severity_projected``: whether the oscillation was still growing
  at the end of the window, and the severity counted, what it grows to
  (:mod:`drillsim.growth`, the projection of the operating map: ``inf`` below
  the axial-stability speed);
- ``duration_s``: the time simulated (the averaging window).

:meth:`FieldResults.converted` gives the same figures in a unit system of
:data:`drillsim.units.SYSTEMS` (``"si"`` or ``"imperial"``: klbf, ft lbf,
ft/h, in, psi), and :func:`results_table` tabulates them in it.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from . import units as U
from ._display import Display, Quantity
from .events import Status
from .growth import Growth, run_growth
from .params import Params

if TYPE_CHECKING:
    from collections.abc import Iterable
    from .result import SimulationResult

__all__ = ["FieldResults", "field_results", "not_drilling_results", "run_means",
           "result_in_field_units", "mechanical_specific_energy", "results_table"]


@dataclasses.dataclass(frozen=True, repr=False)
class FieldResults(Display):
    """One operating point's results in field units (see the module docstring)."""

    rpm: float
    wob_kn: float
    bit_speed_rpm: float
    rop_m_per_h: float
    depth_of_cut_mm: float
    mean_wob_kn: float
    mean_torque_kn_m: float
    mse_mpa: float
    torsional_stick_fraction: float
    severity: float
    duration_s: float
    drilling: bool = True
    bounced: bool = False
    growing: bool = False
    severity_projected: float | None = None
    failed: bool = False

    def __post_init__(self):
        if self.severity_projected is None:
            object.__setattr__(self, "severity_projected", self.severity)

    QUANTITIES = {
        "rpm": Quantity("rpm", "surface rotary speed"),
        "wob_kn": Quantity("kN", "nominal weight on bit"),
        "bit_speed_rpm": Quantity("rpm", "mean bit speed"),
        "rop_m_per_h": Quantity("m/h", "rate of penetration"),
        "depth_of_cut_mm": Quantity("mm", "depth of cut per bit revolution"),
        "mean_wob_kn": Quantity("kN", "mean weight on bit"),
        "mean_torque_kn_m": Quantity("kN m", "mean torque on bit"),
        "mse_mpa": Quantity("MPa", "mechanical specific energy"),
        "torsional_stick_fraction": Quantity("1", "share of the time with the bit stopped"),
        "severity": Quantity("1", "stick-slip severity"),
        "duration_s": Quantity("s", "time averaged over"),
        "drilling": Quantity("", "the bit drills"),
        "bounced": Quantity("", "the run bounced"),
        "failed": Quantity("", "the run failed (its figures are up to the failure)"),
    }

    def as_dict(self) -> dict:
        """The fields as a plain dict."""
        return dataclasses.asdict(self)

    def converted(self, units: str = "si") -> dict:
        """The dimensional figures in a unit system: ``{field: (value, unit)}``.

        Parameters
        ----------
        units : str
            ``"si"`` (RPM, kN, kN m, m/h, mm, MPa, s) or ``"imperial"`` (RPM, klbf,
            ft lbf, ft/h, in, psi, s): :data:`drillsim.units.SYSTEMS`.

        Examples
        --------
        >>> f = FieldResults(rpm=120, wob_kn=44.482216152605, bit_speed_rpm=120,
        ...                  rop_m_per_h=30.48, depth_of_cut_mm=25.4, mean_wob_kn=44.482216152605,
        ...                  mean_torque_kn_m=1.3558179483314004, mse_mpa=100,
        ...                  torsional_stick_fraction=0, severity=0, duration_s=60)
        >>> {k: f"{v:.4g} {u}" for k, (v, u) in f.converted("imperial").items()}["rop_m_per_h"]
        '100 ft/h'
        """
        system = U.check_system(units)
        return {name: U.to_display(kind, getattr(self, name), system, unit)
                for name, kind, unit in _QUANTITIES}

    def attributes(self, units: str) -> dict:
        """The figures of :meth:`converted` as dataset attributes: ``field_<units>_<name>``
        and ``field_<units>_<name>_units`` (``name`` without the SI unit of the field's
        name: ``field_imperial_rop = 61.5``, ``field_imperial_rop_units = "ft/h"``)."""
        system = U.check_system(units)
        out = {}
        for name, (value, unit) in self.converted(system).items():
            plain = _PLAIN[name]
            out[f"field_{system}_{plain}"] = float(value)
            out[f"field_{system}_{plain}_units"] = unit
        return out

    def notes(self) -> str:
        """What to read with care: failed, bounced, not drilling, or still growing (empty if
        none)."""
        if self.failed:
            return "failed: the figures are up to the failure"
        if self.bounced:
            return "bounced"
        if not self.drilling:
            return "not drilling"
        if self.growing:
            return ("growing: on until it sticks" if math.isinf(self.severity_projected) else
                    f"growing: severity {self.severity_projected:.2f} if it grows as long again")
        return ""


#: The dimensional fields of :class:`FieldResults`: (field, kind of SYSTEMS, unit stored).
_QUANTITIES = (("rpm", "rotary_speed", "rpm"), ("wob_kn", "force", "kN"),
               ("bit_speed_rpm", "rotary_speed", "rpm"), ("rop_m_per_h", "axial_speed", "m/h"),
               ("depth_of_cut_mm", "depth_of_cut", "mm"), ("mean_wob_kn", "force", "kN"),
               ("mean_torque_kn_m", "torque", "kN m"), ("mse_mpa", "stress", "MPa"),
               ("duration_s", "time", "s"))
#: The fields' names without their SI unit, for :meth:`FieldResults.attributes`.
_PLAIN = {"rpm": "rpm", "wob_kn": "wob", "bit_speed_rpm": "bit_speed", "rop_m_per_h": "rop",
          "depth_of_cut_mm": "depth_of_cut", "mean_wob_kn": "mean_wob",
          "mean_torque_kn_m": "mean_torque", "mse_mpa": "mse", "duration_s": "duration"}


def mechanical_specific_energy(*, wob: float, torque: float, bit_speed: float, rop: float,
                               radius: float, rotary_power: float | None = None) -> float:
    """Teale's mechanical specific energy ``W / A + T Omega / (A v)`` [Pa].

    Parameters
    ----------
    wob : float
        Weight on bit ``W`` [N].
    torque : float
        Torque on bit ``T`` [N m].
    bit_speed : float
        Bit angular speed ``Omega`` [rad/s].
    rop : float
        Rate of penetration ``v`` [m/s]; ``0`` gives ``inf`` (work but no rock removed).
    radius : float
        Bit radius ``a`` [m]; ``A = pi a^2``.
    rotary_power : float, optional
        The mean rate of work of the torque on bit ``<T Omega>`` [W]; when given, the
        rotary term is ``<T Omega> / (A v)`` instead of ``T Omega / (A v)``.
    """
    values = (("wob", wob), ("torque", torque), ("bit_speed", bit_speed), ("rop", rop),
              ("radius", radius)) + ((("rotary_power", rotary_power),)
                                     if rotary_power is not None else ())
    for name, value in values:
        if not math.isfinite(value):
            raise ValueError(f"{name} = {value!r} must be finite")
    if radius <= 0:
        raise ValueError(f"radius = {radius!r} is out of range; valid range: radius > 0 (m)")
    if rop < 0:
        raise ValueError(f"rop = {rop!r} is out of range; valid range: rop >= 0 (m/s)")
    area = math.pi * radius * radius
    power = torque * bit_speed if rotary_power is None else rotary_power
    rotary = math.inf if rop == 0 else power / (area * rop)
    return wob / area + rotary


def _scales_of(params):
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if params.scales is None or params.scales.radius is None:
        raise ValueError("params has no physical scales: build it with "
                         "drillsim.field.from_physical or a Rig's params()")
    return params.scales


def field_results(params: Params, *, mean_axial_speed: float, mean_wob: float, mean_torque: float,
                  duration: float, mean_bit_speed: float | None = None,
                  torsional_stick_fraction: float = 0.0, severity: float = 0.0,
                  bounced: bool = False, mean_rotary_power: float | None = None,
                  growth: Growth | None = None) -> FieldResults:
    """Dimensionless time averages of one run -> field units.

    Parameters
    ----------
    params : Params
        The run's groups, with physical scales.
    mean_axial_speed : float
        ``<X'> = v0 + <u'>``, the bit's mean axial speed.
    mean_wob, mean_torque : float
        ``<delta + lam c>`` and ``<delta + beta lam c>``.
    mean_bit_speed : float, optional
        ``<Theta'> = omega0 + <phi'>``; default ``omega0``, the long-run mean (the
        angle ``phi`` stays bounded), for a point whose window is long.
    duration : float
        The averaging window (dimensionless time).
    torsional_stick_fraction, severity : float
        Dimensionless already; passed through.
    bounced : bool
        The run stopped on bit bouncing (its averages are over ``[0, t_bounce]``).
    mean_rotary_power : float, optional
        ``<(delta + beta lam c) Theta'>``, the mean rate of work of the torque on bit
        (a summary key of :meth:`~drillsim.SimulationResult.summary`); when given, the
        MSE's rotary term is the work the torque did (module docstring).
    growth : drillsim.growth.Growth, optional
        The window's growth test (:func:`~drillsim.growth.run_growth`): sets
        ``growing`` and ``severity_projected``.

    Returns
    -------
    FieldResults
    """
    s = _scales_of(params)
    if mean_bit_speed is None:
        mean_bit_speed = params.omega0
    values = dict(mean_axial_speed=mean_axial_speed, mean_bit_speed=mean_bit_speed,
                  mean_wob=mean_wob, mean_torque=mean_torque, duration=duration,
                  torsional_stick_fraction=torsional_stick_fraction, severity=severity)
    if mean_rotary_power is not None:
        values["mean_rotary_power"] = mean_rotary_power
    for name, value in values.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) \
                or not math.isfinite(value):
            raise ValueError(f"{name} must be a finite number, got {value!r}")
    if mean_bit_speed <= 0:
        raise ValueError(f"mean_bit_speed = {mean_bit_speed!r} is out of range; valid range: "
                         "mean_bit_speed > 0 (a drilling bit turns)")
    rop = max(s.to_field("axial_speed", mean_axial_speed, "m/s"), 0.0)
    bit_speed = s.to_field("rotary_speed", mean_bit_speed, "rad/s")
    power = (None if mean_rotary_power is None
             else s.newton_metres(mean_rotary_power) / s.seconds(1.0))   # N m rad/s = W
    mse = mechanical_specific_energy(wob=s.newtons(mean_wob), torque=s.newton_metres(mean_torque),
                                     bit_speed=bit_speed, rop=rop, radius=s.radius,
                                     rotary_power=power)
    return FieldResults(
        rpm=s.rpm(params.omega0),
        wob_kn=s.to_field("force", params.W0, "kN"),
        bit_speed_rpm=s.rpm(mean_bit_speed),
        rop_m_per_h=rop * 3600.0,
        depth_of_cut_mm=2.0 * math.pi * rop / bit_speed * 1e3,
        mean_wob_kn=s.to_field("force", mean_wob, "kN"),
        mean_torque_kn_m=s.to_field("torque", mean_torque, "kN m"),
        mse_mpa=mse / 1e6,
        torsional_stick_fraction=float(torsional_stick_fraction),
        severity=float(severity),
        duration_s=s.seconds(duration),
        drilling=True,
        bounced=bool(bounced),
        growing=growth is not None and growth.growing,
        severity_projected=None if growth is None else growth.severity_projected,
    )


def run_means(result: SimulationResult, start: float = 0.0) -> dict:
    """The time averages of a run over ``[start, end]`` that :func:`field_results` takes.

    The mean speeds are exact: ``<X'> = v0 + (u(end) - u(t0)) / T`` and
    ``<Theta'> = omega0 + (phi(end) - phi(t0)) / T``, from the first recorded
    sample ``t0 >= start``.  The mean forces are trapezoidal averages of the
    recorded samples (record every step for them to be accurate:
    ``record_every=1``, the default); the severity uses the sampled extremes of
    the bit speed.  The torsional stick fraction is the integrator's own when the
    window is the whole run, else the trapezoidal average of the recorded modes.
    A run that bounced is averaged up to the bouncing time.  The growth test of the
    window (:func:`drillsim.growth.run_growth`) comes with them.

    Parameters
    ----------
    result : SimulationResult
        A run of the full model that drilled (status ``finished``, ``stopped`` or
        ``bounced``) and recorded at least two samples after ``start``.
    start : float
        Start of the window (dimensionless time), e.g. to skip a transient.

    Returns
    -------
    dict
        The keyword arguments of :func:`field_results` but ``params``.
    """
    if getattr(result, "model", None) != "full":
        raise ValueError("result must be a SimulationResult of the full model (drillsim.simulate)")
    if not math.isfinite(start) or start < 0:
        raise ValueError(f"start = {start!r} is out of range; valid range: start >= 0")
    keep = result.t >= start
    t = result.t[keep]
    if t.size < 2 or t[-1] <= t[0]:
        raise ValueError(f"start = {start!r}: the run ({result.status}, t = [{result.t_start:g}, "
                         f"{result.t_final:g}], {result.t.size} samples) has fewer than two "
                         "samples after it; nothing to average")
    p = result.params
    T = t[-1] - t[0]

    def mean(values):
        v = values[keep]
        return float(np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(t)) / T)

    u, phi = result.u[keep], result.phi[keep]
    speed = p.omega0 + result.dphi[keep]
    mean_speed = p.omega0 + (phi[-1] - phi[0]) / T
    if t[0] <= result.t_start:       # the whole run: the integrator's own figure
        stick = result.summary()["torsional_stick_fraction"]
    else:
        stuck = result.mode[keep] == result.MODE_NAMES.index("torsional_stick")
        stick = float(np.sum(0.5 * (stuck[1:] + stuck[:-1]) * np.diff(t)) / T)
    severity = float((speed.max() - speed.min()) / (2.0 * mean_speed))
    return dict(
        mean_axial_speed=float(p.v0 + (u[-1] - u[0]) / T),
        mean_bit_speed=float(mean_speed),
        mean_wob=mean(result.wob),
        mean_torque=mean(result.torque),
        duration=float(T),
        torsional_stick_fraction=float(stick),
        severity=severity,
        bounced=bool(result.bounced),
        growth=run_growth(result, start, severity),
    )


def result_in_field_units(result: SimulationResult, start: float = 0.0) -> FieldResults:
    """A run of :func:`drillsim.simulate` in field units (its parameters need scales).

    A run that did not drill (``W0 <= lam``: the weight is carried by the
    wearflats, nothing is integrated) gets the model's exact static answer: no
    penetration, the applied weight on the wearflats, the friction torque
    ``beta W0`` (``mu gamma a W_o / 2``), and an infinite MSE.
    """
    if result.status == Status.NOT_DRILLING:
        return not_drilling_results(result.params)
    return field_results(result.params, **run_means(result, start))


def not_drilling_results(params: Params) -> FieldResults:
    """The model's exact answer where the bit does not drill (``W0 <= lam``).

    The weight is carried by the wearflats, which rub without cutting: no
    penetration, the applied weight on the wearflats, the friction torque
    ``beta W0`` (``mu gamma a W_o / 2``, (2.8)), no vibration, and an infinite MSE.
    """
    s = _scales_of(params)
    p = params
    return FieldResults(
        rpm=s.rpm(p.omega0), wob_kn=s.to_field("force", p.W0, "kN"),
        bit_speed_rpm=s.rpm(p.omega0), rop_m_per_h=0.0, depth_of_cut_mm=0.0,
        mean_wob_kn=s.to_field("force", p.W0, "kN"),
        mean_torque_kn_m=s.to_field("torque", p.beta * p.W0, "kN m"),
        mse_mpa=math.inf, torsional_stick_fraction=0.0, severity=0.0, duration_s=0.0,
        drilling=False)


_COLUMNS = (("RPM", "rpm", "{:.0f}"), ("WOB", "wob_kn", "{:.1f}"),
            ("bit speed", "bit_speed_rpm", "{:.1f}"), ("ROP", "rop_m_per_h", "{:.1f}"),
            ("depth of cut", "depth_of_cut_mm", None),
            ("torque", "mean_torque_kn_m", None), ("MSE", "mse_mpa", None),
            ("stick fraction", "torsional_stick_fraction", "{:.3f}"),
            ("severity", "severity", "{:.2f}"), ("time", "duration_s", "{:.1f}"))
#: Formats of the columns whose digits depend on the unit.
_BY_UNIT = {"mm": "{:.2f}", "in": "{:.3f}", "kN m": "{:.2f}", "ft lbf": "{:.0f}",
            "MPa": "{:.1f}", "psi": "{:.0f}"}


_KIND_OF = {name: kind for name, kind, _ in _QUANTITIES}


def _head(name, key, system):
    """A column's heading with the unit of ``system`` (``RPM`` for the speeds)."""
    if key == "rpm" or key not in _KIND_OF:
        return name
    unit = U.display_unit(_KIND_OF[key], system)
    unit = "RPM" if unit == "rpm" else unit
    return f"{name} ({unit}/rev)" if key == "depth_of_cut_mm" else f"{name} ({unit})"


def results_table(points: Iterable, units: str = "si") -> str:
    """:class:`FieldResults` as a Markdown table, one row per point, in a unit system.

    A point that bounced is marked (its figures are up to the bounce), one that
    does not drill shows its infinite MSE as ``inf``, and one whose oscillation was
    still growing says what it grows to.

    Parameters
    ----------
    points : iterable of FieldResults
    units : str
        ``"si"`` or ``"imperial"`` (:meth:`FieldResults.converted`).
    """
    points = list(points)
    system = U.check_system(units)
    if not all(isinstance(p, FieldResults) for p in points):
        raise ValueError("points must be FieldResults")
    heads = [_head(name, key, system) for name, key, _ in _COLUMNS]
    formats = [fmt or _BY_UNIT[U.display_unit(_KIND_OF[key], system)] for _, key, fmt in _COLUMNS]
    head = "| " + " | ".join(heads) + " | note |"
    rule = "|" + " --- |" * (len(_COLUMNS) + 1)
    body = []
    for p in points:
        values = {**p.as_dict(), **{k: v for k, (v, _) in p.converted(system).items()}}
        cells = [fmt.format(values[key]) for (_, key, _), fmt in zip(_COLUMNS, formats)]
        body.append("| " + " | ".join(cells) + f" | {p.notes()} |")
    return "\n".join([head, rule] + body)
