"""Emit: explicit-SIMD single-shot kernels beside the library (issue 14, item 1).

For the kernels that users call one at a time (a geometric product of two versors, motor ∘
motor in a dependent chain; a normalized motor on a line or point called in a loop), a C
header ``<prefix>_simd.h`` (including ``<prefix>.h``) gets ``<k>_simd``: the same signature
as the scalar kernel (inputs and result by value, the same structs), computed on GCC/Clang
vector extensions behind ``#if defined(__GNUC__) || defined(__clang__)``; any other compiler
calls the scalar kernel.  A kernel with a batch split gets the linear form of
:mod:`pgagen.emit.simd_linear`; the others below.

The lanes come from the kernel's bilinear form, not from a hand-written formula: every
operand's fields are loaded in blocks of 4 lanes (zero-padded; the e0 part in the order of
its Euclidean duals), every output block of 4 fields is Σ (one operand's coefficient
broadcast and signed) × (the other operand's coefficients permuted), one term per broadcast
coefficient, summed as a balanced tree.  A product of two versors takes its form from the
derivation (every monomial of the engine's result is a_p b_q) and broadcasts the *second*
operand: in a chain m = m a[i] the broadcasts and signs of a[i] are off the critical path,
which holds only m's in-block permutations and the sums (a block's terms that read the
earlier-ready block are summed first).  A sandwich V X Ṽ without a batch split is two such
products (V X, then its product with Ṽ, reverse signs folded in) from the algebra's product
table, X and V X broadcast, V permuted, its signs on V's side (loop-invariant).  ``pgagen
verify`` checks every ``<k>_simd`` against the reference like the scalar kernel (manifest
``"soa"`` form ``simd``).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from pgagen.core import poly as P
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit import simd_linear
from pgagen.emit.batch_forms import form_kind
from pgagen.optimize.kernel import Kernel

LANES = 4
#: (output index, index into the broadcast operand, index into the permuted operand, coef)
Entry = tuple[int, int, int, int]


@dataclass
class Operand:
    """One operand of a lane-parallel product: its vector variables (blocks of 4 lanes) and
    how many fields are real (lanes past it are zero)."""

    vecs: list[str]
    layout: list[int | None]            # lane position -> field index (None: a zero lane)
    scalars: list[str] | None = None    # the struct fields (a broadcast loads one directly)

    @property
    def pos(self) -> dict[int, int]:
        """Field index -> lane position."""
        return {f: i for i, f in enumerate(self.layout) if f is not None}


def _kind(k: Kernel) -> str | None:
    """"gp" for a product of two versors, "sandwich" for a normalized motor on a line (the
    rows of issue 14 with no batch dimension), None otherwise."""
    form = form_kind(k)                 # products of versors, sandwiches of normalized ones
    if form is None or max(len(i.fields) for i in k.ctx.inputs.values()) > 2 * LANES:
        return None
    a, b = list(k.ctx.inputs.values())
    if form == "soa":
        return "gp"
    if a.kind == "motor" and b.kind == "line" and not getattr(k.ctx.alg.rules, "anti", False):
        return "sandwich"
    return None


def derived_entries(k: Kernel) -> list[Entry] | None:
    """The bilinear form of a product kernel from its derivation: (output, a field, b field,
    coefficient) for every monomial a_p b_q; None if some monomial is not of that shape."""
    a, b = list(k.ctx.inputs.values())
    where = {}
    for i, v in enumerate(k.ctx.vars):
        if v.input in (a.name, b.name):
            inp = a if v.input == a.name else b
            where[i] = (v.input, inp.fields.index(v.blade))
    out = []
    for o, blade in enumerate(k.out_fields):
        for m, c in k.derivation.result.terms.get(blade.mask, {}).items():
            ex = P.monomial_exponents(m)
            got = dict(where[i] for i in ex if i in where and ex[i] == 1)
            if len(ex) != 2 or set(got) != {a.name, b.name} or c != int(c):
                return None
            out.append((o, got[a.name], got[b.name], int(c) * blade.sign))
    return out


def product_entries(alg, a_fields: list[str], b_fields: list[str], out_fields: list[str],
                    b_signs: list[int] | None = None) -> list[Entry]:
    """The geometric product's bilinear form on named fields (the algebra's product table
    of canonical blades, each name's sign folded in; ``b_signs`` multiply b's fields)."""
    outs = {alg.blade(f).mask: (o, alg.blade(f).sign) for o, f in enumerate(out_fields)}
    entries = []
    for p, fa in enumerate(a_fields):
        ba = alg.blade(fa)
        for q, fb in enumerate(b_fields):
            bb = alg.blade(fb)
            s, m = alg.gp_table[ba.mask][bb.mask]
            if s and m in outs:
                o, so = outs[m]
                sign = b_signs[q] if b_signs else 1
                entries.append((o, p, q, s * ba.sign * bb.sign * so * sign))
    return entries


def transpose(entries: list[Entry]) -> list[Entry]:
    """The same form with the operands' roles swapped (broadcast the other one)."""
    return [(o, q, p, c) for o, p, q, c in entries]


