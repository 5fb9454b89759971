r"""The operating map of a rig in field units: regimes per start, the paper's lines, the window.

:func:`plot_operating_map` (:func:`drillsim.advise.plot.plot_operating_map`, drawn by
:mod:`drillsim.drawing.operating_map`) draws an operating map
(:func:`drillsim.advise.operating_map`):
one panel of regimes per start, with the analytical lines of
:func:`drillsim.field.boundaries` drawn over them (the axial-stability speed
$\omega_o^s$ as an RPM, the wearflat weight $\mathcal{W}_o = \lambda$ and the bouncing
weight $\mathcal{W}_o = 2\lambda$ as a WOB, and whether $\beta > 1$) and the points where
the starts disagree marked; then the rate of penetration with the safe window of each
start and its fastest point.  The gallery entry ``operating-map`` is the worked field
case of ``docs/drillers.md`` (beyond the paper), with the paper's lines measured against
the simulated regimes as Figures 6 and 7 do.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..advise import DEFAULT_STARTS, map_dataset, operating_sweep
from ..advise.agreement import boundary_agreement
from ..advise.plot import plot_operating_map
from ..claims import Claim, Verdict
from ..drawing.operating_map import REGIME_COLORS, REGIME_TEXT
from . import GalleryEntry

if TYPE_CHECKING:
    import xarray
    from matplotlib.figure import Figure

__all__ = ["REGIME_COLORS", "REGIME_TEXT", "plot_operating_map", "operating_map_data",
           "operating_map_figure", "operating_map_verdict", "pack_map", "unpack_map",
           "WORKED_RIG", "GALLERY"]

#: The bundled rig (:func:`drillsim.field.bundled_rigs`) of the worked field case of
#: docs/drillers.md, from published values.
WORKED_RIG = "well-b-pdc-8.5in"


# -- the gallery entry: the worked field case --------------------------------------

def pack_map(ds: xarray.Dataset) -> dict:
    """An operating map as a flat dict of arrays and numbers (a gallery's data file)."""
    data = {"dims": [list(ds[v].dims) for v in ds.data_vars],
            "names": list(ds.data_vars), "coords": list(ds.coords),
            "coord_dims": [list(ds[c].dims) for c in ds.coords], "attrs": dict(ds.attrs)}
    data.update({f"var_{k}": np.asarray(ds[k].values) for k in ds.data_vars})
    data.update({f"coord_{k}": np.asarray(ds[k].values) for k in ds.coords})
    return data


def unpack_map(data: dict) -> xarray.Dataset:
    """Inverse of :func:`pack_map`."""
    import xarray as xr

    variables = {k: (tuple(d), np.asarray(data[f"var_{k}"]))
                 for k, d in zip(data["names"], data["dims"])}
    coords = {k: (tuple(d), np.asarray(data[f"coord_{k}"]))
              for k, d in zip(data["coords"], data["coord_dims"])}
    return xr.Dataset(variables, coords=coords, attrs=dict(data["attrs"]))


def _worked_rig():
    from ..field import load_rig

    return load_rig(WORKED_RIG)


def operating_map_data(quick: bool = False) -> dict:
    """The worked case's map: 50 x 50 points (``quick``: 12 x 10, 100 revolutions), two starts."""
    rig = _worked_rig()
    lo, hi = rig.operating.rpm
    wlo, whi = rig.operating.wob_kn
    shape, kw = ((12, 10), {"revolutions": 100}) if quick else ((50, 50), {})
    rpm, wob = np.linspace(lo, hi, shape[0]), np.linspace(wlo, whi, shape[1])
    result = operating_sweep(rig, rpm, wob, starts=DEFAULT_STARTS, progress=False, **kw)
    return pack_map(map_dataset(rig, result, rpm=rpm, wob=wob))


def operating_map_figure(data: dict | None = None, quick: bool = False) -> Figure:
    """Draw the worked case's operating map."""
    return plot_operating_map(unpack_map(operating_map_data(quick) if data is None else data))


def operating_map_verdict(data: dict) -> Verdict:
    """The paper's lines against the simulated regimes, from the start near the equilibrium."""
    ds = unpack_map(data)
    agreement = boundary_agreement(ds)
    first, second = (str(s) for s in ds["start"].values[:2])
    a, b = agreement[first], agreement[second]
    claims = [
        Claim("not-drilling", r"points that do not drill, against $\mathcal{W}_o \leq \lambda$",
              r"no drilling while the weight on bit does not exceed the wearflat weight "
              r"($\mathcal{W}_o \leq \lambda$, section 4.3)",
              f"{a['not_drilling']['mismatch']} of {ds['regime'][..., 0].size} differ",
              "none differ", a["not_drilling"]["mismatch"] == 0,
              a["not_drilling"]["mismatch"]),
        Claim.bound("bouncing", r"drilling points below $\omega_o^s$ where 'bounced' agrees with "
                    r"$\mathcal{W}_o \geq 2\lambda$", paper=r"no bouncing while "
                    r"$\mathcal{W}_o/\lambda < 2$ (4.20), as in Figure 6",
                    value=a["bouncing"]["agree"], lower=0.9, percent=True,
                    measured=f"{100 * a['bouncing']['agree']:.1f} % of "
                             f"{a['bouncing']['cells']}"),
        Claim.bound("equilibrium", r"drilling points above $\omega_o^s$ in the stable axial "
                    "equilibrium", paper=r"a stable axial equilibrium for "
                    r"$\omega_o > \omega_o^s$ (section 4.3), as in Figure 7",
                    value=a["equilibrium"]["share"], lower=0.95, percent=True,
                    measured=f"{100 * a['equilibrium']['share']:.1f} % of "
                             f"{a['equilibrium']['cells']}"),
    ]
    notes = (f"From the start '{first}' (the paper's). From '{second}' the bouncing line "
             f"agrees on {100 * b['bouncing']['agree']:.1f} % of {b['bouncing']['cells']} "
             f"points and {100 * b['equilibrium']['share']:.1f} % of the "
             f"{b['equilibrium']['cells']} drilling points above $\\omega_o^s$ are in the "
             "axial equilibrium: the predictions assume nominal rotation, and a bit started "
             "nearly stopped falls into stick-slip, whose slow phases bring back the axial "
             "limit cycle (docs/drillers.md).")
    return Verdict(claims, notes)


GALLERY = [
    GalleryEntry.beyond(
        "operating-map", "Operating map of a rig",
        shows="which RPM and weight on bit drill without stick-slip or bouncing, in field "
              "units",
        caption=r"The operating map of the worked field case of the docs page 'For drillers', "
                "from published values: an 8 1/2 in five-blade PDC bit in the Detournay "
                "bit-rock model of NORCE's Simulator4nDOF on the drill string of Well B of "
                "Aarsnes & Shor (2018), 2270 m of drill pipe and 230 m of BHA. Each point is the "
                r"full model (2.10)-(2.12) run from two starts; the lines are the paper's "
                r"$\omega_o^s$ (section 4.3), $\mathcal{W}_o = \lambda$ and "
                r"$\mathcal{W}_o = 2\lambda$ (4.20) in RPM and kN.",
        data=operating_map_data, draw=operating_map_figure, verdict=operating_map_verdict,
        parameters=r"rig well-b-pdc-8.5in: $n$ = 5, $\psi$ = 93.8, $\beta$ = "
                   r"0.720, $\lambda$ = 3.62; 40 to 240 RPM and 20 to 120 kN, 50 x 50 points; "
                   r"starts $\dot\varphi(0)/\omega_o$ = 0.001 and -0.95; map step "
                   r"$0.15/\sqrt{n\psi}$.",
        docs="drillers", needs=("xarray",)),
]
