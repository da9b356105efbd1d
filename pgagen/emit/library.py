"""Emit: kernels -> C (+ C++ operators), Rust, GLSL and Python sources and manifest.json.

The sources are rendered from the jinja2 templates of ``templates/`` (docs/design.md §7) by
the registered targets (:mod:`pgagen.emit.targets`, one per language: printer, files,
manifest symbols), :mod:`pgagen.emit.abi` names the types (one ABI in every language).  This
module builds what the targets share: one row per kernel (``_kernel_row``, each target adding
its keys), one per batch loop (``loop_row``), the types and their conversions, then the
manifest and the vectorizing forms.  Writing (owned folders,
atomic replacement) is :mod:`pgagen.emit.writer`; names follow :mod:`pgagen.frontend.names`.
Output is deterministic (sorted, no timestamps).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import jinja2

from pgagen import __version__
from pgagen.core.targets import DOUBLE_CALLS, SCALARS, camel
from pgagen.emit.abi import ABI, build_abi, kernel_out_key
from pgagen.emit.batch_rows import batch_parts, loop_row
from pgagen.emit.escape import escape_for
from pgagen.emit.forms.registry import FORMS
from pgagen.emit.manifest import forms_table, kernel_table, manifest
from pgagen.emit.packages import check_packages, package_files
from pgagen.emit.targets.registry import TARGETS, targets_for
from pgagen.emit.targets.base import Emission, Target
from pgagen.emit.writer import MANIFEST, write_atomically  # noqa: F401  (re-export)
from pgagen.frontend.expr import FunctionCall, Name, Number
from pgagen.optimize import ir
from pgagen.optimize.cost import ops_text
from pgagen.optimize.kernel import Kernel

#: operation -> its equations in the PGA guided tour (the functions: docs/design.md §4)
PAPER_REFS = {
    "gp": "geometric product, eq. (27)", "wedge": "meet, eq. (5)",
    "join": "join, eq. (37)-(38)", "lc": "left contraction, eq. (52)",
    "sandwich": "sandwich, eq. (76)-(77)", "reflect": "reflection, eq. (76)-(77)",
    "div": "division by a versor, eq. (59)", "inverse": "inverse, eq. (59)",
    "proj": "projection, eq. (59), (61), Table 2", "rej": "rejection, eq. (62), Table 2",
    "exp": "exp, eq. (103), (108)", "log": "log, eq. (109)-(114)", "sqrt": "sqrt, eq. (90)",
    "pow": "M^t = exp(t log M), eq. (103), (109)", "split": "bivector split, eq. (71)",
    "norm": "norm, eq. (66)-(69)", "vnorm": "vanishing norm, eq. (66)-(69)",
    "normalize": "normalization, eq. (66)-(69)", "hodge": "Hodge dual, eq. (130)",
}


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    """One environment per process: it keeps the compiled templates (50 ms each render
    otherwise; it still reloads a template whose file changed).  Templates pass every
    string they insert into a comment or docstring through ``escape_for(syntax)``."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir())),
                             trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                             undefined=jinja2.StrictUndefined, autoescape=False)
    env.filters["escape_for"] = escape_for      # every inserted string (emit/escape.py)
    return env


def template_dir() -> Path:
    """The jinja2 templates: package data ``pgagen.templates`` in an installed wheel, the
    top-level ``templates/`` of a checkout (editable install)."""
    pkg = Path(__file__).resolve().parent.parent
    for here in (pkg / "templates", pkg.parent / "templates"):
        if here.is_dir():
            return here
    raise RuntimeError(f"templates folder not found at {pkg / 'templates'}")


#: the functions whose value is a scalar, whatever their arguments
SCALAR_VALUED = frozenset({"norm", "vnorm", "sp", "cos", "sin"})


def _is_scalar(node, scalars: set[str]) -> bool:
    """True for a number, a scalar input or arithmetic of scalars: a product with it is a
    scaling, not the guided tour's geometric product (a constructor cites no equation)."""
    if isinstance(node, Number):
        return True
    if isinstance(node, Name):
        return node.id in scalars
    if isinstance(node, FunctionCall):
        return node.func in SCALAR_VALUED or node.func in ("gp", "div", "add", "sub", "neg",
                                                           "sqrt") and \
            all(_is_scalar(a, scalars) for a in node.args)
    return False


