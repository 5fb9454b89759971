"""A rig: drill string, bit, rock and operating ranges, read from a TOML file.

The file gives every dimensional value as a string with its unit (the unit table
of :mod:`drillsim.units`), and every dimensionless one as a number::

    [rig]
    name = "8 1/2 in PDC on 5 in drill pipe"
    source = "where the numbers come from"      # optional

    [steel]                                     # the string's steel
    shear_modulus = "79.3 GPa"
    density = "7850 kg/m^3"

    [[segment]]                                 # top to bottom, one table each
    kind = "drill_pipe"                         # drill_pipe | heavy_weight | drill_collar
    outer_diameter = "5 in"
    inner_diameter = "4.276 in"
    length = "3300 m"                           # shear_modulus, density: override [steel]

    [bit]
    diameter = "8.5 in"                         # or radius = "4.25 in", not both
    blades = 6
    wearflat_length = "0.4 mm"                  # per blade
    contact_stress = "60 MPa"
    friction_coefficient = 0.6
    gamma = 0.77
    # mass = "100 kg", inertia = "0.5 kg m^2"   # optional, added to the collars'

    [rock]
    specific_energy = "60 MPa"
    zeta = 0.6

    [operating]                                 # optional: the ranges to explore
    rpm = ["40 rpm", "200 rpm"]                 # surface rotary speed
    wob = ["10 kN", "60 kN"]                    # weight on bit

    [limits]                                    # optional, every key too
    top_drive_torque = "35 kN m"                # drillsim.field.limits says what each
    top_drive_power = "600 kW"                  # limit is compared with
    rpm = ["40 rpm", "200 rpm"]
    wob = ["10 kN", "110 kN"]
    bit_rpm = "220 rpm"
    rop = "60 m/h"
    severity = 0.5

    [string]                                    # optional (drillsim.string.settings)
    elements = "auto"                           # or a number of elements
    internal_damping = 0.005                    # damping ratios of the first mode
    mud_damping = 0.03

    [top_drive]                                 # optional (drillsim.field.top_drive)
    controller = "pi"                           # pi | soft_torque | torque_feedback | stiff
    inertia = "2900 kg m^2"
    kp = "38 kN m s/rad"                        # pi and torque_feedback
    ki = "100 kN m/rad"                         # pi (torque_feedback: optional)
    kt = "2 rpm/kN m"                           # pi only, optional: torque feedback
    torque_limit = "60 kN m"                    # optional

Why strings with units: the number and its unit stay side by side, so neither
can be lost or guessed when a line is copied, a bare number is refused, mixed
units (diameters in inches, lengths in metres) read naturally, and a unit of the
wrong kind (``"5 kN"`` for a diameter) is caught.  Every error names the table
and the key: a missing key, an unknown one (with the nearest valid name), a bad
value, or values that contradict each other (an inner diameter not smaller than
the outer one, a string wider than the hole the bit drills, an empty range).

A rig file is read as a file drillsim did not write (``drillsim._untrusted``): a
regular file of at most 1 MiB (a FIFO, a device or a directory is a
:class:`RigFileError`, and never blocks), UTF-8 with or without a byte-order mark,
nested at most 32 deep; the ``name`` is one line without control characters (it is
the title of the advice report), the ``source`` text without control characters
other than newlines and tabs.
"""

from __future__ import annotations

import dataclasses
import difflib
import os
import unicodedata
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from .._untrusted import MAX_TEXT_BYTES, loads_toml, path_of, read_bytes
from ..control.top_drive import CONTROLLER_GROUPS
from ..string.settings import StringModel
from .. import units
from .._validation import check_range
from .bit import Bit, Rock
from .groups import RANGES, from_physical
from .limits import LIMIT_KEYS, Limits
from .string import DrillString, Segment
from .top_drive import RIG_CONTROLLERS, RigTopDrive

if TYPE_CHECKING:
    from ..control.top_drive import TopDrive
    from ..params import Params

__all__ = ["Rig", "OperatingRange", "load_rig", "loads_rig", "RigFileError", "bundled_rigs",
           "bundled_rig_path", "is_bundled_name"]


class RigFileError(ValueError):
    """A rig file that cannot be read: the message names the file, the table and the key."""


