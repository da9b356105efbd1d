"""proj / rej for every grade pair (guided tour Table 2, section 5.4) and Klein's log contract.

Where grade X > grade A the left contraction X·A vanishes, and Table 2 projects with
A⁻¹(A·X) (and rejects with A⁻¹(A∧X)): a point onto a plane gives its foot point.  The
derived kernels are checked against the reference evaluator (which restates the rule with
its own code) and both against hand formulas of elementary geometry."""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.optimize import program
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference

N = 16
LINE = ["e23", "e31", "e12", "e01", "e02", "e03"]
POINT = ["e123", "e032", "e013", "e021"]
PLANE = ["e0", "e1", "e2", "e3"]
MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
R3 = reference.algebra(3)


def _point(xyz: np.ndarray) -> dict:
    """Unit points e123 + x e032 + y e013 + z e021 (eq. 13), xyz of shape (3, N)."""
    return {"e123": np.ones(xyz.shape[1]), "e032": xyz[0], "e013": xyz[1], "e021": xyz[2]}


def _coords(p: dict) -> np.ndarray:
    return np.array([p["e032"], p["e013"], p["e021"]]) / p["e123"]


def _plane(n: np.ndarray, delta: np.ndarray) -> dict:
    """n·x = delta: n1 e1 + n2 e2 + n3 e3 - delta e0 (eq. 4)."""
    return {"e1": n[0], "e2": n[1], "e3": n[2], "e0": -delta}


def _kernel(expr: str, inputs, profile: str = "dorst-dekeninck-2022"):
    return compile_kernel(KernelSpec("k", expr, 3, inputs, [], profile))


def _run(k, inputs: dict) -> dict:
    out = program.evaluate(k.program, inputs)
    return {b.name: np.asarray(out[b.name]) * np.ones(N) for b in k.out_blades}


def _ref(expr: str, inputs: dict, blades: list[str]) -> dict:
    return dict(zip(blades, reference.evaluate_named(expr, 3, inputs, blades)))


def _agree(got: dict, want: dict, blades: list[str]) -> None:
    for b in blades:
        assert np.allclose(got.get(b, 0.0), want[b], atol=1e-9), b


@pytest.fixture
def rng():
    return np.random.default_rng(11)


def test_point_onto_plane_is_the_foot_point(rng):
    """proj(P, p) = p⁻¹(p·P): the foot of the perpendicular (section 5.4), not zero."""
    x = rng.normal(size=(3, N))
    n, delta = rng.normal(size=(3, N)), rng.normal(size=N)
    P, p = _point(x), _plane(n, delta)
    foot = x - (np.sum(n * x, axis=0) - delta) * n / np.sum(n * n, axis=0)
    want = _ref("proj(X, A)", {"X": P, "A": p}, POINT)
    assert np.allclose(_coords(want), foot)                      # the reference
    k = _kernel("proj(X, A)", [("X", "point"), ("A", "plane")])
    assert k.out_kind == "point"
    got = _run(k, {"X": P, "A": p})
    _agree(got, want, POINT)
    assert np.allclose(_coords(got), foot)                       # the kernel


def test_point_onto_line_is_the_closest_point(rng):
    a, b, x = (rng.normal(size=(3, N)) for _ in range(3))
    L = _ref("A & B", {"A": _point(a), "B": _point(b)}, LINE)
    u = b - a
    closest = a + np.sum((x - a) * u, axis=0) * u / np.sum(u * u, axis=0)
    want = _ref("proj(X, L)", {"X": _point(x), "L": L}, POINT)
    assert np.allclose(_coords(want), closest)
    got = _run(_kernel("proj(X, L)", [("X", "point"), ("L", "line")]), {"X": _point(x), "L": L})
    _agree(got, want, POINT)
    assert np.allclose(_coords(got), closest)


def test_line_onto_plane_lies_in_the_plane(rng):
    """p⁻¹(p·L): a line in p through the meet p ∧ L, along L's direction projected on p."""
    a, b = rng.normal(size=(3, N)), rng.normal(size=(3, N))
    n, delta = rng.normal(size=(3, N)), rng.normal(size=N)
    L = _ref("A & B", {"A": _point(a), "B": _point(b)}, LINE)
    p = _plane(n, delta)
    want = _ref("proj(L, p)", {"L": L, "p": p}, LINE)
    got = _run(_kernel("proj(L, p)", [("L", "line"), ("p", "plane")]), {"L": L, "p": p})
    _agree(got, want, LINE)
    # in the plane: p ∧ result = 0; through the meet point of L and p
    meet = _ref("p ^ L", {"p": p, "L": L}, POINT)
    assert np.allclose(list(_ref("p ^ R", {"p": p, "R": got}, POINT).values()), 0, atol=1e-9)
    assert np.allclose(list(_ref("R & M", {"R": got, "M": meet}, PLANE).values()), 0,
                       atol=1e-9)
    # its direction (the e23, e31, e12 part) is L's minus the normal component
    d = np.array([L["e23"], L["e31"], L["e12"]])
    d_proj = d - np.sum(d * n, axis=0) * n / np.sum(n * n, axis=0)
    g = np.array([got["e23"], got["e31"], got["e12"]])
    cross = np.cross(g.T, d_proj.T).T
    assert np.allclose(cross, 0, atol=1e-9)


