"""Emit: the vec4-block forms (docs/design.md §7), language-neutral — ``<k>_vec4`` on blocks
of 4 lanes (:func:`pgagen.emit.lanes.layout`) for the kernels that get ``<k>_simd``: the
same bilinear lane programs and linear lane grids, printed by the shading-language targets
(``print_form("vec4")``) with what each executes, counted on the program; ``pgagen verify``
runs every form against the reference (manifest ``"forms"``, one key per library variant).
"""

from __future__ import annotations

from pgagen.emit.forms.base import Form


class Vec4Form(Form):
    """``<k>_vec4`` and the conversions of its kinds to and from blocks."""

    name = "vec4"


FORM = Vec4Form()
