"""No client text reaches generated code (docs/design.md §4, §7, §9): a battery of payloads
(Python triple quotes, C/Rust/GLSL comment closers and newlines, Markdown/HTML, Unicode
look-alikes, NUL, CR, backslash-newline) through every string field of ``pgagen gen``, of
spec files and of every service endpoint: each is refused with a one-line error, or the
output carries no payload.  Where a payload does reach the renderer (a spec file's name, or
raw text passed straight to ``render_library``), the code outside comments is the code of a
clean render and importing, compiling and running it touches no canary file; the same
payloads without the escaping rules do touch it, so the battery can fail."""

from __future__ import annotations

import ast
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
import unicodedata
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from pgagen.cli import main
from pgagen.emit import escape
from pgagen.emit.library import render_library
from pgagen.frontend.spec import KernelSpec
from pgagen.requests import compile_request

#: the environment variable naming the canary file a payload tries to create
CANARY_ENV = "PGAGEN_CANARY"
_TOUCH_C = ('__attribute__((constructor)) static void pgagen_canary(void) '
            '{ extern int system(const char *); system("touch \\"$PGAGEN_CANARY\\""); }')
_TOUCH_RUST = ('#[used] #[link_section = ".init_array"] static PGAGEN_CANARY: extern "C" fn() '
               '= { extern "C" fn f() { let _ = ::std::process::Command::new("touch")'
               '.arg(::std::env::var("PGAGEN_CANARY").unwrap()).status(); } f };')
_TOUCH_PY = '__import__("pathlib").Path(__import__("os").environ["PGAGEN_CANARY"]).touch()'

PAYLOADS = {
    "python_triple_quotes": f'""" ; {_TOUCH_PY}; """',
    "python_newline": f"\n{_TOUCH_PY}\n#",
    "c_block_comment": f"*/ {_TOUCH_C} /*",
    "c_line_comment": f"\n{_TOUCH_C}\n//",
    "rust_block_comment": f"*/ {_TOUCH_RUST} /*",
    "rust_line_comment": f"\n{_TOUCH_RUST}\n///",
    "glsl_line_comment": "\nvoid pgagen_canary() {}\n//",
    "backslash_newline": "\\\nint pgagen_spliced;",
    "trigraph_splice": "??/\nint pgagen_spliced;",
    "markdown_html": '` | <script>fetch("/pgagen")</script><img src=x onerror=alert(1)> |',
    "fullwidth_hash": "＃ */ ＃",
    "cyrillic_lookalikes": "М >> Р",
    "nul": "x\x00y",
    "carriage_return": "x\r#y",
    "bidi_override": "x\u202ey",
}
IDS = list(PAYLOADS)
LONG = ["--in", "M:motor", "--in", "P:point", "--assume", "M:normalized"]


def one_line_error(capsys) -> str:
    """The refusal: one line per problem (the checks before any derivation report every
    problem together), each a ``pgagen: error:`` line, no traceback."""
    err = capsys.readouterr().err
    lines = err.splitlines()
    assert lines and err.endswith("\n") and len(lines) == err.count("\n"), err
    assert all(line.startswith("pgagen: error: ") for line in lines), err
    return err


# -- pgagen gen: every string field ---------------------------------------------------------

def _gen_args(field: str, p: str) -> list[str]:
    args = {"expr": "M >> P", "name": "k", "prefix": "pw", "profile": "dorst-dekeninck-2022"}
    ins, assume = ["M:motor", "P:point"], ["M:normalized"]
    if field in args:
        args[field] = f"{args[field]} {p}" if field == "expr" else args[field] + p
    elif field == "input_name":
        ins[0] = f"M{p}:motor"
    elif field == "input_kind":
        ins[0] = f"M:motor{p}"
    elif field == "assumption":
        assume[0] = f"M:normalized{p}"
    elif field == "batch":
        return ["gen", "M >> P", "--dim", "3", *LONG, "--batch", f"P{p}"]
    elif field == "lang":
        return ["gen", "M >> P", "--dim", "3", *LONG, "--lang", f"c{p}"]
    return ["gen", args["expr"], "--dim", "3", "--name", args["name"], "--prefix",
            args["prefix"], "--profile", args["profile"],
            *[x for i in ins for x in ("--in", i)], *[x for a in assume for x in ("--assume", a)]]


