"""The algebra R(d,0,1) through the SYMBOLIC engine (pgagen.symbolic.multivector / pgagen.derive.evaluate),
checked value by value against the guided tour (Dorst & De Keninck, "A Guided Tour to PGA", v2.0):

* Figure 1 (the 3D Cayley table) cell by cell, from tests/data (transcribed from the guided tour);
* Table 4 (the 3D Hodge dual) entry by entry;
* the double dual eq. (131) and the undual eq. (132) for d = 1..8;
* the point formula eq. (137) for d = 1..8, and its named coefficients in 2D and 3D;
* the join of two points eq. (37) (and eq. 134);
* the swap signs of Table 3 / eq. (115)-(116), by grade pair, on general elements;
* the drills of guided tour §12.1;
* the bivector split example eq. (72)-(74).

Everything is exact: coefficients are polynomials with rational coefficients (pgagen.core.poly),
compared as sympy expressions or as polynomial dictionaries, never as floats.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
import sympy

from pgagen.core import poly as P
from pgagen.symbolic import multivector as S
from pgagen.core.algebra import popcount
from pgagen.core.profiles import algebra
from pgagen.derive.evaluate import derive

from helpers import PAPER_DATA as DATA  # noqa: E402

FIGURE1 = json.loads((DATA / "paper_figure1_cayley3d.json").read_text())["table"]
TABLE4 = json.loads((DATA / "paper_table4_hodge3d.json").read_text())["hodge"]

#: Figure 1 order (grade order), without the scalar, as printed.
FIG1_NAMES = ["e0", "e1", "e2", "e3", "e01", "e02", "e03", "e12", "e31", "e23",
              "e021", "e013", "e032", "e123", "e0123"]


# ------------------------------------------------------------------------------ helpers

def ctx_of(d: int) -> S.Context:
    return S.Context(algebra(d))


def blade(ctx: S.Context, name: str, coef=1) -> S.MV:
    """The named basis blade `name` (e.g. 'e021' = -e012) times a rational constant."""
    b = ctx.alg.blade(name)
    return S.MV(ctx, {b.mask: P.const(P.normalize_coef(Fraction(coef) * b.sign))})


def const_mv(ctx: S.Context, named: dict[str, object]) -> S.MV:
    out = S.MV(ctx)
    for name, c in named.items():
        out = out + blade(ctx, name, c)
    return out


def symbols(ctx: S.Context) -> list[sympy.Symbol]:
    return [sympy.Symbol(v.name) for v in ctx.vars]


def to_sympy(ctx: S.Context, p: P.Poly) -> sympy.Expr:
    syms = symbols(ctx)
    total = sympy.Integer(0)
    for m, c in p.items():
        term = sympy.Rational(Fraction(c).numerator, Fraction(c).denominator)
        for i, e in enumerate(P.exponents(m, len(syms))):
            if e:
                term *= syms[i] ** e
        total += term
    return sympy.expand(total)


def named(mv: S.MV) -> dict[str, sympy.Expr]:
    """{named blade: coefficient} of the nonzero coefficients, signs of the names applied."""
    out = {}
    for m, p in mv.terms.items():
        b = mv.alg.by_mask[m]
        e = sympy.expand(b.sign * to_sympy(mv.ctx, p))
        if e != 0:
            out[b.name] = e
    return out


def cell(mv: S.MV) -> str:
    """A constant multivector that is ± one basis blade, written as in Figure 1."""
    nz = named(mv)
    if not nz:
        return "0"
    assert len(nz) == 1, nz
    (name, c), = nz.items()
    assert c in (1, -1), nz
    if name == "1":
        return "1" if c == 1 else "-1"
    return name if c == 1 else "-" + name


def same(a: S.MV, b: S.MV) -> bool:
    return (a - b).terms == {}


def pss(ctx: S.Context, coef=1) -> S.MV:
    """I = e0 e1 ... ed (canonical order, sign +1)."""
    return S.MV(ctx, {ctx.alg.pseudoscalar: P.const(coef)})


def var_of(ctx: S.Context, inp: str, blade_name: str) -> sympy.Symbol:
    return sympy.Symbol(f"{inp}.{blade_name}")


# ------------------------------------------------------------------- Figure 1 (Cayley)

def test_figure1_names_and_order():
    alg = algebra(3)
    assert [b.name for b in alg.grade_order] == ["1"] + FIG1_NAMES
    assert len(FIGURE1) == 15 * 15
    assert set(FIGURE1) == {f"{a}*{b}" for a in FIG1_NAMES for b in FIG1_NAMES}


@pytest.mark.parametrize("a", FIG1_NAMES)
def test_figure1_constant_blades(a):
    """Row `a` of Figure 1: the symbolic gp of two constant named blades, cell by cell."""
    ctx = ctx_of(3)
    for b in FIG1_NAMES:
        got = cell(S.gp(blade(ctx, a), blade(ctx, b)))
        assert got == FIGURE1[f"{a}*{b}"], f"{a}*{b}: engine {got}, paper {FIGURE1[f'{a}*{b}']}"


def test_figure1_gp_blades_with_name_signs():
    """Figure 1 through Algebra.gp_blades on canonical masks and the names' signs."""
    alg = algebra(3)
    for a in FIG1_NAMES:
        for b in FIG1_NAMES:
            ba, bb = alg.blade(a), alg.blade(b)
            sign, m = alg.gp_blades(ba.mask, bb.mask)
            sign *= ba.sign * bb.sign
            if sign == 0:
                got = "0"
            else:
                bc = alg.by_mask[m]
                sign *= bc.sign                     # canonical -> named coefficient
                nm = bc.name
                got = ("" if sign > 0 else "-") + nm if nm != "1" else ("1" if sign > 0 else "-1")
            assert got == FIGURE1[f"{a}*{b}"], f"{a}*{b}"


