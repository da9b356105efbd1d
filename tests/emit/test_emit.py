"""Emitted sources (docs/design.md §7): they compile, broadcast, print exactly, carry a manifest,
and the committed generated/ libraries are up to date."""

from __future__ import annotations

import contextlib
import importlib.util
import io
import json
import math
import re
import shutil
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.emit.targets.registry import TARGETS
from pgagen.optimize.ir import Call, Const, Div, Mul, Neg, Scale, Sum, Var

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"

# name -> (dim, expr, inputs, assumptions)
KERNELS = {
    "motor_unit_point": (3, "M >> P", ["M:motor", "P:point"], ["M:normalized", "P:unit"]),
    "join_points": (3, "P & Q", ["P:point", "Q:point"], ["P:unit", "Q:unit"]),
    "line_norm": (3, "norm(L)", ["L:line"], []),
    "rotor_line_angle": (3, "cos(phi/2) - sin(phi/2)*L", ["L:line", "phi:scalar"],
                         ["L:normalized"]),
    "gp2d": (2, "A * B", ["A:multivector", "B:multivector"], []),
}
SCALARS = ("float", "double")
STORAGE3 = ["e0", "e1", "e2", "e3", "1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123",
            "e123", "e032", "e013", "e021"]


def cli(*argv) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(list(argv))
    assert rc == 0, err.getvalue()
    return rc, out.getvalue()


def gen_argv(name: str, scalar: str, out: Path) -> list[str]:
    dim, expr, ins, ass = KERNELS[name]
    argv = ["gen", expr, "--dim", str(dim), "--scalar", scalar, "--name", name,
            "--out", str(out)]
    for x in ins:
        argv += ["--in", x]
    for x in ass:
        argv += ["--assume", x]
    return argv


class Gen:
    def __init__(self, name: str, scalar: str, folder: Path):
        self.name, self.scalar, self.dir = name, scalar, folder
        self.manifest = json.loads((folder / "manifest.json").read_text())
        self.kernel = self.manifest["kernels"][0]
        self.prefix = self.manifest["prefix"]

    def path(self, lang: str) -> Path | None:
        sym = self.kernel["symbols"]
        if lang == "c":
            return self.dir / sym["c"]["header"]
        if lang == "rust":
            return self.dir / sym["rust"]["file"]
        if lang == "glsl":
            return self.dir / sym["glsl"]["file"]
        if lang == "glsl_double":
            f = sym["glsl"].get("file_double")
            return self.dir / f if f else None
        if lang == "glsl_es":
            return self.dir / sym["glsl"]["file_es"]
        if lang == "python":
            return self.dir / (sym["python"]["module"] + ".py")
        raise KeyError(lang)

    def python(self):
        path = self.path("python")
        spec = importlib.util.spec_from_file_location(f"_gen_{self.name}_{self.scalar}", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return mod

    def module(self):
        return getattr(self.python(), self.kernel["symbols"]["python"]["function"])

    def args(self, *values):
        """Python arguments from {blade: value} dicts (missing fields 0) or numbers (for
        scalar inputs): the module's NamedTuple per input kind (the one ABI)."""
        mod = self.python()
        out = []
        for inp, v, t in zip(self.kernel["inputs"], values,
                             self.kernel["symbols"]["python"]["input_types"]):
            if inp["kind"] == "scalar":
                out.append(v)
            else:
                out.append(getattr(mod, t)(*(v.get(b, 0.0) for b in inp["fields"])))
        return out

    def result(self, res) -> dict:
        """{blade: value} of a Python result (a NamedTuple, or a number for a scalar)."""
        fields = self.kernel["output"]["fields"]
        if self.kernel["output"]["kind"] == "scalar":
            return {fields[0]: res}
        assert len(res) == len(fields)
        return dict(zip(fields, res))

    def call(self, *values) -> dict:
        return self.result(self.module()(*self.args(*values)))


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> dict[tuple[str, str], Gen]:
    base = tmp_path_factory.mktemp("emit")
    out = {}
    for name in KERNELS:
        for scalar in SCALARS:
            folder = base / f"{name}_{scalar}"
            cli(*gen_argv(name, scalar, folder))
            out[name, scalar] = Gen(name, scalar, folder)
    return out


CASES = [(n, s) for n in KERNELS for s in SCALARS]


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, **kw)
    assert r.returncode == 0, f"{cmd}:\n{r.stdout}\n{r.stderr}"
    return r


