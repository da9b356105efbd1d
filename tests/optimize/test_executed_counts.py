"""Executed = counted: a counting scalar type in C++ runs the emitted C code of
every kernel of generated/ and the operations it executes equal the manifest's counts — the
general path's ``ops`` when no special case is taken, the ``paths`` entry of the one taken
otherwise.  And no path divides by zero or takes the square root of a negative number: the
closed forms run with FP exceptions enabled (feenableexcept) on their special inputs."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from helpers import COUNT_SAMPLES as SAMPLES, expected_ops as _expected

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
#: every committed library (executed = reported is checked in all of them)
LIBS = sorted(p.parent.name for p in GENERATED.glob("*/manifest.json"))
#: the libraries whose kinds the special inputs of SPECIAL cover (the FP-exception check)
SPECIAL_LIBS = ["pga2d", "pga3d"]
#: kernels whose random samples always take one of their branches: their counts are checked
#: on every path they take, but their general path is not reached by the sampler (none: the
#: closed forms' general paths are the ones random inputs take)
BRANCH_ONLY: set[tuple[str, str]] = set()

pytestmark = pytest.mark.skipif(shutil.which("g++") is None or shutil.which("gcc") is None,
                                reason="gcc/g++ not installed")

COUNTER = r"""
#include <cstdio>
#include <cmath>
#include <cstring>
static long n_mul, n_add, n_neg, n_div, n_cmp, n_call[8];
static int taken[16], n_taken, n_cmps;
static const char *CALLS[8] = {"sqrt", "sin", "cos", "acos", "atan2", "atan", "abs", 0};
struct Cnt {
    double v;
    Cnt(double x = 0.0) : v(x) {}
};
static inline Cnt operator+(Cnt a, Cnt b) { ++n_add; return Cnt(a.v + b.v); }
static inline Cnt operator-(Cnt a, Cnt b) { ++n_add; return Cnt(a.v - b.v); }
static inline Cnt operator*(Cnt a, Cnt b) { ++n_mul; return Cnt(a.v * b.v); }
static inline Cnt operator/(Cnt a, Cnt b) { ++n_div; return Cnt(a.v / b.v); }
static inline Cnt operator-(Cnt a) { ++n_neg; return Cnt(-a.v); }
static inline bool cmp(bool r) {
    ++n_cmp;
    if (r && n_taken < 16) taken[n_taken++] = n_cmps;
    ++n_cmps;
    return r;
}
static inline bool operator<(Cnt a, Cnt b) { return cmp(a.v < b.v); }
static inline bool operator>(Cnt a, Cnt b) { return cmp(a.v > b.v); }
static inline Cnt sqrt(Cnt a) { ++n_call[0]; return Cnt(std::sqrt(a.v)); }
static inline Cnt sin(Cnt a) { ++n_call[1]; return Cnt(std::sin(a.v)); }
static inline Cnt cos(Cnt a) { ++n_call[2]; return Cnt(std::cos(a.v)); }
static inline Cnt acos(Cnt a) { ++n_call[3]; return Cnt(std::acos(a.v)); }
static inline Cnt atan2(Cnt a, Cnt b) { ++n_call[4]; return Cnt(std::atan2(a.v, b.v)); }
static inline Cnt atan(Cnt a) { ++n_call[5]; return Cnt(std::atan(a.v)); }
static inline Cnt fabs(Cnt a) { ++n_call[6]; return Cnt(std::fabs(a.v)); }
static void reset() {
    n_mul = n_add = n_neg = n_div = n_cmp = 0; n_taken = n_cmps = 0;
    std::memset(n_call, 0, sizeof n_call);
}
static void report(const char *name) {
    std::printf("{\"name\": \"%s\", \"mul\": %ld, \"add\": %ld, \"neg\": %ld, \"div\": %ld, "
                "\"select\": %ld", name, n_mul, n_add, n_neg, n_div, n_cmp);
    for (int i = 0; CALLS[i]; ++i) std::printf(", \"%s\": %ld", CALLS[i], n_call[i]);
    std::printf(", \"taken\": [");
    for (int i = 0; i < n_taken; ++i) std::printf("%s%d", i ? ", " : "", taken[i]);
    std::printf("]}\n");
}
"""


def _field(blade: str) -> str:
    return "s" if blade == "1" else blade


def _setter(var: str, kind: str, fields: list[str], ctype: str, cursor: list[int]) -> list[str]:
    """C++ lines declaring input ``var`` from the value array x (consumed at cursor)."""
    if kind == "scalar":
        cursor[0] += 1
        return [f"    Cnt {var} = Cnt(x[{cursor[0] - 1}]);"]
    lines = [f"    {ctype} {var};"]
    for f in fields:
        lines.append(f"    {var}.{_field(f)} = Cnt(x[{cursor[0]}]);")
        cursor[0] += 1
    return lines


def _harness(manifest: dict) -> tuple[str, list[dict]]:
    """The C++ body: one function per kernel (and per batch setup/apply), and main calling
    each on SAMPLES random inputs read from stdin."""
    prefix = manifest["prefix"]
    runs, lines = [], []
    for k in manifest["kernels"]:
        cur = [0]
        body = []
        for i, inp in enumerate(k["inputs"]):
            ctype = k["symbols"]["c"]["input_types"][i].replace("double", "Cnt")
            body += _setter(f"a{i}", inp["kind"], inp["fields"], ctype, cur)
        args = ", ".join(f"a{i}" for i in range(len(k["inputs"])))
        name = f"run_{len(runs)}"
        lines += [f"static void {name}(const double *x) {{"] + body + [
            "    reset();", f"    (void){k['symbols']['c']['function']}({args});",
            f'    report("{k["name"]}");', "}"]
        runs.append({"fn": name, "n": cur[0], "ops": k["ops"], "paths": k.get("paths", []),
                     "name": k["name"]})
    by_name = {k["name"]: k for k in manifest["kernels"]}
    for b in manifest.get("batch", []):
        k = by_name[b["name"]]
        sym = b["symbols"]["c"]
        cur = [0]
        ins = {i["name"]: (n, i) for n, i in enumerate(k["inputs"])}
        body = []
        for nm in b["setup_inputs"]:
            n, inp = ins[nm]
            body += _setter(f"a{n}", inp["kind"], inp["fields"],
                            k["symbols"]["c"]["input_types"][n], cur)
        sargs = ", ".join(f"a{ins[nm][0]}" for nm in b["setup_inputs"])
        name = f"run_{len(runs)}"
        lines += [f"static void {name}(const double *x) {{"] + body + [
            "    reset();", f"    (void){sym['setup']}({sargs});",
            f'    report("{b["name"]}_setup");', "}"]
        runs.append({"fn": name, "n": cur[0], "ops": b["setup_ops"], "paths": [],
                     "name": f"{b['name']}_setup"})
        cur = [0]
        body = [f"    {sym['setup_type']} S;"]
        for f in b["setup_fields"]:
            body.append(f"    S.{f} = Cnt(x[{cur[0]}]);")
            cur[0] += 1
        for nm in b["element_inputs"]:
            n, inp = ins[nm]
            body += _setter(f"a{n}", inp["kind"], inp["fields"],
                            k["symbols"]["c"]["input_types"][n], cur)
        eargs = ", ".join(f"a{ins[nm][0]}" for nm in b["element_inputs"])
        name = f"run_{len(runs)}"
        lines += [f"static void {name}(const double *x) {{"] + body + [
            "    reset();", f"    (void){sym['apply']}(S, {eargs});",
            f'    report("{b["name"]}_apply");', "}"]
        runs.append({"fn": name, "n": cur[0], "ops": b["per_element_ops"], "paths": [],
                     "name": f"{b['name']}_apply"})
    width = max(r["n"] for r in runs)
    lines += ["int main() {", f"    double x[{max(width, 1)}];",
              f"    for (int s = 0; s < {SAMPLES}; ++s) {{"]
    for r in runs:
        lines += [f"        for (int i = 0; i < {r['n']}; ++i) "
                  "if (std::scanf(\"%lf\", &x[i]) != 1) return 1;",
                  f"        {r['fn']}(x);"]
    lines += ["    }", "    return 0;", "}"]
    del prefix
    return "\n".join(lines) + "\n", runs


def _counted_header(lib: str) -> str:
    """The emitted C header with its scalar type replaced by the counting type."""
    text = (GENERATED / lib / f"{lib}.h").read_text()
    return re.sub(r"\bdouble\b", "Cnt", text)


@pytest.mark.parametrize("lib", LIBS)
def test_executed_ops_equal_reported(tmp_path, lib):
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    body, runs = _harness(manifest)
    (tmp_path / f"{lib}.h").write_text(_counted_header(lib))
    src = tmp_path / "count.cpp"
    src.write_text(COUNTER + f'#include "{lib}.h"\n' + body)
    exe = tmp_path / "count"
    subprocess.run(["g++", "-std=c++17", "-O0", "-w", "-I", str(tmp_path), str(src), "-o",
                    str(exe)], check=True, capture_output=True, timeout=600)
    rng = np.random.default_rng(13)
    values = []
    for _ in range(SAMPLES):
        for r in runs:
            values += list(rng.normal(size=r["n"]))
    out = subprocess.run([str(exe)], input=" ".join(repr(float(v)) for v in values),
                         capture_output=True, text=True, check=True, timeout=600).stdout
    rows = [json.loads(line) for line in out.splitlines()]
    assert len(rows) == SAMPLES * len(runs)
    general_seen, mismatches, checked = set(), [], 0
    for n, row in enumerate(rows):
        run = runs[n % len(runs)]
        want = _expected(run, row["taken"])
        if want is None:
            continue
        checked += 1
        if not row["taken"]:
            general_seen.add(run["name"])
        got = {k: v for k, v in row.items() if k not in ("name", "taken") and v}
        exp = {k: v for k, v in want.items() if v}
        if got != exp:
            mismatches.append((run["name"], row["taken"], exp, got))
    assert mismatches == []
    # every kernel ran its general path at least once (the claim under test)
    assert {r["name"] for r in runs} - general_seen == {
        name for lib_, name in BRANCH_ONLY if lib_ == lib}
    assert checked >= len(runs) * SAMPLES // 2


# -- no division by zero, no sqrt of a negative number on any path ----------------------------

FPE_MAIN = r"""
#define _GNU_SOURCE
#include <fenv.h>
#include <stdio.h>
#include "{lib}.h"
int main(void)
{{
    feenableexcept(FE_DIVBYZERO | FE_INVALID);
{calls}
    puts("done");
    return 0;
}}
"""


def _motor(**kw) -> dict:
    return {"1": 1.0, **kw}


#: special inputs of the closed forms: zero bivectors, pure translations, the identity
SPECIAL = {
    "bivector": [{}, {"e01": 0.5, "e02": -1.0}, {"e02": 2.0}, {"e12": 1e-9}],
    "motor": [_motor(), _motor(e01=-0.25, e02=0.5), _motor(e02=1.5), {"1": -1.0}],
}


def _fpe_calls(manifest: dict) -> list[str]:
    calls = []
    for k in manifest["kernels"]:
        kinds = [i["kind"] for i in k["inputs"]]
        if not k.get("paths") or any(kd not in SPECIAL and kd != "scalar" for kd in kinds):
            continue
        c = k["symbols"]["c"]
        special = dict(SPECIAL)
        if "sqrt(" in k["expr"]:
            # sqrt(-1) has no unique answer (every half-turn squares to -1): eq. (90)'s
            # (1 + M)/|1 + M| is 0/0 there, outside the kernel's domain
            special["motor"] = [m for m in SPECIAL["motor"] if m != {"1": -1.0}]
        n_cases = max(len(special[kd]) for kd in kinds if kd in special)
        for case in range(n_cases):
            args = []
            for i, inp in enumerate(k["inputs"]):
                if inp["kind"] == "scalar":
                    args.append("0.5")
                    continue
                vals = special[inp["kind"]][case % len(special[inp["kind"]])]
                if 2 == manifest["algebra"]["dim"]:
                    vals = {b: v for b, v in vals.items() if b in inp["fields"]}
                init = ", ".join(repr(float(vals.get(f, 0.0))) for f in inp["fields"])
                args.append(f"({c['input_types'][i]}){{ {init} }}")
            calls.append(f'    puts("{k["name"]} case {case}"); fflush(stdout);\n'
                         f"    (void){c['function']}({', '.join(args)});")
    return calls


@pytest.mark.parametrize("lib", SPECIAL_LIBS)
def test_no_fp_exception_on_special_inputs(tmp_path, lib):
    """exp(0) used to divide 0/0 on its discarded series path; now the series and the
    general formula are branches, so with FE_DIVBYZERO | FE_INVALID trapping every closed
    form runs its special inputs to the end."""
    manifest = json.loads((GENERATED / lib / "manifest.json").read_text())
    calls = _fpe_calls(manifest)
    assert len(calls) >= 8
    src = tmp_path / "fpe.c"
    src.write_text(FPE_MAIN.format(lib=lib, calls="\n".join(calls)))
    exe = tmp_path / "fpe"
    subprocess.run(["gcc", "-std=c99", "-O1", "-I", str(GENERATED / lib), str(src), "-o",
                    str(exe), "-lm"], check=True, capture_output=True, timeout=300)
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    last = r.stdout.strip().splitlines()[-1:]
    assert r.returncode == 0 and last == ["done"], f"signal {-r.returncode} in {last}"
