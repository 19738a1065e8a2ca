"""River ingest: a water mask raster or a polygon file, in any CRS, to water in the reach's UTM zone.

Stage 1 of the pipeline. Everything after works in the metric CRS chosen here; WGS84 appears only
at the edges through `River.to_lonlat` / `River.from_lonlat`.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from functools import cached_property

import cv2
import numpy as np
import shapely
from pyproj import CRS
from shapely.geometry import MultiPolygon, Polygon
from shapely.validation import make_valid

from ..errors import RiverCoverError
from .checks import check_crs_range, not_this_format
from .crs import WGS84, points, to_lonlat, to_metric, transform_points, transformer, utm_epsg  # noqa: F401
from .vectors import polygons_of, read_polygons
from .window import ReachPoints, Window, reach_window, whole_raster

RASTER_EXTENSIONS = {".tif", ".tiff", ".gtiff", ".vrt", ".img"}
VECTOR_EXTENSIONS = {".geojson", ".json", ".gpkg", ".shp", ".fgb"}


@dataclass(frozen=True)
class River:
    """Water of a river in a projected metric CRS (UTM of the reach), islands as holes."""

    water: Polygon | MultiPolygon
    epsg: int
    source: str = ""
    warnings: tuple[str, ...] = field(default=())
    water_rule: str = ""  # what of the source was taken as water (rasters)
    window: Window | None = None  # the part of a raster that was read

    @cached_property
    def crs(self) -> CRS:
        return CRS.from_epsg(self.epsg)

    def to_lonlat(self, xy) -> np.ndarray:
        return to_lonlat(xy, self.epsg)

    def from_lonlat(self, lonlat) -> np.ndarray:
        return to_metric(lonlat, self.epsg)

    @property
    def islands(self) -> int:
        return sum(len(p.interiors) for p in polygons_of(self.water))


class RasterFrame:
    """For a raster (fields `transform`, an affine, and `crs_wkt`) sampled at points of a river's metric
    CRS (field `river_epsg`): the transformers both ways and the cell coordinates of points."""

    @property
    def _to_raster(self):
        return transformer(self.river_epsg, self.crs_wkt)

    @property
    def _to_river(self):
        return transformer(self.crs_wkt, self.river_epsg)

    def fractional_cells(self, raster_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(col, row) of points (in the raster's CRS) in cell units, cell centres at integers."""
        col, row = (~self.transform) * (raster_xy[:, 0], raster_xy[:, 1])
        return np.asarray(col, float) - 0.5, np.asarray(row, float) - 0.5




@dataclass(frozen=True)
class WaterRule:
    """Which raster values are water: the listed values, those at or above a minimum, or any non-zero.
    Nodata is never water."""

    values: tuple[float, ...] | None = None
    minimum: float | None = None

    def __post_init__(self):
        if self.values and self.minimum is not None:
            raise RiverCoverError("give either --water-values or --water-min, not both")
        if self.minimum is not None and not np.isfinite(self.minimum):
            raise RiverCoverError(f"--water-min must be a finite raster value, not {self.minimum}")

    def water(self, band: np.ma.MaskedArray) -> np.ndarray:
        data = np.ma.getdata(band)
        if self.values:
            water = np.isin(data, np.asarray(self.values, dtype=data.dtype if data.dtype.kind == "f" else float))
        elif self.minimum is not None:
            water = data >= self.minimum
        else:
            water = data != 0
        if data.dtype.kind == "f":
            water &= np.isfinite(data)
        return water & ~np.ma.getmaskarray(band)

    def describe(self) -> str:
        if self.values:
            return f"values {', '.join(f'{v:g}' for v in self.values)} (nodata never)"
        if self.minimum is not None:
            return f"values >= {self.minimum:g} (nodata never)"
        return "non-zero values (nodata never)"


