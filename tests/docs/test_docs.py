"""The documentation: the README (the user guide) and the MkDocs site in docs/.

Tables between ``<!-- table: NAME -->`` and ``<!-- /table -->`` are rendered from the
registries (kinds, operations, the spec schema), the committed libraries' manifests (the
counts ``pgagen count`` prints) and the newest recorded bench run; a test checks that each
one is what its renderer gives.  After a change to any of those sources rewrite them with

    .venv/bin/python tests/docs/test_docs.py

The statements of the README's conventions section are checked against the reference
evaluator, its spec is built and verified, and ``mkdocs build --strict`` builds the site.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:                       # run as a script: bench/ and pgagen/
    sys.path.insert(0, str(ROOT))

from bench import report                           # noqa: E402
from pgagen.cli import main                        # noqa: E402
from pgagen.core import kinds, ops                 # noqa: E402
from pgagen.core.profiles import algebra           # noqa: E402
from pgagen.frontend import spec                   # noqa: E402
from pgagen.optimize.cost import format_ops        # noqa: E402
from pgagen.reference import evaluator as reference  # noqa: E402

README = ROOT / "README.md"
DOCS = ROOT / "docs"
TABLE = re.compile(r"(<!-- table: ([\w-]+) -->\n)(.*?)(<!-- /table -->)", re.S)
MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
POINT = ["e123", "e032", "e013", "e021"]

#: (library, kernel, what it is, the published hand-written target of docs/design.md §6)
COUNTED = [
    ("pga3d", "motor_on_unit_point", "normalized motor on unit point", "21/18"),
    ("pga3d", "motor_on_point", "normalized motor on point", "25/18"),
    ("pga3d", "motor_on_direction", "normalized motor on direction", "18/12"),
    ("pga3d", "motor_on_plane", "normalized motor on plane", "26/18"),
    ("pga3d", "motor_on_line", "normalized motor on line", "60/44"),
    ("pga3d", "gp_motor_motor", "motor ∘ motor", "48/40"),
    ("pga3d", "gp_rotor_rotor", "rotor ∘ rotor", "16/12"),
    ("pga3d", "join_unit_points", "unit point ∨ unit point", "6/6"),
    ("pga3d", "line_parallel_through_point", "(L·P)/P", "29 mul"),
    ("pga3d", "gp_multivector_multivector", "full geometric product", "192/176"),
    ("pga3d", "motor_after_motor", "`A >> (B >> P)`, both normalized, unit P", "≤ 2 × 21/18"),
    ("pga3d", "exp_bivector", "exp of a bivector", "17/8 (2 div, 1 sqrt, 1 cos, 1 sin)"),
    ("pga3d", "log_motor", "log of a normalized motor", "14/5 (1 div, 1 sqrt, 1 acos)"),
    ("pga3d", "sqrt_motor", "sqrt of a normalized motor", "21/6"),
    ("pga3d", "normalize_motor", "normalize a motor", "21/5"),
    ("pga3d", "interpolate_motor", "pow(M, t)", "–"),
    ("pga2d", "motor_on_unit_point", "2D normalized motor on unit point", "–"),
    ("pga2d", "motor_on_line", "2D normalized motor on line", "–"),
    ("pga2d", "exp_bivector", "2D exp of a bivector", "–"),
    ("pga2d", "log_motor", "2D log of a normalized motor", "–"),
]


# ---------------------------------------------------------------------------------------
# the renderers
# ---------------------------------------------------------------------------------------
def _row(cells) -> str:
    return "| " + " | ".join(cells) + " |"


def _fields(name: str, d: int) -> str:
    if kinds.lookup(name, d) is None:
        return "–"
    return " ".join(kinds.field_name(b.name) for b in kinds.kind_blades(algebra(d), name))


def _unit(kind: kinds.Kind) -> str:
    return "weight 1, not read" if kind.name == "point" else "–"


def _normalized(kind: kinds.Kind) -> str:
    if not kind.versor or kind.name == "point":
        return "–"
    return "A Ã = 1 (a rigid motion)" if kind.name == "even" else "A Ã = 1"


def kinds_3d_table() -> str:
    """The README's cheat-sheet: every kind of the registry that exists in 3D."""
    lines = [_row(["kind", "also", "3D fields", "`normalized`", "`unit`"]), "|---" * 5 + "|"]
    for k in kinds.KINDS:
        if kinds.lookup(k.name, 3) is not None:
            also = " ".join(f"`{a}`" for a in k.aliases)
            lines.append(_row([f"`{k.name}`", also, _fields(k.name, 3), _normalized(k),
                               _unit(k)]))
    return "\n".join(lines)


