"""Derive: the checks an expression's assumptions and operator chains get before the
algebra (docs/design.md §4).

An assumption that cannot hold is an error (``D:normalized`` on a direction, whose D D̃ is
identically 0); one that says nothing the derivation can use, or that names an input the
expression never reads, is a one-line warning.  ``a >> b >> x`` parses as ``(a >> b) >> x``
(Python's left-to-right ``>>``): b moved by a, then applied to x, which is not "b, then a,
applied to x"; it gets a warning that names the right-nested form.
"""

from __future__ import annotations

from pgagen.core import ops
from pgagen.core.kinds import canonical_kind
from pgagen.frontend.expr import FunctionCall, Name, Node, names, unparse
from pgagen.symbolic import multivector as S


def check_normalizable(mv: S.MV, name: str, kind: str) -> None:
    """DeriveError where ``name:normalized`` (V Ṽ = 1) cannot hold for the kind: V Ṽ has no
    scalar part (an ideal element: a direction, the pseudoscalar)."""
    v = S.to_versor_domain(mv)
    if not S.gp(v, S.reverse(v)).scalar_part():
        raise S.DeriveError(f"'{name}:normalized' cannot hold: a {kind} has {name} ~{name} = 0 "
                            f"(it is ideal); drop the assumption")


def assumption_warnings(tree: Node, inputs: list[tuple[str, str]],
                        assumptions: list[tuple[str, str]], dim: int) -> list[str]:
    """One line per assumption that does nothing: on an input the expression does not read,
    or ``normalized`` on a point that is never a sandwich operator or divisor (P P̃ = 1
    fixes the weight only up to sign; weight 1 is ``unit``)."""
    kinds, used, out = dict(inputs), set(names(tree)), []
    divisors = set(_divided_names(tree))
    for name, what in dict.fromkeys(assumptions):
        if name not in used:
            out.append(f"assumption '{name}:{what}' does nothing: the expression does not "
                       f"use {name}")
        elif what == "normalized" and name not in divisors and \
                canonical_kind(kinds[name]) in ("point", f"grade{dim}"):
            out.append(f"assumption '{name}:normalized' does nothing for a point (it fixes "
                       f"the weight only up to sign); for weight 1 declare {name}:unit")
    return out


def _divided_names(tree: Node):
    """The input names that are directly an argument an operation divides by (the
    registry's ``divides``: a sandwich's operator, a divisor), where V Ṽ = 1 spares the
    division."""
    if isinstance(tree, FunctionCall):
        divides = ops.BY_NAME[tree.func].divides if tree.func in ops.BY_NAME else ""
        for i, arg in enumerate(tree.args):
            if isinstance(arg, Name) and (divides == "all" or (divides, i) in
                                          (("first", 0), ("second", 1))):
                yield arg.id
            yield from _divided_names(arg)


def chain_warnings(tree: Node) -> list[str]:
    """One line per unparenthesized ``a >> b >> x`` in the tree (a sandwich whose left
    operand is a ``>>`` sandwich starting at the same column: no parentheses around it)."""
    out = []
    if isinstance(tree, FunctionCall):
        inner = tree.args[0] if tree.args else None
        if tree.func == "sandwich" and _operator_form(inner) and inner.pos == tree.pos:
            a, b = (_operand(n) for n in inner.args)
            x = _operand(tree.args[1])
            out.append(f"'{unparse(tree)}' is '({a} >> {b}) >> {x}': {b} moved by {a}, then "
                       f"applied to {x}; to apply {b} and then {a} to {x} write "
                       f"'{a} >> ({b} >> {x})'")
        for arg in tree.args:
            out.extend(chain_warnings(arg))
    return out


def _operator_form(node: Node | None) -> bool:
    """A sandwich written ``a >> b`` (its column is its left operand's; ``sandwich(a, b)``
    starts at the function's name)."""
    return isinstance(node, FunctionCall) and node.func == "sandwich" and \
        getattr(node.args[0], "pos", 0) == node.pos


def _operand(node: Node) -> str:
    """The canonical text of an operand, parenthesized unless it is a name, a number or a
    function call."""
    text = unparse(node)
    bare = text.replace("_", "").replace(".", "").isalnum() or (
        isinstance(node, FunctionCall) and text.startswith(f"{node.func}("))
    return text if bare else f"({text})"
