"""Drill string, bit and rig, and the TOML rig files (drillsim.field.string, .bit, .rig)."""

import math
import pathlib

import pytest

from drillsim.field import (Bit, DrillString, OperatingRange, Rig, RigFileError, Rock, Segment,
                            load_rig, loads_rig, polar_moment)
from drillsim.field import bundled_rig_path

INCH = 0.0254
ROOT = pathlib.Path(__file__).resolve().parents[1]
WORKED = bundled_rig_path("pdc-8.5in-5in-dp")


def test_polar_moment_and_segment_formulas():
    s = Segment("drill_pipe", 5 * INCH, 4.276 * INCH, 1000.0, shear_modulus=79.3e9,
                density=7850.0)
    J = math.pi * ((5 * INCH) ** 4 - (4.276 * INCH) ** 4) / 32
    assert s.polar_moment == pytest.approx(J, rel=1e-15) == polar_moment(5 * INCH, 4.276 * INCH)
    assert s.torsional_stiffness == pytest.approx(79.3e9 * J / 1000.0, rel=1e-15)
    assert s.inertia == pytest.approx(7850.0 * J * 1000.0, rel=1e-15)
    # a solid shaft: J = pi d^4 / 32, and rho J L = M d^2 / 8 (a solid cylinder's M r^2 / 2)
    solid = Segment("drill_collar", 0.2, 0.0, 10.0)
    assert solid.inertia == pytest.approx(solid.mass * 0.2 ** 2 / 8, rel=1e-14)


def test_drill_pipe_body_weight_matches_the_api_plain_end_weight():
    """5 in 19.50 lb/ft drill pipe: API plain-end (tube body) weight 17.93 lb/ft."""
    s = Segment("drill_pipe", 5 * INCH, 4.276 * INCH, 0.3048)
    assert s.mass / 0.45359237 == pytest.approx(17.93, rel=3e-3)


def test_segments_in_series_add_compliances():
    a = Segment("drill_pipe", 0.127, 0.1086, 1500.0)
    whole = DrillString((a.replace(length=3000.0), Segment("drill_collar", 0.17, 0.07, 100.0)))
    halves = DrillString((a, a, Segment("drill_collar", 0.17, 0.07, 100.0)))
    assert halves.torsional_stiffness == pytest.approx(whole.torsional_stiffness, rel=1e-14)
    one = DrillString((a, Segment("drill_collar", 0.17, 0.07, 100.0)))
    collar = Segment("drill_collar", 0.17, 0.07, 100.0)
    assert 1 / one.torsional_stiffness == pytest.approx(
        1 / a.torsional_stiffness + 1 / collar.torsional_stiffness, rel=1e-14)


def test_lumping_counts_collars_and_bit_for_inertia_and_mass_only():
    pipe = Segment("drill_pipe", 0.127, 0.1086, 3000.0)
    hwdp = Segment("heavy_weight", 0.127, 0.0762, 140.0)
    dc = Segment("drill_collar", 0.17145, 0.0714375, 180.0)
    string = DrillString((pipe, hwdp, dc))
    bit = Bit(radius=0.10795, blades=6, wearflat_length=4e-4, contact_stress=60e6,
              friction_coefficient=0.6, gamma=0.77, mass=60.0, inertia=0.4)
    rig = Rig(string=string, bit=bit, rock=Rock(specific_energy=60e6, zeta=0.6))
    assert rig.inertia == pytest.approx(dc.inertia + 0.4, rel=1e-15)
    assert rig.mass == pytest.approx(dc.mass + 60.0, rel=1e-15)
    assert string.pipe_inertia == pytest.approx(pipe.inertia + hwdp.inertia, rel=1e-15)
    # buoyancy: a 1.2 g/cm^3 mud takes 1.2/7.85 of the collars' weight
    assert string.bha_buoyed_weight(1200.0) == pytest.approx(
        dc.mass * 9.80665 * (1 - 1200 / 7850), rel=1e-14)


