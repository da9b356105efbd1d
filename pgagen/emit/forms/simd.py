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

from pgagen.emit.forms.base import Form


class SimdForm(Form):
    """``<k>_simd``, ``<k>_fold_simd`` and ``<k>_batch_simd``."""

    name = "simd"


FORM = SimdForm()
