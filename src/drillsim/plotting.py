"""Plotting helpers (the only layer that imports matplotlib)."""

from __future__ import annotations

__all__ = ["plot_time_series"]


def plot_time_series(result, fig=None, quantities=("du", "dphi", "tau_n")):
    """Time series of a simulation, one panel per quantity (Figure 11 style).

    Parameters
    ----------
    result : SimulationResult
        A run of :func:`drillsim.simulate`.
    fig : matplotlib.figure.Figure, optional
        Figure to draw in; a new one when omitted.
    quantities : sequence of str
        Attribute names of ``result`` to plot, top to bottom.  The default shows
        the axial rate ``u'``, the angular rate ``phi'`` and the delay ``tau_n``
        (2.12).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    labels = {
        "u": r"$u$", "du": r"$\dot u$", "phi": r"$\varphi$", "dphi": r"$\dot\varphi$",
        "tau_n": r"$\tau_n$", "g": r"$g$", "delta": r"$\delta$", "wob": "weight on bit",
        "torque": "torque on bit",
    }
    if fig is None:
        fig = plt.figure(figsize=(8, 1.9 * len(quantities) + 0.8), layout="constrained")
    axes = fig.subplots(len(quantities), 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, quantities):
        ax.plot(result.t, getattr(result, name), lw=0.7)
        ax.set_ylabel(labels.get(name, name))
        ax.grid(alpha=0.3)
    for t_ev, kind in result.events:
        if kind == "torsional_stick":
            for ax in axes:
                ax.axvline(t_ev, color="0.6", lw=0.4, ls=":")
    axes[-1].set_xlabel(r"$\tau$")
    p = result.params
    title = (f"n={p.n}, psi={p.psi:g}, beta={p.beta:g}, lam={p.lam:g}, W0={p.W0:g}, "
             f"omega0={p.omega0:g}  ({result.status})")
    if result.bounced:
        title += f", bouncing at tau={result.t_bounce:.4g}"
    axes[0].set_title(title, fontsize=9)
    return fig