@dataclasses.dataclass(frozen=True)
class OperatingRange:
    """The operating ranges to explore.

    Parameters
    ----------
    rpm : (float, float)
        Lowest and highest surface rotary speed [rev/min].
    wob_kn : (float, float)
        Lowest and highest weight on bit [kN].
    """

    rpm: tuple
    wob_kn: tuple

    def __post_init__(self):
        for name, key, scale in (("rpm", "rpm", 1.0), ("wob_kn", "weight_on_bit", 1e-3)):
            pair = getattr(self, name)
            try:
                low, high = pair
            except (TypeError, ValueError):
                raise ValueError(f"{name} must be a pair (lowest, highest), got {pair!r}") from None
            lo, hi, unit = RANGES[key]
            unit = "kN" if key == "weight_on_bit" else unit
            low = check_range(f"{name}[0]", low, lo * scale, hi * scale, unit)
            high = check_range(f"{name}[1]", high, lo * scale, hi * scale, unit)
            if not low < high:
                raise ValueError(f"{name} = ({low!r}, {high!r}): the lowest value must be below "
                                 "the highest")
            object.__setattr__(self, name, (low, high))


@dataclasses.dataclass(frozen=True)
class Rig:
    """A drill string, its bit, the rock and the operating ranges.

    Parameters
    ----------
    string : DrillString
    bit : Bit
    rock : Rock
    operating : OperatingRange, optional
    limits : Limits, optional
        What the top drive, the bit and the hole allow (:mod:`drillsim.field.limits`).
    top_drive : RigTopDrive, optional
        The top drive and its speed controller (:mod:`drillsim.field.top_drive`); None:
        not given (the paper's stiff drive is what the model then runs).
    string_model : drillsim.string.StringModel, optional
        The string's elements and damping (:mod:`drillsim.string.settings`); None: the
        paper's lumped string.
    name, source : str
        A name, and where the numbers come from.

    Notes
    -----
    The lumped quantities of the model follow the choice stated in
    :mod:`drillsim.field.string`: ``C`` from every segment in series, ``I`` and
    ``M`` from the drill collars and the bit.
    """

    string: DrillString
    bit: Bit
    rock: Rock
    operating: OperatingRange | None = None
    name: str = ""
    source: str = ""
    limits: Limits | None = None
    top_drive: RigTopDrive | None = None
    string_model: StringModel | None = None

    def __post_init__(self):
        for name, cls in (("string", DrillString), ("bit", Bit), ("rock", Rock)):
            if not isinstance(getattr(self, name), cls):
                raise ValueError(f"{name} must be a drillsim.field.{cls.__name__}, got "
                                 f"{type(getattr(self, name)).__name__}")
        for key in ("name", "source"):
            _check_text(key, getattr(self, key), one_line=key == "name")
        if self.operating is not None and not isinstance(self.operating, OperatingRange):
            raise ValueError("operating must be a drillsim.field.OperatingRange or None")
        if self.limits is not None and not isinstance(self.limits, Limits):
            raise ValueError("limits must be a drillsim.field.Limits or None")
        if self.top_drive is not None and not isinstance(self.top_drive, RigTopDrive):
            raise ValueError("top_drive must be a drillsim.field.RigTopDrive or None")
        if self.top_drive is not None:
            try:                      # a tuning that this string cannot have, refused now
                self.top_drive.model(self)
            except ValueError as err:
                raise ValueError(f"[top_drive]: {err}") from None
        if self.string_model is not None and not isinstance(self.string_model, StringModel):
            raise ValueError("string_model must be a drillsim.string.StringModel or None")
        widest = max(s.outer_diameter for s in self.string.segments)
        if widest >= 2.0 * self.bit.radius:
            raise ValueError(f"the string (outer diameter up to {widest:g} m) does not fit in the "
                             f"hole of the bit (diameter {2 * self.bit.radius:g} m)")

    # -- lumped quantities ----------------------------------------------------
    @property
    def stiffness(self) -> float:
        """``C`` [N m/rad]: every segment in series."""
        return self.string.torsional_stiffness

    @property
    def inertia(self) -> float:
        """``I`` [kg m^2]: the drill collars and the bit."""
        return self.string.bha_inertia + self.bit.inertia

    @property
    def mass(self) -> float:
        """``M`` [kg]: the drill collars and the bit."""
        return self.string.bha_mass + self.bit.mass

    # -- to the model and back ----------------------------------------------
    def params(self, *, rpm: float, wob_kn: float) -> Params:
        """The dimensionless groups at a surface rotary speed and a weight on bit.

        Parameters
        ----------
        rpm : float
            Surface rotary speed ``Omega_o`` [rev/min] (the bit's mean speed).
        wob_kn : float
            Weight on bit ``W_o`` [kN].

        Returns
        -------
        Params
            With :attr:`~drillsim.Params.scales` set.
        """
        weight = check_range("wob_kn", wob_kn, 0.0, RANGES["weight_on_bit"][1] * 1e-3, "kN")
        b = self.bit
        return from_physical(
            n=b.blades, inertia=self.inertia, stiffness=self.stiffness, mass=self.mass,
            radius=b.radius, specific_energy=self.rock.specific_energy, zeta=self.rock.zeta,
            contact_stress=b.contact_stress, wearflat_length=b.wearflat_length,
            friction_coefficient=b.friction_coefficient, gamma=b.gamma,
            weight_on_bit=weight * 1e3, rpm=rpm)

    def model_top_drive(self) -> TopDrive | None:
        """The rig's ``[top_drive]`` as a :class:`drillsim.TopDrive` in the model's groups
        (:meth:`RigTopDrive.model <drillsim.field.RigTopDrive.model>`); None if not given."""
        return None if self.top_drive is None else self.top_drive.model(self)

    def operating_point(self, params: Params) -> tuple:
        """``(rpm, wob_kn)`` of dimensionless groups of this rig (inverse of :meth:`params`)."""
        s = self.params(rpm=1.0, wob_kn=0.0).scales
        return (s.to_field("rotary_speed", params.omega0, "rpm"),
                s.to_field("force", params.W0, "kN"))

    def replace(self, **changes) -> "Rig":
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)


