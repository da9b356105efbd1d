"""Emit: kernels -> C (+ C++ operators), Rust, GLSL and Python sources and manifest.json.

The sources are rendered from the jinja2 templates of ``templates/`` (DESIGN.md §7); the
printers of :mod:`pgagen.emit.printers` print each program, :mod:`pgagen.emit.abi` names the
types (one ABI in every language).  This module builds the template context: one row per
kernel (``_kernel_row``), one per batch loop (``_loop_row``, kept separate so that batch
entry points stay local to it), the types and their conversions.  Everything is written to a
temporary folder first and moved into place at the end, so a failure leaves no half-written
output.  Output is deterministic (sorted, no timestamps).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import jinja2

from pgagen import __version__
from pgagen.emit.abi import ABI, build_abi, camel, field_name
from pgagen.emit.packages import check_packages, package_files
from pgagen.emit.printers import PRINTERS
from pgagen.frontend.expr import Call, parse
from pgagen.optimize.cost import format_ops, ops_text
from pgagen.optimize.ir import Let
from pgagen.optimize.kernel import Kernel

LANGS = ("c", "rust", "glsl", "python")
SCALARS = ("float", "double")
DOUBLE_GLSL_CALLS = {"sqrt", "abs"}

#: operation -> where the seed defines it (DESIGN.md §4 and the seed's equation numbers)
SEED_REFS = {
    "gp": "geometric product, eq. (27)", "wedge": "meet, eq. (5)",
    "join": "join, eq. (37)-(38)", "lc": "left contraction, eq. (52)",
    "sandwich": "sandwich, eq. (76)-(77)", "reflect": "reflection, eq. (76)-(77)",
    "div": "division by a versor, eq. (59)", "inverse": "inverse, eq. (59)",
    "proj": "projection, eq. (59), (61), Table 2", "rej": "rejection, eq. (62), Table 2",
    "exp": "exp, eq. (103), (108)", "log": "log, eq. (109)-(114)", "sqrt": "sqrt, eq. (90)",
    "pow": "M^t = exp(t log M), eq. (103), (109)", "split": "bivector split, eq. (71)",
    "norm": "norm, eq. (66)-(69)", "vnorm": "vanishing norm, eq. (66)-(69)",
    "normalize": "normalization, eq. (66)-(69)", "hodge": "Hodge dual, eq. (130)",
}


def template_dir() -> Path:
    """The templates folder (top level of the source tree, or installed package data)."""
    here = Path(__file__).resolve().parent.parent.parent / "templates"
    if not here.is_dir():
        raise RuntimeError(f"templates folder not found at {here}")
    return here


def kernel_out_key(kernel: Kernel) -> str:
    return kernel.out_kind or f"{kernel.spec.name}_out"


def _seed_refs(expr: str) -> str:
    funcs: list[str] = []

    def walk(node):
        if isinstance(node, Call):
            if node.func in SEED_REFS and node.func not in funcs:
                funcs.append(node.func)
            for a in node.args:
                walk(a)

    try:
        walk(parse(expr))
    except ValueError:
        return ""
    return "; ".join(SEED_REFS[f] for f in funcs)


def _strategy_text(k: Kernel) -> str:
    s = k.strategy
    parts = []
    if s.commutator:
        parts.append("commutator form of the sandwich" + (" (right)" if s.commutator ==
                                                          "right" else ""))
    if s.materialize:
        parts.append("sub-kernels materialized")
    if s.reduce:
        parts.append("reduced modulo the normalization ideal")
    parts.append("shared subexpressions")
    if k.program.branches():
        parts.append("special cases in branches")
    return ", ".join(parts)


def _doc_lines(k: Kernel) -> list[str]:
    """The kernel comment: expression, strategy, seed reference, counts (per path)."""
    ass = (f"  [assuming {', '.join(f'{n}:{w}' for n, w in k.spec.assumptions)}]"
           if k.spec.assumptions else "")
    lines = [f"{k.spec.name} = {k.spec.expr}{ass}"]
    refs = _seed_refs(k.spec.expr)
    if refs:
        lines.append(f"seed: {refs}")
    lines.append(f"strategy: {_strategy_text(k)}")
    lines.append(f"ops: {ops_text(k.ops) or 'none'}" + (" (general path)"
                                                         if k.program.branches() else ""))
    for p in k.program.paths():
        lines.append(f"ops when {p['when']}: {ops_text(p['ops'])}")
    return lines


# -- one kernel ----------------------------------------------------------------------------

@dataclass
class _Names:
    """Source names of a kernel's inputs in one language (Rust parameters are snake_case)."""
    params: dict[str, str]

    @classmethod
    def rust(cls, inputs) -> "_Names":
        lower = [i.name.lower() for i in inputs]
        return cls({i.name: (f"cap_{i.name.lower()}" if lower.count(i.name.lower()) > 1
                             and i.name != i.name.lower() else i.name.lower()) for i in inputs})

    @classmethod
    def same(cls, inputs) -> "_Names":
        return cls({i.name: i.name for i in inputs})


