"""Derive stage: closed-form exp, log, sqrt, pow and bivector split for d ≤ 3 (guided
tour §5.6, §6.6, §7), exp and sqrt in 4D (De Keninck and Roelfs, *Normalization, Square
Roots, and the Exponential and Logarithmic Maps in Geometric Algebras of Less than 6D*).

All formulas are written with the algebra's own products (so no sign is typed by hand) in
terms of a bivector's two invariants

    x = -⟨B B⟩₀  (the squared Euclidean norm, α² below)
    h = ⟨B B⟩_I / 2  (half its pseudoscalar part; zero in d ≤ 2),

using B = (α + βI) L with L² = -1, I L = L I, I² = 0 (eq. 66-68).  Special cases near zero
are guarded selects with series forms, so nothing divides by a value near zero:

* exp(B) = cos α + sa B + h g B I + h sa I, sa = sin α / α, g = (sa - cos α)/α²  (eq. 103,
  108); series for α² < 1e-2; a vanishing bivector (α = 0) gives 1 + B (eq. 101).
* log(M) for a normalized motor (eq. 106-114, 107): a = ⟨M⟩₀ = cos α and s² = x = 1 - a²
  (eq. 108 with the Study condition), α = acos a — the guided tour's eq. (110) atan(s/a) — less π
  when a < 0, so it returns the logarithm of whichever of ±M has ⟨M⟩₀ ≥ 0
  (exp(log M) = ±M) and gives α = π/2 at ⟨M⟩₀ = 0 without dividing by it;
  log M = k ⟨M⟩₂ + p f ⟨M⟩₂ I with k = α/s, f = (a k - 1)/s², p = ⟨M⟩₄; series in s² for
  s² < 1e-2 (near pure translations, where log M = ⟨M⟩₂, eq. 107, and near α = π for -M),
  so acos is only used where its condition number 1/s is at most 10.
* sqrt(M) for a normalized motor, eq. (90): (1 + M)(1 - ⟨M⟩₄ I/(2(1 + ⟨M⟩₀)))/√(2(1 + ⟨M⟩₀));
  in 2D this is eq. (92); 1 + ⟨M⟩ is computed as s²/(1 - ⟨M⟩) when ⟨M⟩ < 0, so it keeps
  its precision near ⟨M⟩ = -1.  M = -1 itself is excluded, as in the guided tour.
* pow(M, t) = exp(t log M).
* split(B, 0) / split(B, 1): the Euclidean line B + (h/x) B I and the vanishing line
  -(h/x) B I of eq. (71) (B∧B̃ = -2hI, B·B̃ = x); a vanishing B (x = 0) is all vanishing line.

In 4D a bivector is the sum of two commuting simple ones and B² = −x + W a Study number
(W = B∧B, W² scalar): :func:`exp4`; sqrt(M) = normalize(1 + M) with the Study-number
normalize.  log, pow and split in 4D, and everything in d ≥ 5 (where B∧B no longer squares to
a scalar), raise a clear error rather than emit something wrong.
"""

from __future__ import annotations

import math
from fractions import Fraction as Q

from pgagen.core import poly as P
from pgagen.symbolic import multivector as S
from pgagen.simplify.sandwich import unit_versor
from pgagen.symbolic.multivector import MV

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
PI = Q(math.pi)             # the double nearest π, exactly (prints as 3.141592653589793)
ZERO_EPS = Q(1, 10 ** 30)  # x below which a bivector counts as vanishing


def _check_dim(a: MV, name: str, top: int = 3) -> None:
    if a.alg.d > top:
        raise S.DeriveError(f"{name}: closed form implemented for d ≤ {top} only "
                            f"(this is {a.alg.d}D)")


def _series(x: P.Poly, coefs: list[Q]) -> P.Poly:
    """Σ c_i x^i."""
    out: P.Poly = {}
    power: P.Poly = P.const(1)
    for c in coefs:
        P.add_into(out, power, c)
        power = P.mul(power, x)
    return out


def _select_below(ctx: S.Context, x: P.Poly, eps: Q, then: P.Poly, other: P.Poly,
                  hint: str) -> P.Poly:
    return ctx.define("select<", x, P.const(eps), then, other, hint=hint)


def _quadvector(alg) -> int | None:
    """The mask of the grade-4 pseudoscalar I = e0123 (3D only; in d ≤ 2 bivectors square
    to scalars)."""
    return alg.pseudoscalar if alg.n == 4 else None


def _pseudo(a: MV) -> MV:
    return MV(a.ctx, {a.alg.pseudoscalar: P.const(1)})


