r"""The bit on the string linearised about nominal drilling: the roots with the delay.

About nominal drilling (the wearflat in contact, the bit turning at ``omega0``) the
paper's axial equation and the string's reduced torsional system
(:class:`~drillsim.string.system.StringSystem`, ``docs/string.md``) read, with the
depth of cut linearised through the angle condition (2.12) as for the lumped model
(:mod:`drillsim.orbits.equilibrium`, ``kappa = v0 / omega0``),

.. math::

    M_a q_a'' + D_a q_a' + K_a q_a = -\psi\, e_{\rm bit}\, n\Delta, \qquad
    M q'' + D q' + K q = -e_{\rm bit}\, n\Delta, \qquad
    n\Delta = n\,[u - u(\tau - \tau_{no})] - n\kappa\,[\varphi - \varphi(\tau - \tau_{no})],

``q = (phi, eta)``, ``q_a = (u, eta_a)`` the axial line's
(:class:`~drillsim.string.axial.AxialString`; without one ``q_a = u``, ``M_a = 1``,
``K_a = D_a = 0``: the paper's ``u'' = -psi n Delta``).  ``e^{s tau}`` solves it iff
``det Z(s) = 0``,

.. math::

    Z(s) = \begin{pmatrix} s^2 M_a + s D_a + K_a + \psi n E\, e_{\rm bit} e_{\rm bit}^T
    & -\psi n \kappa E\, e_{\rm bit} e_{\rm bit}^T \\
    n E\, e_{\rm bit} e_{\rm bit}^T & s^2 M + s D + K - n\kappa E\, e_{\rm bit} e_{\rm bit}^T
    \end{pmatrix}, \qquad E = 1 - e^{-s \tau_{no}},

which for the paper's string (``M = K = 1``, ``D = 0``) without an axial line is the
lumped model's ``chi(s)``.  :func:`torsional_root` follows the root of the string's first torsional
mode from its undamped frequency by the secant method; :func:`linearisation` gives the
delay equation's matrices for the collocation of :mod:`drillsim.spectral`;
:func:`peak_growth_rate` measures a run's growth rate from its peaks, to set against the
root's real part (``docs/string.md``, "A stability boundary against the linear
analysis").
"""

from __future__ import annotations

import numpy as np

from ..params import Params
from .system import StringSystem

__all__ = ["linearisation", "characteristic_matrix", "characteristic_function",
           "torsional_root", "characteristic_roots", "peak_growth_rate"]

_SECANT_STEPS = 60
_SECANT_TOL = 1e-13
#: The collocation's nodes: the first try, and the most before :func:`characteristic_roots`
#: gives up (its matrix has ``(nodes + 1) (2 m + 2 m_a + 4)`` rows)
_FIRST_NODES, _MAX_NODES = 24, 384
#: Roots closer than this (relative) to each other are one; closer to 0, the translation
_SAME_TOL, _ZERO_TOL = 1e-7, 1e-9


def _check(params, system):
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if not params.drilling:
        raise ValueError(f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill, "
                         "there is no nominal drilling to linearise about")
    if not isinstance(system, StringSystem):
        raise ValueError(f"system must be a drillsim.string.StringSystem, got "
                         f"{type(system).__name__}")


def _axial_matrices(system):
    """``(M_a, K_a, D_a)`` of the axial line on ``q_a = (u, eta_a)``; without one, the paper's
    bit on its own mass: ``M_a = 1``, ``K_a = D_a = 0``."""
    if system.axial is None:
        return np.ones((1, 1)), np.zeros((1, 1)), np.zeros((1, 1))
    return system.axial.matrices()


def linearisation(params: Params, system: StringSystem) -> tuple:
    """``x' = A0 x(tau) + A1 x(tau - tau_n0)`` for ``x = (q_a, q_a', q, q')`` (module
    docstring; ``q_a = u`` without an axial line).

    Returns
    -------
    A0, A1 : ndarray
        Square, of ``2 m + 2 m_a + 4`` rows for ``m`` kept torsional and ``m_a`` axial modes.
    tau : float
        The delay ``tau_n0``.
    """
    _check(params, system)
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    blocks = (_axial_matrices(system), system.matrices())
    size = sum(2 * len(M) for M, _, _ in blocks)
    now, delayed = np.zeros((size, size)), np.zeros((size, size))
    phi = 2 * len(blocks[0][0])           # where the torsional block's phi is
    start = 0
    for (M, K, D), force in zip(blocks, (psi, 1.0)):
        # M q'' + D q' + K q = -force e_bit n Delta, n Delta from u (x[0]) and phi
        k = len(M)
        rates = slice(start + k, start + 2 * k)
        now[start:start + k, rates] = np.eye(k)
        inverse = np.linalg.inv(M)
        bit = force * n * inverse[:, 0]                 # force n M^-1 e_bit
        now[rates, start:start + k] = -inverse @ K
        now[rates, rates] = -inverse @ D
        now[rates, 0] -= bit
        now[rates, phi] += kappa * bit
        delayed[rates, 0] += bit
        delayed[rates, phi] -= kappa * bit
        start += 2 * k
    return now, delayed, params.tau_n0


def characteristic_matrix(s: complex, params: Params, system: StringSystem) -> np.ndarray:
    """``Z(s)`` of the module docstring, shape ``(m + m_a + 2, m + m_a + 2)``."""
    _check(params, system)
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    E = -np.expm1(-s * params.tau_n0)
    M_a, K_a, D_a = _axial_matrices(system)
    M, K, D = system.matrices()
    a, k = len(M_a), len(M)
    Z = np.zeros((a + k, a + k), dtype=complex)
    Z[:a, :a] = s * s * M_a + s * D_a + K_a
    Z[0, 0] += psi * n * E
    Z[0, a] = -psi * n * kappa * E
    Z[a, 0] = n * E
    Z[a:, a:] = s * s * M + s * D + K
    Z[a, a] -= n * kappa * E
    return Z


