"""A mission file (.waypoints, .plan) as a Plan: what the vehicle was given, for `report` and `simulate`.

    plan = load_plan("mission.waypoints", spacing=28)      # or a saved plan: load_plan("plan.geojson")

The mission's NAV_WAYPOINTs after item 0 (the home) are the route, from home; a final RTL adds the
way home. The route is cut into legs where it turns by more than TURN_DEG (a pass's end, a crossing:
a survey line runs straight or follows a bend in small steps) and where the speed changes. With two
speeds in the mission (RiverCover's --transit-speed), the legs driven at the higher one are transits;
otherwise every leg is a survey leg, numbered in driving order. A mission carries no line spacing, so
the caller gives it.
"""
from __future__ import annotations

import math
import os

import numpy as np

from ..coverage.plan import SURVEY, TRANSIT, Leg, Origin, Plan, read_plan
from ..errors import RiverCoverError
from ..geo.crs import to_metric, utm_epsg
from .items import CMD_DO_CHANGE_SPEED, CMD_NAV_RETURN_TO_LAUNCH, CMD_NAV_WAYPOINT, MissionItem
from .output import MISSION_EXTENSIONS

TURN_DEG = 45.0  # a heading change sharper than this ends a leg
SAME_POINT_M = 0.01


def is_mission_file(path: str) -> bool:
    return os.path.splitext(str(path))[1].lower() in MISSION_EXTENSIONS


def load_plan(path: str, spacing: float | None = None) -> Plan:
    """A saved plan (.geojson) as written; a mission file (.waypoints, .plan) RiverCover wrote as the plan of
    that mission it carries (its lines and the options it was planned with); any other as a plan of `spacing`."""
    if not is_mission_file(path):
        return read_plan(path)
    carried = carried_plan(path)
    if carried is not None:
        return carried
    if spacing is None:
        raise RiverCoverError(f"{path!r} is a mission file, which carries no line spacing; give the spacing it "
                              f"was planned with (--spacing, or SPACING in QGIS)")
    from .upload import load_mission

    return plan_from_mission(load_mission(path), spacing, source=path)


def carried_plan(path: str) -> Plan | None:
    """The plan a RiverCover mission file carries: a .plan's "rivercover" member, or the
    OUT.rivercover.geojson beside a .waypoints; None for missions from elsewhere."""
    from ..coverage.plan import plan_from_geojson
    from ..fileio import read_json
    from .output import DESIGN_SUFFIX

    if path.lower().endswith(".plan"):
        doc = read_json(path, "mission", "give a QGroundControl .plan file")
        design = doc.get("rivercover") if isinstance(doc, dict) else None
        return plan_from_geojson(design, source=repr(path)) if isinstance(design, dict) else None
    beside = os.path.splitext(path)[0] + DESIGN_SUFFIX
    return read_plan(beside) if os.path.exists(beside) else None


def _route_of(items: list[MissionItem]) -> tuple[np.ndarray, np.ndarray]:
    """(lon, lat) of home and every waypoint, and the speed each was reached at (NaN: not set)."""
    if not items or items[0].command != CMD_NAV_WAYPOINT:
        raise RiverCoverError("the mission has no home position (item 0); give a mission written by a ground station")
    lonlat, speeds, speed = [(items[0].lon, items[0].lat)], [math.nan], math.nan
    for item in items[1:]:
        if item.command == CMD_DO_CHANGE_SPEED and item.params[1] > 0:
            speed = float(item.params[1])
        elif item.command == CMD_NAV_WAYPOINT:
            lonlat.append((item.lon, item.lat))
            speeds.append(speed)
        elif item.command == CMD_NAV_RETURN_TO_LAUNCH:
            lonlat.append(lonlat[0])
            speeds.append(speed)
    return np.array(lonlat, float), np.array(speeds, float)


def _cut_points(xy: np.ndarray, speeds: np.ndarray) -> np.ndarray:
    """Indices of the vertices where one leg ends and the next begins."""
    d = np.diff(xy, axis=0)
    heading = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
    turn = np.abs((np.diff(heading) + 180.0) % 360.0 - 180.0)
    segment_speed = speeds[1:]
    speed_change = ~np.isclose(segment_speed[1:], segment_speed[:-1], equal_nan=True)
    return np.flatnonzero((turn > TURN_DEG) | speed_change) + 1


def plan_from_mission(items: list[MissionItem], spacing: float, source: str = "mission") -> Plan:
    if not (isinstance(spacing, (int, float)) and math.isfinite(spacing) and spacing > 0):
        raise RiverCoverError(f"the spacing must be a positive line spacing in metres, not {spacing!r}")
    lonlat, speeds = _route_of(items)
    if len(lonlat) < 2:
        raise RiverCoverError(f"{source!r} holds fewer than two distinct waypoints; there is no route in it")
    epsg = utm_epsg(*lonlat[0])
    xy = to_metric(lonlat, epsg)
    keep = np.r_[True, np.hypot(*np.diff(xy, axis=0).T) > SAME_POINT_M]
    xy, speeds = xy[keep], speeds[keep]
    if len(xy) < 2:
        raise RiverCoverError(f"{source!r} holds fewer than two distinct waypoints; there is no route in it")
    cuts = _cut_points(xy, speeds)
    starts, ends = np.r_[0, cuts], np.r_[cuts, len(xy) - 1]
    segment_speed = speeds[1:]
    two_speeds = len(np.unique(segment_speed[np.isfinite(segment_speed)])) > 1
    transit_speed = np.nanmax(segment_speed) if two_speeds else math.nan
    legs, number = [], 0
    for a, b in zip(starts, ends):
        if two_speeds and segment_speed[a] == transit_speed:
            legs.append(Leg(TRANSIT, xy[a:b + 1]))
        else:
            legs.append(Leg(SURVEY, xy[a:b + 1], pass_id=number))
            number += 1
    closed = bool(np.hypot(*(xy[-1] - xy[0])) <= spacing)
    return Plan(method="mission", legs=tuple(legs), epsg=epsg, spacing=float(spacing), start=(float(xy[0, 0]), float(xy[0, 1])),
                closed=closed, origin=Origin(source=str(source), waypoints=int(len(xy) - 1)))