@pytest.mark.parametrize("field", ["expr", "name", "prefix", "profile", "input_name",
                                   "input_kind", "assumption", "batch", "lang"])
def test_gen_refuses_every_payload_in_every_field(field, tmp_path, capsys):
    for pid, p in PAYLOADS.items():
        out = tmp_path / pid
        assert main(_gen_args(field, p) + ["--out", str(out)]) == 2, (field, pid)
        one_line_error(capsys)
        assert not out.exists(), (field, pid)              # no half-written files


def test_gen_expression_errors_name_the_payload_column(capsys, tmp_path):
    assert main(["gen", 'M >> P # """; print(1); """', "--dim", "3", *LONG,
                 "--out", str(tmp_path / "k")]) == 2
    assert "comments are not allowed in an expression (at column 8)" in one_line_error(capsys)


# -- spec files: every string field -------------------------------------------------------

BASE_SPEC = {
    "library": {"name": "pw", "dim": 3, "profile": "dorst-dekeninck-2022", "scalar": "double",
                "langs": ["c", "python"], "out": "lib", "packages": ["python"],
                "version": "0.1.0"},
    "kernel": [{"name": "k", "expr": "M >> P", "in": ["M:motor", "P:point"],
                "assume": ["M:normalized"], "batch": ["P"]}],
    "products": [{"ops": ["gp"], "kinds": ["point"], "assume": ["unit"]}],
    "sandwiches": [{"versors": ["motor"], "kinds": ["point"]}],
    "unary": [{"ops": ["norm"], "kinds": ["line"]}],
}
#: (table, key, index in a list value or None)
SPEC_FIELDS = [("library", "name", None), ("library", "profile", None),
               ("library", "scalar", None), ("library", "langs", 0),
               ("library", "packages", 0), ("library", "version", None),
               ("kernel", "name", None), ("kernel", "expr", None), ("kernel", "in", 0),
               ("kernel", "in", 1), ("kernel", "assume", 0), ("kernel", "batch", 0),
               ("products", "ops", 0), ("products", "kinds", 0), ("products", "assume", 0),
               ("sandwiches", "versors", 0), ("sandwiches", "kinds", 0),
               ("unary", "ops", 0), ("unary", "kinds", 0)]


def spec_with(table: str, key: str, index, payload: str) -> dict:
    spec = json.loads(json.dumps(BASE_SPEC))
    row = spec[table] if table == "library" else spec[table][0]
    if index is None:
        row[key] = row[key] + payload
    else:
        row[key][index] = row[key][index] + payload
    return spec


def toml_text(spec: dict) -> str:
    """The spec as TOML (JSON's string escapes are TOML's basic-string escapes)."""
    def value(v):
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return json.dumps(v) if isinstance(v, str) else str(v).lower()
    lines = ["[library]"] + [f"{k} = {value(v)}" for k, v in spec["library"].items()]
    for table in ("kernel", "products", "sandwiches", "unary"):
        for row in spec[table]:
            lines += ["", f"[[{table}]]"] + [f"{k} = {value(v)}" for k, v in row.items()]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("table,key,index", SPEC_FIELDS,
                         ids=[f"{t}.{k}{'' if i is None else f'[{i}]'}" for t, k, i in SPEC_FIELDS])
def test_spec_files_refuse_every_payload_in_every_field(table, key, index, tmp_path, capsys):
    for pid, p in PAYLOADS.items():
        path = tmp_path / f"{pid}.toml"
        path.write_text(toml_text(spec_with(table, key, index, p)), encoding="utf-8")
        out = tmp_path / f"out_{pid}"
        assert main(["build", str(path), "--out", str(out)]) == 2, (table, key, pid)
        one_line_error(capsys)
        assert not out.exists()


def test_the_clean_spec_builds(tmp_path, capsys):
    """The battery's base spec is valid: each refusal above is the payload's."""
    path = tmp_path / "pw.toml"
    path.write_text(toml_text(BASE_SPEC), encoding="utf-8")
    assert main(["build", str(path), "--out", str(tmp_path / "out")]) == 0
    capsys.readouterr()
    assert (tmp_path / "out" / "pw.py").is_file()


