"""Is the bit-speed oscillation still growing, and what is it growing to?

A run's stick-slip severity ``(max - min) / (2 mean)`` of the bit speed is the size
the oscillation reached when the run ended: for an oscillation that still grows it
is only a stage of its growth, small after a short run.  The operating map and every
summary in field units count such a run by what it grows to, with one rule,
:func:`projected_severity`, on the growth test of the stability maps
(:mod:`drillsim.classify`: the ratio ``r`` of the rms of ``phi'`` over the
second half of the measured window to that over the first, halves of equal bit
revolutions; growing when ``r > 1 + 0.1`` and the bit never stopped).
:func:`run_growth` applies it to one run of :func:`drillsim.simulate`.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING

import numpy as np

from .classify import classify_axial, classify_torsional, rms_ratio

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from .params import Params
    from .result import SimulationResult

__all__ = ["Growth", "projected_severity", "run_growth", "torsionally_unstable"]


def torsionally_unstable(params: Params) -> bool:
    """The paper's unstable torsional equilibrium: below ``omega_s`` with ``beta < 1``.

    Section 5.2: there ``G_a' < 0`` (the velocity weakening of the averaged friction)
    gives the torsional motion a negative damping that ``beta > 1`` would overcome.
    """
    return bool(params.omega0 < params.omega_s and params.beta < 1.0)


def projected_severity(severity: ArrayLike, torsional: ArrayLike, rms_ratio: ArrayLike,
                       unstable: ArrayLike) -> np.ndarray:
    """The severity a run counts with: its own, or, growing, what it is growing to.

    Where the torsional regime is ``growing`` the rms of ``phi'`` grew by the ratio ``r``
    (:func:`~drillsim.classify.rms_ratio`) from the first half of the window to the
    second.  There:

    - where the paper predicts an unstable torsional equilibrium (``unstable``: below
      ``omega_s`` with ``beta < 1``, section 5.2: ``G_a' < 0`` gives negative damping),
      the oscillation grows on until the stick or the nonlinearity stops it: ``inf``;
    - elsewhere (above ``omega_s`` the reduced model is marginal; the full model shows
      the slow amplification of section 5.4): the severity it would reach if it kept
      growing for as long again as the window (two halves), ``severity * r**2``.

    Elsewhere the severity itself.  All inputs of one shape.

    Returns
    -------
    ndarray of float
    """
    severity = np.asarray(severity, dtype=float)
    growing = np.asarray(torsional, dtype=str) == "growing"
    rms_ratio = np.where(growing, np.asarray(rms_ratio, dtype=float), 1.0)
    unstable = np.broadcast_to(np.asarray(unstable, dtype=bool), severity.shape)
    with np.errstate(invalid="ignore"):
        return np.where(growing & unstable, np.inf,
                        np.where(growing, severity * rms_ratio ** 2, severity))


@dataclasses.dataclass(frozen=True)
class Growth:
    """The growth test of one run's window and the severity it counts with.

    Attributes
    ----------
    rms_ratio : float
        ``rms(phi')`` over the window's second half over that over its first.
    torsional_regime : str
        The stability maps' torsional regime of the window (``growing``, ...).
    severity, severity_projected : float
        The severity reached, and the one counted (:func:`projected_severity`).
    """

    rms_ratio: float
    torsional_regime: str
    severity: float
    severity_projected: float

    @property
    def growing(self) -> bool:
        """The oscillation was still growing when the run ended."""
        return self.torsional_regime == "growing"

    def text(self) -> str:
        """``""``, or what the growth means, in words (for a summary)."""
        if not self.growing:
            return ""
        if math.isinf(self.severity_projected):
            return (f"growing (x{self.rms_ratio:.2f} from the first half of the run to the "
                    "second): below the axial-stability speed it grows on until the bit sticks")
        return (f"growing (x{self.rms_ratio:.2f} from the first half of the run to the second): "
                f"severity {self.severity_projected:.2f} if it grows as long again")


def _rms(t, v):
    if t.size < 2 or t[-1] <= t[0]:
        return 0.0
    return math.sqrt(float(np.sum(0.5 * (v[1:] ** 2 + v[:-1] ** 2) * np.diff(t)) / (t[-1] - t[0])))


def run_growth(result: SimulationResult, start: float = 0.0,
               severity: float | None = None) -> Growth:
    """The growth test of :mod:`drillsim.classify` on the window ``[start, end]`` of a run.

    Parameters
    ----------
    result : SimulationResult
        A run of the full model; its recorded samples are used (record every step for
        the rms to be accurate, ``record_every=1``, the default).
    start : float
        Start of the window (dimensionless time).
    severity : float, optional
        The window's severity; default from the samples.

    Returns
    -------
    Growth
        For a run that did not drill, bounced or failed: torsional regime ``none``.
    """
    p = result.params
    keep = result.t >= start
    t, dphi = result.t[keep], result.dphi[keep]
    if severity is None:
        speed = p.omega0 + dphi
        mean = float(np.mean(speed)) if speed.size else p.omega0
        severity = float((speed.max() - speed.min()) / (2 * mean)) if speed.size else 0.0
    events = [(e.t, str(e.kind)) for e in result.events if e.t >= start]
    axial = classify_axial(drilling=p.drilling, status=result.status, window_events=events)
    if t.size < 3 or axial in ("not_drilling", "bouncing", "failed"):
        return Growth(math.nan, "none", float(severity), float(severity))
    theta = p.omega0 * t + result.phi[keep]
    mid = int(np.searchsorted(theta, 0.5 * (theta[0] + theta[-1])))
    mid = min(max(mid, 1), t.size - 2)
    first, second = _rms(t[:mid + 1], dphi[:mid + 1]), _rms(t[mid:], dphi[mid:])
    stopped = result.mode[keep] == result.MODE_NAMES.index("torsional_stick")
    torsional = classify_torsional(axial=axial, window_events=events,
                                   torsional_stick_fraction=float(np.mean(stopped)),
                                   rms_first=first, rms_second=second)
    ratio = rms_ratio(first, second)
    projected = float(projected_severity(severity, torsional, ratio, torsionally_unstable(p)))
    return Growth(ratio, torsional, float(severity), projected)
