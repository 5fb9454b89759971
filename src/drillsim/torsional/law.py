r"""The analytical velocity-weakening law :math:`G_a` (5.6) and its derivative.

:math:`G_a(\omega)` approximates the mean lost share of wearflat contact
:math:`\langle g\rangle_a` over one axial limit cycle when the bit turns at the angular
speed :math:`\omega = \omega_o + \dot\varphi`.  It combines the mean friction of the
approximate axial limit cycle (4.18),

.. math::

    \lambda_n \langle g\rangle_a = \bar v_o \bar\tau_{no}
    \frac{\bar\tau_n - \pi + 1}{\bar\tau_n + \pi},

with the frozen delay of (5.5) in stretched time,
:math:`\bar\tau_n = 2\pi\sqrt{n\psi}/(n\omega)`.  Since
:math:`\bar v_o \bar\tau_{no} = (\mathcal{W}_o - \lambda)/n`, this is (5.6), which with
:math:`S = \sqrt{n\psi}` reads

.. math::

    G_a(\omega) = \left(\frac{\mathcal{W}_o}{\lambda} - 1\right)
    \frac{2\pi S - (\pi - 1) n\omega}{\pi (2S + n\omega)}.

The law holds while the axial limit cycle exists, i.e. below the axial
bifurcation speed :math:`\omega_o^s = 2\sqrt{2\psi/n}` (:math:`\bar\tau_n > \pi/\sqrt{2}`)
and for :math:`\mathcal{W}_o/\lambda < 2` (section 4.3).  Above :math:`\omega_o^s` the
axial equilibrium is stable and :math:`G_a = 0` (section 5.1).  (5.6) itself reaches zero
only at :math:`\bar\tau_n = \pi - 1`, a slightly higher speed, so the law jumps at
:math:`\omega_o^s`; see :func:`G_a`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .. import _validation as V
from ..params import Params

__all__ = ["G_a", "dG_a", "cutoff_speed", "CUTOFFS"]

#: Where the law is set to zero, ``"omega_s"`` (the default of ``docs/model.md``) or
#: ``"formula"`` (where (5.6) itself reaches zero).
CUTOFFS = ("omega_s", "formula")


def check_params(params):
    V.instance("params", params, Params, "a drillsim.Params")


def _check_cutoff(cutoff):
    V.choice("cutoff", cutoff, CUTOFFS)


def _speeds(omega):
    """``omega`` as a float array, checked real, finite and >= 0; and whether it was a scalar."""
    return V.real_array("omega", omega, ge=0.0,
                        valid="finite omega >= 0 (the bit never turns backwards)")


def _depth_ratio(params):
    """``W0/lam - 1`` (the nominal depth of cut over the wearflat force), 0 if not drilling."""
    if not params.drilling:
        return 0.0
    if params.lam == 0.0:
        raise ValueError(f"lam = 0.0 with W0 = {params.W0!r}: (5.6) is scaled by W0/lam - 1, "
                         f"which is undefined for a sharp bit; valid range: lam > 0 when "
                         f"W0 > lam")
    return (params.W0 - params.lam) / params.lam


def _result(values, scalar):
    return float(values) if scalar else values


def cutoff_speed(params: Params, cutoff: str = "omega_s") -> float:
    """The angular speed from which ``G_a`` and ``dG_a`` are zero.

    Parameters
    ----------
    params : Params
        Model parameters (``n`` and ``psi`` are used).
    cutoff : {"omega_s", "formula"}
        ``"omega_s"``: the axial bifurcation speed ``omega_s = 2 sqrt(2 psi / n)``
        (section 4.3), where the frozen delay is ``tb_n = pi/sqrt(2)``.
        ``"formula"``: the zero of (5.6), ``tb_n = pi - 1``, i.e.
        ``omega = 2 pi sqrt(n psi) / (n (pi - 1))``.

    Returns
    -------
    float
        The cutoff speed.  For ``psi = 63.1``, ``n = 6``: 9.172 (``"omega_s"``) and
        9.514 (``"formula"``).
    """
    check_params(params)
    _check_cutoff(cutoff)
    if cutoff == "omega_s":
        return params.omega_s
    return 2.0 * math.pi * params.sqrt_npsi / (params.n * (math.pi - 1.0))


def G_a(omega: ArrayLike, params: Params, *, cutoff: str = "omega_s") -> float | np.ndarray:
    r"""The analytical velocity-weakening law (5.6).

    Parameters
    ----------
    omega : float or array_like
        Bit angular speed ``omega0 + phi'`` (dimensionless), finite and ``>= 0``.
    params : Params
        Model parameters (``n``, ``psi``, ``lam`` and ``W0`` are used; ``omega0``
        and ``beta`` are not).
    cutoff : {"omega_s", "formula"}
        Where the law is zero; see :func:`cutoff_speed`.  The default ``"omega_s"``
        follows section 5.1: above the axial bifurcation speed the axial equilibrium
        is stable and there is no axial limit cycle to average.  ``"formula"`` keeps
        (5.6) up to its zero at ``tb_n = pi - 1`` and clips it at zero beyond.

    Returns
    -------
    float or ndarray
        ``G_a(omega)``; a float for a scalar (or 0-d) ``omega``, else an array of
        the shape of ``omega``.  Zero for ``omega >= cutoff_speed(params, cutoff)``,
        and zero for every ``omega`` when the bit does not drill (``W0 <= lam``).

    Raises
    ------
    ValueError
        If ``omega`` is negative or not finite, if ``params`` is not a
        :class:`~drillsim.Params`, if ``cutoff`` is unknown, or if ``lam = 0`` while
        ``W0 > lam`` ((5.6) is proportional to ``W0/lam - 1``).

    Notes
    -----
    With :math:`S = \sqrt{n\psi}`, (5.6) is

    .. math::

        G_a(\omega) = \left(\frac{\mathcal{W}_o}{\lambda} - 1\right)
        \frac{2\pi S - (\pi - 1) n\omega}{\pi (2S + n\omega)},

    the paper's form multiplied above and below by :math:`\sqrt{n}`.
    :math:`G_a(0) = \mathcal{W}_o/\lambda - 1`; the law decreases with :math:`\omega`
    (velocity weakening), increases with :math:`\psi` and is proportional to
    :math:`\mathcal{W}_o/\lambda - 1` (section 5.1).

    *The jump at omega_s.*  At :math:`\omega_o^s` the frozen delay is
    :math:`\bar\tau_n = \pi/\sqrt{2}` while (5.6) vanishes at
    :math:`\bar\tau_n = \pi - 1 < \pi/\sqrt{2}`.  With the default cutoff the law
    therefore drops at :math:`\omega_o^s` from
    :math:`G_a(0)\,(\pi/\sqrt{2} - \pi + 1)/(\pi/\sqrt{2} + \pi)` to zero: 1.489 % of
    :math:`G_a(0)` for every ``n``, ``psi``, ``W0`` and ``lam`` (for ``psi = 63.1``,
    ``n = 6``, ``omega_s = 9.172``).  The paper's "tb_n > pi - 1 <=> omega < omega_s"
    is only approximate.

    *Choices where the paper is silent.*  ``omega < 0`` is rejected: the bit never
    turns backwards, and (5.5) has no meaning there.  ``omega = 0`` is accepted and
    gives the limit ``tb_n -> infinity`` of (4.18), although (5.5) is a poor
    approximation in torsional stick.  When the bit does not drill (``W0 <= lam``)
    there is no depth of cut and no axial limit cycle, so ``G_a = 0``.  For
    ``W0/lam >= 2`` the axial limit cycle does not exist (bit bouncing, (4.20)):
    the formula is still evaluated, but it is outside its validity.
    """
    check_params(params)
    speed = cutoff_speed(params, cutoff)
    values, scalar = _speeds(omega)
    ratio = _depth_ratio(params)
    S = params.sqrt_npsi
    n_omega = params.n * values
    law = ratio * (2.0 * math.pi * S - (math.pi - 1.0) * n_omega) / (math.pi * (2.0 * S + n_omega))
    # np.maximum only removes round-off below zero next to the "formula" cutoff:
    # (5.6) is positive on [0, speed) for both cutoffs.
    out = np.where(values < speed, np.maximum(law, 0.0), 0.0)
    return _result(out, scalar)


def dG_a(omega: ArrayLike, params: Params, *, cutoff: str = "omega_s") -> float | np.ndarray:
    r"""The derivative :math:`G_a'(\omega)` of the law (5.6), correctly differentiated.

    Parameters
    ----------
    omega : float or array_like
        Bit angular speed, finite and ``>= 0``.
    params : Params
        Model parameters.
    cutoff : {"omega_s", "formula"}
        As for :func:`G_a`.

    Returns
    -------
    float or ndarray
        ``G_a'(omega)``, negative below the cutoff speed and zero at and above it
        (the right-hand derivative; with ``cutoff="omega_s"`` ``G_a`` jumps there and
        has no derivative in the ordinary sense).  Zero when ``W0 <= lam``.

    Raises
    ------
    ValueError
        As for :func:`G_a`.

    Notes
    -----
    Differentiating (5.6), written with :math:`S = \sqrt{n\psi}`, gives

    .. math::

        G_a'(\omega) = -(2\pi - 1) \left(\frac{\mathcal{W}_o}{\lambda} - 1\right)
        \frac{2 n S}{\pi (2S + n\omega)^2}.

    The paper's (5.9) lacks the factor ``n`` in the numerator: as printed it is this
    derivative divided by ``n`` (6 times too small for the paper's six-bladed bit).
    """
    check_params(params)
    speed = cutoff_speed(params, cutoff)
    values, scalar = _speeds(omega)
    ratio = _depth_ratio(params)
    S = params.sqrt_npsi
    n = params.n
    slope = -(2.0 * math.pi - 1.0) * ratio * 2.0 * n * S / (math.pi * (2.0 * S + n * values) ** 2)
    out = np.where(values < speed, slope, 0.0) + 0.0  # + 0.0: no -0.0 when not drilling
    return _result(out, scalar)
