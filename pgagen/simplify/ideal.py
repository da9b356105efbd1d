"""Simplify: the normalization ideal — generators, a cached Gröbner basis, normal forms
(docs/design.md §4).

Every normalized input V contributes the coefficients of V Ṽ − 1 (for motors: unit norm and
the Study condition).  Their reduced Gröbner basis (grevlex, the ideal's variables in index
order) is computed with sympy once per generator set and cached twice: in memory, and on disk
(:mod:`pgagen.core.cache`), keyed by the pgagen version and the generators themselves, so
the basis of "a normalized 3D motor" is shared by every kernel, process and build that needs
it.  Normal forms are computed here, by multivariate division on pgagen's packed polynomials
(no sympy): on a Gröbner basis the fully reduced remainder is unique, so the result is the
one ``sympy.reduced`` gives.  A warm process (or a fresh one with a warm disk cache) therefore
never imports sympy for a reduction.
"""

from __future__ import annotations

import heapq
from fractions import Fraction

from pgagen.core import poly as P
from pgagen.core import cache
from pgagen.symbolic import multivector as S

#: exponent tuples (ivars order) and coefficients of a basis, as stored
Basis = tuple[tuple[tuple[int, ...], Fraction], ...]

_BASES: dict[str, tuple[Basis, ...]] = {}

#: a Gröbner basis is computed only for ideals in at most this many variables (a normalized
#: motor up to 4D: 16 coefficients, 0.6 s once); larger ideals (a 5D motor: 32 variables,
#: sympy's Buchberger runs for many minutes) are reduced by their generators instead, a
#: division that stays modulo the ideal but is not canonical: it helps where it pays, and
#: compile_kernel keeps the cheaper of each coefficient and its reduction
GROEBNER_MAX_VARS = 16


def ideal_generators(ctx: S.Context) -> list[P.Poly]:
    """The coefficients of V Ṽ − 1 for every normalized input V (unit points contribute
    nothing: their weight is already the constant 1)."""
    gens = []
    for name in sorted(ctx.normalized):
        inp = ctx.inputs[name]
        mv = S.MV(ctx)
        for i, var in enumerate(ctx.vars):
            if var.input == name:
                b = ctx.alg.blade(var.blade)
                mv.terms[b.mask] = P.scale(P.var(i), b.sign)
        if inp.kind == "point" and "unit" in inp.assumptions:
            continue
        mv = S.to_versor_domain(mv)          # Lengyel: Q ⟇ Q̰ = 𝟙  <=>  rc Q (rc Q)~ = 1
        n2 = S.gp(mv, S.reverse(mv))
        for m, p in n2.terms.items():
            q = P.add(p, P.const(-1)) if m == 0 else p
            if q:
                gens.append(q)
    return gens


def _exps(p: P.Poly, order: list[int]) -> list[tuple[tuple[int, ...], Fraction]]:
    return sorted((tuple((m >> (P.BITS * v)) & P.MASK for v in order), Fraction(c))
                  for m, c in p.items())


def groebner_basis(gens: list[P.Poly], ivars: list[int]) -> tuple[Basis, ...]:
    """Reduced grevlex Gröbner basis of gens (variables ivars, in that order), cached."""
    compact = tuple(tuple(_exps(g, ivars)) for g in gens)
    key = cache.key("groebner", len(ivars), compact)
    basis = _BASES.get(key)
    if basis is None:
        stored = cache.load("groebner", key)
        basis = _decode(stored) if stored is not None else None
        if basis is None:
            basis = _sympy_basis(compact, len(ivars))
            cache.store("groebner", key, _encode(basis))
        _BASES[key] = basis
    return basis


def _sympy_basis(compact: tuple, n: int) -> tuple[Basis, ...]:
    import sympy  # only here: a cached basis needs no sympy

    syms = sympy.symbols(f"v0:{n}")
    polys = [sympy.Poly.from_dict({e: sympy.Rational(c.numerator, c.denominator)
                                   for e, c in g}, syms, domain="QQ") for g in compact]
    G = sympy.groebner(polys, *syms, order="grevlex")
    return tuple(tuple((tuple(e), Fraction(int(c.p), int(c.q))) for e, c in g.terms() if c)
                 for g in G.polys)


def _encode(basis) -> list:
    return [[[list(e), str(c)] for e, c in g] for g in basis]


def _decode(data) -> tuple[Basis, ...] | None:
    try:
        return tuple(tuple((tuple(int(x) for x in e), Fraction(c)) for e, c in g)
                     for g in data)
    except (TypeError, ValueError):
        return None


def _grevlex(exps: tuple[int, ...]) -> tuple:
    """sympy's grevlex key: total degree, then the reversed negated exponents."""
    return (sum(exps), tuple(-e for e in reversed(exps)))


def reduce_poly(ctx: S.Context, p: P.Poly) -> P.Poly:
    """Normal form of p modulo the normalization ideal of ctx's normalized inputs."""
    if not ctx.normalized or P.is_const(p):
        return p
    key = tuple(sorted(ctx.normalized))
    if ctx.ideal is None or ctx.ideal[0] != key:
        gens = ideal_generators(ctx)
        ivars = sorted(set().union(*(P.variables(g) for g in gens))) if gens else []
        if len(ivars) > GROEBNER_MAX_VARS:             # the generators (see there)
            polys = [{m: Fraction(c) for m, c in g.items()} for g in gens]
        else:
            polys = [{sum(e << (P.BITS * v) for e, v in zip(exps, ivars)): c
                      for exps, c in g} for g in groebner_basis(gens, ivars)] if gens else []
        basis = []
        for g in polys:
            lm = max(g, key=lambda m: _grevlex(P.exponents(m, max(ivars) + 1)))
            basis.append((lm, g[lm], g))
        ctx.ideal = (key, ivars, basis)
    _, ivars, basis = ctx.ideal
    if not basis or not (P.variables(p) & set(ivars)):
        return p
    order = list(ivars) + sorted(P.variables(p) - set(ivars))
    return _normal_form(p, basis, order)


def _normal_form(p: P.Poly, basis: list, order: list[int]) -> P.Poly:
    """Multivariate division of p by the basis [(leading monomial, its coefficient, poly)]
    under grevlex on ``order``; the remainder collects the irreducible leading terms.  The
    leading term comes from a heap of (negated) grevlex keys, stale entries skipped."""
    keys: dict[int, tuple] = {}

    def push(m: int) -> None:
        k = keys.get(m)
        if k is None:
            e = [(m >> (P.BITS * v)) & P.MASK for v in order]
            k = keys[m] = (-sum(e), tuple(reversed(e)), m)
        heapq.heappush(heap, k)

    rest = {m: Fraction(c) for m, c in p.items()}
    heap: list[tuple] = []
    for m in rest:
        push(m)
    out: P.Poly = {}
    while heap:
        m = heapq.heappop(heap)[2]
        c = rest.pop(m, None)
        if c is None:
            continue                                  # cancelled, or a duplicate entry
        for lm, lc, g in basis:
            if P.divides(lm, m):
                shift, f = m - lm, -c / lc
                for gm, gc in g.items():
                    t = gm + shift
                    if t == m:
                        continue                      # the leading term cancels exactly
                    old = rest.get(t)
                    v = (old or 0) + f * gc
                    if v:
                        rest[t] = v
                        if old is None:
                            push(t)
                    elif old is not None:
                        del rest[t]
                break
        else:
            out[m] = P.normalize_coef(c)
    return out
