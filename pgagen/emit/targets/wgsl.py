"""Emit target WGSL (the WebGPU Shading Language, f32): its printer, how a kernel returns its
struct, the library ``<prefix>.wgsl`` (structs and functions with the C and GLSL names:
WGSL has no overloading), the batch compute entry points ``<prefix>_batch.wgsl`` and the
manifest symbols (docs/design.md §7, §10).

Both files are modules the user concatenates with a shader of their own: the library has no
entry point and no binding; the batch file, which needs the library before it, declares its
storage buffers in ``@group(0)`` and per batch split three entry points
(:mod:`pgagen.emit.targets.wgsl_batch`).
"""

from __future__ import annotations

from pgagen.core.targets import RESERVED, file_name
from pgagen.emit.abi import ABI, kernel_out_key
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.targets import glsl_forms, wgsl_batch
from pgagen.emit.targets.wgsl_batch import wgsl_type
from pgagen.emit.targets.base import Emission, Printer, Target
from pgagen.optimize.kernel import Kernel

#: what the comment of a kernel that calls acos adds (the call's WGSL spelling)
ACOS_NOTE = ("WGSL: acos x is computed as atan2(sqrt((1 - x) * (1 + x)), x), i.e. 1 mul, 2 "
             "add, 1 sqrt and 1 atan2 in place of each acos counted above")


class WgslPrinter(Printer):
    """WGSL: ``let`` bindings, ``var`` for the results of an If, f32 only."""

    lang = "wgsl"
    functions = {n: n for n in ("sqrt", "sin", "cos", "abs", "atan2", "atan")}
    reserved = RESERVED["wgsl"]

    def __init__(self, scalar, *a):
        super().__init__("f32", *a)

    def call(self, name, args):
        """A call of a known function; acos through atan2: Vulkan leaves acos's precision
        open (Mesa's is ~1e-4 rad), atan2 is accurate: acos x = atan2(sqrt((1 - x)(1 + x)), x)."""
        if name == "acos":
            x, one = f"({args[0]})", self.literal(1)
            return f"atan2(sqrt(({one} - {x}) * ({one} + {x})), {x})"
        return super().call(name, args)

    def let(self, name, value, assign):
        """One binding (an assignment of a declared ``var`` where ``assign``)."""
        return f"{name} = {value};" if assign else f"let {name} = {value};"

    def if_statement(self, st):
        """An If as ``var`` declarations of its results and an if/else."""
        names = [self.target(t) for t in st.results]
        res = set(names)
        return ([" ".join(f"var {n}: f32;" for n in names),
                 f"if ({self.condition(st.cond)}) {{"] + self.block(st.then, res)
                + ["} else {"] + self.block(st.other, res) + ["}"])


class WgslVec4Printer(glsl_forms.Vec4Printer):
    """The GLSL vec4 forms' lane programs in WGSL: ``vec4f`` blocks, ``mat2x4f`` pairs (columns
    = blocks), ``let`` locals, ``name: type`` parameters; f32 only."""

    def __init__(self, prefix: str, scalar: str):
        super().__init__(prefix, "float")
        self.vt, self.mt = "vec4f", "mat2x4f"

    @staticmethod
    def declare(type_: str, name: str, value: str) -> str:
        """``let name = value;``."""
        return f"let {name} = {value};"

    @staticmethod
    def param(type_: str, name: str) -> str:
        """``name: type``."""
        return f"{name}: {type_}"


class WgslTarget(Target):
    """WGSL: one f32 library of structs and functions, the batch entry points beside it."""

    language = "wgsl"
    printer = WgslPrinter
    lane_printer = WgslVec4Printer
    abi_note = "f32 fields (WGSL has no f64); a scalar is a plain f32"

    def type_name(self, abi, key):
        """``<prefix>_<key>`` (the C and GLSL names)."""
        return f"{abi.prefix}_{key}"

    def result(self, k, lines, values, unused, abi, scalar):
        """The result struct built by its constructor."""
        if k.out_kind == "scalar":
            return lines + [f"return {values[0]};"]
        return lines + [f"return {wgsl_type(abi, kernel_out_key(k))}({', '.join(values)});"]

    def kernel_row(self, k, abi, scalar, row):
        """The function's result type, parameters (``name: type``) and body."""
        inputs = list(k.ctx.inputs.values())
        return {"wgsl_out": wgsl_type(abi, kernel_out_key(k)),
                "wgsl_params": ", ".join(f"{i.name}: {wgsl_type(abi, i.kind)}"
                                         for i in inputs),
                "wgsl_doc_lines": row["doc_lines"] + ([ACOS_NOTE] if "acos" in row["calls"]
                                                      else []),
                "wgsl_body": self.body(k, "float", abi, self.param_names(inputs))}

    def render(self, em: Emission) -> None:
        """``<prefix>.wgsl`` (with the vec4 forms of GLSL's, in WGSL) and, where the library has
        batch splits, ``<prefix>_batch.wgsl``."""
        prefix = em.abi.prefix
        vec4, convs, em.printed["wgsl_vec4"] = glsl_forms.vec4_forms(
            em.kernels, em.batches, em.abi, set(), em.form_rows["simd"], WgslVec4Printer)
        em.file_names["wgsl"] = file_name("wgsl", prefix)
        em.files[em.file_names["wgsl"]] = em.env.get_template("wgsl/lib.wgsl.j2").render(
            **em.common, kernels=em.rows, vec4=vec4["float"], vec4_types=convs["float"])
        em.file_names["wgsl_batch"] = None
        if em.batches:
            em.printed["wgsl_batch"] = wgsl_batch.entries(em)
            em.file_names["wgsl_batch"] = file_name("wgsl_batch", prefix)
            em.files[em.file_names["wgsl_batch"]] = em.env.get_template(
                "wgsl/batch.wgsl.j2").render(**em.common, library=em.file_names["wgsl"],
                                             bindings=wgsl_batch.BINDINGS,
                                             workgroup=wgsl_batch.WORKGROUP,
                                             batches=em.printed["wgsl_batch"])

    def print_soa(self, em: Emission) -> FormPrint | None:
        """The ``<k>_batch_soa`` entry points (printed into the batch file by :meth:`render`)."""
        rows = em.printed.get("wgsl_batch") or []
        return FormPrint(symbols={(r["name"], "batch_soa"): {"wgsl": r["soa_entry"]}
                                  for r in rows if r["soa_entry"]})

    def print_vec4(self, em: Emission) -> FormPrint | None:
        """The manifest keys of the vec4 forms (printed into the library by :meth:`render`):
        the function, the conversions; or ``offered: false`` and why."""
        return FormPrint(symbols={
            (e["name"], "vec4"): {"offered": False, "executes": e["not_offered"]}
            if "not_offered" in e else
            {"wgsl": e["function"], "to_vec4": e["to_vec4"], "from_vec4": e["from_vec4"],
             "executes": e["executes"]}
            for e in em.printed.get("wgsl_vec4", [])})

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The library and function, its parameter and result types."""
        return {"file": file_names["wgsl"], "function": row["c_name"],
                "input_types": [wgsl_type(abi, i.kind) for i in k.ctx.inputs.values()],
                "output_type": wgsl_type(abi, kernel_out_key(k))}

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """The batch file, its entry points and bindings (:func:`wgsl_batch.symbols`)."""
        return wgsl_batch.symbols(bk, abi, file_names)


TARGET = WgslTarget()
