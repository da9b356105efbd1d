"""The CUDA target (pgagen/emit/targets/cuda.py): ``<prefix>.cuh`` holds the C header's kernels
as host/device functions (the same text), op counts that are the manifest's, ``__global__``
batch kernels that NVRTC and ptxas build for sm_80 and sm_90, and CUDA's reserved words in
the identifier rule."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pgagen.optimize.cost import format_ops, ops_text
from pgagen.verify.nvrtc import ARCHITECTURES, compile_ptx, find_nvrtc, find_ptxas, \
    ptxas_command
from pgagen.verify.run_cuda import missing_tool

from helpers import GENERATED, ROOT

SPEC = """[library]
name = "cq"
dim = 3
scalar = "float"
langs = ["c", "cuda"]
out = "cq"

[[kernel]]
name = "motor_on_unit_point"
expr = "M >> P"
in = ["M:motor", "P:point"]
assume = ["M:normalized", "P:unit"]
batch = true

[[kernel]]
name = "gp_motor_motor"
expr = "A * B"
in = ["A:motor", "B:motor"]

[[kernel]]
name = "log_motor"
expr = "log(M)"
in = ["M:motor"]
assume = ["M:normalized"]
"""

needs_cuda = pytest.mark.skipif(missing_tool() is not None, reason=str(missing_tool()))


@pytest.fixture(scope="module")
def lib(tmp_path_factory) -> Path:
    """The spec above built into a folder (C and CUDA)."""
    root = tmp_path_factory.mktemp("cuda")
    (root / "cq.toml").write_text(SPEC)
    r = subprocess.run([sys.executable, "-m", "pgagen", "build", str(root / "cq.toml")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    return root / "cq"


def _manifest(lib: Path) -> dict:
    return json.loads((lib / "manifest.json").read_text())


def _function(text: str, qualifier: str, name: str) -> str:
    """The definition of function ``name`` after ``qualifier`` (its comment excluded)."""
    m = re.search(rf"\n{re.escape(qualifier)} \w+ {name}\((.*?)\n}}\n", text, re.S)
    assert m, name
    return m.group(1)


def test_kernels_are_the_c_kernels_on_host_and_device(lib):
    """Every kernel of the manifest is ``CQ_HD inline`` in the .cuh with the C header's very
    parameters and body; the qualifier is ``__host__ __device__`` under a CUDA compiler."""
    cuh, h = (lib / "cq.cuh").read_text(), (lib / "cq.h").read_text()
    assert "#define CQ_HD __host__ __device__\n" in cuh
    assert '#define CQ_KERNEL extern "C" __global__\n' in cuh
    names = [k["symbols"]["cuda"]["function"] for k in _manifest(lib)["kernels"]]
    assert names == [k["symbols"]["c"]["function"] for k in _manifest(lib)["kernels"]]
    for name in names + ["cq_motor_on_unit_point_setup", "cq_motor_on_unit_point_apply"]:
        assert _function(cuh, "CQ_HD inline", name) == _function(h, "static inline", name)
    assert _manifest(lib)["kernels"][0]["symbols"]["cuda"]["header"] == "cq.cuh"


def test_op_counts_in_comments_are_the_manifest_counts(lib):
    """The kernel comments carry the manifest's ops; the SoA kernels their per-element ops;
    the batch kernel its setup and per-element ops."""
    cuh, man = (lib / "cq.cuh").read_text(), _manifest(lib)
    for k in man["kernels"]:
        head = cuh.split(f" {k['symbols']['cuda']['function']}(")[0]
        got = re.findall(r" \* ops: (.*?)(?: \(general path\))?\n", head)[-1]
        assert got == ops_text(k["ops"]), k["name"]
    for entry in man["forms"]:
        for form, f in entry["forms"].items():
            if "cuda" in f:
                head = cuh.split(f"CQ_KERNEL void {f['cuda']}(")[0]
                got = re.findall(r"ops per element: ([^; *]+)", head)[-1]
                assert got == format_ops(f["per_element_ops"]), f["cuda"]
    (b,) = man["batch"]
    assert f"setup once per thread ({ops_text(b['setup_ops'])}), then " \
           f"{ops_text(b['per_element_ops'])} per element\n */\nCQ_KERNEL void " \
           f"{b['symbols']['cuda']['batch']}(" in cuh


def test_batch_kernels_are_global_and_coalesced(lib):
    """The SoA kernels read one __restrict__ array per field at the thread's index; the AoS
    kernel takes the setup inputs by value; every one strides from the thread's index."""
    cuh, man = (lib / "cq.cuh").read_text(), _manifest(lib)
    soa = [f["cuda"] for e in man["forms"] for f in e["forms"].values() if "cuda" in f]
    assert sorted(soa) == ["cq_gp_motor_motor_soa", "cq_motor_on_unit_point_batch_soa",
                           "cq_motor_on_unit_point_soa"]
    batch = man["batch"][0]["symbols"]["cuda"]["batch"]
    for name in soa + [batch]:
        body = _function(cuh, "CQ_KERNEL", name)
        assert "for (size_t i = CQ_FIRST; i < n; i += CQ_STRIDE) {" in body
    body = _function(cuh, "CQ_KERNEL", "cq_gp_motor_motor_soa")
    assert "const float *__restrict__ A_e23" in body and "A_.e23 = A_e23[i];" in body
    assert body.count("__restrict__") == 24                 # 16 input and 8 output fields
    assert "cq_motor M, const cq_point *__restrict__ P" in _function(cuh, "CQ_KERNEL", batch)


