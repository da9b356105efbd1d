"""Load figures of ``pgagen serve`` on 127.0.0.1 before, during and after a blow-up and a
worker kill (docs/service.md "The worker pool").

    python bench/bench_serve_faults.py [--workers 2] [--timeout 8] [--memory-mb 1024] [--json]

Starts its own server on a free port.  Two clients send cheap requests in a bounded loop
(a cached count, and a small count never asked before, which needs a worker) while a
sampler reads /v1/health every 0.1 s.  After a quiet phase one blow-up (three general 7D
multivectors, size budget off) runs until the memory or time budget stops it; later one idle
worker is killed with SIGKILL, and last 20 clients ask for one uncached emission with a 50 ms
``timeout``.  Per phase: p50/p95 round trip of each kind of cheap request
and its failures; health: samples not 200, fewest workers alive, seconds until the killed
worker was replaced.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench_serve import BLOWUP, MP, Client, pct  # noqa: E402

from pgagen.serve import launch  # noqa: E402

#: seconds of each quiet phase (before, after the blow-up, after the kill)
QUIET = 3.0
#: the most cheap requests one client sends (the loop is bounded)
MAX_REQUESTS = 2000


def workers_of(pid: int) -> list[int]:
    """The server's worker processes."""
    out = subprocess.run(["ps", "-eo", "pid,ppid,args"], capture_output=True, text=True).stdout
    return [int(f[0]) for f in (ln.split() for ln in out.splitlines()[1:])
            if f[1] == str(pid) and "pgagen.serve.worker" in " ".join(f[2:])]


class Recorder:
    """Cheap-request and health samples, timestamped from the start."""

    def __init__(self, base: str):
        self.base, self.t0, self.stop = base, time.monotonic(), threading.Event()
        self.requests: list[tuple[float, str, int, float]] = []   # t, kind, status, ms
        self.health: list[tuple[float, int, int, int]] = []       # t, status, alive, busy
        self.lock = threading.Lock()

    def now(self) -> float:
        return time.monotonic() - self.t0

    def cheap(self, who: int) -> None:
        c = Client(self.base)
        for i in range(MAX_REQUESTS):
            if self.stop.is_set():
                return
            if i % 2:
                kind, body = "cached", MP
            else:
                name = f"a{who}x{i}"               # a request never asked before
                kind, body = "uncached", {"expr": f"{name} ^ b", "dim": 3,
                                          "inputs": [f"{name}:plane", "b:plane"]}
            status, _, _, dt = c.call("POST", "/v1/count", body)
            with self.lock:
                self.requests.append((self.now(), kind, status, dt * 1000))

    def sample(self) -> None:
        c = Client(self.base)
        while not self.stop.is_set():
            status, body, _, _ = c.call("GET", "/v1/health")
            try:
                pool = json.loads(body)["pool"]
                alive, busy = pool["alive"], pool["busy"]
            except (ValueError, KeyError):
                alive = busy = -1
            with self.lock:
                self.health.append((self.now(), status, alive, busy))
            time.sleep(0.1)


def run(workers: int = 2, timeout: float = 8.0, memory_mb: int = 1024) -> dict:
    """The timeline: quiet, blow-up, quiet, kill an idle worker, quiet; phase figures."""
    proc, base = launch.start("--workers", str(workers), "--timeout", f"{timeout:g}",
                              "--memory-mb", str(memory_mb), "--max-terms", "0")
    rec = Recorder(base)
    marks: dict[str, float] = {}
    try:
        threads = [threading.Thread(target=rec.cheap, args=(w,)) for w in range(2)]
        threads.append(threading.Thread(target=rec.sample))
        for t in threads:
            t.start()
        time.sleep(QUIET)
        marks["blowup"] = rec.now()
        status, body, _, _ = Client(base).call("POST", "/v1/count", BLOWUP)
        marks["blowup_done"] = rec.now()
        marks["blowup_answer"] = f"{status} {json.loads(body)['error']['message']}"
        time.sleep(QUIET)
        before = set(workers_of(proc.pid))
        os.kill(sorted(before)[0], signal.SIGKILL)
        marks["kill"] = rec.now()
        while rec.now() - marks["kill"] < 30:
            if len(set(workers_of(proc.pid)) - before) == 1:
                break
            time.sleep(0.02)
        marks["replaced"] = rec.now()
        time.sleep(QUIET)
        marks["timeouts"] = rec.now()
        marks.update(client_timeouts(base, proc.pid))
        marks["timeouts_done"] = rec.now()
        time.sleep(QUIET)
        rec.stop.set()
        for t in threads:
            t.join(60)
    finally:
        launch.stop(proc)
    return figures(rec, marks)