@pytest.mark.parametrize("ga", range(5))
@pytest.mark.parametrize("gb", range(5))
def test_figure1_from_general_graded_inputs(ga, gb):
    """A:grade<a> * B:grade<b>: the coefficient of the monomial A.x B.y on output blade z is
    the Figure-1 cell x*y (±1 on exactly one z, or the cell is 0)."""
    dv = derive("A * B", 3, [("A", f"grade{ga}"), ("B", f"grade{gb}")])
    ctx, res = dv.ctx, dv.result
    alg = ctx.alg
    vars_a = [(i, v.blade) for i, v in enumerate(ctx.vars) if v.input == "A"]
    vars_b = [(i, v.blade) for i, v in enumerate(ctx.vars) if v.input == "B"]
    assert {n for _, n in vars_a} == {b.name for b in alg.grade_order if b.grade == ga}
    seen = 0
    for i, x in vars_a:
        for j, y in vars_b:
            code = P.var(i).popitem()[0] + P.var(j).popitem()[0]
            hits = []
            for m, p in res.terms.items():
                c = p.get(code, 0)
                if c:
                    bc = alg.by_mask[m]
                    hits.append((bc.name, c * bc.sign))
            if not hits:
                got = "0"
            else:
                assert len(hits) == 1, hits
                (nm, c), = hits
                assert c in (1, -1)
                got = (nm if nm != "1" else "1") if c == 1 else ("-" + nm if nm != "1" else "-1")
            if x == "1" or y == "1":          # scalar row / column (omitted in the figure)
                other = y if x == "1" else x
                assert got == other, (x, y, got)
            else:
                assert got == FIGURE1[f"{x}*{y}"], (x, y, got)
                seen += 1
    assert seen == sum(1 for k in FIGURE1 if popcount(alg.blade(k.split("*")[0]).mask) == ga
                       and popcount(alg.blade(k.split("*")[1]).mask) == gb)


def test_figure1_is_associative_and_metric():
    """e0² = 0, ei² = 1 (eq. 4-5), e0123² = 0 and the gp table associative (spot check)."""
    ctx = ctx_of(3)
    assert cell(S.gp(blade(ctx, "e0"), blade(ctx, "e0"))) == "0"
    for i in (1, 2, 3):
        assert cell(S.gp(blade(ctx, f"e{i}"), blade(ctx, f"e{i}"))) == "1"
    assert cell(S.gp(blade(ctx, "e0123"), blade(ctx, "e0123"))) == "0"
    assert cell(S.gp(blade(ctx, "e123"), blade(ctx, "e123"))) == "-1"
    names = ["1"] + FIG1_NAMES
    for a in names[::2]:
        for b in names[1::3]:
            for c in names[::4]:
                x, y, z = blade(ctx, a), blade(ctx, b), blade(ctx, c)
                assert same(S.gp(S.gp(x, y), z), S.gp(x, S.gp(y, z))), (a, b, c)


# ------------------------------------------------------------------------ Table 4 (Hodge)

