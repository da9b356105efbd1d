"""Emit target Rust's package test (docs/design.md §7, §15): the crate's reference test
``<prefix>_tests.rs``, every kernel on inputs drawn at generation time against baked values
(:func:`pgagen.emit.packages.exact_cases`), declared in ``Cargo.toml``.
"""

from __future__ import annotations

#: cases per kernel in the crate's reference test, and the sampler's seed for them
CRATE_SAMPLES = 2
CRATE_SEED = 13
_PLAIN = ("f32", "f64")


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


def add_reference_tests(library, cases: list, tolerances: tuple[float, float],
                        fmt=lambda text: text) -> None:
    """Complete ``library`` (:class:`pgagen.emit.library.Library`, rendered with the ``rust``
    package) with the crate's reference test ``<prefix>_tests.rs`` of ``cases``
    (:class:`pgagen.verify.cases.Case`), declared in ``Cargo.toml`` and listed in the
    manifest model's ``files.packages``; ``fmt`` (rustfmt) lays out the crate's two test
    files."""
    files, manifest = library.files, library.manifest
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
    files["Cargo.toml"] += f'\n[[test]]\nname = "reference"\npath = "{test_file}"\n'
    abi_file = f"{prefix}_abi_test.rs"
    files[test_file] = fmt("".join(parts))
    files[abi_file] = fmt(files[abi_file])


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
