"""Element kinds per dimension (DESIGN.md §5): each kind is an ordered list of named blades.

The order is the algebra's storage order filtered to the kind's blades (in 3D: seed Table 5,
so a point is e123, e032, e013, e021 and a motor 1, e23, e31, e12, e01, e02, e03, e0123).

The predicates below are written for the plane-based picture (bit 0 = e0).  In a profile whose
points are vectors (Lengyel's, ``Profile.kinds == "points"``) every geometric kind is the
complement of its plane-based kind (point = grade 1, plane = grade d, rotor = 𝟙 + e4j …,
see :func:`pgagen.core.profiles.to_plane_mask`); ``multivector``, ``scalar``, ``pseudoscalar``,
``bivector`` and ``grade<k>`` stay literal.
"""

from __future__ import annotations

import re

from pgagen.core.algebra import Algebra, Blade

#: kind -> the kind it is an alias of
ALIASES = {"motor": "even", "flector": "odd", "hyperplane": "vector"}

#: kinds that are versors (may be sandwiching operators) and so may be "normalized"
VERSOR_KINDS = {"even", "motor", "odd", "flector", "rotor", "translator", "vector", "plane",
                "point", "line", "scalar"}

BASE_KINDS = ["multivector", "even", "motor", "odd", "flector", "scalar", "pseudoscalar",
              "vector", "hyperplane", "plane", "point", "line", "bivector", "rotor",
              "translator", "direction"]


def kind_names(d: int) -> list[str]:
    """Every kind name valid in dimension d (grade<k> included)."""
    out = [k for k in BASE_KINDS if _predicate(k, d) is not None]
    return out + [f"grade{k}" for k in range(d + 2)]


def _predicate(kind: str, d: int):
    kind = ALIASES.get(kind, kind)
    if kind == "multivector":
        return lambda m: True
    if kind == "even":
        return lambda m: _grade(m) % 2 == 0
    if kind == "odd":
        return lambda m: _grade(m) % 2 == 1
    if kind == "scalar":
        return lambda m: m == 0
    if kind == "pseudoscalar":
        return lambda m: _grade(m) == d + 1
    if kind == "vector":
        return lambda m: _grade(m) == 1
    if kind == "plane":
        return (lambda m: _grade(m) == 1) if d == 3 else None
    if kind == "point":
        return lambda m: _grade(m) == d
    if kind == "line":
        return (lambda m: _grade(m) == d - 1) if d >= 2 else None
    if kind == "bivector":
        return lambda m: _grade(m) == 2
    if kind == "rotor":
        return lambda m: m == 0 or (_grade(m) == 2 and not m & 1)
    if kind == "translator":
        return lambda m: m == 0 or (_grade(m) == 2 and m & 1)
    if kind == "direction":
        return lambda m: _grade(m) == d and m & 1
    match = re.fullmatch(r"grade(\d+)", kind)
    if match and int(match.group(1)) <= d + 1:
        k = int(match.group(1))
        return lambda m: _grade(m) == k
    return None


def _grade(mask: int) -> int:
    return bin(mask).count("1")


#: kinds that keep their literal (algebraic) meaning in every profile
LITERAL_KINDS = {"multivector", "scalar", "pseudoscalar", "bivector"}


def mask_predicate(alg: Algebra, kind: str):
    """Predicate on the canonical masks of ``alg`` for a kind (None if unknown)."""
    pred = _predicate(kind, alg.d)
    if pred is None or alg.rules.kinds != "points" or kind in LITERAL_KINDS \
            or re.fullmatch(r"grade\d+", kind):
        return pred
    from pgagen.core.profiles import to_plane_mask

    return lambda m: pred(to_plane_mask(alg, m))


def kind_blades(alg: Algebra, kind: str) -> list[Blade]:
    """The ordered blades of a kind; ValueError naming the valid kinds if unknown."""
    pred = mask_predicate(alg, kind)
    if pred is None:
        raise ValueError(f"unknown kind '{kind}' in {alg.d}D (known: "
                         f"{', '.join(kind_names(alg.d))})")
    return [b for b in alg.storage_order if pred(b.mask)]


def weight_blade(alg: Algebra) -> Blade:
    """The blade of a point's homogeneous weight: I_d = e1 e2 ... ed (eq. 13, 137); in a
    profile whose points are vectors, the degenerate vector (Lengyel's e4)."""
    if alg.rules.kinds == "points":
        return alg.by_mask[1 << alg.degenerate]
    return alg.by_mask[alg.pseudoscalar & ~1]


def canonical_kind(kind: str) -> str:
    return ALIASES.get(kind, kind)


def smallest_kind(alg: Algebra, masks: set[int], prefer: list[str] | None = None) -> str | None:
    """The kind with the fewest blades that covers ``masks`` (ties: order of BASE_KINDS)."""
    best: tuple[int, int, str] | None = None
    order = prefer or ["scalar", "pseudoscalar", "point", "direction", "line", "plane", "vector",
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
