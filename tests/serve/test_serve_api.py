"""The HTTP API in-process (FastAPI's TestClient, real worker processes): every endpoint
against the command line's output and the guided tour, errors, budgets, limits, the cache
(docs/design.md §9)."""

from __future__ import annotations

import io
import json
import re
import threading
import time
import zipfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")

import warnings  # noqa: E402

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient  # noqa: E402

from pgagen.cli import main  # noqa: E402
from pgagen.serve.app import ServeConfig, create_app  # noqa: E402
from pgagen.serve.cache import Cache, cache_key  # noqa: E402
from pgagen.serve.jobs import Reply, zip_bytes  # noqa: E402
from pgagen.serve.pool import QueueFull, WorkerPool  # noqa: E402

from helpers import PAPER_DATA as DATA  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
#: the test client's base URL: a loopback name, which the Host allow-list serves by default
LOCAL = "http://localhost"
MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}
MP_ARGS = ["M >> P", "--dim", "3", "--in", "M:motor", "--in", "P:point",
           "--assume", "M:normalized", "--assume", "P:unit"]
#: a derivation that cannot finish quickly: three general 7D multivectors (128 blades each);
#: the size budget (--max-terms) refuses it early, so the tests of the kill path turn it off
BLOWUP = {"expr": "A * B * C", "dim": 7,
          "inputs": ["A:multivector", "B:multivector", "C:multivector"]}
SMALL_SPEC = """\
[library]
name = "mini"
dim = 3
langs = ["c", "python"]
out = "/tmp/pgagen-serve-must-not-exist"

[[kernel]]
name = "motor_point"
expr = "M >> P"
in = ["M:motor", "P:point"]
assume = ["M:normalized", "P:unit"]

[[kernel]]
name = "join_points"
expr = "a & b"
in = ["a:point", "b:point"]
"""


@pytest.fixture(scope="module")
def client():
    app = create_app(ServeConfig(workers=2, timeout=60, max_queue=32, max_body_kb=64))
    with TestClient(app, base_url=LOCAL) as c:
        yield c


def cli_json(capsys, *args) -> object:
    assert main(list(args)) == 0
    return json.loads(capsys.readouterr().out)


def cli_error(capsys, *args) -> str:
    assert main(list(args)) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("pgagen: error: ")
    return err[len("pgagen: error: "):]


# -- kernels ----------------------------------------------------------------------------------

def test_count_is_the_published_anchor_and_the_cli_output(client, capsys):
    r = client.post("/v1/count", json=MP)
    assert r.status_code == 200, r.text
    body = r.json()
    # docs/design.md §6: a normalized motor on a unit point, 21 mul / 18 add
    assert (body["optimized"]["mul"], body["optimized"]["add"]) == (21, 18)
    assert body == cli_json(capsys, "count", *MP_ARGS, "--format", "json")


@pytest.mark.parametrize("req, anchor", [
    ({"expr": "a * b", "dim": 3, "inputs": ["a:multivector", "b:multivector"]}, (192, 176)),
    ({"expr": "A * B", "dim": 3, "inputs": ["A:motor", "B:motor"]}, (48, 40)),
])
def test_count_anchors(client, req, anchor):
    ops = client.post("/v1/count", json=req).json()["optimized"]
    assert (ops["mul"], ops["add"]) == anchor


def test_count_batch_matches_cli(client, capsys):
    r = client.post("/v1/count", json={**MP, "batch": True})
    body = r.json()
    assert set(body) == {"naive", "optimized", "setup", "per_element"}
    assert body == cli_json(capsys, "count", *MP_ARGS, "--batch", "--format", "json")
    named = client.post("/v1/count", json={**MP, "batch": ["P"]}).json()
    assert named == body


def test_derive_is_the_cli_program(client, capsys):
    r = client.post("/v1/derive", json=MP)
    assert r.status_code == 200
    body = r.json()
    assert main(["derive", *MP_ARGS]) == 0
    assert body["program"] == capsys.readouterr().out.rstrip("\n").split("\n")
    assert body["output"] == {"kind": "point", "blades": ["e123", "e032", "e013", "e021"]}
    assert body["counts"]["optimized"]["mul"] == 21


