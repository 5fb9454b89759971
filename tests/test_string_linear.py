"""The bit on the string linearised with its delay, against the lumped model and the runs.

The characteristic matrix of the paper's string is the lumped model's ``chi``; the
delay equation's collocation has the secant method's root; and a stability boundary in
``W0`` of the nonlinear runs on a damped string is the linear one's at three speeds (the
issue's evidence asks for 2 %).
"""

import numpy as np
import pytest

import drillsim
from drillsim import string
from drillsim.orbits import equilibrium
from drillsim.spectral import generator_eigenvalues
from drillsim.string import linear

from _examples import load_example

BOUNDARY = load_example("string_stability_boundary")
FAST = drillsim.Params.preset("fig11").replace(omega0=12.0)


def paper_string():
    line = string.Line("torsional", (string.Piece(1.0, 1.0, 0.0),), 1.0)
    return string.StringSystem.of(string.craig_bampton(string.chain(line, 1), 0))


def test_the_paper_s_string_has_the_lumped_characteristic_function():
    s = np.array([0.3 + 1.1j, -0.2 + 4.0j, 1e-3 + 0.99j, 2.0 + 0.0j])
    paper = paper_string()
    ours = [linear.characteristic_function(x, FAST, paper) for x in s]
    np.testing.assert_allclose(ours, equilibrium.characteristic_function(s, FAST), rtol=1e-12)
    assert linear.torsional_root(FAST, paper) == pytest.approx(
        equilibrium.torsional_root(FAST), rel=1e-12)
    A0, A1, tau = linear.linearisation(FAST, paper)
    B0, B1, tau0 = equilibrium.linearisation(FAST)
    np.testing.assert_allclose(A0, B0, atol=1e-14)
    np.testing.assert_allclose(A1, B1, atol=1e-14)


def test_the_delay_equation_s_collocation_has_the_string_s_root():
    system = BOUNDARY.system()
    root = linear.torsional_root(FAST, system)
    assert root.imag == pytest.approx(system.frequencies()[0], rel=0.05)
    A0, A1, tau = linear.linearisation(FAST, system)
    eigenvalues = generator_eigenvalues(A0, A1, tau, 40)
    assert np.min(np.abs(eigenvalues - root)) < 1e-9
    size = len(A0)
    det = np.linalg.det(root * np.eye(size) - A0 - A1 * np.exp(-root * tau))
    scale = np.linalg.det(1j * np.eye(size) - A0 - A1 * np.exp(-1j * tau))
    assert abs(det) < 1e-8 * abs(scale)


def test_peak_growth_rate_recovers_a_mode_s_rate():
    t = np.linspace(0.0, 400.0, 40001)
    y = 1e-6 * np.exp(-3e-3 * t) * np.cos(0.8 * t + 0.3)
    assert linear.peak_growth_rate(t, y, 50.0) == pytest.approx(-3e-3, rel=1e-5)
    with pytest.raises(ValueError, match="peaks"):
        linear.peak_growth_rate(t, y, 395.0)


def test_a_stability_boundary_of_the_runs_is_the_linear_analysis_one():
    found = BOUNDARY.boundaries()
    assert [omega0 for omega0, *_ in found] == [8.0, 10.0, 12.0]
    for omega0, lin, sim, _ in found:
        assert BOUNDARY.BRACKET[0] < lin < BOUNDARY.BRACKET[1]
        assert sim == pytest.approx(lin, rel=0.02)          # the 2 %
    assert found[0][1] > found[1][1] > found[2][1]           # a faster bit, a lower boundary
