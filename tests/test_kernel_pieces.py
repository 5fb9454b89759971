"""The kernel's pieces tested on their own: one RK4 step, the event location, the switch table.

Each is checked against an independent statement of what it must compute: the RK4
step of a linear system is its stability polynomial applied to the state; the located
event time is the root of the event function of the actual RK4 sub-step (a polynomial
for a linear system); the switch table is the Filippov rules of ``docs/model.md``.
"""

import math

import numpy as np
import pytest

import drillsim
from drillsim.kernel import crossing, layout as L, stepper, switching
from drillsim.kernel.layout import Model
from drillsim.tables import HermiteTable

FIG11 = drillsim.Params.preset("fig11")
EMPTY_H = np.zeros((8, 6))
EMPTY_IDX = np.zeros(3, dtype=np.int64)


def _harmonic():
    """The reduced model with a law that is zero at every speed: phi'' + phi = 0."""
    law = HermiteTable(0.0, 1.0, np.zeros(5), np.zeros(5))
    p = L.parameter_vector(FIG11, Model.REDUCED, law.x0, law.dx, cutoff=-1.0)
    return p, law.data


def _rk4_polynomial(h, y0):
    """RK4 on y' = A y, A = [[0, 1], [-1, 0]]: y1 = (I + hA + (hA)^2/2 + (hA)^3/6 + (hA)^4/24) y0."""
    A = np.array([[0.0, 1.0], [-1.0, 0.0]])
    Z = h * A
    R = np.eye(2) + Z + Z @ Z / 2 + Z @ Z @ Z / 6 + Z @ Z @ Z @ Z / 24
    return R @ y0


@pytest.mark.parametrize("h", [0.3, 0.05, 1e-3])
def test_rk4_step_is_the_stability_polynomial(h):
    p, tab = _harmonic()
    y = (0.0, 0.0, 0.7, -0.2) + (0.0,) * (L.NSTATE - 4)
    ok, nD, s, y1 = stepper.rk4(EMPTY_H, EMPTY_IDX, p, tab, L.SLIP_DOWN, 0.0, y, 0.0, h)
    assert ok and nD == 0.0
    expected = _rk4_polynomial(h, np.array([0.7, -0.2]))
    np.testing.assert_allclose([y1[2], y1[3]], expected, rtol=2e-16, atol=2e-16)


def test_rk4_step_integrates_the_running_integrals_to_fifth_order():
    """Q2 = int phi'^2 is carried as one more RK4 component: local error O(h^5)."""
    p, tab = _harmonic()
    y = (0.0, 0.0, 0.7, -0.2) + (0.0,) * (L.NSTATE - 4)
    errors = []
    for h in (0.2, 0.1, 0.05):
        q2 = stepper.rk4(EMPTY_H, EMPTY_IDX, p, tab, L.SLIP_DOWN, 0.0, y, 0.0, h)[3][4]
        # phi = 0.7 cos t - 0.2 sin t: int_0^h phi'^2 in closed form
        a, b = 0.7, 0.2
        exact = (a * a + b * b) * h / 2 + (b * b - a * a) * math.sin(2 * h) / 4 \
            + a * b * (1 - math.cos(2 * h)) / 2
        errors.append(abs(q2 - exact))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 4.7), orders


def test_rk4_step_reports_a_delayed_point_outside_the_history():
    p = L.parameter_vector(FIG11)
    H = np.zeros((8, 6))
    idx = np.array([0, 2, 0], dtype=np.int64)
    H[0] = [-0.01, -0.04, 0, 0, 0, 0]        # the history covers 0.01 of time only
    H[1] = [0.0, 0.0, 0, 0, 0, 0]
    ok, _, _, y1 = stepper.rk4(H, idx, p, np.zeros((2, 2)), L.SLIP_DOWN, 0.0,
                            (0.0,) * L.NSTATE, 0.0, 0.001)
    assert not ok and y1 == (0.0,) * L.NSTATE


