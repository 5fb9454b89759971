"""The two systems the driven string is built from run as they did before it (bit for bit).

``tests/data/string_reference.npz`` holds runs of the stiff-top string and of the lumped
top drive made with the kernel before the controlled top drive went on the string
(``tests/data/make_string_reference.py``, commit d06690b).  Putting it there factored the
top drive's controller and the string's forces into shared functions; no number may
change.
"""

import importlib.util
import os

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location(
    "make_string_reference", os.path.join(HERE, "data", "make_string_reference.py"))
_reference = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_reference)
CASES, ROWS = _reference.CASES, _reference.ROWS
REFERENCE = np.load(os.path.join(HERE, "data", "string_reference.npz"))


@pytest.mark.parametrize("name", sorted(CASES))
def test_the_run_is_the_stored_one_bit_for_bit(name):
    r = CASES[name]()
    assert float(r.dt) == float(REFERENCE[f"{name}/dt"])
    compared = 0
    for row in ROWS:
        key = f"{name}/{row}"
        value = getattr(r, row, None)
        assert (value is None) == (key not in REFERENCE.files), row
        if value is not None:
            assert np.array_equal(np.asarray(value), REFERENCE[key], equal_nan=True), row
            compared += 1
    assert compared >= 8
    events = np.array([e[0] for e in r.events])
    assert np.array_equal(events, REFERENCE[f"{name}/event_times"])
