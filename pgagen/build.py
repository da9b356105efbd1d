"""Build: spec -> kernels -> emitted library (``pgagen build``, ``pgagen gen``).

The order is cheap checks first: the spec schema and the identifier policy
(:mod:`pgagen.frontend.spec`, :mod:`pgagen.frontend.names`) and the output folder
(:func:`pgagen.emit.writer.check_out_dir`) before any derivation; then the kernels are
compiled (in parallel on the machine's cores) under the budgets of :mod:`pgagen.budget`;
every generated name is checked for collisions; only then is anything rendered and written
(:func:`pgagen.emit.writer.write_library`: owned folders, atomic replacement).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from concurrent.futures import InvalidStateError, ProcessPoolExecutor
from contextlib import contextmanager
from pathlib import Path

from pgagen import budget
from pgagen.frontend.problems import problem_lines
from pgagen.frontend.spec import LibrarySpec, SpecError, load_spec
from pgagen.optimize.jacobian import compile_any
from pgagen.optimize.kernel import KernelSpec
from pgagen.optimize.kernel_cache import KernelCache


def _init_worker(seconds: float | None, max_terms: int) -> None:
    """Pool worker: Ctrl-C is the parent's business; the budgets travel along."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    budget.arm_worker(seconds, max_terms)


def _compile(item: tuple[KernelSpec, bool]):
    spec, required = item
    try:
        return compile_any(spec), None
    except ValueError as err:
        return None, str(err).splitlines()[0]
    except budget.BudgetExceeded as err:        # crosses the process boundary as a value
        return None, "\0" + str(err)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel the pending kernels, then kill the workers.  The executor's management thread
    may then report the broken pool on futures already cancelled (CPython's
    ``InvalidStateError`` from ``terminate_broken``): that report is silenced, the one-line
    error stays the only output."""
    previous = threading.excepthook

    def quiet(args) -> None:
        if not isinstance(args.exc_value, InvalidStateError):
            previous(args)

    threading.excepthook = quiet
    procs = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        proc.terminate()


@contextmanager
def _sigint_held():
    """Ctrl-C held back while the pool starts its workers and takes the kernels: a
    KeyboardInterrupt inside the executor's locks could leave one held and hang the stop;
    the forked workers start with SIGINT blocked too.  A Ctrl-C that came meanwhile is
    raised right after."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def compile_all(specs: list[tuple[KernelSpec, bool]], progress=None, jobs: int | None = None,
                cache: KernelCache | None = None):
    """Compile kernels (in parallel on the machine's cores); order is the spec's order.
    Returns (kernels, names of skipped identically-zero kernels); every kernel is compiled
    before a failing one is reported, all failures in one error (:func:`check_failures`).
    With a ``cache`` (:mod:`pgagen.optimize.kernel_cache`) a kernel compiled before is read
    back and only the others are compiled, then stored."""
    kernels, skipped, failed = compile_results(specs, progress, jobs, cache)
    check_failures(failed)
    return kernels, skipped


def compile_results(specs: list[tuple[KernelSpec, bool]], progress=None,
                    jobs: int | None = None, cache: KernelCache | None = None):
    """(kernels, skipped identically-zero names, one line per failing kernel) of
    :func:`compile_all`; a spent budget is raised at once."""
    results = [cache.load(s) if cache is not None else None for s, _ in specs]
    todo = [i for i, r in enumerate(results) if r is None]
    for i, result in zip(todo, _compile_many([specs[i] for i in todo], progress, jobs)):
        results[i] = result
        if cache is not None:
            cache.store(specs[i][0], result)
    return _collect(specs, results)


def check_failures(failed: list[str]) -> None:
    """One SpecError that names every failing kernel (one line: ``2 kernels cannot be
    built: kernel 'a': …; kernel 'b': …``), so a build reports them together and writes
    nothing."""
    if len(failed) == 1:
        raise SpecError(failed[0])
    if failed:
        raise SpecError(f"{len(failed)} kernels cannot be built: " + "; ".join(failed))