def _printer(k: Kernel, lang: str, scalar: str, names: _Names):
    prog = k.program

    def var_ref(i: int) -> str:
        v = prog.ctx.vars[i]            # the program's variables (with extracted kernels)
        if v.input is not None:
            name = names.params[v.input]
            if k.ctx.inputs[v.input].kind == "scalar":
                return name
            return f"{name}.{field_name(v.blade)}"
        return f"_d{i}"

    return PRINTERS[lang](scalar, var_ref, lambda t: f"_t{t}")


def _body(k: Kernel, lang: str, scalar: str, abi: ABI, names: _Names) -> list[str]:
    """Statements of the kernel's program in one language, ending with the result."""
    printer = _printer(k, lang, scalar, names)
    lines, outs = printer.program(_inline_last(k.program))
    zero = printer.literal(0)
    uses = k.program.used_inputs()
    unused = [names.params[n] for n in k.ctx.inputs if n not in uses]
    values = [outs.get(b.name, zero) for b in k.out_fields]
    scalar_out = k.out_kind == "scalar"
    if lang == "c":
        lines = [f"(void){n};" for n in unused] + lines
        if scalar_out:
            return lines + [f"return {values[0]};"]
        ctype = abi.c(kernel_out_key(k))
        return lines + [f"{ctype} r;"] + [f"r.{field_name(b.name)} = {v};"
                                          for b, v in zip(k.out_fields, values)] + ["return r;"]
    if lang == "glsl":
        if scalar_out:
            return lines + [f"return {values[0]};"]
        return lines + [f"return {abi.glsl(kernel_out_key(k), scalar)}({', '.join(values)});"]
    if lang == "rust":
        lines = [f"let _ = {n};" for n in unused] + lines
        if scalar_out:
            return lines + [values[0]]
        fields = ", ".join(f if v == f else f"{f}: {v}"
                           for f, v in ((field_name(b.name), v)
                                        for b, v in zip(k.out_fields, values)))
        return lines + [f"{abi.rust(kernel_out_key(k))} {{ {fields} }}"]
    # python
    if scalar_out:
        lines.append(f"return _scalar({values[0]})")
    else:
        lines.append(f"return _make({abi.python(kernel_out_key(k))}, {', '.join(values)})")
    if k.program.divides():
        # IEEE semantics (inf/nan, not ZeroDivisionError) as in C, Rust and GLSL
        lines = [f"{n} = _ieee({n})" for n in k.ctx.inputs] + \
            ["with _np.errstate(divide='ignore', invalid='ignore'):"] + \
            ["    " + line for line in lines]
    return lines


def _inline_last(prog) -> list:
    """The body with a last statement used only by the single output folded into it (so
    no language returns a value it has just bound)."""
    body = list(prog.body)
    outs = [st for st in body if isinstance(st, Let) and isinstance(st.target, str)]
    rest = [st for st in body if st not in outs]
    if len(outs) != 1 or not rest or not isinstance(rest[-1], Let):
        return body
    last, out = rest[-1], outs[0]
    refs = sum(1 for node in prog.nodes() for sub in node.walk() if sub == last.target)
    if out.expr != last.target or refs != 1:
        return body
    return rest[:-1] + [Let(out.target, last.expr)]


def _kernel_row(k: Kernel, abi: ABI, scalar: str) -> dict:
    """Template context of one kernel in every language."""
    inputs = list(k.ctx.inputs.values())
    rnames, same = _Names.rust(inputs), _Names.same(inputs)
    out = kernel_out_key(k)
    calls = {n.name for n in k.program.subnodes() if type(n).__name__ == "Call"}
    row = {"doc_lines": _doc_lines(k), "name": k.spec.name,
           "c_name": f"{abi.prefix}_{k.spec.name}", "c_out": abi.c(out),
           "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs) or "void",
           "glsl_out": abi.glsl(out, "float"), "glsl_double_out": abi.glsl(out, "double"),
           "glsl_params": ", ".join(f"{abi.glsl(i.kind, 'float')} {i.name}" for i in inputs),
           "glsl_double_params": ", ".join(f"{abi.glsl(i.kind, 'double')} {i.name}"
                                           for i in inputs),
           "rust_name": k.spec.name, "rust_out": abi.rust(out),
           "rust_params": ", ".join(f"{rnames.params[i.name]}: {abi.rust(i.kind)}"
                                    for i in inputs),
           "py_name": k.spec.name, "py_params": ", ".join(i.name for i in inputs),
           "double_ok": k.program.uses_only(DOUBLE_GLSL_CALLS), "glsl": True,
           "c_math": bool(calls), "rust_std": bool(calls)}
    row["c_body"] = _body(k, "c", scalar, abi, same)
    row["rust_body"] = _body(k, "rust", scalar, abi, rnames)
    row["glsl_body"] = _body(k, "glsl", "float", abi, same)
    row["glsl_double_body"] = _body(k, "glsl", "double", abi, same)
    row["py_body"] = _body(k, "python", "double", abi, same)
    return row