@pytest.mark.parametrize("name", sorted(TABLE4))
def test_table4_hodge(name):
    ctx = ctx_of(3)
    got = cell(S.hodge(blade(ctx, name)))
    assert got == TABLE4[name], f"⋆{name}: engine {got}, paper {TABLE4[name]}"
    # S ∧ ⋆S = I = e0123 (eq. 125)
    assert cell(S.wedge(blade(ctx, name), S.hodge(blade(ctx, name)))) == "e0123"


def test_table4_via_derive():
    """hodge(A) for a general 3D multivector: A.x lands on ⋆x with Table 4's sign."""
    dv = derive("hodge(A)", 3, [("A", "multivector")])
    got = named(dv.result)
    want = {}
    for src, dst in TABLE4.items():
        sign = -1 if dst.startswith("-") else 1
        want[dst.lstrip("-")] = sign * var_of(dv.ctx, "A", src)
    assert got == want


# --------------------------------------------------- double dual (131), undual (132), d=1..8

@pytest.mark.parametrize("d", range(1, 9))
def test_double_dual_and_undual(d):
    ctx = ctx_of(d)
    alg = ctx.alg
    for b in alg.grade_order:
        x = blade(ctx, b.name)
        k = b.grade
        sign = -1 if (k * d) % 2 else 1
        # eq. (131): ⋆(⋆S) = (-1)^(grade(S) d) S
        assert same(S.hodge(S.hodge(x)), S.MV(ctx, {b.mask: P.const(sign * b.sign)})), b.name
        # eq. (132): ⋆⁻¹S = (-1)^(grade(S) d) ⋆S, and it undoes ⋆ on both sides
        hx = S.hodge(x)
        assert same(S.unhodge(x), hx if sign > 0 else -hx), b.name
        assert same(S.unhodge(S.hodge(x)), x), b.name
        assert same(S.hodge(S.unhodge(x)), x), b.name
        # eq. (125): S ∧ ⋆S = I = e0 e1 ... ed
        assert same(S.wedge(x, S.hodge(x)), pss(ctx, b.sign * b.sign)), b.name


@pytest.mark.parametrize("d", range(1, 9))
def test_undual_inverts_dual_on_general_elements(d):
    dv = derive("unhodge(hodge(A)) - A + hodge(unhodge(A)) - A", d, [("A", "multivector")])
    assert dv.result.terms == {}
    # in even d the undual is the dual, in odd d it is ⋆Â (text after Table 4)
    dv = derive("unhodge(A) - hodge(involute(A))" if d % 2 else "unhodge(A) - hodge(A)",
                d, [("A", "multivector")])
    assert dv.result.terms == {}


# ------------------------------------------------------------------ point formula eq. (137)

def _point_by_meet(d: int):
    """⋀_{i=1..d} (e_i - x_i e0) with symbolic x_i, and I_d - e0 ∧ (x · I_d)."""
    ctx = ctx_of(d)
    xs = [ctx.new_var(f"x{i}", input="X", blade=f"e{i}") for i in range(1, d + 1)]
    planes = [S.MV(ctx, {1 << i: P.const(1), 1: P.scale(P.var(xs[i - 1]), -1)})
              for i in range(1, d + 1)]
    meet = planes[0]
    for p in planes[1:]:
        meet = S.wedge(meet, p)
    Id = S.MV(ctx, {ctx.alg.pseudoscalar & ~1: P.const(1)})          # e1 e2 ... ed
    x = S.MV(ctx, {1 << i: P.var(xs[i - 1]) for i in range(1, d + 1)})
    e0 = S.MV(ctx, {1: P.const(1)})
    formula = Id - S.wedge(e0, S.lc(x, Id))
    return ctx, xs, meet, formula, Id, x, e0


@pytest.mark.parametrize("d", range(1, 9))
def test_point_formula_eq137(d):
    ctx, xs, meet, formula, Id, x, e0 = _point_by_meet(d)
    assert same(meet, formula)
    # = (1 - e0 x) I_d
    one_minus = S.MV.scalar(ctx, 1) - S.gp(e0, x)
    assert same(meet, S.gp(one_minus, Id))
    # explicitly: canonical coefficient (-1)^i x_i on e0 e1 .. (e_i omitted) .. ed
    full = ctx.alg.pseudoscalar
    want = {full & ~1: P.const(1)}
    for i in range(1, d + 1):
        want[full & ~(1 << i)] = P.scale(P.var(xs[i - 1]), (-1) ** i)
    assert meet.terms == want


