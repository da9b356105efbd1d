"""Optimize stage: a kernel, one expression with typed inputs, compiled to its cheapest
verified program.

``compile_kernel`` derives the expression under several simplifier strategies
(:class:`pgagen.symbolic.multivector.Strategy`), shapes each result both flat and in Horner form, and
keeps the cheapest program.  ``naive`` is the direct expansion (no rewriting, no CSE).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from pgagen import budget
from pgagen.core import ops
from pgagen.optimize import program as prog_mod
from pgagen.optimize.cost import MODEL
from pgagen.core.algebra import Blade
from pgagen.derive.evaluate import Derivation, derive
from pgagen.frontend.expr import FunctionCall, parse, unparse
from pgagen.frontend.names import check_identifier
from pgagen.frontend.spec import KernelSpec  # noqa: F401  (the request; defined there)
from pgagen.core.kinds import kind_blades, smallest_kind
from pgagen.symbolic.multivector import MV, Strategy

STRATEGIES = [
    Strategy(),
    Strategy(commutator=True, materialize=True),
    Strategy(commutator="right", materialize=True),
    Strategy(materialize=True),
    Strategy(reduce=True),
    Strategy(commutator=True, materialize=True, reduce=True),
]

#: (horner, factor) shapings of prog_mod.build tried for every strategy
SHAPINGS = [(False, False), (True, False), ("canonical", False), (True, True),
            ("canonical", True)]

@dataclass
class Kernel:
    """A compiled kernel: the chosen program, its output blades and kind, its counts."""

    spec: KernelSpec
    derivation: Derivation
    program: prog_mod.Program
    out_blades: list[Blade]
    out_kind: str | None
    out_fields: list[Blade]
    ops: dict[str, int]
    naive_ops: dict[str, int]
    strategy: Strategy

    @property
    def warnings(self) -> tuple[str, ...]:
        """The derivation's one-line warnings (pgagen.derive.assumptions)."""
        return self.derivation.warnings

    @property
    def ctx(self):
        """The derivation's context."""
        return self.derivation.ctx


def output_blades(result: MV) -> list[Blade]:
    """The blades the result can be nonzero on, in storage order."""
    alg = result.alg
    return [b for b in alg.storage_order if b.mask in result.terms]


def _reduce_outputs(d: Derivation, horner: bool) -> MV:
    """Per output coefficient, the cheaper of itself and its normal form modulo the ideal."""
    ctx, res = d.ctx, d.result
    if d.reduced_terms is None:                   # one reduction per derivation
        d.reduced_terms = {m: ctx.reduce(p) for m, p in res.terms.items()}
    out = {}
    for m, p in res.terms.items():
        r = d.reduced_terms[m]
        out[m] = r if prog_mod.poly_key(r, horner) < prog_mod.poly_key(p, horner) else p
    return MV(ctx, out)


#: operations whose simplifier rewrites the kernel search tries (the registry's flag)
REWRITABLE = ops.names_where(rewrite=True)


#: expressions with more sandwiches / divisions / closed forms than this are not expanded
#: into one polynomial (it can blow up): every strategy evaluates them as sub-kernels, and
#: "naive" is then the direct evaluation of each operation in its own step
MAX_EXPANDED = 3
#: the operations counted by MAX_EXPANDED: the registry's sub-kernels
_HEAVY = ops.names_where(subkernel=True)


def _funcs(n):
    if isinstance(n, FunctionCall):
        yield n.func
        for a in n.args:
            yield from _funcs(a)


def _heavy(tree) -> bool:
    return sum(f in _HEAVY for f in _funcs(tree)) > MAX_EXPANDED


def _strategies(base: Derivation, heavy: bool) -> list[Strategy]:
    """The strategies that can change this derivation (the others give the same result),
    always with the one ``base`` was derived under (a heavy expression without rewritable
    operations, such as a general ``A * B`` in dim 5 and up, has no other)."""
    rewritable = bool(set(_funcs(base.tree)) & REWRITABLE)
    reducible = bool(base.ctx.normalized)
    return [s for s in STRATEGIES
            if s == base.ctx.strategy or (
                (rewritable or not (s.commutator or s.materialize))
                and (reducible or not s.reduce) and (s.materialize or not heavy))]