def _check_text(key, value, one_line):
    """A rig's ``name`` (one line) or ``source`` (lines allowed): text without control
    characters, so that it cannot rewrite the report it goes into (its title, a heading)."""
    if not isinstance(value, str):
        raise ValueError(f"{key} must be a string, got {value!r}")
    allowed = "" if one_line else "\n\t"
    bad = [c for c in value if (unicodedata.category(c) in ("Cc", "Zl", "Zp")
                                and c not in allowed)]
    if bad:
        what = "one line of text" if one_line else "text"
        raise ValueError(f"{key} must be {what} without control characters, got {value!r} "
                         f"(holds {bad[0]!r})")


# -- reading a rig file -------------------------------------------------------
_QUANTITY_KEYS = {
    "steel": {"shear_modulus": "stress", "density": "density"},
    "segment": {"outer_diameter": "length", "inner_diameter": "length", "length": "length",
                "shear_modulus": "stress", "density": "density"},
    "bit": {"diameter": "length", "radius": "length", "wearflat_length": "length",
            "contact_stress": "stress", "mass": "mass", "inertia": "inertia"},
    "rock": {"specific_energy": "stress"},
    "limits": {k: kind for k, (_, kind, _, _) in LIMIT_KEYS.items()
               if kind is not None and k not in ("rpm", "wob")},
    "top_drive": {"inertia": "inertia", "kp": "rotary_damping", "ki": "stiffness",
                  "kt": "speed_per_torque", "torque_limit": "torque"},
}
_NUMBER_KEYS = {"bit": ("blades", "friction_coefficient", "gamma"), "rock": ("zeta",)}
_TABLES = {"rig": ("name", "source"), "steel": ("shear_modulus", "density"),
           "segment": ("kind", "outer_diameter", "inner_diameter", "length", "shear_modulus",
                       "density"),
           "bit": ("diameter", "radius", "blades", "wearflat_length", "contact_stress",
                   "friction_coefficient", "gamma", "mass", "inertia"),
           "rock": ("specific_energy", "zeta"), "operating": ("rpm", "wob"),
           "limits": tuple(LIMIT_KEYS),
           "top_drive": ("controller", "inertia", "kp", "ki", "kt", "torque_limit"),
           "string": ("elements", "accuracy", "modes", "internal_damping", "mud_damping",
                      "mass", "axial", "axial_elements")}
_OPTIONAL = {"rig": ("source",), "segment": ("shear_modulus", "density"),
             "bit": ("diameter", "radius", "mass", "inertia"), "limits": tuple(LIMIT_KEYS),
             "top_drive": ("inertia", "kp", "ki", "kt", "torque_limit"), "string": _TABLES["string"]}
