"""Reference stage: :class:`RefAlgebra`, multivectors as numpy arrays and every operation
of the expression language under the guided tour's rules (Dorst & De Keninck 2022).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from pgagen.reference.blades import (ArrayLike, NamedValues, SENTINEL, Table, enumerate_blades,
                                     permutation_sign, product_tables, sort_products)
from pgagen.reference.matrix import checked_inv, logm, sqrtm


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
        self.blades: list[tuple[int, ...]] = enumerate_blades(self.n)
        self.N = len(self.blades)
        self.grades = np.array([len(b) for b in self.blades], dtype=np.int64)
        self._index = {b: i for i, b in enumerate(self.blades)}
        self._hodge_idx, self._hodge_sign = self._build_hodge()

    # ---- tables (lazy: hodge-only use in d = 8 does not pay for the Cayley tables) --------
    @property
    def _tabs(self) -> dict[str, Table]:
        return product_tables(self.d, self.degenerate)["tables"]

    def metric(self, i: int) -> float:
        """e_i · e_i (0 for the degenerate vector, else 1)."""
        return 0.0 if i == self.degenerate else 1.0

    def _build_hodge(self) -> tuple[np.ndarray, np.ndarray]:
        """⋆S = σ C for the complement C of each basis blade S, with S ∧ ⋆S = I (Table 4)."""
        full = tuple(range(self.n))
        comp = [tuple(k for k in full if k not in b) for b in self.blades]
        rows = np.full((self.N, self.n), SENTINEL, dtype=np.int16)
        for i, b in enumerate(self.blades):
            rows[i, :self.n] = b + comp[i]
        sign, _ = sort_products(rows, np.ones(self.n))  # disjoint: no contraction happens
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
        return self._index[tuple(sorted(idx))], float(permutation_sign(idx))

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
        """The scalar ``value`` (broadcast over a batch) as a multivector."""
        v = np.asarray(value, dtype=np.float64)
        out = np.zeros((self.N, *v.shape))
        out[0] = v
        return out

    def blade(self, name: str, value: ArrayLike = 1.0) -> np.ndarray:
        """``value`` times the named basis blade."""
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
        """The grade-0 coefficient."""
        return np.asarray(mv)[0]

    # ---- batch alignment ----------------------------------------------------------------
    def as_mv(self, x: ArrayLike) -> np.ndarray:
        """A multivector array from an array or a number (a scalar)."""
        a = np.asarray(x, dtype=np.float64)
        if a.ndim == 0:
            return self.scalar(a)
        if a.shape[0] != self.N:
            raise ValueError(f"expected a multivector with leading axis {self.N}, "
                             f"got shape {a.shape}")
        return a

    def _align(self, *xs: ArrayLike) -> list[np.ndarray]:
        """Pad batch dims (which follow the blade axis) so that they broadcast numpy-style."""
        arrs = [self.as_mv(x) for x in xs]
        m = max(a.ndim for a in arrs)
        return [a.reshape((self.N,) + (1,) * (m - a.ndim) + a.shape[1:]) for a in arrs]

    def _bilinear(self, tab: Table, a: ArrayLike, b: ArrayLike) -> np.ndarray:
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
        """Left contraction a·b = a⌋b (guided tour §5.4): grade(b)-grade(a) part, 0 if negative."""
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
        """a + b."""
        a, b = self._align(a, b)
        return a + b

    def sub(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """a − b."""
        a, b = self._align(a, b)
        return a - b

    def neg(self, a: ArrayLike) -> np.ndarray:
        """−a."""
        return -self.as_mv(a)

    def scale(self, a: ArrayLike, s: ArrayLike) -> np.ndarray:
        """a times a (batch of) real number(s) s."""
        a = self.as_mv(a)
        return self.gp(a, self.scalar(s))

    # ---- unary sign maps ----------------------------------------------------------------
    def _signed(self, a: ArrayLike, signs: np.ndarray) -> np.ndarray:
        a = self.as_mv(a)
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
        a = self.as_mv(a)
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
        exactly; when AÃ = α + W with W² a scalar (a 4D motor) :meth:`_study_normalize`;
        otherwise A/‖A‖.  ValueError when ‖A‖ = 0."""
        a = self.as_mv(a)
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
        if np.max(np.abs(rest) / scale) > 1e-9:   # a Study number α + W, W² scalar
            return self._study_normalize(a, n2, scale)
        corr = np.zeros_like(n2)
        corr[0] = 1 / np.sqrt(alpha)
        corr[top] = -beta / (2 * alpha * np.sqrt(alpha))
        return self.gp(a, corr)

    def _study_normalize(self, a: np.ndarray, n2: np.ndarray, scale) -> np.ndarray:
        """(AÃ)^(-1/2) A where AÃ = α + W with W² = c a scalar (4D motors and flats; De
        Keninck and Roelfs 2022, the Study number): its square root is x + W/(2x) with
        x² = (α + sqrt(α² − c))/2, checked numerically here by squaring; A/‖A‖ otherwise."""
        alpha = n2[0]
        w = n2.copy()
        w[0] = 0
        w2 = self.gp(w, w)
        c = w2[0].copy()
        w2[0] = 0
        r2 = alpha ** 2 - c
        if np.max(np.abs(w2) / scale ** 2) > 1e-9 or np.any(r2 <= 0):
            return a / np.sqrt(np.abs(alpha))     # general element: A/‖A‖ (eq. 42)
        r = np.sqrt(r2)
        x = np.sqrt((alpha + r) / 2)
        inv = -w / (2 * x * r)
        inv[0] = x / r
        return self.gp(inv, a)

    # ---- left-multiplication matrix, inverse, division -------------------------------------
    def left_matrix(self, a: ArrayLike) -> np.ndarray:
        """L_A with L_A x = A x: array (*batch, N, N).  A ↦ L_A is an algebra homomorphism."""
        a = self.as_mv(a)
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
        Linv = checked_inv(L, cond_limit, "element is not invertible")
        return self._from_matrix(Linv)

    def div(self, a: ArrayLike, b: ArrayLike) -> np.ndarray:
        """Right division a b⁻¹."""
        return self.gp(a, self.inverse(b))

    # ---- exp, log, sqrt, pow -------------------------------------------------------------------
    def exp(self, a: ArrayLike) -> np.ndarray:
        """exp(A) by scaling and squaring with a Taylor series on the multivector.

        The coefficient 1-norm is submultiplicative under gp here (|signs| <= 1), so scaling
        A by 2^-j with ‖A‖₁ 2^-j <= 1/2 makes 30 Taylor terms exact to rounding."""
        a = self.as_mv(a)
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
        return self._from_matrix(sqrtm(self.left_matrix(a)))

    def log(self, a: ArrayLike) -> np.ndarray:
        """Principal logarithm through L_A: inverse scaling and squaring (repeated
        Denman–Beavers square roots, then the series log X = 2 atanh((X-1)(X+1)⁻¹)).

        For an even element this is the guided tour's motor logarithm (eq. 109-113), which depends
        only on the motion: A is first normalized (A Ã = 1) and replaced by -A when ⟨A⟩₀ < 0,
        so exp(log A) = ±A/‖A‖.  ValueError when no principal log exists."""
        a = self.as_mv(a)
        even = np.all(np.abs(a[(self.grades % 2 == 1)]) == 0) if a.size else True
        if even:
            a = self.normalize(a)
            if self.log_branch == "positive":
                a = a * np.where(a[0] < 0, -1.0, 1.0)
        return self._from_matrix(logm(self.left_matrix(a)))

    #: log of an even element: "positive" = of ±A with ⟨A⟩₀ ≥ 0 (the guided tour's motion log);
    #: "principal" = the principal log, exp(log A) = A (Klein's motor.hpp promise)
    log_branch = "positive"

    def pow(self, a: ArrayLike, t: ArrayLike) -> np.ndarray:
        """M^t = exp(t log M); ``t`` a real number (or scalar multivector)."""
        t = self.as_mv(t)
        return self.exp(self.gp(t, self.log(a)))

    # ---- versors --------------------------------------------------------------------------------
    def parity(self, v: ArrayLike, tol: float = 1e-10) -> np.ndarray:
        """Per sample: +1 when v is even, -1 when odd (numerically); ValueError when mixed."""
        v = self.as_mv(v)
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
            nz = np.any(np.asarray(v, dtype=float).reshape(self.N, -1) != 0, axis=1)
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
        """Split a bivector into (Euclidean line, vanishing line), guided tour eq. (66)-(71):

        B = B(1 − ½ B∧B̃ / B·B̃) + ½ B (B∧B̃ / B·B̃); when B·B̃ = 0, B is already a vanishing
        line and (0, B) is returned.  (Complete for d <= 3, where eq. 71 holds; in 4D
        :meth:`_split4`.)"""
        b = self.as_mv(b)
        if self.d == 4:
            return self._split4(b)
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

    def _split4(self, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The commuting simple parts (B₁, B₂) of a 4D bivector, the larger angle first:
        with x = B·B̃ and W = B∧B, Bᵢ² = λᵢ are the roots of λ² + xλ + ⟨WW⟩₀/4, and
        B₁ = (α₁² B + ½ B W)/(α₁² − α₂²) (De Keninck and Roelfs 2022, the invariant
        decomposition); an ideal B (x = 0) is (0, B)."""
        x = self.lc(b, self.reverse(b))[0]
        w = self.wedge(b, b)
        disc = np.sqrt(np.maximum(x * x - self.gp(w, w)[0], 0.0))
        zero = np.abs(x) <= 1e-30
        big = self.scale(b, (x + disc) / 2) + 0.5 * self.gp(b, w)
        first = np.where(zero, 0.0, big / np.where(zero, 1.0, disc))
        return first, b - first

