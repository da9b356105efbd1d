"""The Python batch forms ``<k>_batch_soa(V, X, out=None)`` and ``<k>_affine(V, dtype)`` of
the committed generated/pga3d and pga2d modules: A @ X + t into ``out``, dtype
kept, equal to the single kernel on random normalized versors and random elements; wrong
shapes and dtypes are refused with a ValueError that names the argument.  No timing here
(the speed is bench/py_rows.py's business)."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.reference.algebra import RefAlgebra

ROOT = Path(__file__).resolve().parents[2]
#: the motor's fields, as the manifests list them (the reference algebra takes the names)
MOTOR = {d: json.loads((ROOT / "generated" / f"pga{d}d" / "manifest.json").read_text())
         ["kinds"]["motor"] for d in (2, 3)}
N = 257


def _forms() -> list[tuple]:
    """(library, kernel, element type, element fields, rows of X, rows of out) of every
    Python batch form the manifests list."""
    forms = []
    for lib in ("pga2d", "pga3d"):
        man = json.loads((ROOT / "generated" / lib / "manifest.json").read_text())
        kernels = {k["name"]: k for k in man["kernels"]}
        for e in man["forms"]:
            f = e["forms"].get("batch_soa") or {}
            if f.get("python"):
                k = kernels[e["name"]]
                forms.append((lib, e["name"], k["symbols"]["python"]["input_types"][1],
                              k["inputs"][1]["fields"], [b.split(".")[1] for b in f["inputs"]],
                              f["outputs"]))
    return forms


FORMS = _forms()
NAMES = [f"{f[0]}-{f[1]}" for f in FORMS]


def test_forms_listed():
    """Every sandwich of a motor on a point, direction, line and plane has its form."""
    names = {(lib, k) for lib, k, *_ in FORMS}
    for lib in ("pga2d", "pga3d"):
        assert {(lib, "motor_on_unit_point"), (lib, "motor_on_point"),
                (lib, "motor_on_line"), (lib, "motor_on_direction")} <= names
    assert ("pga3d", "motor_on_plane") in names


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def mods() -> dict:
    return {lib: _load(ROOT / "generated" / lib / f"{lib}.py", f"_pybatch_{lib}")
            for lib in ("pga2d", "pga3d")}


def _motor(mod, dim: int, rng, normalized: bool = True):
    """A random motor exp(B) (normalized), as the module's NamedTuple of Python floats."""
    ref = RefAlgebra(dim)
    m = ref.to_named(ref.exp(ref.random(rng, grades=[2]) * 0.6), MOTOR[dim])
    if not normalized:
        m = m * 1.7
    return mod.Motor(*(float(v) for v in m))


def _kernel_rows(mod, kernel: str, etype: str, fields: list[str], M, X: np.ndarray,
                 rows: list[str], stored: list[str]) -> np.ndarray:
    """The single kernel on the n elements (the rows of X in float64; a field it does not
    read, a unit point's weight, is 1), its stored output fields as rows."""
    n = X.shape[1]
    vals = {("s" if b == "1" else b): np.ones(n) for b in fields}
    vals.update({b: X[j].astype(np.float64) for j, b in enumerate(rows)})
    got = getattr(mod, kernel)(M, getattr(mod, etype)(**vals))
    return np.stack([np.broadcast_to(getattr(got, b), (n,)) for b in stored])


