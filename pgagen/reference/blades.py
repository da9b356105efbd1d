"""Reference stage: the basis enumeration and basis-blade products by sorting index lists
(product tables per dimension and degenerate vector).
"""

from __future__ import annotations

import functools
from typing import Mapping, Sequence, Union

import numpy as np



ArrayLike = Union[float, int, np.ndarray]


NamedValues = Mapping[str, ArrayLike]


SENTINEL = 127  # larger than any basis index; marks an empty slot in a padded index list


def enumerate_blades(n: int) -> list[tuple[int, ...]]:
    """All subsets of {0..n-1}, grade by grade, lexicographic within a grade."""
    out: list[tuple[int, ...]] = []

    def combos(k: int, start: int, prefix: tuple[int, ...]) -> None:
        if len(prefix) == k:
            out.append(prefix)
            return
        for i in range(start, n):
            combos(k, i + 1, prefix + (i,))

    for k in range(n + 1):
        combos(k, 0, ())
    return out


def sort_products(lists: np.ndarray, metric: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Multiply rows of basis vectors: ``lists`` is (P, L) int, padded with SENTINEL.

    Each row is the concatenation e_{r0} e_{r1} ... of basis vectors.  The row is put in
    ascending order by adjacent transpositions (odd-even transposition sort = parallel bubble
    sort); each swap of two *distinct* real vectors flips the sign (e_i e_j = -e_j e_i).  Equal
    neighbours are then contracted with e_i e_i = metric[i].  Returns (sign, remaining rows),
    where removed / empty slots hold SENTINEL and the remaining indices are ascending.
    """
    a = lists.astype(np.int16).copy()
    P, L = a.shape
    parity = np.zeros(P, dtype=np.int64)
    for sweep in range(L):
        start = sweep % 2
        left = a[:, start:L - 1:2]
        right = a[:, start + 1:L:2]
        swap = left > right
        both_real = swap & (left != SENTINEL) & (right != SENTINEL)
        parity += both_real.sum(axis=1)
        new_left = np.where(swap, right, left)
        new_right = np.where(swap, left, right)
        a[:, start:L - 1:2] = new_left
        a[:, start + 1:L:2] = new_right
    sign = np.where(parity % 2 == 0, 1.0, -1.0)
    # contraction of equal neighbours: each index occurs at most twice (once per operand)
    for j in range(L - 1):
        eq = (a[:, j] == a[:, j + 1]) & (a[:, j] != SENTINEL)
        if eq.any():
            idx = a[eq, j].astype(np.int64)
            sign[eq] *= metric[idx]
            a[eq, j] = SENTINEL
            a[eq, j + 1] = SENTINEL
    return sign, a


class Table:
    """A sparse bilinear product table: out[K] += S * a[I] * b[J], sorted by K."""

    __slots__ = ("I", "J", "K", "S", "starts", "ukeys")

    def __init__(self, I: np.ndarray, J: np.ndarray, K: np.ndarray, S: np.ndarray):
        order = np.lexsort((J, I, K))
        self.I, self.J, self.K, self.S = I[order], J[order], K[order], S[order]
        if len(self.K):
            ukeys, starts = np.unique(self.K, return_index=True)
        else:
            ukeys, starts = np.zeros(0, np.int64), np.zeros(0, np.int64)
        self.ukeys, self.starts = ukeys, starts


@functools.lru_cache(maxsize=None)
def product_tables(d: int, degenerate: int) -> dict:
    """Cayley tables (gp, wedge, lc, rc) of R(d,0,1), computed once per (d, degenerate)."""
    n = d + 1
    blades = enumerate_blades(n)
    N = len(blades)
    metric = np.ones(n)
    metric[degenerate] = 0.0
    grades = np.array([len(b) for b in blades], dtype=np.int64)
    padded = np.full((N, n), SENTINEL, dtype=np.int16)
    for i, b in enumerate(blades):
        padded[i, :len(b)] = b
    lookup = index_lookup(blades, n)
    ii, jj = np.meshgrid(np.arange(N), np.arange(N), indexing="ij")
    ii, jj = ii.ravel(), jj.ravel()
    rows = np.concatenate([padded[ii], padded[jj]], axis=1)
    sign, rest = sort_products(rows, metric)
    kk = lookup[row_keys(rest)]
    gi, gj, gk = grades[ii], grades[jj], grades[kk]
    nz = sign != 0
    tabs = {
        "gp": Table(ii[nz], jj[nz], kk[nz], sign[nz]),
    }
    for name, sel in (("wedge", gk == gi + gj), ("lc", gk == gj - gi), ("rc", gk == gi - gj)):
        m = nz & sel
        tabs[name] = Table(ii[m], jj[m], kk[m], sign[m])
    return {"blades": blades, "grades": grades, "lookup": lookup, "tables": tabs,
            "metric": metric}


def row_keys(rows: np.ndarray) -> np.ndarray:
    """Identify each sorted index row (sentinel padded) by the set it holds (a lookup key)."""
    real = rows != SENTINEL
    weights = np.where(real, np.left_shift(1, np.where(real, rows, 0).astype(np.int64)), 0)
    return weights.sum(axis=1)


def index_lookup(blades: list[tuple[int, ...]], n: int) -> np.ndarray:
    """Array from the bit mask of an index tuple to its position in ``blades`` (−1: none)."""
    lookup = np.full(2 ** n, -1, dtype=np.int64)
    for i, b in enumerate(blades):
        lookup[sum(1 << k for k in b)] = i
    return lookup


def permutation_sign(indices: Sequence[int]) -> int:
    """Sign of bubble-sorting a list of distinct indices (number of swaps)."""
    a = list(indices)
    swaps = 0
    for i in range(len(a)):
        for j in range(len(a) - 1 - i):
            if a[j] > a[j + 1]:
                a[j], a[j + 1] = a[j + 1], a[j]
                swaps += 1
    return -1 if swaps % 2 else 1
