"""Emit: explicit-SIMD single-shot kernels beside the library, the C
printer of the lane programs (:mod:`pgagen.emit.lanes`; GLSL: :mod:`pgagen.emit.glsl_vec4`).

For the kernels that users call one at a time (a geometric product of two versors, motor ∘
motor in a dependent chain; a normalized motor on a line or point called in a loop), a C
header ``<prefix>_simd.h`` (including ``<prefix>.h``) gets ``<k>_simd``: the same signature
as the scalar kernel (inputs and result by value, the same structs), computed on GCC/Clang
vector extensions behind ``#if defined(__GNUC__) || defined(__clang__)``; any other compiler
calls the scalar kernel.  A kernel with a batch split gets the linear form of
:mod:`pgagen.emit.simd_linear` (its lane grid, outputs in struct order on one vector of 4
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
from pgagen.emit import simd_linear
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.manifest import form_doc, form_entry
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
                header: str | None, abi: ABI, batches=()) -> tuple[dict[str, str], list[dict]]:
    """({<prefix>_simd.h: text}, [(kernel name, C symbol)]) for the kernels with a SIMD form;
    nothing without a C header.  A kernel with a batch form gets the linear form
    (:mod:`pgagen.emit.simd_linear`), a product of two versors the bilinear one."""
    if header is None:
        return {}, []
    vtypes = {4: f"{prefix}_v4", 8: f"{prefix}_v8"}
    pr = SimdPrinter(prefix, scalar, vtypes[4])
    shuf = pr.shuf
    by_name = {bk.name: bk for bk in batches}
    rows, widths = [], {4}
    for k in kernels:
        out_c = abi.c(kernel_out_key(k))
        inputs = list(k.ctx.inputs.values())
        bk = by_name.get(k.spec.name)
        body, executes = None, ""
        width = simd_linear.lanes_for(len(k.out_fields)) or 0
        got = simd_linear.linear_body(bk, prefix, vtypes.get(width, ""), scalar,
                                      ", ".join(bk.setup_inputs), out_c) if bk else None
        if got is not None:
            body, terms = got
            executes = (f"{k.spec.expr}, linear form on {width}-lane vectors: "
                        f"columns from {prefix}_{k.spec.name}_setup ({ops_text(bk.setup_ops)}, "
                        f"loop-invariant for a constant {', '.join(bk.setup_inputs)}), then "
                        f"{terms} vector multiply-adds per call")
            widths.add(width)
        kind = L.lane_kind(k) if body is None else None
        prog = L.product_program(k, kind) if kind is not None else None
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
        batch = simd_linear.batch_form(bk, abi, prefix, scalar) if bk and kind is None \
            else None
        if batch is not None:                # two elements per 8-lane vector (AoS)
            rows.append(dict(batch, form="batch_simd"))
            widths.add(8)
    if not rows:
        return {}, []
    name = f"{prefix}_simd.h"
    text = env.get_template("c/simd.h.j2").render(
        **dict(common, scalar=scalar), guard=f"{prefix.upper()}_SIMD_H", header=header,
        vtype=vtypes[4], shuf=shuf, bytes=LANES * (4 if scalar == "float" else 8),
        wide=[(vtypes[w], w * (4 if scalar == "float" else 8)) for w in sorted(widths) if w > 4],
        itype="int" if scalar == "float" else "long long", forms=rows)
    return {name: text}, [{"name": r["name"], "form": r["form"], "c": r["c_name"],
                           "executes": r["executes"]} for r in rows]


def _vector_ops(ops: dict[str, int]) -> str:
    """What a bilinear body executes (:func:`pgagen.emit.lanes.vector_ops`)."""
    return (f"{ops['mul'] - ops['signs']} vector multiply-adds, {ops['signs']} sign multiplies, "
            f"{ops['perm']} shuffles, {ops['splats']} broadcasts of struct fields")


def add_to_manifest(data: dict, simd_files: dict[str, str], entries: list[dict]) -> None:
    """Record the header in the manifest ``data`` (files.c_simd) and each kernel's ``simd``
    form in its "forms" entry, where ``pgagen verify`` finds the forms."""
    if not entries:
        return
    if simd_files:
        data["files"]["c_simd"] = next(iter(simd_files))
    for e in entries:                   # {"name", and "c" and/or "rust": the symbol}
        form = form_entry(data, e["name"], e.get("form", "simd"))
        form.update({lang: e[lang] for lang in ("c", "rust") if lang in e})
        if "executes" in e:                 # the C form's account where there is one
            form.setdefault("executes", e["executes"])
