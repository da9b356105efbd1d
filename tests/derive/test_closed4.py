"""4D closed forms (pgagen/derive/closed4.py): log and sqrt of a normalized motor and the
bivector split, by the invariant decomposition of De Keninck and Roelfs, *Normalization,
Square Roots, and the Exponential and Logarithmic Maps in Geometric Algebras of Less than
6D*.  Checked against the reference evaluator (matrix logarithm and square root of the
left-multiplication matrix), by round trips, against the 3D closed forms on motors of a 3D
subspace, and on a case for every branch."""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.core.kinds import kind_blades
from pgagen.core.profiles import algebra as profile_algebra
from pgagen.optimize import ir, program
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference

R = reference.algebra(4)
BIV4 = ["e01", "e02", "e03", "e04", "e12", "e13", "e14", "e23", "e24", "e34"]
MOTOR4 = [b.name for b in kind_blades(profile_algebra(4), "motor")]
#: one bivector per branch of log, sqrt and split (and the general case)
CASES = {
    "random": dict(zip(BIV4, np.random.default_rng(4).normal(size=10) * 0.7)),
    "simple screw (M.e1234 = 0)": {"e12": 0.9, "e03": 0.4, "e04": -1.2},
    "near simple (M.e1234² < 1e-4)": {"e12": 1.1, "e34": 3e-3, "e13": 0.2, "e04": 0.7},
    "isoclinic": {"e12": 0.8, "e34": 0.8, "e01": 0.3, "e03": -0.2},
    "small angles (series)": {"e12": 0.03, "e34": 0.02, "e14": -0.02, "e01": 0.6},
    "one quaternion near the identity": {"e12": 0.5, "e34": 0.45, "e02": 0.3},
    "pure translation": {"e01": 0.5, "e02": -1.5, "e03": 2.0, "e04": 0.1},
    "large angles (⟨M⟩₀ < 0)": {"e12": 2.2, "e34": 0.5, "e13": 0.4, "e03": 1.0},
    "a quaternion past a quarter turn": {"e12": 1.2, "e34": -0.6, "e24": 0.3},
}


def _kernel(expr: str, inputs, assume=(), profile=None):
    extra = {"profile": profile} if profile else {}
    return compile_kernel(KernelSpec("k", expr, 4, list(inputs), list(assume), **extra))


def _run(k, values) -> np.ndarray:
    got = program.evaluate(k.program, values)
    n = len(next(iter(next(iter(values.values())).values())))
    return R.from_named({b.name: np.asarray(got.get(b.name, np.zeros(n)), dtype=float)
                         for b in k.out_blades})


def _bivectors(case: str) -> dict[str, np.ndarray]:
    return {n: np.array([CASES[case].get(n, 0.0)]) for n in BIV4}


def _motor_values(M: np.ndarray) -> dict:
    return {"M": dict(zip(MOTOR4, R.to_named(M, MOTOR4)))}


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_log_4d_matches_reference_and_round_trips(case, sign):
    """log M equals the reference's logarithm of whichever of ±M has ⟨M⟩₀ ≥ 0, and
    exp(log M) = ±M, on every branch (M and −M: the sign select)."""
    M = sign * R.exp(R.from_named(_bivectors(case)))
    L = _run(_kernel("log(M)", [("M", "motor")], [("M", "normalized")]), _motor_values(M))
    assert np.abs(R.grade(L, 2) - L).max() == 0.0
    np.testing.assert_allclose(L, R.log(M), atol=1e-11)
    positive = M * np.where(M[0] < 0, -1.0, 1.0)
    np.testing.assert_allclose(R.exp(L), positive, atol=1e-12)


@pytest.mark.parametrize("profile", ["ganja", "klein"])
def test_principal_log_4d_keeps_exp_of_log(profile):
    """ganja's and Klein's log is the principal one in 4D too: exp(log M) = M also for
    ⟨M⟩₀ < 0."""
    rng = np.random.default_rng(8)
    M = R.exp(R.from_named({n: rng.normal(size=64) * 1.1 for n in BIV4}))
    assert (M[0] < 0).any()
    k = _kernel("log(M)", [("M", "motor")], [("M", "normalized")], profile)
    np.testing.assert_allclose(R.exp(_run(k, _motor_values(M))), M, atol=1e-10)


def test_log_of_exp_is_the_bivector_in_the_principal_range():
    """log(exp B) = B when α₁ + α₂ < π/2 (so ⟨exp B⟩₀ > 0), the pair of angles that a
    random bivector of that size has."""
    rng = np.random.default_rng(5)
    B = R.from_named({n: rng.normal(size=200) for n in BIV4})
    E = R.to_named(B, ["e12", "e13", "e14", "e23", "e24", "e34"])
    B = B * (0.7 / np.maximum(np.sqrt((E ** 2).sum(axis=0)), 1.0))   # |α₁| + |α₂| ≤ 0.99
    k = _kernel("log(exp(B))", [("B", "bivector")])
    np.testing.assert_allclose(_run(k, {"B": dict(zip(BIV4, R.to_named(B, BIV4)))}), B,
                               atol=1e-12)


