"""Emit: the linear SIMD form of a sandwich, ``<k>_simd`` for kernels with a batch form
(one motor on many lines / points / planes, called one element at a time).

A normalized versor's sandwich V X Ṽ is linear in X (guided tour eq. (76)-(77)): every output is
Σ_j A_ij(V) X_j + t_i(V).  The batch split (:mod:`pgagen.optimize.batch`) already computes
the A_ij and t_i once per versor (``<k>_setup``); this form lays them out as columns, one
vector per element field with the outputs in struct order (4 or 8 lanes), and computes

    r = t + X_0 · column_0 + X_1 · column_1 + ...

as a chain of vector multiply-adds (X_j broadcast from its field: a load, no shuffle).  The
setup and the columns depend only on V, so when the kernel is called in a loop with a
constant V the compiler hoists them out of it (loop-invariant code motion), and each call
costs one vector multiply-add per element field: 6 for a line on 8 lanes, 3 for a point.
A single call costs the setup besides (its ops are in the comment).
"""

from __future__ import annotations

from pgagen.core import poly as P
from pgagen.emit.abi import ParamNames, field_name, kernel_out_key
from pgagen.emit.manifest import form_doc
from pgagen.emit.targets.rust import RustPrinter
from pgagen.frontend.names import symbol
from pgagen.optimize import ir

MAX_LANES = 8
#: one lane step of the Rust form, *r + x * k (variables 0, 1, 2)
_STEP = ir.Sum(((1, ir.Var(0)), (1, ir.Mul(ir.Var(1), ir.Var(2)))))


def lanes_for(n: int) -> int | None:
    """The vector width holding n output fields (4 or 8 lanes; None past 8)."""
    return 4 if n <= 4 else MAX_LANES if n <= MAX_LANES else None


def columns(bk) -> tuple[list[str], dict[str | None, list[tuple[int, str | int]]]] | None:
    """(output fields, {element field or None for the constant: [(output lane, term)]}),
    a term a setup field (``"-c3"`` with its sign) or an integer constant; None when an
    output is not linear in the single element input."""
    if len(bk.element) != 1:
        return None
    actx, elem = bk.apply_ctx, bk.element[0]
    outs = [b.name for b in bk.kernel.out_fields]
    cols: dict[str | None, list[tuple[int, str | int]]] = {}
    for lane, out in enumerate(outs):
        for m, c in bk.apply_polys.get(out, {}).items():
            ex = P.monomial_exponents(m)
            if c != int(c) or any(e != 1 for e in ex.values()):
                return None
            setup = [actx.vars[i].blade for i in ex if actx.vars[i].input == "S"]
            xs = [actx.vars[i].blade for i in ex if actx.vars[i].input == elem]
            if len(setup) > 1 or len(xs) > 1 or len(setup) + len(xs) != len(ex):
                return None
            if setup:
                term: str | int = ("-" if c < 0 else "") + setup[0]
                if abs(c) != 1:
                    return None
            else:
                term = int(c)
            cols.setdefault(xs[0] if xs else None, []).append((lane, term))
    return outs, cols


def grid(bk, lane, zero: str, place=None):
    """(output fields, the element input, lanes, [(element field or None for the constant
    column, the column's lanes printed by ``lane``, ``zero`` elsewhere)]) in the order the
    sums take them; None where the linear form does not apply.  The outputs are in struct
    order on 4 or 8 lanes, or where ``place(outputs)`` -> (lane of each output, lanes) puts
    them (GLSL: the vec4 blocks of :func:`pgagen.emit.lanes.layout`)."""
    got = columns(bk)
    if got is None:
        return None
    outs, cols = got
    width = lanes_for(len(outs))
    if width is None or not cols:
        return None
    at = list(range(len(outs)))
    if place is not None:
        at, width = place(outs)
    elem = bk.setup_ctx.inputs[bk.element[0]]
    rows = []
    for f in (o for o in [None, *elem.fields] if o in cols):
        vals = [zero] * width
        for ln, term in cols[f]:
            vals[at[ln]] = lane(term)
        rows.append((f, vals))
    return outs, elem, width, rows


def setup_field(term: str, struct: str) -> str:
    """A setup field as C/Rust/GLSL text: ``S.c3``, or ``-S.c3`` for the term "-c3"."""
    return f"-{struct}.{field_name(term[1:])}" if term.startswith("-") else \
        f"{struct}.{field_name(term)}"