def _compile_many(specs: list[tuple[KernelSpec, bool]], progress, jobs: int | None) -> list:
    """The compile results of ``specs`` in their order, on a worker pool where it pays."""
    jobs = jobs or min(len(specs), os.cpu_count() or 1)
    results = []
    if jobs > 1 and len(specs) > 4:
        pool = None
        try:
            with _sigint_held():
                pool = ProcessPoolExecutor(jobs, initializer=_init_worker,
                                           initargs=(budget.remaining(), budget.STATE.max_terms))
                futures = [pool.submit(_compile, s) for s in specs]
            for i, fut in enumerate(futures):
                results.append(fut.result())
                _progress(progress, i + 1, len(specs), specs[i][0].name)
        except BaseException:
            # budget, Ctrl-C or an error: stop the workers now, not after their kernels
            if pool is not None:
                _stop(pool)
            raise
        pool.shutdown()
    else:
        for i, s in enumerate(specs):
            results.append(_compile(s))
            _progress(progress, i + 1, len(specs), s[0].name)
    if specs and progress is not None and getattr(progress, "isatty", lambda: False)():
        progress.write("\n")
    return results


def kernel_line(name: str, err: str) -> str:
    """A failing kernel's line of a build's report: the error, named by its kernel."""
    return err if err.startswith(f"kernel '{name}'") else f"kernel '{name}': {err}"


def _collect(specs: list[tuple[KernelSpec, bool]], results: list):
    """(kernels, skipped identically-zero names, failures) of the compile results."""
    kernels, skipped, failed = [], [], []
    for (spec, required), (kernel, err) in zip(specs, results):
        if kernel is not None:
            kernels.append(kernel)
        elif err.startswith("\0"):
            raise budget.BudgetExceeded(f"kernel '{spec.name}': {err[1:]}")
        elif required or "identically zero" not in err:
            failed.append(kernel_line(spec.name, err))
        else:
            skipped.append(spec.name)
    return kernels, skipped, failed


def _progress(stream, i: int, n: int, name: str) -> None:
    if stream is None:
        return
    if getattr(stream, "isatty", lambda: False)():
        stream.write(f"\r[{i}/{n}] {name[:60]:60s}")
        stream.flush()
    elif i == n or i % 50 == 0:
        stream.write(f"[{i}/{n}] compiled\n")


def library_text(kernels, batches, prefix: str, langs: list[str], scalar: str,
                 command: str, packages=(), version: str | None = None) -> dict[str, str]:
    """File name -> text of a library (manifest ``files.all`` included), after the
    collision check of every generated name; ``packages`` as in the spec."""
    from pgagen.frontend import names
    from pgagen.emit.library import render_model

    names.check_kernels(prefix, kernels, batches)
    library = render_model(kernels, prefix, langs, scalar, command, batches, packages, version)
    if "rust" in packages:      # the crate's reference test: sampled inputs, exact values
        from pgagen.emit.targets.rust import rustfmt
        from pgagen.emit.packages import (CRATE_SAMPLES, CRATE_SEED, add_reference_tests,
                                          exact_cases)
        from pgagen.verify.cases import reference_cases

        cases, tolerances = reference_cases(library.manifest, CRATE_SAMPLES, CRATE_SEED)
        add_reference_tests(library, exact_cases(kernels, cases, tolerances, scalar),
                            tolerances, fmt=rustfmt)
    return library.texts()


def emit(kernels, batches, prefix: str, langs: list[str], scalar: str, command: str,
         out: Path, force: bool = False) -> Path:
    """Check names, render, write into an owned folder."""
    from pgagen.emit.writer import write_library

    return write_library(library_text(kernels, batches, prefix, langs, scalar, command),
                         out, force)


