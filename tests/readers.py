"""Every output file read back by the software its users open it with, independent of how it was made.

One function per format; each takes a path, reads the file with the real third-party reader, checks
the rules that reader (or the vehicle) enforces, and returns what a user would look at. A broken
file raises AssertionError naming the file and the rule. Coordinates come back as (N, 2) arrays
named `lonlat` (longitude, latitude in degrees) or `xy` (projected metres), whatever the file's order.

    read_waypoints(path) -> Mission     .waypoints, pymavlink's MAVWPLoader (QGC WPL 110)
    read_fence(path)     -> Fence       .fence, pymavlink's MissionItemProtocol_Fence (MAVProxy `fence load`)
    read_rally(path)     -> Rally       .rally, pymavlink's MissionItemProtocol_Rally (MAVProxy `rally load`)
    read_qgc_plan(path)  -> QgcPlan     .plan, QGroundControl's load rules (see its docstring)
    read_gpx(path)       -> Gpx         .gpx, gpxpy
    read_kml(path)       -> Kml         .kml, the OGC KML 2.2 XSD (lxml), fastkml strict, GDAL's KML driver
    read_geojson(path)   -> GeoJson     .geojson, GDAL's GeoJSON driver (pyogrio)
    read_csv(path)       -> Csv         .csv (+ .csvt, .prj), GDAL's CSV driver (pyogrio)
    read_lnw(path)       -> Lnw         .lnw (+ .lnw.prj), the HYPACK LNW layout, pyproj for the CRS
    read_output(path)                   the reader of the path's extension

GDAL is pyogrio's (in this process; Debian's osgeo bindings crash beside it). The fence's
`store_bytes` is ArduPilot's fence store rule (../shared/docs/ENVIRONMENT.md): 4 + sum(2 + 8 V) per
polygon + 13 per circle + 9 per return point + 1; a 16 KB board holds 672 bytes.
"""
from __future__ import annotations

import contextlib
import json
import math
import os
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import shapely

# MAV_CMD
NAV_WAYPOINT, NAV_RETURN_TO_LAUNCH, DO_JUMP, DO_CHANGE_SPEED = 16, 20, 177, 178
FENCE_RETURN_POINT, FENCE_VERTEX_INCLUSION, FENCE_VERTEX_EXCLUSION = 5000, 5001, 5002
FENCE_CIRCLE_INCLUSION, FENCE_CIRCLE_EXCLUSION, RALLY_POINT = 5003, 5004, 5100
POLYGON_COMMANDS = {FENCE_VERTEX_INCLUSION, FENCE_VERTEX_EXCLUSION}
CIRCLE_COMMANDS = {FENCE_CIRCLE_INCLUSION, FENCE_CIRCLE_EXCLUSION}
FENCE_COMMANDS = POLYGON_COMMANDS | CIRCLE_COMMANDS | {FENCE_RETURN_POINT}
FENCE_STORE_BYTES = 672  # a 16 KB board (Pixhawk 1 class), end marker included
EARTH_RADIUS_M = 6_371_008.8
KML_NS = "{http://www.opengis.net/kml/2.2}"


def _fail(path, rule: str):
    raise AssertionError(f"{os.path.basename(str(path))}: {rule}")


def _check(condition, path, rule: str) -> None:
    if not condition:
        _fail(path, rule)


def _check_lonlat(lonlat: np.ndarray, path, what: str) -> None:
    lonlat = np.asarray(lonlat, float).reshape(-1, 2)
    _check(np.isfinite(lonlat).all(), path, f"{what}: a coordinate is not a finite number")
    _check((np.abs(lonlat[:, 0]) <= 180).all() and (np.abs(lonlat[:, 1]) <= 90).all(), path,
           f"{what}: a coordinate is outside longitude -180..180 / latitude -90..90 (lat and lon swapped?)")
    _check(not (np.abs(lonlat) < 1e-9).all(axis=1).any(), path, f"{what}: a position at 0, 0 (an unset location)")


# ---------------------------------------------------------------- missions, fences, rally points

@dataclass(frozen=True)
class Mission:
    """A mission as the vehicle stores it: item 0 is home."""

    home_lonlat: tuple[float, float]
    commands: list[int]  # MAV_CMD of every item, home first
    waypoints_lonlat: np.ndarray  # (N, 2) the NAV_WAYPOINT items after home, in order
    speeds: list[float]  # DO_CHANGE_SPEED speeds (param2), in order

    @property
    def item_count(self) -> int:
        """Items the vehicle is sent (MISSION_COUNT), home included: at most 655 on a 16 KB board."""
        return len(self.commands)

    @property
    def ends_with_rtl(self) -> bool:
        return self.commands[-1] == NAV_RETURN_TO_LAUNCH


