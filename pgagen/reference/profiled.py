"""Reference stage: :class:`ProfiledRefAlgebra`, the other sign-convention profiles'
rules restated from their published sources (no pgagen.core.profiles import).
"""

from __future__ import annotations

import numpy as np

from pgagen.core.profiles import PROFILES
from pgagen.reference.algebra import RefAlgebra
from pgagen.reference.blades import ArrayLike, permutation_sign


#: name -> (first digit of blade names, degenerate vector "first"/"last", dual, join operand
#: order, sandwich rule, projection).  Sources: see README "Sign-convention profiles".
_PROFILE_RULES = {
    # Dorst & De Keninck 2022: ⋆ (eq. 125), ⋆⁻¹(⋆A∧⋆B) (eq. 133), V X̂ V⁻¹ (eq. 76-77)
    "dorst-dekeninck-2022": (0, "first", "complement", "ab", "inverse", "divide"),
    # clifford / kingdon names; the guided tour's rules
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
        self.log_branch = PROFILES[profile].log      # "positive" or "principal"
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
        """The profile's name of internal blade i."""
        b = self.blades[i]
        return "1" if not b else "e" + "".join(str(k + self.index_base) for k in b)

    def parse_blade(self, name: str) -> tuple[int, float]:
        """(internal index, sign) of a blade name of the profile."""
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
        return self._index[tuple(sorted(idx))], float(permutation_sign(idx))

    def pseudoscalar(self) -> np.ndarray:
        """The named pseudoscalar (Lengyel's 𝟙: e1234, in 2D e321)."""
        out = np.zeros(self.N)
        out[self.N - 1] = self._pss_sign            # the last internal blade is e0…ed
        return out

    # ---- dual, undual, join -----------------------------------------------------------------
    def _move(self, a: ArrayLike, signs: np.ndarray) -> np.ndarray:
        a = self.as_mv(a)
        out = np.zeros_like(a)
        out[self._hodge_idx] = signs.reshape((self.N,) + (1,) * (a.ndim - 1)) * a
        return out

    def hodge(self, a: ArrayLike) -> np.ndarray:
        """The profile's dual: complement with S ∧ dual(S) = the named pseudoscalar (the guided tour's ⋆,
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
        """The profile's join (operand order and dual of its source)."""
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
        """The profile's sandwich rule (inverse, reverse or antiproduct)."""
        if self._sw == "inverse":
            return super().sandwich(v, x)
        v, x = self._align(v, x)
        if self._sw == "reverse":                      # V X Ṽ (Klein, ganja)
            return self.gp(self.gp(v, x), self.reverse(v))
        # Lengyel: Q ⟇ x ⟇ Q̰ (antieven Q), -F ⟇ x ⟇ F̰ (antiodd F)
        out = self.antigp(self.antigp(v, x), self.antireverse(v))
        return self._antiparity(v) * out

    def reflect(self, p: ArrayLike, x: ArrayLike) -> np.ndarray:
        """The sandwich of x by p under the profile's rule."""
        return self.sandwich(p, x)

    def proj(self, x: ArrayLike, a: ArrayLike) -> np.ndarray:
        """The profile's projection (Klein's has no division)."""
        if self._proj != "klein":
            return super().proj(x, a)
        gx, ga = self._single_grade(x), self._single_grade(a)
        if gx < ga:                                    # (x|a)|a, | = contraction onto a
            return self.lc(self.lc(x, a), a)
        if gx > ga:                                    # (x|a)^a
            return self.wedge(self.rc(x, a), a)
        raise ValueError("Klein's projection needs operands of different grades")

    def _single_grade(self, x: ArrayLike) -> int:
        x = self.as_mv(x)
        mag = np.abs(x).reshape(self.N, -1).max(axis=1)
        gs = set(self.grades[mag > 0].tolist())
        if len(gs) != 1:
            raise ValueError("Klein's projection needs single-grade operands")
        return gs.pop()

    # ---- exp and norms (Lengyel: under the antiproduct) ---------------------------------------
    def exp(self, a: ArrayLike) -> np.ndarray:
        """exp under the profile's product (antiproduct for Lengyel)."""
        if self._sw != "anti":
            return super().exp(a)
        return self._lc(super().exp(self._rc(a)))   # rc is an isomorphism ⟇ -> ⟑

    def normalize(self, a: ArrayLike) -> np.ndarray:
        """The profile's normalization (Lengyel: unitization Q ⟇ Q̰ = 𝟙)."""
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
        a = self.as_mv(a)
        w = np.sqrt((a[self._has_degenerate()] ** 2).sum(axis=0))
        return self.pseudoscalar().reshape((self.N,) + (1,) * (a.ndim - 1)) * w

    def vnorm(self, a: ArrayLike) -> np.ndarray:
        """Lengyel: bulk norm sqrt(Σ c² over blades without e(d+1)), a scalar."""
        if self._sw != "anti":
            return super().vnorm(a)
        a = self.as_mv(a)
        return self.scalar(np.sqrt((a[~self._has_degenerate()] ** 2).sum(axis=0)))
