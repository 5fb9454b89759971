r"""Equilibrium and local stability of the reduced torsional model (5.7)-(5.10).

The analytical reduced model (5.7) is

.. math::

    \ddot\varphi + \varphi = -(1 - \beta)\lambda\, G_a(\omega_o + \dot\varphi),

since :math:`n\lambda_n = \lambda`.  Its equilibrium is
:math:`\varphi = -(1 - \beta)\lambda G_a(\omega_o)`, :math:`\dot\varphi = 0` (5.10).
Linearising :math:`G_a(\omega_o + \dot\varphi) \approx G_a(\omega_o) + G_a'(\omega_o)\dot\varphi`
gives

.. math::

    \ddot\varphi + c\,\dot\varphi + \varphi = -(1 - \beta)\lambda G_a(\omega_o), \qquad
    c = (1 - \beta)\lambda G_a'(\omega_o),

with :math:`G_a'` the true derivative of (5.6) (:func:`~drillsim.torsional.law.dG_a`).  The
paper's (5.8) prints :math:`-(1 - \beta)\lambda G_a'` as the coefficient of
:math:`\dot\varphi`; that sign contradicts its own conclusion (:math:`G_a' < 0` and
:math:`\beta < 1` destabilise), and the sign used here is the one that follows from (5.7).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .._display import Display, Quantity
from ..params import Params
from .law import G_a, check_params, cutoff_speed, dG_a

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["equilibrium", "linear_damping", "growth_rate", "stability", "TorsionalStability",
           "VERDICTS"]

#: The possible verdicts of :func:`stability`.
VERDICTS = ("unstable", "marginal", "stable", "not_drilling")


@dataclasses.dataclass(frozen=True, repr=False)
class TorsionalStability(Display):
    """Local stability of the torsional equilibrium (5.10) of the reduced model (5.7).

    Attributes
    ----------
    verdict : str
        One of :data:`VERDICTS`: ``"unstable"`` (``damping < 0``), ``"marginal"``
        (``damping == 0``), ``"stable"`` (``damping > 0``), ``"not_drilling"``
        (``W0 <= lam``).
    damping : float
        The coefficient ``c = (1 - beta) lam G_a'(omega0)`` of ``phi'`` in the
        linearised equation.
    growth_rate : float
        The largest real part of the roots of ``s^2 + c s + 1 = 0``: perturbations
        grow (or decay) like ``exp(growth_rate * tau)``.
    reason : str
        One line saying why.
    """

    verdict: str
    damping: float
    growth_rate: float
    reason: str

    QUANTITIES = {
        "verdict": Quantity("", "local stability of the torsional equilibrium (5.10)"),
        "damping": Quantity("1", "coefficient c = (1 - beta) lam G_a'(omega0) of phi'"),
        "growth_rate": Quantity("1", "largest real part of the roots of s^2 + c s + 1"),
        "reason": Quantity("", "why"),
        "roots": Quantity("1", "roots of s^2 + c s + 1 = 0", ("root",)),
    }

    @property
    def roots(self) -> np.ndarray:
        """The two roots of the linearised equation's ``s^2 + c s + 1 = 0`` (complex)."""
        return np.roots([1.0, self.damping, 1.0]).astype(complex)

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The two roots in the complex plane, the imaginary axis drawn; returns the
        Figure."""
        from ..drawing.results import plot_roots

        return plot_roots(self.roots, f"{self.verdict}: growth rate {self.growth_rate:.4g}",
                          fig)


def equilibrium(params: Params, *, cutoff: str = "omega_s") -> tuple[float, float]:
    """The equilibrium (5.10) of the reduced model (5.7).

    Parameters
    ----------
    params : Params
        Model parameters.
    cutoff : {"omega_s", "formula"}
        Where ``G_a`` is zero; see :func:`~drillsim.torsional.law.G_a`.

    Returns
    -------
    phi, dphi : float
        ``phi = -(1 - beta) lam G_a(omega0)`` and ``dphi = 0``.  ``phi = 0`` when the
        bit does not drill (``W0 <= lam``) or when ``omega0`` is at or above the cutoff.
    """
    check_params(params)
    phi = -(1.0 - params.beta) * params.lam * G_a(params.omega0, params, cutoff=cutoff)
    return float(phi) + 0.0, 0.0  # + 0.0: report 0.0, not -0.0, when G_a = 0


def linear_damping(params: Params, *, cutoff: str = "omega_s") -> float:
    """The coefficient ``c`` of ``phi'`` in the linearisation of (5.7).

    Parameters
    ----------
    params : Params
        Model parameters.
    cutoff : {"omega_s", "formula"}
        Where ``G_a`` is zero; see :func:`~drillsim.torsional.law.G_a`.

    Returns
    -------
    float
        ``c = (1 - beta) lam G_a'(omega0)`` in ``phi'' + c phi' + phi = ...``.
        Negative (destabilising) for ``beta < 1`` below the cutoff speed, positive for
        ``beta > 1``, zero at and above the cutoff or when the bit does not drill.

    Notes
    -----
    The sign is the one obtained by linearising (5.7); (5.8) as printed has the
    opposite sign.  ``G_a'`` is the true derivative of (5.6), ``n`` times (5.9) as
    printed.
    """
    check_params(params)
    c = (1.0 - params.beta) * params.lam * dG_a(params.omega0, params, cutoff=cutoff)
    return float(c) + 0.0  # + 0.0: report 0.0, not -0.0, when beta > 1 and G_a' = 0


def _dominant_real_part(c):
    """Largest real part of the roots of ``s^2 + c s + 1`` (their product is 1)."""
    disc = c * c - 4.0
    if disc < 0.0:
        return -0.5 * c + 0.0
    if c > 0.0:
        # Both roots negative; the one nearer zero is 1 / (the other), without cancellation.
        return -2.0 / (c + math.sqrt(disc))
    return 0.5 * (-c + math.sqrt(disc))


def growth_rate(params: Params, *, cutoff: str = "omega_s") -> float:
    """The linear growth rate of the torsional oscillations about (5.10).

    Parameters
    ----------
    params : Params
        Model parameters.
    cutoff : {"omega_s", "formula"}
        Where ``G_a`` is zero; see :func:`~drillsim.torsional.law.G_a`.

    Returns
    -------
    float
        The largest real part of the roots of ``s^2 + c s + 1 = 0`` with
        ``c = linear_damping(params)``: ``-c/2`` when ``|c| < 2`` (oscillatory, the
        usual case), ``(-c + sqrt(c^2 - 4))/2`` otherwise.  Its sign is that of ``-c``.
    """
    return _dominant_real_part(linear_damping(params, cutoff=cutoff))


def stability(params: Params, *, cutoff: str = "omega_s") -> TorsionalStability:
    """Local stability of the torsional equilibrium of the reduced model (section 5.2).

    Parameters
    ----------
    params : Params
        Model parameters.
    cutoff : {"omega_s", "formula"}
        Where ``G_a`` is zero; see :func:`~drillsim.torsional.law.G_a`.

    Returns
    -------
    TorsionalStability
        ``"not_drilling"`` when ``W0 <= lam`` (then ``G_a = 0``, damping and growth
        rate 0); otherwise ``"unstable"``, ``"marginal"`` or ``"stable"`` by the sign
        of the damping ``c = (1 - beta) lam G_a'(omega0)``.  ``"marginal"`` arises at
        and above the cutoff speed, where ``G_a' = 0`` and (5.7) is the harmonic
        oscillator ``phi'' + phi = 0`` (the quasi-limit-cycle regime, section 5.4), or
        for ``beta = 1``.

    Notes
    -----
    For ``W0/lam >= 2`` below ``omega_s`` section 4.3 predicts bit bouncing and
    (5.6) is outside its validity; the verdict is still given, and the reason says so.
    """
    check_params(params)
    if not params.drilling:
        return TorsionalStability(
            "not_drilling", 0.0, 0.0,
            f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill "
            f"(frictional contact only), so G_a = 0")
    speed = cutoff_speed(params, cutoff)
    c = linear_damping(params, cutoff=cutoff)
    rate = _dominant_real_part(c)
    if c == 0.0:
        if params.omega0 >= speed:
            where = "omega_s" if cutoff == "omega_s" else "the zero of (5.6)"
            reason = (f"omega0 = {params.omega0:g} >= {where} = {speed:.4g}: G_a' = 0 and "
                      f"(5.7) is phi'' + phi = 0 (quasi-limit cycle, section 5.4)")
        else:
            reason = "beta = 1: the wearflat torque (1 - beta) lam G_a vanishes, phi'' + phi = 0"
        return TorsionalStability("marginal", c, rate, reason)
    # (4.20) applies only where the axial equilibrium is unstable (omega0 < omega_s).
    bouncing = params.W0 >= 2.0 * params.lam and params.omega0 < params.omega_s
    note = (f"; W0/lam = {params.W0 / params.lam:.3g} >= 2: bit bouncing predicted (4.20), "
            f"(5.6) outside its validity") if bouncing else ""
    if c < 0.0:
        reason = (f"c = (1 - beta) lam G_a'(omega0) = {c:.4g} < 0 (beta = {params.beta:g} < 1, "
                  f"velocity weakening): oscillations grow like exp({rate:.4g} tau)")
        return TorsionalStability("unstable", c, rate, reason + note)
    reason = (f"c = (1 - beta) lam G_a'(omega0) = {c:.4g} > 0 (beta = {params.beta:g} > 1): "
              f"oscillations decay like exp({rate:.4g} tau)")
    return TorsionalStability("stable", c, rate, reason + note)
