"""Figure 21: the bouncing transition moves away from W0 = 2 lam as omega0 nears omega_s.

n = 6, beta = 0.276, psi = 63.1 (the caption; omega_s = 9.17), lam = 2.3 (the
caption gives none), W0 / lam from 1.05 to 4 and omega0 from 1 to 12.  For each
omega0 the smallest W0 / lam that bounces is the transition (section 6.2.1)::

    python examples/fig21_map.py --quick    # 12 x 10 cells, under a minute
    python examples/fig21_map.py            # 45 x 40 cells

It writes ``fig21_map.npz`` and ``fig21_map.png`` into ``--out``, prints the verdict and where it wrote.
"""

from drillsim.figures.maps import run_map_example

if __name__ == "__main__":
    raise SystemExit(run_map_example(21, "fig21_map", __doc__))
