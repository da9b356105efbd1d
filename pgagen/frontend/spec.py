"""The frontend's spec schema for ``pgagen build``: TOML -> a validated :class:`LibrarySpec`.

Parsing only (no derivation; :mod:`pgagen.build` compiles and writes).  Every field is
checked for its type, required and unknown keys are reported with the file name and the
key, and names follow :mod:`pgagen.frontend.names`; any failure is one :class:`SpecError` line.

A spec has one ``[library]`` table and any number of kernels, listed one by one or produced
by generator tables::

    [library]
    name = "pga3d"            # identifier: file stem and C/GLSL prefix
    dim = 3                   # integer 1..8
    profile = "dorst-dekeninck-2022"   # optional
    scalar = "double"         # float | double (C and Rust)
    langs = ["c", "rust", "glsl", "python"]   # optional (this default); also "cuda"
    out = "pga3d"             # output folder, relative, inside the spec's folder
    packages = ["rust", "cmake", "python"]   # optional: Cargo.toml (+ <name>_abi_test.rs),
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
    batch = true              # optional: batch forms of each (per element: X)

    [[unary]]                 # <op>_<kind> = "op(X)"
    ops = ["norm", "vnorm", "hodge", "normalize"]
    kinds = ["motor", "line"]

Generated kernels whose result is identically zero (e.g. the wedge of two 3D points) are
skipped and reported; a listed ``[[kernel]]`` that is zero is an error.

Every kernel table is checked, and every problem found is reported together (one line
each, :class:`pgagen.frontend.problems.Problems`): a bad row, name or kind does not hide
the next one.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path, PurePosixPath, PureWindowsPath

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib  # type: ignore

from pgagen.budget import check_dim
from pgagen.core.kinds import BASE_KINDS, check_kind, kind_names, lookup
from pgagen.core.ops import OPS
from pgagen.core.profiles import DEFAULT_PROFILE, PROFILES, algebra
from pgagen.core.targets import DEFAULT_LANGUAGES, LANGUAGES, PACKAGES, SCALARS
from pgagen.frontend import names as N
from pgagen.frontend.expr import ExprError, canonical, name_position, names as expr_names, parse
from pgagen.frontend.problems import Problems, did_you_mean, problem_lines

ASSUMPTIONS = ("normalized", "unit")
#: the operations a [[products]] / [[unary]] table may name (the registry, aliases included)
BINARY_OPS = tuple(n for op in OPS if op.arity[0] <= 2 <= op.arity[1] and op.name != "grade"
                   for n in (op.name,) + op.aliases)
UNARY_OPS = tuple(n for op in OPS if op.arity[0] <= 1 <= op.arity[1]
                  for n in (op.name,) + op.aliases)
#: table -> {key: (type description, required)}
SCHEMA: dict[str, dict[str, tuple[str, bool]]] = {
    "library": {"name": ("identifier", True), "dim": ("integer 1..8", True),
                "profile": ("profile name", False), "scalar": ("float | double", False),
                "langs": ("list of languages", False), "out": ("relative folder", False),
                "packages": ("list of rust | cmake | python", False),
                "version": ("version string", False)},
    "kernel": {"name": ("identifier", True), "expr": ("expression string", True),
               "in": ("list of NAME:KIND strings", True),
               "assume": ("list of NAME:normalized|unit strings", False),
               "batch": ("true or a list of input names", False)},
    "products": {"ops": ("list of binary operations", True), "kinds": ("list of kinds", True),
                 "assume": ("list of normalized|unit", False)},
    "sandwiches": {"versors": ("list of kinds", True), "kinds": ("list of kinds", True),
                   "batch": ("true (batch forms of each, per element: X)", False)},
    "unary": {"ops": ("list of unary operations", True), "kinds": ("list of kinds", True)},
}


class SpecError(Problems):
    """A spec that does not follow the schema (one line per problem: file, table, key).
    Characters that do not print (a newline or a lone surrogate in a quoted key) are shown
    escaped."""

    def __init__(self, message: str | list[str]):
        lines = [message] if isinstance(message, str) else message
        super().__init__(["".join(c if c.isprintable() else
                                  c.encode("unicode_escape", "backslashreplace").decode()
                                  for c in line) for line in lines])


@dataclass
class KernelSpec:
    """What to compile: a named expression with typed inputs and assumptions.

    :func:`kernel_spec` makes ``expr`` the canonical text
    (:func:`pgagen.frontend.expr.canonical`), the only form outputs carry, and keeps the
    text as given in ``source``, parsed again only so that errors name its columns."""

    name: str
    expr: str
    dim: int
    inputs: list[tuple[str, str]]
    assumptions: list[tuple[str, str]] = field(default_factory=list)
    profile: str = DEFAULT_PROFILE
    source: str | None = field(default=None, compare=False, repr=False)


@dataclass
class LibrarySpec:
    """A validated spec: library settings and its kernels (required=False: generated)."""
    path: Path
    name: str
    dim: int
    profile: str = DEFAULT_PROFILE
    scalar: str = "double"
    langs: list[str] = field(default_factory=lambda: list(DEFAULT_LANGUAGES))
    out: str | None = None                  # as written in the spec (relative)
    packages: list[str] = field(default_factory=list)   # ready packages (emit/packages.py)
    version: str | None = None              # the packages' version (None: pgagen's)
    kernels: list[tuple[KernelSpec, bool]] = field(default_factory=list)
    batch: dict[str, list[str] | None] = field(default_factory=dict)

    def out_dir(self) -> Path:
        """The spec's output folder: ``out`` (default: the library name) resolved inside
        the spec's folder; SpecError if it would leave it."""
        return resolve_spec_out(self.path, self.out if self.out is not None else self.name)


