"""Optimize: a derivative kernel (docs/jacobians.md) compiled to its cheapest program.

``compile_jacobian`` derives F under every strategy of the kernel search
(:data:`pgagen.optimize.kernel.STRATEGIES`), takes the derivative form of each derivation
(:mod:`pgagen.derive.jacobian`), tries the entries as derived, reduced modulo the
normalization ideal where that is cheaper (the Study condition of a normalized motor), and
rewritten in terms of F's own coefficients where they are linear combinations of them
(:mod:`pgagen.optimize.linear`: the left tangent Jacobian of a sandwich), and keeps the
cheapest program by the cost model (docs/design.md §6).  The outputs are the entries
``j<r>_<c>`` (row-major) and, for ``withvalue``, F's coefficients first.  Beside its own
counts the kernel carries the alternatives it is measured against
(:mod:`pgagen.optimize.dual`): forward-mode dual numbers on the value kernel's program and,
for the tangent forms, the chain rule through the matrix form.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from pgagen import budget
from pgagen.core import poly as P
from pgagen.core.algebra import Blade
from pgagen.derive.evaluate import Derivation, derive
from pgagen.derive.jacobian import Jacobian, jacobian
from pgagen.frontend.expr import derivative_form, parse, unparse
from pgagen.frontend.names import check_identifier
from pgagen.frontend.spec import KernelSpec
from pgagen.optimize import dual
from pgagen.optimize import program as prog_mod
from pgagen.optimize.cost import MODEL
from pgagen.optimize.kernel import SHAPINGS, STRATEGIES, Kernel, compile_kernel
from pgagen.optimize.linear import in_terms_of
from pgagen.symbolic.multivector import Strategy


#: the mask of a Jacobian entry's output field (no blade: entries are no coefficients)
ENTRY_MASK = -1


def entry_name(r: int, c: int) -> str:
    """The output name of entry (r, c) of a Jacobian (row-major)."""
    return f"j{r}_{c}"


@dataclass
class JacobianKernel(Kernel):
    """A compiled derivative kernel: ``rows`` (F's output blades), ``cols`` (X's
    coefficients or δ's bivector blades), ``with_value``, the value kernel's ops and the
    counts of the alternatives (``alternatives``: label -> ops)."""

    form: str = "diff"
    wrt: str = ""
    rows: list[str] = field(default_factory=list)
    cols: list[str] = field(default_factory=list)
    with_value: bool = False
    value_ops: dict = field(default_factory=dict)
    alternatives: dict = field(default_factory=dict)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) of the matrix."""
        return len(self.rows), len(self.cols)

    def entry_names(self) -> list[list[str]]:
        """The output names of the entries, row-major."""
        return [[entry_name(r, c) for c in range(len(self.cols))]
                for r in range(len(self.rows))]


@dataclass
class _Search:
    """What every candidate of one derivative kernel shares."""

    spec: KernelSpec
    tree: object
    form: str
    wrt: str
    with_value: bool
    rows: list
    linear: list | None = None


def compile_jacobian(spec: KernelSpec) -> JacobianKernel:
    """The cheapest program of a derivative kernel ``diff(F, X)``, ``dleft(F, M)``,
    ``dright(F, M)`` or ``withvalue(...)`` of one (docs/jacobians.md)."""
    check_identifier(spec.name, "kernel name", lower=True)
    tree = parse(spec.source or spec.expr)
    form, f_tree, wrt, with_value = derivative_form(tree)
    value = compile_kernel(replace(spec, name=spec.name, expr=unparse(f_tree), source=None))
    search = _Search(spec, f_tree, form, wrt, with_value, value.out_blades)
    search.linear = _linear(search)
    d, jac, prog, ops, strat = _cheapest(search, form)
    naive = prog_mod.count_ops(prog_mod.build_named(
        d.ctx, _named(jac, with_value, d.result, jac.entries), horner=False, cse=False))
    alternatives = {"dual": dual.dual_ops(value, jac_directions(value, form, wrt))}
    if form != "diff":
        alternatives["chain"] = _chain_ops(search, value)
    out = replace(spec, expr=unparse(tree), source=spec.source or spec.expr)
    fields = (list(value.out_blades) if with_value else []) + [
        Blade(entry_name(r, c), ENTRY_MASK, 1)
        for r in range(len(value.out_blades)) for c in range(len(jac.cols))]
    # the kernel's tree is the whole derivative form (F's operators are not its own)
    d = replace(d, tree=tree)
    return JacobianKernel(out, d, prog, fields, None, fields, ops, naive, strat, form, wrt,
                          [b.name for b in value.out_blades], jac.cols, with_value, value.ops,
                          alternatives)


#: how many of the best candidates without kernel extraction are tried with it
FACTOR_TRIALS = 4


def _cheapest(search: _Search, form: str, linear: bool = True):
    """(derivation, jacobian, program, ops, strategy) of the cheapest candidate: every
    distinct candidate in the shapings without kernel extraction, then the
    :data:`FACTOR_TRIALS` best also with it (extraction is the slow step)."""
    tried, seen = [], set()
    for strat in STRATEGIES:
        d = derive(search.tree, search.spec.dim, search.spec.inputs, search.spec.assumptions,
                   strat, search.spec.profile)
        jac = jacobian(d, form, search.wrt, search.rows)
        for named in _candidates(jac, search, strat, linear):
            key = _signature(d, named)
            if key in seen:                 # another strategy gave this program already
                continue
            seen.add(key)
            tried += [_built(d, jac, named, strat, horner, factor)
                      for horner, factor in SHAPINGS if not factor]
    tried.sort(key=lambda t: t[0])
    best = {}
    for t in tried:                         # the best shaping of each candidate
        best.setdefault(t[-1], t)
    leaders = sorted(best.values(), key=lambda t: t[0])[:FACTOR_TRIALS]
    tried += [_built(*t[1:3], t[6], t[5], horner, factor)
              for t in leaders for horner, factor in SHAPINGS if factor]
    return min(tried, key=lambda t: t[0])[1:6]


def _built(d: Derivation, jac: Jacobian, named: dict, strat: Strategy, horner, factor: bool):
    """(cost key, derivation, jacobian, program, ops, strategy, candidate, its key) of one
    candidate in one shaping."""
    prog = prog_mod.build_named(d.ctx, named, horner=horner, factor=factor)
    ops = prog.ops()
    return (MODEL.key(ops), d, jac, prog, ops, strat, named, id(named))


def _signature(d: Derivation, named: dict) -> tuple:
    """What a candidate's program is built from: the defined variables and the outputs."""
    defs = tuple((v.input, v.blade, v.op, tuple(tuple(sorted(a.items())) for a in v.args))
                 for v in d.ctx.vars)
    return defs, tuple((k, tuple(sorted(p.items()))) for k, p in named.items())


def jac_directions(value: Kernel, form: str, wrt: str) -> list[dict[int, P.Poly]]:
    """Per column, input variable -> its derivative, in the value kernel's context."""
    return jacobian(value.derivation, "coefficients" if form == "diff" else form, wrt,
                    []).directions


def _linear(search: _Search) -> list | None:
    """The entries as combinations of F's coefficients, found on the expanded derivation
    (reduced modulo the ideal); None where they are not (or the expansion is too large)."""
    try:
        with budget.expansion_limit():
            d = derive(search.tree, search.spec.dim, search.spec.inputs,
                       search.spec.assumptions, Strategy(), search.spec.profile)
    except budget.ExpansionTooLarge:
        return None
    jac = jacobian(d, search.form, search.wrt, search.rows)
    ctx = d.ctx
    values = [ctx.reduce(P.scale(d.result.terms.get(b.mask, {}), b.sign)) for b in search.rows]
    return in_terms_of(values, [[ctx.reduce(p) for p in row] for row in jac.entries])


def _named(jac: Jacobian, with_value: bool, result, entries) -> dict[str, P.Poly]:
    """Output name -> polynomial: F's coefficients first (``withvalue``), then the
    entries row-major."""
    named = {}
    if with_value:
        named.update({b.name: P.scale(result.terms.get(b.mask, {}), b.sign)
                      for b in jac.rows})
    for r, row in enumerate(entries):
        for c, p in enumerate(row):
            named[entry_name(r, c)] = p
    return named


def _candidates(jac: Jacobian, search: _Search, strat: Strategy, linear: bool):
    """The output sets tried for one derivation: as derived; each entry the cheaper of
    itself and its normal form modulo the ideal; in terms of F's coefficients."""
    ctx, result = jac.value.ctx, jac.value.result
    if strat.reduce:
        result = type(result)(ctx, {m: _cheaper(p, ctx.reduce(p))
                                    for m, p in result.terms.items()})
    yield _named(jac, search.with_value, result, jac.entries)
    if ctx.normalized:
        reduced = [[_cheaper(p, ctx.reduce(p)) for p in row] for row in jac.entries]
        yield _named(jac, search.with_value, result, reduced)
    if linear and search.linear is not None:
        yield _in_values(jac, search, result)


def _in_values(jac: Jacobian, search: _Search, result) -> dict[str, P.Poly]:
    """The entries as combinations of F's coefficients, each coefficient one defined
    variable that the value outputs (``withvalue``) are too."""
    ctx = jac.value.ctx
    coef = [ctx.define("poly", P.scale(result.terms.get(b.mask, {}), b.sign), hint="y")
            for b in jac.rows]
    entries = []
    for row in search.linear:
        out_row = []
        for combo in row:
            p: P.Poly = {}
            for k, c in combo.items():
                P.add_into(p, P.const(1) if k is None else coef[k], c)
            out_row.append(p)
        entries.append(out_row)
    named = _named(jac, False, result, entries)
    if search.with_value:
        named = {b.name: coef[k] for k, b in enumerate(jac.rows)} | named
    return named


def _cheaper(p: P.Poly, q: P.Poly) -> P.Poly:
    return q if prog_mod.poly_key(q, True) < prog_mod.poly_key(p, True) else p


def _chain_ops(search: _Search, value: Kernel) -> dict[str, int]:
    """The chain rule through the matrix form: the cheapest coefficient Jacobian of F in
    M's coefficients (with F's value where the kernel returns it), then its product with
    the tangent basis matrix (column i: the coefficients of e_i M or M e_i)."""
    plain = replace(search, form="coefficients", linear=None)
    d, jac, prog, ops, _ = _cheapest(plain, "coefficients", linear=False)
    directions = jacobian(d, search.form, search.wrt, []).directions
    order = [i for i, v in enumerate(d.ctx.vars)
             if v.input == search.wrt and v.blade in jac.cols]
    product = dual.chain_product_ops(jac.entries, directions, order)
    return {k: ops.get(k, 0) + product.get(k, 0) for k in dict.fromkeys([*ops, *product])}


def compile_any(spec: KernelSpec) -> Kernel:
    """A derivative kernel's :func:`compile_jacobian`, any other's
    :func:`pgagen.optimize.kernel.compile_kernel`."""
    if derivative_form(parse(spec.source or spec.expr)) is not None:
        return compile_jacobian(spec)
    return compile_kernel(spec)


def is_derivative(k: Kernel) -> bool:
    """Whether a compiled kernel is a derivative kernel (its outputs are matrix entries,
    which no lane form of a product or sandwich computes)."""
    return isinstance(k, JacobianKernel)


def derivative_of(k: JacobianKernel) -> str:
    """The canonical text of F, the expression a derivative kernel differentiates."""
    return unparse(derivative_form(k.derivation.tree)[1])
