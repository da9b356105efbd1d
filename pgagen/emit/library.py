"""Emit: kernels -> C, Rust, GLSL and Python sources and manifest.json (DESIGN.md §7).

The sources are rendered from the jinja2 templates in the top-level ``templates/`` folder;
the printers of :mod:`pgagen.emit.printers` turn each program statement into source text.
Writing (owned folders, atomic replacement) is :mod:`pgagen.emit.writer`, the names
policy :mod:`pgagen.frontend.names`.  Output is deterministic (sorted, no timestamps).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import jinja2

from pgagen import __version__
from pgagen.frontend.names import symbol
from pgagen.emit.printers import PRINTERS
from pgagen.emit.writer import write_atomically  # noqa: F401  (re-export)
from pgagen.optimize.kernel import Kernel
from pgagen.optimize.program import format_ops

LANGS = ("c", "rust", "glsl", "python")
SCALARS = ("float", "double")
DOUBLE_GLSL_CALLS = {"sqrt", "abs"}


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    """One environment per process: it keeps the compiled templates (50 ms each render
    otherwise; it still reloads a template whose file changed)."""
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir())),
                              trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                              undefined=jinja2.StrictUndefined, autoescape=False)


def template_dir() -> Path:
    """The jinja2 templates: package data ``pgagen.templates`` in an installed wheel, the
    top-level ``templates/`` of a checkout (editable install)."""
    pkg = Path(__file__).resolve().parent.parent
    for here in (pkg / "templates", pkg.parent / "templates"):
        if here.is_dir():
            return here
    raise RuntimeError(f"templates folder not found at {pkg / 'templates'}")


def field_name(blade: str) -> str:
    return "s" if blade == "1" else blade


def camel(name: str) -> str:
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)


@dataclass
class StructType:
    key: str              # kind name, or kernel name + '_out'
    fields: list[str]     # blade names
    doc: str


def _types(kernels: list[Kernel]) -> dict[str, StructType]:
    types: dict[str, StructType] = {}
    for k in kernels:
        for inp in k.ctx.inputs.values():
            types.setdefault(inp.kind, StructType(inp.kind, inp.fields,
                                                  f"{inp.kind}: {', '.join(inp.fields)}"))
        key = k.out_kind or f"{k.spec.name}_out"
        fields = [b.name for b in k.out_fields]
        types.setdefault(key, StructType(key, fields, f"{key}: {', '.join(fields)}"))
    return dict(sorted(types.items()))


def _ops_text(ops: dict[str, int]) -> str:
    return ", ".join(f"{v} {k}" for k, v in ops.items() if v)


def _body(kernel: Kernel, lang: str, scalar: str, tname, py_index, prefix: str) -> tuple[list[str], bool]:
    """Statements of the kernel's program in one language; returns (lines, uses_math)."""
    prog = kernel.program
    ctx = kernel.ctx

    def var_ref(i: int) -> str:
        v = prog.ctx.vars[i]            # the program's variables (with extracted kernels)
        if v.input is not None:
            if lang == "python":
                return f"{v.input}[{py_index[v.input][v.blade]}]"
            return f"{v.input}.{field_name(v.blade)}"
        return f"_d{i}"

    printer = PRINTERS[lang](scalar, var_ref, lambda k: f"_t{k}", lambda i: f"_d{i}")
    decl = {"c": f"const {scalar} ", "rust": "let ", "glsl": f"{tname} ", "python": ""}[lang]
    end = "" if lang == "python" else ";"
    lines: list[str] = []
    defs = dict(prog.defs)
    outputs = dict(prog.outputs)
    out_exprs: dict[str, str] = {}
    for kind, key in prog.schedule:
        if kind == "temp":
            lines.append(f"{decl}_t{key} = {printer.expr(prog.temps[key])}{end}")
        elif kind == "def":
            lines.append(f"{decl}_d{key} = {printer.expr(defs[key])}{end}")
        else:
            out_exprs[key] = printer.expr(outputs[key])
    zero = printer.literal(0)
    uses = prog.used_inputs()
    if lang == "c":
        for name in ctx.inputs:
            if name not in uses:
                lines.insert(0, f"(void){name};")
        ctype = kernel_out_c(kernel, prefix)
        lines.append(f"{ctype} r;")
        for b in kernel.out_fields:
            lines.append(f"r.{field_name(b.name)} = {out_exprs.get(b.name, zero)};")
        lines.append("return r;")
    elif lang == "rust":
        for name in ctx.inputs:
            if name not in uses:
                lines.insert(0, f"let _ = {name};")
        fields = ", ".join(f"{field_name(b.name)}: {out_exprs.get(b.name, zero)}"
                           for b in kernel.out_fields)
        lines.append(f"{camel(kernel_out_key(kernel))} {{ {fields} }}")
    elif lang == "glsl":
        args = ", ".join(out_exprs.get(b.name, zero) for b in kernel.out_fields)
        lines.append(f"return {kernel_out_c(kernel, prefix)}({args});")
    else:
        lines.append(f"return _out({', '.join(out_exprs[b.name] for b in kernel.out_blades)})")
        if prog.divides():
            # IEEE semantics (inf/nan, not ZeroDivisionError) as in C, Rust and GLSL
            lines = [f"{name} = _ieee({name})" for name in ctx.inputs] + \
                ["with _np.errstate(divide='ignore', invalid='ignore'):"] + \
                ["    " + line for line in lines]
    return lines, not prog.uses_only(set())


