"""Emit: the debug checks of a kernel's assumptions (docs/design.md §4, §12).

A kernel derived under ``P:unit`` reads no weight and one derived under ``M:normalized``
uses M M̃ = 1, so an input that breaks its assumption gives a wrong result of the right
type.  Each such input gets a check: residuals that vanish when the assumption holds — the
weight minus 1 for ``unit``; the coefficients of V Ṽ − 1 for ``normalized`` (in 3D the unit
norm and the Study condition, the generators of the normalization ideal).  A residual
r = Σ t_k (t_k its terms) passes when r² ≤ tol² (1 + Σ t_k²): within :data:`TOLERANCE` of
the size of its own terms, so that the rounding of a motor with a long translation (its
Study terms grow with it) passes, and without ``abs`` or ``sqrt`` (a ``no_std`` crate has
neither).  Targets print them as debug assertions outside the kernel's program, so the
counted code (§6) is the release code.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from pgagen.core import poly as P
from pgagen.core.kinds import weight_blade
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel
from pgagen.optimize.program import shape, signed
from pgagen.symbolic import multivector as S

#: the default tolerance of a residual relative to its terms, per scalar type
TOLERANCE = {"double": Fraction(1, 10 ** 6), "float": Fraction(1, 1000)}


@dataclass(frozen=True)
class Check:
    """One input's assumption: ``residual² <= tolerance² · bound`` for every pair of
    ``residuals`` and ``bounds`` (1 + the sum of the squares of the residual's terms),
    whose variables are the input's fields (``fields[i]``: the blade of variable i)."""

    input: str
    assumption: str
    fields: tuple[str, ...]
    residuals: tuple[ir.Node, ...]
    bounds: tuple[ir.Node, ...]

    @property
    def message(self) -> str:
        """What the failed check says: the assumption and what it means."""
        meaning = "weight 1" if self.assumption == "unit" else f"{self.input} ~{self.input} = 1"
        return f"{self.input}:{self.assumption} ({meaning})"


def assumption_checks(k: Kernel) -> list[Check]:
    """The checks of kernel k's inputs with assumptions, in input order."""
    out = []
    for inp in k.ctx.inputs.values():
        for what in dict.fromkeys(inp.assumptions):
            ctx = S.Context(k.ctx.alg)
            mv = ctx.add_input(inp.name, inp.kind, [])
            fields = tuple(v.blade for v in ctx.vars)
            polys = _unit(ctx, mv) if what == "unit" else _normalized(mv)
            out.append(Check(inp.name, what, fields,
                             tuple(signed(shape(p, False)) for p in polys),
                             tuple(signed(shape(_bound(p), False)) for p in polys)))
    return out


def _bound(p: P.Poly) -> P.Poly:
    """1 + Σ t² over the terms t of p (a monomial code doubled is the monomial squared)."""
    out = P.const(1)
    for m, c in p.items():
        P.add_into(out, {2 * m: c * c})
    return out


def _unit(ctx: S.Context, mv: S.MV) -> list[P.Poly]:
    """The weight coefficient (as stored: the named blade's) minus 1."""
    weight = weight_blade(ctx.alg).name
    i = next(i for i, v in enumerate(ctx.vars) if v.blade == weight)
    return [P.add(P.var(i), P.const(-1))]


def _normalized(mv: S.MV) -> list[P.Poly]:
    """The coefficients of V Ṽ − 1 (Lengyel's profile: of its versor-domain image)."""
    v = S.to_versor_domain(mv)
    square = S.gp(v, S.reverse(v))
    return [P.add(p, P.const(-1)) if m == 0 else p for m, p in sorted(square.terms.items())
            if (P.add(p, P.const(-1)) if m == 0 else p)]
