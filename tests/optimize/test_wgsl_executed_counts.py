"""Executed = reported for WGSL: every function of each committed library's ``<lib>.wgsl`` is
read line by line into Python (the WGSL the printer writes: ``let``, ``var``, ``if``/``else``,
struct constructors, field reads) and run on a counting number type; the operations executed
equal the manifest's counts — the general path's ``ops`` when no special case is taken, the
taken path's otherwise — with each acos replaced by what the WGSL comment says it executes
(atan2(sqrt((1 - x)(1 + x)), x): 1 mul, 2 add, 1 sqrt, 1 atan2)."""

from __future__ import annotations

import json
import math
import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from helpers import COUNT_SAMPLES as SAMPLES, GENERATED, expected_ops

LIBS = sorted(p.parent.name for p in GENERATED.glob("*/manifest.json")
              if (p.parent / f"{p.parent.name}.wgsl").is_file())
#: kernels whose random samples may all take one of their branches (none, as for C)
BRANCH_ONLY: set[tuple[str, str]] = set()


class Cnt:
    """A float that counts the operations done on it (into ``Cnt.ops``)."""

    ops: Counter = Counter()
    taken: list = []
    compares = 0

    def __init__(self, v):
        self.v = float(v)

    @staticmethod
    def _v(x):
        return x.v if isinstance(x, Cnt) else float(x)

    def _bin(self, other, op, f):
        Cnt.ops[op] += 1
        return Cnt(f(self._v(self), self._v(other)))

    def __add__(self, o):
        return self._bin(o, "add", lambda a, b: a + b)

    def __radd__(self, o):
        return self._bin(o, "add", lambda a, b: b + a)

    def __sub__(self, o):
        return self._bin(o, "add", lambda a, b: a - b)

    def __rsub__(self, o):
        return self._bin(o, "add", lambda a, b: b - a)

    def __mul__(self, o):
        return self._bin(o, "mul", lambda a, b: a * b)

    __rmul__ = __mul__

    def __truediv__(self, o):
        return self._bin(o, "div", lambda a, b: a / b if b else math.copysign(math.inf, a))

    def __rtruediv__(self, o):
        return self._bin(o, "div", lambda a, b: b / a if a else math.copysign(math.inf, b))

    def __neg__(self):
        Cnt.ops["neg"] += 1
        return Cnt(-self.v)

    def _cmp(self, o, f):
        Cnt.ops["select"] += 1
        r = f(self._v(self), self._v(o))
        if r:
            Cnt.taken.append(Cnt.compares)
        Cnt.compares += 1
        return r

    def __lt__(self, o):
        return self._cmp(o, lambda a, b: a < b)

    def __gt__(self, o):
        return self._cmp(o, lambda a, b: a > b)


def _call(name, f):
    def counted(*args):
        Cnt.ops[name] += 1
        vals = [Cnt._v(a) for a in args]
        try:
            return Cnt(f(*vals))
        except ValueError:
            return Cnt(math.nan)
    return counted


FUNCTIONS = {"sqrt": _call("sqrt", math.sqrt), "sin": _call("sin", math.sin),
             "cos": _call("cos", math.cos), "atan2": _call("atan2", math.atan2),
             "atan": _call("atan", math.atan), "abs": _call("abs", abs)}


def _struct(fields: list[str]):
    def make(*args):
        return dict(zip(fields, args))
    return make


def python_module(text: str) -> dict:
    """The WGSL library as Python: structs as dict constructors (aliases too), functions as
    defs over :class:`Cnt`; field reads ``x.f`` become ``x["f"]``."""
    env: dict = dict(FUNCTIONS)
    for name, body in re.findall(r"^struct (\w+) \{\n(.*?)^\}", text, re.S | re.M):
        env[name] = _struct(re.findall(r"^\s+(\w+): f32,", body, re.M))
    for alias, target in re.findall(r"^alias (\w+) = (\w+);", text, re.M):
        env[alias] = env[target]
    src, depth = [], 0
    for line in text.splitlines():
        s = re.sub(r"\b([A-Za-z_]\w*)\.(\w+)", r'\1["\2"]', line.strip())
        if m := re.match(r"fn (\w+)\((.*)\) -> \w+ \{$", s):
            args = ", ".join(a.split(":")[0] for a in m.group(2).split(", ") if a)
            src.append(f"def {m.group(1)}({args}):")
            depth = 1
        elif not depth or not s or s.startswith("//"):
            continue
        elif s == "}":
            depth -= 1
        elif s == "} else {":
            src.append("    " * (depth - 1) + "else:")
        elif m := re.match(r"if \((.*)\) \{$", s):
            src.append("    " * depth + f"if {m.group(1)}:")
            depth += 1
        elif s.startswith("var "):
            src.append("    " * depth + "pass")
        else:
            s = re.sub(r"^let ", "", s).rstrip(";")
            src.append("    " * depth + s)
    exec(compile("\n".join(src), "<wgsl>", "exec"), env)  # noqa: S102 (our own library)
    return env


