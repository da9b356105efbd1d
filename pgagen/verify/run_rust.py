"""Verify stage, Rust runner: the file alone as a crate (``rustc --crate-type rlib``), a cdylib
wrapper crate that includes it (kernels, ``offset_of!`` layouts, batch forms).
"""

from __future__ import annotations

import itertools
import shutil
from pathlib import Path
from typing import Callable

from pgagen.verify.model import (AlgebraInfo, CheckedKernel, batch_sym, fail_row, input_cols,
                                 member, plain,
                                 precision)
from pgagen.verify.native import layout_len, layout_lines, run_native, start_wrapper
from pgagen.verify.runner import Run, Runner, register_runner
from pgagen.verify.toolchain import Built, Clock, done, run_tool, usable_kernels


def _rust_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _rust_source(kernels: list[CheckedKernel], alg: AlgebraInfo, path: Path, rtype: str) -> str:
    lines = ["#![allow(non_snake_case, non_camel_case_types, unused, dead_code, "
             "unused_attributes, clippy::all)]",
             f"#[path = {_rust_str(str(path))}]",
             "mod kernels;", ""]
    for k in kernels:
        sym = k.raw["symbols"]["rust"]
        types = [t if plain(i.kind) else f"kernels::{t}"
                 for t, i in zip(sym["input_types"], k.inputs)]
        otype = sym["output_type"] if plain(k.out_kind) else f"kernels::{sym['output_type']}"
        ki = k.index
        lines.append("#[no_mangle]")
        lines.append(f"pub unsafe extern \"C\" fn pgv_layout_{ki}(o: *mut usize) {{")
        lines.append(f"    let o = core::slice::from_raw_parts_mut(o, {layout_len(k)});")
        lines += layout_lines(k, alg, types, otype, lambda t: f"core::mem::size_of::<{t}>()",
                              lambda t, f: f"core::mem::offset_of!({t}, {f})")
        lines.append("}")
        lines += _rust_call_source(k, alg, types, otype, rtype, f"pgv_kernel_{ki}",
                                   sym["function"])
        if batch_sym(k, "rust", RUNNER.batch_keys):
            lines += _rust_batch_source(k, alg, types, otype, rtype)
        for form, entry in k.forms.items():
            if "rust" in entry and form == "simd":  # <k>_simd: the kernel's signature
                lines += _rust_call_source(k, alg, types, otype, rtype, f"pgv_simd_{ki}",
                                           entry["rust"])
            elif "rust" in entry:
                lines += _rust_soa_source(k, alg, form, entry, types, rtype)
    return "\n".join(lines) + "\n"


def _rust_call_source(k: CheckedKernel, alg: AlgebraInfo, types: list[str], otype: str, rtype: str,
                      wrapper: str, function: str) -> list[str]:
    """wrapper(in, out, n): ``kernels::function`` on every sample (the kernel's signature)."""
    stride, nout = max(k.in_stride, 1), len(k.out_fields)
    lines = ["#[no_mangle]",
             f"pub unsafe extern \"C\" fn {wrapper}(inp: *const {rtype}, "
             f"out: *mut {rtype}, n: usize) {{",
             "    for i in 0..n {",
             # raw pointers, not bounds-checked slices: a third less rustc time; the buffers
             # are (n, stride) and (n, max(nout, 1)) arrays allocated by call_ctypes
             f"        let p = inp.add(i * {stride});"]
    col = 0
    for a, (t, inp) in enumerate(zip(types, k.inputs)):
        parts = []
        for b in inp.fields:
            parts.append(f"{alg.field(b)}: *p.add({col})")
            col += 1
        if plain(inp.kind):
            lines.append(f"        let a{a}: {t} = *p.add({col - 1});")
        else:
            lines.append(f"        let a{a} = {t} {{ {', '.join(parts)} }};")
    args = ", ".join(f"a{a}" for a in range(len(k.inputs)))
    lines.append(f"        let r: {otype} = kernels::{function}({args});")
    lines.append(f"        let q = out.add(i * {nout});")
    for j, b in enumerate(k.out_fields):
        lines.append(f"        *q.add({j}) = r{member(k.out_kind, alg, b)};")
    return lines + ["    }", "}", ""]


