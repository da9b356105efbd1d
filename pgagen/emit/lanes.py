"""Emit: lane programs, the one definition of the explicit-SIMD kernels.

A lane program is a straight list of vector bindings on blocks of lanes: loads of an
operand's fields in blocks (zero-padded, placed by :func:`layout`), broadcasts of one
coefficient, in-block or two-block permutations, sign/coefficient vectors, and sums of
products (balanced trees), ending in result blocks.  It is built once here (products of two
versors and sandwiches as two products, from the kernel's bilinear form; the linear form of
a sandwich with a batch split is the lane grid of :mod:`pgagen.emit.simd_linear`, printed
by C, Rust and GLSL alike) and printed per language: C vector extensions
(:mod:`pgagen.emit.simd_forms`, ``<k>_simd``) and GLSL vec4 (:mod:`pgagen.emit.glsl_vec4`,
``<k>_vec4``).  The nodes say what a binding computes, the printers how: a broadcast is a
shuffle or a scalar, a permutation a shuffle or a swizzle.

The lanes come from the kernel's bilinear form, not from a hand-written formula: every
output block of 4 fields is Σ (one operand's coefficient broadcast and signed) × (the other
operand's coefficients permuted), one term per broadcast coefficient, summed as a balanced
tree.  A product of two versors takes its form from the derivation (every monomial of the
engine's result is a_p b_q) and broadcasts the *second* operand: in a chain m = m a[i] the
broadcasts and signs of a[i] are off the critical path, which holds only m's in-block
permutations and the sums (a block's terms that read the earlier-ready block are summed
first).  A sandwich V X Ṽ without a batch split is two such products (V X, then its product
with Ṽ, reverse signs folded in) from the algebra's product table, X and V X broadcast, V
permuted, its signs on V's side (loop-invariant).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from pgagen.core import poly as P
from pgagen.emit.soa_forms import form_kind
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel

LANES = 4
#: (output index, index into the broadcast operand, index into the permuted operand, coef)
Entry = tuple[int, int, int, int]


# -- the nodes (hashable: one binding per distinct node) -------------------------------------

@dataclass(frozen=True)
class Load:
    """Block ``blk`` (of ``nblocks``) of input ``var``: its fields per lane (None: zero)."""
    var: str
    blk: int
    nblocks: int
    fields: tuple


@dataclass(frozen=True)
class Field:
    """One field of an input as a scalar: at lane ``lane`` of its block ``blk``."""
    var: str
    blade: str
    blk: int
    lane: int
    nblocks: int


@dataclass(frozen=True)
class Splat:
    """Lane ``lane`` of vector ``src`` in every lane (``field``: the input field it is)."""
    src: str
    lane: int
    field: Field | None = None


@dataclass(frozen=True)
class Shuf:
    """Lanes of x (0..3) and y (4..7) by index."""
    x: str
    y: str
    idx: tuple


@dataclass(frozen=True)
class LaneScale:
    """An integer coefficient per lane times x."""
    coefs: tuple
    x: str


@dataclass(frozen=True)
class Zero:
    """The zero vector."""


@dataclass(frozen=True)
class LaneMul:
    """a × b (a: a binding or a scalar Field, b: a binding)."""
    a: object
    b: str


@dataclass(frozen=True)
class Add:
    """l + r (printed without parentheses; see Paren)."""
    l: object
    r: object


@dataclass(frozen=True)
class Paren:
    """(x)."""
    x: object


@dataclass
class Operand:
    """Vector bindings (blocks of 4 lanes) and the field placed in each lane."""

    vecs: list[str]
    layout: list[int | None]            # lane position -> field index (None: a zero lane)
    scalars: list[Field] | None = None  # an input's fields (a broadcast reads one directly)

    @property
    def pos(self) -> dict[int, int]:
        """Field index -> lane position."""
        return {f: i for i, f in enumerate(self.layout) if f is not None}


@dataclass
class LaneProgram:
    """Bindings (name, node) in order and the result blocks."""

    binds: list[tuple[str, object]]
    result: Operand

    def counts(self, live: set[str]) -> dict[str, int]:
        """Vector operations of the live bindings (:func:`vector_ops`)."""
        return vector_ops(self.binds, live)


def vector_ops(binds: list[tuple[str, object]], live: set[str]) -> dict[str, int]:
    """What the live bindings execute: ``mul`` vector multiplies (the products in the sums
    and the ``signs``, coefficient vectors multiplied in), ``add`` vector adds, ``perm``
    permutations and ``splats``, broadcasts of an input field."""
    n = {"mul": 0, "add": 0, "perm": 0, "signs": 0, "splats": 0}

    def walk(x):
        if isinstance(x, LaneMul):
            n["mul"] += 1
        elif isinstance(x, Add):
            n["add"] += 1
            walk(x.l)
            walk(x.r)
        elif isinstance(x, Paren):
            walk(x.x)
    for name, node in binds:
        if name in live:
            n["signs"] += isinstance(node, LaneScale)
            n["mul"] += isinstance(node, LaneScale)
            n["perm"] += isinstance(node, Shuf)
            n["splats"] += isinstance(node, Splat) and node.field is not None
            walk(node)
    return n


class Builder:
    """Builds a lane program: bindings memoized by node."""

    def __init__(self):
        self.binds: list[tuple[str, object]] = []
        self.memo: dict[object, str] = {}
        self.count = 0
        self.signs_on_broadcast = False

    def let(self, node, prefix: str = "t", name: str | None = None) -> str:
        """The binding of ``node`` (one binding per distinct node)."""
        if node in self.memo:
            return self.memo[node]
        if name is None:
            name = f"_{prefix}{self.count}"     # a leading _: no user name starts so
            self.count += 1
        self.binds.append((name, node))
        self.memo[node] = name
        return name

    def load(self, var: str, fields: list[str], lay: list[int | None], tag: str) -> Operand:
        """The fields of input ``var`` in blocks of 4 lanes as ``lay`` places them."""
        nb = len(lay) // LANES
        vecs = [self.let(Load(var, b, nb, tuple(None if i is None else fields[i]
                                                for i in lay[b * LANES:(b + 1) * LANES])), tag)
                for b in range(nb)]
        pos = {f: i for i, f in enumerate(lay) if f is not None}
        scalars = [Field(var, f, *divmod(pos[i], LANES), nb) for i, f in enumerate(fields)]
        return Operand(vecs, lay, scalars=scalars)

    def _shuffle(self, x: str, y: str, idx: list[int]) -> str:
        if idx == list(range(LANES)):
            return x
        if idx == list(range(LANES, 2 * LANES)):
            return y
        return self.let(Shuf(x, y, tuple(idx)))

    def _broadcast(self, op: Operand, p: int) -> str:
        """Coefficient p of the operand in every lane (from its input field where it has
        one: a broadcast load, no shuffle)."""
        blk, lane = divmod(op.pos[p], LANES)
        if op.scalars is not None:
            return self.let(Splat(op.vecs[blk], lane, op.scalars[p]))
        return self._shuffle(op.vecs[blk], op.vecs[blk], [lane] * LANES)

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
            outs.append(self.let(terms if terms is not None else Zero(), "r"))
        return Operand(outs, list(out_layout))

    def _term(self, bc: Operand, pm: Operand, p: int, lanes: dict, zero_lane
              ) -> tuple[LaneMul, set[int]]:
        """bc's coefficient p broadcast times pm permuted to the lanes' fields, the lanes'
        coefficients (signs, zeros where a lane has no such monomial) multiplied into the
        permuted side (or the broadcast side, ``signs_on_broadcast``)."""
        idx = [lanes[ln][0] if ln in lanes else (zero_lane if zero_lane is not None else 0)
               for ln in range(LANES)]
        coefs = [lanes[ln][1] if ln in lanes else (0 if zero_lane is None else 1)
                 for ln in range(LANES)]
        src = pm.vecs + pm.vecs[-1:] if len(pm.vecs) == 1 else pm.vecs
        perm = self._shuffle(src[0], src[1], idx)
        bcast = self._broadcast(bc, p)
        if any(c != 1 for c in coefs):
            if self.signs_on_broadcast:
                bcast = self.let(LaneScale(tuple(coefs), bcast))
            else:
                perm = self.let(LaneScale(tuple(coefs), perm))
        srcs = {idx[ln] // LANES for ln in range(LANES) if coefs[ln]}
        return LaneMul(bcast, perm), srcs


class LanePrinter(ir.Visitor):
    """The base printer of lane programs, a Visitor over their nodes like the program IR's
    printers: the sums of products are printed alike in every language; a target's lane
    printer adds the leaves (``visit_Load``, ``visit_Field``, ``visit_Splat``,
    ``visit_Shuf``, ``visit_LaneScale``, ``visit_Zero``) and ``ref``, which prints a
    binding's name."""

    def ref(self, name: str) -> str:
        """A binding by its name."""
        return name

    def expr(self, x) -> str:
        """The text of a node (a binding's name: :meth:`ref`)."""
        return self.visit(x)

    def visit_str(self, x: str) -> str:
        """A binding."""
        return self.ref(x)

    def visit_LaneMul(self, x: LaneMul) -> str:
        """a * b."""
        return f"{self.expr(x.a)} * {self.expr(x.b)}"

    def visit_Add(self, x: Add) -> str:
        """l + r."""
        return f"{self.expr(x.l)} + {self.expr(x.r)}"

    def visit_Paren(self, x: Paren) -> str:
        """(x)."""
        return f"({self.expr(x.x)})"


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


