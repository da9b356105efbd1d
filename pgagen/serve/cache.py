"""Serve stage, the reply cache: content-addressed and bounded, in memory (LRU), optionally on
disk and in a Redis server shared by several replicas (docs/design.md §9, docs/service.md
"The cache").

The key is the SHA-256 of the operation, the canonical request (every field, defaults
filled in, JSON with sorted keys), the engine id (the pgagen version, a digest of the
package's sources and of every template file, the Python and numpy versions) and, for a
request that verifies, the toolchain id (the compilers' versions).  Only replies that depend
on nothing but the request are kept (:func:`cacheable`), so a key always names the same
reply, and several servers may share one cache folder (files are written atomically and
never change) or one Redis.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import subprocess
import tempfile
import threading
import time
import urllib.parse
from collections import OrderedDict
from functools import lru_cache
from pathlib import Path

from pgagen import __version__
from pgagen.serve.jobs import Reply

#: the compilers whose versions a verified reply depends on
TOOLCHAIN = (("gcc", "--version"), ("rustc", "--version"), ("glslangValidator", "--version"))
#: Redis keys of replies start with this
REDIS_PREFIX = "pgagen:reply:"
#: after a Redis error, the cache does without it this long (seconds)
REDIS_BACKOFF = 5.0


def source_digest(package: Path, templates: list[Path]) -> str:
    """SHA-256 over the package's .py/.j2 files (not its static assets) and every file of
    the template folders, names and bytes."""
    h = hashlib.sha256()
    folders = [(package, lambda p: p.suffix in (".py", ".j2") and "static" not in p.parts)]
    folders += [(t, lambda p: "__pycache__" not in p.parts) for t in templates if t.is_dir()]
    for folder, keep in folders:
        for p in sorted(folder.rglob("*")):
            if p.is_file() and keep(p):
                h.update(str(p.relative_to(folder)).encode() + b"\0")
                h.update(p.read_bytes())
    return h.hexdigest()


@lru_cache(maxsize=1)
def engine_id() -> str:
    """The version, the Python and numpy versions, and the digest of every source and
    template file (so an edited checkout or another interpreter never serves a reply of
    another state)."""
    import numpy

    root = Path(__file__).resolve().parent.parent
    digest = source_digest(root, [root / "templates", root.parent / "templates"])
    h = hashlib.sha256(f"{platform.python_version()} {numpy.__version__} {digest}".encode())
    return f"{__version__}+{h.hexdigest()[:12]}"


@lru_cache(maxsize=1)
def toolchain_id() -> str:
    """The first line of ``--version`` of each compiler verify uses ("-" where missing)."""
    lines = []
    for tool, flag in TOOLCHAIN:
        path = shutil.which(tool)
        try:
            out = subprocess.run([path, flag], capture_output=True, text=True, timeout=30,
                                 check=False).stdout if path else ""
        except (OSError, subprocess.SubprocessError):
            out = ""
        lines.append(f"{tool}: {(out.strip().splitlines() or ['-'])[0]}")
    return "; ".join(lines)


def cache_key(op: str, req: dict) -> str:
    """SHA-256 of the operation, the canonical request, the engine id and (for a request
    that verifies) the toolchain id."""
    parts = {"engine": engine_id(), "op": op, "request": req}
    if isinstance(req, dict) and req.get("verify"):
        parts["toolchain"] = toolchain_id()
    text = json.dumps(parts, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()


def cacheable(reply: Reply) -> bool:
    """Whether a reply depends on the request alone: a result or a refusal of the request
    (200, 400), not a budget, a lost worker, a server error or a verify that failed."""
    return reply.status in (200, 400) and reply.cacheable


def encode_reply(reply: Reply) -> bytes:
    """One JSON line (status, type, headers), then the body."""
    head = json.dumps({"status": reply.status, "type": reply.content_type,
                       "headers": reply.headers}).encode()
    return head + b"\n" + reply.body


def decode_reply(data: bytes) -> Reply | None:
    """The reply :func:`encode_reply` made, or None if the bytes are not one."""
    try:
        head, _, body = data.partition(b"\n")
        meta = json.loads(head)
        return Reply(int(meta["status"]), str(meta["type"]), body, dict(meta["headers"]))
    except (ValueError, KeyError, TypeError):
        return None


def redacted(url: str) -> str:
    """A Redis URL without its user name and password (for /v1/health)."""
    u = urllib.parse.urlsplit(url)
    host = u.hostname or ""
    netloc = f"{host}:{u.port}" if u.port else host
    return urllib.parse.urlunsplit((u.scheme, netloc, u.path, "", ""))


class RedisStore:
    """Replies in a Redis server shared by replicas: ``SET NX`` (the first writer wins; a
    key always names the same reply), an optional expiry; any Redis error is a miss and
    the cache does without Redis for :data:`REDIS_BACKOFF` seconds."""

    def __init__(self, url: str, ttl_s: int | None = None):
        try:
            import redis
        except ImportError:
            raise RuntimeError("--redis needs the Redis client: pip install "
                               "'pgagen[redis]'") from None
        if ttl_s is not None and ttl_s <= 0:
            raise ValueError("--redis-ttl must be positive")
        self.url, self.ttl_s = redacted(url), ttl_s
        self.client = redis.Redis.from_url(url, socket_timeout=1.0,
                                           socket_connect_timeout=1.0)
        self._error_type = redis.RedisError
        self.errors = 0
        self._down_until = 0.0

    def _call(self, fn, *args, **kw):
        if time.monotonic() < self._down_until:
            return None
        try:
            return fn(*args, **kw)
        except (self._error_type, OSError):
            self.errors += 1
            self._down_until = time.monotonic() + REDIS_BACKOFF
            return None

    def get(self, key: str) -> bytes | None:
        """The stored bytes, or None (missing, or Redis unreachable)."""
        return self._call(self.client.get, REDIS_PREFIX + key)

    def put(self, key: str, data: bytes) -> None:
        """Store unless present."""
        self._call(self.client.set, REDIS_PREFIX + key, data, nx=True, ex=self.ttl_s)


def _size(r: Reply) -> int:
    return len(r.body) + 256


class Cache:
    """get/put of Replies; ``max_bytes`` bounds the memory part, ``disk_max_bytes`` the
    folder (oldest files go first); ``redis_url``: also a Redis shared with other replicas
    (its own ``maxmemory`` bounds it; ``redis_ttl_s`` expires entries)."""

    def __init__(self, max_bytes: int = 64 << 20, disk_dir: str | os.PathLike | None = None,
                 disk_max_bytes: int = 512 << 20, redis_url: str | None = None,
                 redis_ttl_s: int | None = None):
        self.max_bytes, self.disk_max_bytes = max_bytes, disk_max_bytes
        self.redis = RedisStore(redis_url, redis_ttl_s) if redis_url else None
        self.redis_hits = 0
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
        """The reply under key (memory first, then disk, then Redis), or None."""
        with self._lock:
            r = self._mem.get(key)
            if r is not None:
                self._mem.move_to_end(key)
                self.hits += 1
                return r
        r = self._disk_get(key)
        shared = r is None and self.redis is not None
        if shared:
            r = decode_reply(self.redis.get(key) or b"")
        with self._lock:
            if r is None:
                self.misses += 1
                return None
            self.hits += 1
            self.redis_hits += shared
        self._mem_put(key, r)
        return r

    def put(self, key: str, reply: Reply) -> None:
        """Keep a cacheable reply (memory and, where configured, disk and Redis)."""
        if not cacheable(reply):
            return
        self._mem_put(key, reply)
        self._disk_put(key, reply)
        if self.redis is not None:
            self.redis.put(key, encode_reply(reply))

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
            return decode_reply((self.disk / f"{key}.reply").read_bytes())
        except OSError:
            return None

    def _disk_put(self, key: str, reply: Reply) -> None:
        if self.disk is None:
            return
        path = self.disk / f"{key}.reply"
        data = encode_reply(reply)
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
                    "disk_bytes": self._disk_bytes if self.disk else 0,
                    "redis": self.redis.url if self.redis else None,
                    "redis_hits": self.redis_hits,
                    "redis_errors": self.redis.errors if self.redis else 0}
