"""Replicas share one cache through Redis (docs/service.md "The cache"): two live
``pgagen serve`` processes on their own loopback ports against one throw-away Debian
``redis-server``; a kernel derived by replica A is served by replica B from Redis, without a
job of B's workers.  Redis going away costs the cache, never a request."""

from __future__ import annotations

import json
import shutil
import urllib.request

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("redis", reason="the redis client is not installed: pip install -e '.[test]'")
if shutil.which("redis-server") is None:
    pytest.skip("redis-server is not installed (.ci/install installs it)",
                allow_module_level=True)

from pgagen.serve import launch  # noqa: E402
from pgagen.serve.cache import REDIS_PREFIX, Cache, RedisStore  # noqa: E402
from pgagen.serve.jobs import json_reply  # noqa: E402

MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}


def call(base: str, path: str, body: dict | None = None):
    """(status, parsed body, headers) of a GET or JSON POST."""
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(base + path, data=data, method="GET" if body is None
                                 else "POST", headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=120) as r:
            return r.status, json.loads(r.read()), {k.lower(): v for k, v in r.headers.items()}
    except urllib.error.HTTPError as err:
        return err.code, json.loads(err.read()), {k.lower(): v for k, v in err.headers.items()}


@pytest.fixture(scope="module")
def redis_url(tmp_path_factory):
    proc, url = launch.start_redis(tmp_path_factory.mktemp("redis"))
    try:
        yield url
    finally:
        launch.stop(proc)


def test_two_replicas_derive_each_kernel_once(redis_url):
    a, base_a = launch.start("--workers", "1", "--redis", redis_url)
    try:
        b, base_b = launch.start("--workers", "1", "--redis", redis_url)
        try:
            req = {**MP, "expr": "M >> P >> P"}            # a key no other test uses
            st, first, h = call(base_a, "/v1/gen", {**req, "langs": ["c", "rust"]})
            assert st == 200 and h["x-cache"] == "miss"
            jobs_b = call(base_b, "/v1/health")[1]["pool"]["jobs"]
            st, second, h = call(base_b, "/v1/gen", {**req, "langs": ["c", "rust"]})
            assert st == 200 and h["x-cache"] == "hit" and second == first
            health_b = call(base_b, "/v1/health")[1]
            assert health_b["pool"]["jobs"] == jobs_b          # B's workers did nothing
            assert health_b["cache"]["redis_hits"] == 1
            assert health_b["cache"]["redis"] == redis_url    # no credentials to hide here
            st, _, h = call(base_b, "/v1/count", req)        # another operation: B derives
            assert st == 200 and h["x-cache"] == "miss"
            st, _, h = call(base_a, "/v1/count", req)
            assert st == 200 and h["x-cache"] == "hit"       # and A is served by B's work
        finally:
            launch.stop(b)
    finally:
        launch.stop(a)


def test_redis_down_costs_the_cache_not_the_request(tmp_path):
    proc, url = launch.start_redis(tmp_path)
    store = Cache(redis_url=url)
    ok = json_reply({"x": 1})
    store.put("k", ok)
    assert store.redis.client.get(REDIS_PREFIX + "k") is not None
    assert Cache(redis_url=url).get("k") == ok           # another replica's view
    launch.stop(proc)
    other = Cache(redis_url=url)
    assert other.get("k") is None and other.status()["redis_errors"] == 1
    other.put("k2", ok)                                  # within the back-off: not tried
    assert other.status()["redis_errors"] == 1


def test_redis_urls_are_shown_without_credentials_and_options_checked():
    store = RedisStore("redis://user:s3cret@127.0.0.1:6390/2")
    assert store.url == "redis://127.0.0.1:6390/2"
    with pytest.raises(ValueError, match="--redis-ttl must be positive"):
        RedisStore("redis://127.0.0.1:6390/0", ttl_s=0)


@pytest.mark.parametrize("args, message", [
    (["--redis", "foo"], "Redis URL must specify one of the following schemes"),
    (["--redis", "redis://127.0.0.1:1/0", "--redis-ttl", "0"], "--redis-ttl must be positive")])
def test_bad_redis_options_are_one_line_errors(capsys, args, message):
    from pgagen.cli import main

    assert main(["serve", "--port", "0", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pgagen: error: ") and message in err[0]
