"""The expression language parser (pgagen.frontend.expr, docs/design.md §4): precedence, aliases, and every
class of error with its (1-based) column."""

from __future__ import annotations

import keyword
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pgagen.core import ops

from pgagen.derive.evaluate import derive
from pgagen.frontend.expr import (ALPHABET, FunctionCall, ExprError, Name, Number, canonical, names, parse,
                                  to_text, unparse)


def C(f, *args):
    return FunctionCall(f, tuple(args))


def strip(node):
    """The tree without positions, for structural comparison."""
    if isinstance(node, Name):
        return Name(node.id)
    if isinstance(node, Number):
        return Number(node.value)
    return FunctionCall(node.func, tuple(strip(a) for a in node.args))


a, b, c, d = Name("a"), Name("b"), Name("c"), Name("d")


# ----------------------------------------------------------------------------- precedence

@pytest.mark.parametrize("text,tree", [
    # `a + b ^ c` is `(a + b) ^ c` (Python precedence, docs/design.md §4)
    ("a + b ^ c", C("wedge", C("add", a, b), c)),
    ("a + (b ^ c)", C("add", a, C("wedge", b, c))),
    ("~a * b", C("gp", C("reverse", a), b)),
    ("~(a * b)", C("reverse", C("gp", a, b))),
    ("-a", C("neg", a)),
    ("-a * b", C("gp", C("neg", a), b)),
    ("-(a * b)", C("neg", C("gp", a, b))),
    ("+a", a),
    ("--a", C("neg", C("neg", a))),
    # `>>` binds tighter than `&`, `&` than `^`, `^` than `|`
    ("a >> b & c", C("join", C("sandwich", a, b), c)),
    ("a & b >> c", C("join", a, C("sandwich", b, c))),
    ("a ^ b & c", C("wedge", a, C("join", b, c))),
    ("a | b ^ c", C("lc", a, C("wedge", b, c))),
    ("a ^ b | c", C("lc", C("wedge", a, b), c)),
    ("a + b >> c", C("sandwich", C("add", a, b), c)),
    ("a * b + c", C("add", C("gp", a, b), c)),
    ("a + b * c", C("add", a, C("gp", b, c))),
    ("a / b * c", C("gp", C("div", a, b), c)),
    ("a - b - c", C("sub", C("sub", a, b), c)),
    ("a >> b >> c", C("sandwich", C("sandwich", a, b), c)),
    ("a ^ b ^ c", C("wedge", C("wedge", a, b), c)),
    ("~a ^ -b", C("wedge", C("reverse", a), C("neg", b))),
    ("a * ~b * a", C("gp", C("gp", a, C("reverse", b)), a)),
    ("(a | b) / b", C("div", C("lc", a, b), b)),
    ("a >> (b >> c)", C("sandwich", a, C("sandwich", b, c))),
])
def test_precedence(text, tree):
    assert strip(parse(text)) == tree


@pytest.mark.parametrize("text,value", [
    ("2", Fraction(2)), ("0.5", Fraction(1, 2)), ("-3", Fraction(-3)), ("1e3", Fraction(1000)),
    ("-0.125", Fraction(-1, 8)), ("+4", Fraction(4)),
])
def test_numeric_literals(text, value):
    assert strip(parse(text)) == Number(value)


def test_number_is_exact():
    # 0.1 is the decimal 1/10, not the binary double
    assert strip(parse("0.1 * a")) == C("gp", Number(Fraction(1, 10)), a)


def test_all_operators_and_functions():
    ops = {"a * b": "gp", "a ^ b": "wedge", "a & b": "join", "a | b": "lc", "a / b": "div",
           "a >> b": "sandwich", "a + b": "add", "a - b": "sub", "~a": "reverse", "-a": "neg"}
    for text, f in ops.items():
        assert parse(text).func == f
    for f in ["gp", "wedge", "join", "lc", "rc", "sp", "cp", "sandwich", "proj", "rej",
              "reflect", "div"]:
        assert strip(parse(f"{f}(a, b)")) == C(f, a, b)
    for f in ["reverse", "involute", "conjugate", "hodge", "unhodge", "inverse", "norm",
              "vnorm", "normalize", "exp", "log", "sqrt"]:
        assert strip(parse(f"{f}(a)")) == C(f, a)
    assert strip(parse("grade(a, 2)")) == C("grade", a, Number(Fraction(2)))


