"""Emit: the manifest writer (docs/design.md §7) and KERNELS.md — algebra, kinds, the ABI, and per
kernel its inputs, output, counts (general path and special ``paths``) and symbols.
"""

from __future__ import annotations

from pgagen import __version__
from pgagen.core.kinds import kind_blades, kind_names
from pgagen.core.profiles import to_plane_mask
from pgagen.emit.abi import ABI, field_name
from pgagen.emit.escape import markdown_code, markdown_text
from pgagen.optimize.cost import format_ops
from pgagen.optimize.kernel import Kernel
from pgagen.emit.jacobians import jacobian_entry, jacobian_table


def kernel_table(kernels: list[Kernel], prefix: str, dim: int, batches=()) -> str:
    """Markdown table of the library's kernels with naive and optimized operation counts;
    every inserted string is a code span (:func:`pgagen.emit.escape.markdown_code`)."""
    lines = [f"# {prefix}: kernels of R({dim},0,1) and their operation counts", "",
             "mul/add/neg/div/sqrt and other calls as counted by `pgagen count` "
             "(docs/design.md §6): the general path as executed (each `select` is one comparison "
             "of a branch); special paths are listed below the table. naive = direct "
             "expansion without rewriting or CSE.", "",
             "| kernel | expression | inputs | assumptions | output | naive | optimized |",
             "|---|---|---|---|---|---|---|"]
    special = []
    for k in kernels:
        ins = ", ".join(f"{n}:{kd}" for n, kd in k.spec.inputs)
        ass = ", ".join(f"{n}:{w}" for n, w in k.spec.assumptions)
        name = markdown_code(k.spec.name)
        lines.append(f"| {name} | {markdown_code(k.spec.expr)} | {markdown_code(ins)} | "
                     f"{markdown_code(ass) if ass else '-'} | {k.out_kind or 'custom'} | "
                     f"{format_ops(k.naive_ops)} | {format_ops(k.ops)} |")
        special += [f"| {name} | {markdown_code(p['when'])} | {format_ops(p['ops'])} |"
                    for p in k.program.paths()]
    lines += jacobian_table(kernels)
    if special:
        lines += ["", "Special paths (the branch taken when the comparison holds):", "",
                  "| kernel | when | ops |", "|---|---|---|"] + special
    if batches:
        lines += ["", "Batch forms (setup once per versor, then per element):", "",
                  "| kernel | setup | per element |", "|---|---|---|"]
        for bk in batches:
            lines.append(f"| `{bk.name}_batch` | {format_ops(bk.setup_ops)} | "
                         f"{format_ops(bk.apply_ops)} |")
    return "\n".join(lines) + "\n"


def form_entry(data: dict, name: str, form: str) -> dict:
    """Form ``form`` of kernel ``name`` in the manifest's "forms" entries (entry and form
    created where missing), for the emitters that add forms to it."""
    entries = data.setdefault("forms", [])
    row = next((r for r in entries if r["name"] == name), None)
    if row is None:
        row = {"name": name, "forms": {}}
        entries.append(row)
    return row["forms"].setdefault(form, {})


def form_doc(symbol: str, executes: str) -> dict:
    """A form's comment ``<symbol>: <what it executes>`` and, apart, what it executes (the
    manifest's ``executes``, never parsed back out of the comment)."""
    return {"doc": f"{symbol}: {executes}", "executes": executes}


def forms_table(entries: list[dict]) -> str:
    """The KERNELS.md section of the vectorizing forms (manifest "forms"): per kernel and form
    what one element or call executes."""
    if not entries:
        return ""
    lines = ["", "Vectorizing forms (pgagen's documentation, \"Kernel forms\"): what each "
             "executes", "",
             "| kernel | form | executes |", "|---|---|---|"]
    for e in entries:
        for form, f in e["forms"].items():
            what = (f"{format_ops(f['per_element_ops'])} per element" if "per_element_ops" in f
                    else f.get("executes", ""))
            lines.append(f"| {markdown_code(e['name'])} | {markdown_code(form)} | "
                         f"{markdown_text(what)} |")
    return "\n".join(lines) + "\n"


