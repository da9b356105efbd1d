"""Conventions stage: the identity checks (see :mod:`pgagen.conventions`), each giving pass,
differs or fail for one profile and dimension.
"""

from __future__ import annotations

import math
from fractions import Fraction
from itertools import combinations

import numpy as np

from pgagen.conventions.balanced import Balanced
from pgagen.conventions.engine import (Engine, combine, kind_map, num, num_rel, rel, result,
                                       table_text)
from pgagen.core.algebra import indices
from pgagen.reference import evaluator as reference
from pgagen.simplify import sandwich as simplify
from pgagen.symbolic import multivector as S


CHECKS = ("double_dual", "join_balanced", "join_swap", "points_swap", "point_formula",
          "common_factor", "pseudoscalar", "reflection", "rotation", "engine_reference")


#: profiles that follow every rule of the guided tour (only names / storage may differ)
PAPER_RULES = {"dorst-dekeninck-2022", "lexicographic"}


def check_double_dual(eng: Engine, rng) -> dict:
    """⋆⋆S against (−1)^(grade(S)·d) S (eq. 131) and undual ∘ dual = 1 (eq. 132), by grade."""
    n, d = eng.n, eng.d
    table, inverse_ok = {}, True
    for g in range(n + 1):
        signs = []
        for c in combinations(range(n), g):
            m = sum(1 << i for i in c)
            b = eng.blade(m)
            signs.append(rel(b, S.hodge(S.hodge(b))))
            inverse_ok &= rel(b, S.unhodge(S.hodge(b))) == "+"
        table[g] = combine(signs)
    paper = {g: "+" if g * d % 2 == 0 else "-" for g in range(n + 1)}
    text = f"dual∘dual by grade {table_text(table)}; undual∘dual = 1: {inverse_ok}"
    if not inverse_ok:
        return result("fail", text, table)
    if table == paper:
        return result("pass", text + " (eq. 131)", table)
    expect_j = {g: "+" for g in range(n + 1)}
    ok = eng.profile.dual == "reversal" and table == expect_j
    return result("differs" if ok else "fail", text + " (guided tour: (−1)^(grade·d))", table)


def check_join_balanced(eng: Engine, rng, samples: int = 2) -> dict:
    """The profile's join against (B* ∧ A*)^(−*) of the balanced algebra (eq. 30-35), by grades."""
    alg = eng.alg
    bal = Balanced(eng.d, alg.degenerate, alg.pseudoscalar_sign)
    n = eng.n
    table = {}
    for a in range(n + 1):
        for b in range(n + 1):
            if a + b < n:
                continue
            signs = []
            for _ in range(samples):
                if eng.d <= 5:
                    A, B = eng.random_blade(a, rng), eng.random_blade(b, rng)
                else:                                   # keep the sparse products small
                    A, B = _basis_blade(eng, a, rng), _basis_blade(eng, b, rng)
                signs.append(num_rel(bal.join(num(eng, A), num(eng, B)),
                                      num(eng, S.join(A, B))))
            table[(a, b)] = combine(signs)
    diff = {k: v for k, v in table.items() if v not in ("+", "0")}
    if not diff:
        return result("pass", "join = (B* ∧ A*)^(−*) of the balanced algebra for every "
                               "pair of grades (eq. 151)", table)
    status = "fail" if eng.profile.name in PAPER_RULES else "differs"
    return result(status, "join vs balanced (B*∧A*)^(−*), grades (a,b) where not +: "
                   + table_text(diff, lambda k: f"({k[0]},{k[1]})"), table)


def _basis_blade(eng: Engine, k: int, rng) -> S.MV:
    idx = rng.choice(eng.n, size=k, replace=False)
    return eng.mv({int(sum(1 << int(i) for i in idx)): int(rng.integers(1, 4))})


def check_join_swap(eng: Engine, rng) -> dict:
    """A ∨ B = (−1)^((n−a)(n−b)) B ∨ A (eq. 116, Table 3), by grades."""
    n = eng.n
    table, ok = {}, True
    for a in range(n + 1):
        for b in range(n + 1):
            if a + b < n:
                continue
            for _ in range(5):                         # avoid incident random blades
                A, B = eng.random_blade(a, rng), eng.random_blade(b, rng)
                if S.join(A, B).terms:
                    break
            s = rel(S.join(A, B), S.join(B, A))
            want = "+" if (n - a) * (n - b) % 2 == 0 else "-"
            table[(a, b)] = s
            ok &= s == want
    minus = [k for k, v in table.items() if v == "-"]
    text = ("swap sign (−1)^((n−a)(n−b)) (eq. 116); minus at "
            + (" ".join(f"({a},{b})" for a, b in minus) or "none"))
    return result("pass" if ok else "fail", text, table)


