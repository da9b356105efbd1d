"""Emit: ready packages beside a library's sources (spec keys ``packages``, ``version``).

Every package refers to the emitted files in place (nothing is copied), so the library
folder is at once a Rust crate, a CMake project and a Python project:

* ``rust``: ``Cargo.toml`` (the crate's ``lib`` is ``<prefix>.rs``) with two tests:
  ``<prefix>_abi_test.rs`` (the ABI's sizes and offsets, the batch length checks) and
  ``<prefix>_tests.rs`` (every kernel on inputs drawn at generation time against baked
  values, with the verifier's tolerance; :mod:`pgagen.build` draws the cases and completes
  the rendered library with
  :func:`pgagen.emit.targets.rust_package.add_reference_tests` and :func:`exact_cases`).
  ``cargo build --offline`` / ``cargo test --offline`` in the folder.
* ``cmake``: ``CMakeLists.txt`` with an INTERFACE target ``<prefix>::<prefix>`` for the C
  and C++ headers, install rules and an exported ``<prefix>Config.cmake`` (+ version file)
  for ``find_package``.
* ``python``: ``pyproject.toml`` (setuptools) so that ``pip install <folder>`` installs the
  module ``<prefix>``.

The files have plain names (no subfolders) and are listed in the manifest
(``files.packages``), so pgagen owns them like the sources; a ``.gitignore`` beside them
names the build artifacts the package tools leave (:data:`pgagen.emit.writer.ARTIFACTS`),
which never block a rebuild.  Generation is deterministic:
the cases come from a fixed seed, and the baked values do not depend on the machine
(docs/design.md §15): :func:`exact_cases` takes each from the kernel's program in 40-digit
arithmetic (:mod:`pgagen.optimize.exact`), accepted only where the reference evaluator's
value agrees within the verifier's tolerance, rounded to 13 significant digits and written
as 0 below :data:`ZERO` of the case's scale.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pgagen import __version__
from pgagen.emit.targets.registry import TARGETS
from pgagen.emit.writer import GITIGNORE, gitignore_text
from pgagen.emit.targets.rust_package import (CRATE_SAMPLES, CRATE_SEED,  # noqa: F401
                                              add_reference_tests)       # (re-exports)
from pgagen.frontend.spec import PACKAGES as PACKAGE_NAMES
from pgagen.optimize import exact

#: package kind (the spec's names) -> the target that writes it
PACKAGE_TARGETS = {p: t for p in PACKAGE_NAMES for t in TARGETS.values() if t.package == p}
#: package kind -> the language it packages
PACKAGES = {p: t.language for p, t in PACKAGE_TARGETS.items()}
#: a baked value below this fraction of its case's scale is written as 0 (the tolerance is
#: 1e-9 of the scale for double, 2e-4 for float)
ZERO = 1e-12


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
        files[GITIGNORE] = gitignore_text()
        em.file_names["packages"] = sorted(files)
    return files


def exact_cases(kernels, cases: list, tolerances: tuple[float, float],
                scalar: str = "double") -> list:
    """``cases`` (:class:`pgagen.verify.cases.Case`) with every expected value and scale
    computed from the kernel's program in high precision on the case's inputs (rounded to
    float first for a ``float`` library), so that they are the same on every machine.
    One ValueError that names every kernel whose value the reference evaluator disagrees
    with beyond the tolerance (its first such field); a case whose program divides by an
    exact zero is left out."""
    by_name = {k.spec.name: k for k in kernels}
    rtol, atol = tolerances
    single = scalar == "float"
    out, bad = [], {}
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
                bad.setdefault(case.kernel, f"kernel {case.kernel}: the program gives {f} = "
                                            f"{v!r}, the reference evaluator {case.want[f]!r}")
        want = {f: 0.0 if abs(v) < ZERO * scale else v for f, v in want.items()}
        out.append(replace(case, inputs=inputs, want=want, scale=scale))
    if bad:
        raise ValueError("; ".join(bad.values()) if len(bad) == 1 else
                         f"{len(bad)} kernels disagree with the reference evaluator: "
                         + "; ".join(bad.values()))
    return out
