"""Verify stage: the reference Jacobian of a derivative kernel (docs/design.md §14,
docs/jacobians.md) — central finite differences of the reference evaluator.

Column c of ``diff(F, X)`` is (F(X + h e_c) − F(X − h e_c)) / 2h; column i of
``dleft(F, M)`` / ``dright(F, M)`` the same with M replaced by exp(±h e_i) M / M exp(±h e_i),
the exponential and the products being the reference's own.  The truncation error of a
central difference is O(h²) and its rounding error O(ε/h), so the tolerance is scaled by
the step: :func:`tolerance`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pgagen.reference import evaluator as REFERENCE
from pgagen.verify.model import AlgebraInfo, CheckedKernel, TOLERANCES

#: the step of the central differences (relative to 1: inputs are drawn of order 1)
STEP = 1e-5
#: the unit round-off of a double
EPS = float(np.finfo(float).eps)


def tolerance(step: float = STEP) -> float:
    """The relative tolerance of a central difference of step h: 10⁴ · (h² + ε/h), the
    truncation and rounding errors with room for third derivatives of order 10³ and for
    the reference's own rounding on inputs of order 10³ (its exp of a large bivector)."""
    return 1e4 * (step * step + EPS / step)


def moved(form: str, d: int, value: dict, blade: str, h: float, fields: list[str],
          profile: str | None = None) -> dict:
    """The input moved by h along column ``blade``: X + h e_c (diff), exp(h e_i) M (dleft)
    or M exp(h e_i) (dright), on ``fields``."""
    if form == "diff":
        out = dict(value)
        out[blade] = np.asarray(value[blade], dtype=float) + h
        return out
    text = "exp(A) * B" if form == "dleft" else "B * exp(A)"
    kw = {"profile": profile} if profile else {}
    res = REFERENCE.evaluate_named(text, d, {"A": {blade: h}, "B": value}, fields, **kw)
    return {b: res[i] for i, b in enumerate(fields)}


def finite_difference(expr: str, d: int, form: str, wrt: str, inputs: dict, rows: list[str],
                      cols: list[str], step=STEP, profile: str | None = None) -> np.ndarray:
    """(len(rows), len(cols), n): the central differences of the reference's F (``expr``,
    the kernel's F in canonical text) on ``inputs`` (input name -> {blade: values});
    ``step`` a number or one per sample."""
    kw = {"profile": profile} if profile else {}
    fields = list(inputs[wrt])
    columns = []
    for c in cols:
        ends = []
        for h in (step, -np.asarray(step)):
            env = dict(inputs)
            env[wrt] = moved(form, d, inputs[wrt], c, h, fields, profile)
            ends.append(np.asarray(REFERENCE.evaluate_named(expr, d, env, rows, **kw),
                                   dtype=float))
        columns.append((ends[0] - ends[1]) / (2 * step))
    return np.stack(columns, axis=1)


def worst_ratio(got: np.ndarray, want: np.ndarray, step: float = STEP) -> float:
    """The largest |got − want| over its tolerance, tolerance(step) · max(1, max |want|) per
    sample (last axis); ≤ 1 passes.  NaN in ``got`` fails."""
    scale = np.maximum(1.0, np.max(np.abs(want.reshape(-1, want.shape[-1])), axis=0))
    err = np.abs(got - want)
    err = np.where(np.isnan(err), np.inf, err)
    return float(np.max(err / (tolerance(step) * scale)))


# -- pgagen verify: derivative kernels of a manifest ------------------------------------------

def checked_expr(raw: dict) -> str:
    """The expression the reference evaluates for a manifest kernel: F of a derivative
    kernel (its ``jacobian.of``: the value rows), the kernel's own expression otherwise."""
    jac = raw.get("jacobian")
    return jac["of"] if isinstance(jac, dict) and "of" in jac else raw["expr"]


def with_entries(alg: AlgebraInfo, manifest: dict) -> AlgebraInfo:
    """The algebra of a run: the basis, then every derivative kernel's entry names (their
    output fields), so the runners and the comparison treat entries as outputs."""
    extra: list[str] = []
    for raw in manifest.get("kernels", []):
        for name in (raw.get("jacobian") or {}).get("entries", []):
            if name not in extra and name not in alg.basis:
                extra.append(name)
    return replace(alg, basis=alg.basis + extra, field_names=alg.field_names + extra)


def without_entries(alg: AlgebraInfo, manifest: dict) -> AlgebraInfo:
    """The algebra itself (what the sampler and the reference see)."""
    blades = len(manifest["algebra"]["basis"])
    return replace(alg, basis=alg.basis[:blades], field_names=alg.field_names[:blades])


def tolerances(k: CheckedKernel, prec: str) -> tuple[float, float]:
    """(rtol, atol) of a kernel: the precision's, and for a derivative kernel no tighter
    than the central differences allow (:func:`tolerance`)."""
    rtol, atol = TOLERANCES[prec]
    if k.raw.get("jacobian"):
        return max(rtol, tolerance()), max(atol, tolerance())
    return rtol, atol


def add_entries(kernels: list[CheckedKernel], alg: AlgebraInfo, manifest: dict) -> None:
    """Extend every kernel's reference results to the run's basis (:func:`with_entries`):
    zero entries for ordinary kernels, the central differences for derivative kernels, on
    the same inputs (rounded to float for float code) as their value rows (zero where the
    kernel returns the Jacobian alone)."""
    base = without_entries(alg, manifest)
    for k in kernels:
        jac = k.raw.get("jacobian")
        for prec, want in list(k.want.items()):
            full = np.zeros((len(alg.basis), want.shape[1]))
            if not jac or jac.get("with_value"):   # a Jacobian alone returns no value
                full[:len(base.basis)] = want
            if jac:
                vals = k.values if prec == "double" else {
                    nm: {b: v.astype(np.float32).astype(np.float64) for b, v in d.items()}
                    for nm, d in k.values.items()}
                fd = _differences(base, jac, vals)
                for r, row in enumerate(fd):
                    for c, col in enumerate(row):
                        full[alg.basis.index(entry(r, c, jac))] = col
                k.valid[prec] = k.valid[prec] & np.all(np.isfinite(fd), axis=(0, 1))
            k.want[prec] = full


def entry(r: int, c: int, jac: dict) -> str:
    """The output field of entry (r, c) of a manifest ``jacobian`` (row-major)."""
    return jac["entries"][r * len(jac["cols"]) + c]


def _differences(alg: AlgebraInfo, jac: dict, vals: dict) -> np.ndarray:
    """The central differences of F at the samples (one step for all: with inputs up to
    10³ the rounding error ε·|x|/h stays below the tolerance, and an oscillating F such as
    exp of a large bivector keeps its truncation error O(h²))."""
    with np.errstate(all="ignore"):
        return finite_difference(jac["of"], alg.dim, jac["form"], jac["wrt"], vals,
                                 jac["rows"], jac["cols"], STEP, alg.profile)
