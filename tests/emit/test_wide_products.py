"""The 8-lane products of :mod:`pgagen.emit.forms.simd_wide` (C's ``<k>_simd``): their
terms read from the derivation, every sign folded into a shuffle index (`pgagen verify`
runs the printed form: tests/emit/test_simd_forms.py)."""

from __future__ import annotations

from pgagen.emit import lanes as L
from pgagen.emit.forms import simd_wide as W
from pgagen.frontend.spec import KernelSpec
from pgagen.optimize.kernel import compile_kernel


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
