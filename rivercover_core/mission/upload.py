"""Upload a mission to an ArduPilot vehicle over MAVLink (pymavlink) and read it back to check it.

Protocol (MAVLink mission protocol, as ArduPilot speaks it):
    GCS MISSION_COUNT -> vehicle MISSION_REQUEST_INT(seq) or legacy MISSION_REQUEST(seq)
    -> GCS MISSION_ITEM_INT(seq) ... -> vehicle MISSION_ACK(result)
then MISSION_REQUEST_LIST -> MISSION_COUNT -> MISSION_REQUEST_INT(seq) -> MISSION_ITEM_INT, each item
compared with what was sent (item 0 only by command: ArduPilot keeps its own home there).

The same protocol with mission_type FENCE and RALLY carries the geofence and the rally points of a
.plan (sent first, so that a fence the vehicle refuses leaves its mission untouched). The mission's
MISSION_COUNT is answered at once with NO_SPACE when it does not fit: the vehicle's capacity is then
found by further counts (bisection), the mission is split into parts that fit, written beside it,
and the part asked for is uploaded, never a mission the vehicle can only half store.

Every wait is bounded: a silent vehicle gets `retries` resends of `item_timeout` seconds each, and a
whole transfer has an overall budget. ArduPilot answers a repeated item with MISSION_ACK
INVALID_SEQUENCE and asks again by itself a second later, so that ACK is not an error here.

What the vehicle says (STATUSTEXT) is kept: ArduPilot queues its reason for a refusal ("Fence
exceeds storage size", "Only 84 items are supported") and sends it after the MISSION_ACK, so a
refusal waits a moment for it and quotes it. A failed upload says which of fence, rally points and
mission it was, and what this upload left on the vehicle (ArduPilot stores mission and rally items
as they arrive, a fence only whole).
"""
from __future__ import annotations

import os
import re
import socket
import time
from dataclasses import dataclass, field

from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from ..errors import RiverCoverError
from ..options import FENCE_STORE_BYTES
from ..progress import ProgressFn, report
from . import qgcplan, signing, waypoints
from .items import FENCE_VERTEX_BYTES, MissionItem, fence_items_bytes, fence_store_bytes, float32_equal, split_items
from .output import FENCE_SUFFIX, MIN_MAX_ITEMS, RALLY_SUFFIX, numbered_paths, write_all
from .qgcplan import read_plan_file
from .waypoints import HEADER as WAYPOINTS_HEADER, parse_waypoints, read_waypoints

GCS_SYSTEM = 255
GCS_COMPONENT = mavlink2.MAV_COMP_ID_MISSIONPLANNER
MISSION = mavlink2.MAV_MISSION_TYPE_MISSION
FENCE = mavlink2.MAV_MISSION_TYPE_FENCE
RALLY = mavlink2.MAV_MISSION_TYPE_RALLY
TYPE_NAMES = {MISSION: "mission", FENCE: "fence", RALLY: "rally"}
STORE_NAMES = {MISSION: "the mission", FENCE: "the fence", RALLY: "the rally points"}  # what a user calls them
ACCEPTED = mavlink2.MAV_MISSION_ACCEPTED
NO_SPACE = mavlink2.MAV_MISSION_NO_SPACE
INVALID_SEQUENCE = mavlink2.MAV_MISSION_INVALID_SEQUENCE
DEFAULT_BAUD = 115200
GCS_HEARTBEAT_PERIOD = 0.5

CONNECTION_FORMS = ("udpout:HOST:PORT", "udpin:HOST:PORT", "tcp:HOST:PORT", "serial:DEVICE:BAUD")
_NETWORK_PREFIXES = ("udpout:", "udpin:", "udp:", "udpbcast:", "tcp:", "tcpin:")

_ACK_HINTS = {
    mavlink2.MAV_MISSION_DENIED: "; another ground station may be transferring a mission, try again when it is done",
    mavlink2.MAV_MISSION_OPERATION_CANCELLED: "; the vehicle gave up waiting (slow or lossy link), try again, "
                                              "perhaps with a larger --item-timeout",
    mavlink2.MAV_MISSION_ERROR: "; the vehicle is not accepting missions now (is it running one?)",
}
TEXT_WAIT_SETTLE = 0.1  # s: after a STATUSTEXT, how long to wait for the next one of the same burst
SIGNING_WARNING = ("warning: the vehicle signs its messages (MAVLink 2 signing is on) and took this unsigned upload "
                   "only because this link lets unsigned messages through, as ArduPilot's USB port (SERIAL0) always "
                   "does; its other links (a telemetry radio) ignore a ground station that does not sign: give the "
                   "vehicle's key with --signing-key FILE")


