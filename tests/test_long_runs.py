"""Long runs that behave: Ctrl-C, progress, the duration guard, bounded memory, public counters."""

import os
import signal
import sys
import threading
import time

import numpy as np
import pytest

import drillsim
from drillsim import integrator, torsional
from drillsim.events import EventKind, Mode, RunStats

FIG11 = drillsim.Params.preset("fig11")
BOUNCING = drillsim.Params.preset("fig11_bouncing")


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_interrupts_within_half_a_second_and_keeps_the_run():
    drillsim.simulate(FIG11, 1.0, dt=0.002)                      # compiled and cached
    sent = []

    def interrupt():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.6, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt) as info:
        drillsim.simulate(FIG11, 1e5, dt=0.002, record_every=50, time_limit=1e4)
    delay = time.perf_counter() - sent[0]
    timer.cancel()
    assert delay < 0.5, delay
    partial = info.value.result
    assert partial.status == "interrupted" and 0 < partial.t_final < 1e5
    assert partial.t.size > 1 and partial.t[-1] <= partial.t_final
    # nothing is broken: the partial run continues, and a new run works
    more = partial.continue_to(partial.t_final + 5.0)
    assert more.status == "finished" and more.t_start == partial.t_final
    assert drillsim.simulate(FIG11, 2.0, dt=0.002).status == "finished"


def test_progress_reaches_a_callable_in_order(monkeypatch):
    monkeypatch.setattr(integrator, "CHUNK_SECONDS", 0.002)
    seen = []
    drillsim.simulate(FIG11, 600.0, dt=0.002, record_every=0, progress=seen.append)
    assert len(seen) >= 3
    fractions = [p.fraction for p in seen]
    assert all(0 < f <= 1 for f in fractions) and fractions == sorted(fractions)
    assert seen[-1].t == 600.0 and seen[-1].t_end == 600.0 and seen[-1].fraction == 1.0


def test_progress_without_tqdm_is_a_line_on_stderr(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "tqdm.std", None)          # as if tqdm were absent
    monkeypatch.setattr(integrator, "CHUNK_SECONDS", 0.01)
    monkeypatch.setattr(integrator, "PRINT_SECONDS", 0.0)
    drillsim.simulate(FIG11, 2000.0, dt=0.002, record_every=0, progress=True)
    err = capsys.readouterr().err
    assert "drillsim: tau =" in err and "%" in err


def test_a_run_too_long_for_the_limit_is_refused_before_it_starts():
    start = time.perf_counter()
    with pytest.raises(ValueError, match="time_limit"):
        drillsim.simulate(FIG11, 5e12 * 1e-12 * 1e3, dt=1e-12)
    assert time.perf_counter() - start < 1.0
    with pytest.raises(ValueError, match="time_limit"):
        drillsim.simulate(FIG11, revolutions=1e9, dt=1e-3)
    with pytest.raises(ValueError, match="time_limit"):
        drillsim.simulate(FIG11, 100.0, dt=1e-3, time_limit=1e-6)


def test_a_bouncing_run_with_a_huge_end_just_bounces():
    r = drillsim.simulate(BOUNCING, 1e6, dt=drillsim.default_dt(BOUNCING), time_limit=1e4)
    assert r.bounced and r.t_bounce == pytest.approx(3.8693, abs=1e-3)
    assert r.t.size < 2000                        # recorded as far as it ran, no more


def test_event_storage_is_bounded_and_every_event_is_counted():
    r = drillsim.simulate(FIG11, 100.0, dt=0.004, max_events=10)
    assert len(r.events) == 10 and r.stats.events_stored == 10
    assert r.stats.events > 100
    assert sum(r.stats.counts.values()) == r.stats.events
    full = drillsim.simulate(FIG11, 100.0, dt=0.004)
    assert full.events[:10] == r.events
    assert full.stats.events == r.stats.events == len(full.events)
    assert r.summary()["events"] == r.stats.events


def test_public_types_and_counters():
    r = drillsim.simulate(FIG11, 20.0, dt=0.004)
    assert isinstance(r.stats, RunStats)
    assert r.stats.rhs_evaluations >= 4 * r.stats.steps and r.stats.steps >= r.stats.grid_steps
    assert all(isinstance(e.kind, EventKind) for e in r.events)
    sticks = r.events_of("axial_stick")
    assert sticks.size == r.stats.counts["axial_stick"]
    np.testing.assert_array_equal(sticks, r.events_of(EventKind.AXIAL_STICK))
    assert set(np.unique(r.mode)) <= {int(m) for m in Mode}
    with pytest.raises(ValueError, match="kind = 'axial-stick' is not an event kind; valid "
                       "kinds: .*axial_stick"):
        r.events_of("axial-stick")
    t, kind = r.events[0]                             # still a plain (t, kind) tuple
    assert kind == "axial_stick" or kind == "slip_down"


