"""Emit: what the manifest and KERNELS.md say of a derivative kernel (docs/jacobians.md,
docs/design.md §7): its form, the input it differentiates by, its rows (F's output
blades) and columns (X's coefficients or δ's bivector blades), and the counts of the
alternatives it is measured against.

A derivative kernel returns one struct: F's coefficients first (``withvalue``), then the
entries ``j<r>_<c>`` row-major, so that its layout is that of a row-major array of
rows × columns scalars after the value.
"""

from __future__ import annotations

from pgagen.emit.escape import markdown_code
from pgagen.optimize.cost import format_ops
from pgagen.optimize.jacobian import derivative_of, is_derivative


def jacobian_entry(k) -> dict:
    """The manifest's ``jacobian`` key of kernel k (empty for other kernels)."""
    if not is_derivative(k):
        return {}
    return {"jacobian": {"form": k.form, "of": derivative_of(k), "wrt": k.wrt,
                         "rows": k.rows, "cols": k.cols, "with_value": k.with_value,
                         "entries": [n for row in k.entry_names() for n in row],
                         "value_ops": k.value_ops, "alternatives": k.alternatives}}


def jacobian_table(kernels: list) -> list[str]:
    """The KERNELS.md section of the derivative kernels (none: no lines)."""
    rows = [k for k in kernels if is_derivative(k)]
    if not rows:
        return []
    lines = ["", "Derivative kernels (pgagen's documentation, \"Derivative kernels\"): rows are "
             "F's output blades, columns the coefficients or tangent bivectors differentiated "
             "by; the result holds F's value first (withvalue), then entry j<r>_<c> row-major. "
             "Counts beside the value kernel's, forward-mode dual numbers' and the chain "
             "rule's through the matrix form.", "",
             "| kernel | rows | columns | value | optimized | dual numbers | chain rule |",
             "|---|---|---|---|---|---|---|"]
    for k in rows:
        chain = k.alternatives.get("chain")
        lines.append(f"| {markdown_code(k.spec.name)} | {', '.join(k.rows)} | {', '.join(k.cols)} | "
                     f"{format_ops(k.value_ops)} | {format_ops(k.ops)} | "
                     f"{format_ops(k.alternatives['dual'])} | "
                     f"{format_ops(chain) if chain else '-'} |")
    return lines
