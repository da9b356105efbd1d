"""Emit: ready packages beside a library's sources (spec keys ``packages``, ``version``).

Every package refers to the emitted files in place (nothing is copied), so the library
folder is at once a Rust crate, a CMake project and a Python project:

* ``rust``: ``Cargo.toml`` (the crate's ``lib`` is ``<prefix>.rs``) with two tests:
  ``<prefix>_abi_test.rs`` (the ABI's sizes and offsets, the batch length checks) and
  ``<prefix>_tests.rs`` (every kernel on inputs drawn at generation time against the
  reference evaluator's values, baked in with the verifier's tolerance; the build adds it
  with :func:`add_reference_tests` from :func:`pgagen.verify.cases.reference_cases`).
  ``cargo build --offline`` / ``cargo test --offline`` in the folder.
* ``cmake``: ``CMakeLists.txt`` with an INTERFACE target ``<prefix>::<prefix>`` for the C
  and C++ headers, install rules and an exported ``<prefix>Config.cmake`` (+ version file)
  for ``find_package``.
* ``python``: ``pyproject.toml`` (setuptools) so that ``pip install <folder>`` installs the
  module ``<prefix>``.

The files have plain names (no subfolders) and are listed in the manifest
(``files.packages``), so pgagen owns them like the sources.  Generation is deterministic:
the cases come from a fixed seed and the baked reference values are rounded to 13
significant digits (far below the tolerance).
"""

from __future__ import annotations

import json

from pgagen import __version__
from pgagen.frontend.spec import PACKAGES as PACKAGE_NAMES

#: package kind (the spec's names) -> the language it packages
PACKAGES = dict(zip(PACKAGE_NAMES, ("rust", "c", "python")))
#: cases per kernel in the crate's reference test, and the sampler's seed for them
CRATE_SAMPLES = 2
CRATE_SEED = 13
_PLAIN = ("f32", "f64")


def check_packages(packages, langs) -> list[str]:
    """The validated list of package kinds; ValueError naming the problem."""
    if not isinstance(packages, (list, tuple)) or not all(isinstance(p, str) for p in packages):
        raise ValueError("packages must be a list of names "
                         f"({', '.join(PACKAGES)})")
    for p in packages:
        if p not in PACKAGES:
            raise ValueError(f"unknown package '{p}' (known: {', '.join(PACKAGES)})")
        if PACKAGES[p] not in langs:
            raise ValueError(f"package '{p}' needs language '{PACKAGES[p]}' in langs")
    return sorted(set(packages), key=list(PACKAGES).index)


def check_version(version: object) -> str:
    """A package version: dot-separated numbers (valid for Cargo, CMake and pip alike)."""
    parts = version.split(".") if isinstance(version, str) else []
    if not 1 <= len(parts) <= 4 or not all(p.isascii() and p.isdigit() for p in parts):
        raise ValueError(f"version must be numbers separated by dots, like \"0.1.0\"; "
                         f"got {version!r}")
    return version


def package_files(env, common: dict, packages: list[str], file_names: dict, batches: list,
                  version: str | None) -> dict[str, str]:
    """File name -> text of the requested packages (rendered from templates/packages/);
    their names go to ``file_names["packages"]`` (the manifest's ``files.packages``).  version
    None: pgagen's."""
    files: dict[str, str] = {}
    prefix = common["prefix"]
    ctx = dict(common, version=version or __version__)
    if "rust" in packages:
        files["Cargo.toml"] = env.get_template("packages/Cargo.toml.j2").render(
            **ctx, rust_file=file_names["rust"], abi_file=f"{prefix}_abi_test.rs")
        files[f"{prefix}_abi_test.rs"] = env.get_template("packages/abi.rs.j2").render(
            **ctx, batches=batches)
    if "cmake" in packages:
        files["CMakeLists.txt"] = env.get_template("packages/CMakeLists.txt.j2").render(
            **ctx, headers=[file_names[k] for k in ("c", "cpp") if k in file_names])
    if "python" in packages:
        files["pyproject.toml"] = env.get_template("packages/pyproject.toml.j2").render(**ctx)
    if files:
        file_names["packages"] = sorted(files)
    return files


