"""``pgagen bench``: operation counts against the published targets, and C timings (issue 5).

Two parts, printed as markdown tables (``--format text``) or one JSON object
(``--format json``):

1. **counts** — for every anchor of DESIGN.md §6 (and the batch / 2D / 4D rows of issue 5)
   the kernel is compiled exactly as ``pgagen count`` compiles it, and its naive and optimized
   operation counts are compared with the published target: ``met`` (equal on every counted
   key), ``beaten`` (no key worse, one better) or ``missed`` (one key worse).  A target lists
   only the keys it publishes (e.g. "29 mul"); ``calls`` is the number of transcendental
   calls (sin, cos, atan, acos, …: the seed's acos and our atan are both one call); ``neg``
   and ``select`` are reported but never compared.

2. **timings** — the C kernels of the normalized motor on unit points, single
   (``<p>_motor_point``) and batch (``<p>_motor_point_batch``, setup once + 9 mul 9 add per
   point), are generated with :func:`pgagen.emit.library.render_library` in float and double
   into a temporary folder, and a C program applies one motor to ``--points`` points (array
   of ``<p>_point`` structs) with (a) the single kernel in a loop, (b) the batch kernel and
   (c) a hand-written 3×4 affine loop x' = R x + t on the same arrays, whose R and t are
   built once by applying the single kernel to the origin and the three unit points.  It is
   compiled with ``gcc -O2 -std=c99`` and, when the compiler accepts it, once more with
   ``-march=native``.  Each method runs once to warm up, then ``--reps`` times interleaved
   with the others; the best run gives ns/point and the ratio to the affine loop.  Runs are
   timed with clock_gettime(CLOCK_PROCESS_CPUTIME_ID): the program is single-threaded, and
   CPU time leaves out the time a loaded machine gives other processes (wall-clock best-of-k
   on the 2-core development machine, shared with builds and tests, varied by 2×).  Each
   loop sits in a ``noinline`` function and every output is summed into a checksum after
   each run, so nothing can be optimized away.  The three
   outputs must agree (float 1e-4, double 1e-10, relative to max(1, |x|)), and sampled
   points must match the reference evaluator's M P M̃, otherwise the command fails (exit 1).

``--points 0`` skips the timings.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from pgagen.optimize.cost import format_ops

DEFAULT_POINTS = 1_000_000
DEFAULT_REPS = 15
ARITH = ("mul", "add", "neg", "div", "sqrt", "select")
TOLERANCE = {"float": 1e-4, "double": 1e-10}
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
    source: str = "DESIGN.md §6"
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
        ("M:normalized",), _mo(26, 18), "26/18", source="issue 5"),
    Row("motor_line", "normalized motor on line", "M >> L", 3, ("M:motor", "L:line"),
        ("M:normalized",), _mo(60, 44), "60/44", source="issue 5"),
    Row("motor_motor", "motor ∘ motor", "A * B", 3, ("A:motor", "B:motor"), (),
        _mo(48, 40), "48/40"),
    Row("rotor_rotor", "rotor ∘ rotor", "A * B", 3, ("A:rotor", "B:rotor"), (),
        _mo(16, 12), "16/12"),
    Row("join_unit_points", "unit point ∨ unit point", "P & Q", 3, ("P:point", "Q:point"),
        ("P:unit", "Q:unit"), _mo(6, 6), "6/6"),
    Row("line_through_point", "(L·P)/P", "(L | P) / P", 3, ("L:line", "P:point"), (),
        {"mul": 29}, "29 mul (div apart)", source="seed §10.4"),
    Row("gp_full", "full geometric product", "A * B", 3, ("A:multivector", "B:multivector"),
        (), _mo(192, 176), "192/176", source="seed §10.1"),
    Row("nested_sandwich", "A >> (B >> P), both normalized, unit P", "A >> (B >> P)", 3,
        ("A:motor", "B:motor", "P:point"), ("A:normalized", "B:normalized", "P:unit"),
        None, "≤ 2 × single", source="issue 5", twice="motor_unit_point"),
    Row("exp_bivector", "exp bivector", "exp(B)", 3, ("B:bivector",), (),
        {"mul": 17, "add": 8, "div": 2, "sqrt": 1, "calls": 2},
        "17 mul 8 add 2 div 1 sqrt 1 cos 1 sin"),
    Row("log_motor", "log motor", "log(M)", 3, ("M:motor",), ("M:normalized",),
        {"mul": 14, "add": 5, "div": 1, "sqrt": 1, "calls": 1},
        "14 mul 5 add 1 div 1 acos 1 sqrt"),
    Row("sqrt_motor", "sqrt motor", "sqrt(M)", 3, ("M:motor",), ("M:normalized",),
        _mo(21, 6), "21/6"),
    Row("normalize_motor", "normalize motor", "normalize(M)", 3, ("M:motor",), (),
        _mo(21, 5), "21/5"),
    Row("motor_unit_point_batch", "batch: normalized motor on unit points", "M >> P", 3,
        *MOTOR_UNIT_POINT, _mo(9, 9), "≤ 9/9 per point (3×4 affine)", batch=True,
        source="issue 5", name="motor_point"),
    Row("motor_unit_point_2d", "2D normalized motor on unit point", "M >> P", 2,
        *MOTOR_UNIT_POINT, source="issue 5"),
    Row("motor_unit_point_2d_batch", "2D batch: normalized motor on unit points", "M >> P", 2,
        *MOTOR_UNIT_POINT, _mo(4, 4), "≤ 4/4 per point (2×3 affine)", batch=True,
        source="issue 5"),
    Row("motor_unit_point_4d", "4D normalized motor on unit point", "M >> P", 4,
        *MOTOR_UNIT_POINT, source="issue 5"),
    Row("motor_unit_point_4d_batch", "4D batch: normalized motor on unit points", "M >> P", 4,
        *MOTOR_UNIT_POINT, _mo(16, 16), "≤ 16/16 per point (4×5 affine)", batch=True,
        source="issue 5"),
    Row("motor_line_2d", "2D normalized motor on line", "M >> p", 2, ("M:motor", "p:vector"),
        ("M:normalized",), source="issue 5"),
    Row("motor_hyperplane_4d", "4D normalized motor on hyperplane", "M >> p", 4,
        ("M:motor", "p:vector"), ("M:normalized",), source="issue 5"),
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
    from pgagen.optimize.kernel import compile_kernel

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
            k = singles.get(key) or compile_kernel(_spec(row))
            compiled[row.id], singles[key] = k, k
            counts[row.id] = {"naive": k.naive_ops, "optimized": k.ops}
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
                    "status": status(compared, target)})
    return out, compiled


# -- timings ------------------------------------------------------------------------------------

C_COMMON = r"""#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "pga3df.h"
#include "pga3dd.h"

