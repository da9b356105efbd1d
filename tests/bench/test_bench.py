"""`pgagen bench`: structure of its json, the rows' agreement and ratios, and
its counts = those of `pgagen count`.

No timing is asserted (speed targets live in bench/, not in tests): only that every row ran
in every language, gave positive finite times, agreed with the other forms of the same work,
and that each ratio is its time over the C float SoA affine loop of the same run.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys

import pytest

from pgagen.bench import load
from pgagen.cli import main

STATUSES = load("counts").STATUSES
format_text = load("harness").format_text
add_ratios = load("harness").add_ratios
report = load("report")
ROWS = {"affine_soa", "points_batch", "points_single", "motor_per_point", "motor_motor",
        "motor_motor_chain", "lines_batch", "lines_single", "planes_batch"}
PY_ROWS = {"points_batch", "motor_per_point", "motor_motor", "lines_batch", "planes_batch"}
TIMING_KEYS = {"row", "lang", "scalar", "n", "ns", "ratio", "spread"}

#: the published anchors (docs/design.md §6), typed here a second time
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
    "normalize_motor": {"mul": 21, "add": 10},     # docs/design.md §6: the floor of this counting
    "motor_unit_point_batch": {"mul": 9, "add": 9},
    "motor_unit_point_2d_batch": {"mul": 4, "add": 4},
    "motor_unit_point_4d_batch": {"mul": 16, "add": 16},
}
OTHER = {"nested_sandwich", "motor_unit_point_2d", "motor_unit_point_4d", "motor_line_2d",
         "motor_hyperplane_4d"}
#: the derivative kernels' rows (docs/jacobians.md) carry the counts of their alternatives
JACOBIAN_ROWS = {"jacobian_left": {"mul": 27}, "jacobian_right": {"mul": 54},
                 "jacobian_point": {"mul": 21}}
ROW_KEYS = {"id", "kernel", "expr", "dim", "inputs", "assume", "batch", "count_args", "naive",
            "optimized", "setup", "per_element", "target", "target_text", "source", "status"}
NOT_COMPARED = {"mul", "add", "neg", "div", "sqrt", "select"}


@pytest.fixture(scope="module")
def result() -> dict:
    if shutil.which("gcc") is None:
        pytest.skip("gcc not installed")
    done = subprocess.run([sys.executable, "-m", "pgagen", "bench", "--quick", "--reps", "1",
                           "--no-generation", "--format", "json"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _value(ops, key):
    if key == "calls":
        return sum(v for k, v in ops.items() if k not in NOT_COMPARED)
    return ops.get(key, 0)


def test_count_rows_structure(result):
    assert {"rows", "counts", "machine"} <= set(result)
    rows = result["counts"]
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids))
    assert set(ids) == set(ANCHORS) | OTHER | set(JACOBIAN_ROWS)
    by_id = {r["id"]: r for r in rows}
    for r in rows:
        extra = {"dual", "chain"} & set(r) if r["id"] in JACOBIAN_ROWS else set()
        assert set(r) == ROW_KEYS | extra, r["id"]
        if r["id"] in JACOBIAN_ROWS:
            assert r["target"] == JACOBIAN_ROWS[r["id"]] and "dual" in r
            assert r["optimized"]["mul"] <= r["dual"]["mul"], r["id"]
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
              "log_motor", "sqrt_motor", "normalize_motor", "motor_unit_point_batch",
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


def test_timing_rows(result):
    rows = result["rows"]
    langs = {r["lang"] for r in rows}
    assert {"c", "numpy", "python"} <= langs
    if shutil.which("rustc"):
        assert "rust" in langs
    for lang in langs - {"numpy", "python"}:
        for scalar in ("float", "double"):
            got = {r["row"] for r in rows if r["lang"] == lang and r["scalar"] == scalar}
            assert got >= ROWS, (lang, scalar, ROWS - got)
    for scalar in ("float", "double"):
        assert {r["row"] for r in rows if r["lang"] == "python"
                and r["scalar"] == scalar} >= PY_ROWS
        assert any(r["lang"] == "numpy" and r["row"] == "points_batch"
                   and r["scalar"] == scalar for r in rows)
    ref = [r for r in rows if r["row"] == "affine_soa" and r["lang"] == "c"
           and r["scalar"] == "float" and r["flags"] == "native"]
    assert len(ref) == 1 and ref[0]["ratio"] == 1.0
    for r in rows:
        assert TIMING_KEYS <= set(r), r
        assert r["row"] in ROWS and r["n"] == 4096            # --quick: N = 4096 only
        assert r["ns"] > 0 and math.isfinite(r["ns"]) and r["spread"] >= 0
        assert r["ratio"] == pytest.approx(r["ns"] / ref[0]["ns"])


def test_python_rows_against_numpy(result):
    """Python rows are ratios to the fastest numpy form of the same row, scalar and N (the
    target ≤ 1.1×), beside numpy's rows for points, lines and planes."""
    rows = result["rows"]
    for scalar in ("float", "double"):
        forms = {(r["row"], r["form"]) for r in rows if r["scalar"] == scalar
                 and r["lang"] in ("numpy", "python")}
        assert {("points_batch", "matmul"), ("points_batch", "matmul-rows"),
                ("lines_batch", "matmul"), ("planes_batch", "matmul")} <= forms
        for row in ("points_batch", "lines_batch", "planes_batch"):
            assert {(row, "soa-matmul"), (row, "soa-affine")} <= forms
    for r in rows:
        numpy = [q["ns"] for q in rows if q["lang"] == "numpy" and q["row"] == r["row"]
                 and q["scalar"] == r["scalar"] and q["n"] == r["n"]]
        if r["lang"] == "python" and numpy:
            assert r["vs_numpy"] == pytest.approx(r["ns"] / min(numpy))
            assert r["target"] == 1.1 and r["met"] == (r["vs_numpy"] <= 1.1)
        else:
            assert "vs_numpy" not in r


