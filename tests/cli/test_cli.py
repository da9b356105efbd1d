"""The command line (docs/design.md §6, §8): tables, counts, derive, errors, gen."""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from pgagen.cli import main

from helpers import PAPER_DATA as DATA  # noqa: E402

BASIS3 = ["1", "e0", "e1", "e2", "e3", "e01", "e02", "e03", "e12", "e31", "e23",
          "e021", "e013", "e032", "e123", "e0123"]
BASIS2 = ["1", "e0", "e1", "e2", "e01", "e20", "e12", "e012"]
LANG_FILES = {"pga3d.h", "pga3d.rs", "pga3d.glsl", "pga3d_es.glsl", "pga3d.py",
              "manifest.json"}


def pgagen(*args, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pgagen", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=120)


def run_main(capsys, *args) -> tuple[int, str, str]:
    rc = main(list(args))
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def table(capsys, *args) -> dict:
    rc, out, err = run_main(capsys, "table", *args, "--format", "json")
    assert rc == 0, err
    return json.loads(out)


def cell(t: dict, a: str, b: str) -> str:
    return t["rows"][t["basis"].index(a)][t["basis"].index(b)]


# -- table ------------------------------------------------------------------------------

def test_table_3d_json_is_paper_figure1(capsys):
    t = table(capsys, "--dim", "3")
    assert t["product"] == "gp"
    assert t["basis"] == BASIS3
    assert len(t["rows"]) == 16 and all(len(r) == 16 for r in t["rows"])
    paper = json.loads((DATA / "paper_figure1_cayley3d.json").read_text())["table"]
    assert len(paper) == 225
    mismatches = [(k, cell(t, *k.split("*")), v) for k, v in paper.items()
                  if cell(t, *k.split("*")) != v]
    assert mismatches == []
    # the scalar row and column, omitted in the figure: 1*X = X*1 = X
    for x in BASIS3:
        assert cell(t, "1", x) == x
        assert cell(t, x, "1") == x


def test_table_3d_json_via_subprocess_matches_in_process(capsys):
    r = pgagen("table", "--dim", "3", "--format", "json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == table(capsys, "--dim", "3")


def test_table_hodge_3d_is_paper_table4(capsys):
    t = table(capsys, "--dim", "3", "--product", "hodge")
    assert t["product"] == "hodge"
    assert t["basis"] == BASIS3
    paper = json.loads((DATA / "paper_table4_hodge3d.json").read_text())["hodge"]
    assert set(paper) == set(BASIS3)
    got = {b: row[0] for b, row in zip(t["basis"], t["rows"])}
    assert all(len(row) == 1 for row in t["rows"])
    assert got == paper


@pytest.mark.parametrize("fmt", ["text", "markdown"])
def test_table_text_and_markdown_print_basis_and_cells(capsys, fmt):
    ref = table(capsys, "--dim", "3")
    rc, out, err = run_main(capsys, "table", "--dim", "3", "--format", fmt)
    assert rc == 0, err
    lines = [ln for ln in out.splitlines() if ln.strip()]
    if fmt == "markdown":
        assert lines[0].split("|")[1].strip() == "gp"
        head = [c.strip() for c in lines[0].strip().strip("|").split("|")][1:]
        assert set(lines[1]) <= set("|-: ")
        body = lines[2:]
        rows = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in body]
        names = [r[0].strip("*") for r in rows]
        cells = [r[1:] for r in rows]
    else:
        head = lines[0].split()
        rows = [ln.split() for ln in lines[1:]]
        names = [r[0] for r in rows]
        cells = [r[1:] for r in rows]
    assert head == BASIS3
    assert names == BASIS3
    assert cells == ref["rows"]


def test_table_2d_basis_and_cells(capsys):
    t = table(capsys, "--dim", "2")
    assert t["basis"] == BASIS2
    assert cell(t, "e1", "e2") == "e12"
    assert cell(t, "e2", "e1") == "-e12"
    assert cell(t, "e2", "e0") == "e20"
    assert cell(t, "e0", "e2") == "-e20"
    assert cell(t, "e0", "e1") == "e01"
    assert cell(t, "e12", "e12") == "-1"
    assert cell(t, "e0", "e0") == "0"
    assert cell(t, "e1", "e1") == "1"
    assert cell(t, "e01", "e2") == "e012"
    assert cell(t, "e12", "e0") == "e012"
    assert cell(t, "e1", "e12") == "e2"
    for x in BASIS2:
        assert cell(t, "1", x) == x and cell(t, x, "1") == x


def test_table_2d_text_prints_basis(capsys):
    rc, out, _ = run_main(capsys, "table", "--dim", "2")
    assert rc == 0
    assert out.splitlines()[0].split() == BASIS2


def test_table_join_pseudoscalar_is_unit(capsys):
    t = table(capsys, "--dim", "3", "--product", "join")
    assert t["product"] == "join"
    for x in BASIS3:
        assert cell(t, "e0123", x) == x
        assert cell(t, x, "e0123") == x
    # point & point is a line (eq. 37): origin & e032 gives e23
    assert cell(t, "e123", "e032") == "e23"
    assert cell(t, "e032", "e123") == "-e23"
    assert cell(t, "1", "e1") == "0"


def test_table_wedge_cells(capsys):
    t = table(capsys, "--dim", "3", "--product", "wedge")
    assert cell(t, "e1", "e1") == "0"
    assert cell(t, "e1", "e2") == "e12"
    assert cell(t, "e3", "e1") == "e31"
    assert cell(t, "e1", "e3") == "-e31"
    assert cell(t, "e0", "e123") == "e0123"
    assert cell(t, "e12", "e12") == "0"


# -- count ------------------------------------------------------------------------------

OPS_KEYS = {"mul", "add", "neg", "div", "sqrt"}


def count(capsys, expr, ins, assume=(), dim=3) -> dict:
    argv = ["count", expr, "--dim", str(dim), "--format", "json"]
    for x in ins:
        argv += ["--in", x]
    for x in assume:
        argv += ["--assume", x]
    rc, out, err = run_main(capsys, *argv)
    assert rc == 0, err
    c = json.loads(out)
    assert set(c) == {"naive", "optimized"}
    for part in c.values():
        assert OPS_KEYS <= set(part)
        assert all(isinstance(v, int) and v >= 0 for v in part.values())
    return c


MOTOR_UNIT_POINT = ("M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"])


