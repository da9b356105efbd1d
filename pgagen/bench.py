"""Bench stage, ``pgagen bench``: a thin loader of the harness in the top-level ``bench/``
folder.

The harness (C, Rust and Python timings, op counts, generation time by dimension) lives in
``bench/`` beside the ``pgagen`` package, as docs/design.md lays out; it is not installed as a
package of its own (a top-level ``bench`` module would clash with others), so this module
loads it by path: ``$PGAGEN_BENCH_DIR`` if set, else ``<checkout>/bench`` (a source checkout
or an editable install).  A wheel install without the folder gets a one-line error.
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

MODULE = "pgagen_bench"


def bench_dir() -> Path:
    """The harness folder: ``$PGAGEN_BENCH_DIR``, else ``bench/`` beside the package."""
    env = os.environ.get("PGAGEN_BENCH_DIR")
    return Path(env) if env else Path(__file__).resolve().parents[1] / "bench"


def load(name: str = "harness"):
    """The harness package's module ``name`` (bench/<name>.py), imported once."""
    if MODULE not in sys.modules:
        root = bench_dir()
        init = root / "__init__.py"
        if not init.is_file():
            raise RuntimeError(f"bench: the harness folder {root} is missing (pgagen bench "
                               "needs a source checkout; or set PGAGEN_BENCH_DIR)")
        spec = importlib.util.spec_from_file_location(MODULE, init,
                                                      submodule_search_locations=[str(root)])
        mod = importlib.util.module_from_spec(spec)
        sys.modules[MODULE] = mod
        spec.loader.exec_module(mod)
    return importlib.import_module(f"{MODULE}.{name}")


def add_arguments(ap) -> None:
    """The command's options (here, so that --help needs no harness)."""
    ap.add_argument("--format", default="text", choices=("text", "json"),
                    help="output format: text or json (default text)")
    ap.add_argument("--quick", action="store_true", help="N = 4096 only (under 60 s)")
    ap.add_argument("--reps", type=int, default=None, help="interleaved repetitions")
    ap.add_argument("--langs", "--lang", dest="lang", default="c,rust,python",
                    help="languages timed (c always; rust, python optional)")
    ap.add_argument("--no-generation", action="store_true",
                    help="skip the generation time by dimension")
    ap.add_argument("--no-counts", action="store_true", help="skip the op-count table")


def main_bench(args) -> int:
    """``pgagen bench``: run the harness's ``main_args`` on the parsed options."""
    return load().main_args(args)
