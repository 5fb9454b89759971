r"""The analytical approximation of the axial limit cycle (section 4.2) and the
prediction of the axial regime (section 4.3).

Over one period the approximate cycle is a slip phase :math:`[0, \pi]` in which the
delayed velocity is taken at rest, :math:`w_2(s - \bar\tau_n) = -\bar v_o` (4.10)-(4.13);
a stick phase :math:`[\pi, \bar\tau_n]` with :math:`w_1 = -C_1` and :math:`w_2 = -\bar v_o`;
and a sliding phase :math:`[\bar\tau_n, \bar\tau_n + \pi]` (4.14)-(4.15) in which the
delayed slip drives :math:`w_1` back to :math:`C_1`.  The amplitude is
:math:`C_1 = \bar v_o \bar\tau_{no}` (4.16), the nominal depth of cut per blade.

Time origin: the slip phase starts at :math:`w_1 = C_1`, :math:`w_2 = -\bar v_o` as in
(4.12)-(4.13), not at :math:`w_1 = 0` as in the description of Figure 3.
"""

from __future__ import annotations

import dataclasses
import math
import typing

import numpy as np
from numpy.typing import ArrayLike

from .. import _validation as V
from .._display import Display, Quantity
from ..params import Params
from .stability import CRITICAL_DELAY

if typing.TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "ApproxLimitCycle",
    "ApproxOrbit",
    "approx_limit_cycle",
    "approx_mean_friction",
    "predict_regime",
    "predict_axial_regime",
]

PI = math.pi


def _check_positive(name, value):
    return V.real(name, value, gt=0)


def _check_cycle_inputs(tb_n, vb0, tb_n0):
    return (_check_positive("tb_n", tb_n), _check_positive("vb0", vb0),
            _check_positive("tb_n0", tb_n0))


class ApproxOrbit(typing.NamedTuple):
    """The approximate cycle sampled at given times (arrays of the times' shape)."""

    w1: np.ndarray
    w2: np.ndarray
    friction: np.ndarray


def approx_mean_friction(tb_n: float, vb0: float, tb_n0: float) -> float:
    r"""Mean friction of the approximate cycle, (4.18).

    Parameters
    ----------
    tb_n : float
        Stretched delay, ``> 0``.
    vb0 : float
        Stretched nominal axial speed ``vb0 = v0 / sqrt(n psi) > 0``.
    tb_n0 : float
        Stretched nominal delay ``tb_n0 = tau_n0 sqrt(n psi) > 0``.

    Returns
    -------
    float
        :math:`\lambda_n \langle\bar g\rangle_a \approx
        \bar v_o \bar\tau_{no} (\bar\tau_n - \pi + 1)/(\bar\tau_n + \pi)`.

    Notes
    -----
    The formula is returned as printed for every ``tb_n > 0``, although the
    approximate cycle it comes from needs ``tb_n >= pi``: section 5 extends it
    (through (5.6)) down to its zero at ``tb_n = pi - 1``; it is negative below.
    """
    tb_n, vb0, tb_n0 = _check_cycle_inputs(tb_n, vb0, tb_n0)
    return vb0 * tb_n0 * (tb_n - PI + 1.0) / (tb_n + PI)


