"""Emit: one printer per language for the program IR (:mod:`pgagen.optimize.ir`).

A printer owns expressions AND statements (the model of sympy's CodePrinter): its tables
give the known functions and the reserved words of its language, ``literal`` the float
literals, ``expr`` an expression and ``program`` a structured program body (``Let`` and real
``if``/``else`` blocks for ``If``).  Each printer keeps the program's exact shape, so the
operation counts hold in every language: parentheses wherever the tree needs them, never an
integer literal in a float expression, ``x*x`` rather than ``pow``.
"""

from __future__ import annotations

import math
from fractions import Fraction

from pgagen.optimize import ir

# precedence: sum < product < unary < atom
_SUM, _PROD, _UNARY, _ATOM = 1, 2, 3, 4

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
    #: words an identifier must not be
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
        text = self._wrap(node, _ATOM if self.neg_paren_always else _UNARY)
        return f"-({text})" if text.startswith("-") else f"-{text}"

    def visit_Var(self, node):
        """An input coefficient or a definition."""
        return self.var_ref(node.index), _ATOM

    def visit_Temp(self, node):
        """A temporary."""
        return self.temp_name(node.index), _ATOM

    def visit_Const(self, node):
        """A literal (negative: unary minus on the literal)."""
        if node.value < 0:
            return "-" + self.literal(-node.value), _UNARY
        return self.literal(node.value), _ATOM

    def visit_Mul(self, node):
        """a * b."""
        return f"{self._wrap(node.a, _PROD)} * {self._wrap(node.b, _UNARY)}", _PROD

    def visit_Scale(self, node):
        """q * a."""
        return f"{self.literal(node.q)} * {self._wrap(node.a, _UNARY)}", _PROD

    def visit_Div(self, node):
        """a / b."""
        return f"{self._wrap(node.a, _PROD)} / {self._wrap(node.b, _UNARY)}", _PROD

    def visit_Neg(self, node):
        """-a."""
        return self._neg(node.a), _UNARY

    def visit_Sum(self, node):
        """A signed sum, left to right."""
        parts = []
        for i, (s, t) in enumerate(node.terms):
            text = self._wrap(t, _SUM + 1 if s < 0 or i else _SUM)
            if i == 0:
                parts.append(text if s > 0 else self._neg(t))
            else:
                parts.append(("+ " if s > 0 else "- ") + text)
        return " ".join(parts), _SUM

    def visit_Call(self, node):
        """A call of a known function."""
        return self.call(node.name, [self.expr(a) for a in node.args]), _ATOM

    def visit_Select(self, node):
        """Refused: selects are printed as if statements."""
        raise ValueError("a select is printed as an if statement (structure the program)")

    def condition(self, cond: ir.Compare) -> str:
        """Source text of a comparison."""
        return f"{self._wrap(cond.lhs, _SUM)} {cond.op} {self._wrap(cond.rhs, _SUM)}"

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


class CPrinter(Printer):
    """C99 (and the C++ that includes the same header)."""

    lang = "c"
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "atan2", "atan")} | \
        {"abs": "fabs"}
    reserved = frozenset(
        "auto break case char const continue default do double else enum extern float for "
        "goto if inline int long register restrict return short signed sizeof static struct "
        "switch typedef union unsigned void volatile while _Bool _Complex _Imaginary".split())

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


class GLSLPrinter(CPrinter):
    """GLSL 4.30 and ES 3.10 (locals are not const: GLSL const needs constant values)."""

    lang = "glsl"
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "abs")} | {"atan2": "atan",
                                                                         "atan": "atan"}
    reserved = CPrinter.reserved | frozenset(
        "attribute uniform varying buffer shared layout in out inout centroid flat smooth "
        "precision highp mediump lowp discard vec2 vec3 vec4 mat2 mat3 mat4 bool true false "
        "sampler2D input output filter sizeof cast namespace using".split())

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


class RustPrinter(Printer):
    """Rust: float methods, if-expressions that yield the branch results."""

    lang = "rust"
    neg_paren_always = True   # -x.sqrt() would parse as -(x.sqrt()) anyway; keep explicit
    functions = {n: n for n in ("sqrt", "sin", "cos", "acos", "atan2", "atan", "abs")}
    reserved = frozenset(
        "as break const continue crate else enum extern false fn for if impl in let loop "
        "match mod move mut pub ref return self Self static struct super trait true type "
        "unsafe use where while async await dyn abstract become box do final macro override "
        "priv typeof unsized virtual yield try union".split())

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
            return (f"-{text}" if prec == _ATOM else f"-({text})"), _UNARY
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
        return sign, acc, _ATOM

    def _pairwise(self, values: list) -> tuple[int, str, int]:
        """The signed values summed as a balanced tree (the result's sign is + when any
        value's is)."""
        if len(values) == 1:
            return values[0]
        half = len(values) // 2
        (s1, t1, p1), (s2, t2, p2) = self._pairwise(values[:half]), self._pairwise(values[half:])
        if s1 < 0 < s2:
            (s1, t1, p1), (s2, t2, p2) = (s2, t2, p2), (s1, t1, p1)
        right = f"({t2})" if p2 <= _SUM else t2
        return s1, f"{t1} {'+' if s1 == s2 else '-'} {right}", _SUM

    def visit_Call(self, node):
        """Float methods: the receiver in parentheses only when it is not an atom."""
        Printer.call(self, node.name, [])           # known-function check
        recv = self._wrap(node.args[0], _ATOM)
        rest = ", ".join(self.expr(a) for a in node.args[1:])
        return f"{recv}.{self.functions[node.name]}({rest})", _ATOM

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


class PythonPrinter(Printer):
    """Python with numpy: a branch is a pair of local functions run by the module's
    ``_branch`` (a plain if/else for scalars; for arrays each function runs on the elements
    its side of the comparison selects)."""

    lang = "python"
    functions = {"sqrt": "_np.sqrt", "sin": "_np.sin", "cos": "_np.cos", "acos": "_np.arccos",
                 "atan2": "_np.arctan2", "atan": "_np.arctan", "abs": "_np.abs"}
    reserved = frozenset(
        "False None True and as assert async await break class continue def del elif else "
        "except finally for from global if import in is lambda nonlocal not or pass raise "
        "return try while with yield".split())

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


PRINTERS = {"c": CPrinter, "rust": RustPrinter, "glsl": GLSLPrinter, "python": PythonPrinter}