class Emitter:
    """Lines of one SIMD kernel body: vector loads, products, stores (names are local)."""

    def __init__(self, vtype: str, shuf: str, scalar: str):
        self.vtype, self.shuf, self.scalar = vtype, shuf, scalar
        self.lines: list[str] = []
        self.memo: dict[str, str] = {}
        self.count = 0
        self.signs_on_broadcast = False

    def let(self, expr: str, prefix: str = "t") -> str:
        """A const vector bound to ``expr`` (one binding per distinct expression)."""
        if expr in self.memo:
            return self.memo[expr]
        name = f"_{prefix}{self.count}"     # a leading _: no user name starts so
        self.count += 1
        self.lines.append(f"const {self.vtype} {name} = {expr};")
        self.memo[expr] = name
        return name

    def load(self, var: str, fields: list[str], layout: list[int | None], tag: str) -> Operand:
        """The fields of struct ``var`` in blocks of 4 lanes as ``layout`` places them."""
        names = [f"{var}.{field_name(f)}" for f in fields]
        vecs = []
        for blk in range(0, len(layout), LANES):
            lanes = ["0" if i is None else names[i] for i in layout[blk:blk + LANES]]
            vecs.append(self.let(f"({self.vtype}){{{', '.join(lanes)}}}", tag))
        return Operand(vecs, layout, scalars=names)

    def _shuffle(self, x: str, y: str, idx: list[int]) -> str:
        if idx == list(range(LANES)):
            return x
        if idx == list(range(LANES, 2 * LANES)):
            return y
        return self.let(f"{self.shuf}({x}, {y}, {', '.join(map(str, idx))})")

    def _broadcast(self, op: Operand, p: int) -> str:
        """Coefficient p of the operand in every lane: from its struct field where it has
        one (a broadcast load, no shuffle), else a shuffle of its block."""
        if op.scalars is not None:
            return self.let(f"({self.vtype}){{{', '.join([op.scalars[p]] * LANES)}}}")
        blk, lane = divmod(op.pos[p], LANES)
        return self._shuffle(op.vecs[blk], op.vecs[blk], [lane] * LANES)

    def _lit(self, value: int) -> str:
        return f"({self.scalar}){value}" if value not in (0, 1, -1) else \
            {0: "0", 1: "1", -1: "-1"}[value]

    def product(self, bc: Operand, pm: Operand, entries: list[Entry],
                out_layout: list[int | None]) -> Operand:
        """Σ over terms of (bc's coefficient p broadcast) × (pm's coefficients permuted,
        signed) for every block of the outputs (placed by ``out_layout``), one term per
        coefficient p of bc."""
        if len(pm.vecs) > 2:
            raise ValueError("simd: an operand of more than 8 fields")
        zero_lane = next((i for i, f in enumerate(pm.layout) if f is None), None)
        opos, qpos = {f: i for i, f in enumerate(out_layout) if f is not None}, pm.pos
        outs, blocks = [], []
        for blk in range(0, len(out_layout), LANES):
            slots: dict[tuple[int, int], dict[int, tuple[int, int]]] = {}
            for o, p, q, c in entries:
                ln = opos[o] - blk
                if not 0 <= ln < LANES:
                    continue
                r = 0
                while ln in slots.get((p, r), {}):
                    r += 1
                slots.setdefault((p, r), {})[ln] = (qpos[q], c)
            blocks.append([self._term(bc, pm, p, lanes, zero_lane)
                           for (p, _), lanes in sorted(slots.items())])
        for terms in _early_first(blocks, out_layout == pm.layout):
            outs.append(self.let(terms if terms else f"({self.vtype}){{0, 0, 0, 0}}", "r"))
        return Operand(outs, list(out_layout))

    def _term(self, bc: Operand, pm: Operand, p: int, lanes: dict, zero_lane
              ) -> tuple[str, set[int]]:
        """bc's coefficient p broadcast times pm permuted to the lanes' fields, the lanes'
        coefficients (signs, zeros where a lane has no such monomial) multiplied into the
        permuted side."""
        idx = [lanes[ln][0] if ln in lanes else (zero_lane if zero_lane is not None else 0)
               for ln in range(LANES)]
        coefs = [lanes[ln][1] if ln in lanes else (0 if zero_lane is None else 1)
                 for ln in range(LANES)]
        src = pm.vecs + pm.vecs[-1:] if len(pm.vecs) == 1 else pm.vecs
        perm = self._shuffle(src[0], src[1], idx)
        bcast = self._broadcast(bc, p)
        if any(c != 1 for c in coefs):
            cvec = f"({self.vtype}){{{', '.join(self._lit(c) for c in coefs)}}}"
            if self.signs_on_broadcast:
                bcast = self.let(f"{cvec} * {bcast}")
            else:
                perm = self.let(f"{cvec} * {perm}")
        srcs = {idx[ln] // LANES for ln in range(LANES) if coefs[ln]}
        return f"{bcast} * {perm}", srcs

    def store(self, res: Operand, fields: list[str]) -> list[str]:
        """r.<field> = lane of the result blocks."""
        pos = res.pos
        return [f"r.{field_name(f)} = {res.vecs[pos[i] // LANES]}[{pos[i] % LANES}];"
                for i, f in enumerate(fields)]


def layout(alg, fields: list[str]) -> list[int | None]:
    """Lane positions of the fields (None: a zero lane): in order, 4 to a block; or, where
    that takes no more blocks, the fields without e0 and those with e0 in separate blocks
    (a line's e23 e31 e12 | e01 e02 e03: each block of a product then sums only the terms
    its part has)."""
    def pad(ix: list[int]) -> list[int | None]:
        return list(ix) + [None] * (-len(ix) % LANES)

    plain = pad(list(range(len(fields))))
    e0 = 1 << alg.degenerate
    parts = [[i for i, f in enumerate(fields) if not alg.blade(f).mask & e0],
             [i for i, f in enumerate(fields) if alg.blade(f).mask & e0]]
    # the e0 part in the order of its Euclidean duals (s | e0123, e23 | e01, ...): a product
    # of two motors then has the same lane pattern in both blocks, so one signed broadcast
    # serves both (the quaternion structure of the rotor part repeats in the e0 part)
    full = (1 << alg.n) - 1
    by_mask = {alg.blade(fields[i]).mask: i for i in parts[1]}
    duals = [by_mask.get(full ^ alg.blade(fields[i]).mask) for i in parts[0]]
    if len(parts[0]) == len(parts[1]) and None not in duals:
        parts[1] = duals
    split = [x for part in parts if part for x in pad(part)]
    return split if len(split) <= len(plain) else plain


def _early_first(blocks: list[list[tuple[str, set[int]]]], chained: bool) -> list[str]:
    """Each output block's sum.  Where the result can feed the permuted operand again (a
    chain m = m a[i]), a block's terms that read only blocks with fewer terms of their own
    (ready earlier in the chain: a motor's rotor part, 4 terms, before its e0 part, 8) are
    summed first and folded into the first of the late terms, so the late terms' tree alone
    is on the chain's critical path (e0 part: 13 cycles of latency instead of 17)."""
    sizes = [len(b) for b in blocks]
    sums = []
    for ob, terms in enumerate(blocks):
        early = [t for t, src in terms
                 if chained and all(s < len(sizes) and sizes[s] < sizes[ob] for s in src)]
        late = [t for t, src in terms if t not in early]
        if early and late:
            late[0] = f"{late[0]} + ({_tree(early)})"
        sums.append(_tree(late or early) if terms else "")
    return sums


def _tree(terms: list[str]) -> str:
    """The sum of the products as a balanced tree (a dependency depth of log2 of the terms,
    not one long chain of fused multiply-adds)."""
    while len(terms) > 1:
        pairs = [f"{terms[i]} + {terms[i + 1]}" for i in range(0, len(terms) - 1, 2)]
        terms = [f"({t})" if len(terms) > 2 else t for t in pairs] + \
            (terms[-1:] if len(terms) % 2 else [])
    return terms[0]


def _reverse_sign(blade: str) -> int:
    g = 0 if blade == "1" else len(blade) - 1
    return -1 if (g // 2) % 2 else 1


def _even_blades(alg, a_fields, b_fields) -> list[str]:
    """The blades a product of these fields can be nonzero on, in storage order."""
    masks = set()
    for fa in a_fields:
        for fb in b_fields:
            s, m = alg.gp_table[alg.blade(fa).mask][alg.blade(fb).mask]
            if s:
                masks.add(m)
    return [b.name for b in alg.storage_order if b.mask in masks]


def simd_body(k: Kernel, kind: str, vtype: str, shuf: str, scalar: str, out_c: str
              ) -> list[str] | None:
    """The vector statements of ``<k>_simd`` (None when the kernel's form is not bilinear)."""
    a, b = list(k.ctx.inputs.values())
    outs = [x.name for x in k.out_fields]
    em = Emitter(vtype, shuf, scalar)
    alg = k.ctx.alg
    A = em.load(a.name, a.fields, layout(alg, a.fields), "a")
    B = em.load(b.name, b.fields, layout(alg, b.fields), "b")
    if kind == "gp":
        entries = derived_entries(k)
        if entries is None:
            return None
        em.signs_on_broadcast = True       # b's fields carry the signs, a is only permuted
        res = em.product(B, A, transpose(entries), layout(alg, outs))
    else:                                   # V X Ṽ: (V X), then (V X) Ṽ; V is the constant
        mid = _even_blades(alg, a.fields, b.fields)
        first = transpose(product_entries(alg, a.fields, b.fields, mid))
        T = em.product(B, A, first, layout(alg, mid))
        second = product_entries(alg, mid, a.fields, outs,
                                 [_reverse_sign(f) for f in a.fields])
        res = em.product(T, A, second, layout(alg, outs))
    return _live(em.lines, em.store(res, outs)) + [f"{out_c} r;"] + em.store(res, outs) + \
        ["return r;"]


def fold_body(k: Kernel, vtype: str, shuf: str, scalar: str, out_c: str) -> list[str] | None:
    """The statements of ``<k>_fold_simd(a, b[], n)`` = a b[0] b[1] ... b[n-1], the chain
    m = m b[i] with m kept in its vector blocks across the steps (a caller's loop over
    ``<k>_simd`` lets the compiler split m into scalars and rebuild its vectors every step).
    Only for a product whose result has the kind of its first operand; None otherwise."""
    a, b = list(k.ctx.inputs.values())
    outs = [x.name for x in k.out_fields]
    alg = k.ctx.alg
    entries = derived_entries(k)
    if entries is None or outs != list(a.fields) or a.kind != b.kind:
        return None
    em = Emitter(vtype, shuf, scalar)
    lay = layout(alg, a.fields)
    pre = Emitter(vtype, shuf, scalar)
    start = pre.load(a.name, a.fields, lay, "m")
    carried = [f"_m{i}" for i in range(len(start.vecs))]
    em.count = pre.count
    B = em.load("_b", b.fields, layout(alg, b.fields), "b")
    em.signs_on_broadcast = True
    res = em.product(B, Operand(carried, lay), transpose(entries), lay)
    step = _live(em.lines, res.vecs)
    body = [ln.replace(f"const {vtype} {v} =", f"{vtype} {c} =")
            for ln, v, c in zip(pre.lines, start.vecs, carried)]
    body += ["size_t i;", "for (i = 0; i < n; ++i) {", f"    const {out_c} _b = {b.name}[i];"]
    body += [f"    {ln}" for ln in step] + [f"    {c} = {v};" for c, v in zip(carried, res.vecs)]
    body += ["}", f"{out_c} r;"]
    return body + em.store(Operand(carried, lay), outs) + ["return r;"]


def _live(lines: list[str], uses: list[str]) -> list[str]:
    """The bindings that the stores need (an operand loaded but only broadcast from its
    fields is not bound: no unused variables under -Wall)."""
    need = set(re.findall(r"\b_[a-z]+\d+\b", " ".join(uses)))
    keep = []
    for line in reversed(lines):
        name, expr = re.match(r"const \S+ (\w+) = (.*);$", line).groups()
        if name in need:
            keep.append(line)
            need |= set(re.findall(r"\b_[a-z]+\d+\b", expr))
    return keep[::-1]


def render_simd(env, common: dict, kernels: list[Kernel], prefix: str, scalar: str,
                header: str | None, abi: ABI, batches=()) -> tuple[dict[str, str], list[dict]]:
    """({<prefix>_simd.h: text}, [(kernel name, C symbol)]) for the kernels with a SIMD form;
    nothing without a C header.  A kernel with a batch form gets the linear form
    (:mod:`pgagen.emit.simd_linear`), a product of two versors the bilinear one."""
    if header is None:
        return {}, []
    vtypes = {4: f"{prefix}_v4", 8: f"{prefix}_v8"}
    shuf = f"{prefix.upper()}_SHUFFLE"
    by_name = {bk.name: bk for bk in batches}
    rows, widths = [], {4}
    for k in kernels:
        out_c = abi.c(kernel_out_key(k))
        inputs = list(k.ctx.inputs.values())
        bk = by_name.get(k.spec.name)
        body, doc = None, ""
        if bk is not None:
            width = simd_linear.lanes_for(len(k.out_fields)) or 0
            body = simd_linear.linear_body(
                bk, prefix, vtypes.get(width, ""), scalar,
                ", ".join(n for n in bk.setup_inputs), out_c)
            doc = (f"{k.spec.name}_simd: {k.spec.expr}, linear form on {width}-lane vectors: "
                   f"columns from {prefix}_{k.spec.name}_setup ({_ops(bk.setup_ops)}, "
                   f"loop-invariant for a constant {', '.join(bk.setup_inputs)}), then "
                   f"{_terms(body)} vector multiply-adds per call")
            widths.add(width)
        kind = _kind(k) if body is None else None
        if kind is not None:
            body = simd_body(k, kind, vtypes[4], shuf, scalar, out_c)
            doc = (f"{k.spec.name}_simd: {k.spec.expr} on 4-lane vectors "
                   f"({'product of two versors' if kind == 'gp' else 'V X ~V as two products'}"
                   f"): {_vector_ops(body)}") if body else ""
        if body is None:
            continue
        rows.append({"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_simd",
                     "form": "simd", "c_out": out_c,
                     "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs),
                     "fallback": f"return {prefix}_{k.spec.name}("
                                 f"{', '.join(i.name for i in inputs)});",
                     "doc": doc, "body": body})
        fold = _fold_row(k, prefix, vtypes[4], shuf, scalar, abi) if kind == "gp" else None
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
                           "executes": r["doc"].split(": ", 1)[1]} for r in rows]