def test_event_location_finds_the_root_of_the_actual_substep():
    """Theta' = omega0 + phi' reaches 0 inside a step: locate_event's fraction brackets the
    root of the RK4 sub-step's event function, a quartic in the fraction theta."""
    p, tab = _harmonic()
    omega0 = p[L.P_OMEGA0]
    y0 = np.array([1.0, -omega0 + 0.05])          # phi' just above -omega0, phi'' = -1
    y = (0.0, 0.0, y0[0], y0[1]) + (0.0,) * (L.NSTATE - 4)
    h = 0.2
    targets = (math.nan, math.inf, 1.0, np.zeros((0, L.NTH)))
    e0 = crossing.event_values(L.SLIP_DOWN, p, tab, 0.0, y, 0.0, targets)[L.SLOT_ROTATION]
    ok, nD1, s1, y1 = stepper.rk4(EMPTY_H, EMPTY_IDX, p, tab, L.SLIP_DOWN, 0.0, y, 0.0, h)
    e1 = crossing.event_values(L.SLIP_DOWN, p, tab, h, y1, nD1, targets)[L.SLOT_ROTATION]
    assert e0 > 0 >= e1
    tol = 1e-14
    ok, th, nD_hi, s_hi, y_hi, iterations = crossing.locate_event(
        EMPTY_H, EMPTY_IDX, p, tab, L.SLIP_DOWN, (0.0, y, 0.0, 0.0), h, L.SLOT_ROTATION,
        (0.0, e0, e1, tol), targets)
    assert ok and 0 < iterations < 30
    # the event function of the sub-step of length theta h is a polynomial in theta
    thetas = np.linspace(0.0, 1.0, 9)
    values = [_rk4_polynomial(t * h, y0)[1] + omega0 for t in thetas]
    root = [r.real for r in np.roots(np.polyfit(thetas, values, 4))
            if abs(r.imag) < 1e-12 and 0 < r.real < 1]
    assert len(root) == 1
    assert abs(th - root[0]) <= tol + 1e-12             # located to the tolerance asked
    assert y_hi[3] + omega0 <= 0.0                     # just past the crossing
    assert y_hi == tuple(stepper.rk4(EMPTY_H, EMPTY_IDX, p, tab, L.SLIP_DOWN, 0.0, y, 0.0,
                                     th * h)[3])


@pytest.mark.parametrize("slot, mode, nD, expected", [
    # slip reaching X' = 0: stick if 0 <= n Delta <= lam (2.15), else cross and project
    (L.SLOT_AXIAL, L.SLIP_DOWN, 1.0, (L.AXIAL_STICK, L.EV_AXIAL_STICK, L.RUNNING, True)),
    (L.SLOT_AXIAL, L.SLIP_DOWN, -0.5, (L.SLIP_DOWN, L.EV_SLIP_DOWN, L.RUNNING, True)),
    (L.SLOT_AXIAL, L.SLIP_DOWN, 3.0, (L.SLIP_UP, L.EV_SLIP_UP, L.RUNNING, False)),
    (L.SLOT_AXIAL, L.SLIP_UP, 1.0, (L.AXIAL_STICK, L.EV_AXIAL_STICK, L.RUNNING, True)),
    (L.SLOT_AXIAL, L.SLIP_UP, -0.5, (L.SLIP_DOWN, L.EV_SLIP_DOWN, L.RUNNING, False)),
    # axial stick ends downward below its lower bound, upward above its upper one
    (L.SLOT_AXIAL, L.AXIAL_STICK, -1e-9, (L.SLIP_DOWN, L.EV_SLIP_DOWN, L.RUNNING, False)),
    (L.SLOT_AXIAL_UPPER, L.AXIAL_STICK, 2.3, (L.SLIP_UP, L.EV_SLIP_UP, L.RUNNING, False)),
    # Theta' = 0 stops the bit; bouncing and the angle stop end the run
    (L.SLOT_ROTATION, L.SLIP_DOWN, 0.0, (L.TORSIONAL_STICK, L.EV_TORSIONAL_STICK, L.RUNNING,
                                         False)),
    (L.SLOT_BOUNCE, L.SLIP_UP, 0.0, (L.SLIP_UP, L.EV_BOUNCE, L.BOUNCED, False)),
    (L.SLOT_REVOLUTIONS, L.SLIP_DOWN, 0.0, (L.SLIP_DOWN, L.EV_ANGLE_STOP, L.FINISHED, False)),
    # internal events change no mode
    (L.SLOT_BREAKPOINT, L.AXIAL_STICK, 0.3, (L.AXIAL_STICK, L.EV_BREAKPOINT, L.RUNNING, False)),
    (L.SLOT_CUTOFF, L.SLIP_DOWN, 0.0, (L.SLIP_DOWN, L.EV_CUTOFF, L.RUNNING, False)),
])
def test_switch_table(slot, mode, nD, expected):
    p = L.parameter_vector(FIG11)            # lam = 2.3
    assert switching.switch_rule(slot, mode, p, nD) == expected