def kinds_table() -> str:
    """docs/kinds.md: every kind of the registry, its fields in 2D and 3D, versor, unit."""
    lines = [_row(["kind", "also", "2D fields", "3D fields", "versor", "`unit`"]),
             "|---" * 6 + "|"]
    for k in kinds.KINDS:
        also = " ".join(f"`{a}`" for a in k.aliases)
        lines.append(_row([f"`{k.name}`", also, _fields(k.name, 2), _fields(k.name, 3),
                           "yes" if k.versor else "–", _unit(k)]))
    return "\n".join(lines)


def _args(op: ops.Op) -> str:
    lo, hi = op.arity
    return str(lo) if lo == hi else f"{lo}–{hi}"


def _operator(op: ops.Op) -> str:
    if op.operator is None:
        return ""
    text = f"a {op.operator} b" if op.arity == (2, 2) else f"{op.operator}a"
    return "`" + text.replace("|", "\\|") + "`"


def functions_table() -> str:
    """docs/ops.md: the operation registry, in its order."""
    lines = [_row(["function", "args", "operator", "aliases", "meaning"]), "|---" * 5 + "|"]
    for op in ops.OPS:
        aliases = " ".join(f"`{a}`" for a in op.aliases)
        lines.append(_row([f"`{op.name}`", _args(op), _operator(op), aliases,
                           op.doc.replace("|", "\\|")]))
    return "\n".join(lines)


def spec_keys_table() -> str:
    """docs/spec.md: the spec schema, table by table."""
    lines = [_row(["table", "key", "value", "required"]), "|---" * 4 + "|"]
    for table, keys in spec.SCHEMA.items():
        shown = f"`[{table}]`" if table == "library" else f"`[[{table}]]`"
        for key, (what, required) in keys.items():
            lines.append(_row([shown, f"`{key}`", what, "yes" if required else "no"]))
    return "\n".join(lines)


def manifest(lib: str) -> dict:
    """The committed manifest of a standard library."""
    return json.loads((ROOT / "generated" / lib / "manifest.json").read_text())


def _kernels(lib: str) -> dict[str, dict]:
    return {k["name"]: k for k in manifest(lib)["kernels"]}


def counts_table() -> str:
    """docs/ops.md: the counted kernels of the standard libraries (the manifests' counts,
    which are `pgagen count`'s)."""
    lines = [_row(["library", "kernel", "what", "naive", "optimized", "published"]),
             "|---" * 6 + "|"]
    libs = {lib: _kernels(lib) for lib in {c[0] for c in COUNTED}}
    for lib, name, what, published in COUNTED:
        k = libs[lib][name]
        lines.append(_row([lib, f"`{name}`", what, format_ops(k["naive_ops"]),
                           f"**{format_ops(k['ops'])}**", published]))
    return "\n".join(lines)


def batch_table() -> str:
    """docs/forms.md: every batch split of the standard libraries."""
    lines = [_row(["library", "kernel", "setup, once", "per element"]), "|---" * 4 + "|"]
    for lib in ("pga2d", "pga3d"):
        for b in manifest(lib)["batch"]:
            lines.append(_row([lib, f"`{b['name']}`", format_ops(b["setup_ops"]),
                               format_ops(b["per_element_ops"])]))
    return "\n".join(lines)


def bench_file() -> Path:
    """The newest recorded bench run."""
    return sorted((ROOT / "bench" / "results").glob("*.json"))[-1]


def _bench() -> dict:
    return json.loads(bench_file().read_text())


def bench_run_table() -> str:
    """docs/benchmarks.md: the file and the machine it records."""
    m = _bench()["machine"]

    def load(key: str) -> str:
        return " / ".join(f"{v:.2f}" for v in m[key]) if m.get(key) else "not recorded"

    rows = [("file", f"`bench/results/{bench_file().name}`"), ("platform", m["platform"]),
            ("CPUs", str(m["cpus"])), ("Python", m.get("python", "–")),
            ("load average (1, 5, 15 min) at the start", load("load")),
            ("load average at the end", load("load_after"))]
    return "\n".join([_row(["run", ""]), "|---|---|"] + [_row(r) for r in rows])


def bench_tables() -> str:
    """docs/benchmarks.md: `python -m bench.report` of the newest run, verbatim."""
    return report.summary(_bench()).rstrip()


