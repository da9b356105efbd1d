"""Emit: the form registry (docs/design.md §7) — :data:`FORMS` maps a kernel form's name to
its :class:`~pgagen.emit.forms.base.Form`, in the order the library adds them (the manifest's
"forms" entries follow it); :func:`register` adds one.
"""

from __future__ import annotations

from pgagen.emit.forms import numba, simd, soa, vec4
from pgagen.emit.forms.base import Form

#: form name -> its form, in emission order
FORMS: dict[str, Form] = {}


def register(form: Form) -> Form:
    """Add ``form`` to the registry under its name (replacing one of that name); returns it."""
    if not form.name:
        raise ValueError("a form needs a name")
    FORMS[form.name] = form
    return form


for _module in (soa, simd, vec4, numba):
    register(_module.FORM)
