"""Emit: ready packages beside a library's sources (spec keys ``packages``, ``version``).

Every package refers to the emitted files in place (nothing is copied), so the library
folder is at once a Rust crate, a CMake project and a Python project:

* ``rust``: ``Cargo.toml`` (the crate's ``lib`` is ``<prefix>.rs``) with two tests:
  ``<prefix>_abi_test.rs`` (the ABI's sizes and offsets, the batch length checks) and
  ``<prefix>_tests.rs`` (every kernel on inputs drawn at generation time against baked
  values, with the verifier's tolerance; the build adds it with :func:`add_reference_tests`
  from :func:`pgagen.verify.cases.reference_cases` and :func:`exact_cases`).
  ``cargo build --offline`` / ``cargo test --offline`` in the folder.
* ``cmake``: ``CMakeLists.txt`` with an INTERFACE target ``<prefix>::<prefix>`` for the C
  and C++ headers, install rules and an exported ``<prefix>Config.cmake`` (+ version file)
  for ``find_package``.
* ``python``: ``pyproject.toml`` (setuptools) so that ``pip install <folder>`` installs the
  module ``<prefix>``.

The files have plain names (no subfolders) and are listed in the manifest
(``files.packages``), so pgagen owns them like the sources.  Generation is deterministic:
the cases come from a fixed seed, and the baked values do not depend on the machine
(docs/design.md §15): :func:`exact_cases` takes each from the kernel's program in 40-digit
arithmetic (:mod:`pgagen.optimize.exact`), accepted only where the reference evaluator's
value agrees within the verifier's tolerance, rounded to 13 significant digits and written
as 0 below :data:`ZERO` of the case's scale.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np

from pgagen import __version__
from pgagen.emit.targets.registry import TARGETS
from pgagen.frontend.spec import PACKAGES as PACKAGE_NAMES
from pgagen.optimize import exact

#: package kind (the spec's names) -> the target that writes it
PACKAGE_TARGETS = {p: t for p in PACKAGE_NAMES for t in TARGETS.values() if t.package == p}
#: package kind -> the language it packages
PACKAGES = {p: t.language for p, t in PACKAGE_TARGETS.items()}
#: cases per kernel in the crate's reference test, and the sampler's seed for them
CRATE_SAMPLES = 2
CRATE_SEED = 13
#: a baked value below this fraction of its case's scale is written as 0 (the tolerance is
#: 1e-9 of the scale for double, 2e-4 for float)
ZERO = 1e-12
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


def package_files(em, packages: list[str], version: str | None) -> dict[str, str]:
    """File name -> text of the requested packages, each written by the target that owns
    it (:attr:`pgagen.emit.targets.base.Target.package`, from templates/packages/); their
    names go to ``em.file_names["packages"]`` (the manifest's ``files.packages``).  version
    None: pgagen's."""
    files: dict[str, str] = {}
    ctx = dict(em.common, version=version or __version__)
    for p in packages:
        files.update(PACKAGE_TARGETS[p].package_files(em, ctx))
    if files:
        em.file_names["packages"] = sorted(files)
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


def exact_cases(kernels, cases: list, tolerances: tuple[float, float],
                scalar: str = "double") -> list:
    """``cases`` (:class:`pgagen.verify.cases.Case`) with every expected value and scale
    computed from the kernel's program in high precision on the case's inputs (rounded to
    float first for a ``float`` library), so that they are the same on every machine.
    ValueError where the reference evaluator's value disagrees beyond the tolerance; a case
    whose program divides by an exact zero is left out."""
    by_name = {k.spec.name: k for k in kernels}
    rtol, atol = tolerances
    single = scalar == "float"
    out = []
    for case in cases:
        inputs = {n: {f: float(np.float32(v)) if single else v for f, v in fields.items()}
                  for n, fields in case.inputs.items()}
        try:
            values = exact.evaluate(by_name[case.kernel], inputs)
        except ZeroDivisionError:
            continue
        want = {f: float(v) for f, v in values.items()}
        scale = max([1.0] + [abs(v) for v in want.values()])
        for f, v in want.items():
            if abs(v - case.want[f]) > atol + rtol * max(scale, case.scale):
                raise ValueError(f"kernel {case.kernel}: the program gives {f} = {v!r}, the "
                                 f"reference evaluator {case.want[f]!r}")
        want = {f: 0.0 if abs(v) < ZERO * scale else v for f, v in want.items()}
        out.append(replace(case, inputs=inputs, want=want, scale=scale))
    return out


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
