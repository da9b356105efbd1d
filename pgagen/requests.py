"""The requests stage: the engine calls behind each command, shared by the command line
(:mod:`pgagen.cli`) and the service (:mod:`pgagen.serve`), so both run the same code.

It sits above :mod:`pgagen.build` and below ``serve`` and ``cli``; like them it imports the
lower stages inside its functions, so that ``pgagen --help`` and the light commands start
without sympy.
"""

from __future__ import annotations

from pgagen import budget
from pgagen.core import ops
from pgagen.core.profiles import DEFAULT_PROFILE

#: the products ``pgagen table --product`` knows
PRODUCTS = ops.table_products()


_ARITH = {OverflowError: "number out of range", ZeroDivisionError: "division by zero",
          RecursionError: "expression nested too deeply", MemoryError: "out of memory"}


def one_line(text: str) -> str:
    """``text`` as one printable line: a newline, control, format (bidirectional) or other
    invisible character a client sent is shown as its Python escape (``\\n``, ``\\u202e``)."""
    return "".join(ch if ch.isprintable() else ascii(ch)[1:-1] for ch in text)


def error_message(err: BaseException) -> str:
    """The one-line message of an error (an ExprError names its column)."""
    from pgagen.frontend.expr import ExprError

    if isinstance(err, ExprError) and err.pos:
        return one_line(f"{err.message} (at column {err.pos})")
    msg = one_line(str(err).splitlines()[0]) if str(err) else type(err).__name__
    for kind, what in _ARITH.items():
        if isinstance(err, kind):
            return f"{what}: {msg}"
    return msg


# -- table -------------------------------------------------------------------------------------

def _cell(alg, mv) -> str:
    if not mv.terms:
        return "0"
    (mask, p), = mv.terms.items()
    from pgagen.core import poly as P

    c = P.const_value(p) * alg.by_mask[mask].sign
    name = alg.by_mask[mask].name
    if name == "1":
        return str(c)
    return ("-" if c < 0 else "") + (f"{abs(c)}" if abs(c) != 1 else "") + name


def product_table(dim: int, product: str, profile: str = DEFAULT_PROFILE) -> dict:
    """{"basis", "product", "rows"} with cells written as in guided tour Figure 1."""
    from pgagen.symbolic import multivector as S
    from pgagen.core import poly as P
    from pgagen.core.profiles import algebra

    budget.check_dim(dim)               # before the algebra is built
    alg = algebra(dim, profile)
    ctx = S.Context(alg)
    basis = alg.grade_order

    def blade_mv(b):
        return S.MV(ctx, {b.mask: P.const(b.sign)})

    if product == "hodge":
        rows = [[_cell(alg, S.hodge(blade_mv(b)))] for b in basis]
    else:
        op = getattr(S, ops.BY_NAME[product].symbolic)
        rows = [[_cell(alg, op(blade_mv(a), blade_mv(b))) for b in basis] for a in basis]
    return {"basis": [b.name for b in basis], "product": product, "rows": rows}


# -- derive / count / gen ------------------------------------------------------------------

def kernel_spec(expr: str, dim: int, inputs: list[str], assume: list[str],
                profile: str = DEFAULT_PROFILE, name: str = "kernel"):
    """The KernelSpec of ``EXPR --dim D --in ... --assume ... --profile P``, checked
    cheaply first (dimension, names, kinds, syntax: :func:`pgagen.frontend.spec.kernel_spec`)."""
    from pgagen.frontend.spec import kernel_spec as checked

    return checked(name, expr, dim, inputs, assume, profile)


def compile_request(spec, batch: list[str] | None = None):
    """(kernel, batches): the compiled kernel and, with ``batch`` (per-element input names,
    [] for the default), its setup/apply split as the one-element list ``render_library``
    takes."""
    from pgagen.optimize.jacobian import compile_any

    if batch is None:
        return compile_any(spec), []
    from pgagen.optimize.batch import compile_batch

    bk = compile_batch(spec, batch or None)
    return bk.kernel, [bk]


def count_table(kernel, batches=()) -> dict:
    """What ``pgagen count --format json`` prints (with a batch split: setup, per_element)."""
    if batches:
        from pgagen.optimize.batch import batch_counts

        return batch_counts(batches[0])
    # a derivative kernel adds its value kernel and the alternatives (docs/jacobians.md)
    extra = {"value": kernel.value_ops, **kernel.alternatives} \
        if hasattr(kernel, "alternatives") else {}
    return {"naive": kernel.naive_ops, "optimized": kernel.ops, **extra}


def derive_lines(k) -> list[str]:
    """What ``pgagen derive`` prints: a header, then the program one assignment a line."""
    from pgagen.core.kinds import field_name
    from pgagen.emit.targets.python import PythonPrinter

    ctx = k.program.ctx                 # the program's variables (with extracted kernels)
    spec = k.spec

    def ref(i):
        v = ctx.vars[i]
        return f"{v.input}.{field_name(v.blade)}" if v.input else f"d{i}"

    class Plain(PythonPrinter):
        def call(self, name, a):
            return f"{name}({', '.join(a)})"

        def literal(self, q):
            return str(q) if q.denominator == 1 else f"({q})"

    pr = Plain("double", ref, lambda t: f"t{t}")
    return [f"# {spec.expr} in R({spec.dim},0,1) [{spec.profile}]; "
            f"output {k.out_kind or 'custom'}: {', '.join(b.name for b in k.out_blades)}"
            ] + pr.outline(k.program.body)


def gen_files(kernel, batches, langs: list[str], scalar: str = "double",
              prefix: str | None = None) -> dict[str, str]:
    """File name -> text, exactly what ``pgagen gen`` writes (names checked first)."""
    from pgagen.build import library_text

    return library_text([kernel], batches, library_prefix(prefix, kernel.spec.dim), langs, scalar,
                        "gen")


def library_prefix(prefix: str | None, dim: int) -> str:
    """The C/GLSL prefix and file stem (``pga<d>d`` by default), checked as ``--prefix``."""
    from pgagen.frontend import names

    return names.check_prefix(prefix or f"pga{dim}d", "--prefix")
