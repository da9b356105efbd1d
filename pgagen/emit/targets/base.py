"""Emit: what every target language shares (docs/design.md §7) — the base :class:`Printer` of
the program IR (:mod:`pgagen.optimize.ir`) and the base :class:`Target`.

A printer owns expressions AND statements (the model of sympy's CodePrinter): its tables
give the known functions and the reserved words of its language, ``literal`` the float
literals, ``expr`` an expression and ``program`` a structured program body (``Let`` and real
``if``/``else`` blocks for ``If``).  Each printer keeps the program's exact shape, so the
operation counts hold in every language: parentheses wherever the tree needs them, never an
integer literal in a float expression, ``x*x`` rather than ``pow``.

A target owns the rest of its language: the printer it uses, how a kernel returns its
result, the template row of a kernel, its files, and its manifest symbols.  Each language is
one module of :mod:`pgagen.emit.targets` that registers one target.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from pgagen.emit.abi import ABI, ParamNames, field_name
from pgagen.emit.checks import TOLERANCE, Check, assumption_checks
from pgagen.optimize import ir
from pgagen.optimize.kernel import Kernel

#: precedence: sum < product < unary < atom
SUM, PROD, UNARY, ATOM = 1, 2, 3, 4

INDENT = "    "


def float_literal(q: Fraction) -> str:
    """Shortest round-trip decimal of q, always with a '.' or exponent."""
    text = repr(float(q))
    if "e" not in text and "." not in text and "inf" not in text:
        text += ".0"
    return text


class Printer(ir.Visitor):
    """Base printer; subclasses set the tables and the statement syntax.

    ``var_ref(i)`` is the source text of variable i (an input coefficient or a definition),
    ``temp_name(k)`` that of temporary k."""

    lang = ""
    float_suffix = ""
    neg_paren_always = False
    #: IR call name -> function of the language
    functions: dict[str, str] = {}
    #: words an identifier must not be (the language's table in :mod:`pgagen.core.targets`)
    reserved: frozenset[str] = frozenset()

    def __init__(self, scalar: str, var_ref, temp_name, def_name=None):
        self.scalar = scalar
        self.var_ref = var_ref
        self.temp_name = temp_name

    # -- names, literals and calls ---------------------------------------------------------
    def is_reserved(self, name: str) -> bool:
        """True when ``name`` cannot be an identifier in this language."""
        return name in self.reserved

    def literal(self, q: Fraction) -> str:
        """A float literal of this language for the rational q."""
        return float_literal(q) + self.float_suffix

    def call(self, name: str, args: list[str]) -> str:
        """A call of a known function."""
        if name not in self.functions:
            raise ValueError(f"{self.lang}: no function for '{name}'")
        return f"{self.functions[name]}({', '.join(args)})"

    def target(self, t) -> str:
        """Source name of a statement target (Temp, definition Var or output name)."""
        if isinstance(t, ir.Temp):
            return self.temp_name(t.index)
        if isinstance(t, ir.Var):
            return self.var_ref(t.index)
        return t

    # -- expressions -----------------------------------------------------------------------
    def expr(self, node: ir.Node) -> str:
        """Source text of an expression."""
        return self.visit(node)[0]

    def _wrap(self, node: ir.Node, need: int) -> str:
        text, prec = self.visit(node)
        return f"({text})" if prec < need else text

    def _neg(self, node: ir.Node) -> str:
        """-node; never '--x' (a decrement in C and GLSL)."""
        text = self._wrap(node, ATOM if self.neg_paren_always else UNARY)
        return f"-({text})" if text.startswith("-") else f"-{text}"

    def visit_Var(self, node):
        """An input coefficient or a definition."""
        return self.var_ref(node.index), ATOM

    def visit_Temp(self, node):
        """A temporary."""
        return self.temp_name(node.index), ATOM

    def visit_Const(self, node):
        """A literal (negative: unary minus on the literal)."""
        if node.value < 0:
            return "-" + self.literal(-node.value), UNARY
        return self.literal(node.value), ATOM

    def visit_Mul(self, node):
        """a * b."""
        return f"{self._wrap(node.a, PROD)} * {self._wrap(node.b, UNARY)}", PROD

    def visit_Scale(self, node):
        """q * a."""
        return f"{self.literal(node.q)} * {self._wrap(node.a, UNARY)}", PROD

    def visit_Div(self, node):
        """a / b."""
        return f"{self._wrap(node.a, PROD)} / {self._wrap(node.b, UNARY)}", PROD

    def visit_Neg(self, node):
        """-a."""
        return self._neg(node.a), UNARY

    def visit_Sum(self, node):
        """A signed sum, left to right."""
        parts = []
        for i, (s, t) in enumerate(node.terms):
            text = self._wrap(t, SUM + 1 if s < 0 or i else SUM)
            if i == 0:
                parts.append(text if s > 0 else self._neg(t))
            else:
                parts.append(("+ " if s > 0 else "- ") + text)
        return " ".join(parts), SUM

    def visit_Call(self, node):
        """A call of a known function."""
        return self.call(node.name, [self.expr(a) for a in node.args]), ATOM

    def visit_Select(self, node):
        """Refused: selects are printed as if statements."""
        raise ValueError("a select is printed as an if statement (structure the program)")

    def condition(self, cond: ir.Compare) -> str:
        """Source text of a comparison."""
        return f"{self._wrap(cond.lhs, SUM)} {cond.op} {self._wrap(cond.rhs, SUM)}"

    # -- statements ------------------------------------------------------------------------
    def program(self, body: list) -> tuple[list[str], dict[str, str]]:
        """Lines of a structured body and the expressions of its outputs (printed by the
        caller into the result value)."""
        outputs: dict[str, str] = {}
        lines: list[str] = []
        for st in body:
            if isinstance(st, ir.Let) and isinstance(st.target, str):
                outputs[st.target] = self.expr(st.expr)
            else:
                lines.extend(self.statement(st, set()))
        return lines, outputs

    def outline(self, body: list) -> list[str]:
        """A language-neutral listing of a body (``pgagen derive``): ``x = e`` lines and
        ``if a < b:`` / ``else:`` blocks."""
        lines = []
        for st in body:
            if isinstance(st, ir.Let):
                lines.append(f"{self.target(st.target)} = {self.expr(st.expr)}")
                continue
            lines.append(f"if {self.condition(st.cond)}:")
            lines += [INDENT + line for line in self.outline(st.then)]
            lines.append("else:")
            lines += [INDENT + line for line in self.outline(st.other)]
        return lines

    def statement(self, st, results: set) -> list[str]:
        """Lines of one statement; ``results`` are the targets declared by an enclosing If."""
        if isinstance(st, ir.Let):
            return [self.let(self.target(st.target), self.expr(st.expr),
                             self.target(st.target) in results)]
        return self.if_statement(st)

    def block(self, stmts: list, results: set) -> list[str]:
        """The lines of a block, indented one level."""
        return [INDENT + line for st in stmts for line in self.statement(st, results)]

    def let(self, name: str, value: str, assign: bool) -> str:
        """One assignment (a declaration unless ``assign``)."""
        raise NotImplementedError

    def if_statement(self, st: ir.If) -> list[str]:
        """An If as this language's if/else."""
        raise NotImplementedError



