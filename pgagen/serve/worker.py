"""Serve stage, a worker process of ``pgagen serve`` (started by :mod:`pgagen.serve.pool`).

``python -m pgagen.serve.worker MEMORY_MB WARM [MAX_TERMS [TIMEOUT]]``: reads (op, request)
messages on stdin and writes (Reply, still_alive) messages on stdout (multiprocessing
connection framing); its own prints go to stderr.  WARM 1 warms up before it says "ready", 2
right after (a replacement takes work at once), 0 never.  Derivations run under the CLI's
expression-size budget (MAX_TERMS monomials per product, 0: none); ``verify`` runs generated
code in a sandbox under the memory budget and TIMEOUT seconds
(:func:`pgagen.verify.sandbox.service_policy`).  Exits when stdin closes, or after running out
of memory.
"""

from __future__ import annotations

import os
import pickle
import sys
import threading
import time
from multiprocessing.connection import Connection


def _limit_memory(memory_mb: int) -> None:
    if memory_mb > 0:
        import resource

        limit = memory_mb << 20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _warm_up() -> None:
    """Import the engine and fill its caches, so the first request is as fast as the rest
    (the verifier too: a sandboxed child, maybe unprivileged, imports nothing itself)."""
    from pgagen.core.profiles import DEFAULT_PROFILE
    from pgagen.core.targets import LANGUAGES
    from pgagen.serve.jobs import execute, preload_verifier

    preload_verifier()

    execute("gen", {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
                    "assumptions": ["M:normalized", "P:unit"], "profile": DEFAULT_PROFILE,
                    "batch": None, "name": "kernel", "langs": list(LANGUAGES),
                    "scalar": "double", "prefix": None, "highlight": True})


def _try_warm_up() -> None:
    try:
        _warm_up()
    except Exception:                             # a broken engine shows on the first job
        pass


def _exit_with_parent() -> None:
    """A worker whose server died (even mid-job, even by SIGKILL) exits too."""
    parent = os.getppid()

    def watch():
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()


def main(argv: list[str]) -> int:
    """Serve jobs until stdin closes (0) or memory ran out (1)."""
    memory_mb, warm = int(argv[0]), argv[1]
    max_terms = int(argv[2]) if len(argv) > 2 and int(argv[2]) > 0 else None
    timeout = float(argv[3]) if len(argv) > 3 else 20.0
    _exit_with_parent()
    jobs_in = Connection(os.dup(0), writable=False)
    replies = Connection(os.dup(1), readable=False)
    os.dup2(2, 1)                                 # stray prints must not reach the pipe
    _limit_memory(memory_mb)
    from pgagen import budget
    from pgagen.serve.jobs import error_reply, execute
    from pgagen.verify import sandbox

    sandbox.configure(sandbox.service_policy(memory_mb or None, timeout))
    if warm == "1":
        _try_warm_up()
    # made now: when memory runs out there is none left to build or pickle it
    out_of_memory = pickle.dumps((error_reply(422, "budget", "the request ran past the memory "
                                                             f"budget of {memory_mb} MiB"), False))
    replies.send("ready")
    if warm == "2":
        _try_warm_up()
    while True:
        try:
            op, req = jobs_in.recv()
        except (EOFError, OSError):
            return 0
        try:
            with budget.size_budget(max_terms):   # the CLI's --max-terms
                reply = execute(op, req)
        except MemoryError:
            reply = None                          # leave the handler: its frames are freed
        except Exception as err:                  # an engine bug: say so, keep serving
            text = str(err).splitlines()[0] if str(err) else ""
            reply = error_reply(500, "internal", f"{type(err).__name__}: {text}")
        if reply is None:
            replies.send_bytes(out_of_memory)
            return 1                              # a fresh process replaces this one
        replies.send((reply, True))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