def kernel_out_key(kernel: Kernel) -> str:
    return kernel.out_kind or f"{kernel.spec.name}_out"


def kernel_out_c(kernel: Kernel, prefix: str) -> str:
    return f"{prefix}_{kernel_out_key(kernel)}"


def _batch_parts(bk) -> tuple[Kernel, Kernel]:
    """The setup and apply functions of a batch kernel, as kernels the templates can print."""
    from dataclasses import replace

    from pgagen.core.algebra import Blade
    from pgagen.derive.evaluate import Derivation

    k = bk.kernel
    sctx = replace(bk.setup_ctx, inputs={n: bk.setup_ctx.inputs[n] for n in bk.setup_inputs})
    fields = [Blade(f, -1 - i, 1) for i, f in enumerate(bk.fields)]
    setup = Kernel(replace(k.spec, name=f"{k.spec.name}_setup",
                           expr=f"setup of {k.spec.expr}"),
                   Derivation(sctx, None, None), bk.setup, fields, f"{k.spec.name}_coefs",
                   fields, bk.setup_ops, bk.setup_ops, k.strategy)
    apply = Kernel(replace(k.spec, name=f"{k.spec.name}_apply",
                           expr=f"per-element part of {k.spec.expr}"),
                   Derivation(bk.apply_ctx, None, None), bk.apply, k.out_blades, k.out_kind,
                   k.out_fields, bk.apply_ops, bk.apply_ops, k.strategy)
    return setup, apply


