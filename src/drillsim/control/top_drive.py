"""The top drive and its speed controller, as dimensionless groups (``docs/control.md``).

The paper turns the top of the string at exactly ``omega0``.  A :class:`TopDrive` puts an
inertia ``J`` there, turned by a motor whose torque a controller sets from the top's
speed (and, for the torque-feedback variant, from the surface torque):

    T_m = clip(T0 + kp e + ki z, -T_lim, T_lim),   z' = e (anti-windup beyond the limit)
    e   = omega_ref(tau) - Omega_top - kt (T_s - T0)

in the units of ``docs/model.md`` (time ``sqrt(I/C)``, torque ``C`` times an angle), so
that

    j = J / I,   kp = K_p / sqrt(C I),   ki = K_i / C,   kt = K_t sqrt(C I) / C ... (per rad)

with ``K_p`` in N m s/rad, ``K_i`` in N m/rad and the surface torque
``T_s = C (Theta_top - Theta_bit)``.  ``TopDrive.stiff()`` is the paper's model itself;
``TopDrive.soft_torque(j)`` the tuning derived in ``docs/control.md`` for this lumped
string (``kp = 2 sqrt(j)``, ``ki = j``: the most damping of the torsional mode a PI can
give, ``1 / (2 sqrt(j))``), and ``TopDrive.torque_feedback(j, kp)`` a speed loop with the
torque feedback that damps the string fastest (:mod:`drillsim.control.tuning`).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import Display, Quantity
from .tuning import torque_feedback_gain

if TYPE_CHECKING:
    from collections.abc import Callable
    from numpy.typing import ArrayLike
    from ..params import Params

__all__ = ["TopDrive", "CONTROLLERS", "CONTROLLER_GROUPS", "tuned_gains", "ramp", "at_rest"]

#: The controllers a :class:`TopDrive` can have: the paper's stiff drive, a PI on the
#: top's speed (with a torque feedback ``kt`` when it is not 0), the soft-torque tuning
#: of that PI, and the torque-feedback tuning of a speed loop.
CONTROLLERS = ("stiff", "pi", "soft_torque", "torque_feedback")

#: The groups each controller is given, as those it needs and those it may have (the
#: rest of ``inertia, kp, ki, kt``, for a tuning, are the gains the tuning sets itself).
#: The rig file's ``[top_drive]`` and ``drillsim sweep --top-drive`` read the same table.
CONTROLLER_GROUPS = {"stiff": ((), ()),
                     "pi": (("inertia", "kp", "ki"), ("kt", "torque_limit")),
                     "soft_torque": (("inertia",), ("torque_limit",)),
                     "torque_feedback": (("inertia", "kp"), ("ki", "torque_limit"))}
#: What each tuned controller's gains are computed from (:meth:`TopDrive.replace`)
_TUNED_ON = {name: tuple(g for g in needed + optional if g != "torque_limit")
             for name, (needed, optional) in CONTROLLER_GROUPS.items()
             if name in ("soft_torque", "torque_feedback")}


def _is(value, default) -> bool:
    """Whether a field holds its default (``None`` by identity, a number by value)."""
    if default is None:
        return value is None
    try:
        return bool(value == default)
    except Exception:      # a type a number does not compare with: not the default
        return False


def tuned_gains(controller: str) -> tuple:
    """The gains (of ``kp, ki, kt``) the controller's tuning sets itself: none for a
    ``"pi"`` or the stiff drive."""
    if controller not in _TUNED_ON:
        return ()
    return tuple(g for g in ("kp", "ki", "kt") if g not in _TUNED_ON[controller])


@dataclasses.dataclass(frozen=True, repr=False)
class TopDrive(Display):
    """A top drive: its inertia and its speed controller, in dimensionless groups.

    Build one with :meth:`stiff`, :meth:`pi`, :meth:`soft_torque` or
    :meth:`torque_feedback`, and pass it to
    :func:`drillsim.simulate` as ``top_drive=``.

    Attributes
    ----------
    controller : str
        ``"stiff"`` (the paper's model: the top turns at ``omega0``), ``"pi"``,
        ``"soft_torque"`` or ``"torque_feedback"`` (:data:`CONTROLLERS`).
    inertia : float
        ``j = J / I``, the top drive's inertia over the bit's (BHA's).
    kp : float
        Proportional gain on the speed error, ``K_p / sqrt(C I)``.
    ki : float
        Integral gain, ``K_i / C``.
    kt : float
        Gain of the surface torque's deviation ``T_s - T0`` in the error (a
        torque-feedback controller; 0 for a speed controller).
    torque_limit : float
        The motor's torque limit ``|T_m| <= T_lim`` in units of the torque scale
        (``inf``: none); the integral is held back beyond it (back-calculation).
    omega_ref : callable or None
        The speed set-point ``omega_ref(tau)`` (a ramp from rest, a step); ``None``:
        ``omega0`` throughout.
    """

    QUANTITIES = {
        "controller": Quantity("", "the top drive's controller (stiff: the paper's model)"),
        "inertia": Quantity("1", "top drive inertia over the bit's, J / I"),
        "kp": Quantity("1", "proportional gain on the top's speed error, K_p / sqrt(C I)"),
        "ki": Quantity("1", "integral gain, K_i / C"),
        "kt": Quantity("1", "gain of the surface torque's deviation in the error"),
        "torque_limit": Quantity("1", "motor torque limit (inf: none)"),
    }

    controller: str = "stiff"
    inertia: float = 0.0
    kp: float = math.inf
    ki: float = 0.0
    kt: float = 0.0
    torque_limit: float = math.inf
    omega_ref: Callable[[ArrayLike], ArrayLike] | None = None

    def __post_init__(self) -> None:
        V.choice("controller", self.controller, CONTROLLERS)
        if self.controller == "stiff":
            given = [name for name, value, default in (
                ("inertia", self.inertia, 0.0), ("kp", self.kp, math.inf), ("ki", self.ki, 0.0),
                ("kt", self.kt, 0.0), ("torque_limit", self.torque_limit, math.inf),
                ("omega_ref", self.omega_ref, None)) if not _is(value, default)]
            if given:
                raise ValueError(f"TopDrive: {', '.join(given)} given to the stiff drive (the "
                                 "default controller), which has none; choose a controller: "
                                 "TopDrive.pi(inertia, kp, ki), TopDrive.soft_torque(inertia), "
                                 "TopDrive.torque_feedback(inertia, kp) or TopDrive(controller="
                                 "'pi', ...)")
            return
        V.real("inertia", self.inertia, gt=0, valid="inertia = J / I > 0")
        V.real("kp", self.kp, gt=0, valid="0 < kp < inf (kp = K_p / sqrt(C I))")
        V.real("ki", self.ki, ge=0, valid="0 <= ki < inf (ki = K_i / C)")
        V.real("kt", self.kt, ge=0, valid="0 <= kt < inf")
        limit = V.real("torque_limit", self.torque_limit, gt=0, allow_inf=True,
                       valid="torque_limit > 0 (inf: none)")
        if self.omega_ref is not None:
            V.callable_("omega_ref", self.omega_ref, "a callable omega_ref(tau) or None")
        object.__setattr__(self, "torque_limit", limit)

    # -- the controllers ----------------------------------------------------------------------
    @classmethod
    def stiff(cls) -> "TopDrive":
        """The paper's drive: the top of the string turns at exactly ``omega0``."""
        return cls()

    @classmethod
    def pi(cls, inertia: float, kp: float, ki: float, *, kt: float = 0.0,
           torque_limit: float = math.inf,
           omega_ref: Callable[[ArrayLike], ArrayLike] | None = None) -> "TopDrive":
        """A PI speed controller with the user's gains (``kt > 0``: with torque feedback)."""
        return cls("pi", inertia, kp, ki, kt, torque_limit, omega_ref)

    @classmethod
    def soft_torque(cls, inertia: float, *, torque_limit: float = math.inf,
                    omega_ref: Callable[[ArrayLike], ArrayLike] | None = None) -> "TopDrive":
        """The soft-torque tuning of the PI for this lumped string (``docs/control.md``).

        ``kp = 2 sqrt(j)`` and ``ki = j``: the integral part cancels the top drive's
        inertia at the string's natural frequency (``ki = j omega^2`` with ``omega = 1``,
        i.e. ``sqrt(C/I)``), and the proportional part is the damping that makes the two
        torsional pairs of the linear string coincide, the most damping (ratio
        ``1 / (2 sqrt(j))``) any PI gives the torsional mode.
        """
        j = V.real("inertia", inertia, gt=0, valid="inertia = J / I > 0")
        return cls("soft_torque", j, 2.0 * math.sqrt(j), j, 0.0, torque_limit, omega_ref)

    @classmethod
    def torque_feedback(cls, inertia: float, kp: float, *, ki: float = 0.0,
                        torque_limit: float = math.inf,
                        omega_ref: Callable[[ArrayLike], ArrayLike] | None = None
                        ) -> "TopDrive":
        """A speed loop ``kp`` (and ``ki``) with the torque feedback of the tuning rule
        (``docs/control.md``, :func:`~drillsim.control.tuning.torque_feedback_gain`).

        ``kt`` makes the slowest root of the linear string decay fastest for ``ki = 0``;
        it needs ``kp > sqrt(27) j`` and tends to 2 for a stiff loop.  It is computed
        without the integral part, which a rig's speed loop may keep (``ki``: the tuning
        then holds approximately, ``docs/control.md`` measures by how much).
        """
        kt = torque_feedback_gain(inertia, kp)
        return cls("torque_feedback", float(inertia), float(kp), ki, kt, torque_limit,
                   omega_ref)

    # -- what the kernel needs ------------------------------------------------------------------
    @property
    def is_stiff(self) -> bool:
        """Whether this is the paper's drive (no top-drive dynamics to integrate)."""
        return self.controller == "stiff"

    def kernel_values(self) -> tuple:
        """``(j, kp, ki, kt, torque limit, schedule)`` for the kernel
        (:data:`drillsim.kernel.layout.TOP_DRIVE_SLOTS`)."""
        return (float(self.inertia), float(self.kp), float(self.ki), float(self.kt),
                float(self.torque_limit), 0.0 if self.omega_ref is None else 1.0)

    def stability_limit(self) -> float:
        """The largest step at which RK4 is stable on the top drive's own motion.

        The top on the string spring under its controller, with the bit held, is
        ``x' = A x`` for ``x = (chi, chi', z)``; a step ``dt`` is stable when every
        ``lambda dt`` (``lambda`` an eigenvalue of ``A``) lies in RK4's region
        ``|1 + z + z^2/2 + z^3/6 + z^4/24| <= 1``.  A stiff controller (``kp / j`` large)
        makes this the model's fastest motion: about ``2.78 j / kp``.  ``inf`` for the
        stiff drive.
        """
        if self.is_stiff:
            return math.inf
        j, kp, ki, kt = self.inertia, self.kp, self.ki, self.kt
        A = np.array([[0.0, 1.0, 0.0],
                      [-(1.0 + kp * kt) / j, -kp / j, ki / j],
                      [-kt, -1.0, 0.0]])
        lam = np.linalg.eigvals(A)
        lam = lam[np.abs(lam) > 0.0]

        def stable(dt):
            z = lam * dt
            return bool(np.all(np.abs(1 + z + z * z / 2 + z ** 3 / 6 + z ** 4 / 24) <= 1.0 + 1e-12))

        lo, hi = 0.0, 3.0 / float(np.max(np.abs(lam)))
        while stable(hi):
            lo, hi = hi, 2.0 * hi
            if hi > 1e6:
                return math.inf
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if stable(mid) else (lo, mid)
        return lo

    def replace(self, **changes) -> "TopDrive":
        """A copy with some fields changed (checked again).

        A tuned controller (``soft_torque``, ``torque_feedback``) is tuned again when what
        its gains are computed from changes (the inertia; for the torque feedback also
        ``kp`` and ``ki``), and becomes a ``"pi"`` with the given gains when a gain the
        tuning sets is changed.
        """
        tuned_on = _TUNED_ON.get(self.controller)
        if tuned_on is None or "controller" in changes:
            return dataclasses.replace(self, **changes)
        if set(tuned_gains(self.controller)) & changes.keys():
            return dataclasses.replace(self, controller="pi", **changes)
        rest = {k: changes.get(k, getattr(self, k)) for k in ("torque_limit", "omega_ref")}
        inputs = [changes.get(k, getattr(self, k)) for k in tuned_on]
        if self.controller == "soft_torque":
            return TopDrive.soft_torque(*inputs, **rest)
        inertia, kp, ki = inputs
        return TopDrive.torque_feedback(inertia, kp, ki=ki, **rest)


class _Ramp:
    """``omega_ref(tau) = omega0 min(tau / duration, 1)``, with its derivative (the table's
    slopes); a kink at ``duration``."""

    def __init__(self, omega0: float, duration: float) -> None:
        self.omega0 = V.real("omega0", omega0, gt=0)
        self.duration = V.real("duration", duration, gt=0)

    def __call__(self, tau):
        return self.omega0 * np.minimum(np.asarray(tau, dtype=float) / self.duration, 1.0)

    def derivative(self, tau):
        tau = np.asarray(tau, dtype=float)
        return np.where(tau < self.duration, self.omega0 / self.duration, 0.0)

    def __repr__(self) -> str:
        return f"ramp(omega0={self.omega0:g}, duration={self.duration:g})"


def ramp(omega0: float, duration: float) -> Callable[[ArrayLike], np.ndarray]:
    """A speed set-point rising linearly from rest to ``omega0`` over ``duration``.

    For ``TopDrive.pi(..., omega_ref=ramp(p.omega0, 20.0))`` with the start of
    :func:`at_rest`.  The set-point is tabulated like an imposed rotation; its kink at
    ``duration`` costs the scheme's order on that one step.
    """
    return _Ramp(omega0, duration)


def at_rest(params: Params, top_drive: TopDrive) -> tuple:
    """``(state0, top_state0)`` of a string at rest: bit and top stopped, the string untwisted.

    The bit is at rest on the rock (``Theta' = 0``, ``X' = 0``), the top drive too, the
    surface torque is 0 (``chi - phi = -T0``) and, where the controller has an integral,
    the motor torque is 0 as well (``z`` chosen so): the state from which a driller starts
    the rotation, with ``omega_ref`` rising from 0 (:func:`ramp`).  Pass them as
    ``simulate(params, t_end, state0=state0, top_state0=top_state0, top_drive=...)``.
    """
    V.instance("top_drive", top_drive, TopDrive, "a drillsim.TopDrive")
    if top_drive.is_stiff:
        raise ValueError("top_drive: a stiff drive turns at omega0 from the start; a start at "
                         "rest needs a controlled top drive")
    T0, omega0 = params.T0, params.omega0
    z = 0.0
    if top_drive.ki > 0.0:
        # T0 + kp e + ki z = 0 with e = omega_ref(0) - 0 - kt (0 - T0), omega_ref(0) = 0
        z = -(T0 + top_drive.kp * top_drive.kt * T0) / top_drive.ki
    return (0.0, -params.v0, 0.0, -omega0), (-T0, -omega0, z)