# -- batch forms (setup once, apply per element) ----------------------------------------------

def _batch_parts(bk) -> tuple[Kernel, Kernel]:
    """The setup and apply functions of a batch kernel, as kernels the templates can print."""
    from pgagen.core.algebra import Blade
    from pgagen.derive.evaluate import Derivation

    k = bk.kernel
    sctx = replace(bk.setup_ctx, inputs={n: bk.setup_ctx.inputs[n] for n in bk.setup_inputs})
    fields = [Blade(f, -1 - i, 1) for i, f in enumerate(bk.fields)]
    setup = Kernel(replace(k.spec, name=f"{k.spec.name}_setup",
                           expr=f"setup of {k.spec.expr}"),
                   Derivation(sctx, None, None), bk.setup, fields, _setup_key(bk),
                   fields, bk.setup_ops, bk.setup_ops, k.strategy)
    apply = Kernel(replace(k.spec, name=f"{k.spec.name}_apply",
                           expr=f"per-element part of {k.spec.expr}"),
                   Derivation(bk.apply_ctx, None, None), bk.apply, k.out_blades, k.out_kind,
                   k.out_fields, bk.apply_ops, bk.apply_ops, k.strategy)
    return setup, apply


def _batch_package_row(bk, abi: ABI) -> dict:
    """What the Rust package's length test calls: <k>_batch(default setup inputs, ...)."""
    sins = [bk.setup_ctx.inputs[n] for n in bk.setup_inputs]
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    return {"name": bk.name, "element_type": abi.rust(eins[0].kind),
            "out_type": abi.rust(kernel_out_key(bk.kernel)),
            "setup_args": "".join(f"{abi.prefix}::{abi.rust(i.kind)}::default(), "
                                  if i.kind != "scalar" else "0.0, " for i in sins)}


def _setup_key(bk) -> str:
    return f"{bk.name}_coefs"


def _loop_row(bk, abi: ABI) -> dict:
    """The array loop of a batch kernel: setup once, apply per element (C, Rust, Python).

    C:    void <prefix>_<k>_batch(<setup inputs>, const <elem> *restrict X,
                                  <out> *restrict out, size_t n)
    Rust: pub fn <k>_batch(<setup inputs>, x: &[Elem], out: &mut [Out]) (panics on unequal
          lengths)
    Python: <k>_batch(<setup inputs>, X, out=None) with X's fields numpy arrays; ``out``
          (a NamedTuple of arrays) is filled in place when given.
    Arrays are plain arrays of the element / output structs (array of structs)."""
    k = bk.kernel
    name, prefix = k.spec.name, abi.prefix
    sins = [bk.setup_ctx.inputs[n] for n in bk.setup_inputs]
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    rn = _Names.rust(sins + eins).params
    out_c, out_r = abi.c(kernel_out_key(k)), abi.rust(kernel_out_key(k))
    sargs = ", ".join(i.name for i in sins)
    restrict = f"{prefix.upper()}_RESTRICT"
    c_params = ", ".join([f"{abi.c(i.kind)} {i.name}" for i in sins]
                         + [f"const {abi.c(i.kind)} *{restrict} {i.name}" for i in eins]
                         + [f"{out_c} *{restrict} out", "size_t n"])
    c_body = [f"const {prefix}_{_setup_key(bk)} coefs = {prefix}_{name}_setup({sargs});",
              "size_t i;",
              "for (i = 0; i < n; ++i) {",
              f"    out[i] = {prefix}_{name}_apply(coefs, "
              f"{', '.join(f'{i.name}[i]' for i in eins)});", "}"]
    r_params = ", ".join([f"{rn[i.name]}: {abi.rust(i.kind)}" for i in sins]
                         + [f"{rn[i.name]}: &[{abi.rust(i.kind)}]" for i in eins]
                         + [f"out: &mut [{out_r}]"])
    checks = [f'assert_eq!({rn[i.name]}.len(), out.len(), "{name}_batch: {rn[i.name]} and '
              f'out differ in length");' for i in eins]
    zipped = "out.iter_mut()" + "".join(f".zip({rn[i.name]}.iter())" for i in eins)
    pattern = "o"
    for i in eins:
        pattern = f"({pattern}, {rn[i.name]}_i)"
    r_body = checks + [f"let coefs = {name}_setup({', '.join(rn[i.name] for i in sins)});",
                       f"for {pattern} in {zipped} {{",
                       f"    *o = {name}_apply(coefs, "
                       f"{', '.join(f'*{rn[i.name]}_i' for i in eins)});", "}"]
    py_body = [f"r = {name}_apply({name}_setup({sargs}), {', '.join(i.name for i in eins)})",
               "if out is None:", "    return r",
               "for dst, src in zip(out, r):", "    dst[...] = src", "return out"]
    return {"doc_lines": [f"{name}_batch: {name} over arrays of "
                          f"{', '.join(i.name for i in eins)}",
                          f"setup once ({ops_text(bk.setup_ops)}), then "
                          f"{ops_text(bk.apply_ops)} per element"],
            "name": f"{name}_batch",
            "c_name": f"{prefix}_{name}_batch", "rust_name": f"{name}_batch",
            "py_name": f"{name}_batch", "c_out": "void", "rust_out": None,
            "c_params": c_params, "rust_params": r_params,
            "py_params": ", ".join([i.name for i in sins + eins] + ["out=None"]),
            "c_body": c_body, "rust_body": r_body, "py_body": py_body, "c_math": False,
            "rust_std": False, "glsl": False, "double_ok": False}


