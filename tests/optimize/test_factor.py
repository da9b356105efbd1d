"""Kernel extraction (pgagen.optimize.factor): rewrites are exact, shared kernels are found, and the
motor-on-plane sandwich reaches the hand-optimized 26/18 through it."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pgagen.core import poly as P
from pgagen.optimize import program as prog_mod
from pgagen.optimize.factor import extract_kernels
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference

from helpers import normalized_motor


def _mono(**exps) -> int:
    names = "abcdefxyz"
    return P.from_exponents([exps.get(n, 0) for n in names])


def _poly(terms: dict[str, int]) -> P.Poly:
    """'a*x' -> coefficient; variables a..f, x, y, z are 0..8."""
    out: P.Poly = {}
    for text, c in terms.items():
        exps: dict[str, int] = {}
        for v in text.split("*"):
            if v != "1":
                exps[v] = exps.get(v, 0) + 1
        P.add_into(out, {_mono(**exps): c})
    return out


class _Defs:
    """A define() for extract_kernels that records the kernels as variables 9, 10, ..."""

    def __init__(self, nvars: int = 9):
        self.kernels: dict[int, P.Poly] = {}
        self.next = nvars

    def __call__(self, kernel: P.Poly) -> int:
        i = self.next
        self.next += 1
        self.kernels[i] = dict(kernel)
        return i


def _expand(pool: dict, defs: _Defs) -> dict:
    """Substitute the kernels back (until none is left: kernels may use later kernels)."""
    values = {i: pool[("kernel", i)] for i in defs.kernels if ("kernel", i) in pool}
    for _ in values:
        values = {i: P.substitute(p, values, defs.next) for i, p in values.items()}
    return {k: P.substitute(p, values, defs.next) for k, p in pool.items()
            if k[0] != "kernel"}


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=1, max_size=40))
def test_monomial_divides_and_gcd(pairs):
    """poly.divides (borrow trick on packed exponents) and monomial_gcd against exponents."""
    a = P.from_exponents([x for x, _ in pairs])
    b = P.from_exponents([y for _, y in pairs])
    assert P.divides(a, b) == all(x <= y for x, y in pairs)
    assert P.monomial_gcd([a, b]) == P.from_exponents([min(x, y) for x, y in pairs])
    assert P.degree(a) == sum(x for x, _ in pairs)


def test_shared_kernel_is_extracted_once():
    # x (a + b + c) in p, -2 y (a + b + c) in q, z (a + b + c) + d in r
    p = _poly({"x*a": 1, "x*b": 1, "x*c": 1, "e": 1})
    q = _poly({"y*a": -2, "y*b": -2, "y*c": -2})
    r = _poly({"z*a": 1, "z*b": 1, "z*c": 1, "d": 1})
    defs = _Defs()
    out = extract_kernels({("out", "p"): p, ("out", "q"): q, ("out", "r"): r}, defs)
    assert list(defs.kernels.values()) == [_poly({"a": 1, "b": 1, "c": 1})]
    (k,) = defs.kernels
    kv = P.var(k)
    assert out[("out", "p")] == P.add(P.mul(P.var(6), kv), P.var(4))
    assert out[("out", "q")] == P.scale(P.mul(P.var(7), kv), -2)
    assert out[("out", "r")] == P.add(P.mul(P.var(8), kv), P.var(3))
    assert _expand(out, defs) == {("out", "p"): p, ("out", "q"): q, ("out", "r"): r}


def test_nothing_shared_nothing_extracted():
    p = _poly({"x*a": 1, "y*b": 1})
    q = _poly({"z*c": 1, "d": 3})
    defs = _Defs()
    out = extract_kernels({"p": p, "q": q}, defs)
    assert not defs.kernels and out == {"p": p, "q": q}


def test_common_part_of_different_quotients():
    # the quotients by x and by y differ (f only with y), their common part a - b is shared
    p = _poly({"x*a": 1, "x*b": -1, "x*c": 1, "d": 1})
    q = _poly({"y*a": 3, "y*b": -3, "y*f": 1})
    r = _poly({"z*a": 1, "z*b": -1})
    defs = _Defs()
    out = extract_kernels({"p": p, "q": q, "r": r}, defs)
    assert _poly({"a": 1, "b": -1}) in defs.kernels.values()
    assert _expand(out, defs) == {"p": p, "q": q, "r": r}


_VARS = st.integers(min_value=0, max_value=5)
_TERM = st.tuples(st.lists(_VARS, min_size=1, max_size=3),
                  st.sampled_from([1, -1, 2, -3]))


@settings(max_examples=150, deadline=None)
@given(st.lists(st.lists(_TERM, min_size=1, max_size=12), min_size=1, max_size=4))
def test_rewrite_is_exact(raw):
    pool = {}
    for n, terms in enumerate(raw):
        p: P.Poly = {}
        for vs, c in terms:
            m = sum(1 << (P.BITS * v) for v in vs)
            P.add_into(p, {m: c})
        pool[("out", n)] = p
    defs = _Defs(nvars=6)
    out = extract_kernels(pool, defs)
    assert _expand(out, defs) == {k: v for k, v in pool.items()}
    # every kernel is used at least twice (that is what pays for it)
    uses = {i: 0 for i in defs.kernels if ("kernel", i) in out}
    for p in out.values():
        for m in p:
            for i in uses:
                uses[i] += (m >> (P.BITS * i)) & P.MASK
    assert all(n >= 2 for n in uses.values()), uses


def test_motor_on_plane_reaches_26_18_and_is_right():
    spec = KernelSpec("motor_on_plane", "M >> p", 3, [("M", "motor"), ("p", "plane")],
                      [("M", "normalized")])
    k = compile_kernel(spec)
    assert (k.ops["mul"], k.ops["add"], k.ops["neg"]) == (26, 18, 0)
    assert any(v.name.startswith("k") and v.op == "poly" for v in k.program.ctx.vars)  # extracted
    # the program (with its extracted kernels) against the independent reference
    rng = np.random.default_rng(7)
    n = 50
    inputs = {"M": normalized_motor(3, rng, n),
              "p": {b: rng.standard_normal(n) for b in ("e1", "e2", "e3", "e0")}}
    got = prog_mod.evaluate(k.program, inputs)
    names = [b.name for b in k.out_blades]
    want = np.asarray(reference.evaluate_named("M >> p", 3, inputs, names), dtype=float)
    for i, name in enumerate(names):
        assert np.allclose(got[name], want[i], rtol=1e-12, atol=1e-12), name


def test_extraction_is_kept_only_when_cheaper():
    """A product with nothing to share compiles to the same count with and without."""
    k = compile_kernel(KernelSpec("gp", "A * B", 3, [("A", "multivector"),
                                                     ("B", "multivector")]))
    assert (k.ops["mul"], k.ops["add"]) == (192, 176)
