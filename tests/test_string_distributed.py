"""The bit on the distributed string linearised with its delay (drillsim.string.distributed).

The continuum's dynamic stiffness at the bit against its closed form, the damped
continuum's modes and the lumped model; the reduced string's block against
``drillsim.string.linear``; the roots of chains converging to the continuum's at order 2;
the argument principle's count against the collocation's roots; and the stability
boundary of the continuum against the reduction's (``docs/string.md``, "The distributed
string's linear analysis").
"""

import cmath

import numpy as np
import pytest

import drillsim
from drillsim import string
from drillsim.orbits import equilibrium
from drillsim.string import damped, distributed, linear

from _examples import load_example

NYQUIST = load_example("string_nyquist")
FAST = drillsim.Params.preset("fig11").replace(omega0=12.0)
S = np.array([0.3 + 1.1j, -0.2 + 4.0j, 1e-3 + 0.99j, 2.0 + 0.0j, 5.0 - 30.0j])
#: A line in units of its own: two pipe pieces and a massless one, steel and mud damping.
PIECES = (string.Piece(400.0, 3.0e5, 2.0), string.Piece(150.0, 6.0e5, 5.0),
          string.Piece(20.0, 4.0e6, 0.0))
LINE = string.Line("torsional", PIECES, 900.0, damping=string.StringDamping(0.004, 0.05))


def test_a_massless_pipe_is_the_paper_s_lumped_chi():
    line = string.Line("torsional", (string.Piece(1.0, 2.0, 0.0), string.Piece(3.0, 5.0, 0.0)),
                       2.5)
    ours = distributed.characteristic_function(S, FAST, line)
    np.testing.assert_allclose(ours, equilibrium.characteristic_function(S, FAST), rtol=1e-12)
    damped_line = line.replace(damping=string.StringDamping(0.03, 0.2))
    paper = string.StringSystem.of(string.craig_bampton(string.chain(damped_line, 1), 0))
    np.testing.assert_allclose(
        distributed.characteristic_function(S, FAST, damped_line),
        [linear.characteristic_function(x, FAST, paper) for x in S], rtol=1e-12)


def test_a_uniform_pipe_s_stiffness_is_its_closed_form_in_any_number_of_pieces():
    piece = string.Piece(2.0, 3.0, 0.7)
    d = string.StringDamping(0.01, 0.2)
    line = string.Line("torsional", (piece,), 1.8, damping=d)
    time = np.sqrt(1.8 / 1.5)
    expected = []
    for s in S:
        sigma = s / time
        gl = 2.0 * cmath.sqrt(0.7 * sigma * (sigma + 0.2) / (3.0 * (1.0 + 0.01 * sigma)))
        expected.append((1.0 + 0.01 * sigma) * gl / cmath.tanh(gl))
    np.testing.assert_allclose(distributed.pipe_stiffness(line, S), expected, rtol=1e-12)
    cut = line.replace(pieces=(string.Piece(0.5, 3.0, 0.7), string.Piece(1.2, 3.0, 0.7),
                               string.Piece(0.3, 3.0, 0.7)))
    np.testing.assert_allclose(distributed.pipe_stiffness(cut, S),
                               distributed.pipe_stiffness(line, S), rtol=1e-12)
    assert distributed.pipe_stiffness(line, 0.0) == pytest.approx(1.0, rel=1e-14)
    far = distributed.pipe_stiffness(line, np.array([1e6j, 1e6, 3e5 - 8e5j]))
    assert np.all(np.isfinite(far))                  # where cosh and sinh overflow


def test_the_bit_stiffness_vanishes_at_the_damped_continuum_s_modes():
    time = np.sqrt(LINE.body * LINE.flexibility)
    omega = string.continuum_modes(LINE, 4).rad_per_s
    roots, _ = damped.damped_roots(LINE, omega)
    assert len(roots) == 4
    s = roots * time
    H = distributed.bit_stiffness(LINE, s)
    assert np.all(np.abs(H) < 1e-8 * np.abs(s) ** 2)
    assert np.all(np.abs(distributed.bit_stiffness(LINE, s * (1 + 1e-3))) > 1e-5 * np.abs(s) ** 2)


def test_the_reduced_string_s_block_gives_linear_s_roots():
    system = NYQUIST.reduced()
    for omega0 in (8.0, 12.0):
        params = NYQUIST.BASE.replace(omega0=omega0)
        root = distributed.torsional_root(params, system)
        assert root == pytest.approx(linear.torsional_root(params, system), rel=1e-10)
        assert distributed.torsional_root(params, system.reduction) == pytest.approx(root,
                                                                                     rel=1e-12)


