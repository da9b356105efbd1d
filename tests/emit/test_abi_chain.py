"""One ABI: every kernel's output feeds every kernel that takes its type, in C,
Rust, Python and GLSL, and the chained results equal the reference evaluator's.

The manifest's types decide what chains (kinds with the same blades are one type, so log's
line is exp's bivector).  A chain into an input the consumer assumes normalized or unit is
taken only where the producer's reference output is (checked numerically), the consumer's
other inputs are the verifier's random samples for it.  C, Rust and Python run every chain;
GLSL compiles every chain with glslangValidator (the verifier runs each GLSL kernel)."""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

from pgagen.reference import evaluator as reference
from pgagen.verify.model import AlgebraInfo
from pgagen.verify.sampling import reference_eval, sample_inputs

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
LIBS = ["pga2d", "pga3d"]
S = 2                       # random samples per chain
RTOL = 1e-7                 # relative to the largest reference coefficient of the sample


def _field(blade: str) -> str:
    return "s" if blade == "1" else blade


class Plan:
    """Samples, reference values and the list of chains of one generated library."""

    def __init__(self, lib: str):
        self.lib = lib
        self.folder = GENERATED / lib
        self.manifest = json.loads((self.folder / "manifest.json").read_text())
        self.alg = AlgebraInfo.from_manifest(self.manifest["algebra"])
        self.kernels = self.manifest["kernels"]
        rng = np.random.default_rng(2024)
        self.vals, self.out = {}, {}
        for k in self.kernels:
            vals, labels = sample_inputs(k, self.manifest["algebra"], 12, rng,
                                         return_labels=True)
            pick = [i for i, lab in enumerate(labels) if lab == "random"][:S]
            pick = pick if len(pick) == S else list(range(len(labels) - S, len(labels)))
            self.vals[k["name"]] = {n: {b: np.asarray(v)[pick] for b, v in d.items()}
                                    for n, d in vals.items()}
            self.out[k["name"]] = reference_eval(reference, k["expr"], self.alg,
                                                 self.vals[k["name"]], k["output"]["fields"], S)
        self.chains = self._chains()
        self._want: dict = {}

    def _satisfies(self, k1: dict, inp: dict, assumption: str) -> bool:
        out = self.out[k1["name"]]
        if not np.all(np.isfinite(out)):
            return False
        named = {"X": dict(zip(k1["output"]["fields"], out))}
        if assumption == "unit":
            return bool(np.allclose(out[0], 1.0, rtol=0, atol=1e-12))
        try:
            norm = reference_eval(reference, "normalize(X)", self.alg, named,
                                  k1["output"]["fields"], S)
        except ValueError:                  # zero norm: not normalized
            return False
        return bool(np.allclose(norm, out, rtol=1e-9, atol=1e-9))

    def _chains(self) -> list[tuple[dict, dict, int]]:
        by_type: dict[str, list[dict]] = {}
        for k in self.kernels:
            by_type.setdefault(k["symbols"]["c"]["output_type"], []).append(k)
        chains = []
        for k2 in self.kernels:
            for slot, inp in enumerate(k2["inputs"]):
                for k1 in by_type.get(k2["symbols"]["c"]["input_types"][slot], []):
                    if all(self._satisfies(k1, inp, a)
                           for a in k2["assumptions"].get(inp["name"], [])):
                        chains.append((k1, k2, slot))
        return chains

    def inputs2(self, k1: dict, k2: dict, slot: int) -> dict:
        """k2's named inputs with input ``slot`` taken from k1's reference output."""
        vals = dict(self.vals[k2["name"]])
        inp = k2["inputs"][slot]
        out = dict(zip(k1["output"]["fields"], self.out[k1["name"]]))
        vals[inp["name"]] = {b: out[b] for b in inp["fields"]}
        return vals

    def want(self, k1: dict, k2: dict, slot: int) -> np.ndarray:
        """The reference of the chain (NaN where the reference refuses the value, e.g. the
        inverse of a null element); computed once per chain."""
        key = (k1["name"], k2["name"], slot)
        if key not in self._want:
            self._want[key] = self._reference(k1, k2, slot)
        return self._want[key]

    def _reference(self, k1: dict, k2: dict, slot: int) -> np.ndarray:
        try:
            return reference_eval(reference, k2["expr"], self.alg, self.inputs2(k1, k2, slot),
                                  k2["output"]["fields"], S)
        except (ValueError, ZeroDivisionError, np.linalg.LinAlgError):
            return np.full((len(k2["output"]["fields"]), S), np.nan)

    def stream(self) -> list[float]:
        """Per chain and sample: k1's input fields, then k2's other inputs' fields."""
        xs = []
        for k1, k2, slot in self.chains:
            for j in range(S):
                for inp in k1["inputs"]:
                    xs += [float(self.vals[k1["name"]][inp["name"]][b][j]) for b in inp["fields"]]
                for i, inp in enumerate(k2["inputs"]):
                    if i != slot:
                        xs += [float(self.vals[k2["name"]][inp["name"]][b][j])
                               for b in inp["fields"]]
        return xs