def test_log_4d_of_a_3d_motor_is_the_3d_log():
    """A motor of the 3D subspace (e0..e3) has the same logarithm in 3D and 4D (the 3D
    closed form, eq. 108-114 of the guided tour, against the 4D one)."""
    rng = np.random.default_rng(6)
    R3 = reference.algebra(3)
    names3 = ["e01", "e02", "e03", "e12", "e13", "e23"]
    vals = {n: rng.normal(size=32) for n in names3}
    M3 = R3.exp(R3.from_named(vals))
    M4 = R.exp(R.from_named(vals))
    motor3 = [b.name for b in kind_blades(profile_algebra(3), "motor")]
    k3 = compile_kernel(KernelSpec("k", "log(M)", 3, [("M", "motor")], [("M", "normalized")]))
    got3 = program.evaluate(k3.program, {"M": dict(zip(motor3, R3.to_named(M3, motor3)))})
    L4 = _run(_kernel("log(M)", [("M", "motor")], [("M", "normalized")]), _motor_values(M4))
    for name in names3:
        (c3,), = [R3.to_named(R3.from_named({b.name: np.asarray(got3[b.name], float)
                                             for b in k3.out_blades}), [name])]
        np.testing.assert_allclose(R.to_named(L4, [name])[0], c3, atol=1e-12)


@pytest.mark.parametrize("case", list(CASES))
def test_sqrt_4d_squares_back_to_rounding(case):
    """sqrt(M)² = M to ~1e-14 on every branch (1 + c± < 0 keeps its precision through
    σ±/(1 − c±)), and sqrt(M) is the reference's principal root."""
    M = R.exp(R.from_named(_bivectors(case)))
    S = _run(_kernel("sqrt(M)", [("M", "motor")], [("M", "normalized")]), _motor_values(M))
    np.testing.assert_allclose(R.gp(S, S), M, atol=2e-14)
    np.testing.assert_allclose(S, R.sqrt(M), atol=1e-10)


def test_sqrt_4d_drift_on_random_motors():
    """On 2000 random motors the square's error stays at rounding level except next to a
    half turn of one quaternion (1 + c± < 0.1), where the root itself is ill-conditioned."""
    rng = np.random.default_rng(9)
    M = R.exp(R.from_named({n: rng.normal(size=2000) * 0.8 for n in BIV4}))
    S = _run(_kernel("sqrt(M)", [("M", "motor")], [("M", "normalized")]), _motor_values(M))
    err = np.abs(R.gp(S, S) - M).max(axis=0)
    mu = R.to_named(M, ["e1234"])[0]
    away = np.minimum(1 + M[0] + mu, 1 + M[0] - mu) > 0.1
    assert away.sum() > 1000 and err[away].max() < 5e-14 and err.max() < 1e-11


def _split(B: dict) -> tuple[np.ndarray, np.ndarray]:
    values = {"B": B}
    return (_run(_kernel("split(B, 0)", [("B", "bivector")]), values),
            _run(_kernel("split(B, 1)", [("B", "bivector")]), values))


def _euclid_norm2(X: np.ndarray) -> np.ndarray:
    return (R.to_named(X, ["e12", "e13", "e14", "e23", "e24", "e34"]) ** 2).sum(axis=0)


@pytest.mark.parametrize("case", [c for c in CASES if c != "pure translation"])
def test_split_4d_parts_are_simple_commute_and_sum_to_b(case):
    """split(B, 0) + split(B, 1) = B, each part is simple (Bᵢ ∧ Bᵢ = 0), they commute,
    the first has the larger angle, and exp B = exp B₁ exp B₂ (the invariant
    decomposition) — the isoclinic case through its branch."""
    B = _bivectors(case)
    B1, B2 = _split(B)
    Bm = R.from_named(B)
    np.testing.assert_allclose(B1 + B2, Bm, atol=1e-14)
    for part in (B1, B2):
        assert np.abs(R.wedge(part, part)).max() < 1e-13
    assert np.abs(R.gp(B1, B2) - R.gp(B2, B1)).max() < 1e-13
    assert (_euclid_norm2(B1) >= _euclid_norm2(B2) - 1e-14).all()
    np.testing.assert_allclose(R.gp(R.exp(B1), R.exp(B2)), R.exp(Bm), atol=1e-12)


def test_split_4d_of_an_ideal_and_a_screw_bivector():
    """An ideal bivector is all second part; a simple screw splits into its rotation and its
    translation along the axis (the 3D split's Euclidean and vanishing lines)."""
    B1, B2 = _split(_bivectors("pure translation"))
    assert np.abs(B1).max() == 0.0
    np.testing.assert_allclose(B2, R.from_named(_bivectors("pure translation")), atol=0)
    B1, B2 = _split(_bivectors("simple screw (M.e1234 = 0)"))
    np.testing.assert_allclose(B1[:, 0], R.from_named({"e12": 0.9}), atol=1e-15)
    np.testing.assert_allclose(B2[:, 0], R.from_named({"e03": 0.4, "e04": -1.2}), atol=1e-15)


