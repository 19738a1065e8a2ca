"""Writing a Plan by the output file's extension: missions (.waypoints, .plan), split to fit the
vehicle, and the survey-line and GIS formats. Every file is written atomically; on any failure
none of them is."""
from __future__ import annotations

import contextlib
import json
import math
import os
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from ..errors import RiverCoverError
from ..options import DEFAULT_MAX_ITEMS, FENCE_STORE_BYTES, FORMATS, MIN_MAX_ITEMS  # noqa: F401 (re-exported)
from ..fileio import atomic_write
from ..model.plan import Plan, plan_to_geojson
from . import csv_out, geojson_out, gpx, hypack, kml, qgcplan, waypoints
from .fence import DEFAULT_FENCE_MARGIN_M, FENCE_STORE_ITEMS, FenceBudget, rally_points  # noqa: F401
from .items import MISSION_HEAD_ITEMS, MissionItem, SpeedPlan, assemble_mission, fence_items, rally_item
from .parts import FenceRequest, Part, part_plan, split_route
from .thin import Route, route_from_plan

MISSION_EXTENSIONS = (".waypoints", ".plan")
FENCE_SUFFIX, RALLY_SUFFIX = ".fence", ".rally"
# beside a .waypoints mission: the part's plan and the options it was planned with (a .plan carries them
# itself, under "rivercover"), so that resume, report and simulate given the mission need nothing more
DESIGN_SUFFIX = ".rivercover.geojson"

Log = Optional[Callable[[str], None]]


@dataclass(frozen=True)
class FenceSettings:
    """The geofence of every mission part: at most `vertices` fence items and `store_bytes` bytes of the
    vehicle's fence store in all (inclusion polygon and island exclusions), the route `margin` metres
    inside; `enabled` False writes none."""

    enabled: bool = True
    vertices: int = FENCE_STORE_ITEMS
    margin: float = DEFAULT_FENCE_MARGIN_M
    store_bytes: int = FENCE_STORE_BYTES

    def request(self, water) -> FenceRequest:
        return FenceRequest(water, FenceBudget(self.vertices, self.store_bytes), self.margin)


@dataclass(frozen=True)
class Written:
    """The files an export wrote, the fence of each mission part (empty without fences) and the parts."""

    paths: list[str]
    fences: list[dict]
    parts: list[Part] = ()
    notes: tuple[str, ...] = ()


def mission_paths(paths: list[str], output: str) -> list[str]:
    """The mission file of each part among the files an export to `output` wrote (each part's .fence, .rally
    and plan follow it); for a line or GIS format, the one file."""
    extension = os.path.splitext(output)[1].lower()
    if extension not in MISSION_EXTENSIONS:
        return paths[:1]
    return [p for p in paths if p.lower().endswith(extension) and not p.endswith(DESIGN_SUFFIX)]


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


def write_output(plan: Plan, path: str, speed: float = 1.5, max_items: int = DEFAULT_MAX_ITEMS,
                 max_deviation: float = 1.0, rtl: bool = False, transit_speed: float | None = None,
                 log: Log = None, water=None, fence: FenceSettings = FenceSettings(), rally_xy=None) -> list[str]:
    """Write `plan` to `path` in the format its extension names; return the paths written."""
    return export_plan(plan, path, ExportSettings(speed, max_items, max_deviation, rtl, transit_speed), log,
                       water, fence, rally_xy).paths


def export_plan(plan: Plan, path: str, settings: ExportSettings = ExportSettings(), log: Log = None, water=None,
                fence: FenceSettings = FenceSettings(), rally_xy=None) -> Written:
    """Write `plan` to `path` in the format its extension names.

    Waypoints are thinned to `max_deviation` metres of cross-track error. A mission (.waypoints,
    .plan) of more than `max_items` items is split into numbered files beside `path`
    (OUT_01.waypoints, OUT_02.waypoints, ...). With `water` (the river in the plan's CRS) and the
    fence enabled, every mission part gets its geofence (in the .plan, and as OUT.fence and
    OUT.rally beside it) and rally points at `rally_xy` (default: the launch point). `log`
    receives one line saying what was done.
    """
    return export_plans([(plan, path)], settings, log, water, fence, rally_xy)[0]


def export_plans(plans_and_paths, settings: ExportSettings = ExportSettings(), log: Log = None, water=None,
                 fence: FenceSettings = FenceSettings(), rally_xy=None) -> list[Written]:
    """export_plan for several plans (the sorties of a tour): all their files or none."""
    settings = _checked_settings(*(getattr(settings, k) for k in
                                   ("speed", "max_items", "max_deviation", "rtl", "transit_speed")))
    exports = [_export_documents(plan, path, settings, water, fence, rally_xy) for plan, path in plans_and_paths]
    write_all([doc for export in exports for doc in export.documents])
    for export in exports if log is not None else ():
        log(export.note)
        for note in export.part_notes:
            log(note)
    return [Written([p for p, _ in e.documents], e.fences, e.parts, e.part_notes) for e in exports]