#: the builds tried per candidate of a derivation with reciprocals: as derived, and with
#: its quotient pairs cancelled (pgagen.optimize.cancel), which can break shared terms
CANCEL = (False, True)


def _divides(d: Derivation) -> bool:
    return any(v.op == "recip" for v in d.ctx.vars)


def _poly_key(p) -> tuple:
    return tuple(sorted(p.items()))


def _signature(d: Derivation, res: MV) -> tuple:
    """What a program is built from, names aside: the defined variables (op, arguments) and
    the result's coefficients.  Two candidates with one signature give one program up to
    variable names, so one cost: the first is kept, later ones need no build."""
    defs = tuple((v.input, v.blade, v.op, tuple(_poly_key(a) for a in v.args))
                 for v in d.ctx.vars)
    return defs, tuple(sorted((m, _poly_key(p)) for m, p in res.terms.items()))


def compile_kernel(spec: KernelSpec) -> Kernel:
    """Derive under every applicable strategy and keep the cheapest program (README "How kernels
    are made lean")."""
    check_identifier(spec.name, "kernel name", lower=True)      # the one identifier rule
    tree = parse(spec.source or spec.expr)        # errors name the client's columns
    heavy, base = _heavy(tree), None
    if not heavy:
        try:    # an expansion that grows too large is derived with sub-kernels instead
            with budget.expansion_limit():
                base = derive(tree, spec.dim, spec.inputs, spec.assumptions, Strategy(),
                              spec.profile)
        except budget.ExpansionTooLarge:
            heavy = True
    if base is None:
        base = derive(tree, spec.dim, spec.inputs, spec.assumptions,
                      Strategy(materialize=True), spec.profile)
    if not base.result.terms:
        raise ValueError(f"'{spec.expr}' is identically zero in R({spec.dim},0,1): every "
                         "coefficient cancels, so there is no kernel to emit")
    blades = output_blades(base.result)
    naive = prog_mod.naive_ops(base.ctx, base.result, blades)
    best = None
    seen: set = set()                             # candidates already built (same cost)
    for strat in _strategies(base, heavy):
        d = base if strat == base.ctx.strategy else derive(base.tree, spec.dim, spec.inputs,
                                                    spec.assumptions, strat, spec.profile)
        reduced: dict = {}                        # per horner mode (shared by factor on/off)
        for horner, factor in SHAPINGS:
            if horner not in reduced:
                reduced[horner] = _reduce_outputs(d, horner) if strat.reduce else d.result
            res = reduced[horner]
            cand_blades = output_blades(res)
            if not cand_blades:
                continue
            sig = (_signature(d, res), horner, factor)
            if sig in seen:                       # an earlier strategy gave this program
                continue
            seen.add(sig)
            # the output blade list is that of the exact result; a strategy may only drop
            # blades that are zero under the assumptions; quotient pairs cancelled and not
            for cancel in CANCEL if _divides(d) else CANCEL[:1]:
                prog = prog_mod.build(d.ctx, res, blades, horner=horner, factor=factor,
                                      cancel=cancel)
                ops = prog.ops()
                key = MODEL.key(ops)
                if best is None or key < best[0]:
                    best = (key, d, prog, ops, strat)
    _, d, prog, ops, strat = best
    alg = d.ctx.alg
    masks = {b.mask for b in blades}
    kind = smallest_kind(alg, masks)
    fields = kind_blades(alg, kind) if kind else blades
    # the kernel carries the canonical text, however its spec was made (docs/design.md §4)
    spec = replace(spec, expr=unparse(tree), source=spec.source or spec.expr)
    return Kernel(spec, d, prog, blades, kind, fields, ops, naive, strat)
