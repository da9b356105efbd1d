"""Generation speed, part of `pgagen bench`.

* ``fresh``: wall time of ``pgagen gen`` of the normalized motor on a unit point (3D, four
  languages) in a fresh process, beside ``python -c "import sympy, numpy, jinja2"``; best of
  interleaved runs (target: within 1.3×);
* ``warm_ms``: ``compile_kernel`` of the motor on a unit point and on a line, in this warm
  process (disk and memory caches warm), best of 5 (targets 50 ms and 150 ms);
* ``build_s``: ``pgagen build generated/pga3d.toml`` into a temporary folder (target ≤ 5 s on
  the idle machine; not in --quick);
* ``build_dims``: ``pgagen build generated/pga{2,3,4,5}d.toml`` cold (an empty disk cache;
  targets ≤ 5 s for pga3d, ≤ 60 s for pga4d and ≤ 5 min for pga5d idle), again with the cache
  warm, and with one kernel changed (target < 10 s), with the load average;
* ``by_dim``: a fresh ``pgagen count`` of the normalized motor on a unit point per dimension,
  with its counts (targets: ≤ 10 s for d = 5, within the default budget for d ≤ 8).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MP = ("M >> P", ["--in", "M:motor", "--in", "P:point", "--assume", "M:normalized",
                 "--assume", "P:unit"])


def _wall(cmd: list[str], timeout: int = 900) -> tuple[float, subprocess.CompletedProcess]:
    t = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    return time.perf_counter() - t, done


def fresh(reps: int = 3) -> dict:
    bare, gen = [], []
    with tempfile.TemporaryDirectory(prefix="pgagen-gen-") as tmp:
        for i in range(reps):
            bare.append(_wall([sys.executable, "-c", "import sympy, numpy, jinja2"])[0])
            t, done = _wall([sys.executable, "-m", "pgagen", "gen", MP[0], "--dim", "3", *MP[1],
                             "--out", str(Path(tmp) / f"o{i}")])
            if done.returncode != 0:
                raise RuntimeError(f"bench: pgagen gen failed: {done.stderr.strip()}")
            gen.append(t)
    return {"bare_import_s": round(min(bare), 3), "gen_s": round(min(gen), 3),
            "ratio": round(min(gen) / min(bare), 2), "target": 1.3}


def warm(reps: int = 5) -> dict:
    from pgagen.optimize.kernel import KernelSpec, compile_kernel

    specs = {"motor_on_unit_point": (KernelSpec("k", "M >> P", 3, [("M", "motor"), ("P", "point")],
                                                [("M", "normalized"), ("P", "unit")]), 50),
             "motor_on_line": (KernelSpec("k", "M >> L", 3, [("M", "motor"), ("L", "line")],
                                          [("M", "normalized")]), 150)}
    out = {}
    for name, (spec, target) in specs.items():
        compile_kernel(spec)                                       # warm-up
        ts = []
        for _ in range(reps):
            t = time.perf_counter()
            compile_kernel(spec)
            ts.append(time.perf_counter() - t)
        out[name] = {"ms": round(min(ts) * 1e3, 1), "target_ms": target}
    return out


def build() -> dict:
    with tempfile.TemporaryDirectory(prefix="pgagen-build-") as tmp:
        t, done = _wall([sys.executable, "-m", "pgagen", "build",
                         str(ROOT / "generated" / "pga3d.toml"), "--out", str(Path(tmp) / "o"),
                         "--quiet"])
    if done.returncode != 0:
        raise RuntimeError(f"bench: pgagen build failed: {done.stderr.strip()}")
    return {"seconds": round(t, 2), "target": 5.0}


#: cold-build targets of the standard libraries, seconds on the idle 2-core machine
DIM_TARGETS = {"pga2d": None, "pga3d": 5.0, "pga4d": 60.0, "pga5d": 300.0}
#: rebuild after one changed kernel (the disk cache warm), seconds
REBUILD_TARGET = 10.0


def _build_into(spec: Path, out: Path, env: dict) -> float:
    """Wall seconds of one ``pgagen build`` of ``spec`` into ``out`` with ``env`` added."""
    t = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "pgagen", "build", str(spec), "--out", str(out),
                           "--quiet", "--force", "--timeout", "1800"], capture_output=True,
                          text=True, timeout=2400, env={**os.environ, **env})
    t = time.perf_counter() - t
    if done.returncode != 0:
        raise RuntimeError(f"bench: pgagen build {spec.name} failed: {done.stderr.strip()}")
    return t


def _one_changed(text: str) -> str:
    """The spec with one kernel's expression changed (the join of two points swapped)."""
    changed = text.replace('expr = "P & Q"', 'expr = "Q & P"', 1)
    if changed == text:
        raise RuntimeError("bench: the spec has no kernel 'P & Q' to change")
    return changed