def test_point_formula_named_3d():
    ctx, xs, meet, *_ = _point_by_meet(3)
    x, y, z = symbols(ctx)
    assert named(meet) == {"e123": 1, "e032": x, "e013": y, "e021": z}


def test_point_formula_named_2d():
    ctx, xs, meet, *_ = _point_by_meet(2)
    x, y = symbols(ctx)
    assert named(meet) == {"e12": 1, "e20": x, "e01": y}


def test_point_formula_named_1d():
    ctx, xs, meet, *_ = _point_by_meet(1)
    (x,) = symbols(ctx)
    assert named(meet) == {"e1": 1, "e0": -x}


# ------------------------------------------------------------- join of two points eq. (37)

def test_join_of_points_eq37_3d():
    """P ∨ Q = (q - p) I_3 - e0 (p ∧ q) I_3: direction q - p on e23, e31, e12 (eq. 136) and
    moment p × q on e01, e02, e03 (since -(p∧q) I_3 = p × q, eq. 9)."""
    dv = derive("P & Q", 3, [("P", "point"), ("Q", "point")], [("P", "unit"), ("Q", "unit")])
    px, py, pz = (var_of(dv.ctx, "P", b) for b in ("e032", "e013", "e021"))
    qx, qy, qz = (var_of(dv.ctx, "Q", b) for b in ("e032", "e013", "e021"))
    want = {"e23": qx - px, "e31": qy - py, "e12": qz - pz,
            "e01": py * qz - pz * qy, "e02": pz * qx - px * qz, "e03": px * qy - py * qx}
    assert named(dv.result) == {k: sympy.expand(v) for k, v in want.items()}
    # and the line runs from P to Q: Q ∨ P = -(P ∨ Q) (eq. 116 with a = b = 3)
    rev = derive("Q & P", 3, [("P", "point"), ("Q", "point")], [("P", "unit"), ("Q", "unit")])
    assert same(rev.result, -dv.result)


def test_join_of_points_eq37_general_weights():
    """Non-unit points: the direction is pw q - qw p (homogeneous eq. 37)."""
    dv = derive("P & Q", 3, [("P", "point"), ("Q", "point")])
    g = {n: var_of(dv.ctx, "P", n) for n in ("e123", "e032", "e013", "e021")}
    h = {n: var_of(dv.ctx, "Q", n) for n in ("e123", "e032", "e013", "e021")}
    got = named(dv.result)
    for line_b, pt_b in (("e23", "e032"), ("e31", "e013"), ("e12", "e021")):
        assert got[line_b] == sympy.expand(g["e123"] * h[pt_b] - h["e123"] * g[pt_b])
    assert got["e01"] == sympy.expand(g["e013"] * h["e021"] - g["e021"] * h["e013"])


def test_join_of_points_2d():
    """2D: P ∨ Q = (px qy - py qx) e0 + (py - qy) e1 + (qx - px) e2 for unit points."""
    dv = derive("P & Q", 2, [("P", "point"), ("Q", "point")], [("P", "unit"), ("Q", "unit")])
    px, py = var_of(dv.ctx, "P", "e20"), var_of(dv.ctx, "P", "e01")
    qx, qy = var_of(dv.ctx, "Q", "e20"), var_of(dv.ctx, "Q", "e01")
    assert named(dv.result) == {"e0": sympy.expand(px * qy - py * qx),
                                "e1": py - qy, "e2": qx - px}


def test_point_on_joined_line():
    """The line P ∨ Q contains P: (P ∨ Q) ∨ P = 0 (3D, general weights)."""
    dv = derive("(P & Q) & P", 3, [("P", "point"), ("Q", "point")])
    assert dv.result.terms == {}


# ------------------------------------------------------------------- Table 3 / eq. (116)

#: Table 3 as printed in the guided tour, rows = grade of A, columns = grade of B.
TABLE3_3D = ["+++++", "+-+-+", "+++++", "+-+-+", "+++++"]     # n-D meet, 3D join
TABLE3_2D_JOIN = ["-+-+", "++++", "-+-+", "++++"]


def test_table3_printed_matches_formulas():
    for a in range(5):
        for b in range(5):
            assert TABLE3_3D[a][b] == ("-" if (a * b) % 2 else "+")            # eq. (115)
            assert TABLE3_3D[a][b] == ("-" if ((4 - a) * (4 - b)) % 2 else "+")  # eq. (116)
    for a in range(4):
        for b in range(4):
            assert TABLE3_2D_JOIN[a][b] == ("-" if ((3 - a) * (3 - b)) % 2 else "+")


