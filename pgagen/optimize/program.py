"""Optimize: a program of typed statements, common-subexpression elimination, branches.

Polynomials from the derivation are shaped into expression nodes of :mod:`pgagen.optimize.ir`
(flat sums of monomials, or a greedy multivariate Horner form that factors out shared
variables and integer constants), common subexpressions across all statements become
temporaries, and :func:`structure` turns the guarded special cases (selects) into real
``If`` statements: each statement goes into the innermost block that all its uses share, and
selects with the same comparison share one ``If``.  So the general path executes exactly the
statements it needs, and :mod:`pgagen.optimize.cost` counts those (docs/design.md §6).  Every
language prints this same program, so counts agree across languages.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, replace
from fractions import Fraction

from pgagen.core import poly as P
from pgagen.optimize import cost, ir
from pgagen.optimize.cancel import cancel_quotients
from pgagen.optimize.conditions import describe_condition
from pgagen.optimize.factor import extract_kernels
from pgagen.optimize.structure import ref_key, structure
from pgagen.optimize.ir import ONE, ZERO, Call, Const, Div, If, Let, Mul, Neg, Scale, \
    Select, Sum, Temp, Var
from pgagen.symbolic.multivector import Context, MV


@dataclass
class Program:
    """Statements ``temps[k] = node``, definitions ``defs`` (variable index, node) and
    ``outputs`` (blade name, node); ``schedule`` orders them (dependencies first) and
    ``body`` is the structured program (``Let``/``If`` statements) that the printers emit."""

    ctx: Context
    temps: list[ir.Node] = field(default_factory=list)
    outputs: list[tuple[str, ir.Node]] = field(default_factory=list)
    defs: list[tuple[int, ir.Node]] = field(default_factory=list)
    schedule: list[tuple] = field(default_factory=list)
    body: list = field(default_factory=list)

    def ops(self) -> dict[str, int]:
        """The operations of the general path (:func:`count_ops`)."""
        return count_ops(self)

    def paths(self) -> list[dict]:
        """The special paths: per If, its comparison and the ops when it is taken."""
        ifs = [st for st in self.body if isinstance(st, If)]
        return [{"when": describe_condition(self, st.cond), "ops": ops}
                for st, ops in zip(ifs, cost.path_ops(self.body))]

    def uses_only(self, allowed: set[str]) -> bool:
        """True when every call is in ``allowed`` (e.g. {'sqrt'} for GLSL double)."""
        return {n.name for n in self.subnodes() if isinstance(n, Call)} <= allowed

    def divides(self) -> bool:
        """True when the program divides or branches (needs IEEE float semantics)."""
        return any(isinstance(n, (Div, Select)) for n in self.subnodes())

    def branches(self) -> bool:
        """True when the structured program has an If statement."""
        return any(isinstance(st, If) for st in self.body)

    def nodes(self) -> list[ir.Node]:
        """The top node of every statement."""
        return [*self.temps, *(n for _, n in self.defs), *(n for _, n in self.outputs)]

    def subnodes(self):
        """Every node of every statement (with repeats)."""
        for node in self.nodes():
            yield from node.walk()

    def used_inputs(self) -> set[str]:
        """Names of the inputs whose coefficients the program reads."""
        vs = {n.index for n in self.subnodes() if isinstance(n, Var)}
        return {self.ctx.vars[i].input for i in vs if self.ctx.vars[i].input is not None}


# -- shaping polynomials into nodes ---------------------------------------------------------

def _monomial_vars(m: int) -> list[int]:
    """The variables of monomial m, each repeated by its exponent."""
    return [i for i, e in P.monomial_exponents(m).items() for _ in range(e)]


def _frac(c) -> Fraction:
    return c if isinstance(c, Fraction) else Fraction(c)


def _product(vs: list[int]) -> ir.Node:
    node: ir.Node = Var(vs[0])
    for v in vs[1:]:
        node = Mul(node, Var(v))
    return node


def _monomial(m: int, c: Fraction) -> tuple[int, ir.Node]:
    """(sign, node) for c * monomial m."""
    sign = -1 if c < 0 else 1
    c = abs(c)
    vs = _monomial_vars(m)
    if not vs:
        return sign, Const(c)
    node = _product(vs)
    if c != 1:
        node = Scale(c, node)
    return sign, node


def _sum(items: list[tuple[int, ir.Node]]) -> tuple[int, ir.Node]:
    """Signed sum node; an all-negative sum is returned as -(sum of positives)."""
    flat: list[tuple[int, ir.Node]] = []
    for s, n in items:
        if isinstance(n, Sum):
            flat.extend((s * s2, n2) for s2, n2 in n.terms)
        else:
            flat.append((s, n))
    if len(flat) == 1:
        return flat[0]
    if all(s < 0 for s, _ in flat):
        return -1, Sum(tuple((1, n) for _, n in flat))
    # a positive term first, so no negation is needed
    flat.sort(key=lambda t: t[0] < 0)
    return 1, Sum(tuple(flat))


def shape(p: P.Poly, horner: bool) -> tuple[int, ir.Node]:
    """(sign, node) of a polynomial; horner=True factors shared variables and constants."""
    terms = [(m, _frac(c)) for m, c in p.items()]
    if not terms:
        return 1, ZERO
    terms.sort()
    if not horner:
        return _sum([_monomial(m, c) for m, c in terms])
    return _horner(terms, canonical=horner == "canonical")


def _canonical(sign: int, node: ir.Node) -> tuple[int, ir.Node]:
    """A sum inside a product, with its overall sign pulled out so that a sum and its
    negation become the same node (and CSE shares them): terms in a fixed order, the first
    one positive."""
    if not isinstance(node, Sum):
        return sign, node
    terms = sorted(node.terms, key=lambda t: repr(t[1]))
    if terms[0][0] < 0:
        terms = [(-s, t) for s, t in terms]
        sign = -sign
    return sign, Sum(tuple(terms))


def _horner(terms: list[tuple[int, Fraction]], canonical: bool = False) -> tuple[int, ir.Node]:
    if len(terms) == 1:
        return _monomial(*terms[0])
    counts: Counter[int] = Counter()
    for m, _ in terms:
        counts.update(set(_monomial_vars(m)))
    var, vcount = max(counts.items(), key=lambda kv: (kv[1], -kv[0]), default=(None, 0))
    mags = Counter(abs(c) for _, c in terms if abs(c) != 1)
    const, ccount = max(mags.items(), key=lambda kv: (kv[1], kv[0]), default=(None, 0))
    if max(vcount, ccount) < 2:
        return _sum([_monomial(m, c) for m, c in terms])
    if vcount >= ccount:
        step = 1 << (P.BITS * var)
        inner = [(m - step, c) for m, c in terms if (m >> (P.BITS * var)) & P.MASK]
        rest = [(m, c) for m, c in terms if not (m >> (P.BITS * var)) & P.MASK]
        s, node = _horner(inner, canonical)
        if canonical:
            s, node = _canonical(s, node)
        prod: ir.Node = Var(var) if node == ONE else Mul(Var(var), node)
        if isinstance(node, Scale):             # keep constants outermost: k*(v*x)
            prod = Scale(node.q, Mul(Var(var), node.a))
        head = (s, prod)
    else:
        inner = [(m, c / const) for m, c in terms if abs(c) == const]
        rest = [(m, c) for m, c in terms if abs(c) != const]
        s, node = _horner(inner, canonical)
        if canonical:
            s, node = _canonical(s, node)
        head = (s, Scale(const, node))
    if not rest:
        return head
    return _sum([head, _horner(rest, canonical)])


def poly_key(p: P.Poly, horner: bool) -> tuple:
    """The cost model's key of one polynomial shaped on its own."""
    return cost.MODEL.expr_key(cost.expr_ops(signed(shape(p, horner))))


