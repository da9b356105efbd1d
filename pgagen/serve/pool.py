"""Serve stage, the worker pool: processes with a time and memory budget, behind a bounded
queue.

Each worker is a fresh ``python -m pgagen.serve.worker`` in its own session, talking over its
stdin/stdout pipes, with ``RLIMIT_AS`` set to the memory budget; it warms up (one small
derivation) before it takes work.  One thread per worker
feeds it jobs from a bounded queue and waits for the answer at most the time budget: a
worker that runs over is killed with its whole process group (compilers started by
``verify`` included) and replaced, and its job answers 422; the other workers go on.
A full queue raises :class:`QueueFull` at once (the app answers 503).  While every worker
has been busy with one job for a second and more jobs wait, up to ``max_workers`` spare
workers start (and retire when idle), so even as many blow-ups as workers leave the short
requests a way through.
"""

from __future__ import annotations

import itertools
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from multiprocessing.connection import Connection
from concurrent.futures import Future
from dataclasses import dataclass, field

from pgagen.serve.jobs import Reply, error_reply

#: how long a fresh worker may take to import the engine and warm up
START_TIMEOUT = 120.0
#: a spare worker starts when every worker has run one job this long and jobs wait ...
SPARE_AFTER = 1.0
#: ... and stops after this long without work
SPARE_IDLE = 30.0


class QueueFull(Exception):
    """No room in the queue (the app answers 503)."""


@dataclass
class _Job:
    op: str
    req: dict
    timeout: float
    future: Future = field(default_factory=Future)


class _Slot:
    """One worker process and the thread that feeds it."""

    def __init__(self, pool: "WorkerPool", index: int, spare: bool = False):
        self.pool, self.index, self.spare = pool, index, spare
        self.proc: subprocess.Popen | None = None
        self.conn: Connection | None = None      # replies from the worker
        self.send: Connection | None = None      # jobs to the worker
        self.busy_since: float | None = None
        self.thread = threading.Thread(target=self._run, name=f"pgagen-worker-{index}",
                                       daemon=True)

    def start_process(self) -> None:
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1",
                   MKL_NUM_THREADS="1")
        cmd = [sys.executable, "-m", "pgagen.serve.worker", str(self.pool.memory_mb or 0),
               "1" if self.pool.warm else "0", str(self.pool.max_terms or 0)]
        proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
                                start_new_session=True, close_fds=True)
        self.proc = proc
        self.send = Connection(os.dup(proc.stdin.fileno()), readable=False)
        self.conn = Connection(os.dup(proc.stdout.fileno()), writable=False)
        proc.stdin.close()
        proc.stdout.close()
        if not self.conn.poll(START_TIMEOUT) or self.conn.recv() != "ready":
            raise RuntimeError("worker did not start")

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill(self) -> None:
        proc, self.proc = self.proc, None
        if proc is not None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)   # the worker and its compilers
            except (ProcessLookupError, PermissionError):
                proc.kill()
            proc.wait(10)
        for c in (self.conn, self.send):
            if c is not None:
                c.close()
        self.conn = self.send = None

    def _run(self) -> None:
        while True:
            try:
                _, _, job = self.pool.queue.get(timeout=SPARE_IDLE if self.spare else None)
            except queue.Empty:                   # an idle spare retires
                self.pool.retire(self)
                return
            if job is None:
                self.kill()
                return
            if not job.future.set_running_or_notify_cancel():
                continue
            job.future.set_result(self._do(job))
            if self.proc is None and not self.pool.closed:
                try:                              # replace a killed worker right away
                    self.start_process()
                except Exception:
                    self.kill()                   # retried on the next job

    def _do(self, job: _Job) -> Reply:
        try:
            if not self.alive():
                self.kill()
                self.start_process()
        except Exception as err:
            self.kill()
            return error_reply(503, "unavailable", f"no worker available ({err})")
        self.busy_since = time.monotonic()
        try:
            self.send.send((job.op, job.req))
            if self.conn.poll(job.timeout):
                reply, alive = self.conn.recv()
                if not alive:                     # ran out of memory: replace it
                    self.kill()
                    self.pool.restarts += 1
                return reply
            self.kill()
            self.pool.restarts += 1
            return error_reply(422, "budget", f"the request ran past the time budget of "
                                              f"{job.timeout:g} s")
        except (EOFError, OSError, AttributeError):
            self.kill()                           # died: killed for memory, or crashed
            if self.pool.closed:
                return error_reply(503, "unavailable", "the server is shutting down")
            self.pool.restarts += 1
            return error_reply(422, "budget", "the request stopped its worker (memory "
                                              f"budget {self.pool.memory_mb} MiB)")
        finally:
            self.busy_since = None


