"""GeoJSON feature collections (WGS84) of the channel model and its segments, for files and QGIS."""
from __future__ import annotations

import numpy as np

from ..geo.vectors import polygons_of


def _line(to_ll, xy) -> dict:
    return {"type": "LineString", "coordinates": np.round(to_ll(np.asarray(xy)), 9).tolist()}


def _polygon_coords(to_ll, poly) -> list:
    return [np.round(to_ll(np.asarray(r.coords)), 9).tolist() for r in (poly.exterior, *poly.interiors)]


def water_feature(river, geom=None, **props) -> dict:
    geom = river.water if geom is None else geom
    polys = [_polygon_coords(river.to_lonlat, p) for p in polygons_of(geom)]
    return {"type": "Feature", "properties": {"layer": "water", "islands": sum(len(p) - 1 for p in polys),
                                              "area_m2": round(geom.area, 1), **props},
            "geometry": {"type": "MultiPolygon", "coordinates": polys}}


def channel_features(channel, section_every: float | None = None) -> list[dict]:
    """Centreline, stations (s, width, curvature), both banks, sample cross-sections."""
    to_ll = channel.river.to_lonlat
    feats = [{"type": "Feature", "geometry": _line(to_ll, channel.xy),
              "properties": {"layer": "centreline", "length_m": round(channel.length, 2),
                             "median_width_m": round(channel.median_width, 2)}}]
    ll = to_ll(channel.xy)
    for i in range(len(channel.s)):
        feats.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": np.round(ll[i], 9).tolist()},
                      "properties": {"layer": "station", "s": round(float(channel.s[i]), 2),
                                     "width": round(float(channel.width[i]), 2),
                                     "left": round(float(channel.left[i]), 2),
                                     "right": round(float(channel.right[i]), 2),
                                     "curvature": float(np.round(channel.curvature[i], 7))}})
    for side, pts in (("left", channel.left_points), ("right", channel.right_points)):
        feats.append({"type": "Feature", "geometry": _line(to_ll, pts), "properties": {"layer": "bank", "side": side}})
    every = section_every or channel.median_width
    step = max(1, int(round(every / channel.ds)))
    for i in range(0, len(channel.s), step):
        feats.append({"type": "Feature", "geometry": _line(to_ll, channel.sections(i)),
                      "properties": {"layer": "section", "s": round(float(channel.s[i]), 2),
                                     "width": round(float(channel.width[i]), 2)}})
    return feats


def feature_collection(features: list[dict], name: str = "rivercover") -> dict:
    return {"type": "FeatureCollection", "name": name, "features": features}
