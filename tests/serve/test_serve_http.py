"""The service against hostile HTTP clients (docs/design.md §9): the Host allow-list, JSON-only
POST bodies, the security headers and the page policy they state, the read deadline of stalled
connections on a live server, and request values refused with one-line 400s before any work."""

from __future__ import annotations

import json
import re
import socket
import time
import urllib.request
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")

import warnings  # noqa: E402

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient  # noqa: E402

from pgagen.cli import build_parser, main  # noqa: E402
from pgagen.serve import launch  # noqa: E402
from pgagen.serve.app import ServeConfig, create_app  # noqa: E402
from pgagen.serve.guard import (CONTENT_SECURITY_POLICY, LOOPBACK_HOSTS, host_name,  # noqa: E402
                                served_hosts)

STATIC = Path(__file__).resolve().parents[2] / "pgagen" / "serve" / "static"
MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}
GENERAL_PRODUCT = {"expr": "A * B", "inputs": ["A:multivector", "B:multivector"]}
SECURITY = {"x-frame-options": "DENY", "x-content-type-options": "nosniff",
            "referrer-policy": "no-referrer"}


@pytest.fixture(scope="module")
def client():
    app = create_app(ServeConfig(workers=1, timeout=60, warm=False, max_body_kb=16,
                                 allow_hosts=LOOPBACK_HOSTS + ("pga.example",)))
    with TestClient(app, base_url="http://localhost") as c:
        yield c


def post(client, path: str, body, ctype: str = "application/json", **kw):
    """POST raw JSON text (json.dumps keeps a lone surrogate as the escape \\ud800)."""
    data = body if isinstance(body, (bytes, str)) else json.dumps(body)
    return client.post(path, content=data, headers={"content-type": ctype, **kw})


def before_any_work(r) -> None:
    """Answered by the app itself: no cache lookup, no job (those set X-Cache)."""
    assert "x-cache" not in r.headers, r.headers


def one_line_error(r, status: int) -> str:
    assert r.status_code == status, r.text
    msg = r.json()["error"]["message"]
    assert msg and "\n" not in msg and "Traceback" not in msg
    return msg


# -- Host allow-list ---------------------------------------------------------------------------

@pytest.mark.parametrize("header, name", [
    ("localhost", "localhost"), ("LocalHost:8000", "localhost"), ("127.0.0.1:1", "127.0.0.1"),
    ("[::1]:8000", "::1"), ("[::1]", "::1"), ("evil.example:80", "evil.example"),
    ("::1", "::1"), ("a:b", "a:b")])
def test_host_name_drops_the_port(header, name):
    assert host_name(header) == name


@pytest.mark.parametrize("host", ["localhost", "localhost:8000", "127.0.0.1:4711", "[::1]:8000",
                                  "pga.example", "PGA.example:443"])
def test_loopback_and_allowed_hosts_are_served(client, host):
    r = client.get("/v1/version", headers={"host": host})
    assert r.status_code == 200 and r.json()["api"] == "v1"


@pytest.mark.parametrize("host", ["evil.example", "localhost.evil.example", "127.0.0.2",
                                  "localhost.", "pga.example.evil", ""])
@pytest.mark.parametrize("method, path", [("GET", "/v1/version"), ("GET", "/"),
                                          ("POST", "/v1/count")])
def test_foreign_host_is_refused_before_the_app(client, host, method, path):
    """DNS rebinding: a page of evil.example whose name now resolves to 127.0.0.1."""
    r = client.request(method, path, headers={"host": host, "content-type": "application/json"},
                       content=json.dumps(MP) if method == "POST" else None)
    msg = one_line_error(r, 421)
    assert r.json()["error"]["code"] == "bad_host"
    assert (host.split(":")[0] in msg) if host else "no Host" in msg


def test_host_in_the_message_is_shown_as_ascii(client):
    r = client.get("/v1/version", headers={"host": "\u00e9vil.example".encode("latin-1") + b"x" * 200})
    msg = one_line_error(r, 421)
    assert msg.isascii() and len(msg) < 260


def test_served_hosts_of_the_command_line():
    assert served_hosts("127.0.0.1", []) == LOOPBACK_HOSTS
    assert served_hosts("0.0.0.0", ["pga.lan"]) == LOOPBACK_HOSTS + ("pga.lan",)
    assert served_hosts("10.1.2.3", ["a", "b"]) == LOOPBACK_HOSTS + ("10.1.2.3", "a", "b")
    args = build_parser().parse_args(["serve", "--allow-host", "a", "--allow-host", "b",
                                      "--read-timeout", "2.5", "--keep-alive", "1"])
    assert (args.allow_host, args.read_timeout, args.keep_alive) == (["a", "b"], 2.5, 1.0)


