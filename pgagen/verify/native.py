"""Verify stage: the shared half of the C and Rust runners: building a wrapper library while the
emitted file is checked alone, and calling it through :mod:`ctypes`.
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path
from typing import Callable

import numpy as np

from pgagen.verify.compare import compare
from pgagen.verify.runner import RUNNERS
from pgagen.verify.model import (AlgebraInfo, CheckedKernel, VerifyRow, batch_inputs,
                                 batch_row, batch_sym, fail_row, plain)
from pgagen.verify.toolchain import (Built, Clock, attributed_rows, build_attributed, first_lines,
                                     run_tool)


def layout_len(k: CheckedKernel) -> int:
    """Length of the layout array a wrapper's ``pgv_layout_<i>`` fills."""
    return sum(1 + len(i.fields) for i in k.inputs) + 1 + len(k.out_fields)


def layout_lines(k: CheckedKernel, alg: AlgebraInfo, types: list[str], otype: str,
                 size: Callable[[str], str], offset: Callable[[str, str], str]) -> list[str]:
    """The body of a wrapper's ``pgv_layout_<i>``: ``o[pos] = size(type)`` per struct, then
    ``offset(type, field)`` per field (0 for a plain scalar), inputs then output."""
    lines, pos = [], 0
    for t, fields, scalar in [(t, i.fields, plain(i.kind)) for t, i in zip(types, k.inputs)] \
            + [(otype, k.out_fields, plain(k.out_kind))]:
        lines.append(f"    o[{pos}] = {size(t)};")
        pos += 1
        for b in fields:
            lines.append(f"    o[{pos}] = 0;" if scalar else
                         f"    o[{pos}] = {offset(t, alg.field(b))};")
            pos += 1
    return lines


def check_layout(k: CheckedKernel, offsets: list[int], types: list[str], otype: str,
                 size: int, lang: str) -> str | None:
    """An error if a struct is not the array of its fields in manifest order, else None."""
    pos = 0
    for t, fields in list(zip(types, [i.fields for i in k.inputs])) + [(otype, k.out_fields)]:
        sz = offsets[pos]
        offs = offsets[pos + 1:pos + 1 + len(fields)]
        pos += 1 + len(fields)
        if sz != size * len(fields) or offs != [size * j for j in range(len(fields))]:
            return (f"{lang} struct {t} is not an array of its {len(fields)} fields in manifest "
                    f"order (size {sz}, offsets {offs})")
    return None


def start_wrapper(pool, lang: str, kernels: list[CheckedKernel], rows: dict, usable: list[CheckedKernel],
                  check_job, check_msg: str, command, tmp: Path, lib: Path,
                  clock: Clock) -> Callable[[], Built]:
    """Build the wrapper library (``command(kernels, check_only)`` writes its source and
    returns the compiler call) while ``check_job`` checks the emitted file alone; the
    returned function waits for both.  A failing wrapper is narrowed down to the kernels
    that break it, unless the file's own check already explains the failure."""

    def build(ks: list[CheckedKernel], check_only: bool) -> str | None:
        r = run_tool(command(ks, check_only), clock=clock)
        if r.returncode == 0:
            return None
        return "wrapper does not compile: " + first_lines(r.stderr.replace(str(tmp) + os.sep, ""))

    def wrapper_job():
        err = build(usable, False)
        if err is not None and check_job.result().returncode != 0:
            return None  # the file's own error is reported; no attribution needed
        return build_attributed(usable, build, err)

    wrapper = pool.submit(wrapper_job)

    def finish() -> Built:
        res = check_job.result()
        if res.returncode != 0:
            msg = check_msg + first_lines(res.stderr)
            return Built({k.name: rows.get(k.name) or fail_row(k, lang, msg) for k in kernels}, [])
        good = attributed_rows(rows, usable, lang, wrapper.result())
        return Built(rows, good, lib)

    return finish


def run_native(lang: str, label: str, prec: str, built: Built, runnable: list[CheckedKernel],
               alg: AlgebraInfo, clock: Clock) -> dict:
    """Call the built C or Rust wrapper library on the samples of the runnable kernels."""
    rows: dict[str, VerifyRow] = {}
    todo = {id(k) for k in runnable}
    good = [k for k in built.good if id(k) in todo]
    if not good:
        return rows
    with clock(f"{lang} run"):
        lib = ctypes.CDLL(str(built.artefact))
        dtype = np.float32 if prec == "float" else np.float64
        for k in good:
            sym = k.raw["symbols"][lang]
            lay = getattr(lib, f"pgv_layout_{k.index}")
            lay.argtypes = [ctypes.c_void_p]
            lay.restype = None
            buf = (ctypes.c_size_t * layout_len(k))()
            lay(buf)
            lerr = check_layout(k, list(buf), list(sym["input_types"]), sym["output_type"],
                                 np.dtype(dtype).itemsize, label)
            got = call_ctypes(getattr(lib, f"pgv_kernel_{k.index}"), k, dtype)
            row = compare(k, lang, prec, got, k.out_fields, alg)
            if lerr:
                row = row._replace(ok=False, message=lerr + "; " + row.message)
            rows[k.name] = row
            if batch_sym(k, lang, RUNNERS[lang].batch_keys):
                got = call_batch(getattr(lib, f"pgv_batch_{k.index}"), k, dtype)
                brow = batch_row(compare(k, lang, prec, got, k.out_fields, alg), k)
                if lerr:
                    brow = brow._replace(ok=False, message=lerr + "; " + brow.message)
                rows[brow.kernel] = brow
            for form in [f for f, e in k.forms.items() if lang in e]:     # the SoA forms
                got = call_ctypes(getattr(lib, f"pgv_{form}_{k.index}"), k, dtype)
                rows[f"{k.name}_{form}"] = compare(k, lang, prec, got, k.out_fields,
                                                   alg)._replace(kernel=f"{k.name}_{form}")
    return rows


def call_batch(fn, k: CheckedKernel, dtype) -> np.ndarray:
    """pgv_batch_<i>(in, elements, tmp, out, n): output i of the batch with sample i's setup
    over all n elements."""
    fn.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_size_t]
    fn.restype = None
    inp = np.ascontiguousarray(k.packed_inputs(), dtype=dtype)
    el = batch_inputs(k, k.batch.element, dtype)
    nout = max(len(k.out_fields), 1)
    tmp = np.full((k.n, nout), np.nan, dtype=dtype)
    out = np.full((k.n, nout), np.nan, dtype=dtype)
    fn(inp.ctypes.data, el.ctypes.data, tmp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :len(k.out_fields)].T.astype(np.float64)


def call_ctypes(fn, k: CheckedKernel, dtype) -> np.ndarray:
    """Call ``pgv_kernel_<i>(in, out, n)`` on the kernel's samples; (fields, n) outputs."""
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
    fn.restype = None
    inp = np.ascontiguousarray(k.packed_inputs(), dtype=dtype)
    if inp.size == 0:
        inp = np.zeros((k.n, 1), dtype=dtype)
    out = np.full((k.n, max(len(k.out_fields), 1)), np.nan, dtype=dtype)
    fn(inp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :len(k.out_fields)].T.astype(np.float64)
