"""Serve stage, a launcher: start a real ``pgagen serve`` on a free loopback port and wait until it answers
(for the live tests, the browser test and bench/bench_serve.py), and a throw-away
``redis-server`` on loopback for replicas that share a cache."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request


def free_port() -> int:
    """A TCP port free on 127.0.0.1 now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(*args: str, port: int | None = None, ready_timeout: float = 120.0):
    """(process, base URL) of ``python -m pgagen serve --port PORT ARGS...``, once
    /v1/health says ok; raises RuntimeError (with its stderr) if it does not come up."""
    port = port or free_port()
    log = tempfile.TemporaryFile("w+")          # not a pipe: a full pipe would block it
    proc = subprocess.Popen([sys.executable, "-m", "pgagen", "serve", "--host", "127.0.0.1",
                             "--port", str(port), *args], stdout=subprocess.DEVNULL,
                            stderr=log, text=True, start_new_session=True)
    proc.log = log
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + ready_timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            log.seek(0)
            raise RuntimeError(f"pgagen serve exited: {log.read()[-2000:]}")
        try:
            with urllib.request.urlopen(f"{base}/v1/health", timeout=5) as r:
                if json.load(r)["status"] == "ok":
                    return proc, base
        except OSError:
            pass
        time.sleep(0.25)
    stop(proc)
    raise RuntimeError("pgagen serve did not become ready")


def stop(proc: subprocess.Popen) -> None:
    """SIGTERM (uvicorn shuts down, the pool kills its workers), then SIGKILL the group."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    proc.wait(10)


def start_redis(folder: str | os.PathLike, ready_timeout: float = 30.0):
    """(process, URL) of Debian's ``redis-server`` on a free loopback port, working in
    ``folder``, persisting nothing; RuntimeError if it is not installed or does not answer."""
    exe = shutil.which("redis-server")
    if exe is None:
        raise RuntimeError("redis-server is not installed (.ci/install installs it)")
    port = free_port()
    proc = subprocess.Popen([exe, "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                             "--appendonly", "no", "--dir", str(folder)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.monotonic() + ready_timeout
    while time.monotonic() < deadline:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1) as s:
                s.sendall(b"PING\r\n")
                if s.recv(16).startswith(b"+PONG"):
                    return proc, f"redis://127.0.0.1:{port}/0"
        except OSError:
            pass
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    stop(proc)
    raise RuntimeError("redis-server did not answer")
