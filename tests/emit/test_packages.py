"""Ready packages (pgagen/emit/packages.py): the committed libraries are a
Rust crate, a CMake INTERFACE target and a pip-installable Python project, each built here
by its own tool (cargo --offline, cmake + a consumer project, pip into a fresh venv) on a
copy of generated/pga3d; the numbers the consumers print are checked against the reference
evaluator (pgagen.reference)."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.frontend.spec import SpecError, parse_spec
from pgagen.reference.evaluator import evaluate_named

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
LIB = GENERATED / "pga3d"
MANIFEST = json.loads((LIB / "manifest.json").read_text())
KERNELS = {k["name"]: k for k in MANIFEST["kernels"]}
FIELD = dict(zip(MANIFEST["algebra"]["basis"], MANIFEST["algebra"]["field_names"]))
PACKAGE_FILES = {"rust": ["Cargo.toml", "pga3d_abi_test.rs", "pga3d_tests.rs"],
                 "cmake": ["CMakeLists.txt"],
                 "python": ["pyproject.toml"]}

#: inputs of the consumers' calls: a unit line through (0, 0, 0) along (2, 3, 6)/7, 0.8 rad
LINE = {"e23": 2 / 7, "e31": 3 / 7, "e12": 6 / 7, "e01": 0.0, "e02": 0.0, "e03": 0.0}
CALLS = [("point_from_coords", {"x": {"1": 1.5}, "y": {"1": -2.0}, "z": {"1": 0.25}}),
         ("rotor_from_line_angle", {"L": LINE, "phi": {"1": 0.8}})]


def _run(cmd, cwd=None, env=None, timeout=600):
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r.stdout


def _copy(tmp_path: Path, name: str = "pga3d") -> Path:
    dst = tmp_path / name
    shutil.copytree(LIB, dst)
    return dst


def _reference(kernel: str, inputs: dict) -> dict[str, float]:
    """The reference's value of each output field of a manifest kernel on named inputs."""
    k = KERNELS[kernel]
    fields = k["output"]["fields"]
    vals = evaluate_named(k["expr"], MANIFEST["algebra"]["dim"], inputs, fields)
    return {FIELD[b]: float(np.asarray(v).reshape(-1)[0]) for b, v in zip(fields, vals)}


def _assert_printed(out: str, kernel: str, inputs: dict) -> None:
    """Lines ``<kernel> <field> <value>`` printed by a consumer match the reference."""
    want = _reference(kernel, inputs)
    got = {m[1]: float(m[2]) for m in re.finditer(rf"^{kernel} (\w+) (\S+)$", out, re.M)}
    assert set(got) == set(want), (kernel, out)
    for f, w in want.items():
        assert math.isclose(got[f], w, rel_tol=1e-12, abs_tol=1e-12), (kernel, f, got[f], w)


# -- the spec keys and the manifest --------------------------------------------------------

def test_manifest_lists_every_package_file_and_they_exist():
    listed = MANIFEST["files"]["packages"]
    # and the .gitignore of the package tools' build artifacts
    assert listed == sorted([".gitignore", *(f for fs in PACKAGE_FILES.values() for f in fs)])
    for name in listed:
        assert (LIB / name).is_file(), name
    cargo = (LIB / "Cargo.toml").read_text()
    assert f'path = "{MANIFEST["files"]["rust"]}"' in cargo
    assert f'py-modules = ["pga3d"]' in (LIB / "pyproject.toml").read_text()
    assert "add_library(pga3d INTERFACE)" in (LIB / "CMakeLists.txt").read_text()


SPEC = """[library]
name = "tiny"
dim = 3
langs = {langs}
{extra}

[[kernel]]
name = "point_from_coords"
expr = "e123 + x*e032 + y*e013 + z*e021"
in = ["x:scalar", "y:scalar", "z:scalar"]
"""


