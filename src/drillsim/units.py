"""Quantities written with their unit, as drillers type them: the unit table of the field layer.

A rig file gives every dimensional value as a string that carries its unit,
``outer_diameter = "5 in"``, ``length = "3300 m"``, ``contact_stress = "60 MPa"``.
A bare number is refused (its unit would be a guess), and so is a unit of the
wrong kind (a force where a length is expected).  :func:`parse` reads such a
string into SI units; :func:`convert` changes a number between two units of the
same kind.  The same table serves the conversions of :class:`~drillsim.field.PhysicalScales`
and the output in a unit system (:data:`SYSTEMS`, :func:`display_unit`).

What is read (``docs/units.md`` lists every spelling):

- **numbers**: ``120``, ``-1.5e3``, ``.5``, thousands separated by commas in groups
  of three (``1,000``, ``12,500.5``; ``1,5`` is refused: a decimal comma would be a
  guess), and whole numbers with a fraction (``6 3/4``, ``6-3/4``, ``3/4``,
  ``2 13/16``);
- **units**: each canonical spelling of :data:`UNITS` and its aliases of
  :data:`ALIASES` (``RPM``, ``rev/min``, ``ft-lbf``, ``kNm``, ``kN.m``,
  ``kg/m3``, ``m/hr``, ``kip``, ``daN``, ...); a product of units may be written
  with a space, ``-``, ``.``, ``*`` or ``·`` (``kN m``, ``kN-m``, ``kN.m``), a power
  with or without ``^`` (``m^3``, ``m3``, ``m³``);
- **case**: ignored, except for the letter ``m`` or ``M`` at the start of a unit or
  of a factor of one (``m`` in ``kg/m^3``), which is kept as written: ``M`` is mega
  and ``m`` milli or the metre, so ``MN``/``MPa`` and ``mm`` must be written so, and
  ``mN``, ``mpa``, ``MM`` or ``KG/M3`` are refused rather than read as the unit a
  different case would give (``min`` is folded: ``MIN`` is minutes).

Every factor is exact by definition (the international inch and foot, the
avoirdupois pound, the US gallon, standard gravity 9.80665 m/s^2 for the
pound-force and the kilogram-force), except the revolution per minute, which is
``2 pi / 60`` rad/s.
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["UNITS", "ALIASES", "SYSTEMS", "parse", "parse_number", "convert", "factor",
           "canonical", "display_unit", "to_display", "check_system"]

_INCH = 0.0254
_FOOT = 0.3048
_POUND = 0.45359237
_GRAVITY = 9.80665
_POUND_FORCE = _POUND * _GRAVITY
_GALLON = 231.0 * _INCH ** 3            # the US gallon, 231 cubic inches

#: kind -> {canonical unit: value of one unit in SI}.  The first unit of each kind is its SI unit.
UNITS = {
    "length": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "km": 1e3, "in": _INCH, "ft": _FOOT},
    "time": {"s": 1.0, "min": 60.0, "h": 3600.0},
    "mass": {"kg": 1.0, "t": 1e3, "lb": _POUND},
    "force": {"N": 1.0, "daN": 10.0, "kN": 1e3, "MN": 1e6, "kgf": _GRAVITY,
              "tf": 1e3 * _GRAVITY, "lbf": _POUND_FORCE, "klbf": 1e3 * _POUND_FORCE},
    "torque": {"N m": 1.0, "daN m": 10.0, "kN m": 1e3, "ft lbf": _FOOT * _POUND_FORCE,
               "kft lbf": 1e3 * _FOOT * _POUND_FORCE},
    "stress": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "bar": 1e5,
               "psi": _POUND_FORCE / _INCH ** 2, "ksi": 1e3 * _POUND_FORCE / _INCH ** 2},
    "density": {"kg/m^3": 1.0, "g/cm^3": 1e3, "lb/ft^3": _POUND / _FOOT ** 3,
                "ppg": _POUND / _GALLON},
    "inertia": {"kg m^2": 1.0, "lb ft^2": _POUND * _FOOT ** 2},
    "stiffness": {"N m/rad": 1.0, "kN m/rad": 1e3, "ft lbf/rad": _FOOT * _POUND_FORCE},
    "rotary_damping": {"N m s/rad": 1.0, "kN m s/rad": 1e3, "ft lbf s/rad": _FOOT * _POUND_FORCE},
    "rotary_speed": {"rad/s": 1.0, "rpm": 2.0 * math.pi / 60.0},
    # a torque feedback's gain: set-point speed per unit of torque
    "speed_per_torque": {"rad/s/N m": 1.0, "rpm/kN m": 2.0 * math.pi / 60.0 / 1e3,
                         "rpm/kft lbf": 2.0 * math.pi / 60.0 / (1e3 * _FOOT * _POUND_FORCE)},
    "axial_speed": {"m/s": 1.0, "m/h": 1.0 / 3600.0, "ft/h": _FOOT / 3600.0},
    "power": {"W": 1.0, "kW": 1e3, "hp": 550.0 * _FOOT * _POUND_FORCE},   # mechanical hp
}

#: kind -> {alias: canonical unit}: other spellings of the units of :data:`UNITS`
#: (matched after the normalisation of the module docstring: products with a space,
#: powers with ``^``).
ALIASES = {
    "length": {"metre": "m", "metres": "m", "meter": "m", "meters": "m", "inch": "in",
               "inches": "in", '"': "in", "foot": "ft", "feet": "ft", "'": "ft"},
    "time": {"sec": "s", "secs": "s", "second": "s", "seconds": "s", "minute": "min",
             "minutes": "min", "mins": "min", "hr": "h", "hrs": "h", "hour": "h",
             "hours": "h"},
    "mass": {"kilogram": "kg", "kilograms": "kg", "tonne": "t", "tonnes": "t", "lbs": "lb",
             "lbm": "lb"},
    "force": {"newton": "N", "newtons": "N", "kip": "klbf", "kips": "klbf",
              "kilonewton": "kN", "kilonewtons": "kN"},
    "torque": {"Nm": "N m", "kNm": "kN m", "daNm": "daN m", "lbf ft": "ft lbf",
               "ft lb": "ft lbf", "ft lbs": "ft lbf", "lb ft": "ft lbf", "ftlb": "ft lbf",
               "kft lb": "kft lbf", "ft klbf": "kft lbf", "klbf ft": "kft lbf",
               "kip ft": "kft lbf", "ft kip": "kft lbf"},
    "stress": {"N/m^2": "Pa", "lbf/in^2": "psi"},
    "density": {"kg m^-3": "kg/m^3", "g/cc": "g/cm^3", "lbm/ft^3": "lb/ft^3",
                "lb/gal": "ppg"},
    "inertia": {"lbm ft^2": "lb ft^2"},
    "stiffness": {"Nm/rad": "N m/rad", "kNm/rad": "kN m/rad", "ft lb/rad": "ft lbf/rad"},
    "rotary_damping": {"Nms/rad": "N m s/rad", "kNms/rad": "kN m s/rad",
                       "ft lb s/rad": "ft lbf s/rad"},
    "rotary_speed": {"rev/min": "rpm", "r/min": "rpm", "revs/min": "rpm", "1/min": "rpm"},
    "speed_per_torque": {"rad/s/Nm": "rad/s/N m", "rpm/kNm": "rpm/kN m",
                         "rpm/kft lb": "rpm/kft lbf", "rpm/ft klbf": "rpm/kft lbf"},
    "axial_speed": {"m/hr": "m/h", "ft/hr": "ft/h", "fph": "ft/h"},
    "power": {"horsepower": "hp"},
}

#: The unit each kind of result is given in, per unit system (``"si"``, ``"imperial"``).
SYSTEMS = {
    "si": {"length": "m", "diameter": "mm", "depth_of_cut": "mm", "time": "s", "mass": "kg",
           "force": "kN", "torque": "kN m", "stress": "MPa", "density": "kg/m^3",
           "rotary_speed": "rpm", "axial_speed": "m/h", "power": "kW"},
    "imperial": {"length": "ft", "diameter": "in", "depth_of_cut": "in", "time": "s",
                 "mass": "lb", "force": "klbf", "torque": "ft lbf", "stress": "psi",
                 "density": "ppg", "rotary_speed": "rpm", "axial_speed": "ft/h",
                 "power": "hp"},
}
#: The display kinds that are a kind of :data:`UNITS` under another name.
_DISPLAY_KINDS = {"diameter": "length", "depth_of_cut": "length"}

_SUPER = str.maketrans({"²": "^2", "³": "^3", "·": " ", "⋅": " ", "*": " "})
_INT = r"\d{1,3}(?:,\d{3})+|\d+"
_NUMBER = re.compile(
    rf"^\s*(?P<sign>[-+]?)(?:(?P<whole>{_INT})(?:\s+|-)(?P<num>\d+)/(?P<den>\d+)"
    rf"|(?P<fnum>\d+)/(?P<fden>\d+)"
    rf"|(?P<dec>(?:{_INT})(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?))(?P<rest>.*)$")


def _kind_units(kind):
    try:
        return UNITS[kind]
    except KeyError:
        raise ValueError(f"unknown kind of quantity {kind!r}; valid kinds: "
                         f"{', '.join(UNITS)}") from None


def _normalise(unit):
    """A unit spelling with one space between factors and powers as ``^n``."""
    text = str(unit).translate(_SUPER).strip()
    text = re.sub(r"(?<=[A-Za-z])[-.](?=[A-Za-z])", " ", text)      # ft-lbf, kN.m
    text = re.sub(r"(?<=[A-Za-z])(-?\d)\b", r"^\1", text)             # m3 -> m^3
    text = re.sub(r"\s*/\s*", "/", text)
    return " ".join(text.split())


def _spellings(kind):
    units = _kind_units(kind)
    return {**{u: u for u in units}, **ALIASES.get(kind, {})}


def _factors(spelling):
    return re.split(r"[ /]", spelling)


def _same_case_of_m(spelling, typed):
    """Each factor of ``spelling`` that starts with ``m`` or ``M`` (but ``min``) starts so in
    ``typed`` too: ``M`` is mega, ``m`` milli or the metre, never folded."""
    pairs = zip(_factors(spelling), _factors(typed))
    return all(a[:1] == b[:1] for a, b in pairs
               if a[:1] in ("m", "M") and not a.lower().startswith("min"))


def _lookup(kind, spelled):
    """The canonical unit of the normalised spelling ``spelled`` of ``kind``, or None."""
    table = _spellings(kind)
    if spelled in table:
        return table[spelled]
    folded = {u for s, u in table.items() if s.lower() == spelled.lower()
              and _same_case_of_m(s, spelled)}
    return folded.pop() if len(folded) == 1 else None


def canonical(kind: str, unit: str) -> str:
    """The canonical spelling (a key of :data:`UNITS`) of ``unit``, a unit of ``kind``.

    Raises
    ------
    ValueError
        If ``unit`` is not a spelling of a unit of ``kind``; the message lists the
        valid units, and says of which kind ``unit`` is, if of another.
    """
    spelled = _normalise(unit)
    found = _lookup(kind, spelled)
    if found is not None:
        return found
    other = [k for k in UNITS if k != kind and _lookup(k, spelled) is not None]
    cased = [s for s in _spellings(kind) if s.lower() == spelled.lower()]
    hint = ""
    if other:
        hint = f" ({unit!r} is a unit of {other[0]})"
    elif cased:
        hint = (" (the case of a leading 'm' or 'M' matters: M is mega, m milli or the "
                f"metre; did you mean {' or '.join(repr(s) for s in cased)}?)")
    raise ValueError(f"{unit!r} is not a unit of {kind}{hint}; valid units: "
                     f"{', '.join(_kind_units(kind))}")


def factor(kind: str, unit: str) -> float:
    """The value in SI of one ``unit`` of quantity ``kind`` (any spelling of :func:`canonical`).

    Raises
    ------
    ValueError
        If ``unit`` is not a unit of ``kind`` (the message lists those that are).
    """
    return _kind_units(kind)[canonical(kind, unit)]


def convert(value: float, kind: str, from_unit: str, to_unit: str) -> float:
    """``value`` in ``from_unit`` expressed in ``to_unit`` (both units of ``kind``)."""
    return value * factor(kind, from_unit) / factor(kind, to_unit)


def parse_number(text: str) -> tuple:
    """The number at the start of ``text`` and the rest: ``(value, rest)``, or None.

    Reads the numbers of the module docstring: decimals with an optional exponent,
    thousands in groups of three separated by commas, and fractions (``6 3/4``,
    ``6-3/4``, ``3/4``).  A comma not followed by exactly three digits makes the text
    not a number (``1,5`` would be a guess between 1.5 and 15).
    """
    match = _NUMBER.match(str(text))
    if match is None:
        return None
    g = match.groupdict()
    rest = g["rest"]
    if re.match(r"^[,\d]", rest):          # 1,5 or 1,0000: not a number of this grammar
        return None
    sign = -1.0 if g["sign"] == "-" else 1.0
    if g["whole"] is not None or g["fnum"] is not None:
        whole = float(g["whole"].replace(",", "")) if g["whole"] is not None else 0.0
        num, den = (g["num"], g["den"]) if g["whole"] is not None else (g["fnum"], g["fden"])
        if int(den) == 0 or int(num) >= int(den) and g["whole"] is not None:
            return None
        value = whole + int(num) / int(den)
    else:
        value = float(g["dec"].replace(",", ""))
    return sign * value, rest.strip()


def parse(name: str, text: str, kind: str) -> float:
    """Read ``"<number> <unit>"`` as a value in SI units.

    Parameters
    ----------
    name : str
        The key the value belongs to, named in every error message.
    text : str
        The quantity, e.g. ``"5 in"``, ``"6 3/4 in"``, ``"60 MPa"``, ``"1,000 m"``,
        ``"10 kN.m"`` (the module docstring says what is read).
    kind : str
        The kind of quantity the key expects (a key of :data:`UNITS`).

    Returns
    -------
    float
        The value in the SI unit of ``kind``.

    Raises
    ------
    ValueError
        Naming ``name``: a bare number (no unit), text that is not a number and a
        unit, or a unit that is not one of ``kind`` (the message lists the valid units).
    """
    units = _kind_units(kind)
    valid = f"(units of {kind}: {', '.join(units)})"
    example = f'"1 {next(iter(units))}"'
    if isinstance(text, bool) or isinstance(text, (int, float)):
        raise ValueError(f"{name} = {text!r} has no unit; write it as a string with its unit, "
                         f"e.g. {example} {valid}")
    if not isinstance(text, str):
        raise ValueError(f"{name} must be a string '<number> <unit>', got {text!r}")
    read = parse_number(text)
    if read is None or not read[1]:
        comma = (" (a comma separates thousands, in groups of three: 1,500; the decimal "
                 "mark is a point: 1.5)" if "," in text else "")
        raise ValueError(f"{name} = {text!r} is not '<number> <unit>'{comma}, e.g. {example} "
                         f"{valid}")
    number, unit = read
    try:
        scale = factor(kind, unit)
    except ValueError as err:
        raise ValueError(f"{name} = {text!r}: {err}") from None
    value = number * scale
    if not math.isfinite(value):
        raise ValueError(f"{name} = {text!r} is not a finite quantity")
    return value


def check_system(units: str) -> str:
    """``units`` as a key of :data:`SYSTEMS` (case ignored); a ValueError naming the valid ones."""
    key = str(units).lower() if isinstance(units, str) else None
    if key not in SYSTEMS:
        raise ValueError(f"units = {units!r} is not a unit system; valid: {', '.join(SYSTEMS)}")
    return key


def display_unit(kind: str, units: str = "si") -> str:
    """The unit in which a quantity of ``kind`` is given in the system ``units``.

    ``kind`` is a kind of :data:`UNITS`, or ``diameter`` and ``depth_of_cut`` (lengths
    given in a smaller unit), or ``power``.
    """
    system = SYSTEMS[check_system(units)]
    if kind not in system:
        raise ValueError(f"no unit of {kind!r} in the unit systems; valid kinds: "
                         f"{', '.join(system)}")
    return system[kind]


def to_display(kind: str, value: ArrayLike, units: str = "si",
               from_unit: str | None = None) -> tuple:
    """``value`` of ``kind`` (in SI, or in ``from_unit``) in the unit of the system ``units``.

    Returns
    -------
    (value, unit)
        The converted value (a number or an array, as ``value``) and its unit.
    """
    unit = display_unit(kind, units)
    table_kind = _DISPLAY_KINDS.get(kind, kind)
    base = factor(table_kind, from_unit) if from_unit else 1.0
    return value * (base / factor(table_kind, unit)), unit
