"""The maps' boundaries as curves (drillsim.boundaries): a boundary tracker checked by the map's runs.

The fast tests follow short curves at a coarse tolerance and few revolutions; the
checks of docs/maps.md's numbers (omega0 from 1 to 12, tol = 1e-4, 300 revolutions,
checked by an independent scan and bisection) are marked slow.
"""

import dataclasses

import numpy as np
import pytest

from drillsim import maps
from drillsim.boundaries import (FIG06_W0_RANGE, BoundaryCurve, fig06_boundary, locate, side,
                                 track_boundary)
from drillsim.sweeps import SweepResult
from drillsim.sweeps.cell import map_dt, run_cell
from drillsim.sweeps.classify import AXIAL_REGIMES, TORSIONAL_REGIMES

BASE = maps.FIG06_BASE      # n = 6, psi = 63.1, beta = 0.276, lam = 2


def labels(params, revolutions, transient):
    rec = run_cell(params, map_dt(params), revolutions, transient)
    return AXIAL_REGIMES[rec["axial"]], TORSIONAL_REGIMES[rec["torsional"]]


def test_side_rules():
    assert side("bouncing", "bouncing", "none")
    assert not side("bouncing", "limit_cycle", "stick_slip")
    assert side("stick_slip", "limit_cycle", "stick_slip")
    assert side("stick_slip", "bouncing", "none")
    assert not side("stick_slip", "limit_cycle", "growing")
    assert not side("stick_slip", "not_drilling", "none")
    with pytest.raises(ValueError, match="failed"):
        side("bouncing", "failed", "none")


@pytest.mark.parametrize("kwargs, message", [
    ({"boundary": "fold"}, "boundary = 'fold' is not valid"),
    ({"y": "omega0"}, "x and y must be different"),
    ({"y": "n"}, "y = 'n' is not valid"),
    ({"y_range": (4.0, 3.0)}, "y_range"),
    ({"y_range": (2.0, 8.0), "tol": 7.0}, "tol = 7.0 is out of range"),
    ({"x_values": []}, "x_values must be a non-empty"),
    ({"x_values": [-1.0, 2.0]}, "omega0"),
    ({"guess": 9.0}, "guess = 9.0 is out of range"),
    ({"revolutions": 0}, "revolutions = 0 is out of range"),
    ({"transient": 60}, "transient = 60 is out of range"),
])
def test_bad_arguments_are_named(kwargs, message):
    args = {"boundary": "bouncing", "x_values": [3.0], "y_range": (2.0, 8.0),
            "revolutions": 60.0} | kwargs
    boundary = args.pop("boundary")
    with pytest.raises(ValueError, match=message):
        track_boundary(BASE, boundary, **args)


def test_bouncing_brackets_hold_on_the_maps_own_runs():
    """Each point's bracket: the map's run does not bounce at lower and bounces at upper."""
    revolutions, transient = 60.0, 10.0
    curve = track_boundary(BASE, "bouncing", x_values=[3.0, 3.5, 4.0], y_range=(2.0, 8.0),
                           guess=4.0, tol=0.005, revolutions=revolutions, transient=transient)
    assert curve.status.tolist() == ["found"] * 3
    assert np.all(curve.upper - curve.lower <= 0.005)
    assert np.all(curve.above == "bouncing")
    for xv, lo, hi in zip(curve.x, curve.lower, curve.upper):
        p = BASE.replace(omega0=float(xv))
        assert labels(p.replace(W0=float(lo)), revolutions, transient)[0] != "bouncing"
        assert labels(p.replace(W0=float(hi)), revolutions, transient)[0] == "bouncing"
    # the paper's prediction below omega_s: W0 = 2 lam (4.20), the map's just above it
    assert np.all((curve.y > 2 * BASE.lam) & (curve.y < 2.2 * BASE.lam))
    # the secant predictor and the adapted bracket cost fewer runs than the first point's
    assert curve.runs[-1] < curve.runs[0]


def test_locate_is_an_independent_check_of_the_tracker():
    """At omega0 = 6 (the map's 300 revolutions) the side changes once near the onset."""
    curve = track_boundary(BASE, "bouncing", x_values=[5.5, 6.0], y_range=(2.0, 8.0),
                           guess=4.0, tol=0.002)
    status, lower, upper, above, runs = locate(BASE.replace(omega0=6.0), "bouncing",
                                               y_range=(2.0, 8.0), scan_step=0.1, tol=0.002)
    assert status == "found" and above == "bouncing" and runs > curve.runs[-1]
    assert abs(0.5 * (lower + upper) - curve.y[-1]) <= 0.002