def _invariants(b: MV, x_form: P.Poly | None = None) -> tuple[P.Poly, P.Poly]:
    """(x, h): x = -⟨BB⟩₀, h = ⟨BB⟩_I / 2 as materialized variables; ``x_form`` is an equal
    form of x (under the assumptions) used instead when it is smaller."""
    ctx = b.ctx
    bb = S.gp(b, b)
    x = P.scale(bb.terms.get(0, {}), -1)
    if x and x_form is not None and _size(x_form) < _size(x):
        x = x_form
    x = ctx.define("poly", x, hint="x")
    q = _quadvector(b.alg)
    h = ctx.define("poly", P.scale(bb.terms.get(q, {}), Q(1, 2)), hint="h") if q else {}
    return x, h


def _bivector(b: MV, name: str) -> None:
    if b.grades() - {2}:
        raise S.DeriveError(f"{name} needs a bivector argument (grade 2 only)")


def exp(b: MV) -> MV:
    """exp(B) of a bivector (eq. 103, 108; in 4D :func:`exp4`): a normalized motor."""
    _check_dim(b, "exp", 4)
    if not b.terms:
        return MV.scalar(b.ctx, 1)
    _bivector(b, "exp")
    if b.alg.d == 4:
        return exp4(b)
    ctx = b.ctx
    x, h = _invariants(b)
    alpha = S.sqrt_of(ctx, x)
    ca = ctx.define("cos", alpha, hint="c")
    sn = ctx.define("sin", alpha, hint="s")
    sa = _select_below(ctx, x, SERIES_EPS,
                       _series(x, SIN_OVER),
                       ctx.define("div", sn, alpha, hint="s"), "sa")
    out = b.scale(sa) + MV(ctx, {0: ca})
    if h:
        g = _select_below(ctx, x, SERIES_EPS,
                          _series(x, G_SERIES),
                          ctx.define("div", P.add(sa, ca, -1), x, hint="g"), "g")
        hg = ctx.define("poly", P.mul(h, g), hint="hg")
        pss = b.alg.pseudoscalar
        out = out + S.gp(b, _pseudo(b)).scale(hg) + MV(ctx, {pss: P.mul(h, sa)})
    out.unit = True
    return out


def _check_motor(m: MV, name: str) -> None:
    if m.grades() - {0, 2, 4}:
        raise S.DeriveError(f"{name} needs a motor (grades 0, 2, 4)")
    if not unit_versor(m):
        raise S.DeriveError(f"{name}(M) needs a normalized motor: declare M:normalized, "
                            f"or use {name}(normalize(M))")


def _sinc(ctx: S.Context, t2: P.Poly, hint: str) -> tuple[P.Poly, P.Poly]:
    """(cos t, sin t / t) of t = sqrt(t2) ≥ 0, the series below SERIES_EPS."""
    t = S.sqrt_of(ctx, t2)
    sinc = _select_below(ctx, t2, SERIES_EPS, _series(t2, SIN_OVER),
                         ctx.define("div", ctx.define("sin", t, hint=hint), t, hint=hint), hint)
    return ctx.define("cos", t, hint=hint), sinc


def _study_series(a: P.Poly, c: P.Poly, first: int) -> tuple[P.Poly, P.Poly]:
    """f(a + W) = f₀ + f₄ W for W² = c and f(z) = Σ zⁿ/(2n + first)! (first 0: cos √−z,
    1: sin √−z / √−z), from (a + W)ⁿ⁺¹ = (a Eₙ + c Oₙ) + (Eₙ + a Oₙ) W; 7 terms (|z| < 0.02)."""
    even, odd = P.const(1), {}
    f0: P.Poly = {}
    f4: P.Poly = {}
    for n in range(7):
        k = Q(1, math.factorial(2 * n + first))
        P.add_into(f0, even, k)
        P.add_into(f4, odd, k)
        even, odd = P.add(P.mul(a, even), P.mul(c, odd)), P.add(even, P.mul(a, odd))
    return f0, f4


def _materialized(mv: MV) -> MV:
    """mv with each coefficient a defined variable (so squares of them stay sums of
    squares)."""
    return MV(mv.ctx, {m: mv.ctx.define("poly", p, hint="h") for m, p in mv.terms.items()})


