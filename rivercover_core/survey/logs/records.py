"""The records every log reader makes (track, soundings, range readings) and the pure steps between them."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...errors import RiverCoverError

from ...options import DOWNWARD, MAX_GAP_S  # noqa: F401 (the options' defaults are the readers' defaults)

MIN_FIX = 3  # GPS fix type / status: 3D fix or better
TLOG_POSITIONS = ("GLOBAL_POSITION_INT", "GPS_RAW_INT")
TLOG_RANGES = ("DISTANCE_SENSOR", "RANGEFINDER")
BIN_POSITIONS = ("GPS", "POS")
BIN_RANGES = ("RFND",)
CSV_EXTENSIONS = {".csv", ".tsv", ".txt", ".xyz"}


class Positioned:
    """What a record of positions in time (`time`, `lon`, `lat` arrays, WGS84 degrees) offers."""

    def __len__(self) -> int:
        return len(self.time)

    @property
    def lonlat(self) -> np.ndarray:
        return np.column_stack([self.lon, self.lat])


@dataclass(frozen=True)
class Track(Positioned):
    """Positions of the vehicle in time order: time in seconds, WGS84 degrees."""

    time: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    time_base: str = "log"  # "boot": autopilot clock; "log": receive time (UNIX s); "csv": as given
    source: str = ""

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if len(self.time) else 0.0


@dataclass(frozen=True)
class Soundings(Positioned):
    """Depths (metres, positive down) at positions (WGS84 degrees) and times (s; NaN if unknown)."""

    time: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    depth: np.ndarray
    source: str = ""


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
    from ...geo.crs import to_metric

    return to_metric(np.column_stack([track_or_soundings.lon, track_or_soundings.lat]), epsg)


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


def log_options_of(values) -> dict:
    """read_log's keyword arguments from option values (options.LOG_READING: the CLI's namespace or the one
    the QGIS plugin builds); a report's log needs only the track options, so the range ones may be absent."""
    chosen = {"position_source": values.position_source, "system_id": values.sysid, "max_gap_s": values.max_gap}
    for name in ("depth_source", "draft", "min_range", "max_range", "orientation", "sensor_id"):
        if hasattr(values, name):
            chosen[name] = getattr(values, name)
    if chosen.get("orientation") is not None and chosen["orientation"] < 0:  # -1: any orientation
        chosen["orientation"] = None
    return chosen


def choose_source(source: str, available: dict[str, int], preference: tuple[str, ...], what: str, path: str,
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


def finish_log(track: Track, raw: RangeReadings, draft, max_gap_s, notes) -> SurveyLog:
    soundings, dropouts, unplaced = position_ranges(track, raw, draft, max_gap_s)
    if dropouts:
        notes.append(f"dropped {dropouts} of {len(raw.time)} ranges as sonar dropouts (no return or out of range)")
    if unplaced:
        notes.append(f"dropped {unplaced} ranges with no position within {max_gap_s:g} s")
    return SurveyLog(track=track, soundings=soundings, notes=tuple(notes))