def linear_body(bk, prefix: str, vtype: str, scalar: str, setup_args: str, c_out: str
                ) -> tuple[list[str], int] | None:
    """(the statements of ``<k>_simd`` in the linear form, its vector multiply-adds per
    call), None where it does not apply."""
    got = grid(bk, lambda t: _c_lane(t, scalar), "0")
    if got is None:
        return None
    outs, elem, _, rows = got
    lines = [f"const {prefix}_{bk.name}_coefs S = {prefix}_{bk.name}_setup({setup_args});"]
    terms = []
    for n, (f, vals) in enumerate(rows):
        lines.append(f"const {vtype} _k{n} = ({vtype}){{{', '.join(vals)}}};")
        terms.append(f"_k{n}" if f is None else f"{elem.name}.{field_name(f)} * _k{n}")
    # left to right: a chain of multiply-adds, the fewest vector operations per call
    lines.append(f"const {vtype} _v = {' + '.join(terms)};")
    lines.append(f"{c_out} r;")
    lines += [f"r.{field_name(o)} = _v[{i}];" for i, o in enumerate(outs)]
    lines.append("return r;")
    return lines, sum(f is not None for f, _ in rows)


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
    # each step *r + x * k through the Rust printer: its fused multiply-add (_fma)
    helpers: set[str] = set()
    rest = []
    for j, x in enumerate(xs[1:], 1):
        printer = RustPrinter(abi.scalar, ["*r", x, "k"].__getitem__, str)
        rest.append({"col": j, "x": x, "step": printer.expr(_STEP)})
        helpers |= printer.helpers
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


def batch_form(bk, abi, prefix: str, scalar: str) -> dict | None:
    """``<k>_batch_simd(V, X[], out[], n)``: the AoS batch of a sandwich whose element and
    result are 4 fields (points, planes, directions), two elements per 8-lane vector: one
    load of two structs, each field broadcast within its half (an in-lane shuffle), one
    multiply-add per field, one store of two results; an odd last element takes ``<k>_simd``.
    The row for the template, or None where it does not apply."""
    got = grid(bk, lambda t: _c_lane(t, scalar), "0")
    if got is None:
        return None
    outs, elem, width, rows = got
    k = bk.kernel
    etype, otype = abi.type_of(elem.kind), abi.type_of(kernel_out_key(k))
    if width != 4 or len(etype.fields) != 4 or [field_name(o) for o in outs] != otype.fields:
        return None
    v8, shuf, restrict = f"{prefix}_v8", f"{prefix.upper()}_SHUFFLE8", f"{prefix.upper()}_RESTRICT"
    x = elem.name
    setup = [i for i in k.ctx.inputs.values() if i.name != x]
    pre = [f"const {prefix}_{bk.name}_coefs S = {prefix}_{bk.name}_setup("
           f"{', '.join(bk.setup_inputs)});"]
    loop = [f"{v8} _x;", f"memcpy(&_x, &{x}[i], sizeof _x);"]
    terms = []
    for n, (f, vals) in enumerate(rows):
        pre.append(f"const {v8} _k{n} = ({v8}){{{', '.join(vals + vals)}}};")
        if f is None:
            terms.append(f"_k{n}")
            continue
        j = etype.fields.index(field_name(f))     # the field's lane in each half
        loop.append(f"const {v8} _x{n} = {shuf}(_x, _x, {', '.join([str(j)] * 4)}, "
                    f"{', '.join([str(4 + j)] * 4)});")
        terms.append(f"_x{n} * _k{n}")
    loop += [f"const {v8} _v = {' + '.join(terms)};", "memcpy(&out[i], &_v, sizeof _v);"]
    tail = ", ".join(f"{x}[i]" if i.name == x else i.name for i in k.ctx.inputs.values())
    return {"name": k.spec.name, "c_name": f"{prefix}_{k.spec.name}_batch_simd", "c_out": "void",
            "c_params": ", ".join([f"{abi.c(i.kind)} {i.name}" for i in setup]
                                  + [f"const {abi.c(elem.kind)} *{restrict} {x}",
                                     f"{abi.c(kernel_out_key(k))} *{restrict} out", "size_t n"]),
            "fallback": f"{prefix}_{k.spec.name}_batch("
                        f"{', '.join([i.name for i in setup] + [x, 'out', 'n'])});",
            **form_doc(f"{k.spec.name}_batch_simd",
                       f"{k.spec.expr} on arrays of {x}, two elements per 8-lane vector: "
                       f"columns from {prefix}_{k.spec.name}_setup once, then "
                       f"{len(terms) - (rows[0][0] is None)} vector multiply-adds per two "
                       "elements"),
            "body": pre + ["size_t i;", "for (i = 0; i + 2 <= n; i += 2) {"]
            + [f"    {ln}" for ln in loop]
            + ["}", f"for (; i < n; ++i) out[i] = {prefix}_{k.spec.name}_simd({tail});"]}


def _c_lane(term: str | int, scalar: str) -> str:
    if isinstance(term, int):
        return str(term) if term in (0, 1, -1) else f"({scalar}){term}"
    return setup_field(term, "S")
