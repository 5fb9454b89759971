"""The default pool of a sweep (issue 24, item 10): workers started without forking the
caller, never holding the store's lock and never outliving their driver, so that a sweep
restarted right after a ``kill -9`` resumes."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from drillsim import Params
from drillsim.sweeps import SerialExecutor, sweep
from drillsim.sweeps import engine

FIG6 = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
GRID = dict(W0=[2.5 + 0.3 * i for i in range(12)], lam=[0.2 + 0.2 * j for j in range(10)],
            revolutions=300, chunk_size=2)

DRIVER = textwrap.dedent("""
    import multiprocessing, sys
    import drillsim
    from drillsim import Params

    def record(info):
        with open(sys.argv[2], "a") as f:
            f.write(" ".join(str(p.pid) for p in multiprocessing.active_children()) + "\\n")

    if __name__ == "__main__":
        drillsim.sweep(Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0),
                       W0=[2.5 + 0.3 * i for i in range(12)],
                       lam=[0.2 + 0.2 * j for j in range(10)], revolutions=300,
                       chunk_size=2, workers=2, store=sys.argv[1], progress=record)
""")


def test_the_pool_never_forks():
    assert engine.pool_context().get_start_method() in ("forkserver", "spawn")


def _alive(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            return not any(line.startswith("State:") and "Z" in line for line in f)
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_sweep_killed_by_sigkill_resumes_at_once(tmp_path):
    store, pids = tmp_path / "store", tmp_path / "pids"
    script = tmp_path / "drive.py"
    script.write_text(DRIVER)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    driver = subprocess.Popen([sys.executable, str(script), str(store), str(pids)], env=env)
    try:
        deadline = time.monotonic() + 120
        while not (pids.exists() and pids.read_text().strip()):     # a chunk is done
            assert driver.poll() is None and time.monotonic() < deadline
            time.sleep(0.01)
        workers = [int(p) for p in pids.read_text().split()]
        assert workers
    finally:
        driver.send_signal(signal.SIGKILL)
        driver.wait()
    res = sweep(FIG6, **GRID, store=store, progress=False, executor=SerialExecutor())
    assert res.stats["cells_loaded"] >= 2 and res.size == 120
    deadline = time.monotonic() + 10
    while any(_alive(pid) for pid in workers):      # the orphans end on their own
        assert time.monotonic() < deadline, "a worker outlived its killed driver"
        time.sleep(0.05)


def test_an_unguarded_script_is_told_to_use_the_main_guard(tmp_path):
    script = tmp_path / "unguarded.py"
    script.write_text("import drillsim\n"
                      "drillsim.sweep(drillsim.Params.preset('fig11'), W0=[3.0, 3.5], "
                      "revolutions=1, workers=2, progress=False)\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    done = subprocess.run([sys.executable, str(script)], env=env, capture_output=True,
                          text=True, timeout=120)
    assert 'put the call under `if __name__ == "__main__":`' in done.stderr