@pytest.mark.parametrize("kw, fragment", [
    (dict(inner_diameter=0.2), "inner_diameter = 0.2 m must be smaller than outer_diameter"),
    (dict(length=-10.0), "length = -10.0 is out of range"),
    (dict(outer_diameter=0.0), "outer_diameter = 0.0 is out of range"),
    (dict(kind="pipe"), "kind = 'pipe' is not a segment kind"),
    (dict(shear_modulus=math.nan), "shear_modulus must be finite"),
])
def test_bad_segments_are_refused(kw, fragment):
    base = dict(kind="drill_pipe", outer_diameter=0.127, inner_diameter=0.1086, length=100.0)
    with pytest.raises(ValueError, match=fragment.replace("(", r"\(")):
        Segment(**{**base, **kw})


def test_a_string_needs_collars_and_must_fit_in_the_hole():
    with pytest.raises(ValueError, match="drill_collar"):
        DrillString((Segment("drill_pipe", 0.127, 0.1, 100.0),))
    string = DrillString((Segment("drill_collar", 0.25, 0.07, 100.0),))
    bit = Bit(radius=0.10795, blades=6, wearflat_length=4e-4, contact_stress=60e6,
              friction_coefficient=0.6, gamma=0.77)
    with pytest.raises(ValueError, match="does not fit in the hole"):
        Rig(string=string, bit=bit, rock=Rock(specific_energy=60e6, zeta=0.6))


def test_operating_range_is_checked():
    assert OperatingRange(rpm=(40, 200), wob_kn=(10, 60)).wob_kn == (10.0, 60.0)
    with pytest.raises(ValueError, match="lowest value must be below"):
        OperatingRange(rpm=(200, 40), wob_kn=(10, 60))
    with pytest.raises(ValueError, match=r"wob_kn\[0\]"):
        OperatingRange(rpm=(40, 200), wob_kn=(-1, 60))


def test_the_worked_rig_file_loads():
    rig = load_rig(WORKED)
    kinds = [s.kind for s in rig.string.segments]
    assert kinds == ["drill_pipe", "heavy_weight", "drill_collar"]
    assert rig.bit.radius == pytest.approx(8.5 * INCH / 2, rel=1e-15)
    assert rig.string.segments[0].inner_diameter == pytest.approx(4.276 * INCH, rel=1e-15)
    assert rig.operating.rpm == (40.0, 200.0)
    assert rig.operating.wob_kn == pytest.approx((10.0, 60.0), rel=1e-15)
    assert rig.source.startswith("Tubulars: API nominal sizes")


def _worked_text():
    return WORKED.read_text()


@pytest.mark.parametrize("old, new, fragment", [
    ('outer_diameter = "5 in"', 'outer_diameter = 5',
     "[[segment]] #1: outer_diameter = 5 has no unit"),
    ('outer_diameter = "5 in"', 'outer_diameter = "5 kN"', "is a unit of force"),
    ('inner_diameter = "4.276 in"', 'inner_diameter = "5.2 in"',
     "[[segment]] #1: inner_diameter = 0.13208 m must be smaller than outer_diameter"),
    ('length = "3300 m"', 'length = "-3300 m"',
     "[[segment]] #1: length = -3300.0 is out of range"),
    ('kind = "drill_pipe"', 'kind = "drillpipe"', "kind = 'drillpipe' is not a segment kind"),
    ('wearflat_length = "0.4 mm"', 'wearflat = "0.4 mm"',
     "[bit]: unknown key 'wearflat' (did you mean 'wearflat_length'?)"),
    ('contact_stress = "60 MPa"\n', '',
     "[bit]: missing key 'contact_stress' (a stress, e.g. \"1 Pa\")"),
    ('diameter = "8.5 in"', 'diameter = "8.5 in"\nradius = "4.25 in"',
     "[bit]: give exactly one of diameter and radius"),
    ('blades = 6', 'blades = "6"', "[bit]: blades = '6' must be a plain number"),
    ('blades = 6', 'blades = 6.5', "[bit]: blades must be an integer (integer >= 1), got 6.5"),
    ('zeta = 0.6', 'zeta = "0.6 MPa"', "[rock]: zeta = '0.6 MPa' must be a plain number"),
    ('specific_energy = "60 MPa"', 'specific_energy = "60 MN"', "not a unit of stress"),
    ('rpm = ["40 rpm", "200 rpm"]', 'rpm = ["200 rpm", "40 rpm"]', "lowest value must be below"),
    ('rpm = ["40 rpm", "200 rpm"]', 'rpm = "40 rpm"', "[operating]: rpm must be a pair"),
    ('[steel]', '[steal]', "unknown table 'steal' (did you mean [steel]?)"),
    ('diameter = "8.5 in"', 'diameter = "6 in"',
     "[bit] and [[segment]]: the string (outer diameter up to 0.17145 m) does not fit"),
    ('name = ', 'title = ', "[rig]: unknown key 'title'"),
    ('density = "7850 kg/m^3"', 'density = "7850 kg/m2"', "valid units: kg/m^3, g/cm^3"),
])
def test_rig_file_errors_name_the_table_and_the_key(old, new, fragment):
    text = _worked_text()
    assert old in text
    with pytest.raises(RigFileError) as info:
        loads_rig(text.replace(old, new, 1), origin="rig.toml")
    message = str(info.value)
    assert message.startswith("rig.toml: ")
    assert fragment in message, message


