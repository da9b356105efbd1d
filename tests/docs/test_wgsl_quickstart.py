"""The README's WGSL quick start: the block runs exactly as printed (its own process, from the
checkout, reading generated/pga3d/pga3d.wgsl) on a wgpu adapter, and prints the point the
reference evaluator moves: exp(0.4 e12 - 0.5 e01) >> (1, 2, 3)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference import evaluator as reference

from helpers import HAVE

ROOT = Path(__file__).resolve().parents[2]


def _block() -> str:
    text = (ROOT / "README.md").read_text()
    found = re.findall(r"<!-- quickstart: wgsl -->\n```python\n(.*?)\n```", text, re.S)
    assert len(found) == 1
    return found[0]


def _moved_point() -> np.ndarray:
    motor = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    point = ["e123", "e032", "e013", "e021"]
    B = {"e12": np.array(0.4), "e01": np.array(-0.5)}
    M = dict(zip(motor, reference.evaluate_named("exp(B)", 3, {"B": B}, motor)))
    P = {"e123": 1.0, "e032": 1.0, "e013": 2.0, "e021": 3.0}
    v = np.asarray(reference.evaluate_named("M >> P", 3, {"M": M, "P": P}, point), float).ravel()
    return v[1:] / v[0]


def test_block_is_short_and_uses_the_library():
    code = _block()
    assert len(code.splitlines()) <= 22
    assert 'open("generated/pga3d/pga3d.wgsl")' in code


@pytest.mark.skipif(not HAVE["wgsl"], reason="wgpu or a Vulkan CPU adapter not installed")
def test_quickstart_wgsl(tmp_path):
    script = tmp_path / "wgsl.py"
    script.write_text(_block() + "\n")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                       timeout=300, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    got = [float(v) for v in r.stdout.split()]
    assert np.allclose(got, _moved_point(), atol=1e-4), (got, _moved_point())
