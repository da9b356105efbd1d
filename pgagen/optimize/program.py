"""Optimize: a straight-line program, common-subexpression elimination, operation counting.

Polynomials from the derivation are shaped into expression nodes (flat sums of monomials,
or a greedy multivariate Horner form that factors out shared variables and integer
constants), common subexpressions across all statements become temporaries, and one counter
(DESIGN.md §6) counts the result.  Every language prints this same program, so counts agree
across languages.

Nodes are tuples (hashable, so equal subtrees are shared):

``('v', i)`` variable i · ``('c', q)`` rational constant · ``('*', a, b)`` product ·
``('k', q, a)`` constant q times a · ``('+', ((sign, node), ...))`` signed sum ·
``('-', a)`` negation · ``('/', a, b)`` division · ``('f', name, (args...))`` call ·
``('t', k)`` temporary k · ``('?', op, lhs, rhs, then, else)`` select: ``then`` if
``lhs op rhs`` else ``else`` (a guard for a special case such as a series near zero; the
counter counts the comparison and the general ``else`` branch, and leaves out statements
that only the special case needs).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, replace
from fractions import Fraction

from pgagen.core import poly as P
from pgagen.symbolic.multivector import Context, MV

CALLS = {"sqrt": "sqrt", "sin": "sin", "cos": "cos", "acos": "acos", "atan2": "atan2",
         "atan": "atan", "abs": "abs"}

ONE = ("c", Fraction(1))
ZERO = ("c", Fraction(0))


@dataclass
class Program:
    """Statements ``temps[k] = node`` in order, then ``outputs`` (blade name, node)."""

    ctx: Context
    temps: list[tuple] = field(default_factory=list)
    outputs: list[tuple[str, tuple]] = field(default_factory=list)
    defs: list[tuple[int, tuple]] = field(default_factory=list)
    schedule: list[tuple] = field(default_factory=list)

    def ops(self) -> dict[str, int]:
        return count_ops(self)

    def uses_only(self, allowed: set[str]) -> bool:
        """True when every call is in ``allowed`` (e.g. {'sqrt'} for GLSL double)."""
        return {n[1] for n in self.subnodes() if n[0] == "f"} <= allowed

    def divides(self) -> bool:
        """True when the program divides or selects (needs IEEE float semantics)."""
        return any(n[0] in ("/", "?") for n in self.subnodes())

    def nodes(self) -> list[tuple]:
        return [*self.temps, *(n for _, n in self.defs), *(n for _, n in self.outputs)]

    def subnodes(self):
        """Every node of every statement (with repeats)."""
        for node in self.nodes():
            yield from _subnodes(node)

    def used_inputs(self) -> set[str]:
        """Names of the inputs whose coefficients the program reads."""
        vs = {n[1] for n in self.subnodes() if n[0] == "v"}
        return {self.ctx.vars[i].input for i in vs if self.ctx.vars[i].input is not None}


def _subnodes(node: tuple):
    yield node
    for ch in _children(node):
        yield from _subnodes(ch)


# -- shaping polynomials into nodes ---------------------------------------------------------

def _monomial_vars(m: int) -> list[int]:
    """The variables of monomial m, each repeated by its exponent."""
    return [i for i, e in P.monomial_exponents(m).items() for _ in range(e)]


def _frac(c) -> Fraction:
    return c if isinstance(c, Fraction) else Fraction(c)


def _product(vs: list[int]) -> tuple:
    node = ("v", vs[0])
    for v in vs[1:]:
        node = ("*", node, ("v", v))
    return node


def _monomial(m: int, c: Fraction) -> tuple[int, tuple]:
    """(sign, node) for c * monomial m."""
    sign = -1 if c < 0 else 1
    c = abs(c)
    vs = _monomial_vars(m)
    if not vs:
        return sign, ("c", c)
    node = _product(vs)
    if c != 1:
        node = ("k", c, node)
    return sign, node


def _sum(items: list[tuple[int, tuple]]) -> tuple[int, tuple]:
    """Signed sum node; an all-negative sum is returned as -(sum of positives)."""
    flat: list[tuple[int, tuple]] = []
    for s, n in items:
        if n[0] == "+":
            flat.extend((s * s2, n2) for s2, n2 in n[1])
        else:
            flat.append((s, n))
    if len(flat) == 1:
        return flat[0]
    if all(s < 0 for s, _ in flat):
        return -1, ("+", tuple((1, n) for _, n in flat))
    # a positive term first, so no negation is needed
    flat.sort(key=lambda t: t[0] < 0)
    return 1, ("+", tuple(flat))


def shape(p: P.Poly, horner: bool) -> tuple[int, tuple]:
    """(sign, node) of a polynomial; horner=True factors shared variables and constants."""
    terms = [(m, _frac(c)) for m, c in p.items()]
    if not terms:
        return 1, ZERO
    terms.sort()
    if not horner:
        return _sum([_monomial(m, c) for m, c in terms])
    return _horner(terms, canonical=horner == "canonical")


def _canonical(sign: int, node: tuple) -> tuple[int, tuple]:
    """A sum inside a product, with its overall sign pulled out so that a sum and its
    negation become the same node (and CSE shares them): terms in a fixed order, the first
    one positive."""
    if node[0] != "+":
        return sign, node
    terms = sorted(node[1], key=lambda t: repr(t[1]))
    if terms[0][0] < 0:
        terms = [(-s, t) for s, t in terms]
        sign = -sign
    return sign, ("+", tuple(terms))


def _horner(terms: list[tuple[int, Fraction]], canonical: bool = False) -> tuple[int, tuple]:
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
        prod = ("v", var) if node == ONE else ("*", ("v", var), node)
        if node[0] == "k":                      # keep constants outermost: k*(v*x)
            prod = ("k", node[1], ("*", ("v", var), node[2]))
        head = (s, prod)
    else:
        inner = [(m, c / const) for m, c in terms if abs(c) == const]
        rest = [(m, c) for m, c in terms if abs(c) != const]
        s, node = _horner(inner, canonical)
        if canonical:
            s, node = _canonical(s, node)
        head = (s, ("k", const, node))
    if not rest:
        return head
    return _sum([head, _horner(rest, canonical)])


# -- building the program ---------------------------------------------------------------------

def build(ctx: Context, result: MV, out_blades: list, horner: bool = True,
          cse: bool = True, factor: bool = False) -> Program:
    """Straight-line program computing ``result`` on the named blades ``out_blades``."""
    named = {b.name: P.scale(result.terms.get(b.mask, {}), b.sign) for b in out_blades}
    return build_named(ctx, named, horner, cse, factor)


def build_named(ctx: Context, named: dict[str, P.Poly], horner: bool = True,
                cse: bool = True, factor: bool = False) -> Program:
    """Straight-line program computing the polynomials ``named`` (output name -> poly);
    ``factor`` first extracts kernels shared across them (:mod:`pgagen.optimize.factor`)."""
    named = dict(named)
    poly_args = {i: var.args[0] for i, var in enumerate(ctx.vars) if var.op == "poly"}
    if factor:
        ctx, named, poly_args = _factor(ctx, named, poly_args)
    flipped = _flip_negated_outputs(ctx, named, poly_args)
    defs: dict[int, tuple] = {}
    for i, var in enumerate(ctx.vars):
        if var.op is None:
            continue
        var_args = (poly_args[i],) if i in poly_args else var.args
        args = [_signed(shape(P.scale(a, -1) if i in flipped else a, horner))
                for a in var_args]
        if var.op == "poly":
            defs[i] = args[0]
        elif var.op == "recip":
            defs[i] = ("/", ONE, args[0])
        elif var.op == "div":
            defs[i] = ("/", args[0], args[1])
        elif var.op.startswith("select"):
            defs[i] = ("?", var.op[len("select"):], *args)
        else:
            defs[i] = ("f", var.op, tuple(args))
    outputs = [(name, _signed(shape(p, horner))) for name, p in named.items()]
    prog = Program(ctx)
    order = [i for i in defs]
    roots = [("def", i, defs[i]) for i in order] + [("out", name, n) for name, n in outputs]
    live = _live_defs(roots)
    roots = [r for r in roots if r[0] == "out" or r[1] in live]
    if cse:
        roots, temps = _cse(roots)
    else:
        temps = []
    # program order: temps are numbered in first-use order by _cse, defs keep their place
    prog.temps = temps
    prog.defs = [(r[1], r[2]) for r in roots if r[0] == "def"]
    prog.outputs = [(r[1], r[2]) for r in roots if r[0] == "out"]
    prog.schedule = _schedule(prog)
    return prog


def _factor(ctx: Context, named: dict[str, P.Poly], poly_args: dict[int, P.Poly]):
    """Kernel extraction over the outputs and the polynomial definitions together; the
    kernels become new 'poly' variables of a copy of ``ctx``.  Returns (that copy, outputs,
    definitions), memoized on ``ctx`` (shapings of one derivation share the extraction)."""
    from pgagen.optimize.factor import extract_kernels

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


def _signed(sn: tuple[int, tuple]) -> tuple:
    s, node = sn
    if s > 0:
        return node
    if node[0] == "c":
        return ("c", -node[1])
    return ("-", node)


def _vars_in(node: tuple, out: set[int]) -> None:
    out.update(n[1] for n in _subnodes(node) if n[0] == "v")


def _live_defs(roots: list[tuple]) -> set[int]:
    defs = {r[1]: r[2] for r in roots if r[0] == "def"}
    live: set[int] = set()
    stack = []
    for r in roots:
        if r[0] == "out":
            vs: set[int] = set()
            _vars_in(r[2], vs)
            stack.extend(vs)
    while stack:
        v = stack.pop()
        if v in defs and v not in live:
            live.add(v)
            vs = set()
            _vars_in(defs[v], vs)
            stack.extend(vs)
    return live


def _children(node: tuple) -> list[tuple]:
    tag = node[0]
    if tag in ("*", "/"):
        return [node[1], node[2]]
    if tag in ("k",):
        return [node[2]]
    if tag == "-":
        return [node[1]]
    if tag == "+":
        return [t for _, t in node[1]]
    if tag == "f":
        return list(node[2])
    if tag == "?":
        return [node[2], node[3], node[4], node[5]]
    return []


def _cse(roots: list[tuple]) -> tuple[list[tuple], list[tuple]]:
    """Replace every compound subtree used more than once by a temporary ('t', k)."""
    uses: Counter = Counter()

    def count(node: tuple) -> None:
        if node[0] in ("v", "c"):
            return
        uses[node] += 1
        if uses[node] == 1:
            for ch in _children(node):
                count(ch)

    for r in roots:
        count(r[2])
        # a root itself is a statement: one use of its top node is free
    shared = {n for n, k in uses.items() if k > 1 and n[0] != "-"}
    temps: list[tuple] = []
    index: dict[tuple, int] = {}

    def rewrite(node: tuple) -> tuple:
        if node[0] in ("v", "c"):
            return node
        if node in index:
            return ("t", index[node])
        new = _rebuild(node, [rewrite(ch) for ch in _children(node)])
        if node in shared:
            index[node] = len(temps)
            temps.append(new)
            return ("t", index[node])
        return new

    out = []
    for r in roots:
        top = r[2]
        node = rewrite(top)
        out.append((r[0], r[1], node))
    return out, temps


def _rebuild(node: tuple, ch: list[tuple]) -> tuple:
    tag = node[0]
    if tag in ("*", "/"):
        return (tag, ch[0], ch[1])
    if tag == "k":
        return ("k", node[1], ch[0])
    if tag == "-":
        return ("-", ch[0])
    if tag == "+":
        return ("+", tuple((s, c) for (s, _), c in zip(node[1], ch)))
    if tag == "f":
        return ("f", node[1], tuple(ch))
    if tag == "?":
        return ("?", node[1], *ch)
    return node


def _schedule(prog: Program) -> list[tuple]:
    """Statement order: ('temp', k) / ('def', i) / ('out', name) with dependencies first."""
    defs = dict(prog.defs)
    done_t: set[int] = set()
    done_d: set[int] = set()
    order: list[tuple] = []

    def need(node: tuple) -> None:
        tag = node[0]
        if tag == "t":
            k = node[1]
            if k not in done_t:
                need(prog.temps[k])
                done_t.add(k)
                order.append(("temp", k))
            return
        if tag == "v":
            i = node[1]
            if i in defs and i not in done_d:
                need(defs[i])
                done_d.add(i)
                order.append(("def", i))
            return
        for ch in _children(node):
            need(ch)

    for name, node in prog.outputs:
        need(node)
        order.append(("out", name))
    return order


# -- the one operation counter (DESIGN.md §6) --------------------------------------------------

def node_ops(node: tuple, acc: Counter) -> None:
    tag = node[0]
    if tag == "*":
        acc["mul"] += 1
    elif tag == "k":
        acc["mul"] += 1
    elif tag == "/":
        acc["div"] += 1
    elif tag == "-":
        acc["neg"] += 1
    elif tag == "+":
        terms = node[1]
        acc["add"] += len(terms) - 1
        if terms and terms[0][0] < 0:
            acc["neg"] += 1
    elif tag == "f":
        acc[CALLS.get(node[1], node[1])] += 1
    elif tag == "?":
        # a guarded special case: count the comparison and the general (else) branch
        acc["select"] += 1
        for ch in (node[2], node[3], node[5]):
            if ch[0] != "t":
                node_ops(ch, acc)
        return
    for ch in _children(node):
        if ch[0] not in ("t",):
            node_ops(ch, acc)


def _general_path(prog: Program) -> set[tuple]:
    """The statements ('temp', k) / ('def', i) that the general path needs: those reached
    from the outputs without entering the special-case (``then``) branch of a select."""
    defs = dict(prog.defs)
    seen: set[tuple] = set()

    def walk(node: tuple) -> None:
        tag = node[0]
        if tag == "t" and ("temp", node[1]) not in seen:
            seen.add(("temp", node[1]))
            walk(prog.temps[node[1]])
        elif tag == "v" and node[1] in defs and ("def", node[1]) not in seen:
            seen.add(("def", node[1]))
            walk(defs[node[1]])
        elif tag == "?":
            for ch in (node[2], node[3], node[5]):
                walk(ch)
        else:
            for ch in _children(node):
                walk(ch)

    for _, node in prog.outputs:
        walk(node)
    return seen


def count_ops(prog: Program) -> dict[str, int]:
    """The operations of the general path (DESIGN.md §6): statements needed only by the
    guarded special case of a select (a series near zero, ...) are not counted."""
    acc: Counter = Counter()
    defs = dict(prog.defs)
    general = _general_path(prog)
    for kind, key in prog.schedule:
        if kind == "temp":
            if ("temp", key) in general:
                node_ops(prog.temps[key], acc)
        elif kind == "def":
            if ("def", key) in general:
                node_ops(defs[key], acc)
        else:
            node_ops(dict(prog.outputs)[key], acc)
    out = {k: acc.get(k, 0) for k in ("mul", "add", "neg", "div", "sqrt")}
    for k, v in sorted(acc.items()):
        if k not in out:
            out[k] = v
    return out


def format_ops(ops: dict[str, int]) -> str:
    """'21/18' (mul/add), other nonzero keys after it: '17/8 (2 div, 1 sqrt, 1 cos)'."""
    main = f"{ops.get('mul', 0)}/{ops.get('add', 0)}"
    extra = [f"{v} {k}" for k, v in ops.items() if k not in ("mul", "add") and v]
    return main + (f" ({', '.join(extra)})" if extra else "")


def naive_ops(ctx: Context, result: MV, out_blades: list) -> dict[str, int]:
    """Direct expansion: flat sums of monomials, no CSE."""
    return count_ops(build(ctx, result, out_blades, horner=False, cse=False))


# -- numeric evaluation (tests, candidate checks) -----------------------------------------------

_COMPARE = {"<": lambda a, b: a < b, ">": lambda a, b: a > b}

_NUMERIC_CALLS = {"sqrt": "sqrt", "sin": "sin", "cos": "cos", "acos": "arccos",
                  "atan2": "arctan2", "atan": "arctan", "abs": "abs"}


def evaluate(prog: Program, inputs: dict[str, dict[str, object]]) -> dict[str, object]:
    """Run the program with numpy: inputs[name][blade] -> value; returns {blade: value}."""
    import numpy as np

    ctx = prog.ctx
    env: dict[int, object] = {}
    for i, var in enumerate(ctx.vars):
        if var.input is not None and var.input in inputs:
            env[i] = np.asarray(inputs[var.input][var.blade], dtype=float)
    temps: dict[int, object] = {}
    defs = dict(prog.defs)

    def ev(node: tuple):
        tag = node[0]
        if tag == "v":
            return env[node[1]]
        if tag == "c":
            return float(node[1])
        if tag == "t":
            return temps[node[1]]
        if tag == "*":
            return ev(node[1]) * ev(node[2])
        if tag == "k":
            return float(node[1]) * ev(node[2])
        if tag == "/":
            return ev(node[1]) / ev(node[2])
        if tag == "-":
            return -ev(node[1])
        if tag == "+":
            total = 0.0
            for s, t in node[1]:
                total = total + ev(t) if s > 0 else total - ev(t)
            return total
        if tag == "f":
            return getattr(np, _NUMERIC_CALLS[node[1]])(*[ev(a) for a in node[2]])
        if tag == "?":
            cond = _COMPARE[node[1]](ev(node[2]), ev(node[3]))
            return np.where(cond, ev(node[4]), ev(node[5]))
        raise ValueError(node)

    out = {}
    outputs = dict(prog.outputs)
    with np.errstate(all="ignore"):
        for kind, key in prog.schedule:
            if kind == "temp":
                temps[key] = ev(prog.temps[key])
            elif kind == "def":
                env[key] = ev(defs[key])
            else:
                out[key] = ev(outputs[key])
    return out
