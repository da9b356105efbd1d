"""Every dimension first-class: the kinds of R(d,0,1) for d = 2..5 (docs/design.md §5), the
sampler's normalized elements, the Study-number normalize (De Keninck and Roelfs,
*Normalization, Square Roots, and the Exponential and Logarithmic Maps in Geometric Algebras
of Less than 6D*), builds that report every failing kernel, GLSL vec4 forms only where a
value fits, and the profiles' log contract — all checked against the reference evaluator."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pgagen.cli import main
from pgagen.core.kinds import kind_blades
from pgagen.core.profiles import algebra as profile_algebra
from pgagen.optimize import program
from pgagen.optimize.kernel import KernelSpec, compile_kernel
from pgagen.reference import evaluator as reference
from pgagen.verify import sample_inputs, verify_dir


def _grades(d: int, kind: str) -> set[int]:
    return {b.grade for b in kind_blades(profile_algebra(d), kind)}


@pytest.mark.parametrize("d", [2, 3, 4, 5])
def test_flats_are_named_by_their_own_dimension(d):
    """point = grade d, line = d-1, plane = d-2 (d >= 3), space = d-3 (d >= 5),
    hyperplane = 1: the flats of each dimension."""
    assert _grades(d, "point") == {d} and _grades(d, "line") == {d - 1}
    assert _grades(d, "hyperplane") == {1}
    if d >= 3:
        assert _grades(d, "plane") == {d - 2}
    if d >= 5:
        assert _grades(d, "space") == {d - 3}


@pytest.mark.parametrize("d, n", [(2, 2), (3, 4), (4, 8), (5, 16)])
def test_rotor_is_the_even_euclidean_subalgebra(d, n):
    """A rotor holds every rotation: 2^(d-1) blades, in 4D 1, the six bivectors and e1234
    (a double rotation exp(a e12 + b e34) has an e1234 part, sin a sin b)."""
    blades = kind_blades(profile_algebra(d), "rotor")
    assert len(blades) == n
    assert all(b.grade % 2 == 0 and not b.mask & 1 for b in blades)
    if d == 4:
        R = reference.algebra(4)
        rot = R.exp(R.from_named({"e12": 0.7, "e34": -0.4}))
        names = [b.name for b in blades]
        assert R.outside(rot, names) == 0.0
        assert np.isclose(R.to_named(rot, ["e1234"])[0], np.sin(0.7) * np.sin(-0.4))


def _manifest(tmp_path: Path, d: int, kind: str, assume: str) -> dict:
    out = tmp_path / f"{kind}{d}"
    assert main(["gen", "V", "--dim", str(d), "--in", f"V:{kind}", "--assume",
                 f"V:{assume}", "--lang", "python", "--out", str(out), "--name", "t"]) == 0
    return json.loads((out / "manifest.json").read_text())


@pytest.mark.parametrize("d", [2, 3, 4, 5])
@pytest.mark.parametrize("kind", ["rotor", "translator", "motor"])
def test_sampled_normalized_versors_satisfy_the_full_ideal(tmp_path, d, kind):
    """A normalized versor sample lies in its kind and satisfies every coefficient of
    V Ṽ = 1 (the normalization ideal, not only its scalar part), and V X Ṽ keeps a vector
    a vector: a rigid motion, in every d."""
    man = _manifest(tmp_path, d, kind, "normalized")
    vals = sample_inputs(man["kernels"][0], man["algebra"], 24, np.random.default_rng(3))
    R = reference.algebra(d)
    V = R.from_named(vals["V"])
    np.testing.assert_allclose(R.gp(V, R.reverse(V)), R.scalar(np.ones(24)), atol=1e-9)
    x = R.from_named({f"e{i}": np.full(24, 0.3 * i - 0.5) for i in range(d + 1)})
    moved = R.gp(R.gp(V, x), R.reverse(V))
    assert np.abs(moved[R.grades != 1]).max() < 1e-9


@pytest.mark.parametrize("d, kind", [(4, "plane"), (5, "plane"), (5, "space"), (4, "line")])
def test_sampled_flats_are_blades(tmp_path, d, kind):
    """A normalized flat of grade k is a meet of k hyperplanes: A ∧ A = 0 and ‖A‖ = 1 (a random
    4D bivector is no plane: it has an e1234 part in A ∧ A)."""
    man = _manifest(tmp_path, d, kind, "normalized")
    vals = sample_inputs(man["kernels"][0], man["algebra"], 24, np.random.default_rng(5))
    R = reference.algebra(d)
    A = R.from_named(vals["V"])
    assert np.abs(R.wedge(A, A)).max() < 1e-12
    np.testing.assert_allclose(R.gp(A, R.reverse(A))[0], 1.0, rtol=1e-12)


def _run(expr: str, d: int, inputs, values, assume=(), profile=None) -> dict:
    spec = KernelSpec("k", expr, d, list(inputs), list(assume),
                      **({"profile": profile} if profile else {}))
    k = compile_kernel(spec)
    got = program.evaluate(k.program, values)
    return {b.name: np.asarray(got[b.name], dtype=float) for b in k.out_blades}


@pytest.mark.parametrize("kind", ["motor", "rotor", "plane"])
def test_normalize_4d_is_the_study_number_inverse_square_root(kind):
    """normalize in 4D: A Ã = α + W with W² scalar; the closed form gives N Ñ = 1 exactly
    and equals the reference's (α + W)^(-1/2) A on random elements."""
    R = reference.algebra(4)
    rng = np.random.default_rng(11)
    names = [b.name for b in kind_blades(profile_algebra(4), kind)]
    vals = {b: rng.normal(size=16) for b in names}
    got = _run("normalize(A)", 4, [("A", kind)], {"A": vals})
    N = R.from_named({b: got.get(b, np.zeros(16)) for b in R.names})
    np.testing.assert_allclose(R.gp(N, R.reverse(N)), R.scalar(np.ones(16)), atol=1e-12)
    want = R.normalize(R.from_named(vals))
    np.testing.assert_allclose(N, want, atol=1e-12)


