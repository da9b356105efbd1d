"""`pgagen bench` (issue 5): structure of its json, and its counts = those of `pgagen count`.

No timing is asserted: only that the three C loops ran, gave positive times and agreed.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys

import pytest

from pgagen.bench import STATUSES, format_text
from pgagen.cli import main

POINTS = 20000

#: the published anchors (DESIGN.md §6, issue 5), typed here a second time
ANCHORS = {
    "motor_unit_point": {"mul": 21, "add": 18},
    "motor_point": {"mul": 25, "add": 18},
    "motor_direction": {"mul": 18, "add": 12},
    "motor_plane": {"mul": 26, "add": 18},
    "motor_line": {"mul": 60, "add": 44},
    "motor_motor": {"mul": 48, "add": 40},
    "rotor_rotor": {"mul": 16, "add": 12},
    "join_unit_points": {"mul": 6, "add": 6},
    "line_through_point": {"mul": 29},
    "gp_full": {"mul": 192, "add": 176},
    "exp_bivector": {"mul": 17, "add": 8, "div": 2, "sqrt": 1, "calls": 2},
    "log_motor": {"mul": 14, "add": 5, "div": 1, "sqrt": 1, "calls": 1},
    "sqrt_motor": {"mul": 21, "add": 6},
    "normalize_motor": {"mul": 21, "add": 5},
    "motor_unit_point_batch": {"mul": 9, "add": 9},
    "motor_unit_point_2d_batch": {"mul": 4, "add": 4},
    "motor_unit_point_4d_batch": {"mul": 16, "add": 16},
}
OTHER = {"nested_sandwich", "motor_unit_point_2d", "motor_unit_point_4d", "motor_line_2d",
         "motor_hyperplane_4d"}
ROW_KEYS = {"id", "kernel", "expr", "dim", "inputs", "assume", "batch", "count_args", "naive",
            "optimized", "setup", "per_element", "target", "target_text", "source", "status"}
NOT_COMPARED = {"mul", "add", "neg", "div", "sqrt", "select"}


@pytest.fixture(scope="module")
def result() -> dict:
    if shutil.which("gcc") is None:
        pytest.skip("gcc not installed")
    done = subprocess.run([sys.executable, "-m", "pgagen", "bench", "--points", str(POINTS),
                           "--format", "json"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _value(ops, key):
    if key == "calls":
        return sum(v for k, v in ops.items() if k not in NOT_COMPARED)
    return ops.get(key, 0)


def test_count_rows_structure(result):
    assert set(result) == {"counts", "timings"}
    rows = result["counts"]
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids))
    assert set(ids) == set(ANCHORS) | OTHER
    by_id = {r["id"]: r for r in rows}
    for r in rows:
        assert set(r) == ROW_KEYS, r["id"]
        assert r["status"] in STATUSES
        for key in ("naive", "optimized"):
            assert {"mul", "add", "neg", "div", "sqrt"} <= set(r[key])
        if r["batch"]:
            assert r["setup"]["mul"] > 0 and r["per_element"]["mul"] > 0
        else:
            assert r["setup"] is None and r["per_element"] is None
        if r["id"] in ANCHORS:
            assert r["target"] == ANCHORS[r["id"]], r["id"]
        # the status follows from the counts and the target
        got = r["per_element"] if r["batch"] else r["optimized"]
        if r["target"] is None:
            assert r["status"] == "reported"
        else:
            diffs = [_value(got, k) - v for k, v in r["target"].items()]
            want = ("missed" if max(diffs) > 0 else "beaten" if min(diffs) < 0 else "met")
            assert r["status"] == want, r["id"]
    single = by_id["motor_unit_point"]["optimized"]
    assert by_id["nested_sandwich"]["target"] == {"mul": 2 * single["mul"],
                                                  "add": 2 * single["add"]}
    assert {by_id[i]["dim"] for i in ("motor_unit_point_2d", "motor_unit_point_4d")} == {2, 4}
    # the anchors this generator reaches (README): they must not regress silently
    for i in ("motor_unit_point", "motor_point", "motor_direction", "motor_plane",
              "motor_line", "motor_motor", "rotor_rotor", "join_unit_points",
              "line_through_point", "gp_full", "nested_sandwich", "exp_bivector",
              "log_motor", "sqrt_motor", "motor_unit_point_batch",
              "motor_unit_point_2d_batch", "motor_unit_point_4d_batch"):
        assert by_id[i]["status"] in ("met", "beaten"), i
    # normalize: 21 mul as published, 10 add (the least an exact normalization needs, README)
    norm = by_id["normalize_motor"]["optimized"]
    assert (norm["mul"], norm["add"], norm["div"], norm["sqrt"]) == (21, 10, 1, 1)


def test_count_rows_agree_with_pgagen_count(result, capsys):
    for r in result["counts"]:
        args = ["count", r["expr"], "--dim", str(r["dim"])]
        for x in r["inputs"]:
            args += ["--in", x]
        for x in r["assume"]:
            args += ["--assume", x]
        if r["batch"]:
            args.append("--batch")
        args += ["--format", "json"]
        assert args == r["count_args"]
        assert main(args) == 0
        counted = json.loads(capsys.readouterr().out)
        assert counted["naive"] == r["naive"], r["id"]
        assert counted["optimized"] == r["optimized"], r["id"]
        if r["batch"]:
            assert counted["setup"] == r["setup"], r["id"]
            assert counted["per_element"] == r["per_element"], r["id"]
        else:
            assert "per_element" not in counted


def test_timings_structure(result):
    t = result["timings"]
    assert t["points"] == POINTS and t["reps"] >= 1
    assert t["builds"][0] == "-O2 -std=c99"
    assert all(b.startswith("-O2 -std=c99") for b in t["builds"])
    assert t["kernel"]["per_element"]["mul"] == 9 and t["kernel"]["per_element"]["add"] == 9
    assert len(t["motor"]) == 8
    assert abs(sum(x * x for x in t["motor"][:4]) - 1) < 1e-12      # a normalized motor
    res = t["results"]
    assert sorted((r["build"], r["scalar"]) for r in res) == sorted(
        (b, s) for b in t["builds"] for s in ("float", "double"))
    for r in res:
        assert r["points"] == POINTS
        ns = r["ns_per_point"]
        assert set(ns) == {"single", "batch", "affine"}
        assert all(v > 0 and math.isfinite(v) for v in ns.values())
        for k in ("single", "batch"):
            assert r["ratio_to_affine"][k] == pytest.approx(ns[k] / ns["affine"])
            assert r["max_diff"][k] <= r["tolerance"]
        # equal work: the same points came out of all three loops
        c = r["checksum"]
        assert c["single"] == pytest.approx(c["affine"], rel=1e-4)
        assert c["batch"] == pytest.approx(c["affine"], rel=1e-4)
        assert len(r["samples"]) == 3 and r["reference_error"] <= r["tolerance"]
        assert r["agree"]
    assert t["agree"]


def test_text_format(result):
    text = format_text(result)
    assert "| kernel | naive | optimized | published target | status |" in text
    assert "| normalized motor on unit point | " in text
    assert "single / affine" in text and "`-O2 -std=c99`" in text
    for r in result["counts"]:
        assert f"| {r['kernel']} |" in text
