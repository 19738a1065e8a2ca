"""What the user is told when a transfer goes wrong.

Takes the vehicle's answer (a MISSION_ACK result, its STATUSTEXT, silence) and what was sent; gives the
one-line errors and notes: why the vehicle refused and what to do, what a failed upload left on it
(vehicle_state), the fence's size against the store (fence_size_text, smaller_fence_advice), and the
warning for an unsigned upload to a vehicle that signs.
"""
from __future__ import annotations

import re

from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from ...errors import RiverCoverError
from ...options import FENCE_STORE_BYTES
from .. import qgcplan
from ..items import FENCE_VERTEX_BYTES, MissionItem, fence_items_bytes, fence_store_bytes
from .link import (MISSION, FENCE, RALLY, TYPE_NAMES, STORE_NAMES, NO_SPACE, LinkTimeouts, MissionLink, _enum_name,
                   _enum_description)


_ACK_HINTS = {
    mavlink2.MAV_MISSION_DENIED: "; another ground station may be transferring a mission, try again when it is done",
    mavlink2.MAV_MISSION_OPERATION_CANCELLED: "; the vehicle gave up waiting (slow or lossy link), try again, "
                                              "perhaps with a larger --item-timeout",
    mavlink2.MAV_MISSION_ERROR: "; the vehicle is not accepting missions now (is it running one?)",
}
SIGNING_WARNING = ("warning: the vehicle signs its messages (MAVLink 2 signing is on) and took this unsigned upload "
                   "only because this link lets unsigned messages through, as ArduPilot's USB port (SERIAL0) always "
                   "does; its other links (a telemetry radio) ignore a ground station that does not sign: give the "
                   "vehicle's key with --signing-key FILE")


def vehicle_state(done: list[int], failed: int, items_kept: int, total: int, not_sent: list[int],
                  differs: bool = False) -> str:
    """What a failed upload leaves on the vehicle, e.g. "the fence is on the vehicle, the rally points are
    not, and the mission was not sent" ("" when the failed store is all there was and nothing of it is kept,
    or it is kept but not as sent, which the error says)."""
    clauses = []
    if done:
        clauses.append(f"{_joined(STORE_NAMES[t] for t in done)} {_is(done)} on the vehicle")
    if differs:
        if done or not_sent:
            clauses.append(f"{STORE_NAMES[failed]} on {'it' if done else 'the vehicle'} is not the one sent")
    elif items_kept:
        noun = "mission items" if failed == MISSION else TYPE_NAMES[failed] + " items"
        clauses.append(f"the vehicle holds {items_kept} of the {total} {noun} of this upload (ArduPilot stores each "
                       "as it arrives): upload again before it drives")
    elif done or not_sent:
        clauses.append(f"{STORE_NAMES[failed]} {_is([failed])} not")
    if not_sent:
        clauses.append(f"{_joined(STORE_NAMES[t] for t in not_sent)} {'was' if len(not_sent) == 1 else 'were'} "
                       "not sent")
    if not clauses:
        return ""
    if not done and not items_kept and not differs:
        return "nothing of this upload is on the vehicle (" + ", and ".join(clauses[1:]) + ")"
    return ", ".join(clauses[:-1]) + (", and " if len(clauses) > 1 else "") + clauses[-1]


def _joined(names) -> str:
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _is(types: list[int]) -> str:
    return "are" if len(types) > 1 or types[0] == RALLY else "is"


def fence_size_text(items: list[MissionItem], store_bytes: int = FENCE_STORE_BYTES) -> str:
    """"the fence takes 679 bytes with its end marker (1 polygon of 84 vertices) where a 16 KB board's
    fence store holds 672"."""
    return (f"the fence takes {fence_items_bytes(items)} bytes with its end marker ({fence_contents(items)}) "
            f"where a 16 KB board's fence store holds {store_bytes}")


def fence_contents(items: list[MissionItem]) -> str:
    """"1 polygon of 84 vertices", "2 polygons of 80 + 3 vertices and 10 circles"."""
    shapes = qgcplan.fence_shapes(items)
    sizes = [len(vertices) for _, vertices in shapes.polygons]
    parts = []
    if len(sizes) == 1:
        parts.append(f"1 polygon of {sizes[0]} vertices")
    elif sizes:
        parts.append(f"{len(sizes)} polygons of {' + '.join(map(str, sizes))} vertices")
    for count, noun in ((len(shapes.circles), "circle"), (len(shapes.return_points), "return point")):
        if count:
            parts.append(f"{count} {noun}{'s' if count != 1 else ''}")
    return _joined(parts) if parts else "no polygon"


def smaller_fence_advice(items: list[MissionItem], store_bytes: int = FENCE_STORE_BYTES,
                         max_items: int | None = None) -> str:
    """The one place that tells the user how to make a fence fit the store (the option to give, and its
    value for a fence of these polygons and circles in `store_bytes`, and in `max_items` items if the
    vehicle said so), or to leave the fence out."""
    shapes = qgcplan.fence_shapes(items)
    polygons = max(len(shapes.polygons), 1)
    others = len(shapes.circles) + len(shapes.return_points)
    overhead = fence_store_bytes([0] * polygons, len(shapes.circles), len(shapes.return_points))
    vertices = (store_bytes - overhead) // FENCE_VERTEX_BYTES
    room = f"{store_bytes} bytes"
    if max_items is not None and max_items - others < vertices:
        vertices, room = max_items - others, f"the vehicle's {max_items} fence items"
    vertices = max(vertices, 3 * polygons)
    return (f"plan or export the mission again with --fence-vertices {vertices} or fewer (the most "
            f"{_polygons(polygons)}{_circles_with(len(shapes.circles))} can have in {room}), or upload it with "
            "--no-fence")


