"""`pgagen conventions`: sign-convention identities across dimensions and profiles.

For every dimension d and profile (:mod:`pgagen.core.profiles`) the checks below compute, with the
symbolic engine on exact integer blades (and with the independent reference evaluator for the
numeric ones), the identities of the seed (Dorst & De Keninck 2022) and report their signs:

``double_dual``      ⋆⋆S = (−1)^(grade(S)·d) S (eq. 131), undual ∘ dual = 1 (eq. 132)
``join_balanced``    the profile's join against (B* ∧ A*)^(−*) built in the balanced algebra
                     R(d+1, 1) with the reciprocal e0ʳ (e0ʳ·e0 = 1), A* = A ⌋ 𝓘ʳ,
                     𝓘ʳ = Ĩ_d ∧ e0ʳ, X^(−*) = X ⌋ 𝓘 (eq. 30-35); equal in the seed (eq. 151)
``join_swap``        A ∨ B = (−1)^((n−a)(n−b)) B ∨ A (eq. 116, Table 3), n = d + 1
``points_swap``      P ∨ Q = −Q ∨ P for points (eq. 116; Lengyel: P ∧ Q = −Q ∧ P)
``point_formula``    the point at p is (1 − e0 p) I_d (eq. 137): its coefficients on the
                     profile's point blades (Lengyel: p + e(d+1), the complement of it)
``common_factor``    (A∧B) ∨ (B∧C) = (A∧B∧C) ∨ B = B ∨ (A∧B∧C) for blades with
                     grade(A∧B∧C) = n (eq. 139)
``pseudoscalar``     𝓘 ∨ A = A = A ∨ 𝓘 (𝓘 the named pseudoscalar, Lengyel's 𝟙)
``reflection``       reflect(V, X) against V X̂ V⁻¹ (eq. 76-77; Table 2's −pXp⁻¹, −XpX⁻¹,
                     XLX⁻¹, −XPX⁻¹ in 3D) for a hyperplane and a point reflector, and the
                     mirrored position of a point reflected in x1 = 0
``rotation``         exp(−φL/2) (the profile's exp and sandwich, reference evaluator) turns the
                     point (1, 0, …) towards +x2 (right-handed about L) for L the meet of the
                     hyperplanes x1 = 0 and x2 = 0 and, in 3D, for L = O ∨ (0, 0, 1)
``engine_reference`` the symbolic engine and the reference evaluator agree on the profile's
                     dual, join and sandwich

Each check is ``pass`` (the seed's identity holds), ``differs`` (the profile's published rule
gives other signs — reported, not an error) or ``fail`` (an identity every profile must keep
is broken, a seed-rule profile breaks a seed identity, or engine and reference disagree);
``pgagen conventions`` exits with status 1 if any check fails.

``compare(P, Q, d)`` gives, for each geometric operation (meet, join, gp, dual, sandwich), the
sign of Q's result relative to P's by pair of grades where they differ, and the coefficient
map between their kinds (Q coefficient = ± P coefficient) for converting data.
"""

from __future__ import annotations

import math
from fractions import Fraction
from itertools import combinations

import numpy as np

from pgagen.core import poly as P
from pgagen.symbolic import multivector as S
from pgagen.core.algebra import indices, popcount
from pgagen.core.profiles import PROFILES, get_profile

CHECKS = ("double_dual", "join_balanced", "join_swap", "points_swap", "point_formula",
          "common_factor", "pseudoscalar", "reflection", "rotation", "engine_reference")
#: profiles that follow every rule of the seed (only names / storage may differ)
SEED_RULES = {"dorst-dekeninck-2022", "lexicographic"}


# ----------------------------------------------------------------------------------------
# exact elements through the symbolic engine (constant coefficients)
# ----------------------------------------------------------------------------------------