def exp4(b: MV) -> MV:
    """exp(B) of a 4D bivector, its invariant decomposition into commuting simple parts
    B = B₁ + B₂ (angles α₁, α₂) written with the Study number B² = −x + W, W = B∧B,
    W² = w² (w its e1234 part): exp B = c₀ + c₄ W + (s₀ + s₄ W) B with
    c₀ = cos α₁ cos α₂, c₄ = ½ sinc α₁ sinc α₂, s₀ = ½(sinc P + sinc Q),
    s₄ = (sinc Q − sinc P)/(P² − Q²) = ½(cos α₂ sinc α₁ − cos α₁ sinc α₂)/(PQ), where
    P = α₁ + α₂, Q = α₁ − α₂ are the norms of B's self-dual and anti-self-dual parts
    (sums of squares, no cancellation).  Branches: x < 1e-2 the series in (−x, w²)
    (a vanishing B gives 1 + B); s₄ in whichever form has the larger denominator
    (2|w| for a near-isoclinic B, PQ for a near-simple one)."""
    ctx, alg = b.ctx, b.alg
    bb = S.gp(b, b)
    x = ctx.define("poly", P.scale(bb.terms.get(0, {}), -1), hint="x")
    big = S.grade(bb, 4)
    i4 = alg.pseudoscalar & ~(1 << alg.degenerate)
    if not x:                                  # an ideal bivector: B² = 0
        return MV.scalar(ctx, 1) + b
    eu = MV(ctx, {m: p for m, p in b.terms.items() if not m & (1 << alg.degenerate)})
    dual = S.gp(eu, MV(ctx, {i4: P.const(1)}))
    p2, q2 = (ctx.define("poly", P.scale(S.gp(h, h).terms.get(0, {}), Q(-1, 2)), hint="p")
              for h in (_materialized(eu - dual), _materialized(eu + dual)))
    p_, q_ = S.sqrt_of(ctx, p2), S.sqrt_of(ctx, q2)
    a1 = P.scale(P.add(p_, q_), Q(1, 2))
    a2 = ctx.define("poly", P.scale(P.add(p_, q_, -1), Q(1, 2)), hint="a")
    (ca1, sa1), (ca2, sa2) = _sinc(ctx, P.mul(a1, a1), "u"), _sinc(ctx, P.mul(a2, a2), "v")
    sp_, sq_ = _sinc(ctx, p2, "p")[1], _sinc(ctx, q2, "q")[1]
    diff = ctx.define("poly", P.add(p2, q2, -1), hint="d")          # P² − Q² = ±2w
    iso = ctx.define("div", P.add(sq_, sp_, -1), diff, hint="s")
    simple = ctx.define("div", P.scale(P.add(P.mul(ca2, sa1), P.mul(ca1, sa2), -1), Q(1, 2)),
                        S.sqrt_of(ctx, P.mul(p2, q2)), hint="s")
    s4 = ctx.define("select<", P.mul(p2, q2), P.mul(diff, diff), iso, simple, hint="s")
    c = S.gp(big, big).terms.get(0, {})
    (c0s, c4s), (s0s, s4s) = (_study_series(P.scale(x, -1), c, f) for f in (0, 1))
    c0 = _select_below(ctx, x, SERIES_EPS, c0s, P.mul(ca1, ca2), "c")
    c4 = _select_below(ctx, x, SERIES_EPS, c4s, P.scale(P.mul(sa1, sa2), Q(1, 2)), "c")
    s0 = _select_below(ctx, x, SERIES_EPS, s0s, P.scale(P.add(sp_, sq_), Q(1, 2)), "s")
    s4 = _select_below(ctx, x, SERIES_EPS, s4s, s4, "s")
    out = MV.scalar(ctx, 1).scale(c0) + big.scale(c4) + b.scale(s0) + \
        S.gp(big, b).scale(s4)
    out.unit = True
    return out


def _motor_parts(m: MV, name: str) -> tuple[P.Poly, MV, P.Poly]:
    _check_dim(m, name)
    _check_motor(m, name)
    q = _quadvector(m.alg)
    return m.scalar_part(), S.grade(m, 2), (m.terms.get(q, {}) if q else {})


