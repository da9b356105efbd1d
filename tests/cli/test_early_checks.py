"""Check first, then derive (docs/design.md §8, §13): ``gen`` and ``build`` check the output
folder, every name and every collision before any algebra and report every problem at once,
one line each; build artifacts of the package tools never block a rebuild."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import pgagen.build
import pgagen.cli
from pgagen.cli import main
from pgagen.emit.writer import ARTIFACTS, is_artifact

SPEC = """[library]
name = "lib"
dim = 3
langs = ["c", "python"]
out = "lib"

[[kernel]]
name = "bad_kind"
expr = "M >> P"
in = ["M:motr", "P:point"]

[[kernel]]
name = "bad_input"
expr = "n * for"
in = ["n:vector", "for:vector"]

[[kernel]]
name = "point"
expr = "P"
in = ["P:point"]

[[sandwiches]]
versors = ["rotr"]
kinds = ["point"]
"""


def tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*"))
            if p.is_file()}


def errors(capsys) -> list[str]:
    err = capsys.readouterr().err.splitlines()
    assert err and all(line.startswith("pgagen: error: ") for line in err), err
    assert "Traceback" not in "\n".join(err)
    return [line[len("pgagen: error: "):] for line in err]


@pytest.fixture
def no_derivation(monkeypatch):
    """Any derivation fails the test: the checks must have answered before it."""
    def derive(*args, **kwargs):
        raise AssertionError("derived before the early checks reported")

    monkeypatch.setattr(pgagen.build, "compile_all", derive)
    monkeypatch.setattr(pgagen.cli, "compile_request", derive)


def test_build_reports_every_problem_together_before_any_algebra(tmp_path, capsys,
                                                                 no_derivation):
    spec = tmp_path / "lib.toml"
    spec.write_text(SPEC)
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "main.c").write_text("int main(void) { return 0; }\n")
    before = tree(tmp_path)
    assert main(["build", str(spec), "--quiet"]) == 2
    lines = errors(capsys)
    assert tree(tmp_path) == before
    # one line per problem: the kind (with its hint), the reserved input, the generator
    # table's kind, kernel 'point' against the type of kind point, the folder
    assert any("'motr'" in x and "did you mean 'motor'" in x and "bad_kind" in x
               for x in lines), lines
    assert any("input name 'for'" in x and "reserved" in x for x in lines), lines
    assert any("'rotr'" in x and "did you mean 'rotor'" in x for x in lines), lines
    assert any("'lib_point'" in x and "kind point" in x for x in lines), lines
    assert any("main.c" in x and "--force" in x for x in lines), lines
    assert len(lines) == 5, lines


def test_build_reports_collisions_and_the_folder_together(tmp_path, capsys, no_derivation):
    spec = tmp_path / "lib.toml"
    spec.write_text(SPEC.split("[[kernel]]\nname = \"bad_kind\"")[0] +
                    '[[kernel]]\nname = "point"\nexpr = "P"\nin = ["P:point"]\n'
                    '[[kernel]]\nname = "line"\nexpr = "L"\nin = ["L:line"]\n')
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "notes.txt").write_text("mine")
    assert main(["build", str(spec), "--quiet"]) == 2
    lines = errors(capsys)
    assert any("'lib_point'" in x and "kind point" in x for x in lines), lines
    assert any("'lib_line'" in x and "kind line" in x for x in lines), lines
    assert any("notes.txt" in x for x in lines), lines
    assert len(lines) == 3, lines
    assert (tmp_path / "lib" / "notes.txt").read_text() == "mine"


def test_gen_refuses_a_users_folder_before_deriving(tmp_path, capsys, no_derivation):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "main.c").write_text("x")
    argv = ["gen", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
            "--out", str(out)]
    assert main(argv) == 2
    (line,) = errors(capsys)
    assert "main.c" in line and "--force" in line
    # with --force, a user's file on the name of a library file is still refused, early
    (out / "pga3d.h").write_text("mine")
    assert main(argv + ["--force"]) == 2
    (line,) = errors(capsys)
    assert "pga3d.h" in line and "not replaced" in line
    assert tree(out) == {"main.c": b"x", "pga3d.h": b"mine"}


def test_gen_reports_names_kinds_and_folder_together(tmp_path, capsys, no_derivation):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "a.txt").write_text("x")
    assert main(["gen", "M >> P", "--dim", "3", "--in", "M:motr", "--in", "P:pont",
                 "--lang", "c,pyhton", "--out", str(out)]) == 2
    lines = errors(capsys)
    assert any("'motr'" in x and "'motor'" in x for x in lines), lines
    assert any("'pont'" in x and "'point'" in x for x in lines), lines
    assert any("'pyhton'" in x and "'python'" in x for x in lines), lines
    assert any("a.txt" in x for x in lines), lines
    assert len(lines) == 4, lines


ARTIFACT_FILES = {"target/debug/liblib.rlib": b"\x7fELF", "Cargo.lock": b"# cargo\n",
                  "__pycache__/lib.cpython-311.pyc": b"pyc", "lib.egg-info/PKG-INFO": b"x",
                  ".pytest_cache/v/cache": b"{}", "build/CMakeCache.txt": b"cmake",
                  "cmake-build-debug/Makefile": b"all:\n"}


def test_package_artifacts_never_block_a_rebuild_and_are_never_touched(tmp_path, capsys):
    spec = tmp_path / "lib.toml"
    spec.write_text('[library]\nname = "lib"\ndim = 2\nlangs = ["c", "python"]\n'
                    'out = "lib"\npackages = ["cmake", "python"]\n'
                    '[[kernel]]\nname = "join_points"\nexpr = "P & Q"\n'
                    'in = ["P:point", "Q:point"]\n')
    assert main(["build", str(spec), "--quiet"]) == 0
    out = tmp_path / "lib"
    man = json.loads((out / "manifest.json").read_text())
    assert ".gitignore" in man["files"]["all"] and ".gitignore" in man["files"]["packages"]
    ignored = (out / ".gitignore").read_text().splitlines()
    for pattern, folder in ARTIFACTS:
        assert (f"/{pattern}/" if folder else f"/{pattern}") in ignored
    for name, data in ARTIFACT_FILES.items():
        assert is_artifact(name.split("/")[0]), name
        (out / name).parent.mkdir(parents=True, exist_ok=True)
        (out / name).write_bytes(data)
    generated = tree(out)
    assert main(["build", str(spec), "--quiet"]) == 0, capsys.readouterr().err
    again = tree(out)
    assert again == generated               # the library the same, the artifacts untouched
    assert not is_artifact("main.c") and not is_artifact("lib.h")
