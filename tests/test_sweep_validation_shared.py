"""One validation for simulate and sweep (issue 24, item 5): what simulate refuses for a
cell, sweep and the command line refuse before any cell runs; a grid too large is
refused with its size, below a limit the user can raise."""

import pytest

from drillsim import Params, simulate
from drillsim.cli import main
from drillsim.sweeps import SerialExecutor, sweep

FIG11 = Params.preset("fig11")


class NoWork(SerialExecutor):
    def submit(self, fn, *a, **k):
        raise AssertionError("no cell may run for an argument simulate refuses")


QUIET = dict(progress=False, executor=NoWork())


@pytest.mark.parametrize("kwargs, simulate_kwargs, word", [
    (dict(W0=[3, 3.5], revolutions=1e308), dict(revolutions=1e308), "would take about"),
    (dict(W0=[3, 3.5], revolutions=2, dt=1e-320), dict(revolutions=2, dt=1e-320),
     "would take about"),
    (dict(n=[1e30], revolutions=2), dict(revolutions=2), "would take about"),
    (dict(W0=[3.44], revolutions=2, dt=0.5), dict(revolutions=2, dt=0.5),
     "stability limit"),
])
def test_sweep_refuses_what_simulate_refuses(kwargs, simulate_kwargs, word):
    base = FIG11.replace(omega0=0.5) if kwargs.get("dt") == 0.5 else FIG11
    cell = base.replace(**{k: v[0] for k, v in kwargs.items() if k in ("W0", "n")})
    with pytest.raises(ValueError, match=word):
        simulate(cell, **simulate_kwargs)
    with pytest.raises(ValueError, match=word):
        sweep(base, **kwargs, **QUIET)


def test_a_tolerance_sweep_checks_the_first_step_of_every_cell():
    with pytest.raises(ValueError, match="would take about"):
        simulate(FIG11.replace(W0=3.0), revolutions=1e12, tol=1e-4)
    with pytest.raises(ValueError, match="would take about"):
        sweep(FIG11, W0=[3.0], revolutions=1e12, tol=1e-4, **QUIET)


@pytest.mark.parametrize("argv", [
    ["--W0", "3,3.5", "--revolutions", "1e308"],
    ["--W0", "3,3.5", "--dt", "1e-320"],
    ["--W0", "3,3.5", "--n", "1e30"],
    ["--W0", "3.44,3.5", "--omega0", "0.5", "--revolutions", "2", "--dt", "0.5"],
])
def test_the_command_line_refuses_them_with_exit_2(capsys, argv):
    assert main(["sweep", "--quiet", "--workers", "1", *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("drillsim: error: ") and len(err.splitlines()) == 1
    assert "would take about" in err or "stability limit" in err


def test_a_huge_grid_is_refused_with_its_size_unless_max_cells_is_raised():
    axes = dict(W0=[float(v) for v in range(3, 1003)], lam=[0.1 * k for k in range(1, 1001)],
                psi=[60.0, 61.0])
    with pytest.raises(ValueError, match=r"2e\+06 cells \(1000 x 1000 x 2\), more than "
                                         r"max_cells = 1e\+06"):
        sweep(FIG11, **axes, **QUIET)
    with pytest.raises(ValueError, match="max_cells = 3"):
        sweep(FIG11, W0=[3.0, 3.5], lam=[1.0, 2.0], max_cells=3, **QUIET)
    res = sweep(FIG11, W0=[1.0, 1.5], max_cells=2, revolutions=1,
                progress=False, executor=SerialExecutor())
    assert res.shape == (2,)


def test_the_command_line_takes_max_cells_and_bounds_an_axis(capsys):
    assert main(["sweep", "--quiet", "--W0", "3,3.5", "--lam", "1,2", "--max-cells", "3"]) == 2
    assert "max_cells = 3" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:     # argparse's own exit, before any set-up
        main(["sweep", "--quiet", "--W0", "0:10:10000000000"])
    assert info.value.code == 2 and "NUM = 10000000000 is out of range" in capsys.readouterr().err
