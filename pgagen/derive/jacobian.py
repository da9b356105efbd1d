"""Derive: the derivative forms of the expression language (docs/design.md §4,
docs/jacobians.md) — coefficient Jacobians ``diff(F, X)`` and tangent Jacobians
``dleft(F, M)`` / ``dright(F, M)`` of normalized versors.

Every entry is the directional derivative of one output coefficient of F's derivation,
taken exactly on pgagen's polynomials: a *direction* gives the derivative of each input
coefficient along one column (the unit vector of a coefficient of X for ``diff``; the
coefficients of e_i M or M e_i for the tangent forms, since d/dt exp(t e_i) M = e_i M at
t = 0), and the chain rule runs through the derivation's defined variables (sub-kernels,
reciprocals, square roots, sines, selects), each derivative a defined variable of its own,
so the program keeps the derivation's structure and the kernel search's CSE shares it.
"""

from __future__ import annotations

from dataclasses import dataclass

from pgagen.core import poly as P
from pgagen.core.algebra import Blade
from pgagen.core.kinds import canonical_kind, kind_blades
from pgagen.derive import closed
from pgagen.derive.evaluate import Derivation
from pgagen.symbolic import multivector as S

#: the versor kinds a tangent form takes: exp(δ) M stays in the kind for δ in its bivectors
TANGENT_KINDS = ("even", "rotor", "translator")


class Differentiator:
    """Directional derivatives along one direction (input variable -> its derivative),
    memoized per defined variable; new derivatives are defined variables of ``ctx``."""

    def __init__(self, ctx: S.Context, direction: dict[int, P.Poly]):
        self.ctx, self.direction, self.memo = ctx, direction, {}

    def poly(self, p: P.Poly) -> P.Poly:
        """The derivative of polynomial p: Σ over monomials and their variables of
        c · e · m / v · D(v) (the product rule)."""
        out: P.Poly = {}
        for m, c in p.items():
            for v, e in P.monomial_exponents(m).items():
                dv = self.var(v)
                if dv:
                    rest = m - (1 << (P.BITS * v))
                    P.add_into(out, {rest + k: x for k, x in dv.items()}, c * e)
        return out

    def var(self, i: int) -> P.Poly:
        """The derivative of variable i: its direction for an input coefficient, else the
        chain rule of its definition."""
        var = self.ctx.vars[i]
        if var.op is None:
            return self.direction.get(i, {})
        if i not in self.memo:
            self.memo[i] = self._defined(i, var.op, var.args)
        return self.memo[i]

    def _defined(self, i: int, op: str, args: tuple) -> P.Poly:
        d = [self.poly(a) for a in args]
        if op == "poly":
            return self.ctx.define("poly", d[0], hint="dp")
        if op.startswith("select"):             # the same comparison, derivative branches
            if not d[2] and not d[3]:
                return {}
            return self.ctx.define(op, args[0], args[1], d[2], d[3], hint="ds")
        if not any(d):
            return {}
        return self.ctx.define("poly", self._rule(i, op, args, d), hint="dd")

    def _rule(self, i: int, op: str, args: tuple, d: list[P.Poly]) -> P.Poly:
        """The derivative of v = op(args) from the arguments' derivatives ``d``."""
        v = P.var(i)
        if op == "recip":                          # d(1/a) = -v² da
            return P.mul(P.scale(P.mul(v, v), -1), d[0])
        if op == "div":                            # d(a/b) = (da - v db) / b
            return P.mul(P.add(d[0], P.mul(v, d[1]), -1), self.function("recip", args[1]))
        if op == "sqrt":                           # d√a = da / (2 v)
            return P.scale(P.mul(d[0], self.function("recip", v)), P.normalize_coef("1/2"))
        if op == "sin":
            return P.mul(self.function("cos", args[0]), d[0])
        if op == "cos":
            root = self._root_of(args[0])
            if root is not None:                   # d cos √x = -½ (sin √x / √x) dx
                return self._cos_of_root(args[0], root)
            return P.scale(P.mul(self.function("sin", args[0]), d[0]), -1)
        if op == "acos":                           # -da / √(1 - a²)
            root = self.function("sqrt", P.add(P.const(1), P.mul(args[0], args[0]), -1))
            return P.scale(P.mul(self.function("recip", root), d[0]), -1)
        if op == "atan":
            return P.mul(self.function("recip", P.add(P.const(1), P.mul(args[0], args[0]))),
                         d[0])
        if op == "atan2":                          # (x dy - y dx) / (x² + y²)
            y, x = args
            num = P.add(P.mul(x, d[0]), P.mul(y, d[1]), -1)
            return P.mul(num, self.function("recip", P.add(P.mul(x, x), P.mul(y, y))))
        raise S.DeriveError(f"no derivative of '{op}' (the derivation of F uses it)")

    def _root_of(self, a: P.Poly) -> P.Poly | None:
        """x where ``a`` is the variable √x (its derivative is singular at x = 0)."""
        if len(a) == 1:
            (m, c), = a.items()
            i = P.single_var(m)
            if c == 1 and i is not None and self.ctx.vars[i].op == "sqrt":
                return self.ctx.vars[i].args[0]
        return None

    def _cos_of_root(self, alpha: P.Poly, x: P.Poly) -> P.Poly:
        """d cos α for α = √x: -½ (sin α / α) dx, below x = SERIES_EPS by the series of
        sin α / α; one select of exp's own comparison, so its branches join exp's If."""
        dx, half = self.poly(x), P.normalize_coef("-1/2")
        ratio = (self.function("sin", alpha), alpha)
        sinc = next((P.var(j) for j, v in enumerate(self.ctx.vars)
                     if v.op == "div" and v.args == ratio), None)
        if sinc is None:
            sinc = self.ctx.define("div", *ratio, hint="df")
        return self.ctx.define("select<", x, P.const(closed.SERIES_EPS),
                               P.scale(P.mul(_horner_series(x, closed.SIN_OVER), dx), half),
                               P.scale(P.mul(sinc, dx), half), hint="ds")

    def function(self, op: str, arg: P.Poly) -> P.Poly:
        """The variable op(arg): the derivation's own where it has one, else a new one."""
        for j, var in enumerate(self.ctx.vars):
            if var.op == op and var.args == (arg,):
                return P.var(j)
        return self.ctx.define(op, arg, hint="df")