def library_files(spec: LibrarySpec, command: str, progress=None, jobs: int | None = None,
                  cache: KernelCache | None = None):
    """(file name -> text, skipped kernel names): what ``pgagen build`` writes for a spec;
    ``cache`` as in :func:`compile_all`."""
    from pgagen.emit.packages import check_packages, check_version
    from pgagen.optimize.batch import compile_batch

    try:                        # cheap checks first: before any derivation
        check_packages(spec.packages, spec.langs)
        check_version(spec.version or "0.1.0")
    except ValueError as err:
        raise SpecError(f"{spec.path}: [library] {err}") from None
    kernels, skipped, failed = compile_results(spec.kernels, progress, jobs, cache)
    for k in kernels if progress is not None else ():
        for line in k.warnings:          # pgagen.derive.assumptions
            progress.write(f"warning: kernel '{k.spec.name}': {line}\n")
    batches = []
    for k in kernels:
        if k.spec.name in spec.batch:
            try:
                element = spec.batch[k.spec.name]
                batches.append(cache.batch(k, element) if cache is not None else
                               compile_batch(k.spec, element, kernel=k))
            except ValueError as err:
                failed.append(kernel_line(k.spec.name, str(err).splitlines()[0]))
    failed += _name_failures(spec.name, kernels, batches)
    check_failures(failed)
    return library_text(kernels, batches, spec.name, spec.langs, spec.scalar,
                        command, spec.packages, spec.version), skipped


def _name_failures(prefix: str, kernels, batches) -> list[str]:
    """Every generated-name collision of the library, one line each (none: [])."""
    from pgagen.frontend import names

    try:
        names.check_kernels(prefix, kernels, batches)
    except names.NameError_ as err:
        return err.problems
    return []


def build_library(path: str | os.PathLike, out: str | None = None, progress=sys.stderr,
                  force: bool = False) -> tuple[Path, int]:
    """``pgagen build``: returns (output folder, number of kernels).  ``out`` (the command
    line's --out) may point anywhere the writer allows; a spec's own ``out`` stays inside
    the spec's folder.  Kernels compiled by an earlier build are read from the disk cache
    (:class:`KernelCache`, off with ``PGAGEN_CACHE_DIR=off``)."""
    from pgagen.emit.writer import write_library

    problems: list[str] = []
    spec: LibrarySpec = load_spec(path, problems)
    try:
        target = spec.out_dir() if out is None else out
        problems += output_problems(target, spec.name, spec.langs, force,
                                    Path(path).resolve().parent)
    except ValueError as err:
        problems += problem_lines(err)
    if problems:                    # everything found before any derivation, together
        raise SpecError(problems)
    cache = KernelCache.default()
    files, skipped = library_files(spec, f"build {Path(path).name}", progress, cache=cache)
    written = write_library(files, target, force)
    if progress is not None and cache is not None and cache.hits:
        progress.write(f"{cache.hits} of {len(spec.kernels)} kernels from the cache\n")
    if progress is not None and skipped:
        progress.write(f"skipped {plural(len(skipped), 'identically-zero kernel')}: "
                       f"{', '.join(skipped)}\n")
    return written, len(spec.kernels) - len(skipped)


def output_problems(out: str | os.PathLike, prefix: str, langs: list[str], force: bool,
                    spec_dir: Path | None = None) -> list[str]:
    """The output folder's problems (docs/design.md §13), checked before any derivation: a
    refused path, or the ownership rule on the library's main files."""
    from pgagen.core.targets import VARIANTS, file_name
    from pgagen.emit.writer import MANIFEST, check_out_dir, folder_problems

    path = check_out_dir(out, spec_dir)
    planned = [MANIFEST, "KERNELS.md"] + [file_name(v, prefix) for lang in langs
                                          for v in VARIANTS[lang]]
    return folder_problems(path, planned, force, os.fspath(out))


def plural(n: int, noun: str) -> str:
    """``1 kernel``, ``2 kernels``: a count with its noun in the right number."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"
