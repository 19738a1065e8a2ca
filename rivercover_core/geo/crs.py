"""Coordinate reference systems in one place: pyproj transformers (always lon/lat, x/y order), made
once per thread and pair of CRSs; points through them; the UTM zone a river is planned in."""
from __future__ import annotations

import threading

import numpy as np
from pyproj import CRS, Transformer

WGS84 = 4326
_MAX_CACHED = 64
# pyproj's objects must not be shared between threads (QGIS runs algorithms in worker threads)
_per_thread = threading.local()


def crs_of(crs) -> CRS:
    """A pyproj CRS of an EPSG code, a CRS, or text pyproj reads (WKT, 'EPSG:32617')."""
    return crs if isinstance(crs, CRS) else CRS.from_user_input(crs)


def transformer(src, dst) -> Transformer:
    """The transformer from `src` to `dst` (EPSG codes, CRSs or WKT), x = easting / longitude first."""
    made = _per_thread.__dict__.setdefault("transformers", {})
    key = (src, dst)
    found = made.get(key)
    if found is None:
        if len(made) >= _MAX_CACHED:
            made.clear()
        found = made[key] = Transformer.from_crs(crs_of(src), crs_of(dst), always_xy=True)
    return found


def transform_points(through: Transformer, xy) -> np.ndarray:
    """Points (..., 2) through a transformer, any shape."""
    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    if len(flat) == 1:  # pyproj's scalar path wants plain floats
        return np.asarray(through.transform(float(flat[0, 0]), float(flat[0, 1])), float).reshape(xy.shape)
    x, y = through.transform(flat[:, 0], flat[:, 1])
    return np.column_stack([x, y]).reshape(xy.shape)


def transform_xy(through: Transformer, x, y) -> tuple[np.ndarray, np.ndarray]:
    """Coordinate arrays (or scalars, as one-element arrays) through a transformer."""
    x, y = np.atleast_1d(np.asarray(x, float)), np.atleast_1d(np.asarray(y, float))
    out = transform_points(through, np.column_stack([x, y]))
    return out[:, 0], out[:, 1]


def points(src, dst, xy) -> np.ndarray:
    """Points (..., 2) from the CRS `src` to `dst`."""
    return transform_points(transformer(src, dst), xy)


def to_lonlat(xy, crs) -> np.ndarray:
    """Points (..., 2) of a metric CRS in WGS84 lon, lat."""
    return points(crs, WGS84, xy)


def to_metric(lonlat, crs) -> np.ndarray:
    """WGS84 lon, lat points (..., 2) in a metric CRS."""
    return points(WGS84, crs, lonlat)


def utm_epsg(lon: float, lat: float) -> int:
    """EPSG code of the WGS84 / UTM zone holding (lon, lat)."""
    zone = int(np.floor((lon + 180.0) / 6.0)) % 60 + 1
    return (32600 if lat >= 0 else 32700) + zone
