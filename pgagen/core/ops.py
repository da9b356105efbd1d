"""Core stage: THE operation registry (docs/design.md §4, §10): every function of the expression
language with its arity, aliases, operator, how each stage implements it, and its flags.

One table drives the parser's whitelist and operators (:mod:`pgagen.frontend.expr`), the
derivation's dispatch (:mod:`pgagen.derive.evaluate`, :mod:`pgagen.derive.closed`), the
kernel search's sub-kernel and rewrite sets (:mod:`pgagen.optimize.kernel`), the reference
evaluator's dispatch (:mod:`pgagen.reference`), the verifier's "divides by" analysis, the
``pgagen table --product`` choices and the README's function list (a test checks it).

Implementations are named, not imported (this stage imports nothing above it): ``symbolic``
is a function of :mod:`pgagen.symbolic.multivector` (``MV.__add__`` a method of its ``MV``),
or of :mod:`pgagen.derive.closed` where ``derive == "closed"``; ``reference`` is a method of
the reference evaluator's algebra (None: scalar functions it applies itself).
"""

from __future__ import annotations

from dataclasses import dataclass

#: how the derivation evaluates an operation: "direct" (the symbolic function on the
#: evaluated arguments), "closed" (a closed form of pgagen.derive.closed), "scalar" (a
#: scalar function of a scalar), "closed_or_scalar" (sqrt: scalar function of a scalar, else
#: the closed form), "grade", and the simplifier's "divide", "inverse", "sandwich", "proj",
#: "rej"
DERIVE_RULES = ("direct", "closed", "scalar", "closed_or_scalar", "grade", "divide",
                "inverse", "sandwich", "proj", "rej")


@dataclass(frozen=True)
class Op:
    """One operation of the expression language.

    ``arity`` (min, max) arguments; ``operator``: its infix (binary) or prefix (unary) form;
    ``derive``: one of :data:`DERIVE_RULES`; ``symbolic`` / ``reference``: the named
    implementations (see the module docstring); ``subkernel``: evaluated as a sub-kernel
    under ``Strategy(materialize=True)`` and counted as "heavy" by the kernel search;
    ``rewrite``: the kernel search tries its simplifier rewrites; ``divides``: which
    arguments it divides by ("all", "first", "second", "" none: the verifier draws no zero
    or ideal samples for them); ``anti``: available in the antiproduct profile (Lengyel);
    ``table``: a ``pgagen table --product``; ``doc``: the README's one-line meaning."""

    name: str
    arity: tuple[int, int]
    doc: str
    aliases: tuple[str, ...] = ()
    operator: str | None = None
    derive: str = "direct"
    symbolic: str | None = None
    reference: str | None = None
    subkernel: bool = False
    rewrite: bool = False
    divides: str = ""
    anti: bool = True
    table: bool = False


def _op(name: str, arity: int | tuple[int, int], doc: str, **kw) -> Op:
    """An entry whose symbolic and reference implementations carry its own name unless
    given (``symbolic=None`` stays None only for rules that need no function)."""
    if isinstance(arity, int):
        arity = (arity, arity)
    kw.setdefault("symbolic", name)
    kw.setdefault("reference", name)
    return Op(name, arity, doc, **kw)


_DIV = dict(subkernel=True, rewrite=True, anti=False)