@dataclass(frozen=True)
class Fence:
    """A geofence: polygons [(inclusion?, (V, 2) lonlat)], circles [(inclusion?, (lon, lat), radius m)]."""

    polygons: list[tuple[bool, np.ndarray]]
    circles: list[tuple[bool, tuple[float, float], float]] = field(default_factory=list)
    return_point_lonlat: tuple[float, float] | None = None
    item_count: int = 0

    @property
    def store_bytes(self) -> int:
        """Bytes in ArduPilot's fence store (the end marker included); a 16 KB board holds FENCE_STORE_BYTES."""
        return (4 + sum(2 + 8 * len(v) for _, v in self.polygons) + 13 * len(self.circles)
                + 9 * (self.return_point_lonlat is not None) + 1)

    @property
    def inclusions(self) -> list[np.ndarray]:
        return [v for inclusion, v in self.polygons if inclusion]

    def contains(self, lonlat) -> np.ndarray:
        """(N,) bool: inside every inclusion polygon and circle and outside every exclusion, as ArduPilot's
        polygon fence decides (circles measured on a sphere)."""
        pts = np.asarray(lonlat, float).reshape(-1, 2)
        inside = np.ones(len(pts), bool)
        for inclusion, vertices in self.polygons:
            within = shapely.contains_xy(shapely.Polygon(vertices), pts[:, 0], pts[:, 1])
            inside &= within if inclusion else ~within
        for inclusion, centre, radius in self.circles:
            within = _distance_m(pts, centre) <= radius
            inside &= within if inclusion else ~within
        return inside


@dataclass(frozen=True)
class Rally:
    points_lonlat: np.ndarray  # (N, 2)


def _distance_m(lonlat: np.ndarray, centre) -> np.ndarray:
    lon, lat = np.radians(lonlat[:, 0]), np.radians(lonlat[:, 1])
    lon0, lat0 = np.radians(centre[0]), np.radians(centre[1])
    a = np.sin((lat - lat0) / 2) ** 2 + np.cos(lat) * np.cos(lat0) * np.sin((lon - lon0) / 2) ** 2
    return 2 * EARTH_RADIUS_M * np.arcsin(np.sqrt(np.clip(a, 0.0, 1.0)))


def _wpl_rows(path) -> list[list[str]]:
    """The file's item rows; the QGC WPL 110 layout checked (pymavlink renumbers the seq column)."""
    with open(path, encoding="utf-8") as fh:
        lines = [ln.rstrip("\r\n") for ln in fh]
    _check(lines and lines[0].strip() == "QGC WPL 110", path, "the first line must be 'QGC WPL 110'")
    rows = [ln.split("\t") for ln in lines[1:] if ln.strip()]
    for k, row in enumerate(rows):
        _check(len(row) == 12, path, f"item {k} has {len(row)} tab-separated fields, not 12")
        _check(row[0].strip() == str(k), path, f"item {k} is numbered {row[0]!r}; items are numbered 0, 1, 2, ...")
    return rows


def _mavwp_items(loader_class, path) -> list:
    from pymavlink import mavwp

    loader = loader_class(target_system=1, target_component=1)
    try:
        loader.load(str(path))
    except (mavwp.MAVWPError, ValueError) as exc:
        _fail(path, f"pymavlink's {loader_class.__name__} refuses it: {exc}")
    return [loader.item(k) for k in range(loader.count())]


@contextlib.contextmanager
def _mavlink2():
    """MAVProxy's fence and rally loaders need the MAVLink 2 dialect (MAVLINK20 set); put back after."""
    from pymavlink import mavutil

    had = "MAVLINK20" in os.environ
    os.environ["MAVLINK20"] = "1"
    mavutil.set_dialect("ardupilotmega")
    try:
        yield
    finally:
        if not had:
            del os.environ["MAVLINK20"]
            mavutil.set_dialect("ardupilotmega")


def _known_values(enum: str) -> set[int]:
    from pymavlink import mavutil

    return set(mavutil.mavlink.enums[enum])


def read_waypoints(path) -> Mission:
    """A .waypoints mission through pymavlink's MAVWPLoader (what MAVProxy `wp load` uses).

    Rules: QGC WPL 110 header, 12 tab-separated fields per item numbered from 0; at least home and one
    item; home is NAV_WAYPOINT with current 1; every command and frame a MAV_CMD / MAV_FRAME value;
    every item autocontinue 1 (a 0 stops the mission); NAV_WAYPOINT positions finite, on the globe and
    not 0, 0; DO_CHANGE_SPEED speeds > 0."""
    from pymavlink import mavwp

    rows = _wpl_rows(path)
    items = _mavwp_items(mavwp.MAVWPLoader, path)
    _check(len(items) == len(rows) >= 2, path, f"{len(items)} items; a mission needs home and at least one more")
    return _mission(path, [(w.command, w.frame, (w.param1, w.param2, w.param3, w.param4), w.x, w.y,
                            bool(w.autocontinue)) for w in items], current_home=items[0].current == 1)


