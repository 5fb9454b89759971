"""Results as data (drillsim.export): netCDF round trips, data frames, CSV, field units,
the notebook view and the standard plot, for the full, the reduced and the fast runs."""

import csv
import html
import math
import pathlib
import sys

import numpy as np
import pytest

import drillsim
from drillsim import axial, export, field, torsional
from drillsim.events import EventKind
from drillsim.field import bundled_rig_path

ROOT = pathlib.Path(__file__).resolve().parents[1]
RIG = field.load_rig(bundled_rig_path("pdc-8.5in-5in-dp"))
P_FIELD = RIG.params(rpm=60, wob_kn=25)

DIMENSIONLESS = ["u", "du", "phi", "dphi", "tau_n", "g", "delta", "wob", "torque"]
PHYSICAL = {"bit_speed": "rpm", "rate_of_penetration": "m h-1", "weight_on_bit": "kN",
            "torque_on_bit": "kN m", "depth_of_cut": "mm"}


def _engines():
    """The netCDF engines xarray can write with here (scipy's netCDF3 always, with scipy)."""
    found = []
    for engine, module in (("netcdf4", "netCDF4"), ("h5netcdf", "h5netcdf"), ("scipy", "scipy")):
        try:
            __import__(module)
            if engine == "h5netcdf":
                __import__("h5py")
        except ImportError:
            continue
        found.append(engine)
    return found


@pytest.fixture(scope="module")
def run():
    # a fixed step: the test compares sampled averages (a trapezoid rule on every step)
    # with the integrator's integrals, which agree to the step's order
    return drillsim.simulate(P_FIELD, 40.0, dt=drillsim.default_dt(P_FIELD))


@pytest.fixture(scope="module")
def reduced():
    return torsional.simulate(P_FIELD, 60.0)


@pytest.fixture(scope="module")
def fast():
    return axial.simulate_fast(6.8, 0.063, 6.8, 0.5, 120.0)


def _random_params(seed):
    rng = np.random.default_rng(seed)
    lam = rng.uniform(0.5, 5.0)
    return drillsim.Params(n=int(rng.integers(1, 9)), psi=rng.uniform(20, 200),
                           beta=rng.uniform(0.0, 1.2), lam=lam,
                           W0=lam * rng.uniform(1.05, 2.6), omega0=rng.uniform(0.5, 12))


# -- netCDF ------------------------------------------------------------------------------

@pytest.mark.parametrize("engine", _engines())
def test_a_run_round_trips_through_a_netcdf_file(run, engine, tmp_path):
    xr = pytest.importorskip("xarray")
    ds = run.to_xarray()
    path = tmp_path / f"run-{engine}.nc"
    ds.to_netcdf(path, engine=engine)
    with xr.open_dataset(path, engine=engine) as back:
        back.load()
    assert back.identical(ds)
    for name in DIMENSIONLESS + ["mode"]:
        assert np.array_equal(back[name].values, getattr(run, name))
    assert np.array_equal(back["t"].values, run.t)
    assert back["mode"].dtype == np.int8 and back["time"].dtype == np.float64
    # the parameters with their scales, and the events, read back exactly
    params = export.params_from_dataset(back)
    assert params == run.params and params.scales == run.params.scales
    events = export.events_from_dataset(back)
    assert events == run.events and all(isinstance(e.kind, EventKind) for e in events)
    # the summary: every figure, None left out, a bool as 0/1
    summary = run.summary()
    for key, value in summary.items():
        name = f"summary_{key}"
        if value is None:
            assert name not in back.attrs
        else:
            assert back.attrs[name] == (int(value) if isinstance(value, bool) else value), key
    assert back.attrs["drillsim_version"] == drillsim.__version__
    assert (back.attrs["model"], back.attrs["status"], back.attrs["message"]) == \
        (run.model, run.status, run.message)
    assert back.attrs["dt"] == run.dt and back.attrs["t_final"] == run.t_final
    for kind, count in run.stats.counts.items():
        assert back.attrs[f"event_count_{kind}"] == count


@pytest.mark.parametrize("case", ["fig11_bouncing", "fig14b", "random-1", "random-2",
                                  "random-3"])
