r"""Stability of the full model's nominal equilibrium: the linearisation of (2.10)-(2.12).

About nominal drilling :math:`u = \dot u = \varphi = \dot\varphi = 0` the bit slips
downward (:math:`\dot X = v_o > 0`) and the wearflat is in contact (:math:`g = 0`), so near
it (2.10)-(2.11) read, with :math:`n\Delta = \delta - (\mathcal{W}_o - \lambda)`
(``docs/model.md``, ``docs/numerics.md``),

.. math::

    \ddot u &= -\psi\, n\Delta, \\
    \ddot\varphi &= -\varphi - n\Delta, \\
    n\Delta &= n\,[u(\tau) - u(\tau - \tau_n)] + n v_o (\tau_n - \tau_{no}).

The delay is state dependent: by the angle condition (2.12),
:math:`\omega_o\tau_n + \varphi(\tau) - \varphi(\tau - \tau_n) = 2\pi/n`, so to first order
:math:`v_o(\tau_n - \tau_{no}) = -\kappa\,[\varphi(\tau) - \varphi(\tau - \tau_{no})]` with
:math:`\kappa = v_o/\omega_o`, while moving the delayed point of :math:`u` is of second
order.  The linearisation is the delay equation with the constant delay :math:`\tau_{no}`

.. math::

    n\Delta = n\,[u(\tau) - u(\tau - \tau_{no})]
    - n\kappa\,[\varphi(\tau) - \varphi(\tau - \tau_{no})],

and :math:`e^{s\tau}` solves it iff :math:`s` is a root of

.. math::

    \chi(s) = s^4 + s^2\,(1 + nE(\psi - \kappa)) + \psi n E, \qquad E = 1 - e^{-s\tau_{no}}.

(:math:`\det(sI - A_0 - A_1 e^{-s\tau_{no}})` for the matrices of :func:`linearisation`,
which the tests check.)  :math:`\chi(0) = 0` for every parameter: that root is the
translation :math:`u \to u + \text{const}` the model does not see (as for (4.7),
``docs/model.md``), and is left out.  The roots come in two families:

* the *axial* ones, near the roots of (4.7) in the stretched time :math:`s/\sqrt{n\psi}`
  (:math:`\chi/(n\psi) \to s_b^2 + 1 - e^{-s_b\bar\tau_{no}}` as :math:`\psi` grows): the
  first pair crosses into the right half-plane where the fast subsystem's equilibrium
  loses stability, near :math:`\omega_o^s = 2\sqrt{2\psi/n}` (section 4.3);
* the *torsional* pair near :math:`s = \pm i`.  Expanding :math:`\chi` about :math:`s = i`
  for large :math:`n\psi\tau_{no}` gives the shift :math:`\kappa/(2n\psi^2\tau_{no})`, i.e.
  the growth rate :math:`\omega_o(\mathcal{W}_o - \lambda)/(8\pi^2\psi^2) > 0`: through the
  angle condition the torsional mode has a small *negative* damping for every
  :math:`\omega_o` -- where the reduced model (5.7) above :math:`\omega_o^s` has none
  (:math:`G_a' = 0`, the marginal quasi-limit cycle of section 5.4).  So in the full model
  the equilibrium is never stable; above :math:`\omega_o^s` it is unstable only through
  this slow pair (Figure 15's "slow amplification").

The roots are computed as for (4.7) in :mod:`drillsim.axial.stability`: a Chebyshev
collocation of the infinitesimal generator of the delay equation on ``[-tau_n0, 0]``,
whose rightmost eigenvalues converge spectrally to the rightmost roots, each eigenvalue
refined by Newton's method on ``chi`` itself (a root is kept only if Newton converged to
it), with the number of nodes raised until every root to the right of the last one
returned is resolved.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np
import scipy.optimize

from .._display import Display, Quantity
from .. import _validation as V
from ..params import Params
from ..spectral import generator_eigenvalues
from ..string import linear as string_linear

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..string.system import StringSystem

__all__ = ["linearisation", "characteristic_function", "characteristic_roots",
           "torsional_root", "torsional_growth_estimate", "EquilibriumStability", "stability",
           "axial_threshold"]

_NODE_MARGIN = 16
_MAX_NODES = 1024
_NEWTON_STEPS = 60
_STEP_TOL = 1e-12      # last Newton step, relative to 1 + |s|
_RESIDUAL_TOL = 1e-9   # |chi(s)| relative to the size of its terms
_DUPLICATE_TOL = 1e-8
_ZERO_ROOT_TOL = 1e-7
_REAL_TOL = 1e-10


def _check_params(params):
    if not isinstance(params, Params):
        raise ValueError(f"params must be a drillsim.Params, got {type(params).__name__}")
    if not params.drilling:
        raise ValueError(f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill, "
                         "there is no nominal drilling equilibrium to linearise about")


def linearisation(params: Params) -> tuple:
    """The linearisation of (2.10)-(2.12) about nominal drilling.

    Returns
    -------
    A0, A1 : ndarray, shape (4, 4)
        ``x' = A0 x(tau) + A1 x(tau - tau_n0)`` for ``x = (u, u', phi, phi')``.
    tau : float
        The delay ``tau_n0 = 2 pi / (n omega0)``.
    """
    _check_params(params)
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    now = np.array([[0.0, 1.0, 0.0, 0.0],
                    [-psi * n, 0.0, psi * n * kappa, 0.0],
                    [0.0, 0.0, 0.0, 1.0],
                    [-n, 0.0, n * kappa - 1.0, 0.0]])
    delayed = np.zeros((4, 4))
    delayed[1, 0], delayed[1, 2] = psi * n, -psi * n * kappa
    delayed[3, 0], delayed[3, 2] = n, -n * kappa
    return now, delayed, params.tau_n0


def _terms(s, params):
    n, psi, kappa, tau = params.n, params.psi, params.v0 / params.omega0, params.tau_n0
    E = -np.expm1(-s * tau)
    dE = tau * np.exp(-s * tau)
    return n, psi, kappa, E, dE


def characteristic_function(s: complex | np.ndarray, params: Params) -> complex | np.ndarray:
    """``chi(s) = s^4 + s^2 (1 + n E (psi - kappa)) + psi n E``, ``E = 1 - exp(-s tau_n0)``.

    Parameters
    ----------
    s : complex or array_like of complex
    params : Params

    Returns
    -------
    complex or ndarray of complex
    """
    _check_params(params)
    s = np.asarray(s, dtype=complex)
    n, psi, kappa, E, _ = _terms(s, params)
    return s ** 4 + s ** 2 * (1.0 + n * E * (psi - kappa)) + psi * n * E


def _newton(start, params):
    """Newton's method on ``chi`` from each start; returns the roots and a converged mask."""
    s = np.array(start, dtype=complex)
    step = np.full(s.shape, np.inf)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for _ in range(_NEWTON_STEPS):
            n, psi, kappa, E, dE = _terms(s, params)
            value = s ** 4 + s ** 2 * (1.0 + n * E * (psi - kappa)) + psi * n * E
            slope = (4.0 * s ** 3 + 2.0 * s * (1.0 + n * E * (psi - kappa))
                     + s ** 2 * n * dE * (psi - kappa) + psi * n * dE)
            step = value / slope
            s = s - step
        n, psi, kappa, E, _ = _terms(s, params)
        size = np.abs(s) ** 4 + np.abs(s) ** 2 * (1.0 + n * np.abs(E) * abs(psi - kappa)) \
            + psi * n * np.abs(E) + 1.0
        residual = np.abs(s ** 4 + s ** 2 * (1.0 + n * E * (psi - kappa)) + psi * n * E)
        converged = (np.isfinite(s) & (np.abs(step) <= _STEP_TOL * (1.0 + np.abs(s)))
                     & (residual <= _RESIDUAL_TOL * size))
    return s, converged