def _loop_row(bk, prefix: str) -> dict:
    """The array loop of a batch kernel: setup once, apply per element (C, Rust, Python).

    C:    void <prefix>_<k>_batch(<setup inputs>, const <elem> *X, <out> *out, size_t n)
    Rust: pub fn <k>_batch(<setup inputs>, X: &[Elem], out: &mut [Out])
    Python: <k>_batch(<setup inputs>, X) with X's coefficients as arrays.
    Arrays are plain arrays of the element / output structs (array of structs)."""
    k = bk.kernel
    name = k.spec.name
    sins = [bk.setup_ctx.inputs[n] for n in bk.setup_inputs]
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    out_c, out_r = kernel_out_c(k, prefix), camel(kernel_out_key(k))
    sargs = ", ".join(i.name for i in sins)
    c_params = ", ".join([f"{prefix}_{i.kind} {i.name}" for i in sins]
                         + [f"const {prefix}_{i.kind} *{i.name}" for i in eins]
                         + [f"{out_c} *out", "size_t n"])
    c_body = [f"const {prefix}_{name}_coefs S = {prefix}_{name}_setup({sargs});",
              "size_t i;",
              "for (i = 0; i < n; ++i) {",
              f"    out[i] = {prefix}_{name}_apply(S, "
              f"{', '.join(f'{i.name}[i]' for i in eins)});", "}"]
    r_params = ", ".join([f"{i.name}: {camel(i.kind)}" for i in sins]
                         + [f"{i.name}: &[{camel(i.kind)}]" for i in eins]
                         + [f"out: &mut [{out_r}]"])
    zipped = "out.iter_mut()" + "".join(f".zip({i.name}.iter())" for i in eins)
    pattern = "o"
    for i in eins:
        pattern = f"({pattern}, {i.name.lower()}_i)"
    r_body = [f"let S = {name}_setup({sargs});",
              f"for {pattern} in {zipped} {{",
              f"    *o = {name}_apply(S, {', '.join(f'*{i.name.lower()}_i' for i in eins)});",
              "}"]
    py_body = [f"S = {name}_setup({sargs})",
               f"return {name}_apply(S, {', '.join(i.name for i in eins)})"]
    return {"doc": f"{name}_batch: {name} over arrays of {', '.join(i.name for i in eins)} "
                   f"(setup once, then {_ops_text(bk.apply_ops)} per element)",
            "ops_text": f"setup {_ops_text(bk.setup_ops)}; per element "
                        f"{_ops_text(bk.apply_ops)}",
            "c_name": f"{prefix}_{name}_batch", "rust_name": f"{name}_batch",
            "py_name": f"{name}_batch", "c_out": "void", "rust_out": "()",
            "c_params": c_params, "rust_params": r_params,
            "py_params": ", ".join(i.name for i in sins + eins),
            "c_body": c_body, "rust_body": r_body, "py_body": py_body, "c_math": False,
            "glsl": False, "double_ok": False, "inline": True}


