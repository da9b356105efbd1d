"""The Python rows of `pgagen bench`: the generated module's kernels on numpy arrays
(``lang: python``) beside numpy's own ``A @ X + t`` into preallocated arrays (``lang: numpy``):
points ``matmul`` (``np.matmul(A, X, out=out); out += t``) and ``matmul-rows`` (t added row
by row), lines and planes ``matmul`` with the matching 6×6 / 4×4 matrix (t = 0).  A and t
are computed once, outside the timed loop; the generated batch forms must agree with them.

Inputs are arrays of fields (one numpy array per coefficient, the module's calling
convention); a kernel's batch form, where the module has one, is used for points_batch.
Times: best of REPS (at least MIN_REPS for N ≤ 2^16) interleaved samples of
time.perf_counter, ns per element, the rows in a new (seeded) random order each repetition.
"""

from __future__ import annotations

import importlib.util
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np

PREFIXES = {"float": ("pga3df", np.float32), "double": ("pga3dd", np.float64)}
#: at least this many interleaved samples per row for cache-resident N (≤ 2^16): such a Python
#: sample is short (about 1 ms), and on the shared machine the best of 9 still carries other
#: work's noise into the ratios
MIN_REPS = 40


def _module(tmp: Path, prefix: str):
    spec = importlib.util.spec_from_file_location(f"_bench_{prefix}", tmp / f"{prefix}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod        # numba's cache of the compiled forms finds it by name
    spec.loader.exec_module(mod)
    return mod


def _motors(rng, n: int, dtype) -> np.ndarray:
    """n normalized motors (rotor times translator), shape (8, n), order s e23 e31 e12 e01
    e02 e03 e0123."""
    axis = rng.standard_normal((3, n))
    axis /= np.linalg.norm(axis, axis=0)
    phi = rng.uniform(-0.3, 0.3, n)
    c, s = np.cos(phi / 2), np.sin(phi / 2)
    r = np.stack([c, *(s * axis)])                                  # s, e23, e31, e12
    t = rng.uniform(-0.5, 0.5, (3, n))                              # e01, e02, e03
    # (c + B)(1 + T e0): the e0i part is c t + B × t-ish; compute with the generic product
    m = np.zeros((8, n))
    m[:4] = r
    # product rotor * translator (1 + t1 e01 + t2 e02 + t3 e03) in the guided tour's basis
    b1, b2, b3 = r[1], r[2], r[3]
    t1, t2, t3 = t
    m[4] = c * t1 + b2 * t3 * -1 + b3 * t2
    m[5] = c * t2 + b1 * t3 - b3 * t1
    m[6] = c * t3 - b1 * t2 + b2 * t1
    m[7] = b1 * t1 + b2 * t2 + b3 * t3
    return m.astype(dtype)


def _affine(A: np.ndarray, X: np.ndarray) -> np.ndarray:
    """A @ X in float64 (the reference the timed forms are checked against)."""
    return A.astype(np.float64) @ X.astype(np.float64)


def _agree(got: np.ndarray, want: np.ndarray, scalar: str, row: str) -> None:
    """The generated batch form computes numpy's product (or the bench fails)."""
    tol = 1e-4 if scalar == "float" else 1e-10
    if got.shape != want.shape or not np.allclose(got, want, rtol=tol, atol=tol):
        raise RuntimeError(f"bench: python {row} ({scalar}) disagrees with numpy's A @ X + t")


def _affine_case(mod, kernel: str, row: str, scalar: str, m1, X: np.ndarray) -> list[tuple]:
    """The batch form on its BatchAffine prepared once (``<k>_affine``, the setup outside the
    timed loop as numpy's A and t are): form ``soa-affine``; none for a module without it."""
    prepare = getattr(mod, f"{kernel}_affine", None)
    if prepare is None:
        return []
    f, aff = getattr(mod, f"{kernel}_batch_soa"), prepare(m1, X.dtype)
    _agree(f(aff, X), f(m1, X).astype(np.float64), scalar, row)
    return [(row, "python", scalar, "soa-affine",
             lambda f=f, aff=aff, X=X, d=np.empty_like(X): f(aff, X, out=d))]


def _numba_cases(mod, scalar: str, m1, pt, Ms, Ma, Mb, L, Q) -> list[tuple]:
    """The module's compiled forms (``<k>_numba``, ``<k>_batch_numba``, form ``numba``) into
    preallocated outputs, where numba is installed; the first (untimed) call compiles."""
    if getattr(mod, "_numba", None) is None:
        return []
    out = {k: getattr(mod, k)(*(np.empty_like(X[0]) for _ in getattr(mod, k)._fields))
           for k, X in (("Point", pt), ("Line", L), ("Plane", Q), ("Motor", Ma))}
    line, plane = mod.Line(*L), mod.Plane(*Q)
    ma, mb, ms = mod.Motor(*Ma), mod.Motor(*Mb), mod.Motor(*Ms)
    calls = [("points_batch", "motor_on_unit_point_batch_numba", (m1, pt), "Point"),
             ("motor_per_point", "motor_on_unit_point_numba", (ms, pt), "Point"),
             ("motor_motor", "gp_motor_motor_numba", (ma, mb), "Motor"),
             ("lines_batch", "motor_on_line_batch_numba", (m1, line), "Line"),
             ("planes_batch", "motor_on_plane_batch_numba", (m1, plane), "Plane")]
    return [(row, "python", scalar, "numba",
             lambda f=getattr(mod, fn), a=args, o=out[kind]: f(*a, out=o))
            for row, fn, args, kind in calls if hasattr(mod, fn)]


def run(tmp: Path, ns: list[int], reps: int) -> list[dict]:
    rows = []
    for n in ns:
        cases = []
        for scalar, (prefix, dtype) in PREFIXES.items():
            mod = _module(tmp, prefix)
            rng = np.random.default_rng(7)
            M1 = _motors(rng, 1, dtype)[:, 0]
            Ms, Ma, Mb = (_motors(rng, n, dtype) for _ in range(3))
            X = rng.uniform(-1, 1, (3, n)).astype(dtype)
            L = rng.uniform(-1, 1, (6, n)).astype(dtype)
            Q = rng.uniform(-1, 1, (4, n)).astype(dtype)
            # the one ABI: a NamedTuple per kind
            pt = mod.Point(np.ones(n, dtype), X[0], X[1], X[2])
            m1 = mod.Motor(*(dtype(v) for v in M1))
            # the numpy references: A (and t) from the kernels on the origin and the e_j,
            # computed once outside the timed loop, the products into preallocated arrays
            o = np.array(mod.motor_on_unit_point(m1, mod.Point(1.0, 0.0, 0.0, 0.0))[1:], dtype=dtype)
            R = np.stack([np.array(mod.motor_on_unit_point(m1, mod.Point(1.0, *np.eye(3)[j]))[1:])
                          - o for j in range(3)], axis=1).astype(dtype)
            t = o.reshape(3, 1)
            t0, t1, t2 = (float(v) for v in o)
            out = np.empty_like(X)

            def numpy_affine(R=R, X=X, t=t, out=out):
                np.matmul(R, X, out=out)
                out += t

            def numpy_affine_rows(R=R, X=X, t0=t0, t1=t1, t2=t2, out=out):
                np.matmul(R, X, out=out)        # t row by row: no broadcast of a (3, 1) array
                r = out[0]
                r += t0
                r = out[1]
                r += t1
                r = out[2]
                r += t2

            cases += [("points_batch", "numpy", scalar, "matmul", numpy_affine),
                      ("points_batch", "numpy", scalar, "matmul-rows", numpy_affine_rows),
                      ("points_batch", "python", scalar, "fields",
                       lambda mod=mod, m1=m1, pt=pt: mod.motor_on_unit_point(m1, pt))]
            soa = getattr(mod, "motor_on_unit_point_batch_soa", None)
            if soa is not None:
                _agree(soa(m1, X), _affine(R, X) + t, scalar, "points_batch")
                cases.append(("points_batch", "python", scalar, "soa-matmul",
                              lambda f=soa, m1=m1, X=X, d=np.empty_like(X): f(m1, X, out=d)))
                cases += _affine_case(mod, "motor_on_unit_point", "points_batch", scalar, m1, X)
            for row, kernel, kind, data in (("lines_batch", "motor_on_line", "Line", L),
                                            ("planes_batch", "motor_on_plane", "Plane", Q)):
                # the matching linear map (t = 0): column j = the kernel on the j-th basis element
                k = getattr(mod, kernel)
                eye = np.eye(len(data))
                A = np.stack([np.array(k(m1, getattr(mod, kind)(*eye[j]))) for j in
                              range(len(data))], axis=1).astype(dtype)
                cases.append((row, "numpy", scalar, "matmul",
                              lambda A=A, X=data, d=np.empty_like(data): np.matmul(A, X, out=d)))
                f = getattr(mod, f"{kernel}_batch_soa", None)
                if f is not None:
                    _agree(f(m1, data), _affine(A, data), scalar, row)
                    cases.append((row, "python", scalar, "soa-matmul",
                                  lambda f=f, m1=m1, X=data, d=np.empty_like(data):
                                  f(m1, X, out=d)))
                    cases += _affine_case(mod, kernel, row, scalar, m1, data)
            cases += [
                ("motor_per_point", "python", scalar, "fields",
                 lambda mod=mod, Ms=Ms, pt=pt: mod.motor_on_unit_point(mod.Motor(*Ms), pt)),
                ("motor_motor", "python", scalar, "fields",
                 lambda mod=mod, Ma=Ma, Mb=Mb: mod.gp_motor_motor(mod.Motor(*Ma), mod.Motor(*Mb))),
                ("lines_batch", "python", scalar, "fields",
                 lambda mod=mod, m1=m1, L=L: mod.motor_on_line(m1, mod.Line(*L))),
                ("planes_batch", "python", scalar, "fields",
                 lambda mod=mod, m1=m1, Q=Q: mod.motor_on_plane(m1, mod.Plane(*Q))),
            ]
            cases += _numba_cases(mod, scalar, m1, pt, Ms, Ma, Mb, L, Q)
        inner = max(1, (1 << 18) // n)
        samples = [[] for _ in cases]
        order = list(range(len(cases)))
        shuffle = random.Random(n).shuffle
        for r in range((max(reps, MIN_REPS) if n <= 1 << 16 else reps) + 1):
            shuffle(order)          # no row always runs after the same one (caches, pages)
            for k in order:
                fn = cases[k][4]
                t0 = time.perf_counter()
                for _ in range(inner):
                    fn()
                dt = (time.perf_counter() - t0) * 1e9 / (inner * n)
                if r:
                    samples[k].append(dt)
        for (row, lang, scalar, form, _), s in zip(cases, samples):
            best = min(s)
            rows.append({"row": row, "lang": lang, "scalar": scalar, "n": n, "form": form,
                         "flags": "", "ns": best,
                         "spread": statistics.median(s) / best - 1.0})
    return rows