# -- the library -------------------------------------------------------------------------------

def _check(kernels: list[Kernel], langs: list[str], scalar: str) -> None:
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
    if len({k.spec.dim for k in kernels}) != 1 or len({k.spec.profile for k in kernels}) != 1:
        raise ValueError("all kernels of one library must share dimension and profile")


def library_abi(kernels: list[Kernel], prefix: str, scalar: str) -> ABI:
    """The ABI of these kernels (their inputs' and outputs' kinds)."""
    used = []
    for k in kernels:
        for i in k.ctx.inputs.values():
            used.append((i.kind, i.fields, i.kind))
        used.append((k.out_kind, [b.name for b in k.out_fields], kernel_out_key(k)))
    return build_abi(kernels[0].ctx.alg, prefix, scalar, used)


def _type_rows(abi: ABI, scalar: str) -> list[dict]:
    rows = []
    for t in abi.types.values():
        rows.append({"key": t.key, "c_name": f"{abi.prefix}_{t.key}", "rust_name": camel(t.key),
                     "py_name": camel(t.key), "fields": t.fields, "blades": t.blades,
                     "reverse": [(f, _grade(b) % 4 in (2, 3)) for f, b in zip(t.fields, t.blades)],
                     "geometric": not t.key.endswith(("_coefs", "_out")),
                     "doc": f"{t.key}: {', '.join(t.blades)}"
                            + (f" (also {', '.join(t.aliases)})" if t.aliases else ""),
                     "c_aliases": [f"{abi.prefix}_{a}" for a in t.aliases],
                     "rust_aliases": [camel(a) for a in t.aliases],
                     "py_aliases": [camel(a) for a in t.aliases]})
    return rows


def _grade(blade: str) -> int:
    """Grade of a blade name ('1' is grade 0; e0123 is grade 4)."""
    return 0 if blade == "1" else len(blade) - 1


def _conversion_rows(abi: ABI) -> list[dict]:
    rows = []
    for a, b in abi.conversions():
        rows.append({"name": f"{a.key}_to_{b.key}", "c_name": f"{abi.prefix}_{a.key}_to_{b.key}",
                     "from_c": f"{abi.prefix}_{a.key}", "to_c": f"{abi.prefix}_{b.key}",
                     "from_rust": camel(a.key), "to_rust": camel(b.key),
                     "from_py": camel(a.key), "to_py": camel(b.key),
                     "fields": [(f, f in a.fields) for f in b.fields]})
    return rows


