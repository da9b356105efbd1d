"""Reference stage: numeric matrix functions on left-multiplication matrices (checked
inverse, square root, logarithm) behind the reference's inverse, sqrt and log.
"""

from __future__ import annotations

import numpy as np



def norm1(A: np.ndarray) -> np.ndarray:
    """Matrix 1-norm (max column sum), batched over leading dims."""
    return np.abs(A).sum(axis=-2).max(axis=-1)


def checked_inv(L: np.ndarray, cond_limit: float, what: str) -> np.ndarray:
    """The inverse of the matrices L; ValueError(what) where one is singular or its 1-norm
    condition number exceeds ``cond_limit``."""
    try:
        Linv = np.linalg.inv(L)
    except np.linalg.LinAlgError:
        raise ValueError(what) from None
    cond = norm1(L) * norm1(Linv)
    if not np.all(np.isfinite(Linv)) or np.any(~np.isfinite(cond)) or np.any(cond > cond_limit):
        raise ValueError(what)
    return Linv


def sqrtm(A: np.ndarray, max_iter: int = 100) -> np.ndarray:
    """Principal matrix square root, Denman–Beavers product form (Higham 2008, eq. 6.17).

    M₀ = Y₀ = A;  M ← ½(I + ½(M + M⁻¹)),  Y ← ½ Y (I + M⁻¹);  Y → A^½, M → I."""
    n = A.shape[-1]
    eye = np.eye(n)
    M = A.copy()
    Y = A.copy()
    prev = np.inf
    for _ in range(max_iter):
        Minv = checked_inv(M, 1e14, "element has no principal square root")
        Y = 0.5 * Y @ (eye + Minv)
        M = 0.5 * (eye + 0.5 * (M + Minv))
        res = float(np.max(norm1(M - eye))) if M.size else 0.0
        if res < 1e-14 * n or (res < 1e-9 and res >= prev):  # converged, or at rounding floor
            break
        prev = res
    else:
        raise ValueError("square root iteration did not converge (no principal square root)")
    return Y


def logm(A: np.ndarray) -> np.ndarray:
    """Principal matrix logarithm by inverse scaling and squaring."""
    n = A.shape[-1]
    eye = np.eye(n)
    X = A.copy()
    k = 0
    while np.any(norm1(X - eye) > 0.25):
        X = sqrtm(X)
        k += 1
        if k > 64:
            raise ValueError("logarithm: repeated square roots do not approach 1")
    Z = (X - eye) @ checked_inv(X + eye, 1e14, "element has no principal logarithm")
    Z2 = Z @ Z
    term = Z
    total = Z.copy()
    for m in range(1, 60):
        term = term @ Z2
        add = term / (2 * m + 1)
        total = total + add
        if np.all(norm1(add) < 1e-18):
            break
    return 2.0 * total * (2.0 ** k)