@pytest.mark.parametrize("flag", ["--read-timeout", "--keep-alive"])
def test_serve_timeouts_must_be_positive(capsys, flag):
    assert main(["serve", flag, "0"]) == 2
    assert "expected a positive number" in capsys.readouterr().err


def test_serve_refuses_a_negative_connection_limit(capsys):
    assert main(["serve", "--max-connections", "-1"]) == 2
    assert capsys.readouterr().err.strip() == \
        "pgagen: error: --max-connections must be at least 0 (0: no limit)"


def test_any_host_entry_serves_every_host():
    app = create_app(ServeConfig(workers=1, warm=False, allow_hosts=("*",)))
    with TestClient(app, base_url="http://pga.internal") as c:
        assert c.get("/v1/version").status_code == 200


# -- POST media types --------------------------------------------------------------------------

@pytest.mark.parametrize("ctype", ["text/plain", "application/x-www-form-urlencoded",
                                   "multipart/form-data; boundary=x", "", "application/jsonx",
                                   "text/json", "application/toml"])
@pytest.mark.parametrize("path", ["/v1/count", "/v1/derive", "/v1/gen"])
def test_post_body_must_be_json(client, path, ctype):
    """The types a cross-site form or fetch sends without a preflight are refused."""
    msg = one_line_error(post(client, path, MP, ctype), 415)
    assert "application/json" in msg


@pytest.mark.parametrize("ctype", ["text/plain", "application/x-www-form-urlencoded", ""])
def test_build_takes_json_or_toml_only(client, ctype):
    spec = '[library]\nname = "x"\ndim = 3\n'
    msg = one_line_error(post(client, "/v1/build", spec, ctype), 415)
    assert "application/json or application/toml" in msg


@pytest.mark.parametrize("ctype", ["application/json", "application/json; charset=utf-8",
                                   "Application/JSON;charset=UTF-8"])
def test_json_with_parameters_is_accepted(client, ctype):
    r = post(client, "/v1/count", MP, ctype)
    assert r.status_code == 200
    assert r.json()["optimized"]["mul"] > 0


# -- security headers --------------------------------------------------------------------------

def _inline_handlers(html: str) -> list[str]:
    return re.findall(r'\son[a-z]+="([^"]*)"', html)


def test_page_policy_allows_only_the_packages_scripts():
    """The pages run only the package's scripts: no inline <script>, no style attribute, no
    inline event handler, and the policy allows scripts from this server alone."""
    pages = sorted(STATIC.glob("*.html"))
    assert pages
    for page in pages:
        html = page.read_text(encoding="utf-8")
        assert not re.search(r"<script(?![^>]*\bsrc=)[^>]*>", html), page.name
        assert " style=" not in html, page.name
        assert not _inline_handlers(html), page.name
    directives = dict(d.strip().split(" ", 1) for d in CONTENT_SECURITY_POLICY.split(";"))
    assert directives["default-src"] == "'self'"
    assert directives["script-src"] == "'self'"
    assert directives["frame-ancestors"] == "'none'"
    assert "'unsafe-inline'" not in CONTENT_SECURITY_POLICY
    assert "http" not in CONTENT_SECURITY_POLICY          # no outside origin anywhere


def _security_headers_of(r) -> None:
    for k, v in SECURITY.items():
        assert r.headers.get(k) == v, (r.request.url, k)
    assert r.headers.get("content-security-policy") == CONTENT_SECURITY_POLICY


@pytest.mark.parametrize("method, path, body, host, status", [
    ("GET", "/", None, None, 200), ("GET", "/v1/docs", None, None, 200),
    ("GET", "/static/playground.js", None, None, 200), ("GET", "/v1/openapi.json", None, None, 200),
    ("GET", "/static/pygments.css", None, None, 200), ("GET", "/nowhere", None, None, 404),
    ("POST", "/v1/count", "{", None, 400), ("POST", "/v1/count", "x" * 20000, None, 413),
    ("GET", "/v1/version", None, "evil.example", 421)])
def test_security_headers_on_every_response(client, method, path, body, host, status):
    headers = {"content-type": "application/json", **({"host": host} if host else {})}
    r = client.request(method, path, content=body, headers=headers)
    assert r.status_code == status
    _security_headers_of(r)


def test_security_headers_on_a_415_and_a_worker_reply(client):
    _security_headers_of(post(client, "/v1/count", MP, "text/plain"))
    r = post(client, "/v1/count", MP)
    assert r.status_code == 200
    _security_headers_of(r)


# -- request values refused before any work ----------------------------------------------------

SURROGATE = "\ud800"


