"""The top drive and its controller (docs/control.md): the model, its limits and its evidence."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import EventKind, Model, Mode, TopDrive
from drillsim.control import (controlled_linearisation, controlled_roots,
                              closed_loop_characteristic, linear_string_damping,
                              linear_string_polynomial, soft_torque_damping)
from drillsim.orbits import characteristic_roots

FIG11 = drillsim.Params.preset("fig11")
ABOVE = FIG11.replace(omega0=10.0)      # above omega_s: the axial roots are stable


def _energy(r, top):
    """``1/2 Theta'^2 + 1/2 j Omega_top^2 + 1/2 T_s^2`` at the samples."""
    return 0.5 * ((r.params.omega0 + r.dphi) ** 2 + top.inertia * r.top_speed ** 2
                  + r.surface_torque ** 2)


# -- the model ---------------------------------------------------------------------------
def test_the_stiff_drive_is_the_papers_model_bit_for_bit():
    dt = drillsim.default_dt(FIG11)
    plain = drillsim.simulate(FIG11, 30.0, dt=dt)
    stiff = drillsim.simulate(FIG11, 30.0, dt=dt, top_drive=TopDrive.stiff())
    assert stiff.model == Model.FULL and stiff.top_speed is None
    assert np.array_equal(plain.dphi, stiff.dphi) and np.array_equal(plain.u, stiff.u)
    assert plain.summary()["std_dphi"] == stiff.summary()["std_dphi"]


def test_a_pi_drive_with_growing_gain_converges_to_the_stiff_drive_at_order_one():
    dt, t_end = 4e-4, 15.0
    stiff = drillsim.simulate(FIG11, t_end, dt=dt, record_every=0)
    errors = []
    gains = (100.0, 200.0, 400.0, 800.0)
    for kp in gains:
        r = drillsim.simulate(FIG11, t_end, dt=dt, record_every=0,
                              top_drive=TopDrive.pi(1.0, kp, 0.0))
        errors.append(max(abs(a - b) for a, b in zip(r.final_state, stiff.final_state)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # the top's angle lags by O(1/kp): first order in 1 / kp
    assert np.all(np.abs(orders - 1.0) < 0.15), (errors, orders)


def test_the_run_records_the_top_drive_and_keeps_the_bits_invariants():
    # a motor at its limit cannot hold the speed of a bit that starts nearly stopped
    top = TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4)
    r = drillsim.simulate(FIG11, 60.0, dt=drillsim.default_dt(FIG11), dphi0=-0.9 * FIG11.omega0,
                          top_drive=top)
    assert r.model == Model.TOP_DRIVE and r.status == "finished"
    assert r.top_speed.shape == r.t.shape
    # the motor's torque is the controller's law of the recorded speed and integral
    error = FIG11.omega0 - r.top_speed
    law = np.clip(FIG11.T0 + top.kp * error + top.ki * r.controller_integral, -2.4, 2.4)
    assert np.allclose(r.motor_torque, law, rtol=0, atol=1e-12)
    stuck = r.mode == int(Mode.TORSIONAL_STICK)
    assert stuck.any(), "this case has stick-slip (no test of the integrated stick otherwise)"
    assert np.all(FIG11.omega0 + r.dphi[stuck] == 0.0)         # Theta' = 0 in a stick
    assert np.all(r.du[stuck] == -FIG11.v0)                    # X' = 0 in a stick
    assert np.all(FIG11.omega0 + r.dphi >= 0.0)                # no backward rotation
    assert np.all(r.top_speed[stuck] != 0.0)                   # the top keeps turning
    assert r.summary()["torsional_stick_fraction"] > 0.0


def test_energy_balance_motor_work_is_bit_work_plus_the_change_of_energy():
    top = TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4)
    r = drillsim.simulate(FIG11, 60.0, dt=drillsim.default_dt(FIG11) / 4,
                          dphi0=-0.9 * FIG11.omega0, top_drive=top)
    assert r.summary()["torsional_stick_fraction"] > 0.0 and np.max(r.motor_torque) == 2.4
    s = r.summary()
    T = r.t_final - r.t_start
    motor, bit = s["mean_motor_power"] * T, s["mean_rotary_power"] * T
    energy = _energy(r, top)
    assert abs(motor - bit - (energy[-1] - energy[0])) <= 1e-6 * abs(motor)


