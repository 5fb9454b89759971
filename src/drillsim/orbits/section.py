"""The return maps on the torsional stick exit, for the full model and the reduced model.

The section is the instant the bit starts to turn again after a torsional stick
(2.17)-(2.18): ``Theta' = 0``, ``X' = 0``, and the twist equals the frozen reaction.  It
is a natural Poincare section for stick-slip: every stick-slip orbit crosses it once
per cycle, transversally (``Theta''`` turns positive there), and the stick has already
collapsed the rates, so the state on it is small.

* Full model (2.10)-(2.12): the state there is the bottom-hole profile over the last
  blade spacing (:class:`~drillsim.orbits.profile.Profile`).  Not the deviations
  ``u, phi`` as they stand: over a cycle the mean rate of penetration differs from the
  nominal ``v0`` (averaging the axial equation gives ``<delta> = W0 - lam <c>``), so
  ``u`` drifts, while the profile relative to the bit and ``phi`` repeat.
* Reduced model (5.7): the state is ``(phi, phi')`` and on the section both are fixed,
  ``phi' = -omega0`` and ``phi = -(1 - beta) lam <g>(0)`` (the stick ends when the twist
  overcomes that reaction), so the return map is constant: every stick-slip orbit of
  (5.7) passes through the same point, and its Floquet multipliers on the section are 0.

One evaluation runs the integrator (:func:`drillsim.simulate`) from the section to the
next torsional stick and through it to the exit.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .. import contact
from ..control.top_drive import TopDrive
from ..events import Model, Status
from ..model import default_dt, simulate
from ..params import Params
from ..string.reduction import Reduction
from ..string.system import StringSystem
from ..torsional import simulate as simulate_reduced
from .exit import exit_angle
from .profile import Trace, trace_from_run

if TYPE_CHECKING:
    from collections.abc import Callable
    from ..result import SimulationResult
    from .profile import Profile

__all__ = ["NoReturn", "Crossing", "FullSection", "ReducedSection", "IteratedSection", "MODELS",
           "MAX_CYCLES"]

#: The models a section map exists for.
MODELS = (Model.FULL, Model.REDUCED)

#: Largest number of stick exits per period of an iterated section map.
MAX_CYCLES = 16

#: Longest slip allowed before the orbit is declared not to return to the section, in
#: torsional periods ``2 pi`` (the slow time scale of section 3).
MAX_SLIP_PERIODS = 12


class NoReturn(RuntimeError):
    """The run from the section did not come back to it.

    Attributes
    ----------
    reason : str
        ``"no_stick"`` (the bit kept turning: the orbit has no torsional stick, or
        settled elsewhere), ``"bounced"`` (the depth of cut reached zero, (2.19)),
        ``"failed"`` (the integrator reported a failure), ``"invalid"`` (the state is not
        a profile: its angles are out of order, as after too long a Newton step).
    time : float
        How long the run went.
    """

    def __init__(self, reason: str, message: str, time: float) -> None:
        super().__init__(message)
        self.reason = reason
        self.time = time


@dataclasses.dataclass
class Crossing:
    """One trip from the section back to it.

    Attributes
    ----------
    period : float
        Time from the exit to the next exit.
    stick_time : float
        Duration of the stick that ends the trip.
    trace : Trace or None
        The profile at the arrival as the run wrote it (full model).
    slip : SimulationResult
        The run of the slip, from the exit to the stick entry (of the last lap).
    stick : SimulationResult
        The run through the stick to the exit (of the last lap).
    laps : tuple of Crossing
        For an iterated map (:class:`IteratedSection`), the trips from one exit to the
        next, in order (their ``period`` and ``stick_time`` sum to this one's); empty
        for a single trip.
    """

    period: float
    stick_time: float
    trace: Trace | None
    slip: object
    stick: object
    laps: tuple = ()

    @property
    def events(self) -> list:
        """The events of the slips of every lap, in order."""
        return [e for lap in (self.laps or (self,)) for e in lap.slip.events]


class FullSection:
    """The return map of the full model on the torsional stick exit.

    Parameters
    ----------
    params : Params
    dt : float, optional
        Step of the integrator (default :func:`drillsim.default_dt`).
    top_drive : TopDrive, optional
        A controlled top drive (``docs/control.md``): the section state then holds its
        speed and the controller's integral at the exit too (its angle is fixed there,
        the string's torque just overcoming the reaction).  Without an integral gain
        (``ki = 0``) the integral feeds nothing back and only drifts by each period's
        mean error, so it is no state of an orbit: the section holds it at 0.
    string : StringSystem or Reduction, optional
        The string above the bit resolved along its length (``docs/string.md``, the
        stiff top): the section state then holds its kept modes' coordinates and rates at
        the exit too, and the bit's angle there is where the torque holding the bit
        vanishes with the modes as they are (:mod:`drillsim.orbits.exit`), no longer
        the lumped reaction.  With a controlled ``top_drive`` too, the string's top is
        that drive (``simulate(..., string=, top_drive=)``), and the state holds both
        the drive's and the modes' (a drive with a speed schedule ``omega_ref`` is
        refused: the map would not be autonomous).
    """

    model = Model.FULL

    def __init__(self, params: Params, dt: float | None = None,
                 top_drive: TopDrive | None = None,
                 string: StringSystem | Reduction | None = None) -> None:
        self.params = params
        self.dt = default_dt(params) if dt is None else dt
        self.top_drive = None if top_drive is None or top_drive.is_stiff else top_drive
        if string is not None and not isinstance(string, StringSystem):
            string = StringSystem.of(string)
        if string is not None and string.axial is not None:
            raise ValueError("string: the section map is defined on the torsional string with "
                             "the paper's axial bit; this string resolves its axial line too "
                             "(StringSystem.axial), whose modes the section does not carry "
                             "(docs/string.md, \"The axial string\")")
        if string is not None and self.top_drive is not None and \
                self.top_drive.omega_ref is not None:
            raise ValueError("top_drive: the section map on a string needs a drive without a "
                             "speed schedule (omega_ref=None): with one the map changes with "
                             "time")
        self.string = string
        self.max_time = MAX_SLIP_PERIODS * 2.0 * math.pi

    def start(self, state: Profile | Trace) -> dict:
        """The top drive's arguments of :func:`drillsim.simulate` from a section state.

        None for the stiff drive; else the drive and its state at the exit, at the angle
        where the string's torque equals the reaction (``chi - phi = -phi(0)``, with
        :func:`~drillsim.orbits.profile.section_history` putting ``phi(0)`` at the
        reaction); on a resolved string, the string and its modes' state at the exit.
        """
        out = {}
        if self.string is not None:
            modes = np.asarray(state.string, dtype=float)
            if modes.size != 2 * self.string.modes:
                raise NoReturn("invalid", "the section state has no state of the string's "
                               f"{self.string.modes} modes", 0.0)
            out = {"string": self.string, "string_state0": tuple(modes)}
        if self.top_drive is None:
            return out
        top = self._top(state)
        return dict(out, top_drive=self.top_drive, top_state0=(0.0, float(top[0]), float(top[1])))

    def _top(self, state: Profile | Trace) -> np.ndarray:
        """The top drive's ``(chi', z)`` of ``state``, ``z`` held at 0 for ``ki = 0``."""
        top = np.array(state.top, dtype=float)
        if top.size != 2:
            raise NoReturn("invalid", "the section state has no top-drive state", 0.0)
        if self.top_drive.ki == 0.0:
            top[1] = 0.0
        return top

    def exit_angle(self, state: Profile | Trace) -> Callable[[float], float] | None:
        """``n Delta -> phi`` at the exit of ``state`` on a resolved string
        (:func:`drillsim.orbits.exit.exit_angle` with the state's modes, and its top
        drive's state), None for the lumped string (``phi`` is the reaction)."""
        if self.string is None:
            return None
        top = None if self.top_drive is None else self._top(state)
        return exit_angle(self.params, self.string, self.top_drive,
                          np.asarray(state.string, dtype=float), top)

    def _held(self, crossing: Crossing) -> Crossing:
        """``crossing`` with the controller's integral held at 0 where it feeds nothing
        back (``ki = 0``, class docstring)."""
        if self.top_drive is None or self.top_drive.ki != 0.0 or crossing.trace is None:
            return crossing
        top = np.array(crossing.trace.top, dtype=float)
        top[1] = 0.0
        return dataclasses.replace(crossing, trace=dataclasses.replace(crossing.trace, top=top))

    def cross(self, state: Profile, record_every: int = 0) -> Crossing:
        """Run from the section state ``state`` (a profile or a trace) back to the section.

        The history marks the profile's kinks, so the integrator cuts its steps where the
        delay brings them back, as it does for the switches it has seen itself.
        """
        if not state.valid():
            raise NoReturn("invalid", "the profile's kinks are out of order", 0.0)
        state0, history = state.history(self.params, self.exit_angle(state))
        slip = simulate(self.params, t_end=self.max_time, dt=self.dt, state0=state0,
                        history=history, stop_on=("torsional_stick",),
                        record_every=record_every, **self.start(state))
        _check_slip(slip, self.max_time)
        return self._held(_arrival(slip, period=None))

    def first_crossing(self, result: SimulationResult) -> Crossing:
        """Continue ``result`` to its next torsional stick exit; returns the :class:`Crossing`."""
        slip = result.continue_to(t_end=result.t_final + self.max_time,
                                  stop_on=("torsional_stick",), record_every=0)
        _check_slip(slip, self.max_time)
        return self._held(_arrival(slip, period=math.nan))


class ReducedSection:
    """The (constant) return map of the reduced model (5.7) on the torsional stick exit.

    Parameters
    ----------
    params : Params
    dt : float, optional
        Step of the integrator (default :func:`drillsim.default_dt`).
    law, cutoff : str
        As in :func:`drillsim.torsional.simulate`.
    """

    model = Model.REDUCED

    def __init__(self, params: Params, dt: float | None = None, law: str = "analytical",
                 cutoff: str = "omega_s") -> None:
        self.params = params
        self.dt = default_dt(params) if dt is None else dt
        self.law = law
        self.cutoff = cutoff
        self.max_time = MAX_SLIP_PERIODS * 2.0 * math.pi

    def exit_state(self) -> tuple:
        """``(phi, phi')`` on the section: the reaction at rest and ``-omega0``."""
        from ..torsional import G_a, numerical_law

        p = self.params
        if self.law == "analytical":
            gbar = G_a(0.0, p, cutoff=self.cutoff)
        else:
            gbar = float(numerical_law(p)(0.0))
        return float(contact.averaged_reaction(gbar, p)), -p.omega0

    def _simulate(self, t_end, record_every, stop_on=()):
        return simulate_reduced(self.params, t_end=t_end, dt=self.dt, law=self.law,
                                cutoff=self.cutoff, state0=self.exit_state(),
                                record_every=record_every, stop_on=stop_on)

    def cross(self, state: tuple | None = None, record_every: int = 0) -> Crossing:
        """Run from the section back to it (``state`` is ignored: the section is a point)."""
        slip = self._simulate(self.max_time, record_every, stop_on=("torsional_stick",))
        _check_slip(slip, self.max_time)
        stick = slip.continue_to(t_end=slip.t_final + 1e6, stop_on=("torsional_slip",))
        return Crossing(period=stick.t_final, stick_time=stick.t_final - slip.t_final,
                        trace=None, slip=slip, stick=stick)


class IteratedSection:
    """The return map of the full model iterated ``cycles`` times: ``cycles`` stick exits per period.

    A periodic orbit that sticks ``k`` times per period (period-``k`` stick-slip: the
    spacing of the stick exits repeats every ``k`` exits) is a fixed point of ``P^k``, not of
    ``P``.  One evaluation is one run from the section state through ``k`` sticks: the
    first trip by :meth:`FullSection.cross` (the history given by the state), the next
    ones continuing the same run (:meth:`FullSection.first_crossing`), so the integrator
    knows all of its past, as in a long simulation.

    Parameters
    ----------
    section : FullSection
    cycles : int
        Stick exits per period, ``1 <= cycles <=`` :data:`MAX_CYCLES`.
    """

    model = "full"

    def __init__(self, section: FullSection, cycles: int) -> None:
        self.section = section
        self.cycles = cycles
        self.params = section.params
        self.dt = section.dt
        self.max_time = section.max_time

    def cross(self, state: Profile, record_every: int = 0) -> Crossing:
        """Run from the section state ``state`` through ``cycles`` stick exits.

        The returned :class:`Crossing` holds the whole period (``period`` and
        ``stick_time`` summed over the laps), the last lap's runs and trace, and the
        laps themselves.
        """
        laps = [self.section.cross(state, record_every)]
        for _ in range(self.cycles - 1):
            before = laps[-1].stick
            lap = self.section.first_crossing(before)
            laps.append(dataclasses.replace(lap, period=lap.stick.t_final - before.t_final))
        return Crossing(period=sum(lap.period for lap in laps),
                        stick_time=sum(lap.stick_time for lap in laps), trace=laps[-1].trace,
                        slip=laps[-1].slip, stick=laps[-1].stick, laps=tuple(laps))

    def first_crossing(self, result: SimulationResult) -> Crossing:
        """Continue ``result`` to its next torsional stick exit (one lap: the start of a period)."""
        return self.section.first_crossing(result)


def _arrival(slip, period):
    """Through the stick that ended ``slip`` to the exit: the :class:`Crossing`."""
    stick = slip.continue_to(t_end=slip.t_final + 1e6, stop_on=("torsional_slip",))
    try:
        trace = trace_from_run(stick, slip.t_final)
    except ValueError as exc:
        raise NoReturn("invalid", str(exc), stick.t_final) from None
    return Crossing(period=stick.t_final if period is None else period,
                    stick_time=stick.t_final - slip.t_final, trace=trace, slip=slip,
                    stick=stick)


def _check_slip(run, max_time):
    if run.status == Status.STOPPED:
        return
    if run.bounced:
        raise NoReturn("bounced", f"the bit bounced at tau = {run.t_bounce:.6g} before it "
                       "stuck again (the depth of cut reached zero, (2.19))", run.t_final)
    if run.status == Status.FINISHED:
        raise NoReturn("no_stick", f"the bit did not stick again within {max_time:.4g} time "
                       "units after the section (no torsional stick on this orbit)",
                       run.t_final)
    raise NoReturn("failed", f"the integrator failed after the section: {run.message}",
                   run.t_final)
