"""Verify stage, C runner: the header alone under strict gcc flags, a ctypes wrapper library
(kernels, struct layouts, batch forms).
"""

from __future__ import annotations

import ctypes
import itertools
import shutil
from pathlib import Path
from typing import Callable

import numpy as np

from pgagen.verify.model import (AlgebraInfo, CheckedKernel, VerifyRow, batch_sym, fail_row,
                                 input_cols, fill_inputs, member, precision)
from pgagen.verify.native import layout_lines, run_native, start_wrapper
from pgagen.verify.runner import RUNNERS, Run, Runner, register_runner
from pgagen.verify.toolchain import Built, Clock, done, run_tool, usable_kernels


C_STRICT_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


def wrapper_source(kernels: list[CheckedKernel], alg: AlgebraInfo, headers: list[str], ctype: str,
                   lang: str = "c", cxx: bool = False) -> str:
    """The ctypes wrapper of a C-family header (valid C99 and C++; ``cxx``: the wrappers
    ``extern "C"``): per kernel ``pgv_layout_<i>``, ``pgv_kernel_<i>``, its batch loop and
    SoA forms, calling the symbols of ``lang`` in the manifest."""
    lines = ["#include <stddef.h>", "#include <stdlib.h>", "#include <string.h>"]
    lines += [f'#include "{h}"' for h in headers]
    lines.append('extern "C" {' if cxx else "")
    for k in kernels:
        sym = k.raw["symbols"][lang]
        types = list(sym["input_types"])
        fn = sym["function"]
        otype = sym["output_type"]
        ki = k.index
        lines.append(f"void pgv_layout_{ki}(size_t *o);")
        lines.append(f"void pgv_layout_{ki}(size_t *o) {{")
        lines += layout_lines(k, alg, types, otype, lambda t: f"sizeof({t})",
                              lambda t, f: f"offsetof({t}, {f})")
        lines.append("}")
        lines += _c_call_source(k, alg, f"pgv_kernel_{ki}", fn, types, otype, ctype)
        lines.append("")
        if batch_sym(k, lang, RUNNERS[lang].batch_keys):
            lines += _c_batch_source(k, alg, types, otype, ctype, lang)
        for form, entry in k.forms.items():
            if lang in entry:
                lines += _c_soa_source(k, alg, form, entry, ctype, lang)
    return "\n".join(lines + (["}"] if cxx else [])) + "\n"


def _c_call_source(k: CheckedKernel, alg: AlgebraInfo, name: str, fn: str, types: list[str],
                   otype: str, ctype: str) -> list[str]:
    """<name>(in, out, n): ``fn`` (the kernel, or a form of its signature) on every sample."""
    lines = [f"void {name}(const {ctype} *in, {ctype} *out, size_t n);"]
    lines.append(f"void {name}(const {ctype} *in, {ctype} *out, size_t n) {{")
    lines.append("    size_t i;")
    lines.append("    for (i = 0; i < n; ++i) {")
    lines.append(f"        const {ctype} *p = in + i * {max(k.in_stride, 1)};")
    lines.append(f"        {ctype} *q = out + i * {len(k.out_fields)};")
    lines.append(f"        {otype} r;")
    fill, args = fill_inputs(k, alg, types, "a", "p")
    lines += fill
    if not k.inputs:
        lines.append("        (void)p;")
    lines.append(f"        r = {fn}({args});")
    for j, b in enumerate(k.out_fields):
        lines.append(f"        q[{j}] = r{member(k.out_kind, alg, b)};")
    lines.append("    }")
    lines.append("}")
    return lines


