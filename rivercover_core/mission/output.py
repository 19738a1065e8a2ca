"""Writing a Plan by the output file's extension: missions (.waypoints, .plan), split to fit the
vehicle, and the survey-line and GIS formats. Every file is written atomically; on any failure
none of them is."""
from __future__ import annotations

import contextlib
import math
import os
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from ..errors import RiverCoverError
from ..options import DEFAULT_MAX_ITEMS, FORMATS, MIN_MAX_ITEMS
from ..fileio import atomic_write
from ..coverage.plan import Plan
from . import csv_out, geojson_out, gpx, hypack, kml, qgcplan, waypoints
from .items import MISSION_HEAD_ITEMS, MissionItem, SpeedPlan, assemble_mission
from .thin import Route, route_from_plan, split_ranges

MISSION_EXTENSIONS = (".waypoints", ".plan")

Log = Optional[Callable[[str], None]]


@dataclass(frozen=True)
class ExportSettings:
    speed: float = 1.5
    max_items: int = DEFAULT_MAX_ITEMS
    max_deviation: float = 1.0
    rtl: bool = False
    transit_speed: float | None = None

    @property
    def speeds(self) -> SpeedPlan:
        return SpeedPlan(self.speed, self.transit_speed)


def write_output(plan: Plan, path: str, speed: float = 1.5, max_items: int = DEFAULT_MAX_ITEMS, max_deviation: float = 1.0,
                 rtl: bool = False, transit_speed: float | None = None, log: Log = None) -> list[str]:
    """Write `plan` to `path` in the format its extension names; return the paths written.

    Waypoints are thinned to `max_deviation` metres of cross-track error. A mission (.waypoints,
    .plan) of more than `max_items` items is split into numbered files beside `path`
    (OUT_01.waypoints, OUT_02.waypoints, ...); `log` receives one line saying what was done.
    """
    extension = output_extension(path)
    settings = _checked_settings(speed, max_items, max_deviation, rtl, transit_speed)
    _check_plan(plan)
    route = route_from_plan(plan, settings.max_deviation)
    if extension in MISSION_EXTENSIONS:
        documents, summary = _mission_documents(plan, route, path, extension, settings)
    else:
        documents, summary = _other_documents(plan, route, path, extension)
    write_all(documents)
    if log is not None:
        log(f"{_thinning_note(plan, route, settings.max_deviation)}; {summary}")
    return [p for p, _ in documents]


def output_extension(path: str) -> str:
    extension = os.path.splitext(str(path))[1].lower()
    if extension not in FORMATS:
        supported = ", ".join(FORMATS)
        raise RiverCoverError(f"cannot write {path!r}: unknown extension {extension or '(none)'!r}; "
                              f"give one of {supported}")
    return extension


def numbered_paths(path: str, count: int) -> list[str]:
    stem, extension = os.path.splitext(path)
    width = max(2, len(str(count)))
    return [f"{stem}_{k:0{width}d}{extension}" for k in range(1, count + 1)]


def write_all(documents: list[tuple[str, str]]) -> None:
    """Each (path, text) to a temporary file; all are renamed into place only if all were written."""
    with contextlib.ExitStack() as stack:
        for path, text in documents:
            fh = stack.enter_context(atomic_write(path))
            fh.write(text)


# ---------------------------------------------------------------- missions

def plan_missions(plan: Plan, route: Route, settings: ExportSettings) -> list[list[MissionItem]]:
    """The route as one mission, or as consecutive missions of at most max_items items each."""
    is_transit = route.is_transit(plan)
    home = plan.to_lonlat(np.asarray(plan.start, float))[::-1]
    latlon = plan.to_lonlat(route.xy)[:, ::-1]
    ranges = split_ranges(_items_per_waypoint(is_transit, settings), route.leg, settings.max_items,
                          MISSION_HEAD_ITEMS)
    last = len(ranges) - 1
    return [assemble_mission(home, latlon[a:b + 1], is_transit[a:b + 1], settings.speeds, settings.rtl and k == last)
            for k, (a, b) in enumerate(ranges)]


def waypoint_items(plan: Plan, route: Route, settings: ExportSettings) -> tuple[np.ndarray, np.ndarray]:
    """(mission part from 1, item number in that mission) of each route waypoint, as plan_missions numbers
    them; a waypoint where one part ends and the next begins is given the next part's number."""
    steps = _items_per_waypoint(route.is_transit(plan), settings)
    part, item = np.zeros(len(steps), int), np.zeros(len(steps), int)
    for k, (a, b) in enumerate(split_ranges(steps, route.leg, settings.max_items, MISSION_HEAD_ITEMS)):
        added = steps[a:b + 1].copy()
        added[0] = 1  # a part's first waypoint follows its home and speed items
        item[a:b + 1] = MISSION_HEAD_ITEMS - 2 + np.cumsum(added)
        part[a:b + 1] = k + 1
    return part, item


