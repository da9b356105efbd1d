"""Closed-form exp, log, sqrt, pow, split and the three-point motor (pgagen/closed.py).

Every branch is hit (series near zero, pure translations, zero scalar part, M versus -M,
angles near 0 and near pi) and compared with the reference evaluator, which computes exp,
log and sqrt by a different route (matrix functions of the left-multiplication matrix).
"""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.optimize import program as program
from pgagen.reference import evaluator as reference
from pgagen.frontend.expr import ExprError
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.core.kinds import kind_blades
from pgagen.core.profiles import algebra as profile_algebra

BIV3 = ["e23", "e31", "e12", "e01", "e02", "e03"]
MOTOR3 = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]


def kernel(expr, dim, inputs, assume=()):
    return compile_kernel(KernelSpec("k", expr, dim, list(inputs), list(assume)))


def run(k, values):
    got = program.evaluate(k.program, values)
    return {b.name: np.asarray(got[b.name], dtype=float) for b in k.out_blades}


def named(R, mv, names):
    return dict(zip(names, R.to_named(mv, names)))


def motor_from(R, biv: dict) -> np.ndarray:
    return R.exp(R.from_named(biv))


def check(k, values, want_names, want, atol=1e-10):
    got = run(k, values)
    for name, w in zip(want_names, want):
        assert np.allclose(got.get(name, 0.0), w, atol=atol, rtol=1e-10), (name, got, want)


# -- exp ------------------------------------------------------------------------------------

BIVECTOR_CASES = {
    "generic": {"e23": 0.3, "e31": -0.7, "e12": 1.1, "e01": 0.4, "e02": -2.0, "e03": 0.9},
    "small angle (series)": {"e23": 1e-3, "e31": 2e-3, "e12": -1e-3, "e01": 0.5,
                             "e02": 0.2, "e03": -0.1},
    "pure translation": {"e23": 0.0, "e31": 0.0, "e12": 0.0, "e01": 0.5, "e02": -1.5,
                         "e03": 2.0},
    "near pi": {"e23": 0.0, "e31": 0.0, "e12": np.pi - 1e-7, "e01": 0.1, "e02": 0.0,
                "e03": 0.3},
    "series boundary": {"e23": 0.1, "e31": 0.0, "e12": 0.0, "e01": 0.0, "e02": 0.0,
                        "e03": 1.0},
}


@pytest.mark.parametrize("case", list(BIVECTOR_CASES))
def test_exp_matches_reference(case):
    R = reference.algebra(3)
    B = BIVECTOR_CASES[case]
    k = kernel("exp(B)", 3, [("B", "bivector")])
    want = R.to_named(R.exp(R.from_named(B)), MOTOR3)
    check(k, {"B": B}, MOTOR3, want)


def test_exp_counts_meet_published():
    ops = kernel("exp(B)", 3, [("B", "bivector")]).ops
    # docs/design.md §6: 17 mul, 8 add, 2 div, 1 sqrt, 1 cos, 1 sin
    assert (ops["mul"], ops["add"], ops["div"], ops["sqrt"]) == (17, 8, 2, 1)
    assert ops["cos"] == 1 and ops["sin"] == 1


def test_exp_of_vanishing_line_is_translator():
    # eq. (101): exp(-e0 t / 2) = 1 - e0 t / 2 exactly
    k = kernel("exp(B)", 3, [("B", "bivector")])
    got = run(k, {"B": {"e23": 0.0, "e31": 0.0, "e12": 0.0, "e01": -0.5, "e02": 1.0,
                        "e03": 0.25}})
    assert got["1"] == 1.0 and got["e01"] == -0.5 and got["e02"] == 1.0
    assert got["e0123"] == 0.0


# -- log ------------------------------------------------------------------------------------

def _motor_cases(R):
    rng = np.random.default_rng(7)
    cases = {name: motor_from(R, b) for name, b in BIVECTOR_CASES.items()}
    cases["random"] = motor_from(R, dict(zip(BIV3, rng.normal(size=6))))
    cases["negative scalar (-M)"] = -cases["generic"]
    # zero scalar part: rotation by pi about a line through (0, 1, 0), plus a slide
    cases["zero scalar part"] = motor_from(R, {"e23": 0.0, "e31": 0.0, "e12": np.pi / 2,
                                               "e01": 0.3, "e02": 0.0, "e03": 0.7})
    return cases


