"""Owned output folders (pgagen.emit.writer): user files survive every --out, nothing is
written outside it, --force replaces only pgagen's recorded files, bad --out / spec out are
refused, Ctrl-C leaves nothing half-written, and templates/ ships as package data."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GEN = ["gen", "P & Q", "--dim", "3", "--in", "P:point", "--in", "Q:point"]


def pgagen(*args, cwd: Path, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pgagen", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=timeout)


def tree(d: Path) -> dict[str, bytes | None]:
    """Every entry under d (folders as None), relative paths."""
    return {str(p.relative_to(d)): (p.read_bytes() if p.is_file() else None)
            for p in sorted(d.rglob("*"))}


def one_line_error(r: subprocess.CompletedProcess) -> str:
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error:"), r.stderr
    assert "Traceback" not in r.stderr
    return lines[0]


@pytest.fixture
def user_tree(tmp_path: Path) -> Path:
    """A working folder full of a user's work: files, a subfolder, a spec."""
    w = tmp_path / "work"
    (w / "d" / "sub").mkdir(parents=True)
    (w / "d" / "main.c").write_text("int main(void) { return 0; }\n")
    (w / "d" / "sub" / "notes.txt").write_text("mine\n")
    (w / "keep.txt").write_text("keep\n")
    (w / "lib.toml").write_text('[library]\nname = "lib"\ndim = 3\nout = "lib"\n'
                                '[[kernel]]\nname = "k"\nexpr = "P & Q"\n'
                                'in = ["P:point", "Q:point"]\n')
    return w


def test_user_files_survive_gen_into_their_folder(user_tree: Path):
    before = tree(user_tree)
    msg = one_line_error(pgagen(*GEN, "--out", "d", cwd=user_tree))
    assert "main.c" in msg and "--force" in msg
    assert tree(user_tree) == before


@pytest.mark.parametrize("out", ["", ".", "./", "..", "../..", "/", "~", "~/x", "d/.."])
def test_out_that_would_replace_the_working_folder_is_refused(user_tree: Path, out: str):
    before, outside = tree(user_tree), tree(user_tree.parent)
    one_line_error(pgagen(*GEN, "--out", out, cwd=user_tree))
    assert tree(user_tree) == before and tree(user_tree.parent) == outside


@pytest.mark.parametrize("out", ["", ".", "..", "../..", "/tmp", "~", "~/lib", "../x",
                                 "sub/../..", "/abs/lib", "a\\\\b"])
def test_spec_out_stays_inside_the_spec_folder(user_tree: Path, out: str):
    spec = user_tree / "lib.toml"
    spec.write_text(spec.read_text().replace('out = "lib"', f'out = "{out}"'))
    before, outside = tree(user_tree), tree(user_tree.parent)
    msg = one_line_error(pgagen("build", str(spec), cwd=user_tree))
    assert "lib.toml" in msg and "'out'" in msg
    assert tree(user_tree) == before and tree(user_tree.parent) == outside


def test_build_refuses_spec_folder_as_out_but_allows_explicit_out_elsewhere(user_tree: Path,
                                                                              tmp_path):
    before = tree(user_tree)
    for out in (".", str(user_tree), str(user_tree.parent)):
        one_line_error(pgagen("build", "lib.toml", "--out", out, cwd=user_tree))
    assert tree(user_tree) == before
    elsewhere = tmp_path / "elsewhere" / "lib"
    r = pgagen("build", "lib.toml", "--out", str(elsewhere), "--quiet", cwd=user_tree)
    assert r.returncode == 0, r.stderr
    assert (elsewhere / "lib.h").is_file() and tree(user_tree) == before


@pytest.mark.parametrize("args", [["--prefix", "../x"], ["--prefix", "/tmp/x"],
                                  ["--prefix", "a b"], ["--name", "../evil"],
                                  ["--name", "a-b"]])
def test_names_are_never_paths(user_tree: Path, args):
    before, outside = tree(user_tree), tree(user_tree.parent)
    one_line_error(pgagen(*GEN, "--out", "new", *args, cwd=user_tree))
    assert tree(user_tree) == before and tree(user_tree.parent) == outside


@pytest.mark.parametrize("name", ["../evil", "/abs", "a-b", "a b", "x/y"])
def test_library_name_is_never_a_path(user_tree: Path, name: str):
    spec = user_tree / "lib.toml"
    spec.write_text(spec.read_text().replace('name = "lib"', f'name = "{name}"'))
    before, outside = tree(user_tree), tree(user_tree.parent)
    msg = one_line_error(pgagen("build", str(spec), cwd=user_tree))
    assert "'name'" in msg
    assert tree(user_tree) == before and tree(user_tree.parent) == outside


def test_manifest_lists_every_file_written_and_regeneration_replaces_only_those(user_tree):
    r = pgagen(*GEN, "--out", "o", cwd=user_tree)
    assert r.returncode == 0, r.stderr
    o = user_tree / "o"
    man = json.loads((o / "manifest.json").read_text())
    assert sorted(man["files"]["all"]) == sorted(p.name for p in o.iterdir())
    # again (owned, nothing else there): fine without --force
    assert pgagen(*GEN, "--out", "o", cwd=user_tree).returncode == 0
    # a user file appears: refused without --force, untouched with it
    (o / "mine.c").write_text("user\n")
    (o / "extra").mkdir()
    before = tree(o)
    one_line_error(pgagen(*GEN, "--out", "o", "--lang", "c", cwd=user_tree))
    assert tree(o) == before
    r = pgagen(*GEN, "--out", "o", "--lang", "c", "--force", cwd=user_tree)
    assert r.returncode == 0, r.stderr
    now = tree(o)
    assert now["mine.c"] == b"user\n" and now["extra"] is None
    # stale files of the previous generation (the other languages) were removed; only the
    # recorded ones
    man = json.loads((o / "manifest.json").read_text())
    assert set(now) == set(man["files"]["all"]) | {"mine.c", "extra"}
    assert "pga3d.rs" not in now and "pga3d.h" in now
    # no temporary folder left behind anywhere
    assert not [p for p in user_tree.rglob(".pgagen-tmp-*")]


