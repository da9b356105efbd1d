"""Serve stage, the operations run inside a worker process: canonical request dict -> Reply.

Every operation calls the same engine functions as the command line (:mod:`pgagen.requests`:
``kernel_spec``, ``compile_request``, ``count_table``, ``derive_lines``, ``gen_files``,
``product_table``; the spec loader; the verifier; the conventions checks).  Nothing a client
sends is evaluated, read as a path or executed: expressions go through the whitelisting parser,
specs through the TOML/dict loader, and ``verify`` runs only the files generated here.

A reply is ``(status, content_type, body bytes, headers)``; errors are
``{"error": {"code", "message", "column"}}`` with the CLI's one-line message.
"""

from __future__ import annotations

import io
import json
import math
import re
import zipfile
from typing import Any, Callable, NamedTuple

from pgagen.core.targets import PRIMARY_SUFFIXES

JSON = "application/json"
#: a file or spec name the service accepts: no folders, no hidden files
SAFE_NAME = re.compile(r"[A-Za-z0-9_.-]{1,96}\Z")
ZIP = "application/zip"


class Reply(NamedTuple):
    """An HTTP answer: status, content type, body, extra headers; ``cacheable`` false when
    it may depend on more than the request (a verify that failed)."""
    status: int
    content_type: str
    body: bytes
    headers: dict[str, str]
    cacheable: bool = True


def _clean(x: Any) -> Any:
    """JSON-safe: non-finite floats become null (the verifier reports inf for a failure)."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    return x


def json_reply(obj: Any, status: int = 200, headers: dict | None = None) -> Reply:
    """A JSON reply (compact, UTF-8, non-finite floats as null)."""
    body = json.dumps(_clean(obj), ensure_ascii=False, separators=(",", ":")).encode()
    return Reply(status, JSON, body, headers or {})


def error_reply(status: int, code: str, message: str, column: int | None = None) -> Reply:
    """``{"error": {"code", "message", "column"}}`` with an HTTP status."""
    return json_reply({"error": {"code": code, "message": message, "column": column}}, status)


def _error_code(err: BaseException) -> str:
    from pgagen.frontend.expr import ExprError
    from pgagen.frontend.spec import SpecError

    if isinstance(err, ExprError):
        return "bad_expression"
    if isinstance(err, SpecError):
        return "bad_spec"
    return "bad_request"


# -- kernels ----------------------------------------------------------------------------------

def _compile(req: dict, name: str = "kernel"):
    from pgagen.requests import compile_request, kernel_spec

    spec = kernel_spec(req["expr"], req["dim"], req["inputs"], req["assumptions"],
                       req["profile"], name)
    batch = req.get("batch")
    names = None if batch in (None, False) else ([] if batch is True else list(batch))
    return compile_request(spec, names)


def _output(k) -> dict:
    return {"kind": k.out_kind, "blades": [b.name for b in k.out_blades]}


def op_count(req: dict) -> Reply:
    """``pgagen count --format json``."""
    from pgagen.requests import count_table

    return json_reply(count_table(*_compile(req)))


def op_derive(req: dict) -> Reply:
    """``pgagen derive`` (the program, one assignment a line) with the counts."""
    from pgagen.requests import count_table, derive_lines

    k, batches = _compile(req)
    return json_reply({"counts": count_table(k, batches), "program": derive_lines(k),
                       "output": _output(k)})


#: file name suffix -> language of the playground's panels (first file of a language wins)
SUFFIX_LANG = PRIMARY_SUFFIXES


def primary_files(files: dict[str, str]) -> dict[str, str]:
    """language -> its main file among ``files`` (the GLSL 430 one, not the ES/double ones)."""
    out: dict[str, str] = {}
    for name in sorted(files, key=lambda n: (len(n), n)):
        for suffix, lang in SUFFIX_LANG:
            if name.endswith(suffix):
                out.setdefault(lang, name)
    return out


def verify_report(folder: str, samples: int) -> dict:
    """The verifier's report on a folder, as JSON data (what a sandboxed call returns)."""
    from pgagen.verify.driver import verify_dir

    rep = verify_dir(folder, samples=samples, out=None)
    return {"ok": rep.ok, "passed": rep.passed, "failed": rep.failed,
            "rows": [r._asdict() for r in rep.rows], "text": rep.format()}


def preload_verifier() -> None:
    """Import everything ``verify`` needs, so a sandboxed child (forked, maybe as a user who
    cannot read the interpreter's library) finds it loaded."""
    import concurrent.futures.thread  # noqa: F401
    import ctypes.util  # noqa: F401
    import importlib.util  # noqa: F401
    import secrets  # noqa: F401

    import numpy.random  # noqa: F401

    import pgagen.verify.driver  # noqa: F401
    try:
        import moderngl  # noqa: F401
        import glcontext.egl  # noqa: F401
    except ImportError:                            # no GL: verify says so per kernel
        pass
    try:
        import wgpu.backends.wgpu_native  # noqa: F401
    except ImportError:                            # no wgpu: verify says so per kernel
        pass


def verify_files(files: dict[str, str], samples: int) -> dict:
    """Run the verifier on exactly these generated files, in a sandbox (its own folder, the
    worker's limits, a minimal environment, an unprivileged user when root: docs/service.md
    "Threat model").  A sandbox that did not finish gives ``ok`` false and its ``error``."""
    from pgagen.emit.library import write_atomically
    from pgagen.verify.sandbox import Sandbox

    preload_verifier()
    with Sandbox() as box:
        out = write_atomically(files, box.path / "lib")
        res = box.call(verify_report, str(out), samples)
    if res.kind == "ok":
        return res.value
    return {"ok": False, "passed": 0, "failed": 0, "rows": [], "text": res.message,
            "error": {"code": res.kind, "message": f"verify {res.message}"}}


