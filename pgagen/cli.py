"""The cli stage, the command line (docs/design.md §8): table, derive, count, gen, build, verify,
conventions, serve.

Every error ends with one line on stderr (``pgagen: error: ...``), exit status 2, and no
file written; Ctrl-C ends with one line and exit status 130.  Commands that derive run
under the budgets of :mod:`pgagen.budget` (``--timeout``, ``--max-terms``); commands that
write follow the ownership rule of :mod:`pgagen.emit.writer` (``--force``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from pgagen import budget
from pgagen.core.profiles import DEFAULT_PROFILE, PROFILES
from pgagen.core.targets import DEFAULT_LANGUAGES, LANGUAGES
from pgagen.requests import (PRODUCTS, compile_request, count_table, derive_lines,
                             error_message, gen_files, kernel_spec, library_prefix,
                             one_line, product_table)


class UsageError(Exception):
    """A bad command line (argparse's message, one line)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise UsageError(message)


def _positive(kind):
    def parse(text: str):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a positive number, got '{text}'")
        if not v > 0 or v != v or v == float("inf"):
            raise argparse.ArgumentTypeError(f"expected a positive number, got '{text}'")
        return v
    return parse


def _budget_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--timeout", type=_positive(float), default=budget.DEFAULT_TIMEOUT,
                   metavar="SECONDS", help="time budget of the command (default "
                   f"{budget.DEFAULT_TIMEOUT:g} s)")
    p.add_argument("--max-terms", type=_positive(int), default=budget.DEFAULT_MAX_TERMS,
                   metavar="N", help="expression-size budget: monomials in one symbolic "
                   f"product (default {budget.DEFAULT_MAX_TERMS})")


def _force_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--force", action="store_true",
                   help="write into a folder that holds other files too (only pgagen's own "
                        "recorded files are ever replaced or removed)")


def _common(p: argparse.ArgumentParser, expr: bool = True) -> None:
    if expr:
        p.add_argument("expr", help="expression, e.g. 'M >> P' (see README)")
        p.add_argument("--in", dest="inputs", action="append", default=[], metavar="NAME:KIND",
                       help="a typed input, e.g. M:motor (repeat)")
        p.add_argument("--assume", action="append", default=[],
                       metavar="NAME:normalized|unit", help="an assumption (repeat)")
    p.add_argument("--dim", type=int, required=True,    # 1..8: checked before any work
                   help="Euclidean dimension d of R(d,0,1), 1..8")
    p.add_argument("--profile", default=DEFAULT_PROFILE, choices=sorted(PROFILES),
                   help="sign-convention profile")
    _budget_options(p)


def _batch_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--batch", nargs="?", const="", default=None, metavar="NAMES",
                   help="also split into a per-versor setup and a per-element apply; NAMES "
                        "(comma-separated) are the per-element inputs (default: the last)")


def _batch_names(args) -> list[str] | None:
    """--batch NAMES as a list (empty: the default per-element input), None without it."""
    return None if args.batch is None else [x for x in args.batch.split(",") if x]


def _serve_options(p: argparse.ArgumentParser) -> None:
    """The options of ``pgagen serve`` (its own per-request budget: --timeout)."""
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--max-workers", type=int, default=None,
                   help="with spares while all are busy with long jobs (default workers + 1)")
    p.add_argument("--timeout", type=float, default=20.0, help="seconds per request (20)")
    p.add_argument("--memory-mb", type=int, default=2048, help="memory per worker, 0: none")
    p.add_argument("--max-terms", type=int, default=budget.DEFAULT_MAX_TERMS,
                   help="expression-size budget per product, as for derive (0: none)")
    p.add_argument("--queue", type=int, default=64, help="waiting requests before 503")
    p.add_argument("--max-body-kb", type=int, default=256, help="request body limit")
    p.add_argument("--cache-mb", type=int, default=64, help="in-memory cache size")
    p.add_argument("--cache-dir", default=None, help="also cache on disk in this folder")
    p.add_argument("--cache-disk-mb", type=int, default=512, help="disk cache size")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="also answer requests for this Host name (repeatable; the loopback "
                        "names and a non-wildcard --host always; '*': any, behind a proxy "
                        "that checks it)")
    p.add_argument("--read-timeout", type=_positive(float), default=10.0, metavar="SECONDS",
                   help="close a connection whose request has not arrived whole (10)")
    p.add_argument("--keep-alive", type=_positive(float), default=5.0, metavar="SECONDS",
                   help="close an idle connection between requests (5)")
    p.add_argument("--max-connections", type=int, default=1000,
                   help="open connections before 503 (1000; 0: no limit)")
    p.add_argument("--redis", default=None, metavar="URL",
                   help="also cache in this Redis, shared by replicas (redis://host:port/0)")
    p.add_argument("--redis-ttl", type=int, default=None, metavar="S",
                   help="expiry of the Redis entries in seconds (default: none)")
    p.add_argument("--log-level", default="warning",
                   choices=("critical", "error", "warning", "info", "debug"))


