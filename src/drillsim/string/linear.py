r"""The bit on the string linearised about nominal drilling: the roots with the delay.

About nominal drilling (the wearflat in contact, the bit turning at ``omega0``) the
paper's axial equation and the string's reduced torsional system
(:class:`~drillsim.string.system.StringSystem`, ``docs/string.md``) read, with the
depth of cut linearised through the angle condition (2.12) as for the lumped model
(:mod:`drillsim.orbits.equilibrium`, ``kappa = v0 / omega0``),

.. math::

    u'' = -\psi\, n\Delta, \qquad M q'' + D q' + K q = -e_{\rm bit}\, n\Delta, \qquad
    n\Delta = n\,[u - u(\tau - \tau_{no})] - n\kappa\,[\varphi - \varphi(\tau - \tau_{no})],

``q = (phi, eta)``.  ``e^{s tau}`` solves it iff ``det Z(s) = 0``,

.. math::

    Z(s) = \begin{pmatrix} s^2 + \psi n E & -\psi n \kappa E\, e_{\rm bit}^T \\
    n E\, e_{\rm bit} & s^2 M + s D + K - n\kappa E\, e_{\rm bit} e_{\rm bit}^T \end{pmatrix},
    \qquad E = 1 - e^{-s \tau_{no}},

which for the paper's string (``M = K = 1``, ``D = 0``) is the lumped model's
``chi(s)``.  :func:`torsional_root` follows the root of the string's first torsional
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
           "torsional_root", "peak_growth_rate"]

_SECANT_STEPS = 60
_SECANT_TOL = 1e-13


def _check(params, system):
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if not params.drilling:
        raise ValueError(f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill, "
                         "there is no nominal drilling to linearise about")
    if not isinstance(system, StringSystem):
        raise ValueError(f"system must be a drillsim.string.StringSystem, got "
                         f"{type(system).__name__}")


def linearisation(params: Params, system: StringSystem) -> tuple:
    """``x' = A0 x(tau) + A1 x(tau - tau_n0)`` for ``x = (u, u', q, q')`` (module docstring).

    Returns
    -------
    A0, A1 : ndarray
        Square, of ``2 m + 4`` rows for ``m`` kept modes.
    tau : float
        The delay ``tau_n0``.
    """
    _check(params, system)
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    M, K, D = system.matrices()
    k = len(M)
    size = 2 + 2 * k
    now, delayed = np.zeros((size, size)), np.zeros((size, size))
    now[0, 1] = 1.0
    now[1, 0], now[1, 2] = -psi * n, psi * n * kappa
    delayed[1, 0], delayed[1, 2] = psi * n, -psi * n * kappa
    now[2:2 + k, 2 + k:] = np.eye(k)
    inverse = np.linalg.inv(M)
    bit = inverse[:, 0]                                  # M^-1 e_bit
    now[2 + k:, 2:2 + k] = -inverse @ K
    now[2 + k:, 2 + k:] = -inverse @ D
    now[2 + k:, 0] -= n * bit
    now[2 + k:, 2] += n * kappa * bit
    delayed[2 + k:, 0] += n * bit
    delayed[2 + k:, 2] -= n * kappa * bit
    return now, delayed, params.tau_n0


def characteristic_matrix(s: complex, params: Params, system: StringSystem) -> np.ndarray:
    """``Z(s)`` of the module docstring, shape ``(m + 2, m + 2)``."""
    _check(params, system)
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    E = -np.expm1(-s * params.tau_n0)
    M, K, D = system.matrices()
    k = len(M)
    Z = np.zeros((k + 1, k + 1), dtype=complex)
    Z[0, 0] = s * s + psi * n * E
    Z[0, 1] = -psi * n * kappa * E
    Z[1, 0] = n * E
    Z[1:, 1:] = s * s * M + s * D + K
    Z[1, 1] -= n * kappa * E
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
    a, b = 1j * first, 1j * first * (1.0 + 1e-3)
    fa, fb = (characteristic_function(x, params, system) for x in (a, b))
    for _ in range(_SECANT_STEPS):
        if fb == fa:
            break
        c = b - fb * (b - a) / (fb - fa)
        a, fa = b, fb
        b, fb = c, characteristic_function(c, params, system)
        if abs(b - a) <= _SECANT_TOL * (1.0 + abs(b)):
            return complex(b)
    raise RuntimeError("the secant method from the first torsional frequency did not converge")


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
