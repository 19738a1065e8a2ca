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

    def cell_depth(self, xy: np.ndarray) -> np.ndarray:
        """The depth of the raster cell each point is in (nan off it): the cells `plan` and `qa` decide deep
        enough water by (deep_water), not a value interpolated toward a shallower neighbour."""
        x, y = self._to_raster.transform(xy[:, 0], xy[:, 1])
        col, row = self.fractional_cells(np.column_stack([x, y]))
        r, c = np.rint(row).astype(np.int64), np.rint(col).astype(np.int64)
        rows, cols = self.depth.shape
        inside = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
        out = np.full(len(xy), np.nan)
        out[inside] = self.depth[r[inside], c[inside]]
        return out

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


# ---------------------------------------------------------------- the spacing choice and the depth layout
# The spacing is chosen here, once (survey_spacing: --spacing, or the sensor's rule at one depth, or at the
# local depth of every section: a SpacingChoice); coverage/lanes.py takes the deviation and the clearance
# from it. Depth-adaptive lane placement: lanes across each cross-section a local swath apart.
#
# Across the section at station s, from the right bank (t = 0) to the left (t = 1), the lane coordinate
#     u(s, t) = integral of width(s) / spacing(depth(s, t')) dt'   (lanes; 0 where the water is shallower
#                                                                   than the minimum depth)
# counts how many lanes the water up to t needs, spacing(d) being the distance between multibeam lanes
# whose swaths overlap by the overlap at depth d. Lanes at equal steps of u are closer where the water
# is shallow and further apart over the thalweg, and u(s, 1) = U(s) is the number of lanes the section
# needs. A planner's lane at fraction f (strip centres (j + 0.5) / k) lies at u = f U(s); its pass
# counts come from the lane width U(s) x the reference spacing, so they change along the river where
# the depth asks for it. Between two lanes one lane unit apart on a linearly sloping bed the gap is the
# logarithmic mean of the two spacings, never more than their arithmetic mean: the swaths meet.

QUANTILES = 129  # lane fractions tabulated per station


@dataclass(frozen=True, eq=False)
class DepthLayout:
    """The lane fraction -> bank fraction map of every station, and the lanes each section needs."""

    s: np.ndarray  # (N,) stations
    table: np.ndarray  # (N, QUANTILES): bank fraction t of lane fraction q / (QUANTILES - 1)
    lanes: np.ndarray  # (N,) U(s), lanes the section needs
    reference_spacing: float  # metres per lane unit in `lane_width`
    deep_water: object = None  # water at least the minimum depth (polygons, reach CRS)

    @property
    def lane_width(self) -> np.ndarray:
        """What the pass counts read as a width: lanes needed x the reference spacing."""
        return self.lanes * self.reference_spacing

    def bank_fraction(self, s, lane_fraction) -> np.ndarray:
        """Fraction of the width from the right bank of the lane at `lane_fraction` (0..1) at chainage s."""
        s = np.asarray(s, float)
        row = np.interp(s, self.s, np.arange(len(self.s), dtype=float))
        col = np.clip(np.asarray(lane_fraction, float), 0.0, 1.0) * (QUANTILES - 1)
        return ndimage.map_coordinates(self.table, [row.ravel(), np.broadcast_to(col, s.shape).ravel()],
                                       order=1, mode="nearest").reshape(s.shape)


def lane_density(width: np.ndarray, depth: np.ndarray, options: SensorOptions) -> np.ndarray:
    """(N, M) lanes per unit bank fraction: width / lane spacing where deep enough, else 0."""
    deep = np.nan_to_num(depth, nan=0.0)
    spacing = lane_spacing(np.maximum(deep, options.min_depth), options.swath_angle, options.overlap_share)
    return np.where(deep >= options.min_depth, width[:, None] / spacing, 0.0)


def depth_layout(channel, t: np.ndarray, depth: np.ndarray, options: SensorOptions, reference_spacing: float,
                 deep_water=None) -> DepthLayout:
    """The DepthLayout of a channel from its section depths (t, depth: sensors.section_depths), smoothed
    along the river over half a median width so that lanes follow the bed's shape, not its cells."""
    density = lane_density(channel.width, depth, options)
    density = ndimage.gaussian_filter1d(density, max(1.0, 0.5 * channel.median_width / channel.ds), axis=0,
                                        mode="nearest")
    steps = 0.5 * (density[:, 1:] + density[:, :-1]) * np.diff(t)[None, :]
    u = np.concatenate([np.zeros((len(density), 1)), np.cumsum(steps, axis=1)], axis=1)
    lanes = u[:, -1]
    return DepthLayout(s=channel.s, table=invert_rows(u, t), lanes=lanes, reference_spacing=float(reference_spacing),
                       deep_water=deep_water)


