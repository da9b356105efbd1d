"""Rust fused multiply-adds: the printer turns sums of products into chains of the
generated file's ``_fma`` / ``_fnma`` helpers; the helpers fuse (one instruction, one rounding)
where the target has FMA and are the plain a * b + c elsewhere.  Checked here: the shapes the
printer chooses, that both builds of generated/pga3d compile and agree with the reference
evaluator (``pgagen verify`` with and without ``-C target-feature=+fma``), that the FMA build
really contains fused instructions and the other none, in the std and the no_std variant, and
that the Rust code executes exactly the reported operations (a counting scalar type, as
tests/optimize/test_executed_counts.py does for C)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from pgagen.emit.library import render_library
from pgagen.emit.targets.rust import RustPrinter
from pgagen.optimize import ir
from pgagen.optimize.cost import expr_ops
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.verify import native, run_rust
from pgagen.verify.driver import verify_dir
from helpers import COUNT_SAMPLES as SAMPLES, expected_ops as _expected   # the C counting test's rules

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
RUSTC = shutil.which("rustc")
needs_rustc = pytest.mark.skipif(RUSTC is None, reason="rustc not installed")


def _printer(fuse: bool = True) -> RustPrinter:
    return RustPrinter("double", lambda i: "abcdefghijklmnop"[i], lambda t: f"_t{t}", fuse=fuse)


def _mul(i: int, j: int) -> ir.Node:
    return ir.Mul(ir.Var(i), ir.Var(j))


# -- the printer ---------------------------------------------------------------------------

def test_four_products_are_one_chain():
    p = _printer()
    node = ir.Sum(((1, _mul(0, 1)), (-1, _mul(2, 3)), (1, _mul(4, 5)), (-1, _mul(6, 7))))
    assert p.expr(node) == "_fnma(g, h, _fma(e, f, _fnma(c, d, a * b)))"
    assert p.helpers == {"_fma", "_fnma"}
    assert _printer(fuse=False).expr(node) == "a * b - c * d + e * f - g * h"


def test_eight_products_are_two_chains_added():
    node = ir.Sum(tuple((1 if k % 3 else -1, _mul(2 * k % 16, (2 * k + 1) % 16)) for k in range(8)))
    text = _printer().expr(node)
    # chains of CHAIN = 4 terms: the products alternate between the two, the first (negative)
    # term's sign carried as the one neg of the source
    assert RustPrinter.CHAIN == 4
    assert text == ("-(_fma(m, n, _fnma(i, j, _fnma(e, f, a * b))) "
                    "- _fma(o, p, _fma(k, l, _fnma(g, h, c * d))))")


def test_non_products_seed_chains_and_scales_fuse():
    p = _printer()
    # x + 2 y - b c: the variable seeds the chain, 2 * y fuses with its literal
    node = ir.Sum(((1, ir.Var(0)), (1, ir.Scale(Fraction(2), ir.Var(1))), (-1, _mul(1, 2))))
    assert p.expr(node) == "_fnma(b, c, _fma(2.0_f64, b, a))"
    # -a + b c: the negative seed keeps the source's neg (the counted one)
    node = ir.Sum(((-1, ir.Var(0)), (1, _mul(1, 2))))
    assert p.expr(node) == "-_fnma(b, c, a)"
    # a sum without products is printed as it is
    assert p.expr(ir.Sum(((1, ir.Var(0)), (-1, ir.Var(1))))) == "a - b"


_HELPER = re.compile(r"\b_fn?ma\(")


def _count_text(text: str) -> dict:
    """mul/add/neg of a printed expression: a helper call is 1 mul + 1 add, `*` a mul, a
    binary +/- an add, a unary - a neg (the printer writes binary operators with spaces)."""
    fused = len(_HELPER.findall(text))
    return {"mul": fused + text.count(" * "), "add": fused + len(re.findall(r" [+-] ", text)),
            "neg": len(re.findall(r"(?:^|[(, ])-[\w(]", text))}


@pytest.mark.parametrize("seed", range(40))
def test_fused_text_has_the_counted_operations(seed):
    """Random signed sums of products, scaled terms and variables, nested: the fused text
    has exactly the counter's mul, add and neg."""
    rng = np.random.default_rng(seed)

    def term(depth: int) -> ir.Node:
        r = rng.random()
        if depth > 1 or r < 0.3:
            return ir.Var(int(rng.integers(16)))
        if r < 0.6:
            return _mul(int(rng.integers(16)), int(rng.integers(16)))
        if r < 0.75:
            return ir.Scale(Fraction(int(rng.integers(2, 5))), term(depth + 1))
        if r < 0.9:
            return ir.Mul(ir.Var(int(rng.integers(16))), total(depth + 1))
        return total(depth + 1)

    def total(depth: int) -> ir.Node:
        n = int(rng.integers(2, 11))
        return ir.Sum(tuple((int(rng.choice([-1, 1])), term(depth)) for _ in range(n)))

    node = total(0)
    want = expr_ops(node)
    got = _count_text(_printer().expr(node))
    assert got == {k: want.get(k, 0) for k in ("mul", "add", "neg")}