def unsplit_item_count(plan: Plan, route: Route, settings: ExportSettings) -> int:
    """How many items the whole route takes as one mission."""
    steps = _items_per_waypoint(route.is_transit(plan), settings)
    return MISSION_HEAD_ITEMS + int(steps[1:].sum()) + (1 if settings.rtl and len(steps) == 1 else 0)


def _items_per_waypoint(is_transit: np.ndarray, settings: ExportSettings) -> np.ndarray:
    """Items each waypoint adds after the first: itself, a speed change before it, RTL after the last."""
    steps = 1 + settings.speeds.changes(is_transit).astype(int)
    if settings.rtl and len(steps) > 1:
        steps[-1] += 1
    return steps


def _mission_documents(plan, route, path, extension, settings):
    missions = plan_missions(plan, route, settings)
    render = (waypoints.format_waypoints if extension == ".waypoints"
              else lambda items: qgcplan.format_plan(items, settings.speed))
    if len(missions) == 1:
        return [(path, render(missions[0]))], f"wrote {path} ({len(missions[0])} items)"
    paths = numbered_paths(path, len(missions))
    total = unsplit_item_count(plan, route, settings)
    pieces = ", ".join(f"{os.path.basename(p)} ({len(m)} items)" for p, m in zip(paths, missions))
    summary = (f"the mission needs {total} items, more than --max-items {settings.max_items}, so it is split "
               f"into {len(missions)} missions to upload and run in order: {pieces}; each starts where the "
               f"previous one ended")
    return [(p, render(m)) for p, m in zip(paths, missions)], summary


# ---------------------------------------------------------------- other formats

def _other_documents(plan, route, path, extension):
    if extension == ".lnw":
        lines = hypack.planned_lines(plan, route)
        prj = hypack.companion_path(path)
        return ([(path, hypack.format_lnw(lines)), (prj, hypack.format_prj(plan.epsg))],
                f"wrote {path} ({len(lines)} lines) and its CRS EPSG:{plan.epsg} to {prj}")
    render = {".gpx": gpx.format_gpx, ".kml": kml.format_kml, ".geojson": geojson_out.format_geojson,
              ".csv": csv_out.format_csv}[extension]
    return [(path, render(plan, route))], f"wrote {path}"


# ---------------------------------------------------------------- checks

def _checked_settings(speed, max_items, max_deviation, rtl, transit_speed) -> ExportSettings:
    _check_positive("speed", speed, "m/s")
    if transit_speed is not None:
        _check_positive("transit speed", transit_speed, "m/s")
    if not _is_number(max_deviation) or max_deviation < 0:
        raise RiverCoverError(f"max deviation must be a number of metres >= 0 (got {max_deviation!r})")
    if isinstance(max_items, bool) or not isinstance(max_items, (int, np.integer)) or max_items < MIN_MAX_ITEMS:
        raise RiverCoverError(f"max items must be a whole number >= {MIN_MAX_ITEMS} (got {max_items!r}); "
                              "a Pixhawk keeps about 700")
    return ExportSettings(float(speed), int(max_items), float(max_deviation), bool(rtl),
                          None if transit_speed is None else float(transit_speed))


def _check_positive(name: str, value, unit: str) -> None:
    if not _is_number(value) or value <= 0:
        raise RiverCoverError(f"{name} must be a positive number of {unit} (got {value!r})")


def _is_number(value) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool) \
        and math.isfinite(float(value))


def _check_plan(plan: Plan) -> None:
    if not plan.legs or not any(len(np.asarray(leg.coords)) for leg in plan.legs):
        raise RiverCoverError("the plan has no legs, so there is nothing to write; plan a reach first")
    coords = [np.asarray(leg.coords, dtype=float).reshape(-1, 2) for leg in plan.legs]
    if not all(np.isfinite(c).all() for c in coords) or not np.isfinite(np.asarray(plan.start, float)).all():
        raise RiverCoverError("the plan has coordinates that are not finite numbers; re-plan it")


def _thinning_note(plan: Plan, route: Route, max_deviation: float) -> str:
    vertices = sum(len(np.asarray(leg.coords)) for leg in plan.legs)
    return (f"{len(route)} waypoints from {vertices} plan vertices "
            f"(within {max_deviation:g} m of the plan, {len(plan.passes)} survey passes)")