class _ChecksHelp(argparse.HelpFormatter):
    """``pgagen conventions --help``: the check names from :data:`pgagen.conventions.CHECKS`,
    imported only when the help is shown (``pgagen --help`` starts without sympy)."""

    def _get_help_string(self, action):
        text = super()._get_help_string(action)
        if action.dest == "checks":
            from pgagen.conventions import CHECKS

            text = text.replace("%(checks)s", ", ".join(CHECKS))
        return text


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand (docs/design.md §8)."""
    ap = _Parser(prog="pgagen", description="Derive, simplify, emit and verify PGA kernels.")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("table", help="Cayley / product / Hodge table of basis blades")
    _common(p, expr=False)
    p.add_argument("--product", default="gp", choices=PRODUCTS)
    p.add_argument("--format", default="text", choices=("text", "json", "markdown"))
    p = sub.add_parser("derive", help="print each output blade with its coefficient")
    _common(p)
    p = sub.add_parser("count", help="operation counts, naive vs optimized")
    _common(p)
    _batch_option(p)
    p.add_argument("--format", default="text", choices=("text", "json"))
    p = sub.add_parser("gen", help="emit one kernel in C, Rust, GLSL and Python")
    _common(p)
    _batch_option(p)
    p.add_argument("--lang", default=",".join(DEFAULT_LANGUAGES))
    p.add_argument("--scalar", default="double", choices=("float", "double"))
    p.add_argument("--out", required=True, metavar="DIR")
    p.add_argument("--name", default="kernel", help="kernel (function) name")
    p.add_argument("--prefix", default=None, help="C/GLSL prefix and file stem (pga<d>d)")
    _force_option(p)
    p = sub.add_parser("build", help="build a kernel library from a TOML spec")
    p.add_argument("spec", metavar="SPEC.toml")
    p.add_argument("--out", default=None, metavar="DIR", help="output folder (default: spec's)")
    p.add_argument("--quiet", action="store_true")
    _budget_options(p)
    _force_option(p)
    p = sub.add_parser("conventions", formatter_class=_ChecksHelp,
                       help="sign-convention identities across dimensions and profiles")
    p.add_argument("--dims", default="1-6", help="dimensions, e.g. 1-8 or 2,3 (default 1-6)")
    p.add_argument("--profile", dest="profiles", action="append", choices=sorted(PROFILES),
                   help="profile to check (repeat; default: all)")
    p.add_argument("--check", dest="checks", action="append", default=None,
                   help="run only this check (repeat): %(checks)s")
    p.add_argument("--compare", nargs=2, metavar=("P1", "P2"), default=None,
                   help="sign tables and coefficient maps of P2 relative to P1")
    p.add_argument("--format", default="text", choices=("text", "json"))
    _budget_options(p)
    p = sub.add_parser("verify", help="check every emitted kernel against the reference")
    p.add_argument("dir", metavar="DIR")
    p.add_argument("--lang", default=None)
    p.add_argument("--samples", type=int, default=64)
    p = sub.add_parser("bench", help="C/Rust/Python timings vs the SoA affine loop; op counts")
    from pgagen.bench import add_arguments as bench_arguments

    bench_arguments(p)
    _serve_options(sub.add_parser("serve", help="the HTTP API and the playground (needs "
                                                 "pgagen[serve])"))
    return ap


#: commands that derive: they run under --timeout / --max-terms (pgagen.budget)
DERIVING = ("table", "derive", "count", "gen", "build", "conventions")


def _error(msg: str, status: int = 2) -> int:
    print(f"pgagen: error: {one_line(msg)}", file=sys.stderr)
    return status


def main(argv: list[str] | None = None) -> int:
    """Run one command; every failure is one line on stderr (PGAGEN_DEBUG=1: traceback)."""
    try:
        args = build_parser().parse_args(argv)
        if args.command not in DERIVING:
            return COMMANDS[args.command](args)
        with budget.time_budget(args.timeout), budget.size_budget(args.max_terms):
            if args.command == "build":                 # build shows its own progress
                return COMMANDS[args.command](args)
            with budget.heartbeat(f"{args.command} still running"):
                return COMMANDS[args.command](args)
    except UsageError as err:
        return _error(str(err))
    except BrokenPipeError:
        return 0
    except KeyboardInterrupt:
        return _error("interrupted; nothing was written", 130)
    except budget.BudgetExceeded as err:
        return _error(str(err))
    except (ValueError, OSError, RuntimeError, KeyError, ArithmeticError, RecursionError,
            MemoryError) as err:
        if os.environ.get("PGAGEN_DEBUG"):
            raise
        return _error(error_message(err))
    except Exception as err:  # noqa: BLE001 - the promise is one line, never a traceback
        if os.environ.get("PGAGEN_DEBUG"):
            raise
        return _error(f"internal error ({type(err).__name__}: {err}); rerun with "
                      "PGAGEN_DEBUG=1 for the traceback")


# -- table -------------------------------------------------------------------------------------

def cmd_table(args) -> int:
    """``pgagen table``: a product or Hodge table of the basis blades."""
    t = product_table(args.dim, args.product, args.profile)
    if args.format == "json":
        print(json.dumps(t))
        return 0
    head = ["⋆"] if args.product == "hodge" else t["basis"]
    if args.format == "markdown":
        print("| " + " | ".join([args.product] + head) + " |")
        print("|" + "---|" * (len(head) + 1))
        for b, row in zip(t["basis"], t["rows"]):
            print("| " + " | ".join([f"**{b}**"] + row) + " |")
        return 0
    width = max(len(c) for row in t["rows"] for c in row + t["basis"]) + 1
    print(" " * width + "".join(h.rjust(width) for h in head))
    for b, row in zip(t["basis"], t["rows"]):
        print(b.rjust(width) + "".join(c.rjust(width) for c in row))
    return 0


# -- derive / count / gen ------------------------------------------------------------------

def _spec(args, name: str = "kernel"):
    return kernel_spec(args.expr, args.dim, args.inputs, args.assume, args.profile, name)


def _warn(kernel) -> None:
    """The kernel's one-line warnings on stderr (pgagen.derive.assumptions)."""
    for line in kernel.warnings:
        print(f"pgagen: warning: {one_line(line)}", file=sys.stderr)