def test_fewer_revolutions_move_the_onset():
    """Bouncing "within the run": at 60 revolutions the side changes more than once near the
    onset at omega0 = 4, and the tracker's crossing is not the scan's (docs/maps.md)."""
    kwargs = {"revolutions": 60.0, "transient": 10.0, "tol": 0.002, "y_range": (2.0, 8.0)}
    curve = track_boundary(BASE, "bouncing", x_values=[3.5, 4.0], guess=4.0, **kwargs)
    _, lower, _, _, _ = locate(BASE.replace(omega0=4.0), "bouncing", scan_step=0.1,
                               **kwargs)
    # yes at the tracker's upper, no at the scan's lower above it, yes at the scan's upper
    assert curve.upper[-1] < lower


def test_stick_slip_onset_at_fig6_speed():
    """At omega0 = 4 the stick-slip band starts above W0 = lam (Fig. 6's ``growing`` cells)."""
    curve = track_boundary(BASE, "stick_slip", x_values=[4.0], y_range=(2.0, 8.0),
                           scan_step=0.2, tol=0.01)
    assert curve.status[0] == "found" and curve.above[0] == "stick_slip"
    assert 2.0 < curve.lower[0] < curve.upper[0] < 2.5
    p = BASE.replace(omega0=4.0)
    assert labels(p.replace(W0=float(curve.lower[0])), 300, 50)[1] == "growing"
    assert labels(p.replace(W0=float(curve.upper[0])), 300, 50)[1] == "stick_slip"


def test_end_of_stick_slip_in_omega0_has_its_yes_side_below():
    """yes_above=False: at fixed W0 the run has stick below omega0* and none above it."""
    curve = track_boundary(BASE, "stick_slip", x="W0", x_values=[3.0], y="omega0",
                           y_range=(3.0, 9.0), scan_step=0.5, tol=0.01, yes_above=False)
    assert curve.status[0] == "found" and 5.0 < curve.y[0] < 6.5
    p = BASE.replace(W0=3.0)
    assert labels(p.replace(omega0=float(curve.lower[0])), 300, 50)[1] == "stick_slip"
    assert labels(p.replace(omega0=float(curve.upper[0])), 300, 50) == ("limit_cycle",
                                                                       curve.above[0])
    assert curve.labels_at(3.0, [4.0, 7.0]).tolist() == [True, False]


def test_no_boundary_in_range_is_said():
    """Above omega_s the axial equilibrium is stable: no bouncing up to 4 lam."""
    curve = track_boundary(BASE, "bouncing", x_values=[10.0], y_range=(2.0, 8.0), guess=4.0,
                           tol=0.01, revolutions=60.0)
    assert curve.status.tolist() == ["none"] and np.isnan(curve.y[0]) and curve.runs[0] == 1


def _curve(status, lower, upper):
    n = len(status)
    return BoundaryCurve("bouncing", "omega0", "W0", BASE, np.array([1.0, 2.0, 3.0][:n]),
                         np.array(lower, float), np.array(upper, float), np.full(n, ""),
                         np.array(status), np.ones(n, int), 0.01, 300.0, 50.0, 0.0)


def test_agreement_counts_cells_on_the_same_side():
    curve = _curve(["found", "none", "found"], [4.1, np.nan, 4.5], [4.11, np.nan, 4.51])
    W0 = np.array([4.0, 4.2, 4.4, 4.6])
    axial = np.array([["limit_cycle", "bouncing", "bouncing", "bouncing"],     # agrees
                      ["limit_cycle", "limit_cycle", "bouncing", "failed"],     # one differs
                      ["limit_cycle", "limit_cycle", "limit_cycle", "bouncing"]])
    data = {"axial": np.vectorize(AXIAL_REGIMES.index)(axial),
            "torsional": np.zeros(axial.shape, int)}
    result = SweepResult(BASE, ("omega0", "W0"), [curve.x, W0], data,
                         attrs={"revolutions": 300.0, "transient": 50.0})
    a = curve.agreement(result)
    assert a["cells"] == 11 and a["failed"] == 1 and a["outside"] == 0
    assert a["disagree"] == [(2.0, 4.4, True)]
    assert a["agree"] == pytest.approx(10 / 11)
    assert curve.agreement_text(result).endswith(
        "90.9 % of 11 cells on the map's side (1 not: [(2.0, 4.4, True)])")
    narrow = dataclasses.replace(curve, y_range=(4.1, 8.0))
    assert narrow.agreement(result)["outside"] == 3
    falling = dataclasses.replace(curve, yes_above=False)
    assert falling.agreement(result)["agree"] == pytest.approx(1 / 11)
    with pytest.raises(ValueError, match="revolutions"):
        curve.agreement(SweepResult(BASE, ("omega0", "W0"), [curve.x, W0], data,
                                    attrs={"revolutions": 60.0}))
    with pytest.raises(ValueError, match="not a point of the curve"):
        curve.agreement(SweepResult(BASE, ("omega0", "W0"), [[1.0, 2.5, 3.0], W0], data))


