"""Assumptions propagate and are checked (docs/design.md §4): quotients, products, reverses
and sandwiches of normalized versors are normalized, an assumption that does nothing is a
warning, one that cannot hold an error, and ``a >> b >> x`` is warned about without a
change of its meaning.  Values are checked against the reference evaluator on random
inputs."""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.optimize import program
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference
from tests.helpers import normalized_motor

N = 8
POINT = ["e123", "e032", "e013", "e021"]
LINE = ["e23", "e31", "e12", "e01", "e02", "e03"]
MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
UNIT = {"A": "normalized", "B": "normalized"}


def _kernel(expr: str, inputs, assume=UNIT):
    return compile_kernel(KernelSpec("k", expr, 3, inputs, list(assume.items())))


def _values(k, inputs: dict, blades: list[str]) -> np.ndarray:
    out = program.evaluate(k.program, inputs)
    return np.array([np.asarray(out.get(b, 0.0)) * np.ones(N) for b in blades])


def _unit_line(rng) -> dict:
    """normalize(P & Q) of two random Euclidean points: L L̃ = 1."""
    pts = {n: {"e123": np.ones(N), **{b: rng.normal(size=N) for b in POINT[1:]}} for n in "PQ"}
    rows = reference.evaluate_named("normalize(P & Q)", 3, pts, LINE)
    return dict(zip(LINE, rows))


def _point(rng) -> dict:
    return {b: rng.normal(size=N) for b in POINT}


@pytest.fixture
def rng():
    return np.random.default_rng(23)


def test_quotient_of_normalized_lines_has_a_square_root(rng):
    """sqrt(A / B) derives for normalized lines (A B⁻¹ is a normalized motor), and the
    kernel's S satisfies S S = A / B by the reference's own product."""
    a, b = _unit_line(rng), _unit_line(rng)
    k = _kernel("sqrt(A / B)", [("A", "line"), ("B", "line")])
    s = dict(zip(MOTOR, _values(k, {"A": a, "B": b}, MOTOR)))
    square = reference.evaluate_named("S * S", 3, {"S": s}, MOTOR)
    assert np.allclose(square, reference.evaluate_named("A / B", 3, {"A": a, "B": b}, MOTOR))
    assert np.allclose(_values(k, {"A": a, "B": b}, MOTOR),
                       reference.evaluate_named("sqrt(A / B)", 3, {"A": a, "B": b}, MOTOR))
    with pytest.raises(ValueError, match="needs a normalized motor"):
        _kernel("sqrt(A / B)", [("A", "line"), ("B", "line")], {})


def test_product_and_reverse_of_normalized_motors_are_normalized(rng):
    """sqrt(A * ~B) and log(A * ~B) need a normalized motor and get one from the inputs."""
    ins = {"A": normalized_motor(3, rng, N), "B": normalized_motor(3, rng, N)}
    for expr in ("sqrt(A * ~B)", "log(A * ~B)"):
        k = _kernel(expr, [("A", "motor"), ("B", "motor")])
        blades = [b.name for b in k.out_blades]
        assert np.allclose(_values(k, ins, blades),
                           reference.evaluate_named(expr, 3, ins, blades)), expr


def test_left_nested_sandwich_chain_is_warned_about_and_keeps_its_meaning(rng):
    """``A >> B >> P`` is ``(A >> B) >> P``: the warning names ``A >> (B >> P)``, the
    kernel computes the parsed expression (which differs from the right-nested one), and
    A >> B of normalized motors is normalized, so the outer sandwich divides by nothing."""
    ins = {"A": normalized_motor(3, rng, N), "B": normalized_motor(3, rng, N), "P": _point(rng)}
    inputs = [("A", "motor"), ("B", "motor"), ("P", "point")]
    k = _kernel("A >> B >> P", inputs)
    assert len(k.warnings) == 1 and "'A >> (B >> P)'" in k.warnings[0]
    got = _values(k, ins, POINT)
    assert np.allclose(got, reference.evaluate_named("(A >> B) >> P", 3, ins, POINT))
    assert not np.allclose(got, reference.evaluate_named("A >> (B >> P)", 3, ins, POINT))
    assert k.ops.get("div", 0) == 0
    assert _kernel("A >> B >> P", inputs, {}).ops.get("div", 0) > 0
    for written in ("(A >> B) >> P", "sandwich(A, B) >> P", "A >> (B >> P)"):
        assert not _kernel(written, inputs).warnings, written


def test_assumptions_that_do_nothing_are_warnings(capsys):
    k = _kernel("M >> P", [("M", "motor"), ("P", "point"), ("Q", "point")],
                {"M": "normalized", "P": "normalized", "Q": "unit"})
    assert len(k.warnings) == 2
    assert "'P:normalized' does nothing for a point" in k.warnings[0]
    assert "P:unit" in k.warnings[0]
    assert "the expression does not use Q" in k.warnings[1]
    # a point as a sandwich operator: normalized spares the division, so no warning
    reflect = [("V", "point"), ("X", "plane")]
    k = _kernel("V >> X", reflect, {"V": "normalized"})
    assert not k.warnings and not k.ops.get("div")
    assert _kernel("V >> X", reflect, {}).ops.get("div")
    assert main(["count", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
                 "--assume", "P:normalized"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pgagen: warning: assumption 'P:normalized'")


def test_an_assumption_that_cannot_hold_is_an_error(capsys):
    """A direction (ideal point) has D D̃ = 0: ``D:normalized`` would make every
    coefficient reduce to 0 modulo 1 = 0."""
    with pytest.raises(ValueError, match="'D:normalized' cannot hold"):
        _kernel("M >> D", [("M", "motor"), ("D", "direction")], {"D": "normalized"})
    assert main(["count", "M >> D", "--dim", "3", "--in", "M:motor", "--in", "D:direction",
                 "--assume", "D:normalized"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot hold" in err[0]
