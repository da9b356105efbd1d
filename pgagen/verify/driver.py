"""Verify stage: :func:`verify_dir`, which plans the (language, variant) runs of a folder,
starts the toolchains, samples, runs and collects the report.
"""

from __future__ import annotations

import concurrent.futures
import json
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path


from pgagen.core.targets import LANGUAGES, VARIANTS
from pgagen.verify import run_c, run_cuda, run_glsl, run_python, run_rust, run_wgsl  # noqa: F401
from pgagen.verify.model import (AlgebraInfo, DEFAULT_SAMPLES, CheckedKernel, VerifyError,
                                 VerifyReport, VerifyRow, attach_batches, attach_forms,
                                 batch_sym, fail_row, inputs_of, output_of, precision)
from pgagen.verify.jacobian import add_entries, checked_expr, with_entries, without_entries
from pgagen.verify.manifest import ManifestError, check_manifest
from pgagen.verify.run_glsl import GLContext
from pgagen.verify.runner import RUNNERS, Run
from pgagen.verify.sampling import prepare
from pgagen.verify.toolchain import Built, Clock, TOOL_WORKERS


#: output variant -> its language
LANGUAGE_OF = {v: lang for lang, vs in VARIANTS.items() for v in vs}
#: the report's order of the variants (the languages' order)
REPORT_ORDER = {v: i for i, v in enumerate(LANGUAGE_OF)}


def parse_langs(langs) -> list[str] | None:
    """The ``--lang`` selection as a list (comma lists split, duplicates dropped); None: all."""
    if langs is None:
        return None
    if isinstance(langs, str):
        langs = [langs]
    out = []
    for item in langs:
        for x in str(item).split(","):
            x = x.strip().lower()
            if not x:
                continue
            if x not in LANGUAGES and x not in LANGUAGE_OF:
                raise VerifyError(f"unknown language {x!r} (choose from {', '.join(LANGUAGES)})")
            out.append(x)
    return list(dict.fromkeys(out))


