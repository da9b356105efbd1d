"""Derive stage: the closed forms of 4D PGA (De Keninck and Roelfs, *Normalization, Square
Roots, and the Exponential and Logarithmic Maps in Geometric Algebras of Less than 6D*,
2022): exp of a bivector, log and sqrt of a normalized motor, the bivector split.

In 4D a bivector B is the sum of two commuting simple bivectors B₁ + B₂ (the invariant
decomposition) and B² = −x + W is a Study number: W = B∧B is of grade 4 and W² = w² a
scalar (w its e1234 coefficient).  A normalized motor's ⟨M⟩₀ + ⟨M⟩₄ is a Study number too,
and every Study number z = z₀ + z₄ u (u = W/w, u² = 1) acts through its two eigenvalues
z₀ ± z₄: the Euclidean part of M is a pair of unit quaternions (M's parts on the
projectors (1 ± e1234)/2) with scalars c± = ⟨M⟩₀ ± ⟨M⟩_e1234 and squared sines
σ± = ½‖G_E ± G_E e1234‖² (G_E the Euclidean part of ⟨M⟩₂, a sum of squares).  Each
formula below is a function of (c₊, σ₊) and (c₋, σ₋), and what multiplies ⟨M⟩₄ is a
divided difference of the two, written in a form that does not cancel.  Special cases are
real branches (docs/design.md §6), labelled in the kernel's field names where they can be.
"""

from __future__ import annotations

import math
from fractions import Fraction as Q

from pgagen.core import poly as P
from pgagen.derive.closed_series import (ASIN_OVER, SERIES_EPS, SIN_OVER, ZERO_EPS,
                                         labelled, materialized, select_below, series,
                                         sinc_pair)
from pgagen.symbolic import multivector as S
from pgagen.symbolic.multivector import MV

NEAR_ONE = Q(-99, 100)      # sin² θ − cos θ below which θ/sin θ is its series: for a
                            # quaternion cos θ > 0.9966, sin² θ < 0.0067
NEAR_SIMPLE = Q(1, 10 ** 4)  # ⟨M⟩_e1234² below which the log's divided difference is the
                             # near-simple form
#: x cot x in x²: 2²ⁿ B₂ₙ x²ⁿ/(2n)! (truncation below 1e-17 for x² < 0.0101)
X_COT = [Q(1), Q(-1, 3), Q(-1, 45), Q(-2, 945), Q(-1, 4725), Q(-2, 93555), Q(-1382, 638512875)]
ISOCLINIC = Q(1, 10 ** 20)  # P²Q² / x² below which a bivector's two angles count as equal


def _e1234(alg) -> int:
    """The mask of e1234, the Euclidean pseudoscalar."""
    return alg.pseudoscalar & ~(1 << alg.degenerate)


def _euclidean(mv: MV) -> MV:
    return MV(mv.ctx, {m: p for m, p in mv.terms.items() if not m & (1 << mv.alg.degenerate)})


