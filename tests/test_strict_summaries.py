"""Summaries are strict JSON (issue 24, item 4): an undefined error estimate is None, with
its reason, never inf."""

import dataclasses
import json
import math

from drillsim import Params, simulate


def test_an_undefined_error_estimate_is_none_with_a_reason():
    # the example of the issue: the first attempt's run at 2 dt fails, so its estimate is
    # undefined; the search then refines (no smaller step was tried yet) and the
    # estimate of the finer attempt is defined
    p = Params(n=343, psi=1.0, beta=0.0, lam=33.803806402674816, W0=80.08708323988046,
               omega0=2.369173526965394)
    run = simulate(p, 6.088229455983639, record_every=6, dphi0=2.369173526965394 * p.omega0)
    assert run.error_estimate.attempts > 1
    summary = run.summary()
    json.dumps(summary, allow_nan=False)
    if math.isinf(run.error_estimate.value):
        assert summary["error_estimate"] is None
    else:
        assert summary["error_estimate"] == run.error_estimate.value
    # an estimate that stays undefined is None, with its reason, in a strict-JSON summary
    run.error_estimate = dataclasses.replace(
        run.error_estimate, value=math.inf,
        note="undefined: the runs at dt and 2 dt end differently")
    summary = run.summary()
    json.dumps(summary, allow_nan=False)
    assert summary["error_estimate"] is None
    assert summary["error_estimate_note"].startswith("undefined: ")
    assert "end differently" in summary["error_estimate_note"]


def test_a_defined_estimate_is_reported_with_its_note():
    run = simulate(Params.preset("fig11"), 5.0, record_every=0)
    summary = run.summary()
    assert summary["error_estimate"] == run.error_estimate.value
    assert summary["error_estimate_note"] == run.error_estimate.note
    json.dumps(summary, allow_nan=False)
    fixed = simulate(Params.preset("fig11"), 5.0, dt=1e-3, record_every=0).summary()
    assert fixed["error_estimate"] is None and fixed["error_estimate_note"] is None