def load_river(
    path: str,
    water_values: list[float] | None = None,
    min_area_m2: float | None = None,
    epsg: int | None = None,
    around: ReachPoints | None = None,
    water_min: float | None = None,
) -> River:
    """Read a water mask (GeoTIFF) or polygon file and project it to the UTM zone of the reach.

    water_values: raster values that mean water; water_min: raster values at or above it are water
    (default: any non-zero, non-nodata value).
    min_area_m2: water specks and land holes smaller than this are removed (default 9 pixels).
    epsg: force a metric CRS instead of the UTM zone of the water's centre.
    around: the reach's ends, launch point and snap tolerance: a raster is read only in the window
    round them, and of a polygon file only the water bodies at those points are kept.
    """
    if not os.path.exists(path):
        raise RiverCoverError(f"water file not found: {path!r}; give the path of a GeoTIFF mask or a polygon file")
    ext = os.path.splitext(path)[1].lower()
    rule = WaterRule(tuple(water_values) if water_values else None, water_min)
    if ext in RASTER_EXTENSIONS:
        geom, src_crs, read = read_mask(path, rule, min_area_m2, around)
        river = project_to_utm(geom, src_crs, source=path, epsg=epsg, notes=read.notes)
        return replace(river, water_rule=rule.describe(), window=read.window)
    if ext in VECTOR_EXTENSIONS:
        geom, src_crs, notes = read_polygons(path)
        river = project_to_utm(geom, src_crs, source=path, epsg=epsg, notes=notes)
        return bodies_at(river, around) if around else river
    raise RiverCoverError(
        f"unknown water file type {ext!r} for {path!r}; give a GeoTIFF (.tif) mask or a "
        f"polygon file (.geojson, .gpkg, .shp)"
    )


def project_to_utm(geom, src_crs: CRS, source: str = "", epsg: int | None = None, notes=()) -> River:
    """Project water geometry from its CRS to a metric one (UTM of its centre unless epsg given)."""
    src_crs = CRS.from_user_input(src_crs)
    c = geom.representative_point()
    lon, lat = points(src_crs, WGS84, (c.x, c.y))
    if not (np.isfinite(lon) and np.isfinite(lat)):
        raise RiverCoverError(f"{source}: its coordinates do not fit its CRS ({src_crs.name}); check the CRS")
    epsg = epsg or utm_epsg(lon, lat)
    if src_crs.to_epsg() == epsg:
        water = geom
    else:
        water = shapely.transform(geom, lambda xy: points(src_crs, epsg, xy))
    water = _valid(water)
    if water.area < 1.0:
        raise RiverCoverError(
            f"the water of {source} covers {water.area:.3g} m^2 in {src_crs.name}: no water body to survey; "
            f"check its CRS (degrees read as metres?) or give the river's polygons")
    return River(water=water, epsg=epsg, source=source, warnings=tuple(notes))


def bodies_at(river: River, around: ReachPoints) -> River:
    """The river with only the water bodies within the snap tolerance of the reach's points (others noted)."""
    bodies = polygons_of(river.water)
    if len(bodies) < 2:
        return river
    points = shapely.points(river.from_lonlat(around.all))
    near = shapely.distance(np.asarray(bodies, dtype=object)[:, None], points[None, :]).min(axis=1)
    keep = near <= around.snap_tolerance_m
    if keep.all() or not keep.any():  # nothing to drop, or let the channel say which end is on land
        return river
    dropped = [b for b, k in zip(bodies, keep) if not k]
    kept = shapely.union_all([b for b, k in zip(bodies, keep) if k])
    note = (f"kept the water at the reach's ends ({kept.area / 1e6:.3f} km^2); ignored {len(dropped)} other water "
            f"bod{'y' if len(dropped) == 1 else 'ies'} ({sum(b.area for b in dropped) / 1e6:.3f} km^2)")
    return replace(river, water=kept, warnings=river.warnings + (note,))


def _valid(geom):
    if not geom.is_valid:
        geom = make_valid(geom)
    return shapely.union_all(polygons_of(geom)) if not isinstance(geom, (Polygon, MultiPolygon)) else geom


# ---------------------------------------------------------------- raster masks


class RasterioBand:
    """Band 1 of an open rasterio dataset as a RasterSource (read by window, nodata masked)."""

    def __init__(self, ds, name: str):
        self.ds, self.name = ds, name
        self.width, self.height, self.transform = ds.width, ds.height, ds.transform
        self.crs = CRS.from_user_input(ds.crs.to_wkt())

    def read(self, window: Window) -> np.ma.MaskedArray:
        return self.ds.read(1, window=rio_window(window), masked=True)


def rio_window(window: Window):
    from rasterio.windows import Window as RioWindow

    return RioWindow(window.col, window.row, window.width, window.height)