def check_points_swap(eng: Engine, rng) -> dict:
    """P ∨ Q = −Q ∨ P for points (eq. 116; Lengyel: P ∧ Q)."""
    p, q = [int(v) for v in rng.integers(-3, 4, eng.d)], [int(v) for v in rng.integers(-3, 4, eng.d)]
    q[0] += 5
    P_, Q_ = eng.point(p), eng.point(q)
    s = rel(eng.geo_join(P_, Q_), eng.geo_join(Q_, P_))
    what = "P ∧ Q = −Q ∧ P" if eng.is_point_vector() else "P ∨ Q = −Q ∨ P"
    return result("pass" if s == "-" else "fail", f"{what}: {s == '-'}")


def check_point_formula(eng: Engine, rng) -> dict:
    """The translator T = 1 − e0 p/2 moves the origin I_d to (1 − e0 p) I_d (eq. 83, 137);
    reports the point's coefficients on the profile's blades.  Lengyel: the translator is
    the kind-map image of the guided tour's, the origin e(d+1), the point p + e(d+1)."""
    d = eng.d
    p = [int(v) for v in rng.integers(-5, 6, d)]
    if eng.is_point_vector():
        paper = Engine("dorst-dekeninck-2022", d)
        phi = kind_map(paper, eng)
        t_paper = paper.mv({0: 1}) - paper.mv({1 | 1 << (i + 1): Fraction(p[i], 2)
                                           for i in range(d)})
        T = eng.mv({phi[m][0]: c * phi[m][1] for m, c in paper.coeffs(t_paper).items()})
    else:
        T = eng.mv({0: 1}) - eng.mv({1 | 1 << (i + 1): Fraction(p[i], 2) for i in range(d)})
    moved = simplify.sandwich(T, eng.point([0] * d))
    ok = rel(eng.point(p), moved) == "+"
    terms = []
    for i in range(d + 1):                 # i = d: the weight, else coordinate i
        q = [0] * d
        if i < d:
            q[i] = 1
        x = eng.point(q) - (eng.point([0] * d) if i < d else eng.mv({}))
        (m, c), = eng.coeffs(x).items()
        blade = eng.alg.by_mask[m]
        sgn = c * blade.sign
        terms.append(("-" if sgn < 0 else "+") + (f"x{i + 1}" if i < d else "1")
                     + f"·{blade.name}")
    what = ("T ⟇ O ⟇ T̰ = p + e" + str(d + 1) if eng.is_point_vector()
            else "T O T̃ = (1 − e0 p) I_d")
    return result("pass" if ok else "fail",
                   f"{what} (eq. 83, 137): {ok}; point = " + " ".join(terms).lstrip("+"))






def check_common_factor(eng: Engine, rng) -> dict:
    """(A∧B) ∨ (B∧C) = (A∧B∧C) ∨ B = B ∨ (A∧B∧C) where grade(A∧B∧C) = n (eq. 139)."""
    n = eng.n
    table, swap_ok = {}, True
    for a in range(n + 1):
        for b in range(n + 1 - a):
            c = n - a - b
            A, B, C = (eng.random_blade(k, rng) for k in (a, b, c))
            full = S.wedge(S.wedge(A, B), C)
            if not full.terms:
                continue
            lhs = S.join(S.wedge(A, B), S.wedge(B, C))
            rhs = S.join(full, B)
            swap_ok &= rel(rhs, S.join(B, full)) in ("+", "0")
            table[(a, b, c)] = rel(rhs, lhs)
    diff = {k: v for k, v in table.items() if v not in ("+", "0")}
    text = "(A∧B) ∨ (B∧C) = (A∧B∧C) ∨ B (eq. 139)"
    if not swap_ok:
        return result("fail", text + "; (A∧B∧C) ∨ B ≠ B ∨ (A∧B∧C)", table)
    if not diff:
        return result("pass", text + " for every (a,b,c)", table)
    status = "fail" if eng.profile.name in PAPER_RULES else "differs"
    return result(status, text + "; sign at (a,b,c): "
                   + table_text(diff, lambda k: f"({k[0]},{k[1]},{k[2]})"), table)


