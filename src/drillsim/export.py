"""Results as data: one run as an xarray Dataset, a pandas DataFrame, a CSV file, in field units.

The methods :meth:`SimulationResult.to_xarray() <drillsim.result.SimulationResult.to_xarray>`,
``to_dataframe()``, ``to_physical()`` and ``_repr_html_()`` (and those of
:class:`~drillsim.axial.FastResult`) are this module's functions.  Every export is
made from one description of the run, :func:`time_series`: its time coordinate and
its recorded quantities (:class:`Variable`, each with a name, a `UDUNITS
<https://docs.unidata.ucar.edu/udunits/current/>`_ unit string and a description),
so the dataset, the data frame and the CSV file have the same columns, the same
names and the same units.

What a run of the full model gives (the reduced model (5.7) has no ``u``, ``du``
and no rate of penetration: they are left out):

- the coordinate ``t``, the dimensionless time ``tau``;
- ``u, du, phi, dphi, tau_n, g, delta, wob, torque`` (units ``"1"``: dimensionless,
  as the paper's (2.10)-(2.19));
- ``mode``, the Filippov mode (:class:`~drillsim.events.Mode`), an ``int8`` coded
  variable with the CF attributes ``flag_values`` and ``flag_meanings``;
- when the parameters carry physical scales (:attr:`drillsim.Params.scales`): the
  coordinate ``time`` in ``s``, and ``bit_speed`` (``rpm``), ``rate_of_penetration``
  (``m h-1``), ``weight_on_bit`` (``kN``), ``torque_on_bit`` (``kN m``) and
  ``depth_of_cut`` (``mm``, the depth cut per bit revolution, (2.19)).

The dataset adds the events along a second dimension ``event`` (``event_t``, and
``event_kind`` coded like ``mode`` over :class:`~drillsim.events.EventKind`), and as
attributes the parameters (``param_n``, ...), the scales (``scales_time``, ...), the
summary (``summary_std_dphi``, ...; a figure that is None is left out, netCDF has no
null), the events counted by kind (``event_count_axial_stick``, ...), the summary in
field units (``field_rop_m_per_h``, ...; when it can be computed) and the
provenance (``drillsim_version``, ``model``, ``status``, ``message``, ``dt``,
``t_start``, ``t_final``).  Every attribute is a number or a string and every variable
an ``int8`` or a ``float64``, so the dataset is written by each of xarray's netCDF
engines (netCDF4, h5netcdf, and scipy's netCDF3) and read back identical;
:func:`params_from_dataset` and :func:`events_from_dataset` read the parameters and
the events back.  One limit of netCDF3: a run with no sample and no event (a bit
that does not drill) has two dimensions of length 0, which the classic format takes
for two unlimited ones; scipy writes and reads such a file, the netCDF-C library
refuses it (``drillsim simulate --out`` writes no run without samples).

Why a coded integer for the mode and not strings or a categorical: it is the CF
conventions' own form for a categorical variable (section 3.5, "flags"), which
``ncdump``, Panoply and ``cf_xarray`` understand, it costs one byte a sample, and it
survives netCDF3, which has no strings; :meth:`~drillsim.result.SimulationResult.to_dataframe`
turns it into a ``pandas.Categorical`` of the names.

xarray and pandas are optional (``pip install 'drillsim[xarray]'``, which brings
pandas); they are imported only by the functions that need them.

Examples
--------
>>> import drillsim
>>> run = drillsim.simulate(drillsim.Params.preset("fig11"), 5.0)
>>> ds = run.to_xarray()
>>> ds["mode"].attrs["flag_meanings"]
'slip_down slip_up axial_stick torsional_stick'
>>> ds.attrs["model"], ds.attrs["param_psi"], ds.sizes["event"] == len(run.events)
('full', 63.1, True)
>>> list(run.to_dataframe().columns[:4])
['u', 'du', 'phi', 'dphi']
>>> rig = drillsim.field.load_rig("pdc-8.5in-5in-dp")
>>> field_run = drillsim.simulate(rig.params(rpm=60, wob_kn=25), 300.0)  # doctest: +SKIP
>>> f"{field_run.to_physical().summary.rop_m_per_h:.1f} m/h"            # doctest: +SKIP
'10.0 m/h'
"""

