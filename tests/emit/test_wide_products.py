"""The 8-lane products of :mod:`pgagen.emit.forms.simd_wide` (C ``<k>_simd`` and
``<k>_fold_simd``, Rust ``<k>_fold_simd``): their terms read from the derivation, every sign
folded into a shuffle index, and `pgagen verify` checking each against the reference (and
failing on a broken carry)."""

from __future__ import annotations

import json
import re
import shutil

import pytest

from pgagen.emit import lanes as L
from pgagen.emit.forms import simd_wide as W
from pgagen.frontend.spec import KernelSpec
from pgagen.optimize.kernel import compile_kernel
from pgagen.verify.driver import verify_dir

from helpers import gen_kernel


def _kernel(expr: str, ins: list[str]):
    return compile_kernel(KernelSpec("k", expr, 3, [tuple(i.split(":")) for i in ins]))


def _lanes(prog: W.WideProgram) -> dict:
    """The program's sum as {(output lane, b field, a lane, sign)}: each term's shuffles
    followed through the table and a, -a, zero."""
    shufs = {n: x for n, x in prog.binds if isinstance(x, L.Shuf)}

    def pick(src: str, i: int):
        if src in shufs:
            x = shufs[src]
            j = x.idx[i]
            return pick(x.x if j < W.WIDE else x.y, j % W.WIDE)
        if src == W.ZERO:
            return None
        return (i, 1) if src == W.OPERAND else (i, -1)
    out = set()
    stack = [prog.result]
    while stack:
        x = stack.pop()
        if isinstance(x, (L.Add,)):
            stack += [x.l, x.r]
        elif isinstance(x, L.Paren):
            stack.append(x.x)
        else:
            for o in range(W.WIDE):
                got = pick(x.b, o) if x.b != W.OPERAND else (o, 1)
                if got is not None:
                    out.add((o, x.a.blade, got[0], got[1]))
    return out


def test_motor_motor_terms_are_the_derived_bilinear_form():
    """Every monomial a_p b_q of the derivation, with its sign, is one lane of one term,
    and nothing else is: the program is the product, no sign multiply anywhere."""
    k = _kernel("A * B", ["A:motor", "B:motor"])
    prog = W.wide_program(k, "B")
    a, b = list(k.ctx.inputs.values())
    want = {(o, b.fields[q], p, c) for o, p, q, c in L.derived_entries(k)}
    assert _lanes(prog) == want and len(want) == 48      # 48 monomials: motor ∘ motor
    assert prog.counts() == {"mul": 8, "add": 7, "perm": 8, "neg": 1, "signs": 0,
                             "splats": 8}
    assert not any(isinstance(x, L.LaneScale) for _, x in prog.binds)


def test_only_8_field_first_operands_get_it():
    assert W.wide_program(_kernel("A * B", ["A:rotor", "B:motor"]), "B") is None
    assert W.wide_program(_kernel("A * B", ["A:motor", "B:rotor"]), "B") is not None


@pytest.mark.skipif(shutil.which("rustc") is None, reason="rustc not installed")
def test_rust_fold_verifies_and_fails_on_a_broken_carry(tmp_path):
    """Rust's <k>_fold_simd(a, b) = a b[0] ... b[n-1]: verify runs a 1 b 1, so a carry
    that negates the running product (the same motion, other values) fails while the
    kernel passes."""
    out = gen_kernel(tmp_path, "A * B", ["A:motor", "B:motor"], (), "float", lang="rust")
    man = json.loads((out / "manifest.json").read_text())
    (entry,) = man["forms"]
    assert entry["forms"]["fold_simd"]["rust"] == "k_fold_simd"
    rs = out / "pga3d.rs"
    text = rs.read_text()
    assert "pub fn k_fold_simd(a: Motor, b: &[Motor]) -> Motor {" in text
    rows = {r.kernel: r for r in verify_dir(str(out), langs="rust", out=None).rows}
    assert rows["k_fold_simd"].ok and rows["k"].ok
    broken, n = re.subn(r"_a = _v;", "_a = _v.map(|v| -v);", text)
    assert n == 1
    rs.write_text(broken)
    rows = {r.kernel: r for r in verify_dir(str(out), langs="rust", out=None).rows}
    assert rows["k"].ok and not rows["k_fold_simd"].ok
