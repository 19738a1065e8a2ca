"""Tidal shallows: the lanes planned for the low water, and the water deep enough only at higher levels
surveyed by a tour of its own (model/tide_level.py says what the levels are).

With a depth raster (multibeam, depth-adaptive lanes) and a tide series with `level_m`, the depth-adaptive
lanes are laid on the raster raised by the low level. The tidal shallows are the water --min-depth deep at
the highest level the whole reach holds for as long as surveying them takes (TOUR_MARGIN x their tour's time
under the river's current, + TOUR_EXTRA_S), not at the low level. Their tour: lines along the river at
constant offsets, the lane spacing at --min-depth apart (the least water they are driven in), kept where they
are over a shallow (and the clearance off the banks), from the end of the main plan back to the launch; with
--start-window before the main plan or after it, whichever is quicker at its best start in the window. The start
choice (objectives/timed.py) refuses a start that drives a shallow line while the water there is under
--min-depth, so the tour falls in the high water.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, replace

import numpy as np
import shapely

from ...errors import RiverCoverError
from ...model.plan import SURVEY, TRANSIT
from ...model.tide_level import (DEPTH_TOLERANCE, Floor, LevelledTide, LevelSpan, has_level, held_level, raised,
                                 survey_level_span, tidal_shallows)

TOUR_MARGIN, TOUR_EXTRA_S = 1.5, 600.0  # the high water a tour needs: half as long again as its time, and 10 min
LEVEL_GRID = 0.05  # m between the levels tried for the tidal shallows
TURN_SHARE = 1.25  # a first guess of a tour's time: its lines at the vehicle's speed, a quarter more for turns
SAMPLE = 1.0  # m between the points a shallow line is checked at
MIN_RUN = 2.0  # m: a shorter run of deep enough water along a shallow line is driven as a transit


@dataclass(frozen=True, eq=False)
class LevelledDesign:
    """What the level did to the survey design: the spacing choice at the low level and the tidal shallows."""

    choice: object  # sensors.SpacingChoice at the low level; its `shallow`: water not planned at any level
    span: LevelSpan  # low: the lanes' level; high: the shallows' level
    raster: object  # the depth raster on its datum
    shallows: object  # polygons: the tidal shallows
    current: LevelledTide
    spacing: float  # m between the shallows' lines


def shallows_of(raster, water, min_depth: float, span: LevelSpan, min_area: float):
    """The tidal shallows at span's levels, the parts under `min_area` left out."""
    shallows = tidal_shallows(raster, water, min_depth, span)
    return shapely.union_all([g for g in shapely.get_parts(shallows) if g.area >= min_area])


def levelled_design(channel, sensor, current) -> LevelledDesign | None:
    """The spacing choice at the low level and the tidal shallows at the highest level, when the sensor lays
    depth-adaptive lanes and the tide has a level; else None (today's spacing)."""
    if sensor is None or not sensor.adaptive or not has_level(current):
        return None
    from ...model.sensors import adaptive_spacing, read_depth_raster, section_depths

    sensor.check()
    span = survey_level_span(current, channel)
    datum = read_depth_raster(sensor.depth_raster, channel)
    low = raised(datum, span.low)
    t, depth = section_depths(channel, low)
    choice = adaptive_spacing(channel, low, t, depth, sensor)
    spacing = float(choice.swath_at_min_depth)
    shallows = shallows_of(datum, channel.water, sensor.min_depth, span, spacing ** 2)
    rule = (f"{choice.rule}; depths at the tide's low water ({span.low:+.2f} m on "
            f"{os.path.basename(sensor.depth_raster)}'s datum, {span.facts()['levels_from']} to the series' end)")
    choice = replace(choice, rule=rule, shallow=shapely.difference(choice.shallow, shallows))
    floor = Floor(datum, sensor.min_depth, span, shallows_m2=float(shallows.area))
    return LevelledDesign(choice=choice, span=span, raster=datum, shallows=shallows,
                          current=LevelledTide.of(current, floor), spacing=spacing)


