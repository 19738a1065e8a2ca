"""Worker threads for the planners' numpy work: one pool shared by every caller (threads, never processes:
the QGIS plugin runs the planner in a QgsTask thread inside QGIS).

RIVERCOVER_THREADS=N says how many threads may work at once, the caller's included (default: the machine's
cores, at most MAX_THREADS); 1 runs everything on the calling thread, in the order it is asked. What is handed to the pool
is pure (numpy ufuncs and cKDTree queries, which release the GIL; no shapely, whose prepared geometries are
not safe to share between threads), so the numbers are the same on any number of threads.

A caller never waits for work that has not started: it takes it back and runs it itself (Task.result), so
work handed out from inside the pool's own threads cannot deadlock, however it nests, and a caller with
nothing else to do works too.
"""
from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor

THREADS_ENV = "RIVERCOVER_THREADS"
MAX_THREADS = 4  # numpy's memory traffic, not its arithmetic, bounds these loops: more threads add little

_pools: dict[int, ThreadPoolExecutor] = {}
_lock = threading.Lock()


def thread_count() -> int:
    """Threads that may work at once: RIVERCOVER_THREADS, else the cores (at most MAX_THREADS)."""
    value = os.environ.get(THREADS_ENV, "").strip()
    if value:
        try:
            return max(1, int(value))
        except ValueError:
            pass
    return max(1, min(MAX_THREADS, os.cpu_count() or 1))


def pool(size: int) -> ThreadPoolExecutor:
    """The shared pool of `size` workers (made once)."""
    with _lock:
        if size not in _pools:
            _pools[size] = ThreadPoolExecutor(size, thread_name_prefix="rivercover")
        return _pools[size]


class Task:
    """fn(*args) on a worker thread; with one thread, on this one when its result is asked for."""

    def __init__(self, fn, *args):
        self.fn, self.args, self.done, self.value = fn, args, False, None
        threads = thread_count()
        self.future = pool(threads - 1).submit(fn, *args) if threads > 1 else None

    def result(self):
        if not self.done:
            # not started (every worker busy): run here rather than wait for one
            ran_here = self.future is None or self.future.cancel()
            self.value = self.fn(*self.args) if ran_here else self.future.result()
            self.done, self.future, self.args = True, None, ()
        return self.value


def parallel_map(fn, items: list) -> list:
    """[fn(x) for x in items]: the pool takes them from the front while this thread works from the back."""
    if len(items) < 2 or thread_count() == 1:
        return [fn(x) for x in items]
    tasks = [Task(fn, x) for x in items[1:]]
    first = fn(items[0])
    rest = [t.result() for t in reversed(tasks)]  # those not started yet run here, the last first
    return [first] + rest[::-1]