def test_round_trips_on_other_runs(case, tmp_path):
    """Bouncing, decaying, and random draws of the six groups (no scales): same identity."""
    xr = pytest.importorskip("xarray")
    p = (drillsim.Params.preset(case) if not case.startswith("random")
         else _random_params(int(case[-1])))
    r = drillsim.simulate(p, 15.0, record_every=3)
    ds = r.to_xarray()
    assert "time" not in ds.coords and not any(n in ds for n in PHYSICAL)
    assert not any(k.startswith(("scales_", "field_")) for k in ds.attrs)
    for engine in _engines():
        ds.to_netcdf(tmp_path / f"r-{engine}.nc", engine=engine)
        with xr.open_dataset(tmp_path / f"r-{engine}.nc", engine=engine) as back:
            assert back.identical(ds), engine
            assert export.params_from_dataset(back) == p
            assert export.params_from_dataset(back).scales is None
            assert export.events_from_dataset(back) == r.events
    if r.bounced:
        assert ds.attrs["summary_t_bounce"] == r.t_bounce and ds.attrs["summary_bounced"] == 1


def test_the_dataset_says_what_each_variable_is(run):
    pytest.importorskip("xarray")
    ds = run.to_xarray()
    assert ds.attrs["Conventions"].startswith("CF-")
    assert list(ds["t"].dims) == ["t"] and ds["t"].attrs["units"] == "1"
    assert ds["time"].attrs["units"] == "s"
    assert ds["time"].values == pytest.approx(run.t * P_FIELD.scales.time, rel=1e-14)
    for name in DIMENSIONLESS:
        assert ds[name].attrs["units"] == "1" and ds[name].attrs["long_name"]
    for name, units in PHYSICAL.items():
        assert ds[name].attrs["units"] == units and ds[name].dims == ("t",)
    mode = ds["mode"]
    meanings = mode.attrs["flag_meanings"].split()
    assert list(mode.attrs["flag_values"]) == [0, 1, 2, 3]
    assert meanings == ["slip_down", "slip_up", "axial_stick", "torsional_stick"]
    values = list(mode.attrs["flag_values"])
    assert [meanings[values.index(v)] for v in mode.values] == run.mode_names()
    assert ds["event_t"].dims == ("event",) and ds.sizes["event"] == len(run.events)
    for key, value in P_FIELD.as_dict(scales=False).items():
        assert ds.attrs[f"param_{key}"] == value
    assert ds.attrs["scales_radius"] == P_FIELD.scales.radius
    f = run.to_physical().summary
    assert ds.attrs["field_rop_m_per_h"] == f.rop_m_per_h
    assert ds.attrs["field_bounced"] == 0


def test_units_are_udunits_and_convert_to_si(run):
    """Each unit string parses in UDUNITS-2 (the CF conventions' units) to the SI value."""
    cf_units = pytest.importorskip("cf_units")
    pytest.importorskip("xarray")
    ds = run.to_xarray()
    si = {"bit_speed": "rad s-1", "rate_of_penetration": "m s-1", "weight_on_bit": "N",
          "torque_on_bit": "N m", "depth_of_cut": "m", "time": "s"}
    s = P_FIELD.scales
    per_si = {"bit_speed": 1 / s.time, "rate_of_penetration": s.length / s.time,
              "weight_on_bit": s.force, "torque_on_bit": s.torque, "depth_of_cut": s.length,
              "time": s.time}
    raw = {"bit_speed": P_FIELD.omega0 + run.dphi, "rate_of_penetration": P_FIELD.v0 + run.du,
           "weight_on_bit": run.wob, "torque_on_bit": run.torque, "depth_of_cut": run.delta,
           "time": run.t}
    for name, target in si.items():
        unit = cf_units.Unit(ds[name].attrs["units"])
        converted = unit.convert(ds[name].values, target)
        assert converted == pytest.approx(raw[name] * per_si[name], rel=1e-12), name


def test_an_empty_run_exports_and_says_why(tmp_path):
    """A bit that does not drill: zero samples, zero events, its status and message kept."""
    xr = pytest.importorskip("xarray")
    r = drillsim.simulate(P_FIELD.replace(W0=1.0), 5.0)
    ds = r.to_xarray()
    assert ds.sizes["t"] == 0 and ds.sizes["event"] == 0
    assert ds.attrs["status"] == "not_drilling" and "not drilling" in ds.attrs["message"]
    assert ds.attrs["field_drilling"] == 0 and ds.attrs["field_mse_mpa"] == math.inf
    for engine in _engines():      # (scipy's file is read back by scipy: see drillsim.export)
        ds.to_netcdf(tmp_path / f"empty-{engine}.nc", engine=engine)
        with xr.open_dataset(tmp_path / f"empty-{engine}.nc", engine=engine) as back:
            assert back.identical(ds), engine


