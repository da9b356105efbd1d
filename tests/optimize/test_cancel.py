"""Quotient pairs cancel before counting (docs/design.md §6): r = 1/q times a multiple of q
is rewritten, the result is the same function (checked at random points with r = 1/q, and
against the reference evaluator), and the kernels that had such pairs count less."""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.core import poly as P
from pgagen.core.profiles import algebra
from pgagen.optimize import ir, program
from pgagen.optimize.cancel import cancel_quotients
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference
from pgagen.symbolic.multivector import Context

N = 16
POINT = ["e123", "e032", "e013", "e021"]
PLANE = ["e0", "e1", "e2", "e3"]


def _context():
    """x, y, z and r = 1/(x² + y²), s = a poly variable defined as x² + y²."""
    ctx = Context(algebra(3))
    x, y, z = (P.var(ctx.new_var(n, input="v", blade=n)) for n in "xyz")
    q = P.add(P.mul(x, x), P.mul(y, y))
    r = P.var(ctx.new_var("r", op="recip", args=(q,)))
    s = P.var(ctx.new_var("s", op="poly", args=(q,)))
    return ctx, x, y, z, q, r, s


def _value(p, xyz):
    x, y, z = xyz
    q = x * x + y * y
    return P.evaluate(p, [x, y, z, 1 / q, q], 5)


def test_cancel_removes_the_pairs_and_keeps_the_value():
    ctx, x, y, z, q, r, s = _context()
    cases = {
        "r z q": P.mul(P.mul(r, z), q),                        # -> z
        "r (z q + y)": P.mul(r, P.add(P.mul(z, q), y)),        # -> z + r y
        "r r q": P.mul(P.mul(r, r), q),                        # -> r
        "r s z": P.mul(P.mul(r, s), z),                        # the divisor as a variable
        "1 - 2 r s": P.add(P.const(1), P.mul(r, s), -2),       # -> -1
        "r z": P.mul(r, z),                                    # nothing to cancel
    }
    out = cancel_quotients(ctx, cases)
    rng = np.random.default_rng(3)
    for xyz in rng.normal(size=(20, 3)):
        for name in cases:
            assert np.isclose(_value(out[name], xyz), _value(cases[name], xyz)), name
    assert out["r z q"] == z and out["r s z"] == z and out["r r q"] == r
    assert out["1 - 2 r s"] == P.const(-1)
    assert out["r (z q + y)"] == P.add(z, P.mul(r, y))
    assert out["r z"] == cases["r z"]


@pytest.fixture
def rng():
    return np.random.default_rng(17)


def test_projection_onto_a_plane_keeps_the_weight_without_arithmetic(rng):
    """p⁻¹ (p·P) keeps P's weight: its e123 is P.e123 itself (the pair (1/|n|²) |n|² is
    gone), the kernel counts fewer mul and add than the build without the cancellation, and
    it agrees with the reference evaluator."""
    k = compile_kernel(KernelSpec("k", "inverse(p) * (p | P)", 3,
                                  [("p", "plane"), ("P", "point")]))
    weight = dict(k.program.outputs)["e123"]
    var = k.program.ctx.vars[weight.index] if isinstance(weight, ir.Var) else None
    assert var is not None and (var.input, var.blade) == ("P", "e123")
    plain = program.build(k.derivation.ctx, k.derivation.result, k.out_blades,
                          horner=True, cancel=False).ops()
    assert k.ops["mul"] + k.ops["add"] < plain["mul"] + plain["add"]
    ins = {"p": {b: rng.normal(size=N) for b in PLANE},
           "P": {b: rng.normal(size=N) for b in POINT}}
    got = program.evaluate(k.program, ins)
    want = reference.evaluate_named("inverse(p) * (p | P)", 3, ins, POINT)
    for i, b in enumerate(POINT):
        assert np.allclose(np.asarray(got[b]) * np.ones(N), want[i]), b
