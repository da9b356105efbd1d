"""Core: a small on-disk cache for derived values that are expensive and never change (Gröbner
bases of normalization ideals, compiled kernels, formatted source; docs/design.md §15).

Entries live in ``$PGAGEN_CACHE_DIR`` (default ``$XDG_CACHE_HOME/pgagen``, else
``~/.cache/pgagen``), never in the repository, under one folder per pgagen version:
``<dir>/<version>/<namespace>/<sha256 of the key>.json``.  Setting ``PGAGEN_CACHE_DIR`` to the
empty string or ``off`` disables the disk cache.  Writes are atomic (a temporary file renamed
into place); an unreadable, corrupt or unwritable cache is ignored, so the cache can only
make things faster, never change a result.  The key is the full input of the computation
(e.g. the ideal's generators), so an entry is correct whatever wrote it.

Binary entries (:func:`load_bytes`, :func:`store_bytes`: ``<digest>.bin``) carry a header
with the SHA-256 of their payload, checked before the payload is used, so a truncated or
damaged entry reads as missing; they are kept only in a folder that the user owns and no one
else may write (:func:`private_dir`), since a payload may be a pickle of pgagen's own objects.
Values that depend on pgagen's code rather than on mathematics alone (a compiled kernel)
add :func:`source_digest` to their key, so an edited checkout never reads an older entry.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

from pgagen import __version__


def cache_dir() -> Path | None:
    """The version's cache folder, or None when the disk cache is off."""
    env = os.environ.get("PGAGEN_CACHE_DIR")
    if env is not None:
        if env.strip() in ("", "off", "0"):
            return None
        base = Path(env)
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        base = Path(xdg) / "pgagen" if xdg else Path.home() / ".cache" / "pgagen"
    return base / __version__


def key(namespace: str, *parts) -> str:
    """A stable hex digest of the namespace and the repr of the parts."""
    text = repr((namespace, __version__) + parts)
    return hashlib.sha256(text.encode()).hexdigest()


def _path(namespace: str, digest: str) -> Path | None:
    d = cache_dir()
    return None if d is None else d / namespace / f"{digest}.json"


def load(namespace: str, digest: str):
    """The stored JSON value, or None (missing, corrupt or cache off)."""
    path = _path(namespace, digest)
    if path is None:
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def store(namespace: str, digest: str, value) -> None:
    """Write a JSON value atomically; failures are ignored."""
    path = _path(namespace, digest)
    if path is not None:
        _write_atomic(path, json.dumps(value).encode())


def _write_atomic(path: Path, data: bytes) -> None:
    """``data`` into ``path`` by a temporary file renamed into place; failures are ignored."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass


@lru_cache(maxsize=None)
def source_digest() -> str:
    """SHA-256 of the Python version and every source file of the installed pgagen package
    (relative path and bytes, in sorted order): part of the key of values that pgagen's
    code, not mathematics alone, determines."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256(sys.version.encode())
    for p in sorted(root.rglob("*.py")):
        h.update(str(p.relative_to(root)).encode() + b"\0")
        h.update(p.read_bytes() + b"\0")
    return h.hexdigest()


#: the header of a binary entry: this tag, then the SHA-256 of the payload
MAGIC = b"pgagen-cache-1\n"


def private_dir(folder: Path) -> bool:
    """True when ``folder`` (or, while it does not exist, its nearest existing ancestor) is
    owned by this user and writable by no one else: the only place binary entries are read
    from or written to."""
    p = folder
    while not p.exists():
        if p.parent == p:
            return False
        p = p.parent
    try:
        st = p.stat()
    except OSError:
        return False
    uid = os.getuid() if hasattr(os, "getuid") else st.st_uid
    return st.st_uid == uid and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _bin_path(namespace: str, digest: str, folder: Path | None) -> Path | None:
    base = folder if folder is not None else cache_dir()
    if base is None:
        return None
    path = base / namespace / f"{digest}.bin"
    return path if private_dir(path.parent) else None


def load_bytes(namespace: str, digest: str, folder: Path | None = None) -> bytes | None:
    """The payload of a binary entry (in ``folder``, default the version's cache folder), or
    None: missing, cache off, a folder others may write, or a header that does not match
    the payload (truncated, damaged, written by something else)."""
    path = _bin_path(namespace, digest, folder)
    if path is None:
        return None
    try:
        data = path.read_bytes()
    except OSError:
        return None
    head, body = data[:len(MAGIC) + 32], data[len(MAGIC) + 32:]
    if head != MAGIC + hashlib.sha256(body).digest():
        return None
    return body


def store_bytes(namespace: str, digest: str, payload: bytes, folder: Path | None = None) -> None:
    """Write a binary entry atomically with its checksum header; failures are ignored."""
    path = _bin_path(namespace, digest, folder)
    if path is not None:
        _write_atomic(path, MAGIC + hashlib.sha256(payload).digest() + payload)
