"""Verify stage: compare an emitted kernel's outputs with the reference, blade by blade, under
the precision's tolerances.
"""

from __future__ import annotations

import math

import numpy as np

from pgagen.verify.jacobian import tolerances
from pgagen.verify.model import AlgebraInfo, CheckedKernel, VerifyRow


def compare(k: CheckedKernel, lang: str, prec: str, got_fields: np.ndarray, fields: list[str],
            alg: AlgebraInfo, extra_note: str = "", labels: list[str] | None = None,
            sample_index: np.ndarray | None = None) -> VerifyRow:
    """got_fields: (len(fields), m) values of the emitted code; sample_index maps its columns
    to samples (default: 0..n-1)."""
    rtol, atol = tolerances(k, prec)
    want_all = k.want[prec]
    valid_all = k.valid[prec]
    if sample_index is None:
        sample_index = np.arange(k.n)
    labels = labels or [k.labels[j] for j in sample_index]
    got = np.zeros((len(alg.basis), len(sample_index)))
    for i, b in enumerate(fields):
        got[alg.basis.index(b)] = got_fields[i]
    want = want_all[:, sample_index]
    valid = valid_all[sample_index]
    n_skip = int((~valid_all).sum())
    if not valid.any():
        return VerifyRow(k.name, lang, math.nan, math.nan, False,
                         f"all {k.n} samples skipped (reference nan/inf or error)")
    g, w = got[:, valid], want[:, valid]
    cols = np.nonzero(valid)[0]
    scale = np.maximum(1.0, np.max(np.abs(w), axis=0))
    err = np.abs(g - w)
    err = np.where(np.isnan(err), np.inf, err)
    tol = atol + rtol * scale
    max_abs = float(err.max())
    max_rel = float((err / scale).max())
    ratio = err / tol
    if np.all(err <= tol):
        msg = f"{k.n} samples" + (f", {n_skip} skipped" if n_skip else "")
        if extra_note:
            msg += f"; {extra_note}"
        return VerifyRow(k.name, lang, max_abs, max_rel, True, msg, rtol)
    bi, cj = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    blade = alg.basis[bi]
    j = cols[cj]
    where = "" if blade in fields else " (not in the emitted output)"
    bad_cols = np.any(err > tol, axis=0)
    nbad = len(set(sample_index[cols[bad_cols]].tolist()))
    ntot = len(set(sample_index[cols].tolist()))
    msg = (f"{nbad}/{ntot} samples off; worst: sample {int(sample_index[j])} "
           f"({labels[j]}), blade {blade}{where}: got {g[bi, cj]:.9g}, want {w[bi, cj]:.9g}")
    return VerifyRow(k.name, lang, max_abs, max_rel, False, msg, rtol)
