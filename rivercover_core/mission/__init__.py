"""Missions and survey-line exports of a Plan, and mission upload over MAVLink.

    write_output(plan, "out/mission.waypoints", speed=1.5)   # -> ["out/mission.waypoints"]

The writer is chosen by the extension (see FORMATS). Waypoints are thinned to a bounded cross-track
deviation per leg; missions longer than the vehicle's item limit are split into numbered files.
`upload` (pymavlink) is imported on demand: `from rivercover_core.mission.upload import upload_mission`.
"""
from .items import MissionItem  # noqa: F401
from .output import FORMATS, MISSION_EXTENSIONS, numbered_paths, output_extension, plan_missions, sortie_paths, \
    write_output, write_sorties  # noqa: F401
from .thin import Route, route_from_plan, thin_polyline  # noqa: F401

__all__ = ["FORMATS", "MISSION_EXTENSIONS", "MissionItem", "Route", "numbered_paths", "output_extension", "plan_missions",
           "route_from_plan", "sortie_paths", "thin_polyline", "write_output", "write_sorties"]
