"""What several test modules share: the checkout's folders, the toolchain probes, one
`pgagen gen` of a single kernel, a sampler of normalized motors and the executed-count rule.

The tests live in one folder per pipeline stage (tests/<stage>/); this module and
``conftest.py`` sit above them, and pytest puts this folder on ``sys.path``.
"""

from __future__ import annotations

import re

import shutil
from pathlib import Path

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.core.kinds import kind_blades
from pgagen.core.profiles import algebra
from pgagen.reference import evaluator as reference

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
#: the guided tour's Figure 1 and Table 4, transcribed as JSON (tests/data/README.md)
PAPER_DATA = TESTS / "data"
FIXTURES = TESTS / "fixtures"
GENERATED = ROOT / "generated"


def _have_moderngl_egl() -> bool:
    try:
        import moderngl

        ctx = moderngl.create_context(standalone=True, backend="egl", require=430)
        ctx.release()
        return True
    except Exception:  # noqa: BLE001
        return False


def _have_wgpu_cpu() -> bool:
    from pgagen.verify.run_wgsl import devices

    return devices()[1] is None


#: which languages' toolchains this machine has (a missing one skips its rows)
HAVE = {
    "c": shutil.which("gcc") is not None,
    "rust": shutil.which("rustc") is not None,
    "glsl": shutil.which("glslangValidator") is not None and _have_moderngl_egl(),
    "python": True,
    "wgsl": _have_wgpu_cpu(),
}


def need(lang: str):
    """A skip mark for tests that need ``lang``'s toolchain."""
    return pytest.mark.skipif(not HAVE[lang], reason=f"toolchain for {lang} not installed")


def gen_kernel(tmp_path: Path, expr: str, ins, assume=(), scalar: str = "double",
               batch: bool = False, lang: str = "c") -> Path:
    """`pgagen gen` of one 3D kernel named k into tmp_path/lib; the folder."""
    out = tmp_path / "lib"
    args = ["gen", expr, "--dim", "3", "--lang", lang, "--scalar", scalar, "--out", str(out),
            "--name", "k"] + (["--batch"] if batch else [])
    for x in ins:
        args += ["--in", x]
    for x in assume:
        args += ["--assume", x]
    assert main(args) == 0
    return out


def normalized_motor(d: int, rng, n: int = 3, scale: float = 0.7) -> dict:
    """M = exp(B) for a random bivector B: satisfies M M̃ = 1 exactly (Study included)."""
    ra = reference.algebra(d)
    M = ra.exp(scale * ra.random(rng, (n,), grades=[2]))
    names = [b.name for b in kind_blades(algebra(d), "even")]
    rows = ra.to_named(M, names)
    return {nm: rows[i] for i, nm in enumerate(names)}


def vm_mb() -> int:
    """This process's address space now in MiB: a forked sandbox child starts with it, so a
    test's memory limit is set above it (late in a long run the test process is large)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmSize:"):
            return int(line.split()[1]) >> 10
    raise AssertionError("no VmSize")


#: samples per kernel of the executed-count harnesses (C and Rust)
COUNT_SAMPLES = 12


def expected_ops(run: dict, taken: list[int]) -> dict | None:
    """The reported ops of the path a run took (general path: none taken), or None when
    the run took several special paths at once."""
    if not taken:
        return run["ops"]
    if len(taken) == 1 and taken[0] < len(run["paths"]):
        return run["paths"][taken[0]]["ops"]
    return None


def kernel_samples(k, rng, n: int = 5) -> dict:
    """Random inputs of a compiled kernel k on its inputs' fields: a normalized motor as exp
    of a random bivector, a unit point with weight 1, anything else normal."""
    vals = {}
    for name, inp in k.ctx.inputs.items():
        if "normalized" in inp.assumptions:
            m = normalized_motor(k.spec.dim, rng, n)
            vals[name] = {b: m[b] for b in inp.fields}
            continue
        vals[name] = {b: rng.normal(size=n) if b in inp.blades else np.ones(n)
                      for b in inp.fields}
    return vals


#: the message of a generated debug check: "kernel: P:unit (weight 1)"
CHECK_MESSAGE = re.compile(r'"\w+: \w+:(?:unit|normalized)[^"]*"')


def body_start(text: str, function: str) -> int:
    """Where the program of ``function`` starts in generated source ``text``: after its name
    and after the debug checks of its assumptions (within its first lines)."""
    start = text.index(f"{function}(")
    head = text[start:start + 1500].split("\n")[:12]
    at = start
    for m in CHECK_MESSAGE.finditer("\n".join(head)):
        at = start + m.end()
    return at
