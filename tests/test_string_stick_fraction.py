"""The stick fraction's convergence in N on Well B (docs/string.md, "The N for 1 % on the
rig"), measured as the worked case measures it: over windows after the transient."""

import pytest

from drillsim import field, string

from _examples import load_example


@pytest.fixture(scope="module")
def case():
    return load_example("string_worked_case")


@pytest.fixture(scope="module")
def well_b():
    return field.load_rig("well-b-pdc-8.5in")


def _fraction(case, rig, elements):
    model = string.StringModel(elements=elements, mass=case.STRING.mass,
                               internal_damping=case.STRING.internal_damping,
                               mud_damping=case.STRING.mud_damping)
    system = string.StringSystem.of_rig(rig.replace(string_model=model))
    params = rig.params(rpm=case.POINT[0], wob_kn=case.POINT[1])
    *_, fraction, error = case.stick_slip(params, system, case.WINDOWS)
    return fraction, error


def test_the_stick_fraction_is_within_one_percent_from_48_elements_and_not_at_32(case, well_b):
    reference, ref_error = _fraction(case, well_b, 128)
    at_48, error_48 = _fraction(case, well_b, 48)
    at_32, _ = _fraction(case, well_b, 32)
    # the windows resolve 1 %: the standard errors are well below it
    assert ref_error < 0.004 * reference and error_48 < 0.004 * at_48
    assert abs(at_48 / reference - 1) < 0.01
    assert abs(at_32 / reference - 1) > 0.01


def test_the_whole_run_s_fraction_carries_the_transient(case, well_b):
    """Averaged over the whole run, as the page's earlier version did, the fraction moves
    with the run's length; over the windows after the transient it does not."""
    import drillsim
    from drillsim.sweeps import map_dt

    system = string.StringSystem.of_rig(well_b.replace(string_model=string.StringModel(
        elements=48, internal_damping=0.005, mud_damping=0.0)))
    params = well_b.params(rpm=case.POINT[0], wob_kn=case.POINT[1])
    short = drillsim.simulate(params, case.TAU, dt=map_dt(params), record_every=0,
                              string=system)
    long = short.continue_to(1.5 * case.TAU)
    whole = [r.summary()["torsional_stick_fraction"] for r in (short, long)]
    whole[1] = (whole[0] * case.TAU + whole[1] * 0.5 * case.TAU) / (1.5 * case.TAU)
    assert abs(whole[1] / whole[0] - 1) > 0.02
