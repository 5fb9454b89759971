"""Sweeps: grid validation, the regime rules (constructed and real runs), the result object.

The store, the executors and the kill test are in ``test_sweep_parallel.py``.
"""

import math

import numpy as np
import pytest

import drillsim
from drillsim import Params
from drillsim import maps
from drillsim.sweeps import (AXIAL_REGIMES, TORSIONAL_REGIMES, FIELDS, SerialExecutor, SweepResult,
                             SweepProgress, classify_axial, classify_torsional, map_dt, run_cell,
                             sweep)
from drillsim.sweeps.classify import rms_ratio
from drillsim.sweeps.grid import default_chunk_size, make_chunks

FIG6 = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)


def cell(params, revolutions=300, transient=50):
    rec = run_cell(params, map_dt(params), revolutions, transient)
    return AXIAL_REGIMES[rec["axial"]], TORSIONAL_REGIMES[rec["torsional"]], rec


# -- the rules on constructed inputs ------------------------------------------------

class TestAxialRules:
    def test_not_drilling_first(self):
        assert classify_axial(drilling=False, status="bounced") == "not_drilling"
        assert classify_axial(drilling=True, status="not_drilling") == "not_drilling"

    def test_bouncing_wins_over_events(self):
        ev = [(1.0, "axial_stick")]
        assert classify_axial(drilling=True, status="bounced", window_events=ev) == "bouncing"

    def test_failed_is_kept_apart(self):
        assert classify_axial(drilling=True, status="failed") == "failed"

    @pytest.mark.parametrize("kind", ["axial_stick", "slip_up"])
    def test_stick_or_contact_loss_event_means_limit_cycle(self, kind):
        assert classify_axial(drilling=True, status="finished",
                              window_events=[(3.0, kind)]) == "limit_cycle"

    def test_other_events_do_not_count(self):
        ev = [(1.0, "slip_down"), (2.0, "torsional_slip")]
        assert classify_axial(drilling=True, status="finished", window_events=ev) == "equilibrium"

    def test_stick_time_or_friction_means_limit_cycle(self):
        assert classify_axial(drilling=True, status="finished",
                              axial_stick_fraction=1e-9) == "limit_cycle"
        assert classify_axial(drilling=True, status="finished",
                              mean_lambda_n_g=1e-9) == "limit_cycle"

    def test_nothing_means_equilibrium(self):
        assert classify_axial(drilling=True, status="finished") == "equilibrium"

    def test_unknown_status(self):
        with pytest.raises(ValueError, match="status"):
            classify_axial(drilling=True, status="weird")


class TestTorsionalRules:
    @pytest.mark.parametrize("axial", ["not_drilling", "bouncing", "failed"])
    def test_none_without_a_drilling_run(self, axial):
        assert classify_torsional(axial=axial, torsional_stick_fraction=0.5) == "none"

    def test_stick_means_stick_slip(self):
        assert classify_torsional(axial="limit_cycle", window_events=[(1.0, "torsional_stick")],
                                  rms_first=1, rms_second=1) == "stick_slip"
        assert classify_torsional(axial="equilibrium", torsional_stick_fraction=0.01,
                                  rms_first=1, rms_second=0.1) == "stick_slip"

    @pytest.mark.parametrize("axial", ["equilibrium", "limit_cycle"])
    def test_growth_beyond_tolerance(self, axial):
        assert classify_torsional(axial=axial, rms_first=1.0, rms_second=1.11) == "growing"

    def test_equilibrium_ratio_rule(self):
        f = lambda r: classify_torsional(axial="equilibrium", rms_first=1.0, rms_second=r)  # noqa
        assert f(0.89) == "stable"
        assert f(0.9) == "quasi_limit_cycle"     # r < 1 - tol is needed for "stable"
        assert f(1.0) == "quasi_limit_cycle"
        assert f(1.1) == "quasi_limit_cycle"

    def test_limit_cycle_ratio_rule(self):
        # a stationary rms is the axial ripple: stable
        f = lambda r: classify_torsional(axial="limit_cycle", rms_first=1.0, rms_second=r)  # noqa
        assert f(0.2) == "stable"
        assert f(1.0) == "stable"
        assert f(1.1) == "stable"

    def test_at_rest_is_stable(self):
        assert rms_ratio(0.0, 0.0) == 0.0
        assert rms_ratio(0.0, 1.0) == math.inf
        assert classify_torsional(axial="equilibrium") == "stable"

    def test_bad_inputs(self):
        with pytest.raises(ValueError, match="axial"):
            classify_torsional(axial="wobbly")
        with pytest.raises(ValueError, match="tolerance"):
            classify_torsional(axial="equilibrium", tolerance=1.5)
        with pytest.raises(ValueError, match="rms"):
            rms_ratio(float("nan"), 1.0)


