"""Batch forms: per-versor setup + per-element apply, in every language.

The committed generated/pga3d and generated/pga2d carry motor_on_unit_point as
`_setup`, `_apply` and the array loop `_batch` (C, Rust, Python) plus a GLSL compute shader;
each is run here on random normalized motors and points and compared with the reference.
"""

from __future__ import annotations

import ctypes
import importlib.util
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference import evaluator as reference
from pgagen.optimize.batch import BatchError, batch_counts, compile_batch, evaluate_batch
from pgagen.optimize.kernel import KernelSpec

ROOT = Path(__file__).resolve().parents[2]
LIB3 = ROOT / "generated" / "pga3d"
MOTOR3 = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
POINT3 = ["e123", "e032", "e013", "e021"]
N = 257


def _case(seed=5):
    R = reference.algebra(3)
    rng = np.random.default_rng(seed)
    M = R.exp(R.from_named(dict(zip(["e23", "e31", "e12", "e01", "e02", "e03"],
                                    rng.normal(size=6)))))
    xyz = rng.normal(size=(3, N)) * 3
    P = R.from_named({"e123": np.ones(N), "e032": xyz[0], "e013": xyz[1], "e021": xyz[2]})
    want = R.to_named(R.sandwich(M[:, None], P), POINT3)
    return R.to_named(M, MOTOR3), xyz, want


