"""Following the stick-slip cycle: periodic orbits, their stability, continuation, hysteresis.

The paper (and the brute-force maps of :func:`drillsim.sweep`) simulates each parameter
point from one initial state and classifies what it sees.  This package computes the
objects behind what is seen:

- :func:`periodic_orbit` -- a stick-slip periodic orbit of the full model (2.10)-(2.12) or
  of the reduced model (5.7), by shooting on the torsional stick exit, with its Floquet
  multipliers (:mod:`~drillsim.orbits.shooting`, :mod:`~drillsim.orbits.section`,
  :mod:`~drillsim.orbits.profile`); on the string resolved along its length too
  (``string=``, the bit's exit angle from :mod:`~drillsim.orbits.exit`);
- :func:`continue_orbit` -- pseudo-arclength continuation in a ``Params`` field, with
  folds, multiplier crossings and branch ends located by bisection
  (:mod:`~drillsim.orbits.continuation`);
- :func:`equilibrium_stability`, :func:`axial_threshold` -- the linearisation of the full
  model about nominal drilling, its characteristic roots and where they cross
  (:mod:`~drillsim.orbits.equilibrium`);
- :func:`hysteresis` -- upward and downward sweeps carrying the state from point to
  point (:mod:`~drillsim.orbits.hysteresis`), on the resolved string too (``string=``,
  its modes carried);
- :func:`attractors` -- the attractors reached from a family of starts at each value,
  classified, with the starts that reach each (:mod:`~drillsim.orbits.attractors`);
- :func:`double_period`, :func:`doubled_branch` -- branch switching at a period
  doubling onto the branch of twice the period (:mod:`~drillsim.orbits.switching`);
- :func:`follow_point` -- a fold or period doubling followed in a second parameter, the
  paper's boundaries as curves (:mod:`~drillsim.orbits.curves`);
- :func:`bifurcation_diagram` -- all of these over one parameter range
  (:mod:`~drillsim.orbits.diagram`).

See ``docs/orbits.md``.
"""

from .attractors import Atlas, FoundAttractor, Start, attractors, starts
from .continuation import PARAMETERS, SPECIAL_KINDS, Branch, SpecialPoint, continue_orbit
from .curves import SpecialCurve, follow_point
from .diagram import Diagram, bifurcation_diagram
from .equilibrium import EquilibriumStability, axial_threshold, characteristic_roots
from .equilibrium import stability as equilibrium_stability
from .hysteresis import Hysteresis, SweepPoint, carry, follow_attractor, hysteresis, restart
from .measure import Attractor, attractor, cycle_statistics, speed_extrema
from .profile import Profile, Trace
from .section import NoReturn
from .shooting import PeriodicOrbit, ShootingError, periodic_orbit
from .switching import double_period, doubled_branch

__all__ = ["periodic_orbit", "PeriodicOrbit", "ShootingError", "NoReturn", "Profile", "Trace",
           "continue_orbit", "Branch", "SpecialPoint", "PARAMETERS", "SPECIAL_KINDS",
           "equilibrium_stability", "EquilibriumStability", "characteristic_roots",
           "axial_threshold", "hysteresis", "follow_attractor", "Hysteresis", "SweepPoint",
           "carry", "restart", "attractor", "Attractor", "speed_extrema", "cycle_statistics",
           "bifurcation_diagram", "Diagram", "attractors", "Atlas", "FoundAttractor", "Start",
           "starts", "double_period", "doubled_branch", "follow_point", "SpecialCurve"]
