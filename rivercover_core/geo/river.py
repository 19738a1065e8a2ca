"""River ingest: a water mask raster or a polygon file, in any CRS, to water in the reach's UTM zone.

Stage 1 of the pipeline. Everything after works in the metric CRS chosen here; WGS84 appears only
at the edges through `River.to_lonlat` / `River.from_lonlat`.
"""
from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field
from functools import cached_property

import cv2
import numpy as np
import shapely
from pyproj import CRS, Transformer
from shapely.geometry import MultiPolygon, Polygon, shape
from shapely.validation import make_valid

from ..errors import RiverCoverError

RASTER_EXTENSIONS = {".tif", ".tiff", ".gtiff", ".vrt", ".img"}
VECTOR_EXTENSIONS = {".geojson", ".json", ".gpkg", ".shp", ".fgb"}


@dataclass(frozen=True)
class River:
    """Water of a river in a projected metric CRS (UTM of the reach), islands as holes."""

    water: Polygon | MultiPolygon
    epsg: int
    source: str = ""
    warnings: tuple[str, ...] = field(default=())

    @cached_property
    def crs(self) -> CRS:
        return CRS.from_epsg(self.epsg)

    @cached_property
    def _to_wgs84(self) -> Transformer:
        return Transformer.from_crs(self.epsg, 4326, always_xy=True)

    @cached_property
    def _from_wgs84(self) -> Transformer:
        return Transformer.from_crs(4326, self.epsg, always_xy=True)

    def to_lonlat(self, xy) -> np.ndarray:
        xy = np.asarray(xy, dtype=float)
        return transform_points(self._to_wgs84, xy)

    def from_lonlat(self, lonlat) -> np.ndarray:
        lonlat = np.asarray(lonlat, dtype=float)
        return transform_points(self._from_wgs84, lonlat)

    @property
    def islands(self) -> int:
        return sum(len(p.interiors) for p in polygons_of(self.water))


