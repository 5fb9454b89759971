"""The regimes of an operating map, in a driller's words, from a sweep cell's record.

A cell of :func:`drillsim.sweep` has an axial regime and a torsional regime
(:mod:`drillsim.classify`); a driller asks fewer, plainer questions: does the
bit drill, does it leave the rock, does it stop turning, does its speed swing, does it
vibrate axially?  :func:`field_regime` answers them with the first rule that applies:

1. ``not_drilling``: axial ``not_drilling`` (``W0 <= lam``: the wearflats carry the
   whole weight, the cutters do not bite; section 4.3).
2. ``bouncing``: axial ``bouncing`` (the depth of cut became negative, (2.19)).
3. ``failed``: axial ``failed`` (the cell gave no result; never a regime).
4. ``stick_slip``: torsional ``stick_slip`` (the bit stopped turning in the window).
5. ``torsional_vibration``: the bit never stopped but its speed swings: the stick-slip
   severity ``(max - min) / (2 mean)`` of the bit speed over the window exceeds
   :data:`STEADY_SEVERITY`, or will (:func:`~drillsim.growth.projected_severity`,
   the projection of every summary in field units too: an oscillation still
   growing below the axial-stability speed ``omega_s`` with ``beta < 1`` counts as
   unbounded, one growing above it by the severity it would reach at its measured rate
   for as long again as the window).  A steady bit speed needs the severity because the
   sweep labels a torsional oscillation that neither grows nor decays ``stable`` (with
   an axial limit cycle) or ``quasi_limit_cycle`` (with the axial equilibrium) whatever
   its size: a rms ratio cannot tell a saturated swing of the bit speed by 70 % from the
   small stationary ripple that an axial limit cycle forces (docs/maps.md).  And it
   needs the projection because what a growing oscillation shows at the end of a run is
   only a stage of its growth, small after a short run.
6. ``axial_vibration_only``: axial ``limit_cycle``: the bit turns steadily (severity
   at most :data:`STEADY_SEVERITY`) but vibrates axially (axial stick, losses of
   wearflat contact).
7. ``smooth``: axial ``equilibrium``: steady rotation and steady penetration.

The five regimes of the field (not drilling, bouncing, stick-slip, axial vibration
only, smooth) are rules 1, 2, 4, 6 and 7; ``torsional_vibration`` and ``failed`` name
what none of them describes honestly.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..growth import projected_severity
from ..regimes import FIELD_REGIMES, Regime
from ..classify import AXIAL_REGIMES, TORSIONAL_REGIMES

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["FIELD_REGIMES", "DRILLING_REGIMES", "STEADY_SEVERITY", "field_regime",
           "projected_severity"]

#: The regimes in which the bit drills on through the whole run.
DRILLING_REGIMES = (Regime.STICK_SLIP, Regime.TORSIONAL_VIBRATION, Regime.AXIAL_VIBRATION_ONLY,
                    Regime.SMOOTH)
#: Largest stick-slip severity of a steady bit speed (a swing of at most +-10 % of the mean).
STEADY_SEVERITY = 0.1


def field_regime(axial: ArrayLike, torsional: ArrayLike, severity: ArrayLike) -> np.ndarray:
    """The map regime of each cell (rules in the module docstring).

    Parameters
    ----------
    axial, torsional : array_like of str
        The sweep's labels (:data:`~drillsim.classify.AXIAL_REGIMES`,
        :data:`~drillsim.classify.TORSIONAL_REGIMES`), any shape.
    severity : array_like of float
        The severity each cell counts with (:func:`projected_severity`), same shape; read
        only where the bit drilled through the run (NaN elsewhere is fine).

    Returns
    -------
    ndarray of str
        Labels of :data:`FIELD_REGIMES`, the shape of the inputs.

    Raises
    ------
    ValueError
        For a label that is not a sweep regime, or a drilling cell whose severity is not
        a number >= 0 (``inf`` is one: an oscillation that grows on).
    """
    axial, torsional = np.asarray(axial, dtype=str), np.asarray(torsional, dtype=str)
    severity = np.asarray(severity, dtype=float)
    if not axial.shape == torsional.shape == severity.shape:
        raise ValueError(f"axial, torsional and severity must have one shape, got {axial.shape}, "
                         f"{torsional.shape} and {severity.shape}")
    for name, values, valid in (("axial", axial, AXIAL_REGIMES),
                                ("torsional", torsional, TORSIONAL_REGIMES)):
        unknown = sorted(set(np.unique(values)) - set(valid))
        if unknown:
            raise ValueError(f"{name}: unknown regime(s) {unknown}; valid: {', '.join(valid)}")
    drilled = np.isin(axial, ("equilibrium", "limit_cycle"))
    with np.errstate(invalid="ignore"):
        bad = drilled & ~(severity >= 0)
    if bad.any():
        raise ValueError(f"severity = {float(severity[bad][0])!r} at a drilling cell; valid: a "
                         "number >= 0")
    with np.errstate(invalid="ignore"):
        swings = drilled & (severity > STEADY_SEVERITY)
    return np.select(
        [axial == "not_drilling", axial == "bouncing", axial == "failed",
         torsional == "stick_slip", swings, axial == "limit_cycle"],
        ["not_drilling", "bouncing", "failed", "stick_slip", "torsional_vibration",
         "axial_vibration_only"], default="smooth").astype(str)
