"""Emit: the linear SIMD form of a sandwich, ``<k>_simd`` for kernels with a batch form
(issue 14, item 1: one motor on many lines / points / planes, called one element at a time).

A normalized versor's sandwich V X Ṽ is linear in X (seed eq. (76)-(77)): every output is
Σ_j A_ij(V) X_j + t_i(V).  The batch split (:mod:`pgagen.optimize.batch`) already computes
the A_ij and t_i once per versor (``<k>_setup``); this form lays them out as columns, one
vector per element field and output block, and computes

    r = t + X_0 · column_0 + X_1 · column_1 + ...

as a chain of vector multiply-adds (X_j broadcast from its field: a load, no shuffle).  The
setup and the columns depend only on V, so when the kernel is called in a loop with a
constant V the compiler hoists them out of it (loop-invariant code motion), and each call
costs one vector multiply-add per element field: 6 for a line on 8 lanes, 3 for a point.
A single call costs the setup besides (its ops are in the comment).

The lane program (:mod:`pgagen.emit.lanes`) is built for an output layout: C puts the
outputs in struct order on one vector of 4 or 8 lanes (:func:`struct_layout`: a line's 6
multiply-adds on one 512-bit vector), GLSL in the vec4 blocks of the output kind
(:func:`pgagen.emit.lanes.layout`), each block keeping only its columns that are not zero
(a line's Euclidean block reads only the element's Euclidean fields: 3 terms, then 6).
"""

from __future__ import annotations

from pgagen.core import poly as P
from pgagen.emit.lanes import (LANES, Add, Builder, Field, Mul, Operand, Pack, Program, Setup,
                               Zero, layout)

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


def linear_program(bk, out_layout: list[int | None], width: int) -> Program | None:
    """The lane program of the linear form (None where it does not apply): the setup S,
    then per output block of ``width`` lanes (placed by ``out_layout``) its columns
    ``k<n>`` (those not zero in the block) and ``v`` = k_const + X_0 k_0 + X_1 k_1 + ...,
    left to right: a chain of multiply-adds, the fewest vector operations per call."""
    got = columns(bk)
    if got is None:
        return None
    outs, cols = got
    if not cols or len(outs) > MAX_LANES:
        return None
    elem = bk.setup_ctx.inputs[bk.element[0]]
    elay = layout(bk.kernel.ctx.alg, elem.fields)
    epos = {f: i for i, f in enumerate(elay) if f is not None}
    em = Builder(width)
    em.let(Setup(bk.name, tuple(bk.setup_inputs)), name="S")
    order = [o for o in [None, *elem.fields] if o in cols]
    nblk, n, vecs = len(out_layout) // width, 0, []
    for b in range(nblk):
        lane_of = {f: i for i, f in enumerate(out_layout[b * width:(b + 1) * width])
                   if f is not None}
        total = None
        for f in order:
            vals: list[str | int] = [0] * width
            for out, term in cols[f]:
                if out in lane_of:
                    vals[lane_of[out]] = term
            if all(v == 0 for v in vals):
                continue
            k = em.let(Pack(tuple(vals)), name=f"k{n}")
            n += 1
            x = elem.fields.index(f) if f is not None else None
            term = k if f is None else Mul(Field(elem.name, f, *divmod(epos[x], LANES),
                                                 len(elay) // LANES), k)
            total = term if total is None else Add(total, term)
        vecs.append(em.let(total if total is not None else Zero(),
                           name="v" if nblk == 1 else f"v{b}"))
    return Program(em.binds, Operand(vecs, list(out_layout), width=width), width)


def struct_layout(n: int) -> tuple[list[int | None], int] | None:
    """The C layout of n outputs: one vector of 4 or 8 lanes in struct order (None past 8)."""
    width = lanes_for(n)
    return None if width is None else (list(range(n)) + [None] * (width - n), width)
