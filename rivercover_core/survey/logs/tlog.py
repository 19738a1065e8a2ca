"""Telemetry logs (.tlog): MAVLink frames after 8-byte receive timestamps."""
from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from ...errors import RiverCoverError
from .records import (MIN_FIX, TLOG_POSITIONS, TLOG_RANGES, LogOptions, RangeReadings, SurveyLog,
                      choose_source, empty_soundings, finish_log, make_track, within_sensor_range)

def read_tlog(path: str, options: LogOptions = LogOptions()) -> SurveyLog:
    """Track and soundings of a MAVLink telemetry log."""
    wanted = TLOG_POSITIONS + TLOG_RANGES
    messages, stats = read_tlog_messages(path, wanted)
    if stats.decoded == 0:
        raise RiverCoverError(
            f"{path!r} is not a readable telemetry log: no MAVLink message in it passes its checksum "
            f"({stats.bad_bytes} bad bytes); give the .tlog or .bin the vehicle recorded"
        )
    notes = []
    if stats.bad_bytes:
        notes.append(f"skipped {stats.bad_bytes} bytes of corrupt data in the log")
    positions = {name: [m for m in messages[name] if _has_fix(m)] for name in TLOG_POSITIONS}
    system = options.system_id if options.system_id is not None else _main_system(positions)
    positions = {k: [m for m in v if m[1].get_srcSystem() == system] for k, v in positions.items()}
    ranges = {k: [m for m in messages[k] if m[1].get_srcSystem() == system] for k in TLOG_RANGES}
    pos_name = choose_source(options.position_source, {k: len(v) for k, v in positions.items()}, TLOG_POSITIONS,
                       "position", path, required=True)
    rng_name = choose_source(options.depth_source, {k: len(v) for k, v in ranges.items()}, TLOG_RANGES, "depth", path,
                       required=False)
    fixes = positions[pos_name]
    readings = ranges[rng_name] if rng_name else []
    if rng_name == "DISTANCE_SENSOR":
        readings, why = _select_rangefinder(readings, options.orientation, options.sensor_id, path)
        notes.extend(why)
    boot = _boot_clock_usable(pos_name, rng_name, fixes, readings)
    time_base = "boot" if boot else "log"
    t_fix = np.array([m.time_boot_ms * 1e-3 if boot else ts for ts, m in fixes], dtype=float)
    track = make_track(t_fix, [m.lon * 1e-7 for _, m in fixes], [m.lat * 1e-7 for _, m in fixes],
                       time_base=time_base, source=f"{path}: {pos_name}")
    if rng_name is None:
        notes.append("the log has no rangefinder messages (DISTANCE_SENSOR or RANGEFINDER): no soundings")
        return SurveyLog(track=track, soundings=empty_soundings(path), notes=tuple(notes))
    t_rng = np.array([m.time_boot_ms * 1e-3 if boot else ts for ts, m in readings], dtype=float)
    if rng_name == "DISTANCE_SENSOR":
        r = np.array([m.current_distance for _, m in readings], dtype=float) * 0.01
        lo = np.array([m.min_distance for _, m in readings], dtype=float) * 0.01
        hi = np.array([m.max_distance for _, m in readings], dtype=float) * 0.01
        hi = np.where(hi > 0, hi, np.inf)
    else:  # RANGEFINDER: metres, no limits in the message
        r = np.array([m.distance for _, m in readings], dtype=float)
        lo, hi = 0.0, np.inf
    lo = lo if options.min_range is None else float(options.min_range)
    hi = hi if options.max_range is None else float(options.max_range)
    order = np.argsort(t_rng, kind="stable")
    raw = RangeReadings(time=t_rng[order], range_m=r[order], good=within_sensor_range(r, lo, hi)[order],
                        source=f"{path}: {rng_name}")
    return finish_log(track, raw, options.draft, options.max_gap_s, notes)


@dataclass(frozen=True)
class TlogStats:
    frames: int  # frames found (magic, length and timestamp plausible)
    decoded: int  # frames decoded with a good checksum
    bad_bytes: int  # bytes skipped to find the next frame


