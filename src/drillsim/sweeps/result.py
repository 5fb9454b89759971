"""The result of a sweep: regimes and figures as arrays shaped like the grid."""

from __future__ import annotations

import io
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import _validation as V
from .._display import brief, html_table
from ..control.top_drive import TopDrive
from ..params import Params
from .cell import FIELDS, STATUSES
from .classify import AXIAL_REGIMES, TORSIONAL_REGIMES
from .grid import START_DIM, TOP_DRIVE_AXES, describe_top_drive, drive_with, top_drive_from

if TYPE_CHECKING:
    from collections.abc import Sequence
    import xarray
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

__all__ = ["SweepResult", "AXIAL_COLORS", "TORSIONAL_COLORS"]

RESULT_FORMAT = "drillsim-sweep-result"
#: 2: the base parameters may carry ``scales``, the result a start dimension and ``error``.
RESULT_VERSION = 2
#: The most bytes :meth:`SweepResult.load` reads by default (its ``max_bytes``).
MAX_LOAD_BYTES = 4 << 30

#: Colours of the axial regimes (Figure 6's black / dark grey / light grey, plus equilibrium).
AXIAL_COLORS = {"not_drilling": "black", "bouncing": "dimgray", "equilibrium": "#9ecae1",
                "limit_cycle": "lightgray", "failed": "red"}
#: Colours of the torsional regimes.
TORSIONAL_COLORS = {"none": "black", "stick_slip": "#d95f02", "quasi_limit_cycle": "#e6ab02",
                    "stable": "#1b9e77", "growing": "#7570b3"}

_LABELS = {"W0": r"$\mathcal{W}_o$", "lam": r"$\lambda$", "omega0": r"$\omega_o$",
           "psi": r"$\psi$", "beta": r"$\beta$", "n": "$n$", "inertia": "$j = J/I$",
           "kp": r"$k_p$", "ki": r"$k_i$", "kt": r"$k_t$", "torque_limit": r"$T_\mathrm{lim}$"}

#: CF ``long_name`` of the swept parameters (the coordinates of :meth:`SweepResult.to_xarray`).
_COORD_NAMES = {"n": "number of blades", "psi": "axial-torsional stiffness ratio psi",
                "beta": "torque-force ratio beta of the bit", "lam": "bluntness lambda",
                "W0": "nominal weight on bit W0", "omega0": "nominal rotary speed omega0",
                **{name: TopDrive.QUANTITIES[name].long_name for name in TOP_DRIVE_AXES}}
_REGIME_NAMES = {"axial_regime": "axial regime", "torsional_regime": "torsional regime",
                 "status": "status of the cell's last run"}


def _units(name):
    """The UDUNITS unit of a field of :data:`FIELDS`: dimensionless (``"1"``) for the
    figures, none for the counts, codes and text."""
    return "1" if FIELDS[name][0] == "f8" else ""


