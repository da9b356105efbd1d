"""The command line a new user meets (docs/cli.md, docs/design.md §8): one clear line with a
hint for each mistake, help on every flag, one name per concept, output in the user's terms
(field names, special paths, equation citations)."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pgagen import __version__, budget
from pgagen.cli import build_parser, main
from pgagen.conventions import report


def pgagen(*args, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pgagen", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=300)


def one_line(r: subprocess.CompletedProcess) -> str:
    """The one error line of a failed command (exit 2, nothing on stdout)."""
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error: "), r.stderr
    assert r.stdout == "" and "Traceback" not in r.stderr
    return lines[0]


D3 = ["--dim", "3"]
MP = ["--in", "M:motor", "--in", "P:point"]

#: newcomer mistake -> (argv, words the one line must hold, words it must not)
MISTAKES = {
    "command": (["cout"], ["unknown command 'cout'", "did you mean 'count'?"], []),
    "function": (["derive", "sandwhich(M, P)", *D3, *MP],
                 ["unknown function 'sandwhich'", "did you mean 'sandwich'?", "column 1"], []),
    "kind": (["derive", "M >> P", *D3, "--in", "M:motr", "--in", "P:point"],
             ["unknown kind 'motr'", "did you mean 'motor'?"], []),
    "profile": (["derive", "M >> P", *D3, *MP, "--profile", "klien"],
                ["'klien'", "did you mean 'klein'?"], []),
    "product": (["table", *D3, "--product", "wedg"], ["'wedg'", "did you mean 'wedge'?"], []),
    "language": (["gen", "M >> P", *D3, *MP, "--stdout", "--langs", "pyhton"],
                 ["unknown language 'pyhton'", "did you mean 'python'?"], []),
    "check": (["conventions", "--check", "rotatoin"], ["did you mean 'rotation'?"], []),
    "foreign_blade": (["derive", "e5 * M", *D3, "--in", "M:motor"],
                      ["R(3,0,1) has no blade 'e5'", "e0, e1, e2, e3"], ["--in"]),
    "undeclared": (["derive", "M >> Q", *D3, *MP], ["unknown name 'Q'", "--in Q:KIND"], []),
    "zero": (["derive", "P ^ Q", *D3, "--in", "P:point", "--in", "Q:point"],
             ["'P ^ Q' is identically zero in R(3,0,1)"], ["kernel 'kernel'"]),
    "no_command": ([], ["name a command", "--help"], []),
    "no_out": (["gen", "M >> P", *D3, *MP], ["--out DIR", "--stdout"], []),
    "stdout_two_languages": (["gen", "M >> P", *D3, *MP, "--stdout", "--langs", "c,rust"],
                             ["--stdout prints one language"], []),
    "proc_out": (["gen", "M >> P", *D3, *MP, "--out", "/proc/pgagen-test/lib"],
                 ["/proc/pgagen-test/lib"], [".pgagen-tmp"]),
}


@pytest.mark.parametrize("case", sorted(MISTAKES))
def test_each_newcomer_mistake_is_one_clear_line_with_a_hint(tmp_path, case):
    argv, want, unwanted = MISTAKES[case]
    line = one_line(pgagen(*argv, cwd=tmp_path))
    for w in want:
        assert w in line, line
    for w in unwanted:
        assert w not in line, line
    assert list(tmp_path.iterdir()) == []


def test_version():
    r = pgagen("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"pgagen {__version__}"


def _actions(parser: argparse.ArgumentParser, path: str = "pgagen"):
    for action in parser._actions:      # argparse has no public list of its actions
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _actions(sub, f"{path} {name}")
        elif not isinstance(action, argparse._HelpAction):
            yield path, action


def test_every_flag_has_help_text():
    missing = [f"{path} {'/'.join(a.option_strings) or a.dest}"
               for path, a in _actions(build_parser()) if not (a.help or "").strip()]
    assert missing == []
    assert len(list(_actions(build_parser()))) > 60      # every command's flags were seen


def test_langs_is_the_spec_name_and_lang_still_works(tmp_path):
    parse = build_parser().parse_args
    base = ["gen", "M >> P", *D3, *MP, "--out", "x"]
    assert parse(base + ["--langs", "c,python"]).langs == ["c,python"]
    assert parse(base + ["--lang", "c", "--langs", "python"]).langs == ["c", "python"]
    r = pgagen(*base[:-1], str(tmp_path / "o"), "--lang", "c", "--langs", "python")
    assert r.returncode == 0, r.stderr
    man = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert set(man["kernels"][0]["symbols"]) == {"c", "python"}


def test_gen_stdout_prints_one_languages_code_and_writes_nothing(tmp_path):
    r = pgagen("gen", "M >> P", *D3, *MP, "--assume", "M:normalized", "--name", "mp",
               "--stdout", "--langs", "c", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "static inline pga3d_point pga3d_mp(pga3d_motor M, pga3d_point P)" in r.stdout
    assert "#ifndef PGA3D_H" in r.stdout and "def mp(" not in r.stdout
    assert list(tmp_path.iterdir()) == []
    r = pgagen("gen", "M >> P", *D3, *MP, "--name", "mp", "--stdout", "--langs", "python")
    assert r.returncode == 0 and "def mp(M, P):" in r.stdout and "#ifndef" not in r.stdout


def test_serve_timeout_default_is_the_other_commands_default():
    args = build_parser().parse_args(["serve"])
    assert args.timeout == budget.DEFAULT_TIMEOUT
    assert build_parser().parse_args(["derive", "M", *D3, "--in", "M:motor"]).timeout == \
        budget.DEFAULT_TIMEOUT


def test_build_has_the_whole_library_budget():
    """A library build (every kernel, cold) gets its own, longer default budget, and says so."""
    args = build_parser().parse_args(["build", "lib.toml"])
    assert args.timeout == budget.BUILD_TIMEOUT > budget.DEFAULT_TIMEOUT
    r = pgagen("build", "--help")
    assert f"default {budget.BUILD_TIMEOUT:g} s" in r.stdout


SPEC = '[library]\nname = "lib"\ndim = 2\nlangs = ["python"]\nout = "lib"\n'
KERNEL = '[[kernel]]\nname = "k{i}"\nexpr = "P & Q"\nin = ["P:point", "Q:point"]\n'


@pytest.mark.parametrize("n, words", [(1, "built 1 kernel into"), (2, "built 2 kernels into")])
def test_build_message_is_plural_correct(tmp_path, n, words):
    spec = tmp_path / "lib.toml"
    spec.write_text(SPEC + "".join(KERNEL.format(i=i) for i in range(n)))
    r = pgagen("build", str(spec))
    assert r.returncode == 0, r.stderr
    assert words in r.stdout.splitlines()[-1]


def test_conventions_summary_fits_a_screen_and_counts_differs(capsys):
    argv = ["conventions", "--dims", "2-3", "--profile", "klein", "--profile",
            "dorst-dekeninck-2022"]
    assert main(argv + ["--format", "json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    statuses = [c["status"] for r in rep["results"] for c in r["checks"].values()]
    assert main(argv) == 0
    summary = capsys.readouterr().out.splitlines()
    assert len(summary) <= 24
    assert summary[0].startswith("pass: ") and "differs: " in summary[0]   # the legend
    n = {s: statuses.count(s) for s in ("pass", "differs", "fail")}
    assert n["differs"] > 0
    assert summary[-1].startswith(f"{len(statuses)} checks: {n['pass']} pass, "
                                  f"{n['differs']} differs, {n['fail']} fail")
    klein = next(line for line in summary if line.startswith("klein "))
    assert "reflection (d 2,3)" in klein       # the guided tour's reflection sign differs
    assert main(argv + ["--verbose"]) == 0
    verbose = capsys.readouterr().out.splitlines()
    assert len(verbose) > len(summary) and sum(
        1 for line in verbose if line.startswith("  ")) == len(statuses)


def test_rotation_line_names_each_axis_once():
    rep = report([3], ["dorst-dekeninck-2022"], ["rotation"])
    text = rep["results"][0]["checks"]["rotation"]["summary"]
    assert text == ("exp(−φL/2) turns x1 towards +x2 (right-handed) for L = meet of x1=0, "
                    "x2=0 and for L = O ∨ (0,0,1)")


def test_verify_leads_with_relative_error_and_tolerance(tmp_path):
    out = tmp_path / "o"
    r = pgagen("gen", "P & Q", "--dim", "2", "--in", "P:point", "--in", "Q:point",
               "--langs", "python", "--out", str(out))
    assert r.returncode == 0, r.stderr
    r = pgagen("verify", str(out), "--langs", "python", "--samples", "8")
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("kernel"))
    assert lines[head].split()[:5] == ["kernel", "lang", "max_rel_err", "tolerance", "result"]
    row = lines[head + 1].split()
    assert row[:2] == ["kernel", "python"] and float(row[2]) <= float(row[3]) == 1e-9
    assert row[4] == "ok"


def test_derive_prints_field_names(tmp_path):
    r = pgagen("derive", "M * N", *D3, "--in", "M:motor", "--in", "N:motor")
    assert r.returncode == 0, r.stderr
    assert "M.s" in r.stdout and "N.s" in r.stdout
    assert "M.1" not in r.stdout and "N.1" not in r.stdout


def test_special_paths_read_in_field_names(tmp_path):
    """exp(B) takes its series when the squared Euclidean norm of B's e23, e31, e12 part
    (the squared rotation angle) is small: KERNELS.md and the comment say so in fields."""
    out = tmp_path / "o"
    r = pgagen("gen", "exp(B)", *D3, "--in", "B:line", "--langs", "c", "--out", str(out))
    assert r.returncode == 0, r.stderr
    when = "B.e23*B.e23 + B.e31*B.e31 + B.e12*B.e12 < 0.01"
    kernels_md = (out / "KERNELS.md").read_text()
    assert f"`{when}`" in kernels_md and "`_d" not in kernels_md
    header = (out / "pga3d.h").read_text()
    assert f"ops when {when}:" in header and "ops when _d" not in header
    man = json.loads((out / "manifest.json").read_text())
    assert [p["when"] for p in man["kernels"][0]["paths"]] == [when]


ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("dim", [2, 3, 4, 5])
def test_every_committed_special_path_reads_in_field_names(dim):
    """The labeling is one mechanism for every branch: no kernel of the committed libraries
    names a special path by a temporary (``_d6``, ``_t3``) in its manifest or KERNELS.md."""
    folder = ROOT / "generated" / f"pga{dim}d"
    man = json.loads((folder / "manifest.json").read_text())
    whens = [p["when"] for k in man["kernels"] for p in k["paths"]]
    assert all(re.search(r"\b_[dt]\d", w) is None for w in whens), whens
    field = dict(zip(man["algebra"]["basis"], man["algebra"]["field_names"]))
    fields = {f"{i['name']}.{field[b]}" for k in man["kernels"] for i in k["inputs"]
              for b in i["fields"]}
    for w in whens:         # the fields it names are fields of the kernels' inputs (a closed
        # form may name its quantity instead: '(α₁ + α₂)²')
        assert set(re.findall(r"\b[A-Za-z]\w*\.\w+", w)) <= fields, w
    md = (folder / "KERNELS.md").read_text()
    assert re.search(r"`_[dt]\d", md) is None


@pytest.mark.parametrize("expr, ins, cites", [
    ("e123 + x*e032 + y*e013 + z*e021", ["x:scalar", "y:scalar", "z:scalar"], None),
    ("cos(phi/2) - sin(phi/2)*L", ["L:line", "phi:scalar"], None),
    ("A * B", ["A:motor", "B:motor"], "geometric product, eq. (27)"),
    ("M / N", ["M:motor", "N:motor"], "division by a versor, eq. (59)"),
])
def test_constructor_kernels_cite_no_unrelated_equation(tmp_path, expr, ins, cites):
    out = tmp_path / "o"
    argv = ["gen", expr, *D3, *[x for i in ins for x in ("--in", i)], "--langs", "c",
            "--out", str(out)]
    r = pgagen(*argv)
    assert r.returncode == 0, r.stderr
    header = (out / "pga3d.h").read_text()
    comment = header[header.index("/* kernel = "):]
    comment = comment[:comment.index("*/")]
    if cites is None:
        assert "PGA guided tour:" not in comment, comment
    else:
        assert f"PGA guided tour: {cites}" in comment, comment


def test_an_input_may_be_called_n(tmp_path):
    """n is the loops' element count: refused only where the kernel gets loops."""
    out = tmp_path / "o"
    r = pgagen("gen", "n * n", *D3, "--in", "n:vector", "--langs", "c,python", "--out",
               str(out))
    assert r.returncode == 0, r.stderr
    r = pgagen("verify", str(out), "--samples", "16")
    assert r.returncode == 0, r.stdout + r.stderr
    line = one_line(pgagen("gen", "M >> n", *D3, "--in", "M:motor", "--in", "n:point",
                           "--out", str(tmp_path / "p")))
    assert "input 'n'" in line and "loops" in line and "choose another" in line


def test_readme_names_the_langs_option():
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    assert "--lang " not in readme and "--lang=" not in readme
