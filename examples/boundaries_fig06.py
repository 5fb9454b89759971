"""The bouncing onset and the stick-slip boundary as curves over a brute-force map.

Figure 6's base (n = 6, beta = 0.276, psi = 63.1, lam = 2) in the (omega0, W0) plane:
the map is Figure 21's grid on that base (omega0 from 1 to 12, W0 / lam from 1.05 to 4,
300 revolutions per cell, :func:`drillsim.maps.fig21_data`), the curves are
:func:`drillsim.boundaries.fig06_boundary` followed at the map's columns of omega0 to
``tol`` in W0 (and, for the end of stick-slip, at its rows of W0 to ``tol`` in omega0),
with the same runs as the cells.  It prints, per curve, the share of the
map's cells the curve puts on the same side as the map, and draws the curves over the
axial and the torsional regimes.  Then Figure 6 itself (the (W0, lam) map at omega0 = 4,
:func:`drillsim.maps.fig06_data`, its step) with the bouncing onset followed along lam,
and Figure 21 (lam = 2.3, :func:`drillsim.maps.fig21_data`) with the bouncing onset
followed along omega0::

    python examples/boundaries_fig06.py --quick   # 12 x 10, 20 x 20, 12 x 10 cells, tol = 1e-3
    python examples/boundaries_fig06.py           # 45 x 40, 50 x 50, 45 x 40 cells, tol = 1e-4

It writes the maps (``boundaries_fig06.npz``, ``boundaries_fig06_lam.npz``,
``boundaries_fig21.npz``) and their pictures (the same names, ``.png``) into ``--out``.
"""

import argparse
from pathlib import Path

import numpy as np

from drillsim import maps
from drillsim.boundaries import fig06_boundary, track_boundary
from drillsim.figures.maps import plot_fig06, plot_fig21
from drillsim.figures.notation import label
from drillsim.figures.style import LEGEND_SIZE, add_to_legend, new_figure
from drillsim.sweeps import SweepResult


def draw(result, curves, end):
    """The axial map with the bouncing onset, the torsional map with the stick-slip boundary.

    ``end`` is the stick-slip boundary along W0 (where stick or bounce ends as omega0
    grows), drawn over the torsional map too.
    """
    base = result.base
    fig = new_figure((11.5, 4.8), rf"Figure 6's base in the $(\omega_o, \mathcal{{W}}_o)$ "
                                  rf"plane ($\lambda$ = {base.lam:g}): the boundaries as curves")
    axes = fig.subplots(1, 2, sharey=True)
    for ax, quantity, curve in zip(axes, ("axial_regime", "torsional_regime"), curves):
        result.plot(quantity, x="omega0", y="W0", ax=ax)
        regimes = ax.get_legend()
        y = np.where(curve.status == "found", curve.y, np.nan)
        if curve.boundary == "stick_slip":
            stick = curve.above == "stick_slip"
            ax.plot(curve.x, np.where(stick, y, np.nan), "k-", lw=2,
                    label="onset of stick-slip (tracked)")
            ax.plot(curve.x, np.where(stick, np.nan, y), "k:", lw=2,
                    label="... where it is the bouncing onset")
            found = end.status == "found"
            ax.plot(end.y[found], end.x[found], "w-", lw=2,
                    label="end of stick or bounce in omega0 (tracked)")
        else:
            ax.plot(curve.x, y, "k-", lw=2, label="bouncing onset (tracked)")
        ax.axhline(2 * base.lam, color="r", ls=":", lw=1.2, label=r"$\mathcal{W}_o = 2\lambda$ (4.20)")
        ax.axvline(base.omega_s, color="r", ls="--", lw=1.2, label=label("omega_s"))
        ax.set_xlabel(label("omega0"))
        ax.legend(loc="upper right", fontsize=LEGEND_SIZE, framealpha=0.9)
        regimes.set_loc("lower right")
        ax.add_artist(regimes)
    axes[0].set_ylabel(label("W0"))
    return fig


