"""The bouncing onset as a curve over Figure 7's three panels (psi = 30, 63.1, 120).

Figure 7's base (n = 6, beta = 0.43, lam = 4.2, :data:`drillsim.maps.FIG07_BASE`): the
map is :func:`drillsim.maps.fig07_data` (omega0 from 1 to 16, W0 from 2.1 to 14.7, 300
revolutions per cell), the curve is :func:`drillsim.boundaries.track_boundary`'s bouncing
onset followed at each panel's columns of omega0 from the paper's prediction ``W0 = 2 lam``
(8.4), with the same runs as the cells.  It prints, per panel, the share of the map's
cells the curve puts on the same side as the map, the curve's points, and where the onset
leaves the prediction as omega0 nears ``omega_s = 2 sqrt(2 psi / n)``::

    python examples/boundaries_fig07.py --quick   # 10 x 8 cells per panel, tol = 1e-3
    python examples/boundaries_fig07.py           # 40 x 40 cells per panel, tol = 1e-4

It writes the map (``boundaries_fig07.npz``) and its picture (``boundaries_fig07.png``)
into ``--out``.
"""

import argparse
from pathlib import Path

import numpy as np

from drillsim import maps
from drillsim.boundaries import track_boundary
from drillsim.figures.maps import plot_fig07
from drillsim.figures.style import add_to_legend
from drillsim.sweeps import SweepResult

W0_RANGE = (2.1, 14.7)   # the map's W0 axis (lam times 0.5 to 3.5)


def onset(panel, tol):
    """The bouncing onset along a panel's columns of omega0, from W0 = 2 lam."""
    base = panel.base
    return track_boundary(base, "bouncing", x_values=panel.coords["omega0"], y_range=W0_RANGE,
                          guess=2.0 * base.lam, tol=tol)


def draw(result, curves):
    """Figure 7 as the gallery draws it, with each panel's tracked onset over it."""
    fig = plot_fig07(result)
    for ax, curve in zip(fig.axes, curves):
        y = np.where(curve.status == "found", curve.y, np.nan)
        (line,) = ax.plot(curve.x, y, "k-", lw=2, label="bouncing onset (tracked)")
        if ax.get_legend() is not None:
            add_to_legend(ax, line, loc="lower right")
    return fig


def report(psi, curve, panel):
    """Print the curve's cost, its agreement with the panel, and its points."""
    omega_s = panel.base.omega_s
    print(f"psi = {psi:g} (omega_s = {omega_s:.3f}): {curve.agreement_text(panel)}")
    for x, lo, hi, status, runs in zip(curve.x, curve.lower, curve.upper, curve.status,
                                       curve.runs):
        where = (f"W0 in ({lo:.6f}, {hi:.6f}], W0/lam = {0.5 * (lo + hi) / panel.base.lam:.4f}"
                 if status == "found" else f"no bouncing up to W0 = {W0_RANGE[1]:g}"
                 if status == "none" else f"bouncing from W0 = {W0_RANGE[0]:g} on")
        print(f"  omega0 = {x:7.4f} ({x / omega_s:5.3f} omega_s): {where} ({runs} runs)")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 x 8 cells per panel, tol = 1e-3")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes for the map")
    parser.add_argument("--load", default=None, metavar="FILE", help="the map saved before")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resolution, tol = ((10, 8), 1e-3) if args.quick else ((40, 40), 1e-4)
    if args.load:
        result = SweepResult.load(args.load)
    else:
        result = maps.fig07_data(resolution, workers=args.workers, progress=False)
        result.save(out / "boundaries_fig07.npz")
    curves = []
    for psi in result.coords["psi"]:
        panel = result.select(psi=psi)
        curve = onset(panel, tol)
        report(psi, curve, panel)
        curves.append(curve)
    fig = draw(result, curves)
    fig.savefig(out / "boundaries_fig07.png", dpi=150)
    print(f"wrote {(out / 'boundaries_fig07.png').resolve()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
