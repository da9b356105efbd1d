"""The summary tables of a `pgagen bench` result (the README's benchmark tables come from it):

    python -m bench.report RESULT.json      # RESULT.json from `pgagen bench --format json`

* per row (float, N = 4096, native flags): the target [klein], C's best form with its ratio,
  ns and spread, C's other forms, Rust's best form and Rust / C (target ≤ 1.15), the status
  (met, or missed by how much) and, for a miss, why (:data:`WHY`, the analysis of the misses
  on this machine class);
* Python against numpy's ``A @ X + t`` (target ≤ 1.1×);
* the best form of every row in the other configurations (10⁶, double, portable flags).
"""

from __future__ import annotations

import json
import sys

RUST_WITHIN = 1.15
PYTHON_WITHIN = 1.1

#: why a row misses its target where it does (shown only for a missed row)
WHY = {
    "motor_motor_chain": "latency-bound: every step is a sum of 4 products per lane of the "
                         "previous step's result, at least 13 cycles with a 4-cycle FMA "
                         "(the fold); a caller's loop over <k>_simd also rebuilds the motor's "
                         "vectors from 8 scalars every step",
    "motor_per_point": "L2 bandwidth: 14 streams (56 bytes) per point against the reference's "
                       "6 streams (24 bytes)",
    "motor_motor": "arithmetic: the SoA loop runs the 48 multiply-adds per pair on 8 lanes "
                   "(3 cycles per pair at 2 FMA per cycle), 24 streams besides",
    "lines_batch": "L2 bandwidth: 12 streams (48 bytes) per line against the reference's 24",
    "lines_single": "front end: 6 broadcast multiply-adds, a lane shuffle and two stores "
                    "(16 + 8 bytes) per line, about 12 fused instructions per call",
    "points_single": "front end: 3 multiply-adds and a store per call plus the loop's own "
                     "instructions; no batch dimension for the compiler to unroll across",
    "points_batch": "within the run's noise of the reference loop",
    "planes_batch": "L2 bandwidth: 8 streams (32 bytes) per plane",
}


def _best(rows: list[dict]) -> dict | None:
    return min(rows, key=lambda r: r["ns"]) if rows else None


def _sel(rows, **kw) -> list[dict]:
    return [r for r in rows if all(r.get(k) == v for k, v in kw.items())]


def _ratio(r: dict) -> str:
    return f"{r['ratio']:.2f} {r['form']}"


def row_table(result: dict, n: int = 4096) -> list[str]:
    """The per-row table at N (float, native flags)."""
    rows = result["rows"]
    lines = ["| row | target [klein] | C, best form (ns, spread) | C, other forms | Rust, best "
             "form | Rust / C | status | why (where missed) |",
             "|---|---|---|---|---|---|---|---|"]
    ref = _best(_sel(rows, row="affine_soa", lang="c", scalar="float", n=n, flags="native"))
    for name in _row_names(rows):
        if name == "affine_soa":
            continue
        cs = _sel(rows, row=name, lang="c", scalar="float", n=n, flags="native")
        c = _best(cs)
        if c is None:
            continue
        rust = _best(_sel(rows, row=name, lang="rust", scalar="float", n=n))
        others = ", ".join(_ratio(r) for r in sorted(cs, key=lambda r: r["ns"]) if r is not c)
        target, klein = c.get("target"), c.get("klein")
        best = min(c["ratio"], rust["ratio"]) if rust else c["ratio"]
        status, why = "reported", ""
        if target is not None:
            status = "met" if best <= target else f"missed by {best / target - 1:.0%}"
            why = "" if best <= target else WHY.get(name, "")
            if best <= target < c["ratio"]:
                status = f"met by Rust (C missed by {c['ratio'] / target - 1:.0%})"
                why = WHY.get(name, "")
        rc = rust["ns"] / c["ns"] if rust else None
        rust_txt = "–" if rc is None else f"{rc:.2f}" + ("" if rc <= RUST_WITHIN else " (> 1.15)")
        lines.append(
            f"| {name} | {'–' if target is None else f'≤ {target} [{klein}]'} | "
            f"{_ratio(c)} ({c['ns']:.3f} ns, {c['spread']:.0%}) | {others or '–'} | "
            f"{_ratio(rust) if rust else '–'} | {rust_txt} | {status} | {why} |")
    if ref is not None:
        lines += ["", f"Reference (ratio 1): the C float SoA affine loop, {ref['ns']:.3f} ns per "
                      f"point (spread {ref['spread']:.0%})."]
    return lines


