"""Manifest validation (pgagen.verify.manifest): verify refuses, with one line and exit 2
and before compiling or running anything, a manifest that is not an object, has ill-typed
keys, or names a path that leaves its folder."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from pgagen.verify.manifest import ManifestError, check_manifest

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "verify_pga2d"


def verify(folder: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pgagen", "verify", str(folder)],
                          capture_output=True, text=True, timeout=300, cwd=folder.parent)


@pytest.fixture
def lib(tmp_path: Path) -> Path:
    """A small generated library (C and Python) and, beside it, a trap: a Python file
    and a C header outside the folder that record it if anything runs them."""
    r = subprocess.run([sys.executable, "-m", "pgagen", "gen", "P & Q", "--dim", "2",
                        "--in", "P:point", "--in", "Q:point", "--lang", "c,python",
                        "--out", str(tmp_path / "lib")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    marker = tmp_path / "RAN"
    (tmp_path / "evil.py").write_text(f"open({str(marker)!r}, 'w').write('x')\n")
    return tmp_path / "lib"


def edit(folder: Path, change) -> None:
    path = folder / "manifest.json"
    man = json.loads(path.read_text())
    man = change(man)
    path.write_text(json.dumps(man))


def _set(path: str, value):
    def change(man):
        node = man
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node[k]
        last = keys[-1]
        if isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value
        return man
    return change


CASES = {
    "null": lambda man: None,
    "list": lambda man: [man],
    "string": lambda man: "manifest",
    "kernels_null": _set("kernels", None),
    "kernels_dict": _set("kernels", {"a": 1}),
    "kernel_null": _set("kernels.0", None),
    "kernel_name_int": _set("kernels.0.name", 5),
    "inputs_str": _set("kernels.0.inputs", "P"),
    "input_blades_str": _set("kernels.0.inputs.0.blades", "e12"),
    "output_list": _set("kernels.0.output", ["e0"]),
    "symbols_list": _set("kernels.0.symbols", ["c"]),
    "algebra_null": _set("algebra", None),
    "dim_str": _set("algebra.dim", "2"),
    "dim_big": _set("algebra.dim", 1000),
    "files_list": _set("files", ["pga2d.h"]),
    "files_int": _set("files.c", 5),
    "python_up": _set("files.python", "../evil.py"),
    "python_abs": _set("files.python", "/etc/passwd"),
    "c_abs": _set("files.c", "/etc/hostname"),
    "c_up": _set("files.c", "../../x.h"),
    "header_up": _set("kernels.0.symbols.c.header", "../evil.h"),
    "module_up": _set("kernels.0.symbols.python.module", "../evil"),
    "all_up": _set("files.all", ["../evil.py"]),
    "tilde": _set("files.c", "~/x.h"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_manifest_is_refused_before_anything_runs(lib: Path, case: str):
    edit(lib, CASES[case])
    r = verify(lib)
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error:"), r.stderr
    assert "Traceback" not in r.stderr and "manifest.json" in lines[0]
    assert not (lib.parent / "RAN").exists()


def test_symlink_out_of_the_folder_is_refused(lib: Path):
    os.symlink(lib.parent / "evil.py", lib / "sneaky.py")
    edit(lib, _set("files.python", "sneaky.py"))
    r = verify(lib)
    assert r.returncode == 2 and "outside" in r.stderr, r.stderr
    assert not (lib.parent / "RAN").exists()


def test_unreadable_manifest_is_one_line(lib: Path):
    (lib / "manifest.json").write_bytes(b"\xff\xfe{")
    r = verify(lib)
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1, r.stderr


def test_good_manifests_pass(lib: Path, tmp_path: Path):
    check_manifest(json.loads((lib / "manifest.json").read_text()), lib)
    root = Path(__file__).resolve().parents[2] / "generated"
    for d in ("pga2d", "pga3d"):
        check_manifest(json.loads((root / d / "manifest.json").read_text()), root / d)
    fx = tmp_path / "fx"
    shutil.copytree(FIXTURE, fx)
    check_manifest(json.loads((fx / "manifest.json").read_text()), fx)
    assert verify(lib).returncode == 0


def test_check_manifest_messages_name_the_key(lib: Path):
    man = json.loads((lib / "manifest.json").read_text())
    man["files"]["python"] = "../evil.py"
    with pytest.raises(ManifestError, match=r"files\.python"):
        check_manifest(man, lib)
