"""The layout is the pipeline (docs/architecture.md): each stage imports only the stages
below it, no function-local imports dodge a cycle, no private name crosses a module, and
modules, functions and docstrings stay small and present, and a language is named only in its
target, its verify runner and the core list.  Read with ``ast``, not imported."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from pgagen.core import targets

PKG = Path(__file__).resolve().parents[2] / "pgagen"

#: the stages, lowest first; a module may import its own stage and the ones before it
#: ("budget": SAFETY's pgagen/budget.py, the derivation's time and size limits; it belongs
#: in core/ once it lands; "requests": the engine calls behind each command, shared by cli
#: and serve)
STAGES = ["core", "budget", "frontend", "symbolic", "simplify", "derive", "optimize", "emit",
          "reference", "verify", "conventions", "build", "requests", "serve", "bench", "cli",
          "__main__"]
#: the independent checkers import only these stages (no product or derivation code)
INDEPENDENT = {"reference": {"core", "frontend", "reference"},
               "verify": {"core", "frontend", "reference", "verify"}}
#: the command layer imports the stages lazily, in functions, so that ``pgagen --help`` and
#: light commands start without sympy (start-up speed)
LAZY_OK = {"cli", "bench", "build", "requests", "serve", "__main__"}
#: not yet in line, each with the engineer whose change removes it
PENDING_IMPORTS: set[tuple[str, str]] = set()
PENDING_LOCAL: set[str] = set()
PENDING_PRIVATE: set[tuple[str, str]] = set()
#: modules whose owners add their docstrings with their own rework
PENDING_DOCS: set[str] = set()
PENDING_LONG: set[tuple[str, str]] = set()
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 60


def _modules() -> dict[str, ast.Module]:
    out = {}
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG).with_suffix("")
        name = ".".join(p for p in rel.parts if p != "__init__") or "__init__"
        out[name] = ast.parse(path.read_text(), filename=str(path))
    return out


MODULES = _modules()


def _stage(module: str) -> str:
    return module.split(".")[0]


def _imports(tree: ast.AST) -> list[tuple[str, list[str], int]]:
    """(imported pgagen module without the ``pgagen.`` prefix, names, line) per import."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and \
                (node.module == "pgagen" or node.module.startswith("pgagen.")):
            base = node.module[len("pgagen."):] if node.module != "pgagen" else ""
            for alias in node.names:
                sub = f"{base}.{alias.name}" if base else alias.name
                # "from pgagen.core import poly" imports the module pgagen.core.poly
                mod = sub if sub in MODULES else base
                out.append((mod, [alias.name], node.lineno))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("pgagen."):
                    out.append((alias.name[len("pgagen."):], [], node.lineno))
    return out


def _function_bodies(tree: ast.AST):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node


def test_every_module_is_in_a_stage():
    for module in MODULES:
        assert _stage(module) in STAGES or module in ("__init__", "__main__"), module


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_follow_the_stage_order(module):
    """Each stage imports only itself and the stages below it (the independent checkers:
    only what INDEPENDENT allows)."""
    if module == "__init__":
        return
    rank = STAGES.index(_stage(module))
    bad = []
    for target, _, line in _imports(MODULES[module]):
        if not target or (module, target) in PENDING_IMPORTS:
            continue
        stage = _stage(target)
        allowed = INDEPENDENT.get(_stage(module))
        if STAGES.index(stage) > rank or (allowed is not None and stage not in allowed):
            bad.append(f"line {line}: {target}")
    assert not bad, f"pgagen.{module} imports above its stage: {bad}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_function_local_imports_of_pgagen(module):
    """Imports of pgagen modules are at the top of the module (cycles are removed, not
    dodged); only the command layer imports lazily, for start-up speed."""
    if _stage(module) in LAZY_OK or module in PENDING_LOCAL:
        return
    local = [f"line {line}: {target}" for fn in _function_bodies(MODULES[module])
             for target, _, line in _imports(fn)]
    assert not local, f"pgagen.{module} imports inside functions: {local}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_private_names_across_modules(module):
    """No ``from pgagen.x import _y`` and no ``x._y`` on an imported pgagen module."""
    tree = MODULES[module]
    bad = [n for _, names, _ in _imports(tree) for n in names
           if n.startswith("_") and not n.startswith("__")]
    aliases = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("pgagen"):
            for a in node.names:
                if f"{node.module[len('pgagen.'):]}.{a.name}".lstrip(".") in MODULES:
                    aliases[a.asname or a.name] = a.name
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("pgagen") and a.asname:
                    aliases[a.asname] = a.name
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                and node.value.id in aliases and node.attr.startswith("_") \
                and not node.attr.startswith("__"):
            bad.append(f"{node.value.id}.{node.attr}")
    bad = [b for b in bad if (module, b.split(".")[-1]) not in PENDING_PRIVATE]
    assert not bad, f"pgagen.{module} uses private names of other modules: {bad}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_module_docstring_names_its_stage(module):
    """Every module says its stage and responsibility in its docstring's first line."""
    doc = ast.get_docstring(MODULES[module])
    assert doc, f"pgagen.{module} has no docstring"
    if module.count(".") and module not in PENDING_DOCS:
        stage = _stage(module)
        assert stage in doc.split(".")[0].lower() or stage in doc.splitlines()[0].lower(), \
            f"pgagen.{module}: the docstring's first line does not name the {stage} stage"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_public_functions_and_classes_have_docstrings(module):
    if module in PENDING_DOCS:
        return
    missing = []
    tree = MODULES[module]
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
            if not ast.get_docstring(node):
                missing.append(node.name)
            if isinstance(node, ast.ClassDef):
                missing += [f"{node.name}.{m.name}" for m in node.body
                            if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")
                            and not ast.get_docstring(m)]
    assert not missing, f"pgagen.{module}: no docstring on {missing}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_modules_and_functions_are_small(module):
    """At most MAX_MODULE_LINES lines per module; a function over MAX_FUNCTION_LINES says
    why in its docstring (a line starting with "Long:")."""
    tree = MODULES[module]
    lines = max((getattr(n, "end_lineno", 0) or 0) for n in ast.walk(tree))
    assert lines <= MAX_MODULE_LINES, f"pgagen.{module} has {lines} lines"
    long = []
    for fn in _function_bodies(tree):
        size = fn.end_lineno - fn.lineno + 1
        doc = ast.get_docstring(fn) or ""
        if size > MAX_FUNCTION_LINES and (module, fn.name) not in PENDING_LONG \
                and not any(ln.strip().startswith("Long:") for ln in doc.splitlines()):
            long.append(f"{fn.name} ({size} lines)")
    assert not long, f"pgagen.{module}: functions over {MAX_FUNCTION_LINES} lines: {long}"


