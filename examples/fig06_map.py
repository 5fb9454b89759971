"""Figure 6: the axial regimes in the (W0, lam) plane, with the prediction W0/lam = 2.

n = 6, beta = 0.276, omega0 = 4, psi = 63.1 (the caption); every cell is 300 bit
revolutions of the full model.  Run from anywhere::

    python examples/fig06_map.py --quick            # 20 x 20 cells, well under a minute
    python examples/fig06_map.py                    # 100 x 100 cells (the benchmark map)
    python examples/fig06_map.py --store fig06.store   # resumable if interrupted

It writes ``fig06_map.npz`` (the :class:`drillsim.SweepResult`, reload it with
``SweepResult.load``) and ``fig06_map.png`` into ``--out`` and prints where.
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
                        help=f"{maps.QUICK['fig06']} x {maps.QUICK['fig06']} cells instead of 100 x 100")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--store", default=None, help="directory to keep finished chunks in")
    parser.add_argument("--load", default=None, metavar="NPZ",
                        help="draw a result saved before (a fig06_map.npz) instead of computing" )
    args = parser.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resolution = maps.QUICK["fig06"] if args.quick else 100
    if args.load:
        result = SweepResult.load(args.load)
    else:
        executor = cf.ProcessPoolExecutor(args.workers) if args.workers else None
        try:
            result = maps.fig06_data(resolution, executor=executor, store=args.store)
        finally:
            if executor is not None:
                executor.shutdown()

    agreement = maps.prediction_agreement(result)
    tr = maps.bouncing_transition(result, "lam")
    print(f"regimes: {result.counts()['axial']}")
    print(f"bouncing agrees with the prediction W0/lam >= 2 (4.20) on "
          f"{100 * agreement['agree']:.1f}% of {agreement['cells']} drilling cells "
          f"({agreement['bounced_not_predicted']} bounced below 2, "
          f"{agreement['predicted_not_bounced']} did not bounce above 2)")
    ok = np.isfinite(tr.estimate)
    if ok.any():
        print(f"bouncing transition W0/lam: median {float(np.median(tr.estimate[ok])):.3f}, "
              f"range {tr.estimate[ok].min():.3f} .. {tr.estimate[ok].max():.3f} "
              f"over {int(ok.sum())} values of lam")
    data = result.save(out / "fig06_map.npz") if not args.load else args.load
    ax = maps.plot_fig06(result)
    png = out / "fig06_map.png"
    ax.figure.savefig(png, dpi=150)
    print(f"{'read' if args.load else 'wrote'} {data}")
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
