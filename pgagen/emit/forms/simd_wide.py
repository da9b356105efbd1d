"""Emit: the 8-lane lane program of a product of two versors whose first operand and result
are structs of 8 fields (3D motor ∘ motor, motor ∘ rotor, ...), docs/design.md §11.

The struct is one vector of 8 lanes in its own field order: one load, one store, no block
rotation.  The product, from the kernel's bilinear form (every monomial a_p b_q, as
:func:`pgagen.emit.lanes.derived_entries` reads it from the derivation), is a sum of
terms, one per coefficient b_q of the second operand: b_q (broadcast from its field) × a
permuted *with its signs*, where each lane's index picks a_p from a or from −a (one
two-source shuffle of a and its negation per term, no sign multiply; −a costs one negation
for all terms).  A term that leaves some output lanes empty (b's e0 coefficients reach only
the e0 half of a motor) picks those lanes from the zero vector and its others from a
*table*: the signed lanes of a that such terms need, gathered once by one shuffle of a and
−a.  The terms are summed as a balanced tree (:func:`pgagen.emit.lanes.tree`).

The program is printed by C (:mod:`pgagen.emit.targets.c_forms`, ``<k>_simd``); the
4-lane programs of
:mod:`pgagen.emit.lanes` stay for the other products, C's fold (a chain is bound by latency,
which the 4-lane step keeps shorter) and GLSL's vec4 blocks.
"""

from __future__ import annotations

from dataclasses import dataclass

from pgagen.emit import lanes as L
from pgagen.optimize.kernel import Kernel

WIDE = 8
#: the names the printer binds: the first operand as one vector, the zero vector
OPERAND, ZERO = "_a", "_z"


@dataclass(frozen=True)
class Negated:
    """−x, lane by lane."""
    x: str


@dataclass(frozen=True)
class Zeros:
    """The zero vector of ``lanes`` lanes."""
    lanes: int


@dataclass
class WideProgram:
    """Bindings (name, node) in order (:data:`OPERAND` and :data:`ZERO`, the loaded first
    operand and the zero vector, are bound by the printer) and the result's sum of
    products."""

    binds: list[tuple[str, object]]
    result: object
    terms: int

    def counts(self) -> dict[str, int]:
        """What one product executes: ``mul`` vector multiplies (one per term), ``add`` the
        vector adds of the tree (a multiply and an add contract into one FMA), ``perm``
        shuffles, ``neg`` negations, ``splats`` broadcasts of struct fields."""
        return {"mul": self.terms, "add": _adds(self.result),
                "perm": sum(isinstance(x, L.Shuf) for _, x in self.binds),
                "neg": sum(isinstance(x, Negated) for _, x in self.binds),
                "signs": 0, "splats": self.terms}


def _adds(x) -> int:
    if isinstance(x, L.Add):
        return 1 + _adds(x.l) + _adds(x.r)
    if isinstance(x, L.Paren):
        return _adds(x.x)
    return 0


def applies(k: Kernel) -> bool:
    """A product of two versors (``lanes.lane_kind`` "gp") whose first operand and result
    are the same 8 fields, in the same order."""
    if L.lane_kind(k) != "gp":
        return False
    a, _ = list(k.ctx.inputs.values())
    return len(a.fields) == WIDE and [x.name for x in k.out_fields] == list(a.fields)


def _terms(entries: list[L.Entry]) -> list[tuple[int, dict[int, tuple[int, int]]]] | None:
    """(b's field, {output lane: (a's field, sign)}) per term, in b's field order; None if a
    coefficient is not ±1."""
    slots: dict[tuple[int, int], dict[int, tuple[int, int]]] = {}
    for o, p, q, c in entries:
        if c not in (1, -1):
            return None
        r = 0
        while o in slots.get((q, r), {}):
            r += 1
        slots.setdefault((q, r), {})[o] = (p, c)
    return [(q, lanes) for (q, _), lanes in sorted(slots.items())]


def _signed(p: int, c: int) -> int:
    """a_p's index among the lanes of (a, −a)."""
    return p if c == 1 else WIDE + p


def wide_program(k: Kernel, b_var: str) -> WideProgram | None:
    """The 8-lane program of the product (the first operand bound as :data:`OPERAND`, the
    second read from the struct ``b_var``'s fields); None where it does not apply."""
    if not applies(k):
        return None
    entries = L.derived_entries(k)
    terms = _terms(entries) if entries is not None else None
    if not terms:
        return None
    _, b = list(k.ctx.inputs.values())
    partial = sorted({pc for _, lanes in terms if len(lanes) < WIDE for pc in lanes.values()})
    if len(partial) > WIDE:
        return None
    em = L.Builder()
    neg = em.let(Negated(OPERAND), "n")
    table = None
    if partial:
        pad = partial + partial[:1] * (WIDE - len(partial))
        table = em.let(L.Shuf(OPERAND, neg, tuple(_signed(p, c) for p, c in pad)), "t")
    prods = []
    for q, lanes in terms:
        if len(lanes) == WIDE:
            idx = tuple(_signed(*lanes[o]) for o in range(WIDE))
            src = OPERAND if idx == tuple(range(WIDE)) else em.let(L.Shuf(OPERAND, neg, idx))
        else:
            idx = tuple(partial.index(lanes[o]) if o in lanes else WIDE for o in range(WIDE))
            src = em.let(L.Shuf(table, ZERO, idx))
        prods.append(L.LaneMul(L.Field(b_var, b.fields[q], 0, q, 1), src))
    if not any(isinstance(x, L.Shuf) and neg in (x.x, x.y) for _, x in em.binds):
        em.binds = [(n, x) for n, x in em.binds if n != neg]
    return WideProgram(em.binds, L.tree(prods), len(prods))
