"""The work the orbit tools save without changing a number (drillsim.orbits, issue 21's speed).

What is checked against what:

* the crossing Newton's method ends on is its own last evaluation, reused: the orbit's
  return is the one a fresh run of the section map gives, bit for bit, and the
  multipliers start from it;
* a branch followed without the multipliers' uncertainty (``multiplier_errors=False``)
  has the same points, multipliers and special points, in fewer runs;
* the family of starts files the sweeps' own measurements (no second measurement);
* a section's history, given to the integrator as an array, runs as the same history
  given as lists (the kernel sees the same anchors), and fills the rows of the formulas
  of :func:`~drillsim.orbits.profile.section_history`;
* the diagram's legend, placed on one layout of the figure where it lies inside the
  axes, goes to the corner a layout per corner finds.
"""

import numpy as np
import pytest

from drillsim import Params, contact
from drillsim.model import simulate_fixed
from drillsim.orbits import attractors, continue_orbit, periodic_orbit
from drillsim.orbits.profile import Profile, monotone_angle, section_history
from drillsim.orbits.shooting import FixedNodes, floquet_multipliers, make_section

FIG11 = Params.preset("fig11")


@pytest.fixture(scope="module")
def orbit4():
    return periodic_orbit(FIG11, multipliers=4)


def test_the_orbit_return_is_a_fresh_run_of_the_map(orbit4):
    section = make_section(FIG11, "full", None, "analytical", "omega_s", 1, None)
    again = section.cross(orbit4.profile).trace
    for name in ("tau", "theta", "x", "dx", "dtheta", "kinks"):
        assert np.array_equal(getattr(again, name), getattr(orbit4.trace, name)), name
    assert again.stick_time == orbit4.trace.stick_time


def test_multipliers_from_the_known_return_are_those_from_a_fresh_one(orbit4):
    section = make_section(FIG11, "full", None, "analytical", "omega_s", 1, None)
    z = orbit4.profile.unknowns()
    fresh = FixedNodes(section, orbit4.profile)
    values, errors = floquet_multipliers(fresh, z, 4)
    known = FixedNodes(section, orbit4.profile)
    value = Profile.read(orbit4.trace, like=orbit4.profile).unknowns()
    again, spread = floquet_multipliers(known, z, 4, value)
    assert np.array_equal(values, again) and np.array_equal(errors, spread)
    assert known.runs == fresh.runs - 1
    assert np.array_equal(values, orbit4.multipliers)
    alone, none = floquet_multipliers(known, z, 4, value, errors=False)
    assert np.array_equal(alone, values) and np.all(np.isnan(none))


def test_a_branch_without_the_uncertainty_is_the_same_branch_in_fewer_runs(orbit4):
    kwargs = dict(step=0.02, bounds=(3.9, 4.1), max_points=4, multipliers=4)
    full = continue_orbit(orbit4, "omega0", **kwargs)
    lean = continue_orbit(orbit4, "omega0", multiplier_errors=False, **kwargs)
    assert np.array_equal(lean.values, full.values)
    assert np.array_equal(lean.period, full.period)
    for a, b in zip(lean.orbits[1:], full.orbits[1:]):
        assert np.array_equal(a.multipliers, b.multipliers)
        assert np.all(np.isnan(a.multiplier_errors)) and np.all(np.isfinite(b.multiplier_errors))
    assert lean.special_points == full.special_points
    assert lean.runs < full.runs - 8 * (len(full.orbits) - 1)


def test_multiplier_errors_must_be_a_bool(orbit4):
    with pytest.raises(ValueError, match="multiplier_errors"):
        continue_orbit(orbit4, "omega0", multiplier_errors="no")


def test_the_family_files_the_sweeps_own_measurements():
    atlas = attractors(FIG11, "omega0", [3.9, 4.0], seeds=0, settle=60.0, measure=30.0)
    for i in range(2):
        for name, point in (("up", atlas.sweeps.up[i]), ("down", atlas.sweeps.down[i])):
            entry = next(f for f in atlas.found[i] if name in f.starts)
            if entry.starts[0] == name:      # the first start to reach it is measured
                assert entry.attractor is point.attractor


def test_an_array_history_runs_as_the_same_history_in_lists(orbit4):
    state0, history = orbit4.profile.history(FIG11)
    kwargs = dict(t_end=20.0, state0=state0, record_every=0)
    as_array = simulate_fixed(FIG11, history=history, **kwargs)
    as_lists = simulate_fixed(FIG11, history=history.tolist(), **kwargs)
    assert as_array.final_state == as_lists.final_state
    assert np.array_equal(as_array.history_anchors(), as_lists.history_anchors())
    # rates of the state that differ from the last anchor's add a row at tau = 0
    moved = (state0[0], state0[1] + 1e-3, state0[2], state0[3])
    runs = [simulate_fixed(FIG11, t_end=5.0, state0=moved, history=h, record_every=0)
            for h in (history, history.tolist())]
    assert runs[0].final_state == runs[1].final_state


def test_the_section_history_rows_are_the_docstring_formulas(orbit4):
    p, trace = FIG11, orbit4.trace
    state0, rows = section_history(p, trace.depth_of_cut(), trace.tau, trace.theta, trace.x,
                                   trace.dx, trace.dtheta, trace.kinks)
    phi0 = float(contact.stick_reaction(trace.depth_of_cut() - (p.W0 - p.lam), p))
    tau = np.concatenate([trace.tau, [trace.tau[-1], 0.0]])
    phi = np.concatenate([phi0 + trace.theta - p.omega0 * trace.tau,
                          [phi0 - p.omega0 * trace.tau[-1], phi0]])
    u = np.concatenate([trace.x, [0.0, 0.0]]) - p.v0 * tau
    u[-1] = 0.0
    expected = np.column_stack([
        tau, u, np.concatenate([trace.dx - p.v0, [-p.v0, -p.v0]]),
        monotone_angle(tau, phi, p.omega0),
        np.concatenate([np.maximum(trace.dtheta - p.omega0, -p.omega0), [-p.omega0] * 2]),
        np.concatenate([trace.kinks.astype(float), [0.0, 0.0]])])
    assert np.array_equal(rows, expected)
    assert state0 == (0.0, -p.v0, float(expected[-1, 3]), -p.omega0)


def _laid_out_per_corner(ax, **options):
    """The corner a layout per corner finds (what legend_in_empty_space did before)."""
    from drillsim.drawing.style import CORNERS, points_under

    best = None
    for corner in CORNERS:
        legend = ax.legend(loc=corner, **options)
        ax.figure.draw_without_rendering()
        covered = points_under(ax, legend.get_window_extent())
        if best is None or covered < best[0]:
            best = (covered, corner)
    return best[1]


@pytest.mark.parametrize("entries, size", [(2, (6.0, 4.0)), (11, (6.0, 3.0)), (9, (5.0, 2.4))])
def test_the_legend_goes_where_a_layout_per_corner_puts_it(entries, size):
    # two entries fit inside the axes at every corner (one layout for all), eleven at the
    # upper corners only, nine at none (a layout of their own, as before)
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure
    from matplotlib.legend import Legend

    from drillsim.drawing.style import legend_in_empty_space

    fig = Figure(figsize=size, layout="constrained")
    ax = fig.add_subplot()
    t = np.linspace(0.0, 1.0, 200)
    for k in range(entries):
        ax.plot(t, (1.0 - t) ** (k + 2) + 0.01 * k, label=f"curve {k}")   # dense upper left
    ax.set_xlabel("t")
    expected = _laid_out_per_corner(ax)
    legend_in_empty_space(ax)
    assert ax.get_legend()._loc == Legend.codes[expected]
