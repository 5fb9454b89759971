"""Every argument of the orbit tools is validated before any work (issue 24, item 6), and
the left-overs of item 9 (characteristic_function, the reduced model's law)."""

import math

import numpy as np
import pytest

from drillsim import Params, axial, simulate, torsional
from drillsim.orbits import attractor, continue_orbit, periodic_orbit, shooting, speed_extrema

FIG11 = Params.preset("fig11")


@pytest.fixture
def no_work(monkeypatch):
    """Any run of the orbit's shooting fails the test: the arguments must be refused first."""
    def refuse(*a, **k):
        raise AssertionError("work was done before the arguments were checked")

    monkeypatch.setattr(shooting, "correct", refuse)
    monkeypatch.setattr(shooting, "_guess_trace", refuse)


@pytest.mark.parametrize("kwargs, word", [
    (dict(max_iter=0), "max_iter = 0 is out of range"),
    (dict(max_iter=1.5), "max_iter must be an integer"),
    (dict(multipliers=-1), "multipliers = -1 is out of range"),
    (dict(multipliers=10 ** 6), "multipliers = 1000000 is out of range"),
    (dict(multipliers=2.0), "multipliers must be an integer"),
    (dict(law="bogus"), "law = 'bogus' is not valid"),
    (dict(cutoff="bogus"), "cutoff = 'bogus' is not valid"),
    (dict(model="reduced", law="bogus"), "law = 'bogus' is not valid"),
    (dict(law="numerical"), "options of the reduced model"),
    (dict(cutoff="formula"), "options of the reduced model"),
    (dict(law=np.array(["analytical"])), "law = array"),
])
def test_periodic_orbit_refuses_bad_arguments(no_work, kwargs, word):
    with pytest.raises(ValueError, match=word.replace("(", r"\(")):
        periodic_orbit(FIG11, **kwargs)


class _Orbit(shooting.PeriodicOrbit):
    """A stand-in orbit: continue_orbit must refuse its arguments before touching it."""

    def __init__(self):
        pass


@pytest.mark.parametrize("kwargs, word", [
    (dict(tol=math.nan), "tol must be finite"),
    (dict(tol=0.0), "tol = 0.0 is out of range"),
    (dict(bounds="ab"), "bounds must be a sequence"),
    (dict(bounds=(1, 2, 3)), "bounds must be a sequence"),
    (dict(bounds=(1, math.inf)), "bounds must be a sequence"),
    (dict(multipliers=-1), "multipliers = -1 is out of range"),
    (dict(max_points=2.5), "max_points must be an integer"),
    (dict(locate="yes"), "locate must be True or False"),
])
def test_continue_orbit_refuses_bad_arguments(kwargs, word):
    with pytest.raises(ValueError, match=word):
        continue_orbit(_Orbit(), "omega0", **kwargs)


def test_speed_extrema_refuses_a_window_after_the_run():
    run = simulate(FIG11, 5.0, record_every=1, dt=1e-2)
    with pytest.raises(ValueError, match="t_from = 100 is out of range; valid range: t_from < "
                                         "the run's end 5"):
        speed_extrema(run, t_from=100)
    with pytest.raises(ValueError, match="t_from must be finite"):
        speed_extrema(run, t_from=math.nan)
    high, low = speed_extrema(run, t_from=2.0)
    assert high >= low >= 0.0


def test_attractor_refuses_a_run_too_short_to_measure():
    tiny = simulate(FIG11, 1e-300, dt=1e-2)
    with pytest.raises(ValueError, match="too few to measure"):
        attractor(tiny)
    with pytest.raises(ValueError, match="result must be a drillsim SimulationResult"):
        attractor("run")
    with pytest.raises(ValueError, match="tolerance must be finite"):
        attractor(simulate(FIG11, 5.0, dt=1e-2), tolerance=math.nan)


def test_characteristic_function_refuses_what_is_not_a_number():
    for bad in (None, "1j", [1, [2, 3]], {"s": 1}):
        with pytest.raises(ValueError, match="s must be a complex number"):
            axial.characteristic_function(bad, 4.0)
    assert axial.characteristic_function(0, 4.0) == 0
    assert np.allclose(axial.characteristic_function([1j, 2.0], 4.0),
                       [-1 - np.expm1(-4j), 4 - np.expm1(-8.0)])


def test_the_reduced_model_refuses_a_law_that_is_an_array():
    with pytest.raises(ValueError, match="law = array"):
        torsional.simulate(FIG11, 5, law=np.array(["analytical"]))
