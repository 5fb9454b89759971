"""The public vocabulary of a run: modes, events and the integrator's work counters.

A trajectory of the model (2.10)-(2.12) moves through four Filippov modes
(:class:`Mode`, ``docs/model.md``); each switch between them, and bit bouncing, is an
:class:`Event` of a kind (:class:`EventKind`).  :class:`RunStats` counts the work the
integrator did.  These types are what results expose; the compiled kernel works
with their integer codes.
"""

from __future__ import annotations

import collections.abc
import dataclasses
import enum
import math
import typing

import numpy as np

if typing.TYPE_CHECKING:
    from .params import Params

__all__ = ["Model", "Status", "Mode", "EventKind", "Event", "EventList", "Threshold",
           "THRESHOLD_QUANTITIES", "RunStats"]


class _Named(str, enum.Enum):
    """A string-valued enum that prints as, hashes as and compares equal to its value."""

    def __str__(self) -> str:
        return self.value

    #: hash as the string (Enum hashes the member's name): a member and its string value
    #: are the same dictionary key
    __hash__ = str.__hash__


class _Word(_Named):
    """A :class:`_Named` that also *shows* as its string (``repr`` gives ``'finished'``): a
    run's status or system reads in a result's repr as the string it compares equal to."""

    def __repr__(self) -> str:
        return repr(self.value)


class Model(_Word):
    """The system a run integrates, chosen once per trajectory (``result.model``).

    Each is a system of the kernel (``docs/architecture.md``) with its own state,
    vector field, record and events.
    """

    #: The full model (2.10)-(2.12), axial and torsional dynamics with the delay (2.12).
    FULL = "full"
    #: Its axial dynamics under an imposed bit speed, the delay from the imposed angle
    #: (section 6.1).
    ROTATION = "rotation"
    #: Its axial dynamics under an imposed delay ``tau_n(tau)`` (section 6.1; the fast
    #: subsystem (4.3)-(4.5) is the constant case).
    DELAY = "delay"
    #: The reduced torsional model (5.3)/(5.7), ``phi'' + phi = -(1 - beta) lam <g>``.
    REDUCED = "reduced"
    #: The full model with the top drive as a second inertia above the string spring,
    #: turned by a motor under a speed controller (``docs/control.md``).
    TOP_DRIVE = "top_drive"
    #: The full model's bit at the bottom of a string resolved along its length, a
    #: Craig-Bampton reduction of its torsional line with the top stiff (``docs/string.md``).
    STRING = "string"
    #: The string resolved along its length with a controlled top drive at its top (the
    #: top drive's inertia and speed controller above the resolved string,
    #: ``docs/string.md``, "A top drive on the string").
    DRIVEN_STRING = "driven_string"

    @property
    def has_axial(self) -> bool:
        """Whether the system integrates the axial dynamics (``u``, ``u'``, the axial stick)."""
        return self is not Model.REDUCED

    @property
    def has_torsion(self) -> bool:
        """Whether the bit's speed is a state of the system (not imposed)."""
        return self in (Model.FULL, Model.REDUCED, Model.TOP_DRIVE, Model.STRING,
                        Model.DRIVEN_STRING)


class Status(_Word):
    """How a run ended (``result.status``); compares equal to its string."""

    #: Reached the requested end (a time or a number of revolutions).
    FINISHED = "finished"
    #: Bit bouncing, the depth of cut reached zero (2.19), where the model stops being valid.
    BOUNCED = "bounced"
    #: Stopped on a requested event (``stop_on=``).
    STOPPED = "stopped"
    #: The integration failed (the message says why).
    FAILED = "failed"
    #: Interrupted by Ctrl-C, the run so far, which can be continued.
    INTERRUPTED = "interrupted"
    #: ``W0 <= lam``: the bit does not cut, nothing was integrated.
    NOT_DRILLING = "not_drilling"


class Mode(enum.IntEnum):
    """Mode of the bit (``docs/model.md``, section 2.2 of the paper).

    The recorded ``mode`` array of a result holds these values.
    """

    #: ``X' > 0``: the bit moves down, wearflat in contact, ``g = 0``.
    SLIP_DOWN = 0
    #: ``X' < 0``: the bit lifts, wearflat contact lost, ``g = 1``.
    SLIP_UP = 1
    #: ``X' = 0`` held while turning, ``g = n Delta / lam`` in [0, 1] (2.14)-(2.16).
    AXIAL_STICK = 2
    #: ``Theta' = X' = 0``: the bit has stopped (2.17)-(2.18).
    TORSIONAL_STICK = 3

    @property
    def label(self) -> str:
        """The lower-case name used in events and tables, e.g. ``"axial_stick"``."""
        return self.name.lower()


