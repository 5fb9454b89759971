"""The rig's limits: what the top drive, the bit and the hole allow, from a ``[limits]`` table.

The model knows no torque, power, bit-speed or hole-cleaning limit: without them the
fastest safe point of a map is often its corner.  A rig file may give them::

    [limits]                                    # every key optional
    top_drive_torque = "35 kN m"                # the most (mean) torque the top drive gives
    top_drive_power = "600 kW"                  # the most power: torque x surface speed
    rpm = ["40 rpm", "200 rpm"]                 # the speeds the rig may run
    wob = ["10 kN", "110 kN"]                   # the weights the bit is rated for
    bit_rpm = "220 rpm"                         # the bit's speed rating (its peak speed)
    rop = "60 m/h"                              # the fastest the hole can be cleaned
    severity = 0.5                              # the largest stick-slip severity accepted

:meth:`Limits.exceeded` says, for the figures of a map, which limit each point
exceeds first (in the order above), and :func:`drillsim.advise.recommend` recommends
only points within every limit.  What each limit is compared with, in the model:

- the top-drive torque with the **mean torque on bit**: the string is a massless spring
  without wall friction (docs/drillers.md), so the mean torque at the surface is the
  mean torque on bit (the peaks of stick-slip are higher);
- the top-drive power with that torque times the **surface speed**;
- the bit's rating with the bit's **peak speed** over the run (in stick-slip up to
  twice the surface speed or more);
- the ROP cap with the **mean rate of penetration**.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .._validation import check_range
from ..units import to_display

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["Limits", "LIMIT_KEYS"]

#: The keys of ``[limits]``: key -> (field of :class:`Limits`, kind of unit, unit of the
#: field, what it limits, in words).
LIMIT_KEYS = {
    "top_drive_torque": ("top_drive_torque_kn_m", "torque", "kN m", "top-drive torque"),
    "top_drive_power": ("top_drive_power_kw", "power", "kW", "top-drive power"),
    "rpm": ("rpm", "rotary_speed", "rpm", "rotary-speed range"),
    "wob": ("wob_kn", "force", "kN", "weight-on-bit range"),
    "bit_rpm": ("bit_rpm", "rotary_speed", "rpm", "bit speed rating"),
    "rop": ("rop_m_per_h", "axial_speed", "m/h", "ROP cap"),
    "severity": ("severity", None, "", "severity limit"),
}
_PAIRS = ("rpm", "wob_kn")


@dataclasses.dataclass(frozen=True)
class Limits:
    """The limits of a rig (module docstring); None where a limit is not given.

    Parameters
    ----------
    top_drive_torque_kn_m, top_drive_power_kw : float, optional
        The most mean torque [kN m] and power [kW] the top drive gives.
    rpm, wob_kn : (float, float), optional
        The ranges of surface speed [rev/min] and weight on bit [kN] allowed.
    bit_rpm : float, optional
        The bit's speed rating [rev/min], compared with its peak speed.
    rop_m_per_h : float, optional
        The ROP cap [m/h].
    severity : float, optional
        The largest stick-slip severity accepted (the default of
        :func:`drillsim.advise.recommend` for this rig).
    """

    top_drive_torque_kn_m: float | None = None
    top_drive_power_kw: float | None = None
    rpm: tuple | None = None
    wob_kn: tuple | None = None
    bit_rpm: float | None = None
    rop_m_per_h: float | None = None
    severity: float | None = None

    def __post_init__(self):
        for key, (name, _, unit, _) in LIMIT_KEYS.items():
            value = getattr(self, name)
            if value is None:
                continue
            if name in _PAIRS:
                try:
                    low, high = value
                except (TypeError, ValueError):
                    raise ValueError(f"{name} must be a pair (lowest, highest), got "
                                     f"{value!r}") from None
                low = check_range(f"{name}[0]", low, 0.0, math.inf, unit)
                high = check_range(f"{name}[1]", high, 0.0, math.inf, unit)
                if not low < high:
                    raise ValueError(f"{name} = ({low!r}, {high!r}): the lowest value must be "
                                     "below the highest")
                object.__setattr__(self, name, (low, high))
            else:
                checked = check_range(name, value, 0.0, math.inf, unit)
                if not checked > 0:
                    raise ValueError(f"{name} = {value!r} is out of range; valid range: "
                                     f"{name} > 0")
                object.__setattr__(self, name, checked)

    def given(self) -> dict:
        """The limits given: ``{field: value}``."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                if getattr(self, f.name) is not None}

    def describe(self, name: str, units: str = "si") -> str:
        """A limit in words with its value in a unit system of
        :data:`~drillsim.units.SYSTEMS`, e.g. ``"top-drive torque 35 kN m"``."""
        key = next(k for k, spec in LIMIT_KEYS.items() if spec[0] == name)
        _, kind, unit, words = LIMIT_KEYS[key]
        value = getattr(self, name)
        if kind is None:
            return f"{words} {value:g}"
        values, shown = to_display(kind, np.atleast_1d(np.asarray(value, dtype=float)), units,
                                   unit)
        shown = "RPM" if shown == "rpm" else shown
        return f"{words} {' to '.join(f'{v:.4g}' for v in values)} {shown}"

    def exceeded(self, *, rpm: ArrayLike, wob_kn: ArrayLike, torque_kn_m: ArrayLike,
                 bit_rpm_peak: ArrayLike, rop_m_per_h: ArrayLike) -> np.ndarray:
        """Which limit each point exceeds first (``""`` where it is within all).

        Every argument is an array of one shape (or broadcast to it): the surface speed
        [rev/min], the weight on bit [kN], the mean torque on bit [kN m], the bit's peak
        speed [rev/min] and the mean rate of penetration [m/h].  A NaN figure (a point
        that bounced or failed) exceeds nothing: such a point is not safe anyway.  The
        severity limit is not one of these: it decides what is safe
        (:func:`drillsim.advise.recommend`, whose default it is).

        Returns
        -------
        ndarray of str
            A field name of :class:`Limits` (``"top_drive_torque_kn_m"``, ...) or ``""``.
        """
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
            rpm, wob_kn, torque_kn_m, bit_rpm_peak, rop_m_per_h)))
        rpm, wob, torque, peak, rop = arrays
        power_kw = torque * rpm * (2.0 * math.pi / 60.0)     # kN m x rad/s = kW
        tests = {
            "top_drive_torque_kn_m": lambda v: torque > v,
            "top_drive_power_kw": lambda v: power_kw > v,
            "rpm": lambda v: (rpm < v[0]) | (rpm > v[1]),
            "wob_kn": lambda v: (wob < v[0]) | (wob > v[1]),
            "bit_rpm": lambda v: peak > v,
            "rop_m_per_h": lambda v: rop > v,
        }
        out = np.full(rpm.shape, "", dtype=object)
        with np.errstate(invalid="ignore"):
            for name, value in self.given().items():
                if name not in tests:
                    continue
                hit = tests[name](value) & (out == "")
                out[hit] = name
        return out.astype(str)
