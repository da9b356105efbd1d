"""Symbolic engine vs the independent numeric reference, operation by operation, d = 1..5.

For each operation of the expression language (docs/design.md §4) an expression is derived
symbolically (pgagen.derive.evaluate) for inputs of (seeded) random kinds, turned into the
straight-line program for *every* blade of the algebra (alg.storage_order, so blades the
result should not touch are checked to be zero as well), evaluated with numpy on random inputs
and compared with pgagen.reference.evaluator.evaluate_named, which shares no product code with the
engine.  Assumptions (M:normalized motors sampled as exp of a random bivector, P:unit points,
p:normalized planes) and every Strategy variant are compared the same way.
"""

from __future__ import annotations

import zlib

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from pgagen.core import poly as P
from pgagen.optimize import program as program
from pgagen.reference import evaluator as reference
from pgagen.derive.evaluate import derive
from pgagen.frontend.expr import ExprError
from pgagen.core.kinds import kind_blades, kind_names, weight_blade
from pgagen.symbolic.multivector import Strategy

from helpers import normalized_motor

DIMS = [1, 2, 3, 4, 5]
STRATEGIES = [Strategy(), Strategy(commutator=True, materialize=True), Strategy(materialize=True)]
STRAT_IDS = ["plain", "commutator+materialize", "materialize"]
N = 3  # samples per evaluation (batched)


# ------------------------------------------------------------------------------ helpers

def rng_for(*key) -> np.random.Generator:
    return np.random.default_rng(zlib.crc32(repr(key).encode()))


def valid(kinds: list[str], d: int) -> list[str]:
    names = kind_names(d)
    return [k for k in kinds if k in names]


def random_inputs(d, kinds, assumptions, rng, n=N):
    """{name: {blade: array}}; a unit point's weight blade is 1 (the reference needs it)."""
    from pgagen.core.profiles import algebra

    alg = algebra(d)
    unit = {nm for nm, a in assumptions if a == "unit"}
    out = {}
    for name, kind in kinds:
        vals = {b.name: rng.standard_normal(n) for b in kind_blades(alg, kind)}
        if name in unit:
            vals[weight_blade(alg).name] = np.ones(n)
        out[name] = vals
    return out


def normalized_vector(d, rng, n=N):
    v = {f"e{i}": rng.standard_normal(n) for i in range(d + 1)}
    s = np.sqrt(sum(v[f"e{i}"] ** 2 for i in range(1, d + 1)))
    return {k: (x / s) for k, x in v.items()}


def compare(expr, d, kinds, assumptions=(), strategy=None, inputs=None, seed=None, n=N,
            rtol=1e-8, factor=False):
    """Derive, build the program for every blade (``factor``: with kernel extraction),
    evaluate, compare with the reference."""
    dv = derive(expr, d, kinds, list(assumptions), strategy)
    alg = dv.ctx.alg
    if inputs is None:
        inputs = random_inputs(d, kinds, assumptions, rng_for(expr, d, kinds, seed), n)
    # the program must not read a unit point's weight: give it only the declared coefficients
    prog_inputs = {nm: {b: v for b, v in vals.items() if b in dv.ctx.inputs[nm].blades}
                   for nm, vals in inputs.items()}
    out = alg.storage_order
    prog = program.build(dv.ctx, dv.result, out, factor=factor)
    got = program.evaluate(prog, prog_inputs)
    names = [b.name for b in out]
    got = np.stack([np.broadcast_to(np.asarray(got[nm], dtype=float), (n,)) for nm in names])
    ref = np.asarray(reference.evaluate_named(expr, d, inputs, names), dtype=float)
    ref = np.broadcast_to(ref.reshape(len(names), -1), got.shape)
    scale = max(1.0, float(np.abs(ref).max()))
    err = np.abs(got - ref)
    bad = err > rtol * scale
    if bad.any():
        i = int(np.argwhere(bad)[0][0])
        raise AssertionError(
            f"{expr!r} d={d} kinds={kinds} assumptions={list(assumptions)} "
            f"strategy={strategy}: blade {names[i]} engine {got[i]} reference {ref[i]}")
    return dv, prog


# ------------------------------------------------------------- bilinear and linear operations

