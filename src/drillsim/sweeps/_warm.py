"""Imported by the fork server of a sweep's pool (:func:`drillsim.sweeps.engine.pool_context`)
before it forks any worker: drillsim is imported and its compiled kernels are loaded (or
compiled) once, by a tiny run, so that every worker forked from the server starts warm."""

from ..model import simulate
from ..params import Params

simulate(Params.preset("fig11"), revolutions=0.01, dt=1e-3, record_every=0)
