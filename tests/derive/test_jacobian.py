"""Derivative kernels (docs/jacobians.md) against central finite differences of the
independent reference evaluator, in 2D, 3D and 4D; the finite-difference check fails on a
wrong entry; the published 3D count targets; each kernel within its dual-number count."""

from __future__ import annotations

import numpy as np
import pytest

from helpers import ROOT, kernel_samples
from pgagen.frontend.expr import derivative_form, parse, unparse
from pgagen.frontend.spec import kernel_spec
from pgagen.optimize import program as prog_mod
from pgagen.optimize.cost import MODEL, format_ops
from pgagen.optimize.jacobian import compile_jacobian
from pgagen.reference import evaluator as reference
from pgagen.verify.jacobian import finite_difference, worst_ratio

N = 6
MP = (["M:motor", "P:point"], ["M:normalized", "P:unit"])

CASES = [
    ("withvalue(dleft(M >> P, M))", 3, *MP),
    ("dright(M >> P, M)", 3, *MP),
    ("diff(M >> P, P)", 3, *MP),
    ("diff(A * B, A)", 3, ["A:motor", "B:motor"], []),
    ("diff(A & B, B)", 3, ["A:point", "B:point"], []),
    ("diff(A ^ B, A)", 4, ["A:vector", "B:plane"], []),
    ("dleft(M >> L, M)", 2, ["M:motor", "L:line"], ["M:normalized"]),
    ("dright(M >> L, M)", 3, ["M:motor", "L:line"], ["M:normalized"]),
    ("withvalue(dleft(M * N, N))", 4, ["M:motor", "N:motor"], ["N:normalized"]),
    ("dleft(R >> P, R)", 3, ["R:rotor", "P:point"], ["R:normalized", "P:unit"]),
    ("diff(exp(B), B)", 3, ["B:bivector"], []),
    ("dleft(log(M), M)", 3, ["M:motor"], ["M:normalized"]),
]


def _compiled(expr, d, ins, assume):
    return compile_jacobian(kernel_spec("k", expr, d, ins, assume))


def _program_jacobian(k, vals) -> np.ndarray:
    got = prog_mod.evaluate(k.program, vals)
    return np.stack([np.stack([np.broadcast_to(got[n], (N,)) for n in row])
                     for row in k.entry_names()])


def _reference_jacobian(k, vals) -> np.ndarray:
    form, f, wrt, _ = derivative_form(parse(k.spec.expr))
    return finite_difference(unparse(f), k.spec.dim, form, wrt, vals, k.rows, k.cols)


@pytest.mark.parametrize("expr,d,ins,assume", CASES)
def test_entries_match_central_differences_of_the_reference(expr, d, ins, assume):
    k = _compiled(expr, d, ins, assume)
    vals = kernel_samples(k, np.random.default_rng(7), N)
    assert worst_ratio(_program_jacobian(k, vals), _reference_jacobian(k, vals)) <= 1


def test_with_value_returns_the_reference_value():
    k = _compiled("withvalue(dleft(M >> P, M))", 3, *MP)
    vals = kernel_samples(k, np.random.default_rng(3), N)
    got = prog_mod.evaluate(k.program, vals)
    want = reference.evaluate_named("M >> P", 3, vals, k.rows)
    assert np.allclose(np.stack([np.broadcast_to(got[b], (N,)) for b in k.rows]), want,
                       atol=1e-12)


def test_the_check_fails_on_a_wrong_entry():
    """Mutations of a correct Jacobian: one entry off by 10⁻⁴ of the scale, two columns
    swapped, the factor convention δ/2 instead of δ — each fails the check."""
    k = _compiled("dleft(M >> P, M)", 3, *MP)
    vals = kernel_samples(k, np.random.default_rng(5), N)
    good, want = _program_jacobian(k, vals), _reference_jacobian(k, vals)
    assert worst_ratio(good, want) <= 1
    off = good.copy()
    off[1, 2] += 1e-4 * np.maximum(1, np.abs(want).max())
    swapped = good[:, [1, 0, 2, 3, 4, 5]]
    assert worst_ratio(off, want) > 1
    assert worst_ratio(swapped, want) > 1
    assert worst_ratio(good / 2, want) > 1


def test_left_tangent_entries_are_the_commutator_with_the_result():
    """d/dt exp(t e_i) Y exp(-t e_i) = e_i Y − Y e_i (Y = M >> P): the left tangent
    Jacobian is the commutator of each bivector blade with the result, by the reference."""
    k = _compiled("dleft(M >> P, M)", 3, *MP)
    vals = kernel_samples(k, np.random.default_rng(11), N)
    y = reference.evaluate_named("M >> P", 3, vals, k.rows)
    y_named = {b: y[i] for i, b in enumerate(k.rows)}
    got = _program_jacobian(k, vals)
    for c, blade in enumerate(k.cols):
        col = reference.evaluate_named(f"2 * cp({blade}, Y)", 3, {"Y": y_named}, k.rows)
        assert np.allclose(got[:, c], col, atol=1e-12)


def test_3d_targets_and_the_alternatives():
    """docs/jacobians.md's table: left tangent value + Jacobian ≤ 21 + 6 mul; diff(M >> P,
    P) ≤ 21 mul; every kernel no dearer than dual numbers or the chain rule."""
    left = _compiled("withvalue(dleft(M >> P, M))", 3, *MP)
    diff_p = _compiled("diff(M >> P, P)", 3, *MP)
    assert left.value_ops["mul"] == 21
    assert left.ops["mul"] <= 21 + 6
    assert diff_p.ops["mul"] <= 21
    right = _compiled("withvalue(dright(M >> P, M))", 3, *MP)
    for k in (left, diff_p, right):
        for alt in k.alternatives.values():
            assert MODEL.key(k.ops) <= MODEL.key(alt)
            assert k.ops["mul"] <= alt["mul"]


def test_a_jacobian_of_a_linear_map_costs_no_multiplication():
    """diff(A * B, A) is B's right-multiplication matrix: its entries are ±B's coefficients
    (the guided tour's Figure 1 signs), so nothing is multiplied and the naive count agrees."""
    k = _compiled("diff(A * B, A)", 3, ["A:motor", "B:motor"], [])
    assert k.ops["mul"] == 0 and k.shape == (8, 8)


def test_the_docs_counts_table_is_what_the_search_finds():
    """docs/jacobians.md's counts table, row by row, against fresh compilations."""
    text = (ROOT / "docs" / "jacobians.md").read_text(encoding="utf-8")
    rows = [ln for ln in text.splitlines() if ln.startswith("| `")
            and ln.count("|") == 6 and "M >> P" in ln]
    assert len(rows) == 6
    for ln in rows:
        cells = [c.strip() for c in ln.strip("|").split("|")]
        k = _compiled(cells[0].strip("`"), 3, *MP)
        chain = format_ops(k.alternatives["chain"]) if "chain" in k.alternatives else "—"
        assert cells[1:] == [format_ops(k.value_ops), format_ops(k.ops),
                             format_ops(k.alternatives["dual"]), chain], cells[0]
