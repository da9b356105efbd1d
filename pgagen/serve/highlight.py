"""Serve stage, syntax highlighting of generated files with Pygments, on the server (no page scripts)."""

from __future__ import annotations

from functools import lru_cache

from pgagen.core.targets import PRIMARY_SUFFIXES

#: file name suffix -> Pygments lexer name: each output's own (its name is the lexer's),
#: the GLSL compute shaders, the manifest and KERNELS.md
LEXERS = {**dict(PRIMARY_SUFFIXES), ".comp": "glsl", ".json": "json",
          ".md": "markdown"}
CSS_CLASS = "hl"


@lru_cache(maxsize=None)
def _lexer(name: str):
    from pygments.lexers import get_lexer_by_name

    return get_lexer_by_name(name, stripnl=False, ensurenl=False)


@lru_cache(maxsize=1)
def _formatter():
    from pygments.formatters import HtmlFormatter

    return HtmlFormatter(nowrap=True)


def highlight(filename: str, text: str) -> str:
    """The file as HTML spans (classes of the Pygments default style), escaped."""
    from pygments import highlight as run

    suffix = filename[filename.rfind("."):] if "." in filename else ""
    return run(text, _lexer(LEXERS.get(suffix, "text")), _formatter())


@lru_cache(maxsize=1)
def stylesheet() -> str:
    """The CSS of those classes, scoped to ``.hl``."""
    from pygments.formatters import HtmlFormatter

    return HtmlFormatter(style="default").get_style_defs(f".{CSS_CLASS}")
