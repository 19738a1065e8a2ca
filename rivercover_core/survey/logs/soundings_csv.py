"""Sounding CSV files: lon, lat, depth[, time], already positioned."""
from __future__ import annotations

from datetime import datetime, timezone

import numpy as np

from ...errors import RiverCoverError
from ...geo.table import read_column_table
from .records import Soundings

COLUMNS = {
    "lon": ("lon", "long", "longitude", "lng", "x", "easting"),
    "lat": ("lat", "latitude", "y", "northing"),
    "depth": ("depth", "depth_m", "z", "sounding", "water_depth"),
    "time": ("time", "t", "time_s", "timestamp", "datetime", "seconds"),
}


def read_soundings_csv(path: str, *, draft: float = 0.0, epsg: int | None = None) -> Soundings:
    """Soundings of a CSV with a header: lon/longitude/lng/x, lat/latitude/y, depth/z [, time].

    Header names are case-insensitive and may carry a unit in brackets ("Depth (m)"). x/y (or
    easting/northing) in metres need `epsg`; x/y within WGS84 ranges are read as lon/lat. Times may
    be seconds or ISO 8601. Rows with a blank value are dropped; any other unreadable value is an error.
    """
    table = read_column_table(path, COLUMNS, ("lon", "lat", "depth"), "sounding CSV",
                              "name the columns lon, lat, depth (or longitude/latitude, x/y) and optionally time")
    a, b, depth = table.numbers("lon"), table.numbers("lat"), table.numbers("depth")
    time = table.numbers("time", _parse_time) if "time" in table else np.full(len(a), np.nan)
    ok = np.isfinite(a) & np.isfinite(b) & np.isfinite(depth)
    if not ok.any():
        raise RiverCoverError(f"sounding CSV {path!r} has no complete lon, lat, depth row")
    a, b, depth, time = a[ok], b[ok], depth[ok], time[ok]
    projected = table.name("lon") in ("x", "easting") or table.name("lat") in ("y", "northing")
    in_degrees = bool(np.all(np.abs(a) <= 180) and np.all(np.abs(b) <= 90))
    if epsg is not None and (projected or not in_degrees):
        from ...geo.crs import to_lonlat

        a, b = to_lonlat(np.column_stack([a, b]), int(epsg)).T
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