def test_the_chains_roots_converge_to_the_continuum_s_at_order_two():
    exact, rows, order, table = NYQUIST.convergence()
    errors = [e for *_, e in rows]
    assert all(a > 3.5 * b for a, b in zip(errors, errors[1:]))
    assert 1.9 < order < 2.1
    assert errors[-1] < 1e-4 * abs(exact)
    assert abs(table - exact) < errors[0]       # the table's reduction: better than N = 4


def test_the_nyquist_count_is_the_collocation_s_on_the_reduced_string():
    found = NYQUIST.counts()
    for omega0, w, nyquist, roots, line in found:
        assert nyquist == roots, (omega0, w)
    assert {nyquist for _, _, nyquist, _, _ in found} >= {0, 2, 4, 6}
    system = NYQUIST.reduced()
    params = NYQUIST.BASE.replace(omega0=8.0, W0=40.0)
    assert NYQUIST.collocation_count(params, system, 2 * NYQUIST.COLLOCATION_NODES) == 4


def test_the_continuum_s_count_is_a_fine_chain_s_and_does_not_depend_on_the_contour():
    params = NYQUIST.BASE.replace(omega0=8.0, W0=40.0)
    line = NYQUIST.continuum()
    count = distributed.right_half_plane_roots(params, line)
    assert count == 6                    # three unstable string modes, the third just so
    assert distributed.right_half_plane_roots(params, NYQUIST.full_chain(64)) == count
    assert distributed.right_half_plane_roots(params, NYQUIST.full_chain(16)) == 4
    radius = distributed.default_radius(params)
    assert distributed.right_half_plane_roots(params, line, radius=3 * radius) == count
    assert distributed.right_half_plane_roots(params, line, indent=1e-3) == count
    third = distributed.torsional_root(params, line, 1j * string.continuum_modes(
        line, 3).rad_per_s[2])
    assert 0.0 < third.real < 1e-4


def test_the_continuum_s_stability_boundary_is_just_below_the_reduction_s():
    found = NYQUIST.boundaries()
    table = {8.0: 9.728991, 10.0: 8.292698, 12.0: 7.326151}     # docs/string.md's table
    assert [omega0 for omega0, *_ in found] == [8.0, 10.0, 12.0]
    for omega0, exact, approx, sides in found:
        assert approx == pytest.approx(table[omega0], abs=1e-6)
        assert 0.0 < approx / exact - 1.0 < 2e-3
        assert sides == (0, 2)


def test_bad_strings_and_contours_are_refused():
    params = NYQUIST.BASE
    with pytest.raises(ValueError, match="string must be"):
        distributed.bit_stiffness(np.eye(2), 1j)
    axial = NYQUIST.axial_line()
    with pytest.raises(ValueError, match="string must be a torsional .* the axial line, its "
                                         "top free"):
        distributed.characteristic_function(1j, params, axial)
    with pytest.raises(ValueError, match="axial must be an axial .* the torsional line"):
        distributed.characteristic_function(1j, params, NYQUIST.continuum(),
                                            axial=NYQUIST.continuum())
    with pytest.raises(ValueError, match="its top on a drive"):
        distributed.bit_stiffness(string.uniform_line(1.5, top=string.Top.drive(1.0, 1.0, 1.0)),
                                  1j)
    with pytest.raises(ValueError, match="axial must be"):
        distributed.characteristic_function(1j, params, NYQUIST.continuum(), axial=np.eye(2))
    reduced = string.craig_bampton(string.chain(axial, 4), 3)
    with pytest.raises(ValueError, match="not both"):
        distributed.characteristic_function(
            1j, params, string.StringSystem.of(NYQUIST.reduced().reduction, axial=reduced),
            axial=axial)
    with pytest.raises(ValueError, match="damped torsional"):
        distributed.right_half_plane_roots(params, string.uniform_line(1.5))
    with pytest.raises(ValueError, match="damped axial"):
        distributed.right_half_plane_roots(params, NYQUIST.continuum(), axial=axial.replace(
            damping=string.StringDamping()))
    with pytest.raises(ValueError, match="radius"):
        distributed.right_half_plane_roots(params, NYQUIST.continuum(), radius=1e-6)
    with pytest.raises(ValueError, match="indent"):
        distributed.right_half_plane_roots(params, NYQUIST.continuum(), indent=0.5)
    with pytest.raises(ValueError, match="does not drill"):
        distributed.characteristic_function(1j, params.replace(W0=1.0), NYQUIST.continuum())
    with pytest.raises(ValueError, match="start must be"):
        distributed.torsional_root(params, NYQUIST.continuum(), start=0.0)
    with pytest.raises(ValueError, match="params must be"):
        distributed.torsional_root({"W0": 10.0}, NYQUIST.continuum())


