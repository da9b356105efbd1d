"""Verify stage: the reference Jacobian of a derivative kernel (docs/design.md §14,
docs/jacobians.md) — central finite differences of the reference evaluator.

Column c of ``diff(F, X)`` is (F(X + h e_c) − F(X − h e_c)) / 2h; column i of
``dleft(F, M)`` / ``dright(F, M)`` the same with M replaced by exp(±h e_i) M / M exp(±h e_i),
the exponential and the products being the reference's own.  The truncation error of a
central difference is O(h²) and its rounding error O(ε/h), so the tolerance is scaled by
the step: :func:`tolerance`.
"""

from __future__ import annotations

import numpy as np

from pgagen.reference import evaluator as REFERENCE

#: the step of the central differences (relative to 1: inputs are drawn of order 1)
STEP = 1e-5
#: the unit round-off of a double
EPS = float(np.finfo(float).eps)


def tolerance(step: float = STEP) -> float:
    """The relative tolerance of a central difference of step h: 10³ · (h² + ε/h), the
    truncation and rounding errors with room for third derivatives of order 10²."""
    return 1e3 * (step * step + EPS / step)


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
                      cols: list[str], step: float = STEP,
                      profile: str | None = None) -> np.ndarray:
    """(len(rows), len(cols), n): the central differences of the reference's F (``expr``,
    the kernel's F in canonical text) on ``inputs`` (input name -> {blade: values})."""
    kw = {"profile": profile} if profile else {}
    fields = list(inputs[wrt])
    columns = []
    for c in cols:
        ends = []
        for h in (step, -step):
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
