"""A MAVLink vehicle on UDP loopback that speaks the mission protocol the way ArduPilot does, with faults.

    with VehicleEmulator(Faults(drop_requests={3})) as vehicle:
        upload_mission(items, vehicle.connection_string, ...)
        vehicle.stored  # what the vehicle keeps, as StoredItem

Like ArduPilot it answers an item it did not ask for with MISSION_ACK INVALID_SEQUENCE, re-sends its
pending request when no item arrives for `rerequest_after` seconds, and (by default) replaces item 0
with its own home position when a mission is stored. It runs in a thread on 127.0.0.1 and an
OS-chosen free port.

Its stores are those of a 16 KB board (ArduPilot Rover SITL): 655 mission items (home included),
84 fence items, 50 rally points; a count above one gets MISSION_ACK NO_SPACE at once, then the
STATUSTEXT "Only N items are supported" (MissionItemProtocol::handle_mission_count). The fence
(mission_type FENCE) and rally (RALLY) stores speak the same protocol. As ArduPilot does, mission
and rally items are stored as they arrive (the store cut to the count first), so a transfer refused
half-way leaves a half-written store; a fence is collected and written when its last item arrives,
checked in bytes against the 672-byte fence store (AC_PolyFence_loader::write_fence): more than the
store before the end marker -> MISSION_ACK ERROR and "Fence exceeds storage size", the previous fence
kept; exactly the store (the end marker does not fit) -> accepted, then "Fence corrupt" and no fence.
With `signing_key` it signs its messages and, like ArduPilot with signing on, ignores every message
not signed with that key, unless `accepts_unsigned` (SERIAL0, the USB port, always lets them through).
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from rivercover_core.mission.items import FENCE_END_BYTES, MissionItem, fence_items_bytes
from rivercover_core.options import FENCE_STORE_BYTES

ARDUPILOT_HOME = (33.7712345, -80.6654321)  # where "the vehicle" believes it is
MISSION = mavlink2.MAV_MISSION_TYPE_MISSION
FENCE = mavlink2.MAV_MISSION_TYPE_FENCE
RALLY = mavlink2.MAV_MISSION_TYPE_RALLY


@dataclass
class Faults:
    drop_requests: set = field(default_factory=set)  # the first request for these seqs is lost
    repeat_requests: set = field(default_factory=set)  # requests for these seqs are sent twice
    out_of_order: bool = False  # ask for items in swapped pairs: 1, 0, 3, 2, ...
    legacy_requests: bool = False  # MISSION_REQUEST (float) instead of MISSION_REQUEST_INT
    capacity: int | None = 655  # more mission items than this -> MISSION_ACK NO_SPACE (None: no limit)
    fence_capacity: int = 84  # fence items a MISSION_COUNT may announce (the store's bytes / 8)
    fence_store_bytes: int = FENCE_STORE_BYTES  # what the fence store holds, header and end marker included
    rally_capacity: int = 50
    signing_key: bytes | None = None  # accept only messages signed with this key, sign our own
    accepts_unsigned: bool = False  # with signing_key: this link lets unsigned messages through (SERIAL0, USB)
    silent: bool = False  # heartbeats, but no answer to any mission message
    silent_after_item: int | None = None  # stops answering once this item has arrived (a link lost mid-upload)
    no_heartbeat: bool = False  # sends nothing at all
    reject_item: tuple | None = None  # (seq, MAV_MISSION_RESULT): answer that item with this ACK
    drop_final_ack: bool = False  # the ACK that ends the upload is lost (once)
    drop_readback_items: set = field(default_factory=set)  # first read-back reply for these seqs is lost
    corrupt_item: int | None = None  # store this item with its latitude moved by 1e-5 degrees
    overwrite_home: bool = True  # ArduPilot keeps its own home in item 0
    rerequest_after: float | None = 0.3  # ArduPilot re-sends its request after 1 s of silence


@dataclass(frozen=True)
class StoredItem:
    seq: int
    frame: int
    command: int
    params: tuple
    x: int
    y: int
    z: float


class VehicleEmulator:
    def __init__(self, faults: Faults | None = None, heartbeat_interval: float = 0.2,
                 system: int = 1, component: int = 1, gcs_port: int | None = None):
        """gcs_port None: listen on a free port (the GCS connects with udpout:); else send to a GCS
        listening on 127.0.0.1:gcs_port (the GCS connects with udpin:), as SITL's --out does."""
        self.faults = faults or Faults()
        self.heartbeat_interval = heartbeat_interval
        self.gcs_port = gcs_port
        device = "udpin:127.0.0.1:0" if gcs_port is None else f"udpout:127.0.0.1:{gcs_port}"
        self.conn = mavutil.mavlink_connection(device, source_system=system, source_component=component)
        self.conn.mav = mavlink2.MAVLink(self.conn, srcSystem=system, srcComponent=component)
        self.conn.mav.robust_parsing = True
        self.conn.first_byte = False
        if self.faults.signing_key is not None:
            self.conn.setup_signing(self.faults.signing_key, sign_outgoing=True, link_id=7,
                                    allow_unsigned_callback=lambda _mav, _msg_id: self.faults.accepts_unsigned)
        self.port = self.conn.port.getsockname()[1]
        self.stores: dict[int, list[StoredItem]] = {MISSION: [], FENCE: [], RALLY: []}
        self._type = MISSION  # mission type of the transfer under way
        self.received: list[str] = []  # types of the mission messages that arrived, in order
        self.texts: list[tuple[int, str]] = []  # the STATUSTEXTs sent (severity, text), in order
        self.uploads_completed = 0
        self._incoming: dict[int, StoredItem] = {}
        self._order: list[int] = []  # seqs still to request during an upload, next first
        self._expected: int | None = None
        self._last_request = 0.0
        self._dropped: set = set()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="vehicle-emulator", daemon=True)

    @property
    def stored(self) -> list[StoredItem]:
        return self.stores[MISSION]

    @stored.setter
    def stored(self, items: list[StoredItem]) -> None:
        self.stores[MISSION] = items

    @property
    def fence(self) -> list[StoredItem]:
        return self.stores[FENCE]

    @property
    def rally(self) -> list[StoredItem]:
        return self.stores[RALLY]

    @property
    def rejected_messages(self) -> int:
        """Messages dropped for a missing or wrong signature."""
        return self.conn.mav.signing.reject_count + self.conn.mav.signing.badsig_count

    @property
    def connection_string(self) -> str:
        """What the GCS passes as --connection to reach this vehicle."""
        if self.gcs_port is not None:
            return f"udpin:127.0.0.1:{self.gcs_port}"
        return f"udpout:127.0.0.1:{self.port}"

    def __enter__(self) -> "VehicleEmulator":
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.conn.close()

    # ------------------------------------------------------------ loop

    def _run(self) -> None:
        next_heartbeat = 0.0
        while not self._stop.is_set():
            now = time.monotonic()
            if not self.faults.no_heartbeat and now >= next_heartbeat:
                self.conn.mav.heartbeat_send(mavlink2.MAV_TYPE_SURFACE_BOAT, mavlink2.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                             0, 0, mavlink2.MAV_STATE_STANDBY)
                next_heartbeat = now + self.heartbeat_interval
            msg = self.conn.recv_match(blocking=True, timeout=0.02)
            if msg is not None and msg.get_type().startswith("MISSION_"):
                self.received.append(msg.get_type())
                if not (self.faults.silent or self.faults.no_heartbeat):
                    self._handle(msg)
            if not self.faults.silent:
                self._rerequest_if_due()

    def _handle(self, msg) -> None:
        handler = {
            "MISSION_COUNT": self._on_count,
            "MISSION_ITEM_INT": self._on_item,
            "MISSION_ITEM": self._on_item,
            "MISSION_REQUEST_LIST": self._on_request_list,
            "MISSION_REQUEST_INT": self._on_readback_request,
            "MISSION_REQUEST": self._on_readback_request,
            "MISSION_CLEAR_ALL": self._on_clear_all,
        }.get(msg.get_type())
        if handler is not None:
            handler(msg)

    def _ack(self, result: int, mission_type: int | None = None) -> None:
        self.conn.mav.mission_ack_send(255, 0, result, self._type if mission_type is None else mission_type)

    def _say(self, severity: int, text: str) -> None:
        """A STATUSTEXT, as ArduPilot queues it: on the wire after the MISSION_ACK sent just before."""
        self.texts.append((severity, text))
        self.conn.mav.statustext_send(severity, text.encode("ascii"))

    def _capacity(self, mission_type: int) -> int | None:
        return {MISSION: self.faults.capacity, FENCE: self.faults.fence_capacity,
                RALLY: self.faults.rally_capacity}[mission_type]

    # ------------------------------------------------------------ upload

    def _on_count(self, msg) -> None:
        capacity = self._capacity(msg.mission_type)
        if capacity is not None and msg.count > capacity:
            self._ack(mavlink2.MAV_MISSION_NO_SPACE, msg.mission_type)
            self._say(mavlink2.MAV_SEVERITY_WARNING, f"Only {capacity} items are supported")
            return
        self._type = msg.mission_type
        self._incoming = {}
        if self._type != FENCE:  # AP_Mission / AP_Rally truncate(count): a longer store is cut at once
            self.stores[self._type] = self.stores[self._type][:msg.count]
        order = list(range(msg.count))
        if self.faults.out_of_order:
            order = [s for pair in zip(order[1::2], order[0::2]) for s in pair] + order[len(order) // 2 * 2:]
        self._order = order
        self._request_next(first_time=True)

    def _request_next(self, first_time: bool) -> None:
        if not self._order:
            self._expected = None
            return
        seq = self._order[0]
        self._expected = seq
        self._last_request = time.monotonic()
        if first_time and seq in self.faults.drop_requests and seq not in self._dropped:
            self._dropped.add(seq)
            return
        copies = 2 if first_time and seq in self.faults.repeat_requests else 1
        for _ in range(copies):
            if self.faults.legacy_requests:
                self.conn.mav.mission_request_send(255, 0, seq, self._type)
            else:
                self.conn.mav.mission_request_int_send(255, 0, seq, self._type)

    def _rerequest_if_due(self) -> None:
        after = self.faults.rerequest_after
        if self._expected is not None and after is not None and time.monotonic() - self._last_request > after:
            self._request_next(first_time=False)

    def _on_item(self, msg) -> None:
        if self._expected is None or msg.mission_type != self._type:
            return
        if msg.seq != self._expected:
            self._ack(mavlink2.MAV_MISSION_INVALID_SEQUENCE)
            return
        if self.faults.reject_item is not None and msg.seq == self.faults.reject_item[0]:
            self._expected, self._order = None, []
            self._ack(self.faults.reject_item[1])
            return
        self._incoming[msg.seq] = _stored_from(msg)
        if self._type != FENCE:  # written as it arrives (replace_item / append_item)
            self._write_item(self.stores[self._type], self._incoming[msg.seq])
        self._order.pop(0)
        if msg.seq == self.faults.silent_after_item:
            self.faults.silent = True
            return
        if self._order:
            self._request_next(first_time=True)
            return
        self._expected = None
        self._store(self._incoming)

    @staticmethod
    def _write_item(store: list, item: StoredItem) -> None:
        if item.seq < len(store):
            store[item.seq] = item
        else:
            store.append(item)

    def _store(self, incoming: dict) -> None:
        items = [incoming[s] for s in sorted(incoming)]
        if self._type == FENCE:
            self._store_fence(items)
            return
        if self._type == RALLY:
            self.stores[RALLY] = items
            self._ack(mavlink2.MAV_MISSION_ACCEPTED)
            self._say(mavlink2.MAV_SEVERITY_INFO, "Rally points received")
            return
        if self.faults.overwrite_home and items:
            lat, lon = ARDUPILOT_HOME
            h = items[0]
            items[0] = StoredItem(0, h.frame, h.command, h.params, round(lat * 1e7), round(lon * 1e7), 12.5)
        k = self.faults.corrupt_item
        if k is not None and k < len(items):
            c = items[k]
            items[k] = StoredItem(c.seq, c.frame, c.command, c.params, c.x + 100, c.y, c.z)
        self.stored = items
        self.uploads_completed += 1
        if self.faults.drop_final_ack:
            self.faults.drop_final_ack = False
            return
        self._ack(mavlink2.MAV_MISSION_ACCEPTED)
        self._say(mavlink2.MAV_SEVERITY_INFO, "Flight plan received")

    def _store_fence(self, items: list[StoredItem]) -> None:
        """write_fence: refused whole when the fence's bytes before the end marker exceed the store
        (the old fence stays); when only the end marker does not fit, written, and then unreadable."""
        size = fence_items_bytes([MissionItem(i.command, i.frame, i.params) for i in items])
        if size - FENCE_END_BYTES > self.faults.fence_store_bytes:
            self._ack(mavlink2.MAV_MISSION_ERROR)
            self._say(mavlink2.MAV_SEVERITY_WARNING, "Fence exceeds storage size")
            return
        corrupt = size > self.faults.fence_store_bytes
        self.stores[FENCE] = [] if corrupt else items
        self._ack(mavlink2.MAV_MISSION_ACCEPTED)
        if corrupt:  # scan_eeprom finds no end marker: SITL panics, a board says so and holds no fence
            self._say(mavlink2.MAV_SEVERITY_WARNING, "Fence corrupt")

    def _on_clear_all(self, msg) -> None:
        for mission_type in self.stores:
            if msg.mission_type in (mission_type, mavlink2.MAV_MISSION_TYPE_ALL):
                self.stores[mission_type] = []
        self._ack(mavlink2.MAV_MISSION_ACCEPTED, msg.mission_type)

    # ------------------------------------------------------------ read back

    def _on_request_list(self, msg) -> None:
        self.conn.mav.mission_count_send(255, 0, len(self.stores[msg.mission_type]), msg.mission_type)

    def _on_readback_request(self, msg) -> None:
        store = self.stores[msg.mission_type]
        if not 0 <= msg.seq < len(store):
            self._ack(mavlink2.MAV_MISSION_INVALID_SEQUENCE, msg.mission_type)
            return
        key = ("readback", msg.seq)
        if msg.seq in self.faults.drop_readback_items and key not in self._dropped:
            self._dropped.add(key)
            return
        s = store[msg.seq]
        mission = msg.mission_type
        if msg.get_type() == "MISSION_REQUEST_INT":
            self.conn.mav.mission_item_int_send(255, 0, s.seq, s.frame, s.command, int(s.seq == 0), 1,
                                                *s.params, s.x, s.y, s.z, mission)
        else:
            scale = 1e-7 if s.command in LOCATION_COMMANDS else 1.0
            self.conn.mav.mission_item_send(255, 0, s.seq, s.frame, s.command, int(s.seq == 0), 1,
                                            *s.params, s.x * scale, s.y * scale, s.z, mission)


LOCATION_COMMANDS = (mavlink2.MAV_CMD_NAV_WAYPOINT, mavlink2.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION,
                     mavlink2.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION, mavlink2.MAV_CMD_NAV_RALLY_POINT,
                     mavlink2.MAV_CMD_NAV_FENCE_CIRCLE_INCLUSION, mavlink2.MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION,
                     mavlink2.MAV_CMD_NAV_FENCE_RETURN_POINT)


def _stored_from(msg) -> StoredItem:
    if msg.get_type() == "MISSION_ITEM_INT":
        x, y = msg.x, msg.y
    elif msg.command in LOCATION_COMMANDS:
        x, y = round(msg.x * 1e7), round(msg.y * 1e7)
    else:
        x, y = round(msg.x), round(msg.y)
    return StoredItem(msg.seq, msg.frame, msg.command, (msg.param1, msg.param2, msg.param3, msg.param4), x, y, msg.z)
