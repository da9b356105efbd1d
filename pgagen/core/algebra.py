"""Core stage: the algebra R(d,0,1): basis blades, metric and product signs (guided tour §2,
Table 1, eq. 4-5).

Internally a basis blade is a bitmask over the basis vectors e0..ed (bit i = e_i), standing
for the *canonical* blade e_{i1} e_{i2} ... with ascending indices.  e0 squares to 0 and every
e_i (i >= 1) to +1.  A *named* blade of a profile (e.g. the guided tour's ``e021`` = e0 e2 e1) is a
canonical blade times an orientation sign; :class:`Algebra` converts between the two.

Blade names (profile ``dorst-dekeninck-2022``, the guided tour):

* 3D: 1, e0, e1, e2, e3, e01, e02, e03, e12, e31, e23, e021, e013, e032, e123, e0123
  (guided tour Figure 1), stored in the order of guided tour Table 5.
* 2D: 1, e0, e1, e2, e01, e20, e12, e012 (a 2D point is e12 + x e20 + y e01).
* every other d: the ascending names e0, e1, ..., e01, e02, ..., e012...d, stored in grade
  order.  (The ascending name of a blade is its canonical form, so no signs.)

Grade order (``Algebra.grade_order``) sorts by grade, then by the ascending index tuple; in 3D
that is exactly the order of Figure 1.

Other profiles (:mod:`pgagen.core.profiles`) pass their own names, storage order, the bit of the
degenerate basis vector (``degenerate``, default 0 = e0; Lengyel's profile uses the last one,
e4 in 3D) and the digit of the first basis vector in names (``index_base``, default 0;
Lengyel's names start at e1).  Bit i is always the i-th basis vector, named by digit
``i + index_base``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

MAX_DIM = 9


def popcount(x: int) -> int:
    """Number of set bits of x: the grade of a canonical blade mask."""
    return bin(x).count("1")


def indices(mask: int) -> tuple[int, ...]:
    """Ascending basis-vector indices of a canonical blade."""
    return tuple(i for i in range(mask.bit_length()) if mask >> i & 1)


def reorder_sign(a: int, b: int) -> int:
    """Sign of moving the vectors of canonical blade b past those of a (no metric)."""
    a >>= 1
    swaps = 0
    while a:
        swaps += popcount(a & b)
        a >>= 1
    return -1 if swaps & 1 else 1


def parse_blade_name(name: str, index_base: int = 0) -> tuple[int, int]:
    """Name such as 'e021' -> (canonical mask, sign with name = sign * canonical blade).

    Digit k names the basis vector of bit ``k - index_base``."""
    if name == "1":
        return 0, 1
    if not (name.startswith("e") and name[1:].isdigit()):
        raise ValueError(f"not a blade name: {name!r}")
    idx = [int(c) - index_base for c in name[1:]]
    if min(idx) < 0:
        raise ValueError(f"blade name {name!r} uses an index below {index_base}")
    if len(set(idx)) != len(idx):
        raise ValueError(f"repeated index in blade name {name!r}")
    # parity of the permutation that sorts idx
    sign = 1
    for i in range(len(idx)):
        for j in range(i + 1, len(idx)):
            if idx[i] > idx[j]:
                sign = -sign
    mask = 0
    for i in idx:
        mask |= 1 << i
    return mask, sign


def ascending_name(mask: int, index_base: int = 0) -> str:
    """The ascending-index name of a canonical blade (``"1"`` for the scalar)."""
    return "1" if mask == 0 else "e" + "".join(str(i + index_base) for i in indices(mask))


#: The guided tour's names (Figure 1, section 2 of docs/design.md) per dimension.
PAPER_NAMES = {
    2: ["1", "e0", "e1", "e2", "e01", "e20", "e12", "e012"],
    3: ["1", "e0", "e1", "e2", "e3", "e01", "e02", "e03", "e12", "e31", "e23",
        "e021", "e013", "e032", "e123", "e0123"],
}
#: Storage order of a full multivector: guided tour Table 5 in 3D (blocks of four).
PAPER_STORAGE = {
    3: ["e0", "e1", "e2", "e3", "1", "e23", "e31", "e12",
        "e01", "e02", "e03", "e0123", "e123", "e032", "e013", "e021"],
}


@dataclass(frozen=True)
class Blade:
    """A named basis blade: ``name`` = ``sign`` * canonical blade ``mask``."""

    name: str
    mask: int
    sign: int

    @property
    def grade(self) -> int:
        """The blade's grade."""
        return popcount(self.mask)