@dataclasses.dataclass(frozen=True, repr=False)
class ApproxLimitCycle(Display):
    """The approximate axial limit cycle (4.10)-(4.18).

    Parameters
    ----------
    tb_n : float
        Stretched delay; the stick phase needs ``tb_n >= pi``.
    vb0 : float
        Stretched nominal axial speed, ``> 0``.
    tb_n0 : float
        Stretched nominal delay, ``> 0``.
    lam_n : float
        Per-blade bluntness; the cycle needs ``vb0 tb_n0 < lam_n`` (4.19).

    Attributes
    ----------
    period : float
        ``tb_a = pi + tb_n``.
    amplitude : float
        ``C1 = vb0 tb_n0`` (4.16): ``w1`` oscillates in ``[-C1, C1]``.
    max_friction : float
        Largest ``lam_n gb`` over the cycle, ``-w1(tb_k) = C1``, held through the stick.
    mean_friction : float
        ``lam_n <gb>_a`` by (4.18), the clipped mean (see :meth:`orbit`).
    slip, stick, sliding : float
        Durations of the three phases: ``pi``, ``tb_n - pi`` and ``pi``.

    Raises
    ------
    ValueError
        If an input is not finite and positive, if ``tb_n < pi`` (no stick phase)
        or if ``vb0 tb_n0 >= lam_n`` (the friction would exceed ``lam_n``:
        bit bouncing is predicted instead, see :func:`predict_regime`).
    """

    tb_n: float
    vb0: float
    tb_n0: float
    lam_n: float
    period: float = dataclasses.field(init=False)
    amplitude: float = dataclasses.field(init=False)
    max_friction: float = dataclasses.field(init=False)
    mean_friction: float = dataclasses.field(init=False)
    slip: float = dataclasses.field(init=False)
    stick: float = dataclasses.field(init=False)
    sliding: float = dataclasses.field(init=False)

    QUANTITIES = {
        "period": Quantity("1", "period tb_a = pi + tb_n in stretched time"),
        "amplitude": Quantity("1", "amplitude C1 = vb0 tb_n0 of w1 (4.16)"),
        "max_friction": Quantity("1", "largest wearflat friction lam_n gb"),
        "mean_friction": Quantity("1", "mean wearflat friction lam_n <gb>_a (4.18)"),
        "slip": Quantity("1", "duration of the slip phase"),
        "stick": Quantity("1", "duration of the stick phase"),
        "sliding": Quantity("1", "duration of the sliding phase"),
        "tb_n": Quantity("1", "stretched delay"),
        "vb0": Quantity("1", "stretched nominal axial speed"),
        "tb_n0": Quantity("1", "stretched nominal delay"),
        "lam_n": Quantity("1", "per-blade bluntness"),
    }

    def plot(self, *, fig: Figure | None = None) -> Figure:
        """The approximate cycle over one period, as a :class:`~drillsim.axial.LimitCycle`'s
        (:func:`drillsim.figures.results.plot_limit_cycle`); returns the Figure."""
        from ..drawing.results import plot_limit_cycle

        return plot_limit_cycle(self, np.linspace(0.0, self.period, 600, endpoint=False),
                                fig=fig)

    def __post_init__(self):
        tb_n, vb0, tb_n0 = _check_cycle_inputs(self.tb_n, self.vb0, self.tb_n0)
        lam_n = _check_positive("lam_n", self.lam_n)
        if tb_n < PI:
            raise ValueError(f"tb_n = {tb_n!r} is out of range; valid range: tb_n >= pi "
                             "(the approximate cycle has a stick phase of length tb_n - pi)")
        amplitude = vb0 * tb_n0
        if amplitude >= lam_n:
            raise ValueError(f"vb0 * tb_n0 = {amplitude!r} >= lam_n = {lam_n!r}; valid range: "
                             "vb0 * tb_n0 < lam_n (4.19), otherwise bit bouncing is predicted")
        values = dict(tb_n=tb_n, vb0=vb0, tb_n0=tb_n0, lam_n=lam_n,
                      period=PI + tb_n, amplitude=amplitude, max_friction=amplitude,
                      mean_friction=approx_mean_friction(tb_n, vb0, tb_n0),
                      slip=PI, stick=tb_n - PI, sliding=PI)
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def orbit(self, s: ArrayLike) -> ApproxOrbit:
        """The approximate cycle at the times ``s`` (taken modulo the period).

        Parameters
        ----------
        s : float or array_like of float
            Stretched times; ``s = 0`` is the start of the slip phase.

        Returns
        -------
        ApproxOrbit
            ``w1``, ``w2`` and the friction ``lam_n gb``:

            - slip, ``[0, pi)``: ``w1 = C1 cos s``, ``w2 = C1 sin s - vb0`` (4.12)-(4.13),
              friction 0;
            - stick, ``[pi, tb_n)``: ``w1 = -C1``, ``w2 = -vb0``, friction ``C1``;
            - sliding, ``[tb_n, tb_n + pi)``: ``w1 = -C1 cos(s - tb_n)``,
              ``w2 = -vb0`` (4.14)-(4.15), friction ``max(-w1, 0)``.

        Notes
        -----
        In stick and sliding the friction that keeps ``w2' = 0`` is ``-w1``; it
        turns negative in the second half of the sliding phase.  Like
        (4.17)-(4.18), the friction is clipped at 0 there, so the mean of
        ``friction`` over a period is :attr:`mean_friction`.  The ``w1`` and
        ``w2`` of that last quarter are the paper's, although with zero friction
        the true ``w2`` would start to slip.
        """
        s, _ = V.real_array("s", s)
        phase = np.mod(s, self.period)
        c1, vb0, tb_n = self.amplitude, self.vb0, self.tb_n
        slipping = phase < PI
        sliding = phase >= tb_n
        w1 = np.where(slipping, c1 * np.cos(phase),
                      np.where(sliding, -c1 * np.cos(phase - tb_n), -c1))
        w2 = np.where(slipping, c1 * np.sin(phase) - vb0, -vb0)
        friction = np.where(slipping, 0.0, np.maximum(-w1, 0.0))
        return ApproxOrbit(w1=w1, w2=w2, friction=friction)


