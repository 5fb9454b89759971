"""A controlled top drive at the top of the resolved string (docs/string.md, "A top drive on
the string")."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import Model, TopDrive
from drillsim import string as S
from drillsim.control import at_rest, linear_string_polynomial, ramp
from drillsim.events import Mode
from drillsim.kernel import layout as L
from drillsim.kernel.systems import driven_string

from _kernel_linear import kernel_matrix

FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)
#: the paper's lumped string as a line: one massless spring C = 1 on the body I = 1
PAPER_LINE = S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0)
LIMITED = TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4)
#: a stiff speed loop with a torque limit, under which the resolved string still sticks
STIFF_LIMITED = TopDrive.pi(2.0, 100.0, 2.0, torque_limit=2.1)


def _paper_string():
    return S.StringSystem.of(S.craig_bampton(S.chain(PAPER_LINE, 1), 0))


def _damped_line(ratio=1.5, internal=0.01, mud=0.003):
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    return S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal,
                                                                     mud=mud))


def _string(elements=16, modes=6, **damping):
    return S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(**damping), elements), modes))


def _linear_part(driven):
    """The kernel's vector field of the driven string on ``(chi, phi, eta, chi', phi', eta',
    z)`` with the contact at its nominal value (``n Delta = 0``, downward slip), as a
    matrix: the columns are the responses to unit states (the field is linear there)."""
    p = L.parameter_vector(FIG11, Model.DRIVEN_STRING, top_drive=(
        driven.inertia, driven.kp, driven.ki, driven.kt, math.inf, 0.0),
        string=driven.kernel_values())
    m = driven.modes
    top = driven_string.TOP
    rows = ([top, 2] + [8 + j for j in range(m)] + [top + 1, 3]
            + [8 + L.STRING_MODES + j for j in range(m)] + [top + 2])
    return kernel_matrix(p, rows, L.NSTATE_DRIVEN_STRING)


def _sorted(roots):
    return roots[np.lexsort((roots.imag, np.round(roots.real, 9)))]


# -- the lumped case -------------------------------------------------------------------------
def test_a_string_without_pipe_inertia_is_the_lumped_top_drive_to_round_off():
    # one massless element, no mode: m = d_0 = 0, a = k_b = s = 1 and the equations are the
    # lumped top drive's; the arithmetic is arranged differently (the top's row through the
    # reduced stiffness, T_m - T0 + (phi - chi) for T_m - (T0 + chi - phi); 1/j precomputed
    # in the inverse of the boundary's Schur complement), so the runs agree to round-off
    # grown over the run, with the same events
    string = drillsim.simulate(FIG11, 60.0, dt=DT / 4, dphi0=-0.9 * FIG11.omega0,
                               string=_paper_string(), top_drive=LIMITED)
    lumped = drillsim.simulate(FIG11, 60.0, dt=DT / 4, dphi0=-0.9 * FIG11.omega0,
                               top_drive=LIMITED)
    assert string.model == Model.DRIVEN_STRING and lumped.model == Model.TOP_DRIVE
    assert string.stats.counts == lumped.stats.counts
    assert string.stats.counts["torsional_stick"] >= 3 and lumped.motor_torque.max() == 2.4
    for name in ("phi", "dphi", "u", "du", "top_speed", "motor_torque", "surface_torque",
                 "controller_integral"):
        a, b = getattr(string, name), getattr(lumped, name)
        assert np.abs(a - b).max() < 1e-10, name
        assert not np.array_equal(a, b) or name in ("u", "du"), name    # not the same code
    events = np.array([e[0] for e in string.events])
    assert np.allclose(events, [e[0] for e in lumped.events], rtol=0.0, atol=1e-10)
    assert np.allclose(string.final_top_state, lumped.final_top_state, rtol=0.0, atol=1e-10)
    assert abs(string.summary()["mean_motor_power"]
               - lumped.summary()["mean_motor_power"]) < 1e-10
    assert not string.modal.any()


@pytest.mark.parametrize("top", [TopDrive.soft_torque(5.0), TopDrive.pi(2.0, 10.0, 1.0, kt=0.3),
                                 TopDrive.torque_feedback(3.0, 40.0, ki=2.0)])
def test_the_lumped_linear_string_has_the_roots_of_control_linear(top):
    # the characteristic polynomials compared (the soft-torque tuning's two pairs of roots
    # coincide: the roots themselves are ill-conditioned there)
    driven = S.DrivenString.of(_paper_string(), top)
    A = _linear_part(driven)
    expected = linear_string_polynomial(top, 0.0)
    expected = expected / expected[0]
    if top.kt == 0.0:
        # the polynomial is divided by s there: the kernel's fifth root is that zero (the
        # string's angle, which a speed controller leaves free)
        expected = np.polymul(expected, [1.0, 0.0])
    assert A.shape == (5, 5)
    assert np.allclose(np.poly(A), expected, rtol=1e-10, atol=1e-12)
    assert np.allclose(np.poly(driven.state_matrix()), expected, rtol=1e-10, atol=1e-12)


# -- the resolved string ---------------------------------------------------------------------
def _chain_state_matrix(line, elements, top):
    """The chain of ``line`` with the top drive at its top node, linearised (contact left
    out), directly from the chain's matrices in the paper's units: an inertia ``J`` on the
    top node, the motor ``kp e + ki z`` on it, ``e = -chi' - kt (T_s - T0)`` with the top
    element's torque ``T_s - T0 = k_1 (u_1 - u_0) + t_v k_1 (u_1' - u_0')`` (reversed)."""
    body, stiffness = line.body, 1.0 / line.flexibility
    time = math.sqrt(body / stiffness)
    full = S.chain(line.replace(top=S.Top(inertia=top.inertia * body, stiffness=0.0)), elements)
    M, K = full.mass / body, full.stiffness / stiffness
    D = full.damping / math.sqrt(body * stiffness)
    n = len(M)
    k1, t_v = K[0, 0], line.damping.internal / time
    twist = np.zeros(n)
    twist[0], twist[1] = -k1, k1                   # -(T_s - T0) = twist . (u + t_v u')
    error_x, error_v = top.kt * twist, top.kt * t_v * twist
    error_v[0] -= 1.0
    A = np.zeros((2 * n + 1, 2 * n + 1))
    Mi = np.linalg.inv(M)
    force_x, force_v = -K.copy(), -D.copy()
    force_x[0] += top.kp * error_x
    force_v[0] += top.kp * error_v
    A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = Mi @ force_x
    A[n:2 * n, n:2 * n] = Mi @ force_v
    A[n:2 * n, 2 * n] = Mi[:, 0] * top.ki
    A[2 * n, :n], A[2 * n, n:2 * n] = error_x, error_v
    return A


