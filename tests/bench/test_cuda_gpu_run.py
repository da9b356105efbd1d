"""bench/gpu/run.sh, the GPU check, in its parts that need no GPU: the dry run finds every
batch kernel it would time in generated/pga3d's manifest and in the header's PTX, a library
without one of them fails the dry run, and a machine without cupy gets one "skipped" row."""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import sys

from pgagen.verify.nvrtc import find_nvrtc

from helpers import GENERATED, ROOT

SCRIPT = ROOT / "bench" / "gpu" / "run.sh"


def _bench():
    spec = importlib.util.spec_from_file_location("gpu_bench", ROOT / "bench" / "gpu" /
                                                  "gpu_bench.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _rows(text: str) -> list[dict]:
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def test_dry_run_finds_every_kernel():
    r = subprocess.run(["bash", str(SCRIPT), "--dry-run"], capture_output=True, text=True,
                       cwd=ROOT, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    rows = _rows(r.stdout)
    assert {x["row"] for x in rows} == {"points_batch", "points_batch_aos", "lines_batch",
                                        "planes_batch", "motor_motor"}
    man = json.loads((GENERATED / "pga3d" / "manifest.json").read_text())
    forms = {f["cuda"] for e in man["forms"] for f in e["forms"].values() if "cuda" in f}
    batch = {b["symbols"]["cuda"]["batch"] for b in man["batch"]}
    for x in rows:
        assert x["symbol"] in forms | batch, x
        assert x["in_ptx"] is (True if find_nvrtc() else None), x


def test_dry_run_fails_without_a_kernel(tmp_path, monkeypatch, capsys):
    """A library whose manifest lacks a timed kernel's CUDA form fails the dry run."""
    lib = tmp_path / "pga3d"
    shutil.copytree(GENERATED / "pga3d", lib)
    man = json.loads((lib / "manifest.json").read_text())
    for e in man["forms"]:
        if e["name"] == "motor_on_line":
            del e["forms"]["batch_soa"]["cuda"]
    (lib / "manifest.json").write_text(json.dumps(man))
    bench = _bench()
    monkeypatch.setattr(bench, "LIB", lib)
    assert bench.dry_run() == 1
    line = next(x for x in _rows(capsys.readouterr().out) if x["row"] == "lines_batch")
    assert line["symbol"] is None


def test_without_cupy_one_skipped_row(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "cupy", None)
    bench = _bench()
    assert bench.gpu() is None
    (row,) = _rows(capsys.readouterr().out)
    assert row["row"] == "gpu" and "cupy" in row["skipped"]


def test_struct_argument_is_the_abi_layout():
    """The motor passed by value has the struct's fields in the ABI's order (s first)."""
    bench = _bench()
    motor = bench.unit_motor()
    rec = bench.struct_of(motor, "f8")
    assert list(rec.dtype.names) == ["s", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    assert rec.shape == (1,) and rec.dtype.itemsize == 8 * 8
    s, b = motor["1"], [motor[k] for k in bench.MOTOR[1:]]
    norm = s * s + b[0] ** 2 + b[1] ** 2 + b[2] ** 2            # M ~M = 1 (normalized)
    assert abs(norm - 1) < 1e-12
    assert rec["s"][0] == s and rec["e0123"][0] == motor["e0123"]
