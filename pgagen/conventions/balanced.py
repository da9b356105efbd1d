"""Conventions stage: the balanced algebra R(d+1, 1), PGA plus the reciprocal of the
degenerate vector, in which the guided tour defines the join (eq. 30-35).
"""

from __future__ import annotations

import math

from pgagen.core.algebra import indices, popcount


class Balanced:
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
        """Geometric product of two orthonormal basis blades: (sign, mask)."""
        # its own sign count: pairs (i in a, j in b) with i > j are swapped past each other
        swaps = sum(1 for i in indices(a) for j in indices(b) if i > j)
        s = -1.0 if swaps % 2 else 1.0
        for i in indices(a & b):
            s *= self.metric[i]
        return s, a ^ b

    def product(self, x: dict, y: dict, keep) -> dict:
        """The product of two elements keeping the blade pairs where ``keep(a, b, m)``."""
        out: dict[int, float] = {}
        for a, ca in x.items():
            for b, cb in y.items():
                s, m = self.gp_blade(a, b)
                if s and keep(a, b, m):
                    out[m] = out.get(m, 0.0) + s * ca * cb
        return {m: c for m, c in out.items() if abs(c) > 1e-12}

    def wedge(self, x, y):
        """Outer product."""
        return self.product(x, y, lambda a, b, m: not a & b)

    def lc(self, x, y):
        """Left contraction."""
        return self.product(x, y, lambda a, b, m: popcount(m) == popcount(b) - popcount(a))

    def vec(self, i: int, reciprocal: bool = False) -> dict:
        """Basis vector i (the degenerate one, or with ``reciprocal`` its reciprocal)."""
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
