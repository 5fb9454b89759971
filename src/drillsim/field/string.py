"""The drill string: segments of tube, their torsional stiffness in series, and the BHA.

The model of the paper (section 2.1, Figure 1) lumps the drilling structure into
a torsional spring of stiffness ``C`` (the drill string) ended by one rigid body
of inertia ``I`` and mass ``M`` (the bottom-hole assembly, BHA, and the bit).
:class:`DrillString` builds these three numbers from the segments of a real
string, top to bottom:

``drill_pipe``, ``heavy_weight``, ``drill_collar``
    Each segment is a uniform steel tube (its body; tool joints and upsets are
    not modelled) of outer and inner diameter ``OD``, ``ID`` and length ``L``.

Formulas (standard strength of materials, e.g. Timoshenko & Gere, *Mechanics of
Materials*, torsion of circular shafts):

- polar second moment of area ``J = pi (OD^4 - ID^4) / 32``;
- torsional stiffness of a segment ``C_i = G J / L``; segments in series
  (the same torque through each): ``1 / C = sum_i 1 / C_i``;
- mass of a segment ``rho pi (OD^2 - ID^2) L / 4``; its rotational inertia about
  the axis ``rho J L``.

**Lumping choice** (the paper's, section 2.1: "a punctual inertia I and a
punctual mass M ... to represent the BHA and the bit as a unique rigid body"):

- ``C`` counts every segment, collars included (they twist too; being several
  times stiffer per metre, they usually add a percent or two of compliance);
- ``I`` and ``M`` count the drill collars and the bit, nothing else.  Drill pipe
  and heavy-weight pipe are the spring, and their own inertia is neglected as in
  the paper.  :attr:`DrillString.pipe_inertia` reports what is left out: by
  Rayleigh's energy method a uniform spring adds a third of its inertia to the
  mass at its end (the classical one-third correction for the mass of a spring,
  Lord Rayleigh, *The Theory of Sound*, vol. 1, 1877), so the neglected share
  is about ``pipe_inertia / 3``;
- no buoyancy: ``I`` and ``M`` are inertias (Newton's law (2.1)-(2.2)), which
  the drilling fluid does not reduce; buoyancy changes weights, and the weight on
  bit ``W_o`` is set by the driller (the hook load compensates the submerged
  weight of the string, section 2.1).  The added mass of the fluid is neglected.
  :meth:`DrillString.bha_buoyed_weight` gives the buoyed weight of the BHA, the
  most weight it can put on the bit with the pipe above it in tension.
"""

from __future__ import annotations

import dataclasses
import math

from .._validation import check_range

__all__ = ["Segment", "DrillString", "KINDS", "STEEL_SHEAR_MODULUS", "STEEL_DENSITY",
           "STANDARD_GRAVITY", "polar_moment"]

#: Segment kinds, top to bottom of a usual string.  ``drill_collar`` segments form the BHA.
KINDS = ("drill_pipe", "heavy_weight", "drill_collar")

#: Shear modulus of drill-string steel, 79.3 GPa (11.5e6 psi, the handbook value for
#: carbon and low-alloy steels, E = 207 GPa and Poisson's ratio 0.3).
STEEL_SHEAR_MODULUS = 79.3e9
#: Density of drill-string steel, 7850 kg/m^3.
STEEL_DENSITY = 7850.0
#: Standard gravity, 9.80665 m/s^2 (weights from masses).
STANDARD_GRAVITY = 9.80665

_LIMITS = {  # valid ranges, generous: (low, high, unit)
    "outer_diameter": (1e-3, 2.0, "m"),
    "length": (1e-2, 2e4, "m"),
    "shear_modulus": (1e9, 1e12, "Pa"),
    "density": (1e2, 3e4, "kg/m^3"),
}


def polar_moment(outer_diameter: float, inner_diameter: float) -> float:
    """Polar second moment of area of a tube, ``J = pi (OD^4 - ID^4) / 32`` [m^4]."""
    return math.pi * (outer_diameter ** 4 - inner_diameter ** 4) / 32.0


