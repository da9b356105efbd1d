"""Core: a small on-disk cache for derived values that are expensive and never change (Gröbner
bases of normalization ideals).

Entries live in ``$PGAGEN_CACHE_DIR`` (default ``$XDG_CACHE_HOME/pgagen``, else
``~/.cache/pgagen``), never in the repository, under one folder per pgagen version:
``<dir>/<version>/<namespace>/<sha256 of the key>.json``.  Setting ``PGAGEN_CACHE_DIR`` to the
empty string or ``off`` disables the disk cache.  Writes are atomic (a temporary file renamed
into place); an unreadable, corrupt or unwritable cache is ignored, so the cache can only
make things faster, never change a result.  The key is the full input of the computation
(e.g. the ideal's generators), so an entry is correct whatever wrote it.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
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
    if path is None:
        return
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(value, f)
        os.replace(tmp, path)
    except OSError:
        try:
            os.unlink(tmp)
        except (OSError, UnboundLocalError):
            pass
