"""Frontend stage: the expression language (docs/design.md §4), parsed with ``ast`` against the
operation registry's whitelist (:mod:`pgagen.core.ops`); never eval.

The parser turns text such as ``M >> P`` or ``(L | P) / P`` into a small tree of
:class:`Name`, :class:`Number` and :class:`FunctionCall` nodes.  Every operator becomes a
:class:`FunctionCall` with a canonical function name, so later stages see only one form:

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

The text is one line of :data:`ALPHABET` (ASCII letters, digits, ``_ . ( ) ,``, blanks and
the operator symbols): a comment, a quote, a backslash, a control or non-ASCII character is
refused at its column before Python's parser sees the text.  Outputs never carry the
client's text: :func:`unparse` prints a tree back in canonical form (minimal parentheses),
and ``parse(unparse(t)) == t``.

A derivative kernel (docs/design.md §4, docs/jacobians.md) is one of the forms of
:data:`DERIVATIVES` around the whole expression: ``diff(F, X)`` (the coefficient Jacobian of
F with respect to input X), ``dleft(F, M)`` / ``dright(F, M)`` (the tangent Jacobians of F
with M replaced by exp(δ) M / M exp(δ), at δ = 0), optionally wrapped in ``withvalue(...)``
(the value of F and the Jacobian from one program).  They are not operations on values: they
may stand only at the root, and their second argument is a plain input name.
"""

from __future__ import annotations

import ast
import math
import string
from dataclasses import dataclass
from fractions import Fraction

from pgagen.core import ops
from pgagen.frontend.problems import did_you_mean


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
class FunctionCall:
    """An operation of the registry on its arguments (every operator becomes one)."""

    func: str
    args: tuple["Node", ...]
    pos: int = 0


Node = Name | Number | FunctionCall

#: function name -> (min args, max args), from the operation registry (pgagen.core.ops)
FUNCTIONS: dict[str, tuple[int, int]] = {op.name: op.arity for op in ops.OPS}
#: alias -> canonical name (bulk_norm / weight_norm / antiwedge: Lengyel's names, valid
#: in every profile)
ALIASES = dict(ops.ALIASES)

#: the derivative forms (docs/jacobians.md): name -> its one-line meaning; each takes (F, X)
DERIVATIVES: dict[str, str] = {
    "diff": "the Jacobian of F's coefficients with respect to the coefficients of input X",
    "dleft": "the tangent Jacobian of F with M replaced by exp(δ) M, at δ = 0",
    "dright": "the tangent Jacobian of F with M replaced by M exp(δ), at δ = 0",
}
#: the wrapper of a derivative form that returns F's value with the Jacobian
WITH_VALUE = "withvalue"

#: the Python syntax of each operator symbol of the registry
_AST_BINARY = {"*": ast.Mult, "^": ast.BitXor, "&": ast.BitAnd, "|": ast.BitOr, "/": ast.Div,
               ">>": ast.RShift, "+": ast.Add, "-": ast.Sub}
_AST_UNARY = {"~": ast.Invert, "-": ast.USub}
_BINOPS = {_AST_BINARY[sym]: name for sym, name in ops.operators(2).items()}
_UNARY = {_AST_UNARY[sym]: name for sym, name in ops.operators(1).items()}

#: every character the expression language has: ASCII letters, digits, ``_``, ``.`` (decimal
#: numbers), the space, parentheses, the comma and the operator symbols of the registry
ALPHABET = frozenset(string.ascii_letters + string.digits + "_. (),"
                     + "".join(ops.operators(2)) + "".join(ops.operators(1)))
#: the deepest tree the parser accepts (every later stage walks trees recursively)
MAX_DEPTH = 200
#: integer literals stay below this (a double's range)
MAX_NUMBER = 2 ** 1024


def parse(text: str) -> Node:
    """Parse an expression into a tree of Name / Number / FunctionCall nodes.

    Raises :class:`ExprError` with the column of the offending character or token for
    anything outside the language: a character outside :data:`ALPHABET` (comments, quotes,
    backslashes, control and non-ASCII characters), attribute access, subscripts, unknown
    functions, keywords, wrong arity, non-finite numbers, nesting beyond :data:`MAX_DEPTH`.
    """
    if not isinstance(text, str):
        raise ExprError(f"an expression is text, got {type(text).__name__}", 1)
    check_alphabet(text)
    body = text.strip(" ")
    if not body:
        raise ExprError("empty expression", 1)
    lead = len(text) - len(text.lstrip(" "))
    try:
        tree = ast.parse(body, mode="eval")
    except SyntaxError as err:
        col = err.offset or len(body) + 1
        raise ExprError(f"syntax error: {err.msg}", lead + min(col, len(body) + 1)) from None
    except (RecursionError, MemoryError):
        raise ExprError("expression nested too deeply", lead + 1) from None
    try:
        reader = _Reader(body, lead)
        return reader.derivative(tree.body) or reader.convert(tree.body)
    except RecursionError:
        raise ExprError("expression nested too deeply", lead + 1) from None


