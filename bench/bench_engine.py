"""Warm-process timings of the symbolic engine (a script, not a test).

    python bench/bench_engine.py [--reps N]

Each case is run once to warm the process (imports, caches, sympy's Gröbner machinery), then
timed N times with time.perf_counter; the table shows the median and the best run against
the target.  Cases:

* symbolic geometric product of two general multivectors (derive "A * B" with
  A, B : multivector) in d = 3, 6, 8 — targets 50 ms, 5 s, 60 s;
* the normalized motor on a unit point, derive "M >> P" in 3D with M:normalized, P:unit and
  Strategy(commutator=True, materialize=True) — target 20 ms.

Program building (CSE) and operation counts are shown for information where cheap, with the
published anchors (guided tour §10.1: 192/176; docs/design.md §6: 21/18).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pgagen.optimize import program as program  # noqa: E402
from pgagen.derive.evaluate import derive  # noqa: E402
from pgagen.core.kinds import kind_blades  # noqa: E402
from pgagen.symbolic.multivector import Strategy  # noqa: E402


def timed(fn, reps: int) -> tuple[float, float, object]:
    out = fn()                                   # warm-up
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), min(times), out


def fmt(seconds: float) -> str:
    return f"{seconds * 1e3:9.2f} ms" if seconds < 1 else f"{seconds:9.3f} s "


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args(argv)

    rows = []
    gp_in = [("A", "multivector"), ("B", "multivector")]
    for d, target in ((3, 0.050), (6, 5.0), (8, 60.0)):
        reps = args.reps if d < 8 else max(1, min(args.reps, 3))
        med, best, dv = timed(lambda: derive("A * B", d, gp_in), reps)
        info = f"{sum(len(p) for p in dv.result.terms.values())} monomials"
        if d == 3:
            prog = program.build(dv.ctx, dv.result, dv.ctx.alg.storage_order)
            ops = program.count_ops(prog)
            info += f"; program {ops['mul']} mul / {ops['add']} add (seed: 192/176)"
        rows.append((f"gp multivector*multivector  d={d}", target, med, best, reps, info))

    strat = Strategy(commutator=True, materialize=True)
    mp_in = [("M", "motor"), ("P", "point")]
    mp_as = [("M", "normalized"), ("P", "unit")]
    med, best, dv = timed(lambda: derive("M >> P", 3, mp_in, mp_as, strat), args.reps)
    prog = program.build(dv.ctx, dv.result, kind_blades(dv.ctx.alg, "point"))
    ops = program.count_ops(prog)
    rows.append(("M >> P (3D, normalized, unit)", 0.020, med, best, args.reps,
                 f"commutator+materialize; program {ops['mul']} mul / {ops['add']} add "
                 "(anchor 21/18)"))

    head = f"{'case':<34} {'target':>10} {'median':>12} {'best':>12} {'reps':>4}  ok  info"
    print(head)
    print("-" * len(head))
    failed = 0
    for name, target, med, best, reps, info in rows:
        ok = med <= target
        failed += not ok
        print(f"{name:<34} {fmt(target):>10} {fmt(med):>12} {fmt(best):>12} {reps:>4}  "
              f"{'yes' if ok else 'NO '} {info}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
