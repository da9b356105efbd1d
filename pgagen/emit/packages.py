"""Emit: ready packages beside the sources (spec key ``packages`` of ``[library]``).

``rust``: ``Cargo.toml`` (the crate's ``lib`` is the emitted ``<prefix>.rs``) and the test
target ``<prefix>_abi_test.rs`` (the ABI's sizes and offsets, the batch length checks) — ``cargo build
--offline`` / ``cargo test --offline`` in the output folder.  ``cmake``: ``CMakeLists.txt``
with an INTERFACE target ``<prefix>::<prefix>`` for the C and C++ headers (and install rules
with an exported ``<prefix>Config.cmake``).  ``python``: ``pyproject.toml`` so that
``pip install <folder>`` installs the module.  Each refers to the emitted files in place, so
nothing is duplicated.
"""

from __future__ import annotations

from pgagen.frontend.spec import PACKAGES as PACKAGE_NAMES

#: package kind (the spec's names) -> the language it packages
PACKAGES = dict(zip(PACKAGE_NAMES, ("rust", "c", "python")))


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


def package_files(env, common: dict, packages: list[str], file_names: dict, batches: list,
                  version: str) -> dict[str, str]:
    """File name -> text of the requested packages (rendered from templates/packages/)."""
    files: dict[str, str] = {}
    ctx = dict(common, version=version)
    if "rust" in packages:
        files["Cargo.toml"] = env.get_template("packages/Cargo.toml.j2").render(
            **ctx, rust_file=file_names["rust"])
        files[f"{common['prefix']}_abi_test.rs"] = env.get_template(
            "packages/abi.rs.j2").render(**ctx, batches=batches)
    if "cmake" in packages:
        files["CMakeLists.txt"] = env.get_template("packages/CMakeLists.txt.j2").render(
            **ctx, c_header=file_names["c"], cpp_header=file_names["cpp"])
    if "python" in packages:
        files["pyproject.toml"] = env.get_template("packages/pyproject.toml.j2").render(**ctx)
    return files