def generation_table() -> str:
    """docs/benchmarks.md: the generation timings of the newest run."""
    g = _bench()["generation"]
    f, w, b = g["fresh"], g["warm_ms"], g["build"]
    rows = [(f"`pgagen gen` of the normalized motor on a unit point, fresh process",
             f"{f['gen_s']:.2f} s (bare imports of sympy, numpy, jinja2: {f['bare_import_s']:.2f}"
             f" s)", f"≤ {f['target']} × the bare imports")]
    rows += [(f"warm `compile_kernel`, `{k}`", f"{v['ms']:.1f} ms", f"≤ {v['target_ms']} ms")
             for k, v in w.items()]
    rows.append(("`pgagen build generated/pga3d.toml`", f"{b['seconds']:.2f} s",
                 f"≤ {b['target']:g} s"))
    rows += [(f"fresh `pgagen count \"M >> P\" --dim {r['dim']}`", f"{r['seconds']:.2f} s "
              f"({format_ops(r['optimized'])})", "") for r in g["by_dim"]]
    for r in g.get("build_dims", []):       # empty disk cache, the same again, one changed
        target = f"≤ {r['target_s']:g} s" if r.get("target_s") else ""
        rows.append((f"`pgagen build generated/{r['library']}.toml`, empty disk cache",
                     f"{r['cold_s']:.1f} s (load {r['load_1min']:.2f})", target))
        rows.append((f"the same again / after one changed kernel",
                     f"{r['warm_s']:.1f} s / {r['rebuild_one_changed_s']:.1f} s",
                     f"≤ {r['rebuild_target_s']:g} s"))
    return "\n".join([_row(["what", "measured", "target"]), "|---|---|---|"] +
                     [_row(r) for r in rows])


RENDER = {"kinds-3d": kinds_3d_table, "kinds": kinds_table, "functions": functions_table,
          "spec-keys": spec_keys_table, "counts": counts_table, "batch": batch_table,
          "bench-run": bench_run_table, "bench": bench_tables,
          "generation": generation_table}


def doc_files() -> list[Path]:
    """The README and every page of the site."""
    return [README] + sorted(DOCS.glob("*.md"))


def render_tables(text: str) -> str:
    """``text`` with every marked table replaced by its renderer's output."""
    return TABLE.sub(lambda m: m.group(1) + RENDER[m.group(2)]() + "\n" + m.group(4), text)


# ---------------------------------------------------------------------------------------
# generated tables
# ---------------------------------------------------------------------------------------
def test_every_generated_table_is_current():
    found = set()
    for path in doc_files():
        text = path.read_text(encoding="utf-8")
        found |= {m.group(2) for m in TABLE.finditer(text)}
        assert render_tables(text) == text, \
            f"{path.name}: a table is stale; run .venv/bin/python tests/docs/test_docs.py"
    assert found == set(RENDER)


def test_function_table_lists_exactly_the_registry():
    """docs/ops.md's function table, read back: one row per operation, in registry order,
    with its arity, operator and aliases."""
    text = (DOCS / "ops.md").read_text(encoding="utf-8")
    lines = text.splitlines()
    start = lines.index("| function | args | operator | aliases | meaning |") + 2
    rows = []
    for ln in lines[start:]:
        if not ln.startswith("|"):
            break
        cells = [c.strip() for c in ln.replace("\\|", "¦").strip("|").split(" | ")]
        rows.append((cells[0].strip("`"), cells[1], cells[2].strip("`").replace("¦", "|"),
                     tuple(a.strip("`") for a in cells[3].split())))
    want = [(op.name, _args(op), _operator(op).strip("`").replace("\\|", "|"), op.aliases)
            for op in ops.OPS]
    assert rows == want


def test_counts_are_those_pgagen_count_prints(capsys):
    """Two rows of the counts table against a fresh `pgagen count` (the manifests are
    checked against a fresh build elsewhere), and the count docs/conventions.md quotes."""
    k = _kernels("pga3d")
    for name, args in (("motor_on_unit_point", ["M >> P", "--in", "M:motor", "--in", "P:point",
                                                "--assume", "M:normalized", "--assume",
                                                "P:unit"]),
                       ("join_unit_points", ["P & Q", "--in", "P:point", "--in", "Q:point",
                                             "--assume", "P:unit", "--assume", "Q:unit"])):
        assert main(["count", args[0], "--dim", "3", *args[1:], "--format", "json"]) == 0
        got = json.loads(capsys.readouterr().out)
        assert {key: v for key, v in got["optimized"].items() if v} == \
            {key: v for key, v in k[name]["ops"].items() if v}
    # docs/conventions.md: in Lengyel's profile the motor on a unit point costs the same
    assert main(["count", "M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
                 "--assume", "M:normalized", "--assume", "P:unit", "--profile", "lengyel",
                 "--format", "json"]) == 0
    got = json.loads(capsys.readouterr().out)["optimized"]
    assert (got["mul"], got["add"]) == (21, 18) == \
        (k["motor_on_unit_point"]["ops"]["mul"], k["motor_on_unit_point"]["ops"]["add"])


