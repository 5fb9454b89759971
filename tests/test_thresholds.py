"""User events as data: thresholds on recorded quantities (:class:`drillsim.Threshold`).

Each threshold is located like a built-in switch (on the RK4 sub-step, to ``dt**5`` in
time), changes nothing of the trajectory, and is checked here against the recorded
samples of an independent run: the crossings are where the sampled quantity changes
side, and the located value is the level.
"""

import numpy as np
import pytest

import drillsim
from drillsim import Threshold
from drillsim.events import THRESHOLD_QUANTITIES
from drillsim.kernel import layout as L

P = drillsim.Params.preset("fig11")
DT = 4e-3


def sampled_crossings(t, q, level, direction):
    """The intervals (t_k, t_k+1) of the recorded grid inside which q crosses the level."""
    below = q < level
    change = np.flatnonzero(below[:-1] != below[1:])
    if direction == "rising":
        change = change[below[change]]
    elif direction == "falling":
        change = change[~below[change]]
    return t[change], t[change + 1]


def test_quantity_rows_are_the_kernels():
    rows = {"t": L.R_T, "u": L.R_U, "du": L.R_DU, "phi": L.R_PHI, "dphi": L.R_DPHI,
            "bit_speed": L.R_DPHI, "g": L.R_G, "delta": L.R_DELTA, "wob": L.R_WOB,
            "torque": L.R_TORQUE}
    assert THRESHOLD_QUANTITIES == rows


def test_thresholds_change_nothing_of_the_trajectory():
    plain = drillsim.simulate(P, 40.0, dt=DT)
    watched = drillsim.simulate(P, 40.0, dt=DT, record_events=[
        Threshold("wob", P.W0), Threshold("torque", P.T0, "rising"), Threshold("t", 17.0)])
    np.testing.assert_array_equal(plain.dphi, watched.dphi)
    np.testing.assert_array_equal(plain.t, watched.t)
    assert plain.summary()["std_dphi"] == watched.summary()["std_dphi"]
    built_in = [e for e in watched.events if isinstance(e.kind, drillsim.EventKind)]
    assert built_in == plain.events


@pytest.mark.parametrize("quantity,level,direction", [
    ("wob", 3.8, "rising"), ("wob", 3.8, "falling"), ("torque", 1.7, "either"),
    ("delta", 1.2, "falling"), ("bit_speed", 2.0, "either"), ("g", 0.3, "rising")])
def test_crossings_match_the_recorded_samples(quantity, level, direction):
    threshold = Threshold(quantity, level, direction)
    r = drillsim.simulate(P, 60.0, dt=DT, record_events=threshold)
    q = r.dphi + P.omega0 if quantity == "bit_speed" else getattr(r, quantity)
    lo, hi = sampled_crossings(r.t, q, level, direction)
    located = r.events_of(threshold)
    # every sampled change of side holds exactly one located crossing of that direction
    # (a quantity may cross and come back inside one step: then more are located)
    assert located.size >= lo.size > 0
    inside = [np.count_nonzero((located > a) & (located <= b)) for a, b in zip(lo, hi)]
    assert min(inside) >= 1
    assert r.stats.counts[threshold.name] == located.size


@pytest.mark.parametrize("quantity,level,direction", [
    ("wob", 4.0, "rising"), ("torque", 1.9, "rising"), ("bit_speed", 3.9, "falling"),
    ("t", 12.345, "rising")])
def test_a_terminal_threshold_stops_the_run_on_its_level(quantity, level, direction):
    r = drillsim.simulate(P, 60.0, dt=DT, stop_on=Threshold(quantity, level, direction))
    assert r.status == "stopped"
    last = r.dphi[-1] + P.omega0 if quantity == "bit_speed" else getattr(r, quantity)[-1]
    # located to dt**5 in time: the level to the quantity's rate times that
    assert last == pytest.approx(level, abs=1e-9)
    assert r.events[-1].kind == Threshold(quantity, level, direction, terminal=True)
    # and continuing from there reaches the next crossing of the same direction
    more = r.continue_to(120.0)
    assert more.events_of(r.events[-1].kind.name).size <= 1


def test_a_threshold_inside_a_torsional_stick_is_solved_exactly():
    """In a torsional stick u and phi fall linearly: a level on phi is found exactly."""
    r = drillsim.simulate(P, 100.0, dt=DT)
    sticks = r.events_of("torsional_stick")
    slips = r.events_of("torsional_slip")
    assert sticks.size and slips.size
    t0 = sticks[0]
    t1 = slips[slips > t0][0]
    # phi at the entry, falling at omega0: choose a level reached halfway through
    phi_entry = np.interp(t0, r.t, r.phi)
    level = phi_entry - P.omega0 * 0.5 * (t1 - t0)
    watched = drillsim.simulate(P, 100.0, dt=DT,
                                record_events=Threshold("phi", level, "falling"))
    hits = watched.events_of(Threshold("phi", level, "falling"))
    inside = hits[(hits > t0) & (hits < t1)]
    assert inside.size == 1
    assert inside[0] == pytest.approx(t0 + 0.5 * (t1 - t0), abs=1e-6)


def test_threshold_arguments_are_validated():
    with pytest.raises(ValueError, match="quantity"):
        Threshold("rop", 1.0)
    with pytest.raises(ValueError, match="level"):
        Threshold("wob", float("nan"))
    with pytest.raises(ValueError, match="direction"):
        Threshold("wob", 1.0, "up")
    with pytest.raises(ValueError, match="record_events"):
        drillsim.simulate(P, 1.0, dt=DT, record_events="axial_stick")
    with pytest.raises(ValueError, match="named"):
        drillsim.simulate(P, 1.0, dt=DT, record_events=[Threshold("wob", 1.0, name="a"),
                                                        Threshold("wob", 2.0, name="a")])
    with pytest.raises(ValueError, match="reduced model"):
        drillsim.torsional.simulate(P, 5.0, stop_on=Threshold("u", 0.0))


def test_thresholds_under_a_tolerance_and_in_the_reduced_model():
    r = drillsim.simulate(P, 30.0, stop_on=Threshold("wob", 4.0, "rising"))    # tol = 1e-4
    assert r.status == "stopped" and r.wob[-1] == pytest.approx(4.0, abs=1e-9)
    reduced = drillsim.torsional.simulate(P, 60.0, stop_on=Threshold("bit_speed", 1.0,
                                                                     "falling"))
    assert reduced.status == "stopped"
    assert reduced.dphi[-1] + P.omega0 == pytest.approx(1.0, abs=1e-9)