def _c_soa_source(k: CheckedKernel, alg: AlgebraInfo, form: str, entry: dict, ctype: str,
                  lang: str = "c") -> list[str]:
    """pgv_<form>_<i>(in, out, n), the signature of pgv_kernel_<i>: the samples transposed into
    one array per field, <k>_soa on all n (or, for <k>_batch_soa, per sample i the versor of
    sample i on all n elements, keeping output i), constant outputs from the manifest."""
    ki, stride, nout = k.index, max(k.in_stride, 1), len(k.out_fields)
    if form == "simd":                  # <k>_simd (emit/targets/c_forms): the kernel's signature
        sym = k.raw["symbols"]["c"]
        return _c_call_source(k, alg, f"pgv_simd_{ki}", entry["c"], list(sym["input_types"]),
                              sym["output_type"], ctype) + [""]
    if form == "batch_simd":            # <k>_batch_simd(setup..., X[], out[], n)
        return _c_batch_simd_source(k, alg, entry["c"], ctype)
    if form == "fold_simd":             # <k>_fold_simd(a, b[], n) = a b[0] ... b[n-1]
        return _c_fold_source(k, alg, entry["c"], ctype)
    cols = {}
    for a, inp in enumerate(k.inputs):
        for j, b in enumerate(inp.fields):
            cols[f"{inp.name}.{b}"] = sum(len(x.fields) for x in k.inputs[:a]) + j
    streams, outs = list(entry["inputs"]), list(entry["outputs"])
    consts = dict(c.split(" = ") for c in entry.get("constants") or [])
    nbuf = len(streams) + len(outs)
    lines = [f"void pgv_{form}_{ki}(const {ctype} *in, {ctype} *out, size_t n);",
             f"void pgv_{form}_{ki}(const {ctype} *in, {ctype} *out, size_t n) {{",
             f"    {ctype} *buf = ({ctype} *)malloc(sizeof *buf * n * {max(nbuf, 1)} + 1);",
             "    size_t i;",
             "    if (!buf) return;",
             "    for (i = 0; i < n; ++i) {"]
    for s_i, name in enumerate(streams):
        lines.append(f"        buf[{s_i} * n + i] = in[i * {stride} + {cols[name]}];")
    lines.append("    }")
    ptrs = [f"buf + {s_i} * n" for s_i in range(len(streams))]
    optrs = [f"buf + {len(streams) + o} * n" for o in range(len(outs))]
    if form == "batch_soa":
        (vname,) = entry["by_value"]
        a = [i.name for i in k.inputs].index(vname)
        types = list(k.raw["symbols"][lang]["input_types"])
        lines += ["    for (i = 0; i < n; ++i) {",
                  f"        {types[a]} v;"]
        for b in k.inputs[a].fields:
            lines.append(f"        v.{alg.field(b)} = in[i * {stride} + {cols[f'{vname}.{b}']}];")
        lines.append(f"        {entry[lang]}({', '.join(['v', 'n'] + ptrs + optrs)});")
        for o, b in enumerate(outs):
            lines.append(f"        out[i * {nout} + {k.out_fields.index(b)}] = "
                         f"buf[{len(streams) + o} * n + i];")
    else:
        lines.append(f"    {entry[lang]}({', '.join(['n'] + ptrs + optrs)});")
        lines.append("    for (i = 0; i < n; ++i) {")
        for o, b in enumerate(outs):
            lines.append(f"        out[i * {nout} + {k.out_fields.index(b)}] = "
                         f"buf[{len(streams) + o} * n + i];")
    for b, c in consts.items():
        lines.append(f"        out[i * {nout} + {k.out_fields.index(b)}] = ({ctype})({c});")
    lines += ["    }", "    free(buf);", "}", ""]
    return lines


def _c_batch_simd_source(k: CheckedKernel, alg: AlgebraInfo, fn: str, ctype: str) -> list[str]:
    """pgv_batch_simd_<i>(in, out, n): per sample i, ``fn`` (an AoS batch of the batch split's
    signature) with sample i's setup inputs on every sample's element, keeping result i; the
    last sample's result comes from the run on elements 1..n-1, where it is the odd tail."""
    sym = k.raw["symbols"]["c"]
    types, otype = list(sym["input_types"]), sym["output_type"]
    (e,) = k.batch.element
    ki, stride = k.index, max(k.in_stride, 1)
    fill, _ = fill_inputs(k, alg, types, "a", "p", "        ")
    setup = ", ".join(f"a{a}" for a in k.batch.setup)
    lines = [f"void pgv_batch_simd_{ki}(const {ctype} *in, {ctype} *out, size_t n);",
             f"void pgv_batch_simd_{ki}(const {ctype} *in, {ctype} *out, size_t n) {{",
             "    size_t i;",
             f"    {types[e]} *el = malloc(sizeof *el * n + 1);",
             f"    {otype} *res = malloc(sizeof *res * n + 1);",
             "    if (!el || !res) { free(el); free(res); return; }",
             "    for (i = 0; i < n; ++i) {",
             f"        const {ctype} *p = in + i * {stride};", *fill, f"        el[i] = a{e};",
             *[f"        (void)a{a};" for a in k.batch.setup], "    }",
             "    for (i = 0; i < n; ++i) {",
             f"        const {ctype} *p = in + i * {stride};",
             f"        {ctype} *q = out + i * {len(k.out_fields)};",
             f"        {otype} r;", *fill, f"        (void)a{e};",
             f"        if (i + 1 < n || n == 1) {{ {fn}({setup}, el, res, n); r = res[i]; }}",
             f"        else {{ {fn}({setup}, el + 1, res, n - 1); r = res[n - 2]; }}"]
    lines += [f"        q[{j}] = r{member(k.out_kind, alg, b)};"
              for j, b in enumerate(k.out_fields)]
    return lines + ["    }", "    free(el);", "    free(res);", "}", ""]


