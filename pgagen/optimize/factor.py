"""Optimize: algebraic factorization by kernel extraction across polynomials.

A *kernel* of a polynomial p is a quotient p / c by a monomial c (the co-kernel) that no
monomial divides any more (Brayton and McMullen's algebraic division, as used for
multi-output polynomial optimization).  A kernel that occurs, up to a constant factor, in
several outputs (or several times in one) is computed once as a new defined variable k,
and each occurrence ``r · c · K`` becomes the single term ``r · c · k``.

This is what finds sharing that neither common subexpressions nor Horner's rule see, for
example in a normalized motor on a plane, whose reduced outputs (modulo the Study ideal)
share v = ⟨R n⟩₁ between the rotated normal, n + 2 q × v, and the offset,
δ + 2 (t · v + g q · n) (the sandwich of guided tour eq. 77; 26/18 in docs/design.md §6).

The extraction is greedy: every round scores each candidate kernel by the operations a flat
evaluation saves and takes the best, until nothing saves anything.  It is a heuristic, and
the caller keeps it only when the final program is cheaper.
"""

from __future__ import annotations

from fractions import Fraction

from pgagen.core import poly as P
from pgagen.optimize.cost import MODEL

#: pools of polynomials with more terms than this are left alone (the search is quadratic)
MAX_TERMS = 600
MAX_ROUNDS = 200


def _canonical(q: P.Poly) -> tuple | None:
    """The kernel of q as a hashable key: q = r · c · kernel with c the monomial gcd (so the
    kernel is cube-free) and r the coefficient of q's smallest monomial (so the kernel's is
    1); None when q has fewer than two terms."""
    if len(q) < 2:
        return None
    g = P.monomial_gcd(list(q))
    r = Fraction(q[min(q)])
    return tuple(sorted((m - g, P.normalize_coef(Fraction(c) / r)) for m, c in q.items()))


def _quotients(p: P.Poly, depth: int = 2):
    """Cube-free quotients of p by single variables, and of those again (``depth``)."""
    counts: dict[int, int] = {}
    for m in p:
        for i in P.monomial_exponents(m):
            counts[i] = counts.get(i, 0) + 1
    for i, n in counts.items():
        if n < 2:
            continue
        step = 1 << (P.BITS * i)
        q = {m - step: c for m, c in p.items() if (m >> (P.BITS * i)) & P.MASK}
        yield q
        if depth > 1:
            yield from _quotients(q, depth - 1)


def _occurrences(kernel: P.Poly, first: int, p: P.Poly):
    """Disjoint occurrences (co-kernel monomial, scale) of r · c · kernel inside p."""
    out = []
    taken: set[int] = set()
    k0 = kernel[first]
    rest = [(km, kc) for km, kc in kernel.items() if km != first]
    need = P.support(first)
    for m in sorted(p):
        if m in taken or P.support(m) & need != need or not P.divides(first, m):
            continue
        cm = m - first
        c = p[m]
        # p[km + cm] / kc == c / k0 for every kernel term, without dividing
        if all((t := km + cm) not in taken and p.get(t, 0) * k0 == c * kc for km, kc in rest):
            out.append((cm, Fraction(c) / Fraction(k0)))
            taken.add(m)
            taken.update(km + cm for km, _ in rest)
    return out


def extract_kernels(polys: dict, define, fresh: bool = False) -> dict:
    """Rewrite ``polys`` (key -> polynomial) with shared kernels factored out.

    ``define(kernel_poly) -> variable index`` introduces each kernel as a new variable; the
    kernels themselves join the pool, so kernels of kernels are found too.  Returns the new
    pool: the input keys plus ``('kernel', var)`` for every variable introduced.  ``fresh``:
    search the whole pool anew every round (what the remembering search must equal).
    """
    pool = {k: dict(p) for k, p in polys.items() if p}
    if sum(len(p) for p in pool.values()) > MAX_TERMS:
        return dict(polys)
    search = KernelSearch()
    changed = set(pool)
    for _ in range(MAX_ROUNDS):
        if fresh:
            search, changed = KernelSearch(), set(pool)
        best = search.best(pool, changed)
        if best is None:
            break
        kernel, occs = best
        kernel = dict(kernel)          # its own copy: the pool's entry changes in later rounds
        var = define(kernel)
        step = 1 << (P.BITS * var)
        for key, cm, r in occs:
            p = pool[key]
            for km in kernel:
                del p[km + cm]
            p[cm + step] = P.normalize_coef(r)
        pool[("kernel", var)] = kernel
        changed = {key for key, _, _ in occs} | {("kernel", var)}
    _inline_single_uses(pool)
    return {**{k: pool.get(k, {}) for k in polys}, **{k: v for k, v in pool.items()
                                                      if k not in polys}}


