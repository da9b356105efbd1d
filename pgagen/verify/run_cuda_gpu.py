"""Verify stage, the CUDA runner's device check (docs/design.md §14): where cupy finds a CUDA
device, the header's ``__global__`` batch kernels (``<k>_soa``, ``<k>_batch_soa``,
``<k>_batch``) run on it from the emitted source (``cupy.RawModule``, NVRTC underneath) on
the kernels' samples, compared with the reference like the host run (rows ``cuda_gpu``).
Without cupy or a device the check does not apply and gives no rows.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from pgagen.verify.compare import compare
from pgagen.verify.model import (CheckedKernel, VerifyRow, batch_row, batch_sym, fail_row,
                                 precision)

#: the rows' language
LANG = "cuda_gpu"
#: threads per block of the launches
BLOCK = 128
#: the batch symbols the device check launches
BATCH_KEYS = ("batch",)


def _cupy():
    """cupy where it is installed and sees a CUDA device, else None."""
    try:
        import cupy
        return cupy if cupy.cuda.runtime.getDeviceCount() > 0 else None
    except Exception:           # no cupy, no driver, no device: the check does not apply
        return None


def applies(kernels: list[CheckedKernel]) -> bool:
    """Whether a device is there and a kernel has a CUDA batch kernel."""
    has = any("cuda" in e for k in kernels for e in k.forms.values()) or \
        any(batch_sym(k, "cuda", BATCH_KEYS) for k in kernels)
    return has and _cupy() is not None


def struct_value(fields: dict[str, float], dtype) -> np.ndarray:
    """A struct passed by value: a one-element array of a structured dtype with the struct's
    fields in order (cupy passes its bytes as the argument)."""
    rec = np.zeros(1, dtype=np.dtype([(f, dtype) for f in fields]))
    for f, v in fields.items():
        rec[f] = v
    return rec


def sample_struct(alg, fields: list[str], values: dict, i: int, dtype) -> np.ndarray:
    """Sample ``i`` of an input (its blades ``fields``) as a struct passed by value."""
    return struct_value({alg.field(b): values[b][i] for b in fields}, dtype)


def _launch(cp, fn, n: int, args: list) -> None:
    fn(((n + BLOCK - 1) // BLOCK,), (BLOCK,), tuple(args))
    cp.cuda.runtime.deviceSynchronize()


def _outputs(k: CheckedKernel, entry: dict, outs: list[np.ndarray], n: int) -> np.ndarray:
    """(fields, n) of the stored outputs and the constants (rationals, ``e123 = 1``)."""
    got = np.zeros((len(k.out_fields), n))
    for b, arr in zip(entry["outputs"], outs):
        got[k.out_fields.index(b)] = arr
    for c in entry.get("constants") or []:
        b, value = c.split(" = ")
        got[k.out_fields.index(b)] = float(Fraction(value))
    return got


def soa_fields(cp, module, k: CheckedKernel, form: str, entry: dict, dtype, alg) -> np.ndarray:
    """(fields, n) of ``<k>_soa`` on the samples, or of ``<k>_batch_soa`` with sample i's
    versor on all n elements, keeping output i."""
    n, fn = k.n, module.get_function(entry["cuda"])
    ins = [cp.asarray(np.asarray(k.values[s.split(".")[0]][s.split(".")[1]], dtype=dtype))
           for s in entry["inputs"]]
    outs = [cp.zeros(n, dtype=dtype) for _ in entry["outputs"]]
    if form == "soa":
        _launch(cp, fn, n, [np.uint64(n), *ins, *outs])
        return _outputs(k, entry, [cp.asnumpy(o) for o in outs], n)
    (vname,) = entry["by_value"]
    inp = next(i for i in k.inputs if i.name == vname)
    rows = []
    for i in range(n):
        _launch(cp, fn, n, [sample_struct(alg, inp.fields, k.values[vname], i, dtype),
                            np.uint64(n), *ins, *outs])
        rows.append([cp.asnumpy(o)[i] for o in outs])
    cols = np.array(rows, dtype=np.float64).reshape(n, len(outs)).T
    return _outputs(k, entry, list(cols), n)


def batch_fields(cp, module, k: CheckedKernel, dtype, alg) -> np.ndarray:
    """(fields, n) of ``<k>_batch`` with sample i's setup inputs on all n elements, keeping
    output i (one element input: an array of its structs)."""
    n, fn = k.n, module.get_function(k.batch.sym("cuda")["batch"])
    (e,) = k.batch.element
    el = k.inputs[e]
    aos = cp.asarray(np.stack([k.values[el.name][b] for b in el.fields], axis=1).astype(dtype))
    out = cp.zeros((n, len(k.out_fields)), dtype=dtype)
    got = np.zeros((len(k.out_fields), n))
    for i in range(n):
        setup = [sample_struct(alg, k.inputs[a].fields,
                               k.values[k.inputs[a].name], i, dtype)
                 for a in k.batch.setup]
        _launch(cp, fn, n, [*setup, aos, out, np.uint64(n)])
        got[:, i] = cp.asnumpy(out)[i]
    return got


def check(run, kernels: list[CheckedKernel], gl, builts) -> list[VerifyRow]:
    """The device rows of every CUDA batch kernel (a failure to build or launch is a failing
    row naming it)."""
    cp, prec = _cupy(), precision(run.manifest)
    dtype = np.float32 if prec == "float" else np.float64
    todo = [k for k in kernels if k.ref_error is None]
    try:
        source = (run.folder / run.manifest["files"]["cuda"]).read_text()
        module = cp.RawModule(code=source, options=("--std=c++17",))
    except Exception as exc:    # the device's compile: every row fails with its message
        return [fail_row(k, LANG, f"cupy.RawModule: {exc}") for k in todo]
    rows = []
    for k in todo:
        for form, entry in k.forms.items():
            if "cuda" not in entry or form not in ("soa", "batch_soa"):
                continue
            name = f"{k.name}_{form}"
            try:
                got = soa_fields(cp, module, k, form, entry, dtype, run.alg)
                rows.append(compare(k, LANG, prec, got, k.out_fields, run.alg)
                            ._replace(kernel=name))
            except Exception as exc:    # a launch that fails is that row's failure
                rows.append(fail_row(k, LANG, f"launch failed: {exc}")._replace(kernel=name))
        if batch_sym(k, "cuda", BATCH_KEYS) and len(k.batch.element) == 1:
            try:
                got = batch_fields(cp, module, k, dtype, run.alg)
                rows.append(batch_row(compare(k, LANG, prec, got, k.out_fields, run.alg), k))
            except Exception as exc:
                rows.append(batch_row(fail_row(k, LANG, f"launch failed: {exc}"), k))
    return rows
