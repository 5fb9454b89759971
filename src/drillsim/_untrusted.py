"""Readers of files drillsim did not write itself: rig files, sweep configs, stores, results.

Such a file may be damaged or crafted, so every reader here has limits, and fails
with a :class:`ValueError` saying what is wrong (the caller prefixes the file's
name and turns it into its documented error: ``RigFileError``, ``StoreError``, a
one-line exit 2 of the command line), never with a traceback, a hang or an
allocation it cannot afford:

* a path is a ``str`` or an :class:`os.PathLike` without NUL bytes (:func:`path_of`);
* only regular files are read: a directory, a device (``/dev/null``, ``/dev/zero``)
  or a FIFO is refused before anything is read, and a FIFO is opened without
  blocking (:func:`read_bytes`);
* a text file has a size limit, may start with a UTF-8 byte-order mark, and its
  tables and lists may nest at most :data:`MAX_DEPTH` deep (:func:`loads_toml`,
  :func:`loads_json`; the parsers of the standard library recurse, and a file
  nested thousands deep would otherwise end in a ``RecursionError``);
* an ``.npz`` archive is read member by member (:class:`NpzReader`): only the
  members asked for, each one's ``.npy`` header read first, and its declared shape
  and type checked against the member's size in the zip directory and against the
  caller's limit *before* its data is inflated or allocated; Python objects are
  never unpickled.
"""

from __future__ import annotations

import json
import math
import os
import stat
import sys
import zipfile
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from . import _validation as V

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

__all__ = ["MAX_DEPTH", "MAX_TEXT_BYTES", "path_of", "open_regular", "read_bytes", "read_text",
           "check_depth", "loads_toml", "loads_json", "NpzReader"]

#: Deepest nesting of tables and lists accepted in a TOML or JSON file (drillsim's own
#: files nest at most four deep).
MAX_DEPTH = 32
#: The largest text file read, a rig file or a sweep config: 1 MiB.
MAX_TEXT_BYTES = 1 << 20
#: Largest ``.npy`` header read (numpy writes about 128 bytes).
MAX_HEADER_BYTES = 10_000
_BOM = "\ufeff"