_TEST_HEAD = """//! {prefix}: every kernel on up to {samples} input(s) drawn at generation time, checked
//! against the values the reference evaluator (pgagen.reference) gave for them.  Written by
//! pgagen (packages "rust"); run with `cargo test --offline`.
//! A value passes when |got - want| <= {atol} + {rtol} * max(1, max |want|).

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

use {prefix} as lib;

fn check(kernel: &str, field: &str, got: {rtype}, want: f64, scale: f64) {{
    let tol = {atol} + {rtol} * scale;
    let err = ({got} - want).abs();
    assert!(
        err <= tol,
        "{{kernel}}.{{field}}: got {{got}}, want {{want}} (|err| {{err:e}} > {{tol:e}})"
    );
}}
"""


def add_reference_tests(files: dict[str, str], cases: list, tolerances: tuple[float, float],
                        fmt=lambda text: text) -> dict[str, str]:
    """files (a library rendered with the ``rust`` package) plus the crate's reference test
    ``<prefix>_tests.rs`` of ``cases`` (:class:`pgagen.verify.cases.Case`), declared in
    ``Cargo.toml`` and listed in the manifest's ``files.packages``; ``fmt`` (rustfmt) lays
    out the crate's two test files."""
    manifest = json.loads(files["manifest.json"])
    prefix = manifest["prefix"]
    test_file = f"{prefix}_tests.rs"
    if test_file in files:
        raise ValueError(f"package file {test_file} would replace a library file")
    rtol, atol = (_literal(t) for t in tolerances)
    rtype = "f32" if manifest.get("scalar") == "float" else "f64"
    got = "f64::from(got)" if rtype == "f32" else "got"
    parts = [_TEST_HEAD.format(prefix=prefix, samples=CRATE_SAMPLES, atol=atol, rtol=rtol,
                               rtype=rtype, got=got)]
    for kernel, function, body in rust_tests(manifest, cases):
        parts.append(f"\n#[test]\nfn {kernel}_matches_reference() {{\n{body}}}\n")
    manifest["files"]["packages"] = sorted([*manifest["files"].get("packages", []), test_file])
    cargo = files["Cargo.toml"] + f'\n[[test]]\nname = "reference"\npath = "{test_file}"\n'
    abi_file = f"{prefix}_abi_test.rs"
    return {**files, "Cargo.toml": cargo, test_file: fmt("".join(parts)),
            abi_file: fmt(files[abi_file]),
            "manifest.json": json.dumps(manifest, indent=1) + "\n"}


def _literal(x: float) -> str:
    """A Rust float literal that reads back as x exactly."""
    text = repr(float(x))
    return text if ("." in text or "e" in text) else text + ".0"


def _rounded(x: float) -> str:
    return _literal(float(f"{x:.12e}"))


def _case_lines(raw: dict, case) -> list[str]:
    """One case: a block that builds the inputs, calls the kernel, checks every field."""
    sym = raw["symbols"]["rust"]
    lines, args = ["    {"], []
    for a, (spec, typ) in enumerate(zip(raw["inputs"], sym["input_types"])):
        vals = case.inputs[spec["name"]]
        if typ in _PLAIN:                   # a plain scalar (the one ABI)
            lines.append(f"        let a{a}: {typ} = {_literal(next(iter(vals.values())))};")
        else:
            body = ", ".join(f"{f}: {_literal(v)}" for f, v in vals.items())
            lines.append(f"        let a{a} = lib::{typ} {{ {body} }};")
        args.append(f"a{a}")
    lines.append(f"        let r = lib::{sym['function']}({', '.join(args)});")
    plain = sym["output_type"] in _PLAIN
    for f, v in case.want.items():
        got = "r" if plain else f"r.{f}"
        lines.append(f'        check("{case.kernel}", "{f}", {got}, {_rounded(v)}, '
                     f"{_rounded(case.scale)});")
    return lines + ["    }"]


def rust_tests(manifest: dict, cases: list) -> list[tuple[str, str, str]]:
    """(kernel, Rust function, test body) per kernel with cases, in manifest order."""
    kernels = {k["name"]: k for k in manifest["kernels"]}
    bodies: dict[str, list[str]] = {}
    for case in cases:
        bodies.setdefault(case.kernel, []).extend(_case_lines(kernels[case.kernel], case))
    return [(k, kernels[k]["symbols"]["rust"]["function"], "\n".join(b) + "\n")
            for k, b in bodies.items()]
