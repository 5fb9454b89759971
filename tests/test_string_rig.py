"""A rig file's [string] table: read, checked, and absent as before."""

import pytest

from drillsim import field
from drillsim import string as S

TEXT = field.bundled_rig_path("well-b-pdc-8.5in").read_text()


def _rig(table):
    return field.loads_rig(TEXT + "\n[string]\n" + table + "\n", origin="well.toml")


def test_no_table_is_todays_lumped_string():
    assert field.load_rig("well-b-pdc-8.5in").string_model is None


def test_the_table_is_read():
    rig = _rig('elements = 16\ninternal_damping = 0.005\nmud_damping = 0.03\n'
               'mass = "consistent"')
    assert rig.string_model == S.StringModel(16, 0.01, 3, 0.005, 0.03, "consistent")
    assert rig.string_model.element_count(rig) == 16


def test_auto_chooses_the_smallest_n_for_its_accuracy():
    rig = _rig('elements = "auto"\naccuracy = 0.001\nmodes = 1')
    assert rig.string_model.element_count(rig) == 9
    assert _rig("").string_model.element_count(rig) == 15    # the default: 1 % on 3 modes
    assert _rig('modes = 1').string_model.element_count(rig) == 3


def test_auto_for_several_modes_and_for_the_axial_motion():
    rig = _rig('elements = "auto"\nmodes = 3')
    assert rig.string_model.element_count(rig) == 15
    assert rig.string_model.element_count(rig, "axial") == 18
    assert _rig('elements = "auto"\nmodes = 1').string_model.element_count(rig, "axial") == 6


def test_the_rigs_top_drive_is_the_top_of_its_line():
    rig = field.load_rig("well-b-pdc-8.5in")
    assert S.rig_top(rig) == S.Top.drive(2900.0, 38e3, 100e3)
    assert S.rig_top(rig.replace(top_drive=None)).is_clamped
    soft = rig.replace(top_drive=field.RigTopDrive("soft_torque", 2900.0))
    tuned = rig.top_drive.tuned(rig)
    assert S.rig_top(soft) == S.Top.drive(2900.0, tuned.kp, tuned.ki)


def test_the_damping_ratios_are_those_of_the_first_torsional_mode():
    rig = _rig("internal_damping = 0.005\nmud_damping = 0.03")
    damping = rig.string_model.damping(rig)
    modes = S.continuum_modes(S.torsional_line(rig, damping=damping), 2)
    assert modes.damping_ratio[0] == pytest.approx(0.035, rel=1e-12)
    w = modes.rad_per_s
    assert modes.damping_ratio[1] == pytest.approx(0.005 * w[1] / w[0] + 0.03 * w[0] / w[1])


@pytest.mark.parametrize("table, message", [
    ("elements = 0", "[string]: elements = 0 is out of range; valid range: an integer "
                     "1 <= elements <= 2000"),
    ('elements = "many"', "[string]: elements = 'many' must be a whole number"),
    ("elements = 2.5", "[string]: elements = 2.5 must be a whole number"),
    ("elements = true", "[string]: elements = True must be a whole number"),
    ("elements = 4\naccuracy = 0.01", "[string]: 'accuracy' goes with elements = \"auto\""),
    ("elements = 4\nmodes = 2", "[string]: 'modes' goes with elements = \"auto\""),
    ("modes = 11", "[string]: modes = 11 is out of range; valid range: integer 1 <= modes <= 10"),
    ("accuracy = 1.0", "[string]: accuracy = 1.0 is out of range"),
    ("mud_damping = 0.9", "[string]: mud_damping = 0.9 is out of range; valid range: "
                          "0 <= mud_damping <= 0.5 (a damping ratio)"),
    ('internal_damping = "1 %"', "[string]: internal_damping = '1 %' must be a plain number"),
    ('mass = "heavy"', "[string]: mass = 'heavy' is not valid; valid values: 'lumped'"),
    ("muddamping = 0.1", "[string]: unknown key 'muddamping' (did you mean 'mud_damping'?)"),
])
def test_errors_name_the_file_the_table_and_the_key(table, message):
    with pytest.raises(field.RigFileError) as err:
        _rig(table)
    assert str(err.value).startswith("well.toml: ")
    assert message in str(err.value)


def test_a_rig_refuses_a_string_model_of_another_type():
    rig = field.load_rig("well-b-pdc-8.5in")
    with pytest.raises(ValueError, match="string_model"):
        rig.replace(string_model={"elements": 4})
