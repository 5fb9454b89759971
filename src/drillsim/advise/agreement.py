"""The paper's analytical lines against the simulated regimes of an operating map.

As Figures 6 and 7 do for the dimensionless maps (section 4.3), each line of
:func:`drillsim.field.boundaries` is a prediction about the map's axial regimes:

- below the wearflat weight ``W_f`` (``W0 <= lam``) the bit does not drill;
- below the axial-stability speed ``Omega_s`` (``omega_s``) the bit bounces exactly
  where the weight on bit is at least ``2 W_f`` ((4.20));
- above ``Omega_s`` the axial equilibrium is stable (no axial vibration, no bouncing).

:func:`boundary_agreement` counts, for each start, the points on the predicted side.
The predictions assume nominal rotation (no torsional vibration); the paper's own maps
start near the equilibrium, so it is from that start that they apply.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..sweeps import START_DIM

if TYPE_CHECKING:
    import xarray

__all__ = ["boundary_agreement"]


def boundary_agreement(ds: xarray.Dataset) -> dict:
    """How many points of an operating map lie on the side of each line the paper predicts.

    Parameters
    ----------
    ds : xarray.Dataset
        An operating map (:func:`~drillsim.advise.operating_map`).

    Returns
    -------
    dict of str -> dict
        Per start: ``not_drilling`` (points below ``W_f`` and points not drilling,
        ``mismatch`` where the two differ), ``bouncing`` (drilling points below
        ``Omega_s`` that did not fail: ``cells``, ``agree`` = share where "bounced"
        equals "WOB >= 2 W_f", ``bounced_not_predicted``, ``predicted_not_bounced``) and
        ``equilibrium`` (drilling points above ``Omega_s``: ``cells``, ``share`` in the
        axial equilibrium).
    """
    a = ds.attrs
    w_f, w_bounce = a["boundary_not_drilling_wob_kn"], a["boundary_bouncing_wob_kn"]
    omega_s = a["boundary_axial_stability_rpm"]
    rpm, wob = np.meshgrid(ds["rpm"].values, ds["wob_kn"].values, indexing="ij")
    out = {}
    for k, start in enumerate(ds[START_DIM].values):
        axial = ds["axial_regime"].values[..., k]
        below_wf = wob <= w_f
        not_drilling = axial == "not_drilling"
        drilling = ~not_drilling & (axial != "failed")
        slow = drilling & (rpm < omega_s)
        bounced = axial == "bouncing"
        predicted = wob >= w_bounce
        fast = drilling & (rpm > omega_s)
        n_slow, n_fast = int(slow.sum()), int(fast.sum())
        out[str(start)] = {
            "not_drilling": {"below_line": int(below_wf.sum()), "points": int(not_drilling.sum()),
                             "mismatch": int((below_wf != not_drilling).sum())},
            "bouncing": {"cells": n_slow,
                         "agree": float((bounced == predicted)[slow].mean()) if n_slow else np.nan,
                         "bounced_not_predicted": int((bounced & ~predicted & slow).sum()),
                         "predicted_not_bounced": int((~bounced & predicted & slow).sum())},
            "equilibrium": {"cells": n_fast,
                            "share": float((axial == "equilibrium")[fast].mean()) if n_fast
                            else np.nan},
        }
    return out