# -- the rules on real runs whose regime is known --------------------------------------

class TestKnownCases:
    @pytest.mark.parametrize("W0, lam", [(2.0, 3.0), (3.0, 3.0), (0.0, 1.0)])
    def test_not_drilling(self, W0, lam):
        axial, torsional, rec = cell(FIG6.replace(W0=W0, lam=lam))
        assert (axial, torsional) == ("not_drilling", "none")
        assert rec["steps"] == 0 and rec["revolutions_reached"] == 0.0

    def test_equilibrium_above_omega_s(self):
        # omega0 = 10 > omega_s = 9.17, small kick: the axial equilibrium is stable (4.3);
        # the torsion is marginal there -- the quasi-limit cycle of Figure 15 (section 5.4).
        p = Params(n=6, psi=63.1, beta=0.276, lam=4.0, W0=7.44, omega0=10.0)
        assert p.omega0 > p.omega_s
        axial, torsional, rec = cell(p)
        assert axial == "equilibrium"
        assert torsional == "quasi_limit_cycle"
        assert rec["axial_events"] == 0 and rec["mean_lambda_n_g"] == 0.0
        assert 0.9 <= rec["rms_ratio"] <= 1.1
        assert rec["revolutions_reached"] == pytest.approx(300.0)

    def test_bouncing_far_above_two_lam(self):
        p = FIG6.replace(W0=8.0, lam=1.0)          # W0 / lam = 8
        axial, torsional, rec = cell(p)
        assert (axial, torsional) == ("bouncing", "none")
        assert 0 < rec["t_bounce"] < 20
        assert rec["t_final"] == rec["t_bounce"]
        assert 0 < rec["revolutions_reached"] < 50   # bounced in the transient
        assert math.isfinite(rec["std_dphi"])        # averaged over [0, t_bounce]

    def test_beta_above_one_torsion_stable(self):
        # Figure 14(b): n = 6, psi = 50, W0 - lam = 2, omega0 = 5, beta = 1.3 (lam = 3 here)
        p = Params(n=6, psi=50.0, beta=1.3, lam=3.0, W0=5.0, omega0=5.0)
        axial, torsional, rec = cell(p)
        assert (axial, torsional) == ("limit_cycle", "stable")
        assert rec["torsional_sticks"] == 0
        # the same with beta = 0.3, Figure 14(a): stick-slip
        axial, torsional, _ = cell(p.replace(beta=0.3))
        assert (axial, torsional) == ("limit_cycle", "stick_slip")

    def test_fig11_stick_slip(self):
        axial, torsional, rec = cell(Params.preset("fig11"))
        assert (axial, torsional) == ("limit_cycle", "stick_slip")
        assert rec["axial_stick_fraction"] > 0 and rec["torsional_stick_fraction"] > 0

    def test_growing_torsion(self):
        # W0 - lam = 0.2: weak velocity weakening, the oscillation grows but has not stuck yet
        p = FIG6.replace(lam=3.93, W0=4.14)
        axial, torsional, rec = cell(p)
        assert (axial, torsional) == ("limit_cycle", "growing")
        assert rec["rms_ratio"] > 2

    def test_window_split_matches_one_run(self):
        # the record's window figures are those of one run continued over the window (cutting
        # the window in halves cuts one step at the junction: a perturbation of O(dt^5))
        p = Params.preset("fig11")
        _, _, rec = cell(p, revolutions=60, transient=10)
        r = drillsim.simulate(p, dt=map_dt(p), revolutions=10, record_every=0)
        w = r.continue_to(revolutions=50, record_every=0).summary()
        assert rec["std_dphi"] == pytest.approx(w["std_dphi"], rel=1e-6)
        assert rec["mean_lambda_n_g"] == pytest.approx(w["mean_lambda_n_g"], rel=1e-6)


# -- grid, validation -------------------------------------------------------------------