def _mission(path, items, current_home: bool = True) -> Mission:
    """Mission rules shared by .waypoints and .plan; items are (command, frame, params4, lat, lon, autocontinue)."""
    commands, frames = _known_values("MAV_CMD"), _known_values("MAV_FRAME")
    command0, _, _, lat0, lon0, _ = items[0]
    _check(command0 == NAV_WAYPOINT and current_home, path, "item 0 (home) must be a current NAV_WAYPOINT")
    _check_lonlat([lon0, lat0], path, "home")
    for k, (command, frame, params, lat, lon, autocontinue) in enumerate(items):
        _check(command in commands, path, f"item {k}: command {command} is not a MAV_CMD")
        _check(frame in frames, path, f"item {k}: frame {frame} is not a MAV_FRAME")
        _check(autocontinue, path, f"item {k} has autocontinue 0: the vehicle would stop there")
        if command == DO_CHANGE_SPEED:
            _check(math.isfinite(params[1]) and params[1] > 0, path, f"item {k}: DO_CHANGE_SPEED to {params[1]} m/s")
    nav = np.array([(lon, lat) for command, _, _, lat, lon, _ in items[1:] if command == NAV_WAYPOINT], float)
    _check(len(nav) > 0, path, "the mission has no NAV_WAYPOINT after home")
    _check_lonlat(nav, path, "waypoints")
    return Mission(home_lonlat=(float(lon0), float(lat0)), commands=[int(i[0]) for i in items],
                   waypoints_lonlat=nav.reshape(-1, 2),
                   speeds=[float(i[2][1]) for i in items if i[0] == DO_CHANGE_SPEED])


def read_fence(path) -> Fence:
    """A .fence (QGC WPL 110 of mission_type FENCE items) through pymavlink's MissionItemProtocol_Fence.

    Rules (ArduPilot's AC_PolyFence_loader reading the uploaded items): every command a fence command
    (5000 return point, 5001/5002 polygon vertex, 5003/5004 circle); a polygon is param1 = V items in a
    row of one command, each with param1 V, V >= 3, and a valid simple ring; a circle's param1 radius > 0;
    at most one return point; every position finite, on the globe and not 0, 0."""
    from pymavlink import mavwp

    rows = _wpl_rows(path)
    with _mavlink2():
        items = _mavwp_items(mavwp.MissionItemProtocol_Fence, path)
    _check(len(items) == len(rows), path, f"pymavlink read {len(items)} of {len(rows)} items")
    return _fence(path, [(w.command, (w.param1, w.param2, w.param3, w.param4), w.x, w.y) for w in items])


def _fence(path, items) -> Fence:
    polygons, circles, returns, k = [], [], [], 0
    while k < len(items):
        command, params, lat, lon = items[k]
        _check(command in FENCE_COMMANDS, path, f"item {k}: command {command} is not a fence command")
        if command in POLYGON_COMMANDS:
            count = int(params[0]) if math.isfinite(params[0]) else 0
            _check(count >= 3 and params[0] == count, path, f"item {k}: a polygon vertex with param1 {params[0]} "
                                                            f"(the polygon's vertex count, at least 3)")
            run = items[k:k + count]
            _check(len(run) == count and all(c == command and p[0] == params[0] for c, p, _, _ in run), path,
                   f"items {k}..{k + count - 1}: the polygon announces {count} vertices but its run is shorter "
                   f"or mixes commands")
            vertices = np.array([(x, y) for _, _, y, x in run], float)
            _check_lonlat(vertices, path, f"polygon at item {k}")
            _check(shapely.Polygon(vertices).is_valid, path,
                   f"polygon at item {k}: {shapely.is_valid_reason(shapely.Polygon(vertices))}")
            polygons.append((command == FENCE_VERTEX_INCLUSION, vertices))
            k += count
            continue
        _check_lonlat([lon, lat], path, f"item {k}")
        if command in CIRCLE_COMMANDS:
            _check(math.isfinite(params[0]) and params[0] > 0, path, f"item {k}: a circle of radius {params[0]} m")
            circles.append((command == FENCE_CIRCLE_INCLUSION, (float(lon), float(lat)), float(params[0])))
        else:
            returns.append((float(lon), float(lat)))
        k += 1
    _check(len(returns) <= 1, path, f"{len(returns)} fence return points; ArduPilot keeps one")
    return Fence(polygons, circles, returns[0] if returns else None, len(items))


def read_rally(path) -> Rally:
    """A .rally (QGC WPL 110 of mission_type RALLY items) through pymavlink's MissionItemProtocol_Rally.

    Rules: every item MAV_CMD_NAV_RALLY_POINT (5100); positions finite, on the globe and not 0, 0."""
    from pymavlink import mavwp

    rows = _wpl_rows(path)
    with _mavlink2():
        items = _mavwp_items(mavwp.MissionItemProtocol_Rally, path)
    _check(len(items) == len(rows), path, f"pymavlink read {len(items)} of {len(rows)} items")
    _check(all(w.command == RALLY_POINT for w in items), path, "an item that is not a rally point (5100)")
    points = np.array([(w.y, w.x) for w in items], float).reshape(-1, 2)
    _check_lonlat(points, path, "rally points")
    return Rally(points)


# ---------------------------------------------------------------- QGroundControl .plan

