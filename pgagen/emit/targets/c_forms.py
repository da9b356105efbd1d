"""Emit target C's kernel forms (docs/design.md §7): the structure-of-arrays header
``<prefix>_soa.h`` (the rows of :mod:`pgagen.emit.forms.soa`), and the explicit-SIMD header
``<prefix>_simd.h`` with :class:`SimdPrinter`, the C printer of the lane programs
(:mod:`pgagen.emit.lanes`, :mod:`pgagen.emit.forms.linear`).

For the kernels that users call one at a time (a geometric product of two versors, motor ∘
motor in a dependent chain; a normalized motor on a line or point called in a loop), a C
header ``<prefix>_simd.h`` (including ``<prefix>.h``) gets ``<k>_simd``: the same signature
as the scalar kernel (inputs and result by value, the same structs), computed on GCC/Clang
vector extensions behind ``#if defined(__GNUC__) || defined(__clang__)``; any other compiler
calls the scalar kernel.  A kernel with a batch split gets the linear form of
:func:`linear_body` (its lane grid, outputs in struct order on one vector of 4
or 8 lanes), a product of two versors or a motor on a line without one the bilinear lane
program of :mod:`pgagen.emit.lanes`.  Here a load is a vector literal of the struct's
fields, a broadcast of an input coefficient a vector literal of its field (a broadcast
load), a permutation ``<PREFIX>_SHUFFLE``, a coefficient vector a literal multiplied in;
gcc contracts the products and sums into FMA where allowed (-ffp-contract=fast, the
default of -std=gnu*).  ``pgagen verify`` checks every ``<k>_simd`` against the reference
like the scalar kernel (manifest ``"forms"`` form ``simd``).
"""

from __future__ import annotations

from pgagen.emit import lanes as L
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.forms.linear import grid, lanes_for, setup_field
from pgagen.emit.manifest import form_doc
from pgagen.optimize.cost import ops_text
from pgagen.optimize.kernel import Kernel

LANES = L.LANES


class SimdPrinter(L.LanePrinter):
    """C vector-extension text of the bilinear lane programs' nodes."""

    def __init__(self, prefix: str, scalar: str, vtype: str):
        self.prefix, self.scalar, self.vt = prefix, scalar, vtype
        self.shuf = f"{prefix.upper()}_SHUFFLE"

    def lit(self, value: int) -> str:
        """An integer coefficient."""
        return {0: "0", 1: "1", -1: "-1"}.get(value, f"({self.scalar}){value}")

    def visit_Field(self, x: L.Field) -> str:
        """One field of an input struct."""
        return f"{x.var}.{field_name(x.blade)}"

    def visit_Load(self, x: L.Load) -> str:
        """A vector literal of an input's fields."""
        lanes = ["0" if f is None else f"{x.var}.{field_name(f)}" for f in x.fields]
        return f"({self.vt}){{{', '.join(lanes)}}}"

    def visit_Splat(self, x: L.Splat) -> str:
        """A field in every lane (read from the struct where it is one), else a shuffle."""
        if x.field is not None:
            return f"({self.vt}){{{', '.join([self.expr(x.field)] * LANES)}}}"
        return f"{self.shuf}({x.src}, {x.src}, {', '.join([str(x.lane)] * LANES)})"

    def visit_Shuf(self, x: L.Shuf) -> str:
        """A two-vector shuffle."""
        return f"{self.shuf}({x.x}, {x.y}, {', '.join(map(str, x.idx))})"

    def visit_LaneScale(self, x: L.LaneScale) -> str:
        """A vector of integer coefficients times x."""
        return f"({self.vt}){{{', '.join(self.lit(c) for c in x.coefs)}}} * {x.x}"

    def visit_Zero(self, x: L.Zero) -> str:
        """The zero vector."""
        return f"({self.vt}){{0, 0, 0, 0}}"

    @staticmethod
    def stores(res: L.Operand, fields: list[str]) -> list[str]:
        """r.<field> = lane of the result blocks."""
        return [f"r.{field_name(f)} = {res.vecs[res.pos[i] // LANES]}[{res.pos[i] % LANES}];"
                for i, f in enumerate(fields)]

    def lets(self, binds, uses: str) -> tuple[list[str], dict[str, int]]:
        """(the live bindings of ``binds`` for ``uses`` as const declarations, what they
        execute: :func:`pgagen.emit.lanes.vector_ops`)."""
        kept = L.live([(n, self.expr(x)) for n, x in binds], uses)
        return [f"const {self.vt} {n} = {e};" for n, e in kept], \
            L.vector_ops(binds, {n for n, _ in kept})

    def body(self, prog: L.LaneProgram, fields: list[str], out_c: str
             ) -> tuple[list[str], dict[str, int]]:
        """(the statements of ``<k>_simd``: the live bindings, the stores, the return; what
        they execute)."""
        stores = self.stores(prog.result, fields)
        lets, ops = self.lets(prog.binds, " ".join(stores))
        return lets + [f"{out_c} r;"] + stores + ["return r;"], ops