def _fold_row(k: Kernel, prefix: str, vtype: str, shuf: str, scalar: str, abi: ABI
              ) -> dict | None:
    """The template row of ``<k>_fold_simd`` (None where :func:`fold_body` does not apply)."""
    out_c = abi.c(kernel_out_key(k))
    fold = fold_body(k, vtype, shuf, scalar, out_c)
    if fold is None:
        return None
    a, b = list(k.ctx.inputs.values())
    return {"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_fold_simd",
            "form": "fold_simd", "c_out": out_c,
            "c_params": f"{abi.c(a.kind)} {a.name}, const {abi.c(b.kind)} *{b.name}, size_t n",
            "fallback": f"size_t i;\n    for (i = 0; i < n; ++i) {a.name} = "
                        f"{prefix}_{k.spec.name}({a.name}, {b.name}[i]);\n    return {a.name};",
            "doc": f"{k.spec.name}_fold_simd: {a.name} {b.name}[0] {b.name}[1] ... "
                   f"{b.name}[n-1], the chain m = m {b.name}[i] with m in vector registers: "
                   f"per step {_vector_ops(fold)}",
            "body": fold}


def _vector_ops(body: list[str]) -> str:
    """What a bilinear body executes: vector multiply-adds (the products in the sums), sign
    multiplies and shuffles."""
    sums = [ln for ln in body if re.match(r"const \S+ _r\d+ = ", ln)]
    products = sum(ln.split(" = ", 1)[1].count(" * ") for ln in sums)
    signs = sum(bool(re.search(r"= \(\w+\)\{[^}]*\} \* ", ln)) for ln in body)
    shuffles = sum("_SHUFFLE(" in ln for ln in body)
    fields = sum(bool(re.search(r"= \(\w+\)\{(\w+\.\w+)(, \1)+\};", ln)) for ln in body)
    return (f"{products} vector multiply-adds, {signs} sign multiplies, {shuffles} shuffles, "
            f"{fields} broadcasts of struct fields")


