"""Conventions stage: the checks over dimensions and profiles as one report, its text
form, and the ``--dims`` syntax.
"""

from __future__ import annotations

from pgagen.conventions.checks import CHECKS, run_checks
from pgagen.core.profiles import get_profile


def report(dims, profiles, checks=CHECKS, seed: int = 0) -> dict:
    """{"results": [{"profile", "dim", "checks": {name: {status, summary, table}}}],
    "failed": count}."""
    results, failed = [], 0
    for prof in profiles:
        get_profile(prof)
        for d in dims:
            res = run_checks(prof, d, checks, seed)
            failed += sum(1 for r in res.values() if r["status"] == "fail")
            results.append({"profile": prof, "dim": d, "checks": res})
    return {"results": results, "failed": failed}


def format_report(rep: dict) -> str:
    """The text form of :func:`report`'s result, closed by the failure count."""
    lines = []
    for r in rep["results"]:
        lines.append(f"{r['profile']}, d = {r['dim']}")
        for name, c in r["checks"].items():
            lines.append(f"  {name:17s} {c['status']:8s} {c['summary']}")
    total = sum(len(r["checks"]) for r in rep["results"])
    lines.append(f"{total - rep['failed']} of {total} checks without failure, "
                 f"{rep['failed']} failed")
    return "\n".join(lines)


def parse_dims(text: str) -> list[int]:
    """'1-8', '3', '2,3,5' -> sorted list of dimensions (1..8)."""
    bad = ValueError(f"bad --dims '{text}': use e.g. 1-8 or 2,3 (dimensions 1..8)")
    out = set()
    for part in text.split(","):
        part = part.strip()
        lo, sep, hi = part.partition("-")
        if not part:
            continue
        if not (lo.strip().isdecimal() and (hi.strip().isdecimal() or not sep)):
            raise bad
        lo_d, hi_d = int(lo), int(hi) if sep else int(lo)
        if not 1 <= lo_d <= hi_d <= 8:        # checked before the range is expanded
            raise bad
        out |= set(range(lo_d, hi_d + 1))
    if not out:
        raise bad
    return sorted(out)