def test_the_rules_can_fail():
    """The checks above see a violation when there is one (a stage importing upwards, a
    local import, a private name)."""
    tree = ast.parse("from pgagen.emit import library\n"
                     "def f():\n    from pgagen.core import ops\n    return library._x\n")
    targets = [t for t, _, _ in _imports(tree)]
    assert "emit.library" in targets and "core.ops" in targets
    assert [t for fn in _function_bodies(tree) for t, _, _ in _imports(fn)] == ["core.ops"]
    assert STAGES.index("emit") > STAGES.index("core")


# -- one place per language ------------------------------------------------------------------

#: the names of the target languages and their output variants, read from the core list
LANGUAGE_NAMES = (set(targets.LANGUAGES) | set(targets.FILE_SUFFIXES)
                  | {v for vs in targets.VARIANTS.values() for v in vs})
#: where a language may be named as a string: the core list, its target, its verify runner
LANGUAGE_HOMES = ("core.targets", "emit.targets.", "verify.run_", "verify.runner")
#: the stages the rule covers
LANGUAGE_STAGES = ("frontend", "emit", "verify")
#: modules that still name languages (none: every module reads the registries)
PENDING_LANGUAGE_NAMES: set[str] = set()


def _language_literals(tree: ast.AST) -> list[str]:
    """``line N: 'rust'`` for each string constant that is a language's name."""
    return [f"line {n.lineno}: {n.value!r}" for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str)
            and n.value in LANGUAGE_NAMES]


@pytest.mark.parametrize("module", sorted(m for m in MODULES
                                          if _stage(m) in LANGUAGE_STAGES))
def test_languages_are_named_only_in_their_targets(module):
    """A language's name appears as a string only in the core list, its target
    (``emit/targets/<language>.py``) and its verify runner: every other module reads the
    registries, so adding a language is one target module plus one runner."""
    if module.startswith(LANGUAGE_HOMES) or module in PENDING_LANGUAGE_NAMES:
        return
    found = _language_literals(MODULES[module])
    assert not found, f"pgagen.{module} names languages: {found}"


def test_the_pending_language_modules_still_name_languages():
    """Each module on the pending list still needs to be there (the list only shrinks)."""
    stale = [m for m in sorted(PENDING_LANGUAGE_NAMES)
             if m not in MODULES or not _language_literals(MODULES[m])]
    assert not stale, f"in line now, remove from PENDING_LANGUAGE_NAMES: {stale}"


def test_the_language_names_include_every_variant():
    """The rule's names come from the core list: the languages and every output variant."""
    assert {"c", "cpp", "rust", "glsl", "glsl_es", "python"} <= LANGUAGE_NAMES


def test_the_manifest_is_serialized_in_one_place():
    """The manifest model is built once and serialized once (docs/design.md §7): no module of
    emit or the build parses a rendered manifest back or writes one but the library's
    :meth:`texts` (the writer reads the manifest of a folder already on disk)."""
    found = []
    for module, tree in MODULES.items():
        if not (module.startswith("emit") or module == "build"):
            continue
        for n in ast.walk(tree):
            if (isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
                    and n.value.id == "json" and n.attr in ("loads", "dumps")):
                found.append(f"{module}: json.{n.attr}")
    assert sorted(found) == ["emit.escape: json.dumps", "emit.library: json.dumps",
                             "emit.writer: json.loads"], found


def test_no_two_classes_share_a_name():
    """One name, one class: a class name is defined in one module of the package only."""
    homes: dict[str, list[str]] = {}
    for module, tree in MODULES.items():
        for n in tree.body:
            if isinstance(n, ast.ClassDef):
                homes.setdefault(n.name, []).append(module)
    shared = {name: where for name, where in homes.items() if len(where) > 1}
    assert not shared, shared


def test_the_language_rule_can_fail():
    """The language rule sees a language named outside its target."""
    tree = ast.parse('def f(langs):\n    return "rust" in langs\n')
    assert _language_literals(tree) == ["line 2: 'rust'"]
