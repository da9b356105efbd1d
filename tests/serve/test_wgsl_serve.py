"""The service offers WGSL (docs/design.md §9): in its options, in /v1/gen (the library and the
batch entry points, highlighted as WGSL, verified in the sandbox) and in the playground."""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient  # noqa: E402

from pgagen.serve.app import ServeConfig, create_app  # noqa: E402

from helpers import HAVE  # noqa: E402

MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}
STATIC = Path(__file__).resolve().parents[2] / "pgagen" / "serve" / "static"


@pytest.fixture(scope="module")
def client():
    app = create_app(ServeConfig(workers=1, timeout=120, max_queue=8, max_body_kb=64))
    with TestClient(app, base_url="http://localhost") as c:
        yield c


def test_options_offer_wgsl(client):
    assert "wgsl" in client.get("/v1/options").json()["langs"]


def test_gen_wgsl_highlighted(client):
    body = client.post("/v1/gen", json={**MP, "langs": ["wgsl"], "batch": True,
                                        "highlight": True}).json()
    assert set(body["files"]) == {"pga3d.wgsl", "pga3d_batch.wgsl", "KERNELS.md",
                                  "manifest.json"}
    assert body["primary"] == {"wgsl": "pga3d.wgsl"}
    html = body["highlighted"]["pga3d.wgsl"]
    # Pygments' WGSL lexer: `fn` is a keyword span, `f32` a type span
    assert '<span class="k">fn</span>' in html and "f32</span>" in html
    assert "@compute" in body["files"]["pga3d_batch.wgsl"]


@pytest.mark.skipif(not HAVE["wgsl"], reason="wgpu or a Vulkan CPU adapter not installed")
def test_gen_wgsl_verified_in_the_sandbox(client):
    r = client.post("/v1/gen", json={**MP, "langs": ["wgsl"], "batch": True, "verify": True,
                                     "samples": 8})
    assert r.status_code == 200, r.text
    v = r.json()["verify"]
    assert v["ok"], v["text"]
    assert {row["kernel"] for row in v["rows"]} == {"kernel", "kernel_batch",
                                                    "kernel_batch_soa", "kernel_vec4"}


def test_playground_labels_wgsl():
    js = (STATIC / "playground.js").read_text()
    assert 'wgsl: "WGSL"' in js and re.search(r'const order = \[[^]]*"wgsl"\]', js)