def render_library(kernels: list[Kernel], prefix: str, langs: list[str], scalar: str,
                   command: str, batches: list | None = None, packages=(),
                   version: str | None = None) -> dict[str, str]:
    """File name -> text for every requested language plus manifest.json, and the
    ``packages`` (rust, cmake, python: :mod:`pgagen.emit.packages`) at ``version``."""
    batches = batches or []
    _check(kernels, langs, scalar)
    packages = check_packages(list(packages), langs)
    dim, profile = kernels[0].spec.dim, kernels[0].spec.profile
    alg = kernels[0].ctx.alg
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir())),
                             trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                             undefined=jinja2.StrictUndefined, autoescape=False)
    parts = [part for bk in batches for part in _batch_parts(bk)]
    abi = library_abi(kernels + parts, prefix, scalar)
    rust_scalar = "f32" if scalar == "float" else "f64"
    krows = [_kernel_row(k, abi, scalar) for k in kernels + parts]
    loops = [_loop_row(bk, abi) for bk in batches]
    common = {"title": f"{prefix}: PGA kernels for R({dim},0,1)", "version": __version__,
              "command": command, "dim": dim, "profile": profile, "prefix": prefix,
              "types": _type_rows(abi, scalar), "conversions": _conversion_rows(abi),
              "scalar": scalar, "rust_scalar": rust_scalar}
    files: dict[str, str] = {}
    file_names: dict = {}
    if "c" in langs:
        file_names["c"] = f"{prefix}.h"
        files[file_names["c"]] = env.get_template("c/header.h.j2").render(
            **common, guard=f"{prefix.upper()}_H",
            needs_math=any(r["c_math"] for r in krows), needs_size=bool(loops),
            kernels=krows + loops)
        file_names["cpp"] = f"{prefix}.hpp"
        files[file_names["cpp"]] = env.get_template("cpp/header.hpp.j2").render(
            **common, guard=f"{prefix.upper()}_HPP", header=file_names["c"],
            operators=_operator_rows(kernels, abi), duals=_unary_rows(kernels, abi, "hodge"))
    if "rust" in langs:
        file_names["rust"] = f"{prefix}.rs"
        files[file_names["rust"]] = rustfmt(env.get_template("rust/lib.rs.j2").render(
            **common, kernels=krows + loops, no_std=not any(r["rust_std"] for r in krows),
            operators=_operator_rows(kernels, abi), methods=_method_rows(kernels, abi),
            duals=_unary_rows(kernels, abi, "hodge")))
    if "glsl" in langs:
        _render_glsl(env, common, krows, batches, abi, prefix, files, file_names)
    if "python" in langs:
        file_names["python"] = f"{prefix}.py"
        files[file_names["python"]] = env.get_template("python/module.py.j2").render(
            **common, kernels=krows + loops)
    pkg = package_files(env, common, packages, file_names,
                        [_batch_package_row(bk, abi) for bk in batches], version or __version__)
    files.update(pkg)
    if pkg:
        file_names["packages"] = sorted(pkg)
    files["KERNELS.md"] = kernel_table(kernels, prefix, dim, batches)
    files["manifest.json"] = json.dumps(
        manifest(kernels, krows, alg, abi, file_names, langs, batches), indent=1) + "\n"
    return files


def rustfmt(text: str) -> str:
    """Rust source in rustfmt's layout (edition 2021) when rustfmt is on PATH; unchanged
    otherwise (the source is valid either way)."""
    exe = shutil.which("rustfmt")
    if exe is None:
        return text
    done = subprocess.run([exe, "--edition", "2021", "--emit", "stdout", "--quiet"],
                          input=text, capture_output=True, text=True, check=False)
    return done.stdout if done.returncode == 0 and done.stdout else text


def _render_glsl(env, common, krows, batches, abi, prefix, files, file_names) -> None:
    tpl = env.get_template("glsl/lib.glsl.j2")
    file_names["glsl"] = f"{prefix}.glsl"
    files[file_names["glsl"]] = tpl.render(**common, glsl_scalar="float", es=False,
                                           target="#version 430", kernels=krows)
    drows = [dict(r, glsl_body=r["glsl_double_body"], glsl_out=r["glsl_double_out"],
                  glsl_params=r["glsl_double_params"]) for r in krows if r["double_ok"]]
    file_names["glsl_double"] = f"{prefix}_double.glsl" if drows else None
    if drows:
        files[f"{prefix}_double.glsl"] = tpl.render(**common, glsl_scalar="double", es=False,
                                                    target="#version 430", kernels=drows)
    file_names["glsl_es"] = f"{prefix}_es.glsl"
    files[file_names["glsl_es"]] = tpl.render(**common, glsl_scalar="float", es=True,
                                              target="#version 310 es", kernels=krows)
    for bk in batches:
        comp = f"{prefix}_{bk.name}_batch.comp"
        files[comp] = _compute_shader(bk, abi, files[file_names["glsl"]])
        file_names.setdefault("glsl_batch", {})[bk.name] = comp


#: binary operators of the C++ and Rust types: (C++ operator, Rust trait, method, op name)
OPERATORS = [("*", "Mul", "mul", "gp"), ("^", "BitXor", "bitxor", "wedge"),
             ("&", "BitAnd", "bitand", "join"), ("|", "BitOr", "bitor", "lc")]


