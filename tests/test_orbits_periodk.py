"""Period-k stick-slip orbits, branch switching, attractors from many starts (drillsim.orbits).

What is checked against what:

* the section map iterated k times: its laps add up, its fixed points are the orbits
  that long runs settle on (the named findings, ``tests/test_orbits_findings.py``), and
  the period-1 orbit seen as a fixed point of ``P^2`` has the squares of its multipliers;
* branch switching needs a period doubling and finds the orbit of twice the period;
* the family of starts and the classification of what they reach; the diagram keeps
  every attractor and draws the branches of every period.

Numbers in the comments are what drillsim measured (docs/orbits.md).
"""

import numpy as np
import pytest

from drillsim import Params
from drillsim.model import simulate_fixed
from drillsim.orbits import (Branch, attractors, bifurcation_diagram, continue_orbit,
                             double_period, periodic_orbit, starts)
from drillsim.orbits.attractors import FoundAttractor, kind
from drillsim.orbits.krylov import eigenvector_near
from drillsim.orbits.measure import Attractor
from drillsim.orbits.section import IteratedSection
from drillsim.orbits.shooting import make_section

FIG11 = Params.preset("fig11")


@pytest.fixture(scope="module")
def orbit38():
    """The period-2 orbit at omega0 = 3.8, by Newton from a long run."""
    params = FIG11.replace(omega0=3.8)
    run = simulate_fixed(params, t_end=1500.0, record_every=0)
    return periodic_orbit(params, guess=run, cycles=2)


def test_period_two_orbit_holds_its_two_laps(orbit38):
    # Measured: spacings 6.2868348 and 6.4060383, residual 3e-13, |mu_1| = 0.4768.
    assert orbit38.cycles == 2 and orbit38.options["cycles"] == 2
    assert orbit38.residual < 1e-9 and orbit38.stable
    assert orbit38.spacings.sum() == pytest.approx(orbit38.period, rel=1e-14)
    assert orbit38.sticks.sum() == pytest.approx(orbit38.stick, rel=1e-14)
    assert abs(orbit38.spacings[0] - orbit38.spacings[1]) > 0.1
    # the orbit record is one whole period: two stick exits, back to the start
    exits = [t for t, k in orbit38.orbit.events if k == "torsional_slip"]
    assert len(exits) == 2
    assert exits[0] - orbit38.orbit.t[0] == pytest.approx(orbit38.spacings[0], abs=1e-8)
    assert exits[1] - orbit38.orbit.t[0] == pytest.approx(orbit38.period, abs=1e-8)
    assert 0 < orbit38.orbit.t[-1] - exits[1] < 2e-6 * orbit38.period


def test_iterated_map_of_the_period_one_orbit_squares_its_multipliers():
    # omega0 = 4 is period-1: Newton on P^2 finds the same orbit twice over, with
    # multipliers the squares of P's (0.48541^2 = 0.23562).
    single = periodic_orbit(FIG11)
    double = periodic_orbit(FIG11, guess=single, cycles=2)
    assert double.spacings == pytest.approx([single.period] * 2, abs=1e-8)
    assert abs(double.leading_multiplier - single.leading_multiplier ** 2) < 1e-4


def test_iterated_section_laps_add_up(orbit38):
    section = make_section(orbit38.params, cycles=2)
    assert isinstance(section, IteratedSection)
    crossing = section.cross(orbit38.profile)
    assert len(crossing.laps) == 2
    assert crossing.period == pytest.approx(orbit38.period, abs=1e-8)
    assert crossing.stick_time == pytest.approx(sum(lap.stick_time for lap in crossing.laps))
    assert [lap.period for lap in crossing.laps] == pytest.approx(orbit38.spacings, abs=1e-8)


@pytest.mark.parametrize("kwargs, match", [
    (dict(cycles=0), "cycles"), (dict(cycles=17), "cycles"), (dict(cycles=1.5), "cycles"),
    (dict(cycles=2, model="reduced"), "reduced"),
])
def test_bad_cycles(kwargs, match):
    with pytest.raises(ValueError, match=match):
        periodic_orbit(FIG11, **kwargs)


def test_eigenvector_near_a_target():
    rng = np.random.default_rng(3)
    basis = np.linalg.qr(rng.standard_normal((30, 30)))[0]
    values = np.concatenate([[0.9, -1.02, 0.3], 1e-3 * rng.standard_normal(27)])
    matrix = basis @ np.diag(values) @ basis.T
    mu, vector = eigenvector_near(lambda v: matrix @ v, 30, -1.0)
    assert mu == pytest.approx(-1.02, abs=1e-8)
    assert abs(abs(vector @ basis[:, 1]) - 1.0) < 1e-8


