"""Frontend stage: the expression language (docs/design.md §4), parsed with ``ast`` against the
operation registry's whitelist (:mod:`pgagen.core.ops`); never eval.

The parser turns text such as ``M >> P`` or ``(L | P) / P`` into a small tree of
:class:`Name`, :class:`Number` and :class:`Call` nodes.  Every operator becomes a
:class:`Call` with a canonical function name, so later stages see only one form:

==========  ============================================================
operator    canonical call
==========  ============================================================
``a * b``   ``gp(a, b)``          geometric product
``a ^ b``   ``wedge(a, b)``       outer product = meet
``a & b``   ``join(a, b)``        regressive product (eq. 133)
``a | b``   ``lc(a, b)``          left contraction (guided tour §5.4)
``a / b``   ``div(a, b)``         right division a b⁻¹
``a >> b``  ``sandwich(a, b)``    versor sandwich (eq. 76-77)
``~a``      ``reverse(a)``
``-a``      ``neg(a)``
``a + b``   ``add(a, b)``
``a - b``   ``sub(a, b)``
==========  ============================================================

Precedence is Python's: ``~`` and unary ``-`` bind first, then ``* /``, then ``+ -``, then
``>>``, ``&``, ``^``, ``|``; so ``a + b ^ c`` is ``(a + b) ^ c``.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from fractions import Fraction

from pgagen.core import ops


class ExprError(ValueError):
    """A bad expression; ``pos`` is the 1-based column where the problem starts."""

    def __init__(self, message: str, pos: int | None = None):
        self.message = message
        self.pos = pos
        super().__init__(message if pos is None else f"{message} (at column {pos})")


@dataclass(frozen=True)
class Name:
    """An input name or a basis blade literal."""

    id: str
    pos: int = 0


@dataclass(frozen=True)
class Number:
    """A numeric literal (exact)."""

    value: Fraction
    pos: int = 0


@dataclass(frozen=True)
class Call:
    """An operation of the registry on its arguments (every operator becomes one)."""

    func: str
    args: tuple["Node", ...]
    pos: int = 0


Node = Name | Number | Call

#: function name -> (min args, max args), from the operation registry (pgagen.core.ops)
FUNCTIONS: dict[str, tuple[int, int]] = {op.name: op.arity for op in ops.OPS}
#: alias -> canonical name (bulk_norm / weight_norm / antiwedge: Lengyel's names, valid
#: in every profile)
ALIASES = dict(ops.ALIASES)

#: the Python syntax of each operator symbol of the registry
_AST_BINARY = {"*": ast.Mult, "^": ast.BitXor, "&": ast.BitAnd, "|": ast.BitOr, "/": ast.Div,
               ">>": ast.RShift, "+": ast.Add, "-": ast.Sub}
_AST_UNARY = {"~": ast.Invert, "-": ast.USub}
_BINOPS = {_AST_BINARY[sym]: name for sym, name in ops.operators(2).items()}
_UNARY = {_AST_UNARY[sym]: name for sym, name in ops.operators(1).items()}


def parse(text: str) -> Node:
    """Parse an expression into a tree of Name / Number / Call nodes.

    Raises :class:`ExprError` with the column of the offending token for anything outside
    the whitelist (attribute access, subscripts, unknown functions, keywords, wrong arity).
    """
    if not text or not text.strip():
        raise ExprError("empty expression", 1)
    if "\n" in text.strip() or "\r" in text.strip():
        raise ExprError("an expression is a single line", text.index(text.strip()[0]) + 1)
    lead = len(text) - len(text.lstrip())
    body = text.strip()
    try:
        tree = ast.parse(body, mode="eval")
    except SyntaxError as err:
        col = err.offset or len(body) + 1
        raise ExprError(f"syntax error: {err.msg}", lead + min(col, len(body) + 1)) from None
    _Columns.set(body, lead)
    return _convert(tree.body, body)


class _Columns:
    """Maps ast's UTF-8 byte offsets of the stripped text to 1-based character columns."""

    encoded = b""
    lead = 0

    @classmethod
    def set(cls, body: str, lead: int) -> None:
        cls.encoded, cls.lead = body.encode("utf-8"), lead

    @classmethod
    def column(cls, byte_offset: int) -> int:
        return cls.lead + len(cls.encoded[:byte_offset].decode("utf-8", "ignore")) + 1


def _pos(node: ast.AST) -> int:
    return _Columns.column(getattr(node, "col_offset", 0))


def _convert(node: ast.AST, text: str) -> Node:
    if isinstance(node, ast.BinOp):
        op = _BINOPS.get(type(node.op))
        if op is None:
            raise ExprError(f"operator {type(node.op).__name__} is not allowed", _pos(node))
        return Call(op, (_convert(node.left, text), _convert(node.right, text)), _pos(node))
    if isinstance(node, ast.UnaryOp):
        if isinstance(node.op, ast.UAdd):
            return _convert(node.operand, text)
        op = _UNARY.get(type(node.op))
        if op is None:
            raise ExprError(f"operator {type(node.op).__name__} is not allowed", _pos(node))
        inner = _convert(node.operand, text)
        if op == "neg" and isinstance(inner, Number):
            return Number(-inner.value, _pos(node))
        return Call(op, (inner,), _pos(node))
    if isinstance(node, ast.Name):
        return Name(node.id, _pos(node))
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise ExprError(f"constant {node.value!r} is not a number", _pos(node))
        return Number(Fraction(str(node.value)) if isinstance(node.value, float)
                      else Fraction(node.value), _pos(node))
    if isinstance(node, ast.Call):
        if not isinstance(node.func, ast.Name):
            raise ExprError("only plain function names may be called", _pos(node))
        if node.keywords:
            raise ExprError("keyword arguments are not allowed", _pos(node))
        name = ALIASES.get(node.func.id, node.func.id)
        if name not in FUNCTIONS:
            raise ExprError(f"unknown function '{node.func.id}'", _pos(node))
        lo, hi = FUNCTIONS[name]
        if not lo <= len(node.args) <= hi:
            want = str(lo) if lo == hi else f"{lo}-{hi}"
            raise ExprError(f"'{node.func.id}' takes {want} argument(s), got {len(node.args)}",
                            _pos(node))
        args = tuple(_convert(a, text) for a in node.args)
        if name == "grade" and not (isinstance(args[1], Number)
                                    and args[1].value.denominator == 1):
            raise ExprError("grade(x, k) needs an integer k", args[1].pos)
        return Call(name, args, _pos(node))
    if isinstance(node, ast.Attribute):
        raise ExprError("attribute access is not allowed", _pos(node))
    if isinstance(node, ast.Subscript):
        raise ExprError("subscripts are not allowed", _pos(node))
    raise ExprError(f"'{ast.get_source_segment(text, node) or type(node).__name__}' "
                    "is not allowed in an expression", _pos(node))


def names(node: Node) -> list[str]:
    """The input names an expression uses, in order of first appearance."""
    seen: list[str] = []

    def walk(n: Node) -> None:
        if isinstance(n, Name):
            if n.id not in seen:
                seen.append(n.id)
        elif isinstance(n, Call):
            for a in n.args:
                walk(a)

    walk(node)
    return seen


def to_text(node: Node) -> str:
    """A canonical, fully parenthesized function-call form (used in manifests and errors)."""
    if isinstance(node, Name):
        return node.id
    if isinstance(node, Number):
        v = node.value
        return str(v.numerator) if v.denominator == 1 else f"({v.numerator}/{v.denominator})"
    return f"{node.func}({', '.join(to_text(a) for a in node.args)})"
