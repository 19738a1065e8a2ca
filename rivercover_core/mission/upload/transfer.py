"""The MAVLink mission protocol: sending, clearing and reading back.

Takes a `MissionLink` and items; sends them (MISSION_COUNT, the vehicle's MISSION_REQUEST(_INT) answered
with MISSION_ITEM_INT, resent after silence, until MISSION_ACK), clears the store, downloads what it
holds, and compares it with what was sent. Gives True/False (acknowledged), the items read back, or a
RiverCoverError / TransferError that says how many items the vehicle kept.
"""
from __future__ import annotations

import time

from ...errors import RiverCoverError
from ...progress import ProgressFn, report
from ..items import MissionItem, float32_equal
from .link import (MISSION, FENCE, TYPE_NAMES, ACCEPTED, INVALID_SEQUENCE, LinkTimeouts, MissionLink, UPLOAD_REPLIES,
                   _result_text)
from .messages import TransferError, _silence_message, refusal_message, ack_error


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


def _transfer_budget(t: LinkTimeouts, n: int) -> float:
    return (n + 2) * t.item * (t.retries + 1)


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
