"""The full model against the reduced model of section 5, over Figures 8-15.

The parameter sets of the figures (with the choices their captions leave open), and
the comparisons built on :mod:`drillsim.torsional.diagnostics`:

- :func:`full_model_law` -- the full model's own mean lost contact with the rotation
  held (Figure 9's points);
- :func:`std_sweeps`, :func:`sweep_points`, :func:`std_agreement`,
  :func:`regime_agreement` -- ``std(phi')`` of both models along the sweeps of Figures
  12 and 13, and how well they agree;
- :func:`peak_rate`, :func:`growth_comparison` -- growth rates of the torsional
  oscillation, linearised, reduced and full (Figure 14).

The periods of a run (Figures 11 and 15) are measured by :mod:`drillsim.cycles`.

Parameters the captions leave open
----------------------------------
No caption of Figures 12-15 gives ``lam``.  As long as the bit does not lift off both
models depend on ``W0`` and ``lam`` only through ``W0 - lam`` (checked in
``tests/test_torsional_model.py``).  drillsim takes ``W0 / lam = 1.5`` (as in its
``fig11`` preset, well inside the no-bouncing condition (4.20) ``W0 / lam < 2``).

Examples
--------
>>> from drillsim.torsional.comparison import FIG12, panel_params
>>> round(FIG12.W0 - FIG12.lam, 12), FIG12.W0 / FIG12.lam
(2.6, 1.5)
>>> panel_params("c", 6.0).omega0
6.0
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..cycles import event_times
from ..model import default_dt, simulate_fixed as simulate_full
from ..params import Params
from . import diagnostics as D
from .law import G_a
from .linear import equilibrium, growth_rate
from .reduced import simulate as simulate_reduced

if TYPE_CHECKING:
    from collections.abc import Sequence

__all__ = ["FIG8", "FIG9", "FIG10", "FIG12", "FIG14", "FIG15", "ANTIRESONANCE", "PANELS",
           "HORIZONS",
           "panel_params", "full_model_law", "std_sweeps", "sweep_points", "std_agreement",
           "regime_agreement", "peak_rate", "growth_comparison"]

#: Figures 8 and 11, drillsim's ``fig11`` preset (the caption of Figure 11, lam = 2.3 chosen).
FIG8 = Params.preset("fig11")
#: Figure 9, n = 6, W0 = 8, lam = 5.4 (caption); psi = 63.1 (omega_s = 9.17, caption).
FIG9 = Params(n=6, psi=63.1, beta=0.3, lam=5.4, W0=8.0, omega0=4.0)
#: Figure 10 (the caption gives no values), the ``fig11`` preset with omega0 swept.
FIG10 = Params.preset("fig11")
#: Figures 12 and 13, the captions' values, lam = 5.2 chosen (W0 / lam = 1.5).
FIG12 = Params(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0)
#: Figure 14, the caption's values with beta = 0.3 (a); lam = 4 chosen.
FIG14 = Params(n=6, psi=50.0, beta=0.3, lam=4.0, W0=6.0, omega0=5.0)
#: Figure 15, the caption's values, lam = 6.88 chosen (W0 / lam = 1.5).
FIG15 = Params(n=6, psi=63.1, beta=0.276, lam=6.88, W0=10.32, omega0=10.0)

#: The antiresonance zone of Figures 12-13 (section 6.1, "very low omega0"; Figure 16
#: is at omega0 = 1): drillsim takes omega0 <= 2, where the full model's torsional
#: oscillation does not grow at the rate of the reduced model (measured: it decays
#: at omega0 = 1).
ANTIRESONANCE = 2.0

#: The sweeps of Figures 12 and 13 around :data:`FIG12`.  The captions fix the base
#: case only; the text ties panels (b) and (c) to Figure 9 (psi and omega), and (5.6)
#: has a third dependence, on W0/lam - 1 (section 5.1): panel (a) sweeps W0 - lam
#: (lam = 5.2 fixed), (b) psi, (c) omega0; drillsim adds (d), beta (section 5.3's
#: design rule beta > 1).  ``symbol`` names the swept quantity in
#: :data:`drillsim.figures.notation.SYMBOLS`.
PANELS = {
    "a": {"name": "W0 - lam", "symbol": "W0-lam", "base": 2.6,
          "full": [0.5, 1.0, 1.5, 2.0, 2.6, 3.0, 3.5, 4.0, 4.5],
          "quick": [1.0, 2.6, 4.0]},
    "b": {"name": "psi", "symbol": "psi", "base": 63.1,
          "full": [10.0, 20.0, 30.0, 63.1, 100.0, 200.0, 500.0, 1000.0],
          "quick": [20.0, 63.1, 500.0]},
    "c": {"name": "omega0", "symbol": "omega0", "base": 3.0,
          "full": [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.5, 10.0],
          "quick": [1.0, 3.0, 6.0, 9.5]},
    "d": {"name": "beta", "symbol": "beta", "base": 0.3,
          "full": [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.1, 1.3],
          "quick": [0.0, 0.3, 1.3]},
}

#: The two horizons of Figures 12 (``T5``: T = 5 from rest) and 13 (``T130``: T = 130
#: from the equilibrium (5.10) with the kick ``phi'(0) = 1e-3 omega0``).
HORIZONS = {"T5": 5.0, "T130": 130.0}

_SERIES = ("full_settled", "full_nominal", "reduced_analytical", "reduced_numerical",
           "stick_full_settled", "stick_full_nominal", "stick_reduced_analytical")


def panel_params(panel: str, x: float) -> Params:
    """The parameters of the point ``x`` of the sweep ``panel`` (``"a"`` ... ``"d"``)."""
    if panel == "a":
        return FIG12.replace(W0=round(FIG12.lam + float(x), 12))
    if panel == "b":
        return FIG12.replace(psi=float(x))
    if panel == "c":
        return FIG12.replace(omega0=float(x))
    if panel == "d":
        return FIG12.replace(beta=float(x))
    raise ValueError(f"panel = {panel!r} is not valid; valid values: {', '.join(PANELS)}")


def full_model_law(params: Params, omega: float) -> float:
    """The full model's mean lost contact ``<g>`` with the rotation held at ``omega``.

    The axial limit cycle settled for ``max(60, 40 tau_n0)`` at constant rotation
    (:func:`~drillsim.torsional.diagnostics.settled_start`), averaged over its last quarter.
    """
    return D.settled_start(params.replace(omega0=float(omega))).mean_g


def std_sweeps(grids: dict, numerical: bool = True) -> dict:
    """``std(phi')`` of both models along the sweeps of Figures 12 and 13.

    Parameters
    ----------
    grids : dict
        The swept values of each panel of :data:`PANELS` (``{"a": [...], ...}``).
    numerical : bool
        Also run the reduced model with the numerical law in panel (c) below
        ``omega_s`` (about 10 s per point).

    Returns
    -------
    dict
        Flat: for each panel ``k``, ``k_x`` (the values); for each horizon ``h`` of
        :data:`HORIZONS`, ``k_h_full_settled``, ``k_h_full_nominal``,
        ``k_h_reduced_analytical``, ``k_h_reduced_numerical`` (NaN where not run) and
        the counts of torsional stick phases ``k_h_stick_*``
        (:func:`~drillsim.torsional.diagnostics.compare_std`); ``k_settled_g``,
        ``k_G_a``, ``k_equilibrium``, ``k_growth_rate``; and ``omega_s``.  A point shared
        by several panels (the base case) is computed once.
    """
    out, cache = {}, {}
    for key in PANELS:
        xs = np.array(grids[key], dtype=float)
        rows = []
        for x in xs:
            p = panel_params(key, x)
            laws = ("analytical", "numerical") if (numerical and key == "c"
                                                   and p.omega0 < p.omega_s) else ("analytical",)
            ident = (tuple(sorted(p.as_dict(scales=False).items())), laws)
            if ident not in cache:
                eq = equilibrium(p)[0]
                a = D.compare_std(p, HORIZONS["T5"], 0.0, 0.0, laws=laws)
                b = D.compare_std(p, HORIZONS["T130"], eq, 1e-3 * p.omega0, laws=laws)
                cache[ident] = (a, b, eq, growth_rate(p))
            rows.append(cache[ident])
        out[f"{key}_x"] = xs
        for tag, idx in (("T5", 0), ("T130", 1)):
            for name in _SERIES:
                out[f"{key}_{tag}_{name}"] = np.array([r[idx].get(name, np.nan) for r in rows],
                                                      dtype=float)
        out[f"{key}_settled_g"] = np.array([r[0]["settled_g"] for r in rows])
        out[f"{key}_G_a"] = np.array([G_a(panel_params(key, x).omega0, panel_params(key, x))
                                      for x in xs])
        out[f"{key}_equilibrium"] = np.array([r[2] for r in rows])
        out[f"{key}_growth_rate"] = np.array([r[3] for r in rows])
    out["omega_s"] = FIG12.omega_s
    return out


def sweep_points(data: dict, tag: str) -> list:
    """The distinct points of the sweeps (the base case appears in every panel) as dicts.

    ``data`` is :func:`std_sweeps`' dict, ``tag`` ``"T5"`` or ``"T130"``.  Each dict has
    ``panel``, ``x``, ``omega0``, ``full`` (settled start), ``nominal``, ``reduced``
    (analytical law), ``numerical``, ``stick_full``, ``stick_reduced`` and ``base``.
    """
    rows, seen = [], set()
    for key in PANELS:
        for i, x in enumerate(np.asarray(data[f"{key}_x"])):
            p = panel_params(key, x)
            ident = tuple(sorted(p.as_dict(scales=False).items()))
            if ident in seen:
                continue
            seen.add(ident)
            rows.append({
                "panel": key, "x": float(x), "omega0": p.omega0,
                "full": float(data[f"{key}_{tag}_full_settled"][i]),
                "nominal": float(data[f"{key}_{tag}_full_nominal"][i]),
                "reduced": float(data[f"{key}_{tag}_reduced_analytical"][i]),
                "numerical": float(data[f"{key}_{tag}_reduced_numerical"][i]),
                "stick_full": float(data[f"{key}_{tag}_stick_full_settled"][i]),
                "stick_reduced": float(data[f"{key}_{tag}_stick_reduced_analytical"][i]),
                "base": bool(abs(float(x) - PANELS[key]["base"]) < 1e-12),
            })
    return rows


def std_agreement(data: dict, tag: str, floor: float = 0.02, within: float = 0.30) -> dict:
    """Ratios full (axial cycle settled) / reduced (``G_a``) - 1 over the distinct points.

    Points where both models stay below ``floor`` are counted apart (a relative
    difference of two tiny numbers says nothing); the antiresonance zone
    (``omega0 <= ANTIRESONANCE``) is reported apart.

    Returns
    -------
    dict
        ``rel`` and ``rel_nominal`` (arrays, outside the zone, settled and nominal start),
        ``within`` (share of ``|rel| <= within``), ``anti`` (the points of the zone, as
        :func:`sweep_points`), ``both_small`` (count).
    """
    rel, rel_nom, anti, small = [], [], [], 0
    for r in sweep_points(data, tag):
        if max(r["full"], r["reduced"]) < floor:
            small += 1
            continue
        if r["omega0"] <= ANTIRESONANCE:
            anti.append(r)
        else:
            rel.append(r["full"] / r["reduced"] - 1)
            rel_nom.append(r["nominal"] / r["reduced"] - 1)
    rel = np.array(rel)
    return {"rel": rel, "rel_nominal": np.array(rel_nom), "anti": anti, "both_small": small,
            "within": float(np.mean(np.abs(rel) <= within)) if rel.size else math.nan}


def regime_agreement(data: dict, tag: str, factor: float = 2.0, floor: float = 0.1) -> dict:
    """Whether both models are in the same regime, and their std ratio, outside the zone.

    Returns
    -------
    dict
        ``points`` (outside the antiresonance zone), ``same_regime`` (count with torsional
        stick-slip in both or in neither), ``ratios`` (full / reduced where either exceeds
        ``floor``), ``within_factor`` (share of ratios within ``factor`` either way),
        ``base`` and ``anti`` (points, as :func:`sweep_points`).
    """
    rows = sweep_points(data, tag)
    outside = [r for r in rows if r["omega0"] > ANTIRESONANCE]
    same = sum(int((r["stick_full"] > 0) == (r["stick_reduced"] > 0)) for r in outside)
    ratios = np.array([r["full"] / r["reduced"] if r["reduced"] > 0 else np.inf
                       for r in outside if max(r["full"], r["reduced"]) >= floor])
    inside = (ratios <= factor) & (ratios >= 1 / factor)
    return {"points": len(outside), "same_regime": same, "ratios": ratios,
            "within_factor": float(np.mean(inside)) if ratios.size else math.nan,
            "base": next(r for r in rows if r["base"]),
            "anti": [r for r in rows if r["omega0"] <= ANTIRESONANCE]}


def peak_rate(t: np.ndarray, x: np.ndarray, limit: float) -> float:
    """Growth rate from the maxima of ``x`` while they stay below ``limit``.

    A least-squares line through ``log`` of the positive local maxima of ``x`` up to the
    first that reaches ``limit``; NaN with fewer than 3 maxima.
    """
    t, x = np.asarray(t), np.asarray(x)
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    i = i[x[i] > 0]
    keep = x[i] < limit
    if not np.all(keep):
        i = i[:np.argmin(keep)]
    if i.size < 3:
        return np.nan
    return float(np.polyfit(t[i], np.log(x[i]), 1)[0])


def growth_comparison(params: Params, t_end: float, every: Sequence[int] = (8, 4)) -> dict:
    """One case of Figure 14: the torsional oscillation of both models from (5.10).

    The full model from its default start (``nominal``) and from the equilibrium (5.10)
    with its axial cycle settled (``settled``), the reduced model from (5.10)
    (``reduced``), each with the kick ``phi'(0) = 1e-3 omega0``.

    Returns
    -------
    dict
        Flat: for each run ``r``, ``r_t``, ``r_dphi`` (every ``every[0]``-th sample, the
        reduced model's every ``every[1]``-th), ``r_sticks`` (torsional stick phases),
        ``r_amp_t``, ``r_amp`` (:func:`~drillsim.torsional.diagnostics.torsional_amplitude`);
        ``linear_rate`` (5.8), ``reduced_rate`` (:func:`peak_rate` of ``phi - phi_eq``
        below ``0.02 omega0``) and ``full_rate`` (the settled run's amplitude fitted
        between 1.3 times its first value and ``omega0/4`` when ``beta < 1``, between 0.01
        and 0.8 times its first value when it decays; NaN if the band holds fewer than 3).
    """
    eq = equilibrium(params)[0]
    kick = 1e-3 * params.omega0
    runs = {"nominal": simulate_full(params, t_end),
            "settled": simulate_full(params, t_end, **D.settled_start(params, eq, kick).kwargs()),
            "reduced": simulate_reduced(params, t_end, state0=(eq, kick),
                                        dt=default_dt(params))}
    out = {}
    for name, res in runs.items():
        step = every[1] if name == "reduced" else every[0]
        out[f"{name}_t"] = np.asarray(res.t)[::step]
        out[f"{name}_dphi"] = np.asarray(res.dphi)[::step]
        out[f"{name}_sticks"] = int(event_times(res, "torsional_stick").size)
        out[f"{name}_amp_t"], out[f"{name}_amp"] = D.torsional_amplitude(res)
    red = runs["reduced"]
    out["linear_rate"] = growth_rate(params)
    out["reduced_rate"] = peak_rate(red.t, red.phi - eq, 0.02 * params.omega0)
    tm, am = out["settled_amp_t"], out["settled_amp"]
    band = (1.3 * am[0], 0.25 * params.omega0) if params.beta < 1 else (0.01, 0.8 * am[0])
    try:
        out["full_rate"] = D.fit_growth(tm, am, *band).rate
    except ValueError:
        out["full_rate"] = np.nan
    return out

