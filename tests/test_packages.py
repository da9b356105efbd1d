"""Ready packages (issue 13, item 6): generated/pga3d carries a Cargo crate, a CMake
INTERFACE target and a pip-installable pyproject (spec key ``packages``); each is built by
its own tool here, from a copy of the folder."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from pgagen.frontend.spec import SpecError, parse_spec

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "generated" / "pga3d"


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900, **kw)
    assert r.returncode == 0, f"{cmd}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r


@pytest.fixture
def lib_copy(tmp_path) -> Path:
    dst = tmp_path / "pga3d"
    shutil.copytree(LIB, dst)
    return dst


@pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo not installed")
def test_cargo_builds_and_tests_the_crate(lib_copy):
    _run(["cargo", "build", "--offline", "--quiet"], cwd=lib_copy)
    out = _run(["cargo", "test", "--offline", "--quiet"], cwd=lib_copy)
    assert "test result: ok" in out.stdout
    assert "batch_checks_lengths" in (lib_copy / "pga3d_abi_test.rs").read_text()


CMAKE_CONSUMER = """cmake_minimum_required(VERSION 3.14)
project(consumer C CXX)
{find}
add_executable(use_c main.c)
target_link_libraries(use_c PRIVATE pga3d::pga3d)
add_executable(use_cpp main.cpp)
target_link_libraries(use_cpp PRIVATE pga3d::pga3d)
set_target_properties(use_cpp PROPERTIES CXX_STANDARD 17)
"""

MAIN_C = """#include <stdio.h>
#include "pga3d.h"
int main(void) {
    pga3d_line B = {0.0, 0.0, 0.5, 1.0, 0.0, 0.0};
    pga3d_point P = pga3d_motor_on_unit_point(pga3d_exp_bivector(B),
                                              pga3d_point_from_coords(1.0, 0.0, 0.0));
    printf("%.6f %.6f %.6f %.6f\\n", P.e123, P.e032, P.e013, P.e021);
    return 0;
}
"""

MAIN_CPP = """#include <cstdio>
#include "pga3d.hpp"
int main() {
    pga3d_line B = {0.0, 0.0, 0.5, 1.0, 0.0, 0.0};
    pga3d_point P = pga3d_exp_bivector(B) >> pga3d_point_from_coords(1.0, 0.0, 0.0);
    std::printf("%.6f %.6f %.6f %.6f\\n", P.e123, P.e032, P.e013, P.e021);
    return 0;
}
"""


def _consumer(tmp: Path, find: str) -> Path:
    src = tmp / "consumer"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(CMAKE_CONSUMER.format(find=find))
    (src / "main.c").write_text(MAIN_C)
    (src / "main.cpp").write_text(MAIN_CPP)
    return src


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not installed")
def test_cmake_interface_target(lib_copy, tmp_path):
    """add_subdirectory and, after `cmake --install`, find_package both give pga3d::pga3d;
    C and C++ programs built against it agree (a half-turn-free motor: rotation by 1 rad
    about e12 and a translation)."""
    src = _consumer(tmp_path, f"add_subdirectory({lib_copy} pga3d)")
    build = tmp_path / "build"
    _run(["cmake", "-S", str(src), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"])
    _run(["cmake", "--build", str(build)])
    c = _run([str(build / "use_c")]).stdout
    cpp = _run([str(build / "use_cpp")]).stdout
    assert c == cpp and c.split()[0] == "1.000000"
    # install the target and find it as a package
    lb, prefix = tmp_path / "lib_build", tmp_path / "prefix"
    _run(["cmake", "-S", str(lib_copy), "-B", str(lb), f"-DCMAKE_INSTALL_PREFIX={prefix}"])
    _run(["cmake", "--install", str(lb)])
    assert (prefix / "include" / "pga3d.hpp").is_file()
    src2 = tmp_path / "consumer2"
    shutil.copytree(src, src2)
    (src2 / "CMakeLists.txt").write_text(CMAKE_CONSUMER.format(find="find_package(pga3d REQUIRED)"))
    b2 = tmp_path / "build2"
    _run(["cmake", "-S", str(src2), "-B", str(b2), f"-DCMAKE_PREFIX_PATH={prefix}"])
    _run(["cmake", "--build", str(b2)])
    assert _run([str(b2 / "use_c")]).stdout == c


def test_pip_installs_the_python_package(lib_copy, tmp_path):
    target = tmp_path / "site"
    _run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
          "--target", str(target), str(lib_copy)])
    assert (target / "pga3d.py").is_file()
    code = ("import pga3d; M = pga3d.exp_bivector(pga3d.Line(0, 0, 0.5, 1, 0, 0)); "
            "P = pga3d.motor_on_unit_point(M, pga3d.point_from_coords(1.0, 0.0, 0.0)); "
            "print(type(P).__name__, round(P.e123, 6))")
    out = _run([sys.executable, "-c", code], env={"PYTHONPATH": str(target)}, cwd=tmp_path)
    assert out.stdout.split() == ["Point", "1.0"]


def test_packages_key_is_checked():
    base = '[library]\nname = "x"\ndim = 3\n'
    with pytest.raises(SpecError, match="'packages' must be a list"):
        parse_spec(base + 'packages = "rust"\n')
    with pytest.raises(SpecError, match="packages"):
        parse_spec(base + 'packages = ["conda"]\n')
    spec = parse_spec(base + 'packages = ["rust", "cmake"]\nversion = "1.2.3"\n')
    assert spec.packages == ["rust", "cmake"] and spec.version == "1.2.3"


def test_unknown_or_unbacked_package_is_a_one_line_error(tmp_path):
    spec = tmp_path / "s.toml"
    spec.write_text('[library]\nname = "x"\ndim = 3\nlangs = ["c"]\npackages = ["rust"]\n'
                    '[[kernel]]\nname = "j"\nexpr = "P & Q"\nin = ["P:point", "Q:point"]\n')
    r = subprocess.run([sys.executable, "-m", "pgagen", "build", str(spec), "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "needs language 'rust'" in r.stderr
    assert not (tmp_path / "x").exists()
