"""The emit stage's writer: pgagen owns exactly the files it wrote (docs/design.md §13).

The ownership rule:

* pgagen writes into a folder that does not exist yet, an empty folder, or a folder whose
  ``manifest.json`` was written by pgagen and lists (``files.all``) every file it wrote there
  and nothing else is in it.
* Anything else in the folder (a user's ``main.c``, a subfolder, a foreign manifest) is
  refused with a one-line error unless ``force`` is given; with ``force`` pgagen writes beside
  those entries, still replacing or removing only files its manifest recorded, and refuses if
  one of its new files would land on a name it did not record.
* New files are written to a temporary folder first; a fresh folder is moved into place in
  one rename, an owned folder gets each file by an atomic ``os.replace`` (Ctrl-C is held off
  for those few renames); stale files of the previous generation that the old manifest
  recorded are removed.  Nothing is written when an error is raised.

``check_out_dir`` refuses an output folder that is empty, ``.``, an ancestor of the working
folder (or of a spec's folder), or starts with ``~`` (the shell did not expand it, and
pgagen will not do it silently).  ``folder_problems`` is the ownership rule as a check that
runs before any derivation (``gen`` and ``build`` report its lines with every other early
problem) and again when writing.

Build artifacts of the package tools (:data:`ARTIFACTS`: ``target/`` and ``Cargo.lock`` of
cargo, CMake build folders, ``__pycache__``, ``*.egg-info``, ``.pytest_cache``) are neither
pgagen's files nor the user's: they never block a rebuild and are never touched; a library
with packages lists them in its ``.gitignore`` (:func:`gitignore_text`).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import tempfile
from collections.abc import Iterable
from contextlib import contextmanager
from fnmatch import fnmatchcase
from pathlib import Path

from pgagen.frontend.problems import Problems

MANIFEST = "manifest.json"
GITIGNORE = ".gitignore"
#: names pgagen may write in its folder: plain file names, never paths (and its .gitignore)
FILE_NAME_RE = re.compile(r"(?:[A-Za-z0-9][A-Za-z0-9_.-]*|\.gitignore)\Z")
_TMP_PREFIX = ".pgagen-tmp-"
#: what the package tools build beside a generated package (name pattern, is a folder):
#: cargo's target/ and Cargo.lock, CMake's build folders, Python's caches and egg-info
ARTIFACTS = (("target", True), ("Cargo.lock", False), ("build", True),
             ("cmake-build-*", True), ("CMakeFiles", True), ("CMakeCache.txt", False),
             ("__pycache__", True), ("*.egg-info", True), (".pytest_cache", True))


class OutputError(Problems):
    """A refused or failed write (one line per problem)."""


def is_artifact(name: str) -> bool:
    """True for a build artifact of a package tool (:data:`ARTIFACTS`), never pgagen's."""
    return any(fnmatchcase(name, pattern) for pattern, _ in ARTIFACTS)


def gitignore_text() -> str:
    """The ``.gitignore`` of a generated package: the package tools' build artifacts."""
    lines = [f"/{pattern}/" if folder else f"/{pattern}" for pattern, folder in ARTIFACTS]
    return "# build artifacts of cargo, CMake and pip (pgagen never touches them)\n" + \
        "\n".join(lines) + "\n"


def check_out_dir(out: str | os.PathLike, spec_dir: Path | None = None) -> Path:
    """The resolved output folder, or OutputError for a folder pgagen must never replace."""
    text = os.fspath(out)
    if not text.strip():
        raise OutputError("--out is empty: name a new folder for the generated files")
    if text.startswith("~"):
        raise OutputError(f"output folder '{text}' starts with '~', which pgagen does not "
                          "expand: write the path out (e.g. $HOME/...)")
    path = Path(text).resolve()
    cwd = Path.cwd().resolve()
    if path == cwd or path in cwd.parents:
        raise OutputError(f"output folder '{text}' is the working folder or one of its "
                          "parents: name a folder of its own for the generated files")
    if spec_dir is not None:
        sd = spec_dir.resolve()
        if path == sd or path in sd.parents:
            raise OutputError(f"output folder '{text}' is the spec's folder or one of its "
                              "parents: name a folder of its own for the generated files")
    return path


def owned_files(folder: Path) -> set[str] | None:
    """The file names pgagen recorded in folder's manifest, or None if the folder holds no
    manifest written by pgagen.  Manifests from before ``files.all`` (a map of languages to
    file names) count the names they list plus manifest.json and KERNELS.md."""
    try:
        data = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    if not isinstance(data, dict) or not str(data.get("generator", "")).startswith("pgagen"):
        return None
    files = data.get("files")
    if not isinstance(files, dict):
        return None
    listed = files.get("all")
    names: set[str] = set()
    if isinstance(listed, list):
        names = {x for x in listed if isinstance(x, str)}
    else:                               # legacy manifest: the per-language names
        stack = list(files.values())
        while stack:
            v = stack.pop()
            if isinstance(v, str):
                names.add(v)
            elif isinstance(v, dict):
                stack.extend(v.values())
        names |= {MANIFEST, "KERNELS.md"}
    # a tampered manifest cannot make pgagen touch anything but plain files in the folder
    return {n for n in names if FILE_NAME_RE.match(n)}


