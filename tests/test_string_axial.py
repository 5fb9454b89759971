"""The string's axial line above the bit (docs/string.md, "The axial string").

What is checked: the paper's bit is the limit (to the last bit with no pipe mass; a rigid
line is the paper's model with ``psi / a``), the line's energy balance (order 4), the
invariants of a held bit (``X' = 0``, the modes moving on), a run split in two, the
linearised roots against a run's growth rate, and the input checks.
"""

import json

import numpy as np
import pytest

import drillsim
from _examples import load_example
from _kernel_linear import kernel_matrix
from drillsim import field
from drillsim.cli import main
from drillsim import string as S
from drillsim.events import Mode
from drillsim.kernel import layout as L
from drillsim.orbits.section import FullSection
from drillsim.string import linear

FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)
PAPER_LINE = S.Line("torsional", (S.Piece(1.0, 1.0, 0.0),), 1.0)
PAPER = S.craig_bampton(S.chain(PAPER_LINE, 1), 0)
#: a pipe of 2.15 times the BHA's mass (Well B's ratio), its stiffness 3.8 in the paper's
#: units (its wave travel time 0.75 of the torsional time scale, Well B's 0.505 s / 0.67 s)
DAMPING = S.StringDamping(internal=0.002, mud=0.05)


def _axial_line(damping=DAMPING, top=S.Top.free(), mass=2.15):
    return S.Line("axial", (S.Piece(1.0, 3.8, mass),), 1.0, top, damping, 1.0)


def _system(elements=16, modes=6, damping=DAMPING, torsional=PAPER):
    axial = S.craig_bampton(S.chain(_axial_line(damping), elements), modes)
    return S.StringSystem.of(torsional, axial=axial)


def _energy_residual(run, system):
    m = system.axial.modes
    q = np.vstack([run.u, run.axial_modal[:m]])
    v = np.vstack([run.du, run.axial_modal_rates[:m]])
    energy = system.axial.energy(q, v)
    return energy - energy[0] - (run.axial_work + run.axial_impulses - run.axial_dissipation)


def test_a_massless_line_is_the_papers_bit_to_the_last_bit():
    massless = S.craig_bampton(S.chain(_axial_line(S.StringDamping(), mass=0.0), 1), 0)
    system = S.StringSystem.of(PAPER, axial=massless)
    assert system.axial.kernel_values() == (1.0, 0.0, 1.0, 0.0, 0.0) + (0.0,) * 24
    with_line = drillsim.simulate(FIG11, 100.0, dt=DT, string=system)
    without = drillsim.simulate(FIG11, 100.0, dt=DT, string=PAPER)
    for name in ("u", "du", "phi", "dphi", "wob", "torque"):
        assert np.array_equal(getattr(with_line, name), getattr(without, name)), name
    assert with_line.events == without.events


def test_a_rigid_line_is_the_papers_model_with_its_mass():
    rigid = S.StringSystem.of(PAPER, axial=S.craig_bampton(S.chain(_axial_line(
        S.StringDamping()), 16), 0))
    a = rigid.axial.mass
    assert a == pytest.approx(3.15, rel=1e-12) and rigid.axial.stiffness == 0.0
    run = drillsim.simulate(FIG11, 100.0, dt=DT, string=rigid)
    paper = drillsim.simulate(FIG11.replace(psi=FIG11.psi / a), 100.0, dt=DT)
    assert run.events_of("axial_stick").size == paper.events_of("axial_stick").size > 10
    assert [e.kind for e in run.events] == [e.kind for e in paper.events]
    np.testing.assert_allclose([e.t for e in run.events], [e.t for e in paper.events], atol=1e-9)
    for name in ("u", "phi", "dphi"):
        assert np.abs(getattr(run, name) - getattr(paper, name)).max() < 1e-9, name


def test_the_lines_energy_balance_converges_at_order_4():
    system = _system()
    residuals = []
    for factor in (1, 2, 4):
        run = drillsim.simulate(FIG11, 100.0, dt=DT / factor, string=system)
        assert run.status == "finished"
        residuals.append(np.abs(_energy_residual(run, system)).max())
        scale = run.axial_dissipation[-1]
    assert residuals[-1] < 1e-6 * scale
    orders = np.log2(np.array(residuals[:-1]) / np.array(residuals[1:]))
    assert np.all(orders > 3.5), orders


def test_a_held_bit_stays_put_while_the_line_moves():
    system = _system()
    run = drillsim.simulate(FIG11, 100.0, dt=DT, string=system)
    held = (run.mode == int(Mode.AXIAL_STICK)) | (run.mode == int(Mode.TORSIONAL_STICK))
    assert held.sum() > 1000 and (run.mode == int(Mode.TORSIONAL_STICK)).any()
    assert np.all(run.du[held] == -FIG11.v0)                 # X' = 0, exactly
    assert np.abs(run.axial_modal_rates[:, held]).max() > 0.01
    # the contact is the held bit's: its weight on bit follows the line's load, not W0
    axial_stick = run.mode == int(Mode.AXIAL_STICK)
    lumped = drillsim.simulate(FIG11, 100.0, dt=DT, string=PAPER)
    assert np.ptp(run.wob[axial_stick]) > 0.1
    assert np.ptp(lumped.wob[lumped.mode == int(Mode.AXIAL_STICK)]) < 1e-12