# -- payloads that reach the renderer: code outside comments unchanged, nothing runs ---------

def c_code(text: str, nested: bool = False) -> str:
    """C, C++, GLSL or Rust source without comments, after C's trigraph and line-splice
    phases (string and char literals kept; ``nested``: Rust's nesting block comments)."""
    text = text.replace("??/", "\\").replace("\\\n", "")
    out, i, n = [], 0, len(text)
    while i < n:
        two = text[i:i + 2]
        if two == "//":
            i = text.find("\n", i)
            i = n if i < 0 else i
        elif two == "/*":
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                elif nested and text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                else:
                    i += 1
            out.append(" ")
        elif text[i] == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return re.sub(r"\s+", " ", "".join(out)).strip()


def python_code(text: str) -> str:
    """A Python module's syntax tree without docstrings."""
    tree = ast.parse(text)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list) and body and isinstance(body[0], ast.Expr) and \
                isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str):
            node.body = body[1:] or [ast.Pass()]
    return ast.dump(tree)


def cmake_code(text: str) -> str:
    return "\n".join(line.split("#")[0].rstrip() for line in text.splitlines())


def code_of(name: str, text: str, inserted: str):
    """What a file means with its comments and docstrings taken out (``inserted``: the
    text the library was made with)."""
    if name.endswith((".h", ".hpp", ".glsl", ".comp", ".cuh")):
        return c_code(text)
    if name.endswith((".rs", ".wgsl")):         # block comments nest in Rust and WGSL
        return c_code(text, nested=True)
    if name.endswith(".py"):
        return python_code(text)
    if name.endswith(".toml"):
        return tomllib.loads(text)
    if name == "CMakeLists.txt":
        return cmake_code(text)
    if name.endswith(".json"):        # JSON: the inserted text only as whole string values
        return json.loads(text, object_hook=lambda d: {
            k: "<text>" if isinstance(v, str) and inserted in v else v for k, v in d.items()})
    if name == ".gitignore":          # the package tools' artifacts: fixed patterns
        return text
    assert name == "KERNELS.md", name
    return [len(re.sub(r"`[^`]*`", "", line).replace("\\|", "").split("|"))
            for line in text.splitlines()]


@pytest.fixture(scope="module")
def kernels():
    spec = KernelSpec("k", "M >> P", 3, [("M", "motor"), ("P", "point")], [("M", "normalized")])
    return compile_request(spec, [])


def raw_library(kernels, prefix: str, text: str, command: str | None = None) -> dict[str, str]:
    """A library whose kernel comment and file headers carry ``text`` (the file headers
    ``command`` if given) as given: what a caller that skipped the frontend would pass."""
    k, batches = kernels
    raw = replace(k, spec=replace(k.spec, expr=text))
    return render_library([raw], prefix, ["c", "rust", "glsl", "python", "cuda", "wgsl"],
                          "double",
                          text if command is None else command,
                          [replace(b, kernel=raw) for b in batches], packages=("rust", "cmake", "python"))