def _swap(expr_ab: str, expr_ba: str, d: int, a: int, b: int):
    kinds = [("A", f"grade{a}"), ("B", f"grade{b}")]
    x = derive(expr_ab, d, kinds).result
    y = derive(expr_ba, d, kinds).result
    return x, y


@pytest.mark.parametrize("a", range(5))
@pytest.mark.parametrize("b", range(5))
def test_table3_swap_signs_3d(a, b):
    sign = 1 if TABLE3_3D[a][b] == "+" else -1
    x, y = _swap("A ^ B", "B ^ A", 3, a, b)
    assert same(x, y if sign > 0 else -y)
    assert bool(x.terms) == (a + b <= 4)             # general elements do meet
    x, y = _swap("A & B", "B & A", 3, a, b)
    assert same(x, y if sign > 0 else -y)
    assert bool(x.terms) == (a + b >= 4)


@pytest.mark.parametrize("a", range(4))
@pytest.mark.parametrize("b", range(4))
def test_table3_swap_signs_2d(a, b):
    sign = 1 if TABLE3_2D_JOIN[a][b] == "+" else -1
    x, y = _swap("A & B", "B & A", 2, a, b)
    assert same(x, y if sign > 0 else -y)
    assert bool(x.terms) == (a + b >= 3)
    # "the signs for the 2D meet are as for the 3D meet"
    msign = 1 if TABLE3_3D[a][b] == "+" else -1
    x, y = _swap("A ^ B", "B ^ A", 2, a, b)
    assert same(x, y if msign > 0 else -y)


@pytest.mark.parametrize("d", [1, 4, 5])
def test_swap_signs_other_dimensions(d):
    for a in range(d + 2):
        for b in range(d + 2):
            x, y = _swap("A & B", "B & A", d, a, b)
            sign = (-1) ** ((d + 1 - a) * (d + 1 - b))
            assert same(x, y if sign > 0 else -y), (a, b)
            x, y = _swap("A ^ B", "B ^ A", d, a, b)
            assert same(x, y if (a * b) % 2 == 0 else -y), (a, b)


# ----------------------------------------------------------------------- drills, guided tour §12.1

def test_drill1_not_a_blade():
    """e0∧e1 + e2∧e3 is a 2-vector but not a 2-blade: B ∧ B = 2 e0123 ≠ 0."""
    ctx = ctx_of(3)
    B = S.wedge(blade(ctx, "e0"), blade(ctx, "e1")) + S.wedge(blade(ctx, "e2"), blade(ctx, "e3"))
    assert named(B) == {"e01": 1, "e23": 1}
    assert named(S.wedge(B, B)) == {"e0123": 2}
    # general bivectors: B ∧ B = 2 (B01 B23 + B02 B31 + B03 B12) e0123 (Plücker condition)
    dv = derive("B ^ B", 3, [("B", "bivector")])
    v = {n: var_of(dv.ctx, "B", n) for n in ("e01", "e02", "e03", "e23", "e31", "e12")}
    assert named(dv.result) == {"e0123": sympy.expand(
        2 * (v["e01"] * v["e23"] + v["e02"] * v["e31"] + v["e03"] * v["e12"]))}
    # whereas every 2-blade a ∧ b squares to zero under ∧
    assert derive("(a ^ b) ^ (a ^ b)", 3, [("a", "vector"), ("b", "vector")]).result.terms == {}


def test_drill2_hail_caesar():
    """A ∨ e0 for a general 3D A: only the parts of A on e0123 and e123 survive,

        A ∨ e0 = A₀₁₂₃ e0 − A₁₂₃        (since ⋆e0 = e123, ⋆A ∧ e123 = A₀₁₂₃ e123 − A₁₂₃ e0123)

    so a point X = w e123 + ... gives X ∨ e0 = −w (its weight), and a plane gives 0: joining
    with the vanishing plane renders unto Caesar only the pseudoscalar and weight parts."""
    dv = derive("A", 3, [("A", "multivector")])
    ctx = dv.ctx
    res = S.join(dv.result, blade(ctx, "e0"))
    aI, a123 = var_of(ctx, "A", "e0123"), var_of(ctx, "A", "e123")
    assert named(res) == {"e0": aI, "1": -a123}
    # and the other order, by eq. (116): e0 ∨ A = (-1)^((4-1)(4-a)) A ∨ e0 per grade a
    res2 = S.join(blade(ctx, "e0"), dv.result)
    assert named(res2) == {"e0": aI, "1": a123}


