"""Symbolic stage: sparse symbolic multivectors and every product / unary operation
(docs/design.md §2, §4).

A :class:`MV` maps canonical blade masks (see :mod:`pgagen.core.algebra`) to polynomials
(:mod:`pgagen.core.poly`) in the variables of a :class:`Context`.  Variables are either input
coefficients or *defined* quantities: a non-polynomial step (a square root, a reciprocal, a
sine ...) or a materialized intermediate result introduces a new variable with its
definition, so coefficients stay polynomial and derivation stays fast.  The definitions become
the first statements of the straight-line program (:mod:`pgagen.optimize.program`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable

from pgagen.core import poly as P
from pgagen.budget import check_size, check_work
from pgagen.core.algebra import Algebra, popcount
from pgagen.core.kinds import kind_blades, weight_blade, canonical_kind
from pgagen.core.profiles import named_complement_sign


class DeriveError(ValueError):
    """A derivation that cannot be done (no inverse, unsupported closed form, ...)."""


@dataclass
class Quantity:
    """A variable: an input coefficient (``input``, ``blade``) or a defined quantity."""

    name: str
    input: str | None = None
    blade: str | None = None
    op: str | None = None            # 'poly', 'sqrt', 'recip', 'sin', 'cos', 'acos', 'atan2', ...
    args: tuple = ()                 # polynomials the op applies to
    label: str | None = None         # how a branch condition on it reads (field names)


@dataclass
class KernelInput:
    """A kernel input as the derivation sees it (docs/design.md §7's ``inputs`` entry)."""

    name: str
    kind: str
    fields: list[str]                # the kind's blades (struct fields), in order
    blades: list[str]                # the coefficients the kernel reads, in order
    assumptions: list[str]


@dataclass
class Strategy:
    """Switches of the simplifier; see :mod:`pgagen.simplify.sandwich`."""

    commutator: bool | str = False   # V X Ṽ = X + (VX - XV) Ṽ for normalized V; "right":
                                     # X + V (XṼ - ṼX)
    materialize: bool = False        # evaluate sandwich operands / divisors as sub-kernels
    reduce: bool = False             # reduce modulo the normalization ideal


#: a normal form modulo the normalization ideal of a context's normalized inputs
Reducer = Callable[["Context", P.Poly], P.Poly]


@dataclass
class Context:
    """The variables, inputs and switches of one derivation.

    ``reducer`` is the normal form modulo the normalization ideal (the simplify stage's
    :func:`pgagen.simplify.ideal.reduce_poly`, passed in by whoever builds the context,
    so that this stage does not import the ones above it); ``ideal`` is its cache."""

    alg: Algebra
    vars: list[Quantity] = field(default_factory=list)
    inputs: dict[str, KernelInput] = field(default_factory=dict)
    strategy: Strategy = field(default_factory=Strategy)
    normalized: set[str] = field(default_factory=set)
    memo: dict = field(default_factory=dict)
    reducer: Reducer | None = None
    ideal: object = None

    def new_var(self, name: str, **kw) -> int:
        """Append a variable; its index."""
        self.vars.append(Quantity(name, **kw))
        return len(self.vars) - 1

    def define(self, op: str, *args: P.Poly, hint: str = "t") -> P.Poly:
        """A new variable defined as op(args); constant folding for trivial cases."""
        if op == "poly":
            (p,) = args
            if P.is_const(p) or (len(p) == 1 and P.single_var(next(iter(p))) is not None):
                return p
        i = self.new_var(f"{hint}{len(self.vars)}", op=op, args=args)
        return P.var(i)

    def add_input(self, name: str, kind: str, assumptions: list[str]) -> "MV":
        """The symbolic value of an input of a kind (a unit point's weight is the constant 1);
        records the input."""
        fields = kind_blades(self.alg, kind)
        mv = MV(self)
        read: list[str] = []
        unit = "unit" in assumptions
        if unit:
            if canonical_kind(kind) != "point":
                raise DeriveError(f"'{name}:unit' needs a point, but {name} is a {kind}")
        wb = weight_blade(self.alg)
        for b in fields:
            if unit and b.mask == wb.mask:
                mv.terms[b.mask] = P.const(b.sign)  # named weight coefficient is 1
                continue
            i = self.new_var(f"{name}.{b.name}", input=name, blade=b.name)
            mv.terms[b.mask] = P.scale(P.var(i), b.sign)
            read.append(b.name)
        if "normalized" in assumptions:
            self.normalized.add(name)
            mv.unit = True
        self.inputs[name] = KernelInput(name, kind, [b.name for b in fields], read, list(assumptions))
        return mv

    def reduce(self, p: P.Poly) -> P.Poly:
        """Normal form modulo the normalization ideal (identity when nothing is normalized)."""
        if self.reducer is None:
            if self.normalized:
                raise RuntimeError("a context with normalized inputs needs a reducer "
                                   "(pgagen.simplify.ideal.reduce_poly)")
            return p
        return self.reducer(self, p)


class MV:
    """A multivector: canonical blade mask -> polynomial coefficient."""

    __slots__ = ("ctx", "terms", "unit")

    def __init__(self, ctx: Context, terms: dict[int, P.Poly] | None = None,
                 unit: bool = False):
        self.ctx = ctx
        self.terms = {m: p for m, p in (terms or {}).items() if p}
        self.unit = unit          # known to satisfy V Ṽ = 1 (a normalized versor)

    @property
    def alg(self) -> Algebra:
        """The algebra of the context."""
        return self.ctx.alg

    @classmethod
    def scalar(cls, ctx: Context, c) -> "MV":
        """The scalar c."""
        return cls(ctx, {0: P.const(P.normalize_coef(c))})

    def grades(self) -> set[int]:
        """The grades of the nonzero terms."""
        return {popcount(m) for m in self.terms}

    def is_scalar(self) -> bool:
        """Whether only the scalar part can be nonzero."""
        return set(self.terms) <= {0}

    def scalar_part(self) -> P.Poly:
        """The grade-0 coefficient."""
        return self.terms.get(0, {})

    def copy(self) -> "MV":
        """A copy with the same terms (not the unit flag)."""
        return MV(self.ctx, dict(self.terms))

    def map_signs(self, sign_of) -> "MV":
        """The element with the term of each mask m negated where ``sign_of(m) < 0``."""
        return MV(self.ctx, {m: (p if sign_of(m) > 0 else P.scale(p, -1))
                             for m, p in self.terms.items()})

    def __add__(self, other: "MV") -> "MV":
        out = {m: dict(p) for m, p in self.terms.items()}
        for m, p in other.terms.items():
            acc = out.setdefault(m, {})
            P.add_into(acc, p)
        return MV(self.ctx, out)

    def __neg__(self) -> "MV":
        return MV(self.ctx, {m: P.scale(p, -1) for m, p in self.terms.items()})

    def __sub__(self, other: "MV") -> "MV":
        return self + (-other)

    def scale(self, p: P.Poly) -> "MV":
        """Every coefficient times the polynomial p."""
        return MV(self.ctx, {m: P.mul(q, p) for m, q in self.terms.items()})


# -- bilinear products ---------------------------------------------------------------------

def _product(a: MV, b: MV, keep) -> MV:
    """Σ over blade pairs (ma, mb) with keep(ma, mb) of the geometric product of the pair."""
    check_work(a.terms, b.terms)        # the expression-size budget (pgagen.budget)
    table = a.alg.gp_table
    out: dict[int, P.Poly] = {}
    for ma, pa in a.terms.items():
        row = table[ma]
        for mb, pb in b.terms.items():
            sign, m = row[mb]
            if sign and keep(ma, mb, m):
                acc = out.get(m)
                if acc is None:
                    acc = out[m] = {}
                P.mul_into(acc, pa, pb, sign)
    check_size(out)                     # the expression-size budget (pgagen.budget)
    return MV(a.ctx, out)


def gp(a: MV, b: MV) -> MV:
    """Geometric product (guided tour Figure 1 on basis blades); unit versors compose to one."""
    out = _product(a, b, lambda ma, mb, m: True)
    out.unit = a.unit and b.unit and not a.alg.rules.anti   # (Lengyel: units under ⟇)
    return out


def wedge(a: MV, b: MV) -> MV:
    """Outer product = meet (eq. 7)."""
    return _product(a, b, lambda ma, mb, m: not ma & mb)


def lc(a: MV, b: MV) -> MV:
    """Left contraction (guided tour §5.4): the grade(b) - grade(a) part, zero when negative."""
    return _product(a, b, lambda ma, mb, m: ma & mb == ma)


def rc(a: MV, b: MV) -> MV:
    """Right contraction: the grade(a) - grade(b) part."""
    return _product(a, b, lambda ma, mb, m: ma & mb == mb)


def sp(a: MV, b: MV) -> MV:
    """Scalar product ⟨ab⟩₀."""
    return _product(a, b, lambda ma, mb, m: m == 0)


def cp(a: MV, b: MV) -> MV:
    """Commutator product (ab - ba)/2 (eq. 64)."""
    d = gp(a, b) - gp(b, a)
    return MV(a.ctx, {m: P.scale(p, Fraction(1, 2)) for m, p in d.terms.items()})


# -- unary sign maps -------------------------------------------------------------------------

def reverse(a: MV) -> MV:
    """The reverse ã (sign (−1)^(k(k−1)/2) on grade k)."""
    out = a.map_signs(lambda m: -1 if (popcount(m) // 2) % 2 else 1)
    out.unit = a.unit and not a.alg.rules.anti
    return out


def involute(a: MV) -> MV:
    """The grade involution (sign (−1)^k on grade k)."""
    return a.map_signs(lambda m: -1 if popcount(m) % 2 else 1)


def conjugate(a: MV) -> MV:
    """The Clifford conjugate (reverse of the involution)."""
    return a.map_signs(lambda m: -1 if ((popcount(m) + 1) // 2) % 2 else 1)


def grade(a: MV, k: int) -> MV:
    """The grade-k part."""
    return MV(a.ctx, {m: p for m, p in a.terms.items() if popcount(m) == k})


def grade_select(a: MV, grades: set[int]) -> MV:
    """The part of the given grades."""
    return MV(a.ctx, {m: p for m, p in a.terms.items() if popcount(m) in grades})


def _signed_complement(a: MV, blade_map) -> MV:
    out = {}
    for m, p in a.terms.items():
        s, c = blade_map(m)
        out[c] = P.scale(p, s)
    return MV(a.ctx, out, unit=a.unit)


def _reversal_blade(alg: Algebra, m: int) -> tuple[int, int]:
    return named_complement_sign(alg, m), alg.pseudoscalar ^ m


def hodge(a: MV) -> MV:
    """The profile's dual: the Hodge dual ⋆ with S ∧ ⋆S = I (eq. 125, Table 4; Lengyel's
    right complement), or Klein's sign-free J (named blade -> named complementary blade)."""
    alg = a.alg
    if alg.rules.dual == "reversal":
        return _signed_complement(a, lambda m: _reversal_blade(alg, m))
    return _signed_complement(a, alg.hodge_blade)


def unhodge(a: MV) -> MV:
    """The inverse of the profile's dual: ⋆⁻¹ (eq. 131-132; Lengyel's left complement), or
    J itself (J J = 1)."""
    alg = a.alg
    if alg.rules.dual == "reversal":
        return _signed_complement(a, lambda m: _reversal_blade(alg, m))
    return _signed_complement(a, alg.unhodge_blade)


def join(a: MV, b: MV) -> MV:
    """The profile's regressive product: undual(dual A ∧ dual B) — the guided tour's
    A ∨ B = ⋆⁻¹(⋆A ∧ ⋆B) (eq. 133, 151), Klein's J(J a ∧ J b), Lengyel's antiwedge
    lc(rc a ∧ rc b) — or with swapped operands, ganja's D⁻¹(D b ∧ D a)."""
    if a.alg.rules.join_order == "ba":
        a, b = b, a
    return unhodge(wedge(hodge(a), hodge(b)))


def sym_inner(a: MV, b: MV) -> MV:
    """Klein's symmetric inner product: the grade |grade(a) - grade(b)| part of each blade
    product (public/klein/inner_product.hpp)."""
    return _product(a, b, lambda ma, mb, m: popcount(m) == abs(popcount(ma) - popcount(mb)))


# -- the versor domain (Lengyel: the complement) ------------------------------------------------

def to_versor_domain(a: MV) -> MV:
    """Where versors, norms and normalization are computed with the geometric product: the
    element itself, or for Lengyel's profile its right complement (a ⟇ b = lc(rc a ⟑ rc b))."""
    if not a.alg.rules.anti:
        return a
    return _signed_complement(a, a.alg.hodge_blade)


def from_versor_domain(a: MV) -> MV:
    """The inverse of :func:`to_versor_domain`."""
    if not a.alg.rules.anti:
        return a
    return _signed_complement(a, a.alg.unhodge_blade)


def antigp(a: MV, b: MV) -> MV:
    """Geometric antiproduct a ⟇ b = lc(rc a ⟑ rc b) (Lengyel); in every profile the
    complement-conjugated geometric product, with unit 𝟙 = I."""
    ra = _signed_complement(a, a.alg.hodge_blade)
    rb = _signed_complement(b, b.alg.hodge_blade)
    out = _signed_complement(_product(ra, rb, lambda ma, mb, m: True), a.alg.unhodge_blade)
    out.unit = a.unit and b.unit and a.alg.rules.anti
    return out


# -- inverse, norms ------------------------------------------------------------------------

def reduced(mv: MV) -> MV:
    """Every coefficient in normal form modulo the normalization ideal."""
    ctx = mv.ctx
    return MV(ctx, {m: ctx.reduce(p) for m, p in mv.terms.items()})


def scalar_inverse(ctx: Context, p: P.Poly, what: str) -> P.Poly:
    """1/p: a constant folded, else a new ``recip`` variable; DeriveError naming ``what``
    if p is identically zero."""
    if not p:
        raise DeriveError(f"{what} has no inverse (its norm is identically zero)")
    if P.is_const(p):
        return P.const(P.normalize_coef(Fraction(1) / Fraction(P.const_value(p))))
    return ctx.define("recip", p, hint="r")


def inverse(a: MV, what: str = "divisor") -> MV:
    """Exact inverse A⁻¹ with A A⁻¹ = 1 (docs/design.md §2).

    Ã/(AÃ) when AÃ is a scalar (blades, versors; eq. 78); for AÃ = α + βI (3D even
    elements) (α - βI)/α²; for AÃ = α + Q, Q of grade n - 1 (4D even and odd elements)
    Ã(α - Q)/(α² - Q²); otherwise Hitzer–Sangwine's conjugate formulas for n ≤ 5.
    """
    ctx = a.ctx
    if not a.terms:
        raise DeriveError(f"{what} is zero and has no inverse")
    rev = reverse(a)
    norm2 = reduced(gp(a, rev))
    pss = a.alg.pseudoscalar
    if norm2.is_scalar():
        return rev.scale(scalar_inverse(ctx, norm2.scalar_part(), what))
    if set(norm2.terms) <= {0, pss} and 0 in norm2.terms:
        alpha, beta = norm2.terms[0], norm2.terms.get(pss, {})
        r = scalar_inverse(ctx, alpha, what)
        corr = MV(ctx, {0: r, pss: P.scale(P.mul(beta, P.mul(r, r)), -1)})
        return gp(rev, corr)
    if 0 in norm2.terms and all(popcount(m) == a.alg.n - 1 for m in norm2.terms if m):
        # AÃ = α + Q with Q an (n-1)-vector, always a blade, so Q² is a scalar and
        # (AÃ)⁻¹ = (α - Q)/(α² - Q²): every even (and odd) element in 4D
        q = MV(ctx, {m: p for m, p in norm2.terms.items() if m})
        q2 = reduced(gp(q, q))
        if q2.is_scalar():
            den = P.add(P.mul(norm2.terms[0], norm2.terms[0]), q2.scalar_part(), -1)
            return gp(rev, MV(ctx, {0: norm2.terms[0]}) - q).scale(
                scalar_inverse(ctx, den, what))
    n = a.alg.n
    if n <= 5:
        num = _hitzer_sangwine(a)
        if ctx.strategy.materialize and n == 5:
            # the factors are sub-kernels (variables), so A N cannot cancel symbolically to
            # a scalar; Hitzer & Sangwine prove it is one: keep its scalar part
            return num.scale(scalar_inverse(ctx, sp(a, num).scalar_part(), what))
        den = reduced(gp(a, num))
        if not den.is_scalar():
            raise DeriveError(f"internal: Hitzer–Sangwine denominator not scalar for {what}")
        return num.scale(scalar_inverse(ctx, den.scalar_part(), what))
    raise DeriveError(f"no closed-form inverse of a general element of this kind in "
                      f"{a.alg.d}D: {what}")


def _negate_grades(a: MV, grades: set[int]) -> MV:
    return a.map_signs(lambda m: -1 if popcount(m) in grades else 1)


def _hitzer_sangwine(a: MV) -> MV:
    """Numerator N of A⁻¹ = N/(AN) (Hitzer & Sangwine 2017, n = d+1 ≤ 5)."""
    n = a.alg.n
    if n <= 2:
        return conjugate(a)
    if n == 3:
        return gp(gp(conjugate(a), involute(a)), reverse(a))
    if n == 4:
        c = conjugate(a)
        return gp(c, _negate_grades(gp(a, c), {3, 4}))
    sub = _sub_kernel if a.ctx.strategy.materialize else (lambda x: x)
    c = sub(gp(sub(gp(conjugate(a), involute(a))), reverse(a)))
    return sub(gp(c, _negate_grades(sub(gp(a, c)), {1, 4})))


def _sub_kernel(mv: MV) -> MV:
    """mv with each coefficient a defined variable (a sub-kernel of the program)."""
    return MV(mv.ctx, {m: mv.ctx.define("poly", p, hint="h") for m, p in mv.terms.items()})


def norm_squared(a: MV) -> P.Poly:
    """⟨A Ã⟩₀ (eq. 42), reduced modulo the normalization ideal."""
    return a.ctx.reduce(sp(a, reverse(a)).scalar_part())


def sqrt_of(ctx: Context, p: P.Poly) -> P.Poly:
    """√p: an exact rational root folded, else a new ``sqrt`` variable."""
    if P.is_const(p):
        v = Fraction(P.const_value(p))
        for r in (v.numerator, v.denominator):
            if r < 0 or int(r ** 0.5) ** 2 != r:
                break
        else:
            return P.const(P.normalize_coef(Fraction(int(v.numerator ** 0.5),
                                                     int(v.denominator ** 0.5))))
    return ctx.define("sqrt", p, hint="n")


def scalar_function(ctx: Context, name: str, p: P.Poly) -> P.Poly:
    """sqrt / cos / sin of a scalar coefficient (constants folded where exact)."""
    if name == "sqrt":
        return sqrt_of(ctx, p)
    if not p:
        return P.const(1 if name == "cos" else 0)
    return ctx.define(name, p, hint="f")


def norm(a: MV) -> MV:
    """‖A‖ = sqrt(⟨A Ã⟩₀) (eq. 42) = the weight norm: for Lengyel's profile the weight norm
    ‖a‖○ = sqrt(Σ of the squared coefficients on blades with e(d+1)) 𝟙, an antiscalar."""
    if a.alg.rules.anti:
        w = sqrt_of(a.ctx, norm_squared(to_versor_domain(a)))
        return MV(a.ctx, {a.alg.pseudoscalar: P.scale(w, a.alg.pseudoscalar_sign)})
    return MV(a.ctx, {0: sqrt_of(a.ctx, norm_squared(a))})


def vnorm(a: MV) -> MV:
    """Vanishing norm ‖A‖∞ = ‖⋆A‖ (eq. 44) = the bulk norm (Lengyel's ‖a‖●, a scalar:
    sqrt(Σ of the squared coefficients on blades without e(d+1)))."""
    if a.alg.rules.anti:
        return MV(a.ctx, {0: sqrt_of(a.ctx, norm_squared(a))})
    return MV(a.ctx, {0: sqrt_of(a.ctx, norm_squared(_signed_complement(a, a.alg.hodge_blade)))})


def _normalize_gp(a: MV) -> MV:
    """A/‖A‖; for 3D even elements with AÃ = α + βI the exact A (AÃ)^(-1/2): since I² = 0,
    (α + βI)^(-1/2) = (1 - εI)/sqrt(α) with ε = β/(2α), so the result s (A - ε A I) with
    s = sqrt(1/α) satisfies the Study condition (one division, one square root)."""
    ctx = a.ctx
    norm2 = reduced(gp(a, reverse(a)))
    pss = a.alg.pseudoscalar
    alpha = norm2.terms.get(0, {})
    if not alpha:
        raise DeriveError("cannot normalize an element whose norm is identically zero")
    if set(norm2.terms) <= {0}:
        out = a.scale(scalar_inverse(ctx, sqrt_of(ctx, alpha), "norm"))
    elif set(norm2.terms) <= {0, pss}:
        inv_norm2 = scalar_inverse(ctx, alpha, "norm")
        eps = ctx.define("poly", P.mul(P.scale(norm2.terms[pss], Fraction(1, 2)), inv_norm2),
                         hint="n")
        corrected = a - gp(a, MV(ctx, {pss: P.const(1)})).scale(eps)
        out = corrected.scale(sqrt_of(ctx, inv_norm2))
    elif len(a.grades()) == 1 and not study_number(norm2):
        # a flat of one grade (5D grade 2, 3): A/‖A‖, eq. (42), as the reference
        out = a.scale(scalar_inverse(ctx, sqrt_of(ctx, alpha), "norm"))
    else:
        out = gp(study_inverse_sqrt(norm2), a)
    # an even element with A Ã = 1 is a motor in d ≤ 4 (6 conditions on 16 coefficients in
    # 4D, the 10 of a rigid motion); other elements need not be versors
    out.unit = a.alg.d <= 4 and all(g % 2 == 0 for g in a.grades())
    return out


def study_number(z: MV) -> bool:
    """True when z = α + W with W² a scalar (a Study number)."""
    w = MV(z.ctx, {m: p for m, p in z.terms.items() if m != 0})
    return not set(reduced(gp(w, w)).terms) - {0}


def study_inverse_sqrt(z: MV) -> MV:
    """z^(-1/2) of a Study number z = α + W, W² = c a scalar (A Ã of a 4D motor or flat:
    De Keninck and Roelfs, *Normalization, Square Roots, and the Exponential and Logarithmic
    Maps in Geometric Algebras of Less than 6D*, the Study number a + bP with P² scalar).
    With r = sqrt(α² − c) and x = sqrt((α + r)/2), sqrt(z) = x + W/(2x), so
    z^(-1/2) = (x − W/(2x))/r; for c ≡ 0 (W nilpotent) this is (1 − W/(2α))/sqrt(α).
    DeriveError where W² is not a scalar (a general 5D even element)."""
    ctx = z.ctx
    alpha = z.terms.get(0, {})
    w = MV(ctx, {m: p for m, p in z.terms.items() if m != 0})
    if not study_number(z):
        raise DeriveError("normalize: A Ã = α + W with W² not a scalar (not a Study "
                          "number) for this element")
    c = reduced(gp(w, w)).terms.get(0, {})
    if not c:
        inv = scalar_inverse(ctx, alpha, "norm")
        half = ctx.define("poly", P.scale(inv, Fraction(-1, 2)), hint="n")
        return (MV.scalar(ctx, 1) + w.scale(half)).scale(sqrt_of(ctx, inv))
    r = sqrt_of(ctx, P.add(P.mul(alpha, alpha), c, -1))
    x = sqrt_of(ctx, P.scale(P.add(alpha, r), Fraction(1, 2)))
    inv_r = scalar_inverse(ctx, r, "norm")
    inv_2xr = scalar_inverse(ctx, P.scale(P.mul(x, r), 2), "norm")
    return MV(ctx, {0: P.mul(x, inv_r)}) + w.scale(P.scale(inv_2xr, -1))


def normalize(a: MV) -> MV:
    """A (A Ã)^(-1/2) (see _normalize_gp); for Lengyel's profile the same in the complement,
    i.e. unitization under the antiproduct: Q ⟇ Q̰ = 𝟙 exactly."""
    if a.alg.rules.anti:
        return from_versor_domain(_normalize_gp(to_versor_domain(a)))
    return _normalize_gp(a)


def div(a: MV, b: MV) -> MV:
    """Right division A B⁻¹."""
    return gp(a, inverse(b))


def parity(v: MV, what: str = "versor") -> int:
    """0 for an even versor, 1 for an odd one; DeriveError if v is zero or mixed."""
    g = v.grades()
    if not g:
        raise DeriveError(f"{what} is zero")
    if all(x % 2 == 0 for x in g):
        return 0
    if all(x % 2 == 1 for x in g):
        return 1
    raise DeriveError(f"{what} mixes even and odd grades: no sandwich")