@dataclass(frozen=True)
class QgcPlan:
    mission: Mission
    fence: Fence
    rally: Rally


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _keys(obj, path, where: str, required: dict) -> None:
    """QGC's JsonHelper::validateKeys: each key present with a value of its JSON type."""
    _check(isinstance(obj, dict), path, f"{where} must be a JSON object")
    for key, kind in required.items():
        _check(key in obj, path, f"{where} has no {key!r}")
        value = obj[key]
        ok = {"number": _is_number(value), "string": isinstance(value, str), "bool": isinstance(value, bool),
              "array": isinstance(value, list), "object": isinstance(value, dict)}[kind]
        _check(ok, path, f"{where}.{key} must be a JSON {kind}, not {value!r:.40}")


def _coordinate(value, path, where: str, altitude: bool) -> tuple[float, float]:
    """QGC's JsonHelper::loadGeoCoordinate: [lat, lon] or [lat, lon, alt] numbers (alt when required)."""
    _check(isinstance(value, list) and len(value) in ((3,) if altitude else (2, 3))
           and all(_is_number(v) for v in value), path, f"{where} must be [lat, lon{', alt' if altitude else ''}] "
                                                        f"numbers, not {value!r:.60}")
    _check_lonlat([value[1], value[0]], path, where)
    return float(value[1]), float(value[0])


def read_qgc_plan(path) -> QgcPlan:
    """A QGroundControl .plan by the rules QGroundControl's loaders apply (PlanMasterController,
    MissionController::_loadJsonMissionFileV2, SimpleMissionItem / MissionItem::load, GeoFenceController,
    QGCFencePolygon / QGCMapPolygon, QGCFenceCircle / QGCMapCircle, RallyPointController):

    - top level: fileType "Plan", version 1 (number), groundStation (string); mission, geoFence and
      rallyPoints objects, all three required;
    - mission: version 2, firmwareType (number), plannedHomePosition [lat, lon, alt], items (array);
      vehicleType, cruiseSpeed, hoverSpeed, globalPlanAltitudeMode numbers where present;
    - every item: type "SimpleItem" (the only kind RiverCover writes), command and frame numbers, params
      an array of 7 numbers or nulls (param1-4, lat, lon, alt), autoContinue a bool, doJumpId a number,
      unique; a DO_JUMP's param1 names an existing doJumpId;
    - geoFence: version 2 with polygons and circles arrays (both required); a polygon: version 1,
      inclusion (bool), polygon of >= 3 [lat, lon] making a valid ring; a circle: inclusion (bool), circle
      {center [lat, lon], radius number > 0} (version 1 where present); breachReturn [lat, lon, alt] if any;
    - rallyPoints: version 2, points an array of [lat, lon, alt];
    - then the mission rules of read_waypoints (home is the plannedHomePosition, item 0 on the vehicle).
    """
    try:
        with open(path, encoding="utf-8") as fh:
            doc = json.load(fh)
    except json.JSONDecodeError as exc:
        _fail(path, f"not JSON: {exc}")
    _keys(doc, path, "the plan", {"fileType": "string", "version": "number", "groundStation": "string",
                                  "mission": "object", "geoFence": "object", "rallyPoints": "object"})
    _check(doc["fileType"] == "Plan" and doc["version"] == 1, path, "fileType must be 'Plan' and version 1")
    mission = doc["mission"]
    _keys(mission, path, "mission", {"version": "number", "firmwareType": "number", "plannedHomePosition": "array",
                                     "items": "array"})
    _check(mission["version"] == 2, path, f"mission.version is {mission['version']}; QGroundControl writes 2")
    for key in ("vehicleType", "cruiseSpeed", "hoverSpeed", "globalPlanAltitudeMode"):
        _check(key not in mission or _is_number(mission[key]), path, f"mission.{key} must be a number")
    home = _coordinate(mission["plannedHomePosition"], path, "mission.plannedHomePosition", altitude=True)
    items = [(NAV_WAYPOINT, 0, (0.0, 0.0, 0.0, 0.0), home[1], home[0], True)]
    jump_ids = []
    for n, item in enumerate(mission["items"], start=1):
        where = f"mission item {n}"
        _keys(item, path, where, {"type": "string", "command": "number", "frame": "number", "params": "array",
                                  "autoContinue": "bool", "doJumpId": "number"})
        _check(item["type"] == "SimpleItem", path, f"{where} is a {item['type']!r}, not a SimpleItem")
        params = item["params"]
        _check(len(params) == 7 and all(p is None or _is_number(p) for p in params), path,
               f"{where}: params must be 7 numbers or nulls, not {params!r:.80}")
        values = [math.nan if p is None else float(p) for p in params]
        items.append((int(item["command"]), int(item["frame"]), tuple(values[:4]), values[4], values[5],
                      item["autoContinue"]))
        jump_ids.append(item["doJumpId"])
    _check(len(set(jump_ids)) == len(jump_ids), path, "doJumpId values repeat")
    for (command, _, params, *_), n in zip(items[1:], range(1, len(items))):
        _check(command != DO_JUMP or params[0] in jump_ids, path, f"mission item {n}: DO_JUMP to a missing doJumpId")
    return QgcPlan(_mission(path, items), _plan_fence(doc["geoFence"], path), _plan_rally(doc["rallyPoints"], path))