class _Eng:
    def __init__(self, profile: str, d: int):
        self.profile = get_profile(profile)
        self.alg = self.profile.algebra(d)
        self.ctx = S.Context(self.alg)
        self.d, self.n = d, d + 1

    def mv(self, coeffs: dict[int, int | Fraction]) -> S.MV:
        return S.MV(self.ctx, {m: P.const(P.normalize_coef(Fraction(c)))
                               for m, c in coeffs.items() if c})

    def blade(self, mask: int) -> S.MV:
        return self.mv({mask: 1})

    def coeffs(self, x: S.MV) -> dict[int, Fraction]:
        return {m: Fraction(P.const_value(p)) for m, p in x.terms.items()}

    def vector(self, rng) -> S.MV:
        return self.mv({1 << i: int(rng.integers(-20, 21)) or 1 for i in range(self.n)})

    def random_blade(self, k: int, rng) -> S.MV:
        """Wedge of k random integer vectors (nonzero); k = 0: a random scalar."""
        for _ in range(20):
            x = self.mv({0: int(rng.integers(1, 4))})
            for _ in range(k):
                x = S.wedge(x, self.vector(rng))
            if x.terms:
                return x
        return self.blade(sum(1 << i for i in range(k)))

    def is_point_vector(self) -> bool:
        return self.profile.kinds == "points"

    def geo_join(self, a: S.MV, b: S.MV) -> S.MV:
        """The join of geometry: the regressive product (plane-based) or the wedge (Lengyel)."""
        return S.wedge(a, b) if self.is_point_vector() else S.join(a, b)

    def geo_meet(self, a: S.MV, b: S.MV) -> S.MV:
        return S.join(a, b) if self.is_point_vector() else S.wedge(a, b)

    def geo_gp(self, a: S.MV, b: S.MV) -> S.MV:
        return S.antigp(a, b) if self.profile.anti else S.gp(a, b)

    def point(self, p: list) -> S.MV:
        """The point at p with weight 1: (1 − e0 p) I_d (eq. 137); Lengyel p + e(d+1)."""
        alg = self.alg
        if self.is_point_vector():
            c = {1 << i: p[i] for i in range(self.d)}
            c[1 << alg.degenerate] = 1
            return self.mv(c)
        e0p = self.mv({1 | 1 << (i + 1): p[i] for i in range(self.d)})     # e0 ∧ e_i
        i_d = self.mv({alg.pseudoscalar & ~1: 1})
        return S.gp(self.mv({0: 1}) - e0p, i_d)

    def hyperplane(self, normal: list, delta) -> S.MV:
        """n − δ e0 (eq. 4); Lengyel: rc(n − δ e(d+1)) (plane n·x = δ)."""
        if self.is_point_vector():
            c = {1 << i: normal[i] for i in range(self.d)}
            c[1 << self.alg.degenerate] = -delta
            return S.hodge(self.mv(c))
        c = {1 << (i + 1): normal[i] for i in range(self.d)}
        c[1] = -delta
        return self.mv(c)


def _rel(x: S.MV, y: S.MV) -> str:
    """Sign of y relative to x: '+', '-', '0' (both zero), '≠' (otherwise)."""
    if not x.terms and not y.terms:
        return "0"
    if x.terms == y.terms:
        return "+"
    if x.terms == (-y).terms:
        return "-"
    return "≠"


def _combine(signs: list[str]) -> str:
    s = set(signs)
    if len(s) == 1:
        return s.pop()
    s.discard("0")
    return s.pop() if len(s) == 1 else "mixed"


def _table_text(table: dict, label=lambda k: str(k)) -> str:
    return " ".join(f"{label(k)}:{v}" for k, v in table.items())


def _result(status: str, summary: str, table: dict | None = None) -> dict:
    out = {"status": status, "summary": summary}
    if table is not None:
        out["table"] = {(",".join(map(str, k)) if isinstance(k, tuple) else str(k)): v
                        for k, v in table.items()}
    return out


# ----------------------------------------------------------------------------------------
# the balanced algebra R(d+1, 1): PGA plus the reciprocal of the degenerate vector
# ----------------------------------------------------------------------------------------

