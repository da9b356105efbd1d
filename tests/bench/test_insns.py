"""bench/insns.py: instructions per element counted from `objdump -d` of a compiled binary.

The loops are written in inline assembly, so their length and stride are known exactly and
do not depend on the compiler: a 6-instruction loop walking 32 bytes per iteration is 3
instructions per 16-byte element and 6 per 32-byte element.  No timing is measured.
"""

from __future__ import annotations

import platform
import shutil
import subprocess

import pytest

from pgagen.bench import load

insns = load("insns")

pytestmark = pytest.mark.skipif(
    shutil.which("gcc") is None or shutil.which("objdump") is None
    or platform.machine() not in ("x86_64", "AMD64"), reason="needs gcc, objdump and x86-64")

SOURCE = r"""
#include <stddef.h>
/* a loop of 6 instructions: two pointers advanced by 32 and 16 bytes, a counter, a branch */
__attribute__((noinline)) void walk(float *p, float *q, size_t n)
{
    __asm__ volatile(
        "1:\n\t"
        "vmovups (%0), %%xmm0\n\t"
        "vmovups %%xmm0, (%1)\n\t"
        "add $32, %0\n\t"
        "add $16, %1\n\t"
        "dec %2\n\t"
        "jnz 1b\n\t"
        : "+r"(p), "+r"(q), "+r"(n) :: "xmm0", "memory", "cc");
}

/* an outer loop around an inner loop of 4 instructions (index scaled by 8, stride 8): the
 * inner one is the hot loop; between markers 0x7123 */
__attribute__((noinline)) void nested(double *p, size_t n, size_t m)
{
    __asm__ volatile("nopl 0x7123(%%rax)" ::: "memory");
    __asm__ volatile(
        "2:\n\t"
        "xor %%eax, %%eax\n\t"
        "3:\n\t"
        "vaddsd (%0,%%rax,8), %%xmm1, %%xmm1\n\t"
        "inc %%rax\n\t"
        "cmp %1, %%rax\n\t"
        "jne 3b\n\t"
        "dec %2\n\t"
        "jnz 2b\n\t"
        : "+r"(p), "+r"(n), "+r"(m) :: "rax", "xmm1", "memory", "cc");
    __asm__ volatile("nopw 0x7123(%%rax)" ::: "memory");
}

/* a loop of 3 instructions, then a jump back to an exit block that returns (no loop) */
__attribute__((noinline)) void exits(float *p, size_t n)
{
    __asm__ volatile(
        "6:\n\t"
        "add $8, %0\n\t"
        "dec %1\n\t"
        "jnz 6b\n\t"
        "jmp 7f\n\t"
        "8:\n\t"
        "nop\n\tnop\n\tnop\n\tnop\n\t"
        "ret\n\t"
        "7:\n\t"
        "test %1, %1\n\t"
        "jmp 8b\n\t"
        : "+r"(p), "+r"(n) :: "memory", "cc");
}

/* no loop of its own: calls walk (found through the call) */
__attribute__((noinline)) void calls(float *p, float *q, size_t n) { walk(p, q, n); }

int main(void) { return 0; }
"""


@pytest.fixture(scope="module")
def exe(tmp_path_factory):
    d = tmp_path_factory.mktemp("insns")
    (d / "loops.c").write_text(SOURCE)
    subprocess.run(["gcc", "-O2", "-o", str(d / "loops"), str(d / "loops.c")], check=True)
    return d / "loops"


def test_symbol_loop_length_and_stride(exe):
    # stride: the larger of the two pointer increments, 32 bytes; 16-byte elements -> 2 each
    got = insns.count(exe, {"a": ("symbol", "walk"), "b": ("symbol", "walk")},
                      {"a": 16, "b": 32})
    assert (got["a"].per_iter, got["a"].elems, got["a"].insns) == (6, 2, 3.0)
    assert (got["b"].per_iter, got["b"].elems, got["b"].insns) == (6, 1, 6.0)


def test_marked_region_takes_the_inner_loop(exe):
    got = insns.count(exe, {"x": ("mark", 0x7123)}, {"x": 8})["x"]
    # vaddsd, inc, cmp, jne: the scaled index (×8) advances 8 bytes per iteration
    assert (got.per_iter, got.elems) == (4, 1)


def test_loop_found_through_a_call(exe):
    got = insns.count(exe, {"c": ("symbol", "calls")}, {"c": 16})["c"]
    assert (got.per_iter, got.elems) == (6, 2)


def test_a_jump_back_to_an_exit_block_is_no_loop(exe):
    got = insns.count(exe, {"e": ("symbol", "exits")}, {"e": 8})["e"]
    assert (got.per_iter, got.elems) == (3, 1)


def test_missing_region_is_none(exe):
    got = insns.count(exe, {"m": ("mark", 0x7999), "s": ("symbol", "main")},
                      {"m": 8, "s": 8})
    assert got == {"m": None, "s": None}
