"""Budgets: every derivation runs under a time and an expression-size limit (docs/design.md §8).

* **Time** — ``--timeout SECONDS`` (default :data:`DEFAULT_TIMEOUT`) on every command that
  derives.  :func:`time_budget` arms ``SIGALRM`` (``setitimer``) in the main thread; the
  handler raises :class:`BudgetExceeded`, which derives from ``BaseException`` so that no
  ``except Exception`` inside the engine or sympy can swallow it.  A parallel build also
  hands each worker the remaining time, and the main process stops its workers on expiry.
* **Size** — under :func:`size_budget` (the CLI: ``--max-terms``, default
  :data:`DEFAULT_MAX_TERMS`; library calls have no size limit unless they set one) no
  product of the symbolic engine may hold more than that many monomials, checked after every product
  (:func:`check_size`), and none may take more than :data:`WORK_FACTOR` times as many
  monomial multiplications (:func:`check_work`, checked before it starts).  A lower, internal *expansion* limit (:func:`expansion_limit`) lets
  ``compile_kernel`` notice an expression that expands badly (e.g. ``M >> M >> M >> M`` of
  a general motor) and derive it again with every sandwich / division materialized as a
  sub-kernel, instead of expanding one huge polynomial.

Both errors are one line naming the budget and the option that raises it.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from contextlib import contextmanager

DEFAULT_TIMEOUT = 120.0
#: ``pgagen build``'s default: a whole library, cold (no disk cache), on a small machine
BUILD_TIMEOUT = 1800.0
DEFAULT_MAX_TERMS = 1_000_000
#: monomials of one product above which a kernel is derived with sub-kernels instead
EXPANSION_TERMS = 2_000
#: a product may take at most this many monomial multiplications per allowed result term
WORK_FACTOR = 5


class BudgetExceeded(BaseException):
    """A time or size budget ran out (one-line message)."""

    def __str__(self) -> str:
        return self.args[0] if self.args else "budget exceeded"


class ExpansionTooLarge(Exception):
    """Internal: the expansion limit was hit (compile_kernel then materializes)."""


class _State(threading.local):
    max_terms: int | None = None        # no size limit unless a command sets one
    expansion: int | None = None
    timeout: float | None = None
    deadline: float | None = None


STATE = _State()


def _size(terms: dict) -> int:
    return sum(len(p) for p in terms.values())


def check_size(terms: dict) -> None:
    """Called after each symbolic product with its result's {blade: polynomial} terms."""
    limit = _limit()
    if limit is None:
        return
    n = _size(terms)
    if n > limit:
        if STATE.expansion is not None and limit == STATE.expansion:
            raise ExpansionTooLarge(n)
        raise BudgetExceeded(f"expression-size budget exceeded: a product has {n} terms "
                             f"(limit {STATE.max_terms}); simplify or split the expression, "
                             "or raise the limit with --max-terms N")


def _limit() -> int | None:
    """The tighter of the expansion probe's and the size budget's limits (None: none)."""
    limits = [x for x in (STATE.expansion, STATE.max_terms) if x is not None]
    return min(limits) if limits else None


def check_work(a_terms: dict, b_terms: dict) -> None:
    """Called before each symbolic product: its work (monomial pairs) may not exceed
    :data:`WORK_FACTOR` times the size limit, so a blow-up stops before, not after, it."""
    limit = _limit()
    if limit is None:
        return
    work = _size(a_terms) * _size(b_terms)
    if work > WORK_FACTOR * limit:
        if STATE.expansion is not None and limit == STATE.expansion:
            raise ExpansionTooLarge(work)
        raise BudgetExceeded(f"expression-size budget exceeded: a product needs {work} "
                             f"term multiplications (limit {WORK_FACTOR} x --max-terms "
                             f"{STATE.max_terms}); simplify or split the expression, or "
                             "raise the limit with --max-terms N")


@contextmanager
def expansion_limit(n: int | None = EXPANSION_TERMS):
    """While the block runs, a product over n monomials raises ExpansionTooLarge."""
    old = STATE.expansion
    STATE.expansion = n
    try:
        yield
    finally:
        STATE.expansion = old


@contextmanager
def size_budget(max_terms: int | None = DEFAULT_MAX_TERMS):
    """At most max_terms monomials per product (None: no limit) while the block runs."""
    old = STATE.max_terms
    STATE.max_terms = max_terms
    try:
        yield
    finally:
        STATE.max_terms = old


def timeout_message(seconds: float) -> str:
    """The one-line error of a spent time budget."""
    return (f"time budget of {seconds:g} s exceeded; raise it with --timeout SECONDS "
            "(or simplify the expression, or declare assumptions such as M:normalized)")


def remaining() -> float | None:
    """Seconds left on the current time budget (None: no budget)."""
    if STATE.deadline is None:
        return None
    return max(0.0, STATE.deadline - time.monotonic())


@contextmanager
def time_budget(seconds: float | None):
    """Raise BudgetExceeded in the main thread once ``seconds`` have passed (None or 0: no
    limit).  Elsewhere than the main thread only the deadline is recorded."""
    if not seconds or seconds <= 0:
        yield
        return
    old_deadline, old_timeout = STATE.deadline, STATE.timeout
    STATE.deadline, STATE.timeout = time.monotonic() + seconds, seconds
    main = threading.current_thread() is threading.main_thread() and hasattr(signal,
                                                                             "setitimer")
    if not main:
        try:
            yield
        finally:
            STATE.deadline, STATE.timeout = old_deadline, old_timeout
        return

    def on_alarm(signum, frame):
        raise BudgetExceeded(timeout_message(seconds))

    old_handler = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old_handler)
        STATE.deadline, STATE.timeout = old_deadline, old_timeout


def arm_worker(seconds: float | None, max_terms: int | None) -> None:
    """In a pool worker process: the parent's remaining time and size budgets, for good."""
    STATE.max_terms = max_terms
    if seconds:
        STATE.deadline, STATE.timeout = time.monotonic() + seconds, seconds

        def on_alarm(signum, frame):
            raise BudgetExceeded(timeout_message(seconds))

        signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, seconds)


def check_dim(dim: object, where: str = "--dim") -> int:
    """The cheap check that comes before any allocation: an integer 1..8."""
    if isinstance(dim, bool) or not isinstance(dim, int):
        raise ValueError(f"{where} must be an integer 1..8, got {dim!r}")
    if not 1 <= dim <= 8:
        raise ValueError(f"{where} {dim} is out of range: pgagen handles d = 1..8")
    return dim


@contextmanager
def heartbeat(what: str, stream=None, every: float = 10.0):
    """On a terminal, a line on stderr every ``every`` seconds while a long step runs."""
    stream = stream or sys.stderr
    if not getattr(stream, "isatty", lambda: False)() or os.environ.get("PGAGEN_QUIET"):
        yield
        return
    stop = threading.Event()
    t0 = time.monotonic()
    budget = f" of {STATE.timeout:g} s" if STATE.timeout else ""    # (thread-local)

    def tick():
        while not stop.wait(every):
            stream.write(f"pgagen: {what}: {time.monotonic() - t0:.0f} s{budget}\n")
            stream.flush()

    th = threading.Thread(target=tick, daemon=True)
    th.start()
    try:
        yield
    finally:
        stop.set()
