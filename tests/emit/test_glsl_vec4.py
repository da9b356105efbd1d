"""GLSL vec4-block forms (emit/glsl_vec4.py): the C <k>_simd and the GLSL <k>_vec4
are one lane program printed twice, the block layout rule and its conversions,
glslangValidator on every library, and `pgagen verify` running every form against the
reference (and failing a broken one)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from pgagen.verify.driver import verify_dir

from helpers import HAVE, gen_kernel

ROOT = Path(__file__).resolve().parents[2]
needs_gl = pytest.mark.skipif(not HAVE["glsl"], reason="glslangValidator or GL not available")
VARIANTS = ("glsl", "glsl_double", "glsl_es")


def _rows(out):
    return {(r.kernel, r.lang): r for r in verify_dir(str(out), langs="glsl", out=None).rows}


def _function(text: str, name: str) -> str:
    start = text.index(f" {name}(")
    return text[start:text.index("\n}\n", start)]


def test_manifest_entry_and_layout_of_a_motor(tmp_path):
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], lang="glsl")
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    form = entry["forms"]["vec4"]
    assert form.pop("executes").endswith("22 vec4 mul (signs included), 10 vec4 add, "
                                         "6 swizzles or constructors")
    assert form == {
        "glsl": "pga3d_k_vec4", "glsl_double": "pga3d_k_vec4", "glsl_es": "pga3d_k_vec4",
        "to_vec4": ["pga3d_motor_to_vec4"] * 2, "from_vec4": "pga3d_motor_from_vec4"}
    assert "| `k` | `vec4` |" in (out / "KERNELS.md").read_text()
    for name, vt, mt in (("pga3d.glsl", "vec4", "mat2x4"), ("pga3d_es.glsl", "vec4", "mat2x4"),
                         ("pga3d_double.glsl", "dvec4", "dmat2x4")):
        text = (out / name).read_text()
        # the Euclidean block, then the e0 block in the order of the Euclidean duals
        assert f"return {mt}({vt}(x.s, x.e23, x.e31, x.e12), {vt}(x.e0123, x.e01, x.e02, " \
               "x.e03));" in _function(text, "pga3d_motor_to_vec4")
        assert "return pga3d_motor(m[0].x, m[0].y, m[0].z, m[0].w, m[1].y, m[1].z, m[1].w, " \
               "m[1].x);" in _function(text, "pga3d_motor_from_vec4")
        assert f"{mt} pga3d_k_vec4({mt} A, {mt} B)" in text
        assert "fma(" not in text


def test_line_blocks_and_the_linear_form(tmp_path):
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], batch=True,
               lang="c,glsl")
    text = (out / "pga3d.glsl").read_text()
    assert "return mat2x4(vec4(x.e23, x.e31, x.e12, 0.0), vec4(x.e01, x.e02, x.e03, 0.0));" \
        in _function(text, "pga3d_line_to_vec4")
    body = _function(text, "pga3d_k_vec4")
    assert "pga3d_k_coefs S = pga3d_k_setup(pga3d_motor_from_vec4(M));" in body
    # the Euclidean output block reads the Euclidean fields only, the e0 block all six
    v0 = re.search(r"vec4 _v0 = (.*);", body).group(1)
    v1 = re.search(r"vec4 _v1 = (.*);", body).group(1)
    assert re.findall(r"L\[(\d)\]", v0) == ["0"] * 3 and len(re.findall(r"L\[\d\]", v1)) == 6
    assert "return mat2x4(_v0, _v1);" in body


def _c_bindings(text: str) -> dict[str, tuple]:
    """C <k>_simd: name -> ("perm", ((source block, lane) per lane)) / ("scale", coefs); a
    load is named as the GLSL parameter block (A or A[0])."""
    loads: dict[str, list[str]] = {}
    for n, var in re.findall(r"const \w+ (_[ab]\d+) = \(pga3d_v4\)\{(\w+)\.", text):
        loads.setdefault(var, []).append(n)
    block = {n: var if len(ns) == 1 else f"{var}[{i}]"
             for var, ns in loads.items() for i, n in enumerate(ns)}
    got = {}
    for n, x, y, i in re.findall(
            r"const \w+ (_t\d+) = PGA3D_SHUFFLE\((\w+), (\w+), ([\d, ]+)\)", text):
        idx = [int(v) for v in i.split(", ")]
        got[n] = ("perm", tuple((block.get(x if v < 4 else y, x if v < 4 else y), v % 4)
                                for v in idx))
    for n, c in re.findall(r"const \w+ (_t\d+) = \(pga3d_v4\)\{([-\d, ]+)\} \*", text):
        got[n] = ("scale", tuple(int(v) for v in c.split(", ")))
    return got


def _glsl_bindings(text: str) -> dict[str, tuple]:
    """GLSL <k>_vec4: the same, from swizzles, vec4 constructors and coefficient vectors."""
    got = {}
    for n, x, sw in re.findall(r"vec4 (_t\d+) = (\w+(?:\[\d\])?)\.([xyzw]{4});", text):
        got[n] = ("perm", tuple((x, "xyzw".index(c)) for c in sw))
    for n, lanes in re.findall(r"vec4 (_t\d+) = vec4\(((?:\w+(?:\[\d\])?\.[xyzw](?:, )?){4})\);",
                               text):
        got[n] = ("perm", tuple((x, "xyzw".index(c)) for x, c in
                                re.findall(r"(\w+(?:\[\d\])?)\.([xyzw])", lanes)))
    for n, c in re.findall(r"vec4 (_t\d+) = vec4\(([-\d., ]+)\) \*", text):
        got[n] = ("scale", tuple(int(float(v)) for v in c.split(", ")))
    return got


@pytest.mark.parametrize("expr,ins,assume", [       # (C prints a motor * motor on 8 lanes)
    ("a * b", ["a:rotor", "b:translator"], []),
    ("M >> L", ["M:motor", "L:line"], ["M:normalized"])])
def test_one_lane_program_two_printers(tmp_path, expr, ins, assume):
    out = gen_kernel(tmp_path, expr, ins, assume, lang="c,glsl")
    c = _function((out / "pga3d_simd.h").read_text(), "pga3d_k_simd")
    g = _function((out / "pga3d.glsl").read_text(), "pga3d_k_vec4")
    cb, gb = _c_bindings(c), _glsl_bindings(g)
    # the same bindings: each C shuffle is the GLSL swizzle or constructor of the same
    # lanes, each C coefficient vector the GLSL one
    assert len(cb) >= 6 and cb == gb
    sums = re.findall(r"const \w+ (_r\d+) = ", c)
    assert sums and all(re.search(rf"vec4 {r} = ", g) for r in sums)


@needs_gl
@pytest.mark.parametrize("expr,ins,assume,batch", [
    ("A * B", ["A:motor", "B:motor"], [], False),
    ("a * b", ["a:rotor", "b:translator"], [], False),
    ("M >> L", ["M:motor", "L:line"], ["M:normalized"], False),
    ("M >> L", ["M:motor", "L:line"], ["M:normalized"], True),
    ("M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"], True)])
def test_vec4_forms_verify(tmp_path, expr, ins, assume, batch):
    out = gen_kernel(tmp_path, expr, ins, assume, batch=batch, lang="glsl")
    rows = _rows(out)
    for v in VARIANTS:
        assert rows["k", v].ok and rows["k_vec4", v].ok, rows["k_vec4", v]


@needs_gl
def test_verify_fails_on_a_broken_swizzle(tmp_path):
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], lang="glsl")
    path = out / "pga3d.glsl"
    text = path.read_text()
    start = text.index(" pga3d_k_vec4(")
    broken, n = re.subn(r"= A\[0\]\.yxwz;", "= A[0].yxzw;", text[start:], count=1)
    assert n == 1
    path.write_text(text[:start] + broken)
    rows = _rows(out)
    assert not rows["k_vec4", "glsl"].ok and "samples off" in rows["k_vec4", "glsl"].message
    assert rows["k", "glsl"].ok and rows["k_vec4", "glsl_es"].ok and \
        rows["k_vec4", "glsl_double"].ok


@needs_gl
def test_verify_fails_on_a_broken_conversion_and_a_bad_entry(tmp_path):
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], lang="glsl")
    path = out / "pga3d_es.glsl"
    text = path.read_text()
    path.write_text(text.replace("m[0].w, m[1].y, m[1].z, m[1].w, m[1].x);",
                                 "m[0].w, m[1].x, m[1].z, m[1].w, m[1].y);", 1))
    man_path = out / "manifest.json"
    man = json.loads(man_path.read_text())
    man["forms"][0]["forms"]["vec4"]["glsl_double"] = "pga3d_k_vec4(A, B); }"
    man_path.write_text(json.dumps(man))
    rows = _rows(out)
    assert not rows["k_vec4", "glsl_es"].ok and rows["k_vec4", "glsl"].ok
    assert not rows["k_vec4", "glsl_double"].ok
    assert "identifiers" in rows["k_vec4", "glsl_double"].message
    assert rows["k", "glsl_double"].ok


def test_other_kernels_get_no_vec4_form(tmp_path):
    out = gen_kernel(tmp_path, "P & Q", ["P:point", "Q:point"], lang="glsl")
    man = json.loads((out / "manifest.json").read_text())
    assert not man.get("forms") and "_vec4(" not in (out / "pga3d.glsl").read_text()


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="no glslangValidator")
@pytest.mark.parametrize("lib", ["pga2d", "pga3d"])
def test_generated_libraries_validate(lib):
    folder = ROOT / "generated" / lib
    assert "_vec4(" in (folder / f"{lib}.glsl").read_text()
    for name, head in ((f"{lib}.glsl", "#version 430\n"), (f"{lib}_double.glsl", "#version 430\n"),
                       (f"{lib}_es.glsl", "#version 310 es\n")):
        done = subprocess.run(["glslangValidator", "--stdin", "-S", "comp"], capture_output=True,
                              text=True, input=head + (folder / name).read_text())
        assert done.returncode == 0, (name, done.stdout[-2000:])
