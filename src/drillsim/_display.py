"""How a result shows itself: a short ``repr``, an HTML table for Jupyter, a CF dataset.

A result class declares its quantities once, in ``QUANTITIES`` (a name, its UDUNITS
unit, its CF ``long_name`` and, for an array, its dimensions), and inherits from
:class:`Display`:

- ``repr(result)`` names the class and its quantities, at most three lines: the
  scalars, then the arrays summarised by their size and range (never their values);
- ``result._repr_html_()`` is a table of every quantity with its unit and meaning;
- ``result.to_xarray()`` is an :class:`xarray.Dataset` whose variables and coordinates
  carry CF ``units`` and ``long_name``, the strings and flags as attributes, the
  parameters as ``param_*`` attributes (as a run's, :mod:`drillsim.export`).

Units are UDUNITS strings; ``"1"`` is dimensionless (the model's scaled variables,
section 2 of docs/model.md), ``""`` no unit at all (a count, a label).
"""

from __future__ import annotations

import dataclasses
import html
from typing import ClassVar

import numpy as np

from ._version import REFERENCE, __version__

__all__ = ["Quantity", "Display", "brief", "html_table", "wrap"]

#: The longest ``repr``, in lines of :data:`WIDTH` characters.
LINES = 3
WIDTH = 88
#: The indent of the continuation lines.
INDENT = "    "


@dataclasses.dataclass(frozen=True)
class Quantity:
    """One quantity of a result.

    Attributes
    ----------
    units : str
        UDUNITS unit (``"1"`` dimensionless, ``""`` none).
    long_name : str
        CF ``long_name``: what it is, in words.
    dims : tuple of str
        Dimensions of an array (``()`` for a scalar).  A quantity whose only dimension
        is its own name is a coordinate.
    """

    units: str
    long_name: str
    dims: tuple = ()


def brief(value: object) -> str:
    """``value`` in a few characters: numbers to 6 digits, arrays by size and range."""
    if value is None:
        return "None"
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.6g}"
    if isinstance(value, (complex, np.complexfloating)):
        return f"{complex(value):.4g}"
    if isinstance(value, str):
        return repr(value if len(value) <= 48 else value[:45] + "...")
    if isinstance(value, np.ndarray):
        n = value.size
        if n == 0:
            return "[] (empty)"
        if value.dtype.kind == "c":
            return f"[{n} complex, |max| {np.max(np.abs(value)):.4g}]"
        if value.dtype.kind == "b":
            return f"[{n} flags, {int(np.sum(value))} true]"
        if value.dtype.kind in "fiu":
            finite = value[np.isfinite(value)] if value.dtype.kind == "f" else value
            if finite.size == 0:
                return f"[{n} values, all NaN]"
            shape = "x".join(map(str, value.shape))
            return f"[{shape} values in {np.min(finite):.4g} .. {np.max(finite):.4g}]"
        return f"[{value.size} {value.dtype.kind}]"
    if isinstance(value, Display):
        return value.one_line()
    if isinstance(value, (list, tuple)):
        if len(value) <= 3 and all(isinstance(v, (str, int, float)) for v in value):
            return "(" + ", ".join(brief(v) for v in value) + ")"
        kinds = sorted({type(v).__name__ for v in value})
        return f"[{len(value)} {'/'.join(kinds) or 'items'}]"
    return f"<{type(value).__name__}>"


def html_table(name: str, rows: list) -> str:
    """A small HTML table with the caption ``name``: rows ``(field, value, unit, meaning)``
    of plain text (escaped here)."""
    esc = html.escape
    cell = "<td style='text-align:left'>{}</td>"
    body = "".join("<tr><th style='text-align:left'>" + esc(field) + "</th>"
                   + "".join(cell.format(esc(str(c))) for c in rest) + "</tr>"
                   for field, *rest in rows)
    return (f"<table class='drillsim-result'><caption style='text-align:left'><b>{esc(name)}"
            f"</b></caption><tr><th>field</th><th>value</th><th>unit</th><th>meaning</th>"
            f"</tr>{body}</table>")


def wrap(head: str, parts: list) -> str:
    """``head`` and the ``parts`` joined by commas and closed by ``)``, in lines of at most
    :data:`WIDTH` characters broken between parts, at most :data:`LINES` of them (the
    parts that do not fit are left out, ``...`` says so)."""
    lines, line, fresh = [], head, True
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        piece = part + (")" if last else ",")
        # on the last line, room for " ...)" unless this is the last part
        room = WIDTH - (5 if len(lines) == LINES - 1 and not last else 0)
        if not fresh and len(line) + 1 + len(piece) > room:
            if len(lines) == LINES - 1:
                return "\n".join(lines + [line + " ...)"])
            lines.append(line)
            line, fresh = INDENT, True
        line += piece if fresh else " " + piece
        fresh = False
    return "\n".join(lines + [line if parts else head + ")"])


