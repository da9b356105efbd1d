"""The worker pool under faults and the reply cache's rules (docs/service.md): a dead idle
worker comes back without traffic, client timeouts kill nothing and share the job, lost
workers and environment failures are named and never cached, and the cache key holds
every field that changes the answer."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")

import warnings  # noqa: E402

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient  # noqa: E402

from pgagen.serve import cache as cache_mod  # noqa: E402
from pgagen.serve.app import GenRequest, ServeConfig, canonical, create_app  # noqa: E402
from pgagen.serve.cache import Cache, cache_key, cacheable, source_digest  # noqa: E402
from pgagen.serve.jobs import Reply, execute, json_reply  # noqa: E402
from pgagen.verify import sandbox  # noqa: E402

from helpers import vm_mb  # noqa: E402

MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}
#: three general 7D multivectors: runs far past any budget (with the size budget off)
BLOWUP = {"expr": "A * B * C", "dim": 7,
          "inputs": ["A:multivector", "B:multivector", "C:multivector"]}
#: the supervisor's deadline for a replacement (a correctness budget, not a benchmark)
REPLACE_WITHIN = 2.0


def wait_for(predicate, deadline_s: float, every: float = 0.02):
    """Poll ``predicate`` until it is truthy or the deadline passes; its last value."""
    end = time.monotonic() + deadline_s
    while True:
        value = predicate()
        if value or time.monotonic() > end:
            return value
        time.sleep(every)


@pytest.fixture(scope="module")
def served():
    app = create_app(ServeConfig(workers=2, timeout=30, max_terms=None))
    with TestClient(app, base_url="http://localhost") as c:
        yield c, app.state.service.pool


def test_idle_workers_killed_are_replaced_without_traffic(served):
    c, pool = served
    assert c.get("/v1/health").status_code == 200
    old = set(pool.pids())
    assert len(old) == 2
    for pid in old:
        os.kill(pid, signal.SIGKILL)
    killed = time.monotonic()

    def back():
        fresh = set(pool.pids()) - old
        r = c.get("/v1/health")
        return len(fresh) == 2 and r.status_code == 200 and r.json()["pool"]["alive"] == 2 \
            and r.json()["pool"]
    health = wait_for(back, REPLACE_WITHIN)
    assert health, f"not replaced within {REPLACE_WITHIN} s: {c.get('/v1/health').json()}"
    assert time.monotonic() - killed <= REPLACE_WITHIN + 0.5
    assert health["alive"] == 2 and health["busy"] == 0 and health["queued"] == 0
    assert health["restarts"] >= 2
    r = c.post("/v1/count", json=MP)
    assert r.status_code == 200 and r.json()["optimized"]["mul"] == 21


def test_client_timeouts_neither_kill_workers_nor_stop_the_shared_job(served):
    c, pool = served
    wait_for(lambda: len(pool.pids()) == 2 and pool.status()["idle"] == 2, 60)
    pids, restarts, jobs = set(pool.pids()), pool.restarts, pool.jobs
    req = {"expr": "(M >> P) & (M >> Q)", "dim": 3, "inputs": ["M:motor", "P:point",
                                                               "Q:point"]}
    answers = []

    def impatient():
        answers.append(c.post("/v1/gen", json={**req, "timeout": 0.001}))
    threads = [threading.Thread(target=impatient) for _ in range(20)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert len(answers) == 20
    for r in answers:                                 # none waited, none killed anything
        assert r.status_code == 202 and r.json()["status"] == "running"
        assert "goes on" in r.json()["message"] and r.headers["retry-after"] == "1"
    final = c.post("/v1/gen", json=req)               # joins the job or finds its result
    assert final.status_code == 200 and final.headers["x-cache"] in ("shared", "hit")
    assert final.json()["output"]["kind"]
    assert set(pool.pids()) == pids and pool.restarts == restarts
    assert pool.jobs == jobs + 1                      # one job for all 21 requests


def test_a_worker_killed_mid_job_is_named_and_not_cached(served):
    c, pool = served
    wait_for(lambda: len(pool.pids()) == 2 and pool.status()["idle"] == 2, 60)
    out = {}
    t = threading.Thread(target=lambda: out.update(r=c.post("/v1/count", json=BLOWUP)))
    t.start()
    busy = wait_for(lambda: [s.worker.pid for s in pool.slots
                             if s.busy_since is not None and s.worker], 30)
    assert busy
    os.kill(busy[0], signal.SIGKILL)
    t.join(60)
    r = out["r"]
    assert r.status_code == 503
    err = r.json()["error"]
    assert err["code"] == "killed" and "was killed by SIGKILL" in err["message"]
    again = {}
    t = threading.Thread(target=lambda: again.update(r=c.post("/v1/count", json=BLOWUP)))
    t.start()
    busy = wait_for(lambda: [s.worker.pid for s in pool.slots
                             if s.busy_since is not None and s.worker], 30)
    os.kill(busy[0], signal.SIGKILL)
    t.join(60)
    assert again["r"].headers["x-cache"] == "miss"    # the loss was not cached


def test_the_time_budget_is_the_servers_and_named():
    app = create_app(ServeConfig(workers=1, timeout=2, max_terms=None, warm=False))
    with TestClient(app, base_url="http://localhost") as c:
        r = c.post("/v1/count", json={**BLOWUP, "timeout": 600})   # cannot raise it
        assert r.status_code == 422
        assert r.json()["error"]["message"] == \
            "the request ran past the server's time budget of 2 s"


def test_an_environment_failure_is_not_cached(tmp_path, monkeypatch):
    """A verify that fails for lack of a toolchain (no compiler on the PATH) gives its
    report but is not kept; the same request with the toolchain verifies and is kept."""
    req = canonical(GenRequest(**MP, langs=["c"], verify=True, samples=8))
    before = sandbox.current()
    monkeypatch.setattr(sandbox, "SANDBOX_PATH", str(tmp_path))
    monkeypatch.setenv("PATH", str(tmp_path))
    try:
        sandbox.configure(sandbox.service_policy(vm_mb() + 2048, 60))
        failed = execute("gen", req)
        monkeypatch.undo()
        passed = execute("gen", req)
    finally:
        sandbox.configure(before)
    report = json.loads(failed.body)["verify"]
    assert failed.status == 200 and not report["ok"]
    assert any("gcc not found" in row["message"] for row in report["rows"])
    assert not cacheable(failed) and cacheable(passed) and json.loads(passed.body)["verify"]["ok"]
    store = Cache(disk_dir=tmp_path / "cache")
    store.put("env", failed)
    assert store.get("env") is None and not list((tmp_path / "cache").iterdir())
    store.put("ok", passed)
    assert store.get("ok") == passed


@pytest.mark.parametrize("status, cached", [(200, True), (400, True), (422, False),
                                            (503, False), (500, False)])
def test_only_request_determined_statuses_are_cached(status, cached):
    r = json_reply({"x": 1}, status)
    assert cacheable(r) is cached
    assert not cacheable(r._replace(cacheable=False))


#: for every field of a /v1/gen request, another value that changes the answer
OTHER = {"expr": "M >> Q", "dim": 2, "inputs": ["M:motor", "P:line"],
         "assumptions": ["M:normalized"], "profile": "other", "batch": True,
         "langs": ["c"], "scalar": "float", "name": "k2", "prefix": "p_", "verify": True,
         "samples": 65, "highlight": True}


def test_the_cache_key_changes_with_every_answer_changing_field(monkeypatch):
    base = canonical(GenRequest(**MP))
    assert set(OTHER) == set(base), "a new request field needs a value here"
    key = cache_key("gen", base)
    keys = {key}
    for name, value in OTHER.items():
        assert value != base[name]
        keys.add(cache_key("gen", {**base, name: value}))
    assert len(keys) == len(OTHER) + 1
    assert cache_key("count", base) != key
    assert canonical(GenRequest(**MP, timeout=3)) == base          # the budget is not
    monkeypatch.setattr(cache_mod, "engine_id", lambda: "other-engine")
    assert cache_key("gen", base) != key
    verify = {**base, "verify": True}
    k1 = cache_key("gen", verify)
    monkeypatch.setattr(cache_mod, "toolchain_id", lambda: "gcc: another")
    assert cache_key("gen", verify) != k1 and cache_key("gen", base) == cache_key("gen", base)


def test_the_engine_digest_covers_sources_and_every_template_file(tmp_path):
    pkg, tpl = tmp_path / "pkg", tmp_path / "templates"
    (pkg / "static").mkdir(parents=True)
    (tpl / "rust").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "static" / "page.js").write_text("1")
    (tpl / "rust" / "Cargo.toml.j2").write_text("[package]\n")
    (tpl / "rust" / "README.txt").write_text("text\n")
    digests = {source_digest(pkg, [tpl])}
    for path, text in [(pkg / "a.py", "x = 2\n"), (tpl / "rust" / "Cargo.toml.j2", "[p]\n"),
                       (tpl / "rust" / "README.txt", "other\n")]:
        path.write_text(text)
        digests.add(source_digest(pkg, [tpl]))
    assert len(digests) == 4
    (pkg / "static" / "page.js").write_text("2")    # the playground's assets are not
    assert source_digest(pkg, [tpl]) in digests


def test_disk_entries_keep_their_bytes(tmp_path):
    r = Reply(200, "application/zip", bytes(range(256)) * 3, {"X-A": "1"})
    Cache(disk_dir=tmp_path).put("k", r)
    assert Cache(disk_dir=tmp_path).get("k") == r
    assert Path(tmp_path / "k.reply").read_bytes().endswith(r.body)
