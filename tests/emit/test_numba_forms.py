"""The generated Python module's compiled forms (emit/targets/python_numba.py):
``<k>_numba`` and ``<k>_batch_numba`` equal the reference evaluator on random inputs, keep
the ABI (NamedTuples of arrays in, a NamedTuple of arrays of the inputs' dtype out, ``out``
filled in place), and without numba run the numpy kernel under the same names."""

from __future__ import annotations

import importlib.util
import re
import sys

import numpy as np
import pytest

from pgagen.reference import evaluator as reference
from pgagen.verify.driver import verify_dir

from helpers import gen_kernel, normalized_motor

numba = pytest.importorskip("numba")

N = 64


def _module(out, name: str):
    spec = importlib.util.spec_from_file_location(name, out / "pga3d.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod             # numba's cache looks the module up by name
    spec.loader.exec_module(mod)
    return mod


def _named(ra, mv, names):
    """The multivectors' coefficients on the fields' blades (field s: the scalar)."""
    return ra.to_named(mv, ["1" if f == "s" else f for f in names])


@pytest.fixture(scope="module")
def products(tmp_path_factory):
    out = gen_kernel(tmp_path_factory.mktemp("nb"), "A * B", ["A:motor", "B:motor"],
                     lang="python")
    return _module(out, "_pgagen_numba_products")


@pytest.fixture(scope="module")
def sandwich(tmp_path_factory):
    out = gen_kernel(tmp_path_factory.mktemp("nbs"), "M >> L", ["M:motor", "L:line"],
                     ["M:normalized"], batch=True, lang="python")
    return _module(out, "_pgagen_numba_sandwich")


def test_product_numba_equals_the_reference(products):
    ra = reference.algebra(3)
    rng = np.random.default_rng(3)
    names = list(products.Motor._fields)
    A, B = (ra.random(rng, (N,), grades=[0, 2, 4]) for _ in range(2))
    a = products.Motor(*_named(ra, A, names))
    b = products.Motor(*_named(ra, B, names))
    got = products.k_numba(a, b)
    want = _named(ra, ra.gp(A, B), names)
    assert type(got) is products.Motor and got.s.dtype == np.float64
    np.testing.assert_allclose(np.array(got), want, rtol=1e-12, atol=1e-12)
    # out filled in place, float32 kept
    a32 = products.Motor(*(f.astype(np.float32) for f in a))
    b32 = products.Motor(*(f.astype(np.float32) for f in b))
    out = products.Motor(*(np.empty(N, np.float32) for _ in names))
    assert products.k_numba(a32, b32, out=out) is out
    np.testing.assert_allclose(np.array(out), want, rtol=2e-4, atol=2e-4)


def test_batch_numba_equals_the_reference(sandwich):
    """One normalized motor on N lines: V L ~V by the reference's products."""
    ra = reference.algebra(3)
    rng = np.random.default_rng(5)
    m = normalized_motor(3, rng, n=1)
    fields = list(sandwich.Motor._fields)
    M = sandwich.Motor(*(float(m["1" if f == "s" else f][0]) for f in fields))
    lines = ra.random(rng, (N,), grades=[2])
    lnames = list(sandwich.Line._fields)
    L = sandwich.Line(*_named(ra, lines, lnames))
    V = ra.from_named({("1" if f == "s" else f): m["1" if f == "s" else f][0] for f in fields})
    want = _named(ra, ra.gp(ra.gp(V, lines), ra.reverse(V)), lnames)
    got = sandwich.k_batch_numba(M, L)
    np.testing.assert_allclose(np.array(got), want, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(np.array(sandwich.k_batch_numba(M, L)),
                               np.array(sandwich.k(M, L)), rtol=1e-12, atol=1e-12)


def test_without_numba_the_numpy_kernel_runs(products, monkeypatch):
    monkeypatch.setattr(products, "_numba", None)
    rng = np.random.default_rng(9)
    a, b = (products.Motor(*rng.standard_normal((8, N))) for _ in range(2))
    np.testing.assert_array_equal(np.array(products.k_numba(a, b)),
                                  np.array(products.k(a, b)))


def test_verify_runs_the_compiled_forms_and_fails_when_broken(tmp_path):
    """`pgagen verify` checks <k>_numba and <k>_batch_numba against the reference (writing
    nothing into the folder); two of the compiled element's outputs swapped fail both while
    the numpy kernel passes."""
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"], "float",
                     batch=True, lang="python")
    rows = {r.kernel: r for r in verify_dir(str(out), langs="python", out=None).rows}
    assert rows["k_numba"].ok and rows["k_batch_numba"].ok
    assert not (out / "__pycache__").exists()       # numba's cache went elsewhere
    py = out / "pga3d.py"
    text = py.read_text()
    element = text.split("def _k_element(")[1].split("\n\n")[0]
    ret = re.search(r"return Line\((.*)\)$", element, re.M)
    args = ret.group(1).split(", ")
    args[0], args[1] = args[1], args[0]
    py.write_text(text.replace(ret.group(0), f"return Line({', '.join(args)})"))
    rows = {r.kernel: r for r in verify_dir(str(out), langs="python", out=None).rows}
    assert rows["k"].ok and not rows["k_numba"].ok and not rows["k_batch_numba"].ok