def _operator_rows(kernels: list[Kernel], abi: ABI) -> list[dict]:
    """Operators over kernels whose expression is exactly one binary product of its two
    inputs (``A * B`` …) or a sandwich ``M >> X`` (C++ ``M(X)``); the first kernel per
    operand types wins."""
    rows, seen = [], set()
    ops = {"gp": "*", "wedge": "^", "join": "&", "lc": "|", "sandwich": "()"}
    traits = {o[3]: o for o in OPERATORS}
    for k in kernels:
        try:
            tree = parse(k.spec.expr)
        except ValueError:
            continue
        ins = list(k.ctx.inputs.values())
        if not (isinstance(tree, Call) and tree.func in ops and len(ins) == 2
                and [getattr(a, "id", None) for a in tree.args] == [i.name for i in ins]):
            continue
        if any(i.kind == "scalar" for i in ins) or k.spec.assumptions and tree.func != "sandwich":
            continue
        key = (tree.func, abi.c(ins[0].kind), abi.c(ins[1].kind))
        if key in seen:
            continue
        seen.add(key)
        trait = traits.get(tree.func)
        rows.append({"op": ops[tree.func], "kernel_c": f"{abi.prefix}_{k.spec.name}",
                     "kernel_rust": k.spec.name, "a_c": key[1], "b_c": key[2],
                     "a_rust": abi.rust(ins[0].kind), "b_rust": abi.rust(ins[1].kind),
                     "out_c": abi.c(kernel_out_key(k)), "out_rust": abi.rust(kernel_out_key(k)),
                     "trait": trait[1] if trait else None, "method": trait[2] if trait else None})
    return rows


def _method_rows(kernels: list[Kernel], abi: ABI) -> list[dict]:
    """Rust impl blocks: per type, constructors ``<type>_from_<x>`` -> ``Type::from_<x>``,
    unary kernels ``<op>_<kind>`` -> ``value.op()``, and kernels named after their first
    input's kind ``<kind>_<rest>`` -> ``value.rest(...)``; the first name per type wins."""
    by_type: dict[str, dict] = {}
    for k in kernels:
        ins = list(k.ctx.inputs.values())
        rn = _Names.rust(ins).params
        out_key = kernel_out_key(k)
        name = k.spec.name
        row = None
        if out_key != "scalar" and name.startswith(f"{out_key}_from_"):
            row = {"type": abi.rust(out_key), "name": name[len(out_key) + 1:], "self": False,
                   "params": ", ".join(f"{rn[i.name]}: {abi.rust(i.kind)}" for i in ins),
                   "args": ", ".join(rn[i.name] for i in ins)}
        elif ins and ins[0].kind != "scalar" and name.startswith(f"{ins[0].kind}_") \
                or len(ins) == 1 and ins[0].kind != "scalar" and name.endswith(f"_{ins[0].kind}"):
            first = ins[0]
            method = name[len(first.kind) + 1:] if name.startswith(f"{first.kind}_") \
                else name[:-len(first.kind) - 1]
            row = {"type": abi.rust(first.kind), "name": method, "self": True,
                   "params": ", ".join(f"{rn[i.name]}: {abi.rust(i.kind)}" for i in ins[1:]),
                   "args": ", ".join(["self"] + [rn[i.name] for i in ins[1:]])}
        if row is None or not row["name"]:
            continue
        row.update(kernel=name, out=abi.rust(out_key))
        block = by_type.setdefault(row["type"], {"type": row["type"], "fns": {}})
        block["fns"].setdefault(row["name"], row)
    return [dict(b, fns=list(b["fns"].values())) for _, b in sorted(by_type.items())]


def _unary_rows(kernels: list[Kernel], abi: ABI, op: str) -> list[dict]:
    """Kernels ``<op>(X)`` of one input (the first per input type): Rust Not / C++ ! for the
    Hodge dual."""
    rows, seen = [], set()
    for k in kernels:
        ins = list(k.ctx.inputs.values())
        if len(ins) != 1 or ins[0].kind == "scalar" or k.spec.expr.replace(" ", "") != \
                f"{op}({ins[0].name})":
            continue
        if abi.c(ins[0].kind) in seen:
            continue
        seen.add(abi.c(ins[0].kind))
        rows.append({"kernel_c": f"{abi.prefix}_{k.spec.name}", "kernel_rust": k.spec.name,
                     "a_c": abi.c(ins[0].kind), "a_rust": abi.rust(ins[0].kind),
                     "out_c": abi.c(kernel_out_key(k)), "out_rust": abi.rust(kernel_out_key(k))})
    return rows


