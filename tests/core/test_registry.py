"""The registries of pgagen.core: one kind table (pgagen.core.kinds) drives parsing, the
engine's blades, the manifest and the verifier's sampling."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pgagen.cli import main
from pgagen.core import ops
from pgagen.frontend import expr
from pgagen.core.kinds import (KINDS, SAMPLING_RULES, check_kind, kind_blades, kind_names,
                               lookup, manifest_kinds, sampling_rule)
from pgagen.core.profiles import algebra
from pgagen.verify import verify_dir

ROOT = Path(__file__).resolve().parents[2]


def test_manifest_kinds_are_the_registry():
    """The committed pga3d manifest lists exactly the registry's kinds with their blades."""
    man = json.loads((ROOT / "generated" / "pga3d" / "manifest.json").read_text())
    assert man["kinds"] == manifest_kinds(algebra(3))
    assert set(man["kinds"]) == set(kind_names(3))
    # guided tour Table 5 order for the point and the motor
    assert man["kinds"]["point"] == ["e123", "e032", "e013", "e021"]
    assert man["kinds"]["motor"] == ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]


def test_aliases_resolve_to_one_entry():
    assert lookup("motor", 3) is lookup("even", 3)
    assert lookup("flector", 3) is lookup("odd", 3)
    assert lookup("hyperplane", 4) is lookup("vector", 4)
    assert lookup("plane", 2) is None and lookup("plane", 4) is not None
    assert lookup("grade5", 3) is None and lookup("grade4", 3) is not None
    assert len({k.name for k in KINDS}) == len(KINDS)
    with pytest.raises(ValueError, match="unknown kind 'blob' for input X in 3D"):
        check_kind("blob", 3, " for input X")


@pytest.mark.parametrize("d", [2, 3, 4, 5])
def test_sampling_rules_follow_the_blades(d):
    """Kinds with the same blades in a dimension are sampled by the same rule."""
    alg = algebra(d)
    by_blades: dict[tuple, set[str]] = {}
    for name in kind_names(d):
        assert sampling_rule(name, d) in SAMPLING_RULES
        by_blades.setdefault(tuple(b.name for b in kind_blades(alg, name)), set()).add(
            sampling_rule(name, d))
    # grade<k> and bivector agree with the geometric kind of the same blades
    for name in ("line", "point", "vector"):
        blades = tuple(b.name for b in kind_blades(alg, name))
        assert by_blades[blades] == {sampling_rule(name, d)} or name == "vector"


@pytest.mark.parametrize("kind", ["line", "grade2", "bivector"])
def test_bivector_kinds_verify_like_line_in_3d(tmp_path, capsys, kind):
    """In 3D, line, grade2 and bivector are the same blades: a normalized one sandwiching a
    point verifies against the reference like a line (was: grade2/bivector sampled as
    general, non-simple bivectors, which are not normalized)."""
    out = tmp_path / kind
    assert main(["gen", "L >> P", "--dim", "3", "--in", f"L:{kind}", "--in", "P:point",
                 "--assume", "L:normalized", "--lang", "python", "--out", str(out),
                 "--name", "t"]) == 0
    report = verify_dir(out, samples=16, out=None)
    assert report.ok, report.format()
    assert sampling_rule(kind, 3) == sampling_rule("line", 3) == "flat"


# ---------------------------------------------------------------------------------------
# the operation registry
# ---------------------------------------------------------------------------------------
# the function table of docs/ops.md is checked against the registry in tests/docs/test_docs.py


def test_parser_whitelist_is_the_registry():
    assert expr.FUNCTIONS == {op.name: op.arity for op in ops.OPS}
    assert expr.ALIASES == ops.ALIASES
    # every operator parses to its registry entry
    for sym, name in ops.operators(2).items():
        assert expr.parse(f"a {sym} b").func == name
    for sym, name in ops.operators(1).items():
        assert expr.parse(f"{sym}a").func == name
    for op in ops.OPS:
        lo, hi = op.arity
        with pytest.raises(expr.ExprError, match="argument"):
            expr.parse(f"{op.name}({', '.join(['x'] * (hi + 1))})")


def test_every_registry_hook_exists():
    """The named implementations exist in the stages that own them."""
    from pgagen.derive import closed
    from pgagen.reference.evaluator import ProfiledRefAlgebra as RefAlgebra
    from pgagen.symbolic import multivector as S

    for op in ops.OPS:
        assert op.derive in ops.DERIVE_RULES
        if op.derive == "direct":
            obj = S
            for part in op.symbolic.split("."):
                obj = getattr(obj, part)
            assert callable(obj), op.name
        if op.derive in ("closed", "closed_or_scalar"):
            assert callable(getattr(closed, op.symbolic)), op.name
        if op.reference:
            assert callable(getattr(RefAlgebra, op.reference)), op.name
    assert ops.table_products() == ("gp", "wedge", "join", "lc", "rc", "cp", "hodge")


def test_verify_divides_by_follows_the_registry():
    """The verifier draws no zero or ideal samples for the inputs an operation divides by:
    its ``divides`` flag (all / first / second argument)."""
    from pgagen.verify.sampling import divided_inputs

    seen = set()
    for op in ops.OPS:
        lo, hi = op.arity
        if op.name == "grade":
            continue
        args = ["A", "B"][:max(lo, 1)] if hi >= 2 and lo >= 2 else ["A"]
        want = {"all": set(args), "first": {"A"}, "second": set(args[1:2]), "": set()}
        got = divided_inputs(f"{op.name}({', '.join(args)})", ["A", "B"])
        assert got == want[op.divides], op.name
        seen.add(op.divides)
    assert seen == {"all", "first", "second", ""}
    # nested: the divisor of an inner division is divided by, whatever the outer operation
    assert divided_inputs("(A ^ (B / C)) >> D", ["A", "B", "C", "D"]) == {"A", "B", "C"}
