"""The regime rules of a stability map: pure functions of one cell's run results.

The labels are members of :class:`drillsim.regimes.Regime` (each equal to its string,
e.g. ``"stick_slip"``, the string stored in arrays, stores and netCDF files).

Each cell of a sweep is one full-model run of ``revolutions`` bit revolutions,
cut into a transient and a measured window, the window itself cut into two
halves of equal revolutions (see :mod:`drillsim.sweeps.cell`).  The functions
here turn what those runs report (status, events, summary figures) into the
regime labels; they do no simulation, so every rule is testable on constructed
inputs.  ``docs/maps.md`` states the same rules in prose.

Axial regime (:func:`classify_axial`), first rule that applies:

1. ``not_drilling``: ``W0 <= lam`` (nothing is integrated).
2. ``bouncing``: the run stopped on bit bouncing, in the transient or in the window.
3. ``failed``: the integrator reported a failure (never seen on the paper's maps;
   kept apart so that it is never mistaken for a regime).
4. ``limit_cycle``: in the measured window the bit stuck axially or lost wearflat
   contact at least once (an ``axial_stick`` or ``slip_up`` event), or spent time
   in axial stick, or had nonzero mean friction ``lambda_n <g>``.
5. ``equilibrium``: none of that -- the wearflats stayed in contact and sliding
   (``g = 0``) through the whole window, i.e. the axial motion settled.

Torsional regime (:func:`classify_torsional`):

1. ``none``: the axial regime is ``not_drilling``, ``bouncing`` or ``failed``.
2. ``stick_slip``: the bit stopped turning in the window (a ``torsional_stick``
   event, or a nonzero torsional stick fraction).
3. Otherwise the ratio ``r = rms(phi')`` over the second half of the window divided
   by that over the first half decides, with the tolerance ``tol`` (0.1):

   - ``growing`` if ``r > 1 + tol``: the torsional equilibrium is unstable and the
     oscillation grows, but has not reached a stick within the window (it would
     with more revolutions; seen where ``W0 - lam`` is small and the velocity
     weakening weak);
   - axial ``equilibrium``: ``stable`` if ``r < 1 - tol`` (the torsional oscillation
     decays), else ``quasi_limit_cycle`` (it neither decays nor grows: the
     marginal regime of section 5.4, which needs the axial equilibrium);
   - axial ``limit_cycle``: ``stable`` if ``r <= 1 + tol``.  An axial limit cycle
     forces a fast, stationary ripple in ``phi'`` (the torque on bit oscillates
     with the axial cycle), so a decayed torsional mode shows as a *constant*
     rms, not a vanishing one.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from .events import Status
from .regimes import Regime

__all__ = ["AXIAL_REGIMES", "TORSIONAL_REGIMES", "RMS_TOLERANCE", "AXIAL_EVENT_KINDS",
           "classify_axial", "classify_torsional", "rms_ratio"]

#: Axial regime labels (their index is the code stored in arrays).
AXIAL_REGIMES = (Regime.NOT_DRILLING, Regime.BOUNCING, Regime.EQUILIBRIUM, Regime.LIMIT_CYCLE,
                 Regime.FAILED)
#: Torsional regime labels (their index is the code stored in arrays).
TORSIONAL_REGIMES = (Regime.NONE, Regime.STICK_SLIP, Regime.QUASI_LIMIT_CYCLE, Regime.STABLE,
                     Regime.GROWING)
#: Event kinds that mean axial stick-slip (stick, or loss of wearflat contact).
AXIAL_EVENT_KINDS = ("axial_stick", "slip_up")
#: Tolerance on the ratio of the rms of ``phi'`` between the two halves of the window.
RMS_TOLERANCE = 0.1


def rms_ratio(rms_first: float, rms_second: float) -> float:
    """``rms_second / rms_first``; 0 when both are 0 (at rest), ``inf`` when only the first is."""
    rms_first, rms_second = float(rms_first), float(rms_second)
    if not (math.isfinite(rms_first) and math.isfinite(rms_second)) \
            or rms_first < 0 or rms_second < 0:
        raise ValueError(f"rms values must be finite and >= 0, got {rms_first!r}, {rms_second!r}")
    if rms_first == 0.0:
        return 0.0 if rms_second == 0.0 else math.inf
    return rms_second / rms_first


def classify_axial(*, drilling: bool, status: str, window_events: Iterable = (),
                   axial_stick_fraction: float = 0.0, mean_lambda_n_g: float = 0.0) -> Regime:
    """The axial regime of one cell (rules in the module docstring).

    Parameters
    ----------
    drilling : bool
        ``W0 > lam``.
    status : str
        Status of the last run of the cell: ``finished``, ``bounced``, ``failed``
        or ``not_drilling``.
    window_events : iterable of (float, str)
        Events of the measured window.
    axial_stick_fraction, mean_lambda_n_g : float
        Summary figures of the measured window.

    Returns
    -------
    Regime
        One of :data:`AXIAL_REGIMES`.
    """
    if not drilling or status == Status.NOT_DRILLING:
        return Regime.NOT_DRILLING
    if status == Status.BOUNCED:
        return Regime.BOUNCING
    if status == Status.FAILED:
        return Regime.FAILED
    if status not in ("finished", "stopped"):
        raise ValueError(f"status: unknown run status {status!r}")
    if any(kind in AXIAL_EVENT_KINDS for _, kind in window_events):
        return Regime.LIMIT_CYCLE
    if axial_stick_fraction > 0.0 or mean_lambda_n_g > 0.0:
        return Regime.LIMIT_CYCLE
    return Regime.EQUILIBRIUM


def classify_torsional(*, axial: str, window_events: Iterable = (),
                       torsional_stick_fraction: float = 0.0, rms_first: float = 0.0,
                       rms_second: float = 0.0, tolerance: float = RMS_TOLERANCE) -> Regime:
    """The torsional regime of one cell (rules in the module docstring).

    Parameters
    ----------
    axial : str
        The cell's axial regime (:func:`classify_axial`).
    window_events : iterable of (float, str)
        Events of the measured window.
    torsional_stick_fraction : float
        Share of the window with the bit stopped.
    rms_first, rms_second : float
        ``rms(phi')`` over the first and the second half of the window.
    tolerance : float
        ``tol`` of the ratio test, in ``(0, 1)``.

    Returns
    -------
    Regime
        One of :data:`TORSIONAL_REGIMES`.
    """
    if axial not in AXIAL_REGIMES:
        raise ValueError(f"axial: unknown axial regime {axial!r}; valid: {', '.join(AXIAL_REGIMES)}")
    if not 0.0 < tolerance < 1.0:
        raise ValueError(f"tolerance = {tolerance!r} is out of range; valid range: 0 < tolerance < 1")
    if axial in (Regime.NOT_DRILLING, Regime.BOUNCING, Regime.FAILED):
        return Regime.NONE
    if torsional_stick_fraction > 0.0 or any(k == "torsional_stick" for _, k in window_events):
        return Regime.STICK_SLIP
    r = rms_ratio(rms_first, rms_second)
    if r > 1.0 + tolerance:
        return Regime.GROWING
    if axial == Regime.EQUILIBRIUM:
        return Regime.STABLE if r < 1.0 - tolerance else Regime.QUASI_LIMIT_CYCLE
    return Regime.STABLE
