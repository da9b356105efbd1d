"""Instructions per element of a bench row's hot loop, counted from the compiled assembly.

``objdump -d`` of the bench binary (deterministic, unlike a time): a row's code is found by
its function's symbol (the C rows are named ``noinline`` functions) or between two marker
instructions (the Rust rows are closures: ``nopl ID(%rax)`` before the row's work,
``nopw ID(%rax)`` after it, both executed once per call).  Its loops are the ranges of its
backward branches; the hot loop is the innermost loop that walks the most elements per
iteration (then the longest).  A region without a loop of its own follows its calls into
the functions they name (a batch entry point the compiler did not inline, or a tail call).

Elements per iteration: the loop's induction registers (one constant ``add``/``sub``/
``lea``/``inc`` per iteration) give each memory operand's stride in bytes (base increment +
index increment × scale); the largest stride over the row's element size (``unit`` bytes:
the largest struct the row walks, a scalar for the structure-of-arrays forms) is the
elements per iteration.  ``insns`` = instructions in the loop / elements per iteration.
"""

from __future__ import annotations

import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

_LINE = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
_SYMBOL = re.compile(r"^([0-9a-f]+) <(.+)>:$")
_TARGET = re.compile(r"^([0-9a-f]+) <")
_MEM = re.compile(r"(-?0x[0-9a-f]+|-?\d+)?\((%\w+)?(?:,(%\w+)(?:,(\d))?)?\)")
_MARK = re.compile(r"^(0x[0-9a-f]+)\(%rax\)$")
BEGIN, END = "nopl", "nopw"
#: 32-bit register -> its 64-bit name (an induction variable kept in the low half)
_WIDE = {f"%e{r}": f"%r{r}" for r in ("ax", "bx", "cx", "dx", "si", "di", "bp", "sp")}
_WIDE.update({f"%r{i}d": f"%r{i}" for i in range(8, 16)})


@dataclass(frozen=True)
class Insn:
    """One disassembled instruction: address, mnemonic, operand text."""
    addr: int
    op: str
    args: str


@dataclass(frozen=True)
class Loop:
    """A hot loop: its instructions per iteration, elements per iteration and the ratio."""
    per_iter: int
    elems: int

    @property
    def insns(self) -> float:
        """Instructions per element."""
        return self.per_iter / self.elems


def disassemble(exe: Path) -> tuple[list[Insn], dict[str, tuple[int, int]]]:
    """The binary's instructions (address order) and its functions (symbol -> index range
    into the instructions)."""
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-w", str(exe)],
                          capture_output=True, text=True, check=True).stdout
    insns: list[Insn] = []
    starts: list[tuple[str, int]] = []
    for line in text.splitlines():
        if m := _SYMBOL.match(line):
            starts.append((m.group(2), len(insns)))
        elif m := _LINE.match(line):
            insns.append(Insn(int(m.group(1), 16), m.group(2), m.group(3).split("#")[0].strip()))
    funcs = {}
    for k, (name, lo) in enumerate(starts):
        funcs.setdefault(name, (lo, starts[k + 1][1] if k + 1 < len(starts) else len(insns)))
    return insns, funcs


def _reg(r: str) -> str:
    return _WIDE.get(r, r)


def _signed(v: int) -> int:
    """objdump's immediate (printed unsigned, 32 or 64 bits wide) as a signed number."""
    for bits in (64, 32):
        if v >= 1 << (bits - 1) and v < 1 << bits:
            return v - (1 << bits)
    return v