def _half_norms(e: MV, plus: str, minus: str) -> tuple[P.Poly, P.Poly]:
    """(σ₊, σ₋) = ½‖E ± E e1234‖² of a Euclidean bivector E: the squared norms of its
    self-dual and anti-self-dual parts, sums of squares (labelled ``plus``, ``minus``)."""
    ctx = e.ctx
    dual = S.gp(e, MV(ctx, {_e1234(e.alg): P.const(1)}))
    return tuple(labelled(ctx, P.scale(S.gp(h, h).terms.get(0, {}), Q(-1, 2)), what, "p")
                 for h, what in ((materialized(e + dual), plus), (materialized(e - dual), minus)))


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
    ctx = b.ctx
    b = materialized(b)                        # a derived B (pow, exp of log) as variables
    bb = S.gp(b, b)
    x = labelled(ctx, P.scale(bb.terms.get(0, {}), -1), "x = ‖B‖²", "x")
    big = S.grade(bb, 4)
    if not x:                                  # an ideal bivector: B² = 0
        return MV.scalar(ctx, 1) + b
    q2, p2 = _half_norms(_euclidean(b), "(α₁ - α₂)²", "(α₁ + α₂)²")
    p_, q_ = S.sqrt_of(ctx, p2), S.sqrt_of(ctx, q2)
    a1 = P.scale(P.add(p_, q_), Q(1, 2))
    a2 = ctx.define("poly", P.scale(P.add(p_, q_, -1), Q(1, 2)), hint="a")
    (ca1, sa1) = sinc_pair(ctx, labelled(ctx, P.mul(a1, a1), "α₁²", "u"), "u")
    (ca2, sa2) = sinc_pair(ctx, labelled(ctx, P.mul(a2, a2), "α₂²", "v"), "v")
    sp_, sq_ = sinc_pair(ctx, p2, "p")[1], sinc_pair(ctx, q2, "q")[1]
    diff = ctx.define("poly", P.add(p2, q2, -1), hint="d")          # P² − Q² = ±2w
    iso = ctx.define("div", P.add(sq_, sp_, -1), diff, hint="s")
    simple = ctx.define("div", P.scale(P.add(P.mul(ca2, sa1), P.mul(ca1, sa2), -1), Q(1, 2)),
                        S.sqrt_of(ctx, P.mul(p2, q2)), hint="s")
    s4 = ctx.define("select<", labelled(ctx, P.mul(diff, diff), "(2 (B∧B).e1234)²", "s"),
                    labelled(ctx, P.mul(p2, q2), "(α₁² - α₂²)²", "s"), simple, iso, hint="s")
    c = ctx.define("poly", S.gp(big, big).terms.get(0, {}), hint="w")   # W² = w², a scalar
    (c0s, c4s), (s0s, s4s) = (_study_series(P.scale(x, -1), c, f) for f in (0, 1))
    c0 = select_below(ctx, x, SERIES_EPS, c0s, P.mul(ca1, ca2), "c")
    c4 = select_below(ctx, x, SERIES_EPS, c4s, P.scale(P.mul(sa1, sa2), Q(1, 2)), "c")
    s0 = select_below(ctx, x, SERIES_EPS, s0s, P.scale(P.add(sp_, sq_), Q(1, 2)), "s")
    s4 = select_below(ctx, x, SERIES_EPS, s4s, s4, "s")
    out = MV.scalar(ctx, 1).scale(c0) + big.scale(c4) + b.scale(s0) + \
        S.gp(big, b).scale(s4)
    out.unit = True
    return out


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


def _power(p: P.Poly, n: int) -> P.Poly:
    out = P.const(1)
    for _ in range(n):
        out = P.mul(out, p)
    return out


def _motor_eigen(m: MV) -> tuple[P.Poly, P.Poly, P.Poly, P.Poly]:
    """(⟨M⟩₀, ⟨M⟩_e1234, σ₊, σ₋) of a normalized 4D motor (the module docstring)."""
    mu = m.terms.get(_e1234(m.alg), {})
    sp, sm = _half_norms(_euclidean(S.grade(m, 2)), "sin²θ+", "sin²θ-")
    return m.scalar_part(), mu, sp, sm


def sqrt4(m: MV) -> MV:
    """√M = (1 + M)(2(1 + ⟨M⟩₀ + ⟨M⟩₄))^(−1/2) for a normalized 4D motor (the paper's
    square root, eq. 90 of the guided tour in 3D): the Study number's inverse square root
    is n₀ + n₄ ⟨M⟩₄ with r± = √(2(1 + c±)), n₀ = (1/r₊ + 1/r₋)/2 and
    n₄ = −2/(r₊ r₋ (r₊ + r₋)) (its divided difference, which does not cancel).  Branch:
    1 + c± is σ±/(1 − c±) where c± < −½, so it keeps its precision near a half turn
    (M = −1 and a turn by π in one plane pair are excluded, as in 3D)."""
    ctx = m.ctx
    a0, mu, sp, sm = _motor_eigen(m)
    qs = []
    for c, s, sign in ((P.add(a0, mu), sp, "+"), (P.add(a0, mu, -1), sm, "-")):
        c = labelled(ctx, c, f"M.s {sign} M.e1234", "c")
        qs.append(ctx.define("select<", c, P.const(Q(-1, 2)),
                             ctx.define("div", s, P.add(P.const(1), c, -1), hint="q"),
                             P.add(P.const(1), c), hint="q"))
    rp, rm = (S.sqrt_of(ctx, P.scale(q, 2)) for q in qs)
    ip, im = (S.scalar_inverse(ctx, r, "1 + ⟨M⟩") for r in (rp, rm))
    n0 = P.scale(P.add(ip, im), Q(1, 2))
    n4 = ctx.define("div", P.scale(P.mul(ip, im), -2), P.add(rp, rm), hint="n")
    one_plus = m + MV.scalar(ctx, 1)
    one_plus.terms[0] = P.scale(P.add(qs[0], qs[1]), Q(1, 2))
    out = one_plus.scale(n0) + S.gp(one_plus, S.grade(m, 4)).scale(n4)
    out.unit = True
    return out