from __future__ import annotations

import csv
import dataclasses
import html
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from . import _validation as V
from ._display import Display, Quantity
from ._version import REFERENCE, __version__
from .events import Event, EventKind, Mode, Model, Status
from .protocol import FAST, Run

if TYPE_CHECKING:
    import pandas
    import xarray
    from .axial.fast import FastResult
    from .params import Params
    from .result import SimulationResult
    from .scales import PhysicalScales

__all__ = ["Variable", "PhysicalRun", "time_series", "attributes", "to_xarray", "to_dataframe",
           "write_csv", "to_physical", "to_html", "params_from_dataset", "events_from_dataset",
           "REFERENCE", "run_series", "fast_series", "require_scales"]

_XARRAY_HINT = "pip install 'drillsim[xarray]'"


@dataclasses.dataclass(frozen=True)
class Variable:
    """One recorded quantity of a run along its time coordinate: a variable of its dataset.

    Attributes
    ----------
    name : str
        Variable name (the dataset's, the data frame's column).
    values : ndarray
        One value per sample.
    units : str
        A UDUNITS unit string (``"1"`` for a dimensionless quantity); empty for a
        coded variable.
    long_name : str
        What it is, in a few words (xarray labels its plots with it).
    comment : str
        Its definition, with the paper's equation.
    flags : tuple of (int, str)
        For a coded variable (``mode``): each value and its meaning; empty otherwise.
    """

    name: str
    values: np.ndarray
    units: str
    long_name: str
    comment: str = ""
    flags: tuple = ()

    def __post_init__(self):
        if self.flags:
            known = [v for v, _ in self.flags]
            stray = np.setdiff1d(np.unique(self.values), known)
            if stray.size:
                raise ValueError(f"{self.name}: values {stray.tolist()} have no meaning; "
                                 f"the coded values are {known}")

    def attrs(self) -> dict:
        """The CF attributes of the variable."""
        out = {"long_name": self.long_name}
        if self.comment:
            out["comment"] = self.comment
        if self.flags:
            out["flag_values"] = np.array([v for v, _ in self.flags], dtype=np.int8)
            out["flag_meanings"] = " ".join(name for _, name in self.flags)
        else:
            out["units"] = self.units
        return out

    def names(self) -> list:
        """A coded variable's values as their meanings."""
        table = dict(self.flags)
        return [table[int(v)] for v in self.values]


# -- what a run holds -------------------------------------------------------------------

_DIMENSIONLESS = (     # name, long_name, comment
    ("u", "axial deviation u", "from nominal drilling (2.10)"),
    ("du", "axial rate u'", "the bit's axial speed is v0 + u'"),
    ("phi", "angular deviation phi", "from nominal drilling (2.11)"),
    ("dphi", "angular rate phi'", "the bit speed is omega0 + phi'"),
    ("tau_n", "delay tau_n", "the state-dependent delay (2.12)"),
    ("g", "lost wearflat contact g", "g = 1 - c (2.13), (2.16)"),
    ("delta", "depth of cut delta", "(2.19)"),
    ("wob", "weight on bit", "delta + lam c"),
    ("torque", "torque on bit", "delta + beta lam c"),
)
_TOP_DRIVE = (        # a top drive's recorded quantities (docs/control.md)
    ("top_speed", "top drive speed", "omega0 + chi', chi the top's angle less omega0 tau"),
    ("motor_torque", "motor torque T_m", "the controller's output within the torque limit"),
    ("surface_torque", "surface torque T_s", "the string's torque at the top (T0 + chi - phi on "
     "the lumped string)"),
    ("controller_integral", "controller integral z", "the integral of the speed error"),
)
_REDUCED = {           # the reduced model's own meaning of some of them
    "tau_n": ("delay tau_n", "(5.5): 2 pi / (n (omega0 + phi')), inf while the bit is stopped"),
    "g": ("averaged friction <g>", "<g>(omega0 + phi') (5.6)"),
    "delta": ("averaged depth of cut", "W0 - lam (1 - <g>)"),
    "wob": ("averaged weight on bit", "delta + lam (1 - <g>)"),
    "torque": ("averaged torque on bit", "delta + beta lam (1 - <g>)"),
}
#: The physical variables: (dataset name, PhysicalRun field, kind of scale, unit of the
#: field layer, UDUNITS unit, long_name, comment).
_PHYSICAL = (
    ("bit_speed", "bit_speed_rpm", "rotary_speed", "rpm", "rpm", "bit speed",
     "(omega0 + phi') sqrt(C/I)"),
    ("rate_of_penetration", "rop_m_per_h", "axial_speed", "m/h", "m h-1",
     "rate of penetration", "the bit's axial speed (v0 + u') L_* sqrt(C/I), negative while "
     "it lifts"),
    ("weight_on_bit", "wob_kn", "force", "kN", "kN", "weight on bit",
     "(delta + lam c) 2 zeta C / a"),
    ("torque_on_bit", "torque_kn_m", "torque", "kN m", "kN m", "torque on bit",
     "(delta + beta lam c) C"),
    ("depth_of_cut", "depth_of_cut_mm", "length", "mm", "mm", "depth of cut",
     "per bit revolution, delta L_* (2.19)"),
)
_MODEL_TITLES = {
    "full": "the full model (2.10)-(2.12)",
    "rotation": "the axial dynamics under an imposed bit speed (section 6.1)",
    "delay": "the axial dynamics under an imposed delay (section 6.1)",
    "reduced": "the reduced torsional model (5.7)",
    "top_drive": "the full model under a top drive and its controller (docs/control.md)",
    "string": "the full model's bit on a reduced string, the top stiff (docs/string.md)",
    "driven_string": "the full model's bit on a reduced string turned by a top drive under its "
                     "controller (docs/string.md)",
    "fast": "the fast axial subsystem (4.3)-(4.5)",
}


