"""The GPU check of the standard 3D library (``generated/pga3d``), one short run on a machine
with a CUDA GPU (``bash bench/gpu/run.sh``; docs/design.md §14 for what verify checks).

1. ``pgagen verify`` of the CUDA header (its batch kernels run on the device through cupy:
   the ``cuda_gpu`` rows), of the GLSL libraries (the GL context the machine gives, its
   renderer named) and of WGSL where pgagen has that language;
2. the batch kernels timed on the device, N elements (10^7 by default), median of ``--reps``
   launches after a warm-up: one normalized motor on N unit points (SoA and AoS), on N lines
   and on N planes (SoA), and N independent motor products (SoA); beside each the dense
   ``A @ X + t`` of cupy on the same arrays (the matrix of the same linear map: 3x3 + t for
   points, 6x6 for lines, 4x4 for planes, 8x8 for a motor times motors) and the device's
   copy bandwidth (a device-to-device copy, and the bus's peak where the driver says it).

Every result is one JSON row on stdout.  A missing tool (cupy, a device, moderngl, WGSL) is
one row with ``"skipped"`` and the run goes on; ``--dry-run`` needs no GPU: it checks that
the library has every kernel the run launches, compiles the header with NVRTC (when the
wheel is there) and finds each of them in the PTX, and prints the planned rows.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from pgagen.core.targets import LANGUAGES  # noqa: E402
from pgagen.reference import evaluator as reference  # noqa: E402
from pgagen.verify import verify_dir  # noqa: E402
from pgagen.verify.nvrtc import compile_ptx, find_nvrtc  # noqa: E402
from pgagen.verify.run_cuda_gpu import struct_value  # noqa: E402

LIB = ROOT / "generated" / "pga3d"
MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
#: row -> (kernel, form, dense matrix size, translation in the dense baseline)
ROWS = {"points_batch": ("motor_on_unit_point", "batch_soa", 3, True),
        "points_batch_aos": ("motor_on_unit_point", "batch", 3, True),
        "lines_batch": ("motor_on_line", "batch_soa", 6, False),
        "planes_batch": ("motor_on_plane", "batch_soa", 4, False),
        "motor_motor": ("gp_motor_motor", "soa", 8, False)}


def emit(row: dict) -> None:
    """One JSON row on stdout."""
    print(json.dumps(row), flush=True)


def manifest() -> dict:
    """The library's manifest."""
    return json.loads((LIB / "manifest.json").read_text())


def symbol(man: dict, kernel: str, form: str) -> str | None:
    """The CUDA symbol of a kernel's form (``batch``: the AoS batch kernel)."""
    if form == "batch":
        entry = next((b for b in man.get("batch", []) if b["name"] == kernel), None)
        return ((entry or {}).get("symbols", {}).get("cuda") or {}).get("batch")
    entry = next((e for e in man.get("forms", []) if e["name"] == kernel), None)
    return ((entry or {}).get("forms", {}).get(form) or {}).get("cuda")


def form_entry(man: dict, kernel: str, form: str) -> dict:
    """A kernel's manifest "forms" entry of ``form`` (its streams)."""
    entry = next(e for e in man["forms"] if e["name"] == kernel)
    return entry["forms"][form]


def dry_run() -> int:
    """Check the plan without a GPU: every kernel in the manifest and, with NVRTC, in the PTX."""
    man = manifest()
    names = {row: symbol(man, k, f) for row, (k, f, _, _) in ROWS.items()}
    missing = [row for row, name in names.items() if name is None]
    entries = None
    if find_nvrtc() is not None:
        ptx, log = compile_ptx(find_nvrtc(), f'#include "{man["files"]["cuda"]}"\n',
                               "compute_90", str(LIB))
        if ptx is None:
            emit({"row": "dry_run", "error": f"NVRTC: {log[:300]}"})
            return 1
        entries = {line.split("(")[0].split()[-1] for line in ptx.splitlines()
                   if ".entry" in line}
    for row, (kernel, form, size, _) in ROWS.items():
        emit({"row": row, "dry_run": True, "kernel": kernel, "form": form, "lang": "cuda",
              "symbol": names[row], "dense": f"{size}x{size}",
              "in_ptx": None if entries is None else names[row] in entries})
    bad = missing or (entries is not None and any(n not in entries for n in names.values()))
    return 1 if bad else 0


