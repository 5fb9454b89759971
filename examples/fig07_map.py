"""Figure 7: the axial regimes in the (omega0, W0) plane for several psi.

n = 6, beta = 0.43, lam = 4.2 (the caption), psi = 30, 63.1 and 120; the
predicted boundaries omega0 = omega_s = 2 sqrt(2 psi / n) and W0 = 2 lam are
drawn over each panel.  Every cell is 300 bit revolutions of the full model::

    python examples/fig07_map.py --quick    # 3 x 10 x 8 cells, under a minute
    python examples/fig07_map.py            # 3 x 40 x 40 cells

It writes ``fig07_map.npz`` and ``fig07_map.png`` into ``--out`` and prints where.
"""

import argparse
import concurrent.futures as cf
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

from drillsim import SweepResult, maps  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="3 x %d x %d cells instead of 3 x 40 x 40" % maps.QUICK["fig07"])
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--store", default=None, help="directory to keep finished chunks in")
    parser.add_argument("--load", default=None, metavar="NPZ",
                        help="draw a result saved before (a fig07_map.npz) instead of computing" )
    args = parser.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resolution = maps.QUICK["fig07"] if args.quick else (40, 40)
    if args.load:
        result = SweepResult.load(args.load)
    else:
        executor = cf.ProcessPoolExecutor(args.workers) if args.workers else None
        try:
            result = maps.fig07_data(resolution, executor=executor, store=args.store)
        finally:
            if executor is not None:
                executor.shutdown()

    for psi in result.coords["psi"]:
        sub = result.select(psi=psi)
        a = sub.axial_regime
        omega = sub.coords["omega0"]
        above = omega > sub.base.omega_s
        drilling = a != "not_drilling"
        eq_above = np.mean(a[above][drilling[above]] == "equilibrium") if above.any() else np.nan
        eq_below = np.mean(a[~above][drilling[~above]] == "equilibrium") if (~above).any() else np.nan
        print(f"psi = {psi:g} (omega_s = {sub.base.omega_s:.2f}): {sub.counts()['axial']}; "
              f"equilibrium in {100 * eq_above:.0f}% of drilling cells above omega_s, "
              f"{100 * eq_below:.0f}% below")
    agreement = maps.prediction_agreement(result)
    print(f"bouncing agrees with section 4.3's prediction on {100 * agreement['agree']:.1f}% "
          f"of {agreement['cells']} drilling cells ({agreement['failed']} failed, left out)")
    data = result.save(out / "fig07_map.npz") if not args.load else args.load
    fig = maps.plot_fig07(result)
    png = out / "fig07_map.png"
    fig.savefig(png, dpi=150)
    print(f"{'read' if args.load else 'wrote'} {data}")
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
