"""The committed derivative libraries (generated/pga{2,3,4}d_jacobians, docs/jacobians.md)
are what their specs build, byte for byte, and hold the kernels the documentation lists;
each derivative kernel stays within its dual-number count."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from helpers import GENERATED
from pgagen.optimize.cost import MODEL

LIBS = ["pga2d_jacobians", "pga3d_jacobians", "pga4d_jacobians"]
#: fewer mul and add than dual numbers, but more comparisons: the derivative's branches of
#: log's special cases do not all share one If (docs/jacobians.md, "Counts")
BRANCHY = {"log_left"}


def _tree(d) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("lib", LIBS)
def test_derivative_library_is_up_to_date(tmp_path, lib):
    out = tmp_path / lib
    r = subprocess.run([sys.executable, "-m", "pgagen", "build", str(GENERATED / f"{lib}.toml"),
                        "--out", str(out), "--quiet", "--timeout", "1500"],
                       capture_output=True, text=True, timeout=1600)
    assert r.returncode == 0, r.stderr
    built, committed = _tree(out), _tree(GENERATED / lib)
    assert sorted(built) == sorted(committed)
    assert [f for f in built if built[f] != committed[f]] == []


@pytest.mark.parametrize("lib", LIBS)
def test_every_derivative_kernel_is_within_its_dual_number_count(lib):
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    derivatives = [k for k in manifest["kernels"] if "jacobian" in k]
    assert {k["jacobian"]["form"] for k in derivatives} == {"diff", "dleft", "dright"}
    for k in derivatives:
        dual = k["jacobian"]["alternatives"]["dual"]
        assert k["ops"]["mul"] <= dual["mul"] and k["ops"]["add"] <= dual["add"], k["name"]
        if k["name"] not in BRANCHY:
            assert MODEL.key(k["ops"]) <= MODEL.key(dual), k["name"]
        assert k["output"]["fields"][-1] == k["jacobian"]["entries"][-1]
        rows, cols = len(k["jacobian"]["rows"]), len(k["jacobian"]["cols"])
        assert len(k["jacobian"]["entries"]) == rows * cols