def test_the_torque_limit_holds_and_keeps_the_order_four():
    top = TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4)
    dt = drillsim.default_dt(FIG11)
    finals = []
    for k in range(3):
        r = drillsim.simulate(FIG11, 20.0, dt=dt / 2 ** k, dphi0=-0.9 * FIG11.omega0,
                              top_drive=top)
        assert np.max(np.abs(r.motor_torque)) <= 2.4
        finals.append(np.array(r.final_state + r.final_top_state))
    assert np.max(r.motor_torque) == 2.4                       # the limit is reached
    ref = drillsim.simulate(FIG11, 20.0, dt=dt / 16, dphi0=-0.9 * FIG11.omega0, top_drive=top,
                            record_every=0)
    exact = np.array(ref.final_state + ref.final_top_state)
    errors = [np.max(np.abs(f - exact)) for f in finals]
    assert np.log2(errors[0] / errors[1]) > 3.5 and np.log2(errors[1] / errors[2]) > 3.5, errors


def test_an_integrated_stick_keeps_the_order_four_on_its_own():
    """No torque limit, so the only non-smooth points are the bit's own: five torsional
    sticks entered and left (each exit an event of the integrated stick, docs/control.md)
    within the run; the final state converges at order 4."""
    base = FIG11.replace(omega0=4.0)
    top = TopDrive.pi(10.7, 94.0, 166.0)          # the worked rig's own PI, in groups
    dt, t_end, kick = drillsim.default_dt(base), 40.0, -0.9 * 4.0
    ref = drillsim.simulate(base, t_end, dt=dt / 64, dphi0=kick, top_drive=top, record_every=0)
    kinds = [e.kind for e in ref.events]
    assert kinds.count(EventKind.TORSIONAL_STICK) >= 4
    assert kinds.count(EventKind.TORSIONAL_SLIP) >= 4
    exact = np.array(ref.final_state + ref.final_top_state)
    errors = []
    for k in range(3):
        r = drillsim.simulate(base, t_end, dt=dt / 2 ** k, dphi0=kick, top_drive=top,
                              record_every=0)
        assert [e.kind for e in r.events] == kinds
        errors.append(np.max(np.abs(np.array(r.final_state + r.final_top_state) - exact)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.7), (errors, orders)


def test_a_step_in_the_set_point_moves_the_top_drive_to_it():
    w0 = ABOVE.omega0
    top = TopDrive.soft_torque(2.0, omega_ref=lambda t: np.where(np.asarray(t) < 10.0, w0,
                                                                 1.1 * w0))
    r = drillsim.simulate(ABOVE, 120.0, top_drive=top, dt=drillsim.default_dt(ABOVE))
    late = r.t > 100.0
    assert abs(np.mean(r.top_speed[late]) - 1.1 * w0) < 1e-3 * w0


# -- the linear string with a viscous bit: the soft-torque tuning is the optimum --------------
@pytest.mark.parametrize("j", [0.5, 1.0, 5.0, 50.0])
def test_soft_torque_is_the_exact_optimum_of_the_linear_strings_damping(j):
    top = TopDrive.soft_torque(j)
    assert np.allclose(linear_string_polynomial(top), [j, 2 * math.sqrt(j), 2 * j + 1,
                                                       2 * math.sqrt(j), j])
    best, roots = linear_string_damping(top)
    assert best == pytest.approx(soft_torque_damping(j), rel=1e-6)
    assert np.allclose(np.abs(roots), 1.0)                    # on the unit circle
    for kp, ki in [(1.02, 1.0), (0.98, 1.0), (1.0, 1.05), (1.0, 0.95)]:
        other = TopDrive.pi(j, kp * top.kp, ki * top.ki)
        assert linear_string_damping(other)[0] < best


def test_the_linear_strings_polynomial_is_its_state_matrix():
    top = TopDrive.pi(3.0, 1.7, 2.2, kt=0.4)
    c = 0.3
    j, kp, ki, kt = top.inertia, top.kp, top.ki, top.kt
    # x = (phi, phi', chi, chi', z): phi'' = chi - phi - c phi', j chi'' = kp e + ki z - (chi - phi)
    A = np.array([[0, 1, 0, 0, 0],
                  [-1, -c, 1, 0, 0],
                  [0, 0, 0, 1, 0],
                  [(1 + kp * kt) / j, 0, -(1 + kp * kt) / j, -kp / j, ki / j],
                  [kt, 0, -kt, -1, 0]], dtype=float)
    poly = linear_string_polynomial(top, bit_damping=c)
    assert np.allclose(np.sort_complex(np.roots(poly)), np.sort_complex(np.linalg.eigvals(A)))


# -- the controlled equilibrium ------------------------------------------------------------------
def test_the_controlled_linearisation_is_its_characteristic_function():
    top = TopDrive.pi(2.0, 0.8, 0.6, kt=0.3)
    A0, A1, tau = controlled_linearisation(ABOVE, top)
    for s in (0.3 + 1.1j, -0.2 + 0.7j, 1.5 + 4.0j):
        det = np.linalg.det(s * np.eye(7) - A0 - A1 * np.exp(-s * tau))
        F = closed_loop_characteristic(s, ABOVE, top)
        # det = F / j times the factor of the polynomials (D's leading coefficient)
        ratio = det / F
        assert abs(ratio - 1.0 / top.inertia) < 1e-9 / top.inertia, (s, ratio)


def test_a_stiffening_controller_moves_the_roots_to_the_full_models():
    full = characteristic_roots(ABOVE, 2)[0]
    roots = [controlled_roots(ABOVE, TopDrive.pi(1.0, kp, 0.0), 2) for kp in (1e3, 1e4)]
    near = [r[np.argmin(np.abs(r - full))] for r in roots]
    assert abs(near[1] - full) < abs(near[0] - full) < 5e-3


def _decay_rate(r, t_from):
    """The slope of log |phi'| at its peaks after ``t_from`` (least squares)."""
    x = r.dphi
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    peaks = peaks[r.t[peaks] > t_from]
    return np.polyfit(r.t[peaks], np.log(x[peaks]), 1)[0]


@pytest.mark.parametrize("top", [TopDrive.pi(5.0, 20.0, 5.0), TopDrive.pi(1.0, 1.0, 0.0),
                                 TopDrive.pi(5.0, 60.0, 5.0)],
                         ids=["j5-kp20-ki5", "j1-kp1-ki0", "j5-kp60-ki5"])
def test_the_controlled_roots_are_the_decay_measured_in_long_runs(top):
    root = controlled_roots(ABOVE, top, 1)[0]
    rate = root.real
    t_end = min(10.0 / abs(rate), 600.0)
    r = drillsim.simulate(ABOVE, t_end, dt=drillsim.default_dt(ABOVE),
                          state0=(0.0, 0.0, 0.0, 1e-4), top_drive=top)
    measured = _decay_rate(r, 0.4 * t_end)      # the faster roots have died out
    assert measured == pytest.approx(rate, rel=0.02), (measured, root)


# -- bad input ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("make, name", [
    (lambda: TopDrive.pi(-1.0, 1.0, 1.0), "inertia"),
    (lambda: TopDrive.pi(1.0, 0.0, 1.0), "kp"),
    (lambda: TopDrive.pi(1.0, 1.0, -1.0), "ki"),
    (lambda: TopDrive.pi(1.0, 1.0, 1.0, torque_limit=0.0), "torque_limit"),
    (lambda: TopDrive("fast"), "controller"),
    (lambda: drillsim.simulate(FIG11, 10.0, top_drive="pi"), "top_drive"),
    (lambda: drillsim.simulate(FIG11, 10.0, top_state0=(0, 0, 0)), "top_state0"),
    (lambda: drillsim.simulate(FIG11, 10.0, dt=drillsim.default_dt(FIG11),
                               top_drive=TopDrive.pi(1.0, 1e4, 0.0)), "dt"),
    (lambda: controlled_roots(FIG11, TopDrive.stiff()), "top_drive"),
    # gains given without a controller: the default is the stiff drive, which takes none
    (lambda: TopDrive(inertia=5.0, kp=3.0, ki=1.0), "inertia, kp, ki given to the stiff"),
    (lambda: TopDrive(kp=-1.0, ki=math.nan), "kp, ki given to the stiff"),
])
def test_bad_input_is_refused_with_its_name(make, name):
    with pytest.raises(ValueError, match=name):
        make()


