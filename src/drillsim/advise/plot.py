"""An operating map drawn with its safe windows: :func:`plot_operating_map`.

The windows and their fastest points are :mod:`.recommend`'s (:func:`~.recommend.safe_points`
within the rig's limits, :func:`~.recommend.fastest`); the drawing is
:func:`drillsim.drawing.operating_map.draw_operating_map`, which reads the map alone.  The
report (:mod:`.report`) and the gallery (:mod:`drillsim.figures.operating_map`) draw a map
through this function.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..drawing.operating_map import draw_operating_map
from .recommend import DEFAULT_SEVERITY_LIMIT, fastest, safe_points

if TYPE_CHECKING:
    import xarray
    from matplotlib.figure import Figure

__all__ = ["plot_operating_map"]


def plot_operating_map(ds: xarray.Dataset, severity_limit: float | None = None,
                       fig: Figure | None = None, units: str = "si") -> Figure:
    """Draw an operating map and its safe windows; returns the :class:`~matplotlib.figure.Figure`.

    The safe windows are within the rig's limits too (the map's ``limit_exceeded``).

    Parameters
    ----------
    ds : xarray.Dataset
        An operating map (:func:`drillsim.advise.operating_map`).
    severity_limit : float, optional
        The limit of the safe windows drawn in the last panel
        (:func:`drillsim.advise.recommend`); default the rig's ``[limits]`` severity
        (the map's attribute ``limit_severity``), else 0.5.
    fig : matplotlib.figure.Figure, optional
        Where to draw (default a new one).
    units : str
        ``"si"`` (kN, m/h) or ``"imperial"`` (klbf, ft/h) on the axes and the colour bar.
    """
    if severity_limit is None:
        severity_limit = float(ds.attrs.get("limit_severity", DEFAULT_SEVERITY_LIMIT))
    starts = [str(s) for s in ds["start"].values]
    safe = safe_points(ds, severity_limit)
    if "limit_exceeded" in ds:
        safe &= ds["limit_exceeded"].values == ""

    def best(mask, among):
        if not mask.any():
            return None
        point = fastest(ds, mask, among)[0]
        return point.rpm, point.wob_kn

    return draw_operating_map(ds, safe, [best(safe[..., k], (s,)) for k, s in enumerate(starts)],
                              best(safe.all(axis=-1), tuple(starts)), severity_limit, fig=fig,
                              units=units)