@pytest.mark.parametrize("case", ["generic", "small angle (series)", "pure translation",
                                  "near pi", "series boundary", "random",
                                  "negative scalar (-M)", "zero scalar part"])
def test_log_matches_reference_and_round_trips(case):
    R = reference.algebra(3)
    M = _motor_cases(R)[case]
    values = {"M": named(R, M, MOTOR3)}
    k = kernel("log(M)", 3, [("M", "motor")], [("M", "normalized")])
    want = R.to_named(R.log(M), BIV3)
    check(k, values, BIV3, want, atol=1e-8)
    # exp(log M) = ±M
    kk = kernel("exp(log(M))", 3, [("M", "motor")], [("M", "normalized")])
    got = run(kk, values)
    g = np.array([got.get(n, 0.0) for n in MOTOR3], dtype=float)
    m = R.to_named(M, MOTOR3)
    assert min(np.max(np.abs(g - m)), np.max(np.abs(g + m))) < 1e-8


def test_log_of_exp_is_identity():
    R = reference.algebra(3)
    k = kernel("log(exp(B))", 3, [("B", "bivector")])
    for case in ("generic", "small angle (series)", "pure translation"):
        B = BIVECTOR_CASES[case]
        got = run(k, {"B": B})
        for n in BIV3:
            assert abs(got.get(n, 0.0) - B[n]) < 1e-9, (case, n)


def test_log_of_pure_translation_is_its_bivector():
    # eq. (107): log(1 + B) = B when B² = 0
    k = kernel("log(M)", 3, [("M", "motor")], [("M", "normalized")])
    got = run(k, {"M": {"1": 1.0, "e23": 0.0, "e31": 0.0, "e12": 0.0, "e01": 0.2,
                        "e02": -0.4, "e03": 0.6, "e0123": 0.0}})
    assert got["e01"] == pytest.approx(0.2) and got["e03"] == pytest.approx(0.6)
    assert got["e23"] == 0.0


def test_log_counts_meet_published():
    # docs/design.md §6: 14 mul 5 add 1 div 1 acos 1 sqrt (general path; selects apart)
    ops = kernel("log(M)", 3, [("M", "motor")], [("M", "normalized")]).ops
    calls = {k: v for k, v in ops.items() if k not in ("mul", "add", "neg", "div", "sqrt",
                                                        "select")}
    assert (ops["mul"], ops["add"], ops["div"], ops["sqrt"]) == (14, 5, 1, 1)
    assert calls == {"acos": 1}


def test_normalize_is_exact_and_costs_21_mul():
    """normalize(M) of a motor off the Study condition: M M̃ = 1 exactly, M' ∝ M's rotor
    part, against the reference; 21 mul 10 add 1 div 1 sqrt (README: 10 adds is the least)."""
    R = reference.algebra(3)
    k = kernel("normalize(M)", 3, [("M", "motor")], [])
    assert (k.ops["mul"], k.ops["add"], k.ops["div"], k.ops["sqrt"]) == (21, 10, 1, 1)
    rng = np.random.default_rng(3)
    for _ in range(10):
        M = R.from_named(dict(zip(MOTOR3, rng.normal(size=8))))
        got = run(k, {"M": named(R, M, MOTOR3)})
        Mn = R.from_named({n: got.get(n, 0.0) for n in MOTOR3})
        assert np.allclose(R.to_named(R.gp(Mn, R.reverse(Mn)), MOTOR3),
                           [1, 0, 0, 0, 0, 0, 0, 0], atol=1e-12)
        check(k, {"M": named(R, M, MOTOR3)}, MOTOR3, R.to_named(R.normalize(M), MOTOR3),
              atol=1e-10)


def test_log_needs_a_normalized_motor():
    with pytest.raises(ExprError, match="normalized"):
        kernel("log(M)", 3, [("M", "motor")])


# -- sqrt, pow ----------------------------------------------------------------------------

@pytest.mark.parametrize("case", ["generic", "small angle (series)", "pure translation",
                                  "random", "negative scalar (-M)", "zero scalar part"])
def test_sqrt_squares_back(case):
    R = reference.algebra(3)
    M = _motor_cases(R)[case]
    values = {"M": named(R, M, MOTOR3)}
    k = kernel("sqrt(M)", 3, [("M", "motor")], [("M", "normalized")])
    check(k, values, MOTOR3, R.to_named(R.sqrt(M), MOTOR3), atol=1e-8)
    kk = kernel("sqrt(M) * sqrt(M)", 3, [("M", "motor")], [("M", "normalized")])
    check(kk, values, MOTOR3, R.to_named(M, MOTOR3), atol=1e-9)