def kernel_table(kernels: list[Kernel], prefix: str, dim: int, batches=()) -> str:
    """Markdown table of the library's kernels with naive and optimized operation counts."""
    lines = [f"# {prefix}: kernels of R({dim},0,1) and their operation counts", "",
             "mul/add/neg/div/sqrt and other calls as counted by `pgagen count` "
             "(DESIGN.md §6): the general path as executed (each `select` is one comparison "
             "of a branch); special paths are listed below the table. naive = direct "
             "expansion without rewriting or CSE.", "",
             "| kernel | expression | inputs | assumptions | output | naive | optimized |",
             "|---|---|---|---|---|---|---|"]
    special = []
    for k in kernels:
        ins = ", ".join(f"{n}:{kd}" for n, kd in k.spec.inputs)
        ass = ", ".join(f"{n}:{w}" for n, w in k.spec.assumptions) or "-"
        expr = k.spec.expr.replace("|", "\\|")
        lines.append(f"| `{k.spec.name}` | `{expr}` | {ins} | {ass} | "
                     f"{k.out_kind or 'custom'} | {format_ops(k.naive_ops)} | "
                     f"{format_ops(k.ops)} |")
        special += [f"| `{k.spec.name}` | `{p['when']}` | {format_ops(p['ops'])} |"
                    for p in k.program.paths()]
    if special:
        lines += ["", "Special paths (the branch taken when the comparison holds):", "",
                  "| kernel | when | ops |", "|---|---|---|"] + special
    if batches:
        lines += ["", "Batch forms (setup once per versor, then per element):", "",
                  "| kernel | setup | per element |", "|---|---|---|"]
        for bk in batches:
            lines.append(f"| `{bk.name}_batch` | {format_ops(bk.setup_ops)} | "
                         f"{format_ops(bk.apply_ops)} |")
    return "\n".join(lines) + "\n"


