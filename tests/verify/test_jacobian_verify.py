"""`pgagen verify` on derivative kernels (docs/design.md §14, docs/jacobians.md): the
entries pass against central differences of the reference in every language, and a
library whose entries are wrong fails — a sign flipped, two columns swapped, a Jacobian
that is off by a factor 2 (the δ/2 convention)."""

from __future__ import annotations

import re
import shutil

import pytest

from helpers import HAVE
from pgagen.cli import main
from pgagen.verify.driver import verify_dir

KERNELS = [
    ("pose", "withvalue(dleft(M >> P, M))", ["M:motor", "P:point"],
     ["M:normalized", "P:unit"]),
    ("pose_right", "dright(M >> P, M)", ["M:motor", "P:point"], ["M:normalized", "P:unit"]),
    ("join_by_first", "diff(P & Q, P)", ["P:point", "Q:point"], []),
]


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """A 2D library of the kernels, one `pgagen gen` per kernel merged by a spec build."""
    root = tmp_path_factory.mktemp("jac")
    spec = ['[library]\nname = "pga2d"\ndim = 2\nout = "lib"\n'
            'langs = ["c", "rust", "glsl", "python"]\n']
    for name, expr, ins, assume in KERNELS:
        spec.append(f'[[kernel]]\nname = "{name}"\nexpr = "{expr}"\n'
                    f'in = {ins!r}\nassume = {assume!r}\n'.replace("'", '"'))
    (root / "lib.toml").write_text("\n".join(spec))
    assert main(["build", str(root / "lib.toml")]) == 0
    return root / "lib"


def test_every_language_passes(library):
    report = verify_dir(library, samples=24, out=None)
    langs = {r.lang for r in report.rows}
    assert {"python"} <= langs and report.failed == 0, report.format()
    assert report.passed == len(KERNELS) * len(langs)
    for lang in ("c", "rust", "glsl"):
        assert lang in langs or not HAVE[lang]


def _broken(library, tmp_path, edit) -> str:
    folder = tmp_path / "lib"
    shutil.copytree(library, folder)
    path = folder / "pga2d.py"
    text = path.read_text()
    new = edit(text)
    assert new != text
    path.write_text(new)
    report = verify_dir(folder, langs=["python"], samples=24, out=None)
    return report


def _pose_return(text: str) -> tuple[str, list[str]]:
    line = re.search(r"def pose\(M, P\):.*?return _make\(PoseOut, (.*?)\)\n", text, re.S)
    return line.group(1), [a.strip() for a in line.group(1).split(",")]


@pytest.mark.parametrize("mutation", ["sign", "swap", "half"])
def test_wrong_entries_fail(library, tmp_path, mutation):
    def edit(text):
        old, args = _pose_return(text)
        value, entries = args[:3], args[3:]         # 2D point: e12, e20, e01; then 3 x 3
        if mutation == "sign":
            k = next(i for i, e in enumerate(entries) if e not in ("0.0", "-0.0"))
            entries[k] = f"-({entries[k]})"
        elif mutation == "swap":
            entries[3:6] = [entries[4], entries[3], entries[5]]
        else:
            entries = [f"0.5 * ({e})" for e in entries]
        return text.replace(old, ", ".join(value + entries))
    report = _broken(library, tmp_path, edit)
    row = report.row("pose", "python")
    assert not row.ok and "worst: sample" in row.message, row
    assert report.row("pose_right", "python").ok and report.row("join_by_first", "python").ok
