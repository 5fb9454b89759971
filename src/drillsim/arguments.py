"""The arguments every simulation driver shares, checked: :class:`RunArguments`.

Below the results (:meth:`SimulationResult.continue_to
<drillsim.result.SimulationResult.continue_to>` checks a continuation's arguments with
these) and the drivers (:mod:`drillsim.driver`, :func:`drillsim.simulate`,
:func:`drillsim.torsional.simulate`), which validate their shared arguments here before
any work is done.
"""

from __future__ import annotations

import collections.abc
import dataclasses
import math
from typing import TYPE_CHECKING

from . import _validation as V
from .events import EventKind, Threshold
from .integrator import DEFAULT_MAX_EVENTS, DEFAULT_TIME_LIMIT
from .kernel import layout as L
from .params import Params

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence
    from .integrator import Progress

__all__ = ["RunArguments", "StepLimit", "stability_limit", "step_value", "stop_mask", "thresholds_of",
           "record_every_value", "initial_state", "STOPPABLE", "RK4_IMAGINARY_LIMIT"]

#: The event kinds a run can be stopped on (``stop_on=``).
STOPPABLE = tuple(k.value for k in EventKind)


def record_every_value(value: int, name: str = "record_every") -> int:
    """A sampling interval: an integer ``>= 0`` that fits the kernel's counters."""
    return V.integer(name, value, ge=0, le=2 ** 62, valid=f"{name} >= 0, below 2**62")


def stop_mask(stop_on: str | Threshold | Iterable[str | Threshold]) -> int:
    """The kernel's bit mask of the event kinds in ``stop_on`` (a kind or an iterable; its
    thresholds are :func:`thresholds_of`'s)."""
    kinds = V.names("stop_on", [k for k in _items(stop_on) if not isinstance(k, Threshold)],
                    STOPPABLE)   # an EventKind is its string
    mask = 0
    for kind in kinds:
        mask |= 1 << L.EVENT_CODES[EventKind(kind)]
    return mask


def _items(value, name="stop_on"):
    """The items of ``stop_on`` or ``record_events``: one kind or threshold, or a sequence."""
    if isinstance(value, (str, Threshold)):
        return [value]
    if isinstance(value, (bytes, dict)) or not isinstance(value, collections.abc.Iterable):
        raise ValueError(f"{name} must be a name, a drillsim.Threshold or a sequence of them "
                         f"(names among {', '.join(STOPPABLE)}); got {value!r}")
    return list(value)


def thresholds_of(stop_on: str | Threshold | Iterable[str | Threshold],
                  record_events: Threshold | Iterable[Threshold] = ()) -> tuple:
    """The user's events of a run: the thresholds of ``stop_on`` (made terminal) and those
    of ``record_events`` (as given), each a :class:`~drillsim.events.Threshold`."""
    recorded = _items(record_events, "record_events")
    for item in recorded:
        if not isinstance(item, Threshold):
            raise ValueError(f"record_events: {item!r} is not a drillsim.Threshold (the "
                             "built-in events are always recorded)")
    out = tuple(k.stopping() for k in _items(stop_on) if isinstance(k, Threshold))
    out += tuple(recorded)
    names = [t.name for t in out]
    duplicated = sorted({n for n in names if names.count(n) > 1})
    if duplicated:
        raise ValueError(f"stop_on/record_events: two thresholds named {duplicated[0]!r}; give "
                         "each its own name=")
    clash = sorted(set(names) & set(STOPPABLE))
    if clash:
        raise ValueError(f"stop_on/record_events: a threshold may not be named like the event "
                         f"kind {clash[0]!r}")
    return out


@dataclasses.dataclass(frozen=True)
class StepLimit:
    """A stability limit of a system's own on a fixed step (a top drive's, a string's).

    Attributes
    ----------
    value : float
        The largest stable step.
    what : str
        Whose limit it is, as the refusal names it (``"the string"``).
    why : str
        What makes it the fastest motion of the model.
    page : str
        The page that says more (``"docs/string.md"``).
    """

    value: float
    what: str
    why: str
    page: str