def _mode_flags(model):
    if model == Model.REDUCED:
        return ((int(Mode.SLIP_DOWN), "turning"),
                (int(Mode.TORSIONAL_STICK), Mode.TORSIONAL_STICK.label))
    if model == "fast":
        return tuple((int(m), m.label) for m in Mode if m != Mode.TORSIONAL_STICK)
    return tuple((int(m), m.label) for m in Mode)


#: The event kinds' codes in ``event_kind``: their order in EventKind.
_EVENT_FLAGS = tuple((i, kind.value) for i, kind in enumerate(EventKind))


def _is_fast(obj):
    return obj.kind == FAST


def _check_result(obj, what):
    if not isinstance(obj, Run):
        raise ValueError(f"{what} takes a drillsim.SimulationResult or a drillsim.axial.FastResult,"
                         f" got {type(obj).__name__}")


def _physical_arrays(result) -> dict:
    """The recorded quantities of ``result`` in field units, by :class:`PhysicalRun` field.

    ``rop_m_per_h`` is None for the reduced model (it has no axial motion).
    """
    s = require_scales(result)
    p = result.params
    values = {"rotary_speed": p.omega0 + result.dphi, "force": result.wob,
              "torque": result.torque, "length": result.delta,
              "axial_speed": None if result.model == Model.REDUCED else p.v0 + result.du}
    out = {"time_s": s.to_field("time", result.t, "s")}
    for _, field, kind, unit, *_ in _PHYSICAL:
        v = values[kind]
        out[field] = None if v is None else s.to_field(kind, v, unit)
    return out


def require_scales(result: Run) -> PhysicalScales:
    """The physical scales of ``result``'s parameters; a ValueError saying how to get them."""
    scales = result.run.params.scales
    if scales is None:
        raise ValueError("the parameters have no physical scales (params.scales is None): give "
                         "the run parameters built from a rig, e.g. drillsim.field.load_rig("
                         "'rig.toml').params(rpm=60, wob_kn=25), or from drillsim.field."
                         "from_physical(...) (docs/units.md)")
    return scales


def time_series(obj: SimulationResult | FastResult) -> tuple:
    """The time coordinate, the extra coordinates and the recorded quantities of a run.

    Parameters
    ----------
    obj : SimulationResult or drillsim.axial.FastResult

    Returns
    -------
    coordinate : Variable
        ``t`` (``s``, the stretched time, for a :class:`~drillsim.axial.FastResult`).
    coordinates : list of Variable
        ``time`` in seconds when the parameters have physical scales; else empty.
    variables : list of Variable
        The quantities listed in the module docstring, in that order.
    """
    _check_result(obj, "time_series")
    return obj.time_series()