def verify_rows() -> None:
    """``pgagen verify`` of the CUDA, GLSL and (where pgagen has it) WGSL forms."""
    for lang in ("cuda", "glsl", "wgsl"):
        if lang not in LANGUAGES:
            emit({"row": "verify", "lang": lang, "skipped": f"pgagen has no {lang} target"})
            continue
        try:
            report = verify_dir(LIB, langs=[lang], samples=16, out=None)
        except Exception as exc:        # a toolchain that is not there: one line, go on
            emit({"row": "verify", "lang": lang, "skipped": str(exc)[:300]})
            continue
        by_lang: dict[str, list[int]] = {}
        for r in report.rows:
            by_lang.setdefault(r.lang, [0, 0])[0 if r.ok else 1] += 1
        failures = [f"{r.kernel} {r.lang}: {r.message[:120]}" for r in report.rows if not r.ok]
        emit({"row": "verify", "lang": lang, "variants": by_lang, "passed": report.passed,
              "failed": report.failed, "first_failures": failures[:5],
              **({"renderer": gl_renderer()} if lang == "glsl" else {})})


def gl_renderer() -> str:
    """The renderer of the GL context the GLSL check gets (EGL, as pgagen verify asks)."""
    try:
        import moderngl
        ctx = moderngl.create_context(standalone=True, backend="egl", require=430)
        try:
            return str(ctx.info.get("GL_RENDERER"))
        finally:
            ctx.release()
    except Exception as exc:             # no GL: the verify row says why
        return f"none ({str(exc)[:100]})"


def gpu():
    """cupy with a device, else None (one skipped row)."""
    try:
        import cupy
        if cupy.cuda.runtime.getDeviceCount() > 0:
            return cupy
        emit({"row": "gpu", "skipped": "no CUDA device"})
    except Exception as exc:             # no cupy, no driver
        emit({"row": "gpu", "skipped": f"cupy: {str(exc)[:200]} (pip install cupy-cuda12x)"})
    return None


def timed(cp, launch, reps: int) -> float:
    """Median milliseconds of ``launch()`` over ``reps`` runs after a warm-up."""
    launch()
    cp.cuda.Device().synchronize()
    times = []
    for _ in range(reps):
        start, stop = cp.cuda.Event(), cp.cuda.Event()
        start.record()
        launch()
        stop.record()
        stop.synchronize()
        times.append(cp.cuda.get_elapsed_time(start, stop))
    return float(np.median(times))


def bandwidth(cp, reps: int) -> dict:
    """GB/s of a device-to-device copy of 1 GiB (read + write), and the bus's peak."""
    a = cp.ones(1 << 27, dtype=cp.float64)
    b = cp.empty_like(a)
    ms = timed(cp, lambda: b.__setitem__(Ellipsis, a), reps)
    props = cp.cuda.runtime.getDeviceProperties(0)
    clock, width = props.get("memoryClockRate", 0), props.get("memoryBusWidth", 0)
    peak = 2 * clock * 1e3 * width / 8 / 1e9 if clock and width else None
    return {"copy_gb_s": 2 * a.nbytes / ms / 1e6, "peak_gb_s": peak,
            "device": props["name"].decode() if isinstance(props["name"], bytes)
            else str(props["name"])}


def unit_motor() -> dict:
    """A normalized motor, exp of a line: its coefficients by the reference evaluator."""
    B = {"e23": np.array(0.3), "e12": np.array(0.4), "e01": np.array(-0.5),
         "e03": np.array(0.2)}
    return dict(zip(MOTOR, np.asarray(reference.evaluate_named("exp(B)", 3, {"B": B}, MOTOR),
                                      float).ravel()))