def _radius(params, sigma):
    """``|s|`` of every root with ``Re s >= sigma`` is at most this (from ``|E| <= 1 + exp(-sigma tau)``)."""
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    e = 1.0 + math.exp(min(-sigma * params.tau_n0, 700.0))
    b = 1.0 + n * e * abs(psi - kappa)
    c = psi * n * e
    return math.sqrt(0.5 * (b + math.sqrt(b * b + 4.0 * c)))


def _found_roots(params, nodes):
    now, delayed, tau = linearisation(params)
    eigenvalues = generator_eigenvalues(now, delayed, tau, nodes)
    roots, converged = _newton(eigenvalues[eigenvalues.imag >= 0], params)
    scale = 1.0 + math.sqrt(params.n * params.psi)
    roots = roots[converged & (np.abs(roots) > _ZERO_ROOT_TOL * scale)]
    roots = np.where(roots.imag < 0, np.conj(roots), roots)
    real = np.abs(roots.imag) <= _REAL_TOL * np.abs(roots)
    roots[real] = roots[real].real
    close = np.abs(roots[:, None] - roots[None, :]) <= _DUPLICATE_TOL * (1.0 + np.abs(roots))
    roots = roots[~np.tril(close, k=-1).any(axis=1)]
    pairs = np.concatenate([roots, np.conj(roots[roots.imag > 0])])
    return pairs[np.lexsort((-pairs.imag, -pairs.real))]


