"""Verify stage, Python runner: import the emitted module by path and call it with numpy
arrays and with plain floats.
"""

from __future__ import annotations

import contextlib
import importlib.util
import itertools
import shutil
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

from pgagen.verify.compare import compare
from pgagen.verify.model import (AlgebraInfo, CheckedKernel, VerifyRow, batch_row, batch_sym,
                                 plain,
                                 fail_row)
from pgagen.verify.runner import Run, Runner, register_runner


#: how many samples the Python module is also called on with plain floats
PYTHON_SCALAR_CALLS = 3


def python_setup_source(folder: Path, manifest: dict):
    """setup(k, rounded values) -> (fields, n) via the Python module's <k>_setup, or None."""
    rel = (manifest.get("files") or {}).get("python")
    if not rel or not (folder / rel).is_file():
        return None
    state: dict = {}

    def setup(k: CheckedKernel, vals: dict) -> np.ndarray:
        if "mod" not in state:
            modname = f"_pgagen_verify_{next(_py_counter)}_{Path(rel).stem}"
            try:
                with numba_cache_elsewhere():       # nothing written beside the module
                    state["mod"] = import_python(folder / rel, modname)
            finally:
                sys.modules.pop(modname, None)
        sym = k.batch.sym("python") or {}
        fn = getattr(state["mod"], sym.get("setup", ""), None)
        if fn is None:
            raise ValueError(f"{rel} has no setup function {sym.get('setup')!r}")
        args = _py_args(state["mod"], k, k.batch.setup, vals)
        with np.errstate(all="ignore"):
            res = tuple(fn(*args))
        return np.stack([np.broadcast_to(np.asarray(r, dtype=np.float64), (k.n,))
                         for r in res]) if res else np.zeros((0, k.n))

    return setup


_py_counter = itertools.count()


def run_python(folder: Path, manifest: dict, kernels: list[CheckedKernel],
               alg: AlgebraInfo) -> list[VerifyRow]:
    """Import the emitted Python module and check every kernel (and batch form) in it."""
    with numba_cache_elsewhere():
        return _run_module(folder, manifest, kernels, alg)


def _run_module(folder: Path, manifest: dict, kernels: list[CheckedKernel],
                alg: AlgebraInfo) -> list[VerifyRow]:
    """:func:`run_python`'s work."""
    lang = "python"
    rel = manifest["files"]["python"]
    path = folder / rel
    if not path.is_file():
        return [fail_row(k, lang, f"Python module {rel} missing") for k in kernels]
    modname = f"_pgagen_verify_{next(_py_counter)}_{Path(rel).stem}"
    try:
        mod = import_python(path, modname)
    except Exception as exc:  # noqa: BLE001
        sys.modules.pop(modname, None)
        return [fail_row(k, lang, f"cannot import {rel}: {type(exc).__name__}: {exc}")
                for k in kernels]
    rows = []
    try:
        for k in kernels:
            sym = k.raw.get("symbols", {}).get("python")
            if not sym or "function" not in sym:
                rows.append(fail_row(k, lang, "no Python symbol in the manifest"))
                continue
            if sym.get("module") and sym["module"] != Path(rel).stem:
                rows.append(fail_row(k, lang, f"module {sym['module']} is not {rel}"))
                continue
            fn = getattr(mod, sym["function"], None)
            if fn is None:
                rows.append(fail_row(k, lang, f"{rel} has no function {sym['function']}"))
                continue
            rows.append(_python_kernel(k, fn, alg, mod))
            bsym = batch_sym(k, lang, RUNNER.batch_keys)
            if bsym:
                bfn = getattr(mod, bsym["batch"], None)
                if bfn is None:
                    rows.append(batch_row(fail_row(k, lang, f"{rel} has no function "
                                                          f"{bsym['batch']}"), k))
                    continue
                order = k.batch.setup + k.batch.element

                def batch_call(*args, _fn=bfn, _order=order):
                    return _fn(*[args[a] for a in _order])

                rows.append(batch_row(_python_kernel(k, batch_call, alg, mod), k))
            form = (k.forms.get("batch_soa") or {})
            if form.get("python"):                    # A @ X + t (emit/forms/soa.py)
                sfn = getattr(mod, form["python"], None)
                name = f"{k.name}_batch_soa"
                rows.append(_python_kernel(k, _soa_adapter(k, sfn, form), alg, mod)._replace(
                    kernel=name) if sfn else fail_row(k, lang, f"{rel} has no function "
                                                      f"{form['python']}")._replace(kernel=name))
            for name in ("numba", "batch_numba"):      # compiled loops (python_numba.py)
                nfn = getattr(mod, (k.forms.get(name) or {}).get("python") or "", None)
                if (k.forms.get(name) or {}).get("python"):
                    row = _python_kernel(k, _numba_adapter(nfn, name == "batch_numba"), alg,
                                         mod) if nfn else fail_row(k, lang, "missing function")
                    rows.append(row._replace(kernel=f"{k.name}_{name}"))
    finally:
        sys.modules.pop(modname, None)
    return rows