@pytest.mark.slow
def test_bouncing_onset_over_1_to_12_checked_by_bisection():
    """docs/maps.md: the bouncing onset over omega0 in [1, 12] to 1e-4, checked at fixed omega0.

    At omega0 = 6 and 8 the scan-and-bisection check finds the tracked crossing to 1e-4; at
    2 and 4 it finds another one below it, within 1e-3: the map's side changes more than
    once there (a "yes" below a "no" within 5e-4 of the onset).
    """
    curve = fig06_boundary("bouncing", np.round(np.linspace(1.0, 12.0, 45), 10))
    found = curve.status == "found"
    assert np.all(curve.upper[found] - curve.lower[found] <= 1e-4)
    assert found[curve.x <= 8.75].all() and not found[curve.x > 8.75].any()
    for omega0, within in ((2.0, 1e-3), (4.0, 1e-3), (6.0, 1e-4), (8.0, 1e-4)):
        status, lower, upper, _, _ = locate(BASE.replace(omega0=omega0), "bouncing",
                                            y_range=FIG06_W0_RANGE, scan_step=0.05)
        i = int(np.flatnonzero(curve.x == omega0)[0])
        assert status == "found"
        assert abs(0.5 * (lower + upper) - curve.y[i]) <= within
        if within > 1e-4:
            assert upper < curve.lower[i]


@pytest.mark.slow
def test_stick_slip_onset_checked_by_bisection():
    xs = np.round(np.linspace(1.0, 12.0, 45), 10)
    curve = fig06_boundary("stick_slip", xs[(xs >= 3.0) & (xs <= 5.5)])
    assert np.all(curve.above == "stick_slip")
    for omega0 in (3.0, 4.0, 5.0):
        _, lower, upper, _, _ = locate(BASE.replace(omega0=omega0), "stick_slip",
                                       y_range=FIG06_W0_RANGE, scan_step=0.05)
        i = int(np.flatnonzero(curve.x == omega0)[0])
        assert abs(0.5 * (lower + upper) - curve.y[i]) <= 1e-4


def test_example_draws_curves_over_both_maps(tmp_path):
    from _examples import load_example

    example = load_example("boundaries_fig06")
    curve = _curve(["found", "none", "found"], [4.1, np.nan, 4.5], [4.11, np.nan, 4.51])
    stick = dataclasses.replace(curve, boundary="stick_slip",
                                above=np.array(["stick_slip", "", "bouncing"]))
    W0 = np.array([4.0, 4.2, 4.4, 4.6])
    data = {"axial": np.full((3, 4), AXIAL_REGIMES.index("limit_cycle")),
            "torsional": np.full((3, 4), TORSIONAL_REGIMES.index("stick_slip"))}
    result = SweepResult(BASE, ("omega0", "W0"), [curve.x, W0], data)
    end = dataclasses.replace(curve, x_name="W0", y_name="omega0", x=W0[:3], yes_above=False)
    fig = example.draw(result, [curve, stick], end)
    assert [len(ax.get_lines()) for ax in fig.axes] == [3, 5]
    fig.savefig(tmp_path / "b.png")
    assert (tmp_path / "b.png").stat().st_size > 5_000
    fig21 = example.draw_fig21(result, curve)
    assert all("bouncing onset (tracked)" in [t.get_text() for t in ax.get_legend().get_texts()]
               for ax in fig21.axes[:2])


def test_the_stick_slip_boundary_in_lam_is_the_one_in_W0_mirrored():
    """docs/orbits.md: without contact loss the model sees W0 and lam only through W0 - lam,
    so at the base's W0 = 3 the boundary in lam is 5 - W0* (lam = 2); the bouncing onset
    (contact lost) is not, and lies near W0 / lam = 2.04 in both planes at omega0 = 2."""
    from drillsim.boundaries import fig06_boundary

    in_w0 = fig06_boundary("stick_slip", [4.0], tol=1e-3)
    in_lam = fig06_boundary("stick_slip", [4.0], tol=1e-3, plane="lam")
    assert in_lam.status[0] == "found" and in_lam.yes_above is False
    assert in_lam.y[0] == pytest.approx(5.0 - in_w0.y[0], abs=1e-12)
    bounce_w0 = fig06_boundary("bouncing", [2.0], tol=1e-3)
    bounce_lam = fig06_boundary("bouncing", [2.0], tol=1e-3, plane="lam")
    assert abs(bounce_lam.y[0] - (5.0 - bounce_w0.y[0])) > 0.3
    assert bounce_w0.y[0] / 2.0 == pytest.approx(3.0 / bounce_lam.y[0], abs=5e-3)
    with pytest.raises(ValueError, match="plane"):
        fig06_boundary("bouncing", [2.0], plane="psi")
    with pytest.raises(ValueError, match="goes with along = 'omega0'"):
        fig06_boundary("bouncing", [3.0], along="W0", plane="lam")
