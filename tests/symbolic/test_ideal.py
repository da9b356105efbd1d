"""The normalization ideal: pgagen's normal form against sympy.reduced, the generator
fallback for large ideals against random normalized motors, and the on-disk basis cache."""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest
import sympy

from pgagen.core import poly as P
from pgagen.derive.evaluate import derive
from pgagen.reference.evaluator import RefAlgebra
from pgagen.simplify import ideal


def _ctx(dim: int):
    return derive("M >> P", dim, [("M", "motor"), ("P", "point")],
                  [("M", "normalized"), ("P", "unit")]).ctx


def _random_poly(rng: random.Random, nvars: int, terms: int = 12, deg: int = 4) -> P.Poly:
    out: P.Poly = {}
    for _ in range(terms):
        m = P.from_exponents([0] * nvars)
        for _ in range(rng.randint(0, deg)):
            m += 1 << (P.BITS * rng.randrange(nvars))
        P.add_into(out, {m: Fraction(rng.randint(-5, 5), rng.randint(1, 3))})
    return out


def _sympy_normal_form(ctx, p: P.Poly) -> P.Poly:
    gens = ideal.ideal_generators(ctx)
    ivars = sorted(set().union(*(P.variables(g) for g in gens)))
    order = ivars + sorted(P.variables(p) - set(ivars))
    syms = sympy.symbols(f"x0:{len(order)}")
    n = max(order) + 1

    def to_sympy(q):
        return sympy.Poly.from_dict({tuple(P.exponents(m, n)[v] for v in order):
                                     sympy.Rational(c.numerator, c.denominator)
                                     for m, c in q.items()}, syms, domain="QQ")
    G = sympy.groebner([to_sympy(g) for g in gens], *syms, order="grevlex")
    _, r = sympy.reduced(to_sympy(p), list(G.polys), *syms, order="grevlex", polys=True)
    return {sum(e << (P.BITS * v) for e, v in zip(exps, order)): P.normalize_coef(
        Fraction(int(c.p), int(c.q))) for exps, c in r.terms() if c}


@pytest.mark.parametrize("seed", range(6))
def test_normal_form_equals_sympy_reduced(seed):
    ctx = _ctx(3)
    rng = random.Random(seed)
    p = _random_poly(rng, len(ctx.vars) + 2)   # motor, point and two foreign variables
    assert ideal.reduce_poly(ctx, p) == _sympy_normal_form(ctx, p)


def _normalized_motor_values(ctx, dim: int, rng: np.random.Generator) -> dict[int, float]:
    ref = RefAlgebra(dim)
    motor = ref.exp(ref.random(rng, grades=[2]) * 0.7)      # exp of a bivector: M M~ = 1
    vals = {}
    for i, var in enumerate(ctx.vars):
        if var.input == "M":
            vals[i] = float(ref.to_named(motor, [var.blade])[0])
        else:
            vals[i] = float(rng.standard_normal())
    return vals


@pytest.mark.parametrize("dim,limit", [(3, 0), (3, ideal.GROEBNER_MAX_VARS), (5, None)])
def test_reduction_stays_modulo_the_ideal(dim, limit, monkeypatch):
    """Reduced and original polynomial agree on normalized motors, with a Gröbner basis and
    with the generator fallback (limit 0 forces it in 3D; 5D takes it by size)."""
    if limit is not None:
        monkeypatch.setattr(ideal, "GROEBNER_MAX_VARS", limit)
    ctx = _ctx(dim)
    motor_vars = [i for i, v in enumerate(ctx.vars) if v.input == "M"]
    rng = random.Random(dim)
    npr = np.random.default_rng(dim)
    n = len(ctx.vars)
    for _ in range(3):
        # products of motor coefficients: where the quadratic relations can act
        p = P.mul(_random_poly(rng, n, terms=6, deg=2),
                  {1 << (P.BITS * rng.choice(motor_vars)): 1,
                   1 << (P.BITS * rng.choice(motor_vars)): -2})
        r = ideal.reduce_poly(ctx, p)
        vals = _normalized_motor_values(ctx, dim, npr)
        point = [vals.get(i, 0.0) for i in range(n)]
        assert P.evaluate(r, point, n) == pytest.approx(P.evaluate(p, point, n), abs=1e-9)
    for g in ideal.ideal_generators(ctx):                     # the ideal reduces to 0
        assert ideal.reduce_poly(ctx, P.scale(g, 3)) == {}


def test_basis_cache_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("PGAGEN_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(ideal, "_BASES", {})
    ctx = _ctx(3)
    gens = ideal.ideal_generators(ctx)
    ivars = sorted(set().union(*(P.variables(g) for g in gens)))
    first = ideal.groebner_basis(gens, ivars)
    files = list(tmp_path.rglob("*.json"))
    assert len(files) == 1 and "groebner" in str(files[0])

    def no_sympy(*a):
        raise AssertionError("recomputed although cached")
    monkeypatch.setattr(ideal, "_sympy_basis", no_sympy)
    monkeypatch.setattr(ideal, "_BASES", {})
    assert ideal.groebner_basis(gens, ivars) == first          # read back from disk

    files[0].write_text("{not json")                           # corrupt: recomputed
    monkeypatch.undo()
    monkeypatch.setenv("PGAGEN_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(ideal, "_BASES", {})
    assert ideal.groebner_basis(gens, ivars) == first


def test_cache_off_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("PGAGEN_CACHE_DIR", "off")
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setattr(ideal, "_BASES", {})
    ctx = _ctx(3)
    assert ideal.reduce_poly(ctx, P.mul(P.var(0), P.var(0))) is not None
    assert not list(tmp_path.rglob("*.json"))