@dataclass(frozen=True)
class LinkTimeouts:
    heartbeat: float = 10.0  # seconds to wait for the vehicle's first heartbeat
    item: float = 1.5  # seconds to wait for each reply before resending
    retries: int = 5  # resends after silence before giving up


@dataclass(frozen=True)
class UploadReport:
    connection: str
    target_system: int
    target_component: int
    items: int
    verified: bool
    notes: tuple[str, ...] = ()
    fence_items: int = 0
    rally_items: int = 0

    def summary(self) -> str:
        checked = "read back and verified" if self.verified else "not read back (--no-verify)"
        extra = "".join(f", {n} {what} items" for n, what in ((self.fence_items, "fence"), (self.rally_items, "rally"))
                        if n)
        return (f"uploaded {self.items} mission items{extra} to vehicle {self.target_system}/{self.target_component} "
                f"over {self.connection}; {checked}")


@dataclass(frozen=True)
class MissionFile:
    """What one file asks to store on the vehicle: the mission (home first), fence and rally items."""

    path: str
    mission: list[MissionItem]
    fence: list[MissionItem] = field(default_factory=list)
    rally: list[MissionItem] = field(default_factory=list)


def load_mission(path: str) -> list[MissionItem]:
    """A mission file written by RiverCover (or any GCS): .waypoints (QGC WPL 110) or .plan."""
    return load_mission_file(path).mission


def load_mission_file(path: str, fence: bool = True) -> MissionFile:
    """The mission of a .waypoints or .plan file with, if `fence`, its fence and rally points: those of the
    .plan, or of the .fence and .rally files beside a .waypoints (as `rivercover plan` and `export` write them)."""
    lowered = str(path).lower()
    if lowered.endswith(".waypoints") or lowered.endswith(".txt"):
        mission = read_waypoints(path)
        if not fence:
            return MissionFile(str(path), mission)
        return MissionFile(str(path), mission, _items_beside(path, FENCE_SUFFIX), _items_beside(path, RALLY_SUFFIX))
    if lowered.endswith(".plan"):
        contents = read_plan_file(path)
        if not fence:
            return MissionFile(str(path), contents.mission)
        return MissionFile(str(path), contents.mission, contents.fence, contents.rally)
    raise RiverCoverError(f"cannot upload {path!r}: give a .waypoints or .plan mission "
                          "(write one with 'rivercover export PLAN -o mission.waypoints')")


def _items_beside(path: str, suffix: str) -> list[MissionItem]:
    """The items (QGC WPL 110) of the .fence or .rally file beside a .waypoints mission; none without one."""
    beside = os.path.splitext(str(path))[0] + suffix
    if not os.path.isfile(beside):
        return []
    with open(beside, encoding="utf-8") as fh:
        text = fh.read()
    if text.strip() == WAYPOINTS_HEADER:  # a file with no items: no rally point was written
        return []
    return parse_waypoints(text, source=repr(beside))


@dataclass(frozen=True)
class UploadOptions:
    clear: bool = False  # MISSION_CLEAR_ALL before uploading
    verify: bool = True  # read everything back and compare
    part: int | None = None  # which part of a mission too long for the vehicle (1 = the first)
    signing_key: bytes | None = field(default=None, repr=False)  # MAVLink 2 signing secret


def upload_mission(items: list[MissionItem], connection: str, timeouts: LinkTimeouts = LinkTimeouts(),
                   clear: bool = False, verify: bool = True, progress: ProgressFn = None) -> UploadReport:
    """Send `items` (item 0 = home) to the vehicle on `connection` and, if verify, read them back."""
    return upload_file(MissionFile("", items), connection, timeouts, UploadOptions(clear, verify), progress)