def test_gen_files_are_the_cli_files(client, tmp_path, capsys):
    r = client.post("/v1/gen", json=MP)
    assert r.status_code == 200
    body = r.json()
    out = tmp_path / "k"
    assert main(["gen", *MP_ARGS, "--out", str(out)]) == 0
    capsys.readouterr()
    disk = {p.name: p.read_text(encoding="utf-8") for p in out.iterdir()}
    assert body["files"] == disk
    assert body["manifest"] == json.loads(disk["manifest.json"])
    assert body["primary"]["c"] == "pga3d.h" and body["primary"]["python"] == "pga3d.py"
    assert "pga3d_kernel(" in body["files"]["pga3d.h"]
    assert body["verify"] is None and "highlighted" not in body


def test_gen_verify_and_highlight(client):
    r = client.post("/v1/gen", json={**MP, "langs": ["c", "python"], "verify": True,
                                     "highlight": True, "name": "motor_point"})
    assert r.status_code == 200, r.text
    body = r.json()
    v = body["verify"]
    assert v["ok"] and v["failed"] == 0
    assert {row["lang"] for row in v["rows"]} == {"c", "python"}
    assert all(row["kernel"].startswith("motor_point") for row in v["rows"])
    html = body["highlighted"]["pga3d.h"]
    assert "<span" in html and "pga3d_motor_point" in html
    # escaped: the expression's '>>' in the C comment is not raw HTML
    assert "M &gt;&gt; P" in html and "M >> P" not in html


def test_gen_float_rust_prefix(client):
    body = client.post("/v1/gen", json={**MP, "langs": ["rust"], "scalar": "float",
                                        "prefix": "mylib"}).json()
    assert set(body["files"]) == {"mylib.rs", "KERNELS.md", "manifest.json"}
    assert "f32" in body["files"]["mylib.rs"] and "f64" not in body["files"]["mylib.rs"]


# -- errors: the CLI's one-line messages, with the column --------------------------------------

@pytest.mark.parametrize("change, argv, column", [
    ({"expr": "M >> (P"}, ["M >> (P"], 6),
    ({"expr": "M >> Q"}, ["M >> Q"], 6),
    ({"expr": "M.x >> P"}, ["M.x >> P"], 1),
])
def test_bad_expression(client, capsys, change, argv, column):
    r = client.post("/v1/count", json={**MP, **change})
    assert r.status_code == 400
    err = r.json()["error"]
    assert err["code"] == "bad_expression"
    assert err["column"] == column
    cli = cli_error(capsys, "count", *argv, *MP_ARGS[1:])
    assert err["message"] == cli
    assert f"(at column {column})" in cli


@pytest.mark.parametrize("change, args", [
    ({"inputs": ["M:motorr", "P:point"]}, ["--in", "M:motorr", "--in", "P:point"]),
    ({"assumptions": ["M:tiny"]}, ["--in", "M:motor", "--in", "P:point", "--assume", "M:tiny"]),
    ({"dim": 9}, None),
])
def test_bad_request_messages_match_cli(client, capsys, change, args):
    req = {**MP, **change}
    r = client.post("/v1/count", json=req)
    assert r.status_code == 400
    err = r.json()["error"]
    assert err["code"] == "bad_request" and err["column"] is None
    argv = ["count", req["expr"], "--dim", str(req["dim"])]
    argv += args if args is not None else MP_ARGS[3:]
    assert err["message"] == cli_error(capsys, *argv)


def test_invalid_json_shapes(client):
    for body in ({"expr": "M >> P"}, {**MP, "dim": "three"}, {**MP, "surprise": 1},
                 {**MP, "inputs": "M:motor"}):
        r = client.post("/v1/count", json=body)
        assert r.status_code == 400, body
        err = r.json()["error"]
        assert err["code"] == "invalid_request" and err["message"]
    r = client.post("/v1/count", content=b"{not json", headers={"content-type":
                                                                  "application/json"})
    assert r.status_code == 400 and r.json()["error"]["code"] == "invalid_request"
    assert client.get("/v1/nothing").json()["error"]["code"] == "not_found"
    assert client.get("/v1/count").status_code == 405