def client_timeouts(base: str, server_pid: int, n: int = 20) -> dict:
    """``n`` clients send one uncached emission with a 50 ms ``timeout`` at once: how they
    were answered and whether any worker was replaced."""
    before = set(workers_of(server_pid))
    body = {"expr": "(M >> P) & (M >> Q)", "dim": 3, "timeout": 0.05,
            "inputs": ["M:motor", "P:point", "Q:point"], "name": f"t{os.getpid()}"}
    statuses: list[int] = []

    def one():
        statuses.append(Client(base).call("POST", "/v1/gen", body)[0])
    threads = [threading.Thread(target=one) for _ in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    final = Client(base).call("POST", "/v1/gen", {**body, "timeout": None})
    return {"timeout_statuses": {s: statuses.count(s) for s in sorted(set(statuses))},
            "timeout_final": f"{final[0]} {final[2].get('x-cache')}",
            "workers_unchanged": set(workers_of(server_pid)) == before}


def figures(rec: Recorder, marks: dict) -> dict:
    """Per phase: p50/p95 per kind of cheap request, failures, health samples."""
    edges = [("before", 0.0, marks["blowup"]),
             ("during blow-up", marks["blowup"], marks["blowup_done"]),
             ("after blow-up", marks["blowup_done"], marks["kill"]),
             ("kill to replaced", marks["kill"], marks["replaced"]),
             ("after kill", marks["replaced"], marks["timeouts"]),
             ("20 client timeouts", marks["timeouts"], marks["timeouts_done"]),
             ("after timeouts", marks["timeouts_done"], float("inf"))]
    phases = {}
    for name, lo, hi in edges:
        rows = [r for r in rec.requests if lo <= r[0] < hi]
        health = [h for h in rec.health if lo <= h[0] < hi]
        out = {"seconds": round(min(hi, rec.now()) - lo, 2)}
        for kind in ("cached", "uncached"):
            ms = [r[3] for r in rows if r[1] == kind]
            out[kind] = {"n": len(ms), "p50_ms": round(pct(ms, 50), 1),
                         "p95_ms": round(pct(ms, 95), 1),
                         "failed": sum(1 for r in rows if r[1] == kind and r[2] != 200)}
        out["health"] = {"samples": len(health),
                         "not_200": sum(1 for h in health if h[1] != 200),
                         "min_alive": min((h[2] for h in health), default=None),
                         "max_busy": max((h[3] for h in health), default=None)}
        phases[name] = out
    return {"marks": {k: round(v, 2) if isinstance(v, float) else v for k, v in marks.items()},
            "replaced_after_s": round(marks["replaced"] - marks["kill"], 2), "phases": phases}


def format_text(res: dict) -> str:
    """A table of the phases."""
    lines = [f"blow-up answered: {res['marks']['blowup_answer']}",
             f"killed worker replaced after {res['replaced_after_s']} s",
             f"20 client timeouts: {res['marks']['timeout_statuses']}, then "
             f"{res['marks']['timeout_final']}, workers unchanged: "
             f"{res['marks']['workers_unchanged']}",
             f"{'phase':18} {'s':>5} {'cached p50/p95 ms':>18} {'uncached p50/p95 ms':>20} "
             f"{'failed':>6} {'health!=200':>11} {'min alive':>9}"]
    for name, p in res["phases"].items():
        c, u, h = p["cached"], p["uncached"], p["health"]
        lines.append(f"{name:18} {p['seconds']:5.1f} {c['p50_ms']:>8.1f}/{c['p95_ms']:<9.1f} "
                     f"{u['p50_ms']:>9.1f}/{u['p95_ms']:<10.1f} {c['failed'] + u['failed']:>6} "
                     f"{h['not_200']:>11} {h['min_alive']!s:>9}")
    return "\n".join(lines)


def main(argv=None) -> int:
    """Run the timeline and print its figures."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=8.0)
    ap.add_argument("--memory-mb", type=int, default=1024)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    res = run(args.workers, args.timeout, args.memory_mb)
    print(json.dumps(res, indent=2) if args.json else format_text(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
