"""Optimize: the typed program IR — expression nodes and statements with blocks.

Expression nodes are immutable and hashable (equal subtrees are one key, which common-
subexpression elimination relies on); each has ``children()`` and ``rebuild(children)`` so
generic passes (CSE, liveness, scheduling) never switch on the node type.  Statements are
``Let`` (one assignment) and ``If`` (a comparison with a ``then`` and an ``other`` block that
both assign the same ``results``): a special case such as a series near zero is a real branch,
so the code that runs is the code that is counted (:mod:`pgagen.optimize.cost`).

:class:`Visitor` dispatches on the node class (``visit_Mul`` …), as printers and the
counter do.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Iterator


class Node:
    """An expression node; subclasses are frozen dataclasses."""

    __slots__ = ()

    def children(self) -> tuple["Node", ...]:
        """The child nodes, in order."""
        return ()

    def rebuild(self, children: list["Node"]) -> "Node":
        """This node with the given children."""
        return self

    def walk(self) -> Iterator["Node"]:
        """This node and every node below it (with repeats)."""
        yield self
        for ch in self.children():
            yield from ch.walk()


def _hashed(cls):
    """Frozen dataclass whose hash is computed once (deep trees are hashed often by CSE)."""
    cls = dataclass(frozen=True, eq=True, repr=True)(cls)
    plain_hash = cls.__hash__

    def __hash__(self):
        try:
            return object.__getattribute__(self, "_hash")
        except AttributeError:
            h = plain_hash(self)
            object.__setattr__(self, "_hash", h)
            return h

    cls.__hash__ = __hash__
    return cls


@_hashed
class Var(Node):
    """Variable i of the derivation context (an input coefficient or a definition)."""
    index: int


@_hashed
class Temp(Node):
    """Temporary k (a shared subexpression)."""
    index: int


@_hashed
class Const(Node):
    """A rational constant."""
    value: Fraction


@_hashed
class Mul(Node):
    """a * b."""
    a: Node
    b: Node

    def children(self):
        """The child nodes, in order."""
        return (self.a, self.b)

    def rebuild(self, ch):
        """This node with the given children."""
        return Mul(ch[0], ch[1])


@_hashed
class Scale(Node):
    """A constant q times a (q > 0)."""
    q: Fraction
    a: Node

    def children(self):
        """The child nodes, in order."""
        return (self.a,)

    def rebuild(self, ch):
        """This node with the given children."""
        return Scale(self.q, ch[0])


@_hashed
class Div(Node):
    """a / b."""
    a: Node
    b: Node

    def children(self):
        """The child nodes, in order."""
        return (self.a, self.b)

    def rebuild(self, ch):
        """This node with the given children."""
        return Div(ch[0], ch[1])


@_hashed
class Neg(Node):
    """-a."""
    a: Node

    def children(self):
        """The child nodes, in order."""
        return (self.a,)

    def rebuild(self, ch):
        """This node with the given children."""
        return Neg(ch[0])


@_hashed
class Sum(Node):
    """A signed sum: terms are (sign ±1, node)."""
    terms: tuple[tuple[int, Node], ...]

    def children(self):
        """The child nodes, in order."""
        return tuple(t for _, t in self.terms)

    def rebuild(self, ch):
        """This node with the given children."""
        return Sum(tuple((s, c) for (s, _), c in zip(self.terms, ch)))


@_hashed
class Call(Node):
    """A known function (sqrt, sin, cos, acos, atan2, atan, abs) of its arguments."""
    name: str
    args: tuple[Node, ...]

    def children(self):
        """The child nodes, in order."""
        return self.args

    def rebuild(self, ch):
        """This node with the given children."""
        return Call(self.name, tuple(ch))


@_hashed
class Select(Node):
    """``then`` if ``lhs op rhs`` else ``other``: a guarded special case.  Only a program's
    definitions hold selects; :func:`pgagen.optimize.program.structure` turns them into
    :class:`If` statements."""
    op: str
    lhs: Node
    rhs: Node
    then: Node
    other: Node

    def children(self):
        """The child nodes, in order."""
        return (self.lhs, self.rhs, self.then, self.other)

    def rebuild(self, ch):
        """This node with the given children."""
        return Select(self.op, *ch)


ONE = Const(Fraction(1))
ZERO = Const(Fraction(0))

#: a statement's target: a temporary, a definition (Var) or an output blade name
Target = "Temp | Var | str"


@dataclass
class Let:
    """``target = expr``."""
    target: object
    expr: Node


@dataclass
class Compare:
    """``lhs op rhs`` (op is '<' or '>')."""
    op: str
    lhs: Node
    rhs: Node


@dataclass
class If:
    """``if cond: then else: other``; both blocks assign every target of ``results``
    (declared before the statement).  ``other`` is the general path, ``then`` the special
    case the comparison detects."""
    cond: Compare
    then: list = field(default_factory=list)
    other: list = field(default_factory=list)
    results: list = field(default_factory=list)


def statements(block: list) -> Iterator[object]:
    """Every statement of a block, entering both branches of each If."""
    for st in block:
        yield st
        if isinstance(st, If):
            yield from statements(st.then)
            yield from statements(st.other)


class Visitor:
    """Dispatch on the node class: ``visit(node)`` calls ``visit_<ClassName>(node)``."""

    def visit(self, node: Node):
        """Call visit_<ClassName>(node)."""
        return getattr(self, "visit_" + type(node).__name__)(node)