def test_body_size_limit(client):
    big = {**MP, "expr": "M >> P" + " " * 70_000}
    r = client.post("/v1/count", json=big)
    assert r.status_code == 413 and r.json()["error"]["code"] == "too_large"

    def chunks():                                  # no Content-Length: counted as it streams
        for _ in range(80):
            yield b" " * 1024

    r = client.post("/v1/count", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413


def test_expression_length_limit(client):
    r = client.post("/v1/count", json={**MP, "expr": "M >> P" + " + P" * 1200})
    assert r.status_code == 400 and "expr" in r.json()["error"]["message"]


# -- build ------------------------------------------------------------------------------------

def _unzip(data: bytes) -> dict[str, str]:
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        return {n: z.read(n).decode("utf-8") for n in z.namelist()}


def test_build_is_pgagen_build(client, tmp_path, capsys):
    spec = tmp_path / "mini.toml"
    spec.write_text(SMALL_SPEC)
    assert main(["build", str(spec), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    capsys.readouterr()
    disk = {p.name: p.read_text(encoding="utf-8") for p in (tmp_path / "out").iterdir()}
    r = client.post("/v1/build", json={"spec": SMALL_SPEC, "filename": "mini.toml"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "application/zip"
    assert r.headers["x-pgagen-kernels"] == "2"
    assert _unzip(r.content) == disk
    # the raw TOML body and the JSON tables give the same bytes
    raw = client.post("/v1/build?filename=mini.toml", content=SMALL_SPEC.encode(),
                      headers={"content-type": "application/toml"})
    import tomllib

    tables = client.post("/v1/build", json={"spec": tomllib.loads(SMALL_SPEC),
                                            "filename": "mini.toml"})
    assert raw.content == r.content == tables.content
    assert r.content == zip_bytes(disk)           # deterministic zip of those files
    assert not Path("/tmp/pgagen-serve-must-not-exist").exists()


def test_build_standard_2d_library_matches_generated(client):
    spec = (ROOT / "generated" / "pga2d.toml").read_text(encoding="utf-8")
    r = client.post("/v1/build", json={"spec": spec, "filename": "pga2d.toml"})
    assert r.status_code == 200, r.text[:300]
    committed = {p.name: p.read_text(encoding="utf-8")
                 for p in (ROOT / "generated" / "pga2d").iterdir() if p.is_file()}
    assert _unzip(r.content) == committed


def test_build_malformed_json():
    app = create_app(ServeConfig(workers=1, warm=False))
    with TestClient(app, base_url=LOCAL) as c:
        r = c.post("/v1/build", json={"filename": "x.toml"})
        assert r.status_code == 400
        assert r.json()["error"]["message"] == "spec: Field required"
        r = c.post("/v1/build", content=b"{", headers={"content-type": "application/json"})
        assert r.status_code == 400 and r.json()["error"]["code"] == "invalid_request"
        r = c.post("/v1/build", content=b"\xff\xfe", headers={"content-type":
                                                               "application/toml"})
        assert r.json()["error"]["message"] == "the spec is not UTF-8 text"


@pytest.mark.parametrize("body, fragment", [
    ({"spec": "[library]\nname = 'x'\n", "filename": "x.toml"}, "missing key 'dim'"),
    ({"spec": "[library\n", "filename": "x.toml"}, "x.toml"),
    ({"spec": SMALL_SPEC, "filename": "../../etc/passwd"}, "bad spec file name"),
    ({"spec": {"library": {"name": "x", "dim": 3}, "kernel": [{"name": "k"}]}},
     "missing key 'expr'"),
])
def test_build_errors(client, body, fragment):
    r = client.post("/v1/build", json=body)
    assert r.status_code == 400
    err = r.json()["error"]
    assert err["code"] == "bad_spec" and fragment in err["message"]


# -- tables and conventions -------------------------------------------------------------------

def test_table_is_paper_figure1(client, capsys):
    t = client.get("/v1/table", params={"dim": 3}).json()
    paper = json.loads((DATA / "paper_figure1_cayley3d.json").read_text())["table"]
    idx = {b: i for i, b in enumerate(t["basis"])}
    for k, v in paper.items():
        a, b = k.split("*")
        assert t["rows"][idx[a]][idx[b]] == v, k
    assert t == cli_json(capsys, "table", "--dim", "3", "--format", "json")
    j = client.get("/v1/table", params={"dim": 2, "product": "join"}).json()
    assert j == cli_json(capsys, "table", "--dim", "2", "--product", "join", "--format", "json")
    bad = client.get("/v1/table", params={"dim": 3, "product": "nope"})
    assert bad.status_code == 400 and "unknown product" in bad.json()["error"]["message"]


def test_conventions_report_and_compare_match_cli(client, capsys):
    r = client.get("/v1/conventions", params={"dims": "3", "profile": "dorst-dekeninck-2022"})
    assert r.status_code == 200
    rep = r.json()
    assert rep == cli_json(capsys, "conventions", "--dims", "3", "--profile",
                           "dorst-dekeninck-2022", "--format", "json")
    assert rep["failed"] == 0
    c = client.get("/v1/conventions/compare", params={"from": "dorst-dekeninck-2022",
                                                      "to": "lexicographic", "dims": "3"})
    assert c.status_code == 200
    body = c.json()
    assert body == cli_json(capsys, "conventions", "--compare", "dorst-dekeninck-2022",
                            "lexicographic", "--dims", "3", "--format", "json")
    # lexicographic names e023 = -e032 (docs/design.md §3): the point's e032 maps with a sign
    assert ["e032", "-e023"] in body[0]["kinds"]["point"]
    bad = client.get("/v1/conventions/compare", params={"to": "nope"})
    assert bad.status_code == 400 and "unknown profile 'nope'" in bad.json()["error"]["message"]


# -- service endpoints, the page --------------------------------------------------------------

def test_health_version_options_openapi(client):
    h = client.get("/v1/health").json()
    assert h["status"] == "ok" and h["pool"]["workers"] == 2
    v = client.get("/v1/version").json()
    from pgagen import __version__

    assert v["pgagen"] == __version__ and v["engine"].startswith(__version__)
    o = client.get("/v1/options").json()
    assert "motor" in o["kinds"]["3"] and o["default_profile"] in o["profiles"]
    spec = client.get("/v1/openapi.json").json()
    for path in ("/v1/count", "/v1/derive", "/v1/gen", "/v1/build", "/v1/table",
                 "/v1/conventions", "/v1/conventions/compare", "/v1/health", "/v1/version"):
        assert path in spec["paths"], path
    assert client.get("/docs").status_code == 404     # FastAPI's CDN page is off


@pytest.mark.parametrize("path, script", [("/", "/static/playground.js"),
                                          ("/v1/docs", "/static/api.js")])
def test_pages_and_assets_need_no_network(client, path, script):
    page = client.get(path)
    assert page.status_code == 200 and "text/html" in page.headers["content-type"]
    assets = re.findall(r'(?:src|href)="([^"]+)"', page.text)
    assert script in assets and "/static/playground.css" in assets
    for text in [page.text] + [client.get(a).text for a in assets if a.startswith("/static")]:
        assert not re.search(r"(https?:)?//[a-z0-9.-]+\.[a-z]{2,}/", text), "external URL"
    css = client.get("/static/pygments.css")
    assert css.status_code == 200 and ".hl .k" in css.text


# -- the cache --------------------------------------------------------------------------------

def test_cache_hit_is_the_same_reply(client):
    req = {**MP, "expr": "M >> P  "}                  # a key no other test uses
    first = client.post("/v1/derive", json=req)
    second = client.post("/v1/derive", json=req)
    assert first.headers["x-cache"] == "miss" and second.headers["x-cache"] == "hit"
    assert first.content == second.content
    assert "app;dur=" in second.headers["server-timing"]
    # the budget is not part of the key
    third = client.post("/v1/derive", json={**req, "timeout": 30})
    assert third.headers["x-cache"] == "hit"


def test_cache_bounds_and_disk(tmp_path):
    r = Reply(200, "application/json", b"x" * 1000, {"X-A": "1"})
    c = Cache(max_bytes=3000, disk_dir=tmp_path, disk_max_bytes=10_000)
    keys = [cache_key("count", {"i": i}) for i in range(12)]
    for k in keys:
        c.put(k, r)
    assert c.status()["entries"] == 2                  # 2 x (1000 + 256) <= 3000 bytes
    files = list(tmp_path.glob("*.reply"))
    assert 0 < len(files) <= 10 and sum(f.stat().st_size for f in files) <= 10_000
    survivor = keys[-1]
    fresh = Cache(max_bytes=3000, disk_dir=tmp_path)  # another instance, same folder
    assert fresh.get(survivor) == r
    assert fresh.get(cache_key("count", {"i": "never"})) is None
    assert cache_key("count", {"a": 1, "b": 2}) == cache_key("count", {"b": 2, "a": 1})
    assert cache_key("count", {"a": 1}) != cache_key("derive", {"a": 1})


# -- budgets: a blow-up is killed, replaced, and blocks nobody ----------------------------------

def test_blowup_returns_422_and_others_go_on(tmp_path):
    app = create_app(ServeConfig(workers=2, timeout=6, max_terms=None))   # no size budget
    with TestClient(app, base_url=LOCAL) as c:
        result = {}

        def blow():
            result["blowup"] = c.post("/v1/count", json=BLOWUP)

        t = threading.Thread(target=blow)
        t.start()
        time.sleep(0.5)
        cheap = c.post("/v1/count", json={"expr": "a ^ b", "dim": 3,
                                          "inputs": ["a:plane", "b:plane"]})
        in_flight = "blowup" not in result    # answered while the blow-up still held a worker
        t.join(120)
        assert cheap.status_code == 200 and cheap.json()["optimized"]["mul"] > 0
        assert in_flight                              # it did not wait for the blow-up
        r = result["blowup"]
        assert r.status_code == 422
        err = r.json()["error"]
        assert err["code"] == "budget" and "budget" in err["message"]
        assert c.post("/v1/count", json=BLOWUP).headers["x-cache"] == "miss"  # not cached
        h = c.get("/v1/health").json()["pool"]
        assert h["restarts"] >= 1
        for _ in range(200):                           # the replacement comes up
            if c.get("/v1/health").json()["pool"]["alive"] >= 2:
                break
            time.sleep(0.2)
        assert c.get("/v1/health").json()["pool"]["alive"] >= 2
        assert c.post("/v1/count", json=MP).json()["optimized"]["mul"] == 21


def test_size_budget_is_the_clis(client, capsys):
    """Under the CLI's expression-size budget the blow-up stops early, with its message."""
    r = client.post("/v1/count", json=BLOWUP)
    assert r.status_code == 422
    err = r.json()["error"]
    assert err["code"] == "budget" and "expression-size budget exceeded" in err["message"]
    argv = ["count", BLOWUP["expr"], "--dim", "7"] + [a for i in BLOWUP["inputs"]
                                                      for a in ("--in", i)]
    assert err["message"] == cli_error(capsys, *argv)


def test_memory_budget():
    pool = WorkerPool(workers=1, timeout=120, memory_mb=600, warm=False)
    pool.start()
    try:
        r = pool.submit("count", {**BLOWUP, "assumptions": [], "profile":
                                  "dorst-dekeninck-2022", "batch": None}).result(180)
        assert r.status == 422
        assert json.loads(r.body)["error"]["message"].endswith("memory budget of 600 MiB")
        ok = pool.submit("count", {**MP, "profile": "dorst-dekeninck-2022",
                                   "batch": None}).result(120)
        assert ok.status == 200 and json.loads(ok.body)["optimized"]["mul"] == 21
    finally:
        pool.close()


def test_queue_bound():
    pool = WorkerPool(workers=1, timeout=3, max_queue=1, warm=False)
    pool.start()
    try:
        req = {**BLOWUP, "assumptions": [], "profile": "dorst-dekeninck-2022", "batch": None}
        running = pool.submit("count", req)
        for _ in range(100):                           # wait until the worker took it
            if pool.queue.qsize() == 0:
                break
            time.sleep(0.05)
        waiting = pool.submit("count", {**MP, "profile": "dorst-dekeninck-2022",
                                        "batch": None})
        with pytest.raises(QueueFull):
            pool.submit("count", req)
        assert running.result(60).status == 422
        assert waiting.result(60).status == 200
    finally:
        pool.close()


def test_docs_have_a_curl_example_for_every_endpoint(client):
    text = "\n".join(p.read_text(encoding="utf-8") for p in
                     [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))])
    curls = [line for line in text.splitlines() if line.strip().startswith("curl ")]
    paths = {r.path for r in client.app.routes if getattr(r, "path", "").startswith("/v1/")}
    assert len(paths) >= 11
    for path in paths:
        assert any(f"$B{path}" in c and (f"$B{path}/" not in c) for c in curls) or any(
            f"$B{path}?" in c for c in curls), f"no curl example for {path}"
    assert (ROOT / "docs" / "playground.png").stat().st_size > 50_000


def test_cli_serve_is_lazy_and_checks_its_options(capsys):
    import subprocess
    import sys

    code = ("import sys, pgagen.cli as c; c.build_parser().parse_args(['serve']); "
            "print(sorted(m for m in ('fastapi', 'uvicorn', 'pygments') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"                 # the CLI does not pay for the service
    assert main(["serve", "--workers", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["pgagen: error: --workers and --timeout must be positive, --queue at least 0"]


def test_every_emitted_language_gets_a_panel(client):
    body = client.post("/v1/gen", json=MP).json()
    suffixes = {".h": "c", ".hpp": "cpp", ".rs": "rust", ".glsl": "glsl", ".py": "python"}
    want = {lang for name in body["files"] for s, lang in suffixes.items() if name.endswith(s)}
    assert set(body["primary"]) == want and {"c", "rust", "glsl", "python"} <= want
    assert body["primary"]["glsl"] == "pga3d.glsl"      # the 430 one, not the ES variant


def test_output_names_never_leave_their_folder(client):
    r = client.post("/v1/gen", json={**MP, "prefix": "../../tmp/evil", "verify": True})
    assert r.status_code == 400                    # refused by the identifier rule
    assert "'../../tmp/evil' is not an identifier" in r.json()["error"]["message"]
    assert not Path("/tmp/evil.h").exists()
    spec = SMALL_SPEC.replace('name = "mini"', 'name = "../up"')
    r = client.post("/v1/build", json={"spec": spec, "filename": "mini.toml"})
    assert r.status_code == 400 and "not an identifier" in r.json()["error"]["message"]
    # and whatever a name rule lets through, no file name may hold a folder
    from pgagen.serve.jobs import plain_names

    with pytest.raises(ValueError, match="refusing output file name"):
        plain_names({"ok.h": "", "../x.h": ""})


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(alphabet="MP()~-+*^&|/>. 0123456789ex_,", max_size=24))
def test_any_expression_text_answers_cleanly(client, expr):
    """Whatever the text, the reply is a result or a one-line error with a valid column."""
    r = client.post("/v1/count", json={**MP, "expr": expr, "timeout": 10})
    assert r.status_code in (200, 400, 422), r.text
    if r.status_code != 200:
        err = r.json()["error"]
        assert set(err) == {"code", "message", "column"} and "\n" not in err["message"]
        assert err["column"] is None or 1 <= err["column"] <= max(1, len(expr) + 1)


def test_spare_worker_serves_while_every_worker_runs_a_blowup():
    # the blow-up runs its 10 s (3 GiB last longer), long after the spare has served
    pool = WorkerPool(workers=1, timeout=10, memory_mb=3072, max_workers=2, warm=False)
    pool.start()
    try:
        req = {**BLOWUP, "assumptions": [], "profile": "dorst-dekeninck-2022", "batch": None}
        blowup = pool.submit("count", req)
        time.sleep(0.5)
        cheap = pool.submit("count", {**MP, "profile": "dorst-dekeninck-2022", "batch": None})
        r = cheap.result(120)
        assert r.status == 200 and json.loads(r.body)["optimized"]["mul"] == 21
        assert not blowup.done()                       # served beside it, not after it
        assert pool.status()["spares_started"] == 1 and pool.status()["max_workers"] == 2
        assert blowup.result(120).status == 422
    finally:
        pool.close()
