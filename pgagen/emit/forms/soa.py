"""Emit: the structure-of-arrays forms (docs/design.md §7), language-neutral.

For every sandwich kernel ``V >> X`` (V a normalized versor) and every geometric product of
two versors:

* ``<k>_soa(n, one array per input field, one per output field)``: the kernel on n
  independent elements (motor per point, motor ∘ motor pairs);
* ``<k>_batch_soa(V, n, fields of X, fields of the result)`` for sandwiches: one versor on n
  elements (V by value, so its products are loop-invariant and hoisted out of the loop;
  with a batch split, its setup once and its per-element part per element).

Each loop body calls the library's own kernel on structs assembled from the arrays, so it is
the same verified program.  Arrays exist only for fields the kernel reads (no weight stream
for a unit point) and outputs that are not constant (a unit point's weight 1 is not
stored).  This module says which kernels get the forms and their streams and counts
(:func:`soa_rows`); the targets print them (``print_form("soa")``).  The manifest lists
them under ``"forms"`` (one entry per kernel: the symbols, the streams, the per-element
counts), and ``pgagen verify`` checks them like the kernels.
"""

from __future__ import annotations

from pgagen.emit.forms.base import Form, take_files
from pgagen.emit.manifest import form_entry
from pgagen.frontend.expr import FunctionCall
from pgagen.optimize.cost import format_ops
from pgagen.optimize.ir import Const
from pgagen.optimize.kernel import Kernel

VERSORS = {"motor", "rotor", "translator"}


def form_kind(k: Kernel) -> str | None:
    """"sandwich" for a sandwich V >> X of a normalized versor (both SoA forms: ``<k>_soa``
    and ``<k>_batch_soa``), "product" for a product of two versors (``<k>_soa`` only), None
    for the other kernels."""
    inputs = list(k.ctx.inputs.values())
    if len(inputs) != 2 or not k.out_kind:
        return None
    tree = k.derivation.tree            # the kernel's parse tree (None: a batch part)
    if not isinstance(tree, FunctionCall):
        return None
    a, b = inputs
    if tree.func == "sandwich" and a.kind in VERSORS and "normalized" in a.assumptions:
        return "sandwich"
    if tree.func == "gp" and a.kind in VERSORS and b.kind in VERSORS:
        return "product"
    return None


def streams(k: Kernel) -> tuple[list[tuple[str, str]], list[str], list[str]]:
    """([(input, blade read)], [output blades stored], ['e123 = 1', ...] constants)."""
    ins = [(i.name, b) for i in k.ctx.inputs.values() for b in i.blades]
    outputs = dict(k.program.outputs)
    stored, consts = [], []
    for b in k.out_fields:
        node = outputs.get(b.name)
        if isinstance(node, Const):
            consts.append(f"{b.name} = {node.value}")
        elif node is None:
            consts.append(f"{b.name} = 0")
        else:
            stored.append(b.name)
    return ins, stored, consts


def _row(k: Kernel, batch: bool, split=None) -> dict:
    """The language-neutral row of one form: its kernel, inputs, the input passed by value,
    the stored outputs and constants, the batch split it applies, its per-element counts."""
    inputs = list(k.ctx.inputs.values())
    ins, stored, consts = streams(k)
    by_value = inputs[0].name if batch else None
    ops = split.apply_ops if batch and split is not None else k.ops
    suffix = "batch_soa" if batch else "soa"
    what = (f"{by_value} on n elements" if batch else "n independent elements")
    return {"name": k.spec.name, "form": suffix, "kernel": k, "inputs": inputs,
            "by_value": by_value, "stored": stored, "split": split if batch else None,
            "doc": f"{k.spec.name}_{suffix}: {k.spec.expr} over arrays of fields, {what}",
            "ops_text": format_ops(ops), "ops": ops, "constants": ", ".join(consts),
            "streams": {"inputs": [f"{n}.{b}" for n, b in ins if n != by_value],
                        "by_value": [by_value] if by_value else [],
                        "outputs": stored, "constants": consts}}


def soa_rows(kernels: list[Kernel], batches=()) -> list[dict]:
    """The rows of the kernels' SoA forms; a kernel with a batch split (``batches``) uses its
    setup/apply parts in the batch form."""
    splits = {bk.name: bk for bk in batches if len(bk.element) == 1}
    rows = []
    for k in kernels:
        kind = form_kind(k)
        if kind is None:
            continue
        rows.append(_row(k, False))
        if kind == "sandwich":
            split = splits.get(k.spec.name)
            if split is not None and split.element != [list(k.ctx.inputs)[1]]:
                split = None
            rows.append(_row(k, True, split))
    return rows


class SoaForm(Form):
    """``<k>_soa`` and ``<k>_batch_soa``: one manifest entry per kernel, the symbols of the
    targets with their own file first, then the per-element counts and streams, then the
    symbols appended to the targets' library files."""

    name = "soa"

    def rows(self, em) -> list[dict]:
        """The SoA rows (:func:`soa_rows`)."""
        return soa_rows(em.kernels, em.batches)

    def add(self, em, data: dict, targets: list) -> dict[str, str]:
        """The forms printed by the targets, their entries in the manifest."""
        prints = [(t, t.print_form(self.name, em)) for t in targets]
        prints = [(t, p) for t, p in prints if p is not None]
        own = [p for _, p in prints if p.files]
        rest = [p for _, p in prints if not p.files]
        for r in em.form_rows[self.name]:
            key = (r["name"], r["form"])
            if not any(key in p.symbols for _, p in prints):
                continue                        # only forms some target printed
            entry = form_entry(data, *key)
            for p in own:
                entry.update(p.symbols.get(key, {}))
            entry.update({"per_element_ops": r["ops"], **r["streams"]})
            for p in rest:
                entry.update(p.symbols.get(key, {}))
        return take_files(em, data, prints)


FORM = SoaForm()
