"""Emit target WGSL, the batch compute entry points (docs/design.md §7, §10): per batch split
``<k>`` of the library, all in one file ``<prefix>_batch.wgsl``:

* ``<prefix>_<k>_batch_setup`` (one invocation): the setup inputs' fields, consecutive f32 in
  binding 3, through the library's ``<prefix>_<k>_setup`` into the coefficients struct in
  binding 0 (``<prefix>_<k>__coefs``), once;
* ``<prefix>_<k>_batch`` (array of structs): element i's fields at ``i * stride`` of binding
  1, output i's at ``i * width`` of binding 2, ``<prefix>_<k>_apply`` per invocation;
* ``<prefix>_<k>_batch_soa`` (structure of arrays, the ``batch_soa`` form's streams): stream
  j of the element at ``j * n`` of binding 1, stored output q at ``q * n`` of binding 2.

n is the output buffer's length over the floats per output element (``arrayLength``), so no
uniform is needed; one invocation per element, workgroups of :data:`WORKGROUP`.  Every
buffer name has ``__`` after the prefix, which no generated or user name has.
"""

from __future__ import annotations

from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs, loop_row, setup_key

#: the bindings of group 0 (manifest keys -> binding)
BINDINGS = {"coefs_binding": 0, "in_binding": 1, "out_binding": 2, "setup_in_binding": 3}
#: invocations per workgroup of the per-element entry points
WORKGROUP = 64


def wgsl_type(abi: ABI, kind: str) -> str:
    """The WGSL type of a kind: ``f32`` for a scalar, else the library's struct."""
    return "f32" if kind == "scalar" else f"{abi.prefix}_{abi.kind_key[kind]}"


def _value(abi: ABI, inp, reads: list[str]) -> str:
    """An input built from f32 reads, one per field (a scalar: the one read)."""
    if inp.kind == "scalar":
        return reads[0]
    return f"{wgsl_type(abi, inp.kind)}({', '.join(reads)})"


def _stores(k, abi: ABI, slot, blades: list[str]) -> list[str]:
    """Statements writing the result ``r``'s fields ``blades`` to ``slot(q)``."""
    if k.out_kind == "scalar":
        return [f"{slot(0)} = r;"]
    return [f"{slot(q)} = r.{field_name(b)};" for q, b in enumerate(blades)]


def entries(em) -> list[dict]:
    """The template rows of every batch split's entry points."""
    soa = {r["name"]: r for r in em.form_rows.get("soa", [])
           if r["form"] == "batch_soa" and r["split"] is not None}
    return [_entry(bk, em.abi, soa.get(bk.name)) for bk in em.batches]


def _entry(bk, abi: ABI, soa_row: dict | None) -> dict:
    """The rows of one batch split: setup, array-of-structs and structure-of-arrays bodies."""
    prefix, name, k = abi.prefix, bk.name, bk.kernel
    sins, eins = loop_inputs(bk)
    buf = {b: f"{prefix}__{b[:-8]}" for b in BINDINGS}
    col, setup = 0, []
    for i in sins:
        reads = [f"{buf['setup_in_binding']}[{col + j}u]" for j in range(len(i.fields))]
        col += len(i.fields)
        setup.append(f"let {i.name} = {_value(abi, i, reads)};")
    coefs = f"{prefix}_{name}__coefs"
    setup.append(f"{coefs} = {prefix}_{name}_setup({', '.join(i.name for i in sins)});")
    width = len(k.out_fields)
    stride = sum(len(i.fields) for i in eins)
    aos, col = [f"let n = arrayLength(&{buf['out_binding']}) / {width}u;"], 0
    aos.append("if (i >= n) {\n        return;\n    }")
    for i in eins:
        reads = [f"{buf['in_binding']}[i * {stride}u + {col + j}u]"
                 for j in range(len(i.fields))]
        col += len(i.fields)
        aos.append(f"let {i.name} = {_value(abi, i, reads)};")
    call = f"let r = {prefix}_{name}_apply({coefs}, {', '.join(i.name for i in eins)});"
    aos.append(call)
    aos += _stores(k, abi, lambda q: f"{buf['out_binding']}[i * {width}u + {q}u]",
                   [b.name for b in k.out_fields])
    row = loop_row(bk)
    return {"name": name, "doc_lines": row["doc_lines"][1:], "coefs": coefs,
            "coefs_type": f"{prefix}_{setup_key(bk)}",
            "setup_entry": f"{prefix}_{name}_batch_setup", "setup_body": setup, "aos_entry": f"{prefix}_{name}_batch", "aos_body": aos,
            "aos_doc": f"{stride} f32 per element in, {width} out",
            **_soa(bk, abi, soa_row, buf, coefs, call)}


def _soa(bk, abi: ABI, row: dict | None, buf: dict, coefs: str, call: str) -> dict:
    """The structure-of-arrays entry point of the ``batch_soa`` form's row (none without
    one): its streams, the constant outputs left out."""
    if row is None or not row["stored"]:
        return {"soa_entry": None}
    k, (elem,) = bk.kernel, loop_inputs(bk)[1]
    streams = [s.split(".", 1)[1] for s in row["streams"]["inputs"]]
    stored = row["stored"]
    body = [f"let n = arrayLength(&{buf['out_binding']}) / {len(stored)}u;",
            "if (i >= n) {\n        return;\n    }"]
    zero = "0.0"
    reads = [f"{buf['in_binding']}[{streams.index(b)}u * n + i]" if b in streams else zero
             for b in elem.fields]
    body.append(f"let {elem.name} = {_value(abi, elem, reads)};")
    body.append(call)
    body += _stores(k, abi, lambda q: f"{buf['out_binding']}[{q}u * n + i]", stored)
    return {"soa_entry": f"{abi.prefix}_{bk.name}_batch_soa", "soa_body": body,
            "soa_doc": (f"{row['doc']}; streams {', '.join(row['streams']['inputs'])} in, "
                        f"{', '.join(stored)} out"
                        + (f" ({row['constants']} not stored)" if row["constants"] else "")
                        + f"; {row['ops_text']} per element")}


def symbols(bk, abi: ABI, file_names: dict) -> dict:
    """The manifest's WGSL batch symbols: the library and batch files, the entry points, the
    coefficients struct and the bindings of group 0."""
    prefix, name = abi.prefix, bk.name
    return {"file": file_names["wgsl_batch"], "library": file_names["wgsl"],
            "setup_entry": f"{prefix}_{name}_batch_setup", "batch_entry": f"{prefix}_{name}_batch",
            "setup_type": f"{prefix}_{setup_key(bk)}", "group": 0, **BINDINGS,
            "workgroup_size": WORKGROUP,
            "output_type": wgsl_type(abi, kernel_out_key(bk.kernel))}
