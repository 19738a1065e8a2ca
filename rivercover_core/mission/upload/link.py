"""The MAVLink connection to one vehicle.

Takes a connection string (udpout:/udpin:/udp:/tcp:HOST:PORT, serial:DEVICE[:BAUD]), the `LinkTimeouts` and
a signing key; gives a pymavlink connection that speaks MAVLink 2 and a `MissionLink` that sends mission
messages, receives the ones meant for the ground station, keeps what the vehicle says (STATUSTEXT) and
waits for its first heartbeat. The MAVLink names (mission types, results) every other module uses.
"""
from __future__ import annotations

import re
import socket
import time
from dataclasses import dataclass

from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

from ...errors import RiverCoverError
from ...progress import ProgressFn, report
from .. import signing
from ..items import MissionItem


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
TEXT_WAIT_SETTLE = 0.1  # s: after a STATUSTEXT, how long to wait for the next one of the same burst


@dataclass(frozen=True)
class LinkTimeouts:
    heartbeat: float = 10.0  # seconds to wait for the vehicle's first heartbeat
    item: float = 1.5  # seconds to wait for each reply before resending
    retries: int = 5  # resends after silence before giving up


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


UPLOAD_REPLIES = ("MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK")


def _enum_name(enum: str, value: int) -> str:
    entry = mavlink2.enums.get(enum, {}).get(value)
    return entry.name if entry is not None else f"{enum} {value}"


def _result_text(result: int) -> str:
    """"MAV_MISSION_ERROR (Generic error / not accepting mission commands at all right now)"."""
    return f"{_enum_name('MAV_MISSION_RESULT', result)} ({_enum_description('MAV_MISSION_RESULT', result)})"


def _enum_description(enum: str, value: int) -> str:
    entry = mavlink2.enums.get(enum, {}).get(value)
    return entry.description.rstrip(".") if entry is not None and entry.description else "unknown result"
