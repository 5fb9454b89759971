"""The on-disk store of a sweep: one manifest and one file per finished chunk.

Layout of a store directory::

    manifest.json          the key and the arguments that made the store
    chunk-000000.npz       the records of chunk 0 (its cells' fields), ...
    .lock                  held by the sweep that has the store open

Every file is written atomically: to a temporary file in the same directory,
flushed and fsync'ed, then moved over its final name with :func:`os.replace`,
so a sweep killed at any instant (even by ``SIGKILL``) leaves only whole files.
Only the driving process writes (workers return their records to it).

*One sweep at a time.*  A sweep holds an exclusive lock on ``.lock`` (``flock``;
``msvcrt.locking`` on Windows) from the moment it opens the store until it
returns, and writes its process id, host and start time into it.  A second sweep
on the same store is refused at once with :class:`StoreBusyError`, before it
touches any file, so the first is never disturbed.  The operating system
releases the lock when the process ends, even by ``SIGKILL``: a killed sweep
never leaves the store locked.

*Checked on load.*  Every chunk file holds the SHA-256 of its records; a chunk
whose checksum, fields, types or length do not match is ignored with a warning
and computed again; one that belongs to another sweep raises
:class:`StoreMismatchError`; a directory (or anything but a regular file) in
place of a chunk file raises :class:`StoreError` before any work.

The *key* is the SHA-256 of the canonical JSON of every argument that can change
a result: the base parameters, the grid and its starts, ``revolutions``,
``transient``, the step of every cell, the chunk size, the classification
constants, the record fields and the drillsim version.  A store whose key differs
from the sweep's is refused with :class:`StoreMismatchError`, naming what differs;
it is never mixed.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import socket
import time
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .._untrusted import NpzReader, loads_json, path_of, read_text

if TYPE_CHECKING:
    from collections.abc import Iterable
    from typing import TextIO
    from .grid import Chunk

__all__ = ["StoreError", "StoreMismatchError", "StoreBusyError", "Store", "arguments_key",
           "atomic_write_bytes", "columns_checksum", "read_npz"]

FORMAT = "drillsim-sweep-store"
#: 2: chunk files carry a checksum; cells record an ``error`` text.
FORMAT_VERSION = 2
MANIFEST = "manifest.json"
LOCK = ".lock"
_TMP_PREFIX = ".tmp-"


class StoreError(ValueError):
    """A store directory that cannot be used as it is (the message says why)."""


class StoreMismatchError(StoreError):
    """The store at the given path was made by a sweep with other arguments."""


class StoreBusyError(StoreError):
    """Another sweep has the store open."""


def columns_checksum(key: str, start: int, stop: int, columns: dict) -> str:
    """SHA-256 (hex) of a chunk's identity and of every column's name, type, shape and bytes."""
    h = hashlib.sha256(f"{key}:{start}:{stop}".encode())
    for name in sorted(columns):
        values = np.ascontiguousarray(columns[name])
        h.update(f"|{name}|{values.dtype.str}|{values.shape}|".encode())
        h.update(values.tobytes())
    return h.hexdigest()


#: The most bytes the arrays of one chunk file may hold (a chunk of 64 cells holds ~20 kB).
MAX_CHUNK_BYTES = 64 << 20
#: The largest manifest read, 64 MiB (it holds the grid's axes).
MAX_MANIFEST_BYTES = 64 << 20


def read_npz(path: str | os.PathLike, names: Iterable[str] | None = None, *,
             max_bytes: int = MAX_CHUNK_BYTES) -> dict:
    """The arrays ``names`` (default: all) of an ``.npz`` file, or a :class:`ValueError`
    saying why it cannot be read.

    Only a regular file is read, only the members named, each one's declared shape and
    type checked against its size before its data is read, and at most ``max_bytes``
    of arrays (``drillsim._untrusted.NpzReader``).  Never unpickles (a file holding
    Python objects is refused as "not written by drillsim"); a member named but absent
    is left out of the result.
    """
    with NpzReader(path, max_bytes) as z:
        return {name: z.array(name) for name in (z.files if names is None else names)
                if name in z}


def arguments_key(arguments: dict) -> str:
    """SHA-256 (hex) of the canonical JSON of ``arguments``."""
    text = json.dumps(arguments, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file, fsync and :func:`os.replace`."""
    path = Path(path)
    tmp = path.with_name(f"{_TMP_PREFIX}{os.getpid()}-{path.name}")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    try:    # make the rename itself durable (best effort; not needed against kill -9)
        fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError:
        pass