#: The keys each controller of ``[top_drive]`` needs, and those it may have.
_TOP_DRIVE_KEYS = CONTROLLER_GROUPS


class _Reader:
    """Reads the tables of one rig file, every error prefixed with the file and the place."""

    def __init__(self, origin):
        self.origin = origin

    def fail(self, where, message):
        raise RigFileError(f"{self.origin}: {where}: {message}")

    def table(self, data, name, where=None):
        where = where or f"[{name}]"
        if not isinstance(data, dict):
            self.fail(where, f"must be a table, got {data!r}")
        valid = _TABLES[name]
        for key in data:
            if key not in valid:
                near = difflib.get_close_matches(key, valid, n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                self.fail(where, f"unknown key {key!r}{hint}; valid keys: {', '.join(valid)}")
        for key in valid:
            if key not in data and key not in _OPTIONAL.get(name, ()):
                self.fail(where, f"missing key {key!r}{self._example(name, key)}")
        return data

    @staticmethod
    def _example(name, key):
        kind = _QUANTITY_KEYS.get(name, {}).get(key)
        if kind:
            return f" (a {kind.replace('_', ' ')}, e.g. \"1 {next(iter(units.UNITS[kind]))}\")"
        return ""

    def quantity(self, data, name, key, where):
        try:
            return units.parse(key, data[key], _QUANTITY_KEYS[name][key])
        except ValueError as err:
            self.fail(where, str(err))

    def number(self, data, key, where):
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, f"{key} = {value!r} must be a plain number (it has no unit)")
        return value

    def build(self, where, cls, **kwargs):
        try:
            return cls(**kwargs)
        except ValueError as err:
            self.fail(where, str(err))

    def rig(self, data):
        top = [k for k in data if k not in _TABLES]
        if top:
            near = difflib.get_close_matches(top[0], list(_TABLES), n=1)
            hint = f" (did you mean [{near[0]}]?)" if near else ""
            self.fail("top level", f"unknown table {top[0]!r}{hint}; valid tables: "
                      f"{', '.join(_TABLES)}")
        for name in ("rig", "steel", "segment", "bit", "rock"):
            if name not in data:
                self.fail("top level", f"missing table [{name}]" if name != "segment" else
                          "missing [[segment]] tables (the drill string, top to bottom)")
        info = self.table(data["rig"], "rig")
        for key in info:
            try:
                _check_text(key, info[key], one_line=key == "name")
            except ValueError as err:
                self.fail("[rig]", str(err))
        steel = self.table(data["steel"], "steel")
        steel = {k: self.quantity(steel, "steel", k, "[steel]") for k in steel}
        return self.build("[bit] and [[segment]]", Rig,
                          string=self.string(data["segment"], steel), bit=self.bit(data["bit"]),
                          rock=self.rock(data["rock"]),
                          operating=(self.operating(data["operating"]) if "operating" in data
                                     else None),
                          limits=self.limits(data["limits"]) if "limits" in data else None,
                          top_drive=(self.top_drive(data["top_drive"]) if "top_drive" in data
                                     else None),
                          string_model=(self.string_model(data["string"]) if "string" in data
                                        else None),
                          name=info["name"], source=info.get("source", ""))

    def string(self, segments, steel):
        if not isinstance(segments, list) or not segments:
            self.fail("[[segment]]", "give the drill string as [[segment]] tables, top to bottom")
        built = []
        for i, seg in enumerate(segments, start=1):
            where = f"[[segment]] #{i}"
            self.table(seg, "segment", where)
            if not isinstance(seg["kind"], str):
                self.fail(where, f"kind must be a string, got {seg['kind']!r}")
            values = {**steel, **{k: self.quantity(seg, "segment", k, where)
                                  for k in seg if k != "kind"}}
            built.append(self.build(where, Segment, kind=seg["kind"], **values))
        try:
            return DrillString(tuple(built))
        except ValueError as err:
            self.fail("[[segment]]", str(err))

    def bit(self, data):
        self.table(data, "bit")
        if ("diameter" in data) == ("radius" in data):
            self.fail("[bit]", "give exactly one of diameter and radius")
        values = {k: self.quantity(data, "bit", k, "[bit]") for k in data
                  if k in _QUANTITY_KEYS["bit"]}
        if "diameter" in values:
            values["radius"] = values.pop("diameter") / 2.0
        values.update({k: self.number(data, k, "[bit]") for k in _NUMBER_KEYS["bit"]})
        return self.build("[bit]", Bit, **values)

    def rock(self, data):
        self.table(data, "rock")
        return self.build("[rock]", Rock,
                          specific_energy=self.quantity(data, "rock", "specific_energy", "[rock]"),
                          zeta=self.number(data, "zeta", "[rock]"))

    def pair(self, data, key, where):
        """``[lowest, highest]`` of the key ``rpm`` (in RPM) or ``wob`` (in kN)."""
        kind, unit = {"rpm": ("rotary_speed", "rpm"), "wob": ("force", "kN")}[key]
        pair = data[key]
        if not isinstance(pair, list) or len(pair) != 2:
            self.fail(where, f"{key} must be a pair [lowest, highest], e.g. "
                      f"[\"40 {unit}\", \"200 {unit}\"], got {pair!r}")
        try:
            return tuple(units.parse(f"{key}[{j}]", v, kind) / units.factor(kind, unit)
                         for j, v in enumerate(pair))
        except ValueError as err:
            self.fail(where, str(err))

    def operating(self, data):
        self.table(data, "operating")
        return self.build("[operating]", OperatingRange, rpm=self.pair(data, "rpm", "[operating]"),
                          wob_kn=self.pair(data, "wob", "[operating]"))

    def limits(self, data):
        self.table(data, "limits")
        values = {}
        for key in data:
            name, kind, unit, _ = LIMIT_KEYS[key]
            if key in ("rpm", "wob"):
                values[name] = self.pair(data, key, "[limits]")
            elif kind is None:
                values[name] = self.number(data, key, "[limits]")
            else:
                values[name] = self.quantity(data, "limits", key, "[limits]") \
                    / units.factor(kind, unit)
        return self.build("[limits]", Limits, **values)


    def top_drive(self, data):
        where = "[top_drive]"
        self.table(data, "top_drive")
        controller = data["controller"]
        if not isinstance(controller, str) or controller not in RIG_CONTROLLERS:
            self.fail(where, f"controller = {controller!r} is not a controller; valid: "
                      f"{', '.join(repr(c) for c in RIG_CONTROLLERS)}")
        needed, allowed = _TOP_DRIVE_KEYS[controller]
        for key in needed:
            if key not in data:
                self.fail(where, f"missing key {key!r} (controller = {controller!r} needs "
                          f"{', '.join(needed)}){self._example('top_drive', key)}")
        extra = [k for k in data if k != "controller" and k not in needed + allowed]
        if extra:
            why = {"soft_torque": "the soft-torque tuning sets its own gains from the inertia "
                                  "and the string (docs/control.md); for gains of your own "
                                  "give controller = \"pi\"",
                   "torque_feedback": "the torque-feedback tuning sets kt from the inertia, "
                                      "kp and the string (docs/control.md); for a kt of "
                                      "your own give controller = \"pi\"",
                   "stiff": "the stiff drive is the paper's: the top turns at the set speed"}
            self.fail(where, f"{extra[0]!r} does not go with controller = {controller!r}: "
                      f"{why.get(controller, '')}")
        values = {k: self.quantity(data, "top_drive", k, where) for k in data
                  if k != "controller"}
        if "torque_limit" in values:
            values["torque_limit_kn_m"] = values.pop("torque_limit") / 1e3
        return self.build(where, RigTopDrive, controller=controller, **values)


    def string_model(self, data):
        where = "[string]"
        self.table(data, "string")
        values = {}
        elements = data.get("elements", "auto")
        if elements != "auto" and (isinstance(elements, bool) or not isinstance(elements, int)):
            self.fail(where, f"elements = {elements!r} must be a whole number of elements "
                      f"(1 to 2000) or \"auto\"")
        values["elements"] = elements
        for key in ("accuracy", "modes"):
            if key in data and elements != "auto":
                self.fail(where, f"{key!r} goes with elements = \"auto\" only (it chooses N)")
        for key in ("accuracy", "modes", "internal_damping", "mud_damping"):
            if key in data:
                values[key] = self.number(data, key, where)
        if "mass" in data:
            values["mass"] = data["mass"]
        if "axial_elements" in data:
            n = data["axial_elements"]
            if n != "auto" and (isinstance(n, bool) or not isinstance(n, int)):
                self.fail(where, f"axial_elements = {n!r} must be a whole number of elements "
                          f"(1 to 2000) or \"auto\"")
            values["axial_elements"] = n
        if "axial" in data:
            if not isinstance(data["axial"], bool):
                self.fail(where, f"axial = {data['axial']!r} must be true or false (whether the "
                          "axial line is resolved too)")
            values["axial"] = data["axial"]
        return self.build(where, StringModel, **values)


