"""Optimize: a kernel's structured program evaluated in high-precision arithmetic, for
values that must come out the same on every machine (docs/design.md §15).

The program of :mod:`pgagen.optimize.ir` runs on given input values with mpmath at
:data:`DIGITS` significant digits: the constants are the program's exact rationals, a branch
is taken by the comparison of the high-precision values, and nothing depends on the
machine's floating point, numpy's SIMD paths or a BLAS.  The generated Rust crate's
reference test bakes these values (:mod:`pgagen.emit.packages`).
"""

from __future__ import annotations

from fractions import Fraction

import mpmath

from pgagen.core.kinds import field_name
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel
from pgagen.optimize.program import Evaluator

#: significant decimal digits of the evaluation (a baked value keeps 13)
DIGITS = 40

_CALLS = {"sqrt": mpmath.sqrt, "sin": mpmath.sin, "cos": mpmath.cos, "acos": mpmath.acos,
          "atan2": mpmath.atan2, "atan": mpmath.atan, "abs": abs}


def _number(q: Fraction | int | float) -> mpmath.mpf:
    """An exact rational (or a float, exactly) as an mpf of the current precision."""
    if isinstance(q, Fraction):
        return mpmath.mpf(q.numerator) / q.denominator
    return mpmath.mpf(q)


def _run(block: list, ev: Evaluator, outputs: dict) -> None:
    """Execute the statements of a block, taking one branch of each If."""
    for st in block:
        if isinstance(st, ir.Let):
            value, target = ev.visit(st.expr), st.target
            if isinstance(target, ir.Temp):
                ev.env[("t", target.index)] = value
            elif isinstance(target, ir.Var):
                ev.env[("v", target.index)] = value
            else:
                outputs[target] = value
            continue
        _run(st.then if ev.compare(st.cond) else st.other, ev, outputs)


def evaluate(k: Kernel, inputs: dict[str, dict[str, float]]) -> dict[str, mpmath.mpf]:
    """Output field name -> value of the kernel on ``inputs`` (input name -> field name ->
    value; a scalar input's one value under any field name), every output field included
    (0 where the program assigns nothing).  ZeroDivisionError where the program divides by
    an exact zero."""
    with mpmath.workdps(DIGITS):
        env = {}
        for i, var in enumerate(k.program.ctx.vars):
            if var.input is None:
                continue
            values = inputs[var.input]
            if k.ctx.inputs[var.input].kind == "scalar":
                env[("v", i)] = _number(next(iter(values.values())))
            else:
                env[("v", i)] = _number(values[field_name(var.blade)])
        outputs: dict = {}
        _run(k.program.body, Evaluator(env, _number, _CALLS), outputs)
        return {field_name(b.name): +outputs.get(b.name, mpmath.mpf(0)) for b in k.out_fields}
