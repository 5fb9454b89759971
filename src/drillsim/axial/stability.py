r"""Linear stability of the equilibrium of the fast axial subsystem (section 4).

Near its equilibrium the wearflat is always in contact (:math:`\bar g = 0`) and the
fast system (4.3)-(4.4) is the linear delay equation

.. math::

    w_1'(s) = w_2(s - \bar\tau_n) - w_2(s), \qquad w_2'(s) = w_1(s),

whose characteristic function is (4.7), :math:`P(s) = s^2 + 1 - e^{-s\bar\tau_n}`.
:math:`P(0) = 0` for every delay: that root belongs to the family of equilibria
:math:`(0, w_2)` that the initial condition (4.6) fixes, so it says nothing about
stability and is left out here (``docs/model.md`` and ``docs/errata.md``).  The equilibrium is
exponentially stable iff every other root has a negative real part, which holds
for :math:`\bar\tau_n < \pi/\sqrt{2}` (:data:`CRITICAL_DELAY`).

The roots are computed by a Chebyshev collocation of the infinitesimal
generator of the delay equation (a matrix eigenvalue problem whose rightmost
eigenvalues converge spectrally to the rightmost roots), each eigenvalue is
refined by Newton's method on ``P`` itself, and the number of collocation nodes
is raised until every root to the right of the last one returned is resolved.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike
import scipy.optimize

from .. import _validation as V
from .._display import Display, Quantity
from ..spectral import generator_eigenvalues

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "CRITICAL_DELAY",
    "CriticalDelay",
    "characteristic_function",
    "characteristic_roots",
    "spectral_abscissa",
    "is_equilibrium_stable",
    "critical_delay",
]

#: Exact first delay at which a pair of roots of (4.7) crosses the imaginary
#: axis: :math:`s = i w` gives :math:`|1 - w^2| = 1` and :math:`w \bar\tau_n = \pi`, so
#: :math:`w = \sqrt{2}` and :math:`\bar\tau_n = \pi/\sqrt{2}` (section 4).
#: :func:`critical_delay` finds it numerically.
CRITICAL_DELAY = math.pi / math.sqrt(2.0)

# Collocation nodes: Chebyshev collocation resolves an eigenvalue s when |s| tb_n is
# below about 1.3 times the number of nodes; asking N >= R tb_n + _NODE_MARGIN for
# every root within the radius R leaves a margin of at least 30 %.
_NODE_MARGIN = 16
_MAX_NODES = 1024
_INITIAL_RADIUS = 2.0
_NEWTON_STEPS = 50
_NEWTON_STEP_TOL = 1e-12   # last Newton step, relative to 1 + |s|
_RESIDUAL_TOL = 1e-10      # |P(s)| of an accepted root, relative to 1 + |s|^2
_DUPLICATE_TOL = 1e-9      # two roots closer than this times 1 + |s| are the same
_ZERO_ROOT_TOL = 1e-8      # |s| below this times min(1, tb_n, 1/tb_n) is the root s = 0
_REAL_ROOT_TOL = 1e-10     # |Im s| below this times |s| is a real root
#: Largest delay for which even the first collocation fits in ``_MAX_NODES`` nodes.
TB_N_MAX = (_MAX_NODES - _NODE_MARGIN) / _INITIAL_RADIUS
_SCAN_STEP = 0.05          # delay step of the scan that brackets the first crossing
_SCAN_END = 20.0


def _check_delay(tb_n):
    return V.real("tb_n", tb_n, gt=0)


@dataclasses.dataclass(frozen=True, repr=False)
class CriticalDelay(Display):
    """First crossing of the imaginary axis by roots of (4.7).

    Attributes
    ----------
    delay : float
        The stretched delay ``tb_n`` at which the crossing happens.
    frequency : float
        The crossing frequency ``w > 0``: the roots are ``s = +/- i w`` there.
    """

    delay: float
    frequency: float

    QUANTITIES = {
        "delay": Quantity("1", "stretched delay tb_n of the first crossing"),
        "frequency": Quantity("1", "crossing frequency w (roots s = +/- i w)"),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The crossing roots ``+/- i w`` on the imaginary axis; returns the
        :class:`matplotlib.figure.Figure`."""
        from ..drawing.results import plot_roots

        return plot_roots([1j * self.frequency, -1j * self.frequency],
                          f"roots of (4.7) at the delay {self.delay:.6g}", fig)


