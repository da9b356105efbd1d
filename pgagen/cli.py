"""The cli stage, the command line (docs/design.md §8): table, derive, count, gen, build, verify,
conventions, serve.

Every error is one line on stderr (``pgagen: error: ...``; the early checks of ``gen`` and
``build`` print one such line per problem found), exit status 2, and no file written; Ctrl-C
ends with one line and exit status 130.  A misspelt command, choice, kind, function or
profile gets the closest known name as a hint.  Commands that derive run
under the budgets of :mod:`pgagen.budget` (``--timeout``, ``--max-terms``); commands that
write follow the ownership rule of :mod:`pgagen.emit.writer` (``--force``).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time

from pgagen import __version__, budget
from pgagen.core.profiles import DEFAULT_PROFILE, PROFILES
from pgagen.core.targets import DEFAULT_LANGUAGES, LANGUAGES, VARIANTS, file_name
from pgagen.frontend.problems import Problems, did_you_mean, problem_lines
from pgagen.requests import (PRODUCTS, compile_request, count_table, derive_lines,
                             error_message, gen_files, kernel_spec, library_prefix,
                             one_line, product_table)


class UsageError(Exception):
    """A bad command line (argparse's message, one line)."""


_INVALID_CHOICE = re.compile(r"argument (\S+): invalid choice: '([^']*)' \(choose from (.*)\)")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise UsageError(usage_message(message))


def usage_message(message: str) -> str:
    """argparse's message in pgagen's words: a misspelt command or choice gets the closest
    known one; a missing command lists the commands."""
    if message.startswith("the following arguments are required: command"):
        return (f"name a command: {', '.join(COMMANDS)} (pgagen --help for what each "
                "does)")
    m = _INVALID_CHOICE.match(message)
    if not m:
        return message
    arg, word, choices = m.groups()
    known = [c.strip().strip("'") for c in choices.split(",")]
    what = "command" if arg == "command" else f"value for {arg}"
    return f"unknown {what} '{word}'{did_you_mean(word, known)} (known: {', '.join(known)})"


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


def _budget_options(p: argparse.ArgumentParser,
                    timeout: float = budget.DEFAULT_TIMEOUT) -> None:
    p.add_argument("--timeout", type=_positive(float), default=timeout,
                   metavar="SECONDS", help=f"time budget of the command (default {timeout:g} s)")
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
                   metavar="PROFILE", help="sign-convention profile: "
                   f"{', '.join(sorted(PROFILES))} (default {DEFAULT_PROFILE})")
    _budget_options(p)


def _batch_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--batch", nargs="?", const="", default=None, metavar="NAMES",
                   help="also split into a per-versor setup and a per-element apply; NAMES "
                        "(comma-separated) are the per-element inputs (default: the last)")


def _batch_names(args) -> list[str] | None:
    """--batch NAMES as a list (empty: the default per-element input), None without it."""
    return None if args.batch is None else [x for x in args.batch.split(",") if x]


def _langs_option(p: argparse.ArgumentParser, default: str) -> None:
    p.add_argument("--langs", "--lang", dest="langs", action="append", default=None,
                   metavar="LANG[,LANG]", help=f"languages: {', '.join(LANGUAGES)}, "
                   f"comma-separated or repeated, as the spec's langs (default: {default})")


def _langs(args, default: list[str]) -> tuple[list[str], list[str]]:
    """(the known languages of --langs, or without it default; one problem line per
    unknown one)."""
    langs = [x.strip() for v in (args.langs or []) for x in v.split(",") if x.strip()]
    bad = [f"unknown language '{x}'{did_you_mean(x, LANGUAGES)} (known: "
           f"{', '.join(LANGUAGES)})" for x in langs if x not in LANGUAGES]
    if args.langs and not langs:
        bad.append(f"--langs names no language (known: {', '.join(LANGUAGES)})")
    known = [x for x in dict.fromkeys(langs) if x in LANGUAGES]
    return (known if args.langs else list(default)), bad