class SweepResult:
    """Regimes and figures of every cell of a parameter grid.

    Attributes
    ----------
    base : Params
        The base parameters (the values of the parameters not swept), with their
        physical :attr:`~drillsim.Params.scales` when the sweep's base had them.
    dims : tuple of str
        Swept parameters, one per array axis, then ``"start"`` for a sweep with
        ``starts``.
    coords : dict of str -> ndarray
        Values of each swept parameter (floats); the names of the starts (strings).
    shape : tuple of int
        Grid shape, ``tuple(len(coords[d]) for d in dims)``.
    starts : dict of str -> float or None
        The named initial kicks ``dphi0 / omega0`` of the start dimension, in order;
        None for a sweep without starts.
    axial_regime, torsional_regime, status : ndarray of str, shape ``shape``
        Labels of :data:`~drillsim.classify.AXIAL_REGIMES`,
        :data:`~drillsim.classify.TORSIONAL_REGIMES` and the run status.
    data : dict of str -> ndarray, shape ``shape``
        Every field of :data:`~drillsim.sweeps.cell.FIELDS` (codes, figures and the
        ``error`` text of failed cells); each is also an attribute
        (``result.std_dphi``, ``result.t_bounce``, ``result.error``, ...).
    attrs : dict
        ``revolutions``, ``transient``, ``chunk_size``, ``dt`` (the rule),
        ``key`` (hash of the arguments), ``drillsim_version``; ``top_drive`` for a
        sweep with a ``top_drive=`` (:func:`~drillsim.sweeps.grid.describe_top_drive`).
    stats : dict
        How the result was obtained (wall time, cells computed / loaded); not
        part of the result's identity and not saved.
    """

    def __init__(self, base: Params, dims: Sequence[str], coords: Sequence[ArrayLike], data: dict,
                 attrs: dict | None = None, stats: dict | None = None,
                 starts: dict | None = None) -> None:
        self.base = V.instance("base", base, Params, "a drillsim.Params")
        self.dims = tuple(dims)
        coords = list(coords)
        if len(coords) != len(self.dims):
            raise ValueError(f"coords: {len(coords)} axes for the dims {self.dims}")
        self.coords = {d: (np.asarray(c, dtype=str) if d == START_DIM else
                           np.asarray(c, dtype=float)) for d, c in zip(self.dims, coords)}
        self.shape = tuple(len(self.coords[d]) for d in self.dims)
        self.data = {name: np.asarray(v) for name, v in data.items()}
        for name, values in self.data.items():
            if values.shape != self.shape:
                raise ValueError(f"data[{name!r}] has shape {values.shape}, expected {self.shape}")
        if (starts is not None) != (START_DIM in self.dims) or (
                starts is not None and list(starts) != self.coords[START_DIM].tolist()):
            raise ValueError("starts must name the coordinates of the 'start' dimension, "
                             "in order (and be None without one)")
        self.starts = None if starts is None else {str(k): float(v) for k, v in starts.items()}
        self.attrs = dict(attrs or {})
        self.stats = dict(stats or {})

    # -- access --------------------------------------------------------------
    def __getattr__(self, name):
        data = self.__dict__.get("data", {})
        if name in data:
            return data[name]
        raise AttributeError(f"{type(self).__name__!s} has no attribute {name!r}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.__dict__.get("data", {})))

    @property
    def size(self) -> int:
        return int(np.prod(self.shape, dtype=np.int64))

    @property
    def param_dims(self) -> tuple:
        """The swept parameters (``dims`` without ``"start"``), the top drive's among them."""
        return tuple(d for d in self.dims if d != START_DIM)

    @property
    def top_drive(self) -> TopDrive | None:
        """The sweep's top drive, as given to :func:`drillsim.sweep` (a cell's, its groups
        on the axes replaced, is :meth:`top_drive_at`); None for a sweep without
        ``top_drive=``."""
        return top_drive_from(self.attrs.get("top_drive"))

    def _index(self, index):
        index = tuple(np.atleast_1d(index))
        if START_DIM in self.dims and len(index) == len(self.dims) - 1:
            index = index + (0,)
        return np.unravel_index(np.ravel_multi_index(index, self.shape), self.shape)

    def _swept_at(self, index, names):
        out = {}
        for d, i in zip(self.dims, self._index(index)):
            if d in names:
                v = float(self.coords[d][i])
                out[d] = int(v) if d == "n" else v
        return out

    def top_drive_at(self, index: tuple) -> TopDrive | None:
        """The top drive of the cell at the array index ``index`` (as :meth:`params_at`)."""
        return drive_with(self.top_drive, self._swept_at(index, TOP_DRIVE_AXES))

    @property
    def axial_regime(self) -> np.ndarray:
        return _labels(self.data["axial"], AXIAL_REGIMES)

    @property
    def torsional_regime(self) -> np.ndarray:
        return _labels(self.data["torsional"], TORSIONAL_REGIMES)

    @property
    def status(self) -> np.ndarray:
        return _labels(self.data["status"], STATUSES)

    def params_at(self, index: tuple) -> Params:
        """The :class:`Params` of the cell at the array index ``index`` (a tuple).

        For a sweep with starts the index may include the start position (it does
        not change the parameters) or leave it out.
        """
        names = set(self.param_dims) - set(TOP_DRIVE_AXES)
        return self.base.replace(**self._swept_at(index, names))

    def counts(self) -> dict:
        """Number of cells of each axial and torsional regime."""
        a, t = self.axial_regime, self.torsional_regime
        return {"axial": {r: int(np.sum(a == r)) for r in AXIAL_REGIMES},
                "torsional": {r: int(np.sum(t == r)) for r in TORSIONAL_REGIMES}}

    def failures(self) -> list:
        """The failed cells: ``[{"index": ..., "params": {...}, "start": ..., "error": ...}, ...]``.

        ``params`` holds the swept parameters' values of the cell, ``start`` its start
        (for a sweep with starts), ``error`` why it failed (the integrator's message,
        or the exception the cell raised).
        """
        errors = self.data.get("error")
        failed = self.data["status"] == STATUSES.index("failed")
        out = []
        for index in zip(*np.nonzero(failed)):
            index = tuple(int(i) for i in index)
            rec = {"index": index, "params": self._swept_at(index, self.param_dims)}
            if START_DIM in self.dims:
                rec["start"] = str(self.coords[START_DIM][index[self.dims.index(START_DIM)]])
            rec["error"] = "" if errors is None else str(errors[index])
            out.append(rec)
        return out

    def equals(self, other: object) -> bool:
        """Same grid, same attributes and bit-identical arrays (NaN equal to NaN)."""
        if not isinstance(other, SweepResult) or self.dims != other.dims \
                or self.base != other.base or self.attrs != other.attrs \
                or self.starts != other.starts:
            return False
        if any(not np.array_equal(self.coords[d], other.coords[d]) for d in self.dims):
            return False
        if set(self.data) != set(other.data):
            return False
        return all(np.array_equal(self.data[k], other.data[k],
                                  equal_nan=self.data[k].dtype.kind == "f") for k in self.data)

    def select(self, **fixed: float | str) -> "SweepResult":
        """The sub-grid where some dimensions are fixed.

        A swept parameter is fixed at the grid value nearest to the number given
        (a finite real); the start dimension by the name of a start.
        """
        for d in fixed:
            if d not in self.dims:
                raise ValueError(f"select: {d} is not among the dimensions "
                                 f"{', '.join(self.dims)}")
        index, dims, coords = [], [], []
        attrs = dict(self.attrs)
        for d in self.dims:
            if d not in fixed:
                index.append(slice(None))
                dims.append(d)
                coords.append(self.coords[d])
            elif d == START_DIM:
                name = V.choice("select: start", fixed[d], tuple(self.starts))
                index.append(list(self.starts).index(name))
                attrs.update(start=name, start_kick=self.starts[name])
            else:
                value = V.real(f"select: {d}", fixed[d])
                index.append(int(np.argmin(np.abs(self.coords[d] - value))))
        index = tuple(index)
        first = tuple(0 if isinstance(i, slice) else i for i in index)
        base = self.params_at(first)
        gains = {d: v for d, v in self._swept_at(first, TOP_DRIVE_AXES).items() if d in fixed}
        if gains:       # the drive with the fixed groups is the selection's
            attrs["top_drive"] = describe_top_drive(drive_with(self.top_drive, gains))
        starts = self.starts if START_DIM in dims else None
        return SweepResult(base, dims, coords, {k: v[index] for k, v in self.data.items()},
                           attrs=attrs, stats=self.stats, starts=starts)

    # -- the start dimension ---------------------------------------------------
    def starts_differ(self, by: str | tuple = ("axial_regime", "torsional_regime")
                      ) -> np.ndarray:
        """Where the starts' outcomes differ: a bool array over the swept parameters.

        Parameters
        ----------
        by : str or sequence of str
            What counts as the outcome: ``"axial_regime"``, ``"torsional_regime"``
            (both by default) or the name of any field (compared exactly, NaN equal
            to NaN).

        Returns
        -------
        ndarray of bool, shape ``shape`` without the start dimension
            True where at least two starts gave different outcomes: the points
            whose regime depends on the initial condition (coexisting attractors,
            or a transient too short for one of the starts).
        """
        if START_DIM not in self.dims:
            raise ValueError("starts_differ: this sweep has no start dimension (give starts=...)")
        by = (by,) if isinstance(by, str) else tuple(by)
        axis = self.dims.index(START_DIM)
        differ = np.zeros(self.shape[:axis] + self.shape[axis + 1:], dtype=bool)
        for name in by:
            values = self._outcome(name)
            first = np.take(values, [0], axis=axis)
            same = values == first
            if values.dtype.kind == "f":
                same |= np.isnan(values) & np.isnan(first)
            differ |= ~np.all(same, axis=axis)
        return differ

    def start_differences(self, by: str | tuple = ("axial_regime", "torsional_regime")
                          ) -> list:
        """The points where the starts' outcomes differ, with each start's outcome.

        Returns
        -------
        list of dict
            One per point where :meth:`starts_differ` is True:
            ``{"params": {swept parameter: value}, "outcomes": {start: {quantity: value}}}``.
        """
        differ = self.starts_differ(by)
        by = (by,) if isinstance(by, str) else tuple(by)
        axis = self.dims.index(START_DIM)
        values = {name: self._outcome(name) for name in by}
        out = []
        for index in zip(*np.nonzero(differ)):
            index = tuple(int(i) for i in index)
            outcomes = {}
            for j, start in enumerate(self.starts):
                full = index[:axis] + (j,) + index[axis:]
                outcomes[start] = {name: values[name][full].item() for name in by}
            out.append({"params": self._swept_at(index, self.param_dims),
                        "outcomes": outcomes})
        return out

    def _outcome(self, name):
        if name == "axial_regime":
            return self.axial_regime
        if name == "torsional_regime":
            return self.torsional_regime
        if name == "status":
            return self.status
        if name in self.data:
            return self.data[name]
        raise ValueError(f"unknown quantity {name!r}; valid: axial_regime, torsional_regime, "
                         f"status, {', '.join(self.data)}")

    def _grid(self):
        """Each dimension with its size and range, as text."""
        parts = []
        for d in self.dims:
            c = self.coords[d]
            span = (", ".join(c) if d == START_DIM else
                    f"{c[0]:g}" if c.size == 1 else f"{c.min():g} .. {c.max():g}")
            parts.append(f"{d} {c.size} ({span})")
        return parts

    def _counts_text(self, which):
        return ", ".join(f"{r.replace('_', ' ')} {k}" for r, k in self.counts()[which].items()
                         if k) or "none"

    def __repr__(self):
        return (f"SweepResult({' x '.join(self._grid())}; {self.size} cells)\n"
                f"  axial: {self._counts_text('axial')}\n"
                f"  torsional: {self._counts_text('torsional')}")

    def _repr_html_(self):
        swept = set(self.param_dims)
        base = ", ".join(f"{k} = {v:g}" for k, v in self.base.as_dict(scales=False).items()
                         if k not in swept)
        rows = [(f"dimension {part.split()[0]}", part.split(maxsplit=1)[1], "",
                 _COORD_NAMES.get(part.split()[0], "named initial kick"))
                for part in self._grid()]
        rows += [("cells", self.size, "", ""), ("fixed parameters", base, "", ""),
                 ("axial regimes", self._counts_text("axial"), "", "cells per regime"),
                 ("torsional regimes", self._counts_text("torsional"), "", "cells per regime"),
                 ("failed cells", len(self.failures()), "", "see failures()")]
        rows += [(k, brief(v) if isinstance(v, float) else v, "", "bit revolutions"
                  if k != "dt" else "") for k, v in self.attrs.items()
                 if k in ("revolutions", "transient", "dt")]
        rows.append(("fields", ", ".join(n for n in self.data
                                         if n not in ("axial", "torsional", "status")),
                     "", "arrays of the grid's shape, e.g. result.std_dphi"))
        return html_table("SweepResult", rows)

    # -- export --------------------------------------------------------------
    def to_xarray(self) -> xarray.Dataset:
        """An :class:`xarray.Dataset` (needs ``pip install drillsim[xarray]``).

        Data variables: ``axial_regime``, ``torsional_regime``, ``status`` (strings),
        ``error`` (the reason of failed cells) and every figure, each with a CF
        ``long_name`` (and ``units``: ``"1"`` for the dimensionless figures);
        coordinates: the swept parameters (``units`` and ``long_name``), and for a
        sweep with starts the ``start`` names with their kicks ``start_kick``;
        attributes: the parameters not swept (``base_psi``, ...; a swept one is a
        coordinate, not an attribute), their physical scales when known
        (``scales_time``, ...) and ``attrs``.  Every attribute is a number or a
        string, so the dataset can be written to netCDF.
        """
        try:
            import xarray as xr
        except ImportError:
            raise ImportError("to_xarray needs xarray: pip install 'drillsim[xarray]'") from None
        variables = {name: (self.dims, getattr(self, name), {"long_name": text})
                     for name, text in _REGIME_NAMES.items()}
        for name, values in self.data.items():
            if name in ("axial", "torsional", "status"):
                continue
            cf = {}
            if name in FIELDS:
                cf = {"long_name": FIELDS[name][2]}
                if _units(name):
                    cf["units"] = _units(name)
            variables[name] = (self.dims, values, cf)
        swept = set(self.param_dims)
        attrs = {f"base_{k}": v for k, v in self.base.as_dict(scales=False).items()
                 if k not in swept}
        if self.base.scales is not None:
            attrs.update({f"scales_{k}": v for k, v in self.base.as_dict()["scales"].items()
                          if v is not None})
        attrs.update({k: _attr(v) for k, v in self.attrs.items()})
        coords = {d: (d, self.coords[d], {"long_name": _COORD_NAMES.get(d, d),
                                          **({} if d == "n" else {"units": "1"})})
                  for d in self.param_dims}
        if self.starts is not None:
            coords[START_DIM] = (START_DIM, self.coords[START_DIM],
                                 {"long_name": "name of the initial kick"})
            coords["start_kick"] = (START_DIM, np.array(list(self.starts.values())),
                                    {"long_name": "initial kick dphi0 / omega0", "units": "1"})
        return xr.Dataset(variables, coords=coords, attrs=attrs)

    def save(self, path: str | os.PathLike) -> str:
        """Write the result to one ``.npz`` file (atomically); returns the path."""
        from .store import atomic_write_bytes

        path = Path(os.fspath(path))
        meta = {"format": RESULT_FORMAT, "version": RESULT_VERSION, "base": self.base.as_dict(),
                "dims": list(self.dims), "attrs": self.attrs, "starts": self.starts}
        buf = io.BytesIO()
        np.savez(buf, _meta=np.array(json.dumps(meta)),
                 **{f"coord_{d}": self.coords[d] for d in self.dims},
                 **{f"data_{k}": v for k, v in self.data.items()})
        atomic_write_bytes(path, buf.getvalue())
        return str(path)

    @classmethod
    def load(cls, path: str | os.PathLike, *, max_bytes: int = MAX_LOAD_BYTES) -> "SweepResult":
        """Read a result written by :meth:`save`.

        Parameters
        ----------
        path : str or os.PathLike
            A regular file.
        max_bytes : int
            The most bytes its arrays may hold together (default 4 GiB, a grid of about
            ten million cells); a file whose arrays declare more is refused before they
            are read.

        Raises
        ------
        ValueError
            If the file does not exist, is not a regular file or not an ``.npz`` archive,
            holds Python objects, declares more than ``max_bytes`` or arrays of a size
            other than their data, or is not a complete drillsim sweep result (the
            message says what is wrong).  Nothing is ever unpickled, and only the
            members a result has are read.
        """
        from .._untrusted import NpzReader, loads_json, path_of

        path = path_of("SweepResult.load: path", path)
        max_bytes = V.integer("max_bytes", max_bytes, ge=0)
        where = f"SweepResult.load: {str(path)!r}"
        try:
            with NpzReader(path, max_bytes) as z:
                return cls._read(z, where, loads_json)
        except KeyError as exc:
            raise ValueError(f"{where} is incomplete: {exc.args[0]} is missing") from None
        except (ValueError, TypeError) as exc:
            if str(exc).startswith(where):
                raise
            raise ValueError(f"{where} cannot be read: {exc}") from None

    @classmethod
    def _read(cls, z, where, loads_json):
        """The result in the open archive ``z`` (a :class:`drillsim._untrusted.NpzReader`)."""
        text = z.array("_meta") if "_meta" in z else None
        try:
            meta = loads_json(str(text)) if text is not None and text.ndim == 0 else None
        except ValueError:
            meta = None
        if not isinstance(meta, dict) or meta.get("format") != RESULT_FORMAT:
            raise ValueError(f"{where} is not a saved drillsim sweep result")
        if meta.get("version") not in (1, RESULT_VERSION):
            raise ValueError(f"{where} has version {meta.get('version')!r}; this drillsim "
                             f"reads 1 and {RESULT_VERSION}")
        try:
            if not isinstance(meta.get("dims"), list):
                raise ValueError("its dims are not a list")
            dims = [str(d) for d in meta["dims"]]
            coords = []
            for d in dims:
                if len(z.header(f"coord_{d}")[0]) != 1:
                    raise ValueError(f"coord_{d} is not a one-dimensional array")
                coords.append(z.array(f"coord_{d}"))
            shape = tuple(len(c) for c in coords)
            names = [k for k in z.files if k.startswith("data_")]
            for name in ("axial", "torsional", "status"):
                if f"data_{name}" not in names:
                    raise KeyError(f"data_{name}")
            for k in names:     # every header before any data
                if z.header(k)[0] != shape:
                    raise ValueError(f"{k} has shape {z.header(k)[0]}, expected {shape}")
            data = {k[5:]: z.array(k) for k in names}
            base = Params.from_dict(meta["base"])
            return cls(base, dims, coords, data, attrs=meta.get("attrs"),
                       starts=meta.get("starts"))
        except KeyError as exc:
            raise ValueError(f"{where} is incomplete: {exc.args[0]} is missing") from None
        except (ValueError, TypeError, AttributeError) as exc:
            raise ValueError(f"{where} is not a valid sweep result: {exc}") from None

    # -- drawing -------------------------------------------------------------
    def plot(self, quantity: str = "axial_regime", *, x: str | None = None, y: str | None = None,
             ax: Axes | None = None, colorbar: bool = True, **fixed: float | str) -> Figure:
        """Draw a map of a regime or a figure over one or two swept parameters.

        Parameters
        ----------
        quantity : str
            ``"axial_regime"``, ``"torsional_regime"`` (categorical colours, with a
            legend) or the name of a figure (``"std_dphi"``, ``"t_bounce"``, ...).
        x, y : str, optional
            Swept parameters on the horizontal and vertical axes (default: the
            first two of ``dims``; ``y`` absent for a one-parameter sweep).
        ax : matplotlib.axes.Axes, optional
            Axes to draw in (e.g. one panel of a larger figure); when omitted, the axes
            of a new :class:`matplotlib.figure.Figure` (no pyplot state).
        colorbar : bool
            Draw a colour bar (figures) or a legend (regimes).
        **fixed : float or str
            Values of the other swept parameters (nearest grid value), needed
            when more than two parameters were swept; and the start
            (``start="nearly_stopped"``) for a sweep with starts.

        Returns
        -------
        matplotlib.figure.Figure
            The figure drawn in (that of ``ax`` when given), like
            :meth:`drillsim.SimulationResult.plot`: e.g. ``res.plot().savefig("map.png")``.
        """
        from matplotlib.colors import BoundaryNorm, ListedColormap
        from matplotlib.patches import Patch

        res = self.select(**fixed) if fixed else self
        if START_DIM in res.dims:
            raise ValueError(f"plot: fix the start, e.g. plot(start={next(iter(res.starts))!r}); "
                             f"starts: {', '.join(res.starts)}")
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
            from ..drawing.style import new_figure

            ax = new_figure((6, 4.5)).subplots()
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
        return ax.figure


def _attr(value):
    """An attribute value netCDF can store: numbers and strings as they are, None as ""."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (int, float, str, np.number)):
        return value
    return json.dumps(value)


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