def approx_limit_cycle(tb_n: float, vb0: float, tb_n0: float, lam_n: float) -> ApproxLimitCycle:
    """The approximate axial limit cycle of section 4.2, (4.10)-(4.18).

    Parameters
    ----------
    tb_n : float
        Stretched delay, ``tb_n >= pi``.
    vb0 : float
        Stretched nominal axial speed, ``> 0``.
    tb_n0 : float
        Stretched nominal delay, ``> 0``.
    lam_n : float
        Per-blade bluntness, ``lam_n > vb0 tb_n0``.

    Returns
    -------
    ApproxLimitCycle
        Period, amplitude, maximum and mean friction, phase durations, and
        :meth:`ApproxLimitCycle.orbit`.
    """
    return ApproxLimitCycle(tb_n=tb_n, vb0=vb0, tb_n0=tb_n0, lam_n=lam_n)


def predict_regime(tb_n: float, vb0: float, tb_n0: float, lam_n: float) -> str:
    """The axial regime that section 4.3 predicts, from (4.19) and the critical delay.

    Parameters
    ----------
    tb_n : float
        Stretched delay, ``> 0``.
    vb0 : float
        Stretched nominal axial speed, ``> 0`` (a drilling bit).
    tb_n0 : float
        Stretched nominal delay, ``> 0``.
    lam_n : float
        Per-blade bluntness, ``>= 0``.

    Returns
    -------
    str
        ``"equilibrium"`` if ``tb_n < pi / sqrt(2)`` (stable axial equilibrium);
        otherwise ``"bouncing"`` if ``vb0 tb_n0 >= lam_n`` (no stick phase, (4.19)
        fails) and ``"limit_cycle"`` if ``vb0 tb_n0 < lam_n``.
    """
    tb_n, vb0, tb_n0 = _check_cycle_inputs(tb_n, vb0, tb_n0)
    lam_n = V.real("lam_n", lam_n, ge=0)
    if tb_n < CRITICAL_DELAY:
        return "equilibrium"
    if vb0 * tb_n0 >= lam_n:
        return "bouncing"
    return "limit_cycle"


def predict_axial_regime(params: Params) -> str:
    """The predicted axial regime of a parameter set at its nominal speed.

    Parameters
    ----------
    params : Params
        The model's groups; the delay is the nominal one, ``tb_n = tb_n0``.

    Returns
    -------
    str
        ``"not_drilling"`` if ``W0 <= lam``, else :func:`predict_regime` with
        ``(tb_n0, vb0, tb_n0, lam_n)``.

    Notes
    -----
    ``vb0 tb_n0 = v0 tau_n0 = (W0 - lam) / n`` and ``lam_n = lam / n``, so
    ``vb0 tb_n0 < lam_n`` is ``W0 / lam < 2`` (4.20), whatever ``psi`` and
    ``omega0``; and ``tb_n0 < pi / sqrt(2)`` is ``omega0 > omega_s = 2 sqrt(2 psi / n)``.
    """
    V.instance("params", params, Params, "a drillsim.Params")
    if not params.drilling:
        return "not_drilling"
    return predict_regime(params.tb_n0, params.vb0, params.tb_n0, params.lam_n)