def write_sorties(split, path: str, settings: ExportSettings = ExportSettings(), log: Log = None, water=None,
                  fence: FenceSettings = FenceSettings()) -> list[Written]:
    """Each sortie of a SortieSplit to OUT_s01.EXT, OUT_s02.EXT, ... (split further by max_items as
    OUT_s01_01.EXT, ...), each with its own fence and rally points at every landing point; all or none."""
    paths = sortie_paths(path, len(split.sorties))
    return export_plans([(s.plan, p) for s, p in zip(split.sorties, paths)], settings, log, water, fence,
                        rally_xy=list(split.settings.landings))


@dataclass(frozen=True)
class _Export:
    documents: list  # (path, text)
    note: str  # what was done, one line
    fences: list  # the fence row of each mission part
    parts: list  # the mission parts (mission formats)
    part_notes: tuple = ()


def _export_documents(plan: Plan, path: str, settings: ExportSettings, water, fence: FenceSettings,
                      rally_xy) -> _Export:
    """The (path, text) documents of `plan` written to `path`, a line saying what they are, the fence of
    each mission part and the parts."""
    extension = output_extension(path)
    _check_plan(plan)
    route = route_from_plan(plan, settings.max_deviation)
    if extension not in MISSION_EXTENSIONS:
        documents, summary = _other_documents(plan, route, path, extension)
        return _Export(documents, f"{_thinning_note(plan, route, settings.max_deviation)}; {summary}", [], [])
    fencing = fence.request(water) if water is not None and fence.enabled else None
    rally = [plan.start] if rally_xy is None else rally_xy
    try:
        parts = mission_parts(plan, route, settings, fencing, rally)
    except RiverCoverError as exc:
        raise RiverCoverError(f"{os.path.basename(path)}: {exc}") from None
    documents, summary, fences = _mission_documents(plan, route, path, extension, settings, parts,
                                                    fencing is not None)
    notes = tuple(n for p in parts for n in p.notes)
    return _Export(documents, f"{_thinning_note(plan, route, settings.max_deviation)}; {summary}", fences, parts,
                   notes)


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


def sortie_paths(path: str, count: int) -> list[str]:
    """OUT_s01.EXT, OUT_s02.EXT, ...: one file name per sortie."""
    stem, extension = os.path.splitext(path)
    width = max(2, len(str(count)))
    return [f"{stem}_s{k:0{width}d}{extension}" for k in range(1, count + 1)]


def write_all(documents: list[tuple[str, str]]) -> None:
    """Each (path, text) to a temporary file; all are renamed into place only if all were written."""
    with contextlib.ExitStack() as stack:
        for path, text in documents:
            fh = stack.enter_context(atomic_write(path))
            fh.write(text)


# ---------------------------------------------------------------- missions

def mission_parts(plan: Plan, route: Route, settings: ExportSettings, fencing: FenceRequest | None = None,
                  rally_xy=()) -> list[Part]:
    """The route cut into mission parts that fit max_items and, with `fencing`, the fence store (parts.py)."""
    steps = _items_per_waypoint(route.is_transit(plan), settings)
    return split_route(route, steps, settings.max_items, MISSION_HEAD_ITEMS, plan.start, fencing, rally_xy)


def plan_missions(plan: Plan, route: Route, settings: ExportSettings, parts: list[Part] | None = None
                  ) -> list[list[MissionItem]]:
    """The route as one mission, or as consecutive missions of at most max_items items each."""
    parts = mission_parts(plan, route, settings) if parts is None else parts
    is_transit = route.is_transit(plan)
    latlon = plan.to_lonlat(route.xy)[:, ::-1]
    last = len(parts) - 1
    return [assemble_mission(plan.to_lonlat(np.asarray(p.home_xy, float))[::-1], latlon[p.first:p.last + 1],
                             is_transit[p.first:p.last + 1], settings.speeds, settings.rtl and k == last)
            for k, p in enumerate(parts)]


