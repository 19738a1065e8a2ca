"""What the vehicle brought back: its track and its sonar soundings, from ArduPilot logs or a CSV.

Sources:
- telemetry logs (.tlog, as MAVProxy / Mission Planner / QGC write them): MAVLink 1 or 2 frames, each
  after an 8-byte big-endian microsecond receive timestamp. Positions from GLOBAL_POSITION_INT (or
  GPS_RAW_INT), ranges from DISTANCE_SENSOR (or ArduPilot's RANGEFINDER).
- DataFlash logs (.bin, the autopilot's own SD card log) through pymavlink's DFReader: GPS (or POS)
  and RFND.
- a plain sounding CSV: lon, lat, depth[, time] (already positioned).

Each range is paired with the position linearly interpolated at its time; sonar dropouts (no return,
a range at or below the sensor's minimum or at or above its maximum, a bad status) are dropped. A
depth is the range plus `draft` (the transducer's depth below the surface, or any offset).
"""
from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import struct
from dataclasses import dataclass, field
from datetime import datetime, timezone

import numpy as np

from ..errors import RiverCoverError
from ..fileio import atomic_write

DOWNWARD = 25  # MAV_SENSOR_ROTATION_PITCH_270: a rangefinder looking down (RNGFND1_ORIENT = 25)
MIN_FIX = 3  # GPS fix type / status: 3D fix or better
MAX_GAP_S = 2.0  # a range is positioned only between fixes at most this far apart
TLOG_POSITIONS = ("GLOBAL_POSITION_INT", "GPS_RAW_INT")
TLOG_RANGES = ("DISTANCE_SENSOR", "RANGEFINDER")
BIN_POSITIONS = ("GPS", "POS")
BIN_RANGES = ("RFND",)
CSV_EXTENSIONS = {".csv", ".tsv", ".txt", ".xyz"}


@dataclass(frozen=True)
class Track:
    """Positions of the vehicle in time order: time in seconds, WGS84 degrees."""

    time: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    time_base: str = "log"  # "boot": autopilot clock; "log": receive time (UNIX s); "csv": as given
    source: str = ""

    def __len__(self) -> int:
        return len(self.time)

    @property
    def lonlat(self) -> np.ndarray:
        return np.column_stack([self.lon, self.lat])

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if len(self.time) else 0.0


@dataclass(frozen=True)
class Soundings:
    """Depths (metres, positive down) at positions (WGS84 degrees) and times (s; NaN if unknown)."""

    time: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    depth: np.ndarray
    source: str = ""

    def __len__(self) -> int:
        return len(self.depth)

    @property
    def lonlat(self) -> np.ndarray:
        return np.column_stack([self.lon, self.lat])


@dataclass(frozen=True)
class SurveyLog:
    """A log's track and soundings, and what was dropped on the way (one line each)."""

    track: Track
    soundings: Soundings
    notes: tuple[str, ...] = field(default=())


@dataclass(frozen=True)
class RangeReadings:
    """Raw sensor ranges in time order, before positioning; `good` is the sensor's own verdict."""

    time: np.ndarray
    range_m: np.ndarray
    good: np.ndarray
    source: str = ""


# ---------------------------------------------------------------- pure steps


def make_track(time, lon, lat, time_base: str = "log", source: str = "") -> Track:
    """A Track of fixes: non-finite and (0, 0) fixes dropped, sorted by time, repeated times removed."""
    time, lon, lat = (np.asarray(a, dtype=float) for a in (time, lon, lat))
    ok = np.isfinite(time) & np.isfinite(lon) & np.isfinite(lat) & ~((lon == 0) & (lat == 0))
    time, lon, lat = time[ok], lon[ok], lat[ok]
    order = np.argsort(time, kind="stable")
    time, lon, lat = time[order], lon[order], lat[order]
    first = np.r_[True, np.diff(time) > 0]
    return Track(time=time[first], lon=lon[first], lat=lat[first], time_base=time_base, source=source)


def within_sensor_range(range_m, min_m, max_m) -> np.ndarray:
    """True where a range is a real return: finite, above the minimum and below the maximum."""
    r = np.asarray(range_m, dtype=float)
    return np.isfinite(r) & (r > np.asarray(min_m, float)) & (r < np.asarray(max_m, float))


