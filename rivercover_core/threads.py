"""Worker threads for the planners' numpy work: one pool shared by every caller (threads, never processes:
the QGIS plugin runs the planner in a QgsTask thread inside QGIS).

RIVERCOVER_THREADS=N says how many threads may work at once, the caller's included (default: the machine's
cores that other programs leave idle, looked at once a second, at most MAX_THREADS); 1 runs everything on
the calling thread. What is handed to the pool is pure (numpy ufuncs and cKDTree queries, which release the
GIL; no shapely, whose prepared geometries are not safe to share between threads), so the numbers are the
same on any number of threads.

A caller never waits for work that has not started: it takes it back and runs it itself (Task.result), so
work handed out from inside the pool's own threads cannot deadlock, however it nests, and a caller with
nothing else to do works too.
"""
from __future__ import annotations

import os
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager

THREADS_ENV = "RIVERCOVER_THREADS"
MAX_THREADS = 4  # numpy's memory traffic, not its arithmetic, bounds these loops: more threads add little
LOAD_SAMPLE_S = 1.0  # how long a look at the machine's other work holds
WORKER_PREFIX = "rivercover"  # the pool's thread names
WORKER_CHUNKS = 4  # a pool worker's chunks of pointwise numpy work, in the caller's (chunk_size)
HANDOFF_S = 0.001  # the GIL's switch interval while the pool works beside the caller's Python (quick_handoffs)

_pool: list[ThreadPoolExecutor] = []
_lock = threading.Lock()
_busy = [0]  # pool workers running a task now
_sampled = [-LOAD_SAMPLE_S, 1]  # (when, threads) of the last look
_handoffs = [0, None]  # (callers inside quick_handoffs, the switch interval before the first)


def thread_count() -> int:
    """Threads that may work at once: RIVERCOVER_THREADS, else the cores (at most MAX_THREADS) that no other
    program keeps busy. On a machine whose cores are all busy a second thread only slows the first (measured
    on the 517 km Jurua with another process on one of 2 cores: plan 35.9 s with 2 threads, 32.0 s with 1)."""
    forced = forced_threads()
    if forced:
        return forced
    now = time.monotonic()
    with _lock:
        if now - _sampled[0] >= LOAD_SAMPLE_S:
            _sampled[:] = [now, max(1, min(MAX_THREADS, usable_cores() - others_running()))]
        return _sampled[1]


def forced_threads() -> int | None:
    """RIVERCOVER_THREADS as a count (at least 1), or None where it is unset or not a number."""
    try:
        return max(1, int(os.environ.get(THREADS_ENV, "")))
    except ValueError:
        return None


def usable_cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def others_running() -> int:
    """Threads of other programs running or ready to run now (Linux's /proc/loadavg; 0 where it is not):
    all that do, less this one and the pool's busy workers."""
    try:
        with open("/proc/loadavg") as f:
            runnable = int(f.read().split()[3].split("/")[0])
    except (OSError, ValueError, IndexError):
        return 0
    return max(0, runnable - 1 - _busy[0])


def pool() -> ThreadPoolExecutor:
    """The shared pool: a worker for every thread but the caller's (made once, as many as may ever work)."""
    with _lock:
        if not _pool:
            most = forced_threads() or min(MAX_THREADS, usable_cores())
            _pool.append(ThreadPoolExecutor(max(1, most - 1), thread_name_prefix=WORKER_PREFIX))
        return _pool[0]


class Task:
    """fn(*args) on a worker thread; with one thread, on this one when its result is asked for."""

    def __init__(self, fn, *args):
        self.fn, self.args, self.done, self.value = fn, args, False, None
        threads = thread_count()
        self.future = pool().submit(busy, fn, *args) if threads > 1 else None

    def result(self):
        if not self.done:
            # not started (every worker busy): run here rather than wait for one
            ran_here = self.future is None or self.future.cancel()
            self.value = self.fn(*self.args) if ran_here else self.future.result()
            self.done, self.future, self.args = True, None, ()
        return self.value


def busy(fn, *args):
    """fn(*args) on a pool worker, counted busy meanwhile (others_running)."""
    with _lock:
        _busy[0] += 1
    try:
        return fn(*args)
    finally:
        with _lock:
            _busy[0] -= 1


def chunk_size(points: int) -> int:
    """Points a chunked pointwise numpy loop takes at a time on this thread: `points` on the caller's,
    WORKER_CHUNKS times as many on a pool worker. A worker waits for the GIL at every numpy call while the
    caller runs Python (the optimal planner lays its joins meanwhile), so it makes fewer, larger calls; the
    caller's stay small for their memory traffic (on one thread, 4 times larger chunks cost the 517 km
    Jurua's plan 1.2 s more; on two, 4 times larger on both threads saved about 1 s)."""
    return points * WORKER_CHUNKS if threading.current_thread().name.startswith(WORKER_PREFIX) else points


@contextmanager
def quick_handoffs():
    """While the pool's numpy work runs beside this thread's Python (the optimal planner's tables): the GIL
    handed over every HANDOFF_S rather than Python's 5 ms, so that a worker waiting for it between two numpy
    calls waits less (the 517 km Jurua on 2 idle cores: plan 13.2-13.8 s -> 10.9-12.2 s, and less CPU). The
    interval is the whole interpreter's: set for the first caller inside, put back after the last."""
    with _lock:
        if _handoffs[0] == 0:
            _handoffs[1] = sys.getswitchinterval()
            sys.setswitchinterval(min(_handoffs[1], HANDOFF_S))
        _handoffs[0] += 1
    try:
        yield
    finally:
        with _lock:
            _handoffs[0] -= 1
            if _handoffs[0] == 0:
                sys.setswitchinterval(_handoffs[1])


def parallel_map(fn, items: list) -> list:
    """[fn(x) for x in items]: the pool takes them from the front while this thread works from the back."""
    if len(items) < 2 or thread_count() == 1:
        return [fn(x) for x in items]
    tasks = [Task(fn, x) for x in items[1:]]
    first = fn(items[0])
    rest = [t.result() for t in reversed(tasks)]  # those not started yet run here, the last first
    return [first] + rest[::-1]
