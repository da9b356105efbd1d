"""Structure-of-arrays entry points (emit/soa_forms.py): which kernels get them,
their streams, and `pgagen verify` checking them against the reference (and failing on a
broken one)."""

from __future__ import annotations

import json
import shutil

import pytest

from pgagen.cli import main
from pgagen.verify.driver import verify_dir

from helpers import gen_kernel

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


def _rows(report):
    return {r.kernel: r for r in report.rows}


@pytest.mark.parametrize("scalar", ["float", "double"])
def test_sandwich_forms_verify(tmp_path, scalar):
    out = gen_kernel(tmp_path, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"], scalar)
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    assert man["files"]["c_soa"] == "pga3d_soa.h" and (out / "pga3d_soa.h").is_file()
    soa, batch = entry["forms"]["soa"], entry["forms"]["batch_soa"]
    # no weight stream for the unit point, no store of the constant weight 1
    assert soa["inputs"] == ["M.1", "M.e23", "M.e31", "M.e12", "M.e01", "M.e02", "M.e03",
                             "M.e0123", "P.e032", "P.e013", "P.e021"]
    assert batch["inputs"] == ["P.e032", "P.e013", "P.e021"] and batch["by_value"] == ["M"]
    assert soa["outputs"] == ["e032", "e013", "e021"] and soa["constants"] == ["e123 = 1"]
    assert soa["per_element_ops"] == {"mul": 21, "add": 18, "neg": 0, "div": 0, "sqrt": 0}
    rows = _rows(verify_dir(str(out), langs="c", out=None))
    assert rows["k_soa"].ok and rows["k_batch_soa"].ok and rows["k"].ok


def test_product_of_versors_has_the_elementwise_form_only(tmp_path):
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"])
    text = (out / "pga3d_soa.h").read_text()
    assert "pga3d_k_soa(size_t n" in text and "pga3d_k_batch_soa" not in text
    assert "restrict" in text
    assert _rows(verify_dir(str(out), langs="c", out=None))["k_soa"].ok


def test_other_kernels_get_no_soa_header(tmp_path):
    out = gen_kernel(tmp_path, "P & Q", ["P:point", "Q:point"])
    man = json.loads((out / "manifest.json").read_text())
    assert "forms" not in man and "c_soa" not in man["files"]
    assert not (out / "pga3d_soa.h").exists()


def test_verify_fails_on_a_broken_form(tmp_path):
    out = gen_kernel(tmp_path, "M >> L", ["M:motor", "L:line"], ["M:normalized"])
    h = out / "pga3d_soa.h"
    text = h.read_text()
    broken = text.replace("r_e01[i] = r.e01;", "r_e01[i] = r.e02;", 1)
    assert broken != text
    h.write_text(broken)
    rows = _rows(verify_dir(str(out), langs="c", out=None))
    assert rows["k"].ok
    assert not rows["k_soa"].ok and rows["k_batch_soa"].ok


def test_python_batch_form_keeps_dtype_and_writes_out(tmp_path):
    import importlib.util

    import numpy as np

    out = tmp_path / "lib"
    assert main(["gen", "M >> P", "--dim", "3", "--lang", "python", "--out", str(out),
                 "--name", "k", "--in", "M:motor", "--in", "P:point", "--assume",
                 "M:normalized", "--assume", "P:unit", "--batch"]) == 0
    spec = importlib.util.spec_from_file_location("_soa_py", out / "pga3d.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    from pgagen.reference.evaluator import RefAlgebra

    rng = np.random.default_rng(1)
    ref = RefAlgebra(3)
    names = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    motor = ref.to_named(ref.exp(ref.random(rng, grades=[2]) * 0.4), names)   # normalized
    X = rng.standard_normal((3, 50)).astype(np.float32)
    dest = np.empty_like(X)
    got = mod.k_batch_soa(mod.Motor(*motor), X, out=dest)
    assert got is dest and got.dtype == np.float32
    # the kernel takes the whole point (one ABI); its weight field is not read
    want = mod.k(mod.Motor(*motor), mod.Point(1.0, *X.astype(np.float64)))
    for j in range(3):
        np.testing.assert_allclose(got[j], want[j + 1], rtol=1e-5, atol=1e-5)
    rows = _rows(verify_dir(str(out), langs="python", out=None))
    assert rows["k_batch_soa"].ok and rows["k_batch"].ok


def test_sandwiches_batch_key():
    from pgagen.frontend.spec import SpecError, parse_spec

    text = ('[library]\nname = "lib"\ndim = 3\n[[sandwiches]]\nversors = ["motor"]\n'
            'kinds = ["line", "plane"]\n')
    assert parse_spec(text + "batch = true\n").batch == {"motor_on_line": None,
                                                          "motor_on_plane": None}
    assert parse_spec(text).batch == {}
    with pytest.raises(SpecError, match="batch"):
        parse_spec(text + 'batch = "yes"\n')