def _is_scalar(value):
    return value is None or isinstance(value, (bool, int, float, complex, str, np.number,
                                               np.bool_))


def _netcdf_attr(value):
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, float, str, np.number)):
        return value
    return str(value)


class Display:
    """The shared ``__repr__``, ``_repr_html_`` and ``to_xarray`` of a result class.

    A subclass sets ``QUANTITIES`` (``{name: Quantity}``, in display order); each
    name is an attribute or a property of the result.  An optional ``params``
    attribute (a :class:`~drillsim.Params`) is shown and exported too.
    """

    QUANTITIES: ClassVar[dict] = {}

    def _values(self):
        """``(name, value, quantity)`` of every declared quantity."""
        return [(name, getattr(self, name), q) for name, q in self.QUANTITIES.items()]

    def one_line(self, width: int = 56) -> str:
        """The class and its first scalar quantities in at most ``width`` characters (a
        result inside another's repr)."""
        text = f"{type(self).__name__}("
        parts = [f"{name}={brief(value)}" for name, value, q in self._values()
                 if not q.dims and _is_scalar(value)]
        for i, part in enumerate(parts):
            if len(text) + len(part) + 6 > width:
                return text + "...)"
            text += part + (", " if i < len(parts) - 1 else "")
        return text + ")"

    def __repr__(self):
        values = self._values()     # the scalars first, then the arrays by size and range
        parts = [f"{name}={brief(value)}" for name, value, q in values
                 if not q.dims and _is_scalar(value)]
        parts += [f"{name}={brief(value)}" for name, value, q in values
                  if q.dims or not _is_scalar(value)]
        return wrap(f"{type(self).__name__}(", parts)

    def _repr_html_(self):
        rows = [(name, brief(value), q.units, q.long_name) for name, value, q in self._values()]
        params = getattr(self, "params", None)
        if params is not None:
            rows.append(("params", ", ".join(f"{k} = {v:g}" for k, v in
                                             params.as_dict(scales=False).items()), "", ""))
        return html_table(type(self).__name__, rows)

    def to_xarray(self):
        """The result as an :class:`xarray.Dataset` (needs ``pip install 'drillsim[xarray]'``).

        Every numeric quantity is a variable (an array along its dimensions, a number
        as a scalar variable; a complex one as ``<name>_real`` and ``<name>_imag``)
        with CF ``units`` and ``long_name``; the strings, flags and lists of strings
        are attributes; the parameters are the attributes ``param_*``; nested results
        (a branch's orbits) are left out.  The dataset can be written to
        netCDF.
        """
        try:
            import xarray as xr
        except ImportError:
            raise ImportError("to_xarray needs xarray: pip install 'drillsim[xarray]'") from None

        coords, data = {}, {}
        attrs = {"Conventions": "CF-1.8", "title": f"drillsim: a {type(self).__name__}",
                 "source": f"drillsim {__version__}", "references": REFERENCE}
        for name, value, q in self._values():
            if value is None or isinstance(value, Display):
                continue        # a nested result: in the table, not in the dataset
            if isinstance(value, (str, bool, np.bool_)):
                attrs[name] = _netcdf_attr(value)
                continue
            if isinstance(value, (list, tuple)):
                if all(isinstance(v, str) for v in value):
                    attrs[name] = " ".join(value)
                    continue
                if not all(isinstance(v, (int, float, np.number)) for v in value):
                    continue    # a list of results: in the table, not in the dataset
            value = np.asarray(value)
            if value.ndim != len(q.dims):
                raise ValueError(f"{type(self).__name__}.{name}: {value.ndim} dimensions, "
                                 f"declared {q.dims}")
            cf = {"long_name": q.long_name}
            if q.units:
                cf["units"] = q.units
            target = coords if q.dims == (name,) else data
            if value.dtype.kind == "c":
                target[f"{name}_real"] = (q.dims, value.real, {**cf, "long_name":
                                                               f"real part of {q.long_name}"})
                target[f"{name}_imag"] = (q.dims, value.imag, {**cf, "long_name":
                                                               f"imaginary part of {q.long_name}"})
            elif value.dtype.kind == "b":
                flags = {"long_name": q.long_name, "flag_values": np.array([0, 1], np.int8),
                         "flag_meanings": "false true"}
                target[name] = (q.dims, value.astype(np.int8), flags)
            else:
                target[name] = (q.dims, value, cf)
        params = getattr(self, "params", None)
        if params is not None:
            attrs.update({f"param_{k}": v for k, v in params.as_dict(scales=False).items()})
        return xr.Dataset(data, coords=coords, attrs=attrs)