def _inline_single_uses(pool: dict) -> None:
    """A kernel that a later one absorbed may be left with one use: put it back there."""
    while True:
        uses: dict[int, int] = {k[1]: 0 for k in pool if k[0] == "kernel"}
        for p in pool.values():
            for m in p:
                for i, e in P.monomial_exponents(m).items():
                    if i in uses:
                        uses[i] += e
        single = [i for i, n in uses.items() if n == 1]
        if not single:
            return
        i = single[0]
        kernel = pool.pop(("kernel", i))
        nvars = max(max((m.bit_length() for p in pool.values() for m in p), default=0)
                    // P.BITS + 1, i + 1)
        for key, p in pool.items():
            if any((m >> (P.BITS * i)) & P.MASK for m in p):
                pool[key] = P.substitute(p, {i: kernel}, nvars)


class KernelSearch:
    """The greedy rounds' choice of the best kernel, remembering across rounds what only the
    polynomials changed since can alter: each polynomial's quotients, each candidate's
    occurrences in each polynomial, the common parts of each pair of quotients.  The choice
    is the one a fresh search of the whole pool makes, in the same order."""

    def __init__(self) -> None:
        self.quotients: dict = {}      # pool key -> canonical keys of its quotients
        self.found: dict = {}          # pool key -> {candidate: (occurrences, gain)}
        self.supports: dict = {}       # pool key -> its variable support
        self.kernels: dict = {}        # candidate -> (kernel, first, need, cost)
        self.common: dict = {}         # (quotient, quotient) -> their common parts

    def best(self, pool: dict, changed: set):
        """The candidate kernel (quotients seen twice, and common parts of quotients) with
        the largest positive saving over flat evaluation, with its disjoint occurrences; or
        None.  ``changed``: the pool keys whose polynomials changed since the last call."""
        for pkey in changed:
            p = pool[pkey]
            self.quotients[pkey] = [k for k in map(_canonical, _quotients(p)) if k is not None]
            self.found[pkey] = {}
            self.supports[pkey] = P.poly_support(p)
        seen: dict[tuple, int] = {}
        for pkey in pool:
            for key in self.quotients[pkey]:
                seen[key] = seen.get(key, 0) + 1
        candidates = dict.fromkeys(k for k, n in seen.items() if n > 1)
        _add_intersections(list(seen), candidates, self.common)
        best, best_gain = None, 0
        for key in candidates:
            kernel, first, need, cost_k = self._kernel(key)
            occs, gain = [], -cost_k
            for pkey, p in pool.items():
                if len(p) < len(kernel) or self.supports[pkey] & need != need:
                    continue
                found = self.found[pkey].get(key)
                if found is None:
                    found = self.found[pkey][key] = _gain(kernel, first, p)
                occs += [(pkey, cm, r) for cm, r in found[0]]
                gain += found[1]
            if len(occs) >= 2 and gain > best_gain:
                best, best_gain = (kernel, occs), gain
        return best

    def _kernel(self, key: tuple) -> tuple:
        info = self.kernels.get(key)
        if info is None:
            kernel = dict(key)
            cost = sum(MODEL.term(m, c) for m, c in kernel.items()) + len(kernel) - 1
            info = self.kernels[key] = (kernel, min(kernel), P.poly_support(kernel), cost)
        return info


def _gain(kernel: P.Poly, first: int, p: P.Poly) -> tuple[list, int]:
    """The disjoint occurrences (co-kernel, scale) of ``kernel`` in ``p`` and the operations
    that computing it once saves there over their flat evaluation."""
    occs, gain = [], 0
    for cm, r in _occurrences(kernel, first, p):
        flat = sum(MODEL.term(km + cm, r * Fraction(c)) for km, c in kernel.items())
        after = P.degree(cm) + (abs(r) != 1)
        gain += flat + len(kernel) - after - 1
        occs.append((cm, r))
    return occs, gain


def _add_intersections(keys: list[tuple], candidates: dict, memo: dict) -> None:
    """Common parts (up to a constant factor) of pairs of quotients, into ``candidates``;
    ``memo`` keeps each pair's parts for later rounds."""
    by_mono: dict[int, list[int]] = {}
    for idx, key in enumerate(keys):
        for m, _ in key:
            by_mono.setdefault(m, []).append(idx)
    pairs: set[tuple[int, int]] = set()
    for idxs in by_mono.values():
        if len(idxs) > 40:
            continue
        for a in range(len(idxs)):
            for b in range(a + 1, len(idxs)):
                pairs.add((idxs[a], idxs[b]))
    for a, b in pairs:
        parts = memo.get((keys[a], keys[b]))
        if parts is None:
            parts = memo[(keys[a], keys[b])] = _common_parts(keys[a], keys[b])
        for key in parts:
            candidates.setdefault(key, None)


def _common_parts(a: tuple, b: tuple) -> list[tuple]:
    """The canonical kernels of the parts that two quotients share up to a constant."""
    ka, kb = dict(a), dict(b)
    ratios: dict[Fraction, list[int]] = {}
    for m, c in ka.items():
        if m in kb:
            ratios.setdefault(Fraction(kb[m]) / Fraction(c), []).append(m)
    out = []
    for ms in ratios.values():
        if 2 <= len(ms) < min(len(ka), len(kb)) + 1:
            key = _canonical({m: ka[m] for m in ms})
            if key is not None:
                out.append(key)
    return out
