"""What fits on the vehicle: the fence store in bytes and the mission's capacity.

Takes a `MissionLink` and the items; gives the warning for a fence larger than the store, the error for a
fence the board reports corrupt, the vehicle's capacity (MISSION_COUNT probes, bisection) and, for a
mission it cannot hold whole, the part asked for, with every part written beside the mission.
"""
from __future__ import annotations

import os

from ...errors import RiverCoverError
from ...options import FENCE_STORE_BYTES
from ...progress import ProgressFn, report
from .. import qgcplan, waypoints
from ..items import MissionItem, fence_items_bytes, split_items
from ..output import MIN_MAX_ITEMS, numbered_paths, write_all
from .files import MissionFile
from .link import ACCEPTED, NO_SPACE, INVALID_SEQUENCE, MissionLink, UPLOAD_REPLIES
from .messages import fence_size_text, smaller_fence_advice, _silence_message, _quoted, ack_error


def _warn_of_fence_size(items: list[MissionItem], progress: ProgressFn) -> None:
    if fence_items_bytes(items) > FENCE_STORE_BYTES:
        report(progress, 0.04, f"{fence_size_text(items)}: such a board will refuse it (boards with more storage "
                               "may take it)")


def _raise_if_fence_corrupt(items: list[MissionItem], texts: list[str], stored) -> None:
    """ArduPilot checks a fence against its store without the end marker: a fence that fills the store
    exactly is accepted and then found corrupt (SITL panics "Fence corrupt (offset=672)")."""
    corrupt = [t for t in texts if "corrupt" in t.lower()]
    if not corrupt:
        return
    held = "" if stored is None else f" (it reads back {len(stored)} items)"
    raise RiverCoverError(f"the vehicle took the fence ({len(items)} items) and then said {_quoted(corrupt)}: it "
                          f"holds no usable fence now{held}; {fence_size_text(items)}, so its end marker did not fit; "
                          f"{smaller_fence_advice(items)}")


def _check_part(part) -> None:
    if part is not None and (isinstance(part, bool) or not isinstance(part, int) or part < 1):
        raise RiverCoverError(f"--part must be a whole number >= 1 (got {part!r})")


def _part_that_fits(link: "MissionLink", mission: MissionFile, part: int | None, progress) -> tuple[list, list]:
    """The mission, or the part of it asked for when the vehicle cannot hold it whole (all parts are
    written beside the mission file); with notes that say what was done and what is left."""
    items, n = mission.mission, len(mission.mission)
    capacity = vehicle_capacity(link, n, progress)
    if capacity >= n:
        if part not in (None, 1):
            raise RiverCoverError(f"the vehicle holds the whole mission ({n} items), so there is no part {part}; "
                                  "upload without --part")
        return items, []
    if capacity < MIN_MAX_ITEMS:
        raise RiverCoverError(f"the vehicle has room for only {capacity} mission items; clear it (--clear) or "
                              "check its storage (BRD_SD_MISSION)")
    parts = split_items(items, capacity)
    chosen = part or 1
    if chosen > len(parts):
        raise RiverCoverError(f"the mission splits into {len(parts)} parts of at most {capacity} items; "
                              f"there is no part {chosen}; give --part 1 to {len(parts)}")
    paths = _write_parts(mission, parts)
    rest = [f"{os.path.basename(p)} ({len(m)} items)" for k, (p, m) in enumerate(zip(paths, parts), 1) if k != chosen]
    where = f"; the parts are written as files: {', '.join(rest)}" if paths else ""
    note = (f"the vehicle holds {capacity} mission items and the mission has {n}: uploading part {chosen} of "
            f"{len(parts)} ({len(parts[chosen - 1])} items, starting where part {chosen - 1} ends)" if chosen > 1 else
            f"the vehicle holds {capacity} mission items and the mission has {n}: uploading part 1 of {len(parts)} "
            f"({len(parts[0])} items)")
    report(progress, 0.04, note)
    return parts[chosen - 1], [note + where + f"; upload the next with --part {chosen + 1}"
                               if chosen < len(parts) else note + where]


def _write_parts(mission: MissionFile, parts: list[list[MissionItem]]) -> list[str]:
    """Each part as a file beside the mission, in its format (a .plan part keeps the fence and rally)."""
    if not mission.path:
        return []
    paths = numbered_paths(mission.path, len(parts))
    if mission.path.lower().endswith(".plan"):
        speed = next((i.params[1] for i in mission.mission if i.command == 178), 1.5)
        texts = [qgcplan.format_plan(p, speed, mission.fence, mission.rally) for p in parts]
    else:
        texts = [waypoints.format_waypoints(p) for p in parts]
    write_all(list(zip(paths, texts)))
    return paths


def vehicle_capacity(link: "MissionLink", wanted: int, progress: ProgressFn) -> int:
    """`wanted` if the vehicle takes a MISSION_COUNT of it, else the largest count it takes (bisection
    over counts: NO_SPACE comes at once, before any item). An accepted count starts a transfer that
    the next MISSION_COUNT restarts."""
    if count_accepted(link, wanted):
        return wanted
    report(progress, 0.03, f"the vehicle has no room for {wanted} items; finding how many it holds")
    fits, too_many = 0, wanted
    while too_many - fits > 1:
        middle = (fits + too_many) // 2
        if count_accepted(link, middle):
            fits = middle
        else:
            too_many = middle
    return fits


def count_accepted(link: "MissionLink", count: int) -> bool:
    """Whether the vehicle answers MISSION_COUNT(count) with a request (True) or NO_SPACE (False)."""
    t = link.timeouts
    for _ in range(t.retries + 1):
        link.send_count(count)
        msg = link.receive(UPLOAD_REPLIES, t.item)
        if msg is None:
            continue
        if msg.get_type() != "MISSION_ACK":
            return True
        if msg.type == NO_SPACE:
            return False
        if msg.type not in (ACCEPTED, INVALID_SEQUENCE):
            raise RiverCoverError(ack_error(msg.type, count, None))
    raise RiverCoverError(_silence_message(None, count, t, link))
