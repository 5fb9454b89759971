"""A run's events are kept as the integrator stores them and read as Event tuples lazily.

Interrupting or finishing a run then builds no Python object per event (issue 24: Ctrl-C
cost about 3 us per stored event), and an EventList behaves as the list it replaces.
"""

import os
import signal
import threading

import numpy as np
import pytest

import drillsim
from drillsim.events import Event, EventKind, EventList

FIG11 = drillsim.Params.preset("fig11")


def test_an_event_list_is_the_list_of_its_events():
    kinds = {1: EventKind.AXIAL_STICK, 2: EventKind.SLIP_DOWN}
    events = EventList(np.array([0.5, 1.0, 2.5]), np.array([1, 2, 1]), kinds)
    assert events._events is None                      # nothing built yet
    assert len(events) == 3 and events._events is None
    np.testing.assert_array_equal(events.times_of(EventKind.AXIAL_STICK), [0.5, 2.5])
    assert events._events is None                      # selected from the arrays
    assert events == [Event(0.5, "axial_stick"), Event(1.0, "slip_down"),
                      Event(2.5, "axial_stick")]
    assert events[-1] == (2.5, "axial_stick") and events[:1] == [(0.5, "axial_stick")]
    t, kind = events[1]
    assert t == 1.0 and kind is EventKind.SLIP_DOWN and isinstance(t, float)


def test_a_run_builds_its_events_only_when_read():
    r = drillsim.simulate(FIG11, 60.0, dt=4e-3)
    assert isinstance(r.events, EventList) and r.events._events is None
    sticks = r.events_of("axial_stick")
    assert r.events._events is None and sticks.size > 10
    assert list(sticks) == [t for t, k in r.events if k == "axial_stick"]


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_an_interrupted_run_converts_none_of_its_events():
    drillsim.simulate(FIG11, 1.0, dt=0.002)                      # compiled and cached
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt) as info:
        drillsim.simulate(FIG11, 1e5, dt=0.002, record_every=0, time_limit=1e4)
    timer.cancel()
    partial = info.value.result
    assert partial.status == "interrupted" and len(partial.events) > 0
    assert partial.events._events is None
