"""Independent numeric reference evaluator for PGA R(d,0,1) (numpy only).

This module is what the verifier and the tests trust, so it shares **no** product code with
the symbolic engine (it never imports ``pgagen.core.algebra``, ``pgagen.symbolic.multivector`` or
``pgagen.core.kinds``); it only uses the expression tree of :mod:`pgagen.frontend.expr`.

Conventions (DESIGN.md §2, seed = Dorst & De Keninck, "A Guided Tour to PGA"):

* Basis vectors e0..ed; the vector with index ``degenerate`` squares to 0, the others to +1
  (seed Table 1, eq. 4-5).
* A multivector is a float64 array of shape ``(2**(d+1), *batch)``; the leading axis runs over
  this module's own blade enumeration (grade by grade, ascending index tuples within a grade,
  see :attr:`RefAlgebra.blades`).  Batch dimensions broadcast numpy-style.
* Blade *names* are self-describing: ``"1"`` is the scalar and ``"e"`` + digits is the ordered
  product of those basis vectors, so ``"e021" = e0 e2 e1 = -e012`` and ``"e31" = -e13``.
* Basis-blade products are found by concatenating the two index lists and bubble-sorting them
  (odd-even transposition, vectorised over all pairs), counting the swaps of distinct vectors
  and contracting equal neighbours with the metric.  No bitmask/popcount sign trick is used.
"""

from __future__ import annotations

import functools
import math
from typing import Mapping, Sequence, Union

import numpy as np

from pgagen.frontend import expr as _expr

ArrayLike = Union[float, int, np.ndarray]
NamedValues = Mapping[str, ArrayLike]

_SENTINEL = 127  # larger than any basis index; marks an empty slot in a padded index list


# --------------------------------------------------------------------------------------------
# Basis enumeration and blade products by sorting
# --------------------------------------------------------------------------------------------

def _enumerate_blades(n: int) -> list[tuple[int, ...]]:
    """All subsets of {0..n-1}, grade by grade, lexicographic within a grade."""
    out: list[tuple[int, ...]] = []

    def combos(k: int, start: int, prefix: tuple[int, ...]) -> None:
        if len(prefix) == k:
            out.append(prefix)
            return
        for i in range(start, n):
            combos(k, i + 1, prefix + (i,))

    for k in range(n + 1):
        combos(k, 0, ())
    return out


