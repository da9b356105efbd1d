"""Optimize: quotient pairs cancel before the program is built and counted (docs/design.md
§6, §11).

A reciprocal r = 1/q (a ``recip`` variable of the derivation) that multiplies a multiple of
its own divisor cancels: r^e (q S + T) = r^(e-1) S + r^e T.  The divisor is recognized as
q itself or as a ``poly`` variable defined as q (a materialized sub-kernel), and the part
q S is found by division of polynomials by q (lex order of the packed monomial codes); the
rewrite is kept only where it removes terms.  The identity holds wherever the kernel's
division is defined, so the result is exact; a reciprocal that no longer occurs is dropped
with its division when the program keeps only live definitions.
"""

from __future__ import annotations

from fractions import Fraction

from pgagen.core import poly as P
from pgagen.symbolic.multivector import Context

#: rewrites per polynomial at most (each removes terms, so this is never reached in practice)
MAX_ROUNDS = 64


def cancel_quotients(ctx: Context, polys: dict) -> dict:
    """``polys`` (any key -> polynomial) with every quotient pair r^e q cancelled."""
    divisors = _divisors(ctx)
    if not divisors:
        return polys
    return {key: _cancel(p, divisors) for key, p in polys.items()}


def _divisors(ctx: Context) -> dict[int, list[P.Poly]]:
    """Reciprocal variable -> the polynomials that are its divisor: q, and every ``poly``
    variable defined as q."""
    out = {}
    for i, var in enumerate(ctx.vars):
        if var.op == "recip":
            q = var.args[0]
            out[i] = [q] + [P.var(j) for j, other in enumerate(ctx.vars)
                            if other.op == "poly" and other.args[0] == q]
    return out


def _cancel(p: P.Poly, divisors: dict[int, list[P.Poly]]) -> P.Poly:
    for _ in range(MAX_ROUNDS):
        for r, qs in divisors.items():
            new = _cancel_one(p, r, qs)
            if new is not None:
                p = new
                break
        else:
            return p
    return p


def _cancel_one(p: P.Poly, r: int, qs: list[P.Poly]) -> P.Poly | None:
    """One rewrite r^e (q S + T) -> r^(e-1) S + r^e T of p, None if none removes terms."""
    shift = P.BITS * r
    by_power: dict[int, P.Poly] = {}
    for m, c in p.items():
        e = (m >> shift) & P.MASK
        by_power.setdefault(e, {})[m - (e << shift)] = c
    for e in sorted(by_power):
        if e == 0:
            continue
        rest = by_power[e]
        for q in qs:
            quotient, remainder = _divide(rest, q)
            if quotient and len(remainder) < len(rest):
                out = P.add(P.mul(remainder, _power(r, e)), P.mul(quotient, _power(r, e - 1)))
                for k, part in by_power.items():
                    if k != e:
                        P.add_into(out, P.mul(part, _power(r, k)))
                return out
    return None


def _power(r: int, e: int) -> P.Poly:
    return {e << (P.BITS * r): 1} if e else P.const(1)


def _divide(a: P.Poly, q: P.Poly) -> tuple[P.Poly, P.Poly]:
    """(S, T) with a = q S + T, no term of T divisible by q's leading monomial (the
    division algorithm of multivariate polynomials by one divisor)."""
    lead = max(q)
    lead_c = Fraction(q[lead])
    rem, quotient, remainder = dict(a), {}, {}
    while rem:
        m = max(rem)
        c = rem.pop(m)
        if not P.divides(lead, m):
            remainder[m] = c
            continue
        t = {m - lead: P.normalize_coef(Fraction(c) / lead_c)}
        P.add_into(quotient, t)
        for mq, cq in q.items():
            if mq != lead:
                P.add_into(rem, {m - lead + mq: -t[m - lead] * cq})
    return quotient, remainder