# -- compilers ----------------------------------------------------------------------------

@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("name,scalar", CASES)
def test_c_header_compiles_strict(generated, tmp_path, name, scalar):
    g = generated[name, scalar]
    header = g.path("c")
    src = tmp_path / "use.c"
    src.write_text(f'#include "{header.name}"\nint main(void) {{ return 0; }}\n')
    _run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-I", str(g.dir),
          "-c", str(src), "-o", str(tmp_path / "use.o")])
    text = header.read_text()
    assert f" {g.kernel['symbols']['c']['function']}(" in text
    assert ("float " in text) == (scalar == "float")
    assert ("double " in text) == (scalar == "double")


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_c_kernel_runs_and_matches_python(generated, tmp_path):
    """Call the C join of two unit points and compare with the Python module."""
    g = generated["join_points", "double"]
    c = g.kernel["symbols"]["c"]
    p_fields = g.kernel["inputs"][0]["blades"]
    out_fields = ["s" if b == "1" else b for b in g.kernel["output"]["fields"]]
    pv, qv = [0.5, -1.25, 2.0], [3.0, 0.75, -0.5]
    init = lambda v: ", ".join(f".{f} = {x!r}" for f, x in zip(p_fields, v))  # noqa: E731
    prints = "".join(f'    printf("%.17g\\n", r.{f});\n' for f in out_fields)
    src = tmp_path / "run.c"
    src.write_text(
        f'#include <stdio.h>\n#include "{c["header"]}"\nint main(void) {{\n'
        f'    {c["input_types"][0]} P = {{ {init(pv)} }};\n'
        f'    {c["input_types"][1]} Q = {{ {init(qv)} }};\n'
        f'    {c["output_type"]} r = {c["function"]}(P, Q);\n{prints}    return 0;\n}}\n')
    exe = tmp_path / "run"
    _run(["gcc", "-std=c99", "-Wall", "-Werror", "-I", str(g.dir), str(src), "-o", str(exe),
          "-lm"])
    got = [float(x) for x in _run([str(exe)]).stdout.split()]
    expect = g.call(dict(zip(p_fields, pv)), dict(zip(p_fields, qv)))
    assert got == pytest.approx([expect[b] for b in g.kernel["output"]["fields"]],
                                rel=1e-14, abs=1e-14)


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
@pytest.mark.parametrize("name,scalar", CASES)
def test_rust_compiles_without_warnings(generated, tmp_path, name, scalar):
    g = generated[name, scalar]
    rs = g.path("rust")
    _run(["rustc", "--crate-type", "rlib", "--edition", "2021", "-D", "warnings",
          "--out-dir", str(tmp_path), str(rs)])
    text = rs.read_text()
    assert f"pub fn {g.kernel['symbols']['rust']['function']}(" in text
    assert "#[repr(C)]" in text
    assert ("f32" in text) == (scalar == "float") and ("f64" in text) == (scalar == "double")


def _glslang(text: str):
    return _run(["glslangValidator", "--stdin", "-S", "comp"], input=text)


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="no glslangValidator")
@pytest.mark.parametrize("name,scalar", CASES)
def test_glsl_validates(generated, name, scalar):
    g = generated[name, scalar]
    _glslang("#version 430\n" + g.path("glsl").read_text())
    _glslang("#version 310 es\nprecision highp float;\n" + g.path("glsl_es").read_text())
    double = g.path("glsl_double")
    calls = set(g.kernel["ops"]) - {"mul", "add", "neg", "div", "sqrt"}
    uses_trig = any(g.kernel["ops"][k] for k in calls)
    if not uses_trig:       # only sqrt/abs: GLSL has double versions of those
        assert double is not None and double.is_file()
    if double is not None:
        text = double.read_text()
        assert "double" in text
        _glslang("#version 430\n" + text)
    else:
        assert not list(g.dir.glob("*_double.glsl"))


# -- Python -------------------------------------------------------------------------------

def _inputs(g: Gen, shapes, rng):
    return [rng.uniform(-2, 2, size=shape) if inp["kind"] == "scalar" else
            {b: rng.uniform(-2, 2, size=shape) for b in inp["fields"]}
            for inp, shape in zip(g.kernel["inputs"], shapes)]


