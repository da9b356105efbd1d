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


#: what each status means, printed above the summary and the full report
LEGEND = ("pass: holds as the PGA guided tour states it; differs: the profile's published "
          "rule gives another sign (by design, not an error); fail: a bug")
STATUSES = ("pass", "differs", "fail")


def _tally(rep: dict) -> str:
    counts = {s: 0 for s in STATUSES}
    for r in rep["results"]:
        for c in r["checks"].values():
            counts[c["status"]] += 1
    return (f"{sum(counts.values())} checks: " +
            ", ".join(f"{n} {s}" for s, n in counts.items()))


def format_report(rep: dict) -> str:
    """The text form of :func:`report`'s result, every check (``--verbose``), with the
    legend and closed by the count of each status."""
    lines = [LEGEND]
    for r in rep["results"]:
        lines.append(f"{r['profile']}, d = {r['dim']}")
        for name, c in r["checks"].items():
            lines.append(f"  {name:17s} {c['status']:8s} {c['summary']}")
    lines.append(_tally(rep))
    return "\n".join(lines)


def format_summary(rep: dict) -> str:
    """The one-screen form of :func:`report`'s result: the legend, one line per profile
    (its count of each status and the checks that differ, with their dimensions), every
    failure in full, and the count of each status."""
    by_profile: dict[str, dict[str, list]] = {}
    fails = []
    for r in rep["results"]:
        row = by_profile.setdefault(r["profile"], {s: [] for s in STATUSES})
        for name, c in r["checks"].items():
            row[c["status"]].append((name, r["dim"]))
            if c["status"] == "fail":
                fails.append(f"fail: {r['profile']}, d = {r['dim']}, {name}: {c['summary']}")
    width = max(len(p) for p in by_profile)
    lines = [LEGEND, f"{'profile':{width}s}  pass  differs  fail  differs in"]
    for prof, row in by_profile.items():
        where: dict[str, list[int]] = {}
        for name, d in row["differs"]:
            where.setdefault(name, []).append(d)
        text = ", ".join(f"{n} (d {','.join(map(str, ds))})" for n, ds in where.items())
        lines.append(f"{prof:{width}s}  {len(row['pass']):4d}  {len(row['differs']):7d}  "
                     f"{len(row['fail']):4d}  {text or '-'}")
    lines += fails
    lines.append(_tally(rep) + " (--verbose: every check)")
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
