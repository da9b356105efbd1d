"""Serve stage, the worker pool: processes with a time and memory budget, behind a bounded
queue, kept at strength by a supervisor (docs/design.md §9, docs/service.md "The worker pool").

Each worker is a fresh ``python -m pgagen.serve.worker`` in its own process group, talking over its
stdin/stdout pipes, with ``RLIMIT_AS`` set to the memory budget; it warms up (one small
derivation) before it takes work.  One thread per worker feeds it jobs from a bounded queue
and waits for the answer at most the server's time budget (a client's own ``timeout`` only
limits how long that client waits, in the app): a worker that runs over is killed with its
whole process tree (compilers and the verify sandbox included), and its job answers with the
cause (time budget, memory budget, killed by a signal, crashed).  A supervisor thread looks
at every worker ten times a second and replaces one that died while idle (killed, crashed,
out of memory), so capacity comes back without traffic.  A full queue raises
:class:`QueueFull` at once (the app answers 503).  While every worker has been busy with one
job for a second and more jobs wait, up to ``max_workers`` spare workers start (and retire
when idle), so even as many blow-ups as workers leave the short requests a way through.
"""

from __future__ import annotations

import itertools
import os
import queue
import subprocess
import sys
import threading
import time
from concurrent.futures import Future
from dataclasses import dataclass, field
from multiprocessing.connection import Connection

from pgagen.serve.jobs import Reply, error_reply
from pgagen.verify.sandbox import exit_cause, kill_tree

#: how long a fresh worker may take to import the engine and warm up
START_TIMEOUT = 120.0
#: a spare worker starts when every worker has run one job this long and jobs wait ...
SPARE_AFTER = 1.0
#: ... and stops after this long without work
SPARE_IDLE = 30.0
#: how often the supervisor looks at the workers (seconds)
SUPERVISE_EVERY = 0.1
#: after a failed start, the supervisor waits this long before the next try (seconds)
RETRY_AFTER = 1.0


class QueueFull(Exception):
    """No room in the queue (the app answers 503)."""


@dataclass
class _Job:
    op: str
    req: dict
    timeout: float
    future: Future = field(default_factory=Future)


class WorkerProcess:
    """One ``python -m pgagen.serve.worker`` and its two pipes."""

    def __init__(self, pool: "WorkerPool", warm: str):
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1",
                   MKL_NUM_THREADS="1")
        cmd = [sys.executable, "-m", "pgagen.serve.worker", str(pool.memory_mb or 0), warm,
               str(pool.max_terms or 0), f"{pool.timeout:g}"]
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     env=env, start_new_session=True, close_fds=True)
        self.send = Connection(os.dup(self.proc.stdin.fileno()), readable=False)
        self.conn = Connection(os.dup(self.proc.stdout.fileno()), writable=False)
        self.proc.stdin.close()
        self.proc.stdout.close()
        self.pid = self.proc.pid

    def wait_ready(self) -> None:
        """Wait for the worker's "ready" (RuntimeError if it does not come)."""
        try:
            if self.conn.poll(START_TIMEOUT) and self.conn.recv() == "ready":
                return
        except (EOFError, OSError):
            pass
        raise RuntimeError(f"worker did not start: it {exit_cause(self.proc.poll())}")

    def alive(self) -> bool:
        """True while the process runs."""
        return self.proc.poll() is None

    def kill(self) -> None:
        """Stop it and everything it started; close the pipes."""
        if self.proc.poll() is None:
            kill_tree(self.pid)
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            pass
        self.send.close()
        self.conn.close()


