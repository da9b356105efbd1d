"""The README's quick start (issue 13 item 7): its C, Rust, GLSL and Python blocks, taken
from README.md as they stand, compile and run against generated/pga3d (gcc, cargo against the
crate, glslangValidator + a moderngl compute run, python), and print what the reference
evaluator (pgagen.reference) gives for the same motor and point."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference.evaluator import evaluate_named

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "generated" / "pga3d"
README = (ROOT / "README.md").read_text()

#: the scenario the README describes: rotate 90 degrees about the z axis (the line e12), then
#: translate by (1, 2, 3); the point (1, 0, 0) moved once by M and once by M M
MOTOR = "(1 - (tx*e01 + ty*e02 + tz*e03)/2) * (cos(phi/2) - sin(phi/2)*L)"
INPUTS = {"tx": {"1": 1.0}, "ty": {"1": 2.0}, "tz": {"1": 3.0}, "phi": {"1": math.pi / 2},
          "L": {"e12": 1.0}, "P": {"e123": 1.0, "e032": 1.0}}


def _blocks() -> dict[str, list[str]]:
    """Fenced code blocks of the README's quick start section, by language tag."""
    section = re.search(r"^## Quick start.*?(?=^## )", README, re.S | re.M)
    assert section, "README.md has no '## Quick start' section"
    out: dict[str, list[str]] = {}
    for lang, body in re.findall(r"^```(\w+)\n(.*?)^```$", section.group(0), re.S | re.M):
        out.setdefault(lang, []).append(body)
    return out


BLOCKS = _blocks()


def _want() -> dict[str, list[float]]:
    """The reference: Euclidean coordinates of M >> P and (M M) >> P."""
    out = {}
    for label, expr in (("moved", f"({MOTOR}) >> P"), ("twice", f"({MOTOR}) * ({MOTOR}) >> P")):
        v = evaluate_named(expr, 3, INPUTS, ["e123", "e032", "e013", "e021"])
        w, x, y, z = (float(np.asarray(c).reshape(-1)[0]) for c in v)
        out[label] = [x / w, y / w, z / w]
    return out


WANT = _want()


def _check(printed: dict[str, list[float]], tol: float) -> None:
    assert set(printed) == set(WANT), printed
    for label, want in WANT.items():
        assert len(printed[label]) == 3
        for got, w in zip(printed[label], want):
            assert math.isclose(got, w, abs_tol=tol), (label, printed[label], want)


def _parse(out: str) -> dict[str, list[float]]:
    return {m[1]: [float(x) for x in m[2].split()]
            for m in re.finditer(r"^(moved|twice) (.*)$", out, re.M)}


def _run(cmd, **kw) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}:\n{r.stdout[-3000:]}{r.stderr[-3000:]}"
    return r.stdout


def test_the_section_has_one_program_per_language():
    assert {k: len(v) for k, v in BLOCKS.items()} == \
        {"c": 1, "toml": 1, "rust": 1, "glsl": 1, "python": 1}
    for lang, (body,) in ((k, v) for k, v in BLOCKS.items() if k != "toml"):
        assert len(body.splitlines()) <= 22, f"the {lang} example is not short"
    # the scenario is the reference's: the point really moves (not an identity)
    assert WANT["moved"] != [1.0, 0.0, 0.0] and WANT["twice"] != WANT["moved"]


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_example(tmp_path):
    (tmp_path / "main.c").write_text(BLOCKS["c"][0])
    exe = tmp_path / "main"
    _run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-I", str(LIB),
          str(tmp_path / "main.c"), "-o", str(exe), "-lm"])
    _check(_parse(_run([str(exe)])), 1e-6)


@pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo not installed")
def test_rust_example_with_the_crate_as_a_dependency(tmp_path):
    crate = tmp_path / "pga3d"
    shutil.copytree(LIB, crate)
    app = tmp_path / "app"
    (app / "src").mkdir(parents=True)
    deps = BLOCKS["toml"][0].replace('path = "generated/pga3d"', f'path = "{crate}"')
    assert str(crate) in deps
    (app / "Cargo.toml").write_text('[package]\nname = "app"\nversion = "0.1.0"\n'
                                    f'edition = "2021"\n\n{deps}')
    (app / "src" / "main.rs").write_text(BLOCKS["rust"][0])
    env = dict(os.environ, CARGO_TARGET_DIR=str(tmp_path / "target"))
    out = _run(["cargo", "run", "--offline", "--quiet"], cwd=app, env=env)
    _check(_parse(out), 1e-6)


def _glsl_source() -> str:
    return "#version 430\n" + (LIB / "pga3d.glsl").read_text() + "\n" + BLOCKS["glsl"][0]


@pytest.mark.skipif(shutil.which("glslangValidator") is None,
                    reason="glslangValidator not installed")
def test_glsl_example_validates(tmp_path):
    src = tmp_path / "quickstart.comp"
    src.write_text(_glsl_source())
    _run(["glslangValidator", str(src)])


def test_glsl_example_runs_on_egl():
    moderngl = pytest.importorskip("moderngl")
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl", require=430)
    except Exception as err:  # noqa: BLE001 - no EGL/GL 4.3 driver here
        pytest.skip(f"no OpenGL 4.3 context over EGL: {err}")
    try:
        shader = ctx.compute_shader(_glsl_source())
        buf = ctx.buffer(reserve=6 * 4)
        buf.bind_to_storage_buffer(0)
        shader.run(1, 1, 1)
        vals = np.frombuffer(buf.read(), dtype=np.float32).astype(float)
    finally:
        ctx.release()
    _check({"moved": list(vals[:3]), "twice": list(vals[3:])}, 1e-5)


def test_python_example(tmp_path):
    (tmp_path / "main.py").write_text(BLOCKS["python"][0])
    env = dict(os.environ, PYTHONPATH=str(LIB))
    _check(_parse(_run([sys.executable, str(tmp_path / "main.py")], env=env, cwd=tmp_path)),
           1e-6)
