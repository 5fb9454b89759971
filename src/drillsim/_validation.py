"""Validation of arguments at the boundary of the public API, shared by every module.

Each function checks one argument and returns it normalised (a ``float``, an
``int``, a tuple, a :class:`~pathlib.Path`), or raises a :class:`ValueError` whose
message names the argument, repeats the value and states the valid range, in one
of two forms::

    psi must be a real number, got '2'
    psi = -1.0 is out of range; valid range: psi > 0

Conventions (the same everywhere in drillsim):

* ``bool`` is never a number (``True`` is refused where a number is expected),
  nor is a string (``"4"`` is refused, never converted);
* numbers are ``numbers.Real`` / ``numbers.Integral`` instances, so numpy scalars
  (``np.float64``, ``np.int64``) are accepted like Python's;
* real numbers must be finite unless the caller allows infinities;
* every check happens before any work is done.

Exceptions raised by a user's callable (a history, a rotation, a step rule, a
progress callback) are not wrapped: they propagate unchanged, with their own
traceback; only what a callable *returns* is validated here.
"""

from __future__ import annotations

import enum
import math
import numbers
import os
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["out_of_range", "real", "checked", "check_range", "integer", "positive_int",
           "check_count", "choice", "member", "names", "real_vector", "real_array", "instance",
           "callable_", "path_value", "output_file", "output_directory", "input_file"]


def out_of_range(name: str, value: Any, valid: str) -> ValueError:
    """The error for a value of the right type outside its range."""
    return ValueError(f"{name} = {value!r} is out of range; valid range: {valid}")


def _bounds_text(name, gt, ge, lt, le):
    low = f"{gt:g} < " if gt is not None else f"{ge:g} <= " if ge is not None else ""
    high = f" < {lt:g}" if lt is not None else f" <= {le:g}" if le is not None else ""
    if not low and not high:
        return f"finite {name}"
    if low and high:
        return f"{low}{name}{high}"
    if low:     # "psi > 0" reads better than "0 < psi"
        return f"{name} {'>' if gt is not None else '>='} {gt if gt is not None else ge:g}"
    return f"{name}{high}"


def _in_bounds(v, gt, ge, lt, le):
    return ((gt is None or v > gt) and (ge is None or v >= ge)
            and (lt is None or v < lt) and (le is None or v <= le))


