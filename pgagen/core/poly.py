"""Core stage: sparse multivariate polynomials with packed-integer monomials (fast
derivation).

A polynomial is a ``dict`` mapping a monomial code to a rational coefficient (int or
Fraction).  Variable ``i`` with exponent ``k`` contributes ``k << (BITS * i)`` to the code, so
multiplying monomials is integer addition.  This is the same idea as sympy's sparse
``PolyElement`` rings, without sympy's per-operation overhead; coefficients become sympy
objects only at the boundary (Gröbner reduction, printing).
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from typing import Iterable

BITS = 16
MASK = (1 << BITS) - 1

Poly = dict  # dict[int, int | Fraction]
Coef = int | Fraction


def const(c: Coef) -> Poly:
    """The constant polynomial c (the empty dict for 0)."""
    return {0: c} if c else {}


def var(i: int) -> Poly:
    """The polynomial of variable i."""
    return {1 << (BITS * i): 1}


def add_into(acc: Poly, p: Poly, scale: Coef = 1) -> None:
    """acc += scale * p, in place, dropping zeros."""
    for m, c in p.items():
        v = acc.get(m, 0) + scale * c
        if v:
            acc[m] = v
        else:
            acc.pop(m, None)


def add(p: Poly, q: Poly, scale: Coef = 1) -> Poly:
    """p + scale * q."""
    out = dict(p)
    add_into(out, q, scale)
    return out


def scale(p: Poly, c: Coef) -> Poly:
    """c * p."""
    if not c:
        return {}
    return {m: v * c for m, v in p.items()}


def mul_into(acc: Poly, p: Poly, q: Poly, sign: Coef = 1) -> None:
    """acc += sign * p * q, in place."""
    for ma, ca in p.items():
        cs = sign * ca
        for mb, cb in q.items():
            m = ma + mb
            v = acc.get(m, 0) + cs * cb
            if v:
                acc[m] = v
            else:
                acc.pop(m, None)


def mul(p: Poly, q: Poly) -> Poly:
    """p * q."""
    out: Poly = {}
    mul_into(out, p, q)
    return out


def single_var(m: int) -> int | None:
    """The variable index when monomial m is one variable to the first power, else None."""
    i = 0
    while m and not m & MASK:
        m >>= BITS
        i += 1
    return i if m == 1 else None


# -- monomials ----------------------------------------------------------------------------

@lru_cache(maxsize=1 << 16)
def monomial_exponents(m: int) -> dict[int, int]:
    """{variable: exponent} of monomial m (cached; do not modify the result)."""
    out, i = {}, 0
    while m:
        e = m & MASK
        if e:
            out[i] = e
        m >>= BITS
        i += 1
    return out


@lru_cache(maxsize=1 << 16)
def degree(m: int) -> int:
    """Total degree of monomial m."""
    return sum(monomial_exponents(m).values())


@lru_cache(maxsize=1 << 16)
def support(m: int) -> int:
    """Bit i set when variable i occurs in monomial m."""
    out = 0
    for i in monomial_exponents(m):
        out |= 1 << i
    return out


def poly_support(p: Poly) -> int:
    """Bit i set when variable i occurs in polynomial p."""
    out = 0
    for m in p:
        out |= support(m)
    return out


_HIGH: list[int] = [0]


def divides(a: int, b: int) -> bool:
    """Monomial a divides monomial b: with the top bit of every exponent field set in b,
    subtracting a borrows from that bit exactly where a's exponent is larger."""
    if a.bit_length() > b.bit_length():
        return False
    n = b.bit_length() // BITS + 1
    while len(_HIGH) <= n:
        _HIGH.append(_HIGH[-1] | 1 << (BITS * len(_HIGH) - 1))
    high = _HIGH[n]
    return ((b | high) - a) & high == high


def monomial_gcd(ms: list[int]) -> int:
    """Greatest common divisor of monomials (minimum exponent per variable)."""
    g = ms[0]
    for m in ms[1:]:
        out, shift, a, b = 0, 0, g, m
        while a and b:
            out |= min(a & MASK, b & MASK) << shift
            a >>= BITS
            b >>= BITS
            shift += BITS
        g = out
    return g



def is_const(p: Poly) -> bool:
    """Whether p is a constant (0 included)."""
    return not p or (len(p) == 1 and 0 in p)


def const_value(p: Poly) -> Coef:
    """The constant term of p."""
    return p.get(0, 0)


def exponents(m: int, nvars: int) -> tuple[int, ...]:
    """The exponents of the first ``nvars`` variables in monomial code m."""
    return tuple((m >> (BITS * i)) & MASK for i in range(nvars))


def variables(p: Poly) -> set[int]:
    """The indices of the variables p contains."""
    out: set[int] = set()
    for m in p:
        out.update(monomial_exponents(m))
    return out


def from_exponents(exps: Iterable[int]) -> int:
    """The monomial code of an exponent tuple."""
    code = 0
    for i, e in enumerate(exps):
        code |= e << (BITS * i)
    return code


def normalize_coef(c) -> Coef:
    """int where exact, else Fraction."""
    c = Fraction(c)
    return c.numerator if c.denominator == 1 else c


def substitute(p: Poly, values: dict[int, Poly], nvars: int) -> Poly:
    """Replace variables by polynomials (for expanding materialized intermediates)."""
    out: Poly = {}
    for m, c in p.items():
        term: Poly = {0: c}
        keep = 0
        for i, e in enumerate(exponents(m, nvars)):
            if not e:
                continue
            if i in values:
                for _ in range(e):
                    term = mul(term, values[i])
            else:
                keep += e << (BITS * i)
        if keep:
            term = {k + keep: v for k, v in term.items()}
        add_into(out, term)
    return out


def evaluate(p: Poly, point: list, nvars: int):
    """Numeric value at a point (list of numbers or numpy arrays indexed by variable)."""
    total = 0
    for m, c in p.items():
        t = float(c)
        for i, e in enumerate(exponents(m, nvars)):
            if e:
                t = t * point[i] ** e
        total = total + t
    return total
