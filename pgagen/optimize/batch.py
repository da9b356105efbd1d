"""Optimize stage, batch form: a kernel split into a per-versor setup and a per-element
apply.

A kernel's outputs are polynomials in the coefficients of its *element* inputs (by default
the last input, e.g. the points P of ``M >> P``) whose coefficients depend only on the other
inputs (the versor M).  ``setup`` computes those coefficients once — reduced modulo the
normalization ideal and optimized with CSE like any program — and ``apply`` evaluates the
polynomials in the element's coefficients per element.  For a normalized motor on unit
points this is the 3×4 affine map: 9 mul + 9 add per point.

The setup's coefficients are the fields of a struct ``<kernel>_coefs`` (made by
``<kernel>_setup``); equal coefficients share one field, and coefficients that are constants
(0, ±1, ...) are folded into ``apply``.  A field that multiplies exactly one element
coefficient (or the constant 1) in exactly one output is named ``<output>_<input field>``
(``e032_e013``, ``e032_1``: for a motor on a point the 3×4 map by rows, see
:func:`field_names`); any other field is ``c<k>``.
"""

from __future__ import annotations

from dataclasses import dataclass

from pgagen.core import poly as P
from pgagen.core.kinds import field_name
from pgagen.optimize import program as prog_mod
from pgagen.derive.evaluate import derive
from pgagen.frontend.expr import derivative_form, parse
from pgagen.optimize.cost import MODEL
from pgagen.optimize.kernel import Kernel, KernelSpec, compile_kernel
from pgagen.symbolic.multivector import Context, KernelInput, Strategy


class BatchError(ValueError):
    """A batch form that cannot be made (bad element inputs, ...)."""

    pass


@dataclass
class BatchKernel:
    """A kernel split into a per-versor setup and a per-element apply (README "Batch forms")."""

    kernel: Kernel                 # the single-call form
    element: list[str]             # per-element input names
    setup_inputs: list[str]        # per-versor input names
    fields: list[str]              # setup struct fields (see field_names)
    setup: prog_mod.Program        # outputs: the fields
    apply: prog_mod.Program        # inputs: the setup struct "S" and the element inputs
    setup_ctx: Context
    apply_ctx: Context
    apply_polys: dict = None       # output blade -> polynomial over apply_ctx's variables

    @property
    def name(self) -> str:
        """The kernel's name."""
        return self.kernel.spec.name

    @property
    def setup_ops(self) -> dict[str, int]:
        """The op count of the setup program."""
        return self.setup.ops()

    @property
    def apply_ops(self) -> dict[str, int]:
        """The op count of the apply program (per element)."""
        return self.apply.ops()


def _depends(ctx: Context, i: int, element_vars: set[int], memo: dict[int, bool]) -> bool:
    """Does variable i depend on an element input?"""
    if i in memo:
        return memo[i]
    var = ctx.vars[i]
    if var.op is None:
        memo[i] = i in element_vars
    else:
        memo[i] = any(_depends(ctx, j, element_vars, memo)
                      for a in var.args for j in P.variables(a))
    return memo[i]


def field_names(apply_terms: dict[str, list[tuple[int, object]]], n: int,
                blade_of: dict[int, str]) -> list[str]:
    """The setup fields' names: ``<output>_<input field>`` (``<output>_1`` for the constant
    monomial) where field k occurs in exactly one term of one output and that term's monomial
    is one element coefficient or 1; ``c<k>`` otherwise or where that name repeats."""
    uses: dict[int, list[tuple[str, int]]] = {}
    for out, terms in apply_terms.items():
        for em, what in terms:
            if what[0] == "field":
                uses.setdefault(what[1], []).append((out, em))
    names = [f"c{k}" for k in range(n)]
    for k, found in uses.items():
        if len(found) != 1:
            continue
        out, em = found[0]
        if em == 0:
            names[k] = f"{field_name(out)}_1".lower()
            continue
        factors = [(i, (em >> (P.BITS * i)) & P.MASK) for i in blade_of]
        factors = [(i, e) for i, e in factors if e]
        if len(factors) == 1 and factors[0][1] == 1:
            names[k] = f"{field_name(out)}_{field_name(blade_of[factors[0][0]])}".lower()
    counts: dict[str, int] = {}
    for nm in names:
        counts[nm] = counts.get(nm, 0) + 1
    return [nm if counts[nm] == 1 else f"c{k}" for k, nm in enumerate(names)]


