"""`pgagen verify` of the CUDA header (pgagen/verify/run_cuda.py): every kernel and batch form
passes on the host, and a mutated kernel, a device-only error, a PTX that ptxas refuses and a
missing toolchain each fail, naming what failed."""

from __future__ import annotations

import shutil
import sys
import types
from pathlib import Path

import pytest

from pgagen.verify import run_cuda, run_cuda_gpu, verify_dir
from pgagen.verify.run_cuda import missing_tool

from helpers import body_start, gen_kernel

pytestmark = pytest.mark.skipif(missing_tool() is not None, reason=str(missing_tool()))
SAMPLES = 16


@pytest.fixture(scope="module")
def batch_lib(tmp_path_factory) -> Path:
    """A normalized motor on points with its batch split, in CUDA only (float)."""
    return gen_kernel(tmp_path_factory.mktemp("cuda"), "M >> P", ["M:motor", "P:point"],
                      ["M:normalized"], scalar="float", batch=True, lang="cuda")


def _copy(lib: Path, tmp_path: Path) -> Path:
    dst = tmp_path / "lib"
    shutil.copytree(lib, dst)
    return dst


def _flip_first_plus(path: Path, function: str) -> None:
    """The first ' + ' in the body of ``function`` becomes ' - '."""
    text = path.read_text()
    plus = text.index(" + ", body_start(text, f" {function}"))
    path.write_text(text[:plus] + " - " + text[plus + 3:])


def test_every_form_passes_on_the_host(batch_lib):
    report = verify_dir(batch_lib, samples=SAMPLES, out=None)
    assert report.ok, report.format()
    rows = {(r.kernel, r.lang) for r in report.rows}
    assert rows == {(k, "cuda") for k in ("k", "k_batch", "k_soa", "k_batch_soa")}
    assert max(r.max_abs_err for r in report.rows) > 1e-9     # ran in float


def test_mutated_kernel_fails(batch_lib, tmp_path):
    """A sign flip in the per-element part fails the batch forms that call it, not the
    kernel."""
    folder = _copy(batch_lib, tmp_path)
    _flip_first_plus(folder / "pga3d.cuh", "pga3d_k_apply")
    report = verify_dir(folder, samples=SAMPLES, out=None)
    failed = {r.kernel for r in report.rows if not r.ok}
    assert failed == {"k_batch", "k_batch_soa"}, report.format()
    assert "samples off" in report.row("k_batch", "cuda").message


def test_mutated_single_kernel_fails(batch_lib, tmp_path):
    folder = _copy(batch_lib, tmp_path)
    _flip_first_plus(folder / "pga3d.cuh", "pga3d_k")
    report = verify_dir(folder, samples=SAMPLES, out=None)
    assert {r.kernel for r in report.rows if not r.ok} == {"k", "k_soa"}, report.format()


def test_device_only_error_fails_every_kernel(batch_lib, tmp_path):
    """Code a host compiler never sees (behind __CUDACC__) is checked by NVRTC."""
    folder = _copy(batch_lib, tmp_path)
    path = folder / "pga3d.cuh"
    path.write_text(path.read_text().replace(
        "#if !defined(__CUDACC_RTC__)", "#if defined(__CUDACC__)\nstatic int pgv_host_only;\n"
        "#endif\n#if !defined(__CUDACC_RTC__)", 1))
    report = verify_dir(folder, samples=4, out=None)
    assert report.failed == len(report.rows) > 0
    for name in ("k", "k_batch"):      # the SoA rows: "not run (build failed)"
        message = report.row(name, "cuda").message
        assert "NVRTC compute_80" in message and "host variables" in message, message


def test_ptxas_runs_on_the_ptx(batch_lib, monkeypatch):
    """PTX for sm_90 handed to ptxas for sm_80 is refused by ptxas: its verdict counts."""
    monkeypatch.setattr(run_cuda, "ARCHITECTURES", (("compute_90", "sm_80"),))
    report = verify_dir(batch_lib, samples=4, out=None)
    assert report.failed == len(report.rows) > 0
    assert "ptxas sm_80" in report.row("k", "cuda").message, report.format()


@pytest.mark.parametrize("finder, tool", [("find_nvrtc", "NVRTC"), ("find_ptxas", "ptxas")])
def test_missing_toolchain_is_a_failure(batch_lib, monkeypatch, finder, tool):
    monkeypatch.setattr(run_cuda, finder, lambda: None)
    report = verify_dir(batch_lib, samples=4, out=None)
    assert report.failed == len(report.rows) > 0
    for name in ("k", "k_batch"):
        assert f"toolchain missing: {tool} not found" in report.row(name, "cuda").message


def test_no_device_check_without_a_device(batch_lib, monkeypatch):
    """Without cupy the device check does not apply: no ``cuda_gpu`` rows, the host rows
    stand."""
    monkeypatch.setitem(sys.modules, "cupy", None)
    report = verify_dir(batch_lib, samples=4, out=None)
    assert report.ok and {r.lang for r in report.rows} == {"cuda"}


def test_device_check_runs_where_a_device_is_seen(batch_lib, monkeypatch):
    """Where cupy sees a device, the batch kernels go to it: a device compile that fails is
    a failing ``cuda_gpu`` row per batch kernel, with the compiler's message."""
    def refuse(code, options):
        assert "extern \"C\" __global__" in code and "--std=c++17" in options
        raise RuntimeError("device compile refused")

    fake = types.SimpleNamespace(cuda=types.SimpleNamespace(runtime=types.SimpleNamespace(
        getDeviceCount=lambda: 1)), RawModule=refuse)
    monkeypatch.setitem(sys.modules, "cupy", fake)
    report = verify_dir(batch_lib, samples=4, out=None)
    gpu = [r for r in report.rows if r.lang == run_cuda_gpu.LANG]
    assert gpu and all(not r.ok and "device compile refused" in r.message for r in gpu)
    assert all(r.ok for r in report.rows if r.lang == "cuda")