def read_tlog_messages(path: str, names: tuple[str, ...]):
    """Messages of the named types in a .tlog as {name: [(receive time s, message)]}, and stats.

    The framing walks the file record by record (timestamp, frame); only the wanted types (and
    HEARTBEAT, to tell a log from noise) are decoded, with their checksum checked. After a bad
    record the walk moves one byte on and looks for the next plausible frame. Decoding uses the
    MAVLink 2 ardupilotmega dialect module, which reads MAVLink 1 frames too, so no global
    pymavlink state is touched.
    """
    from pymavlink.dialects.v20 import ardupilotmega as dialect

    with open(path, "rb") as fh:
        data = fh.read()
    parser = dialect.MAVLink(None)
    ids = {getattr(dialect, f"MAVLINK_MSG_ID_{n}"): n for n in names}
    ids[dialect.MAVLINK_MSG_ID_HEARTBEAT] = "HEARTBEAT"
    out: dict[str, list] = {n: [] for n in names}
    frames = decoded = bad = 0
    last_us = None
    pos, end = 0, len(data)
    max_jump_us = 3 * 24 * 3600 * 1_000_000
    while pos + 8 + 8 <= end:
        magic = data[pos + 8]
        if magic == 0xFE:
            length = 6 + data[pos + 9] + 2
            msg_id = data[pos + 13]
        elif magic == 0xFD:
            length = 10 + data[pos + 9] + 2 + (13 if data[pos + 10] & 0x01 else 0)
            msg_id = data[pos + 15] | (data[pos + 16] << 8) | (data[pos + 17] << 16) if pos + 18 <= end else -1
        else:
            pos += 1
            bad += 1
            continue
        (stamp_us,) = struct.unpack_from(">Q", data, pos)
        if pos + 8 + length > end or (last_us is not None and abs(stamp_us - last_us) > max_jump_us):
            pos += 1
            bad += 1
            continue
        name = ids.get(msg_id)
        if name is not None:
            try:
                msg = parser.decode(bytearray(data[pos + 8: pos + 8 + length]))
            except Exception:  # bad checksum or a mangled frame: resynchronise
                pos += 1
                bad += 1
                continue
            decoded += 1
            if name != "HEARTBEAT":
                out[name].append(((stamp_us & ~3) * 1e-6, msg))
        frames += 1
        last_us = stamp_us
        pos += 8 + length
    bad += end - pos  # a truncated last record
    return out, TlogStats(frames=frames, decoded=decoded, bad_bytes=bad)


def _has_fix(item) -> bool:
    msg = item[1]
    if msg.get_type() == "GPS_RAW_INT" and msg.fix_type < MIN_FIX:
        return False
    return not (msg.lat == 0 and msg.lon == 0)


def _main_system(positions: dict[str, list]) -> int | None:
    counts: dict[int, int] = {}
    for items in positions.values():
        for _, m in items:
            counts[m.get_srcSystem()] = counts.get(m.get_srcSystem(), 0) + 1
    return max(counts, key=counts.get) if counts else None


def _select_rangefinder(readings, orientation, sensor_id, path):
    notes = []
    keep = readings
    if orientation is not None:
        keep = [r for r in keep if r[1].orientation == orientation]
    if sensor_id is not None:
        keep = [r for r in keep if r[1].id == sensor_id]
    if readings and not keep:
        seen = sorted({(r[1].id, r[1].orientation) for r in readings})
        raise RiverCoverError(
            f"log {path!r}: no DISTANCE_SENSOR with orientation {orientation} and id {sensor_id}; the log has "
            f"(id, orientation) {seen}; choose one with --orientation / --sensor-id (25 = looking down)"
        )
    if len(keep) < len(readings):
        notes.append(f"ignored {len(readings) - len(keep)} DISTANCE_SENSOR messages of other sensors")
    return keep, notes


def _boot_clock_usable(pos_name, rng_name, fixes, readings) -> bool:
    """Use the autopilot's time_boot_ms when both streams carry it and it never runs back (no reboot)."""
    if pos_name != "GLOBAL_POSITION_INT" or rng_name not in (None, "DISTANCE_SENSOR"):
        return False
    for items in (fixes, readings):
        t = np.array([m.time_boot_ms for _, m in items], dtype=float)
        if len(t) > 1 and np.any(np.diff(t) < 0):
            return False
    return True
