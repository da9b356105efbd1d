"""Debug checks of a kernel's assumptions (docs/design.md §12): a weighted point passed to a
``P:unit`` kernel, or a motor that is not normalized passed to an ``M:normalized`` one,
trips the check in a C build with ``<PREFIX>_CHECK_ASSUMPTIONS``, a Rust debug build and
Python with ``CHECK_ASSUMPTIONS``; release builds run the counted code unchanged and give
the reference's value on inputs that satisfy the assumptions."""

from __future__ import annotations

import importlib.util
import subprocess

import numpy as np
import pytest

from pgagen.reference import evaluator as reference
from tests.helpers import gen_kernel, need, normalized_motor

EXPR, INS, ASSUME = "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"]
MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
FIELDS = ["s"] + MOTOR[1:]
POINT = ["e123", "e032", "e013", "e021"]


def _cases() -> dict:
    """A normalized motor, a unit point, the point with weight 2 and the motor times 2."""
    m = normalized_motor(3, np.random.default_rng(5), 1)
    motor = [float(m[b][0]) for b in MOTOR]
    unit = [1.0, 0.3, -0.4, 0.5]
    return {"ok": (motor, unit), "weighted": (motor, [2.0, 0.6, -0.8, 1.0]),
            "scaled": ([2 * c for c in motor], unit)}


def _expected(motor, point) -> np.ndarray:
    ins = {"M": dict(zip(MOTOR, motor)), "P": dict(zip(POINT, point))}
    return reference.evaluate_named(EXPR, 3, ins, POINT)


C_MAIN = """#include <stdio.h>
#include "pga3d.h"
int main(void) {
    pga3d_motor M = {%s};
    pga3d_point P = {%s};
    pga3d_point r = pga3d_k(M, P);
    printf("%%.17g %%.17g %%.17g %%.17g\\n", r.e123, r.e032, r.e013, r.e021);
    return 0;
}
"""


def _run_c(lib, case, define: bool):
    motor, point = case
    src = lib / "main.c"
    src.write_text(C_MAIN % (", ".join(map(repr, motor)), ", ".join(map(repr, point))))
    exe = lib / "main"
    flags = ["-DPGA3D_CHECK_ASSUMPTIONS"] if define else []
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", *flags, "-I", str(lib), str(src),
                    "-o", str(exe), "-lm"], check=True)
    return subprocess.run([str(exe)], capture_output=True, text=True)


@need("c")
def test_c_checks_behind_the_macro(tmp_path):
    lib = gen_kernel(tmp_path, EXPR, INS, ASSUME, lang="c")
    cases = _cases()
    for name in ("weighted", "scaled"):
        run = _run_c(lib, cases[name], define=True)
        assert run.returncode != 0, name
        assert ("P:unit" if name == "weighted" else "M:normalized") in run.stderr
        assert _run_c(lib, cases[name], define=False).returncode == 0     # off by default
    run = _run_c(lib, cases["ok"], define=True)
    assert run.returncode == 0
    assert np.allclose([float(x) for x in run.stdout.split()], _expected(*cases["ok"]))
    # the trap the check catches: the weight is ignored, so the result is not M >> P
    off = _run_c(lib, cases["weighted"], define=False)
    assert not np.allclose([float(x) for x in off.stdout.split()],
                           _expected(*cases["weighted"]))


RUST_MAIN = """fn main() {
    let m = pga3d::Motor { %s };
    let p = pga3d::Point { %s };
    let r = pga3d::k(m, p);
    println!("{} {} {} {}", r.e123, r.e032, r.e013, r.e021);
}
"""


def _run_rust(lib, case, debug: bool):
    motor, point = case
    mode = ["-C", "debug-assertions=on"] if debug else ["-O"]
    subprocess.run(["rustc", "--edition", "2021", "--crate-type", "rlib", "--crate-name",
                    "pga3d", *mode, "-o", str(lib / "libpga3d.rlib"), str(lib / "pga3d.rs")],
                   check=True, capture_output=True)
    fields = lambda names, vals: ", ".join(f"{n}: {v!r}_f64" for n, v in zip(names, vals))
    (lib / "main.rs").write_text(RUST_MAIN % (fields(FIELDS, motor), fields(POINT, point)))
    subprocess.run(["rustc", "--edition", "2021", "--extern", f"pga3d={lib / 'libpga3d.rlib'}",
                    "-o", str(lib / "main"), str(lib / "main.rs")], check=True,
                   capture_output=True)
    return subprocess.run([str(lib / "main")], capture_output=True, text=True)


@need("rust")
def test_rust_debug_assert(tmp_path):
    lib = gen_kernel(tmp_path, EXPR, INS, ASSUME, lang="rust")
    cases = _cases()
    run = _run_rust(lib, cases["weighted"], debug=True)
    assert run.returncode != 0 and "P:unit" in run.stderr
    assert "M:normalized" in _run_rust(lib, cases["scaled"], debug=True).stderr
    assert _run_rust(lib, cases["weighted"], debug=False).returncode == 0
    run = _run_rust(lib, cases["ok"], debug=True)
    assert run.returncode == 0
    assert np.allclose([float(x) for x in run.stdout.split()], _expected(*cases["ok"]))


def test_python_checks_behind_the_option(tmp_path):
    lib = gen_kernel(tmp_path, EXPR, INS, ASSUME, lang="python")
    spec = importlib.util.spec_from_file_location("pga3d_checked", lib / "pga3d.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    cases = _cases()
    args = {n: (mod.Motor(*c[0]), mod.Point(*c[1])) for n, c in cases.items()}
    assert mod.CHECK_ASSUMPTIONS is False
    mod.k(*args["weighted"])                                # off by default: no check
    mod.CHECK_ASSUMPTIONS = True
    with pytest.raises(AssertionError, match="P:unit"):
        mod.k(*args["weighted"])
    with pytest.raises(AssertionError, match="M:normalized"):
        mod.k(*args["scaled"])
    assert np.allclose(list(mod.k(*args["ok"])), _expected(*cases["ok"]))
    batch = mod.Point(*(np.array([v, v]) for v in cases["ok"][1]))
    mod.k(args["ok"][0], batch)                             # arrays: checked elementwise
    bad = batch._replace(e123=np.array([1.0, 1.5]))
    with pytest.raises(AssertionError, match="P:unit"):
        mod.k(args["ok"][0], bad)


def test_python_check_scales_with_the_terms(tmp_path):
    """A normalized motor with a translation of 10⁴ units, its e01 off by 10⁻³ (float
    rounding at that size): its Study residual is far above 1e-6 but within the tolerance
    of its terms, so it passes; the same motor times 1.01 does not."""
    lib = gen_kernel(tmp_path, EXPR, INS, ASSUME, lang="python")
    spec = importlib.util.spec_from_file_location("pga3d_scaled", lib / "pga3d.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.CHECK_ASSUMPTIONS = True
    bivector = {"e23": 0.3, "e31": -0.2, "e12": 0.5, "e01": 1e4, "e02": -2e4, "e03": 3e4}
    m = [float(c) for c in reference.evaluate_named("exp(B)", 3, {"B": bivector}, MOTOR)]
    m[4] += 1e-3
    study = 2 * (m[0] * m[7] - m[1] * m[4] - m[2] * m[5] - m[3] * m[6])
    assert abs(study) > 1e-4                      # what an absolute 1e-6 check would trip
    point = mod.Point(1.0, 0.3, -0.4, 0.5)
    mod.k(mod.Motor(*m), point)
    with pytest.raises(AssertionError, match="M:normalized"):
        mod.k(mod.Motor(*(1.01 * c for c in m)), point)
