"""Verify stage, the CUDA toolchain without a GPU (docs/design.md §14): NVRTC (``libnvrtc.so.12``
of pip ``nvidia-cuda-nvrtc-cu12``, through :mod:`ctypes`) compiles a CUDA source to PTX for a
virtual architecture, ``ptxas`` (pip ``nvidia-cuda-nvcc-cu12``) assembles the PTX for a real
one.  Warnings are errors: NVRTC has no flag for that, so a compile whose log is not empty
fails.

The compile runs in the calling process (a worker thread of ``pgagen verify``; in the
service, inside its sandboxed child), since the interpreter may not be one the sandbox's user
can start; ``ptxas`` runs as a command under the sandbox's limits
(:func:`pgagen.verify.toolchain.run_tool`).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import shutil
from importlib.util import find_spec
from pathlib import Path

#: (virtual architecture for NVRTC, real architecture for ptxas): Ampere and Hopper
ARCHITECTURES = (("compute_80", "sm_80"), ("compute_90", "sm_90"))
#: the C++ standard of the compiles (the header's call operators need C++14)
STANDARD = "--std=c++17"


def _nvidia_dirs() -> list[Path]:
    """The folders of the pip ``nvidia`` namespace package (its CUDA wheels)."""
    try:
        spec = find_spec("nvidia")
    except (ImportError, ValueError):
        return []
    return [Path(p) for p in (spec.submodule_search_locations or [])] if spec else []


def find_nvrtc() -> str | None:
    """The NVRTC library: the pip wheel's, else the system's; None where there is none."""
    for base in _nvidia_dirs():
        lib = base / "cuda_nvrtc" / "lib" / "libnvrtc.so.12"
        if lib.is_file():
            return str(lib)
    return ctypes.util.find_library("nvrtc")


def find_ptxas() -> str | None:
    """``ptxas``: the pip wheel's, else on PATH; None where there is none."""
    for base in _nvidia_dirs():
        exe = base / "cuda_nvcc" / "bin" / "ptxas"
        if exe.is_file():
            return str(exe)
    return shutil.which("ptxas")


def _log(lib, prog) -> str:
    size = ctypes.c_size_t()
    lib.nvrtcGetProgramLogSize(prog, ctypes.byref(size))
    buf = ctypes.create_string_buffer(size.value + 1)
    lib.nvrtcGetProgramLog(prog, buf)
    return buf.value.decode(errors="replace").strip()


def compile_ptx(library: str, source: str, arch: str, include: str | None = None
                ) -> tuple[str | None, str]:
    """(PTX or None, the compile's log) of ``source`` for the virtual architecture ``arch``;
    None also where the log is not empty (a warning is an error)."""
    lib = ctypes.CDLL(library)
    prog = ctypes.c_void_p()
    if lib.nvrtcCreateProgram(ctypes.byref(prog), source.encode(), b"pgagen.cu", 0, None,
                              None) != 0:
        return None, "nvrtcCreateProgram failed"
    try:
        opts = [f"--gpu-architecture={arch}", STANDARD]
        opts += [f"--include-path={include}"] if include else []
        argv = (ctypes.c_char_p * len(opts))(*[o.encode() for o in opts])
        status = lib.nvrtcCompileProgram(prog, len(opts), argv)
        log = _log(lib, prog)
        if status != 0 or log:
            return None, log or f"NVRTC status {status}"
        size = ctypes.c_size_t()
        lib.nvrtcGetPTXSize(prog, ctypes.byref(size))
        ptx = ctypes.create_string_buffer(size.value)
        lib.nvrtcGetPTX(prog, ptx)
        return ptx.value.decode(), ""
    finally:
        lib.nvrtcDestroyProgram(ctypes.byref(prog))


def ptxas_command(ptxas: str, ptx: Path, sm: str, out: Path) -> list[str]:
    """The command that assembles ``ptx`` for ``sm`` into ``out``, warnings as errors."""
    return [ptxas, f"-arch={sm}", "--warning-as-error", "-o", str(out), str(ptx)]
