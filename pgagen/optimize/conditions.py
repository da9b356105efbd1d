"""Optimize: the text of a branch's comparison in the user's terms (docs/design.md §6, §11).

A special path is taken when its comparison holds; KERNELS.md, the manifest's ``paths`` and
the kernel comments name it.  The comparison's operands are printed in field names of the
inputs (``B.e23``, ``M.s``), with every derived value and shared subexpression written out
by its definition, so ``_d6 < 0.01`` reads ``B.e23*B.e23 + B.e31*B.e31 + B.e12*B.e12 < 0.01``.
This is the one printing of branch conditions: every kernel with a branch, in any dimension,
gets it.
"""

from __future__ import annotations

from pgagen.core.kinds import field_name
from pgagen.optimize import ir

#: binding strength of each printed form: a sum, a negation, a product or quotient, an atom
_SUM, _NEG, _PRODUCT, _ATOM = 1, 2, 3, 4


class ConditionText(ir.Visitor):
    """(text, binding strength) of a node in field names, definitions written out."""

    def __init__(self, prog):
        self.prog = prog
        self.defs = dict(prog.defs)

    def text(self, node: ir.Node, need: int = _SUM) -> str:
        """The node's text, parenthesized where it binds less tightly than ``need``."""
        text, strength = self.visit(node)
        return f"({text})" if strength < need else text

    def visit_Var(self, node):
        """An input's field, or a derived value's definition."""
        v = self.prog.ctx.vars[node.index]
        if v.label:                     # a derived quantity its closed form named
            return v.label, _SUM
        if v.input:
            return f"{v.input}.{field_name(v.blade)}", _ATOM
        return self.visit(self.defs[node.index])

    def visit_Temp(self, node):
        """A shared subexpression, written out."""
        return self.visit(self.prog.temps[node.index])

    def visit_Const(self, node):
        """A number."""
        return repr(float(node.value)), _ATOM if node.value >= 0 else _NEG

    def visit_Mul(self, node):
        """A product."""
        return f"{self.text(node.a, _PRODUCT)}*{self.text(node.b, _ATOM)}", _PRODUCT

    def visit_Scale(self, node):
        """A product with a constant."""
        return f"{float(node.q)!r}*{self.text(node.a, _ATOM)}", _PRODUCT

    def visit_Div(self, node):
        """A quotient."""
        return f"{self.text(node.a, _PRODUCT)}/{self.text(node.b, _ATOM)}", _PRODUCT

    def visit_Neg(self, node):
        """A negation."""
        return f"-{self.text(node.a, _PRODUCT)}", _NEG

    def visit_Sum(self, node):
        """A sum of signed terms."""
        parts = []
        for i, (sign, term) in enumerate(node.terms):
            text = self.text(term, _NEG if i == 0 and sign > 0 else _PRODUCT)
            parts.append(text if i == 0 and sign > 0 else
                         f"-{text}" if i == 0 else f"{'+' if sign > 0 else '-'} {text}")
        return " ".join(parts), _SUM

    def visit_Call(self, node):
        """A function call."""
        return f"{node.name}({', '.join(self.text(a) for a in node.args)})", _ATOM

    def visit_Select(self, node):
        """A guarded choice, as a conditional expression."""
        return (f"({self.text(node.then)} if {self.text(node.lhs)} {node.op} "
                f"{self.text(node.rhs)} else {self.text(node.other)})"), _ATOM


def describe_condition(prog, cond: ir.Compare) -> str:
    """A branch's comparison in field names: 'M.s < 0.0',
    'B.e23*B.e23 + B.e31*B.e31 + B.e12*B.e12 < 0.01' (``prog``: the kernel's program); an
    operand whose definition is longer than :data:`MAX_TEXT` is named by the fields it is
    computed from: '(a value of t.s, M.s, M.e23) < 0.01'."""
    printer = ConditionText(prog)
    return f"{_operand(printer, cond.lhs)} {cond.op} {_operand(printer, cond.rhs)}"


#: the longest operand written out in full
MAX_TEXT = 80


def _operand(printer: ConditionText, node: ir.Node) -> str:
    text = printer.text(node)
    if len(text) <= MAX_TEXT:
        return text
    return f"(a value of {', '.join(_fields(printer, node))})"


def _fields(printer: ConditionText, node: ir.Node) -> list[str]:
    """The input fields a node is computed from, in order of first use."""
    seen: dict[str, None] = {}
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, ir.Var):
            v = printer.prog.ctx.vars[n.index]
            if v.input:
                seen.setdefault(f"{v.input}.{field_name(v.blade)}")
            else:
                stack.append(printer.defs[n.index])
        elif isinstance(n, ir.Temp):
            stack.append(printer.prog.temps[n.index])
        else:
            stack.extend(reversed(n.children()))
    return list(seen)
