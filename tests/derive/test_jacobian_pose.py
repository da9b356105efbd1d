"""The worked use of docs/jacobians.md, its Python and C blocks run as they stand there:
pose estimation from point correspondences by Gauss-Newton on the generated residual and
left tangent Jacobian (`generated/pga3d_jacobians`, ``motor_on_point_left``), updating M
by exp(δ) M (``motor_update_left``).  From a start within 60° and 1 unit of the true
motor, 50 noisy correspondences converge to it in at most 10 iterations."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys

import numpy as np
import pytest

from helpers import GENERATED, ROOT, need
from pgagen.reference import evaluator as reference

MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
EUCLID, IDEAL = ["e23", "e31", "e12"], ["e01", "e02", "e03"]
POINT = ["e032", "e013", "e021"]
LIB = GENERATED / "pga3d_jacobians"
TRIALS = range(4)


def _block(lang: str) -> str:
    text = (ROOT / "docs" / "jacobians.md").read_text(encoding="utf-8")
    start = text.index("## A worked use")
    return re.search(rf"```{lang}\n(.*?)```", text[start:], re.S).group(1)


def _motor(bivector: dict) -> np.ndarray:
    """The reference's exp of a bivector, as a motor's coefficients."""
    return np.asarray(reference.evaluate_named("exp(B)", 3, {"B": bivector}, MOTOR), float)


def _bivector(rng, rot: float, trans: float) -> dict:
    """A bivector whose exp rotates by 2·rot and translates by about 2·trans."""
    u, v = rng.normal(size=3), rng.normal(size=3)
    return {**dict(zip(EUCLID, rot * u / np.linalg.norm(u))),
            **dict(zip(IDEAL, trans * v / np.linalg.norm(v)))}


def _problem(trial: int):
    """(truth, start, p, q): a random motor, a start within 60° (|δ_rot| = π/6) and 1
    unit (|δ_trans| = 1/2) of it, 50 points and their images with noise σ = 0.01."""
    rng = np.random.default_rng(100 + trial)
    truth = _motor(_bivector(rng, rng.uniform(0, 1), rng.uniform(0, 1)))
    p = rng.uniform(-2, 2, size=(50, 3))
    pts = {"e123": np.ones(50), **{b: p[:, i] for i, b in enumerate(POINT)}}
    exact = reference.evaluate_named("M >> P", 3, {"M": dict(zip(MOTOR, truth)), "P": pts},
                                     POINT).T
    q = exact + rng.normal(scale=0.01, size=exact.shape)
    kick = _motor(_bivector(rng, np.pi / 6 * rng.uniform(0.5, 1), 0.5))
    start = np.asarray(reference.evaluate_named(
        "A * B", 3, {"A": dict(zip(MOTOR, kick)), "B": dict(zip(MOTOR, truth))}, MOTOR), float)
    return truth, start, p, q


def _distance(m: np.ndarray, truth: np.ndarray) -> float:
    """The largest coefficient difference, M and -M being one motion."""
    return min(np.abs(m - truth).max(), np.abs(m + truth).max())


@pytest.fixture(scope="module")
def pj():
    spec = importlib.util.spec_from_file_location("pga3d_jacobians", LIB / "pga3d_jacobians.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("trial", TRIALS)
def test_python_block_converges(pj, trial, monkeypatch):
    truth, start, p, q = _problem(trial)
    monkeypatch.setitem(sys.modules, "pga3d_jacobians", pj)
    space: dict = {}
    exec(_block("python"), space)                               # the docs' code as written
    assert _distance(start, truth) > 0.1                        # it has somewhere to go
    nine = np.array(space["solve"](pj.Motor(*start), p, q, iterations=9))
    ten = np.array(space["solve"](pj.Motor(*start), p, q, iterations=10))
    assert _distance(ten, truth) < 0.01
    assert np.abs(ten - nine).max() < 1e-9                      # converged by the tenth


MAIN = """
#include <stdio.h>
{block}
static const double p[50][3] = {{{p}}};
static const double q[50][3] = {{{q}}};
int main(void)
{{
    pga3d_jacobians_motor m = {{{start}}}, r;
    r = solve_pose(m, p, q, 50, 10);
    printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\\n",
           r.s, r.e23, r.e31, r.e12, r.e01, r.e02, r.e03, r.e0123);
    return 0;
}}
"""


@need("c")
@pytest.mark.parametrize("trial", TRIALS)
def test_c_block_converges(tmp_path, trial):
    truth, start, p, q = _problem(trial)
    rows = lambda a: ", ".join("{" + ", ".join(repr(float(x)) for x in r) + "}" for r in a)
    source = MAIN.format(block=_block("c"), p=rows(p), q=rows(q),
                         start=", ".join(repr(float(x)) for x in start))
    (tmp_path / "pose.c").write_text(source)
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-I", str(LIB),
                    "pose.c", "-o", "pose", "-lm"], cwd=tmp_path, check=True, timeout=120)
    out = subprocess.run(["./pose"], cwd=tmp_path, capture_output=True, text=True, check=True,
                         timeout=60).stdout
    assert _distance(np.array([float(x) for x in out.split()]), truth) < 0.01
