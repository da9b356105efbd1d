"""Emit target Rust's fold form (docs/design.md §11): ``<k>_fold_simd(a, b: &[B]) -> A`` =
a b[0] b[1] ... b[n-1], the chain m = m b[i] for a product of two versors with the 8-lane
program of :mod:`pgagen.emit.forms.simd_wide` (as C's ``<k>_fold_simd``).

The running product is an array of 8 lanes in its struct's field order across the steps;
each step negates it once (``map``), builds the signed shuffles as array literals of its
lanes and of −m (zeros where a term has none), and sums the terms lane by lane in a loop
of fixed width, each product added as one fused multiply-add (the Rust lane printer with
its lane index, ``RustLanePrinter(lane=...)``) — stable Rust, no intrinsics: LLVM turns the
literals into vector shuffles and the loop into vector multiply-adds.
"""

from __future__ import annotations

from pgagen.emit import lanes as L
from pgagen.emit.abi import ABI, ParamNames, field_name, kernel_out_key
from pgagen.emit.forms import simd_wide as W
from pgagen.emit.manifest import form_doc
from pgagen.frontend.names import symbol
from pgagen.optimize.kernel import Kernel

#: the lane index of the per-lane sum
LANE = "j"


def _pick(shufs: dict, x: str, y: str, i: int, zero: str) -> str:
    """Lane i of the two sources (x, y) of a shuffle, through a source that is itself a
    shuffle (``shufs``) down to a lane of m (``_m<i>``), of −m (``_n<i>``) or the zero
    literal (names, not indices: no integer literal in the Rust text)."""
    src, lane = (x, i) if i < W.WIDE else (y, i - W.WIDE)
    if src in shufs:
        return _pick(shufs, shufs[src].x, shufs[src].y, shufs[src].idx[lane], zero)
    if src == W.ZERO:
        return zero
    return f"_m{lane}" if src == W.OPERAND else f"_n{lane}"


def _lanes(prefix: str) -> str:
    """``[<prefix>0, ..., <prefix>7]``: an array's lanes destructured by name."""
    return f"[{', '.join(f'{prefix}{i}' for i in range(W.WIDE))}]"


def fold_form(k: Kernel, abi: ABI, rust_scalar: str, printer) -> dict | None:
    """The template row of ``<k>_fold_simd`` (None where the 8-lane program does not apply
    or the result is not of the first operand's kind); ``printer`` prints lane :data:`LANE`
    of the sum (the Rust lane printer, its helpers collected on it)."""
    if not W.applies(k):
        return None
    a, b = list(k.ctx.inputs.values())
    prog = W.wide_program(k, "_b") if a.kind == b.kind else None
    if prog is None:
        return None
    names = ParamNames.rust([a, b]).params
    zero = f"0.0_{rust_scalar}"
    shufs = {n: x for n, x in prog.binds if isinstance(x, L.Shuf)}
    lets = [(n, f"[{', '.join(_pick(shufs, x.x, x.y, i, zero) for i in x.idx)}]")
            for n, x in prog.binds if isinstance(x, L.Shuf)]
    sum_text = printer.expr(prog.result)
    lets = [f"let {n} = {e};" for n, e in L.live(lets, sum_text)]
    lanes = [f"let {_lanes('_m')} = {W.OPERAND};"]
    if any(isinstance(x, W.Negated) for _, x in prog.binds):
        lanes.append(f"let {_lanes('_n')} = {W.OPERAND}.map(|v| -v);")
    lets = lanes + lets
    ops = prog.counts()
    return {"name": symbol("rust", f"{k.spec.name}_fold_simd"), "kernel": k.spec.name,
            "a": names[a.name], "b": names[b.name], "a_type": abi.rust(a.kind),
            "b_type": abi.rust(b.kind), "out": abi.rust(kernel_out_key(k)),
            "operand": W.OPERAND, "lanes": W.WIDE, "zero": zero, "lane": LANE,
            "load": [f"{names[a.name]}.{field_name(f)}" for f in a.fields],
            "result": _lanes("_r"),
            "fields": [f"{field_name(f)}: _r{i}" for i, f in enumerate(a.fields)],
            "lets": lets, "sum": sum_text, "helpers": printer.helpers,
            **form_doc(f"{k.spec.name}_fold_simd",
                       f"{names[a.name]} {names[b.name]}[0] ... {names[b.name]}[n-1], the chain "
                       f"m = m {names[b.name]}[i] on 8 lanes: per step {ops['mul']} multiplies, "
                       f"{ops['add']} adds, {ops['neg']} negation, {ops['perm']} signed "
                       f"shuffles")}


def fold_forms(env, kernels: list[Kernel], abi: ABI, rust_scalar: str, printer
               ) -> tuple[str, list[dict]]:
    """(the Rust text of the fold forms, their template rows)."""
    rows = [f for k in kernels if (f := fold_form(k, abi, rust_scalar, printer)) is not None]
    if not rows:
        return "", []
    return env.get_template("rust/fold.rs.j2").render(forms=rows), rows
