"""Stability maps and parameter studies: :func:`~drillsim.sweep` and :class:`SweepResult`.

``drillsim.sweep(base_params, W0=[...], lam=[...])`` runs the full model on every
cell of a grid (on any :class:`concurrent.futures.Executor`, local process pool by
default), classifies each cell into axial and torsional regimes
(:mod:`drillsim.classify`), and can keep finished chunks on disk so that an
interrupted sweep resumes (:mod:`drillsim.sweeps.store`).  ``starts={...}`` runs
every point from several named initial conditions.  See ``docs/maps.md``.

This package holds the machinery; the function is :func:`drillsim.sweep` (the same
object as ``drillsim.sweeps.sweep``), exported by the package root.
"""

from .cell import FIELDS, MAP_STRETCHED_STEP, STATUSES, TEXT_FIELDS, map_dt, run_cell
from .classify import (AXIAL_REGIMES, RMS_TOLERANCE, TORSIONAL_REGIMES, classify_axial,
                       classify_torsional)
from .engine import NoCellResult, SerialExecutor, SweepProgress, default_workers, sweep
from .grid import PARAM_NAMES, START_DIM, TOP_DRIVE_AXES
from .result import SweepResult
from .store import StoreBusyError, StoreError, StoreMismatchError

__all__ = ["sweep", "SweepResult", "SerialExecutor", "SweepProgress", "NoCellResult", "StoreError",
           "StoreMismatchError", "StoreBusyError", "AXIAL_REGIMES", "TORSIONAL_REGIMES",
           "RMS_TOLERANCE", "FIELDS", "TEXT_FIELDS", "STATUSES", "MAP_STRETCHED_STEP",
           "PARAM_NAMES", "START_DIM", "TOP_DRIVE_AXES", "classify_axial", "classify_torsional",
           "default_workers", "map_dt", "run_cell"]