@pytest.mark.parametrize("top", [TopDrive.soft_torque(5.0), TopDrive.pi(2.0, 30.0, 3.0, kt=0.5)])
def test_the_driven_strings_roots_are_the_chains_with_the_top_inertia(top):
    # seven elements: the six kept modes are the whole interior, so the reduction is the
    # chain itself and the roots must be the chain's with the top drive on its top node
    line = _damped_line()
    chain = S.chain(line, 7)
    driven = S.DrivenString.of(S.StringSystem.of(S.craig_bampton(chain, 6)), top)
    direct = np.linalg.eigvals(_chain_state_matrix(line, 7, top))
    kernel = np.linalg.eigvals(_linear_part(driven))
    assert len(kernel) == len(direct) == 2 * 8 + 1
    scale = np.abs(direct).max()
    assert np.allclose(_sorted(kernel), _sorted(direct), rtol=1e-8, atol=1e-10 * scale)
    # every root of the controlled string decays (the contact left out) but one zero: a
    # turn of the whole string, bit free, which neither the speed nor the twist sees
    assert np.sum(np.abs(direct) < 1e-9) == 1
    assert np.all(direct.real[np.abs(direct) >= 1e-9] < 0.0)
    # with fewer modes kept: the reduction's own roots, the kernel's and the Python's agree
    reduced = S.DrivenString.of(S.StringSystem.of(S.craig_bampton(chain, 2)), top)
    assert np.allclose(_sorted(np.linalg.eigvals(_linear_part(reduced))),
                       _sorted(reduced.eigenvalues()), rtol=1e-9, atol=1e-10)


def test_the_energy_balance_holds_with_the_motors_work_and_the_dissipation():
    system = _string(16, 6)
    errors = []
    for dt in (DT / 2, DT / 4):
        r = drillsim.simulate(FIG11, 130.0, dt=dt, dphi0=-0.9 * FIG11.omega0, string=system,
                              top_drive=STIFF_LIMITED)
        assert r.model == Model.DRIVEN_STRING
        assert r.stats.counts["torsional_stick"] >= 3 and r.motor_torque.max() == 2.1
        driven = r.string
        energy = driven.energy(r)
        balance = (energy - energy[0]) - (r.string_work + r.top_work - r.string_dissipation)
        errors.append(np.abs(balance).max() / energy.max())
    # each term is a good part of the energy: no tautology of one alone
    assert r.string_dissipation[-1] > 0.2 * energy.max()
    assert np.abs(r.top_work).max() > 0.2 * energy.max()
    assert np.abs(r.string_work).max() > 0.2 * energy.max()
    assert errors[1] < 1e-6
    assert 8.0 < errors[0] / errors[1] < 32.0          # the scheme's order 4
    # the top angle read back from the surface torque is the integrator's
    assert abs(driven.top_angle(r)[-1] - r.final_top_state[0]) < 1e-9


