"""Verify stage: running external tools (gcc, rustc, glslangValidator) in worker threads, timing
the phases, and narrowing a failing build down to the kernels that break it.
"""

from __future__ import annotations

import contextlib
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from pgagen.verify.model import CheckedKernel, VerifyRow, fail_row
from pgagen.verify.sandbox import run_command


#: worker threads for the toolchain commands (gcc, rustc, glslangValidator run at once)
TOOL_WORKERS = 4


#: the phases :func:`verify_dir` times (``timings``): seconds summed per phase; the tool
#: phases run in worker threads and overlap the others
PHASES = ("sampling", "reference", "gcc", "rustc", "glslangValidator", "GL context",
          "GL compile", "GL run", "python run", "c run", "rust run", "NVRTC", "ptxas", "g++",
          "cuda run")


#: per-command time limit for compilers (seconds)
TOOL_TIMEOUT = 300


def first_lines(text: str, n: int = 3) -> str:
    """The first ``n`` error lines of a tool's output, joined, at most ~600 characters."""
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    errs = [ln for ln in lines if "error" in ln.lower()] or lines
    out = " | ".join(errs[:n])
    return out if len(out) < 600 else out[:600] + "..."


class Clock:
    """Seconds spent per phase, summed over calls.  Phases that run in worker threads
    (the toolchains) overlap with each other and with the main thread."""

    def __init__(self):
        self.phases: dict[str, float] = {}
        self._lock = threading.Lock()

    def add(self, phase: str, seconds: float) -> None:
        """Add ``seconds`` to ``phase``."""
        with self._lock:
            self.phases[phase] = self.phases.get(phase, 0.0) + seconds

    @contextlib.contextmanager
    def __call__(self, phase: str):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.add(phase, time.perf_counter() - start)


def run_tool(cmd: list[str], cwd: str | None = None, stdin: str | None = None,
             clock: Clock | None = None):
    """Run a command under :data:`TOOL_TIMEOUT` and the sandbox policy's limits
    (:func:`pgagen.verify.sandbox.run_command`), its time added to the tool's phase."""
    start = time.perf_counter()
    try:
        return run_command(cmd, cwd=cwd, stdin=stdin, timeout=TOOL_TIMEOUT)
    finally:
        if clock is not None:
            clock.add(Path(cmd[0]).name, time.perf_counter() - start)


_NOT_BUILT = object()


def build_attributed(kernels: list[CheckedKernel], build: Callable[[list[CheckedKernel], bool], str | None],
                     first_error: Any = _NOT_BUILT):
    """Build all kernels; if that fails, find which kernels break it (syntax-only builds).
    ``first_error``: the result of ``build(kernels, False)`` where already known.

    Returns (good kernels, {kernel name: error}, error of the whole build or None)."""
    err = build(kernels, False) if first_error is _NOT_BUILT else first_error
    if err is None:
        return kernels, {}, None
    bad, good = {}, []
    for k in kernels:
        e = build([k], True)
        if e is None:
            good.append(k)
        else:
            bad[k.name] = e
    if good and build(good, False) is None:
        return good, bad, None
    return [], bad, err


@dataclass
class Built:
    """What a language's build stage leaves for its run: the failing kernels' rows, the
    kernels whose code built, and the artefact (shared library path, GLSL library text)."""

    rows: dict
    good: list
    artefact: Any = None
    notes: list = field(default_factory=list)


def done(built: Built) -> Callable[[], Built]:
    """A finish function for a build that is already decided."""
    return lambda: built


def usable_kernels(kernels: list[CheckedKernel], sym_key: str, label: str, lang: str, extra=None):
    """Kernels whose manifest symbol for ``sym_key`` is complete; rows for the others."""
    rows: dict[str, VerifyRow] = {}
    usable = []
    for k in kernels:
        sym = k.raw.get("symbols", {}).get(sym_key)
        if not sym or not all(x in sym for x in ("function", "input_types", "output_type")):
            rows[k.name] = fail_row(k, lang, f"no {label} symbol in the manifest")
        elif len(sym["input_types"]) != len(k.inputs):
            rows[k.name] = fail_row(k, lang, f"{label} input_types do not match the inputs")
        elif extra is not None and (msg := extra(k, sym)):
            rows[k.name] = fail_row(k, lang, msg)
        else:
            usable.append(k)
    return rows, usable


def attributed_rows(rows: dict, usable: list[CheckedKernel], lang: str, attributed, prefix: str = "",
                    default: str = "wrapper does not build") -> list[CheckedKernel]:
    """Fill failing rows from a :func:`build_attributed` result; returns the good kernels."""
    good, bad, whole = attributed
    good_names = {k.name for k in good}
    for k in usable:
        if k.name in bad:
            rows[k.name] = fail_row(k, lang, prefix + bad[k.name])
        elif k.name not in good_names:
            rows[k.name] = fail_row(k, lang, prefix + str(whole or default))
    return good
