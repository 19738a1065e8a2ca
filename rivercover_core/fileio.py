"""Atomic file output: a failed or interrupted run leaves no partial file behind."""
from __future__ import annotations

import contextlib
import json
import os
import tempfile

from .errors import RiverCoverError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_write(path: str, mode: str = "w", **kwargs):
    """Open a temporary file beside `path`; rename it over `path` only if the block succeeds."""
    if "b" not in mode:
        kwargs.setdefault("encoding", "utf-8")
    with atomic_path(path) as tmp, open(tmp, mode, **kwargs) as fh:  # closed before atomic_path renames it
        yield fh


@contextlib.contextmanager
def atomic_path(path: str):
    """A temporary path for libraries that write files themselves (rasterio, matplotlib)."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".rivercover-", suffix=os.path.splitext(path)[1], dir=folder)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def read_json(path: str, name: str, hint: str):
    """A JSON document; a missing or malformed file is one RiverCoverError naming `name` and the fix."""
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except FileNotFoundError:
        raise RiverCoverError(f"{name} file not found: {path!r}") from None
    except ValueError as exc:
        raise RiverCoverError(f"{name} {path!r} is not valid JSON ({exc}); {hint}") from None


def first_bytes(path: str, name: str, give: str, empty_fix: str = "", count: int = 4) -> bytes:
    """The first `count` bytes of a file the user names; a missing file, a folder or an empty file is one
    RiverCoverError naming `name` (what the file is) and `give` (what to give instead)."""
    if not os.path.exists(path):
        raise RiverCoverError(f"{name} file not found: {path!r}")
    if os.path.isdir(path):
        raise RiverCoverError(f"{path!r} is a folder; give {give}")
    with open(path, "rb") as fh:
        head = fh.read(count)
    if not head:
        raise RiverCoverError(f"{name} {path!r} is empty" + (f"; {empty_fix}" if empty_fix else ""))
    return head
