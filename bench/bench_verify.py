"""Phase timings of `pgagen verify` on the standard libraries (a script, not a test).

    python bench/bench_verify.py [--libs pga3d pga2d] [--samples N] [--warm-cache]

Runs :func:`pgagen.verify.driver.verify_dir` once per library in all emitted languages (C, Rust,
GLSL float/double/ES, Python) and prints, per phase, the seconds it took (see
``pgagen.verify.toolchain.PHASES``):

* sampling, reference - drawing the inputs, evaluating the reference (main thread);
* gcc, rustc, glslangValidator - the toolchain commands, summed over their calls; they run
  in worker threads, at the same time as each other and as the main thread, so they
  overlap the other phases and their sum can exceed the total;
* GL context, GL compile (moderngl compute_shader: the GLSL front end), GL run (the first
  dispatch: llvmpipe's LLVM JIT and the run), python run, c run, rust run - main thread.

Then the wall-clock total against the target (pga3d: 60 s), the CPU seconds
of this process and of its children (gcc, rustc, glslangValidator), and the result line.
Mesa's shader disk cache is switched off (MESA_SHADER_CACHE_DISABLE=true) unless
--warm-cache is given, so the GLSL numbers are those of a fresh CI machine.  The machine's
load average is printed too: on a shared machine the wall-clock times follow it.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TARGETS = {"pga3d": 60.0}


def cpu_seconds() -> tuple[float, float]:
    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--libs", nargs="+", default=["pga3d", "pga2d"],
                    help="folders under generated/ (default: pga3d pga2d)")
    ap.add_argument("--samples", type=int, default=None, help="samples per kernel")
    ap.add_argument("--warm-cache", action="store_true",
                    help="keep Mesa's shader disk cache (default: off, as on a fresh machine)")
    args = ap.parse_args(argv)
    if not args.warm_cache:
        os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"  # before Mesa is loaded

    from pgagen.verify import driver as verify, toolchain  # noqa: PLC0415

    samples = args.samples or verify.DEFAULT_SAMPLES
    cols: dict[str, dict] = {}
    for lib in args.libs:
        folder = ROOT / "generated" / lib
        timings: dict = {}
        cpu0 = cpu_seconds()
        report = verify.verify_dir(folder, samples=samples, out=None, timings=timings)
        cpu1 = cpu_seconds()
        timings["cpu (this process)"] = cpu1[0] - cpu0[0]
        timings["cpu (children)"] = cpu1[1] - cpu0[1]
        kernels = len({r.kernel for r in report.rows})
        cols[lib] = {"timings": timings, "report": report, "kernels": kernels}

    phases = list(toolchain.PHASES) + ["total", "cpu (this process)", "cpu (children)"]
    head = ["phase"] + [f"{lib} [s]" for lib in cols]
    body = []
    for ph in phases:
        label = ph + (" *" if ph in ("gcc", "rustc", "glslangValidator") else "")
        body.append([label] + [f"{c['timings'].get(ph, 0.0):.2f}" for c in cols.values()])
    body.append(["target (total)"] + [f"<= {TARGETS[lib]:.0f}" if lib in TARGETS else "-"
                                      for lib in cols])
    body.append(["kernels"] + [str(c["kernels"]) for c in cols.values()])
    body.append(["result"] + [f"{c['report'].passed} passed, {c['report'].failed} failed"
                              for c in cols.values()])
    widths = [max(len(row[i]) for row in [head] + body) for i in range(len(head))]
    fmt = lambda row: "  ".join(  # noqa: E731
        (row[i].ljust(widths[i]) if i == 0 else row[i].rjust(widths[i]))
        for i in range(len(row)))
    print(fmt(head))
    print("  ".join("-" * w for w in widths))
    for row in body:
        print(fmt(row))
    print(f"* in worker threads, overlapping the other phases.  samples={samples}, "
          f"Mesa shader cache {'on' if args.warm_cache else 'off'}, "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    ok = all(c["report"].ok for c in cols.values()) and all(
        c["timings"]["total"] <= TARGETS.get(lib, float("inf")) for lib, c in cols.items())
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