def _plan_fence(fence: dict, path) -> Fence:
    _keys(fence, path, "geoFence", {"version": "number", "polygons": "array", "circles": "array"})
    _check(fence["version"] == 2, path, f"geoFence.version is {fence['version']}; QGroundControl reads 2")
    polygons, circles, items = [], [], 0
    for n, entry in enumerate(fence["polygons"], start=1):
        where = f"geoFence polygon {n}"
        _keys(entry, path, where, {"version": "number", "inclusion": "bool", "polygon": "array"})
        _check(entry["version"] == 1, path, f"{where}: version must be 1")
        _check(len(entry["polygon"]) >= 3, path, f"{where} has {len(entry['polygon'])} vertices; a polygon needs 3")
        vertices = np.array([_coordinate(v, path, where, altitude=False) for v in entry["polygon"]], float)
        _check(shapely.Polygon(vertices).is_valid, path, f"{where}: {shapely.is_valid_reason(shapely.Polygon(vertices))}")
        polygons.append((entry["inclusion"], vertices))
        items += len(vertices)
    for n, entry in enumerate(fence["circles"], start=1):
        where = f"geoFence circle {n}"
        _keys(entry, path, where, {"inclusion": "bool", "circle": "object"})
        _check(entry.get("version", 1) == 1, path, f"{where}: version must be 1")
        _keys(entry["circle"], path, f"{where}.circle", {"center": "array", "radius": "number"})
        _check(entry["circle"]["radius"] > 0, path, f"{where}: radius {entry['circle']['radius']} m")
        circles.append((entry["inclusion"], _coordinate(entry["circle"]["center"], path, where, altitude=False),
                        float(entry["circle"]["radius"])))
        items += 1
    breach = fence.get("breachReturn")
    back = None if breach is None else _coordinate(breach, path, "geoFence.breachReturn", altitude=True)
    return Fence(polygons, circles, back, items + (back is not None))


def _plan_rally(rally: dict, path) -> Rally:
    _keys(rally, path, "rallyPoints", {"version": "number", "points": "array"})
    _check(rally["version"] == 2, path, f"rallyPoints.version is {rally['version']}; QGroundControl reads 2")
    points = [_coordinate(p, path, f"rally point {n}", altitude=True) for n, p in enumerate(rally["points"], 1)]
    return Rally(np.array(points, float).reshape(-1, 2))


# ---------------------------------------------------------------- GPX

@dataclass(frozen=True)
class GpxRoute:
    name: str
    desc: str | None
    type: str | None
    lonlat: np.ndarray


@dataclass(frozen=True)
class Gpx:
    routes: list[GpxRoute]
    tracks_lonlat: list[np.ndarray]  # one per track segment

    @property
    def route_names(self) -> list[str]:
        return [r.name for r in self.routes]


def read_gpx(path) -> Gpx:
    """A .gpx through gpxpy. Rules: parses as GPX 1.1; every route named, names unique, at least 2
    points; every track segment at least 2 points; positions finite, on the globe and not 0, 0."""
    import gpxpy
    import gpxpy.gpx

    try:
        with open(path, encoding="utf-8") as fh:
            gpx = gpxpy.parse(fh)
    except gpxpy.gpx.GPXException as exc:
        _fail(path, f"gpxpy refuses it: {exc}")
    _check(gpx.version == "1.1", path, f"GPX version {gpx.version!r}, not 1.1")
    routes = []
    for n, rte in enumerate(gpx.routes, start=1):
        _check(bool(rte.name), path, f"route {n} has no name")
        lonlat = np.array([(p.longitude, p.latitude) for p in rte.points], float).reshape(-1, 2)
        _check(len(lonlat) >= 2, path, f"route {rte.name} has {len(lonlat)} point(s); a line needs 2")
        _check_lonlat(lonlat, path, f"route {rte.name}")
        routes.append(GpxRoute(rte.name, rte.description, rte.type, lonlat))
    names = [r.name for r in routes]
    _check(len(set(names)) == len(names), path, f"route names repeat: {sorted({n for n in names if names.count(n) > 1})[:5]}")
    segments = []
    for track in gpx.tracks:
        for segment in track.segments:
            lonlat = np.array([(p.longitude, p.latitude) for p in segment.points], float).reshape(-1, 2)
            _check(len(lonlat) >= 2, path, f"a track segment of {len(lonlat)} point(s)")
            _check_lonlat(lonlat, path, "track")
            segments.append(lonlat)
    _check(routes or segments, path, "neither routes nor tracks")
    return Gpx(routes, segments)


# ---------------------------------------------------------------- KML

@dataclass(frozen=True)
class KmlPlacemark:
    name: str
    data: dict  # its SchemaData, typed by the Schema's SimpleField types
    lonlat: np.ndarray  # (N, 2); a Point is (1, 2)


@dataclass(frozen=True)
class Kml:
    folders: dict[str, list[KmlPlacemark]]  # folder name -> its placemarks, in file order
    placemarks: list[KmlPlacemark]  # directly in the Document (the launch point)
    gdal_layers: dict[str, int]  # layer name -> feature count, as GDAL reads the file

    def names(self, folder: str) -> list[str]:
        return [p.name for p in self.folders.get(folder, [])]


