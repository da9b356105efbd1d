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

from pgagen.verify.model import AlgebraInfo, Kernel
from pgagen.verify.toolchain import Clock


@dataclass
class Run:
    """What every stage of one verify run shares: the folder, its manifest, the kernels."""

    folder: Path
    manifest: dict
    alg: AlgebraInfo
    kernels: list[Kernel]
    clock: Clock


@dataclass(frozen=True)
class Runner:
    """How ``pgagen verify`` checks one output variant: ``start(pool, run, kernels, tmp)``
    starts its builds in the pool and returns the wait for them (None: no build), and
    ``check(run, kernels, built, gl)`` gives the rows by kernel name.  ``start_rank`` and
    ``run_rank`` order the variants (longest build first; in-process runs first, while the
    compilers are busy); ``batch``: the variant has the ``<k>_batch`` loops; ``precision``:
    the variant's own scalar type ("float" or "double"; None: the manifest's)."""

    variant: str
    language: str
    check: Callable
    start: Callable | None = None
    start_rank: int = 0
    run_rank: int = 0
    batch: bool = False
    precision: str | None = None


#: output variant -> its runner
RUNNERS: dict[str, Runner] = {}


def register_runner(runner: Runner) -> Runner:
    """Add ``runner`` under its variant (replacing one of that variant); returns it."""
    RUNNERS[runner.variant] = runner
    return runner