def test_sqrt_counts_meet_published():
    ops = kernel("sqrt(M)", 3, [("M", "motor")], [("M", "normalized")]).ops
    assert ops["mul"] <= 21 and ops["add"] <= 6 and ops["div"] == 1 and ops["sqrt"] == 1


def test_pow_interpolates():
    R = reference.algebra(3)
    M = motor_from(R, BIVECTOR_CASES["generic"])
    k = kernel("pow(M, t)", 3, [("M", "motor"), ("t", "scalar")], [("M", "normalized")])
    for t in (0.0, 0.25, 0.5, 1.0, 2.0):
        want = R.to_named(R.exp(R.scale(R.log(M), t) if hasattr(R, "scale")
                                else t * R.log(M)), MOTOR3)
        check(k, {"M": named(R, M, MOTOR3), "t": {"1": t}}, MOTOR3, want, atol=1e-9)
    half = run(k, {"M": named(R, M, MOTOR3), "t": {"1": 0.5}})
    assert np.allclose([half[n] for n in MOTOR3], R.to_named(R.sqrt(M), MOTOR3))


# -- split ---------------------------------------------------------------------------------

def test_split_of_the_paper_example():
    """eq. (72)-(74): B = (e1 - e3)∧e2 + e0∧e3 splits into the Euclidean line
    e12 + e23 + ½e03 - ½e01 and the vanishing line ½ e0 (e1 + e3) (the guided tour prints -½;
    only +½ adds up to B)."""
    B = {"e12": 1.0, "e23": 1.0, "e31": 0.0, "e01": 0.0, "e02": 0.0, "e03": 1.0}
    eu = run(kernel("split(B, 0)", 3, [("B", "bivector")]), {"B": B})
    va = run(kernel("split(B, 1)", 3, [("B", "bivector")]), {"B": B})
    assert {n: float(eu.get(n, 0)) for n in BIV3} == {
        "e23": 1.0, "e31": 0.0, "e12": 1.0, "e01": -0.5, "e02": 0.0, "e03": 0.5}
    assert {n: float(va.get(n, 0)) for n in BIV3 if n in va} == {
        "e01": 0.5, "e02": 0.0, "e03": 0.5}


def test_split_of_vanishing_bivector_is_all_vanishing():
    B = {"e12": 0.0, "e23": 0.0, "e31": 0.0, "e01": 1.5, "e02": -2.0, "e03": 0.5}
    va = run(kernel("split(B, 1)", 3, [("B", "bivector")]), {"B": B})
    eu = run(kernel("split(B, 0)", 3, [("B", "bivector")]), {"B": B})
    assert [float(va[n]) for n in ("e01", "e02", "e03")] == [1.5, -2.0, 0.5]
    assert all(float(v) == 0.0 for v in eu.values())


# -- other dimensions ------------------------------------------------------------------------

@pytest.mark.parametrize("d", [1, 2])
def test_low_dimensions_match_reference(d):
    R = reference.algebra(d)
    from pgagen.core.profiles import algebra

    alg = algebra(d)
    biv = [b.name for b in kind_blades(alg, "bivector")]
    mot = [b.name for b in kind_blades(alg, "motor")]
    rng = np.random.default_rng(d)
    B = dict(zip(biv, rng.normal(size=len(biv))))
    M = R.exp(R.from_named(B))
    check(kernel("exp(B)", d, [("B", "bivector")]), {"B": B}, mot, R.to_named(M, mot))
    vals = {"M": named(R, M, mot)}
    check(kernel("log(M)", d, [("M", "motor")], [("M", "normalized")]), vals, biv,
          R.to_named(R.log(M), biv), atol=1e-9)
    check(kernel("sqrt(M)", d, [("M", "motor")], [("M", "normalized")]), vals, mot,
          R.to_named(R.sqrt(M), mot), atol=1e-9)


def test_higher_dimensions_are_a_clear_error():
    with pytest.raises(ExprError, match="d ≤ 4"):
        kernel("exp(B)", 5, [("B", "bivector")])
    with pytest.raises(ExprError, match="d ≤ 4"):
        kernel("log(M)", 5, [("M", "motor")], [("M", "normalized")])
    with pytest.raises(ExprError, match="d ≤ 4"):
        kernel("split(B, 0)", 5, [("B", "bivector")])


