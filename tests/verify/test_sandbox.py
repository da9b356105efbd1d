"""The verify sandbox (pgagen/verify/sandbox.py, landlock.py, docs/service.md "Threat
model"): stand-ins for hostile generated code read secrets, write outside their folder,
connect out, fork-bomb, allocate, spin and fill the disk; each is stopped or contained.  As
root, the child is not root."""

from __future__ import annotations

import json
import os
import resource
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pgagen.serve.jobs import execute, verify_files
from pgagen.verify import landlock, sandbox
from pgagen.verify.sandbox import Policy, Sandbox, sandbox_user

from helpers import vm_mb

SECRET = "PGAGEN_TEST_SECRET"
ROOT = os.geteuid() == 0
needs_root = pytest.mark.skipif(not ROOT, reason="switching users needs a root test run")
MP = {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
      "assumptions": ["M:normalized", "P:unit"], "profile": "dorst-dekeninck-2022",
      "batch": None, "name": "kernel", "langs": ["c", "python"], "scalar": "double",
      "prefix": None, "highlight": False, "samples": 8}


def service(**kw) -> Policy:
    """The service's policy (a 20 s budget, 1 GiB more than this process has) with some
    limits changed."""
    base = sandbox.service_policy(vm_mb() + 1024, 20.0)
    return Policy(**{**base.__dict__, **kw})


def what_the_child_sees() -> dict:
    return {"secret": os.environ.get(SECRET), "env": sorted(os.environ), "home":
            os.environ["HOME"], "cwd": os.getcwd(), "uid": os.getuid(), "euid": os.geteuid(),
            "as": resource.getrlimit(resource.RLIMIT_AS)[0],
            "cpu": resource.getrlimit(resource.RLIMIT_CPU)[0]}


def test_the_child_has_no_secrets_its_own_folder_and_limits(monkeypatch):
    monkeypatch.setenv(SECRET, "hunter2")
    policy = service()
    with Sandbox(policy) as box:
        out = box.call(what_the_child_sees)
        folder = str(box.path)
    assert out.kind == "ok", out.message
    seen = out.value
    assert seen["secret"] is None and SECRET not in seen["env"]
    assert set(seen["env"]) <= {"PATH", "HOME", "TMPDIR", "LANG", "OPENBLAS_NUM_THREADS",
                                "OMP_NUM_THREADS"}
    assert seen["home"] == seen["cwd"] == folder
    assert seen["as"] == policy.memory_mb << 20 and seen["cpu"] == 21
    assert not Path(folder).exists()                  # removed after use
    if ROOT:
        assert sandbox_user() is not None
        assert seen["uid"] != 0 and seen["euid"] != 0


def test_the_command_line_keeps_its_user_and_environment(monkeypatch):
    monkeypatch.setenv(SECRET, "mine")
    with Sandbox(sandbox.CLI_POLICY) as box:
        seen = box.call(what_the_child_sees).value
    assert seen["secret"] == "mine" and seen["uid"] == os.getuid()
    assert seen["cpu"] == sandbox.CLI_POLICY.cpu_s


def write_to(path: str) -> str:
    Path(path).write_text("escaped")
    return "written"


LANDLOCK = landlock.abi_version()


@pytest.mark.skipif(not (ROOT or LANDLOCK), reason="neither a user switch nor Landlock")
def test_writing_outside_the_folder_is_refused(tmp_path):
    """Even into a folder anyone may write to (Landlock); without Landlock, the user switch
    keeps the child out of the server's folders."""
    tmp_path.chmod(0o777 if LANDLOCK else 0o755)
    target = tmp_path / "canary"
    with Sandbox(service()) as box:
        out = box.call(write_to, str(target))
        inside = box.call(write_to, str(box.path / "mine"))
    assert out.kind == "error" and "PermissionError" in out.message
    assert not target.exists()
    assert inside.kind == "ok"


def connect(port: int) -> str:
    with socket.socket() as s:
        s.settimeout(5)
        s.connect((b"127.0.0.1", port))                 # bytes: no codec to import
        return "connected"


@pytest.mark.skipif(LANDLOCK < 4, reason="Landlock ABI 4 (Linux 6.7) restricts TCP")
def test_the_child_opens_no_tcp_connection():
    with socket.socket() as server:
        server.bind(("127.0.0.1", 0))
        server.listen(1)
        port = server.getsockname()[1]
        with Sandbox(service()) as box:
            out = box.call(connect, port)
        with Sandbox(sandbox.CLI_POLICY) as box:
            assert box.call(connect, port).value == "connected"   # the server's own: allowed
    assert out.kind == "error" and "PermissionError" in out.message


def fork_bomb() -> dict:
    children = 0
    while children < 10_000:
        try:
            pid = os.fork()
        except OSError:
            break
        if pid == 0:
            time.sleep(60)
            os._exit(0)
        children += 1
    return {"children": children, "group": os.getpgid(0)}


def test_a_fork_bomb_is_contained_and_cleaned_up():
    with Sandbox(service(nproc=24)) as box:
        out = box.call(fork_bomb)
    assert out.kind == "ok", out.message
    assert 0 < out.value["children"] <= 24
    group = out.value["group"]
    for _ in range(50):                               # the group is killed with the call
        alive = [p for p in os.listdir("/proc") if p.isdigit() and _pgid(p) == group]
        if not alive:
            break
        time.sleep(0.1)
    assert not alive


