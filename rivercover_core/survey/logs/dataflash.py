"""DataFlash logs (.bin), the autopilot's own log, through pymavlink's DFReader."""
from __future__ import annotations

import contextlib
import io

import numpy as np

from ...errors import RiverCoverError
from .records import (BIN_POSITIONS, BIN_RANGES, DOWNWARD, MIN_FIX, LogOptions, RangeReadings, SurveyLog,
                      choose_source, empty_soundings, finish_log, make_track, within_sensor_range)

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
    pos_name = choose_source(options.position_source, {k: len(v) for k, v in positions.items()}, BIN_POSITIONS,
                       "position", path, required=True)
    fixes = positions[pos_name]
    track = make_track([m.TimeUS * 1e-6 for m in fixes], [m.Lng for m in fixes], [m.Lat for m in fixes],
                       time_base="boot", source=f"{path}: {pos_name}")
    rng_name = choose_source(options.depth_source, {"RFND": len(messages["RFND"])}, BIN_RANGES, "depth", path, required=False)
    if rng_name is None:
        notes.append("the log has no RFND messages: no soundings")
        return SurveyLog(track=track, soundings=empty_soundings(path), notes=tuple(notes))
    t, r, good = _rfnd_readings(messages["RFND"], options.orientation, options.sensor_id, path)
    lo = 0.0 if options.min_range is None else float(options.min_range)
    hi = np.inf if options.max_range is None else float(options.max_range)
    good = good & within_sensor_range(r, lo, hi)
    order = np.argsort(t, kind="stable")
    raw = RangeReadings(time=t[order], range_m=r[order], good=good[order], source=f"{path}: RFND")
    return finish_log(track, raw, options.draft, options.max_gap_s, notes)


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