def upload_file(mission: MissionFile, connection: str, timeouts: LinkTimeouts = LinkTimeouts(),
                options: UploadOptions = UploadOptions(), progress: ProgressFn = None) -> UploadReport:
    """Fence, rally points and mission of `mission` to the vehicle on `connection`, each read back
    if verify. A mission longer than the vehicle holds is split into files beside mission.path and
    part `options.part` (default 1) is uploaded."""
    if not mission.mission:
        raise RiverCoverError("the mission is empty; nothing to upload")
    _check_timeouts(timeouts)
    _check_part(options.part)
    conn = open_connection(connection, timeouts, options.signing_key)
    try:
        return _upload_over(conn, mission, connection, timeouts, options, progress)
    except OSError as exc:
        raise RiverCoverError(f"the link to the vehicle on {connection} failed: {exc}") from None
    finally:
        if options.signing_key is not None:
            signing.note_timestamp(conn.mav.signing.timestamp)
        conn.close()


def _upload_over(conn, mission: MissionFile, connection, timeouts, options: UploadOptions, progress) -> UploadReport:
    link = MissionLink.connect(conn, connection, timeouts, progress)
    unsigned_to_a_signer = _warn_if_unsigned_to_a_signer(link, progress)
    stages = [t for t, extra in ((FENCE, mission.fence), (RALLY, mission.rally)) if extra] + [MISSION]
    notes, done, items = [], [], mission.mission
    for k, mission_type in enumerate(stages):
        try:
            if mission_type == MISSION:
                items, stage_notes = _mission_stage(link, mission, options, progress)
            else:
                stage_notes = _store(link.of_type(mission_type), _items_of(mission, mission_type), options, progress)
        except RiverCoverError as exc:
            kept, total = getattr(exc, "items_kept", 0), getattr(exc, "total", 0)
            state = vehicle_state(done, mission_type, kept, total, stages[k + 1:], getattr(exc, "differs", False))
            raise RiverCoverError(f"{exc}; {state}" if state else str(exc)) from None
        notes += stage_notes
        done.append(mission_type)
    if unsigned_to_a_signer or (link.vehicle_signs and link.conn.mav.signing.secret_key is None):
        notes.append(SIGNING_WARNING)
    return UploadReport(connection, link.target_system, link.target_component, len(items), options.verify,
                        tuple(notes), len(mission.fence), len(mission.rally))


def _warn_if_unsigned_to_a_signer(link: "MissionLink", progress: ProgressFn) -> bool:
    """Say at once when a vehicle that signs is sent unsigned messages (they get through only on a link
    that lets them, such as USB); the report says it again at the end."""
    if link.vehicle_signs and link.conn.mav.signing.secret_key is None:
        report(progress, 0.02, SIGNING_WARNING)
        return True
    return False


def _items_of(mission: MissionFile, mission_type: int) -> list[MissionItem]:
    return {MISSION: mission.mission, FENCE: mission.fence, RALLY: mission.rally}[mission_type]


def _mission_stage(link: "MissionLink", mission: MissionFile, options: UploadOptions, progress) -> tuple[list, list]:
    """Clear if asked, find the part that fits, store it: (the items stored, notes)."""
    if options.clear:
        clear_mission(link, progress)
    items, split_notes = _part_that_fits(link, mission, options.part, progress)
    return items, split_notes + _store(link, items, options, progress)


def _store(link: "MissionLink", items: list[MissionItem], options: UploadOptions, progress) -> list[str]:
    """Upload items of the link's mission type and read them back; notes on what went unusually."""
    what = TYPE_NAMES[link.mission_type]
    if link.mission_type == FENCE:
        _warn_of_fence_size(items, progress)
    texts_from = link.text_mark()
    acknowledged = send_mission(link, items, progress)
    notes = [] if acknowledged else [f"the vehicle never acknowledged the {what} upload; the read-back decided"]
    if not acknowledged and not options.verify:
        raise RiverCoverError(f"the vehicle took every {what} item but never acknowledged them; "
                              "upload again without --no-verify to check what it stored")
    stored = None
    if link.mission_type == FENCE and (not options.verify or fence_items_bytes(items) > FENCE_STORE_BYTES):
        link.wait_for_texts(link.timeouts.item)  # "Fence corrupt" comes after the ACK: give it the time it takes
    if options.verify:
        try:
            stored, tolerance_e7 = download_mission(link, progress)
        except RiverCoverError:  # a board whose fence is corrupt may refuse to send it: say why first
            if link.mission_type == FENCE:
                _raise_if_fence_corrupt(items, link.texts_since(texts_from), None)
            raise
    if link.mission_type == FENCE:
        _raise_if_fence_corrupt(items, link.texts_since(texts_from), stored)
    if options.verify:
        problems = compare_missions(items, stored, tolerance_e7, link.mission_type)
        if problems and link.mission_type == FENCE and fence_items_bytes(items) > FENCE_STORE_BYTES:
            problems.append(f"{fence_size_text(items)}; {smaller_fence_advice(items)}")
        _raise_on_differences(problems, what)
        report(progress, 1.0, f"read back {len(stored)} {what} items; they match")
    return notes


