"""The boundaries that cross Figure 22's line of speeds, and how its points fall on them.

Figure 22 (the mean friction over a torsional cycle against omega0) is drawn at Figure
11's parameters (n = 6, psi = 63.1, beta = 0.276, lam = 2.3, W0 = 3.44), a line
``W0 = 3.44`` across Figure 21's (omega0, W0) map.  Along it this script locates

* the end of torsional stick-slip from the paper's start (the maps' run: 300 revolutions,
  the kick ``phi'(0) = 1e-3 omega0``), :func:`drillsim.boundaries.track_boundary` with the
  "stick or bounce" side below, to ``tol`` in omega0;
* the bouncing onset, none below ``W0 = 2 lam`` on this line (checked by one run of the
  map at each of Figure 22's speeds);
* the axial Hopf point ``omega_s``, where the fast subsystem's limit cycle (Figure 22's
  white dots) is born;
* the fold of the period-1 stick-slip orbit that ends Figure 11's window,
  :func:`drillsim.orbits.continue_orbit` from ``omega0 = 4``;

runs the map's cell at each of Figure 22's speeds on that line, and prints the share of
those cells the tracked boundary puts on the side their runs are on::

    python examples/boundaries_fig22.py --quick   # Figure 22's 12 speeds, tol = 1e-3
    python examples/boundaries_fig22.py           # its 34 speeds, tol = 1e-4

It writes ``boundaries_fig22.png`` into ``--out``.
"""

import argparse
from pathlib import Path

import numpy as np

from drillsim import sweep
from drillsim.boundaries import track_boundary
from drillsim.figures.maps import FIG22_BASE, fig22, fig22_data
from drillsim.orbits import continue_orbit, periodic_orbit

OMEGA0_RANGE = (3.0, 12.0)   # where the end of stick-slip is sought (as on Figure 6's base)


def stick_slip_end(tol):
    """``omega0*`` at Figure 22's ``W0``: stick or bounce below it, neither above it."""
    return track_boundary(FIG22_BASE, "stick_slip", x="W0", x_values=[FIG22_BASE.W0],
                          y="omega0", y_range=OMEGA0_RANGE, scan_step=0.25, yes_above=False,
                          tol=tol)


def period_one_fold():
    """The fold that ends the period-1 stick-slip window of Figure 11 (``omega0`` 4.0474)."""
    branch = continue_orbit(periodic_orbit(FIG22_BASE), "omega0", step=0.01, max_points=12)
    return next(s.value for s in branch.special if s.kind == "fold")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="12 speeds, tol = 1e-3")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tol = 1e-3 if args.quick else 1e-4
    data = fig22_data(args.quick)
    end = stick_slip_end(tol)
    cells = sweep(FIG22_BASE, omega0=list(data["omega0"]), W0=[FIG22_BASE.W0], revolutions=300,
                  progress=False)
    a = end.agreement(cells)
    bounced = int(np.sum(cells.axial_regime == "bouncing"))
    fold = period_one_fold()
    print(f"end of stick-slip at W0 = {FIG22_BASE.W0:g}: omega0 in ({end.lower[0]:.6f}, "
          f"{end.upper[0]:.6f}] ({end.status[0]}, {end.runs.sum()} runs, {end.seconds:.1f} s)")
    print(f"Figure 22's {a['cells']} speeds: {100 * a['agree']:.1f} % on the side the curve "
          f"gives ({len(a['disagree'])} not: {a['disagree']}); {a['outside']} below omega0 = "
          f"{OMEGA0_RANGE[0]:g} left out (listed below); {bounced} bounced")
    print(f"omega_s = {FIG22_BASE.omega_s:.6f}; the period-1 fold at omega0 = {fold:.7f}")
    for w, ax_regime, t_regime, full, fast in zip(cells.coords["omega0"], cells.axial_regime[:, 0],
                                                  cells.torsional_regime[:, 0], data["full"],
                                                  data["fast"]):
        print(f"  omega0 = {w:7.4f}: {ax_regime}, {t_regime}; mean friction {full:.4f} "
              f"(the fast subsystem's {fast:.4f})")
    fig = fig22(data)
    ax = fig.axes[0]
    ax.axvline(end.y[0], color="k", ls="-", lw=1.5,
               label=rf"end of stick-slip (tracked, $\omega_o$ = {end.y[0]:.4f})")
    ax.axvline(fold, color="k", ls="--", lw=1.0,
               label=rf"fold of the period-1 orbit ($\omega_o$ = {fold:.4f})")
    stick = cells.torsional_regime[:, 0] == "stick_slip"
    ax.plot(cells.coords["omega0"][stick], np.zeros(stick.sum()), "k|", ms=12,
            label="speeds whose map cell has stick")
    ax.legend(fontsize=8)
    fig.savefig(out / "boundaries_fig22.png", dpi=150)
    print(f"wrote {(out / 'boundaries_fig22.png').resolve()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
