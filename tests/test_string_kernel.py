"""The bit at the bottom of a reduced string, integrated by the kernel (docs/string.md)."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import Model, field
from drillsim import string as S
from drillsim.events import Mode
from drillsim.kernel import layout as L
from drillsim.kernel.systems import string as string_system

from _kernel_linear import kernel_matrix

FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)
#: the paper's lumped string as a line: one massless spring C = 1 on the body I = 1
PAPER_LINE = S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0)


def _paper_string():
    return S.craig_bampton(S.chain(PAPER_LINE, 1), 0)


def _damped_line(ratio=1.5, internal=0.01):
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    return S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal))


def _stick_period(result, after=100.0):
    t = result.events.times_of("torsional_stick")
    return float(np.mean(np.diff(t[t > after])))


def test_the_kernel_and_the_string_package_agree_on_the_slots():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 8), 3))
    assert S.MAX_MODES == L.STRING_MODES
    assert len(system.kernel_values()) == len(L.STRING_SLOTS)
    assert len(L.StringParameters._fields) == L.NP_STRING
    assert L.state_length(Model.STRING) == L.NSTATE_STRING == 8 + 2 * L.STRING_MODES + 2
    # with its axial line, the line's block: three integrals and its modes
    assert L.state_length(Model.STRING, axial=True) == L.NSTATE_STRING + L.NSTATE_AXIAL
    assert L.NSTATE_AXIAL == L.AXIAL_INTEGRALS + 2 * L.AXIAL_MODES
    p = L.parameter_vector(FIG11, Model.STRING, string=system.kernel_values())
    assert type(p) is L.StringParameters
    assert p[L.P_S_W2 + 2] == system.squared_frequencies[2] and p[L.P_S_W2 + 3] == 0.0


def test_the_paper_string_reproduces_the_full_model_to_the_first_stick_bit_for_bit():
    # one massless element, no mode: a = k_b = 1, and the bit's equation is (2.11) in the
    # same order of operations.  The torsional stick is where the two differ: the full
    # model solves it in closed form (its end known at its entry), the string integrates
    # it (the modes would move) and locates its end as an event, to dt**5 in time
    full = drillsim.simulate(FIG11, 300.0, dt=DT)
    bit = drillsim.simulate(FIG11, 300.0, dt=DT, string=_paper_string())
    assert bit.model == Model.STRING and bit.status == full.status == "finished"
    assert bit.stats.counts == full.stats.counts
    first_stick = full.events.times_of("torsional_stick")[0]
    before = full.t <= first_stick
    assert 70.0 < first_stick < 300.0 and before.sum() > 20000
    for name in ("u", "du", "phi", "dphi", "g", "wob", "torque", "mode"):
        assert np.array_equal(getattr(bit, name)[before], getattr(full, name)[before]), name
        assert np.allclose(getattr(bit, name), getattr(full, name), rtol=0.0, atol=1e-9), name
    for kind in ("torsional_stick", "torsional_slip"):
        assert np.allclose(bit.events.times_of(kind), full.events.times_of(kind), rtol=0.0,
                           atol=1e-10)
    # the surface torque of the stiff top is T0 - phi, and no mode moves
    assert np.allclose(bit.surface_torque, FIG11.T0 - bit.phi, rtol=0.0, atol=1e-15)
    assert not bit.modal.any() and not bit.modal_rates.any()
    assert full.string is None and bit.string is not None


def _linear_part(system):
    """The kernel's vector field of the string on ``(phi, eta, phi', eta')`` with the
    contact at its nominal value (``n Delta = 0``, downward slip), as a matrix."""
    p = L.parameter_vector(FIG11, Model.STRING, string=system.kernel_values())
    m = system.modes
    rows = [2] + [8 + j for j in range(m)] + [3] + [8 + L.STRING_MODES + j for j in range(m)]
    return kernel_matrix(p, rows, L.NSTATE_STRING)


def test_the_kernels_linear_string_has_the_chains_modes():
    # Well B's torsional line with the steel's and the mud's damping: seven elements, so
    # that the six kept modes are the whole interior and the reduction is the chain itself
    rig = field.load_rig("well-b-pdc-8.5in")
    model = S.StringModel(elements=7, internal_damping=0.01, mud_damping=0.02)
    line = S.torsional_line(rig, damping=model.damping(rig))
    chain = S.chain(line, 7)
    system = S.StringSystem.of(S.craig_bampton(chain, 6))
    roots = np.linalg.eigvals(_linear_part(system))
    roots = roots[roots.imag > 0]
    roots = roots[np.argsort(np.abs(roots))]
    modes = S.chain_modes(chain)
    assert len(roots) == len(modes.omega) == 7
    assert np.allclose(np.abs(roots), modes.omega, rtol=1e-10, atol=0.0)
    assert np.allclose(-roots.real / np.abs(roots), modes.damping_ratio, rtol=1e-8, atol=0.0)
    # with fewer modes kept: the reduction's own frequencies (a Rayleigh-Ritz bound above
    # the chain's), in the paper's time
    for kept in (0, 2, 4):
        reduced = S.craig_bampton(S.chain(line.replace(damping=S.StringDamping()), 7), kept)
        roots = np.linalg.eigvals(_linear_part(S.StringSystem.of(reduced)))
        omega = np.sort(roots.imag[roots.imag > 0])
        assert np.allclose(omega, reduced.frequencies() * line.time_scale, rtol=1e-10)
        assert np.all(omega >= modes.omega[:kept + 1] * (1.0 - 1e-12))


def test_the_string_s_energy_balance_holds_over_a_stick_slip_run():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 16), 6))
    errors = []
    for dt in (2.0 * DT, DT):
        r = drillsim.simulate(FIG11, 300.0, dt=dt, string=system)
        assert r.stats.counts["torsional_stick"] >= 10
        energy = system.energy(np.vstack([r.phi, r.modal]), np.vstack([r.dphi, r.modal_rates]))
        balance = energy - energy[0] - (r.string_work - r.string_dissipation)
        errors.append(np.abs(balance).max() / energy.max())
    # the dissipation is a good part of the work: the balance is no tautology of W alone
    assert r.string_dissipation[-1] > 0.5 * energy.max()
    assert errors[1] < 1e-6
    assert 8.0 < errors[0] / errors[1] < 32.0         # the scheme's order 4


def test_a_stick_is_integrated_with_the_string_moving_and_ends_on_the_holding_torque():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 16), 4))
    r = drillsim.simulate(FIG11, 200.0, dt=DT, string=system)
    stuck = r.mode == int(Mode.TORSIONAL_STICK)
    assert stuck.sum() > 100
    assert np.all(r.dphi[stuck] == -FIG11.omega0)
    assert np.abs(np.diff(r.modal_rates[0][stuck])).max() > 1e-3   # the string keeps moving
    # stopped where the first stick ends: the torque that holds the bit is zero there
    # (to the event's location), and positive through the stick
    first = r.events.times_of("torsional_stick")[0]
    end = drillsim.simulate(FIG11, 200.0, dt=DT, string=system, stop_on="torsional_slip")
    assert end.status == "stopped" and end.t_final > first
    integrator = end._integrator
    y = tuple(integrator.fs[L.F_U:L.F_U + L.NSTATE_STRING])
    held = integrator.fs[L.F_ND]          # no axial line: the held bit's is n Delta
    margin = string_system.stick_margin(integrator.p, y, held, held)
    assert abs(margin) < 1e-10
    inside = end.mode == int(Mode.TORSIONAL_STICK)
    ys = [tuple(v) for v in np.vstack([end.u, end.du, end.phi, end.dphi, np.zeros((4, len(end.t))),
                                       end.modal, end.modal_rates,
                                       np.zeros((2, len(end.t)))]).T[inside]]
    margins = [string_system.stick_margin(integrator.p, y, held, held) for y in ys]
    assert len(margins) > 10 and min(margins) > 0.0


def test_pipe_inertia_lengthens_the_stick_slip_cycle_as_its_first_mode():
    lumped = _stick_period(drillsim.simulate(FIG11, 600.0, dt=DT, record_every=0))
    chain = S.chain(_damped_line(), 16)
    system = S.StringSystem.of(S.craig_bampton(chain, 4))
    string = _stick_period(drillsim.simulate(FIG11, 600.0, dt=DT, string=system,
                                             record_every=0))
    first = S.chain_modes(chain).omega[0]
    assert 1.20 < string / lumped < 1.25
    # each cycle is its first mode's period and a little more (the stick): 1.2 % more for
    # the lumped model (2 pi), 0.2 % for the string
    assert 1.0 < lumped / (2.0 * math.pi) < 1.015
    assert 1.0 < string / (2.0 * math.pi / first) < 1.015


@pytest.mark.slow
def test_the_stick_slip_period_converges_in_the_modes_and_the_elements():
    periods = {}
    line = _damped_line()
    for n in (8, 16, 32):
        chain = S.chain(line, n)
        for m in (1, 2, 4, 6):
            system = S.StringSystem.of(S.craig_bampton(chain, m))
            periods[n, m] = _stick_period(drillsim.simulate(FIG11, 1200.0, dt=DT, string=system,
                                                            record_every=0))
    values = np.array(list(periods.values()))
    assert values.max() / values.min() - 1.0 < 0.003


def test_the_string_runs_at_a_tolerance_within_its_step_limit():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 16), 6))
    assert system.step_limit() < 0.2        # the sixth mode's frequency, about 15
    r = drillsim.simulate(FIG11, 100.0, string=system, tol=1e-4)
    assert r.error_estimate is not None and r.error_estimate.value < 1e-4
    assert 4.0 * r.dt < system.step_limit()
    # refused by the smallest of the run's limits (here the delay's resolution), the
    # string's named with it (tests/test_string_maps.py has a string whose limit binds)
    with pytest.raises(ValueError, match=rf"the string allows dt <= {system.step_limit():.6g}"):
        drillsim.simulate(FIG11, 10.0, dt=1.01 * system.step_limit(), string=system)


def test_bad_strings_are_refused_before_any_work():
    line = _damped_line()
    with pytest.raises(ValueError, match="torsional"):
        S.StringSystem.of(S.craig_bampton(S.chain(line.replace(motion="axial"), 8), 2))
    with pytest.raises(ValueError, match="clamped"):
        S.StringSystem.of(S.craig_bampton(S.chain(line.replace(top=S.Top.drive(1.0, 1.0, 1.0)),
                                                  8), 2))
    with pytest.raises(ValueError, match="0 <= modes <= 6"):
        S.StringSystem.of(S.craig_bampton(S.chain(line, 16), 7))
    with pytest.raises(ValueError, match="string"):
        drillsim.simulate(FIG11, 10.0, string=S.chain(line, 4))
    # (a controlled top drive goes on the string: tests/test_string_top_drive.py)
    with pytest.raises(ValueError, match="rotation"):
        drillsim.simulate(FIG11, 10.0, string=_paper_string(), rotation=lambda t: 0 * t + 5.0)


def test_a_continued_string_run_is_the_run_in_one_go():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 8), 3))
    whole = drillsim.simulate(FIG11, 150.0, dt=DT, string=system)
    first = drillsim.simulate(FIG11, 80.0, dt=DT, string=system)
    rest = first.continue_to(150.0)
    assert rest.string is system
    # the grid restarts at the continuation (as for the full model): equal to rounding
    assert np.allclose(rest.modal[:, -1], whole.modal[:, -1], rtol=0.0, atol=1e-10)
    assert abs(rest.string_work[-1] - whole.string_work[-1]) < 1e-10
    assert np.allclose(rest.final_state, whole.final_state, rtol=0.0, atol=1e-10)
    assert rest.modal[0, 0] == first.modal[0, -1] != 0.0


def test_a_rigs_string_table_resolves_the_system():
    text = field.bundled_rig_path("well-b-pdc-8.5in").read_text()
    rig = field.loads_rig(text + "\n[string]\nelements = 16\ninternal_damping = 0.01\n",
                          origin="well.toml")
    system = S.StringSystem.of_rig(rig)
    assert system.modes == 6 and system.reduction.chain.elements == 16
    line = S.torsional_line(rig)
    continuum = S.continuum_modes(line, 3).omega
    assert np.allclose(system.frequencies()[:3], continuum, rtol=0.01)
    assert system.internal > 0.0 and system.mud == 0.0
    assert S.StringSystem.of_rig(rig, modes=2).modes == 2
    with pytest.raises(ValueError, match=r"\[string\]"):
        S.StringSystem.of_rig(field.load_rig("well-b-pdc-8.5in"))
    with pytest.raises(ValueError, match="0 <= modes <= 6"):
        S.StringSystem.of_rig(rig, modes=7)


def test_a_string_result_exports_its_surface_torque():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 8), 2))
    r = drillsim.simulate(FIG11, 20.0, dt=DT, string=system)
    data = r.to_xarray()
    assert np.array_equal(data["surface_torque"].values, r.surface_torque)
    assert "string" in data["mode"].attrs["comment"]
    summary = r.summary()
    assert summary["min_surface_torque"] <= r.surface_torque.min() + 1e-12
    assert summary["max_surface_torque"] >= r.surface_torque.max() - 1e-12


def test_a_users_threshold_observes_a_string_run_without_changing_it():
    system = S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(), 8), 3))
    plain = drillsim.simulate(FIG11, 300.0, dt=DT, string=system)
    watched = drillsim.simulate(FIG11, 300.0, dt=DT, string=system, record_events=[
        drillsim.Threshold("bit_speed", 0.5, "falling", name="nearly stopped")])
    assert len(watched.events_of("nearly stopped")) >= 3
    assert np.array_equal(watched.phi, plain.phi)
    assert np.array_equal(watched.modal, plain.modal)