@pytest.mark.parametrize("d", range(1, 6))
def test_drill3_celestial_sphere(d):
    """(A ∧ e0)² = 0 for all A."""
    dv = derive("A", d, [("A", "multivector")])
    x = S.wedge(dv.result, S.MV(dv.ctx, {1: P.const(1)}))
    assert x.terms
    assert S.gp(x, x).terms == {}


@pytest.mark.parametrize("d", range(1, 6))
def test_drill4_joining_the_universe(d):
    """I ∨ A = A = A ∨ I with I = e0 e1 ... ed (e0123 in 3D)."""
    dv = derive("A", d, [("A", "multivector")])
    I = pss(dv.ctx)
    if d == 3:
        assert named(I) == {"e0123": 1}
    assert same(S.join(I, dv.result), dv.result)
    assert same(S.join(dv.result, I), dv.result)


# ---------------------------------------------------------- bivector split, eq. (72)-(74)

def test_bivector_split_example_eq72_74():
    """B = (e1 - e3) ∧ e2 + e0 ∧ e3.

    Eq. (72) B ∧ B̃ = -2 e0123 and eq. (73) B · B̃ = 2 hold.  Eq. (71) then gives the vanishing
    part ½ B (B∧B̃)/(B·B̃) = -½ B e0123 = +½ e0 (e1 + e3) = ½ e01 + ½ e03, and the Euclidean part
    e12 + e23 + ½ e03 - ½ e01.  The guided tour prints the vanishing part of eq. (74) as
    -½ e0 (e1 + e3): that is a sign slip (with it the two parts do not add up to B, and the
    printed Euclidean part e0 ∧ (1.5 e3 - e1) is wrong too; it should read e0 ∧ ½(e3 - e1)).
    The last line's Euclidean factorization (1 + e0 e2 / 2)(e1 + e3) I_3 is right, with
    (e1 + e3) I_3 = e23 + e12."""
    ctx = ctx_of(3)
    e0, e1, e2, e3 = (blade(ctx, f"e{i}") for i in range(4))
    B = S.wedge(e1 - e3, e2) + S.wedge(e0, e3)
    assert named(B) == {"e12": 1, "e23": 1, "e03": 1}
    Bt = S.reverse(B)
    W = S.wedge(B, Bt)
    assert named(W) == {"e0123": -2}                                   # eq. (72)
    D = S.lc(B, Bt)
    assert named(D) == {"1": 2}                                        # eq. (73)
    ratio = W.scale(P.const(Fraction(1, 2)))                           # (B∧B̃)/(B·B̃)
    half = Fraction(1, 2)
    van = S.gp(B, ratio).scale(P.const(half))
    euc = S.gp(B, S.MV.scalar(ctx, 1) - ratio.scale(P.const(half)))
    assert named(van) == {"e01": half, "e03": half}
    assert same(van, S.gp(e0, e1 + e3).scale(P.const(half)))           # +½ e0 (e1 + e3)
    assert named(euc) == {"e12": 1, "e23": 1, "e03": half, "e01": -half}
    assert same(euc + van, B)
    # both are blades, and they commute (eq. 71)
    assert S.wedge(van, van).terms == {} and S.wedge(euc, euc).terms == {}
    assert same(S.gp(euc, van), S.gp(van, euc))
    # the Euclidean line is the translate (1 + e0 e2/2)(e1 + e3) I_3 of eq. (74)
    I3 = blade(ctx, "e123")
    assert named(S.gp(e1 + e3, I3)) == {"e23": 1, "e12": 1}
    trans = S.MV.scalar(ctx, 1) + S.gp(e0, e2).scale(P.const(half))
    assert same(S.gp(trans, S.gp(e1 + e3, I3)), euc)
    # the printed vanishing part -½ e0 (e1 + e3) does not complete B with this Euclidean line
    printed_van = S.gp(e0, e1 + e3).scale(P.const(-half))
    assert not same(euc + printed_van, B)
    # nor with the printed middle-line Euclidean part (e1 - e3) ∧ e2 + e0 ∧ (1.5 e3 - e1)
    printed_euc = S.wedge(e1 - e3, e2) + S.wedge(e0, e3.scale(P.const(Fraction(3, 2))) - e1)
    assert not same(printed_euc + printed_van, B)
