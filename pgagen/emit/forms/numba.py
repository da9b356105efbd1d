"""Emit: the compiled Python forms (docs/design.md §7), language-neutral — ``<k>_numba`` and
``<k>_batch_numba``: the kernel's own statements in one loop over arrays, compiled with
numba where it is installed.  Which kernels get them and how: Python's print
(:mod:`pgagen.emit.targets.python_numba`)."""

from __future__ import annotations

from pgagen.emit.forms.base import Form


class NumbaForm(Form):
    """``<k>_numba`` and ``<k>_batch_numba``."""

    name = "numba"


FORM = NumbaForm()