def waypoint_items(plan: Plan, route: Route, settings: ExportSettings, parts: list[Part] | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(mission part from 1, item number in that mission) of each route waypoint, as plan_missions numbers
    them (give the parts an export wrote: Written.parts); a waypoint where one part ends and the next
    begins is given the next part's number."""
    steps = _items_per_waypoint(route.is_transit(plan), settings)
    parts = mission_parts(plan, route, settings) if parts is None else parts
    part, item = np.zeros(len(steps), int), np.zeros(len(steps), int)
    for k, p in enumerate(parts):
        a, b = p.first, p.last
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


def _mission_documents(plan, route, path, extension, settings, parts: list[Part], fenced: bool):
    missions = plan_missions(plan, route, settings, parts)
    paths = [path] if len(parts) == 1 else numbered_paths(path, len(parts))
    documents = []
    for k, (p, items, part) in enumerate(zip(paths, missions, parts), start=1):
        rally = [rally_item(lat, lon) for lon, lat in plan.to_lonlat(rally_points(part.rally_xy))] if fenced else []
        design = plan_to_geojson(part_plan(plan, route, part, k, len(parts)))
        documents.extend(_part_documents(plan, p, extension, items, part.fence, rally, settings.speed, design))
    if len(parts) == 1:
        summary = f"wrote {path} ({len(missions[0])} items)"
    else:
        total = unsplit_item_count(plan, route, settings)
        pieces = ", ".join(f"{os.path.basename(p)} ({len(m)} items)" for p, m in zip(paths, missions))
        why = f"more than --max-items {settings.max_items}" if total > settings.max_items else \
            "more than one fence holds"
        summary = (f"the mission needs {total} items, {why}, so it is split into {len(missions)} missions to "
                   f"upload and run in order: {pieces}; each starts where the previous one ended")
    fence_rows = [_fence_row(plan, p, part) for p, part in zip(paths, parts)] if fenced else []
    return documents, summary + _fence_note(fence_rows), fence_rows


def _part_documents(plan, path, extension, items, fence, rally, speed, design: dict) -> list[tuple[str, str]]:
    """The mission file of one part and, when it has a fence, its .fence and .rally files (QGC WPL 110
    with mission_type FENCE / RALLY items, as MAVProxy's `fence load` and `rally load` read them); the
    part's plan `design` in the .plan, or beside the .waypoints."""
    fence_list = [] if fence is None else fence_items(
        [(inclusion, plan.to_lonlat(xy)[:, ::-1]) for inclusion, xy in fence.polygons],
        [(*plan.to_lonlat(np.array([c.x, c.y]))[::-1], c.radius) for c in fence.circles])
    stem = os.path.splitext(path)[0]
    if extension == ".waypoints":
        documents = [(path, waypoints.format_waypoints(items))]
    else:
        documents = [(path, qgcplan.format_plan(items, speed, fence_list, rally, design))]
    if fence is not None:
        documents += [(stem + FENCE_SUFFIX, waypoints.format_waypoints(fence_list)),
                      (stem + RALLY_SUFFIX, waypoints.format_waypoints(rally))]
    if extension == ".waypoints":  # last: the mission's own files come first, as ground stations need them
        documents.append((stem + DESIGN_SUFFIX, json.dumps(design)))
    return documents


def _fence_row(plan: Plan, path: str, part: Part) -> dict:
    fence = part.fence
    return {"mission": path, "fence": os.path.splitext(path)[0] + FENCE_SUFFIX, "vertices": fence.vertex_count,
            "bytes": fence.store_bytes, "inclusion_vertices": len(fence.polygons[0][1]),
            "exclusions": len(fence.exclusions), "circles": len(fence.circles),
            "land_area_m2": round(fence.land_area_m2, 1), "land_share": round(fence.land_share, 4),
            "home": np.round(plan.to_lonlat(np.asarray(part.home_xy, float)), 7).tolist(),
            "home_is_launch": bool(np.allclose(part.home_xy, plan.start)), "rally_points": len(part.rally_xy)}


def _fence_note(rows: list[dict]) -> str:
    if not rows:
        return ""
    each = ", ".join(f"{r['vertices']} items in {r['bytes']} bytes ({r['exclusions'] + r['circles']} island "
                     f"exclusions), {100 * r['land_share']:.0f}% land" for r in rows)
    return f"; geofence per mission ({each}) in .fence files beside the missions, rally points in .rally files"


# ---------------------------------------------------------------- other formats

def _other_documents(plan, route, path, extension):
    if extension == ".lnw":
        lines = hypack.planned_lines(plan, route)
        prj = hypack.companion_path(path)
        return ([(path, hypack.format_lnw(lines)), (prj, hypack.format_prj(plan.epsg))],
                f"wrote {path} ({len(lines)} lines) and its CRS EPSG:{plan.epsg} to {prj}")
    if extension == ".csv":
        companions = csv_out.companion_documents(path)
        return ([(path, csv_out.format_csv(plan, route)), *companions],
                f"wrote {path} ({len(route)} waypoints) with its column types and CRS (EPSG:{csv_out.WGS84}) in "
                f"{' and '.join(os.path.basename(p) for p, _ in companions)}")
    render = {".gpx": gpx.format_gpx, ".kml": kml.format_kml, ".geojson": geojson_out.format_geojson}[extension]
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
                              f"a 16 KB board (Pixhawk 1) keeps {DEFAULT_MAX_ITEMS}")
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
            f"(within {max_deviation:g} m of the plan, {plan.pass_count} survey passes in {len(plan.passes)} survey legs)")