def interpolate_track(track: Track, t, max_gap_s: float = MAX_GAP_S):
    """Positions (lon, lat) at times t, linear between the fixes either side; ok is False outside the
    track's time span and inside gaps between fixes longer than max_gap_s."""
    t = np.asarray(t, dtype=float)
    if len(track) < 2:
        nan = np.full(t.shape, np.nan)
        return nan, nan.copy(), np.zeros(t.shape, dtype=bool)
    after = np.clip(np.searchsorted(track.time, t, side="right"), 1, len(track) - 1)
    before = after - 1
    t0, t1 = track.time[before], track.time[after]
    inside = (t >= track.time[0]) & (t <= track.time[-1])
    ok = inside & (t1 - t0 <= max_gap_s)
    w = np.clip((t - t0) / np.where(t1 > t0, t1 - t0, 1.0), 0.0, 1.0)
    lon = track.lon[before] + w * (track.lon[after] - track.lon[before])
    lat = track.lat[before] + w * (track.lat[after] - track.lat[before])
    return lon, lat, ok


def position_ranges(track: Track, ranges: RangeReadings, draft: float = 0.0, max_gap_s: float = MAX_GAP_S):
    """Soundings from ranges: dropouts removed, each positioned on the track; and the counts dropped."""
    lon, lat, placed = interpolate_track(track, ranges.time, max_gap_s)
    keep = ranges.good & placed
    soundings = Soundings(time=ranges.time[keep], lon=lon[keep], lat=lat[keep],
                          depth=ranges.range_m[keep] + float(draft), source=ranges.source)
    dropouts = int((~ranges.good).sum())
    unplaced = int((ranges.good & ~placed).sum())
    return soundings, dropouts, unplaced


def empty_soundings(source: str = "") -> Soundings:
    e = np.empty(0)
    return Soundings(time=e, lon=e.copy(), lat=e.copy(), depth=e.copy(), source=source)


def track_xy(track_or_soundings, epsg: int) -> np.ndarray:
    """Positions (N, 2) in the metric CRS `epsg`."""
    from pyproj import Transformer

    fwd = Transformer.from_crs(4326, epsg, always_xy=True)
    x, y = fwd.transform(track_or_soundings.lon, track_or_soundings.lat)
    return np.column_stack([x, y])


# ---------------------------------------------------------------- reading any log


@dataclass(frozen=True)
class LogOptions:
    """How to read a log.

    position_source: "auto" | GLOBAL_POSITION_INT | GPS_RAW_INT (tlog) | GPS | POS (bin).
    depth_source: "auto" | DISTANCE_SENSOR | RANGEFINDER (tlog) | RFND (bin).
    draft: metres added to every range (the transducer's depth below the surface, or any offset).
    min_range / max_range: metres; ranges at or beyond them are dropouts (default: the sensor's own
      limits where the message has them, else 0 and no maximum).
    orientation: keep rangefinders with this MAV_SENSOR_ORIENTATION (25 = down); None keeps all.
    sensor_id: keep one rangefinder id / instance; None keeps all.
    system_id: the vehicle's MAVLink system id (tlog); None takes the one sending most positions.
    max_gap_s: a range is positioned only between fixes at most this far apart.
    """

    position_source: str = "auto"
    depth_source: str = "auto"
    draft: float = 0.0
    min_range: float | None = None
    max_range: float | None = None
    orientation: int | None = DOWNWARD
    sensor_id: int | None = None
    system_id: int | None = None
    max_gap_s: float = MAX_GAP_S


def read_log(path: str, **options) -> SurveyLog:
    """Track and soundings of an ArduPilot telemetry (.tlog) or DataFlash (.bin) log; options as LogOptions."""
    kind = log_kind(path)
    chosen = LogOptions(**options)
    if kind == "dataflash":
        return read_dataflash(path, chosen)
    if kind == "csv":
        raise RiverCoverError(f"{path!r} is a sounding CSV, which holds no track; give the .tlog or .bin log of the run")
    return read_tlog(path, chosen)


def log_kind(path: str) -> str:
    """'dataflash', 'tlog' or 'csv', from the file's first bytes (and extension for CSV)."""
    if not os.path.exists(path):
        raise RiverCoverError(f"log file not found: {path!r}")
    if os.path.isdir(path):
        raise RiverCoverError(f"{path!r} is a folder; give a .tlog, .bin or sounding .csv file")
    with open(path, "rb") as fh:
        head = fh.read(4)
    if not head:
        raise RiverCoverError(f"log {path!r} is empty; give the .tlog or .bin the vehicle recorded")
    if head[:2] == b"\xa3\x95":
        return "dataflash"
    if os.path.splitext(path)[1].lower() in CSV_EXTENSIONS:
        return "csv"
    return "tlog"


