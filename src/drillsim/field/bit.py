"""The drag bit and the rock: the bit-rock interface laws of the model.

The laws are those of Detournay & Defourny (1992, *Int. J. Rock Mech. Min. Sci.*
29(1), 13-23), integrated over an idealised bit of ``n`` radial blades as in the
paper (section 2.1, (2.5) and (2.8)): on one blade facing a depth of cut ``d_n``
with a wearflat of width ``l_n``,

- cutting: ``W_c = n a zeta eps d_n``, ``T_c = n a^2 eps d_n / 2`` (2.5);
- friction, while the wearflats are in contact (the bit moving down):
  ``W_f = n a l_n sigma``, ``T_f = n a^2 gamma mu l_n sigma / 2`` (2.8).

``eps`` is the intrinsic specific energy of the rock (the least energy that
destroys a unit volume of it), ``zeta`` the ratio of the normal to the tangential
cutting force, ``sigma`` the contact stress under the wearflats (of the order
of ``eps``, the paper says, after single-cutter experiments), ``mu`` the
wearflat-rock friction coefficient and ``gamma`` a number that carries the
orientation and distribution of the wearflats over the bit profile (Detournay,
Richard & Shepherd 2008, *Int. J. Rock Mech. Min. Sci.* 45(8), 1347-1360,
identify these constants from drilling experiments).  ``beta = mu gamma zeta`` is the
bit-geometry group of the model.
"""

from __future__ import annotations

import dataclasses

from .._validation import check_count, check_range
from .groups import MAX_BLADES, RANGES

__all__ = ["Bit", "Rock"]


def _ranged(obj, name, key=None):
    low, high, unit = RANGES[key or name]
    object.__setattr__(obj, name, check_range(name, getattr(obj, name), low, high, unit))


@dataclasses.dataclass(frozen=True)
class Bit:
    """A drag (PDC) bit as the model sees it.

    Parameters
    ----------
    radius : float
        ``a`` [m] (half the bit size: an 8 1/2 in bit has ``a = 0.10795`` m).
    blades : int
        ``n``, the number of blades.
    wearflat_length : float
        ``l_n``, the wearflat width of one blade [m] (0 for a sharp bit).
    contact_stress : float
        ``sigma`` [Pa].
    friction_coefficient : float
        ``mu``, wearflat-rock friction coefficient.
    gamma : float
        Wearflat orientation and distribution factor.
    mass, inertia : float
        The bit's own mass [kg] and inertia [kg m^2], added to the BHA's (default 0).
    """

    radius: float
    blades: int
    wearflat_length: float
    contact_stress: float
    friction_coefficient: float
    gamma: float
    mass: float = 0.0
    inertia: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "blades", check_count("blades", self.blades, MAX_BLADES))
        for name in ("radius", "wearflat_length", "contact_stress", "friction_coefficient",
                     "gamma"):
            _ranged(self, name)
        object.__setattr__(self, "mass", check_range("mass", self.mass, 0.0, 1e5, "kg"))
        object.__setattr__(self, "inertia", check_range("inertia", self.inertia, 0.0, 1e4,
                                                        "kg m^2"))

    @property
    def wearflat_force(self) -> float:
        """``W_f = n a l_n sigma`` [N], the weight carried by the wearflats (2.8).

        Below it the bit does not drill (``W0 <= lam``)."""
        return self.blades * self.radius * self.wearflat_length * self.contact_stress

    def replace(self, **changes) -> "Bit":
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)


@dataclasses.dataclass(frozen=True)
class Rock:
    """The rock as the cutting law sees it.

    Parameters
    ----------
    specific_energy : float
        ``eps``, intrinsic specific energy [Pa].
    zeta : float
        Ratio of the normal to the tangential cutting force.
    """

    specific_energy: float
    zeta: float

    def __post_init__(self):
        _ranged(self, "specific_energy")
        _ranged(self, "zeta")

    def replace(self, **changes) -> "Rock":
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)