def invert_rows(u: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Per row, t at equal steps of u / u[-1] (linear between samples; a flat stretch, water too shallow
    for a lane, is passed at its deep end) in one searchsorted over all rows."""
    n, m = u.shape
    total = np.where(u[:, -1] > 0, u[:, -1], 1.0)
    # strictly rising rows: a flat stretch gets a tiny slope, rows offset so all rows form one sorted array
    norm = u / total[:, None] + np.arange(m)[None, :] * 1e-9
    norm = np.where(u[:, -1:] > 0, norm, np.linspace(0, 1, m)[None, :])
    flat = (norm + 2.0 * np.arange(n)[:, None]).ravel()
    q = np.linspace(0.0, 1.0, QUANTILES)
    target = (q[None, :] + 2.0 * np.arange(n)[:, None]).ravel()
    hi = np.clip(np.searchsorted(flat, target), 1, n * m - 1)
    lo = hi - 1
    row_start = np.repeat(np.arange(n) * m, QUANTILES)
    lo, hi = np.maximum(lo, row_start), np.maximum(hi, row_start + 1)
    hi = np.minimum(hi, row_start + m - 1)
    lo = np.minimum(lo, hi - 1)
    tt = np.tile(t, n)
    w = np.clip((target - flat[lo]) / np.maximum(flat[hi] - flat[lo], 1e-15), 0.0, 1.0)
    return (tt[lo] + w * (tt[hi] - tt[lo])).reshape(n, QUANTILES)


@dataclass(frozen=True, eq=False)
class SpacingChoice:
    """The line spacing of a plan and the rule that set it; with a depth layout, the lanes' placement."""

    spacing: float  # metres; with a layout, the lane spacing at the 10th-percentile depth of the deep water
    rule: str
    layout: DepthLayout | None = None
    shallow: object = None  # reach water too shallow to plan (polygons), with a layout
    swath_at_min_depth: float | None = None  # lane spacing at the minimum depth, with a layout
    min_depth: float | None = None  # metres, with a layout
    swath_angle: float | None = None  # degrees, with a layout: the swath at the local depth is the plan's swath model
    depth_raster: str | None = None  # the depth raster the layout was made from (absolute path), with a layout
    notes: tuple[str, ...] = ()  # warnings about the depth data

    @property
    def narrowest_swath(self) -> float:
        """The narrowest swath the plan lays lines for: the spacing, or with a layout the lane spacing at
        the minimum depth (lanes there are that close). The waypoint deviation and the default clearance
        are set from it, so that both hold where the lanes are closest."""
        return self.swath_at_min_depth if self.swath_at_min_depth is not None else self.spacing

    @property
    def half_swath(self) -> float:
        """How far a lane's swath reaches across, at its narrowest: what the default clearance may not exceed."""
        return 0.5 * self.narrowest_swath


def survey_spacing(channel, spacing: float | None, sensor: SensorOptions | None) -> SpacingChoice:
    """The spacing from exactly one source: --spacing, or a sensor with a standard or swath and a depth."""
    from .segments import check_spacing

    given_sensor = sensor is not None and sensor.sensor is not None
    if (spacing is None) == (not given_sensor):
        raise RiverCoverError("give the line spacing one way: --spacing M, or --sensor singlebeam|multibeam with "
                              "its options" + (", not both" if given_sensor else ""))
    if spacing is not None:
        check_spacing(spacing)
        return SpacingChoice(float(spacing), f"given: --spacing {float(spacing):g} m")
    sensor.check()
    if sensor.depth_raster is None:
        value, rule = constant_spacing(sensor, sensor.depth)
        return SpacingChoice(value, rule)
    raster = read_depth_raster(sensor.depth_raster, channel)
    t, depth = section_depths(channel, raster)
    if not sensor.adaptive:
        value, rule = constant_spacing(sensor, float(np.nanmean(depth)))
        return SpacingChoice(value, rule + f" (mean of {os.path.basename(sensor.depth_raster)} over the reach)")
    return adaptive_spacing(channel, raster, t, depth, sensor)


def adaptive_spacing(channel, raster, t, depth, sensor: SensorOptions) -> SpacingChoice:
    deep_depths = depth[np.nan_to_num(depth, nan=0.0) >= sensor.min_depth]
    if not len(deep_depths):
        raise RiverCoverError(f"no water of the reach is {sensor.min_depth:g} m deep or more in "
                              f"{sensor.depth_raster!r}; lower --min-depth or check the raster's units (metres)")
    cell = min(abs(raster.transform.a), abs(raster.transform.e))
    deep = raster.deep_water(sensor.min_depth)
    deep = shapely.intersection(deep, channel.water.buffer(cell)).simplify(0.5 * cell)
    reference = float(lane_spacing(np.percentile(deep_depths, 10), sensor.swath_angle, sensor.overlap_share))
    at_min = float(lane_spacing(sensor.min_depth, sensor.swath_angle, sensor.overlap_share))
    d95 = float(np.percentile(deep_depths, 95))
    layout = depth_layout(channel, t, depth, sensor, reference, deep_water=deep)
    rule = (f"multibeam {sensor.swath_angle:g} deg, {sensor.overlap_words}, depth-adaptive lanes from "
            f"{os.path.basename(sensor.depth_raster)}: 2 d tan(angle/2) x (1 - overlap) at the local depth "
            f"(flat bed), {at_min:.1f} m at {sensor.min_depth:g} m to {float(lane_spacing(d95, sensor.swath_angle, sensor.overlap_share)):.1f} m "
            f"at {d95:.1f} m; {reference:.1f} m at the 10th-percentile depth; water under {sensor.min_depth:g} m not planned")
    return SpacingChoice(reference, rule, layout=layout, shallow=shapely.difference(channel.water, deep),
                         swath_at_min_depth=at_min, min_depth=sensor.min_depth, swath_angle=sensor.swath_angle,
                         depth_raster=os.path.abspath(sensor.depth_raster),
                         notes=missing_depth_notes(t, depth, sensor.depth_raster))


def missing_depth_notes(t: np.ndarray, depth: np.ndarray, source: str) -> tuple[str, ...]:
    """A warning when the raster has no depth for part of the reach's water (its inner 80% across)."""
    inner = depth[:, (t > 0.1) & (t < 0.9)]
    share = float(np.isnan(inner).mean())
    if share < 0.01:
        return ()
    return (f"the depth raster {os.path.basename(source)} has no depth for {100 * share:.0f}% of the reach's water; "
            f"that water is treated as too shallow and not planned",)