# ---------------------------------------------------------------- what the vehicle was left with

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


# ---------------------------------------------------------------- the fence store in bytes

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


# ---------------------------------------------------------------- capacity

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


# ---------------------------------------------------------------- connection

def parse_connection(text: str) -> tuple[str, dict]:
    """(pymavlink device string, options) for udpout:/udpin:/udp:/tcp:HOST:PORT or serial:DEVICE[:BAUD]."""
    text = str(text).strip()
    for prefix in _NETWORK_PREFIXES:
        if text.startswith(prefix):
            host, sep, port = text[len(prefix):].rpartition(":")
            if not sep or not host or ":" in host or not port.isdigit() or not 0 < int(port) < 65536:
                raise RiverCoverError(_bad_connection(text))
            return text, {}
    if text.startswith("serial:"):
        device, _, baud = text[len("serial:"):].rpartition(":")
        if not baud.isdigit():
            device, baud = text[len("serial:"):], str(DEFAULT_BAUD)
        if not device:
            raise RiverCoverError(_bad_connection(text))
        return device, {"baud": int(baud)}
    if text.startswith("/dev/") or re.fullmatch(r"COM\d+", text, re.IGNORECASE):
        return text, {"baud": DEFAULT_BAUD}
    raise RiverCoverError(_bad_connection(text))


def _bad_connection(text: str) -> str:
    return (f"connection {text!r} is not one of {', '.join(CONNECTION_FORMS)} "
            "(e.g. udpin:0.0.0.0:14550, tcp:127.0.0.1:5760, serial:/dev/ttyACM0:115200)")


def open_connection(connection: str, timeouts: LinkTimeouts, signing_key: bytes | None = None):
    """A pymavlink connection that speaks MAVLink 2 (ArduPilot's default), signed with `signing_key`."""
    device, options = parse_connection(connection)
    if device.startswith("tcp:"):
        _check_tcp_reachable(device, timeouts.heartbeat)
    try:
        conn = mavutil.mavlink_connection(device, source_system=GCS_SYSTEM, source_component=GCS_COMPONENT,
                                          retries=0, **options)
    except ImportError as exc:
        raise RiverCoverError(f"cannot open {connection!r}: {exc}; serial links need pyserial "
                              "(pip install pyserial)") from None
    except (OSError, ValueError) as exc:
        raise RiverCoverError(f"cannot open {connection!r}: {exc}") from None
    speak_mavlink2(conn)
    if signing_key is not None:
        conn.setup_signing(signing_key, sign_outgoing=True, link_id=signing.SIGNING_LINK_ID,
                           initial_timestamp=signing.next_timestamp())
    return conn


def speak_mavlink2(conn) -> None:
    """Give the connection its own MAVLink 2 parser/encoder, whatever pymavlink's global dialect is."""
    conn.mav = mavlink2.MAVLink(conn, srcSystem=conn.source_system, srcComponent=conn.source_component)
    conn.mav.robust_parsing = True
    conn.WIRE_PROTOCOL_VERSION = mavlink2.WIRE_PROTOCOL_VERSION
    conn.first_byte = False  # no auto-switching of pymavlink's global dialect


def _check_tcp_reachable(device: str, timeout: float) -> None:
    host, _, port = device[len("tcp:"):].rpartition(":")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as exc:
        raise RiverCoverError(f"cannot reach {device}: {exc}; is the vehicle (or SITL) running?") from None


def _check_timeouts(timeouts: LinkTimeouts) -> None:
    if not (timeouts.heartbeat > 0 and timeouts.item > 0):
        raise RiverCoverError("timeouts must be positive numbers of seconds")
    if timeouts.retries < 0:
        raise RiverCoverError("retries must be 0 or more")


