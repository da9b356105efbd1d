"""Verify stage, the sandbox: generated code is compiled and run with least privilege
(docs/design.md §14, docs/service.md "Threat model").

One :class:`Policy` says what a child may use: CPU seconds, address space, file size and
processes (``RLIMIT_CPU``, ``RLIMIT_AS``, ``RLIMIT_FSIZE``, ``RLIMIT_NPROC``), whether its
environment is replaced by a minimal one (``PATH``, ``HOME`` = its temporary folder, ``LANG``)
and, when the caller is root, the unprivileged user it runs as.  :class:`Sandbox` gives a
child its own temporary folder: :meth:`Sandbox.call` runs a Python function in a forked child
(the service's whole ``verify``: compilers, ``ctypes`` calls, the imported module, the GL
context), :meth:`Sandbox.run` a command; with ``confine``, Landlock
(:mod:`pgagen.verify.landlock`) refuses writes outside the folder and TCP connections.  Every compiler that ``verify`` starts goes through
:func:`run_command` under the current policy: the service's (:func:`service_policy`, set by
its workers) or the command line's (:data:`CLI_POLICY`: limits only, as the invoking user,
with its environment).
"""

from __future__ import annotations

import ctypes
import json
import math
import os
import pwd
import resource
import select
import shutil
import signal
import stat
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, NamedTuple

from pgagen.verify import landlock

#: the user a root server runs generated code as: a dedicated one if .ci/install made it
SANDBOX_USERS = ("pgagen-verify", "nobody")
#: the PATH a scrubbed environment starts from, before the server's own (entries the user
#: cannot reach are dropped): .ci/install links a rustup toolchain kept under a root-only
#: home to the first one
SANDBOX_PATH = "/opt/pgagen/rust/bin:/usr/local/bin:/usr/bin:/bin"
PR_SET_PDEATHSIG = 1
#: the most bytes a sandboxed call may answer with
MAX_ANSWER = 64 << 20


@dataclass(frozen=True)
class Policy:
    """Limits and identity of a sandboxed child (None: no limit / no switch)."""
    cpu_s: int | None = 300            # RLIMIT_CPU, per process
    memory_mb: int | None = None       # RLIMIT_AS
    fsize_mb: int | None = 256         # RLIMIT_FSIZE
    nproc: int | None = 256            # RLIMIT_NPROC: tasks beyond those the user has
    user: str | None = None            # run as this user (only when root)
    scrub_env: bool = False            # PATH, HOME = the sandbox folder, LANG only
    confine: bool = False              # Landlock: write below the folder only, no TCP
    wall_s: float | None = None        # wall-clock limit of a call or run


#: the command line's ``pgagen verify``: the invoking user, its environment, limits only
CLI_POLICY = Policy()
_current = CLI_POLICY


def sandbox_user() -> str | None:
    """The unprivileged user to switch to (None when not root or none exists)."""
    if os.geteuid() != 0:
        return None
    for name in SANDBOX_USERS:
        try:
            pwd.getpwnam(name)
            return name
        except KeyError:
            continue
    return None


def service_policy(memory_mb: int | None, timeout: float) -> Policy:
    """What the service's verify runs under: its memory and time budget, a scrubbed
    environment, an unprivileged user when the server is root."""
    return Policy(cpu_s=math.ceil(timeout) + 1, memory_mb=memory_mb, fsize_mb=64, nproc=256,
                  user=sandbox_user(), scrub_env=True, confine=True, wall_s=timeout)


def configure(policy: Policy) -> None:
    """Set the policy of this process's sandboxes and compiler runs."""
    global _current
    _current = policy


def current() -> Policy:
    """The policy set by :func:`configure` (the command line's by default)."""
    return _current


# -- processes --------------------------------------------------------------------------------

