"""Optimize: structuring — a scheduled program's selects become ``If`` statements.

Every select (a guarded special case: a series near zero, a sign choice) becomes the two
branches of an If; every other statement goes into the innermost block that all its uses
share (the top level, or one branch of one If), and selects with the same comparison share
one If where the statement order allows it.  So the general path (every ``other`` block)
executes exactly the statements it needs, which is what :mod:`pgagen.optimize.cost` counts.
"""

from __future__ import annotations

import heapq
from collections import Counter

from pgagen.optimize import ir
from pgagen.optimize.ir import If, Let, Select, Temp, Var


def ref_key(node: ir.Node, defs: dict) -> tuple | None:
    """('temp', k) or ('def', i) when node refers to a statement (a temporary, or a variable
    with a definition in ``defs``), else None."""
    if isinstance(node, Temp):
        return ("temp", node.index)
    if isinstance(node, Var) and node.index in defs:
        return ("def", node.index)
    return None


def _statement_list(prog) -> list[tuple[tuple, object, ir.Node]]:
    """(key, target, expr) in schedule order."""
    defs, outs = dict(prog.defs), dict(prog.outputs)
    items = []
    for key in prog.schedule:
        if key[0] == "temp":
            items.append((key, Temp(key[1]), prog.temps[key[1]]))
        elif key[0] == "def":
            items.append((key, Var(key[1]), defs[key[1]]))
        else:
            items.append((key, key[1], outs[key[1]]))
    return items


def structure(prog) -> list:
    """The program as statements: every select becomes a branch of an If (one If per
    distinct comparison where the order allows it), every other statement lives in the
    innermost block all its uses share: the top level, or one branch of one If."""
    items = _statement_list(prog)
    defs = dict(prog.defs)
    pos = {key: n for n, (key, _, _) in enumerate(items)}

    def deps(node: ir.Node) -> set[int]:
        out = set()
        for sub in node.walk():
            key = ref_key(sub, defs)
            if key is not None:
                out.add(pos[key])
        return out

    conds: dict[tuple, int] = {}
    group: dict[int, int] = {}              # item -> group of its select
    for n, (_, _, expr) in enumerate(items):
        if isinstance(expr, Select):
            group[n] = conds.setdefault((expr.op, expr.lhs, expr.rhs), len(conds))
    while True:
        body = _place(items, group, deps)
        if body is not None:
            return _fold_copies(body, Counter(
                sub for _, _, expr in items for sub in expr.walk()
                if isinstance(sub, (Var, Temp))))
        # an order conflict: give every select its own If and place again (singleton
        # groups cannot conflict: a select's branches come before its users)
        if len(set(group.values())) == len(group):
            raise RuntimeError("cannot order the branches of the program")
        group = {n: i for i, n in enumerate(sorted(group))}


def _place(items, group: dict[int, int], deps) -> list | None:
    """Statements placed into blocks for the grouping ``group``; None on an order cycle."""
    n_items = len(items)
    home: dict[int, object] = {}            # item -> "top" | (group, branch)
    uses: dict[int, list] = {n: [] for n in range(n_items)}
    for n in reversed(range(n_items)):
        key, _, expr = items[n]
        if n in group:
            g = group[n]
            home[n] = "top"
            for d in deps(expr.lhs) | deps(expr.rhs):
                uses[d].append("top")
            for d in deps(expr.then):
                uses[d].append((g, "then"))
            for d in deps(expr.other):
                uses[d].append((g, "other"))
            continue
        locs = set(uses[n]) if key[0] != "out" else {"top"}
        home[n] = locs.pop() if len(locs) == 1 else "top"
        for d in deps(expr):
            uses[d].append(home[n])
    # top-level entries: plain statements at the top, and one per group
    entry = {n: (("g", group[n]) if n in group else
                 ("g", home[n][0]) if home[n] != "top" else ("s", n)) for n in range(n_items)}
    members: dict[object, list[int]] = {}
    for n in range(n_items):
        members.setdefault(entry[n], []).append(n)
    after: dict[object, set] = {e: set() for e in members}
    for n, (_, _, expr) in enumerate(items):
        for d in deps(expr):
            if entry[d] != entry[n]:
                after[entry[n]].add(entry[d])
    order = _topological(members, after)
    if order is None:
        return None
    body: list = []
    for e in order:
        if e[0] == "s":
            _, target, expr = items[e[1]]
            body.append(Let(target, expr))
            continue
        ns = members[e]
        sel = [n for n in ns if n in group]
        first = items[sel[0]][2]
        st = If(ir.Compare(first.op, first.lhs, first.rhs),
                results=[items[n][1] for n in sel])
        for n in ns:
            _, target, expr = items[n]
            if n in group:
                st.then.append(Let(target, expr.then))
                st.other.append(Let(target, expr.other))
            else:
                (st.then if home[n][1] == "then" else st.other).append(Let(target, expr))
        body.append(st)
    return body


def _fold_copies(block: list, refs: Counter) -> list:
    """In each branch, ``s = e; r = s`` with s used only there becomes ``r = e`` (a branch's
    result defined by a statement of its own)."""
    for st in block:
        if not isinstance(st, If):
            continue
        for branch in (st.then, st.other):
            for k, x in enumerate(branch):
                src = x.expr
                if isinstance(x, Let) and isinstance(src, (Var, Temp)) and refs[src] == 1:
                    j = next((j for j, y in enumerate(branch[:k]) if isinstance(y, Let)
                              and y.target == src), None)
                    if j is not None:
                        branch[k] = Let(x.target, branch[j].expr)
                        branch[j] = None
            branch[:] = [x for x in branch if x is not None]
    return block


def _topological(members: dict, after: dict) -> list | None:
    """Entries in dependency order, ties by first schedule position; None on a cycle."""
    first = {e: min(ns) for e, ns in members.items()}
    waiting = {e: len(a) for e, a in after.items()}
    users: dict = {e: [] for e in members}
    for e, a in after.items():
        for d in a:
            users[d].append(e)
    ready = [(first[e], e) for e, k in waiting.items() if k == 0]
    heapq.heapify(ready)
    order = []
    while ready:
        _, e = heapq.heappop(ready)
        order.append(e)
        for u in users[e]:
            waiting[u] -= 1
            if waiting[u] == 0:
                heapq.heappush(ready, (first[u], u))
    return order if len(order) == len(members) else None
