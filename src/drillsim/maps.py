"""Stability maps of the paper: Figures 6, 7 and 21 (section 4.3 and 6.2.1).

Each figure is a computation (``figNN_data``: a :func:`drillsim.sweep` over the
figure's grid, returning a :class:`~drillsim.sweeps.SweepResult`) and numbers derived
from it (:func:`bouncing_transition`, :func:`prediction_agreement`,
:func:`equilibrium_share`, :func:`transition_shift`); the drawings are in
:mod:`drillsim.figures.maps`.  The grids, their ranges and the choices the captions
leave open are stated in ``docs/maps.md``.

The predictions drawn over the maps are the paper's, computed here from their
formulas: no bouncing while ``W0 / lam < 2`` (4.20), and a stable axial
equilibrium above ``omega_s = 2 sqrt(2 psi / n)`` (section 4.3).
"""

from __future__ import annotations

import typing

import numpy as np

from .params import Params
from .sweeps import SweepResult, sweep

if typing.TYPE_CHECKING:
    from collections.abc import Sequence

__all__ = ["FIG06_BASE", "FIG07_BASE", "FIG21_BASE", "FIG06_STRETCHED_STEP", "QUICK",
           "fig06_data", "fig06_dt", "fig07_data",
           "fig21_data", "predicted_axial_regime", "prediction_agreement",
           "bouncing_transition", "Transition", "equilibrium_share", "transition_shift"]

#: Figure 6's caption gives n = 6, beta = 0.276, omega0 = 4, psi = 63.1 (W0 and lam are swept).
FIG06_BASE = Params(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0)
#: Figure 7's caption gives n = 6, beta = 0.43, lam = 4.2 (omega0, W0 and psi are swept).
FIG07_BASE = Params(n=6, psi=63.1, beta=0.43, lam=4.2, W0=6.0, omega0=4.0)
#: Figure 21's caption gives n = 6, beta = 0.276, psi = 63.1; the caption gives no lam:
#: drillsim uses lam = 2.3, the value of its ``fig11`` preset.
FIG21_BASE = Params(n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44, omega0=4.0)

#: The stretched step ``dt sqrt(n psi)`` of Figure 6's map, above the maps' 0.15
#: (:data:`drillsim.sweeps.cell.MAP_STRETCHED_STEP`): on the 100 x 100 map every one of the
#: 10000 cells has the regime it has at 0.15, in three quarters of the time
#: (``benchmarks/bench_sweep.py`` checks it on every run; ``docs/maps.md``).
FIG06_STRETCHED_STEP = 0.25

#: Resolutions of ``--quick`` (each map well under a minute on two cores).
QUICK = {"fig06": 20, "fig07": (10, 8), "fig21": (12, 10)}


def _axis(lo, hi, n):
    return np.round(np.linspace(lo, hi, int(n)), 10)


def fig06_data(resolution: int = 100, *, revolutions: float = 300,
               W0_range: tuple[float, float] = (0.1, 10.0),
               lam_range: tuple[float, float] = (0.1, 10.0), **sweep_kwargs) -> SweepResult:
    """Figure 6: the axial regimes in the (W0, lam) plane.

    Parameters
    ----------
    resolution : int
        Cells per axis (default 100: 100 x 100 cells, W0 and lam in steps of 0.1).
    revolutions : float
        Bit revolutions per cell (the paper: 300).
    W0_range, lam_range : (float, float)
        Ranges of the axes (inclusive).
    **sweep_kwargs
        Passed to :func:`drillsim.sweep` (``executor``, ``store``, ``progress``, ``dt``, ...).
        Without ``dt`` or ``tol`` the step is :data:`FIG06_STRETCHED_STEP`
        ``/ sqrt(n psi)`` (n and psi are not swept here).

    Returns
    -------
    SweepResult
        Dimensions ``(W0, lam)``.
    """
    if sweep_kwargs.get("dt") is None and sweep_kwargs.get("tol") is None:
        sweep_kwargs["dt"] = fig06_dt()
    return sweep(FIG06_BASE, W0=_axis(*W0_range, resolution), lam=_axis(*lam_range, resolution),
                 revolutions=revolutions, **sweep_kwargs)


def fig06_dt() -> float:
    """Figure 6's step: ``FIG06_STRETCHED_STEP / sqrt(n psi)``, at most ``tau_n0 / 20``."""
    return min(FIG06_STRETCHED_STEP / FIG06_BASE.sqrt_npsi, FIG06_BASE.tau_n0 / 20.0)