def test_a_run_split_in_two_carries_the_lines_modes():
    system = _system(12, 4)
    split = round(40.0 / DT) * DT
    whole = drillsim.simulate(FIG11, 80.0, dt=DT, string=system)
    first = drillsim.simulate(FIG11, split, dt=DT, string=system)
    state = first.final_string_state
    assert len(state) == 8
    assert np.array_equal(state, np.concatenate([first.axial_modal[:4, -1],
                                                 first.axial_modal_rates[:4, -1]]))
    rest = drillsim.simulate(FIG11, 80.0 - split, dt=DT, string=system, string_state0=state,
                             state0=first.final_state, history=first.history_anchors())
    at = np.searchsorted(whole.t, split - 0.5 * DT)
    assert np.array_equal(rest.axial_modal[:, 0], whole.axial_modal[:, at])
    assert np.abs(rest.u - whole.u[at:]).max() < 1e-8
    assert np.abs(rest.axial_modal - whole.axial_modal[:, at:]).max() < 1e-8


def test_the_linear_root_with_the_line_is_a_runs_growth_rate():
    first = S.continuum_modes(S.uniform_line(1.5), 1).rad_per_s[0]
    damping = S.StringDamping.from_ratios(first, internal=1e-3)
    torsional = S.craig_bampton(S.chain(S.uniform_line(1.5, damping=damping), 8), 2)
    system = _system(12, 4, damping, torsional)
    params = drillsim.Params(n=6, psi=20.0, beta=0.276, lam=2.3, W0=9.0, omega0=7.0)
    root = linear.torsional_root(params, system)
    without = linear.torsional_root(params, S.StringSystem.of(torsional))
    assert without.real < 0.0 < root.real        # the line destabilises nominal drilling
    run = drillsim.simulate(params, 1500.0, dt=params.tau_n0 / 20.0, dphi0=1e-6 * 7.0,
                            string=system, record_every=5)
    assert linear.peak_growth_rate(run.t, run.dphi, 500.0) == pytest.approx(root.real,
                                                                            rel=0.02)


def test_the_axial_line_is_checked():
    with pytest.raises(ValueError, match="axial: the reduction is of the torsional line"):
        S.StringSystem.of(PAPER, axial=PAPER)
    spring = S.Top.drive(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="axial: its top must be free"):
        S.AxialString.of(S.craig_bampton(S.chain(_axial_line(top=spring), 4), 1))
    system = _system(8, 2)
    with pytest.raises(ValueError, match="string_state0 must be a sequence"):
        drillsim.simulate(FIG11, 1.0, dt=DT, string=system, string_state0=(0.0, 0.0))
    with pytest.raises(ValueError, match="resolves its axial line too"):
        FullSection(FIG11, string=system)


def test_a_rig_resolves_its_axial_line_on_request():
    text = field.bundled_rig_path("well-b-pdc-8.5in").read_text()
    rig = field.loads_rig(text + '\n[string]\nelements = 16\naxial = true\n', origin="w.toml")
    assert rig.string_model.axial is True
    system = S.StringSystem.of_rig(rig)
    ratio = S.axial_line(rig).inertia_ratio
    assert system.axial.mass == pytest.approx(1.0 + ratio, rel=1e-12)
    assert system.axial.modes == 12 and system.axial.stiffness == 0.0
    # its own N: the axial modes below 1.5 sqrt(n psi) (8 on Well B) within 1 %
    assert system.axial.reduction.chain.elements == 50 == S.auto_elements(S.axial_line(rig),
                                                                          0.01, 8)
    assert system.reduction.chain.elements == 16
    assert S.StringSystem.of_rig(rig, axial=False).axial is None
    fixed = field.loads_rig(text + '\n[string]\naxial = true\naxial_elements = 24\n',
                            origin="w.toml")
    assert S.StringSystem.of_rig(fixed).axial.reduction.chain.elements == 24
    with pytest.raises(field.RigFileError, match="axial = 1 must be true or false"):
        field.loads_rig(text + '\n[string]\naxial = 1\n', origin="w.toml")
    with pytest.raises(field.RigFileError, match="axial_elements = 2.5 must be a whole"):
        field.loads_rig(text + '\n[string]\naxial_elements = 2.5\n', origin="w.toml")


