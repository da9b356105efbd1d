"""Emit target C++: the header ``<prefix>.hpp`` over the C header — operators on the C
structs (:mod:`pgagen.emit.targets.operators`), the Hodge duals and the versors' call
operator (docs/design.md §7).
"""

from __future__ import annotations

from pgagen.core.targets import file_name
from pgagen.emit.targets.operators import unary_rows
from pgagen.emit.targets.base import Emission


def render_cpp(em: Emission, operators: list[dict], callables: list[str]) -> None:
    """Add ``<prefix>.hpp`` (file name key ``cpp``) for the C header already in ``em``."""
    prefix = em.abi.prefix
    em.file_names["cpp"] = file_name("cpp", prefix)
    em.files[em.file_names["cpp"]] = em.env.get_template("cpp/header.hpp.j2").render(
        **em.common, guard=f"{prefix.upper()}_HPP", header=em.file_names["c"],
        operators=operators, duals=unary_rows(em.kernels, em.abi, "hodge"),
        callables=callables)
