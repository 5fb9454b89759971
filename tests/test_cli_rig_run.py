"""``drillsim simulate --rig``: the JSON string block of the string the run integrates, the
readings at the top of the string in field units, and a point far outside the rig's
[operating] range warned of and run (``drillsim.field.simulate`` too)."""

import json
import math
import re
import warnings

import numpy as np
import pytest

import drillsim
from drillsim import field
from drillsim.cli import main
from drillsim.field.operating import FAR_FACTOR, OperatingRangeWarning, far_outside
from drillsim.string.system import StringSystem

WELL_B = "well-b-pdc-8.5in"
POINT = ("--rpm", "60", "--wob", "50", "--duration", "3s", "--dt", "0.005")


@pytest.fixture(scope="module")
def resolved_file(tmp_path_factory):
    """Well B with a [string] table: its [top_drive] turns the resolved string."""
    text = field.bundled_rig_path(WELL_B).read_text()
    path = tmp_path_factory.mktemp("rig") / "well-b-string.toml"
    path.write_text(text + "\n[string]\nelements = 6\ninternal_damping = 0.01\n")
    return path


def _simulate(capsys, *args):
    code = main(["simulate", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def _library(rig, **kwargs):
    return field.simulate(rig, "3 s", rpm=60, wob=50, dt=0.005, **kwargs)


# -- the JSON string block --------------------------------------------------------------------

def test_the_string_block_describes_the_driven_string_under_the_rigs_top_drive(resolved_file,
                                                                                capsys):
    rig = field.load_rig(resolved_file)
    code, out, err = _simulate(capsys, "--rig", str(resolved_file), *POINT, "--rig-top-drive",
                               "--json")
    assert code == 0, err
    block = json.loads(out)["string"]
    run = _library(rig, top_drive=rig.top_drive)
    driven = run.string                        # what the run integrated
    assert run.model == drillsim.Model.DRIVEN_STRING
    assert block["top"] == "top_drive"
    assert block["kernel_values"] == list(driven.kernel_values())
    assert block["step_limit"] == driven.step_limit()
    model = rig.top_drive.model(rig)
    assert block["top_drive"] == {"inertia": model.inertia, "kp": model.kp, "ki": model.ki,
                                  "kt": model.kt}
    roots = np.array([complex(*r) for r in block["roots"]])
    assert np.allclose(np.sort_complex(roots), np.sort_complex(driven.eigenvalues()),
                       rtol=0, atol=1e-12)
    assert np.all(np.diff(np.abs(roots)) >= 0)
    first = min((r for r in roots if r.imag > 0), key=lambda r: r.imag)
    assert block["first_frequency"] == first.imag > 0
    assert block["first_damping_ratio"] == pytest.approx(-first.real / abs(first), rel=1e-12)
    assert block["elements"] == 6 and block["modes"] == driven.modes
    # the stiff top's block is the held string's, and says so
    code, out, err = _simulate(capsys, "--rig", str(resolved_file), *POINT, "--json")
    assert code == 0, err
    held = json.loads(out)["string"]
    assert held["top"] == "stiff"
    assert held["kernel_values"] == list(StringSystem.of_rig(rig).kernel_values())
    assert held["kernel_values"] != block["kernel_values"]
    assert held["first_frequency"] == StringSystem.of_rig(rig).frequencies()[0]


# -- the readings at the top in field units ---------------------------------------------------

_LINE = re.compile(r"^  (?P<text>[a-z ()]+?)\s+(?P<value>-?[0-9.e+-]+) (?P<unit>.+)$")


def _lines(out):
    return {m["text"]: (float(m["value"]), m["unit"])
            for m in map(_LINE.match, out.splitlines()) if m}


def test_the_driven_strings_readings_are_printed_in_field_units(resolved_file, capsys):
    rig = field.load_rig(resolved_file)
    code, out, err = _simulate(capsys, "--rig", str(resolved_file), *POINT, "--rig-top-drive")
    assert code == 0, err
    lines = _lines(out)
    run = _library(rig, top_drive=rig.top_drive)
    s = run.summary()
    C, I = rig.stiffness, rig.inertia            # N m/rad and kg m^2: torque C, time sqrt(I/C)
    per_second = math.sqrt(C / I)
    assert lines["surface torque (largest)"] == (pytest.approx(s["max_surface_torque"] * C / 1e3,
                                                               rel=1e-3), "kN m")
    assert lines["surface torque (least)"][0] == pytest.approx(s["min_surface_torque"] * C / 1e3,
                                                               rel=1e-3)
    rpm = 60.0 / (2.0 * math.pi) * per_second
    assert lines["top drive speed (largest)"] == (pytest.approx(run.top_speed.max() * rpm,
                                                                rel=1e-3), "rpm")
    assert lines["top drive speed (least)"][0] == pytest.approx(run.top_speed.min() * rpm,
                                                                rel=1e-3)
    assert lines["motor power (mean)"] == (pytest.approx(s["mean_motor_power"] * C * per_second
                                                         / 1e3, rel=1e-3), "kW")
    # the surface torque of a drilling string is near the torque on bit, in the same units
    assert lines["surface torque (least)"][0] < lines["torque on bit (mean)"][0] \
        < lines["surface torque (largest)"][0]
    assert "(the paper's units)" not in out
    code, out, err = _simulate(capsys, "--rig", str(resolved_file), *POINT, "--rig-top-drive",
                               "--units", "imperial")
    assert code == 0, err
    torque, unit = _lines(out)["surface torque (largest)"]
    assert unit == "ft lbf" and torque == pytest.approx(
        s["max_surface_torque"] * C / 1.3558179483314004, rel=1e-3)
    assert _lines(out)["motor power (mean)"][1] == "hp"


def test_the_readings_join_the_json_field_block_of_each_top(resolved_file, capsys):
    code, out, err = _simulate(capsys, "--rig", WELL_B, *POINT, "--rig-top-drive", "--json")
    assert code == 0, err
    lumped = json.loads(out)["field"]              # the lumped string's top drive
    assert lumped["max_surface_torque_kn_m"] > lumped["min_surface_torque_kn_m"] > 0
    assert lumped["mean_motor_power_kw"] > 0 and lumped["min_top_speed_rpm"] > 0
    code, out, err = _simulate(capsys, "--rig", str(resolved_file), *POINT, "--json",
                               "--units", "imperial")
    assert code == 0, err
    document = json.loads(out)
    stiff = document["field"]                      # the resolved string, its top stiff
    assert stiff["max_surface_torque_kn_m"] > 0 and stiff["min_top_speed_rpm"] is None
    assert document["field_imperial"]["max_surface_torque_kn_m"]["unit"] == "ft lbf"
    assert "min_top_speed_rpm" not in document["field_imperial"]
    code, out, _ = _simulate(capsys, "--rig", WELL_B, *POINT, "--json")
    assert "max_surface_torque_kn_m" not in json.loads(out)["field"]   # the paper's top


def test_top_readings_are_none_without_a_top_to_read():
    rig = field.load_rig(WELL_B)
    assert field.TopReadings.of(_library(rig)) is None           # the paper's stiff drive
    with pytest.raises(ValueError, match="no physical scales"):
        field.TopReadings.of(drillsim.simulate(drillsim.Params.preset("fig11"), 2.0,
                                               top_drive=drillsim.TopDrive.pi(5, 10, 10)))


# -- a point far outside the [operating] range --------------------------------------------------

def test_far_outside_is_beyond_the_ends_by_more_than_the_factor():
    rig = field.load_rig(WELL_B)                   # [operating]: 40 to 240 RPM, 20 to 120 kN
    assert FAR_FACTOR == 2.0
    for rpm, wob in ((60, 50), (20, 10), (480, 240), (30, 130)):
        assert far_outside(rig, rpm=rpm, wob_kn=wob) == ()
    (message,) = far_outside(rig, rpm=60, wob_kn=241)
    assert "wob 241 kN" in message and "range 20 to 120 kN" in message
    assert "above 240 kN" in message and "factor 2" in message
    assert [m.split()[0] for m in far_outside(rig, rpm=19, wob_kn=9.9)] == ["rpm", "wob"]
    assert far_outside(rig.replace(operating=None), rpm=1000, wob_kn=1000) == ()


def test_field_simulate_warns_of_a_far_point_and_runs_it():
    rig = field.load_rig(WELL_B)
    with pytest.warns(OperatingRangeWarning, match=r"wob 300 kN is far outside .* 20 to 120 kN"):
        run = field.simulate(rig, "1 s", rpm=60, wob="300 kN")
    assert run.t_final > 0
    with pytest.warns(OperatingRangeWarning, match=r"rpm 600 RPM .* 40 to 240 RPM") as caught:
        field.simulate(rig, "1 s", rpm="600 rpm", wob=50)
    assert len(caught) == 1 and caught[0].filename == __file__     # the caller's line
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        field.simulate(rig, "1 s", rpm=250, wob=130)                 # outside, not far


def test_drillsim_simulate_prints_the_warning_once_and_runs(capsys):
    code, out, err = _simulate(capsys, "--rig", WELL_B, "--rpm", "60", "--wob", "300",
                               "--duration", "1s", "--json")
    assert json.loads(out)["rig"]["wob_kn"] == 300.0 and code in (0, 1)   # run (it may bounce)
    (line,) = err.splitlines()
    assert line.startswith("drillsim: warning: --wob 300 kN is far outside the rig's "
                           "[operating] range 20 to 120 kN")
    code, out, err = _simulate(capsys, "--rig", WELL_B, "--rpm", "60", "--wob", "130",
                               "--duration", "1s")
    assert code == 0 and err == ""