@pytest.mark.parametrize("name", list(KERNELS))
def test_python_broadcasts(generated, name):
    g = generated[name, "double"]
    fn = g.module()
    rng = np.random.default_rng(7)
    n_in = len(g.kernel["inputs"])
    shapes = [(4, 1), (3,)][:n_in] if n_in == 2 else [(2, 5)]
    args = g.args(*_inputs(g, shapes, rng))
    res = g.result(fn(*args))
    shape = np.broadcast_shapes(*shapes)
    assert len(res) == len(g.kernel["output"]["fields"])
    for r in res.values():
        assert isinstance(r, np.ndarray) and r.shape == shape
    # elementwise: each entry equals the call on plain floats
    for idx in [(0, 0), (3, 2), (1, 1)] if len(shape) == 2 else []:
        idx = tuple(min(i, s - 1) for i, s in zip(idx, shape))

        def pick(a):
            if isinstance(a, tuple):
                return type(a)(*(pick(f) for f in a))
            return float(np.broadcast_to(a, shape)[idx])

        one = g.result(fn(*[pick(a) for a in args]))
        assert all(isinstance(v, float) for v in one.values())
        assert [r[idx] for r in res.values()] == pytest.approx(list(one.values()), rel=1e-12,
                                                               abs=1e-12)


def test_python_keeps_float32(generated):
    """float32 arrays in, float32 arrays out (the dtype is kept)."""
    g = generated["motor_unit_point", "double"]
    rng = np.random.default_rng(3)
    vals = [{b: rng.uniform(-1, 1, 5).astype(np.float32) for b in inp["fields"]}
            for inp in g.kernel["inputs"]]
    res = g.result(g.module()(*g.args(*vals)))
    assert all(v.dtype == np.float32 for v in res.values())


def test_python_constant_output_broadcasts(generated):
    """A unit point's weight is the constant 1, yet comes back with the broadcast shape."""
    g = generated["motor_unit_point", "double"]
    rng = np.random.default_rng(1)
    res = g.result(g.module()(*g.args(*_inputs(g, [(4, 1), (3,)], rng))))
    w = res["e123"]
    assert isinstance(w, np.ndarray) and w.shape == (4, 3)
    assert np.all(w == 1.0)


def test_python_motor_translates_unit_point(generated):
    """The translator 1 - e0 t/2 (eq. 82) moves a unit point by t; the point's weight field
    is ignored on input (a unit point) and 1 on output."""
    g = generated["motor_unit_point", "double"]
    assert g.kernel["inputs"][1]["blades"] == ["e032", "e013", "e021"]
    assert g.kernel["inputs"][1]["fields"] == ["e123", "e032", "e013", "e021"]
    t = {"e01": 0.3, "e02": -1.1, "e03": 2.5}
    M = {"1": 1.0, **{b: -v / 2 for b, v in t.items()}}
    P = {"e123": 7.0, "e032": 0.25, "e013": 0.5, "e021": -0.75}
    got = g.call(M, P)
    assert got["e123"] == 1.0
    assert got["e032"] == pytest.approx(0.25 + 0.3)
    assert got["e013"] == pytest.approx(0.5 - 1.1)
    assert got["e021"] == pytest.approx(-0.75 + 2.5)
    # the identity motor leaves the point alone
    got = g.call({"1": 1.0}, P)
    assert [got[b] for b in ("e032", "e013", "e021")] == pytest.approx([0.25, 0.5, -0.75])


def test_python_join_is_line_from_p_to_q(generated):
    g = generated["join_points", "double"]
    (x1, y1, z1), (x2, y2, z2) = (0.5, -1.0, 2.0), (1.5, 0.25, -3.0)
    got = g.call({"e032": x1, "e013": y1, "e021": z1}, {"e032": x2, "e013": y2, "e021": z2})
    expect = {"e23": x2 - x1, "e31": y2 - y1, "e12": z2 - z1,
              "e01": y1 * z2 - z1 * y2, "e02": z1 * x2 - x1 * z2, "e03": x1 * y2 - y1 * x2}
    assert set(got) == set(expect)
    for k, v in expect.items():
        assert got[k] == pytest.approx(v)