def abi_entry(abi: ABI, known=()) -> dict:
    """The manifest's description of the ABI (README "One ABI"), with each type's name in
    every ``known`` target (the registered ones, requested or not)."""
    return {"scalar_kind": "scalar is a plain number: C/GLSL scalar type, Rust f32/f64, "
                           "Python float or numpy array",
            "struct_fields": "one field per blade of the kind, in the kind's blade order; "
                             "field 's' is the scalar blade '1'",
            **{t.language: t.abi_note for t in known if t.abi_note},
            "unit_point": "a unit point keeps its weight field: ignored on input, 1 on output",
            "types": {t.key: {"fields": t.fields, "blades": t.blades, "aliases": t.aliases,
                              **{x.language: x.type_name(abi, t.key) for x in known
                                 if x.type_name(abi, t.key) is not None}}
                      for t in abi.types.values()},
            "kind_types": dict(sorted(abi.kind_key.items())),
            "conversions": [f"{abi.prefix}_{a.key}_to_{b.key}" for a, b in abi.conversions()]}


def manifest(kernels, krows, alg, abi: ABI, file_names, targets, batches=(), known=()) -> dict:
    """The manifest (docs/design.md §7): algebra, kinds, ABI, and per kernel its inputs, output,
    counts (general path and special ``paths``) and symbols per language (each of
    ``targets``, :class:`pgagen.emit.targets.base.Target`; ``known``: every registered
    target, for the ABI's type names)."""
    kinds = {k: [b.name for b in kind_blades(alg, k)] for k in kind_names(alg.d)}
    for alias in ("motor", "flector"):
        kinds[alias] = [b.name for b in kind_blades(alg, alias)]
    kinds = dict(sorted(kinds.items()))
    out = {"algebra": {"dim": alg.d, "signature": [alg.d, 0, 1], "profile": alg.profile,
                       "basis": [b.name for b in alg.storage_order],
                       "field_names": [field_name(b.name) for b in alg.storage_order]},
           "generator": f"pgagen {__version__}", "prefix": abi.prefix, "scalar": abi.scalar,
           "files": file_names, "kinds": kinds, "abi": abi_entry(abi, known), "kernels": []}
    if alg.rules.kinds == "points":
        # complement kinds (Lengyel): the verifier's sampler needs the degenerate vector,
        # which blades are ideal (no e(d+1)) and the grade of motor generators
        out["algebra"]["degenerate"] = alg.degenerate
        out["algebra"]["ideal_blades"] = [b.name for b in alg.storage_order
                                          if to_plane_mask(alg, b.mask) & 1]
        out["algebra"]["motor_generator_grade"] = alg.n - 2
    for k, row in zip(kernels, krows):
        inputs = list(k.ctx.inputs.values())
        ass: dict[str, list[str]] = {}
        for n, w in k.spec.assumptions:
            ass.setdefault(n, []).append(w)
        out["kernels"].append({
            "name": k.spec.name, "expr": k.spec.expr,
            "inputs": [{"name": i.name, "kind": i.kind, "blades": i.blades,
                        "fields": i.fields} for i in inputs],
            "output": {"blades": [b.name for b in k.out_blades], "kind": k.out_kind,
                       "fields": [b.name for b in k.out_fields]},
            "assumptions": ass, "ops": k.ops, "paths": k.program.paths(),
            "naive_ops": k.naive_ops, "double_ok": row["double_ok"],
            "symbols": {t.language: t.kernel_symbols(k, row, abi, file_names)
                        for t in targets}, **jacobian_entry(k)})
    if batches:
        out["batch"] = [batch_entry(bk, abi, file_names, targets) for bk in batches]
    return out


def batch_entry(bk, abi: ABI, file_names: dict, targets) -> dict:
    """Manifest entry of a batch kernel: which inputs are per element, the setup struct,
    counts and the symbols (setup, apply and the array loop) per language."""
    return {"name": bk.name, "element_inputs": bk.element, "setup_inputs": bk.setup_inputs,
            "setup_fields": bk.fields, "setup_ops": bk.setup_ops,
            "per_element_ops": bk.apply_ops,
            "symbols": {t.language: t.batch_symbols(bk, abi, file_names) for t in targets}}