BINARY = {
    "gp": "A * B", "gp()": "gp(A, B)", "wedge": "A ^ B", "wedge()": "wedge(A, B)",
    "meet()": "meet(A, B)", "join": "A & B", "join()": "join(A, B)", "lc": "A | B",
    "lc()": "lc(A, B)", "dot()": "dot(A, B)", "rc()": "rc(A, B)", "sp()": "sp(A, B)",
    "cp()": "cp(A, B)", "add": "A + B", "sub": "A - B",
}
OPERAND_KINDS = ["multivector", "even", "odd", "vector", "point", "line", "bivector", "rotor",
                 "translator", "direction", "scalar", "pseudoscalar", "grade0", "grade1",
                 "grade2", "grade3", "grade4"]
SMALL_KINDS = ["vector", "point", "line", "bivector", "rotor", "translator", "direction",
               "scalar", "pseudoscalar", "grade1", "grade2", "grade3"]


def kind_pairs(op, d, count=3):
    rng = rng_for("pairs", op, d)
    pool = valid(OPERAND_KINDS if d <= 4 else SMALL_KINDS + ["even"], d)
    pairs = [("multivector", "multivector")] if d <= 4 else [("even", "point")]
    while len(pairs) < count:
        pairs.append(tuple(rng.choice(pool, 2)))
    return pairs


@pytest.mark.parametrize("d", DIMS)
@pytest.mark.parametrize("op", list(BINARY))
def test_binary(op, d):
    for ka, kb in kind_pairs(op, d):
        compare(BINARY[op], d, [("A", ka), ("B", kb)])


UNARY = {
    "reverse": "~A", "reverse()": "reverse(A)", "involute()": "involute(A)",
    "conjugate()": "conjugate(A)", "hodge()": "hodge(A)", "unhodge()": "unhodge(A)",
    "neg": "-A", "norm()": "norm(A)", "vnorm()": "vnorm(A)",
}


@pytest.mark.parametrize("d", DIMS)
@pytest.mark.parametrize("op", list(UNARY))
def test_unary(op, d):
    rng = rng_for("unary", op, d)
    kinds = ["multivector"] + list(rng.choice(valid(OPERAND_KINDS, d), 3))
    for k in kinds:
        compare(UNARY[op], d, [("A", k)])


@pytest.mark.parametrize("d", DIMS)
def test_grade_selection(d):
    for k in range(d + 2):
        compare(f"grade(A, {k})", d, [("A", "multivector")])
        compare(f"grade(A * B, {k})", d,
                [("A", "even" if d == 5 else "multivector"), ("B", "vector")])


@pytest.mark.parametrize("d", DIMS)
def test_numeric_literals_and_signs(d):
    kinds = [("A", "multivector" if d < 5 else "even"), ("B", "vector")]
    for expr in ["2 * A - 0.5", "A / 4", "1.5 + A ^ B", "-3 * A", "(A + 1) * (B - 2.25)",
                 "-A * B", "-(A * B) + -B", "0.125 * (A & B) - A | B", "+A - -B", "0 * A",
                 "3", "-2.5"]:
        compare(expr, d, kinds)


def test_composite_expressions_3d():
    kinds = [("A", "multivector"), ("B", "even"), ("C", "point")]
    for expr in ["(A ^ B) & C", "~A * B * A", "hodge(A) ^ unhodge(C)", "cp(B, C) | A",
                 "conjugate(A * B) - conjugate(B) * conjugate(A)",
                 "grade(A * ~A, 0) - sp(A, ~A)", "norm(A) * vnorm(C)"]:
        compare(expr, 3, kinds)


# -------------------------------------------------------- inverse, division, sandwich, ...

#: divisor / versor kinds whose symbolic inverse exists in dimension d (and is quick)
def divisor_kinds(d):
    if d <= 3:   # (in 1D a bivector is the pseudoscalar e01: not invertible)
        return valid(["multivector", "even", "odd", "vector", "point", "line"]
                     + (["bivector"] if d > 1 else []) + ["rotor", "translator", "scalar"], d)
    # d >= 4: divisors whose A Ã is a scalar.  (Hitzer–Sangwine divisors such as 4D even,
    # odd or bivector elements are checked by test_inverse only: their fully expanded
    # quotients take 5-30 s each to derive and build.)
    return ["vector", "point", "translator", "scalar"]


def inverse_kinds(d):
    if d == 4:
        return ["even", "odd", "bivector", "rotor", "vector", "point", "translator", "scalar"]
    return divisor_kinds(d)


def operand_kinds(d):
    return valid(["multivector", "even", "point", "line"] if d <= 3 else
                 ["vector", "point", "line", "translator"], d)


