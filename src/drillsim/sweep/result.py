"""The result of a sweep: regimes and figures as arrays shaped like the grid."""

from __future__ import annotations

import io
import json
import os
from pathlib import Path

import numpy as np

from ..params import Params
from .cell import FIELDS, STATUSES
from .classify import AXIAL_REGIMES, TORSIONAL_REGIMES

__all__ = ["SweepResult", "AXIAL_COLORS", "TORSIONAL_COLORS"]

#: Colours of the axial regimes (Figure 6's black / dark grey / light grey, plus equilibrium).
AXIAL_COLORS = {"not_drilling": "black", "bouncing": "dimgray", "equilibrium": "#9ecae1",
                "limit_cycle": "lightgray", "failed": "red"}
#: Colours of the torsional regimes.
TORSIONAL_COLORS = {"none": "black", "stick_slip": "#d95f02", "quasi_limit_cycle": "#e6ab02",
                    "stable": "#1b9e77", "growing": "#7570b3"}

_LABELS = {"W0": r"$\mathcal{W}_o$", "lam": r"$\lambda$", "omega0": r"$\omega_o$",
           "psi": r"$\psi$", "beta": r"$\beta$", "n": "$n$"}


class SweepResult:
    """Regimes and figures of every cell of a parameter grid.

    Attributes
    ----------
    base : Params
        The base parameters (the values of the parameters not swept).
    dims : tuple of str
        Swept parameters, one per array axis.
    coords : dict of str -> ndarray
        Values of each swept parameter.
    shape : tuple of int
        Grid shape, ``tuple(len(coords[d]) for d in dims)``.
    axial_regime, torsional_regime, status : ndarray of str, shape ``shape``
        Labels of :data:`~drillsim.sweep.classify.AXIAL_REGIMES`,
        :data:`~drillsim.sweep.classify.TORSIONAL_REGIMES` and the run status.
    data : dict of str -> ndarray, shape ``shape``
        Every field of :data:`~drillsim.sweep.cell.FIELDS` (codes and figures);
        each is also an attribute (``result.std_dphi``, ``result.t_bounce``, ...).
    attrs : dict
        ``revolutions``, ``transient``, ``chunk_size``, ``dt`` (the rule),
        ``key`` (hash of the arguments), ``drillsim_version``.
    stats : dict
        How the result was obtained (wall time, cells computed / loaded); not
        part of the result's identity and not saved.
    """

    def __init__(self, base, dims, coords, data, attrs=None, stats=None):
        self.base = base
        self.dims = tuple(dims)
        self.coords = {d: np.asarray(c, dtype=float) for d, c in zip(self.dims, coords)}
        self.shape = tuple(len(self.coords[d]) for d in self.dims)
        self.data = {name: np.asarray(v) for name, v in data.items()}
        for name, values in self.data.items():
            if values.shape != self.shape:
                raise ValueError(f"data[{name!r}] has shape {values.shape}, expected {self.shape}")
        self.attrs = dict(attrs or {})
        self.stats = dict(stats or {})

    # -- access --------------------------------------------------------------
    def __getattr__(self, name):
        data = self.__dict__.get("data", {})
        if name in data:
            return data[name]
        raise AttributeError(f"{type(self).__name__!s} has no attribute {name!r}")

    @property
    def size(self) -> int:
        return int(np.prod(self.shape, dtype=np.int64))

    @property
    def axial_regime(self) -> np.ndarray:
        return _labels(self.data["axial"], AXIAL_REGIMES)

    @property
    def torsional_regime(self) -> np.ndarray:
        return _labels(self.data["torsional"], TORSIONAL_REGIMES)

    @property
    def status(self) -> np.ndarray:
        return _labels(self.data["status"], STATUSES)

    def params_at(self, index) -> Params:
        """The :class:`Params` of the cell at the array index ``index`` (a tuple)."""
        index = np.unravel_index(np.ravel_multi_index(tuple(np.atleast_1d(index)), self.shape),
                                 self.shape)
        changes = {}
        for d, i in zip(self.dims, index):
            v = float(self.coords[d][i])
            changes[d] = int(v) if d == "n" else v
        return self.base.replace(**changes)

    def counts(self) -> dict:
        """Number of cells of each axial and torsional regime."""
        a, t = self.axial_regime, self.torsional_regime
        return {"axial": {r: int(np.sum(a == r)) for r in AXIAL_REGIMES},
                "torsional": {r: int(np.sum(t == r)) for r in TORSIONAL_REGIMES}}

    def equals(self, other) -> bool:
        """Same grid, same attributes and bit-identical arrays (NaN equal to NaN)."""
        if not isinstance(other, SweepResult) or self.dims != other.dims \
                or self.base != other.base or self.attrs != other.attrs:
            return False
        if any(not np.array_equal(self.coords[d], other.coords[d]) for d in self.dims):
            return False
        if set(self.data) != set(other.data):
            return False
        return all(np.array_equal(self.data[k], other.data[k],
                                  equal_nan=self.data[k].dtype.kind == "f") for k in self.data)

    def select(self, **fixed) -> "SweepResult":
        """The sub-grid where some swept parameters are fixed (the nearest grid value)."""
        index = []
        dims, coords = [], []
        for d in self.dims:
            if d in fixed:
                index.append(int(np.argmin(np.abs(self.coords[d] - float(fixed.pop(d))))))
            else:
                index.append(slice(None))
                dims.append(d)
                coords.append(self.coords[d])
        if fixed:
            raise ValueError(f"select: {', '.join(fixed)} not among the swept parameters "
                             f"{', '.join(self.dims)}")
        index = tuple(index)
        base = self.params_at(tuple(0 if isinstance(i, slice) else i for i in index))
        return SweepResult(base, dims, coords, {k: v[index] for k, v in self.data.items()},
                           attrs=self.attrs, stats=self.stats)

    def __repr__(self):
        grid = ", ".join(f"{d}: {len(self.coords[d])}" for d in self.dims)
        return f"SweepResult({grid}; {self.counts()['axial']})"

    # -- export --------------------------------------------------------------
    def to_xarray(self):
        """An :class:`xarray.Dataset` (needs ``pip install drillsim[xarray]``).

        Data variables: ``axial_regime``, ``torsional_regime``, ``status`` (strings)
        and every figure; coordinates: the swept parameters; attributes: the base
        parameters and :attr:`attrs`.
        """
        try:
            import xarray as xr
        except ImportError:
            raise ImportError("to_xarray needs xarray: pip install 'drillsim[xarray]'") from None
        variables = {"axial_regime": (self.dims, self.axial_regime),
                     "torsional_regime": (self.dims, self.torsional_regime),
                     "status": (self.dims, self.status)}
        for name, values in self.data.items():
            if name in ("axial", "torsional", "status"):
                continue
            variables[name] = (self.dims, values, {"description": FIELDS[name][2]}
                               if name in FIELDS else {})
        attrs = {f"base_{k}": v for k, v in self.base.as_dict().items()}
        attrs.update({k: ("" if v is None else v) for k, v in self.attrs.items()})
        return xr.Dataset(variables, coords={d: self.coords[d] for d in self.dims}, attrs=attrs)

    def save(self, path) -> str:
        """Write the result to one ``.npz`` file (atomically); returns the path."""
        from .store import atomic_write_bytes

        path = Path(os.fspath(path))
        meta = {"format": "drillsim-sweep-result", "version": 1, "base": self.base.as_dict(),
                "dims": list(self.dims), "attrs": self.attrs}
        buf = io.BytesIO()
        np.savez(buf, _meta=np.array(json.dumps(meta)),
                 **{f"coord_{d}": self.coords[d] for d in self.dims},
                 **{f"data_{k}": v for k, v in self.data.items()})
        atomic_write_bytes(path, buf.getvalue())
        return str(path)

    @classmethod
    def load(cls, path) -> "SweepResult":
        """Read a result written by :meth:`save`."""
        with np.load(os.fspath(path), allow_pickle=False) as z:
            meta = json.loads(str(z["_meta"]))
            if meta.get("format") != "drillsim-sweep-result":
                raise ValueError(f"{str(path)!r} is not a saved drillsim sweep result")
            dims = meta["dims"]
            coords = [z[f"coord_{d}"] for d in dims]
            data = {k[5:]: z[k] for k in z.files if k.startswith("data_")}
        return cls(Params(**meta["base"]), dims, coords, data, attrs=meta["attrs"])

    # -- drawing -------------------------------------------------------------
    def plot(self, quantity="axial_regime", *, x=None, y=None, ax=None, colorbar=True, **fixed):
        """Draw a map of a regime or a figure over one or two swept parameters.

        Parameters
        ----------
        quantity : str
            ``"axial_regime"``, ``"torsional_regime"`` (categorical colours, with a
            legend) or the name of a figure (``"std_dphi"``, ``"t_bounce"``, ...).
        x, y : str, optional
            Swept parameters on the horizontal and vertical axes (default: the
            first two of :attr:`dims`; ``y`` absent for a one-parameter sweep).
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure when omitted.
        colorbar : bool
            Draw a colour bar (figures) or a legend (regimes).
        **fixed : float
            Values of the other swept parameters (nearest grid value), needed
            when more than two parameters were swept.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt
        from matplotlib.colors import BoundaryNorm, ListedColormap
        from matplotlib.patches import Patch

        res = self.select(**fixed) if fixed else self
        free = list(res.dims)
        x = x or free[0]
        if y is None and len(free) > 1:
            y = next(d for d in free if d != x)
        if x not in free or (y is not None and y not in free) or \
                len(free) > (2 if y is not None else 1):
            raise ValueError(f"plot: give x, y among {free} and fix the other swept parameters "
                             "by keyword, e.g. plot(psi=63.1)")
        categorical = quantity in ("axial_regime", "torsional_regime")
        if categorical:
            names = AXIAL_REGIMES if quantity == "axial_regime" else TORSIONAL_REGIMES
            colors = AXIAL_COLORS if quantity == "axial_regime" else TORSIONAL_COLORS
            values = res.data["axial" if quantity == "axial_regime" else "torsional"].astype(float)
            values[values < 0] = np.nan
            cmap = ListedColormap([colors[n] for n in names])
            norm = BoundaryNorm(np.arange(len(names) + 1) - 0.5, len(names))
        elif quantity in res.data:
            values = res.data[quantity].astype(float)
            cmap, norm = "viridis", None
        else:
            raise ValueError(f"plot: unknown quantity {quantity!r}; valid: axial_regime, "
                             f"torsional_regime, {', '.join(res.data)}")
        if ax is None:
            _, ax = plt.subplots(figsize=(6, 4.5), layout="constrained")
        order = [res.dims.index(x)] + ([res.dims.index(y)] if y else [])
        z = np.transpose(values, order).T if y else values[None, :]
        xe = _edges(res.coords[x])
        ye = _edges(res.coords[y]) if y else np.array([0.0, 1.0])
        mesh = ax.pcolormesh(xe, ye, z, cmap=cmap, norm=norm, shading="flat")
        ax.set_xlabel(_LABELS.get(x, x))
        if y:
            ax.set_ylabel(_LABELS.get(y, y))
        else:
            ax.set_yticks([])
        if colorbar:
            if categorical:
                present = [n for i, n in enumerate(names) if np.any(z == i)]
                ax.legend(handles=[Patch(facecolor=colors[n], edgecolor="0.3", label=n.replace("_", " "))
                                   for n in present], loc="best", fontsize="small", framealpha=0.85)
            else:
                ax.figure.colorbar(mesh, ax=ax, label=quantity)
        return ax


def _labels(codes, names):
    table = np.array(list(names) + ["?"])
    codes = np.asarray(codes)
    return table[np.where(codes < 0, len(names), codes)]


def _edges(c):
    c = np.asarray(c, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])