def test_the_reduced_model_leaves_out_what_it_does_not_model(reduced, tmp_path):
    xr = pytest.importorskip("xarray")
    ds = reduced.to_xarray()
    assert "u" not in ds and "du" not in ds and "rate_of_penetration" not in ds
    assert {"phi", "dphi", "g", "torque", "bit_speed", "torque_on_bit"} <= set(ds.data_vars)
    assert ds.attrs["model"] == "reduced" and "summary_axial_stick_fraction" not in ds.attrs
    assert ds["mode"].attrs["flag_meanings"] == "turning torsional_stick"
    assert list(ds["mode"].attrs["flag_values"]) == [0, 3]
    assert set(np.unique(ds["mode"].values)) <= {0, 3}
    assert np.isinf(ds["tau_n"].values).any()            # the delay (5.5) in stick
    assert ds.sizes["event"] == len(reduced.events) > 0
    ds.to_netcdf(tmp_path / "reduced.nc")
    with xr.open_dataset(tmp_path / "reduced.nc") as back:
        assert back.identical(ds)
        assert export.events_from_dataset(back) == reduced.events


def test_the_fast_subsystem_has_its_own_variables(fast, tmp_path):
    xr = pytest.importorskip("xarray")
    ds = fast.to_xarray()
    assert list(ds.dims) == ["s", "event"]
    assert set(ds.data_vars) == {"w1", "w2", "friction", "mode", "event_t", "event_kind"}
    for name in ("s", "w1", "w2", "friction"):
        assert np.array_equal(ds[name].values, getattr(fast, name))
    assert (ds.attrs["tb_n"], ds.attrs["vb0"], ds.attrs["tb_n0"], ds.attrs["lam_n"]) == \
        pytest.approx((6.8, 0.063, 6.8, 0.5), rel=1e-14)
    assert ds.attrs["mean_friction"] == fast.mean_friction() and ds.attrs["model"] == "fast"
    assert ds["mode"].attrs["flag_meanings"] == "slip_down slip_up axial_stick"
    ds.to_netcdf(tmp_path / "fast.nc")
    with xr.open_dataset(tmp_path / "fast.nc") as back:
        assert back.identical(ds)
        assert export.events_from_dataset(back) == fast.events
        with pytest.raises(ValueError, match="tb_n, vb0, tb_n0, lam_n instead"):
            export.params_from_dataset(back)


def test_reading_a_foreign_dataset_says_so():
    xr = pytest.importorskip("xarray")
    other = xr.Dataset({"a": ("x", [1.0])})
    with pytest.raises(ValueError, match="not a drillsim run's dataset"):
        export.params_from_dataset(other)
    with pytest.raises(ValueError, match="no 'event_t' variable"):
        export.events_from_dataset(other)


# -- pandas and CSV -------------------------------------------------------------------------

def test_the_dataframe_has_one_column_per_quantity(run):
    pd = pytest.importorskip("pandas")
    df = run.to_dataframe()
    assert df.index.name == "t" and np.array_equal(df.index.values, run.t)
    assert list(df.columns) == ["time"] + DIMENSIONLESS + ["mode"] + list(PHYSICAL)
    for name in DIMENSIONLESS:
        assert np.array_equal(df[name].values, getattr(run, name))
    assert isinstance(df["mode"].dtype, pd.CategoricalDtype)
    assert list(df["mode"].cat.categories) == ["slip_down", "slip_up", "axial_stick",
                                               "torsional_stick"]
    assert list(df["mode"].astype(str)) == run.mode_names()
    assert df.attrs["units"]["bit_speed"] == "rpm" and df.attrs["units"]["t"] == "1"
    assert df.attrs["summary_std_dphi"] == run.summary()["std_dphi"]
    # the same numbers as the dataset
    xr = pytest.importorskip("xarray")
    ds = run.to_xarray()
    for name in PHYSICAL:
        assert np.array_equal(df[name].values, ds[name].values)
    assert isinstance(ds, xr.Dataset)


def test_the_reduced_and_the_fast_dataframes(reduced, fast):
    pytest.importorskip("pandas")
    df = reduced.to_dataframe()
    assert "u" not in df and "du" not in df and "rate_of_penetration" not in df
    assert set(df["mode"].astype(str)) <= {"turning", "torsional_stick"}
    df = fast.to_dataframe()
    assert df.index.name == "s" and list(df.columns) == ["w1", "w2", "friction", "mode"]


@pytest.mark.parametrize("module, method", [("xarray", "to_xarray"),
                                            ("pandas", "to_dataframe")])
