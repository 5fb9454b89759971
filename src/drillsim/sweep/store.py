"""The on-disk store of a sweep: one manifest and one file per finished chunk.

Layout of a store directory::

    manifest.json          the key and the arguments that made the store
    chunk-000000.npz       the records of chunk 0 (its cells' fields), ...

Every file is written atomically: to a temporary file in the same directory,
flushed and fsync'ed, then moved over its final name with :func:`os.replace`,
so a sweep killed at any instant (even by ``SIGKILL``) leaves only whole files.
Only the driving process writes (workers return their records to it).

The *key* is the SHA-256 of the canonical JSON of every argument that can change
a result: the base parameters, the grid, ``revolutions``, ``transient``, the
step of every cell, the chunk size, the classification constants, the record
fields and the drillsim version.  A store whose key differs from the sweep's is
refused with :class:`StoreMismatchError`, naming what differs; it is never mixed.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import warnings
from pathlib import Path

import numpy as np

__all__ = ["StoreMismatchError", "Store", "arguments_key", "atomic_write_bytes"]

FORMAT = "drillsim-sweep-store"
FORMAT_VERSION = 1
MANIFEST = "manifest.json"
_TMP_PREFIX = ".tmp-"


class StoreMismatchError(ValueError):
    """The store at the given path was made by a sweep with other arguments."""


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


class Store:
    """A sweep's store directory (see the module docstring).

    Use :meth:`open`; it creates the directory and its manifest, or checks that
    an existing manifest was made with the same arguments.
    """

    def __init__(self, path: Path, key: str, n_chunks: int):
        self.path = Path(path)
        self.key = key
        self.n_chunks = n_chunks

    @classmethod
    def open(cls, path, arguments: dict, n_chunks: int) -> "Store":
        path = Path(os.fspath(path))
        key = arguments_key(arguments)
        manifest = path / MANIFEST
        if path.exists() and not path.is_dir():
            raise ValueError(f"store: {str(path)!r} exists and is not a directory")
        if manifest.exists():
            try:
                stored = json.loads(manifest.read_text())
            except (OSError, ValueError) as exc:
                raise StoreMismatchError(f"store: cannot read {str(manifest)!r}: {exc}") from None
            if stored.get("format") != FORMAT:
                raise StoreMismatchError(f"store: {str(path)!r} is not a drillsim sweep store")
            if stored.get("format_version") != FORMAT_VERSION:
                raise StoreMismatchError(
                    f"store: {str(path)!r} has format version {stored.get('format_version')!r}, "
                    f"this drillsim writes {FORMAT_VERSION}")
            if stored.get("key") != key:
                diff = _differences(stored.get("arguments", {}), arguments)
                raise StoreMismatchError(
                    f"store: {str(path)!r} was made by a sweep with other arguments ("
                    + ("; ".join(diff) if diff else "different key")
                    + "); refusing to mix results: give another store path, or delete this one "
                      "to start again")
        else:
            if path.is_dir() and any(p.name != MANIFEST and not p.name.startswith(_TMP_PREFIX)
                                     for p in path.iterdir()):
                raise ValueError(f"store: {str(path)!r} is a non-empty directory without a sweep "
                                 "manifest; give an empty or new directory")
            path.mkdir(parents=True, exist_ok=True)
            body = {"format": FORMAT, "format_version": FORMAT_VERSION, "key": key,
                    "n_chunks": n_chunks, "arguments": arguments}
            atomic_write_bytes(manifest, json.dumps(body, indent=1, sort_keys=True).encode())
        for stale in path.glob(_TMP_PREFIX + "*"):     # left by a killed run
            try:
                stale.unlink()
            except OSError:
                pass
        return cls(path, key, n_chunks)

    def chunk_path(self, index: int) -> Path:
        return self.path / f"chunk-{index:06d}.npz"

    def write(self, chunk, columns: dict) -> None:
        """Write the records of ``chunk`` (a :class:`~drillsim.sweep.grid.Chunk`)."""
        buf = io.BytesIO()
        np.savez(buf, _key=np.array(self.key), _start=np.int64(chunk.start),
                 _stop=np.int64(chunk.stop), **columns)
        atomic_write_bytes(self.chunk_path(chunk.index), buf.getvalue())

    def load(self, chunks, fields) -> dict:
        """The records of the finished chunks among ``chunks``: ``{chunk index: columns}``.

        A chunk file that cannot be read is ignored with a warning (it will be
        recomputed); one that belongs to another sweep raises :class:`StoreMismatchError`.
        """
        out = {}
        for chunk in chunks:
            p = self.chunk_path(chunk.index)
            if not p.exists():
                continue
            try:
                with np.load(p, allow_pickle=False) as z:
                    key, start, stop = str(z["_key"]), int(z["_start"]), int(z["_stop"])
                    columns = {name: z[name] for name in fields}
            except Exception as exc:  # noqa: BLE001 - unreadable file: recompute it
                warnings.warn(f"store: ignoring unreadable chunk file {str(p)!r} ({exc}); "
                              "it will be recomputed", RuntimeWarning, stacklevel=3)
                continue
            if key != self.key or (start, stop) != (chunk.start, chunk.stop):
                raise StoreMismatchError(f"store: chunk file {str(p)!r} does not belong to this "
                                         "sweep; refusing to mix results")
            if any(len(v) != len(chunk) for v in columns.values()):
                raise StoreMismatchError(f"store: chunk file {str(p)!r} has the wrong length")
            out[chunk.index] = columns
        return out