def test_plane_onto_point_is_the_parallel_plane_through_it(rng):
    """(p·P)/P (eq. 59, grade p < grade P): Table 2's plane parallel to p through P."""
    x = rng.normal(size=(3, N))
    n, delta = rng.normal(size=(3, N)), rng.normal(size=N)
    P, p = _point(x), _plane(n, delta)
    want = _ref("proj(p, P)", {"p": p, "P": P}, PLANE)
    got = _run(_kernel("proj(p, P)", [("p", "plane"), ("P", "point")]), {"p": p, "P": P})
    _agree(got, want, PLANE)
    normal = np.array([got["e1"], got["e2"], got["e3"]])
    assert np.allclose(np.cross(normal.T, n.T), 0, atol=1e-9)           # parallel to p
    assert np.allclose(np.sum(normal * x, axis=0) + got["e0"], 0, atol=1e-9)   # through P


def test_line_onto_point_is_the_parallel_line_through_it(rng):
    a, b, x = (rng.normal(size=(3, N)) for _ in range(3))
    L = _ref("A & B", {"A": _point(a), "B": _point(b)}, LINE)
    got = _run(_kernel("proj(L, P)", [("L", "line"), ("P", "point")]), {"L": L, "P": _point(x)})
    _agree(got, _ref("proj(L, P)", {"L": L, "P": _point(x)}, LINE), LINE)
    # through P (the join of the line and P vanishes) and along L
    join = _ref("R & P", {"R": got, "P": _point(x)}, PLANE)
    assert np.allclose(list(join.values()), 0, atol=1e-9)
    g, d = np.array([got[b] for b in LINE[:3]]), np.array([L[b] for b in LINE[:3]])
    assert np.allclose(np.cross(g.T, d.T), 0, atol=1e-9)


@pytest.mark.parametrize("x_kind", ["point", "line"])
def test_rejection_of_a_higher_grade_follows_table_2(rng, x_kind):
    """rej(X, p) = p⁻¹(p ∧ X) where grade X > grade p: nonzero, equal in derivation and
    reference, and proj + rej = p⁻¹(p·X + p∧X) = p⁻¹ p X = X.  (For a point and a line,
    L ∧ P has grade 5 and the rejection vanishes in 3D.)"""
    blades = {"point": POINT, "line": LINE}[x_kind]
    X = {b: rng.normal(size=N) for b in blades}
    vals = {"X": X, "A": {b: rng.normal(size=N) for b in PLANE}}
    k_rej = _kernel("rej(X, A)", [("X", x_kind), ("A", "plane")])
    got = _run(k_rej, vals)
    want = _ref("rej(X, A)", vals, [b.name for b in k_rej.out_blades])
    _agree(got, want, list(want))
    assert max(np.max(np.abs(v)) for v in got.values()) > 1e-3
    k_sum = _kernel("proj(X, A) + rej(X, A)", [("X", x_kind), ("A", "plane")])
    total = _run(k_sum, vals)
    _agree(total, X, blades)
    with pytest.raises(ValueError, match="identically zero"):
        _kernel("rej(X, L)", [("X", "point"), ("L", "line")])


# -- Klein's log contract -------------------------------------------------------------------

def _motors(rng, angle: float) -> dict:
    """Normalized motors exp(B) whose rotation angle is about 2·angle."""
    axis = rng.normal(size=(3, N))
    axis /= np.linalg.norm(axis, axis=0)
    biv = {"e23": angle * axis[0], "e31": angle * axis[1], "e12": angle * axis[2],
           "e01": rng.normal(size=N), "e02": rng.normal(size=N), "e03": rng.normal(size=N)}
    return _ref("exp(B)", {"B": biv}, MOTOR)


@pytest.mark.parametrize("angle", [0.4, 2.4])
def test_klein_log_keeps_exp_of_log(rng, angle):
    """klein: exp(log m) = m (motor.hpp); the default profile returns the log of whichever
    of ±M has ⟨M⟩₀ ≥ 0, so there exp(log M) = -M when ⟨M⟩₀ < 0."""
    M = _motors(rng, angle)
    assert np.all(M["1"] < 0) == (angle > np.pi / 2)
    for profile, sign in (("klein", 1.0), ("dorst-dekeninck-2022",
                                           -1.0 if angle > np.pi / 2 else 1.0)):
        spec = KernelSpec("k", "log(M)", 3, [("M", "motor")], [("M", "normalized")], profile)
        k = compile_kernel(spec)
        log = _run(k, {"M": M})
        back = reference.evaluate_named("exp(B)", 3, {"B": log}, MOTOR, profile=profile)
        for b, v in zip(MOTOR, back):
            assert np.allclose(v, sign * M[b], atol=1e-9), (profile, b)
        # the reference of the profile states the same contract independently
        ref = reference.evaluate_named("log(M)", 3, {"M": M}, LINE, profile=profile)
        for b, v in zip(LINE, ref):
            assert np.allclose(log[b], v, atol=1e-8), (profile, b)