@dataclasses.dataclass(frozen=True)
class Segment:
    """One uniform steel tube of the string.

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`.
    outer_diameter, inner_diameter : float
        ``OD`` and ``ID`` [m], ``0 <= ID < OD``.
    length : float
        Length [m].
    shear_modulus : float
        ``G`` [Pa]; default :data:`STEEL_SHEAR_MODULUS`.
    density : float
        ``rho`` [kg/m^3]; default :data:`STEEL_DENSITY`.
    """

    kind: str
    outer_diameter: float
    inner_diameter: float
    length: float
    shear_modulus: float = STEEL_SHEAR_MODULUS
    density: float = STEEL_DENSITY

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind = {self.kind!r} is not a segment kind; valid kinds: "
                             f"{', '.join(KINDS)}")
        set_ = object.__setattr__
        for name, (low, high, unit) in _LIMITS.items():
            set_(self, name, check_range(name, getattr(self, name), low, high, unit))
        od = self.outer_diameter
        set_(self, "inner_diameter", check_range("inner_diameter", self.inner_diameter, 0.0,
                                                 _LIMITS["outer_diameter"][1], "m"))
        if self.inner_diameter >= od:
            raise ValueError(f"inner_diameter = {self.inner_diameter!r} m must be smaller than "
                             f"outer_diameter = {od!r} m")

    @property
    def polar_moment(self) -> float:
        """``J = pi (OD^4 - ID^4) / 32`` [m^4]."""
        return polar_moment(self.outer_diameter, self.inner_diameter)

    @property
    def torsional_stiffness(self) -> float:
        """``G J / L`` [N m/rad]."""
        return self.shear_modulus * self.polar_moment / self.length

    @property
    def mass(self) -> float:
        """``rho pi (OD^2 - ID^2) L / 4`` [kg]."""
        area = math.pi * (self.outer_diameter ** 2 - self.inner_diameter ** 2) / 4.0
        return self.density * area * self.length

    @property
    def inertia(self) -> float:
        """Rotational inertia about the axis, ``rho J L`` [kg m^2]."""
        return self.density * self.polar_moment * self.length

    def replace(self, **changes) -> "Segment":
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)


@dataclasses.dataclass(frozen=True)
class DrillString:
    """The segments of a drill string, top to bottom, and its lumped quantities.

    Parameters
    ----------
    segments : sequence of Segment
        At least one, and at least one ``drill_collar`` (the BHA).
    """

    segments: tuple

    def __post_init__(self):
        segments = tuple(self.segments)
        if not segments or not all(isinstance(s, Segment) for s in segments):
            raise ValueError("segments must be a non-empty sequence of drillsim.field.Segment")
        if not any(s.kind == "drill_collar" for s in segments):
            raise ValueError("segments: the string needs at least one drill_collar segment "
                             "(the bottom-hole assembly, the rigid body of the model)")
        object.__setattr__(self, "segments", segments)

    @property
    def length(self) -> float:
        """Total length [m]."""
        return sum(s.length for s in self.segments)

    @property
    def torsional_stiffness(self) -> float:
        """``C``: every segment in series, ``1 / C = sum_i L_i / (G_i J_i)`` [N m/rad]."""
        return 1.0 / sum(1.0 / s.torsional_stiffness for s in self.segments)

    @property
    def bha(self) -> tuple:
        """The drill-collar segments, the rigid bottom-hole assembly of the model."""
        return tuple(s for s in self.segments if s.kind == "drill_collar")

    @property
    def bha_mass(self) -> float:
        """Mass of the drill collars [kg] (the bit's own mass is added by the rig)."""
        return sum(s.mass for s in self.bha)

    @property
    def bha_inertia(self) -> float:
        """Rotational inertia of the drill collars [kg m^2]."""
        return sum(s.inertia for s in self.bha)

    @property
    def pipe_inertia(self) -> float:
        """Rotational inertia of the drill pipe and heavy-weight pipe, neglected by the model."""
        return sum(s.inertia for s in self.segments if s.kind != "drill_collar")

    def bha_buoyed_weight(self, fluid_density: float) -> float:
        """Weight of the drill collars in a fluid of this density [N].

        ``M g (1 - rho_fluid / rho_steel)`` per segment (Archimedes): the most
        weight the collars can put on the bit while the pipe above stays in tension.
        """
        rho = check_range("fluid_density", fluid_density, 0.0, 3e4, "kg/m^3")
        return sum(s.mass * STANDARD_GRAVITY * (1.0 - rho / s.density) for s in self.bha)

    def scaled(self, kind: str, *, length_factor: float = 1.0,
               diameter_factor: float = 1.0) -> "DrillString":
        """A copy with every segment of ``kind`` made ``length_factor`` times longer and
        its outer and inner diameters ``diameter_factor`` times larger (a design step)."""
        length_factor = check_range("length_factor", length_factor, 1e-3, 1e3)
        diameter_factor = check_range("diameter_factor", diameter_factor, 1e-3, 1e3)
        if kind not in KINDS:
            raise ValueError(f"kind = {kind!r} is not a segment kind; valid kinds: "
                             f"{', '.join(KINDS)}")
        if not any(s.kind == kind for s in self.segments):
            raise ValueError(f"kind = {kind!r}: the string has no such segment")
        return DrillString(tuple(
            s.replace(length=s.length * length_factor,
                      outer_diameter=s.outer_diameter * diameter_factor,
                      inner_diameter=s.inner_diameter * diameter_factor) if s.kind == kind else s
            for s in self.segments))