_PLANS: dict[str, Plan] = {}


def plan(lib: str) -> Plan:
    if lib not in _PLANS:
        _PLANS[lib] = Plan(lib)
    return _PLANS[lib]


def _check(p: Plan, got: dict[int, np.ndarray], lang: str) -> None:
    """got: chain index -> (fields, S) values."""
    bad, compared = [], 0
    for c, (k1, k2, slot) in enumerate(p.chains):
        want = p.want(k1, k2, slot)
        for j in range(S):
            w = want[:, j]
            scale = float(np.max(np.abs(w))) if w.size else 0.0
            if not np.all(np.isfinite(w)) or scale > 1e8:
                continue                    # an ill-posed chain sample (e.g. near a pole)
            compared += 1
            err = float(np.max(np.abs(got[c][:, j] - w))) if w.size else 0.0
            if not err <= RTOL * max(1.0, scale):
                bad.append((k1["name"], k2["name"], slot, j, err))
    assert bad == [], f"{lang}: {len(bad)} chains disagree, e.g. {bad[:5]}"
    assert compared >= len(p.chains) * S * 0.9


# -- C and Rust: direct composition type-checks, values through a per-kernel dispatch -----------

def _c_decl(var: str, inp: dict, ctype: str, src: str, cursor: list[int]) -> list[str]:
    if inp["kind"] == "scalar":
        cursor[0] += 1
        return [f"{ctype} {var} = {src}[{cursor[0] - 1}];"]
    lines = [f"{ctype} {var};"]
    for b in inp["fields"]:
        lines.append(f"{var}.{_field(b)} = {src}[{cursor[0]}];")
        cursor[0] += 1
    return lines


def _c_store(var: str, k: dict, dst: str) -> list[str]:
    if k["output"]["kind"] == "scalar":
        return [f"{dst}[0] = {var};"]
    return [f"{dst}[{q}] = {var}.{_field(b)};" for q, b in enumerate(k["output"]["fields"])]


def _c_compose(p: Plan) -> str:
    """Every chain written as f2(..., f1(...), ...): compiles only if the types chain."""
    lines = [f'#include "{p.lib}.h"', "void chains(void);", "void chains(void) {"]
    for c, (k1, k2, slot) in enumerate(p.chains):
        s1, s2 = k1["symbols"]["c"], k2["symbols"]["c"]
        decl = [f"{t} a{c}_{i};" for i, t in enumerate(s1["input_types"])]
        args = []
        for i, t in enumerate(s2["input_types"]):
            if i == slot:
                args.append(f"{s1['function']}("
                            f"{', '.join(f'a{c}_{n}' for n in range(len(s1['input_types'])))})")
            else:
                decl.append(f"{t} b{c}_{i};")
                args.append(f"b{c}_{i}")
        lines += ["    {"] + [f"        {d}" for d in decl] + [
            f"        (void){s2['function']}({', '.join(args)});", "    }"]
    return "\n".join(lines + ["}"]) + "\n"


