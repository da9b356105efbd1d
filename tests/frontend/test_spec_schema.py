"""The spec schema (pgagen.frontend.spec): every malformed field gives exit status 2, one
line naming the file and the key, no traceback, nothing written; good specs load typed."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from pgagen.frontend.spec import SpecError, load_spec

HEAD = '[library]\nname = "lib"\ndim = 3\nout = "lib"\n'
KERNEL = '[[kernel]]\nname = "k"\nexpr = "P & Q"\nin = ["P:point", "Q:point"]\n'

#: case -> (spec text, words the one-line message must contain)
BAD = {
    "dim_list": (HEAD.replace("dim = 3", "dim = [3]") + KERNEL, ["'dim'", "integer"]),
    "dim_float": (HEAD.replace("dim = 3", "dim = 3.7") + KERNEL, ["'dim'", "3.7"]),
    "dim_bool": (HEAD.replace("dim = 3", "dim = true") + KERNEL, ["'dim'"]),
    "dim_1000": (HEAD.replace("dim = 3", "dim = 1000") + KERNEL, ["'dim'", "1..8"]),
    "dim_0": (HEAD.replace("dim = 3", "dim = 0") + KERNEL, ["'dim'", "1..8"]),
    "dim_missing": (HEAD.replace("dim = 3\n", "") + KERNEL, ["'dim'", "missing"]),
    "name_int": (HEAD.replace('name = "lib"', "name = 5") + KERNEL, ["'name'"]),
    "name_path": (HEAD.replace('name = "lib"', 'name = "../evil"') + KERNEL, ["'name'"]),
    "name_dash": (HEAD.replace('name = "lib"', 'name = "my-lib"') + KERNEL, ["'name'"]),
    "out_int": (HEAD.replace('out = "lib"', "out = 5") + KERNEL, ["'out'", "string"]),
    "scalar": (HEAD + 'scalar = "quad"\n' + KERNEL, ["'scalar'", "quad"]),
    "langs_str": (HEAD + 'langs = "c"\n' + KERNEL, ["'langs'", "list"]),
    "langs_bad": (HEAD + 'langs = ["c", "cobol"]\n' + KERNEL, ["'langs'", "cobol"]),
    "profile": (HEAD + "profile = 3\n" + KERNEL, ["'profile'"]),
    "lib_unknown": (HEAD + "nmae = 1\n" + KERNEL, ["'nmae'", "unknown key"]),
    "table_unknown": (HEAD + KERNEL + "[kernels]\nx = 1\n", ["'kernels'", "unknown table"]),
    "kernel_table": (HEAD + '[kernel]\nname = "k"\nexpr = "P"\nin = ["P:point"]\n',
                     ["[[kernel]]"]),
    "expr_int": (HEAD + KERNEL.replace('"P & Q"', "5"), ["'expr'", "string"]),
    "kname_int": (HEAD + KERNEL.replace('name = "k"', "name = 5"), ["'name'"]),
    "kname_path": (HEAD + KERNEL.replace('name = "k"', 'name = "../k"'), ["kernel name"]),
    "in_string": (HEAD + KERNEL.replace('["P:point", "Q:point"]', '"A:motor"'),
                  ["'in'", "list"]),
    "in_int": (HEAD + KERNEL.replace('["P:point", "Q:point"]', '[1, 2]'), ["'in'"]),
    "in_missing": (HEAD + '[[kernel]]\nname = "k"\nexpr = "P"\n', ["'in'", "missing"]),
    "in_reserved": (HEAD + KERNEL.replace('"P:point"', '"int:point"')
                    .replace('"P & Q"', '"int & Q"'), ["'int'", "reserved"]),
    "in_kind": (HEAD + KERNEL.replace('"P:point"', '"P:motr"'), ["motr"]),
    "asume": (HEAD + KERNEL + 'asume = ["P:unit"]\n', ["'asume'", "unknown key", "#1"]),
    "assume_str": (HEAD + KERNEL + 'assume = "P:unit"\n', ["'assume'", "list"]),
    "assume_bad": (HEAD + KERNEL + 'assume = ["P:round"]\n', ["P:round"]),
    "assume_undeclared": (HEAD + KERNEL + 'assume = ["Z:unit"]\n', ["'Z'"]),
    "batch_str": (HEAD + KERNEL + 'batch = "yes"\n', ["'batch'"]),
    "batch_name": (HEAD + KERNEL + 'batch = ["Z"]\n', ["'batch'", "'Z'"]),
    "bad_expr": (HEAD + KERNEL.replace('"P & Q"', '"P &"'), ["kernel 'k'"]),
    "products_ops": (HEAD + '[[products]]\nops = ["nope"]\nkinds = ["point"]\n',
                     ["'ops'", "nope"]),
    "products_kinds_str": (HEAD + '[[products]]\nops = ["gp"]\nkinds = "point"\n',
                           ["'kinds'", "list"]),
    "products_unknown": (HEAD + '[[products]]\nops = ["gp"]\nkinds = ["point"]\nx = 1\n',
                         ["'x'"]),
    "sandwich_missing": (HEAD + '[[sandwiches]]\nversors = ["motor"]\n', ["'kinds'"]),
    "unary_op": (HEAD + '[[unary]]\nops = ["explode"]\nkinds = ["motor"]\n', ["explode"]),
    "duplicate": (HEAD + KERNEL + KERNEL, ["duplicate"]),
    "collision": (HEAD + KERNEL.replace('name = "k"', 'name = "point"'), ["collides"]),
    "batch_collision": (HEAD + KERNEL + "batch = true\n"
                        + KERNEL.replace('name = "k"', 'name = "k_setup"'), ["k_setup"]),
    "not_toml": ("[library\n", ["lib.toml"]),
    "no_library": (KERNEL, ["[library]"]),
}


def run_build(tmp_path: Path, text: bytes | str) -> subprocess.CompletedProcess:
    spec = tmp_path / "lib.toml"
    spec.write_bytes(text if isinstance(text, bytes) else text.encode())
    return subprocess.run([sys.executable, "-m", "pgagen", "build", str(spec)],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)


@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_spec_field_is_one_line_exit_2_nothing_written(tmp_path, case):
    text, words = BAD[case]
    t0 = time.monotonic()
    r = run_build(tmp_path, text)
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error:"), r.stderr
    assert "Traceback" not in r.stderr and r.stdout == ""
    assert "lib.toml" in lines[0]
    for w in words:
        assert w in lines[0], lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lib.toml"]
    if case == "dim_1000":              # the range check comes before any allocation
        assert time.monotonic() - t0 < 60


def test_non_utf8_spec_is_one_line(tmp_path):
    r = run_build(tmp_path, b"\xff\xfe[library]\n")
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1


def test_good_spec_loads_typed(tmp_path):
    spec = tmp_path / "lib.toml"
    spec.write_text(HEAD + 'scalar = "float"\nlangs = ["c", "python"]\n' + KERNEL
                    + 'assume = ["P:unit"]\nbatch = ["Q"]\n'
                    + '[[products]]\nops = ["join"]\nkinds = ["point"]\nassume = ["unit"]\n')
    s = load_spec(spec)
    assert (s.name, s.dim, s.scalar, s.langs) == ("lib", 3, "float", ["c", "python"])
    assert s.out_dir() == (tmp_path / "lib").resolve()
    names = [k.name for k, _ in s.kernels]
    assert names == ["k", "join_point_point"]
    k, required = s.kernels[0]
    assert required and k.inputs == [("P", "point"), ("Q", "point")]
    assert k.assumptions == [("P", "unit")] and s.batch == {"k": ["Q"]}
    assert s.kernels[1][0].assumptions == [("a", "unit"), ("b", "unit")]


def test_the_standard_specs_load():
    root = Path(__file__).resolve().parents[2] / "generated"
    for spec in root.glob("*.toml"):
        s = load_spec(spec)
        assert s.kernels and s.out_dir().parent == root


def test_spec_error_is_a_value_error_with_one_line(tmp_path):
    spec = tmp_path / "lib.toml"
    spec.write_text(HEAD.replace("dim = 3", 'dim = "3"'))
    with pytest.raises(SpecError) as err:
        load_spec(spec)
    assert "\n" not in str(err.value) and "'dim'" in str(err.value)
