"""Kernel-library spec files for ``pgagen build`` (TOML, read with tomllib).

A spec has one ``[library]`` table and any number of kernels, listed one by one or produced
by generator tables::

    [library]
    name = "pga3d"            # file stem and C/GLSL prefix
    dim = 3
    profile = "dorst-dekeninck-2022"   # optional
    scalar = "double"         # float | double (C and Rust)
    langs = ["c", "rust", "glsl", "python"]
    out = "pga3d"             # output folder, relative to the spec file
    packages = ["rust", "cmake", "python"]   # optional: Cargo.toml (+ the crate's tests),
                              # CMakeLists.txt (INTERFACE target), pyproject.toml
    version = "0.1.0"         # optional: the packages' version (default: pgagen's)

    [[kernel]]                # one kernel
    name = "motor_point"
    expr = "M >> P"
    in = ["M:motor", "P:point"]
    assume = ["M:normalized", "P:unit"]
    batch = true              # optional: also <name>_setup/_apply/_batch (per-element: the
                              # last input, or a list of input names)

    [[products]]              # op_<kindA>_<kindB> for every op and pair: expr "op(a, b)"
    ops = ["gp", "wedge", "join", "lc"]
    kinds = ["plane", "line", "point"]
    assume = ["unit"]         # optional, applied to inputs where it makes sense

    [[sandwiches]]            # <versor>_on_<kind> = "V >> X", V normalized
    versors = ["motor", "rotor"]
    kinds = ["plane", "line", "point", "direction"]

    [[unary]]                 # <op>_<kind> = "op(X)"
    ops = ["norm", "vnorm", "hodge", "normalize"]
    kinds = ["motor", "line"]

Generated kernels whose result is identically zero (e.g. the wedge of two 3D points) are
skipped and reported; a listed ``[[kernel]]`` that is zero is an error.
"""

from __future__ import annotations

import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib  # type: ignore

from pgagen.derive.evaluate import parse_assumptions, parse_inputs
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.frontend.expr import parse
from pgagen.core.kinds import check_kind

LIB_KEYS = {"name", "dim", "profile", "scalar", "langs", "out", "packages", "version"}


class SpecError(ValueError):
    pass


