"""Sweeps that survive: failed cells, empty windows, the store's lock, checksums and
validation, the start axis, the callable package, progress through tqdm, scales."""

import concurrent.futures as cf
import json
import subprocess
import sys
import textwrap
import time
import warnings

import numpy as np
import pytest

import drillsim
from drillsim import Params
from drillsim.sweeps import (FIELDS, SerialExecutor, StoreBusyError, StoreError, SweepResult,
                             run_cell, map_dt, sweep)
from drillsim.sweeps import engine

FIG6 = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
QUIET = dict(progress=False, executor=SerialExecutor())


def _raise_for_W0_3(params, dt, revolutions, transient, dphi0=None):
    if params.W0 == 3.0:
        raise ZeroDivisionError("boom at W0 = 3")
    return run_cell(params, dt, revolutions, transient, dphi0=dphi0)


@pytest.fixture
def raising_cell(monkeypatch):
    monkeypatch.setattr(engine, "run_cell", _raise_for_W0_3)


# -- a cell that raises -----------------------------------------------------------------

def test_a_raising_cell_is_recorded_and_the_sweep_goes_on(raising_cell):
    res = sweep(FIG6, W0=[1.5, 3.0, 3.6], revolutions=10, chunk_size=3, **QUIET)
    assert list(res.status) == ["not_drilling", "failed", "finished"]
    assert res.axial_regime[1] == "failed" and res.torsional_regime[1] == "none"
    assert res.error[1] == "ZeroDivisionError: boom at W0 = 3"
    assert res.error[0] == res.error[2] == ""
    assert res.axial_regime[2] == "limit_cycle"          # the next cell of the chunk ran
    [failure] = res.failures()
    assert failure["params"] == {"W0": 3.0} and "boom" in failure["error"]


def test_a_raising_cell_is_kept_in_the_store(raising_cell, tmp_path):
    kw = dict(W0=[1.5, 3.0, 3.6], revolutions=10, chunk_size=1, store=tmp_path / "s", **QUIET)
    first = sweep(FIG6, **kw)

    class NoWork(SerialExecutor):
        def submit(self, fn, *a, **k):
            raise AssertionError("a complete store must not compute again")

    again = sweep(FIG6, **dict(kw, executor=NoWork()))
    assert again.error[1] == "ZeroDivisionError: boom at W0 = 3" and again.equals(first)