def test_count_normalized_motor_on_unit_point(capsys):
    opt = count(capsys, *MOTOR_UNIT_POINT)["optimized"]
    assert opt["mul"] <= 21 and opt["add"] <= 18
    assert opt["div"] == 0 and opt["sqrt"] == 0


def test_count_normalized_motor_on_general_point(capsys):
    opt = count(capsys, "M >> P", ["M:motor", "P:point"], ["M:normalized"])["optimized"]
    assert opt["mul"] <= 25 and opt["add"] <= 18
    assert opt["div"] == 0


def test_count_normalized_motor_on_direction(capsys):
    opt = count(capsys, "M >> D", ["M:motor", "D:direction"], ["M:normalized"])["optimized"]
    assert opt["mul"] <= 18 and opt["add"] <= 12
    assert opt["div"] == 0


def test_count_motor_motor_exact(capsys):
    opt = count(capsys, "A * B", ["A:motor", "B:motor"])["optimized"]
    assert (opt["mul"], opt["add"], opt["div"], opt["sqrt"]) == (48, 40, 0, 0)


def test_count_rotor_rotor(capsys):
    opt = count(capsys, "A * B", ["A:rotor", "B:rotor"])["optimized"]
    assert (opt["mul"], opt["add"]) == (16, 12)


def test_count_join_unit_points(capsys):
    opt = count(capsys, "P & Q", ["P:point", "Q:point"], ["P:unit", "Q:unit"])["optimized"]
    assert opt["mul"] <= 6 and opt["add"] <= 6
    assert opt["mul"] > 0


def test_count_line_parallel_through_point(capsys):
    c = count(capsys, "(L | P) / P", ["L:line", "P:point"])
    assert c["optimized"]["mul"] <= 29
    assert c["optimized"]["div"] <= 1


def test_count_full_gp_exact(capsys):
    opt = count(capsys, "A * B", ["A:multivector", "B:multivector"])["optimized"]
    assert (opt["mul"], opt["add"]) == (192, 176)


def test_count_double_sandwich_at_most_twice_single(capsys):
    single = count(capsys, *MOTOR_UNIT_POINT)["optimized"]
    double = count(capsys, "A >> (B >> P)", ["A:motor", "B:motor", "P:point"],
                   ["A:normalized", "B:normalized", "P:unit"])["optimized"]
    assert double["mul"] <= 2 * single["mul"]
    assert double["add"] <= 2 * single["add"]
    assert double["div"] == 0


def test_count_motor_on_point_2d(capsys):
    c = count(capsys, "M >> P", ["M:motor", "P:point"], dim=2)
    assert c["optimized"]["mul"] < c["naive"]["mul"]
    assert c["optimized"]["mul"] > 0


