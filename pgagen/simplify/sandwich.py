"""Simplify: repeated-factor sandwiches and normalization assumptions (docs/design.md §2, §4).

Three general mechanisms, switched by :class:`pgagen.symbolic.multivector.Strategy`:

* **commutator rewrite** — for a versor with V Ṽ = 1 (normalized, or of a kind that is
  always unit once reduced), V X Ṽ = X + (VX − XV) Ṽ = X + 2 (V×X) Ṽ (eq. 64, 76-77).  The
  commutator V×X is linear in X and sparse; the final product keeps only X's grades, since a
  versor sandwich preserves grade (guided tour §6, eq. 97).
* **materialization** — a sandwich's operand, a commutator, or a divisor is evaluated as a
  sub-kernel: its coefficients become program variables, so nested sandwiches cost the sum
  of their parts instead of the expansion of one big polynomial.
* **reduction** modulo the normalization ideal: every normalized input V contributes the
  coefficients of V Ṽ − 1 (for motors: unit norm and the Study condition); polynomials are
  reduced to their normal form on a cached Gröbner basis (:mod:`pgagen.simplify.ideal`).
"""

from __future__ import annotations

from pgagen.core import poly as P
from pgagen.symbolic import multivector as S
from pgagen.frontend.expr import ExprError, Node
from pgagen.simplify.ideal import ideal_generators, reduce_poly  # noqa: F401 (callers' name)


def materialize(mv: S.MV, hint: str = "t") -> S.MV:
    """Evaluate mv as a sub-kernel: each non-trivial coefficient becomes a defined variable."""
    ctx = mv.ctx
    return S.MV(ctx, {m: ctx.define("poly", p, hint=hint) for m, p in mv.terms.items()},
                unit=mv.unit)


def _is_input_like(mv: S.MV) -> bool:
    return all(P.is_const(p) or len(p) == 1 for p in mv.terms.values())


def unit_versor(v: S.MV) -> bool:
    """V Ṽ = 1 (so V⁻¹ = Ṽ): known by construction, or reduced to exactly 1."""
    if v.unit:
        return True
    n2 = S.reduced(S.gp(v, S.reverse(v)))
    return n2.is_scalar() and n2.scalar_part() == {0: 1}


def sandwich(v: S.MV, x: S.MV) -> S.MV:
    """The profile's sandwich (``Profile.sandwich``):

    * ``inverse``: V X V⁻¹ for even V, V X̂ V⁻¹ for odd V (eq. 76-77); so reflect(p, X) =
      −pXp⁻¹ on a 3D point (Table 2 signs);
    * ``reverse``: V X Ṽ, no inverse and no odd-versor sign (Klein's ``m(p)`` and
      ``plane(p)``, ganja's ``a >>> b``);
    * ``antiproduct``: Q ⟇ X ⟇ Q̰ for an antieven Q, −F ⟇ X ⟇ F̰ for an antiodd F (Lengyel),
      computed as lc(±W Y W̃) with W = rc Q, Y = rc X.
    """
    rule = v.alg.rules.sandwich
    if rule == "antiproduct":
        w, y = S.to_versor_domain(v), S.to_versor_domain(x)
        odd = S.parity(w, "sandwich operator")
        res = _sandwich(w, y, involute=False, invert=False)
        return S.from_versor_domain(-res if odd else res)
    odd = S.parity(v, "sandwich operator")
    if rule == "reverse":
        return _sandwich(v, x, involute=False, invert=False)
    return _sandwich(v, x, involute=bool(odd), invert=True)


def _sandwich(v: S.MV, x: S.MV, involute: bool, invert: bool) -> S.MV:
    """V X' V⁻¹ (``invert``) or V X' Ṽ, X' = X̂ when ``involute``; for a unit V both are
    V X' Ṽ, computed by the commutator rewrite when the strategy allows."""
    ctx = v.ctx
    xx = S.involute(x) if involute else x
    strat = ctx.strategy
    if strat.materialize and not _is_input_like(xx):
        xx = materialize(xx, hint="x")
    unit = unit_versor(v)
    if unit and strat.commutator:
        # V X Ṽ = X + (VX - XV) Ṽ = X + V (X Ṽ - Ṽ X): the commutator on either side
        left = strat.commutator != "right"
        comm = S.cp(v, xx) if left else S.cp(xx, S.reverse(v))
        if strat.materialize:
            comm = materialize(comm, hint="c")
        prod = S.gp(comm, S.reverse(v)) if left else S.gp(v, comm)
        res = xx + S.MV(ctx, {m: P.scale(p, 2) for m, p in prod.terms.items()})
    else:
        inv = S.reverse(v) if unit or not invert else S.inverse(v, "sandwich operator")
        res = S.gp(S.gp(v, xx), inv)
    if unit:
        res = S.grade_select(res, xx.grades())
        res.unit = x.unit        # a unit versor moved by a unit versor stays unit
    return res


def divide(a: S.MV, b: S.MV, node: Node | None = None) -> S.MV:
    """A / B = A B⁻¹; a compound divisor is materialized first when the strategy says so.
    An error names the divisor's column (``node``)."""
    if b.ctx.strategy.materialize and not _is_input_like(b):
        b = materialize(b, hint="d")
    if b.ctx.strategy.materialize and not _is_input_like(a):
        a = materialize(a, hint="a")
    try:   # a unit divisor's inverse is its reverse, so a quotient of units is one
        inv = S.reverse(b) if b.unit else S.inverse(b)
    except S.DeriveError as err:
        if node is None:
            raise
        raise ExprError(str(err), node.pos) from None
    return S.gp(a, inv)

