"""Emit: explicit-SIMD single-shot kernels beside the library (issue 14, item 1), the C
printer of the lane programs (:mod:`pgagen.emit.lanes`; GLSL: :mod:`pgagen.emit.glsl_vec4`).

For the kernels that users call one at a time (a geometric product of two versors, motor ∘
motor in a dependent chain; a normalized motor on a line or point called in a loop), a C
header ``<prefix>_simd.h`` (including ``<prefix>.h``) gets ``<k>_simd``: the same signature
as the scalar kernel (inputs and result by value, the same structs), computed on GCC/Clang
vector extensions behind ``#if defined(__GNUC__) || defined(__clang__)``; any other compiler
calls the scalar kernel.  A kernel with a batch split gets the linear form of
:mod:`pgagen.emit.simd_linear` (outputs in struct order on one vector of 4 or 8 lanes), a
product of two versors or a motor on a line without one the bilinear form of
:mod:`pgagen.emit.lanes`.  Here a load is a vector literal of the struct's fields, a
broadcast of an input coefficient a vector literal of its field (a broadcast load), a
permutation ``<PREFIX>_SHUFFLE``, a coefficient vector a literal multiplied in; gcc
contracts the products and sums into FMA where allowed (-ffp-contract=fast, the default
of -std=gnu*).  ``pgagen verify`` checks every ``<k>_simd`` against the reference like the
scalar kernel (manifest ``"soa"`` form ``simd``).
"""

from __future__ import annotations

import json

from pgagen.emit import lanes as L
from pgagen.emit import simd_linear
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.optimize.kernel import Kernel


class CPrinter:
    """C vector-extension text of lane-program nodes."""

    def __init__(self, prefix: str, scalar: str, vtypes: dict[int, str]):
        self.prefix, self.scalar, self.vtypes = prefix, scalar, vtypes
        self.shuf = f"{prefix.upper()}_SHUFFLE"

    def lit(self, value: int) -> str:
        """An integer coefficient."""
        return {0: "0", 1: "1", -1: "-1"}.get(value, f"({self.scalar}){value}")

    def expr(self, x, vt: str) -> str:
        """The C expression of a node (``vt``: the vector type of its binding)."""
        if isinstance(x, str):
            return x
        if isinstance(x, L.Field):
            return f"{x.var}.{field_name(x.blade)}"
        if isinstance(x, L.Load):
            lanes = ["0" if f is None else f"{x.var}.{field_name(f)}" for f in x.fields]
            return f"({vt}){{{', '.join(lanes)}}}"
        if isinstance(x, L.Splat):
            if x.field is not None:
                return f"({vt}){{{', '.join([self.expr(x.field, vt)] * L.LANES)}}}"
            return f"{self.shuf}({x.src}, {x.src}, {', '.join([str(x.lane)] * L.LANES)})"
        if isinstance(x, L.Shuf):
            return f"{self.shuf}({x.x}, {x.y}, {', '.join(map(str, x.idx))})"
        if isinstance(x, L.Scale):
            return f"({vt}){{{', '.join(self.lit(c) for c in x.coefs)}}} * {x.x}"
        if isinstance(x, L.Zero):
            return f"({vt}){{0, 0, 0, 0}}"
        if isinstance(x, L.Pack):
            return f"({vt}){{{', '.join(L.pack_lane(v, self.lit) for v in x.lanes)}}}"
        if isinstance(x, L.Setup):
            return f"{self.prefix}_{x.kernel}_setup({', '.join(x.inputs)})"
        return text(x, lambda y: self.expr(y, vt))


    def body(self, prog: L.Program, fields: list[str], out_c: str) -> list[str]:
        """The statements of ``<k>_simd``: the live bindings, the stores, the return."""
        vt = self.vtypes[prog.width]
        binds = [(n, self.expr(x, vt)) for n, x in prog.binds]
        types = {n: (f"{self.prefix}_{x.kernel}_coefs" if isinstance(x, L.Setup) else vt)
                 for n, x in prog.binds}
        res, w = prog.result, prog.width
        stores = [f"r.{field_name(f)} = {res.vecs[res.pos[i] // w]}[{res.pos[i] % w}];"
                  for i, f in enumerate(fields)]
        kept = L.live(binds, " ".join(stores))
        return [f"const {types[n]} {n} = {e};" for n, e in kept] + [f"{out_c} r;"] + stores + \
            ["return r;"]


def text(x, sub) -> str:
    """The text of a sum-of-products node in C and GLSL alike (``sub`` prints the leaves)."""
    if isinstance(x, L.Mul):
        return f"{sub(x.a)} * {sub(x.b)}"
    if isinstance(x, L.Add):
        return f"{text(x.l, sub)} + {text(x.r, sub)}"
    if isinstance(x, L.Paren):
        return f"({text(x.x, sub)})"
    return sub(x)