def test_without_the_optional_package_the_error_names_the_extra(module, method, run, fast,
                                                                monkeypatch):
    monkeypatch.setitem(sys.modules, module, None)
    for obj in (run, fast):
        with pytest.raises(ImportError, match=r"drillsim\[xarray\]") as info:
            getattr(obj, method)()
        assert module in str(info.value)


def test_csv_holds_the_time_series_at_full_precision(run, tmp_path):
    path = export.write_csv(run, tmp_path / "run.csv")
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    assert header[:3] == ["t", "time [s]", "u"]
    assert "bit_speed [rpm]" in header and "rate_of_penetration [m h-1]" in header
    assert len(body) == run.t.size
    column = {name: [row[i] for row in body] for i, name in enumerate(header)}
    assert np.array_equal(np.array(column["dphi"], dtype=float), run.dphi)
    assert np.array_equal(np.array(column["t"], dtype=float), run.t)
    assert column["mode"] == run.mode_names()
    assert [p.name for p in tmp_path.iterdir()] == ["run.csv"]      # no temporary left


# -- field units ---------------------------------------------------------------------------

def test_to_physical_is_the_field_layers_conversion_of_the_exact_averages(run):
    phys = run.to_physical()
    s = run.summary()
    T = run.t_final - run.t_start
    mean_speed = P_FIELD.omega0 + (run.final_state[2] - run.phi[0]) / T
    expected = field.field_results(
        P_FIELD, mean_axial_speed=s["mean_axial_speed"], mean_bit_speed=mean_speed,
        mean_wob=s["mean_weight_on_bit"], mean_torque=s["mean_torque_on_bit"], duration=T,
        torsional_stick_fraction=s["torsional_stick_fraction"],
        severity=(s["max_dphi"] - s["min_dphi"]) / (2 * mean_speed))
    assert phys.summary == expected
    # against the field layer's sampled averages: the speeds are exact in both, the forces
    # are a trapezoid rule on the samples (every step recorded) against the integrals
    sampled = field.result_in_field_units(run)
    for key in ("rpm", "wob_kn", "bit_speed_rpm", "rop_m_per_h", "depth_of_cut_mm",
                "duration_s", "torsional_stick_fraction"):
        assert getattr(phys.summary, key) == pytest.approx(getattr(sampled, key), rel=1e-12)
    for key in ("mean_wob_kn", "mean_torque_kn_m", "mse_mpa"):
        assert getattr(phys.summary, key) == pytest.approx(getattr(sampled, key), rel=1e-4)
    # a window: the field layer's own function
    assert run.to_physical(start=20.0).summary == field.result_in_field_units(run, 20.0)


def test_to_physical_arrays_by_hand_from_the_rig():
    """The scales from the rig's C, I, a, eps and zeta (section 2, below (2.13)), applied
    by hand; and at the exact equilibrium the cutting laws (2.9) in field units."""
    C, I = RIG.stiffness, RIG.inertia
    a, eps, zeta = RIG.bit.radius, RIG.rock.specific_energy, RIG.rock.zeta
    time, length, force = math.sqrt(I / C), 2 * C / (eps * a * a), 2 * zeta * C / a
    r = drillsim.simulate(P_FIELD, 30.0, record_every=7)
    phys = r.to_physical()
    p = P_FIELD
    assert phys.time_s == pytest.approx(r.t * time, rel=1e-12)
    assert phys.bit_speed_rpm == pytest.approx((p.omega0 + r.dphi) / time * 60 / (2 * math.pi),
                                               rel=1e-12)
    assert phys.rop_m_per_h == pytest.approx((p.v0 + r.du) * length / time * 3600, rel=1e-12,
                                             abs=1e-12)
    assert phys.wob_kn == pytest.approx(r.wob * force / 1e3, rel=1e-12)
    assert phys.torque_kn_m == pytest.approx(r.torque * C / 1e3, rel=1e-12)
    assert phys.depth_of_cut_mm == pytest.approx(r.delta * length * 1e3, rel=1e-12)
    assert phys.summary.rop_m_per_h == pytest.approx(
        r.summary()["mean_axial_speed"] * length / time * 3600, rel=1e-12)

    still = drillsim.simulate(p, 10.0, state0=(0.0, 0.0, 0.0, 0.0)).to_physical()
    depth = (25e3 - RIG.bit.wearflat_force) / (a * zeta * eps)         # m per revolution
    assert still.depth_of_cut_mm == pytest.approx(np.full(still.time_s.size, depth * 1e3),
                                                  rel=1e-12)
    assert still.rop_m_per_h == pytest.approx(depth * 60 * 60, rel=1e-12)
    assert still.bit_speed_rpm == pytest.approx(60.0, rel=1e-12)
    assert still.wob_kn == pytest.approx(25.0, rel=1e-12)
    assert still.summary.severity == 0.0 and still.summary.rop_m_per_h == pytest.approx(
        depth * 3600, rel=1e-12)