@dataclasses.dataclass(frozen=True)
class RunArguments:
    """The validated arguments every driver shares.

    Built by :meth:`validate`, which raises a ``ValueError`` naming the argument.
    """

    t_end: float
    dt: float | None
    record_every: int
    revolutions: float | None
    stop_mask: int
    progress: object
    time_limit: float
    max_events: int
    thresholds: tuple = ()

    @classmethod
    def validate(cls, params: Params, t_end: float | None, dt: float | None, record_every: int,
                 revolutions: float | None, stop_on: str | Iterable[str], *,
                 record_events: Threshold | Iterable[Threshold] = (),
                 progress: bool | Callable[[Progress], object] | None = None,
                 time_limit: float = DEFAULT_TIME_LIMIT, max_events: int = DEFAULT_MAX_EVENTS,
                 default_dt: Callable[[Params], float] | None,
                 own_limit: StepLimit | None = None) -> RunArguments:
        """Check the shared arguments.

        ``default_dt(params)`` is the step when ``dt`` is None; a ``default_dt`` of None
        leaves ``dt`` None (the step is then chosen for a tolerance).  ``own_limit``: the
        system's own limit on a fixed step (:func:`step_value`).
        """
        V.instance("params", params, Params, "a drillsim.Params")
        if t_end is None and revolutions is None:
            raise ValueError("give t_end (dimensionless end time) or revolutions")
        t_end = math.inf if t_end is None else V.real("t_end", t_end, gt=0)
        if revolutions is not None:
            revolutions = V.real("revolutions", revolutions, gt=0)
        if dt is None and default_dt is not None:
            dt = default_dt(params)
        if dt is not None:
            dt = step_value(params, dt, own_limit=own_limit)
        if not (progress is None or isinstance(progress, bool) or callable(progress)):
            raise ValueError(f"progress must be True, False or a callable, got {progress!r}")
        time_limit = V.real("time_limit", time_limit, gt=0, allow_inf=True,
                            valid="time_limit > 0 seconds (inf: no limit)")
        max_events = V.integer("max_events", max_events, ge=0, le=2 ** 62)
        return cls(t_end, dt, record_every_value(record_every), revolutions,
                   stop_mask(stop_on), progress, time_limit, max_events,
                   thresholds_of(stop_on, record_events))


#: RK4 is stable for ``y' = i w y`` while ``|w dt| <= 2 sqrt(2)``.
RK4_IMAGINARY_LIMIT = 2.0 * math.sqrt(2.0)


def stability_limit(params: Params) -> float:
    """The largest step the scheme can take: ``2 sqrt(2) / sqrt(n psi)``.

    RK4's stability region reaches ``2 sqrt(2)`` along the imaginary axis.  The fastest
    oscillation of the model is the axial one, at the frequency ``sqrt(n psi)`` of
    (2.10) (1 in the stretched time of section 4); the torsional one has frequency 1
    (2.11); so ``dt sqrt(n psi) <= 2 sqrt(2)`` (and ``dt <= 2 sqrt(2)``).  Beyond it a
    run grows without bound or turns the bit backwards while looking like a result.
    """
    return RK4_IMAGINARY_LIMIT / max(params.sqrt_npsi, 1.0)


def step_value(params: Params, dt: float, name: str = "dt",
               own_limit: StepLimit | None = None) -> float:
    """A step within every limit of the run: :func:`stability_limit` (the axial
    oscillation), ``dt < tau_n0 / 4`` (the delay resolved) and the system's own
    ``own_limit`` (a top drive's or a string's fastest motion).

    A step beyond one is refused by the smallest of them, whose range is the run's valid
    range, with the others named too.
    """
    dt = V.real(name, dt, gt=0)
    resolution = params.tau_n0 / 4
    axial = StepLimit(stability_limit(params), "the scheme",
                      f"RK4 needs {name} sqrt(n psi) <= 2 sqrt(2): the axial oscillation, "
                      "frequency sqrt(n psi), is the fastest of the model", "docs/numerics.md")
    stable = sorted([axial] + ([] if own_limit is None else [own_limit]),
                    key=lambda limit: limit.value)
    named = [f"{limit.what} allows {name} <= {limit.value:.6g}" for limit in stable]
    if not dt < resolution and resolution <= stable[0].value:
        raise ValueError(f"{name} = {dt!r} is out of range; valid range: 0 < {name} < "
                         f"tau_n0/4 = {resolution:.6g} (the delay must span several steps; "
                         f"{'; '.join(named)})")
    smallest = stable[0]
    if dt > smallest.value:
        others = named[1:] + [f"the delay's resolution allows {name} < {resolution:.6g}"]
        raise ValueError(f"{name} = {dt!r} is beyond the stability limit of {smallest.what}: "
                         f"{name} <= {smallest.value:.6g} here ({smallest.why}; "
                         f"{'; '.join(others)}); {smallest.page}")
    return dt


def initial_state(params: Params, dphi0: float | None,
                  state0: Sequence[float] | None) -> list[float]:
    """The initial ``[u, u', phi, phi']``: ``state0``, or the nominal state kicked by ``dphi0``.

    The default kick is ``phi'(0) = 1e-3 omega0`` (``docs/model.md``).
    """
    if state0 is None:
        if dphi0 is None:
            dphi0 = 1e-3 * params.omega0
        dphi0 = V.real("dphi0", dphi0, ge=-params.omega0,
                       valid=f"dphi0 >= -omega0 = {-params.omega0:g}")
        state = [0.0, 0.0, 0.0, dphi0]
    else:
        state = list(V.real_vector("state0", state0, 4, labels=("u", "du", "phi", "dphi")))
    if params.omega0 + state[3] < 0.0:
        raise ValueError(f"state0: dphi = {state[3]!r} < -omega0 would turn the bit backwards; "
                         f"valid range: dphi >= {-params.omega0:g}")
    return state