def test_force_never_overwrites_a_file_pgagen_did_not_write(user_tree: Path):
    d = user_tree / "d"
    (d / "pga3d.h").write_text("/* the user's own header */\n")
    before = tree(d)
    msg = one_line_error(pgagen(*GEN, "--out", "d", "--force", cwd=user_tree))
    assert "pga3d.h" in msg
    assert tree(d) == before


def test_force_into_a_foreign_folder_leaves_every_user_file(user_tree: Path):
    before = tree(user_tree / "d")
    r = pgagen(*GEN, "--out", "d", "--force", cwd=user_tree)
    assert r.returncode == 0, r.stderr
    after = tree(user_tree / "d")
    assert {k: v for k, v in after.items() if k in before} == before
    man = json.loads((user_tree / "d" / "manifest.json").read_text())
    assert set(after) - set(before) == set(man["files"]["all"])


def test_a_tampered_manifest_cannot_make_pgagen_delete_outside(user_tree: Path):
    assert pgagen(*GEN, "--out", "o", cwd=user_tree).returncode == 0
    mpath = user_tree / "o" / "manifest.json"
    man = json.loads(mpath.read_text())
    man["files"]["all"] += ["../keep.txt", "/etc/hostname", "..", "sub/x"]
    mpath.write_text(json.dumps(man))
    r = pgagen(*GEN, "--out", "o", "--lang", "python", cwd=user_tree)
    assert r.returncode == 0, r.stderr
    assert (user_tree / "keep.txt").read_text() == "keep\n"


def test_out_that_is_a_file_or_symlink_is_refused(user_tree: Path):
    os.symlink(user_tree / "d", user_tree / "link")
    for out in ("keep.txt", "link"):
        before = tree(user_tree)
        one_line_error(pgagen(*GEN, "--out", out, cwd=user_tree))
        assert tree(user_tree) == before


def test_ctrl_c_during_build_exits_with_one_line_and_writes_nothing(tmp_path: Path):
    """SIGINT while the parallel build compiles: exit 130 (or 2), one line, no output
    folder and no temporary folder."""
    spec = tmp_path / "big.toml"
    slow = "".join(f'[[kernel]]\nname = "k{i}"\nexpr = "{e}"\nin = ["M:motor", "P:point"]\n'
                   for i, e in enumerate(["M >> M >> M >> P", "M >> P >> M >> P",
                                          "(M >> M) >> (M >> P)", "M >> M >> M >> M",
                                          "M >> (M >> M) >> P", "M >> P >> P >> M"]))
    # 4D general motors: each kernel takes seconds even with a warm ideal cache, so the
    # build is still compiling when the signal comes
    spec.write_text('[library]\nname = "big"\ndim = 4\nout = "big"\n' + slow)
    proc = subprocess.Popen([sys.executable, "-m", "pgagen", "build", str(spec)],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    time.sleep(3)
    assert proc.poll() is None, "the build ended before Ctrl-C"
    os.killpg(proc.pid, signal.SIGINT)        # as a terminal's Ctrl-C: the whole group
    out, err = proc.communicate(timeout=60)
    assert proc.returncode in (130, 2), (proc.returncode, err)
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error:"), err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.toml"]


def test_templates_are_package_data():
    """pyproject maps templates/ to pgagen.templates and lists every package under pgagen/;
    an installed layout (templates inside the package) is found by the emitter."""
    conf = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert conf["package-dir"]["pgagen.templates"] == "templates"
    packages = {str(p.parent.relative_to(ROOT)).replace(os.sep, ".")
                for p in (ROOT / "pgagen").rglob("__init__.py")}
    assert packages | {"pgagen.templates"} == set(conf["packages"])
    globs = conf["package-data"]["pgagen.templates"]
    tpl = ROOT / "templates"
    shipped = {p for g in globs for p in tpl.glob(g)}
    assert shipped == {p for p in tpl.rglob("*") if p.is_file()}


def test_installed_layout_finds_its_templates(tmp_path: Path):
    """What `pip install .` produces (templates inside the package, no checkout beside it)
    renders a library."""
    import shutil

    site = tmp_path / "site"
    shutil.copytree(ROOT / "pgagen", site / "pgagen",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "templates", site / "pgagen" / "templates")
    env = dict(os.environ, PYTHONPATH=str(site))
    r = subprocess.run([sys.executable, "-m", "pgagen", *GEN, "--out", "o"], cwd=tmp_path,
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "o" / "pga3d.h").is_file()
    r = subprocess.run([sys.executable, "-c", "import pgagen.emit.library as L; "
                        "print(L.template_dir())"], cwd=tmp_path, env=env,
                       capture_output=True, text=True)
    assert Path(r.stdout.strip()) == site / "pgagen" / "templates"
