"""The pure-Python and the numba paths run the same source and give the same results."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import drillsim

SCRIPT = """
import json, sys
import drillsim
p = drillsim.Params.preset("fig11")
r = drillsim.simulate(p, 3.0, state0=(0.0, 0.0, 0.5, -3.8))
json.dump({"numba": drillsim.NUMBA_ENABLED, "summary": r.summary(),
           "dphi": r.dphi.tolist(), "du": r.du.tolist(), "events": list(r.events)}, sys.stdout)
"""


def _run(env_overrides):
    env = {**os.environ, **env_overrides}
    out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout)


@pytest.mark.skipif(not drillsim.NUMBA_ENABLED, reason="numba not installed")
def test_pure_python_and_numba_agree():
    compiled = _run({})
    python = _run({"NUMBA_DISABLE_JIT": "1"})
    assert compiled["numba"] and not python["numba"]
    assert [k for _, k in compiled["events"]] == [k for _, k in python["events"]]
    assert np.allclose([t for t, _ in compiled["events"]], [t for t, _ in python["events"]],
                       rtol=0, atol=1e-13)
    assert np.allclose(compiled["dphi"], python["dphi"], rtol=0, atol=1e-12)
    assert np.allclose(compiled["du"], python["du"], rtol=0, atol=1e-12)
    for key in ("std_dphi", "mean_lambda_n_g", "axial_stick_fraction",
                "torsional_stick_fraction"):
        assert compiled["summary"][key] == pytest.approx(python["summary"][key], rel=1e-12)
    assert compiled["summary"]["steps"] == python["summary"]["steps"]
