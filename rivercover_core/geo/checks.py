"""Checks on water sources that cannot be placed on the Earth: coordinates outside their CRS's
range, NaN or infinite coordinates, a file that is really another format. Each is one line naming
the problem and the fix."""
from __future__ import annotations

import numpy as np
from pyproj import CRS

from ..errors import RiverCoverError
from .crs import WGS84, points

# First bytes of formats a water file is mistaken for, and what they are.
MAGIC = (
    (b"II*\x00", "a TIFF/GeoTIFF raster (.tif)"),
    (b"MM\x00*", "a TIFF/GeoTIFF raster (.tif)"),
    (b"II+\x00", "a BigTIFF raster (.tif)"),
    (b"SQLite format 3", "a GeoPackage or another SQLite database (.gpkg)"),
    (b"PK\x03\x04", "a ZIP archive (unzip it first; a zipped shapefile or KMZ?)"),
    (b"\x00\x00\x27\x0a", "a shapefile (.shp)"),
    (b"\x89PNG", "a PNG picture, not georeferenced water"),
    (b"\xff\xd8\xff", "a JPEG picture, not georeferenced water"),
    (b"%PDF", "a PDF document"),
    (b"fgb", "a FlatGeobuf file (.fgb)"),
)


def sniff(path: str) -> str:
    """What the file's first bytes say it is, in words (empty when unknown)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(64)
    except OSError:
        return ""
    for magic, what in MAGIC:
        if head.startswith(magic):
            return what
    text = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if not text:
        return "an empty file"
    if text[:1] in (b"{", b"["):
        return "JSON text (GeoJSON: .geojson)"
    if text[:1] == b"<":
        return "XML or HTML text (KML? a web page saved by mistake?)"
    return ""


def not_this_format(path: str, expected: str) -> str:
    """The second half of a 'cannot read' message: what the file seems to be and what to do."""
    what = sniff(path)
    if what:
        return f"it is not {expected} but {what}; give the file its format's extension or the right file"
    return f"it is not {expected} that can be read; check the file (is it complete?) or export it again"


def check_finite(coords: np.ndarray, index: np.ndarray, name: str) -> None:
    """A NaN or infinite coordinate: which feature, and the fix."""
    bad = ~np.isfinite(coords).all(axis=1)
    if bad.any():
        first = int(index[np.argmax(bad)])
        raise RiverCoverError(
            f"{name}: feature {first + 1} has a NaN or infinite coordinate ({int(bad.sum())} such vertices in all); "
            f"fix or remove those vertices (e.g. in QGIS: Vector > Geometry Tools > Check Validity)")


def check_crs_range(xs: np.ndarray, ys: np.ndarray, crs: CRS, name: str, assumed: str = "", fix: str = "") -> None:
    """Coordinates outside what the CRS can hold: say which CRS was taken (declared or `assumed`)
    and how to declare the right one (`fix`)."""
    x0, x1, y0, y1 = float(np.min(xs)), float(np.max(xs)), float(np.min(ys)), float(np.max(ys))
    how = f"the CRS assumed because {assumed}" if assumed else "its declared CRS"
    fix = fix or "declare the CRS the coordinates are in"
    where = f"x {x0:,.6g}..{x1:,.6g}, y {y0:,.6g}..{y1:,.6g}"
    if crs.is_geographic:
        if x0 < -180.000001 or x1 > 360.0 or y0 < -90.000001 or y1 > 90.000001:
            hint = "; they look like projected metres" if max(abs(x0), abs(x1), abs(y0), abs(y1)) > 1000 else ""
            raise RiverCoverError(
                f"{name}: coordinates ({where}) are outside {crs.name} ({how}: lon -180..180, lat -90..90){hint}; {fix}")
        return
    gx = np.array([x0, x1, x0, x1, (x0 + x1) / 2])
    gy = np.array([y0, y0, y1, y1, (y0 + y1) / 2])
    lon, lat = points(crs, WGS84, np.column_stack([gx, gy])).T
    inside = np.isfinite(lon) & np.isfinite(lat) & (np.abs(np.asarray(lat)) <= 90) & (np.abs(np.asarray(lon)) <= 360)
    if not inside.all():
        hint = "; they look like degrees" if max(abs(x0), abs(x1), abs(y0), abs(y1)) <= 360 else ""
        raise RiverCoverError(f"{name}: coordinates ({where}) are outside the range of {crs.name} ({how}){hint}; {fix}")
