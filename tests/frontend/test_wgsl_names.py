"""The identifier policy and WGSL (pgagen.frontend.names, core/targets.py's WGSL table): an
input named by a word WGSL reserves is refused with one line that names WGSL; kernels named by
such words keep them inside the prefixed WGSL names, and the library passes naga."""

from __future__ import annotations

import pytest

from pgagen.build import compile_all, emit
from pgagen.core.targets import C, GLSL, PYTHON, RUST, WGSL
from pgagen.frontend import names as N
from pgagen.frontend.spec import kernel_spec

from helpers import HAVE

#: words only WGSL reserves (no other table has them): their refusal comes from WGSL's table
WGSL_ONLY = sorted(WGSL - C - GLSL - RUST - PYTHON)


def test_wgsl_table_has_the_language_and_its_types():
    for word in ("fn", "let", "var", "alias", "override", "enable", "requires", "f32", "vec3f",
                 "array", "bitcast", "workgroupBarrier", "atan2", "arrayLength"):
        assert word in WGSL, word
    assert len(WGSL_ONLY) > 100


@pytest.mark.parametrize("word", WGSL_ONLY[::7])
def test_wgsl_word_as_input_is_refused(word):
    if not N.IDENT_RE.match(word):
        pytest.skip(f"{word!r} is not an identifier of the rule")
    with pytest.raises(N.NameError_) as exc:
        N.check_input(word)
    assert "reserved in WGSL" in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.skipif(not HAVE["wgsl"], reason="wgpu or a Vulkan CPU adapter not installed")
def test_kernels_named_by_wgsl_words_pass_naga(tmp_path):
    from pgagen.verify.run_wgsl import devices, naga_error

    words = [w for w in ("alias", "override", "enable", "continuing", "bitcast", "workgroup")
             if N.LOWER_RE.match(w)]
    specs = [(kernel_spec(w, "A * B", 3, ["A:motor", "B:motor"], []), True) for w in words]
    kernels, _ = compile_all(specs, None, jobs=1)
    out = emit(kernels, [], "lib", ["wgsl"], "float", "test", tmp_path / "lib")
    text = (out / "lib.wgsl").read_text()
    assert all(f"fn lib_{w}(" in text for w in words)
    assert naga_error(devices()[0][0][1], text) is None
