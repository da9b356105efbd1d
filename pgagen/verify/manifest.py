"""Manifest validation before ``pgagen verify`` compiles or runs anything (docs/design.md §7).

``pgagen verify DIR`` compiles (gcc, rustc, glslangValidator) and runs (ctypes, moderngl,
Python import) the code in DIR, so a manifest is checked first: its shape and the types of
the keys verify reads, and every path it names (``files``, ``symbols.*.header/file/...``,
the Python module) must be a relative path that stays inside DIR — no absolute paths, no
``..``, no symbolic link out of the folder.  A failure is one line (:class:`ManifestError`).
"""

from __future__ import annotations

import re
from pathlib import Path, PurePosixPath

#: symbol keys that name files relative to the manifest's folder
PATH_KEYS = ("header", "file", "file_double", "file_es")
_MODULE_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class ManifestError(ValueError):
    """A manifest verify will not run (one line naming the key)."""


def _type(value: object, want: type | tuple, where: str, what: str) -> None:
    if isinstance(value, bool) and want in (int, (int, float)):
        raise ManifestError(f"{where} must be {what}, got a boolean")
    if not isinstance(value, want):
        raise ManifestError(f"{where} must be {what}, got {type(value).__name__}")


def _str_list(value: object, where: str) -> None:
    _type(value, list, where, "a list of strings")
    for x in value:
        _type(x, str, where, "a list of strings")


def check_path(folder: Path, rel: object, where: str) -> Path:
    """rel as a file inside folder, or ManifestError."""
    _type(rel, str, where, "a relative file path")
    p = PurePosixPath(rel)
    if not rel or p.is_absolute() or ".." in p.parts or "\\" in rel or rel.startswith("~"):
        raise ManifestError(f"{where} = {rel!r} leaves the folder (paths must be relative, "
                            "inside it, without '..')")
    base = folder.resolve()
    target = (base / rel).resolve()
    if base not in target.parents:
        raise ManifestError(f"{where} = {rel!r} resolves outside the folder")
    return target


def _files(folder: Path, files: object) -> None:
    _type(files, dict, "files", "a table of file names")
    for key, v in files.items():
        where = f"files.{key}"
        if v is None:
            continue
        if isinstance(v, str):
            check_path(folder, v, where)
        elif isinstance(v, list):
            for x in v:
                check_path(folder, x, where)
        elif isinstance(v, dict):
            for k2, x in v.items():
                check_path(folder, x, f"{where}.{k2}")
        else:
            raise ManifestError(f"{where} must be a file name, got {type(v).__name__}")


def _symbols(folder: Path, sym: object, where: str) -> None:
    _type(sym, dict, where, "a table per language")
    for lang, s in sym.items():
        w = f"{where}.{lang}"
        _type(s, dict, w, "a table")
        for key in PATH_KEYS:
            if s.get(key) is not None:
                check_path(folder, s[key], f"{w}.{key}")
        if "module" in s:                   # a module of the folder (Python's)
            mod = s["module"]
            _type(mod, str, f"{w}.module", "a module name")
            if not _MODULE_RE.match(mod):
                raise ManifestError(f"{w}.module = {mod!r} is not a module name in the "
                                    "folder")
            check_path(folder, mod + ".py", f"{w}.module")
        for key in ("function", "setup", "apply", "batch", "output_type", "setup_type"):
            if key in s:
                _type(s[key], str, f"{w}.{key}", "a string")
        if "input_types" in s:
            _str_list(s["input_types"], f"{w}.input_types")


def _algebra(alg: object) -> None:
    _type(alg, dict, "algebra", "a table")
    if "dim" not in alg:
        raise ManifestError("algebra has no 'dim'")
    _type(alg["dim"], int, "algebra.dim", "an integer 1..8")
    if not 1 <= alg["dim"] <= 8:
        raise ManifestError(f"algebra.dim = {alg['dim']} is out of range 1..8")
    for key in ("basis", "field_names", "ideal_blades"):
        if key in alg:
            _str_list(alg[key], f"algebra.{key}")
    if "profile" in alg:
        _type(alg["profile"], str, "algebra.profile", "a profile name")


def _kernel(folder: Path, k: object, where: str) -> None:
    _type(k, dict, where, "a table")
    for key in ("name", "expr"):
        if key not in k:
            raise ManifestError(f"{where} needs {key!r}")
        _type(k[key], str, f"{where}.{key}", "a string")
    _type(k.get("inputs", []), list, f"{where}.inputs", "a list")
    for j, inp in enumerate(k.get("inputs", [])):
        w = f"{where}.inputs[{j}]"
        _type(inp, dict, w, "a table")
        if "name" not in inp or "blades" not in inp:
            raise ManifestError(f"{w} needs 'name' and 'blades'")
        _type(inp["name"], str, f"{w}.name", "a string")
        _str_list(inp["blades"], f"{w}.blades")
        if inp.get("fields") is not None:
            _str_list(inp["fields"], f"{w}.fields")
        if inp.get("kind") is not None:
            _type(inp["kind"], str, f"{w}.kind", "a string")
    out = k.get("output")
    if out is not None:
        _type(out, dict, f"{where}.output", "a table")
        _str_list(out.get("blades", []), f"{where}.output.blades")
        if out.get("fields") is not None:
            _str_list(out["fields"], f"{where}.output.fields")
    ass = k.get("assumptions")
    if ass is not None:
        _type(ass, dict, f"{where}.assumptions", "a table")
        for n, v in ass.items():
            if not isinstance(v, str):
                _str_list(v, f"{where}.assumptions.{n}")
    for key in ("ops", "naive_ops"):
        if k.get(key) is not None:
            _type(k[key], dict, f"{where}.{key}", "a table of counts")
    if k.get("symbols") is not None:
        _symbols(folder, k["symbols"], f"{where}.symbols")


def _batch(folder: Path, batch: object) -> None:
    _type(batch, list, "batch", "a list")
    for i, b in enumerate(batch):
        _type(b, dict, f"batch[{i}]", "a table")
        for key in ("setup_inputs", "element_inputs"):
            if b.get(key) is not None:
                _str_list(b[key], f"batch[{i}].{key}")
        if b.get("symbols") is not None:
            _symbols(folder, b["symbols"], f"batch[{i}].symbols")


def check_manifest(manifest: object, folder: str | Path) -> None:
    """Raise ManifestError unless manifest (parsed JSON) is safe and well-shaped to verify."""
    folder = Path(folder)
    _type(manifest, dict, "the manifest", "a JSON object")
    for key in ("algebra", "kernels"):
        if key not in manifest:
            raise ManifestError(f"has no {key!r}")
    _algebra(manifest["algebra"])
    if manifest.get("files") is not None:
        _files(folder, manifest["files"])
    kinds = manifest.get("kinds")
    if kinds is not None:
        _type(kinds, dict, "kinds", "a table of blade lists")
        for k, v in kinds.items():
            _str_list(v, f"kinds.{k}")
    _type(manifest["kernels"], list, "kernels", "a list")
    for i, k in enumerate(manifest["kernels"]):
        _kernel(folder, k, f"kernels[{i}]")
    if manifest.get("batch") is not None:
        _batch(folder, manifest["batch"])
