"""Multibeam coverage of a driven track under a true depth field, and the ideal line length.

The swath of a boat at depth d is 2 d tan(angle / 2) wide across its track (flat bed, sensors.py): a
disc of that diameter about every point of the track, a metre apart, sweeps the same strip. The
water counted is the reach's water at least `min_depth` deep, by the raster's cells.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from ..model.sensors import lane_spacing, swath_width

TRACK_STEP = 1.0  # m between the track points whose swaths are swept


@dataclass(frozen=True)
class SwathCoverage:
    coverage: float  # share of the deep cells whose centre lies under the swath
    ideal_length_m: float  # sum of cell area / (swath at the cell's depth x (1 - overlap))
    deep_area_m2: float

    def as_dict(self) -> dict:
        return {"depth_coverage": round(self.coverage, 4), "ideal_line_length_m": round(self.ideal_length_m, 1),
                "deep_area_m2": round(self.deep_area_m2, 1)}


def swath_of_track(path_xy: np.ndarray, raster, angle_deg: float, step: float = TRACK_STEP):
    """The area seen along the track: discs of the local swath width about points `step` apart."""
    line = shapely.LineString(np.asarray(path_xy, float))
    at = np.arange(0.0, line.length + step, step)
    pts = shapely.line_interpolate_point(line, np.minimum(at, line.length))
    xy = shapely.get_coordinates(pts)
    half = 0.5 * swath_width(np.nan_to_num(raster.at(xy), nan=0.0), angle_deg)
    seen = half > 0.05
    return shapely.union_all(shapely.buffer(pts[seen], half[seen], quad_segs=4))


def deep_cells(raster, water, min_depth: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(centres (N, 2) in the reach CRS, depths (N,), cell area m^2) of the raster's cells in the water at
    least `min_depth` deep."""
    rows, cols = np.nonzero(np.nan_to_num(raster.depth, nan=-1.0) >= min_depth)
    x, y = raster.transform * (cols + 0.5, rows + 0.5)
    xy = np.column_stack(raster._to_river.transform(np.asarray(x, float), np.asarray(y, float)))
    inside = shapely.contains_xy(water, xy[:, 0], xy[:, 1])
    # cell area in the reach CRS: the raster cell's corners carried over
    corners = np.array([[0, 0], [1, 0], [1, 1]], float)
    cx, cy = raster.transform * (corners[:, 0], corners[:, 1])
    c = np.column_stack(raster._to_river.transform(np.asarray(cx, float), np.asarray(cy, float)))
    area = abs(float(np.cross(c[1] - c[0], c[2] - c[1])))
    return xy[inside], raster.depth[rows, cols][inside], area


def swath_coverage(path_xy: np.ndarray, raster, water, angle_deg: float, overlap_share: float,
                   min_depth: float) -> SwathCoverage:
    """Coverage of the deep water by the track's swath, and the ideal line length to cover it."""
    xy, depth, area = deep_cells(raster, water, min_depth)
    if not len(xy):
        return SwathCoverage(0.0, 0.0, 0.0)
    swath = swath_of_track(path_xy, raster, angle_deg)
    shapely.prepare(swath)
    covered = shapely.contains_xy(swath, xy[:, 0], xy[:, 1])
    ideal = float(np.sum(area / lane_spacing(depth, angle_deg, overlap_share)))
    return SwathCoverage(float(covered.mean()), ideal, float(len(xy) * area))


def depth_swath(raster, angle_deg: float, step: float = TRACK_STEP):
    """The multibeam swath at the local depth as a holidays.SwathModel: half of 2 d tan(angle / 2) about every
    point of a line (none where the raster has no depth)."""
    from .holidays import SwathModel

    def half_width(xy: np.ndarray) -> np.ndarray:
        return 0.5 * swath_width(np.nan_to_num(raster.at(xy), nan=0.0), angle_deg)

    return SwathModel(half_width=half_width, step=step, name=f"the {angle_deg:g} deg swath at the local depth")