def check_pseudoscalar(eng: Engine, rng) -> dict:
    """𝓘 ∨ A = A = A ∨ 𝓘 for the named pseudoscalar."""
    alg = eng.alg
    ii = eng.mv({alg.pseudoscalar: alg.pseudoscalar_sign})
    ok = True
    for g in range(eng.n + 1):
        A = eng.random_blade(g, rng)
        ok &= rel(A, S.join(ii, A)) == "+" and rel(A, S.join(A, ii)) == "+"
    name = alg.by_mask[alg.pseudoscalar].name
    return result("pass" if ok else "fail", f"{name} ∨ A = A = A ∨ {name}: {ok}")


def _ref(eng: Engine):
    return reference.algebra(eng.d, 0, eng.profile.name)


def _to_ref(ra, eng: Engine, x: S.MV) -> np.ndarray:
    out = np.zeros(ra.N)
    for m, c in eng.coeffs(x).items():
        out[ra._index[tuple(indices(m))]] = float(c)
    return out


def _from_ref(ra, eng: Engine, arr: np.ndarray) -> dict[int, float]:
    return {sum(1 << i for i in b): float(arr[k]) for k, b in enumerate(ra.blades)
            if abs(arr[k]) > 1e-12}


def _read_point(eng: Engine, x: dict[int, float]) -> tuple[float, list[float]]:
    """(weight, position) of a point element (coefficients by canonical mask)."""
    origin = num(eng, eng.point([0] * eng.d))
    (mw, cw), = origin.items()
    w = x.get(mw, 0.0) / cw
    pos = []
    for i in range(eng.d):
        p = [0] * eng.d
        p[i] = 1
        (mi, ci), = {m: c for m, c in num(eng, eng.point(p)).items() if m != mw}.items()
        pos.append(x.get(mi, 0.0) / ci / w if w else float("nan"))
    return w, pos


def check_reflection(eng: Engine, rng) -> dict:
    """reflect(V, X) against the guided tour's V X̂ V⁻¹ (eq. 76-77; Table 2 in 3D) for a hyperplane
    and a point reflector V and X of every grade (exact, through the kind map to the guided tour),
    and the mirrored position of a point reflected in x1 = 0 (reference evaluator)."""
    d, n = eng.d, eng.n
    paper = Engine("dorst-dekeninck-2022", d)
    phi = kind_map(eng, paper)

    def to_paper(x: S.MV) -> S.MV:
        return paper.mv({phi[m][0]: c * phi[m][1] for m, c in eng.coeffs(x).items()})

    table = {}
    refl = {"hyperplane": eng.hyperplane([1] + [0] * (d - 1), Fraction(1, 2)),
            "point": eng.point([1] + [2] * (d - 1))}
    for vname, V in refl.items():
        for g in range(n + 1):
            X = eng.random_blade(g, rng)
            got = to_paper(simplify.sandwich(V, X))
            want = simplify.sandwich(to_paper(V), to_paper(X))
            gs = g if not eng.is_point_vector() else n - g
            table[(vname, gs)] = rel(want, got)
    ra = _ref(eng)
    p = [1.5] + [0.5 * (i + 1) for i in range(d - 1)]
    plane = eng.hyperplane([1] + [0] * (d - 1), 0)
    got = _from_ref(ra, eng, ra.reflect(_to_ref(ra, eng, plane),
                                        _to_ref(ra, eng, _point_float(eng, p))))
    w, pos = _read_point(eng, got)
    mirrored = bool(np.allclose(pos, [-p[0]] + p[1:], atol=1e-9))
    geo = f"point reflected in x1 = 0: mirrored {mirrored}, weight {w:+g}"
    diff = {k: v for k, v in table.items() if v not in ("+", "0")}
    if not mirrored:
        return result("fail", geo, table)
    if not diff:
        return result("pass", "V X̂ V⁻¹ (eq. 76-77, Table 2 in 3D); " + geo, table)
    status = "fail" if eng.profile.name in PAPER_RULES else "differs"
    return result(status, "vs V X̂ V⁻¹ (eq. 76-77), by reflector and default-profile grade "
                  "of X: " + table_text(diff, lambda k: f"{k[0]}/{k[1]}") + "; " + geo, table)


def _point_float(eng: Engine, p: list[float]) -> S.MV:
    return eng.point([Fraction(v).limit_denominator(1000) for v in p])