# -- building the program ---------------------------------------------------------------------

def build(ctx: Context, result: MV, out_blades: list, horner: bool = True,
          cse: bool = True, factor: bool = False, cancel: bool = False) -> Program:
    """Program computing ``result`` on the named blades ``out_blades``."""
    named = {b.name: P.scale(result.terms.get(b.mask, {}), b.sign) for b in out_blades}
    return build_named(ctx, named, horner, cse, factor, cancel)


def build_named(ctx: Context, named: dict[str, P.Poly], horner: bool = True,
                cse: bool = True, factor: bool = False, cancel: bool = False) -> Program:
    """Program computing the polynomials ``named`` (output name -> poly); ``factor`` first
    extracts kernels shared across them (:mod:`pgagen.optimize.factor`), ``cancel`` first
    cancels quotient pairs (:mod:`pgagen.optimize.cancel`)."""
    poly_args = {i: var.args[0] for i, var in enumerate(ctx.vars) if var.op == "poly"}
    if cancel:                                    # r (q S + T) -> S + r T, r = 1/q
        named, poly_args = cancel_quotients(ctx, named), cancel_quotients(ctx, poly_args)
    else:
        named = dict(named)
    if factor:
        ctx, named, poly_args = _factor(ctx, named, poly_args)
    flipped = _flip_negated_outputs(ctx, named, poly_args)
    defs: dict[int, ir.Node] = {}
    for i, var in enumerate(ctx.vars):
        if var.op is None:
            continue
        var_args = (poly_args[i],) if i in poly_args else var.args
        args = [signed(shape(P.scale(a, -1) if i in flipped else a, horner))
                for a in var_args]
        if var.op == "poly":
            defs[i] = args[0]
        elif var.op == "recip":
            defs[i] = Div(ONE, args[0])
        elif var.op == "div":
            defs[i] = Div(args[0], args[1])
        elif var.op.startswith("select"):
            defs[i] = Select(var.op[len("select"):], *args)
        else:
            defs[i] = Call(var.op, tuple(args))
    outputs = [(name, signed(shape(p, horner))) for name, p in named.items()]
    prog = Program(ctx)
    roots = [("def", i, n) for i, n in defs.items()] + [("out", name, n) for name, n in outputs]
    live = _live_defs(roots)
    roots = [r for r in roots if r[0] == "out" or r[1] in live]
    temps: list[ir.Node] = []
    if cse:
        roots, temps = _cse(roots)
    # program order: temps are numbered in first-use order by _cse, defs keep their place
    prog.temps = temps
    prog.defs = [(r[1], r[2]) for r in roots if r[0] == "def"]
    prog.outputs = [(r[1], r[2]) for r in roots if r[0] == "out"]
    prog.schedule = _schedule(prog)
    prog.body = structure(prog)
    return prog