def test_linear_simd_forms_fuse_their_lanes():
    """The Rust linear forms (<k>_simd) print their lane steps through the same printer: a
    line's is its 6 columns, the first a product and each further one *r = _fma(x, k, *r),
    one chain of fused multiply-adds (the calls in a loop are independent)."""
    text = (GENERATED / "pga3d" / "pga3d.rs").read_text()
    body = text[text.index("pub fn motor_on_line_simd("):]
    body = body[:body.index("\n}\n")]
    assert "_k0.map(|k| x.e23 * k)" in body
    steps = re.findall(r"\*r = _fma\((x\.\w+), k, \*r\);", body)
    assert steps == ["x.e31", "x.e12", "x.e01", "x.e02", "x.e03"]
    assert "+=" not in body


# -- compiled: both builds agree with the reference ----------------------------------------------

def _with_rustflags(monkeypatch, flags: list[str]) -> list[list[str]]:
    """Every rustc command of `pgagen verify` gets ``flags`` (the verify runner's own
    commands, unchanged otherwise); returns the list the commands run are logged to."""
    seen: list[list[str]] = []
    for mod in (run_rust, native):
        real = mod.run_tool

        def patched(cmd, *a, _real=real, **kw):
            if cmd and Path(cmd[0]).name == "rustc":
                cmd = [*cmd, *flags]
                seen.append(cmd)
            return _real(cmd, *a, **kw)
        monkeypatch.setattr(mod, "run_tool", patched)
    return seen


def _host_has_fma() -> bool:
    out = subprocess.run([RUSTC, "--print", "cfg", "-C", "target-cpu=native"],
                         capture_output=True, text=True).stdout
    return 'target_feature="fma"' in out


@needs_rustc
@pytest.mark.parametrize("lib", ["pga3d", "pga2d"])
def test_fma_build_verifies(monkeypatch, lib):
    """The fused build (the one `-C target-cpu=native` gives on this machine) against the
    reference evaluator; the default build (no FMA) is what `pgagen verify` checks anyway."""
    if not _host_has_fma():
        pytest.skip("this CPU has no FMA: the fused build cannot run here")
    seen = _with_rustflags(monkeypatch, ["-C", "target-feature=+fma"])
    rows = verify_dir(str(GENERATED / lib), langs="rust", out=None).rows
    assert any("cdylib" in cmd for cmd in seen)             # the wrapper ran the fused build
    assert len(rows) > 150
    bad = [r for r in rows if not r.ok]
    assert bad == []


@needs_rustc
def test_fma_build_is_what_the_check_runs(monkeypatch, tmp_path):
    """A fault in the fused branch only (c + a * b in place of c - a * b) passes the default
    build's verify and fails the fused build's: the check above runs the FMA code."""
    if not _host_has_fma():
        pytest.skip("this CPU has no FMA")
    lib = tmp_path / "pga2d"
    shutil.copytree(GENERATED / "pga2d", lib)
    rs = lib / "pga2d.rs"
    text = rs.read_text()
    assert text.count("(-a).mul_add(b, c)") == 1
    rs.write_text(text.replace("(-a).mul_add(b, c)", "a.mul_add(b, c)"))
    assert all(r.ok for r in verify_dir(str(lib), langs="rust", out=None).rows)
    _with_rustflags(monkeypatch, ["-C", "target-feature=+fma"])
    rows = verify_dir(str(lib), langs="rust", out=None).rows
    assert sum(not r.ok for r in rows) > 20