def _paper_refs(tree, scalars: set[str] = frozenset()) -> str:
    """The guided tour's equations of the operations in a kernel's parse tree; a product
    with, or a division by, a scalar (``scalars``: the scalar inputs) cites none."""
    funcs: list[str] = []

    def walk(node):
        if isinstance(node, FunctionCall):
            scaled = node.func == "gp" and any(_is_scalar(a, scalars) for a in node.args) \
                or node.func == "div" and _is_scalar(node.args[1], scalars)
            if node.func in PAPER_REFS and node.func not in funcs and not scaled:
                funcs.append(node.func)
            for a in node.args:
                walk(a)

    walk(tree)
    return "; ".join(PAPER_REFS[f] for f in funcs)


def _strategy_text(k: Kernel) -> str:
    s = k.strategy
    parts = []
    if s.commutator:
        parts.append("commutator form of the sandwich" + (" (right)" if s.commutator ==
                                                          "right" else ""))
    if s.materialize:
        parts.append("sub-kernels materialized")
    if s.reduce:
        parts.append("reduced modulo the normalization ideal")
    parts.append("shared subexpressions")
    if k.program.branches():
        parts.append("special cases in branches")
    return ", ".join(parts)


def _doc_lines(k: Kernel) -> list[str]:
    """The kernel comment: expression (the spec's canonical text, docs/design.md §4),
    strategy, the paper's equations, counts (per path); the templates escape each line."""
    ass = (f"  [assuming {', '.join(f'{n}:{w}' for n, w in k.spec.assumptions)}]"
           if k.spec.assumptions else "")
    lines = [f"{k.spec.name} = {k.spec.expr}{ass}"]
    refs = _paper_refs(k.derivation.tree, {n for n, kd in k.spec.inputs if kd == "scalar"})
    if refs:
        lines.append(f"PGA guided tour: {refs}")
    lines.append(f"strategy: {_strategy_text(k)}")
    lines.append(f"ops: {ops_text(k.ops) or 'none'}" + (" (general path)"
                                                         if k.program.branches() else ""))
    for p in k.program.paths():
        lines.append(f"ops when {p['when']}: {ops_text(p['ops'])}")
    return lines


# -- one kernel ----------------------------------------------------------------------------


def _kernel_row(k: Kernel, abi: ABI, scalar: str, targets: list[Target]) -> dict:
    """Template context of one kernel: the shared keys, then each target's."""
    calls = {n.name for n in k.program.subnodes() if isinstance(n, ir.Call)}
    row = {"doc_lines": _doc_lines(k), "name": k.spec.name,
           "c_name": f"{abi.prefix}_{k.spec.name}", "calls": calls,
           "double_ok": k.program.uses_only(DOUBLE_CALLS)}
    for target in targets:
        row.update(target.kernel_row(k, abi, scalar, row))
    return row


# -- batch forms (setup once, apply per element) ----------------------------------------------


# -- the library -------------------------------------------------------------------------------

def _loop_row(bk, abi: ABI, targets: list[Target]) -> dict:
    """Template context of one batch loop: the shared keys, then each target's."""
    row = loop_row(bk)
    for target in targets:
        row.update(target.loop_row(bk, abi))
    return row


def _check(kernels: list[Kernel], langs: list[str], scalar: str) -> None:
    if not kernels:
        raise ValueError("no kernels to emit")
    for lang in langs:
        if lang not in TARGETS:
            raise ValueError(f"unknown language '{lang}' (known: {', '.join(TARGETS)})")
    if scalar not in SCALARS:
        raise ValueError(f"unknown scalar type '{scalar}' (use float or double)")
    names = [k.spec.name for k in kernels]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ValueError(f"duplicate kernel name(s): {', '.join(sorted(dup))}")
    if len({k.spec.dim for k in kernels}) != 1 or len({k.spec.profile for k in kernels}) != 1:
        raise ValueError("all kernels of one library must share dimension and profile")


def library_abi(kernels: list[Kernel], prefix: str, scalar: str) -> ABI:
    """The ABI of these kernels (their inputs' and outputs' kinds)."""
    used = []
    for k in kernels:
        for i in k.ctx.inputs.values():
            used.append((i.kind, i.fields, i.kind))
        used.append((k.out_kind, [b.name for b in k.out_fields], kernel_out_key(k)))
    return build_abi(kernels[0].ctx.alg, prefix, scalar, used)


def _type_rows(abi: ABI, scalar: str) -> list[dict]:
    rows = []
    for t in abi.types.values():
        rows.append({"key": t.key, "c_name": f"{abi.prefix}_{t.key}", "rust_name": camel(t.key),
                     "py_name": camel(t.key), "fields": t.fields, "blades": t.blades,
                     "reverse": [(f, _grade(b) % 4 in (2, 3)) for f, b in zip(t.fields, t.blades)],
                     "geometric": not t.key.endswith(("_coefs", "_out")),
                     "doc": f"{t.key}: {', '.join(t.blades)}"
                            + (f" (also {', '.join(t.aliases)})" if t.aliases else ""),
                     "c_aliases": [f"{abi.prefix}_{a}" for a in t.aliases],
                     "rust_aliases": [camel(a) for a in t.aliases],
                     "py_aliases": [camel(a) for a in t.aliases]})
    return rows