def _factor(ctx: Context, named: dict[str, P.Poly], poly_args: dict[int, P.Poly]):
    """Kernel extraction over the outputs and the polynomial definitions together; the
    kernels become new 'poly' variables of a copy of ``ctx``.  Returns (that copy, outputs,
    definitions), memoized on ``ctx`` (shapings of one derivation share the extraction)."""
    memo_key = ("factor", tuple((k, tuple(sorted(p.items()))) for k, p in named.items()),
                tuple((i, tuple(sorted(p.items()))) for i, p in poly_args.items()))
    if memo_key in ctx.memo:
        ctx, named, new_args = ctx.memo[memo_key]
        return ctx, dict(named), dict(new_args)     # the caller changes them in place
    parent, ctx = ctx, replace(ctx, vars=list(ctx.vars))
    pool = {("out", k): p for k, p in named.items()}
    pool.update({("def", i): p for i, p in poly_args.items()})

    def define(kernel: P.Poly) -> int:
        return ctx.new_var(f"k{len(ctx.vars)}", op="poly", args=(kernel,))

    out = extract_kernels(pool, define)
    new_args = dict(poly_args)
    for key, p in out.items():
        if key[0] == "out":
            named[key[1]] = p
        else:                                       # ("def", i) or a new ("kernel", i)
            new_args[key[1]] = p
    parent.memo[memo_key] = ctx, dict(named), dict(new_args)
    return ctx, named, new_args