def _early_first(blocks: list[list[tuple[LaneMul, set[int]]]], chained: bool) -> list:
    """Each output block's sum (None: no terms).  Where the result can feed the permuted
    operand again (a chain m = m a[i]), a block's terms that read only blocks with fewer
    terms of their own (ready earlier in the chain: a motor's rotor part, 4 terms, before
    its e0 part, 8) are summed first and folded into the first of the late terms, so the
    late terms' tree alone is on the chain's critical path (e0 part: 13 cycles of latency
    instead of 17)."""
    sizes = [len(b) for b in blocks]
    sums = []
    for ob, terms in enumerate(blocks):
        early = [t for t, src in terms
                 if chained and all(s < len(sizes) and sizes[s] < sizes[ob] for s in src)]
        late = [t for t, src in terms if t not in early]
        if early and late:
            late[0] = Add(late[0], Paren(tree(early)))
        sums.append(tree(late or early) if terms else None)
    return sums


def tree(terms: list) -> object:
    """The sum of the products as a balanced tree (a dependency depth of log2 of the terms,
    not one long chain of fused multiply-adds)."""
    while len(terms) > 1:
        pairs = [Add(terms[i], terms[i + 1]) for i in range(0, len(terms) - 1, 2)]
        terms = [Paren(t) if len(terms) > 2 else t for t in pairs] + \
            (terms[-1:] if len(terms) % 2 else [])
    return terms[0]


