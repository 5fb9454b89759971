"""Crafted files and path corners (issue 24, items 1, 2 and 8): every reader of a file
drillsim did not write refuses it with its documented error, never a traceback, a hang or
an allocation it cannot afford."""

import io
import os
import signal
import zipfile

import numpy as np
import pytest

from drillsim import Params
from drillsim.cli import main
from drillsim.field import RigFileError, bundled_rig_path, load_rig, loads_rig
from drillsim.sweeps import SerialExecutor, StoreError, SweepResult, sweep

FIG6 = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
QUIET = dict(progress=False, executor=SerialExecutor())
DEEP_TOML = "x = " + "[" * 2000 + "]" * 2000 + "\n"


@pytest.fixture
def no_hang():
    """Fail (instead of blocking the suite) if the test takes more than 10 s."""
    def alarm(*_):
        raise TimeoutError("blocked: the reader waited on the file")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(10)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


def _cli(capsys, *argv):
    code = main(list(argv))
    err = capsys.readouterr().err
    return code, err


def _small(store, **kw):
    return sweep(FIG6, W0=[1.5, 3.6], revolutions=5, chunk_size=1, store=store,
                 **dict(QUIET, **kw))


class NoWork(SerialExecutor):
    def submit(self, fn, *a, **k):
        raise AssertionError("a complete store must not compute again")


def _rewrite_member(path, name, payload):
    """Rebuild the zip ``path`` with the member ``name`` replaced by ``payload`` (bytes)."""
    with zipfile.ZipFile(path) as z:
        members = {info.filename: z.read(info) for info in z.infolist()}
    members[name] = payload
    with zipfile.ZipFile(path, "w") as z:
        for key, data in members.items():
            z.writestr(key, data)


def _npy_declaring(shape, dtype="<f8", data=b"\0" * 16):
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": dtype, "fortran_order": False,
                                               "shape": shape})
    return buf.getvalue() + data


# -- item 1: deep nesting -----------------------------------------------------------------

def test_a_deeply_nested_rig_file_is_a_rig_file_error(tmp_path):
    path = tmp_path / "deep.toml"
    path.write_text(DEEP_TOML)
    with pytest.raises(RigFileError, match="nest more than"):
        load_rig(path)
    with pytest.raises(RigFileError, match="nest more than"):
        loads_rig("x = " + "[" * 40 + "]" * 40)      # deeper than any rig, below the recursion


@pytest.mark.parametrize("command", ["advise", "sweep"])
def test_a_deeply_nested_file_on_the_command_line_is_exit_2(tmp_path, capsys, command):
    path = tmp_path / "deep.toml"
    path.write_text(DEEP_TOML)
    argv = [command, str(path)] if command == "advise" else [command, "--config", str(path)]
    code, err = _cli(capsys, *argv, "--out", str(tmp_path / "o"))
    assert code == 2 and "nest more than" in err and len(err.splitlines()) == 1