def _asm(tmp_path: Path, text: str, name: str, flags: list[str]) -> str:
    src = tmp_path / f"{name}.rs"
    src.write_text(text)
    out = tmp_path / f"{name}{len(flags)}.s"
    subprocess.run([RUSTC, "--crate-type", "lib", "--edition", "2021", "-C", "opt-level=2",
                    "--emit", "asm", *flags, "-o", str(out), str(src)], check=True,
                   capture_output=True, timeout=600)
    return out.read_text()


def _fused_instructions(asm: str) -> int:
    return len(re.findall(r"\bvfn?m(?:add|sub)\d{3}[sp][sd]\b", asm))


@needs_rustc
def test_helpers_fuse_only_where_the_target_has_fma(tmp_path):
    """std (mul_add) and no_std (core::arch) variants: with +fma the kernels compile to
    fused instructions and call no libm fma; without, no fused instruction at all."""
    if "x86_64" not in subprocess.run([RUSTC, "-vV"], capture_output=True, text=True).stdout:
        pytest.skip("the instruction check is for x86-64")
    spec = KernelSpec("k", "A * B", 3, [("A", "motor"), ("B", "motor")])
    no_std = render_library([compile_kernel(spec)], "pgam", ["rust"], "float", "test")["pgam.rs"]
    assert "#![no_std]" in no_std and "_mm_fmadd_ss" in no_std and "mul_add" not in no_std
    std = (GENERATED / "pga3d" / "pga3d.rs").read_text()
    assert "#![no_std]" not in std and "a.mul_add(b, c)" in std and "(-a).mul_add(b, c)" in std
    for name, text, helpers in (("nostd", no_std, 36), ("std", std, 1000)):
        assert len(re.findall(r"\b_fn?ma\(", text)) >= helpers
        fused = _asm(tmp_path, text, name, ["-C", "target-feature=+fma"])
        plain = _asm(tmp_path, text, name, [])
        assert _fused_instructions(fused) >= 36
        assert _fused_instructions(plain) == 0
        for asm in (fused, plain):
            assert not re.search(r"call\s+\S*\bfmaf?\b", asm)      # never the software fma


# -- executed = counted ----------------------------------------------------------------------

COUNTER = r"""
use std::cell::RefCell;
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cnt(pub f64);
thread_local! {
    static OPS: RefCell<[u64; 12]> = const { RefCell::new([0; 12]) };
    static TAKEN: RefCell<Vec<u64>> = const { RefCell::new(Vec::new()) };
}
const NAMES: [&str; 12] = ["mul", "add", "neg", "div", "select", "sqrt", "sin", "cos", "acos",
                           "atan2", "atan", "abs"];
fn tick(k: usize) { OPS.with(|o| o.borrow_mut()[k] += 1); }
impl core::ops::Mul for Cnt { type Output = Cnt; fn mul(self, b: Cnt) -> Cnt { tick(0); Cnt(self.0 * b.0) } }
impl core::ops::Add for Cnt { type Output = Cnt; fn add(self, b: Cnt) -> Cnt { tick(1); Cnt(self.0 + b.0) } }
impl core::ops::Sub for Cnt { type Output = Cnt; fn sub(self, b: Cnt) -> Cnt { tick(1); Cnt(self.0 - b.0) } }
impl core::ops::Neg for Cnt { type Output = Cnt; fn neg(self) -> Cnt { tick(2); Cnt(-self.0) } }
impl core::ops::Div for Cnt { type Output = Cnt; fn div(self, b: Cnt) -> Cnt { tick(3); Cnt(self.0 / b.0) } }
fn cmp(r: bool) -> bool {
    let k = OPS.with(|o| { let mut o = o.borrow_mut(); o[4] += 1; o[4] - 1 });
    if r { TAKEN.with(|t| t.borrow_mut().push(k)); }
    r
}
impl PartialOrd for Cnt {
    fn partial_cmp(&self, b: &Cnt) -> Option<core::cmp::Ordering> { self.0.partial_cmp(&b.0) }
    fn lt(&self, b: &Cnt) -> bool { cmp(self.0 < b.0) }
    fn gt(&self, b: &Cnt) -> bool { cmp(self.0 > b.0) }
    fn le(&self, b: &Cnt) -> bool { cmp(self.0 <= b.0) }
    fn ge(&self, b: &Cnt) -> bool { cmp(self.0 >= b.0) }
}
impl Cnt {
    pub fn sqrt(self) -> Cnt { tick(5); Cnt(self.0.sqrt()) }
    pub fn sin(self) -> Cnt { tick(6); Cnt(self.0.sin()) }
    pub fn cos(self) -> Cnt { tick(7); Cnt(self.0.cos()) }
    pub fn acos(self) -> Cnt { tick(8); Cnt(self.0.acos()) }
    pub fn atan2(self, b: Cnt) -> Cnt { tick(9); Cnt(self.0.atan2(b.0)) }
    pub fn atan(self) -> Cnt { tick(10); Cnt(self.0.atan()) }
    pub fn abs(self) -> Cnt { tick(11); Cnt(self.0.abs()) }
    pub fn mul_add(self, b: Cnt, c: Cnt) -> Cnt { tick(0); tick(1); Cnt(self.0.mul_add(b.0, c.0)) }
}
fn reset() { OPS.with(|o| *o.borrow_mut() = [0; 12]); TAKEN.with(|t| t.borrow_mut().clear()); }
fn report(name: &str) {
    let o = OPS.with(|o| *o.borrow());
    let t = TAKEN.with(|t| t.borrow().clone());
    let mut s = format!("{{\"name\": \"{name}\"");
    for (k, v) in NAMES.iter().zip(o) { s += &format!(", \"{k}\": {v}"); }
    let t: Vec<String> = t.iter().map(|x| x.to_string()).collect();
    println!("{s}, \"taken\": [{}]}}", t.join(", "));
}
"""