def characteristic_function(s: ArrayLike, tb_n: float) -> complex | np.ndarray:
    r"""The characteristic function (4.7), :math:`P(s) = s^2 + 1 - e^{-s\bar\tau_n}`.

    Parameters
    ----------
    s : complex or array_like of complex
        Points of the complex plane.
    tb_n : float
        Stretched delay ``tb_n > 0``.

    Returns
    -------
    complex or ndarray of complex
        ``P(s)``, evaluated as ``s^2 - expm1(-s tb_n)`` so that it stays accurate
        near the root ``s = 0``.
    """
    tb_n = _check_delay(tb_n)
    try:
        values = None if isinstance(s, (str, bytes)) else np.asarray(s)
    except ValueError:          # a ragged sequence
        values = None
    if values is None or values.dtype.kind not in "iufc":
        raise ValueError(f"s must be a complex number or an array of complex numbers, "
                         f"got {s!r}")
    s = values.astype(complex)
    return s * s - np.expm1(-s * tb_n)


#: The linear part of (4.8)-(4.9): w1' = -w2(s) + w2(s - tb_n), w2' = w1(s).
_NOW = np.array([[0.0, -1.0], [1.0, 0.0]])
_DELAYED = np.array([[0.0, 1.0], [0.0, 0.0]])


def _newton(start, tb_n):
    """Newton's method on ``P`` from each start; returns the roots and a converged mask."""
    s = np.array(start, dtype=complex)
    step = np.full(s.shape, np.inf)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for _ in range(_NEWTON_STEPS):
            value = s * s - np.expm1(-s * tb_n)
            slope = 2.0 * s + tb_n * np.exp(-s * tb_n)
            step = value / slope
            s = s - step
        residual = np.abs(s * s - np.expm1(-s * tb_n))
        converged = (np.isfinite(s) & (np.abs(step) <= _NEWTON_STEP_TOL * (1.0 + np.abs(s)))
                     & (residual <= _RESIDUAL_TOL * (1.0 + np.abs(s) ** 2)))
    return s, converged


def _sorted_roots(upper):
    """Both members of each pair, by decreasing real part, positive imaginary part first."""
    complex_upper = upper[upper.imag > 0]
    roots = np.concatenate([upper, np.conj(complex_upper)])
    return roots[np.lexsort((-roots.imag, -roots.real))]


def _found_roots(tb_n, nodes):
    """Distinct nonzero roots of (4.7) reached by Newton from the collocation eigenvalues.

    Every root returned is a root of ``P`` (Newton converged, small residual); an
    eigenvalue from which Newton fails, spurious or unresolved, gives none.
    """
    eigenvalues = generator_eigenvalues(_NOW, _DELAYED, tb_n, nodes)
    roots, converged = _newton(eigenvalues[eigenvalues.imag >= 0], tb_n)
    nonzero = np.abs(roots) > _ZERO_ROOT_TOL * min(1.0, tb_n, 1.0 / tb_n)
    roots = roots[converged & nonzero]
    roots = np.where(roots.imag < 0, np.conj(roots), roots)   # the conjugate is a root too
    real = np.abs(roots.imag) <= _REAL_ROOT_TOL * np.abs(roots)
    roots[real] = _newton(roots[real].real, tb_n)[0]
    close = np.abs(roots[:, None] - roots[None, :]) <= _DUPLICATE_TOL * (1.0 + np.abs(roots))
    repeated = np.tril(close, k=-1).any(axis=1)     # the same root found from an earlier eigenvalue
    return _sorted_roots(roots[~repeated])


def _nodes_for_radius(radius, tb_n):
    return int(math.ceil(radius * tb_n)) + _NODE_MARGIN