def _numba_adapter(fn, per_sample: bool):
    """``<k>_numba(A, B)`` (every input a NamedTuple of 1-D arrays of one length) called like
    the kernel: fields broadcast to arrays of the samples' length (their dtype kept), plain
    numbers as one-element arrays; ``<k>_batch_numba(V, X)`` (one V) per sample, its own V
    on its own element."""
    def arrays(args, n):
        return [type(a)(*(np.ascontiguousarray(np.broadcast_to(np.asarray(f), (n,)))
                          for f in a)) for a in args]

    def call(*args):
        sizes = [np.size(f) for a in args for f in a if np.ndim(f)]
        n = max(sizes) if sizes else 1
        if not per_sample:
            r = fn(*arrays(args, n))
        else:
            parts = [fn(type(args[0])(*(np.broadcast_to(np.asarray(f), (n,))[i].item()
                                        for f in args[0])),
                        *arrays([type(a)(*(np.broadcast_to(np.asarray(f), (n,))[i:i + 1]
                                           for f in a)) for a in args[1:]], 1))
                     for i in range(n)]
            r = type(parts[0])(*(np.concatenate(c) for c in zip(*parts)))
        return r if sizes else type(r)(*(float(x[0]) for x in r))

    return call


def _soa_adapter(k: CheckedKernel, fn, form: dict):
    """The batch form fn(V, X (fields, n)) called like the kernel: per sample its own versor
    on its own element; outputs in output.blades order, constants from the manifest."""
    consts = {c.split(" = ")[0]: float(c.split(" = ")[1]) for c in form.get("constants") or []}
    outs = list(form["outputs"])

    def call(v, x):
        typed = _py_typed(k)                   # NamedTuples: X's rows are the blades read
        if typed:
            x = [getattr(x, "s" if b == "1" else b) for b in k.inputs[1].blades]
        n = np.broadcast(*[np.asarray(c) for c in (*v, *x)]).size
        cols = []
        for i in range(n):
            vi = tuple(float(np.broadcast_to(c, (n,))[i]) for c in v)
            vi = type(v)(*vi) if typed else vi
            xi = np.array([[float(np.broadcast_to(c, (n,))[i])] for c in x])
            cols.append(np.asarray(fn(vi, xi))[:, 0])
        got = np.stack(cols, axis=1) if cols else np.zeros((len(outs), 0))
        by = {b: got[j] for j, b in enumerate(outs)}
        res = tuple(by[b] if b in by else np.full(n, consts.get(b, 0.0))
                    for b in (k.out_fields if typed else k.out_blades))
        return res if np.ndim(v[0]) else tuple(float(r[0]) for r in res)

    return call