def struct_of(values: dict, dtype) -> np.ndarray:
    """A struct passed by value from its blades' values (field ``s`` for the blade 1)."""
    return struct_value({("s" if b == "1" else b): v for b, v in values.items()}, dtype)


def kernel_launch(cp, module, man: dict, kernel: str, form: str, n: int, dtype):
    """(the launch of one batch kernel on n random elements, the bytes it moves)."""
    fn = module.get_function(symbol(man, kernel, form))
    grid, rng = ((n + 255) // 256,), cp.random.default_rng(1)
    motor = struct_of(unit_motor(), dtype)
    if form == "batch":                  # AoS: the motor, X[] and out[] of 4-field structs
        x = rng.standard_normal((n, 4), dtype=dtype)
        out = cp.empty_like(x)
        return (lambda: fn(grid, (256,), (motor, x, out, np.uint64(n)))), 2 * x.nbytes
    entry = form_entry(man, kernel, form)
    ins = [rng.standard_normal(n, dtype=dtype) for _ in entry["inputs"]]
    outs = [cp.empty(n, dtype=dtype) for _ in entry["outputs"]]
    head = [motor, np.uint64(n)] if form == "batch_soa" else [np.uint64(n)]
    args = tuple(head + ins + outs)
    return (lambda: fn(grid, (256,), args)), (len(ins) + len(outs)) * n * np.dtype(dtype).itemsize


def dense_launch(cp, size: int, shift: bool, n: int, dtype):
    """(cupy's A @ X + t on (size, n) arrays into a preallocated result, its ideal bytes)."""
    rng = cp.random.default_rng(2)
    a, x = rng.standard_normal((size, size), dtype=dtype), rng.standard_normal((size, n),
                                                                             dtype=dtype)
    t, out = rng.standard_normal((size, 1), dtype=dtype), cp.empty((size, n), dtype=dtype)

    def launch():
        cp.matmul(a, x, out=out)
        if shift:
            cp.add(out, t, out=out)
    return launch, 2 * x.nbytes


def timing_rows(cp, n: int, reps: int) -> None:
    """The batch kernels and their dense baselines, timed."""
    man = manifest()
    dtype = np.float32 if man["scalar"] == "float" else np.float64
    bw = bandwidth(cp, reps)
    emit({"row": "bandwidth", **bw})
    module = cp.RawModule(code=(LIB / man["files"]["cuda"]).read_text(),
                          options=("--std=c++17",))
    for row, (kernel, form, size, shift) in ROWS.items():
        try:
            launch, nbytes = kernel_launch(cp, module, man, kernel, form, n, dtype)
            ms = timed(cp, launch, reps)
            dense, dbytes = dense_launch(cp, size, shift, n, dtype)
            dms = timed(cp, dense, reps)
        except Exception as exc:        # a launch the device refuses: that row's line
            emit({"row": row, "kernel": kernel, "form": form, "error": str(exc)[:300]})
            continue
        emit({"row": row, "kernel": kernel, "form": form, "lang": "cuda",
              "scalar": man["scalar"], "n": n, "ms": ms, "gb_s": nbytes / ms / 1e6,
              "of_copy_bw": nbytes / ms / 1e6 / bw["copy_gb_s"], "dense": f"{size}x{size}",
              "dense_ms": dms, "dense_gb_s": dbytes / dms / 1e6, "vs_dense": ms / dms,
              "device": bw["device"]})


def main(argv: list[str]) -> int:
    """The run (or ``--dry-run``); 0 unless the dry run finds the plan broken."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dry-run", action="store_true", help="check the plan, no GPU")
    p.add_argument("--n", type=int, default=10_000_000, help="elements per batch")
    p.add_argument("--reps", type=int, default=20, help="timed launches per row")
    args = p.parse_args(argv)
    if args.dry_run:
        return dry_run()
    start = time.perf_counter()
    verify_rows()
    cp = gpu()
    if cp is not None:
        timing_rows(cp, args.n, args.reps)
    emit({"row": "done", "seconds": round(time.perf_counter() - start, 1)})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
