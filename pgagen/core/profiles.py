"""Core stage: sign-convention profiles (docs/design.md §3): blade names and orientations,
storage order, dual, join, sandwich sign rule, projections and what a "point" is; and the
algebra of each profile (:func:`algebra`: no other module builds one).

A :class:`Profile` is the one definition of a convention; the symbolic engine
(:mod:`pgagen.symbolic.multivector`, :mod:`pgagen.simplify.sandwich`, :mod:`pgagen.core.kinds`) dispatches on the fields
of ``ctx.alg.rules``.  The reference evaluator (:mod:`pgagen.reference.evaluator`) restates the same
published rules with its own code, so ``pgagen verify`` checks emitted kernels against them.

Profiles (``pgagen conventions --compare P Q`` prints how two of them differ):

``dorst-dekeninck-2022`` (default)
    The guided tour: L. Dorst, S. De Keninck, *A Guided Tour to the Plane-Based Geometric Algebra
    PGA*, v2.0 (2022).  Names of Figure 1, storage of Table 5, Hodge dual eq. (125)/Table 4,
    undual eq. (132), join ⋆⁻¹(⋆A ∧ ⋆B) eq. (133)/(151), sandwich V X̂ V⁻¹ eq. (76)-(77),
    projection (X·A)/A (Table 2).
``klein``
    J. Ong, *Klein* (C++ PGA library, github.com/jeremyong/klein, files
    ``public/klein/join.hpp``, ``plane.hpp``, ``motor.hpp``, ``projection.hpp``,
    ``inner_product.hpp``): the Poincaré dual J relabels each
    coordinate to the complementary blade *without any sign* (e0 ↔ e123, e1 ↔ e032,
    e2 ↔ e013, e3 ↔ e021, e01 ↔ e23, e02 ↔ e31, e03 ↔ e12, 1 ↔ e0123), the regressive product
    is J(J a ∧ J b), a motor or plane acts as V X Ṽ (``m(p)``, ``plane(point)`` = p P p: no
    inverse and no odd-versor sign), and projections use no division: for grade(a) <
    grade(b) ``(a | b) | b``, for grade(a) > grade(b) ``(a | b) ^ b`` with ``|`` Klein's
    symmetric inner product.  Blade names are the guided tour's; storage follows Klein's SSE
    partitions p0 = (e0, e1, e2, e3), p1 = (1, e23, e31, e12), p2 = (e0123, e01, e02, e03),
    p3 = (e123, e032, e013, e021).  Klein is 3D only: in 2D the names are ganja's PGA2D
    names (so J is again a sign-free reversal), elsewhere ascending names.
``ganja``
    S. De Keninck, *ganja.js* (github.com/enkimute/ganja.js, ``ganja.js``, flat generator
    for up to 6 basis vectors): default basis names in grade then lexical order (e12, e13,
    e23, e012, e013, e023, …), ``Dual`` = the complement D with x ∧ D(x) = I (for r > 0 a
    remap with signs, i.e. the guided tour's ⋆), ``Vee(a, b)`` = D⁻¹(D(b) ∧ D(a)) (operands
    swapped, as in eq. (30), but with the Hodge-like dual: (−1)^((n−a)(n−b)) times the guided tour's
    join), sandwich ``a >>> b`` = a b ã.
``lexicographic``
    The blade names of ``clifford`` (pygae) and ``kingdon``: every blade named by its
    ascending indices (e13, e012, e023 instead of the guided tour's e31, e021, e032), stored in grade
    order (grade, then lexical).  The same elements as the guided tour with other signs
    (e13 = −e31); all rules (dual, join, sandwich) are the guided tour's.
``lengyel``
    E. Lengyel, *Projective/Rigid Geometric Algebra* (rigidgeometricalgebra.org,
    projectivegeometricalgebra.org; FGED vol. 2): basis e1 … ed, e(d+1) with the last one
    degenerate (e4 in 3D), points are vectors p = x e1 + y e2 + z e3 + w e4, lines are
    bivectors (e41, e42, e43, e23, e31, e12), planes are antivectors (e423, e431, e412, e321),
    the antiscalar 𝟙 = e1234 (2D: 𝟙 = e321).  The wedge joins (``^``), the antiwedge
    a ∨ b = lc(rc a ∧ rc b) meets (``&``), with rc / lc the right / left complements
    (u ∧ rc u = 𝟙); ``hodge`` is rc, ``unhodge`` lc.  Motions use the geometric antiproduct
    a ⟇ b = lc(rc a ⟑ rc b) (``antigp``): Q ⟇ x ⟇ Q̰ for a motor (antieven), −F ⟇ x ⟇ F̰ for
    a flector (antiodd), x̰ the antireverse.  ``norm`` is the weight norm ‖x‖○ (on 𝟙),
    ``vnorm`` the bulk norm ‖x‖● (scalar).  Kinds are the complements of the plane-based
    ones (point = grade 1, plane = grade d, motor = 𝟙 + e4j + ej k + 1 …).  Not available in
    this profile: division, inverse, proj, rej, exp, log, sqrt (see README).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from pgagen.core.algebra import PAPER_NAMES, PAPER_STORAGE, Algebra, ascending_name, indices

DEFAULT_PROFILE = "dorst-dekeninck-2022"


@dataclass(frozen=True, eq=False)
class Profile:
    """One sign convention.  ``names``/``storage`` override the generated lists per d."""

    name: str
    source: str
    summary: str
    names: dict[int, list[str]] = field(default_factory=dict)
    storage: dict[int, list[str]] = field(default_factory=dict)
    #: digit of the first basis vector in blade names (Lengyel: e1 … e(d+1))
    index_base: int = 0
    #: which basis vector squares to 0: "first" (e0) or "last" (Lengyel's e4 in 3D)
    degenerate: str = "first"
    #: "hodge": ⋆S with S ∧ ⋆S = I (the named pseudoscalar), undual its inverse (eq. 125-132);
    #: "reversal": J maps each named blade to the named complementary blade, no sign (Klein)
    dual: str = "hodge"
    #: join = undual(dual a ∧ dual b) ("ab") or undual(dual b ∧ dual a) ("ba", ganja)
    join_order: str = "ab"
    #: "inverse": V X̂ V⁻¹ (eq. 76-77); "reverse": V X Ṽ (Klein, ganja);
    #: "antiproduct": ±V ⟇ X ⟇ V̰, − for an antiodd V (Lengyel)
    sandwich: str = "inverse"
    #: "divide": proj(X, A) = (X·A)/A (Table 2); "klein": Klein's projection (no division)
    projection: str = "divide"
    #: "planes": vectors are hyperplanes (PGA); "points": vectors are points and every
    #: geometric kind is the complement of its plane-based kind (Lengyel)
    kinds: str = "planes"
    #: how every other d is named: "ascending" (e0, e1, …, e01, …)
    default_names: str = "ascending"
    #: log(M): "positive" returns the log of whichever of ±M has ⟨M⟩₀ ≥ 0 (the guided tour's
    #: motion logarithm, exp(log M) = ±M); "principal": exp(log M) = M (Klein's motor.hpp and
    #: ganja.js's Log: docs/profiles.md)
    log: str = "positive"

    def algebra(self, d: int) -> Algebra:
        """The (cached) algebra of this profile in dimension d."""
        return _algebra(self.name, d)

    def degenerate_bit(self, d: int) -> int:
        """The bit of the degenerate basis vector in dimension d."""
        return 0 if self.degenerate == "first" else d

    def names_for(self, d: int) -> list[str]:
        """The blade names in dimension d (the profile's, else its generated ascending names)."""
        if d in self.names:
            return list(self.names[d])
        return [ascending_name(m, self.index_base) for m in range(1 << (d + 1))]

    def storage_for(self, d: int) -> list[str] | None:
        """Storage order of a full multivector (None: grade order)."""
        return list(self.storage[d]) if d in self.storage else None

    @property
    def anti(self) -> bool:
        """Versors and norms live in the complement (Lengyel's antiproduct)."""
        return self.sandwich == "antiproduct"


@lru_cache(maxsize=None)
def _algebra(profile_name: str, d: int) -> Algebra:
    profile = get_profile(profile_name)
    return Algebra(d, profile.names_for(d), profile.storage_for(d), profile=profile.name,
                   degenerate=profile.degenerate_bit(d), index_base=profile.index_base,
                   rules=profile)


_PAPER_SOURCE = ("L. Dorst, S. De Keninck, A Guided Tour to the Plane-Based Geometric Algebra "
                "PGA, v2.0 (2022): Figure 1, Table 4, Table 5, eq. (76)-(77), (125)-(133), "
                "(151)")

#: Klein's SSE partitions p0..p3 (public/klein/detail/*.hpp, line.hpp, point.hpp)
_KLEIN_STORAGE_3D = ["e0", "e1", "e2", "e3", "1", "e23", "e31", "e12",
                     "e0123", "e01", "e02", "e03", "e123", "e032", "e013", "e021"]
#: Lengyel's names: 3D rigid GA G(3,0,1) (e4 degenerate) and 2D G(2,0,1) (e3 degenerate,
#: antiscalar e321)
_LENGYEL_NAMES = {
    2: ["1", "e1", "e2", "e3", "e23", "e31", "e12", "e321"],
    3: ["1", "e1", "e2", "e3", "e4", "e41", "e42", "e43", "e23", "e31", "e12",
        "e423", "e431", "e412", "e321", "e1234"],
}
#: blocks of four, the complement of Table 5: point | motor rotation part | motor translation
#: part | plane  (so a motor is e41, e42, e43, 𝟙, e23, e31, e12, 1 as on rigidgeometricalgebra)
_LENGYEL_STORAGE = {
    2: ["e1", "e2", "e3", "e321", "e23", "e31", "e12", "1"],
    3: ["e1", "e2", "e3", "e4", "e41", "e42", "e43", "e1234",
        "e23", "e31", "e12", "1", "e423", "e431", "e412", "e321"],
}

PROFILES: dict[str, Profile] = {
    DEFAULT_PROFILE: Profile(
        DEFAULT_PROFILE, _PAPER_SOURCE,
        "the guided tour: Figure 1 names, Table 5 storage, Hodge dual, join ⋆⁻¹(⋆A∧⋆B), "
        "sandwich V X̂ V⁻¹",
        names={k: v for k, v in PAPER_NAMES.items()},
        storage={k: v for k, v in PAPER_STORAGE.items()},
    ),
    "klein": Profile(
        "klein",
        "J. Ong, Klein C++ PGA library (github.com/jeremyong/klein: public/klein/join.hpp "
        "(operator!, operator&), plane.hpp and motor.hpp (call operators), projection.hpp, "
        "inner_product.hpp)",
        "sign-free coefficient-reversal dual J, join J(J a ∧ J b), sandwich V X Ṽ, "
        "projections without division",
        names={k: v for k, v in PAPER_NAMES.items()},
        storage={3: _KLEIN_STORAGE_3D},
        dual="reversal", sandwich="reverse", projection="klein", log="principal",
    ),
    "ganja": Profile(
        "ganja",
        "S. De Keninck, ganja.js (github.com/enkimute/ganja.js, ganja.js: flat generator, "
        "Dual via drm/drms, Vee, static sw = a*b*a.Reverse, default basis names)",
        "lexical names, dual D with x ∧ D x = I, join D⁻¹(D b ∧ D a), sandwich a b ã",
        join_order="ba", sandwich="reverse", log="principal",
    ),
    "lexicographic": Profile(
        "lexicographic",
        "clifford (pygae, clifford.readthedocs.io: Cl(3,0,1) layout names) and kingdon "
        "(kingdon.readthedocs.io: Algebra(3, 0, 1) blade names): ascending index names in "
        "grade order; rules of the guided tour",
        "ascending names e13, e012, e023 …, grade-order storage, the guided tour's rules",
    ),
    "lengyel": Profile(
        "lengyel",
        "E. Lengyel, rigidgeometricalgebra.org / projectivegeometricalgebra.org (pages "
        "Complements, Exterior products, Geometric products, Transformation groups, "
        "Geometric norm, Rigid Geometric Algebra for 2D Space); Foundations of Game Engine "
        "Development vol. 2",
        "points as vectors, e(d+1) degenerate, wedge = join, antiwedge = meet, "
        "antiproduct sandwich, bulk/weight norms",
        names=_LENGYEL_NAMES, storage=_LENGYEL_STORAGE, index_base=1, degenerate="last",
        sandwich="antiproduct", kinds="points",
    ),
}


def algebra(d: int, profile: str = DEFAULT_PROFILE) -> Algebra:
    """The algebra of dimension d in a named profile (cached: one object per pair)."""
    return get_profile(profile).algebra(d)


def get_profile(name: str) -> Profile:
    """The profile of that name; ValueError naming the known ones."""
    try:
        return PROFILES[name]
    except KeyError:
        raise ValueError(f"unknown profile '{name}' (known: {', '.join(PROFILES)})") from None


def named_complement_sign(alg: Algebra, mask: int) -> int:
    """Klein's J on the canonical blade ``mask``: J(canonical mask) = s · canonical(~mask).

    J maps the named blade to the named complementary blade without a sign, so with
    named = σ · canonical, J(canonical S) = σ_S σ_{S^c} canonical(S^c)."""
    c = alg.pseudoscalar ^ mask
    return alg.by_mask[mask].sign * alg.by_mask[c].sign


def to_plane_mask(alg: Algebra, mask: int) -> int:
    """For a "points" profile (Lengyel): the plane-based blade a kind predicate tests.

    The complement of the blade, with the degenerate vector moved to bit 0 (e0)."""
    deg = alg.degenerate
    rel = 0
    for i in indices(mask):
        rel |= 1 << (0 if i == deg else (i + 1 if i < deg else i))
    return alg.pseudoscalar ^ rel
