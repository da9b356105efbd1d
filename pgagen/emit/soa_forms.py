"""Emit: structure-of-arrays entry points beside the library.

For every sandwich kernel ``V >> X`` (V a normalized versor) and every geometric product of
two versors, a C header ``<prefix>_soa.h`` (including ``<prefix>.h``) gets

* ``<k>_soa(n, one pointer per input field, one per output field)``: the kernel on n
  independent elements (motor per point, motor ∘ motor pairs);
* ``<k>_batch_soa(V, n, fields of X, fields of the result)`` for sandwiches: one versor on n
  elements (V by value, so its products are loop-invariant and hoisted out of the loop).

Each loop body calls the library's own ``static inline`` kernel on structs assembled from the
arrays, so it is the same verified program; gcc/clang scalar-replace the structs, and the
loop over fields vectorizes without shuffles.  Pointers exist only for fields the kernel reads
(no weight stream for a unit point) and outputs that are not constant (a unit point's weight
1 is not stored).  The manifest lists the forms under ``"forms"`` (one entry per kernel, the
C symbols and the streams), and ``pgagen verify`` checks them like the kernels.
"""

from __future__ import annotations

from pgagen.core import poly as P
from pgagen.emit.abi import ABI, field_name
from pgagen.emit.targets.python import PythonPrinter
from pgagen.frontend.expr import Call
from pgagen.optimize.kernel import Kernel
from pgagen.optimize.cost import format_ops
from pgagen.optimize.ir import Const

VERSORS = {"motor", "rotor", "translator"}


def form_kind(k: Kernel) -> str | None:
    """"sandwich" for a sandwich V >> X of a normalized versor (both SoA forms: ``<k>_soa``
    and ``<k>_batch_soa``), "product" for a product of two versors (``<k>_soa`` only), None
    for the other kernels."""
    inputs = list(k.ctx.inputs.values())
    if len(inputs) != 2 or not k.out_kind:
        return None
    tree = k.derivation.tree            # the kernel's parse tree (None: a batch part)
    if not isinstance(tree, Call):
        return None
    a, b = inputs
    if tree.func == "sandwich" and a.kind in VERSORS and "normalized" in a.assumptions:
        return "sandwich"
    if tree.func == "gp" and a.kind in VERSORS and b.kind in VERSORS:
        return "product"
    return None


def _streams(k: Kernel) -> tuple[list[tuple[str, str]], list[str], list[str]]:
    """([(input, blade read)], [output blades stored], ['e123 = 1', ...] constants)."""
    ins = [(i.name, b) for i in k.ctx.inputs.values() for b in i.blades]
    outputs = dict(k.program.outputs)
    stored, consts = [], []
    for b in k.out_fields:
        node = outputs.get(b.name)
        if isinstance(node, Const):
            consts.append(f"{b.name} = {node.value}")
        elif node is None:
            consts.append(f"{b.name} = 0")
        else:
            stored.append(b.name)
    return ins, stored, consts