def _wgsl_ops(ops: dict) -> dict:
    """The reported ops with each acos as the WGSL executes it."""
    out = dict(ops)
    n = out.pop("acos", 0)
    if n:
        for key, extra in (("mul", 1), ("add", 2), ("sqrt", 1), ("atan2", 1)):
            out[key] = out.get(key, 0) + extra * n
    return {k: v for k, v in out.items() if v}


def _value(kind: str, fields: list[str], rng):
    """A random input: a counted scalar, or a struct of counted fields."""
    vals = [Cnt(x) for x in rng.normal(size=len(fields))]
    if kind == "scalar":
        return vals[0]
    return dict(zip([("s" if f == "1" else f) for f in fields], vals))


def _runs(manifest: dict) -> list[tuple[str, str, list, dict, list]]:
    """(row name, function, [(kind, fields)], ops, paths) of every kernel and batch part."""
    runs = []
    for k in manifest["kernels"]:
        runs.append((k["name"], k["symbols"]["wgsl"]["function"],
                     [(i["kind"], i["fields"]) for i in k["inputs"]], k["ops"],
                     k.get("paths", [])))
    by_name = {k["name"]: k for k in manifest["kernels"]}
    prefix = manifest["prefix"]
    for b in manifest.get("batch", []):
        ins = {i["name"]: i for i in by_name[b["name"]]["inputs"]}
        runs.append((f"{b['name']}_setup", f"{prefix}_{b['name']}_setup",
                     [(ins[n]["kind"], ins[n]["fields"]) for n in b["setup_inputs"]],
                     b["setup_ops"], []))
        runs.append((f"{b['name']}_apply", f"{prefix}_{b['name']}_apply",
                     [("coefs", b["setup_fields"])] +
                     [(ins[n]["kind"], ins[n]["fields"]) for n in b["element_inputs"]],
                     b["per_element_ops"], []))
    return runs


@pytest.mark.parametrize("lib", LIBS)
def test_wgsl_executed_ops_equal_reported(lib):
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    env = python_module((GENERATED / lib / f"{lib}.wgsl").read_text())
    rng = np.random.default_rng(13)
    general_seen, mismatches, checked = set(), [], 0
    for name, fn, inputs, ops, paths in _runs(manifest):
        # SAMPLES draws, and more (up to 8 times as many) until the general path is taken
        for j in range(8 * SAMPLES):
            if j >= SAMPLES and name in general_seen:
                break
            args = [_value(kind, fields, rng) for kind, fields in inputs]
            Cnt.ops, Cnt.taken, Cnt.compares = Counter(), [], 0
            env[fn](*args)
            want = expected_ops({"ops": ops, "paths": paths}, Cnt.taken)
            if want is None:
                continue
            checked += 1
            if not Cnt.taken:
                general_seen.add(name)
            got = {k: v for k, v in Cnt.ops.items() if v}
            if got != _wgsl_ops(want):
                mismatches.append((name, Cnt.taken, _wgsl_ops(want), got))
    assert mismatches == []
    assert checked > SAMPLES * len(manifest["kernels"]) // 2
    # every kernel ran its general path (the claim under test), but those the sampler may
    # not reach
    assert {r[0] for r in _runs(manifest)} - general_seen <= {
        n for lib_, n in BRANCH_ONLY if lib_ == lib}


def test_a_miscounted_library_is_caught():
    """The harness sees a changed program: one extra product in a kernel body."""
    text = (GENERATED / "pga3d" / "pga3d.wgsl").read_text()
    at = text.index("return", text.index("fn pga3d_motor_on_unit_point("))
    env = python_module(text[:at] + "let _x = M.s * M.s;\n    " + text[at:])
    M = {f: Cnt(0.5) for f in ("s", "e23", "e31", "e12", "e01", "e02", "e03", "e0123")}
    P = {f: Cnt(1.0) for f in ("e123", "e032", "e013", "e021")}
    Cnt.ops, Cnt.taken, Cnt.compares = Counter(), [], 0
    env["pga3d_motor_on_unit_point"](M, P)
    ops = json.loads((GENERATED / "pga3d" / "manifest.json").read_text())
    want = next(k["ops"] for k in ops["kernels"] if k["name"] == "motor_on_unit_point")
    assert Cnt.ops["mul"] == want["mul"] + 1
