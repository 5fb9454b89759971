"""The one drawing style of the figures: a :class:`matplotlib.figure.Figure` per figure.

No figure touches :mod:`matplotlib.pyplot` or its global state: each drawing function
makes its own ``Figure`` with :func:`new_figure` (constrained layout), draws on its
axes and returns it; saving it needs no backend choice.  Font sizes, the grid and the
grey of the torsional stick bands are set here once.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    import matplotlib.transforms
    from numpy.typing import ArrayLike

__all__ = ["new_figure", "finish_axes", "shade", "log_ticks", "legend_in_empty_space",
           "points_under", "cell_edges", "add_to_legend", "CORNERS", "TITLE_SIZE", "LEGEND_SIZE",
           "STICK_GREY"]

#: Font size of axes titles and of the figure's title.
TITLE_SIZE = 9
#: Font size of legends.
LEGEND_SIZE = 7.5
#: Colour of the bands that mark torsional stick phases.
STICK_GREY = "0.85"


def new_figure(figsize: tuple[float, float], title: str | None = None) -> Figure:
    """A new :class:`matplotlib.figure.Figure` of ``figsize`` inches, constrained layout.

    ``title`` (mathtext allowed) becomes the figure's ``suptitle``.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    if title:
        fig.suptitle(title, fontsize=TITLE_SIZE + 1)
    return fig


def finish_axes(*axes, which: str = "major") -> None:
    """The common grid of every axes."""
    for ax in axes:
        ax.grid(alpha=0.3, which=which)


def shade(ax: Axes, t: ArrayLike, mask: ArrayLike, color: str = STICK_GREY) -> None:
    """Grey bands over the stretches of ``t`` where ``mask`` holds."""
    mask = np.asarray(mask, dtype=bool)
    if not mask.any():
        return
    t = np.asarray(t, dtype=float)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    for a, b in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[a], t[min(b, t.size - 1)], color=color, lw=0)


def log_ticks(ax: Axes, axis: str = "y", subs: Sequence[float] = (1.0,),
              plain: bool = False) -> None:
    """Labelled ticks at ``subs`` times the powers of ten only, on a log axis.

    matplotlib labels the minor ticks of a log axis that spans less than about two
    decades, and those labels overlap; here the minor ticks carry no label.  ``plain``
    writes the labels as numbers (``20``, ``500``) instead of powers of ten.
    """
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    target = ax.yaxis if axis == "y" else ax.xaxis
    target.set_major_locator(LogLocator(base=10.0, subs=subs, numticks=12))
    target.set_minor_locator(LogLocator(base=10.0, subs=np.arange(2, 10) * 0.1, numticks=12))
    target.set_minor_formatter(NullFormatter())
    if plain:
        target.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))


#: The corners :func:`legend_in_empty_space` tries, in order of preference.
CORNERS = ("upper left", "upper right", "lower left", "lower right")


def points_under(ax: Axes, box: matplotlib.transforms.Bbox) -> int:
    """How many data points of the lines of ``ax`` lie inside ``box`` (display units)."""
    count = 0
    for line in ax.get_lines():
        xy = ax.transData.transform(np.asarray(line.get_xydata(), dtype=float))
        inside = ((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1)
                  & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1))
        count += int(np.count_nonzero(inside))
    return count


def legend_in_empty_space(ax: Axes, **options) -> None:
    """A legend in the corner of ``ax`` that covers the fewest data points (the first of
    :data:`CORNERS` among equals); ``options`` go to :meth:`~matplotlib.axes.Axes.legend`.

    matplotlib's ``loc="best"`` weighs the lines' vertices too, but it also takes the
    middle positions and draws over a dense trace when every place is taken; here the
    corners are compared on the drawn figure.  The figure is laid out once: a legend
    that lies inside the axes does not move them (their extent for the layout holds it
    already), so while the first corner's and each next one's do, the next corners are
    measured on that layout; one that sticks out is measured on a layout of its own.
    """
    best = None
    laid_out = False        # the current layout is the one every legend inside the axes has
    for corner in CORNERS:
        legend = ax.legend(loc=corner, **options)
        box = legend.get_window_extent() if laid_out else None
        if box is None or not _inside(box, ax.bbox):
            ax.figure.draw_without_rendering()
            box = legend.get_window_extent()
            laid_out = best is None and _inside(box, ax.bbox)
        covered = points_under(ax, box)
        if best is None or covered < best[0]:
            best = (covered, corner)
    ax.legend(loc=best[1], **options)


def _inside(box: matplotlib.transforms.Bbox, frame: matplotlib.transforms.Bbox) -> bool:
    """Whether ``box`` lies within ``frame`` (display units)."""
    return (box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0
            and box.y1 <= frame.y1)


def cell_edges(centres: ArrayLike) -> np.ndarray:
    """The edges of a map's cells around their ``centres`` (for ``pcolormesh(...,
    shading="flat")``): midway between neighbours, as far beyond the ends."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])


def add_to_legend(ax: Axes, *artists, loc: str = "upper left") -> None:
    """Redraw the legend already in ``ax`` with ``artists`` (labelled lines) added at its end,
    at ``loc``: a curve drawn over a gallery figure joins the figure's own legend."""
    old = ax.get_legend()
    ax.legend([*old.legend_handles, *artists],
              [*(t.get_text() for t in old.get_texts()), *(a.get_label() for a in artists)],
              loc=loc, fontsize=LEGEND_SIZE, framealpha=0.9)