def test_a_stick_is_integrated_with_the_top_and_the_string_moving():
    system = _string(16, 4)
    r = drillsim.simulate(FIG11, 130.0, dt=DT, string=system, top_drive=STIFF_LIMITED,
                          dphi0=-0.9 * FIG11.omega0)
    stuck = r.mode == int(Mode.TORSIONAL_STICK)
    assert stuck.sum() > 100
    assert np.all(r.dphi[stuck] == -FIG11.omega0)
    assert np.abs(np.diff(r.top_speed[stuck])).max() > 1e-3
    assert np.abs(np.diff(r.modal_rates[0][stuck])).max() > 1e-4
    end = drillsim.simulate(FIG11, 130.0, dt=DT, string=system, top_drive=STIFF_LIMITED,
                            dphi0=-0.9 * FIG11.omega0, stop_on="torsional_slip")
    integrator = end._integrator
    y = tuple(integrator.fs[L.F_U:L.F_U + L.NSTATE_DRIVEN_STRING])
    margin = driven_string.stick_margin(integrator.p, integrator.tab, integrator.t, y,
                                        integrator.fs[L.F_ND], integrator.fs[L.F_ND])
    assert end.status == "stopped" and abs(margin) < 1e-10


def test_a_stiff_controller_sets_the_step_and_the_tolerance_keeps_below_it():
    system = _string(16, 2)
    stiff = TopDrive.pi(0.5, 400.0, 50.0)
    driven = S.DrivenString.of(system, stiff)
    # the controller's root near -kp / (j + m) is the fastest, far beyond the string's modes
    assert driven.step_limit() < 0.5 * system.step_limit()
    assert driven.step_limit() < 2.7 * (0.5 + driven.top_mass) / 400.0
    with pytest.raises(ValueError, match="stability limit"):
        drillsim.simulate(FIG11, 5.0, dt=1.05 * driven.step_limit(), string=system,
                          top_drive=stiff)
    r = drillsim.simulate(FIG11, 40.0, string=system, top_drive=stiff, tol=1e-4)
    assert r.status == "finished" and 4.0 * r.dt <= driven.step_limit() * (1 + 1e-12)
    assert np.isfinite(r.top_speed).all()


def test_a_continued_run_carries_the_top_drive_and_the_string():
    system = _string(8, 3)
    top = TopDrive.soft_torque(5.0)
    whole = drillsim.simulate(FIG11, 120.0, dt=DT, string=system, top_drive=top)
    first = drillsim.simulate(FIG11, 60.0, dt=DT, string=system, top_drive=top)
    rest = first.continue_to(120.0)
    assert rest.model == Model.DRIVEN_STRING and rest.string is first.string
    assert np.allclose(rest.final_top_state, whole.final_top_state, rtol=0.0, atol=1e-9)
    assert np.allclose(rest.final_state, whole.final_state, rtol=0.0, atol=1e-9)
    assert rest.top_speed[0] == first.top_speed[-1]