def _rust_soa_source(k: CheckedKernel, alg: AlgebraInfo, form: str, entry: dict, types: list[str],
                     rtype: str) -> list[str]:
    """pgv_<form>_<i>(in, out, n) as run_c's: the samples as one slice per field, then
    <k>_soa on all n, or per sample i <k>_batch_soa with sample i's versor (output i kept)."""
    ki, stride, nout = k.index, max(k.in_stride, 1), len(k.out_fields)
    cols = {f"{i.name}.{b}": sum(len(x.fields) for x in k.inputs[:a]) + j
            for a, i in enumerate(k.inputs) for j, b in enumerate(i.fields)}
    streams, outs = list(entry["inputs"]), list(entry["outputs"])
    consts = dict(c.split(" = ") for c in entry.get("constants") or [])
    ns = len(streams)
    lines = ["#[no_mangle]",
             f"pub unsafe extern \"C\" fn pgv_{form}_{ki}(inp: *const {rtype}, "
             f"out: *mut {rtype}, n: usize) {{",
             f"    let mut buf = vec![0.0 as {rtype}; n * {ns + len(outs)}];",
             "    for i in 0..n {"]
    lines += [f"        buf[{s} * n + i] = *inp.add(i * {stride} + {cols[name]});"
              for s, name in enumerate(streams)]
    lines.append("    }")
    per_sample = form == "batch_soa"
    if per_sample:
        (vname,) = entry["by_value"]
        a = [i.name for i in k.inputs].index(vname)
        parts = ", ".join(f"{alg.field(b)}: *inp.add(i * {stride} + {cols[f'{vname}.{b}']})"
                          for b in k.inputs[a].fields)
        lines += ["    for i in 0..n {", f"        let v = {types[a]} {{ {parts} }};"]
    ind = "        " if per_sample else "    "
    lines += [f"{ind}{{", f"{ind}    let (ins, outs) = buf.split_at_mut({ns} * n);",
              f"{ind}    let mut it = outs.chunks_mut(n);"]
    args = (["v"] if per_sample else []) + [f"&ins[{s} * n..{s + 1} * n]" for s in range(ns)]
    for o in range(len(outs)):
        lines.append(f"{ind}    let o{o} = it.next().unwrap();")
        args.append(f"o{o}")
    lines += [f"{ind}    kernels::{entry['rust']}({', '.join(args)});", f"{ind}}}"]
    if not per_sample:
        lines.append("    for i in 0..n {")
    for o, b in enumerate(outs):
        lines.append(f"        *out.add(i * {nout} + {k.out_fields.index(b)}) = "
                     f"buf[{ns + o} * n + i];")
    for b, c in consts.items():
        lines.append(f"        *out.add(i * {nout} + {k.out_fields.index(b)}) = "
                     f"{float(c)!r} as {rtype};")
    lines += ["    }", "}", ""]
    return lines


def _rust_batch_source(k: CheckedKernel, alg: AlgebraInfo, types: list[str], otype: str,
                       rtype: str) -> list[str]:
    """pgv_batch_<i>: as the C one, through <k>_batch(setup..., &[Elem], &mut [Out])."""
    sym, bt, ki = k.batch.sym("rust"), k.batch, k.index
    cols = input_cols(k)
    stride, nout = max(k.in_stride, 1), len(k.out_fields)
    lines = ["#[no_mangle]",
             f"pub unsafe extern \"C\" fn pgv_batch_{ki}(inp: *const {rtype}, el: *const "
             f"{rtype}, tmp: *mut {rtype}, out: *mut {rtype}, n: usize) {{"]
    eargs, off = [], 0
    for a in bt.element:
        lines.append(f"    let e{a}: &[{types[a]}] = core::slice::from_raw_parts("
                     f"el.add(n * {off}) as *const {types[a]}, n);")
        eargs.append(f"e{a}")
        off += len(k.inputs[a].fields)
    lines.append(f"    let t: &mut [{otype}] = core::slice::from_raw_parts_mut("
                 f"tmp as *mut {otype}, n);")
    lines.append("    for i in 0..n {")
    lines.append(f"        let p = inp.add(i * {stride});")
    for a in bt.setup:
        parts = [f"{alg.field(b)}: *p.add({cols[a] + j})"
                 for j, b in enumerate(k.inputs[a].fields)]
        lines.append(f"        let a{a} = {types[a]} {{ {', '.join(parts)} }};")
    args = [f"a{a}" for a in bt.setup] + eargs + ["&mut t[..]"]
    lines.append(f"        kernels::{sym['batch']}({', '.join(args)});")
    lines.append(f"        let q = out.add(i * {nout});")
    for j, b in enumerate(k.out_fields):
        lines.append(f"        *q.add({j}) = t[i].{alg.field(b)};")
    lines += ["    }", "}", ""]
    return lines


