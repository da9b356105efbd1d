"""Tests of the independent numeric reference evaluator (pgagen.reference.evaluator) against the guided tour."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference.evaluator import RefAlgebra, algebra, evaluate, evaluate_named, max_outside

from helpers import PAPER_DATA as DATA  # noqa: E402

A3 = algebra(3)
A2 = algebra(2)

POINT3 = ["e123", "e032", "e013", "e021"]
LINE3 = ["e01", "e02", "e03", "e23", "e31", "e12"]
BIV3 = LINE3
MOTOR3 = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]


def cell(alg: RefAlgebra, text: str) -> np.ndarray:
    """A Figure-1 style cell ("0", "1", "-1", "e01", "-e021") as a multivector."""
    if text == "0":
        return np.zeros(alg.N)
    sign = -1.0 if text.startswith("-") else 1.0
    return alg.blade(text.lstrip("-"), sign)


def point3(x, y, z, w=1.0):
    """Guided tour eq. (13)/(137): X = (1 - e0 x) I_3 = e123 + x e032 + y e013 + z e021."""
    return A3.from_named({"e123": w, "e032": x, "e013": y, "e021": z})


def rng():
    return np.random.default_rng(12345)


# ---------------------------------------------------------------------------- names

def test_names_are_self_describing():
    a = A3
    assert np.allclose(a.blade("e021"), -a.blade("e012"))
    assert np.allclose(a.blade("e31"), -a.blade("e13"))
    assert np.allclose(a.blade("e20"), -a.blade("e02"))
    assert np.allclose(a.blade("e0123"), a.gp(a.gp(a.blade("e0"), a.blade("e1")),
                                              a.gp(a.blade("e2"), a.blade("e3"))))
    mv = a.from_named({"e021": 2.0, "e1": 3.0})
    assert np.allclose(a.to_named(mv, ["e012", "e021", "e1", "e2"]), [-2.0, 2.0, 3.0, 0.0])
    assert a.parse_blade("1") == (0, 1.0)
    with pytest.raises(ValueError):
        a.parse_blade("e11")
    with pytest.raises(ValueError):
        a.parse_blade("e4")
    with pytest.raises(ValueError):
        a.parse_blade("x12")


def test_named_batches_broadcast():
    xs = np.linspace(0, 1, 5)
    mv = A3.from_named({"e123": 1.0, "e032": xs})
    assert mv.shape == (16, 5)
    assert np.allclose(A3.to_named(mv, ["e032"])[0], xs)
    assert np.allclose(A3.to_named(mv, ["e123"])[0], np.ones(5))


# ---------------------------------------------------------------------------- the paper's tables

def test_figure1_cayley_table_cell_by_cell():
    table = json.loads((DATA / "paper_figure1_cayley3d.json").read_text())["table"]
    assert len(table) == 225
    for key, want in table.items():
        left, right = key.split("*")
        got = A3.gp(A3.blade(left), A3.blade(right))
        assert np.array_equal(got, cell(A3, want)), (key, want)


def test_figure1_scalar_row_and_column():
    one = A3.scalar(1.0)
    for name in A3.names:
        b = A3.blade(name)
        assert np.array_equal(A3.gp(one, b), b)
        assert np.array_equal(A3.gp(b, one), b)


def test_table4_hodge_entry_by_entry():
    table = json.loads((DATA / "paper_table4_hodge3d.json").read_text())["hodge"]
    assert len(table) == 16
    I = A3.blade("e0123")
    for src, want in table.items():
        got = A3.hodge(A3.blade(src))
        assert np.array_equal(got, cell(A3, want)), (src, want)
        # defining property: S ∧ ⋆S = I
        assert np.array_equal(A3.wedge(A3.blade(src), got), I), src


@pytest.mark.parametrize("d", range(1, 9))
def test_double_hodge_sign_eq131(d):
    alg = algebra(d)
    eye = np.eye(alg.N)  # column i = basis blade i
    twice = alg.hodge(alg.hodge(eye))
    signs = np.where((alg.grades * d) % 2 == 0, 1.0, -1.0)
    assert np.array_equal(twice, eye * signs[None, :])
    assert np.array_equal(alg.unhodge(alg.hodge(eye)), eye)
    assert np.array_equal(alg.hodge(alg.unhodge(eye)), eye)


def test_cayley_metric_general_d():
    for d in (1, 2, 4, 5):
        alg = algebra(d)
        for i in range(d + 1):
            e = alg.blade(f"e{i}")
            want = 0.0 if i == 0 else 1.0
            assert np.array_equal(alg.gp(e, e), alg.scalar(want))
            for j in range(i + 1, d + 1):
                f = alg.blade(f"e{j}")
                assert np.array_equal(alg.gp(e, f), -alg.gp(f, e))
                assert np.array_equal(alg.gp(e, f), alg.blade(f"e{i}{j}"))


def test_other_degenerate_index():
    alg = RefAlgebra(3, degenerate=3)
    assert np.array_equal(alg.gp(alg.blade("e3"), alg.blade("e3")), np.zeros(16))
    assert np.array_equal(alg.gp(alg.blade("e0"), alg.blade("e0")), alg.scalar(1.0))
    assert np.array_equal(alg.gp(alg.blade("e23"), alg.blade("e23")), np.zeros(16))


# ---------------------------------------------------------------------------- products

def test_vector_products_decompose():
    r = rng()
    for d in (2, 3, 5):
        alg = algebra(d)
        a = alg.random(r, (4,), grades=[1])
        b = alg.random(r, (4,), grades=[1])
        ab = alg.gp(a, b)
        assert np.allclose(ab, alg.lc(a, b) + alg.wedge(a, b))
        assert np.allclose(alg.lc(a, b), alg.rc(a, b))
        assert np.allclose(alg.sp(a, b), alg.lc(a, b))
        assert np.allclose(alg.cp(a, b), alg.wedge(a, b))
        # dot uses only the Euclidean part
        eu = [f"e{i}" for i in range(1, d + 1)]
        dot = (alg.to_named(a, eu) * alg.to_named(b, eu)).sum(axis=0)
        assert np.allclose(alg.lc(a, b)[0], dot)


def test_contractions_and_grades_random():
    r = rng()
    alg = A3
    a = alg.random(r, (3,))
    b = alg.random(r, (3,))
    for k, l in itertools.product(range(5), repeat=2):
        ak, bl = alg.grade(a, k), alg.grade(b, l)
        ab = alg.gp(ak, bl)
        assert np.allclose(alg.wedge(ak, bl), alg.grade(ab, k + l))
        assert np.allclose(alg.lc(ak, bl), alg.grade(ab, l - k) if l >= k else 0 * ab)
        assert np.allclose(alg.rc(ak, bl), alg.grade(ab, k - l) if k >= l else 0 * ab)
    # associativity and the reverse anti-automorphism
    c = alg.random(r, (3,))
    assert np.allclose(alg.gp(alg.gp(a, b), c), alg.gp(a, alg.gp(b, c)))
    assert np.allclose(alg.reverse(alg.gp(a, b)), alg.gp(alg.reverse(b), alg.reverse(a)))
    assert np.allclose(alg.involute(alg.gp(a, b)), alg.gp(alg.involute(a), alg.involute(b)))
    assert np.allclose(alg.conjugate(a), alg.reverse(alg.involute(a)))


def test_batch_broadcasting():
    r = rng()
    a = A3.random(r, (4, 1))
    b = A3.random(r, (3,))
    out = A3.gp(a, b)
    assert out.shape == (16, 4, 3)
    assert np.allclose(out[:, 2, 1], A3.gp(a[:, 2, 0], b[:, 1]))
    assert A3.gp(a, 2.0).shape == (16, 4, 1)
    assert np.allclose(A3.gp(a, 2.0), 2 * a)


def test_large_dimension_products():
    alg = algebra(8)
    r = rng()
    a = alg.random(r, (2,), grades=[1])
    b = alg.random(r, (2,), grades=[1])
    assert np.allclose(alg.gp(a, b), alg.lc(a, b) + alg.wedge(a, b))
    I = alg.pseudoscalar()
    assert np.array_equal(alg.hodge(alg.scalar(1.0)), I)


# ---------------------------------------------------------------------------- join

def test_point_formula_eq137():
    r = rng()
    for d in (2, 3, 4):
        alg = algebra(d)
        x = r.standard_normal(d)
        Id = alg.blade("e" + "".join(str(i) for i in range(1, d + 1)))
        xv = alg.vector([0.0, *x])
        X = alg.gp(alg.sub(alg.scalar(1.0), alg.gp(alg.blade("e0"), xv)), Id)
        if d == 3:
            assert np.allclose(X, point3(*x))
        if d == 2:
            assert np.allclose(X, A2.from_named({"e12": 1.0, "e20": x[0], "e01": x[1]}))


def test_join_of_points_eq37():
    r = rng()
    p, q = r.standard_normal(3), r.standard_normal(3)
    P, Q = point3(*p), point3(*q)
    L = A3.join(P, Q)
    u = q - p
    m = np.cross(p, q)
    # (q-p) I3 - e0 (p∧q) I3 = u1 e23 + u2 e31 + u3 e12 + (p×q)·(e01, e02, e03)
    want = A3.from_named({"e23": u[0], "e31": u[1], "e12": u[2],
                          "e01": m[0], "e02": m[1], "e03": m[2]})
    assert np.allclose(L, want)
    # also from the expression language, on named blades
    ins = {"P": dict(zip(POINT3, [1.0, *p])), "Q": dict(zip(POINT3, [1.0, *q]))}
    got = evaluate_named("P & Q", 3, ins, LINE3)
    assert np.allclose(got, [m[0], m[1], m[2], u[0], u[1], u[2]])
    assert max_outside("P & Q", 3, ins, LINE3) < 1e-12
    assert max_outside("P & Q", 3, ins, ["e01", "e02"]) > 1e-3
    # eq. (134): ⋆P = -e0 - p
    assert np.allclose(A3.hodge(P), A3.vector([-1.0, *(-p)]))


def random_blade(alg: RefAlgebra, k: int, r: np.random.Generator) -> np.ndarray:
    out = alg.scalar(r.uniform(0.5, 2.0))
    for _ in range(k):
        out = alg.wedge(out, alg.random(r, grades=[1]))
    return out


def test_join_swap_signs_eq116_table3():
    r = rng()
    for d in (2, 3):
        alg = algebra(d)
        n = d + 1
        for a, b in itertools.product(range(n + 1), repeat=2):
            A, B = random_blade(alg, a, r), random_blade(alg, b, r)
            sign = (-1) ** ((n - a) * (n - b))
            assert np.allclose(alg.join(A, B), sign * alg.join(B, A)), (d, a, b)
            assert np.allclose(alg.wedge(A, B), (-1) ** (a * b) * alg.wedge(B, A))
    # Table 3, as printed: 3D join = meet signs (minus iff both odd); 2D join table
    table_2d = {(0, 0): -1, (0, 2): -1, (2, 0): -1, (2, 2): -1}
    for a, b in itertools.product(range(4), repeat=2):
        assert (-1) ** ((3 - a) * (3 - b)) == table_2d.get((a, b), 1)
    for a, b in itertools.product(range(5), repeat=2):
        assert (-1) ** ((4 - a) * (4 - b)) == (-1 if a % 2 and b % 2 else 1)


def test_points_join_antisymmetric_any_d():
    r = rng()
    for d in (2, 3, 4, 5):
        alg = algebra(d)
        P, Q = random_blade(alg, d, r), random_blade(alg, d, r)
        assert np.allclose(alg.join(P, Q), -alg.join(Q, P))


# ---------------------------------------------------------------------------- inverse

def test_inverse_round_trips():
    r = rng()
    for d in (1, 2, 3, 4):
        alg = algebra(d)
        a = alg.random(r, (5,))
        ai = alg.inverse(a)
        one = alg.scalar(np.ones(5))
        assert np.allclose(alg.gp(a, ai), one, atol=1e-9)
        assert np.allclose(alg.gp(ai, a), one, atol=1e-9)
    # blades and versors: Ã/(AÃ)
    P = point3(0.3, -1.2, 2.0, w=2.0)
    assert np.allclose(A3.inverse(P), A3.reverse(P) / A3.gp(P, A3.reverse(P))[0])
    assert np.allclose(A3.div(P, P), A3.scalar(1.0))


@pytest.mark.parametrize("name", ["e0", "e01", "e0123", "1+e1"])
def test_singular_inverse_raises(name):
    mv = A3.add(A3.scalar(1.0), A3.blade("e1")) if name == "1+e1" else A3.blade(name)
    with pytest.raises(ValueError):
        A3.inverse(mv)


# ---------------------------------------------------------------------------- exp/log/sqrt

def random_motors(r, count=6):
    B = A3.from_named({k: r.uniform(-0.9, 0.9, count) for k in BIV3})
    return B, A3.exp(B)


def test_exp_log_sqrt_round_trips_motors():
    r = rng()
    B, M = random_motors(r)
    assert np.allclose(A3.gp(M, A3.reverse(M)), A3.scalar(np.ones(6)), atol=1e-12)
    assert np.allclose(A3.log(M), B, atol=1e-10)
    assert np.allclose(A3.exp(A3.log(M)), M, atol=1e-10)
    S = A3.sqrt(M)
    assert np.allclose(A3.gp(S, S), M, atol=1e-10)
    assert np.allclose(S, A3.exp(0.5 * B), atol=1e-10)
    assert np.allclose(A3.pow(M, 0.5), S, atol=1e-10)
    # guided tour eq. (90): sqrt(M) = (1+M)/sqrt(2(1+<M>)) (1 - <M>_4 / (2(1+<M>)))
    s0 = M[0]
    one = A3.scalar(np.ones(6))
    f = A3.add(one, M) / np.sqrt(2 * (1 + s0))
    g = A3.sub(one, A3.grade(M, 4) / (2 * (1 + s0)))
    assert np.allclose(A3.gp(f, g), S, atol=1e-10)


def test_exp_of_lines_eq82_eq86():
    phi = 0.7
    L = A3.blade("e12")  # a unit Euclidean line, L² = -1
    R = A3.exp(-phi / 2 * L)
    assert np.allclose(R, A3.from_named({"1": np.cos(phi / 2), "e12": -np.sin(phi / 2)}))
    t = np.array([0.5, -2.0, 1.5])
    tv = A3.vector([0.0, *t])
    T = A3.exp(A3.gp(A3.blade("e0"), tv) * -0.5)
    assert np.allclose(T, A3.sub(A3.scalar(1.0), 0.5 * A3.gp(A3.blade("e0"), tv)))
    # a translator moves a point by t (eq. 101)
    p = np.array([1.0, 2.0, 3.0])
    assert np.allclose(A3.sandwich(T, point3(*p)), point3(*(p + t)))
    # rotation keeps distances to the line and fixes points on it
    Q = A3.sandwich(R, point3(1.0, 0.0, 0.0))
    x = A3.to_named(Q, POINT3)
    assert np.isclose(x[0], 1.0) and np.isclose(x[1] ** 2 + x[2] ** 2, 1.0)
    assert np.isclose(abs(x[1]), np.cos(phi)) and np.isclose(x[3], 0.0)
    assert np.allclose(A3.sandwich(R, point3(0, 0, 2.0)), point3(0, 0, 2.0))


def test_exp_large_argument_and_scalar():
    assert np.allclose(A3.exp(A3.scalar(3.0)), A3.scalar(np.exp(3.0)))
    B = A3.blade("e12", 5.0)
    assert np.allclose(A3.exp(B), A3.from_named({"1": np.cos(5.0), "e12": np.sin(5.0)}))


def test_log_sqrt_2d_and_failures():
    r = np.random.default_rng(7)
    B = A2.from_named({"e12": r.uniform(-1, 1, 4), "e01": r.uniform(-1, 1, 4),
                       "e20": r.uniform(-1, 1, 4)})
    M = A2.exp(B)
    assert np.allclose(A2.log(M), B, atol=1e-10)
    S = A2.sqrt(M)
    # eq. (92): in 2D every motor is simple, sqrt(M) = (1+M)/sqrt(2(1+<M>))
    assert np.allclose(S, A2.add(A2.scalar(1.0), M) / np.sqrt(2 * (1 + M[0])), atol=1e-10)
    with pytest.raises(ValueError):
        A3.log(A3.blade("e0"))
    with pytest.raises(ValueError):
        A3.sqrt(A3.blade("e01"))


# ---------------------------------------------------------------------------- versors

def test_sandwich_parity_rules_eq76_77():
    p = A3.blade("e1")  # the plane x = 0
    X = point3(1.0, 2.0, 3.0)
    # odd versor: V X̂ V⁻¹ = -p X p⁻¹ on a point gives the mirrored point; the reflection is
    # an outermorphism, e1∧e2∧e3 -> (-e1)∧e2∧e3, so the weight flips to -1 (the printed
    # derivation of eq. (78) drops this sign in its first step)
    assert np.allclose(A3.reflect(p, X), -point3(-1.0, 2.0, 3.0))
    assert np.allclose(A3.reflect(A3.vector([-0.5, 1.0, 0, 0]), X), -point3(0.0, 2.0, 3.0))
    assert np.allclose(A3.sandwich(p, X), -A3.gp(A3.gp(p, X), A3.inverse(p)))
    # reflecting a plane in a plane: p q p⁻¹ with the odd sign: -p q p⁻¹ = plane mirrored
    q = A3.vector([-1.0, 1.0, 0.0, 0.0])  # plane x = 1 (n - δ e0, eq. 4)
    assert np.allclose(A3.reflect(p, q), A3.vector([-1.0, -1.0, 0.0, 0.0]))
    mixed = A3.add(A3.scalar(1.0), A3.blade("e1"))
    with pytest.raises(ValueError):
        A3.sandwich(mixed, X)
    # two reflections compose to an even versor with the same action
    q2 = A3.vector([0.0, np.cos(0.4), np.sin(0.4), 0.0])
    R = A3.gp(q2, p)
    assert np.allclose(A3.sandwich(R, X), A3.reflect(q2, A3.reflect(p, X)))


def test_projection_and_rejection_table2():
    X = point3(1.0, 2.0, 3.0)
    plane = A3.blade("e3")  # z = 0
    # Table 2: (p·P)/P is the plane parallel to p through P: here z = 3, e3 - 3 e0
    pr = A3.proj(plane, X)
    w = A3.to_named(pr, ["e0", "e1", "e2", "e3"])
    assert np.allclose(w, [-3.0, 0.0, 0.0, 1.0])
    # for a vector, pP = p·P + p∧P, so projection + rejection give p back
    assert np.allclose(A3.add(pr, A3.rej(plane, X)), plane)
    # Table 2: (L·P)/P is the line parallel to L through P
    L = A3.join(point3(0, 0, 0), point3(1, 0, 0))  # the x-axis
    par = A3.proj(L, X)
    assert np.allclose(A3.wedge(par, X), 0)  # contains X
    assert np.allclose(A3.to_named(par, ["e23", "e31", "e12"]),
                       A3.to_named(L, ["e23", "e31", "e12"]))  # same direction
    # Table 2: p \ (p·P) = p⁻¹(p·P) projects the point onto the plane
    on = A3.gp(A3.inverse(plane), A3.lc(plane, X))
    v = A3.to_named(on, POINT3)
    assert np.allclose(v[1:] / v[0], [1.0, 2.0, 0.0])


def test_split_bivector_eq72_74():
    B = A3.add(A3.wedge(A3.sub(A3.blade("e1"), A3.blade("e3")), A3.blade("e2")),
               A3.wedge(A3.blade("e0"), A3.blade("e3")))
    Br = A3.reverse(B)
    assert np.allclose(A3.wedge(B, Br), A3.blade("e0123", -2.0))     # eq. (72)
    assert np.allclose(A3.lc(B, Br), A3.scalar(2.0))                 # eq. (73)
    euc, van = A3.split(B)
    assert np.allclose(euc + van, B)
    # eq. (74), last line: Euclidean line (1 + e0 e2/2)(e1 + e3) I3 (= e12 + e23 +
    # e0∧(e3 - e1)/2).  The printed vanishing term -1/2 e0(e1 + e3) and the middle line's
    # "1.5 e3 - e1" do not sum back to B; the sum B - euclidean gives +1/2 e0(e1 + e3).
    e13 = A3.add(A3.blade("e1"), A3.blade("e3"))
    want_euc = A3.gp(A3.add(A3.scalar(1.0), 0.5 * A3.blade("e02")),
                     A3.gp(e13, A3.blade("e123")))
    assert np.allclose(euc, want_euc)
    assert np.allclose(euc, A3.from_named({"e12": 1, "e23": 1, "e03": 0.5, "e01": -0.5}))
    assert np.allclose(van, 0.5 * A3.gp(A3.blade("e0"), e13))
    assert np.allclose(A3.gp(euc, A3.reverse(euc)), A3.scalar(2.0))  # α² = B·B̃, eq. (68)
    for part in (euc, van):  # both are blades (eq. 65) ...
        assert np.allclose(A3.wedge(part, part), 0)
    assert np.allclose(A3.gp(euc, van), A3.gp(van, euc))            # ... and they commute
    # a vanishing line splits into (0, itself)
    V = A3.blade("e01")
    e, v = A3.split(V)
    assert np.allclose(e, 0) and np.allclose(v, V)
    # expression form: (2, len(blades))
    got = evaluate_named("split(B)", 3, {"B": dict(zip(A3.names, B))}, BIV3)
    assert got.shape == (2, 6)
    assert np.allclose(got[0], A3.to_named(euc, BIV3))


# ---------------------------------------------------------------------------- norms

def test_norms_eq42_eq44():
    X = point3(1.0, 2.0, 3.0, w=2.0)
    assert np.allclose(A3.norm(X), A3.scalar(2.0))
    D = A3.from_named({"e032": 3.0, "e013": 4.0})  # a vanishing point (direction)
    assert np.allclose(A3.norm(D), 0.0)
    assert np.allclose(A3.vnorm(D), A3.scalar(5.0))
    plane = A3.vector([-7.0, 0.0, 3.0, 4.0])
    assert np.allclose(A3.normalize(plane), plane / 5.0)
    with pytest.raises(ValueError):
        A3.normalize(A3.blade("e0"))


# ---------------------------------------------------------------------------- evaluate

def test_evaluate_operators_match_methods():
    r = rng()
    a, b, c = (A3.random(r, (3,)) for _ in range(3))
    vals = {"a": a, "b": b, "c": c}
    cases = {
        "a * b": A3.gp(a, b), "a ^ b": A3.wedge(a, b), "a & b": A3.join(a, b),
        "a | b": A3.lc(a, b), "a / b": A3.div(a, b), "~a": A3.reverse(a), "-a": -a,
        "a + b - c": a + b - c, "a + b ^ c": A3.wedge(a + b, c),
        "rc(a, b)": A3.rc(a, b), "sp(a, b)": A3.sp(a, b), "cp(a, b)": A3.cp(a, b),
        "dot(a, b)": A3.lc(a, b), "meet(a, b)": A3.wedge(a, b),
        "involute(a)": A3.involute(a), "conjugate(a)": A3.conjugate(a),
        "hodge(a)": A3.hodge(a), "unhodge(a)": A3.unhodge(a), "inverse(a)": A3.inverse(a),
        "norm(a)": A3.norm(a), "vnorm(a)": A3.vnorm(a), "normalize(a)": A3.normalize(a),
        "grade(a, 2)": A3.grade(a, 2), "2 * a": 2 * a, "a * 0.5": 0.5 * a,
        "exp(grade(a, 2))": A3.exp(A3.grade(a, 2)),
        "proj(a, grade(b, 1))": A3.proj(a, A3.grade(b, 1)),
        "rej(a, grade(b, 1))": A3.rej(a, A3.grade(b, 1)),
    }
    for text, want in cases.items():
        assert np.allclose(evaluate(text, 3, vals), want), text


def test_evaluate_named_motor_on_point():
    r = rng()
    B, M = random_motors(r, 4)
    p = r.standard_normal((3, 4))
    ins = {"M": dict(zip(MOTOR3, A3.to_named(M, MOTOR3))),
           "P": {"e123": 1.0, "e032": p[0], "e013": p[1], "e021": p[2]}}
    got = evaluate_named("M >> P", 3, ins, POINT3)
    assert got.shape == (4, 4)
    assert np.allclose(got[0], 1.0)
    want = A3.gp(A3.gp(M, point3(*p)), A3.reverse(M))
    assert np.allclose(got, A3.to_named(want, POINT3))
    assert max_outside("M >> P", 3, ins, POINT3) < 1e-12
    # sandwich by a normalized motor preserves distances between points
    q = r.standard_normal((3, 4))
    ins["Q"] = {"e123": 1.0, "e032": q[0], "e013": q[1], "e021": q[2]}
    L1 = evaluate("(M >> P) & (M >> Q)", 3, ins)
    L0 = evaluate("P & Q", 3, ins)
    assert np.allclose(A3.norm(L1), A3.norm(L0))
    assert np.allclose(evaluate_named("pow(M, 2)", 3, ins, MOTOR3),
                       A3.to_named(A3.gp(M, M), MOTOR3), atol=1e-9)
    assert np.allclose(evaluate("log(M)", 3, ins), B, atol=1e-10)


def test_evaluate_errors():
    with pytest.raises(ValueError):
        evaluate("a * b", 3, {"a": {"e1": 1.0}})
    with pytest.raises(ValueError):
        evaluate("split(a) * a", 3, {"a": {"e12": 1.0}})
    with pytest.raises(ValueError):
        evaluate("a / b", 3, {"a": {"e1": 1.0}, "b": {"e0": 1.0}})