def _c_fold_source(k: CheckedKernel, alg: AlgebraInfo, fn: str, ctype: str) -> list[str]:
    """pgv_fold_simd_<i>(in, out, n): per sample, ``fn(a, {1, b, 1}, 3)`` = a 1 b 1 (the
    identity is exact), so that a, a b and the result all go round the carried vectors."""
    sym = k.raw["symbols"]["c"]
    types, otype = list(sym["input_types"]), sym["output_type"]
    fill, _ = fill_inputs(k, alg, types, "a", "p", "        ")
    one = "".join(f"        b2[{j}]{member(k.inputs[1].kind, alg, '1')} = 1;" for j in (0, 2)) \
        if "1" in k.inputs[1].fields else ""
    lines = [f"void pgv_fold_simd_{k.index}(const {ctype} *in, {ctype} *out, size_t n);",
             f"void pgv_fold_simd_{k.index}(const {ctype} *in, {ctype} *out, size_t n) {{",
             "    size_t i;", "    for (i = 0; i < n; ++i) {",
             f"        const {ctype} *p = in + i * {max(k.in_stride, 1)};",
             f"        {ctype} *q = out + i * {len(k.out_fields)};",
             f"        {types[1]} b2[3];", f"        {otype} r;", *fill,
             "        memset(b2, 0, sizeof b2);", f"        b2[{1 if one else 0}] = a1;", one,
             f"        r = {fn}(a0, b2, {3 if one else 1});"]
    lines += [f"        q[{j}] = r{member(k.out_kind, alg, b)};"
              for j, b in enumerate(k.out_fields)]
    return lines + ["    }", "}", ""]


def _c_batch_source(k: CheckedKernel, alg: AlgebraInfo, types: list[str], otype: str,
                    ctype: str, lang: str = "c") -> list[str]:
    """pgv_batch_<i>: per sample i, <k>_batch(setup of sample i, all n elements) into tmp,
    keeping output i; pgv_setup_<i>: the setup struct's fields per sample."""
    sym, bt, ki = k.batch.sym(lang), k.batch, k.index
    cols = input_cols(k)
    stride, nout = max(k.in_stride, 1), len(k.out_fields)
    fields = list(bt.raw.get("setup_fields") or [])

    def setup_args(indent: str) -> list[str]:
        out = [f"{indent}const {ctype} *p = in + i * {stride};"]
        for a in bt.setup:
            out.append(f"{indent}{types[a]} a{a};")
            for j, b in enumerate(k.inputs[a].fields):
                out.append(f"{indent}a{a}.{alg.field(b)} = p[{cols[a] + j}];")
        return out

    sargs = [f"a{a}" for a in bt.setup]
    eargs, off = [], 0
    for a in bt.element:
        eargs.append(f"(const {types[a]} *)(el + n * {off})")
        off += len(k.inputs[a].fields)
    lines = [f"void pgv_batch_{ki}(const {ctype} *in, const {ctype} *el, {ctype} *tmp, "
             f"{ctype} *out, size_t n);",
             f"void pgv_batch_{ki}(const {ctype} *in, const {ctype} *el, {ctype} *tmp, "
             f"{ctype} *out, size_t n) {{",
             "    size_t i, j;",
             "    for (i = 0; i < n; ++i) {"]
    lines += setup_args("        ")
    lines.append(f"        {sym['batch']}({', '.join(sargs + eargs)}, ({otype} *)tmp, n);")
    lines.append(f"        for (j = 0; j < {nout}; ++j) out[i * {nout} + j] = "
                 f"tmp[i * {nout} + j];")
    lines += ["    }", "}",
              f"void pgv_setup_{ki}(const {ctype} *in, {ctype} *out, size_t n);",
              f"void pgv_setup_{ki}(const {ctype} *in, {ctype} *out, size_t n) {{",
              "    size_t i;", "    for (i = 0; i < n; ++i) {"]
    lines += setup_args("        ")
    lines.append(f"        {sym['setup_type']} s = {sym['setup']}({', '.join(sargs)});")
    lines += [f"        out[i * {max(len(fields), 1)} + {j}] = s.{f};"
              for j, f in enumerate(fields)]
    if not fields:
        lines.append("        (void)s;")
    lines += ["    }", "}", ""]
    return lines


