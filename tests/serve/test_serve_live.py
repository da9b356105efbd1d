"""A real ``pgagen serve`` on a free loopback port: every endpoint over HTTP, a bounded mixed
load with one blow-up (correctness only; the timings live in bench/bench_serve.py), the 503 of
a full queue, and a clean shutdown."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
import zipfile
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("uvicorn", reason="the serve extra is not installed: pip install -e '.[test]'")

from pgagen.serve import launch  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench"))
import bench_serve  # noqa: E402

MP = bench_serve.MP


@pytest.fixture(scope="module")
def server():
    # no size budget: the blow-up runs until the worker is killed (the path under test)
    proc, base = launch.start("--workers", "2", "--timeout", "20", "--max-terms", "0")
    yield proc, base
    launch.stop(proc)


def call(base: str, path: str, body=None, raw: bytes | None = None,
         ctype: str = "application/json"):
    data = raw if raw is not None else (None if body is None else json.dumps(body).encode())
    req = urllib.request.Request(base + path, data=data,
                                 headers={"Content-Type": ctype} if data is not None else {})
    try:
        with urllib.request.urlopen(req, timeout=120) as r:
            return r.status, r.read(), dict(r.headers)
    except urllib.error.HTTPError as err:
        return err.code, err.read(), dict(err.headers)


def test_every_endpoint_over_http(server):
    _, base = server
    st, body, h = call(base, "/v1/count", MP)
    assert st == 200 and json.loads(body)["optimized"]["mul"] == 21
    assert "app;dur=" in h["server-timing"]
    st, body, _ = call(base, "/v1/derive", MP)
    assert st == 200 and json.loads(body)["program"][0].startswith("# M >> P in R(3,0,1)")
    st, body, _ = call(base, "/v1/gen", {**MP, "langs": ["c"], "verify": True})
    g = json.loads(body)
    assert st == 200 and "pga3d_kernel(" in g["files"]["pga3d.h"] and g["verify"]["ok"]
    spec = "[library]\nname = 'lib'\ndim = 2\n[[kernel]]\nname = 'j'\nexpr = 'a & b'\n" \
           "in = ['a:point', 'b:point']\n"
    st, body, h = call(base, "/v1/build?filename=lib.toml", raw=spec.encode(),
                       ctype="application/toml")
    assert st == 200 and h["content-type"] == "application/zip"
    names = zipfile.ZipFile(io.BytesIO(body)).namelist()
    assert {"lib.h", "lib.rs", "lib.py", "manifest.json"} <= set(names)
    st, body, _ = call(base, "/v1/table?dim=2&product=wedge")
    t = json.loads(body)
    assert st == 200 and t["basis"] == ["1", "e0", "e1", "e2", "e01", "e20", "e12", "e012"]
    st, body, _ = call(base, "/v1/conventions?dims=2&profile=dorst-dekeninck-2022")
    assert st == 200 and json.loads(body)["failed"] == 0
    st, body, _ = call(base, "/v1/conventions/compare?from=dorst-dekeninck-2022&to=klein&dims=3")
    assert st == 200 and json.loads(body)[0]["to"] == "klein"
    for path in ("/v1/health", "/v1/version", "/v1/options", "/v1/openapi.json", "/",
                 "/static/playground.js", "/static/playground.css", "/static/pygments.css"):
        st, _, _ = call(base, path)
        assert st == 200, path
    st, body, _ = call(base, "/v1/count", {**MP, "expr": "M >> (P"})
    assert st == 400 and json.loads(body)["error"]["column"] == 6


def test_bounded_mixed_load_with_a_blowup(server):
    """120 requests from 8 clients, a quarter of them uncached 3D emissions, one blow-up:
    every cheap and expensive request answers correctly, the blow-up answers 422."""
    _, base = server
    res = bench_serve.run_load(base, total=120, clients=8, blowup=True)
    cls = res["classes"]
    assert cls["cheap"]["failed"] == 0, cls["cheap"]["failures"]
    assert cls["expensive"]["failed"] == 0, cls["expensive"]["failures"]
    assert cls["blowup"]["n"] == 1 and cls["blowup"]["failed"] == 0, cls["blowup"]
    assert cls["cheap"]["n"] + cls["expensive"]["n"] == 119
    st, body, _ = call(base, "/v1/health")
    assert st == 200 and json.loads(body)["pool"]["restarts"] >= 1


def test_full_queue_answers_503(tmp_path):
    proc, base = launch.start("--workers", "1", "--max-workers", "1", "--queue", "1",
                              "--timeout", "4", "--max-terms", "0")
    try:
        out = {}

        exprs = {1: "A * B * C", 2: "A * (B * C)"}     # two distinct blow-ups

        def blow(key):
            out[key] = call(base, "/v1/count", dict(bench_serve.BLOWUP, expr=exprs[key]))

        threads = [threading.Thread(target=blow, args=(k,)) for k in (1, 2)]
        threads[0].start()
        time.sleep(1.0)                                # the worker runs the first one
        threads[1].start()                             # the second waits in the queue
        time.sleep(1.0)
        st, body, h = call(base, "/v1/count", MP)      # no room left: 503 at once
        assert st == 503 and json.loads(body)["error"]["code"] == "busy"
        assert h["retry-after"] == "1"
        for t in threads:
            t.join(120)
        assert out[1][0] == 422 and out[2][0] == 422
        st, body, _ = call(base, "/v1/count", MP)      # and it recovers
        assert st == 200 and json.loads(body)["optimized"]["mul"] == 21
    finally:
        launch.stop(proc)


def _workers_of(pid: int) -> list[int]:
    out = subprocess.run(["ps", "-eo", "pid,ppid,args"], capture_output=True, text=True).stdout
    return [int(line.split()[0]) for line in out.splitlines()[1:]
            if line.split()[1] == str(pid) and "pgagen.serve.worker" in line]


def test_shutdown_stops_the_workers(tmp_path):
    proc, base = launch.start("--workers", "2", "--cache-dir", str(tmp_path / "cache"))
    workers = _workers_of(proc.pid)
    assert len(workers) == 2
    st, _, _ = call(base, "/v1/count", MP)
    assert st == 200
    assert len(list((tmp_path / "cache").glob("*.reply"))) == 1   # the disk cache
    launch.stop(proc)
    for _ in range(100):
        if not any(os.path.exists(f"/proc/{w}") for w in workers):
            break
        time.sleep(0.1)
    assert not any(os.path.exists(f"/proc/{w}") for w in workers)
    # a second server on the same folder answers from the disk cache
    proc, base = launch.start("--workers", "1", "--cache-dir", str(tmp_path / "cache"))
    try:
        st, body, h = call(base, "/v1/count", MP)
        assert st == 200 and h["x-cache"] == "hit"
        assert json.loads(body)["optimized"]["mul"] == 21
    finally:
        launch.stop(proc)
