"""Tests of `pgagen verify` (pgagen/verify/) on the hand-written 2D fixture
tests/fixtures/verify_pga2d/ (C, Rust, GLSL float/double/ES, Python).

The fixture's formulas are worked out by hand (2D PGA, blades 1, e0, e1, e2, e01, e20, e12,
e012 with e20 = -e02; a point is e12 + x e20 + y e01):

* a ^ b  = (a1 b2 - a2 b1) e12 + (a2 b0 - a0 b2) e20 + (a0 b1 - a1 b0) e01
* P & Q  = (px qy - py qx) e0 + (py - qy) e1 + (qx - px) e2         (unit points, eq. 133)
* a * b  = (a1 b1 + a2 b2) + (a ^ b)
* M >> P = e12 + x' e20 + y' e01 for M = s + t01 e01 + t20 e20 + r e12 with s² + r² = 1:
  x' = x (s² - r²) + 2 y r s + 2 (r t20 - s t01),  y' = y (s² - r²) - 2 x r s + 2 (r t01 + s t20)

and are checked against the reference evaluator here and by the verifier itself.
"""

from __future__ import annotations

import importlib.util
import io
import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

reference = pytest.importorskip("pgagen.reference.evaluator", reason="pgagen/reference.py not present")

from pgagen.verify import model, run_c, run_glsl, toolchain  # noqa: E402
from pgagen.verify import main_verify, sample_inputs, verify_dir  # noqa: E402
from pgagen.verify.sampling import divided_inputs  # noqa: E402

from helpers import HAVE, body_start, need  # noqa: E402

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "verify_pga2d"
KERNELS = ["wedge_vector_vector", "join_point_point", "gp_vector_vector", "sandwich_motor_point"]
SAMPLES = 24




def _manifest() -> dict:
    return json.loads((FIXTURE / "manifest.json").read_text())


def _copy(tmp_path: Path) -> Path:
    dst = tmp_path / "lib"
    shutil.copytree(FIXTURE, dst)
    return dst


def _edit(folder: Path, name: str, old: str, new: str) -> None:
    path = folder / name
    text = path.read_text()
    assert text.count(old) == 1, (name, old)
    path.write_text(text.replace(old, new))