# -- the bilinear forms ---------------------------------------------------------------------

def lane_kind(k: Kernel) -> str | None:
    """"gp" for a product of two versors, "sandwich" for a normalized motor on a line (the
    bench rows with no batch dimension), None otherwise."""
    form = form_kind(k)                 # products of versors, sandwiches of normalized ones
    if form is None or max(len(i.fields) for i in k.ctx.inputs.values()) > 2 * LANES:
        return None
    a, b = list(k.ctx.inputs.values())
    if form == "product":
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


def product_program(k: Kernel, kind: str) -> LaneProgram | None:
    """The lane program of a product of two versors ("gp") or of a sandwich as two products
    ("sandwich"); None when the kernel's form is not bilinear."""
    a, b = list(k.ctx.inputs.values())
    outs = [x.name for x in k.out_fields]
    em = Builder()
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
    return LaneProgram(em.binds, res)


def live(binds: list[tuple[str, str]], uses: str) -> list[tuple[str, str]]:
    """The (name, printed expression) bindings that ``uses`` needs, in order (an operand
    loaded but only broadcast from its fields is not bound: no unused variables)."""
    names = {n for n, _ in binds}
    need = set(re.findall(r"\b\w+\b", uses)) & names
    keep = []
    for name, expr in reversed(binds):
        if name in need:
            keep.append((name, expr))
            need |= set(re.findall(r"\b\w+\b", expr)) & names
    return keep[::-1]
