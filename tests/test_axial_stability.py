"""Roots of the characteristic function (4.7) and the critical delay (section 4)."""

import math

import numpy as np
import pytest
import scipy.optimize

from drillsim.axial import (CRITICAL_DELAY, characteristic_function, characteristic_roots,
                            critical_delay, is_equilibrium_stable, spectral_abscissa)

DELAYS = np.geomspace(0.01, 100.0, 20)


def naive_p(s, tb_n):
    """(4.7) written directly, independent of the module's expm1 form."""
    return s * s + 1.0 - np.exp(-s * tb_n)


@pytest.mark.parametrize("tb_n", DELAYS)
def test_roots_are_roots(tb_n):
    roots = characteristic_roots(tb_n, count=10)
    assert roots.shape == (10,)
    # |P| relative to the size of its terms s^2 + 1 and exp(-s tb_n) (equal at a root)
    scale = 1.0 + np.abs(roots) ** 2
    assert np.all(np.abs(naive_p(roots, tb_n)) <= 1e-10 * scale)


@pytest.mark.parametrize("tb_n", [1.0, 2.0, 2.5, 5.0, 10.0, 30.0])
def test_roots_absolute_residual(tb_n):
    roots = characteristic_roots(tb_n, count=10)
    assert np.max(np.abs(naive_p(roots, tb_n))) <= 1e-10


@pytest.mark.parametrize("tb_n", DELAYS)
def test_sorted_pairs_and_no_zero_root(tb_n):
    roots = characteristic_roots(tb_n, count=11)
    assert np.all(np.diff(roots.real) <= 0.0)
    assert np.all(np.abs(roots) > 1e-6 * min(1.0, tb_n))
    i = 0
    while i < len(roots):
        if roots[i].imag == 0.0:
            i += 1
            continue
        assert roots[i].imag > 0.0
        if i + 1 < len(roots):
            assert roots[i + 1] == np.conj(roots[i])
        i += 2


def test_zero_is_a_root_for_every_delay():
    for tb_n in DELAYS:
        assert characteristic_function(0.0, tb_n) == 0.0


def test_small_delay_keeps_the_root_near_minus_tb():
    # P(s)/s = s + tb_n - s tb_n^2/2 + O(s^2 tb_n^3): a root s = -tb_n (1 + tb_n^2/2) + O(tb_n^5)
    tb_n = 0.01
    first = characteristic_roots(tb_n, count=1)[0]
    assert first.imag == 0.0
    assert abs(first - (-tb_n * (1.0 + tb_n ** 2 / 2.0))) <= 10.0 * tb_n ** 5


@pytest.mark.parametrize("tb_n", [0.03, 0.056, 0.31, 5.0, 30.0])
def test_count_is_a_prefix(tb_n):
    many = characteristic_roots(tb_n, count=14)
    for count in range(1, 14):
        np.testing.assert_allclose(characteristic_roots(tb_n, count=count), many[:count],
                                   rtol=1e-12, atol=1e-14)


def test_odd_count_ends_with_upper_member():
    roots = characteristic_roots(5.0, count=3)
    assert roots[2].imag > 0.0
    assert roots[0] == np.conj(roots[1])


def winding_number(tb_n, left, half_size):
    """Number of zeros of P in [left, half_size] x [-half_size, half_size] (argument principle)."""
    for samples in 2 ** np.arange(12, 22):
        t = np.linspace(0.0, 1.0, samples, endpoint=False)
        corners = [complex(left, -half_size), complex(half_size, -half_size),
                   complex(half_size, half_size), complex(left, half_size)]
        path = np.concatenate([a + (b - a) * t for a, b in zip(corners, corners[1:] + corners[:1])])
        values = naive_p(path, tb_n)
        turns = np.angle(np.roll(values, -1) / values)
        if np.max(np.abs(turns)) < 0.5:
            total = np.sum(turns) / (2.0 * math.pi)
            assert abs(total - round(total)) < 1e-6
            return int(round(total))
    raise AssertionError("contour too coarse")


@pytest.mark.parametrize("tb_n, count", [(0.03, 12), (0.31, 12), (1.0, 12), (2.5, 12),
                                         (6.0, 12), (15.0, 12), (50.0, 6), (50.0, 12)])