def fig07_data(resolution: tuple[int, int] = (40, 40), *,
               psis: Sequence[float] = (30.0, 63.1, 120.0), revolutions: float = 300,
               omega0_range: tuple[float, float] = (1.0, 16.0),
               W0_range: tuple[float, float] = (2.1, 14.7), **sweep_kwargs) -> SweepResult:
    """Figure 7: the axial regimes in the (omega0, W0) plane for several psi.

    Parameters
    ----------
    resolution : (int, int)
        Cells along omega0 and along W0.
    psis : sequence of float
        The values of psi (one panel each); ``omega_s = 9.17`` for psi = 63.1.
    omega0_range, W0_range : (float, float)
        Ranges of the axes; the default W0 range is ``lam * [0.5, 3.5]``.
    **sweep_kwargs
        Passed to :func:`drillsim.sweep`.

    Returns
    -------
    SweepResult
        Dimensions ``(psi, omega0, W0)``.
    """
    n_omega, n_w = resolution
    return sweep(FIG07_BASE, psi=list(psis), omega0=_axis(*omega0_range, n_omega),
                 W0=_axis(*W0_range, n_w), revolutions=revolutions, **sweep_kwargs)


def fig21_data(resolution: tuple[int, int] = (45, 40), *, revolutions: float = 300,
               omega0_range: tuple[float, float] = (1.0, 12.0),
               ratio_range: tuple[float, float] = (1.05, 4.0), base: Params = FIG21_BASE,
               **sweep_kwargs) -> SweepResult:
    """Figure 21: the bouncing transition against omega0 (section 6.2.1).

    Parameters
    ----------
    resolution : (int, int)
        Cells along omega0 and along ``W0 / lam``.
    omega0_range : (float, float)
        Range of omega0; ``omega_s = 9.17`` for the caption's psi = 63.1, n = 6.
    ratio_range : (float, float)
        Range of ``W0 / lam``; ``W0 = lam * ratio`` at the base's ``lam``.
    base : Params
        The fixed parameters (caption: n = 6, beta = 0.276, psi = 63.1; lam = 2.3).
    **sweep_kwargs
        Passed to :func:`drillsim.sweep`.

    Returns
    -------
    SweepResult
        Dimensions ``(omega0, W0)``.
    """
    n_omega, n_ratio = resolution
    W0 = np.round(base.lam * np.linspace(*ratio_range, int(n_ratio)), 10)
    return sweep(base, omega0=_axis(*omega0_range, n_omega), W0=W0, revolutions=revolutions,
                 **sweep_kwargs)


# -- numbers derived from a map ----------------------------------------------------

def predicted_axial_regime(params: Params) -> str:
    """The axial regime section 4.3 predicts (nominal delay, no torsional vibration).

    ``not_drilling`` if ``W0 <= lam``; ``equilibrium`` if ``omega0 > omega_s``
    (``tb_n0 < pi / sqrt(2)``); ``bouncing`` if ``W0 / lam >= 2`` (4.20 fails);
    ``limit_cycle`` otherwise.
    """
    if not params.drilling:
        return "not_drilling"
    if params.omega0 > params.omega_s:
        return "equilibrium"
    if params.W0 >= 2.0 * params.lam:
        return "bouncing"
    return "limit_cycle"


def prediction_agreement(result: SweepResult) -> dict:
    """How often the map's bouncing / not bouncing agrees with section 4.3's prediction.

    Examples
    --------
    >>> from drillsim import maps, sweep
    >>> small = sweep(maps.FIG06_BASE, W0=[3.0, 5.0], lam=[2.0, 3.0], revolutions=30,
    ...               progress=False)
    >>> small.axial_regime.ravel().tolist()
    ['limit_cycle', 'not_drilling', 'bouncing', 'limit_cycle']
    >>> maps.prediction_agreement(small)["agree"]
    1.0

    Returns
    -------
    dict
        ``cells`` (drilling cells that did not fail), ``agree`` (share where
        "bounced" equals "predicted to bounce"), ``bounced_not_predicted`` and
        ``predicted_not_bounced`` (counts), and ``failed`` (cells the integrator
        could not finish, left out).
    """
    axial = result.axial_regime.ravel()
    n_cells = n_agree = bnp = pnb = 0
    for flat, regime in enumerate(axial):
        if regime in ("not_drilling", "failed"):
            continue
        p = result.params_at(np.unravel_index(flat, result.shape))
        predicted = predicted_axial_regime(p) == "bouncing"
        bounced = regime == "bouncing"
        n_cells += 1
        n_agree += predicted == bounced
        bnp += bounced and not predicted
        pnb += predicted and not bounced
    return {"cells": n_cells, "agree": n_agree / n_cells if n_cells else float("nan"),
            "bounced_not_predicted": bnp, "predicted_not_bounced": pnb,
            "failed": int(np.sum(axial == "failed"))}


