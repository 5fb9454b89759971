"""A rig's top drive in field units, and its groups through the rig's scales (both ways).

A rig file may give its top drive and speed controller (``docs/control.md``)::

    [top_drive]                                 # optional
    controller = "pi"                           # pi | soft_torque | torque_feedback | stiff
    inertia = "2900 kg m^2"                     # the top drive with its gearbox and motor
    kp = "38 kN m s/rad"                        # pi: the proportional gain K_p
    ki = "100 kN m/rad"                         # pi: the integral gain K_i
    kt = "2 rpm/kN m"                           # pi, optional: a torque feedback K_t
    torque_limit = "60 kN m"                    # optional: the motor's torque limit

``controller = "soft_torque"`` takes the inertia only (and an optional torque limit):
its gains are the soft-torque tuning derived in ``docs/control.md`` for the lumped
string, ``K_p = 2 sqrt(C J)`` and ``K_i = J C / I``.  ``controller = "torque_feedback"``
takes the inertia and the speed loop's ``kp`` (``ki`` and a torque limit optional) and
adds the torque feedback of the tuning rule (:func:`drillsim.control.torque_feedback_gain`;
it needs ``K_p > sqrt(27) J sqrt(C / I)``).  ``controller = "stiff"`` is the paper's
drive (no other key).

The model's groups (``docs/control.md``) come from the rig's string stiffness ``C``
[N m/rad] and BHA inertia ``I`` [kg m^2] (:class:`~drillsim.field.Rig`; the torque scale
of :class:`~drillsim.field.PhysicalScales` is ``C`` times a radian, its time scale
``sqrt(I/C)``)::

    j = J / I,   kp = K_p / sqrt(C I),   ki = K_i / C,   kt = K_t sqrt(C I),
    torque_limit = T_lim / C

(``K_t`` in rad/s of set-point per N m of surface torque above nominal; a rig file gives
it in ``rpm/kN m``).  :meth:`RigTopDrive.model` turns a rig's drive into a
:class:`drillsim.TopDrive`, and :meth:`RigTopDrive.of` turns any
:class:`~drillsim.TopDrive` back into field units (to print a tuning in the units a
driller sets it in).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

from .._display import Display, Quantity
from ..control.top_drive import TopDrive
from ..control.tuning import TORQUE_FEEDBACK_MIN_STIFFNESS
from .._validation import check_range
from ..string.system import StringSystem
from ..string.tuning import first_mode_tuning

if TYPE_CHECKING:
    from .rig import Rig

__all__ = ["RigTopDrive", "RIG_CONTROLLERS"]

#: The controllers of a ``[top_drive]`` table.
RIG_CONTROLLERS = ("pi", "soft_torque", "torque_feedback", "stiff")

#: The range of a top drive's inertia accepted [kg m^2] (with its gearbox and motor: of
#: order 500 to 3000 on land rigs; docs/control.md "For drillers").
INERTIA_RANGE = (1.0, 1e6)
#: The range of the gains accepted: K_p [N m s/rad], K_i [N m/rad].
GAIN_RANGE = (0.0, 1e9)
#: The range of a torque feedback's gain accepted: K_t [rad/s per N m] (0 to 1000 rpm
#: per kN m).
KT_RANGE = (0.0, 0.1)
#: The range of a torque limit [kN m].
TORQUE_LIMIT_RANGE = (0.01, 1e4)


@dataclasses.dataclass(frozen=True, repr=False)
class RigTopDrive(Display):
    """A top drive and its speed controller in field units (module docstring).

    Parameters
    ----------
    controller : str
        ``"pi"``, ``"soft_torque"``, ``"torque_feedback"`` or ``"stiff"``
        (:data:`RIG_CONTROLLERS`).
    inertia : float
        ``J`` [kg m^2] (``nan`` for the stiff drive).
    kp : float
        ``K_p`` [N m s/rad]: motor torque per unit of speed error (``pi``; ``nan`` for the
        soft-torque tuning until :meth:`tuned`, and for the stiff drive).
    ki : float
        ``K_i`` [N m/rad]: motor torque per unit of integrated speed error (0 when a
        torque-feedback tuning gives none).
    kt : float
        ``K_t`` [rad/s per N m]: the speed set-point lowered per unit of surface torque
        above nominal (0: none; the torque-feedback tuning's ``nan`` until :meth:`of`).
    torque_limit_kn_m : float
        The motor's torque limit [kN m]; ``inf``: none.
    """

    controller: str
    inertia: float = math.nan
    kp: float = math.nan
    ki: float = math.nan
    kt: float = 0.0
    torque_limit_kn_m: float = math.inf

    QUANTITIES = {
        "controller": Quantity("", "the top drive's speed controller"),
        "inertia": Quantity("kg m2", "top drive inertia J (with gearbox and motor)"),
        "kp": Quantity("N m s rad-1", "proportional gain K_p on the top's speed error"),
        "ki": Quantity("N m rad-1", "integral gain K_i"),
        "kt": Quantity("rad s-1 N-1 m-1", "torque feedback gain K_t (set-point per torque)"),
        "torque_limit_kn_m": Quantity("kN m", "the motor's torque limit (inf: none)"),
    }

    def __post_init__(self):
        if self.controller not in RIG_CONTROLLERS:
            raise ValueError(f"controller = {self.controller!r} is not a controller; valid: "
                             f"{', '.join(RIG_CONTROLLERS)}")
        if self.controller == "stiff":
            return
        object.__setattr__(self, "inertia", check_range("inertia", self.inertia,
                                                        *INERTIA_RANGE, "kg m^2"))
        if self.controller == "torque_feedback" and math.isnan(self.ki):
            object.__setattr__(self, "ki", 0.0)
        if self.controller != "soft_torque" or not math.isnan(self.kp) or not math.isnan(self.ki):
            for name in ("kp", "ki"):
                unit = "N m s/rad" if name == "kp" else "N m/rad"
                value = check_range(name, getattr(self, name), *GAIN_RANGE, unit)
                object.__setattr__(self, name, value)
            if not self.kp > 0:
                raise ValueError(f"kp = {self.kp!r}: a PI needs a proportional gain > 0 N m s/rad")
        object.__setattr__(self, "kt", check_range("kt", self.kt, *KT_RANGE, "rad/s/N m"))
        if self.torque_limit_kn_m != math.inf:
            object.__setattr__(self, "torque_limit_kn_m",
                               check_range("torque_limit", self.torque_limit_kn_m,
                                           *TORQUE_LIMIT_RANGE, "kN m"))

    def model(self, rig: Rig) -> TopDrive:
        """The :class:`drillsim.TopDrive` of this drive on ``rig`` (module docstring)."""
        if self.controller == "stiff":
            return TopDrive.stiff()
        C, I = rig.stiffness, rig.inertia
        j = self.inertia / I
        limit = self.torque_limit_kn_m * 1e3 / C
        if self.controller == "soft_torque":
            return TopDrive.soft_torque(j, torque_limit=limit)
        kp, ki = self.kp / math.sqrt(C * I), self.ki / C
        if self.controller == "torque_feedback":
            least = TORQUE_FEEDBACK_MIN_STIFFNESS * self.inertia * math.sqrt(C / I)
            if not self.kp > least:
                raise ValueError(f"kp = {self.kp / 1e3:.4g} kN m s/rad: the torque-feedback "
                                 "tuning needs a speed loop with K_p > sqrt(27) J sqrt(C/I) = "
                                 f"{least / 1e3:.4g} kN m s/rad on this string "
                                 "(docs/control.md)")
            return TopDrive.torque_feedback(j, kp, ki=ki, torque_limit=limit)
        return TopDrive.pi(j, kp, ki, kt=self.kt * math.sqrt(C * I), torque_limit=limit)

    @classmethod
    def of(cls, top_drive: TopDrive, rig: Rig) -> "RigTopDrive":
        """``top_drive`` (in groups) in field units on ``rig``: the inverse of :meth:`model`.

        A tuning comes back with its gains (``kp``, ``ki``, ``kt`` given).
        """
        if not isinstance(top_drive, TopDrive):
            raise ValueError(f"top_drive must be a drillsim.TopDrive, got "
                             f"{type(top_drive).__name__}")
        if top_drive.is_stiff:
            return cls("stiff")
        C, I = rig.stiffness, rig.inertia
        return cls(top_drive.controller, top_drive.inertia * I,
                   top_drive.kp * math.sqrt(C * I), top_drive.ki * C,
                   top_drive.kt / math.sqrt(C * I), top_drive.torque_limit * C / 1e3)

    def tuned(self, rig: Rig, tuning: str = "soft_torque", *,
              string: StringSystem | None = None) -> "RigTopDrive":
        """A tuning of this drive on ``rig``, with its gains (and the same torque limit).

        ``tuning="soft_torque"``: the soft-torque PI for this drive's inertia;
        ``"torque_feedback"``: this drive's own speed loop (its ``K_p`` and ``K_i``) with
        the torque feedback of the tuning rule added (``docs/control.md``).

        ``string``: the resolved string the drive turns (a
        :class:`~drillsim.string.system.StringSystem`, e.g. ``StringSystem.of_rig(rig)``); the
        soft-torque PI is then tuned on that string's own first mode
        (:func:`~drillsim.string.tuning.first_mode_tuning`, ``docs/string.md``, "A tuning for the
        string's first mode") and comes back as a ``"pi"`` with its gains.  ``None``
        (default): the lumped string's tuning.
        """
        if self.controller == "stiff":
            raise ValueError("the stiff drive has no inertia to tune a controller for; give "
                             "[top_drive] an inertia")
        if tuning not in ("soft_torque", "torque_feedback"):
            raise ValueError(f"tuning = {tuning!r}; valid: 'soft_torque', 'torque_feedback'")
        if string is not None:
            if not isinstance(string, StringSystem):
                raise ValueError(f"string must be a drillsim.string.StringSystem or None, got "
                                 f"{type(string).__name__}")
            if tuning != "soft_torque":
                raise ValueError(f"tuning = {tuning!r}: on a resolved string (string=) only "
                                 "'soft_torque' is tuned (to the string's first mode)")
        j = self.inertia / rig.inertia
        limit = self.torque_limit_kn_m * 1e3 / rig.stiffness
        if string is not None:
            return RigTopDrive.of(first_mode_tuning(string, j, torque_limit=limit), rig)
        if tuning == "soft_torque":
            return RigTopDrive.of(TopDrive.soft_torque(j, torque_limit=limit), rig)
        if math.isnan(self.kp):
            raise ValueError("tuning = 'torque_feedback' adds a torque feedback to the drive's "
                             "own speed loop; give [top_drive] its kp (controller = \"pi\")")
        own = self.model(rig)
        return RigTopDrive.of(TopDrive.torque_feedback(j, own.kp, ki=own.ki,
                                                       torque_limit=limit), rig)

    def text(self) -> str:
        """The drive in words and field units, as a report prints it."""
        if self.controller == "stiff":
            return "stiff (the paper's drive: the top turns at the set speed)"
        name = {"pi": "PI", "soft_torque": "soft-torque tuning",
                "torque_feedback": "torque-feedback tuning"}[self.controller]
        parts = [f"{name}, inertia {self.inertia:.0f} kg m^2"]
        if not math.isnan(self.kp):
            parts.append(f"K_p = {self.kp / 1e3:.3g} kN m s/rad, "
                         f"K_i = {self.ki / 1e3:.3g} kN m/rad")
        if self.kt > 0.0:
            parts.append(f"K_t = {self.kt * 60e3 / (2.0 * math.pi):.3g} rpm/kN m")
        if math.isfinite(self.torque_limit_kn_m):
            parts.append(f"torque limit {self.torque_limit_kn_m:.3g} kN m")
        return ", ".join(parts)