def test_root_count_by_argument_principle(tb_n, count):
    roots = characteristic_roots(tb_n, count=count)
    real_parts = np.unique(roots.real)[::-1]          # distinct, decreasing
    left = 0.5 * (real_parts[-2] + real_parts[-1])    # every root returned but the last
    # Re s >= left and P(s) = 0 imply |s|^2 <= 1 + exp(-left tb_n): the box holds them all
    half_size = math.sqrt(1.0 + math.exp(-left * tb_n)) + 1.0
    expected = np.count_nonzero(roots.real > left) + (1 if left < 0.0 else 0)  # + s = 0
    assert winding_number(tb_n, left, half_size) == expected


@pytest.mark.parametrize("tb_n", [2.5, 8.0, 30.0])
def test_rightmost_roots_against_fsolve_from_a_grid(tb_n):
    roots = characteristic_roots(tb_n, count=8)
    left = 0.5 * (roots[5].real + roots[6].real)    # between the third and the fourth pair
    roots = roots[:6]

    def equations(x):
        value = naive_p(complex(x[0], x[1]), tb_n)
        return [value.real, value.imag]

    found = []
    for x0 in np.linspace(left, 0.6, 12):
        for y0 in np.linspace(0.05, 8.0, 40):
            x, _, ok, _ = scipy.optimize.fsolve(equations, [x0, y0], full_output=True, xtol=1e-13)
            s = complex(x[0], abs(x[1]))
            if ok == 1 and s.real > left and abs(s) > 1e-6 and abs(naive_p(s, tb_n)) < 1e-9:
                if all(abs(s - f) > 1e-7 for f in found):
                    found.append(s)
    upper = sorted(found, key=lambda s: -s.real)
    expected = roots[roots.imag > 0]
    assert len(upper) == len(expected)
    np.testing.assert_allclose(np.array(upper), expected, rtol=0, atol=1e-9)


def test_critical_delay():
    crossing = critical_delay()
    assert abs(crossing.delay - math.pi / math.sqrt(2.0)) < 1e-8
    assert abs(crossing.frequency - math.sqrt(2.0)) < 1e-8
    assert CRITICAL_DELAY == math.pi / math.sqrt(2.0)


def test_roots_at_the_critical_delay():
    roots = characteristic_roots(math.pi / math.sqrt(2.0), count=2)
    np.testing.assert_allclose(roots, [1j * math.sqrt(2.0), -1j * math.sqrt(2.0)], atol=1e-12)


def test_crossing_is_transversal():
    # d s / d tb_n = -s exp(-s tb_n) / (2 s + tb_n exp(-s tb_n)); real part 4 / (8 + pi^2/2)
    slope = 4.0 / (8.0 + math.pi ** 2 / 2.0)
    h = 1e-4
    for side in (-1.0, 1.0):
        value = spectral_abscissa(CRITICAL_DELAY + side * h)
        assert abs(value - side * slope * h) <= 10.0 * h ** 2


def test_stability_at_the_papers_values():
    assert is_equilibrium_stable(2.0)
    assert not is_equilibrium_stable(2.5)


@pytest.mark.parametrize("tb_n", [0.05, 0.5, 1.0, 1.5, 2.0, 2.2, 2.25, 2.5, 3.0, 5.0, 10.0, 50.0])
def test_stability_matches_the_critical_delay(tb_n):
    assert is_equilibrium_stable(tb_n) == (tb_n < math.pi / math.sqrt(2.0))


@pytest.mark.parametrize("tb_n", [1.0, 3.0, 7.0, 12.0, 30.0])
def test_number_of_unstable_roots(tb_n):
    # On the imaginary axis |1 - w^2| = 1 forces w = sqrt(2) and w tb_n = (2k + 1) pi;
    # Re ds/dtb_n = 4 / (tb_n^2 + 8) > 0 there, so every crossing adds one unstable pair.
    pairs = sum(1 for k in range(100) if (2 * k + 1) * math.pi / math.sqrt(2.0) < tb_n)
    roots = characteristic_roots(tb_n, count=2 * pairs + 2)
    assert np.count_nonzero(roots.real > 0.0) == 2 * pairs


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), "2", True, 1j, None])
def test_invalid_delay(bad):
    with pytest.raises(ValueError, match="tb_n"):
        characteristic_roots(bad)
    with pytest.raises(ValueError, match="tb_n"):
        characteristic_function(1.0, bad)
    with pytest.raises(ValueError, match="tb_n"):
        is_equilibrium_stable(bad)


@pytest.mark.parametrize("bad", [0, -3, 2.5, True, float("nan"), "4"])
def test_invalid_count(bad):
    with pytest.raises(ValueError, match="count"):
        characteristic_roots(3.0, count=bad)