def start_c(pool, folder: Path, manifest: dict, kernels: list[CheckedKernel], alg: AlgebraInfo,
            tmp: Path, clock: Clock) -> Callable[[], Built]:
    """Start the C builds (the header alone, the wrapper library) in ``pool``; returns the
    function that waits for them."""
    lang = "c"
    ctype = "float" if precision(manifest) == "float" else "double"
    gcc = shutil.which("gcc")
    if gcc is None:
        return done(Built({k.name: fail_row(k, lang, "toolchain missing: gcc not found")
                             for k in kernels}, []))
    rows, usable = usable_kernels(kernels, "c", "C", lang)
    headers = list(dict.fromkeys(
        [manifest["files"]["c"]] + [k.raw["symbols"]["c"].get("header") or manifest["files"]["c"]
                                    for k in usable]
        + [manifest["files"][f] for f in ("c_soa", "c_simd") if manifest["files"].get(f)]))
    for h in headers:
        if not (folder / h).is_file():
            msg = f"C header {h} missing"
            return done(Built({k.name: rows.get(k.name) or fail_row(k, lang, msg)
                                 for k in kernels}, []))
    # 1. the header alone, strict flags
    check = tmp / "c_check.c"
    check.write_text("".join(f'#include "{h}"\n' for h in headers)
                     + "int pgv_dummy(void);\nint pgv_dummy(void) { return 0; }\n")
    header_job = pool.submit(run_tool, [gcc, *C_STRICT_FLAGS, "-fsyntax-only", "-I", str(folder),
                                    str(check)], clock=clock)
    # 2. the wrapper, one shared library (at the same time)
    counter = itertools.count()
    lib = tmp / "libpgv_c.so"

    def command(ks: list[CheckedKernel], syntax_only: bool) -> list[str]:
        src = tmp / f"c_wrap_{next(counter)}.c"
        src.write_text(wrapper_source(ks, alg, headers, ctype))
        cmd = [gcc, *C_STRICT_FLAGS, "-O1", "-I", str(folder), str(src)]
        return cmd + (["-fsyntax-only"] if syntax_only
                      else ["-shared", "-fPIC", "-o", str(lib), "-lm"])

    return start_wrapper(pool, lang, kernels, rows, usable, header_job,
                          "header fails gcc " + " ".join(C_STRICT_FLAGS) + ": ", command, tmp,
                          lib, clock)


def c_setup_fields(lib_path, k: CheckedKernel, dtype, rounded: dict) -> np.ndarray:
    """(fields, n) setup struct fields from the C wrapper's pgv_setup_<i>."""
    fn = getattr(ctypes.CDLL(str(lib_path)), f"pgv_setup_{k.index}")
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
    fn.restype = None
    cols = [rounded[i.name][b] for i in k.inputs for b in i.fields]
    inp = np.ascontiguousarray(np.stack(cols, axis=1) if cols else np.zeros((k.n, 1)),
                               dtype=dtype)
    nf = len(k.batch.raw.get("setup_fields") or [])
    out = np.full((k.n, max(nf, 1)), np.nan, dtype=dtype)
    fn(inp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :nf].T.astype(np.float64)


def _start(pool, run: Run, kernels: list[CheckedKernel], tmp: Path) -> Callable[[], Built]:
    """The C builds of this run (:func:`start_c`)."""
    return start_c(pool, run.folder, run.manifest, kernels, run.alg, tmp, run.clock)


def _check(run: Run, kernels: list[CheckedKernel], built: Built, gl) -> dict:
    """The C wrapper library called on the samples."""
    return run_native("c", "C", precision(run.manifest), built, kernels, run.alg, run.clock)


RUNNER = register_runner(Runner("c", "c", _check, _start, start_rank=1, run_rank=4,
                                batch=True,
                                batch_keys=("setup", "batch", "setup_type")))