def _flip_negated_outputs(ctx: Context, named: dict[str, P.Poly],
                          poly_args: dict[int, P.Poly]) -> set[int]:
    """Outputs equal to -v for a sub-kernel variable v used nowhere else: define v with the
    opposite sign instead (in place in ``named``), which saves the negation."""
    uses: Counter = Counter()
    for i, var in enumerate(ctx.vars):
        for a in ((poly_args[i],) if i in poly_args else var.args):
            uses.update(P.variables(a))
    for p in named.values():
        uses.update(P.variables(p))
    flipped: set[int] = set()
    for name, p in named.items():
        if len(p) == 1:
            (m, c), = p.items()
            i = P.single_var(m)
            if c == -1 and i is not None:
                if ctx.vars[i].op == "poly" and uses[i] == 1 and i not in flipped:
                    flipped.add(i)
                    named[name] = {m: 1}
    return flipped


def signed(sn: tuple[int, ir.Node]) -> ir.Node:
    """The node of a (sign, node) pair, negated when the sign is negative."""
    s, node = sn
    if s > 0:
        return node
    if isinstance(node, Const):
        return Const(-node.value)
    return Neg(node)


def _vars_in(node: ir.Node) -> set[int]:
    return {n.index for n in node.walk() if isinstance(n, Var)}


def _live_defs(roots: list[tuple]) -> set[int]:
    defs = {r[1]: r[2] for r in roots if r[0] == "def"}
    live: set[int] = set()
    stack = [v for r in roots if r[0] == "out" for v in _vars_in(r[2])]
    while stack:
        v = stack.pop()
        if v in defs and v not in live:
            live.add(v)
            stack.extend(_vars_in(defs[v]))
    return live


def _cse(roots: list[tuple]) -> tuple[list[tuple], list[ir.Node]]:
    """Replace every compound subtree used more than once by a temporary."""
    uses: Counter = Counter()

    def count(node: ir.Node) -> None:
        if isinstance(node, (Var, Const)):
            return
        uses[node] += 1
        if uses[node] == 1:
            for ch in node.children():
                count(ch)

    for r in roots:
        count(r[2])
        # a root itself is a statement: one use of its top node is free
    shared = {n for n, k in uses.items() if k > 1 and not isinstance(n, (Neg, Select))}
    temps: list[ir.Node] = []
    index: dict[ir.Node, int] = {}

    def rewrite(node: ir.Node) -> ir.Node:
        if isinstance(node, (Var, Const)):
            return node
        if node in index:
            return Temp(index[node])
        new = node.rebuild([rewrite(ch) for ch in node.children()])
        if node in shared:
            index[node] = len(temps)
            temps.append(new)
            return Temp(index[node])
        return new

    return [(r[0], r[1], rewrite(r[2])) for r in roots], temps


def _schedule(prog: Program) -> list[tuple]:
    """Statement order: ('temp', k) / ('def', i) / ('out', name) with dependencies first."""
    defs = dict(prog.defs)
    done: set[tuple] = set()
    order: list[tuple] = []

    def need(node: ir.Node) -> None:
        key = ref_key(node, defs)
        if key is not None:
            if key not in done:
                need(prog.temps[key[1]] if key[0] == "temp" else defs[key[1]])
                done.add(key)
                order.append(key)
            return
        for ch in node.children():
            need(ch)

    for name, node in prog.outputs:
        need(node)
        order.append(("out", name))
    return order


# -- counting -----------------------------------------------------------------------------------