def resolve_spec_out(spec_path: Path, out: str) -> Path:
    """A spec's ``out``: a relative folder strictly inside the spec's folder."""
    where = f"{spec_path}: [library] key 'out'"
    if not out.strip():
        raise SpecError(f"{where}: is empty; name a folder inside the spec's folder")
    if out.startswith("~"):
        raise SpecError(f"{where}: '{out}' starts with '~', which is not expanded; use a "
                        "folder relative to the spec")
    parts = PurePosixPath(out).parts
    if PurePosixPath(out).is_absolute() or PureWindowsPath(out).is_absolute() or \
            ".." in parts or "\\" in out:
        raise SpecError(f"{where}: '{out}' must be a relative folder inside the spec's "
                        "folder (no absolute path, no '..'); use --out to write elsewhere")
    base = spec_path.resolve().parent
    target = (base / out).resolve()
    if target == base or base not in target.parents:
        raise SpecError(f"{where}: '{out}' does not name a folder inside the spec's folder")
    return target


def check_text(value: object, where: str) -> None:
    """Every string in ``value`` (nested lists and tables, their keys too) is Unicode text a
    file can hold; a lone surrogate (e.g. JSON's ``"\\ud800"``) is a one-line ValueError
    naming where it is, without echoing it."""
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError as err:
            raise ValueError(f"{where}: character {err.start + 1} is the lone surrogate "
                             f"U+{ord(value[err.start]):04X}, which is not UTF-8 text"
                             ) from None
    elif isinstance(value, dict):
        for k, v in value.items():
            check_text(k, f"a key of {where}" if where else "a table name")
            check_text(v, f"{where}.{k}" if where else str(k))
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            check_text(v, f"{where}[{i}]")


def _where(path, table: str, i: int | None, name: object = None) -> str:
    if i is None:
        return f"{path}: [{table}]"
    label = f" ('{name}')" if isinstance(name, str) else ""
    return f"{path}: [[{table}]] #{i + 1}{label}"


def _check_keys(where: str, table: str, data: dict) -> None:
    known = SCHEMA[table]
    for key in data:
        if key not in known:
            raise SpecError(f"{where}: unknown key '{key}' (known: {', '.join(known)})")
    for key, (_, required) in known.items():
        if required and key not in data:
            raise SpecError(f"{where}: missing key '{key}'")