@lru_cache(maxsize=1)
def _kml_schema():
    import fastkml
    from lxml import etree

    xsd = os.path.join(os.path.dirname(fastkml.__file__), "schema", "ogckml22.xsd")
    return etree.XMLSchema(etree.parse(xsd))


SIMPLE_FIELD_TYPES = {"int": int, "uint": int, "short": int, "ushort": int, "float": float, "double": float,
                      "string": str, "bool": lambda v: v.strip().lower() in ("1", "true")}


def read_kml(path) -> Kml:
    """A .kml against the OGC KML 2.2 schema (ogckml22.xsd with its atom and xAL imports, as fastkml
    ships them), then through fastkml in strict mode and GDAL's KML driver.

    Rules: valid against the XSD (element order included); fastkml parses it strictly; every Placemark
    named and names unique in the file; LineStrings of at least 2 positions, positions finite, on the
    globe and not 0, 0; every SimpleData named in its Schema and parsing as the SimpleField's type; GDAL
    opens it with one layer per Folder holding as many features as the folder has placemarks."""
    from fastkml import kml
    from lxml import etree

    try:
        tree = etree.parse(str(path))
    except etree.XMLSyntaxError as exc:
        _fail(path, f"not XML: {exc}")
    schema = _kml_schema()
    if not schema.validate(tree):
        _fail(path, f"not valid KML 2.2 (ogckml22.xsd): {schema.error_log.last_error}")
    try:
        document = kml.KML.parse(str(path), strict=True)
    except Exception as exc:  # fastkml raises lxml, its own and assertion errors alike
        _fail(path, f"fastkml (strict) refuses it: {exc}")
    _check(len(document.features) == 1, path, "the kml element must hold one Document")
    doc = document.features[0]
    fields = {f"#{s.id}": {f.name: SIMPLE_FIELD_TYPES[f.type_.value] for f in s.fields}
              for s in doc.schemata}
    folders, loose = {}, []
    for feature in doc.features:
        if type(feature).__name__ == "Folder":
            _check(feature.name and feature.name not in folders, path, f"a folder without a name or named twice")
            folders[feature.name] = [_placemark(p, fields, path) for p in feature.features]
        else:
            loose.append(_placemark(feature, fields, path))
    names = [p.name for p in loose] + [p.name for ps in folders.values() for p in ps]
    _check(len(set(names)) == len(names), path, f"placemark names repeat: {sorted({n for n in names if names.count(n) > 1})[:5]}")
    layers = _gdal_layers(path)
    for folder, placemarks in folders.items():
        _check(layers.get(folder) == len(placemarks), path,
               f"GDAL reads {layers.get(folder)} features in layer {folder!r}, the folder has {len(placemarks)}")
    return Kml(folders, loose, layers)


def _placemark(feature, fields: dict, path) -> KmlPlacemark:
    _check(type(feature).__name__ == "Placemark", path, f"a {type(feature).__name__} where a Placemark was expected")
    _check(bool(feature.name), path, "a placemark without a name")
    geometry = feature.geometry
    _check(geometry is not None, path, f"placemark {feature.name} has no geometry")
    lonlat = np.array([c[:2] for c in geometry.coords], float).reshape(-1, 2)
    kind = type(geometry).__name__
    _check(kind in ("Point", "LineString"), path, f"placemark {feature.name}: a {kind}")
    _check(len(lonlat) >= (2 if kind == "LineString" else 1), path,
           f"placemark {feature.name}: a LineString of {len(lonlat)} position(s)")
    _check_lonlat(lonlat, path, f"placemark {feature.name}")
    data = {}
    for block in (feature.extended_data.elements if feature.extended_data else []):
        declared = fields.get(block.schema_url)
        _check(declared is not None, path, f"placemark {feature.name}: SchemaData of an undeclared schema {block.schema_url}")
        for item in block.data:
            _check(item.name in declared, path, f"placemark {feature.name}: {item.name!r} is not in its Schema")
            try:
                data[item.name] = declared[item.name](item.value)
            except ValueError:
                _fail(path, f"placemark {feature.name}: {item.name}={item.value!r} is not its Schema's type")
    return KmlPlacemark(feature.name, data, lonlat)


def _gdal_layers(path) -> dict[str, int]:
    import pyogrio

    try:
        layers = pyogrio.list_layers(str(path))
        return {str(name): int(pyogrio.read_info(str(path), layer=str(name))["features"]) for name, _ in layers}
    except Exception as exc:  # pyogrio.errors.DataSourceError and friends
        _fail(path, f"GDAL cannot open it: {exc}")


# ---------------------------------------------------------------- GeoJSON and CSV through GDAL

@dataclass(frozen=True)
class GdalLayer:
    """One layer as GDAL reads it: its CRS, geometry type, field types and rows."""

    epsg: int | None
    geometry_type: str
    field_types: dict[str, str]  # name -> numpy dtype name
    rows: list[dict]
    geometries: np.ndarray  # shapely geometries, one per row

    def column(self, name: str) -> list:
        return [row[name] for row in self.rows]