@pytest.mark.parametrize("lib,kernel,etype,fields,rows,stored", FORMS, ids=NAMES)
@pytest.mark.parametrize("dtype,tol", [(np.float32, 2e-5), (np.float64, 1e-12)])
def test_batch_form_equals_kernel(mods, lib, kernel, etype, fields, rows, stored, dtype, tol):
    mod = mods[lib]
    dim = 3 if lib == "pga3d" else 2
    rng = np.random.default_rng(len(kernel) * 10 + np.dtype(dtype).itemsize)
    M = _motor(mod, dim, rng)
    X = rng.uniform(-2, 2, (len(rows), N)).astype(dtype)
    if "e123" in rows:
        X[0] = rng.uniform(0.5, 2.0, N)              # point weights, not all 1
    dest = np.full((len(stored), N), np.nan, dtype)
    got = getattr(mod, f"{kernel}_batch_soa")(M, X, out=dest)
    assert got is dest and got.dtype == dtype and not np.isnan(got).any()
    want = _kernel_rows(mod, kernel, etype, fields, M, X, rows, stored)
    np.testing.assert_allclose(got, want, rtol=tol, atol=tol * 4)
    fresh = getattr(mod, f"{kernel}_batch_soa")(M, X)    # out=None: a new array, same dtype
    assert fresh.dtype == dtype and fresh is not dest
    np.testing.assert_array_equal(fresh, got)


