"""Reference stage: evaluate an expression (text or parsed tree) numerically on named
inputs; the entry point the verifier and the tests use.
"""

from __future__ import annotations

import functools
from typing import Mapping, Sequence

import numpy as np

from pgagen.core import ops
from pgagen.frontend import expr as _expr
from pgagen.reference.algebra import RefAlgebra
from pgagen.reference.blades import NamedValues
from pgagen.reference.profiled import ProfiledRefAlgebra


@functools.lru_cache(maxsize=None)
def algebra(d: int, degenerate: int = 0, profile: str | None = None) -> RefAlgebra:
    """The (cached) RefAlgebra for R(d,0,1) with the given degenerate basis vector, or the
    one of a sign-convention profile (which fixes its own degenerate vector)."""
    if profile is None:
        return RefAlgebra(d, degenerate)
    alg = ProfiledRefAlgebra(d, profile)
    if degenerate and degenerate != alg.degenerate:
        raise ValueError(f"profile {profile} has degenerate vector index {alg.degenerate}, "
                         f"not {degenerate}")
    return alg


def evaluate(node_or_text: "_expr.Node | str", d: int,
             values: Mapping[str, "NamedValues | np.ndarray"],
             degenerate: int = 0,
             profile: str | None = None) -> "np.ndarray | tuple[np.ndarray, np.ndarray]":
    """Evaluate an expression (text or pgagen.frontend.expr tree) numerically.

    ``values`` maps each input name either to ``{blade_name: float|array}`` (self-describing
    names, e.g. ``{"e123": 1, "e032": x}``) or to an array on the internal basis of
    :class:`RefAlgebra`.  Numbers are scalars.  Returns a multivector array on the internal
    basis; ``split(B)`` at the top level returns the pair (Euclidean line, vanishing line).
    ``profile`` selects a sign-convention profile's rules (see ProfiledRefAlgebra).
    """
    node = _expr.parse(node_or_text) if isinstance(node_or_text, str) else node_or_text
    alg = algebra(d, degenerate, profile)
    env: dict[str, np.ndarray] = {}
    for name, v in values.items():
        env[name] = alg.from_named(v) if isinstance(v, Mapping) else alg.as_mv(v)

    def ev(n: "_expr.Node", top: bool = False):
        if isinstance(n, _expr.Number):
            return alg.scalar(float(n.value))
        if isinstance(n, _expr.Name):
            if n.id not in env:
                try:  # a basis blade named in the expression, e.g. e021
                    return alg.blade(n.id)
                except ValueError:
                    raise ValueError(f"no value for input '{n.id}'") from None
            return env[n.id]
        if not isinstance(n, _expr.FunctionCall):
            raise TypeError(f"not an expression node: {n!r}")
        f = n.func
        if f == "grade":
            if not (isinstance(n.args[1], _expr.Number) and n.args[1].value.denominator == 1):
                raise ValueError("grade(x, k) needs an integer k")
            return alg.grade(ev(n.args[0]), int(n.args[1].value))
        if f == "split" and len(n.args) == 2:
            k = n.args[1]
            if not (isinstance(k, _expr.Number) and k.value in (0, 1)):
                raise ValueError("split(B, k) needs k = 0 or 1")
            return alg.split(ev(n.args[0]))[int(k.value)]
        if f == "split":
            if not top:
                raise ValueError("split(B) gives two results and cannot be an operand")
            return alg.split(ev(n.args[0]))
        args = [ev(a) for a in n.args]
        if f in ("cos", "sin"):
            x = args[0]
            if np.max(np.abs(x[1:])) > 0:
                raise ValueError(f"{f}() takes a scalar")
            out = np.zeros_like(x)
            out[0] = getattr(np, f)(x[0])
            return out
        op = ops.lookup(f)
        if op is not None and op.reference and op.arity[0] <= len(args) <= op.arity[1]:
            return getattr(alg, op.reference)(*args)
        raise ValueError(f"unknown function '{f}' with {len(args)} argument(s)")

    return ev(node, top=True)


def evaluate_named(expr_text: "str | _expr.Node", d: int,
                   inputs: Mapping[str, NamedValues], out_blades: Sequence[str],
                   degenerate: int = 0, profile: str | None = None) -> np.ndarray:
    """Evaluate and read the result on ``out_blades``: array (len(out_blades), *batch).

    For ``split(B)`` the result is (2, len(out_blades), *batch): Euclidean, vanishing part."""
    alg = algebra(d, degenerate, profile)
    res = evaluate(expr_text, d, inputs, degenerate, profile)
    if isinstance(res, tuple):
        return np.stack([alg.to_named(r, out_blades) for r in res])
    return alg.to_named(res, out_blades)


def max_outside(expr_text: "str | _expr.Node", d: int, inputs: Mapping[str, NamedValues],
                out_blades: Sequence[str], degenerate: int = 0,
                profile: str | None = None) -> float:
    """Largest |coefficient| of the result on blades NOT in ``out_blades`` (0.0 if covered)."""
    alg = algebra(d, degenerate, profile)
    res = evaluate(expr_text, d, inputs, degenerate, profile)
    parts = res if isinstance(res, tuple) else (res,)
    return max(alg.outside(r, out_blades) for r in parts)


__all__ = ["RefAlgebra", "ProfiledRefAlgebra", "algebra", "evaluate", "evaluate_named",
           "max_outside"]
