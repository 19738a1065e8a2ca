"""Polygon files (GeoJSON; GeoPackage, Shapefile, FlatGeobuf through pyogrio) to water geometry.

Real files hold more than the river: OpenStreetMap water split into many features, other layers,
lines and points. Polygons of the first polygon layer are dissolved (touching features become one
water body, islands stay holes); everything else is ignored with a note. Coordinates that cannot be
placed on the Earth are refused in one line.
"""
from __future__ import annotations

import json
import os
from collections import Counter

import numpy as np
import shapely
from pyproj import CRS
from shapely.geometry import Polygon, shape
from shapely.validation import make_valid

from ..errors import RiverCoverError
from .checks import check_crs_range, check_finite, not_this_format

DECLARE_GEOJSON_CRS = ('declare it (a "crs" member, e.g. {"type": "name", "properties": {"name": "EPSG:32617"}}) '
                       'or convert the file to lon/lat (ogr2ogr -t_srs EPSG:4326 out.geojson in.geojson)')


def polygons_of(geom) -> list[Polygon]:
    """The polygons of a Polygon, MultiPolygon or GeometryCollection, in order."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    return [g for part in getattr(geom, "geoms", []) for g in polygons_of(part)]


def read_polygons(path: str):
    """Polygons of a vector file (dissolved), their CRS, and notes (repairs, what was ignored)."""
    ext = os.path.splitext(path)[1].lower()
    if ext in {".geojson", ".json"}:
        geoms, crs, assumed, notes = read_geojson(path)
    else:
        geoms, crs, assumed, notes = read_ogr(path)
    name = repr(path)
    coords, index = shapely.get_coordinates(np.asarray(geoms, dtype=object), return_index=True)
    check_finite(coords, index, name)
    polygonal = np.asarray([bool(polygons_of(g)) for g in geoms], bool)
    others = Counter(g.geom_type for g, p in zip(geoms, polygonal) if not p and not g.is_empty)
    if others:
        notes.append(f"ignored {sum(others.values())} feature(s) of {path} that are not polygons "
                     f"({', '.join(f'{n} {kind}' for kind, n in sorted(others.items()))})")
    geoms = [g for g, p in zip(geoms, polygonal) if p and not g.is_empty]
    if not geoms:
        raise RiverCoverError(f"{name} holds no polygon; give a file with the river as (Multi)Polygon features")
    coords = shapely.get_coordinates(np.asarray(geoms, dtype=object))
    check_crs_range(coords[:, 0], coords[:, 1], crs, name, assumed=assumed, fix=(
        DECLARE_GEOJSON_CRS if assumed else "declare the CRS the coordinates are in (ogr2ogr -a_srs EPSG:XXXX ...)"))
    invalid = sum(1 for g in geoms if not g.is_valid)
    polys = [p for g in geoms for p in polygons_of(g if g.is_valid else make_valid(g))]
    if invalid:
        notes.insert(0, f"{invalid} invalid polygon(s) in {path} were repaired (make_valid); check the result")
    water = shapely.union_all(polys)
    if water.is_empty or water.area == 0:
        raise RiverCoverError(f"{name}: its polygons have zero area, so it holds no water; give the river's "
                              f"outline as polygons with an area")
    return water, crs, notes


def read_geojson(path: str):
    """Geometries of a GeoJSON file, its CRS, why that CRS was assumed (or ''), and notes."""
    try:
        with open(path, encoding="utf-8") as fh:
            doc = json.load(fh)
    except UnicodeDecodeError:
        raise RiverCoverError(f"cannot read GeoJSON {path!r}: {not_this_format(path, 'GeoJSON')}") from None
    except (OSError, ValueError) as exc:
        what = not_this_format(path, "GeoJSON")
        detail = what if "but" in what else f"{exc}; give a valid GeoJSON file"
        raise RiverCoverError(f"cannot read GeoJSON {path!r}: {detail}") from None
    if not isinstance(doc, dict):
        raise RiverCoverError(f"{path!r} is JSON but not GeoJSON (no FeatureCollection, Feature or geometry)")
    geoms = []
    for i, g in enumerate(_geojson_geometries(doc)):
        if not g:
            continue
        try:
            geoms.append(shape(g))
        except Exception as exc:  # shapely raises many kinds for malformed coordinates
            raise RiverCoverError(f"{path!r}: feature {i + 1} is not a valid GeoJSON geometry ({exc}); "
                                  f"fix or remove it") from None
    name = ((doc.get("crs") or {}).get("properties") or {}).get("name")
    if not name:
        return geoms, CRS.from_epsg(4326), "the file has no crs member (GeoJSON means WGS84 lon/lat)", []
    try:
        return geoms, CRS.from_user_input(name), "", []
    except Exception:
        raise RiverCoverError(f"{path!r}: its crs member {name!r} is not a CRS; give e.g. \"EPSG:32617\"") from None


def read_ogr(path: str):
    """Geometries of the first polygon layer of a file GDAL reads, its CRS, '' or why it was assumed, notes."""
    try:
        import pyogrio
    except ImportError:
        raise RiverCoverError(f"reading {os.path.splitext(path)[1]} files needs pyogrio; install it "
                              f"(pip install pyogrio) or give GeoJSON") from None
    try:
        layers = pyogrio.list_layers(path)
    except Exception:
        raise RiverCoverError(f"cannot read {path!r}: {not_this_format(path, 'a polygon file')}") from None
    notes = []
    polygon_layers = [str(n) for n, kind in layers if kind and "polygon" in str(kind).lower()]
    layer = polygon_layers[0] if polygon_layers else (str(layers[0][0]) if len(layers) else None)
    ignored = [str(n) for n, _ in layers if str(n) != layer]
    if ignored:
        notes.append(f"read layer {layer!r} of {path}; ignored the other layer(s) {', '.join(map(repr, ignored))}")
    try:
        meta, _, wkb, _ = pyogrio.raw.read(path, layer=layer)
    except Exception as exc:
        raise RiverCoverError(f"cannot read {path!r}: {exc}; give a valid polygon file") from None
    geoms = [g for g in shapely.from_wkb(wkb) if g is not None] if wkb is not None else []
    if meta.get("crs"):
        return geoms, CRS.from_user_input(meta["crs"]), "", notes
    return geoms, CRS.from_epsg(4326), "the file declares no CRS", notes


def _geojson_geometries(doc):
    kind = doc.get("type")
    if kind == "FeatureCollection":
        return [f.get("geometry") for f in doc.get("features", []) if isinstance(f, dict)]
    if kind == "Feature":
        return [doc.get("geometry")]
    if kind == "GeometryCollection":
        return doc.get("geometries", [])
    return [doc] if kind else []