def _c_program(p: Plan) -> str:
    """run1(k, x, o): kernel k on inputs read from x, output fields into o; run2(k, slot,
    o, x, y): kernel k with input ``slot`` built from o, the others from x."""
    ks = p.kernels
    lines = ["#include <stdio.h>", f'#include "{p.lib}.h"',
             "static int run1(int k, const double *x, double *o) {", "    switch (k) {"]
    for n, k in enumerate(ks):
        sym, cur = k["symbols"]["c"], [0]
        body = [ln for i, inp in enumerate(k["inputs"])
                for ln in _c_decl(f"a{i}", inp, sym["input_types"][i], "x", cur)]
        body.append(f"{sym['output_type']} r = {sym['function']}"
                    f"({', '.join(f'a{i}' for i in range(len(k['inputs'])))});")
        body += _c_store("r", k, "o") + [f"return {cur[0]};"]
        lines += [f"    case {n}: {{"] + [f"        {b}" for b in body] + ["    }"]
    lines += ["    }", "    return -1;", "}",
              "static int run2(int k, int slot, const double *o, const double *x, double *y) {",
              "    switch (k * 8 + slot) {"]
    for n, k in enumerate(ks):
        sym = k["symbols"]["c"]
        for slot, sinp in enumerate(k["inputs"]):
            cur, ocur, body, args = [0], [0], [], []
            for i, inp in enumerate(k["inputs"]):
                if i == slot:
                    body += _c_decl(f"a{i}", inp, sym["input_types"][i], "o", ocur)
                else:
                    body += _c_decl(f"a{i}", inp, sym["input_types"][i], "x", cur)
                args.append(f"a{i}")
            body.append(f"{sym['output_type']} r = {sym['function']}({', '.join(args)});")
            body += _c_store("r", k, "y") + [f"return {cur[0]};"]
            lines += [f"    case {n * 8 + slot}: {{"] + [f"        {b}" for b in body] + ["    }"]
    index = {k["name"]: n for n, k in enumerate(ks)}
    plan_ints = ", ".join(f"{index[k1['name']]}, {index[k2['name']]}, {slot}"
                          for k1, k2, slot in p.chains)
    nout = max(len(k["output"]["fields"]) for k in ks)
    lines += ["    }", "    return -1;", "}",
              f"static const int plan[] = {{ {plan_ints} }};",
              f"static double x[{len(p.stream()) + 1}];",
              "int main(void) {", f"    double o[{nout}], y[{nout}], v;",
              "    int c, j, q, n = 0, m;",
              "    while (scanf(\"%lf\", &v) == 1) x[n++] = v;", "    n = 0;",
              f"    for (c = 0; c < {len(p.chains)}; ++c)",
              f"        for (j = 0; j < {S}; ++j) {{",
              "            n += run1(plan[3 * c], x + n, o);",
              "            m = run2(plan[3 * c + 1], plan[3 * c + 2], o, x + n, y);",
              "            n += m;",
              "            for (q = 0; q < NOUT(plan[3 * c + 1]); ++q) printf(\"%.17g\\n\", y[q]);",
              "        }", "    return 0;", "}"]
    widths = ", ".join(str(len(k["output"]["fields"])) for k in ks)
    lines.insert(2, f"static const int widths[] = {{ {widths} }};\n#define NOUT(k) widths[k]")
    return "\n".join(lines) + "\n"


def _read(p: Plan, text: str) -> dict[int, np.ndarray]:
    vals = [float(v) for v in text.split()]
    got, pos = {}, 0
    for c, (_, k2, _) in enumerate(p.chains):
        nf = len(k2["output"]["fields"])
        got[c] = np.array(vals[pos:pos + nf * S]).reshape(S, nf).T
        pos += nf * S
    assert pos == len(vals)
    return got


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("lib", LIBS)
def test_chains_in_c(tmp_path, lib):
    p = plan(lib)
    assert len(p.chains) > 1000
    compose = tmp_path / "compose.c"
    compose.write_text(_c_compose(p))
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-Wno-uninitialized",
                    "-Wno-maybe-uninitialized", "-fsyntax-only", "-I", str(p.folder),
                    str(compose)], check=True, capture_output=True, timeout=600)
    src = tmp_path / "chain.c"
    src.write_text(_c_program(p))
    exe = tmp_path / "chain"
    subprocess.run(["gcc", "-std=c99", "-O0", "-w", "-I", str(p.folder), str(src), "-o",
                    str(exe), "-lm"], check=True, capture_output=True, timeout=600)
    out = subprocess.run([str(exe)], input=" ".join(map(repr, p.stream())),
                         capture_output=True, text=True, check=True, timeout=300).stdout
    _check(p, _read(p, out), "c")