@contextlib.contextmanager
def numba_cache_elsewhere():
    """While the module is checked, numba (where installed) puts the cache of its compiled
    forms (``cache=True``) in a temporary folder, not in ``__pycache__`` beside the module:
    verify writes nothing into the folder it checks."""
    config = sys.modules.get("numba.core.config")
    if config is None:
        try:
            from numba.core import config
        except Exception:          # noqa: BLE001 - no numba: the forms run the numpy kernels
            yield
            return
    before, tmp = config.CACHE_DIR, tempfile.mkdtemp(prefix="pgagen-numba-")
    config.CACHE_DIR = tmp
    try:
        yield
    finally:
        config.CACHE_DIR = before
        shutil.rmtree(tmp, ignore_errors=True)


def import_python(path: Path, modname: str):
    """Import the module at ``path`` under ``modname`` (registered in sys.modules)."""
    spec = importlib.util.spec_from_file_location(modname, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[modname] = mod
    spec.loader.exec_module(mod)
    return mod


def _py_typed(k: CheckedKernel) -> bool:
    """True when the manifest gives Python types (the one ABI: NamedTuples of all fields,
    plain scalars); else the module takes and returns tuples in ``blades`` order."""
    return "input_types" in (k.raw.get("symbols", {}).get("python") or {})


def _py_args(mod, k: CheckedKernel, which, vals: dict) -> list:
    """Python arguments: a plain value for a scalar, else the module's NamedTuple of the
    input's fields (types from the manifest's Python symbols)."""
    if not _py_typed(k):
        return [tuple(vals[k.inputs[a].name][b] for b in k.inputs[a].blades) for a in which]
    types = k.raw["symbols"]["python"]["input_types"]
    out = []
    for a in which:
        inp = k.inputs[a]
        if plain(inp.kind):
            out.append(vals[inp.name][inp.fields[0]])
        else:
            out.append(getattr(mod, types[a])(*(vals[inp.name][b] for b in inp.fields)))
    return out


def _python_kernel(k: CheckedKernel, fn, alg: AlgebraInfo, mod=None) -> VerifyRow:
    lang = "python"
    outs = k.out_fields if _py_typed(k) else k.out_blades
    nb = len(outs)

    def call(args, m):
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = fn(*args)
        res = (res,) if _py_typed(k) and plain(k.out_kind) else tuple(res)
        if len(res) != nb:
            raise ValueError(f"returned {len(res)} values, the output has {nb}")
        return np.stack([np.broadcast_to(np.asarray(r, dtype=np.float64), (m,)) for r in res]) \
            if nb else np.zeros((0, m))

    try:
        got = call(_py_args(mod, k, range(len(k.inputs)), k.values), k.n)
    except Exception as exc:  # noqa: BLE001
        return fail_row(k, lang, f"call with numpy arrays failed: {type(exc).__name__}: {exc}")
    m = min(PYTHON_SCALAR_CALLS, k.n)
    sc = np.zeros((nb, m))
    for j in range(m):
        try:
            vals = {i.name: {b: float(k.values[i.name][b][j]) for b in i.fields}
                    for i in k.inputs}
            sc[:, j] = call(_py_args(mod, k, range(len(k.inputs)), vals), 1)[:, 0]
        except Exception as exc:  # noqa: BLE001
            return fail_row(k, lang, f"call with floats failed: {type(exc).__name__}: {exc}")
    got_all = np.concatenate([got, sc], axis=1)
    index = np.concatenate([np.arange(k.n), np.arange(m)])
    labels = k.labels + [f"{lab}, float call" for lab in k.labels[:m]]
    return compare(k, lang, "double", got_all, outs, alg, labels=labels,
                    sample_index=index)


def _check(run: Run, kernels: list[CheckedKernel], built, gl) -> dict:
    """The emitted module imported and called (no build)."""
    with run.clock("python run"):
        return {r.kernel: r for r in run_python(run.folder, run.manifest, kernels, run.alg)}


RUNNER = register_runner(Runner("python", "python", _check, start_rank=5, run_rank=3,
                                batch=True, precision="double",
                                batch_keys=("batch",)))
