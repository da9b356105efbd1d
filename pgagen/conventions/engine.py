"""Conventions stage: exact elements through the symbolic engine (integer and rational
coefficients) in one profile and dimension, and the sign comparisons the checks report.
"""

from __future__ import annotations

from fractions import Fraction

from pgagen.core import poly as P
from pgagen.core.algebra import indices, popcount
from pgagen.core.profiles import get_profile
from pgagen.symbolic import multivector as S


class Engine:
    """Exact elements of one profile and dimension through the symbolic engine."""

    def __init__(self, profile: str, d: int):
        self.profile = get_profile(profile)
        self.alg = self.profile.algebra(d)
        self.ctx = S.Context(self.alg)
        self.d, self.n = d, d + 1

    def mv(self, coeffs: dict[int, int | Fraction]) -> S.MV:
        """The element with these constant coefficients on canonical masks."""
        return S.MV(self.ctx, {m: P.const(P.normalize_coef(Fraction(c)))
                               for m, c in coeffs.items() if c})

    def blade(self, mask: int) -> S.MV:
        """The canonical basis blade of ``mask``."""
        return self.mv({mask: 1})

    def coeffs(self, x: S.MV) -> dict[int, Fraction]:
        """The constant coefficients of x by canonical mask."""
        return {m: Fraction(P.const_value(p)) for m, p in x.terms.items()}

    def vector(self, rng) -> S.MV:
        """A random vector with nonzero integer coefficients."""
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
        """Whether the profile's points are vectors (Lengyel)."""
        return self.profile.kinds == "points"

    def geo_join(self, a: S.MV, b: S.MV) -> S.MV:
        """The join of geometry: the regressive product (plane-based) or the wedge (Lengyel)."""
        return S.wedge(a, b) if self.is_point_vector() else S.join(a, b)

    def geo_meet(self, a: S.MV, b: S.MV) -> S.MV:
        """The meet of geometry: the wedge (plane-based) or the antiwedge (Lengyel)."""
        return S.join(a, b) if self.is_point_vector() else S.wedge(a, b)

    def geo_gp(self, a: S.MV, b: S.MV) -> S.MV:
        """The motion product: the geometric product (antiproduct in Lengyel's profile)."""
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


def rel(x: S.MV, y: S.MV) -> str:
    """Sign of y relative to x: '+', '-', '0' (both zero), '≠' (otherwise)."""
    if not x.terms and not y.terms:
        return "0"
    if x.terms == y.terms:
        return "+"
    if x.terms == (-y).terms:
        return "-"
    return "≠"


def combine(signs: list[str]) -> str:
    """One sign for several samples: the common one, ignoring zeros, else "mixed"."""
    s = set(signs)
    if len(s) == 1:
        return s.pop()
    s.discard("0")
    return s.pop() if len(s) == 1 else "mixed"


def table_text(table: dict, label=lambda k: str(k)) -> str:
    """A sign table as ``key:sign`` words."""
    return " ".join(f"{label(k)}:{v}" for k, v in table.items())


def result(status: str, summary: str, table: dict | None = None) -> dict:
    """A check result {status, summary, table} (table keys joined by commas)."""
    out = {"status": status, "summary": summary}
    if table is not None:
        out["table"] = {(",".join(map(str, k)) if isinstance(k, tuple) else str(k)): v
                        for k, v in table.items()}
    return out


def num(eng: Engine, x: S.MV) -> dict[int, float]:
    """The coefficients of x as floats."""
    return {m: float(c) for m, c in eng.coeffs(x).items()}


def num_rel(x: dict, y: dict) -> str:
    """Sign of y relative to x for float coefficients: '+', '-', '0' or '≠'."""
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


def relabel(alg, m: int) -> int:
    """Lengyel blade -> the same index set with the degenerate vector called e0 (bit 0)."""
    deg = alg.degenerate
    out = 0
    for i in indices(m):
        out |= 1 << (0 if i == deg else i + 1)
    return out


def relabel_sign(alg, m: int) -> int:
    """Sign of writing the relabelled vectors (e(d+1) -> e0 first) in ascending order."""
    idx = [0 if i == alg.degenerate else i + 1 for i in indices(m)]
    s = 1
    for i in range(len(idx)):
        for j in range(i + 1, len(idx)):
            if idx[i] > idx[j]:
                s = -s
    return s


def kind_map(e1: Engine, e2: Engine) -> dict[int, tuple[int, int]]:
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
        fwd[m] = (relabel(pv.alg, c), s * relabel_sign(pv.alg, c)
                  * (-1 if popcount(c) % 2 else 1))
    if not flip:
        return fwd
    return {pm: (m, s) for m, (pm, s) in fwd.items()}
