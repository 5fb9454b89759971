"""Figure 7: the axial regimes in the (omega0, W0) plane for several psi.

n = 6, beta = 0.43, lam = 4.2 (the caption), psi = 30, 63.1 and 120; the
predicted boundaries omega0 = omega_s = 2 sqrt(2 psi / n) and W0 = 2 lam are
drawn over each panel.  Every cell is 300 bit revolutions of the full model::

    python examples/fig07_map.py --quick    # 3 x 10 x 8 cells, under a minute
    python examples/fig07_map.py            # 3 x 40 x 40 cells

It writes ``fig07_map.npz`` and ``fig07_map.png`` into ``--out``, prints the verdict and where it wrote.
"""

from drillsim.figures.maps import run_map_example

if __name__ == "__main__":
    raise SystemExit(run_map_example(7, "fig07_map", __doc__))
