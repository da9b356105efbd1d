"""Serve stage, the reply cache: content-addressed and bounded, in memory (LRU) and optionally on disk.

The key is the SHA-256 of the operation, the canonical request (every field, defaults
filled in, JSON with sorted keys) and the engine id (the pgagen version and a digest of the
package's sources and templates).  Generation is deterministic, so a key always names the
same reply, and several servers may share one cache folder: files are written atomically and
never change.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import threading
from collections import OrderedDict
from functools import lru_cache
from pathlib import Path

from pgagen import __version__
from pgagen.serve.jobs import Reply


@lru_cache(maxsize=1)
def engine_id() -> str:
    """The version plus a digest of every source and template file (so an edited checkout
    never serves a reply of its previous state)."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256(__version__.encode())
    for folder in (root, root.parent / "templates"):
        if not folder.is_dir():
            continue
        for p in sorted(folder.rglob("*")):
            if p.is_file() and p.suffix in (".py", ".j2") and "static" not in p.parts:
                h.update(str(p.relative_to(folder)).encode())
                h.update(p.read_bytes())
    return f"{__version__}+{h.hexdigest()[:12]}"


def cache_key(op: str, req: dict) -> str:
    """SHA-256 of the operation, the canonical request and the engine id."""
    text = json.dumps({"engine": engine_id(), "op": op, "request": req}, sort_keys=True,
                      separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()


def _size(r: Reply) -> int:
    return len(r.body) + 256


class Cache:
    """get/put of Replies; ``max_bytes`` bounds the memory part, ``disk_max_bytes`` the
    folder (oldest files go first)."""

    def __init__(self, max_bytes: int = 64 << 20, disk_dir: str | os.PathLike | None = None,
                 disk_max_bytes: int = 512 << 20):
        self.max_bytes, self.disk_max_bytes = max_bytes, disk_max_bytes
        self._mem: OrderedDict[str, Reply] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self.hits = self.misses = 0
        self.disk = Path(disk_dir) if disk_dir else None
        self._disk_bytes = 0
        if self.disk is not None:
            self.disk.mkdir(parents=True, exist_ok=True)
            self._disk_bytes = sum(p.stat().st_size for p in self.disk.glob("*.reply"))

    def get(self, key: str) -> Reply | None:
        """The reply under key (memory first, then disk), or None."""
        with self._lock:
            r = self._mem.get(key)
            if r is not None:
                self._mem.move_to_end(key)
                self.hits += 1
                return r
        r = self._disk_get(key)
        with self._lock:
            if r is None:
                self.misses += 1
                return None
            self.hits += 1
        self._mem_put(key, r)
        return r

    def put(self, key: str, reply: Reply) -> None:
        """Keep a reply (memory and, with a folder, disk)."""
        self._mem_put(key, reply)
        self._disk_put(key, reply)

    def _mem_put(self, key: str, reply: Reply) -> None:
        n = _size(reply)
        if n > self.max_bytes:
            return
        with self._lock:
            old = self._mem.pop(key, None)
            if old is not None:
                self._bytes -= _size(old)
            self._mem[key] = reply
            self._bytes += n
            while self._bytes > self.max_bytes:
                _, gone = self._mem.popitem(last=False)
                self._bytes -= _size(gone)

    # -- disk: <key>.reply = one JSON line (status, type, headers) + the body ---------------

    def _disk_get(self, key: str) -> Reply | None:
        if self.disk is None:
            return None
        try:
            data = (self.disk / f"{key}.reply").read_bytes()
            head, _, body = data.partition(b"\n")
            meta = json.loads(head)
            return Reply(meta["status"], meta["type"], body, meta["headers"])
        except (OSError, ValueError, KeyError):
            return None

    def _disk_put(self, key: str, reply: Reply) -> None:
        if self.disk is None:
            return
        path = self.disk / f"{key}.reply"
        head = json.dumps({"status": reply.status, "type": reply.content_type,
                           "headers": reply.headers}).encode()
        data = head + b"\n" + reply.body
        if len(data) > self.disk_max_bytes or path.exists():
            return
        try:
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=self.disk)
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        except OSError:
            return
        with self._lock:
            self._disk_bytes += len(data)
            over = self._disk_bytes > self.disk_max_bytes
        if over:
            self._disk_trim()

    def _disk_trim(self) -> None:
        files = []
        for p in self.disk.glob("*.reply"):
            try:
                st = p.stat()
            except OSError:
                continue
            files.append((st.st_mtime, st.st_size, p))
        files.sort()
        total = sum(f[1] for f in files)
        for _, size, p in files:
            if total <= self.disk_max_bytes * 0.9:
                break
            try:
                p.unlink()
                total -= size
            except OSError:
                pass
        with self._lock:
            self._disk_bytes = total

    def status(self) -> dict:
        """Sizes and hit counts (for /v1/health)."""
        with self._lock:
            return {"entries": len(self._mem), "bytes": self._bytes, "max_bytes": self.max_bytes,
                    "hits": self.hits, "misses": self.misses,
                    "disk": str(self.disk) if self.disk else None,
                    "disk_bytes": self._disk_bytes if self.disk else 0}
