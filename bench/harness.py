"""`pgagen bench`: what users see, in C, Rust and Python, as ratios to the hand SoA loop.

The kernels are those of the standard library (``generated/pga3d.toml``: motor_on_unit_point
with its batch forms, gp_motor_motor, motor_on_line, motor_on_plane), compiled once and
rendered in float (prefix ``pga3df``) and double (``pga3dd``) into a temporary folder.
Rows, ns per element:

    affine_soa         hand-written 3×4 affine loop x' = R x + t over x[], y[], z[] (restrict):
                       the reference; every ratio is ns / ns of this row in C, float,
                       native flags, same N, same run
    points_batch       one motor on N unit points through the library's batch entry point
    points_single      the single kernel called in a loop
    motor_per_point    a different motor per point
    motor_motor        motor ∘ motor, independent pairs
    motor_motor_chain  m = m · a[i] (a dependent chain)
    lines_batch        one motor on N lines (batch entry point; "aos-loop": the single kernel
                       in a loop where the library has no batch form for the kind)
    lines_single       the single kernel in a loop
    planes_batch       one motor on N planes

Each language runs every row of both scalar types interleaved, REPS times after a warm-up;
``ns`` is the best sample and ``spread`` = median / best − 1 (how much the shared machine
disturbed the row).  ``form`` names the layout measured (``aos`` array of structs, ``soa``
one array per field, ``simd`` explicit vectors), ``flags`` the compiler flags: ``native`` =
``-O3 -march=native -std=gnu99`` (FMA contraction on), ``portable`` = ``-O3 -std=gnu99``
(baseline x86-64), Rust ``-C opt-level=3 -C target-cpu=native``.  Python rows call the
generated module's functions on numpy arrays (``lang: python``) beside numpy's ``A @ X + t``
into preallocated arrays (``lang: numpy``); their target is ``vs_numpy`` (ns over the fastest
numpy form of the same row, scalar and N) ≤ PYTHON_TARGET, not a ratio to the C loop.

``insns``: instructions per element of the row's hot loop, counted from the compiled binary
(bench/insns.py: ``objdump -d``, deterministic), with ``loop_insns`` per iteration and
``loop_elems`` elements per iteration, on every C and Rust row whose loop was found.

``generation``: see bench/generation.py (fresh `pgagen gen` vs the bare imports, warm
per-kernel times, `pgagen build`, and a fresh `pgagen count` per dimension); ``counts``: the
op-count table of bench/counts.py.  ``--quick``: N = 4096 only, the C native build, d ≤ 5,
no build timing: under 60 s.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SPEC = ROOT / "generated" / "pga3d.toml"
KERNELS = ("motor_on_unit_point", "gp_motor_motor", "motor_on_line", "motor_on_plane")
PREFIXES = {"float": "pga3df", "double": "pga3dd"}
C_FLAGS = {"native": ["-O3", "-march=native", "-std=gnu99"],
           "portable": ["-O3", "-std=gnu99"]}
RUST_FLAGS = ["-C", "opt-level=3", "-C", "target-cpu=native", "--edition", "2021"]
ROW_NAMES = ("affine_soa", "points_batch", "points_single", "motor_per_point", "motor_motor",
             "motor_motor_chain", "lines_batch", "lines_single", "planes_batch")
#: targets, ratio to affine_soa at N = 4096 (klein, measured earlier, in brackets)
TARGETS = {"points_batch": (1.1, 2.2), "points_single": (1.5, 1.7),
           "motor_per_point": (1.6, 7.7), "motor_motor": (3.0, 8.4),
           "motor_motor_chain": (9.0, 11.7), "lines_batch": (2.0, 3.6),
           "lines_single": (3.0, 3.3), "planes_batch": (1.5, 3.0)}
#: the largest struct each row walks, in scalars (its element size for the hot loop's stride;
#: a structure-of-arrays form walks one scalar per stream)
ELEMENT_FIELDS = {"affine_soa": 1, "points_batch": 4, "points_single": 4, "motor_per_point": 8,
                  "motor_motor": 8, "motor_motor_chain": 8, "lines_batch": 6, "lines_single": 6,
                  "planes_batch": 4}
SCALAR_BYTES = {"float": 4, "double": 8}
#: Python batch forms ≤ 1.1× numpy's A @ X + t into a preallocated array (vs_numpy)
PYTHON_TARGET = 1.1


# -- kernels ------------------------------------------------------------------------------------

def library_sources(out: Path, langs=("c", "rust", "python")) -> dict:
    """Compile the bench kernels of generated/pga3d.toml once, write them per scalar type."""
    from pgagen.emit.library import render_library, write_atomically
    from pgagen.build import compile_all
    from pgagen.frontend.spec import load_spec
    from pgagen.optimize.batch import compile_batch

    lib = load_spec(SPEC)
    chosen = [(s, True) for s, _ in lib.kernels if s.name in KERNELS]
    kernels, _ = compile_all(chosen, jobs=1)
    batches = [compile_batch(k.spec, lib.batch[k.spec.name], kernel=k)
               for k in kernels if k.spec.name in lib.batch]
    written = {}
    for scalar, prefix in PREFIXES.items():
        files = render_library(kernels, prefix, list(langs), scalar, "bench", batches)
        keep = {f: t for f, t in files.items() if f.startswith(prefix)
                and f.rsplit(".", 1)[-1] in ("h", "rs", "py")}
        write_atomically(keep, out / prefix)
        for f in keep:
            shutil.copy(out / prefix / f, out / f)
        written[scalar] = sorted(keep)
    return written


# -- running ------------------------------------------------------------------------------------

def _parse_rows(stdout: str, lang: str, flags: str) -> list[dict]:
    rows = []
    for line in stdout.splitlines():
        r = json.loads(line)
        ns = r.pop("ns")
        r.update(lang=lang, flags=flags, ns=min(ns),
                 spread=statistics.median(ns) / min(ns) - 1.0 if min(ns) > 0 else 0.0)
        rows.append(r)
    return rows


def _run(cmd: list[str], what: str, timeout: int = 600) -> str:
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        msg = (done.stderr.strip().splitlines() or [str(done.returncode)])[0]
        raise RuntimeError(f"bench: {what} failed: {msg}")
    return done.stdout


def add_insns(exe: Path, rows: list[dict]) -> None:
    """Each row's hot-loop instructions per element (bench/insns.py) from the binary ``exe``
    that ran it: the row names its code by ``symbol`` (C) or ``mark`` (Rust), both removed."""
    from .insns import count

    where, unit = {}, {}
    for k, r in enumerate(rows):
        where[k] = ("symbol", r.pop("symbol")) if "symbol" in r else ("mark", r.pop("mark"))
        fields = 1 if "soa" in r["form"] else ELEMENT_FIELDS[r["row"]]
        unit[k] = fields * SCALAR_BYTES[r["scalar"]]
    for k, loop in count(exe, where, unit).items():
        if loop is not None:
            rows[k].update(insns=round(loop.insns, 2), loop_insns=loop.per_iter,
                           loop_elems=loop.elems)


def c_rows(tmp: Path, ns: list[int], reps: int, flag_sets: list[str], cc: str) -> list[dict]:
    rows = []
    for name in flag_sets:
        exe = tmp / f"bench_c_{name}"
        _run([cc, *C_FLAGS[name], "-I", str(tmp), "-I", str(HERE / "c"), "-o", str(exe),
              str(HERE / "c" / "bench.c"), "-lm"], f"{cc} ({name})")
        for n in ns:
            got = _parse_rows(_run([str(exe), str(n), str(reps)], f"C bench ({name})"), "c", name)
            add_insns(exe, got)
            rows += got
    return rows


def rust_rows(tmp: Path, ns: list[int], reps: int) -> list[dict]:
    rustc = shutil.which("rustc")
    if rustc is None:
        return []
    for f in ("main.rs",):
        shutil.copy(HERE / "rust" / f, tmp / f)
    exe = tmp / "bench_rust"
    _run([rustc, *RUST_FLAGS, "-o", str(exe), str(tmp / "main.rs")], "rustc")
    rows = []
    for n in ns:
        got = _parse_rows(_run([str(exe), str(n), str(reps)], "Rust bench"), "rust", "native")
        add_insns(exe, got)
        rows += got
    return rows


def python_rows(tmp: Path, ns: list[int], reps: int) -> list[dict]:
    from . import py_rows

    return py_rows.run(tmp, ns, reps)


#: rows that compute the same outputs (their "check" values must agree)
SAME = {"affine_soa": "points", "points_batch": "points", "points_single": "points",
        "lines_batch": "lines", "lines_single": "lines"}
TOLERANCE = {"float": 1e-4, "double": 1e-10}
#: a dependent chain of n products accumulates rounding in every step (the forms associate
#: their sums differently): its forms must agree within n times the unit roundoff
CHAIN_EPS = {"float": 6e-8, "double": 1.2e-16}


def _tolerance(r: dict) -> float:
    if r["row"] == "motor_motor_chain":
        return max(TOLERANCE[r["scalar"]], 4 * r["n"] * CHAIN_EPS[r["scalar"]])
    return TOLERANCE[r["scalar"]]


def check_agreement(rows: list[dict]) -> None:
    """Every form of a row (and rows of the same work) gave the same sampled outputs."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        if "check" in r:
            key = (r["lang"], r["flags"], r["scalar"], r["n"], SAME.get(r["row"], r["row"]))
            groups.setdefault(key, []).append(r)
    for key, rs in groups.items():
        ref = rs[0]["check"]
        for r in rs[1:]:
            if abs(r["check"] - ref) > _tolerance(r) * max(1.0, abs(ref)):
                raise RuntimeError(f"bench: {r['lang']} {r['row']} ({r['form']}, {r['scalar']}) "
                                   f"disagrees with {rs[0]['row']} ({rs[0]['form']}): "
                                   f"{r['check']} vs {ref}")


