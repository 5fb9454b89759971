"""Fuzzing the readers of untrusted files (issue 24): whatever the bytes, a rig file,
a saved sweep result, a store's chunk or manifest gives its documented error (or a
valid object), never another exception, a hang or a huge allocation.  Bounded: about
ten seconds in all."""

import io
import zipfile

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from drillsim import Params
from drillsim._untrusted import MAX_DEPTH, NpzReader, loads_json, loads_toml
from drillsim.field import RigFileError, Rig, bundled_rig_path, load_rig, loads_rig
from drillsim.sweeps import SerialExecutor, SweepResult, sweep

FUZZ = settings(max_examples=60, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])
RIG_TEXT = bundled_rig_path("pdc-8.5in-5in-dp").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    res = sweep(Params.preset("fig11"), W0=[1.0, 3.0], revolutions=2, progress=False,
                executor=SerialExecutor())
    path = tmp_path_factory.mktemp("fuzz") / "r.npz"
    res.save(path)
    return path.read_bytes()


def _splice(data, start, stop, insert):
    start, stop = sorted((start % (len(data) + 1), stop % (len(data) + 1)))
    return data[:start] + insert + data[stop:]


@FUZZ
@given(start=st.integers(0, 10 ** 6), stop=st.integers(0, 10 ** 6),
       insert=st.text(max_size=40))
def test_a_mutated_rig_file_is_a_rig_or_a_rig_file_error(start, stop, insert):
    text = _splice(RIG_TEXT, start, stop, insert)
    try:
        assert isinstance(loads_rig(text), Rig)
    except RigFileError:
        pass


@FUZZ
@given(raw=st.binary(max_size=400))
def test_any_bytes_as_a_rig_file_are_a_rig_file_error(tmp_path, raw):
    path = tmp_path / "r.toml"
    path.write_bytes(raw)
    with pytest.raises(RigFileError):
        load_rig(path)


@FUZZ
@given(start=st.integers(0, 10 ** 6), length=st.integers(1, 64), insert=st.binary(max_size=64))
def test_a_damaged_result_file_loads_or_is_a_value_error(tmp_path, saved, start, length,
                                                        insert):
    path = tmp_path / "r.npz"
    path.write_bytes(_splice(saved, start, start + length, insert))
    try:
        assert isinstance(SweepResult.load(path), SweepResult)
    except ValueError:
        pass


_DTYPES = st.sampled_from(["<f8", "<i8", "<U7", "|b1", "<c16", "|O", "<U2000000000"])


@FUZZ
@given(shape=st.lists(st.integers(0, 10 ** 12), max_size=3).map(tuple), descr=_DTYPES,
       data=st.binary(max_size=64))
def test_a_member_declaring_any_shape_never_allocates_it(tmp_path, shape, descr, data):
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(header, {"descr": descr, "fortran_order": False,
                                                  "shape": shape})
    path = tmp_path / "a.npz"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("x.npy", header.getvalue() + data)
    with NpzReader(path, max_bytes=1 << 20) as reader:
        try:
            values = reader.array("x")
        except ValueError:
            return
    assert values.nbytes == len(data) and values.shape == shape


_JSON = st.recursive(st.none() | st.booleans() | st.floats(allow_nan=False) | st.text(max_size=5),
                     lambda inner: st.lists(inner, max_size=3)
                     | st.dictionaries(st.text(max_size=3), inner, max_size=3), max_leaves=20)


@FUZZ
@given(depth=st.integers(0, 3000), brackets=st.sampled_from(["[]", "{}"]))
@example(depth=MAX_DEPTH - 1, brackets="[]")
@example(depth=MAX_DEPTH, brackets="{}")
@example(depth=MAX_DEPTH + 1, brackets="[]")
def test_nesting_of_any_depth_is_parsed_or_refused(depth, brackets):
    open_, close = brackets
    text = (open_ + '"a":') * depth if open_ == "{" else open_ * depth
    text += "1" + close * depth
    toml = "x = " + "[" * depth + "1" + "]" * depth
    # JSON: `depth` containers; TOML: the top-level table and `depth` arrays
    for parse, source, levels in ((loads_json, text, depth), (loads_toml, toml, depth + 1)):
        if levels <= MAX_DEPTH:
            parse(source)
        else:
            with pytest.raises(ValueError, match="nest"):
                parse(source)


@FUZZ
@given(value=_JSON)
def test_json_within_the_depth_limit_round_trips(value):
    import json

    assert loads_json("\ufeff" + json.dumps(value)) == value
