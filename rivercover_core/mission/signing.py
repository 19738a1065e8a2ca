"""MAVLink 2 message signing: the secret key file and a signing timestamp that only moves forward.

A key file holds the 32-byte secret itself or its 64 hex digits (whitespace around them ignored).
The key is never put into a message or a log line: errors name the file and its size only.
"""
from __future__ import annotations

import re
import time

from ..errors import RiverCoverError

KEY_BYTES = 32
SIGNING_LINK_ID = 1  # the link id RiverCover signs with (one link per upload)
SIGNING_EPOCH_UNIX = 1420070400  # 2015-01-01, the MAVLink signing epoch
_HEX_KEY = re.compile(rb"\s*([0-9a-fA-F]{64})\s*")
_last_timestamp = 0


def read_signing_key(path: str) -> bytes:
    """The 32-byte secret of a key file (raw, or 64 hex digits)."""
    try:
        with open(path, "rb") as fh:
            data = fh.read(4096)
    except FileNotFoundError:
        raise RiverCoverError(f"signing key file not found: {path!r}; give the file holding the vehicle's "
                              "32-byte key") from None
    except OSError as exc:
        raise RiverCoverError(f"cannot read the signing key file {path!r}: {exc.strerror}") from None
    if len(data) == KEY_BYTES:
        return data
    match = _HEX_KEY.fullmatch(data)
    if match:
        return bytes.fromhex(match.group(1).decode("ascii"))
    raise RiverCoverError(f"signing key file {path!r} holds {len(data)} bytes that are neither a {KEY_BYTES}-byte "
                          f"key nor its 64 hex digits; give the vehicle's key in one of those forms")


def next_timestamp(now: float | None = None) -> int:
    """The signing timestamp to start a link with (10 microsecond units since 2015): the clock, and
    never at or below the last one this process used, so it only moves forward."""
    global _last_timestamp
    clock = time.time() if now is None else now
    stamp = max(int((max(clock, SIGNING_EPOCH_UNIX) - SIGNING_EPOCH_UNIX) * 100_000), _last_timestamp + 1)
    _last_timestamp = stamp
    return stamp


def note_timestamp(stamp: int) -> None:
    """Remember the timestamp a link ended with, so that the next link starts after it."""
    global _last_timestamp
    _last_timestamp = max(_last_timestamp, int(stamp))