def _is_real(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def real(name: str, value: Any, *, gt: float | None = None, ge: float | None = None,
         lt: float | None = None, le: float | None = None, valid: str | None = None,
         allow_inf: bool = False) -> float:
    """A real number within bounds, as a ``float``.

    Parameters
    ----------
    name : str
        The argument's name, as the user wrote it.
    value : object
        What was given.
    gt, ge, lt, le : float, optional
        Strict / inclusive lower and upper bounds.
    valid : str, optional
        The valid range in words (default: built from the bounds, e.g. ``"psi > 0"``);
        give it when the range depends on other arguments (``"0 < dt < tau_n0/4 = 0.065"``).
    allow_inf : bool
        Accept ``+inf`` / ``-inf`` (still subject to the bounds); NaN is never accepted.
    """
    if not _is_real(value):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    v = float(value)
    if math.isnan(v) or (math.isinf(v) and not allow_inf):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if not _in_bounds(v, gt, ge, lt, le):
        raise out_of_range(name, value, valid or _bounds_text(name, gt, ge, lt, le))
    return v


def checked(name: str, value: Any, ok: Callable[[float], bool], valid: str) -> float:
    """A real number with ``ok(value)`` true, as a ``float`` (``valid`` states the range).

    For a range that bounds cannot say (``step != 0``, ``0 < dt < tau_n0/4``); a range
    of bounds is :func:`real`'s.
    """
    v = real(name, value)
    if not ok(v):
        raise out_of_range(name, value, valid)
    return v


def check_range(name: str, value: Any, low: float, high: float, unit: str = "") -> float:
    """``value`` as a float if ``low <= value <= high``; else a ValueError naming ``name``."""
    unit = f" ({unit})" if unit else ""
    return checked(name, value, lambda v: low <= v <= high, f"{low:g} <= {name} <= {high:g}{unit}")


def integer(name: str, value: Any, *, ge: int | None = None, le: int | None = None,
            valid: str | None = None, whole_floats: bool = False) -> int:
    """An integer within bounds, as an ``int``.

    ``numbers.Integral`` values (``48``, ``np.int64(48)``) are accepted; ``bool`` is
    not.  With ``whole_floats``, a real number with an integer value (``6.0``) is
    accepted too (``Params(n=6.0)``); otherwise ``1.5`` and ``6.0`` are refused.
    """
    what = "an integer" + ("" if ge is None and le is None else
                           f" ({valid or _bounds_text(name, None, ge, None, le)})")
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
        v = int(value)
    elif whole_floats and _is_real(value) and math.isfinite(value) and float(value).is_integer():
        v = int(value)
    else:
        raise ValueError(f"{name} must be {what}, got {value!r}")
    if not _in_bounds(v, None, ge, None, le):
        raise out_of_range(name, value, valid or _bounds_text(name, None, ge, None, le))
    return v


def positive_int(name: str, value: Any) -> int:
    """An integer ``>= 1``, as an ``int`` (an integer-valued float such as ``6.0`` too)."""
    return integer(name, value, ge=1, valid="integer >= 1", whole_floats=True)


def check_count(name: str, value: Any, high: int) -> int:
    """``value`` as an int if it is an integer in ``[1, high]``; else a ValueError naming it."""
    count = positive_int(name, value)
    if count > high:
        raise ValueError(f"{name} = {value!r} is out of range; valid range: 1 <= {name} <= {high}")
    return count


def choice(name: str, value: Any, options: Iterable[Any]) -> Any:
    """One of ``options`` (compared with ``==``; unhashable values are refused cleanly)."""
    options = tuple(options)
    try:
        ok = any(type(value) is type(o) and value == o for o in options)
    except Exception:  # noqa: BLE001 - an object whose == misbehaves is not an option
        ok = False
    if not ok:
        raise ValueError(f"{name} = {value!r} is not valid; valid values: "
                         + ", ".join(repr(o) for o in options))
    return value


def member(name: str, value: Any, options: Iterable[enum.Enum]) -> Any:
    """One of the string-valued enum members ``options``, given as a member or its string."""
    options = tuple(options)
    for o in options:
        if type(value) in (type(o), str) and value == o.value:
            return o
    raise ValueError(f"{name} = {value!r} is not valid; valid values: "
                     + ", ".join(repr(o.value) for o in options))


def names(name: str, value: Any, options: Iterable[str]) -> tuple[str, ...]:
    """A name or an iterable of names, each one of ``options`` (e.g. ``stop_on``), as a tuple.

    ``None``, numbers and anything but strings inside are refused.
    """
    options = tuple(options)
    items = (value,) if isinstance(value, str) else value
    if isinstance(items, (bytes, dict)) or not isinstance(items, Iterable):
        raise ValueError(f"{name} must be a name or a sequence of names among "
                         f"{', '.join(options)}; got {value!r}")
    items = tuple(items)
    for item in items:
        if not isinstance(item, str) or item not in options:
            raise ValueError(f"{name}: {item!r} is not valid; valid values: "
                             + ", ".join(repr(o) for o in options))
    return items


def real_vector(name: str, value: Any, length: int, *, labels: Sequence[str] | None = None
                ) -> tuple[float, ...]:
    """A sequence of ``length`` finite real numbers, as a tuple of floats.

    A string, a mapping, a set or a sequence holding strings or bools is refused.
    ``labels`` names the components in the message (e.g. ``("u", "du", "phi", "dphi")``).
    """
    what = f"a sequence ({', '.join(labels)})" if labels else "a sequence"
    what += f" of {length} finite real numbers"
    if isinstance(value, (str, bytes, dict, set, frozenset)) or not isinstance(
            value, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be {what}, got {value!r}")
    items = list(np.asarray(value).tolist()) if isinstance(value, np.ndarray) else list(value)
    if len(items) != length or not all(_is_real(v) and math.isfinite(v) for v in items):
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return tuple(float(v) for v in items)


def real_array(name: str, value: Any, *, ge: float | None = None, gt: float | None = None,
               valid: str | None = None) -> tuple[np.ndarray, bool]:
    """A real scalar or array, finite and within bounds, as a float array and a scalar flag.

    Strings, bools, objects and complex numbers are refused, in an array or alone.
    Returns ``(values, is_scalar)``; ``values`` has the shape of ``value``.
    """
    if isinstance(value, (str, bytes)):
        raise ValueError(f"{name} must be a real number or an array of real numbers, "
                         f"got {value!r}")
    try:
        values = np.asarray(value)
    except Exception:  # noqa: BLE001 - ragged or otherwise not an array
        values = None
    if values is None or values.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a real number or an array of real numbers, "
                         f"got {value!r}")
    values = values.astype(float)
    bad = ~np.isfinite(values)
    with np.errstate(invalid="ignore"):
        if gt is not None:
            bad |= ~(values > gt)
        if ge is not None:
            bad |= ~(values >= ge)
    if bad.any():
        first = values[bad].flat[0]
        text = valid or ("finite " + _bounds_text(name, gt, ge, None, None)
                         if gt is not None or ge is not None else f"finite {name}")
        raise out_of_range(name, float(first), text)
    return values, values.ndim == 0


def instance(name: str, value: Any, cls: type, what: str) -> Any:
    """An instance of ``cls`` (``what`` names the type for the user, e.g. ``"a drillsim.Params"``)."""
    if not isinstance(value, cls):
        raise ValueError(f"{name} must be {what}, got {type(value).__name__}")
    return value


def callable_(name: str, value: Any, what: str = "a callable") -> Callable:
    """A callable (a function, a lambda, an object with ``__call__``)."""
    if not callable(value):
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return value


def path_value(name: str, value: Any, what: str = "path") -> Path:
    """``value`` as a :class:`~pathlib.Path`: a non-empty ``str`` or ``os.PathLike`` with no
    NUL byte (``what`` names it in the messages, e.g. ``"file path"``)."""
    if isinstance(value, (str, os.PathLike)) and not isinstance(value, bytes):
        text = os.fspath(value)
        if isinstance(text, str) and text.strip():
            if "\0" in text:
                raise ValueError(f"{name} = {text!r} holds a NUL byte; give a {what}")
            return Path(text)
    suffix = " (a str or os.PathLike)" if what != "path" else ""
    raise ValueError(f"{name} must be a {what}{suffix}, got {value!r}")


def output_file(name: str, value: Any, *, suffixes: Iterable[str] | None = None) -> Path:
    """A file to be written: a named file in an existing directory, not a directory.

    Parameters
    ----------
    suffixes : iterable of str, optional
        Allowed extensions (``".png"``, ...); the path must end in one of them.

    Nothing is created: the check is made before any work, so that a bad path
    fails at once and writes nothing.
    """
    path = path_value(name, value)
    if path.is_dir() or path.name in ("", ".", "..") or _ends_with_separator(value):
        raise ValueError(f"{name} = {os.fspath(value)!r} is a directory; give a file name")
    if suffixes is not None:
        suffixes = tuple(suffixes)
        if path.suffix.lower() not in suffixes or path.stem in ("", "."):
            raise ValueError(f"{name} = {os.fspath(value)!r} must be a file name ending in "
                             + ", ".join(suffixes))
    parent = path.parent
    if not parent.is_dir():
        state = "is not a directory" if parent.exists() else "does not exist"
        raise ValueError(f"{name} = {os.fspath(value)!r}: the folder {str(parent)!r} {state}")
    if not os.access(parent, os.W_OK):
        raise ValueError(f"{name} = {os.fspath(value)!r}: the folder {str(parent)!r} is not "
                         "writable")
    return path


def _ends_with_separator(value) -> bool:
    text = os.fspath(value)
    return text.endswith(os.sep) or (os.altsep is not None and text.endswith(os.altsep))


def output_directory(name: str, value: Any) -> Path:
    """A directory to write into: an existing directory, or one that can be created.

    Refused: an existing file, and a path whose nearest existing ancestor is not a
    writable directory.  Nothing is created here.
    """
    path = path_value(name, value)
    if path.exists() and not path.is_dir():
        raise ValueError(f"{name} = {os.fspath(value)!r} exists and is not a directory")
    ancestor = path
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise ValueError(f"{name} = {os.fspath(value)!r}: {str(ancestor)!r} is not a directory")
    if not os.access(ancestor, os.W_OK):
        raise ValueError(f"{name} = {os.fspath(value)!r}: {str(ancestor)!r} is not writable")
    return path


def input_file(name: str, value: Any) -> Path:
    """An existing, readable regular file (not a directory, a device or a FIFO)."""
    path = path_value(name, value)
    if not path.is_file():
        state = ("is a directory" if path.is_dir() else
                 "is not a regular file (a device or a FIFO?)" if path.exists() else
                 "does not exist")
        raise ValueError(f"{name} = {os.fspath(value)!r} {state}; give an existing file")
    if not os.access(path, os.R_OK):
        raise ValueError(f"{name} = {os.fspath(value)!r} is not readable")
    return path