class _Balanced:
    """Sparse numeric geometric algebra on the orthonormal basis f+ = (e + eʳ)/√2 (bit of the
    degenerate vector e, square +1), the Euclidean e_i, and f− = (e − eʳ)/√2 (bit n,
    square −1); so e = (f+ + f−)/√2, eʳ = (f+ − f−)/√2, e·e = eʳ·eʳ = 0, e·eʳ = 1."""

    def __init__(self, d: int, degenerate: int, pss_sign: int):
        self.n = d + 1
        self.deg = degenerate
        self.minus = 1 << self.n
        self.metric = [1.0] * self.n + [-1.0]
        self.pss_sign = pss_sign

    def gp_blade(self, a: int, b: int) -> tuple[float, int]:
        # its own sign count: pairs (i in a, j in b) with i > j are swapped past each other
        swaps = sum(1 for i in indices(a) for j in indices(b) if i > j)
        s = -1.0 if swaps % 2 else 1.0
        for i in indices(a & b):
            s *= self.metric[i]
        return s, a ^ b

    def product(self, x: dict, y: dict, keep) -> dict:
        out: dict[int, float] = {}
        for a, ca in x.items():
            for b, cb in y.items():
                s, m = self.gp_blade(a, b)
                if s and keep(a, b, m):
                    out[m] = out.get(m, 0.0) + s * ca * cb
        return {m: c for m, c in out.items() if abs(c) > 1e-12}

    def wedge(self, x, y):
        return self.product(x, y, lambda a, b, m: not a & b)

    def lc(self, x, y):
        return self.product(x, y, lambda a, b, m: popcount(m) == popcount(b) - popcount(a))

    def vec(self, i: int, reciprocal: bool = False) -> dict:
        if i != self.deg:
            return {1 << i: 1.0}
        r = 1 / math.sqrt(2)
        return {1 << i: r, self.minus: -r if reciprocal else r}

    def embed(self, pga: dict[int, float]) -> dict:
        """A PGA element given on canonical masks (bits 0..d) into the balanced algebra."""
        out: dict[int, float] = {}
        for m, c in pga.items():
            x = {0: float(c)}
            for i in indices(m):
                x = self.wedge(x, self.vec(i))
            for k, v in x.items():
                out[k] = out.get(k, 0.0) + v
        return out

    def extract(self, x: dict) -> dict[int, float]:
        """Back to canonical PGA masks; ValueError if x has a part outside PGA."""
        out: dict[int, float] = {}
        for m, c in x.items():
            if m & self.minus:
                continue
            k = math.sqrt(2) if m >> self.deg & 1 else 1.0
            out[m] = c * k
        back = self.embed(out)
        keys = set(back) | set(x)
        if any(abs(back.get(k, 0.0) - x.get(k, 0.0)) > 1e-9 for k in keys):
            raise ValueError("balanced result leaves the PGA subalgebra")
        return out

    def pseudoscalars(self) -> tuple[dict, dict]:
        """𝓘 = e0 ∧ … ∧ ed (times the named orientation) and its reciprocal
        𝓘ʳ = (reverse order, e ↦ eʳ) with 𝓘ʳ ⌋ 𝓘 = 1 (eq. 31: 𝓘ʳ = Ĩ_d ∧ e0ʳ)."""
        i_, ir = {0: float(self.pss_sign)}, {0: float(self.pss_sign)}
        for i in range(self.n):
            i_ = self.wedge(i_, self.vec(i))
        for i in reversed(range(self.n)):
            ir = self.wedge(ir, self.vec(i, reciprocal=True))
        return i_, ir

    def join(self, a: dict[int, float], b: dict[int, float]) -> dict[int, float]:
        """A ∨ B = (B* ∧ A*)^(−*), A* = A ⌋ 𝓘ʳ, X^(−*) = X ⌋ 𝓘 (eq. 30, 31, 33-34)."""
        i_, ir = self.pseudoscalars()
        da, db = self.lc(self.embed(a), ir), self.lc(self.embed(b), ir)
        return self.extract(self.lc(self.wedge(db, da), i_))


def _num(eng: _Eng, x: S.MV) -> dict[int, float]:
    return {m: float(c) for m, c in eng.coeffs(x).items()}


def _num_rel(x: dict, y: dict) -> str:
    keys = set(x) | set(y)
    nx = max([abs(v) for v in x.values()] + [0.0])
    ny = max([abs(v) for v in y.values()] + [0.0])
    if nx < 1e-9 and ny < 1e-9:
        return "0"
    tol = 1e-7 * max(1.0, nx, ny)
    if all(abs(x.get(k, 0) - y.get(k, 0)) <= tol for k in keys):
        return "+"
    if all(abs(x.get(k, 0) + y.get(k, 0)) <= tol for k in keys):
        return "-"
    return "≠"


# ----------------------------------------------------------------------------------------
# the checks
# ----------------------------------------------------------------------------------------