def build_dims(libs=("pga2d", "pga3d", "pga4d", "pga5d")) -> list[dict]:
    """Rows per standard library: the cold build (an empty disk cache), the same build again
    (every kernel and Rust item from the cache), and the build of the spec with one kernel's
    expression changed; with the load average before the cold build."""
    rows = []
    for lib in libs:
        spec = ROOT / "generated" / f"{lib}.toml"
        with tempfile.TemporaryDirectory(prefix="pgagen-dims-") as tmp:
            env = {"PGAGEN_CACHE_DIR": str(Path(tmp) / "cache")}
            load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
            cold = _build_into(spec, Path(tmp) / "o", env)
            warm_s = _build_into(spec, Path(tmp) / "o", env)
            changed = Path(tmp) / f"{lib}.toml"
            changed.write_text(_one_changed(spec.read_text()))
            again = _build_into(changed, Path(tmp) / "o", env)
        rows.append({"library": lib, "cold_s": round(cold, 1), "target_s": DIM_TARGETS[lib],
                     "warm_s": round(warm_s, 1), "rebuild_one_changed_s": round(again, 1),
                     "rebuild_target_s": REBUILD_TARGET,
                     "load_1min": round(load, 2) if load is not None else None})
    return rows


def by_dim(dims: list[int]) -> list[dict]:
    out = []
    for d in dims:
        t, done = _wall([sys.executable, "-m", "pgagen", "count", MP[0], "--dim", str(d),
                         *MP[1], "--format", "json"])
        row = {"dim": d, "seconds": round(t, 2), "ok": done.returncode == 0}
        if done.returncode == 0:
            row["optimized"] = json.loads(done.stdout)["optimized"]
        out.append(row)
    return out


def run(quick: bool) -> dict:
    res = {"fresh": fresh(), "warm_ms": warm()}
    if not quick:
        res["build"] = build()
        res["build_dims"] = build_dims()
    res["by_dim"] = by_dim([2, 3, 4, 5] if quick else [2, 3, 4, 5, 6, 7, 8])
    return res


def format_text(g: dict) -> str:
    f = g["fresh"]
    lines = ["Generation speed:", "",
             f"- fresh `pgagen gen` (3D motor on unit point, 4 languages): {f['gen_s']:.2f} s vs "
             f"`import sympy, numpy, jinja2` {f['bare_import_s']:.2f} s = {f['ratio']:.2f}× "
             f"(target ≤ {f['target']}×)"]
    for name, w in g["warm_ms"].items():
        lines.append(f"- warm compile_kernel {name}: {w['ms']:.1f} ms (target ≤ {w['target_ms']} ms)")
    if "build" in g:
        lines.append(f"- `pgagen build generated/pga3d.toml`: {g['build']['seconds']:.2f} s "
                     f"(target ≤ {g['build']['target']} s idle)")
    for r in g.get("build_dims", []):
        target = f" (target ≤ {r['target_s']:.0f} s idle)" if r["target_s"] else ""
        lines.append(f"- `pgagen build generated/{r['library']}.toml` cold: {r['cold_s']:.1f} s"
                     f"{target}; warm cache: {r['warm_s']:.1f} s; after one changed kernel: "
                     f"{r['rebuild_one_changed_s']:.1f} s (target < {r['rebuild_target_s']:.0f} s)"
                     f"; load {r['load_1min']}")
    lines += ["", "| d | fresh `pgagen count` M >> P (normalized, unit), s | mul/add |",
              "|---|---|---|"]
    for r in g["by_dim"]:
        ops = r.get("optimized")
        lines.append(f"| {r['dim']} | {r['seconds']:.2f} | "
                     + (f"{ops['mul']}/{ops['add']} |" if ops else "failed |"))
    return "\n".join(lines)