@pytest.mark.parametrize("lib,kernel,etype,fields,rows,stored", FORMS, ids=NAMES)
def test_prepared_affine_is_the_same_map(mods, lib, kernel, etype, fields, rows, stored):
    """<k>_affine(V, dtype) once, then many batches: bit-identical to the per-call form (the
    same setup in Python floats, rounded once to the dtype), for several batches."""
    mod = mods[lib]
    rng = np.random.default_rng(5)
    M = _motor(mod, 3 if lib == "pga3d" else 2, rng)
    for dtype in (np.float32, np.float64):
        aff = getattr(mod, f"{kernel}_affine")(M, dtype)
        assert aff.A.dtype == dtype and aff.A.shape == (len(stored), len(rows))
        assert len(aff.t) == len(stored) and all(type(v) is float for v in aff.t)
        fn = getattr(mod, f"{kernel}_batch_soa")
        for n in (1, 40, 1000):
            X = rng.standard_normal((len(rows), n)).astype(dtype)
            np.testing.assert_array_equal(fn(aff, X), fn(M, X))
            want = aff.A.astype(np.float64) @ X.astype(np.float64) + np.array(aff.t)[:, None]
            np.testing.assert_allclose(fn(aff, X), want, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("lib,kernel,etype,fields,rows,stored", FORMS, ids=NAMES)
def test_reported_ops_are_the_product(mods, lib, kernel, etype, fields, rows, stored):
    """The docstring's per-element count is what the form executes: the dense product of
    its A (zeros included) and one add per nonzero row of t (for a random motor)."""
    mod = mods[lib]
    fn = getattr(mod, f"{kernel}_batch_soa")
    mul, add = map(int, re.search(r"ops per element: (\d+)/(\d+)", fn.__doc__).groups())
    aff = getattr(mod, f"{kernel}_affine")(_motor(mod, 3 if lib == "pga3d" else 2,
                                                 np.random.default_rng(6)))
    r, c = aff.A.shape
    assert (mul, add) == (r * c, r * (c - 1) + sum(1 for v in aff.t if v != 0.0))


def test_unit_point_translation_is_t(mods):
    """The unit point form's t is where the origin goes (the motor's translation), A the
    rotation: orthonormal with determinant 1 for a normalized motor."""
    mod = mods["pga3d"]
    M = _motor(mod, 3, np.random.default_rng(9))
    aff = mod.motor_on_unit_point_affine(M, np.float64)
    origin = mod.motor_on_unit_point(M, mod.Point(1.0, 0.0, 0.0, 0.0))
    np.testing.assert_allclose(aff.t, [origin.e032, origin.e013, origin.e021], atol=1e-12)
    np.testing.assert_allclose(aff.A @ aff.A.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(aff.A) == pytest.approx(1.0, abs=1e-12)


def test_dtypes(mods):
    mod = mods["pga3d"]
    M = _motor(mod, 3, np.random.default_rng(3))
    fn = mod.motor_on_unit_point_batch_soa
    ints = np.arange(12).reshape(3, 4)
    got = fn(M, ints)                                  # integers: float64
    assert got.dtype == np.float64
    np.testing.assert_allclose(got, fn(M, ints.astype(np.float64)))
    lists = fn(M, [[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])
    np.testing.assert_allclose(lists, fn(M, np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])))
    M32 = mod.Motor(*(np.float32(v) for v in M))        # numpy scalar fields
    X = np.ones((3, 5), np.float32)
    assert fn(M32, X).dtype == np.float32
    np.testing.assert_allclose(fn(M32, X), fn(M, X), rtol=1e-6)
    y = X.copy()
    assert fn(M, y, out=y) is y                        # in place: out may be X itself
    np.testing.assert_allclose(y, fn(M, X), rtol=1e-6)


@pytest.mark.parametrize("bad,what", [
    (np.empty((3, 9), np.float32), r"shape \(3, 8\) and dtype float32, got \(3, 9\) float32"),
    (np.empty((3, 8), np.float64), r"dtype float32, got \(3, 8\) float64"),
    ([[0.0] * 8] * 3, r"got list"),
])
def test_bad_out_raises(mods, bad, what):
    mod = mods["pga3d"]
    M = _motor(mod, 3, np.random.default_rng(1))
    with pytest.raises(ValueError, match="motor_on_unit_point_batch_soa: out must be a numpy "
                                         "array of .*" + what):
        mod.motor_on_unit_point_batch_soa(M, np.ones((3, 8), np.float32), out=bad)


def test_bad_input_and_affine_raise(mods):
    mod = mods["pga3d"]
    M = _motor(mod, 3, np.random.default_rng(2))
    with pytest.raises(ValueError, match=r"P must have shape \(3, n\), got \(4, 8\)"):
        mod.motor_on_unit_point_batch_soa(M, np.ones((4, 8)))
    with pytest.raises(ValueError, match=r"P must have shape \(3, n\), got \(3,\)"):
        mod.motor_on_unit_point_batch_soa(M, np.ones(3))
    aff64 = mod.motor_on_unit_point_affine(M, np.float64)
    with pytest.raises(ValueError, match=r"M must be a BatchAffine of shape \(3, 3\) and "
                                         r"dtype float32, got \(3, 3\) float64"):
        mod.motor_on_unit_point_batch_soa(aff64, np.ones((3, 8), np.float32))
    line_aff = mod.motor_on_line_affine(M, np.float64)
    with pytest.raises(ValueError, match=r"got \(6, 6\) float64"):
        mod.motor_on_unit_point_batch_soa(line_aff, np.ones((3, 8)))
    with pytest.raises(ValueError, match="dtype must be a float dtype, got int64"):
        mod.motor_on_unit_point_affine(M, np.int64)


def test_dividing_setup_uses_the_setup_function(tmp_path):
    """A setup that divides (normalize(M) >> P) is not inlined (Python floats would raise on
    0/0 where the kernels give inf/nan): the form calls <k>_setup and still equals <k>."""
    out = tmp_path / "lib"
    assert main(["gen", "normalize(M) >> P", "--dim", "3", "--lang", "python", "--out",
                 str(out), "--name", "k", "--in", "M:motor", "--in", "P:point", "--assume",
                 "P:unit", "--batch"]) == 0
    text = (out / "pga3d.py").read_text()
    form = text[text.index("def k_batch_soa"):]
    assert "S = k_setup(M)" in form and "map(float, M)" not in form
    mod = _load(out / "pga3d.py", "_pybatch_div")
    rng = np.random.default_rng(4)
    M = _motor(mod, 3, rng, normalized=False)
    X = rng.standard_normal((3, 30))
    got = mod.k_batch_soa(M, X)
    want = mod.k(M, mod.Point(np.ones(30), *X))
    np.testing.assert_allclose(got, np.stack([want.e123, want.e032, want.e013, want.e021]),
                               rtol=1e-12, atol=1e-12)