@pytest.mark.parametrize("alias,canon", [("meet", "wedge"), ("dot", "lc")])
def test_aliases(alias, canon):
    assert strip(parse(f"{alias}(a, b)")) == C(canon, a, b)
    assert strip(parse(f"{alias}(a, b) + a")) == C("add", C(canon, a, b), a)


def test_positions_of_nodes():
    t = parse("a + gp(bb, c)")
    assert t.pos == 1 and t.args[0].pos == 1
    assert t.args[1].pos == 5                     # the call
    assert [x.pos for x in t.args[1].args] == [8, 12]


def test_names_and_to_text():
    t = parse("M >> (P & Q) + M")
    assert names(t) == ["M", "P", "Q"]
    assert to_text(t) == "sandwich(M, add(join(P, Q), M))"     # + binds tighter than >>
    assert to_text(parse("0.5 * a")) == "gp((1/2), a)"
    assert strip(parse(to_text(parse("a + b ^ c | ~d")))) == strip(parse("a + b ^ c | ~d"))


# ----------------------------------------------------------------------------------- errors

def err(text) -> ExprError:
    with pytest.raises(ExprError) as info:
        parse(text)
    e = info.value
    assert e.pos is not None and str(e).endswith(f"(at column {e.pos})")
    assert "\n" not in str(e)                     # a one-line error
    return e


@pytest.mark.parametrize("text,pos,words", [
    # syntax errors: Python's own offset
    ("a +", 4, "syntax"),
    ("a b", 3, "syntax"),
    ("(a", 1, "syntax"),
    ("a = b", 3, "character '='"),
    ("a; b", 2, "character ';'"),
    ("a + * b", 5, "syntax"),
    ("", 1, "empty"),
    ("   ", 1, "empty"),
    # attribute access, subscripts
    ("a.b", 1, "attribute"),
    ("x + a.b", 5, "attribute"),
    ("x + a.b.c", 5, "attribute"),
    ("a[0]", 2, "character '['"),
    # calls outside the whitelist, method calls
    ("__import__(os)", 1, "unknown function '__import__'"),
    ("a + eval(a)", 5, "unknown function 'eval'"),
    ("foo(a)", 1, "unknown function 'foo'"),
    ("(a)(b)", 1, "unknown function"),
    ("os.system(ls)", 1, "plain function names"),
    ("gp(a, b)(c)", 1, "plain function names"),
    # wrong arity
    ("gp(a)", 1, "'gp' takes 2 argument(s), got 1"),
    ("a * gp(a, b, c)", 5, "'gp' takes 2 argument(s), got 3"),
    ("reverse(a, b)", 1, "'reverse' takes 1 argument(s), got 2"),
    ("meet(a)", 1, "'meet' takes 2"),
    ("dot(a, b, c)", 1, "'dot' takes 2"),
    ("grade(a)", 1, "'grade' takes 2"),
    ("inverse()", 1, "'inverse' takes 1"),
    # keyword arguments
    ("gp(a, b=c)", 8, "character '='"),
    ("gp(**a)", 1, "keyword"),
    # non-numeric constants
    ("'s' + a", 1, "strings are not allowed"),
    ("a * \"x\"", 5, "strings are not allowed"),
    ("b'x'", 2, "strings are not allowed"),
    ("True", 1, "not a number"),
    ("None * a", 1, "not a number"),
    ("1j * a", 1, "not a number"),
    ("...", 1, "not a number"),
    # grade needs an integer
    ("grade(a, 1.5)", 10, "integer"),
    ("grade(a, b)", 10, "integer"),
    # operators outside the language
    ("a ** b", 1, "Pow"),
    ("a // b", 1, "FloorDiv"),
    ("a @ b", 3, "character '@'"),
    ("a % b", 3, "character '%'"),
    ("a << b", 3, "character '<'"),
    ("not a", 1, "Not"),
    ("x + (a > b)", 6, "not allowed"),
    ("a and b", 1, "not allowed"),
    ("lambda: a", 7, "character ':'"),
    ("(a, b)", 1, "not allowed"),
    ("a if b else c", 1, "not allowed"),
    ("f'{a}'", 2, "strings are not allowed"),
    ("(x := a)", 4, "character ':'"),
    ("1e400 * a", 1, "out of range"),
    ("0x" + "f" * 300, 1, "out of range"),
    ("a" + " + a" * 250, 1, "nested too deeply"),
    ("-" * 100000 + "a", 1, "nested too deeply"),
    ("(" * 300 + "a" + ")" * 300, 201, "too many nested parentheses"),
])
def test_error_classes(text, pos, words):
    e = err(text)
    assert e.pos == pos, (text, e.pos, e.message)
    assert words in e.message, e.message