def loads_rig(text: str, origin: str = "<rig>") -> Rig:
    """Read a rig from the text of a TOML rig file (format in the module docstring).

    Raises
    ------
    RigFileError
        A ``ValueError`` naming ``origin``, the table and the key at fault.
    """
    if not isinstance(text, str):
        raise RigFileError(f"{origin}: the text of a rig file must be a str, got "
                           f"{type(text).__name__}")
    try:
        data = loads_toml(text)
    except ValueError as err:
        raise RigFileError(f"{origin}: {err}") from None
    return _Reader(origin).rig(data)


#: The suffix of a rig file.
RIG_SUFFIX = ".toml"


def bundled_rigs() -> tuple[str, ...]:
    """The names of the rig files that come with drillsim, for :func:`load_rig`.

    They are installed with the package (``drillsim/field/rigs``), so that
    ``load_rig("pdc-8.5in-5in-dp")`` and ``drillsim advise pdc-8.5in-5in-dp`` work
    from any directory; ``docs/drillers.md`` says where each one's numbers come from.
    """
    folder = resources.files("drillsim.field") / "rigs"
    return tuple(sorted(entry.name[:-len(RIG_SUFFIX)] for entry in folder.iterdir()
                        if entry.name.endswith(RIG_SUFFIX)))


def bundled_rig_path(name: str) -> Path:
    """The path of the bundled rig file ``name`` (one of :func:`bundled_rigs`).

    Raises
    ------
    RigFileError
        If ``name`` is not a bundled rig.
    """
    stem = name[:-len(RIG_SUFFIX)] if name.endswith(RIG_SUFFIX) else name
    if stem not in bundled_rigs():
        raise RigFileError(f"{name!r} is neither a rig file nor one of the rigs that come with "
                           f"drillsim ({', '.join(bundled_rigs())})")
    return Path(str(resources.files("drillsim.field") / "rigs" / (stem + RIG_SUFFIX)))


