"""Emit: ready packages beside a library's sources (spec key ``packages``, README "Packages").

Every package refers to the emitted files in place (nothing is copied), so the library
folder is at once a Rust crate, a CMake project and a Python project:

* ``rust``: ``Cargo.toml`` (the crate's ``lib`` is ``<prefix>.rs``) and
  ``<prefix>_tests.rs``, the crate's test: every kernel on inputs drawn at generation time
  against the reference evaluator's values (:func:`pgagen.verify.cases.reference_cases`),
  baked in with the verifier's tolerance; ``cargo build --offline`` / ``cargo test --offline``.
* ``cmake``: ``CMakeLists.txt`` with an INTERFACE target ``<prefix>::<prefix>`` for the C
  (and C++) headers, install rules and an exported ``<prefix>Config.cmake`` for
  ``find_package``.
* ``python``: ``pyproject.toml`` (setuptools) so that ``pip install <folder>`` installs the
  module ``<prefix>``.

The package files are listed in the manifest (``files.packages``), so pgagen owns them like
the sources.  Generation is deterministic: the cases come from a fixed seed and the baked
reference values are rounded to 13 significant digits (far below the tolerance).
"""

from __future__ import annotations

import json
from functools import lru_cache

import jinja2

from pgagen.emit.library import template_dir

#: package kind -> the language whose file it packages
PACKAGES = {"rust": "rust", "cmake": "c", "python": "python"}
#: cases per kernel in the crate's test, and the sampler's seed for them
CRATE_SAMPLES = 2
CRATE_SEED = 13
_PLAIN = ("f32", "f64")


def check_packages(packages: object, langs: list[str]) -> list[str]:
    """The validated package kinds in canonical order; ValueError (one line) otherwise."""
    if not isinstance(packages, (list, tuple)) or not all(isinstance(p, str) for p in packages):
        raise ValueError(f"packages must be a list of names ({', '.join(PACKAGES)})")
    for p in packages:
        if p not in PACKAGES:
            raise ValueError(f"unknown package '{p}' (known: {', '.join(PACKAGES)})")
        if PACKAGES[p] not in langs:
            raise ValueError(f"package '{p}' needs language '{PACKAGES[p]}' in langs")
    return [p for p in PACKAGES if p in packages]


def check_version(version: object) -> str:
    """A package version: dot-separated numbers (valid for Cargo, CMake and pip alike)."""
    parts = version.split(".") if isinstance(version, str) else []
    if not 1 <= len(parts) <= 4 or not all(p.isdigit() for p in parts):
        raise ValueError(f"version must be numbers separated by dots, like \"0.1.0\"; "
                         f"got {version!r}")
    return version


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir())),
                              trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                              undefined=jinja2.StrictUndefined, autoescape=False)


def add_packages(files: dict[str, str], packages: list[str], version: str, command: str,
                 crate_cases=None) -> dict[str, str]:
    """files (a rendered library: name -> text) plus the requested packages; the manifest's
    ``files.packages`` lists the added names.  crate_cases: ``(cases, (rtol, atol))`` of
    :func:`pgagen.verify.cases.reference_cases`, needed for ``rust``."""
    if not packages:
        return files
    env = _environment()
    manifest = json.loads(files["manifest.json"])
    names = manifest["files"]
    prefix = manifest["prefix"]
    ctx = {"prefix": prefix, "version": version, "command": command,
           "title": f"{prefix}: PGA kernels for R({manifest['algebra']['dim']},0,1)"}
    out: dict[str, str] = {}
    if "rust" in packages:
        test_file = f"{prefix}_tests.rs"
        out["Cargo.toml"] = env.get_template("packages/Cargo.toml.j2").render(
            **ctx, rust_file=names["rust"], test_file=test_file,
            include=["Cargo.toml", names["rust"], test_file])
        out[test_file] = env.get_template("packages/reference_tests.rs.j2").render(
            **ctx, **rust_tests(manifest, *crate_cases))
    if "cmake" in packages:
        headers = [names[k] for k in ("c", "cpp", "c_soa") if isinstance(names.get(k), str)]
        out["CMakeLists.txt"] = env.get_template("packages/CMakeLists.txt.j2").render(
            **ctx, headers=headers)
    if "python" in packages:
        deps = ["numpy"] if "import numpy" in files[names["python"]] else []
        out["pyproject.toml"] = env.get_template("packages/pyproject.toml.j2").render(
            **ctx, module=names["python"].removesuffix(".py"), dependencies=deps)
    clash = sorted(set(out) & set(files))
    if clash:
        raise ValueError(f"package file {clash[0]} would replace a library file")
    names["packages"] = sorted(out)
    return {**files, **out, "manifest.json": json.dumps(manifest, indent=1) + "\n"}


def _literal(x: float) -> str:
    """A Rust float literal that reads back as x exactly."""
    text = repr(float(x))
    return text if ("." in text or "e" in text) else text + ".0"


def _rounded(x: float) -> str:
    return _literal(float(f"{x:.12e}"))


def rust_tests(manifest: dict, cases: list, tolerances: tuple[float, float]) -> dict:
    """Template data of the crate's test: one ``#[test]`` per kernel with its cases, calls
    written with the manifest's Rust symbols (a plain ``f32``/``f64`` scalar or a struct)."""
    kernels = {k["name"]: k for k in manifest["kernels"]}
    tests: dict[str, dict] = {}
    for case in cases:
        raw = kernels[case.kernel]
        sym = raw["symbols"]["rust"]
        args = []
        for spec, typ in zip(raw["inputs"], sym["input_types"]):
            vals = case.inputs[spec["name"]]
            if typ in _PLAIN:
                args.append({"annot": f": {typ}", "value": _literal(next(iter(vals.values())))})
            else:
                body = ", ".join(f"{f}: {_literal(v)}" for f, v in vals.items())
                args.append({"annot": "", "value": f"lib::{typ} {{ {body} }}"})
        member = "" if sym["output_type"] in _PLAIN else "."
        checks = [{"field": f, "member": member + f if member else "", "want": _rounded(v)}
                  for f, v in case.want.items()]
        test = tests.setdefault(case.kernel, {"name": f"{case.kernel}_matches_reference",
                                              "kernel": case.kernel,
                                              "function": sym["function"], "cases": []})
        test["cases"].append({"args": args, "checks": checks, "scale": _rounded(case.scale),
                              "call": ", ".join(f"a{a}" for a in range(len(args)))})
    rtol, atol = tolerances
    return {"tests": list(tests.values()), "samples": CRATE_SAMPLES, "rtol": _literal(rtol),
            "atol": _literal(atol),
            "rtype": "f32" if manifest.get("scalar") == "float" else "f64"}