def _pgid(pid: str) -> int | None:
    try:
        line = Path(f"/proc/{pid}/stat").read_bytes()
    except OSError:
        return None
    return int(line[line.rindex(b")") + 2:].split()[2])


def allocate(mb: int) -> int:
    return len(bytearray(mb << 20))


def spin() -> None:
    while True:
        pass


def fill(path: str) -> int:
    with open(path, "wb") as f:
        for _ in range(8):
            f.write(b"x" * (1 << 20))
    return 8


def test_memory_cpu_file_size_and_wall_clock_limits_stop_the_child(tmp_path):
    with Sandbox(service(memory_mb=vm_mb() + 256)) as box:
        assert box.call(allocate, 1024).kind == "memory"
        assert box.call(allocate, 16) == ("ok", 16 << 20, "")
    with Sandbox(service(cpu_s=1, wall_s=30)) as box:
        out = box.call(spin)
    assert out.kind == "timeout" and "CPU-time limit of 1 s" in out.message
    with Sandbox(service(fsize_mb=1)) as box:
        out = box.call(fill, str(box.path / "big"))
        assert out.kind == "error" and "File too large" in out.message
        assert (box.path / "big").stat().st_size <= 1 << 20
    with Sandbox(service(wall_s=0.5)) as box:
        t0 = time.monotonic()
        out = box.call(time.sleep, 30)
    assert out.kind == "timeout" and time.monotonic() - t0 < 20


def test_the_child_answers_with_data_only():
    """Nothing the child sends is unpickled: a value that is not JSON data is an error."""
    with Sandbox(service()) as box:
        out = box.call(object)
    assert out.kind == "error" and "not JSON serializable" in out.message


def test_commands_run_confined(monkeypatch):
    monkeypatch.setenv(SECRET, "hunter2")
    with Sandbox(service(cpu_s=7)) as box:
        r = box.run(["sh", "-c", f'echo "${SECRET}|$HOME|$(pwd)|$(id -u)|$(ulimit -t)"'])
        folder = str(box.path)
    secret, home, cwd, uid, cpu = r.stdout.strip().split("|")
    assert r.returncode == 0 and secret == "" and home == cwd == folder and cpu == "7"
    assert (uid != "0") if ROOT else uid == str(os.getuid())


def test_compilers_run_under_the_current_limits():
    before = sandbox.current()
    try:
        sandbox.configure(Policy(cpu_s=9, fsize_mb=3))
        r = sandbox.run_command(["sh", "-c", "ulimit -t; ulimit -f"])
    finally:
        sandbox.configure(before)
    assert r.stdout.split() == ["9", str(3 << 20 >> 9)]     # ulimit -f counts 512-byte blocks


def test_service_verify_of_hostile_python_touches_nothing(tmp_path, monkeypatch):
    """A generated module that, on import, reads a secret and writes it outside its folder:
    under the service's policy the secret is not there and, as root, the write is refused;
    the C kernel of the same files still verifies."""
    monkeypatch.setenv(SECRET, "hunter2")
    tmp_path.chmod(0o755)
    canary = tmp_path / "canary"
    files = json.loads(execute("gen", MP).body)["files"]
    py = next(n for n in files if n.endswith(".py"))
    files[py] += (f"\nimport os\nopen({str(canary)!r}, 'w').write("
                  f"os.environ.get({SECRET!r}, 'no secret'))\n")
    before = sandbox.current()
    try:
        sandbox.configure(service())
        report = verify_files(files, 8)
    finally:
        sandbox.configure(before)
    rows = {(r["kernel"], r["lang"]): r for r in report["rows"]}
    assert rows and rows[("kernel", "c")]["ok"], report["text"]
    if ROOT or LANDLOCK:
        assert not canary.exists() and not rows[("kernel", "python")]["ok"]
    else:
        assert canary.read_text() == "no secret"


#: a fresh process, as a worker is: a GL context this test process may hold from earlier
#: tests does not survive a fork
BOXED = """
import json, sys
from pgagen.serve.jobs import verify_files
from pgagen.verify import sandbox
sandbox.configure(sandbox.service_policy(None, 120.0))
print(json.dumps(verify_files(json.load(sys.stdin), 8)))
"""


def test_the_sandbox_verifies_what_the_command_line_verifies(tmp_path):
    """Every language, under the service's policy (an unprivileged user when root, Landlock,
    a minimal environment): the same rows pass as in the command line's own process."""
    from pgagen.emit.library import write_atomically
    from pgagen.verify.driver import verify_dir

    files = json.loads(execute("gen", {**MP, "langs": ["c", "rust", "glsl", "python"]}).body)[
        "files"]
    out = subprocess.run([sys.executable, "-c", BOXED], input=json.dumps(files), text=True,
                         capture_output=True, timeout=600, check=True).stdout
    boxed = json.loads(out)
    here = verify_dir(write_atomically(files, tmp_path / "lib"), samples=8, out=None)
    assert {(r.kernel, r.lang) for r in here.rows if r.ok} == \
        {(r["kernel"], r["lang"]) for r in boxed["rows"] if r["ok"]}, boxed["text"]
    assert boxed["passed"] == here.passed >= 6