def check_double_dual(eng: _Eng, rng) -> dict:
    n, d = eng.n, eng.d
    table, inverse_ok = {}, True
    for g in range(n + 1):
        signs = []
        for c in combinations(range(n), g):
            m = sum(1 << i for i in c)
            b = eng.blade(m)
            signs.append(_rel(b, S.hodge(S.hodge(b))))
            inverse_ok &= _rel(b, S.unhodge(S.hodge(b))) == "+"
        table[g] = _combine(signs)
    seed = {g: "+" if g * d % 2 == 0 else "-" for g in range(n + 1)}
    text = f"dual∘dual by grade {_table_text(table)}; undual∘dual = 1: {inverse_ok}"
    if not inverse_ok:
        return _result("fail", text, table)
    if table == seed:
        return _result("pass", text + " (eq. 131)", table)
    expect_j = {g: "+" for g in range(n + 1)}
    ok = eng.profile.dual == "reversal" and table == expect_j
    return _result("differs" if ok else "fail", text + " (seed: (−1)^(grade·d))", table)


def check_join_balanced(eng: _Eng, rng, samples: int = 2) -> dict:
    alg = eng.alg
    bal = _Balanced(eng.d, alg.degenerate, alg.pseudoscalar_sign)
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
                signs.append(_num_rel(bal.join(_num(eng, A), _num(eng, B)),
                                      _num(eng, S.join(A, B))))
            table[(a, b)] = _combine(signs)
    diff = {k: v for k, v in table.items() if v not in ("+", "0")}
    if not diff:
        return _result("pass", "join = (B* ∧ A*)^(−*) of the balanced algebra for every "
                               "pair of grades (eq. 151)", table)
    status = "fail" if eng.profile.name in SEED_RULES else "differs"
    return _result(status, "join vs balanced (B*∧A*)^(−*), grades (a,b) where not +: "
                   + _table_text(diff, lambda k: f"({k[0]},{k[1]})"), table)


def _basis_blade(eng: _Eng, k: int, rng) -> S.MV:
    idx = rng.choice(eng.n, size=k, replace=False)
    return eng.mv({int(sum(1 << int(i) for i in idx)): int(rng.integers(1, 4))})


def check_join_swap(eng: _Eng, rng) -> dict:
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
            s = _rel(S.join(A, B), S.join(B, A))
            want = "+" if (n - a) * (n - b) % 2 == 0 else "-"
            table[(a, b)] = s
            ok &= s == want
    minus = [k for k, v in table.items() if v == "-"]
    text = ("swap sign (−1)^((n−a)(n−b)) (eq. 116); minus at "
            + (" ".join(f"({a},{b})" for a, b in minus) or "none"))
    return _result("pass" if ok else "fail", text, table)


def check_points_swap(eng: _Eng, rng) -> dict:
    p, q = [int(v) for v in rng.integers(-3, 4, eng.d)], [int(v) for v in rng.integers(-3, 4, eng.d)]
    q[0] += 5
    P_, Q_ = eng.point(p), eng.point(q)
    s = _rel(eng.geo_join(P_, Q_), eng.geo_join(Q_, P_))
    what = "P ∧ Q = −Q ∧ P" if eng.is_point_vector() else "P ∨ Q = −Q ∨ P"
    return _result("pass" if s == "-" else "fail", f"{what}: {s == '-'}")


def check_point_formula(eng: _Eng, rng) -> dict:
    """The translator T = 1 − e0 p/2 moves the origin I_d to (1 − e0 p) I_d (eq. 83, 137);
    reports the point's coefficients on the profile's blades.  Lengyel: the translator is
    the kind-map image of the seed's, the origin e(d+1), the point p + e(d+1)."""
    from pgagen.simplify import sandwich as simplify

    d = eng.d
    p = [int(v) for v in rng.integers(-5, 6, d)]
    if eng.is_point_vector():
        seed = _Eng("dorst-dekeninck-2022", d)
        phi = _kind_map(seed, eng)
        t_seed = seed.mv({0: 1}) - seed.mv({1 | 1 << (i + 1): Fraction(p[i], 2)
                                           for i in range(d)})
        T = eng.mv({phi[m][0]: c * phi[m][1] for m, c in seed.coeffs(t_seed).items()})
    else:
        T = eng.mv({0: 1}) - eng.mv({1 | 1 << (i + 1): Fraction(p[i], 2) for i in range(d)})
    moved = simplify.sandwich(T, eng.point([0] * d))
    ok = _rel(eng.point(p), moved) == "+"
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
    return _result("pass" if ok else "fail",
                   f"{what} (eq. 83, 137): {ok}; point = " + " ".join(terms).lstrip("+"))


