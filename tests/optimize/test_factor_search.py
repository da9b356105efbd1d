"""The kernel search of pgagen.optimize.factor remembers, across its greedy rounds, what only
changed polynomials can alter; it must choose exactly what a search of the whole pool anew
in every round chooses: the same kernels, defined in the same order, the same rewritten
pool (so the generated libraries keep their bytes)."""

from __future__ import annotations

import pytest

from pgagen.derive.evaluate import derive
from pgagen.optimize.factor import extract_kernels
from pgagen.symbolic.multivector import Strategy

CASES = [("M >> L", 3, [("M", "motor"), ("L", "line")], [("M", "normalized")]),
         ("M >> p", 3, [("M", "motor"), ("p", "plane")], [("M", "normalized")]),
         ("M >> P", 4, [("M", "motor"), ("P", "point")], [("M", "normalized")]),
         ("A * B", 3, [("A", "motor"), ("B", "motor")], []),
         ("(A & B) ^ C", 3, [("A", "point"), ("B", "point"), ("C", "plane")], [])]


def _extract(pool: dict, first_var: int, fresh: bool):
    defined: list[dict] = []

    def define(kernel: dict) -> int:
        defined.append(dict(kernel))
        return first_var + len(defined) - 1
    return extract_kernels(pool, define, fresh=fresh), defined


@pytest.mark.parametrize("expr, dim, ins, assume", CASES)
@pytest.mark.parametrize("reduce", [False, True])
def test_remembering_search_equals_a_fresh_search_every_round(expr, dim, ins, assume, reduce):
    d = derive(expr, dim, ins, assume, Strategy(reduce=reduce and bool(assume)))
    terms = d.result.terms
    if reduce and assume:
        terms = {m: d.ctx.reduce(p) for m, p in terms.items()}
    pool = {("out", m): p for m, p in terms.items()}
    got, got_defs = _extract(pool, len(d.ctx.vars), fresh=False)
    want, want_defs = _extract(pool, len(d.ctx.vars), fresh=True)
    assert got_defs == want_defs
    assert got == want
    if expr in ("M >> L", "M >> p"):
        assert got_defs                 # these sandwiches share kernels: the test searches