def test_the_history_continues_a_run_as_a_new_one():
    dt = 0.004
    first = drillsim.simulate(FIG11, 40.0, dt=dt)       # 40 / 0.004 = 10000: on the grid
    rows = first.history_anchors()
    assert rows[-1, 0] == 0.0 and tuple(rows[-1, 1:5]) == first.final_state
    assert set(np.unique(rows[:, 5])) <= {0.0, 1.0} and rows[:, 5].sum() >= 1
    theta = FIG11.omega0 * rows[:, 0] + rows[:, 3]
    assert theta[-1] - theta[0] >= 2 * np.pi / FIG11.n
    again = drillsim.simulate(FIG11, 20.0, dt=dt, state0=first.final_state, history=rows)
    more = first.continue_to(60.0)
    # the new run cuts one step more (at the junction seen through the delay) and keeps its
    # angles relative to a new origin: it differs by that local error, grown over 20 units
    np.testing.assert_allclose(again.final_state, more.final_state, rtol=0, atol=1e-7)
    # without the kinks the steps straddle the pending switches: an error 100 times larger
    plain = drillsim.simulate(FIG11, 20.0, dt=dt, state0=first.final_state, history=rows[:, :5])
    assert np.max(np.abs(np.subtract(plain.final_state, more.final_state))) > 1e-7


def test_the_compile_notice_is_printed_once_when_there_is_no_cache(monkeypatch, capsys):
    class Cold:
        signatures = []

        class _cache:
            class _cache_file:
                _index_path = "/nonexistent/index.nbi"

    monkeypatch.setattr(integrator, "NUMBA_ENABLED", True)
    monkeypatch.setattr(integrator, "kernel_run", Cold)
    monkeypatch.setattr(integrator, "_announced", False)
    integrator._announce_compilation()
    integrator._announce_compilation()
    err = capsys.readouterr().err
    assert err.count("compiling the integrator") == 1


def test_the_formula_cutoff_table_follows_the_law_on_its_last_interval():
    """The analytical law's table ends at the zero of (5.6): its last slope is the law's
    own left derivative, not the zero of dG_a at the cutoff (the issue's 45 % error)."""
    p = drillsim.Params(n=7, psi=85.1377, beta=0.1937, lam=3.5606, W0=8.8984,
                        omega0=10.22737176)
    table, speed = torsional.analytical_law_table(p, "formula")
    last = np.linspace(speed - table.dx, speed, 201)[:-1]
    law = torsional.G_a(last, p, cutoff="formula")
    assert np.max(np.abs(table(last) - law)) < 1e-9 * torsional.G_a(0.0, p)
    table, speed = torsional.analytical_law_table(p, "omega_s")
    last = np.linspace(speed - table.dx, speed, 201)[:-1]
    assert np.max(np.abs(table(last) - torsional.G_a(last, p))) < 1e-9 * torsional.G_a(0.0, p)
    # and the run: a converged independent solver gives 0.07740048
    phi0 = -(1 - p.beta) * p.lam * torsional.G_a(p.omega0, p, cutoff="formula")
    r = torsional.simulate(p, 100.0, state0=(phi0, 1e-3 * p.omega0), cutoff="formula")
    assert r.summary()["std_dphi"] == pytest.approx(0.07740048, abs=2e-8)


@pytest.mark.parametrize("call, step", [
    (lambda: drillsim.simulate(FIG11, 1e300, rotation=lambda t: 4.0 + 0.0 * t), "dt"),
    (lambda: drillsim.simulate(FIG11, 1e300, dt=1e-3, delay=lambda t: 1.5 + 0.0 * t), "dt"),
    (lambda: drillsim.simulate(FIG11, 1e9, rotation=lambda t: 4.0 + 0.0 * t), "dt"),
    (lambda: drillsim.axial.simulate_fast(6.8, 0.063, 6.8, 0.5, 1e300), "ds"),
    (lambda: drillsim.axial.simulate_fast(6.8, 0.063, 6.8, 0.5, 10.0, ds=1e-300), "ds"),
])
def test_the_duration_guard_comes_before_the_tables_of_the_run(call, step):
    # issue 12: an imposed function's table and the fast subsystem's initial function were
    # sampled at the step before the guard ran (numpy's "Maximum allowed size exceeded")
    with pytest.raises(ValueError, match=f"would take about .* steps of {step} = .*time_limit"):
        call()


def test_a_fast_subsystem_delay_too_long_for_its_history_is_refused():
    with pytest.raises(ValueError, match=r"tb_n = 1e\+300 is out of range .* valid range: tb_n <="):
        drillsim.axial.simulate_fast(1e300, 0.063, 6.8, 0.5, 10.0)
