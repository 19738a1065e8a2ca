"""Waypoint thinning (bounded cross-track deviation) and splitting a route into missions that fit.

Thinning is Douglas-Peucker (shapely.simplify without topology preservation) per leg: every vertex
of a leg stays within `max_deviation` metres of the thinned leg, and each leg keeps its end points,
so the joints between survey and transit legs stay exactly where the plan put them. The vehicle
stores positions on a 1e-7 degree grid (up to 8 mm from the true point), so thinning keeps that
margin: the mission as stored stays within `max_deviation` of the plan.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from ..coverage.lines import thin_line
from ..coverage.plan import SURVEY, TRANSIT, Plan

_SAME_POINT_M = 1e-6
POSITION_GRID_M = 0.008  # largest distance from a point to the nearest 1e-7 x 1e-7 degree grid point


@dataclass(frozen=True)
class Route:
    """The thinned route of a plan, in the plan's metric CRS.

    legs_xy[i] is leg i of the plan after thinning. xy is the whole route as one polyline with the
    repeated joints dropped, and leg[j] is the index of the leg driven to reach waypoint j (the first
    waypoint belongs to leg 0).
    """

    legs_xy: tuple[np.ndarray, ...]
    xy: np.ndarray  # (N, 2)
    leg: np.ndarray  # (N,) int

    def __len__(self) -> int:
        return len(self.xy)

    def is_transit(self, plan: Plan) -> np.ndarray:
        kinds = np.array([leg.kind == TRANSIT for leg in plan.legs], dtype=bool)
        return kinds[self.leg]


def thin_polyline(coords, max_deviation: float) -> np.ndarray:
    """The polyline's vertices that Douglas-Peucker keeps; first and last are always kept, exactly."""
    pts = np.asarray(coords, dtype=float).reshape(-1, 2)
    if len(pts) < 3 or max_deviation <= 0:
        return pts
    thinned = shapely.simplify(shapely.LineString(pts), max_deviation, preserve_topology=False)
    return shapely.get_coordinates(thinned)


def route_from_plan(plan: Plan, max_deviation: float) -> Route:
    tolerance = max(max_deviation - POSITION_GRID_M, 0.0)
    # survey lines keep the vertices that hold their heading changes to lines.MAX_TURN_DEG
    legs_xy = tuple(thin_line(leg.coords, tolerance) if leg.kind != TRANSIT else thin_polyline(leg.coords, tolerance)
                    for leg in plan.legs)
    xy = np.concatenate(legs_xy) if legs_xy else np.empty((0, 2))
    leg = np.concatenate([np.full(len(c), i) for i, c in enumerate(legs_xy)]) if legs_xy else np.empty(0, int)
    if len(xy) == 0:
        return Route(legs_xy, xy, leg.astype(int))
    # A joint appears as the end of one leg and the start of the next; keep the first (arrival) copy.
    # Repeated vertices inside a leg go the same way: a waypoint on top of the last one is no waypoint.
    keep = np.r_[True, np.hypot(*np.diff(xy, axis=0).T) > _SAME_POINT_M]
    return Route(legs_xy, xy[keep], leg[keep].astype(int))


def survey_legs(plan: Plan, route: Route) -> list[tuple[int, np.ndarray]]:
    """(leg index, thinned coordinates) of each survey pass, in driving order."""
    return [(i, route.legs_xy[i]) for i, leg in enumerate(plan.legs) if leg.kind == SURVEY]


def line_legs(plan: Plan, route: Route) -> list[tuple[int, np.ndarray]]:
    """(leg index, thinned coordinates) of each planned line a sonar logs: survey passes and ties."""
    return [(i, route.legs_xy[i]) for i, leg in enumerate(plan.legs) if leg.kind != TRANSIT]