def read_mask(path: str, rule: WaterRule | None = None, min_area_m2=None, around: ReachPoints | None = None):
    """Water polygons of a mask raster in the raster's CRS, and the WindowRead they came from."""
    rule = rule or WaterRule()
    with open_raster(path) as ds:
        source = RasterioBand(ds, repr(path))
        read = reach_window(source, around, rule.water) if around else whole_raster(source, rule.water)
    geom = water_polygons(read.water, source.transform, source.crs, rule, min_area_m2, name=repr(path),
                          offset=(read.window.col, read.window.row))
    return geom, source.crs, read


def open_raster(path: str, what: str = "raster"):
    """An open rasterio dataset that can be placed on the Earth; else one line naming the problem."""
    import rasterio

    try:
        ds = rasterio.open(path)
    except rasterio.errors.RasterioIOError:
        raise RiverCoverError(f"cannot read {what} {path!r}: {not_this_format(path, 'a GeoTIFF')}") from None
    try:
        check_georeferencing(ds.crs, ds.transform, repr(path), ds.width, ds.height)
    except RiverCoverError:
        ds.close()
        raise
    return ds


def check_georeferencing(crs, transform, name: str, width: int, height: int) -> None:
    """One line for a raster that cannot be placed on the Earth: no CRS, no or rotated geotransform,
    bounds outside its CRS's range."""
    if crs is None:
        raise RiverCoverError(
            f"raster {name} has no CRS; assign one first (e.g. gdal_edit.py -a_srs EPSG:4326 {name.strip(chr(39))})")
    if transform.is_identity:
        raise RiverCoverError(f"raster {name} has no georeferencing; give a georeferenced GeoTIFF")
    if transform.b != 0 or transform.d != 0:
        raise RiverCoverError(
            f"raster {name} has a rotation term in its geotransform; warp it north-up first "
            f"(gdalwarp {name.strip(chr(39))} north_up.tif)")
    xs, ys = transform * (np.array([0.0, width]), np.array([0.0, height]))
    check_crs_range(np.asarray(xs), np.asarray(ys), CRS.from_user_input(crs.to_wkt()), f"raster {name}",
                    fix=f"assign the right one (gdal_edit.py -a_srs EPSG:XXXX {name.strip(chr(39))})")


def water_polygons(water: np.ndarray, transform, crs: CRS, rule: WaterRule, min_area_m2=None,
                   name: str = "the raster", offset=(0, 0)):
    """Water polygons, in the raster's CRS, of a boolean water array georeferenced by an affine (of the
    raster whose pixel `offset` is the array's first)."""
    if not water.any():
        raise RiverCoverError(f"raster {name} holds no water ({rule.describe()}); check the mask or choose the "
                              f"water values")
    geom = mask_to_polygons(water, transform, min_pixels(transform, crs, water.shape, min_area_m2), offset)
    if geom.is_empty:
        raise RiverCoverError(f"raster {name}: no water body is larger than the minimum area; lower the minimum area")
    return geom


def min_pixels(transform, crs: CRS, shape_, min_area_m2: float | None) -> int:
    """The minimum area of a water body or land hole in pixels (9 pixels when not given)."""
    if min_area_m2 is None:
        return 9
    return max(0, int(round(min_area_m2 / _pixel_area_m2(transform, crs, shape_))))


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


def mask_to_polygons(water: np.ndarray, transform, min_pixels: int = 0, offset=(0, 0)):
    """Exact-edged water polygons of a boolean mask, islands as holes.

    OpenCV traces contours through the centres of boundary pixels; each is mapped through the
    affine at (col + 0.5, row + 0.5) and the result is grown by half a pixel with mitred joins, so
    that the polygon edge lies on the pixel edges (the outer bounds are exact). `offset` is the
    (col, row) of the array's first pixel in the raster `transform` georeferences: a window's polygons
    are then the very numbers the whole raster's would be.
    """
    water = clean_mask(water, min_pixels)
    # A one-pixel land frame lets contours that touch the raster edge close properly.
    padded = cv2.copyMakeBorder(water, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)
    contours, hierarchy = cv2.findContours(padded, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    if hierarchy is None:
        return Polygon()
    hierarchy = hierarchy[0]

    shift = np.asarray(offset, float) - 1.0  # undo the padding, place the window

    def centres(c) -> np.ndarray:
        return c[:, 0, :].astype(float) + shift  # (col, row) of pixel centres in the raster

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