def _counted_line(line: str) -> str:
    line = re.sub(r"core::f64::consts::(\w+)", r"Cnt(CONSTS::\1)", line)
    line = re.sub(r"(?<![\w.])(\d+\.\d+(?:e[-+]?\d+)?)(?![\w.])", r"Cnt(\1)", line)  # 0.0
    line = re.sub(r"(-?)\b(\d+(?:\.\d+)?(?:e[-+]?\d+)?)_f64\b", r"Cnt(\1\2)", line)
    return re.sub(r"\bf64\b", "Cnt", line).replace("CONSTS::", "core::f64::consts::")


def _counted_source(text: str) -> str:
    """The generated Rust with f64 replaced by the counting type (literals wrapped; the
    comments as they are)."""
    return "\n".join(line if line.lstrip().startswith("//") else _counted_line(line)
                     for line in text.splitlines()) + "\n"


def _value(var: str, kind: str, rtype: str, fields: list[str], cursor: list[int]) -> str:
    if kind == "scalar":
        cursor[0] += 1
        return f"    let {var} = Cnt(x[{cursor[0] - 1}]);"
    parts = []
    for f in fields:
        parts.append(f"{'s' if f == '1' else f}: Cnt(x[{cursor[0]}])")
        cursor[0] += 1
    return f"    let {var} = {rtype} {{ {', '.join(parts)} }};"


