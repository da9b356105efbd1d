"""Derive: evaluate a parsed expression on symbolic multivectors (pipeline stage 2).

``derive(text, dim, inputs, assumptions, strategy)`` parses the expression, creates one
symbol per input coefficient (a ``unit`` point's weight is the constant 1), and walks the tree
calling :mod:`pgagen.symbolic.multivector`; sandwiches and divisions go through :mod:`pgagen.simplify.sandwich`,
which applies the repeated-factor rewrites the strategy allows.
"""

from __future__ import annotations

from dataclasses import dataclass

from pgagen.core import ops
from pgagen.core import poly as P
from pgagen.core.kinds import check_kind
from pgagen.core.profiles import algebra
from pgagen.derive import closed
from pgagen.derive.assumptions import assumption_warnings, chain_warnings, check_normalizable
from pgagen.frontend.expr import FunctionCall, ExprError, Name, Node, Number, parse, to_text
from pgagen.frontend.spec import check_expression_names
from pgagen.simplify import sandwich as simplify
from pgagen.symbolic import multivector as S

ASSUMPTIONS = ("normalized", "unit")

#: results evaluated as sub-kernels under Strategy(materialize=True) (the registry's flag)
SUBKERNELS = ops.names_where(subkernel=True)


@dataclass
class Derivation:
    """A derived expression: its context, its symbolic result and its tree."""

    ctx: S.Context
    result: S.MV
    tree: Node
    reduced_terms: dict | None = None     # result reduced modulo the ideal (kernel.py)
    warnings: tuple[str, ...] = ()        # one line each: assumptions, operator chains


def parse_inputs(specs: list[str]) -> list[tuple[str, str]]:
    """'M:motor' strings -> [(name, kind)], ValueError with a one-line message if bad."""
    out = []
    for s in specs:
        name, sep, kind = s.partition(":")
        if not sep or not name.isidentifier() or not kind:
            raise ValueError(f"bad input '{s}': expected NAME:KIND, e.g. M:motor")
        if name in (n for n, _ in out):
            raise ValueError(f"input '{name}' is declared twice")
        out.append((name, kind))
    return out


def parse_assumptions(specs: list[str]) -> list[tuple[str, str]]:
    """'M:normalized' strings -> [(name, what)], ValueError with a one-line message if bad."""
    out = []
    for s in specs:
        name, sep, what = s.partition(":")
        if not sep or what not in ASSUMPTIONS:
            raise ValueError(f"bad assumption '{s}': expected NAME:normalized or NAME:unit")
        out.append((name, what))
    return out


def derive(text: str | Node, dim: int, inputs: list[tuple[str, str]],
           assumptions: list[tuple[str, str]] = (), strategy: S.Strategy | None = None,
           profile: str = "dorst-dekeninck-2022") -> Derivation:
    """Derive an expression symbolically in dimension ``dim`` (docs/design.md §4): inputs typed by
    kind, assumptions applied, ExprError with the column on failure."""
    tree = parse(text) if isinstance(text, str) else text
    alg = algebra(dim, profile)
    ctx = S.Context(alg, strategy=strategy or S.Strategy(), reducer=simplify.reduce_poly)
    declared = dict(inputs)
    for name, what in assumptions:
        if name not in declared:
            raise ValueError(f"assumption on undeclared input '{name}'")
    env: dict[str, S.MV] = {}
    for name, kind in inputs:
        check_kind(kind, dim, f" for input {name}")
        ass = [w for n, w in assumptions if n == name]
        env[name] = ctx.add_input(name, kind, ass)
        if "normalized" in ass:
            check_normalizable(env[name], name, kind)
    check_expression_names(tree, list(env), dim, profile)
    warned = assumption_warnings(tree, inputs, assumptions, dim) + chain_warnings(tree)
    return Derivation(ctx, evaluate(tree, env, ctx), tree, warnings=tuple(warned))


def evaluate(node: Node, env: dict[str, S.MV], ctx: S.Context) -> S.MV:
    """Walk the tree; errors carry the column of the failing operation."""
    if isinstance(node, FunctionCall):      # identical subexpressions are derived once
        key = to_text(node)
        if key in ctx.memo:
            return ctx.memo[key]
        out = _evaluate(node, env, ctx)
        if ctx.strategy.materialize and node.func in SUBKERNELS:
            # a sub-kernel: its coefficients are variables
            out = simplify.materialize(out, hint="m")
        ctx.memo[key] = out
        return out
    return _evaluate(node, env, ctx)


