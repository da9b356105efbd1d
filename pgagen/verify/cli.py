"""Verify stage: the options and the entry point of ``pgagen verify DIR``.
"""

from __future__ import annotations

import argparse
import sys

from pgagen.verify.driver import verify_dir
from pgagen.verify.model import DEFAULT_SAMPLES, VerifyError


def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `pgagen verify`, for the CLI's subparser."""
    parser.add_argument("dir", metavar="DIR", help="folder holding manifest.json")
    parser.add_argument("--lang", default=None,
                        help="comma-separated languages to check: c,rust,glsl,python "
                             "(default: every emitted one)")
    parser.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                        help=f"random samples per kernel (default {DEFAULT_SAMPLES})")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    return parser


def main_verify(args=None) -> int:
    """`pgagen verify DIR [--lang ...]`: 0 iff every kernel passed in every language,
    1 if any failed, 2 if the folder or options are unusable.  ``args`` is an argparse
    namespace (with ``dir``, ``lang`` and optionally ``samples``/``seed``) or a list of
    command-line strings."""
    if args is None or isinstance(args, (list, tuple)):
        parser = add_arguments(argparse.ArgumentParser(prog="pgagen verify"))
        args = parser.parse_args(args)
    path = next((getattr(args, a) for a in ("dir", "DIR", "path", "directory")
                 if getattr(args, a, None)), None)
    if path is None:
        print("pgagen: error: verify needs DIR", file=sys.stderr)
        return 2
    samples = getattr(args, "samples", None) or DEFAULT_SAMPLES
    seed = getattr(args, "seed", None) or 0
    try:
        report = verify_dir(path, langs=getattr(args, "lang", None), samples=samples,
                            seed=seed, out=sys.stdout)
    except VerifyError as exc:
        print(f"pgagen: error: {exc}", file=sys.stderr)
        return 2
    return 0 if report.ok else 1