def plain_names(files: dict[str, str]) -> dict[str, str]:
    """The files, refused (ValueError) unless every name is a plain file name: they are
    written to a temporary folder (verify) or unpacked by clients (zip)."""
    from pgagen.emit.writer import GITIGNORE        # the packages' .gitignore

    for name in files:
        if name != GITIGNORE and (not SAFE_NAME.match(name) or name.startswith(".")):
            raise ValueError(f"refusing output file name '{name}': use a plain identifier "
                             "as library name or prefix")
    return files


def op_gen(req: dict) -> Reply:
    """``pgagen gen`` without writing: the files, the manifest, counts and program; optionally
    verified (server-side, these files only) and its main file per language highlighted
    (Pygments HTML)."""
    from pgagen.requests import count_table, derive_lines, gen_files

    k, batches = _compile(req, req["name"])
    files = plain_names(gen_files(k, batches, list(req["langs"]), req["scalar"],
                                   req.get("prefix")))
    body = {"counts": count_table(k, batches), "program": derive_lines(k),
            "output": _output(k), "files": files, "primary": primary_files(files),
            "manifest": json.loads(files["manifest.json"]), "verify": None}
    if req.get("verify"):
        body["verify"] = verify_files(files, req["samples"])
    if req.get("highlight"):
        from pgagen.serve.highlight import highlight

        body["highlighted"] = {n: highlight(n, files[n]) for n in body["primary"].values()}
    # a failed verify may be the machine's doing (memory, a missing toolchain): not cached
    passed = body["verify"] is None or body["verify"]["ok"]
    return json_reply(body)._replace(cacheable=passed)


# -- build ------------------------------------------------------------------------------------

ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def zip_bytes(files: dict[str, str]) -> bytes:
    """A deterministic zip (sorted names, fixed times and modes) of file name -> text."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(files):
            info = zipfile.ZipInfo(name, ZIP_TIME)
            info.external_attr = 0o644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, files[name].encode("utf-8"))
    return buf.getvalue()


def op_build(req: dict) -> Reply:
    """``pgagen build`` of a spec sent as TOML text or as its tables: a zip of the files that
    ``pgagen build`` writes (byte-identical; the spec's ``out`` is ignored)."""
    from pgagen.build import library_files
    from pgagen.frontend.spec import SpecError, parse_spec

    filename = req.get("filename") or "spec.toml"
    if not SAFE_NAME.match(filename) or filename.startswith("."):
        raise SpecError(f"bad spec file name '{filename}': letters, digits, _ . - only")
    try:
        spec = parse_spec(req["spec"], filename)
        files, skipped = library_files(spec, f"build {filename}", jobs=1)
        plain_names(files)
    except (TypeError, AttributeError) as err:   # a JSON spec with values of the wrong type
        raise SpecError(f"{filename}: malformed spec ({err})") from None
    stem = spec.name
    specs = spec.kernels
    return Reply(200, ZIP, zip_bytes(files), {
        "Content-Disposition": f'attachment; filename="{stem}.zip"',
        "X-Pgagen-Kernels": str(len(specs) - len(skipped)),
        "X-Pgagen-Skipped": ",".join(skipped)})


# -- tables and conventions -------------------------------------------------------------------

def op_table(req: dict) -> Reply:
    """``pgagen table --format json``."""
    from pgagen.requests import PRODUCTS, product_table
    from pgagen.core.profiles import get_profile

    if req["product"] not in PRODUCTS:
        raise ValueError(f"unknown product '{req['product']}' (known: {', '.join(PRODUCTS)})")
    get_profile(req["profile"])
    return json_reply(product_table(req["dim"], req["product"], req["profile"]))


def op_conventions(req: dict) -> Reply:
    """``pgagen conventions --format json``."""
    from pgagen import conventions as C
    from pgagen.core.profiles import PROFILES

    checks = req.get("checks") or list(C.CHECKS)
    for c in checks:
        if c not in C.CHECKS:
            raise ValueError(f"unknown check '{c}' (known: {', '.join(C.CHECKS)})")
    return json_reply(C.report(C.parse_dims(req["dims"]), req.get("profiles") or list(PROFILES),
                               checks))


def op_compare(req: dict) -> Reply:
    """``pgagen conventions --compare P1 P2 --format json`` (one entry per dimension)."""
    from pgagen import conventions as C
    from pgagen.core.profiles import get_profile

    get_profile(req["from"])
    get_profile(req["to"])
    return json_reply([C.compare(req["from"], req["to"], d) for d in C.parse_dims(req["dims"])])


OPS: dict[str, Callable[[dict], Reply]] = {
    "count": op_count, "derive": op_derive, "gen": op_gen, "build": op_build,
    "table": op_table, "conventions": op_conventions, "compare": op_compare}


def execute(op: str, req: dict) -> Reply:
    """Run one operation; a bad request becomes a 400 reply with the CLI's one-line message,
    a product over the size budget a 422."""
    from pgagen.budget import BudgetExceeded
    from pgagen.requests import error_message
    from pgagen.frontend.expr import ExprError

    try:
        return OPS[op](req)
    except BudgetExceeded as err:                 # the size budget (a BaseException)
        return error_reply(422, "budget", str(err))
    except (ValueError, KeyError, RuntimeError) as err:
        if isinstance(err, RecursionError):
            return error_reply(400, "bad_expression", "expression nested too deeply")
        column = err.pos if isinstance(err, ExprError) else None
        return error_reply(400, _error_code(err), error_message(err), column)