def _evaluate(node: Node, env: dict[str, S.MV], ctx: S.Context) -> S.MV:
    if isinstance(node, Name):
        if node.id in env:
            return env[node.id]
        blade = ctx.alg.by_name.get(node.id)       # a basis blade literal, e.g. e021
        return S.MV(ctx, {blade.mask: P.const(blade.sign)})
    if isinstance(node, Number):
        return S.MV.scalar(ctx, node.value)
    f = node.func
    if f == "grade":
        return S.grade(evaluate(node.args[0], env, ctx), int(node.args[1].value))
    args = [evaluate(a, env, ctx) for a in node.args]
    if ctx.alg.rules.anti and not ops.BY_NAME[f].anti \
            and not (f == "sqrt" and args[0].is_scalar()):
        raise ExprError(f"'{f}' is not available in profile {ctx.alg.profile} (Lengyel's "
                        f"antiproduct forms of it are not implemented)", node.pos)
    try:
        out = _apply(ops.BY_NAME[f], node, args, ctx)
    except S.DeriveError as err:
        raise ExprError(str(err), node.pos) from None
    if out is not None:
        return out
    raise ExprError(f"function '{f}' is not supported", node.pos)


def _apply(op: ops.Op, node: FunctionCall, args: list[S.MV], ctx: S.Context) -> S.MV | None:
    """The registry entry's derive rule on the evaluated arguments (None: not defined on
    these arguments, e.g. cos of a non-scalar)."""
    rule = op.derive
    if rule == "direct":
        return _symbolic(op.symbolic)(*args)
    if rule == "divide":
        return simplify.divide(args[0], args[1], node.args[1])
    if rule == "inverse":
        return simplify.divide(S.MV.scalar(ctx, 1), args[0], node.args[0])
    if rule == "sandwich":
        return simplify.sandwich(args[0], args[1])
    if rule == "proj" and ctx.alg.rules.projection == "klein":
        return _klein_proj(args[0], args[1])
    if rule in ("proj", "rej"):
        return _project(rule, args[0], args[1], node.args[1], simplify.divide)
    if rule in ("scalar", "closed_or_scalar") and args[0].is_scalar():
        return S.MV(ctx, {0: S.scalar_function(ctx, op.name, args[0].scalar_part())})
    if rule in ("closed", "closed_or_scalar"):
        return getattr(closed, op.symbolic)(*args)
    return None


def _symbolic(hook: str):
    """The symbolic stage's function named by a registry hook (``MV.__add__``: a method)."""
    obj = S
    for part in hook.split("."):
        obj = getattr(obj, part)
    return obj


def _project(f: str, x: S.MV, a: S.MV, a_node, divide) -> S.MV:
    """proj(X, A) = (X·A)/A and rej(X, A) = (X∧A)/A (eq. 59, 61), except where grade X >
    grade A: the left contraction X·A vanishes there and the guided tour's Table 2 uses
    A⁻¹(A·X) and A⁻¹(A∧X) (section 5.4: a point onto a plane gives its foot point)."""
    product = S.lc if f == "proj" else S.wedge
    gx, ga = x.grades(), a.grades()
    if gx and ga and min(gx) > max(ga):
        return S.gp(divide(S.MV.scalar(x.ctx, 1), a, a_node), product(a, x))
    return divide(product(x, a), a, a_node)


def _klein_proj(x: S.MV, a: S.MV) -> S.MV:
    """Klein's projection of x onto a (public/klein/projection.hpp), no division:
    (x | a) | a when grade(x) < grade(a), (x | a) ∧ a when grade(x) > grade(a), with |
    Klein's symmetric inner product."""
    gx, ga = x.grades(), a.grades()
    if len(gx) != 1 or len(ga) != 1 or gx == ga:
        raise S.DeriveError("Klein's proj(X, A) needs X and A of single, different grades")
    inner = S.sym_inner(x, a)
    return S.sym_inner(inner, a) if min(gx) < min(ga) else S.wedge(inner, a)
