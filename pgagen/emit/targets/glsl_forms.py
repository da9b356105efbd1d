"""Emit target GLSL's vec4-block forms (docs/design.md §7): :class:`Vec4Printer`, the GLSL
printer of the same lane programs as the C ``<k>_simd``: the bilinear programs of
:mod:`pgagen.emit.lanes` and the linear form's lane grid
(:func:`pgagen.emit.forms.linear.grid`, outputs placed in blocks).

Layout, one rule for every kind (:func:`pgagen.emit.lanes.layout`): the fields in vec4
blocks, zero-padded; where it takes no more blocks, the fields without e0 in the first
block(s) and those with e0 in the next, the e0 part in the order of its Euclidean duals
(s | e0123, e23 | e01, e31 | e02, e12 | e03); otherwise in struct order.  One block is a
``vec4``, two a ``mat2x4`` whose columns are the blocks (``dvec4``/``dmat2x4`` in the
double library).  3D: a motor ``mat2x4(vec4(s, e23, e31, e12), vec4(e0123, e01, e02,
e03))``, a line ``mat2x4(vec4(e23, e31, e12, 0), vec4(e01, e02, e03, 0))``, a point
``vec4(e123, e032, e013, e021)``, a rotor, translator or plane a vec4 in struct order.
Every library (float, double, ES 3.10) gets ``<prefix>_<kind>_to_vec4(struct)`` and
``<prefix>_<kind>_from_vec4(blocks)`` for the kinds the forms use, and
``<prefix>_<k>_vec4(blocks...)`` for the kernels that get ``<k>_simd`` in C: products of
two versors, a motor on a line (two products), and the sandwiches with a batch split in
the linear form (columns from the library's ``<k>_setup`` of the converted versor, one
multiply-add per element field and output block; a line's Euclidean block takes 3, its
e0 block 6).  A kernel with a value of more than two blocks (the 16 fields of a 4D motor
take four) gets no vec4 form; its manifest "soa" entry says so (``offered: false`` and why).

Printing: a load is the parameter's block (``a[0]``), a broadcast a scalar component times
a vec4 (``b[1].y * a[0].yxwz``), an in-block permutation a swizzle, lanes from two blocks
a vec4 constructor, signs a constant vec4 multiplied in.  Plain ``a * b + c``, not
``fma()``: ES 3.10 has no ``fma()`` (it needs ES 3.20 or EXT_gpu_shader5), and outside a
``precise`` expression GLSL lets the compiler contract a * b + c into a fused
multiply-add where the hardware has one, which is all ``fma()`` promises without
``precise``; one text then serves the three libraries.  The sum trees of the lane
program are kept (balanced, early-ready terms first), so its dependency depth is the
C form's.  On GPUs that execute vec4 arithmetic lane by lane (and on llvmpipe, which
vectorizes across invocations) the form executes the program's vector operations ×4
scalar lanes, zero lanes included; its gain is the storage (16-byte blocks for SSBOs and
uniforms, no per-field loads).  ``pgagen verify`` runs every form (manifest ``"forms"``
form ``vec4``, one key per GLSL library) against the reference on the kernel's samples.
"""

from __future__ import annotations

from pgagen.emit import lanes as L
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.forms.linear import grid, setup_field
from pgagen.emit.manifest import form_doc
from pgagen.optimize.cost import ops_text
from pgagen.optimize.kernel import Kernel
from pgagen.optimize.jacobian import is_derivative

SWIZZLE = "xyzw"
#: the most vec4 blocks of one value (a mat2x4's columns)
MAX_BLOCKS = 2