def render_library(kernels: list[Kernel], prefix: str, langs: list[str], scalar: str,
                   command: str, batches: list | None = None) -> dict[str, str]:
    """File name -> text for every requested language plus manifest.json."""
    batches = batches or []
    if not kernels:
        raise ValueError("no kernels to emit")
    for lang in langs:
        if lang not in LANGS:
            raise ValueError(f"unknown language '{lang}' (known: {', '.join(LANGS)})")
    if scalar not in SCALARS:
        raise ValueError(f"unknown scalar type '{scalar}' (use float or double)")
    names = [k.spec.name for k in kernels]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ValueError(f"duplicate kernel name(s): {', '.join(sorted(dup))}")
    dims = {k.spec.dim for k in kernels}
    profiles = {k.spec.profile for k in kernels}
    if len(dims) != 1 or len(profiles) != 1:
        raise ValueError("all kernels of one library must share dimension and profile")
    dim, profile = dims.pop(), profiles.pop()
    alg = kernels[0].ctx.alg
    env = _environment()
    parts = [part for bk in batches for part in _batch_parts(bk)]
    types = _types(kernels + parts)
    type_rows = [{"c_name": f"{prefix}_{t.key}", "rust_name": camel(t.key), "doc": t.doc,
                  "fields": [field_name(f) for f in t.fields]} for t in types.values()]
    common = {"title": f"{prefix}: PGA kernels for R({dim},0,1)", "version": __version__,
              "command": command, "dim": dim, "profile": profile, "types": type_rows}
    files: dict[str, str] = {}
    rust_scalar = "f32" if scalar == "float" else "f64"
    krows = []
    for k in kernels + parts:
        inputs = list(k.ctx.inputs.values())
        py_index = {i.name: {b: n for n, b in enumerate(i.blades)} for i in inputs}
        row = {"doc": f"{k.spec.name} = {k.spec.expr}" + (
                   f"  [assuming {', '.join(f'{n}:{w}' for n, w in k.spec.assumptions)}]"
                   if k.spec.assumptions else ""),
               "ops_text": _ops_text(k.ops),
               "c_name": f"{prefix}_{k.spec.name}", "rust_name": symbol("rust", k.spec.name),
               "py_name": symbol("python", k.spec.name), "c_out": kernel_out_c(k, prefix),
               "rust_out": camel(kernel_out_key(k)),
               "c_params": ", ".join(f"{prefix}_{i.kind} {i.name}" for i in inputs),
               "glsl_params": ", ".join(f"{prefix}_{i.kind} {i.name}" for i in inputs),
               "rust_params": ", ".join(f"{i.name}: {camel(i.kind)}" for i in inputs),
               "py_params": ", ".join(i.name for i in inputs),
               "double_ok": k.program.uses_only(DOUBLE_GLSL_CALLS), "glsl": True}
        row["c_body"], row["c_math"] = _body(k, "c", scalar, scalar, py_index, prefix)
        row["rust_body"], _ = _body(k, "rust", scalar, scalar, py_index, prefix)
        row["glsl_body"], _ = _body(k, "glsl", "float", "float", py_index, prefix)
        row["glsl_double_body"], _ = _body(k, "glsl", "double", "double", py_index, prefix)
        row["py_body"], _ = _body(k, "python", "double", "double", py_index, prefix)
        krows.append(row)
    loops = [_loop_row(bk, prefix) for bk in batches]
    file_names = {}
    if "c" in langs:
        file_names["c"] = f"{prefix}.h"
        files[file_names["c"]] = env.get_template("c/header.h.j2").render(
            **common, scalar=scalar, guard=f"{prefix.upper()}_H",
            needs_math=any(r["c_math"] for r in krows), needs_size=bool(loops),
            kernels=krows + loops)
    if "rust" in langs:
        file_names["rust"] = f"{prefix}.rs"
        files[file_names["rust"]] = env.get_template("rust/lib.rs.j2").render(
            **common, rust_scalar=rust_scalar, kernels=krows + loops)
    if "glsl" in langs:
        tpl = env.get_template("glsl/lib.glsl.j2")
        file_names["glsl"] = f"{prefix}.glsl"
        files[file_names["glsl"]] = tpl.render(**common, glsl_scalar="float",
                                               target="#version 430", kernels=krows)
        drows = [dict(r, glsl_body=r["glsl_double_body"]) for r in krows if r["double_ok"]]
        file_names["glsl_double"] = f"{prefix}_double.glsl" if drows else None
        if drows:
            files[f"{prefix}_double.glsl"] = tpl.render(**common, glsl_scalar="double",
                                                        target="#version 430", kernels=drows)
        file_names["glsl_es"] = f"{prefix}_es.glsl"
        files[file_names["glsl_es"]] = tpl.render(
            **common, glsl_scalar="float",
            target="#version 310 es, with precision highp float", kernels=krows)
        for bk in batches:
            comp = f"{prefix}_{bk.name}_batch.comp"
            files[comp] = _compute_shader(bk, prefix, files[file_names["glsl"]])
            file_names.setdefault("glsl_batch", {})[bk.name] = comp
    if "python" in langs:
        file_names["python"] = f"{prefix}.py"
        files[file_names["python"]] = env.get_template("python/module.py.j2").render(
            **common, kernels=krows + loops)
    files["KERNELS.md"] = kernel_table(kernels, prefix, dim, batches)
    files["manifest.json"] = json.dumps(
        manifest(kernels, krows, alg, prefix, scalar, file_names, langs, batches),
        indent=1) + "\n"
    if {"c", "rust", "python"} & set(langs):          # SoA entry points (emit/batch_forms)
        from pgagen.emit import batch_forms

        soa, entries, forms = batch_forms.render_forms(env, common, kernels, prefix, scalar,
                                                       file_names.get("c"), batches)
        if "rust" in langs:
            files[file_names["rust"]] += batch_forms.render_rust(env, forms, entries)
        if "python" in langs:
            files[file_names["python"]] += batch_forms.render_python(env, kernels, batches,
                                                                     entries)
        batch_forms.add_to_manifest(files, soa, entries)
    return files