def read_soundings(path: str, *, csv_epsg: int | None = None, **log_options) -> tuple[Soundings, tuple[str, ...]]:
    """Soundings of a log or a sounding CSV, and the notes on what was dropped."""
    if log_kind(path) == "csv":
        keep = {k: v for k, v in log_options.items() if k == "draft"}
        return read_soundings_csv(path, epsg=csv_epsg, **keep), ()
    log = read_log(path, **log_options)
    return log.soundings, log.notes


def _choose(source: str, available: dict[str, int], preference: tuple[str, ...], what: str, path: str,
            required: bool) -> str | None:
    source = (source or "auto").upper()
    if source != "AUTO":
        if source not in preference:
            raise RiverCoverError(f"unknown {what} source {source!r}; choose one of {', '.join(preference)} or auto")
        if not available.get(source):
            found = ", ".join(f"{k} ({v})" for k, v in available.items() if v) or "none"
            raise RiverCoverError(f"log {path!r} has no {source} messages (it has: {found}); "
                                  f"choose another {what} source or auto")
        return source
    for name in preference:
        if available.get(name):
            return name
    if required:
        raise RiverCoverError(
            f"log {path!r} has no {what} messages ({' or '.join(preference)}"
            f"{' with a 3D fix' if what == 'position' else ''}); was the GPS logged? give a log of the survey run"
        )
    return None


