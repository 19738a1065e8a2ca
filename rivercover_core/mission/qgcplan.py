"""QGroundControl `.plan` (JSON): the mission as SimpleItems, for ArduPilot on a surface boat.

Layout from QGroundControl's documented plan file format (docs/en/qgc-dev-guide/file_formats/plan.md):
top level fileType "Plan", version 1, groundStation, mission, geoFence, rallyPoints; the mission
object needs version 2, firmwareType (MAV_AUTOPILOT), globalPlanAltitudeMode, vehicleType (MAV_TYPE),
cruiseSpeed, hoverSpeed, items and plannedHomePosition [lat, lon, AMSL alt]. Item 0 of our missions
(home) is the plannedHomePosition, not an item.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

from ..errors import RiverCoverError
from ..fileio import read_json
from .items import (CIRCLE_COMMANDS, CMD_FENCE_CIRCLE_EXCLUSION, CMD_FENCE_CIRCLE_INCLUSION, CMD_FENCE_RETURN_POINT,
                    CMD_FENCE_VERTEX_INCLUSION, FRAME_GLOBAL, POLYGON_COMMANDS, MissionItem, fence_items, home_item,
                    on_e7_grid, rally_item)

FIRMWARE_ARDUPILOT = 3  # MAV_AUTOPILOT_ARDUPILOTMEGA
VEHICLE_SURFACE_BOAT = 11  # MAV_TYPE_SURFACE_BOAT
ALTITUDE_MODE_RELATIVE = 1  # QGC: altitude relative to launch

REQUIRED_TOP_KEYS = ("fileType", "version", "groundStation", "mission")
REQUIRED_MISSION_KEYS = ("version", "firmwareType", "globalPlanAltitudeMode", "vehicleType", "cruiseSpeed",
                         "hoverSpeed", "items", "plannedHomePosition")
REQUIRED_ITEM_KEYS = ("autoContinue", "command", "doJumpId", "frame", "params", "type")


GEOFENCE_VERSION = 2
RALLY_VERSION = 2
POLYGON_VERSION = 1
CIRCLE_VERSION = 1


@dataclass(frozen=True)
class PlanFile:
    """What a .plan holds for the vehicle: the mission (home first), fence items and rally items."""

    mission: list[MissionItem]
    fence: list[MissionItem]
    rally: list[MissionItem]


@dataclass(frozen=True)
class FenceShapes:
    """Fence items as the shapes they make: polygons [(inclusion?, [(lat, lon), ...])], circles
    [(inclusion?, (lat, lon), radius m)] and return points [(lat, lon)]."""

    polygons: list = field(default_factory=list)
    circles: list = field(default_factory=list)
    return_points: list = field(default_factory=list)


def fence_shapes(items: list[MissionItem]) -> FenceShapes:
    """The shapes of fence items in upload order (a polygon is param1 vertex items in a row; other
    commands are skipped)."""
    shapes, k = FenceShapes(), 0
    while k < len(items):
        item = items[k]
        if item.command in POLYGON_COMMANDS:
            count = max(int(item.params[0]), 1)
            shapes.polygons.append((item.command == CMD_FENCE_VERTEX_INCLUSION,
                                    [(i.lat, i.lon) for i in items[k:k + count]]))
            k += count
            continue
        if item.command in CIRCLE_COMMANDS:
            shapes.circles.append((item.command == CMD_FENCE_CIRCLE_INCLUSION, (item.lat, item.lon), item.params[0]))
        elif item.command == CMD_FENCE_RETURN_POINT:
            shapes.return_points.append((item.lat, item.lon))
        k += 1
    return shapes


def fence_circle_item(inclusion: bool, lat: float, lon: float, radius: float) -> MissionItem:
    """A circular fence (MAV_CMD_NAV_FENCE_CIRCLE_INCLUSION / EXCLUSION): the centre, param1 the radius in m."""
    command = CMD_FENCE_CIRCLE_INCLUSION if inclusion else CMD_FENCE_CIRCLE_EXCLUSION
    return MissionItem(command, FRAME_GLOBAL, params=(float(radius), 0.0, 0.0, 0.0), lat=on_e7_grid(lat),
                       lon=on_e7_grid(lon))


def plan_document(items: list[MissionItem], speed: float, fence: list[MissionItem] = (),
                  rally: list[MissionItem] = (), design: dict | None = None) -> dict:
    """The .plan of a mission with its fence items, polygons and circles mixed in upload order
    (geoFence.polygons and geoFence.circles), and its rally items (rallyPoints)."""
    home, rest = items[0], items[1:]
    shapes = fence_shapes(list(fence))
    return {
        "fileType": "Plan",
        "version": 1,
        "groundStation": "RiverCover",
        "mission": {
            "version": 2,
            "firmwareType": FIRMWARE_ARDUPILOT,
            "vehicleType": VEHICLE_SURFACE_BOAT,
            "globalPlanAltitudeMode": ALTITUDE_MODE_RELATIVE,
            "cruiseSpeed": float(speed),
            "hoverSpeed": float(speed),
            "plannedHomePosition": [home.lat, home.lon, home.alt],
            "items": [_simple_item(item, jump_id) for jump_id, item in enumerate(rest, start=1)],
        },
        "geoFence": {"circles": [{"circle": {"center": [lat, lon], "radius": float(radius)}, "inclusion": inclusion,
                                  "version": CIRCLE_VERSION} for inclusion, (lat, lon), radius in shapes.circles],
                     "version": GEOFENCE_VERSION,
                     "polygons": [{"inclusion": inclusion, "polygon": [[lat, lon] for lat, lon in vertices],
                                   "version": POLYGON_VERSION}
                                  for inclusion, vertices in shapes.polygons]},
        "rallyPoints": {"points": [[r.lat, r.lon, r.alt] for r in rally], "version": RALLY_VERSION},
        # the mission's own plan and the options it was planned with (a saved RiverCover plan; ground
        # stations ignore keys they do not know), for resume, report and simulate
        **({"rivercover": design} if design else {}),
    }


def format_plan(items: list[MissionItem], speed: float, fence: list[MissionItem] = (),
                rally: list[MissionItem] = (), design: dict | None = None) -> str:
    text = json.dumps(plan_document(items, speed, fence, rally), indent=4)
    if design:  # compact: one line, not a line a coordinate
        text = text[:text.rindex("}")].rstrip() + ',\n    "rivercover": ' + json.dumps(design) + "\n}"
    return text + "\n"


def _simple_item(item: MissionItem, jump_id: int) -> dict:
    return {
        "AMSLAltAboveTerrain": None,
        "Altitude": item.alt,
        "AltitudeMode": ALTITUDE_MODE_RELATIVE,
        "autoContinue": bool(item.autocontinue),
        "command": item.command,
        "doJumpId": jump_id,
        "frame": item.frame,
        "params": [*item.params, item.lat, item.lon, item.alt],
        "type": "SimpleItem",
    }


def read_qgc_plan(path: str) -> list[MissionItem]:
    """The mission of a .plan file as items, home first (the plannedHomePosition)."""
    return read_plan_file(path).mission


def read_plan_file(path: str) -> PlanFile:
    """Mission, fence and rally items of a .plan file."""
    doc = read_json(path, "mission", "give a QGroundControl .plan file")
    source = repr(path)
    return PlanFile(plan_items(doc, source), plan_fence_items(doc, source), plan_rally_items(doc, source))


def plan_fence_items(doc: dict, source: str = "plan") -> list[MissionItem]:
    """geoFence.polygons then geoFence.circles as fence items (the order QGroundControl uploads them)."""
    fence = doc.get("geoFence") or {}
    polygons = []
    for n, entry in enumerate(fence.get("polygons") or [], start=1):
        vertices = entry.get("polygon") if isinstance(entry, dict) else None
        if not isinstance(vertices, list) or len(vertices) < 3:
            raise RiverCoverError(f"{source}: fence polygon {n} needs at least 3 [lat, lon] vertices")
        polygons.append((bool(entry.get("inclusion", True)), [(float(v[0]), float(v[1])) for v in vertices]))
    circles = [_circle_from_json(entry, n, source) for n, entry in enumerate(fence.get("circles") or [], start=1)]
    return fence_items(polygons) + circles


def _circle_from_json(entry, n: int, source: str) -> MissionItem:
    """One geoFence.circles entry, {"circle": {"center": [lat, lon], "radius": m}, "inclusion": bool}."""
    circle = entry.get("circle") if isinstance(entry, dict) else None
    center = circle.get("center") if isinstance(circle, dict) else None
    radius = circle.get("radius") if isinstance(circle, dict) else None
    numbers = (isinstance(center, list) and len(center) >= 2 and isinstance(radius, (int, float))
               and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in center[:2]))
    if not numbers or not (math.isfinite(float(radius)) and radius > 0) or not all(map(math.isfinite, center[:2])):
        raise RiverCoverError(f"{source}: fence circle {n} needs a circle with a center [lat, lon] and a radius "
                              "above 0 m")
    return fence_circle_item(bool(entry.get("inclusion", True)), float(center[0]), float(center[1]), float(radius))


def plan_rally_items(doc: dict, source: str = "plan") -> list[MissionItem]:
    points = (doc.get("rallyPoints") or {}).get("points") or []
    if not all(isinstance(p, list) and len(p) >= 2 for p in points):
        raise RiverCoverError(f"{source}: rallyPoints.points must be [lat, lon, alt] lists")
    return [rally_item(float(p[0]), float(p[1])) for p in points]


def plan_items(doc: dict, source: str = "plan") -> list[MissionItem]:
    if not isinstance(doc, dict) or doc.get("fileType") != "Plan" or not isinstance(doc.get("mission"), dict):
        raise RiverCoverError(f"{source} is not a QGroundControl plan (needs fileType 'Plan' and a mission)")
    mission = doc["mission"]
    missing = [k for k in ("items", "plannedHomePosition") if k not in mission]
    if missing:
        raise RiverCoverError(f"{source}: the mission has no {', '.join(missing)}")
    lat, lon, *_ = mission["plannedHomePosition"]
    items = [home_item(lat, lon)]
    for n, entry in enumerate(mission["items"], start=1):
        items.append(_item_from_json(entry, n, source))
    return items


def _item_from_json(entry: dict, n: int, source: str) -> MissionItem:
    if entry.get("type") != "SimpleItem":
        raise RiverCoverError(f"{source}: item {n} is a {entry.get('type')!r}; only SimpleItem missions can be "
                              "read (save complex items as waypoints in QGroundControl first)")
    params = [float("nan") if v is None else float(v) for v in entry["params"]]
    if len(params) != 7:
        raise RiverCoverError(f"{source}: item {n} has {len(params)} params; a SimpleItem has 7")
    return MissionItem(command=int(entry["command"]), frame=int(entry["frame"]), params=tuple(params[:4]),
                       lat=params[4], lon=params[5], alt=params[6], autocontinue=bool(entry["autoContinue"]))
