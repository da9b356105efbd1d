"""Sign-convention profiles (docs/design.md §3): values pinned from each source's published
definitions, the reference evaluator's independent restatement, and gen + verify per profile.

Worked-out values (each from the source's own definition, by hand):

* Klein (public/klein/join.hpp): ``!`` relabels without signs; the documented example: the dual
  of the point e123 + 3 e013 − 2 e021 is the plane e0 + 3 e2 − 2 e3.  ``a & b = !(!a ^ !b)``:
  for O = e123 and X = e123 + e032 (the point (1,0,0)): !O = e0, !X = e0 + e1,
  e0 ^ (e0 + e1) = e01, !e01 = e23, so O & X = +e23 (the guided tour's eq. 120 gives the same line);
  for P = (0,1,0) and the x axis L = e23: (e0 + e2) ^ e01 = e012 = −e021 -> !(−e021) = −e3,
  whereas the guided tour's ⋆⁻¹(⋆P ∧ ⋆L) = +e3.  ``plane(point)`` = p P p: the origin reflected in
  e1 stays +e123 (the guided tour's −pPp⁻¹ gives −e123).  project(point, plane) = (a|b)^b: the origin
  onto x = 1 (plane e1 − e0) is e23 ^ (e1 − e0) = e123 + e032.
* ganja.js (flat generator): Vee(a, b) = Dual⁻¹(Dual b ^ Dual a) with Dual the complement
  x ^ Dual x = e0123: O = e123 -> −e0, X = e123 − e023 -> −e0 − e1, (−e0 − e1) ^ (−e0) =
  −e01, Dual⁻¹(−e01) = −e23: O & X = −e23.  sw(a, b) = a b ã: e1 e123 e1 = +e123.
* lexicographic (clifford, kingdon): e13 = −e31, e023 = −e032, e012 = −e021: the point (x,y,z)
  is e123 − x e023 + y e013 − z e012.
* Lengyel (rigidgeometricalgebra.org): points p = x e1 + y e2 + z e3 + e4; the wedge of the
  points (0,0,0) and (1,0,0) is e4 ^ (e1 + e4) = e41 (line direction q − p on e41, e42, e43);
  complements e1 -> e423, e4 -> e321, e41 -> −e23; the antiwedge of the planes x = 0 (e423) and
  y = 0 (e431) is lc(rc e423 ^ rc e431) = lc(e1 ^ e2) = e34 = −e43; bulk norm of
  6 e1 + 8 e2 + 2 e4 is 10, weight norm 2 𝟙; the motor Q = sin 45° e43 + cos 45° 𝟙 takes the
  point (1,0,0) to (0,1,0) under Q ⟇ p ⟇ Q̰.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

from pgagen.core import poly as P
from pgagen.reference import evaluator as reference
from pgagen.cli import main
from pgagen.derive.evaluate import derive
from pgagen.core.kinds import kind_blades, weight_blade
from pgagen.core.profiles import PROFILES, get_profile

ALL = list(PROFILES)


def value(expr, d, profile, inputs=(), env=None, assume=()):
    """Derive with constant inputs substituted: {named blade: Fraction}."""
    dv = derive(expr, d, list(inputs), list(assume), None, profile)
    alg = dv.ctx.alg
    env = env or {}
    out = {}
    for m, p in dv.result.terms.items():
        total = Fraction(0)
        for mono, c in p.items():
            term = Fraction(c)
            exps = P.exponents(mono, len(dv.ctx.vars))
            for i, e in enumerate(exps):
                if e:
                    var = dv.ctx.vars[i]
                    term *= Fraction(env[var.input].get(var.blade, 0)) ** e
            total += term
        if total:
            b = alg.by_mask[m]
            out[b.name] = total * b.sign
    return out


def const(expr, d, profile):
    return value(expr, d, profile)


# ------------------------------------------------------------------ names, storage, kinds

def test_every_profile_has_a_source_and_summary():
    for p in PROFILES.values():
        assert p.source and p.summary
    assert get_profile("dorst-dekeninck-2022") is PROFILES["dorst-dekeninck-2022"]
    with pytest.raises(ValueError, match="unknown profile"):
        get_profile("nope")


def test_lexicographic_names_are_the_paper_elements_with_other_signs():
    paper = get_profile("dorst-dekeninck-2022").algebra(3)
    lex = get_profile("lexicographic").algebra(3)
    assert [b.name for b in lex.grade_order] == [
        "1", "e0", "e1", "e2", "e3", "e01", "e02", "e03", "e12", "e13", "e23",
        "e012", "e013", "e023", "e123", "e0123"]
    assert [b.name for b in lex.storage_order] == [b.name for b in lex.grade_order]
    for s_name, l_name in (("e31", "e13"), ("e032", "e023"), ("e021", "e012")):
        s, l_ = paper.blade(s_name), lex.blade(l_name)
        assert s.mask == l_.mask and s.sign == -l_.sign
    from pgagen.frontend.expr import ExprError

    with pytest.raises(ExprError, match="e31"):                 # not a name here
        const("e31", 3, "lexicographic")
    assert const("e3 * e1", 3, "lexicographic") == {"e13": -1}
    # the point (x, y, z) in lexicographic names
    assert [b.name for b in kind_blades(lex, "point")] == ["e012", "e013", "e023", "e123"]


def test_klein_storage_is_its_sse_partitions():
    k = get_profile("klein").algebra(3)
    assert [b.name for b in k.storage_order] == [
        "e0", "e1", "e2", "e3", "1", "e23", "e31", "e12",
        "e0123", "e01", "e02", "e03", "e123", "e032", "e013", "e021"]
    assert [b.name for b in kind_blades(k, "motor")] == [
        "1", "e23", "e31", "e12", "e0123", "e01", "e02", "e03"]


def test_lengyel_basis_kinds_and_degenerate_vector():
    a = get_profile("lengyel").algebra(3)
    assert a.degenerate == 3 and a.index_base == 1
    assert a.gp_blades(a.blade("e4").mask, a.blade("e4").mask)[0] == 0
    assert a.gp_blades(a.blade("e1").mask, a.blade("e1").mask) == (1, 0)
    kb = {k: [b.name for b in kind_blades(a, k)] for k in
          ("point", "line", "plane", "motor", "flector", "rotor", "translator", "direction")}
    assert kb["point"] == ["e1", "e2", "e3", "e4"]
    assert kb["line"] == ["e41", "e42", "e43", "e23", "e31", "e12"]
    assert kb["plane"] == ["e423", "e431", "e412", "e321"]
    assert kb["motor"] == ["e41", "e42", "e43", "e1234", "e23", "e31", "e12", "1"]
    assert kb["flector"] == ["e1", "e2", "e3", "e4", "e423", "e431", "e412", "e321"]
    assert kb["rotor"] == ["e41", "e42", "e43", "e1234"]
    assert kb["translator"] == ["e1234", "e23", "e31", "e12"]
    assert kb["direction"] == ["e1", "e2", "e3"]
    assert weight_blade(a).name == "e4"
    a2 = get_profile("lengyel").algebra(2)
    assert a2.by_mask[a2.pseudoscalar].name == "e321" and a2.pseudoscalar_sign == -1
    assert [b.name for b in kind_blades(a2, "motor")] == ["e1", "e2", "e3", "e321"]


# ------------------------------------------------------------------------------ duals

def test_klein_dual_is_a_sign_free_relabelling_documented_example():
    # join.hpp: the dual of e123 + 3 e013 - 2 e021 is e0 + 3 e2 - 2 e3
    assert const("hodge(e123 + 3*e013 - 2*e021)", 3, "klein") == {"e0": 1, "e2": 3, "e3": -2}
    # the guided tour's Hodge dual has the sign of Table 4 on trivectors
    assert const("hodge(e123)", 3, "dorst-dekeninck-2022") == {"e0": -1}
    assert const("hodge(e123)", 3, "klein") == {"e0": 1}
    assert const("unhodge(hodge(e032))", 3, "klein") == {"e032": 1}


def test_lengyel_complements():
    assert const("hodge(e1)", 3, "lengyel") == {"e423": 1}
    assert const("hodge(e4)", 3, "lengyel") == {"e321": 1}
    assert const("hodge(e41)", 3, "lengyel") == {"e23": -1}
    assert const("hodge(1)", 3, "lengyel") == {"e1234": 1}
    assert const("unhodge(hodge(e423))", 3, "lengyel") == {"e423": 1}
    # 2D: u ^ rc(u) = 𝟙 = e321
    assert const("e3 ^ hodge(e3)", 2, "lengyel") == {"e321": 1}


# ------------------------------------------------------------------------------- joins

ORIGIN_X = {"O": {"e123": 1}, "X": {"e123": 1, "e032": 1}}


def test_join_of_two_points_per_profile():
    ins = [("O", "point"), ("X", "point")]
    assert value("O & X", 3, "dorst-dekeninck-2022", ins, ORIGIN_X) == {"e23": 1}
    assert value("O & X", 3, "klein", ins, ORIGIN_X) == {"e23": 1}
    lex = {"O": {"e123": 1}, "X": {"e123": 1, "e023": -1}}
    assert value("O & X", 3, "ganja", ins, lex) == {"e23": -1}
    assert value("O & X", 3, "lexicographic", ins, lex) == {"e23": 1}
    leng = {"O": {"e4": 1}, "X": {"e4": 1, "e1": 1}}
    assert value("O ^ X", 3, "lengyel", ins, leng) == {"e41": 1}
    assert value("O & X", 3, "lengyel", ins, leng) == {}          # antiwedge of points


def test_join_point_with_line_klein_vs_paper():
    ins = [("P", "point"), ("L", "line")]
    env = {"P": {"e123": 1, "e013": 1}, "L": {"e23": 1}}
    assert value("P & L", 3, "dorst-dekeninck-2022", ins, env) == {"e3": 1}
    assert value("P & L", 3, "klein", ins, env) == {"e3": -1}


def test_lengyel_antiwedge_meets_planes():
    assert const("e423 & e431", 3, "lengyel") == {"e43": -1}
    # the guided tour's meet of the same planes: e1 ^ e2 = e12 (direction +z, eq. 121)
    assert const("e1 ^ e2", 3, "dorst-dekeninck-2022") == {"e12": 1}


# ---------------------------------------------------------------------------- sandwiches

def test_reflection_of_the_origin_in_a_plane_per_profile():
    assert const("reflect(e1, e123)", 3, "dorst-dekeninck-2022") == {"e123": -1}
    assert const("reflect(e1, e123)", 3, "klein") == {"e123": 1}        # p P p
    assert const("reflect(e1, e123)", 3, "ganja") == {"e123": 1}        # a b ~a
    assert const("reflect(e1, e123)", 3, "lexicographic") == {"e123": -1}
    # Lengyel: -F ⟇ x ⟇ F̰ with the plane x = 0 (e423) and the origin e4
    assert const("reflect(e423, e4)", 3, "lengyel") == {"e4": -1}


def test_klein_projection_without_division():
    ins = [("P", "point"), ("p", "plane")]
    env = {"P": {"e123": 1}, "p": {"e1": 1, "e0": -1}}
    assert value("proj(P, p)", 3, "klein", ins, env) == {"e123": 1, "e032": 1}


def test_lengyel_motor_and_norms():
    ins = [("Q", "motor"), ("X", "point")]
    r = 1 / math.sqrt(2)
    dv = derive("Q >> X", 3, ins, [], None, "lengyel")
    from pgagen.optimize import program as program

    alg = dv.ctx.alg
    prog = program.build(dv.ctx, dv.result, alg.storage_order)
    qv = {b.name: 0.0 for b in kind_blades(alg, "motor")}
    qv.update({"e43": r, "e1234": r})
    got = program.evaluate(prog, {"Q": qv, "X": {"e1": 1.0, "e2": 0.0, "e3": 0.0, "e4": 1.0}})
    assert got["e1"] == pytest.approx(0, abs=1e-12) and got["e2"] == pytest.approx(1)
    assert got["e4"] == pytest.approx(1)
    assert const("vnorm(6*e1 + 8*e2 + 2*e4)", 3, "lengyel") == {"1": 10}
    assert const("weight_norm(6*e1 + 8*e2 + 2*e4)", 3, "lengyel") == {"e1234": 2}
    assert const("bulk_norm(6*e1 + 8*e2 + 2*e4)", 3, "lengyel") == {"1": 10}
    assert const("norm(e3 + e12)", 2, "lengyel") == {"e321": 1}


def test_lengyel_counts_match_the_plane_based_ones():
    for prof in ("dorst-dekeninck-2022", "lengyel"):
        args = ["count", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
                "--assume", "M:normalized", "--assume", "P:unit", "--format", "json",
                "--profile", prof]
        out = subprocess.run([sys.executable, "-m", "pgagen", *args], capture_output=True,
                             text=True, check=True).stdout
        ops = json.loads(out)["optimized"]
        assert (ops["mul"], ops["add"]) == (21, 18)


def test_lengyel_rejects_what_it_does_not_define(capsys):
    rc = main(["derive", "P / Q", "--dim", "3", "--in", "P:point", "--in", "Q:point",
               "--profile", "lengyel"])
    assert rc == 2
    assert "not available in profile lengyel" in capsys.readouterr().err


def test_unknown_profile_is_a_usage_error(capsys):
    assert main(["table", "--dim", "3", "--profile", "nope"]) == 2
    assert "nope" in capsys.readouterr().err


def test_table_in_a_profile():
    from pgagen.requests import product_table

    t = product_table(3, "gp", "lexicographic")
    i, j = t["basis"].index("e1"), t["basis"].index("e3")
    assert t["rows"][i][j] == "e13" and t["rows"][j][i] == "-e13"
    t = product_table(3, "hodge", "klein")
    assert t["rows"][t["basis"].index("e123")] == ["e0"]


# ------------------------------------------------- the reference restates the same rules

@pytest.mark.parametrize("profile", ALL)
@pytest.mark.parametrize("d", [2, 3])
def test_reference_agrees_with_engine(profile, d):
    from pgagen.optimize import program as program

    rng = np.random.default_rng([d, ALL.index(profile)])
    cases = [("A & B", [("A", "multivector"), ("B", "multivector")]),
             ("hodge(A) + unhodge(B)", [("A", "multivector"), ("B", "multivector")]),
             ("V >> X", [("V", "vector"), ("X", "multivector")]),
             ("M >> X", [("M", "motor"), ("X", "multivector")]),
             ("norm(A) + vnorm(A)", [("A", "multivector")]),
             ("antigp(A, B)", [("A", "multivector"), ("B", "multivector")])]
    for expr, kinds in cases:
        dv = derive(expr, d, kinds, [], None, profile)
        alg = dv.ctx.alg
        vals = {nm: {b.name: rng.standard_normal(3) for b in kind_blades(alg, k)}
                for nm, k in kinds}
        prog = program.build(dv.ctx, dv.result, alg.storage_order)
        got = program.evaluate(prog, vals)
        names = [b.name for b in alg.storage_order]
        want = reference.evaluate_named(expr, d, vals, names, profile=profile)
        for i, nm in enumerate(names):
            np.testing.assert_allclose(np.broadcast_to(got[nm], (3,)), want[i],
                                       rtol=1e-9, atol=1e-9, err_msg=f"{profile} {expr} {nm}")


def test_reference_lengyel_degenerate_must_match():
    with pytest.raises(ValueError):
        reference.algebra(3, 1, "lengyel")
    ra = reference.algebra(3, 3, "lengyel")
    assert ra.parse_blade("e4")[0] == ra.parse_blade("e4")[0]
    with pytest.raises(ValueError):
        ra.parse_blade("e0")


# ---------------------------------------------------------------- gen + verify per profile

KERNELS = {  # name -> (expression, inputs, assumptions); Lengyel joins points with ^
    "join_points": ("P & Q", ["P:point", "Q:point"], []),
    "motor_point": ("M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"]),
    "reflect_point": ("reflect(p, P)", ["p:vector", "P:point"], ["p:normalized"]),
    "hodge": ("hodge(X)", ["X:multivector"], []),
}


def _gen(tmp_path, profile, d, name, langs="python"):
    expr, ins, ass = KERNELS[name]
    if profile == "lengyel" and name == "join_points":
        expr = "P ^ Q"
    out = tmp_path / f"{profile}{d}_{name}"
    args = ["gen", expr, "--dim", str(d), "--profile", profile, "--lang", langs,
            "--out", str(out), "--name", name]
    for i in ins:
        args += ["--in", i]
    for a in ass:
        args += ["--assume", a]
    assert main(args) == 0
    return out


@pytest.mark.parametrize("profile", ALL)
def test_gen_and_verify_per_profile(tmp_path, profile, capsys):
    for d in (2, 3):
        for name in KERNELS:
            out = _gen(tmp_path, profile, d, name)
            man = json.loads((out / "manifest.json").read_text())
            assert man["algebra"]["profile"] == profile
            assert main(["verify", str(out)]) == 0, capsys.readouterr().out


def test_lengyel_manifest_carries_sampling_hints(tmp_path):
    out = _gen(tmp_path, "lengyel", 3, "motor_point")
    alg = json.loads((out / "manifest.json").read_text())["algebra"]
    assert alg["degenerate"] == 3 and alg["motor_generator_grade"] == 2
    assert set(alg["ideal_blades"]) == {"e1", "e2", "e3", "e23", "e31", "e12", "1", "e321"}
    paper = _gen(tmp_path, "dorst-dekeninck-2022", 3, "motor_point")
    assert "ideal_blades" not in json.loads((paper / "manifest.json").read_text())["algebra"]


def test_verify_all_languages_lengyel_and_klein(tmp_path, capsys):
    for prof in ("lengyel", "klein"):
        out = _gen(tmp_path, prof, 3, "motor_point", langs="c,rust,glsl,python")
        assert main(["verify", str(out)]) == 0, capsys.readouterr().out


def test_verify_catches_a_wrong_profile(tmp_path, capsys):
    out = _gen(tmp_path, "ganja", 3, "join_points")
    man = json.loads((out / "manifest.json").read_text())
    man["algebra"]["profile"] = "dorst-dekeninck-2022"      # ganja's join is -the guided tour's here
    (out / "manifest.json").write_text(json.dumps(man))
    assert main(["verify", str(out)]) == 1


def test_build_spec_with_profile(tmp_path):
    spec = tmp_path / "k.toml"
    spec.write_text('[library]\nname = "kl"\ndim = 3\nprofile = "klein"\nlangs = ["python"]\n'
                    'out = "kl"\n\n[[kernel]]\nname = "join_points"\nexpr = "P & Q"\n'
                    'in = ["P:point", "Q:point"]\n')
    assert main(["build", str(spec), "--quiet"]) == 0
    man = json.loads((tmp_path / "kl" / "manifest.json").read_text())
    assert man["algebra"]["profile"] == "klein"
    assert main(["verify", str(tmp_path / "kl")]) == 0
