"""Write ``string_reference.npz``: runs of the stiff-top string and of the lumped top drive
that the kernel must reproduce bit for bit.

Generated with the kernel as it stood before the controlled top drive was put on the
string (commit d06690b), so that ``tests/test_string_top_drive_reference.py`` shows that
the new system changed no number of the two it was built from.  Run from the repository
root:

    PYTHONPATH=src python tests/data/make_string_reference.py

Only rerun it when a change of the scheme is intended (say so in the commit).
"""

import os

import numpy as np

import drillsim
from drillsim import TopDrive
from drillsim.control import at_rest, ramp
from drillsim import string as S

HERE = os.path.dirname(os.path.abspath(__file__))
FIG11 = drillsim.Params.preset("fig11")
DT = drillsim.default_dt(FIG11)


def _damped_line(ratio=1.5, internal=0.01, mud=0.0):
    first = S.continuum_modes(S.uniform_line(ratio), 1).rad_per_s[0]
    return S.uniform_line(ratio, damping=S.StringDamping.from_ratios(first, internal=internal,
                                                                     mud=mud))


def _string(elements, modes, **damping):
    return S.StringSystem.of(S.craig_bampton(S.chain(_damped_line(**damping), elements), modes))


#: name -> a function returning a SimulationResult
CASES = {
    "string_16_6": lambda: drillsim.simulate(FIG11, 300.0, dt=DT, string=_string(16, 6),
                                             record_every=100),
    "string_8_3_mud": lambda: drillsim.simulate(FIG11, 150.0, dt=DT,
                                                string=_string(8, 3, mud=0.02),
                                                record_every=100),
    "string_tolerance": lambda: drillsim.simulate(FIG11, 60.0, string=_string(16, 4),
                                                  tol=1e-4, record_every=50),
    "top_drive_limit": lambda: drillsim.simulate(
        FIG11, 60.0, dt=DT / 4, dphi0=-0.9 * FIG11.omega0,
        top_drive=TopDrive.pi(5.0, 20.0, 5.0, torque_limit=2.4), record_every=100),
    "top_drive_ramp": lambda: drillsim.simulate(
        FIG11, 60.0, dt=DT, state0=at_rest(FIG11, TopDrive.soft_torque(5.0))[0],
        top_state0=at_rest(FIG11, TopDrive.soft_torque(5.0))[1],
        top_drive=TopDrive.soft_torque(5.0, omega_ref=ramp(FIG11.omega0, 20.0)),
        record_every=100),
    "top_drive_feedback": lambda: drillsim.simulate(
        FIG11, 100.0, dt=DT, top_drive=TopDrive.torque_feedback(5.0, 40.0, ki=2.0),
        record_every=100),
}

ROWS = ("t", "u", "du", "phi", "dphi", "wob", "torque", "mode", "surface_torque",
        "top_speed", "motor_torque", "controller_integral", "modal", "modal_rates",
        "string_work", "string_dissipation")


def main():
    out = {}
    for name, run in CASES.items():
        r = run()
        for row in ROWS:
            value = getattr(r, row, None)
            if value is not None:
                out[f"{name}/{row}"] = np.asarray(value)
        out[f"{name}/event_times"] = np.array([e[0] for e in r.events])
        out[f"{name}/dt"] = np.asarray(r.dt)
    np.savez_compressed(os.path.join(HERE, "string_reference.npz"), **out)


if __name__ == "__main__":
    main()