def characteristic_roots(params: Params, count: int = 8) -> np.ndarray:
    """The rightmost roots of ``chi`` other than ``s = 0``, by decreasing real part.

    Parameters
    ----------
    params : Params
    count : int
        How many roots to return (conjugates listed next to each other, the one with
        positive imaginary part first).

    Raises
    ------
    ValueError
        If ``params`` is not drilling, or ``count`` is not a positive integer.
    RuntimeError
        If more than 1024 collocation nodes would be needed.
    """
    _check_params(params)
    count = V.positive_int("count", count)
    nodes = int(math.ceil(_radius(params, 0.0) * params.tau_n0)) + _NODE_MARGIN
    while nodes <= _MAX_NODES:
        roots = _found_roots(params, nodes)
        if roots.size < count:
            nodes *= 2
            continue
        needed = int(math.ceil(_radius(params, roots[count - 1].real) * params.tau_n0)) \
            + _NODE_MARGIN
        if nodes >= needed:
            return roots[:count]
        nodes = needed
    raise RuntimeError(f"characteristic_roots needs more than {_MAX_NODES} collocation nodes")


def torsional_root(params: Params) -> complex:
    """The root of the torsional pair (positive imaginary part), by Newton's method from ``s = i``."""
    _check_params(params)
    root, converged = _newton(np.array([1j]), params)
    if not converged[0]:
        raise RuntimeError("Newton's method from s = i did not converge to the torsional root")
    return complex(root[0])


def torsional_growth_estimate(params: Params) -> float:
    """The asymptotic growth rate of the torsional pair, ``omega0 (W0 - lam) / (8 pi^2 psi^2)``.

    The first term of the expansion of ``chi`` about ``s = i`` in ``1 / (n psi tau_n0)``
    (see the module docstring); positive whenever the bit drills.
    """
    _check_params(params)
    return params.omega0 * (params.W0 - params.lam) / (8.0 * math.pi ** 2 * params.psi ** 2)