class Transition(typing.NamedTuple):
    """The bouncing transition along ``W0 / lam``, one value per cell of another axis."""

    across: str                #: the other axis (e.g. ``"lam"`` or ``"omega0"``)
    values: np.ndarray         #: its values
    last_drilling: np.ndarray  #: largest W0/lam below ``first_bouncing`` that did not bounce
    first_bouncing: np.ndarray  #: smallest W0/lam that bounced (NaN where none did)
    estimate: np.ndarray       #: midpoint of the two (NaN where undefined)


def bouncing_transition(result: SweepResult, across: str) -> Transition:
    """The smallest ``W0 / lam`` that bounces, for each value of the axis ``across``.

    ``result`` must have ``W0`` among its dimensions and exactly one other
    (``across``); ``lam`` is that axis or the base's.  Cells that failed are
    skipped.  Where the bouncing region is not one interval the *first* bouncing
    ratio is reported.
    """
    if set(result.dims) != {"W0", across}:
        raise ValueError(f"bouncing_transition needs a result over (W0, {across}), "
                         f"got {result.dims}")
    regimes = result.axial_regime
    if result.dims[0] != "W0":
        regimes = regimes.T
    W0 = result.coords["W0"]
    values = result.coords[across]
    last = np.full(values.size, np.nan)
    first = np.full(values.size, np.nan)
    for j, v in enumerate(values):
        lam = v if across == "lam" else result.base.lam
        ratio = W0 / lam
        column = regimes[:, j]
        order = np.argsort(ratio)
        for i in order:
            if column[i] == "bouncing":
                first[j] = ratio[i]
                break
            if column[i] in ("limit_cycle", "equilibrium"):
                last[j] = ratio[i]
    estimate = np.where(np.isfinite(first) & np.isfinite(last), 0.5 * (first + last), np.nan)
    return Transition(across, values, last, first, estimate)


def equilibrium_share(result: SweepResult) -> dict:
    """How many drilling cells above ``omega_s`` are in the stable axial equilibrium (Figure 7).

    ``result`` is swept over ``psi`` and ``omega0`` (and any other axis); ``omega_s`` is
    taken at each cell's ``psi`` (section 4.3: the equilibrium is stable above it).

    Returns
    -------
    dict
        ``cells`` (drilling cells above ``omega_s`` that did not fail), ``equilibrium``
        (those in the equilibrium) and ``share`` (their ratio, NaN without cells).
    """
    cells = equilibrium = 0
    for flat, regime in enumerate(result.axial_regime.ravel()):
        if regime in ("not_drilling", "failed"):
            continue
        p = result.params_at(np.unravel_index(flat, result.shape))
        if p.omega0 > p.omega_s:
            cells += 1
            equilibrium += regime == "equilibrium"
    return {"cells": cells, "equilibrium": equilibrium,
            "share": equilibrium / cells if cells else float("nan")}


def transition_shift(result: SweepResult, low: float = 0.6,
                     high: tuple[float, float] = (0.75, 1.0)) -> dict:
    """The bouncing transition far below ``omega_s`` against just below it (Figure 21).

    Parameters
    ----------
    result : SweepResult
        Swept over ``(omega0, W0)`` (Figure 21).
    low : float
        Speeds below ``low * omega_s`` are "low".
    high : (float, float)
        Speeds between ``high[0] * omega_s`` and ``high[1] * omega_s`` are "near".

    Returns
    -------
    dict
        ``low_median`` (median first bouncing ``W0 / lam`` at low speed, NaN if none
        bounced), ``near_min`` (smallest first bouncing ratio near ``omega_s``, NaN if
        none bounced there), ``moved`` (the transition moved up by more than 0.1, or
        vanished within the map, near ``omega_s``), ``ratio_step`` (the grid's step of
        ``W0 / lam``) and ``omega_s``.
    """
    tr = bouncing_transition(result, "omega0")
    omega_s = result.base.omega_s
    low_values = tr.first_bouncing[tr.values < low * omega_s]
    near = tr.first_bouncing[(tr.values > high[0] * omega_s) & (tr.values < high[1] * omega_s)]
    low_median = float(np.nanmedian(low_values)) if np.isfinite(low_values).any() else np.nan
    near_min = float(np.nanmin(near)) if np.isfinite(near).any() else np.nan
    moved = (not np.isfinite(near).any()) or near_min > low_median + 0.1
    ratios = result.coords["W0"] / result.base.lam
    return {"low_median": low_median, "near_min": near_min, "moved": bool(moved),
            "ratio_step": float(np.median(np.diff(np.sort(ratios)))), "omega_s": omega_s}
