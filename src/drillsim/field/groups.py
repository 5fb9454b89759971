r"""The dimensionless groups from the lumped field quantities: :func:`from_physical`.

The groups and scales are computed by :func:`drillsim.groups.physical_groups` (below
:mod:`drillsim.params`, so that :meth:`Params.from_physical <drillsim.Params.from_physical>`
needs nothing of the field layer); its module gives the definitions (section 2, below
(2.13), and (2.9)) and the valid range of every input (:data:`RANGES`).
"""

from __future__ import annotations

from ..groups import MAX_BLADES, RANGES, physical_groups
from ..params import Params

__all__ = ["from_physical", "RANGES", "MAX_BLADES"]


def from_physical(*, n: int, inertia: float, stiffness: float, mass: float, radius: float,
                  specific_energy: float, zeta: float, contact_stress: float,
                  wearflat_length: float, friction_coefficient: float, gamma: float,
                  weight_on_bit: float, rpm: float | None = None,
                  rotary_speed: float | None = None) -> Params:
    """Dimensionless groups from the lumped field quantities (SI units).

    Parameters
    ----------
    n : int
        Number of blades, ``1 <= n <= MAX_BLADES``.
    inertia : float
        ``I``, rotational inertia of the bottom-hole assembly and bit [kg m^2].
    stiffness : float
        ``C``, torsional stiffness of the drill string [N m/rad].
    mass : float
        ``M``, mass of the bottom-hole assembly and bit [kg].
    radius : float
        ``a``, bit radius [m].
    specific_energy : float
        ``eps``, intrinsic specific energy of the rock [Pa].
    zeta : float
        Orientation of the cutting force (dimensionless).
    contact_stress : float
        ``sigma``, contact pressure at the wearflat-rock interface [Pa].
    wearflat_length : float
        ``l_n``, wearflat width per blade [m].
    friction_coefficient : float
        ``mu``, wearflat-rock friction coefficient.
    gamma : float
        Wearflat orientation and distribution factor.
    weight_on_bit : float
        ``W_o``, weight on bit [N].
    rpm, rotary_speed : float
        Imposed rotary speed ``Omega_o``, either in revolutions per minute
        (``rpm``) or in rad/s (``rotary_speed``); give exactly one.

    Returns
    -------
    Params
        With :attr:`~drillsim.Params.scales` set, so results convert back.

    Raises
    ------
    ValueError
        Naming the first input outside its range in :data:`RANGES` (or ``n``).

    Notes
    -----
    ``psi = zeta eps a I / (M C)``, ``beta = mu gamma zeta``,
    ``lam = n a^2 l_n sigma / (2 zeta C)``, ``W0 = a W_o / (2 zeta C)``,
    ``omega0 = Omega_o sqrt(I / C)`` (below (2.13)).  ``W0 - lam`` is the nominal
    depth of cut per revolution ``(W_o - W_f) / (a zeta eps)`` of (2.9) in units
    of ``L_*``, with ``W_f = n a l_n sigma`` the wearflat force (2.8).
    """
    groups, scales = physical_groups(
        n=n, inertia=inertia, stiffness=stiffness, mass=mass, radius=radius,
        specific_energy=specific_energy, zeta=zeta, contact_stress=contact_stress,
        wearflat_length=wearflat_length, friction_coefficient=friction_coefficient,
        gamma=gamma, weight_on_bit=weight_on_bit, rpm=rpm, rotary_speed=rotary_speed)
    return Params(**groups, scales=scales)