def inline_last(prog) -> list:
    """The body with a last statement used only by the single output folded into it (so
    no language returns a value it has just bound)."""
    body = list(prog.body)
    outs = [st for st in body if isinstance(st, ir.Let) and isinstance(st.target, str)]
    rest = [st for st in body if st not in outs]
    if len(outs) != 1 or not rest or not isinstance(rest[-1], ir.Let):
        return body
    last, out = rest[-1], outs[0]
    refs = sum(1 for node in prog.nodes() for sub in node.walk() if sub == last.target)
    if out.expr != last.target or refs != 1:
        return body
    return rest[:-1] + [ir.Let(out.target, last.expr)]


@dataclass
class Emission:
    """What the targets render one library from, and what they add to: ``files`` (file name
    -> text) and ``file_names`` (variant -> file name, the manifest's ``files``)."""
    env: object                 # the jinja2 environment of templates/
    common: dict                # the context every template gets
    kernels: list[Kernel]       # the library's kernels (without the batch parts)
    rows: list[dict]            # template rows of the kernels and the batch parts
    loops: list[dict]           # template rows of the batch loops
    batches: list               # the batch splits (:mod:`pgagen.optimize.batch`)
    abi: ABI
    files: dict[str, str] = field(default_factory=dict)
    file_names: dict = field(default_factory=dict)
    form_rows: dict = field(default_factory=dict)    # form name -> its language-neutral rows
    printed: dict = field(default_factory=dict)      # form name -> what render printed of it