def lane_programs(kernels: list[Kernel], batches, linear_layout):
    """(kernel, batch kernel or None, lane program) for every kernel with a SIMD form: the
    linear form where it has a batch split (outputs placed by ``linear_layout(alg, outs)``
    -> (layout, width) or None), else the bilinear one."""
    by_name = {bk.name: bk for bk in batches}
    out = []
    for k in kernels:
        bk = by_name.get(k.spec.name)
        prog = None
        if bk is not None:
            got = linear_layout(k.ctx.alg, [b.name for b in k.out_fields])
            prog = None if got is None else simd_linear.linear_program(bk, *got)
        if prog is None:
            kind = L.lane_kind(k)
            prog = None if kind is None else L.product_program(k, kind)
            bk = None
        if prog is not None:
            out.append((k, bk, prog))
    return out


def render_simd(env, common: dict, kernels: list[Kernel], prefix: str, scalar: str,
                header: str | None, abi: ABI, batches=()) -> tuple[dict[str, str], list[dict]]:
    """({<prefix>_simd.h: text}, [(kernel name, C symbol)]) for the kernels with a SIMD form;
    nothing without a C header.  A kernel with a batch form gets the linear form
    (:mod:`pgagen.emit.simd_linear`), a product of two versors the bilinear one."""
    if header is None:
        return {}, []
    vtypes = {4: f"{prefix}_v4", 8: f"{prefix}_v8"}
    pr = CPrinter(prefix, scalar, vtypes)
    rows, widths = [], {4}
    for k, bk, prog in lane_programs(kernels, batches,
                                     lambda alg, outs: simd_linear.struct_layout(len(outs))):
        out_c = abi.c(kernel_out_key(k))
        inputs = list(k.ctx.inputs.values())
        body = pr.body(prog, [b.name for b in k.out_fields], out_c)
        if bk is not None:
            doc = (f"{k.spec.name}_simd: {k.spec.expr}, linear form on {prog.width}-lane "
                   f"vectors: columns from {prefix}_{k.spec.name}_setup ({_ops(bk.setup_ops)}, "
                   f"loop-invariant for a constant {', '.join(bk.setup_inputs)}), then "
                   f"{_terms(prog)} vector multiply-adds per call")
            widths.add(prog.width)
        else:
            kind = L.lane_kind(k)
            doc = (f"{k.spec.name}_simd: {k.spec.expr} on 4-lane vectors "
                   f"({'product of two versors' if kind == 'gp' else 'V X ~V as two products'})")
        rows.append({"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_simd",
                     "scalar_name": f"{prefix}_{k.spec.name}", "c_out": out_c,
                     "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs),
                     "c_args": ", ".join(i.name for i in inputs), "doc": doc, "body": body})
    if not rows:
        return {}, []
    name = f"{prefix}_simd.h"
    text_ = env.get_template("c/simd.h.j2").render(
        **dict(common, scalar=scalar), guard=f"{prefix.upper()}_SIMD_H", header=header,
        vtype=vtypes[4], shuf=pr.shuf, bytes=L.LANES * (4 if scalar == "float" else 8),
        wide=[(vtypes[w], w * (4 if scalar == "float" else 8)) for w in sorted(widths) if w > 4],
        itype="int" if scalar == "float" else "long long", forms=rows)
    return {name: text_}, [{"name": r["name"], "c": r["c_name"]} for r in rows]


def _ops(ops: dict[str, int]) -> str:
    return ", ".join(f"{n} {op}" for op, n in ops.items() if n)


def _terms(prog: L.Program) -> int:
    """The vector multiply-adds of a linear program (the element fields it multiplies)."""
    return prog.counts({n for n, _ in prog.binds})["mul"]


def add_to_manifest(files: dict[str, str], simd_files: dict[str, str], entries: list[dict]
                    ) -> None:
    """Record the header in manifest.json (files.c_simd) and each kernel's ``simd`` form in
    its "soa" entry, where ``pgagen verify`` finds the forms."""
    if not entries:
        return
    data = json.loads(files["manifest.json"])
    data["files"]["c_simd"] = next(iter(simd_files))
    soa = data.setdefault("soa", [])
    for e in entries:
        row = next((r for r in soa if r["name"] == e["name"]), None)
        if row is None:
            row = {"name": e["name"], "forms": {}}
            soa.append(row)
        row["forms"]["simd"] = {"c": e["c"]}
    files.update(simd_files)
    files["manifest.json"] = json.dumps(data, indent=1) + "\n"