def _relabel(alg, m: int) -> int:
    """Lengyel blade -> the same index set with the degenerate vector called e0 (bit 0)."""
    deg = alg.degenerate
    out = 0
    for i in indices(m):
        out |= 1 << (0 if i == deg else i + 1)
    return out


def _relabel_sign(alg, m: int) -> int:
    """Sign of writing the relabelled vectors (e(d+1) -> e0 first) in ascending order."""
    idx = [0 if i == alg.degenerate else i + 1 for i in indices(m)]
    s = 1
    for i in range(len(idx)):
        for j in range(i + 1, len(idx)):
            if idx[i] > idx[j]:
                s = -s
    return s


def check_common_factor(eng: _Eng, rng) -> dict:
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
            swap_ok &= _rel(rhs, S.join(B, full)) in ("+", "0")
            table[(a, b, c)] = _rel(rhs, lhs)
    diff = {k: v for k, v in table.items() if v not in ("+", "0")}
    text = "(A∧B) ∨ (B∧C) = (A∧B∧C) ∨ B (eq. 139)"
    if not swap_ok:
        return _result("fail", text + "; (A∧B∧C) ∨ B ≠ B ∨ (A∧B∧C)", table)
    if not diff:
        return _result("pass", text + " for every (a,b,c)", table)
    status = "fail" if eng.profile.name in SEED_RULES else "differs"
    return _result(status, text + "; sign at (a,b,c): "
                   + _table_text(diff, lambda k: f"({k[0]},{k[1]},{k[2]})"), table)


def check_pseudoscalar(eng: _Eng, rng) -> dict:
    alg = eng.alg
    ii = eng.mv({alg.pseudoscalar: alg.pseudoscalar_sign})
    ok = True
    for g in range(eng.n + 1):
        A = eng.random_blade(g, rng)
        ok &= _rel(A, S.join(ii, A)) == "+" and _rel(A, S.join(A, ii)) == "+"
    name = alg.by_mask[alg.pseudoscalar].name
    return _result("pass" if ok else "fail", f"{name} ∨ A = A = A ∨ {name}: {ok}")


def _ref(eng: _Eng):
    from pgagen.reference import evaluator as reference

    return reference.algebra(eng.d, 0, eng.profile.name)


def _to_ref(ra, eng: _Eng, x: S.MV) -> np.ndarray:
    out = np.zeros(ra.N)
    for m, c in eng.coeffs(x).items():
        out[ra._index[tuple(indices(m))]] = float(c)
    return out


def _from_ref(ra, eng: _Eng, arr: np.ndarray) -> dict[int, float]:
    return {sum(1 << i for i in b): float(arr[k]) for k, b in enumerate(ra.blades)
            if abs(arr[k]) > 1e-12}


def _read_point(eng: _Eng, x: dict[int, float]) -> tuple[float, list[float]]:
    """(weight, position) of a point element (coefficients by canonical mask)."""
    origin = _num(eng, eng.point([0] * eng.d))
    (mw, cw), = origin.items()
    w = x.get(mw, 0.0) / cw
    pos = []
    for i in range(eng.d):
        p = [0] * eng.d
        p[i] = 1
        (mi, ci), = {m: c for m, c in _num(eng, eng.point(p)).items() if m != mw}.items()
        pos.append(x.get(mi, 0.0) / ci / w if w else float("nan"))
    return w, pos


def check_reflection(eng: _Eng, rng) -> dict:
    """reflect(V, X) against the seed's V X̂ V⁻¹ (eq. 76-77; Table 2 in 3D) for a hyperplane
    and a point reflector V and X of every grade (exact, through the kind map to the seed),
    and the mirrored position of a point reflected in x1 = 0 (reference evaluator)."""
    from pgagen.simplify import sandwich as simplify

    d, n = eng.d, eng.n
    seed = _Eng("dorst-dekeninck-2022", d)
    phi = _kind_map(eng, seed)

    def to_seed(x: S.MV) -> S.MV:
        return seed.mv({phi[m][0]: c * phi[m][1] for m, c in eng.coeffs(x).items()})

    table = {}
    refl = {"hyperplane": eng.hyperplane([1] + [0] * (d - 1), Fraction(1, 2)),
            "point": eng.point([1] + [2] * (d - 1))}
    for vname, V in refl.items():
        for g in range(n + 1):
            X = eng.random_blade(g, rng)
            got = to_seed(simplify.sandwich(V, X))
            want = simplify.sandwich(to_seed(V), to_seed(X))
            gs = g if not eng.is_point_vector() else n - g
            table[(vname, gs)] = _rel(want, got)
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
        return _result("fail", geo, table)
    if not diff:
        return _result("pass", "V X̂ V⁻¹ (eq. 76-77, Table 2 in 3D); " + geo, table)
    status = "fail" if eng.profile.name in SEED_RULES else "differs"
    return _result(status, "vs V X̂ V⁻¹ (eq. 76-77), by reflector/seed grade of X: "
                   + _table_text(diff, lambda k: f"{k[0]}/{k[1]}") + "; " + geo, table)


