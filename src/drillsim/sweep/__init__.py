"""Stability maps and parameter studies: :func:`sweep` and :class:`SweepResult`.

``drillsim.sweep(base_params, W0=[...], lam=[...])`` runs the full model on every
cell of a grid (on any :class:`concurrent.futures.Executor`, local process pool by
default), classifies each cell into axial and torsional regimes
(:mod:`drillsim.sweep.classify`), and can keep finished chunks on disk so that an
interrupted sweep resumes (:mod:`drillsim.sweep.store`).  See ``docs/maps.md``.
"""

from .cell import FIELDS, MAP_STRETCHED_STEP, STATUSES, map_dt, run_cell
from .classify import (AXIAL_REGIMES, RMS_TOLERANCE, TORSIONAL_REGIMES, classify_axial,
                       classify_torsional)
from .engine import SerialExecutor, SweepProgress, default_workers, sweep
from .grid import PARAM_NAMES
from .result import SweepResult
from .store import StoreMismatchError

__all__ = ["sweep", "SweepResult", "SerialExecutor", "SweepProgress", "StoreMismatchError",
           "AXIAL_REGIMES", "TORSIONAL_REGIMES", "RMS_TOLERANCE", "FIELDS", "STATUSES",
           "MAP_STRETCHED_STEP", "PARAM_NAMES", "classify_axial", "classify_torsional",
           "default_workers", "map_dt", "run_cell"]
