"""QGIS feedback <-> the core's progress callbacks, and prompt cancellation.

The core reports progress through `progress(fraction, message)` callbacks that may raise
`Cancelled`; `CoreProgress` maps them onto `feedback.setProgress` and raises `Cancelled` once
`feedback.isCanceled()`.

Some core stages run for many seconds between two progress calls (a planner reports only when it
starts and when it is done). `cancel_watch()` covers those: while the core runs, a watcher thread
polls `feedback.isCanceled()` every 0.1 s and, on cancel, raises `Cancelled` asynchronously in the
thread that runs the algorithm (PyThreadState_SetAsyncExc), so pure-Python loops stop at once.
It is armed around core computation and the writing of a mission's files, which go to a staging
folder that is discarded on a cancel (outputs.Outputs), never while QGIS writes output layers.
"""
from __future__ import annotations

import contextlib
import ctypes
import threading
import time

POLL_S = 0.1


def _cancelled_class():
    from rivercover_core.progress import Cancelled

    return Cancelled


class CoreProgress:
    """A core progress callback over a QGIS feedback, for the part [lo, hi] of the algorithm's 0..100."""

    def __init__(self, feedback, lo: float = 0.0, hi: float = 1.0):
        self.feedback = feedback
        self.lo, self.hi = float(lo), float(hi)
        self._last_message = None

    def part(self, lo: float, hi: float) -> "CoreProgress":
        span = self.hi - self.lo
        sub = CoreProgress(self.feedback, self.lo + span * lo, self.lo + span * hi)
        return sub

    def check(self) -> None:
        if self.feedback is not None and self.feedback.isCanceled():
            raise _cancelled_class()("cancelled by the user; nothing was written")

    def __call__(self, fraction: float, message: str = "") -> None:
        self.check()
        if self.feedback is None:
            return
        f = min(1.0, max(0.0, float(fraction)))
        self.feedback.setProgress(100.0 * (self.lo + (self.hi - self.lo) * f))
        if message and message != self._last_message:
            self._last_message = message
            self.feedback.setProgressText(message)


class _AsyncCancel:
    def __init__(self, feedback, exc_type):
        self.feedback = feedback
        self.exc_type = exc_type
        self.target = threading.get_ident()
        self.lock = threading.Lock()
        self.armed = True
        self.fired = False
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._watch, name="rivercover-cancel-watch", daemon=True)

    def _watch(self) -> None:
        while not self.stop.wait(POLL_S):
            if not self.feedback.isCanceled():
                continue
            with self.lock:
                if self.armed:
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(self.target),
                                                               ctypes.py_object(self.exc_type))
                    self.fired = True
            return

    def disarm(self) -> None:
        with self.lock:
            self.armed = False
            if self.fired:
                # not yet delivered (the thread sat in C code until now): withdraw it
                ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(self.target), None)
        self.stop.set()


@contextlib.contextmanager
def cancel_watch(feedback):
    """Run the body so that feedback.cancel() stops it within about POLL_S (raises Cancelled)."""
    if feedback is None:
        yield
        return
    Cancelled = _cancelled_class()
    watch = _AsyncCancel(feedback, Cancelled)
    watch.thread.start()
    try:
        yield
    except Cancelled:
        watch.disarm()
        raise Cancelled("cancelled by the user; nothing was written") from None
    finally:
        watch.disarm()
    if feedback.isCanceled():
        raise Cancelled("cancelled by the user; nothing was written")


def elapsed(t0: float) -> str:
    return f"{time.monotonic() - t0:.1f} s"