#: THE operation registry, in the README's order
OPS: tuple[Op, ...] = (
    _op("gp", 2, "geometric product", operator="*", table=True),
    _op("wedge", 2, "outer product = meet", aliases=("meet",), operator="^", table=True),
    _op("join", 2, "regressive product ⋆⁻¹(⋆a ∧ ⋆b) (eq. 133); Lengyel: the antiwedge",
        aliases=("antiwedge",), operator="&", table=True),
    _op("lc", 2, "left contraction (guided tour §5.4)", aliases=("dot",), operator="|", table=True),
    _op("rc", 2, "right contraction", table=True),
    _op("sp", 2, "scalar product ⟨a b⟩₀"),
    _op("cp", 2, "commutator product (ab − ba)/2 (eq. 64)", table=True),
    _op("antigp", 2, "geometric antiproduct lc(rc a ⟑ rc b) (Lengyel)"),
    _op("add", 2, "sum", operator="+", symbolic="MV.__add__"),
    _op("sub", 2, "difference", operator="-", symbolic="MV.__sub__"),
    _op("neg", 1, "negation", operator="-", symbolic="MV.__neg__"),
    _op("div", 2, "right division a b⁻¹", operator="/", derive="divide", symbolic=None,
        divides="second", **_DIV),
    _op("sandwich", 2, "V X V⁻¹ (even V), V X̂ V⁻¹ (odd V), eq. (76)-(77)", operator=">>",
        derive="sandwich", symbolic=None, divides="first", subkernel=True, rewrite=True),
    _op("reflect", 2, "reflect(p, X): the sandwich of X by p", derive="sandwich",
        symbolic=None, divides="first", subkernel=True, rewrite=True),
    _op("reverse", 1, "reverse ã", operator="~"),
    _op("involute", 1, "grade involution"),
    _op("conjugate", 1, "Clifford conjugate"),
    _op("hodge", 1, "Hodge dual ⋆ (eq. 125); Lengyel: right complement", table=True),
    _op("unhodge", 1, "inverse dual ⋆⁻¹ (eq. 132); Lengyel: left complement"),
    _op("inverse", 1, "exact inverse, A A⁻¹ = 1", derive="inverse", symbolic=None,
        divides="all", **_DIV),
    _op("norm", 1, "norm √⟨A Ã⟩₀ (eq. 42); Lengyel: the weight norm", aliases=("weight_norm",)),
    _op("vnorm", 1, "vanishing norm ‖⋆A‖ (eq. 44); Lengyel: the bulk norm",
        aliases=("bulk_norm",)),
    _op("normalize", 1, "A / ‖A‖ (versors: the exact normalization)", divides="all",
        subkernel=True),
    _op("grade", 2, "grade(x, k): the grade-k part", derive="grade"),
    _op("proj", 2, "proj(X, A) = (X·A)/A; Table 2 where grade X > grade A", derive="proj",
        symbolic=None, divides="second", **_DIV),
    _op("rej", 2, "rej(X, A) = (X∧A)/A", derive="rej", symbolic=None, divides="second",
        **_DIV),
    _op("exp", 1, "exp(B) of a bivector (closed form, d ≤ 4)", derive="closed",
        subkernel=True, anti=False),
    _op("log", 1, "log(M) of a normalized motor (closed form, d ≤ 4)", derive="closed",
        divides="all", subkernel=True, anti=False),
    _op("sqrt", 1, "sqrt(M) of a normalized motor (closed form, d ≤ 4); √ of a scalar",
        derive="closed_or_scalar", divides="all", subkernel=True, anti=False),
    _op("pow", 2, "pow(M, t) = exp(t log M)", derive="closed", symbolic="pow_",
        subkernel=True, anti=False),
    _op("split", (1, 2), "split(B, 0 or 1): Euclidean and vanishing line of eq. (71); "
        "in 4D the commuting simple parts, larger angle first",
        derive="closed", subkernel=True, anti=False),
    _op("cos", 1, "cosine of a scalar", derive="scalar", symbolic=None, reference=None),
    _op("sin", 1, "sine of a scalar", derive="scalar", symbolic=None, reference=None),
)

#: canonical name -> entry
BY_NAME: dict[str, Op] = {op.name: op for op in OPS}
#: alias -> canonical name
ALIASES: dict[str, str] = {a: op.name for op in OPS for a in op.aliases}


def lookup(name: str) -> Op | None:
    """The entry of a function name or alias (None if the language has no such function)."""
    return BY_NAME.get(ALIASES.get(name, name))


def names_where(**flags) -> frozenset[str]:
    """The canonical names of the entries whose fields equal ``flags``, e.g.
    ``names_where(subkernel=True)``."""
    return frozenset(op.name for op in OPS
                     if all(getattr(op, k) == v for k, v in flags.items()))


def operators(arity: int) -> dict[str, str]:
    """Operator symbol -> canonical name, of the binary (2) or unary (1) operators."""
    return {op.operator: op.name for op in OPS
            if op.operator is not None and op.arity == (arity, arity)}


def table_products() -> tuple[str, ...]:
    """The products ``pgagen table --product`` can print, in registry order."""
    return tuple(op.name for op in OPS if op.table)