def test_python_line_norm(generated):
    """A scalar result is a plain number."""
    g = generated["line_norm", "double"]
    vals = {"e23": 1.0, "e31": 2.0, "e12": -2.0, "e01": 5.0, "e02": 6.0, "e03": 7.0}
    res = g.module()(*g.args(vals))
    assert g.kernel["output"]["kind"] == "scalar"
    assert isinstance(res, float) and res == pytest.approx(3.0)
    assert g.kernel["ops"]["sqrt"] == 1


def test_python_rotor_from_line_angle(generated):
    """A scalar input is a plain number."""
    g = generated["rotor_line_angle", "double"]
    L = dict(zip(["e23", "e31", "e12", "e01", "e02", "e03"], [0.6, 0.0, 0.8, 0.1, 0.2, 0.3]))
    phi = 1.1
    got = g.call(L, phi)
    assert got["1"] == pytest.approx(math.cos(phi / 2))
    for b, v in L.items():
        assert got.get(b, 0.0) == pytest.approx(-math.sin(phi / 2) * v)
    assert g.kernel["ops"]["sin"] == 1 and g.kernel["ops"]["cos"] == 1


def _parse_cell(cell: str) -> tuple[int, str | None]:
    if cell == "0":
        return 0, None
    sign = -1 if cell.startswith("-") else 1
    return sign, cell.lstrip("-")


def test_python_gp2d_matches_cayley_table(generated):
    g = generated["gp2d", "double"]
    _, out = cli("table", "--dim", "2", "--format", "json")
    t = json.loads(out)
    blades = g.kernel["inputs"][0]["blades"]
    assert sorted(blades) == sorted(t["basis"]) and len(blades) == 8
    rng = np.random.default_rng(5)
    A, B = rng.uniform(-1, 1, 8), rng.uniform(-1, 1, 8)
    expect = dict.fromkeys(t["basis"], 0.0)
    for i, a in enumerate(t["basis"]):
        for j, b in enumerate(t["basis"]):
            s, c = _parse_cell(t["rows"][i][j])
            if s:
                expect[c] += s * A[blades.index(a)] * B[blades.index(b)]
    got = g.call(dict(zip(blades, A)), dict(zip(blades, B)))
    for k, v in expect.items():
        assert got.get(k, 0.0) == pytest.approx(v, abs=1e-12)
    # e1 * e2 = e12, e12 * e12 = -1
    unit = lambda n: {n: 1.0}  # noqa: E731
    r = g.call(unit("e1"), unit("e2"))
    assert {k: v for k, v in r.items() if v} == {"e12": 1.0}
    r = g.call(unit("e12"), unit("e12"))
    assert {k: v for k, v in r.items() if v} == {"1": -1.0}


# -- printer details ----------------------------------------------------------------------

TOKEN = re.compile(r"(?P<sub>\[\d+\])"
                   r"|(?P<id>[A-Za-z_]\w*)"
                   r"|(?P<num>(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?:_f32|_f64|lf|f)?)")


def _bodies(text: str, lang: str) -> list[str]:
    """The statement lines inside each kernel function."""
    lines = text.splitlines()
    out: list[str] = []
    if lang == "python":
        i = 0
        while i < len(lines):
            if lines[i].startswith("def ") and not lines[i].startswith("def _"):
                i += 1
                in_doc = False
                while i < len(lines) and (not lines[i] or lines[i].startswith(" ")):
                    s = lines[i].strip()
                    if in_doc:
                        in_doc = not s.endswith('"""')
                    elif s.startswith('"""'):
                        in_doc = not (len(s) > 3 and s.endswith('"""'))
                    elif s:
                        out.append(s)
                    i += 1
            else:
                i += 1
        return out
    inside = False
    for i, ln in enumerate(lines):
        if not inside:
            is_fn = (lang == "rust" and ln.startswith("pub fn ") and ln.endswith("{")) or (
                lang in ("c", "glsl") and ln == "{" and i and "(" in lines[i - 1])
            inside = is_fn
        elif ln == "}":
            inside = False
        else:
            out.append(ln.strip())
    return out


