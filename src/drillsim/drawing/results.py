"""The ``plot()`` of the result types other than a run: one small figure each.

Every function takes a result and an optional :class:`matplotlib.figure.Figure` to draw
in, and returns the figure (never the global pyplot state,
:mod:`drillsim.drawing.style`).  The labels are the paper's symbols
(:mod:`drillsim.drawing.notation`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .notation import label
from .style import LEGEND_SIZE, finish_axes, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..antiresonance import StickRun
    from ..axial import ApproxLimitCycle, LimitCycle
    from ..orbits import Branch, CycleStatistics, Hysteresis, PeriodicOrbit
    from ..torsional import NumericalLaw
    from ..torsional.diagnostics import DelayComparison, MeanTorque

__all__ = ["plot_limit_cycle", "plot_roots", "plot_periodic_orbit", "plot_branch",
           "plot_hysteresis", "plot_sticks", "plot_cycles", "plot_law", "plot_mean_torque",
           "plot_delay_comparison"]


def _figure(fig, size, title=None):
    if fig is None:
        return new_figure(size, title)
    if title:
        fig.suptitle(title)
    return fig


def plot_limit_cycle(cycle: LimitCycle | ApproxLimitCycle, s: ArrayLike | None = None,
                     fig: Figure | None = None) -> Figure:
    """An axial limit cycle of the fast subsystem (Figure 3's style): the phase portrait
    ``(w1, w2)`` and ``w1``, ``w2`` and the friction over one period.

    ``cycle`` is a :class:`~drillsim.axial.LimitCycle` (its samples are drawn), or an
    :class:`~drillsim.axial.ApproxLimitCycle` (drawn at the times ``s``)."""
    title = ", ".join(rf"{label(k)} = {getattr(cycle, k):g}"
                      for k in ("tb_n", "vb0", "tb_n0", "lam_n"))
    fig = _figure(fig, (9, 3.4), title)
    if s is None:
        s, w = cycle.s, cycle
    else:
        w = cycle.orbit(s)
    a, b = fig.subplots(1, 2, width_ratios=(1, 1.6))
    a.plot(w.w1, w.w2, lw=1)
    a.set_xlabel(label("w1"))
    a.set_ylabel(label("w2"))
    b.plot(s, w.w1, lw=1, label=label("w1"))
    b.plot(s, w.w2, lw=1, label=label("w2"))
    b.plot(s, w.friction, lw=1, label=label("friction_fast"))
    b.set_xlabel(label("tau_bar"))
    b.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(a, b)
    return fig


def plot_roots(roots: ArrayLike, title: str, fig: Figure | None = None) -> Figure:
    """Roots of a characteristic equation in the complex plane, the imaginary axis (the
    stability boundary) drawn."""
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    fig = _figure(fig, (4.6, 4), title)
    ax = fig.subplots()
    ax.axvline(0.0, color="0.4", lw=0.8)
    ax.axhline(0.0, color="0.8", lw=0.5)
    ax.plot(roots.real, roots.imag, "x", ms=8, mew=1.5)
    ax.set_xlabel(r"$\mathrm{Re}\, s$")
    ax.set_ylabel(r"$\mathrm{Im}\, s$")
    finish_axes(ax)
    return fig


def plot_periodic_orbit(orbit: PeriodicOrbit, fig: Figure | None = None) -> Figure:
    """A stick-slip periodic orbit: the bit speed over one period and the orbit in the
    plane ``(phi, omega0 + phi')``."""
    run = orbit.orbit
    p = orbit.params
    speed = p.omega0 + run.dphi
    t = run.t - run.t[0]
    verdict = "stable" if orbit.stable else "unstable"
    fig = _figure(fig, (9, 3.4), f"{orbit.model} model, period {orbit.period:.5g} ({verdict})")
    a, b = fig.subplots(1, 2, width_ratios=(1.6, 1))
    a.plot(t, speed, lw=1)
    a.set_xlabel(label("tau"))
    a.set_ylabel(label("speed"))
    b.plot(run.phi, speed, lw=1)
    b.set_xlabel(label("phi"))
    b.set_ylabel(label("speed"))
    finish_axes(a, b)
    return fig


def _segments(x, stable):
    """Index ranges of the runs of equal ``stable``, each sharing its end point."""
    cuts = np.flatnonzero(np.diff(stable.astype(int))) + 1
    bounds = np.concatenate([[0], cuts, [x.size]])
    return [(int(a), int(min(b + 1, x.size)), bool(stable[a])) for a, b in
            zip(bounds[:-1], bounds[1:])]


def plot_branch(branch: Branch, fig: Figure | None = None) -> Figure:
    """A branch of stick-slip orbits: the speed extremes and the period against the
    parameter, stable solid and unstable dashed, the special points marked."""
    from .notation import SYMBOLS

    x = branch.values
    stable = np.asarray(branch.stable, dtype=bool)
    xlabel = label(branch.parameter) if branch.parameter in SYMBOLS else branch.parameter
    fig = _figure(fig, (8, 3.4), f"{len(branch.orbits)} orbits along {xlabel}")
    a, b = fig.subplots(1, 2)
    for lo, hi, ok in _segments(x, stable):
        style = dict(color="C0", lw=1.2, ls="-" if ok else "--")
        a.plot(x[lo:hi], branch.dtheta_max[lo:hi], **style)
        a.plot(x[lo:hi], branch.dtheta_min[lo:hi], **style)
        b.plot(x[lo:hi], branch.period[lo:hi], **style)
    for point in branch.special:
        if point.orbit is not None:
            a.plot([point.value], [point.orbit.dtheta_max], "o", color="C3", ms=5)
            a.annotate(point.kind.replace("_", " "), (point.value, point.orbit.dtheta_max),
                       fontsize=LEGEND_SIZE, xytext=(4, 4), textcoords="offset points")
    a.set_ylabel(r"$\max$, $\min$ of " + label("speed"))
    b.set_ylabel("period")
    for ax in (a, b):
        ax.set_xlabel(xlabel)
    finish_axes(a, b)
    return fig


def plot_hysteresis(sweeps: Hysteresis, fig: Figure | None = None) -> Figure:
    """The upward and downward sweeps: the extremes of the bit speed each settled on."""
    from .notation import SYMBOLS

    name = sweeps.parameter
    fig = _figure(fig, (6, 3.6))
    ax = fig.subplots()
    for which, marker in (("up", "^"), ("down", "v")):
        for field, fill in (("dtheta_max", None), ("dtheta_min", "none")):
            ax.plot(sweeps.values, sweeps.column(which, field), marker, ms=5, mfc=fill,
                    ls="none", color="C0" if which == "up" else "C1",
                    label=f"{which}ward sweep" if field == "dtheta_max" else None)
    ax.set_xlabel(label(name) if name in SYMBOLS else name)
    ax.set_ylabel(r"$\max$ (filled), $\min$ (open) of " + label("speed"))
    ax.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(ax)
    return fig


def plot_cycles(cycles: CycleStatistics, fig: Figure | None = None) -> Figure:
    """The stick-slip cycles of a run: each one's period and bit-speed extremes against
    the time it starts (a periodic attractor draws flat lines)."""
    fig = _figure(fig, (7, 4.4), f"{cycles.periods.size} stick-slip cycles")
    a, b = fig.subplots(2, 1, sharex=True)
    start = cycles.exits[:-1]
    a.plot(start, cycles.periods, "o-", ms=3, lw=0.8)
    a.set_ylabel("period")
    b.plot(start, cycles.dtheta_max, "o-", ms=3, lw=0.8, label=r"$\max$")
    b.plot(start, cycles.dtheta_min, "s-", ms=3, lw=0.8, label=r"$\min$")
    b.set_ylabel(label("speed"))
    b.set_xlabel(label("tau") + " at the start of the cycle")
    b.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(a, b)
    return fig


def plot_sticks(sticks: StickRun, fig: Figure | None = None, title: str | None = None) -> Figure:
    """A run followed from stick to stick: the friction ``lam_n g`` with its plateaus
    marked, and the delay."""
    fig = _figure(fig, (8, 4.4), title)
    a, b = fig.subplots(2, 1, sharex=True)
    a.plot(sticks.t, sticks.lam_n * sticks.g, lw=0.7)
    a.plot(sticks.stick_t, sticks.height, "o", ms=3, color="C3", label="plateaus")
    a.set_ylabel(label("friction"))
    a.legend(fontsize=LEGEND_SIZE, loc="best")
    b.plot(sticks.t, sticks.tau_n, lw=0.7)
    b.set_ylabel(label("tau_n"))
    b.set_xlabel(label("tau"))
    finish_axes(a, b)
    return fig


def plot_law(law: NumericalLaw, fig: Figure | None = None) -> Figure:
    """The numerical velocity-weakening law: its interpolant, its computed speeds and the
    cutoff."""
    fig = _figure(fig, (6, 3.6))
    ax = fig.subplots()
    speeds = np.linspace(0.0, max(float(law.omega[-1]), law.cutoff) * 1.05, 400)
    ax.plot(speeds, law(speeds), lw=1, label="interpolant")
    ax.plot(law.omega, law.gbar, "o", ms=4, label="mean of the exact cycle")
    ax.axvline(law.cutoff, color="0.5", ls=":", label="cutoff")
    ax.set_xlabel(label("speed"))
    ax.set_ylabel(label("mean_g"))
    ax.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(ax)
    return fig


def plot_mean_torque(mean: MeanTorque, fig: Figure | None = None) -> Figure:
    """The mean torque on bit (per time and per angle turned) against ``omega0``."""
    fig = _figure(fig, (6, 3.6))
    ax = fig.subplots()
    ax.plot(mean.omega0, mean.torque, "o-", ms=3, lw=1, label="time mean")
    ax.plot(mean.omega0, mean.torque_per_angle, "s--", ms=3, lw=1, label="per angle turned")
    ax.set_xlabel(label("omega0"))
    ax.set_ylabel("mean torque on bit")
    ax.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(ax)
    return fig


def plot_delay_comparison(comparison: DelayComparison, fig: Figure | None = None) -> Figure:
    """The true delay (2.12) and its approximation (5.5) over the chosen cycles."""
    fig = _figure(fig, (8, 3.4))
    ax = fig.subplots()
    ax.plot(comparison.t, comparison.tau_n, lw=1, label=label("tau_n") + " (2.12)")
    ax.plot(comparison.t, comparison.approx, lw=1, ls="--", label="approximation (5.5)")
    ax.set_xlabel(label("tau"))
    ax.set_ylabel(label("tau_n"))
    ax.legend(fontsize=LEGEND_SIZE, loc="best")
    finish_axes(ax)
    return fig
