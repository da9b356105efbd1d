"""Budgets (pgagen.budget): a blow-up stops within its limit with one line naming the
budget and the option; the cheap checks come first; the former slow cases are exact.

Stopping is asserted against the limit plus start-up slack, never how fast normal work is."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from pgagen import budget
from pgagen.frontend.names import camel
from pgagen.optimize.kernel import KernelSpec, compile_kernel

SLACK = 45.0        # interpreter start-up and imports on a loaded 2-core machine


def pgagen(*args, cwd: Path, timeout: float = 300) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "pgagen", *args], capture_output=True,
                       text=True, cwd=cwd, timeout=timeout)
    return r, time.monotonic() - t0


def one_line(r: subprocess.CompletedProcess) -> str:
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pgagen: error:"), r.stderr
    return lines[0]


def test_time_budget_interrupts_a_busy_loop():
    t0 = time.monotonic()
    with pytest.raises(budget.BudgetExceeded, match="--timeout"):
        with budget.time_budget(0.3):
            while True:
                sum(range(1000))
    assert time.monotonic() - t0 < 0.3 + 5


def test_budget_exceeded_is_not_swallowed_by_except_exception():
    with pytest.raises(budget.BudgetExceeded):
        with budget.time_budget(0.2):
            try:
                while True:
                    pass
            except Exception:           # noqa: BLE001 - what engine code might do
                pytest.fail("the budget was swallowed")


def test_timeout_stops_a_blow_up_within_its_limit(tmp_path):
    """`A * B * A * B * ...` of 6D multivectors expands for minutes; --timeout 3 stops it."""
    expr = " * ".join(["A", "B"] * 4)
    r, took = pgagen("count", expr, "--dim", "6", "--in", "A:multivector", "--in",
                     "B:multivector", "--timeout", "3", "--max-terms", "100000000",
                     cwd=tmp_path)
    msg = one_line(r)
    assert "time budget of 3 s" in msg and "--timeout" in msg
    assert took < 3 + SLACK


def test_conventions_run_under_the_time_budget(tmp_path):
    """`pgagen conventions` derives (every identity in every dimension): it takes --timeout
    like the other deriving commands and stops with the budget's one line."""
    r, took = pgagen("conventions", "--dims", "1-8", "--timeout", "0.5", cwd=tmp_path)
    msg = one_line(r)
    assert "time budget of 0.5 s" in msg and "--timeout" in msg
    assert took < 0.5 + SLACK


def test_size_budget_stops_a_blow_up(tmp_path):
    r, _ = pgagen("count", " * ".join(["A", "B"] * 4), "--dim", "6", "--in",
                  "A:multivector", "--in", "B:multivector", "--timeout", "600", cwd=tmp_path)
    msg = one_line(r)
    assert "expression-size budget" in msg and "--max-terms" in msg
    r, _ = pgagen("count", "A * B * A", "--dim", "3", "--in", "A:multivector", "--in",
                  "B:multivector", "--max-terms", "50", cwd=tmp_path)
    assert "--max-terms" in one_line(r)


def test_build_timeout_stops_the_workers_and_writes_nothing(tmp_path):
    slow = "".join(f'[[kernel]]\nname = "k{i}"\nexpr = "{" * ".join(["A", "B"] * (3 + i))}"\n'
                   'in = ["A:multivector", "B:multivector"]\n' for i in range(6))
    (tmp_path / "lib.toml").write_text('[library]\nname = "lib"\ndim = 6\n' + slow)
    r, took = pgagen("build", "lib.toml", "--timeout", "3", "--max-terms", "100000000",
                     cwd=tmp_path)
    msg = one_line(r)
    assert "--timeout" in msg
    assert took < 3 + SLACK
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lib.toml"]


@pytest.mark.parametrize("dim", ["1000", "0", "-1", "9", "3.7", "x", "1e3"])
def test_dim_is_checked_before_any_work(tmp_path, dim):
    r, took = pgagen("count", "A", "--dim", dim, "--in", "A:multivector", cwd=tmp_path)
    assert "--dim" in one_line(r)
    assert took < SLACK