# -- the axial line under a string turned by a controlled top drive -----------------------
DRIVE = drillsim.TopDrive.pi(2.0, 100.0, 2.0, torque_limit=2.1)
#: slow enough that the bit sticks on the string with its axial line (at omega0 = 4 the
#: line's mass keeps it turning)
SLOWER = FIG11.replace(omega0=3.0)


def _torsional_pipe():
    first = S.continuum_modes(S.uniform_line(1.5), 1).rad_per_s[0]
    line = S.uniform_line(1.5, damping=S.StringDamping.from_ratios(first, internal=0.01,
                                                                   mud=0.003))
    return S.craig_bampton(S.chain(line, 16), 6)


def test_a_massless_line_under_a_top_drive_is_the_driven_strings_bit():
    massless = S.craig_bampton(S.chain(_axial_line(S.StringDamping(), mass=0.0), 1), 0)
    torsional = _torsional_pipe()
    runs = [drillsim.simulate(FIG11, 60.0, dt=DT, string=S.StringSystem.of(torsional, axial=a),
                              top_drive=DRIVE) for a in (massless, None)]
    assert runs[0].model == drillsim.Model.DRIVEN_STRING
    for name in ("u", "phi", "top_speed", "surface_torque", "modal"):
        assert np.array_equal(getattr(runs[0], name), getattr(runs[1], name)), name


def test_the_lines_energy_balance_under_a_top_drive():
    system = _system(12, 4, torsional=_torsional_pipe())
    residuals = []
    for factor in (2, 4):
        run = drillsim.simulate(SLOWER, 130.0, dt=DT / factor, dphi0=-0.9 * SLOWER.omega0,
                                string=system, top_drive=DRIVE)
        assert run.stats.counts["torsional_stick"] >= 3
        residuals.append(np.abs(_energy_residual(run, system)).max())
        # and the torsional string's balance with the motor's work, as without the line
        energy = run.string.energy(run)
        torsional = (energy - energy[0]) - (run.string_work + run.top_work
                                            - run.string_dissipation)
        assert np.abs(torsional).max() < 1e-5 * energy.max()
    assert residuals[1] < 1e-6 * run.axial_dissipation[-1]
    assert 8.0 < residuals[0] / residuals[1] < 32.0        # the scheme's order 4
    held = run.mode >= int(Mode.AXIAL_STICK)
    assert np.all(run.du[held] == -SLOWER.v0)
    state = run.final_string_state
    assert len(state) == 2 * 6 + 2 * 4
    assert np.array_equal(state[12:], np.concatenate([run.axial_modal[:4, -1],
                                                     run.axial_modal_rates[:4, -1]]))


def test_the_kernels_linear_line_is_the_reductions():
    system = _system(12, 4)
    p = L.parameter_vector(FIG11, drillsim.Model.STRING, string=system.kernel_values(),
                           axial=system.axial.kernel_values())
    start = L.AXIAL_STRING + L.AXIAL_INTEGRALS
    rows = ([0] + [start + j for j in range(4)] + [1]
            + [start + L.AXIAL_MODES + j for j in range(4)])
    M, K, D = system.axial.matrices()
    expected = np.block([[np.zeros((5, 5)), np.eye(5)],
                         [-np.linalg.solve(M, K), -np.linalg.solve(M, D)]])
    size = L.state_length(drillsim.Model.STRING, axial=True)
    np.testing.assert_allclose(kernel_matrix(p, rows, size), expected, rtol=1e-12, atol=1e-12)


def test_the_command_line_runs_and_names_a_rigs_axial_line(tmp_path, capsys):
    path = tmp_path / "well-b-axial.toml"
    path.write_text(field.bundled_rig_path("well-b-pdc-8.5in").read_text()
                    + "\n[string]\nelements = 6\naxial = true\naxial_elements = 12\n")
    args = ["simulate", "--rig", str(path), "--rpm", "60", "--wob", "50", "--duration", "3s",
            "--dt", "0.005"]
    assert main(args) == 0
    assert "on its [string]: 6 elements, 5 modes kept; its axial line 12 elements, " \
           "12 modes kept" in capsys.readouterr().out
    assert main(args + ["--json"]) == 0
    block = json.loads(capsys.readouterr().out)["string"]["axial"]
    assert block["elements"] == 12 and block["modes"] == 12 and block["top"] == "free"
    assert len(block["kernel_values"]) == 5 + 2 * L.AXIAL_MODES


def test_the_worked_cases_strings_and_axial_modes():
    case = load_example("string_axial_worked_case")
    rig = field.load_rig("well-b-pdc-8.5in")
    names, systems = zip(*case.strings(rig))
    assert systems[0] is None and systems[1].axial is None
    assert systems[2].axial.reduction.chain.elements == 50 and systems[2].axial.modes == 12
    lines = case.axial_modes(rig, systems[2])
    assert "moves 3.14780 times the BHA's mass" in lines[0]
    assert "sqrt(n psi) = 21.65" in lines[2]