def _ops(ops: dict[str, int]) -> str:
    return ", ".join(f"{n} {op}" for op, n in ops.items() if n)


def _terms(body: list[str]) -> int:
    """The vector multiply-adds of a linear body (the element fields it multiplies)."""
    return next(line for line in body if line.startswith("const") and " _v = " in line
                ).count(" * ")


def add_to_manifest(files: dict[str, str], simd_files: dict[str, str], entries: list[dict]
                    ) -> None:
    """Record the header in manifest.json (files.c_simd) and each kernel's ``simd`` form in
    its "soa" entry, where ``pgagen verify`` finds the forms."""
    if not entries:
        return
    data = json.loads(files["manifest.json"])
    if simd_files:
        data["files"]["c_simd"] = next(iter(simd_files))
    soa = data.setdefault("soa", [])
    for e in entries:                   # {"name", and "c" and/or "rust": the symbol}
        row = next((r for r in soa if r["name"] == e["name"]), None)
        if row is None:
            row = {"name": e["name"], "forms": {}}
            soa.append(row)
        form = row["forms"].setdefault(e.get("form", "simd"), {})
        form.update({lang: e[lang] for lang in ("c", "rust") if lang in e})
        if "executes" in e:                 # the C form's account where there is one
            form.setdefault("executes", e["executes"])
    files.update(simd_files)
    files["manifest.json"] = json.dumps(data, indent=1) + "\n"