def start_rust(pool, folder: Path, manifest: dict, kernels: list[CheckedKernel], alg: AlgebraInfo,
               tmp: Path, clock: Clock) -> Callable[[], Built]:
    """Start the Rust builds (the file as a crate, the wrapper cdylib) in ``pool``; returns
    the function that waits for them."""
    lang = "rust"
    rtype = "f32" if precision(manifest) == "float" else "f64"
    rustc = shutil.which("rustc")
    if rustc is None:
        return done(Built({k.name: fail_row(k, lang, "toolchain missing: rustc not found")
                             for k in kernels}, []))
    path = (folder / manifest["files"]["rust"]).resolve()
    if not path.is_file():
        return done(Built({k.name: fail_row(k, lang, f"Rust file {manifest['files']['rust']} "
                                                    f"missing") for k in kernels}, []))

    def other_file(k, sym):
        if sym.get("file") and (folder / sym["file"]).resolve() != path:
            return f"Rust symbol file {sym['file']} is not files.rust"
        return None

    rows, usable = usable_kernels(kernels, "rust", "Rust", lang, other_file)
    # 1. the file on its own as a crate
    check_job = pool.submit(run_tool, [rustc, "--crate-type", "rlib", "--edition", "2021",
                                   "--crate-name", "pgv_check", "-o",
                                   str(tmp / "libpgv_check.rlib"), str(path)], clock=clock)
    # 2. the wrapper cdylib (at the same time)
    counter = itertools.count()
    lib = tmp / "libpgv_rust.so"

    def command(ks: list[CheckedKernel], check_only: bool) -> list[str]:
        i = next(counter)
        src = tmp / f"rust_wrap_{i}.rs"
        src.write_text(_rust_source(ks, alg, path, rtype))
        if check_only:
            return [rustc, "--crate-type", "rlib", "--edition", "2021", "--crate-name",
                    f"pgv_w{i}", "--emit=metadata", "-o", str(tmp / f"pgv_w{i}.rmeta"), str(src)]
        return [rustc, "--crate-type", "cdylib", "--edition", "2021", "-C", "opt-level=1",
                "--crate-name", "pgv_rust", "-o", str(lib), str(src)]

    return start_wrapper(pool, lang, kernels, rows, usable, check_job,
                          "does not compile as a crate (rustc --crate-type rlib): ", command,
                          tmp, lib, clock)


def _start(pool, run: Run, kernels: list[CheckedKernel], tmp: Path) -> Callable[[], Built]:
    """The Rust builds of this run (:func:`start_rust`)."""
    return start_rust(pool, run.folder, run.manifest, kernels, run.alg, tmp, run.clock)


def _check(run: Run, kernels: list[CheckedKernel], built: Built, gl) -> dict:
    """The Rust wrapper library called on the samples."""
    return run_native("rust", "Rust", precision(run.manifest), built, kernels, run.alg,
                      run.clock)


RUNNER = register_runner(Runner("rust", "rust", _check, _start, start_rank=0, run_rank=5,
                                batch=True,
                                batch_keys=("batch",)))