def log(m: MV) -> MV:
    """Logarithm of a normalized motor (eq. 108-114; eq. 107 for translations).

    For a normalized motor eq. (108) gives ⟨M⟩₀ = cos α and x = sin² α = 1 - ⟨M⟩₀² (the
    Study condition), so α = acos⟨M⟩₀ and 1/sin α = sqrt(1/x) (one division, one square
    root); α - π when ⟨M⟩₀ < 0 is eq. (110)'s atan(s/a), the logarithm of -M."""
    a, w, p = _motor_parts(m, "log")
    ctx = m.ctx
    if not w.terms:
        return MV(ctx)
    # x = 1 - a² by the Study condition, under the strategy that reduces with it
    study = P.add(P.const(1), P.mul(a, a), -1) if ctx.strategy.reduce else None
    x, _ = _invariants(w, study)
    if not x:                                # no Euclidean bivectors (d = 1): eq. (107),
        return w.scale(a)                    # log(±(1 + B)) = ±B with a = ±1
    principal = ctx.alg.rules.log == "principal"
    alpha = ctx.define("acos", a, hint="a")
    if not principal:
        alpha = ctx.define("select<", a, {}, P.add(alpha, P.const(PI), -1), alpha, hint="a")
    r2 = ctx.define("recip", x, hint="r")
    r = S.sqrt_of(ctx, r2)

    def near_zero(series: P.Poly, general: P.Poly, hint: str) -> P.Poly:
        """The series for x < SERIES_EPS, else the general form; the principal log takes
        the series only where ⟨M⟩₀ > 0 (near ⟨M⟩₀ = -1 it is the log of -M)."""
        small = _select_below(ctx, x, SERIES_EPS, series, general, hint)
        return ctx.define("select<", a, {}, general, small, hint=hint) if principal else small

    k = near_zero(P.mul(a, _series(x, K_SERIES)),
                  ctx.define("poly", P.mul(alpha, r), hint="k"), "k")
    out = w.scale(k)
    if p:
        f = near_zero(_series(x, F_SERIES),
                      ctx.define("poly", P.mul(P.add(P.mul(a, k), P.const(-1)), r2),
                                 hint="f"), "f")
        pf = ctx.define("poly", P.mul(p, f), hint="pf")
        out = out + S.gp(w, _pseudo(m)).scale(pf)
    return out


def _size(p: P.Poly) -> int:
    """Total degree summed over the terms (a cost proxy for choosing between equal forms)."""
    return sum(P.degree(mono) for mono in p)


def sqrt(m: MV) -> MV:
    """Square root of a normalized motor, eq. (90) (eq. 92 when ⟨M⟩₄ = 0); in 4D
    normalize(1 + M): 1 + M = √M (√M + √M~) with a Study number in the brackets, which the
    Study-number normalize removes (M ≠ −1 and no rotation by π, as in 3D)."""
    if m.alg.d == 4:
        _check_motor(m, "sqrt")
        out = S.normalize(m + MV.scalar(m.ctx, 1))
        out.unit = True
        return out
    a, w, p = _motor_parts(m, "sqrt")
    ctx = m.ctx
    # q = 1 + ⟨M⟩ cancels as ⟨M⟩ → -1; there use q = s²/(1 - ⟨M⟩) (a² + s² = 1)
    x, _ = _invariants(w) if w.terms else ({}, {})
    q = P.add(a, P.const(1))
    if x:
        q = ctx.define("select<", a, {}, ctx.define("div", x, P.add(P.const(1), a, -1),
                                                    hint="q"), q, hint="q")
    n = S.scalar_inverse(ctx, S.sqrt_of(ctx, P.scale(q, 2)), "1 + ⟨M⟩")
    one_plus = m + MV.scalar(ctx, 1)
    one_plus.terms[0] = q
    out = one_plus.scale(n)
    if p:
        n3 = ctx.define("poly", P.mul(P.mul(n, n), n), hint="n")
        v = P.scale(P.mul(p, n3), -1)
        out = out + S.gp(one_plus, _pseudo(m)).scale(v)
    out.unit = True
    return out


def pow_(m: MV, t: MV) -> MV:
    """M^t = exp(t log M) for a scalar t."""
    if not t.is_scalar():
        raise S.DeriveError("pow(M, t) needs a scalar exponent t")
    return exp(log(m).scale(t.scalar_part()))


def split(b: MV, k: MV | None = None) -> MV:
    """split(B, 0): Euclidean line part, split(B, 1): vanishing line part (eq. 66-71)."""
    _check_dim(b, "split")
    if k is None or not k.is_scalar() or P.const_value(k.scalar_part()) not in (0, 1) \
            or not P.is_const(k.scalar_part()):
        raise S.DeriveError("split(B, k) needs k = 0 (Euclidean line) or 1 (vanishing line)")
    _bivector(b, "split")
    ctx = b.ctx
    x, h = _invariants(b)
    vanishing: dict[int, P.Poly] = {}
    if h:                                    # 3D: the vanishing line (h/x) B I
        ratio = ctx.define("div", P.scale(h, -1), x, hint="h")   # ½(B∧B̃)/(B·B̃) = -h/x
        for mask, coef in S.gp(b, _pseudo(b)).terms.items():
            vanishing[mask] = _select_below(ctx, x, ZERO_EPS, b.terms.get(mask, {}),
                                            P.mul(ratio, coef), "v")
    else:                                    # d ≤ 2: every bivector is a blade
        for mask, coef in b.terms.items():
            vanishing[mask] = _select_below(ctx, x, ZERO_EPS, coef, {}, "v")
    van = MV(ctx, vanishing)
    return van if P.const_value(k.scalar_part()) == 1 else b - van