static volatile double sink;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static unsigned long long rng_state;

static double rnd(void) /* uniform in [-10, 10) */
{
    rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng_state >> 11) * (20.0 / 9007199254740992.0) - 10.0;
}

static double absd(double x) { return x < 0 ? -x : x; }
"""

#: per scalar type: {P} = header prefix, {T} = float|double
C_PER_SCALAR = r"""
/* the hand-written baseline: x' = R x + t, m[i] = (R_i0, R_i1, R_i2, t_i) */
typedef struct { {T} m[3][4]; } {P}_affine;

static {P}_affine {P}_affine_from_motor({P}_motor M)
{
    {P}_affine A;
    {P}_point b, o;
    int j;
    b.e123 = 1; b.e032 = 0; b.e013 = 0; b.e021 = 0;
    o = {P}_motor_point(M, b);
    A.m[0][3] = o.e032; A.m[1][3] = o.e013; A.m[2][3] = o.e021;
    for (j = 0; j < 3; ++j) {
        {P}_point c;
        c.e123 = 1; c.e032 = j == 0; c.e013 = j == 1; c.e021 = j == 2;
        o = {P}_motor_point(M, c);
        A.m[0][j] = o.e032 - A.m[0][3];
        A.m[1][j] = o.e013 - A.m[1][3];
        A.m[2][j] = o.e021 - A.m[2][3];
    }
    return A;
}

__attribute__((noinline)) static void {P}_run_single({P}_motor M, const {P}_point *p,
                                                      {P}_point *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) out[i] = {P}_motor_point(M, p[i]);
}

__attribute__((noinline)) static void {P}_run_batch({P}_motor M, const {P}_point *p,
                                                     {P}_point *out, size_t n)
{
    {P}_motor_point_batch(M, p, out, n);
}

