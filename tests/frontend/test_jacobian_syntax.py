"""The derivative forms of the expression language (docs/design.md §4, docs/jacobians.md):
``diff``, ``dleft``, ``dright`` and ``withvalue`` parse at the root only, print back
canonically, and every misuse is a one-line error with its column."""

from __future__ import annotations

import pytest

from pgagen.cli import main
from pgagen.frontend.expr import ExprError, canonical, derivative_form, parse


@pytest.mark.parametrize("text,canon,form,wrt,value", [
    ("diff(M>>P, P)", "diff(M >> P, P)", "diff", "P", False),
    ("withvalue( dleft((M >> P), M) )", "withvalue(dleft(M >> P, M))", "dleft", "M", True),
    ("dright(M * N >> P, M)", "dright(M * N >> P, M)", "dright", "M", False),
    ("diff(exp(B), B)", "diff(exp(B), B)", "diff", "B", False),
])
def test_forms_parse_and_print_back(text, canon, form, wrt, value):
    assert canonical(text) == canon
    assert canonical(canon) == canon                       # a fixed point
    got = derivative_form(parse(text))
    assert (got[0], got[2], got[3]) == (form, wrt, value)
    assert canonical(text.replace(" ", "")) == canon


def test_ordinary_expressions_are_no_derivative_form():
    assert derivative_form(parse("M >> P")) is None


@pytest.mark.parametrize("text,column,words", [
    ("M >> diff(P, P)", 6, "only around the whole expression"),
    ("diff(M, P) + M", 1, "only around the whole expression"),
    ("diff(M >> P, P + Q)", 14, "input name"),
    ("diff(M >> P, e1)", None, None),                       # a name: checked at derivation
    ("diff(M >> P)", 1, "takes 2 argument"),
    ("withvalue(M >> P)", 1, "one derivative form"),
    ("withvalue(withvalue(diff(M, M)))", 1, "one derivative form"),
    ("dleft(M >> P, M, M)", 1, "takes 2 argument"),
])
def test_misuse_is_an_error_with_its_column(text, column, words):
    if words is None:
        parse(text)
        return
    with pytest.raises(ExprError) as err:
        parse(text)
    assert words in err.value.message and err.value.pos == column


@pytest.mark.parametrize("expr,ins,assume,words", [
    ("diff(M >> P, M)", ["M:motor", "P:point"], ["M:normalized"], "use dleft"),
    ("dleft(M >> P, M)", ["M:motor", "P:point"], [], "normalized motor"),
    ("dleft(F >> P, F)", ["F:flector", "P:point"], ["F:normalized"], "normalized motor"),
    ("diff(M >> P, e1)", ["M:motor", "P:point"], [], "not an input"),
    ("diff(M >> P, Q)", ["M:motor", "P:point"], [], "unknown name 'Q'"),
    ("diff(M >> P, P", ["M:motor", "P:point"], [], "syntax error"),
])
def test_bad_requests_exit_2_with_one_line(capsys, expr, ins, assume, words):
    args = ["count", expr, "--dim", "3"]
    for x in ins:
        args += ["--in", x]
    for x in assume:
        args += ["--assume", x]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and "\n" not in err and "Traceback" not in err


def test_a_derivative_kernel_has_no_batch_form(capsys):
    assert main(["count", "diff(M >> P, P)", "--dim", "3", "--in", "M:motor", "--in",
                 "P:point", "--batch"]) == 2
    assert "no batch form" in capsys.readouterr().err
