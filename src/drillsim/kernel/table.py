"""Uniform cubic-Hermite tables in the kernel: the imposed functions and the reduced law.

A table ``tab`` holds values and slopes on the uniform grid ``x0 + j dx``
(``p[P_TX0]``, ``p[P_TDX]``); it is built by :mod:`drillsim.tables`, whose numpy
interpolation is the same cubic Hermite.
"""

from .. import history as hb
from .._jit import njit_inline
from .layout import P_TDX, P_TX0

__all__ = ["table"]


@njit_inline
def table(tab, p, x):
    """Value and slope at ``x`` of the uniform cubic-Hermite table ``tab`` (clamped)."""
    m = tab.shape[0]
    dx = p[P_TDX]
    r = (x - p[P_TX0]) / dx
    if r <= 0.0:
        return tab[0, 0], tab[0, 1]
    if r >= m - 1:
        return tab[m - 1, 0], tab[m - 1, 1]
    j = int(r)
    s = r - j
    return (hb.hermite(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s),
            hb.hermite_slope(tab[j, 0], tab[j + 1, 0], tab[j, 1], tab[j + 1, 1], dx, s))