def _differences(stored: dict, wanted: dict) -> list:
    out = []
    for key in sorted(set(stored) | set(wanted)):
        a, b = stored.get(key, "<missing>"), wanted.get(key, "<missing>")
        if a != b:
            sa, sb = json.dumps(a), json.dumps(b)
            if len(sa) > 120 or len(sb) > 120:
                out.append(f"{key} differs")
            else:
                out.append(f"{key}: {sa} in the store, {sb} now")
    return out


def _lock(path: Path):
    """Open ``path/.lock`` and take an exclusive, non-blocking lock on it; returns the file."""
    lock = path / LOCK
    if lock.exists() and not lock.is_file():     # a FIFO would block the open below
        raise StoreError(f"store: its lock file {str(lock)!r} is not a regular file; remove "
                         "it and run again")
    try:
        f = open(lock, "a+")
    except OSError as exc:     # a directory in its place (a race), a read-only folder
        raise StoreError(f"store: cannot open its lock file {str(path / LOCK)!r} "
                         f"({exc.strerror}); remove it if it is not a regular file") from None
    try:
        try:
            import fcntl

            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except ImportError:       # Windows
            import msvcrt

            f.seek(0)
            msvcrt.locking(f.fileno(), msvcrt.LK_NBLCK, 1)
    except OSError:
        f.seek(0)
        owner = f.read().strip() or "owner unknown"
        f.close()
        raise StoreBusyError(f"store: {str(path)!r} is in use by another sweep ({owner}); wait "
                             "for it to finish, or give another store path") from None
    f.seek(0)
    f.truncate()
    f.write(f"pid {os.getpid()} on {socket.gethostname()}, since "
            f"{time.strftime('%Y-%m-%d %H:%M:%S')}\n")
    f.flush()
    return f


def _read_manifest(path: Path, manifest: Path) -> dict:
    try:
        stored = loads_json(read_text(manifest, MAX_MANIFEST_BYTES))
    except ValueError as exc:
        raise StoreError(f"store: cannot read {str(manifest)!r}: {exc}") from None
    if not isinstance(stored, dict) or stored.get("format") != FORMAT:
        raise StoreMismatchError(f"store: {str(path)!r} is not a drillsim sweep store "
                                 f"({MANIFEST} is not a sweep manifest)")
    if stored.get("format_version") != FORMAT_VERSION:
        raise StoreMismatchError(
            f"store: {str(path)!r} has format version {stored.get('format_version')!r}, "
            f"this drillsim writes {FORMAT_VERSION}; give another store path, or delete this "
            "one to start again")
    return stored


