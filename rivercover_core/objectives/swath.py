"""Multibeam coverage of a driven track under a depth field, the ideal line length, and the summary's
coverage fields (plan_coverage: a plan's water under its own swath model).

The swath of a boat at depth d is 2 d tan(angle / 2) wide across its track (flat bed, sensors.py): each
metre of the track is buffered by half the swath at its depth. swath_coverage counts the raster's cells
of the reach's water at least `min_depth` deep under it (a true depth field: the benchmark's measure).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import shapely

from ..coverage.passes import reach_coverage
from ..errors import RiverCoverError
from ..model.sensors import lane_spacing, read_depth_raster, swath_width

TRACK_STEP = 1.0  # m: the track is cut into pieces this long, each swept by the swath at its middle's depth
WIDTH_CLASS = 0.02  # the pieces' half swaths are rounded down to classes this share apart (one buffer a class)
SEES = 0.05  # m: a half swath narrower than this (no depth, a few cm) sees nothing; the smallest class


@dataclass(frozen=True)
class SwathCoverage:
    coverage: float  # share of the deep cells whose centre lies under the swath
    ideal_length_m: float  # sum of cell area / (swath at the cell's depth x (1 - overlap))
    deep_area_m2: float

    def as_dict(self) -> dict:
        return {"depth_coverage": round(self.coverage, 4), "ideal_line_length_m": round(self.ideal_length_m, 1),
                "deep_area_m2": round(self.deep_area_m2, 1)}


@dataclass(frozen=True)
class SwathModel:
    """The swath of a line at its own place: half_width(points (N, 2)) -> (N,) metres (0 where none),
    sampled every `step` metres along each line."""

    half_width: Callable[[np.ndarray], np.ndarray]
    step: float = TRACK_STEP
    name: str = "swath at the local depth"


def depth_swath(raster, angle_deg: float, step: float = TRACK_STEP) -> SwathModel:
    """The multibeam swath at the local depth: half of 2 d tan(angle / 2) about every point of a line (none
    where the raster has no depth)."""
    def half_width(xy: np.ndarray) -> np.ndarray:
        return 0.5 * swath_width(np.nan_to_num(raster.at(xy), nan=0.0), angle_deg)

    return SwathModel(half_width=half_width, step=step, name=f"the {angle_deg:g} deg swath at the local depth")


def swath_of_track(path_xy: np.ndarray, model: SwathModel):
    """The area seen along the track: each `step` m piece of it buffered by the model's half swath at its
    middle, rounded down to WIDTH_CLASS classes so that each class is one buffer of the runs of its pieces (a
    disc a metre for 38 km of the Congaree took 9 s; this, a few tenths, at most 2% of the swath narrower)."""
    step = model.step
    path = np.asarray(path_xy, float)
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path, axis=0).T))]
    at = np.linspace(0.0, along[-1], max(1, int(np.ceil(along[-1] / step))) + 1)
    xy = np.column_stack([np.interp(at, along, path[:, 0]), np.interp(at, along, path[:, 1])])
    half = np.asarray(model.half_width(0.5 * (xy[1:] + xy[:-1])), float)
    seen = half > SEES
    if not seen.any():
        return shapely.Polygon()
    grade = np.where(seen, np.floor(np.log(np.maximum(half, SEES) / SEES) / np.log1p(WIDTH_CLASS)), -1).astype(np.int64)
    cut = np.flatnonzero(np.diff(grade)) + 1  # runs of pieces of one class: one line each
    starts, ends = np.r_[0, cut], np.r_[cut, len(grade)]
    keep = grade[starts] >= 0
    starts, ends, classes = starts[keep], ends[keep], grade[starts[keep]]
    runs = [xy[a:b + 1] for a, b in zip(starts, ends)]
    lines = shapely.linestrings(np.concatenate(runs), indices=np.repeat(np.arange(len(runs)), [len(r) for r in runs]))
    lines = shapely.simplify(lines, 0.01 * step)  # the metre points of a straight run add nothing to its buffer
    swept = [shapely.buffer(shapely.multilinestrings(lines[classes == c]), SEES * (1 + WIDTH_CLASS) ** c, quad_segs=4)
             for c in np.unique(classes)]
    swath = shapely.union_all(swept)
    return swath if shapely.is_valid(swath) else shapely.make_valid(swath)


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
    swath = swath_of_track(path_xy, depth_swath(raster, angle_deg))
    shapely.prepare(swath)
    covered = shapely.contains_xy(swath, xy[:, 0], xy[:, 1])
    ideal = float(np.sum(area / lane_spacing(depth, angle_deg, overlap_share)))
    return SwathCoverage(float(covered.mean()), ideal, float(len(xy) * area))


def plan_coverage(plan, channel) -> tuple[dict, list[str]]:
    """The summary's coverage fields (plan, simulate, QGIS COVERAGE), and warnings:
    - coverage: the share of the reach's water inside the plan's own swath model: the route buffered by
      spacing / 2 for a constant spacing; for a depth layout (depth-adaptive multibeam lanes) the swath at
      the local depth along the route (swath_of_track, from the depth raster the lanes were laid by).
    - deep_water_coverage, with a depth layout only: the share of the reach's water at least --min-depth
      deep (the reach less the plan's shallow water) inside that swath.
    Before, a depth layout's coverage buffered the route by half its reference spacing (the lanes' spacing
    at the 10th-percentile depth), narrower than the swath over most of the water: the Congaree's deep
    water was 99.5% covered while its `coverage` said 0.574. Without the plan's depth raster (moved) both
    are None, with a warning."""
    path, design = plan.path, plan.design
    if design.depth_raster is None:
        return {"coverage": round(reach_coverage(path, channel.water, plan.spacing), 4) if len(path) > 1 else 0.0}, []
    try:
        raster = read_depth_raster(design.depth_raster, channel)
    except RiverCoverError as exc:
        return {"coverage": None, "deep_water_coverage": None}, [f"coverage not measured: {exc}"]
    water = channel.water
    deep = water if plan.shallow is None else shapely.difference(water, plan.shallow)
    if len(path) < 2:
        return {"coverage": 0.0, "deep_water_coverage": 0.0}, []
    swath = swath_of_track(path, depth_swath(raster, design.swath_angle_deg))
    shares = [float(shapely.intersection(area, swath).area / area.area) if area.area > 0 else 0.0 for area in (water, deep)]
    return {"coverage": round(shares[0], 4), "deep_water_coverage": round(shares[1], 4)}, []