def test_branch_switching_needs_a_period_doubling():
    branch = Branch(parameter="omega0", orbits=[], special=[])
    with pytest.raises(ValueError, match="no period doubling"):
        double_period(branch)
    with pytest.raises(ValueError, match="Branch"):
        double_period("branch")


def test_starts_family():
    family = starts(seeds=3)
    assert [s.name for s in family] == ["paper", "stopped", "seed1", "seed2", "seed3"]
    assert family[0].kick == 1e-3 and family[1].kick == -0.9
    assert all(-0.95 <= s.kick <= 1.0 for s in family[2:])
    assert [s.kick for s in starts(seeds=3)] == [s.kick for s in family]   # seeded
    with pytest.raises(ValueError, match="seeds"):
        starts(seeds=-1)


@pytest.mark.parametrize("regime, cycles, expected", [
    ("stick_slip", 1, "period-1"), ("stick_slip", 4, "period-4"), ("stick_slip", 0, "irregular"),
    ("stick_slip", None, "stick_slip"), ("oscillation", None, "oscillation"),
    ("equilibrium", None, "equilibrium"), ("bouncing", None, "bouncing"),
])
def test_kind(regime, cycles, expected):
    assert kind(Attractor(regime, 1.0, 0.0, 0.1, cycles, 6.0)) == expected


def test_same_attractor_needs_the_same_kind_and_extremes():
    a = FoundAttractor("period-2", Attractor("stick_slip", 8.04, 0.0, 0.1, 2, 6.35), ["x"], None)
    assert a.same(Attractor("stick_slip", 8.05, 0.0, 0.1, 2, 6.351), 3.8)
    assert not a.same(Attractor("stick_slip", 8.04, 0.0, 0.1, 1, 6.35), 3.8)
    assert not a.same(Attractor("stick_slip", 8.5, 0.0, 0.1, 2, 6.35), 3.8)


def test_atlas_restricted_to_some_starts():
    # omega0 = 1: the nearly stopped bit alone reaches the period-2 stick-slip
    atlas = attractors(FIG11, "omega0", [1.0, 1.1], seeds=0)
    assert atlas.names == ["up", "down", "paper", "stopped"]
    assert sorted(atlas.kinds(1.0)) == ["oscillation", "period-2"]
    without = atlas.restricted(["up", "down", "paper"])
    assert without.kinds(1.0) == ["oscillation"]
    assert atlas.counts()[0] == 2 and without.counts()[0] == 1


def test_diagram_keeps_every_attractor_and_the_period_two_branch():
    # Two values around omega0 = 1: the period-2 stick-slip from the nearly stopped bit
    # seeds a branch of period-2 orbits; the figure draws attractors and branches.
    from drillsim.figures.orbits import diagram_figure, diagram_summary

    diagram = bifurcation_diagram(FIG11, [1.0, 1.05], seeds=0, max_points=2, reduced=False,
                                  multipliers=2)
    assert sorted(diagram.atlas.kinds(1.0)) == ["oscillation", "period-2"]
    cycles = [b.orbits[0].cycles for b in diagram.branches]
    assert 2 in cycles
    data = diagram.as_dict()
    assert "period-2" in data["attractor_kind"]
    assert data["starts"] == ["up", "down", "paper", "stopped"]
    data.update(base="fig11", quick=True)
    fig = diagram_figure(data)
    assert any("period-2" in (t.get_text() or "") for t in fig.axes[0].get_legend().get_texts())
    assert "period-2" in diagram_summary(data)


@pytest.mark.slow
def test_doubled_branch_continues_away_from_the_doubling():
    # Figures 12-13's case: the window below 1.953 ends in a supercritical period
    # doubling; the doubled branch grows beyond it, stable, its spacings apart.
    base = Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=1.945)
    branch = continue_orbit(periodic_orbit(base), "omega0", step=0.002, bounds=(1.94, 1.96),
                            max_points=20)
    point = next(s for s in branch.special if s.kind == "period_doubling")
    doubled = double_period(branch, point)
    assert doubled.cycles == 2
    assert abs(doubled.params.omega0 - point.value) < 2 * point.resolution
    assert abs(doubled.spacings[0] - doubled.spacings[1]) > 1e-4
    # at the doubling the doubled orbit's multiplier is the square of -1
    assert abs(doubled.leading_multiplier - 1.0) < 1e-2


@pytest.mark.parametrize("max_cycles", [0, 9, 2.0])
def test_diagram_max_cycles_checked_before_work(max_cycles):
    with pytest.raises(ValueError, match="max_cycles"):
        bifurcation_diagram(FIG11, [1.0, 1.05], max_cycles=max_cycles)