def check_rotation(eng: Engine, rng) -> dict:
    """exp(−φL/2) turns (1, 0, …) towards +x2 (right-handed about L), reference evaluator."""
    d = eng.d
    if d < 2:
        return result("pass", "no rotations in 1D")
    ra = _ref(eng)
    phi = 0.3
    planes = (eng.hyperplane([1] + [0] * (d - 1), 0), eng.hyperplane([0, 1] + [0] * (d - 2), 0))
    lines = {"meet of x1=0, x2=0": eng.geo_meet(*planes)}
    if d == 3:
        lines["O ∨ (0,0,1)"] = eng.geo_join(eng.point([0, 0, 0]), eng.point([0, 0, 1]))
    x = _to_ref(ra, eng, eng.point([1] + [0] * (d - 1)))
    out, hands = {}, []
    for name, L in lines.items():
        l = ra.normalize(_to_ref(ra, eng, L))
        M = ra.exp(-phi / 2 * l)
        w, pos = _read_point(eng, _from_ref(ra, eng, ra.sandwich(M, x)))
        right = pos[1] > 0
        angle_ok = abs(math.hypot(pos[0], pos[1]) - 1) < 1e-9 and abs(abs(math.atan2(pos[1], pos[0])) - phi) < 1e-9
        out[name] = "right-handed" if right else "left-handed"
        hands.append(right and angle_ok)
    axes: dict[str, list[str]] = {}            # handedness -> the lines L showing it
    for k, v in out.items():
        axes.setdefault(v, []).append(k)
    text = "exp(−φL/2) turns x1 towards " + "; ".join(
        f"{'+' if v == 'right-handed' else '−'}x2 ({v}) for L = " + " and for L = ".join(ks)
        for v, ks in axes.items())
    if all(hands):
        return result("pass", text, out)
    status = "fail" if eng.profile.name in PAPER_RULES else "differs"
    return result(status, text, out)


def check_engine_reference(eng: Engine, rng) -> dict:
    """Engine and reference agree on dual, undual, join and sandwich (random blades)."""
    ra = _ref(eng)
    n = eng.n
    bad = []
    for g in range(n + 1):
        A = eng.random_blade(g, rng)
        a = _to_ref(ra, eng, A)
        for name, mine, theirs in (("dual", S.hodge(A), ra.hodge(a)),
                                   ("undual", S.unhodge(A), ra.unhodge(a))):
            if num_rel(num(eng, mine), _from_ref(ra, eng, theirs)) not in ("+", "0"):
                bad.append(f"{name}/grade{g}")
        for h in range(n - g, n + 1):
            B = eng.random_blade(h, rng)
            mine = num(eng, S.join(A, B))
            theirs = _from_ref(ra, eng, ra.join(a, _to_ref(ra, eng, B)))
            if num_rel(mine, theirs) not in ("+", "0"):
                bad.append(f"join/{g},{h}")
    V = eng.random_blade(1 if not eng.is_point_vector() else n - 1, rng)
    for g in range(n + 1):
        X = eng.random_blade(g, rng)
        mine = num(eng, simplify.sandwich(V, X))
        theirs = _from_ref(ra, eng, ra.sandwich(_to_ref(ra, eng, V), _to_ref(ra, eng, X)))
        if num_rel(mine, theirs) not in ("+", "0"):
            bad.append(f"sandwich/grade{g}")
    if bad:
        return result("fail", "engine ≠ reference: " + " ".join(bad))
    return result("pass", "engine = reference for dual, undual, join, sandwich")


CHECK_FUNCTIONS = {"double_dual": check_double_dual, "join_balanced": check_join_balanced,
          "join_swap": check_join_swap, "points_swap": check_points_swap,
          "point_formula": check_point_formula, "common_factor": check_common_factor,
          "pseudoscalar": check_pseudoscalar, "reflection": check_reflection,
          "rotation": check_rotation, "engine_reference": check_engine_reference}


def run_checks(profile: str, d: int, checks=CHECKS, seed: int = 0) -> dict[str, dict]:
    """{check name: result} for one profile and dimension; a crashing check fails."""
    eng = Engine(profile, d)
    out = {}
    for name in checks:
        rng = np.random.default_rng([seed, d, CHECKS.index(name)])
        try:
            out[name] = CHECK_FUNCTIONS[name](eng, rng)
        except Exception as exc:  # noqa: BLE001 - a crashing check is a failing check
            out[name] = result("fail", f"{type(exc).__name__}: {exc}")
    return out