def count_ops(prog: Program) -> dict[str, int]:
    """The operations of the general path as executed (docs/design.md §6): the top-level
    statements, each If's comparison and its general (``other``) block."""
    return cost.ordered(cost.block_ops(prog.body))


def naive_ops(ctx: Context, result: MV, out_blades: list) -> dict[str, int]:
    """Direct expansion: flat sums of monomials, no CSE."""
    return count_ops(build(ctx, result, out_blades, horner=False, cse=False))


# -- numeric evaluation (tests, candidate checks) -----------------------------------------------

_NUMERIC_CALLS = {"sqrt": "sqrt", "sin": "sin", "cos": "cos", "acos": "arccos",
                  "atan2": "arctan2", "atan": "arctan", "abs": "abs"}


class Evaluator(ir.Visitor):
    """The value of an expression over an environment of statement values (keys ``("v", i)``
    for variables, ``("t", k)`` for temporaries), in the number system that ``number`` (a
    rational constant -> value) and ``calls`` (function name -> function) define: numpy
    arrays here, mpmath in :mod:`pgagen.optimize.exact`."""

    def __init__(self, env: dict, number=float, calls: dict | None = None):
        import numpy as np

        self.np, self.env, self.number = np, env, number
        self.calls = calls or {n: getattr(np, f) for n, f in _NUMERIC_CALLS.items()}

    def visit_Var(self, node):
        """An input coefficient or a definition."""
        return self.env[("v", node.index)]

    def visit_Temp(self, node):
        """A temporary."""
        return self.env[("t", node.index)]

    def visit_Const(self, node):
        """The constant in this number system."""
        return self.number(node.value)

    def visit_Mul(self, node):
        """a * b."""
        return self.visit(node.a) * self.visit(node.b)

    def visit_Scale(self, node):
        """q * a."""
        return self.number(node.q) * self.visit(node.a)

    def visit_Div(self, node):
        """a / b."""
        return self.visit(node.a) / self.visit(node.b)

    def visit_Neg(self, node):
        """-a."""
        return -self.visit(node.a)

    def visit_Sum(self, node):
        """The signed sum, left to right."""
        total = self.number(0)
        for s, t in node.terms:
            total = total + self.visit(t) if s > 0 else total - self.visit(t)
        return total

    def visit_Call(self, node):
        """A known function of its arguments."""
        return self.calls[node.name](*[self.visit(a) for a in node.args])

    def compare(self, cond: ir.Compare):
        """The comparison's truth value (elementwise for arrays)."""
        lhs, rhs = self.visit(cond.lhs), self.visit(cond.rhs)
        return lhs < rhs if cond.op == "<" else lhs > rhs


def _env_key(target) -> tuple:
    if isinstance(target, Temp):
        return ("t", target.index)
    if isinstance(target, Var):
        return ("v", target.index)
    return ("o", target)


def _run(block: list, env: dict) -> None:
    ev = Evaluator(env)
    for st in block:
        if isinstance(st, Let):
            env[_env_key(st.target)] = ev.visit(st.expr)
            continue
        cond = ev.compare(st.cond)
        then_env, other_env = dict(env), dict(env)
        _run(st.then, then_env)
        _run(st.other, other_env)
        for t in st.results:
            k = _env_key(t)
            env[k] = ev.np.where(cond, then_env[k], other_env[k])


def evaluate(prog: Program, inputs: dict[str, dict[str, object]]) -> dict[str, object]:
    """Run the program with numpy (both branches of each If, then selected elementwise):
    inputs[name][blade] -> value; returns {output blade: value}."""
    import numpy as np

    env: dict = {}
    for i, var in enumerate(prog.ctx.vars):
        if var.input is not None and var.input in inputs:
            env[("v", i)] = np.asarray(inputs[var.input][var.blade], dtype=float)
    with np.errstate(all="ignore"):
        _run(prog.body, env)
    return {name: env[("o", name)] for name, _ in prog.outputs}