@pytest.mark.parametrize("value", ["0", "-3", "nan", "inf", "x"])
def test_budget_options_are_validated(tmp_path, value):
    r, _ = pgagen("count", "A", "--dim", "3", "--in", "A:motor", "--timeout", value,
                  cwd=tmp_path)
    assert "--timeout" in one_line(r)


def test_overflow_is_one_line(tmp_path):
    r, _ = pgagen("gen", "1e300*1e300*M", "--dim", "3", "--in", "M:motor", "--out", "o",
                  cwd=tmp_path)
    assert "out of range" in one_line(r)
    assert list(tmp_path.iterdir()) == []


# -- the former slow cases: exact and within the default budget ----------------------------

def _run_python(kernel, args):
    """Evaluate a compiled kernel through its emitted Python module (inputs as the module's
    NamedTuples of their kinds)."""
    import importlib.util
    import tempfile

    from pgagen.emit.library import render_library

    files = render_library([kernel], "m", ["python"], "double", "test")
    with tempfile.TemporaryDirectory() as d:
        (Path(d) / "m.py").write_text(files["m.py"])
        spec = importlib.util.spec_from_file_location("_budget_m", Path(d) / "m.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        kinds = [i.kind for i in kernel.ctx.inputs.values()]
        typed = [getattr(mod, camel(kd))(*a) for kd, a in zip(kinds, args)]
        return np.array(mod.kernel(*typed), dtype=float)


def test_four_fold_sandwich_of_a_general_motor_is_the_motor():
    """M >> M >> M >> M = M (M M M⁻¹ = M) for a general, unnormalized 3D motor."""
    k = compile_kernel(KernelSpec("kernel", "M >> M >> M >> M", 3, [("M", "motor")]))
    rng = np.random.default_rng(3)
    fields = k.ctx.inputs["M"].fields
    out = [b.name for b in k.out_fields]           # the Python module returns its kind
    assert set(out) <= set(fields)
    for _ in range(3):
        m = rng.normal(size=len(fields))
        got = _run_python(k, [m])
        want = [dict(zip(fields, m))[b] for b in out]
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9)
    assert len(out) == len(fields)


def test_general_4d_motor_sandwich_matches_the_reference():
    """V X V⁻¹ for a random (not normalized, not a versor) 4D even element on a point,
    against the reference evaluator's own inverse."""
    from pgagen.reference import evaluator as R

    k = compile_kernel(KernelSpec("kernel", "M >> P", 4, [("M", "motor"), ("P", "point")]))
    alg = R.algebra(4)
    rng = np.random.default_rng(5)
    mf, pf = k.ctx.inputs["M"].fields, k.ctx.inputs["P"].fields
    for _ in range(3):
        m, p = rng.normal(size=len(mf)), rng.normal(size=len(pf))
        M = alg.from_named(dict(zip(mf, m)))
        P = alg.from_named(dict(zip(pf, p)))
        want = alg.to_named(alg.sandwich(M, P), [b.name for b in k.out_fields])
        got = _run_python(k, [m, p])
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9 * max(1, np.max(np.abs(want))))


def test_division_of_general_4d_multivectors_is_exact():
    """(A / B) B = A for random 4D multivectors (Hitzer–Sangwine with sub-kernels), checked
    with the reference evaluator's geometric product."""
    from pgagen.reference import evaluator as R

    k = compile_kernel(KernelSpec("kernel", "A / B", 4, [("A", "multivector"),
                                                          ("B", "multivector")]))
    alg = R.algebra(4)
    rng = np.random.default_rng(8)
    fa, fb = k.ctx.inputs["A"].fields, k.ctx.inputs["B"].fields
    out = [b.name for b in k.out_fields]
    for _ in range(3):
        a, b = rng.normal(size=len(fa)), rng.normal(size=len(fb))
        q = alg.from_named(dict(zip(out, _run_python(k, [a, b]))))
        back = alg.to_named(alg.gp(q, alg.from_named(dict(zip(fb, b)))), fa)
        assert np.allclose(back, a, rtol=1e-8, atol=1e-8)
