"""Timings of ``pgagen serve`` on 127.0.0.1: cached and uncached request times, a
mixed load test, and the playground's update time after the last keystroke.

    python bench/bench_serve.py [--requests 500] [--clients 16] [--workers 2] [--json]
                                [--no-browser]

Starts its own server on a free port.  Server time is the app's ``Server-Timing`` header
(request in to response out, inside the server); round trip is the client's clock.  The load
test mixes cheap requests (a few distinct counts, derives, tables and health checks, so mostly
cache hits), expensive ones (a 3D sandwich emitted in every language under a kernel name never
used before, so never cached) and one deliberate blow-up (three general 7D multivectors), and
counts failures per class; a cheap request must never fail.
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import random
import statistics
import sys
import threading
import time
from pathlib import Path
from urllib.parse import urlparse

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pgagen.serve import launch  # noqa: E402

MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"]}
BLOWUP = {"expr": "A * B * C", "dim": 7,
          "inputs": ["A:multivector", "B:multivector", "C:multivector"]}
#: 3D sandwiches of a normalized motor (one distinct request each)
SANDWICHES = [("P", "point"), ("L", "line"), ("E", "plane"), ("D", "direction")]


class Client:
    """One keep-alive connection; ``call`` -> (status, body bytes, headers, seconds)."""

    def __init__(self, base: str):
        u = urlparse(base)
        self.conn = http.client.HTTPConnection(u.hostname, u.port, timeout=120)

    def call(self, method: str, path: str, body: dict | None = None):
        data = None if body is None else json.dumps(body).encode()
        headers = {"Content-Type": "application/json"} if data is not None else {}
        t0 = time.perf_counter()
        try:
            self.conn.request(method, path, body=data, headers=headers)
            r = self.conn.getresponse()
            payload = r.read()
        except (OSError, http.client.HTTPException):
            self.conn.close()
            return 0, b"", {}, time.perf_counter() - t0
        return r.status, payload, dict(r.getheaders()), time.perf_counter() - t0


def server_ms(headers: dict) -> float:
    for k, v in headers.items():
        if k.lower() == "server-timing":
            return float(v.split("dur=")[1].split(";")[0])
    return float("nan")


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, max(0, round(q / 100 * len(xs)) - 1))] if xs else float("nan")


def summary(xs: list[float]) -> dict:
    return {"n": len(xs), "p50_ms": pct(xs, 50), "p99_ms": pct(xs, 99),
            "max_ms": max(xs) if xs else float("nan")}


# -- the mixed load ---------------------------------------------------------------------------

def _cheap(rng: random.Random):
    """(method, path, body, check) of a request with a few distinct forms (cache hits)."""
    choice = rng.randrange(5)
    if choice == 0:
        return "POST", "/v1/count", MP, lambda b: json.loads(b)["optimized"]["mul"] == 21
    if choice == 1:
        return ("POST", "/v1/derive", MP,
                lambda b: json.loads(b)["output"]["blades"] == ["e123", "e032", "e013", "e021"])
    if choice == 2:
        return ("GET", "/v1/table?dim=3", None,
                lambda b: json.loads(b)["rows"][2][2] == "1")   # e1 e1 = 1 (guided tour Figure 1)
    if choice == 3:
        return ("POST", "/v1/count", {"expr": "A * B", "dim": 3, "inputs": ["A:motor", "B:motor"]},
                lambda b: json.loads(b)["optimized"]["mul"] == 48)
    return "GET", "/v1/health", None, lambda b: json.loads(b)["status"] == "ok"


def _expensive(i: int):
    name = f"k{i}_{os.getpid()}"
    v, kind = SANDWICHES[i % len(SANDWICHES)]
    body = {"expr": f"M >> {v}", "dim": 3, "inputs": ["M:motor", f"{v}:{kind}"],
            "assumptions": ["M:normalized"], "name": name, "highlight": True}
    return "POST", "/v1/gen", body, lambda b: f"pga3d_{name}(" in json.loads(b)["files"]["pga3d.h"]


def run_load(base: str, total: int = 500, clients: int = 16, expensive_share: float = 0.25,
             blowup: bool = True, blowup_timeout: float | None = None, seed: int = 0) -> dict:
    """Send ``total`` requests from ``clients`` threads; per class: count, failures (wrong
    status or content), p50/p99 round trip; throughput.  The blow-up expects 422."""
    rng = random.Random(seed)
    plan = []
    for i in range(total - (1 if blowup else 0)):
        if rng.random() < expensive_share:
            plan.append(("expensive",) + _expensive(i))
        else:
            plan.append(("cheap",) + _cheap(rng))
    if blowup:        # 422 at the server's budget; 202 at the client's own timeout
        body = dict(BLOWUP, **({"timeout": blowup_timeout} if blowup_timeout else {}))
        check = (lambda b: json.loads(b)["status"] == "running") if blowup_timeout else \
            (lambda b: json.loads(b)["error"]["code"] == "budget")
        plan.insert(min(len(plan), clients), ("blowup", "POST", "/v1/count", body, check))
    results: dict[str, list] = {"cheap": [], "expensive": [], "blowup": []}
    failures: dict[str, list] = {k: [] for k in results}
    lock = threading.Lock()
    it = iter(plan)

    def worker():
        c = Client(base)
        while True:
            with lock:
                job = next(it, None)
            if job is None:
                return
            cls, method, path, body, check = job
            status, payload, _, dt = c.call(method, path, body)
            want = (202 if blowup_timeout else 422) if cls == "blowup" else 200
            try:
                ok = status == want and check(payload)
            except (ValueError, KeyError, TypeError):
                ok = False
            with lock:
                results[cls].append(dt * 1000)
                if not ok:
                    failures[cls].append(f"{path} -> {status} {payload[:120]!r}")

    t0 = time.perf_counter()
    threads = [threading.Thread(target=worker) for _ in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    return {"requests": len(plan), "clients": clients, "wall_s": wall,
            "throughput_rps": len(plan) / wall,
            "classes": {k: {**summary(v), "failed": len(failures[k]),
                            "failures": failures[k][:5]} for k, v in results.items()}}


# -- single-request timings -------------------------------------------------------------------

def time_cached(base: str, n: int = 200) -> dict:
    c = Client(base)
    c.call("POST", "/v1/count", MP)
    srv, rt = [], []
    for _ in range(n):
        status, _, h, dt = c.call("POST", "/v1/count", MP)
        assert status == 200 and h.get("x-cache") == "hit", (status, h)
        srv.append(server_ms(h))
        rt.append(dt * 1000)
    return {"server": summary(srv), "round_trip": summary(rt)}


def time_uncached(base: str, n: int = 20) -> dict:
    """Distinct requests (a kernel name never used) for count and for the playground's gen."""
    c = Client(base)
    out = {}
    for path, extra in (("/v1/count", None), ("/v1/gen", {"highlight": True})):
        srv, rt = [], []
        for i in range(n):
            body = dict(MP, expr="M >> P" + " " * (i + 1), **(extra or {}))
            if extra:
                body["name"] = f"uncached_{i}_{os.getpid()}"
            status, payload, h, dt = c.call("POST", path, body)
            assert status == 200 and h.get("x-cache") == "miss", (status, payload[:200])
            srv.append(server_ms(h))
            rt.append(dt * 1000)
        out[path] = {"server": summary(srv), "round_trip": summary(rt)}
    return out