def _point_float(eng: _Eng, p: list[float]) -> S.MV:
    return eng.point([Fraction(v).limit_denominator(1000) for v in p])


def check_rotation(eng: _Eng, rng) -> dict:
    d = eng.d
    if d < 2:
        return _result("pass", "no rotations in 1D")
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
    text = "exp(−φL/2) turns x1 towards " + ", ".join(
        f"{'+' if v == 'right-handed' else '−'}x2 ({v}) for L = {k}" for k, v in out.items())
    if all(hands):
        return _result("pass", text, out)
    status = "fail" if eng.profile.name in SEED_RULES else "differs"
    return _result(status, text, out)


def check_engine_reference(eng: _Eng, rng) -> dict:
    """Engine and reference agree on dual, undual, join and sandwich (random blades)."""
    ra = _ref(eng)
    n = eng.n
    bad = []
    for g in range(n + 1):
        A = eng.random_blade(g, rng)
        a = _to_ref(ra, eng, A)
        for name, mine, theirs in (("dual", S.hodge(A), ra.hodge(a)),
                                   ("undual", S.unhodge(A), ra.unhodge(a))):
            if _num_rel(_num(eng, mine), _from_ref(ra, eng, theirs)) not in ("+", "0"):
                bad.append(f"{name}/grade{g}")
        for h in range(n - g, n + 1):
            B = eng.random_blade(h, rng)
            mine = _num(eng, S.join(A, B))
            theirs = _from_ref(ra, eng, ra.join(a, _to_ref(ra, eng, B)))
            if _num_rel(mine, theirs) not in ("+", "0"):
                bad.append(f"join/{g},{h}")
    from pgagen.simplify import sandwich as simplify

    V = eng.random_blade(1 if not eng.is_point_vector() else n - 1, rng)
    for g in range(n + 1):
        X = eng.random_blade(g, rng)
        mine = _num(eng, simplify.sandwich(V, X))
        theirs = _from_ref(ra, eng, ra.sandwich(_to_ref(ra, eng, V), _to_ref(ra, eng, X)))
        if _num_rel(mine, theirs) not in ("+", "0"):
            bad.append(f"sandwich/grade{g}")
    if bad:
        return _result("fail", "engine ≠ reference: " + " ".join(bad))
    return _result("pass", "engine = reference for dual, undual, join, sandwich")


_FUNCS = {"double_dual": check_double_dual, "join_balanced": check_join_balanced,
          "join_swap": check_join_swap, "points_swap": check_points_swap,
          "point_formula": check_point_formula, "common_factor": check_common_factor,
          "pseudoscalar": check_pseudoscalar, "reflection": check_reflection,
          "rotation": check_rotation, "engine_reference": check_engine_reference}


def run_checks(profile: str, d: int, checks=CHECKS, seed: int = 0) -> dict[str, dict]:
    eng = _Eng(profile, d)
    out = {}
    for name in checks:
        rng = np.random.default_rng([seed, d, CHECKS.index(name)])
        try:
            out[name] = _FUNCS[name](eng, rng)
        except Exception as exc:  # noqa: BLE001 - a crashing check is a failing check
            out[name] = _result("fail", f"{type(exc).__name__}: {exc}")
    return out


def report(dims, profiles, checks=CHECKS, seed: int = 0) -> dict:
    """{"results": [{"profile", "dim", "checks": {name: {status, summary, table}}}],
    "failed": count}."""
    results, failed = [], 0
    for prof in profiles:
        get_profile(prof)
        for d in dims:
            res = run_checks(prof, d, checks, seed)
            failed += sum(1 for r in res.values() if r["status"] == "fail")
            results.append({"profile": prof, "dim": d, "checks": res})
    return {"results": results, "failed": failed}


