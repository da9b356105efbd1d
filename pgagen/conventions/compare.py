"""Conventions stage: ``pgagen conventions --compare P Q``: the signs of Q's operations
relative to P's and the coefficient map between their kinds.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from pgagen.conventions.engine import Engine, kind_map, rel
from pgagen.core.kinds import kind_blades, kind_names
from pgagen.simplify import sandwich as simplify
from pgagen.symbolic import multivector as S




def _unit_versors(e: Engine) -> dict[str, S.MV]:
    """A unit hyperplane, point, motor (two hyperplanes) and flector (three), rational."""
    d = e.d
    n1 = [Fraction(3, 5), Fraction(4, 5)] + [0] * (d - 2) if d >= 2 else [1]
    n2 = ([0, Fraction(5, 13), Fraction(12, 13)] + [0] * (d - 3) if d >= 3
          else [Fraction(5, 13), Fraction(12, 13)] if d == 2 else [1])
    h1, h2 = e.hyperplane(n1, Fraction(1, 2)), e.hyperplane(n2, 2)
    h3 = e.hyperplane([1] + [0] * (d - 1), Fraction(1, 3))
    motor = e.geo_gp(h1, h2)
    return {"vector": h1, "point": e.point([1] + [2] * (d - 1)), "motor": motor,
            "flector": e.geo_gp(motor, h3)}


def _kind_signs(e1: Engine, e2: Engine, to2) -> dict[str, int]:
    """Extra sign per kind so that the coefficient map takes the point at p (weight 1) to the
    point at p, the hyperplane n·x = δ to itself, the line joined from P to Q to the line
    joined from P to Q, and the identity motor to the identity (only when the two profiles
    differ in what a vector is; then the algebra map Φ alone may flip some of them)."""
    if e1.is_point_vector() == e2.is_point_vector():
        return {}
    d = e1.d
    p, q = [1] + [2] * (d - 1), [3] + [-1] * (d - 1)
    sg = {}

    def sign_of(x1: S.MV, x2: S.MV) -> int:
        return -1 if rel(to2(x1), x2) == "-" else 1

    sg["point"] = sg["direction"] = sign_of(e1.point(p), e2.point(p))
    hp = ([1] + [0] * (d - 1), Fraction(1, 2))
    sg["vector"] = sg["plane"] = sg["flector"] = sign_of(e1.hyperplane(*hp), e2.hyperplane(*hp))
    sg["line"] = sg["vector"]                   # in 2D the line is the hyperplane
    if d >= 3:
        sg["line"] = sign_of(e1.geo_join(e1.point(p), e1.point(q)),
                             e2.geo_join(e2.point(p), e2.point(q)))
    return sg


def compare(p1: str, p2: str, d: int, seed: int = 0) -> dict:
    """Sign tables of p2's operations relative to p1's (after mapping the operands with the
    kind map Φ), where they differ, and the coefficient map per kind."""
    e1, e2 = Engine(p1, d), Engine(p2, d)
    phi = kind_map(e1, e2)
    rng = np.random.default_rng([seed, d])

    def to2(x: S.MV) -> S.MV:
        return e2.mv({phi[m][0]: c * phi[m][1] for m, c in e1.coeffs(x).items()})

    def grade2(g: int) -> int:
        return g if e1.is_point_vector() == e2.is_point_vector() else e1.n - g

    ops = {"meet": (lambda e, a, b: e.geo_meet(a, b)),
           "join": (lambda e, a, b: e.geo_join(a, b)),
           "gp": (lambda e, a, b: e.geo_gp(a, b))}
    tables: dict[str, dict] = {}
    n = e1.n
    for name, op in ops.items():
        t = {}
        for a in range(n + 1):
            for b in range(n + 1):
                A, B = e1.random_blade(a, rng), e1.random_blade(b, rng)
                s = rel(to2(op(e1, A, B)), op(e2, to2(A), to2(B)))
                if s not in ("+", "0"):
                    t[f"{a},{b}"] = s
        tables[name] = t
    t = {}
    for a in range(n + 1):
        A = e1.random_blade(a, rng)
        s = rel(to2(S.hodge(A)), S.hodge(to2(A)))
        if s not in ("+", "0"):
            t[str(a)] = s
    tables["dual"] = t
    t = {}
    v1 = _unit_versors(e1)
    for vk, V in v1.items():
        for g in range(n + 1):
            X = e1.random_blade(g, rng)
            s = rel(to2(simplify.sandwich(V, X)), simplify.sandwich(to2(V), to2(X)))
            if s not in ("+", "0"):
                t[f"{vk},{g}"] = s
    tables["sandwich"] = t
    ksign = _kind_signs(e1, e2, to2)
    kmap = {}
    for k in ("point", "direction", "line", "vector", "plane", "motor", "rotor",
              "translator", "flector", "pseudoscalar"):
        if k not in kind_names(d):
            continue
        rows = []
        for b in kind_blades(e1.alg, k):
            m2, s = phi[b.mask]
            b2 = e2.alg.by_mask[m2]
            sign = s * b.sign * b2.sign * ksign.get(k, 1)
            rows.append([b.name, ("" if sign > 0 else "-") + b2.name])
        kmap[k] = rows
    return {"from": p1, "to": p2, "dim": d,
            "grades": "grades of " + p1 + (f" (in {p2}: n − grade)"
                                           if grade2(1) != 1 else ""),
            "tables": tables, "kinds": kmap}


def format_compare(c: dict) -> str:
    """The text form of :func:`compare`'s result."""
    lines = [f"{c['to']} relative to {c['from']}, d = {c['dim']} "
             f"(operands mapped by the kind map below; {c['grades']})"]
    for op, t in c["tables"].items():
        if t:
            lines.append(f"  {op}: " + "  ".join(f"({k}) {v}" for k, v in t.items()))
        else:
            lines.append(f"  {op}: same signs")
    lines.append("  coefficient map (" + c["to"] + " blade = ± " + c["from"] + " blade):")
    for k, rows in c["kinds"].items():
        lines.append(f"    {k:12s} " + ", ".join(f"{a} -> {b}" for a, b in rows))
    return "\n".join(lines)