def time_page(base: str, rounds: int = 2) -> dict:
    """Type distinct 3D sandwiches of normalized versors (motor, rotor, translator on point,
    line, plane, direction) into the playground (headless Chromium); the page's own clock
    gives last keystroke -> results rendered, split into debounce, request, render."""
    from selenium import webdriver
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
              "--window-size=1400,1000"):
        opts.add_argument(a)
    opts.binary_location = "/usr/bin/chromium"
    drv = webdriver.Chrome(service=webdriver.ChromeService("/usr/bin/chromedriver"),
                           options=opts)
    times = []
    parts: dict[str, list[float]] = {"debounce": [], "request": [], "render": []}
    slowest = (0.0, "")
    try:
        # start on another kernel; the versors typed below are declared normalized
        drv.get(base + "/?expr=a%20%5E%20b&dim=3&in=a:plane&in=b:plane&in=M:motor&in=R:rotor"
                       "&in=T:translator&assume=M:normalized&assume=R:normalized"
                       "&assume=T:normalized")
        WebDriverWait(drv, 60).until(lambda d: d.find_element(By.TAG_NAME, "body")
                                     .get_attribute("data-state") == "ok")
        box = drv.find_element(By.ID, "expr")
        exprs = [f"{v} >> {x}" for v in ("M", "R", "T") for x in ("P", "L", "E", "D")]
        for r in range(rounds):
            for e in exprs:
                e = f"({e})" if r % 2 else e     # later rounds: new requests, not cached
                seq = drv.execute_script("return window.pgagenTimes.seq")
                box.clear()
                box.send_keys(e)
                WebDriverWait(drv, 60).until(lambda d: d.execute_script(
                    "return window.pgagenTimes.seq") > seq and d.execute_script(
                    "return window.pgagenTimes.render > window.pgagenTimes.input"))
                t = drv.execute_script("return window.pgagenTimes")
                times.append(t["render"] - t["input"])
                slowest = max(slowest, (times[-1], e))
                parts["debounce"].append(t["sent"] - t["input"])
                parts["request"].append(t["received"] - t["sent"])
                parts["render"].append(t["render"] - t["received"])
    finally:
        drv.quit()
    return {"keystroke_to_render": summary(times), "debounce_ms": 120, "slowest": slowest,
            "parts": {k: summary(v) for k, v in parts.items()}}