@pytest.mark.parametrize("path, field, value", [
    ("/v1/count", "inputs", ["M:motor" + SURROGATE, "P:point"]),
    ("/v1/count", "assumptions", ["M:normalized" + SURROGATE]),
    ("/v1/count", "profile", SURROGATE),
    ("/v1/count", "batch", [SURROGATE]),
    ("/v1/count", "expr", "M >> P" + SURROGATE),
    ("/v1/derive", "inputs", ["\udc80:motor"]),
    ("/v1/gen", "langs", ["c" + SURROGATE]),
    ("/v1/gen", "name", "k" + SURROGATE),
    ("/v1/gen", "prefix", SURROGATE),
    ("/v1/count", "x" + SURROGATE, 1)])
def test_lone_surrogates_are_400(client, path, field, value):
    r = post(client, path, dict(MP, **{field: value}))
    msg = one_line_error(r, 400)
    before_any_work(r)
    assert "lone surrogate U+D" in msg
    assert msg.encode("utf-8")                 # the message itself is text


@pytest.mark.parametrize("spec", [
    {"library": {"name": "x" + SURROGATE, "dim": 3}},
    {"library": {"name": "x", "dim": 3}, "kernel": [{"name": "k", "expr": "a",
                                                     "in": ["a:point" + SURROGATE]}]},
    '[library]\nname = "x' + SURROGATE + '"\ndim = 3\n'])
def test_lone_surrogates_in_a_spec_are_400(client, spec):
    msg = one_line_error(post(client, "/v1/build", {"spec": spec}), 400)
    assert "lone surrogate" in msg


DEEP = 2000                  # levels: past the recursion limit, within the 16 KiB body limit


@pytest.mark.parametrize("path, body, ctype, fragment", [
    ("/v1/count", "[" * DEEP, "application/json", "error parsing the body"),
    ("/v1/build", "[" * DEEP, "application/json", "nested too deeply"),
    ("/v1/build", '{"spec": ' + '{"a":' * DEEP + "1" + "}" * (DEEP + 1), "application/json",
     "nested too deeply"),
    ("/v1/build", '{"spec": ' + '{"a": ' * 20 + "1" + "}" * 21, "application/json",
     "deeper than 16 levels"),
    ("/v1/count", json.dumps(dict(MP, inputs=[[[[[[[[[[[[[[[[["M:motor"]]]]]]]]]]]]]]]]])),
     "application/json", "deeper than 16 levels"),
    ("/v1/build", "a = " + "[" * DEEP + "]" * DEEP, "application/toml", "nested too deeply")])
def test_deeply_nested_bodies_are_400(client, path, body, ctype, fragment):
    """JSON or TOML nested past the parsers' recursion: a 400, never a RecursionError."""
    assert fragment in one_line_error(post(client, path, body, ctype), 400)


@pytest.mark.parametrize("path, field, value", [
    ("/v1/count", "dim", True), ("/v1/count", "dim", False), ("/v1/count", "dim", 3.0),
    ("/v1/count", "timeout", True), ("/v1/gen", "samples", True), ("/v1/gen", "verify", 1),
    ("/v1/gen", "highlight", "yes"), ("/v1/count", "dim", "3")])
def test_no_coercion_of_numbers_and_flags(client, path, field, value):
    r = post(client, path, dict(MP, **{field: value}))
    msg = one_line_error(r, 400)
    before_any_work(r)
    assert msg.startswith(f"{field}: ")


@pytest.mark.parametrize("url", [
    "/v1/conventions?dims=1-1000000000", "/v1/conventions?dims=1-8,3-99999999999999999999",
    "/v1/conventions/compare?to=klein&dims=2-1000000000", "/v1/conventions?dims=8-1",
    "/v1/table?dim=1000000000"])
def test_oversized_ranges_are_400(client, url):
    r = client.get(url)
    msg = one_line_error(r, 400)
    before_any_work(r)
    assert "1..8" in msg