class Store:
    """A sweep's store directory (see the module docstring).

    Use :meth:`open` (it creates the directory and its manifest, or checks that an
    existing manifest was made with the same arguments, and locks the store) and
    :meth:`close` (or a ``with`` block) to release it.
    """

    def __init__(self, path: Path, key: str, n_chunks: int, lock: TextIO | None = None) -> None:
        self.path = Path(path)
        self.key = key
        self.n_chunks = n_chunks
        self._lock = lock

    @classmethod
    def open(cls, path: str | os.PathLike, arguments: dict, n_chunks: int,
             info: dict | None = None) -> "Store":
        """Open (creating if needed) and lock the store of a sweep with ``arguments``.

        ``info`` is written into a new manifest beside the arguments (e.g. the
        physical scales of the base parameters), without being part of the key.
        """
        try:
            path = path_of("store", path)
        except ValueError as exc:
            raise StoreError(str(exc)) from None
        key = arguments_key(arguments)
        manifest = path / MANIFEST
        if path.exists() and not path.is_dir():
            raise StoreError(f"store: {str(path)!r} exists and is not a directory")
        if path.is_dir() and not manifest.exists() and any(
                p.name not in (MANIFEST, LOCK) and not p.name.startswith(_TMP_PREFIX)
                for p in path.iterdir()):
            raise StoreError(f"store: {str(path)!r} is a non-empty directory without a sweep "
                             "manifest; give an empty or new directory")
        if manifest.exists():     # refuse a mismatch before writing anything (no lock file)
            cls._check_key(path, _read_manifest(path, manifest), key, arguments)
        path.mkdir(parents=True, exist_ok=True)
        lock = _lock(path)
        try:
            if manifest.exists():     # again, under the lock
                cls._check_key(path, _read_manifest(path, manifest), key, arguments)
            else:
                body = {"format": FORMAT, "format_version": FORMAT_VERSION, "key": key,
                        "n_chunks": n_chunks, "arguments": arguments, "info": info or {}}
                atomic_write_bytes(manifest, json.dumps(body, indent=1, sort_keys=True).encode())
            for stale in path.glob(_TMP_PREFIX + "*"):     # left by a killed run
                try:
                    stale.unlink()
                except OSError:
                    pass
        except BaseException:
            lock.close()
            raise
        return cls(path, key, n_chunks, lock)

    @staticmethod
    def _check_key(path, stored, key, arguments):
        if stored.get("key") != key:
            diff = _differences(stored.get("arguments", {}), arguments)
            raise StoreMismatchError(
                f"store: {str(path)!r} was made by a sweep with other arguments ("
                + ("; ".join(diff) if diff else "different key")
                + "); refusing to mix results: give another store path, or delete this one "
                  "to start again")

    def close(self) -> None:
        """Release the store's lock (the files stay)."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def chunk_path(self, index: int) -> Path:
        return self.path / f"chunk-{index:06d}.npz"

    def write(self, chunk: Chunk, columns: dict) -> None:
        """Write the records of ``chunk`` (a :class:`~drillsim.sweeps.grid.Chunk`)."""
        buf = io.BytesIO()
        checksum = columns_checksum(self.key, chunk.start, chunk.stop, columns)
        np.savez(buf, _key=np.array(self.key), _start=np.int64(chunk.start),
                 _stop=np.int64(chunk.stop), _sha256=np.array(checksum), **columns)
        atomic_write_bytes(self.chunk_path(chunk.index), buf.getvalue())

    def load(self, chunks: Iterable[Chunk], fields: dict) -> dict:
        """The records of the finished chunks among ``chunks``: ``{chunk index: columns}``.

        ``fields`` maps each field to ``(dtype, fill, description)`` (:data:`drillsim.sweeps.cell.FIELDS`).
        A chunk file that cannot be read, or whose checksum, fields, types or length
        are wrong, is ignored with a warning (it will be recomputed); one that belongs
        to another sweep raises :class:`StoreMismatchError`; anything but a regular
        file in place of a chunk file raises :class:`StoreError`.
        """
        for chunk in chunks:     # first every path, so that nothing is computed in vain
            p = self.chunk_path(chunk.index)
            if p.exists() and not p.is_file():
                raise StoreError(f"store: {str(p)!r} is not a regular file (a directory?) in "
                                 "place of a chunk file; remove it and run again")
        out = {}
        for chunk in chunks:
            p = self.chunk_path(chunk.index)
            if not p.exists():
                continue
            try:
                columns = self._read_chunk(p, chunk, fields)
            except StoreMismatchError:
                raise
            except ValueError as exc:
                warnings.warn(f"store: ignoring chunk file {str(p)!r} ({exc}); it will be "
                              "recomputed", RuntimeWarning, stacklevel=3)
                continue
            out[chunk.index] = columns
        return out

    def _read_chunk(self, p, chunk, fields):
        with NpzReader(p, MAX_CHUNK_BYTES) as z:
            missing = [k for k in ("_key", "_start", "_stop", "_sha256", *fields) if k not in z]
            if missing:
                raise ValueError(f"missing {', '.join(missing)}")
            ident = {k: z.array(k, ()) for k in ("_key", "_start", "_stop", "_sha256")}
            if ident["_start"].dtype.kind not in "iu" or ident["_stop"].dtype.kind not in "iu":
                raise ValueError("its _start and _stop are not integers")
            if str(ident["_key"]) != self.key or (int(ident["_start"]), int(ident["_stop"])) \
                    != (chunk.start, chunk.stop):
                raise StoreMismatchError(f"store: chunk file {str(p)!r} does not belong to "
                                         "this sweep; refusing to mix results")
            for name, (dtype, _, _) in fields.items():     # every header before any data
                shape, found = z.header(name)
                if shape != (len(chunk),):
                    raise ValueError(f"{name} has shape {shape}, expected ({len(chunk)},)")
                if found.kind != np.dtype(dtype).kind or (
                        dtype != "U" and found != np.dtype(dtype)):
                    raise ValueError(f"{name} has type {found}, expected {dtype}")
            columns = {name: z.array(name) for name in fields}
        if columns_checksum(self.key, chunk.start, chunk.stop, columns) != str(ident["_sha256"]):
            raise ValueError("its checksum does not match its records (damaged)")
        return columns
