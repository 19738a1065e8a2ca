"""What a user checks in the mission files a plan wrote, read from the files alone (not from the code that wrote
them): every mission within the vehicle's stores, every leg inside its part's fence and off its exclusions,
home and a rally point inside the fence, and the way from the part's end to the rally point ArduPilot would
take (the nearest of home and the rally points) inside it too.

    rows = check_missions(paths, water, epsg)   # paths: what `plan` wrote; water in EPSG `epsg` metres
"""
from __future__ import annotations

import json
import os

import numpy as np
import shapely
from pymavlink import mavwp
from pyproj import Transformer
from shapely.geometry import LineString, Point, Polygon

STORE_ITEMS, FENCE_ITEMS, FENCE_BYTES, RALLY_ITEMS = 655, 84, 672, 50
MARGIN = 2.0
E7 = 0.02  # m: positions are stored to 1e-7 degrees (8 mm), twice over a segment's two ends
WAYPOINT, RALLY = 16, 5100
POLYGON_IN, POLYGON_OUT, CIRCLE_IN, CIRCLE_OUT, RETURN_POINT = 5001, 5002, 5003, 5004, 5000


def fence_bytes(polygon_sizes, circles: int, returns: int = 0) -> int:
    """ArduPilot's fence store as measured on a 16 KB board (ENVIRONMENT.md): the end marker counted."""
    return 4 + sum(2 + 8 * v for v in polygon_sizes) + 13 * circles + 9 * returns + 1


def _wpl_items(path: str) -> list:
    """Items of a QGC WPL 110 file as pymavlink's loader (MAVProxy's) reads them."""
    loader = mavwp.MAVWPLoader()
    loader.load(path)
    return [loader.wp(k) for k in range(loader.count())]


def _as_tuple(item) -> tuple:
    return (int(item.command), float(item.param1), float(item.x), float(item.y))


def mission_contents(path: str) -> tuple[list, list, list]:
    """(mission, fence, rally) items of a .plan or of a .waypoints with its .fence / .rally beside it, as
    (command, param1, lat, lon) tuples; the mission's home first."""
    if path.endswith(".plan"):
        doc = json.load(open(path))
        assert doc["fileType"] == "Plan" and doc["mission"]["version"] == 2, path
        home = doc["mission"]["plannedHomePosition"]
        mission = [(WAYPOINT, 0.0, home[0], home[1])] + [
            (int(i["command"]), float(i["params"][0]), float(i["params"][4]), float(i["params"][5]))
            for i in doc["mission"]["items"]]
        fence = []
        for polygon in doc.get("geoFence", {}).get("polygons", []):
            kind = POLYGON_IN if polygon["inclusion"] else POLYGON_OUT
            fence += [(kind, float(len(polygon["polygon"])), v[0], v[1]) for v in polygon["polygon"]]
        for circle in doc.get("geoFence", {}).get("circles", []):
            centre = circle["circle"]["center"]
            fence.append((CIRCLE_IN if circle["inclusion"] else CIRCLE_OUT, float(circle["circle"]["radius"]),
                          centre[0], centre[1]))
        rally = [(RALLY, 0.0, p[0], p[1]) for p in doc.get("rallyPoints", {}).get("points", [])]
        return mission, fence, rally
    stem = os.path.splitext(path)[0]
    mission = [_as_tuple(i) for i in _wpl_items(path)]
    fence = [_as_tuple(i) for i in _wpl_items(stem + ".fence")] if os.path.exists(stem + ".fence") else []
    rally = [_as_tuple(i) for i in _wpl_items(stem + ".rally")] if os.path.exists(stem + ".rally") else []
    return mission, fence, rally