def add_ratios(rows: list[dict]) -> None:
    """``ratio`` to the C affine loop; Python rows also ``vs_numpy`` = ns / ns of the fastest
    numpy form of the same row, scalar and N, and their target is PYTHON_TARGET of that."""
    ref = {r["n"]: r["ns"] for r in rows if r["row"] == "affine_soa" and r["lang"] == "c"
           and r["scalar"] == "float" and r["flags"] == "native"}
    numpy: dict[tuple, float] = {}
    for r in rows:
        if r["lang"] == "numpy":
            key = (r["row"], r["scalar"], r["n"])
            numpy[key] = min(r["ns"], numpy.get(key, r["ns"]))
    for r in rows:
        base = ref.get(r["n"])
        r["ratio"] = r["ns"] / base if base else None
        if r["lang"] in ("python", "numpy"):
            best = numpy.get((r["row"], r["scalar"], r["n"]))
            if r["lang"] == "python" and best:
                r["vs_numpy"] = r["ns"] / best
                r["target"], r["klein"] = PYTHON_TARGET, None
                r["met"] = r["vs_numpy"] <= PYTHON_TARGET
            continue
        t = TARGETS.get(r["row"])
        if t and r["n"] == 4096 and r["ratio"] is not None:
            r["target"], r["klein"] = t
            r["met"] = r["ratio"] <= t[0]