def test_count_motor_on_point_4d(capsys):
    c = count(capsys, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"], dim=4)
    assert 0 < c["optimized"]["mul"] < c["naive"]["mul"]
    assert c["optimized"]["add"] > 0


def test_count_text_format_agrees_with_json(capsys):
    c = count(capsys, "A * B", ["A:rotor", "B:rotor"])
    rc, out, _ = run_main(capsys, "count", "A * B", "--dim", "3", "--in", "A:rotor",
                          "--in", "B:rotor")
    assert rc == 0
    lines = out.splitlines()
    keys = lines[0].split()
    assert {"mul", "add"} <= set(keys)
    for line in lines[1:]:
        label, *vals = line.split()
        assert label in c
        assert dict(zip(keys, map(int, vals))) == {k: c[label].get(k, 0) for k in keys}


def test_count_json_subprocess():
    r = pgagen("count", "A * B", "--dim", "3", "--in", "A:motor", "--in", "B:motor",
               "--format", "json")
    assert r.returncode == 0, r.stderr
    c = json.loads(r.stdout)
    assert c["optimized"]["mul"] == 48 and c["optimized"]["add"] == 40


# -- derive -----------------------------------------------------------------------------

def test_derive_join_unit_points_prints_each_blade(capsys):
    rc, out, err = run_main(capsys, "derive", "P & Q", "--dim", "3", "--in", "P:point",
                            "--in", "Q:point", "--assume", "P:unit", "--assume", "Q:unit")
    assert rc == 0, err
    lines = [ln for ln in out.splitlines() if ln and not ln.startswith("#")]
    outs = [ln.split(" = ")[0] for ln in lines if ln.split(" = ")[0].startswith("e")]
    assert outs == ["e23", "e31", "e12", "e01", "e02", "e03"]
    # the printed statements evaluate to the line from P to Q (eq. 37)
    rnd = random.Random(3)
    x1, y1, z1, x2, y2, z2 = (rnd.uniform(-2, 2) for _ in range(6))
    ns = {"P": SimpleNamespace(e032=x1, e013=y1, e021=z1, e123=1.0),
          "Q": SimpleNamespace(e032=x2, e013=y2, e021=z2, e123=1.0)}
    for ln in lines:
        name, rhs = ln.split(" = ", 1)
        ns[name] = eval(rhs, {"__builtins__": {}}, ns)  # noqa: S307 - our own output
    expect = {"e23": x2 - x1, "e31": y2 - y1, "e12": z2 - z1,
              "e01": y1 * z2 - z1 * y2, "e02": z1 * x2 - x1 * z2, "e03": x1 * y2 - y1 * x2}
    for k, v in expect.items():
        assert ns[k] == pytest.approx(v)


def test_derive_motor_on_point_prints_point_blades(capsys):
    rc, out, err = run_main(capsys, "derive", "M >> P", "--dim", "3", "--in", "M:motor",
                            "--in", "P:point", "--assume", "M:normalized")
    assert rc == 0, err
    heads = {ln.split(" = ")[0] for ln in out.splitlines() if " = " in ln}
    assert {"e123", "e032", "e013", "e021"} <= heads


# -- errors -----------------------------------------------------------------------------

GEN = ["--dim", "3"]
ERROR_CASES = {
    "syntax": ["gen", "M >>", *GEN, "--in", "M:motor"],
    "unknown_name": ["gen", "M >> X", *GEN, "--in", "M:motor"],
    "unknown_kind": ["gen", "M >> P", *GEN, "--in", "M:motr", "--in", "P:point"],
    "attribute": ["gen", "M.x", *GEN, "--in", "M:motor"],
    "call": ["gen", "__import__('os')", *GEN],
    "arity": ["gen", "gp(M)", *GEN, "--in", "M:motor"],
    "no_inverse": ["gen", "P / D", *GEN, "--in", "P:point", "--in", "D:direction"],
    "lang": ["gen", "M >> P", *GEN, "--in", "M:motor", "--in", "P:point",
             "--lang", "c,cobol"],
    "missing_dim": ["gen", "M >> P", "--in", "M:motor", "--in", "P:point"],
    "count_syntax": ["count", "M >>", *GEN, "--in", "M:motor"],
    "derive_attribute": ["derive", "M.x", *GEN, "--in", "M:motor"],
}


def assert_one_line_error(r: subprocess.CompletedProcess) -> str:
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("pgagen: error:")
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
    return lines[0]


@pytest.mark.parametrize("case", sorted(ERROR_CASES))
def test_error_one_line_exit_2_no_output(tmp_path, case):
    argv = list(ERROR_CASES[case])
    if argv[0] == "gen":
        argv += ["--out", str(tmp_path / "out")]
    r = pgagen(*argv, cwd=tmp_path)
    msg = assert_one_line_error(r)
    assert list(tmp_path.iterdir()) == []
    if case == "unknown_kind":
        assert "motr" in msg
    if case == "unknown_name":
        assert "'X'" in msg
    if case == "lang":
        assert "cobol" in msg
    if case == "missing_dim":
        assert "--dim" in msg


@pytest.mark.parametrize("case", ["attribute", "call", "arity", "syntax"])
def test_error_in_process(capsys, tmp_path, case):
    argv = ERROR_CASES[case] + ["--out", str(tmp_path / "out")]
    rc, out, err = run_main(capsys, *argv)
    assert rc == 2
    assert len(err.splitlines()) == 1 and err.startswith("pgagen: error:")
    assert list(tmp_path.iterdir()) == []


def test_error_unwritable_out(tmp_path):
    blocker = tmp_path / "afile"
    blocker.write_text("x")
    r = pgagen("gen", "P & Q", "--dim", "3", "--in", "P:point", "--in", "Q:point",
               "--out", str(blocker / "sub"), cwd=tmp_path)
    assert_one_line_error(r)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]
    assert blocker.read_text() == "x"