def _grade(blade: str) -> int:
    """Grade of a blade name ('1' is grade 0; e0123 is grade 4)."""
    return 0 if blade == "1" else len(blade) - 1


def _conversion_rows(abi: ABI) -> list[dict]:
    rows = []
    for a, b in abi.conversions():
        rows.append({"name": f"{a.key}_to_{b.key}", "c_name": f"{abi.prefix}_{a.key}_to_{b.key}",
                     "from_c": f"{abi.prefix}_{a.key}", "to_c": f"{abi.prefix}_{b.key}",
                     "from_rust": camel(a.key), "to_rust": camel(b.key),
                     "from_py": camel(a.key), "to_py": camel(b.key),
                     "fields": [(f, f in a.fields) for f in b.fields]})
    return rows


@dataclass
class Library:
    """A rendered library (docs/design.md §7): its files (name -> text, without
    manifest.json) and the one manifest model, which later build steps (the crate's
    reference test) complete and :meth:`texts` serializes, once."""
    files: dict[str, str]
    manifest: dict

    def texts(self) -> dict[str, str]:
        """File name -> text, manifest.json included, its ``files.all`` naming every file."""
        listed = sorted([*self.files, MANIFEST])
        data = {**self.manifest, "files": {**self.manifest["files"], "all": listed}}
        return {**self.files, MANIFEST: json.dumps(data, indent=1) + "\n"}


def render_library(kernels: list[Kernel], prefix: str, langs: list[str], scalar: str,
                   command: str, batches: list | None = None, packages=(),
                   version: str | None = None) -> dict[str, str]:
    """File name -> text of :func:`render_model`'s library, manifest.json included."""
    return render_model(kernels, prefix, langs, scalar, command, batches, packages,
                        version).texts()


def render_model(kernels: list[Kernel], prefix: str, langs: list[str], scalar: str,
                 command: str, batches: list | None = None, packages=(),
                 version: str | None = None) -> Library:
    """Every requested language (each a registered target, :mod:`pgagen.emit.targets`),
    KERNELS.md and the manifest model, and the ``packages`` (rust, cmake, python:
    :mod:`pgagen.emit.packages`) at ``version``."""
    batches = batches or []
    _check(kernels, langs, scalar)
    targets = targets_for(langs)
    dim, profile = kernels[0].spec.dim, kernels[0].spec.profile
    parts = [part for bk in batches for part in batch_parts(bk)]
    abi = library_abi(kernels + parts, prefix, scalar)
    rust_scalar = "f32" if scalar == "float" else "f64"
    common = {"title": f"{prefix}: PGA kernels for R({dim},0,1)", "version": __version__,
              "command": command, "dim": dim, "profile": profile, "prefix": prefix,
              "types": _type_rows(abi, scalar), "conversions": _conversion_rows(abi),
              "scalar": scalar, "rust_scalar": rust_scalar}
    em = Emission(_environment(), common, kernels,
                  [_kernel_row(k, abi, scalar, targets) for k in kernels + parts],
                  [_loop_row(bk, abi, targets) for bk in batches], batches, abi)
    for form in FORMS.values():                     # the forms' rows, built once
        em.form_rows[form.name] = form.rows(em)
    for target in targets:
        target.render(em)
    data = _add_forms(em, langs, targets, packages, version)
    for target in targets:
        target.finish(em)
    return Library(em.files, data)


def _add_forms(em: Emission, langs, targets, packages, version) -> dict:
    """The packages, the kernel forms (each registered form printed by every target that has
    it, :mod:`pgagen.emit.forms`) and KERNELS.md into ``em.files``; returns the manifest
    model, built here as one dict."""
    files, file_names, abi = em.files, em.file_names, em.abi
    kernels, batches = em.kernels, em.batches
    files.update(package_files(em, check_packages(list(packages), langs), version))
    data = manifest(kernels, em.rows, kernels[0].ctx.alg, abi, file_names, targets, batches,
                    list(TARGETS.values()))
    own: dict[str, str] = {}                        # the forms' own files
    for form in FORMS.values():
        own.update(form.add(em, data, targets))
    files["KERNELS.md"] = kernel_table(kernels, abi.prefix, em.common["dim"], batches) + \
        forms_table(data.get("forms") or [])
    files.update(own)
    return data
