"""A run's time series, one panel per quantity, drawn on a :class:`matplotlib.figure.Figure`.

It reads any result of :class:`drillsim.protocol.Run` (its columns are
:func:`drillsim.export.time_series`); :mod:`drillsim.plotting` is its earlier name.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..events import Model
from ..protocol import FAST

if TYPE_CHECKING:
    from collections.abc import Sequence
    from matplotlib.figure import Figure
    from ..axial.fast import FastResult
    from ..result import SimulationResult

__all__ = ["plot_time_series", "DEFAULT_QUANTITIES", "ENVELOPE_BINS"]

#: Bins across a panel.  A series with more oscillations than a quarter of this (about
#: 250 for u' over 100 tau of Figure 11, 17 for phi') is drawn as its envelope, its range
#: and its mean over each bin, instead of a line that would fill the panel as a solid
#: block.
ENVELOPE_BINS = 300

#: The panels drawn when none are asked, by kind of run.
DEFAULT_QUANTITIES = {
    "full": ("du", "dphi", "tau_n"),
    "reduced": ("dphi", "g", "torque"),
    "fast": ("w2", "w1", "friction"),
    "field": ("rate_of_penetration", "bit_speed", "torque_on_bit"),
    "field_reduced": ("bit_speed", "torque_on_bit", "depth_of_cut"),
}
#: Symbols of :data:`drillsim.drawing.notation.SYMBOLS` for the quantities that have one.
_SYMBOLS = {"u": "u", "du": "du", "phi": "phi", "dphi": "dphi", "tau_n": "tau_n", "g": "g",
            "w1": "w1", "w2": "w2", "friction": "friction_fast"}
_WORDS = {"delta": r"depth of cut $\delta$", "wob": "weight on bit", "torque": "torque on bit",
          "mode": "mode", "bit_speed": "bit speed (rpm)", "rate_of_penetration": "ROP (m/h)",
          "weight_on_bit": "WOB (kN)", "torque_on_bit": "torque (kN m)",
          "depth_of_cut": "depth of cut (mm/rev)"}


def _oscillations(y):
    """Oscillations of ``y``: half its crossings of its median."""
    import numpy as np

    y = np.asarray(y, dtype=float)
    side = np.sign(y - np.nanmedian(y))
    return int(np.count_nonzero(side[1:] != side[:-1])) // 2


def _envelope(ax, x, y):
    """``y`` as its range and its mean over each of :data:`ENVELOPE_BINS` bins of ``x``."""
    import numpy as np

    y = np.asarray(y, dtype=float)
    edges = np.linspace(0, y.size, ENVELOPE_BINS + 1).astype(int)
    lo = np.minimum.reduceat(y, edges[:-1])
    hi = np.maximum.reduceat(y, edges[:-1])
    mean = np.add.reduceat(y, edges[:-1]) / np.diff(edges)
    mid = np.asarray(x, dtype=float)[(edges[:-1] + edges[1:] - 1) // 2]
    ax.fill_between(mid, lo, hi, color="C0", alpha=0.25, lw=0, label="range")
    ax.plot(mid, mean, lw=0.9, color="C0", label="mean")


def plot_time_series(result: SimulationResult | FastResult, fig: Figure | None = None,
                     quantities: Sequence[str] | None = None, *, field: bool = False) -> Figure:
    """Time series of a run, one panel per quantity (Figure 11 style).

    Parameters
    ----------
    result : SimulationResult or drillsim.axial.FastResult
        A run of :func:`drillsim.simulate`, :func:`drillsim.torsional.simulate` or
        :func:`drillsim.axial.simulate_fast`.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in; a new one when omitted.
    quantities : sequence of str, optional
        Variables of the run's dataset (:func:`drillsim.export.time_series`) to plot,
        top to bottom.  The default (:data:`DEFAULT_QUANTITIES`) shows the axial rate
        ``u'``, the angular rate ``phi'`` and the delay ``tau_n`` (2.12); for the
        reduced model ``phi'``, ``<g>`` and the torque; for the fast subsystem ``w2``,
        ``w1`` and the friction (4.3)-(4.5).
    field : bool
        Plot the quantities in field units against time in seconds
        (``bit_speed``, ``rate_of_penetration``, ``weight_on_bit``,
        ``torque_on_bit``, ``depth_of_cut``); the parameters need physical scales.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import drillsim
    >>> from drillsim.drawing.time_series import plot_time_series
    >>> run = drillsim.simulate(drillsim.Params.preset("fig11"), 5.0)
    >>> fig = plot_time_series(run, quantities=("dphi",))
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['$\\\\dot\\\\varphi$']
    """
    from ..export import require_scales, time_series
    from .notation import label
    from .style import TITLE_SIZE, finish_axes, new_figure

    coord, coordinates, variables = time_series(result)
    fast = result.kind == FAST
    model = result.kind
    if field:
        if fast:
            raise ValueError("field=True: the fast subsystem's run has no field units")
        require_scales(result)            # the message says how to get them
        x, xlabel = coordinates[0].values, "time (s)"
        available = {v.name: v for v in variables if v.units not in ("1", "")}
        default = DEFAULT_QUANTITIES["field_reduced" if model == Model.REDUCED else "field"]
    else:
        x, xlabel = coord.values, label("tau_bar" if fast else "tau")
        available = {v.name: v for v in variables if v.units in ("1", "")}
        default = DEFAULT_QUANTITIES.get(model, DEFAULT_QUANTITIES["full"])
    quantities = tuple(default if quantities is None else
                       ((quantities,) if isinstance(quantities, str) else quantities))
    unknown = [q for q in quantities if q not in available]
    if unknown or not quantities:
        raise ValueError(f"quantities: {', '.join(map(repr, unknown)) or 'none given'}; this "
                         f"{model} run{' in field units' if field else ''} has: "
                         + ", ".join(available))

    if fig is None:
        fig = new_figure((8, 1.9 * len(quantities) + 0.8))
    axes = fig.subplots(len(quantities), 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, quantities):
        series = available[name]
        enveloped = not series.flags and _oscillations(series.values) > ENVELOPE_BINS // 4
        if series.flags:
            ax.step(x, series.values, where="post", lw=0.7)
            ax.set_yticks([v for v, _ in series.flags], [n for _, n in series.flags],
                          fontsize="small")
        elif enveloped:
            _envelope(ax, x, series.values)
        else:
            ax.plot(x, series.values, lw=0.7)
        symbol = "mean_g" if (name == "g" and model == Model.REDUCED) else _SYMBOLS.get(name)
        ax.set_ylabel((label(symbol) if symbol else _WORDS.get(name, name))
                      + ("\n(range, mean)" if enveloped else ""))
        finish_axes(ax)
    run = result.run
    to_x = (lambda t: run.params.scales.to_field("time", t, "s")) if field else (lambda t: t)
    for t_ev, kind in run.events:
        if kind == "torsional_stick":
            for ax in axes:
                ax.axvline(to_x(t_ev), color="0.6", lw=0.4, ls=":")
    axes[-1].set_xlabel(xlabel)
    if fast:
        v = result.numbers()
        title = (rf"$\bar\tau_n$ = {v['tb_n']:g}, $\bar v_o$ = {v['vb0']:g}, "
                 rf"$\bar\tau_{{no}}$ = {v['tb_n0']:g}, $\lambda_n$ = {v['lam_n']:g} "
                 f"({run.status})")
    else:
        p = run.params
        title = (rf"$n$ = {p.n}, $\psi$ = {p.psi:g}, $\beta$ = {p.beta:g}, "
                 rf"$\lambda$ = {p.lam:g}, $\mathcal{{W}}_o$ = {p.W0:g}, "
                 rf"$\omega_o$ = {p.omega0:g} ({run.status})")
        if field:
            s = p.scales
            title += (f"; {s.to_field('rotary_speed', p.omega0, 'rpm'):.0f} rpm, "
                      f"{s.to_field('force', p.W0, 'kN'):.3g} kN")
    if run.bounced:
        when = "$t$" if field else r"$\tau$"
        title += f", bouncing at {when} = {to_x(run.t_bounce):.4g}"
    axes[0].set_title(title, fontsize=TITLE_SIZE)
    return fig
