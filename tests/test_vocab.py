"""One vocabulary: the regimes (drillsim.regimes), the cycle measures (drillsim.cycles),
the version (drillsim._version)."""

import json
import math
import pathlib
import types

import numpy as np
import pytest

import drillsim
from drillsim import antiresonance, cycles
from drillsim._version import __version__
from drillsim.advise.regimes import DRILLING_REGIMES, FIELD_REGIMES
from drillsim.orbits.measure import REGIMES as ORBIT_REGIMES
from drillsim.regimes import LEGACY_LABELS, Regime
from drillsim.sweeps.classify import (AXIAL_REGIMES, TORSIONAL_REGIMES, classify_axial,
                                     classify_torsional)

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_every_analysis_names_its_regimes_from_the_one_vocabulary():
    for labels in (AXIAL_REGIMES, TORSIONAL_REGIMES, ORBIT_REGIMES, FIELD_REGIMES,
                   DRILLING_REGIMES, antiresonance.REGIMES):
        assert all(type(r) is Regime for r in labels), labels
    # one meaning, one word: the stopped bit is stick_slip everywhere
    for labels in (TORSIONAL_REGIMES, ORBIT_REGIMES, FIELD_REGIMES, antiresonance.REGIMES):
        assert Regime.STICK_SLIP in labels
    assert "torsional stick-slip" not in antiresonance.REGIMES


def test_a_regime_is_its_string():
    r = Regime.STICK_SLIP
    assert r == "stick_slip" and str(r) == "stick_slip" and f"{r}" == "stick_slip"
    assert {"stick_slip": 1}[r] == 1 and hash(r) == hash("stick_slip")
    assert json.dumps([r]) == '["stick_slip"]'
    assert np.asarray([r, Regime.NONE]).tolist() == ["stick_slip", "none"]
    # the classifiers return members, the arrays and stores keep the strings
    axial = classify_axial(drilling=True, status="finished", window_events=[(1.0, "slip_up")])
    assert axial is Regime.LIMIT_CYCLE
    assert classify_torsional(axial=axial, torsional_stick_fraction=0.2) is Regime.STICK_SLIP


def test_parse_reads_values_and_the_old_antiresonance_labels():
    assert Regime.parse("antiresonance") is Regime.ANTIRESONANCE
    for old, new in LEGACY_LABELS.items():
        assert Regime.parse(old) is Regime(new)
    assert Regime.parse("torsional stick-slip") is Regime.STICK_SLIP
    with pytest.raises(ValueError, match="unknown regime 'wobbly'; valid: not_drilling, "):
        Regime.parse("wobbly")


def test_scan_summary_with_the_current_labels():
    scan = {"omega0": np.array([0.6, 0.9, 1.0, 1.3]),
            "default_regime": [Regime.STICK_SLIP, Regime.STICK_SLIP, Regime.ANTIRESONANCE,
                               Regime.OSCILLATION],
            "equilibrium_regime": ["stick_slip", "antiresonance", "antiresonance",
                                   "oscillation"]}
    s = antiresonance.scan_summary(scan)
    assert s["window"] == (0.9, 1.0)
    assert list(s["below"]) == [0.6] and list(s["coexisting"]) == [0.9]
    assert list(s["default"]["stick_slip"]) == [0.6, 0.9]
    assert list(s["equilibrium"][Regime.OSCILLATION]) == [1.3]


def _run(events, t=(), dphi=()):
    return types.SimpleNamespace(events=events, t=np.asarray(t, float),
                                 dphi=np.asarray(dphi, float))


def test_event_times_and_spacing():
    r = _run([(1.0, "torsional_stick"), (1.5, "torsional_slip"), (3.0, "torsional_stick"),
              (3.2, "axial_stick"), (6.0, "torsional_stick")])
    assert cycles.event_times(r, "torsional_stick").tolist() == [1.0, 3.0, 6.0]
    assert cycles.event_times(r, "torsional_stick", t_from=2.0).tolist() == [3.0, 6.0]
    assert cycles.spacing([1.0, 3.0, 6.0]) == 2.5                 # median of 2 and 3
    assert cycles.spacing([1.0, 3.0, 7.0], "mean") == 3.0
    assert math.isnan(cycles.spacing([1.0]))
    assert math.isnan(cycles.spacing([1.0, 2.0], least=3))
    with pytest.raises(ValueError, match="statistic = 'max' is not valid"):
        cycles.spacing([1.0, 2.0], "max")
    periods = cycles.stick_slip_periods(r, 0.0)
    assert periods["torsional_period"] == 2.5 and periods["torsional_sticks"] == 3
    assert math.isnan(periods["axial_period"]) and periods["axial_sticks"] == 1


def test_loop_period_of_a_sampled_cosine():
    t = np.linspace(0.0, 40.0, 4001)
    assert cycles.loop_period(_run([], t, np.sin(2.0 * t))) == pytest.approx(math.pi, abs=0.01)
    assert math.isnan(cycles.loop_period(_run([], t[:300], np.sin(2.0 * t[:300]))))


def test_the_cycles_of_a_run_are_the_same_for_every_analysis():
    run = drillsim.simulate(drillsim.Params.preset("fig11"), 150.0, dt=0.01, record_every=0)
    onsets = cycles.event_times(run, "torsional_stick", 75.0)
    assert onsets.size > 3
    assert cycles.stick_slip_periods(run, 75.0)["torsional_period"] == \
        float(np.median(np.diff(onsets)))
    assert np.array_equal(cycles.event_times(run, "torsional_stick"),
                          run.events_of("torsional_stick"))


def test_the_version_has_one_home():
    text = (ROOT / "pyproject.toml").read_text()
    assert f'version = "{__version__}"' in text
    assert drillsim.__version__ is __version__
