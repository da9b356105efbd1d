"""Verify stage: the runner registry — one :class:`Runner` per output variant of a language
(the keys of the manifest's ``files``: ``c``, ``rust``, ``glsl``, ``glsl_double``,
``glsl_es``, ``python``), each registered by its language's runner module (``run_c``,
``run_rust``, ``run_glsl``, ``run_python``) against the language's name in
:data:`pgagen.core.targets.LANGUAGES` (docs/design.md §7).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from pgagen.verify.model import AlgebraInfo, CheckedKernel
from pgagen.verify.toolchain import Clock


@dataclass
class Run:
    """What every stage of one verify run shares: the folder, its manifest, the kernels."""

    folder: Path
    manifest: dict
    alg: AlgebraInfo
    kernels: list[CheckedKernel]
    clock: Clock


@dataclass(frozen=True)
class Runner:
    """How ``pgagen verify`` checks one output variant: ``start(pool, run, kernels, tmp)``
    starts its builds in the pool and returns the wait for them (None: no build), and
    ``check(run, kernels, built, gl)`` gives the rows by kernel name.  ``start_rank`` and
    ``run_rank`` order the variants (longest build first; in-process runs first, while the
    compilers are busy); ``batch``: the variant has the ``<k>_batch`` loops; ``batch_keys``:
    the manifest's batch symbols its language's batch check needs; ``precision``: the
    variant's own scalar type ("float" or "double"; None: the manifest's); ``final``: a
    check after every variant ran (:class:`FinalCheck`, one per language);
    ``double_ok_only``: the variant's library holds only the kernels with ``double_ok``."""

    variant: str
    language: str
    check: Callable
    start: Callable | None = None
    start_rank: int = 0
    run_rank: int = 0
    batch: bool = False
    precision: str | None = None
    batch_keys: tuple[str, ...] = ()
    final: FinalCheck | None = None
    double_ok_only: bool = False


@dataclass(frozen=True)
class FinalCheck:
    """A check run once after every variant (it may read their builds, ``builts``):
    ``applies(kernels)`` says whether the manifest has what it checks, ``check(run,
    kernels, gl, builts)`` gives its rows, named ``name`` in the report, sampled in
    ``precision``."""

    name: str
    applies: Callable
    check: Callable
    precision: str = "float"


#: output variant -> its runner
RUNNERS: dict[str, Runner] = {}


def register_runner(runner: Runner) -> Runner:
    """Add ``runner`` under its variant (replacing one of that variant); returns it."""
    RUNNERS[runner.variant] = runner
    return runner