@needs_cuda
@pytest.mark.parametrize("arch, sm", ARCHITECTURES)
def test_header_builds_for_the_device(lib, tmp_path, arch, sm):
    """NVRTC compiles the header with no message at all; ptxas assembles the PTX; the PTX has
    an entry for every batch kernel of the manifest."""
    ptx, log = compile_ptx(find_nvrtc(), '#include "cq.cuh"\n', arch, str(lib))
    assert ptx is not None and log == "", log
    man = _manifest(lib)
    entries = set(re.findall(r"\.entry (\w+)\(", ptx))
    assert entries == {f["cuda"] for e in man["forms"] for f in e["forms"].values()
                       if "cuda" in f} | {man["batch"][0]["symbols"]["cuda"]["batch"]}
    (tmp_path / "x.ptx").write_text(ptx)
    r = subprocess.run(ptxas_command(find_ptxas(), tmp_path / "x.ptx", sm, tmp_path / "x.o"),
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "x.o").stat().st_size > 0


@needs_cuda
def test_nvrtc_warning_is_an_error(tmp_path):
    """A source NVRTC only warns about is refused (warnings are errors)."""
    ptx, log = compile_ptx(find_nvrtc(), "__device__ int f(int x) { int y; return x; }\n",
                           ARCHITECTURES[0][0])
    assert ptx is None and "warning" in log and "never referenced" in log


@pytest.mark.parametrize("word", ["threadIdx", "dim3", "float4", "warpSize"])
def test_cuda_words_are_reserved_input_names(tmp_path, word):
    """An input named like a CUDA built-in is refused, naming CUDA."""
    r = subprocess.run([sys.executable, "-m", "pgagen", "gen", f"{word} * B", "--dim", "3",
                        "--in", f"{word}:motor", "--in", "B:motor", "--lang", "cuda",
                        "--out", str(tmp_path / "o")], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and not (tmp_path / "o").exists()
    assert "CUDA" in r.stderr and len(r.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("name", ["pga2d", "pga3d", "pga4d", "pga5d"])
def test_committed_cuda_kernels_are_the_counted_c_kernels(name):
    """In every standard library each kernel and batch part of the .cuh is the C header's
    text, whose executed operations tests/optimize/test_executed_counts.py counts: the CUDA
    counts in the comments and the manifest are executed ones too."""
    lib = GENERATED / name
    man = _manifest(lib)
    cuh, h = (lib / f"{name}.cuh").read_text(), (lib / f"{name}.h").read_text()
    prefix = name.upper()
    names = [k["symbols"]["cuda"]["function"] for k in man["kernels"]]
    names += [b["symbols"]["cuda"][part] for b in man.get("batch", []) for part in
              ("setup", "apply")]
    assert len(names) > 100
    for fn in names:
        assert _function(cuh, f"{prefix}_HD inline", fn) == _function(h, "static inline", fn)
