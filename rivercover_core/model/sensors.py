"""Sensors and survey standards: the line spacing a survey needs, and the depth under the boat.

* Single-beam echo sounder against IHO S-44 (5th edition, 2008), Table 1, recommended maximum line
  spacing: Order 1b 3 x average depth or 25 m, Order 2 4 x average depth or 200 m, whichever is greater.
  The 2020 orders 1b and 2 (5% bathymetric coverage) keep that spacing for a single beam; Exclusive,
  Special and 1a need a swath (model/orders.py), Exclusive's 200% with lanes half the 100% spacing apart.
* Multibeam: a total swath angle; on a flat bed at depth d the swath is 2 d tan(angle / 2) wide, and
  neighbouring lanes are that less the overlap apart. A sloping bed widens the swath on its deep side
  and narrows it on the shallow one; this model does not.

A depth raster (GeoTIFF, any CRS, band 1 depth in metres, nodata off the water; for example what
`rivercover depth` writes) gives the depth at any point of the reach.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from scipy import ndimage

from ..errors import RiverCoverError
from ..geo.river import RasterFrame
from ..options import MIN_DEPTH, ORDERS, SENSORS, SWATH_OVERLAP
from .orders import check_sensor_for, order_of

# IHO S-44 5th ed. Table 1: (times the average depth, at least metres) of a single-beam survey, under the
# 5th edition's names and the 2020 orders that allow a single beam (5% coverage)
IHO_STANDARDS = {"iho-1b": (3.0, 25.0), "iho-2": (4.0, 200.0), "1b": (3.0, 25.0), "2": (4.0, 200.0)}


@dataclass(frozen=True)
class SensorOptions:
    """How the line spacing is set when --spacing is not given (every default here, once)."""

    sensor: str | None = None  # "singlebeam" | "multibeam"
    standard: str | None = None  # "iho-1b" | "iho-2" (single beam)
    swath_angle: float | None = None  # total swath angle, degrees (multibeam)
    overlap: float = SWATH_OVERLAP  # percent of a swath shared with the next lane (multibeam)
    depth: float | None = None  # one depth for the whole reach, metres
    depth_raster: str | None = None  # a depth GeoTIFF
    min_depth: float = MIN_DEPTH  # water shallower than this is not planned (depth-adaptive lanes)

    @property
    def order(self):
        """The S-44 (2020) order of --standard (model/orders.Order), or None (none, or a 5th-edition name)."""
        return order_of(self.standard) if self.standard in ORDERS else None

    @property
    def overlap_share(self) -> float:
        """The share of a swath neighbouring lanes share: the --overlap, and for an order asking every point
        to be seen k times (Exclusive's 200%: k = 2) lanes 1/k of the 100% spacing apart."""
        k = self.order.multiplicity if self.order is not None else 1
        return 1.0 - (1.0 - self.overlap / 100.0) / k

    @property
    def overlap_words(self) -> str:
        """The overlap in a spacing rule's words."""
        order = self.order
        if order is None:
            return f"{self.overlap:g}% overlap"
        if order.multiplicity > 1:
            return (f"{self.overlap:g}% overlap, lanes 1/{order.multiplicity} of that apart for IHO S-44 (2020) "
                    f"{order.title}'s {order.coverage:g}% coverage")
        return f"{self.overlap:g}% overlap (IHO S-44 (2020) {order.title}, {order.coverage:g}% coverage)"

    def check(self) -> None:
        """One-line errors for options that cannot make a spacing."""
        if self.sensor not in SENSORS:
            raise RiverCoverError(f"unknown --sensor {self.sensor!r}; use singlebeam or multibeam")
        if (self.depth is None) == (self.depth_raster is None):
            raise RiverCoverError(f"--sensor {self.sensor} needs the depth: give --depth D (metres) or "
                                  f"--depth-raster TIF, one of them")
        if self.depth is not None and not (np.isfinite(self.depth) and self.depth > 0):
            raise RiverCoverError(f"--depth must be a positive depth in metres, not {self.depth}")
        if not (np.isfinite(self.min_depth) and self.min_depth > 0):
            raise RiverCoverError(f"--min-depth must be a positive depth in metres, not {self.min_depth}")
        if self.order is not None:
            check_sensor_for(self.order, self.sensor)
        if self.sensor == "singlebeam":
            if self.standard not in IHO_STANDARDS:
                raise RiverCoverError(f"--sensor singlebeam needs --standard {', '.join(IHO_STANDARDS)} "
                                      f"(IHO S-44 order), not {self.standard!r}")
            return
        if self.standard is not None and self.order is None:
            raise RiverCoverError(f"--standard {self.standard} sets a single-beam spacing (S-44 5th ed.); a multibeam "
                                  f"spacing comes from --swath-angle and --overlap, so leave it out or give a 2020 "
                                  f"order ({', '.join(ORDERS)})")
        if self.swath_angle is None or not (0.0 < self.swath_angle < 180.0):
            raise RiverCoverError(f"--swath-angle must be the total swath angle in degrees, between 0 and 180 "
                                  f"(exclusive), e.g. 120; not {self.swath_angle}")
        if not (0.0 <= self.overlap < 100.0):
            raise RiverCoverError(f"--overlap must be a percentage from 0 up to (not including) 100, not {self.overlap}")

    @property
    def adaptive(self) -> bool:
        """Multibeam lanes placed by the local depth of a raster."""
        return self.sensor == "multibeam" and self.depth_raster is not None


def iho_spacing(standard: str, mean_depth: float) -> float:
    times, at_least = IHO_STANDARDS[standard]
    return max(times * float(mean_depth), at_least)


def swath_width(depth, angle_deg: float) -> np.ndarray:
    """Multibeam swath on a flat bed: 2 d tan(angle / 2)."""
    return 2.0 * np.asarray(depth, float) * np.tan(np.radians(angle_deg) / 2.0)


def lane_spacing(depth, angle_deg: float, overlap_share: float) -> np.ndarray:
    """Distance between neighbouring multibeam lanes whose swaths overlap by `overlap_share`."""
    return swath_width(depth, angle_deg) * (1.0 - overlap_share)


def constant_spacing(options: SensorOptions, mean_depth: float) -> tuple[float, str]:
    """(spacing_m, spacing_rule) for one depth."""
    if options.sensor == "singlebeam":
        times, at_least = IHO_STANDARDS[options.standard]
        spacing = iho_spacing(options.standard, mean_depth)
        rule = f"max({times:g} x mean depth {mean_depth:.2f} m, {at_least:g} m) = {spacing:.1f} m"
        if options.order is not None:
            return spacing, (f"IHO S-44 (2020) {options.order.title} ({options.order.coverage:g}% coverage), single "
                             f"beam at the 5th edition's line spacing: {rule}")
        return spacing, f"IHO S-44 5th ed. Order {options.standard[4:]}: {rule}"
    spacing = float(lane_spacing(mean_depth, options.swath_angle, options.overlap_share))
    return spacing, (f"multibeam {options.swath_angle:g} deg, {options.overlap_words}, flat bed at "
                     f"{mean_depth:.2f} m: 2 d tan(angle/2) x (1 - overlap) = {spacing:.1f} m")


# ---------------------------------------------------------------- depth rasters


@dataclass(frozen=True, eq=False)
class DepthRaster(RasterFrame):
    """Band 1 of a depth GeoTIFF, sampled (bilinear) at points of the reach's metric CRS."""

    depth: np.ndarray  # (rows, cols) metres, nan where nodata
    transform: object  # affine.Affine
    crs_wkt: str
    river_epsg: int
    source: str = ""

    @cached_property
    def _filled(self) -> np.ndarray:
        valid = np.isfinite(self.depth)
        idx = ndimage.distance_transform_edt(~valid, return_distances=False, return_indices=True)
        return self.depth[tuple(idx)]

    def at(self, xy) -> np.ndarray:
        """Depth at points (N, 2) of the reach's CRS; nan off the raster or on a nodata cell."""
        xy = np.atleast_2d(np.asarray(xy, float))
        if not len(xy):
            return np.empty(0)
        x, y = self._to_raster.transform(xy[:, 0], xy[:, 1])
        col, row = self.fractional_cells(np.column_stack([x, y]))
        rows, cols = self.depth.shape
        r, c = np.rint(row).astype(int), np.rint(col).astype(int)
        inside = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
        on_data = np.zeros(len(xy), bool)
        on_data[inside] = np.isfinite(self.depth[r[inside], c[inside]])
        value = ndimage.map_coordinates(self._filled, [np.clip(row, 0, rows - 1), np.clip(col, 0, cols - 1)],
                                        order=1, mode="nearest")
        return np.where(on_data, value, np.nan)

    def deep_water(self, min_depth: float):
        """Cells at least `min_depth` deep, as polygons in the reach's CRS."""
        from ..geo.river import mask_to_polygons

        deep = (np.nan_to_num(self.depth, nan=-1.0) >= min_depth).astype(np.uint8)
        geom = mask_to_polygons(deep, self.transform)
        fwd = self._to_river
        return shapely.make_valid(shapely.transform(geom, lambda p: np.column_stack(fwd.transform(p[:, 0], p[:, 1]))))


def read_depth_raster(path: str, channel) -> DepthRaster:
    """A DepthRaster over the channel's reach; one-line errors for a file that cannot serve."""
    import rasterio

    if not os.path.exists(path):
        raise RiverCoverError(f"depth raster not found: {path!r}; give a GeoTIFF of depths in metres")
    try:
        with rasterio.open(path) as ds:
            if ds.crs is None:
                raise RiverCoverError(f"depth raster {path!r} has no CRS; assign one (gdal_edit.py -a_srs ...)")
            band = ds.read(1, masked=True).astype(float)
            transform, crs_wkt = ds.transform, ds.crs.to_wkt()
    except rasterio.errors.RasterioIOError as exc:
        raise RiverCoverError(f"cannot read depth raster {path!r}: {exc}") from None
    depth = np.ma.filled(band, np.nan)
    depth[~np.isfinite(depth)] = np.nan
    raster = DepthRaster(depth=depth, transform=transform, crs_wkt=crs_wkt, river_epsg=channel.river.epsg,
                         source=path)
    on_reach = np.isfinite(raster.at(channel.xy))
    if not on_reach.any():
        lon, lat = channel.river.to_lonlat(np.asarray(channel.xy[len(channel.xy) // 2]))
        raise RiverCoverError(f"depth raster {path!r} does not overlap the reach (the reach is near lon "
                              f"{lon:.5f}, lat {lat:.5f}); give a depth raster of this river")
    return raster


def section_depths(channel, raster: DepthRaster, samples: int = 65) -> tuple[np.ndarray, np.ndarray]:
    """(t, depth): `samples` fractions t from the right bank (0) to the left (1), and the depth (N, samples)
    there at every station (nan where the raster has none)."""
    t = np.linspace(0.0, 1.0, samples)
    right, left = channel.right_points, channel.left_points
    pts = right[:, None, :] + (left - right)[:, None, :] * t[None, :, None]
    return t, raster.at(pts.reshape(-1, 2)).reshape(len(right), samples)