# -- 4D: the invariant decomposition (De Keninck and Roelfs 2022, Study numbers) ----------

BIV4 = ["e01", "e02", "e03", "e04", "e12", "e13", "e14", "e23", "e24", "e34"]
BIVECTOR4_CASES = {
    "random": dict(zip(BIV4, np.random.default_rng(4).normal(size=10))),
    "simple (one plane)": {"e12": 0.9, "e03": 0.4, "e04": -1.2},
    "isoclinic (α₁ = α₂)": {"e12": 0.8, "e34": 0.8, "e01": 0.3},
    "near isoclinic": {"e12": 0.8, "e34": 0.8 + 1e-7, "e02": -0.5},
    "near simple": {"e12": 1.3, "e34": 1e-7, "e13": 0.2, "e04": 0.7},
    "small (series)": {"e12": 0.03, "e34": 0.05, "e14": -0.02, "e01": 0.6},
    "series boundary": {"e12": 0.1, "e34": 0.0001, "e02": 0.2},
    "pure translation": {"e01": 0.5, "e02": -1.5, "e03": 2.0, "e04": 0.1},
    "large angles": {"e12": 2.9, "e34": -3.1, "e13": 0.4, "e03": 1.0},
}


@pytest.mark.parametrize("case", list(BIVECTOR4_CASES))
def test_exp_4d_matches_reference_on_every_branch(case):
    """exp of a 4D bivector (double rotations, isoclinic and simple ones, the series
    region, pure translations) equals the reference's scaling-and-squaring exp."""
    R = reference.algebra(4)
    B = {n: np.array([BIVECTOR4_CASES[case].get(n, 0.0)]) for n in BIV4}
    k = kernel("exp(B)", 4, [("B", "bivector")])
    names = [b.name for b in k.out_blades]
    want = R.to_named(R.exp(R.from_named(B)), names)
    check(k, {"B": B}, names, want, atol=1e-12)


def test_sqrt_4d_squares_back_and_is_the_reference_root():
    """sqrt of a normalized 4D motor (normalize(1 + M) with the Study-number normalize):
    sqrt(M)² = M and it is the reference's principal root."""
    R = reference.algebra(4)
    rng = np.random.default_rng(9)
    B = {n: rng.normal(size=32) * 0.6 for n in BIV4}
    M = R.exp(R.from_named(B))
    motor = [b.name for b in kind_blades(profile_algebra(4), "motor")]
    values = {"M": dict(zip(motor, R.to_named(M, motor)))}
    k = kernel("sqrt(M)", 4, [("M", "motor")], [("M", "normalized")])
    got = run(k, values)
    S = R.from_named({n: got.get(n, np.zeros(32)) for n in motor})
    np.testing.assert_allclose(R.gp(S, S), M, atol=1e-10)
    np.testing.assert_allclose(S, R.sqrt(M), atol=1e-9)


# -- the motor from three exact point correspondences (guided tour §6.8, eq. 93-95) -----------------

def test_motor_from_three_points_recovers_random_rigid_motions():
    from pgagen.frontend.spec import load_spec
    from pathlib import Path

    specs = load_spec(Path(__file__).resolve().parents[2] / "generated" / "pga3d.toml").kernels
    spec = next(s for s, _ in specs if s.name == "motor_from_points")
    k = compile_kernel(spec)
    R = reference.algebra(3)
    rng = np.random.default_rng(11)
    for _ in range(5):
        M = motor_from(R, dict(zip(BIV3, rng.normal(size=6))))
        values = {}
        for n in "ABC":
            x = rng.normal(size=3) * 2
            P = R.from_named({"e123": 1.0, "e032": x[0], "e013": x[1], "e021": x[2]})
            P2 = R.sandwich(M, P)
            values[n] = named(R, P, ["e032", "e013", "e021"])
            values[n + "2"] = named(R, R.div(P2, R.scalar(R.to_named(P2, ["e123"])[0])),
                                    ["e032", "e013", "e021"])
        got = run(k, values)
        g = np.array([got.get(n, 0.0) for n in MOTOR3], dtype=float)
        m = R.to_named(M, MOTOR3)
        assert min(np.max(np.abs(g - m)), np.max(np.abs(g + m))) < 1e-8