def _sort_products(lists: np.ndarray, metric: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Multiply rows of basis vectors: ``lists`` is (P, L) int, padded with _SENTINEL.

    Each row is the concatenation e_{r0} e_{r1} ... of basis vectors.  The row is put in
    ascending order by adjacent transpositions (odd-even transposition sort = parallel bubble
    sort); each swap of two *distinct* real vectors flips the sign (e_i e_j = -e_j e_i).  Equal
    neighbours are then contracted with e_i e_i = metric[i].  Returns (sign, remaining rows),
    where removed / empty slots hold _SENTINEL and the remaining indices are ascending.
    """
    a = lists.astype(np.int16).copy()
    P, L = a.shape
    parity = np.zeros(P, dtype=np.int64)
    for sweep in range(L):
        start = sweep % 2
        left = a[:, start:L - 1:2]
        right = a[:, start + 1:L:2]
        swap = left > right
        both_real = swap & (left != _SENTINEL) & (right != _SENTINEL)
        parity += both_real.sum(axis=1)
        new_left = np.where(swap, right, left)
        new_right = np.where(swap, left, right)
        a[:, start:L - 1:2] = new_left
        a[:, start + 1:L:2] = new_right
    sign = np.where(parity % 2 == 0, 1.0, -1.0)
    # contraction of equal neighbours: each index occurs at most twice (once per operand)
    for j in range(L - 1):
        eq = (a[:, j] == a[:, j + 1]) & (a[:, j] != _SENTINEL)
        if eq.any():
            idx = a[eq, j].astype(np.int64)
            sign[eq] *= metric[idx]
            a[eq, j] = _SENTINEL
            a[eq, j + 1] = _SENTINEL
    return sign, a


class _Table:
    """A sparse bilinear product table: out[K] += S * a[I] * b[J], sorted by K."""

    __slots__ = ("I", "J", "K", "S", "starts", "ukeys")

    def __init__(self, I: np.ndarray, J: np.ndarray, K: np.ndarray, S: np.ndarray):
        order = np.lexsort((J, I, K))
        self.I, self.J, self.K, self.S = I[order], J[order], K[order], S[order]
        if len(self.K):
            ukeys, starts = np.unique(self.K, return_index=True)
        else:
            ukeys, starts = np.zeros(0, np.int64), np.zeros(0, np.int64)
        self.ukeys, self.starts = ukeys, starts


@functools.lru_cache(maxsize=None)
def _tables(d: int, degenerate: int) -> dict:
    """Cayley tables (gp, wedge, lc, rc) of R(d,0,1), computed once per (d, degenerate)."""
    n = d + 1
    blades = _enumerate_blades(n)
    N = len(blades)
    metric = np.ones(n)
    metric[degenerate] = 0.0
    grades = np.array([len(b) for b in blades], dtype=np.int64)
    padded = np.full((N, n), _SENTINEL, dtype=np.int16)
    for i, b in enumerate(blades):
        padded[i, :len(b)] = b
    lookup = _index_lookup(blades, n)
    ii, jj = np.meshgrid(np.arange(N), np.arange(N), indexing="ij")
    ii, jj = ii.ravel(), jj.ravel()
    rows = np.concatenate([padded[ii], padded[jj]], axis=1)
    sign, rest = _sort_products(rows, metric)
    kk = lookup[_row_keys(rest)]
    gi, gj, gk = grades[ii], grades[jj], grades[kk]
    nz = sign != 0
    tabs = {
        "gp": _Table(ii[nz], jj[nz], kk[nz], sign[nz]),
    }
    for name, sel in (("wedge", gk == gi + gj), ("lc", gk == gj - gi), ("rc", gk == gi - gj)):
        m = nz & sel
        tabs[name] = _Table(ii[m], jj[m], kk[m], sign[m])
    return {"blades": blades, "grades": grades, "lookup": lookup, "tables": tabs,
            "metric": metric}


def _row_keys(rows: np.ndarray) -> np.ndarray:
    """Identify each sorted index row (sentinel padded) by the set it holds (a lookup key)."""
    real = rows != _SENTINEL
    weights = np.where(real, np.left_shift(1, np.where(real, rows, 0).astype(np.int64)), 0)
    return weights.sum(axis=1)


def _index_lookup(blades: list[tuple[int, ...]], n: int) -> np.ndarray:
    lookup = np.full(2 ** n, -1, dtype=np.int64)
    for i, b in enumerate(blades):
        lookup[sum(1 << k for k in b)] = i
    return lookup


def _permutation_sign(indices: Sequence[int]) -> int:
    """Sign of bubble-sorting a list of distinct indices (number of swaps)."""
    a = list(indices)
    swaps = 0
    for i in range(len(a)):
        for j in range(len(a) - 1 - i):
            if a[j] > a[j + 1]:
                a[j], a[j + 1] = a[j + 1], a[j]
                swaps += 1
    return -1 if swaps % 2 else 1


# --------------------------------------------------------------------------------------------
# The algebra
# --------------------------------------------------------------------------------------------

class RefAlgebra:
    """Numeric R(d,0,1) with basis vectors e0..ed; e_{degenerate}² = 0, the others square to +1.

    Multivectors are arrays of shape ``(2**(d+1), *batch)`` on :attr:`blades` (this module's
    own enumeration); every operation broadcasts over the batch dimensions.
    """

    def __init__(self, d: int, degenerate: int = 0):
        if not 1 <= d <= 9:
            raise ValueError(f"dimension d must be in 1..9, got {d}")
        if not 0 <= degenerate <= d:
            raise ValueError(f"degenerate index must be in 0..{d}, got {degenerate}")
        self.d = d
        self.degenerate = degenerate
        self.n = d + 1
        self.blades: list[tuple[int, ...]] = _enumerate_blades(self.n)
        self.N = len(self.blades)
        self.grades = np.array([len(b) for b in self.blades], dtype=np.int64)
        self._index = {b: i for i, b in enumerate(self.blades)}
        self._hodge_idx, self._hodge_sign = self._build_hodge()

    # ---- tables (lazy: hodge-only use in d = 8 does not pay for the Cayley tables) --------
    @property
    def _tabs(self) -> dict[str, _Table]:
        return _tables(self.d, self.degenerate)["tables"]

    def metric(self, i: int) -> float:
        """e_i · e_i (0 for the degenerate vector, else 1)."""
        return 0.0 if i == self.degenerate else 1.0

    def _build_hodge(self) -> tuple[np.ndarray, np.ndarray]:
        """⋆S = σ C for the complement C of each basis blade S, with S ∧ ⋆S = I (Table 4)."""
        full = tuple(range(self.n))
        comp = [tuple(k for k in full if k not in b) for b in self.blades]
        rows = np.full((self.N, self.n), _SENTINEL, dtype=np.int16)
        for i, b in enumerate(self.blades):
            rows[i, :self.n] = b + comp[i]
        sign, _ = _sort_products(rows, np.ones(self.n))  # disjoint: no contraction happens
        idx = np.array([self._index[c] for c in comp], dtype=np.int64)
        # S ∧ C = sign·I, so S ∧ (sign·C) = I
        return idx, sign

    # ---- names --------------------------------------------------------------------------
    def blade_name(self, i: int) -> str:
        """Canonical (ascending) name of internal blade i: "1", "e0", "e013", ..."""
        b = self.blades[i]
        return "1" if not b else "e" + "".join(str(k) for k in b)

    @property
    def names(self) -> list[str]:
        """Canonical names of the internal basis, in internal order."""
        return [self.blade_name(i) for i in range(self.N)]

    def parse_blade(self, name: str) -> tuple[int, float]:
        """Blade name -> (internal index, sign): ``"e021"`` -> (index of e012, -1)."""
        if name == "1":
            return 0, 1.0
        if len(name) < 2 or name[0] != "e" or not name[1:].isdigit():
            raise ValueError(f"bad blade name {name!r}")
        idx = [int(c) for c in name[1:]]
        if len(set(idx)) != len(idx):
            raise ValueError(f"blade name {name!r} repeats a basis vector")
        if max(idx) > self.d:
            raise ValueError(f"blade name {name!r} uses a basis vector beyond e{self.d}")
        return self._index[tuple(sorted(idx))], float(_permutation_sign(idx))

    def from_named(self, coeffs: NamedValues) -> np.ndarray:
        """``{"e021": x, "e1": y}`` -> multivector array (signs from the name's order)."""
        items = [(self.parse_blade(k), np.asarray(v, dtype=np.float64))
                 for k, v in coeffs.items()]
        batch = np.broadcast_shapes(*[v.shape for _, v in items]) if items else ()
        out = np.zeros((self.N, *batch))
        for (i, s), v in items:
            out[i] += s * v
        return out

    def to_named(self, mv: np.ndarray, names: Sequence[str]) -> np.ndarray:
        """Coefficients of ``mv`` on the named blades: array (len(names), *batch)."""
        mv = np.asarray(mv, dtype=np.float64)
        rows = []
        for name in names:
            i, s = self.parse_blade(name)
            rows.append(s * mv[i])
        return np.stack(rows) if rows else np.zeros((0, *mv.shape[1:]))

    def outside(self, mv: np.ndarray, names: Sequence[str]) -> float:
        """Largest |coefficient| of ``mv`` on blades not covered by ``names`` (0.0 if none)."""
        covered = {self.parse_blade(n)[0] for n in names}
        rest = [i for i in range(self.N) if i not in covered]
        if not rest:
            return 0.0
        vals = np.abs(np.asarray(mv)[rest])
        return float(vals.max()) if vals.size else 0.0

    # ---- construction helpers -----------------------------------------------------------
    def scalar(self, value: ArrayLike) -> np.ndarray:
        v = np.asarray(value, dtype=np.float64)
        out = np.zeros((self.N, *v.shape))
        out[0] = v
        return out

    def blade(self, name: str, value: ArrayLike = 1.0) -> np.ndarray:
        return self.from_named({name: value})

    def vector(self, coeffs: Sequence[ArrayLike]) -> np.ndarray:
        """Grade-1 element sum_i coeffs[i] e_i, i = 0..d."""
        return self.from_named({f"e{i}": c for i, c in enumerate(coeffs)})

    def pseudoscalar(self) -> np.ndarray:
        """I = e0 e1 ... ed."""
        return self.blade("e" + "".join(str(i) for i in range(self.n)))

    def random(self, rng: np.random.Generator, batch: tuple[int, ...] = (),
               grades: Sequence[int] | None = None) -> np.ndarray:
        """Random multivector (standard normal coefficients) restricted to ``grades``."""
        x = rng.standard_normal((self.N, *batch))
        if grades is not None:
            mask = np.isin(self.grades, list(grades))
            x[~mask] = 0.0
        return x

    def scalar_part(self, mv: np.ndarray) -> np.ndarray:
        return np.asarray(mv)[0]

    # ---- batch alignment ----------------------------------------------------------------
    def _as_mv(self, x: ArrayLike) -> np.ndarray:
        a = np.asarray(x, dtype=np.float64)
        if a.ndim == 0:
            return self.scalar(a)
        if a.shape[0] != self.N:
            raise ValueError(f"expected a multivector with leading axis {self.N}, "
                             f"got shape {a.shape}")
        return a

    def _align(self, *xs: ArrayLike) -> list[np.ndarray]:
        """Pad batch dims (which follow the blade axis) so that they broadcast numpy-style."""
        arrs = [self._as_mv(x) for x in xs]
        m = max(a.ndim for a in arrs)
        return [a.reshape((self.N,) + (1,) * (m - a.ndim) + a.shape[1:]) for a in arrs]

    def _bilinear(self, tab: _Table, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        a, b = self._align(a, b)
        batch = np.broadcast_shapes(a.shape[1:], b.shape[1:])
        a = np.broadcast_to(a, (self.N, *batch)).reshape(self.N, -1)
        b = np.broadcast_to(b, (self.N, *batch)).reshape(self.N, -1)
        M = a.shape[1]
        out = np.zeros((self.N, M))
        if len(tab.K) and M:
            chunk = max(1, int(2e7 // len(tab.K)))
            for c0 in range(0, M, chunk):
                sl = slice(c0, c0 + chunk)
                terms = tab.S[:, None] * a[tab.I, sl] * b[tab.J, sl]
                out[tab.ukeys, sl] = np.add.reduceat(terms, tab.starts, axis=0)
        return out.reshape(self.N, *batch)

    # ---- products -----------------------------------------------------------------------
    def gp(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Geometric product ab."""
        return self._bilinear(self._tabs["gp"], a, b)

    def wedge(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Outer product (meet) a ∧ b: grade(a)+grade(b) part of each blade pair."""
        return self._bilinear(self._tabs["wedge"], a, b)

    def lc(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Left contraction a·b = a⌋b (seed §5.4): grade(b)-grade(a) part, 0 if negative."""
        return self._bilinear(self._tabs["lc"], a, b)

    def rc(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Right contraction a⌊b: grade(a)-grade(b) part, 0 if negative."""
        return self._bilinear(self._tabs["rc"], a, b)

    def sp(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Scalar product a*b = ⟨ab⟩₀ (eq. 42), as a scalar multivector."""
        return self.grade(self.gp(a, b), 0)

    def cp(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Commutator product a×b = (ab − ba)/2 (eq. 64)."""
        return 0.5 * (self.gp(a, b) - self.gp(b, a))

    def add(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        a, b = self._align(a, b)
        return a + b

    def sub(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        a, b = self._align(a, b)
        return a - b

    def neg(self, a: ArrayLike) -> np.ndarray:
        return -self._as_mv(a)

    def scale(self, a: ArrayLike, s: ArrayLike) -> np.ndarray:
        """a times a (batch of) real number(s) s."""
        a = self._as_mv(a)
        return self.gp(a, self.scalar(s))

    # ---- unary sign maps ----------------------------------------------------------------
    def _signed(self, a: ArrayLike, signs: np.ndarray) -> np.ndarray:
        a = self._as_mv(a)
        return signs.reshape((self.N,) + (1,) * (a.ndim - 1)) * a

    def reverse(self, a: ArrayLike) -> np.ndarray:
        """Reverse Ã: sign (-1)^(g(g-1)/2) on grade g."""
        g = self.grades
        return self._signed(a, np.where((g * (g - 1) // 2) % 2 == 0, 1.0, -1.0))

    def involute(self, a: ArrayLike) -> np.ndarray:
        """Grade involution Â: sign (-1)^g on grade g."""
        return self._signed(a, np.where(self.grades % 2 == 0, 1.0, -1.0))

    def conjugate(self, a: ArrayLike) -> np.ndarray:
        """Clifford conjugate: reverse of the grade involution, sign (-1)^(g(g+1)/2)."""
        g = self.grades
        return self._signed(a, np.where((g * (g + 1) // 2) % 2 == 0, 1.0, -1.0))

    def grade(self, a: ArrayLike, k: int) -> np.ndarray:
        """Grade-k part ⟨a⟩_k."""
        return self._signed(a, (self.grades == int(k)).astype(np.float64))

    # ---- duality and join -----------------------------------------------------------------
    def hodge(self, a: ArrayLike) -> np.ndarray:
        """Hodge dual ⋆ (eq. 125, Table 4): ⋆S = ±C with S ∧ ⋆S = I = e0 e1…ed, linear."""
        a = self._as_mv(a)
        out = np.zeros_like(a)
        shape = (self.N,) + (1,) * (a.ndim - 1)
        out[self._hodge_idx] = self._hodge_sign.reshape(shape) * a
        return out

    def unhodge(self, a: ArrayLike) -> np.ndarray:
        """Inverse Hodge dual ⋆⁻¹S = (-1)^(grade(S)·d) ⋆S (eq. 131-132)."""
        signs = np.where((self.grades * self.d) % 2 == 0, 1.0, -1.0)
        return self.hodge(self._signed(a, signs))

    def join(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Join (regressive product) A ∨ B = ⋆⁻¹(⋆A ∧ ⋆B) (eq. 133)."""
        return self.unhodge(self.wedge(self.hodge(a), self.hodge(b)))

    # ---- norms ------------------------------------------------------------------------------
    def norm(self, a: ArrayLike) -> np.ndarray:
        """‖A‖ = sqrt(⟨A Ã⟩₀) (eq. 42), as a scalar multivector.

        ⟨A Ã⟩₀ is a sum of squares here (no negative squares in R(d,0,1)); the abs only
        removes rounding noise."""
        s = self.gp(a, self.reverse(a))[0]
        return self.scalar(np.sqrt(np.abs(s)))

    def vnorm(self, a: ArrayLike) -> np.ndarray:
        """Vanishing (infinity) norm ‖A‖∞ = ‖⋆A‖ (eq. 44)."""
        return self.norm(self.hodge(a))

    def normalize(self, a: ArrayLike) -> np.ndarray:
        """The element A (AÃ)^(-1/2) with unit norm, AÃ = 1 (eq. 42).

        When AÃ = α is a scalar this is A/‖A‖; when AÃ = α + βI (I² = 0, e.g. a 3D motor
        off the Study condition) it is A (1 - βI/(2α))/sqrt(α), which satisfies AÃ = 1
        exactly; otherwise A/‖A‖.  ValueError when ‖A‖ = 0."""
        a = self._as_mv(a)
        n2 = self.gp(a, self.reverse(a))
        alpha = n2[0]
        if np.any(alpha <= 0):
            raise ValueError("cannot normalize an element of zero norm")
        top = self.N - 1                      # the pseudoscalar e0...ed is the last blade
        rest = n2.copy()
        rest[0] = 0
        beta = n2[top]
        rest[top] = 0
        scale = np.maximum(1.0, np.abs(alpha))
        if np.max(np.abs(rest) / scale) > 1e-9:   # general element: A/‖A‖ (eq. 42)
            return a / np.sqrt(np.abs(alpha))
        corr = np.zeros_like(n2)
        corr[0] = 1 / np.sqrt(alpha)
        corr[top] = -beta / (2 * alpha * np.sqrt(alpha))
        return self.gp(a, corr)

    # ---- left-multiplication matrix, inverse, division -------------------------------------
    def left_matrix(self, a: ArrayLike) -> np.ndarray:
        """L_A with L_A x = A x: array (*batch, N, N).  A ↦ L_A is an algebra homomorphism."""
        a = self._as_mv(a)
        batch = a.shape[1:]
        flat = a.reshape(self.N, -1)
        tab = self._tabs["gp"]
        L = np.zeros((flat.shape[1], self.N, self.N))
        # in a geometric product each (j, k) pair comes from exactly one i
        L[:, tab.K, tab.J] = (tab.S[:, None] * flat[tab.I]).T
        return L.reshape(*batch, self.N, self.N)

    def _from_matrix(self, L: np.ndarray) -> np.ndarray:
        """Read off X from L_X: its column on the scalar blade is L_X 1 = X."""
        col = L[..., :, 0]
        return np.moveaxis(col, -1, 0)

    def inverse(self, a: ArrayLike, cond_limit: float = 1e12) -> np.ndarray:
        """Exact inverse: solves L_A x = 1 (so A A⁻¹ = 1); ValueError when A is singular."""
        L = self.left_matrix(a)
        Linv = _checked_inv(L, cond_limit, "element is not invertible")
        return self._from_matrix(Linv)

    def div(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Right division a b⁻¹."""
        return self.gp(a, self.inverse(b))

    # ---- exp, log, sqrt, pow -------------------------------------------------------------------
    def exp(self, a: ArrayLike) -> np.ndarray:
        """exp(A) by scaling and squaring with a Taylor series on the multivector.

        The coefficient 1-norm is submultiplicative under gp here (|signs| <= 1), so scaling
        A by 2^-j with ‖A‖₁ 2^-j <= 1/2 makes 30 Taylor terms exact to rounding."""
        a = self._as_mv(a)
        n1 = float(np.max(np.abs(a).sum(axis=0))) if a.size else 0.0
        j = max(0, int(math.ceil(math.log2(n1 / 0.5)))) if n1 > 0.5 else 0
        x = a / (2.0 ** j)
        term = self.scalar(np.ones(a.shape[1:]))
        total = term.copy()
        for k in range(1, 40):
            term = self.gp(term, x) / k
            total = total + term
            if np.max(np.abs(term)) < 1e-18 * max(1.0, np.max(np.abs(total))):
                break
        for _ in range(j):
            total = self.gp(total, total)
        return total

    def sqrt(self, a: ArrayLike) -> np.ndarray:
        """Principal square root through L_A (Denman–Beavers product iteration).

        Compare eq. (90)-(92) for motors; ValueError when no principal root exists."""
        return self._from_matrix(_sqrtm(self.left_matrix(a)))

    def log(self, a: ArrayLike) -> np.ndarray:
        """Principal logarithm through L_A: inverse scaling and squaring (repeated
        Denman–Beavers square roots, then the series log X = 2 atanh((X-1)(X+1)⁻¹)).

        For an even element this is the seed's motor logarithm (eq. 109-113), which depends
        only on the motion: A is first normalized (A Ã = 1) and replaced by -A when ⟨A⟩₀ < 0,
        so exp(log A) = ±A/‖A‖.  ValueError when no principal log exists."""
        a = self._as_mv(a)
        even = np.all(np.abs(a[(self.grades % 2 == 1)]) == 0) if a.size else True
        if even:
            a = self.normalize(a)
            if self.log_branch == "positive":
                a = a * np.where(a[0] < 0, -1.0, 1.0)
        return self._from_matrix(_logm(self.left_matrix(a)))

    #: log of an even element: "positive" = of ±A with ⟨A⟩₀ ≥ 0 (the seed's motion log);
    #: "principal" = the principal log, exp(log A) = A (Klein's motor.hpp promise)
    log_branch = "positive"

    def pow(self, a: ArrayLike, t: ArrayLike) -> np.ndarray:
        """M^t = exp(t log M); ``t`` a real number (or scalar multivector)."""
        t = self._as_mv(t)
        return self.exp(self.gp(t, self.log(a)))

    # ---- versors --------------------------------------------------------------------------------
    def parity(self, v: ArrayLike, tol: float = 1e-10) -> np.ndarray:
        """Per sample: +1 when v is even, -1 when odd (numerically); ValueError when mixed."""
        v = self._as_mv(v)
        shape = (self.N,) + (1,) * (v.ndim - 1)
        even = (self.grades % 2 == 0).reshape(shape)
        mag = np.abs(v)
        scale = mag.max(axis=0)
        ev = np.where(even, mag, 0.0).max(axis=0)
        od = np.where(~even, mag, 0.0).max(axis=0)
        if np.any(scale == 0):
            raise ValueError("a zero versor has no sandwich")
        is_even = od <= tol * scale
        is_odd = ev <= tol * scale
        if np.any(~is_even & ~is_odd):
            raise ValueError("versor has mixed parity (both even and odd grades)")
        return np.where(is_even, 1.0, -1.0)

    def sandwich(self, v: ArrayLike, x: ArrayLike) -> np.ndarray:
        """V X V⁻¹ for even V, V X̂ V⁻¹ for odd V (eq. 76-77)."""
        v, x = self._align(v, x)
        par = self.parity(v)
        xs = np.where(par < 0, self.involute(x), x)
        return self.gp(self.gp(v, xs), self.inverse(v))

    def _grade_above(self, x: np.ndarray, a: np.ndarray) -> bool:
        """True when every grade present in x exceeds every grade present in a."""
        def present(v):
            v = np.asarray(v, dtype=float)
            nz = np.any(v.reshape(self.N, -1) != 0, axis=1)
            return self.grades[nz]
        gx, ga = present(x), present(a)
        return bool(gx.size and ga.size and gx.min() > ga.max())

    def proj(self, x: ArrayLike, a: ArrayLike) -> np.ndarray:
        """Projection (X·A)/A with · the left contraction (eq. 59, 61); where grade X >
        grade A that contraction vanishes and Table 2 uses A⁻¹(A·X) (section 5.4)."""
        x, a = self._align(x, a)
        if self._grade_above(x, a):
            return self.gp(self.inverse(a), self.lc(a, x))
        return self.div(self.lc(x, a), a)

    def rej(self, x: ArrayLike, a: ArrayLike) -> np.ndarray:
        """Rejection (X∧A)/A; A⁻¹(A∧X) where grade X > grade A (Table 2)."""
        x, a = self._align(x, a)
        if self._grade_above(x, a):
            return self.gp(self.inverse(a), self.wedge(a, x))
        return self.div(self.wedge(x, a), a)

    def reflect(self, p: ArrayLike, x: ArrayLike) -> np.ndarray:
        """Reflection of X in p: the sandwich p X̂ p⁻¹ (eq. 76-77, Table 2 signs)."""
        return self.sandwich(p, x)

    def split(self, b: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Split a bivector into (Euclidean line, vanishing line), seed eq. (66)-(71):

        B = B(1 − ½ B∧B̃ / B·B̃) + ½ B (B∧B̃ / B·B̃); when B·B̃ = 0, B is already a vanishing
        line and (0, B) is returned.  (Complete for d <= 3, where eq. 71 holds.)"""
        b = self._as_mv(b)
        br = self.reverse(b)
        w = self.wedge(b, br)           # grade 4, eq. (72)
        s = self.lc(b, br)[0]           # scalar, eq. (73)
        zero = np.abs(s) <= 1e-14 * np.maximum(1.0, np.abs(b).max(axis=0) ** 2)
        safe = np.where(zero, 1.0, s)
        ratio = w / safe
        van = 0.5 * self.gp(b, ratio)
        van = np.where(zero, b, van)
        euc = b - van
        return euc, van


# --------------------------------------------------------------------------------------------
# Matrix functions (numpy only)
# --------------------------------------------------------------------------------------------

def _norm1(A: np.ndarray) -> np.ndarray:
    """Matrix 1-norm (max column sum), batched over leading dims."""
    return np.abs(A).sum(axis=-2).max(axis=-1)


def _checked_inv(L: np.ndarray, cond_limit: float, what: str) -> np.ndarray:
    try:
        Linv = np.linalg.inv(L)
    except np.linalg.LinAlgError:
        raise ValueError(what) from None
    cond = _norm1(L) * _norm1(Linv)
    if not np.all(np.isfinite(Linv)) or np.any(~np.isfinite(cond)) or np.any(cond > cond_limit):
        raise ValueError(what)
    return Linv


def _sqrtm(A: np.ndarray, max_iter: int = 100) -> np.ndarray:
    """Principal matrix square root, Denman–Beavers product form (Higham 2008, eq. 6.17).

    M₀ = Y₀ = A;  M ← ½(I + ½(M + M⁻¹)),  Y ← ½ Y (I + M⁻¹);  Y → A^½, M → I."""
    n = A.shape[-1]
    eye = np.eye(n)
    M = A.copy()
    Y = A.copy()
    prev = np.inf
    for _ in range(max_iter):
        Minv = _checked_inv(M, 1e14, "element has no principal square root")
        Y = 0.5 * Y @ (eye + Minv)
        M = 0.5 * (eye + 0.5 * (M + Minv))
        res = float(np.max(_norm1(M - eye))) if M.size else 0.0
        if res < 1e-14 * n or (res < 1e-9 and res >= prev):  # converged, or at rounding floor
            break
        prev = res
    else:
        raise ValueError("square root iteration did not converge (no principal square root)")
    return Y


def _logm(A: np.ndarray) -> np.ndarray:
    """Principal matrix logarithm by inverse scaling and squaring."""
    n = A.shape[-1]
    eye = np.eye(n)
    X = A.copy()
    k = 0
    while np.any(_norm1(X - eye) > 0.25):
        X = _sqrtm(X)
        k += 1
        if k > 64:
            raise ValueError("logarithm: repeated square roots do not approach 1")
    Z = (X - eye) @ _checked_inv(X + eye, 1e14, "element has no principal logarithm")
    Z2 = Z @ Z
    term = Z
    total = Z.copy()
    for m in range(1, 60):
        term = term @ Z2
        add = term / (2 * m + 1)
        total = total + add
        if np.all(_norm1(add) < 1e-18):
            break
    return 2.0 * total * (2.0 ** k)


# --------------------------------------------------------------------------------------------
# Expression evaluation
# --------------------------------------------------------------------------------------------

# --------------------------------------------------------------------------------------------
# Sign-convention profiles, restated from their published sources (no pgagen.core.profiles import)
# --------------------------------------------------------------------------------------------

#: name -> (first digit of blade names, degenerate vector "first"/"last", dual, join operand
#: order, sandwich rule, projection).  Sources: see README "Sign-convention profiles".
_PROFILE_RULES = {
    # Dorst & De Keninck 2022: ⋆ (eq. 125), ⋆⁻¹(⋆A∧⋆B) (eq. 133), V X̂ V⁻¹ (eq. 76-77)
    "dorst-dekeninck-2022": (0, "first", "complement", "ab", "inverse", "divide"),
    # clifford / kingdon names; the seed's rules
    "lexicographic": (0, "first", "complement", "ab", "inverse", "divide"),
    # Klein: operator! relabels coordinates (no sign), a & b = !(!a ^ !b), m(x) = m x ~m,
    # plane(x) = p x p, project = (a|b)|b or (a|b)^b
    "klein": (0, "first", "relabel", "ab", "reverse", "klein"),
    # ganja.js flat generator: Dual with x ^ Dual(x) = I, Vee(a,b) = Dual⁻¹(Dual b ^ Dual a),
    # sw(a, b) = a * b * ~a
    "ganja": (0, "first", "complement", "ba", "reverse", "divide"),
    # Lengyel: e1..e(d+1), e(d+1)^2 = 0, u ^ rc(u) = 𝟙, a ∨ b = lc(rc a ^ rc b),
    # Q ⟇ x ⟇ Q̰ and -F ⟇ x ⟇ F̰ with a ⟇ b = lc(rc a rc b)
    "lengyel": (1, "last", "complement", "ab", "anti", "divide"),
}
#: published names whose orientation the rules depend on: Klein's 3D basis (and ganja's PGA2D
#: basis for Klein in 2D) for the sign-free relabelling; Lengyel's antiscalars 𝟙
_KLEIN_BASIS = {3: "1 e0 e1 e2 e3 e01 e02 e03 e12 e31 e23 e021 e013 e032 e123 e0123",
                2: "1 e0 e1 e2 e01 e20 e12 e012"}
_LENGYEL_ANTISCALAR = {2: "e321", 3: "e1234"}


class ProfiledRefAlgebra(RefAlgebra):
    """RefAlgebra following one profile's published rules (names, degenerate vector, dual,
    join, sandwich, projection, norms).  Everything not listed here is RefAlgebra's."""

    def __init__(self, d: int, profile: str):
        try:
            base, deg, dual, order, sandwich, proj = _PROFILE_RULES[profile]
        except KeyError:
            raise ValueError(f"reference: unknown profile {profile!r}") from None
        self.profile = profile
        self.index_base = base
        if profile == "klein":
            self.log_branch = "principal"
        super().__init__(d, 0 if deg == "first" else d)
        self._dual, self._order, self._sw, self._proj = dual, order, sandwich, proj
        # orientation of the pseudoscalar the complement is taken against
        top = _LENGYEL_ANTISCALAR.get(d) if profile == "lengyel" else None
        self._pss_sign = self.parse_blade(top)[1] if top else 1.0
        if dual == "relabel":
            names = _KLEIN_BASIS.get(d, "").split() or self._ascending()
            sign = np.ones(self.N)
            for nm in names:
                i, sg = self.parse_blade(nm)
                sign[i] = sg
            # J(named S) = named S^c  =>  J(canonical S) = σ_S σ_{S^c} canonical(S^c)
            self._relabel_sign = sign * sign[self._hodge_idx]

    def _ascending(self) -> list[str]:
        return ["1" if not b else "e" + "".join(str(k + self.index_base) for k in b)
                for b in self.blades]

    def blade_name(self, i: int) -> str:
        b = self.blades[i]
        return "1" if not b else "e" + "".join(str(k + self.index_base) for k in b)

    def parse_blade(self, name: str) -> tuple[int, float]:
        if name == "1":
            return 0, 1.0
        if len(name) < 2 or name[0] != "e" or not name[1:].isdigit():
            raise ValueError(f"bad blade name {name!r}")
        idx = [int(c) - self.index_base for c in name[1:]]
        if len(set(idx)) != len(idx):
            raise ValueError(f"blade name {name!r} repeats a basis vector")
        if min(idx) < 0 or max(idx) > self.d:
            raise ValueError(f"blade name {name!r} is not a blade of this {self.profile} "
                             f"algebra")
        return self._index[tuple(sorted(idx))], float(_permutation_sign(idx))

    def pseudoscalar(self) -> np.ndarray:
        """The named pseudoscalar (Lengyel's 𝟙: e1234, in 2D e321)."""
        out = np.zeros(self.N)
        out[self.N - 1] = self._pss_sign            # the last internal blade is e0…ed
        return out

    # ---- dual, undual, join -----------------------------------------------------------------
    def _move(self, a: ArrayLike, signs: np.ndarray) -> np.ndarray:
        a = self._as_mv(a)
        out = np.zeros_like(a)
        out[self._hodge_idx] = signs.reshape((self.N,) + (1,) * (a.ndim - 1)) * a
        return out

    def hodge(self, a: ArrayLike) -> np.ndarray:
        """The profile's dual: complement with S ∧ dual(S) = the named pseudoscalar (seed ⋆,
        ganja Dual, Lengyel's right complement), or Klein's sign-free relabelling."""
        if self._dual == "relabel":
            return self._move(a, self._relabel_sign)
        return self._rc(a)

    def unhodge(self, a: ArrayLike) -> np.ndarray:
        """Inverse of the dual (Lengyel's left complement); Klein's relabelling is its own."""
        if self._dual == "relabel":
            return self._move(a, self._relabel_sign)
        return self._lc(a)

    def join(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        if self._order == "ba":
            a, b = b, a
        return self.unhodge(self.wedge(self.hodge(a), self.hodge(b)))

    # ---- Lengyel's antiproduct ----------------------------------------------------------------
    def _rc(self, a: ArrayLike) -> np.ndarray:
        """Right complement: a ∧ rc(a) = the named pseudoscalar (Lengyel's 𝟙)."""
        return self._pss_sign * RefAlgebra.hodge(self, a)

    def _lc(self, a: ArrayLike) -> np.ndarray:
        """Left complement, the inverse of rc: (-1)^(grade·d) rc (eq. 131-132)."""
        signs = np.where((self.grades * self.d) % 2 == 0, 1.0, -1.0)
        return self._pss_sign * RefAlgebra.hodge(self, self._signed(a, signs))

    def antigp(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Geometric antiproduct a ⟇ b = lc(rc a ⟑ rc b)."""
        return self._lc(self.gp(self._rc(a), self._rc(b)))

    def antireverse(self, a: ArrayLike) -> np.ndarray:
        """Sign (-1)^(ag(ag-1)/2) with the antigrade ag = n - grade."""
        ag = self.n - self.grades
        return self._signed(a, np.where((ag * (ag - 1) // 2) % 2 == 0, 1.0, -1.0))

    def _antiparity(self, v: np.ndarray) -> np.ndarray:
        # antigrade parity = parity of (n - grade): flip the plain parity when n is odd
        par = self.parity(v)
        return -par if self.n % 2 else par

    # ---- sandwich, projection -----------------------------------------------------------------
    def sandwich(self, v: ArrayLike, x: ArrayLike) -> np.ndarray:
        if self._sw == "inverse":
            return super().sandwich(v, x)
        v, x = self._align(v, x)
        if self._sw == "reverse":                      # V X Ṽ (Klein, ganja)
            return self.gp(self.gp(v, x), self.reverse(v))
        # Lengyel: Q ⟇ x ⟇ Q̰ (antieven Q), -F ⟇ x ⟇ F̰ (antiodd F)
        out = self.antigp(self.antigp(v, x), self.antireverse(v))
        return self._antiparity(v) * out

    def reflect(self, p: ArrayLike, x: ArrayLike) -> np.ndarray:
        return self.sandwich(p, x)

    def proj(self, x: ArrayLike, a: ArrayLike) -> np.ndarray:
        if self._proj != "klein":
            return super().proj(x, a)
        gx, ga = self._single_grade(x), self._single_grade(a)
        if gx < ga:                                    # (x|a)|a, | = contraction onto a
            return self.lc(self.lc(x, a), a)
        if gx > ga:                                    # (x|a)^a
            return self.wedge(self.rc(x, a), a)
        raise ValueError("Klein's projection needs operands of different grades")

    def _single_grade(self, x: ArrayLike) -> int:
        x = self._as_mv(x)
        mag = np.abs(x).reshape(self.N, -1).max(axis=1)
        gs = set(self.grades[mag > 0].tolist())
        if len(gs) != 1:
            raise ValueError("Klein's projection needs single-grade operands")
        return gs.pop()

    # ---- exp and norms (Lengyel: under the antiproduct) ---------------------------------------
    def exp(self, a: ArrayLike) -> np.ndarray:
        if self._sw != "anti":
            return super().exp(a)
        return self._lc(super().exp(self._rc(a)))   # rc is an isomorphism ⟇ -> ⟑

    def normalize(self, a: ArrayLike) -> np.ndarray:
        if self._sw != "anti":
            return super().normalize(a)
        return self._lc(super().normalize(self._rc(a)))

    def _has_degenerate(self) -> np.ndarray:
        return np.array([self.degenerate in b for b in self.blades])

    def norm(self, a: ArrayLike) -> np.ndarray:
        """Lengyel: weight norm sqrt(Σ c² over blades with e(d+1)) 𝟙 (rigidgeometricalgebra
        "Geometric norm")."""
        if self._sw != "anti":
            return super().norm(a)
        a = self._as_mv(a)
        w = np.sqrt((a[self._has_degenerate()] ** 2).sum(axis=0))
        return self.pseudoscalar().reshape((self.N,) + (1,) * (a.ndim - 1)) * w

    def vnorm(self, a: ArrayLike) -> np.ndarray:
        """Lengyel: bulk norm sqrt(Σ c² over blades without e(d+1)), a scalar."""
        if self._sw != "anti":
            return super().vnorm(a)
        a = self._as_mv(a)
        return self.scalar(np.sqrt((a[~self._has_degenerate()] ** 2).sum(axis=0)))


@functools.lru_cache(maxsize=None)
def algebra(d: int, degenerate: int = 0, profile: str | None = None) -> RefAlgebra:
    """The (cached) RefAlgebra for R(d,0,1) with the given degenerate basis vector, or the
    one of a sign-convention profile (which fixes its own degenerate vector)."""
    if profile is None:
        return RefAlgebra(d, degenerate)
    alg = ProfiledRefAlgebra(d, profile)
    if degenerate and degenerate != alg.degenerate:
        raise ValueError(f"profile {profile} has degenerate vector index {alg.degenerate}, "
                         f"not {degenerate}")
    return alg


_BINARY = ("gp", "wedge", "join", "lc", "rc", "sp", "cp", "div", "sandwich", "add", "sub",
           "proj", "rej", "reflect", "pow", "antigp")
_UNARY = ("neg", "reverse", "involute", "conjugate", "hodge", "unhodge", "inverse", "norm",
          "vnorm", "normalize", "exp", "log", "sqrt", "split")


def evaluate(node_or_text: "_expr.Node | str", d: int,
             values: Mapping[str, "NamedValues | np.ndarray"],
             degenerate: int = 0,
             profile: str | None = None) -> "np.ndarray | tuple[np.ndarray, np.ndarray]":
    """Evaluate an expression (text or pgagen.frontend.expr tree) numerically.

    ``values`` maps each input name either to ``{blade_name: float|array}`` (self-describing
    names, e.g. ``{"e123": 1, "e032": x}``) or to an array on the internal basis of
    :class:`RefAlgebra`.  Numbers are scalars.  Returns a multivector array on the internal
    basis; ``split(B)`` at the top level returns the pair (Euclidean line, vanishing line).
    ``profile`` selects a sign-convention profile's rules (see ProfiledRefAlgebra).
    """
    node = _expr.parse(node_or_text) if isinstance(node_or_text, str) else node_or_text
    alg = algebra(d, degenerate, profile)
    env: dict[str, np.ndarray] = {}
    for name, v in values.items():
        env[name] = alg.from_named(v) if isinstance(v, Mapping) else alg._as_mv(v)

    def ev(n: "_expr.Node", top: bool = False):
        if isinstance(n, _expr.Number):
            return alg.scalar(float(n.value))
        if isinstance(n, _expr.Name):
            if n.id not in env:
                try:  # a basis blade named in the expression, e.g. e021
                    return alg.blade(n.id)
                except ValueError:
                    raise ValueError(f"no value for input '{n.id}'") from None
            return env[n.id]
        if not isinstance(n, _expr.Call):
            raise TypeError(f"not an expression node: {n!r}")
        f = n.func
        if f == "grade":
            if not (isinstance(n.args[1], _expr.Number) and n.args[1].value.denominator == 1):
                raise ValueError("grade(x, k) needs an integer k")
            return alg.grade(ev(n.args[0]), int(n.args[1].value))
        if f == "split" and len(n.args) == 2:
            k = n.args[1]
            if not (isinstance(k, _expr.Number) and k.value in (0, 1)):
                raise ValueError("split(B, k) needs k = 0 or 1")
            return alg.split(ev(n.args[0]))[int(k.value)]
        if f == "split":
            if not top:
                raise ValueError("split(B) gives two results and cannot be an operand")
            return alg.split(ev(n.args[0]))
        args = [ev(a) for a in n.args]
        if f in ("cos", "sin"):
            x = args[0]
            if np.max(np.abs(x[1:])) > 0:
                raise ValueError(f"{f}() takes a scalar")
            out = np.zeros_like(x)
            out[0] = getattr(np, f)(x[0])
            return out
        if f in _BINARY and len(args) == 2:
            return getattr(alg, f)(*args)
        if f in _UNARY and len(args) == 1:
            return getattr(alg, f)(*args)
        raise ValueError(f"unknown function '{f}' with {len(args)} argument(s)")

    return ev(node, top=True)


def evaluate_named(expr_text: "str | _expr.Node", d: int,
                   inputs: Mapping[str, NamedValues], out_blades: Sequence[str],
                   degenerate: int = 0, profile: str | None = None) -> np.ndarray:
    """Evaluate and read the result on ``out_blades``: array (len(out_blades), *batch).

    For ``split(B)`` the result is (2, len(out_blades), *batch): Euclidean, vanishing part."""
    alg = algebra(d, degenerate, profile)
    res = evaluate(expr_text, d, inputs, degenerate, profile)
    if isinstance(res, tuple):
        return np.stack([alg.to_named(r, out_blades) for r in res])
    return alg.to_named(res, out_blades)


def max_outside(expr_text: "str | _expr.Node", d: int, inputs: Mapping[str, NamedValues],
                out_blades: Sequence[str], degenerate: int = 0,
                profile: str | None = None) -> float:
    """Largest |coefficient| of the result on blades NOT in ``out_blades`` (0.0 if covered)."""
    alg = algebra(d, degenerate, profile)
    res = evaluate(expr_text, d, inputs, degenerate, profile)
    parts = res if isinstance(res, tuple) else (res,)
    return max(alg.outside(r, out_blades) for r in parts)


__all__ = ["RefAlgebra", "ProfiledRefAlgebra", "algebra", "evaluate", "evaluate_named",
           "max_outside"]