class RasterFrame:
    """For a raster (fields `transform`, an affine, and `crs_wkt`) sampled at points of a river's metric
    CRS (field `river_epsg`): the transformers both ways and the cell coordinates of points."""

    @cached_property
    def _to_raster(self) -> Transformer:
        return Transformer.from_crs(CRS.from_epsg(self.river_epsg), CRS.from_wkt(self.crs_wkt), always_xy=True)

    @cached_property
    def _to_river(self) -> Transformer:
        return Transformer.from_crs(CRS.from_wkt(self.crs_wkt), CRS.from_epsg(self.river_epsg), always_xy=True)

    def fractional_cells(self, raster_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(col, row) of points (in the raster's CRS) in cell units, cell centres at integers."""
        col, row = (~self.transform) * (raster_xy[:, 0], raster_xy[:, 1])
        return np.asarray(col, float) - 0.5, np.asarray(row, float) - 0.5


def transform_points(transformer: Transformer, xy: np.ndarray) -> np.ndarray:
    """Points (..., 2) through a pyproj transformer, any shape."""
    flat = xy.reshape(-1, 2)
    if len(flat) == 1:  # pyproj's scalar path wants plain floats
        return np.asarray(transformer.transform(float(flat[0, 0]), float(flat[0, 1])), float).reshape(xy.shape)
    x, y = transformer.transform(flat[:, 0], flat[:, 1])
    return np.column_stack([x, y]).reshape(xy.shape)


def polygons_of(geom) -> list[Polygon]:
    """The polygons of a Polygon, MultiPolygon or GeometryCollection, in order."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    return [g for part in getattr(geom, "geoms", []) for g in polygons_of(part)]


def utm_epsg(lon: float, lat: float) -> int:
    """EPSG code of the WGS84 UTM zone holding (lon, lat)."""
    zone = int(np.floor((lon + 180.0) / 6.0)) % 60 + 1
    return (32600 if lat >= 0 else 32700) + zone


def load_river(
    path: str,
    water_values: list[float] | None = None,
    min_area_m2: float | None = None,
    epsg: int | None = None,
) -> River:
    """Read a water mask (GeoTIFF) or polygon file and project it to the UTM zone of the reach.

    water_values: raster values that mean water (default: any non-zero, non-nodata value).
    min_area_m2: water specks and land holes smaller than this are removed (default 9 pixels).
    epsg: force a metric CRS instead of the UTM zone of the water's centre.
    """
    if not os.path.exists(path):
        raise RiverCoverError(f"water file not found: {path!r}; give the path of a GeoTIFF mask or a polygon file")
    ext = os.path.splitext(path)[1].lower()
    notes: list[str] = []
    if ext in RASTER_EXTENSIONS:
        geom, src_crs = read_mask(path, water_values, min_area_m2)
    elif ext in VECTOR_EXTENSIONS:
        geom, src_crs, notes = read_polygons(path)
    else:
        raise RiverCoverError(
            f"unknown water file type {ext!r} for {path!r}; give a GeoTIFF (.tif) mask or a "
            f"polygon file (.geojson, .gpkg, .shp)"
        )
    return project_to_utm(geom, src_crs, source=path, epsg=epsg, notes=notes)


def project_to_utm(geom, src_crs: CRS, source: str = "", epsg: int | None = None, notes=()) -> River:
    """Project water geometry from its CRS to a metric one (UTM of its centre unless epsg given)."""
    src_crs = CRS.from_user_input(src_crs)
    to_ll = Transformer.from_crs(src_crs, 4326, always_xy=True)
    c = geom.representative_point()
    lon, lat = to_ll.transform(c.x, c.y)
    if not (np.isfinite(lon) and np.isfinite(lat)):
        raise RiverCoverError(f"{source}: its coordinates do not fit its CRS ({src_crs.name}); check the CRS")
    epsg = epsg or utm_epsg(lon, lat)
    if src_crs.to_epsg() == epsg:
        water = geom
    else:
        fwd = Transformer.from_crs(src_crs, epsg, always_xy=True)
        water = shapely.transform(geom, lambda xy: np.column_stack(fwd.transform(xy[:, 0], xy[:, 1])))
    water = _valid(water)
    return River(water=water, epsg=epsg, source=source, warnings=tuple(notes))


def _valid(geom):
    if not geom.is_valid:
        geom = make_valid(geom)
    return shapely.union_all(polygons_of(geom)) if not isinstance(geom, (Polygon, MultiPolygon)) else geom


# ---------------------------------------------------------------- raster masks


def read_mask(path: str, water_values=None, min_area_m2=None):
    """Water polygons of a mask raster, in the raster's CRS."""
    import rasterio

    try:
        with rasterio.open(path) as ds:
            band = ds.read(1, masked=True)
            transform, crs = ds.transform, ds.crs
    except rasterio.errors.RasterioIOError as exc:
        raise RiverCoverError(f"cannot read raster {path!r}: {exc}; give a valid GeoTIFF") from None
    if crs is None:
        raise RiverCoverError(
            f"raster {path!r} has no CRS; assign one first (e.g. gdal_edit.py -a_srs EPSG:4326 {path})"
        )
    if transform.is_identity:
        raise RiverCoverError(f"raster {path!r} has no georeferencing; give a georeferenced GeoTIFF")
    data = np.ma.filled(band.astype(float), np.nan)
    crs = CRS.from_user_input(crs.to_wkt())
    return water_from_array(data, transform, crs, water_values, min_area_m2, name=repr(path)), crs


def water_from_array(data: np.ndarray, transform, crs, water_values=None, min_area_m2=None, name: str = "the raster"):
    """Water polygons, in the array's CRS, of a mask band (NaN = nodata) georeferenced by an affine."""
    if water_values:
        water = np.isin(data, np.asarray(water_values, dtype=float))
    else:
        water = np.isfinite(data) & (data != 0)
    if not water.any():
        which = f"values {list(water_values)}" if water_values else "non-zero values"
        raise RiverCoverError(f"raster {name} holds no water ({which}); check the mask or choose the water values")
    px_area = _pixel_area_m2(transform, CRS.from_user_input(crs), water.shape)
    min_px = 9 if min_area_m2 is None else max(0, int(round(min_area_m2 / px_area)))
    geom = mask_to_polygons(water, transform, min_px)
    if geom.is_empty:
        raise RiverCoverError(f"raster {name}: no water body is larger than the minimum area; lower the minimum area")
    return geom


def _pixel_area_m2(transform, crs: CRS, shape_) -> float:
    a = abs(transform.a * transform.e - transform.b * transform.d)
    if not crs.is_geographic:
        return a
    lat = (transform * (shape_[1] / 2, shape_[0] / 2))[1]
    m_per_deg = 111_320.0
    return a * m_per_deg**2 * np.cos(np.radians(lat))


def clean_mask(water: np.ndarray, min_pixels: int) -> np.ndarray:
    """Drop water specks and fill land holes smaller than min_pixels (8-connected water)."""
    water = water.astype(np.uint8)
    if min_pixels <= 1:
        return water

    def small(components_of: np.ndarray, connectivity: int) -> np.ndarray:
        n, labels, stats, _ = cv2.connectedComponentsWithStats(components_of, connectivity=connectivity)
        tiny = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] < min_pixels)
        tiny = tiny[tiny != 0]
        return np.isin(labels, tiny)

    water[small(water, 8)] = 0
    land = (1 - water).astype(np.uint8)
    # Land touching the frame is never a hole: pad with land so it joins one big component.
    padded = cv2.copyMakeBorder(land, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=1)
    holes = small(padded, 4)[1:-1, 1:-1]
    water[holes] = 1
    return water