def path_of(name: str, value: Any) -> Path:
    """``value`` as a :class:`~pathlib.Path`: a non-empty ``str`` or ``os.PathLike``, no NUL
    (:func:`drillsim._validation.path_value`)."""
    return V.path_value(name, value, "file path")


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def open_regular(path: str | os.PathLike) -> BinaryIO:
    """A binary file object on ``path``, which must be a regular file.

    Opened without blocking (a FIFO would otherwise wait for a writer forever) and
    checked on the open descriptor, so that what is checked is what is read.

    Raises
    ------
    ValueError
        "it does not exist", "it is a directory", "it is a FIFO (named pipe)", ...
    """
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(os.fspath(path), flags)
    except FileNotFoundError:
        raise ValueError("it does not exist") from None
    except IsADirectoryError:
        raise ValueError("it is a directory") from None
    except PermissionError:
        raise ValueError("it is not readable (permission denied)") from None
    except OSError as exc:
        raise ValueError(f"it cannot be opened ({exc.strerror})") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise ValueError(f"it is {_kind(mode)}, not a regular file")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def read_bytes(path: str | os.PathLike, limit: int) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them."""
    with open_regular(path) as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise ValueError(f"it is larger than {_size(limit)}, the most this reader accepts")
    return data


def read_text(path: str | os.PathLike, limit: int = MAX_TEXT_BYTES) -> str:
    """The UTF-8 text of the regular file ``path`` (a byte-order mark is dropped)."""
    try:
        return read_bytes(path, limit).decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"it is not a UTF-8 text file (byte {exc.start})") from None


def check_depth(value: Any, limit: int = MAX_DEPTH) -> Any:
    """``value`` (parsed TOML or JSON), or a ValueError if it nests deeper than ``limit``."""
    todo = [(value, 0)]
    while todo:
        item, depth = todo.pop()
        if isinstance(item, (dict, list)):
            if depth >= limit:
                raise ValueError(f"its tables or lists nest more than {limit} deep")
            todo.extend((v, depth + 1) for v in (item.values() if isinstance(item, dict)
                                                 else item))
    return value


def loads_toml(text: str) -> dict:
    """Parsed TOML, at most :data:`MAX_DEPTH` deep (``tomllib.TOMLDecodeError`` as ValueError)."""
    try:
        data = tomllib.loads(text[1:] if text.startswith(_BOM) else text)
    except RecursionError:
        raise ValueError(f"not valid TOML: its tables or lists nest more than {MAX_DEPTH} "
                         "deep") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"not valid TOML: {exc}") from None
    return check_depth(data)


def loads_json(text: str) -> Any:
    """Parsed JSON, at most :data:`MAX_DEPTH` deep; its errors as ValueError."""
    try:
        data = json.loads(text[1:] if text.startswith(_BOM) else text)
    except RecursionError:
        raise ValueError(f"not valid JSON: it nests more than {MAX_DEPTH} deep") from None
    except ValueError as exc:
        raise ValueError(f"not valid JSON: {exc}") from None
    return check_depth(data)


def _size(n: int) -> str:
    for unit, factor in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= factor:
            return f"{n / factor:.3g} {unit}"
    return f"{n} bytes"


class NpzReader:
    """The members of an ``.npz`` archive, read one at a time within a budget of bytes.

    Use it as a context manager; :meth:`header` reads a member's declared shape and
    type (checked against the member's size), :meth:`array` its data.  Every error
    is a ``ValueError`` saying what is wrong with the archive.

    Parameters
    ----------
    path : str or os.PathLike
        A regular file (refused otherwise, see :func:`open_regular`).
    max_bytes : int
        The most bytes the arrays read may hold together; an archive whose members
        asked for declare more is refused before their data is read.
    """

    def __init__(self, path: str | os.PathLike, max_bytes: int) -> None:
        self._file = open_regular(path)
        try:
            magic = self._file.read(6)
            if magic.startswith(b"\x93NUMPY"):
                raise ValueError("it is a single .npy array, not an .npz archive")
            if not magic.startswith(b"PK"):
                raise ValueError("it is not an .npz archive (not a zip file)")
            self._file.seek(0)
            try:
                self._zip = zipfile.ZipFile(self._file)
                self._members = {info.filename: info for info in self._zip.infolist()}
            except (zipfile.BadZipFile, zipfile.LargeZipFile, OSError, EOFError,
                    ValueError, NotImplementedError) as exc:
                raise ValueError(f"it is not a valid .npz archive ({exc})") from None
        except BaseException:
            self._file.close()
            raise
        self.budget = int(max_bytes)
        self._headers = {}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self._zip.close()
        self._file.close()

    @property
    def files(self) -> list:
        """The array names (members without their ``.npy``), in the archive's order."""
        return [name[:-4] for name in self._members if name.endswith(".npy")]

    def __contains__(self, name: str) -> bool:
        return name + ".npy" in self._members

    def header(self, name: str) -> tuple:
        """``(shape, dtype)`` of the array ``name``, as its header declares them.

        Raises
        ------
        ValueError
            If the member is missing, its header is not a valid ``.npy`` header, it
            holds Python objects, or its declared shape and type do not match its size.
        """
        if name not in self._headers:
            self._headers[name] = self._read_header(name)
        shape, dtype, _, _ = self._headers[name]
        return shape, dtype

    def _read_header(self, name):
        info = self._members.get(name + ".npy")
        if info is None:
            raise KeyError(name)
        try:
            with self._zip.open(info) as f:
                version = np.lib.format.read_magic(f)
                length = int.from_bytes(f.read(2 if version == (1, 0) else 4), "little")
                if version not in ((1, 0), (2, 0)) or length > MAX_HEADER_BYTES:
                    raise ValueError(f"its member {name!r} has an .npy header this reader "
                                     "does not accept")
                f.seek(6 + 2)
                read = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                        else np.lib.format.read_array_header_2_0)
                shape, fortran, dtype = read(f, max_header_size=MAX_HEADER_BYTES)
                offset = f.tell()
        except ValueError as exc:
            if "member" in str(exc):
                raise
            raise ValueError(f"its member {name!r} is not a valid .npy array ({exc})") from None
        except (OSError, EOFError, zipfile.BadZipFile, NotImplementedError) as exc:
            raise ValueError(f"its member {name!r} cannot be read "
                             f"({type(exc).__name__}: {exc})") from None
        if dtype.hasobject:
            raise ValueError(f"its member {name!r} holds Python objects: not a file written "
                             "by drillsim")
        nbytes = math.prod(shape) * dtype.itemsize
        if offset + nbytes != info.file_size:
            raise ValueError(f"its member {name!r} declares shape {shape} of {dtype} "
                             f"({_size(nbytes)}) but holds {_size(info.file_size - offset)}")
        return shape, dtype, fortran, nbytes

    def array(self, name: str, shape: tuple | None = None) -> np.ndarray:
        """The array ``name``; with ``shape``, refused unless it has that shape.

        Its size is taken from the budget before its data is inflated.
        """
        self.header(name)
        declared, dtype, fortran, nbytes = self._headers[name]
        if shape is not None and declared != tuple(shape):
            raise ValueError(f"{name} has shape {declared}, expected {tuple(shape)}")
        if nbytes > self.budget:
            raise ValueError(f"its arrays hold more than {_size(self.budget)}, the most this "
                             "reader accepts")
        self.budget -= nbytes
        buffer = bytearray(nbytes)
        try:
            with self._zip.open(self._members[name + ".npy"]) as f:
                f.seek(self._members[name + ".npy"].file_size - nbytes)
                view, got = memoryview(buffer), 0
                while got < nbytes:
                    n = f.readinto(view[got:])
                    if not n:
                        break
                    got += n
        except (OSError, EOFError, zipfile.BadZipFile, ValueError) as exc:
            raise ValueError(f"its member {name!r} cannot be read "
                             f"({type(exc).__name__}: {exc})") from None
        if got != nbytes:
            raise ValueError(f"its member {name!r} is truncated")
        if dtype.itemsize == 0:
            return np.zeros(declared, dtype)
        values = np.frombuffer(buffer, dtype=dtype)
        return values.reshape(declared, order="F" if fortran else "C")
