"""Every committed library under generated/ passes `pgagen verify` in all four languages."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from pgagen.verify.driver import verify_dir

GENERATED = Path(__file__).resolve().parents[2] / "generated"
LIBS = sorted(p.parent.name for p in GENERATED.glob("*/manifest.json"))


def test_standard_libraries_exist():
    assert {"pga2d", "pga3d", "pga4d", "pga5d"} <= set(LIBS)


@pytest.mark.parametrize("lib", LIBS)
def test_generated_library_verifies(lib):
    out = io.StringIO()
    report = verify_dir(GENERATED / lib, samples=32, seed=1, out=out)
    text = out.getvalue()
    assert report.failed == 0, text[-4000:]
    kernels = len(json.loads((GENERATED / lib / "manifest.json").read_text())["kernels"])
    # c, rust, python and the GLSL variants ran (a derivative library has no lane forms)
    assert report.passed >= (6 * kernels if lib.endswith("_jacobians") else 4 * 100)
    assert text.rstrip().splitlines()[-1] == f"{report.passed} passed, 0 failed"
