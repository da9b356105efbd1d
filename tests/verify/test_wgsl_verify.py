"""`pgagen verify` of the WGSL target (pgagen/verify/run_wgsl.py): naga validates, every kernel
and batch entry point runs as a compute shader on the CPU adapter (lavapipe) against the
reference evaluator, and a mutated kernel, batch part or syntax error fails."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from pgagen.cli import main
from pgagen.verify import main_verify, verify_dir

from helpers import HAVE, need

pytestmark = need("wgsl")
SAMPLES = 24


@pytest.fixture(scope="module")
def batch_lib(tmp_path_factory) -> Path:
    """M >> P (normalized motor, unit point) with its batch split, WGSL and Python."""
    out = tmp_path_factory.mktemp("wgsl") / "lib"
    assert main(["gen", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
                 "--assume", "M:normalized", "--assume", "P:unit", "--batch", "--name", "k",
                 "--lang", "wgsl,python", "--out", str(out)]) == 0
    return out


def _copy(src: Path, tmp_path: Path) -> Path:
    dst = tmp_path / "lib"
    shutil.copytree(src, dst)
    return dst


def _flip_first_plus(path: Path, function: str) -> None:
    """The first ' + ' in the body of ``function`` becomes ' - '."""
    text = path.read_text()
    at = text.index(" + ", text.index(f"fn {function}("))
    path.write_text(text[:at] + " - " + text[at + 3:])


def test_kernel_and_batch_entry_points_pass(batch_lib):
    rep = verify_dir(batch_lib, langs=["wgsl"], samples=SAMPLES, out=None)
    names = {r.kernel for r in rep.rows if r.lang == "wgsl"}
    assert names == {"k", "k_batch", "k_batch_soa", "k_vec4"}, rep.format()
    assert rep.ok, rep.format()
    assert all(f"{SAMPLES} samples" in r.message for r in rep.rows)


def test_mutated_kernel_fails(batch_lib, tmp_path):
    """A sign flipped in the single kernel fails its row with the worst sample named; the
    batch entry points, which call the untouched setup/apply, still pass."""
    folder = _copy(batch_lib, tmp_path)
    _flip_first_plus(folder / "pga3d.wgsl", "pga3d_k")
    rep = verify_dir(folder, langs=["wgsl"], samples=SAMPLES, out=None)
    row = rep.row("k", "wgsl")
    assert not row.ok and "samples off; worst: sample" in row.message
    assert rep.row("k_batch", "wgsl").ok and rep.row("k_batch_soa", "wgsl").ok
    assert rep.row("k_vec4", "wgsl").ok
    assert main_verify([str(folder), "--lang", "wgsl", "--samples", "8"]) == 1


def test_mutated_apply_fails_both_batch_layouts(batch_lib, tmp_path):
    folder = _copy(batch_lib, tmp_path)
    _flip_first_plus(folder / "pga3d.wgsl", "pga3d_k_apply")
    rep = verify_dir(folder, langs=["wgsl"], samples=SAMPLES, out=None)
    assert rep.row("k", "wgsl").ok
    for name in ("k_batch", "k_batch_soa"):
        assert not rep.row(name, "wgsl").ok
        assert "samples off" in rep.row(name, "wgsl").message


def test_mutated_vec4_form_fails(batch_lib, tmp_path):
    """A sign flipped in the vec4 form (GLSL's lane program, printed in WGSL): only it fails."""
    folder = _copy(batch_lib, tmp_path)
    _flip_first_plus(folder / "pga3d.wgsl", "pga3d_k_vec4")
    rep = verify_dir(folder, langs=["wgsl"], samples=SAMPLES, out=None)
    assert not rep.row("k_vec4", "wgsl").ok
    assert all(rep.row(n, "wgsl").ok for n in ("k", "k_batch", "k_batch_soa"))


def test_mutated_soa_stream_fails(batch_lib, tmp_path):
    """Two input streams of the structure-of-arrays entry point swapped: only it fails."""
    folder = _copy(batch_lib, tmp_path)
    path = folder / "pga3d_batch.wgsl"
    text = path.read_text()
    old = "pga3d__in[0u * n + i], pga3d__in[1u * n + i]"
    assert text.count(old) == 1
    path.write_text(text.replace(old, "pga3d__in[1u * n + i], pga3d__in[0u * n + i]"))
    rep = verify_dir(folder, langs=["wgsl"], samples=SAMPLES, out=None)
    assert not rep.row("k_batch_soa", "wgsl").ok
    assert rep.row("k_batch", "wgsl").ok and rep.row("k", "wgsl").ok


def test_invalid_wgsl_is_rejected_by_naga(batch_lib, tmp_path):
    """A statement without its ';': every kernel fails with naga's message and the line."""
    folder = _copy(batch_lib, tmp_path)
    path = folder / "pga3d.wgsl"
    text = path.read_text()
    at = text.index(";", text.index("fn pga3d_k("))
    path.write_text(text[:at] + text[at + 1:])
    rep = verify_dir(folder, langs=["wgsl"], samples=8, out=None)
    assert not rep.ok
    for row in rep.rows:
        assert not row.ok and "library fails naga" in row.message, row
        assert "wgsl:" in row.message          # naga's location of the error


def test_broken_batch_file_fails_its_rows(batch_lib, tmp_path):
    folder = _copy(batch_lib, tmp_path)
    path = folder / "pga3d_batch.wgsl"
    path.write_text(path.read_text().replace("let r = pga3d_k_apply(", "let r = pga3d_k_nope(",
                                             1))
    rep = verify_dir(folder, langs=["wgsl"], samples=8, out=None)
    assert rep.row("k", "wgsl").ok
    assert not rep.row("k_batch", "wgsl").ok and "pga3d_k_nope" in \
        rep.row("k_batch", "wgsl").message


def test_symbols_that_are_not_identifiers_are_refused(batch_lib, tmp_path):
    """The manifest's symbols go into the harness's text: anything but an identifier is a
    failing row, never shader code."""
    folder = _copy(batch_lib, tmp_path)
    man = json.loads((folder / "manifest.json").read_text())
    man["kernels"][0]["symbols"]["wgsl"]["function"] = "pga3d_k(M, P); } fn x() {"
    (folder / "manifest.json").write_text(json.dumps(man))
    row = verify_dir(folder, langs=["wgsl"], samples=8, out=None).row("k", "wgsl")
    assert not row.ok and "not identifiers" in row.message


def test_missing_wgpu_is_a_failure(batch_lib, monkeypatch):
    from pgagen.verify import run_wgsl

    monkeypatch.setattr(run_wgsl, "devices", lambda: ([], run_wgsl.WGPU_MISSING))
    rep = verify_dir(batch_lib, langs=["wgsl"], samples=4, out=None)
    assert not rep.ok and all("toolchain missing" in r.message for r in rep.rows)


def test_cpu_adapter_is_lavapipe():
    from pgagen.verify.run_wgsl import devices

    found, error = devices()
    assert error is None
    assert "llvmpipe" in found[0][0]


@pytest.mark.skipif(not HAVE["c"], reason="gcc not installed")
def test_float_and_double_libraries_both_get_f32_wgsl(tmp_path):
    """WGSL is f32 whatever the library's scalar; its rows are checked in float precision."""
    out = tmp_path / "lib"
    assert main(["gen", "A * B", "--dim", "3", "--in", "A:motor", "--in", "B:motor",
                 "--scalar", "double", "--lang", "c,wgsl", "--out", str(out)]) == 0
    assert "f64" not in (out / "pga3d.wgsl").read_text()
    rep = verify_dir(out, samples=8, out=None)
    assert rep.ok, rep.format()
    assert {r.lang for r in rep.rows} >= {"c", "wgsl"}


@pytest.mark.skipif(not HAVE["glsl"], reason="glslangValidator or an OpenGL 4.3 context missing")
def test_glsl_and_wgsl_in_one_run(tmp_path):
    """GLSL's batch shaders run after WGSL in the same process: wgpu's Vulkan start does not
    take the GL context away from them."""
    out = tmp_path / "lib"
    assert main(["gen", "M >> P", "--dim", "2", "--in", "M:motor", "--in", "P:point",
                 "--assume", "M:normalized", "--batch", "--name", "k",
                 "--lang", "glsl,python,wgsl", "--out", str(out)]) == 0
    rep = verify_dir(out, samples=8, out=None)
    assert rep.ok, rep.format()
    assert rep.row("k_batch", "glsl").ok and rep.row("k_batch", "wgsl").ok