# ---------------------------------------------------------------------------------------
# the README
# ---------------------------------------------------------------------------------------
INTERNAL = [r"\bissue\b", r"\bsession", r"\bseed\b", r"tests/test_", r"\bUTC\b",
            r"load average", r"`pgagen/", r"NOTES\.md"]


def test_readme_speaks_to_users():
    text = README.read_text(encoding="utf-8")
    for word in INTERNAL:
        assert not re.search(word, text, re.I), word
    assert len(text.splitlines()) <= 320
    flat = " ".join(text.split())
    assert "*A Guided Tour to the Plane-Based Geometric Algebra PGA* (2022)" in flat
    ops_ = _kernels("pga3d")["motor_on_unit_point"]["ops"]
    assert f"a normalized motor on a unit point: {ops_['mul']} mul, {ops_['add']} add" in flat


def test_docs_speak_of_the_project_and_its_users():
    for path in sorted(DOCS.glob("*.md")):
        text = path.read_text(encoding="utf-8")
        for word in (r"\bissue\b", r"\bsession", r"\bthe seed\b", r"\bseed's", r"\(seed",
                     r"\bUTC\b", r"NOTES\.md"):
            assert not re.search(word, text, re.I), (path.name, word)


def test_readme_setup_commands_are_the_ci_commands():
    text = README.read_text(encoding="utf-8")
    ci = (ROOT / ".ci" / "run").read_text()
    assert "bash .ci/install" in ci and ".venv/bin/python -m pytest -q" in ci
    assert "\n    bash .ci/install && for s in generated/*.toml; do .venv/bin/pgagen build " \
           "\"$s\"; done\n" in text
    assert "\n    .venv/bin/python -m pytest -q\n" in text


def test_readme_links_into_the_site():
    text = README.read_text(encoding="utf-8")
    links = re.findall(r"\]\((docs/[^)#]+)", text)
    assert len(links) >= 10
    for link in links:
        assert (ROOT / link).is_file(), link


def test_readme_lists_the_standard_libraries():
    text = README.read_text(encoding="utf-8")
    for toml in sorted((ROOT / "generated").glob("*.toml")):
        assert f"`generated/{toml.stem}`" in text and f"`generated/{toml.name}`" in text


def _motor(bivector: dict) -> dict:
    return dict(zip(MOTOR, reference.evaluate_named("exp(B)", 3, {"B": bivector}, MOTOR)))


def _moved(expr: str, inputs: dict, xyz) -> np.ndarray:
    p = {"e123": 1.0, "e032": xyz[0], "e013": xyz[1], "e021": xyz[2]}
    v = np.asarray(reference.evaluate_named(expr, 3, {**inputs, "P": p}, POINT), float).ravel()
    return v[1:] / v[0]


def test_readme_conventions_hold_in_the_reference_evaluator():
    """The quick start's motor turns by 0.8 rad clockwise about the vertical line through
    (0, -1.25, 0); exp(-phi/2 e12) turns +x towards +y; exp(-0.5 e01) moves by +1 along x;
    (A * B) >> P = A >> (B >> P) (B first) and differs from B >> (A >> P)."""
    m = {"M": _motor({"e12": np.array(0.4), "e01": np.array(-0.5)})}
    for z in (0.0, 5.0):
        assert np.allclose(_moved("M >> P", m, (0.0, -1.25, z)), [0.0, -1.25, z])
    c, s = np.cos(-0.8), np.sin(-0.8)
    assert np.allclose(_moved("M >> P", m, (1.0, 2.0, 3.0)),
                       [c * 1 - s * 3.25, -1.25 + s * 1 + c * 3.25, 3.0])
    phi = 0.3
    r = {"M": _motor({"e12": np.array(-phi / 2)})}
    assert np.allclose(_moved("M >> P", r, (1.0, 0.0, 0.0)), [np.cos(phi), np.sin(phi), 0])
    t = {"M": _motor({"e01": np.array(-0.5)})}
    assert np.allclose(_moved("M >> P", t, (0.0, 0.0, 0.0)), [1.0, 0.0, 0.0])
    ab = {"A": _motor({"e12": np.array(0.3), "e02": np.array(0.2)}),
          "B": _motor({"e01": np.array(0.7), "e31": np.array(-0.4)})}
    first_b = _moved("(A * B) >> P", ab, (1.0, 2.0, 3.0))
    assert np.allclose(first_b, _moved("A >> (B >> P)", ab, (1.0, 2.0, 3.0)))
    assert not np.allclose(first_b, _moved("B >> (A >> P)", ab, (1.0, 2.0, 3.0)))
    assert not np.allclose(first_b, _moved("(A >> B) >> P", ab, (1.0, 2.0, 3.0)))


