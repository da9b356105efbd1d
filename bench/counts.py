"""Operation counts against the published targets, part of `pgagen bench`.

For every anchor of docs/design.md §6 (with its batch, 2D and 4D rows) the kernel is
compiled exactly as ``pgagen count`` compiles it, and its naive and optimized operation counts
are compared with the published target: ``met`` (equal on every counted key), ``beaten`` (no
key worse, one better) or ``missed`` (one key worse).  A target lists only the keys it
publishes (e.g. "29 mul"); ``calls`` is the number of transcendental calls (sin, cos, atan,
acos, …: the guided tour's acos and our atan are both one call); ``neg`` and ``select`` are reported
but never compared.
"""

from __future__ import annotations

from dataclasses import dataclass

from pgagen.optimize.cost import format_ops

ARITH = ("mul", "add", "neg", "div", "sqrt", "select")
STATUSES = ("met", "beaten", "missed", "reported")


@dataclass(frozen=True)
class Row:
    """One line of the count table: a kernel as `pgagen count` takes it, and its target."""

    id: str
    label: str
    expr: str
    dim: int
    inputs: tuple[str, ...]                  # NAME:KIND, as --in
    assume: tuple[str, ...] = ()             # NAME:normalized|unit, as --assume
    target: dict | None = None               # keys compared; None: no published target
    target_text: str = "–"
    batch: bool = False                      # compare per_element (setup reported)
    source: str = "docs/design.md §6"
    twice: str | None = None                 # target = 2 × this row's optimized counts
    name: str = "kernel"                     # kernel name (the C function for the timings)

    def count_args(self) -> list[str]:
        """The `pgagen count` command line giving this row's numbers."""
        args = ["count", self.expr, "--dim", str(self.dim)]
        for x in self.inputs:
            args += ["--in", x]
        for x in self.assume:
            args += ["--assume", x]
        if self.batch:
            args += ["--batch"]
        return args + ["--format", "json"]


MOTOR_UNIT_POINT = ("M:motor", "P:point"), ("M:normalized", "P:unit")


def _mo(mul: int, add: int) -> dict:
    return {"mul": mul, "add": add}


ROWS: tuple[Row, ...] = (
    Row("motor_unit_point", "normalized motor on unit point", "M >> P", 3,
        *MOTOR_UNIT_POINT, _mo(21, 18), "21/18", name="motor_point"),
    Row("motor_point", "normalized motor on point", "M >> P", 3, ("M:motor", "P:point"),
        ("M:normalized",), _mo(25, 18), "25/18"),
    Row("motor_direction", "normalized motor on direction", "M >> P", 3,
        ("M:motor", "P:direction"), ("M:normalized",), _mo(18, 12), "18/12"),
    Row("motor_plane", "normalized motor on plane", "M >> p", 3, ("M:motor", "p:plane"),
        ("M:normalized",), _mo(26, 18), "26/18"),
    Row("motor_line", "normalized motor on line", "M >> L", 3, ("M:motor", "L:line"),
        ("M:normalized",), _mo(60, 44), "60/44"),
    Row("motor_motor", "motor ∘ motor", "A * B", 3, ("A:motor", "B:motor"), (),
        _mo(48, 40), "48/40"),
    Row("rotor_rotor", "rotor ∘ rotor", "A * B", 3, ("A:rotor", "B:rotor"), (),
        _mo(16, 12), "16/12"),
    Row("join_unit_points", "unit point ∨ unit point", "P & Q", 3, ("P:point", "Q:point"),
        ("P:unit", "Q:unit"), _mo(6, 6), "6/6"),
    Row("line_through_point", "(L·P)/P", "(L | P) / P", 3, ("L:line", "P:point"), (),
        {"mul": 29}, "29 mul (div apart)", source="PGA guided tour §10.4"),
    Row("gp_full", "full geometric product", "A * B", 3, ("A:multivector", "B:multivector"),
        (), _mo(192, 176), "192/176", source="PGA guided tour §10.1"),
    Row("nested_sandwich", "A >> (B >> P), both normalized, unit P", "A >> (B >> P)", 3,
        ("A:motor", "B:motor", "P:point"), ("A:normalized", "B:normalized", "P:unit"),
        None, "≤ 2 × single", twice="motor_unit_point"),
    Row("exp_bivector", "exp bivector", "exp(B)", 3, ("B:bivector",), (),
        {"mul": 17, "add": 8, "div": 2, "sqrt": 1, "calls": 2},
        "17 mul 8 add 2 div 1 sqrt 1 cos 1 sin"),
    Row("log_motor", "log motor", "log(M)", 3, ("M:motor",), ("M:normalized",),
        {"mul": 14, "add": 5, "div": 1, "sqrt": 1, "calls": 1},
        "14 mul 5 add 1 div 1 acos 1 sqrt"),
    Row("sqrt_motor", "sqrt motor", "sqrt(M)", 3, ("M:motor",), ("M:normalized",),
        _mo(21, 6), "21/6"),
    Row("normalize_motor", "normalize motor", "normalize(M)", 3, ("M:motor",), (),
        _mo(21, 10), "21/10 (docs/design.md §6: the published 21/5 counts differently)"),
    Row("motor_unit_point_batch", "batch: normalized motor on unit points", "M >> P", 3,
        *MOTOR_UNIT_POINT, _mo(9, 9), "≤ 9/9 per point (3×4 affine)", batch=True,
        name="motor_point"),
    Row("motor_unit_point_2d", "2D normalized motor on unit point", "M >> P", 2,
        *MOTOR_UNIT_POINT),
    Row("motor_unit_point_2d_batch", "2D batch: normalized motor on unit points", "M >> P", 2,
        *MOTOR_UNIT_POINT, _mo(4, 4), "≤ 4/4 per point (2×3 affine)", batch=True),
    Row("motor_unit_point_4d", "4D normalized motor on unit point", "M >> P", 4,
        *MOTOR_UNIT_POINT),
    Row("motor_unit_point_4d_batch", "4D batch: normalized motor on unit points", "M >> P", 4,
        *MOTOR_UNIT_POINT, _mo(16, 16), "≤ 16/16 per point (4×5 affine)", batch=True),
    Row("motor_line_2d", "2D normalized motor on line", "M >> p", 2, ("M:motor", "p:vector"),
        ("M:normalized",)),
    Row("motor_hyperplane_4d", "4D normalized motor on hyperplane", "M >> p", 4,
        ("M:motor", "p:vector"), ("M:normalized",)),
    # derivative kernels (docs/jacobians.md): their rows also carry the dual-number and
    # chain-rule counts of the same Jacobian
    Row("jacobian_left", "value + left tangent Jacobian of motor on unit point",
        "withvalue(dleft(M >> P, M))", 3, *MOTOR_UNIT_POINT, {"mul": 27}, "≤ 21 + 6 mul",
        source="docs/jacobians.md"),
    Row("jacobian_right", "value + right tangent Jacobian of motor on unit point",
        "withvalue(dright(M >> P, M))", 3, *MOTOR_UNIT_POINT, {"mul": 54}, "≤ 54 mul",
        source="docs/jacobians.md"),
    Row("jacobian_point", "Jacobian of motor on unit point by the point",
        "diff(M >> P, P)", 3, *MOTOR_UNIT_POINT, {"mul": 21}, "≤ 21 mul",
        source="docs/jacobians.md"),
)