def pick(kinds, d, key, count):
    rng = rng_for(key, d)
    return [kinds[i] for i in rng.permutation(len(kinds))[:count]]


@pytest.mark.parametrize("d", DIMS)
def test_inverse(d):
    for k in inverse_kinds(d) if d != 4 else pick(inverse_kinds(d), d, "inv", 4):
        dv, _ = compare("inverse(A)", d, [("A", k)])
        compare("1 / A", d, [("A", k)])


@pytest.mark.parametrize("d", [1, 2, 3])
def test_inverse_general_multivector_via_program(d):
    """Hitzer–Sangwine for n = d + 1 = 2, 3, 4 (and A A⁻¹ = 1 numerically)."""
    compare("inverse(A)", d, [("A", "multivector")])
    compare("A * inverse(A)", d, [("A", "multivector")])


def _fast_eval_mv(ctx, mv, inputs):
    """Evaluate a symbolic MV at one point without building a program (numpy monomials):
    used where the program of the fully expanded result is very large."""
    nv = len(ctx.vars)
    vals = np.zeros(nv)
    nbytes = 2 * nv

    def ev(p):
        if not p:
            return 0.0
        codes = list(p)
        raw = b"".join(c.to_bytes(nbytes, "little") for c in codes)
        exps = np.frombuffer(raw, dtype="<u2").reshape(len(codes), nv).astype(float)
        coef = np.array([float(p[c]) for c in codes])
        return float(coef @ np.prod(np.where(exps > 0, vals[None, :] ** exps, 1.0), axis=1))

    for i, var in enumerate(ctx.vars):
        if var.input is not None:
            vals[i] = inputs[var.input][var.blade]
        elif var.op == "recip":
            vals[i] = 1.0 / ev(var.args[0])
        elif var.op == "poly":
            vals[i] = ev(var.args[0])
        else:
            vals[i] = getattr(np, {"acos": "arccos", "atan2": "arctan2"}.get(var.op, var.op))(
                *[ev(a) for a in var.args])
    return {ctx.alg.by_mask[m].name: ctx.alg.by_mask[m].sign * ev(p) for m, p in mv.terms.items()}


def test_inverse_general_multivector_4d():
    """Hitzer–Sangwine n = 5.  The fully expanded result has ~3.8e5 monomials, so building its
    program takes minutes (reported); the derived coefficients are evaluated directly."""
    rng = rng_for("inv4")
    dv = derive("inverse(A)", 4, [("A", "multivector")])
    alg = dv.ctx.alg
    x = {b.name: float(rng.standard_normal()) for b in alg.storage_order}
    got = _fast_eval_mv(dv.ctx, dv.result, {"A": x})
    names = [b.name for b in alg.storage_order]
    ref = reference.evaluate_named("inverse(A)", 4, {"A": x}, names)
    got_v = np.array([got.get(nm, 0.0) for nm in names])
    assert np.allclose(got_v, ref, rtol=1e-8, atol=1e-8 * max(1.0, np.abs(ref).max()))
    # and the reference agrees that A A⁻¹ = 1
    one = reference.evaluate_named("A * inverse(A)", 4, {"A": x}, names)
    assert np.allclose(one, [1.0] + [0.0] * (len(names) - 1), atol=1e-9)


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", DIMS)
def test_division(d, si):
    rng = rng_for("div", d, si)
    for ka in pick(divisor_kinds(d), d, ("div", si), 3 if d <= 3 else 2):
        kb = operand_kinds(d)[rng.integers(len(operand_kinds(d)))]
        compare("B / A", d, [("A", ka), ("B", kb)], strategy=STRATEGIES[si])
        compare("(B + A) / (A * 2)", d, [("A", ka), ("B", kb)], strategy=STRATEGIES[si])


SANDWICH_OPS = {"sandwich": "V >> X", "sandwich()": "sandwich(V, X)",
                "nested": "V >> (V >> X)"}


