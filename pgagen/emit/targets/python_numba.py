"""Emit target Python's compiled forms (docs/design.md §7, the ``numba`` form): the kernels
that users call on many elements, compiled with numba (``njit``, ``cache=True``) where the
optional ``pgagen[numba]`` extra is installed, appended to ``<prefix>.py``.

For a product of two versors or a sandwich of a normalized versor (the kernels of the
structure-of-arrays forms, :func:`pgagen.emit.forms.soa.form_kind`) whose program is
straight-line arithmetic (no branch, division or call), the module gets, with the ABI of the
kernel (NamedTuples whose fields are 1-D numpy arrays of one length, the result a NamedTuple
of new arrays of their dtype, or ``out``'s filled in place):

- ``<k>_numba(A, B, out=None)``: element i of every input → element i of the result;
- ``<k>_batch_numba(V, X, out=None)`` where the kernel has a batch form: one versor V (fields
  numbers) on the n elements of X.

Each is one compiled loop calling the kernel's own statements (printed by the Python
printer, the result built by its NamedTuple's constructor) per element.  Without numba the
same names run the numpy kernel (the same values, uncompiled).
"""

from __future__ import annotations

from pgagen.emit.abi import ABI, kernel_out_key
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.forms.soa import form_kind
from pgagen.frontend.names import symbol
from pgagen.optimize.kernel import Kernel

#: printed statements that numba's nopython mode (or the elementwise loop) cannot take
_UNCOMPILED = ("_np.", "def ", "if ", "_ieee", "_make(", "_scalar(")


def element_lines(target, k: Kernel, abi: ABI) -> list[str] | None:
    """The kernel's statements on one element, its result by the NamedTuple's constructor;
    None where the kernel is not straight-line arithmetic on struct inputs."""
    inputs = list(k.ctx.inputs.values())
    if form_kind(k) is None or k.out_kind == "scalar" or k.program.divides() or \
            any(i.kind == "scalar" for i in inputs):
        return None
    lines = target.body(k, "double", abi, target.param_names(inputs), checks=False)
    *stmts, ret = lines
    make = f"return _make({abi.python(kernel_out_key(k))}, "
    if not ret.startswith(make) or any(t in ln for ln in stmts for t in _UNCOMPILED):
        return None
    return stmts + [f"return {abi.python(kernel_out_key(k))}({ret[len(make):]}"]


def numba_row(target, k: Kernel, abi: ABI, batched: bool) -> dict | None:
    """The template row of one kernel's compiled forms (None where none applies)."""
    body = element_lines(target, k, abi)
    if body is None:
        return None
    inputs = list(k.ctx.inputs.values())
    out_t = abi.python(kernel_out_key(k))
    out_fields = abi.type_of(kernel_out_key(k)).fields
    name = symbol("python", k.spec.name)

    def element(i, arrays: bool) -> str:
        fields = abi.type_of(i.kind).fields
        if not arrays:
            return i.name
        return f"{abi.python(i.kind)}({', '.join(f'{i.name}.{f}[i]' for f in fields)})"
    last = inputs[-1]
    return {"name": name, "params": ", ".join(i.name for i in inputs), "body": body,
            "out_type": out_t, "stores": [f"out[{j}][i] = r.{f}" for j, f in enumerate(out_fields)],
            "first": f"{inputs[0].name}", "last": last.name,
            "each": ", ".join(element(i, True) for i in inputs),
            "batch": batched and len(inputs) == 2,
            "batch_each": ", ".join(element(i, i is last) for i in inputs)}


def numba_forms(target, em) -> FormPrint | None:
    """The compiled forms of the Python module (text appended to it, manifest symbols)."""
    batched = {bk.name for bk in em.batches}
    rows = [(k, r) for k in em.kernels
            if (r := numba_row(target, k, em.abi, k.spec.name in batched)) is not None]
    if not rows:
        return None
    text = em.env.get_template("python/numba.py.j2").render(forms=[r for _, r in rows])
    symbols = {}
    for k, r in rows:
        what = f"{k.spec.name}'s statements per element in one loop compiled with numba"
        symbols[(k.spec.name, "numba")] = {"python": f"{r['name']}_numba", "executes": what}
        if r["batch"]:
            symbols[(k.spec.name, "batch_numba")] = {"python": f"{r['name']}_batch_numba",
                                                     "executes": what}
    return FormPrint(text=text, symbols=symbols)