__attribute__((noinline)) static void {P}_run_affine(const {P}_affine *A, const {P}_point *p,
                                                      {P}_point *out, size_t n)
{
    const {T} r00 = A->m[0][0], r01 = A->m[0][1], r02 = A->m[0][2], t0 = A->m[0][3];
    const {T} r10 = A->m[1][0], r11 = A->m[1][1], r12 = A->m[1][2], t1 = A->m[1][3];
    const {T} r20 = A->m[2][0], r21 = A->m[2][1], r22 = A->m[2][2], t2 = A->m[2][3];
    size_t i;
    for (i = 0; i < n; ++i) {
        const {T} x = p[i].e032, y = p[i].e013, z = p[i].e021;
        out[i].e123 = 1;
        out[i].e032 = r00 * x + r01 * y + r02 * z + t0;
        out[i].e013 = r10 * x + r11 * y + r12 * z + t1;
        out[i].e021 = r20 * x + r21 * y + r22 * z + t2;
    }
}

static double {P}_sum(const {P}_point *o, size_t n)
{
    double s = 0;
    size_t i;
    for (i = 0; i < n; ++i) s += (double)o[i].e123 + o[i].e032 + o[i].e013 + o[i].e021;
    return s;
}

static double {P}_diff(const {P}_point *a, const {P}_point *b, size_t n)
{
    double worst = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        const double w[4] = {absd((double)a[i].e123 - b[i].e123),
                             absd((double)a[i].e032 - b[i].e032),
                             absd((double)a[i].e013 - b[i].e013),
                             absd((double)a[i].e021 - b[i].e021)};
        double scale = 1, m = 0;
        int k;
        if (absd(b[i].e032) > scale) scale = absd(b[i].e032);
        if (absd(b[i].e013) > scale) scale = absd(b[i].e013);
        if (absd(b[i].e021) > scale) scale = absd(b[i].e021);
        for (k = 0; k < 4; ++k) if (w[k] > m) m = w[k];
        if (m / scale > worst) worst = m / scale;
    }
    return worst;
}