def _main(manifest: dict) -> tuple[str, list[dict]]:
    """fn main: each kernel (and batch setup/apply) on SAMPLES inputs read from stdin."""
    runs, fns = [], []

    def add(name: str, lines: list[str], n: int, ops: dict, paths: list) -> None:
        fns.append(f"fn run_{len(runs)}(x: &[f64]) {{\n" + "\n".join(lines) + "\n}")
        runs.append({"n": n, "ops": ops, "paths": paths, "name": name})

    by_name = {k["name"]: k for k in manifest["kernels"]}
    for k in manifest["kernels"]:
        sym, cur = k["symbols"]["rust"], [0]
        lines = [_value(f"a{i}", inp["kind"], t, inp["fields"], cur)
                 for i, (inp, t) in enumerate(zip(k["inputs"], sym["input_types"]))]
        args = ", ".join(f"a{i}" for i in range(len(k["inputs"])))
        lines += ["    reset();", f"    let _ = {sym['function']}({args});",
                  f'    report("{k["name"]}");']
        add(k["name"], lines, cur[0], k["ops"], k.get("paths", []))
    for b in manifest.get("batch", []):
        k, sym = by_name[b["name"]], b["symbols"]["rust"]
        ins = {i["name"]: (n, i) for n, i in enumerate(k["inputs"])}
        types = k["symbols"]["rust"]["input_types"]
        for part, names in (("setup", b["setup_inputs"]), ("apply", b["element_inputs"])):
            cur, lines = [0], []
            if part == "apply":
                fields = ", ".join(f"{f}: Cnt(x[{j}])" for j, f in enumerate(b["setup_fields"]))
                lines.append(f"    let s = {sym['setup_type']} {{ {fields} }};")
                cur[0] = len(b["setup_fields"])
            for nm in names:
                n, inp = ins[nm]
                lines.append(_value(f"a{n}", inp["kind"], types[n], inp["fields"], cur))
            args = ", ".join((["s"] if part == "apply" else []) + [f"a{ins[nm][0]}" for nm in names])
            lines += ["    reset();", f"    let _ = {sym[part]}({args});",
                      f'    report("{b["name"]}_{part}");']
            add(f"{b['name']}_{part}", lines, cur[0],
                b["setup_ops"] if part == "setup" else b["per_element_ops"], [])
    width = max(max(r["n"] for r in runs), 1)
    main = ["fn main() {", "    let mut s = String::new();",
            "    std::io::Read::read_to_string(&mut std::io::stdin(), &mut s).unwrap();",
            "    let v: Vec<f64> = s.split_whitespace().map(|t| t.parse().unwrap()).collect();",
            "    let mut at = 0;", f"    for _ in 0..{SAMPLES} {{"]
    for i, r in enumerate(runs):
        main += [f"        run_{i}(&v[at..at + {width}]);", f"        at += {r['n']};"]
    main += ["    }", "}"]
    return "\n\n".join(fns) + "\n\n" + "\n".join(main) + "\n", runs


@needs_rustc
@pytest.mark.parametrize("lib", ["pga2d", "pga3d"])
def test_rust_executes_the_reported_operations(tmp_path, lib):
    """A counting scalar type runs the emitted Rust (the default build: each helper is then
    a * b + c, c - a * b; with FMA the same calls are fused) of every kernel and batch part:
    the operations executed equal the manifest's counts on the path taken."""
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    text = (GENERATED / lib / f"{lib}.rs").read_text()
    body, runs = _main(manifest)
    src = tmp_path / "count.rs"
    src.write_text("#![allow(warnings, clippy::all)]\n" + _counted_source(text) + COUNTER + body)
    exe = tmp_path / "count"
    # the release code: the debug checks of the assumptions are outside the counted program
    subprocess.run([RUSTC, "--edition", "2021", "-C", "opt-level=0", "-C",
                    "debug-assertions=off", "-o", str(exe), str(src)],
                   check=True, capture_output=True, timeout=900)
    rng = np.random.default_rng(14)
    width = max(max(r["n"] for r in runs), 1)
    values = []
    for _ in range(SAMPLES):
        for r in runs:
            values += list(rng.normal(size=r["n"]))
    values += [0.0] * width                     # the last slice's padding
    out = subprocess.run([str(exe)], input=" ".join(repr(float(v)) for v in values),
                         capture_output=True, text=True, check=True, timeout=600).stdout
    rows = [json.loads(line) for line in out.splitlines()]
    assert len(rows) == SAMPLES * len(runs)
    general_seen, mismatches, checked = set(), [], 0
    for n, row in enumerate(rows):
        run = runs[n % len(runs)]
        want = _expected(run, row["taken"])
        if want is None:
            continue
        checked += 1
        if not row["taken"]:
            general_seen.add(run["name"])
        got = {k: v for k, v in row.items() if k not in ("name", "taken") and v}
        exp = {k: v for k, v in want.items() if v}
        if got != exp:
            mismatches.append((run["name"], row["taken"], exp, got))
    assert mismatches == []
    assert {r["name"] for r in runs} - general_seen == set()
    assert checked >= len(runs) * SAMPLES // 2
    assert len(re.findall(r"\b_fn?ma\(", text)) > 300     # the fused chains were counted