def test_error_column_counts_leading_blanks():
    assert err("  a.b").pos == 3
    assert err("  a +").pos == 6          # end of input, after the leading blanks


# ------------------------------------------------------------------ the alphabet

@pytest.mark.parametrize("text,pos,words", [
    # a Python comment closing a generated docstring: refused at the '#'
    ('M >> P # """; print("INJECTED"); """', 8, "comments are not allowed"),
    ("M >> P # */ int x; /*", 8, "comments are not allowed"),
    ("M >> P\nprint(1)", 7, "single line"),
    ("M >> P\r", 7, "single line"),
    ("M >> P\x00", 7, "U+0000"),
    ("M\t>> P", 2, "U+0009"),
    ("M >> P \\", 8, "'\\\\'"),
    ("M >> P\x1b[2J", 7, "U+001B"),
    # Unicode look-alikes of '#', of letters (Cyrillic a, Greek alpha), a bidi override
    ("M >> P ＃ x", 8, "U+FF03"),
    ("\u0430 + b", 1, "U+0430"),
    ("α + b.c", 1, "U+03B1"),
    ("a + b\u202e", 6, "U+202E"),
    ("a\u00a0+ b", 2, "U+00A0"),
])
def test_characters_outside_the_language(text, pos, words):
    e = err(text)
    assert (e.pos, words in e.message) == (pos, True), e.message
    assert e.message.isascii() and e.message.isprintable()   # never echoes the character


def test_alphabet_is_ascii_and_has_no_comment_or_quote():
    assert all(c.isascii() and c.isprintable() for c in ALPHABET)
    assert not set("#'\"\\;:=[]{}@%<!`$") & ALPHABET
    # every character below U+0800 (ASCII, Latin, Greek, Cyrillic, ...) and every 97th above
    for c in map(chr, [*range(0x800), *range(0x800, 0x110000, 97)]):
        if c not in ALPHABET and c not in "\n\r":
            with pytest.raises(ExprError, match="not allowed"):
                parse(f"a{c}")


# --------------------------------------------------------------- errors found by derive

def derr(text, dim, inputs, assumptions=()) -> ExprError:
    with pytest.raises(ExprError) as info:
        derive(text, dim, inputs, list(assumptions))
    return info.value


def test_unknown_name():
    e = derr("A + Z", 3, [("A", "point")])
    assert e.pos == 5 and "unknown name 'Z'" in e.message
    e = derr("M >> (P & Q)", 3, [("M", "motor"), ("P", "point")])
    assert e.pos == 11 and "'Q'" in e.message
    e = derr("A ^ e5", 3, [("A", "point")])              # not a blade of 3D PGA
    assert e.pos == 5 and "'e5'" in e.message


def test_blade_literals_are_names():
    dv = derive("A ^ e021", 3, [("A", "vector")])
    assert dv.result.terms                                # e021 is a basis blade of 3D PGA


def test_no_inverse():
    # the column is the divisor's
    e = derr("P / Q", 3, [("P", "point"), ("Q", "direction")])
    assert e.pos == 5 and "no inverse" in e.message
    e = derr("M * (P / Q)", 3, [("M", "motor"), ("P", "point"), ("Q", "direction")])
    assert e.pos == 10 and "no inverse" in e.message
    e = derr("A / e0", 3, [("A", "point")])
    assert e.pos == 5 and "no inverse" in e.message
    e = derr("A + inverse(Q)", 3, [("A", "point"), ("Q", "direction")])
    assert e.pos == 13 and "no inverse" in e.message
    e = derr("proj(A, Q)", 3, [("A", "point"), ("Q", "pseudoscalar")])
    assert e.pos == 9 and "no inverse" in e.message
    e = derr("Q >> A", 3, [("A", "point"), ("Q", "direction")])
    assert e.pos == 1 and "inverse" in e.message


def test_sandwich_by_mixed_parity():
    e = derr("A + V >> X", 3, [("A", "vector"), ("V", "even"), ("X", "point")])
    assert e.pos == 1 and "mixes even and odd" in e.message


def test_unsupported_closed_form_names_its_position():
    e = derr("A + log(B)", 3, [("A", "point"), ("B", "multivector")])
    assert e.pos == 5 and "log needs a motor" in e.message