def _rust_decl(var: str, inp: dict, rtype: str, src: str, cursor: list[int]) -> str:
    if inp["kind"] == "scalar":
        cursor[0] += 1
        return f"let {var} = {src}[{cursor[0] - 1}];"
    parts = []
    for b in inp["fields"]:
        parts.append(f"{_field(b)}: {src}[{cursor[0]}]")
        cursor[0] += 1
    return f"let {var} = k::{rtype} {{ {', '.join(parts)} }};"


def _rust_store(k: dict) -> str:
    if k["output"]["kind"] == "scalar":
        return "vec![r]"
    return f"vec![{', '.join(f'r.{_field(b)}' for b in k['output']['fields'])}]"


def _rust_program(p: Plan) -> str:
    """As the C program; plus ``compose``, every chain as f2(..., f1(...), ...) (never
    called: it type-checks the chains)."""
    ks = p.kernels
    lines = ["#![allow(dead_code, unused)]",
             f"#[path = {json.dumps(str(p.folder / (p.lib + '.rs')))}]", "mod k;",
             "use std::io::Read;", "",
             "fn run1(n: usize, x: &[f64]) -> (Vec<f64>, usize) {", "    match n {"]
    for n, k in enumerate(ks):
        sym, cur = k["symbols"]["rust"], [0]
        body = [_rust_decl(f"a{i}", inp, sym["input_types"][i], "x", cur)
                for i, inp in enumerate(k["inputs"])]
        body.append(f"let r = k::{sym['function']}"
                    f"({', '.join(f'a{i}' for i in range(len(k['inputs'])))});")
        lines.append(f"        {n} => {{ {' '.join(body)} ({_rust_store(k)}, {cur[0]}) }}")
    lines += ["        _ => unreachable!(),", "    }", "}", "",
              "fn run2(n: usize, slot: usize, o: &[f64], x: &[f64]) -> (Vec<f64>, usize) {",
              "    match (n, slot) {"]
    for n, k in enumerate(ks):
        sym = k["symbols"]["rust"]
        for slot in range(len(k["inputs"])):
            cur, ocur, body = [0], [0], []
            for i, inp in enumerate(k["inputs"]):
                body.append(_rust_decl(f"a{i}", inp, sym["input_types"][i],
                                       "o" if i == slot else "x", ocur if i == slot else cur))
            body.append(f"let r = k::{sym['function']}"
                        f"({', '.join(f'a{i}' for i in range(len(k['inputs'])))});")
            lines.append(f"        ({n}, {slot}) => {{ {' '.join(body)} "
                         f"({_rust_store(k)}, {cur[0]}) }}")
    lines += ["        _ => unreachable!(),", "    }", "}", "", "fn compose() {"]
    for c, (k1, k2, slot) in enumerate(p.chains):
        s1, s2 = k1["symbols"]["rust"], k2["symbols"]["rust"]
        args = []
        for i, t in enumerate(s2["input_types"]):
            if i == slot:
                inner = ", ".join(f"{'0.0' if t1 in ('f64', 'f32') else f'k::{t1}::default()'}"
                                  for t1 in s1["input_types"])
                args.append(f"k::{s1['function']}({inner})")
            else:
                args.append("0.0" if t in ("f64", "f32") else f"k::{t}::default()")
        lines.append(f"    let _ = k::{s2['function']}({', '.join(args)});")
    index = {k["name"]: n for n, k in enumerate(ks)}
    plan_ints = ", ".join(f"({index[k1['name']]}, {index[k2['name']]}, {slot})"
                          for k1, k2, slot in p.chains)
    lines += ["}", "", f"const PLAN: [(usize, usize, usize); {len(p.chains)}] = [{plan_ints}];",
              "fn main() {", "    let mut s = String::new();",
              "    std::io::stdin().read_to_string(&mut s).unwrap();",
              "    let x: Vec<f64> = s.split_whitespace().map(|v| v.parse().unwrap()).collect();",
              "    let mut n = 0;",
              "    for &(k1, k2, slot) in PLAN.iter() {",
              f"        for _ in 0..{S} {{",
              "            let (o, m1) = run1(k1, &x[n..]);", "            n += m1;",
              "            let (y, m2) = run2(k2, slot, &o, &x[n..]);", "            n += m2;",
              "            for v in y { println!(\"{:e}\", v); }", "        }", "    }", "}"]
    return "\n".join(lines) + "\n"


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
@pytest.mark.parametrize("lib", LIBS)
def test_chains_in_rust(tmp_path, lib):
    p = plan(lib)
    src = tmp_path / "chain.rs"
    src.write_text(_rust_program(p))
    exe = tmp_path / "chain"
    subprocess.run(["rustc", "--edition", "2021", "-C", "opt-level=0", "-A", "warnings",
                    str(src), "-o", str(exe)], check=True, capture_output=True, timeout=900)
    out = subprocess.run([str(exe)], input=" ".join(map(repr, p.stream())),
                         capture_output=True, text=True, check=True, timeout=300).stdout
    _check(p, _read(p, out), "rust")