def _compute_shader(bk, abi: ABI, library: str) -> str:
    """A #version 430 compute shader applying a batch kernel to an SSBO of elements.

    Layout: binding 0 holds the elements' struct fields as consecutive floats (element i at
    i * stride), binding 1 receives the outputs the same way; the uniform ``S`` holds the
    setup struct (computed on the host with <k>_setup), ``n`` the element count."""
    k, prefix = bk.kernel, abi.prefix
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    lines = ["#version 430", library, "layout(local_size_x = 64) in;",
             "layout(std430, binding = 0) readonly buffer PgaIn { float pga_in[]; };",
             "layout(std430, binding = 1) writeonly buffer PgaOut { float pga_out[]; };",
             f"uniform {prefix}_{_setup_key(bk)} S;", "uniform uint n;", "void main()", "{",
             "    uint i = gl_GlobalInvocationID.x;", "    if (i >= n) return;"]
    stride = sum(len(i.fields) for i in eins)
    col = 0
    for i in eins:
        lines.append(f"    {abi.glsl(i.kind, 'float')} {i.name};")
        for f in i.fields:
            lines.append(f"    {i.name}.{field_name(f)} = pga_in[i * {stride}u + {col}u];")
            col += 1
    lines.append(f"    {abi.glsl(kernel_out_key(k), 'float')} r = {prefix}_{bk.name}_apply(S, "
                 f"{', '.join(i.name for i in eins)});")
    width = len(k.out_fields)
    for q, b in enumerate(k.out_fields):
        lines.append(f"    pga_out[i * {width}u + {q}u] = r.{field_name(b.name)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _symbols(k: Kernel, row: dict, abi: ABI, file_names: dict, langs) -> dict:
    inputs = list(k.ctx.inputs.values())
    out = kernel_out_key(k)
    sym = {}
    if "c" in langs:
        sym["c"] = {"header": file_names["c"], "function": row["c_name"],
                    "input_types": [abi.c(i.kind) for i in inputs],
                    "output_type": row["c_out"], "scalar": abi.scalar}
    if "rust" in langs:
        sym["rust"] = {"file": file_names["rust"], "function": row["rust_name"],
                       "input_types": [abi.rust(i.kind) for i in inputs],
                       "output_type": row["rust_out"], "scalar": abi.rust("scalar")}
    if "glsl" in langs:
        sym["glsl"] = {"file": file_names["glsl"], "function": row["c_name"],
                       "input_types": [abi.glsl(i.kind, "float") for i in inputs],
                       "output_type": abi.glsl(out, "float"),
                       "file_double": file_names["glsl_double"] if row["double_ok"]
                       else None, "file_es": file_names["glsl_es"]}
    if "python" in langs:
        sym["python"] = {"module": Path(file_names["python"]).stem, "function": row["py_name"],
                         "input_types": [abi.python(i.kind) for i in inputs],
                         "output_type": abi.python(out)}
    return sym


def _abi_entry(abi: ABI) -> dict:
    """The manifest's description of the ABI (README "One ABI")."""
    return {"scalar_kind": "scalar is a plain number: C/GLSL scalar type, Rust f32/f64, "
                           "Python float or numpy array",
            "struct_fields": "one field per blade of the kind, in the kind's blade order; "
                             "field 's' is the scalar blade '1'",
            "python": "a NamedTuple per type; fields are floats or numpy arrays (broadcast, "
                      "dtype kept)",
            "unit_point": "a unit point keeps its weight field: ignored on input, 1 on output",
            "types": {t.key: {"fields": t.fields, "blades": t.blades, "aliases": t.aliases,
                              "c": f"{abi.prefix}_{t.key}", "rust": camel(t.key),
                              "glsl": f"{abi.prefix}_{t.key}", "python": camel(t.key)}
                      for t in abi.types.values()},
            "kind_types": dict(sorted(abi.kind_key.items())),
            "conversions": [f"{abi.prefix}_{a.key}_to_{b.key}" for a, b in abi.conversions()]}


def manifest(kernels, krows, alg, abi: ABI, file_names, langs, batches=()) -> dict:
    """The manifest (DESIGN.md §7): algebra, kinds, ABI, and per kernel its inputs, output,
    counts (general path and special ``paths``) and symbols per language."""
    from pgagen.core.kinds import kind_blades, kind_names

    kinds = {k: [b.name for b in kind_blades(alg, k)] for k in kind_names(alg.d)}
    for alias in ("motor", "flector"):
        kinds[alias] = [b.name for b in kind_blades(alg, alias)]
    kinds = dict(sorted(kinds.items()))
    out = {"algebra": {"dim": alg.d, "signature": [alg.d, 0, 1], "profile": alg.profile,
                       "basis": [b.name for b in alg.storage_order],
                       "field_names": [field_name(b.name) for b in alg.storage_order]},
           "generator": f"pgagen {__version__}", "prefix": abi.prefix, "scalar": abi.scalar,
           "files": file_names, "kinds": kinds, "abi": _abi_entry(abi), "kernels": []}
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
        ass: dict[str, list[str]] = {}
        for n, w in k.spec.assumptions:
            ass.setdefault(n, []).append(w)
        out["kernels"].append({
            "name": k.spec.name, "expr": k.spec.expr,
            "inputs": [{"name": i.name, "kind": i.kind, "blades": i.blades,
                        "fields": i.fields} for i in inputs],
            "output": {"blades": [b.name for b in k.out_blades], "kind": k.out_kind,
                       "fields": [b.name for b in k.out_fields]},
            "assumptions": ass, "ops": k.ops, "paths": k.program.paths(),
            "naive_ops": k.naive_ops, "double_ok": row["double_ok"],
            "symbols": _symbols(k, row, abi, file_names, langs)})
    if batches:
        out["batch"] = [_batch_entry(bk, abi, file_names, langs) for bk in batches]
    return out


def _batch_entry(bk, abi: ABI, file_names: dict, langs) -> dict:
    """Manifest entry of a batch kernel: which inputs are per element, the setup struct,
    counts and the symbols (setup, apply and the array loop) per language."""
    name, prefix = bk.name, abi.prefix
    sym = {}
    if "c" in langs:
        sym["c"] = {"setup": f"{prefix}_{name}_setup", "apply": f"{prefix}_{name}_apply",
                    "batch": f"{prefix}_{name}_batch",
                    "setup_type": f"{prefix}_{_setup_key(bk)}"}
    if "rust" in langs:
        sym["rust"] = {"setup": f"{name}_setup", "apply": f"{name}_apply",
                       "batch": f"{name}_batch", "setup_type": camel(_setup_key(bk))}
    if "glsl" in langs:
        sym["glsl"] = {"file": file_names["glsl_batch"][name], "setup_uniform": "S",
                       "count_uniform": "n", "in_binding": 0, "out_binding": 1}
    if "python" in langs:
        sym["python"] = {"setup": f"{name}_setup", "apply": f"{name}_apply",
                         "batch": f"{name}_batch"}
    return {"name": name, "element_inputs": bk.element, "setup_inputs": bk.setup_inputs,
            "setup_fields": bk.fields, "setup_ops": bk.setup_ops,
            "per_element_ops": bk.apply_ops, "symbols": sym}


def write_atomically(files: dict[str, str], out_dir: str | os.PathLike) -> Path:
    """Write files into a fresh temporary folder beside out_dir, then move it into place."""
    out = Path(out_dir).resolve()
    parent = out.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=parent))
    except OSError as err:
        raise OSError(f"cannot write to {parent}: {err.strerror}") from None
    try:
        for name, text in sorted(files.items()):
            path = tmp / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
        old = None
        if out.exists():
            if not out.is_dir():
                raise OSError(f"{out} exists and is not a folder")
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old.", dir=parent))
            os.rmdir(old)
            os.replace(out, old)
        os.replace(tmp, out)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