def _serve_options(p: argparse.ArgumentParser) -> None:
    """The options of ``pgagen serve`` (its own per-request budget: --timeout)."""
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=int, default=8000, help="port to listen on (default 8000)")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--max-workers", type=int, default=None,
                   help="with spares while all are busy with long jobs (default workers + 1)")
    p.add_argument("--timeout", type=float, default=budget.DEFAULT_TIMEOUT,
                   metavar="SECONDS", help="time budget of each request, as for the other "
                   f"commands (default {budget.DEFAULT_TIMEOUT:g} s)")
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
                   choices=("critical", "error", "warning", "info", "debug"),
                   help="uvicorn's log level (default warning)")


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
    ap.add_argument("--version", action="version", version=f"pgagen {__version__}",
                    help="print pgagen's version and exit")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("table", help="Cayley / product / Hodge table of basis blades")
    _common(p, expr=False)
    p.add_argument("--product", default="gp", choices=PRODUCTS, metavar="PRODUCT",
                   help=f"the product tabled: {', '.join(PRODUCTS)} (default gp)")
    _format_option(p, ("text", "json", "markdown"))
    p = sub.add_parser("derive", help="print each output blade with its coefficient")
    _common(p)
    p = sub.add_parser("count", help="operation counts, naive vs optimized")
    _common(p)
    _batch_option(p)
    _format_option(p, ("text", "json"))
    p = sub.add_parser("gen", help="emit one kernel in C, Rust, GLSL and Python")
    _gen_options(p)
    p = sub.add_parser("build", help="build a kernel library from a TOML spec")
    p.add_argument("spec", metavar="SPEC.toml", help="the library's spec file")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder (default: the spec's out, beside the spec)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    _budget_options(p, budget.BUILD_TIMEOUT)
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
    p.add_argument("--verbose", action="store_true",
                   help="print every check of every dimension and profile (default: a "
                        "one-screen summary)")
    _format_option(p, ("text", "json"))
    _budget_options(p)
    p = sub.add_parser("verify", help="check every emitted kernel against the reference")
    p.add_argument("dir", metavar="DIR", help="a folder pgagen generated")
    _langs_option(p, "every language of the folder")
    p.add_argument("--samples", type=int, default=64,
                   help="random inputs per kernel and language (default 64)")
    p = sub.add_parser("bench", help="C/Rust/Python timings vs the SoA affine loop; op counts")
    from pgagen.bench import add_arguments as bench_arguments

    bench_arguments(p)
    _serve_options(sub.add_parser("serve", help="the HTTP API and the playground (needs "
                                                 "pgagen[serve])"))
    return ap


def _format_option(p: argparse.ArgumentParser, formats: tuple[str, ...]) -> None:
    p.add_argument("--format", default="text", choices=formats,
                   help=f"output format: {', '.join(formats)} (default text)")


def _gen_options(p: argparse.ArgumentParser) -> None:
    """The options of ``pgagen gen``."""
    _common(p)
    _batch_option(p)
    _langs_option(p, ", ".join(DEFAULT_LANGUAGES))
    p.add_argument("--scalar", default="double", choices=("float", "double"),
                   help="scalar type of the C, C++ and Rust code (default double)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder: new, empty or written by pgagen before")
    p.add_argument("--stdout", action="store_true",
                   help="print the code of the one language --langs names instead of "
                        "writing a folder")
    p.add_argument("--name", default="kernel", help="kernel (function) name (default kernel)")
    p.add_argument("--prefix", default=None,
                   help="C/GLSL prefix and file stem (default pga<d>d)")
    _force_option(p)


#: commands that derive: they run under --timeout / --max-terms (pgagen.budget)
DERIVING = ("table", "derive", "count", "gen", "build", "conventions")


def _error(err: BaseException | str, status: int = 2) -> int:
    """One ``pgagen: error:`` line per problem of err."""
    if isinstance(err, Problems):
        lines = problem_lines(err)
    else:
        lines = [err if isinstance(err, str) else error_message(err)]
    for line in lines:
        print(f"pgagen: error: {one_line(line)}", file=sys.stderr)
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
        return _error(err)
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


def _checked(problems: list[str], check, *args):
    """check(*args), or None with its problem lines added to problems."""
    try:
        return check(*args)
    except ValueError as err:
        problems.extend(problem_lines(err) if isinstance(err, Problems)
                        else [error_message(err)])
        return None


def gen_problems(args, langs: list[str]) -> tuple[object, list[str]]:
    """(the kernel spec, every problem of a ``gen`` request), checked before any algebra:
    the kernel's names, kinds and expression, the prefix, the collisions among the names
    the library generates, and the output folder."""
    from pgagen.build import output_problems
    from pgagen.frontend.spec import check_library_names

    problems: list[str] = []
    spec = _checked(problems, _spec, args, args.name)
    prefix = _checked(problems, library_prefix, args.prefix, args.dim)
    if spec is not None and prefix is not None:
        batch = _batch_names(args)
        problems += check_library_names(prefix, [spec], {} if batch is None
                                        else {spec.name: batch or None})
    if args.stdout:
        if len(langs) > 1:
            problems.append(f"--stdout prints one language's code; --langs names "
                            f"{len(langs)}: pass one of {', '.join(langs)}")
    elif args.out is None:
        problems.append("name the output folder with --out DIR, or print the code with "
                        "--stdout --langs LANG")
    elif prefix is not None:
        problems += _checked(problems, output_problems, args.out, prefix, langs,
                             args.force) or []
    return spec, problems


def cmd_gen(args) -> int:
    """``pgagen gen``: one kernel in every language, into an owned folder (or one
    language's code on stdout)."""
    from pgagen.emit.writer import write_library
    from pgagen.frontend import names

    langs, problems = _langs(args, list(DEFAULT_LANGUAGES))
    spec, more = gen_problems(args, langs)
    if problems + more:             # everything found before any derivation, together
        raise Problems(problems + more)
    k, batches = compile_request(spec, _batch_names(args))
    _warn(k)
    files = gen_files(k, batches, langs, args.scalar, args.prefix)
    if args.stdout:
        prefix = library_prefix(args.prefix, args.dim)
        sys.stdout.write(files[file_name(VARIANTS[langs[0]][0], prefix)])
        return 0
    written = write_library(files, args.out, args.force)
    print(f"wrote {', '.join(sorted(files))} to {written}")
    for lang, sym in names.renamed(args.name).items():
        print(f"note: kernel '{args.name}' is '{sym}' in {lang} (a reserved word there)")
    return 0


def cmd_build(args) -> int:
    """``pgagen build``: a library from a spec file (:mod:`pgagen.build`)."""
    from pgagen.build import build_library, plural

    t0 = time.time()
    out, n = build_library(args.spec, args.out, progress=None if args.quiet else sys.stdout,
                           force=args.force)
    if not args.quiet:
        print(f"built {plural(n, 'kernel')} into {out} in {time.time() - t0:.1f} s")
    return 0


def cmd_conventions(args) -> int:
    """``pgagen conventions``: sign-convention checks or a comparison of two profiles."""
    from pgagen import conventions as C

    dims = C.parse_dims(args.dims)
    if args.compare:
        for name in args.compare:
            if name not in PROFILES:
                raise UsageError(f"unknown profile '{name}'{did_you_mean(name, PROFILES)} "
                                 f"(known: {', '.join(PROFILES)})")
        res = [C.compare(args.compare[0], args.compare[1], d) for d in dims]
        if args.format == "json":
            print(json.dumps(res, ensure_ascii=False))
        else:
            print("\n".join(C.format_compare(r) for r in res))
        return 0
    checks = args.checks or list(C.CHECKS)
    for c in checks:
        if c not in C.CHECKS:
            raise UsageError(f"unknown check '{c}'{did_you_mean(c, C.CHECKS)} (known: "
                             f"{', '.join(C.CHECKS)})")
    rep = C.report(dims, args.profiles or list(PROFILES), checks)
    if args.format == "json":
        print(json.dumps(rep, ensure_ascii=False))
    else:
        print((C.format_report if args.verbose else C.format_summary)(rep))
    return 1 if rep["failed"] else 0


def cmd_verify(args) -> int:
    """``pgagen verify``: compile and run a folder's kernels against the reference."""
    from pgagen.verify.cli import main_verify

    if args.langs is not None:      # the verifier's option name
        args.lang = ",".join(x for v in args.langs for x in v.split(","))
    return main_verify(args)


def cmd_bench(args) -> int:
    """``pgagen bench``: the benchmark tables."""
    from pgagen.bench import main_bench

    return main_bench(args)


def cmd_serve(args) -> int:
    """``pgagen serve``: the HTTP API and the playground."""
    from pgagen.serve import main_serve

    return main_serve(args)


COMMANDS = {"table": cmd_table, "derive": cmd_derive, "count": cmd_count, "gen": cmd_gen,
            "build": cmd_build, "verify": cmd_verify, "conventions": cmd_conventions,
            "bench": cmd_bench, "serve": cmd_serve}