def fold_body(k: Kernel, pr: SimdPrinter, out_c: str) -> tuple[list[str], dict] | None:
    """The statements of ``<k>_fold_simd(a, b[], n)`` = a b[0] b[1] ... b[n-1], the chain
    m = m b[i] with m kept in its vector blocks across the steps (a caller's loop over
    ``<k>_simd`` lets the compiler split m into scalars and rebuild its vectors every step):
    the product's lane program with m's blocks as the permuted operand.  Only for a product
    whose result has the kind of its first operand; None otherwise."""
    a, b = list(k.ctx.inputs.values())
    outs = [x.name for x in k.out_fields]
    alg = k.ctx.alg
    entries = L.derived_entries(k)
    if entries is None or outs != list(a.fields) or a.kind != b.kind:
        return None
    lay = L.layout(alg, a.fields)
    pre = L.Builder()
    start = pre.load(a.name, a.fields, lay, "m")
    carried = [f"_m{i}" for i in range(len(start.vecs))]
    em = L.Builder()
    em.count = pre.count
    B = em.load("_b", b.fields, L.layout(alg, b.fields), "b")
    em.signs_on_broadcast = True
    res = em.product(B, L.Operand(carried, lay), L.transpose(entries), lay)
    body = [f"{pr.vt} {c} = {pr.expr(x)};" for (_, x), c in zip(pre.binds, carried)]
    body += ["size_t i;", "for (i = 0; i < n; ++i) {", f"    const {out_c} _b = {b.name}[i];"]
    step, ops = pr.lets(em.binds, " ".join(res.vecs))
    body += [f"    {ln}" for ln in step]
    body += [f"    {c} = {v};" for c, v in zip(carried, res.vecs)] + ["}", f"{out_c} r;"]
    return body + pr.stores(L.Operand(carried, lay), outs) + ["return r;"], ops


def _fold_row(k: Kernel, prefix: str, pr: SimdPrinter, abi: ABI) -> dict | None:
    """The template row of ``<k>_fold_simd`` (None where :func:`fold_body` does not apply)."""
    out_c = abi.c(kernel_out_key(k))
    got = fold_body(k, pr, out_c)
    if got is None:
        return None
    fold, ops = got
    a, b = list(k.ctx.inputs.values())
    return {"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_fold_simd",
            "form": "fold_simd", "c_out": out_c,
            "c_params": f"{abi.c(a.kind)} {a.name}, const {abi.c(b.kind)} *{b.name}, size_t n",
            "fallback": f"size_t i;\n    for (i = 0; i < n; ++i) {a.name} = "
                        f"{prefix}_{k.spec.name}({a.name}, {b.name}[i]);\n    return {a.name};",
            **form_doc(f"{k.spec.name}_fold_simd",
                       f"{a.name} {b.name}[0] {b.name}[1] ... {b.name}[n-1], the chain "
                       f"m = m {b.name}[i] with m in vector registers: per step "
                       f"{_vector_ops(ops)}"),
            "body": fold}