def run_series(r: SimulationResult) -> tuple:
    """The columns of a run of the integrator (:meth:`SimulationResult.time_series
    <drillsim.result.SimulationResult.time_series>`), as :func:`time_series` returns them."""
    coord = Variable("t", np.asarray(r.t, dtype=float), "1", "dimensionless time tau",
                     "time in units of sqrt(I/C) (section 2)")
    variables = []
    for name, long_name, comment in _DIMENSIONLESS:
        if r.model == Model.REDUCED:
            if name in ("u", "du"):
                continue
            long_name, comment = _REDUCED.get(name, (long_name, comment))
        variables.append(Variable(name, np.asarray(getattr(r, name), dtype=float), "1",
                                  long_name, comment))
    if r.model in (Model.TOP_DRIVE, Model.DRIVEN_STRING):
        variables += [Variable(name, np.asarray(getattr(r, name), dtype=float), "1", long_name,
                               comment) for name, long_name, comment in _TOP_DRIVE]
    if r.model == Model.STRING:
        variables.append(Variable("surface_torque", np.asarray(r.surface_torque, dtype=float),
                                  "1", "surface torque T_s", "the stiff top's torque on the "
                                  "string (docs/string.md)"))
    variables.append(Variable("mode", np.asarray(r.mode, dtype=np.int8), "", "mode",
                              f"Filippov mode of the bit ({_MODEL_TITLES[r.model]})",
                              _mode_flags(r.model)))
    coordinates = []
    if r.params.scales is not None:
        arrays = _physical_arrays(r)
        coordinates.append(Variable("time", arrays["time_s"], "s", "time", "tau sqrt(I/C)"))
        for name, field, _, _, units, long_name, comment in _PHYSICAL:
            if arrays[field] is not None:
                variables.append(Variable(name, arrays[field], units, long_name, comment))
    return coord, coordinates, variables


def fast_series(fast: FastResult) -> tuple:
    """The columns of a run of the fast subsystem (:meth:`FastResult.time_series
    <drillsim.axial.FastResult.time_series>`), as :func:`time_series` returns them."""
    coord = Variable("s", np.asarray(fast.s, dtype=float), "1", "stretched time s",
                     "s = tau sqrt(n psi) (section 4)")
    variables = [
        Variable("w1", np.asarray(fast.w1, dtype=float), "1", "w1",
                 "u(s - tb_n) - u(s) - vb0 (tb_n - tb_n0) (4.3)"),
        Variable("w2", np.asarray(fast.w2, dtype=float), "1", "w2", "du/ds (4.4)"),
        Variable("friction", np.asarray(fast.friction, dtype=float), "1",
                 "wearflat friction lam_n gb", "(4.5), the Filippov value in stick"),
        Variable("mode", np.asarray(fast.mode, dtype=np.int8), "", "mode",
                 f"Filippov mode ({_MODEL_TITLES['fast']})", _mode_flags("fast")),
    ]
    return coord, [], variables


# -- attributes ---------------------------------------------------------------------------

_INT32 = 2 ** 31


