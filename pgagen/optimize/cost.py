"""Optimize: THE operation counter (docs/design.md §6), the one cost model and the ops formatter.

The counter counts what the emitted code executes: every statement outside a branch, and
for each :class:`~pgagen.optimize.ir.If` its comparison plus the block of the path counted
(the general path takes every ``other`` block; :func:`path_ops` gives the special paths).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from pgagen.core import poly as P
from pgagen.optimize import ir

#: the keys every ops dict starts with, in this order
MAIN_KEYS = ("mul", "add", "neg", "div", "sqrt")


class _Count(ir.Visitor):
    """Adds the operations of one expression (temporaries are counted where defined)."""

    def __init__(self, acc: Counter):
        self.acc = acc

    def visit_Var(self, node):
        pass

    visit_Temp = visit_Const = visit_Var

    def visit_Mul(self, node):
        self.acc["mul"] += 1
        self._children(node)

    visit_Scale = visit_Mul

    def visit_Div(self, node):
        self.acc["div"] += 1
        self._children(node)

    def visit_Neg(self, node):
        self.acc["neg"] += 1
        self._children(node)

    def visit_Sum(self, node):
        self.acc["add"] += len(node.terms) - 1
        if node.terms and node.terms[0][0] < 0:
            self.acc["neg"] += 1
        self._children(node)

    def visit_Call(self, node):
        self.acc[node.name] += 1
        self._children(node)

    def visit_Select(self, node):
        # an expression select (only before structuring): comparison + general branch
        self.acc["select"] += 1
        for ch in (node.lhs, node.rhs, node.other):
            self.visit(ch)

    def _children(self, node):
        for ch in node.children():
            self.visit(ch)


def expr_ops(node: ir.Node, acc: Counter | None = None) -> Counter:
    """Operations of one expression."""
    acc = Counter() if acc is None else acc
    _Count(acc).visit(node)
    return acc


def block_ops(block: list, acc: Counter | None = None, special: int | None = None) -> Counter:
    """Operations a block executes on one path: each If counts its comparison
    (``select``) and its ``other`` block, except the If numbered ``special`` (in
    :func:`ir.statements` order of the top-level Ifs) which counts its ``then`` block."""
    acc = Counter() if acc is None else acc
    n_if = 0
    for st in block:
        if isinstance(st, ir.Let):
            expr_ops(st.expr, acc)
        else:
            acc["select"] += 1
            expr_ops(st.cond.lhs, acc)
            expr_ops(st.cond.rhs, acc)
            block_ops(st.then if n_if == special else st.other, acc)
            n_if += 1
    return acc


def ordered(acc: Counter) -> dict[str, int]:
    """An ops dict: the main keys first (zeros kept), then other calls by name."""
    out = {k: acc.get(k, 0) for k in MAIN_KEYS}
    for k, v in sorted(acc.items()):
        if k not in out and v:
            out[k] = v
    return out


def path_ops(block: list) -> list[dict[str, int]]:
    """Per top-level If (in order), the ops of the path that takes its special branch."""
    n = sum(isinstance(st, ir.If) for st in block)
    return [ordered(block_ops(block, special=i)) for i in range(n)]


@dataclass(frozen=True)
class CostModel:
    """Weights that turn an ops dict into one number to minimize (docs/design.md §6): a division
    or square root costs as much as ``div``/``sqrt`` multiplications, any other call
    (sin, cos, acos, atan2 …) ``call``; ties are broken by fewer mul, then fewer add."""

    mul: int = 1
    add: int = 1
    neg: int = 1
    div: int = 8
    sqrt: int = 8
    call: int = 16
    select: int = 16

    def total(self, ops: dict[str, int]) -> int:
        """The weighted sum of an ops dict."""
        weights = {"mul": self.mul, "add": self.add, "neg": self.neg, "div": self.div,
                   "sqrt": self.sqrt, "select": self.select}
        return sum(v * weights.get(k, self.call) for k, v in ops.items())

    def key(self, ops: dict[str, int]) -> tuple:
        """Sort key of a program's ops: weighted total, then mul, then add."""
        return (self.total(ops), ops.get("mul", 0), ops.get("add", 0))

    def expr_key(self, ops: dict[str, int]) -> tuple:
        """Sort key of one polynomial's shaping (arithmetic only): mul+add+neg, then mul."""
        return (ops.get("mul", 0) + ops.get("add", 0) + ops.get("neg", 0), ops.get("mul", 0))

    def term(self, monomial: int, coefficient) -> int:
        """Multiplications of one flat term c · m (a ±1 coefficient is free)."""
        deg = P.degree(monomial)
        return (deg - 1 + (abs(coefficient) != 1)) * self.mul if deg else 0


#: the cost model every search uses
MODEL = CostModel()


def format_ops(ops: dict[str, int]) -> str:
    """'21/18' (mul/add), other nonzero keys after it: '17/8 (2 div, 1 sqrt, 1 cos)'."""
    main = f"{ops.get('mul', 0)}/{ops.get('add', 0)}"
    extra = [f"{v} {k}" for k, v in ops.items() if k not in ("mul", "add") and v]
    return main + (f" ({', '.join(extra)})" if extra else "")


def ops_text(ops: dict[str, int]) -> str:
    """'17 mul, 8 add, 2 div' (nonzero keys in order)."""
    return ", ".join(f"{v} {k}" for k, v in ops.items() if v)