# ---------------------------------------------------------------- telemetry logs (.tlog)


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
    pos_name = _choose(options.position_source, {k: len(v) for k, v in positions.items()}, TLOG_POSITIONS,
                       "position", path, required=True)
    rng_name = _choose(options.depth_source, {k: len(v) for k, v in ranges.items()}, TLOG_RANGES, "depth", path,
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
    return _finish(track, raw, options.draft, options.max_gap_s, notes)


def _finish(track: Track, raw: RangeReadings, draft, max_gap_s, notes) -> SurveyLog:
    soundings, dropouts, unplaced = position_ranges(track, raw, draft, max_gap_s)
    if dropouts:
        notes.append(f"dropped {dropouts} of {len(raw.time)} ranges as sonar dropouts (no return or out of range)")
    if unplaced:
        notes.append(f"dropped {unplaced} ranges with no position within {max_gap_s:g} s")
    return SurveyLog(track=track, soundings=soundings, notes=tuple(notes))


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


# ---------------------------------------------------------------- DataFlash logs (.bin)


def read_dataflash(path: str, options: LogOptions = LogOptions()) -> SurveyLog:
    """Track (GPS or POS) and soundings (RFND) of a DataFlash log."""
    from pymavlink import DFReader

    noise = io.StringIO()
    reader = None
    try:
        with contextlib.redirect_stderr(noise), contextlib.redirect_stdout(noise):
            reader = DFReader.DFReader_binary(path, zero_time_base=False)
            wanted = set(BIN_POSITIONS + BIN_RANGES)
            messages: dict[str, list] = {n: [] for n in wanted}
            while True:
                m = reader.recv_match(type=wanted)
                if m is None:
                    break
                messages[m.get_type()].append(m)
    except Exception as exc:
        raise RiverCoverError(f"cannot read DataFlash log {path!r} ({exc}); the file is corrupt or not a .bin log") from None
    finally:
        if reader is not None:
            reader.close()  # DFReader keeps the file open (it maps it) until told
    bad_headers = noise.getvalue().count("bad header")
    notes = [f"skipped {bad_headers} bytes of corrupt data in the log"] if bad_headers else []
    if not reader.formats or len(reader.formats) <= 1:
        raise RiverCoverError(f"{path!r} is not a readable DataFlash log: it has no message formats (FMT)")
    positions = {"GPS": [m for m in messages["GPS"] if getattr(m, "I", 0) == 0 and m.Status >= MIN_FIX],
                 "POS": messages["POS"]}
    positions = {k: [m for m in v if not (m.Lat == 0 and m.Lng == 0)] for k, v in positions.items()}
    pos_name = _choose(options.position_source, {k: len(v) for k, v in positions.items()}, BIN_POSITIONS,
                       "position", path, required=True)
    fixes = positions[pos_name]
    track = make_track([m.TimeUS * 1e-6 for m in fixes], [m.Lng for m in fixes], [m.Lat for m in fixes],
                       time_base="boot", source=f"{path}: {pos_name}")
    rng_name = _choose(options.depth_source, {"RFND": len(messages["RFND"])}, BIN_RANGES, "depth", path, required=False)
    if rng_name is None:
        notes.append("the log has no RFND messages: no soundings")
        return SurveyLog(track=track, soundings=empty_soundings(path), notes=tuple(notes))
    t, r, good = _rfnd_readings(messages["RFND"], options.orientation, options.sensor_id, path)
    lo = 0.0 if options.min_range is None else float(options.min_range)
    hi = np.inf if options.max_range is None else float(options.max_range)
    good = good & within_sensor_range(r, lo, hi)
    order = np.argsort(t, kind="stable")
    raw = RangeReadings(time=t[order], range_m=r[order], good=good[order], source=f"{path}: RFND")
    return _finish(track, raw, options.draft, options.max_gap_s, notes)


def _rfnd_readings(msgs, orientation, sensor_id, path):
    """(time s, range m, good) of RFND messages: new form (Instance, Dist, Stat, Orient) or old (Dist1, Orient1)."""
    rows = []
    for m in msgs:
        if hasattr(m, "Dist"):
            inst, dist, orient = getattr(m, "Instance", 0), m.Dist, getattr(m, "Orient", DOWNWARD)
            status_good = getattr(m, "Stat", 4) == 4  # RangeFinder::Status::Good
        else:
            inst, dist, orient, status_good = 0, m.Dist1, getattr(m, "Orient1", DOWNWARD), True
        if (orientation is None or orient == orientation) and (sensor_id is None or inst == sensor_id):
            rows.append((m.TimeUS * 1e-6, float(dist), status_good))
    if msgs and not rows:
        raise RiverCoverError(
            f"log {path!r}: no RFND with orientation {orientation} and instance {sensor_id}; "
            f"choose another with --orientation / --sensor-id (25 = looking down)"
        )
    a = np.array(rows, dtype=float).reshape(-1, 3)
    return a[:, 0], a[:, 1], a[:, 2].astype(bool)


# ---------------------------------------------------------------- sounding CSV

_COLUMN_NAMES = {
    "lon": ("lon", "long", "longitude", "lng", "x", "easting"),
    "lat": ("lat", "latitude", "y", "northing"),
    "depth": ("depth", "depth_m", "z", "sounding", "water_depth"),
    "time": ("time", "t", "time_s", "timestamp", "datetime", "seconds"),
}


def _normal_header(name: str) -> str:
    name = name.strip().lower().lstrip("\ufeff")
    for opener in "([":
        if opener in name:
            name = name[: name.index(opener)]
    return name.strip().replace(" ", "_").replace("-", "_")


def read_soundings_csv(path: str, *, draft: float = 0.0, epsg: int | None = None) -> Soundings:
    """Soundings of a CSV with a header: lon/longitude/lng/x, lat/latitude/y, depth/z [, time].

    Header names are case-insensitive and may carry a unit in brackets ("Depth (m)"). x/y (or
    easting/northing) in metres need `epsg`; x/y within WGS84 ranges are read as lon/lat. Times may
    be seconds or ISO 8601. Rows with a blank value are dropped; any other unreadable value is an error.
    """
    if not os.path.exists(path):
        raise RiverCoverError(f"sounding file not found: {path!r}")
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise RiverCoverError(f"cannot read sounding CSV {path!r}: {exc}") from None
    try:
        dialect = csv.Sniffer().sniff(text[:4096], delimiters=",;\t ")
    except csv.Error:
        dialect = csv.excel
    rows = [r for r in csv.reader(io.StringIO(text), dialect) if any(c.strip() for c in r)]
    if len(rows) < 2:
        raise RiverCoverError(f"sounding CSV {path!r} has no data rows; give a header and lon, lat, depth rows")
    header = [_normal_header(h) for h in rows[0]]
    cols = {}
    for key, names in _COLUMN_NAMES.items():
        hits = [i for i, h in enumerate(header) if h in names]
        if hits:
            cols[key] = hits[0]
    missing = [k for k in ("lon", "lat", "depth") if k not in cols]
    if missing:
        raise RiverCoverError(
            f"sounding CSV {path!r}: no {', '.join(missing)} column in header {rows[0]}; "
            f"name the columns lon, lat, depth (or longitude/latitude, x/y) and optionally time"
        )
    body = rows[1:]
    projected = header[cols["lon"]] in ("x", "easting") or header[cols["lat"]] in ("y", "northing")

    def column(key, parse=float):
        i = cols[key]
        out = np.full(len(body), np.nan)
        for k, r in enumerate(body):
            cell = r[i].strip() if i < len(r) else ""
            if cell == "" or cell.lower() in ("nan", "na", "null"):
                continue
            try:
                out[k] = parse(cell)
            except ValueError:
                raise RiverCoverError(
                    f"sounding CSV {path!r}, row {k + 2}: {rows[0][i]} is {cell!r}, not a number"
                ) from None
        return out

    a, b, depth = column("lon"), column("lat"), column("depth")
    time = column("time", _parse_time) if "time" in cols else np.full(len(body), np.nan)
    ok = np.isfinite(a) & np.isfinite(b) & np.isfinite(depth)
    a, b, depth, time = a[ok], b[ok], depth[ok], time[ok]
    if not ok.any():
        raise RiverCoverError(f"sounding CSV {path!r} has no complete lon, lat, depth row")
    in_degrees = bool(np.all(np.abs(a) <= 180) and np.all(np.abs(b) <= 90))
    if epsg is not None and (projected or not in_degrees):
        from pyproj import Transformer

        a, b = Transformer.from_crs(int(epsg), 4326, always_xy=True).transform(a, b)
    elif not in_degrees:
        raise RiverCoverError(
            f"sounding CSV {path!r}: the coordinates are not WGS84 degrees (lon -180..180, lat -90..90); "
            f"if they are projected metres give their EPSG code (--csv-epsg)"
        )
    return Soundings(time=time, lon=np.asarray(a, float), lat=np.asarray(b, float), depth=depth + float(draft),
                     source=path)


def _parse_time(cell: str) -> float:
    try:
        return float(cell)
    except ValueError:
        stamp = datetime.fromisoformat(cell.replace("Z", "+00:00"))
        if stamp.tzinfo is None:
            stamp = stamp.replace(tzinfo=timezone.utc)
        return stamp.timestamp()


# ---------------------------------------------------------------- writing


def track_pieces(track: Track, max_gap_s: float = 10.0) -> list[np.ndarray]:
    """Index arrays of the track's runs without a time gap longer than max_gap_s."""
    if len(track) == 0:
        return []
    breaks = np.flatnonzero(np.diff(track.time) > max_gap_s) + 1
    return [p for p in np.split(np.arange(len(track)), breaks)]


def track_geojson(track: Track, max_gap_s: float = 10.0) -> dict:
    """The track as one MultiLineString feature (split at time gaps), WGS84."""
    lines = [np.round(track.lonlat[i], 8).tolist() for i in track_pieces(track, max_gap_s) if len(i) >= 2]
    props = {"kind": "track", "points": len(track), "time_base": track.time_base, "source": track.source,
             "start_time": float(track.time[0]) if len(track) else None,
             "end_time": float(track.time[-1]) if len(track) else None,
             "duration_s": round(track.duration, 3)}
    return {"type": "Feature", "properties": props, "geometry": {"type": "MultiLineString", "coordinates": lines}}


def soundings_geojson(soundings: Soundings) -> list[dict]:
    """One Point feature a sounding, with depth (m) and time (s)."""
    ll = np.round(soundings.lonlat, 8).tolist()
    depth = np.round(soundings.depth, 3).tolist()
    time = [None if not np.isfinite(t) else round(float(t), 3) for t in soundings.time]
    return [{"type": "Feature", "properties": {"kind": "sounding", "depth_m": d, "time": t},
             "geometry": {"type": "Point", "coordinates": p}} for p, d, t in zip(ll, depth, time)]


def write_log_geojson(log: SurveyLog, path: str, with_soundings: bool = True) -> None:
    """The track and (optionally) the soundings as one GeoJSON FeatureCollection, written atomically."""
    features = [track_geojson(log.track)]
    if with_soundings:
        features += soundings_geojson(log.soundings)
    doc = {"type": "FeatureCollection", "name": "rivercover survey log",
           "rivercover": {"format": "rivercover-log", "version": 1, "notes": list(log.notes),
                          "soundings": len(log.soundings)},
           "features": features}
    with atomic_write(path) as fh:
        json.dump(doc, fh)


def write_soundings_csv(soundings: Soundings, path: str) -> None:
    """lon, lat, depth, time; readable back by read_soundings_csv."""
    with atomic_write(path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["lon", "lat", "depth", "time"])
        for lon, lat, d, t in zip(soundings.lon, soundings.lat, soundings.depth, soundings.time):
            w.writerow([f"{lon:.8f}", f"{lat:.8f}", f"{d:.3f}", "" if not np.isfinite(t) else f"{t:.3f}"])