def load_manifest(path) -> tuple[Path, dict]:
    """(folder, manifest) of a folder or its manifest.json; VerifyError if unusable."""
    folder = Path(path)
    if folder.is_file() and folder.name == "manifest.json":
        folder = folder.parent
    mpath = folder / "manifest.json"
    if not mpath.is_file():
        raise VerifyError(f"{mpath} not found")
    try:
        manifest = json.loads(mpath.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise VerifyError(f"cannot read {mpath}: {exc}") from None
    try:                # shapes, types, and no path out of the folder (before running code)
        check_manifest(manifest, folder)
    except ManifestError as exc:
        raise VerifyError(f"{mpath}: {exc}") from None
    for key in ("algebra", "kernels"):
        if key not in manifest:
            raise VerifyError(f"{mpath} has no {key!r}")
    manifest.setdefault("files", {})
    return folder, manifest


def verify_dir(path, langs=None, samples: int = DEFAULT_SAMPLES, seed: int = 0,
               out=sys.stdout, timings: dict | None = None) -> VerifyReport:
    """Verify every kernel of the folder ``path`` (holding manifest.json) in every emitted
    language (or those in ``langs``: c, rust, glsl, python; glsl = all its variants).

    Prints the report to ``out`` (None: print nothing) and returns it.  Raises
    :class:`VerifyError` if the folder or manifest is unusable.  A dict passed as
    ``timings`` receives the seconds spent per phase (see :data:`PHASES`) and ``"total"``.

    The toolchains (gcc, rustc, glslangValidator) run in worker threads, started before
    the samples are drawn, while this thread samples, evaluates the reference, runs the
    GLSL harnesses under moderngl and calls the Python module; C and Rust are run last."""
    t_start = time.perf_counter()
    folder, manifest = load_manifest(path)
    selected = parse_langs(langs)
    alg = with_entries(AlgebraInfo.from_manifest(manifest["algebra"]), manifest)
    if samples < 1:
        raise VerifyError("samples must be at least 1")
    kernels = _kernels_of(manifest)
    batch_rows = attach_batches(manifest, kernels) + attach_forms(manifest, kernels)
    variants, missing_rows = _plan(manifest.get("files") or {}, selected, kernels)
    clock = Clock()
    results = _run_all(Run(folder, manifest, alg, kernels, clock), variants, samples, seed)
    report = VerifyReport()
    for _, v in variants:
        report.rows.extend(results.get(v, []))
    names = {v for _, v in variants}
    for name, rows in results.items():          # the final checks (GLSL's compute shaders)
        if name not in names:
            report.rows.extend(rows)
    report.rows.extend(missing_rows)
    report.rows.extend(batch_rows)
    _order_rows(report, kernels)
    if out is not None:
        print(report.format(), file=out)
    if timings is not None:
        timings.update(clock.phases)
        timings["total"] = time.perf_counter() - t_start
    return report


def _kernels_of(manifest: dict) -> list[CheckedKernel]:
    kinds = manifest.get("kinds")
    kernels = []
    for i, raw in enumerate(manifest["kernels"]):
        if "name" not in raw or "expr" not in raw:
            raise VerifyError(f"kernel #{i} needs 'name' and 'expr'")
        blades, fields, _ = output_of(raw)
        kernels.append(CheckedKernel(i, raw["name"], checked_expr(raw), raw, inputs_of(raw, kinds),
                              blades, fields))
    return kernels


def _plan(files: dict, selected: list[str] | None, kernels: list[CheckedKernel]):
    """The wanted (language group, variant) runs, and rows for requested but absent ones."""
    emitted = [x for x in LANGUAGES if any(files.get(v) for v in VARIANTS[x])]
    want_langs = emitted if selected is None else selected
    variants: list[tuple[str, str]] = []  # (language, variant)
    missing_rows: list[VerifyRow] = []
    for lang in want_langs:
        group = LANGUAGE_OF.get(lang, lang)
        vs = ([v for v in VARIANTS[lang] if files.get(v)] or [VARIANTS[lang][0]]
              if lang in VARIANTS else [lang])
        for v in vs:
            if not files.get(v):
                for k in kernels:
                    missing_rows.append(fail_row(k, v, f"{v} requested but not in manifest files"))
            elif (group, v) not in variants:
                variants.append((group, v))
    return variants, missing_rows


def _run_all(run: Run, variants: list[tuple[str, str]], samples: int,
             seed: int) -> dict[str, list[VerifyRow]]:
    """Start every toolchain, sample and evaluate the reference meanwhile, then run each
    variant (in-process ones first, while the compilers finish); rows per variant."""
    manifest, kernels, clock = run.manifest, run.kernels, run.clock
    precisions = {RUNNERS[v].precision or precision(manifest) for _, v in variants}
    finals = {r.final.name: r.final for _, v in variants
              if (r := RUNNERS[v]).final is not None and r.final.applies(kernels)}
    precisions |= {f.precision for f in finals.values()}
    per_variant = {v: [k for k in kernels
                       if not RUNNERS[v].double_ok_only or k.raw.get("double_ok", True)]
                   for _, v in variants}
    runners = {v: RUNNERS[v] for v in per_variant}
    gl = GLContext()
    results: dict[str, list[VerifyRow]] = {}
    builts: dict[str, Built] = {}
    try:
        with tempfile.TemporaryDirectory(prefix="pgagen-verify-") as tmpname, \
                concurrent.futures.ThreadPoolExecutor(max_workers=TOOL_WORKERS) as pool:
            tmp = Path(tmpname)
            # 1. every toolchain starts now, in the worker threads
            starts = {v: r.start and r.start(pool, run, per_variant[v], tmp)
                      for v, r in sorted(runners.items(), key=lambda vr: vr[1].start_rank)}
            # 2. meanwhile, here: samples and the reference (shared by all languages)
            prepare(kernels, without_entries(run.alg, manifest), samples, seed, precisions,
                    manifest.get("kinds"), clock)
            add_entries(kernels, run.alg, manifest)     # derivative kernels' differences
            # 3. the runs: in-process ones first, while the compilers finish
            for v in sorted(per_variant, key=lambda v: runners[v].run_rank):
                ks = per_variant[v]
                rows = _run_variant(runners[v], run, ks, starts, builts, gl)
                results[v] = [fail_row(k, v, k.ref_error) if k.ref_error else
                              rows.get(k.name) or fail_row(k, v, "not run (internal error)")
                              for k in ks]
                if runners[v].batch:
                    results[v] += batch_results(ks, v, rows)
                results[v] += [rows.get(f"{k.name}_{f}") or fail_row(   # SoA, SIMD, vec4
                    k, v, k.ref_error or "not run (build failed)")._replace(
                        kernel=f"{k.name}_{f}") for k in ks for f, e in k.forms.items() if v in e]
            for name, final in finals.items():
                results[name] = final.check(run, kernels, gl, builts)
            pool.shutdown(wait=True, cancel_futures=True)
    finally:
        gl.release()
    return results


def _run_variant(runner, run: Run, ks: list[CheckedKernel], starts: dict, builts: dict,
                 gl: GLContext) -> dict[str, VerifyRow]:
    """Rows by kernel name of one variant on its sampled kernels (waits for its build)."""
    v = runner.variant
    runnable = [k for k in ks if k.ref_error is None]
    if not runnable:
        return {}
    try:
        if starts[v] is None:
            return runner.check(run, runnable, None, gl)
        built = builts[v] = starts[v]()
        return {**built.rows, **runner.check(run, runnable, built, gl)}
    except subprocess.TimeoutExpired as exc:
        return {k.name: fail_row(k, v, f"timed out: {exc.cmd[0]}") for k in runnable}


def _order_rows(report: VerifyReport, kernels: list[CheckedKernel]) -> None:
    """Sort the rows by kernel (batch forms after their kernel), then language."""
    order = {k.name: k.index for k in kernels}
    order.update({f"{k.name}_batch": k.index + 0.5 for k in kernels if k.batch})
    order.update({f"{k.name}_{f}": k.index + 0.6 for k in kernels for f in k.forms})
    report.rows.sort(key=lambda r: (order.get(r.kernel, 0), REPORT_ORDER.get(r.lang, 99)))
    if not report.rows:
        report.rows.append(VerifyRow("-", "-", math.nan, math.nan, False,
                                     "nothing to verify (no kernels or no languages)"))


def batch_results(ks: list[CheckedKernel], v: str, rows: dict) -> list[VerifyRow]:
    """The ``<kernel>_batch`` rows of language v (C, Rust, Python) for the kernels ks."""
    out = []
    for k in ks:
        if not k.batch or k.batch.sym(v) is None:
            continue
        bname = f"{k.name}_batch"
        row = rows.get(bname)
        if row is None:
            base = rows.get(k.name)
            if k.ref_error:
                msg = k.ref_error
            elif not batch_sym(k, v, RUNNERS[v].batch_keys):
                msg = f"incomplete {v} batch symbols in the manifest (need " \
                      f"{', '.join(RUNNERS[v].batch_keys)})"
            elif base is not None and not base.ok and math.isnan(base.max_abs_err):
                msg = base.message
            else:
                msg = "not run (internal error)"
            row = VerifyRow(bname, v, math.nan, math.nan, False, msg)
        out.append(row)
    return out