def load_spec(path: str | os.PathLike) -> tuple[dict, list[tuple[KernelSpec, bool]]]:
    """(library table, [(kernel spec, required)]) — required=False for generated ones."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError(f"spec file not found: {path}") from None
    return parse_spec(text, path)


def parse_spec(text: str | dict, path: str | os.PathLike = "spec.toml"):
    """load_spec of TOML text (or of its tables as a dict); ``path`` only names it."""
    try:
        data = text if isinstance(text, dict) else tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SpecError(f"{path}: {err}") from None
    lib = data.get("library")
    if not isinstance(lib, dict) or "name" not in lib or "dim" not in lib:
        raise SpecError(f"{path}: needs a [library] table with name and dim")
    unknown = set(lib) - LIB_KEYS
    if unknown:
        raise SpecError(f"{path}: unknown [library] key(s): {', '.join(sorted(unknown))}")
    try:                                      # emit/packages.py
        from pgagen.emit.packages import check_packages, check_version

        check_packages(lib.get("packages", []),
                       lib.get("langs", ["c", "rust", "glsl", "python"]))
        check_version(lib.get("version", "0.1.0"))
    except ValueError as err:
        raise SpecError(f"{path}: [library] {err}") from None
    extra = set(data) - {"library", "kernel", "products", "sandwiches", "unary"}
    if extra:
        raise SpecError(f"{path}: unknown table(s): {', '.join(sorted(extra))}")
    dim, profile = int(lib["dim"]), lib.get("profile", "dorst-dekeninck-2022")
    specs: list[tuple[KernelSpec, bool]] = []

    def add(name, expr, ins, assume, required):
        try:
            inputs = parse_inputs(ins)
            for _, kind in inputs:      # fail before any compile progress is printed
                check_kind(kind, dim)
            parse(expr)
            specs.append((KernelSpec(name, expr, dim, inputs,
                                     parse_assumptions(assume), profile), required))
        except ValueError as err:
            raise SpecError(f"{path}: kernel '{name}': {err}") from None

    for k in data.get("kernel", []):
        missing = {"name", "expr", "in"} - set(k)
        if missing:
            raise SpecError(f"{path}: a [[kernel]] lacks {', '.join(sorted(missing))}")
        add(k["name"], k["expr"], k["in"], k.get("assume", []), True)
        if k.get("batch"):
            b = k["batch"]
            if not (b is True or (isinstance(b, list) and all(isinstance(x, str) for x in b))):
                raise SpecError(f"{path}: kernel '{k['name']}': batch must be true or a list "
                                "of per-element input names")
            lib.setdefault("_batch", {})[k["name"]] = None if b is True else b
    for g in data.get("products", []):
        for op in g["ops"]:
            for ka in g["kinds"]:
                for kb in g["kinds"]:
                    ass = [f"{n}:{w}" for w in g.get("assume", []) for n, kk in
                           (("a", ka), ("b", kb)) if w != "unit" or kk == "point"]
                    add(f"{op}_{ka}_{kb}", f"{op}(a, b)", [f"a:{ka}", f"b:{kb}"], ass, False)
    for g in data.get("sandwiches", []):
        for v in g["versors"]:
            for x in g["kinds"]:
                add(f"{v}_on_{x}", "V >> X", [f"V:{v}", f"X:{x}"], ["V:normalized"], False)
    for g in data.get("unary", []):
        for op in g["ops"]:
            for kd in g["kinds"]:
                add(f"{op}_{kd}", f"{op}(X)", [f"X:{kd}"], [], False)
    names = [s.name for s, _ in specs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise SpecError(f"{path}: duplicate kernel name(s): {', '.join(dup)}")
    return lib, specs


def _compile(item: tuple[KernelSpec, bool]):
    spec, required = item
    try:
        return compile_kernel(spec), None
    except ValueError as err:
        return None, str(err).splitlines()[0]


def compile_all(specs: list[tuple[KernelSpec, bool]], progress=None, jobs: int | None = None):
    """Compile kernels (in parallel on the machine's cores); order is the spec's order."""
    jobs = jobs or min(len(specs), os.cpu_count() or 1)
    kernels, skipped = [], []
    results = []
    if jobs > 1 and len(specs) > 4:
        with ProcessPoolExecutor(jobs) as pool:
            for i, r in enumerate(pool.map(_compile, specs, chunksize=1)):
                results.append(r)
                _progress(progress, i + 1, len(specs), specs[i][0].name)
    else:
        for i, s in enumerate(specs):
            results.append(_compile(s))
            _progress(progress, i + 1, len(specs), s[0].name)
    if progress is not None and getattr(progress, "isatty", lambda: False)():
        progress.write("\n")
    for (spec, required), (kernel, err) in zip(specs, results):
        if kernel is not None:
            kernels.append(kernel)
        elif required or "identically zero" not in err:
            raise SpecError(f"kernel '{spec.name}': {err}")
        else:
            skipped.append(spec.name)
    return kernels, skipped


def _progress(stream, i: int, n: int, name: str) -> None:
    if stream is None:
        return
    if getattr(stream, "isatty", lambda: False)():
        stream.write(f"\r[{i}/{n}] {name[:60]:60s}")
        stream.flush()
    elif i == n or i % 50 == 0:
        stream.write(f"[{i}/{n}] compiled\n")


def library_files(lib: dict, specs, command: str, progress=None, jobs: int | None = None):
    """(file name -> text, skipped kernel names): what ``pgagen build`` writes for a spec."""
    from pgagen.emit.library import render_library
    from pgagen.optimize.batch import compile_batch

    kernels, skipped = compile_all(specs, progress, jobs)
    langs = lib.get("langs", ["c", "rust", "glsl", "python"])
    batches = [compile_batch(k.spec, lib["_batch"][k.spec.name], kernel=k)
               for k in kernels if k.spec.name in lib.get("_batch", {})]
    files = render_library(kernels, lib["name"], langs, lib.get("scalar", "double"),
                           command, batches, lib.get("packages", ()), lib.get("version"))
    if "rust" in lib.get("packages", ()):     # the crate's reference test; goes to build.py
        from pgagen.emit.library import rustfmt
        from pgagen.emit.packages import CRATE_SAMPLES, CRATE_SEED, add_reference_tests
        from pgagen.verify.cases import reference_cases

        files = add_reference_tests(files, *reference_cases(
            json.loads(files["manifest.json"]), CRATE_SAMPLES, CRATE_SEED), fmt=rustfmt)
    return files, skipped


def build_library(path: str | os.PathLike, out: str | None = None, progress=sys.stderr):
    from pgagen.emit.library import write_atomically

    lib, specs = load_spec(path)
    files, skipped = library_files(lib, specs, f"build {Path(path).name}", progress)
    target = Path(out) if out else Path(path).resolve().parent / lib.get("out", lib["name"])
    if progress is not None and skipped:
        progress.write(f"skipped {len(skipped)} identically-zero kernels: "
                       f"{', '.join(skipped)}\n")
    return write_atomically(files, target), len(specs) - len(skipped)
