"""The service offers CUDA (docs/design.md §9): the options list it, `POST /v1/gen` with
``"langs": ["cuda"]`` returns the header as its own panel, highlighted, and verified on the
server; a request that names no language gets the default ones, without CUDA."""

from __future__ import annotations

import warnings

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("httpx", reason="httpx (FastAPI's TestClient) is not installed")

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient  # noqa: E402

from pgagen.core.targets import DEFAULT_LANGUAGES, LANGUAGES  # noqa: E402
from pgagen.serve.app import ServeConfig, create_app  # noqa: E402
from pgagen.verify.run_cuda import missing_tool  # noqa: E402

MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}


@pytest.fixture(scope="module")
def client():
    app = create_app(ServeConfig(workers=1, timeout=120, max_queue=8, max_body_kb=64))
    with TestClient(app, base_url="http://localhost") as c:
        yield c


def test_options_offer_cuda(client):
    langs = client.get("/v1/options").json()["langs"]
    assert langs == list(LANGUAGES) and "cuda" in langs


def test_default_request_has_no_cuda(client):
    body = client.post("/v1/gen", json=MP).json()
    assert "cuda" not in body["primary"] and not any(n.endswith(".cuh") for n in body["files"])
    assert set(body["primary"]) >= set(DEFAULT_LANGUAGES)


@pytest.mark.skipif(missing_tool() is not None, reason=str(missing_tool()))
def test_cuda_panel_highlighted_and_verified(client):
    r = client.post("/v1/gen", json={**MP, "langs": ["cuda"], "batch": True, "verify": True,
                                     "highlight": True})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["primary"] == {"cuda": "pga3d.cuh"}
    html = body["highlighted"]["pga3d.cuh"]
    assert "<span" in html and "__global__" in html and "M &gt;&gt; P" in html
    v = body["verify"]
    assert v["ok"] and {row["lang"] for row in v["rows"]} == {"cuda"}
    assert {row["kernel"] for row in v["rows"]} == {"kernel", "kernel_batch", "kernel_soa",
                                                   "kernel_batch_soa"}
