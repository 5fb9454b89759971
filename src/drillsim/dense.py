"""Dense output: the state of a run at any time, from its Hermite anchors.

The integrator keeps the past as cubic Hermite anchors ``(t, u, u', phi, phi')``
(:mod:`drillsim.history`): between two anchors ``u`` is the cubic Hermite of its
values and of its rates ``u'``, and so is ``phi``.  A run recorded at every step
(``record_every=1``, the default of :func:`drillsim.simulate`) holds these very anchors
at every grid point, and :class:`DenseOutput` interpolates them the same way, with the
same cubic (:func:`drillsim.history.hermite` and ``hermite_slope``, evaluated on arrays):

- at a recorded time it returns the recorded sample exactly (to the last bit);
- ``u`` and ``phi`` between samples are accurate to ``O(dt^4)``, the order of the RK4
  integrator, so the interpolation does not lower the accuracy of the run;
- ``u'`` and ``phi'`` between samples are the rates of those cubics, accurate to
  ``O(dt^3)`` (``O(dt^4)`` at the midpoints of the steps).

The orders hold on the grid intervals where the motion is smooth.  A mode switch (an
event of ``result.events``) cuts its grid step in the integrator, and the history gets
an anchor at the switch; the record does not (it samples the grid).  On the one grid
interval that holds a switch the cubic spans a kink of the trajectory (a jump of ``u''``
or ``phi''``, or of ``u'`` where the bit stops turning, (2.17)), so it is only first-order
there; :meth:`DenseOutput.smooth` tells which times lie on such an interval.  Why not the
history itself: its ring buffer keeps only the anchors that the delay (2.12) can still
reach (about one blade passage), not the whole run; see ``docs/numerics.md``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import history as _history

if TYPE_CHECKING:
    from numpy.typing import ArrayLike
    from .result import SimulationResult

__all__ = ["hermite", "hermite_slope", "DenseOutput", "t_eval_values"]

#: The history's cubic Hermite (:func:`drillsim.history.hermite`) as plain numpy code, for
#: arrays (the compiled kernel function takes scalars; same formula, same source).
hermite = getattr(_history.hermite, "py_func", _history.hermite)
#: The rate of :data:`hermite` (:func:`drillsim.history.hermite_slope`), on arrays.
hermite_slope = getattr(_history.hermite_slope, "py_func", _history.hermite_slope)

#: Relative slack on the sample spacing that still counts as one grid step.
_STEP_SLACK = 1e-9


class DenseOutput:
    """The piecewise cubic Hermite of a run's samples: ``sol(t) -> (u, u', phi, phi')``.

    Parameters
    ----------
    t : array_like, shape (m,)
        Sample times, increasing, ``m >= 2``.
    u, du, phi, dphi : array_like, shape (m,)
        The state at those times (NaN ``u``, ``u'`` for the reduced model give NaN).
    switches : array_like, optional
        Times of the mode switches of the run (see :meth:`smooth`).
    """

    def __init__(self, t: ArrayLike, u: ArrayLike, du: ArrayLike, phi: ArrayLike,
                 dphi: ArrayLike, switches: ArrayLike = ()) -> None:
        self.t = np.asarray(t, dtype=float)
        if self.t.ndim != 1 or self.t.size < 2:
            raise ValueError(f"t: dense output needs at least two samples, got {self.t.size}")
        if not np.all(np.diff(self.t) > 0):
            raise ValueError("t: the sample times must be strictly increasing")
        self.y = np.array([u, du, phi, dphi], dtype=float)
        if self.y.shape != (4, self.t.size):
            raise ValueError(f"u, du, phi, dphi must each have the shape of t {self.t.shape}")
        self.switches = np.sort(np.asarray(switches, dtype=float).ravel())

    @classmethod
    def from_result(cls, result: SimulationResult) -> DenseOutput:
        """The dense output of a run recorded at every step.

        Raises
        ------
        ValueError
            If the run has fewer than two samples or was not recorded at every step
            (``record_every=1``): samples further apart than one step ``dt`` are not the
            integrator's anchors, and a cubic through them would not have its accuracy.
        """
        t = np.asarray(result.t)
        if t.size < 2:
            raise ValueError("sol: the run has fewer than two samples (not drilling, or "
                             "record_every=0); run with record_every=1")
        widest = float(np.max(np.diff(t)))
        if widest > result.dt * (1.0 + _STEP_SLACK):
            raise ValueError(f"sol: needs a run recorded at every step (record_every=1); its "
                             f"samples are up to {widest / result.dt:.3g} steps apart")
        return cls(t, result.u, result.du, result.phi, result.dphi,
                   [e[0] for e in result.events])

    @property
    def span(self) -> tuple:
        """``(first, last)`` time the output covers."""
        return float(self.t[0]), float(self.t[-1])

    def _interval(self, t):
        t = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(t)) or np.any(t < self.t[0]) or np.any(t > self.t[-1]):
            bad = t[~(np.isfinite(t) & (t >= self.t[0]) & (t <= self.t[-1]))].ravel()[0]
            lo, hi = self.span
            raise ValueError(f"t = {float(bad)!r} is out of range; valid range: {lo!r} <= t <= "
                             f"{hi!r} (the run's samples)")
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, self.t.size - 2)
        return t, i

    def __call__(self, t: ArrayLike) -> np.ndarray:
        """The state ``(u, u', phi, phi')`` at ``t`` (a time or an array of times).

        Returns
        -------
        ndarray, shape (4,) + shape of ``t``

        Raises
        ------
        ValueError
            For a time outside :attr:`span` (or not finite).
        """
        t, i = self._interval(t)
        t0, h = self.t[i], self.t[i + 1] - self.t[i]
        s = (t - t0) / h
        u0, du0, p0, dp0 = self.y[:, i]
        u1, du1, p1, dp1 = self.y[:, i + 1]
        return np.array([hermite(u0, u1, du0, du1, h, s), hermite_slope(u0, u1, du0, du1, h, s),
                         hermite(p0, p1, dp0, dp1, h, s), hermite_slope(p0, p1, dp0, dp1, h, s)])

    def smooth(self, t: ArrayLike) -> np.ndarray:
        """True where ``t`` lies on a sample interval that holds no mode switch.

        There the stated orders hold; on an interval holding a switch (strictly
        inside it) the cubic spans a kink of the trajectory.
        """
        t, i = self._interval(t)
        lo, hi = self.t[i], self.t[i + 1]
        first = np.searchsorted(self.switches, lo, side="right")
        last = np.searchsorted(self.switches, hi, side="left")
        return last <= first


def t_eval_values(t_eval: ArrayLike, t_end: float, record_every: int) -> np.ndarray:
    """Validate the ``t_eval`` of :func:`drillsim.simulate` before any work.

    A 1-d array of finite, non-decreasing times in ``[0, t_end]``; the run must be
    recorded at every step (``record_every=1``) for its dense output.
    """
    try:
        values = np.asarray(t_eval, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"t_eval: give a sequence of times, got {t_eval!r}") from None
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"t_eval: give a non-empty 1-d sequence of times, got shape "
                         f"{values.shape}")
    bad = ~(np.isfinite(values) & (values >= 0.0) & (values <= t_end))
    if bad.any():
        raise ValueError(f"t_eval: the time {float(values[bad][0])!r} is out of range; valid "
                         f"range: 0 <= t <= t_end = {t_end:g}")
    if np.any(np.diff(values) < 0):
        raise ValueError("t_eval: the times must be sorted (non-decreasing)")
    if record_every != 1:
        raise ValueError(f"t_eval needs record_every=1 (the dense output interpolates every "
                         f"step), got record_every={record_every!r}")
    return values