def _str(where: str, key: str, value: object, choices=None) -> str:
    if not isinstance(value, str):
        raise SpecError(f"{where}: key '{key}' must be a string, got {_typename(value)}")
    if choices is not None and value not in choices:
        raise SpecError(f"{where}: key '{key}': unknown value '{value}'"
                        f"{did_you_mean(value, choices)} (known: {', '.join(choices)})")
    return value


def _str_list(where: str, key: str, value: object, choices=None,
              nonempty: bool = True) -> list[str]:
    if not isinstance(value, list):
        raise SpecError(f"{where}: key '{key}' must be a list of strings, got "
                        f"{_typename(value)}" + (f" (write [{value!r}])"
                                                 if isinstance(value, str) else ""))
    if nonempty and not value:
        raise SpecError(f"{where}: key '{key}' is an empty list")
    for x in value:
        _str(where, key, x, choices)
    dup = sorted({x for x in value if value.count(x) > 1})
    if dup:
        raise SpecError(f"{where}: key '{key}' lists {', '.join(dup)} twice")
    return list(value)


def _typename(value: object) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
            list: "a list", dict: "a table"}.get(type(value), type(value).__name__)


def _read(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError(f"spec file not found: {path}") from None
    except (OSError, UnicodeDecodeError) as err:
        raise SpecError(f"cannot read spec file {path}: {err}") from None
    return _toml(text, path)


def _toml(text: str, path) -> dict:
    """TOML text -> its tables; any failure, a too deeply nested array too, one SpecError."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SpecError(f"{path}: {err}") from None
    except RecursionError:
        raise SpecError(f"{path}: arrays or tables nested too deeply") from None


def load_spec(path: str | os.PathLike, problems: list[str] | None = None) -> LibrarySpec:
    """Read and validate a spec file (no derivation); ``problems`` as for
    :func:`parse_spec`."""
    return parse_spec(_read(Path(path)), path, problems)


def parse_spec(text: str | dict, path: str | os.PathLike = "spec.toml",
               problems: list[str] | None = None) -> LibrarySpec:
    """Validate a spec given as TOML text or as its tables (a dict); ``path`` names it in
    messages and anchors its ``out``.  The problems of the kernel tables and names are
    collected: raised together as one SpecError, or, given a ``problems`` list, appended to
    it (with the spec of the rows that passed) so that a caller can add its own checks."""
    try:
        check_text(str(path), "the spec's file name")
    except ValueError as err:
        raise SpecError(str(err)) from None
    p = Path(path)
    try:
        check_text(text, "the spec text" if isinstance(text, str) else "")
    except ValueError as err:
        raise SpecError(f"{p}: {err}") from None
    data = _tables(text, p)
    spec = _library(p, data)
    found: list[str] = []
    ctx = _Kinds(spec, found)
    for table, read in (("kernel", _kernel), ("products", _products),
                        ("sandwiches", _sandwiches), ("unary", _unary)):
        _rows(p, table, data.get(table, []), read, spec, ctx)
    _check_names(p, spec, found)    # collisions among the kernels that parsed
    if problems is None and found:
        raise SpecError(found)
    if problems is not None:
        problems.extend(found)
    return spec


def _rows(p: Path, table: str, rows: list[dict], read: Callable, spec: LibrarySpec,
          ctx: _Kinds) -> None:
    """Read each row of a kernel table; a row's schema problem is collected and the next
    row still read."""
    for i, row in enumerate(rows):
        where = _where(p, table, i, row.get("name") if table == "kernel" else None)
        try:
            _check_keys(where, table, row)
            read(where, row, spec, ctx)
        except SpecError as err:
            ctx.found.extend(err.lines)


def _tables(text: str | dict, p: Path) -> dict:
    """The spec's tables (TOML parsed), only known ones."""
    if isinstance(text, str):
        data = _toml(text, p)
    elif isinstance(text, dict):
        data = text
    else:
        raise SpecError(f"{p}: a spec is TOML text or a table, got {_typename(text)}")
    for key in data:
        if key not in SCHEMA:
            raise SpecError(f"{p}: unknown table '{key}' (known: {', '.join(SCHEMA)})")
    return data


def _library(p: Path, data: dict) -> LibrarySpec:
    """The [library] table as an empty LibrarySpec; the kernel tables checked as arrays."""
    lib = data.get("library")
    if not isinstance(lib, dict):
        raise SpecError(f"{p}: needs a [library] table with name and dim")
    where = _where(p, "library", None)
    _check_keys(where, "library", lib)
    try:
        dim = check_dim(lib["dim"], "key 'dim'")
        name = N.check_prefix(lib["name"], "key 'name'")
    except ValueError as err:
        raise SpecError(f"{where}: {err}") from None
    spec = LibrarySpec(p, name, dim)
    if "profile" in lib:
        spec.profile = _str(where, "profile", lib["profile"], sorted(PROFILES))
    if "scalar" in lib:
        spec.scalar = _str(where, "scalar", lib["scalar"], SCALARS)
    if "langs" in lib:
        spec.langs = _str_list(where, "langs", lib["langs"], LANGUAGES)
    if "out" in lib:
        spec.out = _str(where, "out", lib["out"])   # confined where it is used: out_dir()
    if "packages" in lib:
        spec.packages = _str_list(where, "packages", lib["packages"], PACKAGES, False)
    if "version" in lib:
        spec.version = _str(where, "version", lib["version"])
    for table in ("kernel", "products", "sandwiches", "unary"):
        rows = data.get(table, [])
        if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
            raise SpecError(f"{p}: '{table}' must be an array of tables: write "
                            f"[[{table}]]")
    return spec


def _kernel(where: str, k: dict, spec: LibrarySpec, ctx: _Kinds) -> None:
    """A [[kernel]] table: one kernel, with its optional batch split."""
    kname = _str(where, "name", k["name"])
    expr = _str(where, "expr", k["expr"])
    ins = _str_list(where, "in", k["in"])
    assume = _str_list(where, "assume", k.get("assume", []), nonempty=False)
    ctx.add(where, kname, expr, ins, assume, True)
    if "batch" in k:
        b = k["batch"]
        if b is True:
            spec.batch[kname] = None
        elif b is not False:
            elems = _str_list(where, "batch", b)
            declared = [x.partition(":")[0] for x in ins]
            for e in elems:
                if e not in declared:
                    raise SpecError(f"{where}: key 'batch' names '{e}', which is not "
                                    "an input")
            spec.batch[kname] = elems


def _kinds(where: str, key: str, value: object, spec: LibrarySpec) -> list[str]:
    """A generator table's list of kinds, each known in the library's dimension."""
    kinds = _str_list(where, key, value)
    bad = [err for kd in kinds for err in _kind_problem(kd, spec.dim)]
    if bad:
        raise SpecError([f"{where}: key '{key}': {err}" for err in bad])
    return kinds


def _products(where: str, g: dict, spec: LibrarySpec, ctx: _Kinds) -> None:
    """A [[products]] table: every op on every pair of kinds."""
    ops = _str_list(where, "ops", g["ops"], BINARY_OPS)
    kinds = _kinds(where, "kinds", g["kinds"], spec)
    assume = _str_list(where, "assume", g.get("assume", []), ASSUMPTIONS, False)
    for op in ops:
        for ka in kinds:
            for kb in kinds:
                ass = [f"{n}:{w}" for w in assume for n, kk in (("a", ka), ("b", kb))
                       if w != "unit" or kk == "point"]
                ctx.add(where, f"{op}_{ka}_{kb}", f"{op}(a, b)", [f"a:{ka}", f"b:{kb}"],
                        ass, False)


def _sandwiches(where: str, g: dict, spec: LibrarySpec, ctx: _Kinds) -> None:
    """A [[sandwiches]] table: every versor on every kind, optionally batched."""
    if g.get("batch", False) not in (True, False):
        raise SpecError(f"{where}: key 'batch' must be true or false")
    for v in _kinds(where, "versors", g["versors"], spec):
        for x in _kinds(where, "kinds", g["kinds"], spec):
            ctx.add(where, f"{v}_on_{x}", "V >> X", [f"V:{v}", f"X:{x}"],
                    ["V:normalized"], False)
            if g.get("batch"):
                spec.batch[f"{v}_on_{x}"] = None


def _unary(where: str, g: dict, spec: LibrarySpec, ctx: _Kinds) -> None:
    """A [[unary]] table: every op on every kind."""
    for op in _str_list(where, "ops", g["ops"], UNARY_OPS):
        for kd in _kinds(where, "kinds", g["kinds"], spec):
            ctx.add(where, f"{op}_{kd}", f"{op}(X)", [f"X:{kd}"], [], False)


def _check_names(p: Path, spec: LibrarySpec, found: list[str]) -> None:
    """No duplicate kernel names; every generated symbol passes the names policy (every
    collision found is added to ``found``)."""
    names = [s.name for s, _ in spec.kernels]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        found.append(f"{p}: duplicate kernel name{'s' if len(dup) > 1 else ''}: "
                     f"{', '.join(dup)}")
        return
    found.extend(f"{p}: {line}" for line in
                 check_library_names(spec.name, [s for s, _ in spec.kernels], spec.batch))


def check_library_names(prefix: str, kernels: list[KernelSpec],
                        batch: dict[str, list[str] | None]) -> list[str]:
    """Every collision among the names a library of these kernels generates, one line
    each, checked before any derivation (the output types are checked again after)."""
    try:
        N.library_names(prefix, [N.KernelNames(s.name, tuple(n for n, _ in s.inputs),
                                               tuple(kd for _, kd in s.inputs), None,
                                               _batch_split(s, batch)) for s in kernels])
    except N.NameError_ as err:
        return problem_lines(err)
    return []


def _batch_split(s: KernelSpec, batch: dict):
    if s.name not in batch:
        return None
    elems = batch[s.name] or [s.inputs[-1][0]]
    return (tuple(n for n, _ in s.inputs if n not in elems), tuple(elems))


class _Kinds:
    """Adds one kernel of the spec, checked (see :func:`kernel_spec`); the problems of a
    kernel that does not pass go to ``found``."""

    def __init__(self, spec: LibrarySpec, found: list[str]):
        self.spec, self.found = spec, found

    def add(self, where: str, name: str, expr: str, ins: list[str], assume: list[str],
            required: bool) -> None:
        spec = self.spec
        try:
            k = kernel_spec(name, expr, spec.dim, ins, assume, spec.profile)
        except ValueError as err:
            self.found.extend(f"{where}: kernel '{name}': {line}"
                              for line in problem_lines(err))
            return
        spec.kernels.append((k, required))


@lru_cache(maxsize=None)
def _vocabulary(dim: int, profile: str) -> tuple[frozenset[str], frozenset[str]]:
    kinds = frozenset(n for n in BASE_KINDS if lookup(n, dim) is not None) | \
        frozenset(kind_names(dim))
    return kinds, frozenset(algebra(dim, profile).by_name)


def kernel_spec(name: str, expr: str, dim: int, ins: list[str], assume: list[str],
                profile: str = DEFAULT_PROFILE) -> KernelSpec:
    """One kernel request, checked cheaply before any derivation: dimension, profile,
    names (identifier policy), kinds, assumptions, the expression's syntax and the names it
    uses.  Every problem found is raised together (:class:`Problems`)."""
    for where, text in (("kernel name", name), ("expression", expr), ("inputs", ins),
                        ("assumptions", assume), ("profile", profile)):
        check_text(text, where)
    check_dim(dim)
    if profile not in PROFILES:
        raise ValueError(f"unknown profile '{profile}'{did_you_mean(profile, PROFILES)} "
                         f"(known: {', '.join(PROFILES)})")
    if not isinstance(expr, str):
        raise ValueError(f"expression must be a string, got {_typename(expr)}")
    found: list[ValueError | str] = []
    try:
        N.check_identifier(name, "kernel name", lower=True)
    except ValueError as err:
        found.append(err)
    kinds, blades = _vocabulary(dim, profile)
    inputs = parse_inputs(ins, kinds, blades, dim, found)
    assumptions = []
    if len(inputs) == len(ins):     # assumptions and names refer to the declared inputs
        try:
            assumptions = parse_assumptions(assume, [n for n, _ in inputs])
            text = canonical(expr)
            check_expression_names(parse(expr), [n for n, _ in inputs], dim, profile)
        except ValueError as err:
            found.append(err)
    if len(found) == 1 and isinstance(found[0], ValueError):
        raise found[0]              # one problem keeps its kind (an ExprError its column)
    if found:
        raise Problems([line for f in found for line in
                        (problem_lines(f) if isinstance(f, BaseException) else [f])])
    return KernelSpec(name, text, dim, inputs, assumptions, profile, source=expr)


def check_expression_names(tree, inputs: list[str], dim: int, profile: str) -> None:
    """Every name of an expression is a declared input or a blade of the algebra; an
    ExprError at the name's column otherwise (a blade of another dimension is named as
    such, anything else gets the ``--in`` hint and the closest name)."""
    _, blades = _vocabulary(dim, profile)
    for n in expr_names(tree):
        if n in inputs or n in blades:
            continue
        pos = name_position(tree, n)
        if _BLADE_RE.match(n):
            raise ExprError(f"R({dim},0,1) has no blade '{n}': its basis vectors are "
                            f"{', '.join(_basis_vectors(dim, profile))} (their products "
                            "name the other blades)", pos)
        raise ExprError(f"unknown name '{n}'{did_you_mean(n, [*inputs, *blades])}: declare "
                        f"an input with --in {n}:KIND", pos)


_BLADE_RE = re.compile(r"e[0-9]+\Z")


def _basis_vectors(dim: int, profile: str) -> list[str]:
    _, blades = _vocabulary(dim, profile)
    return sorted((b for b in blades if len(b) == 2 and b[0] == "e"), key=lambda b: b[1])


def _kind_problem(kind: str, dim: int) -> list[str]:
    """The kind registry's message for a kind unknown in dimension dim, with the closest
    kind name; empty for a known kind."""
    try:
        check_kind(kind, dim)
    except ValueError as err:
        hint = did_you_mean(kind, kind_names(dim))
        return [f"unknown kind '{kind}' in {dim}D{hint}" if hint else str(err)]
    return []


def parse_inputs(specs: list[str], kinds: set[str], blades: set[str],
                 dim: int, found: list | None = None) -> list[tuple[str, str]]:
    """'M:motor' strings -> [(name, kind)]; names by the identifier policy, kinds known.
    With ``found``, a bad input's problems are added to it and the input left out; without,
    the first is raised."""
    out: list[tuple[str, str]] = []
    for s in specs:
        name, sep, kind = s.partition(":")
        lines = []
        if not sep or not kind:
            lines.append(f"bad input '{s}': expected NAME:KIND, e.g. M:motor")
        else:
            try:
                N.check_input(name, blades, kinds)
            except ValueError as err:
                lines.append(str(err))
            lines += _kind_problem(kind, dim)
            if name in (n for n, _ in out):
                lines.append(f"input '{name}' is declared twice")
        if lines and found is None:
            raise Problems(lines)
        if lines:
            found.extend(lines)
        else:
            out.append((name, kind))
    return out


def parse_assumptions(specs: list[str], declared: list[str]) -> list[tuple[str, str]]:
    """'M:normalized' strings -> [(name, assumption)] on declared inputs."""
    out = []
    for s in specs:
        name, sep, what = s.partition(":")
        if not sep or what not in ASSUMPTIONS:
            raise ValueError(f"bad assumption '{s}': expected NAME:normalized or NAME:unit")
        if name not in declared:
            raise ValueError(f"assumption on undeclared input '{name}'")
        out.append((name, what))
    return out
