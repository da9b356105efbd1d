"""Emit target Python (numpy): its printer (branches as pairs of local functions), how a
kernel returns its NamedTuple with IEEE division, the module ``<prefix>.py`` and its manifest
symbols (docs/design.md §7).
"""

from __future__ import annotations

from pathlib import Path

from pgagen.core.targets import RESERVED, camel, file_name
from pgagen.emit.abi import ABI, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs
from pgagen.emit.targets.base import INDENT, Emission, Printer, Target
from pgagen.frontend.names import symbol
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel


class PythonPrinter(Printer):
    """Python with numpy: a branch is a pair of local functions run by the module's
    ``_branch`` (a plain if/else for scalars; for arrays each function runs on the elements
    its side of the comparison selects)."""

    lang = "python"
    functions = {"sqrt": "_np.sqrt", "sin": "_np.sin", "cos": "_np.cos", "acos": "_np.arccos",
                 "atan2": "_np.arctan2", "atan": "_np.arctan", "abs": "_np.abs"}
    reserved = RESERVED["python"]

    def __init__(self, scalar, *a):
        super().__init__(scalar, *a)
        self._branches = 0

    def let(self, name, value, assign):
        """One assignment (a declaration unless ``assign``)."""
        return f"{name} = {value}"

    def _free(self, stmts: list) -> list[str]:
        """Names a block reads but does not define (inputs by their tuple's name)."""
        defined, free = set(), []
        for st in ir.statements(stmts):
            nodes = [st.expr] if isinstance(st, ir.Let) else [st.cond.lhs, st.cond.rhs]
            for node in nodes:
                for sub in node.walk():
                    if isinstance(sub, (ir.Var, ir.Temp)):
                        name = self.expr(sub).split(".")[0]
                        if name not in defined and name not in free:
                            free.append(name)
            if isinstance(st, ir.Let):
                defined.add(self.target(st.target))
            else:
                defined.update(self.target(t) for t in st.results)
        return free

    def if_statement(self, st):
        """An If as this language's if/else."""
        k = self._branches
        self._branches += 1
        names = [self.target(t) for t in st.results]
        args = sorted(set(self._free(st.then)) | set(self._free(st.other)))
        lines = []
        for side, stmts in (("then", st.then), ("other", st.other)):
            lines.append(f"def _b{k}_{side}({', '.join(args)}):")
            lines += self.block(stmts, set())
            lines.append(f"{INDENT}return {', '.join(names)}{',' if len(names) == 1 else ''}")
        call_args = ", ".join([self.condition(st.cond), f"_b{k}_then", f"_b{k}_other", *args])
        lines.append(f"{', '.join(names)}{',' if len(names) == 1 else ''} = "
                     f"_branch({call_args})")
        return lines



class PythonTarget(Target):
    """Python: functions on NamedTuples of floats or numpy arrays."""

    language = "python"
    printer = PythonPrinter
    package = "python"
    abi_note = "a NamedTuple per type; fields are floats or numpy arrays (broadcast, dtype kept)"

    def type_name(self, abi, key):
        """CamelCase of the key."""
        return camel(key)

    def result(self, k, lines, values, unused, abi, scalar):
        """The result NamedTuple; a kernel that divides runs with numpy's IEEE semantics
        (inf/nan, not ZeroDivisionError) as in C, Rust and GLSL."""
        if k.out_kind == "scalar":
            lines = lines + [f"return _scalar({values[0]})"]
        else:
            lines = lines + [f"return _make({abi.python(kernel_out_key(k))}, "
                             f"{', '.join(values)})"]
        if k.program.divides():
            lines = [f"{n} = _ieee({n})" for n in k.ctx.inputs] + \
                ["with _np.errstate(divide='ignore', invalid='ignore'):"] + \
                ["    " + line for line in lines]
        return lines

    def kernel_row(self, k, abi, scalar, row):
        """The function's name, parameters and body (always in double precision)."""
        inputs = list(k.ctx.inputs.values())
        return {"py_name": symbol("python", k.spec.name),
                "py_params": ", ".join(i.name for i in inputs),
                "py_body": self.body(k, "double", abi, self.param_names(inputs))}

    def loop_row(self, bk, abi):
        """``<k>_batch(<setup inputs>, X, out=None)`` with X's fields numpy arrays; ``out``
        (a NamedTuple of arrays) is filled in place when given."""
        name = bk.kernel.spec.name
        sins, eins = loop_inputs(bk)
        sargs = ", ".join(i.name for i in sins)
        body = [f"r = {name}_apply({name}_setup({sargs}), {', '.join(i.name for i in eins)})",
                "if out is None:", "    return r",
                "for dst, src in zip(out, r):", "    dst[...] = src", "return out"]
        return {"py_name": f"{name}_batch",
                "py_params": ", ".join([i.name for i in sins + eins] + ["out=None"]),
                "py_body": body}

    def render(self, em: Emission) -> None:
        """``<prefix>.py``: types, kernels, batch loops."""
        em.file_names["python"] = file_name("python", em.abi.prefix)
        em.files[em.file_names["python"]] = em.env.get_template("python/module.py.j2").render(
            **em.common, kernels=em.rows + em.loops)

    def package_files(self, em, ctx):
        """``pyproject.toml`` (setuptools) installing the module."""
        return {"pyproject.toml": em.env.get_template("packages/pyproject.toml.j2").render(**ctx)}

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The module, the function, its parameter and result types."""
        return {"module": Path(file_names["python"]).stem, "function": row["py_name"],
                "input_types": [abi.python(i.kind) for i in k.ctx.inputs.values()],
                "output_type": abi.python(kernel_out_key(k))}

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """``<k>_setup``, ``_apply`` and ``_batch``."""
        name = bk.name
        return {"setup": f"{name}_setup", "apply": f"{name}_apply", "batch": f"{name}_batch"}


TARGET = PythonTarget()
