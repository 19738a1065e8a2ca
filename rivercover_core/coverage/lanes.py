"""Depth-adaptive lane placement: lanes across each cross-section a local swath apart.

Across the section at station s, from the right bank (t = 0) to the left (t = 1), the lane coordinate
    u(s, t) = integral of width(s) / spacing(depth(s, t')) dt'   (lanes; 0 where the water is shallower
                                                                  than the minimum depth)
counts how many lanes the water up to t needs, spacing(d) being the distance between multibeam lanes
whose swaths overlap by the overlap at depth d. Lanes at equal steps of u are closer where the water
is shallow and further apart over the thalweg, and u(s, 1) = U(s) is the number of lanes the section
needs. A planner's lane at fraction f (strip centres (j + 0.5) / k) lies at u = f U(s); its pass
counts come from the lane width U(s) x the reference spacing, so they change along the river where
the depth asks for it. Between two lanes one lane unit apart on a linearly sloping bed the gap is the
logarithmic mean of the two spacings, never more than their arithmetic mean: the swaths meet.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import shapely
from scipy import ndimage

from ..errors import RiverCoverError
from ..model.sensors import SensorOptions, lane_spacing, section_depths
from ..options import DEFAULT_CLEARANCE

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


# ---------------------------------------------------------------- spacing, clearance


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
    from ..model.segments import check_spacing
    from ..model.sensors import constant_spacing, read_depth_raster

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


DEVIATION_SHARE = 0.1  # the waypoint deviation is at most this share of the narrowest swath


def plan_deviation(choice: SpacingChoice, max_deviation: float) -> float:
    """The waypoint thinning's deviation: --max-deviation, but at most a tenth of the narrowest swath (a
    deviation large beside the lanes' spacing would open gaps between their swaths). Of the narrowest, not
    of the reference spacing: at --min-depth 1 the depth-adaptive Congaree lanes are 3.1 m apart while the
    reference is 7.1 m, and a 0.71 m deviation came out larger than the default clearance (0.14 m)."""
    return float(min(float(max_deviation), DEVIATION_SHARE * choice.narrowest_swath))


def default_clearance(choice: SpacingChoice, max_deviation: float, ceiling: float = DEFAULT_CLEARANCE) -> float:
    """The clearance when none is given: 5 m, but never more than half the narrowest swath less twice
    the waypoint thinning's deviation, so that the swath of the lane nearest a bank still reaches it.
    Twice: a lane that comes closer than the clearance to a bank is moved out to the clearance plus one
    deviation (lines.off_banks, so that the thinned line keeps the clearance), and thinning may then
    move it one deviation further off; with one deviation only, the swath's edge just touched the
    nearest point of the bank and every pixel step and notch of a raster mask beyond it went unsurveyed
    (a 23 m river at 9.2 m spacing: 95.1% covered, 99.8% now). With the deviation of plan_deviation (at
    most a tenth of that swath) the clearance is at least 0.3 swath (or 5 m), more than the deviation, so
    the clearance less the deviation that joined lines keep is never negative."""
    return float(max(0.0, min(ceiling, choice.half_swath - 2.0 * max_deviation)))


def bank_strips(geometry, half_swath: float) -> float:
    """Area (m^2) of the surveyable water (deep enough, with a layout) that no swath reaches because the
    clearance keeps the lanes more than half a swath off the banks; 0 when the clearance does not."""
    if geometry.clearance <= half_swath + 1e-9:
        return 0.0
    target = geometry.channel.water
    if geometry.layout is not None and geometry.layout.deep_water is not None:
        target = shapely.intersection(target, geometry.layout.deep_water)
    reached = shapely.buffer(geometry.safe, half_swath, quad_segs=4)
    return float(shapely.difference(target, reached).area)
