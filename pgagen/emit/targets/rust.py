"""Emit target Rust: its printer (fused multiply-add chains, float methods), how a kernel
returns its struct, the file ``<prefix>.rs`` (kernels, operators, methods) laid out by
rustfmt, its manifest symbols, and its kernel forms appended to the file: the
structure-of-arrays functions (rows of :mod:`pgagen.emit.forms.soa`) and the linear SIMD
form (the lane grid of :mod:`pgagen.emit.forms.linear`) (docs/design.md §7).
"""

from __future__ import annotations

import math

from pgagen.core.targets import RESERVED, camel, file_name
from pgagen.emit import lanes as L
from pgagen.emit.abi import ABI, ParamNames, field_name, kernel_out_key
from pgagen.emit.batch_rows import loop_inputs, setup_key
from pgagen.emit.forms.base import FormPrint
from pgagen.emit.forms.linear import grid, setup_field
from pgagen.emit.manifest import form_doc
from pgagen.emit.targets import rust_format
from pgagen.emit.targets.operators import method_rows, operator_rows, unary_rows
from pgagen.emit.targets.base import (ATOM, INDENT, SUM, UNARY, Emission, Printer, Target,
                                      float_literal)
from pgagen.frontend.names import symbol
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel


class RustPrinter(Printer):
    """Rust: float methods, if-expressions that yield the branch results."""

    lang = "rust"
    neg_paren_always = True   # -x.sqrt() would parse as -(x.sqrt()) anyway; keep explicit
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "atan2", "atan", "abs")}
    reserved = RESERVED["rust"]

    #: core::f64::consts (clippy's approx_constant denies their literals)
    CONSTS = {"PI": math.pi, "TAU": math.tau, "E": math.e, "FRAC_PI_2": math.pi / 2,
              "FRAC_PI_3": math.pi / 3, "FRAC_PI_4": math.pi / 4, "FRAC_PI_6": math.pi / 6,
              "FRAC_PI_8": math.pi / 8, "FRAC_1_PI": 1 / math.pi, "FRAC_2_PI": 2 / math.pi,
              "FRAC_2_SQRT_PI": 2 / math.sqrt(math.pi), "SQRT_2": math.sqrt(2),
              "FRAC_1_SQRT_2": 1 / math.sqrt(2), "LN_2": math.log(2), "LN_10": math.log(10),
              "LOG2_E": math.log2(math.e), "LOG10_E": math.log10(math.e),
              "LOG2_10": math.log2(10), "LOG10_2": math.log10(2)}

    def literal(self, q):
        """A float literal of this language for the rational q."""
        ty = "f32" if self.scalar == "float" else "f64"
        for name, value in self.CONSTS.items():
            if float(q) == value:
                return f"core::{ty}::consts::{name}"
        return float_literal(q) + "_" + ty

    #: the generated file's helpers: a * b + c and c - a * b, one fused multiply-add where
    #: the target has FMA (rustc never contracts a * b + c itself), the plain expression
    #: elsewhere (templates/rust/fma.rs.j2); each counts 1 mul + 1 add either way
    FMA, FNMA = "_fma", "_fnma"
    #: terms per multiply-add chain: a longer sum is split into chains of about this many
    #: terms, added pairwise at the end.  One chain is the fewest instructions (best in
    #: loops over independent elements), but its fused steps wait on each other (a
    #: dependent m = m · a[i] pays them all); 4 keeps motor ∘ motor's 8-term sums at two
    #: chains (mul + 3 fma + add deep, 9 instructions); 2 was faster only on that chain
    CHAIN = 4

    def __init__(self, scalar, *a, fuse: bool = True):
        super().__init__(scalar, *a)
        self.fuse = fuse
        #: the helpers the printed code calls (the file defines only those)
        self.helpers: set[str] = set()

    def visit_Sum(self, node):
        """A sum with products as chains of fused multiply-adds (:meth:`_fused`); the same
        operations as the plain sum: each fused product is its mul and its add, the chains'
        sums the remaining adds, and a negated first term the one neg."""
        terms = list(node.terms)
        if not self.fuse or not any(_is_product(t) for _, t in terms) or len(terms) < 2:
            return Printer.visit_Sum(self, node)
        if terms[0][0] < 0:                     # -(t0 - t1 ...): the source's one neg
            text, prec = self._fused([(-s, t) for s, t in terms])
            return (f"-{text}" if prec == ATOM else f"-({text})"), UNARY
        return self._fused(terms)

    def _fused(self, terms: list) -> tuple[str, int]:
        """terms (the first positive) as chains: every non-product term seeds a chain, at
        least ceil(n / CHAIN) chains, the products fused onto the shortest chain in order (an
        empty chain takes its first product as its seed; the first term seeds one when no
        other seed is positive), the chains summed pairwise."""
        others = [(s, t) for s, t in terms if not _is_product(t)]
        products = [(s, t) for s, t in terms if _is_product(t)]
        count = max(1, len(others), -(-len(terms) // self.CHAIN))
        if count == len(others) and all(s < 0 for s, _ in others):
            count += 1                          # the first term (a product) seeds one
        chains: list[list] = [[o] for o in others] + [[] for _ in range(count - len(others))]
        for p in products:
            min(chains, key=len).append(p)
        sign, text, prec = self._pairwise([self._chain(c) for c in chains if c])
        assert sign > 0, "a chain with a positive seed"
        return text, prec

    def _chain(self, chain: list) -> tuple[int, str, int]:
        """(sign, text, precedence) of seed ± products: sign * text is the chain's value."""
        (sign, seed), rest = chain[0], chain[1:]
        if not rest:
            text, prec = self.visit(seed)
            return sign, text, prec
        acc = self.expr(seed)
        for s, t in rest:
            helper = self.FMA if s == sign else self.FNMA
            self.helpers.add(helper)
            a, b = (self.literal(t.q), self.expr(t.a)) if isinstance(t, ir.Scale) else \
                (self.expr(t.a), self.expr(t.b))
            acc = f"{helper}({a}, {b}, {acc})"
        return sign, acc, ATOM

    def _pairwise(self, values: list) -> tuple[int, str, int]:
        """The signed values summed as a balanced tree (the result's sign is + when any
        value's is)."""
        if len(values) == 1:
            return values[0]
        half = len(values) // 2
        (s1, t1, p1), (s2, t2, p2) = self._pairwise(values[:half]), self._pairwise(values[half:])
        if s1 < 0 < s2:
            (s1, t1, p1), (s2, t2, p2) = (s2, t2, p2), (s1, t1, p1)
        right = f"({t2})" if p2 <= SUM else t2
        return s1, f"{t1} {'+' if s1 == s2 else '-'} {right}", SUM

    def visit_Call(self, node):
        """Float methods: the receiver in parentheses only when it is not an atom."""
        Printer.call(self, node.name, [])           # known-function check
        recv = self._wrap(node.args[0], ATOM)
        rest = ", ".join(self.expr(a) for a in node.args[1:])
        return f"{recv}.{self.functions[node.name]}({rest})", ATOM

    def let(self, name, value, assign):
        """One assignment (a declaration unless ``assign``)."""
        return f"let {name} = {value};"

    def if_statement(self, st):
        """An If as this language's if/else."""
        names = [self.target(t) for t in st.results]
        pattern = names[0] if len(names) == 1 else f"({', '.join(names)})"
        lines = [f"let {pattern} = if {self.condition(st.cond)} {{"]
        lines += self._branch(st.then, st.results)
        lines.append("} else {")
        lines += self._branch(st.other, st.results)
        lines.append("};")
        return lines

    def _branch(self, stmts, results) -> list[str]:
        """A branch block whose value is its results (the last let inlined when it is the
        only result, as clippy's let_and_return asks)."""
        stmts = list(stmts)
        if len(results) == 1 and stmts and isinstance(stmts[-1], ir.Let) \
                and stmts[-1].target == results[0]:
            tail = self.expr(stmts.pop().expr)
        else:
            names = [self.target(t) for t in results]
            tail = names[0] if len(names) == 1 else f"({', '.join(names)})"
        return self.block(stmts, set()) + [INDENT + tail]


def _is_product(node: ir.Node) -> bool:
    """A product a * b or q * a: one fused multiply-add with an addend."""
    return isinstance(node, (ir.Mul, ir.Scale))



class RustLanePrinter(L.LanePrinter):
    """Rust text of the linear form's lane program: an element field times a column lane
    added to the running lane, one fused multiply-add (:attr:`RustPrinter.FMA`, the file's
    helper) where ``fuse``."""

    def __init__(self, fuse: bool = True):
        self.fuse = fuse
        #: the helpers the printed code calls (the file defines only those)
        self.helpers: set[str] = set()

    def visit_Field(self, x: L.Field) -> str:
        """One field of the element input (``var``: its parameter name)."""
        return f"{x.var}.{field_name(x.blade)}"

    def visit_Add(self, x: L.Add) -> str:
        """l + a * b as ``_fma(a, b, l)`` where fused, else l + a * b."""
        if not self.fuse or not isinstance(x.r, L.LaneMul):
            return super().visit_Add(x)
        self.helpers.add(RustPrinter.FMA)
        return f"{RustPrinter.FMA}({self.expr(x.r.a)}, {self.expr(x.r.b)}, {self.expr(x.l)})"


def linear_step(param: str, blade: str) -> L.Add:
    """One lane step of the Rust linear form: ``*r + x * k``, x the element field ``blade``
    of the parameter ``param``, k the column's lane, r the running lane."""
    return L.Add("*r", L.LaneMul(L.Field(param, blade, 0, 0, 1), "k"))


class RustTarget(Target):
    """Rust: ``pub fn`` on ``Copy`` structs, ``no_std`` unless a kernel calls a float
    method."""

    language = "rust"
    printer = RustPrinter
    lane_printer = RustLanePrinter
    package = "rust"

    def type_name(self, abi, key):
        """CamelCase of the key."""
        return camel(key)

    def param_names(self, inputs: list) -> ParamNames:
        """snake_case parameters (:meth:`pgagen.emit.abi.ParamNames.rust`)."""
        return ParamNames.rust(inputs)

    def result(self, k, lines, values, unused, abi, scalar):
        """Unused inputs bound to ``_``, the result struct as the tail expression."""
        lines = [f"let _ = {n};" for n in unused] + lines
        if k.out_kind == "scalar":
            return lines + [values[0]]
        fields = ", ".join(f if v == f else f"{f}: {v}"
                           for f, v in ((field_name(b.name), v)
                                        for b, v in zip(k.out_fields, values)))
        return lines + [f"{abi.rust(kernel_out_key(k))} {{ {fields} }}"]

    def kernel_row(self, k, abi, scalar, row):
        """The function's name, type, parameters, body and the helpers it calls."""
        inputs = list(k.ctx.inputs.values())
        names, helpers = self.param_names(inputs), set()
        return {"rust_name": symbol("rust", k.spec.name), "rust_out": abi.rust(kernel_out_key(k)),
                "rust_params": ", ".join(f"{names.params[i.name]}: {abi.rust(i.kind)}"
                                         for i in inputs),
                "rust_std": bool(row["calls"]), "rust_helpers": helpers,
                "rust_body": self.body(k, scalar, abi, names, helpers)}

    def loop_row(self, bk, abi):
        """``pub fn <k>_batch(<setup inputs>, x: &[Elem], out: &mut [Out])``, panicking on
        unequal lengths."""
        name = bk.kernel.spec.name
        sins, eins = loop_inputs(bk)
        rn = ParamNames.rust(sins + eins).params
        params = ", ".join([f"{rn[i.name]}: {abi.rust(i.kind)}" for i in sins]
                           + [f"{rn[i.name]}: &[{abi.rust(i.kind)}]" for i in eins]
                           + [f"out: &mut [{abi.rust(kernel_out_key(bk.kernel))}]"])
        checks = [f'assert_eq!({rn[i.name]}.len(), out.len(), "{name}_batch: {rn[i.name]} and '
                  f'out differ in length");' for i in eins]
        zipped = "out.iter_mut()" + "".join(f".zip({rn[i.name]}.iter())" for i in eins)
        pattern = "o"
        for i in eins:
            pattern = f"({pattern}, {rn[i.name]}_i)"
        body = checks + [f"let coefs = {name}_setup({', '.join(rn[i.name] for i in sins)});",
                         f"for {pattern} in {zipped} {{",
                         f"    *o = {name}_apply(coefs, "
                         f"{', '.join(f'*{rn[i.name]}_i' for i in eins)});", "}"]
        return {"rust_name": f"{name}_batch", "rust_out": None, "rust_params": params,
                "rust_body": body}

    def render(self, em: Emission) -> None:
        """``<prefix>.rs``: types, kernels, batch loops, operators, methods, duals."""
        krows, abi = em.rows, em.abi
        em.file_names["rust"] = file_name("rust", abi.prefix)
        em.files[em.file_names["rust"]] = em.env.get_template("rust/lib.rs.j2").render(
            **em.common, kernels=krows + em.loops, no_std=not any(r["rust_std"] for r in krows),
            helpers=set().union(*(r["rust_helpers"] for r in krows),
                                 rust_helpers(em.batches, abi, em.common["rust_scalar"])),
            operators=operator_rows(em.kernels, abi), methods=method_rows(em.kernels, abi),
            duals=unary_rows(em.kernels, abi, "hodge"))

    def print_soa(self, em: Emission) -> FormPrint | None:
        """The structure-of-arrays forms (:func:`soa_forms`)."""
        return soa_forms(em)

    def print_simd(self, em: Emission) -> FormPrint | None:
        """The linear SIMD forms (:func:`simd_forms`)."""
        return simd_forms(em)

    def finish(self, em: Emission) -> None:
        """The file in rustfmt's layout."""
        em.files[em.file_names["rust"]] = rustfmt(em.files[em.file_names["rust"]])

    def package_files(self, em, ctx):
        """``Cargo.toml`` (the crate's lib is the Rust file) and its ABI test."""
        prefix, abi = em.abi.prefix, em.abi
        abi_file = f"{prefix}_abi_test.rs"
        return {"Cargo.toml": em.env.get_template("packages/Cargo.toml.j2").render(
                    **ctx, rust_file=em.file_names["rust"], abi_file=abi_file),
                abi_file: em.env.get_template("packages/abi.rs.j2").render(
                    **ctx, batches=[batch_package_row(bk, abi) for bk in em.batches])}

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The file, the function, its parameter and result types, the scalar."""
        return {"file": file_names["rust"], "function": row["rust_name"],
                "input_types": [abi.rust(i.kind) for i in k.ctx.inputs.values()],
                "output_type": row["rust_out"], "scalar": abi.rust("scalar")}

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """``<k>_setup``, ``_apply``, ``_batch`` and the setup struct."""
        name = bk.name
        return {"setup": f"{name}_setup", "apply": f"{name}_apply", "batch": f"{name}_batch",
                "setup_type": camel(setup_key(bk))}


def batch_package_row(bk, abi: ABI) -> dict:
    """What the Rust package's length test calls: <k>_batch(default setup inputs, ...)."""
    sins, eins = loop_inputs(bk)
    return {"name": bk.name, "element_type": abi.rust(eins[0].kind),
            "out_type": abi.rust(kernel_out_key(bk.kernel)),
            "setup_args": "".join(f"{abi.prefix}::{abi.rust(i.kind)}::default(), "
                                  if i.kind != "scalar" else "0.0, " for i in sins)}


def rustfmt(text: str) -> str:
    """Rust source in rustfmt's layout (edition 2021) when rustfmt is on PATH; unchanged
    otherwise (the source is valid either way).  Item by item, cached on disk
    (:mod:`pgagen.emit.targets.rust_format`)."""
    return rust_format.formatted(text)


def _soa_row(r: dict, rt: str, abi: ABI) -> dict:
    """The Rust keys of one SoA form row: slices re-sliced to n (no bounds checks in the
    loop); snake_case names (the kernel's ``M`` is ``m``)."""
    k, inputs, by_value, split, stored = (r["kernel"], r["inputs"], r["by_value"], r["split"],
                                          r["stored"])
    params, pre, loads, slices = [], [], [], []
    low = {i.name: i.name.lower() for i in inputs}
    if by_value:
        params.append(f"{low[by_value]}: {abi.rust(inputs[0].kind)}")
    for inp in inputs:
        if inp.name == by_value:
            continue
        parts = []
        for b in inp.fields:
            f = field_name(b)
            if b in inp.blades:
                params.append(f"{low[inp.name]}_{f}: &[{rt}]")
                slices.append((f"{low[inp.name]}_{f}", False))
                parts.append(f"{f}: {low[inp.name]}_{f}[i]")
            else:
                parts.append(f"{f}: 1.0_{rt}")
        loads.append(f"let {low[inp.name]}_ = {abi.rust(inp.kind)} {{ {', '.join(parts)} }};")
    outs = [f"r_{field_name(b)}" for b in stored]
    params += [f"{o}: &mut [{rt}]" for o in outs]
    slices += [(o, True) for o in outs[1:]]
    for name, mut in slices:
        pre.append(f"let {name} = &{'mut ' if mut else ''}{name}[..n];")
    args = ", ".join(low[i.name] if i.name == by_value else f"{low[i.name]}_" for i in inputs)
    call = f"{k.spec.name}({args})"
    if by_value and split is not None:
        pre.append(f"let coefs = {split.name}_setup({low[by_value]});")
        call = f"{split.name}_apply(coefs, {low[inputs[1].name]}_)"
    return dict(r, **{"rust_name": f"{k.spec.name}_{r['form']}", "rust_params": ", ".join(params),
            "rust_first": outs[0], "rust_pre": pre, "rust_loads": loads, "rust_call": call,
            "rust_stores": [f"{o}[i] = r.{field_name(b)};" for o, b in zip(outs, stored)]})




def soa_forms(em) -> FormPrint | None:
    """The Rust SoA forms, appended to the Rust file."""
    rt = em.common["rust_scalar"]
    forms = [_soa_row(r, rt, em.abi) for r in em.form_rows["soa"]]
    if not forms:
        return None
    return FormPrint(text=em.env.get_template("rust/batch_soa.rs.j2").render(forms=forms),
                     symbols={(f["name"], f["form"]): {"rust": f["rust_name"]} for f in forms})


def rust_form(bk, abi, rust_scalar: str) -> dict | None:
    """The template row of the Rust linear form ``<k>_simd`` (same signature as the Rust
    kernel): the columns as arrays of lanes, then one fixed-width loop per element field
    (LLVM unrolls and vectorizes them; inlined into a loop with a constant versor, LICM hoists
    the setup and the columns), no integer literal (the Rust literal rule).  None where the
    linear form does not apply."""
    zero = f"0.0_{rust_scalar}"
    got = grid(bk, lambda t: f"{float(t)!r}_{rust_scalar}" if isinstance(t, int)
               else setup_field(t, "_s"), zero)
    if got is None:
        return None
    outs, elem, width, rows = got
    k = bk.kernel
    inputs = list(k.ctx.inputs.values())
    names = ParamNames.rust(inputs).params
    xs = [None if f is None else f"{names[elem.name]}.{field_name(f)}" for f, _ in rows]
    first = "_k0" if xs[0] is None else f"_k0.map(|k| {xs[0]} * k)"
    lanes = [f"r{i}" for i in range(len(outs))] + ["_"] * (width - len(outs))
    # each step *r + x * k through the Rust lane printer: its fused multiply-add (_fma)
    printer = RustLanePrinter()
    rest = [{"col": j, "x": x,
             "step": printer.expr(linear_step(names[elem.name], f))}
            for j, ((f, _), x) in enumerate(zip(rows[1:], xs[1:]), 1)]
    helpers = printer.helpers
    out = abi.rust(kernel_out_key(k))
    return {"name": symbol("rust", f"{k.spec.name}_simd"),
            "setup": symbol("rust", f"{k.spec.name}_setup"),
            "setup_args": ", ".join(names[n] for n in bk.setup_inputs),
            "params": ", ".join(f"{names[i.name]}: {abi.rust(i.kind)}" for i in inputs),
            "out": out, "columns": [f"[{', '.join(vals)}]" for _, vals in rows],
            "first": first, "rest": rest, "helpers": helpers,
            "lanes": lanes,
            **form_doc(f"{k.spec.name}_simd",
                       f"{k.spec.expr}, linear form on {width} lanes: columns from "
                       f"{k.spec.name}_setup, then {sum(x is not None for x in xs)} "
                       "multiply-adds per lane per call"),
            "fields": [f"{field_name(o)}: r{i}" for i, o in enumerate(outs)]}


def rust_helpers(batches, abi, rust_scalar: str) -> set[str]:
    """The Rust file's helpers (:class:`RustPrinter`'s fused multiply-adds) the linear forms
    call."""
    return set().union(*(f["helpers"] for bk in batches
                         if (f := rust_form(bk, abi, rust_scalar)) is not None))


def render_rust(env, batches, abi, rust_scalar: str) -> tuple[str, list[dict]]:
    """(Rust text appended to the library, [{"name", "rust"}] manifest entries) of the linear
    forms."""
    forms = [(bk.name, f) for bk in batches
             if (f := rust_form(bk, abi, rust_scalar)) is not None]
    if not forms:
        return "", []
    text = env.get_template("rust/simd.rs.j2").render(forms=[f for _, f in forms])
    return text, [{"name": n, "rust": f["name"], "executes": f["executes"]}
                  for n, f in forms]




def simd_forms(em) -> FormPrint | None:
    """The Rust linear SIMD forms, appended to the Rust file."""
    text, entries = render_rust(em.env, em.batches, em.abi, em.common["rust_scalar"])
    if not entries:
        return None
    return FormPrint(text=text, symbols={(e["name"], "simd"): {"rust": e["rust"],
                                                                "executes": e["executes"]}
                                         for e in entries})


TARGET = RustTarget()