def shallows_tour(shallows, channel, clearance: float, spacing: float, router, start, end) -> list:
    """The legs of a tour over the tidal shallows from `start` to `end` (metres): lines along the river at
    constant offsets `spacing` apart across each shallow, kept where they are over it (and the clearance off
    the banks), each line's pieces driven in order, the nearer end first; [] without any line."""
    from ..infill import Holiday, kept_on_water, lines_along_river, tour_order
    from ..route import RouteBuilder

    safe = channel.water.buffer(-clearance, quad_segs=4) if clearance > 0 else channel.water
    parts = [g for g in shapely.get_parts(shallows) if not g.is_empty]
    builder = RouteBuilder(router, np.asarray(start, float))
    holidays = tour_order([Holiday(f"T{k:03d}", g, None) for k, g in enumerate(parts, 1)], channel, builder.position)
    pass_id = 0
    for k, holiday in enumerate(holidays):
        over = shapely.intersection(safe, holiday.polygon.buffer(0.5 * spacing, quad_segs=4))
        with np.errstate(invalid="ignore"):  # a degenerate piece of the clipped line
            lines = [kept_on_water([xy], over) for xy in lines_along_river(holiday, channel, spacing)]
        lines = [pieces for pieces in lines if pieces]
        if not lines:
            continue
        here = builder.position
        if min(np.hypot(*(lines[-1][0][0] - here)), np.hypot(*(lines[-1][-1][-1] - here))) < \
                min(np.hypot(*(lines[0][0][0] - here)), np.hypot(*(lines[0][-1][-1] - here))):
            lines = lines[::-1]
        for pieces in lines:
            here = builder.position
            if np.hypot(*(pieces[-1][-1] - here)) < np.hypot(*(pieces[0][0] - here)):
                pieces = [c[::-1] for c in pieces[::-1]]
            for xy in pieces:
                s, _ = channel.to_sn(xy[[0, -1]])
                builder.survey(xy, pass_id=pass_id, cluster=k, direction="down" if s[1] > s[0] else "up")
                pass_id += 1
    if not builder.legs:
        return []
    builder.goto(np.asarray(end, float))
    return list(builder.legs)


def fitted_design(design: LevelledDesign, channel, plan, vehicle, start, end):
    """(the design at the shallows' level, the tour's legs), or (None, []) when no level holds long enough:
    the highest level on a LEVEL_GRID above the low one that the whole reach holds for as long as the tour
    over the shallows at it takes (a higher level, more shallows, a longer tour), by a first guess from the
    shallows' area and then the laid tour."""
    from ...objectives.simulate import simulate
    from ..passes import PassGeometry
    from ..route import Router

    floor, span = design.current.floor, design.span
    router = Router(PassGeometry(channel, plan.design.clearance, 1.0))
    levels = np.arange(span.low + LEVEL_GRID, span.high + 1e-9, LEVEL_GRID)

    def shallows_at(level):
        return shallows_of(design.raster, channel.water, floor.min_depth, replace(span, high=float(level)),
                           design.spacing ** 2)

    def holds(level, seconds):
        return held_level(design.current, channel, span, TOUR_MARGIN * seconds + TOUR_EXTRA_S) >= level - 1e-9

    guess = [lv for lv in levels if holds(lv, TURN_SHARE * shallows_at(lv).area / design.spacing / vehicle.speed)]
    for level in (levels[levels <= guess[-1] + 1e-9][::-1] if guess else ()):
        shallows = shallows_at(level)
        legs = shallows_tour(shallows, channel, plan.design.clearance, design.spacing, router, start, end)
        if not legs:
            continue
        tour = replace(plan, legs=tuple(legs), start=tuple(map(float, start)))
        if holds(level, float(simulate(tour, design.current.river, vehicle).total_time)):
            fitted = replace(span, high=float(level))
            unplanned = shapely.difference(shapely.union(design.choice.shallow, design.shallows), shallows)
            current = LevelledTide.of(design.current, replace(floor, span=fitted, shallows_m2=float(shallows.area)))
            return replace(design, span=fitted, shallows=shallows, choice=replace(design.choice, shallow=unplanned),
                           current=current), legs
    return None, []


