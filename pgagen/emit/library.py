"""Emit: kernels -> C (+ C++ operators), Rust, GLSL and Python sources and manifest.json.

The sources are rendered from the jinja2 templates of ``templates/`` (docs/design.md §7); the
printers of :mod:`pgagen.emit.printers` print each program, :mod:`pgagen.emit.abi` names the
types (one ABI in every language).  This module builds the template context: one row per
kernel (``_kernel_row``), one per batch loop (``loop_row``, kept separate so that batch
entry points stay local to it), the types and their conversions.  Writing (owned folders,
atomic replacement) is :mod:`pgagen.emit.writer`; names follow :mod:`pgagen.frontend.names`.
Output is deterministic (sorted, no timestamps).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from functools import lru_cache
from pathlib import Path

import jinja2

from pgagen import __version__
from pgagen.emit import batch_forms, glsl_vec4, simd_forms, simd_linear
from pgagen.emit.abi import ABI, ParamNames, build_abi, camel, field_name, kernel_out_key
from pgagen.emit.escape import escape_for
from pgagen.emit.batch_rows import batch_package_row, batch_parts, compute_shader, loop_row
from pgagen.emit.manifest import forms_table, kernel_table, manifest
from pgagen.emit.operators import method_rows, operator_rows, unary_rows
from pgagen.emit.packages import check_packages, package_files
from pgagen.emit.printers import PRINTERS
from pgagen.frontend.expr import Call, parse
from pgagen.optimize.cost import ops_text
from pgagen.optimize.ir import Let
from pgagen.emit.writer import write_atomically  # noqa: F401  (re-export)
from pgagen.frontend.names import symbol
from pgagen.optimize.kernel import Kernel

LANGS = ("c", "rust", "glsl", "python")
SCALARS = ("float", "double")
DOUBLE_GLSL_CALLS = {"sqrt", "abs"}

#: operation -> its equations in the PGA guided tour (the functions: docs/design.md §4)
PAPER_REFS = {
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


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    """One environment per process: it keeps the compiled templates (50 ms each render
    otherwise; it still reloads a template whose file changed).  Templates pass every
    string they insert into a comment or docstring through ``escape_for(lang)``."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir())),
                             trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                             undefined=jinja2.StrictUndefined, autoescape=False)
    env.filters["escape_for"] = escape_for      # every inserted string (emit/escape.py)
    return env


def template_dir() -> Path:
    """The jinja2 templates: package data ``pgagen.templates`` in an installed wheel, the
    top-level ``templates/`` of a checkout (editable install)."""
    pkg = Path(__file__).resolve().parent.parent
    for here in (pkg / "templates", pkg.parent / "templates"):
        if here.is_dir():
            return here
    raise RuntimeError(f"templates folder not found at {pkg / 'templates'}")


def _paper_refs(expr: str) -> str:
    funcs: list[str] = []

    def walk(node):
        if isinstance(node, Call):
            if node.func in PAPER_REFS and node.func not in funcs:
                funcs.append(node.func)
            for a in node.args:
                walk(a)

    try:
        walk(parse(expr))
    except ValueError:
        return ""
    return "; ".join(PAPER_REFS[f] for f in funcs)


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
    """The kernel comment: expression (the spec's canonical text, docs/design.md §4),
    strategy, the paper's equations, counts (per path); the templates escape each line."""
    ass = (f"  [assuming {', '.join(f'{n}:{w}' for n, w in k.spec.assumptions)}]"
           if k.spec.assumptions else "")
    lines = [f"{k.spec.name} = {k.spec.expr}{ass}"]
    refs = _paper_refs(k.spec.expr)
    if refs:
        lines.append(f"PGA guided tour: {refs}")
    lines.append(f"strategy: {_strategy_text(k)}")
    lines.append(f"ops: {ops_text(k.ops) or 'none'}" + (" (general path)"
                                                         if k.program.branches() else ""))
    for p in k.program.paths():
        lines.append(f"ops when {p['when']}: {ops_text(p['ops'])}")
    return lines


# -- one kernel ----------------------------------------------------------------------------


def _printer(k: Kernel, lang: str, scalar: str, names: ParamNames):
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