class Vec4Printer(L.LanePrinter):
    """GLSL vec4 text of lane-program nodes and linear lane grids (float or double); ``ref``
    prints a binding (inline where :meth:`body` inlines it)."""

    def __init__(self, prefix: str, scalar: str):
        d = scalar == "double"
        self.ref = str
        self.prefix, self.suffix = prefix, "lf" if d else ""
        self.vt, self.mt = ("dvec4", "dmat2x4") if d else ("vec4", "mat2x4")

    def blocks_type(self, n: int) -> str:
        """The type of n blocks."""
        return self.vt if n == 1 else self.mt

    @staticmethod
    def block(var: str, blk: int, nblocks: int) -> str:
        """Block ``blk`` of a value of ``nblocks`` blocks."""
        return var if nblocks == 1 else f"{var}[{blk}]"

    def lit(self, v: int) -> str:
        """An integer constant as a literal of the scalar type."""
        return f"{v}.0{self.suffix}"

    @staticmethod
    def declare(type_: str, name: str, value: str) -> str:
        """A local's declaration (a language with other syntax overrides it)."""
        return f"{type_} {name} = {value};"

    @staticmethod
    def param(type_: str, name: str) -> str:
        """A parameter of a function."""
        return f"{type_} {name}"

    def visit_Field(self, x: L.Field) -> str:
        """One field: a component of its block."""
        return f"{self.block(x.var, x.blk, x.nblocks)}.{SWIZZLE[x.lane]}"

    def visit_Load(self, x: L.Load) -> str:
        """A block of an input."""
        return self.block(x.var, x.blk, x.nblocks)

    def visit_Splat(self, x: L.Splat) -> str:
        """A field (a scalar, broadcast by GLSL's arithmetic) or a component of a binding."""
        return self.expr(x.field) if x.field is not None else \
            f"{self.ref(x.src)}.{SWIZZLE[x.lane]}"

    def visit_LaneScale(self, x: L.LaneScale) -> str:
        """A vector of integer coefficients times x."""
        return f"{self.vt}({', '.join(self.lit(c) for c in x.coefs)}) * {self.ref(x.x)}"

    def visit_Zero(self, x: L.Zero) -> str:
        """The zero vector."""
        return f"{self.vt}({self.lit(0)})"

    def visit_Shuf(self, x: L.Shuf) -> str:
        """A swizzle where the lanes come from one block, else a vec4 constructor."""
        ref = self.ref
        xs, ys = ref(x.x), ref(x.y)
        if x.x == x.y or all(i < L.LANES for i in x.idx) or all(i >= L.LANES for i in x.idx):
            src = xs if x.x == x.y or x.idx[0] < L.LANES else ys
            return f"{src}.{''.join(SWIZZLE[i % L.LANES] for i in x.idx)}"
        lanes = [f"{xs if i < L.LANES else ys}.{SWIZZLE[i % L.LANES]}" for i in x.idx]
        return f"{self.vt}({', '.join(lanes)})"

    def _return(self, vecs: list[str]) -> str:
        return f"return {self.mt}({', '.join(vecs)});" if len(vecs) > 1 else \
            f"return {vecs[0]};"

    def body(self, prog: L.LaneProgram) -> tuple[list[str], dict]:
        """(statements of ``<k>_vec4``, vector operation counts) of a bilinear program:
        loads and broadcasts inline, the other live bindings as locals, the result blocks
        returned."""
        nodes = dict(prog.binds)
        inline = (L.Load, L.Splat)

        def ref(n: str) -> str:
            return self.expr(nodes[n]) if isinstance(nodes[n], inline) else n

        self.ref = ref
        binds = [(n, self.expr(x)) for n, x in prog.binds if not isinstance(x, inline)]
        self.ref = str
        ret = self._return(prog.result.vecs)
        kept = L.live(binds, ret)
        return [self.declare(self.vt, n, e) for n, e in kept] + [ret], \
            prog.counts({n for n, _ in kept})

    def linear(self, bk, alg, conv: dict[str, str]) -> tuple[list[str], dict] | None:
        """(statements, counts) of the linear form: the lane grid of
        :func:`pgagen.emit.forms.linear.grid` with the outputs in their vec4 blocks, per block
        its columns that are not zero there (equal columns bound once) and one multiply-add
        per element field; None where the linear form does not apply."""
        lay = L.layout(alg, [b.name for b in bk.kernel.out_fields])
        pos = {f: i for i, f in enumerate(lay) if f is not None}
        zero = self.lit(0)
        got = grid(
            bk, lambda t: self.lit(t) if isinstance(t, int) else setup_field(t, "S"),
            zero, lambda outs: ([pos[i] for i in range(len(outs))], len(lay)))
        if got is None or len(lay) > 2 * L.LANES:
            return None
        _, elem, width, rows = got
        elay = L.layout(alg, elem.fields)
        epos = {elem.fields[f]: i for i, f in enumerate(elay) if f is not None}
        args = ", ".join(f"{conv[n]}({n})" for n in bk.setup_inputs)
        lines = [self.declare(f"{self.prefix}_{bk.name}_coefs", "S",
                              f"{self.prefix}_{bk.name}_setup({args})")]
        cols: dict[tuple, str] = {}
        vecs, n = [], {"mul": 0, "add": 0, "perm": 0}
        for b in range(width // L.LANES):
            terms = []
            for f, vals in rows:
                lanes = tuple(vals[b * L.LANES:(b + 1) * L.LANES])
                if all(v == zero for v in lanes):
                    continue
                if lanes not in cols:
                    cols[lanes] = f"_k{len(cols)}"
                    lines.append(self.declare(self.vt, cols[lanes],
                                              f"{self.vt}({', '.join(lanes)})"))
                x = None if f is None else self.block(elem.name, epos[f] // L.LANES,
                                                     len(elay) // L.LANES)
                terms.append(cols[lanes] if x is None else
                             f"{x}.{SWIZZLE[epos[f] % L.LANES]} * {cols[lanes]}")
            vecs.append("_v" if width == L.LANES else f"_v{b}")
            total = " + ".join(terms) or f"{self.vt}({zero})"
            lines.append(self.declare(self.vt, vecs[-1], total))
            n["mul"] += sum(" * " in t for t in terms)
            n["add"] += max(len(terms) - 1, 0)
        return lines + [self._return(vecs)], dict(n, cols=len(cols))


def vec4_forms(kernels: list[Kernel], batches, abi: ABI, double_ok: set[str], programs: dict,
               printer: type = Vec4Printer
               ) -> tuple[dict[str, list[dict]], dict[str, list[dict]], list[dict]]:
    """({scalar: function rows}, {scalar: conversion rows}, manifest entries) of the vec4
    forms: the kernels that get ``<k>_simd`` in C, a form in the double library when its
    kernel (and setup) are; printed by ``printer`` (a :class:`Vec4Printer`)."""
    prefix = abi.prefix
    by_name = {bk.name: bk for bk in batches}
    rows: dict[str, list[dict]] = {"float": [], "double": []}
    used: dict[str, list[str]] = {}
    entries = []
    by_key = {t.key: t for t in abi.types.values()}
    for k in kernels:
        if is_derivative(k):                # entries, not blades: no vec4 blocks
            continue
        alg, bk = k.ctx.alg, by_name.get(k.spec.name)
        keys = [i.kind for i in k.ctx.inputs.values()] + [kernel_out_key(k)]
        blades = [i.fields for i in k.ctx.inputs.values()] + [[b.name for b in k.out_fields]]
        types = [by_key.get(abi.kind_key.get(x, x)) for x in keys]
        if any(t is None or list(t.blades) != list(b) for t, b in zip(types, blades)):
            continue                        # the blocks must be the type's fields
        wide = [t for t in types if len(L.layout(alg, t.blades)) > MAX_BLOCKS * L.LANES]
        if wide:                            # a value is one vec4 or one mat2x4
            entries.append({"name": k.spec.name, "not_offered": (
                f"not offered: {prefix}_{wide[0].key} takes "
                f"{len(L.layout(alg, wide[0].blades)) // L.LANES} vec4 blocks, a vec4 form "
                f"at most {MAX_BLOCKS} (mat2x4)")})
            continue
        conv = {i.name: f"{prefix}_{t.key}_from_vec4"
                for i, t in zip(k.ctx.inputs.values(), types)}
        scalars = ["float"] + (["double"] if k.spec.name in double_ok and
                               (bk is None or f"{bk.name}_setup" in double_ok) else [])
        made = []
        for scalar in scalars:
            made.append(_function(k, bk, printer(prefix, scalar), conv, types,
                                  programs.get(k.spec.name)))
        if made[0] is None:
            continue
        for scalar, row in zip(scalars, made):
            rows[scalar].append(row)
        for t in types:
            used.setdefault(t.key, list(t.blades))
        entries.append({"name": k.spec.name, "function": f"{prefix}_{k.spec.name}_vec4",
                        "double": "double" in scalars,
                        "to_vec4": [f"{prefix}_{t.key}_to_vec4" for t in types[:-1]],
                        "from_vec4": f"{prefix}_{types[-1].key}_from_vec4",
                        "executes": made[0]["executes"]})
    alg = kernels[0].ctx.alg if kernels else None
    convs = {s: [_conversion(printer(prefix, s), alg, key, blades)
                 for key, blades in sorted(used.items())] for s in ("float", "double")}
    return rows, convs, entries


def _function(k: Kernel, bk, pr: Vec4Printer, conv: dict[str, str], types, lanes
               ) -> dict | None:
    """The template row of ``<k>_vec4``: the linear form where the kernel has a batch split,
    else the bilinear lane program ``lanes`` (its kind and program, None: neither
    applies)."""
    alg = k.ctx.alg
    got = pr.linear(bk, alg, conv) if bk is not None else None
    if got is None:
        bk = None
        if lanes is None:
            return None
        got = pr.body(lanes[1])
    body, n = got
    nb = [len(L.layout(alg, t.blades)) // L.LANES for t in types]
    return {"c_name": f"{pr.prefix}_{k.spec.name}_vec4", "body": body,
            "out_type": pr.blocks_type(nb[-1]),
            "params": ", ".join(pr.param(pr.blocks_type(b), i.name)
                                for b, i in zip(nb, k.ctx.inputs.values())),
            **form_doc(f"{k.spec.name}_vec4", _executes(k, bk, pr.prefix, n))}


def _executes(k: Kernel, bk, prefix: str, n: dict) -> str:
    """What ``<k>_vec4`` executes: its form and its vector operations."""
    if bk is not None:
        return (f"{k.spec.expr} on vec4 blocks, linear form: the "
                f"converted versor's {prefix}_{k.spec.name}_setup ({ops_text(bk.setup_ops)}), "
                f"its {n['cols']} "
                f"columns as vec4, then {n['mul']} vec4 mul and {n['add']} vec4 add (a "
                f"multiply-add per element field and output block)")
    form = "product of two versors" if L.lane_kind(k) == "gp" else "V X ~V as two products"
    return (f"{k.spec.expr} on vec4 blocks ({form}): {n['mul']} vec4 mul "
            f"(signs included), {n['add']} vec4 add, {n['perm']} swizzles or constructors")


def _conversion(pr: Vec4Printer, alg, key: str, blades: list[str]) -> dict:
    """The to_vec4 / from_vec4 pair of one type, printed by ``pr``."""
    prefix = pr.prefix
    lay = L.layout(alg, blades)
    nb = len(lay) // L.LANES
    names = [field_name(b) for b in blades]
    lanes = [lay[b * L.LANES:(b + 1) * L.LANES] for b in range(nb)]
    blocks = [f"{pr.vt}({', '.join(pr.lit(0) if i is None else 'x.' + names[i] for i in ln)})"
              for ln in lanes]
    pos = {f: i for i, f in enumerate(lay) if f is not None}
    back = [f"{pr.block('m', pos[i] // L.LANES, nb)}.{SWIZZLE[pos[i] % L.LANES]}"
            for i in range(len(blades))]
    doc = "; ".join(f"({', '.join('0' if i is None else names[i] for i in ln)})"
                    for ln in lanes)
    return {"c_name": f"{prefix}_{key}", "vtype": pr.blocks_type(nb), "doc": doc,
            "to_expr": blocks[0] if nb == 1 else f"{pr.mt}({', '.join(blocks)})",
            "from_args": ", ".join(back)}
