"""The worked use of docs/jacobians.md: pose estimation from point correspondences by
Gauss-Newton on the residual and left tangent Jacobian of ``withvalue(dleft(M >> P, M))``,
updating M by exp(δ) M with the kernel ``exp(D) * M``.  From a start within 60° and 1 unit
of the true motor, 50 noisy correspondences converge to it in at most 10 iterations."""

from __future__ import annotations

import numpy as np
import pytest

from pgagen.frontend.spec import kernel_spec
from pgagen.optimize import program as prog_mod
from pgagen.optimize.jacobian import compile_any
from pgagen.reference import evaluator as reference

MOTOR = ["1", "e23", "e31", "e12", "e01", "e02", "e03", "e0123"]
EUCLID, IDEAL = ["e23", "e31", "e12"], ["e01", "e02", "e03"]
POINT = ["e032", "e013", "e021"]


@pytest.fixture(scope="module")
def kernels():
    residual = compile_any(kernel_spec("pose", "withvalue(dleft(M >> P, M))", 3,
                                       ["M:motor", "P:point"], ["M:normalized", "P:unit"]))
    update = compile_any(kernel_spec("update", "exp(D) * M", 3,
                                     ["D:bivector", "M:motor"], ["M:normalized"]))
    return residual, update


def _motor(bivector: dict) -> dict:
    """The reference's exp of a bivector, as a motor's coefficients."""
    m = reference.evaluate_named("exp(B)", 3, {"B": bivector}, MOTOR)
    return {b: float(m[i]) for i, b in enumerate(MOTOR)}


def _random_bivector(rng, rot: float, trans: float) -> dict:
    """A bivector whose exp rotates by 2·rot and translates by about 2·trans."""
    u, v = rng.normal(size=3), rng.normal(size=3)
    return {**dict(zip(EUCLID, rot * u / np.linalg.norm(u))),
            **dict(zip(IDEAL, trans * v / np.linalg.norm(v)))}


def _gauss_newton(kernels, m: dict, p: np.ndarray, q: np.ndarray, steps: int = 10):
    """Iterate δ = −(JᵀJ)⁻¹ Jᵀ r, M ← exp(δ) M; the motors after each step."""
    residual, update = kernels
    pts = {"e123": np.ones(len(p)), **{b: p[:, i] for i, b in enumerate(POINT)}}
    rows = [residual.rows.index(b) for b in POINT]
    names = residual.entry_names()
    path = []
    for _ in range(steps):
        out = prog_mod.evaluate(residual.program, {"M": m, "P": pts})
        r = np.stack([out[b] - q[:, i] for i, b in enumerate(POINT)], axis=1).reshape(-1)
        jac = np.stack([np.stack([np.broadcast_to(out[names[i][c]], len(p))
                                  for c in range(6)], axis=1) for i in rows], axis=1)
        delta = -np.linalg.lstsq(jac.reshape(-1, 6), r, rcond=None)[0]
        new = prog_mod.evaluate(update.program, {"D": dict(zip(residual.cols, delta)), "M": m})
        m = {b: float(new[b]) for b in MOTOR}
        path.append((m, float(np.abs(delta).max())))
    return path


@pytest.mark.parametrize("trial", range(4))
def test_pose_from_fifty_noisy_correspondences_converges(kernels, trial):
    rng = np.random.default_rng(100 + trial)
    truth = _motor(_random_bivector(rng, rng.uniform(0, 1), rng.uniform(0, 1)))
    p = rng.uniform(-2, 2, size=(50, 3))
    pts = {"e123": np.ones(50), **{b: p[:, i] for i, b in enumerate(POINT)}}
    exact = reference.evaluate_named("M >> P", 3, {"M": truth, "P": pts}, POINT).T
    q = exact + rng.normal(scale=0.01, size=exact.shape)
    # a start within 60° (|δ_rot| = π/6) and 1 unit (|δ_trans| = 1/2) of the truth
    kick = _motor(_random_bivector(rng, np.pi / 6 * rng.uniform(0.5, 1), 0.5))
    start = reference.evaluate_named("A * B", 3, {"A": kick, "B": truth}, MOTOR)
    path = _gauss_newton(kernels, {b: float(start[i]) for i, b in enumerate(MOTOR)}, p, q)
    final, last_step = path[-1]
    got = np.array([final[b] for b in MOTOR])
    want = np.array([truth[b] for b in MOTOR])
    assert last_step < 1e-9                                   # converged
    assert min(np.abs(got - want).max(), np.abs(got + want).max()) < 0.01
    start_err = min(np.abs(np.array([start[i] for i in range(8)]) - want).max(),
                    np.abs(np.array([start[i] for i in range(8)]) + want).max())
    assert start_err > 0.1                                    # it had somewhere to go
