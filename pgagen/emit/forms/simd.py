"""Emit: the explicit-SIMD forms (docs/design.md §7), language-neutral — ``<k>_simd`` (the
kernel's signature on vector lanes), ``<k>_fold_simd`` (the chain m = m b[i] in vector
registers) and ``<k>_batch_simd`` (two elements per 8-lane vector).

Which kernels get them and their lane programs: a product of two versors or a sandwich
without a batch split the bilinear lane program of :mod:`pgagen.emit.lanes`, a sandwich
with a batch split the linear lane grid of :mod:`pgagen.emit.forms.linear`.  The targets
print them (``print_form("simd")``: C vector extensions, Rust fixed-width lane loops), each
with what its form executes, counted on the program; ``pgagen verify`` checks every form
against the reference like the scalar kernel (manifest ``"forms"``).
"""

from __future__ import annotations

from pgagen.emit import lanes as L
from pgagen.emit.forms.base import Form


def lane_programs(kernels) -> dict[str, tuple[str, L.LaneProgram]]:
    """Kernel name -> (its lane kind, its bilinear lane program) for the kernels that have
    one (:func:`pgagen.emit.lanes.lane_kind`), built once for every target."""
    out = {}
    for k in kernels:
        kind = L.lane_kind(k)
        prog = L.product_program(k, kind) if kind is not None else None
        if prog is not None:
            out[k.spec.name] = (kind, prog)
    return out


class SimdForm(Form):
    """``<k>_simd``, ``<k>_fold_simd`` and ``<k>_batch_simd``; its rows are the bilinear
    lane programs (the vec4 form prints the same ones)."""

    name = "simd"

    def rows(self, em) -> dict:
        """Kernel name -> (lane kind, lane program) (:func:`lane_programs`)."""
        return lane_programs(em.kernels)


FORM = SimdForm()