def kernel_table(kernels: list[Kernel], prefix: str, dim: int, batches=()) -> str:
    """Markdown table of the library's kernels with naive and optimized operation counts."""
    lines = [f"# {prefix}: kernels of R({dim},0,1) and their operation counts", "",
             "mul/add/neg/div/sqrt and other calls as counted by `pgagen count` "
             "(DESIGN.md §6); naive = direct expansion without rewriting or CSE.", "",
             "| kernel | expression | inputs | assumptions | output | naive | optimized |",
             "|---|---|---|---|---|---|---|"]
    for k in kernels:
        ins = ", ".join(f"{n}:{kd}" for n, kd in k.spec.inputs)
        ass = ", ".join(f"{n}:{w}" for n, w in k.spec.assumptions) or "-"
        expr = k.spec.expr.replace("|", "\\|")
        lines.append(f"| `{k.spec.name}` | `{expr}` | {ins} | {ass} | "
                     f"{k.out_kind or 'custom'} | {format_ops(k.naive_ops)} | {format_ops(k.ops)} |")
    if batches:
        lines += ["", "Batch forms (setup once per versor, then per element):", "",
                  "| kernel | setup | per element |", "|---|---|---|"]
        for bk in batches:
            lines.append(f"| `{bk.name}_batch` | {format_ops(bk.setup_ops)} | "
                         f"{format_ops(bk.apply_ops)} |")
    return "\n".join(lines) + "\n"