def test_general_product_in_dim_5_is_counted(client, capsys):
    """Every pair of blades whose product is nonzero in R(5,0,1) is one multiplication:
    3 * 4^5 (e0 in neither or one factor, each e_i in neither, one or both); each of the 2^6
    output blades sums its share of them."""
    r = post(client, "/v1/count", dict(GENERAL_PRODUCT, dim=5))
    assert r.status_code == 200, r.text
    assert r.json()["optimized"]["mul"] == 3 * 4 ** 5
    assert r.json()["optimized"]["add"] == 3 * 4 ** 5 - 2 ** 6
    assert main(["count", "A * B", "--dim", "5", "--in", "A:multivector", "--in",
                 "B:multivector", "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out) == r.json()


def test_general_product_in_dim_8_stops_at_the_budget(capsys):
    assert main(["count", "A * B", "--dim", "8", "--in", "A:multivector", "--in",
                 "B:multivector", "--timeout", "2"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("pgagen: error: ") and "\n" not in err and "budget" in err


def test_general_product_in_dim_8_is_not_a_500():
    app = create_app(ServeConfig(workers=1, timeout=2, warm=False))
    with TestClient(app, base_url="http://localhost") as c:
        r = post(c, "/v1/count", dict(GENERAL_PRODUCT, dim=8))
    assert 400 <= r.status_code < 500
    assert "budget" in one_line_error(r, r.status_code)


# -- connection deadlines on a live server -----------------------------------------------------

READ_TIMEOUT = 1.0
#: how long a test waits for the server to close a stalled connection: far beyond the
#: deadline (a busy machine), far below forever (what a server without one does)
PATIENCE = 60.0


@pytest.fixture(scope="module")
def live():
    proc, base = launch.start("--workers", "1", "--read-timeout", str(READ_TIMEOUT),
                              "--keep-alive", "1")
    yield base
    launch.stop(proc)


def _connect(base: str) -> socket.socket:
    host, port = base.removeprefix("http://").split(":")
    s = socket.create_connection((host, int(port)), timeout=PATIENCE)
    return s


def _read_until_closed(s: socket.socket) -> bytes:
    """Everything the server sends until it closes; socket.timeout if it never does."""
    out = b""
    while chunk := s.recv(65536):
        out += chunk
    return out


STALLS = [b"GET /v1/vers", b"GET /v1/version HTTP/1.1\r\nHost: 127.0.0.1\r\nX-A: b",
          b"POST /v1/count HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
          b"Content-Length: 100\r\n\r\n{\"expr\": ", b""]


def test_stalled_connections_are_closed_and_others_served(live):
    """Half a request line, half the headers, half a body, nothing at all: each of 40
    connections gets a 408 (or, before any byte, just the close) and is closed; a normal
    request on a fresh connection is answered meanwhile."""
    socks = []
    for i in range(40):
        s = _connect(live)
        s.sendall(STALLS[i % len(STALLS)])
        socks.append((i, s))
    with urllib.request.urlopen(f"{live}/v1/version", timeout=PATIENCE) as r:
        assert r.status == 200 and json.load(r)["api"] == "v1"
    for i, s in socks:
        with s:
            got = _read_until_closed(s)
        assert got.startswith(b"HTTP/1.1 408 ") or (got == b"" and not STALLS[i % 4]), got
        if got:
            assert json.loads(got.split(b"\r\n\r\n", 1)[1])["error"]["code"] == \
                "request_timeout"


def test_a_trickling_client_is_closed_at_the_deadline(live):
    """The deadline counts from the request's first byte: a byte every 0.2 s keeps no
    connection open past it."""
    s = _connect(live)
    request = b"GET /v1/version HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + b"a" * 10000
    t0 = time.monotonic()
    with s:
        try:
            for byte in request:
                s.sendall(bytes([byte]))
                time.sleep(0.2)
                if time.monotonic() - t0 > PATIENCE:
                    pytest.fail("the server kept a trickling connection open")
        except (BrokenPipeError, ConnectionResetError):
            return
        pytest.fail("the whole trickled request was accepted")


def test_idle_keep_alive_connection_is_closed_after_a_request(live):
    s = _connect(live)
    with s:
        s.sendall(b"GET /v1/version HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        got = _read_until_closed(s)
    assert got.startswith(b"HTTP/1.1 200 ") and b'"api":"v1"' in got


def test_pipelined_requests_on_one_connection_are_answered(live):
    s = _connect(live)
    one = b"GET /v1/version HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
    with s:
        s.sendall(one * 3)
        got = _read_until_closed(s)
    assert got.count(b"HTTP/1.1 200 ") == 3


# -- the playground under its policy, in a browser ---------------------------------------------

def test_playground_runs_under_its_policy_in_chromium(live):
    """The page works with the headers on (a shared link shows its counts, Enter in the
    expression box submits nothing) and Chromium reports no policy violation."""
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")
    import shutil

    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    chromium, driver_bin = shutil.which("chromium"), shutil.which("chromedriver")
    if not (chromium and driver_bin):
        pytest.skip("needs chromium and chromedriver (.ci/install installs them)")
    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"):
        opts.add_argument(a)
    opts.binary_location = chromium
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = webdriver.Chrome(service=webdriver.ChromeService(driver_bin), options=opts)
    try:
        drv.get(live + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point")
        state = lambda d: d.find_element(By.TAG_NAME, "body").get_attribute("data-state")  # noqa
        WebDriverWait(drv, PATIENCE).until(lambda d: state(d) == "ok")
        assert "mul" in drv.find_element(By.ID, "counts").text
        drv.find_element(By.ID, "expr").send_keys(Keys.ENTER)
        WebDriverWait(drv, PATIENCE).until(lambda d: state(d) == "ok")
        assert drv.execute_script("return location.pathname") == "/"
        logs = [e["message"] for e in drv.get_log("browser")]
    finally:
        drv.quit()
    assert not [m for m in logs if "Content Security Policy" in m], logs