# -- counts -------------------------------------------------------------------------------------

def ops_text(ops: dict | None) -> str:
    """'21/18' (mul/add), other nonzero keys after it: '17/8 (2 div, 1 sqrt, 1 cos)'."""
    return format_ops(ops) if ops else "–"


def _value(ops: dict, key: str) -> int:
    if key == "calls":
        return sum(v for k, v in ops.items() if k not in ARITH)
    return ops.get(key, 0)


def status(got: dict, target: dict | None) -> str:
    if target is None:
        return "reported"
    diffs = [_value(got, k) - v for k, v in target.items()]
    if any(d > 0 for d in diffs):
        return "missed"
    return "beaten" if any(d < 0 for d in diffs) else "met"


def _spec(row: Row):
    from pgagen.derive.evaluate import parse_assumptions, parse_inputs
    from pgagen.optimize.kernel import KernelSpec

    return KernelSpec(row.name, row.expr, row.dim, parse_inputs(list(row.inputs)),
                      parse_assumptions(list(row.assume)))


def count_rows(rows=ROWS) -> tuple[list[dict], dict]:
    """(json rows, {row id: compiled kernel or batch kernel}) — the numbers of `pgagen count`."""
    from pgagen.optimize.batch import batch_counts, compile_batch
    from pgagen.optimize.jacobian import compile_any

    compiled: dict[str, object] = {}
    singles: dict[tuple, object] = {}
    counts: dict[str, dict] = {}
    # batch rows first: their single-call kernel serves the matching single row
    for row in sorted(rows, key=lambda r: not r.batch):
        key = (row.expr, row.dim, row.inputs, row.assume, row.name)
        if row.batch:
            bk = compile_batch(_spec(row))
            compiled[row.id], singles[key] = bk, bk.kernel
            counts[row.id] = batch_counts(bk)
        else:
            k = singles.get(key) or compile_any(_spec(row))
            compiled[row.id], singles[key] = k, k
            counts[row.id] = {"naive": k.naive_ops, "optimized": k.ops,
                              **getattr(k, "alternatives", {})}
    out = []
    for row in rows:
        c = counts[row.id]
        target, target_text = row.target, row.target_text
        if row.twice:
            base = counts[row.twice]["optimized"]
            target = {"mul": 2 * base["mul"], "add": 2 * base["add"]}
            target_text = f"≤ 2 × {ops_text(_mo(base['mul'], base['add']))} = " \
                          f"{target['mul']}/{target['add']}"
        compared = c["per_element"] if row.batch else c["optimized"]
        out.append({"id": row.id, "kernel": row.label, "expr": row.expr, "dim": row.dim,
                    "inputs": list(row.inputs), "assume": list(row.assume),
                    "batch": row.batch, "count_args": row.count_args(),
                    "naive": c["naive"], "optimized": c["optimized"],
                    "setup": c.get("setup"), "per_element": c.get("per_element"),
                    "target": target, "target_text": target_text, "source": row.source,
                    "status": status(compared, target),
                    **{alt: c[alt] for alt in ("dual", "chain") if alt in c}})
    return out, compiled


def format_counts(rows: list[dict]) -> str:
    lines = ["Operation counts, mul/add (other operations in parentheses), 3D unless noted; "
             "batch rows compare the per-point cost.", "",
             "| kernel | naive | optimized | published target | status |",
             "|---|---|---|---|---|"]
    for r in rows:
        opt = ops_text(r["optimized"])
        if r["batch"]:
            opt = f"setup {ops_text(r['setup'])} + {ops_text(r['per_element'])} per point"
        if "dual" in r:                     # a derivative kernel against its alternatives
            opt += f" (dual numbers {ops_text(r['dual'])}" + (
                f", chain rule {ops_text(r['chain'])})" if "chain" in r else ")")
        lines.append(f"| {r['kernel']} | {ops_text(r['naive'])} | {opt} | "
                     f"{r['target_text']} | {r['status']} |")
    return "\n".join(lines)
