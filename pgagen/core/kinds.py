"""Core stage: THE kind registry (docs/design.md §5, §10): every element kind, its aliases,
its blades in each dimension, whether it is a versor and how the verifier samples it.

A kind is an ordered list of named blades: the algebra's storage order filtered to the kind's
blades (in 3D: guided tour Table 5, so a point is e123, e032, e013, e021 and a motor 1,
e23, e31, e12, e01, e02, e03, e0123).  The flats of R(d,0,1) are named by their own dimension:
a ``point`` is grade d, a ``line`` grade d-1, a ``plane`` grade d-2 (d >= 3), a ``space`` grade
d-3 (d >= 5; in 4D the hyperplane), a ``hyperplane`` grade 1.  A ``rotor`` is the even
Euclidean subalgebra (every rotation: in 4D 1, six bivectors and e1234, a double rotation),
a ``motor`` the even subalgebra (every rigid motion), a ``translator`` 1 + the ideal
bivectors.  Parsing (:func:`check_kind`), the symbolic engine
(:func:`kind_blades`), emission (:func:`manifest_kinds`, :func:`smallest_kind`) and the
verifier's sampler (:func:`sampling_rule`) all read this one table.

The blade predicates are written for the plane-based picture (bit 0 = e0).  In a profile whose
points are vectors (Lengyel's, ``Profile.kinds == "points"``) every geometric kind is the
complement of its plane-based kind (point = grade 1, plane = grade d, rotor = 𝟙 + e4j …,
see :func:`pgagen.core.profiles.to_plane_mask`); literal kinds (``multivector``,
``scalar``, ``pseudoscalar``, ``bivector``, ``grade<k>``) keep their algebraic meaning.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable

from pgagen.core.algebra import Algebra, Blade, popcount
from pgagen.core.profiles import to_plane_mask

#: a predicate on canonical blade masks
MaskPredicate = Callable[[int], bool]

#: the verifier's sampling rules (see :mod:`pgagen.verify.sampling`): "general" (normal
#: coefficients), "blade" (a blade-like kind: also sampled ideal, normalized by its
#: Euclidean norm), "flat" (a meet of k vectors, k its grade), "point" (weight 1 when
#: normalized), "scalar", "motor" / "rotor" / "translator" (exp of a bivector of the kind
#: when normalized), "flector" (a unit hyperplane times a motor)
SAMPLING_RULES = ("general", "blade", "flat", "point", "scalar", "motor", "rotor",
                  "translator", "flector")


@dataclass(frozen=True)
class Kind:
    """One element kind.

    ``blades(d)`` is the predicate on plane-based canonical masks of its blades in dimension
    d (None where the kind does not exist in d); ``versor``: it may be a sandwiching operator
    and so be "normalized"; ``sampling(d)``: the verifier's rule (:data:`SAMPLING_RULES`);
    ``literal``: the same blades in every profile (not complemented in Lengyel's)."""

    name: str
    blades: Callable[[int], MaskPredicate | None]
    aliases: tuple[str, ...] = ()
    versor: bool = False
    sampling: Callable[[int], str] = lambda d: "general"
    literal: bool = False


def _grade_rule(k: int, d: int) -> str:
    """The sampling rule of the blades of grade k in dimension d: the rule of the geometric
    kind with those blades (grades 2 .. d-1 are flats, meets of k hyperplanes: ``grade2`` and
    ``bivector`` in 3D sample like ``line``, in 4D like ``plane``)."""
    if k == 0:
        return "scalar"
    if k == d:
        return "point"
    if 2 <= k <= d - 1:
        return "flat"
    return "blade"


def _grade(k: int) -> Callable[[int], MaskPredicate]:
    return lambda d: (lambda m: popcount(m) == k)


def _const(rule: str) -> Callable[[int], str]:
    return lambda d: rule


#: THE kind registry, in the order kinds are listed (names first, then its aliases)
KINDS: tuple[Kind, ...] = (
    Kind("multivector", lambda d: (lambda m: True), literal=True),
    Kind("even", lambda d: (lambda m: popcount(m) % 2 == 0), ("motor",), True, _const("motor")),
    Kind("odd", lambda d: (lambda m: popcount(m) % 2 == 1), ("flector",), True,
         _const("flector")),
    Kind("scalar", lambda d: (lambda m: m == 0), (), True, _const("scalar"), literal=True),
    Kind("pseudoscalar", lambda d: (lambda m: popcount(m) == d + 1), literal=True),
    Kind("vector", _grade(1), ("hyperplane",), True, _const("blade")),
    Kind("plane", lambda d: (lambda m: popcount(m) == d - 2) if d >= 3 else None, (), True,
         lambda d: _grade_rule(d - 2, d)),
    Kind("space", lambda d: (lambda m: popcount(m) == d - 3) if d >= 5 else None, (), True,
         lambda d: _grade_rule(d - 3, d)),
    Kind("point", lambda d: (lambda m: popcount(m) == d), (), True, _const("point")),
    Kind("line", lambda d: (lambda m: popcount(m) == d - 1) if d >= 2 else None, (), True,
         lambda d: _grade_rule(d - 1, d)),
    Kind("bivector", _grade(2), sampling=lambda d: _grade_rule(2, d), literal=True),
    Kind("rotor", lambda d: (lambda m: popcount(m) % 2 == 0 and not m & 1), (), True,
         _const("rotor")),
    Kind("translator", lambda d: (lambda m: m == 0 or (popcount(m) == 2 and bool(m & 1))),
         (), True, _const("translator")),
    Kind("direction", lambda d: (lambda m: popcount(m) == d and bool(m & 1)),
         sampling=_const("blade")),
)

_BY_NAME: dict[str, Kind] = {n: k for k in KINDS for n in (k.name,) + k.aliases}
_GRADE = re.compile(r"grade(\d+)")

#: kind -> the kind it is an alias of
ALIASES = {a: k.name for k in KINDS for a in k.aliases}
#: every kind name of the registry (aliases included, grade<k> not), in registry order
BASE_KINDS = [n for k in KINDS for n in (k.name,) + k.aliases]


def lookup(name: str, d: int) -> Kind | None:
    """The registry entry of a kind name (an alias or ``grade<k>`` with k <= d+1 included),
    None if the name is no kind in dimension d."""
    kind = _BY_NAME.get(name)
    if kind is None:
        match = _GRADE.fullmatch(name)
        if not match or int(match.group(1)) > d + 1:
            return None
        k = int(match.group(1))
        kind = Kind(name, _grade(k), sampling=lambda d, k=k: _grade_rule(k, d), literal=True)
    return kind if kind.blades(d) is not None else None


def kind_names(d: int) -> list[str]:
    """Every kind name valid in dimension d (aliases and grade<k> included)."""
    return [n for n in BASE_KINDS if lookup(n, d) is not None] + \
        [f"grade{k}" for k in range(d + 2)]


def check_kind(name: str, d: int, what: str = "") -> Kind:
    """The registry entry of ``name``; ValueError ``unknown kind 'x'{what} in dD (known: …)``
    if there is none (``what`` e.g. `` for input P``)."""
    kind = lookup(name, d)
    if kind is None:
        raise ValueError(f"unknown kind '{name}'{what} in {d}D (known: "
                         f"{', '.join(kind_names(d))})")
    return kind


def canonical_kind(kind: str) -> str:
    """The registry name of a kind (``motor`` -> ``even``); other names unchanged."""
    return ALIASES.get(kind, kind)


def mask_predicate(alg: Algebra, kind: str) -> MaskPredicate | None:
    """Predicate on the canonical masks of ``alg`` for a kind (None if unknown)."""
    entry = lookup(kind, alg.d)
    if entry is None:
        return None
    pred = entry.blades(alg.d)
    if alg.rules.kinds != "points" or entry.literal:
        return pred
    return lambda m: pred(to_plane_mask(alg, m))


def kind_blades(alg: Algebra, kind: str) -> list[Blade]:
    """The ordered blades of a kind; ValueError naming the valid kinds if unknown."""
    pred = mask_predicate(alg, kind)
    if pred is None:
        check_kind(kind, alg.d)
    return [b for b in alg.storage_order if pred(b.mask)]


def manifest_kinds(alg: Algebra) -> dict[str, list[str]]:
    """The manifest's ``kinds`` object: every kind name of ``alg``'s dimension -> its blade
    names in storage order, sorted by kind name (docs/design.md §7)."""
    return dict(sorted((k, [b.name for b in kind_blades(alg, k)]) for k in kind_names(alg.d)))


def sampling_rule(name: str, d: int) -> str:
    """The verifier's sampling rule (:data:`SAMPLING_RULES`) of a kind name in dimension d;
    "general" for names that are no kind (a manifest may carry others)."""
    kind = lookup(name, d)
    return kind.sampling(d) if kind is not None else "general"


def weight_blade(alg: Algebra) -> Blade:
    """The blade of a point's homogeneous weight: I_d = e1 e2 ... ed (eq. 13, 137); in a
    profile whose points are vectors, the degenerate vector (Lengyel's e4)."""
    if alg.rules.kinds == "points":
        return alg.by_mask[1 << alg.degenerate]
    return alg.by_mask[alg.pseudoscalar & ~1]


def smallest_kind(alg: Algebra, masks: set[int], prefer: list[str] | None = None) -> str | None:
    """The kind with the fewest blades that covers ``masks`` (ties: the order of ``prefer``)."""
    best: tuple[int, int, str] | None = None
    order = prefer or ["scalar", "pseudoscalar", "point", "direction", "line", "plane", "space", "vector",
                       "rotor", "translator", "bivector", "motor", "flector", "multivector"]
    for i, k in enumerate(order):
        pred = mask_predicate(alg, k)
        if pred is None:
            continue
        blades = [b for b in alg.storage_order if pred(b.mask)]
        if masks <= {b.mask for b in blades}:
            cand = (len(blades), i, k)
            if best is None or cand < best:
                best = cand
    return best[2] if best else None


def field_name(blade: str) -> str:
    """The struct field of a blade: 's' for the scalar blade '1', else the blade name."""
    return "s" if blade == "1" else blade
