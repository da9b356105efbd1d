"""Verify stage, CUDA runner (docs/design.md §14): the header ``<prefix>.cuh`` compiled to PTX
by NVRTC (in this process) and assembled by ``ptxas`` for every architecture of
:data:`pgagen.verify.nvrtc.ARCHITECTURES` (warnings are errors), checked alone under strict
g++ flags as host C++, then run on the host: the C runner's ctypes wrapper
(:func:`pgagen.verify.run_c.wrapper_source`, ``extern "C"``) over the CUDA symbols, so every
kernel, the array-of-structs batch kernels and the SoA kernels are checked against the
reference (a host compiler runs a ``__global__`` kernel as a loop over all elements).

Where cupy finds a CUDA device, a final check (``cuda_gpu`` rows) also runs the batch kernels
on it from the same source (``cupy.RawModule``).
"""

from __future__ import annotations

import itertools
import shutil
import subprocess
import time
from pathlib import Path
from typing import Callable

from pgagen.verify import run_cuda_gpu
from pgagen.verify.model import AlgebraInfo, CheckedKernel, fail_row, precision
from pgagen.verify.native import run_native, start_wrapper
from pgagen.verify.nvrtc import (ARCHITECTURES, compile_ptx, find_nvrtc, find_ptxas,
                                 ptxas_command)
from pgagen.verify.run_c import wrapper_source
from pgagen.verify.runner import FinalCheck, Run, Runner, register_runner
from pgagen.verify.toolchain import Built, Clock, done, run_tool, usable_kernels

#: host C++ compiles of the header and its wrapper
CXX_STRICT_FLAGS = ["-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


def missing_tool() -> str | None:
    """The first missing tool of this runner, in words; None where all are there."""
    if shutil.which("g++") is None:
        return "g++ not found"
    if find_nvrtc() is None:
        return "NVRTC not found (pip install nvidia-cuda-nvrtc-cu12)"
    if find_ptxas() is None:
        return "ptxas not found (pip install nvidia-cuda-nvcc-cu12)"
    return None


def _nvrtc(folder: Path, header: str, arch: str, ptx: Path,
           clock: Clock) -> subprocess.CompletedProcess:
    """NVRTC on the header for ``arch`` (in this process), as a command's result; the PTX
    written to ``ptx``."""
    start = time.perf_counter()
    try:
        text, log = compile_ptx(find_nvrtc() or "", f'#include "{header}"\n', arch, str(folder))
    except OSError as exc:              # the library cannot be loaded
        text, log = None, str(exc)
    finally:
        clock.add("NVRTC", time.perf_counter() - start)
    if text is not None:
        ptx.write_text(text)
    return subprocess.CompletedProcess(["NVRTC", arch], 0 if text is not None else 1, "",
                                       log)


def header_checks(folder: Path, header: str, tmp: Path,
                  clock: Clock) -> subprocess.CompletedProcess:
    """NVRTC and ptxas for each architecture, then g++ on the header alone: the first failing
    step (its stderr led by what it was) or the last one."""
    cpp = tmp / "cuda_check.cpp"
    cpp.write_text(f'#include "{header}"\nint pgv_dummy(void);\n'
                   "int pgv_dummy(void) { return 0; }\n")
    steps = []
    for arch, sm in ARCHITECTURES:
        ptx = tmp / f"cuda_{arch}.ptx"
        steps.append((f"NVRTC {arch}", lambda arch=arch, ptx=ptx: _nvrtc(folder, header, arch,
                                                                         ptx, clock)))
        cmd = ptxas_command(find_ptxas() or "ptxas", ptx, sm, tmp / f"cuda_{sm}.cubin")
        steps.append((f"ptxas {sm}", lambda cmd=cmd: run_tool(cmd, clock=clock)))
    cmd = [shutil.which("g++") or "g++", *CXX_STRICT_FLAGS, "-fsyntax-only", "-I", str(folder),
           str(cpp)]
    steps.append(("g++ " + " ".join(CXX_STRICT_FLAGS), lambda: run_tool(cmd, clock=clock)))
    result = None
    for label, step in steps:
        result = step()
        if result.returncode != 0:
            text = (result.stderr or result.stdout).replace(str(tmp) + "/", "")
            return subprocess.CompletedProcess(result.args, result.returncode, result.stdout,
                                               f"{label}: error: {text}")
    return result


def start_cuda(pool, folder: Path, manifest: dict, kernels: list[CheckedKernel], alg: AlgebraInfo,
               tmp: Path, clock: Clock) -> Callable[[], Built]:
    """Start the CUDA checks (the header under NVRTC, ptxas and g++; the host wrapper
    library) in ``pool``; returns the function that waits for them."""
    lang = "cuda"
    ctype = "float" if precision(manifest) == "float" else "double"
    missing = missing_tool()
    if missing is not None:
        return done(Built({k.name: fail_row(k, lang, f"toolchain missing: {missing}")
                           for k in kernels}, []))
    rows, usable = usable_kernels(kernels, "cuda", "CUDA", lang)
    header = manifest["files"]["cuda"]
    if not (folder / header).is_file():
        return done(Built({k.name: rows.get(k.name) or fail_row(k, lang, f"{header} missing")
                           for k in kernels}, []))
    check_job = pool.submit(header_checks, folder, header, tmp, clock)
    counter = itertools.count()
    lib = tmp / "libpgv_cuda.so"

    def command(ks: list[CheckedKernel], syntax_only: bool) -> list[str]:
        src = tmp / f"cuda_wrap_{next(counter)}.cpp"
        src.write_text(wrapper_source(ks, alg, [header], ctype, lang, cxx=True))
        cmd = [shutil.which("g++") or "g++", *CXX_STRICT_FLAGS, "-O1", "-I", str(folder),
               str(src)]
        return cmd + (["-fsyntax-only"] if syntax_only
                      else ["-shared", "-fPIC", "-o", str(lib), "-lm"])

    return start_wrapper(pool, lang, kernels, rows, usable, check_job,
                         "header fails the CUDA checks: ", command, tmp, lib, clock)


def _start(pool, run: Run, kernels: list[CheckedKernel], tmp: Path) -> Callable[[], Built]:
    """The CUDA builds of this run (:func:`start_cuda`)."""
    return start_cuda(pool, run.folder, run.manifest, kernels, run.alg, tmp, run.clock)


def _check(run: Run, kernels: list[CheckedKernel], built: Built, gl) -> dict:
    """The host wrapper library called on the samples."""
    return run_native("cuda", "CUDA", precision(run.manifest), built, kernels, run.alg,
                      run.clock)


RUNNER = register_runner(Runner(
    "cuda", "cuda", _check, _start, start_rank=1, run_rank=4, batch=True,
    batch_keys=("setup", "batch", "setup_type"),
    final=FinalCheck("cuda_gpu", run_cuda_gpu.applies, run_cuda_gpu.check)))
