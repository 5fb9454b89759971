"""The named findings of docs/orbits.md beyond period one (drillsim.orbits.findings).

Each claim is measured afresh (long runs, Newton's method, the family of starts) and
must hold; its number is checked besides where the page quotes one.
"""

import pytest

from drillsim.orbits.findings import FINDINGS, SLOW, finding, verdict

FAST = [n for n in FINDINGS if n not in SLOW]


@pytest.mark.parametrize("name", FAST)
def test_finding_holds(name):
    claim = finding(name)
    assert claim.name == name
    assert claim.holds, f"{name}: {claim.measured} ({claim.tolerance})"


@pytest.mark.slow
@pytest.mark.parametrize("name", SLOW)
def test_slow_finding_holds(name):
    claim = finding(name)
    assert claim.holds, f"{name}: {claim.measured} ({claim.tolerance})"


def test_unknown_finding_is_an_error():
    with pytest.raises(ValueError, match="name"):
        finding("period-3-at-9")


def test_verdict_of_some_findings():
    v = verdict(["period-2-at-1"])
    assert [c.name for c in v.claims] == ["period-2-at-1"] and v.status == "reproduced"
