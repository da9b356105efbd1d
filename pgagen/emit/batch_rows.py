"""Emit: the batch kernels' template rows — setup/apply as printable kernels, the shared keys
of the array loops (each target prints its own), the compute shader, the package's length
test.

Kept apart from the single-kernel rows of :mod:`pgagen.emit.library`, so that batch entry
points (array-of-structs loops here, structure-of-arrays forms in
:mod:`pgagen.emit.soa_forms`) stay local to these modules.
"""

from __future__ import annotations

from dataclasses import replace

from pgagen.core.algebra import Blade
from pgagen.derive.evaluate import Derivation
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.optimize.cost import ops_text
from pgagen.optimize.kernel import Kernel


def batch_parts(bk) -> tuple[Kernel, Kernel]:
    """The setup and apply functions of a batch kernel, as kernels the templates can print."""
    k = bk.kernel
    sctx = replace(bk.setup_ctx, inputs={n: bk.setup_ctx.inputs[n] for n in bk.setup_inputs})
    fields = [Blade(f, -1 - i, 1) for i, f in enumerate(bk.fields)]
    setup = Kernel(replace(k.spec, name=f"{k.spec.name}_setup",
                           expr=f"setup of {k.spec.expr}"),
                   Derivation(sctx, None, None), bk.setup, fields, setup_key(bk),
                   fields, bk.setup_ops, bk.setup_ops, k.strategy)
    apply = Kernel(replace(k.spec, name=f"{k.spec.name}_apply",
                           expr=f"per-element part of {k.spec.expr}"),
                   Derivation(bk.apply_ctx, None, None), bk.apply, k.out_blades, k.out_kind,
                   k.out_fields, bk.apply_ops, bk.apply_ops, k.strategy)
    return setup, apply


def setup_key(bk) -> str:
    """The type key of a batch kernel's setup struct: '<kernel>_coefs'."""
    return f"{bk.name}_coefs"


def loop_row(bk) -> dict:
    """The shared keys of a batch kernel's array loop (setup once, apply per element), to
    which each target adds its function (:meth:`pgagen.emit.targets.base.Target.loop_row`);
    the arrays are plain arrays of the element / output structs (array of structs)."""
    name = bk.kernel.spec.name
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    return {"doc_lines": [f"{name}_batch: {name} over arrays of "
                          f"{', '.join(i.name for i in eins)}",
                          f"setup once ({ops_text(bk.setup_ops)}), then "
                          f"{ops_text(bk.apply_ops)} per element"],
            "name": f"{name}_batch"}


def loop_inputs(bk) -> tuple[list, list]:
    """(setup inputs, element inputs) of a batch kernel, in order."""
    return ([bk.setup_ctx.inputs[n] for n in bk.setup_inputs],
            [bk.setup_ctx.inputs[n] for n in bk.element])


def compute_shader(bk, abi: ABI, library: str) -> str:
    """A #version 430 compute shader applying a batch kernel to an SSBO of elements.

    Layout: binding 0 holds the elements' struct fields as consecutive floats (element i at
    i * stride), binding 1 receives the outputs the same way; the uniform ``S`` holds the
    setup struct (computed on the host with <k>_setup), ``n`` the element count."""
    k, prefix = bk.kernel, abi.prefix
    eins = [bk.setup_ctx.inputs[n] for n in bk.element]
    lines = ["#version 430", library, "layout(local_size_x = 64) in;",
             "layout(std430, binding = 0) readonly buffer PgaIn { float pga_in[]; };",
             "layout(std430, binding = 1) writeonly buffer PgaOut { float pga_out[]; };",
             f"uniform {prefix}_{setup_key(bk)} S;", "uniform uint n;", "void main()", "{",
             "    uint i = gl_GlobalInvocationID.x;", "    if (i >= n) return;"]
    stride = sum(len(i.fields) for i in eins)
    col = 0
    for i in eins:
        lines.append(f"    {abi.glsl(i.kind, 'float')} {i.name};")
        for f in i.fields:
            lines.append(f"    {i.name}.{field_name(f)} = pga_in[i * {stride}u + {col}u];")
            col += 1
    lines.append(f"    {abi.glsl(kernel_out_key(k), 'float')} r = {prefix}_{bk.name}_apply(S, "
                 f"{', '.join(i.name for i in eins)});")
    width = len(k.out_fields)
    for q, b in enumerate(k.out_fields):
        lines.append(f"    pga_out[i * {width}u + {q}u] = r.{field_name(b.name)};")
    lines.append("}")
    return "\n".join(lines) + "\n"
