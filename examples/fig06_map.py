"""Figure 6: the axial regimes in the (W0, lam) plane, with the prediction W0/lam = 2.

n = 6, beta = 0.276, omega0 = 4, psi = 63.1 (the caption); every cell is 300 bit
revolutions of the full model.  Run from anywhere::

    python examples/fig06_map.py --quick            # 20 x 20 cells, well under a minute
    python examples/fig06_map.py                    # 100 x 100 cells (the benchmark map)
    python examples/fig06_map.py --store fig06.store   # resumable if interrupted

It writes ``fig06_map.npz`` (the :class:`drillsim.SweepResult`, reload it with
``SweepResult.load``) and ``fig06_map.png`` into ``--out``, prints the verdict and where it wrote.
"""

from drillsim.figures.maps import run_map_example

if __name__ == "__main__":
    raise SystemExit(run_map_example(6, "fig06_map", __doc__))
