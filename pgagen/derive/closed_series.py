"""Derive stage: the scalar pieces the closed forms share (docs/design.md §6): Taylor series
in a squared angle, the guarded selects that take them near zero, and the branch labels
that print a condition in the kernel's field names."""

from __future__ import annotations

import math
from fractions import Fraction as Q

from pgagen.core import poly as P
from pgagen.symbolic import multivector as S

SERIES_EPS = Q(1, 100)     # α² (or s²) below which the series forms are used
# series to x^6: truncation error below 1e-14 at x = 1e-2; above it the general forms lose
# at most ~1e-5 (float) to cancellation
#: Taylor coefficients in x = α²: sin α/α, (sin α/α - cos α)/α²; and for a normalized motor
#: with s² = x: asin(s)/(s sqrt(1-x)) (k/a) and (sqrt(1-x) asin(s)/s - 1)/x (f)
SIN_OVER = [Q(1), Q(-1, 6), Q(1, 120), Q(-1, 5040), Q(1, 362880), Q(-1, 39916800),
            Q(1, 6227020800)]
G_SERIES = [Q(1, 3), Q(-1, 30), Q(1, 840), Q(-1, 45360), Q(1, 3991680), Q(-1, 518918400),
            Q(1, 93405312000)]
K_SERIES = [Q(1), Q(2, 3), Q(8, 15), Q(16, 35), Q(128, 315), Q(256, 693), Q(1024, 3003)]
F_SERIES = [Q(-1, 3), Q(-2, 15), Q(-8, 105), Q(-16, 315), Q(-128, 3465), Q(-256, 9009),
            Q(-1024, 45045)]
#: asin(s)/s = θ/sin θ in σ = s² = sin² θ: (2n)! / (4ⁿ (n!)² (2n + 1))
ASIN_OVER = [Q(math.factorial(2 * n), 4 ** n * math.factorial(n) ** 2 * (2 * n + 1))
             for n in range(7)]
PI = Q(math.pi)             # the double nearest π, exactly (prints as 3.141592653589793)
ZERO_EPS = Q(1, 10 ** 30)  # x below which a bivector counts as vanishing


def series(x: P.Poly, coefs: list[Q]) -> P.Poly:
    """Σ c_i x^i."""
    out: P.Poly = {}
    power: P.Poly = P.const(1)
    for c in coefs:
        P.add_into(out, power, c)
        power = P.mul(power, x)
    return out


def field_text(ctx: S.Context, p: P.Poly) -> str | None:
    """p written in the inputs' field names ('1 - M.s - M.e1234'), or None when p uses a
    derived quantity or is longer than a table cell should be."""
    terms = []
    for mono, coef in sorted(p.items(), key=lambda t: (P.degree(t[0]), t[0])):
        names = []
        for i, e in sorted(P.monomial_exponents(mono).items()):
            var = ctx.vars[i]
            if var.input is None:
                return None
            field = var.input if ctx.inputs[var.input].kind == "scalar" else \
                f"{var.input}.{'s' if var.blade == '1' else var.blade}"
            names.append(field + ("" if e == 1 else f"^{e}"))
        mag = abs(coef)
        body = "*".join(names) if names else repr(float(mag))
        if names and mag != 1:
            body = f"{float(mag)!r}*{body}"
        terms.append(("- " if coef < 0 else "+ ") + body)
    text = " ".join(terms).removeprefix("+ ") if terms else "0"
    text = "-" + text[2:] if text.startswith("- ") else text
    return text if len(text) <= 72 else None


def labelled(ctx: S.Context, p: P.Poly, meaning: str, hint: str) -> P.Poly:
    """p as a defined variable whose branch label is p in field names, else ``meaning``."""
    if P.is_const(p):
        return p
    i = ctx.new_var(f"{hint}{len(ctx.vars)}", op="poly", args=(p,),
                    label=field_text(ctx, p) or meaning)
    return P.var(i)


def select_below(ctx: S.Context, x: P.Poly, eps: Q, then: P.Poly, other: P.Poly,
                 hint: str) -> P.Poly:
    """then where x < eps, else other (a real branch, docs/design.md §6)."""
    return ctx.define("select<", x, P.const(eps), then, other, hint=hint)


def sinc_pair(ctx: S.Context, t2: P.Poly, hint: str) -> tuple[P.Poly, P.Poly]:
    """(cos t, sin t / t) of t = sqrt(t2) ≥ 0, the series below SERIES_EPS."""
    t = S.sqrt_of(ctx, t2)
    sinc = select_below(ctx, t2, SERIES_EPS, series(t2, SIN_OVER),
                        ctx.define("div", ctx.define("sin", t, hint=hint), t, hint=hint), hint)
    return ctx.define("cos", t, hint=hint), sinc


def materialized(mv: S.MV) -> S.MV:
    """mv with each coefficient a defined variable (so squares of them stay sums of
    squares)."""
    return S.MV(mv.ctx, {m: mv.ctx.define("poly", p, hint="h") for m, p in mv.terms.items()})
