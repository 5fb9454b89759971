"""The field figures a sweep cell records: means over the window and the extremes of phi'."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import Params
from drillsim.sweeps import FIELDS, map_dt, run_cell
from drillsim.sweeps.cell import _combine

NEW = ("mean_axial_speed", "mean_weight_on_bit", "mean_torque_on_bit", "mean_rotary_power",
       "mean_dphi", "min_dphi", "max_dphi")


def test_the_fields_are_declared():
    for name in NEW:
        dtype, fill, description = FIELDS[name]
        assert dtype == "f8" and math.isnan(fill) and description


def summary(t0, t1, **values):
    base = dict(std_dphi=0.0, mean_lambda_n_g=0.0, axial_stick_fraction=0.0,
                torsional_stick_fraction=0.0, mean_axial_speed=0.0, mean_weight_on_bit=0.0,
                mean_torque_on_bit=0.0, mean_rotary_power=0.0, min_dphi=0.0, max_dphi=0.0)
    return {**base, **values, "t_start": t0, "averaged_until": t1}


def test_combine_weights_means_by_duration_and_takes_extremes():
    a = summary(0.0, 1.0, mean_axial_speed=1.0, mean_torque_on_bit=3.0, min_dphi=-0.5,
                max_dphi=0.2)
    b = summary(1.0, 4.0, mean_axial_speed=2.0, mean_torque_on_bit=1.0, min_dphi=-0.1,
                max_dphi=0.7)
    out = _combine([a, b], [(0.0, 0.3), (0.3, -0.9)])
    assert out["mean_axial_speed"] == pytest.approx((1.0 * 1 + 2.0 * 3) / 4)
    assert out["mean_torque_on_bit"] == pytest.approx((3.0 * 1 + 1.0 * 3) / 4)
    assert (out["min_dphi"], out["max_dphi"]) == (-0.5, 0.7)
    assert out["mean_dphi"] == pytest.approx(-0.9 / 4)        # the angle gained / the duration
    # a segment of no duration (a run that stopped at once) counts for nothing
    empty = summary(4.0, 4.0, mean_axial_speed=99.0, min_dphi=-99.0, max_dphi=99.0)
    assert _combine([a, b, empty], [(0.0, 0.3), (0.3, -0.9), (-0.9, -0.9)]) == out
    nothing = _combine([empty], [(0.0, 0.0)])
    assert all(math.isnan(v) for v in nothing.values()) and set(NEW) <= set(nothing)


def test_window_figures_match_one_run_over_the_window():
    # the cell cuts the window into halves (one cut step at the junction): its figures are
    # those of one run continued over the whole window, to the cut's perturbation
    p = Params.preset("fig11")
    rec = run_cell(p, map_dt(p), 60, 10)
    r = drillsim.simulate(p, dt=map_dt(p), revolutions=10, record_every=0)
    w = r.continue_to(revolutions=50, record_every=0)
    s = w.summary()
    for name in ("mean_axial_speed", "mean_weight_on_bit", "mean_torque_on_bit",
                 "mean_rotary_power"):
        assert rec[name] == pytest.approx(s[name], rel=1e-6), name
    T = w.t_final - w.t_start
    assert rec["mean_dphi"] == pytest.approx((w.phi[-1] - w.phi[0]) / T, abs=1e-6)
    assert rec["min_dphi"] == pytest.approx(s["min_dphi"], abs=1e-6)
    assert rec["max_dphi"] == pytest.approx(s["max_dphi"], abs=1e-6)
    assert rec["min_dphi"] == -p.omega0        # fig11 sticks: the bit stops exactly


def test_window_figures_against_a_recorded_run():
    # a recorded run over the same window: trapezoidal means of its samples, sampled extremes
    p = Params(n=6, psi=50.0, beta=1.3, lam=3.0, W0=5.0, omega0=5.0)   # Figure 14(b)
    dt = map_dt(p)
    rec = run_cell(p, dt, 40, 10)
    r = drillsim.simulate(p, dt=dt, revolutions=10, record_every=0)
    w = r.continue_to(revolutions=30, record_every=1)
    T = w.t[-1] - w.t[0]

    def mean(x):
        return float(np.sum(0.5 * (x[1:] + x[:-1]) * np.diff(w.t)) / T)

    speed = p.omega0 + w.dphi
    assert rec["mean_weight_on_bit"] == pytest.approx(mean(w.wob), rel=1e-3)
    assert rec["mean_torque_on_bit"] == pytest.approx(mean(w.torque), rel=1e-3)
    assert rec["mean_rotary_power"] == pytest.approx(mean(w.torque * speed), rel=1e-3)
    # the kernel takes the extremes at every step's end and at every event too (the samples
    # only at the steps): at least as far out, by less than the change over one step
    jump = np.abs(np.diff(w.dphi)).max()
    assert w.dphi.max() <= rec["max_dphi"] <= w.dphi.max() + jump
    assert w.dphi.min() - jump <= rec["min_dphi"] <= w.dphi.min()


def test_bouncing_and_not_drilling_cells():
    p = Params(n=6, psi=63.1, beta=0.276, lam=1.0, W0=8.0, omega0=4.0)    # W0 / lam = 8
    rec = run_cell(p, map_dt(p), 300, 50)
    assert rec["t_bounce"] > 0
    # the figures of a bounced cell are over the whole run [0, t_bounce], as its averages
    r = drillsim.simulate(p, dt=map_dt(p), revolutions=50, record_every=0)
    assert r.bounced
    assert rec["mean_axial_speed"] == pytest.approx(r.summary()["mean_axial_speed"], rel=1e-12)
    assert rec["mean_dphi"] == pytest.approx(r.phi[-1] / r.t_final, rel=1e-12)
    rec = run_cell(p.replace(W0=0.5), map_dt(p), 300, 50)
    assert all(math.isnan(rec[name]) for name in NEW)
