"""The README's quick start: each program block (C, C++, Rust, GLSL with its host, Python;
WGSL in tests/docs/test_wgsl_quickstart.py) is compiled and run exactly as printed, against
generated/pga3d, and they agree with each other and with the reference evaluator."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference import evaluator as reference

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "generated" / "pga3d"


def _blocks() -> dict[str, str]:
    text = (ROOT / "README.md").read_text()
    found = re.findall(r"<!-- quickstart: ([\w-]+) -->\n```\w+\n(.*?)\n```", text, re.S)
    return dict(found)


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{cmd}:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    return r


def _expected() -> list[str]:
    """The moved point, log(exp(B)) and the point moved by M M, by the reference evaluator."""
    motor = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    point = ["e123", "e032", "e013", "e021"]
    B = {"e12": np.array(0.4), "e01": np.array(-0.5)}
    M = dict(zip(motor, reference.evaluate_named("exp(B)", 3, {"B": B}, motor)))
    P = {"e123": 1.0, "e032": 1.0, "e013": 2.0, "e021": 3.0}
    lines = []
    for expr, blades in (("M >> P", point), ("log(M)", ["e12", "e01"]), ("(M * M) >> P", point)):
        v = np.asarray(reference.evaluate_named(expr, 3, {"M": M, "P": P}, blades), float).ravel()
        v = v[1:] / v[0] if blades is point else v
        lines.append(" ".join(f"{x:.6f}" for x in v + 0.0))    # + 0.0: no "-0.000000"
    return lines


def test_readme_has_the_programs():
    blocks = _blocks()
    assert set(blocks) == {"c", "cpp", "rust", "glsl", "glsl-host", "python", "cuda", "wgsl"}
    for lang, code in blocks.items():
        assert len(code.splitlines()) <= 22, lang          # a short program


@pytest.mark.parametrize("lang, compiler, flags", [
    ("c", "gcc", ["-std=c99", "-lm"]), ("cpp", "g++", ["-std=c++17"])])
def test_quickstart_c_and_cpp(tmp_path, lang, compiler, flags):
    if shutil.which(compiler) is None:
        pytest.skip(f"{compiler} not installed")
    src = tmp_path / f"quickstart.{lang}"
    src.write_text(_blocks()[lang] + "\n")
    exe = tmp_path / "quickstart"
    _run([compiler, "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(LIB), str(src),
          "-o", str(exe), *flags])
    assert _run([str(exe)]).stdout.splitlines() == _expected()


@pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo not installed")
def test_quickstart_rust(tmp_path):
    lib = tmp_path / "generated" / "pga3d"
    shutil.copytree(LIB, lib)
    app = tmp_path / "app"
    (app / "src").mkdir(parents=True)
    (app / "Cargo.toml").write_text('[package]\nname = "app"\nversion = "0.1.0"\n'
                                    'edition = "2021"\n\n[dependencies]\n'
                                    f'pga3d = {{ path = "{lib}" }}\n')
    (app / "src" / "main.rs").write_text(_blocks()["rust"] + "\n")
    out = _run(["cargo", "run", "--offline", "--quiet"], cwd=app).stdout
    assert out.splitlines() == _expected()


def test_quickstart_python(tmp_path):
    src = tmp_path / "quickstart.py"
    src.write_text(_blocks()["python"] + "\n")
    out = _run([sys.executable, str(src)], cwd=tmp_path,
               env={"PYTHONPATH": str(LIB), "PYTHONDONTWRITEBYTECODE": "1"}).stdout
    assert out.splitlines() == _expected()


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="no glslangValidator")
def test_quickstart_glsl(tmp_path):
    """The shader, assembled as its first line says, validated, then run by the README's
    host snippet in its own process."""
    shader = "#version 430\n" + (LIB / "pga3d.glsl").read_text() + _blocks()["glsl"] + "\n"
    (tmp_path / "shader.comp").write_text(shader)
    _run(["glslangValidator", str(tmp_path / "shader.comp")])
    moderngl = pytest.importorskip("moderngl")
    try:
        moderngl.create_context(standalone=True, backend="egl", require=430).release()
    except Exception as err:  # noqa: BLE001
        pytest.skip(f"no OpenGL 4.3 context: {err}")
    (tmp_path / "host.py").write_text(_blocks()["glsl-host"] + "\n")
    out = _run([sys.executable, "host.py"], cwd=tmp_path).stdout.split()
    want = [float(v) for v in _expected()[0].split()]
    assert np.allclose([float(v) for v in out], want, atol=1e-4)
