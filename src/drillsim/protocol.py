"""What every result type says about itself: :class:`Run`, read by the exports and the plots.

:mod:`drillsim.export` (a run as a dataset, a table, CSV, HTML, field units) and
:mod:`drillsim.plotting` (its time series) take any result that implements
:class:`Run`: a :class:`~drillsim.result.SimulationResult` (of any system) or a
:class:`~drillsim.axial.FastResult` (the fast axial subsystem in its own variables).
They import neither class: a result says what it is (``Run.kind``), which run of
the integrator it was made from (``Run.run``: the parameters and their scales,
the status, the events) and gives its columns (:meth:`Run.time_series`).  So the
result types sit above their outputs (``to_xarray()``, ``plot()`` are methods that
reach down), and a new result type is one class with these three members.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

__all__ = ["Run", "FAST"]

#: The ``kind`` of a run of the fast axial subsystem (4.3)-(4.5).
FAST = "fast"


@runtime_checkable
class Run(Protocol):
    """A result of drillsim as its exports and plots read it.

    Attributes
    ----------
    kind : str
        What it is: the system of the run (a :class:`drillsim.Model`, ``"full"``,
        ``"rotation"``, ``"delay"``, ``"reduced"``, ``"top_drive"``) or :data:`FAST`
        (the fast axial subsystem (4.3)-(4.5) in its own variables).
    run : drillsim.SimulationResult
        The integrator's run it was made from (a SimulationResult is its own): its
        ``params`` (and their ``scales``), ``status``, ``message``, ``events``,
        ``stats``, ``dt`` and time range.
    """

    kind: str
    run: Any

    def time_series(self) -> tuple:
        """Its columns: ``(coordinate, coordinates, variables)``, each a
        :class:`drillsim.export.Variable` (:func:`drillsim.export.time_series`)."""