def test_to_physical_without_scales_says_how_to_get_them():
    r = drillsim.simulate(drillsim.Params.preset("fig11"), 2.0)
    with pytest.raises(ValueError, match=r"params.scales is None.*load_rig.*from_physical"):
        r.to_physical()
    pytest.importorskip("matplotlib")
    with pytest.raises(ValueError, match="params.scales is None"):
        r.plot(field=True)


def test_to_physical_of_the_reduced_model_has_no_axial_figures(reduced):
    phys = reduced.to_physical()
    assert phys.summary is None and phys.rop_m_per_h is None
    assert phys.bit_speed_rpm == pytest.approx(
        P_FIELD.scales.rpm(P_FIELD.omega0 + reduced.dphi), rel=1e-14)
    with pytest.raises(ValueError, match="for a model with the bit.s law"):
        reduced.to_physical(start=10.0)


def test_to_physical_of_a_run_that_did_not_drill():
    r = drillsim.simulate(P_FIELD.replace(W0=1.0), 5.0)
    f = r.to_physical().summary
    assert f == field.result_in_field_units(r) and not f.drilling and f.mse_mpa == math.inf


# -- repr, html, plot -----------------------------------------------------------------------

def test_the_notebook_view_is_a_small_table(run):
    page = run._repr_html_()
    assert page.startswith("<table") and page.endswith("</table>")
    cells = html.unescape(page)
    s = run.summary()
    for text in ("full", "finished", f"[0, {run.t_final:g}]", f"{run.dt:.4g}", str(run.t.size),
                 f"axial_stick {run.stats.counts['axial_stick']}",
                 f"torsional_stick {run.stats.counts['torsional_stick']}",
                 f"{s['std_dphi']:.6g}", f"{s['torsional_stick_fraction']:.6g}",
                 "in field units", "rate of penetration",
                 f"{run.to_physical().summary.rop_m_per_h:.4g} m/h"):
        assert text in cells, text
    assert "t_bounce" not in cells                        # a figure that is None is not shown


def test_the_notebook_view_of_the_other_runs(reduced, fast):
    plain = drillsim.simulate(drillsim.Params.preset("fig11_bouncing"), 10.0)
    cells = html.unescape(plain._repr_html_())
    assert "bounced" in cells and f"{plain.t_bounce:.6g}" in cells
    assert "in field units" not in cells
    cells = html.unescape(reduced._repr_html_())
    assert "reduced" in cells and "axial_stick_fraction" not in cells
    cells = html.unescape(fast._repr_html_())
    assert "FastResult" in cells and "tb_n" in cells and "mean friction" in cells
    assert repr(fast).startswith("FastResult(status='finished', s=[0, 120]")
    assert len(repr(fast)) < 120 and len(repr(plain)) < 140


def test_plot_returns_the_standard_panel(run, reduced, fast):
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    fig = run.plot()
    assert isinstance(fig, Figure) and len(fig.axes) == 3
    # u' over 100 tau is drawn as its range and mean over bins (issue 23), and says so
    assert [ax.get_ylabel() for ax in fig.axes] == ["$\\dot u$\n(range, mean)", r"$\dot\varphi$",
                                                    r"$\tau_n$"]
    fig = run.plot(field=True)
    assert fig.axes[-1].get_xlabel() == "time (s)"
    assert fig.axes[1].get_lines()[0].get_ydata() == pytest.approx(run.to_physical().bit_speed_rpm)
    assert len(run.plot(["mode"]).axes) == 1
    assert [ax.get_ylabel() for ax in reduced.plot().axes] == [
        r"$\dot\varphi$", r"$\langle g\rangle$", "torque on bit"]
    assert [ax.get_ylabel() for ax in fast.plot().axes] == [r"$w_2$", r"$w_1$",
                                                            r"$\lambda_n \bar g$"]
    with pytest.raises(ValueError, match="'du'.*reduced run has"):
        reduced.plot(["du"])
    with pytest.raises(ValueError, match="'nope'"):
        run.plot(["nope"])



def test_the_docstring_examples_run():
    import doctest

    pytest.importorskip("xarray")
    result = doctest.testmod(export, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
