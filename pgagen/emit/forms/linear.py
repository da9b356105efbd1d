"""Emit: the linear lane grid of a sandwich (docs/design.md §7), language-neutral: the
``<k>_simd`` and ``<k>_vec4`` forms of kernels with a batch split (one motor on many lines /
points / planes, called one element at a time), printed by the targets.

A normalized versor's sandwich V X Ṽ is linear in X (guided tour eq. (76)-(77)): every output is
Σ_j A_ij(V) X_j + t_i(V).  The batch split (:mod:`pgagen.optimize.batch`) already computes
the A_ij and t_i once per versor (``<k>_setup``); this form lays them out as columns, one
vector per element field with the outputs in struct order (4 or 8 lanes), and computes

    r = t + X_0 · column_0 + X_1 · column_1 + ...

as a chain of vector multiply-adds (X_j broadcast from its field: a load, no shuffle).  The
setup and the columns depend only on V, so when the kernel is called in a loop with a
constant V the compiler hoists them out of it (loop-invariant code motion), and each call
costs one vector multiply-add per element field: 6 for a line on 8 lanes, 3 for a point.
A single call costs the setup besides (its ops are in the comment).
"""

from __future__ import annotations

from pgagen.core import poly as P
from pgagen.emit.abi import field_name

MAX_LANES = 8

def lanes_for(n: int) -> int | None:
    """The vector width holding n output fields (4 or 8 lanes; None past 8)."""
    return 4 if n <= 4 else MAX_LANES if n <= MAX_LANES else None


def columns(bk) -> tuple[list[str], dict[str | None, list[tuple[int, str | int]]]] | None:
    """(output fields, {element field or None for the constant: [(output lane, term)]}),
    a term a setup field (``"-c3"`` with its sign) or an integer constant; None when an
    output is not linear in the single element input."""
    if len(bk.element) != 1:
        return None
    actx, elem = bk.apply_ctx, bk.element[0]
    outs = [b.name for b in bk.kernel.out_fields]
    cols: dict[str | None, list[tuple[int, str | int]]] = {}
    for lane, out in enumerate(outs):
        for m, c in bk.apply_polys.get(out, {}).items():
            ex = P.monomial_exponents(m)
            if c != int(c) or any(e != 1 for e in ex.values()):
                return None
            setup = [actx.vars[i].blade for i in ex if actx.vars[i].input == "S"]
            xs = [actx.vars[i].blade for i in ex if actx.vars[i].input == elem]
            if len(setup) > 1 or len(xs) > 1 or len(setup) + len(xs) != len(ex):
                return None
            if setup:
                term: str | int = ("-" if c < 0 else "") + setup[0]
                if abs(c) != 1:
                    return None
            else:
                term = int(c)
            cols.setdefault(xs[0] if xs else None, []).append((lane, term))
    return outs, cols


def grid(bk, lane, zero: str, place=None):
    """(output fields, the element input, lanes, [(element field or None for the constant
    column, the column's lanes printed by ``lane``, ``zero`` elsewhere)]) in the order the
    sums take them; None where the linear form does not apply.  The outputs are in struct
    order on 4 or 8 lanes, or where ``place(outputs)`` -> (lane of each output, lanes) puts
    them (GLSL: the vec4 blocks of :func:`pgagen.emit.lanes.layout`)."""
    got = columns(bk)
    if got is None:
        return None
    outs, cols = got
    width = lanes_for(len(outs))
    if width is None or not cols:
        return None
    at = list(range(len(outs)))
    if place is not None:
        at, width = place(outs)
    elem = bk.setup_ctx.inputs[bk.element[0]]
    rows = []
    for f in (o for o in [None, *elem.fields] if o in cols):
        vals = [zero] * width
        for ln, term in cols[f]:
            vals[at[ln]] = lane(term)
        rows.append((f, vals))
    return outs, elem, width, rows


def setup_field(term: str, struct: str) -> str:
    """A setup field as C/Rust/GLSL text: ``S.c3``, or ``-S.c3`` for the term "-c3"."""
    return f"-{struct}.{field_name(term[1:])}" if term.startswith("-") else \
        f"{struct}.{field_name(term)}"