def test_a_raising_cell_on_a_process_pool(tmp_path):
    # the pool's workers import drillsim afresh: make the cell raise there through a bad dt
    # that only the kernel refuses (the transient of one cell is a NaN kick)
    script = textwrap.dedent("""
        import concurrent.futures as cf, json, sys
        from drillsim import Params
        from drillsim.sweeps import engine, sweep, run_cell

        def cell(params, dt, revolutions, transient, dphi0=None):
            if params.W0 == 3.0:
                raise RuntimeError("worker boom")
            return run_cell(params, dt, revolutions, transient, dphi0=dphi0)

        engine.run_cell = cell
        base = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
        with cf.ProcessPoolExecutor(2, mp_context=__import__("multiprocessing").get_context("fork")) as ex:
            res = sweep(base, W0=[1.5, 3.0, 3.6], revolutions=10, chunk_size=1, executor=ex,
                        progress=False)
        print(json.dumps([list(res.status), list(res.error)]))
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    status, error = json.loads(out.stdout)
    assert status == ["not_drilling", "failed", "finished"]
    assert error[1] == "RuntimeError: worker boom"


def test_a_lost_chunk_is_recorded_but_not_stored(tmp_path):
    class Flaky(SerialExecutor):
        calls = 0

        def submit(self, fn, *args, **kwargs):
            Flaky.calls += 1
            if Flaky.calls == 1:
                future = cf.Future()
                future.set_exception(OSError("worker lost"))
                return future
            return super().submit(fn, *args, **kwargs)

    store = tmp_path / "s"
    res = sweep(FIG6, W0=[3.0, 3.6], revolutions=10, chunk_size=1, store=store,
                executor=Flaky(), progress=False)
    assert list(res.status).count("failed") == 1 and res.stats["chunks_lost"] == 1
    assert "worker lost" in "".join(res.error)
    assert len(list(store.glob("chunk-*.npz"))) == 1          # the lost one is not stored
    again = sweep(FIG6, W0=[3.0, 3.6], revolutions=10, chunk_size=1, store=store, **QUIET)
    assert list(again.status) == ["finished", "finished"]


def test_the_integrator_message_is_kept_for_a_failed_run(monkeypatch):
    # a real run whose status is turned into the integrator's failure (on the paper's maps the
    # chattering failure of docs/maps.md, "Known problems", ends a run the same way)
    from drillsim.sweeps import cell as cell_module

    def failing(*args, **kwargs):
        run = drillsim.simulate(*args, **kwargs)
        run.status, run.message = "failed", "failed: more than 64 mode switches (chattering)"
        return run

    monkeypatch.setattr(cell_module, "simulate", failing)
    p = Params.preset("fig11")
    rec = run_cell(p, map_dt(p), 20, 5)
    assert rec["status"] == 3 and rec["axial"] == drillsim.sweeps.AXIAL_REGIMES.index("failed")
    assert rec["error"] == "failed: more than 64 mode switches (chattering)"


@pytest.mark.parametrize("revolutions", [10, 300])
def test_a_transient_within_rounding_of_revolutions_fails_in_its_cells(revolutions):
    # the argument check lets it through; every cell's window is empty, so the map raises
    transient = revolutions * (1 - 1e-16)
    with pytest.raises(RuntimeError, match=r"no cell gave a result \(1 of 1 failed\), e\.g\. at "
                                           r"W0 = 3\.44: the measured window is empty"):
        sweep(Params.preset("fig11"), W0=[3.44], revolutions=revolutions, transient=transient,
              **QUIET)


def test_a_map_whose_every_cell_failed_raises_with_the_first_failure(monkeypatch, tmp_path):
    def boom(params, *args, **kwargs):
        raise ZeroDivisionError(f"boom at W0 = {params.W0:g}")

    monkeypatch.setattr(engine, "run_cell", boom)
    with pytest.raises(RuntimeError, match=r"no cell gave a result \(2 of 2 failed\), e\.g\. "
                                           r"at W0 = 3\.6: ZeroDivisionError: boom at W0 = "
                                           r"3\.6; the store keeps"):
        sweep(FIG6, W0=[3.6, 3.7], revolutions=5, store=tmp_path / "s", **QUIET)


def test_the_failed_cells_are_announced(raising_cell):
    with pytest.warns(RuntimeWarning, match="1 of 2 cells failed"):
        sweep(FIG6, W0=[3.0, 3.6], revolutions=5, executor=SerialExecutor())


# -- the store: lock, checksums, foreign objects ------------------------------------------

SLOW_SWEEP = textwrap.dedent("""
    import sys, time
    from drillsim import Params
    from drillsim.sweeps import SerialExecutor, sweep
    base = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
    # half a second after every chunk: the sweep lasts long enough to be disturbed
    slow = (lambda info: time.sleep(0.5)) if len(sys.argv) > 2 else False
    res = sweep(base, W0=[2.2, 2.6, 3.0, 3.4, 3.8, 4.2], lam=[1.8, 2.2], revolutions=60,
                chunk_size=1, executor=SerialExecutor(), progress=slow, store=sys.argv[1])
    print("finished", res.stats["cells_computed"])
""")


def test_a_second_sweep_on_a_busy_store_is_refused_and_the_first_finishes(tmp_path):
    store = tmp_path / "store"
    first = subprocess.Popen([sys.executable, "-c", SLOW_SWEEP, str(store), "slow"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not list(store.glob("chunk-*.npz")):
            assert first.poll() is None, first.stderr.read()
            assert time.monotonic() < deadline, "no chunk written within 60 s"
            time.sleep(0.01)
        second = subprocess.run([sys.executable, "-c", SLOW_SWEEP, str(store)],
                                capture_output=True, text=True, timeout=60)
        assert second.returncode != 0
        assert "StoreBusyError" in second.stderr and "in use by another sweep" in second.stderr
        assert f"pid {first.pid}" in second.stderr
        # and in this process too, twice (refusing leaves nothing behind)
        for _ in range(2):
            with pytest.raises(StoreBusyError, match="in use"):
                sweep(FIG6, W0=[2.2, 2.6, 3.0, 3.4, 3.8, 4.2], lam=[1.8, 2.2], revolutions=60,
                      chunk_size=1, store=store, **QUIET)
        out, err = first.communicate(timeout=120)
    finally:
        if first.poll() is None:
            first.kill()
            first.wait()
    assert first.returncode == 0, err
    assert out.split() == ["finished", "12"]
    # released: the store can be opened again, and it is complete
    again = sweep(FIG6, W0=[2.2, 2.6, 3.0, 3.4, 3.8, 4.2], lam=[1.8, 2.2], revolutions=60,
                  chunk_size=1, store=store, **QUIET)
    assert again.stats["cells_loaded"] == 12


def _small(store, **kw):
    return sweep(FIG6, W0=[1.5, 3.0, 3.6], revolutions=5, chunk_size=1, store=store,
                 **dict(QUIET, **kw))


def test_a_directory_in_place_of_a_chunk_is_refused_before_any_work(tmp_path):
    store = tmp_path / "s"
    _small(store)
    chunk = store / "chunk-000001.npz"
    chunk.unlink()
    chunk.mkdir()

    class NoWork(SerialExecutor):
        def submit(self, fn, *a, **k):
            raise AssertionError("work was submitted")

    with pytest.raises(StoreError, match="chunk-000001.npz.*not a regular file"):
        _small(store, executor=NoWork())
    assert chunk.is_dir()


@pytest.mark.parametrize("damage", ["flip", "truncate", "pickle", "missing_field"])
def test_a_damaged_chunk_is_recomputed_with_a_warning(tmp_path, damage):
    store = tmp_path / "s"
    reference = _small(store)
    chunk = store / "chunk-000001.npz"
    if damage == "flip":          # same archive, one record changed: only the checksum sees it
        with np.load(chunk) as z:
            arrays = {k: z[k] for k in z.files}
        arrays["std_dphi"] = arrays["std_dphi"] + 1.0
        np.savez(chunk, **arrays)
    elif damage == "truncate":
        chunk.write_bytes(chunk.read_bytes()[:100])
    elif damage == "pickle":
        np.savez(chunk, _key=np.array([object()], dtype=object))
    else:
        with np.load(chunk) as z:
            arrays = {k: z[k] for k in z.files if k != "steps"}
        np.savez(chunk, **arrays)
    with pytest.warns(RuntimeWarning, match="recomputed") as record:
        again = _small(store)
    assert again.equals(reference) and again.stats["cells_computed"] == 1
    assert all("allow_pickle" not in str(w.message) for w in record)


def test_a_corrupt_manifest_is_refused_clearly(tmp_path):
    store = tmp_path / "s"
    _small(store)
    (store / "manifest.json").write_text("[1, 2]")
    with pytest.raises(StoreError, match="not a drillsim sweep store"):
        _small(store)
    (store / "manifest.json").write_text("{not json")
    with pytest.raises(StoreError, match="cannot read"):
        _small(store)


def test_an_old_store_is_refused_with_its_version(tmp_path):
    store = tmp_path / "s"
    _small(store)
    manifest = json.loads((store / "manifest.json").read_text())
    manifest["format_version"] = 1
    (store / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(StoreError, match="format version 1"):
        _small(store)


# -- SweepResult.load of foreign files ------------------------------------------------------

@pytest.mark.parametrize("content, word", [
    (None, "does not exist"),
    (b"hello", "not an .npz archive"),
    ("pickle", "Python objects"),
    ("npy", "single .npy"),
    ("other_npz", "not a saved drillsim sweep result"),
    ("no_axial", "data_axial is missing"),
    ("bad_base", "not a valid sweep result"),
])
def test_load_of_a_foreign_file_says_what_is_wrong(tmp_path, content, word):
    path = tmp_path / "x.npz"
    if content == "pickle":
        np.savez(path, _meta=np.array([{"a": 1}], dtype=object))
    elif content == "npy":
        np.save(tmp_path / "x.npy", np.arange(3))
        (tmp_path / "x.npy").rename(path)
    elif content == "other_npz":
        np.savez(path, a=np.arange(3))
    elif content in ("no_axial", "bad_base"):
        res = sweep(FIG6, W0=[1.5], revolutions=5, **QUIET)
        res.save(path)
        with np.load(path) as z:
            arrays = {k: z[k] for k in z.files}
        if content == "no_axial":
            del arrays["data_axial"]
        else:
            meta = json.loads(str(arrays["_meta"]))
            meta["base"]["psi"] = -1
            arrays["_meta"] = np.array(json.dumps(meta))
        np.savez(path, **arrays)
    elif content is not None:
        path.write_bytes(content)
    with pytest.raises(ValueError, match=word) as info:
        SweepResult.load(path)
    assert "allow_pickle" not in str(info.value)


# -- the start axis --------------------------------------------------------------------------

STARTS = {"near_equilibrium": 1e-3, "nearly_stopped": -0.95}


@pytest.fixture(scope="module")
def with_starts():
    return sweep(FIG6, W0=[1.5, 3.0, 3.6], lam=[2.0, 2.4], revolutions=20, starts=STARTS,
                 chunk_size=4, **QUIET)


def test_starts_add_a_last_dimension_with_string_coordinates(with_starts):
    res = with_starts
    assert res.dims == ("W0", "lam", "start") and res.shape == (3, 2, 2)
    assert list(res.coords["start"]) == list(STARTS) and res.starts == STARTS
    assert res.param_dims == ("W0", "lam")
    assert res.params_at((1, 0, 1)) == res.params_at((1, 0)) == FIG6.replace(W0=3.0, lam=2.0)


def test_the_default_start_is_bit_identical_to_a_sweep_without_starts(with_starts):
    plain = sweep(FIG6, W0=[1.5, 3.0, 3.6], lam=[2.0, 2.4], revolutions=20, chunk_size=3,
                  **QUIET)
    near = with_starts.select(start="near_equilibrium")
    for name in FIELDS:
        assert np.array_equal(near.data[name], plain.data[name],
                              equal_nan=plain.data[name].dtype.kind == "f"), name


def test_each_start_is_the_run_from_its_kick(with_starts):
    p = FIG6.replace(W0=3.6, lam=2.4)
    rec = run_cell(p, map_dt(p), 20, 20 / 6, dphi0=-0.95 * p.omega0)
    cell = with_starts.select(W0=3.6, lam=2.4, start="nearly_stopped")
    for name, value in rec.items():
        got = cell.data[name][()]
        assert got == value or (np.isnan(got) and np.isnan(value)), name


def test_starts_differ_on_constructed_outcomes():
    codes = np.zeros((2, 3, 2), dtype=np.int8)
    codes[1, 2, 1] = 1                               # one point, one start differs
    data = {"axial": codes, "torsional": np.zeros_like(codes), "status": np.zeros_like(codes),
            "std_dphi": np.full((2, 3, 2), np.nan)}
    res = SweepResult(FIG6, ("W0", "lam", "start"), [[3.0, 4.0], [1.0, 2.0, 3.0], list(STARTS)],
                      data, starts=STARTS)
    differ = res.starts_differ()
    assert differ.shape == (2, 3) and differ.sum() == 1 and differ[1, 2]
    assert not res.starts_differ("torsional_regime").any()
    assert not res.starts_differ("std_dphi").any()      # NaN equal to NaN
    [point] = res.start_differences()
    assert point["params"] == {"W0": 4.0, "lam": 3.0}
    assert point["outcomes"]["nearly_stopped"]["axial_regime"] == "bouncing"
    assert point["outcomes"]["near_equilibrium"]["axial_regime"] == "not_drilling"


def test_starts_on_a_real_sweep(with_starts):
    differ = with_starts.starts_differ()
    assert differ.shape == (3, 2)
    assert not differ[0].any()                     # W0 = 1.5 <= lam: nothing is integrated
    listed = with_starts.start_differences()
    assert len(listed) == int(differ.sum())


def test_starts_survive_save_load_and_xarray(with_starts, tmp_path):
    back = SweepResult.load(with_starts.save(tmp_path / "m.npz"))
    assert back.equals(with_starts) and back.starts == STARTS
    xr = pytest.importorskip("xarray")
    ds = with_starts.to_xarray()
    assert list(ds["start"].values) == list(STARTS)
    assert list(ds["start_kick"].values) == list(STARTS.values())
    assert ds["axial_regime"].sel(W0=1.5, lam=2.0, start="nearly_stopped").item() == \
        "not_drilling"
    assert isinstance(ds, xr.Dataset)


def test_plot_needs_the_start_fixed(with_starts):
    pytest.importorskip("matplotlib")
    with pytest.raises(ValueError, match="fix the start"):
        with_starts.plot()
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    assert with_starts.plot(start="nearly_stopped", ax=ax) is fig     # drawn in the given axes
    assert ax.get_xlabel() and ax.get_ylabel()


@pytest.mark.parametrize("starts, word", [
    ([1e-3], "mapping"), ({}, "at least one"), ({"": 0.0}, "non-empty"), ({1: 0.0}, "strings"),
    ({"a": -1.5}, "-1"), ({"a": float("nan")}, "finite"), ({"a": "0.1"}, "real number"),
    ({"a": True}, "real number"),
])
def test_bad_starts_are_refused_before_any_work(starts, word):
    with pytest.raises(ValueError, match=word):
        sweep(FIG6, W0=[3.0], starts=starts, **QUIET)


def test_a_store_with_starts_is_not_a_store_without(tmp_path):
    _small(tmp_path / "s")
    with pytest.raises(StoreError, match="starts"):
        _small(tmp_path / "s", starts=STARTS)


# -- the package, progress, scales -----------------------------------------------------------

def test_drillsim_sweep_is_the_function_and_drillsim_sweeps_its_package():
    import importlib
    import inspect
    import types

    import drillsim.sweeps as package

    # an ordinary function and an ordinary module: no module made callable
    assert isinstance(drillsim.sweep, types.FunctionType) and drillsim.sweep is sweep
    assert type(package) is types.ModuleType and package is drillsim.sweeps
    assert package.sweep is drillsim.sweep and package.SerialExecutor is SerialExecutor
    assert "starts" in inspect.signature(drillsim.sweep).parameters
    # importing a submodule does not rebind the function's name
    importlib.import_module("drillsim.sweeps.engine")
    assert drillsim.sweep is sweep
    a = drillsim.sweep(FIG6, W0=[1.5, 3.0], revolutions=5, **QUIET)
    b = package.sweep(FIG6, W0=[1.5, 3.0], revolutions=5, **QUIET)
    a.stats = b.stats = {}
    assert a.equals(b)


def test_progress_uses_tqdm_where_installed(capsys):
    pytest.importorskip("tqdm")
    sweep(FIG6, W0=[1.5, 3.0], revolutions=5, executor=SerialExecutor())
    err = capsys.readouterr().err
    assert "sweep" in err and "2/2" in err and "cell" in err


def test_progress_goes_through_a_tqdm_bar(monkeypatch, capsys):
    # issue 12: in a notebook the plain line was a pink stderr block every 5 s; a tqdm bar
    # is the widget there (drillsim._progress chooses it; the test above cannot tell the
    # bar from the plain line)
    from drillsim import _progress

    bars = []

    class Bar:
        def __init__(self, total, initial, **kwargs):
            self.total, self.n, self.kwargs, self.closed = total, initial, kwargs, False
            bars.append(self)

        def update(self, n):
            self.n += n

        def close(self):
            self.closed = True

    monkeypatch.setattr(_progress, "_bar_class", lambda: Bar)
    sweep(FIG6, W0=[1.5, 3.0], revolutions=5, executor=SerialExecutor())
    [bar] = bars
    assert (bar.total, bar.n, bar.closed) == (2, 2, True)
    assert bar.kwargs["unit"] == "cells"
    assert capsys.readouterr().err == ""                  # no plain line beside the bar


def test_progress_is_a_plain_line_without_tqdm(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "tqdm.std", None)        # import fails
    sweep(FIG6, W0=[1.5, 3.0], revolutions=5, executor=SerialExecutor())
    err = capsys.readouterr().err
    assert "sweep: 2/2 cells (100.0%)" in err and "cells/s" in err


def _scaled():
    from drillsim.params import PhysicalScales

    return FIG6.replace(scales=PhysicalScales(time=0.42, length=1e-3, force=2e4, torque=500.0))


def test_scales_travel_through_the_sweep_save_load_and_xarray(tmp_path):
    base = _scaled()
    res = sweep(base, W0=[1.5, 3.0], revolutions=5, store=tmp_path / "s", **QUIET)
    assert res.base.scales == base.scales
    assert res.select(W0=3.0).base.scales == base.scales
    back = SweepResult.load(res.save(tmp_path / "m.npz"))
    assert back.base.scales == base.scales
    manifest = json.loads((tmp_path / "s" / "manifest.json").read_text())
    assert manifest["info"]["scales"]["time"] == 0.42
    # the scales change no record: the same store serves the base without them
    plain = sweep(FIG6, W0=[1.5, 3.0], revolutions=5, store=tmp_path / "s", **QUIET)
    assert plain.stats["cells_loaded"] == 2
    xr = pytest.importorskip("xarray")
    ds = res.to_xarray()
    assert ds.attrs["scales_time"] == 0.42 and ds.attrs["base_psi"] == 63.1
    assert isinstance(ds, xr.Dataset)


def test_to_xarray_writes_netcdf(tmp_path):
    xr = pytest.importorskip("xarray")
    res = sweep(_scaled(), W0=[1.5, 3.0], revolutions=5, starts=STARTS, **QUIET)
    path = tmp_path / "m.nc"
    try:
        res.to_xarray().to_netcdf(path)
    except ValueError as exc:       # no netCDF engine installed (netCDF4, h5netcdf or scipy)
        pytest.skip(str(exc))
    with xr.open_dataset(path) as back:
        assert list(back["axial_regime"].sel(start="near_equilibrium").values) == \
            list(res.select(start="near_equilibrium").axial_regime)
        assert back.attrs["scales_torque"] == 500.0


@pytest.mark.parametrize("fixed, word", [
    (dict(W0=float("nan")), "finite"), (dict(W0="3"), "real number"), (dict(psi=3.0), "psi"),
])
def test_select_validates(fixed, word):
    res = sweep(FIG6, W0=[1.5, 3.0], revolutions=5, **QUIET)
    with pytest.raises(ValueError, match=word):
        res.select(**fixed)


def test_user_callables_exceptions_propagate_unchanged():
    def bad_dt(params):
        raise KeyError("mine")

    with pytest.raises(KeyError, match="mine"):
        sweep(FIG6, W0=[3.0], dt=bad_dt, **QUIET)

    def bad_progress(info):
        raise LookupError("progress")

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(LookupError, match="progress"):
            sweep(FIG6, W0=[3.0], revolutions=5, executor=SerialExecutor(),
                  progress=bad_progress)
