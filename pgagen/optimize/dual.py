"""Optimize: the counts a derivative kernel is measured against (docs/jacobians.md) —
forward-mode dual numbers on the value kernel's program, and the chain rule through the
matrix form.

Dual numbers: every value of the value kernel's structured program (docs/design.md §11)
carries one tangent per Jacobian column, and each statement gets its tangent statements
by the rules of forward-mode differentiation (d(ab) = da b + a db, d(a/b) = (da − v db)/b
with one reciprocal, d√a = da/(2√a), d sin a = cos a da, …).  Tangents are tracked
structurally: zero (never computed), unit (a column direction ±1: multiplying by it is
free) or general; the count is the value program's own ops plus the tangent statements', counted like any
program (mul, add, neg, div, calls), the general path of each branch.
"""

from __future__ import annotations

from collections import Counter

from pgagen.core import poly as P
from pgagen.optimize import cost, ir

ZERO, UNIT, GENERAL = 0, 1, 2


class DualCount(ir.Visitor):
    """The tangent states of one expression, adding the tangent operations to ``acc``;
    ``env`` maps statement targets to their tangent states (tuples, one per column)."""

    def __init__(self, env: dict, n: int, acc: Counter):
        self.env, self.n, self.acc = env, n, acc

    def zeros(self) -> tuple:
        """No tangent."""
        return (ZERO,) * self.n

    def visit_Var(self, node):
        """An input coefficient's direction or a definition's tangent."""
        return self.env.get(("v", node.index), self.zeros())

    def visit_Temp(self, node):
        """A temporary's tangent."""
        return self.env[("t", node.index)]

    def visit_Const(self, node):
        """No tangent."""
        return self.zeros()

    def _times(self, states, free: bool = False) -> tuple:
        """The tangents times a value: a mul per general tangent (a unit is a copy)."""
        self.acc["mul"] += sum(s == GENERAL for s in states) if not free else 0
        return tuple(GENERAL if s else ZERO for s in states)

    def _plus(self, *parts) -> tuple:
        out = []
        for col in zip(*parts):
            k = sum(s != ZERO for s in col)
            self.acc["add"] += max(k - 1, 0)
            out.append(ZERO if k == 0 else (max(col) if k == 1 else GENERAL))
        return tuple(out)

    def visit_Mul(self, node):
        """d(ab) = da b + a db."""
        return self._plus(self._times(self.visit(node.a)), self._times(self.visit(node.b)))

    def visit_Scale(self, node):
        """d(qa) = q da."""
        return self._times(self.visit(node.a))

    def visit_Neg(self, node):
        """d(-a) = -da (a neg per general tangent)."""
        t = self.visit(node.a)
        self.acc["neg"] += sum(s == GENERAL for s in t)
        return t

    def visit_Sum(self, node):
        """The signed sum of the tangents."""
        return self._plus(*[self.visit(t) for _, t in node.terms])

    def visit_Div(self, node):
        """d(a/b) = (da − v db) · (1/b): one reciprocal, then per column."""
        ta, tb = self.visit(node.a), self.visit(node.b)
        return self._scaled(self._plus(ta, self._times(tb)))

    def _scaled(self, t, extra: dict | None = None) -> tuple:
        """t times a factor computed once (a reciprocal unless ``extra`` says otherwise)."""
        if any(t):
            self.acc.update(extra or {"div": 1})
        return self._times(t)

    def visit_Call(self, node):
        """The derivative of a known function of one argument (atan2: of two)."""
        ts = [self.visit(a) for a in node.args]
        once = {"sqrt": {"div": 1}, "sin": {"cos": 1}, "cos": {"sin": 1},
                "acos": {"mul": 1, "add": 1, "sqrt": 1, "div": 1},
                "atan": {"mul": 1, "add": 1, "div": 1}, "abs": {"select": 1},
                "atan2": {"mul": 2, "add": 1, "div": 1}}[node.name]
        if node.name == "atan2":
            return self._scaled(self._plus(self._times(ts[0]), self._times(ts[1])), once)
        return self._scaled(ts[0], once)


def dual_ops(value, directions: list[dict[int, P.Poly]]) -> dict[str, int]:
    """The ops of forward-mode dual numbers on ``value``'s program (a compiled
    :class:`pgagen.optimize.kernel.Kernel`) with one tangent per column direction: the
    value's own ops (dual numbers always compute the value) and the tangent statements'."""
    env: dict = {}
    for i in {i for s in directions for i in s}:
        env[("v", i)] = tuple(_direction_state(s.get(i, {})) for s in directions)
    acc = Counter(value.ops)
    _block(value.program.body, env, len(directions), acc)
    return cost.ordered(acc)


def _direction_state(p: P.Poly) -> int:
    if not p:
        return ZERO
    return UNIT if P.is_const(p) and abs(P.const_value(p)) == 1 else GENERAL


def _key(target) -> tuple:
    if isinstance(target, ir.Temp):
        return ("t", target.index)
    if isinstance(target, ir.Var):
        return ("v", target.index)
    return ("o", target)


def _block(block: list, env: dict, n: int, acc: Counter) -> None:
    """Tangent statements of a block (each If: its general block, as counted)."""
    for st in block:
        if isinstance(st, ir.Let):
            env[_key(st.target)] = DualCount(env, n, acc).visit(st.expr)
        else:
            _block(st.other, env, n, acc)


def chain_product_ops(factor: list[list[P.Poly]], basis: list[dict[int, P.Poly]],
                      order: list[int]) -> dict[str, int]:
    """The ops of the matrix product A · T entry by entry over the nonzeros: A's entries
    ``factor`` (rows × coefficients, in the variable order ``order``), T's column c the
    direction ``basis[c]`` (a unit entry ±1 costs no mul)."""
    acc = Counter()
    for row in factor:
        for direction in basis:
            terms = [(a, direction[v]) for a, v in zip(row, order) if a and direction.get(v)]
            acc["mul"] += sum(_direction_state(t) == GENERAL for _, t in terms)
            acc["add"] += max(len(terms) - 1, 0)
    return cost.ordered(acc)