def render_simd(env, common: dict, kernels: list[Kernel], prefix: str, scalar: str,
                header: str | None, abi: ABI, batches=(), programs=None
                ) -> tuple[dict[str, str], list[dict]]:
    """({<prefix>_simd.h: text}, [(kernel name, C symbol)]) for the kernels with a SIMD form;
    nothing without a C header.  A kernel with a batch form gets the linear form
    (:func:`linear_body`), a product of two versors the bilinear one of ``programs``
    (:func:`pgagen.emit.forms.simd.lane_programs`)."""
    if header is None:
        return {}, []
    vtypes = {4: f"{prefix}_v4", 8: f"{prefix}_v8"}
    pr = SimdPrinter(prefix, scalar, vtypes[4])
    by_name = {bk.name: bk for bk in batches}
    rows, widths = [], {4}
    for k in kernels:
        out_c = abi.c(kernel_out_key(k))
        inputs = list(k.ctx.inputs.values())
        bk = by_name.get(k.spec.name)
        body, executes = None, ""
        width = lanes_for(len(k.out_fields)) or 0
        got = linear_body(bk, prefix, vtypes.get(width, ""), scalar,
                                      ", ".join(bk.setup_inputs), out_c) if bk else None
        if got is not None:
            body, terms = got
            executes = (f"{k.spec.expr}, linear form on {width}-lane vectors: "
                        f"columns from {prefix}_{k.spec.name}_setup ({ops_text(bk.setup_ops)}, "
                        f"loop-invariant for a constant {', '.join(bk.setup_inputs)}), then "
                        f"{terms} vector multiply-adds per call")
            widths.add(width)
        kind, prog = programs.get(k.spec.name, (None, None)) if body is None else (None, None)
        if prog is not None:
            body, ops = pr.body(prog, [b.name for b in k.out_fields], out_c)
            executes = (f"{k.spec.expr} on 4-lane vectors "
                        f"({'product of two versors' if kind == 'gp' else 'V X ~V as two products'}"
                        f"): {_vector_ops(ops)}")
        if body is None:
            continue
        rows.append({"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_simd",
                     "form": "simd", "c_out": out_c,
                     "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs),
                     "fallback": f"return {prefix}_{k.spec.name}("
                                 f"{', '.join(i.name for i in inputs)});",
                     **form_doc(f"{k.spec.name}_simd", executes), "body": body})
        fold = _fold_row(k, prefix, pr, abi) if kind == "gp" else None
        if fold is not None:                  # the chain m = m b[i] in one call
            rows.append(fold)
        batch = batch_form(bk, abi, prefix, scalar) if bk and kind is None \
            else None
        if batch is not None:                # two elements per 8-lane vector (AoS)
            rows.append(dict(batch, form="batch_simd"))
            widths.add(8)
    if not rows:
        return {}, []
    name = f"{prefix}_simd.h"
    text = env.get_template("c/simd.h.j2").render(
        **dict(common, scalar=scalar), guard=f"{prefix.upper()}_SIMD_H", header=header,
        vtype=vtypes[4], shuf=pr.shuf, bytes=LANES * (4 if scalar == "float" else 8),
        wide=[(vtypes[w], w * (4 if scalar == "float" else 8)) for w in sorted(widths) if w > 4],
        itype="int" if scalar == "float" else "long long", forms=rows)
    return {name: text}, [{"name": r["name"], "form": r["form"], "c": r["c_name"],
                           "executes": r["executes"]} for r in rows]


def _vector_ops(ops: dict[str, int]) -> str:
    """What a bilinear body executes (:func:`pgagen.emit.lanes.vector_ops`)."""
    return (f"{ops['mul'] - ops['signs']} vector multiply-adds, {ops['signs']} sign multiplies, "
            f"{ops['perm']} shuffles, {ops['splats']} broadcasts of struct fields")


def linear_body(bk, prefix: str, vtype: str, scalar: str, setup_args: str, c_out: str
                ) -> tuple[list[str], int] | None:
    """(the statements of ``<k>_simd`` in the linear form, its vector multiply-adds per
    call), None where it does not apply."""
    got = grid(bk, lambda t: _c_lane(t, scalar), "0")
    if got is None:
        return None
    outs, elem, _, rows = got
    lines = [f"const {prefix}_{bk.name}_coefs S = {prefix}_{bk.name}_setup({setup_args});"]
    terms = []
    for n, (f, vals) in enumerate(rows):
        lines.append(f"const {vtype} _k{n} = ({vtype}){{{', '.join(vals)}}};")
        terms.append(f"_k{n}" if f is None else f"{elem.name}.{field_name(f)} * _k{n}")
    # left to right: a chain of multiply-adds, the fewest vector operations per call
    lines.append(f"const {vtype} _v = {' + '.join(terms)};")
    lines.append(f"{c_out} r;")
    lines += [f"r.{field_name(o)} = _v[{i}];" for i, o in enumerate(outs)]
    lines.append("return r;")
    return lines, sum(f is not None for f, _ in rows)


