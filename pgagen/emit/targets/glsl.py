"""Emit target GLSL (4.30, and its variants: double precision, ES 3.10): its printer, how a
kernel returns its struct, the three libraries with their vec4 forms
(:mod:`pgagen.emit.glsl_vec4`), the batch compute shaders and the manifest symbols
(docs/design.md §7).
"""

from __future__ import annotations

from pgagen.core.targets import RESERVED, file_name
from pgagen.emit import glsl_vec4
from pgagen.emit.abi import ABI, kernel_out_key
from pgagen.emit.batch_rows import compute_shader
from pgagen.emit.targets.base import Emission, Printer, Target
from pgagen.emit.targets.c import CPrinter
from pgagen.optimize.kernel import Kernel

#: the variants' #version lines
VERSION, VERSION_ES = "#version 430", "#version 310 es"


class GLSLPrinter(CPrinter):
    """GLSL 4.30 and ES 3.10 (locals are not const: GLSL const needs constant values)."""

    lang = "glsl"
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "abs")} | {"atan2": "atan",
                                                                         "atan": "atan"}
    reserved = RESERVED["glsl"]

    def __init__(self, scalar, *a):
        Printer.__init__(self, scalar, *a)
        self.float_suffix = "lf" if scalar == "double" else ""

    def call(self, name, args):
        """A call of a known function (the language's spelling)."""
        if name == "acos":
            # GLSL leaves acos's precision open and Mesa approximates it to ~1e-4 rad; the
            # two-argument atan is accurate: acos x = atan(sqrt((1 - x)(1 + x)), x)
            x, one = f"({args[0]})", self.literal(1)
            return f"atan(sqrt(({one} - {x}) * ({one} + {x})), {x})"
        return Printer.call(self, name, args)

    def let(self, name, value, assign):
        """One assignment (a declaration unless ``assign``)."""
        return f"{name} = {value};" if assign else f"{self.scalar} {name} = {value};"

    def declare(self, names):
        """Declarations of the If's results before it."""
        return " ".join(f"{self.scalar} {n};" for n in names)



class GlslTarget(Target):
    """GLSL: one library per variant (float; double where every call has a double
    overload; ES 3.10), the batch loops as compute shaders."""

    language = "glsl"
    printer = GLSLPrinter

    def type_name(self, abi, key):
        """``<prefix>_<key>`` (the C names)."""
        return f"{abi.prefix}_{key}"

    def result(self, k, lines, values, unused, abi, scalar):
        """The result struct built by its constructor."""
        if k.out_kind == "scalar":
            return lines + [f"return {values[0]};"]
        return lines + [f"return {abi.glsl(kernel_out_key(k), scalar)}({', '.join(values)});"]

    def kernel_row(self, k, abi, scalar, row):
        """The functions of the float and the double library (GLSL's own scalar types)."""
        inputs = list(k.ctx.inputs.values())
        out, same = kernel_out_key(k), self.param_names(inputs)
        acos = ["GLSL: acos x is computed as atan(sqrt((1 - x) * (1 + x)), x), i.e. 1 mul, 2 "
                "add, 1 sqrt and 1 atan in place of each acos counted above"]
        return {"glsl_out": abi.glsl(out, "float"), "glsl_double_out": abi.glsl(out, "double"),
                "glsl_params": ", ".join(f"{abi.glsl(i.kind, 'float')} {i.name}"
                                         for i in inputs),
                "glsl_double_params": ", ".join(f"{abi.glsl(i.kind, 'double')} {i.name}"
                                                for i in inputs),
                "glsl": True,
                "glsl_doc_lines": row["doc_lines"] + (acos if "acos" in row["calls"] else []),
                "glsl_body": self.body(k, "float", abi, same),
                "glsl_double_body": self.body(k, "double", abi, same)}

    def render(self, em: Emission) -> None:
        """The GLSL libraries (float, double, ES 3.10) with their vec4 forms, the batch
        compute shaders; the vec4 manifest entries go to ``em.vec4``."""
        prefix, abi, krows = em.abi.prefix, em.abi, em.rows
        vec4, convs, em.vec4 = glsl_vec4.vec4_forms(
            em.kernels, em.batches, abi, {r["name"] for r in krows if r["double_ok"]})
        tpl = em.env.get_template("glsl/lib.glsl.j2")
        em.file_names["glsl"] = file_name("glsl", prefix)
        em.files[em.file_names["glsl"]] = tpl.render(
            **em.common, glsl_scalar="float", es=False, target=VERSION, kernels=krows,
            vec4=vec4["float"], vec4_types=convs["float"])
        drows = [dict(r, glsl_body=r["glsl_double_body"], glsl_out=r["glsl_double_out"],
                      glsl_params=r["glsl_double_params"]) for r in krows if r["double_ok"]]
        em.file_names["glsl_double"] = file_name("glsl_double", prefix) if drows else None
        if drows:
            em.files[em.file_names["glsl_double"]] = tpl.render(
                **em.common, glsl_scalar="double", es=False, target=VERSION, kernels=drows,
                vec4=vec4["double"], vec4_types=convs["double"])
        em.file_names["glsl_es"] = file_name("glsl_es", prefix)
        em.files[em.file_names["glsl_es"]] = tpl.render(
            **em.common, glsl_scalar="float", es=True, target=VERSION_ES, kernels=krows,
            vec4=vec4["float"], vec4_types=convs["float"])
        for bk in em.batches:
            comp = f"{prefix}_{bk.name}_batch.comp"
            em.files[comp] = compute_shader(bk, abi, em.files[em.file_names["glsl"]])
            em.file_names.setdefault("glsl_batch", {})[bk.name] = comp

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The float library and function (the double and ES libraries beside it)."""
        return {"file": file_names["glsl"], "function": row["c_name"],
                "input_types": [abi.glsl(i.kind, "float") for i in k.ctx.inputs.values()],
                "output_type": abi.glsl(kernel_out_key(k), "float"),
                "file_double": file_names["glsl_double"] if row["double_ok"] else None,
                "file_es": file_names["glsl_es"]}

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """The compute shader and its interface (uniforms, buffer bindings)."""
        return {"file": file_names["glsl_batch"][bk.name], "setup_uniform": "S",
                "count_uniform": "n", "in_binding": 0, "out_binding": 1}


TARGET = GlslTarget()
