r"""Simulation of the fast axial subsystem (4.3)-(4.5) with a frozen delay.

The fast subsystem is the axial equation (3.1) with the delay frozen at
:math:`\bar\tau_n`, in the stretched time :math:`s = \tau\sqrt{n\psi}`:

.. math::

    w_1' &= w_2(s - \bar\tau_n) - w_2(s), \\
    w_2' &= w_1 + \lambda_n \bar g, \qquad
    \bar g = \tfrac12\,\bigl(1 - \operatorname{sign}(w_2 + \bar v_o)\bigr)
    \qquad (4.3)\text{-}(4.5)

with :math:`w_1 = u(s - \bar\tau_n) - u(s) - \bar v_o(\bar\tau_n - \bar\tau_{no})`
and :math:`w_2 = du/ds`.  It depends on four numbers only, ``(tb_n, vb0, tb_n0, lam_n)``.
drillsim runs it on the integrator core of the full model, with no second integrator: it is the
full model's axial dynamics under an imposed constant delay (``simulate(...,
delay=...)``) for the parameter set :func:`fast_params`, ``n = 1`` and
``psi = 1``, for which the stretched time is the model's own time, ``u' = w2``,
``w1 = vb0 tb_n0 - delta`` and ``lam_n gb = lam g``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..model import simulate, STRETCHED_STEP
from .. import _validation as V
from .. import accuracy
from ..params import Params
from ..protocol import FAST
from ..integrator import DEFAULT_TIME_LIMIT, check_duration

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence
    import pandas
    import xarray
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike
    from ..result import SimulationResult

__all__ = ["fast_params", "FastResult", "simulate_fast", "equilibrium_speed"]


def _positive(name, value):
    return V.real(name, value, gt=0)


def fast_params(vb0: float, tb_n0: float, lam_n: float) -> Params:
    """The parameter set whose axial dynamics under a frozen delay is the fast subsystem.

    ``n = 1``, ``psi = 1`` (so ``s = tau``), ``lam = lam_n``,
    ``W0 = lam_n + vb0 tb_n0`` and ``omega0 = 2 pi / tb_n0``, which give back
    ``v0 = vb0`` and ``tau_n0 = tb_n0``; ``beta = 0`` (torsion is not integrated).
    """
    vb0, tb_n0 = _positive("vb0", vb0), _positive("tb_n0", tb_n0)
    lam_n = V.real("lam_n", lam_n, ge=0)
    return Params(n=1, psi=1.0, beta=0.0, lam=lam_n, W0=lam_n + vb0 * tb_n0,
                  omega0=2.0 * math.pi / tb_n0)


def equilibrium_speed(tb_n: float, vb0: float, tb_n0: float) -> float:
    """``w2`` of the equilibrium, ``-vb0 (tb_n - tb_n0) / tb_n`` (section 4, after (4.6))."""
    tb_n, vb0, tb_n0 = _positive("tb_n", tb_n), _positive("vb0", vb0), _positive("tb_n0", tb_n0)
    return -vb0 * (tb_n - tb_n0) / tb_n


class FastResult:
    """A trajectory of the fast subsystem in its own variables.

    Attributes
    ----------
    s, w1, w2 : ndarray
        Stretched time and the state (4.3)-(4.4).
    friction : ndarray
        ``lam_n gb(w2)`` (4.5), with the Filippov value in stick.
    mode : ndarray of int
        As the ``mode`` of :class:`drillsim.SimulationResult` (slip_down, slip_up, axial_stick).
    events : list of (float, str)
        Mode switches.
    status : str
        ``finished``, ``bounced``, ``stopped`` or ``failed``.
    run : SimulationResult
        The underlying run of the core.
    kind : str
        ``"fast"`` (:data:`drillsim.protocol.FAST`): what it is, for the exports and
        plots (:class:`drillsim.protocol.Run`).
    """

    kind = FAST

    def __init__(self, run: SimulationResult, vb0: float, tb_n0: float) -> None:
        self.run = run
        self.status = run.status
        self.events = run.events
        self.s = run.t
        self.w2 = run.du
        self.w1 = vb0 * tb_n0 - run.delta
        self.friction = run.params.lam * run.g
        self.mode = run.mode

    @property
    def bounced(self) -> bool:
        return self.run.bounced

    def time_series(self) -> tuple:
        """Its columns: :func:`drillsim.export.time_series` (:class:`drillsim.protocol.Run`)."""
        from ..export import fast_series

        return fast_series(self)

    def numbers(self) -> dict:
        """``tb_n, vb0, tb_n0, lam_n, ds`` of the run (4.3)-(4.5), from its core run."""
        run = self.run
        p = run.params
        return {"tb_n": float(run.tau_n[0]), "vb0": p.v0, "tb_n0": p.tau_n0, "lam_n": p.lam,
                "ds": run.dt}

    def mean_friction(self) -> float:
        """Time mean of ``lam_n gb`` over the run, integrated by the core."""
        return self.run.summary()["mean_lambda_n_g"]

    # -- results as data (drillsim.export) ------------------------------------------------
    def to_xarray(self) -> xarray.Dataset:
        """The run as an :class:`xarray.Dataset` (needs ``pip install 'drillsim[xarray]'``).

        The coordinate ``s``, the variables ``w1``, ``w2``, ``friction`` and ``mode``
        (coded, CF ``flag_values`` / ``flag_meanings``), the events along ``event``, and
        ``tb_n``, ``vb0``, ``tb_n0``, ``lam_n``, ``ds``, the mean friction and the
        provenance as attributes (:mod:`drillsim.export`).
        """
        from ..export import to_xarray

        return to_xarray(self)

    def to_dataframe(self) -> pandas.DataFrame:
        """The samples as a ``pandas.DataFrame`` indexed by ``s`` (pandas needed)."""
        from ..export import to_dataframe

        return to_dataframe(self)

    def plot(self, quantities: Sequence[str] | None = None, *, fig: Figure | None = None) -> Figure:
        """``w2``, ``w1`` and the friction against ``s``; returns the
        :class:`matplotlib.figure.Figure` (:func:`drillsim.plotting.plot_time_series`)."""
        from ..plotting import plot_time_series

        return plot_time_series(self, fig=fig, quantities=quantities)

    def _repr_html_(self):
        from ..export import to_html

        return to_html(self)

    def __repr__(self):
        run = self.run
        return (f"FastResult(status={self.status!r}, s=[{run.t_start:g}, {run.t_final:g}], "
                f"ds={run.dt:.4g}, samples={self.s.size}, events={run.stats.events})")


#: The most anchors of the initial function on ``[-1.5 tb_n, 0]`` (160 MB of history).
MAX_HISTORY_ANCHORS = 4_000_000


def simulate_fast(tb_n: float, vb0: float, tb_n0: float, lam_n: float, s_end: float, *,
                  w2_history: Callable[[np.ndarray], ArrayLike] | None = None,
                  w2_0: float | None = None, ds: float | None = None, tol: float | None = None,
                  record_every: int = 1, stop_on: str | Iterable[str] = ()) -> FastResult:
    """Simulate the fast subsystem (4.3)-(4.5) from an initial function ``w2`` on ``[-tb_n, 0]``.

    Parameters
    ----------
    tb_n, vb0, tb_n0, lam_n : float
        Frozen delay, nominal speed and delay (stretched), and per-blade bluntness.
    s_end : float
        End of the run in stretched time.
    w2_history : callable, optional
        ``w2(s)`` for an array ``s <= 0``; default: the equilibrium
        :func:`equilibrium_speed`.  ``w1(0)`` follows from (4.6).
    w2_0 : float, optional
        ``w2`` at ``s = 0`` (may differ from ``w2_history(0)``); default
        ``w2_history(0) + 1e-3 vb0``, a small kick off the equilibrium.
    ds : float, optional
        A fixed step in stretched time (the full model's default is 0.05 there).
    tol : float, optional
        Without ``ds``, the relative accuracy asked of the run's summary values (the
        mean friction ``lam_n <gb>``...), 1e-4 by default: the step is chosen as by
        :func:`drillsim.simulate`, and ``result.run.error_estimate`` holds the estimate.
    record_every, stop_on
        As in :func:`drillsim.simulate`.

    Returns
    -------
    FastResult
    """
    p = fast_params(vb0, tb_n0, lam_n)
    tb_n = _positive("tb_n", tb_n)
    s_end = _positive("s_end", s_end)
    if ds is not None:
        ds = V.real("ds", ds, gt=0, lt=tb_n / 4, valid=f"0 < ds < tb_n/4 = {tb_n / 4:.6g}")
        if tol is not None:
            raise ValueError("give ds (a fixed step) or tol (an accuracy), not both")
    if w2_0 is not None:
        w2_0 = V.real("w2_0", w2_0)
    if w2_history is not None:
        V.callable_("w2_history", w2_history, "a callable w2(s)")
    # the run's length checked in its own names, before the initial function is sampled
    first = ds if ds is not None else accuracy.initial_step(
        p, accuracy.DEFAULT_TOL if tol is None else V.real("tol", tol, gt=0, lt=1))
    check_duration(s_end, first, DEFAULT_TIME_LIMIT, "ds")
    span = 1.5 * tb_n
    # the initial function as Hermite anchors a quarter step apart (a quarter of the
    # full model's default stretched step when the step is chosen for a tolerance)
    spacing = (ds or STRETCHED_STEP) / 4
    if span / spacing > MAX_HISTORY_ANCHORS:
        raise ValueError(
            f"tb_n = {tb_n:g} is out of range for this step: the initial function on "
            f"[-1.5 tb_n, 0] would need {span / spacing:.3g} anchors a quarter step apart; "
            f"valid range: tb_n <= {MAX_HISTORY_ANCHORS * spacing / 1.5:.6g}")
    m = max(int(math.ceil(span / spacing)) + 1, 9)
    s = np.linspace(-span, 0.0, m)
    if w2_history is None:
        w2 = np.full(m, equilibrium_speed(tb_n, vb0, tb_n0))
    else:
        w2, scalar = V.real_array("w2_history(s)", w2_history(s),
                                  valid=f"finite values on [-1.5 tb_n, 0] = [{-span:g}, 0]")
        if scalar:
            w2 = np.full(m, float(w2))
        elif w2.shape != (m,):
            raise ValueError(f"w2_history(s) must return one value per s (shape ({m},) for an "
                             f"array of {m} values of s); got shape {w2.shape}")
    # u(s) = -int_s^0 w2, by the trapezoid rule corrected with end slopes (O(h^4))
    from scipy.integrate import cumulative_simpson

    u = cumulative_simpson(w2, x=s, initial=0.0)
    u -= u[-1]
    if w2_0 is None:
        w2_0 = w2[-1] + 1e-3 * vb0
    anchors = np.column_stack([s, u, w2, np.zeros(m), np.zeros(m)])
    run = simulate(p, s_end, dt=ds, tol=tol, state0=(0.0, float(w2_0), 0.0, 0.0),
                   history=anchors, record_every=record_every, stop_on=stop_on,
                   delay=constant_delay(tb_n))
    return FastResult(run, vb0, tb_n0)


def constant_delay(value):
    def delay(tau):
        return np.full(np.shape(tau), value)

    delay.derivative = lambda tau: np.zeros(np.shape(tau))
    return delay
