"""Emit target Python (numpy): its printer (branches as pairs of local functions), how a
kernel returns its NamedTuple with IEEE division, the module ``<prefix>.py``, its manifest
symbols and its structure-of-arrays batch forms, ``A @ X + t`` (docs/design.md §7).
"""

from __future__ import annotations

from pathlib import Path

from pgagen.core import poly as P
from pgagen.core.targets import RESERVED, camel, file_name
from pgagen.emit.abi import ABI, field_name, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs
from pgagen.emit.checks import TOLERANCE
from pgagen.emit.escape import escape_for
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.forms.soa import streams
from pgagen.optimize.cost import format_ops
from pgagen.emit.targets.base import (INDENT, Emission, Printer, Target, bounded,
                                      float_literal)
from pgagen.emit.targets.python_numba import numba_forms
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

    def assert_lines(self, abi, residuals, message, tolerance):
        """Behind the module's ``CHECK_ASSUMPTIONS`` (False by default): AssertionError
        unless every residual is within ``ASSUMPTION_TOLERANCE`` of its terms (for arrays:
        everywhere)."""
        cond = "(" + bounded(residuals, "ASSUMPTION_TOLERANCE", ") & (") + ")"
        return ["if CHECK_ASSUMPTIONS:",
                f'{INDENT}_assumed({cond}, "{escape_for(message, "python_string")}")']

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
            **em.common, kernels=em.rows + em.loops,
            tolerance=float_literal(TOLERANCE["double"]),
            checks=any(i.assumptions for k in em.kernels for i in k.ctx.inputs.values()))

    def print_soa(self, em: Emission) -> FormPrint | None:
        """The structure-of-arrays batch forms (:func:`soa_forms`)."""
        return soa_forms(em)

    def print_numba(self, em: Emission) -> FormPrint | None:
        """The forms compiled with numba (:mod:`pgagen.emit.targets.python_numba`)."""
        return numba_forms(self, em)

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


def _coef(c) -> str:
    return repr(float(c))


def _setup_lines(split) -> tuple[list[str], dict[str, str]]:
    """The setup as plain Python float arithmetic, inlined in the batch form: lines that read
    the versor's fields into locals ``<V>_<field>`` (``float()`` of each, so a numpy scalar
    costs one conversion, not numpy scalar arithmetic) and compute the setup fields, and
    {setup field: expression}.  A setup that divides or branches (inf/nan and masks need
    numpy semantics) calls the module's ``<k>_setup`` instead and converts its fields."""
    prog, ctx = split.setup, split.setup_ctx
    sins = [ctx.inputs[n] for n in split.setup_inputs]
    if prog.divides() or prog.branches():
        call = f"{split.name}_setup({', '.join(i.name for i in sins)})"
        return [f"S = {call}"], {f: f"float(S.{f})" for f in split.fields}
    lines = []
    for inp in sins:
        if inp.kind == "scalar":
            lines.append(f"{inp.name}_ = float({inp.name})")
        else:
            names = [f"{inp.name}_{field_name(b)}" for b in inp.fields]
            lines.append(f"{', '.join(names)} = map(float, {inp.name})")

    def var_ref(i: int) -> str:
        v = prog.ctx.vars[i]
        if v.input is None:
            return f"_d{i}"
        inp = ctx.inputs[v.input]
        return f"{v.input}_" if inp.kind == "scalar" else f"{v.input}_{field_name(v.blade)}"

    body, outs = PythonPrinter("double", var_ref, lambda t: f"_t{t}").program(prog.body)
    return lines + body, {f: outs.get(f, "0.0") for f in split.fields}


def _matmul_ops(rows: int, cols: int, offsets: int) -> dict[str, int]:
    """What the Python form executes per element: the dense rows × cols product (zeros
    included) and one add per nonzero offset row."""
    return {"mul": rows * cols, "add": rows * (cols - 1) + offsets}


def python_form(split) -> dict | None:
    """The Python batch form of a batch split whose per-element part is affine in the one
    element input: ``<k>_batch_soa(V, X, out=None)`` = A @ X + t, A and t from the setup
    (inlined in Python floats); None when the per-element part is not affine.

    The template writes one ``np.matmul(A, X, out=out)`` (A built by one call in X's dtype)
    and adds t row by row, only its nonzero entries, as Python floats (a contiguous
    array-plus-scalar loop per row, cheaper than numpy's broadcast of a (rows, 1) array)."""
    k = split.kernel
    if split.apply_polys is None or len(split.element) != 1:
        return None
    (ename,) = split.element
    ctx = split.apply_ctx
    einp = ctx.inputs[ename]
    cols = {i: einp.blades.index(v.blade) for i, v in enumerate(ctx.vars) if v.input == ename}
    fields = {i: v.blade for i, v in enumerate(ctx.vars) if v.input == "S"}
    _, stored, consts = streams(k)
    A = [[[] for _ in einp.blades] for _ in stored]
    t: list[list[str]] = [[] for _ in stored]
    used: set[str] = set()                      # the setup fields A and t read
    for j, b in enumerate(stored):
        for m, c in split.apply_polys.get(b, {}).items():
            ex = P.monomial_exponents(m)
            es = [i for i in ex if i in cols]
            fs = [i for i in ex if i in fields]
            if len(es) > 1 or len(fs) > 1 or any(e != 1 for e in ex.values()):
                return None
            term = f"S_{fields[fs[0]]}" if fs else ""
            used.update(fields[i] for i in fs)
            if c != 1 or not term:
                term = f"{_coef(c)} * {term}" if term else _coef(c)
            (A[j][cols[es[0]]] if es else t[j]).append(term)
    join = (lambda ts: " + ".join(ts) if ts else "0.0")
    lines, souts = _setup_lines(split)
    lines += [f"S_{f} = {souts[f]}" for f in split.fields if f in used]
    sinputs = split.setup_inputs
    return {"name": f"{k.spec.name}_batch_soa", "params": ", ".join(sinputs + [ename]),
            "doc": f"{k.spec.name}_batch_soa: {k.spec.expr} for one "
                   f"{', '.join(sinputs)} on the n elements of {ename} (fields as rows)",
            "x": ename, "nin": len(einp.blades), "in_fields": ", ".join(einp.blades),
            "nout": len(stored), "out_fields": ", ".join(stored),
            "constants": ", ".join(consts), "apply_ops": format_ops(split.apply_ops),
            "ops_text": format_ops(_matmul_ops(len(stored), len(einp.blades),
                                               sum(1 for e in t if e))),
            "setup_ops": format_ops(split.setup_ops), "versors": ", ".join(sinputs),
            "setup_lines": lines, "A": [join(e) for row in A for e in row],
            "t_all": [join(e) for e in t], "t": [j for j, e in enumerate(t) if e],
            "affine": f"{k.spec.name}_affine", "expr": k.spec.expr, "v": sinputs[0],
            "params_v": ", ".join(sinputs)}


def soa_forms(em) -> FormPrint | None:
    """The Python batch forms (appended to the module); the symbol of each that is a
    kernel's ``batch_soa`` form (:mod:`pgagen.emit.forms.soa`)."""
    batch = {r["name"] for r in em.form_rows["soa"] if r["form"] == "batch_soa"}
    forms = [f for bk in em.batches if (f := python_form(bk)) is not None]
    if not forms:
        return None
    return FormPrint(text=em.env.get_template("python/batch_soa.py.j2").render(forms=forms),
                     symbols={(bk.name, "batch_soa"): {"python": f"{bk.name}_batch_soa"}
                              for bk in em.batches
                              if bk.name in batch and python_form(bk) is not None})


TARGET = PythonTarget()
