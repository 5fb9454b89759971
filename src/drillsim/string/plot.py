"""A drawing of a run on the string: the speed and the torque along it, the surface torque.

:func:`plot_string` draws :func:`~drillsim.string.profile.string_profile` at a few times
(the speed and the torque against depth) above the surface torque and the torque on bit
against time, in the paper's units (``docs/string.md``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .profile import string_profile

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["plot_string"]


def plot_string(result: SimulationResult, times: ArrayLike | None = None, *,
                fig: Figure | None = None) -> Figure:
    """Draw the speed and the torque along the string and the surface torque of a run.

    Parameters
    ----------
    result : drillsim.SimulationResult
        A run on a string (``drillsim.simulate(..., string=)``), recorded
        (``record_every >= 1``).
    times : sequence of float, optional
        The times ``tau`` of the profiles (the nearest recorded samples); default four
        times evenly over the run's last fifth.
    fig : matplotlib.figure.Figure, optional
        Drawn into (cleared first); default a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Three axes: the speed ``omega0 + u'`` against depth, the element torques against
        depth (one line per time, the same colours), and the surface torque and the
        torque on bit against ``tau`` with the profiles' times marked.
    """
    from matplotlib.figure import Figure

    t = np.asarray(result.t)
    if times is None and len(t) >= 3:
        times = np.linspace(t[0] + 0.8 * (t[-1] - t[0]), t[-1], 4)
    profile = string_profile(result, times)
    if fig is None:
        fig = Figure(figsize=(9.0, 6.5), layout="constrained")
    else:
        fig.clear()
    grid = fig.add_gridspec(2, 2)
    speed, torque = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    series = fig.add_subplot(grid[1, :])
    for j, tau in enumerate(profile.t):
        colour = f"C{j % 10}"
        speed.plot(profile.speed[j], profile.depth, color=colour,
                   label=rf"$\tau$ = {tau:.4g}")
        torque.plot(profile.torque[j], profile.midpoint, color=colour, drawstyle="steps-mid")
        series.axvline(tau, color=colour, lw=0.8, ls=":")
    for ax, text in ((speed, r"angular speed $\omega_o + \dot u$ (paper's time)"),
                     (torque, "torque in the string (paper's units)")):
        ax.set_xlabel(text)
        ax.set_ylabel("depth below the top (m on a rig)")
        ax.invert_yaxis()
    speed.legend(fontsize="small")
    series.plot(t, result.surface_torque, color="k", lw=1.0, label="surface torque")
    series.plot(t, result.torque, color="0.55", lw=0.8, label="torque on bit")
    series.set_xlabel(r"$\tau$")
    series.set_ylabel("torque (paper's units)")
    series.legend(fontsize="small", loc="upper right")
    return fig
