"""A top-drive tuning for the resolved string's own first mode (``docs/string.md``).

The soft-torque tuning of ``docs/control.md`` (``kp = 2 sqrt(j)``, ``ki = j``) is the PI
that damps the paper's lumped string most: the two torsional pairs of its linear string
(the bit's mode and the top drive's) merge, with the damping ratio ``1 / (2 sqrt(j))``.
On a resolved string the same PI sees another string: a first mode of a lower frequency
``w_1`` that carries the pipe's inertia too.  This module tunes the same PI (``kp``,
``ki``; no torque feedback) on the string's own linear analysis,
:meth:`~drillsim.string.driven.DrivenString.eigenvalues` (the bit
free, the contact left out, the controller inside its torque limit):

- **the objective** (:func:`first_mode_damping`): the least damping ratio
  ``-Re s / |s|`` of the oscillating roots below ``sqrt(w_1 w_2)`` (the geometric mean
  of the first two natural frequencies of the string with its top held; every root on
  the lumped string, which has one).  Those are the string's first mode and the top
  drive's own pair, the two pairs the lumped tuning merges.  The higher modes are left
  out: their damping is the steel's, which a drive at a node of nearly zero amplitude
  for them hardly moves, and the least damped of them would pin a max-min objective
  (``docs/string.md`` gives their ratios under both tunings);
- **the rule** (:func:`modal_rule`): the soft-torque tuning on the string's first mode
  as a one-mode string, its frequency ``w_1`` and its effective inertia for a turn of
  the top, ``m_1 = (v_1^T M r)^2 / (v_1^T M v_1)`` (``v_1`` the first mode with the top
  held, ``r`` the rigid turn), the rest of the string's inertia ``r^T M r - m_1`` (the
  higher modes', which follow the top below their frequencies) added to the drive's:

      j_e = j + r^T M r - m_1,   kp = 2 w_1 sqrt(j_e m_1),   ki = j_e w_1^2,

  predicting the ratio ``sqrt(m_1 / j_e) / 2``.  On the lumped string ``w_1 = m_1 = 1``
  and ``j_e = j``: the soft-torque tuning;
- **the tuning** (:func:`first_mode_tuning`): the gains maximising the objective, by
  Nelder-Mead on ``(log kp, log ki)`` from the rule, bounded to within
  :data:`GAIN_SPAN` of it either way, to :data:`GAIN_TOLERANCE` in the logarithms
  (``docs/string.md`` checks the rule against it).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg
import scipy.optimize

from .. import _validation as V
from ..control.top_drive import TopDrive
from .driven import DrivenString
from .system import StringSystem

if TYPE_CHECKING:
    from collections.abc import Callable
    from numpy.typing import ArrayLike

__all__ = ["ModalRule", "first_mode_damping", "modal_rule", "first_mode_tuning",
           "GAIN_SPAN", "GAIN_TOLERANCE", "DAMPING_TOLERANCE"]

#: The factor within which the search keeps each gain of the rule's, either way (its bounds).
GAIN_SPAN = 100.0
#: The search's tolerance on ``log kp`` and ``log ki``.
GAIN_TOLERANCE = 1e-8
#: Its tolerance on the objective (the roots of a double pair, where the lumped tuning
#: merges them, are computed to about the square root of round-off, 1e-8).
DAMPING_TOLERANCE = 1e-10
#: A root is oscillating when ``Im s > OSCILLATING * (1 + |s|)``.
OSCILLATING = 1e-9
_MAX_EVALUATIONS = 4000
_RESTARTS = 4
_SIMPLEX = 0.02                 # the first simplex's size in the logarithms


@dataclasses.dataclass(frozen=True)
class ModalRule:
    """The soft-torque tuning on a string's first mode (module docstring), in the paper's
    units (``docs/string.md``, "A tuning for the string's first mode").

    Attributes
    ----------
    frequency : float
        ``w_1``: the first natural frequency of the string with its top held.
    modal_inertia : float
        ``m_1``: that mode's effective inertia for a rigid turn of the top, over ``I``.
    top_inertia : float
        ``j_e = j + r^T M r - m_1``: the drive's inertia with the rest of the string's.
    kp, ki : float
        ``2 w_1 sqrt(j_e m_1)`` and ``j_e w_1^2``.
    damping : float
        ``sqrt(m_1 / j_e) / 2``: the ratio the rule predicts for the first mode.
    """

    frequency: float
    modal_inertia: float
    top_inertia: float
    kp: float
    ki: float
    damping: float


def _checked(system, inertia):
    V.instance("system", system, StringSystem, "a drillsim.string.StringSystem")
    return V.real("inertia", inertia, gt=0, valid="inertia = J / I > 0")


def _band(system: StringSystem) -> float:
    """``sqrt(w_1 w_2)`` of the string with its top held (``inf`` with one frequency)."""
    w = np.sort(system.frequencies())
    return math.sqrt(w[0] * w[1]) if len(w) > 1 else math.inf


def first_mode_damping(driven: DrivenString) -> float:
    """The tuning's objective: the least damping ratio of the oscillating roots of the
    linear driven string (the bit free) below ``sqrt(w_1 w_2)`` (module docstring).

    Parameters
    ----------
    driven : DrivenString
        The string with its controlled top drive.

    Returns
    -------
    float
        ``min -Re s / |s|`` over those roots; 1 when none oscillates (overdamped).
    """
    V.instance("driven", driven, DrivenString, "a drillsim.string.DrivenString")
    roots = driven.eigenvalues()
    roots = roots[(roots.imag > OSCILLATING * (1.0 + np.abs(roots)))
                  & (np.abs(roots) < _band(driven.string))]
    if roots.size == 0:
        return 1.0
    return float(np.min(-roots.real / np.abs(roots)))


def modal_rule(system: StringSystem, inertia: float) -> ModalRule:
    """The soft-torque tuning of a drive of inertia ``j`` on ``system``'s first mode
    (module docstring; ``docs/control.md`` for the lumped rule it generalises).

    Parameters
    ----------
    system : StringSystem
        The string with its top held (e.g. ``StringSystem.of_rig(rig)``).
    inertia : float
        ``j = J / I > 0``, the top drive's inertia over the bit's.

    Raises
    ------
    ValueError
        If ``system`` is not a :class:`~drillsim.string.system.StringSystem` or
        ``inertia`` is not positive.
    """
    j = _checked(system, inertia)
    M, K, _ = DrivenString.of(system, TopDrive.pi(j, 1.0, 1.0)).matrices()
    M[0, 0] -= j                                        # the string's inertia alone
    squares, shapes = scipy.linalg.eigh(K[1:, 1:], M[1:, 1:])
    first = shapes[:, np.argmin(squares)]
    rigid = np.zeros(len(M))
    rigid[:2] = 1.0                                     # chi = phi = 1, no mode: a rigid turn
    m1 = float((first @ M[1:, :] @ rigid) ** 2 / (first @ M[1:, 1:] @ first))
    w1 = math.sqrt(float(np.min(squares)))
    je = j + float(rigid @ M @ rigid) - m1
    return ModalRule(w1, m1, je, 2.0 * w1 * math.sqrt(je * m1), je * w1 * w1,
                     0.5 * math.sqrt(m1 / je))


def _objective(system, j):
    def minus_damping(logs):
        kp, ki = np.exp(logs)
        return -first_mode_damping(DrivenString.of(system, TopDrive.pi(j, kp, ki)))
    return minus_damping


def first_mode_tuning(system: StringSystem, inertia: float, *,
                      torque_limit: float = math.inf,
                      omega_ref: Callable[[ArrayLike], ArrayLike] | None = None,
                      start: ArrayLike | None = None) -> TopDrive:
    """The PI that damps ``system``'s first mode most under a drive of inertia ``j``.

    The gains maximise :func:`first_mode_damping` (Nelder-Mead on ``(log kp, log ki)``
    from :func:`modal_rule`, each gain within :data:`GAIN_SPAN` of the rule's, to
    :data:`GAIN_TOLERANCE`, restarted from its result until a restart no longer moves
    it: the objective is a max-min, with a kink where the two pairs' ratios cross); on the paper's lumped string they are the soft-torque
    tuning's, ``kp = 2 sqrt(j)``, ``ki = j`` (``docs/control.md``).  ``docs/string.md``
    ("A tuning for the string's first mode") compares both on Well B.

    Parameters
    ----------
    system : StringSystem
        The resolved string with its top held (e.g. ``StringSystem.of_rig(rig)``).
    inertia : float
        ``j = J / I > 0``.
    torque_limit, omega_ref
        As for :meth:`~drillsim.control.top_drive.TopDrive.pi`.
    start : (float, float), optional
        ``(kp, ki)`` to start the search from (default: the rule's), within
        :data:`GAIN_SPAN` of the rule's.

    Returns
    -------
    TopDrive
        A ``"pi"`` drive with the tuned ``kp`` and ``ki`` (``kt = 0``).

    Raises
    ------
    ValueError
        If ``system`` is not a :class:`~drillsim.string.system.StringSystem`,
        ``inertia`` is not positive, or ``start`` is not two gains within the bounds.
    RuntimeError
        If the search does not converge, or ends on a bound.
    """
    j = _checked(system, inertia)
    TopDrive.pi(j, 1.0, 1.0, torque_limit=torque_limit, omega_ref=omega_ref)  # checked first
    rule = modal_rule(system, j)
    centre = np.array([rule.kp, rule.ki])
    given = centre if start is None else np.array(V.real_vector("start", start, 2,
                                                                labels=("kp", "ki")))
    if not np.all((given > centre / GAIN_SPAN) & (given < centre * GAIN_SPAN)):
        raise ValueError(f"start = {tuple(start)}: each gain must lie within a factor "
                         f"{GAIN_SPAN:g} of the modal rule's (kp = {rule.kp:.4g}, "
                         f"ki = {rule.ki:.4g})")
    x = np.log(given)
    span = math.log(GAIN_SPAN)
    bounds = [(c - span, c + span) for c in np.log(centre)]
    objective = _objective(system, j)
    for _ in range(_RESTARTS):
        result = scipy.optimize.minimize(
            objective, x, method="Nelder-Mead", bounds=bounds,
            options={"xatol": GAIN_TOLERANCE, "fatol": DAMPING_TOLERANCE, "maxfev": _MAX_EVALUATIONS,
                     "initial_simplex": x + np.array([[0.0, 0.0], [_SIMPLEX, 0.0],
                                                      [0.0, _SIMPLEX]])})
        if not result.success:
            raise RuntimeError(f"first_mode_tuning: the search did not converge "
                               f"({result.message})")
        moved = float(np.abs(result.x - x).max())
        x = result.x
        if moved <= 10.0 * GAIN_TOLERANCE:
            break
    else:
        raise RuntimeError(f"first_mode_tuning: {_RESTARTS} restarts of the search still "
                           "move the gains")
    if any(min(v - lo, hi - v) < 1e-6 for v, (lo, hi) in zip(x, bounds)):
        raise RuntimeError("first_mode_tuning: the best gains lie on the search's bounds "
                           f"(a factor {GAIN_SPAN:g} from the modal rule's)")
    kp, ki = np.exp(x)
    return TopDrive.pi(j, float(kp), float(ki), torque_limit=torque_limit, omega_ref=omega_ref)
