"""The water level of a tidal river moves the depths: lanes for the low water, tidal shallows for the high.

A depth raster's depths are below a datum, and the tide series' `level_m` is the water level on that datum
(chart datum: level 0), so the depth at time t is depth + level(t). Up the reach the level travels with the
stream (tide.TidalCurrent: the same celerity c and decay): level(s, t) = m + gain(s) (level(t - lag(s)) - m),
m the series' mean level, so the range shrinks up the reach and the mean stays.

In one sentence: the multibeam lanes and --min-depth are planned at the lowest level the reach sees from the
survey's first possible start to the series' end (safe: the swaths only widen as the water rises), and water
deep enough only at higher levels (the tidal shallows: depth + low < min_depth <= depth + high, `high` the
high water every point of the reach reaches) is surveyed by a tour of its own, and the simulator in time
refuses a start that drives a survey line over water shallower than --min-depth at that moment.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, fields, replace

import numpy as np
import shapely

from ..errors import RiverCoverError
from .tide import TidalCurrent, iso

LEVEL_STEP = 600.0  # s between the times the reach's low and high water are looked for
DEPTH_TOLERANCE = 0.01  # m: a line this much shallower than --min-depth is not a fault (the raster's rounding)


@dataclass(frozen=True)
class LevelSpan:
    """The levels the survey is planned for (m on the raster's datum), over [first, last]."""

    low: float  # the lowest level anywhere on the reach
    high: float  # the high water every point of the reach reaches (the lowest of the points' highest levels),
    # or (held_level) the level every point holds through a high water as long as the shallows' tour
    first: float
    last: float

    def facts(self) -> dict:
        return {"lanes_level_m": round(self.low, 3), "shallows_level_m": round(self.high, 3),
                "levels_from": iso(self.first), "levels_to": iso(self.last)}


def has_level(current) -> bool:
    return getattr(getattr(current, "stream", None), "level", None) is not None


def level_at(current: TidalCurrent, lag: np.ndarray, gain: np.ndarray, t) -> np.ndarray:
    """The level (m) at points with the stream's `lag` and `gain`, at times t (broadcast against them)."""
    series = current.stream
    mean = float(np.mean(series.level))
    return mean + gain * (series.level_at(np.asarray(t, float) - lag) - mean)


def level_span(current: TidalCurrent, channel, first: float, last: float) -> LevelSpan:
    """The lowest and the reach-wide high level from `first` to `last`, every LEVEL_STEP and at the series'
    samples, at the channel's stations."""
    lag, gain = current.lag_and_gain(channel.xy)
    series = current.stream
    grid = np.arange(first, last + 1e-6, LEVEL_STEP)
    times = np.union1d(grid, series.time[(series.time >= first) & (series.time <= last)])
    levels = level_at(current, lag[:, None], gain[:, None], times[None, :])
    return LevelSpan(low=float(levels.min()), high=float(levels.max(axis=1).min()), first=float(first),
                     last=float(last))


def held_level(current: TidalCurrent, channel, span: LevelSpan, duration: float) -> float:
    """The highest level the whole reach holds for `duration` seconds within the span: the lowest level over the
    stations at each time, its lowest over `duration` from each time, and the highest of those."""
    from scipy.ndimage import minimum_filter1d

    lag, gain = current.lag_and_gain(channel.xy)
    times = np.arange(span.first, span.last + 1e-6, LEVEL_STEP)
    reach_low = level_at(current, lag[:, None], gain[:, None], times[None, :]).min(axis=0)
    width = int(np.ceil(max(duration, 0.0) / LEVEL_STEP)) + 1
    if width >= len(times):
        return float(reach_low.min())
    held = minimum_filter1d(reach_low, width, origin=-(width // 2), mode="nearest")[: len(times) - width + 1]
    return float(held.max())


def survey_level_span(current: TidalCurrent, channel) -> LevelSpan:
    """The span of --start-time or --start-window's first start to the series' end."""
    first = current.window[0] if current.window is not None else current.start
    if current.stream.last <= first:
        raise RiverCoverError(f"the tide series ends at {iso(current.stream.last)}, before the survey starts "
                              f"({iso(first)}); give a series that runs through the survey")
    return level_span(current, channel, first, current.stream.last)


def raised(raster, level: float):
    """The depth raster with every depth `level` m more (a DepthRaster of its own)."""
    return replace(raster, depth=raster.depth + float(level))


def tidal_shallows(raster, water, min_depth: float, span: LevelSpan):
    """The reach's water at least `min_depth` deep at the high level but not at the low one (cells, like
    DepthRaster.deep_water), as polygons in the reach's CRS."""
    cell = min(abs(raster.transform.a), abs(raster.transform.e))
    band = np.nan_to_num(raster.depth, nan=-np.inf)
    only_high = ((band + span.high >= min_depth) & (band + span.low < min_depth)).astype(np.uint8)
    from ..geo.river import mask_to_polygons

    geom = mask_to_polygons(only_high, raster.transform)
    fwd = raster._to_river
    geom = shapely.make_valid(shapely.transform(geom, lambda p: np.column_stack(fwd.transform(p[:, 0], p[:, 1]))))
    return shapely.intersection(geom, water).simplify(0.5 * cell)


# ---------------------------------------------------------------- the tide that knows the bed


@dataclass(frozen=True, eq=False)
class Floor:
    """What the simulator in time checks the survey lines against: the bed (datum depths), --min-depth and
    the levels the plan was made for."""

    raster: object  # sensors.DepthRaster, depths below the level's datum
    min_depth: float
    span: LevelSpan
    shallows_m2: float = 0.0  # the tidal shallows' area, surveyed by a tour of their own
    passes: frozenset | None = None  # the tour's passes: the lines planned for more water than the low level's

    def checked_legs(self, plan) -> np.ndarray:
        """(legs,) the survey legs the level is checked on: the tidal shallows' passes (every survey leg without
        them). The lanes were laid for the low level, where a lane's smoothed path runs over shallower cells
        it does so at any level, as it does without a tide."""
        from .plan import SURVEY

        return np.array([one.kind == SURVEY and (self.passes is None or one.pass_id in self.passes)
                         for one in plan.legs], bool)

    def prepared(self, current, points: np.ndarray, checked: np.ndarray) -> "PreparedFloor | None":
        """At the sub-segments' midpoints `points` (S, 2), those of survey lines (`checked`) that are shallower
        than --min-depth at the low level: the ones a level can fault. None when there are none."""
        depth = np.full(len(points), np.nan)
        if checked.any():
            depth[checked] = self.raster.cell_depth(points[checked])
        at_risk = np.flatnonzero(checked & np.isfinite(depth) & (depth + self.span.low < self.min_depth))
        if not len(at_risk):
            return None
        lag, gain = current.lag_and_gain(points[at_risk])
        return PreparedFloor(index=at_risk, depth=depth[at_risk], lag=lag, gain=gain, current=current,
                             min_depth=self.min_depth)


@dataclass(frozen=True, eq=False)
class PreparedFloor:
    """The sub-segments (index into the route's) a level can leave too shallow, with their datum depths."""

    index: np.ndarray
    depth: np.ndarray
    lag: np.ndarray
    gain: np.ndarray
    current: object
    min_depth: float

    def water(self, mid: np.ndarray) -> np.ndarray:
        """(K, R) metres of water under those sub-segments when the boat is half way along them (mid: (K, S))."""
        return self.depth + level_at(self.current, self.lag, self.gain, mid[:, self.index])

    def too_shallow(self, mid: np.ndarray) -> np.ndarray:
        """(K,) the starts that drive a survey line over water shallower than --min-depth."""
        return (self.water(mid) < self.min_depth - DEPTH_TOLERANCE).any(axis=1)

    def report(self, mid: np.ndarray, legs: np.ndarray, plan) -> dict:
        """When the tidal shallows (these sub-segments) are driven from one start (mid: (S,)) and the water then."""
        mid = np.atleast_2d(mid)
        water = self.water(mid)[0]
        when = mid[0, self.index]
        level = water - self.depth
        short = water < self.min_depth - DEPTH_TOLERANCE
        out = {"sub_segments": int(len(self.index)), "driven_from": iso(when.min()), "driven_to": iso(when.max()),
               "level_m": [round(float(level.min()), 3), round(float(level.max()), 3)],
               "least_water_m": round(float(water.min()), 3), "too_shallow_legs": []}
        if short.any():
            for k in np.unique(legs[self.index[short]]):
                mine = short & (legs[self.index] == k)
                out["too_shallow_legs"].append({"seq": int(k), "pass_id": plan.legs[k].pass_id,
                                                "at": iso(when[mine].min()),
                                                "water_m": round(float(water[mine].min()), 3)})
        return out


@dataclass(frozen=True, eq=False)
class LevelledTide(TidalCurrent):
    """A TidalCurrent whose level moves the depths: Route.of (objectives/timed.py) checks the survey lines
    against `floor` at the moment they are driven."""

    floor: Floor | None = None

    @classmethod
    def of(cls, current: TidalCurrent, floor: Floor) -> "LevelledTide":
        own = len(getattr(current.river, "warnings", ()))
        values = {f.name: getattr(current, f.name) for f in fields(current) if f.init and f.name != "floor"}
        values["warnings"] = tuple(current.warnings[own:])  # __post_init__ adds the river's again
        made = cls(**values, floor=floor)
        for name in ("start", "window"):
            object.__setattr__(made, name, getattr(current, name))
        return made

    def describe(self) -> dict:
        out = super().describe()
        out["tide"]["level"] = {**self.floor.span.facts(), "min_depth_m": self.floor.min_depth,
                                "tidal_shallows_m2": round(self.floor.shallows_m2, 1),
                                "depth_raster": os.path.basename(self.floor.raster.source)}
        return out