def test_split_4d_matches_reference():
    """The split of random bivectors equals the reference's (its own route: the two roots
    of λ² + xλ + W²/4)."""
    rng = np.random.default_rng(12)
    B = {n: rng.normal(size=50) for n in BIV4}
    B1, B2 = _split(B)
    want1, want2 = R.split(R.from_named(B))
    np.testing.assert_allclose(B1, want1, atol=1e-11)
    np.testing.assert_allclose(B2, want2, atol=1e-11)


@pytest.mark.parametrize("expr, inputs, assume", [
    ("log(M)", [("M", "motor")], [("M", "normalized")]),
    ("sqrt(M)", [("M", "motor")], [("M", "normalized")]),
    ("split(B, 0)", [("B", "bivector")], []),
    ("exp(B)", [("B", "bivector")], []),
])
def test_4d_branch_conditions_read_in_user_terms(expr, inputs, assume):
    """Every special path of a 4D closed form is a real branch whose condition names the
    input's fields or a named quantity, never an internal temporary."""
    paths = _kernel(expr, inputs, assume).program.paths()
    assert paths
    for path in paths:
        assert "_d" not in path["when"] and "_t" not in path["when"], path["when"]


def _key(target) -> tuple:
    return ("t", target.index) if isinstance(target, ir.Temp) else ("v", target.index)


def _taken(k, values: dict) -> set[str]:
    """The conditions of ``k``'s special paths that some sample takes (the program run as
    program.evaluate runs it, both blocks of each If, recording each comparison)."""
    prog = k.program
    env: dict = {}
    for i, var in enumerate(prog.ctx.vars):
        if var.input is not None and var.input in values:
            env[("v", i)] = np.asarray(values[var.input][var.blade], dtype=float)
    taken: set[str] = set()
    with np.errstate(all="ignore"):
        for st in prog.body:
            ev = program.Evaluator(env)
            if isinstance(st, ir.Let):
                env[_key(st.target)] = ev.visit(st.expr)
                continue
            cond = ev.compare(st.cond)
            if np.any(cond):
                taken.add(program.describe_condition(prog, st.cond))
            envs = []
            for block in (st.then, st.other):
                sub = dict(env)
                for inner in block:
                    inner_ev = program.Evaluator(sub)
                    sub[_key(inner.target)] = inner_ev.visit(inner.expr)
                envs.append(sub)
            for t in st.results:
                env[_key(t)] = np.where(cond, envs[0][_key(t)], envs[1][_key(t)])
    return taken


@pytest.mark.parametrize("expr, inputs, assume", [
    ("log(M)", [("M", "motor")], [("M", "normalized")]),
    ("sqrt(M)", [("M", "motor")], [("M", "normalized")]),
    ("split(B, 0)", [("B", "bivector")], []),
])
def test_the_cases_take_every_special_path(expr, inputs, assume):
    """CASES (and their negatives) take every special path of log, sqrt and split, so the
    tests above check each branch, not only the general one."""
    k = _kernel(expr, inputs, assume)
    Bs = [R.from_named(_bivectors(c)) for c in CASES]
    B = np.concatenate(Bs, axis=1)
    if inputs[0][1] == "motor":
        M = R.exp(B)
        values = _motor_values(np.concatenate([M, -M], axis=1))
    else:
        values = {"B": dict(zip(BIV4, R.to_named(B, BIV4)))}
    assert _taken(k, values) == {p["when"] for p in k.program.paths()}


def test_pow_4d_interpolates_and_matches_reference():
    """pow(M, t) = exp(t log M) in 4D: the reference's power on random t, M^0 = 1, and
    M^½ M^½ = M (the two halves of the motion compose to it)."""
    rng = np.random.default_rng(14)
    M = R.exp(R.from_named({n: rng.normal(size=40) * 0.6 for n in BIV4}))
    t = rng.uniform(-1.0, 2.0, size=40)
    k = compile_kernel(KernelSpec("k", "pow(M, t)", 4, [("M", "motor"), ("t", "scalar")],
                                  [("M", "normalized")]))

    def power(ts):
        got = program.evaluate(k.program, {**_motor_values(M), "t": {"1": ts}})
        return R.from_named({b.name: np.asarray(got[b.name], dtype=float)
                             for b in k.out_blades})

    np.testing.assert_allclose(power(t), R.pow(M, R.scalar(t)), atol=1e-11)
    np.testing.assert_allclose(power(np.zeros(40)), R.scalar(np.ones(40)), atol=1e-14)
    half = power(np.full(40, 0.5))
    np.testing.assert_allclose(R.gp(half, half), M * np.where(M[0] < 0, -1.0, 1.0),
                               atol=1e-12)