def test_error_out_is_a_file(tmp_path):
    blocker = tmp_path / "afile"
    blocker.write_text("x")
    r = pgagen("gen", "P & Q", "--dim", "3", "--in", "P:point", "--in", "Q:point",
               "--out", str(blocker), cwd=tmp_path)
    assert_one_line_error(r)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]
    assert blocker.read_text() == "x"


SPEC_HEAD = '[library]\nname = "lib"\ndim = 3\nout = "lib"\n'


@pytest.mark.parametrize("text", [
    '[library\nname = "lib"\n',                                               # bad TOML
    SPEC_HEAD + '[[kernel]]\nname = "k"\nexpr = "M >> P"\nin = ["M:motr", "P:point"]\n',
    SPEC_HEAD + '[[kernel]]\nname = "k"\nexpr = "M >>"\nin = ["M:motor"]\n',
    SPEC_HEAD + '[[kernel]]\nname = "k"\nexpr = "gp(M)"\nin = ["M:motor"]\n',
    SPEC_HEAD + '[bogus]\nx = 1\n',
], ids=["bad_toml", "unknown_kind", "bad_expr", "bad_arity", "unknown_table"])
def test_error_bad_spec(tmp_path, text):
    spec = tmp_path / "lib.toml"
    spec.write_text(text)
    r = pgagen("build", str(spec), cwd=tmp_path)
    assert_one_line_error(r)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lib.toml"]


def test_error_missing_subcommand_and_bad_choice(tmp_path):
    assert_one_line_error(pgagen(cwd=tmp_path))
    assert_one_line_error(pgagen("table", "--dim", "3", "--product", "nope", cwd=tmp_path))
    assert list(tmp_path.iterdir()) == []


# -- gen --------------------------------------------------------------------------------

def gen(out: Path, *extra) -> subprocess.CompletedProcess:
    return pgagen("gen", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
                  "--assume", "M:normalized", "--assume", "P:unit", "--name", "mp",
                  "--out", str(out), *extra)


def snapshot(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_gen_writes_languages_and_manifest_deterministically(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    r = gen(a)
    assert r.returncode == 0, r.stderr
    files = snapshot(a)
    assert LANG_FILES <= set(files)
    man = json.loads(files["manifest.json"])
    assert [k["name"] for k in man["kernels"]] == ["mp"]
    assert man["kernels"][0]["ops"]["mul"] <= 21
    assert b"pga3d_mp" in files["pga3d.h"] and b"pub fn mp" in files["pga3d.rs"]
    assert b"def mp(" in files["pga3d.py"] and b"pga3d_mp" in files["pga3d.glsl"]
    assert gen(b).returncode == 0
    assert snapshot(b) == files
    # again into the same folder: replaced by identical bytes, nothing left beside it
    assert gen(a).returncode == 0
    assert snapshot(a) == files
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "b"]


def test_gen_lang_subset(tmp_path):
    r = gen(tmp_path / "o", "--lang", "c,python")
    assert r.returncode == 0, r.stderr
    names = {p.name for p in (tmp_path / "o").iterdir()}
    assert {"pga3d.h", "pga3d.py", "manifest.json"} <= names
    assert not names & {"pga3d.rs", "pga3d.glsl", "pga3d_es.glsl"}
    man = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert set(man["kernels"][0]["symbols"]) == {"c", "python"}


def test_failed_gen_leaves_existing_folder_untouched(tmp_path):
    out = tmp_path / "o"
    assert gen(out).returncode == 0
    before = snapshot(out)
    (out / "mine.txt").write_text("keep me")
    before = snapshot(out)
    for bad in (
        ["gen", "P / D", "--dim", "3", "--in", "P:point", "--in", "D:direction"],
        ["gen", "M >>", "--dim", "3", "--in", "M:motor"],
        ["gen", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
         "--lang", "c,cobol"],
    ):
        r = pgagen(*bad, "--out", str(out), "--force")    # beside mine.txt
        assert_one_line_error(r)
        assert snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o"]
