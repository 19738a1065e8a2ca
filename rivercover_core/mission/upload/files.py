"""What a mission file asks to store on the vehicle.

Takes a .waypoints (QGC WPL 110) or .plan path; gives a `MissionFile`: the mission (home first) and, beside a
.waypoints, the items of its .fence and .rally files (a .plan carries its own).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

from ...errors import RiverCoverError
from ..items import MissionItem
from ..output import FENCE_SUFFIX, RALLY_SUFFIX
from ..qgcplan import read_plan_file
from ..waypoints import HEADER as WAYPOINTS_HEADER, parse_waypoints, read_waypoints


@dataclass(frozen=True)
class MissionFile:
    """What one file asks to store on the vehicle: the mission (home first), fence and rally items."""

    path: str
    mission: list[MissionItem]
    fence: list[MissionItem] = field(default_factory=list)
    rally: list[MissionItem] = field(default_factory=list)


def load_mission(path: str) -> list[MissionItem]:
    """A mission file written by RiverCover (or any GCS): .waypoints (QGC WPL 110) or .plan."""
    return load_mission_file(path).mission


def load_mission_file(path: str, fence: bool = True) -> MissionFile:
    """The mission of a .waypoints or .plan file with, if `fence`, its fence and rally points: those of the
    .plan, or of the .fence and .rally files beside a .waypoints (as `rivercover plan` and `export` write them)."""
    lowered = str(path).lower()
    if lowered.endswith(".waypoints") or lowered.endswith(".txt"):
        mission = read_waypoints(path)
        if not fence:
            return MissionFile(str(path), mission)
        return MissionFile(str(path), mission, _items_beside(path, FENCE_SUFFIX), _items_beside(path, RALLY_SUFFIX))
    if lowered.endswith(".plan"):
        contents = read_plan_file(path)
        if not fence:
            return MissionFile(str(path), contents.mission)
        return MissionFile(str(path), contents.mission, contents.fence, contents.rally)
    raise RiverCoverError(f"cannot upload {path!r}: give a .waypoints or .plan mission "
                          "(write one with 'rivercover export PLAN -o mission.waypoints')")


def _items_beside(path: str, suffix: str) -> list[MissionItem]:
    """The items (QGC WPL 110) of the .fence or .rally file beside a .waypoints mission; none without one."""
    beside = os.path.splitext(str(path))[0] + suffix
    if not os.path.isfile(beside):
        return []
    with open(beside, encoding="utf-8") as fh:
        text = fh.read()
    if text.strip() == WAYPOINTS_HEADER:  # a file with no items: no rally point was written
        return []
    return parse_waypoints(text, source=repr(beside))