def log4(m: MV, principal: bool) -> MV:
    """log M of a normalized 4D motor: B = k₀ G + d ⟨M⟩₄ G with G = ⟨M⟩₂, the inverse of
    :func:`exp4`.  θ± = atan2(√σ±, c±) are the angles of M's two quaternions, k± = θ±/sin θ±
    (the series in σ± where σ± − c± < −0.99, i.e. θ± < 0.082), k₀ = (k₊ + k₋)/2 and
    d = (k₊ − k₋)/(c₊ − c₋), which is (A cot A − D cot D)/(sin θ₊ sin θ₋) with
    A, D = (θ₊ ± θ₋)/2 where ⟨M⟩_e1234² < 1e-4 (near-simple motors), and
    −(c₊ + c₋) Σ Kₙ (σ₊ⁿ − σ₋ⁿ)/(σ₊ − σ₋) where both θ± are that small (near the identity and
    near pure translations, where log M = ⟨M⟩₂).
    Without ``principal`` (the default profile) it is the log of whichever of ±M has
    ⟨M⟩₀ ≥ 0.  Excluded: a turn by 2π of one quaternion (θ± = π), where no log is unique."""
    ctx = m.ctx
    a0, mu, sp, sm = _motor_eigen(m)
    g = S.grade(m, 2)
    if not g.terms:
        return MV(ctx)
    sgn = P.const(1) if principal else \
        ctx.define("select<", labelled(ctx, a0, "⟨M⟩₀", "a"), {}, P.const(-1), P.const(1),
                   hint="g")
    cp = labelled(ctx, P.mul(sgn, P.add(a0, mu)), "±(M.s + M.e1234)", "c")
    cm = labelled(ctx, P.mul(sgn, P.add(a0, mu, -1)), "±(M.s - M.e1234)", "c")
    thetas, ks = [], []
    for c, s, sign in ((cp, sp, "+"), (cm, sm, "-")):
        theta = ctx.define("atan2", S.sqrt_of(ctx, s), c, hint="t")
        general = ctx.define("div", theta, S.sqrt_of(ctx, s), hint="k")
        near = labelled(ctx, P.add(s, c, -1), f"sin²θ{sign} - cos θ{sign}", "c")
        ks.append(select_below(ctx, near, NEAR_ONE, series(s, ASIN_OVER), general, "k"))
        thetas.append(theta)
    k0 = P.scale(P.mul(sgn, P.add(ks[0], ks[1])), Q(1, 2))
    dd = select_below(ctx, labelled(ctx, P.mul(mu, mu), "M.e1234^2", "m"), NEAR_SIMPLE,
                      _near_simple(ctx, thetas, sp, sm),
                      ctx.define("div", P.add(ks[0], ks[1], -1), P.add(cp, cm, -1), hint="d"),
                      "d")
    near_id = labelled(ctx, P.scale(P.add(P.add(sp, sm), P.add(cp, cm), -1), Q(1, 2)),
                       "mean of sin²θ± - cos θ±", "c")
    dd = select_below(ctx, near_id, NEAR_ONE - Q(1, 200), _identity_series(cp, cm, sp, sm),
                      dd, "d")                  # then both are below NEAR_ONE
    # ⟨M⟩₄ G is a bivector for a normalized M (its grade-4 part vanishes on the Study
    # condition), so only its grade 2 is kept
    return g.scale(k0) + S.grade(S.gp(S.grade(m, 4), g), 2).scale(dd)


def _near_simple(ctx: S.Context, thetas: list[P.Poly], sp: P.Poly, sm: P.Poly) -> P.Poly:
    """(A cot A − D cot D)/(sin θ₊ sin θ₋), A, D = (θ₊ ± θ₋)/2: the log's divided difference
    where ⟨M⟩_e1234 ≈ 0.  There sin² D ≤ |⟨M⟩_e1234| (as A ≥ |D|), so D² < 0.0101 and
    D cot D is its series (no branch)."""
    half_sum = ctx.define("poly", P.scale(P.add(*thetas), Q(1, 2)), hint="A")
    half_diff = ctx.define("poly", P.scale(P.add(*thetas, -1), Q(1, 2)), hint="D")
    a_cot = ctx.define("div", P.mul(half_sum, ctx.define("cos", half_sum, hint="A")),
                       ctx.define("sin", half_sum, hint="A"), hint="A")
    d_cot = series(P.mul(half_diff, half_diff), X_COT)
    return ctx.define("div", P.add(a_cot, d_cot, -1), S.sqrt_of(ctx, P.mul(sp, sm)), hint="d")