def format_report(rep: dict) -> str:
    lines = []
    for r in rep["results"]:
        lines.append(f"{r['profile']}, d = {r['dim']}")
        for name, c in r["checks"].items():
            lines.append(f"  {name:17s} {c['status']:8s} {c['summary']}")
    total = sum(len(r["checks"]) for r in rep["results"])
    lines.append(f"{total - rep['failed']} of {total} checks without failure, "
                 f"{rep['failed']} failed")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------
# comparing two profiles
# ----------------------------------------------------------------------------------------

def _kind_map(e1: _Eng, e2: _Eng) -> dict[int, tuple[int, int]]:
    """Linear map of elements Φ: mask of e1 -> (mask of e2, sign), the same geometry.

    Between plane-based profiles the element is the same (only names differ).  Between a
    profile whose points are vectors (Lengyel) and a plane-based one, Φ = α ∘ relabel ∘ rc:
    the right complement (an isomorphism from the antiproduct ⟇ to the geometric product),
    the outermorphism e(d+1) -> e0, e_i -> e_i (metric preserving) and the grade involution
    α (an automorphism).  Φ maps 𝟙 to 1, reverses to reverses, points p + e(d+1) to
    (1 − e0 p) I_d and the plane n·x = δ to n − δ e0, so motors map to the same motions."""
    if e1.is_point_vector() == e2.is_point_vector():
        return {m: (m, 1) for m in range(1 << e1.n)}
    flip = e2.is_point_vector()
    pv = e2 if flip else e1                      # the points-as-vectors side
    fwd = {}                                     # pv mask -> (plane-based mask, sign)
    for m in range(1 << pv.n):
        s, c = pv.alg.hodge_blade(m)
        fwd[m] = (_relabel(pv.alg, c), s * _relabel_sign(pv.alg, c)
                  * (-1 if popcount(c) % 2 else 1))
    if not flip:
        return fwd
    return {pm: (m, s) for m, (pm, s) in fwd.items()}


def _unit_versors(e: _Eng) -> dict[str, S.MV]:
    """A unit hyperplane, point, motor (two hyperplanes) and flector (three), rational."""
    d = e.d
    n1 = [Fraction(3, 5), Fraction(4, 5)] + [0] * (d - 2) if d >= 2 else [1]
    n2 = ([0, Fraction(5, 13), Fraction(12, 13)] + [0] * (d - 3) if d >= 3
          else [Fraction(5, 13), Fraction(12, 13)] if d == 2 else [1])
    h1, h2 = e.hyperplane(n1, Fraction(1, 2)), e.hyperplane(n2, 2)
    h3 = e.hyperplane([1] + [0] * (d - 1), Fraction(1, 3))
    motor = e.geo_gp(h1, h2)
    return {"vector": h1, "point": e.point([1] + [2] * (d - 1)), "motor": motor,
            "flector": e.geo_gp(motor, h3)}


def _kind_signs(e1: _Eng, e2: _Eng, to2) -> dict[str, int]:
    """Extra sign per kind so that the coefficient map takes the point at p (weight 1) to the
    point at p, the hyperplane n·x = δ to itself, the line joined from P to Q to the line
    joined from P to Q, and the identity motor to the identity (only when the two profiles
    differ in what a vector is; then the algebra map Φ alone may flip some of them)."""
    if e1.is_point_vector() == e2.is_point_vector():
        return {}
    d = e1.d
    p, q = [1] + [2] * (d - 1), [3] + [-1] * (d - 1)
    sg = {}

    def sign_of(x1: S.MV, x2: S.MV) -> int:
        return -1 if _rel(to2(x1), x2) == "-" else 1

    sg["point"] = sg["direction"] = sign_of(e1.point(p), e2.point(p))
    hp = ([1] + [0] * (d - 1), Fraction(1, 2))
    sg["vector"] = sg["plane"] = sg["flector"] = sign_of(e1.hyperplane(*hp), e2.hyperplane(*hp))
    sg["line"] = sg["vector"]                   # in 2D the line is the hyperplane
    if d >= 3:
        sg["line"] = sign_of(e1.geo_join(e1.point(p), e1.point(q)),
                             e2.geo_join(e2.point(p), e2.point(q)))
    return sg


