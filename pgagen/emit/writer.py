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
pgagen will not do it silently).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import tempfile
from contextlib import contextmanager
from pathlib import Path

MANIFEST = "manifest.json"
#: names pgagen may write in its folder: plain file names, never paths
FILE_NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z")
_TMP_PREFIX = ".pgagen-tmp-"


class OutputError(ValueError):
    """A refused or failed write (one line)."""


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


def write_library(files: dict[str, str], out_dir: str | os.PathLike,
                  force: bool = False) -> Path:
    """Write files (name -> text) into out_dir under the ownership rule (module docstring)."""
    check_file_names(files)
    out = Path(out_dir).resolve()
    try:
        if out.is_symlink() or (out.exists() and not out.is_dir()):
            raise OutputError(f"{out} exists and is not a folder")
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
        entries = {p.name: p for p in out.iterdir()}
        owned = owned_files(out) or set()
        # only plain files pgagen recorded are its own
        mine = {n for n in owned if n in entries and entries[n].is_file()
                and not entries[n].is_symlink()}
        foreign = sorted(n for n in entries if n not in mine)
        if foreign and not force:
            shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
            raise OutputError(f"{out} holds files pgagen did not write ({shown}); choose "
                              "another --out, or pass --force to write beside them (only "
                              "pgagen's own files are replaced)")
        clash = sorted(n for n in files if n in entries and n not in mine)
        if clash:
            raise OutputError(f"{out}/{clash[0]} was not written by pgagen and is not "
                              "replaced, even with --force: move it away first")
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
    except OutputError:
        raise
    except OSError as err:
        where = err.filename or out
        raise OutputError(f"cannot write to {where}: {err.strerror or err}") from None


def write_atomically(files: dict[str, str], out_dir: str | os.PathLike,
                     force: bool = False) -> Path:
    """Former name of :func:`write_library` (kept for callers such as bench)."""
    return write_library(files, out_dir, force)