def cmd_derive(args) -> int:
    """``pgagen derive``: the kernel's program, one assignment a line."""
    k, _ = compile_request(_spec(args))
    _warn(k)
    print("\n".join(derive_lines(k)))
    return 0


def cmd_count(args) -> int:
    """``pgagen count``: naive and optimized operation counts."""
    compiled = compile_request(_spec(args), _batch_names(args))
    _warn(compiled[0])
    table = count_table(*compiled)
    if args.format == "json":
        print(json.dumps(table))
        return 0
    keys = list(dict.fromkeys(x for ops in table.values() for x in ops))
    print(f"{'':12s}" + "".join(f"{x:>7s}" for x in keys))
    for label, ops in table.items():
        print(f"{label:12s}" + "".join(f"{ops.get(x, 0):>7d}" for x in keys))
    return 0


def cmd_gen(args) -> int:
    """``pgagen gen``: one kernel in every language, into an owned folder."""
    from pgagen.frontend import names
    from pgagen.emit.writer import check_out_dir, write_library

    # cheap checks first: languages, names, the output folder; then derive
    langs = [x.strip() for x in args.lang.split(",") if x.strip()]
    for lang in langs:
        if lang not in LANGUAGES:
            raise UsageError(f"unknown language '{lang}' (known: {', '.join(LANGUAGES)})")
    library_prefix(args.prefix, args.dim)
    out = check_out_dir(args.out)
    k, batches = compile_request(_spec(args, args.name), _batch_names(args))
    _warn(k)
    files = gen_files(k, batches, langs, args.scalar, args.prefix)
    written = write_library(files, out, args.force)
    print(f"wrote {', '.join(sorted(files))} to {written}")
    for lang, sym in names.renamed(args.name).items():
        print(f"note: kernel '{args.name}' is '{sym}' in {lang} (a reserved word there)")
    return 0


def cmd_build(args) -> int:
    """``pgagen build``: a library from a spec file (:mod:`pgagen.build`)."""
    from pgagen.build import build_library

    t0 = time.time()
    out, n = build_library(args.spec, args.out, progress=None if args.quiet else sys.stdout,
                           force=args.force)
    if not args.quiet:
        print(f"built {n} kernels into {out} in {time.time() - t0:.1f} s")
    return 0


def cmd_conventions(args) -> int:
    """``pgagen conventions``: sign-convention checks or a comparison of two profiles."""
    from pgagen import conventions as C

    dims = C.parse_dims(args.dims)
    if args.compare:
        for name in args.compare:
            if name not in PROFILES:
                raise UsageError(f"unknown profile '{name}' (known: {', '.join(PROFILES)})")
        res = [C.compare(args.compare[0], args.compare[1], d) for d in dims]
        if args.format == "json":
            print(json.dumps(res, ensure_ascii=False))
        else:
            print("\n".join(C.format_compare(r) for r in res))
        return 0
    checks = args.checks or list(C.CHECKS)
    for c in checks:
        if c not in C.CHECKS:
            raise UsageError(f"unknown check '{c}' (known: {', '.join(C.CHECKS)})")
    rep = C.report(dims, args.profiles or list(PROFILES), checks)
    if args.format == "json":
        print(json.dumps(rep, ensure_ascii=False))
    else:
        print(C.format_report(rep))
    return 1 if rep["failed"] else 0


def cmd_verify(args) -> int:
    """``pgagen verify``: compile and run a folder's kernels against the reference."""
    from pgagen.verify.cli import main_verify

    return main_verify(args)


def cmd_bench(args) -> int:
    """``pgagen bench``: the benchmark tables."""
    from pgagen.bench import main_bench

    return main_bench(args)


def cmd_serve(args) -> int:
    """``pgagen serve``: the HTTP API and the playground."""
    from pgagen.serve import main_serve

    return main_serve(args)


COMMANDS = {"serve": cmd_serve, "table": cmd_table, "derive": cmd_derive, "count": cmd_count, "gen": cmd_gen,
            "build": cmd_build, "verify": cmd_verify, "bench": cmd_bench,
            "conventions": cmd_conventions}
