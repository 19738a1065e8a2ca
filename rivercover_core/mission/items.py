"""Mission items: the MAVLink commands a RiverCover mission is made of, and how a route becomes them.

A mission is a list of `MissionItem`; item 0 is the planned home (the launch point), item 1 sets the
speed, then one NAV_WAYPOINT per route waypoint, with DO_CHANGE_SPEED items where the route changes
between survey and transit legs (only when a transit speed is given) and an optional RTL at the end.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# MAV_FRAME
FRAME_GLOBAL = 0
FRAME_MISSION = 2
FRAME_GLOBAL_RELATIVE_ALT = 3

# MAV_CMD
CMD_NAV_WAYPOINT = 16
CMD_NAV_RETURN_TO_LAUNCH = 20
CMD_DO_CHANGE_SPEED = 178
CMD_FENCE_RETURN_POINT = 5000  # MAV_CMD_NAV_FENCE_RETURN_POINT
CMD_FENCE_VERTEX_INCLUSION = 5001  # MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION, param1 = vertex count
CMD_FENCE_VERTEX_EXCLUSION = 5002  # MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION
CMD_FENCE_CIRCLE_INCLUSION = 5003  # MAV_CMD_NAV_FENCE_CIRCLE_INCLUSION, param1 = radius (m)
CMD_FENCE_CIRCLE_EXCLUSION = 5004  # MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION, param1 = radius (m)
CMD_RALLY_POINT = 5100  # MAV_CMD_NAV_RALLY_POINT
POLYGON_COMMANDS = frozenset({CMD_FENCE_VERTEX_INCLUSION, CMD_FENCE_VERTEX_EXCLUSION})
CIRCLE_COMMANDS = frozenset({CMD_FENCE_CIRCLE_INCLUSION, CMD_FENCE_CIRCLE_EXCLUSION})

# Commands whose x / y / z are a position (compared and converted to degrees x 1e7).
LOCATION_COMMANDS = frozenset({CMD_NAV_WAYPOINT, CMD_FENCE_RETURN_POINT, CMD_RALLY_POINT}
                              | POLYGON_COMMANDS | CIRCLE_COMMANDS)

# ArduPilot's fence store (AC_PolyFence_loader), measured on Rover SITL with 16 KB of storage: a header,
# per polygon its type and vertex count then 8 bytes a vertex, per circle 13 (type, centre, radius),
# per return point 9, and an end marker. 672 bytes in all; a fence of exactly 672 bytes before the end
# marker passes ArduPilot's own check and then corrupts the store, so the end marker is counted.
FENCE_HEADER_BYTES, FENCE_END_BYTES = 4, 1
FENCE_POLYGON_BYTES, FENCE_VERTEX_BYTES = 2, 8
FENCE_CIRCLE_BYTES, FENCE_RETURN_POINT_BYTES = 13, 9

SPEED_TYPE_GROUND = 1.0
THROTTLE_NO_CHANGE = -1.0

# home + first speed + the first waypoint of a mission: what every mission (or split piece) carries.
MISSION_HEAD_ITEMS = 3


@dataclass(frozen=True)
class MissionItem:
    """One MAVLink mission item (MISSION_ITEM_INT without the transport fields)."""

    command: int
    frame: int
    params: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    lat: float = 0.0  # x: latitude in degrees for location commands
    lon: float = 0.0  # y: longitude in degrees
    alt: float = 0.0  # z: metres (relative to home in frame 3)
    autocontinue: bool = True

    @property
    def has_location(self) -> bool:
        return self.command in LOCATION_COMMANDS

    @property
    def lat_e7(self) -> int:
        return degrees_to_e7(self.lat)

    @property
    def lon_e7(self) -> int:
        return degrees_to_e7(self.lon)


def degrees_to_e7(value: float) -> int:
    """Degrees as the int32 MAVLink carries (degrees x 1e7, rounded)."""
    return int(round(float(value) * 1e7))


def on_e7_grid(value: float) -> float:
    """Degrees rounded to the 1e-7 grid the vehicle stores, so files and MAVLink agree exactly."""
    return degrees_to_e7(value) / 1e7


def home_item(lat: float, lon: float) -> MissionItem:
    return MissionItem(CMD_NAV_WAYPOINT, FRAME_GLOBAL, lat=on_e7_grid(lat), lon=on_e7_grid(lon))


def speed_item(speed: float) -> MissionItem:
    return MissionItem(CMD_DO_CHANGE_SPEED, FRAME_MISSION,
                       params=(SPEED_TYPE_GROUND, float(speed), THROTTLE_NO_CHANGE, 0.0))


def waypoint_item(lat: float, lon: float) -> MissionItem:
    return MissionItem(CMD_NAV_WAYPOINT, FRAME_GLOBAL_RELATIVE_ALT, lat=on_e7_grid(lat), lon=on_e7_grid(lon))


def rtl_item() -> MissionItem:
    return MissionItem(CMD_NAV_RETURN_TO_LAUNCH, FRAME_MISSION)


def fence_items(polygons_latlon, circles_latlon=()) -> list[MissionItem]:
    """Fence items (mission_type FENCE) of [(inclusion?, (N, 2) lat, lon), ...] polygons, one item per
    vertex with param1 the polygon's vertex count, then of [(lat, lon, radius m), ...] circle
    exclusions, one item each with param1 the radius: as ArduPilot and MAVProxy store fences."""
    items = []
    for inclusion, latlon in polygons_latlon:
        command = CMD_FENCE_VERTEX_INCLUSION if inclusion else CMD_FENCE_VERTEX_EXCLUSION
        items.extend(MissionItem(command, FRAME_GLOBAL, params=(float(len(latlon)), 0.0, 0.0, 0.0),
                                 lat=on_e7_grid(lat), lon=on_e7_grid(lon)) for lat, lon in latlon)
    items.extend(MissionItem(CMD_FENCE_CIRCLE_EXCLUSION, FRAME_GLOBAL, params=(float(radius), 0.0, 0.0, 0.0),
                             lat=on_e7_grid(lat), lon=on_e7_grid(lon)) for lat, lon, radius in circles_latlon)
    return items


def fence_store_bytes(polygon_sizes=(), circles: int = 0, return_points: int = 0) -> int:
    """Bytes a fence takes in ArduPilot's fence store: polygons of these vertex counts, circles and
    return points (the end marker included; a 16 KB board holds options.FENCE_STORE_BYTES)."""
    sizes = [int(v) for v in polygon_sizes]
    return (FENCE_HEADER_BYTES + sum(FENCE_POLYGON_BYTES + FENCE_VERTEX_BYTES * v for v in sizes)
            + FENCE_CIRCLE_BYTES * int(circles) + FENCE_RETURN_POINT_BYTES * int(return_points) + FENCE_END_BYTES)


def fence_items_bytes(items: list[MissionItem]) -> int:
    """fence_store_bytes of fence items as they are uploaded (a polygon is param1 vertex items in a row)."""
    sizes, circles, returns, k = [], 0, 0, 0
    while k < len(items):
        item = items[k]
        if item.command in POLYGON_COMMANDS:
            count = max(int(item.params[0]), 1)
            sizes.append(count)
            k += count
            continue
        circles += item.command in CIRCLE_COMMANDS
        returns += item.command == CMD_FENCE_RETURN_POINT
        k += 1
    return fence_store_bytes(sizes, circles, returns)


def rally_item(lat: float, lon: float) -> MissionItem:
    return MissionItem(CMD_RALLY_POINT, FRAME_GLOBAL_RELATIVE_ALT, lat=on_e7_grid(lat), lon=on_e7_grid(lon))


@dataclass(frozen=True)
class SpeedPlan:
    """Which speed the vehicle drives: survey legs at `survey`, transit legs at `transit` (or survey)."""

    survey: float
    transit: float | None = None

    def for_kinds(self, is_transit: np.ndarray) -> np.ndarray:
        transit = self.survey if self.transit is None else self.transit
        return np.where(np.asarray(is_transit, bool), transit, self.survey)

    def changes(self, is_transit: np.ndarray) -> np.ndarray:
        """(N,) bool: a DO_CHANGE_SPEED goes before waypoint j (j >= 1) where the speed changes."""
        speeds = self.for_kinds(is_transit)
        out = np.zeros(len(speeds), dtype=bool)
        out[1:] = speeds[1:] != speeds[:-1]
        return out


def assemble_mission(home_latlon, waypoints_latlon: np.ndarray, is_transit: np.ndarray,
                     speeds: SpeedPlan, rtl: bool) -> list[MissionItem]:
    """Home, the speed of the first waypoint's leg, the waypoints (with speed changes), RTL if asked.

    `is_transit[j]` says whether waypoint j ends a transit leg (the leg driven to reach it).
    """
    latlon = np.asarray(waypoints_latlon, dtype=float)
    per_waypoint = speeds.for_kinds(is_transit)
    change_before = speeds.changes(is_transit)
    items = [home_item(*home_latlon), speed_item(per_waypoint[0])]
    for j, (lat, lon) in enumerate(latlon):
        if change_before[j]:
            items.append(speed_item(per_waypoint[j]))
        items.append(waypoint_item(lat, lon))
    if rtl:
        items.append(rtl_item())
    return items


def items_equal(a: MissionItem, b: MissionItem) -> bool:
    """Equal as the vehicle stores them: positions to 1e-7 degrees, the rest as float32."""
    if (a.command, a.frame, bool(a.autocontinue)) != (b.command, b.frame, bool(b.autocontinue)):
        return False
    if a.has_location and (a.lat_e7, a.lon_e7) != (b.lat_e7, b.lon_e7):
        return False
    values_a = (*a.params, a.alt) + (() if a.has_location else (a.lat, a.lon))
    values_b = (*b.params, b.alt) + (() if b.has_location else (b.lat, b.lon))
    return all(float32_equal(x, y) for x, y in zip(values_a, values_b))


def float32_equal(x: float, y: float) -> bool:
    if math.isnan(x) or math.isnan(y):
        return math.isnan(x) and math.isnan(y)
    return float(np.float32(x)) == float(np.float32(y))


def split_items(items: list[MissionItem], capacity: int) -> list[list[MissionItem]]:
    """A mission (home first) as consecutive missions of at most `capacity` items: each after the
    first starts with the home, the speed in force and the waypoint where the previous one ended."""
    home, body = items[0], items[1:]
    parts, start, speed, last_waypoint = [], 0, None, None
    while start < len(body) or not parts:
        head = [home]
        if start > 0:
            if speed is not None and body[start].command != CMD_DO_CHANGE_SPEED:
                head.append(speed)
            if last_waypoint is not None:
                head.append(last_waypoint)
        room = capacity - len(head)
        if room < 1:
            raise ValueError(f"a capacity of {capacity} items cannot hold a mission part")
        chunk = body[start:start + room]
        parts.append(head + chunk)
        for item in chunk:
            if item.command == CMD_DO_CHANGE_SPEED:
                speed = item
            elif item.command == CMD_NAV_WAYPOINT:
                last_waypoint = item
        start += len(chunk)
    return parts