class TestValidation:
    def run(self, **kw):
        class NoWork(SerialExecutor):
            def submit(self, fn, *a, **k):
                raise AssertionError("work was submitted before the arguments were validated")

        kw.setdefault("executor", NoWork())
        kw.setdefault("progress", False)
        return sweep(FIG6, **kw)

    @pytest.mark.parametrize("kw, word", [
        (dict(W0=[1, 2], zeta=[1]), "zeta"),
        (dict(W0=[]), "W0"),
        (dict(W0=[1.0, float("nan")]), "W0"),
        (dict(W0=[1.0, float("inf")]), "W0"),
        (dict(W0=[1.0, 1.0]), "duplicates"),
        (dict(W0="abc"), "W0"),
        (dict(n=[2.5]), "n"),
        (dict(lam=[-1.0]), "lam"),
        (dict(psi=[0.0]), "psi"),
        (dict(W0=[3.0], revolutions=0), "revolutions"),
        (dict(W0=[3.0], revolutions=-5), "revolutions"),
        (dict(W0=[3.0], revolutions=float("nan")), "revolutions"),
        (dict(W0=[3.0], revolutions=10, transient=10), "transient"),
        (dict(W0=[3.0], transient=-1), "transient"),
        (dict(W0=[3.0], dt=-0.1), "dt"),
        (dict(W0=[3.0], dt=1.0), "dt"),
        (dict(W0=[3.0], dt=lambda p: 10.0), "dt"),
        (dict(W0=[3.0], chunk_size=0), "chunk_size"),
        (dict(W0=[3.0], executor="pool"), "executor"),
        (dict(W0=[3.0], progress="yes"), "progress"),
        (dict(W0=[3.0], store=3), "store"),
        (dict(), "at least one parameter"),
    ])
    def test_rejected_before_any_work(self, kw, word):
        with pytest.raises(ValueError, match=word):
            self.run(**kw)

    def test_base_must_be_params(self):
        with pytest.raises(ValueError, match="base_params"):
            sweep({"n": 6}, W0=[1.0])

    def test_chunks(self):
        assert default_chunk_size(1) == 1
        assert default_chunk_size(10_000) == 40
        assert default_chunk_size(10**7) == 64
        chunks = make_chunks(10, 4)
        assert [(c.start, c.stop) for c in chunks] == [(0, 4), (4, 8), (8, 10)]


# -- the result ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def small():
    return sweep(FIG6, W0=[1.5, 3.0, 3.8, 8.0], lam=[1.0, 2.0, 4.0], revolutions=40,
                 executor=SerialExecutor(), progress=False)


class TestResult:
    def test_shape_and_labels(self, small):
        assert small.dims == ("W0", "lam") and small.shape == (4, 3)
        for name in FIELDS:
            assert getattr(small, name).shape == (4, 3)
        a = small.axial_regime
        assert a[0, 2] == "not_drilling" and a[3, 0] == "bouncing"  # W0=8, lam=1
        assert a[1, 1] == "limit_cycle"                            # W0=3, lam=2
        assert small.torsional_regime[0, 2] == "none"
        assert np.isnan(small.t_bounce[1, 1]) and small.t_bounce[3, 0] > 0
        assert small.params_at((3, 0)) == FIG6.replace(W0=8.0, lam=1.0)
        counts = small.counts()
        assert sum(counts["axial"].values()) == 12

    def test_cells_match_run_cell(self, small):
        p = small.params_at((1, 1))
        rec = run_cell(p, map_dt(p), 40, 40 / 6)
        for name, value in rec.items():
            got = small.data[name][1, 1]
            assert got == value or (np.isnan(got) and np.isnan(value)), name

    def test_save_load_roundtrip(self, small, tmp_path):
        path = small.save(tmp_path / "m.npz")
        back = SweepResult.load(path)
        assert back.equals(small)
        assert back.attrs == small.attrs

    def test_to_xarray(self, small):
        xr = pytest.importorskip("xarray")
        ds = small.to_xarray()
        assert isinstance(ds, xr.Dataset)
        assert ds["axial_regime"].sel(W0=8.0, lam=1.0).item() == "bouncing"
        assert ds.attrs["base_psi"] == 63.1 and ds.attrs["revolutions"] == 40

    def test_plot(self, small):
        mpl = pytest.importorskip("matplotlib")
        mpl.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.figure import Figure
        fig = small.plot()
        assert isinstance(fig, Figure)
        ax = fig.axes[0]
        assert ax.get_xlabel() and ax.get_ylabel()
        small.plot("std_dphi", x="lam", y="W0")
        small.select(lam=2.0).plot("torsional_regime")     # one-dimensional
        with pytest.raises(ValueError, match="quantity"):
            small.plot("nope")
        plt.close("all")

    def test_select(self, small):
        sub = small.select(lam=2.0)
        assert sub.dims == ("W0",) and sub.base.lam == 2.0
        assert np.array_equal(sub.axial, small.axial[:, 1])
        with pytest.raises(ValueError, match="psi"):
            small.select(psi=3.0)