def format_text(res: dict) -> str:
    def row(label, s):
        return (f"  {label:34s} n={s['n']:<4d} p50 {s['p50_ms']:8.2f} ms   "
                f"p99 {s['p99_ms']:8.2f} ms   max {s['max_ms']:8.2f} ms")

    lines = [f"pgagen serve on 127.0.0.1, {res['workers']} workers, {os.cpu_count()} cores, "
             f"--max-terms {res['max_terms']}"]
    lines.append("cached request (POST /v1/count, x-cache hit):")
    lines.append(row("server time", res["cached"]["server"]))
    lines.append(row("round trip", res["cached"]["round_trip"]))
    for path, r in res["uncached"].items():
        lines.append(f"uncached 3D sandwich ({path}, normalized motor on unit point):")
        lines.append(row("server time", r["server"]))
    load = res["load"]
    lines.append(f"load: {load['requests']} requests from {load['clients']} clients in "
                 f"{load['wall_s']:.1f} s = {load['throughput_rps']:.1f} req/s")
    for k, c in load["classes"].items():
        lines.append(row(f"{k} (failed {c['failed']})", c))
        lines += [f"      {f}" for f in c["failures"]]
    if res.get("page"):
        lines.append("playground (headless Chromium): last keystroke -> results rendered")
        lines.append(row("3D sandwiches, uncached", res["page"]["keystroke_to_render"]))
        for k, v in res["page"]["parts"].items():
            lines.append(row(f"  of which {k}", v))
        ms, expr = res["page"]["slowest"]
        lines.append(f"  slowest: {expr} ({ms:.0f} ms)")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=500)
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--no-browser", action="store_true")
    ap.add_argument("--max-terms", default="0",
                    help="the server's size budget (default 0: none, so that the blow-up "
                         "runs until its worker is killed)")
    args = ap.parse_args(argv)
    proc, base = launch.start("--workers", str(args.workers), "--max-terms", args.max_terms)
    try:
        res = {"workers": args.workers, "max_terms": args.max_terms, "cached": time_cached(base),
               "uncached": time_uncached(base)}
        res["load"] = run_load(base, args.requests, args.clients)
        res["page"] = None if args.no_browser else time_page(base)
    finally:
        launch.stop(proc)
    print(json.dumps(res, indent=1) if args.json else format_text(res))
    return 1 if res["load"]["classes"]["cheap"]["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