def versor_kinds(d):
    if d <= 3:
        return valid(["vector", "even", "odd", "rotor", "translator", "point", "line",
                      "scalar"], d)
    return ["vector", "translator", "point", "scalar"]


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", DIMS)
@pytest.mark.parametrize("op", list(SANDWICH_OPS))
def test_sandwich(op, d, si):
    rng = rng_for("sw", op, d, si)
    vk = pick(versor_kinds(d), d, ("sw", op, si), 3 if d <= 3 else 2)
    for kv in vk:
        kx = operand_kinds(d)[rng.integers(len(operand_kinds(d)))]
        compare(SANDWICH_OPS[op], d, [("V", kv), ("X", kx)], strategy=STRATEGIES[si])


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", DIMS)
def test_proj_rej_reflect(d, si):
    strat = STRATEGIES[si]
    kx = "point" if d >= 4 else "multivector"
    for ka in pick(divisor_kinds(d), d, ("proj", si), 2):
        compare("proj(X, A)", d, [("X", kx), ("A", ka)], strategy=strat)
        compare("rej(X, A)", d, [("X", kx), ("A", ka)], strategy=strat)
    for kx in pick(operand_kinds(d), d, ("refl", si), 2):
        compare("reflect(p, X)", d, [("p", "vector"), ("X", kx)], strategy=strat)


def test_reflect_point_sign_3d():
    """Reflecting a point in a plane is -p X p⁻¹ (Table 2), i.e. p X̂ p⁻¹ (eq. 77)."""
    compare("reflect(p, X) + p * X * inverse(p)", 3, [("p", "vector"), ("X", "point")])
    dv = derive("reflect(p, X) + p * X * inverse(p)", 3, [("p", "vector"), ("X", "point")])
    # zero identically, up to the (recip) normalisation variable: evaluate
    inputs = random_inputs(3, [("p", "vector"), ("X", "point")], (), rng_for("rps"))
    got = program.evaluate(program.build(dv.ctx, dv.result, dv.ctx.alg.storage_order), inputs)
    assert max(float(np.max(np.abs(v))) for v in got.values()) < 1e-12


@pytest.mark.parametrize("d", DIMS)
def test_normalize(d):
    kinds = (valid(["even", "odd", "vector", "point", "line"] + (["bivector"] if d > 1 else [])
                   + ["rotor", "translator", "scalar"], d) if d <= 3 else
             ["vector", "point", "translator", "scalar"])
    for k in kinds:
        compare("normalize(A)", d, [("A", k)])
        # the result has unit norm
        compare("normalize(A) * ~normalize(A)", d, [("A", k)])


def test_normalize_3d_even_is_study_normalized():
    """normalize of a general 3D even element is A (AÃ)^(-1/2) (satisfies MM̃ = 1 exactly),
    not A/‖A‖: check N Ñ = 1 against the reference."""
    kinds = [("A", "even")]
    inputs = random_inputs(3, kinds, (), rng_for("study"))
    compare("normalize(A) * ~normalize(A)", 3, kinds, inputs=inputs)
    ref = reference.evaluate_named("normalize(A) * ~normalize(A)", 3, inputs, ["1", "e0123"])
    assert np.allclose(ref, [[1] * N, [0] * N])


# ------------------------------------------------------------------------------ assumptions

MOTOR_EXPRS = {
    "M >> P": [("M", "motor"), ("P", "point")],
    "M >> X": [("M", "motor"), ("X", "multivector")],
    "M >> L": [("M", "motor"), ("L", "line")],
    "M * N": [("M", "motor"), ("N", "motor")],
    "M >> (N >> P)": [("M", "motor"), ("N", "motor"), ("P", "point")],
    "(M * N) >> P": [("M", "motor"), ("N", "motor"), ("P", "point")],
    "inverse(M) - ~M": [("M", "motor")],
    "normalize(M) - M": [("M", "motor")],
    "M / N": [("M", "motor"), ("N", "motor")],
}


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", [1, 2, 3])
@pytest.mark.parametrize("expr", list(MOTOR_EXPRS))
def test_normalized_motors(expr, d, si):
    kinds = [(n, k) for n, k in MOTOR_EXPRS[expr] if k in kind_names(d) or k == "motor"]
    if d == 1 and any(k == "line" for _, k in MOTOR_EXPRS[expr]):
        pytest.skip("no lines in 1D")
    rng = rng_for("motor", expr, d, si)
    motors = [n for n, k in kinds if k == "motor"]
    ass = [(m, "normalized") for m in motors]
    for unit in (False, True):
        if unit and "P" not in dict(kinds):
            continue
        a = ass + ([("P", "unit")] if unit else [])
        inputs = random_inputs(d, kinds, a, rng)
        for m in motors:
            inputs[m] = normalized_motor(d, rng)
        compare(expr, d, kinds, a, STRATEGIES[si], inputs=inputs)


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("expr", list(MOTOR_EXPRS))
def test_normalized_motors_with_kernel_extraction(expr, d):
    """The same expressions built through pgagen.optimize.factor's kernel extraction."""
    kinds = MOTOR_EXPRS[expr]
    rng = rng_for("motor-factor", expr, d)
    motors = [n for n, k in kinds if k == "motor"]
    a = [(m, "normalized") for m in motors]
    inputs = random_inputs(d, kinds, a, rng)
    for m in motors:
        inputs[m] = normalized_motor(d, rng)
    compare(expr, d, kinds, a, STRATEGIES[1], inputs=inputs, factor=True)


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
def test_normalized_motor_on_unit_point_4d(si):
    kinds = [("M", "motor"), ("P", "point")]
    a = [("M", "normalized"), ("P", "unit")]
    rng = rng_for("m4", si)
    inputs = random_inputs(4, kinds, a, rng)
    inputs["M"] = normalized_motor(4, rng)
    compare("M >> P", 4, kinds, a, STRATEGIES[si], inputs=inputs)