def _identity_series(cp: P.Poly, cm: P.Poly, sp: P.Poly, sm: P.Poly) -> P.Poly:
    """−(c₊ + c₋) Σ Kₙ Σⱼ σ₊ʲ σ₋ⁿ⁻¹⁻ʲ: (k₊ − k₋)/(c₊ − c₋) near c± = 1, with k = K(σ) the
    series of θ/sin θ in σ = sin² θ and c₊ − c₋ = (σ₋ − σ₊)/(c₊ + c₋)."""
    total: P.Poly = {}
    for n, coef in enumerate(ASIN_OVER[1:], start=1):
        for j in range(n):
            P.add_into(total, P.mul(_power(sp, j), _power(sm, n - 1 - j)), coef)
    return P.scale(P.mul(P.add(cp, cm), total), -1)


def split4(b: MV, larger: bool) -> MV:
    """The commuting simple part of a 4D bivector with the larger angle (``larger``) or the
    smaller: B₁,₂ = ½B ± (x B + B W)/(2 P Q), from B W = −2(α₁² B₂ + α₂² B₁) and
    α₁² − α₂² = PQ (the invariant decomposition; P, Q as in :func:`exp4`).  So split(B, 0)
    is a simple screw's rotation and split(B, 1) its translation along the axis, as in 3D.
    Branches: x < 1e-30 (an ideal bivector, all of it the second part) and an isoclinic B
    (P²Q² < 1e-20 x², equal angles, where any pair of orthogonal planes through its centre
    is a split): B₁ = ½(B − v B v / v²) with v the hyperplane e1 through the centre W."""
    ctx = b.ctx
    bb = S.gp(b, b)
    x = labelled(ctx, P.scale(bb.terms.get(0, {}), -1), "x = ‖B‖²", "x")
    if not x:
        return MV(ctx) if larger else b
    w = S.grade(bb, 4)
    q2, p2 = _half_norms(_euclidean(b), "(α₁ - α₂)²", "(α₁ + α₂)²")
    pq = S.sqrt_of(ctx, P.mul(p2, q2))
    ratio = ctx.define("div", P.const(Q(1, 2)), pq, hint="r")
    general = (S.gp(b, w) + b.scale(x)).scale(ratio)
    iso = _isoclinic_half(b, w)
    half = b.scale(P.const(Q(1, 2)))
    cond = labelled(ctx, P.mul(p2, q2), "(α₁² - α₂²)²", "i")
    bound = labelled(ctx, P.scale(P.mul(x, x), ISOCLINIC), "1e-20 x²", "i")
    terms: dict[int, P.Poly] = {}
    for mask in sorted(set(b.terms) | set(general.terms) | set(iso.terms)):
        gen = P.add(half.terms.get(mask, {}), general.terms.get(mask, {}), 1 if larger else -1)
        one = iso.terms.get(mask, {}) if larger else P.add(b.terms.get(mask, {}),
                                                             iso.terms.get(mask, {}), -1)
        coef = ctx.define("select<", cond, bound, one, gen, hint="b")
        terms[mask] = select_below(ctx, x, ZERO_EPS, {} if larger else b.terms.get(mask, {}), coef, "b")
    return MV(ctx, terms)


def _isoclinic_half(b: MV, w: MV) -> MV:
    """½(B − v B v / v²) with v = ⟨e0∧W⟩ e1 − ⟨e1∧W⟩ e0 the hyperplane e1 through the point W
    = B∧B (the centre of an isoclinic rotation): the part of B in a plane containing that
    hyperplane's normal, simple and commuting with the rest when B is isoclinic."""
    ctx, alg = b.ctx, b.alg
    top = alg.pseudoscalar
    e0, e1 = 1 << alg.degenerate, 1 << (1 if alg.degenerate != 1 else 0)
    at = [S.wedge(MV(ctx, {e: P.const(1)}), w).terms.get(top, {}) for e in (e0, e1)]
    v = MV(ctx, {e1: ctx.define("poly", at[0], hint="v"),
                 e0: ctx.define("poly", P.scale(at[1], -1), hint="v")})
    inv = S.scalar_inverse(ctx, P.mul(v.terms[e1], v.terms[e1]), "centre")
    return (b - S.gp(S.gp(v, b), v).scale(inv)).scale(P.const(Q(1, 2)))