def machine() -> dict:
    try:
        load = os.getloadavg()
    except OSError:
        load = None
    return {"platform": platform.platform(), "cpus": os.cpu_count(), "load": load,
            "python": platform.python_version()}


# -- the command --------------------------------------------------------------------------------

def run(quick: bool = False, reps: int | None = None, langs=("c", "rust", "python"),
        generation: bool = True, counts: bool = True) -> dict:
    cc = os.environ.get("CC") or "gcc"
    if shutil.which(cc) is None:
        raise RuntimeError(f"bench: C compiler '{cc}' not found")
    ns = [4096] if quick else [4096, 1_000_000]
    reps = reps or (7 if quick else 9)
    result = {"machine": machine(), "rows": []}
    with tempfile.TemporaryDirectory(prefix="pgagen-bench-") as tmp:
        tmp = Path(tmp)
        library_sources(tmp)
        rows = c_rows(tmp, ns, reps, ["native"] if quick else ["native", "portable"], cc)
        if "rust" in langs:
            rows += rust_rows(tmp, ns, reps)
        if "python" in langs:
            rows += python_rows(tmp, ns, reps)
    check_agreement(rows)
    add_ratios(rows)
    result["rows"] = rows
    if generation:
        from . import generation as gen

        result["generation"] = gen.run(quick)
    if counts:
        from .counts import count_rows

        result["counts"] = count_rows()[0]
    result["machine"]["load_after"] = machine()["load"]
    return result


def format_text(result: dict) -> str:
    m = result["machine"]
    lines = [f"{m['platform']}, {m['cpus']} CPUs, load {m['load']} -> {m.get('load_after')}",
             "ns per element (best of interleaved reps), insns per element of the hot loop "
             "(objdump), ratio to the C float SoA affine loop",
             "(native flags, same N); spread = median/best - 1; target [klein, measured "
             "earlier] at N = 4096", "",
             "| row | lang | flags | scalar | N | form | ns | insns | ratio | spread | target |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in result["rows"]:
        tgt = ""
        if "vs_numpy" in r:
            tgt = (f"{r['vs_numpy']:.2f}× numpy, ≤ {r['target']}× "
                   f"{'met' if r['met'] else 'MISSED'}")
        elif "target" in r:
            tgt = f"≤ {r['target']} [{r['klein']}] {'met' if r['met'] else 'MISSED'}"
        ratio = f"{r['ratio']:.2f}" if r.get("ratio") is not None else "–"
        insns = f"{r['insns']:g}" if "insns" in r else "–"
        lines.append(f"| {r['row']} | {r['lang']} | {r['flags']} | {r['scalar']} | {r['n']} | "
                     f"{r['form']} | {r['ns']:.3f} | {insns} | {ratio} | {r['spread']:.2f} | "
                     f"{tgt} |")
    from .report import summary

    lines += ["", "Summary (float, N = 4096 unless the table says; bench/report.py):", "",
              summary(result)]
    if result.get("generation"):
        from .generation import format_text as generation_text

        lines += ["", generation_text(result["generation"])]
    if result.get("counts"):
        from .counts import format_counts

        lines += ["", format_counts(result["counts"])]
    return "\n".join(lines)


def main(argv=None) -> int:
    from pgagen.bench import add_arguments

    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__.splitlines()[0])
    add_arguments(ap)
    return main_args(ap.parse_args(argv))


def main_args(args) -> int:
    if args.reps is not None and args.reps < 1:
        raise ValueError("bench: --reps must be >= 1")
    langs = tuple(x for x in args.lang.split(",") if x)
    unknown = set(langs) - {"c", "rust", "python"}
    if unknown:
        raise ValueError(f"bench: unknown language(s) {', '.join(sorted(unknown))}")
    result = run(args.quick, args.reps, langs, not args.no_generation, not args.no_counts)
    if args.format == "json":
        print(json.dumps(result, ensure_ascii=False))
    else:
        print(format_text(result))
    return 0