class Target:
    """One language of the emitter: subclasses set ``language`` and ``printer`` and say how a
    kernel returns its result, its template row, its files and its manifest symbols."""

    #: the language's name (a key of :data:`pgagen.core.targets.LANGUAGES` or a plug-in's)
    language = ""
    #: the printer class of the program IR
    printer: type[Printer] = Printer
    #: the printer class of the lane programs (:mod:`pgagen.emit.lanes`), None: no lane forms
    lane_printer: type | None = None
    #: what the manifest's ABI says of this language's types (None: nothing beyond the rest)
    abi_note: str | None = None
    #: the ready package (spec key ``packages``) this target writes, or None
    package: str | None = None

    def type_name(self, abi: ABI, key: str) -> str | None:
        """The name of the ABI's type ``key`` in this language (None: no named types)."""
        return None

    def param_names(self, inputs: list) -> ParamNames:
        """The parameter names of a kernel's inputs in this language."""
        return ParamNames.same(inputs)

    def make_printer(self, k: Kernel, scalar: str, names: ParamNames) -> Printer:
        """The printer of kernel k's program: inputs as ``param.field``, definitions as
        ``_d<i>``, temporaries as ``_t<i>``."""
        prog = k.program

        def var_ref(i: int) -> str:
            v = prog.ctx.vars[i]        # the program's variables (with extracted kernels)
            if v.input is not None:
                name = names.params[v.input]
                if k.ctx.inputs[v.input].kind == "scalar":
                    return name
                return f"{name}.{field_name(v.blade)}"
            return f"_d{i}"

        return self.printer(scalar, var_ref, lambda t: f"_t{t}")

    def body(self, k: Kernel, scalar: str, abi: ABI, names: ParamNames,
             helpers: set[str] | None = None, checks: bool = True) -> list[str]:
        """Statements of kernel k's program ending with the result; ``helpers`` collects
        the file-level helpers they call; ``checks``: with the debug checks of its
        assumptions (the vectorized and compiled forms have none)."""
        printer = self.make_printer(k, scalar, names)
        lines, outs = printer.program(inline_last(k.program))
        if helpers is not None:
            helpers |= getattr(printer, "helpers", set())
        if checks:
            lines = self.check_lines(k, scalar, abi, names, helpers) + lines
        zero = printer.literal(0)
        uses = k.program.used_inputs()
        unused = [names.params[n] for n in k.ctx.inputs if n not in uses]
        values = [outs.get(b.name, zero) for b in k.out_fields]
        return self.result(k, lines, values, unused, abi, scalar)

    def check_lines(self, k: Kernel, scalar: str, abi: ABI, names: ParamNames,
                    helpers: set[str] | None = None) -> list[str]:
        """The debug checks of k's assumptions (:mod:`pgagen.emit.checks`) as this
        language's :meth:`assert_lines`, before the kernel's program (``helpers`` collects
        the file-level helpers they call)."""
        out = []
        for check in assumption_checks(k):
            printer = self.printer(scalar, self._check_ref(k, check, names), lambda t: f"_t{t}")
            residuals = [(printer.expr(r), printer.expr(b))
                         for r, b in zip(check.residuals, check.bounds)]
            out += self.assert_lines(abi, residuals, f"{k.spec.name}: {check.message}",
                                     printer.literal(TOLERANCE[scalar]))
            if helpers is not None:
                helpers |= getattr(printer, "helpers", set())
        return out

    @staticmethod
    def _check_ref(k: Kernel, check: Check, names: ParamNames):
        """The variable printer of a check: ``param.field`` (a scalar input: ``param``)."""
        param = names.params[check.input]
        if k.ctx.inputs[check.input].kind == "scalar":
            return lambda i: param
        return lambda i: f"{param}.{field_name(check.fields[i])}"

    def assert_lines(self, abi: ABI, residuals: list[tuple[str, str]], message: str,
                     tolerance: str) -> list[str]:
        """Lines asserting in a debug build ``r * r <= tol * tol * bound`` for every
        (residual, bound) pair, failing with ``message`` (``tolerance``: the default as
        this language's literal); none: no checks (GLSL)."""
        return []


    def result(self, k: Kernel, lines: list[str], values: list[str], unused: list[str],
               abi: ABI, scalar: str) -> list[str]:
        """The body ``lines`` completed: unused inputs marked, the result (``values`` in
        k's output fields) returned."""
        raise NotImplementedError

    def kernel_row(self, k: Kernel, abi: ABI, scalar: str, row: dict) -> dict:
        """This language's keys of kernel k's template row (``row``: the shared keys)."""
        raise NotImplementedError

    def loop_row(self, bk, abi: ABI) -> dict:
        """This language's keys of batch kernel bk's array loop (none: no loop)."""
        return {}

    def render(self, em: Emission) -> None:
        """Add this language's files to ``em.files`` and their names to ``em.file_names``."""
        raise NotImplementedError

    def package_files(self, em: Emission, ctx: dict) -> dict[str, str]:
        """File name -> text of this target's package (``ctx``: the templates' context with
        the package ``version``)."""
        return {}

    def print_form(self, form: str, em: Emission):
        """What this target prints of the kernel form ``form``
        (:class:`pgagen.emit.forms.base.FormPrint`): its method ``print_<form>``; None where
        the target has no such form."""
        method = getattr(self, f"print_{form}", None)
        return method(em) if method is not None else None

    def finish(self, em: Emission) -> None:
        """Last touches once every form is in the files (a formatter)."""

    def kernel_symbols(self, k: Kernel, row: dict, abi: ABI, file_names: dict) -> dict:
        """The manifest's symbols of kernel k in this language."""
        raise NotImplementedError

    def batch_symbols(self, bk, abi: ABI, file_names: dict) -> dict:
        """The manifest's symbols of batch kernel bk (setup, apply, the array loop)."""
        raise NotImplementedError


def bounded(residuals: list[tuple[str, str]], tol: str, joiner: str) -> str:
    """The condition of :meth:`Target.assert_lines` in C-like syntax: each pair as
    ``(r) * (r) <= tol * tol * (bound)``, joined by ``joiner``."""
    return joiner.join(f"({r}) * ({r}) <= {tol} * {tol} * ({b})" for r, b in residuals)