def test_a_deeply_nested_manifest_is_a_store_error(tmp_path):
    store = tmp_path / "s"
    _small(store)
    (store / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(StoreError, match="nests more than"):
        _small(store)


def test_deeply_nested_result_metadata_is_refused(tmp_path):
    path = tmp_path / "r.npz"
    _small(None).save(path)
    _rewrite_member(path, "_meta.npy", _npy_bytes(np.array("[" * 100_000 + "]" * 100_000)))
    with pytest.raises(ValueError, match="not a saved drillsim sweep result"):
        SweepResult.load(path)


def _npy_bytes(array):
    buf = io.BytesIO()
    np.lib.format.write_array(buf, array)
    return buf.getvalue()


# -- item 2: a crafted .npz ---------------------------------------------------------------

def test_a_chunk_declaring_a_huge_array_is_ignored_not_allocated(tmp_path):
    store = tmp_path / "s"
    first = _small(store)
    _rewrite_member(store / "chunk-000001.npz", "std_dphi.npy", _npy_declaring((10 ** 11,)))
    with pytest.warns(RuntimeWarning, match=r"ignoring chunk file .*declares shape"):
        again = _small(store)
    assert again.equals(first) and again.stats["cells_computed"] == 1


def test_a_result_declaring_a_huge_array_is_refused(tmp_path):
    path = tmp_path / "r.npz"
    _small(None).save(path)
    _rewrite_member(path, "data_std_dphi.npy", _npy_declaring((10 ** 11,)))
    with pytest.raises(ValueError, match=r"declares shape \(100000000000,\)"):
        SweepResult.load(path)


def test_a_result_larger_than_max_bytes_is_refused_before_reading(tmp_path):
    path = tmp_path / "r.npz"
    res = _small(None)
    res.save(path)
    assert SweepResult.load(path).equals(res)
    with pytest.raises(ValueError, match="more than 100 bytes"):
        SweepResult.load(path, max_bytes=100)


def test_a_member_that_is_not_needed_is_never_read(tmp_path):
    store = tmp_path / "s"
    first = _small(store)
    with zipfile.ZipFile(store / "chunk-000000.npz", "a") as z:     # a broken .npy header
        z.writestr("extra.npy", b"\x93NUMPY\x01\x00this member is never read")
    again = _small(store, executor=NoWork())
    assert again.equals(first)
    path = tmp_path / "r.npz"
    first.save(path)
    with zipfile.ZipFile(path, "a") as z:
        z.writestr("unrelated.npy", b"\x93NUMPY\x01\x00neither is this one")
    assert SweepResult.load(path).equals(first)


def test_a_result_member_of_the_wrong_shape_is_refused(tmp_path):
    path = tmp_path / "r.npz"
    _small(None).save(path)
    _rewrite_member(path, "data_std_dphi.npy", _npy_bytes(np.zeros(5)))
    with pytest.raises(ValueError, match=r"data_std_dphi has shape \(5,\), expected \(2,\)"):
        SweepResult.load(path)


# -- item 8: paths and types ----------------------------------------------------------------

def test_a_fifo_is_refused_by_every_reader(tmp_path, no_hang):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(RigFileError, match="FIFO"):
        load_rig(fifo)
    with pytest.raises(ValueError, match="FIFO"):
        SweepResult.load(fifo)
    store = tmp_path / "s"
    _small(store)
    (store / "manifest.json").unlink()
    os.mkfifo(store / "manifest.json")
    with pytest.raises(StoreError, match="FIFO"):
        _small(store)


def test_dev_null_is_not_a_regular_file(capsys, tmp_path):
    code, err = _cli(capsys, "advise", "/dev/null", "--out", str(tmp_path / "o"))
    assert code == 2 and "not a regular file" in err and "does not exist" not in err
    with pytest.raises(RigFileError, match="a device"):
        load_rig("/dev/null")
    with pytest.raises(ValueError, match="a device"):
        SweepResult.load("/dev/null")


@pytest.mark.parametrize("bad", [None, 3, b"rig.toml", "rig\0.toml"])
def test_load_rig_of_a_non_path_is_a_rig_file_error(bad):
    with pytest.raises(RigFileError, match="NUL byte|must be a file path"):
        load_rig(bad)


@pytest.mark.parametrize("bad", [None, "r\0.npz"])
def test_load_of_a_non_path_is_a_value_error(bad):
    with pytest.raises(ValueError, match="NUL byte|must be a file path"):
        SweepResult.load(bad)


def test_a_nul_byte_in_a_store_path_is_a_store_error():
    with pytest.raises(StoreError, match="NUL byte"):
        _small("s\0x")


def test_a_nul_byte_in_a_command_line_path_is_exit_2(capsys, tmp_path):
    code, err = _cli(capsys, "advise", "rig\0.toml", "--out", str(tmp_path / "o"))
    assert code == 2 and "NUL byte" in err


@pytest.mark.parametrize("kind", ["directory", "fifo"])
def test_a_lock_that_is_not_a_regular_file_is_a_store_error(tmp_path, no_hang, kind):
    store = tmp_path / "s"
    _small(store)
    (store / ".lock").unlink()
    (store / ".lock").mkdir() if kind == "directory" else os.mkfifo(store / ".lock")
    with pytest.raises(StoreError, match="lock file .* is not a regular file"):
        _small(store)


def test_a_rig_file_with_a_byte_order_mark_loads(tmp_path):
    text = bundled_rig_path("pdc-8.5in-5in-dp").read_text(encoding="utf-8")
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert load_rig(path) == load_rig("pdc-8.5in-5in-dp")
    assert loads_rig("\ufeff" + text) == load_rig("pdc-8.5in-5in-dp")


def test_a_sweep_config_with_a_byte_order_mark_is_read(tmp_path, capsys):
    path = tmp_path / "c.toml"
    path.write_bytes(b"\xef\xbb\xbfnot_a_key = 1\n")
    code, err = _cli(capsys, "sweep", "--config", str(path))
    assert code == 2 and "unknown key(s) not_a_key" in err     # parsed, not "invalid statement"


def test_a_rig_name_with_a_newline_is_refused(tmp_path):
    text = bundled_rig_path("pdc-8.5in-5in-dp").read_text(encoding="utf-8")
    name = next(line for line in text.splitlines() if line.startswith("name = "))
    crafted = text.replace(name, 'name = "ok\\n# Injected heading"')
    with pytest.raises(RigFileError, match=r"\[rig\]: name must be one line"):
        loads_rig(crafted)
    rig = load_rig("pdc-8.5in-5in-dp")
    with pytest.raises(ValueError, match="name must be one line"):
        rig.replace(name="a\rb")
    assert rig.replace(source="line one\nline two").source == "line one\nline two"


def test_a_start_given_twice_is_refused(capsys):
    code, err = _cli(capsys, "sweep", "--W0", "3,3.5", "--start", "a=0.1", "--start", "a=0.2")
    assert code == 2 and "'a' is given twice" in err


def test_figures_into_an_uncreatable_directory_is_exit_2(capsys):
    code, err = _cli(capsys, "figures", "--out", "/proc/drillsim-x", "--only", "11")
    assert code == 2 and "cannot create the directory" in err


def test_read_npz_refuses_python_objects_and_reads_only_what_is_asked(tmp_path):
    from drillsim.sweeps.store import read_npz

    path = tmp_path / "a.npz"
    np.savez(path, a=np.arange(3), b=np.array([{"x": 1}], dtype=object))
    assert list(read_npz(path, ["a"])) == ["a"]
    with pytest.raises(ValueError, match="Python objects"):
        read_npz(path)


def test_write_csv_into_a_directory_names_the_directory(tmp_path):
    from drillsim import simulate
    from drillsim.export import write_csv

    run = simulate(FIG6, 1.0, dt=1e-2)
    with pytest.raises(ValueError, match=r"write_csv: path = .* is a directory; give a file"):
        write_csv(run, tmp_path)
    assert not any(tmp_path.iterdir())