def compile_batch(spec: KernelSpec, element: list[str] | None = None,
                  kernel: Kernel | None = None) -> BatchKernel:
    """Split a kernel into a setup on the per-versor inputs and an apply on the ``element``
    inputs (default: the last input); BatchError if it is not separable.

    Long: one pass from the derivation to both programs (separability, the split of every
    output into setup fields times element monomials, the apply context); the typed-IR and
    cost-model rework (OUTPUTS) changes its middle."""
    if derivative_form(parse(spec.source or spec.expr)) is not None:
        raise BatchError("--batch: a derivative kernel has no batch form")
    kernel = kernel or compile_kernel(spec)
    names = [n for n, _ in spec.inputs]
    element = element or names[-1:]
    bad = [e for e in element if e not in names]
    if bad:
        raise BatchError(f"--batch: no input named {', '.join(bad)}")
    setup_inputs = [n for n in names if n not in element]
    if not setup_inputs:
        raise BatchError("--batch needs at least one per-versor (setup) input")
    d = derive(spec.expr, spec.dim, spec.inputs, spec.assumptions, Strategy(), spec.profile)
    ctx = d.ctx
    element_vars = {i for i, v in enumerate(ctx.vars) if v.input in element}
    memo: dict[int, bool] = {}
    for i, v in enumerate(ctx.vars):
        if v.op is not None and _depends(ctx, i, element_vars, memo):
            raise BatchError(f"kernel '{spec.name}' is not separable: a {v.op} depends on "
                             f"the per-element input(s) {', '.join(element)}")
    # split every output polynomial into Σ coefficient(setup vars) · monomial(element vars)
    emask = 0
    for i in element_vars:
        emask |= P.MASK << (P.BITS * i)
    coefs: dict[tuple, int] = {}           # canonical coefficient poly -> field index
    field_polys: list[P.Poly] = []
    apply_terms: dict[str, list[tuple[int, object]]] = {}
    for b in kernel.out_blades:
        p = P.scale(d.result.terms.get(b.mask, {}), b.sign)
        groups: dict[int, P.Poly] = {}
        for m, c in p.items():
            groups.setdefault(m & emask, {})[m & ~emask] = c
        terms = []
        for em, cp in sorted(groups.items(), key=lambda g: (g[0] == 0, g[0])):
            red = ctx.reduce(cp)
            if prog_mod.poly_key(red, True) < prog_mod.poly_key(cp, True):
                cp = red
            if not cp:
                continue
            if P.is_const(cp):
                terms.append((em, ("const", P.const_value(cp))))
                continue
            key = tuple(sorted(cp.items()))
            neg = tuple(sorted(P.scale(cp, -1).items()))
            if key in coefs:
                terms.append((em, ("field", coefs[key], 1)))
            elif neg in coefs:
                terms.append((em, ("field", coefs[neg], -1)))
            else:
                coefs[key] = len(field_polys)
                field_polys.append(cp)
                terms.append((em, ("field", coefs[key], 1)))
        apply_terms[b.name] = terms
    fields = field_names(apply_terms, len(field_polys),
                         {i: ctx.vars[i].blade for i in element_vars})
    setup = min((prog_mod.build_named(ctx, dict(zip(fields, field_polys)), horner=h)
                 for h in (False, True, "canonical")), key=lambda pr: MODEL.key(pr.ops()))
    # the apply program: its own context with the element coefficients and the setup fields
    actx = Context(ctx.alg, reducer=ctx.reducer)
    remap: dict[int, int] = {}
    for name in element:
        inp = ctx.inputs[name]
        actx.inputs[name] = inp
        for i, v in enumerate(ctx.vars):
            if v.input == name:
                remap[i] = actx.new_var(v.name, input=name, blade=v.blade)
    field_vars = [actx.new_var(f"S.{f}", input="S", blade=f) for f in fields]
    actx.inputs = {"S": KernelInput("S", f"{spec.name}_coefs", fields, fields, [])} | actx.inputs
    named: dict[str, P.Poly] = {}
    for bname, terms in apply_terms.items():
        out: P.Poly = {}
        for em, what in terms:
            mono = 0
            for i in element_vars:
                e = (em >> (P.BITS * i)) & P.MASK
                if e:
                    mono += e << (P.BITS * remap[i])
            if what[0] == "const":
                P.add_into(out, {mono: what[1]})
            else:
                _, k, sign = what
                P.add_into(out, {mono + (1 << (P.BITS * field_vars[k])): sign})
        named[bname] = out
    apply = prog_mod.build_named(actx, named)
    return BatchKernel(kernel, element, setup_inputs, fields, setup, apply, ctx, actx, named)


def batch_counts(bk: BatchKernel) -> dict:
    """{"naive", "optimized", "setup", "per_element"} op counts."""
    return {"naive": bk.kernel.naive_ops, "optimized": bk.kernel.ops,
            "setup": bk.setup_ops, "per_element": bk.apply_ops}


def evaluate_batch(bk: BatchKernel, inputs: dict[str, dict[str, object]]) -> dict[str, object]:
    """Run setup then apply numerically (tests)."""
    s = prog_mod.evaluate(bk.setup, {n: inputs[n] for n in bk.setup_inputs})
    return prog_mod.evaluate(bk.apply, {"S": s, **{n: inputs[n] for n in bk.element}})

