"""The physical scales of the dimensionless model, and conversions both ways.

The dimensionless formulation of section 2 (below (2.13)) measures

- time in units of ``sqrt(I/C)`` (``tau = t / sqrt(I/C)``), hence angular speeds
  in units of ``sqrt(C/I)`` rad/s (``omega0 = Omega_o sqrt(I/C)``);
- axial positions and depths of cut in units of ``L_* = 2 C / (eps a^2)``
  (``u = (U - U_o) / L_*``), hence axial speeds in units of ``L_* sqrt(C/I)``;
- the weight on bit in units of ``2 zeta C / a`` (``W0 = a W_o / (2 zeta C)``);
- the torque on bit in units of ``C`` (the torsional equation (2.1) divided by C).

:class:`PhysicalScales` holds these scales and converts any dimensionless value
to a field unit and back (:meth:`~PhysicalScales.to_field`,
:meth:`~PhysicalScales.from_field`) with the unit table of
:mod:`drillsim.units`.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from typing import TYPE_CHECKING

from . import units

if TYPE_CHECKING:
    import numpy as np

__all__ = ["PhysicalScales", "KINDS"]

#: The kinds of dimensionless quantity that have a scale (each a kind of
#: :data:`~drillsim.units.UNITS`).
KINDS = ("time", "length", "rotary_speed", "axial_speed", "force", "torque")


@dataclasses.dataclass(frozen=True)
class PhysicalScales:
    """Scales that turn the dimensionless variables into physical units and back.

    Parameters
    ----------
    time : float
        Time scale ``sqrt(I/C)`` in seconds.
    length : float
        Length scale ``L_* = 2 C / (eps a^2)`` in metres (axial positions, depths of cut).
    force : float
        Force scale ``2 zeta C / a`` in newtons (weight on bit).
    torque : float
        Torque scale ``C`` in newton metres (torque on bit).
    radius : float, optional
        Bit radius ``a`` in metres; needed only for the mechanical specific energy
        (set by :func:`drillsim.field.from_physical`).

    Examples
    --------
    >>> s = PhysicalScales(time=0.5, length=1e-3, force=2e3, torque=300.0)
    >>> s.to_field("rotary_speed", 4.0, "rpm")          # omega0 = 4 as an RPM
    76.39437268410977
    >>> s.from_field("rotary_speed", 76.39437268410977, "rpm")
    4.0
    """

    time: float
    length: float
    force: float
    torque: float
    radius: float | None = None

    def __post_init__(self):
        for name in ("time", "length", "force", "torque") + (("radius",) if self.radius is not None
                                                            else ()):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, numbers.Real) \
                    or not math.isfinite(value) or value <= 0:
                raise ValueError(f"{name} = {value!r} is out of range; valid range: "
                                 f"a finite {name} scale > 0")

    def _si_scale(self, kind):
        if kind not in KINDS:
            raise ValueError(f"unknown kind {kind!r}; valid kinds: {', '.join(KINDS)}")
        return {
            "time": self.time,
            "length": self.length,
            "rotary_speed": 1.0 / self.time,
            "axial_speed": self.length / self.time,
            "force": self.force,
            "torque": self.torque,
        }[kind]

    def to_field(self, kind: str, value: float | np.ndarray, unit: str) -> float | np.ndarray:
        """A dimensionless ``value`` of ``kind`` in the field ``unit``.

        Parameters
        ----------
        kind : str
            One of :data:`KINDS`: ``time`` (``tau``), ``length`` (``u``, ``delta``),
            ``rotary_speed`` (``omega0``, ``omega0 + phi'``), ``axial_speed``
            (``v0 + u'``), ``force`` (weight on bit), ``torque`` (torque on bit).
        value : float or ndarray
            The dimensionless value(s).
        unit : str
            A unit of that kind in :data:`drillsim.units.UNITS`, e.g. ``"rpm"``,
            ``"m/h"``, ``"kN"``, ``"kN m"``, ``"mm"``, ``"s"``.
        """
        return value * (self._si_scale(kind) / units.factor(kind, unit))

    def from_field(self, kind: str, value: float | np.ndarray, unit: str) -> float | np.ndarray:
        """The dimensionless value of a field ``value`` in ``unit`` (inverse of ``to_field``)."""
        scale = self._si_scale(kind)
        return value * (units.factor(kind, unit) / scale)

    # -- the common conversions, by name --------------------------------------
    def seconds(self, tau: float | np.ndarray) -> float | np.ndarray:
        """Dimensionless time -> seconds."""
        return self.to_field("time", tau, "s")

    def metres(self, x: float | np.ndarray) -> float | np.ndarray:
        """Dimensionless length (``u``, depth of cut ``delta``) -> metres."""
        return self.to_field("length", x, "m")

    def rpm(self, omega: float | np.ndarray) -> float | np.ndarray:
        """Dimensionless angular speed -> revolutions per minute."""
        return self.to_field("rotary_speed", omega, "rpm")

    def newtons(self, w: float | np.ndarray) -> float | np.ndarray:
        """Dimensionless weight on bit -> newtons."""
        return self.to_field("force", w, "N")

    def newton_metres(self, torque: float | np.ndarray) -> float | np.ndarray:
        """Dimensionless torque on bit -> newton metres."""
        return self.to_field("torque", torque, "N m")