def batch_form(bk, abi, prefix: str, scalar: str) -> dict | None:
    """``<k>_batch_simd(V, X[], out[], n)``: the AoS batch of a sandwich whose element and
    result are 4 fields (points, planes, directions), two elements per 8-lane vector: one
    load of two structs, each field broadcast within its half (an in-lane shuffle), one
    multiply-add per field, one store of two results; an odd last element takes ``<k>_simd``.
    The row for the template, or None where it does not apply."""
    got = grid(bk, lambda t: _c_lane(t, scalar), "0")
    if got is None:
        return None
    outs, elem, width, rows = got
    k = bk.kernel
    etype, otype = abi.type_of(elem.kind), abi.type_of(kernel_out_key(k))
    if width != 4 or len(etype.fields) != 4 or [field_name(o) for o in outs] != otype.fields:
        return None
    v8, shuf, restrict = f"{prefix}_v8", f"{prefix.upper()}_SHUFFLE8", f"{prefix.upper()}_RESTRICT"
    x = elem.name
    setup = [i for i in k.ctx.inputs.values() if i.name != x]
    pre = [f"const {prefix}_{bk.name}_coefs S = {prefix}_{bk.name}_setup("
           f"{', '.join(bk.setup_inputs)});"]
    loop = [f"{v8} _x;", f"memcpy(&_x, &{x}[i], sizeof _x);"]
    terms = []
    for n, (f, vals) in enumerate(rows):
        pre.append(f"const {v8} _k{n} = ({v8}){{{', '.join(vals + vals)}}};")
        if f is None:
            terms.append(f"_k{n}")
            continue
        j = etype.fields.index(field_name(f))     # the field's lane in each half
        loop.append(f"const {v8} _x{n} = {shuf}(_x, _x, {', '.join([str(j)] * 4)}, "
                    f"{', '.join([str(4 + j)] * 4)});")
        terms.append(f"_x{n} * _k{n}")
    loop += [f"const {v8} _v = {' + '.join(terms)};", "memcpy(&out[i], &_v, sizeof _v);"]
    tail = ", ".join(f"{x}[i]" if i.name == x else i.name for i in k.ctx.inputs.values())
    return {"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_batch_simd", "c_out": "void",
            "c_params": ", ".join([f"{abi.c(i.kind)} {i.name}" for i in setup]
                                  + [f"const {abi.c(elem.kind)} *{restrict} {x}",
                                     f"{abi.c(kernel_out_key(k))} *{restrict} out", "size_t n"]),
            "fallback": f"{prefix}_{k.spec.name}_batch("
                        f"{', '.join([i.name for i in setup] + [x, 'out', 'n'])});",
            **form_doc(f"{k.spec.name}_batch_simd",
                       f"{k.spec.expr} on arrays of {x}, two elements per 8-lane vector: "
                       f"columns from {prefix}_{k.spec.name}_setup once, then "
                       f"{len(terms) - (rows[0][0] is None)} vector multiply-adds per two "
                       "elements"),
            "body": pre + ["size_t i;", "for (i = 0; i + 2 <= n; i += 2) {"]
            + [f"    {ln}" for ln in loop]
            + ["}", f"for (; i < n; ++i) out[i] = {prefix}_{k.spec.name}_simd({tail});"]}


def _c_lane(term: str | int, scalar: str) -> str:
    if isinstance(term, int):
        return str(term) if term in (0, 1, -1) else f"({scalar}){term}"
    return setup_field(term, "S")


def print_simd(em) -> FormPrint | None:
    """The C SIMD forms (``simd``, ``fold_simd``, ``batch_simd``) in ``<prefix>_simd.h``."""
    abi = em.abi
    files, entries = render_simd(em.env, em.common, em.kernels, abi.prefix, abi.scalar,
                                 em.file_names["c"], abi, em.batches, em.form_rows["simd"])
    if not files:
        return None
    return FormPrint(files={"c_simd": next(iter(files.items()))},
                     symbols={(e["name"], e["form"]): {"c": e["c"], "executes": e["executes"]}
                              for e in entries})


def soa_row(r: dict, prefix: str, scalar: str, restrict: str, abi: ABI) -> dict:
    """The C keys of one SoA form row (:func:`pgagen.emit.forms.soa.soa_rows`): pointers per
    stream, loads into structs, the kernel's (or the split's setup and apply) call, stores."""
    k, inputs, by_value, split = r["kernel"], r["inputs"], r["by_value"], r["split"]
    params, loads = [], []
    if by_value:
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
    params += [f"{scalar} *{restrict} r_{field_name(b)}" for b in r["stored"]]
    args = ", ".join(i.name if i.name == by_value else f"{i.name}_" for i in inputs)
    call, pre = f"{prefix}_{k.spec.name}({args})", []
    if split is not None:             # setup once, the per-element part per element
        pre = [f"const {prefix}_{split.name}_coefs S = {prefix}_{split.name}_setup({by_value});"]
        call = f"{prefix}_{split.name}_apply(S, {inputs[1].name}_)"
    return dict(r, c_name=f"{prefix}_{k.spec.name}_{r['form']}", c_params=", ".join(params),
                c_loads=loads, c_out=abi.c(k.out_kind or f"{k.spec.name}_out"), c_pre=pre,
                c_call=call, c_stores=[f"r_{field_name(b)}[i] = r.{field_name(b)};"
                                       for b in r["stored"]])


def print_soa(em) -> FormPrint | None:
    """The C SoA forms in ``<prefix>_soa.h`` (including the library's header)."""
    abi, prefix = em.abi, em.abi.prefix
    restrict = f"{prefix.upper()}_RESTRICT"
    forms = [soa_row(r, prefix, abi.scalar, restrict, abi) for r in em.form_rows["soa"]]
    if not forms:
        return None
    text = em.env.get_template("c/soa.h.j2").render(
        **dict(em.common, scalar=abi.scalar), guard=f"{prefix.upper()}_SOA_H",
        header=em.file_names["c"], restrict=restrict, forms=forms)
    return FormPrint(files={"c_soa": (f"{prefix}_soa.h", text)},
                     symbols={(f["name"], f["form"]): {"c": f["c_name"]} for f in forms})