class EventKind(_Named):
    """Kind of an :class:`Event`; compares equal to its string value."""

    #: ``X'`` reached 0 and the bit sticks axially (2.15).
    AXIAL_STICK = "axial_stick"
    #: Into downward slip, from axial stick or crossing ``X' = 0`` downward.
    SLIP_DOWN = "slip_down"
    #: Into upward slip (the wearflat loses contact).
    SLIP_UP = "slip_up"
    #: ``Theta'`` reached 0: the bit stops turning (2.17)-(2.18).
    TORSIONAL_STICK = "torsional_stick"
    #: The torque overcomes the reaction and the bit turns again.
    TORSIONAL_SLIP = "torsional_slip"
    #: The depth of cut reached 0, bit bouncing (2.19); the run stops there.
    BOUNCE = "bounce"
    #: The bit speed crossed the friction law's cutoff (reduced model only).
    CUTOFF = "cutoff"


class Event(typing.NamedTuple):
    """One event of a run: the located time and the kind.

    A plain tuple ``(t, kind)`` too: ``t, kind = event`` works, and ``kind``
    compares equal to its string (``event.kind == "axial_stick"``).  The event of a
    user's :class:`Threshold` has the threshold as its kind (equal to its name).
    """

    t: float
    kind: EventKind | Threshold


class EventList(collections.abc.Sequence):
    """The stored events of a run, in order: a sequence of :class:`Event`.

    Kept as the integrator stores them (an array of times and one of kind codes) and
    turned into :class:`Event` tuples only when first read, so that finishing or
    interrupting a run costs the same at any number of events (Ctrl-C answers at once
    after a run of millions of events) and a run's events take 16 bytes each.  Equal to
    a list of the same events (``+`` makes one); :meth:`times_of` selects one kind
    without building any.  Not itself JSON: ``list(result.events)`` is.

    Parameters
    ----------
    times : ndarray of float
        The located times.
    codes : ndarray of int
        The integrator's code of each event.
    kinds : dict
        Code -> :class:`EventKind` or :class:`Threshold`.
    """

    def __init__(self, times: np.ndarray, codes: np.ndarray, kinds: dict) -> None:
        self._times = np.asarray(times, dtype=float)
        self._codes = np.asarray(codes, dtype=np.int64)
        self._kinds = kinds
        self._events = None

    def _list(self) -> list:
        if self._events is None:
            kinds = self._kinds
            self._events = [Event(t, kinds[c])
                            for t, c in zip(self._times.tolist(), self._codes.tolist())]
        return self._events

    def __len__(self) -> int:
        return self._times.size

    def __getitem__(self, index):
        return self._list()[index]

    def __iter__(self):
        return iter(self._list())

    def __eq__(self, other) -> bool:
        if isinstance(other, (list, tuple, EventList)):
            return self._list() == list(other)
        return NotImplemented

    __hash__ = None

    def __add__(self, other):
        """The events of two runs one after the other, as a list."""
        return self._list() + list(other)

    def __radd__(self, other):
        return list(other) + self._list()

    def __repr__(self) -> str:
        return repr(self._list())

    def times_of(self, kind: EventKind | Threshold) -> np.ndarray:
        """The times of the events of ``kind`` (a member, or a run's threshold), in order."""
        codes = [c for c, k in self._kinds.items() if k == kind]
        return self._times[np.isin(self._codes, codes)].copy()


#: The recorded quantities a :class:`Threshold` can watch: the result's arrays of the
#: same name (``t``, ``u``, ``du``, ``phi``, ``dphi``, ``g``, ``delta`` the depth of cut,
#: ``wob`` and ``torque`` on bit) and ``bit_speed``, ``Theta' = omega0 + phi'``.  Values
#: are the kernel's rows of :mod:`drillsim.kernel.layout` (``R_*``); the delay ``tau_n``
#: is not among them (a threshold on it is one on the bit speed).
THRESHOLD_QUANTITIES = {"t": 0, "u": 1, "du": 2, "phi": 3, "dphi": 4, "bit_speed": 4, "g": 6,
                        "delta": 7, "wob": 8, "torque": 9}
_DIRECTIONS = {"rising": 1, "falling": -1, "either": 0}