def _rust(k: Kernel, inputs, by_value, stored: list[str], rt: str, split, suffix: str,
          abi: ABI) -> dict:
    """The Rust lines of a form: slices re-sliced to n (no bounds checks in the loop);
    snake_case names (the kernel's ``M`` is ``m``)."""
    params, pre, loads, slices = [], [], [], []
    low = {i.name: i.name.lower() for i in inputs}
    if by_value:
        params.append(f"{low[by_value]}: {abi.rust(inputs[0].kind)}")
    for inp in inputs:
        if inp.name == by_value:
            continue
        parts = []
        for b in inp.fields:
            f = field_name(b)
            if b in inp.blades:
                params.append(f"{low[inp.name]}_{f}: &[{rt}]")
                slices.append((f"{low[inp.name]}_{f}", False))
                parts.append(f"{f}: {low[inp.name]}_{f}[i]")
            else:
                parts.append(f"{f}: 1.0_{rt}")
        loads.append(f"let {low[inp.name]}_ = {abi.rust(inp.kind)} {{ {', '.join(parts)} }};")
    outs = [f"r_{field_name(b)}" for b in stored]
    params += [f"{o}: &mut [{rt}]" for o in outs]
    slices += [(o, True) for o in outs[1:]]
    for name, mut in slices:
        pre.append(f"let {name} = &{'mut ' if mut else ''}{name}[..n];")
    args = ", ".join(low[i.name] if i.name == by_value else f"{low[i.name]}_" for i in inputs)
    call = f"{k.spec.name}({args})"
    if by_value and split is not None:
        pre.append(f"let coefs = {split.name}_setup({low[by_value]});")
        call = f"{split.name}_apply(coefs, {low[inputs[1].name]}_)"
    return {"rust_name": f"{k.spec.name}_{suffix}", "rust_params": ", ".join(params),
            "rust_first": outs[0], "rust_pre": pre, "rust_loads": loads, "rust_call": call,
            "rust_stores": [f"{o}[i] = r.{field_name(b)};" for o, b in zip(outs, stored)]}


def _form(k: Kernel, prefix: str, scalar: str, batch: bool, restrict: str, out_c: str,
          split, abi: ABI) -> dict:
    inputs = list(k.ctx.inputs.values())
    ins, stored, consts = _streams(k)
    rust_scalar = "f32" if scalar == "float" else "f64"
    by_value = inputs[0].name if batch else None
    params, loads = [], []
    if batch:
        params.append(f"{abi.c(inputs[0].kind)} {by_value}")
    params.append("size_t n")
    for inp in inputs:
        if inp.name == by_value:
            continue
        loads.append(f"{abi.c(inp.kind)} {inp.name}_;")
        for b in inp.fields:
            f = field_name(b)
            if b in inp.blades:
                params.append(f"const {scalar} *{restrict} {inp.name}_{f}")
                loads.append(f"{inp.name}_.{f} = {inp.name}_{f}[i];")
            else:
                loads.append(f"{inp.name}_.{f} = 1;   /* not read (unit) */")
    params += [f"{scalar} *{restrict} r_{field_name(b)}" for b in stored]
    args = ", ".join(i.name if i.name == by_value else f"{i.name}_" for i in inputs)
    call, pre, ops = f"{prefix}_{k.spec.name}({args})", [], k.ops
    if batch and split is not None:             # setup once, the per-element part per element
        pre = [f"const {prefix}_{split.name}_coefs S = {prefix}_{split.name}_setup({by_value});"]
        call = f"{prefix}_{split.name}_apply(S, {inputs[1].name}_)"
        ops = split.apply_ops
    suffix = "batch_soa" if batch else "soa"
    what = (f"{by_value} on n elements" if batch else "n independent elements")
    rust = _rust(k, inputs, by_value, stored, rust_scalar, split, suffix, abi)
    return {**rust, "name": k.spec.name, "form": suffix,
            "c_name": f"{prefix}_{k.spec.name}_{suffix}",
            "doc": f"{k.spec.name}_{suffix}: {k.spec.expr} over arrays of fields, {what}",
            "ops_text": format_ops(ops), "ops": ops, "constants": ", ".join(consts),
            "c_params": ", ".join(params), "c_loads": loads, "c_out": out_c,
            "c_pre": pre, "c_call": call,
            "c_stores": [f"r_{field_name(b)}[i] = r.{field_name(b)};" for b in stored],
            "streams": {"inputs": [f"{n}.{b}" for n, b in ins if n != by_value],
                        "by_value": [by_value] if by_value else [],
                        "outputs": stored, "constants": consts}}


def _coef(c) -> str:
    return repr(float(c))