def _attr(value):
    """A value netCDF can store as an attribute, or None to leave it out.

    None is left out (netCDF has no null); a bool becomes 0 or 1; an integer beyond
    the 32 bits of netCDF3 becomes a float.
    """
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, np.integer)):
        return int(value) if -_INT32 <= int(value) < _INT32 else float(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    return str(value)


def attributes(obj: SimulationResult | FastResult) -> dict:
    """The dataset attributes of a run (see the module docstring), netCDF-ready."""
    _check_result(obj, "attributes")
    run = obj.run
    model = obj.kind
    out = {
        "Conventions": "CF-1.8",
        "title": f"drillsim: a run of {_MODEL_TITLES[model]}",
        "source": f"drillsim {__version__}",
        "references": REFERENCE,
        "drillsim_version": __version__,
        "model": model,
        "status": run.status,
        "message": run.message,
        "dt": run.dt,
        "t_start": run.t_start,
        "t_final": run.t_final,
    }
    if _is_fast(obj):
        out.update(obj.numbers())
        out["mean_friction"] = obj.mean_friction()
    else:
        p = run.params
        out.update({f"param_{k}": v for k, v in p.as_dict(scales=False).items()})
        if p.scales is not None:
            out.update({f"scales_{k}": v for k, v in dataclasses.asdict(p.scales).items()})
        out.update({f"summary_{k}": v for k, v in run.summary().items()})
        field = _field_summary(run)
        if field is not None:
            out.update({f"field_{k}": v for k, v in field.as_dict().items()})
    out.update({f"event_count_{k}": v for k, v in sorted(run.stats.counts.items())})
    return {k: a for k, a in ((k, _attr(v)) for k, v in out.items()) if a is not None}


def _field_summary(result):
    """The run's summary in field units, or None where it cannot be had (no scales, no
    bit radius, not the full model, nothing to average)."""
    s = result.params.scales
    if s is None or s.radius is None or result.model != Model.FULL:
        return None
    try:
        return to_physical(result).summary
    except ValueError:
        return None


def _events(obj):
    events = obj.run.events
    codes = {kind: i for i, kind in _EVENT_FLAGS}
    times = np.array([t for t, _ in events], dtype=float)
    kinds = np.array([codes[EventKind(k).value] for _, k in events], dtype=np.int8)
    return times, kinds


# -- xarray ------------------------------------------------------------------------------

def _import(module, what):
    try:
        return __import__(module)
    except ImportError:
        raise ImportError(f"{what} needs {module}: {_XARRAY_HINT} (it brings pandas too)") \
            from None


def to_xarray(obj: SimulationResult | FastResult) -> xarray.Dataset:
    """A run as an :class:`xarray.Dataset` (see the module docstring for its content).

    Parameters
    ----------
    obj : SimulationResult or drillsim.axial.FastResult

    Returns
    -------
    xarray.Dataset
        Dimensions ``t`` (``s`` for a fast-subsystem run) and ``event``; written to
        netCDF by ``ds.to_netcdf("run.nc")``.

    Raises
    ------
    ImportError
        Without xarray, naming the extra to install.
    """
    _check_result(obj, "to_xarray")
    xr = _import("xarray", "to_xarray")
    coord, coordinates, variables = time_series(obj)
    dim = coord.name
    coords = {dim: (dim, coord.values, coord.attrs())}
    coords.update({c.name: (dim, c.values, c.attrs()) for c in coordinates})
    data = {v.name: (dim, v.values, v.attrs()) for v in variables}
    times, kinds = _events(obj)
    data["event_t"] = ("event", times, Variable("event_t", times, "1", "event time",
                                                f"located time of the event, in {coord.name}"
                                                ).attrs())
    data["event_kind"] = ("event", kinds, Variable("event_kind", kinds, "", "event kind",
                                                   "drillsim.EventKind", _EVENT_FLAGS).attrs())
    return xr.Dataset(data, coords=coords, attrs=attributes(obj))


def params_from_dataset(ds: xarray.Dataset) -> Params:
    """The :class:`~drillsim.Params` of a run's dataset (with its scales, if it has them).

    Parameters
    ----------
    ds : xarray.Dataset
        Made by :func:`to_xarray`, e.g. read back by ``xarray.open_dataset``.
    """
    from .params import GROUPS, Params

    attrs = ds.attrs
    missing = [g for g in GROUPS if f"param_{g}" not in attrs]
    if missing:
        raise ValueError("params_from_dataset: the dataset has no "
                         + ", ".join(f"param_{g}" for g in missing)
                         + " attribute: it is not a drillsim run's dataset"
                         + (" (a fast-subsystem run has tb_n, vb0, tb_n0, lam_n instead)"
                            if attrs.get("model") == "fast" else ""))
    values = {g: _plain(attrs[f"param_{g}"]) for g in GROUPS}
    fields = ("time", "length", "force", "torque", "radius")
    if "scales_time" in attrs:
        values["scales"] = {f: _plain(attrs[f"scales_{f}"]) if f"scales_{f}" in attrs else None
                            for f in fields}
    return Params.from_dict(values)


def _plain(value):
    """A numpy scalar read from a file as the Python number."""
    return value.item() if isinstance(value, np.generic) else value


def events_from_dataset(ds: xarray.Dataset) -> list:
    """The events of a run's dataset, as :class:`~drillsim.events.Event` in order.

    The kinds are read through the dataset's own ``flag_meanings``, so a file
    written by another drillsim version reads right.
    """
    for name in ("event_t", "event_kind"):
        if name not in ds:
            raise ValueError(f"events_from_dataset: the dataset has no {name!r} variable: it "
                             "is not a drillsim run's dataset")
    kind = ds["event_kind"]
    meanings = str(kind.attrs.get("flag_meanings", "")).split()
    values = [int(v) for v in np.atleast_1d(kind.attrs.get("flag_values", []))]
    table = dict(zip(values, meanings))
    return [Event(float(t), EventKind(table[int(k)]))
            for t, k in zip(ds["event_t"].values, kind.values)]


# -- pandas, CSV --------------------------------------------------------------------------

def to_dataframe(obj: SimulationResult | FastResult) -> pandas.DataFrame:
    """A run as a ``pandas.DataFrame``, one row per sample, indexed by time.

    The columns are the dataset's variables and extra coordinates (``time`` in
    seconds when the parameters have scales); ``mode`` is a
    ``pandas.Categorical`` of the mode names.  ``df.attrs`` holds the
    dataset's attributes and ``df.attrs["units"]`` each column's unit.

    Raises
    ------
    ImportError
        Without pandas, naming the extra to install.
    """
    _check_result(obj, "to_dataframe")
    pd = _import("pandas", "to_dataframe")
    coord, coordinates, variables = time_series(obj)
    columns, units = {}, {}
    for v in coordinates + variables:
        if v.flags:
            columns[v.name] = pd.Categorical(v.names(), categories=[n for _, n in v.flags])
        else:
            columns[v.name] = v.values
            units[v.name] = v.units
    index = pd.Index(coord.values, name=coord.name)
    df = pd.DataFrame(columns, index=index)
    df.attrs.update(attributes(obj))
    df.attrs["units"] = {coord.name: coord.units, **units}
    return df


def write_csv(obj: SimulationResult | FastResult, path: str | os.PathLike) -> Path:
    """Write a run's time series to a CSV file (the csv module; no pandas needed).

    One header line, then one line per sample: the time coordinate, the extra
    coordinates and the variables of :func:`time_series`.  A dimensional column's
    header carries its unit, ``bit_speed [rpm]``; ``mode`` is written as its name;
    numbers are written to their full precision (Python's ``repr``, ``nan``, ``inf``).
    The parameters and the summary are not in the file: write netCDF for those.
    The file appears complete or not at all (written aside, then renamed).

    Returns
    -------
    pathlib.Path
    """
    _check_result(obj, "write_csv")
    path = V.output_file("write_csv: path", path)     # a directory is refused, by its name
    coord, coordinates, variables = time_series(obj)
    columns = [coord] + coordinates + variables
    header = [c.name if c.flags or c.units == "1" else f"{c.name} [{c.units}]" for c in columns]
    data = [c.names() if c.flags else c.values.tolist() for c in columns]
    tmp = path.with_name(f".tmp-{os.getpid()}-{path.name}")
    try:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            writer = csv.writer(fh)
            writer.writerow(header)
            writer.writerows(zip(*data))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


# -- field units --------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True, repr=False)
class PhysicalRun(Display):
    """A run in field units: its summary and its recorded quantities.

    Attributes
    ----------
    summary : drillsim.field.FieldResults or None
        The operating point's figures (rate of penetration, bit speed, weight and
        torque on bit, depth of cut per revolution, MSE, stick fraction, severity),
        from :mod:`drillsim.field_results`; None for a model without the bit's law
        (the reduced model has no axial motion, hence no rate of penetration or MSE;
        under an imposed rotation or delay the bit's motion is not its own).
    time_s : ndarray
        Sample times [s].
    bit_speed_rpm : ndarray
        Bit speed ``Omega_o + phi' sqrt(C/I)`` [rev/min].
    rop_m_per_h : ndarray or None
        Rate of penetration, the bit's axial speed [m/h] (negative while it lifts);
        None for the reduced model.
    wob_kn : ndarray
        Weight on bit [kN].
    torque_kn_m : ndarray
        Torque on bit [kN m].
    depth_of_cut_mm : ndarray
        Depth of cut per bit revolution [mm] (2.19).
    """

    summary: object
    time_s: np.ndarray
    bit_speed_rpm: np.ndarray
    rop_m_per_h: np.ndarray | None
    wob_kn: np.ndarray
    torque_kn_m: np.ndarray
    depth_of_cut_mm: np.ndarray

    QUANTITIES = {
        "summary": Quantity("", "the operating point's figures in field units"),
        "time_s": Quantity("s", "time", ("time_s",)),
        "bit_speed_rpm": Quantity("rpm", "bit speed", ("time_s",)),
        "rop_m_per_h": Quantity("m/h", "rate of penetration", ("time_s",)),
        "wob_kn": Quantity("kN", "weight on bit", ("time_s",)),
        "torque_kn_m": Quantity("kN m", "torque on bit", ("time_s",)),
        "depth_of_cut_mm": Quantity("mm", "depth of cut per bit revolution", ("time_s",)),
    }

    def converted(self, units: str = "si") -> dict:
        """The arrays in a unit system of :data:`drillsim.units.SYSTEMS`:
        ``{field: (array, unit)}`` (``"imperial"``: klbf, ft lbf, ft/h, in; the summary's
        own is :meth:`drillsim.field.FieldResults.converted`)."""
        from .units import to_display

        kinds = {"time_s": ("time", "s"), "bit_speed_rpm": ("rotary_speed", "rpm"),
                 "rop_m_per_h": ("axial_speed", "m/h"), "wob_kn": ("force", "kN"),
                 "torque_kn_m": ("torque", "kN m"), "depth_of_cut_mm": ("depth_of_cut", "mm")}
        return {name: to_display(kind, getattr(self, name), units, unit)
                for name, (kind, unit) in kinds.items() if getattr(self, name) is not None}


def to_physical(result: SimulationResult, start: float | None = None) -> PhysicalRun:
    """A run's summary and arrays in field units (its parameters need physical scales).

    Parameters
    ----------
    result : SimulationResult
    start : float, optional
        Average the summary over ``[start, end]`` only (dimensionless time, e.g. to
        skip a transient), from the recorded samples:
        :func:`drillsim.field.result_in_field_units`.  By default the summary is the
        integrator's exact time averages over the whole run
        (:meth:`~drillsim.result.SimulationResult.summary`, independent of
        ``record_every``), converted by :func:`drillsim.field.field_results`.

    Returns
    -------
    PhysicalRun

    Raises
    ------
    ValueError
        When ``result.params.scales`` is None (the message says how to get scales),
        or there is nothing to average.
    """
    from .field_results import field_results, result_in_field_units
    from .growth import run_growth

    if not isinstance(result, Run) or _is_fast(result):
        raise ValueError(f"to_physical takes a drillsim.SimulationResult, got "
                         f"{type(result).__name__}")
    require_scales(result)
    arrays = _physical_arrays(result)
    summary = None
    # the systems with the bit's law, whatever turns the string and however it is resolved
    if result.model in (Model.FULL, Model.TOP_DRIVE, Model.STRING, Model.DRIVEN_STRING):
        if start is not None or result.status == Status.NOT_DRILLING:
            summary = result_in_field_units(result, 0.0 if start is None else start)
        else:
            means = _exact_means(result)
            summary = field_results(result.params, **means,
                                    growth=run_growth(result, severity=means["severity"]))
        if result.status == Status.FAILED:      # said in its notes, not read as a result
            summary = dataclasses.replace(summary, failed=True)
    elif start is not None:
        raise ValueError(f"to_physical(start=...): a summary in field units is for a model "
                         f"with the bit's law (this run is of the {result.model!r} model)")
    return PhysicalRun(summary=summary, **arrays)


def _exact_means(result):
    """The time averages :func:`drillsim.field.field_results` takes, from the summary."""
    s = result.summary()
    T = result.t_final - result.t_start
    if s["mean_axial_speed"] is None or T <= 0:
        raise ValueError(f"nothing to average: the run ({result.status}, t = [{result.t_start:g}, "
                         f"{result.t_final:g}]) has no duration")
    p = result.params
    mean_speed = p.omega0 + (result.final_state[2] - float(result.phi[0])) / T
    return dict(mean_axial_speed=s["mean_axial_speed"], mean_bit_speed=mean_speed,
                mean_wob=s["mean_weight_on_bit"], mean_torque=s["mean_torque_on_bit"],
                duration=T, torsional_stick_fraction=s["torsional_stick_fraction"],
                severity=(s["max_dphi"] - s["min_dphi"]) / (2.0 * mean_speed),
                bounced=result.bounced)


# -- HTML ---------------------------------------------------------------------------------

_HTML_SUMMARY = (
    ("std_dphi", "mean square of phi' (section 5.3)"),
    ("rms_dphi", "its root"),
    ("mean_lambda_n_g", "mean wearflat friction lambda_n <g>"),
    ("axial_stick_fraction", "share of time in axial stick"),
    ("torsional_stick_fraction", "share of time stopped"),
    ("mean_depth_of_cut", "mean depth of cut"),
    ("mean_weight_on_bit", "mean weight on bit"),
    ("mean_torque_on_bit", "mean torque on bit"),
    ("mean_axial_speed", "mean axial speed"),
    ("min_dphi", "lowest phi'"),
    ("max_dphi", "highest phi'"),
    ("t_bounce", "bouncing time"),
)
_HTML_FIELD = (
    ("duration_s", "duration", "s", "{:.4g}"),
    ("bit_speed_rpm", "mean bit speed", "RPM", "{:.4g}"),
    ("rop_m_per_h", "rate of penetration", "m/h", "{:.4g}"),
    ("depth_of_cut_mm", "depth of cut", "mm/rev", "{:.4g}"),
    ("mean_wob_kn", "weight on bit", "kN", "{:.4g}"),
    ("mean_torque_kn_m", "torque on bit", "kN m", "{:.4g}"),
    ("mse_mpa", "mechanical specific energy", "MPa", "{:.4g}"),
    ("severity", "stick-slip severity", "", "{:.3g}"),
)


def _number(value):
    if value is None:
        return "none"
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return str(int(value))
    return f"{float(value):.6g}"


def to_html(obj: SimulationResult | FastResult) -> str:
    """A small HTML table of a run, for Jupyter (``_repr_html_``).

    The model, the status and its message, the time range, the step, the samples,
    the events by kind and the main summary figures; in field units too when the
    parameters have scales.
    """
    _check_result(obj, "to_html")
    fast = _is_fast(obj)
    run = obj.run
    model = obj.kind
    esc = html.escape
    rows = [("model", esc(f"{model}: {_MODEL_TITLES[model]}")),
            ("status", esc(run.status)),
            ("message", esc(run.message)),
            ("s" if fast else "t", f"[{run.t_start:g}, {run.t_final:g}]"),
            ("ds" if fast else "dt", f"{run.dt:.4g}"),
            ("samples", str(run.t.size))]
    counts = run.stats.counts
    rows.append(("events", esc(", ".join(f"{k} {counts[k]}" for k in counts) or "none")))
    if fast:
        rows += [(k, f"{v:.6g}") for k, v in obj.numbers().items() if k != "ds"]
        rows.append(("mean friction", _number(obj.mean_friction())))
    else:
        rows.append(("params", esc(", ".join(f"{k} = {v:g}" for k, v in
                                              run.params.as_dict(scales=False).items()))))
        summary = run.summary()
        rows += [(key, f"{_number(summary[key])} <small>({esc(text)})</small>")
                 for key, text in _HTML_SUMMARY if summary.get(key) is not None]
        field = _field_summary(run)
        if field is not None:
            rows.append(("in field units", ""))
            rows += [(text, esc(f"{fmt.format(getattr(field, key))} {unit}".strip()))
                     for key, text, unit, fmt in _HTML_FIELD]
    body = "".join(f"<tr><th style='text-align:left'>{esc(k)}</th>"
                   f"<td style='text-align:left'>{v}</td></tr>" for k, v in rows)
    name = "FastResult" if fast else "SimulationResult"
    return (f"<table class='drillsim-result'><caption style='text-align:left'><b>{name}</b>"
            f"</caption>{body}</table>")