class MissionLink:
    """The connection to one vehicle: sends mission messages, receives the ones meant for us."""

    def __init__(self, conn, target_system: int, target_component: int, timeouts: LinkTimeouts,
                 mission_type: int = MISSION, vehicle_signs: bool = False):
        self.conn = conn
        self.target_system = target_system
        self.target_component = target_component
        self.timeouts = timeouts
        self.mission_type = mission_type
        self.heartbeat_signed = vehicle_signs  # its heartbeat came signed
        self.texts: list[tuple[int, str]] = []  # the vehicle's STATUSTEXTs (severity, text), shared by of_type

    @property
    def vehicle_signs(self) -> bool:
        """The vehicle's messages carry MAVLink 2 signatures (pymavlink counts them, with or without a key)."""
        return self.heartbeat_signed or self.conn.mav.signing.sig_count > 0

    def of_type(self, mission_type: int) -> "MissionLink":
        """The same link for another mission type (FENCE, RALLY)."""
        other = MissionLink(self.conn, self.target_system, self.target_component, self.timeouts, mission_type,
                            self.heartbeat_signed)
        other.texts = self.texts
        return other

    def text_mark(self) -> int:
        return len(self.texts)

    def texts_since(self, mark: int) -> list[str]:
        """The vehicle's warnings and errors since `mark`, each once (its PreArm chatter left out)."""
        out = []
        for severity, text in self.texts[mark:]:
            if severity <= mavlink2.MAV_SEVERITY_WARNING and not text.startswith(("PreArm:", "Arm:")) \
                    and text not in out:
                out.append(text)
        return out

    def wait_for_texts(self, timeout: float) -> None:
        """Wait up to `timeout` for the STATUSTEXT that ArduPilot sends after an ACK, and for the rest of its burst."""
        deadline = time.monotonic() + timeout
        while (remaining := deadline - time.monotonic()) > 0:
            if self.receive(("STATUSTEXT",), remaining) is None:
                return
            deadline = min(deadline, time.monotonic() + TEXT_WAIT_SETTLE)

    @classmethod
    def connect(cls, conn, connection: str, timeouts: LinkTimeouts, progress: ProgressFn) -> "MissionLink":
        report(progress, 0.0, f"waiting for a vehicle heartbeat on {connection}")
        heartbeat = wait_for_vehicle(conn, connection, timeouts.heartbeat)
        signed = bool(heartbeat.get_header().incompat_flags & mavlink2.MAVLINK_IFLAG_SIGNED)
        link = cls(conn, heartbeat.get_srcSystem(), heartbeat.get_srcComponent(), timeouts, vehicle_signs=signed)
        report(progress, 0.02, f"vehicle {link.target_system}/{link.target_component} "
                               f"({_enum_name('MAV_TYPE', heartbeat.type)}) is there")
        return link

    def receive(self, types: tuple[str, ...], timeout: float):
        """The next message of these types meant for us; the vehicle's STATUSTEXTs are kept on the way."""
        deadline = time.monotonic() + timeout
        while (remaining := deadline - time.monotonic()) > 0:
            msg = self.conn.recv_match(type=[*types, "STATUSTEXT"], blocking=True, timeout=remaining)
            if msg is None:
                continue
            if msg.get_type() == "STATUSTEXT":
                if msg.get_srcSystem() == self.target_system:
                    self.texts.append((int(msg.severity), str(msg.text)))
                    if "STATUSTEXT" in types:
                        return msg
                continue
            if self._meant_for_us(msg):
                return msg
        return None

    def _meant_for_us(self, msg) -> bool:
        return (msg.get_srcSystem() == self.target_system
                and getattr(msg, "target_system", GCS_SYSTEM) in (0, GCS_SYSTEM)
                and getattr(msg, "mission_type", MISSION) == self.mission_type)

    def send_count(self, count: int) -> None:
        self.conn.mav.mission_count_send(self.target_system, self.target_component, count, self.mission_type)

    def send_item(self, seq: int, item: MissionItem) -> None:
        x, y = (item.lat_e7, item.lon_e7) if item.has_location else (int(round(item.lat)), int(round(item.lon)))
        self.conn.mav.mission_item_int_send(
            self.target_system, self.target_component, seq, item.frame, item.command,
            int(seq == 0 and self.mission_type == MISSION), int(item.autocontinue), *item.params, x, y, item.alt,
            self.mission_type)

    def send_clear_all(self) -> None:
        self.conn.mav.mission_clear_all_send(self.target_system, self.target_component, self.mission_type)

    def send_request_list(self) -> None:
        self.conn.mav.mission_request_list_send(self.target_system, self.target_component, self.mission_type)

    def send_request(self, seq: int) -> None:
        self.conn.mav.mission_request_int_send(self.target_system, self.target_component, seq, self.mission_type)

    def send_ack(self, result: int) -> None:
        self.conn.mav.mission_ack_send(self.target_system, self.target_component, result, self.mission_type)


