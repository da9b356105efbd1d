"""Explicit-SIMD single-shot kernels (emit/simd_forms.py, issue 14): which kernels get them,
their lanes from the engine's bilinear form, and `pgagen verify` checking them against the
reference (and failing on a broken one)."""

from __future__ import annotations

import json
import re
import shutil

import pytest

from pgagen.verify.driver import verify_dir
from test_batch_forms import _gen     # the same `pgagen gen` of one kernel (tests/ on sys.path)

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


def _rows(out):
    return {r.kernel: r for r in verify_dir(str(out), langs="c", out=None).rows}


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_motor_motor_simd_verifies(tmp_path, scalar):
    out = _gen(tmp_path, "A * B", ["A:motor", "B:motor"], scalar=scalar)
    man = json.loads((out / "manifest.json").read_text())
    assert man["files"]["c_simd"] == "pga3d_simd.h"
    (entry,) = man["soa"]
    assert entry["forms"]["simd"] == {"c": "pga3d_k_simd"}
    text = (out / "pga3d_simd.h").read_text()
    # the scalar kernel's signature; vector extensions behind #if, the scalar kernel otherwise
    assert "static inline pga3d_motor pga3d_k_simd(pga3d_motor A, pga3d_motor B)" in text
    assert "vector_size(16)" in text if scalar == "float" else "vector_size(32)" in text
    assert "return pga3d_k(A, B);" in text
    rows = _rows(out)
    assert rows["k_simd"].ok and rows["k"].ok


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_motor_on_line_simd_verifies(tmp_path, scalar):
    out = _gen(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], scalar)
    assert _rows(out)["k_simd"].ok


def test_other_kernels_get_no_simd_header(tmp_path):
    out = _gen(tmp_path, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"])
    man = json.loads((out / "manifest.json").read_text())
    assert "c_simd" not in man["files"] and not (out / "pga3d_simd.h").exists()
    assert all("simd" not in e["forms"] for e in man["soa"])


def test_verify_fails_on_a_broken_simd_kernel(tmp_path):
    out = _gen(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"])
    h = out / "pga3d_simd.h"
    text = h.read_text()
    broken, n = re.subn(r"r\.e31 = (r\d+)\[1\];", r"r.e31 = \1[0];", text)
    assert n == 1
    h.write_text(broken)
    rows = _rows(out)
    assert rows["k"].ok and not rows["k_simd"].ok
