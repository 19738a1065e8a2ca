"""Read only the part of a large raster that holds the reach.

A tile of a global water product is 40,000 x 40,000 pixels or more; a reach is a few thousand.
The window starts as the box round the reach's points (its ends, the launch point) grown by the
snap tolerance, and grows on every side that the water holding the ends runs out of, until that
water is closed inside the window, the raster ends, or the window reaches GROWTH_LIMIT times its
first size (then the reach is planned on the water inside it, and a note says so). A water body
closed inside the window is traced exactly as from the whole raster, so the plan is the same.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

import cv2
import numpy as np
from pyproj import CRS

from ..errors import RiverCoverError
from ..options import SNAP_TOLERANCE
from .crs import WGS84, points

GROWTH_LIMIT = 16  # the window may grow to 16 times the pixels of the first one (4 times each way)
MAX_WINDOW_PIXELS = 150_000_000  # about 1.2 GB of working arrays
MAX_WHOLE_PIXELS = 100_000_000  # a raster read whole (no reach given) is at most this big
MIN_WINDOW_LIMIT = 1_000_000  # however small the reach, the window may grow to this many pixels


@dataclass(frozen=True)
class ReachPoints:
    """Where the reach is: its two ends and other points to keep (the launch point), WGS84 lon/lat."""

    ends: tuple[tuple[float, float], ...]
    others: tuple[tuple[float, float], ...] = ()
    snap_tolerance_m: float = SNAP_TOLERANCE

    @property
    def all(self) -> np.ndarray:
        return np.asarray(list(self.ends) + list(self.others), float).reshape(-1, 2)


@dataclass(frozen=True)
class Window:
    """A pixel rectangle of a raster: column and row of its top-left pixel, its width and height."""

    col: int
    row: int
    width: int
    height: int

    @property
    def pixels(self) -> int:
        return self.width * self.height

    def edges_on(self, raster_width: int, raster_height: int) -> dict[str, bool]:
        """Which sides of the window are the raster's own edges."""
        return {"top": self.row == 0, "bottom": self.row + self.height >= raster_height,
                "left": self.col == 0, "right": self.col + self.width >= raster_width}

    def grown(self, sides, raster_width: int, raster_height: int) -> "Window":
        """The window grown by half its size on each named side, clipped to the raster."""
        dx, dy = max(self.width // 2, 64), max(self.height // 2, 64)
        c0 = self.col - dx * ("left" in sides)
        r0 = self.row - dy * ("top" in sides)
        c1 = self.col + self.width + dx * ("right" in sides)
        r1 = self.row + self.height + dy * ("bottom" in sides)
        return clipped(c0, r0, c1, r1, raster_width, raster_height)


def clipped(c0, r0, c1, r1, raster_width: int, raster_height: int) -> Window:
    c0, r0 = max(0, int(np.floor(c0))), max(0, int(np.floor(r0)))
    c1, r1 = min(raster_width, int(np.ceil(c1))), min(raster_height, int(np.ceil(r1)))
    return Window(c0, r0, max(0, c1 - c0), max(0, r1 - r0))


class RasterSource(Protocol):
    """A raster band that can be read by window (rasterio here, QGIS's provider in the plugin)."""

    name: str
    width: int
    height: int
    transform: object  # affine.Affine of the whole raster
    crs: CRS

    def read(self, window: Window) -> np.ma.MaskedArray: ...


@dataclass(frozen=True)
class WindowRead:
    water: np.ndarray  # bool, the window's pixels
    window: Window
    notes: tuple[str, ...] = ()


def whole_raster(source: RasterSource, water_of: Callable[[np.ma.MaskedArray], np.ndarray]) -> WindowRead:
    """The whole raster, when it is small enough to read whole; else one line naming its size and the fix."""
    check_whole_size(source.name, source.width, source.height)
    window = Window(0, 0, source.width, source.height)
    return WindowRead(water_of(read_checked(source, window)), window)


def check_whole_size(name: str, width: int, height: int, fix: str = "give the reach's ends (plan and channel "
                     "read only the window round them) or ") -> None:
    if width * height > MAX_WHOLE_PIXELS:
        raise RiverCoverError(
            f"raster {name} is {width:,} x {height:,} pixels, too large to read whole (limit {MAX_WHOLE_PIXELS:,}); "
            f"{fix}cut it to the reach first (gdal_translate -projwin ULX ULY LRX LRY in.tif cut.tif)")


def read_checked(source: RasterSource, window: Window) -> np.ma.MaskedArray:
    try:
        return source.read(window)
    except MemoryError:
        raise RiverCoverError(
            f"raster {source.name}: not enough memory to read {window.width:,} x {window.height:,} pixels; "
            f"cut it to the reach first (gdal_translate -projwin ...)") from None


def points_in_pixels(source: RasterSource, lonlat: np.ndarray) -> np.ndarray:
    """(col, row) of WGS84 points in the raster's pixel grid (fractional)."""
    x, y = points(WGS84, source.crs, lonlat).T
    cols, rows = ~source.transform * (x, y)
    return np.column_stack([cols, rows])


def pixel_size_m(source: RasterSource, lat: float) -> float:
    """The smaller side of a pixel, in metres (degrees converted at `lat` for a geographic raster)."""
    t = source.transform
    sx, sy = float(np.hypot(t.a, t.d)), float(np.hypot(t.b, t.e))
    if source.crs.is_geographic:
        sx, sy = sx * 111_320.0 * np.cos(np.radians(lat)), sy * 110_574.0
    else:
        sx, sy = sx * source.crs.axis_info[0].unit_conversion_factor, sy * source.crs.axis_info[1].unit_conversion_factor
    return max(min(sx, sy), 1e-9)


def reach_window(source: RasterSource, points: ReachPoints,
                 water_of: Callable[[np.ma.MaskedArray], np.ndarray]) -> WindowRead:
    """The water of the window round the reach, grown until the water holding its ends is closed."""
    lonlat = points.all
    px = points_in_pixels(source, lonlat)
    if not np.isfinite(px).all():
        raise RiverCoverError(f"the reach's points cannot be placed in raster {source.name} (its CRS "
                              f"{source.crs.name}); check the raster's CRS")
    tol_px = points.snap_tolerance_m / pixel_size_m(source, float(np.mean(lonlat[:, 1]))) + 2.0
    window = clipped(px[:, 0].min() - tol_px, px[:, 1].min() - tol_px, px[:, 0].max() + tol_px,
                     px[:, 1].max() + tol_px, source.width, source.height)
    if window.pixels == 0:
        raise RiverCoverError(f"the reach's ends lie outside raster {source.name} (its bounds "
                              f"{_bounds_text(source)}); check the ends, or give the raster that holds the reach")
    limit = min(MAX_WINDOW_PIXELS, max(GROWTH_LIMIT * window.pixels, MIN_WINDOW_LIMIT))
    ends_px = px[: len(points.ends)]
    while True:
        water = water_of(read_checked(source, window))
        if not water.any():
            raise RiverCoverError(f"raster {source.name} holds no water within {points.snap_tolerance_m:,.0f} m of "
                                  f"the reach's points; check the ends and the water values")
        labels, ends = end_components(water, ends_px - (window.col, window.row), tol_px)
        sides = sides_touched(labels, ends, window, source)
        if not sides:
            return WindowRead(water, window)
        bigger = window.grown(sides, source.width, source.height)
        if bigger.pixels > limit:
            return WindowRead(water, window, (limit_reached(source, window, ends),))
        window = bigger


def end_components(water: np.ndarray, ends_px: np.ndarray, tol_px: float):
    """Labels of the 8-connected water and the label of the water nearest each end (0: none near it)."""
    _, labels = cv2.connectedComponents(water.astype(np.uint8), connectivity=8)
    found = []
    for col, row in ends_px:
        r0, c0 = max(0, int(row - tol_px)), max(0, int(col - tol_px))
        box = labels[r0:max(r0, int(row + tol_px) + 1), c0:max(c0, int(col + tol_px) + 1)]
        rr, cc = np.nonzero(box)
        if len(rr) == 0:
            found.append(0)
            continue
        nearest = int(np.argmin((rr + r0 + 0.5 - row) ** 2 + (cc + c0 + 0.5 - col) ** 2))
        found.append(int(box[rr[nearest], cc[nearest]]))
    return labels, tuple(found)


def sides_touched(labels: np.ndarray, ends: tuple[int, ...], window: Window, source: RasterSource) -> list[str]:
    """The window's sides, other than the raster's edges, that the water holding an end runs out of."""
    ids = np.asarray([e for e in ends if e], dtype=labels.dtype)
    if len(ids) == 0:
        return []
    rims = {"top": labels[0], "bottom": labels[-1], "left": labels[:, 0], "right": labels[:, -1]}
    at_edge = window.edges_on(source.width, source.height)
    return [side for side, rim in rims.items() if not at_edge[side] and np.isin(rim, ids).any()]


def limit_reached(source: RasterSource, window: Window, ends: tuple[int, ...]) -> str:
    """The note for a window stopped at the read limit; an error when the ends are not joined within it."""
    if len(set(ends)) > 1 or 0 in ends:
        raise RiverCoverError(
            f"the reach's ends are not joined by water within a {window.width:,} x {window.height:,} pixel window "
            f"of raster {source.name} (the read limit is {GROWTH_LIMIT} times the reach's box); check that both "
            f"ends are on the same river, or cut the raster to the reach first")
    return (f"read a {window.width:,} x {window.height:,} pixel window of raster {source.name}; the river runs on "
            f"beyond it, and the reach is planned on the water inside it")


def _bounds_text(source: RasterSource) -> str:
    t = source.transform
    x0, y0 = t * (0, 0)
    x1, y1 = t * (source.width, source.height)
    return f"x {min(x0, x1):.6g}..{max(x0, x1):.6g}, y {min(y0, y1):.6g}..{max(y0, y1):.6g} in {source.crs.name}"