def check_file_names(files: dict[str, str]) -> None:
    """OutputError unless every name in files is a plain file name (no folder, no path)."""
    for name in files:
        if not FILE_NAME_RE.match(name):
            raise OutputError(f"refusing to write '{name}': not a plain file name")


@contextmanager
def _no_interrupt():
    """Hold SIGINT/SIGTERM off for the short rename phase (main thread only)."""
    sigs = {signal.SIGINT, signal.SIGTERM}
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, sigs)
    except (AttributeError, ValueError, OSError):      # not available: no protection
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _write_tmp(files: dict[str, str], parent: Path, stem: str) -> Path:
    tmp = Path(tempfile.mkdtemp(prefix=f"{_TMP_PREFIX}{stem}.", dir=parent))
    try:
        for name, text in sorted(files.items()):
            (tmp / name).write_text(text, encoding="utf-8")
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return tmp


def _parent_problem(out: Path, shown: str) -> list[str]:
    """A new folder's nearest existing ancestor must be a folder pgagen may write in."""
    parent = out.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    try:                            # the one sure test: make (and remove) a folder there
        os.rmdir(tempfile.mkdtemp(prefix=_TMP_PREFIX, dir=parent))
    except OSError as err:
        return [f"cannot create output folder {shown}: {parent} is not a folder you may "
                f"write in ({err.strerror or err})"]
    return []


def _mine(out: Path, entries: dict[str, Path]) -> set[str]:
    """The entries of out that pgagen recorded and that are plain files."""
    owned = owned_files(out) or set()
    return {n for n in owned if n in entries and entries[n].is_file()
            and not entries[n].is_symlink()}


def folder_problems(out: Path, names: Iterable[str] = (), force: bool = False,
                    shown: str | None = None) -> list[str]:
    """One line per reason the ownership rule (module docstring) refuses to write the files
    ``names`` (those known so far) into ``out``; ``shown`` is the folder as the user wrote
    it.  Empty when the write may go ahead."""
    shown = shown or str(out)
    if out.is_symlink() or (out.exists() and not out.is_dir()):
        return [f"output folder {shown} exists and is not a folder"]
    if not out.exists():
        return _parent_problem(out, shown)
    try:
        entries = {p.name: p for p in out.iterdir()}
    except OSError as err:
        return [f"cannot read output folder {shown}: {err.strerror or err}"]
    mine = _mine(out, entries)
    foreign = sorted(n for n in entries if n not in mine and not is_artifact(n))
    lines = []
    if foreign and not force:
        listed = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
        lines.append(f"output folder {shown} holds files pgagen did not write ({listed}); "
                     "choose another --out, or pass --force to write beside them (only "
                     "pgagen's own files are replaced)")
    lines += [f"{shown}/{n} was not written by pgagen and is not replaced, even with "
              "--force: move it away first" for n in sorted(names)
              if n in entries and n not in mine]
    return lines


def write_library(files: dict[str, str], out_dir: str | os.PathLike,
                  force: bool = False) -> Path:
    """Write files (name -> text) into out_dir under the ownership rule (module docstring)."""
    check_file_names(files)
    shown = os.fspath(out_dir)
    out = Path(out_dir).resolve()
    problems = folder_problems(out, files, force, shown)
    if problems:
        raise OutputError(problems)
    try:
        if not out.exists():
            out.parent.mkdir(parents=True, exist_ok=True)
            tmp = _write_tmp(files, out.parent, out.name)
            try:
                with _no_interrupt():
                    os.rename(tmp, out)
            except BaseException:
                shutil.rmtree(tmp, ignore_errors=True)
                raise
            return out
        mine = _mine(out, {p.name: p for p in out.iterdir()})
        tmp = _write_tmp(files, out, "new")
        try:
            with _no_interrupt():
                # the manifest last: until then the old one still lists every old file
                for name in sorted(files, key=lambda n: n == MANIFEST):
                    os.replace(tmp / name, out / name)
                for name in sorted(mine - set(files)):
                    (out / name).unlink()
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        return out
    except OSError as err:
        raise OutputError(f"cannot write to {shown}: {err.strerror or err}") from None


def write_atomically(files: dict[str, str], out_dir: str | os.PathLike,
                     force: bool = False) -> Path:
    """Former name of :func:`write_library` (kept for callers such as bench)."""
    return write_library(files, out_dir, force)
