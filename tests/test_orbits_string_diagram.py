"""The bifurcation diagram and the equilibrium's roots on the resolved string (docs/orbits.md).

On the paper's string (one massless element, no mode) every part of the diagram is the
lumped model's; on a damped pipe the diagram's branches are the string's orbits and its
roots the bit on the reduced string's.
"""

import numpy as np
import pytest

import drillsim
from drillsim import string as S
from drillsim.orbits import bifurcation_diagram, equilibrium
from drillsim.string import linear

FIG11 = drillsim.Params.preset("fig11")
PAPER = S.craig_bampton(S.chain(S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0), 1), 0)


def _pipe(elements=8, modes=2, internal=0.01):
    first = S.continuum_modes(S.uniform_line(1.5), 1).rad_per_s[0]
    line = S.uniform_line(1.5, damping=S.StringDamping.from_ratios(first, internal=internal))
    return S.StringSystem.of(S.craig_bampton(S.chain(line, elements), modes))


@pytest.mark.parametrize("omega0", [1.0, 4.0, 8.0])
def test_the_paper_strings_roots_are_the_lumped_ones(omega0):
    params = FIG11.replace(omega0=omega0)
    system = S.StringSystem.of(PAPER)
    np.testing.assert_allclose(linear.characteristic_roots(params, system, 8),
                               equilibrium.characteristic_roots(params, 8), atol=1e-10)
    ours, lumped = (equilibrium.stability(params, 4, string=s) for s in (system, None))
    assert ours.verdict == lumped.verdict
    assert abs(ours.axial - lumped.axial) < 1e-10 and abs(ours.torsional - lumped.torsional) < 1e-10


def test_the_strings_roots_solve_its_characteristic_equation():
    system = _pipe(16, 6)
    roots = linear.characteristic_roots(FIG11, system, 8)
    assert roots.size == 8 and np.all(np.diff(roots.real) <= 1e-12)
    for s in roots:          # zero against its size a hundredth of the root away
        nearby = abs(linear.characteristic_function(s * 1.01, FIG11, system))
        assert abs(linear.characteristic_function(s, FIG11, system)) < 1e-8 * nearby
    torsional = linear.torsional_root(FIG11, system)
    assert np.min(np.abs(roots - torsional)) < 1e-10     # the first torsional mode is found
    verdict = equilibrium.stability(FIG11, 8, string=system)
    assert verdict.torsional == torsional and verdict.axial == roots[0]   # Fig. 11: axial


def test_the_diagram_on_the_paper_string_is_the_lumped_diagram():
    values = [1.0, 1.05]
    options = dict(seeds=0, max_points=2, reduced=False, multipliers=2)
    ours = bifurcation_diagram(FIG11, values, string=PAPER, **options)
    lumped = bifurcation_diagram(FIG11, values, **options)
    for value in values:
        assert ours.atlas.kinds(value) == lumped.atlas.kinds(value)
    assert [b.orbits[0].cycles for b in ours.branches] == \
        [b.orbits[0].cycles for b in lumped.branches]
    for a, b in zip(ours.branches, lumped.branches):
        assert np.allclose([o.period for o in a.orbits], [o.period for o in b.orbits],
                           rtol=1e-9)
    np.testing.assert_allclose(ours.torsional_real, lumped.torsional_real, atol=1e-10)
    np.testing.assert_allclose(ours.axial_real, lumped.axial_real, atol=1e-10)


def test_the_diagram_on_a_damped_pipe_follows_the_strings_orbits():
    system = _pipe()
    diagram = bifurcation_diagram(FIG11, [5.0, 5.1], string=system, seeds=0, max_points=2,
                                  reduced=False, multipliers=2)
    assert diagram.branches, "no branch found on the string"
    orbit = diagram.branches[0].orbits[0]
    assert orbit.orbit.string is system and orbit.options["string"] is system
    expected = [linear.torsional_root(FIG11.replace(omega0=w), system).real for w in (5.0, 5.1)]
    np.testing.assert_allclose(diagram.torsional_real, expected, rtol=1e-12)


def test_the_diagram_on_a_string_is_checked():
    with pytest.raises(ValueError, match="reduced: the reduced model"):
        bifurcation_diagram(FIG11, [1.0, 1.05], string=PAPER)
    axial = S.craig_bampton(S.chain(S.Line("axial", (S.Piece(1.0, 3.8, 2.15),), 1.0,
                                           S.Top.free(), S.StringDamping(), 1.0), 8), 2)
    with pytest.raises(ValueError, match="resolves its axial line"):
        bifurcation_diagram(FIG11, [1.0, 1.05], reduced=False,
                            string=S.StringSystem.of(PAPER, axial=axial))
