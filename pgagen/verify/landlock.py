"""Verify stage, Landlock (Linux 5.13 and later): a sandboxed child may write only below its
own folder and, from ABI 4 (Linux 6.7), open no TCP connection (docs/design.md §14, docs/service.md
"Threat model").  Reading stays allowed.  A kernel without Landlock leaves the child to the user
switch and the limits of :mod:`pgagen.verify.sandbox`.
"""

from __future__ import annotations

import ctypes
import os
import struct

#: the system calls (the same number on every architecture) and flags
CREATE_RULESET, ADD_RULE, RESTRICT_SELF = 444, 445, 446
CREATE_RULESET_VERSION = 1
RULE_PATH_BENEATH = 1
PR_SET_NO_NEW_PRIVS = 38
#: the write rights of ABI 1 (write, remove, make dir/file/socket/fifo/device/link)
WRITE_ACCESS_V1 = (1 << 1) | (1 << 4) | (1 << 5) | (1 << 6) | (1 << 7) | (1 << 8) | \
    (1 << 9) | (1 << 10) | (1 << 11) | (1 << 12)
REFER, TRUNCATE = 1 << 13, 1 << 14            # ABI 2, ABI 3
NET_BIND_TCP, NET_CONNECT_TCP = 1 << 0, 1 << 1  # ABI 4
#: character devices a child may still open for writing
WRITABLE_DEVICES = ("/dev/null", "/dev/zero", "/dev/full", "/dev/dri")


def abi_version() -> int:
    """The kernel's Landlock ABI version (0: none)."""
    libc = ctypes.CDLL(None, use_errno=True)
    v = libc.syscall(CREATE_RULESET, None, ctypes.c_size_t(0),
                     ctypes.c_uint32(CREATE_RULESET_VERSION))
    return max(0, v)


def confine(folder: str) -> int:
    """Restrict this process and its future children: writes below ``folder`` (and to
    :data:`WRITABLE_DEVICES`) only; no TCP bind or connect where the ABI allows.  Returns
    the ABI used (0: not available, nothing restricted); OSError if a step fails."""
    abi = abi_version()
    if abi < 1:
        return 0
    libc = ctypes.CDLL(None, use_errno=True)
    write = WRITE_ACCESS_V1 | (REFER if abi >= 2 else 0) | (TRUNCATE if abi >= 3 else 0)
    net = NET_BIND_TCP | NET_CONNECT_TCP if abi >= 4 else 0
    attr = struct.pack("=QQ", write, net) if abi >= 4 else struct.pack("=Q", write)
    ruleset = libc.syscall(CREATE_RULESET, attr, ctypes.c_size_t(len(attr)),
                           ctypes.c_uint32(0))
    if ruleset < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset failed")
    try:
        for path in (folder, *WRITABLE_DEVICES):
            _allow(libc, ruleset, path, write)
        if libc.prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 or \
                libc.syscall(RESTRICT_SELF, ruleset, ctypes.c_uint32(0)) != 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self failed")
    finally:
        os.close(ruleset)
    return abi


def _allow(libc, ruleset: int, path: str, write: int) -> None:
    """Allow the write rights below ``path`` (skipped if it does not exist)."""
    try:
        fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
    except OSError:
        return
    try:
        is_dir = os.path.isdir(path)
        rights = write if is_dir else write & ((1 << 1) | TRUNCATE)   # a file: write only
        rule = struct.pack("=Qi", rights, fd)
        if libc.syscall(ADD_RULE, ruleset, ctypes.c_uint32(RULE_PATH_BENEATH), rule,
                        ctypes.c_uint32(0)) != 0:
            raise OSError(ctypes.get_errno(), f"landlock_add_rule {path} failed")
    finally:
        os.close(fd)
