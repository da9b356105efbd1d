"""Explicit-SIMD single-shot kernels (emit/simd_forms.py): which kernels get them,
their lanes from the engine's bilinear form, and `pgagen verify` checking them against the
reference (and failing on a broken one)."""

from __future__ import annotations

import json
import re
import shutil

import pytest

from pgagen.verify.driver import verify_dir

from helpers import gen_kernel

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


def _rows(out):
    return {r.kernel: r for r in verify_dir(str(out), langs="c", out=None).rows}


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_motor_motor_simd_verifies(tmp_path, scalar):
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], scalar=scalar)
    man = json.loads((out / "manifest.json").read_text())
    assert man["files"]["c_simd"] == "pga3d_simd.h"
    (entry,) = man["forms"]
    assert entry["forms"]["simd"]["c"] == "pga3d_k_simd"
    # what one call executes, counted from the emitted statements
    assert entry["forms"]["simd"]["executes"] == (
        "A * B on 8-lane vectors (product of two versors): 8 vector multiplies, 7 vector adds, "
        "1 negation, 8 signed shuffles, 8 broadcasts of struct fields")
    text = (out / "pga3d_simd.h").read_text()
    # the scalar kernel's signature; vector extensions behind #if, the scalar kernel otherwise
    assert "static inline pga3d_motor pga3d_k_simd(pga3d_motor A, pga3d_motor B)" in text
    assert "vector_size(32)" in text if scalar == "float" else "vector_size(64)" in text
    assert "return pga3d_k(A, B);" in text
    rows = _rows(out)
    assert rows["k_simd"].ok and rows["k"].ok


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_motor_on_line_simd_verifies(tmp_path, scalar):
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], scalar)
    assert _rows(out)["k_simd"].ok


def test_other_kernels_get_no_simd_header(tmp_path):
    out = gen_kernel(tmp_path, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"])
    man = json.loads((out / "manifest.json").read_text())
    assert "c_simd" not in man["files"] and not (out / "pga3d_simd.h").exists()
    assert all("simd" not in e["forms"] for e in man["forms"])


def test_verify_fails_on_a_broken_simd_kernel(tmp_path):
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"])
    h = out / "pga3d_simd.h"
    text = h.read_text()
    broken, n = re.subn(r"r\.e31 = (_r\d+)\[1\];", r"r.e31 = \1[0];", text)
    assert n == 1
    h.write_text(broken)
    rows = _rows(out)
    assert rows["k"].ok and not rows["k_simd"].ok


# -- the linear form of a sandwich with a batch split (emit/simd_linear.py) ------------------

def _gen_batch(tmp_path, expr, ins, assume, scalar="double"):
    return gen_kernel(tmp_path, expr, ins, assume, scalar, batch=True)


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_linear_form_of_motor_on_line_verifies(tmp_path, scalar):
    out = _gen_batch(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], scalar)
    text = (out / "pga3d_simd.h").read_text()
    body = text[text.index("pga3d_k_simd("):]
    # columns from the batch setup, one per line field, 8 lanes in struct order
    assert "const pga3d_k_coefs S = pga3d_k_setup(M);" in body
    assert len(re.findall(r"const pga3d_v8 _k\d = ", body)) == 6
    assert "vector_size(32)" in text if scalar == "float" else "vector_size(64)" in text
    assert "6 vector multiply-adds per call" in text
    rows = _rows(out)
    assert rows["k_simd"].ok and rows["k"].ok


