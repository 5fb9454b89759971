"""The boundaries as curves on Figures 7 and 22's bases (examples/boundaries_fig07.py and
examples/boundaries_fig22.py; docs/maps.md, "The boundaries as curves").

Figure 7's base (beta = 0.43, lam = 4.2) and Figure 22's (Figure 11's preset) are cases the
tracker was not built on; each bracket is checked against the map's own runs.
"""

import numpy as np
import pytest

from drillsim import maps
from drillsim.boundaries import track_boundary
from drillsim.figures.maps import FIG22_BASE
from drillsim.sweeps import SweepResult
from drillsim.sweeps.cell import map_dt, run_cell
from drillsim.sweeps.classify import AXIAL_REGIMES, TORSIONAL_REGIMES

FIG07_PSI30 = maps.FIG07_BASE.replace(psi=30.0)    # omega_s = 2 sqrt(2 psi / n) = 6.32


def labels(params, revolutions=300, transient=50):
    rec = run_cell(params, map_dt(params), revolutions, transient)
    return AXIAL_REGIMES[rec["axial"]], TORSIONAL_REGIMES[rec["torsional"]]


def test_fig07_onset_rises_towards_omega_s_and_ends_there():
    """psi = 30: the bouncing onset lies above W0 = 2 lam, rises as omega0 nears omega_s,
    and above omega_s (the axial equilibrium stable, section 4.3) there is none up to the
    map's top W0 = 14.7; each bracket holds on the map's runs."""
    base = FIG07_PSI30
    curve = track_boundary(base, "bouncing", x_values=[1.0, 4.0, 7.0], y_range=(2.1, 14.7),
                           guess=2.0 * base.lam, tol=0.01)
    assert curve.status.tolist() == ["found", "found", "none"]
    assert 7.0 > base.omega_s
    ratio = curve.y[:2] / base.lam
    assert np.all(ratio > 2.0) and ratio[1] > ratio[0] + 0.05
    for xv, lo, hi in zip(curve.x[:2], curve.lower, curve.upper):
        p = base.replace(omega0=float(xv))
        assert labels(p.replace(W0=float(lo)))[0] != "bouncing"
        assert labels(p.replace(W0=float(hi)))[0] == "bouncing"
    assert labels(base.replace(omega0=7.0, W0=14.7))[0] == "equilibrium"


def test_fig22_line_leaves_stick_slip_below_the_coexisting_orbits_torus_point():
    """At Figure 22's W0 = 3.44 the paper's start stops reaching a stick at omega0* between
    5.5 and 6.0766 (the torus bifurcation below which the stick-slip orbit that the
    downward sweep follows ends, docs/orbits.md); the bracket holds on the map's runs."""
    curve = track_boundary(FIG22_BASE, "stick_slip", x="W0", x_values=[FIG22_BASE.W0],
                           y="omega0", y_range=(3.0, 12.0), scan_step=0.25, yes_above=False,
                           tol=0.01)
    assert curve.status[0] == "found"
    assert 5.5 < curve.lower[0] < curve.upper[0] < 6.0766
    assert labels(FIG22_BASE.replace(omega0=float(curve.lower[0])))[1] == "stick_slip"
    assert labels(FIG22_BASE.replace(omega0=float(curve.upper[0])))[1] != "stick_slip"


def test_fig07_example_draws_one_curve_per_panel(tmp_path):
    from _examples import load_example

    example = load_example("boundaries_fig07")
    psis, omega0, W0 = [30.0, 63.1], np.array([1.0, 8.0]), np.array([6.0, 9.0, 12.0])
    data = {"axial": np.full((2, 2, 3), AXIAL_REGIMES.index("limit_cycle")),
            "torsional": np.full((2, 2, 3), TORSIONAL_REGIMES.index("stick_slip"))}
    result = SweepResult(maps.FIG07_BASE, ("psi", "omega0", "W0"), [psis, omega0, W0], data)
    curves = [track_boundary(result.select(psi=psi).base, "bouncing", x_values=[1.0],
                             y_range=(2.1, 14.7), guess=8.4, tol=0.05, revolutions=60,
                             transient=10) for psi in psis]
    fig = example.draw(result, curves)
    tracked = [[line for line in ax.get_lines() if line.get_label() == "bouncing onset (tracked)"]
               for ax in fig.axes[:2]]
    assert [len(lines) for lines in tracked] == [1, 1]
    assert tracked[0][0].get_ydata()[0] == pytest.approx(curves[0].y[0])
    fig.savefig(tmp_path / "b.png")
    assert (tmp_path / "b.png").stat().st_size > 5_000
