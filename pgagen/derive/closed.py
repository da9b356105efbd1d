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
(W = B∧B, W² scalar): exp, log, sqrt and split are :mod:`pgagen.derive.closed4`'s.  In
d ≥ 5 (where B∧B no longer squares to a scalar) they raise a clear error rather than emit
something wrong.
"""

from __future__ import annotations

from fractions import Fraction as Q

from pgagen.core import poly as P
from pgagen.derive import closed4
from pgagen.derive.closed_series import (F_SERIES, G_SERIES, K_SERIES, PI, SERIES_EPS,
                                         SIN_OVER, ZERO_EPS, select_below, series)
from pgagen.symbolic import multivector as S
from pgagen.simplify.sandwich import unit_versor
from pgagen.symbolic.multivector import MV


def _check_dim(a: MV, name: str, top: int = 3) -> None:
    if a.alg.d > top:
        raise S.DeriveError(f"{name}: closed form implemented for d ≤ {top} only "
                            f"(this is {a.alg.d}D)")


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
        return closed4.exp4(b)
    ctx = b.ctx
    x, h = _invariants(b)
    alpha = S.sqrt_of(ctx, x)
    ca = ctx.define("cos", alpha, hint="c")
    sn = ctx.define("sin", alpha, hint="s")
    sa = select_below(ctx, x, SERIES_EPS,
                       series(x, SIN_OVER),
                       ctx.define("div", sn, alpha, hint="s"), "sa")
    out = b.scale(sa) + MV(ctx, {0: ca})
    if h:
        g = select_below(ctx, x, SERIES_EPS,
                          series(x, G_SERIES),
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


def _motor_parts(m: MV, name: str) -> tuple[P.Poly, MV, P.Poly]:
    _check_dim(m, name, 4)
    _check_motor(m, name)
    q = _quadvector(m.alg)
    return m.scalar_part(), S.grade(m, 2), (m.terms.get(q, {}) if q else {})


def log(m: MV) -> MV:
    """Logarithm of a normalized motor (eq. 108-114; eq. 107 for translations).

    For a normalized motor eq. (108) gives ⟨M⟩₀ = cos α and x = sin² α = 1 - ⟨M⟩₀² (the
    Study condition), so α = acos⟨M⟩₀ and 1/sin α = sqrt(1/x) (one division, one square
    root); α - π when ⟨M⟩₀ < 0 is eq. (110)'s atan(s/a), the logarithm of -M."""
    if m.alg.d == 4:
        _check_motor(m, "log")
        return closed4.log4(m, m.ctx.alg.rules.log == "principal")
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
        small = select_below(ctx, x, SERIES_EPS, series, general, hint)
        return ctx.define("select<", a, {}, general, small, hint=hint) if principal else small

    k = near_zero(P.mul(a, series(x, K_SERIES)),
                  ctx.define("poly", P.mul(alpha, r), hint="k"), "k")
    out = w.scale(k)
    if p:
        f = near_zero(series(x, F_SERIES),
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
    :func:`pgagen.derive.closed4.sqrt4`, (1 + M) times a Study number's inverse square root
    (M ≠ −1 and no rotation by π, as in 3D)."""
    if m.alg.d == 4:
        _check_motor(m, "sqrt")
        return closed4.sqrt4(m)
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
    """split(B, 0): Euclidean line part, split(B, 1): vanishing line part (eq. 66-71); in 4D
    the commuting simple part with the larger angle and the other one
    (:func:`pgagen.derive.closed4.split4`)."""
    _check_dim(b, "split", 4)
    if k is None or not k.is_scalar() or P.const_value(k.scalar_part()) not in (0, 1) \
            or not P.is_const(k.scalar_part()):
        raise S.DeriveError("split(B, k) needs k = 0 (Euclidean line) or 1 (vanishing line)")
    _bivector(b, "split")
    if b.alg.d == 4:
        return closed4.split4(b, P.const_value(k.scalar_part()) == 0)
    ctx = b.ctx
    x, h = _invariants(b)
    vanishing: dict[int, P.Poly] = {}
    if h:                                    # 3D: the vanishing line (h/x) B I
        ratio = ctx.define("div", P.scale(h, -1), x, hint="h")   # ½(B∧B̃)/(B·B̃) = -h/x
        for mask, coef in S.gp(b, _pseudo(b)).terms.items():
            vanishing[mask] = select_below(ctx, x, ZERO_EPS, b.terms.get(mask, {}),
                                            P.mul(ratio, coef), "v")
    else:                                    # d ≤ 2: every bivector is a blade
        for mask, coef in b.terms.items():
            vanishing[mask] = select_below(ctx, x, ZERO_EPS, coef, {}, "v")
    van = MV(ctx, vanishing)
    return van if P.const_value(k.scalar_part()) == 1 else b - van