# ---------------------------------------------------------------------------------------
# the fixture's hand-worked formulas against the reference evaluator
# ---------------------------------------------------------------------------------------
def _fixture_module():
    spec = importlib.util.spec_from_file_location("_fixture_pga2d", FIXTURE / "pga2d.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_fixture_formulas_match_reference():
    mod = _fixture_module()
    man = _manifest()
    rng = np.random.default_rng(7)
    for k in man["kernels"]:
        vals = sample_inputs(k, man["algebra"], 32, rng)
        want = reference.evaluate_named(k["expr"], 2, vals, k["output"]["blades"])
        args = [tuple(vals[i["name"]][b] for b in i["blades"]) for i in k["inputs"]]
        got = [np.broadcast_to(np.asarray(x, float), (32,))
               for x in getattr(mod, k["name"])(*args)]
        np.testing.assert_allclose(np.array(got), np.asarray(want), rtol=1e-9, atol=1e-9,
                                   err_msg=k["name"])


def test_fixture_join_is_the_line_through_the_points():
    mod = _fixture_module()
    # (0,0) & (1,0): the x axis, e2 (the line y = 0)
    assert mod.join_point_point((0.0, 0.0), (1.0, 0.0)) == (0.0, 0.0, 1.0)
    # both points lie on the joined line: line . point has no e0 part left
    line = mod.join_point_point((2.0, 3.0), (-1.0, 5.0))
    for x, y in [(2.0, 3.0), (-1.0, 5.0)]:
        assert line[0] + line[1] * x + line[2] * y == pytest.approx(0.0)


# ---------------------------------------------------------------------------------------
# sampling
# ---------------------------------------------------------------------------------------
def test_sample_inputs_honours_assumptions():
    man = _manifest()
    kern = {k["name"]: k for k in man["kernels"]}
    rng = np.random.default_rng(1)
    vals, labels = sample_inputs(kern["sandwich_motor_point"], man["algebra"], 40, rng,
                                 return_labels=True)
    M, P = vals["M"], vals["P"]
    # normalized motor: exp of a bivector, M M~ = s² + r² = 1 (2D has no e0123 part)
    np.testing.assert_allclose(M["1"] ** 2 + M["e12"] ** 2, 1.0, rtol=1e-12)
    # unit point: the weight field is filled with 1 though the kernel does not read it
    assert set(P) == {"e12", "e20", "e01"}
    np.testing.assert_array_equal(P["e12"], 1.0)
    assert "identity M" in labels and "translation M" in labels
    assert "large" in labels and "tiny" in labels
    i = labels.index("identity M")
    assert (M["1"][i], M["e01"][i], M["e20"][i], M["e12"][i]) == (1.0, 0.0, 0.0, 0.0)
    i = labels.index("large")
    assert max(abs(P["e20"][i]), abs(P["e01"][i])) > 10

    vals, labels = sample_inputs(kern["wedge_vector_vector"], man["algebra"], 40, rng,
                                 return_labels=True)
    i = labels.index("zero a")
    assert all(vals["a"][b][i] == 0 for b in ("e0", "e1", "e2"))
    i = labels.index("ideal b")  # the vanishing line: a multiple of e0
    assert vals["b"]["e0"][i] != 0 and vals["b"]["e1"][i] == 0 == vals["b"]["e2"][i]


def test_divided_inputs():
    assert divided_inputs("M >> P", ["M", "P"]) == {"M"}
    assert divided_inputs("(L | P) / P", ["L", "P"]) == {"P"}
    assert divided_inputs("proj(X, A) + normalize(B)", ["X", "A", "B"]) == {"A", "B"}
    assert divided_inputs("a ^ b", ["a", "b"]) == set()


# ---------------------------------------------------------------------------------------
# the fixture passes in every language
# ---------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def full_report():
    out = io.StringIO()
    report = verify_dir(FIXTURE, samples=SAMPLES, out=out)
    return report, out.getvalue()


@pytest.mark.parametrize("lang", ["c", "rust", "glsl", "python"])
def test_fixture_passes(full_report, lang):
    if not HAVE[lang]:
        pytest.skip(f"toolchain for {lang} not installed")
    report, _ = full_report
    variants = ["glsl", "glsl_double", "glsl_es"] if lang == "glsl" else [lang]
    for v in variants:
        for k in KERNELS:
            if v == "glsl_double" and k == "gp_vector_vector":  # double_ok false
                with pytest.raises(KeyError):
                    report.row(k, v)
                continue
            row = report.row(k, v)
            assert row.ok, row
            assert row.max_abs_err <= 1e-9 or v in ("glsl", "glsl_es")


def test_full_report_format(full_report):
    report, text = full_report
    lines = text.strip().splitlines()
    assert lines[0].split()[:6] == ["kernel", "lang", "max_rel_err", "tolerance", "result",
                                    "max_abs_err"]
    assert lines[-1] == f"{report.passed} passed, {report.failed} failed"
    assert len(report.rows) == 4 * 5 + 3  # 4 kernels x (c, rust, glsl, glsl_es, python) + 3 double
    if all(HAVE.values()):
        assert report.failed == 0 and report.ok


@need("python")
def test_main_verify_lang_restriction(capsys):
    assert main_verify([str(FIXTURE), "--lang", "python", "--samples", "8"]) == 0
    text = capsys.readouterr().out
    assert text.strip().splitlines()[-1] == "4 passed, 0 failed"
    assert " c " not in text and "rust" not in text


def test_main_verify_bad_folder(tmp_path, capsys):
    assert main_verify([str(tmp_path)]) == 2
    assert "manifest.json" in capsys.readouterr().err
    assert main_verify([str(FIXTURE), "--lang", "fortran"]) == 2


# ---------------------------------------------------------------------------------------
# broken copies fail, in each language
# ---------------------------------------------------------------------------------------
SIGN_FLIP = {  # join_point_point: e1 = py - qy  ->  py + qy
    "c": [("pga2d.h", "r.e1 = P.e01 - Q.e01;", "r.e1 = P.e01 + Q.e01;")],
    "rust": [("pga2d.rs", "e1: P.e01 - Q.e01,", "e1: P.e01 + Q.e01,")],
    "glsl": [("pga2d.glsl", "r.e1 = P.e01 - Q.e01;", "r.e1 = P.e01 + Q.e01;")],
    "python": [("pga2d.py", "py - qy", "py + qy")],
}
SWAP = {  # wedge_vector_vector: e20 and e01 swapped
    "c": [("pga2d.h", "r.e20 = a.e2 * b.e0 - a.e0 * b.e2;\n    r.e01 = a.e0 * b.e1",
           "r.e01 = a.e2 * b.e0 - a.e0 * b.e2;\n    r.e20 = a.e0 * b.e1")],
    "rust": [("pga2d.rs", "e20: a.e2 * b.e0 - a.e0 * b.e2,\n        e01: a.e0 * b.e1",
              "e01: a.e2 * b.e0 - a.e0 * b.e2,\n        e20: a.e0 * b.e1")],
    "glsl": [("pga2d_double.glsl", "r.e20 = a.e2 * b.e0", "r.e01 = a.e2 * b.e0"),
             ("pga2d_double.glsl", "r.e01 = a.e0 * b.e1", "r.e20 = a.e0 * b.e1")],
    "python": [("pga2d.py", "return (a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)",
                "return (a1 * b2 - a2 * b1, a0 * b1 - a1 * b0, a2 * b0 - a0 * b2)")],
}


@pytest.mark.parametrize("lang", ["c", "rust", "glsl", "python"])
@pytest.mark.parametrize("breakage", ["sign", "swap"])
def test_broken_copy_fails(tmp_path, lang, breakage):
    if not HAVE[lang]:
        pytest.skip(f"toolchain for {lang} not installed")
    folder = _copy(tmp_path)
    edits, kernel, variant = {
        "sign": (SIGN_FLIP, "join_point_point", "glsl"),
        "swap": (SWAP, "wedge_vector_vector", "glsl_double"),
    }[breakage]
    for name, old, new in edits[lang]:
        _edit(folder, name, old, new)
    report = verify_dir(folder, langs=[lang], samples=SAMPLES, out=None)
    broken_variant = variant if lang == "glsl" else lang
    for row in report.rows:
        if row.kernel == kernel and row.lang == broken_variant:
            assert not row.ok, row
            assert "worst: sample" in row.message
        else:
            assert row.ok, row  # only the broken kernel (and GLSL variant) fails
    assert report.failed == 1
    assert main_verify([str(folder), "--lang", lang, "--samples", "8"]) == 1


def test_dropped_nonzero_output_blade_fails(tmp_path):
    """A kernel whose output.blades miss a blade that is nonzero fails (Python)."""
    folder = _copy(tmp_path)
    man = json.loads((folder / "manifest.json").read_text())
    k = next(k for k in man["kernels"] if k["name"] == "gp_vector_vector")
    k["output"]["blades"] = ["e01", "e20", "e12"]  # the scalar part dropped
    (folder / "manifest.json").write_text(json.dumps(man))
    _edit(folder, "pga2d.py", "return (a1 * b1 + a2 * b2, a0 * b1", "return (a0 * b1")
    row = verify_dir(folder, langs="python", samples=8, out=None).row("gp_vector_vector",
                                                                      "python")
    assert not row.ok and "blade 1 (not in the emitted output)" in row.message


@need("c")
def test_unit_weight_is_filled_with_one(tmp_path):
    """The harness fills the unread weight field of a unit point with 1.0."""
    folder = _copy(tmp_path)
    _edit(folder, "pga2d.h", "r.e1 = P.e01 - Q.e01;", "r.e1 = P.e01 * P.e12 - Q.e01 * Q.e12;")
    assert verify_dir(folder, langs="c", samples=8, out=None).ok


@need("c")
def test_c_struct_layout_is_checked(tmp_path):
    """Fields are set by name, so only the layout check sees a struct in another order."""
    folder = _copy(tmp_path)
    _edit(folder, "pga2d.h", "typedef struct { double e0; double e1; double e2; } pga2d_vector;",
          "typedef struct { double e1; double e0; double e2; } pga2d_vector;")
    report = verify_dir(folder, langs="c", samples=4, out=None)
    row = report.row("wedge_vector_vector", "c")
    assert not row.ok and "pga2d_vector is not an array of its 3 fields" in row.message
    assert report.row("sandwich_motor_point", "c").ok  # uses no pga2d_vector


@pytest.mark.skipif(not (HAVE["c"] and HAVE["rust"]), reason="gcc or rustc not installed")
def test_float_scalar_c_and_rust(tmp_path):
    """"scalar": "float": C float and Rust f32 are compared with the float tolerance."""
    folder = _copy(tmp_path)
    for name, old, new in [("pga2d.h", "double", "float"), ("pga2d.rs", "f64", "f32")]:
        path = folder / name
        path.write_text(path.read_text().replace(old, new))
    man = json.loads((folder / "manifest.json").read_text())
    man["scalar"] = "float"
    (folder / "manifest.json").write_text(json.dumps(man))
    report = verify_dir(folder, langs="c,rust", samples=SAMPLES, out=None)
    assert report.ok, report.format()
    assert max(r.max_abs_err for r in report.rows) > 1e-9  # really ran in float
    # and a float-sized error is still caught: e12 of a ^ b off by 1e-2
    _edit(folder, "pga2d.h", "r.e12 = a.e1 * b.e2 - a.e2 * b.e1;\n    r.e20 = a.e2 * b.e0 - a.e0 * b.e2;\n    r.e01",
          "r.e12 = a.e1 * b.e2 - a.e2 * b.e1 + 0.01f;\n    r.e20 = a.e2 * b.e0 - a.e0 * b.e2;\n    r.e01")
    assert not verify_dir(folder, langs="c", samples=8, out=None).row(
        "wedge_vector_vector", "c").ok


# ---------------------------------------------------------------------------------------
# missing toolchains and other explicit failures
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("lang,tool", [("c", "gcc"), ("rust", "rustc"),
                                       ("glsl", "glslangValidator")])
def test_missing_toolchain_is_a_failure(monkeypatch, lang, tool):
    real = shutil.which
    monkeypatch.setattr(run_c.shutil, "which", lambda name: None if name == tool else real(name))
    report = verify_dir(FIXTURE, langs=[lang], samples=4, out=None)
    assert report.failed == len(report.rows) > 0
    assert all(tool in r.message for r in report.rows)


def test_missing_moderngl_is_a_failure(monkeypatch):
    if shutil.which("glslangValidator") is None:
        pytest.skip("glslangValidator not installed")
    monkeypatch.setitem(sys.modules, "moderngl", None)
    report = verify_dir(FIXTURE, langs=["glsl"], samples=4, out=None)
    assert report.failed == len(report.rows) > 0
    assert all("moderngl" in r.message for r in report.rows)


def test_requested_language_not_emitted_fails(tmp_path):
    folder = _copy(tmp_path)
    man = json.loads((folder / "manifest.json").read_text())
    del man["files"]["rust"]
    (folder / "manifest.json").write_text(json.dumps(man))
    report = verify_dir(folder, langs=["rust", "python"], samples=4, out=None)
    assert [r.ok for r in report.rows if r.lang == "rust"] == [False] * 4
    assert all(r.ok for r in report.rows if r.lang == "python")


def test_all_samples_skipped_is_a_failure(monkeypatch):
    real = reference.evaluate_named

    def nan_for_gp(expr, d, inputs, out_blades, **kw):
        res = np.asarray(real(expr, d, inputs, out_blades, **kw), dtype=float)
        return res * np.nan if expr == "a * b" else res

    monkeypatch.setattr(reference, "evaluate_named", nan_for_gp)
    report = verify_dir(FIXTURE, langs="python", samples=6, out=None)
    row = report.row("gp_vector_vector", "python")
    assert not row.ok and "skipped" in row.message
    assert report.row("wedge_vector_vector", "python").ok


# ---------------------------------------------------------------------------------------
# the GLSL harness: one shader per variant, flat, a fixed number of SSBO accesses
# ---------------------------------------------------------------------------------------
def _fixture_kernels():
    man = _manifest()
    alg = model.AlgebraInfo.from_manifest(man["algebra"])
    ks = []
    for i, raw in enumerate(man["kernels"]):
        blades, fields, _ = model.output_of(raw)
        ks.append(model.CheckedKernel(i, raw["name"], raw["expr"], raw, model.inputs_of(raw),
                                 blades, fields))
    return ks, alg


def test_glsl_harness_is_flat():
    """Mesa llvmpipe ignores conditions nested deeper than 80 and compiles SSBO accesses
    superlinearly (docs/verification.md): the harness selects each kernel with a
    top-level if and reads/writes the buffers once, whatever the number of kernels."""
    ks, alg = _fixture_kernels()
    many = ks * 30  # 120 kernels, more than llvmpipe's nesting limit
    src = run_glsl.glsl_harness(many, alg, "float")
    stride, ostride = run_glsl.glsl_layout(many)
    assert (stride, ostride) == (7, 8)  # motor + point in; multivector out
    assert "switch" not in src and "else" not in src
    body = src[src.index("void main()"):]
    assert [ln for ln in body.splitlines() if ln.startswith("    if (pgv_k ==")] == \
        [f"    if (pgv_k == {y}) {{  // {k.name}" for y, k in enumerate(many)]
    assert body.count("pgv_in[") == stride and body.count("pgv_out[") == ostride
    assert run_glsl.glsl_harness(ks, alg, "float").count("pgv_in[") == src.count("pgv_in[")


class _CountingContext:
    """A moderngl context whose compute_shader counts its calls and rejects shaders that
    call ``refuse`` (a driver that cannot compile one kernel)."""

    def __init__(self, ctx, calls, refuse=None):
        self._ctx, self._calls, self._refuse = ctx, calls, refuse

    def __getattr__(self, name):
        return getattr(self._ctx, name)

    def compute_shader(self, source):
        self._calls.append(source)
        if self._refuse and f"pgv_r = {self._refuse}(" in source:
            raise RuntimeError(f"0:1(1): error: cannot compile {self._refuse}")
        return self._ctx.compute_shader(source)


def _count_shaders(monkeypatch, refuse=None) -> list:
    calls: list[str] = []
    real = run_glsl.GLContext.get

    def get(self):
        ctx = real(self)
        return None if ctx is None else _CountingContext(ctx, calls, refuse)

    monkeypatch.setattr(run_glsl.GLContext, "get", get)
    return calls


@need("glsl")
def test_glsl_one_shader_per_variant(monkeypatch):
    calls = _count_shaders(monkeypatch)
    report = verify_dir(FIXTURE, langs="glsl", samples=SAMPLES, out=None)
    assert report.ok, report.format()
    assert len(calls) == 3  # glsl, glsl_double, glsl_es: one compile (and dispatch) each
    assert sum(src.count("    if (pgv_k ==") for src in calls) == 4 + 3 + 4


@need("glsl")
def test_glsl_driver_rejection_is_attributed(monkeypatch):
    """A shader the driver rejects is split until the failing kernel is named."""
    calls = _count_shaders(monkeypatch, refuse="pga2d_join_point_point")
    report = verify_dir(FIXTURE, langs="glsl", samples=SAMPLES, out=None)
    for row in report.rows:
        if row.kernel == "join_point_point":
            assert not row.ok and "moderngl compile failed" in row.message, row
        else:
            assert row.ok, row
    assert report.failed == 3
    assert len(calls) > 3


# ---------------------------------------------------------------------------------------
# a library that does not compile on its own fails all its kernels, with the tool's message
# ---------------------------------------------------------------------------------------
BROKEN_LIBRARY = {
    "c": ("pga2d.h", "\nstatic int pgv_broken(void) { return }\n", "header fails gcc"),
    "rust": ("pga2d.rs", "\nfn pgv_broken() -> i32 { }\n", "does not compile as a crate"),
    "glsl": ("pga2d.glsl", "\nfloat pgv_broken() { return }\n",
             "library fails glslangValidator"),
}


@pytest.mark.parametrize("lang", ["c", "rust", "glsl"])
def test_broken_library_fails_every_kernel(tmp_path, lang):
    if not HAVE[lang]:
        pytest.skip(f"toolchain for {lang} not installed")
    folder = _copy(tmp_path)
    name, extra, message = BROKEN_LIBRARY[lang]
    path = folder / name
    path.write_text(path.read_text() + extra)
    report = verify_dir(folder, langs=[lang], samples=4, out=None)
    broken = "glsl" if lang == "glsl" else lang  # pga2d_double.glsl, pga2d_es.glsl intact
    for row in report.rows:
        if row.lang == broken:
            assert not row.ok and message in row.message, row
        else:
            assert row.ok, row
    assert report.failed == 4


def test_timings_per_phase():
    timings: dict = {}
    langs = "python,c" if HAVE["c"] else "python"
    report = verify_dir(FIXTURE, langs=langs, samples=4, out=None, timings=timings)
    assert report.ok
    expected = {"sampling", "reference", "python run", "total"}
    if HAVE["c"]:
        expected |= {"gcc", "c run"}
    assert expected <= set(timings) <= set(toolchain.PHASES) | {"total"}
    assert all(t >= 0 for t in timings.values())
    assert timings["total"] >= timings["sampling"] + timings["reference"]


# ---------------------------------------------------------------------------------------
# batch forms (manifest "batch"): rows <kernel>_batch per language
# ---------------------------------------------------------------------------------------
BATCH_FILES = {"c": "pga3d.h", "rust": "pga3d.rs", "glsl": "pga3d_kernel_batch.comp",
               "python": "pga3d.py"}


@pytest.fixture(scope="module")
def batch_lib(tmp_path_factory):
    import subprocess

    out = tmp_path_factory.mktemp("batch") / "lib"
    r = subprocess.run([sys.executable, "-m", "pgagen", "gen", "M >> P", "--dim", "3",
                        "--in", "M:motor", "--in", "P:point", "--assume", "M:normalized",
                        "--assume", "P:unit", "--batch", "--out", str(out)],
                       capture_output=True, text=True, cwd=Path(__file__).resolve().parents[2])
    assert r.returncode == 0, r.stderr
    return out


def _batch_copy(batch_lib: Path, tmp_path: Path) -> Path:
    dst = tmp_path / "lib"
    shutil.copytree(batch_lib, dst)
    return dst


def _flip_apply_sign(path: Path) -> None:
    """Flip the first '+' in the body of kernel_apply (in Rust, whose sums are fused
    multiply-adds, the sign of the first fused product: _fma(x, ...) -> _fma(-x, ...)), after
    the debug check of its assumptions (whose message names the function)."""
    text = path.read_text()
    start = body_start(text, "kernel_apply")
    if path.suffix == ".rs":
        at = text.index("_fma(", start) + len("_fma(")
        path.write_text(text[:at] + "-" + text[at:])
        return
    plus = text.index(" + ", start)
    path.write_text(text[:plus] + " - " + text[plus + 3:])


@pytest.mark.parametrize("lang", ["c", "rust", "glsl", "python"])
def test_batch_rows_pass(batch_lib, lang):
    if not HAVE[lang]:
        pytest.skip(f"toolchain for {lang} not installed")
    rep = verify_dir(batch_lib, langs=[lang], samples=SAMPLES, out=None)
    row = rep.row("kernel_batch", lang)
    assert row.ok, row.message
    assert rep.ok, rep.format()


def test_batch_rows_in_report(batch_lib):
    buf = io.StringIO()
    rep = verify_dir(batch_lib, samples=SAMPLES, out=buf)
    langs = {r.lang for r in rep.rows if r.kernel == "kernel_batch"}
    assert langs == {"c", "rust", "glsl", "python"}
    assert f"{rep.passed} passed, {rep.failed} failed" in buf.getvalue()
    # + C and Rust kernel_soa, _batch_soa, Python _batch_soa; the SIMD forms: C kernel_simd
    # and kernel_batch_simd, Rust kernel_simd; GLSL kernel_vec4 in each of the 3 libraries;
    # Python's compiled kernel_numba and kernel_batch_numba
    assert rep.passed + rep.failed == len(rep.rows) == 10 + 5 + 3 + 3 + 2
    assert {r.kernel for r in rep.rows if r.lang == "c"} >= {"kernel_soa", "kernel_batch_soa",
                                                             "kernel_simd", "kernel_batch_simd"}
    assert "kernel_simd" in {r.kernel for r in rep.rows if r.lang == "rust"}
    assert {r.lang for r in rep.rows if r.kernel == "kernel_vec4"} == \
        {"glsl", "glsl_double", "glsl_es"}


@pytest.mark.parametrize("lang", ["c", "rust", "glsl", "python"])
def test_broken_batch_apply_fails(batch_lib, tmp_path, lang):
    if not HAVE[lang]:
        pytest.skip(f"toolchain for {lang} not installed")
    folder = _batch_copy(batch_lib, tmp_path)
    _flip_apply_sign(folder / BATCH_FILES[lang])
    rep = verify_dir(folder, langs=[lang], samples=SAMPLES, out=None)
    assert not rep.row("kernel_batch", lang).ok
    assert "samples off" in rep.row("kernel_batch", lang).message
    assert rep.row("kernel", lang).ok            # the single-call kernel is untouched


@pytest.mark.skipif(not (HAVE["c"] and HAVE["glsl"]), reason="gcc or GL not available")
def test_glsl_batch_setup_from_c_without_python(batch_lib, tmp_path):
    folder = _batch_copy(batch_lib, tmp_path)
    m = json.loads((folder / "manifest.json").read_text())
    del m["files"]["python"]
    for entry in m["batch"]:
        del entry["symbols"]["python"]
    (folder / "manifest.json").write_text(json.dumps(m))
    (folder / "pga3d.py").unlink()
    rep = verify_dir(folder, langs=["c", "glsl"], samples=SAMPLES, out=None)
    assert rep.row("kernel_batch", "glsl").ok, rep.row("kernel_batch", "glsl").message
    # neither Python nor a built C library: a failure that says why
    rep = verify_dir(folder, langs=["glsl"], samples=SAMPLES, out=None)
    row = rep.row("kernel_batch", "glsl")
    assert not row.ok and "no Python module" in row.message and "C library" in row.message


@pytest.mark.skipif(not HAVE["glsl"], reason="GL not available")
def test_verify_writes_nothing_into_the_folder_it_checks(batch_lib, tmp_path):
    """The runners that import the Python module (Python itself, GLSL's batch setup) leave
    no ``__pycache__`` or numba cache beside it: the folder is as pgagen wrote it."""
    folder = _batch_copy(batch_lib, tmp_path)
    before = sorted(p.relative_to(folder) for p in folder.rglob("*"))
    rep = verify_dir(folder, langs=["python", "glsl"], samples=SAMPLES, out=None)
    assert rep.ok and rep.rows
    assert sorted(p.relative_to(folder) for p in folder.rglob("*")) == before