#: the Python batch forms (the kernel on arrays of fields, form "fields", is not one)
PY_FORMS = (("soa-matmul", "per call: `<k>_batch_soa(M, X, out=)`"),
            ("soa-affine", "prepared: `<k>_batch_soa(<k>_affine(M), X, out=)`"),
            ("numba", "compiled: `<k>_batch_numba(M, X, out=)`"))


def python_table(result: dict) -> list[str]:
    """Python batch forms against numpy's product (the fastest numpy form) of the same
    scalar type and N; the status is the better form's."""
    rows = result["rows"]
    lines = ["| Python row | N | scalar | numpy ns | " + " | ".join(t for _, t in PY_FORMS)
             + " | status |", "|---|---|---|---|" + "---|" * len(PY_FORMS) + "---|"]
    seen = []
    for r in _sel(rows, lang="python"):
        key = (r["row"], r["n"], r["scalar"])
        if key in seen:
            continue
        seen.append(key)
        base = _best(_sel(rows, lang="numpy", scalar=r["scalar"], n=r["n"],
                          row=r.get("numpy_row", r["row"])))
        if base is None:
            continue
        cells, best = [], None
        for form, _ in PY_FORMS:
            f = _best(_sel(rows, lang="python", row=r["row"], n=r["n"], scalar=r["scalar"],
                           form=form))
            if f is None:
                cells.append("–")
                continue
            q = f["ns"] / base["ns"]
            best = q if best is None else min(best, q)
            cells.append(f"{f['ns']:.3f} ({q:.2f}×)")
        if best is None:
            continue
        status = "met" if best <= PYTHON_WITHIN else f"missed by {best / PYTHON_WITHIN - 1:.0%}"
        lines.append(f"| {r['row']} | {r['n']} | {r['scalar']} | {base['ns']:.3f} | "
                     + " | ".join(cells) + f" | {status} |")
    return lines if len(lines) > 2 else []


def config_table(result: dict) -> list[str]:
    """The best C/Rust form of every row in each other configuration measured."""
    rows = result["rows"]
    configs = [("C float 10⁶", dict(lang="c", scalar="float", n=1_000_000, flags="native")),
               ("C double 4096", dict(lang="c", scalar="double", n=4096, flags="native")),
               ("C double 10⁶", dict(lang="c", scalar="double", n=1_000_000, flags="native")),
               ("Rust float 10⁶", dict(lang="rust", scalar="float", n=1_000_000)),
               ("Rust double 4096", dict(lang="rust", scalar="double", n=4096)),
               ("C float 4096, portable flags", dict(lang="c", scalar="float", n=4096,
                                                     flags="portable"))]
    configs = [(t, kw) for t, kw in configs if _sel(rows, **kw)]
    if not configs:
        return []
    lines = ["| row, best form | " + " | ".join(t for t, _ in configs) + " |",
             "|---|" + "---|" * len(configs)]
    for name in _row_names(rows):
        cells = []
        for _, kw in configs:
            b = _best(_sel(rows, row=name, **kw))
            cells.append("–" if b is None or b.get("ratio") is None else _ratio(b))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def _row_names(rows: list[dict]) -> list[str]:
    seen: list[str] = []
    for r in rows:
        if r["lang"] in ("c", "rust") and r["row"] not in seen:
            seen.append(r["row"])
    return seen


def summary(result: dict) -> str:
    """All three tables, markdown."""
    parts = [row_table(result), python_table(result), config_table(result)]
    return "\n\n".join("\n".join(p) for p in parts if p)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m bench.report RESULT.json", file=sys.stderr)
        return 2
    with open(argv[0], encoding="utf-8") as f:
        print(summary(json.load(f)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