class _Slot:
    """One place in the pool: its worker process and the thread that feeds it."""

    def __init__(self, pool: "WorkerPool", index: int, spare: bool = False):
        self.pool, self.index, self.spare = pool, index, spare
        self.worker: WorkerProcess | None = None
        self.lock = threading.Lock()              # held while a job runs or on replacement
        self.busy_since: float | None = None
        self.retry_at = 0.0
        self.reviving = False                     # the supervisor is starting its worker
        self.thread = threading.Thread(target=self._run, name=f"pgagen-worker-{index}",
                                       daemon=True)

    def start_process(self, warm: str | None = None) -> None:
        """Start a worker and wait until it is ready (``warm``: "1" warms up before it says
        ready, "2" after, "0" never)."""
        w = WorkerProcess(self.pool, warm or ("1" if self.pool.warm else "0"))
        self.worker = w
        w.wait_ready()

    def alive(self) -> bool:
        """True while this slot's worker runs."""
        return self.worker is not None and self.worker.alive()

    def kill(self) -> None:
        """Stop this slot's worker (if any)."""
        w, self.worker = self.worker, None
        if w is not None:
            w.kill()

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
            with self.lock:
                reply = self._do(job)
            self.pool.jobs += 1
            job.future.set_result(reply)

    def _do(self, job: _Job) -> Reply:
        try:
            if not self.alive():
                self.kill()
                self.start_process("2" if self.pool.warm else "0")
        except Exception as err:
            self.kill()
            return error_reply(503, "unavailable", f"no worker available ({err})")
        w = self.worker
        self.busy_since = time.monotonic()
        try:
            w.send.send((job.op, job.req))
            if w.conn.poll(job.timeout):
                reply, alive = w.conn.recv()
                if not alive:                     # ran out of memory: replace it
                    self._lost()
                return reply
            self._lost()
            return error_reply(422, "budget", f"the request ran past the server's time "
                                              f"budget of {job.timeout:g} s")
        except (EOFError, OSError):
            return self._died(w)
        finally:
            self.busy_since = None

    def _lost(self) -> None:
        self.kill()
        self.pool.restarts += 1

    def _died(self, w: WorkerProcess) -> Reply:
        """The reply for a job whose worker died under it (the cause from its exit)."""
        try:
            rc = w.proc.wait(5)
        except subprocess.TimeoutExpired:
            rc = None
        self._lost()
        if self.pool.closed:
            return error_reply(503, "unavailable", "the server is shutting down")
        return error_reply(503, "killed" if (rc or 0) < 0 else "crashed",
                           f"the worker running the request {exit_cause(rc)}")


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
        self.restarts = 0                         # workers lost (and replaced)
        self.jobs = 0                             # jobs answered by a worker
        self.slots = [_Slot(self, i) for i in range(max(1, workers))]
        self.max_workers = max(len(self.slots), max_workers if max_workers is not None
                               else len(self.slots) + 1)
        self.lock = threading.Lock()
        self.spares_started = 0
        self.closed = False

    def start(self, wait: bool = True) -> None:
        """Start the processes (in parallel), their feeding threads and the supervisor."""
        def first_start(slot: _Slot) -> None:
            try:
                slot.start_process()
            except Exception:
                slot.kill()                       # the supervisor tries again

        starters = [threading.Thread(target=first_start, args=(s,)) for s in self.slots]
        for t in starters:
            t.start()
        if wait:
            for t in starters:
                t.join()
        for s in self.slots:
            s.thread.start()
        threading.Thread(target=self._supervise, name="pgagen-pool-supervisor",
                         daemon=True).start()

    def _supervise(self) -> None:
        """Replace dead idle workers; add a spare while every worker is stuck in a long job
        and jobs wait (so blow-ups do not hold up the short ones)."""
        while not self.closed:
            time.sleep(SUPERVISE_EVERY)
            with self.lock:
                slots = list(self.slots)
            for s in slots:                       # each in a thread: a slow start holds
                if not (s.alive() or s.reviving or s.busy_since or   # up no other slot
                        time.monotonic() < s.retry_at):
                    s.reviving = True
                    threading.Thread(target=self.revive, args=(s,), daemon=True).start()
            self._add_spare(slots)

    def revive(self, slot: _Slot) -> None:
        """Start a new worker in an idle slot whose worker is gone (killed, crashed, out of
        memory); a busy slot's own thread handles its worker."""
        if slot.alive() or time.monotonic() < slot.retry_at or \
                not slot.lock.acquire(blocking=False):
            slot.reviving = False
            return
        try:
            if slot.alive() or self.closed:
                return
            if slot.worker is not None:           # died while idle: count it
                self.restarts += 1
            slot.kill()
            slot.start_process("2" if self.warm else "0")   # ready first, warm after
            if self.closed:
                slot.kill()
        except Exception:
            slot.kill()
            slot.retry_at = time.monotonic() + RETRY_AFTER
        finally:
            slot.reviving = False
            slot.lock.release()

    def _add_spare(self, slots: list[_Slot]) -> None:
        now = time.monotonic()
        stuck = all(s.busy_since is not None and now - s.busy_since > SPARE_AFTER
                    for s in slots)
        if not (stuck and self.queue.qsize() and len(slots) < self.max_workers):
            return
        spare = _Slot(self, len(slots), spare=True)
        try:
            spare.start_process()
        except Exception:
            spare.kill()
            return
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
        with slot.lock:
            slot.kill()

    def submit(self, op: str, req: dict, timeout: float | None = None,
               priority: int = 0) -> Future:
        """Queue a job under the server's time budget (``timeout`` may only shorten it);
        lower ``priority`` first (interactive requests before verification and builds),
        first come first served within one priority."""
        if self.closed:
            raise QueueFull("the server is shutting down")
        if self.queue.qsize() >= self.max_queue:
            raise QueueFull(f"the queue is full ({self.max_queue} requests wait)")
        t = self.timeout if timeout is None else min(float(timeout), self.timeout)
        job = _Job(op, req, t)
        self.queue.put((priority, next(self._order), job))
        return job.future

    def pids(self) -> list[int]:
        """The process ids of the live workers (for tests and operators, not for clients)."""
        with self.lock:
            slots = list(self.slots)
        return [s.worker.pid for s in slots if s.worker is not None and s.alive()]

    def status(self) -> dict:
        """Real capacity: workers alive, busy and idle, the queue, losses and budgets (for
        /v1/health)."""
        with self.lock:
            slots = list(self.slots)
        alive = sum(1 for s in slots if s.alive())
        busy = sum(1 for s in slots if s.busy_since is not None)
        return {"workers": sum(1 for s in slots if not s.spare),
                "spares": sum(1 for s in slots if s.spare), "max_workers": self.max_workers,
                "spares_started": self.spares_started, "alive": alive, "busy": busy,
                "idle": sum(1 for s in slots if s.alive() and s.busy_since is None),
                "queued": self.queue.qsize(), "max_queue": self.max_queue,
                "jobs": self.jobs, "restarts": self.restarts, "timeout_s": self.timeout,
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
