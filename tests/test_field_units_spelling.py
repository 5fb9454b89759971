"""Units as drillers type them (drillsim.field.units): aliases, case, fractions, thousands,
and the unit systems of the output (issue 22, item 3)."""

import math

import numpy as np
import pytest

from drillsim.field import units

INCH, FOOT, LBF = 0.0254, 0.3048, 0.45359237 * 9.80665


@pytest.mark.parametrize("text, kind, si", [        # every spelling of the issue
    ("120 RPM", "rotary_speed", 120 * 2 * math.pi / 60),
    ("120 rev/min", "rotary_speed", 120 * 2 * math.pi / 60),
    ("10 ft-lbf", "torque", 10 * FOOT * LBF),
    ("10 kNm", "torque", 10e3),
    ("10 kN.m", "torque", 10e3),
    ("6 3/4 in", "length", 6.75 * INCH),
    ("7850 kg/m3", "density", 7850.0),
    ("30 m/hr", "axial_speed", 30 / 3600),
    ("100 ft/hr", "axial_speed", 100 * FOOT / 3600),
    ("20 kip", "force", 20e3 * LBF),
    ("200 daN", "force", 2000.0),
    ("1,000 m", "length", 1000.0),
    # and their neighbours
    ("6-3/4 in", "length", 6.75 * INCH),
    ("2 13/16 in", "length", (2 + 13 / 16) * INCH),
    ("3/4 in", "length", 0.75 * INCH),
    ("12,500.5 ft", "length", 12500.5 * FOOT),
    ("1,234,567 N", "force", 1234567.0),
    ("-1.5e3 m", "length", -1500.0),
    ("10 kN-m", "torque", 10e3),
    ("10 kN·m", "torque", 10e3),
    ("10 KNM", "torque", 10e3),
    ("10 lbf-ft", "torque", 10 * FOOT * LBF),
    ("10 ft-lb", "torque", 10 * FOOT * LBF),
    ("7850 kg/m³", "density", 7850.0),
    ("7850 KG/M^3", "density", None),        # refused: the M of M^3 is not a metre's m
    ("5 MPA", "stress", 5e6),
    ("5 Mpa", "stress", 5e6),
    ("25 KN", "force", 25e3),
    ("2 TF", "force", 2e3 * 9.80665),
    ("90 rpm", "rotary_speed", 90 * 2 * math.pi / 60),
    ("2 MIN", "time", 120.0),
    ("1.5 hrs", "time", 5400.0),
    ("5 inches", "length", 5 * INCH),
    ('5"', "length", 5 * INCH),
    ("400 HP", "power", 400 * 550 * FOOT * LBF),
])
def test_the_spellings_drillers_type_parse(text, kind, si):
    if si is None:
        with pytest.raises(ValueError, match="the case of a leading 'm' or 'M' matters"):
            units.parse("key", text, kind)
    else:
        assert units.parse("key", text, kind) == pytest.approx(si, rel=1e-14)


def _all_spellings():
    for kind, table in units.UNITS.items():
        for unit in table:
            yield kind, unit, unit
        for alias, unit in units.ALIASES.get(kind, {}).items():
            yield kind, alias, unit


@pytest.mark.parametrize("kind, spelling, unit", list(_all_spellings()))
def test_every_unit_and_alias_round_trips_to_1e_12(kind, spelling, unit):
    assert units.canonical(kind, spelling) == unit
    rng = np.random.default_rng(abs(hash(spelling)) % 2 ** 32)
    for x in map(float, rng.uniform(-1e4, 1e4, 5)):
        si = units.parse("key", f"{x!r} {spelling}", kind)
        assert si == pytest.approx(x * units.UNITS[kind][unit], rel=1e-15)
        for target in units.UNITS[kind]:
            there = units.convert(x, kind, spelling, target)
            assert units.convert(there, kind, target, spelling) == pytest.approx(x, rel=1e-12)


def _recase(spelling, change):
    """``spelling`` with ``change`` applied to every letter but a leading m/M of a factor."""
    out, start = [], True
    for ch in spelling:
        keep = start and ch in "mM"
        out.append(ch if keep else change(ch))
        start = ch in " /"
    return "".join(out)


@pytest.mark.parametrize("kind, spelling, unit", list(_all_spellings()))
def test_case_is_ignored_where_it_is_unambiguous(kind, spelling, unit):
    for change in (str.upper, str.lower):
        assert units.canonical(kind, _recase(spelling, change)) == unit


@pytest.mark.parametrize("text, kind, fragment", [
    ("5 mN", "force", "did you mean 'MN'"),
    ("5 mpa", "stress", "did you mean 'MPa'"),
    ("5 MM", "length", "did you mean 'mm'"),
    ("5 M", "length", "did you mean 'm'"),
])
def test_milli_and_mega_are_never_folded(text, kind, fragment):
    with pytest.raises(ValueError, match=fragment):
        units.parse("key", text, kind)


@pytest.mark.parametrize("text, kind, fragment", [
    ("5 furlongs", "length", "'furlongs' is not a unit of length; valid units: m, mm, cm, km, "
                             "in, ft"),
    ("10 kN m", "length", "'kN m' is a unit of torque"),
    ("10 ft-lbf", "length", "'ft-lbf' is a unit of torque"),
    ("1,5 m", "length", "a comma separates thousands"),
    ("1,0000 m", "length", "a comma separates thousands"),
    ("6 5/4 in", "length", "is not '<number> <unit>'"),
    ("3/0 in", "length", "is not '<number> <unit>'"),
    ("5 mph", "axial_speed", "valid units: m/s, m/h, ft/h"),
    ("120", "rotary_speed", "is not '<number> <unit>'"),
    (120, "rotary_speed", "has no unit"),
])
def test_nonsense_is_refused_with_the_key_and_the_valid_units(text, kind, fragment):
    with pytest.raises(ValueError) as info:
        units.parse("outer_diameter", text, kind)
    assert str(info.value).startswith("outer_diameter = ")
    assert fragment in str(info.value)
    assert "units of" in str(info.value) or "valid units" in str(info.value)


def test_unit_systems_give_every_kind_and_convert_exactly():
    assert set(units.SYSTEMS["si"]) == set(units.SYSTEMS["imperial"])
    for system in units.SYSTEMS:
        for kind in units.SYSTEMS[system]:
            value, unit = units.to_display(kind, 1.0, system)
            assert value > 0 and unit == units.display_unit(kind, system)
    value, unit = units.to_display("force", 4448.2216152605, "imperial")
    assert unit == "klbf" and value == pytest.approx(1.0, rel=1e-12)
    assert units.to_display("torque", 1.0, "imperial", "kN m")[0] == \
        pytest.approx(1e3 / (FOOT * LBF), rel=1e-12)
    assert units.to_display("axial_speed", 30.0, "Imperial", "m/h")[0] == \
        pytest.approx(30 / FOOT, rel=1e-12)
    with pytest.raises(ValueError, match="valid: si, imperial"):
        units.check_system("metric")