SUFFIX = {("c", "float"): "f", ("c", "double"): "", ("rust", "float"): "_f32",
          ("rust", "double"): "_f64", ("glsl", "float"): "", ("glsl_es", "float"): "",
          ("glsl_double", "double"): "lf", ("python", "double"): ""}


#: the integer bookkeeping of the Python batch forms (shape checks, reshape, out[j], t[j])
PY_SHAPES = re.compile(r"shape|\bout\[\d+\]|\bt\[\d+\]")


def _check_literals(text: str, key: str, scalar: str) -> int:
    """key: c, rust, glsl, glsl_es, glsl_double or python."""
    lang = "glsl" if key.startswith("glsl") else key
    body = _bodies(text, lang)
    assert body, f"no kernel bodies found in the {key} source"
    n = 0
    want = SUFFIX[key, scalar]
    for line in body:
        if line.lstrip().startswith(("for (", "size_t ")):
            continue            # the index arithmetic of a batch kernel's array loop
        if lang == "python" and PY_SHAPES.search(line):
            continue            # a Python batch form's shapes and row indices
        assert "pow(" not in line and "powf(" not in line and ".powi(" not in line
        assert "**" not in line
        line = re.sub(r'"[^"]*"', '""', line)       # not a message string's text
        for m in TOKEN.finditer(re.sub(r";\s*\d+\]", "]", line)):   # not [T; N]'s length
            num = m.group("num")
            if num is None:
                continue
            n += 1
            core = num[:len(num) - len(want)] if want and num.endswith(want) else num
            assert want == "" or num.endswith(want), f"{lang}/{scalar}: {num!r} in {line!r}"
            assert re.fullmatch(r"(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?", core), (num, line)
            assert "." in core or "e" in core.lower(), f"bare integer {num!r} in {line!r}"
    return n


LIT_FILES = ["c", "rust", "glsl", "glsl_es", "glsl_double", "python"]


def _file_scalar(key: str, scalar: str) -> str:
    if key in ("c", "rust"):
        return scalar
    return "double" if key in ("glsl_double", "python") else "float"


@pytest.mark.parametrize("name,scalar", CASES)
def test_literals_in_kernel_bodies(generated, name, scalar):
    g = generated[name, scalar]
    total = 0
    for key in LIT_FILES:
        path = g.path(key)
        if path is None:
            continue
        total += _check_literals(path.read_text(), key, _file_scalar(key, scalar))
    if name in ("rotor_line_angle", "motor_unit_point"):
        assert total > 0      # phi/2, the unit weight, ... appear as literals


def test_literals_in_committed_library():
    d = GENERATED / "pga3d"
    n = 0
    for key in LIT_FILES:
        path = d / {"c": "pga3d.h", "rust": "pga3d.rs", "glsl": "pga3d.glsl",
                    "glsl_es": "pga3d_es.glsl", "glsl_double": "pga3d_double.glsl",
                    "python": "pga3d.py"}[key]
        n += _check_literals(path.read_text(), key, _file_scalar(key, "double"))
    assert n > 100


def _printer(lang, scalar):
    return TARGETS[lang].printer(scalar, lambda i: "abc"[i], lambda k: f"t{k}", lambda i: f"d{i}")


ALL_PRINTERS = [("c", "float"), ("c", "double"), ("rust", "float"), ("rust", "double"),
                ("glsl", "float"), ("glsl", "double"), ("python", "double")]
V = [Var(0), Var(1), Var(2)]


def _sum(*terms):
    return Sum(tuple(terms))


@pytest.mark.parametrize("lang,scalar", ALL_PRINTERS)
def test_printer_keeps_parentheses(lang, scalar):
    p = _printer(lang, scalar)
    a, b, c = V
    assert p.expr(Mul(a, _sum((1, b), (1, c)))) == "a * (b + c)"
    assert p.expr(Mul(_sum((1, a), (1, b)), c)) == "(a + b) * c"
    assert p.expr(Mul(a, Mul(b, c))) == "a * (b * c)"
    assert p.expr(Mul(Mul(a, b), c)) == "a * b * c"
    assert p.expr(Div(a, Mul(b, c))) == "a / (b * c)"
    assert p.expr(_sum((1, a), (-1, _sum((1, b), (1, c))))) == "a - (b + c)"
    assert p.expr(_sum((1, a), (-1, b), (1, c))) == "a - b + c"
    assert p.expr(Neg(_sum((1, a), (1, b)))) == "-(a + b)"
    assert p.expr(Neg(Mul(a, b))) == "-(a * b)"