def test_the_chains_boundaries_converge_to_the_continuum_s():
    exact = NYQUIST.boundary(NYQUIST.BASE, NYQUIST.continuum())
    found = dict(NYQUIST.boundary_convergence(NYQUIST.BASE.omega0))
    errors = [found[f"{n} elements, every mode"] - exact for n in (8, 16, 32)]
    assert all(e > 0 for e in errors)
    assert all(3.5 < a / b < 4.5 for a, b in zip(errors, errors[1:]))     # order 2
    assert abs(found["32 elements, 6 modes"] - exact) < abs(found["32 elements, 2 modes"] - exact)


# -- the axial line distributed too ---------------------------------------------------------

def axial_system(elements, modes):
    """The table's reduction with the axial line reduced beside it."""
    axial = string.craig_bampton(string.chain(NYQUIST.axial_line(), elements), modes)
    return string.StringSystem.of(NYQUIST.reduced().reduction, axial=axial)


def test_a_massless_free_axial_line_is_the_paper_s_axial_equation():
    line = NYQUIST.continuum()
    massless = string.Line("axial", (string.Piece(1.0, 2.0, 0.0),), 1.0, string.Top.free())
    np.testing.assert_allclose(distributed.pipe_stiffness(massless, S), 0.0, atol=0.0)
    np.testing.assert_allclose(distributed.characteristic_function(S, FAST, line, massless),
                               distributed.characteristic_function(S, FAST, line), rtol=1e-12)


def test_a_free_uniform_axial_pipe_s_stiffness_is_its_closed_form():
    piece = string.Piece(3.0, 5.0, 0.8)
    d = string.StringDamping(0.01, 0.2)
    line = string.Line("axial", (piece,), 2.0, string.Top.free(), d, 0.7)
    expected = []
    for s in S:
        sigma = s / 0.7
        gl = 3.0 * cmath.sqrt(0.8 * sigma * (sigma + 0.2) / (5.0 * (1.0 + 0.01 * sigma)))
        expected.append(5.0 / 3.0 * (1.0 + 0.01 * sigma) * gl * cmath.tanh(gl) * 0.7 ** 2 / 2.0)
    np.testing.assert_allclose(distributed.pipe_stiffness(line, S), expected, rtol=1e-12)


def test_the_reduced_axial_line_gives_linear_s_roots_and_counts():
    system = axial_system(6, 5)
    for omega0, w in ((4.0, 10.0), (8.0, 9.0), (12.0, 40.0)):
        params = NYQUIST.BASE.replace(omega0=omega0, W0=w)
        root = distributed.torsional_root(params, system)
        assert root == pytest.approx(linear.torsional_root(params, system), rel=1e-10)
        count = distributed.right_half_plane_roots(params, system)
        assert count == NYQUIST.collocation_count(params, system, 40)
        assert count in (2, 4)


def test_the_axial_chains_converge_to_the_axial_continuum_at_order_two():
    params = NYQUIST.BASE.replace(omega0=8.0)
    line, axial = NYQUIST.continuum(), NYQUIST.axial_line()
    exact = distributed.torsional_root(params, line, axial=axial)
    errors = []
    for n in (8, 16, 32):
        chain = string.chain(axial, n)
        reduced = string.craig_bampton(chain, len(chain.mass) - 1)
        errors.append(abs(distributed.torsional_root(params, line, axial=reduced) - exact))
    assert all(3.8 < a / b < 4.2 for a, b in zip(errors, errors[1:]))
    assert exact.real > 100 * distributed.torsional_root(params, line).real   # far less stable


def test_the_axial_line_lowers_the_boundary_and_the_torsional_pair_crosses_first():
    found = NYQUIST.axial_boundaries()
    plain = {omega0: exact for omega0, exact, _, _ in NYQUIST.boundaries()}
    for omega0, w, sides in found:
        assert NYQUIST.BASE.lam < w < 0.5 * plain[omega0]
        assert sides == (0, 2)
    params = NYQUIST.BASE.replace(omega0=4.0, W0=30.0)
    line, axial = NYQUIST.continuum(), NYQUIST.axial_line()
    count = distributed.right_half_plane_roots(params, line, axial=axial)
    assert count >= 2
    assert distributed.right_half_plane_roots(
        params, line, radius=3 * distributed.default_radius(params), axial=axial) == count