def test_the_surface_torques_extremes_do_not_depend_on_the_record():
    top = TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4)
    runs = [drillsim.simulate(FIG11, 40.0, dt=drillsim.default_dt(FIG11), top_drive=top,
                              dphi0=-0.9 * FIG11.omega0, record_every=k) for k in (1, 7, 0)]
    ranges = {(r.summary()["min_surface_torque"], r.summary()["max_surface_torque"]) for r in runs}
    assert len(ranges) == 1
    low, high = ranges.pop()
    # every recorded sample is a step's end, and the range also holds the events' states
    assert low <= np.min(runs[0].surface_torque) <= low + 1e-6
    assert high - 1e-6 <= np.max(runs[0].surface_torque) <= high
    # a continuation keeps its own range
    rest = runs[0].continue_to(60.0)
    assert rest.summary()["max_surface_torque"] == pytest.approx(np.max(rest.surface_torque),
                                                                 abs=1e-6)


def test_a_start_from_rest_on_a_ramp_reaches_the_set_point():
    from drillsim.control import at_rest, ramp

    w0 = FIG11.omega0
    top = TopDrive.soft_torque(5.0, omega_ref=ramp(w0, 20.0))
    state0, top_state0 = at_rest(FIG11, top)
    r = drillsim.simulate(FIG11, 150.0, dt=drillsim.default_dt(FIG11), state0=state0,
                          top_state0=top_state0, top_drive=top)
    assert r.status == "finished"
    # at rest: the bit stuck (the string untwisted), no torque from the motor yet
    assert r.mode[0] == int(Mode.TORSIONAL_STICK)
    assert r.surface_torque[0] == pytest.approx(0.0, abs=1e-12)
    assert r.motor_torque[0] == pytest.approx(0.0, abs=1e-12)
    assert r.events_of("torsional_slip")[0] > 0.0           # the string winds up first
    assert np.all(FIG11.omega0 + r.dphi >= 0.0) and np.all(r.top_speed >= -1e-12)
    late = r.t > 120.0
    assert abs(np.mean(r.top_speed[late]) - w0) < 1e-3 * w0
    assert r.summary()["torsional_stick_fraction"] < 0.2


