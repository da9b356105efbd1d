"""One printer per language for program nodes (see :mod:`pgagen.optimize.program`).

Each printer keeps the program's exact shape (so operation counts hold in every language):
parentheses wherever the tree needs them, float literals with the right suffix, never an
integer literal in a float expression, ``x*x`` rather than ``pow``.
"""

from __future__ import annotations

from fractions import Fraction

# precedence: sum < product < unary < atom
_SUM, _PROD, _UNARY, _ATOM = 1, 2, 3, 4


def float_literal(q: Fraction) -> str:
    """Shortest round-trip decimal of q, always with a '.' or exponent."""
    text = repr(float(q))
    if "e" not in text and "." not in text and "inf" not in text:
        text += ".0"
    return text


class Printer:
    """Base printer; subclasses set the literal, call and statement syntax."""

    lang = ""
    float_suffix = ""
    neg_paren_always = False

    def __init__(self, scalar: str, var_ref, temp_name, def_name):
        self.scalar = scalar
        self.var_ref = var_ref          # var index -> source text
        self.temp_name = temp_name      # temp index -> identifier
        self.def_name = def_name        # def var index -> identifier

    # -- literals and calls --------------------------------------------------------------
    def literal(self, q: Fraction) -> str:
        return float_literal(q) + self.float_suffix

    def call(self, name: str, args: list[str]) -> str:
        return f"{name}({', '.join(args)})"

    def select(self, cond: str, then: str, other: str) -> str:
        return f"({cond} ? {then} : {other})"

    # -- expressions -----------------------------------------------------------------------
    def expr(self, node: tuple) -> str:
        return self._p(node)[0]

    def _wrap(self, node: tuple, need: int) -> str:
        text, prec = self._p(node)
        return f"({text})" if prec < need else text

    def _neg(self, node: tuple) -> str:
        """-node; never '--x' (a decrement in C and GLSL)."""
        text = self._wrap(node, _ATOM if self.neg_paren_always else _UNARY)
        return f"-({text})" if text.startswith("-") else f"-{text}"

    def _p(self, node: tuple) -> tuple[str, int]:
        tag = node[0]
        if tag == "v":
            return self.var_ref(node[1]), _ATOM
        if tag == "t":
            return self.temp_name(node[1]), _ATOM
        if tag == "c":
            q = node[1]
            if q < 0:
                return "-" + self.literal(-q), _UNARY
            return self.literal(q), _ATOM
        if tag == "*":
            return f"{self._wrap(node[1], _PROD)} * {self._wrap(node[2], _UNARY)}", _PROD
        if tag == "k":
            return f"{self.literal(node[1])} * {self._wrap(node[2], _UNARY)}", _PROD
        if tag == "/":
            return f"{self._wrap(node[1], _PROD)} / {self._wrap(node[2], _UNARY)}", _PROD
        if tag == "-":
            return self._neg(node[1]), _UNARY
        if tag == "+":
            parts = []
            for i, (s, t) in enumerate(node[1]):
                text = self._wrap(t, _SUM + 1 if s < 0 or i else _SUM)
                if i == 0:
                    parts.append(text if s > 0 else self._neg(t))
                else:
                    parts.append(("+ " if s > 0 else "- ") + text)
            return " ".join(parts), _SUM
        if tag == "f":
            return self.call(node[1], [self.expr(a) for a in node[2]]), _ATOM
        if tag == "?":
            cond = f"{self._wrap(node[2], _SUM)} {node[1]} {self._wrap(node[3], _SUM)}"
            return self.select(cond, self.expr(node[4]), self.expr(node[5])), _ATOM
        raise ValueError(f"unknown node {node!r}")


class CPrinter(Printer):
    lang = "c"
    _FUNCS = {"sqrt", "sin", "cos", "acos", "atan2", "atan"}

    def __init__(self, scalar, *a):
        super().__init__(scalar, *a)
        self.float_suffix = "f" if scalar == "float" else ""

    def call(self, name, args):
        fn = name + ("f" if self.scalar == "float" else "")
        if name == "abs":
            fn = "fabsf" if self.scalar == "float" else "fabs"
        return f"{fn}({', '.join(args)})"


class RustPrinter(Printer):
    lang = "rust"

    def select(self, cond, then, other):
        return f"(if {cond} {{ {then} }} else {{ {other} }})"
    neg_paren_always = True   # -x.sqrt() would parse as -(x.sqrt()) anyway; keep explicit

    def literal(self, q):
        return float_literal(q) + ("_f32" if self.scalar == "float" else "_f64")

    def call(self, name, args):
        if name == "atan2":
            return f"({args[0]}).atan2({args[1]})"
        return f"({args[0]}).{name}()"


class GLSLPrinter(Printer):
    lang = "glsl"

    def __init__(self, scalar, *a):
        super().__init__(scalar, *a)
        self.float_suffix = "lf" if scalar == "double" else ""

    def call(self, name, args):
        if name == "atan2":
            return f"atan({args[0]}, {args[1]})"
        if name == "acos":
            # GLSL leaves acos's precision open and Mesa approximates it to ~1e-4 rad; the
            # two-argument atan is accurate: acos x = atan(sqrt((1 - x)(1 + x)), x)
            x, one = f"({args[0]})", self.literal(1)
            return f"atan(sqrt(({one} - {x}) * ({one} + {x})), {x})"
        return f"{name}({', '.join(args)})"


class PythonPrinter(Printer):
    lang = "python"

    def select(self, cond, then, other):
        return f"_np.where({cond}, {then}, {other})"

    def call(self, name, args):
        np_name = {"acos": "arccos", "atan2": "arctan2", "atan": "arctan"}.get(name, name)
        return f"_np.{np_name}({', '.join(args)})"


PRINTERS = {"c": CPrinter, "rust": RustPrinter, "glsl": GLSLPrinter, "python": PythonPrinter}