def check_missions(paths, water, epsg: int, max_items: int = STORE_ITEMS, fenced: bool = True) -> list[dict]:
    """Check every mission file among `paths` (see the module's docstring); one row per mission part."""
    to_m = Transformer.from_crs(4326, epsg, always_xy=True)

    def metres(rows) -> np.ndarray:
        latlon = np.asarray([(r[2], r[3]) for r in rows], float).reshape(-1, 2)
        return np.column_stack(to_m.transform(latlon[:, 1], latlon[:, 0]))

    rows = []
    for path in [p for p in paths if p.endswith((".plan", ".waypoints"))]:
        mission, fence, rally = mission_contents(path)
        assert 2 <= len(mission) <= max_items, f"{path}: {len(mission)} mission items, the vehicle takes {max_items}"
        waypoints = [m for m in mission[1:] if m[0] == WAYPOINT]
        home, route = metres(mission[:1])[0], metres(waypoints)
        if not fenced:
            assert not fence and not rally, f"{path}: a fence was written with the fence off"
            rows.append({"path": path, "items": len(mission)})
            continue
        assert fence, f"{path}: no fence"
        polygons, circles, k = [], [], 0
        while k < len(fence):
            command, param = fence[k][0], fence[k][1]
            if command in (POLYGON_IN, POLYGON_OUT):
                n = int(param)
                block = fence[k:k + n]
                assert len(block) == n >= 3 and {b[0] for b in block} == {command}, f"{path}: broken polygon at {k}"
                polygons.append((command == POLYGON_IN, Polygon(metres(block))))
                k += n
            else:
                assert command in (CIRCLE_IN, CIRCLE_OUT), f"{path}: fence item {command}"
                circles.append((command == CIRCLE_IN, Point(metres(fence[k:k + 1])[0]), param))
                k += 1
        assert len(fence) <= FENCE_ITEMS, f"{path}: {len(fence)} fence items, a 16 KB board takes {FENCE_ITEMS}"
        size = fence_bytes([p.exterior.coords.__len__() - 1 for _, p in polygons], len(circles))
        assert size <= FENCE_BYTES, f"{path}: the fence takes {size} bytes, a 16 KB board stores {FENCE_BYTES}"
        inclusions = [p for inside, p in polygons if inside]
        exclusions = [p for inside, p in polygons if not inside]
        assert len(inclusions) == 1 and not any(inside for inside, _, _ in circles), f"{path}: one inclusion polygon"
        inclusion = inclusions[0]
        assert inclusion.is_valid, f"{path}: invalid inclusion polygon"

        def inside(geometry, what: str) -> None:
            assert inclusion.contains(geometry), f"{path}: {what} is outside the fence"
            assert geometry.distance(inclusion.exterior) >= MARGIN - E7, f"{path}: {what} within the margin"
            for e in exclusions:
                assert geometry.distance(e) >= MARGIN - E7, f"{path}: {what} inside an exclusion"
            for _, centre, radius in circles:
                assert geometry.distance(centre) >= radius + MARGIN - E7, f"{path}: {what} inside a circle"

        inside(LineString(route) if len(route) > 1 else Point(route[0]), "the route")
        inside(Point(home), "home")
        assert 1 <= len(rally) <= RALLY_ITEMS, f"{path}: {len(rally)} rally points"
        rally_xy = metres(rally)
        for p in rally_xy:
            inside(Point(p), "a rally point")
        end = route[-1]
        targets = np.vstack([home[None, :], rally_xy])  # ArduPilot Rover's RTL: the nearest of home and rally
        nearest = targets[int(np.argmin(np.hypot(*(targets - end).T)))]
        if np.hypot(*(nearest - end)) > 0.05:
            inside(LineString([end, nearest]), "the way from the part's end to its nearest rally point")
        land = inclusion.difference(water)
        keep_out = exclusions + [c.buffer(r, quad_segs=16) for _, c, r in circles]
        if keep_out:
            land = land.difference(shapely.union_all(keep_out))
        rows.append({"path": path, "items": len(mission), "fence_items": len(fence), "fence_bytes": size,
                     "exclusions": len(exclusions), "circles": len(circles), "land_share": land.area / inclusion.area,
                     "rally": len(rally)})
    return rows