def check_alphabet(text: str) -> None:
    """ExprError at the first character outside :data:`ALPHABET`, named by its code point
    unless it is printable ASCII (a message never carries a control or look-alike character)."""
    for i, ch in enumerate(text):
        if ch in ALPHABET:
            continue
        if ch in "\n\r":
            raise ExprError("an expression is a single line", i + 1)
        shown = repr(ch) if " " < ch < "\x7f" else f"U+{ord(ch):04X}"
        what = {"#": "comments are", "'": "strings are", '"': "strings are"}.get(
            ch, f"character {shown} is")
        raise ExprError(f"{what} not allowed in an expression", i + 1)


class _Reader:
    """Converts ast nodes of the stripped text ``text`` (``lead`` blanks dropped before it)
    to the tree, checking each against the language."""

    def __init__(self, text: str, lead: int):
        self.text, self.lead = text, lead

    def pos(self, node: ast.AST) -> int:
        """The 1-based column of a node (the text is ASCII: ast's offsets are columns)."""
        return self.lead + getattr(node, "col_offset", 0) + 1

    def fail(self, message: str, node: ast.AST) -> ExprError:
        return ExprError(message, self.pos(node))

    def derivative(self, node: ast.AST) -> FunctionCall | None:
        """A derivative form at the root (``withvalue(diff(F, X))``, ``dleft(F, M)``, …),
        None when the root is an ordinary expression."""
        name = _called(node)
        wrapped = name == WITH_VALUE
        if wrapped:
            if len(node.args) != 1 or node.keywords or _called(node.args[0]) not in DERIVATIVES:
                raise self.fail(f"'{WITH_VALUE}' takes one derivative form, e.g. "
                                f"{WITH_VALUE}(dleft(M >> P, M))", node)
            inner = node.args[0]
        elif name in DERIVATIVES:
            inner = node
        else:
            return None
        if len(inner.args) != 2 or inner.keywords:
            raise self.fail(f"'{inner.func.id}' takes 2 argument(s): an expression and an "
                            "input name", inner)
        wrt = inner.args[1]
        if not isinstance(wrt, ast.Name):
            raise self.fail(f"the second argument of '{inner.func.id}' is an input name", wrt)
        args = (self.convert(inner.args[0], 2), Name(wrt.id, self.pos(wrt)))
        form = FunctionCall(inner.func.id, args, self.pos(inner))
        return FunctionCall(WITH_VALUE, (form,), self.pos(node)) if wrapped else form

    def convert(self, node: ast.AST, depth: int = 0) -> Node:
        if depth > MAX_DEPTH:
            raise self.fail(f"expression nested too deeply (more than {MAX_DEPTH} levels)", node)
        if isinstance(node, ast.BinOp):
            op = _BINOPS.get(type(node.op))
            if op is None:
                raise self.fail(f"operator {type(node.op).__name__} is not allowed", node)
            return FunctionCall(op, (self.convert(node.left, depth + 1),
                             self.convert(node.right, depth + 1)), self.pos(node))
        if isinstance(node, ast.UnaryOp):
            return self.unary(node, depth)
        if isinstance(node, ast.Name):
            return Name(node.id, self.pos(node))
        if isinstance(node, ast.Constant):
            return self.number(node)
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.Attribute):
            raise self.fail("attribute access is not allowed", node)
        if isinstance(node, ast.Subscript):
            raise self.fail("subscripts are not allowed", node)
        raise self.fail(f"'{ast.get_source_segment(self.text, node) or type(node).__name__}' "
                        "is not allowed in an expression", node)

    def unary(self, node: ast.UnaryOp, depth: int) -> Node:
        if isinstance(node.op, ast.UAdd):
            return self.convert(node.operand, depth + 1)
        op = _UNARY.get(type(node.op))
        if op is None:
            raise self.fail(f"operator {type(node.op).__name__} is not allowed", node)
        inner = self.convert(node.operand, depth + 1)
        if op == "neg" and isinstance(inner, Number):
            return Number(-inner.value, self.pos(node))
        return FunctionCall(op, (inner,), self.pos(node))

    def number(self, node: ast.Constant) -> Number:
        value = node.value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(f"constant {value!r} is not a number", node)
        if isinstance(value, float) and not math.isfinite(value) or \
                isinstance(value, int) and abs(value) >= MAX_NUMBER:
            raise self.fail("number out of range (beyond a double)", node)
        return Number(Fraction(repr(value)) if isinstance(value, float) else Fraction(value),
                      self.pos(node))

    def call(self, node: ast.Call, depth: int) -> FunctionCall:
        if not isinstance(node.func, ast.Name):
            raise self.fail("only plain function names may be called", node)
        if node.keywords:
            raise self.fail("keyword arguments are not allowed", node)
        name = ALIASES.get(node.func.id, node.func.id)
        if name in DERIVATIVES or name == WITH_VALUE:
            raise self.fail(f"'{name}' stands only around the whole expression", node)
        if name not in FUNCTIONS:
            hint = did_you_mean(node.func.id, [*FUNCTIONS, *ALIASES])
            raise self.fail(f"unknown function '{node.func.id}'{hint}", node)
        lo, hi = FUNCTIONS[name]
        if not lo <= len(node.args) <= hi:
            want = str(lo) if lo == hi else f"{lo}-{hi}"
            raise self.fail(f"'{node.func.id}' takes {want} argument(s), got {len(node.args)}",
                            node)
        args = tuple(self.convert(a, depth + 1) for a in node.args)
        if name == "grade" and not (isinstance(args[1], Number)
                                    and args[1].value.denominator == 1):
            raise ExprError("grade(x, k) needs an integer k", args[1].pos)
        return FunctionCall(name, args, self.pos(node))


