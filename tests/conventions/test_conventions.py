"""`pgagen conventions`: the guided tour's identities per dimension and profile, the reports of where
profiles differ, `--compare`, and the CLI exit codes."""

from __future__ import annotations

import json

import pytest

from pgagen import conventions as C
from pgagen.conventions.engine import result
from pgagen.cli import main


@pytest.mark.parametrize("d", [1, 2, 3, 4, 5])
def test_the_paper_profile_passes_every_check(d):
    res = C.run_checks("dorst-dekeninck-2022", d)
    assert {k: v["status"] for k, v in res.items()} == {k: "pass" for k in C.CHECKS}


@pytest.mark.parametrize("profile", list(C.PROFILES))
def test_no_profile_fails_in_small_dimensions(profile):
    for d in (1, 2, 3, 4):
        res = C.run_checks(profile, d)
        bad = {k: v["summary"] for k, v in res.items() if v["status"] == "fail"}
        assert not bad, (profile, d, bad)


def test_double_dual_signs_eq_131():
    t = C.run_checks("dorst-dekeninck-2022", 3, ["double_dual"])["double_dual"]["table"]
    assert t == {"0": "+", "1": "-", "2": "+", "3": "-", "4": "+"}
    k = C.run_checks("klein", 3, ["double_dual"])["double_dual"]
    assert k["status"] == "differs" and set(k["table"].values()) == {"+"}


def test_join_swap_signs_table_3():
    # 3D: minus only if both grades are odd; 2D join: minus at (2, 2) (Table 3)
    t3 = C.run_checks("dorst-dekeninck-2022", 3, ["join_swap"])["join_swap"]["table"]
    for key, sign in t3.items():
        a, b = map(int, key.split(","))
        assert sign == ("-" if a % 2 and b % 2 else "+"), key
    t2 = C.run_checks("dorst-dekeninck-2022", 2, ["join_swap"])["join_swap"]["table"]
    assert {k for k, v in t2.items() if v == "-"} == {"2,2"}


def test_join_against_the_balanced_algebra():
    g = C.run_checks("ganja", 3, ["join_balanced"])["join_balanced"]
    assert g["status"] == "differs"
    assert {k for k, v in g["table"].items() if v == "-"} == {"1,3", "3,1", "3,3"}
    for d in (1, 2, 3, 4):
        s = C.run_checks("lexicographic", d, ["join_balanced"])["join_balanced"]
        assert s["status"] == "pass"


def test_rotation_orientation_and_reflection_reports():
    paper = C.run_checks("dorst-dekeninck-2022", 3, ["rotation", "reflection"])
    assert paper["rotation"]["table"] == {"meet of x1=0, x2=0": "right-handed",
                                         "O ∨ (0,0,1)": "right-handed"}
    assert "weight -1" in paper["reflection"]["summary"]          # −pXp⁻¹ on a 3D point
    g = C.run_checks("ganja", 3, ["rotation"])["rotation"]
    assert g["status"] == "differs" and g["table"]["O ∨ (0,0,1)"] == "left-handed"
    k = C.run_checks("klein", 3, ["reflection"])["reflection"]
    assert k["status"] == "differs" and k["table"]["hyperplane,3"] == "-"
    assert k["table"]["hyperplane,2"] == "+"


def test_compare_tables_and_coefficient_maps():
    c = C.compare("dorst-dekeninck-2022", "lexicographic", 3)
    assert all(not t for t in c["tables"].values())
    assert ["e032", "-e023"] in c["kinds"]["point"] and ["e31", "-e13"] in c["kinds"]["line"]
    g = C.compare("dorst-dekeninck-2022", "ganja", 3)
    assert g["tables"]["join"] == {"1,3": "-", "3,1": "-", "3,3": "-"}
    assert g["tables"]["meet"] == {} and g["tables"]["gp"] == {}
    k = C.compare("dorst-dekeninck-2022", "klein", 3)
    assert k["tables"]["dual"] == {"3": "-"}
    assert k["tables"]["sandwich"]["vector,3"] == "-" and "motor,3" not in k["tables"]["sandwich"]
    le = C.compare("dorst-dekeninck-2022", "lengyel", 3)
    assert le["kinds"]["point"] == [["e123", "e4"], ["e032", "e1"], ["e013", "e2"],
                                    ["e021", "e3"]]
    assert ["e1", "e423"] in le["kinds"]["plane"] and ["1", "e1234"] in le["kinds"]["motor"]
    assert le["tables"]["gp"] == {} and le["tables"]["meet"] == {}


def test_parse_dims():
    assert C.parse_dims("1-8") == list(range(1, 9))
    assert C.parse_dims("3,2") == [2, 3]
    with pytest.raises(ValueError):
        C.parse_dims("0-3")


def test_cli_exit_codes(capsys, monkeypatch):
    assert main(["conventions", "--dims", "2-3", "--profile", "klein",
                 "--profile", "lengyel", "--verbose"]) == 0
    out = capsys.readouterr().out
    assert "klein, d = 2" in out and "lengyel, d = 3" in out and " 0 fail" in out
    assert main(["conventions", "--dims", "3", "--check", "join_swap", "--format",
                 "json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["failed"] == 0 and len(rep["results"]) == len(C.PROFILES)
    assert main(["conventions", "--check", "bogus"]) == 2
    assert main(["conventions", "--dims", "9"]) == 2
    assert main(["conventions", "--profile", "nope"]) == 2
    assert main(["conventions", "--compare", "klein", "ganja", "--dims", "3"]) == 0
    assert "ganja relative to klein" in capsys.readouterr().out
    assert main(["conventions", "--compare", "klein", "nope", "--dims", "3"]) == 2
    capsys.readouterr()
    monkeypatch.setitem(C.CHECK_FUNCTIONS, "pseudoscalar",
                        lambda eng, rng: result("fail", "forced"))
    assert main(["conventions", "--dims", "2", "--profile", "klein",
                 "--check", "pseudoscalar"]) == 1
    assert "forced" in capsys.readouterr().out