def test_unit_point_weight_is_not_an_input():
    for d in DIMS:
        dv = derive("P & Q", d, [("P", "point"), ("Q", "point")], [("P", "unit")])
        wb = weight_blade(dv.ctx.alg).name
        assert wb not in dv.ctx.inputs["P"].blades
        assert wb in dv.ctx.inputs["P"].fields
        assert wb in dv.ctx.inputs["Q"].blades
    assert weight_blade(derive("P", 3, [("P", "point")]).ctx.alg).name == "e123"
    assert weight_blade(derive("P", 2, [("P", "point")]).ctx.alg).name == "e12"


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", [2, 3])
def test_unit_points(d, si):
    kinds = [("P", "point"), ("Q", "point"), ("X", "multivector")]
    a = [("P", "unit"), ("Q", "unit")]
    for expr in ["P & Q", "P >> X", "X / P", "proj(X, P)", "(P & Q) ^ X", "P * Q"]:
        compare(expr, d, kinds, a, STRATEGIES[si])


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", [1, 2, 3, 4])
def test_normalized_planes(d, si):
    kinds = [("p", "vector"), ("X", "point" if d == 4 else "multivector")]
    a = [("p", "normalized")]
    rng = rng_for("planes", d, si)
    inputs = random_inputs(d, kinds, a, rng)
    inputs["p"] = normalized_vector(d, rng)
    for expr in ["reflect(p, X)", "p >> (p >> X)", "X / p", "proj(X, p)"]:
        compare(expr, d, kinds, a, STRATEGIES[si], inputs=inputs)


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", [2, 3])
def test_normalized_flectors(d, si):
    """F:normalized odd versor, sampled as a unit plane times a normalized motor."""
    ra = reference.algebra(d)
    rng = rng_for("flector", d, si)
    F = ra.gp(ra.from_named(normalized_vector(d, rng)), ra.from_named(normalized_motor(d, rng)))
    names = [b.name for b in kind_blades(ra_alg(d), "odd")]
    rows = ra.to_named(F, names)
    for expr, kx in [("F >> X", "multivector"), ("F >> (F >> X)", "point"), ("X / F", "line"),
                     ("inverse(F) - ~F", None)]:
        kinds = [("F", "odd")] + ([("X", kx)] if kx else [])
        inputs = random_inputs(d, kinds, (), rng)
        inputs["F"] = {nm: rows[i] for i, nm in enumerate(names)}
        compare(expr, d, kinds, [("F", "normalized")], STRATEGIES[si], inputs=inputs)


def ra_alg(d):
    from pgagen.core.profiles import algebra

    return algebra(d)


DERIVED_VERSORS = {
    "normalize(A) >> X": [("A", "even"), ("X", "point")],
    "(A / norm(A)) >> X": [("A", "even"), ("X", "line")],
    "normalize(p) >> (normalize(A) >> X)": [("p", "vector"), ("A", "even"), ("X", "multivector")],
    "inverse(normalize(A)) - ~normalize(A)": [("A", "even")],
    "sqrt(sp(A, ~A)) - norm(A)": [("A", "multivector")],
    "normalize(A * B) >> X": [("A", "even"), ("B", "vector"), ("X", "point")],
    "proj(X, normalize(A ^ B))": [("A", "vector"), ("B", "vector"), ("X", "point")],
    "(X | L) / L": [("L", "line"), ("X", "point")],
    "inverse(inverse(A)) - A": [("A", "multivector")],
}