def test_missing_tables_files_and_bad_toml_are_refused(tmp_path):
    with pytest.raises(RigFileError, match=r"missing table \[rock\]"):
        loads_rig(_worked_text().replace('[rock]\nspecific_energy = "60 MPa"\nzeta = 0.6\n', ""),
                  origin="x")
    with pytest.raises(RigFileError, match="not valid TOML"):
        loads_rig("[bit\n")
    with pytest.raises(RigFileError, match="cannot read the rig file"):
        load_rig(tmp_path / "absent.toml")
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(b"name = '\xe9'")
    with pytest.raises(RigFileError, match="not a UTF-8 text file"):
        load_rig(bad)
    with pytest.raises(RigFileError, match="missing .*segment"):
        loads_rig(_worked_text().split("[[segment]]")[0] + _worked_text().split(
            'length = "180 m"\n')[1])


def test_rig_params_and_operating_point_are_inverse():
    rig = load_rig(WORKED)
    for rpm, wob in ((40.0, 10.0), (90.0, 25.0), (200.0, 60.0), (133.7, 31.0)):
        p = rig.params(rpm=rpm, wob_kn=wob)
        back = rig.operating_point(p)
        assert back == pytest.approx((rpm, wob), rel=1e-12)
    with pytest.raises(ValueError, match="wob_kn"):
        rig.params(rpm=90.0, wob_kn=-1.0)
    with pytest.raises(ValueError, match="rpm"):
        rig.params(rpm=0.0, wob_kn=25.0)


def test_bundled_rigs_load_by_name_from_any_folder(tmp_path, monkeypatch):
    from drillsim.field import bundled_rigs, is_bundled_name

    names = bundled_rigs()
    assert "pdc-8.5in-5in-dp" in names
    monkeypatch.chdir(tmp_path)
    for name in names:
        by_name = load_rig(name)
        assert load_rig(name + ".toml") == by_name == load_rig(bundled_rig_path(name))
    with pytest.raises(RigFileError, match="cannot read the rig file: .*; the rigs that come with drillsim: .*pdc-8.5in"):
        load_rig("no-such-rig")
    # a file of that name in the working directory comes first
    (tmp_path / "pdc-8.5in-5in-dp.toml").write_text(
        _worked_text().replace('blades = 6', 'blades = 4'))
    assert not is_bundled_name("pdc-8.5in-5in-dp.toml")
    assert load_rig("pdc-8.5in-5in-dp.toml").bit.blades == 4
    assert load_rig("pdc-8.5in-5in-dp").bit.blades == 6
    assert not is_bundled_name("sub/pdc-8.5in-5in-dp") and not is_bundled_name(3)


def test_cli_takes_a_bundled_rig_by_name(tmp_path, monkeypatch, capsys):
    from drillsim.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(["simulate", "--rig", "pdc-8.5in-5in-dp", "--rpm", "60", "--wob", "25",
                 "--t-end", "5"]) == 0
    assert "pdc-8.5in-5in-dp" not in capsys.readouterr().err


def test_cli_lists_the_bundled_rigs_for_a_misspelt_name(capsys):
    from drillsim.cli import main

    assert main(["simulate", "--rig", "well-b-pdc-8.5n", "--rpm", "100", "--wob", "50"]) == 2
    err = capsys.readouterr().err
    assert "does not exist" in err and "the rigs that come with drillsim" in err
    assert "well-b-pdc-8.5in" in err and err.count("\n") == 1
