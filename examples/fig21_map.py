"""Figure 21: the bouncing transition moves away from W0 = 2 lam as omega0 nears omega_s.

n = 6, beta = 0.276, psi = 63.1 (the caption; omega_s = 9.17), lam = 2.3 (the
caption gives none), W0 / lam from 1.05 to 4 and omega0 from 1 to 12.  For each
omega0 the smallest W0 / lam that bounces is the transition (section 6.2.1)::

    python examples/fig21_map.py --quick    # 12 x 10 cells, under a minute
    python examples/fig21_map.py            # 45 x 40 cells

It writes ``fig21_map.npz`` and ``fig21_map.png`` into ``--out`` and prints where.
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
                        help="%d x %d cells instead of 45 x 40" % maps.QUICK["fig21"])
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--store", default=None, help="directory to keep finished chunks in")
    parser.add_argument("--load", default=None, metavar="NPZ",
                        help="draw a result saved before (a fig21_map.npz) instead of computing" )
    args = parser.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resolution = maps.QUICK["fig21"] if args.quick else (45, 40)
    if args.load:
        result = SweepResult.load(args.load)
    else:
        executor = cf.ProcessPoolExecutor(args.workers) if args.workers else None
        try:
            result = maps.fig21_data(resolution, executor=executor, store=args.store)
        finally:
            if executor is not None:
                executor.shutdown()

    tr = maps.bouncing_transition(result, "omega0")
    print(f"omega_s = {result.base.omega_s:.3f}; regimes: {result.counts()['axial']}")
    print(" omega0 | last drilling W0/lam | first bouncing W0/lam")
    for w, lo, hi in zip(tr.values, tr.last_drilling, tr.first_bouncing):
        hi_text = f"{hi:.3f}" if np.isfinite(hi) else "none (no bouncing up to the top)"
        print(f" {w:6.2f} | {lo:20.3f} | {hi_text}")
    data = result.save(out / "fig21_map.npz") if not args.load else args.load
    fig = maps.plot_fig21(result)
    png = out / "fig21_map.png"
    fig.savefig(png, dpi=150)
    print(f"{'read' if args.load else 'wrote'} {data}")
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
