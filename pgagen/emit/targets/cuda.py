"""Emit target CUDA (docs/design.md §7, §10): the header ``<prefix>.cuh``.

The C target's kernels, printed by the same printer into the same structs and names
(``templates/c/definitions.h.j2``), made ``__host__ __device__ inline`` through the macro
``<PREFIX>_HD``, so one code runs on the host and in device code; the C++ operators of the
``.hpp`` (``templates/cpp/operators.hpp.j2``) with the same qualifier; and ``__global__``
batch kernels, ``extern "C"`` through ``<PREFIX>_KERNEL``, one thread per element
(``<PREFIX>_FIRST`` and ``<PREFIX>_STRIDE``: a grid-stride loop):

* ``<k>_batch(setup inputs, X[], out[], n)`` over arrays of structs (the batch split:
  ``<k>_setup`` once per thread, ``<k>_apply`` per element), the signature of C's loop;
* ``<k>_soa`` and ``<k>_batch_soa`` (:mod:`pgagen.emit.forms.soa`) over one ``__restrict__``
  array per field, so that thread i reads element i of each array (coalesced loads), the
  signatures of C's ``<prefix>_soa.h``.

Without ``__CUDACC__`` (a host C++ compiler) the qualifiers are empty and a kernel's first
element and stride are 0 and 1, so the kernels are loops over all elements and the header
runs on the CPU as it is: ``pgagen verify`` runs it so (:mod:`pgagen.verify.run_cuda`).
"""

from __future__ import annotations

from pgagen.core.targets import RESERVED, file_name
from pgagen.emit.abi import ABI, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs, setup_key
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.targets.base import Emission
from pgagen.emit.targets.c import CPrinter, CTarget
from pgagen.emit.targets.c_forms import soa_row
from pgagen.emit.targets.operators import operator_rows, unary_rows
from pgagen.optimize.cost import ops_text
from pgagen.optimize.kernel import Kernel

#: CUDA's restrict qualifier (nvcc, NVRTC, g++ and clang++ all have it)
RESTRICT = "__restrict__"


def macros(prefix: str) -> dict[str, str]:
    """The header's macros: the host/device qualifier, the kernel qualifier, a kernel's first
    element and its stride."""
    p = prefix.upper()
    return {"hd": f"{p}_HD", "kernel": f"{p}_KERNEL", "first": f"{p}_FIRST",
            "stride": f"{p}_STRIDE"}


class CudaPrinter(CPrinter):
    """C's printer (CUDA's device functions have C's names: ``sqrtf``, ``fabs``, ...) with
    CUDA's reserved words."""

    lang = "cuda"
    reserved = RESERVED["cuda"]


class CudaTarget(CTarget):
    """CUDA: the C kernels as host/device functions and ``__global__`` batch kernels in one
    header; the C target's rows, types and symbols, its own file."""

    language = "cuda"
    printer = CudaPrinter
    lane_printer = None
    package = None

    def kernel_row(self, k, abi, scalar, row):
        """The C keys (the same text as C's; not printed twice where C is built too)."""
        return {} if "c_body" in row else super().kernel_row(k, abi, scalar, row)

    def loop_row(self, bk, abi):
        """``<k>_batch(<setup inputs>, const <elem> *__restrict__ X, <out> *__restrict__
        out, size_t n)``: the setup once per thread, the per-element part per element."""
        name, prefix = bk.kernel.spec.name, abi.prefix
        sins, eins = loop_inputs(bk)
        m = macros(prefix)
        params = ", ".join([f"const {abi.c(i.kind)} {i.name}" for i in sins]
                           + [f"const {abi.c(i.kind)} *{RESTRICT} {i.name}" for i in eins]
                           + [f"{abi.c(kernel_out_key(bk.kernel))} *{RESTRICT} out",
                              "size_t n"])
        body = [f"const {prefix}_{setup_key(bk)} coefs = {prefix}_{name}_setup("
                f"{', '.join(i.name for i in sins)});",
                f"for (size_t i = {m['first']}; i < n; i += {m['stride']}) {{",
                f"    out[i] = {prefix}_{name}_apply(coefs, "
                f"{', '.join(f'{i.name}[i]' for i in eins)});", "}"]
        doc = [f"{name}_batch: {name} over arrays of {', '.join(i.name for i in eins)}",
               f"setup once per thread ({ops_text(bk.setup_ops)}), then "
               f"{ops_text(bk.apply_ops)} per element"]
        return {"cuda_name": f"{prefix}_{name}_batch", "cuda_params": params, "cuda_body": body,
                "cuda_doc_lines": doc}

    def render(self, em: Emission) -> None:
        """``<prefix>.cuh`` up to its closing ``#endif`` (:meth:`finish`): the definitions,
        the array-of-structs kernels and the C++ operators."""
        prefix, abi = em.abi.prefix, em.abi
        operators = operator_rows(em.kernels, abi)
        versors = {o["a_c"] for o in operators if o["op"] == "()"}
        em.file_names["cuda"] = file_name("cuda", prefix)
        em.files[em.file_names["cuda"]] = em.env.get_template("cuda/header.cuh.j2").render(
            **em.common, **macros(prefix), guard=f"{prefix.upper()}_CUH",
            needs_math=any(r["c_math"] for r in em.rows), kernels=em.rows,
            loops=[r for r in em.loops if "cuda_params" in r], operators=operators,
            header=em.file_names["cuda"],
            callables=[t["c_name"] for t in em.common["types"] if t["c_name"] in versors],
            duals=unary_rows(em.kernels, abi, "hodge"), cpp_header=em.file_names["cuda"])

    def print_soa(self, em: Emission) -> FormPrint | None:
        """The ``__global__`` SoA kernels, appended to the header."""
        abi, prefix = em.abi, em.abi.prefix
        forms = [soa_row(r, prefix, abi.scalar, RESTRICT, abi) for r in em.form_rows["soa"]]
        if not forms:
            return None
        text = em.env.get_template("cuda/soa.cuh.j2").render(
            **dict(em.common, scalar=abi.scalar), **macros(prefix), forms=forms)
        return FormPrint(text=text, symbols={(f["name"], f["form"]): {"cuda": f["c_name"]}
                                             for f in forms})

    def print_simd(self, em: Emission) -> None:
        """None: the C vector-extension forms are the host's (a GPU thread is the lane)."""
        return None

    def finish(self, em: Emission) -> None:
        """The header's closing ``#endif``, after the forms' kernels."""
        if "cuda" in em.file_names:
            em.files[em.file_names["cuda"]] += f"\n#endif /* {em.abi.prefix.upper()}_CUH */\n"

    def package_files(self, em, ctx):
        """None: the header is the package."""
        return {}

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The header, the function, its parameter and result types (C's), the scalar."""
        return {"header": file_names["cuda"], "function": row["c_name"],
                "input_types": [abi.c(i.kind) for i in k.ctx.inputs.values()],
                "output_type": row["c_out"], "scalar": abi.scalar}


TARGET = CudaTarget()