def readme_spec() -> tuple[str, str]:
    """(file name, text) of the README's spec written from scratch."""
    found = re.search(r"<!-- spec: (\S+) -->\n```toml\n(.*?)\n```",
                      README.read_text(encoding="utf-8"), re.S)
    assert found, "the README has no spec block"
    return found.group(1), found.group(2) + "\n"


def test_readme_spec_builds_verifies_and_makes_the_methods_it_names(tmp_path, capsys):
    name, text = readme_spec()
    (tmp_path / name).write_text(text)
    assert main(["build", str(tmp_path / name)]) == 0
    out = tmp_path / "robot"
    assert main(["verify", str(out), "--lang", "python"]) == 0
    capsys.readouterr()
    rust = (out / "robot.rs").read_text()
    impls = dict(re.findall(r"\nimpl (\w+) \{\n(.*?)\n\}", rust, re.S))
    assert "pub fn exp(self)" in impls["Line"]                      # exp_line -> l.exp()
    assert "pub fn on_unit_point(self, p: Point)" in impls["Motor"]
    assert "pub fn from_coords(" in impls["Point"]
    import importlib.util
    spec_ = importlib.util.spec_from_file_location("robot", out / "robot.py")
    mod = importlib.util.module_from_spec(spec_)
    spec_.loader.exec_module(mod)
    m = mod.exp_line(mod.Line(0.0, 0.0, 0.4, -0.5, 0.0, 0.0))
    q = mod.motor_on_unit_point(m, mod.point_from_coords(1.0, 2.0, 3.0))
    assert np.allclose([q.e032 / q.e123, q.e013 / q.e123, q.e021 / q.e123],
                       [3.028114, 0.296941, 3.0], atol=1e-6)


def test_motor_exp_gives_no_line_method(tmp_path, capsys):
    """The README's Rust rule: a kernel named `motor_exp` of a line is a function only."""
    out = tmp_path / "lib"
    assert main(["gen", "exp(L)", "--dim", "3", "--in", "L:line", "--lang", "rust",
                 "--out", str(out), "--name", "motor_exp", "--prefix", "lib"]) == 0
    capsys.readouterr()
    rust = (out / "lib.rs").read_text()
    assert "pub fn motor_exp(" in rust and "pub fn exp(self)" not in rust


# ---------------------------------------------------------------------------------------
# the site
# ---------------------------------------------------------------------------------------
def test_every_page_is_in_the_nav():
    nav = (ROOT / "mkdocs.yml").read_text()
    for path in sorted(DOCS.glob("*.md")):
        assert f": {path.name}" in nav, path.name
    for png in ("playground.png", "playground-phone.png"):
        assert (DOCS / png).stat().st_size > 10_000
        assert any(f"]({png})" in p.read_text(encoding="utf-8") for p in DOCS.glob("*.md"))


def test_mkdocs_build_strict(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs not installed (the test extra installs it)")
    pytest.importorskip("material", reason="mkdocs-material not installed (the test extra)")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir",
                        str(tmp_path / "site")], cwd=ROOT, capture_output=True, text=True,
                       timeout=300, env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert (tmp_path / "site" / "index.html").is_file()
    assert (tmp_path / "site" / "ops" / "index.html").is_file()


if __name__ == "__main__":
    for doc in doc_files():
        old = doc.read_text(encoding="utf-8")
        new = render_tables(old)
        if new != old:
            doc.write_text(new, encoding="utf-8")
            print(f"rewrote the tables of {doc.relative_to(ROOT)}")