def is_bundled_name(source: str | os.PathLike) -> bool:
    """``source`` names a bundled rig (:func:`bundled_rigs`, with or without ``.toml``)
    and no file of that name is in the working directory."""
    if not isinstance(source, str) or os.sep in source or "/" in source:
        return False
    stem = source[:-len(RIG_SUFFIX)] if source.endswith(RIG_SUFFIX) else source
    return stem in bundled_rigs() and not Path(source).exists()


def load_rig(source: str | os.PathLike) -> Rig:
    """Read a rig from a TOML rig file (format in the module docstring).

    Parameters
    ----------
    source : str or os.PathLike
        The path of a rig file, or the name of a rig that comes with drillsim
        (:func:`bundled_rigs`, e.g. ``"well-b-pdc-8.5in"``); a file of that name in
        the working directory comes first.

    Raises
    ------
    RigFileError
        If the file cannot be read or a value is missing, unknown or inconsistent.

    Examples
    --------
    >>> from drillsim import field
    >>> rig = field.load_rig("pdc-8.5in-5in-dp")
    >>> rig.bit.blades
    6
    """
    try:
        path = (bundled_rig_path(source) if is_bundled_name(source)
                else path_of("load_rig: source", source))
    except ValueError as err:
        raise RigFileError(str(err)) from None
    try:
        raw = read_bytes(path, MAX_TEXT_BYTES)
    except ValueError as err:
        hint = ""
        if isinstance(source, str) and Path(source).name == source and not path.exists():
            hint = f"; the rigs that come with drillsim: {', '.join(bundled_rigs())}"
        raise RigFileError(f"{path}: cannot read the rig file: {err}{hint}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise RigFileError(f"{path}: not a UTF-8 text file") from None
    return loads_rig(text, origin=str(path))