@pytest.mark.parametrize("lang,scalar", ALL_PRINTERS)
def test_printer_never_prints_double_minus(lang, scalar):
    """'--x' is a decrement in C and GLSL."""
    p = _printer(lang, scalar)
    a, b, _ = V
    for node in [Neg(Neg(a)), Neg(Const(Fraction(-1, 2))),
                 _sum((-1, Neg(a)), (1, b)), _sum((-1, Const(Fraction(-3))), (1, b))]:
        text = p.expr(node)
        assert "--" not in text, text
        assert text.startswith("-(") or text.startswith("-")


@pytest.mark.parametrize("lang,scalar,half,two", [
    ("c", "float", "0.5f", "2.0f"), ("c", "double", "0.5", "2.0"),
    ("rust", "float", "0.5_f32", "2.0_f32"), ("rust", "double", "0.5_f64", "2.0_f64"),
    ("glsl", "float", "0.5", "2.0"), ("glsl", "double", "0.5lf", "2.0lf"),
    ("python", "double", "0.5", "2.0")])
def test_printer_literals(lang, scalar, half, two):
    p = _printer(lang, scalar)
    assert p.literal(Fraction(1, 2)) == half
    assert p.literal(Fraction(2)) == two
    assert p.expr(Scale(Fraction(1, 2), Var(0))) == f"{half} * a"
    assert p.expr(Const(Fraction(-2))) == f"-{two}"


@pytest.mark.parametrize("lang,scalar,text", [
    ("c", "float", "sqrtf(a + b)"), ("c", "double", "sqrt(a + b)"),
    ("rust", "double", "(a + b).sqrt()"), ("glsl", "double", "sqrt(a + b)"),
    ("python", "double", "_np.sqrt(a + b)")])
def test_printer_calls(lang, scalar, text):
    p = _printer(lang, scalar)
    assert p.expr(Call("sqrt", (_sum((1, Var(0)), (1, Var(1))),))) == text


# -- manifest -----------------------------------------------------------------------------

def test_manifest_schema(generated):
    g = generated["motor_unit_point", "double"]
    m = g.manifest
    alg = m["algebra"]
    assert alg["dim"] == 3 and alg["signature"] == [3, 0, 1]
    assert alg["profile"] == "dorst-dekeninck-2022"
    assert alg["basis"] == STORAGE3
    assert m["kinds"]["point"] == ["e123", "e032", "e013", "e021"]
    assert m["kinds"]["motor"] == ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
    assert m["kinds"]["line"] == ["e23", "e31", "e12", "e01", "e02", "e03"]
    assert m["kinds"]["plane"] == ["e0", "e1", "e2", "e3"]
    assert m["kinds"]["multivector"] == STORAGE3
    assert len(m["kernels"]) == 1
    k = m["kernels"][0]
    assert {"name", "expr", "inputs", "output", "assumptions", "ops", "naive_ops",
            "symbols"} <= set(k)
    assert k["name"] == "motor_unit_point" and k["expr"] == "M >> P"
    ins = {i["name"]: i for i in k["inputs"]}
    assert [i["name"] for i in k["inputs"]] == ["M", "P"]
    assert ins["M"]["kind"] == "motor" and ins["P"]["kind"] == "point"
    assert ins["M"]["blades"] == m["kinds"]["motor"]
    assert ins["P"]["blades"] == ["e032", "e013", "e021"]          # weight e123 omitted
    assert k["output"]["blades"] == ["e123", "e032", "e013", "e021"]
    assert k["assumptions"] in ({"M": ["normalized"], "P": ["unit"]},
                                [["M", "normalized"], ["P", "unit"]])
    sym = k["symbols"]
    assert set(sym) == {"c", "rust", "glsl", "python"}
    for lang in ("c", "rust", "glsl"):
        assert {"function", "input_types", "output_type"} <= set(sym[lang])
        assert len(sym[lang]["input_types"]) == 2
    assert sym["c"]["header"] == "pga3d.h" and (g.dir / sym["c"]["header"]).is_file()
    assert sym["rust"]["file"] == "pga3d.rs" and (g.dir / sym["rust"]["file"]).is_file()
    assert (g.dir / sym["glsl"]["file"]).is_file()
    assert sym["python"] == {"module": "pga3d", "function": "motor_unit_point",
                             "input_types": ["Motor", "Point"], "output_type": "Point"}
    assert sym["c"]["function"] == "pga3d_motor_unit_point"
    header = (g.dir / "pga3d.h").read_text()
    for t in sym["c"]["input_types"] + [sym["c"]["output_type"]]:
        assert f"}} {t};" in header
    rust = (g.dir / "pga3d.rs").read_text()
    for t in sym["rust"]["input_types"] + [sym["rust"]["output_type"]]:
        assert f"pub struct {t} {{" in rust


