"""Optimize: entries of a derivative that are linear combinations of the value's own
coefficients, found exactly (docs/jacobians.md).

The left tangent Jacobian of a sandwich Y = M X M̃ is the commutator of δ with Y
(d/dt exp(tδ) Y exp(-tδ) = δY − Yδ), so each entry is a combination of Y's coefficients
with constant coefficients: given them, the Jacobian costs no multiplication.  The search
here is plain Gaussian elimination over the rationals on the expanded polynomials (reduced
modulo the normalization ideal), so it finds such combinations wherever they exist and
claims none where they do not.
"""

from __future__ import annotations

from fractions import Fraction

from pgagen.core import poly as P

#: a linear combination: value index -> coefficient, ``None`` -> the constant term
Combination = dict


def _echelon(values: list[P.Poly]) -> list[tuple[int, P.Poly, dict[int, Fraction]]]:
    """(pivot monomial, vector, combination of the values giving it) per independent
    direction of the span of ``values`` (each vector 0 on the others' pivots)."""
    basis: list[tuple[int, P.Poly, dict[int, Fraction]]] = []
    for a, v in enumerate(values):
        vec, comb = dict(v), {a: Fraction(1)}
        for m, bv, bc in basis:
            c = vec.get(m, 0)
            if c:
                vec = P.add(vec, bv, -Fraction(c) / bv[m])
                for k, x in bc.items():
                    comb[k] = comb.get(k, 0) - Fraction(c) / bv[m] * x
        vec = {m: c for m, c in vec.items() if m != 0}    # constants are free
        if not vec:
            continue
        pivot = max(vec)
        for i, (m, bv, bc) in enumerate(basis):            # keep the basis reduced
            c = bv.get(pivot, 0)
            if c:
                f = Fraction(c) / vec[pivot]
                nb = dict(bc)
                for k, x in comb.items():
                    nb[k] = nb.get(k, 0) - f * x
                basis[i] = (m, P.add(bv, vec, -f), nb)
        basis.append((pivot, vec, comb))
    return basis


def combination(basis, p: P.Poly) -> Combination | None:
    """p as Σ c_a values_a + c0, or None when it is no such combination."""
    rest, out = dict(p), {}
    for m, bv, bc in basis:
        c = rest.get(m, 0)
        if c:
            f = Fraction(c) / bv[m]
            rest = P.add(rest, bv, -f)
            for k, x in bc.items():
                out[k] = out.get(k, 0) + f * x
    if any(m != 0 for m in rest):
        return None
    out = {k: P.normalize_coef(c) for k, c in out.items() if c}
    return out


def in_terms_of(values: list[P.Poly], entries: list[list[P.Poly]]) \
        -> list[list[Combination]] | None:
    """Every entry as a combination of ``values`` (the constant term of each combination
    is fixed afterwards by the caller's exact check), or None when one entry is not."""
    basis = _echelon(values)
    out = []
    for row in entries:
        combos = []
        for p in row:
            c = combination(basis, p)
            if c is None:
                return None
            const = P.const_value(p) - sum(
                c[k] * P.const_value(values[k]) for k in c)
            if const:
                c[None] = P.normalize_coef(const)
            combos.append(c)
        out.append(combos)
    return out