# -- Python (arrays: all samples of a chain in one call) --------------------------------------

def _module(p: Plan):
    spec = importlib.util.spec_from_file_location(f"_chain_{p.lib}", p.folder / f"{p.lib}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _py_arg(mod, k: dict, i: int, vals: dict):
    inp = k["inputs"][i]
    if inp["kind"] == "scalar":
        return vals[inp["name"]][inp["fields"][0]]
    t = getattr(mod, k["symbols"]["python"]["input_types"][i])
    return t(*(vals[inp["name"]][b] for b in inp["fields"]))


@pytest.mark.parametrize("lib", LIBS)
def test_chains_in_python(lib):
    p = plan(lib)
    mod = _module(p)
    got = {}
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for c, (k1, k2, slot) in enumerate(p.chains):
            f1 = getattr(mod, k1["symbols"]["python"]["function"])
            f2 = getattr(mod, k2["symbols"]["python"]["function"])
            o = f1(*(_py_arg(mod, k1, i, p.vals[k1["name"]]) for i in range(len(k1["inputs"]))))
            args = [o if i == slot else _py_arg(mod, k2, i, p.vals[k2["name"]])
                    for i in range(len(k2["inputs"]))]
            r = f2(*args)
            fields = r if isinstance(r, tuple) else (r,)
            got[c] = np.array([np.broadcast_to(np.asarray(v, float), (S,)) for v in fields])
    _check(p, got, "python")


# -- GLSL: every chain type-checks ------------------------------------------------------------

@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="no glslangValidator")
@pytest.mark.parametrize("lib", LIBS)
def test_chains_compile_in_glsl(tmp_path, lib):
    p = plan(lib)
    lines = ["#version 430", (p.folder / f"{lib}.glsl").read_text(),
             "layout(local_size_x = 1) in;",
             "layout(std430, binding = 0) buffer Out { float y[]; };", "void main() {"]
    for c, (k1, k2, slot) in enumerate(p.chains):
        s1, s2 = k1["symbols"]["glsl"], k2["symbols"]["glsl"]
        if not (s1.get("function") and s2.get("function")):
            continue
        decl = []
        for i, inp in enumerate(k1["inputs"]):
            decl.append(f"{s1['input_types'][i]} a{c}_{i};")
        args2 = []
        for i, inp in enumerate(k2["inputs"]):
            if i == slot:
                args2.append(f"{s1['function']}("
                             f"{', '.join(f'a{c}_{n}' for n in range(len(k1['inputs'])))})")
            else:
                decl.append(f"{s2['input_types'][i]} b{c}_{i};")
                args2.append(f"b{c}_{i}")
        lines += ["    {"] + [f"        {d}" for d in decl] + [
            f"        {s2['output_type']} r = {s2['function']}({', '.join(args2)});",
            f"        y[{c}] = float({'r' if k2['output']['kind'] == 'scalar' else 'r.' + _field(k2['output']['fields'][0])});",
            "    }"]
    lines.append("}")
    src = tmp_path / "chain.comp"
    src.write_text("\n".join(lines) + "\n")
    r = subprocess.run(["glslangValidator", str(src)], capture_output=True, text=True,
                       timeout=900)
    assert r.returncode == 0, r.stdout[-2000:]