def characteristic_roots(tb_n: float, count: int = 10) -> np.ndarray:
    """The rightmost nonzero roots of the characteristic function (4.7).

    Parameters
    ----------
    tb_n : float
        Stretched delay ``tb_n = tau_n sqrt(n psi)``, finite and ``> 0``.
    count : int, optional
        How many roots to return (default 10), ``count >= 1``.

    Returns
    -------
    ndarray of complex, shape (count,)
        Roots of ``P(s) = s^2 + 1 - exp(-s tb_n)`` other than ``s = 0``, sorted by
        decreasing real part.  Conjugate pairs are listed as both members, next
        to each other, the one with positive imaginary part first; real roots
        have an imaginary part of exactly 0.  If ``count`` ends in the middle of a
        pair, the last root is the member with positive imaginary part and its
        conjugate (also a root) is left out.

    Raises
    ------
    ValueError
        If ``tb_n`` is not finite and positive, if ``tb_n > TB_N_MAX`` (504: the
        first collocation alone would need more than 1024 nodes), or if ``count``
        is not a positive integer.
    RuntimeError
        If more than 1024 collocation nodes would be needed: ``tb_n`` of several
        hundreds, a very large ``count``, or a tiny ``tb_n`` (below about ``1e-5``
        for ``count = 10``) whose far roots the collocation cannot resolve; the
        message says which.

    Notes
    -----
    The linear part of (4.3)-(4.4) (slip, ``gb = 0``) is discretised by Chebyshev
    collocation of its infinitesimal generator on ``[-tb_n, 0]``; its
    eigenvalues are refined by Newton's method on ``P``.  A root is kept only
    when Newton converged to it (last step below ``1e-12 (1 + |s|)``, residual
    ``|P(s)|`` below ``1e-10 (1 + |s|^2)``), so spurious eigenvalues of the
    discretisation give no root; duplicates are merged and the root ``s = 0``
    that ``P`` has for every delay is dropped.  The roots found are thus true
    roots, and the only risk is missing one.  Every root with ``Re s >= sigma`` satisfies
    ``|s|^2 <= 1 + exp(-sigma tb_n)``; the number of nodes is raised until all
    roots within that radius, with ``sigma`` the real part of the last root
    returned, are resolved, so no root to its right can be missing.
    """
    tb_n = V.real("tb_n", tb_n, gt=0, le=TB_N_MAX,
                  valid=f"0 < tb_n <= {TB_N_MAX:g} (beyond, the collocation needs more "
                        f"than {_MAX_NODES} nodes)")
    count = V.integer("count", count, ge=1)
    nodes = _nodes_for_radius(_INITIAL_RADIUS, tb_n)
    while nodes <= _MAX_NODES:
        roots = _found_roots(tb_n, nodes)
        if len(roots) < count:
            nodes *= 2
            continue
        exponent = min(-roots[count - 1].real * tb_n, 700.0)
        needed = _nodes_for_radius(math.sqrt(1.0 + math.exp(exponent)), tb_n)
        if nodes >= needed:
            return roots[:count]
        nodes = needed
    if tb_n < 1.0:
        why = ("for a small delay all roots but the first lie far to the left, at |s| of order "
               "ln(1/tb_n)/tb_n, where the collocation loses its accuracy; ask for fewer roots "
               "(count) or use a larger tb_n")
    else:
        why = "for a large delay the roots crowd near the axis; use a smaller tb_n or count"
    raise RuntimeError(f"characteristic_roots(tb_n={tb_n!r}, count={count}) needs more than "
                       f"{_MAX_NODES} collocation nodes: {why}")


def spectral_abscissa(tb_n: float) -> float:
    """Largest real part of the nonzero roots of (4.7).

    Parameters
    ----------
    tb_n : float
        Stretched delay, finite and ``> 0``.

    Returns
    -------
    float
        ``max Re s`` over the roots ``s != 0`` of ``P``: the exponential growth
        (``> 0``) or decay (``< 0``) rate of the linearised fast system.
    """
    return float(characteristic_roots(tb_n, count=1)[0].real)


def is_equilibrium_stable(tb_n: float) -> bool:
    """Whether the equilibrium of the fast system (4.3)-(4.4) is exponentially stable.

    Parameters
    ----------
    tb_n : float
        Stretched delay, finite and ``> 0``.

    Returns
    -------
    bool
        True iff every nonzero root of (4.7) has a negative real part, which the
        paper states holds for ``tb_n < pi / sqrt(2)`` (section 4).
    """
    return spectral_abscissa(tb_n) < 0.0


def critical_delay() -> CriticalDelay:
    """The first delay at which a pair of roots of (4.7) crosses the imaginary axis.

    Returns
    -------
    CriticalDelay
        ``delay`` and crossing ``frequency``; analytically ``pi / sqrt(2)`` and
        ``sqrt(2)`` (:data:`CRITICAL_DELAY`).

    Notes
    -----
    The spectral abscissa (:func:`spectral_abscissa`) is scanned in steps of
    0.05 from ``tb_n = 0.05`` until it becomes non-negative; Brent's method then
    finds its zero, and the frequency is the imaginary part of the rightmost
    root there.
    """
    lower = _SCAN_STEP
    while spectral_abscissa(lower + _SCAN_STEP) < 0.0:
        lower += _SCAN_STEP
        if lower > _SCAN_END:
            raise RuntimeError(f"no crossing found for tb_n <= {_SCAN_END}")
    delay = scipy.optimize.brentq(spectral_abscissa, lower, lower + _SCAN_STEP,
                                  xtol=1e-15, rtol=4 * np.finfo(float).eps)
    frequency = abs(characteristic_roots(delay, count=1)[0].imag)
    return CriticalDelay(delay=float(delay), frequency=float(frequency))