def wait_for_vehicle(conn, connection: str, timeout: float):
    """The first heartbeat of an autopilot (not a GCS, not a peripheral); ours go out meanwhile, so
    that a vehicle on a udpout/tcp link learns where to answer."""
    deadline = time.monotonic() + timeout
    next_beat = 0.0
    while (now := time.monotonic()) < deadline:
        if now >= next_beat:
            conn.mav.heartbeat_send(mavlink2.MAV_TYPE_GCS, mavlink2.MAV_AUTOPILOT_INVALID, 0, 0, 0)
            next_beat = now + GCS_HEARTBEAT_PERIOD
        msg = conn.recv_match(type="HEARTBEAT", blocking=True, timeout=min(0.25, deadline - now))
        if msg is not None and msg.type != mavlink2.MAV_TYPE_GCS and msg.autopilot != mavlink2.MAV_AUTOPILOT_INVALID:
            return msg
    if conn.mav.signing.secret_key is not None and conn.mav.signing.badsig_count:
        raise RiverCoverError(f"the vehicle on {connection} sends messages, but signed with another key than the one "
                              "given (--signing-key); give the vehicle's key")
    raise RiverCoverError(f"no vehicle heartbeat on {connection} within {timeout:g} s; check the connection "
                          "(udpin:0.0.0.0:14550 to listen for telemetry, tcp:127.0.0.1:5760 for SITL, "
                          "serial:/dev/ttyACM0:115200 for USB), the link and that the vehicle is powered")


# ---------------------------------------------------------------- upload

UPLOAD_REPLIES = ("MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK")


def send_mission(link: MissionLink, items: list[MissionItem], progress: ProgressFn) -> bool:
    """Answer the vehicle's requests until it accepts. False: every item went out but no final ACK came."""
    accepted = _MissionSender(link, items, progress).run()
    if accepted:
        report(progress, 0.6, f"vehicle accepted {len(items)} items")
    return accepted


class _MissionSender:
    """One upload. After a silence the last message goes again. A vehicle that answers that repeat
    with INVALID_SEQUENCE already holds the item, so its request for the next one was lost: the next
    item is offered unasked (ArduPilot takes an item whose seq is the one it expects)."""

    def __init__(self, link: MissionLink, items: list[MissionItem], progress: ProgressFn):
        self.link, self.items, self.n = link, items, len(items)
        self.texts_from = link.text_mark()
        self.steps = _Steps(progress, self.n, "sent {done}/{total} items", 0.05, 0.6)
        self.progress = progress
        self.sent: set[int] = set()
        self.last_sent: int | None = None
        self.silences = 0
        self.repeated = False  # the last thing sent was a repeat after a silence

    def run(self) -> bool:
        t = self.link.timeouts
        report(self.progress, 0.04, f"sending {self.n} items")
        self.link.send_count(self.n)
        deadline = time.monotonic() + _transfer_budget(t, self.n)
        while time.monotonic() < deadline:
            msg = self.link.receive(UPLOAD_REPLIES, t.item)
            if msg is None:
                outcome = self._after_silence()
            elif msg.get_type() == "MISSION_ACK":
                outcome = self._after_ack(msg.type)
            else:
                outcome = self._send(msg.seq)
            if outcome is not None:
                return outcome
        raise RiverCoverError(f"the upload of {self.n} items did not finish within "
                              f"{_transfer_budget(t, self.n):.0f} s; the link is too lossy or the vehicle "
                              "keeps asking for the same items")

    def _after_silence(self) -> bool | None:
        self.silences += 1
        if self.silences > self.link.timeouts.retries:
            if len(self.sent) == self.n:
                return False
            raise TransferError(_silence_message(self.last_sent, self.n, self.link.timeouts, self.link),
                                self._items_kept(len(self.sent)), self.n)
        if self.last_sent is None:
            self.link.send_count(self.n)
        else:
            self.link.send_item(self.last_sent, self.items[self.last_sent])
        self.repeated = True
        return None

    def _after_ack(self, result: int) -> bool | None:
        if result == ACCEPTED and len(self.sent) == self.n:
            return True
        if result == INVALID_SEQUENCE and self.repeated and self.last_sent is not None:
            return self._send(self.last_sent + 1)
        if result in (ACCEPTED, INVALID_SEQUENCE):  # a stale ACK, or a duplicate item: it will ask again
            return None
        self.link.wait_for_texts(self.link.timeouts.item)
        raise TransferError(refusal_message(self.link.mission_type, self.items, result, self.last_sent,
                                            self.link.texts_since(self.texts_from)),
                            self._items_kept(len(self.sent) - 1 if self.last_sent is not None else 0), self.n)

    def _items_kept(self, count: int) -> int:
        """Items the vehicle already stored: ArduPilot writes mission and rally items as they arrive."""
        return 0 if self.link.mission_type == FENCE else max(count, 0)

    def _send(self, seq: int) -> None:
        self.repeated = False
        if 0 <= seq < self.n:
            self.link.send_item(seq, self.items[seq])
            self.sent.add(seq)
            self.last_sent, self.silences = seq, 0
            self.steps.update(len(self.sent))
        return None


