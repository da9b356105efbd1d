"""The identifier policy (pgagen.frontend.names): every reserved word of C/C++, Rust, GLSL and
Python as a kernel name is renamed and the library compiles in every language (gcc -std=c99,
g++, rustc --crate-type rlib, glslangValidator, Python import and call), or is refused with
one line; reserved input names, library names and generated-name collisions are refused."""

from __future__ import annotations

import importlib.util
import random
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pgagen.build import compile_all, emit
from pgagen.frontend import names as N
from pgagen.frontend.spec import kernel_spec

ALL_RESERVED = sorted(set().union(*N.RESERVED.values()) | N.GENERATOR)
needs = {tool: shutil.which(tool) for tool in ("gcc", "g++", "rustc", "glslangValidator")}


def _build(tmp: Path, prefix: str, rows) -> tuple[Path, dict]:
    """rows: (kernel name, [inputs], expr); returns (folder, manifest)."""
    import json

    specs = [(kernel_spec(n, e, 3, ins, []), True) for n, ins, e in rows]
    kernels, _ = compile_all(specs, None, jobs=1)
    out = emit(kernels, [], prefix, ["c", "rust", "glsl", "python"], "double", "test",
               tmp / prefix)
    return out, json.loads((out / "manifest.json").read_text())


def _compile_everything(folder: Path, prefix: str, tmp: Path) -> None:
    main_c = tmp / "main.c"
    main_c.write_text(f'#include "{prefix}.h"\nint main(void) {{ return 0; }}\n')
    for cc, std in (("gcc", "-std=c99"), ("gcc", "-std=c11"), ("g++", "-std=c++17")):
        lang = ["-x", "c++"] if cc == "g++" else []
        r = subprocess.run([cc, std, "-Wall", "-Wextra", "-Werror", "-fsyntax-only", *lang,
                            f"-I{folder}", str(main_c)], capture_output=True, text=True)
        assert r.returncode == 0, (cc, std, r.stderr[:3000])
    r = subprocess.run(["rustc", "--crate-type", "rlib", "-D", "warnings", "--edition",
                        "2021", "-o", str(tmp / "lib.rlib"), str(folder / f"{prefix}.rs")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[:3000]
    for src, head in ((f"{prefix}.glsl", "#version 430\n"),
                      (f"{prefix}_double.glsl", "#version 430\n"),
                      (f"{prefix}_es.glsl", "#version 310 es\nprecision highp float;\n")):
        shader = tmp / "k.comp"
        shader.write_text(head + "layout(local_size_x = 1) in;\n" + (folder / src).read_text()
                          + "void main() {}\n")
        r = subprocess.run(["glslangValidator", str(shader)], capture_output=True, text=True)
        assert r.returncode == 0, (src, r.stdout[-3000:])


def _import(folder: Path, prefix: str):
    spec = importlib.util.spec_from_file_location(f"_t_{prefix}", folder / f"{prefix}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.skipif(not all(needs.values()), reason=f"needs {needs}")
def test_every_reserved_word_as_kernel_name_is_renamed_and_compiles_or_refused(tmp_path):
    rows, refused = [], []
    for word in ALL_RESERVED:
        try:
            N.check_identifier(word, "kernel name", lower=True)
            N.library_names("lib", [N.KernelNames(w, ("P",), ("point",), "point")
                                    for w, _, _ in rows + [(word, None, None)]])
        except N.NameError_ as err:
            assert "\n" not in str(err) and word in str(err)
            refused.append(word)
            continue
        rows.append((word, ["P:point"], "2 * P"))
    # only names outside the rule: a leading underscore or capitals (Rust functions are
    # snake_case)
    assert all(w.startswith("_") or w != w.lower() for w in refused), refused
    folder, man = _build(tmp_path, "lib", rows)
    _compile_everything(folder, "lib", tmp_path)
    mod = _import(folder, "lib")
    p = np.array([1.0, 0.25, -2.0, 3.5])                # e123, e032, e013, e021
    by_name = {k["name"]: k for k in man["kernels"]}
    renamed = 0
    for word, _, _ in rows:
        sym = by_name[word]["symbols"]
        for lang in ("rust", "python"):
            want = word + "_" if word in N.RESERVED[lang] else word
            assert sym[lang]["function"] == want
            renamed += want != word
        assert sym["c"]["function"] == f"lib_{word}"
        got = getattr(mod, sym["python"]["function"])(mod.Point(*p))
        assert np.allclose(np.asarray(got, dtype=float), 2 * p)
    assert renamed > 100


@pytest.mark.skipif(not all(needs.values()), reason=f"needs {needs}")
def test_random_identifiers_as_kernel_and_input_names_compile_or_are_refused(tmp_path):
    """Random names under the rule (biased towards short and reserved-looking ones): each is
    refused with one line, or the whole library compiles in every language."""
    rng = random.Random(12)
    alphabet = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"

    def ident():
        if rng.random() < 0.3:
            return rng.choice(ALL_RESERVED)
        n = rng.choice([1, 1, 2, 3, 5, 8])
        s = rng.choice(alphabet[:52]) + "".join(rng.choice(alphabet) for _ in range(n - 1))
        if rng.random() < 0.2:
            s += "_" + rng.choice(["setup", "out", "i", "coefs", "batch", "t"])
        return s

    rows, seen, refused = [], set(), 0
    for _ in range(150):
        k, a, b = ident().lower(), ident(), ident()
        cand = rows + [(k, [f"{a}:point", f"{b}:point"], f"{a} & {b}")]
        try:
            if k in seen or a == b:
                raise N.NameError_("duplicate")
            spec = kernel_spec(k, f"{a} & {b}", 3, [f"{a}:point", f"{b}:point"], [])
            N.library_names("rnd", [N.KernelNames(n, tuple(x.split(":")[0] for x in ins),
                                                  ("point", "point"), "line")
                                    for n, ins, _ in cand])
        except ValueError as err:
            assert "\n" not in str(err)
            refused += 1
            continue
        assert spec.name == k
        seen.add(k)
        rows = cand
    assert len(rows) > 30 and refused > 30
    folder, man = _build(tmp_path, "rnd", rows)
    _compile_everything(folder, "rnd", tmp_path)
    mod = _import(folder, "rnd")
    for k in man["kernels"]:
        assert callable(getattr(mod, k["symbols"]["python"]["function"]))


@pytest.mark.parametrize("word", ALL_RESERVED)
def test_reserved_input_names_are_refused(word):
    with pytest.raises(ValueError) as err:
        kernel_spec("k", f"{word} + {word}", 3, [f"{word}:point"], [])
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("name,why", [
    ("e12", "blade"), ("point", "kind"), ("normalize", "function"), ("r", "generated"),
    ("out", "reserved"), ("_d12", "identifier"), ("_np", "identifier"), ("self", "Rust"),
    ("type", "Rust"), ("int", "C"), ("vec4", "GLSL"), ("lambda", "Python"),
])
def test_input_name_refusals_say_why(name, why):
    with pytest.raises(ValueError, match=why):
        kernel_spec("k", "P", 3, [f"{name}:point", "P:point"], [])


@pytest.mark.parametrize("name", ["../evil", "/abs", "a-b", "a b", "", "a__b", "a_", "_a",
                                  "9lives", "x" * 64, "pga.3d", "Pga3d"])
def test_library_names_are_identifiers_never_paths(name):
    with pytest.raises(N.NameError_, match="identifier"):
        N.check_prefix(name)


@pytest.mark.parametrize("name", ["std", "core", "numpy", "math", "int", "gl_lib", "fn"])
def test_library_names_that_would_shadow_are_refused(name):
    with pytest.raises(N.NameError_):
        N.check_prefix(name)


def test_collisions_of_generated_names_are_refused():
    K = N.KernelNames
    with pytest.raises(N.NameError_, match="k_setup"):          # batch k beside k_setup
        N.library_names("lib", [K("k", ("V", "X"), ("motor", "point"), "point",
                                  (("V",), ("X",))), K("k_setup", ("P",), ("point",))])
    with pytest.raises(N.NameError_, match="lib_point"):        # kernel named like a kind
        N.library_names("lib", [K("point", ("P",), ("point",), "point")])
    with pytest.raises(N.NameError_, match="x_out"):            # x's output type
        N.library_names("lib", [K("x", ("P",), ("point",), "x_out"),
                                K("x_out", ("P",), ("point",), "point")])
    with pytest.raises(N.NameError_, match="p_i"):              # Rust batch loop variables
        N.library_names("lib", [K("k", ("V", "P", "p"), ("motor", "point", "point"),
                                  "point", (("V",), ("P", "p")))])
    with pytest.raises(N.NameError_, match="generated name"):   # input = a function
        N.library_names("lib", [K("k", ("f",), ("point",), "point"),
                                K("f", ("P",), ("point",), "point")])
    for form in N.VECTOR_FORMS:                                 # k beside k_<form>
        with pytest.raises(N.NameError_, match=f"the {form} form of kernel 'k'"):
            N.library_names("lib", [K("k", ("A", "B"), ("motor", "motor"), "motor"),
                                    K(f"k_{form}", ("A", "B"), ("motor", "motor"), "motor")])
    with pytest.raises(N.NameError_, match="vec4 conversion of kind motor"):
        N.library_names("lib", [K("k", ("A", "B"), ("motor", "motor"), "motor"),
                                K("motor_to_vec4", ("A",), ("motor",), "motor")])
    # the standard names pass
    N.library_names("pga3d", [K("motor_on_point", ("M", "P"), ("motor", "point"), "point",
                                (("M",), ("P",)))])


def test_cli_renames_keyword_kernels_and_refuses_reserved_inputs(tmp_path):
    def run(*a):
        return subprocess.run([sys.executable, "-m", "pgagen", *a], capture_output=True,
                              text=True, cwd=tmp_path, timeout=120)

    r = run("gen", "P & Q", "--dim", "3", "--in", "P:point", "--in", "Q:point", "--name",
            "match", "--out", "o", "--lang", "rust,python")
    assert r.returncode == 0, r.stderr
    assert "pub fn match_(" in (tmp_path / "o" / "pga3d.rs").read_text()
    assert "def match_(" in (tmp_path / "o" / "pga3d.py").read_text()
    for bad in (["--in", "self:point", "--in", "Q:point"], ["--in", "P:point", "--in",
                                                             "_d12:point"]):
        r = run("gen", "P & Q", "--dim", "3", *bad, "--out", "o2")
        assert r.returncode == 2 and len(r.stderr.splitlines()) == 1, r.stderr
        assert not (tmp_path / "o2").exists()
    r = run("gen", "P & Q", "--dim", "3", "--in", "P:point", "--in", "Q:point", "--out",
            "o3", "--name", "point")
    assert r.returncode == 2 and "collides" in r.stderr and not (tmp_path / "o3").exists()


@pytest.mark.skipif(not all(needs.values()), reason=f"needs {needs}")
def test_capital_inputs_reserved_in_rust_snake_case_get_a_trailing_underscore(tmp_path):
    """R, MOVE, Fn are Rust parameters r_, move_, fn_ (r is the generator's result, move and
    fn are keywords); every language compiles and the kernel computes P + Q + R."""
    folder, man = _build(tmp_path, "lib", [("sum3", ["R:point", "MOVE:point", "Fn:point"],
                                            "R + MOVE + Fn")])
    rust = (folder / "lib.rs").read_text()
    assert "pub fn sum3(r_: Point, move_: Point, fn_: Point)" in rust
    _compile_everything(folder, "lib", tmp_path)
    mod = _import(folder, "lib")
    a, b, c = (np.array(v) for v in ([1.0, 2, 3, 4], [0.5, -1, 2, 0], [-2.0, 0.25, 1, 3]))
    got = mod.sum3(mod.Point(*a), mod.Point(*b), mod.Point(*c))
    assert np.allclose(np.asarray(got, dtype=float), a + b + c)