def _called(node: ast.AST) -> str | None:
    """The plain function name an ast node calls (None: not a call of a plain name)."""
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
        return node.func.id
    return None


def derivative_form(tree: Node) -> tuple[str, Node, str, bool] | None:
    """(form, F, X, with value) of a derivative tree (``withvalue(dleft(F, M))`` ->
    ('dleft', F, 'M', True)); None for an ordinary expression."""
    wrapped = isinstance(tree, FunctionCall) and tree.func == WITH_VALUE
    inner = tree.args[0] if wrapped else tree
    if not (isinstance(inner, FunctionCall) and inner.func in DERIVATIVES):
        return None
    return inner.func, inner.args[0], inner.args[1].id, wrapped


def names(node: Node) -> list[str]:
    """The input names an expression uses, in order of first appearance."""
    seen: list[str] = []

    def walk(n: Node) -> None:
        if isinstance(n, Name):
            if n.id not in seen:
                seen.append(n.id)
        elif isinstance(n, FunctionCall):
            for a in n.args:
                walk(a)

    walk(node)
    return seen


def name_position(node: Node, name: str) -> int:
    """The column of the first use of ``name`` in an expression (0: not used)."""
    if isinstance(node, Name):
        return node.pos if node.id == name else 0
    if isinstance(node, FunctionCall):
        for a in node.args:
            p = name_position(a, name)
            if p:
                return p
    return 0


def to_text(node: Node) -> str:
    """A fully parenthesized function-call form: a structural key of a tree (the
    derivation's memo); text shown to users or written into outputs is :func:`unparse`'s."""
    if isinstance(node, Name):
        return node.id
    if isinstance(node, Number):
        v = node.value
        return str(v.numerator) if v.denominator == 1 else f"({v.numerator}/{v.denominator})"
    return f"{node.func}({', '.join(to_text(a) for a in node.args)})"


# -- the canonical printer ----------------------------------------------------------------

#: how tightly each operator symbol binds (Python's grammar): a higher level binds first
_LEVEL = {"|": 1, "^": 2, "&": 3, ">>": 4, "+": 5, "-": 5, "*": 6, "/": 6}
_PREFIX_LEVEL, _ATOM = 7, 8
_INFIX = {name: sym for sym, name in ops.operators(2).items()}
_PREFIX = {name: sym for sym, name in ops.operators(1).items()}


def unparse(node: Node) -> str:
    """The canonical text of a tree: operators of the registry where the parser reads them
    back, minimal parentheses, canonical function names, exact decimal numbers; so that
    ``parse(unparse(t))`` equals ``t`` (positions aside).  ValueError for a number that is
    no literal of the language (a tree the parser cannot produce, e.g. 1/3)."""
    return _printed(node)[0]


def canonical(text: str) -> str:
    """The canonical text of an expression (:func:`unparse` of :func:`parse`): the only
    form of a client's expression that outputs carry (docs/design.md §7)."""
    return unparse(parse(text))


def _printed(node: Node) -> tuple[str, int]:
    """(text, level): the level tells a parent whether the text needs parentheses."""
    if isinstance(node, Name):
        return node.id, _ATOM
    if isinstance(node, Number):
        if node.value < 0:
            return "-" + _decimal(-node.value), _PREFIX_LEVEL
        return _decimal(node.value), _ATOM
    if node.func in _INFIX and len(node.args) == 2:
        sym = _INFIX[node.func]
        level = _LEVEL[sym]
        left, right = (_printed(a) for a in node.args)
        return f"{_wrap(left, left[1] < level)} {sym} {_wrap(right, right[1] <= level)}", level
    folds = node.func == "neg" and isinstance(node.args[0], Number)   # -3 reads as Number
    if node.func in _PREFIX and len(node.args) == 1 and not folds:
        inner = _printed(node.args[0])
        return _PREFIX[node.func] + _wrap(inner, inner[1] < _PREFIX_LEVEL), _PREFIX_LEVEL
    return f"{node.func}({', '.join(unparse(a) for a in node.args)})", _ATOM


def _wrap(printed: tuple[str, int], paren: bool) -> str:
    return f"({printed[0]})" if paren else printed[0]


def _decimal(value: Fraction) -> str:
    """A non-negative number as the literal the parser reads back exactly (``0.1`` is 1/10)."""
    exact = str(value.numerator) if value.denominator == 1 else None
    try:
        text = repr(float(value))           # 1e+300 rather than its 301 digits
    except OverflowError:
        text = ""
    if text and Fraction(text) == value and (exact is None or len(text) < len(exact)):
        return text
    if exact is None:
        raise ValueError(f"{value} is not a decimal literal of the expression language")
    return exact