def _compute_shader(bk, prefix: str, library: str) -> str:
    """A #version 430 compute shader applying a batch kernel to an SSBO of elements.

    Layout: binding 0 holds the elements' struct fields as consecutive floats (element i at
    i * stride), binding 1 receives the outputs the same way; the uniform ``S`` holds the
    setup struct (computed on the host with <k>_setup), ``n`` the element count."""
    k = bk.kernel
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    lines = ["#version 430", library, "layout(local_size_x = 64) in;",
             "layout(std430, binding = 0) readonly buffer PgaIn { float pga_in[]; };",
             "layout(std430, binding = 1) writeonly buffer PgaOut { float pga_out[]; };",
             f"uniform {prefix}_{bk.name}_coefs S;", "uniform uint n;", "void main()", "{",
             "    uint i = gl_GlobalInvocationID.x;", "    if (i >= n) return;"]
    stride = sum(len(i.fields) for i in eins)
    col = 0
    for i in eins:
        lines.append(f"    {prefix}_{i.kind} {i.name};")
        for f in i.fields:
            lines.append(f"    {i.name}.{field_name(f)} = pga_in[i * {stride}u + {col}u];")
            col += 1
    lines.append(f"    {kernel_out_c(k, prefix)} r = {prefix}_{bk.name}_apply(S, "
                 f"{', '.join(i.name for i in eins)});")
    width = len(k.out_fields)
    for q, b in enumerate(k.out_fields):
        lines.append(f"    pga_out[i * {width}u + {q}u] = r.{field_name(b.name)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def manifest(kernels, krows, alg, prefix, scalar, file_names, langs, batches=()) -> dict:
    rust_scalar = "f32" if scalar == "float" else "f64"
    kinds: dict[str, list[str]] = {}
    from pgagen.core.kinds import kind_blades, kind_names

    for kname in kind_names(alg.d):
        kinds[kname] = [b.name for b in kind_blades(alg, kname)]
    for alias in ("motor", "flector"):
        kinds[alias] = [b.name for b in kind_blades(alg, alias)]
    kinds = dict(sorted(kinds.items()))
    out = {"algebra": {"dim": alg.d, "signature": [alg.d, 0, 1], "profile": alg.profile,
                       "basis": [b.name for b in alg.storage_order],
                       "field_names": [field_name(b.name) for b in alg.storage_order]},
           "generator": f"pgagen {__version__}", "prefix": prefix, "scalar": scalar,
           "files": file_names, "kinds": kinds, "kernels": []}
    if alg.rules.kinds == "points":
        # complement kinds (Lengyel): the verifier's sampler needs the degenerate vector,
        # which blades are ideal (no e(d+1)) and the grade of motor generators
        from pgagen.core.profiles import to_plane_mask

        out["algebra"]["degenerate"] = alg.degenerate
        out["algebra"]["ideal_blades"] = [b.name for b in alg.storage_order
                                          if to_plane_mask(alg, b.mask) & 1]
        out["algebra"]["motor_generator_grade"] = alg.n - 2
    for k, row in zip(kernels, krows):
        inputs = list(k.ctx.inputs.values())
        sym = {}
        if "c" in langs:
            sym["c"] = {"header": file_names["c"], "function": row["c_name"],
                        "input_types": [f"{prefix}_{i.kind}" for i in inputs],
                        "output_type": row["c_out"], "scalar": scalar}
        if "rust" in langs:
            sym["rust"] = {"file": file_names["rust"], "function": row["rust_name"],
                           "input_types": [camel(i.kind) for i in inputs],
                           "output_type": row["rust_out"], "scalar": rust_scalar}
        if "glsl" in langs:
            sym["glsl"] = {"file": file_names["glsl"], "function": row["c_name"],
                           "input_types": [f"{prefix}_{i.kind}" for i in inputs],
                           "output_type": row["c_out"],
                           "file_double": file_names["glsl_double"] if row["double_ok"]
                           else None, "file_es": file_names["glsl_es"]}
        if "python" in langs:
            sym["python"] = {"module": prefix, "function": row["py_name"]}
        ass: dict[str, list[str]] = {}
        for n, w in k.spec.assumptions:
            ass.setdefault(n, []).append(w)
        out["kernels"].append({
            "name": k.spec.name, "expr": k.spec.expr,
            "inputs": [{"name": i.name, "kind": i.kind, "blades": i.blades,
                        "fields": i.fields} for i in inputs],
            "output": {"blades": [b.name for b in k.out_blades], "kind": k.out_kind,
                       "fields": [b.name for b in k.out_fields]},
            "assumptions": ass, "ops": k.ops, "naive_ops": k.naive_ops,
            "double_ok": row["double_ok"], "symbols": sym})
    if batches:
        out["batch"] = [_batch_entry(bk, prefix, file_names, langs) for bk in batches]
    return out


def _batch_entry(bk, prefix: str, file_names: dict, langs) -> dict:
    """Manifest entry of a batch kernel: which inputs are per element, the setup struct,
    counts and the symbols (setup, apply and the array loop) per language."""
    name = bk.name
    sym = {}
    if "c" in langs:
        sym["c"] = {"setup": f"{prefix}_{name}_setup", "apply": f"{prefix}_{name}_apply",
                    "batch": f"{prefix}_{name}_batch", "setup_type": f"{prefix}_{name}_coefs"}
    if "rust" in langs:
        sym["rust"] = {"setup": f"{name}_setup", "apply": f"{name}_apply",
                       "batch": f"{name}_batch", "setup_type": camel(f"{name}_coefs")}
    if "glsl" in langs:
        sym["glsl"] = {"file": file_names["glsl_batch"][name], "setup_uniform": "S",
                       "count_uniform": "n", "in_binding": 0, "out_binding": 1}
    if "python" in langs:
        sym["python"] = {"setup": f"{name}_setup", "apply": f"{name}_apply",
                         "batch": f"{name}_batch"}
    return {"name": name, "element_inputs": bk.element, "setup_inputs": bk.setup_inputs,
            "setup_fields": bk.fields, "setup_ops": bk.setup_ops,
            "per_element_ops": bk.apply_ops, "symbols": sym}
