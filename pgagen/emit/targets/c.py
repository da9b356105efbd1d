"""Emit target C (C99, and the C++ header over it: :mod:`pgagen.emit.targets.cpp`): its
printer, how a kernel returns its struct, the header ``<prefix>.h`` and its manifest symbols
(docs/design.md §7).
"""

from __future__ import annotations

from pgagen.core.targets import RESERVED, file_name
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs, setup_key
from pgagen.emit.checks import TOLERANCE
from pgagen.emit.escape import escape_for
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.targets import c_forms
from pgagen.emit.targets.operators import operator_rows
from pgagen.emit.targets.base import Emission, Printer, Target, bounded, float_literal
from pgagen.emit.targets.cpp import render_cpp
from pgagen.optimize.kernel import Kernel


class CPrinter(Printer):
    """C99 (and the C++ that includes the same header)."""

    lang = "c"
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "atan2", "atan")} | \
        {"abs": "fabs"}
    reserved = RESERVED["c"]

    def __init__(self, scalar, *a):
        super().__init__(scalar, *a)
        self.float_suffix = "f" if scalar == "float" else ""

    def call(self, name, args):
        """A call of a known function (the language's spelling)."""
        fn = super().call(name, args)
        return fn.replace("(", "f(", 1) if self.scalar == "float" else fn

    def let(self, name, value, assign):
        """One assignment (a declaration unless ``assign``)."""
        return f"{name} = {value};" if assign else f"const {self.scalar} {name} = {value};"

    def declare(self, names: list[str]) -> str:
        """Declarations of the If's results before it."""
        return f"{self.scalar} {', '.join(names)};"

    def if_statement(self, st):
        """An If as this language's if/else."""
        names = [self.target(t) for t in st.results]
        res = set(names)
        return ([self.declare(names), f"if ({self.condition(st.cond)}) {{"]
                + self.block(st.then, res) + ["} else {"] + self.block(st.other, res) + ["}"])



def check_context(em: Emission) -> dict:
    """The keys of ``c/checks.h.j2`` (the assumption checks' macros): whether any kernel
    has assumptions, and the default tolerance."""
    return {"checks": any(i.assumptions for k in em.kernels for i in k.ctx.inputs.values()),
            "tolerance": float_literal(TOLERANCE[em.abi.scalar])}


class CTarget(Target):
    """C: ``static inline`` functions on structs in one header."""

    language = "c"
    printer = CPrinter
    lane_printer = c_forms.SimdPrinter
    package = "cmake"

    def type_name(self, abi, key):
        """``<prefix>_<key>``."""
        return f"{abi.prefix}_{key}"

    def result(self, k, lines, values, unused, abi, scalar):
        """Unused inputs cast to void, the result struct filled field by field."""
        lines = [f"(void){n};" for n in unused] + lines
        if k.out_kind == "scalar":
            return lines + [f"return {values[0]};"]
        ctype = abi.c(kernel_out_key(k))
        return lines + [f"{ctype} r;"] + [f"r.{field_name(b.name)} = {v};"
                                          for b, v in zip(k.out_fields, values)] + ["return r;"]

    def assert_lines(self, abi, residuals, message, tolerance):
        """``assert`` behind ``<PREFIX>_CHECK_ASSUMPTIONS`` (off by default), each residual
        within ``<PREFIX>_ASSUMPTION_TOLERANCE`` of its terms."""
        up = abi.prefix.upper()
        cond = bounded(residuals, f"{up}_ASSUMPTION_TOLERANCE", " && ")
        return [f"#ifdef {up}_CHECK_ASSUMPTIONS",
                f'assert({cond} && "{escape_for(message, "c_string")}");', "#endif"]

    def kernel_row(self, k, abi, scalar, row):
        """The C function's type, parameters and body."""
        inputs = list(k.ctx.inputs.values())
        return {"c_out": abi.c(kernel_out_key(k)),
                "c_params": ", ".join(f"{abi.c(i.kind)} {i.name}" for i in inputs) or "void",
                "c_math": bool(row["calls"]),
                "c_body": self.body(k, scalar, abi, self.param_names(inputs))}

    def loop_row(self, bk, abi):
        """``void <prefix>_<k>_batch(<setup inputs>, const <elem> *restrict X, <out>
        *restrict out, size_t n)``."""
        name, prefix = bk.kernel.spec.name, abi.prefix
        sins, eins = loop_inputs(bk)
        sargs = ", ".join(i.name for i in sins)
        restrict = f"{prefix.upper()}_RESTRICT"
        params = ", ".join([f"{abi.c(i.kind)} {i.name}" for i in sins]
                           + [f"const {abi.c(i.kind)} *{restrict} {i.name}" for i in eins]
                           + [f"{abi.c(kernel_out_key(bk.kernel))} *{restrict} out", "size_t n"])
        body = [f"const {prefix}_{setup_key(bk)} coefs = {prefix}_{name}_setup({sargs});",
                "size_t i;", "for (i = 0; i < n; ++i) {",
                f"    out[i] = {prefix}_{name}_apply(coefs, "
                f"{', '.join(f'{i.name}[i]' for i in eins)});", "}"]
        return {"c_name": f"{prefix}_{name}_batch", "c_out": "void", "c_params": params,
                "c_body": body}

    def render(self, em: Emission) -> None:
        """``<prefix>.h`` (the kernels and the batch loops) and ``<prefix>.hpp`` (C++
        operators)."""
        prefix, abi = em.abi.prefix, em.abi
        operators = operator_rows(em.kernels, abi)
        versors = {o["a_c"] for o in operators if o["op"] == "()"}   # C++ v(x) = v >> x
        callables = [t["c_name"] for t in em.common["types"] if t["c_name"] in versors]
        em.file_names["c"] = file_name("c", prefix)
        em.files[em.file_names["c"]] = em.env.get_template("c/header.h.j2").render(
            **em.common, guard=f"{prefix.upper()}_H",
            needs_math=any(r["c_math"] for r in em.rows), needs_size=bool(em.loops),
            **check_context(em),
            kernels=em.rows + em.loops, callables=callables, cpp_header=file_name("cpp", prefix))
        render_cpp(em, operators, callables)

    def print_soa(self, em: Emission) -> FormPrint | None:
        """``<prefix>_soa.h`` (:func:`pgagen.emit.targets.c_forms.print_soa`)."""
        return c_forms.print_soa(em)

    def print_simd(self, em: Emission) -> FormPrint | None:
        """``<prefix>_simd.h`` (:func:`pgagen.emit.targets.c_forms.print_simd`)."""
        return c_forms.print_simd(em)

    def package_files(self, em, ctx):
        """``CMakeLists.txt``: an INTERFACE target of the C and C++ headers."""
        headers = [em.file_names[k] for k in ("c", "cpp") if k in em.file_names]
        return {"CMakeLists.txt": em.env.get_template("packages/CMakeLists.txt.j2").render(
            **ctx, headers=headers)}

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The header, the function, its parameter and result types, the scalar."""
        return {"header": file_names["c"], "function": row["c_name"],
                "input_types": [abi.c(i.kind) for i in k.ctx.inputs.values()],
                "output_type": row["c_out"], "scalar": abi.scalar}

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """``<prefix>_<k>_setup``, ``_apply``, ``_batch`` and the setup struct."""
        prefix, name = abi.prefix, bk.name
        return {"setup": f"{prefix}_{name}_setup", "apply": f"{prefix}_{name}_apply",
                "batch": f"{prefix}_{name}_batch", "setup_type": f"{prefix}_{setup_key(bk)}"}


TARGET = CTarget()