@pytest.mark.parametrize("extra,langs,message", [
    ('packages = ["rust", "npm"]', '["c", "rust"]', "key 'packages': unknown value 'npm'"),
    ('packages = ["python"]', '["c", "rust"]', "package 'python' needs language 'python'"),
    ('packages = "rust"', '["c", "rust"]', "'packages' must be a list"),
    ('packages = ["cmake"]\nversion = "1.x"', '["c"]', "version must be numbers"),
])
def test_bad_package_keys_are_one_line_errors_and_write_nothing(tmp_path, capsys, extra,
                                                                langs, message):
    spec = tmp_path / "tiny.toml"
    spec.write_text(SPEC.format(langs=langs, extra=extra))
    out = tmp_path / "out"
    assert main(["build", str(spec), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err
    assert not out.exists()


def test_packages_key_is_parsed():
    base = '[library]\nname = "x"\ndim = 3\n'
    with pytest.raises(SpecError, match="'packages' must be a list"):
        parse_spec(base + 'packages = "rust"\n')
    with pytest.raises(SpecError, match="packages"):
        parse_spec(base + 'packages = ["conda"]\n')
    spec = parse_spec(base + 'packages = ["rust", "cmake"]\nversion = "1.2.3"\n')
    assert spec.packages == ["rust", "cmake"] and spec.version == "1.2.3"


def test_without_the_key_no_package_is_written(tmp_path):
    spec = tmp_path / "tiny.toml"
    spec.write_text(SPEC.format(langs='["c", "rust", "python"]', extra='version = "2.1.0"'))
    assert main(["build", str(spec), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    names = {p.name for p in (tmp_path / "out").iterdir()}
    assert not names & {"Cargo.toml", "CMakeLists.txt", "pyproject.toml", "tiny_tests.rs",
                        "tiny_abi_test.rs"}
    assert "packages" not in json.loads((tmp_path / "out" / "manifest.json").read_text())["files"]


# -- Rust: cargo build / cargo test --offline, once for the module ---------------------------

@pytest.fixture(scope="module")
def crate(tmp_path_factory):
    if shutil.which("cargo") is None:
        pytest.skip("cargo not installed")
    tmp = tmp_path_factory.mktemp("crate")
    folder = _copy(tmp)
    env = dict(os.environ, CARGO_TARGET_DIR=str(tmp / "target"), CARGO_TERM_COLOR="never")
    _run(["cargo", "build", "--offline", "--quiet"], cwd=folder, env=env)
    test_out = _run(["cargo", "test", "--offline", "--quiet"], cwd=folder, env=env)
    return folder, env, test_out


def test_crate_builds_and_its_abi_and_reference_tests_pass(crate):
    folder, _, out = crate
    counts = [int(n) for n in re.findall(r"test result: ok\. (\d+) passed", out)]
    abi = len(re.findall(r"^#\[test\]", (folder / "pga3d_abi_test.rs").read_text(), re.M))
    # the ABI test, and one reference test per kernel (every kernel of pga3d)
    assert abi in counts and len(MANIFEST["kernels"]) in counts, out[-2000:]
    assert "batch_checks_lengths" in (folder / "pga3d_abi_test.rs").read_text()


def test_crate_tests_hold_reference_values_and_can_fail(crate):
    """A baked value is the reference's (recomputed here), and a wrong one fails cargo test
    with the kernel's name."""
    folder, env, _ = crate
    tests = folder / "pga3d_tests.rs"
    text = tests.read_text()
    block = re.search(r"fn rotor_from_line_angle_matches_reference\(\) \{(.*?)\n\}\n", text,
                      re.S).group(1)
    num = r"(-?[0-9.]+(?:e[-+]?\d+)?)"
    cases = block.split("\n    {\n")[1:]
    assert cases
    for case in cases:
        line = dict(re.findall(rf"(e\d+):\s*{num}", re.search(r"lib::\w+\s*\{(.*?)\}", case,
                                                             re.S).group(1)))
        # a plain f64 (the one ABI) or a one-field struct (before it)
        phi = float(re.search(rf"let a1(?:: f64)? = (?:lib::\w+ \{{ s: )?{num}", case).group(1))
        want = _reference("rotor_from_line_angle",
                          {"L": {b: float(v) for b, v in line.items()}, "phi": {"1": phi}})
        baked = {f: float(v) for f, v in re.findall(
            rf'check\(\s*"rotor_from_line_angle",\s*"(\w+)",\s*r\.\w+,\s*{num}', case)}
        assert set(baked) == set(want)
        for f in want:
            assert math.isclose(baked[f], want[f], rel_tol=1e-11, abs_tol=1e-12), f
    pattern = re.compile(rf'(check\(\s*"rotor_from_line_angle",\s*"\w+",\s*r\.\w+,\s*){num}')
    tests.write_text(pattern.sub(lambda m: m[1] + repr(float(m[2]) + 1e-3), text, count=1))
    try:
        r = subprocess.run(["cargo", "test", "--offline", "--quiet"], cwd=folder, env=env,
                           capture_output=True, text=True, timeout=600)
    finally:
        tests.write_text(text)
    assert r.returncode != 0
    assert "rotor_from_line_angle_matches_reference" in r.stdout + r.stderr


# -- CMake: an INTERFACE target, add_subdirectory and find_package ----------------------------

def _c_arg(kernel: str, i: int, values: dict) -> str:
    typ = KERNELS[kernel]["symbols"]["c"]["input_types"][i]
    if typ in ("double", "float"):
        return repr(values["1"])
    return f"({typ}){{" + ", ".join(f".{FIELD[b]} = {v!r}" for b, v in values.items()) + "}"


def _c_consumer() -> str:
    lines = ["#include <stdio.h>", '#include "pga3d.h"', "int main(void) {"]
    for kernel, inputs in CALLS:
        sym = KERNELS[kernel]["symbols"]["c"]
        args = ", ".join(_c_arg(kernel, i, v) for i, v in enumerate(inputs.values()))
        lines.append(f"    {{ {sym['output_type']} r = {sym['function']}({args});")
        for b in KERNELS[kernel]["output"]["fields"]:
            lines.append(f'      printf("{kernel} {FIELD[b]} %.17g\\n", r.{FIELD[b]});')
        lines.append("    }")
    return "\n".join(lines + ["    return 0;", "}", ""])


#: the C++ header's operators over the C kernels: exp(B) >> P is motor_on_point
MAIN_CPP = """#include <cstdio>
#include "pga3d.hpp"
int main() {
    pga3d_line B = {0.0, 0.0, 0.5, 1.0, 0.0, 0.0};
    pga3d_point P = pga3d_exp_bivector(B) >> pga3d_point_from_coords(1.0, 2.0, 3.0);
    std::printf("%.17g %.17g %.17g %.17g\\n", P.e123, P.e032, P.e013, P.e021);
    return 0;
}
"""


def _check_cpp(build: Path) -> None:
    if "cpp" not in MANIFEST["files"]:
        return
    got = [float(x) for x in _run([str(build / "app_cpp")]).split()]
    motor = KERNELS["exp_bivector"]["output"]["fields"]
    M = dict(zip(motor, evaluate_named("exp(B)", 3, {"B": {"e12": 0.5, "e01": 1.0}}, motor)))
    want = evaluate_named("M >> P", 3, {"M": M, "P": {"e123": 1.0, "e032": 1.0, "e013": 2.0,
                                                       "e021": 3.0}},
                          ["e123", "e032", "e013", "e021"])
    assert np.allclose(got, np.asarray(want, float).ravel(), rtol=1e-12, atol=1e-12), got


def _cmake_project(folder: Path, find: str) -> None:
    folder.mkdir()
    (folder / "main.c").write_text(_c_consumer())
    langs = "C CXX" if "cpp" in MANIFEST["files"] else "C"
    extra = ""
    if "cpp" in MANIFEST["files"]:
        (folder / "main.cpp").write_text(MAIN_CPP)
        extra = ("add_executable(app_cpp main.cpp)\n"
                 "target_link_libraries(app_cpp PRIVATE pga3d::pga3d)\n"
                 "set_target_properties(app_cpp PROPERTIES CXX_STANDARD 17)\n")
    (folder / "CMakeLists.txt").write_text(
        f"cmake_minimum_required(VERSION 3.14)\nproject(consumer {langs})\n{find}\n"
        "add_executable(app main.c)\ntarget_link_libraries(app PRIVATE pga3d::pga3d)\n" + extra)


def _cmake_build(src: Path, build: Path, *defs: str) -> None:
    _run(["cmake", "-S", str(src), "-B", str(build), *defs], timeout=300)
    _run(["cmake", "--build", str(build)], timeout=300)


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not installed")
def test_cmake_target_builds_a_consumer_by_add_subdirectory_and_by_find_package(tmp_path):
    lib = _copy(tmp_path)
    sub = tmp_path / "sub"
    _cmake_project(sub, f'add_subdirectory("{lib}" pga3d)')
    _cmake_build(sub, tmp_path / "sub-build")
    out = _run([str(tmp_path / "sub-build" / "app")])
    for kernel, inputs in CALLS:
        _assert_printed(out, kernel, inputs)
    _check_cpp(tmp_path / "sub-build")
    # install the target, then a consumer that only knows the install prefix
    prefix = tmp_path / "prefix"
    _run(["cmake", "-S", str(lib), "-B", str(tmp_path / "lib-build"),
          f"-DCMAKE_INSTALL_PREFIX={prefix}"], timeout=300)
    _run(["cmake", "--install", str(tmp_path / "lib-build")], timeout=300)
    assert (prefix / "include" / "pga3d.h").is_file()
    found = tmp_path / "found"
    _cmake_project(found, "find_package(pga3d 0.1 REQUIRED CONFIG)")
    _cmake_build(found, tmp_path / "found-build", f"-DCMAKE_PREFIX_PATH={prefix}")
    out = _run([str(tmp_path / "found-build" / "app")])
    for kernel, inputs in CALLS:
        _assert_printed(out, kernel, inputs)
    _check_cpp(tmp_path / "found-build")
    assert (prefix / "include" / "pga3d.hpp").is_file() or "cpp" not in MANIFEST["files"]


# -- Python: pip install into a fresh venv ---------------------------------------------------

PY_CONSUMER = """
import json, sys
import pga3d
data = json.load(open(sys.argv[1]))
calls, kernels, field = data["calls"], data["kernels"], data["field"]
print("module", pga3d.__file__)
for name, inputs in calls:
    k = kernels[name]
    sym = k["symbols"]["python"]
    args = []
    for spec, vals in zip(k["inputs"], inputs.values()):
        typ = (sym.get("input_types") or [None] * len(k["inputs"]))[len(args)]
        if typ is None:            # a sequence of the coefficients the kernel reads
            args.append([vals[b] for b in spec["blades"]])
        elif typ == "float":
            args.append(vals["1"])
        else:                      # the kind's NamedTuple, every field
            args.append(getattr(pga3d, typ)(*[vals.get(b, 0.0) for b in spec["fields"]]))
    r = tuple(getattr(pga3d, sym["function"])(*args))
    out = k["output"]["fields"] if len(r) == len(k["output"]["fields"]) else k["output"]["blades"]
    for b, v in zip(out, r):
        print(name, field[b], repr(float(v)))
"""


def test_python_package_installs_with_pip_into_a_fresh_venv(tmp_path):
    lib = _copy(tmp_path)
    venv = tmp_path / "venv"
    # the fresh venv sees the system's numpy (the module's one dependency), not pgagen
    _run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], timeout=300)
    py = venv / "bin" / "python"
    _run([str(py), "-m", "pip", "install", "--quiet", "--no-deps", str(lib)], timeout=600)
    shutil.rmtree(lib)                              # the installed copy must stand alone
    (tmp_path / "consumer.py").write_text(PY_CONSUMER)
    (tmp_path / "data.json").write_text(json.dumps(
        {"calls": CALLS, "kernels": {k: KERNELS[k] for k, _ in CALLS}, "field": FIELD}))
    out = _run([str(py), str(tmp_path / "consumer.py"), str(tmp_path / "data.json")],
               cwd=tmp_path / "venv")
    assert re.search(r"^module .*/venv/lib/python[\d.]+/site-packages/pga3d\.py$", out, re.M), out
    for kernel, inputs in CALLS:
        want = _reference(kernel, inputs)
        got = {m[1]: float(m[2]) for m in re.finditer(rf"^{kernel} (\w+) (\S+)$", out, re.M)}
        assert got, out
        for f, v in got.items():
            assert math.isclose(v, want[f], rel_tol=1e-12, abs_tol=1e-12), (kernel, f, v)


def test_crate_is_clippy_and_rustfmt_clean(crate):
    """The whole crate, its two tests included: `cargo clippy --all-targets -D warnings`
    and rustfmt --check."""
    folder, env, _ = crate
    if shutil.which("cargo-clippy") is None and shutil.which("clippy-driver") is None:
        pytest.skip("clippy not installed")
    _run(["cargo", "clippy", "--offline", "--all-targets", "--quiet", "--", "-D", "warnings"],
         cwd=folder, env=env)
    if shutil.which("rustfmt"):
        _run(["rustfmt", "--check", "--edition", "2021", "pga3d_abi_test.rs", "pga3d_tests.rs"],
             cwd=folder)