def surveyable_runs(leg, raster, min_depth: float, level: float) -> list:
    """The survey leg cut where the water at `level` is under `min_depth` (cells, as deep_water decides): the
    deep enough runs stay survey lines, the others become transits."""
    pts = shapely.get_coordinates(shapely.segmentize(shapely.LineString(leg.coords), SAMPLE))
    deep = np.nan_to_num(raster.cell_depth(pts), nan=-np.inf) + level >= min_depth - DEPTH_TOLERANCE
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))]
    runs = []  # (first, last sample, deep enough), a short deep run driven as a transit
    for a, b in zip(np.r_[0, np.flatnonzero(deep[1:] != deep[:-1]) + 1], np.r_[np.flatnonzero(deep[1:] != deep[:-1]),
                                                                            len(pts) - 1]):
        ok = bool(deep[a]) and along[b] - along[a] >= MIN_RUN
        if runs and runs[-1][2] == ok:
            runs[-1] = (runs[-1][0], b, ok)
        else:
            runs.append((a, b, ok))
    out = []
    for a, b, ok in runs:  # a survey run over its deep samples only; a transit from the sample before to the one after
        coords = pts[a:b + 1] if ok else pts[max(a - 1, 0):b + 2]
        if len(coords) >= 2:
            out.append(replace(leg, kind=SURVEY if ok else TRANSIT, coords=coords,
                               pass_id=leg.pass_id if ok else None, direction=leg.direction if ok else None))
    return out


def with_tour(plan, tour: list, first: bool, design: LevelledDesign):
    """The plan with the tidal shallows' tour before (first) or after it; the tour's passes numbered on, and
    cut to the water deep enough at the shallows' level."""
    offset = 1 + max((leg.pass_id for leg in plan.legs if leg.pass_id is not None), default=-1)
    floor = design.current.floor
    legs = [part for leg in tour for part in (
        surveyable_runs(leg, design.raster, floor.min_depth, design.span.high) if leg.kind == SURVEY else [leg])]
    legs = tuple(replace(leg, pass_id=None if leg.pass_id is None else leg.pass_id + offset) for leg in legs)
    return replace(plan, legs=legs + plan.legs if first else plan.legs + legs)


def tour_passes(plan, tour: list) -> frozenset:
    """The pass numbers with_tour gives the tour's lines."""
    offset = 1 + max((leg.pass_id for leg in plan.legs if leg.pass_id is not None), default=-1)
    return frozenset(leg.pass_id + offset for leg in tour if leg.pass_id is not None)


def with_unplanned(plan, shallow, channel):
    """The plan with `shallow` (polygons) as its water too shallow to plan."""
    area = float(shallow.area)
    return replace(plan, shallow=shallow, design=replace(plan.design, shallow_m2=round(area, 1),
                                                         shallow_share=round(area / float(channel.water.area), 4)))


def add_shallows(plan, design: LevelledDesign | None, channel, vehicle, current):
    """(the plan and its tidal shallows' tour: after it, or with --start-window before or after it, whichever is
    quicker at its best start in the window; the current it is timed in): the plan and `current` unchanged
    without a levelled design. (The Congaree's L-cover plan under a 1 m level: first 19.2 h from 09:20Z, last
    24.7 h from 01:47Z; the lanes alone 11.7 h.)"""
    if design is None:
        return plan, current
    fitted, after = fitted_design(design, channel, plan, vehicle, plan.end, plan.start)
    if fitted is None:  # none, or none the high water lasts long enough for: not planned
        return with_unplanned(plan, shapely.union(design.choice.shallow, design.shallows), channel), design.current
    plan = with_unplanned(plan, fitted.choice.shallow, channel)
    floor = replace(fitted.current.floor, passes=tour_passes(plan, after))
    fitted = replace(fitted, current=LevelledTide.of(fitted.current, floor))
    last = with_tour(plan, after, first=False, design=fitted)
    if fitted.current.window is None:
        return last, fitted.current
    from ...objectives.timed import Route, choose_start
    from ..passes import PassGeometry
    from ..route import Router

    router = Router(PassGeometry(channel, plan.design.clearance, 1.0))
    before = shallows_tour(fitted.shallows, channel, plan.design.clearance, fitted.spacing, router, plan.start,
                           plan.start)
    best = None
    for candidate in ((with_tour(plan, before, first=True, design=fitted),) if before else ()) + (last,):
        try:
            time = choose_start(Route.of(candidate, fitted.current, vehicle), *fitted.current.window).best_time
        except RiverCoverError:
            continue
        if best is None or time < best[0]:
            best = (time, candidate)
    return (last if best is None else best[1]), fitted.current
