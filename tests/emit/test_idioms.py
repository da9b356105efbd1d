"""Idiomatic emitted code, checked by each language's own tools: C with
the strictest warnings, the C++ operator header, Rust clippy/rustfmt with no blanket allow,
GLSL 4.30 and a real ES 3.10 variant, and the C comments' contents."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pgagen.emit.library import render_library
from pgagen.optimize.kernel import KernelSpec, compile_kernel

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
LIBS = ["pga2d", "pga3d"]
C_STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow", "-Werror"]


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{cmd}:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r


def _float_library(tmp_path: Path) -> Path:
    """A float-scalar library with a closed form, a batch-free product and a constructor."""
    specs = [KernelSpec("exp_bivector", "exp(B)", 3, [("B", "bivector")]),
             KernelSpec("log_motor", "log(M)", 3, [("M", "motor")], [("M", "normalized")]),
             KernelSpec("point_from_coords", "e123 + x*e032 + y*e013 + z*e021", 3,
                        [("x", "scalar"), ("y", "scalar"), ("z", "scalar")])]
    files = render_library([compile_kernel(s) for s in specs], "pgaf", ["c", "rust"], "float",
                           "test")
    out = tmp_path / "pgaf"
    out.mkdir()
    for name, text in files.items():
        (out / name).write_text(text)
    return out


# -- C ---------------------------------------------------------------------------------------

@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("lib", LIBS)
def test_c_header_is_strict_c99(tmp_path, lib):
    src = tmp_path / "use.c"
    src.write_text(f'#include "{lib}.h"\nint main(void) {{ return 0; }}\n')
    _run(["gcc", *C_STRICT, "-I", str(GENERATED / lib), "-c", str(src), "-o",
          str(tmp_path / "use.o")])


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_float_header_is_strict_c99(tmp_path):
    folder = _float_library(tmp_path)
    src = tmp_path / "use.c"
    src.write_text('#include "pgaf.h"\nint main(void) { return 0; }\n')
    _run(["gcc", *C_STRICT, "-I", str(folder), "-c", str(src), "-o", str(tmp_path / "u.o")])
    assert "sqrtf(" in (folder / "pgaf.h").read_text()


@pytest.mark.parametrize("lib", LIBS)
def test_c_structs_have_tags_and_comments_say_what_and_how(lib):
    text = (GENERATED / lib / f"{lib}.h").read_text()
    assert "typedef struct {" not in text                  # no anonymous struct typedefs
    tags = re.findall(r"typedef struct (\w+) \{", text)
    assert f"{lib}_motor" in tags and f"{lib}_point" in tags
    assert "-ffp-contract=fast" in text                   # the documented fma route
    assert f"*{lib.upper()}_RESTRICT " in text             # restrict on the batch arrays
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    for k in manifest["kernels"]:
        fn = k["symbols"]["c"]["function"]
        m = re.search(r"\*/\nstatic inline [^\n]* " + fn + r"\(", text)
        assert m, fn
        comment = text[text.rfind("/* ", 0, m.start()) + 3:m.start()]
        assert comment.startswith(f"{k['name']} = {k['expr']}")
        assert "strategy:" in comment and "ops:" in comment
        assert "ops: \n" not in comment and "ops:  " not in comment   # never empty
        for op in ("mul", "add"):
            if k["ops"].get(op):
                assert f"{k['ops'][op]} {op}" in comment
        for p in k["paths"]:
            assert f"ops when {p['when']}:" in comment
        if any(f in k["expr"] for f in ("exp(", "log(", "sqrt(", ">>")):
            assert "PGA guided tour:" in comment and "eq." in comment


# -- C++ -------------------------------------------------------------------------------------

CPP_MAIN = r"""
#include <cstdio>
#include <cmath>
#include "pga3d.hpp"
static double diff(const double *a, const double *b, int n) {
    double m = 0; for (int i = 0; i < n; ++i) m = std::fmax(m, std::fabs(a[i] - b[i])); return m;
}
#define SAME(x, y) diff(&(x).s0_, &(y).s0_, 0)
int main() {
    pga3d_line B = {0.3, -0.2, 0.5, 1.0, 2.0, -1.5};
    pga3d_motor M = pga3d_exp_bivector(B);
    pga3d_point P = pga3d_point_from_coords(1.0, 2.0, 3.0);
    pga3d_point Q = pga3d_point_from_coords(-1.0, 0.5, 2.0);
    pga3d_point a = M >> P, b = pga3d_motor_on_point(M, P);
    pga3d_line l1 = P & Q, l2 = pga3d_join_point_point(P, Q);
    pga3d_motor m1 = M * M, m2 = pga3d_gp_motor_motor(M, M);
    pga3d_plane p = {0.5, 1.0, -1.0, 2.0};
    pga3d_point x1 = p ^ l1, x2 = pga3d_wedge_plane_line(p, l1);
    pga3d_plane q1 = l1 | P, q2 = pga3d_lc_line_point(l1, P);
    pga3d_motor r = ~M;
    pga3d_point np_ = -P;
    pga3d_point dual = !p;
    double e = 0;
    e = std::fmax(e, diff(&a.e123, &b.e123, 4));
    e = std::fmax(e, diff(&l1.e23, &l2.e23, 6));
    e = std::fmax(e, diff(&m1.s, &m2.s, 8));
    e = std::fmax(e, diff(&x1.e123, &x2.e123, 4));
    e = std::fmax(e, diff(&q1.e0, &q2.e0, 4));
    std::printf("%.3g %g %g %g %g\n", e, r.e23 + M.e23, r.s - M.s, np_.e032 + P.e032,
                dual.e123 - pga3d_hodge_plane(p).e123);
    pga3d_point c = pga3d::apply(M, P);
    std::printf("%g\n", diff(&c.e123, &a.e123, 4));
    return 0;
}
"""


@pytest.mark.skipif(shutil.which("g++") is None, reason="g++ not installed")
def test_cpp_operators_match_the_c_kernels(tmp_path):
    src = tmp_path / "ops.cpp"
    src.write_text(CPP_MAIN.replace("#define SAME(x, y) diff(&(x).s0_, &(y).s0_, 0)\n", ""))
    exe = tmp_path / "ops"
    _run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I", str(GENERATED / "pga3d"),
          str(src), "-o", str(exe)])
    lines = _run([str(exe)]).stdout.split("\n")
    assert [float(v) for v in lines[0].split()] == [0.0] * 5
    assert float(lines[1]) == 0.0


@pytest.mark.skipif(shutil.which("g++") is None, reason="g++ not installed")
@pytest.mark.parametrize("lib", LIBS)
def test_cpp_header_compiles(tmp_path, lib):
    src = tmp_path / "use.cpp"
    src.write_text(f'#include "{lib}.hpp"\nint main() {{ return 0; }}\n')
    _run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I", str(GENERATED / lib),
          "-c", str(src), "-o", str(tmp_path / "use.o")])


# -- Rust ------------------------------------------------------------------------------------

def _crate(tmp_path: Path, source: str, name: str = "pgalib") -> Path:
    crate = tmp_path / name
    (crate / "src").mkdir(parents=True)
    (crate / "Cargo.toml").write_text(
        f'[package]\nname = "{name}"\nversion = "0.1.0"\nedition = "2021"\n\n[lib]\n'
        'path = "src/lib.rs"\n')
    (crate / "src" / "lib.rs").write_text(source)
    return crate


@pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo not installed")
@pytest.mark.parametrize("lib", LIBS)
def test_rust_is_clippy_and_rustfmt_clean(tmp_path, lib):
    text = (GENERATED / lib / f"{lib}.rs").read_text()
    # no blanket allow; the one item-level allow is too_many_arguments on the
    # structure-of-arrays entry points (one slice per field is their layout)
    assert "#![allow" not in text
    allows = re.findall(r"#\[allow\(([^)]*)\)\][^\n]*\npub fn (\w+)", text)
    assert text.count("allow(") == len(allows)
    assert allows and all(lint == "clippy::too_many_arguments" and fn.endswith("_soa")
                          for lint, fn in allows)
    assert "3.141592653589793" not in text and "core::f64::consts::PI" in text
    assert re.search(r"pub fn motor_on_unit_point_batch\(m: Motor, p: &\[Point\], "
                     r"out: &mut \[Point\]\)", text) or lib == "pga2d"
    assert "assert_eq!(" in text                          # the batch checks lengths
    for fn in re.findall(r"pub fn (\w+)\(([^)]*)\)", text):
        assert fn[0] == fn[0].lower()
        for param in fn[1].split(","):
            if param.strip():
                assert param.split(":")[0].strip() in ("self",) or \
                    param.split(":")[0].strip() == param.split(":")[0].strip().lower()
    crate = _crate(tmp_path, text)
    _run(["cargo", "clippy", "--offline", "--quiet", "--", "-D", "warnings"], cwd=crate)
    _run(["rustfmt", "--check", "--edition", "2021", str(crate / "src" / "lib.rs")])


@pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo not installed")
def test_rust_arithmetic_only_library_is_no_std(tmp_path):
    spec = KernelSpec("join_point_point", "P & Q", 3, [("P", "point"), ("Q", "point")])
    files = render_library([compile_kernel(spec)], "pgaj", ["rust"], "double", "test")
    text = files["pgaj.rs"]
    assert "#![no_std]" in text
    crate = _crate(tmp_path, text, "pgaj")
    _run(["cargo", "clippy", "--offline", "--quiet", "--", "-D", "warnings"], cwd=crate)
    assert "#![no_std]" not in (GENERATED / "pga3d" / "pga3d.rs").read_text()   # uses sqrt


RUST_MAIN = r"""
#[path = "PATH"]
mod pga3d;
use pga3d::*;
fn main() {
    let b = Line { e23: 0.3, e31: -0.2, e12: 0.5, e01: 1.0, e02: 2.0, e03: -1.5 };
    let m = b.exp();
    let p = Point::from_coords(1.0, 2.0, 3.0);
    let q = Point::from_coords(-1.0, 0.5, 2.0);
    assert_eq!(m >> p, motor_on_point(m, p));
    assert_eq!(p & q, join_point_point(p, q));
    assert_eq!(m * m, gp_motor_motor(m, m));
    assert_eq!(m.on_unit_point(p), motor_on_unit_point(m, p));
    assert_eq!((-p).e032, -p.e032);
    assert_eq!(m.reverse().e23, -m.e23);
    let plane = Plane { e0: 0.5, e1: 1.0, e2: -1.0, e3: 2.0 };
    assert_eq!(!plane, hodge_plane(plane));
    assert_eq!(plane ^ (p & q), wedge_plane_line(plane, p & q));
    let short = [p; 2];
    let mut out = [p; 3];
    let r = std::panic::catch_unwind(move || motor_on_unit_point_batch(m, &short, &mut out));
    assert!(r.is_err(), "unequal lengths must panic");
    println!("ok");
}
"""


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
def test_rust_operators_methods_and_batch_length_check(tmp_path):
    src = tmp_path / "main.rs"
    src.write_text(RUST_MAIN.replace("PATH", str(GENERATED / "pga3d" / "pga3d.rs")))
    exe = tmp_path / "main"
    _run(["rustc", "--edition", "2021", "-A", "dead_code", str(src), "-o", str(exe)])
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "ok", r.stderr


# -- GLSL ------------------------------------------------------------------------------------

@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="no glslangValidator")
@pytest.mark.parametrize("lib", LIBS)
def test_glsl_desktop_and_es_variants_validate(tmp_path, lib):
    desktop = (GENERATED / lib / f"{lib}.glsl").read_text()
    es = (GENERATED / lib / f"{lib}_es.glsl").read_text()
    assert "precision highp float;" in es and "double" not in es
    assert es != desktop and "ES 3.10" in es
    for name, text in (("d.comp", "#version 430\n" + desktop),
                       ("e.comp", "#version 310 es\n" + es)):
        path = tmp_path / name
        path.write_text(text + "layout(local_size_x = 1) in;\nvoid main() {}\n")
        _run(["glslangValidator", str(path)])
    # honest comments: the acos that GLSL computes through atan says so
    if "acos" in desktop:
        assert "atan" in desktop.split("acos", 1)[1][:4000] or "through atan" in desktop


# -- Python ----------------------------------------------------------------------------------

def test_python_types_are_namedtuples_and_aliases_share_them():
    import importlib.util

    spec = importlib.util.spec_from_file_location("_idiom_pga3d", GENERATED / "pga3d" / "pga3d.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.Motor._fields == ("s", "e23", "e31", "e12", "e01", "e02", "e03", "e0123")
    assert mod.Bivector is mod.Line                       # one type per blade set
    B = mod.Line(0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
    M = mod.exp_bivector(B)
    assert isinstance(M, mod.Motor)
    back = mod.log_motor(M)                               # log returns exp's input type
    assert isinstance(back, mod.Line)
    assert np.allclose(back, B)
    R = mod.rotor_from_line_angle(mod.normalize_line(mod.Line(0, 0, 1, 0, 0, 0)), 0.5)
    p = mod.motor_on_point(mod.rotor_to_motor(R), mod.point_from_coords(1.0, 0.0, 0.0))
    assert isinstance(p, mod.Point) and p.e123 == pytest.approx(1.0)


CPP_CALL = r"""
#include <cstdio>
#include <type_traits>
#include "pga3d.hpp"
static_assert(sizeof(pga3d_motor) == 8 * sizeof(double), "M(P) must not change the layout");
static_assert(sizeof(pga3d_rotor) == 4 * sizeof(double), "R(P) must not change the layout");
static_assert(std::is_standard_layout<pga3d_motor>::value, "motor is standard layout");
static_assert(std::is_trivially_copyable<pga3d_motor>::value, "motor is trivially copyable");
int main() {
    pga3d_line B = {0.3, -0.2, 0.5, 1.0, 2.0, -1.5};
    const pga3d_motor M = pga3d_exp_bivector(B);
    const pga3d_point P = {2.0, 2.0, 4.0, 6.0};           /* weight 2: not a unit point */
    const pga3d_point a = M(P), b = pga3d_motor_on_point(M, P);
    const pga3d_point u = pga3d_motor_on_unit_point(M, P);  /* would drop the weight */
    const pga3d_plane p = {0.5, 1.0, -1.0, 2.0};
    const pga3d_plane c = M(p), d = pga3d_motor_on_plane(M, p);
    std::printf("%.17g %.17g %.17g %.17g\n", a.e123, a.e032, a.e013, a.e021);
    std::printf("%.17g %.17g %.17g %.17g\n", b.e123, b.e032, b.e013, b.e021);
    std::printf("%.17g %.17g %.17g %.17g\n", c.e0, c.e1, c.e2, c.e3);
    std::printf("%.17g %.17g %.17g %.17g\n", d.e0, d.e1, d.e2, d.e3);
    std::printf("%.17g %.17g %.17g %.17g\n", u.e123, u.e032, u.e013, u.e021);
    return 0;
}
"""


@pytest.mark.skipif(shutil.which("g++") is None, reason="g++ not installed")
def test_cpp_versor_call_is_the_sandwich(tmp_path):
    """klein's M(P): a member template declared in the C structs (C++ only) leaves their
    layout as in C and gives the same numbers as the C kernel."""
    src = tmp_path / "call.cpp"
    src.write_text(CPP_CALL)
    exe = tmp_path / "call"
    _run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I", str(GENERATED / "pga3d"),
          str(src), "-o", str(exe)])
    a, b, c, d, u = (np.array([float(v) for v in ln.split()])
                     for ln in _run([str(exe)]).stdout.strip().split("\n"))
    # M(P) is the general-point sandwich (fewest assumptions): it keeps P's weight 2
    assert np.allclose(a, b, rtol=1e-14, atol=1e-14) and a[0] == pytest.approx(2.0)
    assert not np.allclose(a, u)
    assert np.allclose(c, d, rtol=1e-14, atol=1e-14) and np.any(a != 0)
