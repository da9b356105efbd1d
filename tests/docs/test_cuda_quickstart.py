"""The README's CUDA quick start, exactly as printed, against generated/pga3d: NVRTC compiles it
to PTX and ptxas assembles it for sm_80 and sm_90 (no GPU needed), and a host C++ compiler runs
the same kernel (a loop over the points) to the point the reference evaluator moves."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from pgagen.reference import evaluator as reference
from pgagen.verify.nvrtc import ARCHITECTURES, compile_ptx, find_nvrtc, find_ptxas, \
    ptxas_command
from pgagen.verify.run_cuda import CXX_STRICT_FLAGS, missing_tool

from helpers import GENERATED, ROOT

LIB = GENERATED / "pga3d"
#: a host program around the README's kernel: exp(0.4 e12 - 0.5 e01) on the point (1, 2, 3)
HOST_MAIN = """
#include <cstdio>
int main()
{
    const pga3d_line B = {0.0, 0.0, 0.4, -0.5, 0.0, 0.0};
    const pga3d_point P[2] = {pga3d_point_from_coords(1.0, 2.0, 3.0),
                              pga3d_point_from_coords(-1.0, 0.5, 2.0)};
    pga3d_point Q[2];
    move(pga3d_exp_bivector(B), P, Q, 2);
    for (const pga3d_point &q : Q)
        std::printf("%.6f %.6f %.6f\\n", q.e032 / q.e123, q.e013 / q.e123, q.e021 / q.e123);
}
"""

pytestmark = pytest.mark.skipif(missing_tool() is not None, reason=str(missing_tool()))


def _block() -> str:
    text = (ROOT / "README.md").read_text()
    (found,) = re.findall(r"<!-- quickstart: cuda -->\n```cuda\n(.*?)\n```", text, re.S)
    return found + "\n"


def _expected() -> list[str]:
    """exp(B) >> P for both points, by the reference evaluator."""
    point = ["e123", "e032", "e013", "e021"]
    B = {"e12": np.array(0.4), "e01": np.array(-0.5)}
    lines = []
    for x, y, z in ((1.0, 2.0, 3.0), (-1.0, 0.5, 2.0)):
        P = {"e123": 1.0, "e032": x, "e013": y, "e021": z}
        v = np.asarray(reference.evaluate_named("exp(B) >> P", 3, {"B": B, "P": P}, point),
                       float).ravel()
        lines.append(" ".join(f"{c:.6f}" for c in v[1:] / v[0] + 0.0))
    return lines


@pytest.mark.parametrize("arch, sm", ARCHITECTURES)
def test_cuda_quickstart_builds_for_the_device(tmp_path, arch, sm):
    ptx, log = compile_ptx(find_nvrtc(), _block(), arch, str(LIB))
    assert ptx is not None, log
    assert re.search(r"\.entry move\(", ptx)            # extern "C": the name as written
    (tmp_path / "move.ptx").write_text(ptx)
    r = subprocess.run(ptxas_command(find_ptxas(), tmp_path / "move.ptx", sm,
                                     tmp_path / "move.o"), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_cuda_quickstart_runs_on_the_host(tmp_path):
    src = tmp_path / "move.cpp"
    src.write_text(_block() + HOST_MAIN)
    exe = tmp_path / "move"
    r = subprocess.run([shutil.which("g++"), *CXX_STRICT_FLAGS, "-O2", "-I", str(LIB),
                        str(src), "-o", str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert out.stdout.splitlines() == _expected()