def test_a_start_from_rest_on_a_ramp_reaches_the_set_point_on_the_string():
    top = TopDrive.soft_torque(5.0, omega_ref=ramp(FIG11.omega0, 20.0))
    state0, top_state0 = at_rest(FIG11, top)
    r = drillsim.simulate(FIG11, 40.0, dt=DT, string=_string(8, 3), top_drive=top,
                          state0=state0, top_state0=top_state0)
    assert r.status == "finished"
    assert abs(r.motor_torque[0]) < 1e-12 and abs(r.top_speed[0]) < 1e-12
    assert r.top_speed[len(r.t) // 4] < 0.7 * FIG11.omega0 < r.top_speed.max()


def test_a_driven_string_result_exports_and_summarises_its_top_drive():
    r = drillsim.simulate(FIG11, 20.0, dt=DT, string=_string(8, 2),
                          top_drive=TopDrive.soft_torque(5.0))
    data = r.to_xarray()
    for name in ("top_speed", "motor_torque", "surface_torque", "controller_integral"):
        assert np.array_equal(data[name].values, getattr(r, name)), name
    summary = r.summary()
    assert summary["mean_motor_power"] > 0.0
    assert summary["min_surface_torque"] <= r.surface_torque.min() + 1e-12


def test_bad_combinations_are_refused_before_any_work():
    system = _string(8, 2)
    with pytest.raises(ValueError, match="top_state0"):
        drillsim.simulate(FIG11, 10.0, string=system, top_state0=(0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="DrivenString"):
        drillsim.simulate(FIG11, 10.0, string=S.DrivenString.of(system, LIMITED),
                          top_drive=LIMITED)
    with pytest.raises(ValueError, match="rotation"):
        drillsim.simulate(FIG11, 10.0, string=system, top_drive=LIMITED,
                          rotation=lambda t: 0 * t + 5.0)
    with pytest.raises(ValueError, match="controlled top drive"):
        S.DrivenString.of(system, TopDrive.stiff())
    with pytest.raises(ValueError, match="top_drive"):
        drillsim.simulate(FIG11, 10.0, string=system, top_drive="pi")
    # a stiff drive on the string is the string's own clamped top
    stiff = drillsim.simulate(FIG11, 5.0, dt=DT, string=system, top_drive=TopDrive.stiff())
    assert stiff.model == Model.STRING and stiff.final_top_state is None


# -- the entry points ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def resolved_rig():
    text = drillsim.field.bundled_rig_path("well-b-pdc-8.5in").read_text()
    return drillsim.field.loads_rig(text + "\n[string]\nelements = 8\ninternal_damping = 0.01\n",
                                    origin="well.toml")


def test_a_rig_runs_its_top_drive_at_the_top_of_its_string(resolved_rig):
    rig = resolved_rig
    run = drillsim.field.simulate(rig, "10 s", rpm=60, wob=50, top_drive=rig.top_drive)
    assert run.model == Model.DRIVEN_STRING and run.status == "finished"
    p = rig.params(rpm=60, wob_kn=50)
    direct = drillsim.simulate(p, run.t_final, dt=run.dt, string=S.StringSystem.of_rig(rig),
                               top_drive=rig.top_drive.model(rig))
    assert np.array_equal(run.top_speed, direct.top_speed)
    assert run.to_physical().summary is not None
    lumped = drillsim.field.simulate(rig, "10 s", rpm=60, wob=50, top_drive=rig.top_drive,
                                     string=None)
    assert lumped.model == Model.TOP_DRIVE
    assert drillsim.field.simulate(rig, "10 s", rpm=60, wob=50).model == Model.STRING


def test_the_profile_along_a_driven_string_ends_on_the_runs_columns(resolved_rig):
    from drillsim.string.profile import string_profile

    rig = resolved_rig
    run = drillsim.field.simulate(rig, "10 s", rpm=60, wob=50, top_drive=rig.top_drive)
    times = [run.t[len(run.t) // 3], run.t[-1]]
    profile = string_profile(run, times)
    index = [len(run.t) // 3, len(run.t) - 1]
    assert np.allclose(profile.speed[:, 0], run.top_speed[index], rtol=0.0, atol=1e-12)
    assert np.allclose(profile.speed[:, -1], FIG11.omega0 * 0 + run.params.omega0
                       + run.dphi[index], rtol=0.0, atol=1e-12)
    assert np.allclose(profile.torque[:, 0], run.surface_torque[index], rtol=0.0, atol=1e-12)
    assert np.ptp(profile.speed[-1]) > 1e-3          # the string does not turn as one


def test_start_ups_run_on_the_string_with_the_rigs_drive(resolved_rig):
    pytest.importorskip("xarray")
    from drillsim.advise.startup import RAMP, startup_runs

    rig = resolved_rig
    runs = startup_runs(rig, [(60.0, 50.0)], drives={"rig": rig.top_drive}, ramps_s=(5.0,),
                        revolutions=12.0)
    lumped = startup_runs(rig, [(60.0, 50.0)], drives={"rig": rig.top_drive}, ramps_s=(5.0,),
                          revolutions=12.0, string=False)
    assert list(runs["way"].values) == list(lumped["way"].values)
    assert RAMP in list(runs["way"].values)
    status = runs["status"].values.ravel()
    assert all(s in ("finished", "bounced") for s in status), status
    assert not np.allclose(runs["severity"].values, lumped["severity"].values)
    assert np.all(np.isfinite(runs["surface_torque_swing_kn_m"].values))


def test_a_driven_string_run_plots_in_field_units_and_along_the_string(resolved_rig):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from drillsim.string.plot import plot_string

    rig = resolved_rig
    run = drillsim.field.simulate(rig, "10 s", rpm=60, wob=50, top_drive=rig.top_drive)
    for figure in (run.plot(), run.plot(field=True), plot_string(run)):
        assert figure.axes and all(ax.has_data() for ax in figure.axes[:1])
        plt.close(figure)
