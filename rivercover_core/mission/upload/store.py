"""The upload of one mission file: fence, rally points, then the mission, each read back.

Takes a `MissionFile`, a connection string, the `LinkTimeouts` and `UploadOptions`; gives an `UploadReport`
(what was stored, the notes), or one RiverCoverError that names the store that failed and what this
upload left on the vehicle.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ...errors import RiverCoverError
from ...options import FENCE_STORE_BYTES
from ...progress import ProgressFn, report
from .. import signing
from ..items import MissionItem, fence_items_bytes
from .files import MissionFile
from .link import MISSION, FENCE, RALLY, TYPE_NAMES, LinkTimeouts, open_connection, _check_timeouts, MissionLink
from .messages import SIGNING_WARNING, vehicle_state, fence_size_text, smaller_fence_advice
from .capacity import _warn_of_fence_size, _raise_if_fence_corrupt, _check_part, _part_that_fits
from .transfer import send_mission, clear_mission, download_mission, compare_missions, _raise_on_differences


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
