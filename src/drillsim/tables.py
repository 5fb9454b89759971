"""Uniform cubic-Hermite tables: how callables reach the compiled kernel.

An imposed bit speed ``f(tau)``, an imposed delay ``h(tau)`` or a friction law
``<g>(omega)`` is a Python callable, which the compiled kernel cannot call.  It
is sampled once on a uniform grid, its slopes are taken from the callable's
derivative when one is given and otherwise from fourth-order finite
differences, and the kernel interpolates the table by cubic Hermite
(:func:`drillsim.kernel.table.table`).  Interpolation and slopes are both
``O(dx^4)``, the order of the integrator, so a table does not cap the order.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V

if TYPE_CHECKING:
    from collections.abc import Callable
    from numpy.typing import ArrayLike

__all__ = ["HermiteTable", "hermite_table", "slopes_from_samples"]


class HermiteTable:
    """A sampled function: ``values`` and ``slopes`` on ``x0 + dx * arange(m)``."""

    def __init__(self, x0: float, dx: float, values: np.ndarray, slopes: np.ndarray) -> None:
        self.x0 = float(x0)
        self.dx = float(dx)
        self.data = np.column_stack([values, slopes]).astype(np.float64)

    @property
    def x(self) -> np.ndarray:
        return self.x0 + self.dx * np.arange(self.data.shape[0])

    def __call__(self, x: ArrayLike) -> np.ndarray:
        """The interpolant at ``x`` (an array), clamped at the ends as the kernel does.

        The same cubic Hermite as :func:`drillsim.kernel.table.table`, in numpy.
        """
        x = np.asarray(x, dtype=float)
        m = self.data.shape[0]
        r = (x - self.x0) / self.dx
        j = np.clip(np.floor(r).astype(np.int64), 0, m - 2)
        s = np.clip(r - j, 0.0, 1.0)
        y0, y1 = self.data[j, 0], self.data[j + 1, 0]
        m0, m1 = self.data[j, 1] * self.dx, self.data[j + 1, 1] * self.dx
        s2, s3 = s * s, s * s * s
        return ((2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 + (3 * s2 - 2 * s3) * y1
                + (s3 - s2) * m1)


def slopes_from_samples(values: np.ndarray, dx: float) -> np.ndarray:
    """Fourth-order finite-difference slopes of uniformly spaced samples (at least 5)."""
    f = np.asarray(values, dtype=float)
    if f.size < 5:
        raise ValueError("a table needs at least 5 samples")
    d = np.empty_like(f)
    d[2:-2] = (f[:-4] - 8.0 * f[1:-3] + 8.0 * f[3:-1] - f[4:]) / 12.0
    d[0] = (-25.0 * f[0] + 48.0 * f[1] - 36.0 * f[2] + 16.0 * f[3] - 3.0 * f[4]) / 12.0
    d[1] = (-3.0 * f[0] - 10.0 * f[1] + 18.0 * f[2] - 6.0 * f[3] + f[4]) / 12.0
    d[-1] = -(-25.0 * f[-1] + 48.0 * f[-2] - 36.0 * f[-3] + 16.0 * f[-4] - 3.0 * f[-5]) / 12.0
    d[-2] = -(-3.0 * f[-1] - 10.0 * f[-2] + 18.0 * f[-3] - 6.0 * f[-4] + f[-5]) / 12.0
    return d / dx


def hermite_table(func: Callable[[np.ndarray], ArrayLike], x0: float, x1: float, dx: float,
                  derivative: Callable[[np.ndarray], ArrayLike] | None = None,
                  name: str = "function") -> HermiteTable:
    """Sample ``func`` on ``[x0, x1]`` at spacing ``<= dx`` into a :class:`HermiteTable`.

    Parameters
    ----------
    func : callable
        Vectorised or scalar function of one variable.
    x0, x1 : float
        Range to cover (``x1 > x0``).
    dx : float
        Largest spacing.
    derivative : callable, optional
        ``func``'s derivative; finite differences of the samples otherwise.
    name : str
        Used in error messages (e.g. ``"rotation"``).
    """
    m = max(int(np.ceil((x1 - x0) / dx)) + 1, 5)
    x = np.linspace(x0, x1, m)
    values = _evaluate(func, x, name)
    if derivative is not None:
        slopes = _evaluate(derivative, x, f"derivative of {name}")
    else:
        slopes = slopes_from_samples(values, x[1] - x[0])
    return HermiteTable(x0, x[1] - x[0], values, slopes)


def _evaluate(func, x, name):
    """``func`` on the grid ``x``: called once on the whole array, else point by point.

    An exception raised by ``func`` propagates unchanged (the first one, when both ways
    fail), as for every user callable in drillsim (:mod:`drillsim._validation`); what it
    returns must be finite real numbers, one per point.
    """
    try:
        raw = func(x)
    except Exception as first:
        try:
            raw = [func(xi) for xi in x]
        except Exception:
            raise first from None
    else:
        if _shape(raw) not in ((), x.shape):      # a scalar function given an array
            try:
                raw = [func(xi) for xi in x]
            except Exception:
                pass                              # the shape is reported below
    values, scalar = V.real_array(f"{name}(tau)", raw,
                                  valid=f"finite values on [{x[0]:g}, {x[-1]:g}]")
    if scalar:
        values = np.full(x.shape, float(values))
    if values.shape != x.shape:
        raise ValueError(f"{name}(tau) must return one value per tau (shape {x.shape} for "
                         f"an array of {x.size} values); got shape {values.shape}")
    return values


def _shape(raw):
    """``np.shape(raw)``, or None for a ragged sequence."""
    try:
        return np.shape(raw)
    except ValueError:
        return None