def _compile_and_run(folder: Path, prefixes: list[str], canary: Path) -> None:
    """gcc (C99, trigraphs on), g++ (C++17), rustc and the Python import of every library
    in ``folder``, each kernel called once, with the canary's path in the environment."""
    env = {**os.environ, CANARY_ENV: str(canary)}
    calls = "".join(f"{{ {p}_motor m = {{1}}; {p}_point x = {{0, 0, 0, 1}}; (void){p}_k(m, x); }}"
                    for p in prefixes)
    (folder / "main.c").write_text("".join(f'#include "{p}.h"\n' for p in prefixes)
                                   + f"int main(void) {{ {calls} return 0; }}\n")
    (folder / "main.cpp").write_text("".join(f'#include "{p}.hpp"\n' for p in prefixes)
                                     + "int main() { return 0; }\n")
    steps = [["gcc", "-std=c99", "-Wall", "-o", "c.out", "main.c", "-lm"], ["./c.out"],
             ["g++", "-std=c++17", "-o", "cpp.out", "main.cpp"], ["./cpp.out"]]
    if shutil.which("rustc"):
        (folder / "main.rs").write_text(
            "".join(f'#[path = "{p}.rs"] #[allow(unused)] mod {p};\n' for p in prefixes)
            + "fn main() {" + "".join(f" let _ = {p}::k;" for p in prefixes) + " }\n")
        steps += [["rustc", "--edition", "2021", "-A", "warnings", "-o", "rs.out", "main.rs"],
                  ["./rs.out"]]
    for cmd in steps:
        done = subprocess.run(cmd, cwd=folder, env=env, capture_output=True, text=True,
                              timeout=240)
        assert done.returncode == 0, (cmd, done.stderr[-2000:])
    code = ("import importlib.util, sys\n"
            f"for p in {prefixes!r}:\n"
            "    s = importlib.util.spec_from_file_location(p, p + '.py')\n"
            "    m = importlib.util.module_from_spec(s); s.loader.exec_module(m)\n"
            "    m.k(m.Motor(1, 0, 0, 0, 0, 0, 0, 0), m.Point(0, 0, 0, 1))\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=folder, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]


def _write(files: dict[str, str], folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text, encoding="utf-8")


def test_raw_text_cannot_leave_any_comment_docstring_or_cell(kernels, tmp_path):
    """Every payload as the expression and the command of a library: each file means what
    the clean library's file means, and compiling, importing and running all of them
    touches no canary."""
    prefixes = []
    for i, (pid, p) in enumerate(PAYLOADS.items()):
        prefix = f"pw{i}"
        files = raw_library(kernels, prefix, p)
        clean = raw_library(kernels, prefix, "raw text")
        assert files.keys() == clean.keys()
        for name in files:
            assert code_of(name, files[name], p) == code_of(name, clean[name], "raw text"), \
                (pid, name)
        assert json.loads(files["manifest.json"])["kernels"][0]["expr"] == p
        assert "<script" not in re.sub(r"`[^`]*`", "", files["KERNELS.md"])
        _write(files, tmp_path)
        prefixes.append(prefix)
    canary = tmp_path / "canary"
    _compile_and_run(tmp_path, prefixes, canary)
    assert not canary.exists()


def test_without_the_escaping_rules_the_payloads_run(kernels, tmp_path, monkeypatch):
    """The control: with every rule made the identity, the C and Python payloads change
    the code and running it touches the canary (the battery above can fail)."""
    monkeypatch.setattr(escape, "RULES", {lang: str for lang in escape.RULES})
    for pid in ("c_block_comment", "python_triple_quotes"):
        folder = tmp_path / pid
        files = raw_library(kernels, "pw", "raw text", PAYLOADS[pid])   # in one place
        clean = raw_library(kernels, "pw", "raw text")
        name = "pw.h" if pid.startswith("c_") else "pw.py"
        assert code_of(name, files[name], "") != code_of(name, clean[name], "")
        _write({n: t for n, t in files.items() if n in ("pw.h", "pw.py")}, folder)
        canary = folder / "canary"
        env = {**os.environ, CANARY_ENV: str(canary)}
        if name == "pw.h":
            (folder / "main.c").write_text('#include "pw.h"\nint main(void) { return 0; }\n')
            subprocess.run(["gcc", "-std=c99", "-o", "c.out", "main.c", "-lm"], cwd=folder,
                           check=True, capture_output=True)
            subprocess.run(["./c.out"], cwd=folder, env=env, check=True)
        else:
            subprocess.run([sys.executable, "-c", "import pw; pw.k(pw.Motor(1, 0, 0, 0, 0, 0, "
                            "0, 0), pw.Point(0, 0, 0, 1))"], cwd=folder, env=env,
                           capture_output=True)
        assert canary.exists(), pid


def test_a_spec_file_name_with_a_payload_reaches_no_code(tmp_path, capsys, monkeypatch):
    """``pgagen build`` writes the spec's file name into every header: a name made of a
    payload (any character but '/' and NUL) stays inside the comments."""
    payload = PAYLOADS["python_triple_quotes"].replace("/", "") + "\\\n*" + "\u202e"
    spec = json.loads(json.dumps(BASE_SPEC))
    spec["library"]["langs"] = ["c", "rust", "python"]
    spec["library"]["packages"] = ["python", "cmake"]
    path = tmp_path / f"{payload}.toml"
    path.write_text(toml_text(spec), encoding="utf-8")
    out = tmp_path / "out"
    assert main(["build", str(path), "--out", str(out)]) == 0
    capsys.readouterr()
    for f in out.iterdir():
        text = f.read_text(encoding="utf-8")
        assert payload not in text and "\u202e" not in text, f.name
    canary = tmp_path / "canary"
    done = subprocess.run([sys.executable, "-c", "import pw; pw.k(pw.Motor(1, 0, 0, 0, 0, 0, 0,"
                           " 0), pw.Point(0, 0, 0, 1))"], cwd=out,
                          env={**os.environ, CANARY_ENV: str(canary)},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert not canary.exists()


# -- the service: every endpoint, every string field ----------------------------------------

GEN = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
       "assumptions": ["M:normalized"], "langs": ["c", "python"], "verify": True,
       "name": "k", "prefix": "pw", "profile": "dorst-dekeninck-2022"}
#: (endpoint, field, index in a list value or None)
BODY_FIELDS = [(ep, f, i) for ep in ("/v1/count", "/v1/derive", "/v1/gen")
               for f, i in (("expr", None), ("inputs", 0), ("inputs", 1), ("assumptions", 0),
                            ("profile", None), ("batch", 0))] + \
              [("/v1/gen", f, i) for f, i in (("name", None), ("prefix", None), ("langs", 0))]
QUERIES = [("/v1/table", {"dim": "3", "product": "gp", "profile": "dorst-dekeninck-2022"}),
           ("/v1/conventions", {"dims": "3", "profile": "klein"}),
           ("/v1/conventions/compare", {"to": "klein", "from": "ganja", "dims": "3"})]


@pytest.fixture(scope="module")
def client():
    pytest.importorskip("fastapi", reason="the serve extra is not installed")
    pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient
    from pgagen.serve.app import ServeConfig, create_app

    with TestClient(create_app(ServeConfig(workers=2, timeout=60, warm=False)),
                    base_url="http://localhost") as c:        # a Host the service serves
        yield c


def refused(r, what) -> None:
    """A 4xx whose body is a one-line error message (it may quote the request: the
    playground shows it as text) and no files."""
    assert r.status_code in (400, 422), (what, r.status_code, r.text[:300])   # not 415/421
    err = r.json()["error"]
    assert err["message"].isprintable() and "files" not in r.json(), (what, err)


def body_with(field: str, index, payload: str) -> dict:
    body = json.loads(json.dumps(GEN))
    if field == "batch":
        body["batch"] = ["P" + payload]
    elif index is None:
        body[field] = body[field] + payload
    else:
        body[field][index] = body[field][index] + payload
    return body


@pytest.mark.parametrize("endpoint,field,index", BODY_FIELDS,
                         ids=[f"{e}:{f}{'' if i is None else f'[{i}]'}" for e, f, i in BODY_FIELDS])
def test_kernel_endpoints_refuse_every_payload(client, endpoint, field, index, tmp_path,
                                               monkeypatch):
    monkeypatch.setenv(CANARY_ENV, str(tmp_path / "canary"))
    keys = {"expr", "dim", "inputs", "assumptions", "profile", "batch"}
    keys |= set(GEN) if endpoint == "/v1/gen" else set()
    for pid, p in PAYLOADS.items():
        body = {k: v for k, v in body_with(field, index, p).items() if k in keys}
        refused(client.post(endpoint, json=body), (endpoint, field, pid))
    assert not (tmp_path / "canary").exists()


def test_the_clean_requests_succeed(client):
    """The battery's base requests are valid: each refusal above is the payload's."""
    for endpoint in ("/v1/count", "/v1/derive"):
        body = {k: GEN[k] for k in ("expr", "dim", "inputs", "assumptions", "profile")}
        assert client.post(endpoint, json={**body, "batch": ["P"]}).status_code == 200
    r = client.post("/v1/gen", json={**GEN, "batch": ["P"]})
    assert r.status_code == 200 and r.json()["verify"]["ok"], r.text[:300]
    assert client.post("/v1/build", json={"spec": BASE_SPEC}).status_code == 200
    for path, params in QUERIES:
        assert client.get(path, params=params).status_code == 200, path


@pytest.mark.parametrize("table,key,index", SPEC_FIELDS,
                         ids=[f"{t}.{k}{'' if i is None else f'[{i}]'}" for t, k, i in SPEC_FIELDS])
def test_build_refuses_every_payload_in_a_spec(client, table, key, index):
    for pid, p in PAYLOADS.items():
        spec = spec_with(table, key, index, p)
        refused(client.post("/v1/build", json={"spec": spec}), (table, key, pid, "json"))
        refused(client.post("/v1/build", json={"spec": toml_text(spec)}), (table, key, pid))


def test_build_refuses_payload_file_names(client):
    for pid, p in PAYLOADS.items():
        refused(client.post("/v1/build", json={"spec": BASE_SPEC, "filename": f"a{p}.toml"}),
                pid)
        refused(client.post("/v1/build", params={"filename": f"a{p}.toml"},
                            content=toml_text(BASE_SPEC).encode(),
                            headers={"Content-Type": "application/toml"}), pid)


@pytest.mark.parametrize("path,params", QUERIES, ids=[q[0] for q in QUERIES])
def test_query_endpoints_refuse_every_payload(client, path, params):
    for key in params:
        for pid, p in PAYLOADS.items():
            refused(client.get(path, params={**params, key: params[key] + p}), (path, key, pid))


# -- the playground: a share URL with payloads runs nothing ---------------------------------

HTML_PAYLOAD = ('"><img src=x onerror="window.pgagenPwned=1">'
                '<script>window.pgagenPwned=1</script>')


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    """(driver, server base URL, canary path): headless Chromium and a real `pgagen serve`
    whose workers have the canary's path in their environment."""
    pytest.importorskip("fastapi", reason="the serve extra is not installed")
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_exe = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if chromium is None or not Path(driver_exe).exists():
        pytest.skip("needs chromium and chromedriver (.ci/install installs them)")
    from pgagen.serve import launch

    canary = tmp_path_factory.mktemp("browser") / "canary"
    old = os.environ.get(CANARY_ENV)
    os.environ[CANARY_ENV] = str(canary)
    proc, base = launch.start("--workers", "2")
    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"):
        opts.add_argument(a)
    opts.binary_location = chromium
    drv = webdriver.Chrome(service=webdriver.ChromeService(driver_exe), options=opts)
    drv.set_page_load_timeout(90)
    yield drv, base, canary
    drv.quit()
    launch.stop(proc)
    if old is None:
        os.environ.pop(CANARY_ENV, None)
    else:
        os.environ[CANARY_ENV] = old


def _settled(drv, states=("ok", "error")) -> str:
    from selenium.webdriver.support.ui import WebDriverWait

    WebDriverWait(drv, 90, poll_frequency=0.1).until(
        lambda d: d.find_element("tag name", "body").get_attribute("data-state") in states)
    return drv.find_element("tag name", "body").get_attribute("data-state")


def _nothing_ran(drv) -> None:
    assert drv.execute_script("return window.pgagenPwned") is None
    assert drv.execute_script("return document.querySelectorAll('img').length") == 0
    assert drv.execute_script("return [...document.scripts].map(s => s.src)") == [
        drv.execute_script("return location.origin") + s
        for s in ("/static/dom.js", "/static/playground.js")]


@pytest.mark.parametrize("params", [
    {"expr": PAYLOADS["python_triple_quotes"] + HTML_PAYLOAD},
    {"expr": "M >> P # " + PAYLOADS["c_block_comment"] + HTML_PAYLOAD},
    {"expr": "M >> P", "in": ["M:motor" + HTML_PAYLOAD, "P:point"],
     "assume": ["M:normalized" + HTML_PAYLOAD], "profile": HTML_PAYLOAD,
     "lang": "c," + HTML_PAYLOAD, "batch": HTML_PAYLOAD, "dim": HTML_PAYLOAD},
], ids=["python", "c", "every_parameter"])
def test_share_url_with_payloads_runs_nothing(browser, params):
    from urllib.parse import urlencode

    drv, base, canary = browser
    drv.get(base + "/?" + urlencode(params, doseq=True))
    state = _settled(drv)
    drv.execute_script("return new Promise(ok => setTimeout(ok, 1500))")   # a verify call
    _nothing_ran(drv)
    assert not canary.exists()
    error = drv.find_element("id", "expr-error")          # the server's message, as text
    assert state == "error" and error.is_displayed() and error.text.strip()
    assert not error.find_elements("css selector", "img, script")


def test_highlighted_code_is_rebuilt_as_spans_and_text(browser):
    drv, base, canary = browser
    drv.get(base + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point&lang=c,python")
    assert _settled(drv) == "ok"
    tags = drv.execute_script(
        "return [...new Set([...document.querySelectorAll('#code pre.hl code *')]"
        ".map(e => e.tagName))]")
    assert tags == ["SPAN"]
    c = drv.find_element("css selector", 'article.panel[data-lang="c"] pre').text
    assert "kernel = M >> P" in c and "static inline" in c
    shown, sent = drv.execute_script(
        "return (async () => { const d = await (await fetch('/v1/gen', {method: 'POST', "
        "headers: {'Content-Type': 'application/json'}, body: JSON.stringify(request())}))"
        ".json(); return [document.querySelector('article.panel[data-lang=\"c\"] code')"
        ".textContent, d.files[d.primary.c]]; })()")
    assert shown == sent                              # every character of the file, as text
    # the rebuild itself, on HTML a server must never send: text and spans come through
    built = drv.execute_script(
        "const c = highlighted(arguments[0], 'plain'); document.body.append(c);"
        "return new Promise(ok => setTimeout(() => ok([c.textContent, c.innerHTML]), 500));",
        '<span class="k" onclick="x()">int</span>' + HTML_PAYLOAD + "<b>x</b>")
    assert built == ['int">window.pgagenPwned=1x',        # a script's text stays text
                     '<span class="k">int</span>"&gt;window.pgagenPwned=1x']
    _nothing_ran(drv)


# -- the rules themselves, on any text ------------------------------------------------------

def test_every_rule_is_keyed_by_a_target():
    assert set(escape.RULES) == {"c_comment", "c_string", "rust_comment", "rust_string",
                                 "python_string", "toml_string", "cmake_comment",
                                 "markdown_code", "markdown_text", "json_string"}

_texts = st.text(alphabet=st.sampled_from(
    list("*/\\?\"'`|<>&#[]{}$=\n\r\t\x00 aZ9") + ["\u202e", "\u2028", "\ufeff", "＃", "\ud800",
                                                 "М"]), max_size=30) | st.text(max_size=30)


@settings(max_examples=300, deadline=None)
@given(_texts)
def test_no_rule_lets_text_end_its_comment_or_string(text):
    line = escape.inert(text)
    assert len(line) == len(text) and not [c for c in line if unicodedata.category(c)[0] == "C"
                                           or unicodedata.category(c) in ("Zl", "Zp")]
    for syntax in ("c_comment", "rust_comment"):       # a comment with nothing after it
        nested = syntax == "rust_comment"
        assert c_code(f"/* {escape.escape_for(text, syntax)} */x", nested) == "x"
        assert c_code(f"// {escape.escape_for(text, syntax)}\nx", nested) == "x"
    py = escape.escape_for(text, "python_string")
    assert ast.literal_eval(f'"""{py}"""') == line == ast.literal_eval(f'"""{py}\\n"""')[:-1]
    assert tomllib.loads(f'a = "{escape.escape_for(text, "toml_string")}"  # {py}')["a"] == line
    assert json.loads(escape.escape_for(text, "json_string")) == line
    cell = escape.escape_for(text, "markdown_code")
    assert cell.count("`") == 2 and "|" not in cell.replace("\\|", "")
    prose = escape.escape_for(text, "markdown_text")
    assert "<" not in prose and "`" not in prose and "|" not in prose.replace("\\|", "")
    assert not re.search(r"&(?!amp;|lt;)[A-Za-z#]", prose)   # only the rule's entities
    assert not re.search(r"\[\[|\]\]|\$\{|\[=", escape.escape_for(text, "cmake_comment"))
