r"""The bit-rock contact law for analyses: numpy over arrays of samples.

The numpy counterpart of :mod:`drillsim.kernel.contact` (the one home of the law in the
integrator), for every analysis that needs the friction or the forces on the bit from
states it holds (recorded samples, orbit profiles, linearisations) instead of writing
the formula again.  ``tests/test_contact.py`` checks that both give the same numbers.

In the kernel's deviation variables (``docs/model.md``): :math:`n\Delta` (``nD``) is the
excess of the depth of cut over its nominal value :math:`\mathcal{W}_o - \lambda`;
:math:`g = 1 - c` the lost share of the wearflat contact force (2.13), (2.16).

Examples
--------
>>> import drillsim
>>> from drillsim.events import Mode
>>> p = drillsim.Params.preset("fig11")
>>> forces = bit_forces(Mode.AXIAL_STICK, 0.5 * p.lam, p)
>>> float(forces.g), float(forces.wob) == p.W0
(0.5, True)
"""

from __future__ import annotations

import typing

import numpy as np

from .events import Mode

if typing.TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from .params import Params

__all__ = ["BitForces", "friction_g", "forces", "bit_forces", "averaged_forces",
           "axial_mode_at_rest", "stick_reaction", "averaged_reaction", "nominal_torque"]


class BitForces(typing.NamedTuple):
    """The contact's quantities (arrays, or floats for scalar input).

    Attributes
    ----------
    g : ndarray
        ``g = 1 - c``, the lost share of the wearflat contact force.
    delta : ndarray
        The depth of cut ``W0 - lam + n Delta`` (2.19).
    wob : ndarray
        The weight on bit ``delta + lam (1 - g)``.
    torque : ndarray
        The torque on bit ``delta + beta lam (1 - g)``.
    """

    g: np.ndarray
    delta: np.ndarray
    wob: np.ndarray
    torque: np.ndarray


def friction_g(mode: ArrayLike, nD: ArrayLike, lam: float) -> np.ndarray:
    """``g`` in each mode: 0 slipping down, 1 slipping up, ``clip(n Delta / lam, 0, 1)`` in
    axial stick (2.13)-(2.16); a torsionally stuck bit is held axially as in axial stick.

    Parameters
    ----------
    mode : array_like of int
        Filippov modes (:class:`~drillsim.events.Mode`).
    nD : array_like
        ``n Delta`` at the same samples.
    lam : float
        The wearflat group ``lam``.
    """
    mode = np.asarray(mode)
    nD = np.asarray(nD, dtype=float)
    stuck = np.clip(nD / lam, 0.0, 1.0) if lam > 0.0 else np.zeros_like(nD)
    return np.where(mode == Mode.SLIP_DOWN, 0.0, np.where(mode == Mode.SLIP_UP, 1.0, stuck))


def forces(g: ArrayLike, nD: ArrayLike, params: Params) -> BitForces:
    """The forces on the bit (:class:`BitForces`) for a friction ``g`` and ``n Delta``.

    Linear in both, so it holds for their time averages too (a run's mean weight and
    torque on bit from its mean ``g`` and mean ``n Delta``).
    """
    g = np.asarray(g, dtype=float)
    lam = params.lam
    delta = (params.W0 - lam) + np.asarray(nD, dtype=float)
    return BitForces(g, delta, delta + lam * (1.0 - g), delta + params.beta * lam * (1.0 - g))


def bit_forces(mode: ArrayLike, nD: ArrayLike, params: Params) -> BitForces:
    """The friction and the forces on the bit (:class:`BitForces`) of states ``(mode, n Delta)``."""
    return forces(friction_g(mode, nD, params.lam), nD, params)


def averaged_forces(gbar: ArrayLike, params: Params) -> BitForces:
    r"""The contact of the reduced model (5.7), averaged over a cycle, for :math:`\langle g\rangle`.

    :math:`\langle\delta\rangle = \mathcal{W}_o - \lambda(1 - \langle g\rangle)` (5.2), the
    weight on bit :math:`\mathcal{W}_o` and the torque on bit
    :math:`\mathcal{W}_o - (1 - \beta)\lambda(1 - \langle g\rangle)
    = T_o + (1 - \beta)\lambda\langle g\rangle`.
    """
    gbar = np.asarray(gbar, dtype=float)
    lam, W0 = params.lam, params.W0
    return BitForces(gbar, W0 - lam * (1.0 - gbar), np.full_like(gbar, W0),
                     W0 - (1.0 - params.beta) * lam * (1.0 - gbar))


def averaged_reaction(gbar: ArrayLike, params: Params) -> np.ndarray:
    r"""The reduced model's contact term :math:`-(1 - \beta)\lambda\langle g\rangle` of (5.7);
    at :math:`\langle g\rangle(0)` the reaction frozen through a torsional stick."""
    return -(1.0 - params.beta) * params.lam * np.asarray(gbar, dtype=float)


def axial_mode_at_rest(nD: ArrayLike, lam: float) -> np.ndarray:
    r"""The mode of a bit at :math:`\dot X = 0`: axial stick inside the bounds (2.15)
    :math:`0 \le n\Delta \le \lambda`, downward slip below, upward slip above."""
    nD = np.asarray(nD, dtype=float)
    return np.where(nD < 0.0, int(Mode.SLIP_DOWN),
                    np.where(nD > lam, int(Mode.SLIP_UP), int(Mode.AXIAL_STICK)))


def stick_reaction(nD: ArrayLike, params: Params) -> np.ndarray:
    r"""The contact's term :math:`-n\Delta + \beta\lambda g` of the torsional equation (2.11)
    for a bit held axially (in axial or torsional stick): the reaction frozen through a
    torsional stick (2.17)-(2.18)."""
    nD = np.asarray(nD, dtype=float)
    return -nD + params.beta * params.lam * friction_g(Mode.AXIAL_STICK, nD, params.lam)


def nominal_torque(params: Params) -> float:
    r"""The torque on bit at the nominal equilibrium,
    :math:`T_o = \mathcal{W}_o - \lambda + \beta\lambda` (:math:`n\Delta = 0`, downward slip)."""
    return float(bit_forces(Mode.SLIP_DOWN, 0.0, params).torque)