def _increments(body: list[Insn]) -> dict[str, int]:
    """Induction registers of a loop body: register -> its constant increment per
    iteration (registers written once, by add/sub/inc/lea of themselves)."""
    inc: dict[str, int] = {}
    writes: dict[str, int] = {}
    for i in body:
        parts = [p.strip() for p in re.split(r",(?![^(]*\))", i.args)] if i.args else []
        if not parts:
            continue
        if i.op in ("cmp", "test"):
            continue
        dst = _reg(parts[-1])
        writes[dst] = writes.get(dst, 0) + 1
        if i.op in ("add", "sub") and len(parts) == 2 and parts[0].startswith("$"):
            step = _signed(int(parts[0][1:], 0))
            inc[dst] = step if i.op == "add" else -step
        elif i.op in ("inc", "dec") and len(parts) == 1:
            inc[dst] = 1 if i.op == "inc" else -1
        elif i.op == "lea" and len(parts) == 2:
            m = _MEM.fullmatch(parts[0])
            if m and m.group(2) and _reg(m.group(2)) == dst and not m.group(3):
                inc[dst] = int(m.group(1) or "0", 0)
    return {r: abs(v) for r, v in inc.items() if writes.get(r) == 1 and v}


def _stride(body: list[Insn]) -> int:
    """The largest byte stride of a memory operand of the loop (0: none found)."""
    inc = _increments(body)
    best = 0
    for i in body:
        if i.op.startswith(("j", "call", "nop")) or i.op == "lea":
            continue
        for m in _MEM.finditer(i.args):
            base, index, scale = m.group(2), m.group(3), int(m.group(4) or "1")
            s = inc.get(_reg(base or ""), 0) + inc.get(_reg(index or ""), 0) * scale
            best = max(best, s)
    return best


def _branch_target(i: Insn) -> int | None:
    if not i.op.startswith("j"):
        return None
    m = _TARGET.match(i.args)
    return int(m.group(1), 16) if m else None


def loops(insns: list[Insn], lo: int, hi: int) -> list[tuple[int, int]]:
    """The innermost loops of instructions lo..hi: (first, last) index ranges of the
    backward branches that contain no other one (and no return: a jump back to a shared
    exit block is no loop)."""
    index = {x.addr: k for k, x in enumerate(insns)}
    found = []
    for k in range(lo, hi):
        t = _branch_target(insns[k])
        if t is not None and t <= insns[k].addr and index.get(t, -1) >= lo and \
                not any(x.op.startswith("ret") for x in insns[index[t]:k]):
            found.append((index[t], k))
    return [(a, b) for a, b in found
            if not any((a, b) != (c, d) and a <= c and d <= b for c, d in found)]


def hot_loop(insns: list[Insn], funcs: dict, lo: int, hi: int, unit: int,
             depth: int = 0) -> Loop | None:
    """The hot loop of instructions lo..hi (or of the functions it calls), None if none."""
    best: Loop | None = None
    for a, b in loops(insns, lo, hi):
        body = insns[a:b + 1]
        cand = Loop(len(body), max(1, _stride(body) // unit))
        if best is None or (cand.elems, cand.per_iter) > (best.elems, best.per_iter):
            best = cand
    if best is not None or depth > 1:
        return best
    for i in insns[lo:hi]:
        m = _TARGET.match(i.args) if i.op.startswith(("call", "jmp")) else None
        name = m and re.search(r"<([^>+]+)>", i.args)
        if name and name.group(1) in funcs:
            got = hot_loop(insns, funcs, *funcs[name.group(1)], unit, depth + 1)
            if got is not None:
                return got
    return None


def marked(insns: list[Insn], mark: int) -> tuple[int, int] | None:
    """The index range between the begin and end markers of id ``mark``."""
    begin = end = None
    for k, i in enumerate(insns):
        m = _MARK.match(i.args) if i.op in (BEGIN, END) else None
        if m and int(m.group(1), 16) == mark:
            if i.op == BEGIN and begin is None:
                begin = k
            elif i.op == END and begin is not None and end is None:
                end = k
    return (begin, end) if begin is not None and end is not None else None


def count(exe: Path, where: dict[str, tuple], unit: dict[str, int]) -> dict[str, Loop | None]:
    """Hot loops of the binary's rows: key -> ("symbol", name) or ("mark", id); ``unit``:
    key -> the row's element size in bytes."""
    insns, funcs = disassemble(exe)
    out = {}
    for key, (how, what) in where.items():
        span = funcs.get(what) if how == "symbol" else marked(insns, what)
        out[key] = hot_loop(insns, funcs, *span, unit[key]) if span else None
    return out