def test_a_controlled_run_exports_its_top_drive():
    pytest.importorskip("xarray")
    r = drillsim.simulate(FIG11, 10.0, dt=drillsim.default_dt(FIG11),
                          top_drive=TopDrive.soft_torque(5.0))
    ds = r.to_xarray()
    for name in ("top_speed", "motor_torque", "surface_torque", "controller_integral"):
        assert np.array_equal(ds[name].values, getattr(r, name))
        assert ds[name].attrs["units"] == "1" and ds[name].attrs["long_name"]
    assert ds.attrs["model"] == "top_drive"
    plain = drillsim.simulate(FIG11, 10.0, dt=drillsim.default_dt(FIG11)).to_xarray()
    assert "surface_torque" not in plain


def test_a_stick_slip_orbit_under_a_stiff_pi_drive_is_near_the_papers_and_follows_kp():
    from drillsim.orbits import continue_orbit, periodic_orbit

    top = TopDrive.pi(1.0, 300.0, 1.0)
    guess = drillsim.simulate(FIG11, 150.0, dt=drillsim.default_dt(FIG11), top_drive=top,
                              record_every=0)
    orbit = periodic_orbit(FIG11, guess, top_drive=top, multipliers=3)
    stiff = periodic_orbit(FIG11, multipliers=2)
    assert orbit.residual < 1e-9 and orbit.top_drive is top and orbit.profile.top.size == 2
    # the top lags by O(1/kp): the period within a few 1/kp of the paper's
    assert abs(orbit.period - stiff.period) < 3.0 / top.kp
    # the drive adds its own slow mode to the multipliers, the orbit stays stable
    assert orbit.stable and abs(orbit.leading_multiplier) > abs(stiff.leading_multiplier)
    branch = continue_orbit(orbit, "kp", step=-40.0, max_points=3, multipliers=2)
    assert np.all(np.diff(branch.values) < 0.0) and len(branch.orbits) == 3
    assert np.all(np.diff(branch.stick) < 0.0)          # a softer drive, a shorter stick
    with pytest.raises(ValueError, match="top drive"):
        continue_orbit(stiff, "kp")