class WorkerPool:
    """``workers`` processes; ``submit`` returns a Future of a Reply, or raises QueueFull when
    ``max_queue`` jobs already wait."""

    def __init__(self, workers: int = 2, timeout: float = 20.0, memory_mb: int | None = 2048,
                 max_queue: int = 64, warm: bool = True, max_workers: int | None = None,
                 max_terms: int | None = None):
        self.timeout, self.memory_mb, self.max_queue, self.warm = (timeout, memory_mb,
                                                                   max_queue, warm)
        self.max_terms = max_terms                # expression-size budget (None: none)
        self.queue: queue.PriorityQueue = queue.PriorityQueue()   # (priority, order, job)
        self._order = itertools.count()
        self.restarts = 0
        self.slots = [_Slot(self, i) for i in range(max(1, workers))]
        self.max_workers = max(len(self.slots), max_workers if max_workers is not None
                               else len(self.slots) + 1)
        self.lock = threading.Lock()
        self.spares_started = 0
        self.closed = False

    def start(self, wait: bool = True) -> None:
        """Start the processes (in parallel) and their feeding threads."""
        starters = [threading.Thread(target=s.start_process) for s in self.slots]
        for t in starters:
            t.start()
        if wait:
            for t in starters:
                t.join()
        for s in self.slots:
            s.thread.start()
        if self.max_workers > len(self.slots):
            threading.Thread(target=self._watch, name="pgagen-pool-watch", daemon=True).start()

    def _watch(self) -> None:
        """Add a spare worker while every worker has been busy for SPARE_AFTER seconds and
        jobs wait (so long jobs, blow-ups included, do not hold up the short ones); spares
        retire after SPARE_IDLE idle seconds."""
        while not self.closed:
            time.sleep(0.1)
            now = time.monotonic()
            with self.lock:
                slots = list(self.slots)
            stuck = all(s.busy_since is not None and now - s.busy_since > SPARE_AFTER
                        for s in slots)
            if not (stuck and self.queue.qsize() and len(slots) < self.max_workers):
                continue
            spare = _Slot(self, len(slots), spare=True)
            try:
                spare.start_process()
            except Exception:
                spare.kill()
                continue
            with self.lock:
                if self.closed:
                    spare.kill()
                    return
                self.slots.append(spare)
                self.spares_started += 1
            spare.thread.start()

    def retire(self, slot: _Slot) -> None:
        """Remove an idle spare and stop its process."""
        with self.lock:
            if slot in self.slots:
                self.slots.remove(slot)
        slot.kill()

    def submit(self, op: str, req: dict, timeout: float | None = None,
               priority: int = 0) -> Future:
        """Queue a job; lower ``priority`` first (interactive requests before verification
        and builds), first come first served within one priority."""
        if self.closed:
            raise QueueFull("the server is shutting down")
        if self.queue.qsize() >= self.max_queue:
            raise QueueFull(f"the queue is full ({self.max_queue} requests wait)")
        t = self.timeout if timeout is None else min(float(timeout), self.timeout)
        job = _Job(op, req, t)
        self.queue.put((priority, next(self._order), job))
        return job.future

    def status(self) -> dict:
        """Workers, spares, queue and budgets (for /v1/health)."""
        with self.lock:
            slots = list(self.slots)
        return {"workers": sum(1 for s in slots if not s.spare),
                "spares": sum(1 for s in slots if s.spare), "max_workers": self.max_workers,
                "spares_started": self.spares_started,
                "alive": sum(1 for s in slots if s.alive()),
                "busy": sum(1 for s in slots if s.busy_since is not None),
                "queued": self.queue.qsize(), "max_queue": self.max_queue,
                "restarts": self.restarts, "timeout_s": self.timeout,
                "memory_mb": self.memory_mb, "max_terms": self.max_terms}

    def close(self) -> None:
        """Stop taking jobs, stop every worker (a busy one's job answers 503)."""
        with self.lock:
            self.closed = True
            slots = list(self.slots)
        for _ in slots:
            self.queue.put((1 << 30, next(self._order), None))
        for s in slots:                           # a busy worker's job answers at once
            s.kill()
        for s in slots:
            if s.thread.is_alive():
                s.thread.join(10)
