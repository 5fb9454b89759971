"""The reduced torsional model of section 5: the velocity-weakening law and its
linear stability analysis.

- :func:`G_a`, :func:`dG_a`, :func:`cutoff_speed` -- the analytical law (5.6), its
  (correct) derivative and the speed from which both are zero;
- :func:`simulate` -- the reduced model (5.3)/(5.7) with torsional stick, on the
  integrator core, with the analytical or the numerical law (:func:`numerical_law`);
- :func:`equilibrium`, :func:`linear_damping`, :func:`growth_rate`, :func:`stability`
  -- the equilibrium (5.10) and the linearisation (5.8) of the reduced model (5.7).
"""

from .law import CUTOFFS, G_a, cutoff_speed, dG_a
from .linear import VERDICTS, TorsionalStability, equilibrium, growth_rate, linear_damping, stability

from .reduced import NumericalLaw, analytical_law_table, numerical_law, simulate

__all__ = ["simulate", "numerical_law", "NumericalLaw", "analytical_law_table",
           "G_a", "dG_a", "cutoff_speed", "CUTOFFS", "equilibrium", "linear_damping",
           "growth_rate", "stability", "TorsionalStability", "VERDICTS"]
