"""The field layer: from a drill string, a bit and a rock to the model's groups and back.

- :mod:`~drillsim.field.string`: drill-string segments, their torsional stiffness
  in series and the bottom-hole assembly (the lumping choice is stated there);
- :mod:`~drillsim.field.bit`: the bit and the rock (the drag-bit interface laws);
- :mod:`~drillsim.field.rig`: a rig (string, bit, rock, operating ranges) and its
  TOML file format, with units written out (:mod:`~drillsim.units`);
- :mod:`~drillsim.field.limits`: what the top drive, the bit and the hole allow;
- :mod:`~drillsim.field.top_drive`: :class:`RigTopDrive`, the rig's top drive and its
  speed controller in field units, to the model's groups and back;
- :mod:`~drillsim.field.groups`: :func:`from_physical`, the dimensionless groups
  from the lumped quantities, every input checked against its range;
- :mod:`~drillsim.scales`: :class:`PhysicalScales`, dimensionless values to
  field units and back;
- :mod:`~drillsim.field_results`: a run's results in field units (rate of
  penetration, weight and torque on bit, depth of cut, mechanical specific energy);
- :mod:`~drillsim.field.boundaries`: the paper's analytical boundaries as a weight
  on bit or a rotary speed;
- :mod:`~drillsim.field.sensitivity`: design steps and the groups they give;
- :mod:`~drillsim.growth`: whether a run's oscillation still grows, and to what;
- :mod:`~drillsim.field.run`: :func:`simulate`, a run of a rig's operating point for a
  duration with its unit (``"60 s"``, ``"300 rev"``);
- :mod:`~drillsim.field.operating`: an operating point far outside its rig's
  ``[operating]`` window, warned of (:class:`OperatingRangeWarning`) and run;
- :mod:`~drillsim.field.instruments`: :class:`TopReadings`, a run's surface torque, top
  drive speed and motor power in field units;
- :mod:`~drillsim.field.plot`: :func:`~drillsim.field.plot.plot_field_run`, a run in field
  units, readable over a long run (envelopes, a zoom on its end).

See ``docs/units.md`` and ``docs/drillers.md``.
"""

from . import units  # noqa: F401  (drillsim.field.units, the earlier name of drillsim.units)
from .bit import Bit, Rock
from .boundaries import FieldBoundaries, boundaries
from .groups import RANGES, from_physical
from .limits import Limits
from .growth import Growth, run_growth
from .results import (FieldResults, field_results, mechanical_specific_energy,
                      not_drilling_results, result_in_field_units, results_table, run_means)
from .rig import (OperatingRange, Rig, RigFileError, bundled_rig_path, bundled_rigs,
                  is_bundled_name, load_rig, loads_rig)
from .instruments import TopReadings
from .operating import OperatingRangeWarning
from .run import parse_duration, simulate
from .scales import PhysicalScales
from .sensitivity import (DEFAULT_CHANGES, DesignChange, SensitivityRow, sensitivity,
                          sensitivity_table)
from .string import STEEL_DENSITY, STEEL_SHEAR_MODULUS, DrillString, Segment, polar_moment
from .top_drive import RigTopDrive

__all__ = ["RigTopDrive", "Bit", "Rock", "FieldBoundaries", "boundaries", "RANGES", "from_physical",
           "FieldResults", "field_results", "mechanical_specific_energy", "not_drilling_results",
           "result_in_field_units", "run_means", "OperatingRange", "Rig", "RigFileError",
           "load_rig", "loads_rig", "bundled_rigs", "bundled_rig_path",
           "is_bundled_name", "PhysicalScales", "DEFAULT_CHANGES", "DesignChange",
           "SensitivityRow", "sensitivity", "sensitivity_table", "results_table", "STEEL_DENSITY",
           "STEEL_SHEAR_MODULUS", "DrillString", "Segment", "polar_moment", "Growth",
           "run_growth", "parse_duration", "simulate", "Limits", "TopReadings",
           "OperatingRangeWarning"]
