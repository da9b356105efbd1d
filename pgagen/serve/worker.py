"""Serve stage, a worker process of ``pgagen serve`` (started by :mod:`pgagen.serve.pool`).

``python -m pgagen.serve.worker MEMORY_MB WARM [MAX_TERMS]``: reads (op, request) messages on stdin and
writes (Reply, still_alive) messages on stdout (multiprocessing connection framing); its own
prints go to stderr.  Derivations run under the CLI's expression-size budget (MAX_TERMS
monomials per product, 0: none).  Exits when stdin closes, or after running out of memory.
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
    """Import the engine and fill its caches, so the first request is as fast as the rest."""
    from pgagen.core.profiles import DEFAULT_PROFILE
    from pgagen.core.targets import LANGUAGES
    from pgagen.serve.jobs import execute

    execute("gen", {"expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
                    "assumptions": ["M:normalized", "P:unit"], "profile": DEFAULT_PROFILE,
                    "batch": None, "name": "kernel", "langs": list(LANGUAGES),
                    "scalar": "double", "prefix": None, "highlight": True})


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
    memory_mb, warm = int(argv[0]), argv[1] == "1"
    max_terms = int(argv[2]) if len(argv) > 2 and int(argv[2]) > 0 else None
    _exit_with_parent()
    jobs_in = Connection(os.dup(0), writable=False)
    replies = Connection(os.dup(1), readable=False)
    os.dup2(2, 1)                                 # stray prints must not reach the pipe
    _limit_memory(memory_mb)
    from pgagen import budget
    from pgagen.serve.jobs import error_reply, execute

    if warm:
        try:
            _warm_up()
        except Exception:                         # a broken engine shows on the first job
            pass
    # made now: when memory runs out there is none left to build or pickle it
    out_of_memory = pickle.dumps((error_reply(422, "budget", "the request ran past the memory "
                                                             f"budget of {memory_mb} MiB"), False))
    replies.send("ready")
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