def fig6_curve(result, tol):
    """The bouncing onset along Figure 6's columns of lam, from W0 = 2 lam, at Figure 6's step."""
    return track_boundary(maps.FIG06_BASE, "bouncing", x="lam", x_values=result.coords["lam"],
                          y="W0", y_range=(0.1, 10.0), guess=lambda lam: 2.0 * lam, tol=tol,
                          dt=maps.fig06_dt())


def draw_fig6(result, curve):
    """Figure 6 as the gallery draws it, with the tracked bouncing onset over it."""
    fig = plot_fig06(result)
    ax = fig.axes[0]
    found = curve.status == "found"
    (line,) = ax.plot(curve.y[found], curve.x[found], "k-", lw=2,
                      label="bouncing onset (tracked)")
    add_to_legend(ax, line)
    return fig


def fig21_curve(result, tol):
    """The bouncing onset along Figure 21's columns of omega0, W0 from lam to 4 lam."""
    base = result.base
    return track_boundary(base, "bouncing", x_values=result.coords["omega0"],
                          y_range=(base.lam, 4.0 * base.lam), guess=2.0 * base.lam, tol=tol)


def draw_fig21(result, curve):
    """Figure 21 as the gallery draws it, with the tracked bouncing onset over both panels."""
    fig = plot_fig21(result)
    y = np.where(curve.status == "found", curve.y / result.base.lam, np.nan)
    for ax in fig.axes[:2]:
        (line,) = ax.plot(curve.x, y, "b-", lw=1.5, label="bouncing onset (tracked)")
        add_to_legend(ax, line)
    return fig


def report(curve, result):
    """Print the curve's cost, its agreement with the map and its points."""
    print(f"{curve.boundary} along {curve.x_name}: {curve.agreement_text(result)}")
    for row in zip(curve.x, curve.lower, curve.upper, curve.above, curve.status, curve.runs):
        print(f"  {curve.x_name} = {row[0]:.4g}: {curve.y_name} in ({row[1]:.6f}, "
              f"{row[2]:.6f}] {row[3]} {row[4]} {row[5]}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="12 x 10 cells, tol = 1e-3")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes for the map")
    parser.add_argument("--load", default=None, metavar="DIR",
                        help="the directory of the three maps saved before")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resolution, fig6_resolution, tol = ((12, 10), 20, 1e-3) if args.quick else \
        ((45, 40), 50, 1e-4)
    names = ("boundaries_fig06", "boundaries_fig06_lam", "boundaries_fig21")
    if args.load:
        result, fig6, fig21 = (SweepResult.load(Path(args.load) / f"{name}.npz")
                               for name in names)
    else:
        result = maps.fig21_data(resolution, base=maps.FIG06_BASE, workers=args.workers,
                                 progress=False)
        fig6 = maps.fig06_data(fig6_resolution, workers=args.workers, progress=False)
        fig21 = maps.fig21_data(resolution, workers=args.workers, progress=False)
        for name, computed in zip(names, (result, fig6, fig21)):
            computed.save(out / f"{name}.npz")
    curves = [fig06_boundary(kind, result.coords["omega0"], tol=tol)
              for kind in ("bouncing", "stick_slip")]
    end = fig06_boundary("stick_slip", result.coords["W0"], along="W0", tol=tol)
    lam_curve, curve21 = fig6_curve(fig6, tol), fig21_curve(fig21, tol)
    for curve, on in zip((*curves, end, lam_curve, curve21),
                         (result, result, result, fig6, fig21)):
        report(curve, on)
    for name, fig in zip(names, (draw(result, curves, end), draw_fig6(fig6, lam_curve),
                                 draw_fig21(fig21, curve21))):
        fig.savefig(out / f"{name}.png", dpi=150)
        print(f"wrote {(out / name).resolve()}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