def _setup_lines(split) -> tuple[list[str], dict[str, str]]:
    """The setup as plain Python float arithmetic, inlined in the batch form: lines that read
    the versor's fields into locals ``<V>_<field>`` (``float()`` of each, so a numpy scalar
    costs one conversion, not numpy scalar arithmetic) and compute the setup fields, and
    {setup field: expression}.  A setup that divides or branches (inf/nan and masks need
    numpy semantics) calls the module's ``<k>_setup`` instead and converts its fields."""
    prog, ctx = split.setup, split.setup_ctx
    sins = [ctx.inputs[n] for n in split.setup_inputs]
    if prog.divides() or prog.branches():
        call = f"{split.name}_setup({', '.join(i.name for i in sins)})"
        return [f"S = {call}"], {f: f"float(S.{f})" for f in split.fields}
    lines = []
    for inp in sins:
        if inp.kind == "scalar":
            lines.append(f"{inp.name}_ = float({inp.name})")
        else:
            names = [f"{inp.name}_{field_name(b)}" for b in inp.fields]
            lines.append(f"{', '.join(names)} = map(float, {inp.name})")

    def var_ref(i: int) -> str:
        v = prog.ctx.vars[i]
        if v.input is None:
            return f"_d{i}"
        inp = ctx.inputs[v.input]
        return f"{v.input}_" if inp.kind == "scalar" else f"{v.input}_{field_name(v.blade)}"

    body, outs = PythonPrinter("double", var_ref, lambda t: f"_t{t}").program(prog.body)
    return lines + body, {f: outs.get(f, "0.0") for f in split.fields}


def _matmul_ops(rows: int, cols: int, offsets: int) -> dict[str, int]:
    """What the Python form executes per element: the dense rows × cols product (zeros
    included) and one add per nonzero offset row."""
    return {"mul": rows * cols, "add": rows * (cols - 1) + offsets}


def python_form(split) -> dict | None:
    """The Python batch form of a batch split whose per-element part is affine in the one
    element input: ``<k>_batch_soa(V, X, out=None)`` = A @ X + t, A and t from the setup
    (inlined in Python floats); None when the per-element part is not affine.

    The template writes one ``np.matmul(A, X, out=out)`` (A built by one call in X's dtype)
    and adds t row by row, only its nonzero entries, as Python floats (a contiguous
    array-plus-scalar loop per row, cheaper than numpy's broadcast of a (rows, 1) array)."""
    k = split.kernel
    if split.apply_polys is None or len(split.element) != 1:
        return None
    (ename,) = split.element
    ctx = split.apply_ctx
    einp = ctx.inputs[ename]
    cols = {i: einp.blades.index(v.blade) for i, v in enumerate(ctx.vars) if v.input == ename}
    fields = {i: v.blade for i, v in enumerate(ctx.vars) if v.input == "S"}
    _, stored, consts = _streams(k)
    A = [[[] for _ in einp.blades] for _ in stored]
    t: list[list[str]] = [[] for _ in stored]
    used: set[str] = set()                      # the setup fields A and t read
    for j, b in enumerate(stored):
        for m, c in split.apply_polys.get(b, {}).items():
            ex = P.monomial_exponents(m)
            es = [i for i in ex if i in cols]
            fs = [i for i in ex if i in fields]
            if len(es) > 1 or len(fs) > 1 or any(e != 1 for e in ex.values()):
                return None
            term = f"S_{fields[fs[0]]}" if fs else ""
            used.update(fields[i] for i in fs)
            if c != 1 or not term:
                term = f"{_coef(c)} * {term}" if term else _coef(c)
            (A[j][cols[es[0]]] if es else t[j]).append(term)
    join = (lambda ts: " + ".join(ts) if ts else "0.0")
    lines, souts = _setup_lines(split)
    lines += [f"S_{f} = {souts[f]}" for f in split.fields if f in used]
    sinputs = split.setup_inputs
    return {"name": f"{k.spec.name}_batch_soa", "params": ", ".join(sinputs + [ename]),
            "doc": f"{k.spec.name}_batch_soa: {k.spec.expr} for one "
                   f"{', '.join(sinputs)} on the n elements of {ename} (fields as rows)",
            "x": ename, "nin": len(einp.blades), "in_fields": ", ".join(einp.blades),
            "nout": len(stored), "out_fields": ", ".join(stored),
            "constants": ", ".join(consts), "apply_ops": format_ops(split.apply_ops),
            "ops_text": format_ops(_matmul_ops(len(stored), len(einp.blades),
                                               sum(1 for e in t if e))),
            "setup_ops": format_ops(split.setup_ops), "versors": ", ".join(sinputs),
            "setup_lines": lines, "A": [join(e) for row in A for e in row],
            "t_all": [join(e) for e in t], "t": [j for j, e in enumerate(t) if e],
            "affine": f"{k.spec.name}_affine", "expr": k.spec.expr, "v": sinputs[0],
            "params_v": ", ".join(sinputs)}


