"""The bit's angle at a torsional stick exit on a resolved string (``docs/orbits.md``).

On the section (the stick exit, (2.17)-(2.18)) the bit is at rest and the stick ends where
the torque that holds it reaches 0.  On the paper's lumped string that torque is
``phi - R`` (``R`` the frozen reaction), so ``phi = R``; on a resolved string it also reads
the modes' state, and under a controlled top drive the top's and the controller's
(``docs/string.md``: "The bit on the string", "A top drive on the string").  It is linear
in ``phi`` (piecewise linear where the drive's torque limit is reached), so the angle is
solved for:

* under the stiff top in closed form (:meth:`drillsim.string.system.StringSystem.exit_angle`);
* under a controlled top drive on the kernel's own held torque
  (``drillsim.kernel.systems.driven_string.stick_margin``) by the secant method, exact
  in one step on a linear piece.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .. import contact
from ..control.top_drive import TopDrive
from ..events import Model
from ..kernel import layout as L
from ..kernel.systems import driven_string
from ..kernel.systems.string import ETA, RATE
from ..params import Params
from ..string.driven import DrivenString
from ..string.system import StringSystem

__all__ = ["exit_angle", "SECANT_STEPS"]

#: Secant steps at most (one is exact on a linear piece; the torque limit adds a kink).
SECANT_STEPS = 8


def exit_angle(params: Params, string: StringSystem, top_drive: TopDrive | None,
               modes: np.ndarray, top: np.ndarray) -> Callable[[float], float]:
    """``n Delta -> phi``: the bit's angle at the exit where the held bit's torque vanishes.

    Parameters
    ----------
    params : Params
    string : StringSystem
        The string, its top held (the stiff top), or turned by ``top_drive``.
    top_drive : TopDrive or None
        A controlled drive (no speed schedule: the section map is autonomous), or None.
    modes : ndarray, shape (2 m,)
        The kept modes' coordinates then their rates at the exit.
    top : ndarray, shape (2,)
        Under ``top_drive``: its speed deviation ``chi'`` and the controller's integral
        ``z`` at the exit (its angle ``chi`` is 0 there: only the twist ``phi - chi``
        matters); ignored without one.
    """
    omega0 = params.omega0
    if top_drive is None:
        return lambda nD: string.exit_angle(float(contact.stick_reaction(nD, params)), omega0,
                                            modes)
    driven = DrivenString.of(string, top_drive)
    p = L.parameter_vector(params, Model.DRIVEN_STRING, top_drive=top_drive.kernel_values(),
                           string=driven.kernel_values())
    m = string.modes
    y = np.zeros(L.NSTATE_DRIVEN_STRING)
    y[1], y[3] = -params.v0, -omega0
    y[ETA:ETA + m], y[RATE:RATE + m] = modes[:m], modes[m:2 * m]
    y[driven_string.TOP + 1], y[driven_string.TOP + 2] = top[0], top[1]
    table = np.zeros((2, 2))

    def held(phi, nD):
        y[2] = phi
        return driven_string.stick_margin(p, table, 0.0, tuple(y), nD, nD)   # no axial line

    def angle(nD):
        a, b = 0.0, 1.0
        fa, fb = held(a, nD), held(b, nD)
        for _ in range(SECANT_STEPS):
            if fb == 0.0 or fa == fb:
                break
            a, b, fa = b, b - fb * (b - a) / (fb - fa), fb
            fb = held(b, nD)
        return b
    return angle