@pytest.mark.parametrize("si", range(3), ids=STRAT_IDS)
@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("expr", list(DERIVED_VERSORS))
def test_derived_versors_and_divisors(expr, d, si):
    """Versors and divisors that are computed (not inputs), so no assumption applies."""
    compare(expr, d, DERIVED_VERSORS[expr], (), STRATEGIES[si])


def test_strategies_agree_on_op_counts_direction():
    """The commutator strategy never costs more multiplications than the plain sandwich for
    the published anchor case (normalized motor on a unit point, 3D)."""
    counts = []
    for s in STRATEGIES:
        dv = derive("M >> P", 3, [("M", "motor"), ("P", "point")],
                    [("M", "normalized"), ("P", "unit")], s)
        counts.append(program.count_ops(program.build(dv.ctx, dv.result,
                                                      kind_blades(dv.ctx.alg, "point")))["mul"])
    assert counts[1] <= counts[0]


# ----------------------------------------------------------------------------- clear errors

@pytest.mark.parametrize("expr,d,kinds", [
    ("inverse(A)", 3, [("A", "direction")]),
    ("X / A", 3, [("X", "point"), ("A", "pseudoscalar")]),
    ("X / e0", 3, [("X", "point")]),
    ("V >> X", 3, [("V", "multivector"), ("X", "point")]),
    ("normalize(A)", 3, [("A", "direction")]),
    ("inverse(A)", 5, [("A", "even")]),
])
def test_errors_where_no_inverse_or_closed_form(expr, d, kinds):
    with pytest.raises(ExprError):
        derive(expr, d, kinds)


# ---------------------------------------------------------------- hypothesis: random trees

_TREE_BIN = ["*", "^", "&", "|", "+", "-", "rc", "sp", "cp"]
_TREE_UN = ["~", "-", "involute", "conjugate", "hodge", "unhodge", "grade"]
_TREE_KINDS = ["vector", "point", "line", "even", "odd", "bivector", "rotor", "translator",
               "multivector", "direction", "scalar"]


def _tree(rng, depth, names, d, top=False):
    if depth == 0 or (not top and rng.random() < 0.25):
        if rng.random() < 0.15:
            return str(rng.choice(["2", "0.5", "-1.25", "3"]))
        return str(rng.choice(names))
    if rng.random() < 0.6:
        op = str(rng.choice(_TREE_BIN))
        a, b = _tree(rng, depth - 1, names, d), _tree(rng, depth - 1, names, d)
        if op in ("rc", "sp", "cp"):
            return f"{op}({a}, {b})"
        return f"({a} {op} {b})"
    op = str(rng.choice(_TREE_UN))
    a = _tree(rng, depth - 1, names, d)
    if op == "~":
        return f"~{a}"
    if op == "-":
        return f"-{a}"
    if op == "grade":
        return f"grade({a}, {int(rng.integers(d + 2))})"
    return f"{op}({a})"


@settings(max_examples=60, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2 ** 31 - 1), d=st.integers(1, 3))
def test_random_expression_trees(seed, d):
    rng = np.random.default_rng(seed)
    kinds = [(n, str(rng.choice(valid(_TREE_KINDS, d)))) for n in ("A", "B", "C")]
    expr = _tree(rng, 3, ["A", "B", "C"], d, top=True)
    used = [(n, k) for n, k in kinds if n in expr]
    compare(expr, d, used, seed=seed)
    compare(expr, d, used, seed=seed, factor=True)


@settings(max_examples=15, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2 ** 31 - 1), d=st.integers(2, 3),
       si=st.integers(0, 2))
def test_random_sandwich_chains(seed, d, si):
    """Chains of sandwiches and divisions by random versor kinds, every strategy."""
    rng = np.random.default_rng(seed)
    vk = versor_kinds(d)
    kinds = [("U", str(rng.choice(vk))), ("V", str(rng.choice(vk))),
             ("X", str(rng.choice(operand_kinds(d))))]
    expr = str(rng.choice(["U >> (V >> X)", "(U * V) >> X", "(V >> X) / U", "proj(V >> X, U)",
                           "rej(X, U) + (U >> X)"]))
    compare(expr, d, kinds, strategy=STRATEGIES[si], seed=seed)