def test_build_reports_every_failing_kernel_and_writes_nothing(tmp_path, capsys):
    spec = tmp_path / "bad.toml"
    spec.write_text('[library]\nname = "bad"\ndim = 3\nlangs = ["python"]\nout = "bad"\n'
                    '[[kernel]]\nname = "a"\nexpr = "A * B"\nin = ["A:motor", "B:motor"]\n'
                    '[[kernel]]\nname = "b"\nexpr = "log(M)"\nin = ["M:motor"]\n'
                    '[[kernel]]\nname = "c"\nexpr = "inverse(0 * M)"\nin = ["M:motor"]\n')
    assert main(["build", str(spec), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "2 kernels cannot be built" in err[0]
    assert "kernel 'b'" in err[0] and "kernel 'c'" in err[0] and "kernel 'a'" not in err[0]
    assert not (tmp_path / "bad").exists()


def test_4d_library_compiles_in_every_target(tmp_path):
    """C types from the ABI only (a grade2 input is the plane type), no vec4 form for the
    16-field motor (said in the manifest): C, GLSL and Python verify."""
    spec = tmp_path / "l4.toml"
    spec.write_text('[library]\nname = "l4"\ndim = 4\nlangs = ["c", "glsl", "python"]\n'
                    'out = "l4"\n'
                    '[[kernel]]\nname = "gp_motor_motor"\nexpr = "A * B"\n'
                    'in = ["A:motor", "B:motor"]\n'
                    '[[kernel]]\nname = "motor_on_grade2"\nexpr = "M >> X"\n'
                    'in = ["M:motor", "X:grade2"]\nassume = ["M:normalized"]\nbatch = true\n'
                    '[[kernel]]\nname = "rotor_on_point"\nexpr = "R >> P"\n'
                    'in = ["R:rotor", "P:point"]\nassume = ["R:normalized"]\n')
    assert main(["build", str(spec), "--quiet"]) == 0
    man = json.loads((tmp_path / "l4" / "manifest.json").read_text())
    vec4 = {e["name"]: e["forms"].get("vec4") for e in man.get("forms", [])}
    assert vec4["gp_motor_motor"]["offered"] is False
    assert "4 vec4 blocks" in vec4["gp_motor_motor"]["executes"]
    report = verify_dir(tmp_path / "l4", samples=16, out=None)
    assert report.ok and report.failed == 0, report.format()


def test_ganja_log_keeps_exp_of_log():
    """ganja's log, like Klein's, is the principal one: exp(log M) = M also for ⟨M⟩₀ < 0
    (the default profile returns log(−M) there, whose exp is −M)."""
    for profile, sign in (("ganja", 1.0), ("klein", 1.0), ("dorst-dekeninck-2022", -1.0)):
        alg = profile_algebra(3, profile)
        R = reference.algebra(3, profile=profile)
        names = [b.name for b in kind_blades(alg, "motor")]
        biv = [b.name for b in kind_blades(alg, "bivector")]
        M = R.exp(R.from_named(dict(zip(biv, [0.3, -0.7, 1.1, 0.4, -2.0, 0.9]))))
        M = -np.sign(R.scalar_part(M)) * M
        assert R.scalar_part(M) < 0
        got = _run("exp(log(M))", 3, [("M", "motor")], {"M": dict(zip(names, R.to_named(M, names)))},
                   [("M", "normalized")], profile)
        np.testing.assert_allclose([got.get(n, 0.0) for n in names],
                                   sign * R.to_named(M, names), atol=1e-9)
