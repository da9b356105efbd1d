"""Emit stage: Rust source in rustfmt's layout, one top-level item at a time, cached on disk
(docs/design.md §15).

rustfmt lays out each top-level item on its own (imports are reordered only within a run
of lines without a blank line), so the file is cut at every blank line that is followed by
a line at column 0, each piece is formatted apart, and the pieces are joined by one blank
line — the layout of the whole file at once.  A piece's layout is kept in the disk cache
(:mod:`pgagen.core.cache`, namespace ``rustfmt``) keyed by the rustfmt version, the edition
and the piece's text, so a library rebuilt after one changed kernel formats only that
kernel's items.  Pieces not in the cache are formatted in a few rustfmt processes in
parallel, each over a run of pieces whose output is cut again the same way; should a
process fail or its output not cut into its pieces, the whole file is formatted at once,
as without the cache.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import threading
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

from pgagen.core import cache

EDITION = "2021"
NAMESPACE = "rustfmt"
#: runs of uncached pieces per rustfmt process: about this many characters each
RUN_CHARS = 40_000


def formatted(text: str) -> str:
    """``text`` in rustfmt's layout when rustfmt is on PATH, unchanged otherwise (the
    source is valid either way)."""
    exe = shutil.which("rustfmt")
    if exe is None:
        return text
    version = _version(exe)
    pieces = items(text)
    if version is None or len(pieces) < 2:
        return _run(exe, text) or text
    keys = [_key(version, p) for p in pieces]
    out = [_load(k) for k in keys]
    todo = [i for i, o in enumerate(out) if o is None]
    runs = _runs(todo, pieces)
    for run, texts in zip(runs, _format_runs(exe, [[pieces[i] for i in r] for r in runs])):
        if texts is None:
            return _run(exe, text) or text
        for i, t in zip(run, texts):
            out[i] = t
            cache.store_bytes(NAMESPACE, keys[i], t.encode())
    return "\n".join(out)


def items(text: str) -> list[str]:
    """The top-level pieces of a Rust source: cut before each line at column 0 that follows
    a blank line; each piece without its trailing blank lines, ending in one newline."""
    pieces, cur, blank = [], [], False
    for line in text.split("\n"):
        if blank and line[:1] not in ("", " ", "\t") and any(s.strip() for s in cur):
            pieces.append(_piece(cur))
            cur = []
        cur.append(line)
        blank = not line.strip()
    if any(s.strip() for s in cur):
        pieces.append(_piece(cur))
    return pieces


def _piece(lines: list[str]) -> str:
    while lines and not lines[-1].strip():
        lines = lines[:-1]
    return "\n".join(lines) + "\n"


def _runs(todo: list[int], pieces: list[str]) -> list[list[int]]:
    """The uncached pieces in runs of about RUN_CHARS characters."""
    runs, cur, size = [], [], 0
    for i in todo:
        cur.append(i)
        size += len(pieces[i])
        if size >= RUN_CHARS:
            runs.append(cur)
            cur, size = [], 0
    return runs + [cur] if cur else runs


class _Processes:
    """The rustfmt processes of one formatting; :meth:`stop` kills them and starts no more
    (a spent time budget or Ctrl-C in the main thread ends the build at once)."""

    def __init__(self) -> None:
        self.lock, self.running, self.stopped = threading.Lock(), [], False

    def run(self, exe: str, text: str) -> str | None:
        """rustfmt's layout of ``text`` (None on a failure or after :meth:`stop`)."""
        with self.lock:
            if self.stopped:
                return None
            proc = subprocess.Popen([exe, "--edition", EDITION, "--emit", "stdout", "--quiet"],
                                    stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True)
            self.running.append(proc)
        out, _ = proc.communicate(text)
        return out if proc.returncode == 0 and out else None

    def stop(self) -> None:
        """Kill the running processes; later :meth:`run` calls do nothing."""
        with self.lock:
            self.stopped = True
            for proc in self.running:
                proc.kill()


def _format_runs(exe: str, runs: list[list[str]]) -> list[list[str] | None]:
    """Per run of pieces the layout of each piece, from one rustfmt process per run, a few
    in parallel (None for a run whose process failed or whose output does not cut into as
    many pieces)."""
    procs = _Processes()

    def one(pieces: list[str]) -> list[str] | None:
        out = procs.run(exe, "\n".join(pieces))
        texts = items(out) if out is not None else []
        return texts if len(texts) == len(pieces) else None

    pool = ThreadPoolExecutor(max(1, min(len(runs), os.cpu_count() or 1)))
    try:
        return list(pool.map(one, runs))
    except BaseException:
        procs.stop()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _run(exe: str, text: str) -> str | None:
    """rustfmt's layout of a whole source (None on a failure)."""
    return _Processes().run(exe, text)


@lru_cache(maxsize=None)
def _version(exe: str) -> str | None:
    """``rustfmt --version`` (part of every key), None where it cannot be read."""
    try:
        done = subprocess.run([exe, "--version"], capture_output=True, text=True, check=False)
    except OSError:
        return None
    return done.stdout.strip() if done.returncode == 0 and done.stdout.strip() else None


def _key(version: str, piece: str) -> str:
    return hashlib.sha256(repr((NAMESPACE, version, EDITION, piece)).encode()).hexdigest()


def _load(key: str) -> str | None:
    data = cache.load_bytes(NAMESPACE, key)
    if data is None:
        return None
    try:
        return data.decode()
    except UnicodeDecodeError:
        return None
