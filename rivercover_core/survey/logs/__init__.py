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

import os

from ...errors import RiverCoverError
from ...fileio import first_bytes
from .dataflash import read_dataflash
from .records import (  # noqa: F401 (the package's public names)
    BIN_POSITIONS, BIN_RANGES, DOWNWARD, MAX_GAP_S, MIN_FIX, TLOG_POSITIONS, TLOG_RANGES, LogOptions,
    RangeReadings, Soundings, SurveyLog, Track, empty_soundings, interpolate_track, log_options_of, make_track,
    position_ranges, track_xy, within_sensor_range,
)
from .soundings_csv import read_soundings_csv
from .tlog import read_tlog, read_tlog_messages  # noqa: F401
from .write import soundings_geojson, track_geojson, track_pieces, write_log_geojson, write_soundings_csv  # noqa: F401

CSV_EXTENSIONS = {".csv", ".tsv", ".txt", ".xyz"}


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
    head = first_bytes(path, "log", "a .tlog, .bin or sounding .csv file", "give the .tlog or .bin the vehicle recorded")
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
