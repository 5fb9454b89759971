"""The system of a run and how it ended are enums (drillsim.Model, drillsim.Status).

Each compares equal to, hashes as and shows as its string, so that code and files that
hold the strings keep working; and the source itself tests models and statuses by enum
member, never by a string or a bare mode number (issue "One home for each concept").
"""

import pathlib
import re

import pytest

import drillsim
from drillsim import Mode, Model, Params, Status

SRC = pathlib.Path(drillsim.__file__).parent
TESTS = pathlib.Path(__file__).parent
P = Params.preset("fig11")


def test_members_are_their_strings():
    assert Model.FULL == "full" and Status.BOUNCED == "bounced"
    assert {"full": 1}[Model.FULL] == 1 and {Status.STOPPED: 1}["stopped"] == 1
    assert repr(Status.FINISHED) == "'finished'" and str(Model.REDUCED) == "reduced"
    assert Model("delay") is Model.DELAY
    assert Model.FULL.has_axial and Model.FULL.has_torsion
    assert not Model.REDUCED.has_axial and not Model.ROTATION.has_torsion


def test_results_carry_the_enums():
    r = drillsim.simulate(P, 5.0, dt=4e-3)
    assert r.model is Model.FULL and r.status is Status.FINISHED
    reduced = drillsim.torsional.simulate(P, 5.0)
    assert reduced.model is Model.REDUCED
    stopped = drillsim.simulate(P, 50.0, dt=4e-3, stop_on="axial_stick")
    assert stopped.status is Status.STOPPED
    bounced = drillsim.simulate(P.replace(W0=1.0 * P.lam + 0.2, omega0=8.0), 200.0, dt=2e-3)
    assert bounced.status in (Status.BOUNCED, Status.FINISHED)
    not_drilling = drillsim.simulate(P.replace(W0=0.5 * P.lam), 5.0, dt=4e-3)
    assert not_drilling.status is Status.NOT_DRILLING
    continued = r.continue_to(8.0)
    assert continued.model is Model.FULL


MODEL_STRING = re.compile(r"\bmodel\s*(==|!=)\s*[\"'](full|reduced|rotation|delay)[\"']")
STATUS_STRING = re.compile(r"\bstatus\s*(==|!=)\s*[\"'](finished|bounced|stopped|failed|"
                           r"interrupted|not_drilling)[\"']")
MODE_NUMBER = re.compile(r"\bmode\s*(==|!=)\s*[0-3]\b")


@pytest.mark.parametrize("root,patterns", [
    (SRC, (MODEL_STRING, STATUS_STRING, MODE_NUMBER)),
    # the tests may check that a status equals its string (files hold the strings)
    (TESTS, (MODEL_STRING, MODE_NUMBER))], ids=["src", "tests"])
def test_no_string_tests_of_models_or_statuses_and_no_bare_mode_numbers(root, patterns):
    found = []
    for path in sorted(root.rglob("*.py")):
        if path.name == "test_model_status.py":
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#", 1)[0]
            if "``" in code:
                continue          # a docstring's example of the string itself
            if any(p.search(code) for p in patterns):
                found.append(f"{path.name}:{number}: {line.strip()}")
    assert found == []


def test_mode_values_are_the_recorded_codes():
    r = drillsim.simulate(P, 60.0, dt=4e-3)
    assert set(r.mode.tolist()) <= {int(m) for m in Mode}
    assert Mode.AXIAL_STICK in set(r.mode.tolist())