def test_linear_form_of_motor_on_unit_point_keeps_the_weight(tmp_path):
    out = _gen_batch(tmp_path, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"])
    body = (out / "pga3d_simd.h").read_text().split("pga3d_k_simd(")[1].split("\n}\n")[0]
    # the constant column carries the weight 1 and the translation; 3 columns for x, y, z
    const = re.search(r"const pga3d_v4 _k0 = \(pga3d_v4\)\{([^}]*)\};", body).group(1)
    assert const.split(", ")[0] == "1"
    assert "P.e123" not in body and body.count(" * _k") == 3
    assert _rows(out)["k_simd"].ok


def test_verify_fails_on_a_broken_linear_column(tmp_path):
    out = _gen_batch(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"])
    h = out / "pga3d_simd.h"
    text = h.read_text()
    broken, n = re.subn(r"(const pga3d_v8 _k1 = \(pga3d_v8\)\{)S\.(\w+), ", r"\1-S.\2, ", text)
    assert n == 1
    h.write_text(broken)
    rows = _rows(out)
    assert rows["k"].ok and not rows["k_simd"].ok


def test_linear_form_setup_is_hoisted_out_of_a_loop(tmp_path):
    """Called in a loop with a constant motor, gcc -O3 hoists the setup and the columns: the
    loop body is the 6 vector multiply-adds the comment promises (1 mul + 5 fma), no more."""
    import subprocess
    out = _gen_batch(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], "float")
    src = tmp_path / "loop.c"
    src.write_text('#include "pga3d_simd.h"\n'
                   "void run(pga3d_motor M, const pga3d_line *l, pga3d_line *o, size_t n)\n"
                   "{ size_t i; for (i = 0; i < n; ++i) o[i] = pga3d_k_simd(M, l[i]); }\n")
    asm = subprocess.run(["gcc", "-O3", "-march=haswell", "-std=gnu99", "-I", str(out), "-S",
                          "-o", "-", str(src)], capture_output=True, text=True, check=True).stdout
    loops = re.findall(r"\n(\.L\d+):\n(.*?)\n\s+j\w+\s+\1\n", asm, re.S)
    assert loops, asm
    body = loops[-1][1]
    fma = len(re.findall(r"\bvfn?m(add|sub)\d+ps\b", body))
    mul = len(re.findall(r"\bvmulps\b", body))
    assert (mul, fma) == (1, 5), body


@pytest.mark.parametrize("expr,ins,assume,batch", [
    ("a0 * t5", ["a0:motor", "t5:motor"], [], False),
    ("k0 >> v", ["k0:motor", "v:line"], ["k0:normalized"], True),
])
def test_simd_forms_take_any_input_names(tmp_path, expr, ins, assume, batch):
    """The forms' own names start with an underscore (no user name does), so inputs named
    like them (a0, t5, k0, v) still compile and verify."""
    out = gen_kernel(tmp_path, expr, ins, assume, "float", batch=batch)
    assert _rows(out)["k_simd"].ok


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
def test_rust_linear_form_verifies_and_fails_when_broken(tmp_path):
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], "float",
               batch=True, lang="rust")
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    assert entry["forms"]["simd"]["rust"] == "k_simd" and "c_simd" not in man["files"]
    assert "6 multiply-adds per lane per call" in entry["forms"]["simd"]["executes"]
    rs = out / "pga3d.rs"
    text = rs.read_text()
    assert "pub fn k_simd(m: Motor, l: Line) -> Line {" in text
    assert "let mut _r = _k0.map(|k| l.e23 * k);" in text
    rows = {r.kernel: r for r in verify_dir(str(out), langs="rust", out=None).rows}
    assert rows["k_simd"].ok and rows["k"].ok
    broken, n = re.subn(r"e31: r1,", "e31: r0,", text)
    assert n == 1
    rs.write_text(broken)
    rows = {r.kernel: r for r in verify_dir(str(out), langs="rust", out=None).rows}
    assert rows["k"].ok and not rows["k_simd"].ok


def test_aos_batch_two_per_vector_verifies_and_fails_when_broken(tmp_path):
    """<k>_batch_simd: two 4-field structs per 8-lane vector; verify runs it on every sample
    (both halves of a vector) and on an odd count (the last element takes <k>_simd)."""
    out = _gen_batch(tmp_path, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"],
                     "float")
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    assert entry["forms"]["batch_simd"]["c"] == "pga3d_k_batch_simd"
    assert entry["forms"]["batch_simd"]["executes"].endswith(
        "3 vector multiply-adds per two elements")
    h = out / "pga3d_simd.h"
    text = h.read_text()
    assert "PGA3D_SHUFFLE8(_x, _x, 1, 1, 1, 1, 5, 5, 5, 5)" in text
    assert _rows(out)["k_batch_simd"].ok
    # the upper half's y taken from the lower point: only the second point of a pair is wrong
    broken = text.replace("PGA3D_SHUFFLE8(_x, _x, 2, 2, 2, 2, 6, 6, 6, 6)",
                          "PGA3D_SHUFFLE8(_x, _x, 2, 2, 2, 2, 2, 2, 2, 2)")
    assert broken != text
    h.write_text(broken)
    rows = _rows(out)
    assert rows["k_simd"].ok and not rows["k_batch_simd"].ok


def test_fold_keeps_the_chain_in_vectors_and_verify_checks_the_carry(tmp_path):
    """<k>_fold_simd(a, b[], n) = a b[0] ... b[n-1]: verify runs a 1 b 1 (three steps, the
    identity exact), so a carry that swaps the blocks fails while the one-step <k>_simd
    still passes."""
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], (), "float")
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    assert entry["forms"]["fold_simd"]["c"] == "pga3d_k_fold_simd"
    h = out / "pga3d_simd.h"
    text = h.read_text()
    body = text.split("pga3d_k_fold_simd(")[1].split("\n}\n")[0]
    assert "pga3d_v4 _m0 = " in body and "_m0 = _r" in body and "_m1 = _r" in body
    assert _rows(out)["k_fold_simd"].ok
    # the blocks swapped on the way round the loop: every name still used
    broken, n = re.subn(r"        _m0 = (_r\d+);\n        _m1 = (_r\d+);",
                        r"        _m0 = \2;\n        _m1 = \1;", text)
    assert n == 1
    h.write_text(broken)
    rows = _rows(out)
    assert rows["k_simd"].ok and not rows["k_fold_simd"].ok
