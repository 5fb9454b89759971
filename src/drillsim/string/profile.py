"""The speed and the torque along the string at chosen times of a run on the string.

From a run of ``drillsim.simulate(..., string=)`` (recorded, ``record_every >= 1``) the
reduced coordinates ``q = (phi, eta)`` and their rates at a sample give the chain's nodal
angles and speeds about nominal drilling
(:meth:`~drillsim.string.system.StringSystem.along`, ``u = T q``); the top node, clamped,
turns at ``omega0``.  Under a controlled top drive
(:class:`~drillsim.string.driven.DrivenString`) the top node turns with the drive, at
``chi`` (:meth:`~drillsim.string.driven.DrivenString.top_angle`), and the others at
``chi`` plus the chain's response to the twist ``(phi - chi, eta)``.  Each element's
torque is the paper's nominal torque ``T0`` less its stiffness's response to its twist,
with the steel's retardation (``docs/string.md``, "The bit on the string"):

    T_e = T0 - (k_e / C) [(u_below - u_above) + t_v (u_below' - u_above')]

so that the top element's torque is the run's ``surface_torque``, in the paper's units
(torques over the paper's torque scale, speeds in its time).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["StringProfile", "string_profile", "element_stiffnesses"]


@dataclasses.dataclass(frozen=True)
class StringProfile:
    """The string's speed and torque at some times of a run (module docstring).

    Attributes
    ----------
    t : numpy.ndarray
        The times of the recorded samples used (the nearest to those asked), shape ``(k,)``.
    depth : numpy.ndarray
        Each node's depth below the top, the top first and the bit last, in the line's
        length unit (metres for a rig's string), shape ``(N + 1,)``.
    speed : numpy.ndarray
        The nodes' angular speeds ``omega0 + u'`` in the paper's time, shape ``(k, N + 1)``
        (the top's is ``omega0``, the bit's ``omega0 + phi'``).
    midpoint : numpy.ndarray
        Each element's mid depth, shape ``(N,)``.
    torque : numpy.ndarray
        Each element's torque, shape ``(k, N)`` (the first is the surface torque).
    """

    t: np.ndarray
    depth: np.ndarray
    speed: np.ndarray
    midpoint: np.ndarray
    torque: np.ndarray


def element_stiffnesses(stiffness: np.ndarray) -> np.ndarray:
    """The elements' stiffnesses ``k_e``, top to bottom, of a chain's stiffness matrix
    with its top clamped (the top node dropped): ``K[0, 0] + K[0, 1]`` for the top
    element and ``-K[e - 1, e]`` below it."""
    K = np.asarray(stiffness, float)
    below = -np.diag(K, 1)
    top = K[0, 0] - below[0] if len(K) > 1 else K[0, 0]
    return np.concatenate([[top], below])


def string_profile(result: SimulationResult, times: ArrayLike) -> StringProfile:
    """The string's speed and torque at the recorded samples nearest to ``times``.

    Parameters
    ----------
    result : drillsim.SimulationResult
        A run on a string (``simulate(..., string=)``) recorded with ``record_every >= 1``.
    times : sequence of float
        Times ``tau`` within the run.

    Returns
    -------
    StringProfile
    """
    system = getattr(result, "string", None)
    if system is None:
        raise ValueError("result must be a run on a string (drillsim.simulate(..., string=))")
    times = np.atleast_1d(np.asarray(times, dtype=float))
    if times.ndim != 1 or times.size == 0 or not np.all(np.isfinite(times)):
        raise ValueError(f"times must be a non-empty sequence of finite times, got {times!r}")
    t = np.asarray(result.t)
    if len(t) < 3:
        raise ValueError("result has fewer than 3 samples: run it with record_every >= 1")
    for tau in times:
        V.real("times: each value", float(tau), ge=float(t[0]), le=float(t[-1]),
               valid=f"{t[0]:g} <= tau <= {t[-1]:g} (the run)")
    index = np.abs(t[None, :] - times[:, None]).argmin(axis=1)
    m = system.modes
    top = np.zeros((2, 1, len(index)))                        # the top's angle and rate
    if hasattr(system, "top_angle"):                          # a DrivenString
        top[0, 0] = system.top_angle(result)[index]
        top[1, 0] = result.top_speed[index] - result.params.omega0
        system = system.string
    q = np.vstack([result.phi[index] - top[0, 0], result.modal[:m, index]])
    rates = np.vstack([result.dphi[index] - top[1, 0], result.modal_rates[:m, index]])
    zero = np.zeros((1, len(index)))
    angle = (top[0] + np.vstack([zero, system.along(q)])).T   # (k, N + 1), the top first
    rate = (top[1] + np.vstack([zero, system.along(rates)])).T
    chain = system.reduction.chain
    k = element_stiffnesses(chain.stiffness) * chain.line.flexibility      # k_e / C
    twist = np.diff(angle, axis=1) + system.internal * np.diff(rate, axis=1)
    depth = np.concatenate([[0.0], chain.positions])
    return StringProfile(t=t[index], depth=depth, speed=result.params.omega0 + rate,
                         midpoint=0.5 * (depth[1:] + depth[:-1]),
                         torque=result.params.T0 - k[None, :] * twist)
