"""Command line: ``drillsim simulate ...`` (also ``python -m drillsim``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["main"]


def _build_parser():
    from .params import PRESETS

    parser = argparse.ArgumentParser(
        prog="drillsim",
        description="Coupled axial-torsional drill-bit dynamics (Germay et al. 2009).",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    sim = sub.add_parser(
        "simulate", help="simulate the full model (2.10)-(2.12)",
        description="Simulate the full model and print its summary. Parameters not given "
        "come from --preset (default: fig11).",
    )
    sim.add_argument("--preset", default="fig11", choices=sorted(PRESETS),
                     help="named parameter set of the paper (default: %(default)s)")
    for name, kind, text in (
        ("n", int, "number of blades (integer >= 1)"),
        ("psi", float, "drill-string group psi > 0"),
        ("beta", float, "bit geometry group beta >= 0"),
        ("lam", float, "bluntness lambda >= 0"),
        ("W0", float, "weight on bit W0 >= 0 (W0 <= lam: not drilling)"),
        ("omega0", float, "rotary speed omega0 > 0"),
    ):
        sim.add_argument(f"--{name}", type=kind, help=text)
    sim.add_argument("--t-end", type=float, default=100.0,
                     help="end time tau (default: %(default)s)")
    sim.add_argument("--revolutions", type=float,
                     help="stop after this many bit revolutions instead of at --t-end")
    sim.add_argument("--dt", type=float,
                     help="nominal step (default: 0.05/sqrt(n psi), see docs/numerics.md)")
    sim.add_argument("--dphi0", type=float, help="initial rotary kick phi'(0) (default 1e-3 omega0)")
    sim.add_argument("--state0", type=float, nargs=4, metavar=("U", "DU", "PHI", "DPHI"),
                     help="full initial state; overrides --dphi0")
    sim.add_argument("--record-every", type=int, default=1,
                     help="keep one sample every this many steps (default: %(default)s)")
    sim.add_argument("--json", action="store_true", help="print summary() and parameters as JSON")
    sim.add_argument("--plot", type=Path, metavar="FILE",
                     help="save a plot of u', phi' and the delay against time to FILE")
    figs = sub.add_parser(
        "figures", help="regenerate the paper's figures and an HTML gallery",
        description="Compute and draw every figure of the paper that drillsim reproduces, "
        "and write DIR/index.html with each figure beside the paper's caption and a verdict.",
    )
    figs.add_argument("--out", type=Path, default=Path("figures"),
                      help="output directory (default: %(default)s)")
    figs.add_argument("--quick", action="store_true", help="coarse resolutions (a few minutes)")
    figs.add_argument("--only", type=_figure_list, metavar="N,M,...",
                      help="only these figure numbers, e.g. 6,11")
    return parser


def _figure_list(text):
    try:
        return [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected figure numbers like 6,11; got {text!r}")


def _figures(args):
    from .gallery import build_gallery

    failed = build_gallery(args.out, quick=args.quick, only=args.only)
    if failed:
        print(f"drillsim: {failed} figure(s) failed; see the gallery for the tracebacks",
              file=sys.stderr)
    return 1 if failed else 0


def _simulate(args):
    from .model import simulate
    from .params import PRESETS, Params

    values = dict(PRESETS[args.preset]["params"])
    for name in ("n", "psi", "beta", "lam", "W0", "omega0"):
        if getattr(args, name) is not None:
            values[name] = getattr(args, name)
    params = Params(**values)
    t_end = None if args.revolutions is not None and args.t_end is None else args.t_end
    result = simulate(params, t_end, dt=args.dt, dphi0=args.dphi0, state0=args.state0,
                      record_every=args.record_every, revolutions=args.revolutions)
    summary = result.summary()
    if args.json:
        print(json.dumps({"params": params.as_dict(), "dt": result.dt, "summary": summary},
                         indent=2))
    else:
        print(f"drillsim: {params}")
        print(f"  dt = {result.dt:.6g}, {summary['steps']} steps, {summary['events']} mode "
              f"switches; {result.message}")
        for key in ("std_dphi", "rms_dphi", "mean_lambda_n_g", "axial_stick_fraction",
                    "torsional_stick_fraction", "t_bounce"):
            if summary.get(key) is not None:
                print(f"  {key:25s} {summary[key]:.6g}")
    if args.plot is not None:
        if result.t.size < 2:
            raise ValueError("nothing to plot: the run has fewer than two samples")
        import matplotlib

        matplotlib.use("Agg")
        from .plotting import plot_time_series

        fig = plot_time_series(result)
        args.plot.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot, dpi=130)
        print(f"wrote {args.plot.resolve()}", file=sys.stderr if args.json else sys.stdout)
    return 0 if result.success else 1


def main(argv=None):
    """Entry point of the ``drillsim`` command; returns the exit status."""
    parser = _build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "simulate":
            return _simulate(args)
        if args.command == "figures":
            return _figures(args)
    except ValueError as exc:
        print(f"drillsim: error: {exc}", file=sys.stderr)
        return 2
    return 0