def test_add_ratios_python_status():
    """Synthetic rows: C against the affine loop, Python against the best numpy form."""
    base = {"flags": "native", "n": 4096}
    rows = [dict(base, row="affine_soa", lang="c", scalar="float", ns=0.5),
            dict(base, row="points_batch", lang="c", scalar="float", ns=0.6),
            dict(base, row="points_batch", lang="numpy", scalar="float", ns=2.0, flags=""),
            dict(base, row="points_batch", lang="numpy", scalar="float", ns=1.6, flags=""),
            dict(base, row="points_batch", lang="python", scalar="float", ns=1.7, flags=""),
            dict(base, row="planes_batch", lang="numpy", scalar="float", ns=1.0, flags=""),
            dict(base, row="planes_batch", lang="python", scalar="float", ns=2.0, flags=""),
            dict(base, row="points_batch", lang="python", scalar="double", ns=3.0, flags="")]
    add_ratios(rows)
    c, np1, np2, py, npl, pyl, py64 = rows[1:]
    assert c["ratio"] == pytest.approx(1.2) and c["target"] == 1.1 and not c["met"]
    assert py["vs_numpy"] == pytest.approx(1.7 / 1.6) and py["met"] and py["target"] == 1.1
    assert py["ratio"] == pytest.approx(3.4)
    assert pyl["vs_numpy"] == pytest.approx(2.0) and not pyl["met"]
    assert "met" not in np1 and "met" not in np2 and "vs_numpy" not in np1
    assert "vs_numpy" not in py64 and "met" not in py64          # no numpy double row


def test_rows_of_the_same_work_agree(result):
    """The C and Rust rows' sampled outputs: every form of the one-motor-on-points work gives
    the same numbers (the harness also refuses a mismatch)."""
    for lang in {r["lang"] for r in result["rows"]} & {"c", "rust"}:
        for scalar, tol in (("float", 1e-4), ("double", 1e-10)):
            pts = [r["check"] for r in result["rows"] if r["lang"] == lang
                   and r["scalar"] == scalar and r["row"] in ("affine_soa", "points_batch",
                                                              "points_single")]
            assert len(pts) >= 3
            assert max(pts) - min(pts) <= tol * max(1.0, abs(pts[0]))


def test_text_format(result):
    text = format_text(result)
    assert "| kernel | naive | optimized | published target | status |" in text
    assert "| normalized motor on unit point | " in text
    assert "| row | lang | flags | scalar | N | form | ns | ratio | spread | target |" in text
    assert "| affine_soa | c | native | float | 4096 | hand-soa |" in text
    for r in result["counts"]:
        assert f"| {r['kernel']} |" in text


def test_bad_options_exit_2(capsys):
    assert main(["bench", "--lang", "cobol"]) == 2
    assert "unknown language" in capsys.readouterr().err


def test_report_tables_follow_the_rows(result):
    """bench/report.py (the README's tables): every row's best C form and its status follow
    from the rows' ratios and targets; Python is compared with numpy of the same scalar."""
    text = report.summary(result)
    rows = result["rows"]
    for name in ROWS - {"affine_soa"}:
        cs = [r for r in rows if r["row"] == name and r["lang"] == "c"
              and r["scalar"] == "float" and r["flags"] == "native"]
        best = min(cs, key=lambda r: r["ns"])
        line = next(ln for ln in text.splitlines() if ln.startswith(f"| {name} | ≤"))
        assert f"| {best['ratio']:.2f} {best['form']} ({best['ns']:.3f} ns" in line
        rust = [r for r in rows if r["row"] == name and r["lang"] == "rust"
                and r["scalar"] == "float"]
        ratio = min([best["ratio"]] + [r["ratio"] for r in rust])
        target = best["target"]
        assert (("| met" in line) == (ratio <= target)), line
        if ratio > target:
            assert f"missed by {ratio / target - 1:.0%}" in line
    for r in rows:
        if r["lang"] == "python" and r["row"] == "points_batch" and r["form"] != "fields":
            same = [q for q in rows if q["lang"] == "python" and q["row"] == r["row"]
                    and q["scalar"] == r["scalar"] and q["n"] == r["n"]
                    and q["form"] == r["form"]]
            if r is not min(same, key=lambda q: q["ns"]):
                continue                        # the table prints each form's best run
            fastest = min(q["ns"] for q in rows if q["lang"] == "numpy"
                          and q["row"] == r.get("numpy_row", r["row"])
                          and q["scalar"] == r["scalar"] and q["n"] == r["n"])
            assert f"{r['ns']:.3f} ({r['ns'] / fastest:.2f}×)" in text