def render_python(env, kernels: list[Kernel], batches, entries: list[dict]) -> str:
    """The Python batch forms (appended to the module) and their manifest symbols."""
    forms = []
    for bk in batches:
        f = python_form(bk)
        if f is None:
            continue
        forms.append(f)
        for e in entries:
            if e["name"] == bk.name and "batch_soa" in e["forms"]:
                e["forms"]["batch_soa"]["python"] = f["name"]
    return env.get_template("python/batch_soa.py.j2").render(forms=forms) if forms else ""


def render_forms(env, common: dict, kernels: list[Kernel], prefix: str, scalar: str,
                 header: str | None, batches=(), abi: ABI | None = None
                 ) -> tuple[dict[str, str], list[dict], list]:
    """({file: text}, manifest "forms" entries, form rows) for the kernels with SoA forms; a kernel
    with a batch split (``batches``) uses its setup/apply parts in the batch form.  Without
    a C header (no C requested) only the entries, without C symbols."""
    splits = {bk.name: bk for bk in batches if len(bk.element) == 1}
    restrict = f"{prefix.upper()}_RESTRICT"
    forms, entries = [], []
    for k in kernels:
        kind = form_kind(k)
        if kind is None:
            continue
        out_c = abi.c(k.out_kind or f"{k.spec.name}_out")
        mine = [_form(k, prefix, scalar, False, restrict, out_c, None, abi)]
        if kind == "sandwich":
            split = splits.get(k.spec.name)
            if split is not None and split.element != [list(k.ctx.inputs)[1]]:
                split = None
            mine.append(_form(k, prefix, scalar, True, restrict, out_c, split, abi))
        forms += mine
        entries.append({"name": k.spec.name,
                        "forms": {f["form"]: {"c": f["c_name"], "per_element_ops": f["ops"],
                                              **f["streams"]} for f in mine}})
    if header is None:                          # no C: the entries without C symbols
        for e in entries:
            for f in e["forms"].values():
                del f["c"]
        return {}, entries, forms
    if not forms:
        return {}, [], []
    name = f"{prefix}_soa.h"
    text = env.get_template("c/soa.h.j2").render(
        **dict(common, scalar=scalar), guard=f"{prefix.upper()}_SOA_H", header=header,
        restrict=restrict, forms=forms)
    return {name: text}, entries, forms


def render_rust(env, forms: list[dict], entries: list[dict]) -> str:
    """The Rust forms (appended to the Rust file); their names go into the entries."""
    for e in entries:
        for fname, f in e["forms"].items():
            f["rust"] = f"{e['name']}_{fname}"
    return env.get_template("rust/batch_soa.rs.j2").render(forms=forms) if forms else ""


def add_to_manifest(data: dict, soa_files: dict[str, str], entries: list[dict]) -> None:
    """Record the SoA header (``files.c_soa``) and the entries (``forms``) in the manifest
    ``data``."""
    for e in entries:                           # only forms some language emitted
        e["forms"] = {n: f for n, f in e["forms"].items()
                      if {"c", "rust", "python"} & set(f)}
    entries = [e for e in entries if e["forms"]]
    if not entries:
        return
    if soa_files:
        data["files"]["c_soa"] = next(iter(soa_files))
    data["forms"] = entries