class TransferError(RiverCoverError):
    """A transfer of `total` items that failed, with how many of them the vehicle kept, or that it stored
    something else than was sent (`differs`)."""

    def __init__(self, message: str, items_kept: int = 0, total: int = 0, differs: bool = False):
        super().__init__(message)
        self.items_kept, self.total, self.differs = items_kept, total, differs


def _transfer_budget(t: LinkTimeouts, n: int) -> float:
    return (n + 2) * t.item * (t.retries + 1)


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


def clear_mission(link: MissionLink, progress: ProgressFn) -> None:
    report(progress, 0.03, "clearing the vehicle's mission")
    for _ in range(link.timeouts.retries + 1):
        link.send_clear_all()
        msg = link.receive(("MISSION_ACK",), link.timeouts.item)
        if msg is None:
            continue
        if msg.type != ACCEPTED:
            raise RiverCoverError(f"the vehicle did not clear its mission: {ack_error(msg.type, 0, None)}")
        return
    raise RiverCoverError(f"the vehicle never acknowledged MISSION_CLEAR_ALL "
                          f"({link.timeouts.retries + 1} waits of {link.timeouts.item:g} s)")


# ---------------------------------------------------------------- read back

def download_mission(link: MissionLink, progress: ProgressFn) -> tuple[list[MissionItem], int]:
    """The vehicle's mission, and the position tolerance (degrees x 1e7) its messages allow."""
    report(progress, 0.6, "reading the mission back")
    count = _request_count(link)
    steps = _Steps(progress, max(count, 1), "read {done}/{total} items", 0.6, 1.0)
    items, tolerance_e7 = [], 0
    for seq in range(count):
        msg = _request_item(link, seq)
        items.append(item_from_message(msg))
        if msg.get_type() == "MISSION_ITEM":  # float32 degrees: about 1e-6 deg at these latitudes
            tolerance_e7 = max(tolerance_e7, 100)
        steps.update(seq + 1)
    link.send_ack(ACCEPTED)
    return items, tolerance_e7


def _request_count(link: MissionLink) -> int:
    for _ in range(link.timeouts.retries + 1):
        link.send_request_list()
        msg = link.receive(("MISSION_COUNT", "MISSION_ACK"), link.timeouts.item)
        if msg is None:
            continue
        if msg.get_type() == "MISSION_ACK":
            if msg.type == ACCEPTED:
                continue
            raise RiverCoverError(f"the vehicle would not send its {TYPE_NAMES[link.mission_type]} back: "
                                  f"{_result_text(msg.type)}")
        return int(msg.count)
    raise RiverCoverError(f"the vehicle did not answer MISSION_REQUEST_LIST "
                          f"({link.timeouts.retries + 1} waits of {link.timeouts.item:g} s)")


def _request_item(link: MissionLink, seq: int):
    for _ in range(link.timeouts.retries + 1):
        link.send_request(seq)
        deadline = time.monotonic() + link.timeouts.item
        while (remaining := deadline - time.monotonic()) > 0:
            msg = link.receive(("MISSION_ITEM_INT", "MISSION_ITEM", "MISSION_ACK"), remaining)
            if msg is None:
                break
            if msg.get_type() == "MISSION_ACK":
                if msg.type in (ACCEPTED, INVALID_SEQUENCE):
                    continue
                raise RiverCoverError(f"the vehicle would not send {TYPE_NAMES[link.mission_type]} item {seq} back: "
                                      f"{_result_text(msg.type)}")
            if msg.seq == seq:
                return msg
    raise RiverCoverError(f"the vehicle did not send item {seq} back "
                          f"({link.timeouts.retries + 1} waits of {link.timeouts.item:g} s)")