@dataclass(frozen=True)
class GeoJson:
    layer: GdalLayer

    def of_kind(self, kind: str) -> list[int]:
        """Row numbers of the features whose `kind` is this (survey, transit, tie, waypoint, shallow)."""
        return [i for i, row in enumerate(self.layer.rows) if row.get("kind") == kind]

    @property
    def legs(self) -> list[int]:
        return [i for i, row in enumerate(self.layer.rows) if row.get("kind") in ("survey", "transit", "tie")]

    @property
    def waypoints_lonlat(self) -> np.ndarray:
        rows = self.of_kind("waypoint")
        return shapely.get_coordinates(self.layer.geometries[rows]).reshape(-1, 2)


@dataclass(frozen=True)
class Csv:
    layer: GdalLayer

    @property
    def lonlat(self) -> np.ndarray:
        return shapely.get_coordinates(self.layer.geometries).reshape(-1, 2)


def _read_layer(path) -> GdalLayer:
    import pyogrio
    from pyogrio import raw
    from pyproj import CRS

    try:
        info = pyogrio.read_info(str(path))
        meta, _, wkb, values = raw.read(str(path))
    except Exception as exc:  # pyogrio.errors.DataSourceError and friends
        _fail(path, f"GDAL cannot read it: {exc}")
    names = [str(n) for n in meta["fields"]]
    rows = [dict(zip(names, (None if _is_missing(v) else _python(v) for v in row))) for row in zip(*values)] \
        if names else [{} for _ in range(0 if wkb is None else len(wkb))]
    geometries = np.array([None] * len(rows)) if wkb is None else _geometries(wkb, path)
    epsg = CRS(info["crs"]).to_epsg() if info["crs"] else None
    return GdalLayer(epsg, str(info["geometry_type"]), dict(zip(names, (str(d) for d in info["dtypes"]))), rows,
                     np.asarray(geometries, dtype=object))


def _geometries(wkb, path) -> np.ndarray:
    try:
        return shapely.from_wkb(wkb)
    except shapely.errors.GEOSException:
        for n, item in enumerate(wkb):
            try:
                shapely.from_wkb(item)
            except shapely.errors.GEOSException as exc:
                _fail(path, f"feature {n}: GEOS cannot build its geometry ({exc})")
        raise


def _is_missing(value) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value)) or value is np.ma.masked


def _python(value):
    return value.item() if isinstance(value, np.generic) else value


def read_geojson(path) -> GeoJson:
    """A .geojson through GDAL's GeoJSON driver. Rules: GDAL opens it; the CRS is EPSG:4326 (RFC 7946);
    every feature has a geometry; legs (kind survey / transit / tie) are LineStrings of >= 2 positions,
    waypoints Points, the shallow-water feature a (Multi)Polygon; positions finite, on the globe and not
    0, 0; where a `name` field exists the leg names are unique."""
    layer = _read_layer(path)
    _check(layer.epsg == 4326, path, f"GDAL reads the CRS as EPSG:{layer.epsg}, not EPSG:4326")
    expected = {"survey": ("LineString",), "transit": ("LineString",), "tie": ("LineString",),
                "waypoint": ("Point",), "shallow": ("Polygon", "MultiPolygon")}
    for n, (row, geometry) in enumerate(zip(layer.rows, layer.geometries)):
        _check(geometry is not None, path, f"feature {n} has no geometry")
        kind = row.get("kind")
        allowed = expected.get(kind)
        _check(allowed is None or geometry.geom_type in allowed, path, f"feature {n} ({kind}) is a {geometry.geom_type}")
        _check(geometry.geom_type != "LineString" or len(shapely.get_coordinates(geometry)) >= 2, path,
               f"feature {n} ({kind}): a LineString of fewer than 2 positions")
        _check_lonlat(shapely.get_coordinates(geometry), path, f"feature {n}")
    if "name" in layer.field_types:
        names = [layer.rows[i]["name"] for i in GeoJson(layer).legs]
        _check(None not in names, path, "a leg without a name")
        _check(len(set(names)) == len(names), path, f"leg names repeat: {sorted({n for n in names if names.count(n) > 1})[:5]}")
    return GeoJson(layer)


NUMERIC_DTYPES = ("int32", "int64", "float64")


