"""Attractors from every start: a family of starts at each parameter value, their attractors told apart.

A brute-force map, and each of the two sweeps of :func:`~drillsim.orbits.hysteresis`,
sees one attractor per parameter value: the one its start falls into.  Where several
coexist, the others are missed (at Figure 11's ``omega0 = 1`` both sweeps see a small
torsional oscillation, while the bit slowed almost to a stop settles on a period-2
stick-slip).  :func:`attractors` runs, at every value, a family of starts
(:func:`starts`):

* the two sweeps carrying the state up and down (:func:`~drillsim.orbits.hysteresis`);
* the paper's start, nominal drilling with the rotary kick ``phi'(0) = 1e-3 omega0``
  (``docs/model.md``), near the equilibrium;
* the nearly stopped bit, ``phi'(0) = -0.9 omega0``;
* seeded perturbations of the rotary speed, ``phi'(0) = omega0 U(-0.95, 1)``.

On the resolved string (``string=``) the fixed starts kick the bit alone, the string's
modes at rest (the string in its static shape between the top and the kicked bit), a
controlled top drive at its nominal state; the sweeps carry both.

Each run is classified (:func:`kind`) as ``"equilibrium"`` (``Theta'`` varies by less
than ``1e-3 omega0``), ``"oscillation"`` (it varies more, never reaching 0),
``"period-k"`` (stick-slip whose stick-exit spacing repeats every ``k <= 8`` exits to
``1e-6`` of its mean: a period-``k`` orbit of the section map, which
:func:`~drillsim.orbits.periodic_orbit` with ``cycles=k`` finds), ``"irregular"``
(stick-slip whose spacing repeats for no ``k <= 8`` over the measured window:
quasi-periodic, chaotic, or of a longer period; the criterion does not tell these
apart), ``"stick_slip"`` (fewer than four stick exits in the window: not classified),
``"bouncing"`` or ``"failed"``.  The ``1e-6`` is well above the spread of a
settled periodic orbit (``1e-9`` to ``1e-8`` at the default step) and well below the
differences between successive spacings of the irregular attractors met (``1e-4`` and
more).  Runs of the same kind whose extremes of ``Theta'`` agree to
``SAME * omega0`` (and, for stick-slip, whose mean spacing agrees to ``SAME``
relative) are the same attractor; the irregular runs at one value count as one (and the
unclassified stick-slip), and so do the oscillations: the extremes of a window of an irregular attractor differ by several
per cent between runs on it, and the oscillations without stick converge slowly (about
the unstable equilibrium, growing at the torsional pair's 3e-5 to 4e-5 above
``omega0 = 9.16``, or modulated by the axial motion below), so their window extremes
depend on where the start left them; telling coexisting attractors of these two kinds
apart would need much longer runs.  Which starts reach each is recorded.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from ..control.top_drive import TopDrive
from ..events import Status
from ..model import simulate_fixed
from ..params import Params
from ..string.reduction import Reduction
from ..string.system import StringSystem
from .hysteresis import check_sweep, hysteresis, run_system
from .measure import Attractor, attractor

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["Start", "starts", "kind", "ONE_PER_VALUE", "FoundAttractor", "Atlas", "attractors", "SAME",
           "PAPER_KICK", "STOPPED"]

#: The rotary kick ``phi'(0)`` of the paper's start, relative to ``omega0`` (``docs/model.md``).
PAPER_KICK = 1e-3
#: The rotary speed deviation ``phi'(0)`` of the nearly stopped bit, relative to ``omega0``.
STOPPED = -0.9
#: Two runs reach the same attractor when their extremes of ``Theta'`` agree to this
#: (relative to ``omega0``) and, in stick-slip, their mean exit spacing to this (relative).
SAME = 1e-2
#: The kinds counted as one attractor per value, whatever their measured extremes.
ONE_PER_VALUE = ("equilibrium", "oscillation", "irregular", "stick_slip", "bouncing", "failed")
#: The seeded starts draw ``phi'(0) / omega0`` uniformly in this range.
SEEDED_RANGE = (-0.95, 1.0)


@dataclasses.dataclass(frozen=True)
class Start:
    """One start of the family: a name and the rotary speed deviation ``phi'(0) / omega0``.

    The rest of the state is nominal drilling (``u = u' = phi = 0``, the default history);
    on a string its modes at rest, under a controlled drive the drive's nominal state.
    """

    name: str
    kick: float


def starts(seeds: int = 3, seed: int = 2009) -> list[Start]:
    """The fixed starts of the family (the sweeps aside): the paper's, the nearly stopped bit, ``seeds`` seeded ones."""
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 0:
        raise ValueError(f"seeds must be an integer >= 0, got {seeds!r}")
    draws = np.random.default_rng(seed).uniform(*SEEDED_RANGE, size=seeds)
    return ([Start("paper", PAPER_KICK), Start("stopped", STOPPED)]
            + [Start(f"seed{i + 1}", float(d)) for i, d in enumerate(draws)])


def kind(found: Attractor) -> str:
    """The class of a measured attractor (see the module docstring)."""
    if found.regime != "stick_slip":
        return found.regime
    if found.cycles is None:
        return "stick_slip"
    if found.cycles == 0:
        return "irregular"
    return f"period-{found.cycles}"


@dataclasses.dataclass
class FoundAttractor:
    """One attractor at one parameter value and the starts that reach it.

    Attributes
    ----------
    kind : str
        :func:`kind` of it.
    attractor : Attractor
        Its measurement (from the first start that reached it).
    starts : list of str
        The names of the starts that reach it (``"up"``, ``"down"``: the sweeps).
    settled : SimulationResult
        The first such run up to the end of its settling (a guess for
        :func:`~drillsim.orbits.periodic_orbit`).
    """

    kind: str
    attractor: Attractor
    starts: list
    settled: object

    def same(self, other: Attractor, omega0: float) -> bool:
        """Whether ``other`` is this attractor (see :data:`SAME`)."""
        a = self.attractor
        if kind(other) != self.kind:
            return False
        if self.kind in ONE_PER_VALUE:
            return True
        close = (abs(a.dtheta_max - other.dtheta_max) <= SAME * omega0
                 and abs(a.dtheta_min - other.dtheta_min) <= SAME * omega0)
        if a.regime == "stick_slip":
            close = close and abs(a.period - other.period) <= SAME * a.period
        return bool(close)


@dataclasses.dataclass
class Atlas:
    """Every attractor found at each parameter value.

    Attributes
    ----------
    parameter : str
    values : ndarray
        Increasing.
    found : list of list of FoundAttractor
        ``found[i]``: the attractors at ``values[i]``.
    names : list of str
        The starts run, in order.
    sweeps : drillsim.orbits.hysteresis.Hysteresis or None
        The two sweeps (when they were run).
    """

    parameter: str
    values: np.ndarray
    found: list
    names: list
    sweeps: object = None

    def at(self, value: float) -> list:
        """The attractors at the value nearest ``value``."""
        return self.found[int(np.argmin(np.abs(self.values - value)))]

    def kinds(self, value: float) -> list:
        """Their kinds."""
        return [f.kind for f in self.at(value)]

    def counts(self) -> np.ndarray:
        """How many attractors at each value."""
        return np.array([len(f) for f in self.found])

    def restricted(self, names: list) -> Atlas:
        """The atlas the starts ``names`` alone would have found."""
        found = []
        for here in self.found:
            kept = [dataclasses.replace(f, starts=[s for s in f.starts if s in names])
                    for f in here]
            found.append([f for f in kept if f.starts])
        return Atlas(self.parameter, self.values, found, [n for n in self.names if n in names],
                     self.sweeps if {"up", "down"} <= set(names) else None)


def _add(here, found, name, settled):
    """File the attractor ``found`` (measured after ``settled``, the run from the start
    ``name``) among the attractors ``here``."""
    for entry in here:
        if entry.same(found, settled.params.omega0):
            entry.starts.append(name)
            return
    here.append(FoundAttractor(kind(found), found, [name], settled))


def _measured(run, settle, measure):
    return run.continue_to(t_end=settle + measure, record_every=1) \
        if run.status == Status.FINISHED else run


def attractors(params: Params, parameter: str, values: ArrayLike, *, seeds: int = 3,
               seed: int = 2009, sweeps: bool = True, settle: float = 300.0,
               measure: float = 150.0, dt: float | None = None,
               string: StringSystem | Reduction | None = None,
               top_drive: TopDrive | None = None) -> Atlas:
    """The attractors reached from a family of starts at every value of ``parameter``.

    Parameters
    ----------
    params : Params
        The base case.
    parameter : str
        One of :data:`~drillsim.orbits.continuation.PARAMETERS`.
    values : sequence of float
        At least two with ``sweeps``, else one or more.
    seeds, seed : int
        Number of seeded starts and the seed of their draws (:func:`starts`).
    sweeps : bool
        Include the sweeps carrying the state up and down (:func:`~drillsim.orbits.hysteresis`).
    settle, measure : float
        Time run before measuring, and measured (recorded at every step).
    dt : float, optional
        Fixed step (default :func:`drillsim.default_dt` at each value).
    string, top_drive : optional
        The string resolved along its length and the drive at its top, as
        :func:`drillsim.simulate` takes them (a drive with a speed schedule is refused).
        The fixed starts kick the bit alone: the string's modes start at rest (the string
        in the static shape between its top and the kicked bit) and a controlled drive
        at its nominal state; the sweeps carry both (:func:`~drillsim.orbits.hysteresis`).

    Returns
    -------
    Atlas
    """
    values, settle, measure = check_sweep(params, parameter, values, settle, measure,
                                          least=2 if sweeps else 1)
    system = run_system(params, values, parameter, dt, string, top_drive)
    family = starts(seeds, seed)
    values = np.sort(values)
    found = [[] for _ in values]
    names = []
    swept = None
    if sweeps:
        swept = hysteresis(params, parameter, values, settle=settle, measure=measure, dt=dt,
                           **system)
        names += ["up", "down"]
        for i in range(values.size):
            for name, point in (("up", swept.up[i]), ("down", swept.down[i])):
                # the sweep measured it already, on the same continuation of its settled run
                _add(found[i], point.attractor, name, point.settled)
    names += [s.name for s in family]
    for i, value in enumerate(values):
        here = params.replace(**{parameter: float(value)})
        for start in family:
            run = simulate_fixed(here, t_end=settle, dt=dt, dphi0=start.kick * here.omega0,
                                 record_every=0, **system)
            _add(found[i], attractor(_measured(run, settle, measure)), start.name, run)
    return Atlas(parameter=parameter, values=values, found=found, names=names, sweeps=swept)