def item_from_message(msg) -> MissionItem:
    """A MISSION_ITEM_INT (x, y in degrees x 1e7) or legacy MISSION_ITEM (float degrees) as an item."""
    is_int = msg.get_type() == "MISSION_ITEM_INT"
    probe = MissionItem(msg.command, msg.frame)
    scale = 1e-7 if is_int and probe.has_location else 1.0
    return MissionItem(command=msg.command, frame=msg.frame,
                       params=(msg.param1, msg.param2, msg.param3, msg.param4),
                       lat=msg.x * scale, lon=msg.y * scale, alt=msg.z, autocontinue=bool(msg.autocontinue))


def compare_missions(sent: list[MissionItem], stored: list[MissionItem], tolerance_e7: int = 0,
                     mission_type: int = MISSION) -> list[str]:
    """What differs between the items sent and the ones read back (empty: they match).

    In a mission item 0 is compared by command only: ArduPilot replaces the home position with its
    own. Frames and positions are compared for location items; ArduPilot reports its own frame for
    others, and for fence and rally items, which it stores without one.
    """
    if len(stored) != len(sent):
        return [f"the vehicle holds {len(stored)} items, {len(sent)} were sent"]
    problems = []
    is_mission = mission_type == MISSION
    for seq, (a, b) in enumerate(zip(sent, stored)):
        if a.command != b.command:
            problems.append(f"item {seq} is command {b.command}, sent {a.command}")
        elif seq > 0 or not is_mission:
            problems.extend(f"item {seq}: {p}" for p in _item_differences(a, b, tolerance_e7, is_mission))
    return problems


def _item_differences(a: MissionItem, b: MissionItem, tolerance_e7: int, check_frame: bool = True) -> list[str]:
    out = []
    if a.has_location:
        if check_frame and a.frame != b.frame:
            out.append(f"frame {b.frame}, sent {a.frame}")
        if abs(a.lat_e7 - b.lat_e7) > tolerance_e7 or abs(a.lon_e7 - b.lon_e7) > tolerance_e7:
            out.append(f"position {b.lat:.7f},{b.lon:.7f}, sent {a.lat:.7f},{a.lon:.7f}")
        if abs(a.alt - b.alt) > 0.01:
            out.append(f"altitude {b.alt:g}, sent {a.alt:g}")
    for k, (pa, pb) in enumerate(zip(a.params, b.params), start=1):
        if not float32_equal(pa, pb):
            out.append(f"param{k} {pb:g}, sent {pa:g}")
    return out


def _raise_on_differences(problems: list[str], what: str = "mission") -> None:
    if problems:
        shown = "; ".join(problems[:5]) + (f"; and {len(problems) - 5} more" if len(problems) > 5 else "")
        raise TransferError(f"the {what} read back from the vehicle differs from the one sent: {shown}; "
                            "upload it again", differs=True)


# ---------------------------------------------------------------- small helpers

class _Steps:
    """Report progress at every tenth of a count."""

    def __init__(self, progress: ProgressFn, total: int, message: str, lo: float, hi: float):
        self.progress, self.total, self.message, self.lo, self.hi = progress, total, message, lo, hi
        self.tenths = 0

    def update(self, done: int) -> None:
        tenths = done * 10 // self.total
        if tenths > self.tenths:
            self.tenths = tenths
            report(self.progress, self.lo + (self.hi - self.lo) * done / self.total,
                   self.message.format(done=done, total=self.total))


def _enum_name(enum: str, value: int) -> str:
    entry = mavlink2.enums.get(enum, {}).get(value)
    return entry.name if entry is not None else f"{enum} {value}"


def _result_text(result: int) -> str:
    """"MAV_MISSION_ERROR (Generic error / not accepting mission commands at all right now)"."""
    return f"{_enum_name('MAV_MISSION_RESULT', result)} ({_enum_description('MAV_MISSION_RESULT', result)})"


def _enum_description(enum: str, value: int) -> str:
    entry = mavlink2.enums.get(enum, {}).get(value)
    return entry.description.rstrip(".") if entry is not None and entry.description else "unknown result"