def mask_to_polygons(water: np.ndarray, transform, min_pixels: int = 0):
    """Exact-edged water polygons of a boolean mask, islands as holes.

    OpenCV traces contours through the centres of boundary pixels; each is mapped through the
    affine at (col + 0.5, row + 0.5) and the result is grown by half a pixel with mitred joins, so
    that the polygon edge lies on the pixel edges (the outer bounds are exact).
    """
    water = clean_mask(water, min_pixels)
    # A one-pixel land frame lets contours that touch the raster edge close properly.
    padded = cv2.copyMakeBorder(water, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)
    contours, hierarchy = cv2.findContours(padded, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    if hierarchy is None:
        return Polygon()
    hierarchy = hierarchy[0]

    def ring(c):
        colrow = c[:, 0, :].astype(float) - 1.0  # undo the padding
        return colrow

    def centres(c) -> np.ndarray:
        return c[:, 0, :].astype(float) - 1.0  # (col, row) of pixel centres, padding undone

    def element(c, holes) -> shapely.Geometry:
        pts = centres(c)
        if len(pts) < 3:  # a one- or two-pixel shape: grown to pixels below
            return shapely.LineString(pts) if len(pts) == 2 else shapely.Point(pts[0])
        poly = Polygon(pts, [centres(h) for h in holes if len(h) >= 3])
        return poly if poly.is_valid else make_valid(poly)

    parts = []
    for i, c in enumerate(contours):
        if hierarchy[i][3] != -1:
            continue
        holes, child = [], hierarchy[i][2]
        while child != -1:
            holes.append(contours[child])
            child = hierarchy[child][0]
        parts.append(element(c, holes))
    pixels = shapely.union_all(shapely.buffer(parts, 0.5, join_style="mitre", cap_style="square"))
    a, b, c0, d, e, f = transform.a, transform.b, transform.c, transform.d, transform.e, transform.f
    # pixel (col, row) centre is at col + 0.5: shift by half a pixel, then apply the affine.
    geo = shapely.affinity.affine_transform(pixels, [a, b, d, e, c0 + 0.5 * (a + b), f + 0.5 * (d + e)])
    return _valid(geo)


# ---------------------------------------------------------------- polygon files


def read_polygons(path: str):
    """Polygons of a vector file, their CRS, and warnings (repairs) to pass on."""
    ext = os.path.splitext(path)[1].lower()
    notes: list[str] = []
    if ext in {".geojson", ".json"}:
        try:
            with open(path, encoding="utf-8") as fh:
                doc = json.load(fh)
        except (OSError, ValueError) as exc:
            raise RiverCoverError(f"cannot read GeoJSON {path!r}: {exc}; give a valid GeoJSON file") from None
        geoms = [shape(g) for g in _geojson_geometries(doc) if g]
        crs = _geojson_crs(doc)
    else:
        try:
            import pyogrio
        except ImportError:
            raise RiverCoverError(
                f"reading {ext} files needs pyogrio; install it (pip install pyogrio) or give GeoJSON"
            ) from None
        try:
            meta, _, wkb, _ = pyogrio.raw.read(path)
        except Exception as exc:
            raise RiverCoverError(f"cannot read {path!r}: {exc}; give a valid polygon file") from None
        geoms = list(shapely.from_wkb(wkb)) if wkb is not None else []
        crs = CRS.from_user_input(meta["crs"]) if meta.get("crs") else CRS.from_epsg(4326)
    polys = [p for g in geoms for p in polygons_of(g if g.is_valid else make_valid(g))]
    invalid = sum(1 for g in geoms if not g.is_valid)
    if invalid:
        note = f"{invalid} invalid polygon(s) in {path} were repaired (make_valid); check the result"
        warnings.warn(note)
        notes.append(note)
    if not polys:
        raise RiverCoverError(f"{path!r} holds no polygon; give a file with the river as (Multi)Polygon features")
    return shapely.union_all(polys), crs, notes


def _geojson_geometries(doc):
    kind = doc.get("type")
    if kind == "FeatureCollection":
        return [f.get("geometry") for f in doc.get("features", [])]
    if kind == "Feature":
        return [doc.get("geometry")]
    if kind == "GeometryCollection":
        return doc.get("geometries", [])
    return [doc] if kind else []


def _geojson_crs(doc) -> CRS:
    name = ((doc.get("crs") or {}).get("properties") or {}).get("name")
    return CRS.from_user_input(name) if name else CRS.from_epsg(4326)
