"""Progress and cancellation for long core loops, shared by the CLI and the QGIS feedback."""
from __future__ import annotations

from typing import Callable, Optional

from .errors import RiverCoverError


class Cancelled(RiverCoverError):
    """The user cancelled (QGIS feedback.isCanceled()); nothing is written."""


# A progress callback takes a fraction in [0, 1] and a short message; it may raise Cancelled.
ProgressFn = Optional[Callable[[float, str], None]]


def report(progress: ProgressFn, fraction: float, message: str = "") -> None:
    if progress is not None:
        progress(min(1.0, max(0.0, float(fraction))), message)


def scaled(progress: ProgressFn, lo: float, hi: float) -> ProgressFn:
    """A callback for a sub-stage that maps its 0..1 onto lo..hi of the parent's."""
    if progress is None:
        return None
    return lambda f, msg="": progress(lo + (hi - lo) * min(1.0, max(0.0, f)), msg)
