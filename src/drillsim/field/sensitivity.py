"""Design sensitivity: change the bit, the string or the BHA by a stated step.

A :class:`DesignChange` names one design quantity and a step; applied to a
:class:`~drillsim.field.Rig` it gives the changed rig, and :func:`sensitivity`
recomputes the dimensionless groups and the analytical boundaries
(:func:`~drillsim.field.boundaries`) for each change at one operating point.
How a change moves the groups (section 2's definitions):

- bit **blades** and **wearflat length**: ``lam`` (and ``n``); the weight at which
  the bit starts to drill, ``W_f = n a l_n sigma``, and at which it bounces, ``2 W_f``;
- wearflat **friction coefficient**: ``beta = mu gamma zeta`` only;
- drill **pipe length** and **pipe size**: the stiffness ``C``, hence ``psi``,
  ``lam``, ``W0`` (all ``1/C``) and ``omega0`` (``1/sqrt(C)``); the boundaries in
  field units stay where they are, but the torsional period changes;
- drill **collar length**: ``I`` and ``M`` together (their ratio, a property of
  the collars' cross-section, is unchanged, so ``psi`` barely moves), hence
  ``omega0`` and the axial-stability speed ``Omega_s`` (``1/sqrt(M)``).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from .._validation import check_range
from .boundaries import FieldBoundaries, boundaries

if TYPE_CHECKING:
    from collections.abc import Sequence
    from .rig import Rig

__all__ = ["DesignChange", "TARGETS", "DEFAULT_CHANGES", "SensitivityRow", "designs", "sensitivity",
           "sensitivity_table"]

#: The design quantities a :class:`DesignChange` can step: name -> what it is.
TARGETS = {
    "blades": "bit blades",
    "wearflat_length": "bit wearflat length",
    "friction_coefficient": "wearflat friction coefficient",
    "pipe_length": "drill pipe length",
    "pipe_size": "drill pipe diameters",
    "collar_length": "drill collar length",
}


@dataclasses.dataclass(frozen=True)
class DesignChange:
    """One design step.

    Parameters
    ----------
    target : str
        One of :data:`TARGETS`.
    step : float
        For ``blades``, the number of blades added (an integer, may be negative);
        otherwise the relative change (``0.1``: 10 % more; ``-0.2``: 20 % less),
        in ``(-1, 10]``.
    """

    target: str
    step: float

    def __post_init__(self):
        if self.target not in TARGETS:
            raise ValueError(f"target = {self.target!r} is not a design quantity; valid targets: "
                             f"{', '.join(TARGETS)}")
        if self.target == "blades":
            if isinstance(self.step, bool) or not float(self.step).is_integer() or self.step == 0:
                raise ValueError(f"step = {self.step!r}: a change of blades is a nonzero integer")
            object.__setattr__(self, "step", int(self.step))
        else:
            step = check_range("step", self.step, -1.0, 10.0)
            if step in (-1.0, 0.0):
                raise ValueError(f"step = {step!r} is out of range; valid range: "
                                 "-1 < step <= 10, step != 0")
            object.__setattr__(self, "step", step)

    @property
    def label(self) -> str:
        """The change in words, with its step, e.g. ``"drill pipe length +10 %"``."""
        what = TARGETS[self.target]
        if self.target == "blades":
            return f"{what} {self.step:+d}"
        return f"{what} {100 * self.step:+g} %"

    def apply(self, rig: Rig) -> Rig:
        """The changed rig (validated as any rig)."""
        bit, string = rig.bit, rig.string
        if self.target == "blades":
            return rig.replace(bit=bit.replace(blades=bit.blades + self.step))
        factor = 1.0 + self.step
        if self.target in ("wearflat_length", "friction_coefficient"):
            return rig.replace(bit=bit.replace(**{self.target: getattr(bit, self.target) * factor}))
        if self.target == "pipe_length":
            return rig.replace(string=string.scaled("drill_pipe", length_factor=factor))
        if self.target == "pipe_size":
            return rig.replace(string=string.scaled("drill_pipe", diameter_factor=factor))
        return rig.replace(string=string.scaled("drill_collar", length_factor=factor))


#: A step for each design quantity (one blade more, and 10 % more of everything else).
DEFAULT_CHANGES = (DesignChange("blades", 1), DesignChange("wearflat_length", 0.1),
                   DesignChange("friction_coefficient", 0.1), DesignChange("pipe_length", 0.1),
                   DesignChange("pipe_size", 0.1), DesignChange("collar_length", 0.1))


@dataclasses.dataclass(frozen=True)
class SensitivityRow:
    """The groups and the boundaries of one design, at one operating point."""

    label: str
    groups: dict
    boundaries: FieldBoundaries


def designs(rig: Rig, changes: Sequence[DesignChange]) -> list:
    """``[(label, rig)]``: the design as it is (``"as designed"``), then each change applied.

    Raises
    ------
    ValueError
        If ``changes`` holds anything but :class:`DesignChange`.
    """
    changes = tuple(changes)
    if not all(isinstance(c, DesignChange) for c in changes):
        raise ValueError("changes must be a sequence of drillsim.field.DesignChange")
    return [("as designed", rig)] + [(c.label, c.apply(rig)) for c in changes]


def sensitivity(rig: Rig, *, rpm: float, wob_kn: float,
                changes: Sequence[DesignChange] = DEFAULT_CHANGES) -> list:
    """The groups and boundaries of ``rig`` and of each changed design, at one operating point.

    Parameters
    ----------
    rig : drillsim.field.rig.Rig
    rpm, wob_kn : float
        The operating point (surface rotary speed [rev/min], weight on bit [kN]).
    changes : sequence of DesignChange
        Default :data:`DEFAULT_CHANGES`.

    Returns
    -------
    list of SensitivityRow
        First the design as it is (label ``"as designed"``), then one row per change.
    """
    rows = []
    for label, design in designs(rig, changes):
        p = design.params(rpm=rpm, wob_kn=wob_kn)
        rows.append(SensitivityRow(label=label, groups=p.as_dict(), boundaries=boundaries(design)))
    return rows


_COLUMNS = (("n", lambda r: f"{r.groups['n']}"), ("psi", lambda r: f"{r.groups['psi']:.4g}"),
            ("beta", lambda r: f"{r.groups['beta']:.3g}"),
            ("lam", lambda r: f"{r.groups['lam']:.4g}"), ("W0", lambda r: f"{r.groups['W0']:.4g}"),
            ("omega0", lambda r: f"{r.groups['omega0']:.4g}"),
            ("drills above (kN)", lambda r: f"{r.boundaries.not_drilling_wob_kn:.1f}"),
            ("bounces above (kN)", lambda r: f"{r.boundaries.bouncing_wob_kn:.1f}"),
            ("axially stable above (RPM)", lambda r: f"{r.boundaries.axial_stability_rpm:.0f}"),
            ("torsional period (s)", lambda r: f"{r.boundaries.torsional_period_s:.2f}"))


def sensitivity_table(rows: list) -> str:
    """The rows of :func:`sensitivity` as a Markdown table."""
    head = "| design | " + " | ".join(name for name, _ in _COLUMNS) + " |"
    rule = "|" + " --- |" * (len(_COLUMNS) + 1)
    body = ["| " + r.label + " | " + " | ".join(f(r) for _, f in _COLUMNS) + " |" for r in rows]
    return "\n".join([head, rule] + body)