def test_manifest_2d_basis(generated):
    m = generated["gp2d", "float"].manifest
    assert m["algebra"]["dim"] == 2 and m["algebra"]["signature"] == [2, 0, 1]
    assert sorted(m["algebra"]["basis"]) == sorted(
        ["1", "e0", "e1", "e2", "e01", "e20", "e12", "e012"])
    k = m["kernels"][0]
    assert k["inputs"][0]["blades"] == m["algebra"]["basis"]
    assert len(k["output"]["blades"]) == 8


@pytest.mark.parametrize("name", ["motor_unit_point", "join_points", "line_norm", "gp2d"])
def test_manifest_ops_equal_count(generated, name):
    dim, expr, ins, ass = KERNELS[name]
    argv = ["count", expr, "--dim", str(dim), "--format", "json"]
    for x in ins:
        argv += ["--in", x]
    for x in ass:
        argv += ["--assume", x]
    counted = json.loads(cli(*argv)[1])
    for scalar in SCALARS:
        k = generated[name, scalar].kernel
        assert k["ops"] == counted["optimized"]
        assert k["naive_ops"] == counted["naive"]
    if name == "gp2d":
        # 64 blade pairs, 16 of them vanish (both factors hold e0): 48 mul, 48 - 8 add
        assert (counted["optimized"]["mul"], counted["optimized"]["add"]) == (48, 40)


def test_manifest_ops_match_source_comment(generated):
    g = generated["motor_unit_point", "double"]
    ops = g.kernel["ops"]
    header = g.path("c").read_text()
    assert f"{ops['mul']} mul" in header and f"{ops['add']} add" in header


# -- generated/ is up to date --------------------------------------------------------------

def _tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("lib", ["pga2d", "pga3d", "pga4d", "pga5d"])
def test_generated_is_up_to_date(tmp_path, lib):
    spec = GENERATED / f"{lib}.toml"
    out = tmp_path / lib
    r = subprocess.run([sys.executable, "-m", "pgagen", "build", str(spec), "--out", str(out),
                        "--quiet", "--timeout", "900"], capture_output=True, text=True,
                       timeout=900)
    assert r.returncode == 0, r.stderr
    built, committed = _tree(out), _tree(GENERATED / lib)
    assert sorted(built) == sorted(committed)
    stale = [f for f in built if built[f] != committed[f]]
    assert stale == [], f"regenerate with `pgagen build generated/{lib}.toml`: {stale}"


def test_glsl_prints_acos_through_the_accurate_two_argument_atan():
    """Mesa approximates GLSL's acos to ~1e-4 rad (the log kernels then miss the float
    tolerance); the printer writes acos x as atan(sqrt((1 - x)(1 + x)), x), C/Rust/Python
    keep their libm acos."""
    node = Call("acos", (Var(0),))
    ref = (lambda i: "a", lambda k: f"t{k}", lambda i: f"d{i}")
    assert TARGETS["glsl"].printer("float", *ref).expr(node) == \
        "atan(sqrt((1.0 - (a)) * (1.0 + (a))), (a))"
    assert TARGETS["c"].printer("double", *ref).expr(node) == "acos(a)"
    assert TARGETS["c"].printer("float", *ref).expr(node) == "acosf(a)"
    assert TARGETS["python"].printer("double", *ref).expr(node) == "_np.arccos(a)"
    x = np.linspace(-0.999, 0.999, 101)
    assert np.allclose(np.arctan2(np.sqrt((1 - x) * (1 + x)), x), np.arccos(x), atol=1e-15)