@dataclasses.dataclass(frozen=True, repr=False)
class EquilibriumStability(Display):
    """The stability of the full model's nominal equilibrium.

    Attributes
    ----------
    verdict : str
        ``"stable"`` (every root but 0 in the open left half-plane) or ``"unstable"``.
    abscissa : float
        The largest real part of the roots (0 excluded).
    axial : complex
        The rightmost root of the axial family (every root but the torsional pair).
    torsional : complex
        The torsional root near ``i``.
    roots : ndarray of complex
        The rightmost roots.
    reason : str
        One line saying which family decides.
    """

    verdict: str
    abscissa: float
    axial: complex
    torsional: complex
    roots: np.ndarray
    reason: str

    QUANTITIES = {
        "verdict": Quantity("", "stability of nominal drilling"),
        "abscissa": Quantity("1", "largest real part of the roots (0 excluded)"),
        "axial": Quantity("1", "rightmost root of the axial family"),
        "torsional": Quantity("1", "torsional root near i"),
        "reason": Quantity("", "which family decides"),
        "roots": Quantity("1", "rightmost characteristic roots", ("root",)),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The rightmost roots in the complex plane, the imaginary axis drawn; returns the
        :class:`matplotlib.figure.Figure`."""
        from ..drawing.results import plot_roots

        return plot_roots(self.roots, f"{self.verdict}: abscissa {self.abscissa:.4g}", fig)


def stability(params: Params, count: int = 8,
              string: StringSystem | None = None) -> EquilibriumStability:
    """The stability of nominal drilling in the full model (2.10)-(2.12).

    With ``string`` (a :class:`~drillsim.string.StringSystem`, the stiff top) the bit on
    that reduced string: the roots of :func:`drillsim.string.linear.characteristic_roots`,
    the torsional root its first torsional mode's
    (:func:`drillsim.string.linear.torsional_root`), and ``axial`` the rightmost of the
    others (the axial pair, or a higher mode of the string if that is further right).
    """
    if string is None:
        roots = characteristic_roots(params, count)
        torsional = torsional_root(params)
    else:
        roots = string_linear.characteristic_roots(params, string, count)
        torsional = string_linear.torsional_root(params, string)
    axial = [r for r in roots if min(abs(r - torsional), abs(r - np.conj(torsional)))
             > _DUPLICATE_TOL * (1.0 + abs(r))]
    axial = axial[0] if axial else complex("nan")
    abscissa = float(roots[0].real)
    verdict = "stable" if abscissa < 0.0 else "unstable"
    parts = []
    if axial.real >= 0.0:
        parts.append(f"the axial pair is unstable (Re {axial.real:.4g}, omega0 = "
                     f"{params.omega0:g} < its crossing near omega_s = {params.omega_s:.4g})")
    else:
        parts.append(f"the axial pair is stable (Re {axial.real:.4g})")
    parts.append(f"the torsional pair {'grows' if torsional.real > 0 else 'decays'} like "
                 f"exp({torsional.real:.4g} tau)")
    return EquilibriumStability(verdict=verdict, abscissa=abscissa, axial=complex(axial),
                                torsional=torsional, roots=roots, reason="; ".join(parts))


def axial_threshold(params: Params, bracket: tuple[float, float] | None = None,
                    string: StringSystem | None = None) -> float:
    """The rotary speed where the axial pair crosses the imaginary axis.

    Parameters
    ----------
    params : Params
        All groups but ``omega0`` are used.
    bracket : (float, float), optional
        Speeds on either side of the crossing (default ``(0.5, 1.5) omega_s``).
    string : drillsim.string.StringSystem, optional
        The bit on this reduced string (:func:`stability`).

    Returns
    -------
    float
        The ``omega0`` at which the real part of the rightmost axial root is zero (Brent's
        method); compare with the fast subsystem's ``omega_s = 2 sqrt(2 psi / n)``.
    """
    def axial_part(omega):
        return stability(params.replace(omega0=float(omega)), count=4, string=string).axial.real

    lo, hi = (0.5 * params.omega_s, 1.5 * params.omega_s) if bracket is None else bracket
    if axial_part(lo) * axial_part(hi) > 0.0:
        raise ValueError(f"bracket = ({lo:g}, {hi:g}) does not contain the axial crossing")
    return float(scipy.optimize.brentq(axial_part, lo, hi, xtol=1e-12, rtol=1e-13))
