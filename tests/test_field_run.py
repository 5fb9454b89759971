"""Field units end to end (issue 22, item 1): durations with their unit, an operating point
as drillers give it, a growing oscillation flagged in the summaries, Params printed rounded."""

import math

import numpy as np
import pytest

import drillsim
from drillsim import advise, field
from drillsim.cli import main

RIG = field.load_rig("well-b-pdc-8.5in")


def _run_cli(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_a_duration_in_seconds_is_the_time_scale_of_the_rig():
    p = RIG.params(rpm=200, wob_kn=50)
    tau = p.scales.from_field("time", 60.0, "s")
    assert field.parse_duration(p, "60 s") == {"t_end": pytest.approx(tau, rel=1e-15)}
    assert field.parse_duration(p, "1 min") == field.parse_duration(p, "60s")
    assert field.parse_duration(p, "0.5 hr")["t_end"] == pytest.approx(30 * tau, rel=1e-14)
    assert field.parse_duration(None, "300 rev") == {"revolutions": 300.0}
    assert field.parse_duration(None, "1,000 Revolutions") == {"revolutions": 1000.0}
    run = field.simulate(RIG, "60 s", rpm="200 RPM", wob="50 kN")
    assert run.t_final == pytest.approx(tau, rel=1e-12)
    assert run.to_physical().summary.duration_s == pytest.approx(60.0, rel=1e-12)
    assert run.params == p


def test_a_duration_in_revolutions_and_an_operating_point_in_any_unit():
    run = field.simulate(RIG, "30 rev", rpm="120 rev/min", wob="10 kip")
    rpm, wob_kn = RIG.operating_point(run.params)
    assert rpm == pytest.approx(120.0, rel=1e-12)
    assert wob_kn == pytest.approx(44.482216152605, rel=1e-12)
    turned = (run.params.omega0 * run.t_final + run.final_state[2]) / (2 * math.pi)
    assert turned == pytest.approx(30.0, rel=1e-9)


@pytest.mark.parametrize("text, fragment", [
    ("60", "is not '<number> <unit>'"),
    ("5 furlongs", "'furlongs' is neither a time nor revolutions"),
    ("60 kN", "neither a time nor revolutions (units of time: s, min, h"),
    ("-3 s", "valid range: a duration > 0"),
    (60, "is not '<number> <unit>'"),
])
def test_bad_durations_are_refused_naming_the_argument(text, fragment):
    with pytest.raises(ValueError) as info:
        field.parse_duration(RIG.params(rpm=100, wob_kn=50), text)
    assert str(info.value).startswith("duration = ") and fragment in str(info.value)


def test_seconds_need_scales_and_simulate_its_arguments():
    with pytest.raises(ValueError, match="needs the physical scales of a rig"):
        field.parse_duration(drillsim.Params.preset("fig11"), "60 s")
    with pytest.raises(ValueError, match="give rpm and wob"):
        field.simulate(RIG, "60 s")
    with pytest.raises(ValueError, match="not t_end"):
        field.simulate(RIG, "60 s", rpm=100, wob=50, t_end=10.0)
    with pytest.raises(ValueError, match="rpm and wob are for a rig"):
        field.simulate(RIG.params(rpm=100, wob_kn=50), "60 s", rpm=100)
    with pytest.raises(ValueError, match="'kN' is not a unit of rotary_speed"):
        field.simulate(RIG, "60 s", rpm="100 kN", wob=50)


def test_params_print_rounded_and_read_back():
    p = RIG.params(rpm=100, wob_kn=50)
    assert p.beta != 0.72 and "beta=0.72," in repr(p)
    rng = np.random.default_rng(22)
    for _ in range(200):
        q = drillsim.Params(n=int(rng.integers(1, 9)), psi=10 ** rng.uniform(0, 3),
                            beta=rng.uniform(0, 2), lam=rng.uniform(0, 10),
                            W0=rng.uniform(0, 20), omega0=10 ** rng.uniform(-1, 1.5))
        back = eval(repr(q), {"Params": drillsim.Params})
        assert back.n == q.n
        for name in ("psi", "beta", "lam", "W0", "omega0"):
            assert getattr(back, name) == pytest.approx(getattr(q, name), rel=5e-12, abs=0)


def test_a_growing_oscillation_is_flagged_with_the_maps_projection():
    assert advise.projected_severity is field.growth.projected_severity
    below = field.simulate(RIG, "60 s", rpm=140, wob=50)     # below omega_s = 175 RPM
    f = below.to_physical().summary
    g = field.run_growth(below)
    assert g.growing and g.rms_ratio > 1.1 and f.growing and math.isinf(f.severity_projected)
    assert f.severity < 0.1                                   # small so far, and growing
    assert "growing: on until it sticks" in f.notes()
    assert "growing: on until it sticks" in field.results_table([f])
    windowed = field.result_in_field_units(below, start=10.0)
    assert windowed.growing
    steady = field.simulate(RIG, "60 s", rpm=200, wob=50).to_physical().summary
    assert not steady.growing and steady.severity_projected == steady.severity
    assert steady.notes() == ""


def test_cli_simulate_takes_a_duration_units_and_draws_in_field_units(capsys, tmp_path):
    plot = tmp_path / "run.png"
    code, out, _ = _run_cli(capsys, "simulate", "--rig", "well-b-pdc-8.5in", "--rpm", "140rpm",
                            "--wob", "50", "--duration", "60s", "--units", "imperial",
                            "--plot", str(plot))
    assert code == 0 and plot.stat().st_size > 0
    assert "beta=0.72," in out and "in field units, over 60 s:" in out
    assert "at 140 rpm and 11.2404 klbf" in out
    for unit in ("ft/h", "in", "klbf", "ft lbf", "psi"):
        assert f" {unit}\n" in out
    assert "note                      growing: on until it sticks" in out
    code, out, _ = _run_cli(capsys, "simulate", "--rig", "well-b-pdc-8.5in", "--rpm", "200",
                            "--wob", "50", "--duration", "20 rev")
    assert code == 0 and "revolutions               20 of 20 asked" in out
    assert " m/h\n" in out and " kN m\n" in out


@pytest.mark.parametrize("args, fragment", [
    (("--duration", "60s"), "needs the physical scales of a rig"),
    (("--rig", "well-b-pdc-8.5in", "--rpm", "140", "--wob", "50", "--duration", "60s",
      "--t-end", "10"), "--duration sets the run's length"),
    (("--rig", "well-b-pdc-8.5in", "--rpm", "140", "--wob", "5 furlongs", "--duration", "1min"),
     "--wob = '5 furlongs': 'furlongs' is not a unit of force"),
    (("--rig", "well-b-pdc-8.5in", "--rpm", "140", "--wob", "50", "--duration", "60"),
     "--duration = '60' is not '<number> <unit>'"),
])
def test_cli_refuses_bad_field_options_in_one_line(capsys, args, fragment):
    code, out, err = _run_cli(capsys, "simulate", *args)
    assert code == 2 and fragment in err and out == ""


def test_the_arrays_of_a_run_in_imperial_units():
    run = field.simulate(RIG, "5 s", rpm=200, wob=50)
    phys = run.to_physical()
    imperial = phys.converted("imperial")
    assert {k: u for k, (_, u) in imperial.items()} == {
        "time_s": "s", "bit_speed_rpm": "rpm", "rop_m_per_h": "ft/h", "wob_kn": "klbf",
        "torque_kn_m": "ft lbf", "depth_of_cut_mm": "in"}
    np.testing.assert_allclose(imperial["wob_kn"][0], phys.wob_kn / 4.4482216152605, rtol=1e-12)
    np.testing.assert_allclose(imperial["rop_m_per_h"][0], phys.rop_m_per_h / 0.3048, rtol=1e-12)
    np.testing.assert_allclose(imperial["depth_of_cut_mm"][0], phys.depth_of_cut_mm / 25.4,
                               rtol=1e-12)
    assert phys.converted("si")["torque_kn_m"][1] == "kN m"


def test_the_envelope_is_the_least_mean_and_largest_of_each_stretch():
    from drillsim.field.plot import envelope

    rng = np.random.default_rng(5)
    t = np.sort(rng.uniform(0, 10, 1000))
    v = rng.normal(size=t.size)
    centre, low, mean, high = envelope(t, v, 7)
    edges = np.linspace(t[0], t[-1], 8)
    for k in range(7):
        inside = (t >= edges[k]) & ((t < edges[k + 1]) | (k == 6))
        assert low[k] == v[inside].min() and high[k] == v[inside].max()
        assert mean[k] == pytest.approx(v[inside].mean(), rel=1e-12)
        assert centre[k] == pytest.approx(0.5 * (edges[k] + edges[k + 1]), rel=1e-12)


def test_a_long_run_is_drawn_as_envelopes_with_a_zoom_in_its_units():
    from drillsim.field.plot import plot_field_run

    run = field.simulate(RIG, "60 s", rpm=60, wob=50)
    fig = plot_field_run(run, "imperial")
    labels = [ax.get_ylabel() for ax in fig.axes if ax.get_ylabel()]
    assert labels == ["ROP (ft/h)", "bit speed (RPM)", "torque on bit (ft lbf)",
                      "weight on bit (klbf)"]
    whole, zoom = fig.axes[0], fig.axes[1]
    assert len(whole.collections) >= 1                         # the envelope's band
    period = 2 * math.pi * run.params.scales.time
    lo, hi = zoom.get_xlim()
    assert hi == pytest.approx(60.0, rel=1e-9) and hi - lo == pytest.approx(3 * period, rel=0.01)
    assert "60 RPM and 11.2 klbf, 60 s simulated" in fig.get_suptitle()


def test_cli_out_holds_the_summary_in_the_units_asked(capsys, tmp_path):
    xarray = pytest.importorskip("xarray")
    out = tmp_path / "run.nc"
    code, _, _ = _run_cli(capsys, "simulate", "--rig", "well-b-pdc-8.5in", "--rpm", "200",
                          "--wob", "50", "--duration", "10s", "--units", "imperial",
                          "--out", str(out))
    assert code == 0
    with xarray.open_dataset(out) as ds:
        assert ds.attrs["field_imperial_rop_units"] == "ft/h"
        assert ds.attrs["field_imperial_mean_torque_units"] == "ft lbf"
        assert ds.attrs["field_imperial_rop"] == pytest.approx(
            ds.attrs["field_rop_m_per_h"] / 0.3048, rel=1e-12)
        assert ds.attrs["field_imperial_wob"] == pytest.approx(50 / 4.4482216152605, rel=1e-12)
