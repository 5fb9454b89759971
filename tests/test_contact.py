"""The contact law has one home: the kernel's functions and their numpy counterpart agree.

:mod:`drillsim.kernel.contact` is what the integrator asks; :mod:`drillsim.contact` is what
the analyses ask.  Both must give the same numbers, bit for bit, on random states and
parameters (the kernel's functions called from Python, compiled when numba is on).
"""

import numpy as np
import pytest

import drillsim
from drillsim import contact
from drillsim.events import Mode
from drillsim.kernel import contact as kc
from drillsim.kernel.layout import parameter_vector

RNG = np.random.default_rng(20261224)


def random_params(rng):
    lam = rng.uniform(0.05, 5.0)
    return drillsim.Params(n=int(rng.integers(1, 9)), psi=rng.uniform(1.0, 100.0),
                           beta=rng.uniform(0.0, 1.0), lam=lam,
                           W0=lam * rng.uniform(0.5, 4.0), omega0=rng.uniform(0.5, 12.0))


@pytest.mark.parametrize("draw", range(20))
def test_numpy_counterpart_equals_the_kernel_law(draw):
    rng = np.random.default_rng(draw)
    params = random_params(rng)
    p = parameter_vector(params)
    nD = rng.uniform(-1.5 * params.lam, 2.5 * params.lam, 64)
    modes = rng.integers(0, 4, 64)
    got = contact.bit_forces(modes, nD, params)
    for i in range(nD.size):
        mode = int(modes[i])
        expected = kc.bit_forces(mode, p, nD[i], nD[i])
        assert tuple(float(v[i]) for v in got) == expected
        assert int(contact.axial_mode_at_rest(nD[i], params.lam)) == \
            kc.axial_mode_at_rest(nD[i], params.lam)
        assert float(contact.stick_reaction(nD[i], params)) == kc.stick_reaction(p, nD[i])
    gbar = rng.uniform(0.0, 1.0, 16)
    averaged = contact.averaged_forces(gbar, params)
    for i in range(gbar.size):
        assert (float(averaged.delta[i]), float(averaged.wob[i]),
                float(averaged.torque[i])) == kc.averaged_forces(p, gbar[i])
        assert float(contact.averaged_reaction(gbar[i], params)) == \
            kc.averaged_reaction(p, gbar[i])


def test_the_law_itself():
    """(2.13)-(2.16) and (2.15): the values the paper gives, independently of the code."""
    params = drillsim.Params.preset("fig11")
    lam = params.lam
    f = contact.bit_forces([Mode.SLIP_DOWN, Mode.SLIP_UP, Mode.AXIAL_STICK, Mode.AXIAL_STICK,
                            Mode.AXIAL_STICK], [0.3, 0.3, 0.25 * lam, -1.0, 2 * lam], params)
    np.testing.assert_array_equal(f.g, [0.0, 1.0, 0.25, 0.0, 1.0])
    # slipping down the full wearflat force lam adds to the cutting force delta
    assert f.wob[0] == pytest.approx(params.W0 - lam + 0.3 + lam)
    assert f.torque[1] == pytest.approx(params.W0 - lam + 0.3)       # contact lost
    # in axial stick the weight on bit is held at W0 while g is inside (0, 1)
    assert f.wob[2] == pytest.approx(params.W0)
    assert contact.nominal_torque(params) == pytest.approx(params.W0 - lam + params.beta * lam)
    assert params.T0 == contact.nominal_torque(params)
    np.testing.assert_array_equal(contact.axial_mode_at_rest([-1e-9, 0.0, lam, lam + 1e-9], lam),
                                  [Mode.SLIP_DOWN, Mode.AXIAL_STICK, Mode.AXIAL_STICK,
                                   Mode.SLIP_UP])


def test_recorded_forces_are_the_contact_law_of_the_recorded_state():
    """The record asks the same law: wob and torque on bit from the recorded g and delta."""
    params = drillsim.Params.preset("fig11")
    r = drillsim.simulate(params, 20.0, dt=2e-3)
    nD = r.delta - (params.W0 - params.lam)
    f = contact.bit_forces(r.mode, nD, params)
    np.testing.assert_allclose(f.g, r.g, rtol=0, atol=1e-12)
    np.testing.assert_allclose(f.wob, r.wob, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(f.torque, r.torque, rtol=1e-13, atol=1e-13)
