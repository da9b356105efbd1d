"""Reproducible builds (docs/design.md §15): the standard libraries rebuilt with numpy's SIMD
paths and OpenBLAS's CPU-specific kernels switched off, and another hash seed, come out
byte for byte as committed in generated/; the baked values of the Rust crate's reference
test are the kernel's program in high precision, which the float reference confirms."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.core.kinds import field_name, kind_blades

from pgagen.frontend.spec import KernelSpec
from pgagen.optimize import exact
from pgagen.optimize.kernel import compile_kernel
from pgagen.reference.evaluator import evaluate_named

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
LIBS = ("pga2d", "pga3d")

_DISPATCH = """
try:
    from numpy._core._multiarray_umath import __cpu_dispatch__ as d, __cpu_features__ as f
except ImportError:
    from numpy.core._multiarray_umath import __cpu_dispatch__ as d, __cpu_features__ as f
print(" ".join(t for t in d if f.get(t)))
"""


def _simd_targets() -> list[str]:
    """numpy's dispatch targets this CPU runs (X86_V3, and X86_V4 and the AVX-512 groups
    where the CPU has AVX-512): the ones to switch off."""
    done = subprocess.run([sys.executable, "-c", _DISPATCH], capture_output=True, text=True,
                          check=True)
    return done.stdout.split()


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_disabled_simd_paths_are_detected():
    targets = _simd_targets()
    if platform.machine().lower() in ("x86_64", "amd64"):
        flags = Path("/proc/cpuinfo").read_text() if Path("/proc/cpuinfo").exists() else ""
        if " avx2" in flags:
            assert "X86_V3" in targets or "AVX2" in targets, targets
        if " avx512f" in flags:
            assert "X86_V4" in targets or "AVX512F" in targets or "AVX512_SKX" in targets


@pytest.fixture(scope="module")
def rebuilt(tmp_path_factory) -> dict[str, Path]:
    """Both standard libraries built in one child process without numpy's SIMD targets,
    with OpenBLAS's generic kernels and another hash seed."""
    out = tmp_path_factory.mktemp("rebuilt")
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES=" ".join(_simd_targets()),
               OPENBLAS_CORETYPE="Prescott", PYTHONHASHSEED="4021",
               PGAGEN_CACHE_DIR="off")           # every kernel derived in this environment
    script = ("import sys\nfrom pgagen.cli import main\n"
              "sys.exit(max(main(['build', str(spec), '--out', str(out)]) "
              "for spec, out in zip(sys.argv[1::2], sys.argv[2::2])))\n")
    args = [a for lib in LIBS for a in (str(GENERATED / f"{lib}.toml"), str(out / lib))]
    done = subprocess.run([sys.executable, "-c", script, *args], env=env, capture_output=True,
                          text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    return {lib: out / lib for lib in LIBS}


@pytest.mark.parametrize("lib", LIBS)
def test_rebuild_without_simd_is_byte_identical(rebuilt, lib):
    want, got = _tree(GENERATED / lib), _tree(rebuilt[lib])
    assert sorted(got) == sorted(want)
    differ = [name for name in want if got[name] != want[name]]
    assert not differ, differ


def test_exact_program_on_integers_is_the_reference():
    """Motor ∘ motor and point ∨ line on small integers: the program in
    high precision gives exactly the reference evaluator's integers, field by field."""
    rng = np.random.default_rng(7)
    for expr, kinds, assume in (("A * B", ("motor", "motor"), ()),
                                ("A & B", ("point", "line"), ())):
        k = compile_kernel(KernelSpec("k", expr, 3, list(zip("AB", kinds)), list(assume)))
        fields = {n: [field_name(b.name) for b in kind_blades(k.ctx.alg, kind)]
                  for n, kind in zip("AB", kinds)}
        inputs = {n: {f: float(rng.integers(-4, 5)) for f in fs} for n, fs in fields.items()}
        got = exact.evaluate(k, inputs)
        named = {n: {_blade(f): v for f, v in fs.items()} for n, fs in inputs.items()}
        want = evaluate_named(expr, 3, named, [_blade(f) for f in got])
        assert {f: float(v) for f, v in got.items()} == dict(zip(got, map(float, want)))


def _blade(field: str) -> str:
    return "1" if field == "s" else field


def test_exact_program_is_deterministic_where_floats_lose_digits():
    """log(exp(B)) of a large bivector (a case the float reference evaluates to about 12
    digits): two evaluations agree to every digit, and the result keeps the direction of
    B's Euclidean part."""
    k = compile_kernel(KernelSpec("log_of_exp", "log(exp(B))", 3, [("B", "bivector")]))
    inputs = {"B": {"e23": 2277.3342982189965, "e31": -1990.221521133353,
                    "e12": -130.7675557006455, "e01": -997.0205722897643,
                    "e02": -565.7194888799239, "e03": 1902.3131389272285}}
    first, again = exact.evaluate(k, inputs), exact.evaluate(k, inputs)
    assert first == again and set(first) == {"e23", "e31", "e12", "e01", "e02", "e03"}
    assert float(first["e31"] / first["e23"]) == pytest.approx(-1990.221521133353
                                                               / 2277.3342982189965, rel=1e-9)