def _polygons(n: int) -> str:
    return "1 polygon" if n == 1 else f"{n} polygons"


def _circles_with(n: int) -> str:
    return "" if n == 0 else f" with {n} circle{'s' if n != 1 else ''}"


class TransferError(RiverCoverError):
    """A transfer of `total` items that failed, with how many of them the vehicle kept, or that it stored
    something else than was sent (`differs`)."""

    def __init__(self, message: str, items_kept: int = 0, total: int = 0, differs: bool = False):
        super().__init__(message)
        self.items_kept, self.total, self.differs = items_kept, total, differs


def _silence_message(last_sent: int | None, n: int, t: LinkTimeouts, link: "MissionLink") -> str:
    waited = f"{t.retries + 1} waits of {t.item:g} s"
    if last_sent is None and link.vehicle_signs and link.conn.mav.signing.secret_key is None:
        return (f"the vehicle signs its messages and ignored the unsigned MISSION_COUNT ({waited}): it accepts only "
                "signed commands; give its key with --signing-key FILE")
    if last_sent is None:
        return (f"the vehicle never asked for the {n} {TYPE_NAMES[link.mission_type]} items ({waited} after "
                "MISSION_COUNT); another ground station may be busy with it, or the link only works one way")
    return (f"the vehicle stopped asking for items after item {last_sent} of {n} {TYPE_NAMES[link.mission_type]} "
            f"items ({waited}); the link was lost")


def refusal_message(mission_type: int, items: list[MissionItem], result: int, last_sent: int | None,
                    texts: list[str]) -> str:
    """Why the vehicle refused a fence, rally points or mission, in its own words, and what to do."""
    said = f"; it said {_quoted(texts)}" if texts else ""
    n = len(items)
    if mission_type == FENCE:
        why = f"; {fence_size_text(items)}" if fence_items_bytes(items) > FENCE_STORE_BYTES else ""
        if result == NO_SPACE:
            fix = smaller_fence_advice(items, max_items=_items_supported(texts))
            return (f"the vehicle's fence store has no room for {n} fence items "
                    f"({_enum_name('MAV_MISSION_RESULT', result)}){said}{why}; {fix}")
        fix = f"; {smaller_fence_advice(items)}" if why else _ACK_HINTS_STORES.get(result, "")
        return f"{_refused('fence', n, result, last_sent, explain=not (said or why))}{said}{why}{fix}"
    if mission_type == RALLY:
        if result == NO_SPACE:
            return (f"the vehicle's rally store has no room for {n} rally points "
                    f"({_enum_name('MAV_MISSION_RESULT', result)}){said}; give fewer landing points (--landing), "
                    "or upload with --no-fence")
        return f"{_refused('rally points', n, result, last_sent)}{said}{_ACK_HINTS_STORES.get(result, '')}"
    return ack_error(result, n, last_sent, said)


_ACK_HINTS_STORES = {result: hint for result, hint in _ACK_HINTS.items() if result != mavlink2.MAV_MISSION_ERROR}


def _refused(what: str, n: int, result: int, last_sent: int | None, explain: bool = True) -> str:
    """"the vehicle refused the fence after item 83 of 84: MAV_MISSION_ERROR", with MAVLink's description of
    the result if `explain` (not when the vehicle's own words say more)."""
    where = "" if last_sent is None else f" after item {last_sent} of {n}"
    description = f" ({_enum_description('MAV_MISSION_RESULT', result)})" if explain else ""
    return f"the vehicle refused the {what}{where}: {_enum_name('MAV_MISSION_RESULT', result)}{description}"


def _items_supported(texts: list[str]) -> int | None:
    """N of ArduPilot's "Only N items are supported" (its answer to a count that does not fit)."""
    for text in texts:
        match = re.fullmatch(r"Only (\d+) items are supported", text.strip())
        if match:
            return int(match.group(1))
    return None


def _quoted(texts: list[str]) -> str:
    return ", ".join(f'"{t}"' for t in texts)


def ack_error(result: int, n: int, last_sent: int | None, said: str = "") -> str:
    """A mission refusal (`said`: "; it said ..." with the vehicle's words, if any)."""
    name = _enum_name("MAV_MISSION_RESULT", result)
    if result == NO_SPACE:
        return (f"the vehicle has no room for {n} mission items ({name}){said}; split the mission with "
                "'rivercover export PLAN -o OUT.waypoints --max-items N' (N within the vehicle's limit, 655 "
                "on a 16 KB board such as a Pixhawk 1) and upload the pieces in turn, or set BRD_SD_MISSION")
    where = "" if last_sent is None else f" after item {last_sent}"
    description = _enum_description("MAV_MISSION_RESULT", result)
    return f"the vehicle refused the mission{where}: {name} ({description}){said}{_ACK_HINTS.get(result, '')}"
