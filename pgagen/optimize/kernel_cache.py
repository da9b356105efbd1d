"""Optimize stage: the disk cache of compiled kernels (docs/design.md §15).

A kernel's compilation is a function of its request alone: the name, the canonical
expression and the text as typed (error columns refer to it), the dimension, the inputs'
kinds, the assumptions, the profile, and pgagen's code
(:func:`pgagen.core.cache.source_digest`, with the Python version).  The key hashes all of
them, so an entry is either exactly what :func:`pgagen.optimize.kernel.compile_kernel`
would return now or is never looked up.  The budgets are not part of it: a budget only
decides whether a compilation finishes, never what it gives.  An entry is the pickled
result — the :class:`~pgagen.optimize.kernel.Kernel`, or the one-line error of a kernel
that cannot be built — in the cache folder of :mod:`pgagen.core.cache` under ``kernels/``,
with its checksum header (a kernel's batch split likewise under ``batches/``); an entry
that is missing, damaged or holds anything else is ignored and the kernel compiled again.
Budget errors (time, size) are never stored: they depend on the machine, not on the
request.
"""

from __future__ import annotations

import hashlib
import io
import pickle
from dataclasses import dataclass, replace
from pathlib import Path

from pgagen.core import cache
from pgagen.frontend.spec import KernelSpec
from pgagen.optimize.batch import BatchKernel, compile_batch
from pgagen.optimize.kernel import Kernel

NAMESPACE = "kernels"
#: the batch splits of compiled kernels (:func:`pgagen.optimize.batch.compile_batch`)
BATCHES = "batches"

#: a compile result as build.py passes it on: (kernel, None) or (None, one-line error)
Result = tuple


@dataclass
class KernelCache:
    """Compiled kernels on disk in ``folder`` (None: the version's cache folder of
    :func:`pgagen.core.cache.cache_dir`), with counts of this process's lookups."""

    folder: Path | None = None
    hits: int = 0
    misses: int = 0

    @classmethod
    def default(cls) -> "KernelCache | None":
        """The cache in pgagen's cache folder, or None when the disk cache is off."""
        return cls() if cache.cache_dir() is not None else None

    def load(self, spec: KernelSpec) -> Result | None:
        """The stored result of compiling ``spec``, or None (then counted as a miss)."""
        digest = request_key(spec)
        payload = cache.load_bytes(NAMESPACE, digest, self.folder)
        result = _decode(payload, digest, spec) if payload is not None else None
        if result is None:
            self.misses += 1
        else:
            self.hits += 1
        return result

    def store(self, spec: KernelSpec, result: Result) -> None:
        """Keep a compile result (a kernel or its one-line error; budget errors are not
        kept)."""
        kernel, err = result
        if kernel is None and (err is None or err.startswith("\0")):
            return
        digest = request_key(spec)
        cache.store_bytes(NAMESPACE, digest, _pickled((digest, kernel, err), kernel),
                          self.folder)

    def batch(self, kernel: Kernel, element: list[str] | None) -> BatchKernel:
        """The batch split of a compiled kernel (per-element inputs ``element``), read
        back where an earlier build stored it, else compiled and stored (without its
        kernel, which the caller holds)."""
        digest = hashlib.sha256(repr((BATCHES, request_key(kernel.spec),
                                      element and tuple(element))).encode()).hexdigest()
        payload = cache.load_bytes(BATCHES, digest, self.folder)
        try:
            key, split = pickle.loads(payload) if payload is not None else (None, None)
        except Exception:        # a damaged payload can raise anything while unpickling
            key, split = None, None
        if key == digest and isinstance(split, BatchKernel):
            return replace(split, kernel=kernel)
        split = compile_batch(kernel.spec, element, kernel=kernel)
        data = pickle.dumps((digest, replace(split, kernel=None)),
                            protocol=pickle.HIGHEST_PROTOCOL)
        cache.store_bytes(BATCHES, digest, data, self.folder)
        return split


def request_key(spec: KernelSpec) -> str:
    """The hex key of everything that determines a kernel's compilation."""
    fields = (spec.name, spec.expr, spec.source, spec.dim, tuple(map(tuple, spec.inputs)),
              tuple(map(tuple, spec.assumptions)), spec.profile, cache.source_digest())
    return hashlib.sha256(repr((NAMESPACE,) + fields).encode()).hexdigest()


#: what a stored kernel's derivation memos (the derivation's own working memory, which
#: nothing reads once the kernel is compiled) are written as; they read back empty
MEMO = "memo"


class _KernelPickler(pickle.Pickler):
    """Pickles a compile result with the memos of its contexts left out."""

    def __init__(self, file, memos: set[int]):
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.memos = memos

    def persistent_id(self, obj):
        """The memos by name, everything else by value."""
        return MEMO if type(obj) is dict and id(obj) in self.memos else None


class _KernelUnpickler(pickle.Unpickler):
    """Reads what :class:`_KernelPickler` wrote, each memo as a new empty one."""

    def persistent_load(self, pid):
        """A fresh memo; any other persistent id is a damaged entry."""
        if pid != MEMO:
            raise pickle.UnpicklingError("not a kernel cache entry")
        return {}


def _pickled(value, kernel: Kernel | None) -> bytes:
    memos = set()
    if kernel is not None:
        memos = {id(kernel.derivation.ctx.memo), id(kernel.program.ctx.memo)}
    out = io.BytesIO()
    _KernelPickler(out, memos).dump(value)
    return out.getvalue()


def _decode(payload: bytes, digest: str, spec: KernelSpec) -> Result | None:
    """A stored (key, kernel, error) back as a compile result, or None where it is not one
    for this request."""
    try:
        key, kernel, err = _KernelUnpickler(io.BytesIO(payload)).load()
    except Exception:            # a damaged payload can raise anything while unpickling
        return None
    if key != digest:
        return None
    if isinstance(kernel, Kernel) and err is None and kernel.spec.name == spec.name:
        return kernel, None
    if kernel is None and isinstance(err, str) and err and not err.startswith("\0"):
        return None, err
    return None
