"""What the rig floor reads at the top of the string during a run, in field units.

A run with a controlled top drive (the lumped string's, ``docs/control.md``, or the
resolved string's, ``docs/string.md``) or on the resolved string with the paper's stiff
top records the surface torque, and under a controlled drive the top drive's speed and
its motor's work.  :meth:`TopReadings.of` gives them in field units with the run's
scales (:class:`~drillsim.scales.PhysicalScales`), as
:func:`~drillsim.field_results.field_results` gives the bit's:

- ``min_surface_torque_kn_m``, ``max_surface_torque_kn_m``: the extremes of the surface
  torque (the summary's ``min_surface_torque``, ``max_surface_torque``, in units of
  ``C``: times ``C`` one radian, in kN m);
- ``min_top_speed_rpm``, ``max_top_speed_rpm``: the extremes of the top drive's speed
  ``omega0 + chi'`` over the recorded samples (every step by default), in RPM;
- ``mean_motor_power_kw``: the motor's mean power ``<T_m Omega_top>`` (the summary's
  ``mean_motor_power``: times ``C sqrt(C/I)``, in kW).

The top drive's figures are None under the stiff top (it turns at the set speed, and
its torque is the surface torque).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from .. import units as U
from .._display import Display, Quantity
from ..events import Model

if TYPE_CHECKING:
    from ..result import SimulationResult

__all__ = ["TopReadings"]

#: The readings: (field, kind of :data:`drillsim.units.SYSTEMS`, the unit of its name).
_READINGS = (("min_surface_torque_kn_m", "torque", "kN m"),
             ("max_surface_torque_kn_m", "torque", "kN m"),
             ("min_top_speed_rpm", "rotary_speed", "rpm"),
             ("max_top_speed_rpm", "rotary_speed", "rpm"),
             ("mean_motor_power_kw", "power", "kW"))


@dataclasses.dataclass(frozen=True, repr=False)
class TopReadings(Display):
    """The readings at the top of the string of one run, in field units (module docstring)."""

    min_surface_torque_kn_m: float
    max_surface_torque_kn_m: float
    min_top_speed_rpm: float | None = None
    max_top_speed_rpm: float | None = None
    mean_motor_power_kw: float | None = None

    QUANTITIES = {
        "min_surface_torque_kn_m": Quantity("kN m", "least surface torque"),
        "max_surface_torque_kn_m": Quantity("kN m", "largest surface torque"),
        "min_top_speed_rpm": Quantity("rpm", "least top drive speed (recorded samples)"),
        "max_top_speed_rpm": Quantity("rpm", "largest top drive speed (recorded samples)"),
        "mean_motor_power_kw": Quantity("kW", "mean power of the top drive's motor"),
    }

    @classmethod
    def of(cls, result: SimulationResult) -> TopReadings | None:
        """The readings of ``result`` (its parameters need scales); None for a run without
        them (the paper's lumped string under its stiff drive) or with no duration."""
        summary = result.summary()
        if result.model not in (Model.TOP_DRIVE, Model.STRING, Model.DRIVEN_STRING) \
                or summary.get("min_surface_torque") is None:
            return None
        s = result.params.scales
        if s is None:
            raise ValueError("the run's parameters have no physical scales: give it the "
                             "parameters of a rig (drillsim.field.load_rig(...).params(...))")
        torque = [s.to_field("torque", summary[k], "kN m")
                  for k in ("min_surface_torque", "max_surface_torque")]
        if result.model == Model.STRING:
            return cls(*torque)
        speed = result.top_speed
        extremes = ((float(s.rpm(speed.min())), float(s.rpm(speed.max()))) if speed.size
                    else (None, None))
        power = s.newton_metres(summary["mean_motor_power"]) / s.seconds(1.0)     # W
        return cls(*torque, *extremes, float(power) / 1e3)

    def as_dict(self) -> dict:
        """The fields as a plain dict."""
        return dataclasses.asdict(self)

    def converted(self, units: str = "si") -> dict:
        """The readings given (not None) in a unit system of :data:`drillsim.units.SYSTEMS`:
        ``{field: (value, unit)}`` (kN m or ft lbf, RPM, kW or hp)."""
        system = U.check_system(units)
        return {name: U.to_display(kind, getattr(self, name), system, unit)
                for name, kind, unit in _READINGS if getattr(self, name) is not None}