def read_csv(path) -> Csv:
    """A .csv through GDAL's CSV driver, with the .csvt and .prj beside it as GDAL finds them.

    Rules: GDAL opens it as a Point layer in EPSG:4326; every row a Point at its lon/lat columns (to
    1e-9 degrees) on the globe and not 0, 0; the columns seq, lat, lon and pass typed as numbers (the
    .csvt), seq 0, 1, 2, ...; tie numeric too where it is present."""
    layer = _read_layer(path)
    _check(layer.geometry_type == "Point", path, f"GDAL reads a {layer.geometry_type} layer, not Point "
                                                 f"(is the .csvt with CoordX/CoordY beside it?)")
    _check(layer.epsg == 4326, path, f"GDAL reads the CRS as EPSG:{layer.epsg}, not EPSG:4326 (the .prj beside it)")
    for name in ("seq", "lat", "lon", "pass", "tie"):
        _check(name in layer.field_types or name == "tie", path, f"no {name!r} column")
        _check(name not in layer.field_types or layer.field_types[name] in NUMERIC_DTYPES, path,
               f"GDAL reads column {name!r} as {layer.field_types.get(name)}, not a number")
    _check(len(layer.rows) > 0, path, "no rows")
    _check(all(g is not None and g.geom_type == "Point" for g in layer.geometries), path, "a row without a Point")
    csv = Csv(layer)
    _check_lonlat(csv.lonlat, path, "points")
    columns = np.c_[layer.column("lon"), layer.column("lat")].astype(float)
    _check(np.allclose(csv.lonlat, columns, rtol=0, atol=1e-9), path, "a Point is not at its lon/lat columns")
    _check(layer.column("seq") == list(range(len(layer.rows))), path, "seq is not 0, 1, 2, ...")
    return csv


# ---------------------------------------------------------------- HYPACK .lnw

@dataclass(frozen=True)
class Lnw:
    lines: list[tuple[str, np.ndarray]]  # (name, (N, 2) easting, northing in metres)
    epsg: int | None  # from OUT.lnw.prj

    @property
    def names(self) -> list[str]:
        return [name for name, _ in self.lines]


def read_lnw(path) -> Lnw:
    """A HYPACK planned-line file by its layout (hypack.py's docstring): `LNS n`, then n blocks of
    `LIN k`, k lines `PTS easting northing`, `LNN name`, `EOL`, and nothing else.

    Rules: that layout exactly (counts as declared); every line at least 2 points, finite coordinates;
    names present and unique (HYPACK names its raw files after them); OUT.lnw.prj beside it, a projected
    CRS pyproj reads, in metres."""
    from pyproj import CRS

    with open(path, encoding="utf-8") as fh:
        records = [ln.split() for ln in fh.read().splitlines() if ln.strip()]
    _check(records and records[0][0] == "LNS" and len(records[0]) == 2 and records[0][1].isdigit(), path,
           "the first record must be 'LNS <count>'")
    lines, k = [], 1
    for n in range(int(records[0][1])):
        _check(k < len(records) and records[k][0] == "LIN" and len(records[k]) == 2 and records[k][1].isdigit(),
               path, f"line {n + 1}: expected 'LIN <count>', found {' '.join(records[k]) if k < len(records) else 'the end'}")
        count, k = int(records[k][1]), k + 1
        block = records[k:k + count]
        _check(len(block) == count and all(r[0] == "PTS" and len(r) == 3 for r in block), path,
               f"line {n + 1}: LIN {count} must be followed by {count} 'PTS easting northing' records")
        try:
            xy = np.array([(float(r[1]), float(r[2])) for r in block], float).reshape(-1, 2)
        except ValueError:
            _fail(path, f"line {n + 1}: a PTS record that is not two numbers")
        k += count
        _check(k + 1 < len(records) and records[k][0] == "LNN" and len(records[k]) == 2 and records[k + 1] == ["EOL"],
               path, f"line {n + 1}: the points must be followed by 'LNN <name>' (one word) and 'EOL'")
        _check(count >= 2 and np.isfinite(xy).all(), path, f"line {records[k][1]}: {count} point(s) or a coordinate "
                                                           f"that is not finite")
        lines.append((records[k][1], xy))
        k += 2
    _check(k == len(records), path, f"{len(records) - k} record(s) after the {len(lines)} lines LNS declares")
    names = [name for name, _ in lines]
    _check(len(set(names)) == len(names), path, f"line names repeat: {sorted({n for n in names if names.count(n) > 1})[:5]}")
    prj = str(path) + ".prj"
    _check(os.path.exists(prj), path, f"no {os.path.basename(prj)} with the CRS beside it")
    with open(prj, encoding="utf-8") as fh:
        try:
            crs = CRS.from_wkt(fh.read())
        except Exception as exc:  # pyproj.exceptions.CRSError
            _fail(prj, f"not a projection pyproj reads: {exc}")
    _check(crs.is_projected and crs.axis_info[0].unit_name in ("metre", "meter"), prj, f"{crs.name} is not in metres")
    return Lnw(lines, crs.to_epsg())


# ---------------------------------------------------------------- by extension

READERS = {".waypoints": read_waypoints, ".fence": read_fence, ".rally": read_rally, ".plan": read_qgc_plan,
           ".gpx": read_gpx, ".kml": read_kml, ".geojson": read_geojson, ".csv": read_csv, ".lnw": read_lnw}
COMPANIONS = (".prj", ".csvt")  # written beside other files and read with them, not on their own


def read_output(path):
    """The reader of the path's extension; AssertionError for an extension without one."""
    extension = os.path.splitext(str(path))[1].lower()
    _check(extension in READERS or extension in COMPANIONS, path, f"no reader for {extension!r} files")
    return READERS[extension](path) if extension in READERS else None