def characteristic_function(s: complex, params: Params, system: StringSystem) -> complex:
    """``det Z(s)``: zero at the roots of the linearised bit on the string."""
    return complex(np.linalg.det(characteristic_matrix(s, params, system)))


def torsional_root(params: Params, system: StringSystem) -> complex:
    """The root of the string's first torsional mode (positive imaginary part), by the
    secant method on ``det Z`` from the reduced string's first undamped frequency.

    Raises
    ------
    RuntimeError
        If the secant method does not converge.
    """
    _check(params, system)
    first = float(system.frequencies()[0])
    root = _secant(1j * first, 1j * first * (1.0 + 1e-3), params, system)
    if root is None:
        raise RuntimeError("the secant method from the first torsional frequency did not "
                           "converge")
    return complex(root)


def _secant(a, b, params, system):
    """The root of ``det Z`` the secant method reaches from ``a`` and ``b``, or None."""
    a, b = complex(a), complex(b)
    fa, fb = (characteristic_function(x, params, system) for x in (a, b))
    for _ in range(_SECANT_STEPS):
        if fb == fa:
            break
        c = b - fb * (b - a) / (fb - fa)
        a, fa = b, fb
        b, fb = c, characteristic_function(c, params, system)
        if abs(b - a) <= _SECANT_TOL * (1.0 + abs(b)):
            return b
    return None


def _refined(params, system, nodes, count):
    """The ``count`` rightmost roots (0 left out) from the collocation on ``nodes``, each
    refined by the secant method on ``det Z`` (kept only if it converged near its start)."""
    from ..spectral import generator_eigenvalues
    now, delayed, tau = linearisation(params, system)
    eigenvalues = generator_eigenvalues(now, delayed, tau, nodes)
    start = eigenvalues[eigenvalues.imag >= 0.0]
    start = start[np.argsort(-start.real)][:2 * count + 4]
    roots = []
    for s in start:
        root = _secant(s, s * (1.0 + 1e-7) + 1e-9, params, system)
        if root is None or abs(root - s) > 1e-3 * (1.0 + abs(s)):
            continue
        if abs(root) <= _ZERO_TOL * (1.0 + abs(s)):
            continue                                          # the translation, s = 0
        root = complex(root.real, abs(root.imag))
        if abs(root.imag) <= _SAME_TOL * abs(root):
            root = complex(root.real, 0.0)
        if all(abs(root - r) > _SAME_TOL * (1.0 + abs(r)) for r in roots):
            roots.append(root)
    pairs = roots + [r.conjugate() for r in roots if r.imag > 0.0]
    pairs.sort(key=lambda r: (-r.real, -r.imag))
    return np.array(pairs[:count], dtype=complex)


def characteristic_roots(params: Params, system: StringSystem, count: int = 8) -> np.ndarray:
    """The rightmost roots of ``det Z`` other than ``s = 0``, by decreasing real part.

    As :func:`drillsim.orbits.equilibrium.characteristic_roots` for the paper's string: the
    Chebyshev collocation of the delay equation (:func:`linearisation`,
    :mod:`drillsim.spectral`), each eigenvalue refined by the secant method on ``det Z``,
    the nodes doubled until the ``count`` rightmost roots agree to 1e-9 between two
    collocations.

    Parameters
    ----------
    params : Params
    system : StringSystem
    count : int
        How many roots (conjugates next to each other, the one with positive imaginary
        part first).

    Raises
    ------
    RuntimeError
        If more than 384 nodes would be needed.
    """
    _check(params, system)
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise ValueError(f"count must be a positive integer, got {count!r}")
    nodes = _FIRST_NODES
    previous = _refined(params, system, nodes, count)
    while nodes < _MAX_NODES:
        nodes *= 2
        roots = _refined(params, system, nodes, count)
        if (len(roots) == len(previous) == count
                and np.all(np.abs(roots - previous) <= 1e-9 * (1.0 + np.abs(roots)))):
            return roots
        previous = roots
    raise RuntimeError(f"characteristic_roots needs more than {_MAX_NODES} collocation nodes")


def peak_growth_rate(t: np.ndarray, y: np.ndarray, after: float) -> float:
    """The exponential growth rate of an oscillation ``y(t)`` from its peaks after ``after``.

    Each local maximum of the samples is refined by the parabola through it and its two
    neighbours (uniform samples), and the rate is the least-squares slope of the log of
    the peaks against their times; for one decaying or growing mode ``a e^{sigma t}
    cos(omega t)`` it is ``sigma``.

    Raises
    ------
    ValueError
        With fewer than three positive peaks after ``after``.
    """
    t, y = np.asarray(t, float), np.asarray(y, float)
    inner = (y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]) & (t[1:-1] > after)
    i = np.nonzero(inner)[0] + 1
    below, at, above = y[i - 1], y[i], y[i + 1]
    shift = 0.5 * (below - above) / (below - 2.0 * at + above)
    peak = at - 0.25 * (below - above) * shift
    times = t[i] + shift * (t[i + 1] - t[i])
    keep = peak > 0
    if keep.sum() < 3:
        raise ValueError(f"fewer than three positive peaks after t = {after:g}: run longer")
    return float(np.polyfit(times[keep], np.log(peak[keep]), 1)[0])
