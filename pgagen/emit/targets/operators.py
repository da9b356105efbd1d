"""Emit: operator and method rows of the C++ and Rust types — which kernel each operator
(``*`` gp, ``^`` meet, ``&`` join, ``|`` lc, ``>>`` sandwich, ``!`` Hodge dual) and each Rust
method (``Point::from_coords``, ``m.on_unit_point(p)``) calls.
"""

from __future__ import annotations

from pgagen.emit.abi import ABI, ParamNames, kernel_out_key
from pgagen.frontend.expr import FunctionCall
from pgagen.frontend.names import symbol
from pgagen.optimize.kernel import Kernel


#: binary operators of the C++ and Rust types: (C++ operator, Rust trait, method, op name)
OPERATORS = [("*", "Mul", "mul", "gp"), ("^", "BitXor", "bitxor", "wedge"),
             ("&", "BitAnd", "bitand", "join"), ("|", "BitOr", "bitor", "lc")]


def operator_rows(kernels: list[Kernel], abi: ABI) -> list[dict]:
    """Operators over kernels whose expression is exactly one binary product of its two
    inputs (``A * B`` …) or a sandwich ``M >> X`` (C++ ``M(X)``); per operator and operand
    types the kernel with the fewest assumptions wins, the first among equals (so ``M >> P``
    is the sandwich that reads the point's weight, not the unit-point one)."""
    ops = {"gp": "*", "wedge": "^", "join": "&", "lc": "|", "sandwich": "()"}
    traits = {o[3]: o for o in OPERATORS}
    chosen: dict[tuple, tuple[Kernel, list]] = {}
    for k in kernels:
        tree = k.derivation.tree        # the kernel's parse tree
        ins = list(k.ctx.inputs.values())
        if not (isinstance(tree, FunctionCall) and tree.func in ops and len(ins) == 2
                and [getattr(a, "id", None) for a in tree.args] == [i.name for i in ins]):
            continue
        if any(i.kind == "scalar" for i in ins) or k.spec.assumptions and tree.func != "sandwich":
            continue
        key = (tree.func, abi.c(ins[0].kind), abi.c(ins[1].kind))
        if key not in chosen or len(k.spec.assumptions) < len(chosen[key][0].spec.assumptions):
            chosen[key] = (k, ins)
    rows = []
    for (func, a_c, b_c), (k, ins) in chosen.items():
        trait = traits.get(func)
        rows.append({"op": ops[func], "kernel_c": f"{abi.prefix}_{k.spec.name}",
                     "kernel_rust": symbol("rust", k.spec.name), "a_c": a_c, "b_c": b_c,
                     "a_rust": abi.rust(ins[0].kind), "b_rust": abi.rust(ins[1].kind),
                     "out_c": abi.c(kernel_out_key(k)), "out_rust": abi.rust(kernel_out_key(k)),
                     "trait": trait[1] if trait else None, "method": trait[2] if trait else None})
    return rows


def method_rows(kernels: list[Kernel], abi: ABI) -> list[dict]:
    """Rust impl blocks: per type, constructors ``<type>_from_<x>`` -> ``Type::from_<x>``,
    unary kernels ``<op>_<kind>`` -> ``value.op()``, and kernels named after their first
    input's kind ``<kind>_<rest>`` -> ``value.rest(...)``; the first name per type wins."""
    by_type: dict[str, dict] = {}
    for k in kernels:
        ins = list(k.ctx.inputs.values())
        rn = ParamNames.rust(ins).params
        out_key = kernel_out_key(k)
        name = k.spec.name
        row = None
        if out_key != "scalar" and name.startswith(f"{out_key}_from_"):
            row = {"type": abi.rust(out_key), "name": name[len(out_key) + 1:], "self": False,
                   "params": ", ".join(f"{rn[i.name]}: {abi.rust(i.kind)}" for i in ins),
                   "args": ", ".join(rn[i.name] for i in ins)}
        elif ins and ins[0].kind != "scalar" and name.startswith(f"{ins[0].kind}_") \
                or len(ins) == 1 and ins[0].kind != "scalar" and name.endswith(f"_{ins[0].kind}"):
            first = ins[0]
            method = name[len(first.kind) + 1:] if name.startswith(f"{first.kind}_") \
                else name[:-len(first.kind) - 1]
            row = {"type": abi.rust(first.kind), "name": method, "self": True,
                   "params": ", ".join(f"{rn[i.name]}: {abi.rust(i.kind)}" for i in ins[1:]),
                   "args": ", ".join(["self"] + [rn[i.name] for i in ins[1:]])}
        if row is None or not row["name"]:
            continue
        row.update(kernel=symbol("rust", name), out=abi.rust(out_key))
        block = by_type.setdefault(row["type"], {"type": row["type"], "fns": {}})
        block["fns"].setdefault(row["name"], row)
    return [dict(b, fns=list(b["fns"].values())) for _, b in sorted(by_type.items())]


def unary_rows(kernels: list[Kernel], abi: ABI, op: str) -> list[dict]:
    """Kernels ``<op>(X)`` of one input (the first per input type): Rust Not / C++ ! for the
    Hodge dual."""
    rows, seen = [], set()
    for k in kernels:
        ins = list(k.ctx.inputs.values())
        if len(ins) != 1 or ins[0].kind == "scalar" or k.spec.expr.replace(" ", "") != \
                f"{op}({ins[0].name})":
            continue
        if abi.c(ins[0].kind) in seen:
            continue
        seen.add(abi.c(ins[0].kind))
        rows.append({"kernel_c": f"{abi.prefix}_{k.spec.name}",
                     "kernel_rust": symbol("rust", k.spec.name),
                     "a_c": abi.c(ins[0].kind), "a_rust": abi.rust(ins[0].kind),
                     "out_c": abi.c(kernel_out_key(k)), "out_rust": abi.rust(kernel_out_key(k))})
    return rows