def _horner_series(x: P.Poly, coefs: list) -> P.Poly:
    """Σ coefs[i] xⁱ, summed from the highest power down."""
    out: P.Poly = {}
    for c in reversed(coefs):
        out = P.add(P.mul(out, x), P.const(c))
    return out


@dataclass
class Jacobian:
    """A derivative form of a derivation: its rows (F's output blades), its columns (X's
    coefficients, or the bivector blades of δ) and the entries, row-major."""

    value: Derivation
    form: str                        # "diff", "dleft" or "dright"
    wrt: str                         # the input X or M
    rows: list[Blade]
    cols: list[str]
    entries: list[list[P.Poly]]
    directions: list[dict[int, P.Poly]]   # per column: input variable -> its derivative


def jacobian(d: Derivation, form: str, wrt: str, rows: list[Blade]) -> Jacobian:
    """The Jacobian of ``d``'s result on the output blades ``rows`` (docs/jacobians.md);
    ``form`` "coefficients" is ``diff`` of the derived polynomials even in a normalized
    input's coefficients (the chain rule's first factor, never a kernel of its own)."""
    ctx = d.ctx
    inp = ctx.inputs.get(wrt)
    if inp is None:
        raise ValueError(f"{form}: '{wrt}' is not an input of the expression "
                         f"(declare it with --in {wrt}:KIND)")
    if form in ("diff", "coefficients"):
        if wrt in ctx.normalized and form == "diff":
            raise ValueError(f"diff: {wrt} is normalized, and its coefficients cannot move "
                             f"on their own; use dleft(F, {wrt}) or dright(F, {wrt})")
        cols, directions = _coefficient_directions(ctx, wrt)
    else:
        cols, directions = _tangent_directions(ctx, form, wrt)
    values = [P.scale(d.result.terms.get(b.mask, {}), b.sign) for b in rows]
    columns = []
    for direction in directions:
        diff = Differentiator(ctx, direction)
        columns.append([diff.poly(p) for p in values])
    entries = [[columns[c][r] for c in range(len(cols))] for r in range(len(rows))]
    return Jacobian(d, form, wrt, rows, cols, entries, directions)


def _input_vars(ctx: S.Context, name: str) -> dict[str, int]:
    """Blade name -> variable index of an input's coefficients."""
    return {v.blade: i for i, v in enumerate(ctx.vars) if v.input == name}


def _coefficient_directions(ctx: S.Context, name: str) -> tuple[list[str], list[dict]]:
    """One unit direction per coefficient X reads (a unit point's weight is no variable)."""
    index = _input_vars(ctx, name)
    cols = list(ctx.inputs[name].blades)
    return cols, [{index[b]: P.const(1)} for b in cols]


def _tangent_directions(ctx: S.Context, form: str,
                        name: str) -> tuple[list[str], list[dict]]:
    """Per bivector blade e_i of M's kind, the direction of M's coefficients along e_i M
    (dleft) or M e_i (dright)."""
    inp = ctx.inputs[name]
    if name not in ctx.normalized or canonical_kind(inp.kind) not in TANGENT_KINDS:
        raise ValueError(f"{form}: {name} must be a normalized motor, rotor or translator "
                         f"(--in {name}:motor --assume {name}:normalized)")
    if ctx.alg.rules.anti:
        raise ValueError(f"{form}: tangent Jacobians are not implemented for profile "
                         f"{ctx.alg.profile}")
    alg, index = ctx.alg, _input_vars(ctx, name)
    m = S.MV(ctx, {alg.by_name[b].mask: P.scale(P.var(i), alg.by_name[b].sign)
                   for b, i in index.items()})
    bivectors = [b for b in kind_blades(alg, inp.kind) if b.grade == 2]
    directions = []
    for b in bivectors:
        e = S.MV(ctx, {b.mask: P.const(b.sign)})
        t = S.gp(e, m) if form == "dleft" else S.gp(m, e)
        directions.append({i: P.scale(t.terms.get(alg.by_name[bl].mask, {}),
                                      alg.by_name[bl].sign) for bl, i in index.items()})
    return [b.name for b in bivectors], directions