static int {P}_bench(const char *build, size_t n, int reps, const double mc[8])
{
    {P}_motor M;
    {P}_affine A;
    {P}_point *p = malloc(n * sizeof *p), *os = malloc(n * sizeof *os),
              *ob = malloc(n * sizeof *ob), *oa = malloc(n * sizeof *oa);
    double best[3] = {1e300, 1e300, 1e300}, check[3] = {0, 0, 0};
    size_t i, at[3];
    int r, k;
    if (!p || !os || !ob || !oa) { fprintf(stderr, "out of memory\n"); return 1; }
    M.s = ({T})mc[0]; M.e23 = ({T})mc[1]; M.e31 = ({T})mc[2]; M.e12 = ({T})mc[3];
    M.e01 = ({T})mc[4]; M.e02 = ({T})mc[5]; M.e03 = ({T})mc[6]; M.e0123 = ({T})mc[7];
    rng_state = 12345;
    for (i = 0; i < n; ++i) {
        p[i].e123 = 1; p[i].e032 = ({T})rnd(); p[i].e013 = ({T})rnd(); p[i].e021 = ({T})rnd();
    }
    A = {P}_affine_from_motor(M);
    for (r = -1; r < reps; ++r) {          /* r = -1: warm-up, not timed */
        for (k = 0; k < 3; ++k) {
            {P}_point *o = k == 0 ? os : k == 1 ? ob : oa;
            double t0 = now_ns(), t;
            if (k == 0) {P}_run_single(M, p, os, n);
            else if (k == 1) {P}_run_batch(M, p, ob, n);
            else {P}_run_affine(&A, p, oa, n);
            t = now_ns() - t0;
            check[k] = {P}_sum(o, n);
            sink += check[k];
            if (r >= 0 && t < best[k]) best[k] = t;
        }
    }
    at[0] = 0; at[1] = n / 2; at[2] = n - 1;
    printf("{\"build\": \"%s\", \"scalar\": \"{T}\", \"points\": %lu, \"reps\": %d, "
           "\"ns_per_point\": {\"single\": %.6g, \"batch\": %.6g, \"affine\": %.6g}, "
           "\"checksum\": {\"single\": %.17g, \"batch\": %.17g, \"affine\": %.17g}, "
           "\"max_diff\": {\"single\": %.3g, \"batch\": %.3g}, \"samples\": [",
           build, (unsigned long)n, reps, best[0] / (double)n, best[1] / (double)n,
           best[2] / (double)n, check[0], check[1], check[2], {P}_diff(os, oa, n),
           {P}_diff(ob, oa, n));
    for (k = 0; k < 3; ++k)
        printf("%s[%.17g, %.17g, %.17g, %.17g, %.17g, %.17g]", k ? ", " : "",
               (double)p[at[k]].e032, (double)p[at[k]].e013, (double)p[at[k]].e021,
               (double)os[at[k]].e032, (double)os[at[k]].e013, (double)os[at[k]].e021);
    printf("]}\n");
    free(p); free(os); free(ob); free(oa);
    return 0;
}
"""

C_MAIN = r"""
int main(int argc, char **argv)
{
    double mc[8];
    size_t n;
    int reps, k;
    if (argc != 12) { fprintf(stderr, "usage: bench BUILD N REPS m0 .. m7\n"); return 2; }
    n = (size_t)strtoul(argv[2], NULL, 10);
    reps = atoi(argv[3]);
    for (k = 0; k < 8; ++k) mc[k] = strtod(argv[4 + k], NULL);
    if (pga3df_bench(argv[1], n, reps, mc)) return 1;
    if (pga3dd_bench(argv[1], n, reps, mc)) return 1;
    return (int)(sink != sink);
}
"""

PREFIXES = {"float": "pga3df", "double": "pga3dd"}


def c_program() -> str:
    parts = [C_COMMON]
    for scalar, prefix in PREFIXES.items():
        parts.append(C_PER_SCALAR.replace("{P}", prefix).replace("{T}", scalar))
    return "".join(parts) + C_MAIN


def _motor() -> tuple[list[float], object, object]:
    """A fixed normalized motor exp(B) (reference evaluator) and the reference algebra."""
    import numpy as np

    from pgagen.reference.evaluator import RefAlgebra

    ref = RefAlgebra(3)
    B = ref.from_named({"e23": 0.31, "e31": -0.52, "e12": 0.77,
                        "e01": 1.3, "e02": -0.4, "e03": 0.9})
    M = ref.exp(B)
    names = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    return [float(x) for x in np.asarray(ref.to_named(M, names)).ravel()], M, ref


def _check_samples(res: dict, M, ref) -> float:
    """Largest relative error of the sampled single-kernel outputs against M P M̃."""
    worst = 0.0
    for x, y, z, *got in res["samples"]:
        P = ref.from_named({"e123": 1.0, "e032": x, "e013": y, "e021": z})
        want = [float(v) for v in ref.to_named(ref.sandwich(M, P), ["e032", "e013", "e021"])]
        scale = max(1.0, *map(abs, want))
        worst = max(worst, max(abs(g - w) for g, w in zip(got, want)) / scale)
    return worst


def _compiler(cc: str) -> str:
    try:
        v = subprocess.run([cc, "-dumpfullversion"], capture_output=True, text=True,
                           timeout=30).stdout.strip()
    except OSError:
        v = ""
    return f"{Path(cc).name} {v}".strip()


def run_timings(compiled: dict, points: int = DEFAULT_POINTS, reps: int = DEFAULT_REPS,
                cc: str | None = None) -> dict:
    """Generate the C kernels, build the benchmark with each flag set, run it, check it."""
    from pgagen.emit.library import render_library, write_atomically

    cc = cc or os.environ.get("CC") or "gcc"
    _check_args(points, reps, cc)
    if not points:
        raise ValueError("bench: --points must be positive for the timings")
    bk = compiled["motor_unit_point_batch"]
    mc, M, ref = _motor()
    results, builds = [], []
    with tempfile.TemporaryDirectory(prefix="pgagen-bench-") as tmp:
        tmp = Path(tmp)
        for scalar, prefix in PREFIXES.items():
            files = render_library([bk.kernel], prefix, ["c"], scalar, "bench", [bk])
            write_atomically({f"{prefix}.h": files[f"{prefix}.h"]}, tmp / prefix)
        src = tmp / "bench.c"
        src.write_text(c_program(), encoding="utf-8")
        base = ["-O2", "-std=c99"]
        flag_sets = [base]
        probe = subprocess.run([cc, *base, "-march=native", "-x", "c", "-c", "-o",
                                str(tmp / "probe.o"), "-"], input="int x;\n",
                               capture_output=True, text=True)
        if probe.returncode == 0:
            flag_sets.append(base + ["-march=native"])
        for i, flags in enumerate(flag_sets):
            exe = tmp / f"bench{i}"
            cmd = [cc, *flags, "-I", str(tmp / "pga3df"), "-I", str(tmp / "pga3dd"),
                   "-o", str(exe), str(src)]
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode != 0:
                raise RuntimeError(f"bench: {' '.join(cmd[:len(flags) + 1])} failed: "
                                   + (done.stderr.strip().splitlines() or ["?"])[0])
            label = " ".join(flags)
            builds.append(label)
            run = subprocess.run([str(exe), label, str(points), str(reps),
                                  *(repr(x) for x in mc)],
                                 capture_output=True, text=True, timeout=600)
            if run.returncode != 0:
                raise RuntimeError(f"bench: the benchmark program failed: "
                                   f"{run.stderr.strip() or run.returncode}")
            for line in run.stdout.splitlines():
                res = json.loads(line)
                ns = res["ns_per_point"]
                res["ratio_to_affine"] = {k: ns[k] / ns["affine"] for k in ("single", "batch")}
                res["reference_error"] = _check_samples(res, M, ref)
                tol = TOLERANCE[res["scalar"]]
                res["tolerance"] = tol
                res["agree"] = (max(res["max_diff"].values()) <= tol
                                and res["reference_error"] <= tol)
                results.append(res)
    return {"points": points, "reps": reps, "compiler": _compiler(cc), "builds": builds,
            "motor": mc, "kernel": {"single": "pga3d<f|d>_motor_point",
                                    "batch": "pga3d<f|d>_motor_point_batch",
                                    "per_element": bk.apply_ops, "setup": bk.setup_ops},
            "results": results, "agree": all(r["agree"] for r in results)}


# -- the command --------------------------------------------------------------------------------

def _check_args(points: int, reps: int, cc: str) -> None:
    if points < 0 or reps < 1:
        raise ValueError("bench: --points must be >= 0 and --reps >= 1")
    if points and shutil.which(cc) is None:
        raise RuntimeError(f"bench: C compiler '{cc}' not found (use --points 0 to skip "
                           "the timings)")


def bench(points: int = DEFAULT_POINTS, reps: int = DEFAULT_REPS) -> dict:
    _check_args(points, reps, os.environ.get("CC") or "gcc")   # fail before the slow part
    rows, compiled = count_rows()
    return {"counts": rows,
            "timings": run_timings(compiled, points, reps) if points else None}


def format_text(result: dict) -> str:
    lines = ["Operation counts, mul/add (other operations in parentheses), 3D unless noted; "
             "batch rows compare the per-point cost.", "",
             "| kernel | naive | optimized | published target | status |",
             "|---|---|---|---|---|"]
    for r in result["counts"]:
        opt = ops_text(r["optimized"])
        if r["batch"]:
            opt = f"setup {ops_text(r['setup'])} + {ops_text(r['per_element'])} per point"
        lines.append(f"| {r['kernel']} | {ops_text(r['naive'])} | {opt} | "
                     f"{r['target_text']} | {r['status']} |")
    t = result.get("timings")
    if t:
        lines += ["", f"Timings: one normalized motor on {t['points']} unit points (array of "
                      f"structs), best of {t['reps']} (process CPU time), {t['compiler']}; ns per "
                      "point and ratio to the hand-written 3×4 affine loop.", "",
                  "| flags | scalar | single kernel | batch kernel | 3×4 affine | "
                  "single / affine | batch / affine |",
                  "|---|---|---|---|---|---|---|"]
        for r in t["results"]:
            ns, q = r["ns_per_point"], r["ratio_to_affine"]
            lines.append(f"| `{r['build']}` | {r['scalar']} | {ns['single']:.2f} | "
                         f"{ns['batch']:.2f} | {ns['affine']:.2f} | {q['single']:.2f} | "
                         f"{q['batch']:.2f} |")
        worst = {s: max(max(r["max_diff"].values()) for r in t["results"]
                        if r["scalar"] == s) for s in PREFIXES}
        lines += ["", "outputs agree with the affine loop: " + ", ".join(
            f"{s} max rel. diff {w:.1e}" for s, w in worst.items())
            + ("" if t["agree"] else "  — MISMATCH")]
    return "\n".join(lines)


def main_bench(args) -> int:
    result = bench(args.points, args.reps)
    if args.format == "json":
        print(json.dumps(result, ensure_ascii=False))
    else:
        print(format_text(result))
    t = result["timings"]
    if t and not t["agree"]:
        print("pgagen: error: bench: the single, batch and affine outputs disagree",
              file=sys.stderr)
        return 1
    return 0
