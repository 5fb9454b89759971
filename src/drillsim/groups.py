r"""The dimensionless groups from the lumped field quantities: :func:`physical_groups`.

Below :mod:`drillsim.params`: :meth:`Params.from_physical <drillsim.Params.from_physical>`
and :func:`drillsim.field.from_physical` build their parameters from it.

The definitions are the paper's (section 2, below (2.13), and (2.9)):

==========  =================================================  ===================================
group       definition                                         meaning
==========  =================================================  ===================================
``psi``     :math:`\psi = \zeta\varepsilon a I/(MC)`           drill-string design
``beta``    :math:`\beta = \mu\gamma\zeta`                     bit geometry
``lam``     :math:`\lambda = n a^2 \ell_n \sigma/(2\zeta C)`   bluntness (wearflat contact force)
``W0``      :math:`\mathcal{W}_o = a W_o/(2\zeta C)`           weight on bit
``omega0``  :math:`\omega_o = \Omega_o\sqrt{I/C}`              imposed rotary speed
==========  =================================================  ===================================

with the scales of :class:`~drillsim.scales.PhysicalScales`: time :math:`\sqrt{I/C}`,
length :math:`L_* = 2C/(\varepsilon a^2)`, force :math:`2\zeta C/a`, torque :math:`C`.

Every input of :func:`drillsim.field.from_physical` has a valid range (:data:`RANGES`):
generous bounds, from a laboratory rig to the largest field rigs with decades of margin,
chosen so that every group and every scale computed from values inside them is a finite
positive number (zero where the input may be zero).  A value outside is refused
with its own name and range, before anything is computed.
"""

from __future__ import annotations

import math

from ._validation import check_count, check_range
from .scales import PhysicalScales

__all__ = ["physical_groups", "RANGES", "MAX_BLADES"]

#: Most blades a bit may have in :func:`drillsim.field.from_physical`.
MAX_BLADES = 1000

#: Valid range ``(low, high, unit)`` of each input of :func:`drillsim.field.from_physical`,
#: both ends included.
RANGES = {
    "inertia": (1e-6, 1e8, "kg m^2"),
    "stiffness": (1e-3, 1e10, "N m/rad"),
    "mass": (1e-3, 1e8, "kg"),
    "radius": (1e-3, 10.0, "m"),
    "specific_energy": (1e3, 1e11, "Pa"),
    "zeta": (1e-3, 1e2, ""),
    "contact_stress": (0.0, 1e11, "Pa"),
    "wearflat_length": (0.0, 1.0, "m"),
    "friction_coefficient": (0.0, 10.0, ""),
    "gamma": (0.0, 10.0, ""),
    "weight_on_bit": (0.0, 1e8, "N"),
    "rpm": (1e-6, 1e5, "rev/min"),
    "rotary_speed": (1e-7, 1e4, "rad/s"),
}


def _in_range(name, value):
    return check_range(name, value, *RANGES[name])


def physical_groups(*, n: int, inertia: float, stiffness: float, mass: float, radius: float,
                  specific_energy: float, zeta: float, contact_stress: float,
                  wearflat_length: float, friction_coefficient: float, gamma: float,
                  weight_on_bit: float, rpm: float | None = None,
                  rotary_speed: float | None = None) -> tuple[dict, PhysicalScales]:
    """The six groups and the physical scales of the lumped field quantities (SI units).

    The keywords, their ranges (:data:`RANGES`) and the formulas are those of
    :func:`drillsim.field.from_physical`, which returns the
    :class:`~drillsim.Params` of what this returns.

    Returns
    -------
    groups : dict
        ``n, psi, beta, lam, W0, omega0`` (below (2.13)).
    scales : PhysicalScales
        Time ``sqrt(I/C)``, length ``L_*``, force ``2 zeta C/a``, torque ``C``, radius ``a``.

    Raises
    ------
    ValueError
        Naming the first input outside its range in :data:`RANGES` (or ``n``).
    """
    if (rpm is None) == (rotary_speed is None):
        raise ValueError("give exactly one of rpm (rev/min) and rotary_speed (rad/s)")
    n = check_count("n", n, MAX_BLADES)
    v = {name: _in_range(name, value) for name, value in dict(
        inertia=inertia, stiffness=stiffness, mass=mass, radius=radius,
        specific_energy=specific_energy, zeta=zeta, contact_stress=contact_stress,
        wearflat_length=wearflat_length, friction_coefficient=friction_coefficient,
        gamma=gamma, weight_on_bit=weight_on_bit).items()}
    omega = (_in_range("rpm", rpm) * (2.0 * math.pi) / 60.0 if rpm is not None
             else _in_range("rotary_speed", rotary_speed))
    I, C, M, a = v["inertia"], v["stiffness"], v["mass"], v["radius"]
    eps, zeta = v["specific_energy"], v["zeta"]
    time = math.sqrt(I / C)
    scales = PhysicalScales(time=time, length=2.0 * C / (eps * a * a),
                            force=2.0 * zeta * C / a, torque=C, radius=a)
    return dict(
        n=n,
        psi=zeta * eps * a * I / (M * C),
        beta=v["friction_coefficient"] * v["gamma"] * zeta,
        lam=n * a * a * v["wearflat_length"] * v["contact_stress"] / (2.0 * zeta * C),
        W0=a * v["weight_on_bit"] / (2.0 * zeta * C),
        omega0=omega * time,
    ), scales
