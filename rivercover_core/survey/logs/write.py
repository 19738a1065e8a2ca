"""Writing a log's track and soundings (GeoJSON, CSV)."""
from __future__ import annotations

import csv
import json

import numpy as np

from ...fileio import atomic_write
from .records import Soundings, SurveyLog, Track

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