def compare(p1: str, p2: str, d: int, seed: int = 0) -> dict:
    """Sign tables of p2's operations relative to p1's (after mapping the operands with the
    kind map Φ), where they differ, and the coefficient map per kind."""
    from pgagen.simplify import sandwich as simplify
    from pgagen.core.kinds import kind_blades, kind_names

    e1, e2 = _Eng(p1, d), _Eng(p2, d)
    phi = _kind_map(e1, e2)
    rng = np.random.default_rng([seed, d])

    def to2(x: S.MV) -> S.MV:
        return e2.mv({phi[m][0]: c * phi[m][1] for m, c in e1.coeffs(x).items()})

    def grade2(g: int) -> int:
        return g if e1.is_point_vector() == e2.is_point_vector() else e1.n - g

    ops = {"meet": (lambda e, a, b: e.geo_meet(a, b)),
           "join": (lambda e, a, b: e.geo_join(a, b)),
           "gp": (lambda e, a, b: e.geo_gp(a, b))}
    tables: dict[str, dict] = {}
    n = e1.n
    for name, op in ops.items():
        t = {}
        for a in range(n + 1):
            for b in range(n + 1):
                A, B = e1.random_blade(a, rng), e1.random_blade(b, rng)
                s = _rel(to2(op(e1, A, B)), op(e2, to2(A), to2(B)))
                if s not in ("+", "0"):
                    t[f"{a},{b}"] = s
        tables[name] = t
    t = {}
    for a in range(n + 1):
        A = e1.random_blade(a, rng)
        s = _rel(to2(S.hodge(A)), S.hodge(to2(A)))
        if s not in ("+", "0"):
            t[str(a)] = s
    tables["dual"] = t
    t = {}
    v1 = _unit_versors(e1)
    for vk, V in v1.items():
        for g in range(n + 1):
            X = e1.random_blade(g, rng)
            s = _rel(to2(simplify.sandwich(V, X)), simplify.sandwich(to2(V), to2(X)))
            if s not in ("+", "0"):
                t[f"{vk},{g}"] = s
    tables["sandwich"] = t
    ksign = _kind_signs(e1, e2, to2)
    kmap = {}
    for k in ("point", "direction", "line", "vector", "plane", "motor", "rotor",
              "translator", "flector", "pseudoscalar"):
        if k not in kind_names(d):
            continue
        rows = []
        for b in kind_blades(e1.alg, k):
            m2, s = phi[b.mask]
            b2 = e2.alg.by_mask[m2]
            sign = s * b.sign * b2.sign * ksign.get(k, 1)
            rows.append([b.name, ("" if sign > 0 else "-") + b2.name])
        kmap[k] = rows
    return {"from": p1, "to": p2, "dim": d,
            "grades": "grades of " + p1 + (f" (in {p2}: n − grade)"
                                           if grade2(1) != 1 else ""),
            "tables": tables, "kinds": kmap}


def format_compare(c: dict) -> str:
    lines = [f"{c['to']} relative to {c['from']}, d = {c['dim']} "
             f"(operands mapped by the kind map below; {c['grades']})"]
    for op, t in c["tables"].items():
        if t:
            lines.append(f"  {op}: " + "  ".join(f"({k}) {v}" for k, v in t.items()))
        else:
            lines.append(f"  {op}: same signs")
    lines.append("  coefficient map (" + c["to"] + " blade = ± " + c["from"] + " blade):")
    for k, rows in c["kinds"].items():
        lines.append(f"    {k:12s} " + ", ".join(f"{a} -> {b}" for a, b in rows))
    return "\n".join(lines)


def parse_dims(text: str) -> list[int]:
    """'1-8', '3', '2,3,5' -> sorted list of dimensions (1..8)."""
    out = set()
    for part in text.split(","):
        part = part.strip()
        if "-" in part:
            lo, hi = part.split("-", 1)
            out |= set(range(int(lo), int(hi) + 1))
        elif part:
            out.add(int(part))
    if not out or min(out) < 1 or max(out) > 8:
        raise ValueError(f"bad --dims '{text}': use e.g. 1-8 or 2,3 (dimensions 1..8)")
    return sorted(out)


__all__ = ["CHECKS", "run_checks", "report", "format_report", "compare", "format_compare",
           "parse_dims", "PROFILES"]
