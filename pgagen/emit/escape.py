"""Emit: the escaping rule of every string a template inserts into a comment, a docstring,
KERNELS.md or a package file, one rule per target syntax (docs/design.md §7).

Outputs carry only canonical text (the expression printed back from its tree, names that
passed the identifier policy), so these rules change nothing in what pgagen writes today;
they make sure that an inserted string can never end the comment or string it stands in,
even if a caller passes raw text.  Every rule first makes the text :func:`inert`: one line,
no control, format (bidirectional overrides), separator, surrogate or private-use
characters.  Then, per target:

* **C, C++, GLSL, Rust** (``/* */``, ``//``, ``///``, ``//!``): ``*/`` and ``/*`` are split
  (Rust block comments nest), a backslash (a line splice at the end of a ``//`` line)
  and ``??`` (the trigraph ``??/`` is a backslash in strict C) are broken; Rust's doc
  comments are Markdown rendered as HTML by rustdoc, so ``<`` and an ``&`` that would
  start an entity become entities there.
* **Python** (``\"\"\"`` docstrings, ``#`` comments): backslashes and double quotes are
  escaped, so ``\"\"\"`` and a trailing ``\\`` cannot close or extend a docstring.
* **TOML** (``#`` comments, basic strings): as Python.  **CMake** (``#`` comments):
  bracket comments and ``${`` variable references cannot open.
* **Markdown** (KERNELS.md table cells): a code span with ``|`` escaped and backticks
  replaced (a code span has no escape for them); HTML inside a code span is shown, not run.
  Prose cells (``markdown_text``): ``<``, an entity's ``&``, ``|`` and backticks escaped.
* **JSON**: :func:`json.dumps` (the manifest is written by it as a whole).

:data:`RULES` is the table, keyed by the syntax of the insertion point; :func:`escape_for`
looks one up (the templates' filter: ``{{ line | escape_for("c_comment") }}``).
"""

from __future__ import annotations

import json
import re
import unicodedata
from typing import Callable

#: what stands for a character no rule lets through
REPLACEMENT = "\N{REPLACEMENT CHARACTER}"
#: Unicode categories that never reach an output: controls (newlines, NUL), format
#: characters (bidirectional overrides, zero-width joiners), line and paragraph
#: separators, surrogates, private use and unassigned code points
_INERT_CATEGORIES = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs", "Co", "Cn"})
#: an ampersand that would start an HTML entity
_ENTITY_START = re.compile(r"&(?=[A-Za-z#])")


def inert(text: object) -> str:
    """``text`` as one line of visible characters: every character of
    :data:`_INERT_CATEGORIES` becomes :data:`REPLACEMENT`."""
    return "".join(REPLACEMENT if unicodedata.category(ch) in _INERT_CATEGORIES else ch
                   for ch in str(text))


def _split_all(text: str, pairs: dict[str, str]) -> str:
    """Replace each key by its value until none is left (so ``*//*`` cannot re-form)."""
    while any(p in text for p in pairs):
        for bad, good in pairs.items():
            text = text.replace(bad, good)
    return text


def c_comment(text: object) -> str:
    """Inside a C, C++ or GLSL block or line comment."""
    return _split_all(inert(text).replace("\\", REPLACEMENT),
                      {"*/": "* /", "/*": "/ *", "??": "? ?"})


def _no_html(text: object) -> str:
    """Inert text in which no HTML tag or entity can start (``<`` and an entity's ``&``)."""
    return _ENTITY_START.sub("&amp;", inert(text)).replace("<", "&lt;")


def rust_comment(text: object) -> str:
    """Inside a Rust comment or doc comment (Markdown that rustdoc renders as HTML)."""
    return c_comment(_no_html(text))


def quoted_text(text: object) -> str:
    """Inside a Python docstring (a plain triple-quoted string), a TOML basic string
    ``"..."`` or either language's ``#`` comment."""
    return inert(text).replace("\\", "\\\\").replace('"', '\\"')


def cmake_comment(text: object) -> str:
    """Inside a CMake ``#`` comment (no bracket comment or variable reference may open)."""
    return _split_all(inert(text), {"]]": "] ]", "[[": "[ [", "[=": "[ =", "${": "$ {"})


def markdown_code(text: object) -> str:
    """A Markdown code span of ``text`` (a KERNELS.md table cell): no backtick can close
    it, ``|`` is escaped for the table; inside a code span HTML is shown, never run."""
    return "`" + (inert(text) or " ").replace("`", "'").replace("|", "\\|") + "`"


def markdown_text(text: object) -> str:
    """Prose in a Markdown table cell (KERNELS.md): no HTML tag or entity can start, no
    ``|`` can end the cell, no backtick can open a code span."""
    return _no_html(text).replace("|", "\\|").replace("`", "'")


def json_text(text: object) -> str:
    """A JSON string literal."""
    return json.dumps(inert(text), ensure_ascii=False)


#: the syntax a string is inserted into -> its rule; a target names the syntax of its
#: comments (C, C++ and GLSL share ``c_comment``), so this module names no language
RULES: dict[str, Callable[[object], str]] = {
    "c_comment": c_comment, "rust_comment": rust_comment, "python_string": quoted_text,
    "toml_string": quoted_text, "c_string": quoted_text, "rust_string": quoted_text,
    "cmake_comment": cmake_comment,
    "markdown_code": markdown_code, "markdown_text": markdown_text, "json_string": json_text,
}


def escape_for(text: object, syntax: str) -> str:
    """``text`` made inert for ``syntax`` (a key of :data:`RULES`; KeyError otherwise)."""
    return RULES[syntax](text)
