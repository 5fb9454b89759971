"""The orbit tools on the resolved string (docs/orbits.md, "On the resolved string").

A run on a string starts from any string state (``simulate(..., string_state0=)``, the
result's ``final_string_state``), and the section map on the torsional stick exit holds the
kept modes' coordinates and rates as unknowns beside the bottom-hole profile.
"""

import numpy as np
import pytest

import drillsim
from drillsim import string as S

FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)


def _damped_system(elements=16, modes=4, ratio=1.5, internal=0.01):
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    line = S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal))
    return S.StringSystem.of(S.craig_bampton(S.chain(line, elements), modes))


# -- a run from any string state -------------------------------------------------------------
def test_a_run_split_in_two_is_the_run_in_one_go():
    system = _damped_system()
    split = round(205.0 / DT) * DT      # on the grid, the bit turning (in stick-slip since 184)
    whole = drillsim.simulate(FIG11, 400.0, dt=DT, string=system)
    first = drillsim.simulate(FIG11, split, dt=DT, string=system)
    state = first.final_string_state
    m = system.modes
    assert len(state) == 2 * m
    assert np.array_equal(state, np.concatenate([first.modal[:m, -1], first.modal_rates[:m, -1]]))
    assert max(map(abs, state)) > 0.01                    # the modes are not at rest there
    restart = dict(dt=DT, string=system, state0=first.final_state,
                   history=first.history_anchors())
    rest = drillsim.simulate(FIG11, 400.0 - split, string_state0=state, **restart)
    at = np.searchsorted(whole.t, split - 0.5 * DT)
    assert whole.t.size - at == rest.t.size
    assert np.array_equal(rest.modal[:, 0], whole.modal[:, at])
    # the first steps agree to round-off; then to the level of the full model's own restart
    # from its anchors (6e-10 to 2.5e-9, docs/orbits.md "What a fresh run must be told"):
    # the fresh grid t = split + k dt rounds otherwise than the run's k dt, and the located
    # events (28 torsional sticks here) carry that difference on
    for name in ("u", "phi", "dphi"):
        difference = np.abs(getattr(rest, name) - getattr(whole, name)[at:])
        assert difference[:10].max() < 1e-12, name
        assert difference.max() < 1e-8, name
    assert np.abs(rest.modal - whole.modal[:, at:]).max() < 1e-8
    assert rest.events_of("torsional_stick").size + first.events_of("torsional_stick").size \
        == whole.events_of("torsional_stick").size
    # the same restart with the modes at rest is another trajectory
    at_rest = drillsim.simulate(FIG11, 400.0 - split, **restart)
    assert np.abs(at_rest.dphi - whole.dphi[at:]).max() > 0.1


def test_the_string_state_is_validated():
    system = _damped_system(8, 2)
    with pytest.raises(ValueError, match=r"string_state0 must be a sequence \(eta1, eta2, "
                                         r"deta1, deta2\) of 4 finite"):
        drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="string_state0 must be"):
        drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0.0, 0.0, np.nan, 0))
    with pytest.raises(ValueError, match="string_state0 needs string="):
        drillsim.simulate(FIG11, 1.0, dt=DT, string_state0=(0.0, 0.0))
    assert drillsim.simulate(FIG11, 1.0, dt=DT).final_string_state is None


def test_a_string_state_moves_the_modes_from_the_start():
    system = _damped_system(8, 2)
    kicked = drillsim.simulate(FIG11, 1.0, dt=DT, string=system,
                               string_state0=(0.1, 0.0, 0.0, -0.2))
    assert kicked.modal[:2, 0].tolist() == [0.1, 0.0]
    assert kicked.modal_rates[:2, 0].tolist() == [0.0, -0.2]
    rest = drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0, 0, 0, 0))
    assert np.array_equal(rest.dphi, drillsim.simulate(FIG11, 1.0, dt=DT, string=system).dphi)