def _body(k: Kernel, lang: str, scalar: str, abi: ABI, names: ParamNames,
          helpers: set[str] | None = None) -> list[str]:
    """Statements of the kernel's program in one language, ending with the result;
    ``helpers`` collects the file-level helpers they call (Rust's fused multiply-adds)."""
    printer = _printer(k, lang, scalar, names)
    lines, outs = printer.program(_inline_last(k.program))
    if helpers is not None:
        helpers |= getattr(printer, "helpers", set())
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
    rnames, same = ParamNames.rust(inputs), ParamNames.same(inputs)
    out = kernel_out_key(k)
    calls = {n.name for n in k.program.subnodes() if type(n).__name__ == "Call"}
    row = {"doc_lines": _doc_lines(k), "name": k.spec.name,
           "c_name": f"{abi.prefix}_{k.spec.name}", "c_out": abi.c(out),
           "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs) or "void",
           "glsl_out": abi.glsl(out, "float"), "glsl_double_out": abi.glsl(out, "double"),
           "glsl_params": ", ".join(f"{abi.glsl(i.kind, 'float')} {i.name}" for i in inputs),
           "glsl_double_params": ", ".join(f"{abi.glsl(i.kind, 'double')} {i.name}"
                                           for i in inputs),
           "rust_name": symbol("rust", k.spec.name), "rust_out": abi.rust(out),
           "rust_params": ", ".join(f"{rnames.params[i.name]}: {abi.rust(i.kind)}"
                                    for i in inputs),
           "py_name": symbol("python", k.spec.name),
           "py_params": ", ".join(i.name for i in inputs),
           "double_ok": k.program.uses_only(DOUBLE_GLSL_CALLS), "glsl": True,
           "c_math": bool(calls), "rust_std": bool(calls)}
    row["glsl_doc_lines"] = row["doc_lines"] + (
        ["GLSL: acos x is computed as atan(sqrt((1 - x) * (1 + x)), x), i.e. 1 mul, 2 add, "
         "1 sqrt and 1 atan in place of each acos counted above"] if "acos" in calls else [])
    row["c_body"] = _body(k, "c", scalar, abi, same)
    row["rust_helpers"] = set()
    row["rust_body"] = _body(k, "rust", scalar, abi, rnames, row["rust_helpers"])
    row["glsl_body"] = _body(k, "glsl", "float", abi, same)
    row["glsl_double_body"] = _body(k, "glsl", "double", abi, same)
    row["py_body"] = _body(k, "python", "double", abi, same)
    return row


# -- batch forms (setup once, apply per element) ----------------------------------------------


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
    dim, profile = kernels[0].spec.dim, kernels[0].spec.profile
    alg = kernels[0].ctx.alg
    env = _environment()
    parts = [part for bk in batches for part in batch_parts(bk)]
    abi = library_abi(kernels + parts, prefix, scalar)
    rust_scalar = "f32" if scalar == "float" else "f64"
    krows = [_kernel_row(k, abi, scalar) for k in kernels + parts]
    loops = [loop_row(bk, abi) for bk in batches]
    common = {"title": f"{prefix}: PGA kernels for R({dim},0,1)", "version": __version__,
              "command": command, "dim": dim, "profile": profile, "prefix": prefix,
              "types": _type_rows(abi, scalar), "conversions": _conversion_rows(abi),
              "scalar": scalar, "rust_scalar": rust_scalar}
    files: dict[str, str] = {}
    file_names: dict = {}
    if "c" in langs:
        _render_c(env, common, kernels, (krows, loops), abi, files, file_names)
    if "rust" in langs:
        file_names["rust"] = f"{prefix}.rs"
        files[file_names["rust"]] = env.get_template("rust/lib.rs.j2").render(
            **common, kernels=krows + loops, no_std=not any(r["rust_std"] for r in krows),
            helpers=set().union(*(r["rust_helpers"] for r in krows),
                                simd_linear.rust_helpers(batches, abi, rust_scalar)),
            operators=operator_rows(kernels, abi), methods=method_rows(kernels, abi),
            duals=unary_rows(kernels, abi, "hodge"))
    vec4 = _render_glsl(env, common, (kernels, krows), batches, abi, files, file_names) \
        if "glsl" in langs else []
    if "python" in langs:
        file_names["python"] = f"{prefix}.py"
        files[file_names["python"]] = env.get_template("python/module.py.j2").render(
            **common, kernels=krows + loops)
    files.update(package_files(env, common, check_packages(list(packages), langs), file_names,
                               [batch_package_row(bk, abi) for bk in batches], version))
    files["KERNELS.md"] = kernel_table(kernels, prefix, dim, batches)
    files["manifest.json"] = json.dumps(
        manifest(kernels, krows, alg, abi, file_names, langs, batches), indent=1) + "\n"
    if {"c", "rust", "python"} & set(langs):          # SoA entry points (emit/batch_forms)
        _add_soa_forms(env, common, kernels, batches, abi, langs, files, file_names)
        _add_simd_forms(env, common, kernels, batches, abi, langs, files, file_names)
    glsl_vec4.add_to_manifest(files, vec4, file_names)     # <k>_vec4 (emit/glsl_vec4)
    files["KERNELS.md"] += forms_table(json.loads(files["manifest.json"]).get("soa") or [])
    if "rust" in langs:
        files[file_names["rust"]] = rustfmt(files[file_names["rust"]])
    return files


