"""Sweeps across executors and through the store: bit-identical results, resume after kill -9,
refusal of a store made with other arguments."""

import concurrent.futures as cf
import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from drillsim import Params
from drillsim.sweeps import FIELDS, SerialExecutor, StoreMismatchError, sweep
from drillsim.sweeps.engine import pool_context

FIG6 = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
# a small grid with every axial regime but "equilibrium" at omega0 = 4, and omega0 = 10 for it
GRID = dict(W0=[1.5, 3.0, 3.6, 8.0], lam=[1.0, 2.0], omega0=[4.0, 10.0])
KW = dict(revolutions=40, chunk_size=3, progress=False)


def assert_identical(a, b):
    assert a.dims == b.dims and a.shape == b.shape
    for d in a.dims:
        assert np.array_equal(a.coords[d], b.coords[d])
    for name in FIELDS:
        x, y = a.data[name], b.data[name]
        assert x.dtype == y.dtype, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), name
    assert a.equals(b)


@pytest.fixture(scope="module")
def serial():
    return sweep(FIG6, executor=SerialExecutor(), **GRID, **KW)


def test_grid_has_the_regimes(serial):
    regimes = set(serial.axial_regime.ravel())
    assert {"not_drilling", "bouncing", "limit_cycle", "equilibrium"} <= regimes


def test_process_pool_identical(serial):
    # a user's own pool, started as drillsim starts its own (a fork of this process, which
    # has the tolerance's companion thread, is what Python 3.12 warns about)
    with cf.ProcessPoolExecutor(max_workers=2, mp_context=pool_context()) as ex:
        pooled = sweep(FIG6, executor=ex, **GRID, **KW)
    assert_identical(serial, pooled)


def test_default_executor_identical(serial):
    assert_identical(serial, sweep(FIG6, **GRID, **KW))


def test_dask_local_cluster_identical(serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        result = sweep(FIG6, executor=client.get_executor(), **GRID, **KW)
    assert_identical(serial, result)


def test_chunk_size_does_not_change_results(serial):
    other = sweep(FIG6, executor=SerialExecutor(), **GRID, **dict(KW, chunk_size=5))
    for name in FIELDS:
        assert np.array_equal(serial.data[name], other.data[name],
                              equal_nan=serial.data[name].dtype.kind == "f")


# -- the store ---------------------------------------------------------------------------

def test_store_written_and_reused(serial, tmp_path):
    store = tmp_path / "s"
    first = sweep(FIG6, executor=SerialExecutor(), store=store, **GRID, **KW)
    assert_identical(serial, first)
    manifest = json.loads((store / "manifest.json").read_text())
    assert manifest["arguments"]["revolutions"] == 40
    files = sorted(store.glob("chunk-*.npz"))
    assert len(files) == manifest["n_chunks"] == 6
    assert not list(store.glob(".tmp-*"))

    class NoWork(SerialExecutor):
        def submit(self, fn, *a, **k):
            raise AssertionError("a complete store must not compute again")

    again = sweep(FIG6, executor=NoWork(), store=store, **GRID, **KW)
    assert_identical(serial, again)
    assert again.stats["cells_loaded"] == serial.size and again.stats["cells_computed"] == 0


def test_partial_store_resumes(serial, tmp_path):
    store = tmp_path / "s"
    sweep(FIG6, executor=SerialExecutor(), store=store, **GRID, **KW)
    for f in sorted(store.glob("chunk-*.npz"))[::2]:
        f.unlink()
    (store / ".tmp-123-chunk-000001.npz").write_bytes(b"half a file")   # a killed write
    resumed = sweep(FIG6, executor=SerialExecutor(), store=store, **GRID, **KW)
    assert_identical(serial, resumed)
    assert resumed.stats["cells_computed"] == 9     # chunks 0, 2, 4 of 3 cells each
    assert not list(store.glob(".tmp-*"))


@pytest.mark.parametrize("change, word", [
    (dict(revolutions=41), "revolutions"),
    (dict(transient=3.0), "transient"),
    (dict(chunk_size=4), "chunk_size"),
    (dict(dt=1e-3), "dt"),
    (dict(base=FIG6.replace(beta=0.3)), "base"),
    (dict(W0=[1.5, 3.0, 3.6, 8.5]), "grid"),
])
def test_mismatched_store_refused(tmp_path, change, word):
    store = tmp_path / "s"
    small = dict(W0=[1.5, 3.0, 3.6, 8.0], revolutions=10, chunk_size=2, progress=False)
    sweep(FIG6, executor=SerialExecutor(), store=store, **small)
    before = sorted(p.name for p in store.iterdir())
    kw = dict(small)
    base = change.pop("base", FIG6)
    kw.update(change)
    with pytest.raises(StoreMismatchError, match=word):
        sweep(base, executor=SerialExecutor(), store=store, **kw)
    assert sorted(p.name for p in store.iterdir()) == before       # nothing mixed in


def test_foreign_directory_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="non-empty directory"):
        sweep(FIG6, W0=[3.0], revolutions=5, store=tmp_path, progress=False,
              executor=SerialExecutor())


KILL_SCRIPT = textwrap.dedent("""
    import sys
    from drillsim import Params
    from drillsim.sweeps import SerialExecutor, sweep
    base = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
    sweep(base, W0=[2.2, 2.6, 3.0, 3.4, 3.8, 4.2], lam=[1.8, 2.0, 2.2, 2.4], revolutions=120,
          chunk_size=1, executor=SerialExecutor(), progress=False, store=sys.argv[1])
    print("finished")
""")


def test_resume_after_kill_9(tmp_path):
    store = tmp_path / "store"
    proc = subprocess.Popen([sys.executable, "-c", KILL_SCRIPT, str(store)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while not list(store.glob("chunk-*.npz")):
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() < deadline, "no chunk written within 60 s"
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    written = len(list(store.glob("chunk-*.npz")))
    assert 1 <= written < 24, "the kill should interrupt the sweep"

    kw = dict(W0=[2.2, 2.6, 3.0, 3.4, 3.8, 4.2], lam=[1.8, 2.0, 2.2, 2.4], revolutions=120,
              chunk_size=1, progress=False)
    resumed = sweep(FIG6, executor=SerialExecutor(), store=store, **kw)
    assert resumed.stats["cells_loaded"] >= written
    uninterrupted = sweep(FIG6, executor=SerialExecutor(), **kw)
    assert_identical(uninterrupted, resumed)


ORPHAN_SCRIPT = textwrap.dedent("""
    from drillsim import Params, sweep
    base = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
    sweep(base, W0=[2.6, 3.0, 3.4, 3.8], lam=[2.0, 2.2], revolutions=5000, chunk_size=1,
          progress=False)
""")


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="needs Linux /proc")
def test_default_pool_workers_end_with_a_killed_sweep():
    proc = subprocess.Popen([sys.executable, "-c", ORPHAN_SCRIPT])
    children_file = f"/proc/{proc.pid}/task/{proc.pid}/children"
    try:
        deadline = time.monotonic() + 60
        workers = []
        while len(workers) < 1:
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
            try:
                with open(children_file) as f:
                    workers = [int(p) for p in f.read().split()]
            except OSError:
                pytest.skip("/proc/<pid>/task/<pid>/children not available")
        time.sleep(0.5)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    deadline = time.monotonic() + 10
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers), "pool workers outlived the killed sweep"
