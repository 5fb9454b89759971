"""A run drawn in field units, readable over a long run: envelopes, and a zoom on its end.

Over a minute of drilling the rate of penetration and the torque oscillate with the
axial motion hundreds of times; drawn sample by sample they fill their panels solid.
:func:`plot_field_run` draws, for each quantity, its envelope (the least and the largest
value in each of a few hundred equal stretches of time) with the mean of each stretch
over the whole run, and beside it the samples themselves over the last few torsional
periods (``2 pi sqrt(I/C)`` seconds each), where the cycles can be read.  Units are those
of a unit system of :data:`drillsim.units.SYSTEMS` (``"imperial"``: klbf, ft lbf,
ft/h); stops of the bit are shaded grey.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..units import check_system, to_display

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from ..result import SimulationResult

__all__ = ["plot_field_run", "envelope"]

#: The quantities drawn, top to bottom: (field of PhysicalRun, words).
_PANELS = (("rop_m_per_h", "ROP"), ("bit_speed_rpm", "bit speed"),
           ("torque_kn_m", "torque on bit"), ("wob_kn", "weight on bit"))


def envelope(t: np.ndarray, v: np.ndarray, bins: int) -> tuple:
    """The least, the mean and the largest of ``v`` over ``bins`` equal stretches of ``t``.

    Returns
    -------
    centre, low, mean, high : ndarray
        One value per stretch that holds a sample (the mean is of the samples).
    """
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    edges = np.linspace(t[0], t[-1], bins + 1)
    index = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, bins - 1)
    count = np.bincount(index, minlength=bins)
    full = count > 0
    low = np.full(bins, np.inf)
    high = np.full(bins, -np.inf)
    np.minimum.at(low, index, v)
    np.maximum.at(high, index, v)
    mean = np.bincount(index, weights=v, minlength=bins)[full] / count[full]
    centre = 0.5 * (edges[1:] + edges[:-1])
    return centre[full], low[full], mean, high[full]


def plot_field_run(result: SimulationResult, units: str = "si", *, bins: int = 400,
                   zoom_periods: float = 3.0, fig: Figure | None = None) -> Figure:
    """Draw a run of a rig in field units: envelopes over the run, a zoom on its end.

    Parameters
    ----------
    result : SimulationResult
        A run of the full model whose parameters carry physical scales (a rig's).
    units : str
        ``"si"`` or ``"imperial"`` (:data:`drillsim.units.SYSTEMS`).
    bins : int
        Stretches of the envelope; a run of fewer samples than ``4 bins`` is drawn
        sample by sample.
    zoom_periods : float
        Torsional periods ``2 pi sqrt(I/C)`` shown in the zoom.
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..drawing.style import LEGEND_SIZE, STICK_GREY, TITLE_SIZE, finish_axes, new_figure, shade

    system = check_system(units)
    if result.t.size < 2:
        raise ValueError("result has fewer than two samples: nothing to draw (a bit that does "
                         "not drill)")
    phys = result.to_physical()
    arrays = phys.converted(system)
    t = arrays["time_s"][0]
    p = result.params
    rpm = p.scales.rpm(p.omega0)
    wob, w_unit = to_display("force", p.scales.to_field("force", p.W0, "kN"), system, "kN")
    note = phys.summary.notes() if phys.summary is not None else ""
    title = (f"{rpm:.0f} RPM and {wob:.1f} {w_unit}, {t[-1] - t[0]:.0f} s simulated"
             + (f"; {note}" if note else ""))
    fig = fig or new_figure((11.0, 8.0), title)
    panels = [(k, words) for k, words in _PANELS if k in arrays]
    axes = fig.subplots(len(panels), 2, sharex="col", squeeze=False,
                        gridspec_kw={"width_ratios": (3, 1)})
    period = 2.0 * math.pi * p.scales.time
    if result.string is not None:       # on a resolved string: its own first mode's period
        period = 2.0 * math.pi / float(result.string.frequencies()[0]) * p.scales.time
    zoom = t >= t[-1] - zoom_periods * period
    zoom[max(0, np.flatnonzero(zoom)[0] - 1)] = True
    stuck = result.mode == result.MODE_NAMES.index("torsional_stick")
    long_run = t.size >= 4 * bins
    for row, (key, words) in enumerate(panels):
        values, unit = arrays[key]
        whole, part = axes[row]
        if long_run:
            centre, low, mean, high = envelope(t, values, bins)
            whole.fill_between(centre, low, high, color="C0", alpha=0.35, lw=0,
                               label="least to largest in each stretch")
            whole.plot(centre, mean, color="C0", lw=1.0, label="mean of each stretch")
        else:
            whole.plot(t, values, color="C0", lw=0.8)
        part.plot(t[zoom], values[zoom], color="C0", lw=0.9)
        for ax in (whole, part):
            shade(ax, t, stuck, STICK_GREY)
        part.set_xlim(t[zoom][0], t[-1])
        whole.set_ylabel(f"{words} ({unit.replace('rpm', 'RPM')})")
        finish_axes(whole, part)
    if long_run:
        fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside lower center",
                   ncols=2, fontsize=LEGEND_SIZE)
    axes[0][0].set_title("the whole run" + (" (grey: the bit stopped)" if stuck.any() else ""),
                         fontsize=TITLE_SIZE)
    axes[0][1].set_title(f"the last {zoom_periods:g} torsional periods "
                         f"({zoom_periods * period:.0f} s)", fontsize=TITLE_SIZE)
    axes[-1][0].set_xlabel("time (s)")
    axes[-1][1].set_xlabel("time (s)")
    return fig
