"""drillsim: the coupled axial-torsional drill-bit model of Germay, van de Wouw,
Nijmeijer and Sepulchre, "Nonlinear Drillstring Dynamics Analysis", SIAM J.
Applied Dynamical Systems 8(2), 2009.

The public entry points:

- :class:`Params` -- the six dimensionless groups, their derived quantities,
  presets of the paper's figures and the conversion from field units;
- :func:`simulate` -- the full model (2.10)-(2.12) with its Filippov stick
  phases and bit bouncing, on an event-driven fixed-step integrator;
- :class:`SimulationResult` -- arrays, events, status, work counters and
  :meth:`~SimulationResult.summary`; :class:`Mode`, :class:`Event`, :class:`EventKind`;
- :mod:`drillsim.axial` (section 4), :mod:`drillsim.torsional` (section 5),
  :func:`drillsim.sweep` (stability maps; the machinery in :mod:`drillsim.sweeps`),
  :mod:`drillsim.antiresonance` (section 6.1);
- :mod:`drillsim.field` -- a rig (drill string, bit, rock) to the groups and
  results back to field units;
- :mod:`drillsim.export` -- a run as an xarray Dataset (netCDF), a pandas
  DataFrame, a CSV file or in field units (``result.to_xarray()``, ...);
- :mod:`drillsim.advise` -- for drillers: a rig's operating map over RPM and
  weight on bit, the recommended window, design sensitivity and a report;
- :mod:`drillsim.orbits` -- stick-slip periodic orbits, their stability, continuation
  and hysteresis (beyond the paper).
"""

from .params import Params, PhysicalScales, PRESETS
from .events import Event, EventKind, Mode, Model, RunStats, Status, Threshold
from .model import simulate, default_dt
from .result import SimulationResult
from ._jit import NUMBA_ENABLED

from ._version import __version__  # noqa: F401  (drillsim.__version__)
from .sweeps import SweepResult, sweep
from .control import TopDrive
from . import advise, axial, control, export, field, orbits, sweeps, torsional

__all__ = ["Params", "PhysicalScales", "PRESETS", "simulate", "default_dt",
           "SimulationResult", "Mode", "Model", "Status", "Event", "EventKind", "Threshold",
           "TopDrive",
           "RunStats", "NUMBA_ENABLED", "sweep", "SweepResult", "sweeps", "axial", "torsional",
           "field", "export", "advise", "orbits", "control"]