class Algebra:
    """R(d,0,1) with a set of blade names (a profile's), metric e0² = 0, ei² = +1."""

    def __init__(self, d: int, names: list[str] | None = None,
                 storage: list[str] | None = None, profile: str = "dorst-dekeninck-2022",
                 degenerate: int = 0, index_base: int = 0, rules=None):
        if not 1 <= d <= MAX_DIM - 1:
            raise ValueError(f"dimension must be between 1 and {MAX_DIM - 1}, got {d}")
        if not 0 <= degenerate <= d:
            raise ValueError(f"degenerate vector index must be in 0..{d}, got {degenerate}")
        self.d = d
        self.n = d + 1
        self.profile = profile
        #: bit of the basis vector that squares to 0 (0 = e0, the guided tour's)
        self.degenerate = degenerate
        self.index_base = index_base
        if names is None:
            names = PAPER_NAMES.get(d) or [ascending_name(m) for m in range(1 << self.n)]
        blades = [Blade(nm, *parse_blade_name(nm, index_base)) for nm in names]
        if sorted(b.mask for b in blades) != list(range(1 << self.n)):
            raise ValueError(f"blade names {names} do not span R({d},0,1)")
        self.by_mask: dict[int, Blade] = {b.mask: b for b in blades}
        self.by_name: dict[str, Blade] = {b.name: b for b in blades}
        self.grade_order: list[Blade] = sorted(blades, key=lambda b: (b.grade, indices(b.mask)))
        if storage is None:
            storage = [b.name for b in self.grade_order]
        self.storage_order: list[Blade] = [self.by_name[s] for s in storage]
        self.pseudoscalar = (1 << self.n) - 1
        #: orientation of the named pseudoscalar (e.g. Lengyel's 2D antiscalar e321 = -e123);
        #: the Hodge dual is taken relative to it
        self.pseudoscalar_sign = self.by_mask[self.pseudoscalar].sign
        #: the sign-convention profile (:class:`pgagen.core.profiles.Profile`) this algebra
        #: was built for (profiles build every algebra: :func:`pgagen.core.profiles.algebra`)
        self.rules = rules

    # -- names ---------------------------------------------------------------------------
    def blade(self, name: str) -> Blade:
        """The named blade; ValueError if this algebra has no blade of that name."""
        try:
            return self.by_name[name]
        except KeyError:
            raise ValueError(f"no blade named {name!r} in {self}") from None

    def name(self, mask: int) -> str:
        """The name of the canonical blade ``mask``."""
        return self.by_mask[mask].name

    def __repr__(self) -> str:
        return f"R({self.d},0,1)[{self.profile}]"

    # -- products of canonical blades ----------------------------------------------------
    def gp_blades(self, a: int, b: int) -> tuple[int, int]:
        """Geometric product of canonical blades: (sign or 0, mask)."""
        return _gp_table(self.n, self.degenerate)[a][b]

    @cached_property
    def gp_table(self) -> list[list[tuple[int, int]]]:
        """The geometric product table of canonical blades, ``[a][b] -> (sign or 0, mask)``."""
        return _gp_table(self.n, self.degenerate)

    # -- Hodge dual on canonical blades (eq. 125, Table 4) ---------------------------------
    def hodge_blade(self, a: int) -> tuple[int, int]:
        """⋆ of the canonical blade a: (sign, complement) with a ∧ ⋆a = I, the named
        pseudoscalar (e0 e1 ... ed in the guided tour)."""
        c = self.pseudoscalar ^ a
        return reorder_sign(a, c) * self.pseudoscalar_sign, c

    def unhodge_blade(self, a: int) -> tuple[int, int]:
        """⋆⁻¹a = (-1)^(grade(a)·d) ⋆a (eq. 131-132)."""
        s, c = self.hodge_blade(a)
        return (-s if (popcount(a) * self.d) & 1 else s), c


@lru_cache(maxsize=None)
def _gp_table(n: int, degenerate: int = 0) -> list[list[tuple[int, int]]]:
    size = 1 << n
    null = 1 << degenerate
    table = []
    for a in range(size):
        row = []
        for b in range(size):
            if a & b & null:  # the degenerate vector appears in both: e0² = 0
                row.append((0, a ^ b))
            else:
                row.append((reorder_sign(a, b), a ^ b))
        table.append(row)
    return table