def _render_c(env, common, kernels, rows, abi: ABI, files, file_names) -> None:
    """``<prefix>.h`` (``rows``: the kernels' rows and the batch loops') and ``<prefix>.hpp``
    (C++ operators)."""
    prefix, (krows, loops) = abi.prefix, rows
    operators = operator_rows(kernels, abi)
    versors = {o["a_c"] for o in operators if o["op"] == "()"}   # C++ v(x) = v >> x
    callables = [t["c_name"] for t in common["types"] if t["c_name"] in versors]
    file_names["c"] = f"{prefix}.h"
    files[file_names["c"]] = env.get_template("c/header.h.j2").render(
        **common, guard=f"{prefix.upper()}_H",
        needs_math=any(r["c_math"] for r in krows), needs_size=bool(loops),
        kernels=krows + loops, callables=callables, cpp_header=f"{prefix}.hpp")
    file_names["cpp"] = f"{prefix}.hpp"
    files[file_names["cpp"]] = env.get_template("cpp/header.hpp.j2").render(
        **common, guard=f"{prefix.upper()}_HPP", header=file_names["c"],
        operators=operators, duals=unary_rows(kernels, abi, "hodge"), callables=callables)


def _add_soa_forms(env, common, kernels, batches, abi: ABI, langs, files, file_names) -> None:
    """The structure-of-arrays forms (:mod:`pgagen.emit.batch_forms`): a C header, Rust and
    Python functions appended to those files, and their manifest entries."""
    soa, entries, forms = batch_forms.render_forms(env, common, kernels, abi.prefix,
                                                   abi.scalar, file_names.get("c"), batches,
                                                   abi)
    if "rust" in langs:
        files[file_names["rust"]] += batch_forms.render_rust(env, forms, entries)
    if "python" in langs:
        files[file_names["python"]] += batch_forms.render_python(env, kernels, batches,
                                                                 entries)
    batch_forms.add_to_manifest(files, soa, entries)


def _add_simd_forms(env, common, kernels, batches, abi: ABI, langs, files, file_names
                    ) -> None:
    """The explicit-SIMD forms: ``<prefix>_simd.h`` (:mod:`pgagen.emit.simd_forms`), the Rust
    linear forms appended to the Rust file (:mod:`pgagen.emit.simd_linear`), their manifest
    entries."""
    simd_files, simd = simd_forms.render_simd(env, common, kernels, abi.prefix, abi.scalar,
                                              file_names.get("c"), abi, batches)
    if "rust" in langs:
        rust_simd, rust_entries = simd_linear.render_rust(env, batches, abi,
                                                          common["rust_scalar"])
        files[file_names["rust"]] += rust_simd
        simd += rust_entries
    simd_forms.add_to_manifest(files, simd_files, simd)


def rustfmt(text: str) -> str:
    """Rust source in rustfmt's layout (edition 2021) when rustfmt is on PATH; unchanged
    otherwise (the source is valid either way)."""
    exe = shutil.which("rustfmt")
    if exe is None:
        return text
    done = subprocess.run([exe, "--edition", "2021", "--emit", "stdout", "--quiet"],
                          input=text, capture_output=True, text=True, check=False)
    return done.stdout if done.returncode == 0 and done.stdout else text


def _render_glsl(env, common, kernels, batches, abi, files, file_names) -> list[dict]:
    """The GLSL libraries (float, double, ES 3.10) with their vec4 forms
    (:mod:`pgagen.emit.glsl_vec4`), the batch compute shaders; the vec4 manifest entries."""
    kernels, krows = kernels
    prefix = abi.prefix
    vec4, convs, entries = glsl_vec4.vec4_forms(
        kernels, batches, abi, {r["name"] for r in krows if r["double_ok"]})
    tpl = env.get_template("glsl/lib.glsl.j2")
    file_names["glsl"] = f"{prefix}.glsl"
    files[file_names["glsl"]] = tpl.render(**common, glsl_scalar="float", es=False,
                                           target="#version 430", kernels=krows,
                                           vec4=vec4["float"], vec4_types=convs["float"])
    drows = [dict(r, glsl_body=r["glsl_double_body"], glsl_out=r["glsl_double_out"],
                  glsl_params=r["glsl_double_params"]) for r in krows if r["double_ok"]]
    file_names["glsl_double"] = f"{prefix}_double.glsl" if drows else None
    if drows:
        files[f"{prefix}_double.glsl"] = tpl.render(**common, glsl_scalar="double", es=False,
                                                    target="#version 430", kernels=drows,
                                                    vec4=vec4["double"],
                                                    vec4_types=convs["double"])
    file_names["glsl_es"] = f"{prefix}_es.glsl"
    files[file_names["glsl_es"]] = tpl.render(**common, glsl_scalar="float", es=True,
                                              target="#version 310 es", kernels=krows,
                                              vec4=vec4["float"], vec4_types=convs["float"])
    for bk in batches:
        comp = f"{prefix}_{bk.name}_batch.comp"
        files[comp] = compute_shader(bk, abi, files[file_names["glsl"]])
        file_names.setdefault("glsl_batch", {})[bk.name] = comp
    return entries
