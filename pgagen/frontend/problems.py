"""The frontend's way of reporting what the early checks find (docs/design.md §8): every
problem of a request at once, one line each, with a hint where one helps.

``pgagen gen`` and ``pgagen build`` check the output folder, every name and every collision
before any algebra; each check adds its lines to one :class:`Problems`, which the command
line prints one ``pgagen: error:`` line per problem (the service: joined into one message).
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class Problems(ValueError):
    """One or more problems, each one line.  ``str()`` is the single problem, or the count
    and every problem joined by ``; `` (one line for a service reply)."""

    def __init__(self, lines: str | Iterable[str]):
        self.lines = [lines] if isinstance(lines, str) else list(lines)
        if len(self.lines) == 1:
            text = self.lines[0]
        else:
            text = f"{len(self.lines)} problems: " + "; ".join(self.lines)
        super().__init__(text)


def problem_lines(err: BaseException) -> list[str]:
    """The lines of an error: each problem of a :class:`Problems`, else its own text."""
    if isinstance(err, Problems):
        return list(err.lines)
    return [str(err)]


def did_you_mean(word: object, choices: Iterable[str]) -> str:
    """`` (did you mean 'motor'?)`` for the closest of ``choices`` to a misspelt ``word``
    (difflib's ratio at least 0.6), or an empty string when nothing is close."""
    if not isinstance(word, str):
        return ""
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    if not close and word.lower() != word:
        close = difflib.get_close_matches(word.lower(), list(choices), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""