def descendants(pid: int) -> list[int]:
    """Every process below ``pid`` (children, grandchildren...), read from /proc."""
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as f:
                line = f.read()
        except OSError:
            continue
        ppid = int(line[line.rindex(b")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def kill_tree(pid: int) -> None:
    """SIGKILL a process, its process group and every process below it with their groups
    (a sandbox runs in a group of its own)."""
    for target in [pid] + descendants(pid):
        for kill in (os.killpg, os.kill):
            try:
                kill(target, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass


def exit_cause(returncode: int | None) -> str:
    """Why a process stopped, in words: the signal that killed it, or its exit status."""
    if returncode is None:
        return "stopped answering"
    if returncode >= 0:
        return f"exited with status {returncode}"
    sig = -returncode
    why = {signal.SIGKILL: " (the machine ran out of memory, or an operator killed it)",
           signal.SIGXCPU: " (its CPU-time limit)",
           signal.SIGXFSZ: " (its file-size limit)"}.get(sig, "")
    try:
        name = signal.Signals(sig).name
    except ValueError:
        name = f"signal {sig}"
    return f"was killed by {name}{why}"


def _tasks_of(uid: int) -> int:
    """Processes and threads the user runs now (what RLIMIT_NPROC counts)."""
    n = 0
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if os.stat(f"/proc/{entry}").st_uid == uid:
                    n += len(os.listdir(f"/proc/{entry}/task"))
            except OSError:
                continue
    return n


def _lower(kind: int, value: int, grace: int = 0) -> None:
    """Set a limit to ``value`` (hard limit ``value + grace``) unless it is lower already."""
    soft, hard = resource.getrlimit(kind)
    if soft != resource.RLIM_INFINITY and soft <= value:
        return
    if hard != resource.RLIM_INFINITY:
        value = min(value, hard)
        grace = min(grace, hard - value)
    try:
        resource.setrlimit(kind, (value, value + grace))
    except (ValueError, OSError):
        pass


def apply_limits(policy: Policy, nproc_base: int) -> None:
    """Lower this process's limits to the policy's (never raises one)."""
    if policy.cpu_s is not None:
        _lower(resource.RLIMIT_CPU, policy.cpu_s, 1)      # SIGXCPU first, SIGKILL 1 s later
    if policy.memory_mb:
        _lower(resource.RLIMIT_AS, policy.memory_mb << 20)
    if policy.fsize_mb is not None:
        _lower(resource.RLIMIT_FSIZE, policy.fsize_mb << 20)
    if policy.nproc is not None:
        _lower(resource.RLIMIT_NPROC, nproc_base + policy.nproc)


def reachable(path: str, uid: int, gid: int) -> bool:
    """Whether ``uid`` (group ``gid``) may enter every folder on the way to ``path``."""
    p = Path(path).resolve()
    for folder in [*reversed(p.parents), p]:
        try:
            st = os.stat(folder)
        except OSError:
            return False
        if uid == 0 or not stat.S_ISDIR(st.st_mode):
            continue
        bit = stat.S_IXUSR if st.st_uid == uid else stat.S_IXGRP if st.st_gid == gid \
            else stat.S_IXOTH
        if not st.st_mode & bit:
            return False
    return True


def minimal_env(home: str, uid: int, gid: int) -> dict[str, str]:
    """PATH (:data:`SANDBOX_PATH`, then the server's folders, those the user can reach),
    HOME and TMPDIR = the sandbox folder, LANG, one BLAS thread; nothing else of the
    server's environment."""
    folders = SANDBOX_PATH.split(os.pathsep) + os.environ.get("PATH", "").split(os.pathsep)
    path = [f for f in dict.fromkeys(folders) if f and reachable(f, uid, gid)]
    return {"PATH": os.pathsep.join(path), "HOME": home, "TMPDIR": home, "LANG": "C.UTF-8",
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}


def run_command(cmd: list[str], cwd: str | None = None, stdin: str | None = None,
                timeout: float | None = None) -> subprocess.CompletedProcess:
    """Run a compiler or tool under the current policy's limits (it inherits this process's
    user and environment, the sandbox's inside a sandbox); text output captured."""
    policy = current()
    base = _tasks_of(os.getuid()) if policy.nproc is not None else 0
    return subprocess.run(cmd, cwd=cwd, input=stdin, capture_output=True, text=True,
                          timeout=timeout, preexec_fn=lambda: apply_limits(policy, base))


class Outcome(NamedTuple):
    """How a sandboxed call ended: kind "ok" (value), "error", "memory", "timeout",
    "killed"; ``message`` says it in words."""
    kind: str
    value: Any
    message: str


class Sandbox:
    """A temporary folder owned by the sandbox user, and children confined to a policy:
    ``with Sandbox(policy) as box: box.call(fn, ...)`` / ``box.run(cmd)``."""

    def __init__(self, policy: Policy | None = None):
        self.policy = policy or current()
        user = pwd.getpwnam(self.policy.user) if self.policy.user and os.geteuid() == 0 \
            else None
        self.uid = user.pw_uid if user else os.getuid()
        self.gid = user.pw_gid if user else os.getgid()
        self.path = Path(tempfile.mkdtemp(prefix="pgagen-sandbox-"))

    def __enter__(self) -> "Sandbox":
        return self

    def __exit__(self, *exc) -> None:
        shutil.rmtree(self.path, ignore_errors=True)

    def give(self) -> None:
        """Hand the folder and what is in it to the sandbox user."""
        if self.uid == os.getuid():
            return
        for root, dirs, files in os.walk(self.path):
            for name in [root, *(os.path.join(root, n) for n in dirs + files)]:
                os.chown(name, self.uid, self.gid)

    def env(self) -> dict[str, str]:
        """The child's environment: minimal, or this process's when the policy keeps it."""
        if self.policy.scrub_env:
            return minimal_env(str(self.path), self.uid, self.gid)
        return dict(os.environ)

    def enter(self, nproc_base: int) -> None:
        """In the child: limits, its folder, its user, then Landlock (the limits are set
        while still allowed; from then on writes outside the folder are refused)."""
        os.setpgid(0, 0)
        apply_limits(self.policy, nproc_base)
        os.chdir(self.path)
        if self.uid != os.getuid():
            os.setgroups([])
            os.setgid(self.gid)
            os.setuid(self.uid)
        if self.policy.confine:
            landlock.confine(str(self.path))

    def run(self, cmd: list[str], stdin: str | None = None) -> subprocess.CompletedProcess:
        """Run a command confined (in the folder, its group killed after it)."""
        self.give()
        base = _tasks_of(self.uid)
        proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, env=self.env(),
                                preexec_fn=lambda: self.enter(base))
        try:
            out, err = proc.communicate(stdin, timeout=self.policy.wall_s)
        except subprocess.TimeoutExpired:
            kill_tree(proc.pid)
            out, err = proc.communicate()
            err += f"\nran past the time budget of {self.policy.wall_s:g} s"
        finally:
            _kill_group(proc.pid)
        return subprocess.CompletedProcess(cmd, proc.returncode, out, err)

    def call(self, fn: Callable[..., Any], *args: Any) -> Outcome:
        """``fn(*args)`` in a forked child confined to the policy; its value (JSON data:
        the child is not trusted, so nothing it sends is unpickled) comes back through a
        pipe, at most :data:`MAX_ANSWER` bytes.  Processes it left behind are killed with
        its group."""
        self.give()
        base = _tasks_of(self.uid)
        env = self.env()
        no_memory = json.dumps(["memory", None, "ran out of memory (the memory budget of "
                                                f"{self.policy.memory_mb} MiB)"]).encode()
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:                              # the child never returns from here
            os.close(r)
            _child(self, fn, args, env, base, w, no_memory)
        os.close(w)
        data, status = None, None
        try:
            data, status = _answer(r, pid, self.policy.wall_s)
            timed_out = data is None and status is None
        finally:
            os.close(r)
            kill_tree(pid)
            if status is None:
                _, status = os.waitpid(pid, 0)
            _kill_group(pid)
        return _outcome(data, timed_out, os.waitstatus_to_exitcode(status), self.policy)


def _kill_group(pgid: int) -> None:
    try:
        os.killpg(pgid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _child(box: Sandbox, fn, args, env: dict, base: int, w: int, no_memory: bytes) -> None:
    """The forked child's whole life: confine, call, send the result, exit."""
    code = 0
    try:
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)   # dies with its parent
        os.environ.clear()
        os.environ.update(env)
        tempfile.tempdir = None                   # found again from TMPDIR (the folder)
        try:
            box.enter(base)
            data = json.dumps(["ok", fn(*args), ""]).encode()
        except MemoryError:
            data = no_memory
        except BaseException as err:              # noqa: BLE001 - reported, not raised
            text = str(err).splitlines()[0] if str(err) else ""
            data = json.dumps(["error", None, f"{type(err).__name__}: {text}"]).encode()
        view = memoryview(len(data).to_bytes(8, "big") + data)
        while view:
            view = view[os.write(w, view):]
    except BaseException:                         # noqa: BLE001
        code = 1
    finally:
        os._exit(code)


def _answer(fd: int, pid: int, wall_s: float | None) -> tuple[bytes | None, int | None]:
    """(the child's length-prefixed answer or None, its wait status or None while it runs),
    read until the answer is complete, the child exits, or the deadline passes (processes
    it started may hold the pipe open: the answer's length, not EOF, ends it)."""
    deadline = None if wall_s is None else time.monotonic() + wall_s
    buf = bytearray()
    status = None
    while deadline is None or time.monotonic() < deadline:
        if len(buf) >= 8 and len(buf) >= 8 + int.from_bytes(buf[:8], "big"):
            return bytes(buf[8:8 + int.from_bytes(buf[:8], "big")]), status
        if len(buf) > MAX_ANSWER or status is not None:
            return b"", status                    # too much, or exited without answering
        chunk = _read_ready(fd, 0.05)
        buf += chunk
        if not chunk:
            done, st = os.waitpid(pid, os.WNOHANG)
            if done:
                status = st
                while len(buf) <= MAX_ANSWER and (chunk := _read_ready(fd, 0)):
                    buf += chunk                  # what it wrote before it exited
    return None, None


def _read_ready(fd: int, wait: float) -> bytes:
    ready, _, _ = select.select([fd], [], [], wait)
    return os.read(fd, 1 << 16) if ready else b""


def _outcome(data: bytes | None, timed_out: bool, code: int, policy: Policy) -> Outcome:
    """The Outcome from the child's answer (or its absence) and its exit code."""
    if timed_out:
        return Outcome("timeout", None, f"ran past the time budget of {policy.wall_s:g} s")
    if data:
        try:
            kind, value, message = json.loads(data)
            return Outcome(str(kind), value, str(message))
        except (ValueError, TypeError):                         # noqa: BLE001 - a truncated answer
            pass
    if code == -signal.SIGXCPU:
        return Outcome("timeout", None, f"ran past its CPU-time limit of {policy.cpu_s} s")
    return Outcome("killed", None, f"the sandboxed child {exit_cause(code)}")
