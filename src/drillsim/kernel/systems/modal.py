"""The algebra of a reduced line's modes, shared by the torsional string and the axial line.

A Craig-Bampton reduction couples each kept mode to a boundary coordinate (the bit's, the
top's) by an inertial coupling, a slot of the parameter tuple per mode from ``first`` on
(``docs/string.md``, "The bit on the string").
"""

from ..._jit import njit_inline, unrolled
from ..layout import P_S_COUPLING

__all__ = ["coupled", "less"]


@njit_inline
def coupled(p, values, first=P_S_COUPLING):
    """``c.values``: the modes' couplings from slot ``first`` on times ``values`` (the
    torsional string's to the bit by default; the top's ``d`` of :mod:`.driven_string`, the
    axial line's of :mod:`.axial_line`)."""
    total = 0.0
    for j in range(len(values)):
        total += p[first + j] * values[j]
    return total


@unrolled("values[{i}] - p[first + {i}] * factor", length=lambda p, values, first, factor:
          len(values))
def less(p, values, first, factor):
    """``values - factor couplings``, elementwise: ``values[j] - p[first + j] factor`` (the
    modes' accelerations from their forces and the boundary's acceleration)."""
    return tuple([v - p[first + j] * factor for j, v in enumerate(values)])
