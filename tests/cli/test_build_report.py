"""A build that hits bad kernels reports every one of them in one line and writes nothing
(pgagen.build, docs/design.md §8): kernels that do not derive together with batch splits
that do not separate, every generated-name collision, and every kernel whose program
disagrees with the reference evaluator on the crate's sampled cases."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from pgagen.build import library_text
from pgagen.cli import main
from pgagen.emit.packages import exact_cases
from pgagen.frontend.spec import kernel_spec
from pgagen.optimize.kernel import compile_kernel
from pgagen.verify.cases import reference_cases

HEAD = '[library]\nname = "bad"\ndim = 3\nlangs = ["python"]\nout = "bad"\n'


def _kernel(name: str, expr: str, ins: list[str], batch: str = "") -> str:
    return (f'[[kernel]]\nname = "{name}"\nexpr = "{expr}"\nin = {json.dumps(ins)}\n'
            + (f"batch = {batch}\n" if batch else ""))


def _build(tmp_path, capsys, text: str, lines: int = 1) -> str:
    spec = tmp_path / "bad.toml"
    spec.write_text(text)
    assert main(["build", str(spec), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == lines, err
    assert not (tmp_path / "bad").exists()
    return "\n".join(err)


def test_derivation_and_batch_failures_are_reported_together(tmp_path, capsys):
    err = _build(tmp_path, capsys, HEAD
                 + _kernel("scaled_a", "M * normalize(P)", ["M:motor", "P:point"], "true")
                 + _kernel("good", "M >> P", ["M:motor", "P:point"], "true")
                 + _kernel("log_any", "log(M)", ["M:motor"])
                 + _kernel("scaled_b", "normalize(P) * M", ["M:motor", "P:point"], '["P"]'))
    assert "3 kernels cannot be built" in err
    for name in ("log_any", "scaled_a", "scaled_b"):
        assert err.count(f"kernel '{name}'") == 1, err
    assert "'good'" not in err and err.count("not separable") == 2


def test_every_name_collision_is_reported(tmp_path, capsys):
    err = _build(tmp_path, capsys, HEAD
                 + _kernel("move", "M >> P", ["M:motor", "P:point"], "true")
                 + _kernel("move_setup", "M * M", ["M:motor"])
                 + _kernel("move_apply", "M * P", ["M:motor", "P:point"]), lines=2)
    # the early check: one line per collision, before any derivation
    assert "of kernel 'move_setup' collides with the setup form of kernel 'move'" in err
    assert "of kernel 'move_apply' collides with the apply form of kernel 'move'" in err


def test_every_kernel_that_disagrees_with_the_reference_is_named():
    """Two kernels' reference values changed by more than the tolerance: one error names
    both; the unchanged cases pass."""
    kernels = [compile_kernel(kernel_spec(n, e, 3, ins, []))
               for n, e, ins in (("a", "A * B", ["A:motor", "B:motor"]),
                                 ("b", "A & B", ["A:point", "B:point"]),
                                 ("c", "A ^ B", ["A:plane", "B:plane"]))]
    files = library_text(kernels, [], "pgat", ["python"], "double", "test")
    cases, tol = reference_cases(json.loads(files["manifest.json"]), 2, 7)
    assert len(exact_cases(kernels, cases, tol)) == len(cases)
    wrong = [replace(c, want={f: v + 1.0 for f, v in c.want.items()})
             if c.kernel in ("a", "c") else c for c in cases]
    with pytest.raises(ValueError) as err:
        exact_cases(kernels, wrong, tol)
    message = str(err.value)
    assert message.startswith("2 kernels disagree with the reference evaluator")
    assert "kernel a:" in message and "kernel c:" in message and "kernel b:" not in message