class TestProgress:
    def test_callable_receives_counts(self):
        seen = []
        sweep(FIG6, W0=[1.0, 3.0, 6.0], revolutions=10, chunk_size=1,
              executor=SerialExecutor(), progress=seen.append)
        assert [s.done for s in seen] == [1, 2, 3]
        assert all(isinstance(s, SweepProgress) and s.total == 3 for s in seen)
        assert seen[-1].eta == 0.0 and seen[-1].rate > 0

    def test_stderr_and_silence(self, capsys, monkeypatch):
        monkeypatch.setitem(__import__("sys").modules, "tqdm.std", None)    # the plain line
        sweep(FIG6, W0=[1.0, 3.0], revolutions=10, executor=SerialExecutor())
        err = capsys.readouterr().err
        assert "2/2 cells" in err and "cells/s" in err
        sweep(FIG6, W0=[1.0, 3.0], revolutions=10, executor=SerialExecutor(), progress=False)
        assert capsys.readouterr().err == ""


# -- the figures' computations --------------------------------------------------------------

class TestMaps:
    def test_predicted_regime(self):
        assert maps.predicted_axial_regime(FIG6.replace(W0=1.0, lam=2.0)) == "not_drilling"
        assert maps.predicted_axial_regime(FIG6.replace(W0=5.0, lam=2.0)) == "bouncing"
        assert maps.predicted_axial_regime(FIG6.replace(W0=3.0, lam=2.0)) == "limit_cycle"
        assert maps.predicted_axial_regime(FIG6.replace(W0=5.0, lam=2.0, omega0=10)) == \
            "equilibrium"

    def test_transition_on_constructed_result(self):
        W0 = np.array([2.0, 3.0, 4.0, 5.0])
        codes = {r: i for i, r in enumerate(AXIAL_REGIMES)}
        col = [codes["limit_cycle"], codes["limit_cycle"], codes["bouncing"], codes["bouncing"]]
        axial = np.array([col, col]).T                     # (W0, omega0)
        data = {name: np.zeros((4, 2)) for name in FIELDS}
        data["axial"] = axial
        res = SweepResult(FIG6.replace(lam=1.5), ("W0", "omega0"), [W0, [4.0, 5.0]], data)
        tr = maps.bouncing_transition(res, "omega0")
        assert np.allclose(tr.first_bouncing, 4.0 / 1.5)
        assert np.allclose(tr.last_drilling, 3.0 / 1.5)
        assert np.allclose(tr.estimate, 3.5 / 1.5)

    def test_quick_fig06_agrees_with_prediction(self):
        res = maps.fig06_data(6, revolutions=60, executor=SerialExecutor(), progress=False)
        assert res.dims == ("W0", "lam")
        agreement = maps.prediction_agreement(res)
        assert agreement["agree"] >= 0.9
        # far above 2 lam it bounces, below lam it does not drill
        assert res.axial_regime[-1, 0] == "bouncing"
        assert res.axial_regime[0, -1] == "not_drilling"

    def test_fig06_step_keeps_the_regimes_of_the_maps_step_near_the_boundary(self):
        # Figure 6's map runs at h_s = 0.25 (maps.FIG06_STRETCHED_STEP) where the other maps
        # run at 0.15: on cells across the bouncing line (and below lam) the regimes must be
        # those of 0.15 (benchmarks/bench_sweep.py checks all 10000 cells of the full map)
        kw = dict(W0_range=(2.0, 8.0), lam_range=(1.0, 4.0), revolutions=300,
                  executor=SerialExecutor(), progress=False)
        coarse = maps.fig06_data(7, **kw)
        fine = maps.fig06_data(7, dt=lambda p: drillsim.sweeps.map_dt(p), **kw)
        assert coarse.attrs["dt"] != fine.attrs["dt"]
        assert set(coarse.axial_regime.ravel()) >= {"bouncing", "limit_cycle", "not_drilling"}
        np.testing.assert_array_equal(coarse.axial_regime, fine.axial_regime)
        np.testing.assert_array_equal(coarse.torsional_regime, fine.torsional_regime)

    def test_fig07_fig21_shapes_and_drawings(self):
        pytest.importorskip("matplotlib")
        from drillsim.figures import maps as drawings

        kw = dict(revolutions=20, executor=SerialExecutor(), progress=False)
        f7 = maps.fig07_data((2, 3), psis=(30.0, 63.1), **kw)
        assert f7.dims == ("psi", "omega0", "W0") and f7.shape == (2, 2, 3)
        assert f7.base.lam == 4.2 and f7.base.beta == 0.43
        f21 = maps.fig21_data((3, 4), **kw)
        assert f21.dims == ("omega0", "W0") and f21.shape == (3, 4)
        assert np.allclose(f21.coords["W0"] / f21.base.lam, np.linspace(1.05, 4.0, 4))
        tr = maps.bouncing_transition(f21, "omega0")
        assert tr.values.shape == (3,)
        assert len(drawings.plot_fig07(f7).axes) == 2
        assert len(drawings.plot_fig21(f21).axes) == 2
        assert len(drawings.plot_fig06(maps.fig06_data(3, **kw)).axes) == 1