@dataclasses.dataclass(frozen=True, eq=False)
class Threshold:
    """A user's event: a recorded quantity reaching a level, located like the built-in events.

    Pass thresholds to :func:`drillsim.simulate` as ``stop_on=`` (the run stops at the
    first one, ``status == "stopped"``) or ``record_events=`` (stored in ``events``,
    stopping only if ``terminal``); no kernel code changes for a new threshold.  The
    crossing is located on the integrator's own sub-step to ``dt**5`` in time, as a
    switch is (``docs/numerics.md``); it changes no mode and is no kink.

    Parameters
    ----------
    quantity : str
        One of :data:`THRESHOLD_QUANTITIES` (dimensionless, the paper's scaling:
        ``wob`` the weight on bit, ``torque`` the torque on bit, ``delta`` the depth of
        cut, ``bit_speed`` ``omega0 + phi'``, ``t`` the time).
    level : float
        The level, finite.
    direction : {"either", "rising", "falling"}
        The crossings that count.
    terminal : bool
        Whether the run stops at the first crossing that counts (always, in ``stop_on``).
    name : str, optional
        The event's kind in ``events`` and ``events_of``; default e.g. ``"wob rising 4"``.

    Examples
    --------
    >>> import drillsim
    >>> p = drillsim.Params.preset("fig11")
    >>> r = drillsim.simulate(p, 30.0, dt=4e-3, stop_on=Threshold("wob", 4.0, "rising"))
    >>> r.status, round(float(r.wob[-1]), 6)
    ('stopped', 4.0)
    """

    quantity: str
    level: float
    direction: str = "either"
    terminal: bool = False
    name: str = ""

    def __post_init__(self):
        if self.quantity not in THRESHOLD_QUANTITIES:
            raise ValueError(f"Threshold: quantity = {self.quantity!r} is not a recorded "
                             f"quantity; valid: {', '.join(THRESHOLD_QUANTITIES)}")
        try:
            level = float(self.level)
        except (TypeError, ValueError):
            level = float("nan")
        if not math.isfinite(level) or isinstance(self.level, bool):
            raise ValueError(f"Threshold: level = {self.level!r} must be a finite number")
        if self.direction not in _DIRECTIONS:
            raise ValueError(f"Threshold: direction = {self.direction!r}; valid: "
                             f"{', '.join(_DIRECTIONS)}")
        if not isinstance(self.terminal, bool):
            raise ValueError(f"Threshold: terminal = {self.terminal!r} must be True or False")
        if not isinstance(self.name, str):
            raise ValueError(f"Threshold: name = {self.name!r} must be a string")
        object.__setattr__(self, "level", level)
        if not self.name:
            object.__setattr__(self, "name", f"{self.quantity} {self.direction} {level:g}")

    @property
    def sign(self) -> int:
        """The direction as the kernel codes it (+1 rising, -1 falling, 0 either)."""
        return _DIRECTIONS[self.direction]

    def kernel_row(self, params: Params) -> tuple:
        """``(row, level)`` in the kernel's terms (``bit_speed`` is ``phi'`` + ``omega0``)."""
        level = self.level - params.omega0 if self.quantity == "bit_speed" else self.level
        return THRESHOLD_QUANTITIES[self.quantity], level

    def stopping(self) -> "Threshold":
        """This threshold, terminal (what ``stop_on=`` makes of it)."""
        return self if self.terminal else dataclasses.replace(self, terminal=True)

    def __eq__(self, other):
        if isinstance(other, str):
            return self.name == other
        if isinstance(other, Threshold):
            return (self.quantity, self.level, self.direction, self.terminal, self.name) == (
                other.quantity, other.level, other.direction, other.terminal, other.name)
        return NotImplemented

    def __hash__(self):
        return hash(self.name)

    def __str__(self) -> str:
        return self.name


@dataclasses.dataclass(frozen=True)
class RunStats:
    """Work done by the integrator over one run (or one continuation).

    Attributes
    ----------
    grid_steps : int
        Steps of the fixed grid completed.
    steps : int
        Accepted integration steps, counting each piece of a grid step that an
        event cut.
    rhs_evaluations : int
        Right-hand-side evaluations (four per Runge-Kutta step, trial steps of the
        event location included).
    switches : int
        Mode switches (every event but bouncing's stop and the reduced model's cutoff).
    events : int
        Events of every kind, also those beyond the stored ones (see ``events_stored``).
    events_stored : int
        Events kept in the result's ``events`` list (bounded by ``max_events``).
    breakpoints : int
        Steps cut where the delayed point passed a past switch.
    location_iterations : int
        Trial sub-steps of the event location (Illinois iterations).
    counts : dict
        Events per kind (``EventKind`` value -> count), stored or not.
    """

    grid_steps: int
    steps: int
    rhs_evaluations: int
    switches: int
    events: int
    events_stored: int
    breakpoints: int
    location_iterations: int
    counts: dict

    def __add__(self, other: "RunStats") -> "RunStats":
        counts = dict(self.counts)
        for kind, count in other.counts.items():
            counts[kind] = counts.get(kind, 0) + count
        values = {f.name: getattr(self, f.name) + getattr(other, f.name)
                  for f in dataclasses.fields(self) if f.name != "counts"}
        return RunStats(counts=counts, **values)