def test_bad_kinds_and_assumptions():
    with pytest.raises(ValueError, match="unknown kind 'blob'"):
        derive("A", 3, [("A", "blob")])
    with pytest.raises(ValueError, match="unknown kind 'plane'"):
        derive("A", 2, [("A", "plane")])                  # 'plane' is a 3D kind
    with pytest.raises(ValueError, match="undeclared"):
        derive("A", 3, [("A", "point")], [("B", "unit")])
    with pytest.raises(ValueError, match="needs a point"):
        derive("A", 3, [("A", "motor")], [("A", "unit")])
    with pytest.raises(ExprError):
        derive("A.b", 3, [("A", "point")])


# ------------------------------------------------------------------- canonical printer

@pytest.mark.parametrize("text,printed", [
    ("M>>P", "M >> P"),
    ("((M) >> (P))", "M >> P"),
    ("meet(a, b) | dot(c, d)", "a ^ b | (c | d)"),      # aliases print canonical, | left-assoc
    ("a + b ^ c", "a + b ^ c"),
    ("(a ^ b) + c", "(a ^ b) + c"),
    ("a - (b - c)", "a - (b - c)"),
    ("(a - b) - c", "a - b - c"),
    ("-(a * b)", "-(a * b)"),
    ("(-a) * b", "-a * b"),
    ("~(a * b)", "~(a * b)"),
    ("--a", "--a"),
    ("- -3 * a", "3 * a"),
    ("neg(-3)", "neg(-3)"),                              # the operator form would fold
    ("a * 0.1 + 1e-5", "a * 0.1 + 1e-05"),
    ("1e300 * a", "1e+300 * a"),
    ("0x10 * a", "16 * a"),
    ("rc(a, b) * sp(a, b)", "rc(a, b) * sp(a, b)"),
    ("grade(a * b, 2)", "grade(a * b, 2)"),
    ("split(B)", "split(B)"),
])
def test_canonical_text(text, printed):
    assert canonical(text) == printed
    assert strip(parse(printed)) == strip(parse(text))


def test_unparse_refuses_a_number_with_no_literal():
    with pytest.raises(ValueError, match="not a decimal literal"):
        unparse(C("gp", Number(Fraction(1, 3)), a))


_KEYWORDS = frozenset(keyword.kwlist) | {"True", "False", "None"}
_names = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,5}", fullmatch=True).filter(
    lambda n: n not in _KEYWORDS).map(Name)
_numbers = st.one_of(
    st.integers(-10 ** 20, 10 ** 20).map(Fraction),
    st.floats(allow_nan=False, allow_infinity=False).map(lambda f: Fraction(repr(f))),
).map(Number)


@st.composite
def _calls(draw, children):
    op = draw(st.sampled_from(ops.OPS))
    n = draw(st.integers(*op.arity))
    args = [draw(children) for _ in range(n)]
    if op.name == "grade":
        args[1] = Number(Fraction(draw(st.integers(0, 4))))
    return FunctionCall(op.name, tuple(args))


trees = st.recursive(_names | _numbers, _calls, max_leaves=24)


def _dropped_parens(text: str):
    """``text`` without each pair of grouping parentheses (not a call's), one at a time."""
    stack, pairs = [], []
    for i, ch in enumerate(text):
        if ch == "(":
            stack.append(i)
        elif ch == ")":
            j = stack.pop()
            if j == 0 or not (text[j - 1].isalnum() or text[j - 1] == "_"):
                pairs.append((j, i))
    for j, i in pairs:
        yield text[:j] + text[j + 1:i] + text[i + 1:]


@settings(max_examples=400, deadline=None)
@given(trees)
def test_unparse_round_trips_with_minimal_parentheses(tree):
    text = unparse(tree)
    assert strip(parse(text)) == tree
    assert canonical(text) == text
    for shorter in _dropped_parens(text):         # every parenthesis is needed
        try:
            assert strip(parse(shorter)) != tree, (text, shorter)
        except ExprError:
            pass


@settings(max_examples=600, deadline=None)
@given(st.one_of(st.text(max_size=40),
                 st.text(alphabet=sorted(ALPHABET) + ["#", "'", "\\", "\n", "\x00", "＃"],
                         max_size=40)))
def test_parse_returns_a_tree_or_raises_expr_error(text):
    try:
        tree = parse(text)
    except ExprError as e:
        assert "\n" not in str(e) and e.message.isprintable() and e.message.isascii()
        assert 1 <= e.pos <= len(text) + 1
        return
    assert text.isascii() and not set(text) - ALPHABET
    assert strip(parse(unparse(tree))) == strip(tree)