def _module(path: Path):
    spec = importlib.util.spec_from_file_location(f"_pga_{path.stem}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_counts_reach_the_affine_bound():
    spec = KernelSpec("k", "M >> P", 3, [("M", "motor"), ("P", "point")],
                      [("M", "normalized"), ("P", "unit")])
    c = batch_counts(compile_batch(spec))
    assert c["optimized"]["mul"] == 21 and c["optimized"]["add"] == 18
    assert c["per_element"]["mul"] <= 9 and c["per_element"]["add"] <= 9
    assert c["setup"]["mul"] > 0
    out = subprocess.run([sys.executable, "-m", "pgagen", "count", "M >> P", "--dim", "3",
                          "--in", "M:motor", "--in", "P:point", "--assume", "M:normalized",
                          "--assume", "P:unit", "--batch", "--format", "json"],
                         capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == json.loads(json.dumps(c))


@pytest.mark.parametrize("d", [2, 3, 4])
def test_batch_equals_single_in_other_dimensions(d):
    spec = KernelSpec("k", "M >> P", d, [("M", "motor"), ("P", "point")],
                      [("M", "normalized")])
    bk = compile_batch(spec)
    R = reference.algebra(d)
    from pgagen.core.profiles import algebra
    from pgagen.core.kinds import kind_blades

    alg = algebra(d)
    biv = [b.name for b in kind_blades(alg, "bivector")]
    mot = [b.name for b in kind_blades(alg, "motor")]
    pts = [b.name for b in kind_blades(alg, "point")]
    rng = np.random.default_rng(d)
    M = R.exp(R.from_named(dict(zip(biv, rng.normal(size=len(biv)) * 0.7))))
    P = {b: rng.normal(size=5) for b in pts}
    got = evaluate_batch(bk, {"M": dict(zip(mot, R.to_named(M, mot))), "P": P})
    want = R.to_named(R.sandwich(M[:, None], R.from_named(P)), pts)
    for b, w in zip(pts, want):
        assert np.allclose(got[b], w, atol=1e-9)
    # per element it is linear in the point: at most one mul per (output, input) pair
    assert bk.apply_ops["mul"] <= len(pts) * len(pts)


def test_not_separable_is_a_clear_error():
    spec = KernelSpec("k", "M >> normalize(P)", 3, [("M", "motor"), ("P", "point")],
                      [("M", "normalized")])
    with pytest.raises(BatchError, match="not separable"):
        compile_batch(spec)
    r = subprocess.run([sys.executable, "-m", "pgagen", "count", "M >> normalize(P)",
                        "--dim", "3", "--in", "M:motor", "--in", "P:point", "--batch"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and len(r.stderr.splitlines()) == 1


def test_python_batch():
    mod = _module(LIB3 / "pga3d.py")
    m, xyz, want = _case()
    M, P = mod.Motor(*m), mod.Point(np.ones(N), *xyz)
    got = mod.motor_on_unit_point_batch(M, P)
    assert isinstance(got, mod.Point)
    assert np.allclose(np.array(got), want, atol=1e-9)
    # out=: the caller's buffers are filled in place and returned
    out = mod.Point(*(np.full(N, np.nan) for _ in range(4)))
    assert mod.motor_on_unit_point_batch(M, P, out=out) is out
    assert np.allclose(np.array(out), want, atol=1e-9)
    coefs = mod.motor_on_unit_point_setup(M)
    one = mod.motor_on_unit_point_apply(coefs, mod.Point(1.0, *xyz[:, 0]))
    assert np.allclose(one, want[:, 0], atol=1e-9)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_batch(tmp_path):
    src = tmp_path / "wrap.c"
    src.write_text(
        '#include "pga3d.h"\n'
        "void run(const double *m, const double *p, double *o, size_t n) {\n"
        "    pga3d_motor M; M.s = m[0]; M.e23 = m[1]; M.e31 = m[2]; M.e12 = m[3];\n"
        "    M.e01 = m[4]; M.e02 = m[5]; M.e03 = m[6]; M.e0123 = m[7];\n"
        "    pga3d_motor_on_unit_point_batch(M, (const pga3d_point *)p, (pga3d_point *)o, n);\n"
        "}\n")
    lib = tmp_path / "libw.so"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2",
                    "-shared", "-fPIC", f"-I{LIB3}", str(src), "-o", str(lib), "-lm"],
                   check=True)
    m, xyz, want = _case()
    pts = np.ascontiguousarray(np.vstack([np.ones(N), xyz]).T)       # array of structs
    out = np.zeros_like(pts)
    dl = ctypes.CDLL(str(lib))
    ptr = ctypes.POINTER(ctypes.c_double)
    dl.run(np.ascontiguousarray(m).ctypes.data_as(ptr), pts.ctypes.data_as(ptr),
           out.ctypes.data_as(ptr), ctypes.c_size_t(N))
    assert np.allclose(out.T, want, atol=1e-9)


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
def test_rust_batch(tmp_path):
    m, xyz, want = _case()
    m, xyz = [float(v) for v in m], xyz.tolist()
    main = tmp_path / "main.rs"
    pts = ", ".join(f"Point {{ e123: 1.0, e032: {a!r}, e013: {b!r}, e021: {c!r} }}"
                    for a, b, c in zip(*xyz))
    main.write_text(
        f'#[path = "{LIB3 / "pga3d.rs"}"]\nmod pga3d;\nuse pga3d::*;\n'
        "fn main() {\n"
        f"    let m = Motor {{ s: {m[0]!r}, e23: {m[1]!r}, e31: {m[2]!r}, e12: {m[3]!r}, "
        f"e01: {m[4]!r}, e02: {m[5]!r}, e03: {m[6]!r}, e0123: {m[7]!r} }};\n"
        f"    let p = [{pts}];\n"
        f"    let mut out = [Point::default(); {N}];\n"
        "    motor_on_unit_point_batch(m, &p, &mut out);\n"
        '    for q in out.iter() { println!("{:e} {:e} {:e} {:e}", q.e123, q.e032, q.e013, '
        "q.e021); }\n}\n")
    exe = tmp_path / "main"
    subprocess.run(["rustc", "-O", "--edition", "2021", "-A", "dead_code", str(main), "-o",
                    str(exe)], check=True, capture_output=True)
    got = np.loadtxt(subprocess.run([str(exe)], capture_output=True, text=True,
                                    check=True).stdout.splitlines()).T
    assert np.allclose(got, want, atol=1e-9)


def test_glsl_compute_batch():
    moderngl = pytest.importorskip("moderngl")
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl", require=430)
    except Exception as err:  # noqa: BLE001
        pytest.skip(f"no OpenGL 4.3 context: {err}")
    mod = _module(LIB3 / "pga3d.py")
    m, xyz, want = _case()
    coefs = mod.motor_on_unit_point_setup(mod.Motor(*m))
    shader = ctx.compute_shader((LIB3 / "pga3d_motor_on_unit_point_batch.comp").read_text())
    for name, c in coefs._asdict().items():
        shader[f"S.{name}"].value = float(c)
    shader["n"].value = N
    pts = np.ascontiguousarray(np.vstack([np.ones(N), xyz]).T, dtype=np.float32)
    bin_ = ctx.buffer(pts.tobytes())
    bout = ctx.buffer(np.zeros_like(pts).tobytes())
    bin_.bind_to_storage_buffer(0)
    bout.bind_to_storage_buffer(1)
    shader.run(group_x=(N + 63) // 64)
    ctx.finish()
    got = np.frombuffer(bout.read(), dtype=np.float32).reshape(N, 4).T
    scale = max(1.0, float(np.max(np.abs(want))))
    assert np.max(np.abs(got - want)) <= 2e-4 * scale * 10


def test_batch_without_glsl(tmp_path):
    out = tmp_path / "lib"
    r = subprocess.run([sys.executable, "-m", "pgagen", "gen", "M >> P", "--dim", "3", "--in",
                        "M:motor", "--in", "P:point", "--assume", "M:normalized", "--batch",
                        "--lang", "c,python", "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    (entry,) = manifest["batch"]
    assert set(entry["symbols"]) == {"c", "python"}
    assert entry["element_inputs"] == ["P"] and entry["setup_inputs"] == ["M"]
    assert not list(out.glob("*.comp"))


def test_setup_fields_are_the_named_affine_map():
    """motor_on_unit_point's setup struct is the 3×4 map <output>_<input> by rows in every
    language, each field equal to the reference map's entry, and setup+apply moves a point
    as the reference sandwich does."""
    rows = [f"{o}_{i}" for o in POINT3[1:] for i in POINT3[1:] + ["1"]]
    header = (LIB3 / "pga3d.h").read_text()
    struct = header.split("typedef struct pga3d_motor_on_unit_point_coefs {")[1].split("}")[0]
    assert [ln.split()[1].rstrip(";") for ln in struct.strip().splitlines()] == rows
    rust = (LIB3 / "pga3d.rs").read_text().split("pub struct MotorOnUnitPointCoefs {")[1]
    assert [ln.split(":")[0].split()[-1] for ln in rust.split("}")[0].strip().splitlines()] \
        == rows
    mod = _module(LIB3 / "pga3d.py")
    assert list(mod.MotorOnUnitPointCoefs._fields) == rows
    R = reference.algebra(3)
    m, xyz, want = _case(seed=11)
    S = mod.motor_on_unit_point_setup(mod.Motor(*m))
    M = R.from_named(dict(zip(MOTOR3, m)))
    for i in POINT3[1:] + ["1"]:          # column i: the image of e_i (a direction) or origin
        x = R.from_named({"e123": 1.0} if i == "1" else {i: 1.0})
        col = R.to_named(R.sandwich(M, x), POINT3)
        for j, o in enumerate(POINT3[1:], start=1):
            assert getattr(S, f"{o}_{i}") == pytest.approx(float(col[j]), abs=1e-12)
    for k in (0, 7, N - 1):
        p = mod.Point(1.0, *(float(v) for v in xyz[:, k]))
        got = mod.motor_on_unit_point_apply(S, p)
        assert np.allclose(list(got), want[:, k], atol=1e-9)
